# believed model of af3/p1, σ = 0, draw 1, seed 0
facts:
  (machine_is_maintained m1): {appear: 0.02, disappear: 0.05}
  (machine_is_maintained m2): {appear: 0.05, disappear: 0.02}
  (machine_is_maintained m3): {appear: 0.02, disappear: 0.02}
  (machine_is_working m1): {disappear: 0.02}
  (machine_is_working m2): {disappear: 0.02}
  (machine_is_working m3): {disappear: 0.02}
  (robot_at m1): {disappear: 0.01}
  (robot_at m2): {disappear: 0.01}
  (robot_at m3): {disappear: 0.01}
actions:
  (go_to_machine m1 m2):
    success: 0.7
    effects: {(robot_at m1): 0.75, (robot_at m2): 0.75}
  (go_to_machine m1 m3):
    success: 0.7
    effects: {(robot_at m1): 0.75, (robot_at m3): 0.75}
  (go_to_machine m2 m1):
    success: 0.7
    effects: {(robot_at m2): 0.75, (robot_at m1): 0.75}
  (go_to_machine m2 m3):
    success: 0.7
    effects: {(robot_at m2): 0.75, (robot_at m3): 0.75}
  (go_to_machine m3 m1):
    success: 0.7
    effects: {(robot_at m3): 0.75, (robot_at m1): 0.75}
  (go_to_machine m3 m2):
    success: 0.7
    effects: {(robot_at m3): 0.75, (robot_at m2): 0.75}
  (maintain_machine m1):
    success: 0.7
    effects: {(machine_is_maintained m1): 0.75}
  (maintain_machine m2):
    success: 0.7
    effects: {(machine_is_maintained m2): 0.75}
  (maintain_machine m3):
    success: 0.7
    effects: {(machine_is_maintained m3): 0.75}
