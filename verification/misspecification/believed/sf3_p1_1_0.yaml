# believed model of sf3/p1, σ = 1, draw 0, seed 0
facts:
  (machine_is_maintained m1): {appear: 0.0033035811218446397, disappear: 0.023291443611977686}
  (machine_is_maintained m2): {appear: 0.04919927364496913, disappear: 0.044801135286622676}
  (machine_is_maintained m3): {appear: 0.05864129599597009, disappear: 0.07868873197369836}
  (machine_is_working m1): {appear: 0.0, disappear: 0.06599166329248236}
  (machine_is_working m2): {appear: 0.0, disappear: 0.02504361134535173}
  (machine_is_working m3): {appear: 0.0, disappear: 0.06237762371417308}
actions:
  (go_maintain_machine m1):
    success: 0.7511534323062595
    effects: {(machine_is_maintained m1): 0.9273183942283307}
  (go_maintain_machine m2):
    success: 0.6518565225303053
    effects: {(machine_is_maintained m2): 0.8842436966704855}
  (go_maintain_machine m3):
    success: 0.7194793000528453
    effects: {(machine_is_maintained m3): 0.40521680100228263}
