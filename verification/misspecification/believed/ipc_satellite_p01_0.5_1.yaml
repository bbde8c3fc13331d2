# believed model of ipc/satellite/p01, σ = 0.5, draw 1, seed 0
facts:
  (calibrated instrument0): {appear: 0.0016935421627067946, disappear: 0.013541924432459987}
  (calibration_target instrument0 groundstation1): {appear: 0.0, disappear: 0.0}
  (calibration_target instrument0 groundstation2): {appear: 0.0, disappear: 0.0}
  (calibration_target instrument0 phenomenon3): {appear: 0.0, disappear: 0.0}
  (calibration_target instrument0 phenomenon4): {appear: 0.0, disappear: 0.0}
  (calibration_target instrument0 phenomenon6): {appear: 0.0, disappear: 0.0}
  (calibration_target instrument0 star0): {appear: 0.0, disappear: 0.0}
  (calibration_target instrument0 star5): {appear: 0.0, disappear: 0.0}
  (have_image groundstation1 image1): {appear: 0.0021865156351866277, disappear: 0.020298914062605148}
  (have_image groundstation1 spectrograph2): {appear: 0.006076463923377508, disappear: 0.027770243804492546}
  (have_image groundstation1 thermograph0): {appear: 0.005656414145459727, disappear: 0.005555181886276501}
  (have_image groundstation2 image1): {appear: 0.02390491046526412, disappear: 0.0009148530547383759}
  (have_image groundstation2 spectrograph2): {appear: 0.002797344798571904, disappear: 0.018982704579007997}
  (have_image groundstation2 thermograph0): {appear: 0.00144731578546926, disappear: 0.0006713817182789341}
  (have_image phenomenon3 image1): {appear: 0.008170844902713352, disappear: 0.002983842005763305}
  (have_image phenomenon3 spectrograph2): {appear: 0.0, disappear: 0.0017418011158140375}
  (have_image phenomenon3 thermograph0): {appear: 0.005230579075872969, disappear: 0.01620528721834778}
  (have_image phenomenon4 image1): {appear: 0.0008808943762152058, disappear: 0.005220585901838741}
  (have_image phenomenon4 spectrograph2): {appear: 0.0, disappear: 0.009974432199253529}
  (have_image phenomenon4 thermograph0): {appear: 0.007818578574427769, disappear: 0.0017855007319786253}
  (have_image phenomenon6 image1): {appear: 0.004139085843941144, disappear: 0.0}
  (have_image phenomenon6 spectrograph2): {appear: 0.0, disappear: 0.0}
  (have_image phenomenon6 thermograph0): {appear: 0.005827995751571685, disappear: 0.0020730431789573026}
  (have_image star0 image1): {appear: 0.006857034248190839, disappear: 0.031790969292820694}
  (have_image star0 spectrograph2): {appear: 0.0020257727391001573, disappear: 0.007205193939102433}
  (have_image star0 thermograph0): {appear: 0.003194453687968771, disappear: 0.013785752460900857}
  (have_image star5 image1): {appear: 0.0020667229275970153, disappear: 0.002060452410857758}
  (have_image star5 spectrograph2): {appear: 0.0015473185380788864, disappear: 0.038068493063990946}
  (have_image star5 thermograph0): {appear: 0.00585245032401646, disappear: 0.00641528292037317}
  (on_board instrument0 satellite0): {appear: 0.0, disappear: 0.0}
  (pointing satellite0 groundstation1): {appear: 0.0028314430598598223, disappear: 0.004932458506539708}
  (pointing satellite0 groundstation2): {appear: 0.004361125187492101, disappear: 0.012644199642513043}
  (pointing satellite0 phenomenon3): {appear: 0.0031741849740527925, disappear: 0.0032731465050686494}
  (pointing satellite0 phenomenon4): {appear: 0.00575483121174753, disappear: 0.012331847844173679}
  (pointing satellite0 phenomenon6): {appear: 0.0028271666594449673, disappear: 0.031685688983357684}
  (pointing satellite0 star0): {appear: 0.004761460631035831, disappear: 0.008364112980300152}
  (pointing satellite0 star5): {appear: 0.0006046630035804744, disappear: 0.0033430379559929906}
  (power_avail satellite0): {appear: 0.008402544092529787, disappear: 0.011785519394303334}
  (power_on instrument0): {appear: 0.0, disappear: 0.00684720078685043}
  (supports instrument0 image1): {appear: 0.0, disappear: 0.0}
  (supports instrument0 spectrograph2): {appear: 0.0, disappear: 0.0}
  (supports instrument0 thermograph0): {appear: 0.0, disappear: 0.0}
actions:
  (calibrate satellite0 instrument0 groundstation2):
    success: 0.9793663688450968
    effects: {(calibrated instrument0): 0.9897340460205017}
  (switch_off instrument0 satellite0):
    success: 0.9005045323332934
    effects: {(power_on instrument0): 0.9820685238513118, (power_avail satellite0): 0.9716035093573971}
  (switch_on instrument0 satellite0):
    success: 0.9493893533669291
    effects: {(calibrated instrument0): 0.9713078522098031, (power_avail satellite0): 0.9693066999640029,
      (power_on instrument0): 0.9503645120208131}
  (take_image satellite0 groundstation1 instrument0 thermograph0):
    success: 0.9860144541418593
    effects: {(have_image groundstation1 thermograph0): 0.9815408550714833}
  (take_image satellite0 groundstation2 instrument0 thermograph0):
    success: 0.9124278742600739
    effects: {(have_image groundstation2 thermograph0): 0.9724526446730948}
  (take_image satellite0 phenomenon3 instrument0 thermograph0):
    success: 0.9792905070763321
    effects: {(have_image phenomenon3 thermograph0): 0.9959286863038266}
  (take_image satellite0 phenomenon4 instrument0 thermograph0):
    success: 0.8736596254478242
    effects: {(have_image phenomenon4 thermograph0): 0.976409530401988}
  (take_image satellite0 phenomenon6 instrument0 thermograph0):
    success: 0.8612996996425899
    effects: {(have_image phenomenon6 thermograph0): 0.9933356637587633}
  (take_image satellite0 star0 instrument0 thermograph0):
    success: 0.9831515015950472
    effects: {(have_image star0 thermograph0): 0.9925282902993222}
  (take_image satellite0 star5 instrument0 thermograph0):
    success: 0.9745172681555774
    effects: {(have_image star5 thermograph0): 0.998745294096884}
  (turn_to satellite0 groundstation1 groundstation2):
    success: 0.959404138573329
    effects: {(pointing satellite0 groundstation2): 0.9105987365463369, (pointing satellite0 groundstation1): 0.9555533080138888}
  (turn_to satellite0 groundstation1 phenomenon3):
    success: 0.8554748748251025
    effects: {(pointing satellite0 phenomenon3): 0.9581847943899773, (pointing satellite0 groundstation1): 0.9847474583156008}
  (turn_to satellite0 groundstation1 phenomenon4):
    success: 0.864019053380254
    effects: {(pointing satellite0 phenomenon4): 0.9966649863835283, (pointing satellite0 groundstation1): 0.9934468711026322}
  (turn_to satellite0 groundstation1 phenomenon6):
    success: 0.9408177386631693
    effects: {(pointing satellite0 phenomenon6): 0.9349397959088797, (pointing satellite0 groundstation1): 0.9841168579298553}
  (turn_to satellite0 groundstation1 star0):
    success: 0.883544460209369
    effects: {(pointing satellite0 star0): 0.9922170145879141, (pointing satellite0 groundstation1): 0.993175563911048}
  (turn_to satellite0 groundstation1 star5):
    success: 0.9590623489816498
    effects: {(pointing satellite0 star5): 0.9010726962318233, (pointing satellite0 groundstation1): 0.9630399429948974}
  (turn_to satellite0 groundstation2 groundstation1):
    success: 0.9196949387230633
    effects: {(pointing satellite0 groundstation1): 0.9968907076016247, (pointing satellite0 groundstation2): 0.9959365927694104}
  (turn_to satellite0 groundstation2 phenomenon3):
    success: 0.9381257447931026
    effects: {(pointing satellite0 phenomenon3): 0.926804561570223, (pointing satellite0 groundstation2): 0.9678900266101806}
  (turn_to satellite0 groundstation2 phenomenon4):
    success: 0.9776351818818475
    effects: {(pointing satellite0 phenomenon4): 0.994432255949223, (pointing satellite0 groundstation2): 0.9954186307986035}
  (turn_to satellite0 groundstation2 phenomenon6):
    success: 0.9768951167689581
    effects: {(pointing satellite0 phenomenon6): 0.9448388193783427, (pointing satellite0 groundstation2): 0.9761211745270185}
  (turn_to satellite0 groundstation2 star0):
    success: 0.9207009558418926
    effects: {(pointing satellite0 star0): 0.9913793503066465, (pointing satellite0 groundstation2): 0.9674365211111081}
  (turn_to satellite0 groundstation2 star5):
    success: 0.969642985618141
    effects: {(pointing satellite0 star5): 0.9987679044137073, (pointing satellite0 groundstation2): 0.9994084053692597}
  (turn_to satellite0 phenomenon3 groundstation1):
    success: 0.9610713090489593
    effects: {(pointing satellite0 groundstation1): 0.9946975687973723, (pointing satellite0 phenomenon3): 0.9910609673199189}
  (turn_to satellite0 phenomenon3 groundstation2):
    success: 0.9257425620104514
    effects: {(pointing satellite0 groundstation2): 0.9853453740377345, (pointing satellite0 phenomenon3): 0.9706023002489376}
  (turn_to satellite0 phenomenon3 phenomenon4):
    success: 0.9715075805277551
    effects: {(pointing satellite0 phenomenon4): 0.9261364906015459, (pointing satellite0 phenomenon3): 0.9406796882823382}
  (turn_to satellite0 phenomenon3 phenomenon6):
    success: 0.9728733409618479
    effects: {(pointing satellite0 phenomenon6): 0.950543782729724, (pointing satellite0 phenomenon3): 0.9679603881822241}
  (turn_to satellite0 phenomenon3 star0):
    success: 0.9472141274729299
    effects: {(pointing satellite0 star0): 0.9607539576512631, (pointing satellite0 phenomenon3): 0.9857185053151718}
  (turn_to satellite0 phenomenon3 star5):
    success: 0.9641147335673508
    effects: {(pointing satellite0 star5): 0.9911481736887193, (pointing satellite0 phenomenon3): 0.9959276082825176}
  (turn_to satellite0 phenomenon4 groundstation1):
    success: 0.97092733996006
    effects: {(pointing satellite0 groundstation1): 0.9785417959872185, (pointing satellite0 phenomenon4): 0.9690546871973391}
  (turn_to satellite0 phenomenon4 groundstation2):
    success: 0.9826285299842519
    effects: {(pointing satellite0 groundstation2): 0.9784831339096457, (pointing satellite0 phenomenon4): 0.9676632959279601}
  (turn_to satellite0 phenomenon4 phenomenon3):
    success: 0.889074047810288
    effects: {(pointing satellite0 phenomenon3): 0.9083636881456878, (pointing satellite0 phenomenon4): 0.9757037828060816}
  (turn_to satellite0 phenomenon4 phenomenon6):
    success: 0.8790657265506683
    effects: {(pointing satellite0 phenomenon6): 0.9901246216875962, (pointing satellite0 phenomenon4): 0.9826314672581379}
  (turn_to satellite0 phenomenon4 star0):
    success: 0.9727168105914005
    effects: {(pointing satellite0 star0): 0.9337494226347667, (pointing satellite0 phenomenon4): 0.9451764175045364}
  (turn_to satellite0 phenomenon4 star5):
    success: 0.9396098058849551
    effects: {(pointing satellite0 star5): 0.9756881590586274, (pointing satellite0 phenomenon4): 0.9307923666934735}
  (turn_to satellite0 phenomenon6 groundstation1):
    success: 0.9924461399367907
    effects: {(pointing satellite0 groundstation1): 0.9350905028176907, (pointing satellite0 phenomenon6): 0.9783588120088385}
  (turn_to satellite0 phenomenon6 groundstation2):
    success: 0.9765323357202995
    effects: {(pointing satellite0 groundstation2): 0.9805890179717741, (pointing satellite0 phenomenon6): 0.9561221163352588}
  (turn_to satellite0 phenomenon6 phenomenon3):
    success: 0.9332793420543972
    effects: {(pointing satellite0 phenomenon3): 0.9560002368680403, (pointing satellite0 phenomenon6): 0.9833105178741117}
  (turn_to satellite0 phenomenon6 phenomenon4):
    success: 0.9812935348655817
    effects: {(pointing satellite0 phenomenon4): 0.98457843628766, (pointing satellite0 phenomenon6): 0.9926322207179313}
  (turn_to satellite0 phenomenon6 star0):
    success: 0.9222019823878733
    effects: {(pointing satellite0 star0): 0.9901462156770133, (pointing satellite0 phenomenon6): 0.982189664824162}
  (turn_to satellite0 phenomenon6 star5):
    success: 0.9527205085943459
    effects: {(pointing satellite0 star5): 0.9693605822621639, (pointing satellite0 phenomenon6): 0.9312913027447565}
  (turn_to satellite0 star0 groundstation1):
    success: 0.8797076199202167
    effects: {(pointing satellite0 groundstation1): 0.9919144654608583, (pointing satellite0 star0): 0.9764792353584025}
  (turn_to satellite0 star0 groundstation2):
    success: 0.9774064967109698
    effects: {(pointing satellite0 groundstation2): 0.9430920919854949, (pointing satellite0 star0): 0.917687359392896}
  (turn_to satellite0 star0 phenomenon3):
    success: 0.9876959268750083
    effects: {(pointing satellite0 phenomenon3): 0.9827967617617209, (pointing satellite0 star0): 0.9607929317098156}
  (turn_to satellite0 star0 phenomenon4):
    success: 0.968693153717296
    effects: {(pointing satellite0 phenomenon4): 0.9867036582132352, (pointing satellite0 star0): 0.990151389700787}
  (turn_to satellite0 star0 phenomenon6):
    success: 0.9625071625349316
    effects: {(pointing satellite0 phenomenon6): 0.9749685766682259, (pointing satellite0 star0): 0.9861010582238441}
  (turn_to satellite0 star0 star5):
    success: 0.9538905115014864
    effects: {(pointing satellite0 star5): 0.9650991758741917, (pointing satellite0 star0): 0.93843688715999}
  (turn_to satellite0 star5 groundstation1):
    success: 0.9562115863163446
    effects: {(pointing satellite0 groundstation1): 0.9725659744159117, (pointing satellite0 star5): 0.927952707456482}
  (turn_to satellite0 star5 groundstation2):
    success: 0.9737323028438208
    effects: {(pointing satellite0 groundstation2): 0.9783117499348993, (pointing satellite0 star5): 0.9450637896686448}
  (turn_to satellite0 star5 phenomenon3):
    success: 0.918154029727279
    effects: {(pointing satellite0 phenomenon3): 0.9679767100743937, (pointing satellite0 star5): 0.948383108167953}
  (turn_to satellite0 star5 phenomenon4):
    success: 0.9009840614921516
    effects: {(pointing satellite0 phenomenon4): 0.9972400220378219, (pointing satellite0 star5): 0.9952358863355635}
  (turn_to satellite0 star5 phenomenon6):
    success: 0.9511692287057428
    effects: {(pointing satellite0 phenomenon6): 0.9735054115436501, (pointing satellite0 star5): 0.9827851845517084}
  (turn_to satellite0 star5 star0):
    success: 0.9542842696094825
    effects: {(pointing satellite0 star0): 0.9535152434561311, (pointing satellite0 star5): 0.9807740147746249}
