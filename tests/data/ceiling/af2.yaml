# af3/p1's probabilities on two machines (tests/test_optimal.py).
facts:
  machine_is_maintained: {appear: 0.02, disappear: 0.05}
  (machine_is_maintained m2): {appear: 0.05, disappear: 0.02}
  machine_is_working: {appear: 0.0, disappear: 0.02}
  robot_at: {appear: 0.0, disappear: 0.01}
actions:
  maintain_machine: {success: 0.7, effects: {machine_is_maintained: 0.75}}
  go_to_machine: {success: 0.7, effects: {robot_at: 0.75}}
