# believed model of ipc/satellite/p01, σ = 2, draw 0, seed 0
facts:
  (calibrated instrument0): {appear: 0.0012324600847703798, disappear: 0.002789738241314341}
  (calibration_target instrument0 groundstation1): {appear: 0.0, disappear: 0.0}
  (calibration_target instrument0 groundstation2): {appear: 0.0, disappear: 0.0}
  (calibration_target instrument0 phenomenon3): {appear: 0.0, disappear: 0.0}
  (calibration_target instrument0 phenomenon4): {appear: 0.0, disappear: 0.0}
  (calibration_target instrument0 phenomenon6): {appear: 0.0, disappear: 0.0}
  (calibration_target instrument0 star0): {appear: 0.0, disappear: 0.0}
  (calibration_target instrument0 star5): {appear: 0.0, disappear: 0.0}
  (have_image groundstation1 image1): {appear: 0.00809628546637087, disappear: 0.013495251853797994}
  (have_image groundstation1 spectrograph2): {appear: 0.03163320842186762, disappear: 0.009781429280354963}
  (have_image groundstation1 thermograph0): {appear: 0.004563696775191516, disappear: 0.0005063680627260235}
  (have_image groundstation2 image1): {appear: 0.0013574553903880435, disappear: 0.00017776965505080967}
  (have_image groundstation2 spectrograph2): {appear: 0.0007442131689275348, disappear: 0.06973243099934}
  (have_image groundstation2 thermograph0): {appear: 0.059982236590062084, disappear: 0.0022388633774209437}
  (have_image phenomenon3 image1): {appear: 0.001515202936314545, disappear: 0.0031947962870878363}
  (have_image phenomenon3 spectrograph2): {appear: 0.0, disappear: 0.0017029085117897327}
  (have_image phenomenon3 thermograph0): {appear: 0.0059002858782103785, disappear: 0.015484369598388618}
  (have_image phenomenon4 image1): {appear: 0.002282526107069766, disappear: 0.0007992446480104185}
  (have_image phenomenon4 spectrograph2): {appear: 0.0, disappear: 0.005739294648146562}
  (have_image phenomenon4 thermograph0): {appear: 0.006831847040037739, disappear: 0.00291682994958697}
  (have_image phenomenon6 image1): {appear: 0.0011832728270527722, disappear: 0.0}
  (have_image phenomenon6 spectrograph2): {appear: 0.0, disappear: 0.0}
  (have_image phenomenon6 thermograph0): {appear: 0.012792637306485223, disappear: 0.00042080480872511226}
  (have_image star0 image1): {appear: 0.0038675651279034065, disappear: 0.16461915651436346}
  (have_image star0 spectrograph2): {appear: 0.004126028207919012, disappear: 0.0001297852221967235}
  (have_image star0 thermograph0): {appear: 0.0028665452930731906, disappear: 0.3648506633121217}
  (have_image star5 image1): {appear: 0.0005276946026957906, disappear: 0.0023695284256523993}
  (have_image star5 spectrograph2): {appear: 0.0019359696833452832, disappear: 0.021352250591771572}
  (have_image star5 thermograph0): {appear: 0.022961777867052623, disappear: 0.010927729845802531}
  (on_board instrument0 satellite0): {appear: 0.0, disappear: 0.0}
  (pointing satellite0 groundstation1): {appear: 0.04645025334179733, disappear: 0.0006944035069942114}
  (pointing satellite0 groundstation2): {appear: 0.0020826367813377724, disappear: 0.05447038574549238}
  (pointing satellite0 phenomenon3): {appear: 0.039698572058314605, disappear: 0.0010930454459715392}
  (pointing satellite0 phenomenon4): {appear: 0.0010605264189347476, disappear: 0.022888199492487715}
  (pointing satellite0 phenomenon6): {appear: 0.0008969192583911125, disappear: 0.40174037656527894}
  (pointing satellite0 star0): {appear: 0.014376202484097343, disappear: 0.01953559080659076}
  (pointing satellite0 star5): {appear: 0.00024495740286784446, disappear: 0.0006401375480607105}
  (power_avail satellite0): {appear: 0.000889526048070767, disappear: 0.09959474339446844}
  (power_on instrument0): {appear: 0.0, disappear: 0.003055597829921119}
  (supports instrument0 image1): {appear: 0.0, disappear: 0.0}
  (supports instrument0 spectrograph2): {appear: 0.0, disappear: 0.0}
  (supports instrument0 thermograph0): {appear: 0.0, disappear: 0.0}
actions:
  (calibrate satellite0 instrument0 groundstation2):
    success: 0.9130829917603235
    effects: {(calibrated instrument0): 0.9736231201540723}
  (switch_off instrument0 satellite0):
    success: 0.9106632520813992
    effects: {(power_on instrument0): 0.6339878942983749, (power_avail satellite0): 0.9931554418995758}
  (switch_on instrument0 satellite0):
    success: 0.996804775476445
    effects: {(calibrated instrument0): 0.99904240492023, (power_avail satellite0): 0.8693958194128235,
      (power_on instrument0): 0.7099277824958685}
  (take_image satellite0 groundstation1 instrument0 thermograph0):
    success: 0.9734061439591322
    effects: {(have_image groundstation1 thermograph0): 0.9389108056667327}
  (take_image satellite0 groundstation2 instrument0 thermograph0):
    success: 0.9587122551636151
    effects: {(have_image groundstation2 thermograph0): 0.9898766500246581}
  (take_image satellite0 phenomenon3 instrument0 thermograph0):
    success: 0.9214516676265321
    effects: {(have_image phenomenon3 thermograph0): 0.9562324313959033}
  (take_image satellite0 phenomenon4 instrument0 thermograph0):
    success: 0.9598663814660133
    effects: {(have_image phenomenon4 thermograph0): 0.8986175289602291}
  (take_image satellite0 phenomenon6 instrument0 thermograph0):
    success: 0.928093992177009
    effects: {(have_image phenomenon6 thermograph0): 0.9950492982805498}
  (take_image satellite0 star0 instrument0 thermograph0):
    success: 0.9996182302825024
    effects: {(have_image star0 thermograph0): 0.9550347249188377}
  (take_image satellite0 star5 instrument0 thermograph0):
    success: 0.9935658108093272
    effects: {(have_image star5 thermograph0): 0.938078747273019}
  (turn_to satellite0 groundstation1 groundstation2):
    success: 0.9507361256952971
    effects: {(pointing satellite0 groundstation2): 0.9057242068322761, (pointing satellite0 groundstation1): 0.9935707895859518}
  (turn_to satellite0 groundstation1 phenomenon3):
    success: 0.9740946856337864
    effects: {(pointing satellite0 phenomenon3): 0.7679106589133687, (pointing satellite0 groundstation1): 0.30698564220085084}
  (turn_to satellite0 groundstation1 phenomenon4):
    success: 0.835956561902769
    effects: {(pointing satellite0 phenomenon4): 0.9533523531926352, (pointing satellite0 groundstation1): 0.9543757273580196}
  (turn_to satellite0 groundstation1 phenomenon6):
    success: 0.7274485806870277
    effects: {(pointing satellite0 phenomenon6): 0.7076487271845977, (pointing satellite0 groundstation1): 0.7376050258413257}
  (turn_to satellite0 groundstation1 star0):
    success: 0.988374691094605
    effects: {(pointing satellite0 star0): 0.9655134027843949, (pointing satellite0 groundstation1): 0.9543298476023411}
  (turn_to satellite0 groundstation1 star5):
    success: 0.9953634921313083
    effects: {(pointing satellite0 star5): 0.7598363287332914, (pointing satellite0 groundstation1): 0.9922733192731539}
  (turn_to satellite0 groundstation2 groundstation1):
    success: 0.992567411686279
    effects: {(pointing satellite0 groundstation1): 0.9980624943105059, (pointing satellite0 groundstation2): 0.9964925117367337}
  (turn_to satellite0 groundstation2 phenomenon3):
    success: 0.989168917116113
    effects: {(pointing satellite0 phenomenon3): 0.6717153574928111, (pointing satellite0 groundstation2): 0.9530931537391208}
  (turn_to satellite0 groundstation2 phenomenon4):
    success: 0.9993539915092098
    effects: {(pointing satellite0 phenomenon4): 0.6104475980212855, (pointing satellite0 groundstation2): 0.9711502951630745}
  (turn_to satellite0 groundstation2 phenomenon6):
    success: 0.984730913095105
    effects: {(pointing satellite0 phenomenon6): 0.8486583514893302, (pointing satellite0 groundstation2): 0.7875847757578928}
  (turn_to satellite0 groundstation2 star0):
    success: 0.9990988104808464
    effects: {(pointing satellite0 star0): 0.9940755646177536, (pointing satellite0 groundstation2): 0.997540135150527}
  (turn_to satellite0 groundstation2 star5):
    success: 0.9839901494856759
    effects: {(pointing satellite0 star5): 0.9997610673521871, (pointing satellite0 groundstation2): 0.9963745754543382}
  (turn_to satellite0 phenomenon3 groundstation1):
    success: 0.9737351245780006
    effects: {(pointing satellite0 groundstation1): 0.9967172307612477, (pointing satellite0 phenomenon3): 0.9892178786318737}
  (turn_to satellite0 phenomenon3 groundstation2):
    success: 0.8246779088395421
    effects: {(pointing satellite0 groundstation2): 0.9997085393690344, (pointing satellite0 phenomenon3): 0.977588026622166}
  (turn_to satellite0 phenomenon3 phenomenon4):
    success: 0.9797769036743009
    effects: {(pointing satellite0 phenomenon4): 0.984759741224703, (pointing satellite0 phenomenon3): 0.39082895611345025}
  (turn_to satellite0 phenomenon3 phenomenon6):
    success: 0.9230936795403839
    effects: {(pointing satellite0 phenomenon6): 0.8444445186374107, (pointing satellite0 phenomenon3): 0.7892395311073251}
  (turn_to satellite0 phenomenon3 star0):
    success: 0.9822426056353789
    effects: {(pointing satellite0 star0): 0.9458804795439453, (pointing satellite0 phenomenon3): 0.9722984225961979}
  (turn_to satellite0 phenomenon3 star5):
    success: 0.9978466911574123
    effects: {(pointing satellite0 star5): 0.9924428693256772, (pointing satellite0 phenomenon3): 0.9997028281704317}
  (turn_to satellite0 phenomenon4 groundstation1):
    success: 0.36504813370838174
    effects: {(pointing satellite0 groundstation1): 0.7720762490729404, (pointing satellite0 phenomenon4): 0.761849024669138}
  (turn_to satellite0 phenomenon4 groundstation2):
    success: 0.9759339341866801
    effects: {(pointing satellite0 groundstation2): 0.989745930641061, (pointing satellite0 phenomenon4): 0.17007697703034946}
  (turn_to satellite0 phenomenon4 phenomenon3):
    success: 0.9310993573261145
    effects: {(pointing satellite0 phenomenon3): 0.997123246364953, (pointing satellite0 phenomenon4): 0.9542133165597884}
  (turn_to satellite0 phenomenon4 phenomenon6):
    success: 0.9274196539374351
    effects: {(pointing satellite0 phenomenon6): 0.9738707050601451, (pointing satellite0 phenomenon4): 0.995910114723982}
  (turn_to satellite0 phenomenon4 star0):
    success: 0.8919055566681372
    effects: {(pointing satellite0 star0): 0.967699240108438, (pointing satellite0 phenomenon4): 0.9472497615764387}
  (turn_to satellite0 phenomenon4 star5):
    success: 0.9921417850746946
    effects: {(pointing satellite0 star5): 0.9123906691682001, (pointing satellite0 phenomenon4): 0.9786399822142545}
  (turn_to satellite0 phenomenon6 groundstation1):
    success: 0.9981006330445059
    effects: {(pointing satellite0 groundstation1): 0.961878500106065, (pointing satellite0 phenomenon6): 0.5822874379546308}
  (turn_to satellite0 phenomenon6 groundstation2):
    success: 0.9502655813102557
    effects: {(pointing satellite0 groundstation2): 0.9994856634915146, (pointing satellite0 phenomenon6): 0.991351424275177}
  (turn_to satellite0 phenomenon6 phenomenon3):
    success: 0.8339255157822829
    effects: {(pointing satellite0 phenomenon3): 0.982705932436779, (pointing satellite0 phenomenon6): 0.7101454004599346}
  (turn_to satellite0 phenomenon6 phenomenon4):
    success: 0.9801326520202814
    effects: {(pointing satellite0 phenomenon4): 0.9777613806771978, (pointing satellite0 phenomenon6): 0.9306901045888855}
  (turn_to satellite0 phenomenon6 star0):
    success: 0.8604826355889038
    effects: {(pointing satellite0 star0): 0.9775610765454821, (pointing satellite0 phenomenon6): 0.999930477173096}
  (turn_to satellite0 phenomenon6 star5):
    success: 0.351943370181011
    effects: {(pointing satellite0 star5): 0.9545102460841033, (pointing satellite0 phenomenon6): 0.9758606630879945}
  (turn_to satellite0 star0 groundstation1):
    success: 0.8907407396358861
    effects: {(pointing satellite0 groundstation1): 0.9358321528241076, (pointing satellite0 star0): 0.9976675049745466}
  (turn_to satellite0 star0 groundstation2):
    success: 0.9996401976475886
    effects: {(pointing satellite0 groundstation2): 0.9834212867899135, (pointing satellite0 star0): 0.9598997712301572}
  (turn_to satellite0 star0 phenomenon3):
    success: 0.9936052255751855
    effects: {(pointing satellite0 phenomenon3): 0.9992559509471435, (pointing satellite0 star0): 0.929500376560072}
  (turn_to satellite0 star0 phenomenon4):
    success: 0.9794268577811768
    effects: {(pointing satellite0 phenomenon4): 0.9948000184824336, (pointing satellite0 star0): 0.6422777563079427}
  (turn_to satellite0 star0 phenomenon6):
    success: 0.9432868406564763
    effects: {(pointing satellite0 phenomenon6): 0.5932130841467311, (pointing satellite0 star0): 0.9977236564174601}
  (turn_to satellite0 star0 star5):
    success: 0.9944991116767143
    effects: {(pointing satellite0 star5): 0.8888639857773942, (pointing satellite0 star0): 0.9444855680704386}
  (turn_to satellite0 star5 groundstation1):
    success: 0.9951087653137222
    effects: {(pointing satellite0 groundstation1): 0.6329796995923465, (pointing satellite0 star5): 0.98486353152885}
  (turn_to satellite0 star5 groundstation2):
    success: 0.9204023561537685
    effects: {(pointing satellite0 groundstation2): 0.9765924199100251, (pointing satellite0 star5): 0.9483002132926664}
  (turn_to satellite0 star5 phenomenon3):
    success: 0.9985876047177682
    effects: {(pointing satellite0 phenomenon3): 0.8935817072817234, (pointing satellite0 star5): 0.998965181961575}
  (turn_to satellite0 star5 phenomenon4):
    success: 0.9987769768713071
    effects: {(pointing satellite0 phenomenon4): 0.9956473912059854, (pointing satellite0 star5): 0.9992104471425403}
  (turn_to satellite0 star5 phenomenon6):
    success: 0.9851848597098513
    effects: {(pointing satellite0 phenomenon6): 0.9784737541184394, (pointing satellite0 star5): 0.8437992085639945}
  (turn_to satellite0 star5 star0):
    success: 0.9691737167171561
    effects: {(pointing satellite0 star0): 0.9562818926825027, (pointing satellite0 star5): 0.9828381901064053}
