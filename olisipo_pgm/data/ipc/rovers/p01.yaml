facts:
  (at rover0 waypoint0): {appear: 0.002, disappear: 0.013}
  (at rover0 waypoint1): {appear: 0.002, disappear: 0.019}
  (at rover0 waypoint2): {appear: 0.008, disappear: 0.019}
  (at rover0 waypoint3): {appear: 0.004, disappear: 0.012}
  (at_rock_sample waypoint0): {appear: 0.009, disappear: 0.002}
  (at_rock_sample waypoint1): {appear: 0.001, disappear: 0.014}
  (at_rock_sample waypoint2): {appear: 0.002, disappear: 0.001}
  (at_rock_sample waypoint3): {appear: 0.004, disappear: 0.005}
  (at_soil_sample waypoint0): {disappear: 0.004}
  (at_soil_sample waypoint1): {appear: 0.009, disappear: 0.019}
  (at_soil_sample waypoint2): {appear: 0.001, disappear: 0.006}
  (at_soil_sample waypoint3): {disappear: 0.01}
  (available rover0): {appear: 0.006, disappear: 0.004}
  (calibrated camera0 rover0): {appear: 0.003}
  (communicated_image_data objective0 colour): {appear: 0.003, disappear: 0.003}
  (communicated_image_data objective0 high_res): {appear: 0.005, disappear: 0.014}
  (communicated_image_data objective0 low_res): {appear: 0.002, disappear: 0.01}
  (communicated_image_data objective1 colour): {appear: 0.008, disappear: 0.017}
  (communicated_image_data objective1 high_res): {appear: 0.005, disappear: 0.003}
  (communicated_image_data objective1 low_res): {appear: 0.003, disappear: 0.018}
  (communicated_rock_data waypoint0): {appear: 0.004, disappear: 0.006}
  (communicated_rock_data waypoint1): {appear: 0.01, disappear: 0.002}
  (communicated_rock_data waypoint2): {appear: 0.004, disappear: 0.016}
  (communicated_rock_data waypoint3): {appear: 0.004, disappear: 0.003}
  (communicated_soil_data waypoint0): {appear: 0.005, disappear: 0.008}
  (communicated_soil_data waypoint1): {appear: 0.002, disappear: 0.02}
  (communicated_soil_data waypoint2): {appear: 0.006, disappear: 0.012}
  (communicated_soil_data waypoint3): {appear: 0.001, disappear: 0.005}
  (empty rover0store): {appear: 0.004, disappear: 0.011}
  (full rover0store): {disappear: 0.004}
  (have_image rover0 objective0 colour): {appear: 0.007, disappear: 0.016}
  (have_image rover0 objective0 high_res): {appear: 0.008, disappear: 0.01}
  (have_image rover0 objective0 low_res): {appear: 0.006, disappear: 0.009}
  (have_image rover0 objective1 colour): {appear: 0.002, disappear: 0.019}
  (have_image rover0 objective1 high_res): {appear: 0.001, disappear: 0.003}
  (have_image rover0 objective1 low_res): {appear: 0.002, disappear: 0.012}
  (have_rock_analysis rover0 waypoint0): {appear: 0.001, disappear: 0.01}
  (have_rock_analysis rover0 waypoint1): {appear: 0.001, disappear: 0.002}
  (have_rock_analysis rover0 waypoint2): {appear: 0.004, disappear: 0.003}
  (have_rock_analysis rover0 waypoint3): {appear: 0.007, disappear: 0.009}
  (have_soil_analysis rover0 waypoint0): {appear: 0.005, disappear: 0.01}
  (have_soil_analysis rover0 waypoint1): {appear: 0.008}
  (have_soil_analysis rover0 waypoint2): {appear: 0.003, disappear: 0.014}
  (have_soil_analysis rover0 waypoint3): {appear: 0.009, disappear: 0.011}
actions:
  (calibrate rover0 camera0 objective0 waypoint0):
    success: 0.942
    effects: {(calibrated camera0 rover0): 0.952}
  (calibrate rover0 camera0 objective0 waypoint1):
    success: 0.99
    effects: {(calibrated camera0 rover0): 0.958}
  (calibrate rover0 camera0 objective0 waypoint2):
    success: 0.951
    effects: {(calibrated camera0 rover0): 0.991}
  (calibrate rover0 camera0 objective0 waypoint3):
    success: 0.989
    effects: {(calibrated camera0 rover0): 0.997}
  (calibrate rover0 camera0 objective1 waypoint0):
    success: 0.906
    effects: {(calibrated camera0 rover0): 0.984}
  (calibrate rover0 camera0 objective1 waypoint1):
    success: 0.975
    effects: {(calibrated camera0 rover0): 0.972}
  (calibrate rover0 camera0 objective1 waypoint2):
    success: 0.93
    effects: {(calibrated camera0 rover0): 0.968}
  (calibrate rover0 camera0 objective1 waypoint3):
    success: 0.929
    effects: {(calibrated camera0 rover0): 0.957}
  (communicate_image_data rover0 general objective0 colour waypoint0 waypoint0):
    success: 0.936
    effects: {(available rover0): 0.954, (channel_free general): 0.998, (communicated_image_data objective0 colour): 0.991}
  (communicate_image_data rover0 general objective0 colour waypoint0 waypoint1):
    success: 0.922
    effects: {(available rover0): 0.955, (channel_free general): 0.984, (communicated_image_data objective0 colour): 0.964}
  (communicate_image_data rover0 general objective0 colour waypoint0 waypoint2):
    success: 0.967
    effects: {(available rover0): 0.974, (channel_free general): 0.956, (communicated_image_data objective0 colour): 0.994}
  (communicate_image_data rover0 general objective0 colour waypoint0 waypoint3):
    success: 0.976
    effects: {(available rover0): 0.954, (channel_free general): 0.989, (communicated_image_data objective0 colour): 0.97}
  (communicate_image_data rover0 general objective0 colour waypoint1 waypoint0):
    success: 0.987
    effects: {(available rover0): 0.977, (channel_free general): 0.999, (communicated_image_data objective0 colour): 0.968}
  (communicate_image_data rover0 general objective0 colour waypoint1 waypoint1):
    success: 0.918
    effects: {(available rover0): 0.971, (channel_free general): 0.972, (communicated_image_data objective0 colour): 0.951}
  (communicate_image_data rover0 general objective0 colour waypoint1 waypoint2):
    success: 0.979
    effects: {(available rover0): 0.952, (channel_free general): 0.952, (communicated_image_data objective0 colour): 0.971}
  (communicate_image_data rover0 general objective0 colour waypoint1 waypoint3):
    success: 0.974
    effects: {(available rover0): 0.994, (channel_free general): 0.96, (communicated_image_data objective0 colour): 0.978}
  (communicate_image_data rover0 general objective0 colour waypoint2 waypoint0):
    success: 0.982
    effects: {(available rover0): 0.972, (channel_free general): 0.952, (communicated_image_data objective0 colour): 0.989}
  (communicate_image_data rover0 general objective0 colour waypoint2 waypoint1):
    success: 0.983
    effects: {(available rover0): 0.999, (channel_free general): 0.974, (communicated_image_data objective0 colour): 0.966}
  (communicate_image_data rover0 general objective0 colour waypoint2 waypoint2):
    success: 0.97
    effects: {(available rover0): 0.987, (channel_free general): 0.999, (communicated_image_data objective0 colour): 0.996}
  (communicate_image_data rover0 general objective0 colour waypoint2 waypoint3):
    success: 0.983
    effects: {(available rover0): 0.953, (channel_free general): 0.969, (communicated_image_data objective0 colour): 0.985}
  (communicate_image_data rover0 general objective0 colour waypoint3 waypoint0):
    success: 0.906
    effects: {(available rover0): 0.974, (channel_free general): 0.977, (communicated_image_data objective0 colour): 0.987}
  (communicate_image_data rover0 general objective0 colour waypoint3 waypoint1):
    success: 0.91
    effects: {(available rover0): 0.987, (channel_free general): 0.992, (communicated_image_data objective0 colour): 0.983}
  (communicate_image_data rover0 general objective0 colour waypoint3 waypoint2):
    success: 0.943
    effects: {(available rover0): 0.99, (channel_free general): 0.963, (communicated_image_data objective0 colour): 0.976}
  (communicate_image_data rover0 general objective0 colour waypoint3 waypoint3):
    success: 0.933
    effects: {(available rover0): 0.971, (channel_free general): 0.975, (communicated_image_data objective0 colour): 0.989}
  (communicate_image_data rover0 general objective0 high_res waypoint0 waypoint0):
    success: 0.91
    effects: {(available rover0): 0.989, (channel_free general): 0.974, (communicated_image_data objective0 high_res): 0.998}
  (communicate_image_data rover0 general objective0 high_res waypoint0 waypoint1):
    success: 0.902
    effects: {(available rover0): 0.998, (channel_free general): 0.977, (communicated_image_data objective0 high_res): 0.958}
  (communicate_image_data rover0 general objective0 high_res waypoint0 waypoint2):
    success: 0.957
    effects: {(available rover0): 0.988, (channel_free general): 0.984, (communicated_image_data objective0 high_res): 0.953}
  (communicate_image_data rover0 general objective0 high_res waypoint0 waypoint3):
    success: 0.968
    effects: {(available rover0): 0.976, (channel_free general): 0.971, (communicated_image_data objective0 high_res): 0.959}
  (communicate_image_data rover0 general objective0 high_res waypoint1 waypoint0):
    success: 0.962
    effects: {(available rover0): 0.997, (channel_free general): 0.954, (communicated_image_data objective0 high_res): 0.997}
  (communicate_image_data rover0 general objective0 high_res waypoint1 waypoint1):
    success: 0.951
    effects: {(available rover0): 0.97, (channel_free general): 0.985, (communicated_image_data objective0 high_res): 0.992}
  (communicate_image_data rover0 general objective0 high_res waypoint1 waypoint2):
    success: 0.949
    effects: {(available rover0): 0.965, (channel_free general): 0.951, (communicated_image_data objective0 high_res): 0.991}
  (communicate_image_data rover0 general objective0 high_res waypoint1 waypoint3):
    success: 0.9
    effects: {(available rover0): 0.979, (channel_free general): 0.968, (communicated_image_data objective0 high_res): 0.953}
  (communicate_image_data rover0 general objective0 high_res waypoint2 waypoint0):
    success: 0.907
    effects: {(available rover0): 0.958, (channel_free general): 0.997, (communicated_image_data objective0 high_res): 0.984}
  (communicate_image_data rover0 general objective0 high_res waypoint2 waypoint1):
    success: 0.941
    effects: {(available rover0): 0.965, (channel_free general): 0.983, (communicated_image_data objective0 high_res): 0.956}
  (communicate_image_data rover0 general objective0 high_res waypoint2 waypoint2):
    success: 0.951
    effects: {(available rover0): 0.995, (channel_free general): 0.983, (communicated_image_data objective0 high_res): 0.97}
  (communicate_image_data rover0 general objective0 high_res waypoint2 waypoint3):
    success: 0.911
    effects: {(available rover0): 0.953, (channel_free general): 0.982, (communicated_image_data objective0 high_res): 0.993}
  (communicate_image_data rover0 general objective0 high_res waypoint3 waypoint0):
    success: 0.968
    effects: {(available rover0): 0.95, (channel_free general): 0.986, (communicated_image_data objective0 high_res): 0.965}
  (communicate_image_data rover0 general objective0 high_res waypoint3 waypoint1):
    success: 0.969
    effects: {(available rover0): 0.985, (channel_free general): 0.99, (communicated_image_data objective0 high_res): 0.97}
  (communicate_image_data rover0 general objective0 high_res waypoint3 waypoint2):
    success: 0.972
    effects: {(available rover0): 0.989, (channel_free general): 0.994, (communicated_image_data objective0 high_res): 0.961}
  (communicate_image_data rover0 general objective0 high_res waypoint3 waypoint3):
    success: 0.958
    effects: {(available rover0): 0.99, (channel_free general): 0.999, (communicated_image_data objective0 high_res): 0.96}
  (communicate_image_data rover0 general objective0 low_res waypoint0 waypoint0):
    success: 0.927
    effects: {(available rover0): 0.974, (channel_free general): 0.962, (communicated_image_data objective0 low_res): 0.985}
  (communicate_image_data rover0 general objective0 low_res waypoint0 waypoint1):
    success: 0.936
    effects: {(available rover0): 0.976, (channel_free general): 0.992, (communicated_image_data objective0 low_res): 0.961}
  (communicate_image_data rover0 general objective0 low_res waypoint0 waypoint2):
    success: 0.924
    effects: {(available rover0): 0.952, (channel_free general): 0.991, (communicated_image_data objective0 low_res): 0.975}
  (communicate_image_data rover0 general objective0 low_res waypoint0 waypoint3):
    success: 0.926
    effects: {(available rover0): 0.963, (channel_free general): 0.975, (communicated_image_data objective0 low_res): 0.988}
  (communicate_image_data rover0 general objective0 low_res waypoint1 waypoint0):
    success: 0.989
    effects: {(available rover0): 0.959, (channel_free general): 0.977, (communicated_image_data objective0 low_res): 0.951}
  (communicate_image_data rover0 general objective0 low_res waypoint1 waypoint1):
    success: 0.966
    effects: {(available rover0): 0.986, (channel_free general): 0.988, (communicated_image_data objective0 low_res): 0.974}
  (communicate_image_data rover0 general objective0 low_res waypoint1 waypoint2):
    success: 0.939
    effects: {(available rover0): 0.958, (channel_free general): 0.963, (communicated_image_data objective0 low_res): 0.959}
  (communicate_image_data rover0 general objective0 low_res waypoint1 waypoint3):
    success: 0.973
    effects: {(available rover0): 0.969, (channel_free general): 0.958, (communicated_image_data objective0 low_res): 0.961}
  (communicate_image_data rover0 general objective0 low_res waypoint2 waypoint0):
    success: 0.967
    effects: {(available rover0): 0.988, (channel_free general): 0.954, (communicated_image_data objective0 low_res): 0.989}
  (communicate_image_data rover0 general objective0 low_res waypoint2 waypoint1):
    success: 0.94
    effects: {(available rover0): 0.969, (channel_free general): 0.958, (communicated_image_data objective0 low_res): 0.989}
  (communicate_image_data rover0 general objective0 low_res waypoint2 waypoint2):
    success: 0.969
    effects: {(available rover0): 0.998, (channel_free general): 0.967, (communicated_image_data objective0 low_res): 0.975}
  (communicate_image_data rover0 general objective0 low_res waypoint2 waypoint3):
    success: 0.935
    effects: {(available rover0): 0.983, (channel_free general): 0.97, (communicated_image_data objective0 low_res): 0.977}
  (communicate_image_data rover0 general objective0 low_res waypoint3 waypoint0):
    success: 0.918
    effects: {(available rover0): 0.981, (channel_free general): 0.958, (communicated_image_data objective0 low_res): 0.952}
  (communicate_image_data rover0 general objective0 low_res waypoint3 waypoint1):
    success: 0.981
    effects: {(available rover0): 0.971, (channel_free general): 0.956, (communicated_image_data objective0 low_res): 0.978}
  (communicate_image_data rover0 general objective0 low_res waypoint3 waypoint2):
    success: 0.919
    effects: {(available rover0): 0.975, (channel_free general): 0.971, (communicated_image_data objective0 low_res): 0.982}
  (communicate_image_data rover0 general objective0 low_res waypoint3 waypoint3):
    success: 0.926
    effects: {(available rover0): 0.967, (channel_free general): 0.951, (communicated_image_data objective0 low_res): 0.99}
  (communicate_image_data rover0 general objective1 colour waypoint0 waypoint0):
    success: 0.931
    effects: {(available rover0): 0.96, (channel_free general): 0.983, (communicated_image_data objective1 colour): 0.98}
  (communicate_image_data rover0 general objective1 colour waypoint0 waypoint1):
    success: 0.933
    effects: {(available rover0): 0.975, (channel_free general): 0.983, (communicated_image_data objective1 colour): 0.988}
  (communicate_image_data rover0 general objective1 colour waypoint0 waypoint2):
    success: 0.946
    effects: {(available rover0): 0.953, (channel_free general): 0.991, (communicated_image_data objective1 colour): 0.984}
  (communicate_image_data rover0 general objective1 colour waypoint0 waypoint3):
    success: 0.937
    effects: {(available rover0): 0.997, (channel_free general): 0.966, (communicated_image_data objective1 colour): 0.981}
  (communicate_image_data rover0 general objective1 colour waypoint1 waypoint0):
    success: 0.936
    effects: {(available rover0): 0.952, (channel_free general): 0.97, (communicated_image_data objective1 colour): 0.996}
  (communicate_image_data rover0 general objective1 colour waypoint1 waypoint1):
    success: 0.974
    effects: {(available rover0): 0.973, (channel_free general): 0.978, (communicated_image_data objective1 colour): 0.998}
  (communicate_image_data rover0 general objective1 colour waypoint1 waypoint2):
    success: 0.92
    effects: {(available rover0): 0.982, (channel_free general): 0.98, (communicated_image_data objective1 colour): 0.991}
  (communicate_image_data rover0 general objective1 colour waypoint1 waypoint3):
    success: 0.952
    effects: {(available rover0): 0.999, (channel_free general): 0.983, (communicated_image_data objective1 colour): 0.974}
  (communicate_image_data rover0 general objective1 colour waypoint2 waypoint0):
    success: 0.988
    effects: {(available rover0): 0.953, (channel_free general): 0.96, (communicated_image_data objective1 colour): 0.98}
  (communicate_image_data rover0 general objective1 colour waypoint2 waypoint1):
    success: 0.93
    effects: {(available rover0): 0.967, (channel_free general): 0.981, (communicated_image_data objective1 colour): 0.981}
  (communicate_image_data rover0 general objective1 colour waypoint2 waypoint2):
    success: 0.929
    effects: {(available rover0): 0.993, (channel_free general): 0.991, (communicated_image_data objective1 colour): 0.983}
  (communicate_image_data rover0 general objective1 colour waypoint2 waypoint3):
    success: 0.921
    effects: {(available rover0): 0.984, (channel_free general): 0.989, (communicated_image_data objective1 colour): 0.995}
  (communicate_image_data rover0 general objective1 colour waypoint3 waypoint0):
    success: 0.937
    effects: {(available rover0): 0.957, (channel_free general): 0.962, (communicated_image_data objective1 colour): 0.988}
  (communicate_image_data rover0 general objective1 colour waypoint3 waypoint1):
    success: 0.936
    effects: {(available rover0): 0.964, (channel_free general): 0.956, (communicated_image_data objective1 colour): 0.995}
  (communicate_image_data rover0 general objective1 colour waypoint3 waypoint2):
    success: 0.967
    effects: {(available rover0): 0.968, (channel_free general): 0.952, (communicated_image_data objective1 colour): 0.964}
  (communicate_image_data rover0 general objective1 colour waypoint3 waypoint3):
    success: 0.932
    effects: {(available rover0): 0.963, (channel_free general): 0.951, (communicated_image_data objective1 colour): 0.991}
  (communicate_image_data rover0 general objective1 high_res waypoint0 waypoint0):
    success: 0.936
    effects: {(available rover0): 0.956, (communicated_image_data objective1 high_res): 0.977}
  (communicate_image_data rover0 general objective1 high_res waypoint0 waypoint1):
    success: 0.97
    effects: {(available rover0): 0.951, (channel_free general): 0.973, (communicated_image_data objective1 high_res): 0.98}
  (communicate_image_data rover0 general objective1 high_res waypoint0 waypoint2):
    success: 0.907
    effects: {(available rover0): 0.958, (channel_free general): 0.985, (communicated_image_data objective1 high_res): 0.97}
  (communicate_image_data rover0 general objective1 high_res waypoint0 waypoint3):
    success: 0.922
    effects: {(available rover0): 0.971, (channel_free general): 0.971, (communicated_image_data objective1 high_res): 0.979}
  (communicate_image_data rover0 general objective1 high_res waypoint1 waypoint0):
    success: 0.938
    effects: {(available rover0): 0.975, (channel_free general): 0.962, (communicated_image_data objective1 high_res): 0.994}
  (communicate_image_data rover0 general objective1 high_res waypoint1 waypoint1):
    success: 0.923
    effects: {(available rover0): 0.983, (channel_free general): 0.959, (communicated_image_data objective1 high_res): 0.963}
  (communicate_image_data rover0 general objective1 high_res waypoint1 waypoint2):
    success: 0.928
    effects: {(available rover0): 0.954, (channel_free general): 0.997, (communicated_image_data objective1 high_res): 0.987}
  (communicate_image_data rover0 general objective1 high_res waypoint1 waypoint3):
    success: 0.907
    effects: {(available rover0): 0.992, (channel_free general): 0.974, (communicated_image_data objective1 high_res): 0.952}
  (communicate_image_data rover0 general objective1 high_res waypoint2 waypoint0):
    success: 0.909
    effects: {(available rover0): 0.981, (channel_free general): 0.971, (communicated_image_data objective1 high_res): 0.975}
  (communicate_image_data rover0 general objective1 high_res waypoint2 waypoint1):
    success: 0.96
    effects: {(available rover0): 0.998, (channel_free general): 0.962, (communicated_image_data objective1 high_res): 0.996}
  (communicate_image_data rover0 general objective1 high_res waypoint2 waypoint2):
    success: 0.959
    effects: {(available rover0): 0.975, (channel_free general): 0.967, (communicated_image_data objective1 high_res): 0.991}
  (communicate_image_data rover0 general objective1 high_res waypoint2 waypoint3):
    success: 0.985
    effects: {(available rover0): 0.959, (channel_free general): 0.961, (communicated_image_data objective1 high_res): 0.994}
  (communicate_image_data rover0 general objective1 high_res waypoint3 waypoint0):
    success: 0.92
    effects: {(available rover0): 0.998, (channel_free general): 0.952, (communicated_image_data objective1 high_res): 0.974}
  (communicate_image_data rover0 general objective1 high_res waypoint3 waypoint1):
    success: 0.963
    effects: {(available rover0): 0.956, (channel_free general): 0.991, (communicated_image_data objective1 high_res): 0.996}
  (communicate_image_data rover0 general objective1 high_res waypoint3 waypoint2):
    success: 0.902
    effects: {(available rover0): 0.973, (channel_free general): 0.967, (communicated_image_data objective1 high_res): 0.977}
  (communicate_image_data rover0 general objective1 high_res waypoint3 waypoint3):
    success: 0.971
    effects: {(available rover0): 0.978, (channel_free general): 0.993, (communicated_image_data objective1 high_res): 0.989}
  (communicate_image_data rover0 general objective1 low_res waypoint0 waypoint0):
    success: 0.907
    effects: {(available rover0): 0.996, (channel_free general): 0.951, (communicated_image_data objective1 low_res): 0.987}
  (communicate_image_data rover0 general objective1 low_res waypoint0 waypoint1):
    success: 0.901
    effects: {(available rover0): 0.958, (channel_free general): 0.96, (communicated_image_data objective1 low_res): 0.95}
  (communicate_image_data rover0 general objective1 low_res waypoint0 waypoint2):
    success: 0.987
    effects: {(available rover0): 0.995, (channel_free general): 0.992, (communicated_image_data objective1 low_res): 0.971}
  (communicate_image_data rover0 general objective1 low_res waypoint0 waypoint3):
    success: 0.953
    effects: {(available rover0): 0.987, (channel_free general): 0.959, (communicated_image_data objective1 low_res): 0.978}
  (communicate_image_data rover0 general objective1 low_res waypoint1 waypoint0):
    success: 0.932
    effects: {(available rover0): 0.954, (channel_free general): 0.979, (communicated_image_data objective1 low_res): 0.975}
  (communicate_image_data rover0 general objective1 low_res waypoint1 waypoint1):
    success: 0.962
    effects: {(available rover0): 0.955, (channel_free general): 0.964, (communicated_image_data objective1 low_res): 0.975}
  (communicate_image_data rover0 general objective1 low_res waypoint1 waypoint2):
    success: 0.902
    effects: {(available rover0): 0.964, (channel_free general): 0.956, (communicated_image_data objective1 low_res): 0.985}
  (communicate_image_data rover0 general objective1 low_res waypoint1 waypoint3):
    success: 0.915
    effects: {(available rover0): 0.962, (channel_free general): 0.972, (communicated_image_data objective1 low_res): 0.963}
  (communicate_image_data rover0 general objective1 low_res waypoint2 waypoint0):
    success: 0.919
    effects: {(available rover0): 0.959, (channel_free general): 0.992, (communicated_image_data objective1 low_res): 0.988}
  (communicate_image_data rover0 general objective1 low_res waypoint2 waypoint1):
    success: 0.979
    effects: {(available rover0): 0.979, (channel_free general): 0.956, (communicated_image_data objective1 low_res): 0.971}
  (communicate_image_data rover0 general objective1 low_res waypoint2 waypoint2):
    success: 0.929
    effects: {(available rover0): 0.987, (channel_free general): 0.99, (communicated_image_data objective1 low_res): 0.979}
  (communicate_image_data rover0 general objective1 low_res waypoint2 waypoint3):
    success: 0.917
    effects: {(available rover0): 0.963, (channel_free general): 0.999, (communicated_image_data objective1 low_res): 0.978}
  (communicate_image_data rover0 general objective1 low_res waypoint3 waypoint0):
    success: 0.93
    effects: {(available rover0): 0.956, (channel_free general): 0.951, (communicated_image_data objective1 low_res): 0.966}
  (communicate_image_data rover0 general objective1 low_res waypoint3 waypoint1):
    success: 0.937
    effects: {(available rover0): 0.962, (channel_free general): 0.964, (communicated_image_data objective1 low_res): 0.994}
  (communicate_image_data rover0 general objective1 low_res waypoint3 waypoint2):
    success: 0.989
    effects: {(available rover0): 0.978, (channel_free general): 0.984, (communicated_image_data objective1 low_res): 0.999}
  (communicate_image_data rover0 general objective1 low_res waypoint3 waypoint3):
    success: 0.97
    effects: {(available rover0): 0.952, (channel_free general): 0.978, (communicated_image_data objective1 low_res): 0.988}
  (communicate_rock_data rover0 general waypoint0 waypoint0 waypoint0):
    success: 0.905
    effects: {(available rover0): 0.989, (channel_free general): 0.96, (communicated_rock_data waypoint0): 0.986}
  (communicate_rock_data rover0 general waypoint0 waypoint0 waypoint1):
    success: 0.936
    effects: {(available rover0): 0.986, (channel_free general): 0.998, (communicated_rock_data waypoint0): 0.962}
  (communicate_rock_data rover0 general waypoint0 waypoint0 waypoint2):
    success: 0.968
    effects: {(available rover0): 0.973, (channel_free general): 0.987, (communicated_rock_data waypoint0): 0.976}
  (communicate_rock_data rover0 general waypoint0 waypoint0 waypoint3):
    success: 0.948
    effects: {(available rover0): 0.988, (channel_free general): 0.956, (communicated_rock_data waypoint0): 0.965}
  (communicate_rock_data rover0 general waypoint0 waypoint1 waypoint0):
    success: 0.92
    effects: {(available rover0): 0.966, (channel_free general): 0.956, (communicated_rock_data waypoint0): 0.961}
  (communicate_rock_data rover0 general waypoint0 waypoint1 waypoint1):
    success: 0.951
    effects: {(available rover0): 0.966, (channel_free general): 0.994, (communicated_rock_data waypoint0): 0.982}
  (communicate_rock_data rover0 general waypoint0 waypoint1 waypoint2):
    success: 0.979
    effects: {(available rover0): 0.988, (channel_free general): 0.991, (communicated_rock_data waypoint0): 0.956}
  (communicate_rock_data rover0 general waypoint0 waypoint1 waypoint3):
    success: 0.978
    effects: {(available rover0): 0.968, (channel_free general): 0.985, (communicated_rock_data waypoint0): 0.989}
  (communicate_rock_data rover0 general waypoint0 waypoint2 waypoint0):
    success: 0.903
    effects: {(available rover0): 0.966, (channel_free general): 0.977, (communicated_rock_data waypoint0): 0.967}
  (communicate_rock_data rover0 general waypoint0 waypoint2 waypoint1):
    success: 0.937
    effects: {(available rover0): 0.989, (channel_free general): 0.958, (communicated_rock_data waypoint0): 0.996}
  (communicate_rock_data rover0 general waypoint0 waypoint2 waypoint2):
    success: 0.988
    effects: {(available rover0): 0.962, (channel_free general): 0.989, (communicated_rock_data waypoint0): 0.99}
  (communicate_rock_data rover0 general waypoint0 waypoint2 waypoint3):
    success: 0.932
    effects: {(available rover0): 0.991, (channel_free general): 0.957, (communicated_rock_data waypoint0): 0.988}
  (communicate_rock_data rover0 general waypoint0 waypoint3 waypoint0):
    success: 0.946
    effects: {(available rover0): 0.956, (channel_free general): 0.975, (communicated_rock_data waypoint0): 0.968}
  (communicate_rock_data rover0 general waypoint0 waypoint3 waypoint1):
    success: 0.961
    effects: {(available rover0): 0.975, (channel_free general): 0.996, (communicated_rock_data waypoint0): 0.967}
  (communicate_rock_data rover0 general waypoint0 waypoint3 waypoint2):
    success: 0.99
    effects: {(available rover0): 0.955, (channel_free general): 0.983, (communicated_rock_data waypoint0): 0.967}
  (communicate_rock_data rover0 general waypoint0 waypoint3 waypoint3):
    success: 0.976
    effects: {(available rover0): 0.95, (channel_free general): 0.958, (communicated_rock_data waypoint0): 0.966}
  (communicate_rock_data rover0 general waypoint1 waypoint0 waypoint0):
    success: 0.912
    effects: {(available rover0): 0.964, (channel_free general): 0.97, (communicated_rock_data waypoint1): 0.988}
  (communicate_rock_data rover0 general waypoint1 waypoint0 waypoint1):
    success: 0.932
    effects: {(available rover0): 0.968, (channel_free general): 0.972, (communicated_rock_data waypoint1): 0.962}
  (communicate_rock_data rover0 general waypoint1 waypoint0 waypoint2):
    success: 0.976
    effects: {(available rover0): 0.968, (channel_free general): 0.971, (communicated_rock_data waypoint1): 0.967}
  (communicate_rock_data rover0 general waypoint1 waypoint0 waypoint3):
    success: 0.959
    effects: {(available rover0): 0.965, (channel_free general): 0.969, (communicated_rock_data waypoint1): 0.997}
  (communicate_rock_data rover0 general waypoint1 waypoint1 waypoint0):
    success: 0.923
    effects: {(available rover0): 0.969, (channel_free general): 0.959, (communicated_rock_data waypoint1): 0.965}
  (communicate_rock_data rover0 general waypoint1 waypoint1 waypoint1):
    success: 0.962
    effects: {(available rover0): 0.992, (channel_free general): 0.987, (communicated_rock_data waypoint1): 0.986}
  (communicate_rock_data rover0 general waypoint1 waypoint1 waypoint2):
    success: 0.988
    effects: {(available rover0): 0.985, (channel_free general): 0.963, (communicated_rock_data waypoint1): 0.951}
  (communicate_rock_data rover0 general waypoint1 waypoint1 waypoint3):
    success: 0.979
    effects: {(available rover0): 0.99, (channel_free general): 0.95, (communicated_rock_data waypoint1): 0.977}
  (communicate_rock_data rover0 general waypoint1 waypoint2 waypoint0):
    success: 0.903
    effects: {(available rover0): 0.971, (channel_free general): 0.976, (communicated_rock_data waypoint1): 0.955}
  (communicate_rock_data rover0 general waypoint1 waypoint2 waypoint1):
    success: 0.958
    effects: {(available rover0): 0.995, (channel_free general): 0.969, (communicated_rock_data waypoint1): 0.959}
  (communicate_rock_data rover0 general waypoint1 waypoint2 waypoint2):
    success: 0.986
    effects: {(available rover0): 0.963, (channel_free general): 0.954, (communicated_rock_data waypoint1): 0.953}
  (communicate_rock_data rover0 general waypoint1 waypoint2 waypoint3):
    success: 0.939
    effects: {(available rover0): 0.97, (channel_free general): 0.97, (communicated_rock_data waypoint1): 0.95}
  (communicate_rock_data rover0 general waypoint1 waypoint3 waypoint0):
    success: 0.938
    effects: {(available rover0): 0.989, (channel_free general): 0.995, (communicated_rock_data waypoint1): 0.987}
  (communicate_rock_data rover0 general waypoint1 waypoint3 waypoint1):
    success: 0.902
    effects: {(available rover0): 0.995, (channel_free general): 0.984, (communicated_rock_data waypoint1): 0.985}
  (communicate_rock_data rover0 general waypoint1 waypoint3 waypoint2):
    success: 0.964
    effects: {(available rover0): 0.951, (channel_free general): 0.993, (communicated_rock_data waypoint1): 0.989}
  (communicate_rock_data rover0 general waypoint1 waypoint3 waypoint3):
    success: 0.972
    effects: {(available rover0): 0.974, (channel_free general): 0.995, (communicated_rock_data waypoint1): 0.964}
  (communicate_rock_data rover0 general waypoint2 waypoint0 waypoint0):
    success: 0.972
    effects: {(available rover0): 0.998, (channel_free general): 0.991, (communicated_rock_data waypoint2): 0.981}
  (communicate_rock_data rover0 general waypoint2 waypoint0 waypoint1):
    success: 0.971
    effects: {(available rover0): 0.963, (channel_free general): 0.971, (communicated_rock_data waypoint2): 0.956}
  (communicate_rock_data rover0 general waypoint2 waypoint0 waypoint2):
    success: 0.931
    effects: {(available rover0): 0.991, (channel_free general): 0.978, (communicated_rock_data waypoint2): 0.997}
  (communicate_rock_data rover0 general waypoint2 waypoint0 waypoint3):
    success: 0.981
    effects: {(available rover0): 0.98, (channel_free general): 0.988, (communicated_rock_data waypoint2): 0.95}
  (communicate_rock_data rover0 general waypoint2 waypoint1 waypoint0):
    success: 0.963
    effects: {(available rover0): 0.974, (channel_free general): 0.981, (communicated_rock_data waypoint2): 0.954}
  (communicate_rock_data rover0 general waypoint2 waypoint1 waypoint1):
    success: 0.913
    effects: {(available rover0): 0.962, (channel_free general): 0.975, (communicated_rock_data waypoint2): 0.975}
  (communicate_rock_data rover0 general waypoint2 waypoint1 waypoint2):
    success: 0.943
    effects: {(available rover0): 0.966, (channel_free general): 0.993, (communicated_rock_data waypoint2): 0.954}
  (communicate_rock_data rover0 general waypoint2 waypoint1 waypoint3):
    success: 0.932
    effects: {(available rover0): 0.979, (channel_free general): 0.981, (communicated_rock_data waypoint2): 0.998}
  (communicate_rock_data rover0 general waypoint2 waypoint2 waypoint0):
    success: 0.963
    effects: {(available rover0): 0.971, (channel_free general): 0.997, (communicated_rock_data waypoint2): 0.961}
  (communicate_rock_data rover0 general waypoint2 waypoint2 waypoint1):
    success: 0.983
    effects: {(available rover0): 0.989, (channel_free general): 0.959, (communicated_rock_data waypoint2): 0.992}
  (communicate_rock_data rover0 general waypoint2 waypoint2 waypoint2):
    success: 0.977
    effects: {(available rover0): 0.982, (channel_free general): 0.963, (communicated_rock_data waypoint2): 0.973}
  (communicate_rock_data rover0 general waypoint2 waypoint2 waypoint3):
    success: 0.97
    effects: {(available rover0): 0.974, (channel_free general): 0.984, (communicated_rock_data waypoint2): 0.971}
  (communicate_rock_data rover0 general waypoint2 waypoint3 waypoint0):
    success: 0.958
    effects: {(available rover0): 0.954, (channel_free general): 0.952, (communicated_rock_data waypoint2): 0.982}
  (communicate_rock_data rover0 general waypoint2 waypoint3 waypoint1):
    success: 0.919
    effects: {(available rover0): 0.951, (channel_free general): 0.989, (communicated_rock_data waypoint2): 0.978}
  (communicate_rock_data rover0 general waypoint2 waypoint3 waypoint2):
    success: 0.972
    effects: {(available rover0): 0.99, (channel_free general): 0.96, (communicated_rock_data waypoint2): 0.981}
  (communicate_rock_data rover0 general waypoint2 waypoint3 waypoint3):
    success: 0.961
    effects: {(available rover0): 0.992, (channel_free general): 0.99, (communicated_rock_data waypoint2): 0.988}
  (communicate_rock_data rover0 general waypoint3 waypoint0 waypoint0):
    success: 0.977
    effects: {(available rover0): 0.991, (channel_free general): 0.982, (communicated_rock_data waypoint3): 0.971}
  (communicate_rock_data rover0 general waypoint3 waypoint0 waypoint1):
    success: 0.926
    effects: {(available rover0): 0.956, (channel_free general): 0.954, (communicated_rock_data waypoint3): 0.951}
  (communicate_rock_data rover0 general waypoint3 waypoint0 waypoint2):
    success: 0.938
    effects: {(available rover0): 0.99, (channel_free general): 0.998, (communicated_rock_data waypoint3): 0.955}
  (communicate_rock_data rover0 general waypoint3 waypoint0 waypoint3):
    success: 0.986
    effects: {(available rover0): 0.965, (channel_free general): 0.998, (communicated_rock_data waypoint3): 0.975}
  (communicate_rock_data rover0 general waypoint3 waypoint1 waypoint0):
    success: 0.964
    effects: {(available rover0): 0.959, (channel_free general): 0.962, (communicated_rock_data waypoint3): 0.952}
  (communicate_rock_data rover0 general waypoint3 waypoint1 waypoint1):
    success: 0.948
    effects: {(available rover0): 0.998, (channel_free general): 0.976, (communicated_rock_data waypoint3): 0.996}
  (communicate_rock_data rover0 general waypoint3 waypoint1 waypoint2):
    success: 0.97
    effects: {(available rover0): 0.992, (channel_free general): 0.997, (communicated_rock_data waypoint3): 0.99}
  (communicate_rock_data rover0 general waypoint3 waypoint1 waypoint3):
    success: 0.939
    effects: {(available rover0): 0.955, (channel_free general): 0.983, (communicated_rock_data waypoint3): 0.974}
  (communicate_rock_data rover0 general waypoint3 waypoint2 waypoint0):
    success: 0.924
    effects: {(available rover0): 0.995, (channel_free general): 0.958, (communicated_rock_data waypoint3): 0.975}
  (communicate_rock_data rover0 general waypoint3 waypoint2 waypoint1):
    success: 0.926
    effects: {(available rover0): 0.969, (channel_free general): 0.967, (communicated_rock_data waypoint3): 0.993}
  (communicate_rock_data rover0 general waypoint3 waypoint2 waypoint2):
    success: 0.901
    effects: {(channel_free general): 0.953, (communicated_rock_data waypoint3): 0.994}
  (communicate_rock_data rover0 general waypoint3 waypoint2 waypoint3):
    success: 0.918
    effects: {(available rover0): 0.966, (channel_free general): 0.982, (communicated_rock_data waypoint3): 0.984}
  (communicate_rock_data rover0 general waypoint3 waypoint3 waypoint0):
    success: 0.99
    effects: {(available rover0): 0.97, (channel_free general): 0.987, (communicated_rock_data waypoint3): 0.953}
  (communicate_rock_data rover0 general waypoint3 waypoint3 waypoint1):
    success: 0.91
    effects: {(available rover0): 0.951, (channel_free general): 0.995, (communicated_rock_data waypoint3): 0.995}
  (communicate_rock_data rover0 general waypoint3 waypoint3 waypoint2):
    success: 0.963
    effects: {(available rover0): 0.996, (channel_free general): 0.986, (communicated_rock_data waypoint3): 0.985}
  (communicate_rock_data rover0 general waypoint3 waypoint3 waypoint3):
    success: 0.947
    effects: {(available rover0): 0.992, (channel_free general): 0.978, (communicated_rock_data waypoint3): 0.958}
  (communicate_soil_data rover0 general waypoint0 waypoint0 waypoint0):
    success: 0.927
    effects: {(available rover0): 0.978, (channel_free general): 0.976, (communicated_soil_data waypoint0): 0.99}
  (communicate_soil_data rover0 general waypoint0 waypoint0 waypoint1):
    success: 0.979
    effects: {(available rover0): 0.959, (channel_free general): 0.975, (communicated_soil_data waypoint0): 0.975}
  (communicate_soil_data rover0 general waypoint0 waypoint0 waypoint2):
    success: 0.903
    effects: {(available rover0): 0.998, (channel_free general): 0.966, (communicated_soil_data waypoint0): 0.998}
  (communicate_soil_data rover0 general waypoint0 waypoint0 waypoint3):
    success: 0.961
    effects: {(available rover0): 0.995, (channel_free general): 0.976, (communicated_soil_data waypoint0): 0.993}
  (communicate_soil_data rover0 general waypoint0 waypoint1 waypoint0):
    success: 0.911
    effects: {(available rover0): 0.984, (channel_free general): 0.978, (communicated_soil_data waypoint0): 0.966}
  (communicate_soil_data rover0 general waypoint0 waypoint1 waypoint1):
    success: 0.946
    effects: {(available rover0): 0.964, (channel_free general): 0.988, (communicated_soil_data waypoint0): 0.991}
  (communicate_soil_data rover0 general waypoint0 waypoint1 waypoint2):
    success: 0.91
    effects: {(available rover0): 0.987, (channel_free general): 0.976, (communicated_soil_data waypoint0): 0.963}
  (communicate_soil_data rover0 general waypoint0 waypoint1 waypoint3):
    success: 0.947
    effects: {(available rover0): 0.958, (channel_free general): 0.981, (communicated_soil_data waypoint0): 0.973}
  (communicate_soil_data rover0 general waypoint0 waypoint2 waypoint0):
    success: 0.972
    effects: {(available rover0): 0.984, (channel_free general): 0.974, (communicated_soil_data waypoint0): 0.992}
  (communicate_soil_data rover0 general waypoint0 waypoint2 waypoint1):
    success: 0.978
    effects: {(available rover0): 0.975, (channel_free general): 0.967, (communicated_soil_data waypoint0): 0.974}
  (communicate_soil_data rover0 general waypoint0 waypoint2 waypoint2):
    success: 0.944
    effects: {(available rover0): 0.953, (channel_free general): 0.978, (communicated_soil_data waypoint0): 0.976}
  (communicate_soil_data rover0 general waypoint0 waypoint2 waypoint3):
    success: 0.902
    effects: {(available rover0): 0.96, (channel_free general): 0.978, (communicated_soil_data waypoint0): 0.996}
  (communicate_soil_data rover0 general waypoint0 waypoint3 waypoint0):
    success: 0.914
    effects: {(available rover0): 0.96, (channel_free general): 0.985, (communicated_soil_data waypoint0): 0.972}
  (communicate_soil_data rover0 general waypoint0 waypoint3 waypoint1):
    success: 0.935
    effects: {(available rover0): 0.982, (channel_free general): 0.99, (communicated_soil_data waypoint0): 0.975}
  (communicate_soil_data rover0 general waypoint0 waypoint3 waypoint2):
    success: 0.965
    effects: {(available rover0): 0.992, (channel_free general): 0.999, (communicated_soil_data waypoint0): 0.979}
  (communicate_soil_data rover0 general waypoint0 waypoint3 waypoint3):
    success: 0.927
    effects: {(available rover0): 0.983, (channel_free general): 0.978, (communicated_soil_data waypoint0): 0.983}
  (communicate_soil_data rover0 general waypoint1 waypoint0 waypoint0):
    success: 0.988
    effects: {(available rover0): 0.954, (channel_free general): 0.995, (communicated_soil_data waypoint1): 0.984}
  (communicate_soil_data rover0 general waypoint1 waypoint0 waypoint1):
    success: 0.903
    effects: {(available rover0): 0.985, (channel_free general): 0.956, (communicated_soil_data waypoint1): 0.951}
  (communicate_soil_data rover0 general waypoint1 waypoint0 waypoint2):
    success: 0.947
    effects: {(available rover0): 0.985, (channel_free general): 0.95, (communicated_soil_data waypoint1): 0.962}
  (communicate_soil_data rover0 general waypoint1 waypoint0 waypoint3):
    success: 0.935
    effects: {(available rover0): 0.979, (channel_free general): 0.966, (communicated_soil_data waypoint1): 0.974}
  (communicate_soil_data rover0 general waypoint1 waypoint1 waypoint0):
    success: 0.942
    effects: {(available rover0): 0.973, (channel_free general): 0.985, (communicated_soil_data waypoint1): 0.992}
  (communicate_soil_data rover0 general waypoint1 waypoint1 waypoint1):
    success: 0.98
    effects: {(available rover0): 0.984, (channel_free general): 0.988, (communicated_soil_data waypoint1): 0.995}
  (communicate_soil_data rover0 general waypoint1 waypoint1 waypoint2):
    success: 0.938
    effects: {(available rover0): 0.977, (channel_free general): 0.972, (communicated_soil_data waypoint1): 0.996}
  (communicate_soil_data rover0 general waypoint1 waypoint1 waypoint3):
    success: 0.914
    effects: {(available rover0): 0.989, (channel_free general): 0.963, (communicated_soil_data waypoint1): 0.97}
  (communicate_soil_data rover0 general waypoint1 waypoint2 waypoint0):
    success: 0.921
    effects: {(available rover0): 0.955, (channel_free general): 0.953, (communicated_soil_data waypoint1): 0.987}
  (communicate_soil_data rover0 general waypoint1 waypoint2 waypoint1):
    success: 0.962
    effects: {(available rover0): 0.975, (channel_free general): 0.973, (communicated_soil_data waypoint1): 0.979}
  (communicate_soil_data rover0 general waypoint1 waypoint2 waypoint2):
    success: 0.986
    effects: {(available rover0): 0.972, (channel_free general): 0.963, (communicated_soil_data waypoint1): 0.984}
  (communicate_soil_data rover0 general waypoint1 waypoint2 waypoint3):
    success: 0.988
    effects: {(available rover0): 0.991, (channel_free general): 0.976, (communicated_soil_data waypoint1): 0.964}
  (communicate_soil_data rover0 general waypoint1 waypoint3 waypoint0):
    success: 0.933
    effects: {(available rover0): 0.992, (channel_free general): 0.971, (communicated_soil_data waypoint1): 0.974}
  (communicate_soil_data rover0 general waypoint1 waypoint3 waypoint1):
    success: 0.948
    effects: {(available rover0): 0.958, (channel_free general): 0.986, (communicated_soil_data waypoint1): 0.982}
  (communicate_soil_data rover0 general waypoint1 waypoint3 waypoint2):
    success: 0.917
    effects: {(available rover0): 0.999, (channel_free general): 0.983, (communicated_soil_data waypoint1): 0.967}
  (communicate_soil_data rover0 general waypoint1 waypoint3 waypoint3):
    success: 0.966
    effects: {(available rover0): 0.954, (channel_free general): 0.953, (communicated_soil_data waypoint1): 0.972}
  (communicate_soil_data rover0 general waypoint2 waypoint0 waypoint0):
    success: 0.975
    effects: {(available rover0): 0.996, (channel_free general): 0.994, (communicated_soil_data waypoint2): 0.963}
  (communicate_soil_data rover0 general waypoint2 waypoint0 waypoint1):
    success: 0.986
    effects: {(available rover0): 0.986, (channel_free general): 0.979, (communicated_soil_data waypoint2): 0.954}
  (communicate_soil_data rover0 general waypoint2 waypoint0 waypoint2):
    success: 0.965
    effects: {(available rover0): 0.999, (channel_free general): 0.995, (communicated_soil_data waypoint2): 0.997}
  (communicate_soil_data rover0 general waypoint2 waypoint0 waypoint3):
    success: 0.957
    effects: {(available rover0): 0.951, (channel_free general): 0.966, (communicated_soil_data waypoint2): 0.977}
  (communicate_soil_data rover0 general waypoint2 waypoint1 waypoint0):
    success: 0.951
    effects: {(available rover0): 0.981, (channel_free general): 0.962, (communicated_soil_data waypoint2): 0.971}
  (communicate_soil_data rover0 general waypoint2 waypoint1 waypoint1):
    success: 0.922
    effects: {(available rover0): 0.984, (channel_free general): 0.952, (communicated_soil_data waypoint2): 0.983}
  (communicate_soil_data rover0 general waypoint2 waypoint1 waypoint2):
    success: 0.939
    effects: {(available rover0): 0.977, (channel_free general): 0.961, (communicated_soil_data waypoint2): 0.99}
  (communicate_soil_data rover0 general waypoint2 waypoint1 waypoint3):
    success: 0.938
    effects: {(available rover0): 0.955, (channel_free general): 0.959, (communicated_soil_data waypoint2): 0.969}
  (communicate_soil_data rover0 general waypoint2 waypoint2 waypoint0):
    success: 0.927
    effects: {(available rover0): 0.99, (channel_free general): 0.974, (communicated_soil_data waypoint2): 0.968}
  (communicate_soil_data rover0 general waypoint2 waypoint2 waypoint1):
    success: 0.927
    effects: {(available rover0): 0.991, (channel_free general): 0.981, (communicated_soil_data waypoint2): 0.995}
  (communicate_soil_data rover0 general waypoint2 waypoint2 waypoint2):
    success: 0.94
    effects: {(available rover0): 0.993, (channel_free general): 0.989, (communicated_soil_data waypoint2): 0.987}
  (communicate_soil_data rover0 general waypoint2 waypoint2 waypoint3):
    success: 0.921
    effects: {(available rover0): 0.951, (channel_free general): 0.978, (communicated_soil_data waypoint2): 0.97}
  (communicate_soil_data rover0 general waypoint2 waypoint3 waypoint0):
    success: 0.988
    effects: {(available rover0): 0.966, (communicated_soil_data waypoint2): 0.985}
  (communicate_soil_data rover0 general waypoint2 waypoint3 waypoint1):
    success: 0.983
    effects: {(available rover0): 0.966, (channel_free general): 0.999, (communicated_soil_data waypoint2): 0.976}
  (communicate_soil_data rover0 general waypoint2 waypoint3 waypoint2):
    success: 0.905
    effects: {(available rover0): 0.984, (channel_free general): 0.966, (communicated_soil_data waypoint2): 0.994}
  (communicate_soil_data rover0 general waypoint2 waypoint3 waypoint3):
    success: 0.945
    effects: {(available rover0): 0.971, (channel_free general): 0.97, (communicated_soil_data waypoint2): 0.964}
  (communicate_soil_data rover0 general waypoint3 waypoint0 waypoint0):
    success: 0.983
    effects: {(available rover0): 0.98, (channel_free general): 0.98, (communicated_soil_data waypoint3): 0.989}
  (communicate_soil_data rover0 general waypoint3 waypoint0 waypoint1):
    success: 0.902
    effects: {(available rover0): 0.952, (channel_free general): 0.958, (communicated_soil_data waypoint3): 0.957}
  (communicate_soil_data rover0 general waypoint3 waypoint0 waypoint2):
    success: 0.912
    effects: {(available rover0): 0.969, (channel_free general): 0.985, (communicated_soil_data waypoint3): 0.962}
  (communicate_soil_data rover0 general waypoint3 waypoint0 waypoint3):
    success: 0.914
    effects: {(available rover0): 0.979, (channel_free general): 0.992, (communicated_soil_data waypoint3): 0.976}
  (communicate_soil_data rover0 general waypoint3 waypoint1 waypoint0):
    success: 0.913
    effects: {(available rover0): 0.996, (channel_free general): 0.999, (communicated_soil_data waypoint3): 0.963}
  (communicate_soil_data rover0 general waypoint3 waypoint1 waypoint1):
    success: 0.939
    effects: {(available rover0): 0.959, (channel_free general): 0.951, (communicated_soil_data waypoint3): 0.973}
  (communicate_soil_data rover0 general waypoint3 waypoint1 waypoint2):
    success: 0.99
    effects: {(available rover0): 0.976, (channel_free general): 0.954, (communicated_soil_data waypoint3): 0.97}
  (communicate_soil_data rover0 general waypoint3 waypoint1 waypoint3):
    success: 0.961
    effects: {(available rover0): 0.959, (channel_free general): 0.994, (communicated_soil_data waypoint3): 0.988}
  (communicate_soil_data rover0 general waypoint3 waypoint2 waypoint0):
    success: 0.962
    effects: {(available rover0): 0.989, (channel_free general): 0.979, (communicated_soil_data waypoint3): 0.99}
  (communicate_soil_data rover0 general waypoint3 waypoint2 waypoint1):
    success: 0.989
    effects: {(available rover0): 0.994, (channel_free general): 0.962, (communicated_soil_data waypoint3): 0.977}
  (communicate_soil_data rover0 general waypoint3 waypoint2 waypoint2):
    success: 0.987
    effects: {(available rover0): 0.973, (channel_free general): 0.983, (communicated_soil_data waypoint3): 0.96}
  (communicate_soil_data rover0 general waypoint3 waypoint2 waypoint3):
    success: 0.937
    effects: {(available rover0): 0.964, (channel_free general): 0.96, (communicated_soil_data waypoint3): 0.972}
  (communicate_soil_data rover0 general waypoint3 waypoint3 waypoint0):
    success: 0.931
    effects: {(available rover0): 0.975, (channel_free general): 0.974, (communicated_soil_data waypoint3): 0.995}
  (communicate_soil_data rover0 general waypoint3 waypoint3 waypoint1):
    success: 0.935
    effects: {(available rover0): 0.959, (channel_free general): 0.961, (communicated_soil_data waypoint3): 0.955}
  (communicate_soil_data rover0 general waypoint3 waypoint3 waypoint2):
    success: 0.934
    effects: {(available rover0): 0.96, (channel_free general): 0.998, (communicated_soil_data waypoint3): 0.964}
  (communicate_soil_data rover0 general waypoint3 waypoint3 waypoint3):
    success: 0.932
    effects: {(available rover0): 0.994, (channel_free general): 0.991, (communicated_soil_data waypoint3): 0.969}
  (drop rover0 rover0store):
    success: 0.91
    effects: {(empty rover0store): 0.981, (full rover0store): 0.956}
  (navigate rover0 waypoint0 waypoint0):
    success: 0.958
    effects: {(at rover0 waypoint0): 0.998}
  (navigate rover0 waypoint0 waypoint1):
    success: 0.915
    effects: {(at rover0 waypoint0): 0.973, (at rover0 waypoint1): 0.973}
  (navigate rover0 waypoint0 waypoint2):
    success: 0.909
    effects: {(at rover0 waypoint0): 0.971, (at rover0 waypoint2): 0.971}
  (navigate rover0 waypoint0 waypoint3):
    success: 0.928
    effects: {(at rover0 waypoint0): 0.966, (at rover0 waypoint3): 0.966}
  (navigate rover0 waypoint1 waypoint0):
    success: 0.933
    effects: {(at rover0 waypoint1): 0.991, (at rover0 waypoint0): 0.991}
  (navigate rover0 waypoint1 waypoint1):
    success: 0.904
    effects: {(at rover0 waypoint1): 0.995}
  (navigate rover0 waypoint1 waypoint2):
    success: 0.96
    effects: {(at rover0 waypoint1): 0.953, (at rover0 waypoint2): 0.953}
  (navigate rover0 waypoint1 waypoint3):
    success: 0.937
    effects: {(at rover0 waypoint1): 0.976, (at rover0 waypoint3): 0.976}
  (navigate rover0 waypoint2 waypoint0):
    success: 0.959
    effects: {(at rover0 waypoint2): 0.981, (at rover0 waypoint0): 0.981}
  (navigate rover0 waypoint2 waypoint1):
    success: 0.914
    effects: {(at rover0 waypoint2): 0.97, (at rover0 waypoint1): 0.97}
  (navigate rover0 waypoint2 waypoint2):
    success: 0.989
    effects: {(at rover0 waypoint2): 0.961}
  (navigate rover0 waypoint2 waypoint3):
    success: 0.954
    effects: {(at rover0 waypoint2): 0.991, (at rover0 waypoint3): 0.991}
  (navigate rover0 waypoint3 waypoint0):
    success: 0.982
    effects: {(at rover0 waypoint3): 0.972, (at rover0 waypoint0): 0.972}
  (navigate rover0 waypoint3 waypoint1):
    success: 0.969
    effects: {(at rover0 waypoint3): 0.956, (at rover0 waypoint1): 0.956}
  (navigate rover0 waypoint3 waypoint2):
    success: 0.923
    effects: {(at rover0 waypoint3): 0.952, (at rover0 waypoint2): 0.952}
  (navigate rover0 waypoint3 waypoint3):
    success: 0.92
    effects: {(at rover0 waypoint3): 0.972}
  (sample_rock rover0 rover0store waypoint0):
    success: 0.96
    effects: {(at_rock_sample waypoint0): 0.993, (empty rover0store): 0.961, (full rover0store): 0.957,
      (have_rock_analysis rover0 waypoint0): 0.973}
  (sample_rock rover0 rover0store waypoint1):
    success: 0.925
    effects: {(at_rock_sample waypoint1): 0.997, (empty rover0store): 0.987, (full rover0store): 0.97,
      (have_rock_analysis rover0 waypoint1): 0.971}
  (sample_rock rover0 rover0store waypoint2):
    success: 0.97
    effects: {(at_rock_sample waypoint2): 0.996, (empty rover0store): 0.977, (full rover0store): 0.962,
      (have_rock_analysis rover0 waypoint2): 0.955}
  (sample_rock rover0 rover0store waypoint3):
    success: 0.966
    effects: {(at_rock_sample waypoint3): 0.994, (empty rover0store): 0.962, (full rover0store): 0.967,
      (have_rock_analysis rover0 waypoint3): 0.985}
  (sample_soil rover0 rover0store waypoint0):
    success: 0.971
    effects: {(at_soil_sample waypoint0): 0.977, (empty rover0store): 0.989, (full rover0store): 0.979,
      (have_soil_analysis rover0 waypoint0): 0.955}
  (sample_soil rover0 rover0store waypoint1):
    success: 0.929
    effects: {(at_soil_sample waypoint1): 0.956, (empty rover0store): 0.97, (full rover0store): 0.999,
      (have_soil_analysis rover0 waypoint1): 0.959}
  (sample_soil rover0 rover0store waypoint2):
    success: 0.98
    effects: {(at_soil_sample waypoint2): 0.961, (empty rover0store): 0.976, (full rover0store): 0.962,
      (have_soil_analysis rover0 waypoint2): 0.991}
  (sample_soil rover0 rover0store waypoint3):
    success: 0.976
    effects: {(at_soil_sample waypoint3): 0.956, (empty rover0store): 0.995, (full rover0store): 0.997,
      (have_soil_analysis rover0 waypoint3): 0.994}
  (take_image rover0 waypoint0 objective0 camera0 colour):
    success: 0.914
    effects: {(calibrated camera0 rover0): 0.994, (have_image rover0 objective0 colour): 0.978}
  (take_image rover0 waypoint0 objective0 camera0 high_res):
    success: 0.948
    effects: {(calibrated camera0 rover0): 0.954, (have_image rover0 objective0 high_res): 0.961}
  (take_image rover0 waypoint0 objective0 camera0 low_res):
    success: 0.957
    effects: {(calibrated camera0 rover0): 0.954, (have_image rover0 objective0 low_res): 0.968}
  (take_image rover0 waypoint0 objective1 camera0 colour):
    success: 0.971
    effects: {(calibrated camera0 rover0): 0.975, (have_image rover0 objective1 colour): 0.984}
  (take_image rover0 waypoint0 objective1 camera0 high_res):
    success: 0.978
    effects: {(calibrated camera0 rover0): 0.972, (have_image rover0 objective1 high_res): 0.976}
  (take_image rover0 waypoint0 objective1 camera0 low_res):
    success: 0.952
    effects: {(calibrated camera0 rover0): 0.966, (have_image rover0 objective1 low_res): 0.982}
  (take_image rover0 waypoint1 objective0 camera0 colour):
    success: 0.956
    effects: {(calibrated camera0 rover0): 0.962, (have_image rover0 objective0 colour): 0.973}
  (take_image rover0 waypoint1 objective0 camera0 high_res):
    success: 0.909
    effects: {(calibrated camera0 rover0): 0.984, (have_image rover0 objective0 high_res): 0.987}
  (take_image rover0 waypoint1 objective0 camera0 low_res):
    success: 0.904
    effects: {(calibrated camera0 rover0): 0.982, (have_image rover0 objective0 low_res): 0.986}
  (take_image rover0 waypoint1 objective1 camera0 colour):
    success: 0.921
    effects: {(calibrated camera0 rover0): 0.968, (have_image rover0 objective1 colour): 0.989}
  (take_image rover0 waypoint1 objective1 camera0 high_res):
    success: 0.976
    effects: {(calibrated camera0 rover0): 0.965, (have_image rover0 objective1 high_res): 0.998}
  (take_image rover0 waypoint1 objective1 camera0 low_res):
    success: 0.942
    effects: {(calibrated camera0 rover0): 0.952, (have_image rover0 objective1 low_res): 0.99}
  (take_image rover0 waypoint2 objective0 camera0 colour):
    success: 0.91
    effects: {(calibrated camera0 rover0): 0.952, (have_image rover0 objective0 colour): 0.999}
  (take_image rover0 waypoint2 objective0 camera0 high_res):
    success: 0.976
    effects: {(calibrated camera0 rover0): 0.974, (have_image rover0 objective0 high_res): 0.991}
  (take_image rover0 waypoint2 objective0 camera0 low_res):
    success: 0.92
    effects: {(calibrated camera0 rover0): 0.964, (have_image rover0 objective0 low_res): 0.969}
  (take_image rover0 waypoint2 objective1 camera0 colour):
    success: 0.921
    effects: {(calibrated camera0 rover0): 0.956, (have_image rover0 objective1 colour): 0.982}
  (take_image rover0 waypoint2 objective1 camera0 high_res):
    success: 0.988
    effects: {(calibrated camera0 rover0): 0.953, (have_image rover0 objective1 high_res): 0.972}
  (take_image rover0 waypoint2 objective1 camera0 low_res):
    success: 0.919
    effects: {(calibrated camera0 rover0): 0.978, (have_image rover0 objective1 low_res): 0.968}
  (take_image rover0 waypoint3 objective0 camera0 colour):
    success: 0.931
    effects: {(calibrated camera0 rover0): 0.972, (have_image rover0 objective0 colour): 0.963}
  (take_image rover0 waypoint3 objective0 camera0 high_res):
    success: 0.947
    effects: {(calibrated camera0 rover0): 0.989, (have_image rover0 objective0 high_res): 0.956}
  (take_image rover0 waypoint3 objective0 camera0 low_res):
    success: 0.901
    effects: {(calibrated camera0 rover0): 0.979, (have_image rover0 objective0 low_res): 0.971}
  (take_image rover0 waypoint3 objective1 camera0 colour):
    success: 0.934
    effects: {(calibrated camera0 rover0): 0.99, (have_image rover0 objective1 colour): 0.966}
  (take_image rover0 waypoint3 objective1 camera0 high_res):
    success: 0.926
    effects: {(calibrated camera0 rover0): 0.999, (have_image rover0 objective1 high_res): 0.999}
  (take_image rover0 waypoint3 objective1 camera0 low_res):
    success: 0.914
    effects: {(calibrated camera0 rover0): 0.993, (have_image rover0 objective1 low_res): 0.956}
