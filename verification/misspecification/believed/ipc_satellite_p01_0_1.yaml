# believed model of ipc/satellite/p01, σ = 0, draw 1, seed 0
facts:
  (calibrated instrument0): {appear: 0.002, disappear: 0.013}
  (have_image groundstation1 image1): {appear: 0.002, disappear: 0.019}
  (have_image groundstation1 spectrograph2): {appear: 0.008, disappear: 0.019}
  (have_image groundstation1 thermograph0): {appear: 0.004, disappear: 0.012}
  (have_image groundstation2 image1): {appear: 0.009, disappear: 0.002}
  (have_image groundstation2 spectrograph2): {appear: 0.001, disappear: 0.014}
  (have_image groundstation2 thermograph0): {appear: 0.002, disappear: 0.001}
  (have_image phenomenon3 image1): {appear: 0.004, disappear: 0.005}
  (have_image phenomenon3 spectrograph2): {disappear: 0.004}
  (have_image phenomenon3 thermograph0): {appear: 0.009, disappear: 0.019}
  (have_image phenomenon4 image1): {appear: 0.001, disappear: 0.006}
  (have_image phenomenon4 spectrograph2): {disappear: 0.01}
  (have_image phenomenon4 thermograph0): {appear: 0.006, disappear: 0.004}
  (have_image phenomenon6 image1): {appear: 0.003}
  (have_image phenomenon6 thermograph0): {appear: 0.003, disappear: 0.003}
  (have_image star0 image1): {appear: 0.005, disappear: 0.014}
  (have_image star0 spectrograph2): {appear: 0.002, disappear: 0.01}
  (have_image star0 thermograph0): {appear: 0.008, disappear: 0.017}
  (have_image star5 image1): {appear: 0.005, disappear: 0.003}
  (have_image star5 spectrograph2): {appear: 0.003, disappear: 0.018}
  (have_image star5 thermograph0): {appear: 0.004, disappear: 0.006}
  (pointing satellite0 groundstation1): {appear: 0.01, disappear: 0.002}
  (pointing satellite0 groundstation2): {appear: 0.004, disappear: 0.016}
  (pointing satellite0 phenomenon3): {appear: 0.004, disappear: 0.003}
  (pointing satellite0 phenomenon4): {appear: 0.005, disappear: 0.008}
  (pointing satellite0 phenomenon6): {appear: 0.002, disappear: 0.02}
  (pointing satellite0 star0): {appear: 0.006, disappear: 0.012}
  (pointing satellite0 star5): {appear: 0.001, disappear: 0.005}
  (power_avail satellite0): {appear: 0.004, disappear: 0.011}
  (power_on instrument0): {disappear: 0.004}
actions:
  (calibrate satellite0 instrument0 groundstation1):
    success: 0.963
    effects: {(calibrated instrument0): 0.989}
  (calibrate satellite0 instrument0 groundstation2):
    success: 0.97
    effects: {(calibrated instrument0): 0.975}
  (calibrate satellite0 instrument0 phenomenon3):
    success: 0.957
    effects: {(calibrated instrument0): 0.973}
  (calibrate satellite0 instrument0 phenomenon4):
    success: 0.921
    effects: {(calibrated instrument0): 0.997}
  (calibrate satellite0 instrument0 phenomenon6):
    success: 0.913
    effects: {(calibrated instrument0): 0.958}
  (calibrate satellite0 instrument0 star0):
    success: 0.92
    effects: {(calibrated instrument0): 0.979}
  (calibrate satellite0 instrument0 star5):
    success: 0.907
    effects: {(calibrated instrument0): 0.975}
  (switch_off instrument0 satellite0):
    success: 0.906
    effects: {(power_on instrument0): 0.968, (power_avail satellite0): 0.954}
  (switch_on instrument0 satellite0):
    success: 0.912
    effects: {(calibrated instrument0): 0.983, (power_avail satellite0): 0.973, (power_on instrument0): 0.975}
  (take_image satellite0 groundstation1 instrument0 image1):
    success: 0.946
    effects: {(have_image groundstation1 image1): 0.99}
  (take_image satellite0 groundstation1 instrument0 spectrograph2):
    success: 0.901
    effects: {(have_image groundstation1 spectrograph2): 0.966}
  (take_image satellite0 groundstation1 instrument0 thermograph0):
    success: 0.965
    effects: {(have_image groundstation1 thermograph0): 0.994}
  (take_image satellite0 groundstation2 instrument0 image1):
    success: 0.951
    effects: {(have_image groundstation2 image1): 0.974}
  (take_image satellite0 groundstation2 instrument0 spectrograph2): {success: 0.904}
  (take_image satellite0 groundstation2 instrument0 thermograph0):
    success: 0.914
    effects: {(have_image groundstation2 thermograph0): 0.978}
  (take_image satellite0 phenomenon3 instrument0 image1): {success: 0.974}
  (take_image satellite0 phenomenon3 instrument0 spectrograph2):
    success: 0.984
    effects: {(have_image phenomenon3 spectrograph2): 0.954}
  (take_image satellite0 phenomenon3 instrument0 thermograph0):
    success: 0.96
    effects: {(have_image phenomenon3 thermograph0): 0.992}
  (take_image satellite0 phenomenon4 instrument0 image1):
    success: 0.94
    effects: {(have_image phenomenon4 image1): 0.967}
  (take_image satellite0 phenomenon4 instrument0 spectrograph2):
    success: 0.932
    effects: {(have_image phenomenon4 spectrograph2): 0.966}
  (take_image satellite0 phenomenon4 instrument0 thermograph0):
    success: 0.912
    effects: {(have_image phenomenon4 thermograph0): 0.97}
  (take_image satellite0 phenomenon6 instrument0 image1):
    success: 0.907
    effects: {(have_image phenomenon6 image1): 0.998}
  (take_image satellite0 phenomenon6 instrument0 spectrograph2):
    success: 0.973
    effects: {(have_image phenomenon6 spectrograph2): 0.962}
  (take_image satellite0 phenomenon6 instrument0 thermograph0):
    success: 0.909
    effects: {(have_image phenomenon6 thermograph0): 0.984}
  (take_image satellite0 star0 instrument0 image1):
    success: 0.926
    effects: {(have_image star0 image1): 0.987}
  (take_image satellite0 star0 instrument0 spectrograph2):
    success: 0.944
    effects: {(have_image star0 spectrograph2): 0.956}
  (take_image satellite0 star0 instrument0 thermograph0):
    success: 0.98
    effects: {(have_image star0 thermograph0): 0.992}
  (take_image satellite0 star5 instrument0 image1):
    success: 0.907
    effects: {(have_image star5 image1): 0.989}
  (take_image satellite0 star5 instrument0 spectrograph2):
    success: 0.937
    effects: {(have_image star5 spectrograph2): 0.998}
  (take_image satellite0 star5 instrument0 thermograph0):
    success: 0.949
    effects: {(have_image star5 thermograph0): 0.999}
  (turn_to satellite0 groundstation1 groundstation2):
    success: 0.933
    effects: {(pointing satellite0 groundstation2): 0.96, (pointing satellite0 groundstation1): 0.96}
  (turn_to satellite0 groundstation1 phenomenon3):
    success: 0.938
    effects: {(pointing satellite0 phenomenon3): 0.972, (pointing satellite0 groundstation1): 0.972}
  (turn_to satellite0 groundstation1 phenomenon4):
    success: 0.902
    effects: {(pointing satellite0 phenomenon4): 0.994, (pointing satellite0 groundstation1): 0.994}
  (turn_to satellite0 groundstation1 phenomenon6):
    success: 0.903
    effects: {(pointing satellite0 phenomenon6): 0.952, (pointing satellite0 groundstation1): 0.952}
  (turn_to satellite0 groundstation1 star0):
    success: 0.937
    effects: {(pointing satellite0 star0): 0.991, (pointing satellite0 groundstation1): 0.991}
  (turn_to satellite0 groundstation1 star5):
    success: 0.978
    effects: {(pointing satellite0 star5): 0.96, (pointing satellite0 groundstation1): 0.96}
  (turn_to satellite0 groundstation2 groundstation1):
    success: 0.95
    effects: {(pointing satellite0 groundstation1): 0.996, (pointing satellite0 groundstation2): 0.996}
  (turn_to satellite0 groundstation2 phenomenon3):
    success: 0.94
    effects: {(pointing satellite0 phenomenon3): 0.952, (pointing satellite0 groundstation2): 0.952}
  (turn_to satellite0 groundstation2 phenomenon4):
    success: 0.969
    effects: {(pointing satellite0 phenomenon4): 0.996, (pointing satellite0 groundstation2): 0.996}
  (turn_to satellite0 groundstation2 phenomenon6):
    success: 0.988
    effects: {(pointing satellite0 phenomenon6): 0.974, (pointing satellite0 groundstation2): 0.974}
  (turn_to satellite0 groundstation2 star0):
    success: 0.928
    effects: {(pointing satellite0 star0): 0.989, (pointing satellite0 groundstation2): 0.989}
  (turn_to satellite0 groundstation2 star5):
    success: 0.967
    effects: {(pointing satellite0 star5): 0.999, (pointing satellite0 groundstation2): 0.999}
  (turn_to satellite0 phenomenon3 groundstation1):
    success: 0.984
    effects: {(pointing satellite0 groundstation1): 0.996, (pointing satellite0 phenomenon3): 0.996}
  (turn_to satellite0 phenomenon3 groundstation2):
    success: 0.906
    effects: {(pointing satellite0 groundstation2): 0.969, (pointing satellite0 phenomenon3): 0.969}
  (turn_to satellite0 phenomenon3 phenomenon4):
    success: 0.963
    effects: {(pointing satellite0 phenomenon4): 0.953, (pointing satellite0 phenomenon3): 0.953}
  (turn_to satellite0 phenomenon3 phenomenon6):
    success: 0.943
    effects: {(pointing satellite0 phenomenon6): 0.977, (pointing satellite0 phenomenon3): 0.977}
  (turn_to satellite0 phenomenon3 star0):
    success: 0.966
    effects: {(pointing satellite0 star0): 0.955, (pointing satellite0 phenomenon3): 0.955}
  (turn_to satellite0 phenomenon3 star5):
    success: 0.967
    effects: {(pointing satellite0 star5): 0.992, (pointing satellite0 phenomenon3): 0.992}
  (turn_to satellite0 phenomenon4 groundstation1):
    success: 0.959
    effects: {(pointing satellite0 groundstation1): 0.974, (pointing satellite0 phenomenon4): 0.974}
  (turn_to satellite0 phenomenon4 groundstation2):
    success: 0.972
    effects: {(pointing satellite0 groundstation2): 0.963, (pointing satellite0 phenomenon4): 0.963}
  (turn_to satellite0 phenomenon4 phenomenon3):
    success: 0.948
    effects: {(pointing satellite0 phenomenon3): 0.968, (pointing satellite0 phenomenon4): 0.968}
  (turn_to satellite0 phenomenon4 phenomenon6):
    success: 0.938
    effects: {(pointing satellite0 phenomenon6): 0.975, (pointing satellite0 phenomenon4): 0.975}
  (turn_to satellite0 phenomenon4 star0):
    success: 0.971
    effects: {(pointing satellite0 star0): 0.955, (pointing satellite0 phenomenon4): 0.955}
  (turn_to satellite0 phenomenon4 star5):
    success: 0.971
    effects: {(pointing satellite0 star5): 0.974, (pointing satellite0 phenomenon4): 0.974}
  (turn_to satellite0 phenomenon6 groundstation1):
    success: 0.987
    effects: {(pointing satellite0 groundstation1): 0.951, (pointing satellite0 phenomenon6): 0.951}
  (turn_to satellite0 phenomenon6 groundstation2):
    success: 0.986
    effects: {(pointing satellite0 groundstation2): 0.977, (pointing satellite0 phenomenon6): 0.977}
  (turn_to satellite0 phenomenon6 phenomenon3):
    success: 0.915
    effects: {(pointing satellite0 phenomenon3): 0.982, (pointing satellite0 phenomenon6): 0.982}
  (turn_to satellite0 phenomenon6 phenomenon4):
    success: 0.969
    effects: {(pointing satellite0 phenomenon4): 0.984, (pointing satellite0 phenomenon6): 0.984}
  (turn_to satellite0 phenomenon6 star0):
    success: 0.906
    effects: {(pointing satellite0 star0): 0.988, (pointing satellite0 phenomenon6): 0.988}
  (turn_to satellite0 phenomenon6 star5):
    success: 0.946
    effects: {(pointing satellite0 star5): 0.971, (pointing satellite0 phenomenon6): 0.971}
  (turn_to satellite0 star0 groundstation1):
    success: 0.916
    effects: {(pointing satellite0 groundstation1): 0.984, (pointing satellite0 star0): 0.984}
  (turn_to satellite0 star0 groundstation2):
    success: 0.984
    effects: {(pointing satellite0 groundstation2): 0.954, (pointing satellite0 star0): 0.954}
  (turn_to satellite0 star0 phenomenon3):
    success: 0.984
    effects: {(pointing satellite0 phenomenon3): 0.978, (pointing satellite0 star0): 0.978}
  (turn_to satellite0 star0 phenomenon4):
    success: 0.935
    effects: {(pointing satellite0 phenomenon4): 0.985, (pointing satellite0 star0): 0.985}
  (turn_to satellite0 star0 phenomenon6):
    success: 0.975
    effects: {(pointing satellite0 phenomenon6): 0.977, (pointing satellite0 star0): 0.977}
  (turn_to satellite0 star0 star5):
    success: 0.926
    effects: {(pointing satellite0 star5): 0.951, (pointing satellite0 star0): 0.951}
  (turn_to satellite0 star5 groundstation1):
    success: 0.974
    effects: {(pointing satellite0 groundstation1): 0.95, (pointing satellite0 star5): 0.95}
  (turn_to satellite0 star5 groundstation2):
    success: 0.952
    effects: {(pointing satellite0 groundstation2): 0.968, (pointing satellite0 star5): 0.968}
  (turn_to satellite0 star5 phenomenon3):
    success: 0.906
    effects: {(pointing satellite0 phenomenon3): 0.954, (pointing satellite0 star5): 0.954}
  (turn_to satellite0 star5 phenomenon4):
    success: 0.915
    effects: {(pointing satellite0 phenomenon4): 0.997, (pointing satellite0 star5): 0.997}
  (turn_to satellite0 star5 phenomenon6):
    success: 0.961
    effects: {(pointing satellite0 phenomenon6): 0.973, (pointing satellite0 star5): 0.973}
  (turn_to satellite0 star5 star0):
    success: 0.927
    effects: {(pointing satellite0 star0): 0.983, (pointing satellite0 star5): 0.983}
