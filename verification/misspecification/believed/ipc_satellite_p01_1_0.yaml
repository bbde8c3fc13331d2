# believed model of ipc/satellite/p01, σ = 1, draw 0, seed 0
facts:
  (calibrated instrument0): {appear: 0.0011911219786829865, disappear: 0.011962669469206762}
  (calibration_target instrument0 groundstation1): {appear: 0.0, disappear: 0.0}
  (calibration_target instrument0 groundstation2): {appear: 0.0, disappear: 0.0}
  (calibration_target instrument0 phenomenon3): {appear: 0.0, disappear: 0.0}
  (calibration_target instrument0 phenomenon4): {appear: 0.0, disappear: 0.0}
  (calibration_target instrument0 phenomenon6): {appear: 0.0, disappear: 0.0}
  (calibration_target instrument0 star0): {appear: 0.0, disappear: 0.0}
  (calibration_target instrument0 star5): {appear: 0.0, disappear: 0.0}
  (have_image groundstation1 image1): {appear: 0.0022775822015522313, disappear: 0.07742892346112025}
  (have_image groundstation1 spectrograph2): {appear: 0.03475131435582859, disappear: 0.019708232454991717}
  (have_image groundstation1 thermograph0): {appear: 0.011170590221093858, disappear: 0.046337123646959}
  (have_image groundstation2 image1): {appear: 0.014956150710944803, disappear: 0.003733884004083577}
  (have_image groundstation2 spectrograph2): {appear: 0.0007997537383873193, disappear: 0.014560322015932832}
  (have_image groundstation2 thermograph0): {appear: 0.007766435455524255, disappear: 0.0005581848166319788}
  (have_image phenomenon3 image1): {appear: 0.019953724435004525, disappear: 0.008350898201981902}
  (have_image phenomenon3 spectrograph2): {appear: 0.0, disappear: 0.001907920209796634}
  (have_image phenomenon3 thermograph0): {appear: 0.005887123976365817, disappear: 0.009882572462876467}
  (have_image phenomenon4 image1): {appear: 0.0016608194378172738, disappear: 0.003750128114426807}
  (have_image phenomenon4 spectrograph2): {appear: 0.0, disappear: 0.0032230382009378433}
  (have_image phenomenon4 thermograph0): {appear: 0.012166216225345897, disappear: 0.019355794209602893}
  (have_image phenomenon6 image1): {appear: 0.007141257911130299, disappear: 0.0}
  (have_image phenomenon6 spectrograph2): {appear: 0.0, disappear: 0.0}
  (have_image phenomenon6 thermograph0): {appear: 0.0015517308760690806, disappear: 0.005579657743242469}
  (have_image star0 image1): {appear: 0.0017424846944320616, disappear: 0.021246078521437565}
  (have_image star0 spectrograph2): {appear: 0.0009070453043478771, disappear: 0.009540955195768752}
  (have_image star0 thermograph0): {appear: 0.052236409393214354, disappear: 0.11122058405013824}
  (have_image star5 image1): {appear: 0.00238439897235662, disappear: 0.003971076802212786}
  (have_image star5 spectrograph2): {appear: 0.0020741849402632403, disappear: 0.014339363185613041}
  (have_image star5 thermograph0): {appear: 0.003853963778951255, disappear: 0.0015979511404726463}
  (on_board instrument0 satellite0): {appear: 0.0, disappear: 0.0}
  (pointing satellite0 groundstation1): {appear: 0.003528043135075128, disappear: 0.0008343863271725655}
  (pointing satellite0 groundstation2): {appear: 0.014627685015454561, disappear: 0.07131705608059824}
  (pointing satellite0 phenomenon3): {appear: 0.005792150878134412, disappear: 0.009892218252662902}
  (pointing satellite0 phenomenon4): {appear: 0.0018277170693693123, disappear: 0.0011669259052590926}
  (pointing satellite0 phenomenon6): {appear: 0.007521009323972655, disappear: 0.014822828954258545}
  (pointing satellite0 star0): {appear: 0.0023663995847304302, disappear: 0.00814679058061617}
  (pointing satellite0 star5): {appear: 0.00037644086576125844, disappear: 0.007035679992568528}
  (power_avail satellite0): {appear: 0.004844124687355676, disappear: 0.002917758557161116}
  (power_on instrument0): {appear: 0.0, disappear: 0.006911537533171872}
  (supports instrument0 image1): {appear: 0.0, disappear: 0.0}
  (supports instrument0 spectrograph2): {appear: 0.0, disappear: 0.0}
  (supports instrument0 thermograph0): {appear: 0.0, disappear: 0.0}
actions:
  (calibrate satellite0 instrument0 groundstation2):
    success: 0.876477029854974
    effects: {(calibrated instrument0): 0.990395882296895}
  (switch_off instrument0 satellite0):
    success: 0.8868755586800176
    effects: {(power_on instrument0): 0.96302939533906, (power_avail satellite0): 0.8922210445946003}
  (switch_on instrument0 satellite0):
    success: 0.9842979841349813
    effects: {(calibrated instrument0): 0.9579085621431573, (power_avail satellite0): 0.9866570626480123,
      (power_on instrument0): 0.9444991963979297}
  (take_image satellite0 groundstation1 instrument0 thermograph0):
    success: 0.9746641326240424
    effects: {(have_image groundstation1 thermograph0): 0.9889594351021911}
  (take_image satellite0 groundstation2 instrument0 thermograph0):
    success: 0.886325673883653
    effects: {(have_image groundstation2 thermograph0): 0.9605664016066272}
  (take_image satellite0 phenomenon3 instrument0 thermograph0):
    success: 0.9314848788569661
    effects: {(have_image phenomenon3 thermograph0): 0.9853557640395071}
  (take_image satellite0 phenomenon4 instrument0 thermograph0):
    success: 0.9517758659350889
    effects: {(have_image phenomenon4 thermograph0): 0.9779844479604272}
  (take_image satellite0 phenomenon6 instrument0 thermograph0):
    success: 0.9749896458268288
    effects: {(have_image phenomenon6 thermograph0): 0.7880690188582978}
  (take_image satellite0 star0 instrument0 thermograph0):
    success: 0.993617684811671
    effects: {(have_image star0 thermograph0): 0.9921959715676248}
  (take_image satellite0 star5 instrument0 thermograph0):
    success: 0.952308342751773
    effects: {(have_image star5 thermograph0): 0.9971362346008594}
  (turn_to satellite0 groundstation1 groundstation2):
    success: 0.9441269998704527
    effects: {(pointing satellite0 groundstation2): 0.9825630929197502, (pointing satellite0 groundstation1): 0.8631070426470767}
  (turn_to satellite0 groundstation1 phenomenon3):
    success: 0.818051875879824
    effects: {(pointing satellite0 phenomenon3): 0.9839477801163334, (pointing satellite0 groundstation1): 0.9791807813315764}
  (turn_to satellite0 groundstation1 phenomenon4):
    success: 0.9539807831978686
    effects: {(pointing satellite0 phenomenon4): 0.9945274671390593, (pointing satellite0 groundstation1): 0.9946006909980045}
  (turn_to satellite0 groundstation1 phenomenon6):
    success: 0.9661185447979027
    effects: {(pointing satellite0 phenomenon6): 0.9032115454104288, (pointing satellite0 groundstation1): 0.9345842415120408}
  (turn_to satellite0 groundstation1 star0):
    success: 0.9401481762773236
    effects: {(pointing satellite0 star0): 0.9941835490568192, (pointing satellite0 groundstation1): 0.9459406832124551}
  (turn_to satellite0 groundstation1 star5):
    success: 0.9638347070447749
    effects: {(pointing satellite0 star5): 0.8932022920586329, (pointing satellite0 groundstation1): 0.9803064227503521}
  (turn_to satellite0 groundstation2 groundstation1):
    success: 0.9733163108655022
    effects: {(pointing satellite0 groundstation1): 0.9770965904611746, (pointing satellite0 groundstation2): 0.9817651852760024}
  (turn_to satellite0 groundstation2 phenomenon3):
    success: 0.8937002157425635
    effects: {(pointing satellite0 phenomenon3): 0.8900439221829068, (pointing satellite0 groundstation2): 0.9737950340104422}
  (turn_to satellite0 groundstation2 phenomenon4):
    success: 0.8827328643964247
    effects: {(pointing satellite0 phenomenon4): 0.9826163034366004, (pointing satellite0 groundstation2): 0.9973172244208147}
  (turn_to satellite0 groundstation2 phenomenon6):
    success: 0.9887007949795515
    effects: {(pointing satellite0 phenomenon6): 0.9664724518053803, (pointing satellite0 groundstation2): 0.9730273364950881}
  (turn_to satellite0 groundstation2 star0):
    success: 0.9622847696033506
    effects: {(pointing satellite0 star0): 0.9898387881039854, (pointing satellite0 groundstation2): 0.9838035218898459}
  (turn_to satellite0 groundstation2 star5):
    success: 0.9600699182132042
    effects: {(pointing satellite0 star5): 0.9994470975507043, (pointing satellite0 groundstation2): 0.9996356445058772}
  (turn_to satellite0 phenomenon3 groundstation1):
    success: 0.981357423983693
    effects: {(pointing satellite0 groundstation1): 0.9960049188188917, (pointing satellite0 phenomenon3): 0.9943812472001}
  (turn_to satellite0 phenomenon3 groundstation2):
    success: 0.8936577496731833
    effects: {(pointing satellite0 groundstation2): 0.7712637481781442, (pointing satellite0 phenomenon3): 0.9902161931701937}
  (turn_to satellite0 phenomenon3 phenomenon4):
    success: 0.9920730235588985
    effects: {(pointing satellite0 phenomenon4): 0.9636880335058224, (pointing satellite0 phenomenon3): 0.9898558186173585}
  (turn_to satellite0 phenomenon3 phenomenon6):
    success: 0.8655741862441206
    effects: {(pointing satellite0 phenomenon6): 0.9717557835564717, (pointing satellite0 phenomenon3): 0.9932035632839636}
  (turn_to satellite0 phenomenon3 star0):
    success: 0.9679239805295456
    effects: {(pointing satellite0 star0): 0.9456527194740773, (pointing satellite0 phenomenon3): 0.947663451799045}
  (turn_to satellite0 phenomenon3 star5):
    success: 0.9908718991641525
    effects: {(pointing satellite0 star5): 0.9779583799550591, (pointing satellite0 phenomenon3): 0.9673366954072523}
  (turn_to satellite0 phenomenon4 groundstation1):
    success: 0.9492526442540196
    effects: {(pointing satellite0 groundstation1): 0.9929214628036889, (pointing satellite0 phenomenon4): 0.9887844777546556}
  (turn_to satellite0 phenomenon4 groundstation2):
    success: 0.9972357227262363
    effects: {(pointing satellite0 groundstation2): 0.967650296947971, (pointing satellite0 phenomenon4): 0.9055818621533506}
  (turn_to satellite0 phenomenon4 phenomenon3):
    success: 0.9800162994901529
    effects: {(pointing satellite0 phenomenon3): 0.909903652113696, (pointing satellite0 phenomenon4): 0.9924850335848946}
  (turn_to satellite0 phenomenon4 phenomenon6):
    success: 0.9259589960095287
    effects: {(pointing satellite0 phenomenon6): 0.8488894954692169, (pointing satellite0 phenomenon4): 0.9847038927423925}
  (turn_to satellite0 phenomenon4 star0):
    success: 0.9798356300123661
    effects: {(pointing satellite0 star0): 0.991744937072865, (pointing satellite0 phenomenon4): 0.9543754963122999}
  (turn_to satellite0 phenomenon4 star5):
    success: 0.9702438864652615
    effects: {(pointing satellite0 star5): 0.977667512954308, (pointing satellite0 phenomenon4): 0.9037452998341173}
  (turn_to satellite0 phenomenon6 groundstation1):
    success: 0.9907048746088192
    effects: {(pointing satellite0 groundstation1): 0.9678637976692668, (pointing satellite0 phenomenon6): 0.9264224340772585}
  (turn_to satellite0 phenomenon6 groundstation2):
    success: 0.9819552161140367
    effects: {(pointing satellite0 groundstation2): 0.9875734620573888, (pointing satellite0 phenomenon6): 0.9803300633531008}
  (turn_to satellite0 phenomenon6 phenomenon3):
    success: 0.6445116575991658
    effects: {(pointing satellite0 phenomenon3): 0.989856306966594, (pointing satellite0 phenomenon6): 0.9516426756042625}
  (turn_to satellite0 phenomenon6 phenomenon4):
    success: 0.9699606635091436
    effects: {(pointing satellite0 phenomenon4): 0.9853195969624494, (pointing satellite0 phenomenon6): 0.9882031031161252}
  (turn_to satellite0 phenomenon6 star0):
    success: 0.9814927304806935
    effects: {(pointing satellite0 star0): 0.9410958920570975, (pointing satellite0 phenomenon6): 0.9094327573263904}
  (turn_to satellite0 phenomenon6 star5):
    success: 0.9358971388173911
    effects: {(pointing satellite0 star5): 0.9891709458527312, (pointing satellite0 phenomenon6): 0.8298022816455145}
  (turn_to satellite0 star0 groundstation1):
    success: 0.8544582117857112
    effects: {(pointing satellite0 groundstation1): 0.9874943449829076, (pointing satellite0 star0): 0.9037255067750068}
  (turn_to satellite0 star0 groundstation2):
    success: 0.9935009165148153
    effects: {(pointing satellite0 groundstation2): 0.9367733444788066, (pointing satellite0 star0): 0.829538576988108}
  (turn_to satellite0 star0 phenomenon3):
    success: 0.9734364244336118
    effects: {(pointing satellite0 phenomenon3): 0.8619354388471658, (pointing satellite0 star0): 0.9928538397675974}
  (turn_to satellite0 star0 phenomenon4):
    success: 0.7663550578202273
    effects: {(pointing satellite0 phenomenon4): 0.9823873463076059, (pointing satellite0 star0): 0.994657596352341}
  (turn_to satellite0 star0 phenomenon6):
    success: 0.9823573761214275
    effects: {(pointing satellite0 phenomenon6): 0.9864527440984674, (pointing satellite0 star0): 0.9933083282519596}
  (turn_to satellite0 star0 star5):
    success: 0.8994290349405384
    effects: {(pointing satellite0 star5): 0.9346651602168119, (pointing satellite0 star0): 0.88756514797066}
  (turn_to satellite0 star5 groundstation1):
    success: 0.975530873882105
    effects: {(pointing satellite0 groundstation1): 0.9865080010088412, (pointing satellite0 star5): 0.9383445705355337}
  (turn_to satellite0 star5 groundstation2):
    success: 0.9777018897042001
    effects: {(pointing satellite0 groundstation2): 0.9717475762573496, (pointing satellite0 star5): 0.9775604505961503}
  (turn_to satellite0 star5 phenomenon3):
    success: 0.9047600555153955
    effects: {(pointing satellite0 phenomenon3): 0.9656711265288259, (pointing satellite0 star5): 0.9238252006075794}
  (turn_to satellite0 star5 phenomenon4):
    success: 0.9255655916362103
    effects: {(pointing satellite0 phenomenon4): 0.9989914817302624, (pointing satellite0 star5): 0.9862254212766954}
  (turn_to satellite0 star5 phenomenon6):
    success: 0.9667939605588407
    effects: {(pointing satellite0 phenomenon6): 0.9657187100309866, (pointing satellite0 star5): 0.9889976487083575}
  (turn_to satellite0 star5 star0):
    success: 0.9575545727463215
    effects: {(pointing satellite0 star0): 0.9884063949735991, (pointing satellite0 star5): 0.9084575953931208}
