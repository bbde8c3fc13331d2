# believed model of ipc/satellite/p01, σ = 2, draw 1, seed 0
facts:
  (calibrated instrument0): {appear: 0.00023533726416626386, disappear: 0.009434871614409266}
  (calibration_target instrument0 groundstation1): {appear: 0.0, disappear: 0.0}
  (calibration_target instrument0 groundstation2): {appear: 0.0, disappear: 0.0}
  (calibration_target instrument0 phenomenon3): {appear: 0.0, disappear: 0.0}
  (calibration_target instrument0 phenomenon4): {appear: 0.0, disappear: 0.0}
  (calibration_target instrument0 phenomenon6): {appear: 0.0, disappear: 0.0}
  (calibration_target instrument0 star0): {appear: 0.0, disappear: 0.0}
  (calibration_target instrument0 star5): {appear: 0.0, disappear: 0.0}
  (have_image groundstation1 image1): {appear: 0.00036716374311501006, disappear: 0.006210723668359801}
  (have_image groundstation1 spectrograph2): {appear: 0.015033269220866206, disappear: 0.004899446639814495}
  (have_image groundstation1 thermograph0): {appear: 0.001420679148455332, disappear: 0.014423259022857283}
  (have_image groundstation2 image1): {appear: 0.0019747381789370876, disappear: 0.0026932899164166173}
  (have_image groundstation2 spectrograph2): {appear: 0.0006829702586550181, disappear: 0.6494502039890664}
  (have_image groundstation2 thermograph0): {appear: 0.00010258587773037344, disappear: 0.004319637195131641}
  (have_image phenomenon3 image1): {appear: 0.004473706635183863, disappear: 0.0023158457736579424}
  (have_image phenomenon3 spectrograph2): {appear: 0.0, disappear: 0.0009721249750276733}
  (have_image phenomenon3 thermograph0): {appear: 0.0016280710491622255, disappear: 0.02398201043911179}
  (have_image phenomenon4 image1): {appear: 0.001967821598236138, disappear: 0.02104131711257427}
  (have_image phenomenon4 spectrograph2): {appear: 0.0, disappear: 0.013762961179878316}
  (have_image phenomenon4 thermograph0): {appear: 0.038856209289507684, disappear: 0.010365176622759376}
  (have_image phenomenon6 image1): {appear: 0.00474089099942486, disappear: 0.0}
  (have_image phenomenon6 spectrograph2): {appear: 0.0, disappear: 0.0}
  (have_image phenomenon6 thermograph0): {appear: 0.0009919322339443167, disappear: 0.004688352195425714}
  (have_image star0 image1): {appear: 0.0011028446394288276, disappear: 0.045412434703432744}
  (have_image star0 spectrograph2): {appear: 0.02374510830426732, disappear: 0.003841211872332238}
  (have_image star0 thermograph0): {appear: 0.006702011116192583, disappear: 0.0003397510469520969}
  (have_image star5 image1): {appear: 0.014283277148578266, disappear: 0.006120696653163283}
  (have_image star5 spectrograph2): {appear: 2.920188880681858e-05, disappear: 0.020186255338565412}
  (have_image star5 thermograph0): {appear: 0.010045191177336762, disappear: 0.01458875015452158}
  (on_board instrument0 satellite0): {appear: 0.0, disappear: 0.0}
  (pointing satellite0 groundstation1): {appear: 0.020226229048490547, disappear: 0.0003009078772824774}
  (pointing satellite0 groundstation2): {appear: 0.0019675054167140583, disappear: 0.00563186408014171}
  (pointing satellite0 phenomenon3): {appear: 0.0211405209430512, disappear: 0.05276181941783979}
  (pointing satellite0 phenomenon4): {appear: 0.0001933903147738489, disappear: 0.03695606953751272}
  (pointing satellite0 phenomenon6): {appear: 0.0017204868252833573, disappear: 0.0026430832704667897}
  (pointing satellite0 star0): {appear: 0.003250965509544928, disappear: 0.0031018857633929335}
  (pointing satellite0 star5): {appear: 0.0025662103618471536, disappear: 0.041962472535022305}
  (power_avail satellite0): {appear: 0.011405542221927856, disappear: 0.00029789089194436655}
  (power_on instrument0): {appear: 0.0, disappear: 0.0018411025868161133}
  (supports instrument0 image1): {appear: 0.0, disappear: 0.0}
  (supports instrument0 spectrograph2): {appear: 0.0, disappear: 0.0}
  (supports instrument0 thermograph0): {appear: 0.0, disappear: 0.0}
actions:
  (calibrate satellite0 instrument0 groundstation2):
    success: 0.8671874647006748
    effects: {(calibrated instrument0): 0.9927547282967433}
  (switch_off instrument0 satellite0):
    success: 0.778835314513972
    effects: {(power_on instrument0): 0.689472063342913, (power_avail satellite0): 0.8144197726113214}
  (switch_on instrument0 satellite0):
    success: 0.9445700909991738
    effects: {(calibrated instrument0): 0.9370553328638596, (power_avail satellite0): 0.983060227832456,
      (power_on instrument0): 0.9197233645273386}
  (take_image satellite0 groundstation1 instrument0 thermograph0):
    success: 0.715252416833354
    effects: {(have_image groundstation1 thermograph0): 0.9442164657233223}
  (take_image satellite0 groundstation2 instrument0 thermograph0):
    success: 0.9893861607641719
    effects: {(have_image groundstation2 thermograph0): 0.9960733686675678}
  (take_image satellite0 phenomenon3 instrument0 thermograph0):
    success: 0.8694113422262736
    effects: {(have_image phenomenon3 thermograph0): 0.972848228243667}
  (take_image satellite0 phenomenon4 instrument0 thermograph0):
    success: 0.8115894395051523
    effects: {(have_image phenomenon4 thermograph0): 0.8482575527432201}
  (take_image satellite0 phenomenon6 instrument0 thermograph0):
    success: 0.6772290961240929
    effects: {(have_image phenomenon6 thermograph0): 0.6385669146972857}
  (take_image satellite0 star0 instrument0 thermograph0):
    success: 0.9336177254678548
    effects: {(have_image star0 thermograph0): 0.728832395847298}
  (take_image satellite0 star5 instrument0 thermograph0):
    success: 0.942861147822934
    effects: {(have_image star5 thermograph0): 0.9990513748331097}
  (turn_to satellite0 groundstation1 groundstation2):
    success: 0.9587447300775273
    effects: {(pointing satellite0 groundstation2): 0.9817280265337801, (pointing satellite0 groundstation1): 0.9808735301174314}
  (turn_to satellite0 groundstation1 phenomenon3):
    success: 0.8731253879549796
    effects: {(pointing satellite0 phenomenon3): 0.9881992330846415, (pointing satellite0 groundstation1): 0.9558043729719108}
  (turn_to satellite0 groundstation1 phenomenon4):
    success: 0.9789319651249008
    effects: {(pointing satellite0 phenomenon4): 0.9883109492893584, (pointing satellite0 groundstation1): 0.9850443272282503}
  (turn_to satellite0 groundstation1 phenomenon6):
    success: 0.9659088921899233
    effects: {(pointing satellite0 phenomenon6): 0.9143717804020783, (pointing satellite0 groundstation1): 0.9882568559225934}
  (turn_to satellite0 groundstation1 star0):
    success: 0.18647794933986386
    effects: {(pointing satellite0 star0): 0.9786065346328023, (pointing satellite0 groundstation1): 0.5361333372403004}
  (turn_to satellite0 groundstation1 star5):
    success: 0.9982480243238756
    effects: {(pointing satellite0 star5): 0.9519879947159672, (pointing satellite0 groundstation1): 0.9630064058233436}
  (turn_to satellite0 groundstation2 groundstation1):
    success: 0.9881746645735263
    effects: {(pointing satellite0 groundstation1): 0.9935067666086344, (pointing satellite0 groundstation2): 0.95139967153044}
  (turn_to satellite0 groundstation2 phenomenon3):
    success: 0.7761320938217782
    effects: {(pointing satellite0 phenomenon3): 0.9901215249461276, (pointing satellite0 groundstation2): 0.9789580685090307}
  (turn_to satellite0 groundstation2 phenomenon4):
    success: 0.9948578507908107
    effects: {(pointing satellite0 phenomenon4): 0.9998019084319635, (pointing satellite0 groundstation2): 0.9979576409004499}
  (turn_to satellite0 groundstation2 phenomenon6):
    success: 0.8281638858033831
    effects: {(pointing satellite0 phenomenon6): 0.9965606792379081, (pointing satellite0 groundstation2): 0.9905702967763726}
  (turn_to satellite0 groundstation2 star0):
    success: 0.733318123039996
    effects: {(pointing satellite0 star0): 0.9900370879199379, (pointing satellite0 groundstation2): 0.9995862745341312}
  (turn_to satellite0 groundstation2 star5):
    success: 0.8026988505520525
    effects: {(pointing satellite0 star5): 0.9706866819842496, (pointing satellite0 groundstation2): 0.9990717977213707}
  (turn_to satellite0 phenomenon3 groundstation1):
    success: 0.8638325192431243
    effects: {(pointing satellite0 groundstation1): 0.9012142970244748, (pointing satellite0 phenomenon3): 0.9465187780776728}
  (turn_to satellite0 phenomenon3 groundstation2):
    success: 0.9886819910685346
    effects: {(pointing satellite0 groundstation2): 0.9999410656306489, (pointing satellite0 phenomenon3): 0.8826175982476706}
  (turn_to satellite0 phenomenon3 phenomenon4):
    success: 0.9454894722532553
    effects: {(pointing satellite0 phenomenon4): 0.9486294290768187, (pointing satellite0 phenomenon3): 0.8906908039333029}
  (turn_to satellite0 phenomenon3 phenomenon6):
    success: 0.8264752304402623
    effects: {(pointing satellite0 phenomenon6): 0.9933727818411082, (pointing satellite0 phenomenon3): 0.9196518491734185}
  (turn_to satellite0 phenomenon3 star0):
    success: 0.990236304972064
    effects: {(pointing satellite0 star0): 0.9956613324036296, (pointing satellite0 phenomenon3): 0.9740848262193647}
  (turn_to satellite0 phenomenon3 star5):
    success: 0.980503109491794
    effects: {(pointing satellite0 star5): 0.9892881474394173, (pointing satellite0 phenomenon3): 0.9972438905533371}
  (turn_to satellite0 phenomenon4 groundstation1):
    success: 0.9524585768091753
    effects: {(pointing satellite0 groundstation1): 0.996755657549806, (pointing satellite0 phenomenon4): 0.9801665555724032}
  (turn_to satellite0 phenomenon4 groundstation2):
    success: 0.9111880664404535
    effects: {(pointing satellite0 groundstation2): 0.9843208400266332, (pointing satellite0 phenomenon4): 0.999201129114506}
  (turn_to satellite0 phenomenon4 phenomenon3):
    success: 0.9821131974192434
    effects: {(pointing satellite0 phenomenon3): 0.9936936167109913, (pointing satellite0 phenomenon4): 0.9842884189708136}
  (turn_to satellite0 phenomenon4 phenomenon6):
    success: 0.9870077990225168
    effects: {(pointing satellite0 phenomenon6): 0.9973520873951787, (pointing satellite0 phenomenon4): 0.9856893001808985}
  (turn_to satellite0 phenomenon4 star0):
    success: 0.9873547238519504
    effects: {(pointing satellite0 star0): 0.794519838821124, (pointing satellite0 phenomenon4): 0.7768066413016164}
  (turn_to satellite0 phenomenon4 star5):
    success: 0.6084473618833338
    effects: {(pointing satellite0 star5): 0.9827399749854091, (pointing satellite0 phenomenon4): 0.9994427416696418}
  (turn_to satellite0 phenomenon6 groundstation1):
    success: 0.8829117218480534
    effects: {(pointing satellite0 groundstation1): 0.8489401910680274, (pointing satellite0 phenomenon6): 0.7599497069926486}
  (turn_to satellite0 phenomenon6 groundstation2):
    success: 0.9997808342136587
    effects: {(pointing satellite0 groundstation2): 0.7963923661423861, (pointing satellite0 phenomenon6): 0.9966817099877676}
  (turn_to satellite0 phenomenon6 phenomenon3):
    success: 0.5167058220361358
    effects: {(pointing satellite0 phenomenon3): 0.9969570799309384, (pointing satellite0 phenomenon6): 0.9918246467556502}
  (turn_to satellite0 phenomenon6 phenomenon4):
    success: 0.9755705823786176
    effects: {(pointing satellite0 phenomenon4): 0.9682849004192766, (pointing satellite0 phenomenon6): 0.9694147364168212}
  (turn_to satellite0 phenomenon6 star0):
    success: 0.44199846703788725
    effects: {(pointing satellite0 star0): 0.6909743608063984, (pointing satellite0 phenomenon6): 0.9953231257047185}
  (turn_to satellite0 phenomenon6 star5):
    success: 0.9303457894698183
    effects: {(pointing satellite0 star5): 0.8696606178782328, (pointing satellite0 phenomenon6): 0.861723713795175}
  (turn_to satellite0 star0 groundstation1):
    success: 0.9576008481816163
    effects: {(pointing satellite0 groundstation1): 0.9902493641710964, (pointing satellite0 star0): 0.9920791638122792}
  (turn_to satellite0 star0 groundstation2):
    success: 0.9819698833252648
    effects: {(pointing satellite0 groundstation2): 0.9789228189652591, (pointing satellite0 star0): 0.9668188835107019}
  (turn_to satellite0 star0 phenomenon3):
    success: 0.9986728458924056
    effects: {(pointing satellite0 phenomenon3): 0.978840970150872, (pointing satellite0 star0): 0.9361743000354915}
  (turn_to satellite0 star0 phenomenon4):
    success: 0.9899969485717353
    effects: {(pointing satellite0 phenomenon4): 0.9923464396188127, (pointing satellite0 star0): 0.9728799006173078}
  (turn_to satellite0 star0 phenomenon6):
    success: 0.9863750970985175
    effects: {(pointing satellite0 phenomenon6): 0.9777165798601231, (pointing satellite0 star0): 0.6350978387081636}
  (turn_to satellite0 star0 star5):
    success: 0.9453526114955665
    effects: {(pointing satellite0 star5): 0.7030105147541453, (pointing satellite0 star0): 0.8548792212528287}
  (turn_to satellite0 star5 groundstation1):
    success: 0.9797251165481
    effects: {(pointing satellite0 groundstation1): 0.7503112365432956, (pointing satellite0 star5): 0.8239332094986267}
  (turn_to satellite0 star5 groundstation2):
    success: 0.9323842580137058
    effects: {(pointing satellite0 groundstation2): 0.9651905188335496, (pointing satellite0 star5): 0.9695558841351725}
  (turn_to satellite0 star5 phenomenon3):
    success: 0.9933439558334877
    effects: {(pointing satellite0 phenomenon3): 0.9627355105846013, (pointing satellite0 star5): 0.8865754414177803}
  (turn_to satellite0 star5 phenomenon4):
    success: 0.9922214293301864
    effects: {(pointing satellite0 phenomenon4): 0.9577395643634161, (pointing satellite0 star5): 0.9987634154866764}
  (turn_to satellite0 star5 phenomenon6):
    success: 0.9343893320900957
    effects: {(pointing satellite0 phenomenon6): 0.9776318258135794, (pointing satellite0 star5): 0.994734968099188}
  (turn_to satellite0 star5 star0):
    success: 0.9940105707073041
    effects: {(pointing satellite0 star0): 0.9965441786118779, (pointing satellite0 star5): 0.9971908946272869}
