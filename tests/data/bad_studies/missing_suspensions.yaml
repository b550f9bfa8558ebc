description: forgot what to simulate
scenario: leyni
