# believed model of ipc/satellite/p01, σ = 1, draw 1, seed 0
facts:
  (calibrated instrument0): {appear: 0.007230854919830593, disappear: 0.037406543987429285}
  (calibration_target instrument0 groundstation1): {appear: 0.0, disappear: 0.0}
  (calibration_target instrument0 groundstation2): {appear: 0.0, disappear: 0.0}
  (calibration_target instrument0 phenomenon3): {appear: 0.0, disappear: 0.0}
  (calibration_target instrument0 phenomenon4): {appear: 0.0, disappear: 0.0}
  (calibration_target instrument0 phenomenon6): {appear: 0.0, disappear: 0.0}
  (calibration_target instrument0 star0): {appear: 0.0, disappear: 0.0}
  (calibration_target instrument0 star5): {appear: 0.0, disappear: 0.0}
  (have_image groundstation1 image1): {appear: 0.0029329466017887044, disappear: 0.08201675334698579}
  (have_image groundstation1 spectrograph2): {appear: 0.002651262846493486, disappear: 0.012241020650398846}
  (have_image groundstation1 thermograph0): {appear: 0.002707369556451991, disappear: 0.027420882169866767}
  (have_image groundstation2 image1): {appear: 0.006101273477858604, disappear: 0.0036662533152027658}
  (have_image groundstation2 spectrograph2): {appear: 0.0013575609863418945, disappear: 0.007201497971739037}
  (have_image groundstation2 thermograph0): {appear: 0.001205689851077023, disappear: 0.002767143944386937}
  (have_image phenomenon3 image1): {appear: 0.0017991237549815045, disappear: 0.001703876625616522}
  (have_image phenomenon3 spectrograph2): {appear: 0.0, disappear: 0.007021908312431549}
  (have_image phenomenon3 thermograph0): {appear: 0.013899818621320184, disappear: 0.062277886261534104}
  (have_image phenomenon4 image1): {appear: 0.0019888490489395915, disappear: 0.018384083400926628}
  (have_image phenomenon4 spectrograph2): {appear: 0.0, disappear: 0.010926895124033274}
  (have_image phenomenon4 thermograph0): {appear: 0.0017488677576690706, disappear: 0.0007707811585754198}
  (have_image phenomenon6 image1): {appear: 0.0005592617145421822, disappear: 0.0}
  (have_image phenomenon6 spectrograph2): {appear: 0.0, disappear: 0.0}
  (have_image phenomenon6 thermograph0): {appear: 0.001610738424949203, disappear: 0.0007316700089205794}
  (have_image star0 image1): {appear: 0.0040073452224768675, disappear: 0.011760391857413151}
  (have_image star0 spectrograph2): {appear: 0.0027984386771619744, disappear: 0.006187293558309632}
  (have_image star0 thermograph0): {appear: 0.005006851420546746, disappear: 0.0041030170248747165}
  (have_image star5 image1): {appear: 0.0108266067073068, disappear: 0.0025769634709497348}
  (have_image star5 spectrograph2): {appear: 0.00680713770296562, disappear: 0.022307985143398934}
  (have_image star5 thermograph0): {appear: 0.006918606025625657, disappear: 0.005573105146130854}
  (on_board instrument0 satellite0): {appear: 0.0, disappear: 0.0}
  (pointing satellite0 groundstation1): {appear: 0.052516295095884284, disappear: 0.00023477061535008233}
  (pointing satellite0 groundstation2): {appear: 0.008024166100031475, disappear: 0.01856994479998316}
  (pointing satellite0 phenomenon3): {appear: 0.004173388702456441, disappear: 0.0022055742248523937}
  (pointing satellite0 phenomenon4): {appear: 0.026434165384255384, disappear: 0.005214310508873804}
  (pointing satellite0 phenomenon6): {appear: 0.010564200603318788, disappear: 0.09065710208707434}
  (pointing satellite0 star0): {appear: 0.028421262406767022, disappear: 0.013834835741999387}
  (pointing satellite0 star5): {appear: 0.003544717021102653, disappear: 0.007897717029137894}
  (power_avail satellite0): {appear: 0.002342158546589967, disappear: 0.06615012824240034}
  (power_on instrument0): {appear: 0.0, disappear: 0.008501572718975574}
  (supports instrument0 image1): {appear: 0.0, disappear: 0.0}
  (supports instrument0 spectrograph2): {appear: 0.0, disappear: 0.0}
  (supports instrument0 thermograph0): {appear: 0.0, disappear: 0.0}
actions:
  (calibrate satellite0 instrument0 groundstation2):
    success: 0.96499406921874
    effects: {(calibrated instrument0): 0.9774614654088005}
  (switch_off instrument0 satellite0):
    success: 0.961825853532926
    effects: {(power_on instrument0): 0.9660285314604886, (power_avail satellite0): 0.9218112160740759}
  (switch_on instrument0 satellite0):
    success: 0.9803889729386359
    effects: {(calibrated instrument0): 0.9243708242839782, (power_avail satellite0): 0.9645721771552467,
      (power_on instrument0): 0.9740449546355}
  (take_image satellite0 groundstation1 instrument0 thermograph0):
    success: 0.9205628679972068
    effects: {(have_image groundstation1 thermograph0): 0.989029398366708}
  (take_image satellite0 groundstation2 instrument0 thermograph0):
    success: 0.9096943594298373
    effects: {(have_image groundstation2 thermograph0): 0.9956685613276203}
  (take_image satellite0 phenomenon3 instrument0 thermograph0):
    success: 0.9777754526689125
    effects: {(have_image phenomenon3 thermograph0): 0.9966611469624223}
  (take_image satellite0 phenomenon4 instrument0 thermograph0):
    success: 0.7655759623945332
    effects: {(have_image phenomenon4 thermograph0): 0.980402878042349}
  (take_image satellite0 phenomenon6 instrument0 thermograph0):
    success: 0.9476953688208445
    effects: {(have_image phenomenon6 thermograph0): 0.9915890755573914}
  (take_image satellite0 star0 instrument0 thermograph0):
    success: 0.980341235751806
    effects: {(have_image star0 thermograph0): 0.9763143241148541}
  (take_image satellite0 star5 instrument0 thermograph0):
    success: 0.725213615673046
    effects: {(have_image star5 thermograph0): 0.9982722535419932}
  (turn_to satellite0 groundstation1 groundstation2):
    success: 0.962344046515098
    effects: {(pointing satellite0 groundstation2): 0.9275619223846224, (pointing satellite0 groundstation1): 0.9457195761606043}
  (turn_to satellite0 groundstation1 phenomenon3):
    success: 0.9924762553701755
    effects: {(pointing satellite0 phenomenon3): 0.991844653956474, (pointing satellite0 groundstation1): 0.9922416389522927}
  (turn_to satellite0 groundstation1 phenomenon4):
    success: 0.9232078347582311
    effects: {(pointing satellite0 phenomenon4): 0.9976668193728595, (pointing satellite0 groundstation1): 0.9870960354971918}
  (turn_to satellite0 groundstation1 phenomenon6):
    success: 0.9804127861700901
    effects: {(pointing satellite0 phenomenon6): 0.9454690870127611, (pointing satellite0 groundstation1): 0.8073283712587658}
  (turn_to satellite0 groundstation1 star0):
    success: 0.9463602975213908
    effects: {(pointing satellite0 star0): 0.9857876521840068, (pointing satellite0 groundstation1): 0.9927088528438431}
  (turn_to satellite0 groundstation1 star5):
    success: 0.9653074963215923
    effects: {(pointing satellite0 star5): 0.9686276322257235, (pointing satellite0 groundstation1): 0.9466633994219602}
  (turn_to satellite0 groundstation2 groundstation1):
    success: 0.9168509596894442
    effects: {(pointing satellite0 groundstation1): 0.9980945955709719, (pointing satellite0 groundstation2): 0.9974918940636102}
  (turn_to satellite0 groundstation2 phenomenon3):
    success: 0.9726048971476469
    effects: {(pointing satellite0 phenomenon3): 0.9075435853856297, (pointing satellite0 groundstation2): 0.7807984958890983}
  (turn_to satellite0 groundstation2 phenomenon4):
    success: 0.9211114240838479
    effects: {(pointing satellite0 phenomenon4): 0.9897445120145487, (pointing satellite0 groundstation2): 0.9799882936915979}
  (turn_to satellite0 groundstation2 phenomenon6):
    success: 0.990166639097835
    effects: {(pointing satellite0 phenomenon6): 0.9893259804870427, (pointing satellite0 groundstation2): 0.9919157115235729}
  (turn_to satellite0 groundstation2 star0):
    success: 0.9823853616113605
    effects: {(pointing satellite0 star0): 0.9963078686856832, (pointing satellite0 groundstation2): 0.9873817345241859}
  (turn_to satellite0 groundstation2 star5):
    success: 0.839893726199584
    effects: {(pointing satellite0 star5): 0.99736656112137, (pointing satellite0 groundstation2): 0.9986737792315183}
  (turn_to satellite0 phenomenon3 groundstation1):
    success: 0.9867958931298468
    effects: {(pointing satellite0 groundstation1): 0.9996037632534256, (pointing satellite0 phenomenon3): 0.9971845152798815}
  (turn_to satellite0 phenomenon3 groundstation2):
    success: 0.959656153064026
    effects: {(pointing satellite0 groundstation2): 0.9687746441407468, (pointing satellite0 phenomenon3): 0.9884953359334454}
  (turn_to satellite0 phenomenon3 phenomenon4):
    success: 0.9532022129536389
    effects: {(pointing satellite0 phenomenon4): 0.9861983716677462, (pointing satellite0 phenomenon3): 0.9253299060139732}
  (turn_to satellite0 phenomenon3 phenomenon6):
    success: 0.916342542320206
    effects: {(pointing satellite0 phenomenon6): 0.9778039738465371, (pointing satellite0 phenomenon3): 0.9915994729135025}
  (turn_to satellite0 phenomenon3 star0):
    success: 0.9139215230202004
    effects: {(pointing satellite0 star0): 0.9814658465267656, (pointing satellite0 phenomenon3): 0.9822425320713591}
  (turn_to satellite0 phenomenon3 star5):
    success: 0.9907789134193629
    effects: {(pointing satellite0 star5): 0.9757616527868679, (pointing satellite0 phenomenon3): 0.99853093275188}
  (turn_to satellite0 phenomenon4 groundstation1):
    success: 0.9946401538589956
    effects: {(pointing satellite0 groundstation1): 0.9961168170165532, (pointing satellite0 phenomenon4): 0.9924641619746813}
  (turn_to satellite0 phenomenon4 groundstation2):
    success: 0.9924547394973364
    effects: {(pointing satellite0 groundstation2): 0.9881077534553911, (pointing satellite0 phenomenon4): 0.9776302514543473}
  (turn_to satellite0 phenomenon4 phenomenon3):
    success: 0.958703725624259
    effects: {(pointing satellite0 phenomenon3): 0.9751755781173365, (pointing satellite0 phenomenon4): 0.963837387927002}
  (turn_to satellite0 phenomenon4 phenomenon6):
    success: 0.7804895518475373
    effects: {(pointing satellite0 phenomenon6): 0.9648549046868301, (pointing satellite0 phenomenon4): 0.9816481181215732}
  (turn_to satellite0 phenomenon4 star0):
    success: 0.9821857564718929
    effects: {(pointing satellite0 star0): 0.9251810551780083, (pointing satellite0 phenomenon4): 0.9830435727758788}
  (turn_to satellite0 phenomenon4 star5):
    success: 0.9571885732351014
    effects: {(pointing satellite0 star5): 0.9922971880762812, (pointing satellite0 phenomenon4): 0.9780573051011273}
  (turn_to satellite0 phenomenon6 groundstation1):
    success: 0.911126497213007
    effects: {(pointing satellite0 groundstation1): 0.9136271192560156, (pointing satellite0 phenomenon6): 0.9508728231035176}
  (turn_to satellite0 phenomenon6 groundstation2):
    success: 0.9795954712564614
    effects: {(pointing satellite0 groundstation2): 0.9610415892083469, (pointing satellite0 phenomenon6): 0.9967727025620431}
  (turn_to satellite0 phenomenon6 phenomenon3):
    success: 0.979154635370306
    effects: {(pointing satellite0 phenomenon3): 0.9597538115447363, (pointing satellite0 phenomenon6): 0.9847570620661202}
  (turn_to satellite0 phenomenon6 phenomenon4):
    success: 0.9781583575692047
    effects: {(pointing satellite0 phenomenon4): 0.9533715512226212, (pointing satellite0 phenomenon6): 0.9981601893378826}
  (turn_to satellite0 phenomenon6 star0):
    success: 0.5838936681357975
    effects: {(pointing satellite0 star0): 0.9779526356863879, (pointing satellite0 phenomenon6): 0.9589477485185085}
  (turn_to satellite0 phenomenon6 star5):
    success: 0.8263779940428797
    effects: {(pointing satellite0 star5): 0.9497320234229679, (pointing satellite0 phenomenon6): 0.9735755017712235}
  (turn_to satellite0 star0 groundstation1):
    success: 0.9562203840473497
    effects: {(pointing satellite0 groundstation1): 0.9895489448421976, (pointing satellite0 star0): 0.9941354564990422}
  (turn_to satellite0 star0 groundstation2):
    success: 0.9933961995452824
    effects: {(pointing satellite0 groundstation2): 0.950110434606219, (pointing satellite0 star0): 0.9585746567415472}
  (turn_to satellite0 star0 phenomenon3):
    success: 0.9775152523903716
    effects: {(pointing satellite0 phenomenon3): 0.9746698760552887, (pointing satellite0 star0): 0.9763790836149538}
  (turn_to satellite0 star0 phenomenon4):
    success: 0.675676769811235
    effects: {(pointing satellite0 phenomenon4): 0.9910121361872983, (pointing satellite0 star0): 0.9981112406793962}
  (turn_to satellite0 star0 phenomenon6):
    success: 0.9929819552017572
    effects: {(pointing satellite0 phenomenon6): 0.9063940897896359, (pointing satellite0 star0): 0.9876338020267675}
  (turn_to satellite0 star0 star5):
    success: 0.853371772273765
    effects: {(pointing satellite0 star5): 0.9342030430518284, (pointing satellite0 star0): 0.9319468038334328}
  (turn_to satellite0 star5 groundstation1):
    success: 0.8920258129709572
    effects: {(pointing satellite0 groundstation1): 0.8661181595992499, (pointing satellite0 star5): 0.9974665538756582}
  (turn_to satellite0 star5 groundstation2):
    success: 0.9614412397861795
    effects: {(pointing satellite0 groundstation2): 0.7774502382628714, (pointing satellite0 star5): 0.9117134420560066}
  (turn_to satellite0 star5 phenomenon3):
    success: 0.9520731940870715
    effects: {(pointing satellite0 phenomenon3): 0.9728388252009333, (pointing satellite0 star5): 0.9906403369676356}
  (turn_to satellite0 star5 phenomenon4):
    success: 0.8375046661162572
    effects: {(pointing satellite0 phenomenon4): 0.9971678091377076, (pointing satellite0 star5): 0.9972527955019576}
  (turn_to satellite0 star5 phenomenon6):
    success: 0.9595014870960136
    effects: {(pointing satellite0 phenomenon6): 0.9579063202619595, (pointing satellite0 star5): 0.9929708245369607}
  (turn_to satellite0 star5 star0):
    success: 0.9569588429826342
    effects: {(pointing satellite0 star0): 0.9518534507173275, (pointing satellite0 star5): 0.9302652292906757}
