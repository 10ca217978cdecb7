<mujoco model="hard-v1-003">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.272434" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.272434 -0.0508028 -0.572224 0.498875" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0508028 -0.572224 0.498875 -0.202565 -0.592516 0.60609" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.202565 -0.592516 0.60609 -0.267269 -0.567108 0.717665" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.202565 -0.592516 0.60609 -0.291898 -0.632844 0.665313" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.0508028 -0.572224 0.498875 -0.176499 -0.623441 0.633631" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="-0.176499 -0.623441 0.633631 -0.259171 -0.586637 0.716294" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.176499 -0.623441 0.633631 -0.230645 -0.693819 0.707561" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.176499 -0.623441 0.633631 -0.205669 -0.634763 0.750149" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0508028 -0.572224 0.498875 -0.188455 -0.628981 0.617829" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.188455 -0.628981 0.617829 -0.297259 -0.685918 0.649384" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.188455 -0.628981 0.617829 -0.248385 -0.687585 0.717324" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.272434 0.107631 -0.61905 0.497416" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="0.107631 -0.61905 0.497416 0.251599 -0.630662 0.640022" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="0.251599 -0.630662 0.640022 0.337729 -0.586892 0.727401" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.251599 -0.630662 0.640022 0.32075 -0.611888 0.774148" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.251599 -0.630662 0.640022 0.322076 -0.688451 0.72967" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.107631 -0.61905 0.497416 0.214787 -0.624657 0.671317" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.214787 -0.624657 0.671317 0.284908 -0.574116 0.807222" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.214787 -0.624657 0.671317 0.245328 -0.569579 0.801231" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="0.107631 -0.61905 0.497416 0.22825 -0.751911 0.620117" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.22825 -0.751911 0.620117 0.271408 -0.843189 0.739891" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.22825 -0.751911 0.620117 0.317312 -0.78177 0.739829" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.22825 -0.751911 0.620117 0.303959 -0.788188 0.733643" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.272434 -0.0197491 -0.434554 0.439291" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="-0.0197491 -0.434554 0.439291 -0.0548861 -0.425422 0.542854" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.0548861 -0.425422 0.542854 -0.0996756 -0.429521 0.592369" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.0548861 -0.425422 0.542854 -0.10875 -0.41223 0.604384" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.0548861 -0.425422 0.542854 -0.0796714 -0.380125 0.60101" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.0197491 -0.434554 0.439291 -0.0979351 -0.345311 0.514932" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.0979351 -0.345311 0.514932 -0.1181 -0.26061 0.547957" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.0979351 -0.345311 0.514932 -0.195534 -0.29861 0.545604" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="-0.0197491 -0.434554 0.439291 -0.091234 -0.343852 0.518418" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="-0.091234 -0.343852 0.518418 -0.10719 -0.312988 0.597816" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="-0.091234 -0.343852 0.518418 -0.090419 -0.258772 0.561162" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="-0.091234 -0.343852 0.518418 -0.164361 -0.26668 0.540135" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.003" fromto="0.221884 -0.611859 0.701505 -0.0165229 -0.343677 0.643851" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0936333 0.0368639 0.001" pos="-0.358301 -0.672452 0.591376" quat="0.0124864 0.416163 -0.436936 -0.797333" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0505901 0.0218501 0.001" pos="-0.0795989 -0.467815 0.64169" quat="0.808113 0.000552662 -0.465508 -0.360909" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.119107 0.05 0.001" pos="-0.239738 -0.511164 0.789488" quat="0.58991 -0.158066 -0.427265 0.666683" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0770694 0.0311182 0.001" pos="-0.289817 -0.63041 0.683125" quat="0.162685 0.0420247 -0.197297 0.965837" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0570687 0.0188229 0.001" pos="-0.264725 -0.640485 0.768617" quat="0.3844 0.483892 0.0421254 0.785054" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0483726 0.015 0.001" pos="-0.31229 -0.583658 0.687816" quat="0.442727 0.185011 -0.207846 0.852387" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0653064 0.0230192 0.001" pos="0.298999 -0.527483 0.751959" quat="0.532683 0.237346 -0.0816102 0.808242" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0626353 0.0255883 0.001" pos="-0.240481 -0.56779 0.768317" quat="0.521021 -0.0658421 -0.32402 0.786901" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0518183 0.0222329 0.001" pos="-0.265885 -0.500779 0.72562" quat="0.711028 -0.0692297 -0.150256 0.683424" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.056683 0.0180877 0.001" pos="0.330416 -0.783762 0.64971" quat="0.928032 0.309181 0.139622 -0.153848" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0851125 0.0379346 0.001" pos="-0.123416 -0.435759 0.668839" quat="0.432466 -0.291815 -0.293477 -0.801054" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0637877 0.0282391 0.001" pos="0.331912 -0.515151 0.78439" quat="0.880909 0.149311 0.229884 0.385823" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0510395 0.0159276 0.001" pos="-0.198876 -0.232701 0.543167" quat="0.68765 -0.042771 -0.0182292 0.724552" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0789718 0.0310393 0.001" pos="0.281546 -0.670533 0.799495" quat="0.79282 -0.112263 -0.2606 -0.539371" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.109616 0.0492206 0.001" pos="0.306541 -0.902873 0.767162" quat="0.649845 0.185708 -0.35357 -0.646686" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0496474 0.0181203 0.001" pos="-0.203586 -0.237945 0.524767" quat="0.659997 0.0460664 0.292383 0.690503" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0675967 0.0295511 0.001" pos="-0.224238 -0.685341 0.63935" quat="0.717995 0.112681 -0.234545 -0.645582" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0411942 0.0183927 0.001" pos="-0.0766331 -0.223043 0.542764" quat="0.848322 -0.386405 -0.103532 0.346875" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0868057 0.0291945 0.001" pos="-0.329583 -0.691651 0.662544" quat="0.0384219 0.176951 -0.286712 -0.940749" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0888163 0.0384658 0.001" pos="-0.138365 -0.170247 0.511802" quat="0.779865 0.130432 0.267106 0.550865" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.109403 0.0408334 0.001" pos="0.33542 -0.910113 0.663543" quat="0.851333 0.265942 0.0979434 -0.441491" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0684619 0.0267569 0.001" pos="-0.217383 -0.248276 0.485768" quat="0.516687 -0.257092 0.292445 0.762505" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0657983 0.0271206 0.001" pos="-0.274434 -0.614265 0.710582" quat="0.103096 -0.00223247 -0.119415 0.987475" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0759726 0.0324278 0.001" pos="-0.0520453 -0.214296 0.586718" quat="0.908858 0.182644 -0.174275 0.332033" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0818524 0.0315103 0.001" pos="-0.0255426 -0.202321 0.518085" quat="0.830249 -0.381704 0.0791798 0.398396" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.111405 0.0463697 0.001" pos="-0.309772 -0.689832 0.714792" quat="0.237267 -0.00531369 0.0742559 -0.968588" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.123635 0.042244 0.001" pos="-0.181996 -0.526114 0.798406" quat="0.802608 0.215133 -0.366184 0.418865" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0504248 0.0193108 0.001" pos="-0.303007 -0.671599 0.690843" quat="0.0185225 -0.093445 -0.353959 0.930397" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0679706 0.0276043 0.001" pos="0.36176 -0.73285 0.689621" quat="0.68793 -0.676034 -0.11236 0.238966" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0948939 0.0380429 0.001" pos="0.425172 -0.622968 0.746154" quat="0.968985 -0.218095 0.113862 -0.0232075" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.113561 0.0442659 0.001" pos="-0.135698 -0.704239 0.773684" quat="0.788163 -0.393718 -0.308234 -0.358855" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0581234 0.0217567 0.001" pos="-0.204447 -0.694335 0.77478" quat="0.791614 0.412024 -0.423036 0.156918" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0857336 0.0319471 0.001" pos="0.237008 -0.616438 0.882575" quat="0.200585 -0.484563 0.0630001 -0.849115" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0655424 0.0202986 0.001" pos="-0.287666 -0.629977 0.751267" quat="0.411909 0.239396 -0.12316 0.870547" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.112575 0.0431299 0.001" pos="0.250305 -0.520516 0.768454" quat="0.472736 0.294558 -0.160746 0.814811" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0650347 0.0244933 0.001" pos="0.357859 -0.640644 0.783178" quat="0.693569 -0.380427 -0.182066 -0.584029" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0400184 0.0152364 0.001" pos="-0.250083 -0.669032 0.654154" quat="0.732376 0.0543757 -0.217643 -0.642885" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0568077 0.0237189 0.001" pos="0.308468 -0.609931 0.702647" quat="0.968555 0.229288 0.0897523 -0.03566" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0605753 0.0201119 0.001" pos="-0.138089 -0.419174 0.612444" quat="0.175262 -0.19451 0.036704 -0.964418" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.089736 0.030873 0.001" pos="0.298289 -0.613236 0.811239" quat="0.283777 -0.55689 -0.226821 -0.746925" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0721699 0.0298444 0.001" pos="-0.223158 -0.762744 0.691233" quat="0.764157 0.00836022 0.0569544 -0.642457" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0620836 0.0258288 0.001" pos="0.317608 -0.517686 0.754741" quat="0.551259 0.256128 0.0465964 0.792679" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0818281 0.0357294 0.001" pos="-0.176012 -0.3693 0.554245" quat="0.232091 -0.237694 -0.0569343 0.941485" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.123022 0.0405982 0.001" pos="0.373175 -0.922572 0.690985" quat="0.902123 -0.234179 0.261516 -0.250887" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.103224 0.0450001 0.001" pos="0.411379 -0.518486 0.666407" quat="0.901561 -0.0732387 0.250563 0.345025" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.121447 0.0380041 0.001" pos="0.430741 -0.642894 0.706212" quat="0.989472 0.0541942 0.0914831 -0.0981802" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.118726 0.0476222 0.001" pos="-0.231587 -0.347579 0.594219" quat="0.090177 -0.0860923 0.0290399 -0.991773" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.104973 0.0438382 0.001" pos="0.320806 -0.692702 0.804299" quat="0.712846 0.249121 -0.194265 0.626139" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0726865 0.028945 0.001" pos="0.334564 -0.6334 0.752745" quat="0.950788 -0.21415 0.0366211 -0.220908" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.117496 0.0382625 0.001" pos="-0.186721 -0.199426 0.473952" quat="0.562293 -0.304451 -0.00492932 0.768838" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0547194 0.0191778 0.001" pos="-0.0698128 -0.230596 0.517255" quat="0.480156 -0.763735 -0.23138 0.364174" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0987841 0.0379811 0.001" pos="-0.111047 -0.209739 0.45337" quat="0.642233 -0.304109 0.273866 0.648114" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0609182 0.0228423 0.001" pos="0.351709 -0.567537 0.776909" quat="0.913374 -0.380647 0.0875518 0.114852" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.104323 0.035645 0.001" pos="0.307833 -0.90743 0.735687" quat="0.71373 -0.0825973 0.0681066 -0.692191" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.101378 0.0429746 0.001" pos="0.382623 -0.685999 0.727438" quat="0.726497 -0.541358 0.122863 -0.405016" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.103608 0.0415309 0.001" pos="-0.249864 -0.322933 0.64418" quat="0.262878 -0.424033 -0.289505 -0.816871" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0862377 0.0260602 0.001" pos="-0.105469 -0.400268 0.639195" quat="0.689973 0.101015 -0.527553 -0.485202" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0604444 0.0243743 0.001" pos="0.242537 -0.817256 0.730321" quat="0.480218 -0.221525 -0.267687 -0.805395" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0419821 0.015 0.001" pos="-0.287381 -0.687823 0.679589" quat="0.733473 -0.0406957 -0.13389 -0.665158" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0410844 0.015 0.001" pos="0.320695 -0.534291 0.790526" quat="0.904397 0.0333285 0.178806 0.385984" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0437628 0.0180291 0.001" pos="-0.12452 -0.466698 0.55721" quat="0.334643 0.206885 -0.112227 -0.912479" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0918801 0.0377973 0.001" pos="-0.235664 -0.505603 0.64836" quat="0.621142 -0.0496171 0.0927401 0.776608" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.104049 0.0383173 0.001" pos="-0.361856 -0.510737 0.676603" quat="0.220721 -0.199153 -0.177343 0.938174" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0554431 0.0190392 0.001" pos="-0.120652 -0.440658 0.582178" quat="0.193723 -0.187197 -0.0338924 -0.962434" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.04242 0.015 0.001" pos="-0.194401 -0.300411 0.5572" quat="0.0986471 -0.210676 0.0156222 -0.97244" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0650045 0.0250494 0.001" pos="0.34248 -0.819019 0.767554" quat="0.968364 0.0802932 -0.164469 0.16963" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0446263 0.0191873 0.001" pos="-0.33346 -0.675153 0.606038" quat="0.137318 -0.360094 0.165131 0.907859" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.070204 0.0227162 0.001" pos="-0.253958 -0.65726 0.779362" quat="0.247255 0.54178 0.00891897 0.803281" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0446454 0.018107 0.001" pos="-0.150497 -0.659111 0.739741" quat="0.928298 -0.159469 -0.181624 -0.282571" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.122085 0.0370087 0.001" pos="0.0292983 -0.207449 0.540224" quat="0.929764 0.269576 0.119066 0.220659" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0694306 0.0284612 0.001" pos="0.273412 -0.650675 0.828572" quat="0.697682 -0.215646 -0.268594 -0.628168" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0608275 0.0267843 0.001" pos="0.167696 -0.589855 0.78576" quat="-0.0539952 0.264938 0.262732 0.92621" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0842822 0.0269033 0.001" pos="-0.0216993 -0.387219 0.680211" quat="0.887718 -0.015338 -0.458337 -0.0405959" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0780052 0.0314685 0.001" pos="0.329281 -0.876654 0.720135" quat="0.775385 -0.186839 0.228206 -0.558382" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.060321 0.0200384 0.001" pos="-0.182434 -0.702528 0.707087" quat="0.696965 -0.269553 0.114175 -0.654634" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.124008 0.0495022 0.001" pos="-0.0869105 -0.620691 0.821013" quat="0.898579 0.346005 -0.228143 0.144177" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.119417 0.0401433 0.001" pos="0.283586 -0.696129 0.824977" quat="0.652528 0.132417 -0.442686 0.600584" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0503715 0.0175105 0.001" pos="0.267944 -0.770728 0.743422" quat="0.655797 0.426493 -0.258557 0.56673" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.042355 0.015 0.001" pos="0.317562 -0.556021 0.782895" quat="0.676452 -0.160472 -0.29965 0.653353" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0804131 0.035414 0.001" pos="0.297858 -0.669799 0.750451" quat="0.750392 0.0367402 -0.548531 -0.366981" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.114064 0.039085 0.001" pos="-0.187382 -0.2338 0.637807" quat="0.0867308 0.342126 0.112153 0.928897" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0481042 0.0195959 0.001" pos="-0.301151 -0.747005 0.634043" quat="0.674864 0.117123 0.0540226 -0.726582" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.043212 0.015 0.001" pos="-0.24854 -0.729123 0.678049" quat="0.579931 0.23578 -0.0405131 -0.778746" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0727129 0.0301637 0.001" pos="-0.28225 -0.633272 0.566269" quat="0.0157953 -0.382255 -0.146145 0.91229" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0625581 0.0198934 0.001" pos="-0.3419 -0.578524 0.689071" quat="0.306549 0.289273 0.305922 0.853675" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.047466 0.0165221 0.001" pos="0.308515 -0.729682 0.683374" quat="0.739475 -0.136478 0.30927 -0.582154" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0709678 0.0213446 0.001" pos="0.27179 -0.87595 0.648271" quat="0.73399 -0.284833 0.446247 -0.425432" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0539567 0.0232256 0.001" pos="-0.161614 -0.589317 0.770428" quat="0.790631 0.411444 -0.0803099 0.446281" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0835613 0.0339216 0.001" pos="0.386632 -0.791872 0.686018" quat="0.945434 -0.275174 0.174364 0.00555436" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0820912 0.0338238 0.001" pos="-0.340814 -0.568815 0.666861" quat="0.13096 -0.249813 0.130853 0.950432" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0698178 0.022968 0.001" pos="0.369371 -0.745718 0.68871" quat="0.877012 -0.0982429 0.314495 -0.349701" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.110691 0.0378183 0.001" pos="-0.211816 -0.24236 0.629705" quat="0.0991761 0.342582 -0.0580194 0.932435" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.112988 0.0380803 0.001" pos="-0.318687 -0.675566 0.552262" quat="0.368492 0.26527 0.240576 -0.857886" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0987867 0.0436756 0.001" pos="-0.347949 -0.657777 0.714032" quat="0.31861 0.0915439 -0.231585 -0.91459" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0734089 0.026691 0.001" pos="-0.199768 -0.682412 0.789118" quat="0.772152 -0.409604 -0.438689 -0.208702" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0982686 0.0406139 0.001" pos="-0.203249 -0.22507 0.489016" quat="0.334595 -0.030229 0.661961 0.670029" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0526475 0.0174209 0.001" pos="0.368126 -0.656733 0.765387" quat="0.929021 0.136623 -0.0463338 -0.340746" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0602537 0.0214259 0.001" pos="0.301451 -0.506678 0.783966" quat="0.780932 -0.175928 -0.0137817 0.59917" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0481362 0.0185177 0.001" pos="-0.0477972 -0.320884 0.606946" quat="0.964388 0.0741484 -0.252708 0.0244064" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0815239 0.024549 0.001" pos="-0.0429671 -0.219761 0.577009" quat="0.850809 0.385366 -0.0489517 0.353865" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0937527 0.0282472 0.001" pos="-0.199989 -0.483661 0.697975" quat="0.770616 0.2543 -0.0273569 0.583724" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0861924 0.0270027 0.001" pos="-0.320322 -0.74109 0.572374" quat="0.525538 0.2452 0.354342 -0.733573" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.108151 0.0451721 0.001" pos="0.357968 -0.856081 0.652568" quat="0.870891 0.412656 0.0354031 -0.264594" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.090345 0.0348548 0.001" pos="-0.110032 -0.60297 0.765149" quat="0.812238 -0.497381 -0.303919 -0.0226902" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0471235 0.0192405 0.001" pos="0.234231 -0.82029 0.665698" quat="0.618929 0.00253706 -0.195955 -0.760607" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0714317 0.0307565 0.001" pos="-0.141102 -0.188444 0.568569" quat="0.77409 0.187972 -0.0665887 0.600847" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.050438 0.0164872 0.001" pos="-0.233217 -0.513923 0.712253" quat="0.779352 -0.19268 -0.326239 0.499053" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0743118 0.029113 0.001" pos="0.270947 -0.817238 0.807422" quat="0.197799 -0.448673 0.059232 -0.869517" material="leaf"/>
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
    <body name="avocado" pos="-0.0199686 -0.33785 0.544551" quat="0.998827 0.00240676 0.0483665 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0221524 0.0221524 0.0263626" pos="0 0 -0.00765592" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0157499 0.0157499 0.0239504" pos="0 0 0.0100681" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0320185 -0.000685118 -0.000594249 0.0544107" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000685118 -0.000594249 0.0544107 -0.00274047 -0.00237699 0.076803" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00274047 -0.00237699 0.076803 -0.00616606 -0.00534824 0.0991952" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0425631 0.00161195 0.519896" xyaxes="-0.997792 -0.0664127 0 -0.0048004 0.0721217 0.997384" fovy="69.4"/>
  </worldbody>
</mujoco>
