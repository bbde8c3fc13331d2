# The hand-solved values are derived in tests/test_optimal.py::test_hand_solved_values.
facts:
  ready: {appear: 0.2, disappear: 0.1}
actions:
  work: {success: 0.5, effects: {done: 0.8}}
initial:
  (ready): 0.5
