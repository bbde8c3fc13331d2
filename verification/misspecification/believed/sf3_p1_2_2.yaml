# believed model of sf3/p1, σ = 2, draw 2, seed 0
facts:
  (machine_is_maintained m1): {appear: 0.0002967888192633439, disappear: 0.01589155341470555}
  (machine_is_maintained m2): {appear: 0.0160695174196195, disappear: 0.004886042110105623}
  (machine_is_maintained m3): {appear: 0.0010744209204709453, disappear: 0.0061007395077906056}
  (machine_is_working m1): {appear: 0.0, disappear: 0.00037384834128996415}
  (machine_is_working m2): {appear: 0.0, disappear: 0.02375922519969279}
  (machine_is_working m3): {appear: 0.0, disappear: 0.009920705238731987}
actions:
  (go_maintain_machine m1):
    success: 0.7381231026828391
    effects: {(machine_is_maintained m1): 0.7574570705667688}
  (go_maintain_machine m2):
    success: 0.9935210611656022
    effects: {(machine_is_maintained m2): 0.9874693573931751}
  (go_maintain_machine m3):
    success: 0.6487762062900454
    effects: {(machine_is_maintained m3): 0.2429798378225246}
