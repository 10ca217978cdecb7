<mujoco model="hard-v1-106">
  <compiler angle="radian"/>
  <visual><global offwidth="640" offheight="640"/><headlight ambient="0.35 0.35 0.35" diffuse="0.6 0.6 0.6"/></visual>
  <default><geom contype="0" conaffinity="0"/></default>
  <asset>
    <material name="ground" rgba="0.45 0.38 0.30 1"/>
    <material name="bark" rgba="0.40 0.28 0.18 1"/>
    <material name="leaf" rgba="0.18 0.45 0.16 1"/>
    <material name="avocado" rgba="0.22 0.32 0.10 1"/>
    <material name="peduncle" rgba="0.50 0.42 0.20 1"/>
    <material name="board" rgba="0.75 0.70 0.60 1"/>
  </asset>
  <worldbody>
    <light pos="0 0 2" dir="0 0 -1" directional="true"/>
    <geom name="ground" type="plane" size="2 2 0.01" material="ground"/>
    <geom name="pot" type="box" size="0.07 0.07 0.015" pos="0.01 -0.5 0.015" material="bark"/>
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.33364" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.33364 0.0608201 -0.574174 0.505484" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0608201 -0.574174 0.505484 0.0909485 -0.690027 0.586194" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.0909485 -0.690027 0.586194 0.114366 -0.733796 0.674475" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.0909485 -0.690027 0.586194 0.0880356 -0.772841 0.62608" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.0909485 -0.690027 0.586194 0.143499 -0.736518 0.654204" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0608201 -0.574174 0.505484 0.106429 -0.543967 0.636131" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.106429 -0.543967 0.636131 0.116836 -0.534272 0.743307" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.106429 -0.543967 0.636131 0.1712 -0.526375 0.695495" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.106429 -0.543967 0.636131 0.174937 -0.53632 0.720336" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.33364 0.0243327 -0.363189 0.604872" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.0069282" fromto="0.0243327 -0.363189 0.604872 0.0329956 -0.252123 0.677573" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.0069282" fromto="0.0243327 -0.363189 0.604872 0.00891255 -0.255842 0.694951" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="0.0243327 -0.363189 0.604872 0.00509401 -0.356718 0.788535" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.00509401 -0.356718 0.788535 -0.0104447 -0.319175 0.84159" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.00509401 -0.356718 0.788535 -0.00572778 -0.322099 0.846103" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.012" fromto="0.01 -0.5 0.33364 -0.117066 -0.524839 0.526987" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="-0.117066 -0.524839 0.526987 -0.217211 -0.464597 0.616034" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.217211 -0.464597 0.616034 -0.246652 -0.431802 0.701753" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.217211 -0.464597 0.616034 -0.304415 -0.469571 0.678894" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.217211 -0.464597 0.616034 -0.251466 -0.408729 0.710458" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.117066 -0.524839 0.526987 -0.201105 -0.569174 0.657671" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.201105 -0.569174 0.657671 -0.249354 -0.653713 0.737993" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.201105 -0.569174 0.657671 -0.258181 -0.538765 0.738242" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="-0.117066 -0.524839 0.526987 -0.22751 -0.427493 0.634026" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="-0.22751 -0.427493 0.634026 -0.314746 -0.348882 0.676933" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.22751 -0.427493 0.634026 -0.257379 -0.378359 0.765141" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.22751 -0.427493 0.634026 -0.290437 -0.343041 0.663456" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.003" fromto="0.0184692 -0.32237 0.639125 0.00821234 -0.326649 0.642468" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0455987 0.0168723 0.001" pos="-0.212641 -0.510786 0.757048" quat="0.867765 0.118071 -0.304857 0.374305" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0417964 0.0162192 0.001" pos="-0.201534 -0.54059 0.748782" quat="0.810259 0.350735 -0.372694 0.285594" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.069878 0.0212054 0.001" pos="0.163828 -0.799252 0.65272" quat="0.834592 -0.307944 0.285197 -0.356778" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0566152 0.0240555 0.001" pos="-0.302466 -0.405823 0.694372" quat="0.564356 0.237698 -0.0358879 0.789755" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0761683 0.0309953 0.001" pos="0.102134 -0.636622 0.672126" quat="0.552543 0.474666 -0.056708 0.682768" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.108427 0.0356838 0.001" pos="-0.296452 -0.695706 0.63623" quat="0.336379 0.335517 -0.0630783 -0.877667" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0621199 0.0279219 0.001" pos="-0.26981 -0.306169 0.638261" quat="0.695534 0.299445 0.421263 0.499102" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0648931 0.0288774 0.001" pos="-0.184987 -0.393106 0.734661" quat="0.916657 -0.213688 -0.271507 0.200899" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0889623 0.0285844 0.001" pos="-0.333416 -0.63326 0.689226" quat="0.0598549 0.0886683 0.111235 -0.988019" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0984698 0.030142 0.001" pos="-0.363326 -0.552942 0.701697" quat="0.0718046 0.138523 0.105552 -0.982097" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.103421 0.0421785 0.001" pos="-0.140859 -0.389629 0.722289" quat="0.925069 -0.212797 -0.282449 0.138521" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.091394 0.0287595 0.001" pos="-0.326344 -0.365725 0.742002" quat="0.142685 0.454866 -0.196319 0.856853" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0616438 0.0219472 0.001" pos="0.208471 -0.698106 0.667521" quat="0.952466 -0.12911 -0.124583 0.246208" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.104813 0.0328045 0.001" pos="0.105019 -0.298031 0.862198" quat="0.693046 0.680597 -0.00670801 0.237551" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0655088 0.0226861 0.001" pos="-0.00405926 -0.1928 0.637705" quat="0.34723 -0.386397 -0.20893 0.828539" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.121621 0.0479453 0.001" pos="0.276523 -0.619727 0.68796" quat="0.932373 0.116344 0.0706933 -0.334883" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0729485 0.0311502 0.001" pos="-0.317917 -0.357797 0.683528" quat="0.185532 -0.296309 -0.46959 0.810718" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0565726 0.0192413 0.001" pos="0.0435784 -0.748218 0.661365" quat="0.167027 -0.390213 -0.148361 -0.89321" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0486112 0.0152121 0.001" pos="0.0486856 -0.344059 0.860801" quat="0.907671 0.261373 -0.327055 0.0291985" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.122709 0.05 0.001" pos="-0.16154 -0.283212 0.788961" quat="0.919565 0.0262622 -0.0912144 0.381302" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0552235 0.0201492 0.001" pos="-0.251371 -0.613681 0.719209" quat="0.513807 -0.176728 -0.147808 -0.826391" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.101749 0.0417226 0.001" pos="-0.361489 -0.508955 0.692757" quat="0.197705 -0.135913 0.367645 0.898486" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0593296 0.0181972 0.001" pos="0.209256 -0.751666 0.623037" quat="0.967374 0.0807839 0.206486 -0.122574" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0752667 0.0265604 0.001" pos="-0.369791 -0.406115 0.656879" quat="0.16751 -0.0458872 0.422547 -0.889544" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.120867 0.0492682 0.001" pos="0.0992018 -0.660175 0.791236" quat="0.489059 -0.442637 0.2731 -0.700222" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0555008 0.0208465 0.001" pos="-0.312437 -0.634126 0.762634" quat="0.0669176 0.219381 0.356995 0.90551" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0794227 0.0303772 0.001" pos="-0.244104 -0.265596 0.667587" quat="0.833327 0.146704 0.050652 0.530546" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0992833 0.0422962 0.001" pos="-0.0830278 -0.195857 0.66318" quat="0.29618 -0.10015 0.152281 0.937581" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0412232 0.0157317 0.001" pos="-0.349199 -0.46143 0.645892" quat="0.127309 -0.292431 0.159151 0.934316" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0722779 0.028612 0.001" pos="0.0366735 -0.299084 0.753326" quat="0.73713 -0.302785 -0.512458 -0.319919" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.104071 0.0457277 0.001" pos="0.234258 -0.54242 0.761294" quat="0.983038 0.16344 -0.0803992 -0.0214387" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.111945 0.0344678 0.001" pos="0.117507 -0.223175 0.752004" quat="0.865536 -0.422579 -0.268258 0.0176838" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0750333 0.0289091 0.001" pos="-0.363031 -0.406921 0.651925" quat="0.394884 0.131007 0.602673 0.680948" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0601431 0.0269143 0.001" pos="-0.311658 -0.425145 0.774432" quat="0.295131 -0.166952 -0.0324001 -0.940199" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0466698 0.0198633 0.001" pos="-0.301009 -0.503559 0.712443" quat="0.223849 -0.305121 -0.31312 0.871062" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.122583 0.0373634 0.001" pos="-0.430844 -0.400157 0.730047" quat="0.1809 -0.212964 0.0610384 -0.958225" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0777591 0.0330952 0.001" pos="0.164129 -0.593644 0.748715" quat="0.678252 -0.293153 -0.269673 -0.617505" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0901571 0.0368938 0.001" pos="0.0937318 -0.636025 0.697939" quat="0.684215 0.0385021 -0.506892 0.522904" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0868843 0.0270577 0.001" pos="-0.376526 -0.377897 0.668471" quat="0.0505917 -0.0843088 0.402746 -0.910015" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0931314 0.0295055 0.001" pos="0.0752816 -0.846673 0.548798" quat="0.418858 0.515127 -0.0699214 -0.744522" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0979699 0.038044 0.001" pos="0.101649 -0.5361 0.768339" quat="-0.0934373 0.597678 0.12977 0.785627" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0918874 0.0375718 0.001" pos="-0.344891 -0.622632 0.769945" quat="0.195015 0.0881461 -0.432885 0.875677" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0753541 0.0302368 0.001" pos="0.00209961 -0.363625 0.918952" quat="0.64122 -0.396718 -0.316004 -0.575841" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0539398 0.0238667 0.001" pos="0.142792 -0.790081 0.615566" quat="0.718511 0.250927 0.011588 -0.64857" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0529474 0.0221855 0.001" pos="0.13709 -0.483368 0.726814" quat="0.578947 0.257832 -0.124854 0.763383" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0507342 0.0179013 0.001" pos="0.126049 -0.588266 0.717325" quat="0.57727 -0.292744 -0.207539 -0.733476" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0435067 0.015 0.001" pos="-0.229294 -0.592135 0.743522" quat="0.543385 -0.468012 -0.0922454 -0.690789" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0432634 0.0193858 0.001" pos="0.169601 -0.523293 0.716332" quat="0.958082 0.251706 -0.0291876 0.133683" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0414469 0.0176394 0.001" pos="0.100351 -0.681584 0.686469" quat="0.567756 0.351512 -0.210144 0.714096" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0977148 0.0355792 0.001" pos="0.0648601 -0.83011 0.656564" quat="0.517456 -0.16711 0.295759 -0.785392" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0685626 0.0222486 0.001" pos="-0.31431 -0.472902 0.685379" quat="0.186952 -0.0673983 0.0102991 -0.98" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.122861 0.0426573 0.001" pos="0.26518 -0.505593 0.603952" quat="0.955092 0.00819546 0.279923 0.0968222" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0450193 0.0188981 0.001" pos="0.179865 -0.478542 0.733385" quat="0.730907 0.129673 -0.0469409 0.668399" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0507912 0.0216886 0.001" pos="0.143939 -0.530054 0.778028" quat="-0.0768352 0.508443 0.218978 0.829235" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0422052 0.015 0.001" pos="0.156329 -0.476355 0.676387" quat="0.759685 -0.00953298 -0.0382622 0.649095" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.122141 0.0458769 0.001" pos="-0.1751 -0.281101 0.721658" quat="0.789982 -0.362086 -0.245233 0.429747" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0811959 0.0323212 0.001" pos="0.0900478 -0.515529 0.751948" quat="0.416467 0.310843 -0.502356 0.691065" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0828629 0.0262112 0.001" pos="0.205648 -0.494686 0.754371" quat="0.925216 -0.312627 -0.121134 0.177671" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.111748 0.0398522 0.001" pos="0.0914614 -0.249607 0.831772" quat="0.879836 0.304928 0.0882653 0.353717" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.109291 0.0340618 0.001" pos="-0.12788 -0.328381 0.823949" quat="0.0309068 0.0122132 -0.245993 0.968702" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0953433 0.0407821 0.001" pos="-0.156972 -0.402215 0.787781" quat="0.954796 0.0654679 -0.288785 -0.026131" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.101464 0.0337302 0.001" pos="0.24142 -0.616949 0.680375" quat="0.916236 0.142335 0.0295416 -0.373335" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.106552 0.0320368 0.001" pos="-0.11471 -0.298455 0.810342" quat="0.150264 -0.0850629 -0.322859 0.930563" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.066937 0.0213128 0.001" pos="0.0176801 -0.238947 0.594184" quat="0.651018 -0.0819919 0.390884 0.645494" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0731734 0.0289655 0.001" pos="0.18568 -0.485926 0.725711" quat="0.927064 0.214007 0.0135615 0.307521" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.109902 0.0441434 0.001" pos="-0.29361 -0.343214 0.631314" quat="0.501895 0.0302625 0.267929 0.821827" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.044173 0.0166711 0.001" pos="-0.0120021 -0.28904 0.689164" quat="0.194474 0.334552 -0.292366 0.874515" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.12201 0.0443492 0.001" pos="0.229235 -0.60499 0.737672" quat="0.867384 -0.412195 0.0126978 -0.278531" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0440894 0.0176267 0.001" pos="0.195509 -0.709265 0.660821" quat="0.77607 -0.581217 -0.188797 0.155751" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0841131 0.0285872 0.001" pos="0.21017 -0.603691 0.653655" quat="0.931934 -0.0736483 0.128376 -0.33105" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0485418 0.0161314 0.001" pos="-0.195429 -0.426413 0.731749" quat="0.925013 -0.0391791 -0.326149 -0.1909" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0578401 0.0243454 0.001" pos="0.047233 -0.310249 0.720763" quat="0.787187 -0.311574 -0.469445 -0.250759" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0956296 0.0389509 0.001" pos="-0.335913 -0.700719 0.687625" quat="0.118751 0.307713 -0.352436 -0.875785" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0521184 0.0226439 0.001" pos="-0.277964 -0.5166 0.670741" quat="0.338319 -0.146944 0.187224 0.910437" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.121527 0.048978 0.001" pos="-0.425096 -0.360673 0.64947" quat="0.058544 0.0584182 -0.113121 -0.990133" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.120488 0.0408348 0.001" pos="-0.224182 -0.233624 0.650075" quat="0.831751 0.123711 0.116937 0.528404" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.102123 0.0361298 0.001" pos="0.047211 -0.444845 0.724468" quat="0.448798 0.142288 0.0252016 0.881873" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.114882 0.0374292 0.001" pos="-0.190761 -0.272676 0.749965" quat="0.85011 -0.117837 -0.103615 0.502685" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0938228 0.0412476 0.001" pos="-0.304929 -0.459631 0.819695" quat="0.528988 -0.041168 -0.41638 -0.738312" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0491035 0.0202143 0.001" pos="-0.047789 -0.276682 0.69308" quat="0.0482574 0.160289 -0.0204001 0.985679" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0918707 0.0330075 0.001" pos="-0.363205 -0.300219 0.595049" quat="0.311554 -0.419778 0.0870329 0.848025" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0635306 0.0206609 0.001" pos="-0.210447 -0.550283 0.793109" quat="0.859831 0.0634074 -0.50652 -0.0103917" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0662808 0.0200998 0.001" pos="-0.341841 -0.386694 0.728161" quat="0.153422 -0.416358 -0.0659497 -0.893733" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.120712 0.0388358 0.001" pos="-0.199723 -0.265783 0.671913" quat="0.825205 0.189208 0.0176365 0.531908" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0807227 0.0272542 0.001" pos="-0.171466 -0.440272 0.75708" quat="0.917633 0.198688 -0.341935 0.0394197" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0766315 0.0242666 0.001" pos="-0.20445 -0.470241 0.738711" quat="0.813059 -0.119368 -0.280617 0.495924" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0518043 0.0199349 0.001" pos="-0.202268 -0.407223 0.755625" quat="0.794661 -0.48656 -0.315734 -0.179126" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0898393 0.0274419 0.001" pos="0.13219 -0.819042 0.598086" quat="0.588592 0.43963 -0.228373 -0.638851" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0462051 0.015 0.001" pos="0.0485219 -0.237539 0.652581" quat="0.889489 -0.00390131 0.174678 0.422234" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0618887 0.0205121 0.001" pos="-0.185328 -0.388413 0.735008" quat="0.891292 0.327271 -0.170841 0.263259" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.112489 0.05 0.001" pos="0.180559 -0.655981 0.734098" quat="0.759459 0.184937 -0.342009 -0.521585" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0614734 0.0187401 0.001" pos="-0.183435 -0.404207 0.729938" quat="0.905343 -0.279552 -0.292984 0.127924" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0662344 0.0274208 0.001" pos="-0.261751 -0.442263 0.815103" quat="0.684718 0.0652123 -0.499293 -0.526892" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0566635 0.0213898 0.001" pos="-0.315807 -0.575114 0.724697" quat="0.24376 0.00981736 0.126458 -0.961506" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.103819 0.0440979 0.001" pos="-0.0557667 -0.185696 0.630359" quat="0.416551 -0.217108 0.0944177 0.877744" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0405108 0.0169763 0.001" pos="0.109374 -0.790661 0.581509" quat="0.748109 0.355187 0.165783 -0.535436" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.108521 0.0393392 0.001" pos="-0.245108 -0.729924 0.647311" quat="0.669017 0.0384819 0.341242 -0.659157" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0467593 0.0198996 0.001" pos="-0.0275706 -0.371193 0.861544" quat="0.475171 -0.274873 -0.325912 -0.7697" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.121116 0.044839 0.001" pos="0.0646704 -0.657456 0.733262" quat="0.561757 -0.119587 -0.15734 -0.80335" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0442813 0.0195142 0.001" pos="-0.297618 -0.465918 0.737671" quat="0.737612 -0.115132 -0.662477 -0.0616272" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0725773 0.0322697 0.001" pos="-0.234055 -0.611149 0.7686" quat="0.46643 -0.532517 0.020993 -0.705994" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0506065 0.0202689 0.001" pos="0.118445 -0.655631 0.651388" quat="0.811467 0.0573521 -0.357898 0.458411" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0642197 0.0259661 0.001" pos="0.188357 -0.788776 0.615055" quat="0.832462 -0.300217 0.389102 -0.255882" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0478344 0.0168044 0.001" pos="-0.354108 -0.476603 0.641087" quat="-0.102639 0.306654 -0.459355 -0.827298" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.120637 0.0493174 0.001" pos="0.109615 -0.857121 0.61983" quat="0.652349 -0.048796 0.144933 -0.74233" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0895953 0.0381773 0.001" pos="0.0420704 -0.244272 0.802736" quat="0.765526 -0.34382 -0.13438 0.526973" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0955631 0.0407892 0.001" pos="-0.348103 -0.582519 0.701592" quat="0.140865 0.130779 -0.265654 -0.944712" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0467362 0.015 0.001" pos="0.0217788 -0.209169 0.659199" quat="0.770617 0.0677456 0.376848 0.509455" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0620347 0.0227212 0.001" pos="0.0526063 -0.305417 0.883657" quat="0.728115 0.615699 -0.158179 0.256402" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.117245 0.05 0.001" pos="0.164973 -0.777864 0.719426" quat="0.843956 0.274892 -0.459987 0.0241755" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.109527 0.0375263 0.001" pos="-0.00341623 -0.785072 0.698948" quat="0.176475 -0.315679 -0.175677 -0.91561" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0484498 0.0180238 0.001" pos="0.108489 -0.761742 0.700722" quat="0.181969 -0.437043 0.0899831 -0.876233" material="leaf"/>
    <geom name="spare_0" type="sphere" size="0.001" pos="50 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_1" type="sphere" size="0.001" pos="51 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_2" type="sphere" size="0.001" pos="52 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_3" type="sphere" size="0.001" pos="53 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_4" type="sphere" size="0.001" pos="54 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_5" type="sphere" size="0.001" pos="55 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_6" type="sphere" size="0.001" pos="56 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_7" type="sphere" size="0.001" pos="57 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_8" type="sphere" size="0.001" pos="58 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_9" type="sphere" size="0.001" pos="59 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_10" type="sphere" size="0.001" pos="60 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_11" type="sphere" size="0.001" pos="61 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_12" type="sphere" size="0.001" pos="62 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_13" type="sphere" size="0.001" pos="63 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_14" type="sphere" size="0.001" pos="64 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_15" type="sphere" size="0.001" pos="65 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_16" type="sphere" size="0.001" pos="66 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_17" type="sphere" size="0.001" pos="67 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_18" type="sphere" size="0.001" pos="68 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_19" type="sphere" size="0.001" pos="69 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_20" type="sphere" size="0.001" pos="70 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_21" type="sphere" size="0.001" pos="71 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_22" type="sphere" size="0.001" pos="72 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_23" type="sphere" size="0.001" pos="73 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_24" type="sphere" size="0.001" pos="74 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_25" type="sphere" size="0.001" pos="75 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_26" type="sphere" size="0.001" pos="76 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_27" type="sphere" size="0.001" pos="77 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_28" type="sphere" size="0.001" pos="78 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_29" type="sphere" size="0.001" pos="79 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_30" type="sphere" size="0.001" pos="80 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_31" type="sphere" size="0.001" pos="81 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_32" type="sphere" size="0.001" pos="82 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_33" type="sphere" size="0.001" pos="83 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_34" type="sphere" size="0.001" pos="84 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_35" type="sphere" size="0.001" pos="85 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_36" type="sphere" size="0.001" pos="86 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_37" type="sphere" size="0.001" pos="87 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_38" type="sphere" size="0.001" pos="88 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_39" type="sphere" size="0.001" pos="89 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_40" type="sphere" size="0.001" pos="90 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_41" type="sphere" size="0.001" pos="91 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_42" type="sphere" size="0.001" pos="92 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_43" type="sphere" size="0.001" pos="93 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_44" type="sphere" size="0.001" pos="94 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_45" type="sphere" size="0.001" pos="95 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_46" type="sphere" size="0.001" pos="96 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_47" type="sphere" size="0.001" pos="97 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_48" type="sphere" size="0.001" pos="98 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_49" type="sphere" size="0.001" pos="99 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_50" type="sphere" size="0.001" pos="100 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_51" type="sphere" size="0.001" pos="101 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_52" type="sphere" size="0.001" pos="102 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_53" type="sphere" size="0.001" pos="103 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_54" type="sphere" size="0.001" pos="104 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_55" type="sphere" size="0.001" pos="105 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_56" type="sphere" size="0.001" pos="106 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_57" type="sphere" size="0.001" pos="107 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_58" type="sphere" size="0.001" pos="108 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_59" type="sphere" size="0.001" pos="109 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_60" type="sphere" size="0.001" pos="110 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_61" type="sphere" size="0.001" pos="111 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_62" type="sphere" size="0.001" pos="112 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_63" type="sphere" size="0.001" pos="113 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_64" type="sphere" size="0.001" pos="114 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_65" type="sphere" size="0.001" pos="115 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_66" type="sphere" size="0.001" pos="116 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_67" type="sphere" size="0.001" pos="117 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_68" type="sphere" size="0.001" pos="118 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_69" type="sphere" size="0.001" pos="119 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_70" type="sphere" size="0.001" pos="120 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_71" type="sphere" size="0.001" pos="121 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_72" type="sphere" size="0.001" pos="122 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_73" type="sphere" size="0.001" pos="123 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_74" type="sphere" size="0.001" pos="124 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_75" type="sphere" size="0.001" pos="125 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_76" type="sphere" size="0.001" pos="126 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_77" type="sphere" size="0.001" pos="127 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_78" type="sphere" size="0.001" pos="128 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_79" type="sphere" size="0.001" pos="129 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_80" type="sphere" size="0.001" pos="130 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_81" type="sphere" size="0.001" pos="131 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_82" type="sphere" size="0.001" pos="132 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_83" type="sphere" size="0.001" pos="133 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_84" type="sphere" size="0.001" pos="134 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_85" type="sphere" size="0.001" pos="135 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_86" type="sphere" size="0.001" pos="136 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_87" type="sphere" size="0.001" pos="137 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_88" type="sphere" size="0.001" pos="138 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_89" type="sphere" size="0.001" pos="139 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_90" type="sphere" size="0.001" pos="140 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_91" type="sphere" size="0.001" pos="141 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_92" type="sphere" size="0.001" pos="142 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_93" type="sphere" size="0.001" pos="143 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_94" type="sphere" size="0.001" pos="144 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_95" type="sphere" size="0.001" pos="145 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_96" type="sphere" size="0.001" pos="146 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_97" type="sphere" size="0.001" pos="147 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_98" type="sphere" size="0.001" pos="148 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_99" type="sphere" size="0.001" pos="149 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_100" type="sphere" size="0.001" pos="150 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_101" type="sphere" size="0.001" pos="151 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_102" type="sphere" size="0.001" pos="152 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_103" type="sphere" size="0.001" pos="153 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_104" type="sphere" size="0.001" pos="154 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_105" type="sphere" size="0.001" pos="155 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_106" type="sphere" size="0.001" pos="156 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_107" type="sphere" size="0.001" pos="157 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_108" type="sphere" size="0.001" pos="158 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_109" type="sphere" size="0.001" pos="159 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_110" type="sphere" size="0.001" pos="160 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_111" type="sphere" size="0.001" pos="161 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_112" type="sphere" size="0.001" pos="162 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_113" type="sphere" size="0.001" pos="163 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_114" type="sphere" size="0.001" pos="164 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_115" type="sphere" size="0.001" pos="165 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_116" type="sphere" size="0.001" pos="166 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_117" type="sphere" size="0.001" pos="167 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_118" type="sphere" size="0.001" pos="168 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_119" type="sphere" size="0.001" pos="169 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_120" type="sphere" size="0.001" pos="170 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_121" type="sphere" size="0.001" pos="171 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_122" type="sphere" size="0.001" pos="172 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_123" type="sphere" size="0.001" pos="173 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_124" type="sphere" size="0.001" pos="174 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_125" type="sphere" size="0.001" pos="175 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_126" type="sphere" size="0.001" pos="176 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_127" type="sphere" size="0.001" pos="177 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_128" type="sphere" size="0.001" pos="178 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_129" type="sphere" size="0.001" pos="179 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_130" type="sphere" size="0.001" pos="180 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_131" type="sphere" size="0.001" pos="181 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_132" type="sphere" size="0.001" pos="182 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_133" type="sphere" size="0.001" pos="183 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_134" type="sphere" size="0.001" pos="184 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_135" type="sphere" size="0.001" pos="185 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_136" type="sphere" size="0.001" pos="186 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_137" type="sphere" size="0.001" pos="187 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_138" type="sphere" size="0.001" pos="188 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_139" type="sphere" size="0.001" pos="189 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_140" type="sphere" size="0.001" pos="190 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_141" type="sphere" size="0.001" pos="191 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_142" type="sphere" size="0.001" pos="192 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_143" type="sphere" size="0.001" pos="193 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_144" type="sphere" size="0.001" pos="194 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_145" type="sphere" size="0.001" pos="195 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_146" type="sphere" size="0.001" pos="196 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_147" type="sphere" size="0.001" pos="197 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_148" type="sphere" size="0.001" pos="198 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_149" type="sphere" size="0.001" pos="199 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_150" type="sphere" size="0.001" pos="200 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_151" type="sphere" size="0.001" pos="201 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_152" type="sphere" size="0.001" pos="202 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_153" type="sphere" size="0.001" pos="203 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_154" type="sphere" size="0.001" pos="204 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_155" type="sphere" size="0.001" pos="205 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_156" type="sphere" size="0.001" pos="206 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_157" type="sphere" size="0.001" pos="207 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_158" type="sphere" size="0.001" pos="208 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_159" type="sphere" size="0.001" pos="209 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_160" type="sphere" size="0.001" pos="210 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_161" type="sphere" size="0.001" pos="211 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_162" type="sphere" size="0.001" pos="212 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_163" type="sphere" size="0.001" pos="213 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_164" type="sphere" size="0.001" pos="214 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_165" type="sphere" size="0.001" pos="215 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_166" type="sphere" size="0.001" pos="216 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_167" type="sphere" size="0.001" pos="217 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_168" type="sphere" size="0.001" pos="218 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_169" type="sphere" size="0.001" pos="219 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_170" type="sphere" size="0.001" pos="220 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_171" type="sphere" size="0.001" pos="221 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_172" type="sphere" size="0.001" pos="222 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_173" type="sphere" size="0.001" pos="223 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_174" type="sphere" size="0.001" pos="224 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_175" type="sphere" size="0.001" pos="225 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_176" type="sphere" size="0.001" pos="226 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_177" type="sphere" size="0.001" pos="227 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_178" type="sphere" size="0.001" pos="228 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_179" type="sphere" size="0.001" pos="229 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_180" type="sphere" size="0.001" pos="230 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="-0.000648754 -0.331204 0.557319" quat="0.999453 0.0235191 -0.0232575 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0196862 0.0196862 0.0238687" pos="0 0 -0.00191597" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0178076 0.0178076 0.0232651" pos="0 0 0.00251963" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0237847 0.00142279 0.000949282 0.0439687" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00142279 0.000949282 0.0439687 0.00569115 0.00379713 0.0641527" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00569115 0.00379713 0.0641527 0.0128051 0.00854354 0.0843367" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0261842 0.0414231 0.537419" xyaxes="-0.997417 0.0718241 0 0.00382032 0.0530525 0.998584" fovy="69.4"/>
  </worldbody>
</mujoco>
