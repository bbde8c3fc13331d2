# expect: ModelError at this file, line 5: a probability of 1.3
facts:
  machine_is_working: {appear: 0.0, disappear: 0.02}
actions:
  go_maintain_machine: {success: 0.75, effects: {machine_is_maintained: 1.3}}
