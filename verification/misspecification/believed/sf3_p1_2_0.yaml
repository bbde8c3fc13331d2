# believed model of sf3/p1, σ = 2, draw 0, seed 0
facts:
  (machine_is_maintained m1): {appear: 0.026656513066582056, disappear: 0.012044772896531577}
  (machine_is_maintained m2): {appear: 0.039663721994893035, disappear: 0.06941109464170518}
  (machine_is_maintained m3): {appear: 0.0237059410126848, disappear: 0.03251696232000039}
  (machine_is_working m1): {appear: 0.0, disappear: 0.002834400502841385}
  (machine_is_working m2): {appear: 0.0, disappear: 0.5124333525140949}
  (machine_is_working m3): {appear: 0.0, disappear: 0.25936458959212855}
actions:
  (go_maintain_machine m1):
    success: 0.3323028897117794
    effects: {(machine_is_maintained m1): 0.9330602400640523}
  (go_maintain_machine m2):
    success: 0.7056252154974788
    effects: {(machine_is_maintained m2): 0.9789041580862298}
  (go_maintain_machine m3):
    success: 0.6575169110534386
    effects: {(machine_is_maintained m3): 0.9752990554506316}
