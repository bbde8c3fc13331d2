# believed model of sf3/p1, σ = 0.5, draw 2, seed 0
facts:
  (machine_is_maintained m1): {appear: 0.02019216915992139, disappear: 0.005143377814123464}
  (machine_is_maintained m2): {appear: 0.004757457466103557, disappear: 0.017852022141114445}
  (machine_is_maintained m3): {appear: 0.016583582462850775, disappear: 0.010124828955797315}
  (machine_is_working m1): {appear: 0.0, disappear: 0.012186804066428233}
  (machine_is_working m2): {appear: 0.0, disappear: 0.03231233373257708}
  (machine_is_working m3): {appear: 0.0, disappear: 0.0805886988329324}
actions:
  (go_maintain_machine m1):
    success: 0.8187682397857493
    effects: {(machine_is_maintained m1): 0.8494573348489899}
  (go_maintain_machine m2):
    success: 0.8511988844119064
    effects: {(machine_is_maintained m2): 0.8969580647776997}
  (go_maintain_machine m3):
    success: 0.502806632958742
    effects: {(machine_is_maintained m3): 0.7886640561586756}
