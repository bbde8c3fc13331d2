facts:
  (clear tile_0-1): {appear: 0.002, disappear: 0.013}
  (clear tile_0-2): {appear: 0.002, disappear: 0.019}
  (clear tile_0-3): {appear: 0.008, disappear: 0.019}
  (clear tile_1-1): {appear: 0.004, disappear: 0.012}
  (clear tile_1-2): {appear: 0.009, disappear: 0.002}
  (clear tile_1-3): {appear: 0.001, disappear: 0.014}
  (clear tile_2-1): {appear: 0.002, disappear: 0.001}
  (clear tile_2-2): {appear: 0.004, disappear: 0.005}
  (clear tile_2-3): {disappear: 0.004}
  (clear tile_3-1): {appear: 0.009, disappear: 0.019}
  (clear tile_3-2): {appear: 0.001, disappear: 0.006}
  (clear tile_3-3): {disappear: 0.01}
  (painted tile_0-1 black): {appear: 0.006, disappear: 0.004}
  (painted tile_0-1 white): {appear: 0.003}
  (painted tile_0-2 white): {appear: 0.003, disappear: 0.003}
  (painted tile_0-3 black): {appear: 0.005, disappear: 0.014}
  (painted tile_0-3 white): {appear: 0.002, disappear: 0.01}
  (painted tile_1-1 black): {appear: 0.008, disappear: 0.017}
  (painted tile_1-1 white): {appear: 0.005, disappear: 0.003}
  (painted tile_1-2 black): {appear: 0.003, disappear: 0.018}
  (painted tile_1-2 white): {appear: 0.004, disappear: 0.006}
  (painted tile_1-3 black): {appear: 0.01, disappear: 0.002}
  (painted tile_1-3 white): {appear: 0.004, disappear: 0.016}
  (painted tile_2-1 black): {appear: 0.004, disappear: 0.003}
  (painted tile_2-1 white): {appear: 0.005, disappear: 0.008}
  (painted tile_2-2 black): {appear: 0.002, disappear: 0.02}
  (painted tile_2-2 white): {appear: 0.006, disappear: 0.012}
  (painted tile_2-3 black): {appear: 0.001, disappear: 0.005}
  (painted tile_2-3 white): {appear: 0.004, disappear: 0.011}
  (painted tile_3-1 black): {disappear: 0.004}
  (painted tile_3-1 white): {appear: 0.007, disappear: 0.016}
  (painted tile_3-2 black): {appear: 0.008, disappear: 0.01}
  (painted tile_3-2 white): {appear: 0.006, disappear: 0.009}
  (painted tile_3-3 black): {appear: 0.002, disappear: 0.019}
  (painted tile_3-3 white): {appear: 0.001, disappear: 0.003}
  (robot-at robot1 tile_0-1): {appear: 0.002, disappear: 0.012}
  (robot-at robot1 tile_0-2): {appear: 0.001, disappear: 0.01}
  (robot-at robot1 tile_0-3): {appear: 0.001, disappear: 0.002}
  (robot-at robot1 tile_1-1): {appear: 0.004, disappear: 0.003}
  (robot-at robot1 tile_1-2): {appear: 0.007, disappear: 0.009}
  (robot-at robot1 tile_1-3): {appear: 0.005, disappear: 0.01}
  (robot-at robot1 tile_2-1): {appear: 0.008}
  (robot-at robot1 tile_2-2): {appear: 0.003, disappear: 0.014}
  (robot-at robot1 tile_2-3): {appear: 0.009, disappear: 0.011}
  (robot-at robot1 tile_3-1): {appear: 0.005, disappear: 0.001}
  (robot-at robot1 tile_3-2): {appear: 0.01, disappear: 0.003}
  (robot-at robot1 tile_3-3): {appear: 0.006, disappear: 0.017}
  (robot-at robot2 tile_0-1): {appear: 0.01, disappear: 0.019}
  (robot-at robot2 tile_0-2): {appear: 0.001, disappear: 0.013}
  (robot-at robot2 tile_0-3): {appear: 0.008, disappear: 0.009}
  (robot-at robot2 tile_1-1): {appear: 0.003, disappear: 0.007}
  (robot-at robot2 tile_1-2): {appear: 0.003, disappear: 0.003}
  (robot-at robot2 tile_1-3): {appear: 0.004, disappear: 0.002}
  (robot-at robot2 tile_2-1): {appear: 0.01, disappear: 0.016}
  (robot-at robot2 tile_2-2): {appear: 0.002, disappear: 0.002}
  (robot-at robot2 tile_2-3): {appear: 0.007, disappear: 0.006}
  (robot-at robot2 tile_3-1): {appear: 0.007, disappear: 0.01}
  (robot-at robot2 tile_3-2): {appear: 0.001, disappear: 0.018}
  (robot-at robot2 tile_3-3): {appear: 0.008, disappear: 0.001}
  (robot-has robot1 black): {appear: 0.008, disappear: 0.008}
  (robot-has robot1 white): {appear: 0.01, disappear: 0.011}
  (robot-has robot2 black): {appear: 0.01, disappear: 0.007}
  (robot-has robot2 white): {appear: 0.002, disappear: 0.008}
actions:
  (change-color robot1 black black):
    success: 0.939
    effects: {(robot-has robot1 black): 0.951}
  (change-color robot1 black white):
    success: 0.979
    effects: {(robot-has robot1 black): 0.952, (robot-has robot1 white): 0.952}
  (change-color robot1 white black):
    success: 0.903
    effects: {(robot-has robot1 white): 0.971, (robot-has robot1 black): 0.971}
  (change-color robot1 white white):
    success: 0.974
    effects: {(robot-has robot1 white): 0.994}
  (change-color robot2 black black):
    success: 0.918
    effects: {(robot-has robot2 black): 0.978}
  (change-color robot2 black white):
    success: 0.982
    effects: {(robot-has robot2 black): 0.972, (robot-has robot2 white): 0.972}
  (change-color robot2 white black):
    success: 0.904
    effects: {(robot-has robot2 white): 0.989, (robot-has robot2 black): 0.989}
  (change-color robot2 white white):
    success: 0.983
    effects: {(robot-has robot2 white): 0.999}
  (down robot1 tile_0-1 tile_0-1):
    success: 0.943
    effects: {(clear tile_0-1): 0.966, (robot-at robot1 tile_0-1): 0.989}
  (down robot1 tile_0-1 tile_0-2):
    success: 0.967
    effects: {(clear tile_0-2): 0.999, (clear tile_0-1): 0.999, (robot-at robot1 tile_0-1): 0.996,
      (robot-at robot1 tile_0-2): 0.996}
  (down robot1 tile_0-1 tile_0-3):
    success: 0.983
    effects: {(clear tile_0-3): 0.953, (clear tile_0-1): 0.953, (robot-at robot1 tile_0-1): 0.969,
      (robot-at robot1 tile_0-3): 0.969}
  (down robot1 tile_0-1 tile_1-1):
    success: 0.963
    effects: {(clear tile_1-1): 0.953, (clear tile_0-1): 0.953, (robot-at robot1 tile_0-1): 0.974,
      (robot-at robot1 tile_1-1): 0.974}
  (down robot1 tile_0-1 tile_1-2):
    success: 0.949
    effects: {(clear tile_1-2): 0.987, (clear tile_0-1): 0.987, (robot-at robot1 tile_0-1): 0.955,
      (robot-at robot1 tile_1-2): 0.955}
  (down robot1 tile_0-1 tile_1-3):
    success: 0.967
    effects: {(clear tile_1-3): 0.992, (clear tile_0-1): 0.992, (robot-at robot1 tile_0-1): 0.983,
      (robot-at robot1 tile_1-3): 0.983}
  (down robot1 tile_0-1 tile_2-1):
    success: 0.943
    effects: {(clear tile_2-1): 0.99, (clear tile_0-1): 0.99, (robot-at robot1 tile_0-1): 0.963,
      (robot-at robot1 tile_2-1): 0.963}
  (down robot1 tile_0-1 tile_2-2):
    success: 0.948
    effects: {(clear tile_2-2): 0.968, (clear tile_0-1): 0.968, (robot-at robot1 tile_0-1): 0.971,
      (robot-at robot1 tile_2-2): 0.971}
  (down robot1 tile_0-1 tile_2-3):
    success: 0.945
    effects: {(clear tile_2-3): 0.989, (clear tile_0-1): 0.989, (robot-at robot1 tile_0-1): 0.955,
      (robot-at robot1 tile_2-3): 0.955}
  (down robot1 tile_0-1 tile_3-1):
    success: 0.971
    effects: {(clear tile_3-1): 0.974, (clear tile_0-1): 0.974, (robot-at robot1 tile_0-1): 0.998,
      (robot-at robot1 tile_3-1): 0.998}
  (down robot1 tile_0-1 tile_3-2):
    success: 0.902
    effects: {(clear tile_3-2): 0.998, (clear tile_0-1): 0.998, (robot-at robot1 tile_0-1): 0.977,
      (robot-at robot1 tile_3-2): 0.977}
  (down robot1 tile_0-1 tile_3-3):
    success: 0.915
    effects: {(clear tile_3-3): 0.982, (clear tile_0-1): 0.982, (robot-at robot1 tile_0-1): 0.988,
      (robot-at robot1 tile_3-3): 0.988}
  (down robot1 tile_0-2 tile_0-1):
    success: 0.961
    effects: {(clear tile_0-1): 0.953, (clear tile_0-2): 0.953, (robot-at robot1 tile_0-2): 0.988,
      (robot-at robot1 tile_0-1): 0.988}
  (down robot1 tile_0-2 tile_0-2):
    success: 0.946
    effects: {(clear tile_0-2): 0.971, (robot-at robot1 tile_0-2): 0.959}
  (down robot1 tile_0-2 tile_0-3):
    success: 0.962
    effects: {(clear tile_0-3): 0.997, (clear tile_0-2): 0.997, (robot-at robot1 tile_0-2): 0.954,
      (robot-at robot1 tile_0-3): 0.954}
  (down robot1 tile_0-2 tile_1-1):
    success: 0.984
    effects: {(clear tile_1-1): 0.978, (clear tile_0-2): 0.978, (robot-at robot1 tile_0-2): 0.97,
      (robot-at robot1 tile_1-1): 0.97}
  (down robot1 tile_0-2 tile_1-2):
    success: 0.963
    effects: {(clear tile_1-2): 0.992, (clear tile_0-2): 0.992, (robot-at robot1 tile_0-2): 0.977,
      (robot-at robot1 tile_1-2): 0.977}
  (down robot1 tile_0-2 tile_1-3):
    success: 0.926
    effects: {(clear tile_1-3): 0.951, (clear tile_0-2): 0.951, (robot-at robot1 tile_0-2): 0.991,
      (robot-at robot1 tile_1-3): 0.991}
  (down robot1 tile_0-2 tile_2-1):
    success: 0.9
    effects: {(clear tile_2-1): 0.979, (clear tile_0-2): 0.979, (robot-at robot1 tile_0-2): 0.968,
      (robot-at robot1 tile_2-1): 0.968}
  (down robot1 tile_0-2 tile_2-2):
    success: 0.906
    effects: {(clear tile_2-2): 0.954, (clear tile_0-2): 0.954, (robot-at robot1 tile_0-2): 0.958,
      (robot-at robot1 tile_2-2): 0.958}
  (down robot1 tile_0-2 tile_2-3):
    success: 0.984
    effects: {(clear tile_2-3): 0.984, (clear tile_0-2): 0.984, (robot-at robot1 tile_0-2): 0.973,
      (robot-at robot1 tile_2-3): 0.973}
  (down robot1 tile_0-2 tile_3-1):
    success: 0.927
    effects: {(clear tile_3-1): 0.983, (clear tile_0-2): 0.983, (robot-at robot1 tile_0-2): 0.956,
      (robot-at robot1 tile_3-1): 0.956}
  (down robot1 tile_0-2 tile_3-2):
    success: 0.951
    effects: {(clear tile_3-2): 0.995, (clear tile_0-2): 0.995, (robot-at robot1 tile_0-2): 0.983,
      (robot-at robot1 tile_3-2): 0.983}
  (down robot1 tile_0-2 tile_3-3):
    success: 0.936
    effects: {(clear tile_3-3): 0.956, (clear tile_0-2): 0.956, (robot-at robot1 tile_0-2): 0.953,
      (robot-at robot1 tile_3-3): 0.953}
  (down robot1 tile_0-3 tile_0-1):
    success: 0.958
    effects: {(clear tile_0-1): 0.993, (clear tile_0-3): 0.993, (robot-at robot1 tile_0-3): 0.988,
      (robot-at robot1 tile_0-1): 0.988}
  (down robot1 tile_0-3 tile_0-2):
    success: 0.9
    effects: {(clear tile_0-2): 0.986, (clear tile_0-3): 0.986, (robot-at robot1 tile_0-3): 0.965,
      (robot-at robot1 tile_0-2): 0.965}
  (down robot1 tile_0-3 tile_0-3):
    success: 0.969
    effects: {(clear tile_0-3): 0.985, (robot-at robot1 tile_0-3): 0.99}
  (down robot1 tile_0-3 tile_1-1):
    success: 0.936
    effects: {(clear tile_1-1): 0.99, (clear tile_0-3): 0.99, (robot-at robot1 tile_0-3): 0.989,
      (robot-at robot1 tile_1-1): 0.989}
  (down robot1 tile_0-3 tile_1-2):
    success: 0.979
    effects: {(clear tile_1-2): 0.961, (clear tile_0-3): 0.961, (robot-at robot1 tile_0-3): 0.982,
      (robot-at robot1 tile_1-2): 0.982}
  (down robot1 tile_0-3 tile_1-3):
    success: 0.971
    effects: {(clear tile_1-3): 0.999, (clear tile_0-3): 0.999, (robot-at robot1 tile_0-3): 0.96,
      (robot-at robot1 tile_1-3): 0.96}
  (down robot1 tile_0-3 tile_2-1):
    success: 0.927
    effects: {(clear tile_2-1): 0.974, (clear tile_0-3): 0.974, (robot-at robot1 tile_0-3): 0.962,
      (robot-at robot1 tile_2-1): 0.962}
  (down robot1 tile_0-3 tile_2-2):
    success: 0.962
    effects: {(clear tile_2-2): 0.97, (clear tile_0-3): 0.97, (robot-at robot1 tile_0-3): 0.976,
      (robot-at robot1 tile_2-2): 0.976}
  (down robot1 tile_0-3 tile_2-3):
    success: 0.975
    effects: {(clear tile_2-3): 0.961, (clear tile_0-3): 0.961, (robot-at robot1 tile_0-3): 0.963,
      (robot-at robot1 tile_2-3): 0.963}
  (down robot1 tile_0-3 tile_3-1):
    success: 0.903
    effects: {(clear tile_3-1): 0.991, (clear tile_0-3): 0.991, (robot-at robot1 tile_0-3): 0.975,
      (robot-at robot1 tile_3-1): 0.975}
  (down robot1 tile_0-3 tile_3-2):
    success: 0.926
    effects: {(clear tile_3-2): 0.963, (clear tile_0-3): 0.963, (robot-at robot1 tile_0-3): 0.975,
      (robot-at robot1 tile_3-2): 0.975}
  (down robot1 tile_0-3 tile_3-3):
    success: 0.969
    effects: {(clear tile_3-3): 0.999, (clear tile_0-3): 0.999, (robot-at robot1 tile_0-3): 0.959,
      (robot-at robot1 tile_3-3): 0.959}
  (down robot1 tile_1-1 tile_0-1):
    success: 0.949
    effects: {(clear tile_0-1): 0.951, (clear tile_1-1): 0.951, (robot-at robot1 tile_1-1): 0.986,
      (robot-at robot1 tile_0-1): 0.986}
  (down robot1 tile_1-1 tile_0-2):
    success: 0.964
    effects: {(clear tile_0-2): 0.988, (clear tile_1-1): 0.988, (robot-at robot1 tile_1-1): 0.974,
      (robot-at robot1 tile_0-2): 0.974}
  (down robot1 tile_1-1 tile_0-3):
    success: 0.939
    effects: {(clear tile_0-3): 0.958, (clear tile_1-1): 0.958, (robot-at robot1 tile_1-1): 0.963,
      (robot-at robot1 tile_0-3): 0.963}
  (down robot1 tile_1-1 tile_1-1):
    success: 0.917
    effects: {(clear tile_1-1): 0.99, (robot-at robot1 tile_1-1): 0.969}
  (down robot1 tile_1-1 tile_1-2):
    success: 0.915
    effects: {(clear tile_1-2): 0.961, (clear tile_1-1): 0.961, (robot-at robot1 tile_1-1): 0.987,
      (robot-at robot1 tile_1-2): 0.987}
  (down robot1 tile_1-1 tile_1-3):
    success: 0.969
    effects: {(clear tile_1-3): 0.954, (clear tile_1-1): 0.954, (robot-at robot1 tile_1-1): 0.989,
      (robot-at robot1 tile_1-3): 0.989}
  (down robot1 tile_1-1 tile_2-1):
    success: 0.94
    effects: {(clear tile_2-1): 0.969, (clear tile_1-1): 0.969, (robot-at robot1 tile_1-1): 0.958,
      (robot-at robot1 tile_2-1): 0.958}
  (down robot1 tile_1-1 tile_2-2):
    success: 0.971
    effects: {(clear tile_2-2): 0.988, (clear tile_1-1): 0.988, (robot-at robot1 tile_1-1): 0.998,
      (robot-at robot1 tile_2-2): 0.998}
  (down robot1 tile_1-1 tile_2-3):
    success: 0.931
    effects: {(clear tile_2-3): 0.975, (clear tile_1-1): 0.975, (robot-at robot1 tile_1-1): 0.969,
      (robot-at robot1 tile_2-3): 0.969}
  (down robot1 tile_1-1 tile_3-1):
    success: 0.959
    effects: {(clear tile_3-1): 0.97, (clear tile_1-1): 0.97, (robot-at robot1 tile_1-1): 0.977,
      (robot-at robot1 tile_3-1): 0.977}
  (down robot1 tile_1-1 tile_3-2):
    success: 0.918
    effects: {(clear tile_3-2): 0.981, (clear tile_1-1): 0.981, (robot-at robot1 tile_1-1): 0.958,
      (robot-at robot1 tile_3-2): 0.958}
  (down robot1 tile_1-1 tile_3-3):
    success: 0.903
    effects: {(clear tile_3-3): 0.995, (clear tile_1-1): 0.995, (robot-at robot1 tile_1-1): 0.971,
      (robot-at robot1 tile_3-3): 0.971}
  (down robot1 tile_1-2 tile_0-1):
    success: 0.91
    effects: {(clear tile_0-1): 0.978, (clear tile_1-2): 0.978, (robot-at robot1 tile_1-2): 0.96,
      (robot-at robot1 tile_0-1): 0.96}
  (down robot1 tile_1-2 tile_0-2):
    success: 0.945
    effects: {(clear tile_0-2): 0.971, (clear tile_1-2): 0.971, (robot-at robot1 tile_1-2): 0.982,
      (robot-at robot1 tile_0-2): 0.982}
  (down robot1 tile_1-2 tile_0-3):
    success: 0.926
    effects: {(clear tile_0-3): 0.967, (clear tile_1-2): 0.967, (robot-at robot1 tile_1-2): 0.951,
      (robot-at robot1 tile_0-3): 0.951}
  (down robot1 tile_1-2 tile_1-1):
    success: 0.971
    effects: {(clear tile_1-1): 0.967, (clear tile_1-2): 0.967, (robot-at robot1 tile_1-2): 0.96,
      (robot-at robot1 tile_1-1): 0.96}
  (down robot1 tile_1-2 tile_1-2):
    success: 0.96
    effects: {(clear tile_1-2): 0.98, (robot-at robot1 tile_1-2): 0.968}
  (down robot1 tile_1-2 tile_1-3):
    success: 0.945
    effects: {(clear tile_1-3): 0.983, (clear tile_1-2): 0.983, (robot-at robot1 tile_1-2): 0.988,
      (robot-at robot1 tile_1-3): 0.988}
  (down robot1 tile_1-2 tile_2-1):
    success: 0.946
    effects: {(clear tile_2-1): 0.953, (clear tile_1-2): 0.953, (robot-at robot1 tile_1-2): 0.991,
      (robot-at robot1 tile_2-1): 0.991}
  (down robot1 tile_1-2 tile_2-2):
    success: 0.961
    effects: {(clear tile_2-2): 0.97, (clear tile_1-2): 0.97, (robot-at robot1 tile_1-2): 0.997,
      (robot-at robot1 tile_2-2): 0.997}
  (down robot1 tile_1-2 tile_2-3):
    success: 0.928
    effects: {(clear tile_2-3): 0.981, (clear tile_1-2): 0.981, (robot-at robot1 tile_1-2): 0.97,
      (robot-at robot1 tile_2-3): 0.97}
  (down robot1 tile_1-2 tile_3-1):
    success: 0.904
    effects: {(clear tile_3-1): 0.97, (clear tile_1-2): 0.97, (robot-at robot1 tile_1-2): 0.996,
      (robot-at robot1 tile_3-1): 0.996}
  (down robot1 tile_1-2 tile_3-2):
    success: 0.974
    effects: {(clear tile_3-2): 0.973, (clear tile_1-2): 0.973, (robot-at robot1 tile_1-2): 0.978,
      (robot-at robot1 tile_3-2): 0.978}
  (down robot1 tile_1-2 tile_3-3):
    success: 0.987
    effects: {(clear tile_3-3): 0.961, (clear tile_1-2): 0.961, (robot-at robot1 tile_1-2): 0.982,
      (robot-at robot1 tile_3-3): 0.982}
  (down robot1 tile_1-3 tile_0-1):
    success: 0.954
    effects: {(clear tile_0-1): 0.991, (clear tile_1-3): 0.991, (robot-at robot1 tile_1-3): 0.979,
      (robot-at robot1 tile_0-1): 0.979}
  (down robot1 tile_1-3 tile_0-2):
    success: 0.989
    effects: {(clear tile_0-2): 0.983, (clear tile_1-3): 0.983, (robot-at robot1 tile_1-3): 0.974,
      (robot-at robot1 tile_0-2): 0.974}
  (down robot1 tile_1-3 tile_0-3):
    success: 0.988
    effects: {(clear tile_0-3): 0.953, (clear tile_1-3): 0.953, (robot-at robot1 tile_1-3): 0.96,
      (robot-at robot1 tile_0-3): 0.96}
  (down robot1 tile_1-3 tile_1-1):
    success: 0.955
    effects: {(clear tile_1-1): 0.967, (clear tile_1-3): 0.967, (robot-at robot1 tile_1-3): 0.967,
      (robot-at robot1 tile_1-1): 0.967}
  (down robot1 tile_1-3 tile_1-2):
    success: 0.955
    effects: {(clear tile_1-2): 0.981, (clear tile_1-3): 0.981, (robot-at robot1 tile_1-3): 0.966,
      (robot-at robot1 tile_1-2): 0.966}
  (down robot1 tile_1-3 tile_1-3):
    success: 0.978
    effects: {(clear tile_1-3): 0.991, (robot-at robot1 tile_1-3): 0.983}
  (down robot1 tile_1-3 tile_2-1):
    success: 0.921
    effects: {(clear tile_2-1): 0.984, (clear tile_1-3): 0.984, (robot-at robot1 tile_1-3): 0.989,
      (robot-at robot1 tile_2-1): 0.989}
  (down robot1 tile_1-3 tile_2-2):
    success: 0.981
    effects: {(clear tile_2-2): 0.97, (clear tile_1-3): 0.97, (robot-at robot1 tile_1-3): 0.957,
      (robot-at robot1 tile_2-2): 0.957}
  (down robot1 tile_1-3 tile_2-3):
    success: 0.921
    effects: {(clear tile_2-3): 0.988, (clear tile_1-3): 0.988, (robot-at robot1 tile_1-3): 0.97,
      (robot-at robot1 tile_2-3): 0.97}
  (down robot1 tile_1-3 tile_3-1):
    success: 0.926
    effects: {(clear tile_3-1): 0.956, (clear tile_1-3): 0.956, (robot-at robot1 tile_1-3): 0.995,
      (robot-at robot1 tile_3-1): 0.995}
  (down robot1 tile_1-3 tile_3-2):
    success: 0.967
    effects: {(clear tile_3-2): 0.968, (clear tile_1-3): 0.968, (robot-at robot1 tile_1-3): 0.952,
      (robot-at robot1 tile_3-2): 0.952}
  (down robot1 tile_1-3 tile_3-3):
    success: 0.925
    effects: {(clear tile_3-3): 0.968, (clear tile_1-3): 0.968, (robot-at robot1 tile_1-3): 0.963,
      (robot-at robot1 tile_3-3): 0.963}
  (down robot1 tile_2-1 tile_0-1):
    success: 0.902
    effects: {(clear tile_0-1): 0.991, (clear tile_2-1): 0.991, (robot-at robot1 tile_2-1): 0.97,
      (robot-at robot1 tile_0-1): 0.97}
  (down robot1 tile_2-1 tile_0-2):
    success: 0.911
    effects: {(robot-at robot1 tile_2-1): 0.977, (robot-at robot1 tile_0-2): 0.977}
  (down robot1 tile_2-1 tile_0-3):
    success: 0.97
    effects: {(clear tile_0-3): 0.951, (clear tile_2-1): 0.951, (robot-at robot1 tile_2-1): 0.973,
      (robot-at robot1 tile_0-3): 0.973}
  (down robot1 tile_2-1 tile_1-1):
    success: 0.954
    effects: {(clear tile_1-1): 0.954, (clear tile_2-1): 0.954, (robot-at robot1 tile_2-1): 0.958,
      (robot-at robot1 tile_1-1): 0.958}
  (down robot1 tile_2-1 tile_1-2):
    success: 0.962
    effects: {(clear tile_1-2): 0.97, (clear tile_2-1): 0.97, (robot-at robot1 tile_2-1): 0.962,
      (robot-at robot1 tile_1-2): 0.962}
  (down robot1 tile_2-1 tile_1-3):
    success: 0.938
    effects: {(clear tile_1-3): 0.971, (clear tile_2-1): 0.971, (robot-at robot1 tile_2-1): 0.979,
      (robot-at robot1 tile_1-3): 0.979}
  (down robot1 tile_2-1 tile_2-1):
    success: 0.938
    effects: {(clear tile_2-1): 0.975, (robot-at robot1 tile_2-1): 0.962}
  (down robot1 tile_2-1 tile_2-2):
    success: 0.98
    effects: {(clear tile_2-2): 0.963, (clear tile_2-1): 0.963, (robot-at robot1 tile_2-1): 0.983,
      (robot-at robot1 tile_2-2): 0.983}
  (down robot1 tile_2-1 tile_2-3):
    success: 0.916
    effects: {(clear tile_2-3): 0.963, (clear tile_2-1): 0.963, (robot-at robot1 tile_2-1): 0.965,
      (robot-at robot1 tile_2-3): 0.965}
  (down robot1 tile_2-1 tile_3-1):
    success: 0.907
    effects: {(clear tile_3-1): 0.997, (clear tile_2-1): 0.997, (robot-at robot1 tile_2-1): 0.987,
      (robot-at robot1 tile_3-1): 0.987}
  (down robot1 tile_2-1 tile_3-2):
    success: 0.907
    effects: {(clear tile_3-2): 0.992, (clear tile_2-1): 0.992, (robot-at robot1 tile_2-1): 0.974,
      (robot-at robot1 tile_3-2): 0.974}
  (down robot1 tile_2-1 tile_3-3):
    success: 0.904
    effects: {(clear tile_3-3): 0.955, (clear tile_2-1): 0.955, (robot-at robot1 tile_2-1): 0.981,
      (robot-at robot1 tile_3-3): 0.981}
  (down robot1 tile_2-2 tile_0-1):
    success: 0.939
    effects: {(clear tile_0-1): 0.975, (clear tile_2-2): 0.975, (robot-at robot1 tile_2-2): 0.983,
      (robot-at robot1 tile_0-1): 0.983}
  (down robot1 tile_2-2 tile_0-2):
    success: 0.986
    effects: {(clear tile_0-2): 0.962, (clear tile_2-2): 0.962, (robot-at robot1 tile_2-2): 0.996,
      (robot-at robot1 tile_0-2): 0.996}
  (down robot1 tile_2-2 tile_0-3):
    success: 0.959
    effects: {(clear tile_0-3): 0.975, (clear tile_2-2): 0.975, (robot-at robot1 tile_2-2): 0.967,
      (robot-at robot1 tile_0-3): 0.967}
  (down robot1 tile_2-2 tile_1-1):
    success: 0.974
    effects: {(clear tile_1-1): 0.997, (clear tile_2-2): 0.997, (robot-at robot1 tile_2-2): 0.959,
      (robot-at robot1 tile_1-1): 0.959}
  (down robot1 tile_2-2 tile_1-2):
    success: 0.919
    effects: {(clear tile_1-2): 0.994, (clear tile_2-2): 0.994, (robot-at robot1 tile_2-2): 0.961,
      (robot-at robot1 tile_1-2): 0.961}
  (down robot1 tile_2-2 tile_1-3):
    success: 0.986
    effects: {(clear tile_1-3): 0.952, (clear tile_2-2): 0.952, (robot-at robot1 tile_2-2): 0.974,
      (robot-at robot1 tile_1-3): 0.974}
  (down robot1 tile_2-2 tile_2-1):
    success: 0.963
    effects: {(clear tile_2-1): 0.956, (clear tile_2-2): 0.956, (robot-at robot1 tile_2-2): 0.991,
      (robot-at robot1 tile_2-1): 0.991}
  (down robot1 tile_2-2 tile_2-2):
    success: 0.983
    effects: {(clear tile_2-2): 0.951, (robot-at robot1 tile_2-2): 0.973}
  (down robot1 tile_2-2 tile_2-3):
    success: 0.93
    effects: {(clear tile_2-3): 0.977, (clear tile_2-2): 0.977, (robot-at robot1 tile_2-2): 0.99,
      (robot-at robot1 tile_2-3): 0.99}
  (down robot1 tile_2-2 tile_3-1):
    success: 0.951
    effects: {(clear tile_3-1): 0.993, (clear tile_2-2): 0.993, (robot-at robot1 tile_2-2): 0.989,
      (robot-at robot1 tile_3-1): 0.989}
  (down robot1 tile_2-2 tile_3-2):
    success: 0.907
    effects: {(clear tile_3-2): 0.996, (clear tile_2-2): 0.996, (robot-at robot1 tile_2-2): 0.951,
      (robot-at robot1 tile_3-2): 0.951}
  (down robot1 tile_2-2 tile_3-3):
    success: 0.967
    effects: {(clear tile_3-3): 0.95, (clear tile_2-2): 0.95, (robot-at robot1 tile_2-2): 0.958,
      (robot-at robot1 tile_3-3): 0.958}
  (down robot1 tile_2-3 tile_0-1):
    success: 0.918
    effects: {(clear tile_0-1): 0.95, (clear tile_2-3): 0.95, (robot-at robot1 tile_2-3): 0.998,
      (robot-at robot1 tile_0-1): 0.998}
  (down robot1 tile_2-3 tile_0-2):
    success: 0.98
    effects: {(clear tile_0-2): 0.992, (clear tile_2-3): 0.992, (robot-at robot1 tile_2-3): 0.971,
      (robot-at robot1 tile_0-2): 0.971}
  (down robot1 tile_2-3 tile_0-3):
    success: 0.953
    effects: {(clear tile_0-3): 0.987, (clear tile_2-3): 0.987, (robot-at robot1 tile_2-3): 0.959,
      (robot-at robot1 tile_0-3): 0.959}
  (down robot1 tile_2-3 tile_1-1):
    success: 0.95
    effects: {(clear tile_1-1): 0.968, (clear tile_2-3): 0.968, (robot-at robot1 tile_2-3): 0.954,
      (robot-at robot1 tile_1-1): 0.954}
  (down robot1 tile_2-3 tile_1-2):
    success: 0.952
    effects: {(clear tile_1-2): 0.975, (clear tile_2-3): 0.975, (robot-at robot1 tile_2-3): 0.985,
      (robot-at robot1 tile_1-2): 0.985}
  (down robot1 tile_2-3 tile_1-3):
    success: 0.909
    effects: {(clear tile_1-3): 0.964, (clear tile_2-3): 0.964, (robot-at robot1 tile_2-3): 0.975,
      (robot-at robot1 tile_1-3): 0.975}
  (down robot1 tile_2-3 tile_2-1):
    success: 0.902
    effects: {(clear tile_2-1): 0.964, (clear tile_2-3): 0.964, (robot-at robot1 tile_2-3): 0.956,
      (robot-at robot1 tile_2-1): 0.956}
  (down robot1 tile_2-3 tile_2-2):
    success: 0.964
    effects: {(clear tile_2-2): 0.958, (clear tile_2-3): 0.958, (robot-at robot1 tile_2-3): 0.962,
      (robot-at robot1 tile_2-2): 0.962}
  (down robot1 tile_2-3 tile_2-3):
    success: 0.94
    effects: {(clear tile_2-3): 0.963, (robot-at robot1 tile_2-3): 0.961}
  (down robot1 tile_2-3 tile_3-1):
    success: 0.916
    effects: {(clear tile_3-1): 0.992, (clear tile_2-3): 0.992, (robot-at robot1 tile_2-3): 0.988,
      (robot-at robot1 tile_3-1): 0.988}
  (down robot1 tile_2-3 tile_3-2):
    success: 0.979
    effects: {(clear tile_3-2): 0.979, (clear tile_2-3): 0.979, (robot-at robot1 tile_2-3): 0.956,
      (robot-at robot1 tile_3-2): 0.956}
  (down robot1 tile_2-3 tile_3-3):
    success: 0.938
    effects: {(clear tile_3-3): 0.966, (clear tile_2-3): 0.966, (robot-at robot1 tile_2-3): 0.987,
      (robot-at robot1 tile_3-3): 0.987}
  (down robot1 tile_3-1 tile_0-1):
    success: 0.973
    effects: {(clear tile_0-1): 0.979, (clear tile_3-1): 0.979, (robot-at robot1 tile_3-1): 0.959,
      (robot-at robot1 tile_0-1): 0.959}
  (down robot1 tile_3-1 tile_0-2):
    success: 0.923
    effects: {(clear tile_0-2): 0.999, (clear tile_3-1): 0.999, (robot-at robot1 tile_3-1): 0.978,
      (robot-at robot1 tile_0-2): 0.978}
  (down robot1 tile_3-1 tile_0-3):
    success: 0.93
    effects: {(clear tile_0-3): 0.956, (clear tile_3-1): 0.956, (robot-at robot1 tile_3-1): 0.951,
      (robot-at robot1 tile_0-3): 0.951}
  (down robot1 tile_3-1 tile_1-1):
    success: 0.929
    effects: {(clear tile_1-1): 0.97, (clear tile_3-1): 0.97, (robot-at robot1 tile_3-1): 0.962,
      (robot-at robot1 tile_1-1): 0.962}
  (down robot1 tile_3-1 tile_1-2):
    success: 0.924
    effects: {(clear tile_1-2): 0.994, (clear tile_3-1): 0.994, (robot-at robot1 tile_3-1): 0.999,
      (robot-at robot1 tile_1-2): 0.999}
  (down robot1 tile_3-1 tile_1-3):
    success: 0.951
    effects: {(clear tile_1-3): 0.984, (clear tile_3-1): 0.984, (robot-at robot1 tile_3-1): 0.999,
      (robot-at robot1 tile_1-3): 0.999}
  (down robot1 tile_3-1 tile_2-1):
    success: 0.97
    effects: {(clear tile_2-1): 0.952, (clear tile_3-1): 0.952, (robot-at robot1 tile_3-1): 0.978,
      (robot-at robot1 tile_2-1): 0.978}
  (down robot1 tile_3-1 tile_2-2):
    success: 0.968
    effects: {(clear tile_2-2): 0.953, (clear tile_3-1): 0.953, (robot-at robot1 tile_3-1): 0.989,
      (robot-at robot1 tile_2-2): 0.989}
  (down robot1 tile_3-1 tile_2-3):
    success: 0.917
    effects: {(clear tile_2-3): 0.986, (clear tile_3-1): 0.986, (robot-at robot1 tile_3-1): 0.97,
      (robot-at robot1 tile_2-3): 0.97}
  (down robot1 tile_3-1 tile_3-1):
    success: 0.965
    effects: {(clear tile_3-1): 0.998, (robot-at robot1 tile_3-1): 0.962}
  (down robot1 tile_3-1 tile_3-2):
    success: 0.968
    effects: {(clear tile_3-2): 0.973, (clear tile_3-1): 0.973, (robot-at robot1 tile_3-1): 0.987,
      (robot-at robot1 tile_3-2): 0.987}
  (down robot1 tile_3-1 tile_3-3):
    success: 0.946
    effects: {(clear tile_3-3): 0.976, (clear tile_3-1): 0.976, (robot-at robot1 tile_3-1): 0.988,
      (robot-at robot1 tile_3-3): 0.988}
  (down robot1 tile_3-2 tile_0-1):
    success: 0.91
    effects: {(clear tile_0-1): 0.965, (clear tile_3-2): 0.965, (robot-at robot1 tile_3-2): 0.961,
      (robot-at robot1 tile_0-1): 0.961}
  (down robot1 tile_3-2 tile_0-2):
    success: 0.929
    effects: {(clear tile_0-2): 0.956, (clear tile_3-2): 0.956, (robot-at robot1 tile_3-2): 0.961,
      (robot-at robot1 tile_0-2): 0.961}
  (down robot1 tile_3-2 tile_0-3):
    success: 0.951
    effects: {(clear tile_0-3): 0.966, (clear tile_3-2): 0.966, (robot-at robot1 tile_3-2): 0.994,
      (robot-at robot1 tile_0-3): 0.994}
  (down robot1 tile_3-2 tile_1-1):
    success: 0.958
    effects: {(clear tile_1-1): 0.994, (clear tile_3-2): 0.994, (robot-at robot1 tile_3-2): 0.988,
      (robot-at robot1 tile_1-1): 0.988}
  (down robot1 tile_3-2 tile_1-2):
    success: 0.973
    effects: {(clear tile_1-2): 0.956, (clear tile_3-2): 0.956, (robot-at robot1 tile_3-2): 0.993,
      (robot-at robot1 tile_1-2): 0.993}
  (down robot1 tile_3-2 tile_1-3):
    success: 0.932
    effects: {(clear tile_1-3): 0.985, (clear tile_3-2): 0.985, (robot-at robot1 tile_3-2): 0.989,
      (robot-at robot1 tile_1-3): 0.989}
  (down robot1 tile_3-2 tile_2-1):
    success: 0.903
    effects: {(clear tile_2-1): 0.966, (clear tile_3-2): 0.966, (robot-at robot1 tile_3-2): 0.977,
      (robot-at robot1 tile_2-1): 0.977}
  (down robot1 tile_3-2 tile_2-2):
    success: 0.93
    effects: {(clear tile_2-2): 0.971, (clear tile_3-2): 0.971, (robot-at robot1 tile_3-2): 0.989,
      (robot-at robot1 tile_2-2): 0.989}
  (down robot1 tile_3-2 tile_2-3):
    success: 0.915
    effects: {(clear tile_2-3): 0.996, (clear tile_3-2): 0.996, (robot-at robot1 tile_3-2): 0.999,
      (robot-at robot1 tile_2-3): 0.999}
  (down robot1 tile_3-2 tile_3-1):
    success: 0.922
    effects: {(clear tile_3-1): 0.989, (clear tile_3-2): 0.989, (robot-at robot1 tile_3-2): 0.99,
      (robot-at robot1 tile_3-1): 0.99}
  (down robot1 tile_3-2 tile_3-2):
    success: 0.932
    effects: {(clear tile_3-2): 0.991, (robot-at robot1 tile_3-2): 0.957}
  (down robot1 tile_3-2 tile_3-3):
    success: 0.968
    effects: {(clear tile_3-3): 0.975, (clear tile_3-2): 0.975, (robot-at robot1 tile_3-2): 0.956,
      (robot-at robot1 tile_3-3): 0.956}
  (down robot1 tile_3-3 tile_0-1):
    success: 0.945
    effects: {(clear tile_0-1): 0.968, (clear tile_3-3): 0.968, (robot-at robot1 tile_3-3): 0.984,
      (robot-at robot1 tile_0-1): 0.984}
  (down robot1 tile_3-3 tile_0-2):
    success: 0.946
    effects: {(clear tile_0-2): 0.996, (clear tile_3-3): 0.996, (robot-at robot1 tile_3-3): 0.967,
      (robot-at robot1 tile_0-2): 0.967}
  (down robot1 tile_3-3 tile_0-3):
    success: 0.99
    effects: {(clear tile_0-3): 0.955, (clear tile_3-3): 0.955, (robot-at robot1 tile_3-3): 0.983,
      (robot-at robot1 tile_0-3): 0.983}
  (down robot1 tile_3-3 tile_1-1):
    success: 0.931
    effects: {(clear tile_1-1): 0.992, (clear tile_3-3): 0.992, (robot-at robot1 tile_3-3): 0.95,
      (robot-at robot1 tile_1-1): 0.95}
  (down robot1 tile_3-3 tile_1-2):
    success: 0.915
    effects: {(clear tile_1-2): 0.966, (clear tile_3-3): 0.966, (robot-at robot1 tile_3-3): 0.956,
      (robot-at robot1 tile_1-2): 0.956}
  (down robot1 tile_3-3 tile_1-3):
    success: 0.925
    effects: {(clear tile_1-3): 0.97, (clear tile_3-3): 0.97, (robot-at robot1 tile_3-3): 0.988,
      (robot-at robot1 tile_1-3): 0.988}
  (down robot1 tile_3-3 tile_2-1):
    success: 0.932
    effects: {(clear tile_2-1): 0.968, (clear tile_3-3): 0.968, (robot-at robot1 tile_3-3): 0.972,
      (robot-at robot1 tile_2-1): 0.972}
  (down robot1 tile_3-3 tile_2-2):
    success: 0.921
    effects: {(clear tile_2-2): 0.992, (clear tile_3-3): 0.992, (robot-at robot1 tile_3-3): 0.968,
      (robot-at robot1 tile_2-2): 0.968}
  (down robot1 tile_3-3 tile_2-3):
    success: 0.938
    effects: {(clear tile_2-3): 0.967, (clear tile_3-3): 0.967, (robot-at robot1 tile_3-3): 0.983,
      (robot-at robot1 tile_2-3): 0.983}
  (down robot1 tile_3-3 tile_3-1):
    success: 0.927
    effects: {(clear tile_3-1): 0.969, (clear tile_3-3): 0.969, (robot-at robot1 tile_3-3): 0.997,
      (robot-at robot1 tile_3-1): 0.997}
  (down robot1 tile_3-3 tile_3-2):
    success: 0.923
    effects: {(clear tile_3-2): 0.969, (clear tile_3-3): 0.969, (robot-at robot1 tile_3-3): 0.959,
      (robot-at robot1 tile_3-2): 0.959}
  (down robot1 tile_3-3 tile_3-3):
    success: 0.927
    effects: {(clear tile_3-3): 0.984, (robot-at robot1 tile_3-3): 0.992}
  (down robot2 tile_0-1 tile_0-1):
    success: 0.967
    effects: {(clear tile_0-1): 0.986, (robot-at robot2 tile_0-1): 0.999}
  (down robot2 tile_0-1 tile_0-2):
    success: 0.963
    effects: {(clear tile_0-2): 0.963, (clear tile_0-1): 0.963, (robot-at robot2 tile_0-1): 0.951,
      (robot-at robot2 tile_0-2): 0.951}
  (down robot2 tile_0-1 tile_0-3):
    success: 0.979
    effects: {(clear tile_0-3): 0.99, (clear tile_0-1): 0.99, (robot-at robot2 tile_0-1): 0.95,
      (robot-at robot2 tile_0-3): 0.95}
  (down robot2 tile_0-1 tile_1-1):
    success: 0.949
    effects: {(clear tile_1-1): 0.952, (clear tile_0-1): 0.952, (robot-at robot2 tile_0-1): 0.971,
      (robot-at robot2 tile_1-1): 0.971}
  (down robot2 tile_0-1 tile_1-2):
    success: 0.946
    effects: {(clear tile_1-2): 0.955, (clear tile_0-1): 0.955, (robot-at robot2 tile_0-1): 0.982,
      (robot-at robot2 tile_1-2): 0.982}
  (down robot2 tile_0-1 tile_1-3):
    success: 0.981
    effects: {(clear tile_1-3): 0.969, (clear tile_0-1): 0.969, (robot-at robot2 tile_0-1): 0.959,
      (robot-at robot2 tile_1-3): 0.959}
  (down robot2 tile_0-1 tile_2-1):
    success: 0.986
    effects: {(clear tile_2-1): 0.963, (clear tile_0-1): 0.963, (robot-at robot2 tile_0-1): 0.954,
      (robot-at robot2 tile_2-1): 0.954}
  (down robot2 tile_0-1 tile_2-2):
    success: 0.905
    effects: {(clear tile_2-2): 0.971, (clear tile_0-1): 0.971, (robot-at robot2 tile_0-1): 0.97,
      (robot-at robot2 tile_2-2): 0.97}
  (down robot2 tile_0-1 tile_2-3):
    success: 0.936
    effects: {(clear tile_2-3): 0.95, (clear tile_0-1): 0.95, (robot-at robot2 tile_0-1): 0.971,
      (robot-at robot2 tile_2-3): 0.971}
  (down robot2 tile_0-1 tile_3-1):
    success: 0.971
    effects: {(clear tile_3-1): 0.995, (clear tile_0-1): 0.995, (robot-at robot2 tile_0-1): 0.987,
      (robot-at robot2 tile_3-1): 0.987}
  (down robot2 tile_0-1 tile_3-2):
    success: 0.902
    effects: {(clear tile_3-2): 0.995, (clear tile_0-1): 0.995, (robot-at robot2 tile_0-1): 0.984,
      (robot-at robot2 tile_3-2): 0.984}
  (down robot2 tile_0-1 tile_3-3):
    success: 0.964
    effects: {(clear tile_3-3): 0.985, (clear tile_0-1): 0.985, (robot-at robot2 tile_0-1): 0.951,
      (robot-at robot2 tile_3-3): 0.951}
  (down robot2 tile_0-2 tile_0-1):
    success: 0.977
    effects: {(clear tile_0-1): 0.989, (clear tile_0-2): 0.989, (robot-at robot2 tile_0-2): 0.99,
      (robot-at robot2 tile_0-1): 0.99}
  (down robot2 tile_0-2 tile_0-2):
    success: 0.943
    effects: {(clear tile_0-2): 0.995, (robot-at robot2 tile_0-2): 0.964}
  (down robot2 tile_0-2 tile_0-3):
    success: 0.972
    effects: {(clear tile_0-3): 0.998, (clear tile_0-2): 0.998, (robot-at robot2 tile_0-2): 0.991,
      (robot-at robot2 tile_0-3): 0.991}
  (down robot2 tile_0-2 tile_1-1):
    success: 0.957
    effects: {(clear tile_1-1): 0.99, (clear tile_0-2): 0.99, (robot-at robot2 tile_0-2): 0.963,
      (robot-at robot2 tile_1-1): 0.963}
  (down robot2 tile_0-2 tile_1-2):
    success: 0.938
    effects: {(clear tile_1-2): 0.956, (clear tile_0-2): 0.956, (robot-at robot2 tile_0-2): 0.967,
      (robot-at robot2 tile_1-2): 0.967}
  (down robot2 tile_0-2 tile_1-3):
    success: 0.975
    effects: {(clear tile_1-3): 0.978, (clear tile_0-2): 0.978, (robot-at robot2 tile_0-2): 0.997,
      (robot-at robot2 tile_1-3): 0.997}
  (down robot2 tile_0-2 tile_2-1):
    success: 0.981
    effects: {(clear tile_2-1): 0.98, (clear tile_0-2): 0.98, (robot-at robot2 tile_0-2): 0.988,
      (robot-at robot2 tile_2-1): 0.988}
  (down robot2 tile_0-2 tile_2-2):
    success: 0.9
    effects: {(clear tile_2-2): 0.985, (clear tile_0-2): 0.985, (robot-at robot2 tile_0-2): 0.974,
      (robot-at robot2 tile_2-2): 0.974}
  (down robot2 tile_0-2 tile_2-3):
    success: 0.957
    effects: {(clear tile_2-3): 0.954, (clear tile_0-2): 0.954, (robot-at robot2 tile_0-2): 0.957,
      (robot-at robot2 tile_2-3): 0.957}
  (down robot2 tile_0-2 tile_3-1):
    success: 0.921
    effects: {(clear tile_3-1): 0.975, (clear tile_0-2): 0.975, (robot-at robot2 tile_0-2): 0.975,
      (robot-at robot2 tile_3-1): 0.975}
  (down robot2 tile_0-2 tile_3-2):
    success: 0.943
    effects: {(clear tile_3-2): 0.966, (clear tile_0-2): 0.966, (robot-at robot2 tile_0-2): 0.993,
      (robot-at robot2 tile_3-2): 0.993}
  (down robot2 tile_0-2 tile_3-3):
    success: 0.908
    effects: {(clear tile_3-3): 0.968, (clear tile_0-2): 0.968, (robot-at robot2 tile_0-2): 0.979,
      (robot-at robot2 tile_3-3): 0.979}
  (down robot2 tile_0-3 tile_0-1):
    success: 0.955
    effects: {(clear tile_0-1): 0.998, (clear tile_0-3): 0.998, (robot-at robot2 tile_0-3): 0.985,
      (robot-at robot2 tile_0-1): 0.985}
  (down robot2 tile_0-3 tile_0-2):
    success: 0.938
    effects: {(clear tile_0-2): 0.997, (clear tile_0-3): 0.997, (robot-at robot2 tile_0-3): 0.961,
      (robot-at robot2 tile_0-2): 0.961}
  (down robot2 tile_0-3 tile_0-3):
    success: 0.983
    effects: {(clear tile_0-3): 0.989, (robot-at robot2 tile_0-3): 0.959}
  (down robot2 tile_0-3 tile_1-1):
    success: 0.975
    effects: {(clear tile_1-1): 0.993, (clear tile_0-3): 0.993, (robot-at robot2 tile_0-3): 0.982,
      (robot-at robot2 tile_1-1): 0.982}
  (down robot2 tile_0-3 tile_1-2):
    success: 0.924
    effects: {(clear tile_1-2): 0.973, (clear tile_0-3): 0.973, (robot-at robot2 tile_0-3): 0.989,
      (robot-at robot2 tile_1-2): 0.989}
  (down robot2 tile_0-3 tile_1-3):
    success: 0.944
    effects: {(clear tile_1-3): 0.984, (clear tile_0-3): 0.984, (robot-at robot2 tile_0-3): 0.971,
      (robot-at robot2 tile_1-3): 0.971}
  (down robot2 tile_0-3 tile_2-1):
    success: 0.958
    effects: {(clear tile_2-1): 0.954, (clear tile_0-3): 0.954, (robot-at robot2 tile_0-3): 0.952,
      (robot-at robot2 tile_2-1): 0.952}
  (down robot2 tile_0-3 tile_2-2):
    success: 0.957
    effects: {(clear tile_2-2): 0.961, (clear tile_0-3): 0.961, (robot-at robot2 tile_0-3): 0.951,
      (robot-at robot2 tile_2-2): 0.951}
  (down robot2 tile_0-3 tile_2-3):
    success: 0.971
    effects: {(clear tile_2-3): 0.978, (clear tile_0-3): 0.978, (robot-at robot2 tile_0-3): 0.99,
      (robot-at robot2 tile_2-3): 0.99}
  (down robot2 tile_0-3 tile_3-1):
    success: 0.972
    effects: {(clear tile_3-1): 0.96, (clear tile_0-3): 0.96, (robot-at robot2 tile_0-3): 0.981,
      (robot-at robot2 tile_3-1): 0.981}
  (down robot2 tile_0-3 tile_3-2):
    success: 0.961
    effects: {(clear tile_3-2): 0.992, (clear tile_0-3): 0.992, (robot-at robot2 tile_0-3): 0.99,
      (robot-at robot2 tile_3-2): 0.99}
  (down robot2 tile_0-3 tile_3-3):
    success: 0.969
    effects: {(clear tile_3-3): 0.993, (clear tile_0-3): 0.993, (robot-at robot2 tile_0-3): 0.991,
      (robot-at robot2 tile_3-3): 0.991}
  (down robot2 tile_1-1 tile_0-1):
    success: 0.958
    effects: {(clear tile_0-1): 0.971, (clear tile_1-1): 0.971, (robot-at robot2 tile_1-1): 0.964,
      (robot-at robot2 tile_0-1): 0.964}
  (down robot2 tile_1-1 tile_0-2):
    success: 0.911
    effects: {(clear tile_0-2): 0.954, (clear tile_1-1): 0.954, (robot-at robot2 tile_1-1): 0.951,
      (robot-at robot2 tile_0-2): 0.951}
  (down robot2 tile_1-1 tile_0-3):
    success: 0.938
    effects: {(clear tile_0-3): 0.99, (clear tile_1-1): 0.99, (robot-at robot2 tile_1-1): 0.998,
      (robot-at robot2 tile_0-3): 0.998}
  (down robot2 tile_1-1 tile_1-1):
    success: 0.908
    effects: {(clear tile_1-1): 0.998, (robot-at robot2 tile_1-1): 0.965}
  (down robot2 tile_1-1 tile_1-2):
    success: 0.986
    effects: {(clear tile_1-2): 0.975, (clear tile_1-1): 0.975, (robot-at robot2 tile_1-1): 0.985,
      (robot-at robot2 tile_1-2): 0.985}
  (down robot2 tile_1-1 tile_1-3):
    success: 0.916
    effects: {(clear tile_1-3): 0.962, (clear tile_1-1): 0.962, (robot-at robot2 tile_1-1): 0.952,
      (robot-at robot2 tile_1-3): 0.952}
  (down robot2 tile_1-1 tile_2-1):
    success: 0.948
    effects: {(clear tile_2-1): 0.998, (clear tile_1-1): 0.998, (robot-at robot2 tile_1-1): 0.976,
      (robot-at robot2 tile_2-1): 0.976}
  (down robot2 tile_1-1 tile_2-2):
    success: 0.983
    effects: {(clear tile_2-2): 0.989, (clear tile_1-1): 0.989, (robot-at robot2 tile_1-1): 0.992,
      (robot-at robot2 tile_2-2): 0.992}
  (down robot2 tile_1-1 tile_2-3):
    success: 0.984
    effects: {(clear tile_2-3): 0.99, (clear tile_1-1): 0.99, (robot-at robot2 tile_1-1): 0.972,
      (robot-at robot2 tile_2-3): 0.972}
  (down robot2 tile_1-1 tile_3-1):
    success: 0.909
    effects: {(clear tile_3-1): 0.983, (clear tile_1-1): 0.983, (robot-at robot2 tile_1-1): 0.974,
      (robot-at robot2 tile_3-1): 0.974}
  (down robot2 tile_1-1 tile_3-2):
    success: 0.924
    effects: {(clear tile_3-2): 0.995, (clear tile_1-1): 0.995, (robot-at robot2 tile_1-1): 0.958,
      (robot-at robot2 tile_3-2): 0.958}
  (down robot2 tile_1-1 tile_3-3):
    success: 0.946
    effects: {(clear tile_3-3): 0.964, (clear tile_1-1): 0.964, (robot-at robot2 tile_1-1): 0.969,
      (robot-at robot2 tile_3-3): 0.969}
  (down robot2 tile_1-2 tile_0-1):
    success: 0.931
    effects: {(clear tile_0-1): 0.993, (clear tile_1-2): 0.993, (robot-at robot2 tile_1-2): 0.951,
      (robot-at robot2 tile_0-1): 0.951}
  (down robot2 tile_1-2 tile_0-2):
    success: 0.989
    effects: {(clear tile_0-2): 0.953, (clear tile_1-2): 0.953, (robot-at robot2 tile_1-2): 0.994,
      (robot-at robot2 tile_0-2): 0.994}
  (down robot2 tile_1-2 tile_0-3):
    success: 0.918
    effects: {(clear tile_0-3): 0.966, (clear tile_1-2): 0.966, (robot-at robot2 tile_1-2): 0.982,
      (robot-at robot2 tile_0-3): 0.982}
  (down robot2 tile_1-2 tile_1-1):
    success: 0.961
    effects: {(robot-at robot2 tile_1-2): 0.97, (robot-at robot2 tile_1-1): 0.97}
  (down robot2 tile_1-2 tile_1-2):
    success: 0.967
    effects: {(clear tile_1-2): 0.953, (robot-at robot2 tile_1-2): 0.955}
  (down robot2 tile_1-2 tile_1-3):
    success: 0.902
    effects: {(clear tile_1-3): 0.995, (clear tile_1-2): 0.995, (robot-at robot2 tile_1-2): 0.995,
      (robot-at robot2 tile_1-3): 0.995}
  (down robot2 tile_1-2 tile_2-1):
    success: 0.963
    effects: {(clear tile_2-1): 0.996, (clear tile_1-2): 0.996, (robot-at robot2 tile_1-2): 0.986,
      (robot-at robot2 tile_2-1): 0.986}
  (down robot2 tile_1-2 tile_2-2):
    success: 0.963
    effects: {(clear tile_2-2): 0.976, (clear tile_1-2): 0.976, (robot-at robot2 tile_1-2): 0.992,
      (robot-at robot2 tile_2-2): 0.992}
  (down robot2 tile_1-2 tile_2-3):
    success: 0.95
    effects: {(clear tile_2-3): 0.958, (clear tile_1-2): 0.958, (robot-at robot2 tile_1-2): 0.965,
      (robot-at robot2 tile_2-3): 0.965}
  (down robot2 tile_1-2 tile_3-1):
    success: 0.951
    effects: {(clear tile_3-1): 0.976, (clear tile_1-2): 0.976, (robot-at robot2 tile_1-2): 0.99,
      (robot-at robot2 tile_3-1): 0.99}
  (down robot2 tile_1-2 tile_3-2):
    success: 0.979
    effects: {(clear tile_3-2): 0.959, (clear tile_1-2): 0.959, (robot-at robot2 tile_1-2): 0.975,
      (robot-at robot2 tile_3-2): 0.975}
  (down robot2 tile_1-2 tile_3-3):
    success: 0.945
    effects: {(clear tile_3-3): 0.952, (clear tile_1-2): 0.952, (robot-at robot2 tile_1-2): 0.998,
      (robot-at robot2 tile_3-3): 0.998}
  (down robot2 tile_1-3 tile_0-1):
    success: 0.928
    effects: {(clear tile_0-1): 0.998, (clear tile_1-3): 0.998, (robot-at robot2 tile_1-3): 0.984,
      (robot-at robot2 tile_0-1): 0.984}
  (down robot2 tile_1-3 tile_0-2):
    success: 0.981
    effects: {(clear tile_0-2): 0.976, (clear tile_1-3): 0.976, (robot-at robot2 tile_1-3): 0.993,
      (robot-at robot2 tile_0-2): 0.993}
  (down robot2 tile_1-3 tile_0-3):
    success: 0.911
    effects: {(clear tile_0-3): 0.984, (clear tile_1-3): 0.984, (robot-at robot2 tile_1-3): 0.978,
      (robot-at robot2 tile_0-3): 0.978}
  (down robot2 tile_1-3 tile_1-1):
    success: 0.929
    effects: {(clear tile_1-1): 0.976, (clear tile_1-3): 0.976, (robot-at robot2 tile_1-3): 0.964,
      (robot-at robot2 tile_1-1): 0.964}
  (down robot2 tile_1-3 tile_1-2):
    success: 0.968
    effects: {(clear tile_1-2): 0.991, (clear tile_1-3): 0.991, (robot-at robot2 tile_1-3): 0.956,
      (robot-at robot2 tile_1-2): 0.956}
  (down robot2 tile_1-3 tile_1-3):
    success: 0.966
    effects: {(clear tile_1-3): 0.976, (robot-at robot2 tile_1-3): 0.963}
  (down robot2 tile_1-3 tile_2-1):
    success: 0.947
    effects: {(clear tile_2-1): 0.958, (clear tile_1-3): 0.958, (robot-at robot2 tile_1-3): 0.981,
      (robot-at robot2 tile_2-1): 0.981}
  (down robot2 tile_1-3 tile_2-2):
    success: 0.941
    effects: {(clear tile_2-2): 0.99, (clear tile_1-3): 0.99, (robot-at robot2 tile_1-3): 0.984,
      (robot-at robot2 tile_2-2): 0.984}
  (down robot2 tile_1-3 tile_2-3):
    success: 0.944
    effects: {(clear tile_2-3): 0.992, (clear tile_1-3): 0.992, (robot-at robot2 tile_1-3): 0.993,
      (robot-at robot2 tile_2-3): 0.993}
  (down robot2 tile_1-3 tile_3-1):
    success: 0.945
    effects: {(clear tile_3-1): 0.967, (clear tile_1-3): 0.967, (robot-at robot2 tile_1-3): 0.974,
      (robot-at robot2 tile_3-1): 0.974}
  (down robot2 tile_1-3 tile_3-2):
    success: 0.944
    effects: {(clear tile_3-2): 0.953, (clear tile_1-3): 0.953, (robot-at robot2 tile_1-3): 0.978,
      (robot-at robot2 tile_3-2): 0.978}
  (down robot2 tile_1-3 tile_3-3):
    success: 0.947
    effects: {(clear tile_3-3): 0.951, (clear tile_1-3): 0.951, (robot-at robot2 tile_1-3): 0.96,
      (robot-at robot2 tile_3-3): 0.96}
  (down robot2 tile_2-1 tile_0-1):
    success: 0.95
    effects: {(clear tile_0-1): 0.996, (clear tile_2-1): 0.996, (robot-at robot2 tile_2-1): 0.958,
      (robot-at robot2 tile_0-1): 0.958}
  (down robot2 tile_2-1 tile_0-2):
    success: 0.918
    effects: {(clear tile_0-2): 0.985, (clear tile_2-1): 0.985, (robot-at robot2 tile_2-1): 0.972,
      (robot-at robot2 tile_0-2): 0.972}
  (down robot2 tile_2-1 tile_0-3):
    success: 0.935
    effects: {(clear tile_0-3): 0.982, (clear tile_2-1): 0.982, (robot-at robot2 tile_2-1): 0.99,
      (robot-at robot2 tile_0-3): 0.99}
  (down robot2 tile_2-1 tile_1-1):
    success: 0.946
    effects: {(clear tile_1-1): 0.986, (clear tile_2-1): 0.986, (robot-at robot2 tile_2-1): 0.992,
      (robot-at robot2 tile_1-1): 0.992}
  (down robot2 tile_2-1 tile_1-2):
    success: 0.988
    effects: {(clear tile_1-2): 0.979, (clear tile_2-1): 0.979, (robot-at robot2 tile_2-1): 0.965,
      (robot-at robot2 tile_1-2): 0.965}
  (down robot2 tile_2-1 tile_1-3):
    success: 0.959
    effects: {(clear tile_1-3): 0.978, (clear tile_2-1): 0.978, (robot-at robot2 tile_2-1): 0.983,
      (robot-at robot2 tile_1-3): 0.983}
  (down robot2 tile_2-1 tile_2-1):
    success: 0.988
    effects: {(clear tile_2-1): 0.954, (robot-at robot2 tile_2-1): 0.995}
  (down robot2 tile_2-1 tile_2-2):
    success: 0.961
    effects: {(clear tile_2-2): 0.952, (clear tile_2-1): 0.952, (robot-at robot2 tile_2-1): 0.985,
      (robot-at robot2 tile_2-2): 0.985}
  (down robot2 tile_2-1 tile_2-3):
    success: 0.911
    effects: {(clear tile_2-3): 0.951, (clear tile_2-1): 0.951, (robot-at robot2 tile_2-1): 0.976,
      (robot-at robot2 tile_2-3): 0.976}
  (down robot2 tile_2-1 tile_3-1):
    success: 0.963
    effects: {(clear tile_3-1): 0.95, (clear tile_2-1): 0.95, (robot-at robot2 tile_2-1): 0.962,
      (robot-at robot2 tile_3-1): 0.962}
  (down robot2 tile_2-1 tile_3-2):
    success: 0.935
    effects: {(clear tile_3-2): 0.979, (clear tile_2-1): 0.979, (robot-at robot2 tile_2-1): 0.966,
      (robot-at robot2 tile_3-2): 0.966}
  (down robot2 tile_2-1 tile_3-3):
    success: 0.944
    effects: {(clear tile_3-3): 0.973, (clear tile_2-1): 0.973, (robot-at robot2 tile_2-1): 0.973,
      (robot-at robot2 tile_3-3): 0.973}
  (down robot2 tile_2-2 tile_0-1):
    success: 0.963
    effects: {(clear tile_0-1): 0.992, (clear tile_2-2): 0.992, (robot-at robot2 tile_2-2): 0.994,
      (robot-at robot2 tile_0-1): 0.994}
  (down robot2 tile_2-2 tile_0-2):
    success: 0.961
    effects: {(clear tile_0-2): 0.988, (clear tile_2-2): 0.988, (robot-at robot2 tile_2-2): 0.995,
      (robot-at robot2 tile_0-2): 0.995}
  (down robot2 tile_2-2 tile_0-3):
    success: 0.938
    effects: {(clear tile_0-3): 0.977, (clear tile_2-2): 0.977, (robot-at robot2 tile_2-2): 0.972,
      (robot-at robot2 tile_0-3): 0.972}
  (down robot2 tile_2-2 tile_1-1):
    success: 0.982
    effects: {(clear tile_1-1): 0.958, (clear tile_2-2): 0.958, (robot-at robot2 tile_2-2): 0.989,
      (robot-at robot2 tile_1-1): 0.989}
  (down robot2 tile_2-2 tile_1-2):
    success: 0.924
    effects: {(clear tile_1-2): 0.97, (clear tile_2-2): 0.97, (robot-at robot2 tile_2-2): 0.961,
      (robot-at robot2 tile_1-2): 0.961}
  (down robot2 tile_2-2 tile_1-3):
    success: 0.909
    effects: {(clear tile_1-3): 0.953, (clear tile_2-2): 0.953, (robot-at robot2 tile_2-2): 0.987,
      (robot-at robot2 tile_1-3): 0.987}
  (down robot2 tile_2-2 tile_2-1):
    success: 0.962
    effects: {(clear tile_2-1): 0.975, (clear tile_2-2): 0.975, (robot-at robot2 tile_2-2): 0.973,
      (robot-at robot2 tile_2-1): 0.973}
  (down robot2 tile_2-2 tile_2-2):
    success: 0.952
    effects: {(clear tile_2-2): 0.998, (robot-at robot2 tile_2-2): 0.972}
  (down robot2 tile_2-2 tile_2-3):
    success: 0.924
    effects: {(clear tile_2-3): 0.984, (clear tile_2-2): 0.984, (robot-at robot2 tile_2-2): 0.999,
      (robot-at robot2 tile_2-3): 0.999}
  (down robot2 tile_2-2 tile_3-1):
    success: 0.974
    effects: {(clear tile_3-1): 0.976, (clear tile_2-2): 0.976, (robot-at robot2 tile_2-2): 0.964,
      (robot-at robot2 tile_3-1): 0.964}
  (down robot2 tile_2-2 tile_3-2):
    success: 0.933
    effects: {(clear tile_3-2): 0.992, (clear tile_2-2): 0.992, (robot-at robot2 tile_2-2): 0.971,
      (robot-at robot2 tile_3-2): 0.971}
  (down robot2 tile_2-2 tile_3-3):
    success: 0.943
    effects: {(clear tile_3-3): 0.977, (clear tile_2-2): 0.977, (robot-at robot2 tile_2-2): 0.958,
      (robot-at robot2 tile_3-3): 0.958}
  (down robot2 tile_2-3 tile_0-1):
    success: 0.965
    effects: {(clear tile_0-1): 0.982, (clear tile_2-3): 0.982, (robot-at robot2 tile_2-3): 0.959,
      (robot-at robot2 tile_0-1): 0.959}
  (down robot2 tile_2-3 tile_0-2):
    success: 0.989
    effects: {(clear tile_0-2): 0.983, (clear tile_2-3): 0.983, (robot-at robot2 tile_2-3): 0.967,
      (robot-at robot2 tile_0-2): 0.967}
  (down robot2 tile_2-3 tile_0-3):
    success: 0.966
    effects: {(clear tile_0-3): 0.954, (clear tile_2-3): 0.954, (robot-at robot2 tile_2-3): 0.953,
      (robot-at robot2 tile_0-3): 0.953}
  (down robot2 tile_2-3 tile_1-1):
    success: 0.939
    effects: {(clear tile_1-1): 0.991, (clear tile_2-3): 0.991, (robot-at robot2 tile_2-3): 0.996,
      (robot-at robot2 tile_1-1): 0.996}
  (down robot2 tile_2-3 tile_1-2):
    success: 0.979
    effects: {(clear tile_1-2): 0.963, (clear tile_2-3): 0.963, (robot-at robot2 tile_2-3): 0.998,
      (robot-at robot2 tile_1-2): 0.998}
  (down robot2 tile_2-3 tile_1-3):
    success: 0.965
    effects: {(clear tile_1-3): 0.979, (clear tile_2-3): 0.979, (robot-at robot2 tile_2-3): 0.954,
      (robot-at robot2 tile_1-3): 0.954}
  (down robot2 tile_2-3 tile_2-1):
    success: 0.965
    effects: {(clear tile_2-1): 0.999, (clear tile_2-3): 0.999, (robot-at robot2 tile_2-3): 0.995,
      (robot-at robot2 tile_2-1): 0.995}
  (down robot2 tile_2-3 tile_2-2):
    success: 0.985
    effects: {(clear tile_2-2): 0.982, (clear tile_2-3): 0.982, (robot-at robot2 tile_2-3): 0.951,
      (robot-at robot2 tile_2-2): 0.951}
  (down robot2 tile_2-3 tile_2-3):
    success: 0.93
    effects: {(clear tile_2-3): 0.977, (robot-at robot2 tile_2-3): 0.978}
  (down robot2 tile_2-3 tile_3-1):
    success: 0.956
    effects: {(clear tile_3-1): 0.962, (clear tile_2-3): 0.962, (robot-at robot2 tile_2-3): 0.971,
      (robot-at robot2 tile_3-1): 0.971}
  (down robot2 tile_2-3 tile_3-2):
    success: 0.922
    effects: {(clear tile_3-2): 0.984, (clear tile_2-3): 0.984, (robot-at robot2 tile_2-3): 0.952,
      (robot-at robot2 tile_3-2): 0.952}
  (down robot2 tile_2-3 tile_3-3):
    success: 0.959
    effects: {(clear tile_3-3): 0.972, (clear tile_2-3): 0.972, (robot-at robot2 tile_2-3): 0.977,
      (robot-at robot2 tile_3-3): 0.977}
  (down robot2 tile_3-1 tile_0-1):
    success: 0.919
    effects: {(clear tile_0-1): 0.99, (clear tile_3-1): 0.99, (robot-at robot2 tile_3-1): 0.971,
      (robot-at robot2 tile_0-1): 0.971}
  (down robot2 tile_3-1 tile_0-2):
    success: 0.909
    effects: {(clear tile_0-2): 0.959, (clear tile_3-1): 0.959, (robot-at robot2 tile_3-1): 0.969,
      (robot-at robot2 tile_0-2): 0.969}
  (down robot2 tile_3-1 tile_0-3):
    success: 0.927
    effects: {(clear tile_0-3): 0.99, (clear tile_3-1): 0.99, (robot-at robot2 tile_3-1): 0.974,
      (robot-at robot2 tile_0-3): 0.974}
  (down robot2 tile_3-1 tile_1-1):
    success: 0.932
    effects: {(clear tile_1-1): 0.965, (clear tile_3-1): 0.965, (robot-at robot2 tile_3-1): 0.991,
      (robot-at robot2 tile_1-1): 0.991}
  (down robot2 tile_3-1 tile_1-2):
    success: 0.956
    effects: {(clear tile_1-2): 0.995, (clear tile_3-1): 0.995, (robot-at robot2 tile_3-1): 0.972,
      (robot-at robot2 tile_1-2): 0.972}
  (down robot2 tile_3-1 tile_1-3):
    success: 0.977
    effects: {(clear tile_1-3): 0.989, (clear tile_3-1): 0.989, (robot-at robot2 tile_3-1): 0.987,
      (robot-at robot2 tile_1-3): 0.987}
  (down robot2 tile_3-1 tile_2-1):
    success: 0.921
    effects: {(clear tile_2-1): 0.951, (clear tile_3-1): 0.951, (robot-at robot2 tile_3-1): 0.978,
      (robot-at robot2 tile_2-1): 0.978}
  (down robot2 tile_3-1 tile_2-2):
    success: 0.937
    effects: {(clear tile_2-2): 0.999, (clear tile_3-1): 0.999, (robot-at robot2 tile_3-1): 0.966,
      (robot-at robot2 tile_2-2): 0.966}
  (down robot2 tile_3-1 tile_2-3):
    success: 0.99
    effects: {(clear tile_2-3): 0.985, (clear tile_3-1): 0.985, (robot-at robot2 tile_3-1): 0.996,
      (robot-at robot2 tile_2-3): 0.996}
  (down robot2 tile_3-1 tile_3-1):
    success: 0.928
    effects: {(clear tile_3-1): 0.999, (robot-at robot2 tile_3-1): 0.976}
  (down robot2 tile_3-1 tile_3-2):
    success: 0.905
    effects: {(clear tile_3-2): 0.984, (clear tile_3-1): 0.984, (robot-at robot2 tile_3-1): 0.966,
      (robot-at robot2 tile_3-2): 0.966}
  (down robot2 tile_3-1 tile_3-3):
    success: 0.979
    effects: {(clear tile_3-3): 0.975, (clear tile_3-1): 0.975, (robot-at robot2 tile_3-1): 0.971,
      (robot-at robot2 tile_3-3): 0.971}
  (down robot2 tile_3-2 tile_0-1):
    success: 0.936
    effects: {(clear tile_0-1): 0.964, (clear tile_3-2): 0.964, (robot-at robot2 tile_3-2): 0.996,
      (robot-at robot2 tile_0-1): 0.996}
  (down robot2 tile_3-2 tile_0-2):
    success: 0.954
    effects: {(clear tile_0-2): 0.98, (clear tile_3-2): 0.98, (robot-at robot2 tile_3-2): 0.989,
      (robot-at robot2 tile_0-2): 0.989}
  (down robot2 tile_3-2 tile_0-3):
    success: 0.902
    effects: {(clear tile_0-3): 0.952, (clear tile_3-2): 0.952, (robot-at robot2 tile_3-2): 0.958,
      (robot-at robot2 tile_0-3): 0.958}
  (down robot2 tile_3-2 tile_1-1):
    success: 0.912
    effects: {(clear tile_1-1): 0.957, (clear tile_3-2): 0.957, (robot-at robot2 tile_3-2): 0.969,
      (robot-at robot2 tile_1-1): 0.969}
  (down robot2 tile_3-2 tile_1-2):
    success: 0.963
    effects: {(clear tile_1-2): 0.962, (clear tile_3-2): 0.962, (robot-at robot2 tile_3-2): 0.958,
      (robot-at robot2 tile_1-2): 0.958}
  (down robot2 tile_3-2 tile_1-3):
    success: 0.953
    effects: {(clear tile_1-3): 0.992, (clear tile_3-2): 0.992, (robot-at robot2 tile_3-2): 0.976,
      (robot-at robot2 tile_1-3): 0.976}
  (down robot2 tile_3-2 tile_2-1):
    success: 0.913
    effects: {(clear tile_2-1): 0.996, (clear tile_3-2): 0.996, (robot-at robot2 tile_3-2): 0.999,
      (robot-at robot2 tile_2-1): 0.999}
  (down robot2 tile_3-2 tile_2-2):
    success: 0.924
    effects: {(clear tile_2-2): 0.972, (clear tile_3-2): 0.972, (robot-at robot2 tile_3-2): 0.959,
      (robot-at robot2 tile_2-2): 0.959}
  (down robot2 tile_3-2 tile_2-3):
    success: 0.902
    effects: {(clear tile_2-3): 0.973, (clear tile_3-2): 0.973}
  (down robot2 tile_3-2 tile_3-1):
    success: 0.947
    effects: {(clear tile_3-1): 0.954, (clear tile_3-2): 0.954, (robot-at robot2 tile_3-2): 0.97,
      (robot-at robot2 tile_3-1): 0.97}
  (down robot2 tile_3-2 tile_3-2):
    success: 0.961
    effects: {(clear tile_3-2): 0.959, (robot-at robot2 tile_3-2): 0.994}
  (down robot2 tile_3-2 tile_3-3):
    success: 0.969
    effects: {(clear tile_3-3): 0.984, (clear tile_3-2): 0.984, (robot-at robot2 tile_3-2): 0.989,
      (robot-at robot2 tile_3-3): 0.989}
  (down robot2 tile_3-3 tile_0-1):
    success: 0.952
    effects: {(clear tile_0-1): 0.99, (clear tile_3-3): 0.99, (robot-at robot2 tile_3-3): 0.999,
      (robot-at robot2 tile_0-1): 0.999}
  (down robot2 tile_3-3 tile_0-2):
    success: 0.98
    effects: {(clear tile_0-2): 0.962, (clear tile_3-3): 0.962, (robot-at robot2 tile_3-3): 0.977,
      (robot-at robot2 tile_0-2): 0.977}
  (down robot2 tile_3-3 tile_0-3):
    success: 0.987
    effects: {(clear tile_0-3): 0.973, (clear tile_3-3): 0.973, (robot-at robot2 tile_3-3): 0.983,
      (robot-at robot2 tile_0-3): 0.983}
  (down robot2 tile_3-3 tile_1-1):
    success: 0.917
    effects: {(clear tile_1-1): 0.971, (clear tile_3-3): 0.971, (robot-at robot2 tile_3-3): 0.964,
      (robot-at robot2 tile_1-1): 0.964}
  (down robot2 tile_3-3 tile_1-2):
    success: 0.919
    effects: {(clear tile_1-2): 0.972, (clear tile_3-3): 0.972, (robot-at robot2 tile_3-3): 0.967,
      (robot-at robot2 tile_1-2): 0.967}
  (down robot2 tile_3-3 tile_1-3):
    success: 0.945
    effects: {(clear tile_1-3): 0.974, (clear tile_3-3): 0.974, (robot-at robot2 tile_3-3): 0.995,
      (robot-at robot2 tile_1-3): 0.995}
  (down robot2 tile_3-3 tile_2-1):
    success: 0.935
    effects: {(clear tile_2-1): 0.959, (clear tile_3-3): 0.959, (robot-at robot2 tile_3-3): 0.961,
      (robot-at robot2 tile_2-1): 0.961}
  (down robot2 tile_3-3 tile_2-2):
    success: 0.909
    effects: {(clear tile_2-2): 0.969, (clear tile_3-3): 0.969, (robot-at robot2 tile_3-3): 0.96,
      (robot-at robot2 tile_2-2): 0.96}
  (down robot2 tile_3-3 tile_2-3):
    success: 0.986
    effects: {(clear tile_2-3): 0.964, (clear tile_3-3): 0.964, (robot-at robot2 tile_3-3): 0.968,
      (robot-at robot2 tile_2-3): 0.968}
  (down robot2 tile_3-3 tile_3-1):
    success: 0.98
    effects: {(clear tile_3-1): 0.991, (clear tile_3-3): 0.991, (robot-at robot2 tile_3-3): 0.969,
      (robot-at robot2 tile_3-1): 0.969}
  (down robot2 tile_3-3 tile_3-2):
    success: 0.91
    effects: {(clear tile_3-2): 0.981, (clear tile_3-3): 0.981, (robot-at robot2 tile_3-3): 0.956,
      (robot-at robot2 tile_3-2): 0.956}
  (down robot2 tile_3-3 tile_3-3):
    success: 0.958
    effects: {(clear tile_3-3): 0.998, (robot-at robot2 tile_3-3): 0.958}
  (left robot1 tile_0-1 tile_0-1):
    success: 0.941
    effects: {(clear tile_0-1): 0.955, (robot-at robot1 tile_0-1): 0.971}
  (left robot1 tile_0-1 tile_0-2):
    success: 0.928
    effects: {(clear tile_0-2): 0.966, (clear tile_0-1): 0.966, (robot-at robot1 tile_0-1): 0.968,
      (robot-at robot1 tile_0-2): 0.968}
  (left robot1 tile_0-1 tile_0-3):
    success: 0.974
    effects: {(clear tile_0-3): 0.952, (clear tile_0-1): 0.952, (robot-at robot1 tile_0-1): 0.995,
      (robot-at robot1 tile_0-3): 0.995}
  (left robot1 tile_0-1 tile_1-1):
    success: 0.96
    effects: {(clear tile_1-1): 0.953, (clear tile_0-1): 0.953, (robot-at robot1 tile_0-1): 0.971,
      (robot-at robot1 tile_1-1): 0.971}
  (left robot1 tile_0-1 tile_1-2):
    success: 0.947
    effects: {(clear tile_1-2): 0.983, (clear tile_0-1): 0.983, (robot-at robot1 tile_0-1): 0.981,
      (robot-at robot1 tile_1-2): 0.981}
  (left robot1 tile_0-1 tile_1-3):
    success: 0.914
    effects: {(clear tile_1-3): 0.97, (clear tile_0-1): 0.97, (robot-at robot1 tile_0-1): 0.999,
      (robot-at robot1 tile_1-3): 0.999}
  (left robot1 tile_0-1 tile_2-1):
    success: 0.92
    effects: {(clear tile_2-1): 0.98, (clear tile_0-1): 0.98, (robot-at robot1 tile_0-1): 0.991,
      (robot-at robot1 tile_2-1): 0.991}
  (left robot1 tile_0-1 tile_2-2):
    success: 0.982
    effects: {(clear tile_2-2): 0.972, (clear tile_0-1): 0.972, (robot-at robot1 tile_0-1): 0.988,
      (robot-at robot1 tile_2-2): 0.988}
  (left robot1 tile_0-1 tile_2-3):
    success: 0.91
    effects: {(clear tile_2-3): 0.963, (clear tile_0-1): 0.963, (robot-at robot1 tile_0-1): 0.952,
      (robot-at robot1 tile_2-3): 0.952}
  (left robot1 tile_0-1 tile_3-1):
    success: 0.92
    effects: {(clear tile_3-1): 0.972, (clear tile_0-1): 0.972, (robot-at robot1 tile_0-1): 0.984,
      (robot-at robot1 tile_3-1): 0.984}
  (left robot1 tile_0-1 tile_3-2):
    success: 0.977
    effects: {(clear tile_3-2): 0.961, (clear tile_0-1): 0.961, (robot-at robot1 tile_0-1): 0.957,
      (robot-at robot1 tile_3-2): 0.957}
  (left robot1 tile_0-1 tile_3-3):
    success: 0.942
    effects: {(clear tile_3-3): 0.964, (clear tile_0-1): 0.964, (robot-at robot1 tile_0-1): 0.997,
      (robot-at robot1 tile_3-3): 0.997}
  (left robot1 tile_0-2 tile_0-1):
    success: 0.967
    effects: {(clear tile_0-1): 0.97, (clear tile_0-2): 0.97, (robot-at robot1 tile_0-2): 0.971,
      (robot-at robot1 tile_0-1): 0.971}
  (left robot1 tile_0-2 tile_0-2):
    success: 0.97
    effects: {(clear tile_0-2): 0.996, (robot-at robot1 tile_0-2): 0.977}
  (left robot1 tile_0-2 tile_0-3):
    success: 0.921
    effects: {(clear tile_0-3): 0.955, (clear tile_0-2): 0.955, (robot-at robot1 tile_0-2): 0.987,
      (robot-at robot1 tile_0-3): 0.987}
  (left robot1 tile_0-2 tile_1-1):
    success: 0.979
    effects: {(clear tile_1-1): 0.962, (clear tile_0-2): 0.962, (robot-at robot1 tile_0-2): 0.967,
      (robot-at robot1 tile_1-1): 0.967}
  (left robot1 tile_0-2 tile_1-2):
    success: 0.963
    effects: {(clear tile_1-2): 0.989, (clear tile_0-2): 0.989, (robot-at robot1 tile_0-2): 0.977,
      (robot-at robot1 tile_1-2): 0.977}
  (left robot1 tile_0-2 tile_1-3):
    success: 0.97
    effects: {(clear tile_1-3): 0.979, (clear tile_0-2): 0.979, (robot-at robot1 tile_0-2): 0.955,
      (robot-at robot1 tile_1-3): 0.955}
  (left robot1 tile_0-2 tile_2-1):
    success: 0.929
    effects: {(clear tile_2-1): 0.956, (clear tile_0-2): 0.956, (robot-at robot1 tile_0-2): 0.97,
      (robot-at robot1 tile_2-1): 0.97}
  (left robot1 tile_0-2 tile_2-2):
    success: 0.988
    effects: {(clear tile_2-2): 0.959, (clear tile_0-2): 0.959, (robot-at robot1 tile_0-2): 0.995,
      (robot-at robot1 tile_2-2): 0.995}
  (left robot1 tile_0-2 tile_2-3):
    success: 0.919
    effects: {(clear tile_2-3): 0.976, (clear tile_0-2): 0.976, (robot-at robot1 tile_0-2): 0.962,
      (robot-at robot1 tile_2-3): 0.962}
  (left robot1 tile_0-2 tile_3-1):
    success: 0.974
    effects: {(clear tile_3-1): 0.992, (clear tile_0-2): 0.992, (robot-at robot1 tile_0-2): 0.956,
      (robot-at robot1 tile_3-1): 0.956}
  (left robot1 tile_0-2 tile_3-2):
    success: 0.982
    effects: {(clear tile_3-2): 0.997, (clear tile_0-2): 0.997, (robot-at robot1 tile_0-2): 0.994,
      (robot-at robot1 tile_3-2): 0.994}
  (left robot1 tile_0-2 tile_3-3):
    success: 0.914
    effects: {(clear tile_3-3): 0.994, (clear tile_0-2): 0.994, (robot-at robot1 tile_0-2): 0.978,
      (robot-at robot1 tile_3-3): 0.978}
  (left robot1 tile_0-3 tile_0-1):
    success: 0.948
    effects: {(clear tile_0-1): 0.954, (clear tile_0-3): 0.954, (robot-at robot1 tile_0-3): 0.961,
      (robot-at robot1 tile_0-1): 0.961}
  (left robot1 tile_0-3 tile_0-2):
    success: 0.957
    effects: {(clear tile_0-2): 0.954, (clear tile_0-3): 0.954, (robot-at robot1 tile_0-3): 0.968,
      (robot-at robot1 tile_0-2): 0.968}
  (left robot1 tile_0-3 tile_0-3):
    success: 0.971
    effects: {(clear tile_0-3): 0.975, (robot-at robot1 tile_0-3): 0.984}
  (left robot1 tile_0-3 tile_1-1):
    success: 0.978
    effects: {(clear tile_1-1): 0.972, (clear tile_0-3): 0.972, (robot-at robot1 tile_0-3): 0.976,
      (robot-at robot1 tile_1-1): 0.976}
  (left robot1 tile_0-3 tile_1-2):
    success: 0.952
    effects: {(clear tile_1-2): 0.966, (clear tile_0-3): 0.966, (robot-at robot1 tile_0-3): 0.982,
      (robot-at robot1 tile_1-2): 0.982}
  (left robot1 tile_0-3 tile_1-3):
    success: 0.956
    effects: {(clear tile_1-3): 0.962, (clear tile_0-3): 0.962, (robot-at robot1 tile_0-3): 0.973,
      (robot-at robot1 tile_1-3): 0.973}
  (left robot1 tile_0-3 tile_2-1):
    success: 0.909
    effects: {(clear tile_2-1): 0.984, (clear tile_0-3): 0.984, (robot-at robot1 tile_0-3): 0.987,
      (robot-at robot1 tile_2-1): 0.987}
  (left robot1 tile_0-3 tile_2-2):
    success: 0.904
    effects: {(clear tile_2-2): 0.982, (clear tile_0-3): 0.982, (robot-at robot1 tile_0-3): 0.986,
      (robot-at robot1 tile_2-2): 0.986}
  (left robot1 tile_0-3 tile_2-3):
    success: 0.921
    effects: {(clear tile_2-3): 0.968, (clear tile_0-3): 0.968, (robot-at robot1 tile_0-3): 0.989,
      (robot-at robot1 tile_2-3): 0.989}
  (left robot1 tile_0-3 tile_3-1):
    success: 0.976
    effects: {(clear tile_3-1): 0.965, (clear tile_0-3): 0.965, (robot-at robot1 tile_0-3): 0.998,
      (robot-at robot1 tile_3-1): 0.998}
  (left robot1 tile_0-3 tile_3-2):
    success: 0.942
    effects: {(clear tile_3-2): 0.952, (clear tile_0-3): 0.952, (robot-at robot1 tile_0-3): 0.99,
      (robot-at robot1 tile_3-2): 0.99}
  (left robot1 tile_0-3 tile_3-3):
    success: 0.91
    effects: {(clear tile_3-3): 0.952, (clear tile_0-3): 0.952, (robot-at robot1 tile_0-3): 0.999,
      (robot-at robot1 tile_3-3): 0.999}
  (left robot1 tile_1-1 tile_0-1):
    success: 0.976
    effects: {(clear tile_0-1): 0.974, (clear tile_1-1): 0.974, (robot-at robot1 tile_1-1): 0.991,
      (robot-at robot1 tile_0-1): 0.991}
  (left robot1 tile_1-1 tile_0-2):
    success: 0.92
    effects: {(clear tile_0-2): 0.964, (clear tile_1-1): 0.964, (robot-at robot1 tile_1-1): 0.969,
      (robot-at robot1 tile_0-2): 0.969}
  (left robot1 tile_1-1 tile_0-3):
    success: 0.921
    effects: {(clear tile_0-3): 0.956, (clear tile_1-1): 0.956, (robot-at robot1 tile_1-1): 0.982,
      (robot-at robot1 tile_0-3): 0.982}
  (left robot1 tile_1-1 tile_1-1):
    success: 0.988
    effects: {(clear tile_1-1): 0.953, (robot-at robot1 tile_1-1): 0.972}
  (left robot1 tile_1-1 tile_1-2):
    success: 0.919
    effects: {(clear tile_1-2): 0.978, (clear tile_1-1): 0.978, (robot-at robot1 tile_1-1): 0.968,
      (robot-at robot1 tile_1-2): 0.968}
  (left robot1 tile_1-1 tile_1-3):
    success: 0.931
    effects: {(clear tile_1-3): 0.972, (clear tile_1-1): 0.972, (robot-at robot1 tile_1-1): 0.963,
      (robot-at robot1 tile_1-3): 0.963}
  (left robot1 tile_1-1 tile_2-1):
    success: 0.947
    effects: {(clear tile_2-1): 0.989, (clear tile_1-1): 0.989, (robot-at robot1 tile_1-1): 0.956,
      (robot-at robot1 tile_2-1): 0.956}
  (left robot1 tile_1-1 tile_2-2):
    success: 0.901
    effects: {(clear tile_2-2): 0.979, (clear tile_1-1): 0.979, (robot-at robot1 tile_1-1): 0.971,
      (robot-at robot1 tile_2-2): 0.971}
  (left robot1 tile_1-1 tile_2-3):
    success: 0.934
    effects: {(clear tile_2-3): 0.99, (clear tile_1-1): 0.99, (robot-at robot1 tile_1-1): 0.966,
      (robot-at robot1 tile_2-3): 0.966}
  (left robot1 tile_1-1 tile_3-1):
    success: 0.926
    effects: {(clear tile_3-1): 0.999, (clear tile_1-1): 0.999, (robot-at robot1 tile_1-1): 0.999,
      (robot-at robot1 tile_3-1): 0.999}
  (left robot1 tile_1-1 tile_3-2):
    success: 0.914
    effects: {(clear tile_3-2): 0.993, (clear tile_1-1): 0.993, (robot-at robot1 tile_1-1): 0.956,
      (robot-at robot1 tile_3-2): 0.956}
  (left robot1 tile_1-1 tile_3-3):
    success: 0.956
    effects: {(clear tile_3-3): 0.953, (clear tile_1-1): 0.953, (robot-at robot1 tile_1-1): 0.963,
      (robot-at robot1 tile_3-3): 0.963}
  (left robot1 tile_1-2 tile_0-1):
    success: 0.97
    effects: {(clear tile_0-1): 0.951, (clear tile_1-2): 0.951, (robot-at robot1 tile_1-2): 0.982,
      (robot-at robot1 tile_0-1): 0.982}
  (left robot1 tile_1-2 tile_0-2):
    success: 0.947
    effects: {(clear tile_0-2): 0.973, (clear tile_1-2): 0.973, (robot-at robot1 tile_1-2): 0.957,
      (robot-at robot1 tile_0-2): 0.957}
  (left robot1 tile_1-2 tile_0-3):
    success: 0.933
    effects: {(clear tile_0-3): 0.984, (clear tile_1-2): 0.984, (robot-at robot1 tile_1-2): 0.957,
      (robot-at robot1 tile_0-3): 0.957}
  (left robot1 tile_1-2 tile_1-1):
    success: 0.911
    effects: {(clear tile_1-1): 0.955, (clear tile_1-2): 0.955, (robot-at robot1 tile_1-2): 0.972,
      (robot-at robot1 tile_1-1): 0.972}
  (left robot1 tile_1-2 tile_1-2):
    success: 0.928
    effects: {(clear tile_1-2): 0.972, (robot-at robot1 tile_1-2): 0.987}
  (left robot1 tile_1-2 tile_1-3):
    success: 0.919
    effects: {(clear tile_1-3): 0.967, (clear tile_1-2): 0.967, (robot-at robot1 tile_1-2): 0.992,
      (robot-at robot1 tile_1-3): 0.992}
  (left robot1 tile_1-2 tile_2-1):
    success: 0.967
    effects: {(clear tile_2-1): 0.97, (clear tile_1-2): 0.97, (robot-at robot1 tile_1-2): 0.994,
      (robot-at robot1 tile_2-1): 0.994}
  (left robot1 tile_1-2 tile_2-2):
    success: 0.958
    effects: {(clear tile_2-2): 0.978, (clear tile_1-2): 0.978, (robot-at robot1 tile_1-2): 0.973,
      (robot-at robot1 tile_2-2): 0.973}
  (left robot1 tile_1-2 tile_2-3):
    success: 0.945
    effects: {(clear tile_2-3): 0.996, (clear tile_1-2): 0.996, (robot-at robot1 tile_1-2): 0.968,
      (robot-at robot1 tile_2-3): 0.968}
  (left robot1 tile_1-2 tile_3-1):
    success: 0.99
    effects: {(clear tile_3-1): 0.996, (clear tile_1-2): 0.996, (robot-at robot1 tile_1-2): 0.961,
      (robot-at robot1 tile_3-1): 0.961}
  (left robot1 tile_1-2 tile_3-2):
    success: 0.973
    effects: {(clear tile_3-2): 0.974, (clear tile_1-2): 0.974, (robot-at robot1 tile_1-2): 0.958,
      (robot-at robot1 tile_3-2): 0.958}
  (left robot1 tile_1-2 tile_3-3):
    success: 0.929
    effects: {(clear tile_3-3): 0.974, (clear tile_1-2): 0.974, (robot-at robot1 tile_1-2): 0.978,
      (robot-at robot1 tile_3-3): 0.978}
  (left robot1 tile_1-3 tile_0-1):
    success: 0.984
    effects: {(clear tile_0-1): 0.981, (clear tile_1-3): 0.981, (robot-at robot1 tile_1-3): 0.984,
      (robot-at robot1 tile_0-1): 0.984}
  (left robot1 tile_1-3 tile_0-2):
    success: 0.979
    effects: {(clear tile_0-2): 0.992, (clear tile_1-3): 0.992, (robot-at robot1 tile_1-3): 0.978,
      (robot-at robot1 tile_0-2): 0.978}
  (left robot1 tile_1-3 tile_0-3):
    success: 0.951
    effects: {(clear tile_0-3): 0.974, (clear tile_1-3): 0.974, (robot-at robot1 tile_1-3): 0.998,
      (robot-at robot1 tile_0-3): 0.998}
  (left robot1 tile_1-3 tile_1-1):
    success: 0.946
    effects: {(clear tile_1-1): 0.966, (clear tile_1-3): 0.966, (robot-at robot1 tile_1-3): 0.988,
      (robot-at robot1 tile_1-1): 0.988}
  (left robot1 tile_1-3 tile_1-2):
    success: 0.949
    effects: {(clear tile_1-2): 0.969, (clear tile_1-3): 0.969, (robot-at robot1 tile_1-3): 0.968,
      (robot-at robot1 tile_1-2): 0.968}
  (left robot1 tile_1-3 tile_1-3):
    success: 0.937
    effects: {(clear tile_1-3): 0.985, (robot-at robot1 tile_1-3): 0.961}
  (left robot1 tile_1-3 tile_2-1):
    success: 0.936
    effects: {(clear tile_2-1): 0.997, (clear tile_1-3): 0.997, (robot-at robot1 tile_1-3): 0.995,
      (robot-at robot1 tile_2-1): 0.995}
  (left robot1 tile_1-3 tile_2-2):
    success: 0.932
    effects: {(clear tile_2-2): 0.99, (clear tile_1-3): 0.99, (robot-at robot1 tile_1-3): 0.984,
      (robot-at robot1 tile_2-2): 0.984}
  (left robot1 tile_1-3 tile_2-3):
    success: 0.917
    effects: {(clear tile_2-3): 0.982, (clear tile_1-3): 0.982, (robot-at robot1 tile_1-3): 0.994,
      (robot-at robot1 tile_2-3): 0.994}
  (left robot1 tile_1-3 tile_3-1):
    success: 0.987
    effects: {(clear tile_3-1): 0.965, (clear tile_1-3): 0.965, (robot-at robot1 tile_1-3): 0.997,
      (robot-at robot1 tile_3-1): 0.997}
  (left robot1 tile_1-3 tile_3-2):
    success: 0.957
    effects: {(clear tile_3-2): 0.977, (clear tile_1-3): 0.977, (robot-at robot1 tile_1-3): 0.979,
      (robot-at robot1 tile_3-2): 0.979}
  (left robot1 tile_1-3 tile_3-3):
    success: 0.909
    effects: {(clear tile_3-3): 0.989, (clear tile_1-3): 0.989, (robot-at robot1 tile_1-3): 0.968,
      (robot-at robot1 tile_3-3): 0.968}
  (left robot1 tile_2-1 tile_0-1):
    success: 0.908
    effects: {(clear tile_0-1): 0.972, (clear tile_2-1): 0.972, (robot-at robot1 tile_2-1): 0.996,
      (robot-at robot1 tile_0-1): 0.996}
  (left robot1 tile_2-1 tile_0-2):
    success: 0.921
    effects: {(clear tile_0-2): 0.963, (clear tile_2-1): 0.963, (robot-at robot1 tile_2-1): 0.959,
      (robot-at robot1 tile_0-2): 0.959}
  (left robot1 tile_2-1 tile_0-3):
    success: 0.946
    effects: {(clear tile_0-3): 0.994, (clear tile_2-1): 0.994, (robot-at robot1 tile_2-1): 0.98,
      (robot-at robot1 tile_0-3): 0.98}
  (left robot1 tile_2-1 tile_1-1):
    success: 0.989
    effects: {(clear tile_1-1): 0.991, (clear tile_2-1): 0.991, (robot-at robot1 tile_2-1): 0.993,
      (robot-at robot1 tile_1-1): 0.993}
  (left robot1 tile_2-1 tile_1-2):
    success: 0.902
    effects: {(clear tile_1-2): 0.971, (clear tile_2-1): 0.971, (robot-at robot1 tile_2-1): 0.964,
      (robot-at robot1 tile_1-2): 0.964}
  (left robot1 tile_2-1 tile_1-3):
    success: 0.927
    effects: {(clear tile_1-3): 0.955, (clear tile_2-1): 0.955, (robot-at robot1 tile_2-1): 0.978,
      (robot-at robot1 tile_1-3): 0.978}
  (left robot1 tile_2-1 tile_2-1):
    success: 0.919
    effects: {(clear tile_2-1): 0.97, (robot-at robot1 tile_2-1): 0.985}
  (left robot1 tile_2-1 tile_2-2):
    success: 0.98
    effects: {(clear tile_2-2): 0.986, (clear tile_2-1): 0.986, (robot-at robot1 tile_2-1): 0.999,
      (robot-at robot1 tile_2-2): 0.999}
  (left robot1 tile_2-1 tile_2-3):
    success: 0.927
    effects: {(clear tile_2-3): 0.985, (clear tile_2-1): 0.985, (robot-at robot1 tile_2-1): 0.979,
      (robot-at robot1 tile_2-3): 0.979}
  (left robot1 tile_2-1 tile_3-1):
    success: 0.909
    effects: {(clear tile_3-1): 0.977, (clear tile_2-1): 0.977, (robot-at robot1 tile_2-1): 0.978,
      (robot-at robot1 tile_3-1): 0.978}
  (left robot1 tile_2-1 tile_3-2):
    success: 0.937
    effects: {(clear tile_3-2): 0.994, (clear tile_2-1): 0.994, (robot-at robot1 tile_2-1): 0.995,
      (robot-at robot1 tile_3-2): 0.995}
  (left robot1 tile_2-1 tile_3-3):
    success: 0.904
    effects: {(robot-at robot1 tile_2-1): 0.981, (robot-at robot1 tile_3-3): 0.981}
  (left robot1 tile_2-2 tile_0-1):
    success: 0.916
    effects: {(clear tile_0-1): 0.963, (clear tile_2-2): 0.963, (robot-at robot1 tile_2-2): 0.976,
      (robot-at robot1 tile_0-1): 0.976}
  (left robot1 tile_2-2 tile_0-2):
    success: 0.904
    effects: {(clear tile_0-2): 0.978, (clear tile_2-2): 0.978, (robot-at robot1 tile_2-2): 0.96,
      (robot-at robot1 tile_0-2): 0.96}
  (left robot1 tile_2-2 tile_0-3):
    success: 0.977
    effects: {(clear tile_0-3): 0.985, (clear tile_2-2): 0.985, (robot-at robot1 tile_2-2): 0.955,
      (robot-at robot1 tile_0-3): 0.955}
  (left robot1 tile_2-2 tile_1-1):
    success: 0.966
    effects: {(clear tile_1-1): 0.999, (clear tile_2-2): 0.999, (robot-at robot1 tile_2-2): 0.981,
      (robot-at robot1 tile_1-1): 0.981}
  (left robot1 tile_2-2 tile_1-2):
    success: 0.912
    effects: {(clear tile_1-2): 0.954, (clear tile_2-2): 0.954, (robot-at robot1 tile_2-2): 0.97,
      (robot-at robot1 tile_1-2): 0.97}
  (left robot1 tile_2-2 tile_1-3):
    success: 0.986
    effects: {(clear tile_1-3): 0.981, (clear tile_2-2): 0.981, (robot-at robot1 tile_2-2): 0.974,
      (robot-at robot1 tile_1-3): 0.974}
  (left robot1 tile_2-2 tile_2-1):
    success: 0.929
    effects: {(clear tile_2-1): 0.986, (clear tile_2-2): 0.986, (robot-at robot1 tile_2-2): 0.979,
      (robot-at robot1 tile_2-1): 0.979}
  (left robot1 tile_2-2 tile_2-2):
    success: 0.984
    effects: {(clear tile_2-2): 0.963, (robot-at robot1 tile_2-2): 0.981}
  (left robot1 tile_2-2 tile_2-3):
    success: 0.952
    effects: {(clear tile_2-3): 0.965, (clear tile_2-2): 0.965, (robot-at robot1 tile_2-2): 0.98,
      (robot-at robot1 tile_2-3): 0.98}
  (left robot1 tile_2-2 tile_3-1):
    success: 0.922
    effects: {(clear tile_3-1): 0.955, (clear tile_2-2): 0.955, (robot-at robot1 tile_2-2): 0.982,
      (robot-at robot1 tile_3-1): 0.982}
  (left robot1 tile_2-2 tile_3-2):
    success: 0.926
    effects: {(clear tile_3-2): 0.999, (clear tile_2-2): 0.999, (robot-at robot1 tile_2-2): 0.96,
      (robot-at robot1 tile_3-2): 0.96}
  (left robot1 tile_2-2 tile_3-3):
    success: 0.91
    effects: {(clear tile_3-3): 0.968, (clear tile_2-2): 0.968, (robot-at robot1 tile_2-2): 0.963,
      (robot-at robot1 tile_3-3): 0.963}
  (left robot1 tile_2-3 tile_0-1):
    success: 0.938
    effects: {(clear tile_0-1): 0.979, (clear tile_2-3): 0.979, (robot-at robot1 tile_2-3): 0.989,
      (robot-at robot1 tile_0-1): 0.989}
  (left robot1 tile_2-3 tile_0-2):
    success: 0.925
    effects: {(clear tile_0-2): 0.951, (clear tile_2-3): 0.951, (robot-at robot1 tile_2-3): 0.979,
      (robot-at robot1 tile_0-2): 0.979}
  (left robot1 tile_2-3 tile_0-3):
    success: 0.909
    effects: {(clear tile_0-3): 0.984, (clear tile_2-3): 0.984, (robot-at robot1 tile_2-3): 0.959,
      (robot-at robot1 tile_0-3): 0.959}
  (left robot1 tile_2-3 tile_1-1):
    success: 0.961
    effects: {(clear tile_1-1): 0.98, (clear tile_2-3): 0.98, (robot-at robot1 tile_2-3): 0.978,
      (robot-at robot1 tile_1-1): 0.978}
  (left robot1 tile_2-3 tile_1-2):
    success: 0.978
    effects: {(clear tile_1-2): 0.98, (clear tile_2-3): 0.98, (robot-at robot1 tile_2-3): 0.971,
      (robot-at robot1 tile_1-2): 0.971}
  (left robot1 tile_2-3 tile_1-3):
    success: 0.952
    effects: {(clear tile_1-3): 0.978, (clear tile_2-3): 0.978, (robot-at robot1 tile_2-3): 0.958,
      (robot-at robot1 tile_1-3): 0.958}
  (left robot1 tile_2-3 tile_2-1):
    success: 0.905
    effects: {(clear tile_2-1): 0.992, (clear tile_2-3): 0.992, (robot-at robot1 tile_2-3): 0.954,
      (robot-at robot1 tile_2-1): 0.954}
  (left robot1 tile_2-3 tile_2-2):
    success: 0.986
    effects: {(clear tile_2-2): 0.97, (clear tile_2-3): 0.97, (robot-at robot1 tile_2-3): 0.974,
      (robot-at robot1 tile_2-2): 0.974}
  (left robot1 tile_2-3 tile_2-3):
    success: 0.953
    effects: {(clear tile_2-3): 0.988, (robot-at robot1 tile_2-3): 0.998}
  (left robot1 tile_2-3 tile_3-1):
    success: 0.969
    effects: {(clear tile_3-1): 0.97, (clear tile_2-3): 0.97, (robot-at robot1 tile_2-3): 0.979,
      (robot-at robot1 tile_3-1): 0.979}
  (left robot1 tile_2-3 tile_3-2):
    success: 0.935
    effects: {(clear tile_3-2): 0.998, (clear tile_2-3): 0.998, (robot-at robot1 tile_2-3): 0.982,
      (robot-at robot1 tile_3-2): 0.982}
  (left robot1 tile_2-3 tile_3-3):
    success: 0.984
    effects: {(clear tile_3-3): 0.966, (clear tile_2-3): 0.966, (robot-at robot1 tile_2-3): 0.993,
      (robot-at robot1 tile_3-3): 0.993}
  (left robot1 tile_3-1 tile_0-1):
    success: 0.926
    effects: {(robot-at robot1 tile_3-1): 0.981, (robot-at robot1 tile_0-1): 0.981}
  (left robot1 tile_3-1 tile_0-2):
    success: 0.975
    effects: {(clear tile_0-2): 0.981, (clear tile_3-1): 0.981, (robot-at robot1 tile_3-1): 0.958,
      (robot-at robot1 tile_0-2): 0.958}
  (left robot1 tile_3-1 tile_0-3):
    success: 0.956
    effects: {(clear tile_0-3): 0.988, (clear tile_3-1): 0.988, (robot-at robot1 tile_3-1): 0.998,
      (robot-at robot1 tile_0-3): 0.998}
  (left robot1 tile_3-1 tile_1-1):
    success: 0.979
    effects: {(clear tile_1-1): 0.963, (clear tile_3-1): 0.963, (robot-at robot1 tile_3-1): 0.959,
      (robot-at robot1 tile_1-1): 0.959}
  (left robot1 tile_3-1 tile_1-2):
    success: 0.951
    effects: {(clear tile_1-2): 0.971, (clear tile_3-1): 0.971, (robot-at robot1 tile_3-1): 0.988,
      (robot-at robot1 tile_1-2): 0.988}
  (left robot1 tile_3-1 tile_1-3):
    success: 0.915
    effects: {(clear tile_1-3): 0.956, (clear tile_3-1): 0.956, (robot-at robot1 tile_3-1): 0.96,
      (robot-at robot1 tile_1-3): 0.96}
  (left robot1 tile_3-1 tile_2-1):
    success: 0.902
    effects: {(clear tile_2-1): 0.988, (clear tile_3-1): 0.988, (robot-at robot1 tile_3-1): 0.994,
      (robot-at robot1 tile_2-1): 0.994}
  (left robot1 tile_3-1 tile_2-2):
    success: 0.948
    effects: {(clear tile_2-2): 0.989, (clear tile_3-1): 0.989}
  (left robot1 tile_3-1 tile_2-3):
    success: 0.986
    effects: {(clear tile_2-3): 0.951, (clear tile_3-1): 0.951, (robot-at robot1 tile_3-1): 0.953,
      (robot-at robot1 tile_2-3): 0.953}
  (left robot1 tile_3-1 tile_3-1):
    success: 0.958
    effects: {(clear tile_3-1): 0.975, (robot-at robot1 tile_3-1): 0.993}
  (left robot1 tile_3-1 tile_3-2):
    success: 0.925
    effects: {(clear tile_3-2): 0.95, (clear tile_3-1): 0.95, (robot-at robot1 tile_3-1): 0.96,
      (robot-at robot1 tile_3-2): 0.96}
  (left robot1 tile_3-1 tile_3-3):
    success: 0.972
    effects: {(clear tile_3-3): 0.991, (clear tile_3-1): 0.991, (robot-at robot1 tile_3-1): 0.998,
      (robot-at robot1 tile_3-3): 0.998}
  (left robot1 tile_3-2 tile_0-1):
    success: 0.98
    effects: {(clear tile_0-1): 0.999, (clear tile_3-2): 0.999, (robot-at robot1 tile_3-2): 0.972,
      (robot-at robot1 tile_0-1): 0.972}
  (left robot1 tile_3-2 tile_0-2):
    success: 0.924
    effects: {(clear tile_0-2): 0.997, (clear tile_3-2): 0.997, (robot-at robot1 tile_3-2): 0.953,
      (robot-at robot1 tile_0-2): 0.953}
  (left robot1 tile_3-2 tile_0-3):
    success: 0.958
    effects: {(clear tile_0-3): 0.974, (clear tile_3-2): 0.974, (robot-at robot1 tile_3-2): 0.982,
      (robot-at robot1 tile_0-3): 0.982}
  (left robot1 tile_3-2 tile_1-1):
    success: 0.907
    effects: {(clear tile_1-1): 0.973, (clear tile_3-2): 0.973, (robot-at robot1 tile_3-2): 0.988,
      (robot-at robot1 tile_1-1): 0.988}
  (left robot1 tile_3-2 tile_1-2):
    success: 0.941
    effects: {(clear tile_1-2): 0.97, (clear tile_3-2): 0.97, (robot-at robot1 tile_3-2): 0.955,
      (robot-at robot1 tile_1-2): 0.955}
  (left robot1 tile_3-2 tile_1-3):
    success: 0.954
    effects: {(clear tile_1-3): 0.998, (clear tile_3-2): 0.998, (robot-at robot1 tile_3-2): 0.954,
      (robot-at robot1 tile_1-3): 0.954}
  (left robot1 tile_3-2 tile_2-1):
    success: 0.95
    effects: {(clear tile_2-1): 0.983, (clear tile_3-2): 0.983, (robot-at robot1 tile_3-2): 0.961,
      (robot-at robot1 tile_2-1): 0.961}
  (left robot1 tile_3-2 tile_2-2):
    success: 0.925
    effects: {(clear tile_2-2): 0.982, (clear tile_3-2): 0.982, (robot-at robot1 tile_3-2): 0.986,
      (robot-at robot1 tile_2-2): 0.986}
  (left robot1 tile_3-2 tile_2-3):
    success: 0.913
    effects: {(clear tile_2-3): 0.97, (clear tile_3-2): 0.97, (robot-at robot1 tile_3-2): 0.984,
      (robot-at robot1 tile_2-3): 0.984}
  (left robot1 tile_3-2 tile_3-1):
    success: 0.903
    effects: {(clear tile_3-1): 0.967, (clear tile_3-2): 0.967, (robot-at robot1 tile_3-2): 0.986,
      (robot-at robot1 tile_3-1): 0.986}
  (left robot1 tile_3-2 tile_3-2):
    success: 0.98
    effects: {(clear tile_3-2): 0.998, (robot-at robot1 tile_3-2): 0.995}
  (left robot1 tile_3-2 tile_3-3):
    success: 0.97
    effects: {(clear tile_3-3): 0.971, (clear tile_3-2): 0.971, (robot-at robot1 tile_3-2): 0.961,
      (robot-at robot1 tile_3-3): 0.961}
  (left robot1 tile_3-3 tile_0-1):
    success: 0.979
    effects: {(clear tile_0-1): 0.959, (clear tile_3-3): 0.959, (robot-at robot1 tile_3-3): 0.985,
      (robot-at robot1 tile_0-1): 0.985}
  (left robot1 tile_3-3 tile_0-2):
    success: 0.935
    effects: {(clear tile_0-2): 0.986, (clear tile_3-3): 0.986, (robot-at robot1 tile_3-3): 0.964,
      (robot-at robot1 tile_0-2): 0.964}
  (left robot1 tile_3-3 tile_0-3):
    success: 0.928
    effects: {(clear tile_0-3): 0.993, (clear tile_3-3): 0.993, (robot-at robot1 tile_3-3): 0.961,
      (robot-at robot1 tile_0-3): 0.961}
  (left robot1 tile_3-3 tile_1-1):
    success: 0.987
    effects: {(clear tile_1-1): 0.977, (clear tile_3-3): 0.977, (robot-at robot1 tile_3-3): 0.989,
      (robot-at robot1 tile_1-1): 0.989}
  (left robot1 tile_3-3 tile_1-2):
    success: 0.967
    effects: {(clear tile_1-2): 0.954, (clear tile_3-3): 0.954, (robot-at robot1 tile_3-3): 0.974,
      (robot-at robot1 tile_1-2): 0.974}
  (left robot1 tile_3-3 tile_1-3):
    success: 0.961
    effects: {(clear tile_1-3): 0.999, (clear tile_3-3): 0.999, (robot-at robot1 tile_3-3): 0.967,
      (robot-at robot1 tile_1-3): 0.967}
  (left robot1 tile_3-3 tile_2-1):
    success: 0.964
    effects: {(clear tile_2-1): 0.983, (clear tile_3-3): 0.983, (robot-at robot1 tile_3-3): 0.986,
      (robot-at robot1 tile_2-1): 0.986}
  (left robot1 tile_3-3 tile_2-2):
    success: 0.926
    effects: {(clear tile_2-2): 0.998, (clear tile_3-3): 0.998, (robot-at robot1 tile_3-3): 0.991,
      (robot-at robot1 tile_2-2): 0.991}
  (left robot1 tile_3-3 tile_2-3):
    success: 0.966
    effects: {(clear tile_2-3): 0.954, (clear tile_3-3): 0.954, (robot-at robot1 tile_3-3): 0.978,
      (robot-at robot1 tile_2-3): 0.978}
  (left robot1 tile_3-3 tile_3-1):
    success: 0.902
    effects: {(clear tile_3-1): 0.963, (clear tile_3-3): 0.963, (robot-at robot1 tile_3-3): 0.969,
      (robot-at robot1 tile_3-1): 0.969}
  (left robot1 tile_3-3 tile_3-2):
    success: 0.917
    effects: {(clear tile_3-2): 0.994, (clear tile_3-3): 0.994, (robot-at robot1 tile_3-3): 0.958,
      (robot-at robot1 tile_3-2): 0.958}
  (left robot1 tile_3-3 tile_3-3):
    success: 0.961
    effects: {(clear tile_3-3): 0.993, (robot-at robot1 tile_3-3): 0.966}
  (left robot2 tile_0-1 tile_0-1):
    success: 0.949
    effects: {(clear tile_0-1): 0.957, (robot-at robot2 tile_0-1): 0.959}
  (left robot2 tile_0-1 tile_0-2):
    success: 0.989
    effects: {(clear tile_0-2): 0.964, (clear tile_0-1): 0.964, (robot-at robot2 tile_0-1): 0.962,
      (robot-at robot2 tile_0-2): 0.962}
  (left robot2 tile_0-1 tile_0-3):
    success: 0.979
    effects: {(clear tile_0-3): 0.992, (clear tile_0-1): 0.992, (robot-at robot2 tile_0-1): 0.968,
      (robot-at robot2 tile_0-3): 0.968}
  (left robot2 tile_0-1 tile_1-1):
    success: 0.916
    effects: {(clear tile_1-1): 0.971, (clear tile_0-1): 0.971, (robot-at robot2 tile_0-1): 0.961,
      (robot-at robot2 tile_1-1): 0.961}
  (left robot2 tile_0-1 tile_1-2):
    success: 0.956
    effects: {(clear tile_1-2): 0.958, (clear tile_0-1): 0.958, (robot-at robot2 tile_0-1): 0.961,
      (robot-at robot2 tile_1-2): 0.961}
  (left robot2 tile_0-1 tile_1-3):
    success: 0.918
    effects: {(clear tile_1-3): 0.987, (clear tile_0-1): 0.987, (robot-at robot2 tile_0-1): 0.956,
      (robot-at robot2 tile_1-3): 0.956}
  (left robot2 tile_0-1 tile_2-1):
    success: 0.929
    effects: {(clear tile_2-1): 0.997, (clear tile_0-1): 0.997, (robot-at robot2 tile_0-1): 0.963,
      (robot-at robot2 tile_2-1): 0.963}
  (left robot2 tile_0-1 tile_2-2):
    success: 0.976
    effects: {(clear tile_2-2): 0.992, (clear tile_0-1): 0.992, (robot-at robot2 tile_0-1): 0.976,
      (robot-at robot2 tile_2-2): 0.976}
  (left robot2 tile_0-1 tile_2-3):
    success: 0.961
    effects: {(clear tile_2-3): 0.955, (clear tile_0-1): 0.955, (robot-at robot2 tile_0-1): 0.972,
      (robot-at robot2 tile_2-3): 0.972}
  (left robot2 tile_0-1 tile_3-1):
    success: 0.97
    effects: {(clear tile_3-1): 0.962, (clear tile_0-1): 0.962, (robot-at robot2 tile_0-1): 0.981,
      (robot-at robot2 tile_3-1): 0.981}
  (left robot2 tile_0-1 tile_3-2):
    success: 0.931
    effects: {(clear tile_3-2): 0.985, (clear tile_0-1): 0.985, (robot-at robot2 tile_0-1): 0.977,
      (robot-at robot2 tile_3-2): 0.977}
  (left robot2 tile_0-1 tile_3-3):
    success: 0.947
    effects: {(clear tile_3-3): 0.995, (clear tile_0-1): 0.995, (robot-at robot2 tile_0-1): 0.982,
      (robot-at robot2 tile_3-3): 0.982}
  (left robot2 tile_0-2 tile_0-1):
    success: 0.928
    effects: {(clear tile_0-1): 0.998, (clear tile_0-2): 0.998, (robot-at robot2 tile_0-2): 0.962,
      (robot-at robot2 tile_0-1): 0.962}
  (left robot2 tile_0-2 tile_0-2):
    success: 0.948
    effects: {(clear tile_0-2): 0.971, (robot-at robot2 tile_0-2): 0.98}
  (left robot2 tile_0-2 tile_0-3):
    success: 0.914
    effects: {(clear tile_0-3): 0.992, (clear tile_0-2): 0.992, (robot-at robot2 tile_0-2): 0.956,
      (robot-at robot2 tile_0-3): 0.956}
  (left robot2 tile_0-2 tile_1-1):
    success: 0.99
    effects: {(clear tile_1-1): 0.971, (clear tile_0-2): 0.971, (robot-at robot2 tile_0-2): 0.992,
      (robot-at robot2 tile_1-1): 0.992}
  (left robot2 tile_0-2 tile_1-2):
    success: 0.916
    effects: {(clear tile_1-2): 0.964, (clear tile_0-2): 0.964, (robot-at robot2 tile_0-2): 0.972,
      (robot-at robot2 tile_1-2): 0.972}
  (left robot2 tile_0-2 tile_1-3):
    success: 0.931
    effects: {(clear tile_1-3): 0.979, (clear tile_0-2): 0.979, (robot-at robot2 tile_0-2): 0.972,
      (robot-at robot2 tile_1-3): 0.972}
  (left robot2 tile_0-2 tile_2-1):
    success: 0.9
    effects: {(clear tile_2-1): 0.979, (clear tile_0-2): 0.979, (robot-at robot2 tile_0-2): 0.963,
      (robot-at robot2 tile_2-1): 0.963}
  (left robot2 tile_0-2 tile_2-2):
    success: 0.949
    effects: {(clear tile_2-2): 0.997, (clear tile_0-2): 0.997, (robot-at robot2 tile_0-2): 0.961,
      (robot-at robot2 tile_2-2): 0.961}
  (left robot2 tile_0-2 tile_2-3):
    success: 0.913
    effects: {(clear tile_2-3): 0.951, (clear tile_0-2): 0.951, (robot-at robot2 tile_0-2): 0.999,
      (robot-at robot2 tile_2-3): 0.999}
  (left robot2 tile_0-2 tile_3-1):
    success: 0.954
    effects: {(clear tile_3-1): 0.968, (clear tile_0-2): 0.968, (robot-at robot2 tile_0-2): 0.985,
      (robot-at robot2 tile_3-1): 0.985}
  (left robot2 tile_0-2 tile_3-2):
    success: 0.949
    effects: {(clear tile_3-2): 0.999, (clear tile_0-2): 0.999, (robot-at robot2 tile_0-2): 0.99,
      (robot-at robot2 tile_3-2): 0.99}
  (left robot2 tile_0-2 tile_3-3):
    success: 0.986
    effects: {(clear tile_3-3): 0.985, (clear tile_0-2): 0.985, (robot-at robot2 tile_0-2): 0.987,
      (robot-at robot2 tile_3-3): 0.987}
  (left robot2 tile_0-3 tile_0-1):
    success: 0.903
    effects: {(clear tile_0-1): 0.963, (clear tile_0-3): 0.963, (robot-at robot2 tile_0-3): 0.971,
      (robot-at robot2 tile_0-1): 0.971}
  (left robot2 tile_0-3 tile_0-2):
    success: 0.921
    effects: {(clear tile_0-2): 0.966, (clear tile_0-3): 0.966, (robot-at robot2 tile_0-3): 0.975,
      (robot-at robot2 tile_0-2): 0.975}
  (left robot2 tile_0-3 tile_0-3):
    success: 0.927
    effects: {(clear tile_0-3): 0.977, (robot-at robot2 tile_0-3): 0.962}
  (left robot2 tile_0-3 tile_1-1):
    success: 0.969
    effects: {(clear tile_1-1): 0.997, (clear tile_0-3): 0.997, (robot-at robot2 tile_0-3): 0.963,
      (robot-at robot2 tile_1-1): 0.963}
  (left robot2 tile_0-3 tile_1-2):
    success: 0.955
    effects: {(clear tile_1-2): 0.953, (clear tile_0-3): 0.953, (robot-at robot2 tile_0-3): 0.968,
      (robot-at robot2 tile_1-2): 0.968}
  (left robot2 tile_0-3 tile_1-3):
    success: 0.978
    effects: {(clear tile_1-3): 0.977, (clear tile_0-3): 0.977, (robot-at robot2 tile_0-3): 0.986,
      (robot-at robot2 tile_1-3): 0.986}
  (left robot2 tile_0-3 tile_2-1):
    success: 0.952
    effects: {(clear tile_2-1): 0.975, (clear tile_0-3): 0.975, (robot-at robot2 tile_0-3): 0.971,
      (robot-at robot2 tile_2-1): 0.971}
  (left robot2 tile_0-3 tile_2-2):
    success: 0.963
    effects: {(clear tile_2-2): 0.965, (clear tile_0-3): 0.965, (robot-at robot2 tile_0-3): 0.952,
      (robot-at robot2 tile_2-2): 0.952}
  (left robot2 tile_0-3 tile_2-3):
    success: 0.962
    effects: {(clear tile_2-3): 0.958, (clear tile_0-3): 0.958, (robot-at robot2 tile_0-3): 0.996,
      (robot-at robot2 tile_2-3): 0.996}
  (left robot2 tile_0-3 tile_3-1):
    success: 0.905
    effects: {(clear tile_3-1): 0.994, (clear tile_0-3): 0.994, (robot-at robot2 tile_0-3): 0.953,
      (robot-at robot2 tile_3-1): 0.953}
  (left robot2 tile_0-3 tile_3-2):
    success: 0.958
    effects: {(clear tile_3-2): 0.968, (clear tile_0-3): 0.968, (robot-at robot2 tile_0-3): 0.992,
      (robot-at robot2 tile_3-2): 0.992}
  (left robot2 tile_0-3 tile_3-3):
    success: 0.944
    effects: {(clear tile_3-3): 0.995, (clear tile_0-3): 0.995, (robot-at robot2 tile_0-3): 0.973,
      (robot-at robot2 tile_3-3): 0.973}
  (left robot2 tile_1-1 tile_0-1):
    success: 0.96
    effects: {(clear tile_0-1): 0.993, (clear tile_1-1): 0.993, (robot-at robot2 tile_1-1): 0.976,
      (robot-at robot2 tile_0-1): 0.976}
  (left robot2 tile_1-1 tile_0-2):
    success: 0.918
    effects: {(clear tile_0-2): 0.997, (clear tile_1-1): 0.997, (robot-at robot2 tile_1-1): 0.951,
      (robot-at robot2 tile_0-2): 0.951}
  (left robot2 tile_1-1 tile_0-3):
    success: 0.94
    effects: {(clear tile_0-3): 0.995, (clear tile_1-1): 0.995, (robot-at robot2 tile_1-1): 0.991,
      (robot-at robot2 tile_0-3): 0.991}
  (left robot2 tile_1-1 tile_1-1):
    success: 0.977
    effects: {(clear tile_1-1): 0.971, (robot-at robot2 tile_1-1): 0.961}
  (left robot2 tile_1-1 tile_1-2):
    success: 0.972
    effects: {(clear tile_1-2): 0.965, (clear tile_1-1): 0.965, (robot-at robot2 tile_1-1): 0.997,
      (robot-at robot2 tile_1-2): 0.997}
  (left robot2 tile_1-1 tile_1-3):
    success: 0.945
    effects: {(clear tile_1-3): 0.97, (clear tile_1-1): 0.97, (robot-at robot2 tile_1-1): 0.997,
      (robot-at robot2 tile_1-3): 0.997}
  (left robot2 tile_1-1 tile_2-1):
    success: 0.919
    effects: {(clear tile_2-1): 0.967, (clear tile_1-1): 0.967, (robot-at robot2 tile_1-1): 0.973,
      (robot-at robot2 tile_2-1): 0.973}
  (left robot2 tile_1-1 tile_2-2):
    success: 0.919
    effects: {(clear tile_2-2): 0.994, (clear tile_1-1): 0.994, (robot-at robot2 tile_1-1): 0.958,
      (robot-at robot2 tile_2-2): 0.958}
  (left robot2 tile_1-1 tile_2-3):
    success: 0.955
    effects: {(clear tile_2-3): 0.976, (clear tile_1-1): 0.976, (robot-at robot2 tile_1-1): 0.958,
      (robot-at robot2 tile_2-3): 0.958}
  (left robot2 tile_1-1 tile_3-1):
    success: 0.902
    effects: {(clear tile_3-1): 0.96, (clear tile_1-1): 0.96, (robot-at robot2 tile_1-1): 0.975,
      (robot-at robot2 tile_3-1): 0.975}
  (left robot2 tile_1-1 tile_3-2):
    success: 0.931
    effects: {(clear tile_3-2): 0.97, (clear tile_1-1): 0.97, (robot-at robot2 tile_1-1): 0.99,
      (robot-at robot2 tile_3-2): 0.99}
  (left robot2 tile_1-1 tile_3-3):
    success: 0.99
    effects: {(clear tile_3-3): 0.987, (clear tile_1-1): 0.987, (robot-at robot2 tile_1-1): 0.994,
      (robot-at robot2 tile_3-3): 0.994}
  (left robot2 tile_1-2 tile_0-1):
    success: 0.923
    effects: {(clear tile_0-1): 0.978, (clear tile_1-2): 0.978, (robot-at robot2 tile_1-2): 0.998,
      (robot-at robot2 tile_0-1): 0.998}
  (left robot2 tile_1-2 tile_0-2):
    success: 0.957
    effects: {(clear tile_0-2): 0.968, (clear tile_1-2): 0.968, (robot-at robot2 tile_1-2): 0.981,
      (robot-at robot2 tile_0-2): 0.981}
  (left robot2 tile_1-2 tile_0-3):
    success: 0.951
    effects: {(clear tile_0-3): 0.97, (clear tile_1-2): 0.97, (robot-at robot2 tile_1-2): 0.972,
      (robot-at robot2 tile_0-3): 0.972}
  (left robot2 tile_1-2 tile_1-1):
    success: 0.97
    effects: {(clear tile_1-1): 0.97, (clear tile_1-2): 0.97, (robot-at robot2 tile_1-2): 0.985,
      (robot-at robot2 tile_1-1): 0.985}
  (left robot2 tile_1-2 tile_1-2):
    success: 0.97
    effects: {(clear tile_1-2): 0.952, (robot-at robot2 tile_1-2): 0.975}
  (left robot2 tile_1-2 tile_1-3):
    success: 0.91
    effects: {(clear tile_1-3): 0.998, (clear tile_1-2): 0.998, (robot-at robot2 tile_1-2): 0.959,
      (robot-at robot2 tile_1-3): 0.959}
  (left robot2 tile_1-2 tile_2-1):
    success: 0.95
    effects: {(clear tile_2-1): 0.983, (clear tile_1-2): 0.983, (robot-at robot2 tile_1-2): 0.979,
      (robot-at robot2 tile_2-1): 0.979}
  (left robot2 tile_1-2 tile_2-2):
    success: 0.981
    effects: {(clear tile_2-2): 0.956, (clear tile_1-2): 0.956, (robot-at robot2 tile_1-2): 0.999,
      (robot-at robot2 tile_2-2): 0.999}
  (left robot2 tile_1-2 tile_2-3):
    success: 0.947
    effects: {(clear tile_2-3): 0.998, (clear tile_1-2): 0.998, (robot-at robot2 tile_1-2): 0.955,
      (robot-at robot2 tile_2-3): 0.955}
  (left robot2 tile_1-2 tile_3-1):
    success: 0.94
    effects: {(clear tile_3-1): 0.952, (clear tile_1-2): 0.952, (robot-at robot2 tile_1-2): 0.955,
      (robot-at robot2 tile_3-1): 0.955}
  (left robot2 tile_1-2 tile_3-2):
    success: 0.93
    effects: {(clear tile_3-2): 0.954, (clear tile_1-2): 0.954, (robot-at robot2 tile_1-2): 0.96,
      (robot-at robot2 tile_3-2): 0.96}
  (left robot2 tile_1-2 tile_3-3):
    success: 0.948
    effects: {(clear tile_3-3): 0.969, (clear tile_1-2): 0.969, (robot-at robot2 tile_1-2): 0.997,
      (robot-at robot2 tile_3-3): 0.997}
  (left robot2 tile_1-3 tile_0-1):
    success: 0.937
    effects: {(clear tile_0-1): 0.973, (clear tile_1-3): 0.973, (robot-at robot2 tile_1-3): 0.959,
      (robot-at robot2 tile_0-1): 0.959}
  (left robot2 tile_1-3 tile_0-2):
    success: 0.911
    effects: {(clear tile_0-2): 0.982, (clear tile_1-3): 0.982, (robot-at robot2 tile_1-3): 0.97,
      (robot-at robot2 tile_0-2): 0.97}
  (left robot2 tile_1-3 tile_0-3):
    success: 0.973
    effects: {(clear tile_0-3): 0.966, (clear tile_1-3): 0.966, (robot-at robot2 tile_1-3): 0.959,
      (robot-at robot2 tile_0-3): 0.959}
  (left robot2 tile_1-3 tile_1-1):
    success: 0.943
    effects: {(clear tile_1-1): 0.972, (clear tile_1-3): 0.972, (robot-at robot2 tile_1-3): 0.993,
      (robot-at robot2 tile_1-1): 0.993}
  (left robot2 tile_1-3 tile_1-2):
    success: 0.91
    effects: {(clear tile_1-2): 0.974, (clear tile_1-3): 0.974, (robot-at robot2 tile_1-3): 0.993,
      (robot-at robot2 tile_1-2): 0.993}
  (left robot2 tile_1-3 tile_1-3):
    success: 0.983
    effects: {(clear tile_1-3): 0.951, (robot-at robot2 tile_1-3): 0.954}
  (left robot2 tile_1-3 tile_2-1):
    success: 0.985
    effects: {(clear tile_2-1): 0.996, (clear tile_1-3): 0.996, (robot-at robot2 tile_1-3): 0.965,
      (robot-at robot2 tile_2-1): 0.965}
  (left robot2 tile_1-3 tile_2-2):
    success: 0.941
    effects: {(clear tile_2-2): 0.951, (clear tile_1-3): 0.951, (robot-at robot2 tile_1-3): 0.966,
      (robot-at robot2 tile_2-2): 0.966}
  (left robot2 tile_1-3 tile_2-3):
    success: 0.967
    effects: {(clear tile_2-3): 0.966, (clear tile_1-3): 0.966, (robot-at robot2 tile_1-3): 0.978,
      (robot-at robot2 tile_2-3): 0.978}
  (left robot2 tile_1-3 tile_3-1):
    success: 0.919
    effects: {(clear tile_3-1): 0.966, (clear tile_1-3): 0.966, (robot-at robot2 tile_1-3): 0.955,
      (robot-at robot2 tile_3-1): 0.955}
  (left robot2 tile_1-3 tile_3-2):
    success: 0.965
    effects: {(clear tile_3-2): 0.951, (clear tile_1-3): 0.951, (robot-at robot2 tile_1-3): 0.968,
      (robot-at robot2 tile_3-2): 0.968}
  (left robot2 tile_1-3 tile_3-3):
    success: 0.905
    effects: {(clear tile_3-3): 0.997, (clear tile_1-3): 0.997, (robot-at robot2 tile_1-3): 0.953,
      (robot-at robot2 tile_3-3): 0.953}
  (left robot2 tile_2-1 tile_0-1):
    success: 0.96
    effects: {(clear tile_0-1): 0.97, (clear tile_2-1): 0.97, (robot-at robot2 tile_2-1): 0.962,
      (robot-at robot2 tile_0-1): 0.962}
  (left robot2 tile_2-1 tile_0-2):
    success: 0.962
    effects: {(clear tile_0-2): 0.959, (clear tile_2-1): 0.959, (robot-at robot2 tile_2-1): 0.981,
      (robot-at robot2 tile_0-2): 0.981}
  (left robot2 tile_2-1 tile_0-3):
    success: 0.957
    effects: {(clear tile_0-3): 0.965, (clear tile_2-1): 0.965, (robot-at robot2 tile_2-1): 0.965,
      (robot-at robot2 tile_0-3): 0.965}
  (left robot2 tile_2-1 tile_1-1):
    success: 0.94
    effects: {(clear tile_1-1): 0.974, (clear tile_2-1): 0.974, (robot-at robot2 tile_2-1): 0.972,
      (robot-at robot2 tile_1-1): 0.972}
  (left robot2 tile_2-1 tile_1-2):
    success: 0.901
    effects: {(clear tile_1-2): 0.957, (clear tile_2-1): 0.957, (robot-at robot2 tile_2-1): 0.982,
      (robot-at robot2 tile_1-2): 0.982}
  (left robot2 tile_2-1 tile_1-3):
    success: 0.913
    effects: {(clear tile_1-3): 0.961, (clear tile_2-1): 0.961, (robot-at robot2 tile_2-1): 0.982,
      (robot-at robot2 tile_1-3): 0.982}
  (left robot2 tile_2-1 tile_2-1):
    success: 0.964
    effects: {(clear tile_2-1): 0.987, (robot-at robot2 tile_2-1): 0.996}
  (left robot2 tile_2-1 tile_2-2):
    success: 0.915
    effects: {(clear tile_2-2): 0.967, (clear tile_2-1): 0.967, (robot-at robot2 tile_2-1): 0.972,
      (robot-at robot2 tile_2-2): 0.972}
  (left robot2 tile_2-1 tile_2-3):
    success: 0.932
    effects: {(clear tile_2-3): 0.956, (clear tile_2-1): 0.956, (robot-at robot2 tile_2-1): 0.951,
      (robot-at robot2 tile_2-3): 0.951}
  (left robot2 tile_2-1 tile_3-1):
    success: 0.955
    effects: {(clear tile_3-1): 0.966, (clear tile_2-1): 0.966, (robot-at robot2 tile_2-1): 0.991,
      (robot-at robot2 tile_3-1): 0.991}
  (left robot2 tile_2-1 tile_3-2):
    success: 0.927
    effects: {(clear tile_3-2): 0.997, (clear tile_2-1): 0.997, (robot-at robot2 tile_2-1): 0.959,
      (robot-at robot2 tile_3-2): 0.959}
  (left robot2 tile_2-1 tile_3-3):
    success: 0.905
    effects: {(clear tile_3-3): 0.99, (clear tile_2-1): 0.99, (robot-at robot2 tile_2-1): 0.982,
      (robot-at robot2 tile_3-3): 0.982}
  (left robot2 tile_2-2 tile_0-1):
    success: 0.934
    effects: {(clear tile_0-1): 0.963, (clear tile_2-2): 0.963, (robot-at robot2 tile_2-2): 0.984,
      (robot-at robot2 tile_0-1): 0.984}
  (left robot2 tile_2-2 tile_0-2):
    success: 0.943
    effects: {(clear tile_0-2): 0.957, (clear tile_2-2): 0.957, (robot-at robot2 tile_2-2): 0.964,
      (robot-at robot2 tile_0-2): 0.964}
  (left robot2 tile_2-2 tile_0-3):
    success: 0.927
    effects: {(clear tile_0-3): 0.992, (clear tile_2-2): 0.992, (robot-at robot2 tile_2-2): 0.97,
      (robot-at robot2 tile_0-3): 0.97}
  (left robot2 tile_2-2 tile_1-1):
    success: 0.944
    effects: {(clear tile_1-1): 0.999, (clear tile_2-2): 0.999, (robot-at robot2 tile_2-2): 0.986,
      (robot-at robot2 tile_1-1): 0.986}
  (left robot2 tile_2-2 tile_1-2):
    success: 0.915
    effects: {(clear tile_1-2): 0.982, (clear tile_2-2): 0.982, (robot-at robot2 tile_2-2): 0.994,
      (robot-at robot2 tile_1-2): 0.994}
  (left robot2 tile_2-2 tile_1-3):
    success: 0.944
    effects: {(clear tile_1-3): 0.984, (clear tile_2-2): 0.984, (robot-at robot2 tile_2-2): 0.976,
      (robot-at robot2 tile_1-3): 0.976}
  (left robot2 tile_2-2 tile_2-1):
    success: 0.909
    effects: {(clear tile_2-1): 0.967, (clear tile_2-2): 0.967, (robot-at robot2 tile_2-2): 0.974,
      (robot-at robot2 tile_2-1): 0.974}
  (left robot2 tile_2-2 tile_2-2):
    success: 0.974
    effects: {(clear tile_2-2): 0.951, (robot-at robot2 tile_2-2): 0.989}
  (left robot2 tile_2-2 tile_2-3):
    success: 0.906
    effects: {(clear tile_2-3): 0.963, (clear tile_2-2): 0.963, (robot-at robot2 tile_2-2): 0.995,
      (robot-at robot2 tile_2-3): 0.995}
  (left robot2 tile_2-2 tile_3-1):
    success: 0.936
    effects: {(clear tile_3-1): 0.97, (clear tile_2-2): 0.97, (robot-at robot2 tile_2-2): 0.999,
      (robot-at robot2 tile_3-1): 0.999}
  (left robot2 tile_2-2 tile_3-2):
    success: 0.955
    effects: {(clear tile_3-2): 0.983, (clear tile_2-2): 0.983, (robot-at robot2 tile_2-2): 0.998,
      (robot-at robot2 tile_3-2): 0.998}
  (left robot2 tile_2-2 tile_3-3):
    success: 0.977
    effects: {(clear tile_3-3): 0.978, (clear tile_2-2): 0.978, (robot-at robot2 tile_2-2): 0.995,
      (robot-at robot2 tile_3-3): 0.995}
  (left robot2 tile_2-3 tile_0-1):
    success: 0.961
    effects: {(clear tile_0-1): 0.967, (clear tile_2-3): 0.967, (robot-at robot2 tile_2-3): 0.971,
      (robot-at robot2 tile_0-1): 0.971}
  (left robot2 tile_2-3 tile_0-2):
    success: 0.95
    effects: {(clear tile_0-2): 0.975, (clear tile_2-3): 0.975, (robot-at robot2 tile_2-3): 0.976,
      (robot-at robot2 tile_0-2): 0.976}
  (left robot2 tile_2-3 tile_0-3):
    success: 0.919
    effects: {(clear tile_0-3): 0.984, (clear tile_2-3): 0.984, (robot-at robot2 tile_2-3): 0.994,
      (robot-at robot2 tile_0-3): 0.994}
  (left robot2 tile_2-3 tile_1-1):
    success: 0.956
    effects: {(clear tile_1-1): 0.957, (clear tile_2-3): 0.957, (robot-at robot2 tile_2-3): 0.987,
      (robot-at robot2 tile_1-1): 0.987}
  (left robot2 tile_2-3 tile_1-2):
    success: 0.944
    effects: {(clear tile_1-2): 0.965, (clear tile_2-3): 0.965, (robot-at robot2 tile_2-3): 0.97,
      (robot-at robot2 tile_1-2): 0.97}
  (left robot2 tile_2-3 tile_1-3):
    success: 0.914
    effects: {(clear tile_1-3): 0.955, (clear tile_2-3): 0.955, (robot-at robot2 tile_2-3): 0.959,
      (robot-at robot2 tile_1-3): 0.959}
  (left robot2 tile_2-3 tile_2-1):
    success: 0.912
    effects: {(clear tile_2-1): 0.978, (clear tile_2-3): 0.978, (robot-at robot2 tile_2-3): 0.997,
      (robot-at robot2 tile_2-1): 0.997}
  (left robot2 tile_2-3 tile_2-2):
    success: 0.954
    effects: {(clear tile_2-2): 0.989, (clear tile_2-3): 0.989, (robot-at robot2 tile_2-3): 0.992,
      (robot-at robot2 tile_2-2): 0.992}
  (left robot2 tile_2-3 tile_2-3):
    success: 0.987
    effects: {(clear tile_2-3): 0.998, (robot-at robot2 tile_2-3): 0.992}
  (left robot2 tile_2-3 tile_3-1):
    success: 0.952
    effects: {(clear tile_3-1): 0.961, (clear tile_2-3): 0.961, (robot-at robot2 tile_2-3): 0.981,
      (robot-at robot2 tile_3-1): 0.981}
  (left robot2 tile_2-3 tile_3-2):
    success: 0.952
    effects: {(clear tile_3-2): 0.951, (clear tile_2-3): 0.951, (robot-at robot2 tile_2-3): 0.978,
      (robot-at robot2 tile_3-2): 0.978}
  (left robot2 tile_2-3 tile_3-3):
    success: 0.945
    effects: {(clear tile_3-3): 0.954, (clear tile_2-3): 0.954, (robot-at robot2 tile_2-3): 0.979,
      (robot-at robot2 tile_3-3): 0.979}
  (left robot2 tile_3-1 tile_0-1):
    success: 0.968
    effects: {(clear tile_0-1): 0.979, (clear tile_3-1): 0.979, (robot-at robot2 tile_3-1): 0.97,
      (robot-at robot2 tile_0-1): 0.97}
  (left robot2 tile_3-1 tile_0-2):
    success: 0.963
    effects: {(clear tile_0-2): 0.989, (clear tile_3-1): 0.989, (robot-at robot2 tile_3-1): 0.97,
      (robot-at robot2 tile_0-2): 0.97}
  (left robot2 tile_3-1 tile_0-3):
    success: 0.955
    effects: {(clear tile_0-3): 0.99, (clear tile_3-1): 0.99, (robot-at robot2 tile_3-1): 0.997,
      (robot-at robot2 tile_0-3): 0.997}
  (left robot2 tile_3-1 tile_1-1):
    success: 0.903
    effects: {(clear tile_1-1): 0.984, (clear tile_3-1): 0.984, (robot-at robot2 tile_3-1): 0.973,
      (robot-at robot2 tile_1-1): 0.973}
  (left robot2 tile_3-1 tile_1-2):
    success: 0.985
    effects: {(clear tile_1-2): 0.959, (clear tile_3-1): 0.959, (robot-at robot2 tile_3-1): 0.977,
      (robot-at robot2 tile_1-2): 0.977}
  (left robot2 tile_3-1 tile_1-3):
    success: 0.945
    effects: {(clear tile_1-3): 0.991, (clear tile_3-1): 0.991, (robot-at robot2 tile_3-1): 0.959,
      (robot-at robot2 tile_1-3): 0.959}
  (left robot2 tile_3-1 tile_2-1):
    success: 0.985
    effects: {(clear tile_2-1): 0.959, (clear tile_3-1): 0.959, (robot-at robot2 tile_3-1): 0.989,
      (robot-at robot2 tile_2-1): 0.989}
  (left robot2 tile_3-1 tile_2-2):
    success: 0.918
    effects: {(clear tile_2-2): 0.954, (clear tile_3-1): 0.954, (robot-at robot2 tile_3-1): 0.981,
      (robot-at robot2 tile_2-2): 0.981}
  (left robot2 tile_3-1 tile_2-3):
    success: 0.918
    effects: {(clear tile_2-3): 0.992, (clear tile_3-1): 0.992, (robot-at robot2 tile_3-1): 0.968,
      (robot-at robot2 tile_2-3): 0.968}
  (left robot2 tile_3-1 tile_3-1):
    success: 0.983
    effects: {(clear tile_3-1): 0.991, (robot-at robot2 tile_3-1): 0.956}
  (left robot2 tile_3-1 tile_3-2):
    success: 0.974
    effects: {(clear tile_3-2): 0.972, (clear tile_3-1): 0.972, (robot-at robot2 tile_3-1): 0.996,
      (robot-at robot2 tile_3-2): 0.996}
  (left robot2 tile_3-1 tile_3-3):
    success: 0.904
    effects: {(clear tile_3-3): 0.995, (clear tile_3-1): 0.995, (robot-at robot2 tile_3-1): 0.994,
      (robot-at robot2 tile_3-3): 0.994}
  (left robot2 tile_3-2 tile_0-1):
    success: 0.904
    effects: {(clear tile_0-1): 0.983, (clear tile_3-2): 0.983, (robot-at robot2 tile_3-2): 0.973,
      (robot-at robot2 tile_0-1): 0.973}
  (left robot2 tile_3-2 tile_0-2):
    success: 0.95
    effects: {(clear tile_0-2): 0.979, (clear tile_3-2): 0.979, (robot-at robot2 tile_3-2): 0.959,
      (robot-at robot2 tile_0-2): 0.959}
  (left robot2 tile_3-2 tile_0-3):
    success: 0.96
    effects: {(clear tile_0-3): 0.975, (clear tile_3-2): 0.975, (robot-at robot2 tile_3-2): 0.971,
      (robot-at robot2 tile_0-3): 0.971}
  (left robot2 tile_3-2 tile_1-1):
    success: 0.956
    effects: {(clear tile_1-1): 0.954, (clear tile_3-2): 0.954, (robot-at robot2 tile_3-2): 0.952,
      (robot-at robot2 tile_1-1): 0.952}
  (left robot2 tile_3-2 tile_1-2):
    success: 0.99
    effects: {(clear tile_1-2): 0.988, (clear tile_3-2): 0.988, (robot-at robot2 tile_3-2): 0.96,
      (robot-at robot2 tile_1-2): 0.96}
  (left robot2 tile_3-2 tile_1-3):
    success: 0.978
    effects: {(clear tile_1-3): 0.983, (clear tile_3-2): 0.983, (robot-at robot2 tile_3-2): 0.959,
      (robot-at robot2 tile_1-3): 0.959}
  (left robot2 tile_3-2 tile_2-1):
    success: 0.966
    effects: {(clear tile_2-1): 0.988, (clear tile_3-2): 0.988, (robot-at robot2 tile_3-2): 0.965,
      (robot-at robot2 tile_2-1): 0.965}
  (left robot2 tile_3-2 tile_2-2):
    success: 0.925
    effects: {(clear tile_2-2): 0.965, (clear tile_3-2): 0.965, (robot-at robot2 tile_3-2): 0.988,
      (robot-at robot2 tile_2-2): 0.988}
  (left robot2 tile_3-2 tile_2-3):
    success: 0.928
    effects: {(clear tile_2-3): 0.978, (clear tile_3-2): 0.978, (robot-at robot2 tile_3-2): 0.955,
      (robot-at robot2 tile_2-3): 0.955}
  (left robot2 tile_3-2 tile_3-1):
    success: 0.901
    effects: {(clear tile_3-1): 0.991, (clear tile_3-2): 0.991, (robot-at robot2 tile_3-2): 0.999,
      (robot-at robot2 tile_3-1): 0.999}
  (left robot2 tile_3-2 tile_3-2):
    success: 0.907
    effects: {(clear tile_3-2): 0.966, (robot-at robot2 tile_3-2): 0.98}
  (left robot2 tile_3-2 tile_3-3):
    success: 0.916
    effects: {(clear tile_3-3): 0.987, (clear tile_3-2): 0.987, (robot-at robot2 tile_3-2): 0.955,
      (robot-at robot2 tile_3-3): 0.955}
  (left robot2 tile_3-3 tile_0-1):
    success: 0.968
    effects: {(clear tile_0-1): 0.984, (clear tile_3-3): 0.984}
  (left robot2 tile_3-3 tile_0-2):
    success: 0.949
    effects: {(clear tile_0-2): 0.958, (clear tile_3-3): 0.958, (robot-at robot2 tile_3-3): 0.962,
      (robot-at robot2 tile_0-2): 0.962}
  (left robot2 tile_3-3 tile_0-3):
    success: 0.973
    effects: {(clear tile_0-3): 0.999, (clear tile_3-3): 0.999, (robot-at robot2 tile_3-3): 0.989,
      (robot-at robot2 tile_0-3): 0.989}
  (left robot2 tile_3-3 tile_1-1):
    success: 0.973
    effects: {(clear tile_1-1): 0.951, (clear tile_3-3): 0.951, (robot-at robot2 tile_3-3): 0.991,
      (robot-at robot2 tile_1-1): 0.991}
  (left robot2 tile_3-3 tile_1-2):
    success: 0.905
    effects: {(clear tile_1-2): 0.985, (clear tile_3-3): 0.985, (robot-at robot2 tile_3-3): 0.97,
      (robot-at robot2 tile_1-2): 0.97}
  (left robot2 tile_3-3 tile_1-3):
    success: 0.944
    effects: {(clear tile_1-3): 0.989, (clear tile_3-3): 0.989, (robot-at robot2 tile_3-3): 0.972,
      (robot-at robot2 tile_1-3): 0.972}
  (left robot2 tile_3-3 tile_2-1):
    success: 0.904
    effects: {(clear tile_2-1): 0.967, (clear tile_3-3): 0.967, (robot-at robot2 tile_3-3): 0.986,
      (robot-at robot2 tile_2-1): 0.986}
  (left robot2 tile_3-3 tile_2-2):
    success: 0.92
    effects: {(clear tile_2-2): 0.997, (clear tile_3-3): 0.997, (robot-at robot2 tile_3-3): 0.975,
      (robot-at robot2 tile_2-2): 0.975}
  (left robot2 tile_3-3 tile_2-3):
    success: 0.976
    effects: {(clear tile_2-3): 0.991, (clear tile_3-3): 0.991, (robot-at robot2 tile_3-3): 0.965,
      (robot-at robot2 tile_2-3): 0.965}
  (left robot2 tile_3-3 tile_3-1):
    success: 0.932
    effects: {(clear tile_3-1): 0.964, (clear tile_3-3): 0.964}
  (left robot2 tile_3-3 tile_3-2):
    success: 0.909
    effects: {(clear tile_3-2): 0.989, (clear tile_3-3): 0.989, (robot-at robot2 tile_3-3): 0.986,
      (robot-at robot2 tile_3-2): 0.986}
  (left robot2 tile_3-3 tile_3-3):
    success: 0.926
    effects: {(clear tile_3-3): 0.992, (robot-at robot2 tile_3-3): 0.998}
  (paint-down robot1 tile_0-1 tile_0-1 black):
    success: 0.942
    effects: {(clear tile_0-1): 0.973, (painted tile_0-1 black): 0.983}
  (paint-down robot1 tile_0-1 tile_0-1 white):
    success: 0.942
    effects: {(clear tile_0-1): 0.969, (painted tile_0-1 white): 0.983}
  (paint-down robot1 tile_0-1 tile_0-2 black):
    success: 0.946
    effects: {(clear tile_0-1): 0.969, (painted tile_0-1 black): 0.992}
  (paint-down robot1 tile_0-1 tile_0-2 white):
    success: 0.904
    effects: {(painted tile_0-1 white): 0.985}
  (paint-down robot1 tile_0-1 tile_0-3 black):
    success: 0.943
    effects: {(clear tile_0-1): 0.969, (painted tile_0-1 black): 0.968}
  (paint-down robot1 tile_0-1 tile_0-3 white):
    success: 0.988
    effects: {(clear tile_0-1): 0.959, (painted tile_0-1 white): 0.988}
  (paint-down robot1 tile_0-1 tile_1-1 black):
    success: 0.945
    effects: {(clear tile_0-1): 0.953, (painted tile_0-1 black): 0.987}
  (paint-down robot1 tile_0-1 tile_1-1 white):
    success: 0.907
    effects: {(clear tile_0-1): 0.984, (painted tile_0-1 white): 0.993}
  (paint-down robot1 tile_0-1 tile_1-2 black):
    success: 0.94
    effects: {(clear tile_0-1): 0.961, (painted tile_0-1 black): 0.974}
  (paint-down robot1 tile_0-1 tile_1-2 white):
    success: 0.967
    effects: {(clear tile_0-1): 0.958, (painted tile_0-1 white): 0.968}
  (paint-down robot1 tile_0-1 tile_1-3 black):
    success: 0.959
    effects: {(clear tile_0-1): 0.987, (painted tile_0-1 black): 0.986}
  (paint-down robot1 tile_0-1 tile_1-3 white):
    success: 0.963
    effects: {(painted tile_0-1 white): 0.988}
  (paint-down robot1 tile_0-1 tile_2-1 black):
    success: 0.966
    effects: {(clear tile_0-1): 0.994, (painted tile_0-1 black): 0.988}
  (paint-down robot1 tile_0-1 tile_2-1 white):
    success: 0.954
    effects: {(clear tile_0-1): 0.952, (painted tile_0-1 white): 0.983}
  (paint-down robot1 tile_0-1 tile_2-2 black):
    success: 0.915
    effects: {(clear tile_0-1): 0.977, (painted tile_0-1 black): 0.96}
  (paint-down robot1 tile_0-1 tile_2-2 white):
    success: 0.928
    effects: {(clear tile_0-1): 0.986, (painted tile_0-1 white): 0.979}
  (paint-down robot1 tile_0-1 tile_2-3 black):
    success: 0.963
    effects: {(clear tile_0-1): 0.991, (painted tile_0-1 black): 0.97}
  (paint-down robot1 tile_0-1 tile_2-3 white):
    success: 0.988
    effects: {(clear tile_0-1): 0.96, (painted tile_0-1 white): 0.966}
  (paint-down robot1 tile_0-1 tile_3-1 black):
    success: 0.961
    effects: {(clear tile_0-1): 0.955, (painted tile_0-1 black): 0.962}
  (paint-down robot1 tile_0-1 tile_3-1 white):
    success: 0.936
    effects: {(clear tile_0-1): 0.997, (painted tile_0-1 white): 0.978}
  (paint-down robot1 tile_0-1 tile_3-2 black):
    success: 0.936
    effects: {(clear tile_0-1): 0.961, (painted tile_0-1 black): 0.973}
  (paint-down robot1 tile_0-1 tile_3-2 white):
    success: 0.911
    effects: {(clear tile_0-1): 0.956, (painted tile_0-1 white): 0.95}
  (paint-down robot1 tile_0-1 tile_3-3 black):
    success: 0.98
    effects: {(clear tile_0-1): 0.968, (painted tile_0-1 black): 0.951}
  (paint-down robot1 tile_0-1 tile_3-3 white):
    success: 0.97
    effects: {(clear tile_0-1): 0.98, (painted tile_0-1 white): 0.956}
  (paint-down robot1 tile_0-2 tile_0-1 black):
    success: 0.926
    effects: {(clear tile_0-2): 0.979, (painted tile_0-2 black): 0.992}
  (paint-down robot1 tile_0-2 tile_0-1 white):
    success: 0.976
    effects: {(clear tile_0-2): 0.984, (painted tile_0-2 white): 0.997}
  (paint-down robot1 tile_0-2 tile_0-2 black):
    success: 0.907
    effects: {(clear tile_0-2): 0.954, (painted tile_0-2 black): 0.974}
  (paint-down robot1 tile_0-2 tile_0-2 white):
    success: 0.931
    effects: {(clear tile_0-2): 0.969, (painted tile_0-2 white): 0.982}
  (paint-down robot1 tile_0-2 tile_0-3 black):
    success: 0.959
    effects: {(clear tile_0-2): 0.992, (painted tile_0-2 black): 0.984}
  (paint-down robot1 tile_0-2 tile_0-3 white):
    success: 0.974
    effects: {(clear tile_0-2): 0.957, (painted tile_0-2 white): 0.95}
  (paint-down robot1 tile_0-2 tile_1-1 black):
    success: 0.928
    effects: {(clear tile_0-2): 0.989, (painted tile_0-2 black): 0.963}
  (paint-down robot1 tile_0-2 tile_1-1 white):
    success: 0.926
    effects: {(clear tile_0-2): 0.965, (painted tile_0-2 white): 0.966}
  (paint-down robot1 tile_0-2 tile_1-2 black):
    success: 0.905
    effects: {(clear tile_0-2): 0.951, (painted tile_0-2 black): 0.971}
  (paint-down robot1 tile_0-2 tile_1-2 white):
    success: 0.922
    effects: {(clear tile_0-2): 0.965, (painted tile_0-2 white): 0.998}
  (paint-down robot1 tile_0-2 tile_1-3 black):
    success: 0.936
    effects: {(clear tile_0-2): 0.964, (painted tile_0-2 black): 0.958}
  (paint-down robot1 tile_0-2 tile_1-3 white):
    success: 0.918
    effects: {(clear tile_0-2): 0.98, (painted tile_0-2 white): 0.98}
  (paint-down robot1 tile_0-2 tile_2-1 black):
    success: 0.978
    effects: {(clear tile_0-2): 0.958, (painted tile_0-2 black): 0.991}
  (paint-down robot1 tile_0-2 tile_2-1 white):
    success: 0.942
    effects: {(clear tile_0-2): 0.994, (painted tile_0-2 white): 0.962}
  (paint-down robot1 tile_0-2 tile_2-2 black):
    success: 0.942
    effects: {(clear tile_0-2): 0.958, (painted tile_0-2 black): 0.958}
  (paint-down robot1 tile_0-2 tile_2-2 white):
    success: 0.962
    effects: {(clear tile_0-2): 0.973, (painted tile_0-2 white): 0.997}
  (paint-down robot1 tile_0-2 tile_2-3 black):
    success: 0.916
    effects: {(clear tile_0-2): 0.998, (painted tile_0-2 black): 0.982}
  (paint-down robot1 tile_0-2 tile_2-3 white):
    success: 0.935
    effects: {(clear tile_0-2): 0.977, (painted tile_0-2 white): 0.973}
  (paint-down robot1 tile_0-2 tile_3-1 black):
    success: 0.981
    effects: {(clear tile_0-2): 0.973, (painted tile_0-2 black): 0.962}
  (paint-down robot1 tile_0-2 tile_3-1 white):
    success: 0.959
    effects: {(clear tile_0-2): 0.978, (painted tile_0-2 white): 0.97}
  (paint-down robot1 tile_0-2 tile_3-2 black):
    success: 0.919
    effects: {(clear tile_0-2): 0.981, (painted tile_0-2 black): 0.984}
  (paint-down robot1 tile_0-2 tile_3-2 white):
    success: 0.976
    effects: {(clear tile_0-2): 0.998, (painted tile_0-2 white): 0.968}
  (paint-down robot1 tile_0-2 tile_3-3 black):
    success: 0.986
    effects: {(clear tile_0-2): 0.989, (painted tile_0-2 black): 0.956}
  (paint-down robot1 tile_0-2 tile_3-3 white):
    success: 0.983
    effects: {(clear tile_0-2): 0.963, (painted tile_0-2 white): 0.957}
  (paint-down robot1 tile_0-3 tile_0-1 black):
    success: 0.914
    effects: {(clear tile_0-3): 0.977, (painted tile_0-3 black): 0.958}
  (paint-down robot1 tile_0-3 tile_0-1 white):
    success: 0.908
    effects: {(clear tile_0-3): 0.953, (painted tile_0-3 white): 0.98}
  (paint-down robot1 tile_0-3 tile_0-2 black):
    success: 0.904
    effects: {(clear tile_0-3): 0.96, (painted tile_0-3 black): 0.959}
  (paint-down robot1 tile_0-3 tile_0-2 white):
    success: 0.925
    effects: {(clear tile_0-3): 0.973, (painted tile_0-3 white): 0.97}
  (paint-down robot1 tile_0-3 tile_0-3 black):
    success: 0.966
    effects: {(clear tile_0-3): 0.952, (painted tile_0-3 black): 0.981}
  (paint-down robot1 tile_0-3 tile_0-3 white):
    success: 0.903
    effects: {(clear tile_0-3): 0.956, (painted tile_0-3 white): 0.987}
  (paint-down robot1 tile_0-3 tile_1-1 black):
    success: 0.963
    effects: {(clear tile_0-3): 0.961, (painted tile_0-3 black): 0.983}
  (paint-down robot1 tile_0-3 tile_1-1 white):
    success: 0.944
    effects: {(clear tile_0-3): 0.953, (painted tile_0-3 white): 0.985}
  (paint-down robot1 tile_0-3 tile_1-2 black):
    success: 0.913
    effects: {(clear tile_0-3): 0.973, (painted tile_0-3 black): 0.97}
  (paint-down robot1 tile_0-3 tile_1-2 white):
    success: 0.932
    effects: {(clear tile_0-3): 0.962, (painted tile_0-3 white): 0.972}
  (paint-down robot1 tile_0-3 tile_1-3 black):
    success: 0.963
    effects: {(clear tile_0-3): 0.991, (painted tile_0-3 black): 0.987}
  (paint-down robot1 tile_0-3 tile_1-3 white):
    success: 0.952
    effects: {(clear tile_0-3): 0.981, (painted tile_0-3 white): 0.951}
  (paint-down robot1 tile_0-3 tile_2-1 black):
    success: 0.988
    effects: {(clear tile_0-3): 0.994, (painted tile_0-3 black): 0.966}
  (paint-down robot1 tile_0-3 tile_2-1 white):
    success: 0.97
    effects: {(clear tile_0-3): 0.951, (painted tile_0-3 white): 0.968}
  (paint-down robot1 tile_0-3 tile_2-2 black):
    success: 0.923
    effects: {(clear tile_0-3): 0.957, (painted tile_0-3 black): 0.991}
  (paint-down robot1 tile_0-3 tile_2-2 white):
    success: 0.955
    effects: {(clear tile_0-3): 0.952, (painted tile_0-3 white): 0.969}
  (paint-down robot1 tile_0-3 tile_2-3 black):
    success: 0.971
    effects: {(clear tile_0-3): 0.961, (painted tile_0-3 black): 0.997}
  (paint-down robot1 tile_0-3 tile_2-3 white):
    success: 0.921
    effects: {(clear tile_0-3): 0.981, (painted tile_0-3 white): 0.973}
  (paint-down robot1 tile_0-3 tile_3-1 black):
    success: 0.972
    effects: {(clear tile_0-3): 0.986, (painted tile_0-3 black): 0.989}
  (paint-down robot1 tile_0-3 tile_3-1 white):
    success: 0.951
    effects: {(clear tile_0-3): 0.992, (painted tile_0-3 white): 0.994}
  (paint-down robot1 tile_0-3 tile_3-2 black):
    success: 0.976
    effects: {(clear tile_0-3): 0.992, (painted tile_0-3 black): 0.979}
  (paint-down robot1 tile_0-3 tile_3-2 white):
    success: 0.907
    effects: {(clear tile_0-3): 0.999, (painted tile_0-3 white): 0.979}
  (paint-down robot1 tile_0-3 tile_3-3 black):
    success: 0.974
    effects: {(clear tile_0-3): 0.997, (painted tile_0-3 black): 0.993}
  (paint-down robot1 tile_0-3 tile_3-3 white):
    success: 0.985
    effects: {(clear tile_0-3): 0.959, (painted tile_0-3 white): 0.956}
  (paint-down robot1 tile_1-1 tile_0-1 black):
    success: 0.973
    effects: {(clear tile_1-1): 0.993, (painted tile_1-1 black): 0.958}
  (paint-down robot1 tile_1-1 tile_0-1 white):
    success: 0.943
    effects: {(clear tile_1-1): 0.965, (painted tile_1-1 white): 0.958}
  (paint-down robot1 tile_1-1 tile_0-2 black):
    success: 0.956
    effects: {(clear tile_1-1): 0.984, (painted tile_1-1 black): 0.976}
  (paint-down robot1 tile_1-1 tile_0-2 white):
    success: 0.92
    effects: {(clear tile_1-1): 0.994, (painted tile_1-1 white): 0.969}
  (paint-down robot1 tile_1-1 tile_0-3 black):
    success: 0.921
    effects: {(clear tile_1-1): 0.972, (painted tile_1-1 black): 0.95}
  (paint-down robot1 tile_1-1 tile_0-3 white):
    success: 0.973
    effects: {(clear tile_1-1): 0.958, (painted tile_1-1 white): 0.981}
  (paint-down robot1 tile_1-1 tile_1-1 black):
    success: 0.97
    effects: {(clear tile_1-1): 0.992, (painted tile_1-1 black): 0.966}
  (paint-down robot1 tile_1-1 tile_1-1 white):
    success: 0.953
    effects: {(clear tile_1-1): 0.988, (painted tile_1-1 white): 0.968}
  (paint-down robot1 tile_1-1 tile_1-2 black):
    success: 0.974
    effects: {(clear tile_1-1): 0.956, (painted tile_1-1 black): 0.974}
  (paint-down robot1 tile_1-1 tile_1-2 white):
    success: 0.97
    effects: {(clear tile_1-1): 0.974, (painted tile_1-1 white): 0.988}
  (paint-down robot1 tile_1-1 tile_1-3 black):
    success: 0.962
    effects: {(clear tile_1-1): 0.979, (painted tile_1-1 black): 0.971}
  (paint-down robot1 tile_1-1 tile_1-3 white):
    success: 0.985
    effects: {(clear tile_1-1): 0.976, (painted tile_1-1 white): 0.993}
  (paint-down robot1 tile_1-1 tile_2-1 black):
    success: 0.922
    effects: {(clear tile_1-1): 0.963, (painted tile_1-1 black): 0.993}
  (paint-down robot1 tile_1-1 tile_2-1 white):
    success: 0.937
    effects: {(clear tile_1-1): 0.99, (painted tile_1-1 white): 0.974}
  (paint-down robot1 tile_1-1 tile_2-2 black):
    success: 0.936
    effects: {(clear tile_1-1): 0.97, (painted tile_1-1 black): 0.952}
  (paint-down robot1 tile_1-1 tile_2-2 white):
    success: 0.901
    effects: {(clear tile_1-1): 0.997, (painted tile_1-1 white): 0.994}
  (paint-down robot1 tile_1-1 tile_2-3 black):
    success: 0.959
    effects: {(clear tile_1-1): 0.973, (painted tile_1-1 black): 0.978}
  (paint-down robot1 tile_1-1 tile_2-3 white):
    success: 0.905
    effects: {(clear tile_1-1): 0.96, (painted tile_1-1 white): 0.969}
  (paint-down robot1 tile_1-1 tile_3-1 black):
    success: 0.955
    effects: {(clear tile_1-1): 0.994, (painted tile_1-1 black): 0.96}
  (paint-down robot1 tile_1-1 tile_3-1 white):
    success: 0.972
    effects: {(clear tile_1-1): 0.952, (painted tile_1-1 white): 0.982}
  (paint-down robot1 tile_1-1 tile_3-2 black):
    success: 0.951
    effects: {(clear tile_1-1): 0.975, (painted tile_1-1 black): 0.952}
  (paint-down robot1 tile_1-1 tile_3-2 white):
    success: 0.932
    effects: {(clear tile_1-1): 0.993, (painted tile_1-1 white): 0.958}
  (paint-down robot1 tile_1-1 tile_3-3 black):
    success: 0.919
    effects: {(clear tile_1-1): 0.986, (painted tile_1-1 black): 0.999}
  (paint-down robot1 tile_1-1 tile_3-3 white):
    success: 0.938
    effects: {(clear tile_1-1): 0.971, (painted tile_1-1 white): 0.964}
  (paint-down robot1 tile_1-2 tile_0-1 black):
    success: 0.905
    effects: {(clear tile_1-2): 0.99, (painted tile_1-2 black): 0.985}
  (paint-down robot1 tile_1-2 tile_0-1 white):
    success: 0.946
    effects: {(clear tile_1-2): 0.983, (painted tile_1-2 white): 0.99}
  (paint-down robot1 tile_1-2 tile_0-2 black):
    success: 0.976
    effects: {(clear tile_1-2): 0.991, (painted tile_1-2 black): 0.99}
  (paint-down robot1 tile_1-2 tile_0-2 white):
    success: 0.9
    effects: {(clear tile_1-2): 0.982, (painted tile_1-2 white): 0.963}
  (paint-down robot1 tile_1-2 tile_0-3 black):
    success: 0.93
    effects: {(clear tile_1-2): 0.969, (painted tile_1-2 black): 0.959}
  (paint-down robot1 tile_1-2 tile_0-3 white):
    success: 0.936
    effects: {(clear tile_1-2): 0.982, (painted tile_1-2 white): 0.961}
  (paint-down robot1 tile_1-2 tile_1-1 black):
    success: 0.99
    effects: {(clear tile_1-2): 0.956, (painted tile_1-2 black): 0.98}
  (paint-down robot1 tile_1-2 tile_1-1 white):
    success: 0.908
    effects: {(clear tile_1-2): 0.958, (painted tile_1-2 white): 0.997}
  (paint-down robot1 tile_1-2 tile_1-2 black):
    success: 0.932
    effects: {(clear tile_1-2): 0.996, (painted tile_1-2 black): 0.996}
  (paint-down robot1 tile_1-2 tile_1-2 white):
    success: 0.98
    effects: {(clear tile_1-2): 0.96, (painted tile_1-2 white): 0.96}
  (paint-down robot1 tile_1-2 tile_1-3 black):
    success: 0.959
    effects: {(clear tile_1-2): 0.997, (painted tile_1-2 black): 0.975}
  (paint-down robot1 tile_1-2 tile_1-3 white):
    success: 0.971
    effects: {(clear tile_1-2): 0.97, (painted tile_1-2 white): 0.962}
  (paint-down robot1 tile_1-2 tile_2-1 black):
    success: 0.907
    effects: {(clear tile_1-2): 0.967, (painted tile_1-2 black): 0.968}
  (paint-down robot1 tile_1-2 tile_2-1 white):
    success: 0.908
    effects: {(clear tile_1-2): 0.965, (painted tile_1-2 white): 0.963}
  (paint-down robot1 tile_1-2 tile_2-2 black):
    success: 0.941
    effects: {(clear tile_1-2): 0.96, (painted tile_1-2 black): 0.984}
  (paint-down robot1 tile_1-2 tile_2-2 white):
    success: 0.923
    effects: {(clear tile_1-2): 0.992, (painted tile_1-2 white): 0.959}
  (paint-down robot1 tile_1-2 tile_2-3 black):
    success: 0.914
    effects: {(clear tile_1-2): 0.96, (painted tile_1-2 black): 0.969}
  (paint-down robot1 tile_1-2 tile_2-3 white):
    success: 0.96
    effects: {(clear tile_1-2): 0.968, (painted tile_1-2 white): 0.969}
  (paint-down robot1 tile_1-2 tile_3-1 black):
    success: 0.955
    effects: {(clear tile_1-2): 0.96, (painted tile_1-2 black): 0.953}
  (paint-down robot1 tile_1-2 tile_3-1 white):
    success: 0.937
    effects: {(clear tile_1-2): 0.981, (painted tile_1-2 white): 0.953}
  (paint-down robot1 tile_1-2 tile_3-2 black):
    success: 0.935
    effects: {(clear tile_1-2): 0.979, (painted tile_1-2 black): 0.982}
  (paint-down robot1 tile_1-2 tile_3-2 white):
    success: 0.928
    effects: {(clear tile_1-2): 0.979, (painted tile_1-2 white): 0.954}
  (paint-down robot1 tile_1-2 tile_3-3 black):
    success: 0.951
    effects: {(clear tile_1-2): 0.998, (painted tile_1-2 black): 0.987}
  (paint-down robot1 tile_1-2 tile_3-3 white):
    success: 0.906
    effects: {(clear tile_1-2): 0.968, (painted tile_1-2 white): 0.961}
  (paint-down robot1 tile_1-3 tile_0-1 black):
    success: 0.963
    effects: {(clear tile_1-3): 0.983, (painted tile_1-3 black): 0.972}
  (paint-down robot1 tile_1-3 tile_0-1 white):
    success: 0.951
    effects: {(clear tile_1-3): 0.987, (painted tile_1-3 white): 0.953}
  (paint-down robot1 tile_1-3 tile_0-2 black):
    success: 0.935
    effects: {(clear tile_1-3): 0.965, (painted tile_1-3 black): 0.975}
  (paint-down robot1 tile_1-3 tile_0-2 white):
    success: 0.912
    effects: {(clear tile_1-3): 0.963, (painted tile_1-3 white): 0.984}
  (paint-down robot1 tile_1-3 tile_0-3 black):
    success: 0.901
    effects: {(clear tile_1-3): 0.968, (painted tile_1-3 black): 0.967}
  (paint-down robot1 tile_1-3 tile_0-3 white):
    success: 0.973
    effects: {(clear tile_1-3): 0.973, (painted tile_1-3 white): 0.954}
  (paint-down robot1 tile_1-3 tile_1-1 black):
    success: 0.978
    effects: {(clear tile_1-3): 0.995, (painted tile_1-3 black): 0.995}
  (paint-down robot1 tile_1-3 tile_1-1 white):
    success: 0.946
    effects: {(clear tile_1-3): 0.955, (painted tile_1-3 white): 0.984}
  (paint-down robot1 tile_1-3 tile_1-2 black):
    success: 0.959
    effects: {(clear tile_1-3): 0.993, (painted tile_1-3 black): 0.978}
  (paint-down robot1 tile_1-3 tile_1-2 white):
    success: 0.965
    effects: {(clear tile_1-3): 0.964, (painted tile_1-3 white): 0.987}
  (paint-down robot1 tile_1-3 tile_1-3 black):
    success: 0.907
    effects: {(clear tile_1-3): 0.999, (painted tile_1-3 black): 0.975}
  (paint-down robot1 tile_1-3 tile_1-3 white):
    success: 0.971
    effects: {(clear tile_1-3): 0.983, (painted tile_1-3 white): 0.964}
  (paint-down robot1 tile_1-3 tile_2-1 black):
    success: 0.983
    effects: {(clear tile_1-3): 0.97, (painted tile_1-3 black): 0.965}
  (paint-down robot1 tile_1-3 tile_2-1 white):
    success: 0.928
    effects: {(clear tile_1-3): 0.967, (painted tile_1-3 white): 0.986}
  (paint-down robot1 tile_1-3 tile_2-2 black):
    success: 0.973
    effects: {(clear tile_1-3): 0.994, (painted tile_1-3 black): 0.957}
  (paint-down robot1 tile_1-3 tile_2-2 white):
    success: 0.955
    effects: {(clear tile_1-3): 0.965, (painted tile_1-3 white): 0.971}
  (paint-down robot1 tile_1-3 tile_2-3 black):
    success: 0.942
    effects: {(clear tile_1-3): 0.983, (painted tile_1-3 black): 0.997}
  (paint-down robot1 tile_1-3 tile_2-3 white):
    success: 0.942
    effects: {(clear tile_1-3): 0.967, (painted tile_1-3 white): 0.967}
  (paint-down robot1 tile_1-3 tile_3-1 black):
    success: 0.922
    effects: {(clear tile_1-3): 0.984, (painted tile_1-3 black): 0.959}
  (paint-down robot1 tile_1-3 tile_3-1 white):
    success: 0.953
    effects: {(clear tile_1-3): 0.962, (painted tile_1-3 white): 0.986}
  (paint-down robot1 tile_1-3 tile_3-2 black):
    success: 0.927
    effects: {(clear tile_1-3): 0.969, (painted tile_1-3 black): 0.96}
  (paint-down robot1 tile_1-3 tile_3-2 white):
    success: 0.915
    effects: {(clear tile_1-3): 0.98, (painted tile_1-3 white): 0.989}
  (paint-down robot1 tile_1-3 tile_3-3 black):
    success: 0.99
    effects: {(clear tile_1-3): 0.952, (painted tile_1-3 black): 0.964}
  (paint-down robot1 tile_1-3 tile_3-3 white):
    success: 0.954
    effects: {(clear tile_1-3): 0.965, (painted tile_1-3 white): 0.958}
  (paint-down robot1 tile_2-1 tile_0-1 black):
    success: 0.956
    effects: {(clear tile_2-1): 0.976, (painted tile_2-1 black): 0.995}
  (paint-down robot1 tile_2-1 tile_0-1 white):
    success: 0.952
    effects: {(clear tile_2-1): 0.975, (painted tile_2-1 white): 0.99}
  (paint-down robot1 tile_2-1 tile_0-2 black):
    success: 0.9
    effects: {(clear tile_2-1): 0.966, (painted tile_2-1 black): 0.989}
  (paint-down robot1 tile_2-1 tile_0-2 white):
    success: 0.933
    effects: {(clear tile_2-1): 0.979, (painted tile_2-1 white): 0.98}
  (paint-down robot1 tile_2-1 tile_0-3 black):
    success: 0.935
    effects: {(clear tile_2-1): 0.997, (painted tile_2-1 black): 0.994}
  (paint-down robot1 tile_2-1 tile_0-3 white):
    success: 0.961
    effects: {(clear tile_2-1): 0.969}
  (paint-down robot1 tile_2-1 tile_1-1 black):
    success: 0.907
    effects: {(clear tile_2-1): 0.96, (painted tile_2-1 black): 0.955}
  (paint-down robot1 tile_2-1 tile_1-1 white):
    success: 0.923
    effects: {(clear tile_2-1): 0.991, (painted tile_2-1 white): 0.96}
  (paint-down robot1 tile_2-1 tile_1-2 black):
    success: 0.987
    effects: {(clear tile_2-1): 0.952, (painted tile_2-1 black): 0.995}
  (paint-down robot1 tile_2-1 tile_1-2 white):
    success: 0.962
    effects: {(clear tile_2-1): 0.965, (painted tile_2-1 white): 0.964}
  (paint-down robot1 tile_2-1 tile_1-3 black):
    success: 0.965
    effects: {(clear tile_2-1): 0.966, (painted tile_2-1 black): 0.999}
  (paint-down robot1 tile_2-1 tile_1-3 white):
    success: 0.904
    effects: {(clear tile_2-1): 0.957, (painted tile_2-1 white): 0.97}
  (paint-down robot1 tile_2-1 tile_2-1 black):
    success: 0.967
    effects: {(clear tile_2-1): 0.998, (painted tile_2-1 black): 0.973}
  (paint-down robot1 tile_2-1 tile_2-1 white):
    success: 0.989
    effects: {(clear tile_2-1): 0.982, (painted tile_2-1 white): 0.961}
  (paint-down robot1 tile_2-1 tile_2-2 black):
    success: 0.978
    effects: {(clear tile_2-1): 0.967, (painted tile_2-1 black): 0.993}
  (paint-down robot1 tile_2-1 tile_2-2 white):
    success: 0.958
    effects: {(clear tile_2-1): 0.957, (painted tile_2-1 white): 0.971}
  (paint-down robot1 tile_2-1 tile_2-3 black):
    success: 0.974
    effects: {(clear tile_2-1): 0.98, (painted tile_2-1 black): 0.954}
  (paint-down robot1 tile_2-1 tile_2-3 white):
    success: 0.976
    effects: {(clear tile_2-1): 0.989, (painted tile_2-1 white): 0.973}
  (paint-down robot1 tile_2-1 tile_3-1 black):
    success: 0.922
    effects: {(clear tile_2-1): 0.967, (painted tile_2-1 black): 0.97}
  (paint-down robot1 tile_2-1 tile_3-1 white):
    success: 0.9
    effects: {(clear tile_2-1): 0.976, (painted tile_2-1 white): 0.979}
  (paint-down robot1 tile_2-1 tile_3-2 black):
    success: 0.988
    effects: {(clear tile_2-1): 0.972, (painted tile_2-1 black): 0.982}
  (paint-down robot1 tile_2-1 tile_3-2 white):
    success: 0.912
    effects: {(clear tile_2-1): 0.998, (painted tile_2-1 white): 0.963}
  (paint-down robot1 tile_2-1 tile_3-3 black):
    success: 0.946
    effects: {(clear tile_2-1): 0.975, (painted tile_2-1 black): 0.977}
  (paint-down robot1 tile_2-1 tile_3-3 white):
    success: 0.982
    effects: {(clear tile_2-1): 0.986, (painted tile_2-1 white): 0.961}
  (paint-down robot1 tile_2-2 tile_0-1 black):
    success: 0.927
    effects: {(clear tile_2-2): 0.959, (painted tile_2-2 black): 0.986}
  (paint-down robot1 tile_2-2 tile_0-1 white):
    success: 0.907
    effects: {(clear tile_2-2): 0.962, (painted tile_2-2 white): 0.981}
  (paint-down robot1 tile_2-2 tile_0-2 black):
    success: 0.982
    effects: {(clear tile_2-2): 0.967, (painted tile_2-2 black): 0.967}
  (paint-down robot1 tile_2-2 tile_0-2 white):
    success: 0.925
    effects: {(clear tile_2-2): 0.973, (painted tile_2-2 white): 0.966}
  (paint-down robot1 tile_2-2 tile_0-3 black):
    success: 0.918
    effects: {(clear tile_2-2): 0.969, (painted tile_2-2 black): 0.97}
  (paint-down robot1 tile_2-2 tile_0-3 white):
    success: 0.942
    effects: {(clear tile_2-2): 0.982, (painted tile_2-2 white): 0.971}
  (paint-down robot1 tile_2-2 tile_1-1 black):
    success: 0.986
    effects: {(clear tile_2-2): 0.971, (painted tile_2-2 black): 0.986}
  (paint-down robot1 tile_2-2 tile_1-1 white):
    success: 0.964
    effects: {(clear tile_2-2): 0.999, (painted tile_2-2 white): 0.993}
  (paint-down robot1 tile_2-2 tile_1-2 black):
    success: 0.918
    effects: {(clear tile_2-2): 0.979, (painted tile_2-2 black): 0.958}
  (paint-down robot1 tile_2-2 tile_1-2 white):
    success: 0.924
    effects: {(clear tile_2-2): 0.989, (painted tile_2-2 white): 0.996}
  (paint-down robot1 tile_2-2 tile_1-3 black):
    success: 0.917
    effects: {(clear tile_2-2): 0.973, (painted tile_2-2 black): 0.983}
  (paint-down robot1 tile_2-2 tile_1-3 white):
    success: 0.987
    effects: {(clear tile_2-2): 0.999, (painted tile_2-2 white): 0.976}
  (paint-down robot1 tile_2-2 tile_2-1 black):
    success: 0.953
    effects: {(clear tile_2-2): 0.965, (painted tile_2-2 black): 0.991}
  (paint-down robot1 tile_2-2 tile_2-1 white):
    success: 0.909
    effects: {(clear tile_2-2): 0.965, (painted tile_2-2 white): 0.954}
  (paint-down robot1 tile_2-2 tile_2-2 black):
    success: 0.901
    effects: {(clear tile_2-2): 0.976, (painted tile_2-2 black): 0.964}
  (paint-down robot1 tile_2-2 tile_2-2 white):
    success: 0.927
    effects: {(clear tile_2-2): 0.99, (painted tile_2-2 white): 0.998}
  (paint-down robot1 tile_2-2 tile_2-3 black):
    success: 0.928
    effects: {(clear tile_2-2): 0.988, (painted tile_2-2 black): 0.996}
  (paint-down robot1 tile_2-2 tile_2-3 white):
    success: 0.989
    effects: {(clear tile_2-2): 0.975, (painted tile_2-2 white): 0.991}
  (paint-down robot1 tile_2-2 tile_3-1 black):
    success: 0.968
    effects: {(clear tile_2-2): 0.974, (painted tile_2-2 black): 0.995}
  (paint-down robot1 tile_2-2 tile_3-1 white):
    success: 0.901
    effects: {(clear tile_2-2): 0.986, (painted tile_2-2 white): 0.994}
  (paint-down robot1 tile_2-2 tile_3-2 black):
    success: 0.983
    effects: {(clear tile_2-2): 0.958, (painted tile_2-2 black): 0.971}
  (paint-down robot1 tile_2-2 tile_3-2 white):
    success: 0.988
    effects: {(clear tile_2-2): 0.978, (painted tile_2-2 white): 0.972}
  (paint-down robot1 tile_2-2 tile_3-3 black):
    success: 0.907
    effects: {(clear tile_2-2): 0.954, (painted tile_2-2 black): 0.967}
  (paint-down robot1 tile_2-2 tile_3-3 white):
    success: 0.987
    effects: {(clear tile_2-2): 0.951, (painted tile_2-2 white): 0.993}
  (paint-down robot1 tile_2-3 tile_0-1 black):
    success: 0.912
    effects: {(clear tile_2-3): 0.995, (painted tile_2-3 black): 0.974}
  (paint-down robot1 tile_2-3 tile_0-1 white):
    success: 0.93
    effects: {(clear tile_2-3): 0.959, (painted tile_2-3 white): 0.98}
  (paint-down robot1 tile_2-3 tile_0-2 black):
    success: 0.959
    effects: {(clear tile_2-3): 0.975, (painted tile_2-3 black): 0.968}
  (paint-down robot1 tile_2-3 tile_0-2 white):
    success: 0.903
    effects: {(clear tile_2-3): 0.984, (painted tile_2-3 white): 0.984}
  (paint-down robot1 tile_2-3 tile_0-3 black):
    success: 0.969
    effects: {(clear tile_2-3): 0.954, (painted tile_2-3 black): 0.964}
  (paint-down robot1 tile_2-3 tile_0-3 white):
    success: 0.939
    effects: {(clear tile_2-3): 0.965, (painted tile_2-3 white): 0.998}
  (paint-down robot1 tile_2-3 tile_1-1 black):
    success: 0.957
    effects: {(clear tile_2-3): 0.996, (painted tile_2-3 black): 0.967}
  (paint-down robot1 tile_2-3 tile_1-1 white):
    success: 0.959
    effects: {(clear tile_2-3): 0.955}
  (paint-down robot1 tile_2-3 tile_1-2 black):
    success: 0.939
    effects: {(clear tile_2-3): 0.963, (painted tile_2-3 black): 0.967}
  (paint-down robot1 tile_2-3 tile_1-2 white):
    success: 0.901
    effects: {(clear tile_2-3): 0.953, (painted tile_2-3 white): 0.996}
  (paint-down robot1 tile_2-3 tile_1-3 black):
    success: 0.925
    effects: {(clear tile_2-3): 0.954, (painted tile_2-3 black): 0.976}
  (paint-down robot1 tile_2-3 tile_1-3 white):
    success: 0.958
    effects: {(clear tile_2-3): 0.965, (painted tile_2-3 white): 0.953}
  (paint-down robot1 tile_2-3 tile_2-1 black):
    success: 0.911
    effects: {(clear tile_2-3): 0.967, (painted tile_2-3 black): 0.972}
  (paint-down robot1 tile_2-3 tile_2-1 white):
    success: 0.957
    effects: {(clear tile_2-3): 0.998, (painted tile_2-3 white): 0.989}
  (paint-down robot1 tile_2-3 tile_2-2 black):
    success: 0.928
    effects: {(clear tile_2-3): 0.968, (painted tile_2-3 black): 0.96}
  (paint-down robot1 tile_2-3 tile_2-2 white):
    success: 0.904
    effects: {(clear tile_2-3): 0.966, (painted tile_2-3 white): 0.954}
  (paint-down robot1 tile_2-3 tile_2-3 black):
    success: 0.954
    effects: {(clear tile_2-3): 0.981, (painted tile_2-3 black): 0.96}
  (paint-down robot1 tile_2-3 tile_2-3 white):
    success: 0.957
    effects: {(clear tile_2-3): 0.959, (painted tile_2-3 white): 0.968}
  (paint-down robot1 tile_2-3 tile_3-1 black):
    success: 0.966
    effects: {(clear tile_2-3): 0.988, (painted tile_2-3 black): 0.97}
  (paint-down robot1 tile_2-3 tile_3-1 white):
    success: 0.941
    effects: {(clear tile_2-3): 0.966, (painted tile_2-3 white): 0.983}
  (paint-down robot1 tile_2-3 tile_3-2 black):
    success: 0.955
    effects: {(clear tile_2-3): 0.987, (painted tile_2-3 black): 0.959}
  (paint-down robot1 tile_2-3 tile_3-2 white):
    success: 0.907
    effects: {(clear tile_2-3): 0.974, (painted tile_2-3 white): 0.967}
  (paint-down robot1 tile_2-3 tile_3-3 black):
    success: 0.971
    effects: {(clear tile_2-3): 0.961, (painted tile_2-3 black): 0.965}
  (paint-down robot1 tile_2-3 tile_3-3 white):
    success: 0.964
    effects: {(clear tile_2-3): 0.991, (painted tile_2-3 white): 0.96}
  (paint-down robot1 tile_3-1 tile_0-1 black):
    success: 0.904
    effects: {(clear tile_3-1): 0.993, (painted tile_3-1 black): 0.951}
  (paint-down robot1 tile_3-1 tile_0-1 white):
    success: 0.978
    effects: {(clear tile_3-1): 0.981, (painted tile_3-1 white): 0.972}
  (paint-down robot1 tile_3-1 tile_0-2 black):
    success: 0.916
    effects: {(clear tile_3-1): 0.965, (painted tile_3-1 black): 0.998}
  (paint-down robot1 tile_3-1 tile_0-2 white):
    success: 0.927
    effects: {(clear tile_3-1): 0.974, (painted tile_3-1 white): 0.98}
  (paint-down robot1 tile_3-1 tile_0-3 black):
    success: 0.939
    effects: {(clear tile_3-1): 0.998, (painted tile_3-1 black): 0.983}
  (paint-down robot1 tile_3-1 tile_0-3 white):
    success: 0.906
    effects: {(clear tile_3-1): 0.951, (painted tile_3-1 white): 0.994}
  (paint-down robot1 tile_3-1 tile_1-1 black):
    success: 0.97
    effects: {(clear tile_3-1): 0.99, (painted tile_3-1 black): 0.997}
  (paint-down robot1 tile_3-1 tile_1-1 white):
    success: 0.907
    effects: {(clear tile_3-1): 0.963, (painted tile_3-1 white): 0.988}
  (paint-down robot1 tile_3-1 tile_1-2 black):
    success: 0.967
    effects: {(clear tile_3-1): 0.967, (painted tile_3-1 black): 0.968}
  (paint-down robot1 tile_3-1 tile_1-2 white):
    success: 0.982
    effects: {(clear tile_3-1): 0.972, (painted tile_3-1 white): 0.99}
  (paint-down robot1 tile_3-1 tile_1-3 black):
    success: 0.975
    effects: {(clear tile_3-1): 0.965, (painted tile_3-1 black): 0.963}
  (paint-down robot1 tile_3-1 tile_1-3 white):
    success: 0.98
    effects: {(clear tile_3-1): 0.997, (painted tile_3-1 white): 0.966}
  (paint-down robot1 tile_3-1 tile_2-1 black):
    success: 0.954
    effects: {(clear tile_3-1): 0.954, (painted tile_3-1 black): 0.987}
  (paint-down robot1 tile_3-1 tile_2-1 white):
    success: 0.919
    effects: {(clear tile_3-1): 0.972, (painted tile_3-1 white): 0.984}
  (paint-down robot1 tile_3-1 tile_2-2 black):
    success: 0.935
    effects: {(clear tile_3-1): 0.997, (painted tile_3-1 black): 0.979}
  (paint-down robot1 tile_3-1 tile_2-2 white):
    success: 0.953
    effects: {(clear tile_3-1): 0.976}
  (paint-down robot1 tile_3-1 tile_2-3 black):
    success: 0.909
    effects: {(clear tile_3-1): 0.969, (painted tile_3-1 black): 0.961}
  (paint-down robot1 tile_3-1 tile_2-3 white):
    success: 0.907
    effects: {(clear tile_3-1): 0.984, (painted tile_3-1 white): 0.961}
  (paint-down robot1 tile_3-1 tile_3-1 black):
    success: 0.912
    effects: {(clear tile_3-1): 0.973, (painted tile_3-1 black): 0.978}
  (paint-down robot1 tile_3-1 tile_3-1 white):
    success: 0.98
    effects: {(clear tile_3-1): 0.971, (painted tile_3-1 white): 0.995}
  (paint-down robot1 tile_3-1 tile_3-2 black):
    success: 0.94
    effects: {(clear tile_3-1): 0.996, (painted tile_3-1 black): 0.966}
  (paint-down robot1 tile_3-1 tile_3-2 white):
    success: 0.965
    effects: {(clear tile_3-1): 0.965, (painted tile_3-1 white): 0.951}
  (paint-down robot1 tile_3-1 tile_3-3 black):
    success: 0.904
    effects: {(clear tile_3-1): 0.986, (painted tile_3-1 black): 0.974}
  (paint-down robot1 tile_3-1 tile_3-3 white):
    success: 0.99
    effects: {(clear tile_3-1): 0.97, (painted tile_3-1 white): 0.981}
  (paint-down robot1 tile_3-2 tile_0-1 black):
    success: 0.977
    effects: {(clear tile_3-2): 0.986, (painted tile_3-2 black): 0.953}
  (paint-down robot1 tile_3-2 tile_0-1 white):
    success: 0.986
    effects: {(clear tile_3-2): 0.954, (painted tile_3-2 white): 0.967}
  (paint-down robot1 tile_3-2 tile_0-2 black):
    success: 0.92
    effects: {(clear tile_3-2): 0.995, (painted tile_3-2 black): 0.99}
  (paint-down robot1 tile_3-2 tile_0-2 white):
    success: 0.947
    effects: {(painted tile_3-2 white): 0.957}
  (paint-down robot1 tile_3-2 tile_0-3 black):
    success: 0.941
    effects: {(clear tile_3-2): 0.95, (painted tile_3-2 black): 0.988}
  (paint-down robot1 tile_3-2 tile_0-3 white):
    success: 0.971
    effects: {(clear tile_3-2): 0.986, (painted tile_3-2 white): 0.994}
  (paint-down robot1 tile_3-2 tile_1-1 black):
    success: 0.952
    effects: {(clear tile_3-2): 0.968, (painted tile_3-2 black): 0.975}
  (paint-down robot1 tile_3-2 tile_1-1 white):
    success: 0.925
    effects: {(clear tile_3-2): 0.971, (painted tile_3-2 white): 0.997}
  (paint-down robot1 tile_3-2 tile_1-2 black):
    success: 0.934
    effects: {(clear tile_3-2): 0.97, (painted tile_3-2 black): 0.982}
  (paint-down robot1 tile_3-2 tile_1-2 white):
    success: 0.916
    effects: {(clear tile_3-2): 0.98}
  (paint-down robot1 tile_3-2 tile_1-3 black):
    success: 0.918
    effects: {(clear tile_3-2): 0.958, (painted tile_3-2 black): 0.965}
  (paint-down robot1 tile_3-2 tile_1-3 white):
    success: 0.905
    effects: {(clear tile_3-2): 0.975, (painted tile_3-2 white): 0.958}
  (paint-down robot1 tile_3-2 tile_2-1 black):
    success: 0.947
    effects: {(clear tile_3-2): 0.995, (painted tile_3-2 black): 0.973}
  (paint-down robot1 tile_3-2 tile_2-1 white):
    success: 0.948
    effects: {(clear tile_3-2): 0.971, (painted tile_3-2 white): 0.973}
  (paint-down robot1 tile_3-2 tile_2-2 black):
    success: 0.917
    effects: {(clear tile_3-2): 0.971, (painted tile_3-2 black): 0.951}
  (paint-down robot1 tile_3-2 tile_2-2 white):
    success: 0.937
    effects: {(clear tile_3-2): 0.97, (painted tile_3-2 white): 0.964}
  (paint-down robot1 tile_3-2 tile_2-3 black):
    success: 0.904
    effects: {(clear tile_3-2): 0.999, (painted tile_3-2 black): 0.965}
  (paint-down robot1 tile_3-2 tile_2-3 white):
    success: 0.958
    effects: {(clear tile_3-2): 0.977, (painted tile_3-2 white): 0.957}
  (paint-down robot1 tile_3-2 tile_3-1 black):
    success: 0.907
    effects: {(clear tile_3-2): 0.963, (painted tile_3-2 black): 0.995}
  (paint-down robot1 tile_3-2 tile_3-1 white):
    success: 0.912
    effects: {(clear tile_3-2): 0.99, (painted tile_3-2 white): 0.961}
  (paint-down robot1 tile_3-2 tile_3-2 black):
    success: 0.944
    effects: {(clear tile_3-2): 0.955, (painted tile_3-2 black): 0.98}
  (paint-down robot1 tile_3-2 tile_3-2 white):
    success: 0.987
    effects: {(clear tile_3-2): 0.966, (painted tile_3-2 white): 0.998}
  (paint-down robot1 tile_3-2 tile_3-3 black):
    success: 0.921
    effects: {(clear tile_3-2): 0.964, (painted tile_3-2 black): 0.981}
  (paint-down robot1 tile_3-2 tile_3-3 white):
    success: 0.951
    effects: {(clear tile_3-2): 0.972, (painted tile_3-2 white): 0.991}
  (paint-down robot1 tile_3-3 tile_0-1 black):
    success: 0.952
    effects: {(clear tile_3-3): 0.987, (painted tile_3-3 black): 0.999}
  (paint-down robot1 tile_3-3 tile_0-1 white):
    success: 0.902
    effects: {(clear tile_3-3): 0.984, (painted tile_3-3 white): 0.958}
  (paint-down robot1 tile_3-3 tile_0-2 black):
    success: 0.903
    effects: {(clear tile_3-3): 0.963, (painted tile_3-3 black): 0.996}
  (paint-down robot1 tile_3-3 tile_0-2 white):
    success: 0.949
    effects: {(clear tile_3-3): 0.978, (painted tile_3-3 white): 0.998}
  (paint-down robot1 tile_3-3 tile_0-3 black):
    success: 0.935
    effects: {(clear tile_3-3): 0.996, (painted tile_3-3 black): 0.956}
  (paint-down robot1 tile_3-3 tile_0-3 white):
    success: 0.957
    effects: {(clear tile_3-3): 0.981, (painted tile_3-3 white): 0.987}
  (paint-down robot1 tile_3-3 tile_1-1 black):
    success: 0.961
    effects: {(clear tile_3-3): 0.994, (painted tile_3-3 black): 0.986}
  (paint-down robot1 tile_3-3 tile_1-1 white):
    success: 0.97
    effects: {(clear tile_3-3): 0.979, (painted tile_3-3 white): 0.992}
  (paint-down robot1 tile_3-3 tile_1-2 black):
    success: 0.912
    effects: {(clear tile_3-3): 0.974, (painted tile_3-3 black): 0.986}
  (paint-down robot1 tile_3-3 tile_1-2 white):
    success: 0.989
    effects: {(clear tile_3-3): 0.998, (painted tile_3-3 white): 0.967}
  (paint-down robot1 tile_3-3 tile_1-3 black):
    success: 0.926
    effects: {(clear tile_3-3): 0.957, (painted tile_3-3 black): 0.998}
  (paint-down robot1 tile_3-3 tile_1-3 white):
    success: 0.963
    effects: {(clear tile_3-3): 0.997, (painted tile_3-3 white): 0.99}
  (paint-down robot1 tile_3-3 tile_2-1 black):
    success: 0.965
    effects: {(clear tile_3-3): 0.976, (painted tile_3-3 black): 0.958}
  (paint-down robot1 tile_3-3 tile_2-1 white):
    success: 0.956
    effects: {(clear tile_3-3): 0.993, (painted tile_3-3 white): 0.954}
  (paint-down robot1 tile_3-3 tile_2-2 black):
    success: 0.988
    effects: {(clear tile_3-3): 0.967, (painted tile_3-3 black): 0.989}
  (paint-down robot1 tile_3-3 tile_2-2 white):
    success: 0.972
    effects: {(clear tile_3-3): 0.981, (painted tile_3-3 white): 0.997}
  (paint-down robot1 tile_3-3 tile_2-3 black):
    success: 0.952
    effects: {(clear tile_3-3): 0.991, (painted tile_3-3 black): 0.97}
  (paint-down robot1 tile_3-3 tile_2-3 white):
    success: 0.957
    effects: {(clear tile_3-3): 0.956, (painted tile_3-3 white): 0.965}
  (paint-down robot1 tile_3-3 tile_3-1 black):
    success: 0.932
    effects: {(clear tile_3-3): 0.985, (painted tile_3-3 black): 0.961}
  (paint-down robot1 tile_3-3 tile_3-1 white):
    success: 0.924
    effects: {(clear tile_3-3): 0.975, (painted tile_3-3 white): 0.992}
  (paint-down robot1 tile_3-3 tile_3-2 black):
    success: 0.909
    effects: {(clear tile_3-3): 0.968, (painted tile_3-3 black): 0.977}
  (paint-down robot1 tile_3-3 tile_3-2 white):
    success: 0.964
    effects: {(clear tile_3-3): 0.968, (painted tile_3-3 white): 0.974}
  (paint-down robot1 tile_3-3 tile_3-3 black):
    success: 0.984
    effects: {(clear tile_3-3): 0.984, (painted tile_3-3 black): 0.995}
  (paint-down robot1 tile_3-3 tile_3-3 white):
    success: 0.909
    effects: {(clear tile_3-3): 0.966, (painted tile_3-3 white): 0.995}
  (paint-down robot2 tile_0-1 tile_0-1 black):
    success: 0.918
    effects: {(clear tile_0-1): 0.969, (painted tile_0-1 black): 0.95}
  (paint-down robot2 tile_0-1 tile_0-1 white):
    success: 0.961
    effects: {(clear tile_0-1): 0.972, (painted tile_0-1 white): 0.995}
  (paint-down robot2 tile_0-1 tile_0-2 black):
    success: 0.947
    effects: {(clear tile_0-1): 0.992, (painted tile_0-1 black): 0.986}
  (paint-down robot2 tile_0-1 tile_0-2 white):
    success: 0.977
    effects: {(clear tile_0-1): 0.989, (painted tile_0-1 white): 0.956}
  (paint-down robot2 tile_0-1 tile_0-3 black):
    success: 0.911
    effects: {(clear tile_0-1): 0.958, (painted tile_0-1 black): 0.974}
  (paint-down robot2 tile_0-1 tile_0-3 white):
    success: 0.91
    effects: {(clear tile_0-1): 0.95, (painted tile_0-1 white): 0.993}
  (paint-down robot2 tile_0-1 tile_1-1 black):
    success: 0.956
    effects: {(clear tile_0-1): 0.997, (painted tile_0-1 black): 0.976}
  (paint-down robot2 tile_0-1 tile_1-1 white):
    success: 0.982
    effects: {(clear tile_0-1): 0.952, (painted tile_0-1 white): 0.998}
  (paint-down robot2 tile_0-1 tile_1-2 black):
    success: 0.912
    effects: {(clear tile_0-1): 0.956, (painted tile_0-1 black): 0.987}
  (paint-down robot2 tile_0-1 tile_1-2 white):
    success: 0.971
    effects: {(clear tile_0-1): 0.998, (painted tile_0-1 white): 0.959}
  (paint-down robot2 tile_0-1 tile_1-3 black):
    success: 0.98
    effects: {(clear tile_0-1): 0.968, (painted tile_0-1 black): 0.964}
  (paint-down robot2 tile_0-1 tile_1-3 white):
    success: 0.968
    effects: {(clear tile_0-1): 0.99, (painted tile_0-1 white): 0.971}
  (paint-down robot2 tile_0-1 tile_2-1 black):
    success: 0.967
    effects: {(clear tile_0-1): 0.985, (painted tile_0-1 black): 0.995}
  (paint-down robot2 tile_0-1 tile_2-1 white):
    success: 0.952
    effects: {(clear tile_0-1): 0.968, (painted tile_0-1 white): 0.978}
  (paint-down robot2 tile_0-1 tile_2-2 black):
    success: 0.962
    effects: {(clear tile_0-1): 0.988, (painted tile_0-1 black): 0.997}
  (paint-down robot2 tile_0-1 tile_2-2 white):
    success: 0.906
    effects: {(clear tile_0-1): 0.987, (painted tile_0-1 white): 0.999}
  (paint-down robot2 tile_0-1 tile_2-3 black):
    success: 0.94
    effects: {(clear tile_0-1): 0.989, (painted tile_0-1 black): 0.997}
  (paint-down robot2 tile_0-1 tile_2-3 white):
    success: 0.93
    effects: {(clear tile_0-1): 0.995, (painted tile_0-1 white): 0.98}
  (paint-down robot2 tile_0-1 tile_3-1 black):
    success: 0.902
    effects: {(clear tile_0-1): 0.958, (painted tile_0-1 black): 0.992}
  (paint-down robot2 tile_0-1 tile_3-1 white):
    success: 0.934
    effects: {(clear tile_0-1): 0.979, (painted tile_0-1 white): 0.979}
  (paint-down robot2 tile_0-1 tile_3-2 black):
    success: 0.954
    effects: {(clear tile_0-1): 0.995, (painted tile_0-1 black): 0.995}
  (paint-down robot2 tile_0-1 tile_3-2 white):
    success: 0.984
    effects: {(clear tile_0-1): 0.951, (painted tile_0-1 white): 0.965}
  (paint-down robot2 tile_0-1 tile_3-3 black):
    success: 0.962
    effects: {(clear tile_0-1): 0.998, (painted tile_0-1 black): 0.956}
  (paint-down robot2 tile_0-1 tile_3-3 white):
    success: 0.906
    effects: {(clear tile_0-1): 0.995, (painted tile_0-1 white): 0.96}
  (paint-down robot2 tile_0-2 tile_0-1 black):
    success: 0.932
    effects: {(clear tile_0-2): 0.956, (painted tile_0-2 black): 0.953}
  (paint-down robot2 tile_0-2 tile_0-1 white):
    success: 0.946
    effects: {(clear tile_0-2): 0.997, (painted tile_0-2 white): 0.951}
  (paint-down robot2 tile_0-2 tile_0-2 black):
    success: 0.984
    effects: {(clear tile_0-2): 0.952, (painted tile_0-2 black): 0.954}
  (paint-down robot2 tile_0-2 tile_0-2 white):
    success: 0.939
    effects: {(clear tile_0-2): 0.954, (painted tile_0-2 white): 0.959}
  (paint-down robot2 tile_0-2 tile_0-3 black):
    success: 0.951
    effects: {(clear tile_0-2): 0.995, (painted tile_0-2 black): 0.999}
  (paint-down robot2 tile_0-2 tile_0-3 white):
    success: 0.933
    effects: {(clear tile_0-2): 0.982, (painted tile_0-2 white): 0.978}
  (paint-down robot2 tile_0-2 tile_1-1 black):
    success: 0.917
    effects: {(clear tile_0-2): 0.966, (painted tile_0-2 black): 0.968}
  (paint-down robot2 tile_0-2 tile_1-1 white):
    success: 0.957
    effects: {(clear tile_0-2): 0.967}
  (paint-down robot2 tile_0-2 tile_1-2 black):
    success: 0.936
    effects: {(clear tile_0-2): 0.952, (painted tile_0-2 black): 0.981}
  (paint-down robot2 tile_0-2 tile_1-2 white):
    success: 0.963
    effects: {(clear tile_0-2): 0.98, (painted tile_0-2 white): 0.997}
  (paint-down robot2 tile_0-2 tile_1-3 black):
    success: 0.969
    effects: {(clear tile_0-2): 0.971, (painted tile_0-2 black): 0.975}
  (paint-down robot2 tile_0-2 tile_1-3 white):
    success: 0.906
    effects: {(clear tile_0-2): 0.957, (painted tile_0-2 white): 0.976}
  (paint-down robot2 tile_0-2 tile_2-1 black):
    success: 0.977
    effects: {(clear tile_0-2): 0.999, (painted tile_0-2 black): 0.968}
  (paint-down robot2 tile_0-2 tile_2-1 white):
    success: 0.964
    effects: {(clear tile_0-2): 0.953, (painted tile_0-2 white): 0.958}
  (paint-down robot2 tile_0-2 tile_2-2 black):
    success: 0.93
    effects: {(clear tile_0-2): 0.987, (painted tile_0-2 black): 0.994}
  (paint-down robot2 tile_0-2 tile_2-2 white):
    success: 0.924
    effects: {(clear tile_0-2): 0.955, (painted tile_0-2 white): 0.996}
  (paint-down robot2 tile_0-2 tile_2-3 black):
    success: 0.947
    effects: {(clear tile_0-2): 0.971, (painted tile_0-2 black): 0.974}
  (paint-down robot2 tile_0-2 tile_2-3 white):
    success: 0.969
    effects: {(clear tile_0-2): 0.987, (painted tile_0-2 white): 0.973}
  (paint-down robot2 tile_0-2 tile_3-1 black):
    success: 0.973
    effects: {(painted tile_0-2 black): 0.973}
  (paint-down robot2 tile_0-2 tile_3-1 white):
    success: 0.932
    effects: {(clear tile_0-2): 0.974, (painted tile_0-2 white): 0.987}
  (paint-down robot2 tile_0-2 tile_3-2 black):
    success: 0.94
    effects: {(clear tile_0-2): 0.989, (painted tile_0-2 black): 0.959}
  (paint-down robot2 tile_0-2 tile_3-2 white):
    success: 0.933
    effects: {(clear tile_0-2): 0.979, (painted tile_0-2 white): 0.959}
  (paint-down robot2 tile_0-2 tile_3-3 black):
    success: 0.921
    effects: {(clear tile_0-2): 0.986, (painted tile_0-2 black): 0.983}
  (paint-down robot2 tile_0-2 tile_3-3 white):
    success: 0.95
    effects: {(clear tile_0-2): 0.985, (painted tile_0-2 white): 0.973}
  (paint-down robot2 tile_0-3 tile_0-1 black):
    success: 0.961
    effects: {(clear tile_0-3): 0.979, (painted tile_0-3 black): 0.962}
  (paint-down robot2 tile_0-3 tile_0-1 white):
    success: 0.924
    effects: {(clear tile_0-3): 0.974, (painted tile_0-3 white): 0.982}
  (paint-down robot2 tile_0-3 tile_0-2 black):
    success: 0.911
    effects: {(clear tile_0-3): 0.984, (painted tile_0-3 black): 0.988}
  (paint-down robot2 tile_0-3 tile_0-2 white):
    success: 0.967
    effects: {(clear tile_0-3): 0.99, (painted tile_0-3 white): 0.995}
  (paint-down robot2 tile_0-3 tile_0-3 black):
    success: 0.97
    effects: {(clear tile_0-3): 0.999, (painted tile_0-3 black): 0.99}
  (paint-down robot2 tile_0-3 tile_0-3 white):
    success: 0.948
    effects: {(clear tile_0-3): 0.991, (painted tile_0-3 white): 0.959}
  (paint-down robot2 tile_0-3 tile_1-1 black):
    success: 0.95
    effects: {(clear tile_0-3): 0.962, (painted tile_0-3 black): 0.989}
  (paint-down robot2 tile_0-3 tile_1-1 white):
    success: 0.917
    effects: {(clear tile_0-3): 0.982, (painted tile_0-3 white): 0.989}
  (paint-down robot2 tile_0-3 tile_1-2 black):
    success: 0.977
    effects: {(clear tile_0-3): 0.95, (painted tile_0-3 black): 0.965}
  (paint-down robot2 tile_0-3 tile_1-2 white):
    success: 0.932
    effects: {(clear tile_0-3): 0.957, (painted tile_0-3 white): 0.956}
  (paint-down robot2 tile_0-3 tile_1-3 black):
    success: 0.937
    effects: {(clear tile_0-3): 0.992, (painted tile_0-3 black): 0.994}
  (paint-down robot2 tile_0-3 tile_1-3 white):
    success: 0.919
    effects: {(clear tile_0-3): 0.991, (painted tile_0-3 white): 0.955}
  (paint-down robot2 tile_0-3 tile_2-1 black):
    success: 0.99
    effects: {(clear tile_0-3): 0.965, (painted tile_0-3 black): 0.989}
  (paint-down robot2 tile_0-3 tile_2-1 white):
    success: 0.943
    effects: {(clear tile_0-3): 0.969, (painted tile_0-3 white): 0.994}
  (paint-down robot2 tile_0-3 tile_2-2 black):
    success: 0.967
    effects: {(clear tile_0-3): 0.954, (painted tile_0-3 black): 0.999}
  (paint-down robot2 tile_0-3 tile_2-2 white):
    success: 0.916
    effects: {(clear tile_0-3): 0.964, (painted tile_0-3 white): 0.982}
  (paint-down robot2 tile_0-3 tile_2-3 black):
    success: 0.98
    effects: {(clear tile_0-3): 0.953, (painted tile_0-3 black): 0.969}
  (paint-down robot2 tile_0-3 tile_2-3 white):
    success: 0.924
    effects: {(clear tile_0-3): 0.974, (painted tile_0-3 white): 0.986}
  (paint-down robot2 tile_0-3 tile_3-1 black):
    success: 0.953
    effects: {(clear tile_0-3): 0.973, (painted tile_0-3 black): 0.975}
  (paint-down robot2 tile_0-3 tile_3-1 white):
    success: 0.983
    effects: {(clear tile_0-3): 0.994, (painted tile_0-3 white): 0.975}
  (paint-down robot2 tile_0-3 tile_3-2 black):
    success: 0.904
    effects: {(clear tile_0-3): 0.956, (painted tile_0-3 black): 0.963}
  (paint-down robot2 tile_0-3 tile_3-2 white):
    success: 0.979
    effects: {(clear tile_0-3): 0.967, (painted tile_0-3 white): 0.978}
  (paint-down robot2 tile_0-3 tile_3-3 black):
    success: 0.98
    effects: {(clear tile_0-3): 0.952, (painted tile_0-3 black): 0.978}
  (paint-down robot2 tile_0-3 tile_3-3 white):
    success: 0.903
    effects: {(clear tile_0-3): 0.97, (painted tile_0-3 white): 0.982}
  (paint-down robot2 tile_1-1 tile_0-1 black):
    success: 0.92
    effects: {(clear tile_1-1): 0.983, (painted tile_1-1 black): 0.98}
  (paint-down robot2 tile_1-1 tile_0-1 white):
    success: 0.958
    effects: {(clear tile_1-1): 0.968, (painted tile_1-1 white): 0.951}
  (paint-down robot2 tile_1-1 tile_0-2 black):
    success: 0.988
    effects: {(clear tile_1-1): 0.951, (painted tile_1-1 black): 0.952}
  (paint-down robot2 tile_1-1 tile_0-2 white):
    success: 0.968
    effects: {(clear tile_1-1): 0.978, (painted tile_1-1 white): 0.989}
  (paint-down robot2 tile_1-1 tile_0-3 black):
    success: 0.908
    effects: {(clear tile_1-1): 0.97, (painted tile_1-1 black): 0.988}
  (paint-down robot2 tile_1-1 tile_0-3 white):
    success: 0.915
    effects: {(clear tile_1-1): 0.965, (painted tile_1-1 white): 0.987}
  (paint-down robot2 tile_1-1 tile_1-1 black):
    success: 0.913
    effects: {(clear tile_1-1): 0.975, (painted tile_1-1 black): 0.983}
  (paint-down robot2 tile_1-1 tile_1-1 white):
    success: 0.969
    effects: {(clear tile_1-1): 0.994, (painted tile_1-1 white): 0.965}
  (paint-down robot2 tile_1-1 tile_1-2 black):
    success: 0.926
    effects: {(clear tile_1-1): 0.999, (painted tile_1-1 black): 0.971}
  (paint-down robot2 tile_1-1 tile_1-2 white):
    success: 0.962
    effects: {(clear tile_1-1): 0.977, (painted tile_1-1 white): 0.986}
  (paint-down robot2 tile_1-1 tile_1-3 black):
    success: 0.919
    effects: {(clear tile_1-1): 0.965, (painted tile_1-1 black): 0.978}
  (paint-down robot2 tile_1-1 tile_1-3 white):
    success: 0.956
    effects: {(clear tile_1-1): 0.97, (painted tile_1-1 white): 0.985}
  (paint-down robot2 tile_1-1 tile_2-1 black):
    success: 0.91
    effects: {(clear tile_1-1): 0.995, (painted tile_1-1 black): 0.964}
  (paint-down robot2 tile_1-1 tile_2-1 white):
    success: 0.966
    effects: {(clear tile_1-1): 0.98, (painted tile_1-1 white): 0.951}
  (paint-down robot2 tile_1-1 tile_2-2 black):
    success: 0.925
    effects: {(clear tile_1-1): 0.989, (painted tile_1-1 black): 0.976}
  (paint-down robot2 tile_1-1 tile_2-2 white):
    success: 0.934
    effects: {(clear tile_1-1): 0.952, (painted tile_1-1 white): 0.968}
  (paint-down robot2 tile_1-1 tile_2-3 black):
    success: 0.942
    effects: {(clear tile_1-1): 0.988, (painted tile_1-1 black): 0.954}
  (paint-down robot2 tile_1-1 tile_2-3 white):
    success: 0.974
    effects: {(clear tile_1-1): 0.977, (painted tile_1-1 white): 0.982}
  (paint-down robot2 tile_1-1 tile_3-1 black):
    success: 0.924
    effects: {(clear tile_1-1): 0.975, (painted tile_1-1 black): 0.967}
  (paint-down robot2 tile_1-1 tile_3-1 white):
    success: 0.916
    effects: {(clear tile_1-1): 0.983, (painted tile_1-1 white): 0.973}
  (paint-down robot2 tile_1-1 tile_3-2 black):
    success: 0.945
    effects: {(clear tile_1-1): 0.973, (painted tile_1-1 black): 0.988}
  (paint-down robot2 tile_1-1 tile_3-2 white):
    success: 0.982
    effects: {(clear tile_1-1): 0.983, (painted tile_1-1 white): 0.963}
  (paint-down robot2 tile_1-1 tile_3-3 black):
    success: 0.948
    effects: {(clear tile_1-1): 0.989, (painted tile_1-1 black): 0.986}
  (paint-down robot2 tile_1-1 tile_3-3 white):
    success: 0.957
    effects: {(clear tile_1-1): 0.956, (painted tile_1-1 white): 0.99}
  (paint-down robot2 tile_1-2 tile_0-1 black):
    success: 0.914
    effects: {(clear tile_1-2): 0.97, (painted tile_1-2 black): 0.953}
  (paint-down robot2 tile_1-2 tile_0-1 white):
    success: 0.934
    effects: {(clear tile_1-2): 0.953, (painted tile_1-2 white): 0.976}
  (paint-down robot2 tile_1-2 tile_0-2 black):
    success: 0.986
    effects: {(clear tile_1-2): 0.961, (painted tile_1-2 black): 0.971}
  (paint-down robot2 tile_1-2 tile_0-2 white):
    success: 0.933
    effects: {(clear tile_1-2): 0.968, (painted tile_1-2 white): 0.999}
  (paint-down robot2 tile_1-2 tile_0-3 black):
    success: 0.918
    effects: {(clear tile_1-2): 0.965, (painted tile_1-2 black): 0.968}
  (paint-down robot2 tile_1-2 tile_0-3 white):
    success: 0.982
    effects: {(clear tile_1-2): 0.953, (painted tile_1-2 white): 0.971}
  (paint-down robot2 tile_1-2 tile_1-1 black):
    success: 0.97
    effects: {(clear tile_1-2): 0.978, (painted tile_1-2 black): 0.962}
  (paint-down robot2 tile_1-2 tile_1-1 white):
    success: 0.902
    effects: {(clear tile_1-2): 0.954, (painted tile_1-2 white): 0.98}
  (paint-down robot2 tile_1-2 tile_1-2 black):
    success: 0.972
    effects: {(clear tile_1-2): 0.977, (painted tile_1-2 black): 0.969}
  (paint-down robot2 tile_1-2 tile_1-2 white):
    success: 0.918
    effects: {(clear tile_1-2): 0.969, (painted tile_1-2 white): 0.998}
  (paint-down robot2 tile_1-2 tile_1-3 black):
    success: 0.986
    effects: {(clear tile_1-2): 0.95, (painted tile_1-2 black): 0.975}
  (paint-down robot2 tile_1-2 tile_1-3 white):
    success: 0.979
    effects: {(clear tile_1-2): 0.98, (painted tile_1-2 white): 0.971}
  (paint-down robot2 tile_1-2 tile_2-1 black):
    success: 0.931
    effects: {(clear tile_1-2): 0.977, (painted tile_1-2 black): 0.967}
  (paint-down robot2 tile_1-2 tile_2-1 white):
    success: 0.901
    effects: {(clear tile_1-2): 0.982, (painted tile_1-2 white): 0.97}
  (paint-down robot2 tile_1-2 tile_2-2 black):
    success: 0.959
    effects: {(clear tile_1-2): 0.985, (painted tile_1-2 black): 0.953}
  (paint-down robot2 tile_1-2 tile_2-2 white):
    success: 0.961
    effects: {(clear tile_1-2): 0.973, (painted tile_1-2 white): 0.975}
  (paint-down robot2 tile_1-2 tile_2-3 black):
    success: 0.906
    effects: {(clear tile_1-2): 0.972, (painted tile_1-2 black): 0.99}
  (paint-down robot2 tile_1-2 tile_2-3 white):
    success: 0.988
    effects: {(clear tile_1-2): 0.974, (painted tile_1-2 white): 0.959}
  (paint-down robot2 tile_1-2 tile_3-1 black):
    success: 0.946
    effects: {(clear tile_1-2): 0.977, (painted tile_1-2 black): 0.973}
  (paint-down robot2 tile_1-2 tile_3-1 white):
    success: 0.912
    effects: {(clear tile_1-2): 0.989, (painted tile_1-2 white): 0.967}
  (paint-down robot2 tile_1-2 tile_3-2 black):
    success: 0.952
    effects: {(clear tile_1-2): 0.981, (painted tile_1-2 black): 0.987}
  (paint-down robot2 tile_1-2 tile_3-2 white):
    success: 0.933
    effects: {(clear tile_1-2): 0.959, (painted tile_1-2 white): 0.992}
  (paint-down robot2 tile_1-2 tile_3-3 black):
    success: 0.949
    effects: {(clear tile_1-2): 0.96, (painted tile_1-2 black): 0.981}
  (paint-down robot2 tile_1-2 tile_3-3 white):
    success: 0.928
    effects: {(clear tile_1-2): 0.987, (painted tile_1-2 white): 0.993}
  (paint-down robot2 tile_1-3 tile_0-1 black):
    success: 0.99
    effects: {(clear tile_1-3): 0.979}
  (paint-down robot2 tile_1-3 tile_0-1 white):
    success: 0.943
    effects: {(clear tile_1-3): 0.973, (painted tile_1-3 white): 0.973}
  (paint-down robot2 tile_1-3 tile_0-2 black):
    success: 0.929
    effects: {(clear tile_1-3): 0.994, (painted tile_1-3 black): 0.973}
  (paint-down robot2 tile_1-3 tile_0-2 white):
    success: 0.939
    effects: {(clear tile_1-3): 0.955, (painted tile_1-3 white): 0.976}
  (paint-down robot2 tile_1-3 tile_0-3 black):
    success: 0.971
    effects: {(clear tile_1-3): 0.95, (painted tile_1-3 black): 0.986}
  (paint-down robot2 tile_1-3 tile_0-3 white):
    success: 0.911
    effects: {(clear tile_1-3): 0.996, (painted tile_1-3 white): 0.987}
  (paint-down robot2 tile_1-3 tile_1-1 black):
    success: 0.953
    effects: {(clear tile_1-3): 0.973, (painted tile_1-3 black): 0.996}
  (paint-down robot2 tile_1-3 tile_1-1 white):
    success: 0.914
    effects: {(clear tile_1-3): 0.953, (painted tile_1-3 white): 0.989}
  (paint-down robot2 tile_1-3 tile_1-2 black):
    success: 0.922
    effects: {(clear tile_1-3): 0.96, (painted tile_1-3 black): 0.965}
  (paint-down robot2 tile_1-3 tile_1-2 white):
    success: 0.929
    effects: {(clear tile_1-3): 0.973, (painted tile_1-3 white): 0.985}
  (paint-down robot2 tile_1-3 tile_1-3 black):
    success: 0.942
    effects: {(clear tile_1-3): 0.964, (painted tile_1-3 black): 0.977}
  (paint-down robot2 tile_1-3 tile_1-3 white):
    success: 0.902
    effects: {(clear tile_1-3): 0.967, (painted tile_1-3 white): 0.974}
  (paint-down robot2 tile_1-3 tile_2-1 black):
    success: 0.985
    effects: {(clear tile_1-3): 0.964, (painted tile_1-3 black): 0.977}
  (paint-down robot2 tile_1-3 tile_2-1 white):
    success: 0.946
    effects: {(clear tile_1-3): 0.997, (painted tile_1-3 white): 0.954}
  (paint-down robot2 tile_1-3 tile_2-2 black):
    success: 0.928
    effects: {(clear tile_1-3): 0.981, (painted tile_1-3 black): 0.97}
  (paint-down robot2 tile_1-3 tile_2-2 white):
    success: 0.963
    effects: {(clear tile_1-3): 0.985, (painted tile_1-3 white): 0.989}
  (paint-down robot2 tile_1-3 tile_2-3 black):
    success: 0.902
    effects: {(clear tile_1-3): 0.992, (painted tile_1-3 black): 0.987}
  (paint-down robot2 tile_1-3 tile_2-3 white):
    success: 0.913
    effects: {(clear tile_1-3): 0.95, (painted tile_1-3 white): 0.969}
  (paint-down robot2 tile_1-3 tile_3-1 black):
    success: 0.973
    effects: {(clear tile_1-3): 0.983, (painted tile_1-3 black): 0.977}
  (paint-down robot2 tile_1-3 tile_3-1 white):
    success: 0.914
    effects: {(clear tile_1-3): 0.958, (painted tile_1-3 white): 0.959}
  (paint-down robot2 tile_1-3 tile_3-2 black):
    success: 0.928
    effects: {(clear tile_1-3): 0.984, (painted tile_1-3 black): 0.961}
  (paint-down robot2 tile_1-3 tile_3-2 white):
    success: 0.977
    effects: {(clear tile_1-3): 0.959, (painted tile_1-3 white): 0.987}
  (paint-down robot2 tile_1-3 tile_3-3 black):
    success: 0.909
    effects: {(clear tile_1-3): 0.975, (painted tile_1-3 black): 0.958}
  (paint-down robot2 tile_1-3 tile_3-3 white):
    success: 0.907
    effects: {(clear tile_1-3): 0.987, (painted tile_1-3 white): 0.979}
  (paint-down robot2 tile_2-1 tile_0-1 black):
    success: 0.908
    effects: {(clear tile_2-1): 0.954, (painted tile_2-1 black): 0.952}
  (paint-down robot2 tile_2-1 tile_0-1 white):
    success: 0.915
    effects: {(clear tile_2-1): 0.971, (painted tile_2-1 white): 0.971}
  (paint-down robot2 tile_2-1 tile_0-2 black):
    success: 0.914
    effects: {(painted tile_2-1 black): 0.958}
  (paint-down robot2 tile_2-1 tile_0-2 white):
    success: 0.956
    effects: {(clear tile_2-1): 0.981, (painted tile_2-1 white): 0.954}
  (paint-down robot2 tile_2-1 tile_0-3 black):
    success: 0.968
    effects: {(clear tile_2-1): 0.951, (painted tile_2-1 black): 0.981}
  (paint-down robot2 tile_2-1 tile_0-3 white):
    success: 0.935
    effects: {(clear tile_2-1): 0.981, (painted tile_2-1 white): 0.989}
  (paint-down robot2 tile_2-1 tile_1-1 black):
    success: 0.958
    effects: {(clear tile_2-1): 0.99, (painted tile_2-1 black): 0.981}
  (paint-down robot2 tile_2-1 tile_1-1 white):
    success: 0.925
    effects: {(clear tile_2-1): 0.979, (painted tile_2-1 white): 0.982}
  (paint-down robot2 tile_2-1 tile_1-2 black):
    success: 0.923
    effects: {(clear tile_2-1): 0.968, (painted tile_2-1 black): 0.963}
  (paint-down robot2 tile_2-1 tile_1-2 white):
    success: 0.923
    effects: {(clear tile_2-1): 0.996, (painted tile_2-1 white): 0.999}
  (paint-down robot2 tile_2-1 tile_1-3 black):
    success: 0.93
    effects: {(clear tile_2-1): 0.955, (painted tile_2-1 black): 0.955}
  (paint-down robot2 tile_2-1 tile_1-3 white):
    success: 0.974
    effects: {(clear tile_2-1): 0.997, (painted tile_2-1 white): 0.983}
  (paint-down robot2 tile_2-1 tile_2-1 black):
    success: 0.935
    effects: {(clear tile_2-1): 0.989, (painted tile_2-1 black): 0.984}
  (paint-down robot2 tile_2-1 tile_2-1 white):
    success: 0.986
    effects: {(clear tile_2-1): 0.951, (painted tile_2-1 white): 0.977}
  (paint-down robot2 tile_2-1 tile_2-2 black):
    success: 0.905
    effects: {(clear tile_2-1): 0.989, (painted tile_2-1 black): 0.99}
  (paint-down robot2 tile_2-1 tile_2-2 white):
    success: 0.957
    effects: {(clear tile_2-1): 0.961, (painted tile_2-1 white): 0.979}
  (paint-down robot2 tile_2-1 tile_2-3 black):
    success: 0.902
    effects: {(clear tile_2-1): 0.957, (painted tile_2-1 black): 0.954}
  (paint-down robot2 tile_2-1 tile_2-3 white):
    success: 0.976
    effects: {(painted tile_2-1 white): 0.995}
  (paint-down robot2 tile_2-1 tile_3-1 black):
    success: 0.977
    effects: {(clear tile_2-1): 0.955, (painted tile_2-1 black): 0.998}
  (paint-down robot2 tile_2-1 tile_3-1 white):
    success: 0.941
    effects: {(clear tile_2-1): 0.981, (painted tile_2-1 white): 0.981}
  (paint-down robot2 tile_2-1 tile_3-2 black):
    success: 0.96
    effects: {(clear tile_2-1): 0.973, (painted tile_2-1 black): 0.993}
  (paint-down robot2 tile_2-1 tile_3-2 white):
    success: 0.962
    effects: {(clear tile_2-1): 0.95, (painted tile_2-1 white): 0.993}
  (paint-down robot2 tile_2-1 tile_3-3 black):
    success: 0.988
    effects: {(clear tile_2-1): 0.957, (painted tile_2-1 black): 0.998}
  (paint-down robot2 tile_2-1 tile_3-3 white):
    success: 0.971
    effects: {(clear tile_2-1): 0.993, (painted tile_2-1 white): 0.983}
  (paint-down robot2 tile_2-2 tile_0-1 black):
    success: 0.99
    effects: {(clear tile_2-2): 0.967, (painted tile_2-2 black): 0.999}
  (paint-down robot2 tile_2-2 tile_0-1 white):
    success: 0.943
    effects: {(clear tile_2-2): 0.968, (painted tile_2-2 white): 0.973}
  (paint-down robot2 tile_2-2 tile_0-2 black):
    success: 0.929
    effects: {(clear tile_2-2): 0.962, (painted tile_2-2 black): 0.961}
  (paint-down robot2 tile_2-2 tile_0-2 white):
    success: 0.953
    effects: {(clear tile_2-2): 0.984, (painted tile_2-2 white): 0.982}
  (paint-down robot2 tile_2-2 tile_0-3 black):
    success: 0.956
    effects: {(clear tile_2-2): 0.992, (painted tile_2-2 black): 0.958}
  (paint-down robot2 tile_2-2 tile_0-3 white):
    success: 0.904
    effects: {(clear tile_2-2): 0.968, (painted tile_2-2 white): 0.952}
  (paint-down robot2 tile_2-2 tile_1-1 black):
    success: 0.901
    effects: {(clear tile_2-2): 0.991, (painted tile_2-2 black): 0.961}
  (paint-down robot2 tile_2-2 tile_1-1 white):
    success: 0.927
    effects: {(clear tile_2-2): 0.965, (painted tile_2-2 white): 0.977}
  (paint-down robot2 tile_2-2 tile_1-2 black):
    success: 0.946
    effects: {(clear tile_2-2): 0.982, (painted tile_2-2 black): 0.977}
  (paint-down robot2 tile_2-2 tile_1-2 white):
    success: 0.961
    effects: {(clear tile_2-2): 0.958, (painted tile_2-2 white): 0.987}
  (paint-down robot2 tile_2-2 tile_1-3 black):
    success: 0.939
    effects: {(clear tile_2-2): 0.993, (painted tile_2-2 black): 0.998}
  (paint-down robot2 tile_2-2 tile_1-3 white):
    success: 0.976
    effects: {(clear tile_2-2): 0.987, (painted tile_2-2 white): 0.972}
  (paint-down robot2 tile_2-2 tile_2-1 black):
    success: 0.938
    effects: {(clear tile_2-2): 0.994, (painted tile_2-2 black): 0.973}
  (paint-down robot2 tile_2-2 tile_2-1 white):
    success: 0.964
    effects: {(clear tile_2-2): 0.977, (painted tile_2-2 white): 0.976}
  (paint-down robot2 tile_2-2 tile_2-2 black):
    success: 0.917
    effects: {(clear tile_2-2): 0.99, (painted tile_2-2 black): 0.976}
  (paint-down robot2 tile_2-2 tile_2-2 white):
    success: 0.965
    effects: {(clear tile_2-2): 0.968, (painted tile_2-2 white): 0.977}
  (paint-down robot2 tile_2-2 tile_2-3 black):
    success: 0.985
    effects: {(clear tile_2-2): 0.994, (painted tile_2-2 black): 0.981}
  (paint-down robot2 tile_2-2 tile_2-3 white):
    success: 0.928
    effects: {(clear tile_2-2): 0.989, (painted tile_2-2 white): 0.986}
  (paint-down robot2 tile_2-2 tile_3-1 black):
    success: 0.956
    effects: {(clear tile_2-2): 0.987, (painted tile_2-2 black): 0.986}
  (paint-down robot2 tile_2-2 tile_3-1 white):
    success: 0.966
    effects: {(clear tile_2-2): 0.986, (painted tile_2-2 white): 0.966}
  (paint-down robot2 tile_2-2 tile_3-2 black):
    success: 0.939
    effects: {(clear tile_2-2): 0.952, (painted tile_2-2 black): 0.97}
  (paint-down robot2 tile_2-2 tile_3-2 white):
    success: 0.964
    effects: {(clear tile_2-2): 0.968, (painted tile_2-2 white): 0.972}
  (paint-down robot2 tile_2-2 tile_3-3 black):
    success: 0.985
    effects: {(clear tile_2-2): 0.992, (painted tile_2-2 black): 0.954}
  (paint-down robot2 tile_2-2 tile_3-3 white):
    success: 0.964
    effects: {(clear tile_2-2): 0.975, (painted tile_2-2 white): 0.97}
  (paint-down robot2 tile_2-3 tile_0-1 black):
    success: 0.953
    effects: {(clear tile_2-3): 0.994, (painted tile_2-3 black): 0.952}
  (paint-down robot2 tile_2-3 tile_0-1 white):
    success: 0.907
    effects: {(clear tile_2-3): 0.97, (painted tile_2-3 white): 0.998}
  (paint-down robot2 tile_2-3 tile_0-2 black):
    success: 0.917
    effects: {(clear tile_2-3): 0.95, (painted tile_2-3 black): 0.965}
  (paint-down robot2 tile_2-3 tile_0-2 white):
    success: 0.931
    effects: {(clear tile_2-3): 0.959, (painted tile_2-3 white): 0.953}
  (paint-down robot2 tile_2-3 tile_0-3 black):
    success: 0.952
    effects: {(clear tile_2-3): 0.953, (painted tile_2-3 black): 0.996}
  (paint-down robot2 tile_2-3 tile_0-3 white):
    success: 0.926
    effects: {(clear tile_2-3): 0.993, (painted tile_2-3 white): 0.961}
  (paint-down robot2 tile_2-3 tile_1-1 black):
    success: 0.901
    effects: {(clear tile_2-3): 0.991, (painted tile_2-3 black): 0.976}
  (paint-down robot2 tile_2-3 tile_1-1 white):
    success: 0.946
    effects: {(clear tile_2-3): 0.993, (painted tile_2-3 white): 0.975}
  (paint-down robot2 tile_2-3 tile_1-2 black):
    success: 0.91
    effects: {(painted tile_2-3 black): 0.956}
  (paint-down robot2 tile_2-3 tile_1-2 white):
    success: 0.954
    effects: {(clear tile_2-3): 0.981, (painted tile_2-3 white): 0.97}
  (paint-down robot2 tile_2-3 tile_1-3 black):
    success: 0.99
    effects: {(clear tile_2-3): 0.996, (painted tile_2-3 black): 0.973}
  (paint-down robot2 tile_2-3 tile_1-3 white):
    success: 0.921
    effects: {(clear tile_2-3): 0.952, (painted tile_2-3 white): 0.959}
  (paint-down robot2 tile_2-3 tile_2-1 black):
    success: 0.934
    effects: {(clear tile_2-3): 0.993, (painted tile_2-3 black): 0.985}
  (paint-down robot2 tile_2-3 tile_2-1 white):
    success: 0.924
    effects: {(clear tile_2-3): 0.958, (painted tile_2-3 white): 0.968}
  (paint-down robot2 tile_2-3 tile_2-2 black):
    success: 0.955
    effects: {(clear tile_2-3): 0.98, (painted tile_2-3 black): 0.975}
  (paint-down robot2 tile_2-3 tile_2-2 white):
    success: 0.988
    effects: {(clear tile_2-3): 0.984, (painted tile_2-3 white): 0.963}
  (paint-down robot2 tile_2-3 tile_2-3 black):
    success: 0.976
    effects: {(clear tile_2-3): 0.96, (painted tile_2-3 black): 0.992}
  (paint-down robot2 tile_2-3 tile_2-3 white):
    success: 0.984
    effects: {(clear tile_2-3): 0.968, (painted tile_2-3 white): 0.963}
  (paint-down robot2 tile_2-3 tile_3-1 black):
    success: 0.95
    effects: {(clear tile_2-3): 0.997, (painted tile_2-3 black): 0.99}
  (paint-down robot2 tile_2-3 tile_3-1 white):
    success: 0.969
    effects: {(clear tile_2-3): 0.973, (painted tile_2-3 white): 0.963}
  (paint-down robot2 tile_2-3 tile_3-2 black):
    success: 0.904
    effects: {(clear tile_2-3): 0.999, (painted tile_2-3 black): 0.989}
  (paint-down robot2 tile_2-3 tile_3-2 white):
    success: 0.93
    effects: {(clear tile_2-3): 0.97, (painted tile_2-3 white): 0.978}
  (paint-down robot2 tile_2-3 tile_3-3 black):
    success: 0.936
    effects: {(clear tile_2-3): 0.982, (painted tile_2-3 black): 0.959}
  (paint-down robot2 tile_2-3 tile_3-3 white):
    success: 0.911
    effects: {(clear tile_2-3): 0.967, (painted tile_2-3 white): 0.952}
  (paint-down robot2 tile_3-1 tile_0-1 black):
    success: 0.968
    effects: {(clear tile_3-1): 0.981, (painted tile_3-1 black): 0.966}
  (paint-down robot2 tile_3-1 tile_0-1 white):
    success: 0.925
    effects: {(clear tile_3-1): 0.951, (painted tile_3-1 white): 0.957}
  (paint-down robot2 tile_3-1 tile_0-2 black):
    success: 0.941
    effects: {(clear tile_3-1): 0.959, (painted tile_3-1 black): 0.979}
  (paint-down robot2 tile_3-1 tile_0-2 white):
    success: 0.981
    effects: {(clear tile_3-1): 0.976, (painted tile_3-1 white): 0.991}
  (paint-down robot2 tile_3-1 tile_0-3 black):
    success: 0.974
    effects: {(clear tile_3-1): 0.997, (painted tile_3-1 black): 0.974}
  (paint-down robot2 tile_3-1 tile_0-3 white):
    success: 0.959
    effects: {(clear tile_3-1): 0.97, (painted tile_3-1 white): 0.952}
  (paint-down robot2 tile_3-1 tile_1-1 black):
    success: 0.902
    effects: {(clear tile_3-1): 0.987, (painted tile_3-1 black): 0.989}
  (paint-down robot2 tile_3-1 tile_1-1 white):
    success: 0.939
    effects: {(clear tile_3-1): 0.993, (painted tile_3-1 white): 0.977}
  (paint-down robot2 tile_3-1 tile_1-2 black):
    success: 0.984
    effects: {(clear tile_3-1): 0.968, (painted tile_3-1 black): 0.962}
  (paint-down robot2 tile_3-1 tile_1-2 white):
    success: 0.971
    effects: {(clear tile_3-1): 0.996, (painted tile_3-1 white): 0.967}
  (paint-down robot2 tile_3-1 tile_1-3 black):
    success: 0.905
    effects: {(clear tile_3-1): 0.975, (painted tile_3-1 black): 0.96}
  (paint-down robot2 tile_3-1 tile_1-3 white):
    success: 0.926
    effects: {(clear tile_3-1): 0.975}
  (paint-down robot2 tile_3-1 tile_2-1 black):
    success: 0.902
    effects: {(clear tile_3-1): 0.95, (painted tile_3-1 black): 0.978}
  (paint-down robot2 tile_3-1 tile_2-1 white):
    success: 0.943
    effects: {(clear tile_3-1): 0.991, (painted tile_3-1 white): 0.968}
  (paint-down robot2 tile_3-1 tile_2-2 black):
    success: 0.914
    effects: {(clear tile_3-1): 0.998, (painted tile_3-1 black): 0.974}
  (paint-down robot2 tile_3-1 tile_2-2 white):
    success: 0.915
    effects: {(clear tile_3-1): 0.954, (painted tile_3-1 white): 0.97}
  (paint-down robot2 tile_3-1 tile_2-3 black):
    success: 0.956
    effects: {(clear tile_3-1): 0.988, (painted tile_3-1 black): 0.984}
  (paint-down robot2 tile_3-1 tile_2-3 white):
    success: 0.915
    effects: {(clear tile_3-1): 0.99, (painted tile_3-1 white): 0.993}
  (paint-down robot2 tile_3-1 tile_3-1 black):
    success: 0.928
    effects: {(clear tile_3-1): 0.995, (painted tile_3-1 black): 0.95}
  (paint-down robot2 tile_3-1 tile_3-1 white):
    success: 0.916
    effects: {(clear tile_3-1): 0.991, (painted tile_3-1 white): 0.97}
  (paint-down robot2 tile_3-1 tile_3-2 black):
    success: 0.952
    effects: {(clear tile_3-1): 0.953, (painted tile_3-1 black): 0.983}
  (paint-down robot2 tile_3-1 tile_3-2 white):
    success: 0.906
    effects: {(clear tile_3-1): 0.997, (painted tile_3-1 white): 0.956}
  (paint-down robot2 tile_3-1 tile_3-3 black):
    success: 0.933
    effects: {(clear tile_3-1): 0.995, (painted tile_3-1 black): 0.989}
  (paint-down robot2 tile_3-1 tile_3-3 white):
    success: 0.967
    effects: {(clear tile_3-1): 0.96, (painted tile_3-1 white): 0.992}
  (paint-down robot2 tile_3-2 tile_0-1 black):
    success: 0.958
    effects: {(clear tile_3-2): 0.974, (painted tile_3-2 black): 0.974}
  (paint-down robot2 tile_3-2 tile_0-1 white):
    success: 0.924
    effects: {(clear tile_3-2): 0.953, (painted tile_3-2 white): 0.98}
  (paint-down robot2 tile_3-2 tile_0-2 black):
    success: 0.925
    effects: {(clear tile_3-2): 0.985, (painted tile_3-2 black): 0.962}
  (paint-down robot2 tile_3-2 tile_0-2 white):
    success: 0.983
    effects: {(clear tile_3-2): 0.952, (painted tile_3-2 white): 0.953}
  (paint-down robot2 tile_3-2 tile_0-3 black):
    success: 0.984
    effects: {(clear tile_3-2): 0.968, (painted tile_3-2 black): 0.969}
  (paint-down robot2 tile_3-2 tile_0-3 white):
    success: 0.931
    effects: {(clear tile_3-2): 0.961, (painted tile_3-2 white): 0.97}
  (paint-down robot2 tile_3-2 tile_1-1 black):
    success: 0.906
    effects: {(clear tile_3-2): 0.992, (painted tile_3-2 black): 0.986}
  (paint-down robot2 tile_3-2 tile_1-1 white):
    success: 0.92
    effects: {(clear tile_3-2): 0.976, (painted tile_3-2 white): 0.976}
  (paint-down robot2 tile_3-2 tile_1-2 black):
    success: 0.99
    effects: {(clear tile_3-2): 0.997, (painted tile_3-2 black): 0.977}
  (paint-down robot2 tile_3-2 tile_1-2 white):
    success: 0.914
    effects: {(clear tile_3-2): 0.967, (painted tile_3-2 white): 0.965}
  (paint-down robot2 tile_3-2 tile_1-3 black):
    success: 0.923
    effects: {(clear tile_3-2): 0.974, (painted tile_3-2 black): 0.954}
  (paint-down robot2 tile_3-2 tile_1-3 white):
    success: 0.925
    effects: {(clear tile_3-2): 0.984, (painted tile_3-2 white): 0.979}
  (paint-down robot2 tile_3-2 tile_2-1 black):
    success: 0.951
    effects: {(clear tile_3-2): 0.969, (painted tile_3-2 black): 0.991}
  (paint-down robot2 tile_3-2 tile_2-1 white):
    success: 0.95
    effects: {(painted tile_3-2 white): 0.973}
  (paint-down robot2 tile_3-2 tile_2-2 black):
    success: 0.936
    effects: {(clear tile_3-2): 0.995, (painted tile_3-2 black): 0.988}
  (paint-down robot2 tile_3-2 tile_2-2 white):
    success: 0.937
    effects: {(clear tile_3-2): 0.955, (painted tile_3-2 white): 0.961}
  (paint-down robot2 tile_3-2 tile_2-3 black):
    success: 0.943
    effects: {(clear tile_3-2): 0.995, (painted tile_3-2 black): 0.954}
  (paint-down robot2 tile_3-2 tile_2-3 white):
    success: 0.976
    effects: {(clear tile_3-2): 0.963, (painted tile_3-2 white): 0.976}
  (paint-down robot2 tile_3-2 tile_3-1 black):
    success: 0.948
    effects: {(clear tile_3-2): 0.952, (painted tile_3-2 black): 0.962}
  (paint-down robot2 tile_3-2 tile_3-1 white):
    success: 0.93
    effects: {(clear tile_3-2): 0.961, (painted tile_3-2 white): 0.959}
  (paint-down robot2 tile_3-2 tile_3-2 black):
    success: 0.969
    effects: {(clear tile_3-2): 0.996, (painted tile_3-2 black): 0.963}
  (paint-down robot2 tile_3-2 tile_3-2 white):
    success: 0.957
    effects: {(clear tile_3-2): 0.951, (painted tile_3-2 white): 0.999}
  (paint-down robot2 tile_3-2 tile_3-3 black):
    success: 0.923
    effects: {(clear tile_3-2): 0.984, (painted tile_3-2 black): 0.993}
  (paint-down robot2 tile_3-2 tile_3-3 white):
    success: 0.95
    effects: {(clear tile_3-2): 0.97, (painted tile_3-2 white): 0.99}
  (paint-down robot2 tile_3-3 tile_0-1 black):
    success: 0.917
    effects: {(clear tile_3-3): 0.995, (painted tile_3-3 black): 0.956}
  (paint-down robot2 tile_3-3 tile_0-1 white):
    success: 0.921
    effects: {(clear tile_3-3): 0.968, (painted tile_3-3 white): 0.97}
  (paint-down robot2 tile_3-3 tile_0-2 black):
    success: 0.977
    effects: {(clear tile_3-3): 0.975, (painted tile_3-3 black): 0.954}
  (paint-down robot2 tile_3-3 tile_0-2 white):
    success: 0.917
    effects: {(painted tile_3-3 white): 0.997}
  (paint-down robot2 tile_3-3 tile_0-3 black):
    success: 0.911
    effects: {(clear tile_3-3): 0.984, (painted tile_3-3 black): 0.994}
  (paint-down robot2 tile_3-3 tile_0-3 white):
    success: 0.921
    effects: {(clear tile_3-3): 0.956, (painted tile_3-3 white): 0.994}
  (paint-down robot2 tile_3-3 tile_1-1 black):
    success: 0.903
    effects: {(clear tile_3-3): 0.999, (painted tile_3-3 black): 0.993}
  (paint-down robot2 tile_3-3 tile_1-1 white):
    success: 0.916
    effects: {(clear tile_3-3): 0.984, (painted tile_3-3 white): 0.965}
  (paint-down robot2 tile_3-3 tile_1-2 black):
    success: 0.973
    effects: {(clear tile_3-3): 0.992, (painted tile_3-3 black): 0.985}
  (paint-down robot2 tile_3-3 tile_1-2 white):
    success: 0.969
    effects: {(clear tile_3-3): 0.974, (painted tile_3-3 white): 0.972}
  (paint-down robot2 tile_3-3 tile_1-3 black):
    success: 0.917
    effects: {(clear tile_3-3): 0.97, (painted tile_3-3 black): 0.973}
  (paint-down robot2 tile_3-3 tile_1-3 white):
    success: 0.93
    effects: {(clear tile_3-3): 0.991, (painted tile_3-3 white): 0.998}
  (paint-down robot2 tile_3-3 tile_2-1 black):
    success: 0.936
    effects: {(clear tile_3-3): 0.953, (painted tile_3-3 black): 0.956}
  (paint-down robot2 tile_3-3 tile_2-1 white):
    success: 0.945
    effects: {(clear tile_3-3): 0.989, (painted tile_3-3 white): 0.961}
  (paint-down robot2 tile_3-3 tile_2-2 black):
    success: 0.975
    effects: {(clear tile_3-3): 0.988, (painted tile_3-3 black): 0.999}
  (paint-down robot2 tile_3-3 tile_2-2 white):
    success: 0.928
    effects: {(clear tile_3-3): 0.961, (painted tile_3-3 white): 0.972}
  (paint-down robot2 tile_3-3 tile_2-3 black):
    success: 0.918
    effects: {(clear tile_3-3): 0.974, (painted tile_3-3 black): 0.957}
  (paint-down robot2 tile_3-3 tile_2-3 white):
    success: 0.976
    effects: {(clear tile_3-3): 0.954, (painted tile_3-3 white): 0.992}
  (paint-down robot2 tile_3-3 tile_3-1 black):
    success: 0.949
    effects: {(clear tile_3-3): 0.985, (painted tile_3-3 black): 0.974}
  (paint-down robot2 tile_3-3 tile_3-1 white):
    success: 0.966
    effects: {(clear tile_3-3): 0.952, (painted tile_3-3 white): 0.96}
  (paint-down robot2 tile_3-3 tile_3-2 black):
    success: 0.953
    effects: {(clear tile_3-3): 0.97, (painted tile_3-3 black): 0.966}
  (paint-down robot2 tile_3-3 tile_3-2 white):
    success: 0.928
    effects: {(clear tile_3-3): 0.967, (painted tile_3-3 white): 0.955}
  (paint-down robot2 tile_3-3 tile_3-3 black):
    success: 0.921
    effects: {(clear tile_3-3): 0.971, (painted tile_3-3 black): 0.962}
  (paint-down robot2 tile_3-3 tile_3-3 white):
    success: 0.905
    effects: {(clear tile_3-3): 0.982, (painted tile_3-3 white): 0.964}
  (paint-up robot1 tile_0-1 tile_0-1 black):
    success: 0.984
    effects: {(clear tile_0-1): 0.96, (painted tile_0-1 black): 0.98}
  (paint-up robot1 tile_0-1 tile_0-1 white):
    success: 0.939
    effects: {(clear tile_0-1): 0.955, (painted tile_0-1 white): 0.961}
  (paint-up robot1 tile_0-1 tile_0-2 black):
    success: 0.92
    effects: {(clear tile_0-1): 0.973, (painted tile_0-1 black): 0.96}
  (paint-up robot1 tile_0-1 tile_0-2 white):
    success: 0.923
    effects: {(clear tile_0-1): 0.96, (painted tile_0-1 white): 0.962}
  (paint-up robot1 tile_0-1 tile_0-3 black):
    success: 0.919
    effects: {(clear tile_0-1): 0.993, (painted tile_0-1 black): 0.982}
  (paint-up robot1 tile_0-1 tile_0-3 white):
    success: 0.907
    effects: {(clear tile_0-1): 0.985, (painted tile_0-1 white): 0.974}
  (paint-up robot1 tile_0-1 tile_1-1 black):
    success: 0.907
    effects: {(clear tile_0-1): 0.955, (painted tile_0-1 black): 0.977}
  (paint-up robot1 tile_0-1 tile_1-1 white):
    success: 0.975
    effects: {(clear tile_0-1): 0.981, (painted tile_0-1 white): 0.987}
  (paint-up robot1 tile_0-1 tile_1-2 black):
    success: 0.932
    effects: {(clear tile_0-1): 0.953, (painted tile_0-1 black): 0.951}
  (paint-up robot1 tile_0-1 tile_1-2 white):
    success: 0.958
    effects: {(clear tile_0-1): 0.969, (painted tile_0-1 white): 0.998}
  (paint-up robot1 tile_0-1 tile_1-3 black):
    success: 0.91
    effects: {(clear tile_0-1): 0.986, (painted tile_0-1 black): 0.95}
  (paint-up robot1 tile_0-1 tile_1-3 white):
    success: 0.901
    effects: {(clear tile_0-1): 0.957, (painted tile_0-1 white): 0.998}
  (paint-up robot1 tile_0-1 tile_2-1 black):
    success: 0.964
    effects: {(clear tile_0-1): 0.997, (painted tile_0-1 black): 0.98}
  (paint-up robot1 tile_0-1 tile_2-1 white):
    success: 0.955
    effects: {(clear tile_0-1): 0.955, (painted tile_0-1 white): 0.961}
  (paint-up robot1 tile_0-1 tile_2-2 black):
    success: 0.911
    effects: {(clear tile_0-1): 0.983, (painted tile_0-1 black): 0.958}
  (paint-up robot1 tile_0-1 tile_2-2 white):
    success: 0.98
    effects: {(clear tile_0-1): 0.965, (painted tile_0-1 white): 0.955}
  (paint-up robot1 tile_0-1 tile_2-3 black):
    success: 0.918
    effects: {(clear tile_0-1): 0.959, (painted tile_0-1 black): 0.985}
  (paint-up robot1 tile_0-1 tile_2-3 white):
    success: 0.974
    effects: {(clear tile_0-1): 0.975, (painted tile_0-1 white): 0.962}
  (paint-up robot1 tile_0-1 tile_3-1 black):
    success: 0.937
    effects: {(clear tile_0-1): 0.959, (painted tile_0-1 black): 0.967}
  (paint-up robot1 tile_0-1 tile_3-1 white):
    success: 0.95
    effects: {(clear tile_0-1): 0.951, (painted tile_0-1 white): 0.952}
  (paint-up robot1 tile_0-1 tile_3-2 black):
    success: 0.984
    effects: {(clear tile_0-1): 0.991, (painted tile_0-1 black): 0.98}
  (paint-up robot1 tile_0-1 tile_3-2 white):
    success: 0.937
    effects: {(clear tile_0-1): 0.971, (painted tile_0-1 white): 0.994}
  (paint-up robot1 tile_0-1 tile_3-3 black):
    success: 0.957
    effects: {(clear tile_0-1): 0.985, (painted tile_0-1 black): 0.975}
  (paint-up robot1 tile_0-1 tile_3-3 white):
    success: 0.973
    effects: {(clear tile_0-1): 0.979, (painted tile_0-1 white): 0.986}
  (paint-up robot1 tile_0-2 tile_0-1 black):
    success: 0.938
    effects: {(clear tile_0-2): 0.972, (painted tile_0-2 black): 0.96}
  (paint-up robot1 tile_0-2 tile_0-1 white):
    success: 0.913
    effects: {(clear tile_0-2): 0.953, (painted tile_0-2 white): 0.999}
  (paint-up robot1 tile_0-2 tile_0-2 black):
    success: 0.907
    effects: {(clear tile_0-2): 0.982, (painted tile_0-2 black): 0.993}
  (paint-up robot1 tile_0-2 tile_0-2 white):
    success: 0.919
    effects: {(clear tile_0-2): 0.953, (painted tile_0-2 white): 0.978}
  (paint-up robot1 tile_0-2 tile_0-3 black):
    success: 0.971
    effects: {(clear tile_0-2): 0.985, (painted tile_0-2 black): 0.981}
  (paint-up robot1 tile_0-2 tile_0-3 white):
    success: 0.968
    effects: {(clear tile_0-2): 0.974, (painted tile_0-2 white): 0.987}
  (paint-up robot1 tile_0-2 tile_1-1 black):
    success: 0.934
    effects: {(clear tile_0-2): 0.983, (painted tile_0-2 black): 0.953}
  (paint-up robot1 tile_0-2 tile_1-1 white):
    success: 0.911
    effects: {(clear tile_0-2): 0.961, (painted tile_0-2 white): 0.998}
  (paint-up robot1 tile_0-2 tile_1-2 black):
    success: 0.979
    effects: {(clear tile_0-2): 0.973, (painted tile_0-2 black): 0.992}
  (paint-up robot1 tile_0-2 tile_1-2 white):
    success: 0.983
    effects: {(clear tile_0-2): 0.967, (painted tile_0-2 white): 0.955}
  (paint-up robot1 tile_0-2 tile_1-3 black):
    success: 0.957
    effects: {(clear tile_0-2): 0.971, (painted tile_0-2 black): 0.964}
  (paint-up robot1 tile_0-2 tile_1-3 white):
    success: 0.966
    effects: {(clear tile_0-2): 0.969, (painted tile_0-2 white): 0.963}
  (paint-up robot1 tile_0-2 tile_2-1 black):
    success: 0.932
    effects: {(clear tile_0-2): 0.964, (painted tile_0-2 black): 0.999}
  (paint-up robot1 tile_0-2 tile_2-1 white):
    success: 0.916
    effects: {(clear tile_0-2): 0.962, (painted tile_0-2 white): 0.957}
  (paint-up robot1 tile_0-2 tile_2-2 black):
    success: 0.95
    effects: {(clear tile_0-2): 0.967, (painted tile_0-2 black): 0.96}
  (paint-up robot1 tile_0-2 tile_2-2 white):
    success: 0.911
    effects: {(clear tile_0-2): 0.977, (painted tile_0-2 white): 0.989}
  (paint-up robot1 tile_0-2 tile_2-3 black):
    success: 0.908
    effects: {(clear tile_0-2): 0.985, (painted tile_0-2 black): 0.987}
  (paint-up robot1 tile_0-2 tile_2-3 white):
    success: 0.921
    effects: {(clear tile_0-2): 0.988, (painted tile_0-2 white): 0.967}
  (paint-up robot1 tile_0-2 tile_3-1 black):
    success: 0.929
    effects: {(clear tile_0-2): 0.959, (painted tile_0-2 black): 0.957}
  (paint-up robot1 tile_0-2 tile_3-1 white):
    success: 0.973
    effects: {(clear tile_0-2): 0.956, (painted tile_0-2 white): 0.972}
  (paint-up robot1 tile_0-2 tile_3-2 black):
    success: 0.959
    effects: {(clear tile_0-2): 0.967, (painted tile_0-2 black): 0.96}
  (paint-up robot1 tile_0-2 tile_3-2 white):
    success: 0.936
    effects: {(clear tile_0-2): 0.968, (painted tile_0-2 white): 0.989}
  (paint-up robot1 tile_0-2 tile_3-3 black):
    success: 0.962
    effects: {(clear tile_0-2): 0.986, (painted tile_0-2 black): 0.967}
  (paint-up robot1 tile_0-2 tile_3-3 white):
    success: 0.92
    effects: {(clear tile_0-2): 0.958, (painted tile_0-2 white): 0.97}
  (paint-up robot1 tile_0-3 tile_0-1 black):
    success: 0.952
    effects: {(clear tile_0-3): 0.959, (painted tile_0-3 black): 0.995}
  (paint-up robot1 tile_0-3 tile_0-1 white):
    success: 0.946
    effects: {(clear tile_0-3): 0.979, (painted tile_0-3 white): 0.993}
  (paint-up robot1 tile_0-3 tile_0-2 black):
    success: 0.955
    effects: {(clear tile_0-3): 0.981, (painted tile_0-3 black): 0.981}
  (paint-up robot1 tile_0-3 tile_0-2 white):
    success: 0.982
    effects: {(clear tile_0-3): 0.991, (painted tile_0-3 white): 0.953}
  (paint-up robot1 tile_0-3 tile_0-3 black):
    success: 0.909
    effects: {(clear tile_0-3): 0.994, (painted tile_0-3 black): 0.953}
  (paint-up robot1 tile_0-3 tile_0-3 white):
    success: 0.921
    effects: {(clear tile_0-3): 0.958, (painted tile_0-3 white): 0.981}
  (paint-up robot1 tile_0-3 tile_1-1 black):
    success: 0.984
    effects: {(clear tile_0-3): 0.989, (painted tile_0-3 black): 0.963}
  (paint-up robot1 tile_0-3 tile_1-1 white):
    success: 0.906
    effects: {(clear tile_0-3): 0.952, (painted tile_0-3 white): 0.972}
  (paint-up robot1 tile_0-3 tile_1-2 black):
    success: 0.953
    effects: {(clear tile_0-3): 0.956, (painted tile_0-3 black): 0.965}
  (paint-up robot1 tile_0-3 tile_1-2 white):
    success: 0.953
    effects: {(clear tile_0-3): 0.97, (painted tile_0-3 white): 0.977}
  (paint-up robot1 tile_0-3 tile_1-3 black):
    success: 0.928
    effects: {(clear tile_0-3): 0.999, (painted tile_0-3 black): 0.989}
  (paint-up robot1 tile_0-3 tile_1-3 white):
    success: 0.927
    effects: {(clear tile_0-3): 0.958, (painted tile_0-3 white): 0.953}
  (paint-up robot1 tile_0-3 tile_2-1 black):
    success: 0.908
    effects: {(clear tile_0-3): 0.958, (painted tile_0-3 black): 0.999}
  (paint-up robot1 tile_0-3 tile_2-1 white):
    success: 0.937
    effects: {(clear tile_0-3): 0.957, (painted tile_0-3 white): 0.999}
  (paint-up robot1 tile_0-3 tile_2-2 black):
    success: 0.958
    effects: {(clear tile_0-3): 0.97, (painted tile_0-3 black): 0.952}
  (paint-up robot1 tile_0-3 tile_2-2 white):
    success: 0.904
    effects: {(clear tile_0-3): 0.994, (painted tile_0-3 white): 0.956}
  (paint-up robot1 tile_0-3 tile_2-3 black):
    success: 0.948
    effects: {(clear tile_0-3): 0.95, (painted tile_0-3 black): 0.972}
  (paint-up robot1 tile_0-3 tile_2-3 white):
    success: 0.949
    effects: {(clear tile_0-3): 0.98, (painted tile_0-3 white): 0.988}
  (paint-up robot1 tile_0-3 tile_3-1 black):
    success: 0.913
    effects: {(clear tile_0-3): 0.994, (painted tile_0-3 black): 0.951}
  (paint-up robot1 tile_0-3 tile_3-1 white):
    success: 0.907
    effects: {(clear tile_0-3): 0.992, (painted tile_0-3 white): 0.972}
  (paint-up robot1 tile_0-3 tile_3-2 black):
    success: 0.946
    effects: {(clear tile_0-3): 0.97, (painted tile_0-3 black): 0.982}
  (paint-up robot1 tile_0-3 tile_3-2 white):
    success: 0.902
    effects: {(clear tile_0-3): 0.99, (painted tile_0-3 white): 0.978}
  (paint-up robot1 tile_0-3 tile_3-3 black):
    success: 0.958
    effects: {(clear tile_0-3): 0.983, (painted tile_0-3 black): 0.961}
  (paint-up robot1 tile_0-3 tile_3-3 white):
    success: 0.913
    effects: {(clear tile_0-3): 0.951, (painted tile_0-3 white): 0.988}
  (paint-up robot1 tile_1-1 tile_0-1 black):
    success: 0.946
    effects: {(clear tile_1-1): 0.952, (painted tile_1-1 black): 0.973}
  (paint-up robot1 tile_1-1 tile_0-1 white):
    success: 0.938
    effects: {(clear tile_1-1): 0.958, (painted tile_1-1 white): 0.957}
  (paint-up robot1 tile_1-1 tile_0-2 black):
    success: 0.929
    effects: {(clear tile_1-1): 0.977, (painted tile_1-1 black): 0.978}
  (paint-up robot1 tile_1-1 tile_0-2 white):
    success: 0.977
    effects: {(clear tile_1-1): 0.989, (painted tile_1-1 white): 0.967}
  (paint-up robot1 tile_1-1 tile_0-3 black):
    success: 0.968
    effects: {(clear tile_1-1): 0.982, (painted tile_1-1 black): 0.95}
  (paint-up robot1 tile_1-1 tile_0-3 white):
    success: 0.988
    effects: {(clear tile_1-1): 0.991, (painted tile_1-1 white): 0.951}
  (paint-up robot1 tile_1-1 tile_1-1 black):
    success: 0.919
    effects: {(clear tile_1-1): 0.993, (painted tile_1-1 black): 0.963}
  (paint-up robot1 tile_1-1 tile_1-1 white):
    success: 0.921
    effects: {(clear tile_1-1): 0.954, (painted tile_1-1 white): 0.952}
  (paint-up robot1 tile_1-1 tile_1-2 black):
    success: 0.954
    effects: {(clear tile_1-1): 0.971, (painted tile_1-1 black): 0.95}
  (paint-up robot1 tile_1-1 tile_1-2 white):
    success: 0.942
    effects: {(clear tile_1-1): 0.988, (painted tile_1-1 white): 0.984}
  (paint-up robot1 tile_1-1 tile_1-3 black):
    success: 0.943
    effects: {(clear tile_1-1): 0.984, (painted tile_1-1 black): 0.978}
  (paint-up robot1 tile_1-1 tile_1-3 white):
    success: 0.961
    effects: {(clear tile_1-1): 0.991, (painted tile_1-1 white): 0.999}
  (paint-up robot1 tile_1-1 tile_2-1 black):
    success: 0.957
    effects: {(clear tile_1-1): 0.952, (painted tile_1-1 black): 0.988}
  (paint-up robot1 tile_1-1 tile_2-1 white):
    success: 0.956
    effects: {(clear tile_1-1): 0.969, (painted tile_1-1 white): 0.982}
  (paint-up robot1 tile_1-1 tile_2-2 black):
    success: 0.982
    effects: {(clear tile_1-1): 0.975, (painted tile_1-1 black): 0.964}
  (paint-up robot1 tile_1-1 tile_2-2 white):
    success: 0.961
    effects: {(clear tile_1-1): 0.958, (painted tile_1-1 white): 0.995}
  (paint-up robot1 tile_1-1 tile_2-3 black):
    success: 0.901
    effects: {(clear tile_1-1): 0.959, (painted tile_1-1 black): 0.997}
  (paint-up robot1 tile_1-1 tile_2-3 white):
    success: 0.974
    effects: {(clear tile_1-1): 0.962, (painted tile_1-1 white): 0.951}
  (paint-up robot1 tile_1-1 tile_3-1 black):
    success: 0.978
    effects: {(clear tile_1-1): 0.993, (painted tile_1-1 black): 0.958}
  (paint-up robot1 tile_1-1 tile_3-1 white):
    success: 0.974
    effects: {(clear tile_1-1): 0.966, (painted tile_1-1 white): 0.959}
  (paint-up robot1 tile_1-1 tile_3-2 black):
    success: 0.93
    effects: {(clear tile_1-1): 0.997, (painted tile_1-1 black): 0.986}
  (paint-up robot1 tile_1-1 tile_3-2 white):
    success: 0.929
    effects: {(clear tile_1-1): 0.976, (painted tile_1-1 white): 0.973}
  (paint-up robot1 tile_1-1 tile_3-3 black):
    success: 0.937
    effects: {(clear tile_1-1): 0.988, (painted tile_1-1 black): 0.964}
  (paint-up robot1 tile_1-1 tile_3-3 white):
    success: 0.986
    effects: {(clear tile_1-1): 0.988, (painted tile_1-1 white): 0.988}
  (paint-up robot1 tile_1-2 tile_0-1 black):
    success: 0.99
    effects: {(clear tile_1-2): 0.965, (painted tile_1-2 black): 0.964}
  (paint-up robot1 tile_1-2 tile_0-1 white):
    success: 0.962
    effects: {(clear tile_1-2): 0.975, (painted tile_1-2 white): 0.971}
  (paint-up robot1 tile_1-2 tile_0-2 black):
    success: 0.95
    effects: {(clear tile_1-2): 0.956, (painted tile_1-2 black): 0.966}
  (paint-up robot1 tile_1-2 tile_0-2 white):
    success: 0.936
    effects: {(clear tile_1-2): 0.991, (painted tile_1-2 white): 0.953}
  (paint-up robot1 tile_1-2 tile_0-3 black):
    success: 0.969
    effects: {(clear tile_1-2): 0.995, (painted tile_1-2 black): 0.97}
  (paint-up robot1 tile_1-2 tile_0-3 white):
    success: 0.918
    effects: {(clear tile_1-2): 0.967, (painted tile_1-2 white): 0.977}
  (paint-up robot1 tile_1-2 tile_1-1 black):
    success: 0.97
    effects: {(clear tile_1-2): 0.954, (painted tile_1-2 black): 0.99}
  (paint-up robot1 tile_1-2 tile_1-1 white):
    success: 0.963
    effects: {(clear tile_1-2): 0.97, (painted tile_1-2 white): 0.992}
  (paint-up robot1 tile_1-2 tile_1-2 black):
    success: 0.971
    effects: {(clear tile_1-2): 0.962, (painted tile_1-2 black): 0.993}
  (paint-up robot1 tile_1-2 tile_1-2 white):
    success: 0.945
    effects: {(clear tile_1-2): 0.957, (painted tile_1-2 white): 0.989}
  (paint-up robot1 tile_1-2 tile_1-3 black):
    success: 0.924
    effects: {(painted tile_1-2 black): 0.992}
  (paint-up robot1 tile_1-2 tile_1-3 white):
    success: 0.961
    effects: {(clear tile_1-2): 0.982}
  (paint-up robot1 tile_1-2 tile_2-1 black):
    success: 0.918
    effects: {(clear tile_1-2): 0.996, (painted tile_1-2 black): 0.978}
  (paint-up robot1 tile_1-2 tile_2-1 white):
    success: 0.907
    effects: {(clear tile_1-2): 0.976}
  (paint-up robot1 tile_1-2 tile_2-2 black):
    success: 0.975
    effects: {(clear tile_1-2): 0.955, (painted tile_1-2 black): 0.95}
  (paint-up robot1 tile_1-2 tile_2-2 white):
    success: 0.93
    effects: {(clear tile_1-2): 0.954, (painted tile_1-2 white): 0.985}
  (paint-up robot1 tile_1-2 tile_2-3 black):
    success: 0.932
    effects: {(clear tile_1-2): 0.958, (painted tile_1-2 black): 0.971}
  (paint-up robot1 tile_1-2 tile_2-3 white):
    success: 0.94
    effects: {(clear tile_1-2): 0.991, (painted tile_1-2 white): 0.951}
  (paint-up robot1 tile_1-2 tile_3-1 black):
    success: 0.909
    effects: {(clear tile_1-2): 0.984, (painted tile_1-2 black): 0.986}
  (paint-up robot1 tile_1-2 tile_3-1 white):
    success: 0.957
    effects: {(clear tile_1-2): 0.962, (painted tile_1-2 white): 0.969}
  (paint-up robot1 tile_1-2 tile_3-2 black):
    success: 0.902
    effects: {(clear tile_1-2): 0.998, (painted tile_1-2 black): 0.978}
  (paint-up robot1 tile_1-2 tile_3-2 white):
    success: 0.942
    effects: {(clear tile_1-2): 0.961, (painted tile_1-2 white): 0.985}
  (paint-up robot1 tile_1-2 tile_3-3 black):
    success: 0.957
    effects: {(clear tile_1-2): 0.969, (painted tile_1-2 black): 0.974}
  (paint-up robot1 tile_1-2 tile_3-3 white):
    success: 0.908
    effects: {(clear tile_1-2): 0.956, (painted tile_1-2 white): 0.957}
  (paint-up robot1 tile_1-3 tile_0-1 black):
    success: 0.948
    effects: {(clear tile_1-3): 0.999, (painted tile_1-3 black): 0.95}
  (paint-up robot1 tile_1-3 tile_0-1 white):
    success: 0.916
    effects: {(clear tile_1-3): 0.975, (painted tile_1-3 white): 0.994}
  (paint-up robot1 tile_1-3 tile_0-2 black):
    success: 0.938
    effects: {(clear tile_1-3): 0.993, (painted tile_1-3 black): 0.955}
  (paint-up robot1 tile_1-3 tile_0-2 white):
    success: 0.961
    effects: {(clear tile_1-3): 0.984, (painted tile_1-3 white): 0.951}
  (paint-up robot1 tile_1-3 tile_0-3 black):
    success: 0.96
    effects: {(clear tile_1-3): 0.961, (painted tile_1-3 black): 0.973}
  (paint-up robot1 tile_1-3 tile_0-3 white):
    success: 0.99
    effects: {(clear tile_1-3): 0.955, (painted tile_1-3 white): 0.983}
  (paint-up robot1 tile_1-3 tile_1-1 black):
    success: 0.959
    effects: {(clear tile_1-3): 0.988, (painted tile_1-3 black): 0.959}
  (paint-up robot1 tile_1-3 tile_1-1 white):
    success: 0.903
    effects: {(painted tile_1-3 white): 0.975}
  (paint-up robot1 tile_1-3 tile_1-2 black):
    success: 0.979
    effects: {(clear tile_1-3): 0.998, (painted tile_1-3 black): 0.999}
  (paint-up robot1 tile_1-3 tile_1-2 white):
    success: 0.979
    effects: {(clear tile_1-3): 0.972, (painted tile_1-3 white): 0.995}
  (paint-up robot1 tile_1-3 tile_1-3 black):
    success: 0.94
    effects: {(clear tile_1-3): 0.987, (painted tile_1-3 black): 0.962}
  (paint-up robot1 tile_1-3 tile_1-3 white):
    success: 0.959
    effects: {(clear tile_1-3): 0.981, (painted tile_1-3 white): 0.989}
  (paint-up robot1 tile_1-3 tile_2-1 black):
    success: 0.9
    effects: {(clear tile_1-3): 0.968, (painted tile_1-3 black): 0.97}
  (paint-up robot1 tile_1-3 tile_2-1 white):
    success: 0.989
    effects: {(clear tile_1-3): 0.97, (painted tile_1-3 white): 0.967}
  (paint-up robot1 tile_1-3 tile_2-2 black):
    success: 0.937
    effects: {(clear tile_1-3): 0.973, (painted tile_1-3 black): 0.985}
  (paint-up robot1 tile_1-3 tile_2-2 white):
    success: 0.941
    effects: {(clear tile_1-3): 0.974, (painted tile_1-3 white): 0.986}
  (paint-up robot1 tile_1-3 tile_2-3 black):
    success: 0.981
    effects: {(clear tile_1-3): 0.957, (painted tile_1-3 black): 0.959}
  (paint-up robot1 tile_1-3 tile_2-3 white):
    success: 0.932
    effects: {(clear tile_1-3): 0.98, (painted tile_1-3 white): 0.972}
  (paint-up robot1 tile_1-3 tile_3-1 black):
    success: 0.953
    effects: {(clear tile_1-3): 0.973, (painted tile_1-3 black): 0.956}
  (paint-up robot1 tile_1-3 tile_3-1 white):
    success: 0.958
    effects: {(clear tile_1-3): 0.975, (painted tile_1-3 white): 0.992}
  (paint-up robot1 tile_1-3 tile_3-2 black):
    success: 0.954
    effects: {(clear tile_1-3): 0.999}
  (paint-up robot1 tile_1-3 tile_3-2 white):
    success: 0.92
    effects: {(clear tile_1-3): 0.995, (painted tile_1-3 white): 0.989}
  (paint-up robot1 tile_1-3 tile_3-3 black):
    success: 0.942
    effects: {(clear tile_1-3): 0.988, (painted tile_1-3 black): 0.968}
  (paint-up robot1 tile_1-3 tile_3-3 white):
    success: 0.941
    effects: {(clear tile_1-3): 0.989, (painted tile_1-3 white): 0.986}
  (paint-up robot1 tile_2-1 tile_0-1 black):
    success: 0.941
    effects: {(clear tile_2-1): 0.976, (painted tile_2-1 black): 0.966}
  (paint-up robot1 tile_2-1 tile_0-1 white):
    success: 0.962
    effects: {(clear tile_2-1): 0.963, (painted tile_2-1 white): 0.959}
  (paint-up robot1 tile_2-1 tile_0-2 black):
    success: 0.953
    effects: {(clear tile_2-1): 0.987, (painted tile_2-1 black): 0.995}
  (paint-up robot1 tile_2-1 tile_0-2 white):
    success: 0.942
    effects: {(clear tile_2-1): 0.987, (painted tile_2-1 white): 0.984}
  (paint-up robot1 tile_2-1 tile_0-3 black):
    success: 0.974
    effects: {(clear tile_2-1): 0.973, (painted tile_2-1 black): 0.954}
  (paint-up robot1 tile_2-1 tile_0-3 white):
    success: 0.931
    effects: {(clear tile_2-1): 0.983, (painted tile_2-1 white): 0.989}
  (paint-up robot1 tile_2-1 tile_1-1 black):
    success: 0.946
    effects: {(clear tile_2-1): 0.968, (painted tile_2-1 black): 0.973}
  (paint-up robot1 tile_2-1 tile_1-1 white):
    success: 0.939
    effects: {(clear tile_2-1): 0.989, (painted tile_2-1 white): 0.96}
  (paint-up robot1 tile_2-1 tile_1-2 black):
    success: 0.936
    effects: {(clear tile_2-1): 0.994, (painted tile_2-1 black): 0.976}
  (paint-up robot1 tile_2-1 tile_1-2 white):
    success: 0.949
    effects: {(clear tile_2-1): 0.997, (painted tile_2-1 white): 0.951}
  (paint-up robot1 tile_2-1 tile_1-3 black):
    success: 0.938
    effects: {(clear tile_2-1): 0.963, (painted tile_2-1 black): 0.966}
  (paint-up robot1 tile_2-1 tile_1-3 white):
    success: 0.982
    effects: {(clear tile_2-1): 0.956, (painted tile_2-1 white): 0.999}
  (paint-up robot1 tile_2-1 tile_2-1 black):
    success: 0.919
    effects: {(clear tile_2-1): 0.991, (painted tile_2-1 black): 0.986}
  (paint-up robot1 tile_2-1 tile_2-1 white):
    success: 0.952
    effects: {(clear tile_2-1): 0.99, (painted tile_2-1 white): 0.993}
  (paint-up robot1 tile_2-1 tile_2-2 black):
    success: 0.981
    effects: {(clear tile_2-1): 0.965, (painted tile_2-1 black): 0.969}
  (paint-up robot1 tile_2-1 tile_2-2 white):
    success: 0.96
    effects: {(clear tile_2-1): 0.985, (painted tile_2-1 white): 0.975}
  (paint-up robot1 tile_2-1 tile_2-3 black):
    success: 0.942
    effects: {(clear tile_2-1): 0.966, (painted tile_2-1 black): 0.961}
  (paint-up robot1 tile_2-1 tile_2-3 white):
    success: 0.938
    effects: {(clear tile_2-1): 0.959, (painted tile_2-1 white): 0.987}
  (paint-up robot1 tile_2-1 tile_3-1 black):
    success: 0.969
    effects: {(clear tile_2-1): 0.967, (painted tile_2-1 black): 0.959}
  (paint-up robot1 tile_2-1 tile_3-1 white):
    success: 0.966
    effects: {(clear tile_2-1): 0.977, (painted tile_2-1 white): 0.971}
  (paint-up robot1 tile_2-1 tile_3-2 black):
    success: 0.953
    effects: {(clear tile_2-1): 0.998, (painted tile_2-1 black): 0.993}
  (paint-up robot1 tile_2-1 tile_3-2 white):
    success: 0.965
    effects: {(clear tile_2-1): 0.956, (painted tile_2-1 white): 0.997}
  (paint-up robot1 tile_2-1 tile_3-3 black):
    success: 0.976
    effects: {(clear tile_2-1): 0.984, (painted tile_2-1 black): 0.969}
  (paint-up robot1 tile_2-1 tile_3-3 white):
    success: 0.966
    effects: {(clear tile_2-1): 0.972, (painted tile_2-1 white): 0.977}
  (paint-up robot1 tile_2-2 tile_0-1 black):
    success: 0.95
    effects: {(clear tile_2-2): 0.952, (painted tile_2-2 black): 0.99}
  (paint-up robot1 tile_2-2 tile_0-1 white):
    success: 0.987
    effects: {(clear tile_2-2): 0.989, (painted tile_2-2 white): 0.969}
  (paint-up robot1 tile_2-2 tile_0-2 black):
    success: 0.928
    effects: {(clear tile_2-2): 0.966, (painted tile_2-2 black): 0.974}
  (paint-up robot1 tile_2-2 tile_0-2 white):
    success: 0.937
    effects: {(painted tile_2-2 white): 0.954}
  (paint-up robot1 tile_2-2 tile_0-3 black):
    success: 0.924
    effects: {(clear tile_2-2): 0.971, (painted tile_2-2 black): 0.966}
  (paint-up robot1 tile_2-2 tile_0-3 white):
    success: 0.953
    effects: {(clear tile_2-2): 0.967, (painted tile_2-2 white): 0.985}
  (paint-up robot1 tile_2-2 tile_1-1 black):
    success: 0.951
    effects: {(clear tile_2-2): 0.998, (painted tile_2-2 black): 0.963}
  (paint-up robot1 tile_2-2 tile_1-1 white):
    success: 0.909
    effects: {(clear tile_2-2): 0.984, (painted tile_2-2 white): 0.958}
  (paint-up robot1 tile_2-2 tile_1-2 black):
    success: 0.982
    effects: {(clear tile_2-2): 0.993, (painted tile_2-2 black): 0.951}
  (paint-up robot1 tile_2-2 tile_1-2 white):
    success: 0.949
    effects: {(clear tile_2-2): 0.997, (painted tile_2-2 white): 0.98}
  (paint-up robot1 tile_2-2 tile_1-3 black):
    success: 0.917
    effects: {(clear tile_2-2): 0.986, (painted tile_2-2 black): 0.988}
  (paint-up robot1 tile_2-2 tile_1-3 white):
    success: 0.986
    effects: {(clear tile_2-2): 0.967, (painted tile_2-2 white): 0.981}
  (paint-up robot1 tile_2-2 tile_2-1 black):
    success: 0.977
    effects: {(clear tile_2-2): 0.958, (painted tile_2-2 black): 0.959}
  (paint-up robot1 tile_2-2 tile_2-1 white):
    success: 0.901
    effects: {(clear tile_2-2): 0.963, (painted tile_2-2 white): 0.98}
  (paint-up robot1 tile_2-2 tile_2-2 black):
    success: 0.959
    effects: {(clear tile_2-2): 0.99, (painted tile_2-2 black): 0.987}
  (paint-up robot1 tile_2-2 tile_2-2 white):
    success: 0.942
    effects: {(painted tile_2-2 white): 0.958}
  (paint-up robot1 tile_2-2 tile_2-3 black):
    success: 0.97
    effects: {(clear tile_2-2): 0.954, (painted tile_2-2 black): 0.983}
  (paint-up robot1 tile_2-2 tile_2-3 white):
    success: 0.962
    effects: {(clear tile_2-2): 0.976, (painted tile_2-2 white): 0.995}
  (paint-up robot1 tile_2-2 tile_3-1 black):
    success: 0.912
    effects: {(clear tile_2-2): 0.998, (painted tile_2-2 black): 0.972}
  (paint-up robot1 tile_2-2 tile_3-1 white):
    success: 0.958
    effects: {(clear tile_2-2): 0.972, (painted tile_2-2 white): 0.989}
  (paint-up robot1 tile_2-2 tile_3-2 black):
    success: 0.955
    effects: {(clear tile_2-2): 0.972, (painted tile_2-2 black): 0.971}
  (paint-up robot1 tile_2-2 tile_3-2 white):
    success: 0.935
    effects: {(clear tile_2-2): 0.999, (painted tile_2-2 white): 0.997}
  (paint-up robot1 tile_2-2 tile_3-3 black):
    success: 0.982
    effects: {(clear tile_2-2): 0.996, (painted tile_2-2 black): 0.995}
  (paint-up robot1 tile_2-2 tile_3-3 white):
    success: 0.91
    effects: {(clear tile_2-2): 0.963, (painted tile_2-2 white): 0.969}
  (paint-up robot1 tile_2-3 tile_0-1 black):
    success: 0.95
    effects: {(clear tile_2-3): 0.956, (painted tile_2-3 black): 0.962}
  (paint-up robot1 tile_2-3 tile_0-1 white):
    success: 0.973
    effects: {(clear tile_2-3): 0.97, (painted tile_2-3 white): 0.987}
  (paint-up robot1 tile_2-3 tile_0-2 black):
    success: 0.972
    effects: {(clear tile_2-3): 0.97, (painted tile_2-3 black): 0.996}
  (paint-up robot1 tile_2-3 tile_0-2 white):
    success: 0.952
    effects: {(clear tile_2-3): 0.966, (painted tile_2-3 white): 0.981}
  (paint-up robot1 tile_2-3 tile_0-3 black):
    success: 0.974
    effects: {(clear tile_2-3): 0.97, (painted tile_2-3 black): 0.999}
  (paint-up robot1 tile_2-3 tile_0-3 white):
    success: 0.923
    effects: {(clear tile_2-3): 0.995, (painted tile_2-3 white): 0.971}
  (paint-up robot1 tile_2-3 tile_1-1 black):
    success: 0.908
    effects: {(clear tile_2-3): 0.978, (painted tile_2-3 black): 0.976}
  (paint-up robot1 tile_2-3 tile_1-1 white):
    success: 0.951
    effects: {(clear tile_2-3): 0.982, (painted tile_2-3 white): 0.969}
  (paint-up robot1 tile_2-3 tile_1-2 black):
    success: 0.972
    effects: {(clear tile_2-3): 0.989, (painted tile_2-3 black): 0.957}
  (paint-up robot1 tile_2-3 tile_1-2 white):
    success: 0.924
    effects: {(clear tile_2-3): 0.985, (painted tile_2-3 white): 0.969}
  (paint-up robot1 tile_2-3 tile_1-3 black):
    success: 0.94
    effects: {(clear tile_2-3): 0.979, (painted tile_2-3 black): 0.987}
  (paint-up robot1 tile_2-3 tile_1-3 white):
    success: 0.966
    effects: {(clear tile_2-3): 0.962, (painted tile_2-3 white): 0.974}
  (paint-up robot1 tile_2-3 tile_2-1 black):
    success: 0.981
    effects: {(clear tile_2-3): 0.987, (painted tile_2-3 black): 0.976}
  (paint-up robot1 tile_2-3 tile_2-1 white):
    success: 0.939
    effects: {(clear tile_2-3): 0.97, (painted tile_2-3 white): 0.993}
  (paint-up robot1 tile_2-3 tile_2-2 black):
    success: 0.957
    effects: {(clear tile_2-3): 0.998, (painted tile_2-3 black): 0.983}
  (paint-up robot1 tile_2-3 tile_2-2 white):
    success: 0.97
    effects: {(clear tile_2-3): 0.992, (painted tile_2-3 white): 0.975}
  (paint-up robot1 tile_2-3 tile_2-3 black):
    success: 0.967
    effects: {(clear tile_2-3): 0.953, (painted tile_2-3 black): 0.998}
  (paint-up robot1 tile_2-3 tile_2-3 white):
    success: 0.926
    effects: {(clear tile_2-3): 0.972, (painted tile_2-3 white): 0.971}
  (paint-up robot1 tile_2-3 tile_3-1 black):
    success: 0.96
    effects: {(clear tile_2-3): 0.999, (painted tile_2-3 black): 0.978}
  (paint-up robot1 tile_2-3 tile_3-1 white):
    success: 0.943
    effects: {(clear tile_2-3): 0.96, (painted tile_2-3 white): 0.964}
  (paint-up robot1 tile_2-3 tile_3-2 black):
    success: 0.918
    effects: {(clear tile_2-3): 0.974, (painted tile_2-3 black): 0.97}
  (paint-up robot1 tile_2-3 tile_3-2 white):
    success: 0.952
    effects: {(clear tile_2-3): 0.992, (painted tile_2-3 white): 0.956}
  (paint-up robot1 tile_2-3 tile_3-3 black):
    success: 0.953
    effects: {(clear tile_2-3): 0.958, (painted tile_2-3 black): 0.965}
  (paint-up robot1 tile_2-3 tile_3-3 white):
    success: 0.942
    effects: {(clear tile_2-3): 0.991, (painted tile_2-3 white): 0.992}
  (paint-up robot1 tile_3-1 tile_0-1 black):
    success: 0.952
    effects: {(clear tile_3-1): 0.956, (painted tile_3-1 black): 0.976}
  (paint-up robot1 tile_3-1 tile_0-1 white):
    success: 0.98
    effects: {(clear tile_3-1): 0.967, (painted tile_3-1 white): 0.966}
  (paint-up robot1 tile_3-1 tile_0-2 black):
    success: 0.963
    effects: {(clear tile_3-1): 0.976, (painted tile_3-1 black): 0.99}
  (paint-up robot1 tile_3-1 tile_0-2 white):
    success: 0.914
    effects: {(clear tile_3-1): 0.993, (painted tile_3-1 white): 0.984}
  (paint-up robot1 tile_3-1 tile_0-3 black):
    success: 0.936
    effects: {(clear tile_3-1): 0.999, (painted tile_3-1 black): 0.961}
  (paint-up robot1 tile_3-1 tile_0-3 white):
    success: 0.912
    effects: {(clear tile_3-1): 0.965, (painted tile_3-1 white): 0.981}
  (paint-up robot1 tile_3-1 tile_1-1 black):
    success: 0.981
    effects: {(clear tile_3-1): 0.973, (painted tile_3-1 black): 0.995}
  (paint-up robot1 tile_3-1 tile_1-1 white):
    success: 0.953
    effects: {(clear tile_3-1): 0.973, (painted tile_3-1 white): 0.986}
  (paint-up robot1 tile_3-1 tile_1-2 black):
    success: 0.962
    effects: {(clear tile_3-1): 0.984, (painted tile_3-1 black): 0.98}
  (paint-up robot1 tile_3-1 tile_1-2 white):
    success: 0.951
    effects: {(clear tile_3-1): 0.982, (painted tile_3-1 white): 0.97}
  (paint-up robot1 tile_3-1 tile_1-3 black):
    success: 0.908
    effects: {(clear tile_3-1): 0.982, (painted tile_3-1 black): 0.973}
  (paint-up robot1 tile_3-1 tile_1-3 white):
    success: 0.95
    effects: {(clear tile_3-1): 0.985}
  (paint-up robot1 tile_3-1 tile_2-1 black):
    success: 0.909
    effects: {(clear tile_3-1): 0.998, (painted tile_3-1 black): 0.956}
  (paint-up robot1 tile_3-1 tile_2-1 white):
    success: 0.962
    effects: {(clear tile_3-1): 0.974, (painted tile_3-1 white): 0.96}
  (paint-up robot1 tile_3-1 tile_2-2 black):
    success: 0.986
    effects: {(clear tile_3-1): 0.991, (painted tile_3-1 black): 0.963}
  (paint-up robot1 tile_3-1 tile_2-2 white):
    success: 0.936
    effects: {(clear tile_3-1): 0.974, (painted tile_3-1 white): 0.995}
  (paint-up robot1 tile_3-1 tile_2-3 black):
    success: 0.909
    effects: {(clear tile_3-1): 0.951, (painted tile_3-1 black): 0.976}
  (paint-up robot1 tile_3-1 tile_2-3 white):
    success: 0.969
    effects: {(clear tile_3-1): 0.996, (painted tile_3-1 white): 0.97}
  (paint-up robot1 tile_3-1 tile_3-1 black):
    success: 0.955
    effects: {(clear tile_3-1): 0.968, (painted tile_3-1 black): 0.984}
  (paint-up robot1 tile_3-1 tile_3-1 white):
    success: 0.971
    effects: {(clear tile_3-1): 0.963, (painted tile_3-1 white): 0.951}
  (paint-up robot1 tile_3-1 tile_3-2 black):
    success: 0.902
    effects: {(clear tile_3-1): 0.973, (painted tile_3-1 black): 0.982}
  (paint-up robot1 tile_3-1 tile_3-2 white):
    success: 0.932
    effects: {(clear tile_3-1): 0.959, (painted tile_3-1 white): 0.978}
  (paint-up robot1 tile_3-1 tile_3-3 black):
    success: 0.979
    effects: {(clear tile_3-1): 0.964, (painted tile_3-1 black): 0.981}
  (paint-up robot1 tile_3-1 tile_3-3 white):
    success: 0.954
    effects: {(clear tile_3-1): 0.988, (painted tile_3-1 white): 0.953}
  (paint-up robot1 tile_3-2 tile_0-1 black):
    success: 0.984
    effects: {(clear tile_3-2): 0.965, (painted tile_3-2 black): 0.975}
  (paint-up robot1 tile_3-2 tile_0-1 white):
    success: 0.984
    effects: {(clear tile_3-2): 0.98, (painted tile_3-2 white): 0.971}
  (paint-up robot1 tile_3-2 tile_0-2 black):
    success: 0.931
    effects: {(clear tile_3-2): 0.995, (painted tile_3-2 black): 0.984}
  (paint-up robot1 tile_3-2 tile_0-2 white):
    success: 0.984
    effects: {(clear tile_3-2): 0.983, (painted tile_3-2 white): 0.956}
  (paint-up robot1 tile_3-2 tile_0-3 black):
    success: 0.951
    effects: {(clear tile_3-2): 0.952, (painted tile_3-2 black): 0.963}
  (paint-up robot1 tile_3-2 tile_0-3 white):
    success: 0.91
    effects: {(clear tile_3-2): 0.97, (painted tile_3-2 white): 0.97}
  (paint-up robot1 tile_3-2 tile_1-1 black):
    success: 0.941
    effects: {(clear tile_3-2): 0.986, (painted tile_3-2 black): 0.996}
  (paint-up robot1 tile_3-2 tile_1-1 white):
    success: 0.941
    effects: {(clear tile_3-2): 0.959, (painted tile_3-2 white): 0.953}
  (paint-up robot1 tile_3-2 tile_1-2 black):
    success: 0.93
    effects: {(clear tile_3-2): 0.957, (painted tile_3-2 black): 0.989}
  (paint-up robot1 tile_3-2 tile_1-2 white):
    success: 0.952
    effects: {(clear tile_3-2): 0.967, (painted tile_3-2 white): 0.985}
  (paint-up robot1 tile_3-2 tile_1-3 black):
    success: 0.97
    effects: {(clear tile_3-2): 0.999, (painted tile_3-2 black): 0.982}
  (paint-up robot1 tile_3-2 tile_1-3 white):
    success: 0.925
    effects: {(clear tile_3-2): 0.977, (painted tile_3-2 white): 0.964}
  (paint-up robot1 tile_3-2 tile_2-1 black):
    success: 0.94
    effects: {(clear tile_3-2): 0.968, (painted tile_3-2 black): 0.983}
  (paint-up robot1 tile_3-2 tile_2-1 white):
    success: 0.963
    effects: {(clear tile_3-2): 0.977, (painted tile_3-2 white): 0.977}
  (paint-up robot1 tile_3-2 tile_2-2 black):
    success: 0.963
    effects: {(clear tile_3-2): 0.967, (painted tile_3-2 black): 0.956}
  (paint-up robot1 tile_3-2 tile_2-2 white):
    success: 0.937
    effects: {(clear tile_3-2): 0.96, (painted tile_3-2 white): 0.972}
  (paint-up robot1 tile_3-2 tile_2-3 black):
    success: 0.957
    effects: {(clear tile_3-2): 0.987, (painted tile_3-2 black): 0.974}
  (paint-up robot1 tile_3-2 tile_2-3 white):
    success: 0.902
    effects: {(clear tile_3-2): 0.956, (painted tile_3-2 white): 0.995}
  (paint-up robot1 tile_3-2 tile_3-1 black):
    success: 0.92
    effects: {(clear tile_3-2): 0.993, (painted tile_3-2 black): 0.973}
  (paint-up robot1 tile_3-2 tile_3-1 white):
    success: 0.911
    effects: {(clear tile_3-2): 0.953, (painted tile_3-2 white): 0.972}
  (paint-up robot1 tile_3-2 tile_3-2 black):
    success: 0.977
    effects: {(clear tile_3-2): 0.998, (painted tile_3-2 black): 0.984}
  (paint-up robot1 tile_3-2 tile_3-2 white):
    success: 0.972
    effects: {(clear tile_3-2): 0.957, (painted tile_3-2 white): 0.959}
  (paint-up robot1 tile_3-2 tile_3-3 black):
    success: 0.913
    effects: {(clear tile_3-2): 0.999, (painted tile_3-2 black): 0.956}
  (paint-up robot1 tile_3-2 tile_3-3 white):
    success: 0.903
    effects: {(clear tile_3-2): 0.959, (painted tile_3-2 white): 0.993}
  (paint-up robot1 tile_3-3 tile_0-1 black):
    success: 0.926
    effects: {(clear tile_3-3): 0.955, (painted tile_3-3 black): 0.963}
  (paint-up robot1 tile_3-3 tile_0-1 white):
    success: 0.928
    effects: {(clear tile_3-3): 0.962, (painted tile_3-3 white): 0.977}
  (paint-up robot1 tile_3-3 tile_0-2 black):
    success: 0.947
    effects: {(clear tile_3-3): 0.96, (painted tile_3-3 black): 0.997}
  (paint-up robot1 tile_3-3 tile_0-2 white):
    success: 0.952
    effects: {(clear tile_3-3): 0.98, (painted tile_3-3 white): 0.97}
  (paint-up robot1 tile_3-3 tile_0-3 black):
    success: 0.972
    effects: {(clear tile_3-3): 0.968, (painted tile_3-3 black): 0.989}
  (paint-up robot1 tile_3-3 tile_0-3 white):
    success: 0.917
    effects: {(clear tile_3-3): 0.993, (painted tile_3-3 white): 0.959}
  (paint-up robot1 tile_3-3 tile_1-1 black):
    success: 0.942
    effects: {(clear tile_3-3): 0.983, (painted tile_3-3 black): 0.991}
  (paint-up robot1 tile_3-3 tile_1-1 white):
    success: 0.927
    effects: {(clear tile_3-3): 0.959, (painted tile_3-3 white): 0.991}
  (paint-up robot1 tile_3-3 tile_1-2 black):
    success: 0.922
    effects: {(clear tile_3-3): 0.976, (painted tile_3-3 black): 0.983}
  (paint-up robot1 tile_3-3 tile_1-2 white):
    success: 0.954
    effects: {(clear tile_3-3): 0.979, (painted tile_3-3 white): 0.958}
  (paint-up robot1 tile_3-3 tile_1-3 black):
    success: 0.951
    effects: {(clear tile_3-3): 0.98, (painted tile_3-3 black): 0.968}
  (paint-up robot1 tile_3-3 tile_1-3 white):
    success: 0.99
    effects: {(clear tile_3-3): 0.964, (painted tile_3-3 white): 0.975}
  (paint-up robot1 tile_3-3 tile_2-1 black):
    success: 0.928
    effects: {(clear tile_3-3): 0.958, (painted tile_3-3 black): 0.951}
  (paint-up robot1 tile_3-3 tile_2-1 white):
    success: 0.95
    effects: {(clear tile_3-3): 0.967, (painted tile_3-3 white): 0.995}
  (paint-up robot1 tile_3-3 tile_2-2 black):
    success: 0.948
    effects: {(clear tile_3-3): 0.997, (painted tile_3-3 black): 0.987}
  (paint-up robot1 tile_3-3 tile_2-2 white):
    success: 0.986
    effects: {(clear tile_3-3): 0.967, (painted tile_3-3 white): 0.998}
  (paint-up robot1 tile_3-3 tile_2-3 black):
    success: 0.989
    effects: {(clear tile_3-3): 0.97, (painted tile_3-3 black): 0.975}
  (paint-up robot1 tile_3-3 tile_2-3 white):
    success: 0.924
    effects: {(clear tile_3-3): 0.979, (painted tile_3-3 white): 0.966}
  (paint-up robot1 tile_3-3 tile_3-1 black):
    success: 0.917
    effects: {(clear tile_3-3): 0.992, (painted tile_3-3 black): 0.965}
  (paint-up robot1 tile_3-3 tile_3-1 white):
    success: 0.901
    effects: {(clear tile_3-3): 0.983, (painted tile_3-3 white): 0.966}
  (paint-up robot1 tile_3-3 tile_3-2 black):
    success: 0.954
    effects: {(clear tile_3-3): 0.983, (painted tile_3-3 black): 0.982}
  (paint-up robot1 tile_3-3 tile_3-2 white):
    success: 0.914
    effects: {(clear tile_3-3): 0.962, (painted tile_3-3 white): 0.956}
  (paint-up robot1 tile_3-3 tile_3-3 black):
    success: 0.95
    effects: {(clear tile_3-3): 0.987, (painted tile_3-3 black): 0.97}
  (paint-up robot1 tile_3-3 tile_3-3 white):
    success: 0.928
    effects: {(clear tile_3-3): 0.981, (painted tile_3-3 white): 0.963}
  (paint-up robot2 tile_0-1 tile_0-1 black):
    success: 0.989
    effects: {(clear tile_0-1): 0.99, (painted tile_0-1 black): 0.969}
  (paint-up robot2 tile_0-1 tile_0-1 white):
    success: 0.959
    effects: {(clear tile_0-1): 0.984, (painted tile_0-1 white): 0.997}
  (paint-up robot2 tile_0-1 tile_0-2 black):
    success: 0.959
    effects: {(clear tile_0-1): 0.994, (painted tile_0-1 black): 0.984}
  (paint-up robot2 tile_0-1 tile_0-2 white):
    success: 0.973
    effects: {(clear tile_0-1): 0.951, (painted tile_0-1 white): 0.959}
  (paint-up robot2 tile_0-1 tile_0-3 black):
    success: 0.909
    effects: {(clear tile_0-1): 0.963, (painted tile_0-1 black): 0.997}
  (paint-up robot2 tile_0-1 tile_0-3 white):
    success: 0.973
    effects: {(clear tile_0-1): 0.982, (painted tile_0-1 white): 0.978}
  (paint-up robot2 tile_0-1 tile_1-1 black):
    success: 0.951
    effects: {(clear tile_0-1): 0.998, (painted tile_0-1 black): 0.998}
  (paint-up robot2 tile_0-1 tile_1-1 white):
    success: 0.986
    effects: {(clear tile_0-1): 0.976, (painted tile_0-1 white): 0.975}
  (paint-up robot2 tile_0-1 tile_1-2 black):
    success: 0.914
    effects: {(clear tile_0-1): 0.988, (painted tile_0-1 black): 0.999}
  (paint-up robot2 tile_0-1 tile_1-2 white):
    success: 0.92
    effects: {(clear tile_0-1): 0.952, (painted tile_0-1 white): 0.972}
  (paint-up robot2 tile_0-1 tile_1-3 black):
    success: 0.989
    effects: {(clear tile_0-1): 0.989, (painted tile_0-1 black): 0.984}
  (paint-up robot2 tile_0-1 tile_1-3 white):
    success: 0.949
    effects: {(painted tile_0-1 white): 0.957}
  (paint-up robot2 tile_0-1 tile_2-1 black):
    success: 0.984
    effects: {(clear tile_0-1): 0.954, (painted tile_0-1 black): 0.986}
  (paint-up robot2 tile_0-1 tile_2-1 white):
    success: 0.945
    effects: {(clear tile_0-1): 0.993, (painted tile_0-1 white): 0.978}
  (paint-up robot2 tile_0-1 tile_2-2 black):
    success: 0.949
    effects: {(clear tile_0-1): 0.974, (painted tile_0-1 black): 0.979}
  (paint-up robot2 tile_0-1 tile_2-2 white):
    success: 0.928
    effects: {(clear tile_0-1): 0.996, (painted tile_0-1 white): 0.955}
  (paint-up robot2 tile_0-1 tile_2-3 black):
    success: 0.96
    effects: {(clear tile_0-1): 0.959, (painted tile_0-1 black): 0.965}
  (paint-up robot2 tile_0-1 tile_2-3 white):
    success: 0.983
    effects: {(clear tile_0-1): 0.964, (painted tile_0-1 white): 0.963}
  (paint-up robot2 tile_0-1 tile_3-1 black):
    success: 0.916
    effects: {(clear tile_0-1): 0.991, (painted tile_0-1 black): 0.961}
  (paint-up robot2 tile_0-1 tile_3-1 white):
    success: 0.944
    effects: {(clear tile_0-1): 0.962, (painted tile_0-1 white): 0.986}
  (paint-up robot2 tile_0-1 tile_3-2 black):
    success: 0.99
    effects: {(clear tile_0-1): 0.955, (painted tile_0-1 black): 0.984}
  (paint-up robot2 tile_0-1 tile_3-2 white):
    success: 0.968
    effects: {(clear tile_0-1): 0.984, (painted tile_0-1 white): 0.992}
  (paint-up robot2 tile_0-1 tile_3-3 black):
    success: 0.9
    effects: {(clear tile_0-1): 0.977, (painted tile_0-1 black): 0.967}
  (paint-up robot2 tile_0-1 tile_3-3 white):
    success: 0.947
    effects: {(clear tile_0-1): 0.985, (painted tile_0-1 white): 0.959}
  (paint-up robot2 tile_0-2 tile_0-1 black):
    success: 0.918
    effects: {(clear tile_0-2): 0.989, (painted tile_0-2 black): 0.953}
  (paint-up robot2 tile_0-2 tile_0-1 white):
    success: 0.985
    effects: {(clear tile_0-2): 0.967, (painted tile_0-2 white): 0.984}
  (paint-up robot2 tile_0-2 tile_0-2 black):
    success: 0.914
    effects: {(clear tile_0-2): 0.977, (painted tile_0-2 black): 0.966}
  (paint-up robot2 tile_0-2 tile_0-2 white):
    success: 0.984
    effects: {(clear tile_0-2): 0.95, (painted tile_0-2 white): 0.955}
  (paint-up robot2 tile_0-2 tile_0-3 black):
    success: 0.937
    effects: {(clear tile_0-2): 0.966, (painted tile_0-2 black): 0.992}
  (paint-up robot2 tile_0-2 tile_0-3 white):
    success: 0.958
    effects: {(clear tile_0-2): 0.99, (painted tile_0-2 white): 0.98}
  (paint-up robot2 tile_0-2 tile_1-1 black):
    success: 0.902
    effects: {(clear tile_0-2): 0.956, (painted tile_0-2 black): 0.992}
  (paint-up robot2 tile_0-2 tile_1-1 white):
    success: 0.955
    effects: {(clear tile_0-2): 0.981, (painted tile_0-2 white): 0.954}
  (paint-up robot2 tile_0-2 tile_1-2 black):
    success: 0.95
    effects: {(clear tile_0-2): 0.984, (painted tile_0-2 black): 0.958}
  (paint-up robot2 tile_0-2 tile_1-2 white):
    success: 0.912
    effects: {(clear tile_0-2): 0.977, (painted tile_0-2 white): 0.981}
  (paint-up robot2 tile_0-2 tile_1-3 black):
    success: 0.953
    effects: {(clear tile_0-2): 0.961, (painted tile_0-2 black): 0.978}
  (paint-up robot2 tile_0-2 tile_1-3 white):
    success: 0.967
    effects: {(clear tile_0-2): 0.955, (painted tile_0-2 white): 0.973}
  (paint-up robot2 tile_0-2 tile_2-1 black):
    success: 0.941
    effects: {(clear tile_0-2): 0.972, (painted tile_0-2 black): 0.98}
  (paint-up robot2 tile_0-2 tile_2-1 white):
    success: 0.94
    effects: {(clear tile_0-2): 0.986, (painted tile_0-2 white): 0.963}
  (paint-up robot2 tile_0-2 tile_2-2 black):
    success: 0.973
    effects: {(clear tile_0-2): 0.984, (painted tile_0-2 black): 0.988}
  (paint-up robot2 tile_0-2 tile_2-2 white):
    success: 0.924
    effects: {(clear tile_0-2): 0.977, (painted tile_0-2 white): 0.978}
  (paint-up robot2 tile_0-2 tile_2-3 black):
    success: 0.915
    effects: {(clear tile_0-2): 0.987, (painted tile_0-2 black): 0.997}
  (paint-up robot2 tile_0-2 tile_2-3 white):
    success: 0.971
    effects: {(clear tile_0-2): 0.962, (painted tile_0-2 white): 0.964}
  (paint-up robot2 tile_0-2 tile_3-1 black):
    success: 0.973
    effects: {(clear tile_0-2): 0.964, (painted tile_0-2 black): 0.998}
  (paint-up robot2 tile_0-2 tile_3-1 white):
    success: 0.968
    effects: {(clear tile_0-2): 0.983, (painted tile_0-2 white): 0.972}
  (paint-up robot2 tile_0-2 tile_3-2 black):
    success: 0.978
    effects: {(clear tile_0-2): 0.955, (painted tile_0-2 black): 0.951}
  (paint-up robot2 tile_0-2 tile_3-2 white):
    success: 0.922
    effects: {(clear tile_0-2): 0.97, (painted tile_0-2 white): 0.98}
  (paint-up robot2 tile_0-2 tile_3-3 black):
    success: 0.94
    effects: {(clear tile_0-2): 0.977, (painted tile_0-2 black): 0.984}
  (paint-up robot2 tile_0-2 tile_3-3 white):
    success: 0.979
    effects: {(clear tile_0-2): 0.989, (painted tile_0-2 white): 0.953}
  (paint-up robot2 tile_0-3 tile_0-1 black):
    success: 0.947
    effects: {(clear tile_0-3): 0.976, (painted tile_0-3 black): 0.966}
  (paint-up robot2 tile_0-3 tile_0-1 white):
    success: 0.973
    effects: {(clear tile_0-3): 0.987, (painted tile_0-3 white): 0.997}
  (paint-up robot2 tile_0-3 tile_0-2 black):
    success: 0.923
    effects: {(clear tile_0-3): 0.989, (painted tile_0-3 black): 0.959}
  (paint-up robot2 tile_0-3 tile_0-2 white):
    success: 0.967
    effects: {(clear tile_0-3): 0.974, (painted tile_0-3 white): 0.995}
  (paint-up robot2 tile_0-3 tile_0-3 black):
    success: 0.94
    effects: {(clear tile_0-3): 0.978, (painted tile_0-3 black): 0.955}
  (paint-up robot2 tile_0-3 tile_0-3 white):
    success: 0.925
    effects: {(clear tile_0-3): 0.953, (painted tile_0-3 white): 0.968}
  (paint-up robot2 tile_0-3 tile_1-1 black):
    success: 0.976
    effects: {(clear tile_0-3): 0.979, (painted tile_0-3 black): 0.955}
  (paint-up robot2 tile_0-3 tile_1-1 white):
    success: 0.944
    effects: {(clear tile_0-3): 0.975, (painted tile_0-3 white): 0.965}
  (paint-up robot2 tile_0-3 tile_1-2 black):
    success: 0.933
    effects: {(clear tile_0-3): 0.951, (painted tile_0-3 black): 0.982}
  (paint-up robot2 tile_0-3 tile_1-2 white):
    success: 0.92
    effects: {(clear tile_0-3): 0.997, (painted tile_0-3 white): 0.958}
  (paint-up robot2 tile_0-3 tile_1-3 black):
    success: 0.911
    effects: {(clear tile_0-3): 0.986, (painted tile_0-3 black): 0.993}
  (paint-up robot2 tile_0-3 tile_1-3 white):
    success: 0.956
    effects: {(clear tile_0-3): 0.981, (painted tile_0-3 white): 0.967}
  (paint-up robot2 tile_0-3 tile_2-1 black):
    success: 0.917
    effects: {(clear tile_0-3): 0.968, (painted tile_0-3 black): 0.983}
  (paint-up robot2 tile_0-3 tile_2-1 white):
    success: 0.965
    effects: {(clear tile_0-3): 0.968, (painted tile_0-3 white): 0.993}
  (paint-up robot2 tile_0-3 tile_2-2 black):
    success: 0.986
    effects: {(clear tile_0-3): 0.991, (painted tile_0-3 black): 0.988}
  (paint-up robot2 tile_0-3 tile_2-2 white):
    success: 0.933
    effects: {(clear tile_0-3): 0.951, (painted tile_0-3 white): 0.997}
  (paint-up robot2 tile_0-3 tile_2-3 black):
    success: 0.965
    effects: {(clear tile_0-3): 0.99, (painted tile_0-3 black): 0.997}
  (paint-up robot2 tile_0-3 tile_2-3 white):
    success: 0.971
    effects: {(clear tile_0-3): 0.997, (painted tile_0-3 white): 0.993}
  (paint-up robot2 tile_0-3 tile_3-1 black):
    success: 0.914
    effects: {(clear tile_0-3): 0.993, (painted tile_0-3 black): 0.985}
  (paint-up robot2 tile_0-3 tile_3-1 white):
    success: 0.99
    effects: {(clear tile_0-3): 0.994, (painted tile_0-3 white): 0.95}
  (paint-up robot2 tile_0-3 tile_3-2 black):
    success: 0.911
    effects: {(clear tile_0-3): 0.997, (painted tile_0-3 black): 0.988}
  (paint-up robot2 tile_0-3 tile_3-2 white):
    success: 0.904
    effects: {(clear tile_0-3): 0.955, (painted tile_0-3 white): 0.967}
  (paint-up robot2 tile_0-3 tile_3-3 black):
    success: 0.951
    effects: {(clear tile_0-3): 0.953, (painted tile_0-3 black): 0.954}
  (paint-up robot2 tile_0-3 tile_3-3 white):
    success: 0.909
    effects: {(clear tile_0-3): 0.978, (painted tile_0-3 white): 0.958}
  (paint-up robot2 tile_1-1 tile_0-1 black):
    success: 0.961
    effects: {(clear tile_1-1): 0.977, (painted tile_1-1 black): 0.997}
  (paint-up robot2 tile_1-1 tile_0-1 white):
    success: 0.901
    effects: {(clear tile_1-1): 0.972, (painted tile_1-1 white): 0.962}
  (paint-up robot2 tile_1-1 tile_0-2 black):
    success: 0.972
    effects: {(clear tile_1-1): 0.977, (painted tile_1-1 black): 0.963}
  (paint-up robot2 tile_1-1 tile_0-2 white):
    success: 0.95
    effects: {(clear tile_1-1): 0.996, (painted tile_1-1 white): 0.984}
  (paint-up robot2 tile_1-1 tile_0-3 black):
    success: 0.937
    effects: {(clear tile_1-1): 0.966, (painted tile_1-1 black): 0.99}
  (paint-up robot2 tile_1-1 tile_0-3 white):
    success: 0.917
    effects: {(clear tile_1-1): 0.969, (painted tile_1-1 white): 0.984}
  (paint-up robot2 tile_1-1 tile_1-1 black):
    success: 0.905
    effects: {(clear tile_1-1): 0.963, (painted tile_1-1 black): 0.989}
  (paint-up robot2 tile_1-1 tile_1-1 white):
    success: 0.979
    effects: {(clear tile_1-1): 0.99, (painted tile_1-1 white): 0.991}
  (paint-up robot2 tile_1-1 tile_1-2 black):
    success: 0.934
    effects: {(clear tile_1-1): 0.988, (painted tile_1-1 black): 0.972}
  (paint-up robot2 tile_1-1 tile_1-2 white):
    success: 0.901
    effects: {(clear tile_1-1): 0.989, (painted tile_1-1 white): 0.983}
  (paint-up robot2 tile_1-1 tile_1-3 black):
    success: 0.902
    effects: {(clear tile_1-1): 0.966, (painted tile_1-1 black): 0.96}
  (paint-up robot2 tile_1-1 tile_1-3 white):
    success: 0.914
    effects: {(clear tile_1-1): 0.958, (painted tile_1-1 white): 0.956}
  (paint-up robot2 tile_1-1 tile_2-1 black):
    success: 0.922
    effects: {(clear tile_1-1): 0.985, (painted tile_1-1 black): 0.985}
  (paint-up robot2 tile_1-1 tile_2-1 white):
    success: 0.941
    effects: {(clear tile_1-1): 0.972, (painted tile_1-1 white): 0.956}
  (paint-up robot2 tile_1-1 tile_2-2 black):
    success: 0.936
    effects: {(clear tile_1-1): 0.983, (painted tile_1-1 black): 0.993}
  (paint-up robot2 tile_1-1 tile_2-2 white):
    success: 0.906
    effects: {(clear tile_1-1): 0.953, (painted tile_1-1 white): 0.953}
  (paint-up robot2 tile_1-1 tile_2-3 black):
    success: 0.959
    effects: {(clear tile_1-1): 0.961, (painted tile_1-1 black): 0.994}
  (paint-up robot2 tile_1-1 tile_2-3 white):
    success: 0.936
    effects: {(clear tile_1-1): 0.963, (painted tile_1-1 white): 0.971}
  (paint-up robot2 tile_1-1 tile_3-1 black):
    success: 0.924
    effects: {(clear tile_1-1): 0.977, (painted tile_1-1 black): 0.953}
  (paint-up robot2 tile_1-1 tile_3-1 white):
    success: 0.977
    effects: {(clear tile_1-1): 0.953, (painted tile_1-1 white): 0.963}
  (paint-up robot2 tile_1-1 tile_3-2 black):
    success: 0.946
    effects: {(clear tile_1-1): 0.978, (painted tile_1-1 black): 0.996}
  (paint-up robot2 tile_1-1 tile_3-2 white):
    success: 0.933
    effects: {(clear tile_1-1): 0.965, (painted tile_1-1 white): 0.998}
  (paint-up robot2 tile_1-1 tile_3-3 black):
    success: 0.964
    effects: {(clear tile_1-1): 0.992, (painted tile_1-1 black): 0.984}
  (paint-up robot2 tile_1-1 tile_3-3 white):
    success: 0.961
    effects: {(clear tile_1-1): 0.974, (painted tile_1-1 white): 0.992}
  (paint-up robot2 tile_1-2 tile_0-1 black):
    success: 0.911
    effects: {(clear tile_1-2): 0.993, (painted tile_1-2 black): 0.986}
  (paint-up robot2 tile_1-2 tile_0-1 white):
    success: 0.959
    effects: {(clear tile_1-2): 0.961, (painted tile_1-2 white): 0.982}
  (paint-up robot2 tile_1-2 tile_0-2 black):
    success: 0.93
    effects: {(clear tile_1-2): 0.976, (painted tile_1-2 black): 0.97}
  (paint-up robot2 tile_1-2 tile_0-2 white):
    success: 0.979
    effects: {(clear tile_1-2): 0.964, (painted tile_1-2 white): 0.963}
  (paint-up robot2 tile_1-2 tile_0-3 black):
    success: 0.935
    effects: {(clear tile_1-2): 0.974, (painted tile_1-2 black): 0.985}
  (paint-up robot2 tile_1-2 tile_0-3 white):
    success: 0.95
    effects: {(clear tile_1-2): 0.982, (painted tile_1-2 white): 0.995}
  (paint-up robot2 tile_1-2 tile_1-1 black):
    success: 0.97
    effects: {(clear tile_1-2): 0.995, (painted tile_1-2 black): 0.986}
  (paint-up robot2 tile_1-2 tile_1-1 white):
    success: 0.904
    effects: {(clear tile_1-2): 0.999, (painted tile_1-2 white): 0.969}
  (paint-up robot2 tile_1-2 tile_1-2 black):
    success: 0.932
    effects: {(clear tile_1-2): 0.997, (painted tile_1-2 black): 0.99}
  (paint-up robot2 tile_1-2 tile_1-2 white):
    success: 0.944
    effects: {(clear tile_1-2): 0.956, (painted tile_1-2 white): 0.981}
  (paint-up robot2 tile_1-2 tile_1-3 black):
    success: 0.971
    effects: {(clear tile_1-2): 0.981, (painted tile_1-2 black): 0.979}
  (paint-up robot2 tile_1-2 tile_1-3 white):
    success: 0.914
    effects: {(clear tile_1-2): 0.995, (painted tile_1-2 white): 0.991}
  (paint-up robot2 tile_1-2 tile_2-1 black):
    success: 0.928
    effects: {(clear tile_1-2): 0.985, (painted tile_1-2 black): 0.991}
  (paint-up robot2 tile_1-2 tile_2-1 white):
    success: 0.909
    effects: {(clear tile_1-2): 0.97, (painted tile_1-2 white): 0.984}
  (paint-up robot2 tile_1-2 tile_2-2 black):
    success: 0.911
    effects: {(clear tile_1-2): 0.96, (painted tile_1-2 black): 0.97}
  (paint-up robot2 tile_1-2 tile_2-2 white):
    success: 0.972
    effects: {(clear tile_1-2): 0.994, (painted tile_1-2 white): 0.989}
  (paint-up robot2 tile_1-2 tile_2-3 black):
    success: 0.987
    effects: {(clear tile_1-2): 0.995, (painted tile_1-2 black): 0.965}
  (paint-up robot2 tile_1-2 tile_2-3 white):
    success: 0.927
    effects: {(clear tile_1-2): 0.99, (painted tile_1-2 white): 0.996}
  (paint-up robot2 tile_1-2 tile_3-1 black):
    success: 0.948
    effects: {(clear tile_1-2): 0.969, (painted tile_1-2 black): 0.999}
  (paint-up robot2 tile_1-2 tile_3-1 white):
    success: 0.939
    effects: {(clear tile_1-2): 0.964, (painted tile_1-2 white): 0.989}
  (paint-up robot2 tile_1-2 tile_3-2 black):
    success: 0.922
    effects: {(clear tile_1-2): 0.952, (painted tile_1-2 black): 0.966}
  (paint-up robot2 tile_1-2 tile_3-2 white):
    success: 0.919
    effects: {(clear tile_1-2): 0.986, (painted tile_1-2 white): 0.999}
  (paint-up robot2 tile_1-2 tile_3-3 black):
    success: 0.957
    effects: {(clear tile_1-2): 0.972, (painted tile_1-2 black): 0.97}
  (paint-up robot2 tile_1-2 tile_3-3 white):
    success: 0.931
    effects: {(clear tile_1-2): 0.95, (painted tile_1-2 white): 0.951}
  (paint-up robot2 tile_1-3 tile_0-1 black):
    success: 0.985
    effects: {(clear tile_1-3): 0.989, (painted tile_1-3 black): 0.958}
  (paint-up robot2 tile_1-3 tile_0-1 white):
    success: 0.978
    effects: {(clear tile_1-3): 0.958, (painted tile_1-3 white): 0.98}
  (paint-up robot2 tile_1-3 tile_0-2 black):
    success: 0.917
    effects: {(clear tile_1-3): 0.967, (painted tile_1-3 black): 0.961}
  (paint-up robot2 tile_1-3 tile_0-2 white):
    success: 0.927
    effects: {(clear tile_1-3): 0.957, (painted tile_1-3 white): 0.96}
  (paint-up robot2 tile_1-3 tile_0-3 black):
    success: 0.9
    effects: {(clear tile_1-3): 0.951, (painted tile_1-3 black): 0.972}
  (paint-up robot2 tile_1-3 tile_0-3 white):
    success: 0.956
    effects: {(clear tile_1-3): 0.987, (painted tile_1-3 white): 0.965}
  (paint-up robot2 tile_1-3 tile_1-1 black):
    success: 0.986
    effects: {(clear tile_1-3): 0.98, (painted tile_1-3 black): 0.957}
  (paint-up robot2 tile_1-3 tile_1-1 white):
    success: 0.965
    effects: {(clear tile_1-3): 0.983, (painted tile_1-3 white): 0.97}
  (paint-up robot2 tile_1-3 tile_1-2 black):
    success: 0.978
    effects: {(clear tile_1-3): 0.998, (painted tile_1-3 black): 0.992}
  (paint-up robot2 tile_1-3 tile_1-2 white):
    success: 0.968
    effects: {(clear tile_1-3): 0.972, (painted tile_1-3 white): 0.964}
  (paint-up robot2 tile_1-3 tile_1-3 black):
    success: 0.929
    effects: {(clear tile_1-3): 0.998, (painted tile_1-3 black): 0.989}
  (paint-up robot2 tile_1-3 tile_1-3 white):
    success: 0.917
    effects: {(clear tile_1-3): 0.987, (painted tile_1-3 white): 0.996}
  (paint-up robot2 tile_1-3 tile_2-1 black):
    success: 0.98
    effects: {(clear tile_1-3): 0.951, (painted tile_1-3 black): 0.96}
  (paint-up robot2 tile_1-3 tile_2-1 white):
    success: 0.907
    effects: {(painted tile_1-3 white): 0.969}
  (paint-up robot2 tile_1-3 tile_2-2 black):
    success: 0.965
    effects: {(clear tile_1-3): 0.989, (painted tile_1-3 black): 0.952}
  (paint-up robot2 tile_1-3 tile_2-2 white):
    success: 0.916
    effects: {(clear tile_1-3): 0.977, (painted tile_1-3 white): 0.952}
  (paint-up robot2 tile_1-3 tile_2-3 black):
    success: 0.935
    effects: {(clear tile_1-3): 0.963, (painted tile_1-3 black): 0.996}
  (paint-up robot2 tile_1-3 tile_2-3 white):
    success: 0.935
    effects: {(clear tile_1-3): 0.968, (painted tile_1-3 white): 0.985}
  (paint-up robot2 tile_1-3 tile_3-1 black):
    success: 0.981
    effects: {(clear tile_1-3): 0.987, (painted tile_1-3 black): 0.998}
  (paint-up robot2 tile_1-3 tile_3-1 white):
    success: 0.981
    effects: {(clear tile_1-3): 0.962, (painted tile_1-3 white): 0.955}
  (paint-up robot2 tile_1-3 tile_3-2 black):
    success: 0.937
    effects: {(clear tile_1-3): 0.996, (painted tile_1-3 black): 0.995}
  (paint-up robot2 tile_1-3 tile_3-2 white):
    success: 0.912
    effects: {(clear tile_1-3): 0.964, (painted tile_1-3 white): 0.995}
  (paint-up robot2 tile_1-3 tile_3-3 black):
    success: 0.988
    effects: {(clear tile_1-3): 0.959, (painted tile_1-3 black): 0.956}
  (paint-up robot2 tile_1-3 tile_3-3 white):
    success: 0.926
    effects: {(clear tile_1-3): 0.995, (painted tile_1-3 white): 0.993}
  (paint-up robot2 tile_2-1 tile_0-1 black):
    success: 0.948
    effects: {(clear tile_2-1): 0.963, (painted tile_2-1 black): 0.963}
  (paint-up robot2 tile_2-1 tile_0-1 white):
    success: 0.932
    effects: {(clear tile_2-1): 0.97, (painted tile_2-1 white): 0.975}
  (paint-up robot2 tile_2-1 tile_0-2 black):
    success: 0.95
    effects: {(clear tile_2-1): 0.971, (painted tile_2-1 black): 0.969}
  (paint-up robot2 tile_2-1 tile_0-2 white):
    success: 0.979
    effects: {(clear tile_2-1): 0.965, (painted tile_2-1 white): 0.962}
  (paint-up robot2 tile_2-1 tile_0-3 black):
    success: 0.934
    effects: {(clear tile_2-1): 0.999, (painted tile_2-1 black): 0.965}
  (paint-up robot2 tile_2-1 tile_0-3 white):
    success: 0.941
    effects: {(clear tile_2-1): 0.97, (painted tile_2-1 white): 0.982}
  (paint-up robot2 tile_2-1 tile_1-1 black):
    success: 0.984
    effects: {(clear tile_2-1): 0.965, (painted tile_2-1 black): 0.959}
  (paint-up robot2 tile_2-1 tile_1-1 white):
    success: 0.956
    effects: {(clear tile_2-1): 0.994, (painted tile_2-1 white): 0.952}
  (paint-up robot2 tile_2-1 tile_1-2 black):
    success: 0.97
    effects: {(clear tile_2-1): 0.963, (painted tile_2-1 black): 0.957}
  (paint-up robot2 tile_2-1 tile_1-2 white):
    success: 0.906
    effects: {(clear tile_2-1): 0.975, (painted tile_2-1 white): 0.989}
  (paint-up robot2 tile_2-1 tile_1-3 black):
    success: 0.922
    effects: {(clear tile_2-1): 0.983, (painted tile_2-1 black): 0.955}
  (paint-up robot2 tile_2-1 tile_1-3 white):
    success: 0.958
    effects: {(clear tile_2-1): 0.971, (painted tile_2-1 white): 0.963}
  (paint-up robot2 tile_2-1 tile_2-1 black):
    success: 0.916
    effects: {(clear tile_2-1): 0.961, (painted tile_2-1 black): 0.962}
  (paint-up robot2 tile_2-1 tile_2-1 white):
    success: 0.952
    effects: {(clear tile_2-1): 0.987, (painted tile_2-1 white): 0.976}
  (paint-up robot2 tile_2-1 tile_2-2 black):
    success: 0.942
    effects: {(clear tile_2-1): 0.966, (painted tile_2-1 black): 0.967}
  (paint-up robot2 tile_2-1 tile_2-2 white):
    success: 0.981
    effects: {(clear tile_2-1): 0.993, (painted tile_2-1 white): 0.958}
  (paint-up robot2 tile_2-1 tile_2-3 black):
    success: 0.985
    effects: {(clear tile_2-1): 0.955, (painted tile_2-1 black): 0.991}
  (paint-up robot2 tile_2-1 tile_2-3 white):
    success: 0.921
    effects: {(clear tile_2-1): 0.953, (painted tile_2-1 white): 0.983}
  (paint-up robot2 tile_2-1 tile_3-1 black):
    success: 0.957
    effects: {(clear tile_2-1): 0.962, (painted tile_2-1 black): 0.987}
  (paint-up robot2 tile_2-1 tile_3-1 white):
    success: 0.978
    effects: {(clear tile_2-1): 0.992, (painted tile_2-1 white): 0.995}
  (paint-up robot2 tile_2-1 tile_3-2 black):
    success: 0.987
    effects: {(clear tile_2-1): 0.997, (painted tile_2-1 black): 0.982}
  (paint-up robot2 tile_2-1 tile_3-2 white):
    success: 0.963
    effects: {(clear tile_2-1): 0.972, (painted tile_2-1 white): 0.995}
  (paint-up robot2 tile_2-1 tile_3-3 black):
    success: 0.97
    effects: {(clear tile_2-1): 0.971, (painted tile_2-1 black): 0.965}
  (paint-up robot2 tile_2-1 tile_3-3 white):
    success: 0.95
    effects: {(clear tile_2-1): 0.985, (painted tile_2-1 white): 0.988}
  (paint-up robot2 tile_2-2 tile_0-1 black):
    success: 0.907
    effects: {(clear tile_2-2): 0.989, (painted tile_2-2 black): 0.973}
  (paint-up robot2 tile_2-2 tile_0-1 white):
    success: 0.939
    effects: {(clear tile_2-2): 0.975, (painted tile_2-2 white): 0.961}
  (paint-up robot2 tile_2-2 tile_0-2 black):
    success: 0.987
    effects: {(clear tile_2-2): 0.955, (painted tile_2-2 black): 0.966}
  (paint-up robot2 tile_2-2 tile_0-2 white):
    success: 0.934
    effects: {(clear tile_2-2): 0.961, (painted tile_2-2 white): 0.957}
  (paint-up robot2 tile_2-2 tile_0-3 black):
    success: 0.959
    effects: {(clear tile_2-2): 0.965, (painted tile_2-2 black): 0.986}
  (paint-up robot2 tile_2-2 tile_0-3 white):
    success: 0.9
    effects: {(clear tile_2-2): 0.999, (painted tile_2-2 white): 0.955}
  (paint-up robot2 tile_2-2 tile_1-1 black):
    success: 0.92
    effects: {(clear tile_2-2): 0.995, (painted tile_2-2 black): 0.951}
  (paint-up robot2 tile_2-2 tile_1-1 white):
    success: 0.935
    effects: {(clear tile_2-2): 0.953, (painted tile_2-2 white): 0.999}
  (paint-up robot2 tile_2-2 tile_1-2 black):
    success: 0.945
    effects: {(clear tile_2-2): 0.997, (painted tile_2-2 black): 0.984}
  (paint-up robot2 tile_2-2 tile_1-2 white):
    success: 0.93
    effects: {(clear tile_2-2): 0.99, (painted tile_2-2 white): 0.959}
  (paint-up robot2 tile_2-2 tile_1-3 black):
    success: 0.977
    effects: {(clear tile_2-2): 0.986, (painted tile_2-2 black): 0.963}
  (paint-up robot2 tile_2-2 tile_1-3 white):
    success: 0.99
    effects: {(clear tile_2-2): 0.992, (painted tile_2-2 white): 0.98}
  (paint-up robot2 tile_2-2 tile_2-1 black):
    success: 0.962
    effects: {(clear tile_2-2): 0.963, (painted tile_2-2 black): 0.965}
  (paint-up robot2 tile_2-2 tile_2-1 white):
    success: 0.985
    effects: {(clear tile_2-2): 0.957, (painted tile_2-2 white): 0.989}
  (paint-up robot2 tile_2-2 tile_2-2 black):
    success: 0.902
    effects: {(clear tile_2-2): 0.98, (painted tile_2-2 black): 0.994}
  (paint-up robot2 tile_2-2 tile_2-2 white):
    success: 0.949
    effects: {(clear tile_2-2): 0.983, (painted tile_2-2 white): 0.989}
  (paint-up robot2 tile_2-2 tile_2-3 black):
    success: 0.95
    effects: {(clear tile_2-2): 0.965, (painted tile_2-2 black): 0.975}
  (paint-up robot2 tile_2-2 tile_2-3 white):
    success: 0.952
    effects: {(clear tile_2-2): 0.991, (painted tile_2-2 white): 0.974}
  (paint-up robot2 tile_2-2 tile_3-1 black):
    success: 0.951
    effects: {(clear tile_2-2): 0.975, (painted tile_2-2 black): 0.978}
  (paint-up robot2 tile_2-2 tile_3-1 white):
    success: 0.933
    effects: {(clear tile_2-2): 0.997, (painted tile_2-2 white): 0.96}
  (paint-up robot2 tile_2-2 tile_3-2 black):
    success: 0.924
    effects: {(clear tile_2-2): 0.987, (painted tile_2-2 black): 0.995}
  (paint-up robot2 tile_2-2 tile_3-2 white):
    success: 0.928
    effects: {(clear tile_2-2): 0.961, (painted tile_2-2 white): 0.989}
  (paint-up robot2 tile_2-2 tile_3-3 black):
    success: 0.936
    effects: {(clear tile_2-2): 0.967, (painted tile_2-2 black): 0.983}
  (paint-up robot2 tile_2-2 tile_3-3 white):
    success: 0.977
    effects: {(clear tile_2-2): 0.951, (painted tile_2-2 white): 0.981}
  (paint-up robot2 tile_2-3 tile_0-1 black):
    success: 0.964
    effects: {(clear tile_2-3): 0.973, (painted tile_2-3 black): 0.989}
  (paint-up robot2 tile_2-3 tile_0-1 white):
    success: 0.932
    effects: {(clear tile_2-3): 0.951, (painted tile_2-3 white): 0.998}
  (paint-up robot2 tile_2-3 tile_0-2 black):
    success: 0.946
    effects: {(clear tile_2-3): 0.971, (painted tile_2-3 black): 0.958}
  (paint-up robot2 tile_2-3 tile_0-2 white):
    success: 0.965
    effects: {(clear tile_2-3): 0.973, (painted tile_2-3 white): 0.96}
  (paint-up robot2 tile_2-3 tile_0-3 black):
    success: 0.982
    effects: {(clear tile_2-3): 0.975, (painted tile_2-3 black): 0.967}
  (paint-up robot2 tile_2-3 tile_0-3 white):
    success: 0.946
    effects: {(clear tile_2-3): 0.961, (painted tile_2-3 white): 0.984}
  (paint-up robot2 tile_2-3 tile_1-1 black):
    success: 0.954
    effects: {(clear tile_2-3): 0.987, (painted tile_2-3 black): 0.952}
  (paint-up robot2 tile_2-3 tile_1-1 white):
    success: 0.902
    effects: {(clear tile_2-3): 0.983, (painted tile_2-3 white): 0.96}
  (paint-up robot2 tile_2-3 tile_1-2 black):
    success: 0.965
    effects: {(clear tile_2-3): 0.978, (painted tile_2-3 black): 0.994}
  (paint-up robot2 tile_2-3 tile_1-2 white):
    success: 0.918
    effects: {(clear tile_2-3): 0.984, (painted tile_2-3 white): 0.968}
  (paint-up robot2 tile_2-3 tile_1-3 black):
    success: 0.983
    effects: {(clear tile_2-3): 0.975, (painted tile_2-3 black): 0.992}
  (paint-up robot2 tile_2-3 tile_1-3 white):
    success: 0.972
    effects: {(clear tile_2-3): 0.971, (painted tile_2-3 white): 0.974}
  (paint-up robot2 tile_2-3 tile_2-1 black):
    success: 0.905
    effects: {(clear tile_2-3): 0.954, (painted tile_2-3 black): 0.988}
  (paint-up robot2 tile_2-3 tile_2-1 white):
    success: 0.924
    effects: {(clear tile_2-3): 0.951, (painted tile_2-3 white): 0.954}
  (paint-up robot2 tile_2-3 tile_2-2 black):
    success: 0.979
    effects: {(clear tile_2-3): 0.958, (painted tile_2-3 black): 0.999}
  (paint-up robot2 tile_2-3 tile_2-2 white):
    success: 0.968
    effects: {(clear tile_2-3): 0.976, (painted tile_2-3 white): 0.99}
  (paint-up robot2 tile_2-3 tile_2-3 black):
    success: 0.947
    effects: {(painted tile_2-3 black): 0.975}
  (paint-up robot2 tile_2-3 tile_2-3 white):
    success: 0.926
    effects: {(clear tile_2-3): 0.998, (painted tile_2-3 white): 0.983}
  (paint-up robot2 tile_2-3 tile_3-1 black):
    success: 0.989
    effects: {(clear tile_2-3): 0.956, (painted tile_2-3 black): 0.956}
  (paint-up robot2 tile_2-3 tile_3-1 white):
    success: 0.979
    effects: {(clear tile_2-3): 0.968, (painted tile_2-3 white): 0.953}
  (paint-up robot2 tile_2-3 tile_3-2 black):
    success: 0.974
    effects: {(clear tile_2-3): 0.993, (painted tile_2-3 black): 0.955}
  (paint-up robot2 tile_2-3 tile_3-2 white):
    success: 0.908
    effects: {(clear tile_2-3): 0.99, (painted tile_2-3 white): 0.979}
  (paint-up robot2 tile_2-3 tile_3-3 black):
    success: 0.919
    effects: {(clear tile_2-3): 0.978, (painted tile_2-3 black): 0.996}
  (paint-up robot2 tile_2-3 tile_3-3 white):
    success: 0.984
    effects: {(clear tile_2-3): 0.999, (painted tile_2-3 white): 0.95}
  (paint-up robot2 tile_3-1 tile_0-1 black):
    success: 0.911
    effects: {(clear tile_3-1): 0.984, (painted tile_3-1 black): 0.993}
  (paint-up robot2 tile_3-1 tile_0-1 white):
    success: 0.922
    effects: {(clear tile_3-1): 0.985, (painted tile_3-1 white): 0.968}
  (paint-up robot2 tile_3-1 tile_0-2 black):
    success: 0.983
    effects: {(clear tile_3-1): 0.989, (painted tile_3-1 black): 0.991}
  (paint-up robot2 tile_3-1 tile_0-2 white):
    success: 0.988
    effects: {(clear tile_3-1): 0.998, (painted tile_3-1 white): 0.968}
  (paint-up robot2 tile_3-1 tile_0-3 black):
    success: 0.931
    effects: {(clear tile_3-1): 0.997, (painted tile_3-1 black): 0.986}
  (paint-up robot2 tile_3-1 tile_0-3 white):
    success: 0.987
    effects: {(clear tile_3-1): 0.967, (painted tile_3-1 white): 0.959}
  (paint-up robot2 tile_3-1 tile_1-1 black):
    success: 0.985
    effects: {(clear tile_3-1): 0.956, (painted tile_3-1 black): 0.953}
  (paint-up robot2 tile_3-1 tile_1-1 white):
    success: 0.945
    effects: {(clear tile_3-1): 0.975, (painted tile_3-1 white): 0.964}
  (paint-up robot2 tile_3-1 tile_1-2 black):
    success: 0.958
    effects: {(clear tile_3-1): 0.961, (painted tile_3-1 black): 0.984}
  (paint-up robot2 tile_3-1 tile_1-2 white):
    success: 0.921
    effects: {(clear tile_3-1): 0.977, (painted tile_3-1 white): 0.965}
  (paint-up robot2 tile_3-1 tile_1-3 black):
    success: 0.951
    effects: {(clear tile_3-1): 0.959, (painted tile_3-1 black): 0.964}
  (paint-up robot2 tile_3-1 tile_1-3 white):
    success: 0.953
    effects: {(clear tile_3-1): 0.998, (painted tile_3-1 white): 0.959}
  (paint-up robot2 tile_3-1 tile_2-1 black):
    success: 0.92
    effects: {(clear tile_3-1): 0.951, (painted tile_3-1 black): 0.995}
  (paint-up robot2 tile_3-1 tile_2-1 white):
    success: 0.9
    effects: {(clear tile_3-1): 0.974, (painted tile_3-1 white): 0.968}
  (paint-up robot2 tile_3-1 tile_2-2 black):
    success: 0.908
    effects: {(clear tile_3-1): 0.951, (painted tile_3-1 black): 0.967}
  (paint-up robot2 tile_3-1 tile_2-2 white):
    success: 0.98
    effects: {(clear tile_3-1): 0.979, (painted tile_3-1 white): 0.965}
  (paint-up robot2 tile_3-1 tile_2-3 black):
    success: 0.962
    effects: {(clear tile_3-1): 0.984, (painted tile_3-1 black): 0.979}
  (paint-up robot2 tile_3-1 tile_2-3 white):
    success: 0.902
    effects: {(clear tile_3-1): 0.975, (painted tile_3-1 white): 0.983}
  (paint-up robot2 tile_3-1 tile_3-1 black):
    success: 0.926
    effects: {(clear tile_3-1): 0.966, (painted tile_3-1 black): 0.958}
  (paint-up robot2 tile_3-1 tile_3-1 white):
    success: 0.906
    effects: {(clear tile_3-1): 0.964, (painted tile_3-1 white): 0.967}
  (paint-up robot2 tile_3-1 tile_3-2 black):
    success: 0.951
    effects: {(clear tile_3-1): 0.958, (painted tile_3-1 black): 0.961}
  (paint-up robot2 tile_3-1 tile_3-2 white):
    success: 0.99
    effects: {(clear tile_3-1): 0.967, (painted tile_3-1 white): 0.985}
  (paint-up robot2 tile_3-1 tile_3-3 black):
    success: 0.955
    effects: {(clear tile_3-1): 0.967, (painted tile_3-1 black): 0.97}
  (paint-up robot2 tile_3-1 tile_3-3 white):
    success: 0.977
    effects: {(clear tile_3-1): 0.952, (painted tile_3-1 white): 0.956}
  (paint-up robot2 tile_3-2 tile_0-1 black):
    success: 0.932
    effects: {(clear tile_3-2): 0.971, (painted tile_3-2 black): 0.992}
  (paint-up robot2 tile_3-2 tile_0-1 white):
    success: 0.926
    effects: {(clear tile_3-2): 0.977, (painted tile_3-2 white): 0.97}
  (paint-up robot2 tile_3-2 tile_0-2 black):
    success: 0.976
    effects: {(clear tile_3-2): 0.993, (painted tile_3-2 black): 0.993}
  (paint-up robot2 tile_3-2 tile_0-2 white):
    success: 0.926
    effects: {(clear tile_3-2): 0.989, (painted tile_3-2 white): 0.979}
  (paint-up robot2 tile_3-2 tile_0-3 black):
    success: 0.941
    effects: {(clear tile_3-2): 0.978, (painted tile_3-2 black): 0.967}
  (paint-up robot2 tile_3-2 tile_0-3 white):
    success: 0.939
    effects: {(clear tile_3-2): 0.961, (painted tile_3-2 white): 0.982}
  (paint-up robot2 tile_3-2 tile_1-1 black):
    success: 0.952
    effects: {(clear tile_3-2): 0.951, (painted tile_3-2 black): 0.958}
  (paint-up robot2 tile_3-2 tile_1-1 white):
    success: 0.916
    effects: {(clear tile_3-2): 0.98, (painted tile_3-2 white): 0.963}
  (paint-up robot2 tile_3-2 tile_1-2 black):
    success: 0.985
    effects: {(clear tile_3-2): 0.972, (painted tile_3-2 black): 0.974}
  (paint-up robot2 tile_3-2 tile_1-2 white):
    success: 0.925
    effects: {(clear tile_3-2): 0.983, (painted tile_3-2 white): 0.957}
  (paint-up robot2 tile_3-2 tile_1-3 black):
    success: 0.94
    effects: {(clear tile_3-2): 0.979, (painted tile_3-2 black): 0.995}
  (paint-up robot2 tile_3-2 tile_1-3 white):
    success: 0.951
    effects: {(clear tile_3-2): 0.975, (painted tile_3-2 white): 0.968}
  (paint-up robot2 tile_3-2 tile_2-1 black):
    success: 0.904
    effects: {(clear tile_3-2): 0.974, (painted tile_3-2 black): 0.964}
  (paint-up robot2 tile_3-2 tile_2-1 white):
    success: 0.951
    effects: {(clear tile_3-2): 0.988, (painted tile_3-2 white): 0.997}
  (paint-up robot2 tile_3-2 tile_2-2 black):
    success: 0.981
    effects: {(clear tile_3-2): 0.964, (painted tile_3-2 black): 0.979}
  (paint-up robot2 tile_3-2 tile_2-2 white):
    success: 0.929
    effects: {(clear tile_3-2): 0.974, (painted tile_3-2 white): 0.961}
  (paint-up robot2 tile_3-2 tile_2-3 black):
    success: 0.982
    effects: {(clear tile_3-2): 0.988, (painted tile_3-2 black): 0.989}
  (paint-up robot2 tile_3-2 tile_2-3 white):
    success: 0.957
    effects: {(clear tile_3-2): 0.972, (painted tile_3-2 white): 0.991}
  (paint-up robot2 tile_3-2 tile_3-1 black):
    success: 0.93
    effects: {(clear tile_3-2): 0.991, (painted tile_3-2 black): 0.952}
  (paint-up robot2 tile_3-2 tile_3-1 white):
    success: 0.972
    effects: {(clear tile_3-2): 0.991, (painted tile_3-2 white): 0.998}
  (paint-up robot2 tile_3-2 tile_3-2 black):
    success: 0.901
    effects: {(clear tile_3-2): 0.986, (painted tile_3-2 black): 0.951}
  (paint-up robot2 tile_3-2 tile_3-2 white):
    success: 0.919
    effects: {(clear tile_3-2): 0.976, (painted tile_3-2 white): 0.95}
  (paint-up robot2 tile_3-2 tile_3-3 black):
    success: 0.954
    effects: {(clear tile_3-2): 0.955, (painted tile_3-2 black): 0.955}
  (paint-up robot2 tile_3-2 tile_3-3 white):
    success: 0.917
    effects: {(clear tile_3-2): 0.973, (painted tile_3-2 white): 0.99}
  (paint-up robot2 tile_3-3 tile_0-1 black):
    success: 0.979
    effects: {(clear tile_3-3): 0.963, (painted tile_3-3 black): 0.971}
  (paint-up robot2 tile_3-3 tile_0-1 white):
    success: 0.977
    effects: {(clear tile_3-3): 0.982, (painted tile_3-3 white): 0.993}
  (paint-up robot2 tile_3-3 tile_0-2 black):
    success: 0.93
    effects: {(clear tile_3-3): 0.988, (painted tile_3-3 black): 0.977}
  (paint-up robot2 tile_3-3 tile_0-2 white):
    success: 0.911
    effects: {(clear tile_3-3): 0.965, (painted tile_3-3 white): 0.977}
  (paint-up robot2 tile_3-3 tile_0-3 black):
    success: 0.942
    effects: {(clear tile_3-3): 0.969, (painted tile_3-3 black): 0.967}
  (paint-up robot2 tile_3-3 tile_0-3 white):
    success: 0.903
    effects: {(clear tile_3-3): 0.962, (painted tile_3-3 white): 0.958}
  (paint-up robot2 tile_3-3 tile_1-1 black):
    success: 0.985
    effects: {(clear tile_3-3): 0.963, (painted tile_3-3 black): 0.986}
  (paint-up robot2 tile_3-3 tile_1-1 white):
    success: 0.916
    effects: {(clear tile_3-3): 0.988, (painted tile_3-3 white): 0.967}
  (paint-up robot2 tile_3-3 tile_1-2 black):
    success: 0.938
    effects: {(clear tile_3-3): 0.954, (painted tile_3-3 black): 0.996}
  (paint-up robot2 tile_3-3 tile_1-2 white):
    success: 0.942
    effects: {(clear tile_3-3): 0.979, (painted tile_3-3 white): 0.991}
  (paint-up robot2 tile_3-3 tile_1-3 black):
    success: 0.933
    effects: {(clear tile_3-3): 0.975, (painted tile_3-3 black): 0.997}
  (paint-up robot2 tile_3-3 tile_1-3 white):
    success: 0.959
    effects: {(clear tile_3-3): 0.967, (painted tile_3-3 white): 0.961}
  (paint-up robot2 tile_3-3 tile_2-1 black):
    success: 0.9
    effects: {(clear tile_3-3): 0.955, (painted tile_3-3 black): 0.967}
  (paint-up robot2 tile_3-3 tile_2-1 white):
    success: 0.908
    effects: {(clear tile_3-3): 0.992, (painted tile_3-3 white): 0.961}
  (paint-up robot2 tile_3-3 tile_2-2 black):
    success: 0.908
    effects: {(clear tile_3-3): 0.997, (painted tile_3-3 black): 0.996}
  (paint-up robot2 tile_3-3 tile_2-2 white):
    success: 0.909
    effects: {(clear tile_3-3): 0.996, (painted tile_3-3 white): 0.958}
  (paint-up robot2 tile_3-3 tile_2-3 black):
    success: 0.942
    effects: {(clear tile_3-3): 0.978, (painted tile_3-3 black): 0.979}
  (paint-up robot2 tile_3-3 tile_2-3 white):
    success: 0.918
    effects: {(clear tile_3-3): 0.975, (painted tile_3-3 white): 0.962}
  (paint-up robot2 tile_3-3 tile_3-1 black):
    success: 0.966
    effects: {(clear tile_3-3): 0.991, (painted tile_3-3 black): 0.971}
  (paint-up robot2 tile_3-3 tile_3-1 white):
    success: 0.936
    effects: {(clear tile_3-3): 0.967, (painted tile_3-3 white): 0.98}
  (paint-up robot2 tile_3-3 tile_3-2 black):
    success: 0.933
    effects: {(clear tile_3-3): 0.957, (painted tile_3-3 black): 0.979}
  (paint-up robot2 tile_3-3 tile_3-2 white):
    success: 0.945
    effects: {(clear tile_3-3): 0.974, (painted tile_3-3 white): 0.974}
  (paint-up robot2 tile_3-3 tile_3-3 black):
    success: 0.94
    effects: {(clear tile_3-3): 0.971, (painted tile_3-3 black): 0.981}
  (paint-up robot2 tile_3-3 tile_3-3 white):
    success: 0.969
    effects: {(clear tile_3-3): 0.954, (painted tile_3-3 white): 0.979}
  (right robot1 tile_0-1 tile_0-1):
    success: 0.95
    effects: {(clear tile_0-1): 0.964, (robot-at robot1 tile_0-1): 0.951}
  (right robot1 tile_0-1 tile_0-2):
    success: 0.968
    effects: {(clear tile_0-2): 0.972, (clear tile_0-1): 0.972, (robot-at robot1 tile_0-1): 0.965,
      (robot-at robot1 tile_0-2): 0.965}
  (right robot1 tile_0-1 tile_0-3):
    success: 0.967
    effects: {(clear tile_0-3): 0.974, (clear tile_0-1): 0.974, (robot-at robot1 tile_0-1): 0.991,
      (robot-at robot1 tile_0-3): 0.991}
  (right robot1 tile_0-1 tile_1-1):
    success: 0.93
    effects: {(clear tile_1-1): 0.966, (clear tile_0-1): 0.966, (robot-at robot1 tile_0-1): 0.973,
      (robot-at robot1 tile_1-1): 0.973}
  (right robot1 tile_0-1 tile_1-2):
    success: 0.942
    effects: {(clear tile_1-2): 0.979, (clear tile_0-1): 0.979, (robot-at robot1 tile_0-1): 0.977,
      (robot-at robot1 tile_1-2): 0.977}
  (right robot1 tile_0-1 tile_1-3):
    success: 0.985
    effects: {(clear tile_1-3): 0.974, (clear tile_0-1): 0.974, (robot-at robot1 tile_0-1): 0.969,
      (robot-at robot1 tile_1-3): 0.969}
  (right robot1 tile_0-1 tile_2-1):
    success: 0.942
    effects: {(clear tile_2-1): 0.999, (clear tile_0-1): 0.999, (robot-at robot1 tile_0-1): 0.978,
      (robot-at robot1 tile_2-1): 0.978}
  (right robot1 tile_0-1 tile_2-2):
    success: 0.919
    effects: {(clear tile_2-2): 0.963, (clear tile_0-1): 0.963, (robot-at robot1 tile_0-1): 0.954,
      (robot-at robot1 tile_2-2): 0.954}
  (right robot1 tile_0-1 tile_2-3):
    success: 0.942
    effects: {(clear tile_2-3): 0.981, (clear tile_0-1): 0.981, (robot-at robot1 tile_0-1): 0.976,
      (robot-at robot1 tile_2-3): 0.976}
  (right robot1 tile_0-1 tile_3-1):
    success: 0.976
    effects: {(clear tile_3-1): 0.99, (clear tile_0-1): 0.99, (robot-at robot1 tile_0-1): 0.996,
      (robot-at robot1 tile_3-1): 0.996}
  (right robot1 tile_0-1 tile_3-2):
    success: 0.915
    effects: {(clear tile_3-2): 0.984, (clear tile_0-1): 0.984, (robot-at robot1 tile_0-1): 0.959,
      (robot-at robot1 tile_3-2): 0.959}
  (right robot1 tile_0-1 tile_3-3):
    success: 0.948
    effects: {(clear tile_3-3): 0.998, (clear tile_0-1): 0.998, (robot-at robot1 tile_0-1): 0.975,
      (robot-at robot1 tile_3-3): 0.975}
  (right robot1 tile_0-2 tile_0-1):
    success: 0.91
    effects: {(clear tile_0-1): 0.977, (clear tile_0-2): 0.977, (robot-at robot1 tile_0-2): 0.996,
      (robot-at robot1 tile_0-1): 0.996}
  (right robot1 tile_0-2 tile_0-2):
    success: 0.934
    effects: {(clear tile_0-2): 0.961, (robot-at robot1 tile_0-2): 0.979}
  (right robot1 tile_0-2 tile_0-3):
    success: 0.97
    effects: {(clear tile_0-3): 0.956, (clear tile_0-2): 0.956, (robot-at robot1 tile_0-2): 0.977,
      (robot-at robot1 tile_0-3): 0.977}
  (right robot1 tile_0-2 tile_1-1):
    success: 0.92
    effects: {(clear tile_1-1): 0.998, (clear tile_0-2): 0.998, (robot-at robot1 tile_0-2): 0.961,
      (robot-at robot1 tile_1-1): 0.961}
  (right robot1 tile_0-2 tile_1-2):
    success: 0.929
    effects: {(clear tile_1-2): 0.968, (clear tile_0-2): 0.968, (robot-at robot1 tile_0-2): 0.992,
      (robot-at robot1 tile_1-2): 0.992}
  (right robot1 tile_0-2 tile_1-3):
    success: 0.905
    effects: {(clear tile_1-3): 0.979, (clear tile_0-2): 0.979, (robot-at robot1 tile_0-2): 0.986,
      (robot-at robot1 tile_1-3): 0.986}
  (right robot1 tile_0-2 tile_2-1):
    success: 0.938
    effects: {(clear tile_2-1): 0.972, (clear tile_0-2): 0.972, (robot-at robot1 tile_0-2): 0.978,
      (robot-at robot1 tile_2-1): 0.978}
  (right robot1 tile_0-2 tile_2-2):
    success: 0.952
    effects: {(clear tile_2-2): 0.968, (clear tile_0-2): 0.968, (robot-at robot1 tile_0-2): 0.984,
      (robot-at robot1 tile_2-2): 0.984}
  (right robot1 tile_0-2 tile_2-3):
    success: 0.973
    effects: {(clear tile_2-3): 0.998, (clear tile_0-2): 0.998, (robot-at robot1 tile_0-2): 0.989,
      (robot-at robot1 tile_2-3): 0.989}
  (right robot1 tile_0-2 tile_3-1):
    success: 0.908
    effects: {(clear tile_3-1): 0.987, (clear tile_0-2): 0.987, (robot-at robot1 tile_0-2): 0.955,
      (robot-at robot1 tile_3-1): 0.955}
  (right robot1 tile_0-2 tile_3-2):
    success: 0.962
    effects: {(clear tile_3-2): 0.989, (clear tile_0-2): 0.989, (robot-at robot1 tile_0-2): 0.971,
      (robot-at robot1 tile_3-2): 0.971}
  (right robot1 tile_0-2 tile_3-3):
    success: 0.957
    effects: {(clear tile_3-3): 0.975, (clear tile_0-2): 0.975, (robot-at robot1 tile_0-2): 0.95,
      (robot-at robot1 tile_3-3): 0.95}
  (right robot1 tile_0-3 tile_0-1):
    success: 0.906
    effects: {(clear tile_0-1): 0.972, (clear tile_0-3): 0.972, (robot-at robot1 tile_0-3): 0.976,
      (robot-at robot1 tile_0-1): 0.976}
  (right robot1 tile_0-3 tile_0-2):
    success: 0.935
    effects: {(clear tile_0-2): 0.991, (clear tile_0-3): 0.991, (robot-at robot1 tile_0-3): 0.982,
      (robot-at robot1 tile_0-2): 0.982}
  (right robot1 tile_0-3 tile_0-3):
    success: 0.915
    effects: {(clear tile_0-3): 0.959, (robot-at robot1 tile_0-3): 0.987}
  (right robot1 tile_0-3 tile_1-1):
    success: 0.929
    effects: {(clear tile_1-1): 0.957, (clear tile_0-3): 0.957, (robot-at robot1 tile_0-3): 0.992,
      (robot-at robot1 tile_1-1): 0.992}
  (right robot1 tile_0-3 tile_1-2):
    success: 0.98
    effects: {(robot-at robot1 tile_0-3): 0.984, (robot-at robot1 tile_1-2): 0.984}
  (right robot1 tile_0-3 tile_1-3):
    success: 0.92
    effects: {(clear tile_1-3): 0.989, (clear tile_0-3): 0.989, (robot-at robot1 tile_0-3): 0.986,
      (robot-at robot1 tile_1-3): 0.986}
  (right robot1 tile_0-3 tile_2-1):
    success: 0.938
    effects: {(clear tile_2-1): 0.964, (clear tile_0-3): 0.964, (robot-at robot1 tile_0-3): 0.958,
      (robot-at robot1 tile_2-1): 0.958}
  (right robot1 tile_0-3 tile_2-2):
    success: 0.968
    effects: {(clear tile_2-2): 0.999, (clear tile_0-3): 0.999, (robot-at robot1 tile_0-3): 0.958,
      (robot-at robot1 tile_2-2): 0.958}
  (right robot1 tile_0-3 tile_2-3):
    success: 0.95
    effects: {(clear tile_2-3): 0.998, (clear tile_0-3): 0.998, (robot-at robot1 tile_0-3): 0.998,
      (robot-at robot1 tile_2-3): 0.998}
  (right robot1 tile_0-3 tile_3-1):
    success: 0.926
    effects: {(clear tile_3-1): 0.986, (clear tile_0-3): 0.986, (robot-at robot1 tile_0-3): 0.952,
      (robot-at robot1 tile_3-1): 0.952}
  (right robot1 tile_0-3 tile_3-2):
    success: 0.946
    effects: {(clear tile_3-2): 0.987, (clear tile_0-3): 0.987, (robot-at robot1 tile_0-3): 0.995,
      (robot-at robot1 tile_3-2): 0.995}
  (right robot1 tile_0-3 tile_3-3):
    success: 0.964
    effects: {(clear tile_3-3): 0.966, (clear tile_0-3): 0.966, (robot-at robot1 tile_0-3): 0.963,
      (robot-at robot1 tile_3-3): 0.963}
  (right robot1 tile_1-1 tile_0-1):
    success: 0.944
    effects: {(clear tile_0-1): 0.964, (clear tile_1-1): 0.964, (robot-at robot1 tile_1-1): 0.977,
      (robot-at robot1 tile_0-1): 0.977}
  (right robot1 tile_1-1 tile_0-2):
    success: 0.909
    effects: {(clear tile_0-2): 0.959, (clear tile_1-1): 0.959, (robot-at robot1 tile_1-1): 0.988,
      (robot-at robot1 tile_0-2): 0.988}
  (right robot1 tile_1-1 tile_0-3):
    success: 0.973
    effects: {(clear tile_0-3): 0.962, (clear tile_1-1): 0.962, (robot-at robot1 tile_1-1): 0.998,
      (robot-at robot1 tile_0-3): 0.998}
  (right robot1 tile_1-1 tile_1-1):
    success: 0.937
    effects: {(clear tile_1-1): 0.987, (robot-at robot1 tile_1-1): 0.955}
  (right robot1 tile_1-1 tile_1-2):
    success: 0.943
    effects: {(clear tile_1-2): 0.997, (clear tile_1-1): 0.997, (robot-at robot1 tile_1-1): 0.99,
      (robot-at robot1 tile_1-2): 0.99}
  (right robot1 tile_1-1 tile_1-3):
    success: 0.912
    effects: {(clear tile_1-3): 0.966, (clear tile_1-1): 0.966, (robot-at robot1 tile_1-1): 0.984,
      (robot-at robot1 tile_1-3): 0.984}
  (right robot1 tile_1-1 tile_2-1):
    success: 0.942
    effects: {(clear tile_2-1): 0.981, (clear tile_1-1): 0.981, (robot-at robot1 tile_1-1): 0.973,
      (robot-at robot1 tile_2-1): 0.973}
  (right robot1 tile_1-1 tile_2-2):
    success: 0.93
    effects: {(clear tile_2-2): 0.977, (clear tile_1-1): 0.977, (robot-at robot1 tile_1-1): 0.992,
      (robot-at robot1 tile_2-2): 0.992}
  (right robot1 tile_1-1 tile_2-3):
    success: 0.988
    effects: {(clear tile_2-3): 0.958, (clear tile_1-1): 0.958, (robot-at robot1 tile_1-1): 0.971,
      (robot-at robot1 tile_2-3): 0.971}
  (right robot1 tile_1-1 tile_3-1):
    success: 0.947
    effects: {(clear tile_3-1): 0.959, (clear tile_1-1): 0.959, (robot-at robot1 tile_1-1): 0.969,
      (robot-at robot1 tile_3-1): 0.969}
  (right robot1 tile_1-1 tile_3-2):
    success: 0.926
    effects: {(clear tile_3-2): 0.989, (clear tile_1-1): 0.989, (robot-at robot1 tile_1-1): 0.985,
      (robot-at robot1 tile_3-2): 0.985}
  (right robot1 tile_1-1 tile_3-3):
    success: 0.974
    effects: {(clear tile_3-3): 0.999, (clear tile_1-1): 0.999, (robot-at robot1 tile_1-1): 0.998,
      (robot-at robot1 tile_3-3): 0.998}
  (right robot1 tile_1-2 tile_0-1):
    success: 0.931
    effects: {(clear tile_0-1): 0.972, (clear tile_1-2): 0.972, (robot-at robot1 tile_1-2): 0.97,
      (robot-at robot1 tile_0-1): 0.97}
  (right robot1 tile_1-2 tile_0-2):
    success: 0.976
    effects: {(clear tile_0-2): 0.959, (clear tile_1-2): 0.959, (robot-at robot1 tile_1-2): 0.97,
      (robot-at robot1 tile_0-2): 0.97}
  (right robot1 tile_1-2 tile_0-3):
    success: 0.907
    effects: {(clear tile_0-3): 0.958, (clear tile_1-2): 0.958, (robot-at robot1 tile_1-2): 0.988,
      (robot-at robot1 tile_0-3): 0.988}
  (right robot1 tile_1-2 tile_1-1):
    success: 0.975
    effects: {(clear tile_1-1): 0.998, (clear tile_1-2): 0.998, (robot-at robot1 tile_1-2): 0.969,
      (robot-at robot1 tile_1-1): 0.969}
  (right robot1 tile_1-2 tile_1-2):
    success: 0.98
    effects: {(clear tile_1-2): 0.97, (robot-at robot1 tile_1-2): 0.982}
  (right robot1 tile_1-2 tile_1-3):
    success: 0.97
    effects: {(clear tile_1-3): 0.962, (clear tile_1-2): 0.962, (robot-at robot1 tile_1-2): 0.962,
      (robot-at robot1 tile_1-3): 0.962}
  (right robot1 tile_1-2 tile_2-1):
    success: 0.97
    effects: {(clear tile_2-1): 0.978, (clear tile_1-2): 0.978, (robot-at robot1 tile_1-2): 0.983,
      (robot-at robot1 tile_2-1): 0.983}
  (right robot1 tile_1-2 tile_2-2):
    success: 0.975
    effects: {(clear tile_2-2): 0.993, (clear tile_1-2): 0.993, (robot-at robot1 tile_1-2): 0.963,
      (robot-at robot1 tile_2-2): 0.963}
  (right robot1 tile_1-2 tile_2-3):
    success: 0.954
    effects: {(clear tile_2-3): 0.978, (clear tile_1-2): 0.978, (robot-at robot1 tile_1-2): 0.967,
      (robot-at robot1 tile_2-3): 0.967}
  (right robot1 tile_1-2 tile_3-1):
    success: 0.91
    effects: {(clear tile_3-1): 0.967, (clear tile_1-2): 0.967, (robot-at robot1 tile_1-2): 0.96,
      (robot-at robot1 tile_3-1): 0.96}
  (right robot1 tile_1-2 tile_3-2):
    success: 0.984
    effects: {(clear tile_3-2): 0.976, (clear tile_1-2): 0.976, (robot-at robot1 tile_1-2): 0.997,
      (robot-at robot1 tile_3-2): 0.997}
  (right robot1 tile_1-2 tile_3-3):
    success: 0.929
    effects: {(clear tile_3-3): 0.964, (clear tile_1-2): 0.964, (robot-at robot1 tile_1-2): 0.984,
      (robot-at robot1 tile_3-3): 0.984}
  (right robot1 tile_1-3 tile_0-1):
    success: 0.927
    effects: {(clear tile_0-1): 0.974, (clear tile_1-3): 0.974, (robot-at robot1 tile_1-3): 0.987,
      (robot-at robot1 tile_0-1): 0.987}
  (right robot1 tile_1-3 tile_0-2):
    success: 0.918
    effects: {(clear tile_0-2): 0.972, (clear tile_1-3): 0.972, (robot-at robot1 tile_1-3): 0.963,
      (robot-at robot1 tile_0-2): 0.963}
  (right robot1 tile_1-3 tile_0-3):
    success: 0.934
    effects: {(clear tile_0-3): 0.956, (clear tile_1-3): 0.956, (robot-at robot1 tile_1-3): 0.971,
      (robot-at robot1 tile_0-3): 0.971}
  (right robot1 tile_1-3 tile_1-1):
    success: 0.96
    effects: {(clear tile_1-1): 0.999, (clear tile_1-3): 0.999, (robot-at robot1 tile_1-3): 0.997,
      (robot-at robot1 tile_1-1): 0.997}
  (right robot1 tile_1-3 tile_1-2):
    success: 0.911
    effects: {(clear tile_1-2): 0.974, (clear tile_1-3): 0.974, (robot-at robot1 tile_1-3): 0.98,
      (robot-at robot1 tile_1-2): 0.98}
  (right robot1 tile_1-3 tile_1-3):
    success: 0.948
    effects: {(clear tile_1-3): 0.97, (robot-at robot1 tile_1-3): 0.975}
  (right robot1 tile_1-3 tile_2-1):
    success: 0.924
    effects: {(clear tile_2-1): 0.979, (clear tile_1-3): 0.979, (robot-at robot1 tile_1-3): 0.998,
      (robot-at robot1 tile_2-1): 0.998}
  (right robot1 tile_1-3 tile_2-2):
    success: 0.938
    effects: {(clear tile_2-2): 0.978, (clear tile_1-3): 0.978, (robot-at robot1 tile_1-3): 0.974,
      (robot-at robot1 tile_2-2): 0.974}
  (right robot1 tile_1-3 tile_2-3):
    success: 0.979
    effects: {(clear tile_2-3): 0.96, (clear tile_1-3): 0.96, (robot-at robot1 tile_1-3): 0.972,
      (robot-at robot1 tile_2-3): 0.972}
  (right robot1 tile_1-3 tile_3-1):
    success: 0.967
    effects: {(clear tile_3-1): 0.989, (clear tile_1-3): 0.989, (robot-at robot1 tile_1-3): 0.99,
      (robot-at robot1 tile_3-1): 0.99}
  (right robot1 tile_1-3 tile_3-2):
    success: 0.977
    effects: {(clear tile_3-2): 0.996, (clear tile_1-3): 0.996, (robot-at robot1 tile_1-3): 0.985,
      (robot-at robot1 tile_3-2): 0.985}
  (right robot1 tile_1-3 tile_3-3):
    success: 0.961
    effects: {(clear tile_3-3): 0.995, (clear tile_1-3): 0.995, (robot-at robot1 tile_1-3): 0.955,
      (robot-at robot1 tile_3-3): 0.955}
  (right robot1 tile_2-1 tile_0-1):
    success: 0.903
    effects: {(clear tile_0-1): 0.984, (clear tile_2-1): 0.984, (robot-at robot1 tile_2-1): 0.962,
      (robot-at robot1 tile_0-1): 0.962}
  (right robot1 tile_2-1 tile_0-2):
    success: 0.904
    effects: {(clear tile_0-2): 0.975, (clear tile_2-1): 0.975, (robot-at robot1 tile_2-1): 0.984,
      (robot-at robot1 tile_0-2): 0.984}
  (right robot1 tile_2-1 tile_0-3):
    success: 0.918
    effects: {(clear tile_0-3): 0.998, (clear tile_2-1): 0.998, (robot-at robot1 tile_2-1): 0.991,
      (robot-at robot1 tile_0-3): 0.991}
  (right robot1 tile_2-1 tile_1-1):
    success: 0.989
    effects: {(clear tile_1-1): 0.98, (clear tile_2-1): 0.98, (robot-at robot1 tile_2-1): 0.967,
      (robot-at robot1 tile_1-1): 0.967}
  (right robot1 tile_2-1 tile_1-2):
    success: 0.981
    effects: {(clear tile_1-2): 0.979, (clear tile_2-1): 0.979, (robot-at robot1 tile_2-1): 0.988,
      (robot-at robot1 tile_1-2): 0.988}
  (right robot1 tile_2-1 tile_1-3):
    success: 0.923
    effects: {(clear tile_1-3): 0.956, (clear tile_2-1): 0.956, (robot-at robot1 tile_2-1): 0.979,
      (robot-at robot1 tile_1-3): 0.979}
  (right robot1 tile_2-1 tile_2-1):
    success: 0.909
    effects: {(clear tile_2-1): 0.992, (robot-at robot1 tile_2-1): 0.978}
  (right robot1 tile_2-1 tile_2-2):
    success: 0.909
    effects: {(clear tile_2-2): 0.994, (clear tile_2-1): 0.994, (robot-at robot1 tile_2-1): 0.992,
      (robot-at robot1 tile_2-2): 0.992}
  (right robot1 tile_2-1 tile_2-3):
    success: 0.988
    effects: {(clear tile_2-3): 0.991, (clear tile_2-1): 0.991, (robot-at robot1 tile_2-1): 0.968,
      (robot-at robot1 tile_2-3): 0.968}
  (right robot1 tile_2-1 tile_3-1):
    success: 0.941
    effects: {(clear tile_3-1): 0.998, (clear tile_2-1): 0.998, (robot-at robot1 tile_2-1): 0.963,
      (robot-at robot1 tile_3-1): 0.963}
  (right robot1 tile_2-1 tile_3-2):
    success: 0.923
    effects: {(clear tile_3-2): 0.962, (clear tile_2-1): 0.962, (robot-at robot1 tile_2-1): 0.961,
      (robot-at robot1 tile_3-2): 0.961}
  (right robot1 tile_2-1 tile_3-3):
    success: 0.989
    effects: {(clear tile_3-3): 0.953, (clear tile_2-1): 0.953, (robot-at robot1 tile_2-1): 0.975,
      (robot-at robot1 tile_3-3): 0.975}
  (right robot1 tile_2-2 tile_0-1):
    success: 0.911
    effects: {(clear tile_0-1): 0.976, (clear tile_2-2): 0.976, (robot-at robot1 tile_2-2): 0.966,
      (robot-at robot1 tile_0-1): 0.966}
  (right robot1 tile_2-2 tile_0-2):
    success: 0.989
    effects: {(clear tile_0-2): 0.957, (clear tile_2-2): 0.957, (robot-at robot1 tile_2-2): 0.981,
      (robot-at robot1 tile_0-2): 0.981}
  (right robot1 tile_2-2 tile_0-3):
    success: 0.974
    effects: {(clear tile_0-3): 0.971, (clear tile_2-2): 0.971, (robot-at robot1 tile_2-2): 0.959,
      (robot-at robot1 tile_0-3): 0.959}
  (right robot1 tile_2-2 tile_1-1):
    success: 0.956
    effects: {(clear tile_1-1): 0.953, (clear tile_2-2): 0.953, (robot-at robot1 tile_2-2): 0.957,
      (robot-at robot1 tile_1-1): 0.957}
  (right robot1 tile_2-2 tile_1-2):
    success: 0.967
    effects: {(clear tile_1-2): 0.987, (clear tile_2-2): 0.987, (robot-at robot1 tile_2-2): 0.964,
      (robot-at robot1 tile_1-2): 0.964}
  (right robot1 tile_2-2 tile_1-3):
    success: 0.967
    effects: {(clear tile_1-3): 0.956, (clear tile_2-2): 0.956, (robot-at robot1 tile_2-2): 0.993,
      (robot-at robot1 tile_1-3): 0.993}
  (right robot1 tile_2-2 tile_2-1):
    success: 0.987
    effects: {(clear tile_2-1): 0.974, (clear tile_2-2): 0.974, (robot-at robot1 tile_2-2): 0.987,
      (robot-at robot1 tile_2-1): 0.987}
  (right robot1 tile_2-2 tile_2-2):
    success: 0.97
    effects: {(clear tile_2-2): 0.958, (robot-at robot1 tile_2-2): 0.983}
  (right robot1 tile_2-2 tile_2-3):
    success: 0.918
    effects: {(clear tile_2-3): 0.956, (clear tile_2-2): 0.956, (robot-at robot1 tile_2-2): 0.971,
      (robot-at robot1 tile_2-3): 0.971}
  (right robot1 tile_2-2 tile_3-1):
    success: 0.985
    effects: {(clear tile_3-1): 0.973, (clear tile_2-2): 0.973, (robot-at robot1 tile_2-2): 0.957,
      (robot-at robot1 tile_3-1): 0.957}
  (right robot1 tile_2-2 tile_3-2):
    success: 0.911
    effects: {(clear tile_3-2): 0.988, (clear tile_2-2): 0.988, (robot-at robot1 tile_2-2): 0.966,
      (robot-at robot1 tile_3-2): 0.966}
  (right robot1 tile_2-2 tile_3-3):
    success: 0.94
    effects: {(clear tile_3-3): 0.988, (clear tile_2-2): 0.988, (robot-at robot1 tile_2-2): 0.951,
      (robot-at robot1 tile_3-3): 0.951}
  (right robot1 tile_2-3 tile_0-1):
    success: 0.944
    effects: {(clear tile_0-1): 0.966, (clear tile_2-3): 0.966, (robot-at robot1 tile_2-3): 0.954,
      (robot-at robot1 tile_0-1): 0.954}
  (right robot1 tile_2-3 tile_0-2):
    success: 0.915
    effects: {(clear tile_0-2): 0.997, (clear tile_2-3): 0.997, (robot-at robot1 tile_2-3): 0.982,
      (robot-at robot1 tile_0-2): 0.982}
  (right robot1 tile_2-3 tile_0-3):
    success: 0.912
    effects: {(clear tile_0-3): 0.986, (clear tile_2-3): 0.986, (robot-at robot1 tile_2-3): 0.977,
      (robot-at robot1 tile_0-3): 0.977}
  (right robot1 tile_2-3 tile_1-1):
    success: 0.983
    effects: {(clear tile_1-1): 0.956, (clear tile_2-3): 0.956, (robot-at robot1 tile_2-3): 0.99,
      (robot-at robot1 tile_1-1): 0.99}
  (right robot1 tile_2-3 tile_1-2):
    success: 0.926
    effects: {(clear tile_1-2): 0.983, (clear tile_2-3): 0.983, (robot-at robot1 tile_2-3): 0.99,
      (robot-at robot1 tile_1-2): 0.99}
  (right robot1 tile_2-3 tile_1-3):
    success: 0.907
    effects: {(clear tile_1-3): 0.96, (clear tile_2-3): 0.96, (robot-at robot1 tile_2-3): 0.979,
      (robot-at robot1 tile_1-3): 0.979}
  (right robot1 tile_2-3 tile_2-1):
    success: 0.932
    effects: {(clear tile_2-1): 0.95, (clear tile_2-3): 0.95, (robot-at robot1 tile_2-3): 0.953,
      (robot-at robot1 tile_2-1): 0.953}
  (right robot1 tile_2-3 tile_2-2):
    success: 0.94
    effects: {(clear tile_2-2): 0.988, (clear tile_2-3): 0.988, (robot-at robot1 tile_2-3): 0.954,
      (robot-at robot1 tile_2-2): 0.954}
  (right robot1 tile_2-3 tile_2-3):
    success: 0.929
    effects: {(clear tile_2-3): 0.991, (robot-at robot1 tile_2-3): 0.967}
  (right robot1 tile_2-3 tile_3-1):
    success: 0.911
    effects: {(clear tile_3-1): 0.983, (clear tile_2-3): 0.983, (robot-at robot1 tile_2-3): 0.979,
      (robot-at robot1 tile_3-1): 0.979}
  (right robot1 tile_2-3 tile_3-2):
    success: 0.904
    effects: {(clear tile_3-2): 0.954, (clear tile_2-3): 0.954, (robot-at robot1 tile_2-3): 0.958,
      (robot-at robot1 tile_3-2): 0.958}
  (right robot1 tile_2-3 tile_3-3):
    success: 0.955
    effects: {(clear tile_3-3): 0.973, (clear tile_2-3): 0.973, (robot-at robot1 tile_2-3): 0.99,
      (robot-at robot1 tile_3-3): 0.99}
  (right robot1 tile_3-1 tile_0-1):
    success: 0.979
    effects: {(clear tile_0-1): 0.989, (clear tile_3-1): 0.989, (robot-at robot1 tile_3-1): 0.98,
      (robot-at robot1 tile_0-1): 0.98}
  (right robot1 tile_3-1 tile_0-2):
    success: 0.955
    effects: {(clear tile_0-2): 0.958, (clear tile_3-1): 0.958, (robot-at robot1 tile_3-1): 0.975,
      (robot-at robot1 tile_0-2): 0.975}
  (right robot1 tile_3-1 tile_0-3):
    success: 0.911
    effects: {(clear tile_0-3): 0.995, (clear tile_3-1): 0.995, (robot-at robot1 tile_3-1): 0.971,
      (robot-at robot1 tile_0-3): 0.971}
  (right robot1 tile_3-1 tile_1-1):
    success: 0.902
    effects: {(clear tile_1-1): 0.969, (clear tile_3-1): 0.969, (robot-at robot1 tile_3-1): 0.991,
      (robot-at robot1 tile_1-1): 0.991}
  (right robot1 tile_3-1 tile_1-2):
    success: 0.927
    effects: {(clear tile_1-2): 0.954, (clear tile_3-1): 0.954, (robot-at robot1 tile_3-1): 0.979,
      (robot-at robot1 tile_1-2): 0.979}
  (right robot1 tile_3-1 tile_1-3):
    success: 0.977
    effects: {(clear tile_1-3): 0.992, (clear tile_3-1): 0.992, (robot-at robot1 tile_3-1): 0.986,
      (robot-at robot1 tile_1-3): 0.986}
  (right robot1 tile_3-1 tile_2-1):
    success: 0.978
    effects: {(clear tile_2-1): 0.974, (clear tile_3-1): 0.974, (robot-at robot1 tile_3-1): 0.989,
      (robot-at robot1 tile_2-1): 0.989}
  (right robot1 tile_3-1 tile_2-2):
    success: 0.961
    effects: {(clear tile_2-2): 0.992, (clear tile_3-1): 0.992, (robot-at robot1 tile_3-1): 0.985,
      (robot-at robot1 tile_2-2): 0.985}
  (right robot1 tile_3-1 tile_2-3):
    success: 0.939
    effects: {(clear tile_2-3): 0.984, (clear tile_3-1): 0.984, (robot-at robot1 tile_3-1): 0.996,
      (robot-at robot1 tile_2-3): 0.996}
  (right robot1 tile_3-1 tile_3-1):
    success: 0.922
    effects: {(clear tile_3-1): 0.987, (robot-at robot1 tile_3-1): 0.985}
  (right robot1 tile_3-1 tile_3-2):
    success: 0.953
    effects: {(clear tile_3-2): 0.985, (clear tile_3-1): 0.985, (robot-at robot1 tile_3-1): 0.994,
      (robot-at robot1 tile_3-2): 0.994}
  (right robot1 tile_3-1 tile_3-3):
    success: 0.978
    effects: {(clear tile_3-3): 0.955, (clear tile_3-1): 0.955, (robot-at robot1 tile_3-1): 0.978,
      (robot-at robot1 tile_3-3): 0.978}
  (right robot1 tile_3-2 tile_0-1):
    success: 0.906
    effects: {(clear tile_0-1): 0.997, (clear tile_3-2): 0.997, (robot-at robot1 tile_3-2): 0.992,
      (robot-at robot1 tile_0-1): 0.992}
  (right robot1 tile_3-2 tile_0-2):
    success: 0.93
    effects: {(clear tile_0-2): 0.967, (clear tile_3-2): 0.967, (robot-at robot1 tile_3-2): 0.978,
      (robot-at robot1 tile_0-2): 0.978}
  (right robot1 tile_3-2 tile_0-3):
    success: 0.931
    effects: {(clear tile_0-3): 0.999, (clear tile_3-2): 0.999, (robot-at robot1 tile_3-2): 0.978,
      (robot-at robot1 tile_0-3): 0.978}
  (right robot1 tile_3-2 tile_1-1):
    success: 0.971
    effects: {(clear tile_1-1): 0.998, (clear tile_3-2): 0.998, (robot-at robot1 tile_3-2): 0.957,
      (robot-at robot1 tile_1-1): 0.957}
  (right robot1 tile_3-2 tile_1-2):
    success: 0.934
    effects: {(clear tile_1-2): 0.977, (clear tile_3-2): 0.977, (robot-at robot1 tile_3-2): 0.953,
      (robot-at robot1 tile_1-2): 0.953}
  (right robot1 tile_3-2 tile_1-3):
    success: 0.979
    effects: {(clear tile_1-3): 0.981, (clear tile_3-2): 0.981, (robot-at robot1 tile_3-2): 0.97,
      (robot-at robot1 tile_1-3): 0.97}
  (right robot1 tile_3-2 tile_2-1):
    success: 0.945
    effects: {(clear tile_2-1): 0.983, (clear tile_3-2): 0.983, (robot-at robot1 tile_3-2): 0.989,
      (robot-at robot1 tile_2-1): 0.989}
  (right robot1 tile_3-2 tile_2-2):
    success: 0.937
    effects: {(clear tile_2-2): 0.99, (clear tile_3-2): 0.99, (robot-at robot1 tile_3-2): 0.964,
      (robot-at robot1 tile_2-2): 0.964}
  (right robot1 tile_3-2 tile_2-3):
    success: 0.918
    effects: {(clear tile_2-3): 0.983, (clear tile_3-2): 0.983, (robot-at robot1 tile_3-2): 0.986,
      (robot-at robot1 tile_2-3): 0.986}
  (right robot1 tile_3-2 tile_3-1):
    success: 0.93
    effects: {(clear tile_3-1): 0.989, (clear tile_3-2): 0.989, (robot-at robot1 tile_3-2): 0.976,
      (robot-at robot1 tile_3-1): 0.976}
  (right robot1 tile_3-2 tile_3-2):
    success: 0.921
    effects: {(clear tile_3-2): 0.998, (robot-at robot1 tile_3-2): 0.969}
  (right robot1 tile_3-2 tile_3-3):
    success: 0.935
    effects: {(clear tile_3-3): 0.976, (clear tile_3-2): 0.976, (robot-at robot1 tile_3-2): 0.955,
      (robot-at robot1 tile_3-3): 0.955}
  (right robot1 tile_3-3 tile_0-1):
    success: 0.968
    effects: {(clear tile_0-1): 0.995, (clear tile_3-3): 0.995, (robot-at robot1 tile_3-3): 0.959,
      (robot-at robot1 tile_0-1): 0.959}
  (right robot1 tile_3-3 tile_0-2):
    success: 0.955
    effects: {(clear tile_0-2): 0.995, (clear tile_3-3): 0.995, (robot-at robot1 tile_3-3): 0.951,
      (robot-at robot1 tile_0-2): 0.951}
  (right robot1 tile_3-3 tile_0-3):
    success: 0.939
    effects: {(clear tile_0-3): 0.997, (clear tile_3-3): 0.997, (robot-at robot1 tile_3-3): 0.953,
      (robot-at robot1 tile_0-3): 0.953}
  (right robot1 tile_3-3 tile_1-1):
    success: 0.961
    effects: {(clear tile_1-1): 0.961, (clear tile_3-3): 0.961, (robot-at robot1 tile_3-3): 0.963,
      (robot-at robot1 tile_1-1): 0.963}
  (right robot1 tile_3-3 tile_1-2):
    success: 0.922
    effects: {(clear tile_1-2): 0.999, (clear tile_3-3): 0.999, (robot-at robot1 tile_3-3): 0.962,
      (robot-at robot1 tile_1-2): 0.962}
  (right robot1 tile_3-3 tile_1-3):
    success: 0.929
    effects: {(clear tile_1-3): 0.959, (clear tile_3-3): 0.959, (robot-at robot1 tile_3-3): 0.956,
      (robot-at robot1 tile_1-3): 0.956}
  (right robot1 tile_3-3 tile_2-1):
    success: 0.984
    effects: {(clear tile_2-1): 0.971, (clear tile_3-3): 0.971, (robot-at robot1 tile_3-3): 0.97,
      (robot-at robot1 tile_2-1): 0.97}
  (right robot1 tile_3-3 tile_2-2):
    success: 0.983
    effects: {(clear tile_2-2): 0.992, (clear tile_3-3): 0.992, (robot-at robot1 tile_3-3): 0.962,
      (robot-at robot1 tile_2-2): 0.962}
  (right robot1 tile_3-3 tile_2-3):
    success: 0.978
    effects: {(clear tile_2-3): 0.977, (clear tile_3-3): 0.977, (robot-at robot1 tile_3-3): 0.951,
      (robot-at robot1 tile_2-3): 0.951}
  (right robot1 tile_3-3 tile_3-1):
    success: 0.953
    effects: {(clear tile_3-1): 0.98, (clear tile_3-3): 0.98, (robot-at robot1 tile_3-3): 0.961,
      (robot-at robot1 tile_3-1): 0.961}
  (right robot1 tile_3-3 tile_3-2):
    success: 0.918
    effects: {(clear tile_3-2): 0.957, (clear tile_3-3): 0.957, (robot-at robot1 tile_3-3): 0.998,
      (robot-at robot1 tile_3-2): 0.998}
  (right robot1 tile_3-3 tile_3-3):
    success: 0.936
    effects: {(clear tile_3-3): 0.961, (robot-at robot1 tile_3-3): 0.989}
  (right robot2 tile_0-1 tile_0-1):
    success: 0.975
    effects: {(clear tile_0-1): 0.994, (robot-at robot2 tile_0-1): 0.974}
  (right robot2 tile_0-1 tile_0-2):
    success: 0.9
    effects: {(clear tile_0-2): 0.987, (clear tile_0-1): 0.987, (robot-at robot2 tile_0-1): 0.987,
      (robot-at robot2 tile_0-2): 0.987}
  (right robot2 tile_0-1 tile_0-3):
    success: 0.931
    effects: {(clear tile_0-3): 0.975, (clear tile_0-1): 0.975, (robot-at robot2 tile_0-1): 0.95,
      (robot-at robot2 tile_0-3): 0.95}
  (right robot2 tile_0-1 tile_1-1):
    success: 0.946
    effects: {(clear tile_1-1): 0.968, (clear tile_0-1): 0.968, (robot-at robot2 tile_0-1): 0.988,
      (robot-at robot2 tile_1-1): 0.988}
  (right robot2 tile_0-1 tile_1-2):
    success: 0.943
    effects: {(clear tile_1-2): 0.987, (clear tile_0-1): 0.987, (robot-at robot2 tile_0-1): 0.96,
      (robot-at robot2 tile_1-2): 0.96}
  (right robot2 tile_0-1 tile_1-3):
    success: 0.908
    effects: {(clear tile_1-3): 0.958, (clear tile_0-1): 0.958, (robot-at robot2 tile_0-1): 0.974,
      (robot-at robot2 tile_1-3): 0.974}
  (right robot2 tile_0-1 tile_2-1):
    success: 0.948
    effects: {(clear tile_2-1): 0.979, (clear tile_0-1): 0.979, (robot-at robot2 tile_0-1): 0.976,
      (robot-at robot2 tile_2-1): 0.976}
  (right robot2 tile_0-1 tile_2-2):
    success: 0.968
    effects: {(clear tile_2-2): 0.955, (clear tile_0-1): 0.955, (robot-at robot2 tile_0-1): 0.983,
      (robot-at robot2 tile_2-2): 0.983}
  (right robot2 tile_0-1 tile_2-3):
    success: 0.926
    effects: {(clear tile_2-3): 0.967, (clear tile_0-1): 0.967, (robot-at robot2 tile_0-1): 0.998,
      (robot-at robot2 tile_2-3): 0.998}
  (right robot2 tile_0-1 tile_3-1):
    success: 0.921
    effects: {(clear tile_3-1): 0.998, (clear tile_0-1): 0.998, (robot-at robot2 tile_0-1): 0.997,
      (robot-at robot2 tile_3-1): 0.997}
  (right robot2 tile_0-1 tile_3-2):
    success: 0.907
    effects: {(clear tile_3-2): 0.994, (clear tile_0-1): 0.994, (robot-at robot2 tile_0-1): 0.997,
      (robot-at robot2 tile_3-2): 0.997}
  (right robot2 tile_0-1 tile_3-3):
    success: 0.917
    effects: {(clear tile_3-3): 0.999, (clear tile_0-1): 0.999, (robot-at robot2 tile_0-1): 0.985,
      (robot-at robot2 tile_3-3): 0.985}
  (right robot2 tile_0-2 tile_0-1):
    success: 0.976
    effects: {(clear tile_0-1): 0.982, (clear tile_0-2): 0.982, (robot-at robot2 tile_0-2): 0.985,
      (robot-at robot2 tile_0-1): 0.985}
  (right robot2 tile_0-2 tile_0-2):
    success: 0.908
    effects: {(clear tile_0-2): 0.964, (robot-at robot2 tile_0-2): 0.964}
  (right robot2 tile_0-2 tile_0-3):
    success: 0.919
    effects: {(clear tile_0-3): 0.989, (clear tile_0-2): 0.989, (robot-at robot2 tile_0-2): 0.993,
      (robot-at robot2 tile_0-3): 0.993}
  (right robot2 tile_0-2 tile_1-1):
    success: 0.965
    effects: {(clear tile_1-1): 0.98, (clear tile_0-2): 0.98, (robot-at robot2 tile_0-2): 0.954,
      (robot-at robot2 tile_1-1): 0.954}
  (right robot2 tile_0-2 tile_1-2):
    success: 0.967
    effects: {(clear tile_1-2): 0.994, (clear tile_0-2): 0.994, (robot-at robot2 tile_0-2): 0.996,
      (robot-at robot2 tile_1-2): 0.996}
  (right robot2 tile_0-2 tile_1-3):
    success: 0.901
    effects: {(clear tile_1-3): 0.992, (clear tile_0-2): 0.992, (robot-at robot2 tile_0-2): 0.961,
      (robot-at robot2 tile_1-3): 0.961}
  (right robot2 tile_0-2 tile_2-1):
    success: 0.97
    effects: {(clear tile_2-1): 0.951, (clear tile_0-2): 0.951, (robot-at robot2 tile_0-2): 0.994,
      (robot-at robot2 tile_2-1): 0.994}
  (right robot2 tile_0-2 tile_2-2):
    success: 0.987
    effects: {(clear tile_2-2): 0.98, (clear tile_0-2): 0.98, (robot-at robot2 tile_0-2): 0.999,
      (robot-at robot2 tile_2-2): 0.999}
  (right robot2 tile_0-2 tile_2-3):
    success: 0.926
    effects: {(clear tile_2-3): 0.985, (clear tile_0-2): 0.985, (robot-at robot2 tile_0-2): 0.955,
      (robot-at robot2 tile_2-3): 0.955}
  (right robot2 tile_0-2 tile_3-1):
    success: 0.94
    effects: {(clear tile_3-1): 0.972, (clear tile_0-2): 0.972, (robot-at robot2 tile_0-2): 0.966,
      (robot-at robot2 tile_3-1): 0.966}
  (right robot2 tile_0-2 tile_3-2):
    success: 0.937
    effects: {(robot-at robot2 tile_0-2): 0.993, (robot-at robot2 tile_3-2): 0.993}
  (right robot2 tile_0-2 tile_3-3):
    success: 0.904
    effects: {(clear tile_3-3): 0.983, (clear tile_0-2): 0.983, (robot-at robot2 tile_0-2): 0.963,
      (robot-at robot2 tile_3-3): 0.963}
  (right robot2 tile_0-3 tile_0-1):
    success: 0.988
    effects: {(clear tile_0-1): 0.956, (clear tile_0-3): 0.956, (robot-at robot2 tile_0-3): 0.955,
      (robot-at robot2 tile_0-1): 0.955}
  (right robot2 tile_0-3 tile_0-2):
    success: 0.927
    effects: {(clear tile_0-2): 0.957, (clear tile_0-3): 0.957, (robot-at robot2 tile_0-3): 0.98,
      (robot-at robot2 tile_0-2): 0.98}
  (right robot2 tile_0-3 tile_0-3):
    success: 0.903
    effects: {(robot-at robot2 tile_0-3): 0.955}
  (right robot2 tile_0-3 tile_1-1):
    success: 0.931
    effects: {(clear tile_1-1): 0.973, (clear tile_0-3): 0.973, (robot-at robot2 tile_0-3): 0.997,
      (robot-at robot2 tile_1-1): 0.997}
  (right robot2 tile_0-3 tile_1-2):
    success: 0.957
    effects: {(robot-at robot2 tile_0-3): 0.978, (robot-at robot2 tile_1-2): 0.978}
  (right robot2 tile_0-3 tile_1-3):
    success: 0.903
    effects: {(clear tile_1-3): 0.994, (clear tile_0-3): 0.994, (robot-at robot2 tile_0-3): 0.956,
      (robot-at robot2 tile_1-3): 0.956}
  (right robot2 tile_0-3 tile_2-1):
    success: 0.934
    effects: {(clear tile_2-1): 0.953, (clear tile_0-3): 0.953, (robot-at robot2 tile_0-3): 0.966,
      (robot-at robot2 tile_2-1): 0.966}
  (right robot2 tile_0-3 tile_2-2):
    success: 0.916
    effects: {(clear tile_2-2): 0.975, (clear tile_0-3): 0.975, (robot-at robot2 tile_0-3): 0.986,
      (robot-at robot2 tile_2-2): 0.986}
  (right robot2 tile_0-3 tile_2-3):
    success: 0.927
    effects: {(clear tile_2-3): 0.982, (clear tile_0-3): 0.982, (robot-at robot2 tile_0-3): 0.974,
      (robot-at robot2 tile_2-3): 0.974}
  (right robot2 tile_0-3 tile_3-1):
    success: 0.974
    effects: {(clear tile_3-1): 0.991, (clear tile_0-3): 0.991, (robot-at robot2 tile_0-3): 0.967,
      (robot-at robot2 tile_3-1): 0.967}
  (right robot2 tile_0-3 tile_3-2):
    success: 0.99
    effects: {(clear tile_3-2): 0.963, (clear tile_0-3): 0.963, (robot-at robot2 tile_0-3): 0.953,
      (robot-at robot2 tile_3-2): 0.953}
  (right robot2 tile_0-3 tile_3-3):
    success: 0.919
    effects: {(clear tile_3-3): 0.991, (clear tile_0-3): 0.991, (robot-at robot2 tile_0-3): 0.99,
      (robot-at robot2 tile_3-3): 0.99}
  (right robot2 tile_1-1 tile_0-1):
    success: 0.93
    effects: {(clear tile_0-1): 0.985, (clear tile_1-1): 0.985, (robot-at robot2 tile_1-1): 0.979,
      (robot-at robot2 tile_0-1): 0.979}
  (right robot2 tile_1-1 tile_0-2):
    success: 0.929
    effects: {(clear tile_0-2): 0.965, (clear tile_1-1): 0.965, (robot-at robot2 tile_1-1): 0.986,
      (robot-at robot2 tile_0-2): 0.986}
  (right robot2 tile_1-1 tile_0-3):
    success: 0.928
    effects: {(clear tile_0-3): 0.956, (clear tile_1-1): 0.956, (robot-at robot2 tile_1-1): 0.987,
      (robot-at robot2 tile_0-3): 0.987}
  (right robot2 tile_1-1 tile_1-1):
    success: 0.957
    effects: {(clear tile_1-1): 0.989, (robot-at robot2 tile_1-1): 0.985}
  (right robot2 tile_1-1 tile_1-2):
    success: 0.923
    effects: {(clear tile_1-2): 0.957, (clear tile_1-1): 0.957, (robot-at robot2 tile_1-1): 0.981,
      (robot-at robot2 tile_1-2): 0.981}
  (right robot2 tile_1-1 tile_1-3):
    success: 0.913
    effects: {(clear tile_1-3): 0.97, (clear tile_1-1): 0.97, (robot-at robot2 tile_1-1): 0.955,
      (robot-at robot2 tile_1-3): 0.955}
  (right robot2 tile_1-1 tile_2-1):
    success: 0.976
    effects: {(clear tile_2-1): 0.983, (clear tile_1-1): 0.983, (robot-at robot2 tile_1-1): 0.992,
      (robot-at robot2 tile_2-1): 0.992}
  (right robot2 tile_1-1 tile_2-2):
    success: 0.954
    effects: {(clear tile_2-2): 0.981, (clear tile_1-1): 0.981, (robot-at robot2 tile_1-1): 0.977,
      (robot-at robot2 tile_2-2): 0.977}
  (right robot2 tile_1-1 tile_2-3):
    success: 0.956
    effects: {(clear tile_2-3): 0.998, (clear tile_1-1): 0.998, (robot-at robot2 tile_1-1): 0.983,
      (robot-at robot2 tile_2-3): 0.983}
  (right robot2 tile_1-1 tile_3-1):
    success: 0.91
    effects: {(clear tile_3-1): 0.953, (clear tile_1-1): 0.953, (robot-at robot2 tile_1-1): 0.968,
      (robot-at robot2 tile_3-1): 0.968}
  (right robot2 tile_1-1 tile_3-2):
    success: 0.987
    effects: {(clear tile_3-2): 0.953, (clear tile_1-1): 0.953, (robot-at robot2 tile_1-1): 0.99,
      (robot-at robot2 tile_3-2): 0.99}
  (right robot2 tile_1-1 tile_3-3):
    success: 0.986
    effects: {(clear tile_3-3): 0.952, (clear tile_1-1): 0.952, (robot-at robot2 tile_1-1): 0.964,
      (robot-at robot2 tile_3-3): 0.964}
  (right robot2 tile_1-2 tile_0-1):
    success: 0.953
    effects: {(clear tile_0-1): 0.976, (clear tile_1-2): 0.976, (robot-at robot2 tile_1-2): 0.975,
      (robot-at robot2 tile_0-1): 0.975}
  (right robot2 tile_1-2 tile_0-2):
    success: 0.916
    effects: {(clear tile_0-2): 0.985, (clear tile_1-2): 0.985, (robot-at robot2 tile_1-2): 0.983,
      (robot-at robot2 tile_0-2): 0.983}
  (right robot2 tile_1-2 tile_0-3):
    success: 0.945
    effects: {(clear tile_0-3): 0.953, (clear tile_1-2): 0.953, (robot-at robot2 tile_1-2): 0.959,
      (robot-at robot2 tile_0-3): 0.959}
  (right robot2 tile_1-2 tile_1-1):
    success: 0.913
    effects: {(clear tile_1-1): 0.972, (clear tile_1-2): 0.972, (robot-at robot2 tile_1-2): 0.956,
      (robot-at robot2 tile_1-1): 0.956}
  (right robot2 tile_1-2 tile_1-2):
    success: 0.978
    effects: {(clear tile_1-2): 0.964, (robot-at robot2 tile_1-2): 0.985}
  (right robot2 tile_1-2 tile_1-3):
    success: 0.989
    effects: {(clear tile_1-3): 0.955, (clear tile_1-2): 0.955, (robot-at robot2 tile_1-2): 0.998,
      (robot-at robot2 tile_1-3): 0.998}
  (right robot2 tile_1-2 tile_2-1):
    success: 0.929
    effects: {(clear tile_2-1): 0.975, (clear tile_1-2): 0.975, (robot-at robot2 tile_1-2): 0.979,
      (robot-at robot2 tile_2-1): 0.979}
  (right robot2 tile_1-2 tile_2-2):
    success: 0.976
    effects: {(clear tile_2-2): 0.951, (clear tile_1-2): 0.951, (robot-at robot2 tile_1-2): 0.974,
      (robot-at robot2 tile_2-2): 0.974}
  (right robot2 tile_1-2 tile_2-3):
    success: 0.958
    effects: {(robot-at robot2 tile_1-2): 0.99, (robot-at robot2 tile_2-3): 0.99}
  (right robot2 tile_1-2 tile_3-1):
    success: 0.975
    effects: {(clear tile_3-1): 0.977, (clear tile_1-2): 0.977, (robot-at robot2 tile_1-2): 0.972,
      (robot-at robot2 tile_3-1): 0.972}
  (right robot2 tile_1-2 tile_3-2):
    success: 0.962
    effects: {(clear tile_3-2): 0.972, (clear tile_1-2): 0.972, (robot-at robot2 tile_1-2): 0.979,
      (robot-at robot2 tile_3-2): 0.979}
  (right robot2 tile_1-2 tile_3-3):
    success: 0.971
    effects: {(clear tile_3-3): 0.982, (clear tile_1-2): 0.982, (robot-at robot2 tile_1-2): 0.967,
      (robot-at robot2 tile_3-3): 0.967}
  (right robot2 tile_1-3 tile_0-1):
    success: 0.959
    effects: {(clear tile_0-1): 0.966, (clear tile_1-3): 0.966, (robot-at robot2 tile_1-3): 0.963,
      (robot-at robot2 tile_0-1): 0.963}
  (right robot2 tile_1-3 tile_0-2):
    success: 0.981
    effects: {(clear tile_0-2): 0.951, (clear tile_1-3): 0.951, (robot-at robot2 tile_1-3): 0.966,
      (robot-at robot2 tile_0-2): 0.966}
  (right robot2 tile_1-3 tile_0-3):
    success: 0.938
    effects: {(clear tile_0-3): 0.964, (clear tile_1-3): 0.964, (robot-at robot2 tile_1-3): 0.956,
      (robot-at robot2 tile_0-3): 0.956}
  (right robot2 tile_1-3 tile_1-1):
    success: 0.978
    effects: {(clear tile_1-1): 0.976, (clear tile_1-3): 0.976, (robot-at robot2 tile_1-3): 0.985,
      (robot-at robot2 tile_1-1): 0.985}
  (right robot2 tile_1-3 tile_1-2):
    success: 0.958
    effects: {(robot-at robot2 tile_1-3): 0.977, (robot-at robot2 tile_1-2): 0.977}
  (right robot2 tile_1-3 tile_1-3):
    success: 0.954
    effects: {(clear tile_1-3): 0.984, (robot-at robot2 tile_1-3): 0.97}
  (right robot2 tile_1-3 tile_2-1):
    success: 0.987
    effects: {(clear tile_2-1): 0.985, (clear tile_1-3): 0.985, (robot-at robot2 tile_1-3): 0.98,
      (robot-at robot2 tile_2-1): 0.98}
  (right robot2 tile_1-3 tile_2-2):
    success: 0.98
    effects: {(clear tile_2-2): 0.956, (clear tile_1-3): 0.956, (robot-at robot2 tile_1-3): 0.996,
      (robot-at robot2 tile_2-2): 0.996}
  (right robot2 tile_1-3 tile_2-3):
    success: 0.971
    effects: {(clear tile_2-3): 0.989, (clear tile_1-3): 0.989, (robot-at robot2 tile_1-3): 0.959,
      (robot-at robot2 tile_2-3): 0.959}
  (right robot2 tile_1-3 tile_3-1):
    success: 0.987
    effects: {(clear tile_3-1): 0.998, (clear tile_1-3): 0.998, (robot-at robot2 tile_1-3): 0.991,
      (robot-at robot2 tile_3-1): 0.991}
  (right robot2 tile_1-3 tile_3-2):
    success: 0.935
    effects: {(clear tile_3-2): 0.957, (clear tile_1-3): 0.957, (robot-at robot2 tile_1-3): 0.956,
      (robot-at robot2 tile_3-2): 0.956}
  (right robot2 tile_1-3 tile_3-3):
    success: 0.965
    effects: {(clear tile_3-3): 0.985, (clear tile_1-3): 0.985, (robot-at robot2 tile_1-3): 0.978,
      (robot-at robot2 tile_3-3): 0.978}
  (right robot2 tile_2-1 tile_0-1):
    success: 0.969
    effects: {(clear tile_0-1): 0.977, (clear tile_2-1): 0.977, (robot-at robot2 tile_2-1): 0.974,
      (robot-at robot2 tile_0-1): 0.974}
  (right robot2 tile_2-1 tile_0-2):
    success: 0.989
    effects: {(clear tile_0-2): 0.972, (clear tile_2-1): 0.972, (robot-at robot2 tile_2-1): 0.991,
      (robot-at robot2 tile_0-2): 0.991}
  (right robot2 tile_2-1 tile_0-3):
    success: 0.906
    effects: {(clear tile_0-3): 0.96, (clear tile_2-1): 0.96, (robot-at robot2 tile_2-1): 0.987,
      (robot-at robot2 tile_0-3): 0.987}
  (right robot2 tile_2-1 tile_1-1):
    success: 0.97
    effects: {(clear tile_1-1): 0.975, (clear tile_2-1): 0.975, (robot-at robot2 tile_2-1): 0.996,
      (robot-at robot2 tile_1-1): 0.996}
  (right robot2 tile_2-1 tile_1-2):
    success: 0.986
    effects: {(clear tile_1-2): 0.988, (clear tile_2-1): 0.988, (robot-at robot2 tile_2-1): 0.965,
      (robot-at robot2 tile_1-2): 0.965}
  (right robot2 tile_2-1 tile_1-3):
    success: 0.963
    effects: {(clear tile_1-3): 0.955, (clear tile_2-1): 0.955, (robot-at robot2 tile_2-1): 0.985,
      (robot-at robot2 tile_1-3): 0.985}
  (right robot2 tile_2-1 tile_2-1):
    success: 0.96
    effects: {(clear tile_2-1): 0.969, (robot-at robot2 tile_2-1): 0.986}
  (right robot2 tile_2-1 tile_2-2):
    success: 0.971
    effects: {(clear tile_2-2): 0.999, (clear tile_2-1): 0.999, (robot-at robot2 tile_2-1): 0.985,
      (robot-at robot2 tile_2-2): 0.985}
  (right robot2 tile_2-1 tile_2-3):
    success: 0.905
    effects: {(clear tile_2-3): 0.998, (clear tile_2-1): 0.998, (robot-at robot2 tile_2-1): 0.989,
      (robot-at robot2 tile_2-3): 0.989}
  (right robot2 tile_2-1 tile_3-1):
    success: 0.926
    effects: {(clear tile_3-1): 0.997, (clear tile_2-1): 0.997, (robot-at robot2 tile_2-1): 0.978,
      (robot-at robot2 tile_3-1): 0.978}
  (right robot2 tile_2-1 tile_3-2):
    success: 0.98
    effects: {(clear tile_3-2): 0.986, (clear tile_2-1): 0.986, (robot-at robot2 tile_2-1): 0.956,
      (robot-at robot2 tile_3-2): 0.956}
  (right robot2 tile_2-1 tile_3-3):
    success: 0.939
    effects: {(clear tile_3-3): 0.99, (clear tile_2-1): 0.99, (robot-at robot2 tile_2-1): 0.994,
      (robot-at robot2 tile_3-3): 0.994}
  (right robot2 tile_2-2 tile_0-1):
    success: 0.969
    effects: {(clear tile_0-1): 0.964, (clear tile_2-2): 0.964, (robot-at robot2 tile_2-2): 0.975,
      (robot-at robot2 tile_0-1): 0.975}
  (right robot2 tile_2-2 tile_0-2):
    success: 0.949
    effects: {(clear tile_0-2): 0.983, (clear tile_2-2): 0.983, (robot-at robot2 tile_2-2): 0.976,
      (robot-at robot2 tile_0-2): 0.976}
  (right robot2 tile_2-2 tile_0-3):
    success: 0.984
    effects: {(clear tile_0-3): 0.976, (clear tile_2-2): 0.976, (robot-at robot2 tile_2-2): 0.974,
      (robot-at robot2 tile_0-3): 0.974}
  (right robot2 tile_2-2 tile_1-1):
    success: 0.981
    effects: {(clear tile_1-1): 0.972, (clear tile_2-2): 0.972, (robot-at robot2 tile_2-2): 0.978,
      (robot-at robot2 tile_1-1): 0.978}
  (right robot2 tile_2-2 tile_1-2):
    success: 0.935
    effects: {(clear tile_1-2): 0.951, (clear tile_2-2): 0.951, (robot-at robot2 tile_2-2): 0.999,
      (robot-at robot2 tile_1-2): 0.999}
  (right robot2 tile_2-2 tile_1-3):
    success: 0.912
    effects: {(clear tile_1-3): 0.967, (clear tile_2-2): 0.967, (robot-at robot2 tile_2-2): 0.974,
      (robot-at robot2 tile_1-3): 0.974}
  (right robot2 tile_2-2 tile_2-1):
    success: 0.987
    effects: {(clear tile_2-1): 0.992, (clear tile_2-2): 0.992, (robot-at robot2 tile_2-2): 0.987,
      (robot-at robot2 tile_2-1): 0.987}
  (right robot2 tile_2-2 tile_2-2):
    success: 0.982
    effects: {(clear tile_2-2): 0.989, (robot-at robot2 tile_2-2): 0.96}
  (right robot2 tile_2-2 tile_2-3):
    success: 0.915
    effects: {(clear tile_2-3): 0.973, (clear tile_2-2): 0.973, (robot-at robot2 tile_2-2): 0.97,
      (robot-at robot2 tile_2-3): 0.97}
  (right robot2 tile_2-2 tile_3-1):
    success: 0.981
    effects: {(clear tile_3-1): 0.986, (clear tile_2-2): 0.986, (robot-at robot2 tile_2-2): 0.955,
      (robot-at robot2 tile_3-1): 0.955}
  (right robot2 tile_2-2 tile_3-2):
    success: 0.984
    effects: {(clear tile_3-2): 0.999, (clear tile_2-2): 0.999, (robot-at robot2 tile_2-2): 0.994,
      (robot-at robot2 tile_3-2): 0.994}
  (right robot2 tile_2-2 tile_3-3):
    success: 0.978
    effects: {(clear tile_3-3): 0.977, (clear tile_2-2): 0.977, (robot-at robot2 tile_2-2): 0.985,
      (robot-at robot2 tile_3-3): 0.985}
  (right robot2 tile_2-3 tile_0-1):
    success: 0.923
    effects: {(clear tile_0-1): 0.978, (clear tile_2-3): 0.978, (robot-at robot2 tile_2-3): 0.977,
      (robot-at robot2 tile_0-1): 0.977}
  (right robot2 tile_2-3 tile_0-2):
    success: 0.908
    effects: {(clear tile_0-2): 0.983, (clear tile_2-3): 0.983, (robot-at robot2 tile_2-3): 0.989,
      (robot-at robot2 tile_0-2): 0.989}
  (right robot2 tile_2-3 tile_0-3):
    success: 0.954
    effects: {(clear tile_0-3): 0.992, (clear tile_2-3): 0.992, (robot-at robot2 tile_2-3): 0.955,
      (robot-at robot2 tile_0-3): 0.955}
  (right robot2 tile_2-3 tile_1-1):
    success: 0.968
    effects: {(clear tile_1-1): 0.955, (clear tile_2-3): 0.955, (robot-at robot2 tile_2-3): 0.983,
      (robot-at robot2 tile_1-1): 0.983}
  (right robot2 tile_2-3 tile_1-2):
    success: 0.948
    effects: {(clear tile_1-2): 0.984, (clear tile_2-3): 0.984, (robot-at robot2 tile_2-3): 0.962,
      (robot-at robot2 tile_1-2): 0.962}
  (right robot2 tile_2-3 tile_1-3):
    success: 0.939
    effects: {(clear tile_1-3): 0.98, (clear tile_2-3): 0.98, (robot-at robot2 tile_2-3): 0.967,
      (robot-at robot2 tile_1-3): 0.967}
  (right robot2 tile_2-3 tile_2-1):
    success: 0.96
    effects: {(clear tile_2-1): 0.973, (clear tile_2-3): 0.973, (robot-at robot2 tile_2-3): 0.951,
      (robot-at robot2 tile_2-1): 0.951}
  (right robot2 tile_2-3 tile_2-2):
    success: 0.936
    effects: {(clear tile_2-2): 0.979, (clear tile_2-3): 0.979, (robot-at robot2 tile_2-3): 0.999,
      (robot-at robot2 tile_2-2): 0.999}
  (right robot2 tile_2-3 tile_2-3):
    success: 0.979
    effects: {(clear tile_2-3): 0.998, (robot-at robot2 tile_2-3): 0.974}
  (right robot2 tile_2-3 tile_3-1):
    success: 0.948
    effects: {(clear tile_3-1): 0.996, (clear tile_2-3): 0.996, (robot-at robot2 tile_2-3): 0.974,
      (robot-at robot2 tile_3-1): 0.974}
  (right robot2 tile_2-3 tile_3-2):
    success: 0.946
    effects: {(clear tile_3-2): 0.958, (clear tile_2-3): 0.958, (robot-at robot2 tile_2-3): 0.987,
      (robot-at robot2 tile_3-2): 0.987}
  (right robot2 tile_2-3 tile_3-3):
    success: 0.929
    effects: {(clear tile_3-3): 0.957, (clear tile_2-3): 0.957, (robot-at robot2 tile_2-3): 0.953,
      (robot-at robot2 tile_3-3): 0.953}
  (right robot2 tile_3-1 tile_0-1):
    success: 0.926
    effects: {(clear tile_0-1): 0.991, (clear tile_3-1): 0.991, (robot-at robot2 tile_3-1): 0.995,
      (robot-at robot2 tile_0-1): 0.995}
  (right robot2 tile_3-1 tile_0-2):
    success: 0.909
    effects: {(clear tile_0-2): 0.962, (clear tile_3-1): 0.962, (robot-at robot2 tile_3-1): 0.99,
      (robot-at robot2 tile_0-2): 0.99}
  (right robot2 tile_3-1 tile_0-3):
    success: 0.926
    effects: {(clear tile_0-3): 0.976, (clear tile_3-1): 0.976, (robot-at robot2 tile_3-1): 0.973,
      (robot-at robot2 tile_0-3): 0.973}
  (right robot2 tile_3-1 tile_1-1):
    success: 0.924
    effects: {(clear tile_1-1): 0.973, (clear tile_3-1): 0.973, (robot-at robot2 tile_3-1): 0.993,
      (robot-at robot2 tile_1-1): 0.993}
  (right robot2 tile_3-1 tile_1-2):
    success: 0.989
    effects: {(clear tile_1-2): 0.959, (clear tile_3-1): 0.959, (robot-at robot2 tile_3-1): 0.964,
      (robot-at robot2 tile_1-2): 0.964}
  (right robot2 tile_3-1 tile_1-3):
    success: 0.99
    effects: {(clear tile_1-3): 0.995, (clear tile_3-1): 0.995, (robot-at robot2 tile_3-1): 0.981,
      (robot-at robot2 tile_1-3): 0.981}
  (right robot2 tile_3-1 tile_2-1):
    success: 0.967
    effects: {(robot-at robot2 tile_3-1): 0.989, (robot-at robot2 tile_2-1): 0.989}
  (right robot2 tile_3-1 tile_2-2):
    success: 0.918
    effects: {(clear tile_2-2): 0.965, (clear tile_3-1): 0.965, (robot-at robot2 tile_3-1): 0.961,
      (robot-at robot2 tile_2-2): 0.961}
  (right robot2 tile_3-1 tile_2-3):
    success: 0.985
    effects: {(clear tile_2-3): 0.991, (clear tile_3-1): 0.991, (robot-at robot2 tile_3-1): 0.976,
      (robot-at robot2 tile_2-3): 0.976}
  (right robot2 tile_3-1 tile_3-1):
    success: 0.92
    effects: {(clear tile_3-1): 0.979, (robot-at robot2 tile_3-1): 0.954}
  (right robot2 tile_3-1 tile_3-2):
    success: 0.953
    effects: {(clear tile_3-2): 0.983, (clear tile_3-1): 0.983, (robot-at robot2 tile_3-1): 0.99,
      (robot-at robot2 tile_3-2): 0.99}
  (right robot2 tile_3-1 tile_3-3):
    success: 0.982
    effects: {(clear tile_3-3): 0.999, (clear tile_3-1): 0.999, (robot-at robot2 tile_3-1): 0.979,
      (robot-at robot2 tile_3-3): 0.979}
  (right robot2 tile_3-2 tile_0-1):
    success: 0.932
    effects: {(clear tile_0-1): 0.981, (clear tile_3-2): 0.981, (robot-at robot2 tile_3-2): 0.955,
      (robot-at robot2 tile_0-1): 0.955}
  (right robot2 tile_3-2 tile_0-2):
    success: 0.94
    effects: {(clear tile_0-2): 0.971, (clear tile_3-2): 0.971, (robot-at robot2 tile_3-2): 0.956,
      (robot-at robot2 tile_0-2): 0.956}
  (right robot2 tile_3-2 tile_0-3):
    success: 0.905
    effects: {(clear tile_0-3): 0.953, (clear tile_3-2): 0.953, (robot-at robot2 tile_3-2): 0.975,
      (robot-at robot2 tile_0-3): 0.975}
  (right robot2 tile_3-2 tile_1-1):
    success: 0.948
    effects: {(clear tile_1-1): 0.958, (clear tile_3-2): 0.958, (robot-at robot2 tile_3-2): 0.957,
      (robot-at robot2 tile_1-1): 0.957}
  (right robot2 tile_3-2 tile_1-2):
    success: 0.976
    effects: {(clear tile_1-2): 0.964, (clear tile_3-2): 0.964, (robot-at robot2 tile_3-2): 0.993,
      (robot-at robot2 tile_1-2): 0.993}
  (right robot2 tile_3-2 tile_1-3):
    success: 0.98
    effects: {(clear tile_1-3): 0.976, (clear tile_3-2): 0.976, (robot-at robot2 tile_3-2): 0.982,
      (robot-at robot2 tile_1-3): 0.982}
  (right robot2 tile_3-2 tile_2-1):
    success: 0.912
    effects: {(clear tile_2-1): 0.975, (clear tile_3-2): 0.975, (robot-at robot2 tile_3-2): 0.994,
      (robot-at robot2 tile_2-1): 0.994}
  (right robot2 tile_3-2 tile_2-2):
    success: 0.952
    effects: {(clear tile_2-2): 0.984, (clear tile_3-2): 0.984, (robot-at robot2 tile_3-2): 0.956,
      (robot-at robot2 tile_2-2): 0.956}
  (right robot2 tile_3-2 tile_2-3):
    success: 0.974
    effects: {(clear tile_2-3): 0.988, (clear tile_3-2): 0.988, (robot-at robot2 tile_3-2): 0.959,
      (robot-at robot2 tile_2-3): 0.959}
  (right robot2 tile_3-2 tile_3-1):
    success: 0.95
    effects: {(clear tile_3-1): 0.986, (clear tile_3-2): 0.986, (robot-at robot2 tile_3-2): 0.965,
      (robot-at robot2 tile_3-1): 0.965}
  (right robot2 tile_3-2 tile_3-2):
    success: 0.957
    effects: {(clear tile_3-2): 0.979}
  (right robot2 tile_3-2 tile_3-3):
    success: 0.943
    effects: {(clear tile_3-3): 0.983, (clear tile_3-2): 0.983, (robot-at robot2 tile_3-2): 0.998,
      (robot-at robot2 tile_3-3): 0.998}
  (right robot2 tile_3-3 tile_0-1):
    success: 0.932
    effects: {(clear tile_0-1): 0.987, (clear tile_3-3): 0.987, (robot-at robot2 tile_3-3): 0.966,
      (robot-at robot2 tile_0-1): 0.966}
  (right robot2 tile_3-3 tile_0-2):
    success: 0.963
    effects: {(clear tile_0-2): 0.963, (clear tile_3-3): 0.963, (robot-at robot2 tile_3-3): 0.999,
      (robot-at robot2 tile_0-2): 0.999}
  (right robot2 tile_3-3 tile_0-3):
    success: 0.908
    effects: {(clear tile_0-3): 0.969, (clear tile_3-3): 0.969, (robot-at robot2 tile_3-3): 0.991,
      (robot-at robot2 tile_0-3): 0.991}
  (right robot2 tile_3-3 tile_1-1):
    success: 0.94
    effects: {(clear tile_1-1): 0.967, (clear tile_3-3): 0.967, (robot-at robot2 tile_3-3): 0.982,
      (robot-at robot2 tile_1-1): 0.982}
  (right robot2 tile_3-3 tile_1-2):
    success: 0.947
    effects: {(clear tile_1-2): 0.951, (clear tile_3-3): 0.951, (robot-at robot2 tile_3-3): 0.956,
      (robot-at robot2 tile_1-2): 0.956}
  (right robot2 tile_3-3 tile_1-3):
    success: 0.912
    effects: {(clear tile_1-3): 0.988, (clear tile_3-3): 0.988, (robot-at robot2 tile_3-3): 0.988,
      (robot-at robot2 tile_1-3): 0.988}
  (right robot2 tile_3-3 tile_2-1):
    success: 0.937
    effects: {(clear tile_2-1): 0.987, (clear tile_3-3): 0.987, (robot-at robot2 tile_3-3): 0.967,
      (robot-at robot2 tile_2-1): 0.967}
  (right robot2 tile_3-3 tile_2-2):
    success: 0.949
    effects: {(clear tile_2-2): 0.994, (clear tile_3-3): 0.994, (robot-at robot2 tile_3-3): 0.99,
      (robot-at robot2 tile_2-2): 0.99}
  (right robot2 tile_3-3 tile_2-3):
    success: 0.934
    effects: {(clear tile_2-3): 0.987, (clear tile_3-3): 0.987, (robot-at robot2 tile_3-3): 0.998,
      (robot-at robot2 tile_2-3): 0.998}
  (right robot2 tile_3-3 tile_3-1):
    success: 0.933
    effects: {(clear tile_3-1): 0.981, (clear tile_3-3): 0.981, (robot-at robot2 tile_3-3): 0.953,
      (robot-at robot2 tile_3-1): 0.953}
  (right robot2 tile_3-3 tile_3-2):
    success: 0.936
    effects: {(clear tile_3-2): 0.969, (clear tile_3-3): 0.969, (robot-at robot2 tile_3-3): 0.973,
      (robot-at robot2 tile_3-2): 0.973}
  (right robot2 tile_3-3 tile_3-3):
    success: 0.92
    effects: {(clear tile_3-3): 0.979, (robot-at robot2 tile_3-3): 0.954}
  (up robot1 tile_0-1 tile_0-1):
    success: 0.954
    effects: {(clear tile_0-1): 0.966, (robot-at robot1 tile_0-1): 0.993}
  (up robot1 tile_0-1 tile_0-2):
    success: 0.973
    effects: {(clear tile_0-2): 0.965, (clear tile_0-1): 0.965, (robot-at robot1 tile_0-1): 0.951,
      (robot-at robot1 tile_0-2): 0.951}
  (up robot1 tile_0-1 tile_0-3):
    success: 0.956
    effects: {(clear tile_0-3): 0.957, (clear tile_0-1): 0.957, (robot-at robot1 tile_0-1): 0.989,
      (robot-at robot1 tile_0-3): 0.989}
  (up robot1 tile_0-1 tile_1-1):
    success: 0.948
    effects: {(clear tile_1-1): 0.985, (clear tile_0-1): 0.985, (robot-at robot1 tile_0-1): 0.95,
      (robot-at robot1 tile_1-1): 0.95}
  (up robot1 tile_0-1 tile_1-2):
    success: 0.954
    effects: {(clear tile_1-2): 0.975, (clear tile_0-1): 0.975, (robot-at robot1 tile_0-1): 0.959,
      (robot-at robot1 tile_1-2): 0.959}
  (up robot1 tile_0-1 tile_1-3):
    success: 0.976
    effects: {(clear tile_1-3): 0.966, (clear tile_0-1): 0.966, (robot-at robot1 tile_0-1): 0.979,
      (robot-at robot1 tile_1-3): 0.979}
  (up robot1 tile_0-1 tile_2-1):
    success: 0.944
    effects: {(clear tile_2-1): 0.991, (clear tile_0-1): 0.991, (robot-at robot1 tile_0-1): 0.956,
      (robot-at robot1 tile_2-1): 0.956}
  (up robot1 tile_0-1 tile_2-2):
    success: 0.98
    effects: {(clear tile_2-2): 0.973, (clear tile_0-1): 0.973, (robot-at robot1 tile_0-1): 0.995,
      (robot-at robot1 tile_2-2): 0.995}
  (up robot1 tile_0-1 tile_2-3):
    success: 0.917
    effects: {(clear tile_2-3): 0.959, (clear tile_0-1): 0.959, (robot-at robot1 tile_0-1): 0.988,
      (robot-at robot1 tile_2-3): 0.988}
  (up robot1 tile_0-1 tile_3-1):
    success: 0.909
    effects: {(clear tile_3-1): 0.981, (clear tile_0-1): 0.981, (robot-at robot1 tile_0-1): 0.958,
      (robot-at robot1 tile_3-1): 0.958}
  (up robot1 tile_0-1 tile_3-2):
    success: 0.938
    effects: {(clear tile_3-2): 0.958, (clear tile_0-1): 0.958, (robot-at robot1 tile_0-1): 0.991,
      (robot-at robot1 tile_3-2): 0.991}
  (up robot1 tile_0-1 tile_3-3):
    success: 0.957
    effects: {(clear tile_3-3): 0.968, (clear tile_0-1): 0.968, (robot-at robot1 tile_0-1): 0.971,
      (robot-at robot1 tile_3-3): 0.971}
  (up robot1 tile_0-2 tile_0-1):
    success: 0.921
    effects: {(clear tile_0-1): 0.973, (clear tile_0-2): 0.973, (robot-at robot1 tile_0-2): 0.98,
      (robot-at robot1 tile_0-1): 0.98}
  (up robot1 tile_0-2 tile_0-2):
    success: 0.954
    effects: {(clear tile_0-2): 0.996, (robot-at robot1 tile_0-2): 0.969}
  (up robot1 tile_0-2 tile_0-3):
    success: 0.923
    effects: {(clear tile_0-3): 0.95, (clear tile_0-2): 0.95, (robot-at robot1 tile_0-2): 0.975,
      (robot-at robot1 tile_0-3): 0.975}
  (up robot1 tile_0-2 tile_1-1):
    success: 0.961
    effects: {(clear tile_1-1): 0.987, (clear tile_0-2): 0.987, (robot-at robot1 tile_0-2): 0.951,
      (robot-at robot1 tile_1-1): 0.951}
  (up robot1 tile_0-2 tile_1-2):
    success: 0.971
    effects: {(clear tile_1-2): 0.959, (clear tile_0-2): 0.959, (robot-at robot1 tile_0-2): 0.967,
      (robot-at robot1 tile_1-2): 0.967}
  (up robot1 tile_0-2 tile_1-3):
    success: 0.905
    effects: {(clear tile_1-3): 0.959, (clear tile_0-2): 0.959, (robot-at robot1 tile_0-2): 0.968,
      (robot-at robot1 tile_1-3): 0.968}
  (up robot1 tile_0-2 tile_2-1):
    success: 0.987
    effects: {(clear tile_2-1): 0.955, (clear tile_0-2): 0.955, (robot-at robot1 tile_0-2): 0.976,
      (robot-at robot1 tile_2-1): 0.976}
  (up robot1 tile_0-2 tile_2-2):
    success: 0.946
    effects: {(clear tile_2-2): 0.997, (clear tile_0-2): 0.997, (robot-at robot1 tile_0-2): 0.98,
      (robot-at robot1 tile_2-2): 0.98}
  (up robot1 tile_0-2 tile_2-3):
    success: 0.911
    effects: {(clear tile_2-3): 0.957, (clear tile_0-2): 0.957, (robot-at robot1 tile_0-2): 0.956,
      (robot-at robot1 tile_2-3): 0.956}
  (up robot1 tile_0-2 tile_3-1):
    success: 0.927
    effects: {(clear tile_3-1): 0.981, (clear tile_0-2): 0.981, (robot-at robot1 tile_0-2): 0.976,
      (robot-at robot1 tile_3-1): 0.976}
  (up robot1 tile_0-2 tile_3-2):
    success: 0.908
    effects: {(clear tile_3-2): 0.97, (clear tile_0-2): 0.97, (robot-at robot1 tile_0-2): 0.995,
      (robot-at robot1 tile_3-2): 0.995}
  (up robot1 tile_0-2 tile_3-3):
    success: 0.954
    effects: {(clear tile_3-3): 0.981, (clear tile_0-2): 0.981, (robot-at robot1 tile_0-2): 0.958,
      (robot-at robot1 tile_3-3): 0.958}
  (up robot1 tile_0-3 tile_0-1):
    success: 0.957
    effects: {(clear tile_0-1): 0.954, (clear tile_0-3): 0.954, (robot-at robot1 tile_0-3): 0.98,
      (robot-at robot1 tile_0-1): 0.98}
  (up robot1 tile_0-3 tile_0-2):
    success: 0.935
    effects: {(clear tile_0-2): 0.984, (clear tile_0-3): 0.984, (robot-at robot1 tile_0-3): 0.959,
      (robot-at robot1 tile_0-2): 0.959}
  (up robot1 tile_0-3 tile_0-3):
    success: 0.969
    effects: {(clear tile_0-3): 0.953, (robot-at robot1 tile_0-3): 0.953}
  (up robot1 tile_0-3 tile_1-1):
    success: 0.925
    effects: {(clear tile_1-1): 0.993, (clear tile_0-3): 0.993, (robot-at robot1 tile_0-3): 0.973,
      (robot-at robot1 tile_1-1): 0.973}
  (up robot1 tile_0-3 tile_1-2):
    success: 0.924
    effects: {(clear tile_1-2): 0.99, (clear tile_0-3): 0.99, (robot-at robot1 tile_0-3): 0.958,
      (robot-at robot1 tile_1-2): 0.958}
  (up robot1 tile_0-3 tile_1-3):
    success: 0.911
    effects: {(clear tile_1-3): 0.958, (clear tile_0-3): 0.958, (robot-at robot1 tile_0-3): 0.958,
      (robot-at robot1 tile_1-3): 0.958}
  (up robot1 tile_0-3 tile_2-1):
    success: 0.962
    effects: {(clear tile_2-1): 0.966, (clear tile_0-3): 0.966, (robot-at robot1 tile_0-3): 0.976,
      (robot-at robot1 tile_2-1): 0.976}
  (up robot1 tile_0-3 tile_2-2):
    success: 0.912
    effects: {(clear tile_2-2): 0.988, (clear tile_0-3): 0.988, (robot-at robot1 tile_0-3): 0.975,
      (robot-at robot1 tile_2-2): 0.975}
  (up robot1 tile_0-3 tile_2-3):
    success: 0.921
    effects: {(clear tile_2-3): 0.995, (clear tile_0-3): 0.995, (robot-at robot1 tile_0-3): 0.989,
      (robot-at robot1 tile_2-3): 0.989}
  (up robot1 tile_0-3 tile_3-1):
    success: 0.906
    effects: {(clear tile_3-1): 0.987, (clear tile_0-3): 0.987, (robot-at robot1 tile_0-3): 0.964,
      (robot-at robot1 tile_3-1): 0.964}
  (up robot1 tile_0-3 tile_3-2):
    success: 0.964
    effects: {(clear tile_3-2): 0.966, (clear tile_0-3): 0.966, (robot-at robot1 tile_0-3): 0.994,
      (robot-at robot1 tile_3-2): 0.994}
  (up robot1 tile_0-3 tile_3-3):
    success: 0.929
    effects: {(clear tile_3-3): 0.973, (clear tile_0-3): 0.973, (robot-at robot1 tile_0-3): 0.979,
      (robot-at robot1 tile_3-3): 0.979}
  (up robot1 tile_1-1 tile_0-1):
    success: 0.967
    effects: {(clear tile_0-1): 0.995, (clear tile_1-1): 0.995, (robot-at robot1 tile_1-1): 0.999,
      (robot-at robot1 tile_0-1): 0.999}
  (up robot1 tile_1-1 tile_0-2):
    success: 0.975
    effects: {(clear tile_0-2): 0.977, (clear tile_1-1): 0.977, (robot-at robot1 tile_1-1): 0.983,
      (robot-at robot1 tile_0-2): 0.983}
  (up robot1 tile_1-1 tile_0-3):
    success: 0.938
    effects: {(clear tile_0-3): 0.966, (clear tile_1-1): 0.966, (robot-at robot1 tile_1-1): 0.999,
      (robot-at robot1 tile_0-3): 0.999}
  (up robot1 tile_1-1 tile_1-1):
    success: 0.936
    effects: {(clear tile_1-1): 0.998, (robot-at robot1 tile_1-1): 0.988}
  (up robot1 tile_1-1 tile_1-2):
    success: 0.939
    effects: {(clear tile_1-2): 0.967, (clear tile_1-1): 0.967, (robot-at robot1 tile_1-1): 0.974,
      (robot-at robot1 tile_1-2): 0.974}
  (up robot1 tile_1-1 tile_1-3):
    success: 0.972
    effects: {(clear tile_1-3): 0.956, (clear tile_1-1): 0.956, (robot-at robot1 tile_1-1): 0.981,
      (robot-at robot1 tile_1-3): 0.981}
  (up robot1 tile_1-1 tile_2-1):
    success: 0.911
    effects: {(clear tile_2-1): 0.987, (clear tile_1-1): 0.987, (robot-at robot1 tile_1-1): 0.953,
      (robot-at robot1 tile_2-1): 0.953}
  (up robot1 tile_1-1 tile_2-2):
    success: 0.904
    effects: {(clear tile_2-2): 0.985, (clear tile_1-1): 0.985, (robot-at robot1 tile_1-1): 0.962,
      (robot-at robot1 tile_2-2): 0.962}
  (up robot1 tile_1-1 tile_2-3):
    success: 0.912
    effects: {(clear tile_2-3): 0.967, (clear tile_1-1): 0.967, (robot-at robot1 tile_1-1): 0.951,
      (robot-at robot1 tile_2-3): 0.951}
  (up robot1 tile_1-1 tile_3-1):
    success: 0.95
    effects: {(clear tile_3-1): 0.998, (clear tile_1-1): 0.998, (robot-at robot1 tile_1-1): 0.967,
      (robot-at robot1 tile_3-1): 0.967}
  (up robot1 tile_1-1 tile_3-2):
    success: 0.939
    effects: {(clear tile_3-2): 0.987, (clear tile_1-1): 0.987, (robot-at robot1 tile_1-1): 0.954,
      (robot-at robot1 tile_3-2): 0.954}
  (up robot1 tile_1-1 tile_3-3):
    success: 0.929
    effects: {(clear tile_3-3): 0.951, (clear tile_1-1): 0.951, (robot-at robot1 tile_1-1): 0.99,
      (robot-at robot1 tile_3-3): 0.99}
  (up robot1 tile_1-2 tile_0-1):
    success: 0.976
    effects: {(clear tile_0-1): 0.998, (clear tile_1-2): 0.998, (robot-at robot1 tile_1-2): 0.989,
      (robot-at robot1 tile_0-1): 0.989}
  (up robot1 tile_1-2 tile_0-2):
    success: 0.921
    effects: {(clear tile_0-2): 0.963, (clear tile_1-2): 0.963, (robot-at robot1 tile_1-2): 0.96,
      (robot-at robot1 tile_0-2): 0.96}
  (up robot1 tile_1-2 tile_0-3):
    success: 0.916
    effects: {(clear tile_0-3): 0.98, (clear tile_1-2): 0.98, (robot-at robot1 tile_1-2): 0.968,
      (robot-at robot1 tile_0-3): 0.968}
  (up robot1 tile_1-2 tile_1-1):
    success: 0.975
    effects: {(clear tile_1-1): 0.988, (clear tile_1-2): 0.988, (robot-at robot1 tile_1-2): 0.953,
      (robot-at robot1 tile_1-1): 0.953}
  (up robot1 tile_1-2 tile_1-2):
    success: 0.931
    effects: {(clear tile_1-2): 0.961, (robot-at robot1 tile_1-2): 0.964}
  (up robot1 tile_1-2 tile_1-3):
    success: 0.962
    effects: {(clear tile_1-3): 0.99, (clear tile_1-2): 0.99, (robot-at robot1 tile_1-2): 0.977,
      (robot-at robot1 tile_1-3): 0.977}
  (up robot1 tile_1-2 tile_2-1):
    success: 0.915
    effects: {(clear tile_2-1): 0.975, (clear tile_1-2): 0.975, (robot-at robot1 tile_1-2): 0.968,
      (robot-at robot1 tile_2-1): 0.968}
  (up robot1 tile_1-2 tile_2-2):
    success: 0.971
    effects: {(clear tile_2-2): 0.985, (clear tile_1-2): 0.985, (robot-at robot1 tile_1-2): 0.981,
      (robot-at robot1 tile_2-2): 0.981}
  (up robot1 tile_1-2 tile_2-3):
    success: 0.93
    effects: {(clear tile_2-3): 0.992, (clear tile_1-2): 0.992, (robot-at robot1 tile_1-2): 0.966,
      (robot-at robot1 tile_2-3): 0.966}
  (up robot1 tile_1-2 tile_3-1):
    success: 0.962
    effects: {(clear tile_3-1): 0.988, (clear tile_1-2): 0.988, (robot-at robot1 tile_1-2): 0.999,
      (robot-at robot1 tile_3-1): 0.999}
  (up robot1 tile_1-2 tile_3-2):
    success: 0.974
    effects: {(clear tile_3-2): 0.987, (clear tile_1-2): 0.987, (robot-at robot1 tile_1-2): 0.977,
      (robot-at robot1 tile_3-2): 0.977}
  (up robot1 tile_1-2 tile_3-3):
    success: 0.961
    effects: {(clear tile_3-3): 0.964, (clear tile_1-2): 0.964, (robot-at robot1 tile_1-2): 0.978,
      (robot-at robot1 tile_3-3): 0.978}
  (up robot1 tile_1-3 tile_0-1):
    success: 0.936
    effects: {(clear tile_0-1): 0.958, (clear tile_1-3): 0.958, (robot-at robot1 tile_1-3): 0.969,
      (robot-at robot1 tile_0-1): 0.969}
  (up robot1 tile_1-3 tile_0-2):
    success: 0.969
    effects: {(clear tile_0-2): 0.975, (clear tile_1-3): 0.975, (robot-at robot1 tile_1-3): 0.965,
      (robot-at robot1 tile_0-2): 0.965}
  (up robot1 tile_1-3 tile_0-3):
    success: 0.91
    effects: {(clear tile_0-3): 0.972, (clear tile_1-3): 0.972, (robot-at robot1 tile_1-3): 0.958,
      (robot-at robot1 tile_0-3): 0.958}
  (up robot1 tile_1-3 tile_1-1):
    success: 0.909
    effects: {(clear tile_1-1): 0.994, (clear tile_1-3): 0.994, (robot-at robot1 tile_1-3): 0.974,
      (robot-at robot1 tile_1-1): 0.974}
  (up robot1 tile_1-3 tile_1-2):
    success: 0.96
    effects: {(clear tile_1-2): 0.968, (clear tile_1-3): 0.968, (robot-at robot1 tile_1-3): 0.972,
      (robot-at robot1 tile_1-2): 0.972}
  (up robot1 tile_1-3 tile_1-3):
    success: 0.904
    effects: {(clear tile_1-3): 0.981, (robot-at robot1 tile_1-3): 0.96}
  (up robot1 tile_1-3 tile_2-1):
    success: 0.908
    effects: {(clear tile_2-1): 0.95, (clear tile_1-3): 0.95, (robot-at robot1 tile_1-3): 0.989,
      (robot-at robot1 tile_2-1): 0.989}
  (up robot1 tile_1-3 tile_2-2):
    success: 0.966
    effects: {(clear tile_2-2): 0.968, (clear tile_1-3): 0.968, (robot-at robot1 tile_1-3): 0.976,
      (robot-at robot1 tile_2-2): 0.976}
  (up robot1 tile_1-3 tile_2-3):
    success: 0.969
    effects: {(clear tile_2-3): 0.987, (clear tile_1-3): 0.987, (robot-at robot1 tile_1-3): 0.98,
      (robot-at robot1 tile_2-3): 0.98}
  (up robot1 tile_1-3 tile_3-1):
    success: 0.944
    effects: {(clear tile_3-1): 0.983, (clear tile_1-3): 0.983, (robot-at robot1 tile_1-3): 0.954,
      (robot-at robot1 tile_3-1): 0.954}
  (up robot1 tile_1-3 tile_3-2):
    success: 0.981
    effects: {(clear tile_3-2): 0.977, (clear tile_1-3): 0.977, (robot-at robot1 tile_1-3): 0.982,
      (robot-at robot1 tile_3-2): 0.982}
  (up robot1 tile_1-3 tile_3-3):
    success: 0.901
    effects: {(clear tile_3-3): 0.959, (clear tile_1-3): 0.959, (robot-at robot1 tile_1-3): 0.989,
      (robot-at robot1 tile_3-3): 0.989}
  (up robot1 tile_2-1 tile_0-1):
    success: 0.909
    effects: {(clear tile_0-1): 0.997, (clear tile_2-1): 0.997, (robot-at robot1 tile_2-1): 0.951,
      (robot-at robot1 tile_0-1): 0.951}
  (up robot1 tile_2-1 tile_0-2):
    success: 0.94
    effects: {(clear tile_0-2): 0.962, (clear tile_2-1): 0.962, (robot-at robot1 tile_2-1): 0.987,
      (robot-at robot1 tile_0-2): 0.987}
  (up robot1 tile_2-1 tile_0-3):
    success: 0.956
    effects: {(clear tile_0-3): 0.964, (clear tile_2-1): 0.964, (robot-at robot1 tile_2-1): 0.97,
      (robot-at robot1 tile_0-3): 0.97}
  (up robot1 tile_2-1 tile_1-1):
    success: 0.939
    effects: {(clear tile_1-1): 0.962, (clear tile_2-1): 0.962, (robot-at robot1 tile_2-1): 0.988,
      (robot-at robot1 tile_1-1): 0.988}
  (up robot1 tile_2-1 tile_1-2):
    success: 0.963
    effects: {(clear tile_1-2): 0.997, (clear tile_2-1): 0.997, (robot-at robot1 tile_2-1): 0.982,
      (robot-at robot1 tile_1-2): 0.982}
  (up robot1 tile_2-1 tile_1-3):
    success: 0.983
    effects: {(clear tile_1-3): 0.995, (clear tile_2-1): 0.995, (robot-at robot1 tile_2-1): 0.97,
      (robot-at robot1 tile_1-3): 0.97}
  (up robot1 tile_2-1 tile_2-1):
    success: 0.92
    effects: {(clear tile_2-1): 0.979}
  (up robot1 tile_2-1 tile_2-2):
    success: 0.965
    effects: {(clear tile_2-2): 0.974, (clear tile_2-1): 0.974, (robot-at robot1 tile_2-1): 0.986,
      (robot-at robot1 tile_2-2): 0.986}
  (up robot1 tile_2-1 tile_2-3):
    success: 0.949
    effects: {(clear tile_2-3): 0.991, (clear tile_2-1): 0.991, (robot-at robot1 tile_2-1): 0.975,
      (robot-at robot1 tile_2-3): 0.975}
  (up robot1 tile_2-1 tile_3-1):
    success: 0.947
    effects: {(clear tile_3-1): 0.968, (clear tile_2-1): 0.968, (robot-at robot1 tile_2-1): 0.968,
      (robot-at robot1 tile_3-1): 0.968}
  (up robot1 tile_2-1 tile_3-2):
    success: 0.917
    effects: {(clear tile_3-2): 0.999, (clear tile_2-1): 0.999, (robot-at robot1 tile_2-1): 0.978,
      (robot-at robot1 tile_3-2): 0.978}
  (up robot1 tile_2-1 tile_3-3):
    success: 0.903
    effects: {(clear tile_3-3): 0.951, (clear tile_2-1): 0.951, (robot-at robot1 tile_2-1): 0.997,
      (robot-at robot1 tile_3-3): 0.997}
  (up robot1 tile_2-2 tile_0-1):
    success: 0.967
    effects: {(clear tile_0-1): 0.957, (clear tile_2-2): 0.957, (robot-at robot1 tile_2-2): 0.986,
      (robot-at robot1 tile_0-1): 0.986}
  (up robot1 tile_2-2 tile_0-2):
    success: 0.976
    effects: {(clear tile_0-2): 0.959, (clear tile_2-2): 0.959, (robot-at robot1 tile_2-2): 0.965,
      (robot-at robot1 tile_0-2): 0.965}
  (up robot1 tile_2-2 tile_0-3):
    success: 0.941
    effects: {(clear tile_0-3): 0.963, (clear tile_2-2): 0.963, (robot-at robot1 tile_2-2): 0.997,
      (robot-at robot1 tile_0-3): 0.997}
  (up robot1 tile_2-2 tile_1-1):
    success: 0.927
    effects: {(clear tile_1-1): 0.952, (clear tile_2-2): 0.952, (robot-at robot1 tile_2-2): 0.998,
      (robot-at robot1 tile_1-1): 0.998}
  (up robot1 tile_2-2 tile_1-2):
    success: 0.984
    effects: {(clear tile_1-2): 0.987, (clear tile_2-2): 0.987, (robot-at robot1 tile_2-2): 0.997,
      (robot-at robot1 tile_1-2): 0.997}
  (up robot1 tile_2-2 tile_1-3):
    success: 0.902
    effects: {(clear tile_1-3): 0.982, (clear tile_2-2): 0.982, (robot-at robot1 tile_2-2): 0.952,
      (robot-at robot1 tile_1-3): 0.952}
  (up robot1 tile_2-2 tile_2-1):
    success: 0.968
    effects: {(clear tile_2-1): 0.975, (clear tile_2-2): 0.975, (robot-at robot1 tile_2-2): 0.987,
      (robot-at robot1 tile_2-1): 0.987}
  (up robot1 tile_2-2 tile_2-2):
    success: 0.901
    effects: {(clear tile_2-2): 0.973, (robot-at robot1 tile_2-2): 0.994}
  (up robot1 tile_2-2 tile_2-3):
    success: 0.987
    effects: {(clear tile_2-3): 0.975, (clear tile_2-2): 0.975, (robot-at robot1 tile_2-2): 0.955,
      (robot-at robot1 tile_2-3): 0.955}
  (up robot1 tile_2-2 tile_3-1):
    success: 0.976
    effects: {(clear tile_3-1): 0.972, (clear tile_2-2): 0.972, (robot-at robot1 tile_2-2): 0.956,
      (robot-at robot1 tile_3-1): 0.956}
  (up robot1 tile_2-2 tile_3-2):
    success: 0.982
    effects: {(clear tile_3-2): 0.996, (clear tile_2-2): 0.996, (robot-at robot1 tile_2-2): 0.991,
      (robot-at robot1 tile_3-2): 0.991}
  (up robot1 tile_2-2 tile_3-3):
    success: 0.98
    effects: {(clear tile_3-3): 0.972, (clear tile_2-2): 0.972, (robot-at robot1 tile_2-2): 0.989,
      (robot-at robot1 tile_3-3): 0.989}
  (up robot1 tile_2-3 tile_0-1):
    success: 0.935
    effects: {(clear tile_0-1): 0.969, (clear tile_2-3): 0.969, (robot-at robot1 tile_2-3): 0.984,
      (robot-at robot1 tile_0-1): 0.984}
  (up robot1 tile_2-3 tile_0-2):
    success: 0.944
    effects: {(clear tile_0-2): 0.958, (clear tile_2-3): 0.958, (robot-at robot1 tile_2-3): 0.992,
      (robot-at robot1 tile_0-2): 0.992}
  (up robot1 tile_2-3 tile_0-3):
    success: 0.937
    effects: {(clear tile_0-3): 0.985, (clear tile_2-3): 0.985, (robot-at robot1 tile_2-3): 0.984,
      (robot-at robot1 tile_0-3): 0.984}
  (up robot1 tile_2-3 tile_1-1):
    success: 0.94
    effects: {(clear tile_1-1): 0.968, (clear tile_2-3): 0.968, (robot-at robot1 tile_2-3): 0.963,
      (robot-at robot1 tile_1-1): 0.963}
  (up robot1 tile_2-3 tile_1-2):
    success: 0.972
    effects: {(clear tile_1-2): 0.995, (clear tile_2-3): 0.995, (robot-at robot1 tile_2-3): 0.99,
      (robot-at robot1 tile_1-2): 0.99}
  (up robot1 tile_2-3 tile_1-3):
    success: 0.94
    effects: {(clear tile_1-3): 0.962, (clear tile_2-3): 0.962, (robot-at robot1 tile_2-3): 0.959,
      (robot-at robot1 tile_1-3): 0.959}
  (up robot1 tile_2-3 tile_2-1):
    success: 0.923
    effects: {(clear tile_2-1): 0.967, (clear tile_2-3): 0.967, (robot-at robot1 tile_2-3): 0.994,
      (robot-at robot1 tile_2-1): 0.994}
  (up robot1 tile_2-3 tile_2-2):
    success: 0.984
    effects: {(clear tile_2-2): 0.99, (clear tile_2-3): 0.99, (robot-at robot1 tile_2-3): 0.953,
      (robot-at robot1 tile_2-2): 0.953}
  (up robot1 tile_2-3 tile_2-3):
    success: 0.926
    effects: {(clear tile_2-3): 0.984, (robot-at robot1 tile_2-3): 0.988}
  (up robot1 tile_2-3 tile_3-1):
    success: 0.911
    effects: {(clear tile_3-1): 0.964, (clear tile_2-3): 0.964, (robot-at robot1 tile_2-3): 0.985,
      (robot-at robot1 tile_3-1): 0.985}
  (up robot1 tile_2-3 tile_3-2):
    success: 0.989
    effects: {(clear tile_3-2): 0.972, (clear tile_2-3): 0.972, (robot-at robot1 tile_2-3): 0.968,
      (robot-at robot1 tile_3-2): 0.968}
  (up robot1 tile_2-3 tile_3-3):
    success: 0.976
    effects: {(clear tile_3-3): 0.959, (clear tile_2-3): 0.959, (robot-at robot1 tile_2-3): 0.955,
      (robot-at robot1 tile_3-3): 0.955}
  (up robot1 tile_3-1 tile_0-1):
    success: 0.944
    effects: {(clear tile_0-1): 0.967, (clear tile_3-1): 0.967, (robot-at robot1 tile_3-1): 0.975,
      (robot-at robot1 tile_0-1): 0.975}
  (up robot1 tile_3-1 tile_0-2):
    success: 0.973
    effects: {(clear tile_0-2): 0.95, (clear tile_3-1): 0.95, (robot-at robot1 tile_3-1): 0.976,
      (robot-at robot1 tile_0-2): 0.976}
  (up robot1 tile_3-1 tile_0-3):
    success: 0.964
    effects: {(clear tile_0-3): 0.963, (clear tile_3-1): 0.963, (robot-at robot1 tile_3-1): 0.983,
      (robot-at robot1 tile_0-3): 0.983}
  (up robot1 tile_3-1 tile_1-1):
    success: 0.986
    effects: {(clear tile_1-1): 0.998, (clear tile_3-1): 0.998, (robot-at robot1 tile_3-1): 0.964,
      (robot-at robot1 tile_1-1): 0.964}
  (up robot1 tile_3-1 tile_1-2):
    success: 0.902
    effects: {(clear tile_1-2): 0.958, (clear tile_3-1): 0.958, (robot-at robot1 tile_3-1): 0.963,
      (robot-at robot1 tile_1-2): 0.963}
  (up robot1 tile_3-1 tile_1-3):
    success: 0.968
    effects: {(clear tile_1-3): 0.988, (clear tile_3-1): 0.988, (robot-at robot1 tile_3-1): 0.967,
      (robot-at robot1 tile_1-3): 0.967}
  (up robot1 tile_3-1 tile_2-1):
    success: 0.907
    effects: {(clear tile_2-1): 0.973, (clear tile_3-1): 0.973, (robot-at robot1 tile_3-1): 0.969,
      (robot-at robot1 tile_2-1): 0.969}
  (up robot1 tile_3-1 tile_2-2):
    success: 0.926
    effects: {(clear tile_2-2): 0.967, (clear tile_3-1): 0.967, (robot-at robot1 tile_3-1): 0.99,
      (robot-at robot1 tile_2-2): 0.99}
  (up robot1 tile_3-1 tile_2-3):
    success: 0.953
    effects: {(clear tile_2-3): 0.954, (clear tile_3-1): 0.954, (robot-at robot1 tile_3-1): 0.99,
      (robot-at robot1 tile_2-3): 0.99}
  (up robot1 tile_3-1 tile_3-1):
    success: 0.924
    effects: {(clear tile_3-1): 0.979, (robot-at robot1 tile_3-1): 0.962}
  (up robot1 tile_3-1 tile_3-2):
    success: 0.957
    effects: {(clear tile_3-2): 0.957, (clear tile_3-1): 0.957, (robot-at robot1 tile_3-1): 0.988,
      (robot-at robot1 tile_3-2): 0.988}
  (up robot1 tile_3-1 tile_3-3):
    success: 0.967
    effects: {(clear tile_3-3): 0.978, (clear tile_3-1): 0.978, (robot-at robot1 tile_3-1): 0.959,
      (robot-at robot1 tile_3-3): 0.959}
  (up robot1 tile_3-2 tile_0-1):
    success: 0.966
    effects: {(clear tile_0-1): 0.972, (clear tile_3-2): 0.972, (robot-at robot1 tile_3-2): 0.955,
      (robot-at robot1 tile_0-1): 0.955}
  (up robot1 tile_3-2 tile_0-2):
    success: 0.981
    effects: {(clear tile_0-2): 0.988, (clear tile_3-2): 0.988, (robot-at robot1 tile_3-2): 0.984,
      (robot-at robot1 tile_0-2): 0.984}
  (up robot1 tile_3-2 tile_0-3):
    success: 0.974
    effects: {(clear tile_0-3): 0.967, (clear tile_3-2): 0.967, (robot-at robot1 tile_3-2): 0.958,
      (robot-at robot1 tile_0-3): 0.958}
  (up robot1 tile_3-2 tile_1-1):
    success: 0.952
    effects: {(clear tile_1-1): 0.98, (clear tile_3-2): 0.98, (robot-at robot1 tile_3-2): 0.999,
      (robot-at robot1 tile_1-1): 0.999}
  (up robot1 tile_3-2 tile_1-2):
    success: 0.95
    effects: {(clear tile_1-2): 0.95, (clear tile_3-2): 0.95, (robot-at robot1 tile_3-2): 0.993,
      (robot-at robot1 tile_1-2): 0.993}
  (up robot1 tile_3-2 tile_1-3):
    success: 0.981
    effects: {(clear tile_1-3): 0.955, (clear tile_3-2): 0.955, (robot-at robot1 tile_3-2): 0.968,
      (robot-at robot1 tile_1-3): 0.968}
  (up robot1 tile_3-2 tile_2-1):
    success: 0.947
    effects: {(clear tile_2-1): 0.972, (clear tile_3-2): 0.972, (robot-at robot1 tile_3-2): 0.993,
      (robot-at robot1 tile_2-1): 0.993}
  (up robot1 tile_3-2 tile_2-2):
    success: 0.928
    effects: {(clear tile_2-2): 0.996, (clear tile_3-2): 0.996, (robot-at robot1 tile_3-2): 0.983,
      (robot-at robot1 tile_2-2): 0.983}
  (up robot1 tile_3-2 tile_2-3):
    success: 0.941
    effects: {(clear tile_2-3): 0.968, (clear tile_3-2): 0.968, (robot-at robot1 tile_3-2): 0.967,
      (robot-at robot1 tile_2-3): 0.967}
  (up robot1 tile_3-2 tile_3-1):
    success: 0.952
    effects: {(clear tile_3-1): 0.982, (clear tile_3-2): 0.982, (robot-at robot1 tile_3-2): 0.97,
      (robot-at robot1 tile_3-1): 0.97}
  (up robot1 tile_3-2 tile_3-2):
    success: 0.953
    effects: {(clear tile_3-2): 0.969, (robot-at robot1 tile_3-2): 0.965}
  (up robot1 tile_3-2 tile_3-3):
    success: 0.979
    effects: {(clear tile_3-3): 0.953, (clear tile_3-2): 0.953, (robot-at robot1 tile_3-2): 0.978,
      (robot-at robot1 tile_3-3): 0.978}
  (up robot1 tile_3-3 tile_0-1):
    success: 0.943
    effects: {(clear tile_0-1): 0.956, (clear tile_3-3): 0.956, (robot-at robot1 tile_3-3): 0.995,
      (robot-at robot1 tile_0-1): 0.995}
  (up robot1 tile_3-3 tile_0-2):
    success: 0.94
    effects: {(clear tile_0-2): 0.976, (clear tile_3-3): 0.976, (robot-at robot1 tile_3-3): 0.961,
      (robot-at robot1 tile_0-2): 0.961}
  (up robot1 tile_3-3 tile_0-3):
    success: 0.975
    effects: {(clear tile_0-3): 0.993, (clear tile_3-3): 0.993, (robot-at robot1 tile_3-3): 0.975,
      (robot-at robot1 tile_0-3): 0.975}
  (up robot1 tile_3-3 tile_1-1):
    success: 0.925
    effects: {(clear tile_1-1): 0.976, (clear tile_3-3): 0.976, (robot-at robot1 tile_3-3): 0.965,
      (robot-at robot1 tile_1-1): 0.965}
  (up robot1 tile_3-3 tile_1-2):
    success: 0.926
    effects: {(clear tile_1-2): 0.955, (clear tile_3-3): 0.955, (robot-at robot1 tile_3-3): 0.988,
      (robot-at robot1 tile_1-2): 0.988}
  (up robot1 tile_3-3 tile_1-3):
    success: 0.945
    effects: {(clear tile_1-3): 0.957, (clear tile_3-3): 0.957, (robot-at robot1 tile_3-3): 0.989,
      (robot-at robot1 tile_1-3): 0.989}
  (up robot1 tile_3-3 tile_2-1):
    success: 0.982
    effects: {(clear tile_2-1): 0.976, (clear tile_3-3): 0.976, (robot-at robot1 tile_3-3): 0.991,
      (robot-at robot1 tile_2-1): 0.991}
  (up robot1 tile_3-3 tile_2-2):
    success: 0.957
    effects: {(clear tile_2-2): 0.982, (clear tile_3-3): 0.982, (robot-at robot1 tile_3-3): 0.978,
      (robot-at robot1 tile_2-2): 0.978}
  (up robot1 tile_3-3 tile_2-3):
    success: 0.963
    effects: {(clear tile_2-3): 0.973, (clear tile_3-3): 0.973, (robot-at robot1 tile_3-3): 0.975,
      (robot-at robot1 tile_2-3): 0.975}
  (up robot1 tile_3-3 tile_3-1):
    success: 0.92
    effects: {(clear tile_3-1): 0.968, (clear tile_3-3): 0.968, (robot-at robot1 tile_3-3): 0.954,
      (robot-at robot1 tile_3-1): 0.954}
  (up robot1 tile_3-3 tile_3-2):
    success: 0.948
    effects: {(clear tile_3-2): 0.961, (clear tile_3-3): 0.961, (robot-at robot1 tile_3-3): 0.976,
      (robot-at robot1 tile_3-2): 0.976}
  (up robot1 tile_3-3 tile_3-3):
    success: 0.955
    effects: {(clear tile_3-3): 0.976, (robot-at robot1 tile_3-3): 0.995}
  (up robot2 tile_0-1 tile_0-1):
    success: 0.917
    effects: {(clear tile_0-1): 0.991, (robot-at robot2 tile_0-1): 0.983}
  (up robot2 tile_0-1 tile_0-2):
    success: 0.965
    effects: {(clear tile_0-2): 0.98, (clear tile_0-1): 0.98, (robot-at robot2 tile_0-1): 0.973,
      (robot-at robot2 tile_0-2): 0.973}
  (up robot2 tile_0-1 tile_0-3):
    success: 0.906
    effects: {(clear tile_0-3): 0.966, (clear tile_0-1): 0.966, (robot-at robot2 tile_0-1): 0.985,
      (robot-at robot2 tile_0-3): 0.985}
  (up robot2 tile_0-1 tile_1-1):
    success: 0.916
    effects: {(clear tile_1-1): 0.98, (clear tile_0-1): 0.98, (robot-at robot2 tile_0-1): 0.984,
      (robot-at robot2 tile_1-1): 0.984}
  (up robot2 tile_0-1 tile_1-2):
    success: 0.967
    effects: {(clear tile_1-2): 0.954, (clear tile_0-1): 0.954, (robot-at robot2 tile_0-1): 0.968,
      (robot-at robot2 tile_1-2): 0.968}
  (up robot2 tile_0-1 tile_1-3):
    success: 0.932
    effects: {(clear tile_1-3): 0.958, (clear tile_0-1): 0.958, (robot-at robot2 tile_0-1): 0.95,
      (robot-at robot2 tile_1-3): 0.95}
  (up robot2 tile_0-1 tile_2-1):
    success: 0.92
    effects: {(clear tile_2-1): 0.99, (clear tile_0-1): 0.99, (robot-at robot2 tile_0-1): 0.987,
      (robot-at robot2 tile_2-1): 0.987}
  (up robot2 tile_0-1 tile_2-2):
    success: 0.91
    effects: {(clear tile_2-2): 0.961, (clear tile_0-1): 0.961, (robot-at robot2 tile_0-1): 0.957,
      (robot-at robot2 tile_2-2): 0.957}
  (up robot2 tile_0-1 tile_2-3):
    success: 0.958
    effects: {(clear tile_2-3): 0.968, (clear tile_0-1): 0.968, (robot-at robot2 tile_0-1): 0.981,
      (robot-at robot2 tile_2-3): 0.981}
  (up robot2 tile_0-1 tile_3-1):
    success: 0.906
    effects: {(clear tile_3-1): 0.957, (clear tile_0-1): 0.957, (robot-at robot2 tile_0-1): 0.973,
      (robot-at robot2 tile_3-1): 0.973}
  (up robot2 tile_0-1 tile_3-2):
    success: 0.947
    effects: {(clear tile_3-2): 0.965, (clear tile_0-1): 0.965, (robot-at robot2 tile_0-1): 0.981,
      (robot-at robot2 tile_3-2): 0.981}
  (up robot2 tile_0-1 tile_3-3):
    success: 0.938
    effects: {(clear tile_3-3): 0.99, (clear tile_0-1): 0.99, (robot-at robot2 tile_0-1): 0.954,
      (robot-at robot2 tile_3-3): 0.954}
  (up robot2 tile_0-2 tile_0-1):
    success: 0.927
    effects: {(clear tile_0-1): 0.963, (clear tile_0-2): 0.963, (robot-at robot2 tile_0-2): 0.983,
      (robot-at robot2 tile_0-1): 0.983}
  (up robot2 tile_0-2 tile_0-2):
    success: 0.982
    effects: {(clear tile_0-2): 0.969, (robot-at robot2 tile_0-2): 0.952}
  (up robot2 tile_0-2 tile_0-3):
    success: 0.955
    effects: {(clear tile_0-3): 0.997, (clear tile_0-2): 0.997, (robot-at robot2 tile_0-2): 0.956,
      (robot-at robot2 tile_0-3): 0.956}
  (up robot2 tile_0-2 tile_1-1):
    success: 0.912
    effects: {(clear tile_1-1): 0.998, (clear tile_0-2): 0.998, (robot-at robot2 tile_0-2): 0.987,
      (robot-at robot2 tile_1-1): 0.987}
  (up robot2 tile_0-2 tile_1-2):
    success: 0.929
    effects: {(clear tile_1-2): 0.953, (clear tile_0-2): 0.953, (robot-at robot2 tile_0-2): 0.998,
      (robot-at robot2 tile_1-2): 0.998}
  (up robot2 tile_0-2 tile_1-3):
    success: 0.956
    effects: {(clear tile_1-3): 0.977, (clear tile_0-2): 0.977, (robot-at robot2 tile_0-2): 0.955,
      (robot-at robot2 tile_1-3): 0.955}
  (up robot2 tile_0-2 tile_2-1):
    success: 0.935
    effects: {(clear tile_2-1): 0.95, (clear tile_0-2): 0.95, (robot-at robot2 tile_0-2): 0.998,
      (robot-at robot2 tile_2-1): 0.998}
  (up robot2 tile_0-2 tile_2-2):
    success: 0.974
    effects: {(clear tile_2-2): 0.999, (clear tile_0-2): 0.999, (robot-at robot2 tile_0-2): 0.964,
      (robot-at robot2 tile_2-2): 0.964}
  (up robot2 tile_0-2 tile_2-3):
    success: 0.916
    effects: {(clear tile_2-3): 0.977, (clear tile_0-2): 0.977, (robot-at robot2 tile_0-2): 0.955,
      (robot-at robot2 tile_2-3): 0.955}
  (up robot2 tile_0-2 tile_3-1):
    success: 0.986
    effects: {(clear tile_3-1): 0.979, (clear tile_0-2): 0.979, (robot-at robot2 tile_0-2): 0.995,
      (robot-at robot2 tile_3-1): 0.995}
  (up robot2 tile_0-2 tile_3-2):
    success: 0.948
    effects: {(clear tile_3-2): 0.965, (clear tile_0-2): 0.965, (robot-at robot2 tile_0-2): 0.997,
      (robot-at robot2 tile_3-2): 0.997}
  (up robot2 tile_0-2 tile_3-3):
    success: 0.989
    effects: {(clear tile_3-3): 0.953, (clear tile_0-2): 0.953, (robot-at robot2 tile_0-2): 0.983,
      (robot-at robot2 tile_3-3): 0.983}
  (up robot2 tile_0-3 tile_0-1):
    success: 0.938
    effects: {(clear tile_0-1): 0.98, (clear tile_0-3): 0.98, (robot-at robot2 tile_0-3): 0.982,
      (robot-at robot2 tile_0-1): 0.982}
  (up robot2 tile_0-3 tile_0-2):
    success: 0.983
    effects: {(clear tile_0-2): 0.971, (clear tile_0-3): 0.971, (robot-at robot2 tile_0-3): 0.978,
      (robot-at robot2 tile_0-2): 0.978}
  (up robot2 tile_0-3 tile_0-3):
    success: 0.907
    effects: {(clear tile_0-3): 0.995, (robot-at robot2 tile_0-3): 0.964}
  (up robot2 tile_0-3 tile_1-1):
    success: 0.979
    effects: {(clear tile_1-1): 0.986, (clear tile_0-3): 0.986, (robot-at robot2 tile_0-3): 0.996,
      (robot-at robot2 tile_1-1): 0.996}
  (up robot2 tile_0-3 tile_1-2):
    success: 0.974
    effects: {(clear tile_1-2): 0.996, (clear tile_0-3): 0.996, (robot-at robot2 tile_0-3): 0.997,
      (robot-at robot2 tile_1-2): 0.997}
  (up robot2 tile_0-3 tile_1-3):
    success: 0.914
    effects: {(clear tile_1-3): 0.962, (clear tile_0-3): 0.962, (robot-at robot2 tile_0-3): 0.951,
      (robot-at robot2 tile_1-3): 0.951}
  (up robot2 tile_0-3 tile_2-1):
    success: 0.923
    effects: {(clear tile_2-1): 0.959, (clear tile_0-3): 0.959, (robot-at robot2 tile_0-3): 0.999,
      (robot-at robot2 tile_2-1): 0.999}
  (up robot2 tile_0-3 tile_2-2):
    success: 0.921
    effects: {(clear tile_2-2): 0.983, (clear tile_0-3): 0.983, (robot-at robot2 tile_0-3): 0.979,
      (robot-at robot2 tile_2-2): 0.979}
  (up robot2 tile_0-3 tile_2-3):
    success: 0.93
    effects: {(clear tile_2-3): 0.953, (clear tile_0-3): 0.953, (robot-at robot2 tile_0-3): 0.959,
      (robot-at robot2 tile_2-3): 0.959}
  (up robot2 tile_0-3 tile_3-1):
    success: 0.93
    effects: {(clear tile_3-1): 0.97, (clear tile_0-3): 0.97, (robot-at robot2 tile_0-3): 0.965,
      (robot-at robot2 tile_3-1): 0.965}
  (up robot2 tile_0-3 tile_3-2):
    success: 0.97
    effects: {(clear tile_3-2): 0.962, (clear tile_0-3): 0.962, (robot-at robot2 tile_0-3): 0.973,
      (robot-at robot2 tile_3-2): 0.973}
  (up robot2 tile_0-3 tile_3-3):
    success: 0.945
    effects: {(clear tile_3-3): 0.972, (clear tile_0-3): 0.972, (robot-at robot2 tile_0-3): 0.991,
      (robot-at robot2 tile_3-3): 0.991}
  (up robot2 tile_1-1 tile_0-1):
    success: 0.914
    effects: {(clear tile_0-1): 0.971, (clear tile_1-1): 0.971, (robot-at robot2 tile_1-1): 0.983,
      (robot-at robot2 tile_0-1): 0.983}
  (up robot2 tile_1-1 tile_0-2):
    success: 0.901
    effects: {(clear tile_0-2): 0.965, (clear tile_1-1): 0.965, (robot-at robot2 tile_1-1): 0.962,
      (robot-at robot2 tile_0-2): 0.962}
  (up robot2 tile_1-1 tile_0-3):
    success: 0.962
    effects: {(clear tile_0-3): 0.952, (clear tile_1-1): 0.952, (robot-at robot2 tile_1-1): 0.997,
      (robot-at robot2 tile_0-3): 0.997}
  (up robot2 tile_1-1 tile_1-1):
    success: 0.944
    effects: {(clear tile_1-1): 0.973, (robot-at robot2 tile_1-1): 0.976}
  (up robot2 tile_1-1 tile_1-2):
    success: 0.915
    effects: {(clear tile_1-2): 0.982, (clear tile_1-1): 0.982}
  (up robot2 tile_1-1 tile_1-3):
    success: 0.932
    effects: {(clear tile_1-3): 0.988, (clear tile_1-1): 0.988, (robot-at robot2 tile_1-1): 0.959,
      (robot-at robot2 tile_1-3): 0.959}
  (up robot2 tile_1-1 tile_2-1):
    success: 0.916
    effects: {(clear tile_2-1): 0.977, (clear tile_1-1): 0.977, (robot-at robot2 tile_1-1): 0.968,
      (robot-at robot2 tile_2-1): 0.968}
  (up robot2 tile_1-1 tile_2-2):
    success: 0.961
    effects: {(clear tile_2-2): 0.962, (clear tile_1-1): 0.962, (robot-at robot2 tile_1-1): 0.996,
      (robot-at robot2 tile_2-2): 0.996}
  (up robot2 tile_1-1 tile_2-3):
    success: 0.925
    effects: {(clear tile_2-3): 0.981, (clear tile_1-1): 0.981, (robot-at robot2 tile_1-1): 0.981,
      (robot-at robot2 tile_2-3): 0.981}
  (up robot2 tile_1-1 tile_3-1):
    success: 0.97
    effects: {(clear tile_3-1): 0.966, (clear tile_1-1): 0.966, (robot-at robot2 tile_1-1): 0.956,
      (robot-at robot2 tile_3-1): 0.956}
  (up robot2 tile_1-1 tile_3-2):
    success: 0.955
    effects: {(clear tile_3-2): 0.984, (clear tile_1-1): 0.984, (robot-at robot2 tile_1-1): 0.959,
      (robot-at robot2 tile_3-2): 0.959}
  (up robot2 tile_1-1 tile_3-3):
    success: 0.918
    effects: {(clear tile_3-3): 0.987, (clear tile_1-1): 0.987, (robot-at robot2 tile_1-1): 0.984,
      (robot-at robot2 tile_3-3): 0.984}
  (up robot2 tile_1-2 tile_0-1):
    success: 0.904
    effects: {(clear tile_0-1): 0.958, (clear tile_1-2): 0.958, (robot-at robot2 tile_1-2): 0.98,
      (robot-at robot2 tile_0-1): 0.98}
  (up robot2 tile_1-2 tile_0-2):
    success: 0.902
    effects: {(clear tile_0-2): 0.995, (clear tile_1-2): 0.995, (robot-at robot2 tile_1-2): 0.976,
      (robot-at robot2 tile_0-2): 0.976}
  (up robot2 tile_1-2 tile_0-3):
    success: 0.955
    effects: {(clear tile_0-3): 0.985, (clear tile_1-2): 0.985, (robot-at robot2 tile_1-2): 0.998,
      (robot-at robot2 tile_0-3): 0.998}
  (up robot2 tile_1-2 tile_1-1):
    success: 0.944
    effects: {(clear tile_1-1): 0.952, (clear tile_1-2): 0.952, (robot-at robot2 tile_1-2): 0.988,
      (robot-at robot2 tile_1-1): 0.988}
  (up robot2 tile_1-2 tile_1-2):
    success: 0.962
    effects: {(clear tile_1-2): 0.975, (robot-at robot2 tile_1-2): 0.967}
  (up robot2 tile_1-2 tile_1-3):
    success: 0.948
    effects: {(clear tile_1-3): 0.957, (clear tile_1-2): 0.957, (robot-at robot2 tile_1-2): 0.957,
      (robot-at robot2 tile_1-3): 0.957}
  (up robot2 tile_1-2 tile_2-1):
    success: 0.961
    effects: {(clear tile_2-1): 0.962, (clear tile_1-2): 0.962, (robot-at robot2 tile_1-2): 0.966,
      (robot-at robot2 tile_2-1): 0.966}
  (up robot2 tile_1-2 tile_2-2):
    success: 0.912
    effects: {(clear tile_2-2): 0.998, (clear tile_1-2): 0.998, (robot-at robot2 tile_1-2): 0.981,
      (robot-at robot2 tile_2-2): 0.981}
  (up robot2 tile_1-2 tile_2-3):
    success: 0.902
    effects: {(clear tile_2-3): 0.997, (clear tile_1-2): 0.997, (robot-at robot2 tile_1-2): 0.974,
      (robot-at robot2 tile_2-3): 0.974}
  (up robot2 tile_1-2 tile_3-1):
    success: 0.971
    effects: {(clear tile_3-1): 0.989, (clear tile_1-2): 0.989, (robot-at robot2 tile_1-2): 0.983,
      (robot-at robot2 tile_3-1): 0.983}
  (up robot2 tile_1-2 tile_3-2):
    success: 0.956
    effects: {(clear tile_3-2): 0.968, (clear tile_1-2): 0.968, (robot-at robot2 tile_1-2): 0.972,
      (robot-at robot2 tile_3-2): 0.972}
  (up robot2 tile_1-2 tile_3-3):
    success: 0.967
    effects: {(clear tile_3-3): 0.999, (clear tile_1-2): 0.999, (robot-at robot2 tile_1-2): 0.99,
      (robot-at robot2 tile_3-3): 0.99}
  (up robot2 tile_1-3 tile_0-1):
    success: 0.942
    effects: {(clear tile_0-1): 0.97, (clear tile_1-3): 0.97, (robot-at robot2 tile_1-3): 0.985,
      (robot-at robot2 tile_0-1): 0.985}
  (up robot2 tile_1-3 tile_0-2):
    success: 0.943
    effects: {(clear tile_0-2): 0.952, (clear tile_1-3): 0.952, (robot-at robot2 tile_1-3): 0.985,
      (robot-at robot2 tile_0-2): 0.985}
  (up robot2 tile_1-3 tile_0-3):
    success: 0.919
    effects: {(clear tile_0-3): 0.967, (clear tile_1-3): 0.967, (robot-at robot2 tile_1-3): 0.975,
      (robot-at robot2 tile_0-3): 0.975}
  (up robot2 tile_1-3 tile_1-1):
    success: 0.908
    effects: {(clear tile_1-1): 0.972, (clear tile_1-3): 0.972, (robot-at robot2 tile_1-3): 0.971,
      (robot-at robot2 tile_1-1): 0.971}
  (up robot2 tile_1-3 tile_1-2):
    success: 0.917
    effects: {(clear tile_1-2): 0.969, (clear tile_1-3): 0.969, (robot-at robot2 tile_1-3): 0.957,
      (robot-at robot2 tile_1-2): 0.957}
  (up robot2 tile_1-3 tile_1-3):
    success: 0.947
    effects: {(clear tile_1-3): 0.985, (robot-at robot2 tile_1-3): 0.95}
  (up robot2 tile_1-3 tile_2-1):
    success: 0.941
    effects: {(clear tile_2-1): 0.996, (clear tile_1-3): 0.996, (robot-at robot2 tile_1-3): 0.994,
      (robot-at robot2 tile_2-1): 0.994}
  (up robot2 tile_1-3 tile_2-2):
    success: 0.983
    effects: {(clear tile_2-2): 0.995, (clear tile_1-3): 0.995, (robot-at robot2 tile_1-3): 0.958,
      (robot-at robot2 tile_2-2): 0.958}
  (up robot2 tile_1-3 tile_2-3):
    success: 0.945
    effects: {(clear tile_2-3): 0.957, (clear tile_1-3): 0.957, (robot-at robot2 tile_1-3): 0.986,
      (robot-at robot2 tile_2-3): 0.986}
  (up robot2 tile_1-3 tile_3-1):
    success: 0.958
    effects: {(clear tile_3-1): 0.973, (clear tile_1-3): 0.973, (robot-at robot2 tile_1-3): 0.999,
      (robot-at robot2 tile_3-1): 0.999}
  (up robot2 tile_1-3 tile_3-2):
    success: 0.97
    effects: {(clear tile_3-2): 0.976, (clear tile_1-3): 0.976, (robot-at robot2 tile_1-3): 0.963,
      (robot-at robot2 tile_3-2): 0.963}
  (up robot2 tile_1-3 tile_3-3):
    success: 0.905
    effects: {(clear tile_3-3): 0.977, (clear tile_1-3): 0.977, (robot-at robot2 tile_1-3): 0.952,
      (robot-at robot2 tile_3-3): 0.952}
  (up robot2 tile_2-1 tile_0-1):
    success: 0.96
    effects: {(clear tile_0-1): 0.971, (clear tile_2-1): 0.971, (robot-at robot2 tile_2-1): 0.972,
      (robot-at robot2 tile_0-1): 0.972}
  (up robot2 tile_2-1 tile_0-2):
    success: 0.921
    effects: {(clear tile_0-2): 0.958, (clear tile_2-1): 0.958, (robot-at robot2 tile_2-1): 0.957,
      (robot-at robot2 tile_0-2): 0.957}
  (up robot2 tile_2-1 tile_0-3):
    success: 0.976
    effects: {(clear tile_0-3): 0.952, (clear tile_2-1): 0.952, (robot-at robot2 tile_2-1): 0.965,
      (robot-at robot2 tile_0-3): 0.965}
  (up robot2 tile_2-1 tile_1-1):
    success: 0.985
    effects: {(clear tile_1-1): 0.961, (clear tile_2-1): 0.961, (robot-at robot2 tile_2-1): 0.952,
      (robot-at robot2 tile_1-1): 0.952}
  (up robot2 tile_2-1 tile_1-2):
    success: 0.987
    effects: {(clear tile_1-2): 0.975, (clear tile_2-1): 0.975, (robot-at robot2 tile_2-1): 0.997,
      (robot-at robot2 tile_1-2): 0.997}
  (up robot2 tile_2-1 tile_1-3):
    success: 0.97
    effects: {(clear tile_1-3): 0.975, (clear tile_2-1): 0.975, (robot-at robot2 tile_2-1): 0.978,
      (robot-at robot2 tile_1-3): 0.978}
  (up robot2 tile_2-1 tile_2-1):
    success: 0.945
    effects: {(clear tile_2-1): 0.952, (robot-at robot2 tile_2-1): 0.979}
  (up robot2 tile_2-1 tile_2-2):
    success: 0.929
    effects: {(clear tile_2-2): 0.971, (clear tile_2-1): 0.971, (robot-at robot2 tile_2-1): 0.989,
      (robot-at robot2 tile_2-2): 0.989}
  (up robot2 tile_2-1 tile_2-3):
    success: 0.903
    effects: {(clear tile_2-3): 0.983, (clear tile_2-1): 0.983, (robot-at robot2 tile_2-1): 0.95,
      (robot-at robot2 tile_2-3): 0.95}
  (up robot2 tile_2-1 tile_3-1):
    success: 0.926
    effects: {(clear tile_3-1): 0.996, (clear tile_2-1): 0.996, (robot-at robot2 tile_2-1): 0.982,
      (robot-at robot2 tile_3-1): 0.982}
  (up robot2 tile_2-1 tile_3-2):
    success: 0.969
    effects: {(clear tile_3-2): 0.993, (clear tile_2-1): 0.993, (robot-at robot2 tile_2-1): 0.989,
      (robot-at robot2 tile_3-2): 0.989}
  (up robot2 tile_2-1 tile_3-3):
    success: 0.957
    effects: {(clear tile_3-3): 0.965, (clear tile_2-1): 0.965, (robot-at robot2 tile_2-1): 0.978,
      (robot-at robot2 tile_3-3): 0.978}
  (up robot2 tile_2-2 tile_0-1):
    success: 0.94
    effects: {(clear tile_0-1): 0.996, (clear tile_2-2): 0.996, (robot-at robot2 tile_2-2): 0.954,
      (robot-at robot2 tile_0-1): 0.954}
  (up robot2 tile_2-2 tile_0-2):
    success: 0.986
    effects: {(clear tile_0-2): 0.978, (clear tile_2-2): 0.978, (robot-at robot2 tile_2-2): 0.95,
      (robot-at robot2 tile_0-2): 0.95}
  (up robot2 tile_2-2 tile_0-3):
    success: 0.923
    effects: {(clear tile_0-3): 0.992, (clear tile_2-2): 0.992, (robot-at robot2 tile_2-2): 0.953,
      (robot-at robot2 tile_0-3): 0.953}
  (up robot2 tile_2-2 tile_1-1):
    success: 0.973
    effects: {(clear tile_1-1): 0.962, (clear tile_2-2): 0.962, (robot-at robot2 tile_2-2): 0.971,
      (robot-at robot2 tile_1-1): 0.971}
  (up robot2 tile_2-2 tile_1-2):
    success: 0.937
    effects: {(clear tile_1-2): 0.984, (clear tile_2-2): 0.984, (robot-at robot2 tile_2-2): 0.965,
      (robot-at robot2 tile_1-2): 0.965}
  (up robot2 tile_2-2 tile_1-3):
    success: 0.916
    effects: {(clear tile_1-3): 0.996, (clear tile_2-2): 0.996, (robot-at robot2 tile_2-2): 0.986,
      (robot-at robot2 tile_1-3): 0.986}
  (up robot2 tile_2-2 tile_2-1):
    success: 0.983
    effects: {(clear tile_2-1): 0.985, (clear tile_2-2): 0.985, (robot-at robot2 tile_2-2): 0.971,
      (robot-at robot2 tile_2-1): 0.971}
  (up robot2 tile_2-2 tile_2-2):
    success: 0.968
    effects: {(clear tile_2-2): 0.976, (robot-at robot2 tile_2-2): 0.965}
  (up robot2 tile_2-2 tile_2-3):
    success: 0.974
    effects: {(clear tile_2-3): 0.996, (clear tile_2-2): 0.996, (robot-at robot2 tile_2-2): 0.972,
      (robot-at robot2 tile_2-3): 0.972}
  (up robot2 tile_2-2 tile_3-1):
    success: 0.969
    effects: {(clear tile_3-1): 0.954, (clear tile_2-2): 0.954, (robot-at robot2 tile_2-2): 0.961,
      (robot-at robot2 tile_3-1): 0.961}
  (up robot2 tile_2-2 tile_3-2):
    success: 0.971
    effects: {(clear tile_3-2): 0.998, (clear tile_2-2): 0.998, (robot-at robot2 tile_2-2): 0.997,
      (robot-at robot2 tile_3-2): 0.997}
  (up robot2 tile_2-2 tile_3-3):
    success: 0.971
    effects: {(clear tile_3-3): 0.99, (clear tile_2-2): 0.99, (robot-at robot2 tile_2-2): 0.996,
      (robot-at robot2 tile_3-3): 0.996}
  (up robot2 tile_2-3 tile_0-1):
    success: 0.925
    effects: {(clear tile_0-1): 0.954, (clear tile_2-3): 0.954, (robot-at robot2 tile_2-3): 0.988,
      (robot-at robot2 tile_0-1): 0.988}
  (up robot2 tile_2-3 tile_0-2):
    success: 0.959
    effects: {(clear tile_0-2): 0.98, (clear tile_2-3): 0.98, (robot-at robot2 tile_2-3): 0.989,
      (robot-at robot2 tile_0-2): 0.989}
  (up robot2 tile_2-3 tile_0-3):
    success: 0.923
    effects: {(clear tile_0-3): 0.974, (clear tile_2-3): 0.974, (robot-at robot2 tile_2-3): 0.952,
      (robot-at robot2 tile_0-3): 0.952}
  (up robot2 tile_2-3 tile_1-1):
    success: 0.95
    effects: {(clear tile_1-1): 0.959, (clear tile_2-3): 0.959, (robot-at robot2 tile_2-3): 0.988,
      (robot-at robot2 tile_1-1): 0.988}
  (up robot2 tile_2-3 tile_1-2):
    success: 0.913
    effects: {(clear tile_1-2): 0.993, (clear tile_2-3): 0.993, (robot-at robot2 tile_2-3): 0.964,
      (robot-at robot2 tile_1-2): 0.964}
  (up robot2 tile_2-3 tile_1-3):
    success: 0.949
    effects: {(clear tile_1-3): 0.96, (clear tile_2-3): 0.96, (robot-at robot2 tile_2-3): 0.961,
      (robot-at robot2 tile_1-3): 0.961}
  (up robot2 tile_2-3 tile_2-1):
    success: 0.927
    effects: {(clear tile_2-1): 0.971, (clear tile_2-3): 0.971, (robot-at robot2 tile_2-3): 0.99,
      (robot-at robot2 tile_2-1): 0.99}
  (up robot2 tile_2-3 tile_2-2):
    success: 0.925
    effects: {(clear tile_2-2): 0.956, (clear tile_2-3): 0.956, (robot-at robot2 tile_2-3): 0.975,
      (robot-at robot2 tile_2-2): 0.975}
  (up robot2 tile_2-3 tile_2-3):
    success: 0.957
    effects: {(clear tile_2-3): 0.964, (robot-at robot2 tile_2-3): 0.984}
  (up robot2 tile_2-3 tile_3-1):
    success: 0.938
    effects: {(clear tile_3-1): 0.953, (clear tile_2-3): 0.953, (robot-at robot2 tile_2-3): 0.958,
      (robot-at robot2 tile_3-1): 0.958}
  (up robot2 tile_2-3 tile_3-2):
    success: 0.957
    effects: {(clear tile_3-2): 0.973, (clear tile_2-3): 0.973, (robot-at robot2 tile_2-3): 0.975,
      (robot-at robot2 tile_3-2): 0.975}
  (up robot2 tile_2-3 tile_3-3):
    success: 0.984
    effects: {(clear tile_3-3): 0.974, (clear tile_2-3): 0.974, (robot-at robot2 tile_2-3): 0.97,
      (robot-at robot2 tile_3-3): 0.97}
  (up robot2 tile_3-1 tile_0-1):
    success: 0.942
    effects: {(clear tile_0-1): 0.98, (clear tile_3-1): 0.98, (robot-at robot2 tile_3-1): 0.97,
      (robot-at robot2 tile_0-1): 0.97}
  (up robot2 tile_3-1 tile_0-2):
    success: 0.91
    effects: {(clear tile_0-2): 0.962, (clear tile_3-1): 0.962, (robot-at robot2 tile_3-1): 0.972,
      (robot-at robot2 tile_0-2): 0.972}
  (up robot2 tile_3-1 tile_0-3):
    success: 0.9
    effects: {(clear tile_0-3): 0.966, (clear tile_3-1): 0.966, (robot-at robot2 tile_3-1): 0.958,
      (robot-at robot2 tile_0-3): 0.958}
  (up robot2 tile_3-1 tile_1-1):
    success: 0.971
    effects: {(clear tile_1-1): 0.967, (clear tile_3-1): 0.967, (robot-at robot2 tile_3-1): 0.967,
      (robot-at robot2 tile_1-1): 0.967}
  (up robot2 tile_3-1 tile_1-2):
    success: 0.968
    effects: {(clear tile_1-2): 0.97, (clear tile_3-1): 0.97, (robot-at robot2 tile_3-1): 0.971,
      (robot-at robot2 tile_1-2): 0.971}
  (up robot2 tile_3-1 tile_1-3):
    success: 0.973
    effects: {(clear tile_1-3): 0.956, (clear tile_3-1): 0.956, (robot-at robot2 tile_3-1): 0.988,
      (robot-at robot2 tile_1-3): 0.988}
  (up robot2 tile_3-1 tile_2-1):
    success: 0.959
    effects: {(clear tile_2-1): 0.981, (clear tile_3-1): 0.981, (robot-at robot2 tile_3-1): 0.956,
      (robot-at robot2 tile_2-1): 0.956}
  (up robot2 tile_3-1 tile_2-2):
    success: 0.952
    effects: {(clear tile_2-2): 0.975, (clear tile_3-1): 0.975, (robot-at robot2 tile_3-1): 0.982,
      (robot-at robot2 tile_2-2): 0.982}
  (up robot2 tile_3-1 tile_2-3):
    success: 0.954
    effects: {(clear tile_2-3): 0.978, (clear tile_3-1): 0.978, (robot-at robot2 tile_3-1): 0.964,
      (robot-at robot2 tile_2-3): 0.964}
  (up robot2 tile_3-1 tile_3-1):
    success: 0.982
    effects: {(clear tile_3-1): 0.952, (robot-at robot2 tile_3-1): 0.968}
  (up robot2 tile_3-1 tile_3-2):
    success: 0.964
    effects: {(clear tile_3-2): 0.965, (clear tile_3-1): 0.965, (robot-at robot2 tile_3-1): 0.973,
      (robot-at robot2 tile_3-2): 0.973}
  (up robot2 tile_3-1 tile_3-3):
    success: 0.939
    effects: {(clear tile_3-3): 0.968, (clear tile_3-1): 0.968, (robot-at robot2 tile_3-1): 0.999,
      (robot-at robot2 tile_3-3): 0.999}
  (up robot2 tile_3-2 tile_0-1):
    success: 0.92
    effects: {(clear tile_0-1): 0.987, (clear tile_3-2): 0.987, (robot-at robot2 tile_3-2): 0.977,
      (robot-at robot2 tile_0-1): 0.977}
  (up robot2 tile_3-2 tile_0-2):
    success: 0.924
    effects: {(clear tile_0-2): 0.971, (clear tile_3-2): 0.971, (robot-at robot2 tile_3-2): 0.984,
      (robot-at robot2 tile_0-2): 0.984}
  (up robot2 tile_3-2 tile_0-3):
    success: 0.906
    effects: {(clear tile_0-3): 0.951, (clear tile_3-2): 0.951, (robot-at robot2 tile_3-2): 0.996,
      (robot-at robot2 tile_0-3): 0.996}
  (up robot2 tile_3-2 tile_1-1):
    success: 0.93
    effects: {(clear tile_1-1): 0.965, (clear tile_3-2): 0.965, (robot-at robot2 tile_3-2): 0.963,
      (robot-at robot2 tile_1-1): 0.963}
  (up robot2 tile_3-2 tile_1-2):
    success: 0.947
    effects: {(clear tile_1-2): 0.97, (clear tile_3-2): 0.97, (robot-at robot2 tile_3-2): 0.977,
      (robot-at robot2 tile_1-2): 0.977}
  (up robot2 tile_3-2 tile_1-3):
    success: 0.971
    effects: {(clear tile_1-3): 0.952, (clear tile_3-2): 0.952, (robot-at robot2 tile_3-2): 0.99,
      (robot-at robot2 tile_1-3): 0.99}
  (up robot2 tile_3-2 tile_2-1):
    success: 0.957
    effects: {(clear tile_2-1): 0.979, (clear tile_3-2): 0.979, (robot-at robot2 tile_3-2): 0.966,
      (robot-at robot2 tile_2-1): 0.966}
  (up robot2 tile_3-2 tile_2-2):
    success: 0.922
    effects: {(clear tile_2-2): 0.977, (clear tile_3-2): 0.977, (robot-at robot2 tile_3-2): 0.983,
      (robot-at robot2 tile_2-2): 0.983}
  (up robot2 tile_3-2 tile_2-3):
    success: 0.919
    effects: {(clear tile_2-3): 0.993, (clear tile_3-2): 0.993, (robot-at robot2 tile_3-2): 0.995,
      (robot-at robot2 tile_2-3): 0.995}
  (up robot2 tile_3-2 tile_3-1):
    success: 0.98
    effects: {(clear tile_3-1): 0.981, (clear tile_3-2): 0.981, (robot-at robot2 tile_3-2): 0.999,
      (robot-at robot2 tile_3-1): 0.999}
  (up robot2 tile_3-2 tile_3-2):
    success: 0.962
    effects: {(clear tile_3-2): 0.96, (robot-at robot2 tile_3-2): 0.975}
  (up robot2 tile_3-2 tile_3-3):
    success: 0.989
    effects: {(clear tile_3-3): 0.981, (clear tile_3-2): 0.981, (robot-at robot2 tile_3-2): 0.959,
      (robot-at robot2 tile_3-3): 0.959}
  (up robot2 tile_3-3 tile_0-1):
    success: 0.971
    effects: {(clear tile_0-1): 0.972, (clear tile_3-3): 0.972, (robot-at robot2 tile_3-3): 0.975,
      (robot-at robot2 tile_0-1): 0.975}
  (up robot2 tile_3-3 tile_0-2):
    success: 0.923
    effects: {(clear tile_0-2): 0.984, (clear tile_3-3): 0.984, (robot-at robot2 tile_3-3): 0.973,
      (robot-at robot2 tile_0-2): 0.973}
  (up robot2 tile_3-3 tile_0-3):
    success: 0.933
    effects: {(clear tile_0-3): 0.965, (clear tile_3-3): 0.965, (robot-at robot2 tile_3-3): 0.967,
      (robot-at robot2 tile_0-3): 0.967}
  (up robot2 tile_3-3 tile_1-1):
    success: 0.901
    effects: {(clear tile_1-1): 0.987, (clear tile_3-3): 0.987, (robot-at robot2 tile_3-3): 0.998,
      (robot-at robot2 tile_1-1): 0.998}
  (up robot2 tile_3-3 tile_1-2):
    success: 0.949
    effects: {(clear tile_1-2): 0.992, (clear tile_3-3): 0.992, (robot-at robot2 tile_3-3): 0.99,
      (robot-at robot2 tile_1-2): 0.99}
  (up robot2 tile_3-3 tile_1-3):
    success: 0.978
    effects: {(clear tile_1-3): 0.99, (clear tile_3-3): 0.99, (robot-at robot2 tile_3-3): 0.963,
      (robot-at robot2 tile_1-3): 0.963}
  (up robot2 tile_3-3 tile_2-1):
    success: 0.946
    effects: {(clear tile_2-1): 0.979, (clear tile_3-3): 0.979, (robot-at robot2 tile_3-3): 0.986,
      (robot-at robot2 tile_2-1): 0.986}
  (up robot2 tile_3-3 tile_2-2):
    success: 0.955
    effects: {(clear tile_2-2): 0.975, (clear tile_3-3): 0.975, (robot-at robot2 tile_3-3): 0.973,
      (robot-at robot2 tile_2-2): 0.973}
  (up robot2 tile_3-3 tile_2-3):
    success: 0.917
    effects: {(clear tile_2-3): 0.975, (clear tile_3-3): 0.975, (robot-at robot2 tile_3-3): 0.962,
      (robot-at robot2 tile_2-3): 0.962}
  (up robot2 tile_3-3 tile_3-1):
    success: 0.955
    effects: {(clear tile_3-1): 0.963, (clear tile_3-3): 0.963, (robot-at robot2 tile_3-3): 0.971,
      (robot-at robot2 tile_3-1): 0.971}
  (up robot2 tile_3-3 tile_3-2):
    success: 0.902
    effects: {(clear tile_3-2): 0.957, (clear tile_3-3): 0.957, (robot-at robot2 tile_3-3): 0.97,
      (robot-at robot2 tile_3-2): 0.97}
  (up robot2 tile_3-3 tile_3-3):
    success: 0.956
    effects: {(clear tile_3-3): 0.987, (robot-at robot2 tile_3-3): 0.962}
