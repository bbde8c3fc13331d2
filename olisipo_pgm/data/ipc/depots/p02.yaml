facts:
  (at crate0 depot0): {appear: 0.002, disappear: 0.013}
  (at crate0 distributor0): {appear: 0.002, disappear: 0.019}
  (at crate0 distributor1): {appear: 0.008, disappear: 0.019}
  (at crate1 depot0): {appear: 0.004, disappear: 0.012}
  (at crate1 distributor0): {appear: 0.009, disappear: 0.002}
  (at crate1 distributor1): {appear: 0.001, disappear: 0.014}
  (at crate2 depot0): {appear: 0.002, disappear: 0.001}
  (at crate2 distributor0): {appear: 0.004, disappear: 0.005}
  (at crate2 distributor1): {disappear: 0.004}
  (at crate3 depot0): {appear: 0.009, disappear: 0.019}
  (at crate3 distributor0): {appear: 0.001, disappear: 0.006}
  (at crate3 distributor1): {disappear: 0.01}
  (at truck0 depot0): {appear: 0.006, disappear: 0.004}
  (at truck0 distributor0): {appear: 0.003}
  (at truck1 depot0): {appear: 0.003, disappear: 0.003}
  (at truck1 distributor0): {appear: 0.005, disappear: 0.014}
  (at truck1 distributor1): {appear: 0.002, disappear: 0.01}
  (available hoist0): {appear: 0.008, disappear: 0.017}
  (available hoist1): {appear: 0.005, disappear: 0.003}
  (available hoist2): {appear: 0.003, disappear: 0.018}
  (clear crate0): {appear: 0.004, disappear: 0.006}
  (clear crate1): {appear: 0.01, disappear: 0.002}
  (clear crate2): {appear: 0.004, disappear: 0.016}
  (clear crate3): {appear: 0.004, disappear: 0.003}
  (clear pallet0): {appear: 0.005, disappear: 0.008}
  (clear pallet1): {appear: 0.002, disappear: 0.02}
  (clear pallet2): {appear: 0.006, disappear: 0.012}
  (in crate0 truck0): {appear: 0.001, disappear: 0.005}
  (in crate0 truck1): {appear: 0.004, disappear: 0.011}
  (in crate1 truck0): {disappear: 0.004}
  (in crate1 truck1): {appear: 0.007, disappear: 0.016}
  (in crate2 truck0): {appear: 0.008, disappear: 0.01}
  (in crate2 truck1): {appear: 0.006, disappear: 0.009}
  (in crate3 truck0): {appear: 0.002, disappear: 0.019}
  (in crate3 truck1): {appear: 0.001, disappear: 0.003}
  (lifting hoist0 crate0): {appear: 0.002, disappear: 0.012}
  (lifting hoist0 crate1): {appear: 0.001, disappear: 0.01}
  (lifting hoist0 crate2): {appear: 0.001, disappear: 0.002}
  (lifting hoist0 crate3): {appear: 0.004, disappear: 0.003}
  (lifting hoist1 crate0): {appear: 0.007, disappear: 0.009}
  (lifting hoist1 crate1): {appear: 0.005, disappear: 0.01}
  (lifting hoist1 crate2): {appear: 0.008}
  (lifting hoist1 crate3): {appear: 0.003, disappear: 0.014}
  (lifting hoist2 crate0): {appear: 0.009, disappear: 0.011}
  (lifting hoist2 crate1): {appear: 0.005, disappear: 0.001}
  (lifting hoist2 crate2): {appear: 0.01, disappear: 0.003}
  (lifting hoist2 crate3): {appear: 0.006, disappear: 0.017}
  (on crate0 crate0): {appear: 0.01, disappear: 0.019}
  (on crate0 crate1): {appear: 0.001, disappear: 0.013}
  (on crate0 crate2): {appear: 0.008, disappear: 0.009}
  (on crate0 crate3): {appear: 0.003, disappear: 0.007}
  (on crate0 pallet0): {appear: 0.003, disappear: 0.003}
  (on crate0 pallet1): {appear: 0.004, disappear: 0.002}
  (on crate0 pallet2): {appear: 0.01, disappear: 0.016}
  (on crate1 crate0): {appear: 0.002, disappear: 0.002}
  (on crate1 crate1): {appear: 0.007, disappear: 0.006}
  (on crate1 crate2): {appear: 0.007, disappear: 0.01}
  (on crate1 crate3): {appear: 0.001, disappear: 0.018}
  (on crate1 pallet0): {appear: 0.008, disappear: 0.001}
  (on crate1 pallet1): {appear: 0.008, disappear: 0.008}
  (on crate1 pallet2): {appear: 0.01, disappear: 0.011}
  (on crate2 crate0): {appear: 0.01, disappear: 0.007}
  (on crate2 crate1): {appear: 0.002, disappear: 0.008}
  (on crate2 crate2): {appear: 0.004, disappear: 0.001}
  (on crate2 crate3): {appear: 0.009, disappear: 0.001}
  (on crate2 pallet0): {disappear: 0.008}
  (on crate2 pallet1): {appear: 0.008, disappear: 0.017}
  (on crate2 pallet2): {appear: 0.002, disappear: 0.011}
  (on crate3 crate0): {appear: 0.009, disappear: 0.009}
  (on crate3 crate1): {disappear: 0.015}
  (on crate3 crate2): {appear: 0.009, disappear: 0.02}
  (on crate3 crate3): {appear: 0.005, disappear: 0.006}
  (on crate3 pallet0): {appear: 0.008, disappear: 0.015}
  (on crate3 pallet1): {appear: 0.01, disappear: 0.019}
  (on crate3 pallet2): {appear: 0.009, disappear: 0.001}
actions:
  (drive truck0 depot0 depot0):
    success: 0.934
    effects: {(at truck0 depot0): 0.985}
  (drive truck0 depot0 distributor0):
    success: 0.906
    effects: {(at truck0 depot0): 0.974, (at truck0 distributor0): 0.974}
  (drive truck0 depot0 distributor1):
    success: 0.949
    effects: {(at truck0 depot0): 0.987, (at truck0 distributor1): 0.987}
  (drive truck0 distributor0 depot0):
    success: 0.91
    effects: {(at truck0 distributor0): 0.987, (at truck0 depot0): 0.987}
  (drive truck0 distributor0 distributor0):
    success: 0.976
    effects: {(at truck0 distributor0): 0.983}
  (drive truck0 distributor0 distributor1):
    success: 0.943
    effects: {(at truck0 distributor0): 0.99, (at truck0 distributor1): 0.99}
  (drive truck0 distributor1 depot0):
    success: 0.924
    effects: {(at truck0 distributor1): 0.976, (at truck0 depot0): 0.976}
  (drive truck0 distributor1 distributor0):
    success: 0.933
    effects: {(at truck0 distributor1): 0.971, (at truck0 distributor0): 0.971}
  (drive truck0 distributor1 distributor1):
    success: 0.945
    effects: {(at truck0 distributor1): 0.989}
  (drive truck1 depot0 depot0):
    success: 0.91
    effects: {(at truck1 depot0): 0.989}
  (drive truck1 depot0 distributor0):
    success: 0.944
    effects: {(at truck1 depot0): 0.998, (at truck1 distributor0): 0.998}
  (drive truck1 depot0 distributor1):
    success: 0.902
    effects: {(at truck1 depot0): 0.998, (at truck1 distributor1): 0.998}
  (drive truck1 distributor0 depot0):
    success: 0.949
    effects: {(at truck1 distributor0): 0.958, (at truck1 depot0): 0.958}
  (drive truck1 distributor0 distributor0):
    success: 0.957
    effects: {(at truck1 distributor0): 0.988}
  (drive truck1 distributor0 distributor1):
    success: 0.961
    effects: {(at truck1 distributor0): 0.953, (at truck1 distributor1): 0.953}
  (drive truck1 distributor1 depot0):
    success: 0.968
    effects: {(at truck1 distributor1): 0.976, (at truck1 depot0): 0.976}
  (drive truck1 distributor1 distributor0):
    success: 0.939
    effects: {(at truck1 distributor1): 0.959, (at truck1 distributor0): 0.959}
  (drive truck1 distributor1 distributor1):
    success: 0.962
    effects: {(at truck1 distributor1): 0.997}
  (drop hoist0 crate0 crate0 depot0):
    success: 0.908
    effects: {(at crate0 depot0): 0.997, (available hoist0): 0.978, (clear crate0): 0.97,
      (lifting hoist0 crate0): 0.985, (on crate0 crate0): 0.992}
  (drop hoist0 crate0 crate0 distributor0):
    success: 0.949
    effects: {(at crate0 distributor0): 0.965, (available hoist0): 0.951, (clear crate0): 0.991,
      (lifting hoist0 crate0): 0.95, (on crate0 crate0): 0.979}
  (drop hoist0 crate0 crate0 distributor1):
    success: 0.933
    effects: {(at crate0 distributor1): 0.953, (available hoist0): 0.954, (clear crate0): 0.958,
      (lifting hoist0 crate0): 0.997, (on crate0 crate0): 0.984}
  (drop hoist0 crate0 crate1 depot0):
    success: 0.941
    effects: {(at crate0 depot0): 0.965, (available hoist0): 0.983, (clear crate1): 0.956,
      (clear crate0): 0.956, (lifting hoist0 crate0): 0.978, (on crate0 crate1): 0.995}
  (drop hoist0 crate0 crate1 distributor0):
    success: 0.959
    effects: {(at crate0 distributor0): 0.97, (available hoist0): 0.956, (clear crate1): 0.953,
      (clear crate0): 0.953, (lifting hoist0 crate0): 0.982, (on crate0 crate1): 0.993}
  (drop hoist0 crate0 crate1 distributor1):
    success: 0.968
    effects: {(at crate0 distributor1): 0.95, (available hoist0): 0.986, (clear crate1): 0.965,
      (clear crate0): 0.965, (lifting hoist0 crate0): 0.988, (on crate0 crate1): 0.985}
  (drop hoist0 crate0 crate2 depot0):
    success: 0.972
    effects: {(at crate0 depot0): 0.97, (available hoist0): 0.99, (clear crate2): 0.989,
      (clear crate0): 0.989, (lifting hoist0 crate0): 0.994, (on crate0 crate2): 0.961}
  (drop hoist0 crate0 crate2 distributor0):
    success: 0.958
    effects: {(at crate0 distributor0): 0.99, (available hoist0): 0.999, (clear crate2): 0.96,
      (clear crate0): 0.96, (lifting hoist0 crate0): 0.965, (on crate0 crate2): 0.974}
  (drop hoist0 crate0 crate2 distributor1):
    success: 0.922
    effects: {(at crate0 distributor1): 0.985, (available hoist0): 0.97, (clear crate2): 0.976,
      (clear crate0): 0.976, (lifting hoist0 crate0): 0.992, (on crate0 crate2): 0.961}
  (drop hoist0 crate0 crate3 depot0):
    success: 0.924
    effects: {(at crate0 depot0): 0.952, (available hoist0): 0.991, (clear crate3): 0.975,
      (clear crate0): 0.975, (lifting hoist0 crate0): 0.964, (on crate0 crate3): 0.963}
  (drop hoist0 crate0 crate3 distributor0):
    success: 0.946
    effects: {(at crate0 distributor0): 0.988, (available hoist0): 0.999, (clear crate3): 0.959,
      (clear crate0): 0.959, (lifting hoist0 crate0): 0.977, (on crate0 crate3): 0.951}
  (drop hoist0 crate0 crate3 distributor1):
    success: 0.966
    effects: {(at crate0 distributor1): 0.986, (available hoist0): 0.988, (clear crate3): 0.974,
      (clear crate0): 0.974, (lifting hoist0 crate0): 0.972, (on crate0 crate3): 0.958}
  (drop hoist0 crate0 pallet0 depot0):
    success: 0.924
    effects: {(at crate0 depot0): 0.959, (available hoist0): 0.99, (clear pallet0): 0.969,
      (clear crate0): 0.969, (lifting hoist0 crate0): 0.958, (on crate0 pallet0): 0.961}
  (drop hoist0 crate0 pallet0 distributor0):
    success: 0.967
    effects: {(at crate0 distributor0): 0.988, (available hoist0): 0.954, (clear pallet0): 0.989,
      (clear crate0): 0.989, (lifting hoist0 crate0): 0.972, (on crate0 pallet0): 0.969}
  (drop hoist0 crate0 pallet0 distributor1):
    success: 0.915
    effects: {(at crate0 distributor1): 0.989, (available hoist0): 0.988, (clear pallet0): 0.998,
      (clear crate0): 0.998, (lifting hoist0 crate0): 0.967, (on crate0 pallet0): 0.975}
  (drop hoist0 crate0 pallet1 depot0):
    success: 0.935
    effects: {(at crate0 depot0): 0.983, (available hoist0): 0.97, (clear pallet1): 0.977,
      (clear crate0): 0.977, (lifting hoist0 crate0): 0.96, (on crate0 pallet1): 0.981}
  (drop hoist0 crate0 pallet1 distributor0):
    success: 0.914
    effects: {(at crate0 distributor0): 0.952, (available hoist0): 0.995, (clear pallet1): 0.971,
      (clear crate0): 0.971, (lifting hoist0 crate0): 0.956, (on crate0 pallet1): 0.978}
  (drop hoist0 crate0 pallet1 distributor1):
    success: 0.919
    effects: {(at crate0 distributor1): 0.975, (available hoist0): 0.971, (clear pallet1): 0.982,
      (clear crate0): 0.982, (lifting hoist0 crate0): 0.964, (on crate0 pallet1): 0.967}
  (drop hoist0 crate0 pallet2 depot0):
    success: 0.902
    effects: {(at crate0 depot0): 0.99, (available hoist0): 0.967, (clear pallet2): 0.96,
      (clear crate0): 0.96, (lifting hoist0 crate0): 0.983, (on crate0 pallet2): 0.98}
  (drop hoist0 crate0 pallet2 distributor0):
    success: 0.933
    effects: {(at crate0 distributor0): 0.975, (available hoist0): 0.983, (clear pallet2): 0.988,
      (clear crate0): 0.988, (lifting hoist0 crate0): 0.975, (on crate0 pallet2): 0.953}
  (drop hoist0 crate0 pallet2 distributor1):
    success: 0.974
    effects: {(at crate0 distributor1): 0.984, (available hoist0): 0.97, (clear pallet2): 0.997,
      (clear crate0): 0.997, (lifting hoist0 crate0): 0.966, (on crate0 pallet2): 0.981}
  (drop hoist0 crate1 crate0 depot0):
    success: 0.936
    effects: {(at crate1 depot0): 0.952, (available hoist0): 0.97, (clear crate0): 0.996,
      (clear crate1): 0.996, (lifting hoist0 crate1): 0.991, (on crate1 crate0): 0.973}
  (drop hoist0 crate1 crate0 distributor0):
    success: 0.951
    effects: {(at crate1 distributor0): 0.998, (available hoist0): 0.961, (clear crate0): 0.982,
      (clear crate1): 0.982, (lifting hoist0 crate1): 0.98, (on crate1 crate0): 0.991}
  (drop hoist0 crate1 crate0 distributor1):
    success: 0.952
    effects: {(at crate1 distributor1): 0.999, (available hoist0): 0.983, (clear crate0): 0.974,
      (clear crate1): 0.974, (lifting hoist0 crate1): 0.999, (on crate1 crate0): 0.953}
  (drop hoist0 crate1 crate1 depot0):
    success: 0.918
    effects: {(at crate1 depot0): 0.98, (available hoist0): 0.967, (clear crate1): 0.967,
      (lifting hoist0 crate1): 0.981, (on crate1 crate1): 0.981}
  (drop hoist0 crate1 crate1 distributor0):
    success: 0.929
    effects: {(at crate1 distributor0): 0.993, (available hoist0): 0.991, (clear crate1): 0.983,
      (lifting hoist0 crate1): 0.961, (on crate1 crate1): 0.984}
  (drop hoist0 crate1 crate1 distributor1):
    success: 0.97
    effects: {(at crate1 distributor1): 0.995, (available hoist0): 0.97, (clear crate1): 0.957,
      (lifting hoist0 crate1): 0.962, (on crate1 crate1): 0.988}
  (drop hoist0 crate1 crate2 depot0):
    success: 0.936
    effects: {(at crate1 depot0): 0.964, (available hoist0): 0.956, (clear crate2): 0.995,
      (clear crate1): 0.995, (lifting hoist0 crate1): 0.987, (on crate1 crate2): 0.968}
  (drop hoist0 crate1 crate2 distributor0):
    success: 0.904
    effects: {(at crate1 distributor0): 0.964, (available hoist0): 0.968, (clear crate2): 0.963,
      (clear crate1): 0.963, (lifting hoist0 crate1): 0.951, (on crate1 crate2): 0.991}
  (drop hoist0 crate1 crate2 distributor1):
    success: 0.936
    effects: {(at crate1 distributor1): 0.956, (clear crate2): 0.977, (clear crate1): 0.977,
      (lifting hoist0 crate1): 0.989, (on crate1 crate2): 0.951}
  (drop hoist0 crate1 crate3 depot0):
    success: 0.941
    effects: {(at crate1 depot0): 0.98, (available hoist0): 0.954, (clear crate3): 0.958,
      (clear crate1): 0.958, (lifting hoist0 crate1): 0.985, (on crate1 crate3): 0.97}
  (drop hoist0 crate1 crate3 distributor0):
    success: 0.922
    effects: {(at crate1 distributor0): 0.971, (available hoist0): 0.971, (clear crate3): 0.979,
      (clear crate1): 0.979, (lifting hoist0 crate1): 0.971, (on crate1 crate3): 0.975}
  (drop hoist0 crate1 crate3 distributor1):
    success: 0.922
    effects: {(at crate1 distributor1): 0.994, (available hoist0): 0.963, (clear crate3): 0.983,
      (clear crate1): 0.983, (lifting hoist0 crate1): 0.959, (on crate1 crate3): 0.963}
  (drop hoist0 crate1 pallet0 depot0):
    success: 0.928
    effects: {(at crate1 depot0): 0.954, (available hoist0): 0.997, (clear pallet0): 0.987,
      (clear crate1): 0.987, (lifting hoist0 crate1): 0.954, (on crate1 pallet0): 0.992}
  (drop hoist0 crate1 pallet0 distributor0):
    success: 0.943
    effects: {(at crate1 distributor0): 0.952, (available hoist0): 0.955, (clear pallet0): 0.981,
      (clear crate1): 0.981, (lifting hoist0 crate1): 0.971, (on crate1 pallet0): 0.975}
  (drop hoist0 crate1 pallet0 distributor1):
    success: 0.96
    effects: {(at crate1 distributor1): 0.998, (available hoist0): 0.962, (clear pallet0): 0.996,
      (clear crate1): 0.996, (lifting hoist0 crate1): 0.983, (on crate1 pallet0): 0.975}
  (drop hoist0 crate1 pallet1 depot0):
    success: 0.93
    effects: {(at crate1 depot0): 0.991, (available hoist0): 0.997, (clear pallet1): 0.959,
      (clear crate1): 0.959, (lifting hoist0 crate1): 0.961, (on crate1 pallet1): 0.994}
  (drop hoist0 crate1 pallet1 distributor0):
    success: 0.92
    effects: {(at crate1 distributor0): 0.998, (available hoist0): 0.952, (clear pallet1): 0.974,
      (clear crate1): 0.974, (lifting hoist0 crate1): 0.985, (on crate1 pallet1): 0.956}
  (drop hoist0 crate1 pallet1 distributor1):
    success: 0.973
    effects: {(at crate1 distributor1): 0.996, (available hoist0): 0.951, (clear pallet1): 0.973,
      (clear crate1): 0.973, (lifting hoist0 crate1): 0.967, (on crate1 pallet1): 0.977}
  (drop hoist0 crate1 pallet2 depot0):
    success: 0.971
    effects: {(at crate1 depot0): 0.978, (available hoist0): 0.993, (clear pallet2): 0.989,
      (clear crate1): 0.989, (lifting hoist0 crate1): 0.954, (on crate1 pallet2): 0.996}
  (drop hoist0 crate1 pallet2 distributor0):
    success: 0.901
    effects: {(at crate1 distributor0): 0.987, (available hoist0): 0.95, (clear pallet2): 0.958,
      (clear crate1): 0.958, (lifting hoist0 crate1): 0.96, (on crate1 pallet2): 0.95}
  (drop hoist0 crate1 pallet2 distributor1):
    success: 0.987
    effects: {(at crate1 distributor1): 0.995, (available hoist0): 0.992, (clear pallet2): 0.971,
      (clear crate1): 0.971, (lifting hoist0 crate1): 0.98, (on crate1 pallet2): 0.987}
  (drop hoist0 crate2 crate0 depot0):
    success: 0.917
    effects: {(at crate2 depot0): 0.978, (available hoist0): 0.968, (clear crate0): 0.954,
      (clear crate2): 0.954, (lifting hoist0 crate2): 0.979, (on crate2 crate0): 0.975}
  (drop hoist0 crate2 crate0 distributor0):
    success: 0.962
    effects: {(at crate2 distributor0): 0.955, (available hoist0): 0.964, (clear crate0): 0.975,
      (clear crate2): 0.975, (lifting hoist0 crate2): 0.951, (on crate2 crate0): 0.964}
  (drop hoist0 crate2 crate0 distributor1):
    success: 0.911
    effects: {(at crate2 distributor1): 0.985, (available hoist0): 0.958, (clear crate0): 0.962,
      (clear crate2): 0.962, (lifting hoist0 crate2): 0.972, (on crate2 crate0): 0.963}
  (drop hoist0 crate2 crate1 depot0):
    success: 0.919
    effects: {(at crate2 depot0): 0.959, (available hoist0): 0.992, (clear crate1): 0.988,
      (clear crate2): 0.988, (lifting hoist0 crate2): 0.994, (on crate2 crate1): 0.979}
  (drop hoist0 crate2 crate1 distributor0):
    success: 0.911
    effects: {(at crate2 distributor0): 0.971, (available hoist0): 0.966, (clear crate1): 0.987,
      (clear crate2): 0.987, (lifting hoist0 crate2): 0.99, (on crate2 crate1): 0.979}
  (drop hoist0 crate2 crate1 distributor1):
    success: 0.917
    effects: {(at crate2 distributor1): 0.963, (available hoist0): 0.999, (clear crate1): 0.978,
      (clear crate2): 0.978, (lifting hoist0 crate2): 0.967, (on crate2 crate1): 0.956}
  (drop hoist0 crate2 crate2 depot0):
    success: 0.901
    effects: {(at crate2 depot0): 0.966, (available hoist0): 0.97, (clear crate2): 0.962,
      (lifting hoist0 crate2): 0.964, (on crate2 crate2): 0.994}
  (drop hoist0 crate2 crate2 distributor0):
    success: 0.989
    effects: {(at crate2 distributor0): 0.978, (available hoist0): 0.984, (clear crate2): 0.999,
      (lifting hoist0 crate2): 0.989, (on crate2 crate2): 0.952}
  (drop hoist0 crate2 crate2 distributor1):
    success: 0.951
    effects: {(at crate2 distributor1): 0.988, (available hoist0): 0.953, (clear crate2): 0.989,
      (lifting hoist0 crate2): 0.96, (on crate2 crate2): 0.986}
  (drop hoist0 crate2 crate3 depot0):
    success: 0.936
    effects: {(at crate2 depot0): 0.986, (available hoist0): 0.998, (clear crate3): 0.962,
      (clear crate2): 0.962, (lifting hoist0 crate2): 0.988, (on crate2 crate3): 0.973}
  (drop hoist0 crate2 crate3 distributor0):
    success: 0.967
    effects: {(at crate2 distributor0): 0.976, (available hoist0): 0.976, (clear crate3): 0.988,
      (clear crate2): 0.988, (lifting hoist0 crate2): 0.956, (on crate2 crate3): 0.965}
  (drop hoist0 crate2 crate3 distributor1):
    success: 0.92
    effects: {(at crate2 distributor1): 0.966, (available hoist0): 0.956, (clear crate3): 0.961,
      (clear crate2): 0.961, (lifting hoist0 crate2): 0.978, (on crate2 crate3): 0.966}
  (drop hoist0 crate2 pallet0 depot0):
    success: 0.979
    effects: {(at crate2 depot0): 0.982, (available hoist0): 0.994, (clear pallet0): 0.988,
      (clear crate2): 0.988, (lifting hoist0 crate2): 0.991, (on crate2 pallet0): 0.956}
  (drop hoist0 crate2 pallet0 distributor0):
    success: 0.978
    effects: {(at crate2 distributor0): 0.968, (available hoist0): 0.985, (clear pallet0): 0.989,
      (clear crate2): 0.989, (lifting hoist0 crate2): 0.951, (on crate2 pallet0): 0.966}
  (drop hoist0 crate2 pallet0 distributor1):
    success: 0.949
    effects: {(at crate2 distributor1): 0.967, (available hoist0): 0.971, (clear pallet0): 0.989,
      (clear crate2): 0.989, (lifting hoist0 crate2): 0.958, (on crate2 pallet0): 0.996}
  (drop hoist0 crate2 pallet1 depot0):
    success: 0.988
    effects: {(at crate2 depot0): 0.962, (available hoist0): 0.989, (clear pallet1): 0.99,
      (clear crate2): 0.99, (lifting hoist0 crate2): 0.968, (on crate2 pallet1): 0.991}
  (drop hoist0 crate2 pallet1 distributor0):
    success: 0.913
    effects: {(at crate2 distributor0): 0.988, (available hoist0): 0.975, (clear pallet1): 0.956,
      (clear crate2): 0.956, (lifting hoist0 crate2): 0.975, (on crate2 pallet1): 0.968}
  (drop hoist0 crate2 pallet1 distributor1):
    success: 0.961
    effects: {(at crate2 distributor1): 0.975, (available hoist0): 0.996, (clear pallet1): 0.967,
      (clear crate2): 0.967, (on crate2 pallet1): 0.955}
  (drop hoist0 crate2 pallet2 depot0):
    success: 0.96
    effects: {(at crate2 depot0): 0.967, (available hoist0): 0.992, (clear pallet2): 0.95,
      (clear crate2): 0.95, (lifting hoist0 crate2): 0.958, (on crate2 pallet2): 0.966}
  (drop hoist0 crate2 pallet2 distributor0):
    success: 0.912
    effects: {(at crate2 distributor0): 0.964, (available hoist0): 0.97, (clear pallet2): 0.988,
      (clear crate2): 0.988, (lifting hoist0 crate2): 0.968, (on crate2 pallet2): 0.968}
  (drop hoist0 crate2 pallet2 distributor1):
    success: 0.94
    effects: {(at crate2 distributor1): 0.962, (available hoist0): 0.992, (clear pallet2): 0.968,
      (clear crate2): 0.968, (lifting hoist0 crate2): 0.971, (on crate2 pallet2): 0.967}
  (drop hoist0 crate3 crate0 depot0):
    success: 0.959
    effects: {(at crate3 depot0): 0.965, (available hoist0): 0.969, (clear crate0): 0.997,
      (clear crate3): 0.997, (lifting hoist0 crate3): 0.963, (on crate3 crate0): 0.969}
  (drop hoist0 crate3 crate0 distributor0):
    success: 0.916
    effects: {(at crate3 distributor0): 0.965, (available hoist0): 0.984, (clear crate0): 0.992,
      (clear crate3): 0.992, (lifting hoist0 crate3): 0.987, (on crate3 crate0): 0.986}
  (drop hoist0 crate3 crate0 distributor1):
    success: 0.988
    effects: {(at crate3 distributor1): 0.985, (available hoist0): 0.963, (clear crate0): 0.951,
      (clear crate3): 0.951, (lifting hoist0 crate3): 0.994, (on crate3 crate0): 0.99}
  (drop hoist0 crate3 crate1 depot0):
    success: 0.9
    effects: {(at crate3 depot0): 0.977, (available hoist0): 0.952, (clear crate1): 0.971,
      (clear crate3): 0.971, (lifting hoist0 crate3): 0.976, (on crate3 crate1): 0.955}
  (drop hoist0 crate3 crate1 distributor0):
    success: 0.958
    effects: {(at crate3 distributor0): 0.995, (available hoist0): 0.969, (clear crate1): 0.959,
      (clear crate3): 0.959, (lifting hoist0 crate3): 0.998, (on crate3 crate1): 0.963}
  (drop hoist0 crate3 crate1 distributor1):
    success: 0.907
    effects: {(at crate3 distributor1): 0.953, (available hoist0): 0.971, (clear crate1): 0.97,
      (clear crate3): 0.97, (lifting hoist0 crate3): 0.97, (on crate3 crate1): 0.95}
  (drop hoist0 crate3 crate2 depot0):
    success: 0.938
    effects: {(at crate3 depot0): 0.989, (available hoist0): 0.995, (clear crate2): 0.987,
      (clear crate3): 0.987, (lifting hoist0 crate3): 0.951, (on crate3 crate2): 0.995}
  (drop hoist0 crate3 crate2 distributor0):
    success: 0.961
    effects: {(at crate3 distributor0): 0.985, (available hoist0): 0.985, (clear crate2): 0.951,
      (clear crate3): 0.951, (lifting hoist0 crate3): 0.993, (on crate3 crate2): 0.989}
  (drop hoist0 crate3 crate2 distributor1):
    success: 0.972
    effects: {(at crate3 distributor1): 0.974, (available hoist0): 0.995, (clear crate2): 0.964,
      (clear crate3): 0.964, (lifting hoist0 crate3): 0.99, (on crate3 crate2): 0.998}
  (drop hoist0 crate3 crate3 depot0):
    success: 0.974
    effects: {(at crate3 depot0): 0.981, (available hoist0): 0.99, (clear crate3): 0.963,
      (lifting hoist0 crate3): 0.971, (on crate3 crate3): 0.956}
  (drop hoist0 crate3 crate3 distributor0):
    success: 0.931
    effects: {(at crate3 distributor0): 0.991, (available hoist0): 0.978, (clear crate3): 0.997,
      (lifting hoist0 crate3): 0.995, (on crate3 crate3): 0.98}
  (drop hoist0 crate3 crate3 distributor1):
    success: 0.968
    effects: {(at crate3 distributor1): 0.95, (available hoist0): 0.985, (clear crate3): 0.974,
      (lifting hoist0 crate3): 0.981, (on crate3 crate3): 0.954}
  (drop hoist0 crate3 pallet0 depot0):
    success: 0.913
    effects: {(at crate3 depot0): 0.962, (available hoist0): 0.975, (clear pallet0): 0.975,
      (clear crate3): 0.975, (lifting hoist0 crate3): 0.974, (on crate3 pallet0): 0.966}
  (drop hoist0 crate3 pallet0 distributor0):
    success: 0.978
    effects: {(at crate3 distributor0): 0.954, (available hoist0): 0.968, (clear pallet0): 0.979,
      (clear crate3): 0.979, (lifting hoist0 crate3): 0.981, (on crate3 pallet0): 0.998}
  (drop hoist0 crate3 pallet0 distributor1):
    success: 0.963
    effects: {(at crate3 distributor1): 0.971, (available hoist0): 0.997, (clear pallet0): 0.961,
      (clear crate3): 0.961, (lifting hoist0 crate3): 0.996, (on crate3 pallet0): 0.989}
  (drop hoist0 crate3 pallet1 depot0):
    success: 0.917
    effects: {(at crate3 depot0): 0.992, (available hoist0): 0.993, (clear pallet1): 0.982,
      (clear crate3): 0.982, (lifting hoist0 crate3): 0.963, (on crate3 pallet1): 0.973}
  (drop hoist0 crate3 pallet1 distributor0):
    success: 0.97
    effects: {(at crate3 distributor0): 0.974, (available hoist0): 0.984, (clear pallet1): 0.971,
      (clear crate3): 0.971, (lifting hoist0 crate3): 0.982, (on crate3 pallet1): 0.954}
  (drop hoist0 crate3 pallet1 distributor1):
    success: 0.903
    effects: {(at crate3 distributor1): 0.982, (available hoist0): 0.961, (clear pallet1): 0.951,
      (clear crate3): 0.951, (lifting hoist0 crate3): 0.989, (on crate3 pallet1): 0.978}
  (drop hoist0 crate3 pallet2 depot0):
    success: 0.972
    effects: {(at crate3 depot0): 0.99, (available hoist0): 0.96, (clear pallet2): 0.981,
      (clear crate3): 0.981, (lifting hoist0 crate3): 0.984, (on crate3 pallet2): 0.992}
  (drop hoist0 crate3 pallet2 distributor0):
    success: 0.972
    effects: {(at crate3 distributor0): 0.988, (available hoist0): 0.993, (clear pallet2): 0.991,
      (clear crate3): 0.991, (lifting hoist0 crate3): 0.982, (on crate3 pallet2): 0.971}
  (drop hoist0 crate3 pallet2 distributor1):
    success: 0.926
    effects: {(at crate3 distributor1): 0.956, (available hoist0): 0.954, (clear pallet2): 0.951,
      (clear crate3): 0.951, (lifting hoist0 crate3): 0.971, (on crate3 pallet2): 0.99}
  (drop hoist1 crate0 crate0 depot0):
    success: 0.986
    effects: {(at crate0 depot0): 0.955, (available hoist1): 0.998, (clear crate0): 0.965,
      (lifting hoist1 crate0): 0.998, (on crate0 crate0): 0.975}
  (drop hoist1 crate0 crate0 distributor0):
    success: 0.964
    effects: {(at crate0 distributor0): 0.959, (available hoist1): 0.962, (clear crate0): 0.952,
      (lifting hoist1 crate0): 0.977, (on crate0 crate0): 0.998}
  (drop hoist1 crate0 crate0 distributor1):
    success: 0.947
    effects: {(at crate0 distributor1): 0.996, (available hoist1): 0.989, (clear crate0): 0.992,
      (lifting hoist1 crate0): 0.997, (on crate0 crate0): 0.99}
  (drop hoist1 crate0 crate1 depot0):
    success: 0.939
    effects: {(at crate0 depot0): 0.955, (available hoist1): 0.983, (clear crate1): 0.974,
      (clear crate0): 0.974, (lifting hoist1 crate0): 0.963, (on crate0 crate1): 0.995}
  (drop hoist1 crate0 crate1 distributor0):
    success: 0.914
    effects: {(at crate0 distributor0): 0.975, (available hoist1): 0.964, (clear crate1): 0.969,
      (clear crate0): 0.969, (lifting hoist1 crate0): 0.967, (on crate0 crate1): 0.993}
  (drop hoist1 crate0 crate1 distributor1):
    success: 0.901
    effects: {(available hoist1): 0.953, (clear crate1): 0.994, (clear crate0): 0.994,
      (lifting hoist1 crate0): 0.96, (on crate0 crate1): 0.966}
  (drop hoist1 crate0 crate2 depot0):
    success: 0.958
    effects: {(at crate0 depot0): 0.984, (clear crate2): 0.97, (clear crate0): 0.97,
      (lifting hoist1 crate0): 0.987, (on crate0 crate2): 0.953}
  (drop hoist1 crate0 crate2 distributor0):
    success: 0.91
    effects: {(at crate0 distributor0): 0.951, (available hoist1): 0.995, (clear crate2): 0.995,
      (clear crate0): 0.995, (lifting hoist1 crate0): 0.985, (on crate0 crate2): 0.996}
  (drop hoist1 crate0 crate2 distributor1):
    success: 0.964
    effects: {(at crate0 distributor1): 0.985, (available hoist1): 0.976, (clear crate2): 0.992,
      (clear crate0): 0.992, (lifting hoist1 crate0): 0.978, (on crate0 crate2): 0.958}
  (drop hoist1 crate0 crate3 depot0):
    success: 0.927
    effects: {(at crate0 depot0): 0.978, (available hoist1): 0.976, (clear crate3): 0.99,
      (clear crate0): 0.99, (lifting hoist1 crate0): 0.994, (on crate0 crate3): 0.959}
  (drop hoist1 crate0 crate3 distributor0):
    success: 0.945
    effects: {(at crate0 distributor0): 0.975, (available hoist1): 0.952, (clear crate3): 0.998,
      (clear crate0): 0.998, (lifting hoist1 crate0): 0.966, (on crate0 crate3): 0.998}
  (drop hoist1 crate0 crate3 distributor1):
    success: 0.961
    effects: {(at crate0 distributor1): 0.995, (available hoist1): 0.976, (clear crate3): 0.993,
      (clear crate0): 0.993, (lifting hoist1 crate0): 0.956, (on crate0 crate3): 0.984}
  (drop hoist1 crate0 pallet0 depot0):
    success: 0.951
    effects: {(at crate0 depot0): 0.966, (available hoist1): 0.976, (clear pallet0): 0.964,
      (clear crate0): 0.964, (lifting hoist1 crate0): 0.988, (on crate0 pallet0): 0.991}
  (drop hoist1 crate0 pallet0 distributor0):
    success: 0.91
    effects: {(at crate0 distributor0): 0.987, (available hoist1): 0.976, (clear pallet0): 0.963,
      (clear crate0): 0.963, (lifting hoist1 crate0): 0.976, (on crate0 pallet0): 0.958}
  (drop hoist1 crate0 pallet0 distributor1):
    success: 0.956
    effects: {(at crate0 distributor1): 0.973, (available hoist1): 0.99, (clear pallet0): 0.984,
      (clear crate0): 0.984, (lifting hoist1 crate0): 0.974, (on crate0 pallet0): 0.992}
  (drop hoist1 crate0 pallet1 depot0):
    success: 0.978
    effects: {(at crate0 depot0): 0.975, (available hoist1): 0.967, (clear pallet1): 0.974,
      (clear crate0): 0.974, (lifting hoist1 crate0): 0.975, (on crate0 pallet1): 0.953}
  (drop hoist1 crate0 pallet1 distributor0):
    success: 0.951
    effects: {(at crate0 distributor0): 0.976, (available hoist1): 0.951, (clear pallet1): 0.96,
      (clear crate0): 0.96, (lifting hoist1 crate0): 0.978, (on crate0 pallet1): 0.996}
  (drop hoist1 crate0 pallet1 distributor1):
    success: 0.914
    effects: {(at crate0 distributor1): 0.96, (available hoist1): 0.985, (clear pallet1): 0.972,
      (clear crate0): 0.972, (lifting hoist1 crate0): 0.97, (on crate0 pallet1): 0.982}
  (drop hoist1 crate0 pallet2 depot0):
    success: 0.973
    effects: {(at crate0 depot0): 0.975, (available hoist1): 0.986, (clear pallet2): 0.992,
      (clear crate0): 0.992, (lifting hoist1 crate0): 0.999, (on crate0 pallet2): 0.979}
  (drop hoist1 crate0 pallet2 distributor0):
    success: 0.927
    effects: {(at crate0 distributor0): 0.983, (available hoist1): 0.978, (clear pallet2): 0.983,
      (clear crate0): 0.983, (lifting hoist1 crate0): 0.999, (on crate0 pallet2): 0.954}
  (drop hoist1 crate0 pallet2 distributor1):
    success: 0.982
    effects: {(at crate0 distributor1): 0.984, (available hoist1): 0.952, (clear pallet2): 0.985,
      (clear crate0): 0.985, (lifting hoist1 crate0): 0.956, (on crate0 pallet2): 0.951}
  (drop hoist1 crate1 crate0 depot0):
    success: 0.947
    effects: {(at crate1 depot0): 0.985, (available hoist1): 0.95, (clear crate0): 0.962,
      (clear crate1): 0.962, (lifting hoist1 crate1): 0.97, (on crate1 crate0): 0.979}
  (drop hoist1 crate1 crate0 distributor0):
    success: 0.929
    effects: {(at crate1 distributor0): 0.974, (available hoist1): 0.973, (clear crate0): 0.973,
      (clear crate1): 0.973, (lifting hoist1 crate1): 0.985, (on crate1 crate0): 0.992}
  (drop hoist1 crate1 crate0 distributor1):
    success: 0.98
    effects: {(at crate1 distributor1): 0.984, (available hoist1): 0.988, (clear crate0): 0.995,
      (clear crate1): 0.995, (lifting hoist1 crate1): 0.971, (on crate1 crate0): 0.977}
  (drop hoist1 crate1 crate1 depot0):
    success: 0.939
    effects: {(at crate1 depot0): 0.996, (available hoist1): 0.958, (clear crate1): 0.989,
      (lifting hoist1 crate1): 0.963, (on crate1 crate1): 0.97}
  (drop hoist1 crate1 crate1 distributor0):
    success: 0.921
    effects: {(at crate1 distributor0): 0.955, (available hoist1): 0.953, (clear crate1): 0.987,
      (lifting hoist1 crate1): 0.984, (on crate1 crate1): 0.975}
  (drop hoist1 crate1 crate1 distributor1):
    success: 0.942
    effects: {(at crate1 distributor1): 0.979, (available hoist1): 0.998, (clear crate1): 0.972,
      (lifting hoist1 crate1): 0.963, (on crate1 crate1): 0.984}
  (drop hoist1 crate1 crate2 depot0):
    success: 0.988
    effects: {(at crate1 depot0): 0.991, (available hoist1): 0.976, (clear crate2): 0.964,
      (clear crate1): 0.964, (lifting hoist1 crate1): 0.968, (on crate1 crate2): 0.992}
  (drop hoist1 crate1 crate2 distributor0):
    success: 0.938
    effects: {(at crate1 distributor0): 0.974, (available hoist1): 0.977, (clear crate2): 0.958,
      (clear crate1): 0.958, (lifting hoist1 crate1): 0.986, (on crate1 crate2): 0.982}
  (drop hoist1 crate1 crate2 distributor1):
    success: 0.917
    effects: {(at crate1 distributor1): 0.999, (available hoist1): 0.983, (clear crate2): 0.967,
      (clear crate1): 0.967, (lifting hoist1 crate1): 0.987, (on crate1 crate2): 0.954}
  (drop hoist1 crate1 crate3 depot0):
    success: 0.905
    effects: {(at crate1 depot0): 0.972, (available hoist1): 0.991, (clear crate3): 0.996,
      (clear crate1): 0.996, (lifting hoist1 crate1): 0.994, (on crate1 crate3): 0.963}
  (drop hoist1 crate1 crate3 distributor0):
    success: 0.986
    effects: {(at crate1 distributor0): 0.986, (available hoist1): 0.979, (clear crate3): 0.954,
      (clear crate1): 0.954, (lifting hoist1 crate1): 0.986, (on crate1 crate3): 0.999}
  (drop hoist1 crate1 crate3 distributor1):
    success: 0.98
    effects: {(at crate1 distributor1): 0.997, (available hoist1): 0.982, (clear crate3): 0.951,
      (clear crate1): 0.951, (lifting hoist1 crate1): 0.966, (on crate1 crate3): 0.977}
  (drop hoist1 crate1 pallet0 depot0):
    success: 0.951
    effects: {(at crate1 depot0): 0.981, (available hoist1): 0.962, (clear pallet0): 0.971,
      (clear crate1): 0.971, (lifting hoist1 crate1): 0.962, (on crate1 pallet0): 0.984}
  (drop hoist1 crate1 pallet0 distributor0):
    success: 0.904
    effects: {(at crate1 distributor0): 0.983, (available hoist1): 0.972, (clear pallet0): 0.977,
      (clear crate1): 0.977, (lifting hoist1 crate1): 0.961, (on crate1 pallet0): 0.99}
  (drop hoist1 crate1 pallet0 distributor1):
    success: 0.938
    effects: {(at crate1 distributor1): 0.955, (available hoist1): 0.959, (clear pallet0): 0.969,
      (clear crate1): 0.969, (lifting hoist1 crate1): 0.965, (on crate1 pallet0): 0.99}
  (drop hoist1 crate1 pallet1 depot0):
    success: 0.944
    effects: {(at crate1 depot0): 0.968, (available hoist1): 0.965, (clear pallet1): 0.991,
      (clear crate1): 0.991, (lifting hoist1 crate1): 0.981, (on crate1 pallet1): 0.995}
  (drop hoist1 crate1 pallet1 distributor0):
    success: 0.94
    effects: {(at crate1 distributor0): 0.993, (available hoist1): 0.989, (clear pallet1): 0.987,
      (clear crate1): 0.987, (lifting hoist1 crate1): 0.962, (on crate1 pallet1): 0.951}
  (drop hoist1 crate1 pallet1 distributor1):
    success: 0.951
    effects: {(at crate1 distributor1): 0.97, (available hoist1): 0.999, (clear pallet1): 0.966,
      (clear crate1): 0.966, (on crate1 pallet1): 0.985}
  (drop hoist1 crate1 pallet2 depot0):
    success: 0.983
    effects: {(at crate1 depot0): 0.966, (available hoist1): 0.999, (clear pallet2): 0.976,
      (clear crate1): 0.976, (lifting hoist1 crate1): 0.953, (on crate1 pallet2): 0.984}
  (drop hoist1 crate1 pallet2 distributor0):
    success: 0.929
    effects: {(at crate1 distributor0): 0.994, (available hoist1): 0.975, (clear pallet2): 0.971,
      (clear crate1): 0.971, (lifting hoist1 crate1): 0.97, (on crate1 pallet2): 0.964}
  (drop hoist1 crate1 pallet2 distributor1):
    success: 0.983
    effects: {(at crate1 distributor1): 0.98, (available hoist1): 0.98, (clear pallet2): 0.989,
      (clear crate1): 0.989, (lifting hoist1 crate1): 0.951, (on crate1 pallet2): 0.952}
  (drop hoist1 crate2 crate0 depot0):
    success: 0.915
    effects: {(at crate2 depot0): 0.957, (available hoist1): 0.957, (clear crate0): 0.969,
      (clear crate2): 0.969, (lifting hoist1 crate2): 0.985, (on crate2 crate0): 0.962}
  (drop hoist1 crate2 crate0 distributor0):
    success: 0.914
    effects: {(at crate2 distributor0): 0.979, (available hoist1): 0.992, (clear crate0): 0.976,
      (clear crate2): 0.976, (lifting hoist1 crate2): 0.957, (on crate2 crate0): 0.996}
  (drop hoist1 crate2 crate0 distributor1):
    success: 0.988
    effects: {(at crate2 distributor1): 0.963, (available hoist1): 0.972, (clear crate0): 0.959,
      (clear crate2): 0.959, (lifting hoist1 crate2): 0.951, (on crate2 crate0): 0.973}
  (drop hoist1 crate2 crate1 depot0):
    success: 0.99
    effects: {(at crate2 depot0): 0.976, (available hoist1): 0.954, (clear crate1): 0.97,
      (clear crate2): 0.97, (lifting hoist1 crate2): 0.984, (on crate2 crate1): 0.959}
  (drop hoist1 crate2 crate1 distributor0):
    success: 0.979
    effects: {(at crate2 distributor0): 0.988, (available hoist1): 0.984, (clear crate1): 0.989,
      (clear crate2): 0.989, (lifting hoist1 crate2): 0.979, (on crate2 crate1): 0.99}
  (drop hoist1 crate2 crate1 distributor1):
    success: 0.989
    effects: {(at crate2 distributor1): 0.994, (available hoist1): 0.962, (clear crate1): 0.977,
      (clear crate2): 0.977, (lifting hoist1 crate2): 0.998, (on crate2 crate1): 0.973}
  (drop hoist1 crate2 crate2 depot0):
    success: 0.959
    effects: {(at crate2 depot0): 0.96, (available hoist1): 0.971, (clear crate2): 0.964,
      (lifting hoist1 crate2): 0.96, (on crate2 crate2): 0.972}
  (drop hoist1 crate2 crate2 distributor0):
    success: 0.931
    effects: {(at crate2 distributor0): 0.975, (available hoist1): 0.974, (clear crate2): 0.995,
      (lifting hoist1 crate2): 0.969, (on crate2 crate2): 0.959}
  (drop hoist1 crate2 crate2 distributor1):
    success: 0.92
    effects: {(at crate2 distributor1): 0.955, (available hoist1): 0.969, (clear crate2): 0.96,
      (lifting hoist1 crate2): 0.998, (on crate2 crate2): 0.964}
  (drop hoist1 crate2 crate3 depot0):
    success: 0.932
    effects: {(at crate2 depot0): 0.994, (available hoist1): 0.991, (clear crate3): 0.969,
      (clear crate2): 0.969, (lifting hoist1 crate2): 0.955, (on crate2 crate3): 0.981}
  (drop hoist1 crate2 crate3 distributor0):
    success: 0.911
    effects: {(at crate2 distributor0): 0.982, (available hoist1): 0.998, (clear crate3): 0.958,
      (clear crate2): 0.958, (lifting hoist1 crate2): 0.973, (on crate2 crate3): 0.955}
  (drop hoist1 crate2 crate3 distributor1):
    success: 0.938
    effects: {(at crate2 distributor1): 0.965, (available hoist1): 0.966, (clear crate3): 0.968,
      (clear crate2): 0.968, (lifting hoist1 crate2): 0.991, (on crate2 crate3): 0.952}
  (drop hoist1 crate2 pallet0 depot0):
    success: 0.982
    effects: {(at crate2 depot0): 0.983, (available hoist1): 0.953, (clear pallet0): 0.971,
      (clear crate2): 0.971, (lifting hoist1 crate2): 0.976, (on crate2 pallet0): 0.983}
  (drop hoist1 crate2 pallet0 distributor0):
    success: 0.955
    effects: {(at crate2 distributor0): 0.958, (available hoist1): 0.97, (clear pallet0): 0.999,
      (clear crate2): 0.999, (lifting hoist1 crate2): 0.961, (on crate2 pallet0): 0.98}
  (drop hoist1 crate2 pallet0 distributor1):
    success: 0.973
    effects: {(at crate2 distributor1): 0.996, (available hoist1): 0.972, (clear pallet0): 0.988,
      (clear crate2): 0.988, (lifting hoist1 crate2): 0.956, (on crate2 pallet0): 0.963}
  (drop hoist1 crate2 pallet1 depot0):
    success: 0.903
    effects: {(at crate2 depot0): 0.961, (available hoist1): 0.972, (clear pallet1): 0.984,
      (clear crate2): 0.984, (lifting hoist1 crate2): 0.993, (on crate2 pallet1): 0.961}
  (drop hoist1 crate2 pallet1 distributor0):
    success: 0.913
    effects: {(at crate2 distributor0): 0.973, (available hoist1): 0.964, (clear pallet1): 0.997,
      (clear crate2): 0.997, (lifting hoist1 crate2): 0.987, (on crate2 pallet1): 0.97}
  (drop hoist1 crate2 pallet1 distributor1):
    success: 0.937
    effects: {(at crate2 distributor1): 0.989, (available hoist1): 0.996, (clear pallet1): 0.977,
      (clear crate2): 0.977, (lifting hoist1 crate2): 0.962, (on crate2 pallet1): 0.955}
  (drop hoist1 crate2 pallet2 depot0):
    success: 0.966
    effects: {(at crate2 depot0): 0.994, (available hoist1): 0.962, (clear pallet2): 0.967,
      (clear crate2): 0.967, (lifting hoist1 crate2): 0.985, (on crate2 pallet2): 0.989}
  (drop hoist1 crate2 pallet2 distributor0):
    success: 0.949
    effects: {(at crate2 distributor0): 0.989, (available hoist1): 0.979, (clear pallet2): 0.955,
      (clear crate2): 0.955, (lifting hoist1 crate2): 0.966, (on crate2 pallet2): 0.956}
  (drop hoist1 crate2 pallet2 distributor1):
    success: 0.937
    effects: {(at crate2 distributor1): 0.999, (available hoist1): 0.959, (clear pallet2): 0.995,
      (clear crate2): 0.995, (lifting hoist1 crate2): 0.961, (on crate2 pallet2): 0.976}
  (drop hoist1 crate3 crate0 depot0):
    success: 0.922
    effects: {(at crate3 depot0): 0.991, (available hoist1): 0.992, (clear crate0): 0.956,
      (clear crate3): 0.956, (lifting hoist1 crate3): 0.995, (on crate3 crate0): 0.997}
  (drop hoist1 crate3 crate0 distributor0):
    success: 0.979
    effects: {(at crate3 distributor0): 0.958, (available hoist1): 0.994, (clear crate0): 0.978,
      (clear crate3): 0.978, (lifting hoist1 crate3): 0.976, (on crate3 crate0): 0.954}
  (drop hoist1 crate3 crate0 distributor1):
    success: 0.921
    effects: {(at crate3 distributor1): 0.982, (available hoist1): 0.954, (clear crate0): 0.968,
      (clear crate3): 0.968, (lifting hoist1 crate3): 0.99, (on crate3 crate0): 0.975}
  (drop hoist1 crate3 crate1 depot0):
    success: 0.961
    effects: {(at crate3 depot0): 0.993, (available hoist1): 0.972, (clear crate1): 0.976,
      (clear crate3): 0.976, (lifting hoist1 crate3): 0.979, (on crate3 crate1): 0.966}
  (drop hoist1 crate3 crate1 distributor0):
    success: 0.957
    effects: {(at crate3 distributor0): 0.981, (available hoist1): 0.962, (clear crate1): 0.973,
      (clear crate3): 0.973, (lifting hoist1 crate3): 0.955, (on crate3 crate1): 0.984}
  (drop hoist1 crate3 crate1 distributor1):
    success: 0.967
    effects: {(at crate3 distributor1): 0.952, (available hoist1): 0.982, (clear crate1): 0.986,
      (clear crate3): 0.986, (lifting hoist1 crate3): 0.962, (on crate3 crate1): 0.968}
  (drop hoist1 crate3 crate2 depot0):
    success: 0.97
    effects: {(at crate3 depot0): 0.992, (available hoist1): 0.965, (clear crate2): 0.998,
      (clear crate3): 0.998, (lifting hoist1 crate3): 0.973, (on crate3 crate2): 0.952}
  (drop hoist1 crate3 crate2 distributor0):
    success: 0.972
    effects: {(at crate3 distributor0): 0.956, (available hoist1): 0.952, (clear crate2): 0.999,
      (clear crate3): 0.999, (lifting hoist1 crate3): 0.992, (on crate3 crate2): 0.974}
  (drop hoist1 crate3 crate2 distributor1):
    success: 0.974
    effects: {(at crate3 distributor1): 0.961, (available hoist1): 0.964, (clear crate2): 0.969,
      (clear crate3): 0.969, (lifting hoist1 crate3): 0.962, (on crate3 crate2): 0.956}
  (drop hoist1 crate3 crate3 depot0):
    success: 0.957
    effects: {(at crate3 depot0): 0.999, (available hoist1): 0.953, (clear crate3): 0.972,
      (lifting hoist1 crate3): 0.961, (on crate3 crate3): 0.978}
  (drop hoist1 crate3 crate3 distributor0):
    success: 0.932
    effects: {(at crate3 distributor0): 0.967, (available hoist1): 0.972, (clear crate3): 0.963,
      (lifting hoist1 crate3): 0.976, (on crate3 crate3): 0.989}
  (drop hoist1 crate3 crate3 distributor1):
    success: 0.911
    effects: {(at crate3 distributor1): 0.95, (available hoist1): 0.979, (clear crate3): 0.971,
      (lifting hoist1 crate3): 0.969, (on crate3 crate3): 0.99}
  (drop hoist1 crate3 pallet0 depot0):
    success: 0.929
    effects: {(at crate3 depot0): 0.964, (available hoist1): 0.999, (clear pallet0): 0.999,
      (clear crate3): 0.999, (lifting hoist1 crate3): 0.958, (on crate3 pallet0): 0.993}
  (drop hoist1 crate3 pallet0 distributor0):
    success: 0.911
    effects: {(at crate3 distributor0): 0.981, (available hoist1): 0.953, (clear pallet0): 0.963,
      (clear crate3): 0.963, (lifting hoist1 crate3): 0.989, (on crate3 pallet0): 0.951}
  (drop hoist1 crate3 pallet0 distributor1):
    success: 0.957
    effects: {(at crate3 distributor1): 0.976, (available hoist1): 0.973, (clear pallet0): 0.957,
      (clear crate3): 0.957, (lifting hoist1 crate3): 0.969, (on crate3 pallet0): 0.984}
  (drop hoist1 crate3 pallet1 depot0):
    success: 0.912
    effects: {(at crate3 depot0): 0.956, (available hoist1): 0.955, (clear pallet1): 0.972,
      (clear crate3): 0.972, (lifting hoist1 crate3): 0.966, (on crate3 pallet1): 0.972}
  (drop hoist1 crate3 pallet1 distributor0):
    success: 0.966
    effects: {(at crate3 distributor0): 0.96, (available hoist1): 0.967, (clear pallet1): 0.992,
      (clear crate3): 0.992, (lifting hoist1 crate3): 0.987, (on crate3 pallet1): 0.97}
  (drop hoist1 crate3 pallet1 distributor1):
    success: 0.979
    effects: {(at crate3 distributor1): 0.982, (available hoist1): 0.978, (clear pallet1): 0.973,
      (clear crate3): 0.973, (lifting hoist1 crate3): 0.975, (on crate3 pallet1): 0.996}
  (drop hoist1 crate3 pallet2 depot0):
    success: 0.932
    effects: {(available hoist1): 0.996, (clear pallet2): 0.961, (clear crate3): 0.961,
      (lifting hoist1 crate3): 0.991, (on crate3 pallet2): 0.974}
  (drop hoist1 crate3 pallet2 distributor0):
    success: 0.915
    effects: {(at crate3 distributor0): 0.966, (available hoist1): 0.974, (clear pallet2): 0.978,
      (clear crate3): 0.978, (lifting hoist1 crate3): 0.997, (on crate3 pallet2): 0.981}
  (drop hoist1 crate3 pallet2 distributor1):
    success: 0.96
    effects: {(at crate3 distributor1): 0.994, (available hoist1): 0.992, (clear pallet2): 0.978,
      (clear crate3): 0.978, (lifting hoist1 crate3): 0.979, (on crate3 pallet2): 0.974}
  (drop hoist2 crate0 crate0 depot0):
    success: 0.987
    effects: {(at crate0 depot0): 0.976, (available hoist2): 0.966, (clear crate0): 0.988,
      (lifting hoist2 crate0): 0.977, (on crate0 crate0): 0.969}
  (drop hoist2 crate0 crate0 distributor0):
    success: 0.932
    effects: {(at crate0 distributor0): 0.97, (available hoist2): 0.985, (clear crate0): 0.961,
      (lifting hoist2 crate0): 0.97, (on crate0 crate0): 0.997}
  (drop hoist2 crate0 crate0 distributor1):
    success: 0.981
    effects: {(at crate0 distributor1): 0.968, (available hoist2): 0.99, (clear crate0): 0.984,
      (lifting hoist2 crate0): 0.959, (on crate0 crate0): 0.982}
  (drop hoist2 crate0 crate1 depot0):
    success: 0.98
    effects: {(at crate0 depot0): 0.999, (available hoist2): 0.965, (clear crate1): 0.997,
      (clear crate0): 0.997, (lifting hoist2 crate0): 0.982, (on crate0 crate1): 0.977}
  (drop hoist2 crate0 crate1 distributor0):
    success: 0.953
    effects: {(at crate0 distributor0): 0.955, (available hoist2): 0.989, (clear crate1): 0.968,
      (clear crate0): 0.968, (lifting hoist2 crate0): 0.954, (on crate0 crate1): 0.972}
  (drop hoist2 crate0 crate1 distributor1):
    success: 0.982
    effects: {(at crate0 distributor1): 0.961, (available hoist2): 0.963, (clear crate1): 0.959,
      (clear crate0): 0.959, (lifting hoist2 crate0): 0.975, (on crate0 crate1): 0.994}
  (drop hoist2 crate0 crate2 depot0):
    success: 0.954
    effects: {(at crate0 depot0): 0.999, (available hoist2): 0.991, (clear crate2): 0.993,
      (clear crate0): 0.993, (lifting hoist2 crate0): 0.951, (on crate0 crate2): 0.971}
  (drop hoist2 crate0 crate2 distributor0):
    success: 0.926
    effects: {(at crate0 distributor0): 0.965, (available hoist2): 0.955, (clear crate2): 0.978,
      (clear crate0): 0.978, (lifting hoist2 crate0): 0.96, (on crate0 crate2): 0.97}
  (drop hoist2 crate0 crate2 distributor1):
    success: 0.964
    effects: {(at crate0 distributor1): 0.995, (available hoist2): 0.986, (clear crate2): 0.999,
      (clear crate0): 0.999, (lifting hoist2 crate0): 0.965, (on crate0 crate2): 0.985}
  (drop hoist2 crate0 crate3 depot0):
    success: 0.952
    effects: {(at crate0 depot0): 0.955, (available hoist2): 0.977, (clear crate3): 0.978,
      (clear crate0): 0.978, (lifting hoist2 crate0): 0.971, (on crate0 crate3): 0.994}
  (drop hoist2 crate0 crate3 distributor0):
    success: 0.981
    effects: {(at crate0 distributor0): 0.952, (clear crate3): 0.981, (clear crate0): 0.981,
      (lifting hoist2 crate0): 0.959, (on crate0 crate3): 0.963}
  (drop hoist2 crate0 crate3 distributor1):
    success: 0.947
    effects: {(at crate0 distributor1): 0.952, (available hoist2): 0.978, (clear crate3): 0.96,
      (clear crate0): 0.96, (lifting hoist2 crate0): 0.993, (on crate0 crate3): 0.985}
  (drop hoist2 crate0 pallet0 depot0):
    success: 0.909
    effects: {(at crate0 depot0): 0.986, (available hoist2): 0.999, (clear pallet0): 0.981,
      (clear crate0): 0.981, (lifting hoist2 crate0): 0.957, (on crate0 pallet0): 0.954}
  (drop hoist2 crate0 pallet0 distributor0):
    success: 0.936
    effects: {(at crate0 distributor0): 0.998, (available hoist2): 0.981, (clear pallet0): 0.974,
      (clear crate0): 0.974, (lifting hoist2 crate0): 0.966, (on crate0 pallet0): 0.986}
  (drop hoist2 crate0 pallet0 distributor1):
    success: 0.952
    effects: {(at crate0 distributor1): 0.997, (available hoist2): 0.963, (clear pallet0): 0.981,
      (clear crate0): 0.981, (lifting hoist2 crate0): 0.979, (on crate0 pallet0): 0.965}
  (drop hoist2 crate0 pallet1 depot0):
    success: 0.955
    effects: {(at crate0 depot0): 0.962, (available hoist2): 0.955, (clear pallet1): 0.982,
      (clear crate0): 0.982, (lifting hoist2 crate0): 0.964, (on crate0 pallet1): 0.999}
  (drop hoist2 crate0 pallet1 distributor0):
    success: 0.917
    effects: {(at crate0 distributor0): 0.956, (available hoist2): 0.968, (clear pallet1): 0.963,
      (clear crate0): 0.963, (lifting hoist2 crate0): 0.971, (on crate0 pallet1): 0.979}
  (drop hoist2 crate0 pallet1 distributor1):
    success: 0.971
    effects: {(at crate0 distributor1): 0.964, (available hoist2): 0.951, (clear pallet1): 0.979,
      (clear crate0): 0.979, (lifting hoist2 crate0): 0.955, (on crate0 pallet1): 0.984}
  (drop hoist2 crate0 pallet2 depot0):
    success: 0.916
    effects: {(at crate0 depot0): 0.984, (available hoist2): 0.98, (clear pallet2): 0.978,
      (clear crate0): 0.978, (lifting hoist2 crate0): 0.993, (on crate0 pallet2): 0.98}
  (drop hoist2 crate0 pallet2 distributor0):
    success: 0.939
    effects: {(at crate0 distributor0): 0.979, (available hoist2): 0.978, (clear pallet2): 0.958,
      (clear crate0): 0.958, (lifting hoist2 crate0): 0.953, (on crate0 pallet2): 0.992}
  (drop hoist2 crate0 pallet2 distributor1):
    success: 0.907
    effects: {(at crate0 distributor1): 0.998, (available hoist2): 0.97, (clear pallet2): 0.974,
      (clear crate0): 0.974, (lifting hoist2 crate0): 0.98, (on crate0 pallet2): 0.988}
  (drop hoist2 crate1 crate0 depot0):
    success: 0.986
    effects: {(at crate1 depot0): 0.988, (available hoist2): 0.97, (clear crate0): 0.979,
      (clear crate1): 0.979, (lifting hoist2 crate1): 0.969, (on crate1 crate0): 0.998}
  (drop hoist2 crate1 crate0 distributor0):
    success: 0.957
    effects: {(at crate1 distributor0): 0.997, (available hoist2): 0.966, (clear crate0): 0.993,
      (clear crate1): 0.993, (lifting hoist2 crate1): 0.964}
  (drop hoist2 crate1 crate0 distributor1):
    success: 0.956
    effects: {(at crate1 distributor1): 0.992, (available hoist2): 0.981, (clear crate0): 0.958,
      (clear crate1): 0.958, (lifting hoist2 crate1): 0.981, (on crate1 crate0): 0.988}
  (drop hoist2 crate1 crate1 depot0):
    success: 0.987
    effects: {(at crate1 depot0): 0.994, (available hoist2): 0.963, (clear crate1): 0.959,
      (lifting hoist2 crate1): 0.979, (on crate1 crate1): 0.971}
  (drop hoist2 crate1 crate1 distributor0):
    success: 0.969
    effects: {(at crate1 distributor0): 0.958, (available hoist2): 0.956, (clear crate1): 0.96,
      (lifting hoist2 crate1): 0.951, (on crate1 crate1): 0.988}
  (drop hoist2 crate1 crate1 distributor1):
    success: 0.978
    effects: {(at crate1 distributor1): 0.977, (available hoist2): 0.989, (lifting hoist2 crate1): 0.998,
      (on crate1 crate1): 0.951}
  (drop hoist2 crate1 crate2 depot0):
    success: 0.905
    effects: {(at crate1 depot0): 0.982, (available hoist2): 0.975, (clear crate2): 0.993,
      (clear crate1): 0.993, (lifting hoist2 crate1): 0.964, (on crate1 crate2): 0.95}
  (drop hoist2 crate1 crate2 distributor0):
    success: 0.918
    effects: {(at crate1 distributor0): 0.99, (available hoist2): 0.991, (clear crate2): 0.998,
      (clear crate1): 0.998, (lifting hoist2 crate1): 0.995, (on crate1 crate2): 0.999}
  (drop hoist2 crate1 crate2 distributor1):
    success: 0.939
    effects: {(at crate1 distributor1): 0.964, (available hoist2): 0.997, (clear crate2): 0.953,
      (clear crate1): 0.953, (lifting hoist2 crate1): 0.982, (on crate1 crate2): 0.974}
  (drop hoist2 crate1 crate3 depot0):
    success: 0.958
    effects: {(at crate1 depot0): 0.954, (available hoist2): 0.973, (clear crate3): 0.988,
      (clear crate1): 0.988, (lifting hoist2 crate1): 0.973, (on crate1 crate3): 0.97}
  (drop hoist2 crate1 crate3 distributor0):
    success: 0.908
    effects: {(at crate1 distributor0): 0.98, (available hoist2): 0.998, (clear crate3): 0.954,
      (clear crate1): 0.954, (lifting hoist2 crate1): 0.978, (on crate1 crate3): 0.983}
  (drop hoist2 crate1 crate3 distributor1):
    success: 0.92
    effects: {(at crate1 distributor1): 0.964, (available hoist2): 0.982, (clear crate3): 0.986,
      (clear crate1): 0.986, (lifting hoist2 crate1): 0.957, (on crate1 crate3): 0.97}
  (drop hoist2 crate1 pallet0 depot0):
    success: 0.961
    effects: {(at crate1 depot0): 0.952, (available hoist2): 0.967, (clear pallet0): 0.986,
      (clear crate1): 0.986, (lifting hoist2 crate1): 0.994, (on crate1 pallet0): 0.998}
  (drop hoist2 crate1 pallet0 distributor0):
    success: 0.98
    effects: {(at crate1 distributor0): 0.989, (available hoist2): 0.971, (clear pallet0): 0.961,
      (clear crate1): 0.961, (lifting hoist2 crate1): 0.994, (on crate1 pallet0): 0.959}
  (drop hoist2 crate1 pallet0 distributor1):
    success: 0.962
    effects: {(at crate1 distributor1): 0.969, (available hoist2): 0.986, (clear pallet0): 0.964,
      (clear crate1): 0.964, (lifting hoist2 crate1): 0.966, (on crate1 pallet0): 0.993}
  (drop hoist2 crate1 pallet1 depot0):
    success: 0.92
    effects: {(at crate1 depot0): 0.998, (available hoist2): 0.977, (clear pallet1): 0.989,
      (clear crate1): 0.989, (lifting hoist2 crate1): 0.987, (on crate1 pallet1): 0.954}
  (drop hoist2 crate1 pallet1 distributor0):
    success: 0.943
    effects: {(at crate1 distributor0): 0.984, (available hoist2): 0.999, (clear pallet1): 0.967,
      (clear crate1): 0.967, (lifting hoist2 crate1): 0.985, (on crate1 pallet1): 0.983}
  (drop hoist2 crate1 pallet1 distributor1):
    success: 0.965
    effects: {(at crate1 distributor1): 0.964, (available hoist2): 0.998, (clear pallet1): 0.991,
      (clear crate1): 0.991, (lifting hoist2 crate1): 0.987, (on crate1 pallet1): 0.954}
  (drop hoist2 crate1 pallet2 depot0):
    success: 0.95
    effects: {(at crate1 depot0): 0.951, (available hoist2): 0.963, (clear pallet2): 0.969,
      (clear crate1): 0.969, (lifting hoist2 crate1): 0.96, (on crate1 pallet2): 0.994}
  (drop hoist2 crate1 pallet2 distributor0):
    success: 0.914
    effects: {(at crate1 distributor0): 0.984, (available hoist2): 0.993, (clear pallet2): 0.966,
      (clear crate1): 0.966, (lifting hoist2 crate1): 0.977, (on crate1 pallet2): 0.957}
  (drop hoist2 crate1 pallet2 distributor1):
    success: 0.915
    effects: {(available hoist2): 0.964, (clear pallet2): 0.962, (clear crate1): 0.962,
      (lifting hoist2 crate1): 0.994, (on crate1 pallet2): 0.992}
  (drop hoist2 crate2 crate0 depot0):
    success: 0.932
    effects: {(at crate2 depot0): 0.959, (available hoist2): 0.971, (clear crate0): 0.961,
      (clear crate2): 0.961, (lifting hoist2 crate2): 0.981, (on crate2 crate0): 0.958}
  (drop hoist2 crate2 crate0 distributor0):
    success: 0.92
    effects: {(at crate2 distributor0): 0.96, (available hoist2): 0.987, (clear crate0): 0.956,
      (clear crate2): 0.956, (lifting hoist2 crate2): 0.966, (on crate2 crate0): 0.997}
  (drop hoist2 crate2 crate0 distributor1):
    success: 0.923
    effects: {(at crate2 distributor1): 0.992, (available hoist2): 0.992, (clear crate0): 0.976,
      (clear crate2): 0.976, (lifting hoist2 crate2): 0.984, (on crate2 crate0): 0.955}
  (drop hoist2 crate2 crate1 depot0):
    success: 0.94
    effects: {(at crate2 depot0): 0.989, (available hoist2): 0.962, (clear crate1): 0.981,
      (clear crate2): 0.981, (lifting hoist2 crate2): 0.967, (on crate2 crate1): 0.985}
  (drop hoist2 crate2 crate1 distributor0):
    success: 0.949
    effects: {(at crate2 distributor0): 0.976, (available hoist2): 0.995, (clear crate1): 0.982,
      (clear crate2): 0.982, (lifting hoist2 crate2): 0.966, (on crate2 crate1): 0.998}
  (drop hoist2 crate2 crate1 distributor1):
    success: 0.921
    effects: {(at crate2 distributor1): 0.977, (available hoist2): 0.971, (clear crate1): 0.98,
      (clear crate2): 0.98, (lifting hoist2 crate2): 0.958, (on crate2 crate1): 0.992}
  (drop hoist2 crate2 crate2 depot0):
    success: 0.911
    effects: {(available hoist2): 0.971, (clear crate2): 0.992, (lifting hoist2 crate2): 0.959,
      (on crate2 crate2): 0.964}
  (drop hoist2 crate2 crate2 distributor0):
    success: 0.94
    effects: {(at crate2 distributor0): 0.967, (available hoist2): 0.979, (clear crate2): 0.972,
      (lifting hoist2 crate2): 0.95, (on crate2 crate2): 0.979}
  (drop hoist2 crate2 crate2 distributor1):
    success: 0.923
    effects: {(at crate2 distributor1): 0.977, (available hoist2): 0.997, (clear crate2): 0.961,
      (lifting hoist2 crate2): 0.957, (on crate2 crate2): 0.951}
  (drop hoist2 crate2 crate3 depot0):
    success: 0.988
    effects: {(at crate2 depot0): 0.98, (available hoist2): 0.968, (clear crate3): 0.985,
      (clear crate2): 0.985, (lifting hoist2 crate2): 0.977, (on crate2 crate3): 0.999}
  (drop hoist2 crate2 crate3 distributor0):
    success: 0.972
    effects: {(at crate2 distributor0): 0.998, (available hoist2): 0.985, (clear crate3): 0.987,
      (clear crate2): 0.987, (lifting hoist2 crate2): 0.952, (on crate2 crate3): 0.963}
  (drop hoist2 crate2 crate3 distributor1):
    success: 0.939
    effects: {(at crate2 distributor1): 0.962, (available hoist2): 0.966, (clear crate3): 0.975,
      (clear crate2): 0.975, (lifting hoist2 crate2): 0.965, (on crate2 crate3): 0.977}
  (drop hoist2 crate2 pallet0 depot0):
    success: 0.921
    effects: {(at crate2 depot0): 0.988, (available hoist2): 0.997, (clear pallet0): 0.963,
      (clear crate2): 0.963, (lifting hoist2 crate2): 0.98, (on crate2 pallet0): 0.953}
  (drop hoist2 crate2 pallet0 distributor0):
    success: 0.933
    effects: {(at crate2 distributor0): 0.994, (available hoist2): 0.977, (clear pallet0): 0.986,
      (clear crate2): 0.986, (lifting hoist2 crate2): 0.979, (on crate2 pallet0): 0.975}
  (drop hoist2 crate2 pallet0 distributor1):
    success: 0.937
    effects: {(at crate2 distributor1): 0.985, (available hoist2): 0.965, (clear pallet0): 0.952,
      (clear crate2): 0.952, (lifting hoist2 crate2): 0.984, (on crate2 pallet0): 0.958}
  (drop hoist2 crate2 pallet1 depot0):
    success: 0.983
    effects: {(at crate2 depot0): 0.953, (available hoist2): 0.994, (clear pallet1): 0.953,
      (clear crate2): 0.953, (lifting hoist2 crate2): 0.982, (on crate2 pallet1): 0.968}
  (drop hoist2 crate2 pallet1 distributor0):
    success: 0.976
    effects: {(at crate2 distributor0): 0.975, (available hoist2): 0.995, (clear pallet1): 0.973,
      (clear crate2): 0.973, (lifting hoist2 crate2): 0.983, (on crate2 pallet1): 0.993}
  (drop hoist2 crate2 pallet1 distributor1):
    success: 0.946
    effects: {(at crate2 distributor1): 0.96, (available hoist2): 0.997, (clear pallet1): 0.951,
      (clear crate2): 0.951, (lifting hoist2 crate2): 0.972, (on crate2 pallet1): 0.995}
  (drop hoist2 crate2 pallet2 depot0):
    success: 0.974
    effects: {(at crate2 depot0): 0.993, (available hoist2): 0.971, (clear pallet2): 0.961,
      (clear crate2): 0.961, (lifting hoist2 crate2): 0.99, (on crate2 pallet2): 0.965}
  (drop hoist2 crate2 pallet2 distributor0):
    success: 0.985
    effects: {(at crate2 distributor0): 0.975, (available hoist2): 0.97, (clear pallet2): 0.997,
      (clear crate2): 0.997, (lifting hoist2 crate2): 0.96, (on crate2 pallet2): 0.967}
  (drop hoist2 crate2 pallet2 distributor1):
    success: 0.941
    effects: {(at crate2 distributor1): 0.961, (available hoist2): 0.994, (clear pallet2): 0.958,
      (clear crate2): 0.958, (lifting hoist2 crate2): 0.981, (on crate2 pallet2): 0.976}
  (drop hoist2 crate3 crate0 depot0):
    success: 0.914
    effects: {(at crate3 depot0): 0.951, (available hoist2): 0.96, (clear crate0): 0.975,
      (clear crate3): 0.975, (lifting hoist2 crate3): 0.967, (on crate3 crate0): 0.97}
  (drop hoist2 crate3 crate0 distributor0):
    success: 0.972
    effects: {(available hoist2): 0.987, (clear crate0): 0.994, (clear crate3): 0.994,
      (lifting hoist2 crate3): 0.963, (on crate3 crate0): 0.978}
  (drop hoist2 crate3 crate0 distributor1):
    success: 0.987
    effects: {(at crate3 distributor1): 0.981, (available hoist2): 0.968, (clear crate0): 0.981,
      (clear crate3): 0.981, (lifting hoist2 crate3): 0.978, (on crate3 crate0): 0.97}
  (drop hoist2 crate3 crate1 depot0):
    success: 0.94
    effects: {(at crate3 depot0): 0.989, (available hoist2): 0.97, (clear crate1): 0.985,
      (clear crate3): 0.985, (lifting hoist2 crate3): 0.989, (on crate3 crate1): 0.952}
  (drop hoist2 crate3 crate1 distributor0):
    success: 0.945
    effects: {(at crate3 distributor0): 0.955, (available hoist2): 0.998, (clear crate1): 0.959,
      (clear crate3): 0.959, (lifting hoist2 crate3): 0.978, (on crate3 crate1): 0.983}
  (drop hoist2 crate3 crate1 distributor1):
    success: 0.953
    effects: {(at crate3 distributor1): 0.995, (available hoist2): 0.956, (clear crate1): 0.999,
      (clear crate3): 0.999, (lifting hoist2 crate3): 0.976, (on crate3 crate1): 0.998}
  (drop hoist2 crate3 crate2 depot0):
    success: 0.908
    effects: {(at crate3 depot0): 0.972, (available hoist2): 0.952, (clear crate2): 0.955,
      (clear crate3): 0.955, (lifting hoist2 crate3): 0.967, (on crate3 crate2): 0.954}
  (drop hoist2 crate3 crate2 distributor0):
    success: 0.918
    effects: {(at crate3 distributor0): 0.977, (available hoist2): 0.969, (clear crate2): 0.997,
      (clear crate3): 0.997, (lifting hoist2 crate3): 0.971, (on crate3 crate2): 0.973}
  (drop hoist2 crate3 crate2 distributor1):
    success: 0.916
    effects: {(at crate3 distributor1): 0.956, (available hoist2): 0.982, (clear crate2): 0.97,
      (clear crate3): 0.97, (lifting hoist2 crate3): 0.99, (on crate3 crate2): 0.966}
  (drop hoist2 crate3 crate3 depot0):
    success: 0.917
    effects: {(at crate3 depot0): 0.974, (available hoist2): 0.972, (clear crate3): 0.993,
      (lifting hoist2 crate3): 0.955, (on crate3 crate3): 0.974}
  (drop hoist2 crate3 crate3 distributor0):
    success: 0.978
    effects: {(at crate3 distributor0): 0.996, (available hoist2): 0.951, (clear crate3): 0.954,
      (lifting hoist2 crate3): 0.997, (on crate3 crate3): 0.996}
  (drop hoist2 crate3 crate3 distributor1):
    success: 0.927
    effects: {(at crate3 distributor1): 0.973, (available hoist2): 0.951, (clear crate3): 0.966,
      (lifting hoist2 crate3): 0.987, (on crate3 crate3): 0.966}
  (drop hoist2 crate3 pallet0 depot0):
    success: 0.95
    effects: {(at crate3 depot0): 0.961, (available hoist2): 0.966, (clear pallet0): 0.955,
      (clear crate3): 0.955, (lifting hoist2 crate3): 0.986, (on crate3 pallet0): 0.951}
  (drop hoist2 crate3 pallet0 distributor0):
    success: 0.933
    effects: {(at crate3 distributor0): 0.953, (available hoist2): 0.997, (clear pallet0): 0.953,
      (clear crate3): 0.953, (lifting hoist2 crate3): 0.983, (on crate3 pallet0): 0.97}
  (drop hoist2 crate3 pallet0 distributor1):
    success: 0.921
    effects: {(at crate3 distributor1): 0.984, (available hoist2): 0.959, (clear pallet0): 0.981,
      (clear crate3): 0.981, (lifting hoist2 crate3): 0.982, (on crate3 pallet0): 0.965}
  (drop hoist2 crate3 pallet1 depot0):
    success: 0.928
    effects: {(at crate3 depot0): 0.972, (available hoist2): 0.974, (clear pallet1): 0.972,
      (clear crate3): 0.972, (lifting hoist2 crate3): 0.951, (on crate3 pallet1): 0.957}
  (drop hoist2 crate3 pallet1 distributor0):
    success: 0.957
    effects: {(at crate3 distributor0): 0.957, (available hoist2): 0.961, (clear pallet1): 0.982,
      (clear crate3): 0.982, (lifting hoist2 crate3): 0.986, (on crate3 pallet1): 0.987}
  (drop hoist2 crate3 pallet1 distributor1):
    success: 0.984
    effects: {(at crate3 distributor1): 0.958, (available hoist2): 0.967, (clear pallet1): 0.972,
      (clear crate3): 0.972, (lifting hoist2 crate3): 0.968, (on crate3 pallet1): 0.956}
  (drop hoist2 crate3 pallet2 depot0):
    success: 0.903
    effects: {(at crate3 depot0): 0.98, (available hoist2): 0.966, (clear pallet2): 0.991,
      (clear crate3): 0.991, (lifting hoist2 crate3): 0.965, (on crate3 pallet2): 0.997}
  (drop hoist2 crate3 pallet2 distributor0):
    success: 0.917
    effects: {(at crate3 distributor0): 0.953, (available hoist2): 0.99, (clear pallet2): 0.982,
      (clear crate3): 0.982, (lifting hoist2 crate3): 0.969, (on crate3 pallet2): 0.963}
  (drop hoist2 crate3 pallet2 distributor1):
    success: 0.96
    effects: {(at crate3 distributor1): 0.974, (available hoist2): 0.957, (clear pallet2): 0.964,
      (clear crate3): 0.964, (lifting hoist2 crate3): 0.965, (on crate3 pallet2): 0.992}
  (lift hoist0 crate0 crate0 depot0):
    success: 0.936
    effects: {(at crate0 depot0): 0.975, (available hoist0): 0.999, (clear crate0): 0.986,
      (lifting hoist0 crate0): 0.958, (on crate0 crate0): 0.982}
  (lift hoist0 crate0 crate0 distributor0):
    success: 0.979
    effects: {(at crate0 distributor0): 0.974, (available hoist0): 0.984, (clear crate0): 0.976,
      (lifting hoist0 crate0): 0.955, (on crate0 crate0): 0.967}
  (lift hoist0 crate0 crate0 distributor1):
    success: 0.943
    effects: {(at crate0 distributor1): 0.991, (available hoist0): 0.951, (clear crate0): 0.989,
      (lifting hoist0 crate0): 0.953, (on crate0 crate0): 0.963}
  (lift hoist0 crate0 crate1 depot0):
    success: 0.98
    effects: {(at crate0 depot0): 0.97, (available hoist0): 0.97, (clear crate0): 0.999,
      (clear crate1): 0.999, (lifting hoist0 crate0): 0.98, (on crate0 crate1): 0.983}
  (lift hoist0 crate0 crate1 distributor0):
    success: 0.986
    effects: {(at crate0 distributor0): 0.993, (available hoist0): 0.978, (clear crate0): 0.995,
      (clear crate1): 0.995, (lifting hoist0 crate0): 0.984, (on crate0 crate1): 0.967}
  (lift hoist0 crate0 crate1 distributor1):
    success: 0.937
    effects: {(at crate0 distributor1): 0.978, (available hoist0): 0.975, (clear crate0): 0.976,
      (clear crate1): 0.976, (lifting hoist0 crate0): 0.961, (on crate0 crate1): 0.984}
  (lift hoist0 crate0 crate2 depot0):
    success: 0.979
    effects: {(at crate0 depot0): 0.981, (available hoist0): 0.957, (clear crate0): 0.987,
      (clear crate2): 0.987, (lifting hoist0 crate0): 0.975, (on crate0 crate2): 0.965}
  (lift hoist0 crate0 crate2 distributor0):
    success: 0.937
    effects: {(at crate0 distributor0): 0.958, (available hoist0): 0.955, (clear crate0): 0.959,
      (clear crate2): 0.959, (lifting hoist0 crate0): 0.957, (on crate0 crate2): 0.978}
  (lift hoist0 crate0 crate2 distributor1):
    success: 0.985
    effects: {(at crate0 distributor1): 0.98, (available hoist0): 0.989, (clear crate0): 0.992,
      (clear crate2): 0.992, (lifting hoist0 crate0): 0.999, (on crate0 crate2): 0.998}
  (lift hoist0 crate0 crate3 depot0):
    success: 0.976
    effects: {(at crate0 depot0): 0.979, (available hoist0): 0.961, (clear crate0): 0.981,
      (clear crate3): 0.981, (lifting hoist0 crate0): 0.979, (on crate0 crate3): 0.951}
  (lift hoist0 crate0 crate3 distributor0):
    success: 0.951
    effects: {(at crate0 distributor0): 0.975, (available hoist0): 0.954, (clear crate0): 0.979,
      (clear crate3): 0.979, (lifting hoist0 crate0): 0.988, (on crate0 crate3): 0.979}
  (lift hoist0 crate0 crate3 distributor1):
    success: 0.936
    effects: {(at crate0 distributor1): 0.985, (available hoist0): 0.989, (clear crate0): 0.97,
      (clear crate3): 0.97, (lifting hoist0 crate0): 0.98, (on crate0 crate3): 0.99}
  (lift hoist0 crate0 pallet0 depot0):
    success: 0.985
    effects: {(at crate0 depot0): 0.951, (available hoist0): 0.984, (clear crate0): 0.973,
      (clear pallet0): 0.973, (lifting hoist0 crate0): 0.997, (on crate0 pallet0): 0.959}
  (lift hoist0 crate0 pallet0 distributor0):
    success: 0.948
    effects: {(at crate0 distributor0): 0.975, (available hoist0): 0.991, (clear crate0): 0.959,
      (clear pallet0): 0.959, (lifting hoist0 crate0): 0.997, (on crate0 pallet0): 0.959}
  (lift hoist0 crate0 pallet0 distributor1):
    success: 0.971
    effects: {(at crate0 distributor1): 0.96, (available hoist0): 0.954, (clear crate0): 0.981,
      (clear pallet0): 0.981, (lifting hoist0 crate0): 0.96, (on crate0 pallet0): 0.992}
  (lift hoist0 crate0 pallet1 depot0):
    success: 0.932
    effects: {(at crate0 depot0): 0.996, (available hoist0): 0.991, (clear crate0): 0.956,
      (clear pallet1): 0.956, (lifting hoist0 crate0): 0.991, (on crate0 pallet1): 0.972}
  (lift hoist0 crate0 pallet1 distributor0):
    success: 0.983
    effects: {(at crate0 distributor0): 0.952, (available hoist0): 0.995, (clear crate0): 0.994,
      (clear pallet1): 0.994, (lifting hoist0 crate0): 0.952, (on crate0 pallet1): 0.983}
  (lift hoist0 crate0 pallet1 distributor1):
    success: 0.942
    effects: {(at crate0 distributor1): 0.978, (available hoist0): 0.979, (clear crate0): 0.959,
      (clear pallet1): 0.959, (lifting hoist0 crate0): 0.983, (on crate0 pallet1): 0.975}
  (lift hoist0 crate0 pallet2 depot0):
    success: 0.938
    effects: {(at crate0 depot0): 0.981, (available hoist0): 0.954, (clear crate0): 0.952,
      (clear pallet2): 0.952, (on crate0 pallet2): 0.988}
  (lift hoist0 crate0 pallet2 distributor0):
    success: 0.918
    effects: {(at crate0 distributor0): 0.994, (available hoist0): 0.983, (clear crate0): 0.959,
      (clear pallet2): 0.959, (lifting hoist0 crate0): 0.987, (on crate0 pallet2): 0.988}
  (lift hoist0 crate0 pallet2 distributor1):
    success: 0.926
    effects: {(at crate0 distributor1): 0.964, (available hoist0): 0.965, (clear crate0): 0.988,
      (clear pallet2): 0.988, (lifting hoist0 crate0): 0.965, (on crate0 pallet2): 0.978}
  (lift hoist0 crate1 crate0 depot0):
    success: 0.909
    effects: {(at crate1 depot0): 0.95, (available hoist0): 0.991, (clear crate1): 0.999,
      (clear crate0): 0.999, (lifting hoist0 crate1): 0.954, (on crate1 crate0): 0.966}
  (lift hoist0 crate1 crate0 distributor0):
    success: 0.954
    effects: {(at crate1 distributor0): 0.959, (available hoist0): 0.987, (clear crate1): 0.955,
      (clear crate0): 0.955, (lifting hoist0 crate1): 0.988, (on crate1 crate0): 0.984}
  (lift hoist0 crate1 crate0 distributor1):
    success: 0.99
    effects: {(at crate1 distributor1): 0.977, (available hoist0): 0.958, (clear crate1): 0.962,
      (clear crate0): 0.962, (lifting hoist0 crate1): 0.99, (on crate1 crate0): 0.999}
  (lift hoist0 crate1 crate1 depot0):
    success: 0.97
    effects: {(at crate1 depot0): 0.991, (available hoist0): 0.951, (clear crate1): 0.991,
      (lifting hoist0 crate1): 0.953, (on crate1 crate1): 0.985}
  (lift hoist0 crate1 crate1 distributor0):
    success: 0.935
    effects: {(at crate1 distributor0): 0.975, (available hoist0): 0.989, (clear crate1): 0.972,
      (lifting hoist0 crate1): 0.952, (on crate1 crate1): 0.967}
  (lift hoist0 crate1 crate1 distributor1):
    success: 0.964
    effects: {(at crate1 distributor1): 0.961, (available hoist0): 0.997, (clear crate1): 0.975,
      (lifting hoist0 crate1): 0.992, (on crate1 crate1): 0.991}
  (lift hoist0 crate1 crate2 depot0):
    success: 0.927
    effects: {(at crate1 depot0): 0.968, (available hoist0): 0.964, (lifting hoist0 crate1): 0.955,
      (on crate1 crate2): 0.989}
  (lift hoist0 crate1 crate2 distributor0):
    success: 0.965
    effects: {(at crate1 distributor0): 0.965, (available hoist0): 0.992, (clear crate1): 0.998,
      (clear crate2): 0.998, (lifting hoist0 crate1): 0.973, (on crate1 crate2): 0.973}
  (lift hoist0 crate1 crate2 distributor1):
    success: 0.959
    effects: {(at crate1 distributor1): 0.973, (available hoist0): 0.969, (clear crate1): 0.983,
      (clear crate2): 0.983, (lifting hoist0 crate1): 0.976, (on crate1 crate2): 0.969}
  (lift hoist0 crate1 crate3 depot0):
    success: 0.976
    effects: {(at crate1 depot0): 0.952, (clear crate1): 0.985, (clear crate3): 0.985,
      (lifting hoist0 crate1): 0.974, (on crate1 crate3): 0.969}
  (lift hoist0 crate1 crate3 distributor0):
    success: 0.932
    effects: {(at crate1 distributor0): 0.999, (available hoist0): 0.959, (clear crate1): 0.988,
      (clear crate3): 0.988, (lifting hoist0 crate1): 0.975, (on crate1 crate3): 0.953}
  (lift hoist0 crate1 crate3 distributor1):
    success: 0.967
    effects: {(at crate1 distributor1): 0.954, (available hoist0): 0.984, (clear crate1): 0.993,
      (clear crate3): 0.993, (lifting hoist0 crate1): 0.972, (on crate1 crate3): 0.961}
  (lift hoist0 crate1 pallet0 depot0):
    success: 0.943
    effects: {(at crate1 depot0): 0.987, (available hoist0): 0.958, (clear crate1): 0.968,
      (clear pallet0): 0.968, (lifting hoist0 crate1): 0.983, (on crate1 pallet0): 0.987}
  (lift hoist0 crate1 pallet0 distributor0):
    success: 0.964
    effects: {(at crate1 distributor0): 0.985, (clear crate1): 0.988, (clear pallet0): 0.988,
      (lifting hoist0 crate1): 0.987, (on crate1 pallet0): 0.994}
  (lift hoist0 crate1 pallet0 distributor1):
    success: 0.968
    effects: {(at crate1 distributor1): 0.98, (available hoist0): 0.952, (clear crate1): 0.983,
      (clear pallet0): 0.983, (lifting hoist0 crate1): 0.958, (on crate1 pallet0): 0.977}
  (lift hoist0 crate1 pallet1 depot0):
    success: 0.919
    effects: {(at crate1 depot0): 0.965, (available hoist0): 0.986, (clear crate1): 0.979,
      (clear pallet1): 0.979, (lifting hoist0 crate1): 0.985, (on crate1 pallet1): 0.991}
  (lift hoist0 crate1 pallet1 distributor0):
    success: 0.935
    effects: {(at crate1 distributor0): 0.999, (available hoist0): 0.96, (clear crate1): 0.966,
      (clear pallet1): 0.966, (lifting hoist0 crate1): 0.984, (on crate1 pallet1): 0.955}
  (lift hoist0 crate1 pallet1 distributor1):
    success: 0.922
    effects: {(at crate1 distributor1): 0.97, (available hoist0): 0.997, (clear crate1): 0.978,
      (clear pallet1): 0.978, (lifting hoist0 crate1): 0.97, (on crate1 pallet1): 0.961}
  (lift hoist0 crate1 pallet2 depot0):
    success: 0.942
    effects: {(at crate1 depot0): 0.956, (available hoist0): 0.956, (clear crate1): 0.95,
      (clear pallet2): 0.95, (lifting hoist0 crate1): 0.995, (on crate1 pallet2): 0.968}
  (lift hoist0 crate1 pallet2 distributor0):
    success: 0.901
    effects: {(at crate1 distributor0): 0.989, (available hoist0): 0.98, (clear crate1): 0.956,
      (clear pallet2): 0.956, (lifting hoist0 crate1): 0.964, (on crate1 pallet2): 0.979}
  (lift hoist0 crate1 pallet2 distributor1):
    success: 0.976
    effects: {(at crate1 distributor1): 0.992, (available hoist0): 0.984, (clear crate1): 0.997,
      (clear pallet2): 0.997, (lifting hoist0 crate1): 0.954, (on crate1 pallet2): 0.954}
  (lift hoist0 crate2 crate0 depot0):
    success: 0.943
    effects: {(at crate2 depot0): 0.967, (available hoist0): 0.969, (clear crate2): 0.982,
      (clear crate0): 0.982, (lifting hoist0 crate2): 0.983, (on crate2 crate0): 0.992}
  (lift hoist0 crate2 crate0 distributor0):
    success: 0.961
    effects: {(at crate2 distributor0): 0.991, (available hoist0): 0.957, (clear crate2): 0.95,
      (clear crate0): 0.95, (lifting hoist0 crate2): 0.966, (on crate2 crate0): 0.989}
  (lift hoist0 crate2 crate0 distributor1):
    success: 0.923
    effects: {(at crate2 distributor1): 0.965, (available hoist0): 0.965, (clear crate2): 0.966,
      (clear crate0): 0.966, (lifting hoist0 crate2): 0.953, (on crate2 crate0): 0.951}
  (lift hoist0 crate2 crate1 depot0):
    success: 0.939
    effects: {(at crate2 depot0): 0.962, (available hoist0): 0.965, (clear crate2): 0.998,
      (clear crate1): 0.998, (lifting hoist0 crate2): 0.97, (on crate2 crate1): 0.964}
  (lift hoist0 crate2 crate1 distributor0):
    success: 0.914
    effects: {(at crate2 distributor0): 0.96, (available hoist0): 0.98, (clear crate2): 0.98,
      (clear crate1): 0.98, (lifting hoist0 crate2): 0.993, (on crate2 crate1): 0.958}
  (lift hoist0 crate2 crate1 distributor1):
    success: 0.974
    effects: {(at crate2 distributor1): 0.974, (available hoist0): 0.994, (clear crate2): 0.962,
      (clear crate1): 0.962, (lifting hoist0 crate2): 0.974, (on crate2 crate1): 0.958}
  (lift hoist0 crate2 crate2 depot0):
    success: 0.914
    effects: {(at crate2 depot0): 0.984, (available hoist0): 0.973, (clear crate2): 0.997,
      (lifting hoist0 crate2): 0.959, (on crate2 crate2): 0.998}
  (lift hoist0 crate2 crate2 distributor0):
    success: 0.958
    effects: {(at crate2 distributor0): 0.969, (available hoist0): 0.977, (clear crate2): 0.973,
      (lifting hoist0 crate2): 0.995, (on crate2 crate2): 0.973}
  (lift hoist0 crate2 crate2 distributor1):
    success: 0.922
    effects: {(at crate2 distributor1): 0.983, (available hoist0): 0.978, (clear crate2): 0.97,
      (lifting hoist0 crate2): 0.961, (on crate2 crate2): 0.981}
  (lift hoist0 crate2 crate3 depot0):
    success: 0.961
    effects: {(at crate2 depot0): 0.992, (available hoist0): 0.998, (clear crate2): 0.968,
      (clear crate3): 0.968, (lifting hoist0 crate2): 0.998, (on crate2 crate3): 0.989}
  (lift hoist0 crate2 crate3 distributor0):
    success: 0.911
    effects: {(at crate2 distributor0): 0.996, (available hoist0): 0.963, (clear crate2): 0.957,
      (clear crate3): 0.957, (lifting hoist0 crate2): 0.958, (on crate2 crate3): 0.977}
  (lift hoist0 crate2 crate3 distributor1):
    success: 0.914
    effects: {(at crate2 distributor1): 0.955, (available hoist0): 0.953, (clear crate2): 0.98,
      (clear crate3): 0.98, (lifting hoist0 crate2): 0.952, (on crate2 crate3): 0.96}
  (lift hoist0 crate2 pallet0 depot0):
    success: 0.917
    effects: {(at crate2 depot0): 0.964, (available hoist0): 0.973, (clear crate2): 0.97,
      (clear pallet0): 0.97, (lifting hoist0 crate2): 0.987, (on crate2 pallet0): 0.952}
  (lift hoist0 crate2 pallet0 distributor0):
    success: 0.955
    effects: {(at crate2 distributor0): 0.952, (available hoist0): 0.956, (clear crate2): 0.987,
      (clear pallet0): 0.987, (lifting hoist0 crate2): 0.985, (on crate2 pallet0): 0.961}
  (lift hoist0 crate2 pallet0 distributor1):
    success: 0.96
    effects: {(at crate2 distributor1): 0.974, (available hoist0): 0.953, (clear crate2): 0.985,
      (clear pallet0): 0.985, (lifting hoist0 crate2): 0.957, (on crate2 pallet0): 0.973}
  (lift hoist0 crate2 pallet1 depot0):
    success: 0.936
    effects: {(at crate2 depot0): 0.968, (available hoist0): 0.962, (clear crate2): 0.972,
      (clear pallet1): 0.972, (lifting hoist0 crate2): 0.985, (on crate2 pallet1): 0.991}
  (lift hoist0 crate2 pallet1 distributor0):
    success: 0.967
    effects: {(at crate2 distributor0): 0.979, (available hoist0): 0.981, (clear crate2): 0.951,
      (clear pallet1): 0.951, (lifting hoist0 crate2): 0.999, (on crate2 pallet1): 0.994}
  (lift hoist0 crate2 pallet1 distributor1):
    success: 0.929
    effects: {(at crate2 distributor1): 0.989, (available hoist0): 0.951, (clear crate2): 0.968,
      (clear pallet1): 0.968, (lifting hoist0 crate2): 0.963, (on crate2 pallet1): 0.957}
  (lift hoist0 crate2 pallet2 depot0):
    success: 0.974
    effects: {(at crate2 depot0): 0.98, (available hoist0): 0.952, (clear crate2): 0.969,
      (clear pallet2): 0.969, (lifting hoist0 crate2): 0.99, (on crate2 pallet2): 0.961}
  (lift hoist0 crate2 pallet2 distributor0):
    success: 0.984
    effects: {(at crate2 distributor0): 0.961, (available hoist0): 0.981, (clear crate2): 0.973,
      (clear pallet2): 0.973, (lifting hoist0 crate2): 0.99, (on crate2 pallet2): 0.986}
  (lift hoist0 crate2 pallet2 distributor1):
    success: 0.971
    effects: {(at crate2 distributor1): 0.978, (available hoist0): 0.992, (clear crate2): 0.994,
      (clear pallet2): 0.994, (lifting hoist0 crate2): 0.992, (on crate2 pallet2): 0.992}
  (lift hoist0 crate3 crate0 depot0):
    success: 0.952
    effects: {(at crate3 depot0): 0.954, (available hoist0): 0.999, (clear crate3): 0.979,
      (clear crate0): 0.979, (lifting hoist0 crate3): 0.991, (on crate3 crate0): 0.997}
  (lift hoist0 crate3 crate0 distributor0):
    success: 0.977
    effects: {(at crate3 distributor0): 0.997, (available hoist0): 0.959, (clear crate3): 0.956,
      (clear crate0): 0.956, (lifting hoist0 crate3): 0.99, (on crate3 crate0): 0.993}
  (lift hoist0 crate3 crate0 distributor1):
    success: 0.914
    effects: {(at crate3 distributor1): 0.974, (available hoist0): 0.965, (clear crate3): 0.958,
      (clear crate0): 0.958, (lifting hoist0 crate3): 0.981, (on crate3 crate0): 0.984}
  (lift hoist0 crate3 crate1 depot0):
    success: 0.946
    effects: {(at crate3 depot0): 0.961, (available hoist0): 0.994, (clear crate3): 0.969,
      (clear crate1): 0.969, (lifting hoist0 crate3): 0.962, (on crate3 crate1): 0.972}
  (lift hoist0 crate3 crate1 distributor0):
    success: 0.9
    effects: {(at crate3 distributor0): 0.991, (available hoist0): 0.958, (clear crate3): 0.981,
      (clear crate1): 0.981, (lifting hoist0 crate3): 0.989, (on crate3 crate1): 0.992}
  (lift hoist0 crate3 crate1 distributor1):
    success: 0.929
    effects: {(at crate3 distributor1): 0.979, (available hoist0): 0.988, (clear crate3): 0.968,
      (clear crate1): 0.968, (lifting hoist0 crate3): 0.991, (on crate3 crate1): 0.956}
  (lift hoist0 crate3 crate2 depot0):
    success: 0.944
    effects: {(at crate3 depot0): 0.989, (available hoist0): 0.974, (clear crate3): 0.988,
      (clear crate2): 0.988, (lifting hoist0 crate3): 0.984, (on crate3 crate2): 0.979}
  (lift hoist0 crate3 crate2 distributor0):
    success: 0.937
    effects: {(at crate3 distributor0): 0.997, (available hoist0): 0.976, (clear crate3): 0.993,
      (clear crate2): 0.993, (lifting hoist0 crate3): 0.962, (on crate3 crate2): 0.963}
  (lift hoist0 crate3 crate2 distributor1):
    success: 0.978
    effects: {(at crate3 distributor1): 0.97, (available hoist0): 0.99, (clear crate3): 0.974,
      (clear crate2): 0.974, (lifting hoist0 crate3): 0.97, (on crate3 crate2): 0.97}
  (lift hoist0 crate3 crate3 depot0):
    success: 0.903
    effects: {(at crate3 depot0): 0.95, (available hoist0): 0.997, (clear crate3): 0.994,
      (lifting hoist0 crate3): 0.983, (on crate3 crate3): 0.973}
  (lift hoist0 crate3 crate3 distributor0):
    success: 0.95
    effects: {(at crate3 distributor0): 0.953, (available hoist0): 0.96, (clear crate3): 0.969,
      (lifting hoist0 crate3): 0.981, (on crate3 crate3): 0.994}
  (lift hoist0 crate3 crate3 distributor1):
    success: 0.918
    effects: {(at crate3 distributor1): 0.99, (available hoist0): 0.952, (clear crate3): 0.982,
      (lifting hoist0 crate3): 0.978, (on crate3 crate3): 0.975}
  (lift hoist0 crate3 pallet0 depot0):
    success: 0.904
    effects: {(at crate3 depot0): 0.968, (available hoist0): 0.993, (clear crate3): 0.958,
      (clear pallet0): 0.958, (lifting hoist0 crate3): 0.96, (on crate3 pallet0): 0.986}
  (lift hoist0 crate3 pallet0 distributor0):
    success: 0.989
    effects: {(at crate3 distributor0): 0.971, (available hoist0): 0.971, (clear crate3): 0.964,
      (clear pallet0): 0.964, (lifting hoist0 crate3): 0.953, (on crate3 pallet0): 0.99}
  (lift hoist0 crate3 pallet0 distributor1):
    success: 0.963
    effects: {(at crate3 distributor1): 0.975, (available hoist0): 0.983, (clear crate3): 0.99,
      (clear pallet0): 0.99, (lifting hoist0 crate3): 0.992, (on crate3 pallet0): 0.991}
  (lift hoist0 crate3 pallet1 depot0):
    success: 0.972
    effects: {(at crate3 depot0): 0.95, (available hoist0): 0.982, (clear crate3): 0.963,
      (clear pallet1): 0.963, (lifting hoist0 crate3): 0.967, (on crate3 pallet1): 0.969}
  (lift hoist0 crate3 pallet1 distributor0):
    success: 0.916
    effects: {(at crate3 distributor0): 0.97, (available hoist0): 0.982, (clear crate3): 0.961,
      (clear pallet1): 0.961, (on crate3 pallet1): 0.956}
  (lift hoist0 crate3 pallet1 distributor1):
    success: 0.954
    effects: {(at crate3 distributor1): 0.955, (available hoist0): 0.958, (clear crate3): 0.997,
      (clear pallet1): 0.997, (lifting hoist0 crate3): 0.968, (on crate3 pallet1): 0.996}
  (lift hoist0 crate3 pallet2 depot0):
    success: 0.983
    effects: {(at crate3 depot0): 0.995, (available hoist0): 0.96, (clear crate3): 0.96,
      (clear pallet2): 0.96, (lifting hoist0 crate3): 0.983, (on crate3 pallet2): 0.997}
  (lift hoist0 crate3 pallet2 distributor0):
    success: 0.945
    effects: {(at crate3 distributor0): 0.989, (available hoist0): 0.97, (clear crate3): 0.962,
      (clear pallet2): 0.962, (lifting hoist0 crate3): 0.954, (on crate3 pallet2): 0.967}
  (lift hoist0 crate3 pallet2 distributor1):
    success: 0.932
    effects: {(at crate3 distributor1): 0.955, (available hoist0): 0.965, (clear crate3): 0.963,
      (clear pallet2): 0.963, (lifting hoist0 crate3): 0.973, (on crate3 pallet2): 0.96}
  (lift hoist1 crate0 crate0 depot0):
    success: 0.962
    effects: {(at crate0 depot0): 0.963, (available hoist1): 0.992, (clear crate0): 0.959,
      (lifting hoist1 crate0): 0.958, (on crate0 crate0): 0.96}
  (lift hoist1 crate0 crate0 distributor0):
    success: 0.934
    effects: {(at crate0 distributor0): 0.984, (available hoist1): 0.968, (clear crate0): 0.969,
      (lifting hoist1 crate0): 0.981, (on crate0 crate0): 0.96}
  (lift hoist1 crate0 crate0 distributor1):
    success: 0.906
    effects: {(at crate0 distributor1): 0.97, (available hoist1): 0.981, (clear crate0): 0.953,
      (lifting hoist1 crate0): 0.97, (on crate0 crate0): 0.979}
  (lift hoist1 crate0 crate1 depot0):
    success: 0.957
    effects: {(at crate0 depot0): 0.966, (available hoist1): 0.979, (clear crate0): 0.954,
      (clear crate1): 0.954, (lifting hoist1 crate0): 0.978, (on crate0 crate1): 0.998}
  (lift hoist1 crate0 crate1 distributor0):
    success: 0.966
    effects: {(at crate0 distributor0): 0.953, (available hoist1): 0.968, (clear crate0): 0.961,
      (clear crate1): 0.961, (lifting hoist1 crate0): 0.985, (on crate0 crate1): 0.983}
  (lift hoist1 crate0 crate1 distributor1):
    success: 0.939
    effects: {(at crate0 distributor1): 0.978, (available hoist1): 0.987, (clear crate0): 0.953,
      (clear crate1): 0.953, (lifting hoist1 crate0): 0.969, (on crate0 crate1): 0.965}
  (lift hoist1 crate0 crate2 depot0):
    success: 0.944
    effects: {(at crate0 depot0): 0.957, (available hoist1): 0.963, (clear crate0): 0.984,
      (clear crate2): 0.984, (lifting hoist1 crate0): 0.951, (on crate0 crate2): 0.968}
  (lift hoist1 crate0 crate2 distributor0):
    success: 0.931
    effects: {(at crate0 distributor0): 0.99, (available hoist1): 0.973, (clear crate0): 0.954,
      (clear crate2): 0.954, (lifting hoist1 crate0): 0.993, (on crate0 crate2): 0.995}
  (lift hoist1 crate0 crate2 distributor1):
    success: 0.981
    effects: {(at crate0 distributor1): 0.976, (available hoist1): 0.955, (clear crate0): 0.984,
      (clear crate2): 0.984, (lifting hoist1 crate0): 0.983, (on crate0 crate2): 0.993}
  (lift hoist1 crate0 crate3 depot0):
    success: 0.951
    effects: {(at crate0 depot0): 0.986, (available hoist1): 0.964, (clear crate0): 0.987,
      (clear crate3): 0.987, (lifting hoist1 crate0): 0.954, (on crate0 crate3): 0.999}
  (lift hoist1 crate0 crate3 distributor0):
    success: 0.945
    effects: {(at crate0 distributor0): 0.99, (available hoist1): 0.983, (clear crate0): 0.964,
      (clear crate3): 0.964, (lifting hoist1 crate0): 0.996, (on crate0 crate3): 0.97}
  (lift hoist1 crate0 crate3 distributor1):
    success: 0.928
    effects: {(at crate0 distributor1): 0.966, (available hoist1): 0.967, (clear crate0): 0.986,
      (clear crate3): 0.986, (lifting hoist1 crate0): 0.99, (on crate0 crate3): 0.994}
  (lift hoist1 crate0 pallet0 depot0):
    success: 0.912
    effects: {(at crate0 depot0): 0.981, (available hoist1): 0.965, (clear crate0): 0.971,
      (clear pallet0): 0.971, (lifting hoist1 crate0): 0.974, (on crate0 pallet0): 0.983}
  (lift hoist1 crate0 pallet0 distributor0):
    success: 0.985
    effects: {(at crate0 distributor0): 0.973, (available hoist1): 0.967, (clear crate0): 0.967,
      (clear pallet0): 0.967, (lifting hoist1 crate0): 0.962, (on crate0 pallet0): 0.984}
  (lift hoist1 crate0 pallet0 distributor1):
    success: 0.916
    effects: {(at crate0 distributor1): 0.98, (available hoist1): 0.962, (clear crate0): 0.986,
      (clear pallet0): 0.986, (lifting hoist1 crate0): 0.965, (on crate0 pallet0): 0.969}
  (lift hoist1 crate0 pallet1 depot0):
    success: 0.919
    effects: {(at crate0 depot0): 0.959, (available hoist1): 0.98, (clear crate0): 0.989,
      (clear pallet1): 0.989, (on crate0 pallet1): 0.952}
  (lift hoist1 crate0 pallet1 distributor0):
    success: 0.925
    effects: {(at crate0 distributor0): 0.98, (available hoist1): 0.965, (clear crate0): 0.958,
      (clear pallet1): 0.958, (lifting hoist1 crate0): 0.981, (on crate0 pallet1): 0.976}
  (lift hoist1 crate0 pallet1 distributor1):
    success: 0.981
    effects: {(at crate0 distributor1): 0.979, (available hoist1): 0.975, (clear crate0): 0.99,
      (clear pallet1): 0.99, (lifting hoist1 crate0): 0.95, (on crate0 pallet1): 0.966}
  (lift hoist1 crate0 pallet2 depot0):
    success: 0.97
    effects: {(at crate0 depot0): 0.968, (available hoist1): 0.979, (clear crate0): 0.98,
      (clear pallet2): 0.98, (lifting hoist1 crate0): 0.969, (on crate0 pallet2): 0.997}
  (lift hoist1 crate0 pallet2 distributor0):
    success: 0.979
    effects: {(at crate0 distributor0): 0.984, (available hoist1): 0.969, (lifting hoist1 crate0): 0.954,
      (on crate0 pallet2): 0.96}
  (lift hoist1 crate0 pallet2 distributor1):
    success: 0.908
    effects: {(at crate0 distributor1): 0.963, (available hoist1): 0.991, (clear crate0): 0.96,
      (clear pallet2): 0.96, (lifting hoist1 crate0): 0.998, (on crate0 pallet2): 0.952}
  (lift hoist1 crate1 crate0 depot0):
    success: 0.98
    effects: {(at crate1 depot0): 0.984, (available hoist1): 0.965, (clear crate1): 0.964,
      (clear crate0): 0.964, (lifting hoist1 crate1): 0.986, (on crate1 crate0): 0.966}
  (lift hoist1 crate1 crate0 distributor0):
    success: 0.989
    effects: {(at crate1 distributor0): 0.952, (available hoist1): 0.957, (clear crate1): 0.97,
      (clear crate0): 0.97, (lifting hoist1 crate1): 0.987, (on crate1 crate0): 0.998}
  (lift hoist1 crate1 crate0 distributor1):
    success: 0.942
    effects: {(at crate1 distributor1): 0.999, (available hoist1): 0.982, (clear crate1): 0.961,
      (clear crate0): 0.961, (lifting hoist1 crate1): 0.994, (on crate1 crate0): 0.967}
  (lift hoist1 crate1 crate1 depot0):
    success: 0.977
    effects: {(at crate1 depot0): 0.982, (available hoist1): 0.957, (clear crate1): 0.971,
      (lifting hoist1 crate1): 0.991, (on crate1 crate1): 0.98}
  (lift hoist1 crate1 crate1 distributor0):
    success: 0.907
    effects: {(at crate1 distributor0): 0.992, (available hoist1): 0.989, (clear crate1): 0.973,
      (lifting hoist1 crate1): 0.962, (on crate1 crate1): 0.967}
  (lift hoist1 crate1 crate1 distributor1):
    success: 0.935
    effects: {(at crate1 distributor1): 0.95, (available hoist1): 0.976, (clear crate1): 0.979,
      (lifting hoist1 crate1): 0.999, (on crate1 crate1): 0.972}
  (lift hoist1 crate1 crate2 depot0):
    success: 0.958
    effects: {(at crate1 depot0): 0.957, (available hoist1): 0.998, (clear crate1): 0.963,
      (clear crate2): 0.963, (lifting hoist1 crate1): 0.976, (on crate1 crate2): 0.975}
  (lift hoist1 crate1 crate2 distributor0):
    success: 0.948
    effects: {(at crate1 distributor0): 0.995, (available hoist1): 0.986, (clear crate1): 0.961,
      (clear crate2): 0.961, (lifting hoist1 crate1): 0.965, (on crate1 crate2): 0.959}
  (lift hoist1 crate1 crate2 distributor1):
    success: 0.965
    effects: {(at crate1 distributor1): 0.954, (available hoist1): 0.962, (clear crate1): 0.981,
      (clear crate2): 0.981, (lifting hoist1 crate1): 0.996, (on crate1 crate2): 0.967}
  (lift hoist1 crate1 crate3 depot0):
    success: 0.931
    effects: {(at crate1 depot0): 0.964, (available hoist1): 0.973, (clear crate1): 0.966,
      (clear crate3): 0.966, (lifting hoist1 crate1): 0.96, (on crate1 crate3): 0.969}
  (lift hoist1 crate1 crate3 distributor0):
    success: 0.935
    effects: {(at crate1 distributor0): 0.973, (available hoist1): 0.982, (clear crate1): 0.971,
      (clear crate3): 0.971, (lifting hoist1 crate1): 0.998, (on crate1 crate3): 0.971}
  (lift hoist1 crate1 crate3 distributor1):
    success: 0.965
    effects: {(at crate1 distributor1): 0.986, (available hoist1): 0.999, (clear crate1): 0.993,
      (clear crate3): 0.993, (lifting hoist1 crate1): 0.96, (on crate1 crate3): 0.979}
  (lift hoist1 crate1 pallet0 depot0):
    success: 0.914
    effects: {(at crate1 depot0): 0.963, (available hoist1): 0.989, (clear crate1): 0.996,
      (clear pallet0): 0.996, (lifting hoist1 crate1): 0.959, (on crate1 pallet0): 0.973}
  (lift hoist1 crate1 pallet0 distributor0):
    success: 0.96
    effects: {(at crate1 distributor0): 0.998, (available hoist1): 0.999, (clear crate1): 0.976,
      (clear pallet0): 0.976, (lifting hoist1 crate1): 0.979, (on crate1 pallet0): 0.965}
  (lift hoist1 crate1 pallet0 distributor1):
    success: 0.975
    effects: {(at crate1 distributor1): 0.955, (available hoist1): 0.965, (clear crate1): 0.954,
      (clear pallet0): 0.954, (lifting hoist1 crate1): 0.951, (on crate1 pallet0): 0.976}
  (lift hoist1 crate1 pallet1 depot0):
    success: 0.926
    effects: {(at crate1 depot0): 0.965, (available hoist1): 0.99, (clear crate1): 0.998,
      (clear pallet1): 0.998, (lifting hoist1 crate1): 0.966, (on crate1 pallet1): 0.988}
  (lift hoist1 crate1 pallet1 distributor0):
    success: 0.982
    effects: {(available hoist1): 0.975, (clear crate1): 0.991, (clear pallet1): 0.991,
      (lifting hoist1 crate1): 0.988, (on crate1 pallet1): 0.974}
  (lift hoist1 crate1 pallet1 distributor1):
    success: 0.98
    effects: {(at crate1 distributor1): 0.951, (available hoist1): 0.986, (clear crate1): 0.994,
      (clear pallet1): 0.994, (lifting hoist1 crate1): 0.996, (on crate1 pallet1): 0.958}
  (lift hoist1 crate1 pallet2 depot0):
    success: 0.938
    effects: {(at crate1 depot0): 0.999, (available hoist1): 0.978, (clear crate1): 0.972,
      (clear pallet2): 0.972, (lifting hoist1 crate1): 0.954, (on crate1 pallet2): 0.954}
  (lift hoist1 crate1 pallet2 distributor0):
    success: 0.931
    effects: {(at crate1 distributor0): 0.998, (available hoist1): 0.951, (clear crate1): 0.993,
      (clear pallet2): 0.993, (lifting hoist1 crate1): 0.957, (on crate1 pallet2): 0.995}
  (lift hoist1 crate1 pallet2 distributor1):
    success: 0.943
    effects: {(at crate1 distributor1): 0.966, (available hoist1): 0.959, (clear crate1): 0.98,
      (clear pallet2): 0.98, (lifting hoist1 crate1): 0.983, (on crate1 pallet2): 0.975}
  (lift hoist1 crate2 crate0 depot0):
    success: 0.932
    effects: {(at crate2 depot0): 0.952, (available hoist1): 0.984, (clear crate2): 0.984,
      (clear crate0): 0.984, (lifting hoist1 crate2): 0.989, (on crate2 crate0): 0.954}
  (lift hoist1 crate2 crate0 distributor0):
    success: 0.925
    effects: {(at crate2 distributor0): 0.972, (available hoist1): 0.965, (clear crate2): 0.998,
      (clear crate0): 0.998, (lifting hoist1 crate2): 0.981, (on crate2 crate0): 0.996}
  (lift hoist1 crate2 crate0 distributor1):
    success: 0.931
    effects: {(at crate2 distributor1): 0.983, (available hoist1): 0.955, (lifting hoist1 crate2): 0.972,
      (on crate2 crate0): 0.963}
  (lift hoist1 crate2 crate1 depot0):
    success: 0.931
    effects: {(at crate2 depot0): 0.95, (available hoist1): 0.953, (clear crate2): 0.996,
      (clear crate1): 0.996, (lifting hoist1 crate2): 0.964, (on crate2 crate1): 0.954}
  (lift hoist1 crate2 crate1 distributor0):
    success: 0.947
    effects: {(at crate2 distributor0): 0.982, (available hoist1): 0.965, (clear crate2): 0.953,
      (clear crate1): 0.953, (lifting hoist1 crate2): 0.956, (on crate2 crate1): 0.967}
  (lift hoist1 crate2 crate1 distributor1):
    success: 0.939
    effects: {(at crate2 distributor1): 0.982, (available hoist1): 0.998, (clear crate2): 0.989,
      (clear crate1): 0.989, (lifting hoist1 crate2): 0.965, (on crate2 crate1): 0.968}
  (lift hoist1 crate2 crate2 depot0):
    success: 0.918
    effects: {(at crate2 depot0): 0.952, (available hoist1): 0.966, (clear crate2): 0.954,
      (lifting hoist1 crate2): 0.98, (on crate2 crate2): 0.981}
  (lift hoist1 crate2 crate2 distributor0):
    success: 0.917
    effects: {(at crate2 distributor0): 0.982, (available hoist1): 0.959, (clear crate2): 0.968,
      (lifting hoist1 crate2): 0.987, (on crate2 crate2): 0.988}
  (lift hoist1 crate2 crate2 distributor1):
    success: 0.935
    effects: {(at crate2 distributor1): 0.973, (available hoist1): 0.966, (clear crate2): 0.983,
      (lifting hoist1 crate2): 0.981, (on crate2 crate2): 0.987}
  (lift hoist1 crate2 crate3 depot0):
    success: 0.917
    effects: {(at crate2 depot0): 0.954, (available hoist1): 0.974, (clear crate2): 0.967,
      (clear crate3): 0.967, (lifting hoist1 crate2): 0.99, (on crate2 crate3): 0.961}
  (lift hoist1 crate2 crate3 distributor0):
    success: 0.927
    effects: {(at crate2 distributor0): 0.986, (available hoist1): 0.991, (clear crate2): 0.96,
      (clear crate3): 0.96, (lifting hoist1 crate2): 0.952, (on crate2 crate3): 0.993}
  (lift hoist1 crate2 crate3 distributor1):
    success: 0.902
    effects: {(at crate2 distributor1): 0.993, (available hoist1): 0.981, (clear crate2): 0.972,
      (clear crate3): 0.972, (lifting hoist1 crate2): 0.959, (on crate2 crate3): 0.965}
  (lift hoist1 crate2 pallet0 depot0):
    success: 0.986
    effects: {(at crate2 depot0): 0.965, (available hoist1): 0.974, (clear crate2): 0.98,
      (clear pallet0): 0.98, (lifting hoist1 crate2): 0.971, (on crate2 pallet0): 0.998}
  (lift hoist1 crate2 pallet0 distributor0):
    success: 0.96
    effects: {(at crate2 distributor0): 0.953, (available hoist1): 0.951, (clear crate2): 0.994,
      (clear pallet0): 0.994, (lifting hoist1 crate2): 0.989, (on crate2 pallet0): 0.99}
  (lift hoist1 crate2 pallet0 distributor1):
    success: 0.985
    effects: {(at crate2 distributor1): 0.954, (available hoist1): 0.963, (clear crate2): 0.988,
      (clear pallet0): 0.988, (lifting hoist1 crate2): 0.987, (on crate2 pallet0): 0.967}
  (lift hoist1 crate2 pallet1 depot0):
    success: 0.932
    effects: {(at crate2 depot0): 0.996, (available hoist1): 0.972, (clear crate2): 0.99,
      (clear pallet1): 0.99, (lifting hoist1 crate2): 0.991, (on crate2 pallet1): 0.965}
  (lift hoist1 crate2 pallet1 distributor0):
    success: 0.924
    effects: {(at crate2 distributor0): 0.994, (available hoist1): 0.997, (clear crate2): 0.966,
      (clear pallet1): 0.966, (lifting hoist1 crate2): 0.98, (on crate2 pallet1): 0.954}
  (lift hoist1 crate2 pallet1 distributor1):
    success: 0.967
    effects: {(at crate2 distributor1): 0.96, (available hoist1): 0.972, (clear crate2): 0.984,
      (clear pallet1): 0.984, (lifting hoist1 crate2): 0.97, (on crate2 pallet1): 0.997}
  (lift hoist1 crate2 pallet2 depot0):
    success: 0.952
    effects: {(at crate2 depot0): 0.979, (available hoist1): 0.976, (lifting hoist1 crate2): 0.955,
      (on crate2 pallet2): 0.969}
  (lift hoist1 crate2 pallet2 distributor0):
    success: 0.92
    effects: {(at crate2 distributor0): 0.954, (available hoist1): 0.984, (clear crate2): 0.961,
      (clear pallet2): 0.961, (lifting hoist1 crate2): 0.957, (on crate2 pallet2): 0.973}
  (lift hoist1 crate2 pallet2 distributor1):
    success: 0.95
    effects: {(at crate2 distributor1): 0.995, (available hoist1): 0.971, (clear crate2): 0.995,
      (clear pallet2): 0.995, (lifting hoist1 crate2): 0.972, (on crate2 pallet2): 0.996}
  (lift hoist1 crate3 crate0 depot0):
    success: 0.929
    effects: {(at crate3 depot0): 0.986, (available hoist1): 0.965, (clear crate3): 0.951,
      (clear crate0): 0.951, (lifting hoist1 crate3): 0.952, (on crate3 crate0): 0.986}
  (lift hoist1 crate3 crate0 distributor0):
    success: 0.943
    effects: {(available hoist1): 0.97, (clear crate3): 0.981, (clear crate0): 0.981,
      (lifting hoist1 crate3): 0.993, (on crate3 crate0): 0.986}
  (lift hoist1 crate3 crate0 distributor1):
    success: 0.905
    effects: {(at crate3 distributor1): 0.998, (available hoist1): 0.954, (clear crate3): 0.967,
      (clear crate0): 0.967, (lifting hoist1 crate3): 0.961, (on crate3 crate0): 0.995}
  (lift hoist1 crate3 crate1 depot0):
    success: 0.972
    effects: {(at crate3 depot0): 0.976, (clear crate3): 0.957, (clear crate1): 0.957,
      (lifting hoist1 crate3): 0.973, (on crate3 crate1): 0.95}
  (lift hoist1 crate3 crate1 distributor0):
    success: 0.969
    effects: {(at crate3 distributor0): 0.989, (available hoist1): 0.986, (clear crate3): 0.994,
      (clear crate1): 0.994, (lifting hoist1 crate3): 0.979, (on crate3 crate1): 0.968}
  (lift hoist1 crate3 crate1 distributor1):
    success: 0.946
    effects: {(at crate3 distributor1): 0.964, (available hoist1): 0.971, (clear crate3): 0.997,
      (clear crate1): 0.997, (lifting hoist1 crate3): 0.969, (on crate3 crate1): 0.97}
  (lift hoist1 crate3 crate2 depot0):
    success: 0.958
    effects: {(at crate3 depot0): 0.959, (available hoist1): 0.98, (lifting hoist1 crate3): 0.96,
      (on crate3 crate2): 0.958}
  (lift hoist1 crate3 crate2 distributor0):
    success: 0.927
    effects: {(at crate3 distributor0): 0.953, (available hoist1): 0.975, (clear crate3): 0.958,
      (clear crate2): 0.958, (lifting hoist1 crate3): 0.976, (on crate3 crate2): 0.995}
  (lift hoist1 crate3 crate2 distributor1):
    success: 0.941
    effects: {(at crate3 distributor1): 0.977, (available hoist1): 0.971, (clear crate3): 0.973,
      (clear crate2): 0.973, (lifting hoist1 crate3): 0.959, (on crate3 crate2): 0.971}
  (lift hoist1 crate3 crate3 depot0):
    success: 0.902
    effects: {(at crate3 depot0): 0.97, (available hoist1): 0.97, (clear crate3): 0.964,
      (lifting hoist1 crate3): 0.952, (on crate3 crate3): 0.999}
  (lift hoist1 crate3 crate3 distributor0):
    success: 0.927
    effects: {(at crate3 distributor0): 0.982, (available hoist1): 0.977, (clear crate3): 0.957,
      (lifting hoist1 crate3): 0.954, (on crate3 crate3): 0.963}
  (lift hoist1 crate3 crate3 distributor1):
    success: 0.981
    effects: {(at crate3 distributor1): 0.957, (available hoist1): 0.99, (clear crate3): 0.961,
      (lifting hoist1 crate3): 0.974, (on crate3 crate3): 0.955}
  (lift hoist1 crate3 pallet0 depot0):
    success: 0.954
    effects: {(at crate3 depot0): 0.998, (available hoist1): 0.966, (clear crate3): 0.998,
      (clear pallet0): 0.998, (lifting hoist1 crate3): 0.962, (on crate3 pallet0): 0.964}
  (lift hoist1 crate3 pallet0 distributor0):
    success: 0.956
    effects: {(at crate3 distributor0): 0.979, (available hoist1): 0.972, (clear crate3): 0.991,
      (clear pallet0): 0.991, (lifting hoist1 crate3): 0.979, (on crate3 pallet0): 0.987}
  (lift hoist1 crate3 pallet0 distributor1):
    success: 0.988
    effects: {(at crate3 distributor1): 0.951, (available hoist1): 0.984, (clear crate3): 0.958,
      (clear pallet0): 0.958, (lifting hoist1 crate3): 0.951, (on crate3 pallet0): 0.963}
  (lift hoist1 crate3 pallet1 depot0):
    success: 0.982
    effects: {(at crate3 depot0): 0.977, (available hoist1): 0.978, (clear crate3): 0.998,
      (clear pallet1): 0.998, (lifting hoist1 crate3): 0.969, (on crate3 pallet1): 0.996}
  (lift hoist1 crate3 pallet1 distributor0):
    success: 0.911
    effects: {(at crate3 distributor0): 0.982, (available hoist1): 0.981, (clear crate3): 0.987,
      (clear pallet1): 0.987, (lifting hoist1 crate3): 0.984, (on crate3 pallet1): 0.994}
  (lift hoist1 crate3 pallet1 distributor1):
    success: 0.966
    effects: {(at crate3 distributor1): 0.989, (available hoist1): 0.979, (clear crate3): 0.992,
      (clear pallet1): 0.992, (lifting hoist1 crate3): 0.957, (on crate3 pallet1): 0.974}
  (lift hoist1 crate3 pallet2 depot0):
    success: 0.964
    effects: {(available hoist1): 0.998, (clear crate3): 0.967, (clear pallet2): 0.967,
      (lifting hoist1 crate3): 0.964, (on crate3 pallet2): 0.957}
  (lift hoist1 crate3 pallet2 distributor0):
    success: 0.986
    effects: {(at crate3 distributor0): 0.985, (available hoist1): 0.997, (clear crate3): 0.99,
      (clear pallet2): 0.99, (lifting hoist1 crate3): 0.986, (on crate3 pallet2): 0.976}
  (lift hoist1 crate3 pallet2 distributor1):
    success: 0.915
    effects: {(at crate3 distributor1): 0.981, (available hoist1): 0.993, (clear crate3): 0.954,
      (clear pallet2): 0.954, (lifting hoist1 crate3): 0.999, (on crate3 pallet2): 0.967}
  (lift hoist2 crate0 crate0 depot0):
    success: 0.971
    effects: {(at crate0 depot0): 0.99, (available hoist2): 0.981, (clear crate0): 0.997,
      (lifting hoist2 crate0): 0.979, (on crate0 crate0): 0.991}
  (lift hoist2 crate0 crate0 distributor0):
    success: 0.935
    effects: {(at crate0 distributor0): 0.982, (available hoist2): 0.956, (clear crate0): 0.965,
      (lifting hoist2 crate0): 0.968, (on crate0 crate0): 0.985}
  (lift hoist2 crate0 crate0 distributor1):
    success: 0.92
    effects: {(at crate0 distributor1): 0.963, (available hoist2): 0.975, (clear crate0): 0.992,
      (lifting hoist2 crate0): 0.955, (on crate0 crate0): 0.968}
  (lift hoist2 crate0 crate1 depot0):
    success: 0.949
    effects: {(at crate0 depot0): 0.985, (available hoist2): 0.968, (clear crate0): 0.974,
      (clear crate1): 0.974, (lifting hoist2 crate0): 0.997, (on crate0 crate1): 0.984}
  (lift hoist2 crate0 crate1 distributor0):
    success: 0.981
    effects: {(at crate0 distributor0): 0.955, (available hoist2): 0.966, (clear crate0): 0.995,
      (clear crate1): 0.995, (lifting hoist2 crate0): 0.96, (on crate0 crate1): 0.969}
  (lift hoist2 crate0 crate1 distributor1):
    success: 0.901
    effects: {(at crate0 distributor1): 0.984, (available hoist2): 0.972, (clear crate0): 0.995,
      (clear crate1): 0.995, (lifting hoist2 crate0): 0.976, (on crate0 crate1): 0.992}
  (lift hoist2 crate0 crate2 depot0):
    success: 0.964
    effects: {(at crate0 depot0): 0.993, (available hoist2): 0.989, (clear crate0): 0.956,
      (clear crate2): 0.956, (lifting hoist2 crate0): 0.956, (on crate0 crate2): 0.958}
  (lift hoist2 crate0 crate2 distributor0):
    success: 0.944
    effects: {(at crate0 distributor0): 0.955, (available hoist2): 0.95, (clear crate0): 0.993,
      (clear crate2): 0.993, (lifting hoist2 crate0): 0.981, (on crate0 crate2): 0.997}
  (lift hoist2 crate0 crate2 distributor1):
    success: 0.947
    effects: {(at crate0 distributor1): 0.995, (available hoist2): 0.952, (clear crate0): 0.998,
      (clear crate2): 0.998, (lifting hoist2 crate0): 0.957, (on crate0 crate2): 0.956}
  (lift hoist2 crate0 crate3 depot0):
    success: 0.967
    effects: {(at crate0 depot0): 0.989, (available hoist2): 0.998, (clear crate0): 0.959,
      (clear crate3): 0.959, (lifting hoist2 crate0): 0.994, (on crate0 crate3): 0.968}
  (lift hoist2 crate0 crate3 distributor0):
    success: 0.925
    effects: {(at crate0 distributor0): 0.988, (available hoist2): 0.99, (clear crate0): 0.971,
      (clear crate3): 0.971, (lifting hoist2 crate0): 0.987, (on crate0 crate3): 0.985}
  (lift hoist2 crate0 crate3 distributor1):
    success: 0.981
    effects: {(at crate0 distributor1): 0.979, (available hoist2): 0.968, (clear crate0): 0.978,
      (clear crate3): 0.978, (lifting hoist2 crate0): 0.984, (on crate0 crate3): 0.988}
  (lift hoist2 crate0 pallet0 depot0):
    success: 0.984
    effects: {(at crate0 depot0): 0.953, (available hoist2): 0.987, (clear crate0): 0.999,
      (clear pallet0): 0.999, (lifting hoist2 crate0): 0.972, (on crate0 pallet0): 0.989}
  (lift hoist2 crate0 pallet0 distributor0):
    success: 0.985
    effects: {(at crate0 distributor0): 0.967, (available hoist2): 0.995, (clear crate0): 0.98,
      (clear pallet0): 0.98, (lifting hoist2 crate0): 0.951, (on crate0 pallet0): 0.958}
  (lift hoist2 crate0 pallet0 distributor1):
    success: 0.976
    effects: {(at crate0 distributor1): 0.969, (available hoist2): 0.979, (clear crate0): 0.979,
      (clear pallet0): 0.979, (lifting hoist2 crate0): 0.98, (on crate0 pallet0): 0.995}
  (lift hoist2 crate0 pallet1 depot0):
    success: 0.98
    effects: {(at crate0 depot0): 0.996, (available hoist2): 0.951, (clear crate0): 0.965,
      (clear pallet1): 0.965, (lifting hoist2 crate0): 0.985, (on crate0 pallet1): 0.998}
  (lift hoist2 crate0 pallet1 distributor0):
    success: 0.91
    effects: {(at crate0 distributor0): 0.953, (available hoist2): 0.995, (clear crate0): 0.96,
      (clear pallet1): 0.96, (lifting hoist2 crate0): 0.968, (on crate0 pallet1): 0.956}
  (lift hoist2 crate0 pallet1 distributor1):
    success: 0.906
    effects: {(at crate0 distributor1): 0.976, (available hoist2): 0.997, (clear crate0): 0.951,
      (clear pallet1): 0.951, (lifting hoist2 crate0): 0.997, (on crate0 pallet1): 0.952}
  (lift hoist2 crate0 pallet2 depot0):
    success: 0.908
    effects: {(at crate0 depot0): 0.972, (available hoist2): 0.954, (clear crate0): 0.959,
      (clear pallet2): 0.959, (lifting hoist2 crate0): 0.978, (on crate0 pallet2): 0.995}
  (lift hoist2 crate0 pallet2 distributor0):
    success: 0.988
    effects: {(at crate0 distributor0): 0.969, (available hoist2): 0.982, (clear crate0): 0.978,
      (clear pallet2): 0.978, (lifting hoist2 crate0): 0.959, (on crate0 pallet2): 0.966}
  (lift hoist2 crate0 pallet2 distributor1):
    success: 0.933
    effects: {(at crate0 distributor1): 0.982, (available hoist2): 0.967, (lifting hoist2 crate0): 0.97,
      (on crate0 pallet2): 0.952}
  (lift hoist2 crate1 crate0 depot0):
    success: 0.955
    effects: {(at crate1 depot0): 0.985, (available hoist2): 0.98, (clear crate1): 0.997,
      (clear crate0): 0.997, (lifting hoist2 crate1): 0.988, (on crate1 crate0): 0.971}
  (lift hoist2 crate1 crate0 distributor0):
    success: 0.944
    effects: {(at crate1 distributor0): 0.953, (available hoist2): 0.957, (clear crate1): 0.976,
      (clear crate0): 0.976, (lifting hoist2 crate1): 0.993, (on crate1 crate0): 0.999}
  (lift hoist2 crate1 crate0 distributor1):
    success: 0.932
    effects: {(at crate1 distributor1): 0.985, (available hoist2): 0.953, (clear crate1): 0.958,
      (clear crate0): 0.958, (lifting hoist2 crate1): 0.967, (on crate1 crate0): 0.987}
  (lift hoist2 crate1 crate1 depot0):
    success: 0.979
    effects: {(at crate1 depot0): 0.963, (available hoist2): 0.955, (clear crate1): 0.996,
      (lifting hoist2 crate1): 0.976, (on crate1 crate1): 0.971}
  (lift hoist2 crate1 crate1 distributor0):
    success: 0.943
    effects: {(at crate1 distributor0): 0.988, (available hoist2): 0.987, (clear crate1): 0.973,
      (lifting hoist2 crate1): 0.99}
  (lift hoist2 crate1 crate1 distributor1):
    success: 0.941
    effects: {(at crate1 distributor1): 0.968, (available hoist2): 0.974, (clear crate1): 0.987,
      (lifting hoist2 crate1): 0.972, (on crate1 crate1): 0.989}
  (lift hoist2 crate1 crate2 depot0):
    success: 0.916
    effects: {(at crate1 depot0): 0.968, (available hoist2): 0.979, (clear crate1): 0.959,
      (clear crate2): 0.959, (lifting hoist2 crate1): 0.962, (on crate1 crate2): 0.986}
  (lift hoist2 crate1 crate2 distributor0):
    success: 0.96
    effects: {(at crate1 distributor0): 0.978, (available hoist2): 0.985, (clear crate1): 0.973,
      (clear crate2): 0.973, (lifting hoist2 crate1): 0.984, (on crate1 crate2): 0.979}
  (lift hoist2 crate1 crate2 distributor1):
    success: 0.921
    effects: {(at crate1 distributor1): 0.963, (available hoist2): 0.974, (clear crate1): 0.982,
      (clear crate2): 0.982, (lifting hoist2 crate1): 0.956, (on crate1 crate2): 0.984}
  (lift hoist2 crate1 crate3 depot0):
    success: 0.969
    effects: {(at crate1 depot0): 0.987, (available hoist2): 0.99, (clear crate1): 0.995,
      (clear crate3): 0.995, (lifting hoist2 crate1): 0.989, (on crate1 crate3): 0.999}
  (lift hoist2 crate1 crate3 distributor0):
    success: 0.972
    effects: {(at crate1 distributor0): 0.977, (available hoist2): 0.991, (clear crate1): 0.959,
      (clear crate3): 0.959, (lifting hoist2 crate1): 0.978, (on crate1 crate3): 0.962}
  (lift hoist2 crate1 crate3 distributor1):
    success: 0.97
    effects: {(at crate1 distributor1): 0.96, (available hoist2): 0.982, (clear crate1): 0.989,
      (clear crate3): 0.989, (lifting hoist2 crate1): 0.993, (on crate1 crate3): 0.95}
  (lift hoist2 crate1 pallet0 depot0):
    success: 0.927
    effects: {(at crate1 depot0): 0.968, (available hoist2): 0.957, (clear crate1): 0.956,
      (clear pallet0): 0.956, (lifting hoist2 crate1): 0.971, (on crate1 pallet0): 0.992}
  (lift hoist2 crate1 pallet0 distributor0):
    success: 0.979
    effects: {(at crate1 distributor0): 0.961, (available hoist2): 0.991, (clear crate1): 0.955,
      (clear pallet0): 0.955, (on crate1 pallet0): 0.965}
  (lift hoist2 crate1 pallet0 distributor1):
    success: 0.97
    effects: {(at crate1 distributor1): 0.974, (available hoist2): 0.969, (clear crate1): 0.994,
      (clear pallet0): 0.994, (lifting hoist2 crate1): 0.987, (on crate1 pallet0): 0.954}
  (lift hoist2 crate1 pallet1 depot0):
    success: 0.988
    effects: {(at crate1 depot0): 0.959, (available hoist2): 0.964, (clear crate1): 0.982,
      (clear pallet1): 0.982, (lifting hoist2 crate1): 0.994, (on crate1 pallet1): 0.953}
  (lift hoist2 crate1 pallet1 distributor0):
    success: 0.935
    effects: {(at crate1 distributor0): 0.963, (available hoist2): 0.974, (clear crate1): 0.986,
      (clear pallet1): 0.986, (lifting hoist2 crate1): 0.979, (on crate1 pallet1): 0.973}
  (lift hoist2 crate1 pallet1 distributor1):
    success: 0.945
    effects: {(at crate1 distributor1): 0.996, (available hoist2): 0.994, (clear crate1): 0.975,
      (clear pallet1): 0.975, (lifting hoist2 crate1): 0.952, (on crate1 pallet1): 0.956}
  (lift hoist2 crate1 pallet2 depot0):
    success: 0.924
    effects: {(at crate1 depot0): 0.994, (available hoist2): 0.967, (clear crate1): 0.978,
      (clear pallet2): 0.978, (lifting hoist2 crate1): 0.994, (on crate1 pallet2): 0.952}
  (lift hoist2 crate1 pallet2 distributor0):
    success: 0.951
    effects: {(at crate1 distributor0): 0.952, (available hoist2): 0.97, (clear crate1): 0.982,
      (clear pallet2): 0.982, (lifting hoist2 crate1): 0.961, (on crate1 pallet2): 0.983}
  (lift hoist2 crate1 pallet2 distributor1):
    success: 0.954
    effects: {(at crate1 distributor1): 0.982, (available hoist2): 0.968, (clear crate1): 0.951,
      (clear pallet2): 0.951, (lifting hoist2 crate1): 0.999, (on crate1 pallet2): 0.951}
  (lift hoist2 crate2 crate0 depot0):
    success: 0.903
    effects: {(at crate2 depot0): 0.988, (available hoist2): 0.978, (clear crate2): 0.989,
      (clear crate0): 0.989, (lifting hoist2 crate2): 0.954, (on crate2 crate0): 0.97}
  (lift hoist2 crate2 crate0 distributor0):
    success: 0.969
    effects: {(at crate2 distributor0): 0.958, (available hoist2): 0.965, (clear crate2): 0.987,
      (clear crate0): 0.987, (lifting hoist2 crate2): 0.957, (on crate2 crate0): 0.975}
  (lift hoist2 crate2 crate0 distributor1):
    success: 0.959
    effects: {(at crate2 distributor1): 0.988, (available hoist2): 0.994, (clear crate2): 0.965,
      (clear crate0): 0.965, (lifting hoist2 crate2): 0.965, (on crate2 crate0): 0.999}
  (lift hoist2 crate2 crate1 depot0):
    success: 0.938
    effects: {(at crate2 depot0): 0.984, (available hoist2): 0.977, (clear crate2): 0.986,
      (clear crate1): 0.986, (lifting hoist2 crate2): 0.961, (on crate2 crate1): 0.965}
  (lift hoist2 crate2 crate1 distributor0):
    success: 0.95
    effects: {(at crate2 distributor0): 0.981, (available hoist2): 0.97, (clear crate2): 0.985,
      (clear crate1): 0.985, (lifting hoist2 crate2): 0.956, (on crate2 crate1): 0.995}
  (lift hoist2 crate2 crate1 distributor1):
    success: 0.925
    effects: {(at crate2 distributor1): 0.987, (available hoist2): 0.98, (clear crate2): 0.951,
      (clear crate1): 0.951, (lifting hoist2 crate2): 0.964, (on crate2 crate1): 0.989}
  (lift hoist2 crate2 crate2 depot0):
    success: 0.946
    effects: {(at crate2 depot0): 0.969, (available hoist2): 0.952, (clear crate2): 0.968,
      (lifting hoist2 crate2): 0.973, (on crate2 crate2): 0.988}
  (lift hoist2 crate2 crate2 distributor0):
    success: 0.907
    effects: {(at crate2 distributor0): 0.991, (available hoist2): 0.977, (clear crate2): 0.982,
      (lifting hoist2 crate2): 0.963, (on crate2 crate2): 0.975}
  (lift hoist2 crate2 crate2 distributor1):
    success: 0.931
    effects: {(at crate2 distributor1): 0.959, (available hoist2): 0.983, (clear crate2): 0.973,
      (lifting hoist2 crate2): 0.975, (on crate2 crate2): 0.973}
  (lift hoist2 crate2 crate3 depot0):
    success: 0.969
    effects: {(at crate2 depot0): 0.996, (available hoist2): 0.983, (clear crate2): 0.963,
      (clear crate3): 0.963, (lifting hoist2 crate2): 0.977, (on crate2 crate3): 0.989}
  (lift hoist2 crate2 crate3 distributor0):
    success: 0.966
    effects: {(at crate2 distributor0): 0.981, (available hoist2): 0.956, (clear crate2): 0.99,
      (clear crate3): 0.99, (lifting hoist2 crate2): 0.958, (on crate2 crate3): 0.97}
  (lift hoist2 crate2 crate3 distributor1):
    success: 0.905
    effects: {(at crate2 distributor1): 0.969, (available hoist2): 0.953, (clear crate2): 0.976,
      (clear crate3): 0.976, (lifting hoist2 crate2): 0.998, (on crate2 crate3): 0.961}
  (lift hoist2 crate2 pallet0 depot0):
    success: 0.938
    effects: {(at crate2 depot0): 0.968, (available hoist2): 0.968, (clear crate2): 0.999,
      (clear pallet0): 0.999, (lifting hoist2 crate2): 0.96, (on crate2 pallet0): 0.965}
  (lift hoist2 crate2 pallet0 distributor0):
    success: 0.932
    effects: {(at crate2 distributor0): 0.996, (available hoist2): 0.953, (clear crate2): 0.971,
      (clear pallet0): 0.971, (lifting hoist2 crate2): 0.989, (on crate2 pallet0): 0.978}
  (lift hoist2 crate2 pallet0 distributor1):
    success: 0.922
    effects: {(at crate2 distributor1): 0.951, (available hoist2): 0.954, (clear crate2): 0.98,
      (clear pallet0): 0.98, (lifting hoist2 crate2): 0.99, (on crate2 pallet0): 0.977}
  (lift hoist2 crate2 pallet1 depot0):
    success: 0.934
    effects: {(at crate2 depot0): 0.96, (available hoist2): 0.969, (clear crate2): 0.998,
      (clear pallet1): 0.998, (lifting hoist2 crate2): 0.998, (on crate2 pallet1): 0.95}
  (lift hoist2 crate2 pallet1 distributor0):
    success: 0.945
    effects: {(at crate2 distributor0): 0.994, (available hoist2): 0.98, (clear crate2): 0.971,
      (clear pallet1): 0.971, (lifting hoist2 crate2): 0.967, (on crate2 pallet1): 0.977}
  (lift hoist2 crate2 pallet1 distributor1):
    success: 0.93
    effects: {(at crate2 distributor1): 0.95, (available hoist2): 0.982, (clear crate2): 0.97,
      (clear pallet1): 0.97, (lifting hoist2 crate2): 0.983, (on crate2 pallet1): 0.985}
  (lift hoist2 crate2 pallet2 depot0):
    success: 0.905
    effects: {(at crate2 depot0): 0.984, (available hoist2): 0.973, (clear crate2): 0.975,
      (clear pallet2): 0.975, (lifting hoist2 crate2): 0.953, (on crate2 pallet2): 0.972}
  (lift hoist2 crate2 pallet2 distributor0):
    success: 0.973
    effects: {(at crate2 distributor0): 0.999, (available hoist2): 0.974, (clear crate2): 0.959,
      (clear pallet2): 0.959, (lifting hoist2 crate2): 0.976, (on crate2 pallet2): 0.977}
  (lift hoist2 crate2 pallet2 distributor1):
    success: 0.942
    effects: {(at crate2 distributor1): 0.957, (available hoist2): 0.989, (clear crate2): 0.967,
      (clear pallet2): 0.967, (lifting hoist2 crate2): 0.979, (on crate2 pallet2): 0.981}
  (lift hoist2 crate3 crate0 depot0):
    success: 0.967
    effects: {(at crate3 depot0): 0.968, (available hoist2): 0.959, (clear crate3): 0.992,
      (clear crate0): 0.992, (lifting hoist2 crate3): 0.977, (on crate3 crate0): 0.96}
  (lift hoist2 crate3 crate0 distributor0):
    success: 0.956
    effects: {(at crate3 distributor0): 0.965, (available hoist2): 0.987, (clear crate3): 0.993,
      (clear crate0): 0.993, (on crate3 crate0): 0.979}
  (lift hoist2 crate3 crate0 distributor1):
    success: 0.989
    effects: {(at crate3 distributor1): 0.974, (available hoist2): 0.973, (clear crate3): 0.973,
      (clear crate0): 0.973, (lifting hoist2 crate3): 0.966, (on crate3 crate0): 0.994}
  (lift hoist2 crate3 crate1 depot0):
    success: 0.942
    effects: {(at crate3 depot0): 0.972, (available hoist2): 0.955, (clear crate3): 0.976,
      (clear crate1): 0.976, (lifting hoist2 crate3): 0.99, (on crate3 crate1): 0.95}
  (lift hoist2 crate3 crate1 distributor0):
    success: 0.964
    effects: {(at crate3 distributor0): 0.956, (available hoist2): 0.996, (clear crate3): 0.987,
      (clear crate1): 0.987, (lifting hoist2 crate3): 0.979, (on crate3 crate1): 0.973}
  (lift hoist2 crate3 crate1 distributor1):
    success: 0.983
    effects: {(at crate3 distributor1): 0.958, (available hoist2): 0.953, (clear crate3): 0.989,
      (clear crate1): 0.989, (lifting hoist2 crate3): 0.962, (on crate3 crate1): 0.96}
  (lift hoist2 crate3 crate2 depot0):
    success: 0.927
    effects: {(at crate3 depot0): 0.966, (available hoist2): 0.973, (clear crate3): 0.985,
      (clear crate2): 0.985, (lifting hoist2 crate3): 0.973, (on crate3 crate2): 0.964}
  (lift hoist2 crate3 crate2 distributor0):
    success: 0.948
    effects: {(at crate3 distributor0): 0.951, (available hoist2): 0.967, (clear crate3): 0.974,
      (clear crate2): 0.974, (lifting hoist2 crate3): 0.997, (on crate3 crate2): 0.964}
  (lift hoist2 crate3 crate2 distributor1):
    success: 0.948
    effects: {(at crate3 distributor1): 0.976, (available hoist2): 0.997, (clear crate3): 0.954,
      (clear crate2): 0.954, (lifting hoist2 crate3): 0.966, (on crate3 crate2): 0.981}
  (lift hoist2 crate3 crate3 depot0):
    success: 0.937
    effects: {(at crate3 depot0): 0.985, (available hoist2): 0.985, (clear crate3): 0.989,
      (lifting hoist2 crate3): 0.951, (on crate3 crate3): 0.992}
  (lift hoist2 crate3 crate3 distributor0):
    success: 0.966
    effects: {(at crate3 distributor0): 0.957, (available hoist2): 0.95, (clear crate3): 0.969,
      (lifting hoist2 crate3): 0.99, (on crate3 crate3): 0.983}
  (lift hoist2 crate3 crate3 distributor1):
    success: 0.949
    effects: {(at crate3 distributor1): 0.958, (available hoist2): 0.958, (clear crate3): 0.959,
      (lifting hoist2 crate3): 0.965, (on crate3 crate3): 0.984}
  (lift hoist2 crate3 pallet0 depot0):
    success: 0.921
    effects: {(at crate3 depot0): 0.993, (available hoist2): 0.959, (clear crate3): 0.987,
      (clear pallet0): 0.987, (lifting hoist2 crate3): 0.955, (on crate3 pallet0): 0.975}
  (lift hoist2 crate3 pallet0 distributor0):
    success: 0.914
    effects: {(at crate3 distributor0): 0.954, (available hoist2): 0.987, (clear crate3): 0.979,
      (clear pallet0): 0.979, (lifting hoist2 crate3): 0.955, (on crate3 pallet0): 0.954}
  (lift hoist2 crate3 pallet0 distributor1):
    success: 0.904
    effects: {(at crate3 distributor1): 0.958, (available hoist2): 0.971, (clear crate3): 0.971,
      (clear pallet0): 0.971, (lifting hoist2 crate3): 0.958}
  (lift hoist2 crate3 pallet1 depot0):
    success: 0.914
    effects: {(at crate3 depot0): 0.981, (available hoist2): 0.981, (clear crate3): 0.954,
      (clear pallet1): 0.954, (lifting hoist2 crate3): 0.988, (on crate3 pallet1): 0.951}
  (lift hoist2 crate3 pallet1 distributor0):
    success: 0.956
    effects: {(at crate3 distributor0): 0.969, (available hoist2): 0.981, (clear crate3): 0.989,
      (clear pallet1): 0.989, (lifting hoist2 crate3): 0.982, (on crate3 pallet1): 0.99}
  (lift hoist2 crate3 pallet1 distributor1):
    success: 0.956
    effects: {(at crate3 distributor1): 0.964, (available hoist2): 0.979, (clear crate3): 0.982,
      (clear pallet1): 0.982, (lifting hoist2 crate3): 0.963, (on crate3 pallet1): 0.968}
  (lift hoist2 crate3 pallet2 depot0):
    success: 0.923
    effects: {(at crate3 depot0): 0.963, (available hoist2): 0.996, (clear crate3): 0.999,
      (clear pallet2): 0.999, (lifting hoist2 crate3): 0.967, (on crate3 pallet2): 0.955}
  (lift hoist2 crate3 pallet2 distributor0):
    success: 0.908
    effects: {(at crate3 distributor0): 0.991, (available hoist2): 0.997, (clear crate3): 0.983,
      (clear pallet2): 0.983, (lifting hoist2 crate3): 0.969, (on crate3 pallet2): 0.989}
  (lift hoist2 crate3 pallet2 distributor1):
    success: 0.961
    effects: {(at crate3 distributor1): 0.998, (available hoist2): 0.951, (clear crate3): 0.977,
      (clear pallet2): 0.977, (lifting hoist2 crate3): 0.953, (on crate3 pallet2): 0.989}
  (load hoist0 crate0 truck0 depot0):
    success: 0.972
    effects: {(available hoist0): 0.982, (in crate0 truck0): 0.961, (lifting hoist0 crate0): 0.979}
  (load hoist0 crate0 truck0 distributor0):
    success: 0.902
    effects: {(available hoist0): 0.957, (in crate0 truck0): 0.954, (lifting hoist0 crate0): 0.992}
  (load hoist0 crate0 truck0 distributor1):
    success: 0.989
    effects: {(available hoist0): 0.995, (in crate0 truck0): 0.993, (lifting hoist0 crate0): 0.955}
  (load hoist0 crate0 truck1 depot0):
    success: 0.987
    effects: {(available hoist0): 0.973, (in crate0 truck1): 0.981, (lifting hoist0 crate0): 0.981}
  (load hoist0 crate0 truck1 distributor0):
    success: 0.96
    effects: {(available hoist0): 0.973, (in crate0 truck1): 0.993, (lifting hoist0 crate0): 0.985}
  (load hoist0 crate0 truck1 distributor1):
    success: 0.901
    effects: {(available hoist0): 0.993, (in crate0 truck1): 0.999, (lifting hoist0 crate0): 0.957}
  (load hoist0 crate1 truck0 depot0):
    success: 0.986
    effects: {(available hoist0): 0.989, (in crate1 truck0): 0.993, (lifting hoist0 crate1): 0.983}
  (load hoist0 crate1 truck0 distributor0):
    success: 0.99
    effects: {(available hoist0): 0.967, (in crate1 truck0): 0.999, (lifting hoist0 crate1): 0.974}
  (load hoist0 crate1 truck0 distributor1):
    success: 0.933
    effects: {(available hoist0): 0.973, (in crate1 truck0): 0.966, (lifting hoist0 crate1): 0.962}
  (load hoist0 crate1 truck1 depot0):
    success: 0.92
    effects: {(available hoist0): 0.98, (in crate1 truck1): 0.984, (lifting hoist0 crate1): 0.982}
  (load hoist0 crate1 truck1 distributor0):
    success: 0.956
    effects: {(available hoist0): 0.992, (in crate1 truck1): 0.958, (lifting hoist0 crate1): 0.952}
  (load hoist0 crate1 truck1 distributor1):
    success: 0.932
    effects: {(available hoist0): 0.952, (in crate1 truck1): 0.951, (lifting hoist0 crate1): 0.991}
  (load hoist0 crate2 truck0 depot0):
    success: 0.92
    effects: {(available hoist0): 0.965, (in crate2 truck0): 0.965, (lifting hoist0 crate2): 0.977}
  (load hoist0 crate2 truck0 distributor0):
    success: 0.946
    effects: {(available hoist0): 0.982, (in crate2 truck0): 0.977, (lifting hoist0 crate2): 0.984}
  (load hoist0 crate2 truck0 distributor1):
    success: 0.915
    effects: {(available hoist0): 0.987, (in crate2 truck0): 0.971, (lifting hoist0 crate2): 0.993}
  (load hoist0 crate2 truck1 depot0):
    success: 0.986
    effects: {(available hoist0): 0.992, (in crate2 truck1): 0.987, (lifting hoist0 crate2): 0.972}
  (load hoist0 crate2 truck1 distributor0):
    success: 0.938
    effects: {(available hoist0): 0.994, (in crate2 truck1): 0.973, (lifting hoist0 crate2): 0.986}
  (load hoist0 crate2 truck1 distributor1):
    success: 0.949
    effects: {(available hoist0): 0.976, (in crate2 truck1): 0.96, (lifting hoist0 crate2): 0.99}
  (load hoist0 crate3 truck0 depot0):
    success: 0.946
    effects: {(available hoist0): 0.986, (in crate3 truck0): 0.968, (lifting hoist0 crate3): 0.977}
  (load hoist0 crate3 truck0 distributor0):
    success: 0.985
    effects: {(available hoist0): 0.994, (in crate3 truck0): 0.981, (lifting hoist0 crate3): 0.965}
  (load hoist0 crate3 truck0 distributor1):
    success: 0.971
    effects: {(available hoist0): 0.986, (in crate3 truck0): 0.981, (lifting hoist0 crate3): 0.987}
  (load hoist0 crate3 truck1 depot0):
    success: 0.965
    effects: {(available hoist0): 0.987, (in crate3 truck1): 0.986, (lifting hoist0 crate3): 0.966}
  (load hoist0 crate3 truck1 distributor0):
    success: 0.939
    effects: {(available hoist0): 0.952, (in crate3 truck1): 0.97, (lifting hoist0 crate3): 0.985}
  (load hoist0 crate3 truck1 distributor1):
    success: 0.932
    effects: {(available hoist0): 0.972, (in crate3 truck1): 0.997, (lifting hoist0 crate3): 0.992}
  (load hoist1 crate0 truck0 depot0):
    success: 0.908
    effects: {(available hoist1): 0.986, (in crate0 truck0): 0.975, (lifting hoist1 crate0): 0.97}
  (load hoist1 crate0 truck0 distributor0):
    success: 0.953
    effects: {(available hoist1): 0.994, (in crate0 truck0): 0.952, (lifting hoist1 crate0): 0.954}
  (load hoist1 crate0 truck0 distributor1):
    success: 0.937
    effects: {(available hoist1): 0.998, (in crate0 truck0): 0.959, (lifting hoist1 crate0): 0.95}
  (load hoist1 crate0 truck1 depot0):
    success: 0.927
    effects: {(available hoist1): 0.967, (in crate0 truck1): 0.959, (lifting hoist1 crate0): 0.953}
  (load hoist1 crate0 truck1 distributor0):
    success: 0.952
    effects: {(available hoist1): 0.953, (in crate0 truck1): 0.996, (lifting hoist1 crate0): 0.965}
  (load hoist1 crate0 truck1 distributor1):
    success: 0.978
    effects: {(available hoist1): 0.961, (in crate0 truck1): 0.951, (lifting hoist1 crate0): 0.991}
  (load hoist1 crate1 truck0 depot0):
    success: 0.947
    effects: {(available hoist1): 0.975, (in crate1 truck0): 0.993, (lifting hoist1 crate1): 0.975}
  (load hoist1 crate1 truck0 distributor0):
    success: 0.91
    effects: {(in crate1 truck0): 0.956, (lifting hoist1 crate1): 0.98}
  (load hoist1 crate1 truck0 distributor1):
    success: 0.955
    effects: {(available hoist1): 0.97, (lifting hoist1 crate1): 0.996}
  (load hoist1 crate1 truck1 depot0):
    success: 0.941
    effects: {(available hoist1): 0.962, (in crate1 truck1): 0.952, (lifting hoist1 crate1): 0.959}
  (load hoist1 crate1 truck1 distributor0):
    success: 0.934
    effects: {(available hoist1): 0.993, (in crate1 truck1): 0.985, (lifting hoist1 crate1): 0.963}
  (load hoist1 crate1 truck1 distributor1):
    success: 0.914
    effects: {(available hoist1): 0.968, (in crate1 truck1): 0.981, (lifting hoist1 crate1): 0.98}
  (load hoist1 crate2 truck0 depot0):
    success: 0.945
    effects: {(available hoist1): 0.999, (in crate2 truck0): 0.984, (lifting hoist1 crate2): 0.963}
  (load hoist1 crate2 truck0 distributor0):
    success: 0.976
    effects: {(available hoist1): 0.96, (in crate2 truck0): 0.992, (lifting hoist1 crate2): 0.997}
  (load hoist1 crate2 truck0 distributor1):
    success: 0.932
    effects: {(available hoist1): 0.963, (in crate2 truck0): 0.978, (lifting hoist1 crate2): 0.997}
  (load hoist1 crate2 truck1 depot0):
    success: 0.972
    effects: {(available hoist1): 0.988, (in crate2 truck1): 0.973, (lifting hoist1 crate2): 0.963}
  (load hoist1 crate2 truck1 distributor0):
    success: 0.904
    effects: {(available hoist1): 0.999, (in crate2 truck1): 0.989, (lifting hoist1 crate2): 0.967}
  (load hoist1 crate2 truck1 distributor1):
    success: 0.935
    effects: {(available hoist1): 0.978, (in crate2 truck1): 0.97, (lifting hoist1 crate2): 0.982}
  (load hoist1 crate3 truck0 depot0):
    success: 0.917
    effects: {(available hoist1): 0.956, (in crate3 truck0): 0.967, (lifting hoist1 crate3): 0.952}
  (load hoist1 crate3 truck0 distributor0):
    success: 0.968
    effects: {(available hoist1): 0.981, (in crate3 truck0): 0.966, (lifting hoist1 crate3): 0.964}
  (load hoist1 crate3 truck0 distributor1):
    success: 0.901
    effects: {(available hoist1): 0.957, (in crate3 truck0): 0.973, (lifting hoist1 crate3): 0.959}
  (load hoist1 crate3 truck1 depot0):
    success: 0.953
    effects: {(available hoist1): 0.995, (in crate3 truck1): 0.976, (lifting hoist1 crate3): 0.991}
  (load hoist1 crate3 truck1 distributor0):
    success: 0.974
    effects: {(available hoist1): 0.997, (in crate3 truck1): 0.974, (lifting hoist1 crate3): 0.983}
  (load hoist1 crate3 truck1 distributor1):
    success: 0.936
    effects: {(available hoist1): 0.952, (in crate3 truck1): 0.951, (lifting hoist1 crate3): 0.987}
  (load hoist2 crate0 truck0 depot0):
    success: 0.969
    effects: {(available hoist2): 0.972, (in crate0 truck0): 0.993, (lifting hoist2 crate0): 0.977}
  (load hoist2 crate0 truck0 distributor0):
    success: 0.984
    effects: {(available hoist2): 0.968, (in crate0 truck0): 0.962, (lifting hoist2 crate0): 0.989}
  (load hoist2 crate0 truck0 distributor1):
    success: 0.982
    effects: {(available hoist2): 0.967, (in crate0 truck0): 0.953, (lifting hoist2 crate0): 0.975}
  (load hoist2 crate0 truck1 depot0):
    success: 0.919
    effects: {(available hoist2): 0.964, (in crate0 truck1): 0.975}
  (load hoist2 crate0 truck1 distributor0):
    success: 0.902
    effects: {(available hoist2): 0.95, (in crate0 truck1): 0.978, (lifting hoist2 crate0): 0.974}
  (load hoist2 crate0 truck1 distributor1):
    success: 0.973
    effects: {(available hoist2): 0.968, (in crate0 truck1): 0.958, (lifting hoist2 crate0): 0.998}
  (load hoist2 crate1 truck0 depot0):
    success: 0.943
    effects: {(available hoist2): 0.959, (in crate1 truck0): 0.954, (lifting hoist2 crate1): 0.97}
  (load hoist2 crate1 truck0 distributor0):
    success: 0.956
    effects: {(available hoist2): 0.988, (in crate1 truck0): 0.984, (lifting hoist2 crate1): 0.959}
  (load hoist2 crate1 truck0 distributor1):
    success: 0.971
    effects: {(available hoist2): 0.993, (in crate1 truck0): 0.965, (lifting hoist2 crate1): 0.995}
  (load hoist2 crate1 truck1 depot0):
    success: 0.901
    effects: {(available hoist2): 0.959, (in crate1 truck1): 0.991, (lifting hoist2 crate1): 0.97}
  (load hoist2 crate1 truck1 distributor0):
    success: 0.952
    effects: {(available hoist2): 0.953, (in crate1 truck1): 0.983, (lifting hoist2 crate1): 0.953}
  (load hoist2 crate1 truck1 distributor1):
    success: 0.984
    effects: {(available hoist2): 0.956, (in crate1 truck1): 0.968, (lifting hoist2 crate1): 0.995}
  (load hoist2 crate2 truck0 depot0):
    success: 0.97
    effects: {(available hoist2): 0.987, (in crate2 truck0): 0.96, (lifting hoist2 crate2): 0.992}
  (load hoist2 crate2 truck0 distributor0):
    success: 0.958
    effects: {(available hoist2): 0.974, (in crate2 truck0): 0.974, (lifting hoist2 crate2): 0.963}
  (load hoist2 crate2 truck0 distributor1):
    success: 0.905
    effects: {(available hoist2): 0.98, (in crate2 truck0): 0.964, (lifting hoist2 crate2): 0.985}
  (load hoist2 crate2 truck1 depot0):
    success: 0.922
    effects: {(available hoist2): 0.996, (in crate2 truck1): 0.952, (lifting hoist2 crate2): 0.953}
  (load hoist2 crate2 truck1 distributor0):
    success: 0.984
    effects: {(available hoist2): 0.968, (in crate2 truck1): 0.969, (lifting hoist2 crate2): 0.967}
  (load hoist2 crate2 truck1 distributor1):
    success: 0.92
    effects: {(available hoist2): 0.97, (in crate2 truck1): 0.954, (lifting hoist2 crate2): 0.992}
  (load hoist2 crate3 truck0 depot0):
    success: 0.965
    effects: {(available hoist2): 0.961, (in crate3 truck0): 0.976, (lifting hoist2 crate3): 0.976}
  (load hoist2 crate3 truck0 distributor0):
    success: 0.99
    effects: {(available hoist2): 0.997, (in crate3 truck0): 0.977, (lifting hoist2 crate3): 0.958}
  (load hoist2 crate3 truck0 distributor1):
    success: 0.93
    effects: {(available hoist2): 0.965, (in crate3 truck0): 0.963, (lifting hoist2 crate3): 0.974}
  (load hoist2 crate3 truck1 depot0):
    success: 0.908
    effects: {(available hoist2): 0.964, (in crate3 truck1): 0.984, (lifting hoist2 crate3): 0.979}
  (load hoist2 crate3 truck1 distributor0):
    success: 0.951
    effects: {(available hoist2): 0.969, (in crate3 truck1): 0.991, (lifting hoist2 crate3): 0.978}
  (load hoist2 crate3 truck1 distributor1):
    success: 0.99
    effects: {(available hoist2): 0.973, (in crate3 truck1): 0.97, (lifting hoist2 crate3): 0.995}
  (unload hoist0 crate0 truck0 depot0):
    success: 0.969
    effects: {(available hoist0): 0.97, (in crate0 truck0): 0.955, (lifting hoist0 crate0): 0.961}
  (unload hoist0 crate0 truck0 distributor0):
    success: 0.943
    effects: {(available hoist0): 0.995, (in crate0 truck0): 0.954, (lifting hoist0 crate0): 0.992}
  (unload hoist0 crate0 truck0 distributor1):
    success: 0.924
    effects: {(available hoist0): 0.976, (in crate0 truck0): 0.977, (lifting hoist0 crate0): 0.952}
  (unload hoist0 crate0 truck1 depot0):
    success: 0.921
    effects: {(available hoist0): 0.967, (in crate0 truck1): 0.961, (lifting hoist0 crate0): 0.959}
  (unload hoist0 crate0 truck1 distributor0):
    success: 0.969
    effects: {(available hoist0): 0.996, (in crate0 truck1): 0.963, (lifting hoist0 crate0): 0.982}
  (unload hoist0 crate0 truck1 distributor1):
    success: 0.901
    effects: {(available hoist0): 0.999, (in crate0 truck1): 0.963, (lifting hoist0 crate0): 0.984}
  (unload hoist0 crate1 truck0 depot0):
    success: 0.977
    effects: {(available hoist0): 0.978, (in crate1 truck0): 0.97, (lifting hoist0 crate1): 0.99}
  (unload hoist0 crate1 truck0 distributor0):
    success: 0.917
    effects: {(available hoist0): 0.995, (in crate1 truck0): 0.956, (lifting hoist0 crate1): 0.962}
  (unload hoist0 crate1 truck0 distributor1):
    success: 0.932
    effects: {(available hoist0): 0.97, (in crate1 truck0): 0.993, (lifting hoist0 crate1): 0.975}
  (unload hoist0 crate1 truck1 depot0):
    success: 0.907
    effects: {(available hoist0): 0.959, (lifting hoist0 crate1): 0.997}
  (unload hoist0 crate1 truck1 distributor0):
    success: 0.911
    effects: {(available hoist0): 0.984, (in crate1 truck1): 0.994, (lifting hoist0 crate1): 0.961}
  (unload hoist0 crate1 truck1 distributor1):
    success: 0.911
    effects: {(available hoist0): 0.994, (in crate1 truck1): 0.952, (lifting hoist0 crate1): 0.999}
  (unload hoist0 crate2 truck0 depot0):
    success: 0.978
    effects: {(available hoist0): 0.959, (in crate2 truck0): 0.984, (lifting hoist0 crate2): 0.965}
  (unload hoist0 crate2 truck0 distributor0):
    success: 0.973
    effects: {(available hoist0): 0.992, (in crate2 truck0): 0.985, (lifting hoist0 crate2): 0.989}
  (unload hoist0 crate2 truck0 distributor1):
    success: 0.942
    effects: {(available hoist0): 0.972, (in crate2 truck0): 0.96, (lifting hoist0 crate2): 0.97}
  (unload hoist0 crate2 truck1 depot0):
    success: 0.942
    effects: {(available hoist0): 0.967, (in crate2 truck1): 0.991, (lifting hoist0 crate2): 0.998}
  (unload hoist0 crate2 truck1 distributor0):
    success: 0.936
    effects: {(available hoist0): 0.953, (in crate2 truck1): 0.956, (lifting hoist0 crate2): 0.975}
  (unload hoist0 crate2 truck1 distributor1):
    success: 0.97
    effects: {(available hoist0): 0.961, (in crate2 truck1): 0.992, (lifting hoist0 crate2): 0.988}
  (unload hoist0 crate3 truck0 depot0):
    success: 0.988
    effects: {(available hoist0): 0.966, (in crate3 truck0): 0.961, (lifting hoist0 crate3): 0.972}
  (unload hoist0 crate3 truck0 distributor0):
    success: 0.918
    effects: {(available hoist0): 0.974, (in crate3 truck0): 0.957, (lifting hoist0 crate3): 0.992}
  (unload hoist0 crate3 truck0 distributor1):
    success: 0.907
    effects: {(available hoist0): 0.992, (in crate3 truck0): 0.977, (lifting hoist0 crate3): 0.985}
  (unload hoist0 crate3 truck1 depot0):
    success: 0.943
    effects: {(available hoist0): 0.986, (in crate3 truck1): 0.952, (lifting hoist0 crate3): 0.96}
  (unload hoist0 crate3 truck1 distributor0):
    success: 0.953
    effects: {(available hoist0): 0.97, (in crate3 truck1): 0.966, (lifting hoist0 crate3): 0.965}
  (unload hoist0 crate3 truck1 distributor1):
    success: 0.931
    effects: {(available hoist0): 0.955, (in crate3 truck1): 0.962, (lifting hoist0 crate3): 0.971}
  (unload hoist1 crate0 truck0 depot0):
    success: 0.922
    effects: {(available hoist1): 0.953, (in crate0 truck0): 0.982, (lifting hoist1 crate0): 0.964}
  (unload hoist1 crate0 truck0 distributor0):
    success: 0.984
    effects: {(available hoist1): 0.96, (in crate0 truck0): 0.98, (lifting hoist1 crate0): 0.972}
  (unload hoist1 crate0 truck0 distributor1):
    success: 0.908
    effects: {(available hoist1): 0.961, (in crate0 truck0): 0.961, (lifting hoist1 crate0): 0.973}
  (unload hoist1 crate0 truck1 depot0):
    success: 0.919
    effects: {(available hoist1): 0.963, (in crate0 truck1): 0.96, (lifting hoist1 crate0): 0.962}
  (unload hoist1 crate0 truck1 distributor0):
    success: 0.919
    effects: {(available hoist1): 0.993, (in crate0 truck1): 0.982, (lifting hoist1 crate0): 0.954}
  (unload hoist1 crate0 truck1 distributor1):
    success: 0.964
    effects: {(available hoist1): 0.974, (in crate0 truck1): 0.954, (lifting hoist1 crate0): 0.955}
  (unload hoist1 crate1 truck0 depot0):
    success: 0.949
    effects: {(available hoist1): 0.991, (in crate1 truck0): 0.981, (lifting hoist1 crate1): 0.987}
  (unload hoist1 crate1 truck0 distributor0):
    success: 0.932
    effects: {(available hoist1): 0.953, (in crate1 truck0): 0.951, (lifting hoist1 crate1): 0.982}
  (unload hoist1 crate1 truck0 distributor1):
    success: 0.934
    effects: {(available hoist1): 0.998, (in crate1 truck0): 0.956, (lifting hoist1 crate1): 0.986}
  (unload hoist1 crate1 truck1 depot0):
    success: 0.9
    effects: {(available hoist1): 0.951, (in crate1 truck1): 0.957, (lifting hoist1 crate1): 0.998}
  (unload hoist1 crate1 truck1 distributor0):
    success: 0.964
    effects: {(available hoist1): 0.997, (in crate1 truck1): 0.98, (lifting hoist1 crate1): 0.98}
  (unload hoist1 crate1 truck1 distributor1):
    success: 0.91
    effects: {(available hoist1): 0.961, (in crate1 truck1): 0.956, (lifting hoist1 crate1): 0.983}
  (unload hoist1 crate2 truck0 depot0):
    success: 0.915
    effects: {(available hoist1): 0.994, (in crate2 truck0): 0.965, (lifting hoist1 crate2): 0.955}
  (unload hoist1 crate2 truck0 distributor0):
    success: 0.918
    effects: {(available hoist1): 0.959, (in crate2 truck0): 0.985, (lifting hoist1 crate2): 0.991}
  (unload hoist1 crate2 truck0 distributor1):
    success: 0.945
    effects: {(available hoist1): 0.962, (in crate2 truck0): 0.97, (lifting hoist1 crate2): 0.959}
  (unload hoist1 crate2 truck1 depot0):
    success: 0.931
    effects: {(available hoist1): 0.978, (in crate2 truck1): 0.951, (lifting hoist1 crate2): 0.952}
  (unload hoist1 crate2 truck1 distributor0):
    success: 0.984
    effects: {(available hoist1): 0.991, (in crate2 truck1): 0.98, (lifting hoist1 crate2): 0.97}
  (unload hoist1 crate2 truck1 distributor1):
    success: 0.938
    effects: {(available hoist1): 0.994, (in crate2 truck1): 0.981, (lifting hoist1 crate2): 0.985}
  (unload hoist1 crate3 truck0 depot0):
    success: 0.945
    effects: {(available hoist1): 0.991, (in crate3 truck0): 0.979, (lifting hoist1 crate3): 0.986}
  (unload hoist1 crate3 truck0 distributor0):
    success: 0.938
    effects: {(available hoist1): 0.972, (in crate3 truck0): 0.96, (lifting hoist1 crate3): 0.957}
  (unload hoist1 crate3 truck0 distributor1):
    success: 0.905
    effects: {(available hoist1): 0.999, (in crate3 truck0): 0.954, (lifting hoist1 crate3): 0.982}
  (unload hoist1 crate3 truck1 depot0):
    success: 0.978
    effects: {(available hoist1): 0.96, (in crate3 truck1): 0.953, (lifting hoist1 crate3): 0.978}
  (unload hoist1 crate3 truck1 distributor0):
    success: 0.971
    effects: {(available hoist1): 0.985, (in crate3 truck1): 0.981, (lifting hoist1 crate3): 0.988}
  (unload hoist1 crate3 truck1 distributor1):
    success: 0.943
    effects: {(available hoist1): 0.987, (in crate3 truck1): 0.969, (lifting hoist1 crate3): 0.983}
  (unload hoist2 crate0 truck0 depot0):
    success: 0.905
    effects: {(available hoist2): 0.956, (in crate0 truck0): 0.961, (lifting hoist2 crate0): 0.998}
  (unload hoist2 crate0 truck0 distributor0):
    success: 0.979
    effects: {(available hoist2): 0.973, (in crate0 truck0): 0.992, (lifting hoist2 crate0): 0.996}
  (unload hoist2 crate0 truck0 distributor1):
    success: 0.931
    effects: {(available hoist2): 0.955, (in crate0 truck0): 0.982, (lifting hoist2 crate0): 0.971}
  (unload hoist2 crate0 truck1 depot0):
    success: 0.924
    effects: {(available hoist2): 0.987, (in crate0 truck1): 0.969, (lifting hoist2 crate0): 0.963}
  (unload hoist2 crate0 truck1 distributor0):
    success: 0.932
    effects: {(available hoist2): 0.964, (in crate0 truck1): 0.999, (lifting hoist2 crate0): 0.959}
  (unload hoist2 crate0 truck1 distributor1):
    success: 0.922
    effects: {(available hoist2): 0.957, (in crate0 truck1): 0.978, (lifting hoist2 crate0): 0.967}
  (unload hoist2 crate1 truck0 depot0):
    success: 0.918
    effects: {(available hoist2): 0.956, (in crate1 truck0): 0.977, (lifting hoist2 crate1): 0.989}
  (unload hoist2 crate1 truck0 distributor0):
    success: 0.908
    effects: {(available hoist2): 0.985, (in crate1 truck0): 0.987, (lifting hoist2 crate1): 0.962}
  (unload hoist2 crate1 truck0 distributor1):
    success: 0.968
    effects: {(available hoist2): 0.967, (in crate1 truck0): 0.966, (lifting hoist2 crate1): 0.959}
  (unload hoist2 crate1 truck1 depot0):
    success: 0.912
    effects: {(available hoist2): 0.991, (in crate1 truck1): 0.956, (lifting hoist2 crate1): 0.972}
  (unload hoist2 crate1 truck1 distributor0):
    success: 0.959
    effects: {(available hoist2): 0.967, (in crate1 truck1): 0.96, (lifting hoist2 crate1): 0.97}
  (unload hoist2 crate1 truck1 distributor1):
    success: 0.932
    effects: {(available hoist2): 0.989, (in crate1 truck1): 0.985, (lifting hoist2 crate1): 0.986}
  (unload hoist2 crate2 truck0 depot0):
    success: 0.931
    effects: {(available hoist2): 0.961, (in crate2 truck0): 0.958, (lifting hoist2 crate2): 0.97}
  (unload hoist2 crate2 truck0 distributor0):
    success: 0.952
    effects: {(available hoist2): 0.959, (in crate2 truck0): 0.995, (lifting hoist2 crate2): 0.976}
  (unload hoist2 crate2 truck0 distributor1):
    success: 0.952
    effects: {(available hoist2): 0.993, (in crate2 truck0): 0.981, (lifting hoist2 crate2): 0.981}
  (unload hoist2 crate2 truck1 depot0):
    success: 0.955
    effects: {(available hoist2): 0.996, (in crate2 truck1): 0.991, (lifting hoist2 crate2): 0.953}
  (unload hoist2 crate2 truck1 distributor0):
    success: 0.909
    effects: {(available hoist2): 0.994, (in crate2 truck1): 0.953, (lifting hoist2 crate2): 0.962}
  (unload hoist2 crate2 truck1 distributor1):
    success: 0.914
    effects: {(available hoist2): 0.981, (in crate2 truck1): 0.996, (lifting hoist2 crate2): 0.989}
  (unload hoist2 crate3 truck0 depot0):
    success: 0.924
    effects: {(available hoist2): 0.954, (in crate3 truck0): 0.952, (lifting hoist2 crate3): 0.972}
  (unload hoist2 crate3 truck0 distributor0):
    success: 0.953
    effects: {(available hoist2): 0.956, (in crate3 truck0): 0.965, (lifting hoist2 crate3): 0.979}
  (unload hoist2 crate3 truck0 distributor1):
    success: 0.937
    effects: {(available hoist2): 0.977, (in crate3 truck0): 0.965, (lifting hoist2 crate3): 0.999}
  (unload hoist2 crate3 truck1 depot0):
    success: 0.97
    effects: {(available hoist2): 0.965, (in crate3 truck1): 0.958, (lifting hoist2 crate3): 0.953}
  (unload hoist2 crate3 truck1 distributor0):
    success: 0.908
    effects: {(available hoist2): 0.958, (in crate3 truck1): 0.999, (lifting hoist2 crate3): 0.971}
  (unload hoist2 crate3 truck1 distributor1):
    success: 0.913
    effects: {(available hoist2): 0.999, (in crate3 truck1): 0.982, (lifting hoist2 crate3): 0.97}
