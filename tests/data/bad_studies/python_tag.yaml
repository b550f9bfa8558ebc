suspensions: [eccentric]
scenario: !!python/object/apply:os.system ["echo owned"]
