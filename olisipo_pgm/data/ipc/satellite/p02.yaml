facts:
  (calibrated instrument0): {appear: 0.002, disappear: 0.013}
  (calibrated instrument1): {appear: 0.002, disappear: 0.019}
  (have_image groundstation1 image2): {appear: 0.008, disappear: 0.019}
  (have_image groundstation1 infrared0): {appear: 0.004, disappear: 0.012}
  (have_image groundstation1 infrared1): {appear: 0.009, disappear: 0.002}
  (have_image groundstation2 image2): {appear: 0.001, disappear: 0.014}
  (have_image groundstation2 infrared0): {appear: 0.002, disappear: 0.001}
  (have_image groundstation2 infrared1): {appear: 0.004, disappear: 0.005}
  (have_image phenomenon5 image2): {disappear: 0.004}
  (have_image phenomenon5 infrared0): {appear: 0.009, disappear: 0.019}
  (have_image phenomenon5 infrared1): {appear: 0.001, disappear: 0.006}
  (have_image phenomenon6 image2): {disappear: 0.01}
  (have_image phenomenon6 infrared0): {appear: 0.006, disappear: 0.004}
  (have_image phenomenon6 infrared1): {appear: 0.003}
  (have_image planet3 infrared0): {appear: 0.003, disappear: 0.003}
  (have_image planet3 infrared1): {appear: 0.005, disappear: 0.014}
  (have_image planet4 image2): {appear: 0.002, disappear: 0.01}
  (have_image planet4 infrared0): {appear: 0.008, disappear: 0.017}
  (have_image planet4 infrared1): {appear: 0.005, disappear: 0.003}
  (have_image star0 image2): {appear: 0.003, disappear: 0.018}
  (have_image star0 infrared0): {appear: 0.004, disappear: 0.006}
  (have_image star0 infrared1): {appear: 0.01, disappear: 0.002}
  (have_image star7 image2): {appear: 0.004, disappear: 0.016}
  (have_image star7 infrared0): {appear: 0.004, disappear: 0.003}
  (have_image star7 infrared1): {appear: 0.005, disappear: 0.008}
  (pointing satellite0 groundstation1): {appear: 0.002, disappear: 0.02}
  (pointing satellite0 groundstation2): {appear: 0.006, disappear: 0.012}
  (pointing satellite0 phenomenon5): {appear: 0.001, disappear: 0.005}
  (pointing satellite0 phenomenon6): {appear: 0.004, disappear: 0.011}
  (pointing satellite0 planet3): {disappear: 0.004}
  (pointing satellite0 planet4): {appear: 0.007, disappear: 0.016}
  (pointing satellite0 star0): {appear: 0.008, disappear: 0.01}
  (pointing satellite0 star7): {appear: 0.006, disappear: 0.009}
  (power_avail satellite0): {appear: 0.002, disappear: 0.019}
  (power_on instrument0): {appear: 0.001, disappear: 0.003}
  (power_on instrument1): {appear: 0.002, disappear: 0.012}
actions:
  (calibrate satellite0 instrument0 groundstation1):
    success: 0.907
    effects: {(calibrated instrument0): 0.975}
  (calibrate satellite0 instrument0 groundstation2):
    success: 0.906
    effects: {(calibrated instrument0): 0.954}
  (calibrate satellite0 instrument0 phenomenon5):
    success: 0.932
    effects: {(calibrated instrument0): 0.957}
  (calibrate satellite0 instrument0 phenomenon6):
    success: 0.959
    effects: {(calibrated instrument0): 0.973}
  (calibrate satellite0 instrument0 planet3):
    success: 0.945
    effects: {(calibrated instrument0): 0.975}
  (calibrate satellite0 instrument0 planet4):
    success: 0.972
    effects: {(calibrated instrument0): 0.951}
  (calibrate satellite0 instrument0 star0):
    success: 0.928
    effects: {(calibrated instrument0): 0.986}
  (calibrate satellite0 instrument0 star7):
    success: 0.98
    effects: {(calibrated instrument0): 0.978}
  (calibrate satellite0 instrument1 groundstation1):
    success: 0.942
    effects: {(calibrated instrument1): 0.952}
  (calibrate satellite0 instrument1 groundstation2):
    success: 0.99
    effects: {(calibrated instrument1): 0.958}
  (calibrate satellite0 instrument1 phenomenon5):
    success: 0.951
    effects: {(calibrated instrument1): 0.991}
  (calibrate satellite0 instrument1 phenomenon6):
    success: 0.989
    effects: {(calibrated instrument1): 0.997}
  (calibrate satellite0 instrument1 planet3):
    success: 0.906
    effects: {(calibrated instrument1): 0.984}
  (calibrate satellite0 instrument1 planet4):
    success: 0.975
    effects: {(calibrated instrument1): 0.972}
  (calibrate satellite0 instrument1 star0):
    success: 0.93
    effects: {(calibrated instrument1): 0.968}
  (calibrate satellite0 instrument1 star7):
    success: 0.929
    effects: {(calibrated instrument1): 0.957}
  (switch_off instrument0 satellite0):
    success: 0.936
    effects: {(power_avail satellite0): 0.954, (power_on instrument0): 0.998}
  (switch_off instrument1 satellite0):
    success: 0.973
    effects: {(power_avail satellite0): 0.962, (power_on instrument1): 0.955}
  (switch_on instrument0 satellite0):
    success: 0.962
    effects: {(calibrated instrument0): 0.964, (power_avail satellite0): 0.987, (power_on instrument0): 0.974}
  (switch_on instrument1 satellite0):
    success: 0.91
    effects: {(calibrated instrument1): 0.994, (power_avail satellite0): 0.992, (power_on instrument1): 0.954}
  (take_image satellite0 groundstation1 instrument0 image2):
    success: 0.97
    effects: {(have_image groundstation1 image2): 0.97}
  (take_image satellite0 groundstation1 instrument0 infrared0):
    success: 0.987
    effects: {(have_image groundstation1 infrared0): 0.977}
  (take_image satellite0 groundstation1 instrument0 infrared1):
    success: 0.987
    effects: {(have_image groundstation1 infrared1): 0.968}
  (take_image satellite0 groundstation1 instrument1 image2):
    success: 0.918
    effects: {(have_image groundstation1 image2): 0.971}
  (take_image satellite0 groundstation1 instrument1 infrared0):
    success: 0.939
    effects: {(have_image groundstation1 infrared0): 0.951}
  (take_image satellite0 groundstation1 instrument1 infrared1):
    success: 0.979
    effects: {(have_image groundstation1 infrared1): 0.952}
  (take_image satellite0 groundstation2 instrument0 image2):
    success: 0.903
    effects: {(have_image groundstation2 image2): 0.971}
  (take_image satellite0 groundstation2 instrument0 infrared0):
    success: 0.974
    effects: {(have_image groundstation2 infrared0): 0.994}
  (take_image satellite0 groundstation2 instrument0 infrared1):
    success: 0.918
    effects: {(have_image groundstation2 infrared1): 0.978}
  (take_image satellite0 groundstation2 instrument1 image2):
    success: 0.982
    effects: {(have_image groundstation2 image2): 0.972}
  (take_image satellite0 groundstation2 instrument1 infrared0):
    success: 0.904
    effects: {(have_image groundstation2 infrared0): 0.989}
  (take_image satellite0 groundstation2 instrument1 infrared1):
    success: 0.983
    effects: {(have_image groundstation2 infrared1): 0.999}
  (take_image satellite0 phenomenon5 instrument0 image2):
    success: 0.943
    effects: {(have_image phenomenon5 image2): 0.966}
  (take_image satellite0 phenomenon5 instrument0 infrared0):
    success: 0.97
    effects: {(have_image phenomenon5 infrared0): 0.987}
  (take_image satellite0 phenomenon5 instrument0 infrared1):
    success: 0.988
    effects: {(have_image phenomenon5 infrared1): 0.996}
  (take_image satellite0 phenomenon5 instrument1 image2):
    success: 0.983
    effects: {(have_image phenomenon5 image2): 0.953}
  (take_image satellite0 phenomenon5 instrument1 infrared0):
    success: 0.934
    effects: {(have_image phenomenon5 infrared0): 0.985}
  (take_image satellite0 phenomenon5 instrument1 infrared1):
    success: 0.906
    effects: {(have_image phenomenon5 infrared1): 0.974}
  (take_image satellite0 phenomenon6 instrument0 image2):
    success: 0.949
    effects: {(have_image phenomenon6 image2): 0.987}
  (take_image satellite0 phenomenon6 instrument0 infrared0):
    success: 0.91
    effects: {(have_image phenomenon6 infrared0): 0.987}
  (take_image satellite0 phenomenon6 instrument0 infrared1):
    success: 0.976
    effects: {(have_image phenomenon6 infrared1): 0.983}
  (take_image satellite0 phenomenon6 instrument1 image2):
    success: 0.943
    effects: {(have_image phenomenon6 image2): 0.99}
  (take_image satellite0 phenomenon6 instrument1 infrared0):
    success: 0.924
    effects: {(have_image phenomenon6 infrared0): 0.976}
  (take_image satellite0 phenomenon6 instrument1 infrared1):
    success: 0.933
    effects: {(have_image phenomenon6 infrared1): 0.971}
  (take_image satellite0 planet3 instrument0 image2):
    success: 0.945
    effects: {(have_image planet3 image2): 0.989}
  (take_image satellite0 planet3 instrument0 infrared0):
    success: 0.91
    effects: {(have_image planet3 infrared0): 0.989}
  (take_image satellite0 planet3 instrument0 infrared1):
    success: 0.944
    effects: {(have_image planet3 infrared1): 0.998}
  (take_image satellite0 planet3 instrument1 image2):
    success: 0.902
    effects: {(have_image planet3 image2): 0.998}
  (take_image satellite0 planet3 instrument1 infrared0):
    success: 0.949
    effects: {(have_image planet3 infrared0): 0.958}
  (take_image satellite0 planet3 instrument1 infrared1):
    success: 0.957
    effects: {(have_image planet3 infrared1): 0.988}
  (take_image satellite0 planet4 instrument0 image2):
    success: 0.961
    effects: {(have_image planet4 image2): 0.953}
  (take_image satellite0 planet4 instrument0 infrared0):
    success: 0.968
    effects: {(have_image planet4 infrared0): 0.976}
  (take_image satellite0 planet4 instrument0 infrared1):
    success: 0.939
    effects: {(have_image planet4 infrared1): 0.959}
  (take_image satellite0 planet4 instrument1 image2):
    success: 0.962
    effects: {(have_image planet4 image2): 0.997}
  (take_image satellite0 planet4 instrument1 infrared0):
    success: 0.908
    effects: {(have_image planet4 infrared0): 0.997}
  (take_image satellite0 planet4 instrument1 infrared1):
    success: 0.951
    effects: {(have_image planet4 infrared1): 0.97}
  (take_image satellite0 star0 instrument0 image2):
    success: 0.963
    effects: {(have_image star0 image2): 0.992}
  (take_image satellite0 star0 instrument0 infrared0):
    success: 0.949
    effects: {(have_image star0 infrared0): 0.965}
  (take_image satellite0 star0 instrument0 infrared1):
    success: 0.902
    effects: {(have_image star0 infrared1): 0.991}
  (take_image satellite0 star0 instrument1 image2):
    success: 0.9
    effects: {(have_image star0 image2): 0.979}
  (take_image satellite0 star0 instrument1 infrared0):
    success: 0.933
    effects: {(have_image star0 infrared0): 0.953}
  (take_image satellite0 star0 instrument1 infrared1):
    success: 0.907
    effects: {(have_image star0 infrared1): 0.958}
  (take_image satellite0 star7 instrument0 image2):
    success: 0.984
    effects: {(have_image star7 image2): 0.984}
  (take_image satellite0 star7 instrument0 infrared0):
    success: 0.941
    effects: {(have_image star7 infrared0): 0.965}
  (take_image satellite0 star7 instrument0 infrared1):
    success: 0.96
    effects: {(have_image star7 infrared1): 0.956}
  (take_image satellite0 star7 instrument1 image2):
    success: 0.951
    effects: {(have_image star7 image2): 0.995}
  (take_image satellite0 star7 instrument1 infrared0):
    success: 0.959
    effects: {(have_image star7 infrared0): 0.97}
  (take_image satellite0 star7 instrument1 infrared1):
    success: 0.911
    effects: {(have_image star7 infrared1): 0.953}
  (turn_to satellite0 groundstation1 groundstation2):
    success: 0.958
    effects: {(pointing satellite0 groundstation2): 0.993, (pointing satellite0 groundstation1): 0.993}
  (turn_to satellite0 groundstation1 phenomenon5):
    success: 0.968
    effects: {(pointing satellite0 phenomenon5): 0.95, (pointing satellite0 groundstation1): 0.95}
  (turn_to satellite0 groundstation1 phenomenon6):
    success: 0.965
    effects: {(pointing satellite0 phenomenon6): 0.965, (pointing satellite0 groundstation1): 0.965}
  (turn_to satellite0 groundstation1 planet3):
    success: 0.969
    effects: {(pointing satellite0 planet3): 0.985, (pointing satellite0 groundstation1): 0.985}
  (turn_to satellite0 groundstation1 planet4):
    success: 0.972
    effects: {(pointing satellite0 planet4): 0.97, (pointing satellite0 groundstation1): 0.97}
  (turn_to satellite0 groundstation1 star0):
    success: 0.972
    effects: {(pointing satellite0 star0): 0.989, (pointing satellite0 groundstation1): 0.989}
  (turn_to satellite0 groundstation1 star7):
    success: 0.979
    effects: {(pointing satellite0 star7): 0.961, (pointing satellite0 groundstation1): 0.961}
  (turn_to satellite0 groundstation2 groundstation1):
    success: 0.958
    effects: {(pointing satellite0 groundstation1): 0.99, (pointing satellite0 groundstation2): 0.99}
  (turn_to satellite0 groundstation2 phenomenon5):
    success: 0.988
    effects: {(pointing satellite0 phenomenon5): 0.96, (pointing satellite0 groundstation2): 0.96}
  (turn_to satellite0 groundstation2 phenomenon6):
    success: 0.927
    effects: {(pointing satellite0 phenomenon6): 0.974, (pointing satellite0 groundstation2): 0.974}
  (turn_to satellite0 groundstation2 planet3):
    success: 0.922
    effects: {(pointing satellite0 planet3): 0.985, (pointing satellite0 groundstation2): 0.985}
  (turn_to satellite0 groundstation2 planet4):
    success: 0.936
    effects: {(pointing satellite0 planet4): 0.976, (pointing satellite0 groundstation2): 0.976}
  (turn_to satellite0 groundstation2 star0):
    success: 0.975
    effects: {(pointing satellite0 star0): 0.961, (pointing satellite0 groundstation2): 0.961}
  (turn_to satellite0 groundstation2 star7):
    success: 0.924
    effects: {(pointing satellite0 star7): 0.952, (pointing satellite0 groundstation2): 0.952}
  (turn_to satellite0 phenomenon5 groundstation1):
    success: 0.973
    effects: {(pointing satellite0 groundstation1): 0.975, (pointing satellite0 phenomenon5): 0.975}
  (turn_to satellite0 phenomenon5 groundstation2):
    success: 0.926
    effects: {(pointing satellite0 groundstation2): 0.963, (pointing satellite0 phenomenon5): 0.963}
  (turn_to satellite0 phenomenon5 phenomenon6):
    success: 0.946
    effects: {(pointing satellite0 phenomenon6): 0.988, (pointing satellite0 phenomenon5): 0.988}
  (turn_to satellite0 phenomenon5 planet3):
    success: 0.989
    effects: {(pointing satellite0 planet3): 0.959, (pointing satellite0 phenomenon5): 0.959}
  (turn_to satellite0 phenomenon5 planet4):
    success: 0.949
    effects: {(pointing satellite0 planet4): 0.951, (pointing satellite0 phenomenon5): 0.951}
  (turn_to satellite0 phenomenon5 star0):
    success: 0.966
    effects: {(pointing satellite0 star0): 0.986, (pointing satellite0 phenomenon5): 0.986}
  (turn_to satellite0 phenomenon5 star7):
    success: 0.968
    effects: {(pointing satellite0 star7): 0.974, (pointing satellite0 phenomenon5): 0.974}
  (turn_to satellite0 phenomenon6 groundstation1):
    success: 0.939
    effects: {(pointing satellite0 groundstation1): 0.958, (pointing satellite0 phenomenon6): 0.958}
  (turn_to satellite0 phenomenon6 groundstation2):
    success: 0.924
    effects: {(pointing satellite0 groundstation2): 0.959, (pointing satellite0 phenomenon6): 0.959}
  (turn_to satellite0 phenomenon6 phenomenon5):
    success: 0.973
    effects: {(pointing satellite0 phenomenon5): 0.969, (pointing satellite0 phenomenon6): 0.969}
  (turn_to satellite0 phenomenon6 planet3):
    success: 0.915
    effects: {(pointing satellite0 planet3): 0.961, (pointing satellite0 phenomenon6): 0.961}
  (turn_to satellite0 phenomenon6 planet4):
    success: 0.967
    effects: {(pointing satellite0 planet4): 0.988, (pointing satellite0 phenomenon6): 0.988}
  (turn_to satellite0 phenomenon6 star0):
    success: 0.907
    effects: {(pointing satellite0 star0): 0.989, (pointing satellite0 phenomenon6): 0.989}
  (turn_to satellite0 phenomenon6 star7):
    success: 0.94
    effects: {(pointing satellite0 star7): 0.969, (pointing satellite0 phenomenon6): 0.969}
  (turn_to satellite0 planet3 groundstation1):
    success: 0.915
    effects: {(pointing satellite0 groundstation1): 0.989, (pointing satellite0 planet3): 0.989}
  (turn_to satellite0 planet3 groundstation2):
    success: 0.969
    effects: {(pointing satellite0 groundstation2): 0.998, (pointing satellite0 planet3): 0.998}
  (turn_to satellite0 planet3 phenomenon5):
    success: 0.931
    effects: {(pointing satellite0 phenomenon5): 0.975, (pointing satellite0 planet3): 0.975}
  (turn_to satellite0 planet3 phenomenon6):
    success: 0.935
    effects: {(pointing satellite0 phenomenon6): 0.983, (pointing satellite0 planet3): 0.983}
  (turn_to satellite0 planet3 planet4):
    success: 0.935
    effects: {(pointing satellite0 planet4): 0.977, (pointing satellite0 planet3): 0.977}
  (turn_to satellite0 planet3 star0):
    success: 0.918
    effects: {(pointing satellite0 star0): 0.981, (pointing satellite0 planet3): 0.981}
  (turn_to satellite0 planet3 star7):
    success: 0.914
    effects: {(pointing satellite0 star7): 0.952, (pointing satellite0 planet3): 0.952}
  (turn_to satellite0 planet4 groundstation1):
    success: 0.981
    effects: {(pointing satellite0 groundstation1): 0.971, (pointing satellite0 planet4): 0.971}
  (turn_to satellite0 planet4 groundstation2):
    success: 0.91
    effects: {(pointing satellite0 groundstation2): 0.978, (pointing satellite0 planet4): 0.978}
  (turn_to satellite0 planet4 phenomenon5):
    success: 0.919
    effects: {(pointing satellite0 phenomenon5): 0.975, (pointing satellite0 planet4): 0.975}
  (turn_to satellite0 planet4 phenomenon6):
    success: 0.939
    effects: {(pointing satellite0 phenomenon6): 0.982, (pointing satellite0 planet4): 0.982}
  (turn_to satellite0 planet4 planet3):
    success: 0.926
    effects: {(pointing satellite0 planet3): 0.967, (pointing satellite0 planet4): 0.967}
  (turn_to satellite0 planet4 star0):
    success: 0.902
    effects: {(pointing satellite0 star0): 0.99, (pointing satellite0 planet4): 0.99}
  (turn_to satellite0 planet4 star7):
    success: 0.931
    effects: {(pointing satellite0 star7): 0.96, (pointing satellite0 planet4): 0.96}
  (turn_to satellite0 star0 groundstation1):
    success: 0.96
    effects: {(pointing satellite0 groundstation1): 0.98, (pointing satellite0 star0): 0.98}
  (turn_to satellite0 star0 groundstation2):
    success: 0.933
    effects: {(pointing satellite0 groundstation2): 0.975, (pointing satellite0 star0): 0.975}
  (turn_to satellite0 star0 phenomenon5):
    success: 0.959
    effects: {(pointing satellite0 phenomenon5): 0.988, (pointing satellite0 star0): 0.988}
  (turn_to satellite0 star0 phenomenon6):
    success: 0.946
    effects: {(pointing satellite0 phenomenon6): 0.953, (pointing satellite0 star0): 0.953}
  (turn_to satellite0 star0 planet3):
    success: 0.974
    effects: {(pointing satellite0 planet3): 0.984, (pointing satellite0 star0): 0.984}
  (turn_to satellite0 star0 planet4):
    success: 0.937
    effects: {(pointing satellite0 planet4): 0.997, (pointing satellite0 star0): 0.997}
  (turn_to satellite0 star0 star7):
    success: 0.928
    effects: {(pointing satellite0 star7): 0.981, (pointing satellite0 star0): 0.981}
  (turn_to satellite0 star7 groundstation1):
    success: 0.936
    effects: {(pointing satellite0 groundstation1): 0.952, (pointing satellite0 star7): 0.952}
  (turn_to satellite0 star7 groundstation2):
    success: 0.936
    effects: {(pointing satellite0 groundstation2): 0.996, (pointing satellite0 star7): 0.996}
  (turn_to satellite0 star7 phenomenon5):
    success: 0.974
    effects: {(pointing satellite0 phenomenon5): 0.973, (pointing satellite0 star7): 0.973}
  (turn_to satellite0 star7 phenomenon6):
    success: 0.951
    effects: {(pointing satellite0 phenomenon6): 0.998, (pointing satellite0 star7): 0.998}
  (turn_to satellite0 star7 planet3):
    success: 0.92
    effects: {(pointing satellite0 planet3): 0.982, (pointing satellite0 star7): 0.982}
  (turn_to satellite0 star7 planet4):
    success: 0.954
    effects: {(pointing satellite0 planet4): 0.991, (pointing satellite0 star7): 0.991}
  (turn_to satellite0 star7 star0):
    success: 0.952
    effects: {(pointing satellite0 star0): 0.999, (pointing satellite0 star7): 0.999}
