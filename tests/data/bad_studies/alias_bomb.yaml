suspensions: [eccentric]
scenario: leyni
description: &a0 ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]
tags: &a1 [*a0, *a0, *a0, *a0, *a0, *a0, *a0, *a0, *a0]
responses: [*a1, *a1, *a1, *a1, *a1, *a1, *a1, *a1, *a1]
