# believed model of sf3/p1, σ = 0.5, draw 1, seed 0
facts:
  (machine_is_maintained m1): {appear: 0.005266831089037555, disappear: 0.003978802393936602}
  (machine_is_maintained m2): {appear: 0.01711188728750587, disappear: 0.04497061552117941}
  (machine_is_maintained m3): {appear: 0.025098295355131316, disappear: 0.018829412169042624}
  (machine_is_working m1): {appear: 0.0, disappear: 0.02501516107518704}
  (machine_is_working m2): {appear: 0.0, disappear: 0.06505737027218021}
  (machine_is_working m3): {appear: 0.0, disappear: 0.062377339019107456}
actions:
  (go_maintain_machine m1):
    success: 0.7590852677355927
    effects: {(machine_is_maintained m1): 0.7059599984042011}
  (go_maintain_machine m2):
    success: 0.5988455405948909
    effects: {(machine_is_maintained m2): 0.8072474166362857}
  (go_maintain_machine m3):
    success: 0.6744352615254748
    effects: {(machine_is_maintained m3): 0.8297931013039115}
