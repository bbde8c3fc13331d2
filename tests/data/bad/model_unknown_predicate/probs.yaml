# expect: ModelError at this file, line 4: robot_at is not a predicate of SF3
facts:
  machine_is_working: {disappear: 0.02}
  robot_at: {disappear: 0.1}
