# believed model of ipc/satellite/p01, σ = 0.5, draw 0, seed 0
facts:
  (calibrated instrument0): {appear: 0.0009897576275308968, disappear: 0.019521839843986453}
  (calibration_target instrument0 groundstation1): {appear: 0.0, disappear: 0.0}
  (calibration_target instrument0 groundstation2): {appear: 0.0, disappear: 0.0}
  (calibration_target instrument0 phenomenon3): {appear: 0.0, disappear: 0.0}
  (calibration_target instrument0 phenomenon4): {appear: 0.0, disappear: 0.0}
  (calibration_target instrument0 phenomenon6): {appear: 0.0, disappear: 0.0}
  (calibration_target instrument0 star0): {appear: 0.0, disappear: 0.0}
  (calibration_target instrument0 star5): {appear: 0.0, disappear: 0.0}
  (have_image groundstation1 image1): {appear: 0.0017297537141308021, disappear: 0.0071254197898478425}
  (have_image groundstation1 spectrograph2): {appear: 0.003407589098913919, disappear: 0.015556364387311741}
  (have_image groundstation1 thermograph0): {appear: 0.007731677613468539, disappear: 0.0056831438662084}
  (have_image groundstation2 image1): {appear: 0.009844787709812371, disappear: 0.0005701825279036822}
  (have_image groundstation2 spectrograph2): {appear: 0.0019104605138093066, disappear: 0.009125975792739096}
  (have_image groundstation2 thermograph0): {appear: 0.004538640208054535, disappear: 0.0008406986361496521}
  (have_image phenomenon3 image1): {appear: 0.004855333403667584, disappear: 0.0023098187565545785}
  (have_image phenomenon3 spectrograph2): {appear: 0.0, disappear: 0.006311845914558863}
  (have_image phenomenon3 thermograph0): {appear: 0.008999021718488728, disappear: 0.011630526822358886}
  (have_image phenomenon4 image1): {appear: 0.0006335713635716287, disappear: 0.005392212495808221}
  (have_image phenomenon4 spectrograph2): {appear: 0.0, disappear: 0.0047960337497544815}
  (have_image phenomenon4 thermograph0): {appear: 0.00754335851084745, disappear: 0.003539692738102286}
  (have_image phenomenon6 image1): {appear: 0.009893627030718976, disappear: 0.0}
  (have_image phenomenon6 spectrograph2): {appear: 0.0, disappear: 0.0}
  (have_image phenomenon6 thermograph0): {appear: 0.001786278752733895, disappear: 0.0026395594541640146}
  (have_image star0 image1): {appear: 0.0037242230665873854, disappear: 0.0213641012375104}
  (have_image star0 spectrograph2): {appear: 0.002722669427508153, disappear: 0.01511876686327904}
  (have_image star0 thermograph0): {appear: 0.007873538868809619, disappear: 0.025431389100854875}
  (have_image star5 image1): {appear: 0.0041685723990311455, disappear: 0.003940763370736654}
  (have_image star5 spectrograph2): {appear: 0.0018184724777786613, disappear: 0.01056010433878795}
  (have_image star5 thermograph0): {appear: 0.0037675220450799334, disappear: 0.002624689013538631}
  (on_board instrument0 satellite0): {appear: 0.0, disappear: 0.0}
  (pointing satellite0 groundstation1): {appear: 0.003532015030139472, disappear: 0.002753870434208812}
  (pointing satellite0 groundstation2): {appear: 0.0036527000963014577, disappear: 0.02152430382287097}
  (pointing satellite0 phenomenon3): {appear: 0.005586612151968359, disappear: 0.0035354007289331653}
  (pointing satellite0 phenomenon4): {appear: 0.005449855817340175, disappear: 0.004968765469087304}
  (pointing satellite0 phenomenon6): {appear: 0.0016046369592950544, disappear: 0.025533012809541462}
  (pointing satellite0 star0): {appear: 0.015121101243072985, disappear: 0.006775102656563092}
  (pointing satellite0 star5): {appear: 0.001083717663329097, disappear: 0.011138942414564125}
  (power_avail satellite0): {appear: 0.006120498916843532, disappear: 0.010110163320275188}
  (power_on instrument0): {appear: 0.0, disappear: 0.0029182584387515507}
  (supports instrument0 image1): {appear: 0.0, disappear: 0.0}
  (supports instrument0 spectrograph2): {appear: 0.0, disappear: 0.0}
  (supports instrument0 thermograph0): {appear: 0.0, disappear: 0.0}
actions:
  (calibrate satellite0 instrument0 groundstation2):
    success: 0.9675465127022285
    effects: {(calibrated instrument0): 0.9494111727548569}
  (switch_off instrument0 satellite0):
    success: 0.8824388450396182
    effects: {(power_on instrument0): 0.95386750705893, (power_avail satellite0): 0.880307131786651}
  (switch_on instrument0 satellite0):
    success: 0.8791671744479703
    effects: {(calibrated instrument0): 0.9640392981522684, (power_avail satellite0): 0.96500879744126,
      (power_on instrument0): 0.9856489333032933}
  (take_image satellite0 groundstation1 instrument0 thermograph0):
    success: 0.9743674627393853
    effects: {(have_image groundstation1 thermograph0): 0.9929288034603622}
  (take_image satellite0 groundstation2 instrument0 thermograph0):
    success: 0.8827705854924237
    effects: {(have_image groundstation2 thermograph0): 0.9768339924031827}
  (take_image satellite0 phenomenon3 instrument0 thermograph0):
    success: 0.9714142047012787
    effects: {(have_image phenomenon3 thermograph0): 0.9925817431360063}
  (take_image satellite0 phenomenon4 instrument0 thermograph0):
    success: 0.9392153574645433
    effects: {(have_image phenomenon4 thermograph0): 0.9776923298996004}
  (take_image satellite0 phenomenon6 instrument0 thermograph0):
    success: 0.903965151197271
    effects: {(have_image phenomenon6 thermograph0): 0.9630790771701239}
  (take_image satellite0 star0 instrument0 thermograph0):
    success: 0.9839454138709743
    effects: {(have_image star0 thermograph0): 0.993527060298679}
  (take_image satellite0 star5 instrument0 thermograph0):
    success: 0.9405322746842926
    effects: {(have_image star5 thermograph0): 0.9993018951684683}
  (turn_to satellite0 groundstation1 groundstation2):
    success: 0.9674854881635713
    effects: {(pointing satellite0 groundstation2): 0.9581436937364174, (pointing satellite0 groundstation1): 0.9653405178043432}
  (turn_to satellite0 groundstation1 phenomenon3):
    success: 0.9058419046540023
    effects: {(pointing satellite0 phenomenon3): 0.9800113716749861, (pointing satellite0 groundstation1): 0.9222115343999916}
  (turn_to satellite0 groundstation1 phenomenon4):
    success: 0.9743384242546999
    effects: {(pointing satellite0 phenomenon4): 0.9930567923032725, (pointing satellite0 groundstation1): 0.9979692841017056}
  (turn_to satellite0 groundstation1 phenomenon6):
    success: 0.8089067320595154
    effects: {(pointing satellite0 phenomenon6): 0.9489606428793798, (pointing satellite0 groundstation1): 0.9704413344337646}
  (turn_to satellite0 groundstation1 star0):
    success: 0.909901338310432
    effects: {(pointing satellite0 star0): 0.9958159415003427, (pointing satellite0 groundstation1): 0.984914013820469}
  (turn_to satellite0 groundstation1 star5):
    success: 0.9604379810683825
    effects: {(pointing satellite0 star5): 0.9692124936854806, (pointing satellite0 groundstation1): 0.9732208004435389}
  (turn_to satellite0 groundstation2 groundstation1):
    success: 0.9725791323326539
    effects: {(pointing satellite0 groundstation1): 0.9944602820403668, (pointing satellite0 groundstation2): 0.9949994828060621}
  (turn_to satellite0 groundstation2 phenomenon3):
    success: 0.9253980005020661
    effects: {(pointing satellite0 phenomenon3): 0.9552216914521752, (pointing satellite0 groundstation2): 0.9303044754603229}
  (turn_to satellite0 groundstation2 phenomenon4):
    success: 0.9682449297573648
    effects: {(pointing satellite0 phenomenon4): 0.993379054398657, (pointing satellite0 groundstation2): 0.9970501166152865}
  (turn_to satellite0 groundstation2 phenomenon6):
    success: 0.9814841554011882
    effects: {(pointing satellite0 phenomenon6): 0.9728613399917226, (pointing satellite0 groundstation2): 0.9761526890972689}
  (turn_to satellite0 groundstation2 star0):
    success: 0.8855890328627942
    effects: {(pointing satellite0 star0): 0.988880171076079, (pointing satellite0 groundstation2): 0.9911954596878317}
  (turn_to satellite0 groundstation2 star5):
    success: 0.9592641727835833
    effects: {(pointing satellite0 star5): 0.9994014439935539, (pointing satellite0 groundstation2): 0.9990361231024482}
  (turn_to satellite0 phenomenon3 groundstation1):
    success: 0.9885554809241538
    effects: {(pointing satellite0 groundstation1): 0.9969318776839197, (pointing satellite0 phenomenon3): 0.9972996238304337}
  (turn_to satellite0 phenomenon3 groundstation2):
    success: 0.9744197038196234
    effects: {(pointing satellite0 groundstation2): 0.9629284115676254, (pointing satellite0 phenomenon3): 0.917304408058151}
  (turn_to satellite0 phenomenon3 phenomenon4):
    success: 0.9524345875153212
    effects: {(pointing satellite0 phenomenon4): 0.9717397882243508, (pointing satellite0 phenomenon3): 0.9752663501670787}
  (turn_to satellite0 phenomenon3 phenomenon6):
    success: 0.9308329951071099
    effects: {(pointing satellite0 phenomenon6): 0.9862702469461718, (pointing satellite0 phenomenon3): 0.9932423587024144}
  (turn_to satellite0 phenomenon3 star0):
    success: 0.9807770184998299
    effects: {(pointing satellite0 star0): 0.9435939207623881, (pointing satellite0 phenomenon3): 0.9532336599280973}
  (turn_to satellite0 phenomenon3 star5):
    success: 0.9581076379503067
    effects: {(pointing satellite0 star5): 0.9910773315705578, (pointing satellite0 phenomenon3): 0.9890832780827025}
  (turn_to satellite0 phenomenon4 groundstation1):
    success: 0.975755967025461
    effects: {(pointing satellite0 groundstation1): 0.9397567984878153, (pointing satellite0 phenomenon4): 0.984473179263033}
  (turn_to satellite0 phenomenon4 groundstation2):
    success: 0.9841399954077185
    effects: {(pointing satellite0 groundstation2): 0.9697037785444611, (pointing satellite0 phenomenon4): 0.9403882732495148}
  (turn_to satellite0 phenomenon4 phenomenon3):
    success: 0.8980759544358465
    effects: {(pointing satellite0 phenomenon3): 0.9688064085238314, (pointing satellite0 phenomenon4): 0.9730035345440976}
  (turn_to satellite0 phenomenon4 phenomenon6):
    success: 0.9543420525033922
    effects: {(pointing satellite0 phenomenon6): 0.9772486516648636, (pointing satellite0 phenomenon4): 0.9820971146687631}
  (turn_to satellite0 phenomenon4 star0):
    success: 0.947138910507673
    effects: {(pointing satellite0 star0): 0.9518518986328222, (pointing satellite0 phenomenon4): 0.9645011007051323}
  (turn_to satellite0 phenomenon4 star5):
    success: 0.9713372305028182
    effects: {(pointing satellite0 star5): 0.9534948110116879, (pointing satellite0 phenomenon4): 0.9682367499715043}
  (turn_to satellite0 phenomenon6 groundstation1):
    success: 0.9851866518238339
    effects: {(pointing satellite0 groundstation1): 0.9506814040380094, (pointing satellite0 phenomenon6): 0.9421367588480128}
  (turn_to satellite0 phenomenon6 groundstation2):
    success: 0.984102486996042
    effects: {(pointing satellite0 groundstation2): 0.971840574480898, (pointing satellite0 phenomenon6): 0.9771888751292978}
  (turn_to satellite0 phenomenon6 phenomenon3):
    success: 0.9595937014290495
    effects: {(pointing satellite0 phenomenon3): 0.9802137801137023, (pointing satellite0 phenomenon6): 0.9766901337956507}
  (turn_to satellite0 phenomenon6 phenomenon4):
    success: 0.9754337453830441
    effects: {(pointing satellite0 phenomenon4): 0.9818989680534249, (pointing satellite0 phenomenon6): 0.9774415560458692}
  (turn_to satellite0 phenomenon6 star0):
    success: 0.9527380167383904
    effects: {(pointing satellite0 star0): 0.9857690525506266, (pointing satellite0 phenomenon6): 0.9900329875388366}
  (turn_to satellite0 phenomenon6 star5):
    success: 0.9809395718271342
    effects: {(pointing satellite0 star5): 0.9841870046791223, (pointing satellite0 phenomenon6): 0.9721782258534682}
  (turn_to satellite0 star0 groundstation1):
    success: 0.9383003105050604
    effects: {(pointing satellite0 groundstation1): 0.9851896754722442, (pointing satellite0 star0): 0.9776058482634471}
  (turn_to satellite0 star0 groundstation2):
    success: 0.9924459966031997
    effects: {(pointing satellite0 groundstation2): 0.962664613827387, (pointing satellite0 star0): 0.9286427114456658}
  (turn_to satellite0 star0 phenomenon3):
    success: 0.9829373184534373
    effects: {(pointing satellite0 phenomenon3): 0.9844217399546032, (pointing satellite0 star0): 0.9900302677344666}
  (turn_to satellite0 star0 phenomenon4):
    success: 0.901764292269996
    effects: {(pointing satellite0 phenomenon4): 0.9752513906648604, (pointing satellite0 star0): 0.9902650461181404}
  (turn_to satellite0 star0 phenomenon6):
    success: 0.9674244006785733
    effects: {(pointing satellite0 phenomenon6): 0.9701177893492117, (pointing satellite0 star0): 0.987405361313589}
  (turn_to satellite0 star0 star5):
    success: 0.87483885082856
    effects: {(pointing satellite0 star5): 0.981016717957516, (pointing satellite0 star0): 0.9077138476094966}
  (turn_to satellite0 star5 groundstation1):
    success: 0.9626997154693294
    effects: {(pointing satellite0 groundstation1): 0.9495450168376698, (pointing satellite0 star5): 0.8599146343933866}
  (turn_to satellite0 star5 groundstation2):
    success: 0.9326606706146947
    effects: {(pointing satellite0 groundstation2): 0.9598064625318863, (pointing satellite0 star5): 0.9764828904366025}
  (turn_to satellite0 star5 phenomenon3):
    success: 0.8620247834767892
    effects: {(pointing satellite0 phenomenon3): 0.9517201352719974, (pointing satellite0 star5): 0.9823948803457254}
  (turn_to satellite0 star5 phenomenon4):
    success: 0.8786496757888805
    effects: {(pointing satellite0 phenomenon4): 0.9988434001091477, (pointing satellite0 star5): 0.9968515962418009}
  (turn_to satellite0 star5 phenomenon6):
    success: 0.9553675982483315
    effects: {(pointing satellite0 phenomenon6): 0.9536393852673053, (pointing satellite0 star5): 0.9882102245275499}
  (turn_to satellite0 star5 star0):
    success: 0.9240291195623589
    effects: {(pointing satellite0 star0): 0.9951897804334976, (pointing satellite0 star5): 0.9907856355584895}
