# expect: ModelError at this file, line 3: "succes" is not a field
actions:
  (go_maintain_machine m2): {succes: 0.6}
