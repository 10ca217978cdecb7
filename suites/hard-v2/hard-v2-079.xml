<mujoco model="hard-v2-079">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.31566" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.31566 0.0848812 -0.581192 0.452503" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0848812 -0.581192 0.452503 0.17325 -0.569293 0.515592" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.17325 -0.569293 0.515592 0.23756 -0.532556 0.553515" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.17325 -0.569293 0.515592 0.216325 -0.565624 0.572088" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.0848812 -0.581192 0.452503 0.193868 -0.561398 0.501641" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="0.193868 -0.561398 0.501641 0.242434 -0.54498 0.559684" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.193868 -0.561398 0.501641 0.270874 -0.583485 0.528816" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.193868 -0.561398 0.501641 0.241977 -0.509299 0.539863" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0848812 -0.581192 0.452503 0.190413 -0.594834 0.494206" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.190413 -0.594834 0.494206 0.256099 -0.634776 0.500044" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.190413 -0.594834 0.494206 0.262637 -0.620458 0.498944" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.190413 -0.594834 0.494206 0.27503 -0.584509 0.482857" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.31566 0.0260565 -0.443691 0.467644" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.0260565 -0.443691 0.467644 0.0626358 -0.439077 0.573483" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.0626358 -0.439077 0.573483 0.088985 -0.389393 0.617993" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.0626358 -0.439077 0.573483 0.0980106 -0.449201 0.631621" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.0260565 -0.443691 0.467644 0.0463474 -0.34567 0.533693" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.0463474 -0.34567 0.533693 0.0267202 -0.301263 0.575224" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.0463474 -0.34567 0.533693 0.0853632 -0.304548 0.588138" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="0.0260565 -0.443691 0.467644 0.0526779 -0.34846 0.526189" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.0526779 -0.34846 0.526189 0.0695109 -0.30214 0.534543" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.0526779 -0.34846 0.526189 0.0364012 -0.301242 0.570644" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.0526779 -0.34846 0.526189 0.0677876 -0.302023 0.535786" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.31566 -0.0688262 -0.592633 0.495117" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="-0.0688262 -0.592633 0.495117 -0.0792885 -0.643192 0.615376" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="-0.0792885 -0.643192 0.615376 -0.128641 -0.639883 0.705475" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="-0.0792885 -0.643192 0.615376 -0.060928 -0.649802 0.697367" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00848528" fromto="-0.0688262 -0.592633 0.495117 -0.203152 -0.675237 0.563787" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.006" fromto="-0.203152 -0.675237 0.563787 -0.32353 -0.741135 0.554932" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.006" fromto="-0.203152 -0.675237 0.563787 -0.292612 -0.681988 0.641798" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.003" fromto="-0.0682873 -0.647153 0.664503 0.0246473 -0.397962 0.663781" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0431922 0.0182311 0.001" pos="-0.342168 -0.750669 0.500636" quat="-0.0153437 0.582773 -0.161542 -0.796269" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0518362 0.0167647 0.001" pos="0.251146 -0.622647 0.573803" quat="0.867822 0.0859236 -0.0628328 -0.485338" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0825917 0.0272588 0.001" pos="0.107812 -0.280186 0.633741" quat="0.922799 0.119625 -0.329619 0.159635" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0956326 0.0403785 0.001" pos="0.274889 -0.483529 0.467983" quat="0.770813 -0.39786 0.202956 0.454272" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.109982 0.0397194 0.001" pos="0.138879 -0.385432 0.657758" quat="0.854524 -0.130872 -0.320984 -0.38682" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.11343 0.0397293 0.001" pos="0.24142 -0.420579 0.455317" quat="0.713913 -0.215333 0.205055 0.633965" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0694453 0.0299078 0.001" pos="0.0475771 -0.512451 0.636886" quat="0.477064 -0.30303 0.0510451 -0.823394" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.116205 0.0392019 0.001" pos="0.222126 -0.403305 0.474689" quat="0.683612 0.0147225 0.327167 0.652242" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0675011 0.0272123 0.001" pos="-0.32812 -0.721986 0.582897" quat="0.318565 0.174386 0.204367 -0.909032" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0858138 0.038563 0.001" pos="0.278011 -0.701991 0.539788" quat="0.761208 -0.262992 -0.0689431 -0.588766" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0927207 0.0321302 0.001" pos="0.0970662 -0.304387 0.555801" quat="0.742544 0.00290806 0.359422 0.565186" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0555239 0.0238143 0.001" pos="0.0923883 -0.289583 0.605889" quat="0.654079 0.6722 -0.119423 0.325677" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0431569 0.0186633 0.001" pos="-0.111943 -0.643865 0.723666" quat="0.0638533 0.246269 -0.0480347 0.965902" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0609304 0.0240366 0.001" pos="0.144483 -0.396419 0.570284" quat="0.91485 0.346041 0.198526 0.0623907" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.123466 0.05 0.001" pos="0.386085 -0.60104 0.563891" quat="0.936971 -0.151998 -0.294218 -0.111438" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.114299 0.0417448 0.001" pos="0.365073 -0.547379 0.559972" quat="0.917274 -0.187188 -0.339541 0.090997" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.106559 0.0475679 0.001" pos="-0.282089 -0.592744 0.715567" quat="0.36872 0.601472 0.185227 0.684082" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0676847 0.0249949 0.001" pos="-0.321314 -0.607644 0.642457" quat="0.515559 0.112947 0.0961754 0.843915" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.047413 0.0183 0.001" pos="0.0972038 -0.510334 0.638982" quat="0.71149 -0.0176238 -0.09565 -0.695933" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0734245 0.0296058 0.001" pos="-0.376405 -0.685608 0.544673" quat="0.239515 -0.0980666 -0.109577 0.959692" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0493582 0.0201446 0.001" pos="0.0671497 -0.247376 0.572374" quat="0.628726 -0.0345095 0.0680044 0.773879" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0473832 0.015 0.001" pos="-0.182536 -0.611524 0.692215" quat="0.259057 -0.00711319 0.379721 0.88806" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.114121 0.0431735 0.001" pos="0.00450472 -0.293925 0.631299" quat="0.401711 0.123989 0.132457 0.897613" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.122569 0.05 0.001" pos="0.29059 -0.584604 0.669291" quat="0.746893 -0.367274 -0.353393 -0.427053" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.105241 0.0412194 0.001" pos="0.198633 -0.444479 0.631392" quat="0.32391 0.463517 0.00517266 0.824747" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0926976 0.0381885 0.001" pos="0.312693 -0.624452 0.40367" quat="0.848918 -0.108317 0.515438 0.0439223" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0980724 0.0353607 0.001" pos="0.0468547 -0.234093 0.62196" quat="0.568378 0.27706 -0.341009 0.695627" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0557013 0.0191855 0.001" pos="0.21315 -0.473614 0.565829" quat="0.644479 -0.0990486 -0.329541 0.682817" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0576714 0.0257834 0.001" pos="0.30496 -0.597391 0.519522" quat="0.93392 0.255153 -0.0892082 0.233951" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0464015 0.0198342 0.001" pos="0.125081 -0.290743 0.52025" quat="0.9469 -0.274901 0.0888583 0.141117" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0833833 0.0304066 0.001" pos="-0.230531 -0.755965 0.651506" quat="0.719124 0.0941781 -0.483802 -0.489823" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0916555 0.0319469 0.001" pos="-0.0263826 -0.552736 0.720273" quat="0.741704 0.341637 0.0884936 0.570376" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0810347 0.0360749 0.001" pos="0.261563 -0.668795 0.54064" quat="0.760344 0.05859 -0.188993 -0.618648" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.093391 0.0296411 0.001" pos="0.14278 -0.496259 0.595391" quat="0.199684 0.539776 0.345495 0.741216" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0762072 0.0285874 0.001" pos="0.243416 -0.558709 0.631318" quat="0.688658 -0.378174 -0.473839 -0.397758" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0966603 0.0358685 0.001" pos="-0.28506 -0.768571 0.711901" quat="0.584047 -0.43898 -0.0246253 -0.682333" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0717982 0.0258996 0.001" pos="-0.263173 -0.63214 0.695596" quat="0.718285 0.191059 -0.43951 0.504375" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.116541 0.0409631 0.001" pos="-0.015827 -0.202045 0.535759" quat="0.414249 0.0634034 0.126457 0.899103" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0478334 0.0205701 0.001" pos="-0.38002 -0.721125 0.573814" quat="0.204231 0.0936369 -0.312552 0.922948" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.086547 0.0274852 0.001" pos="0.0596009 -0.2763 0.619078" quat="0.586067 0.394037 -0.316188 0.633471" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0958742 0.0427788 0.001" pos="0.235706 -0.436711 0.582609" quat="0.67337 0.127399 -0.0157813 0.728075" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0604128 0.0249116 0.001" pos="-0.309834 -0.614668 0.671096" quat="0.604849 -0.141313 -0.468024 0.628603" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.043124 0.015 0.001" pos="0.267541 -0.579792 0.576905" quat="0.777389 -0.213154 -0.563896 -0.179593" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0522665 0.0230451 0.001" pos="-0.311177 -0.707973 0.580607" quat="0.236584 0.245175 0.0428036 -0.939194" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0602037 0.0247762 0.001" pos="-0.131009 -0.570862 0.67087" quat="0.539012 0.206089 0.215731 0.787689" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.118364 0.0449943 0.001" pos="0.291168 -0.597407 0.360606" quat="0.800049 0.14595 0.562846 -0.147731" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.117174 0.0431431 0.001" pos="-0.355718 -0.763521 0.568778" quat="0.336667 0.220685 -0.0361277 -0.914685" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0774631 0.026523 0.001" pos="0.0278635 -0.624435 0.702058" quat="0.876962 0.459438 0.0416039 0.134624" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0856381 0.0277165 0.001" pos="0.234336 -0.472388 0.556461" quat="0.811144 0.103408 0.0409111 0.574177" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0788449 0.0242399 0.001" pos="0.0650889 -0.239713 0.526479" quat="0.65354 -0.294897 -0.0709483 0.693461" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0721667 0.0269487 0.001" pos="0.303222 -0.559918 0.533097" quat="0.984656 0.0144428 -0.0585561 -0.163753" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0428626 0.015 0.001" pos="0.110539 -0.289106 0.501749" quat="0.936973 -0.0616291 0.293812 0.178768" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.120614 0.05 0.001" pos="0.247153 -0.692173 0.584604" quat="0.798845 -0.140692 -0.0275923 -0.584201" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0468888 0.0153993 0.001" pos="-0.14945 -0.681709 0.652009" quat="0.316879 0.14781 -0.263841 -0.898959" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.124639 0.046493 0.001" pos="-0.0141676 -0.217867 0.588383" quat="0.46289 0.0906528 -0.276179 0.837401" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0932277 0.0341345 0.001" pos="0.08368 -0.309433 0.667654" quat="0.827949 -0.181447 -0.506943 -0.1568" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0487081 0.0204435 0.001" pos="-0.00940454 -0.634708 0.649778" quat="0.926294 -0.366112 -0.0489569 0.0744581" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0503995 0.0215206 0.001" pos="-0.0171375 -0.316104 0.605138" quat="0.250866 -0.16657 -0.52086 -0.798765" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0856439 0.0262526 0.001" pos="-0.292288 -0.770009 0.598765" quat="0.539245 0.0114841 0.0378374 -0.84122" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0955333 0.0417996 0.001" pos="0.328122 -0.656707 0.51361" quat="0.864978 0.352895 -0.245775 -0.258597" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0893597 0.0387876 0.001" pos="0.0433786 -0.647167 0.699401" quat="0.935865 0.351996 -0.00467655 0.0152519" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0566886 0.0212381 0.001" pos="0.228749 -0.464187 0.547925" quat="0.674371 -0.151641 -0.136072 0.709727" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0607418 0.0261659 0.001" pos="0.070362 -0.262233 0.598913" quat="0.697286 0.139321 -0.513425 0.480393" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0897175 0.0310999 0.001" pos="0.0496031 -0.30782 0.57423" quat="0.57638 0.104606 0.399125 0.705368" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.097748 0.0406023 0.001" pos="0.333182 -0.661458 0.424466" quat="0.767038 -0.411747 0.447461 -0.204684" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0436133 0.015 0.001" pos="0.266686 -0.488872 0.493983" quat="0.849073 -0.228854 0.303587 0.366791" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.109316 0.048176 0.001" pos="0.210835 -0.405794 0.636379" quat="0.981917 -0.161001 -0.0626109 -0.0774454" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0918021 0.0390917 0.001" pos="0.206591 -0.468403 0.446145" quat="0.643043 -0.358348 0.0496764 0.674992" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0455508 0.0188683 0.001" pos="0.0881056 -0.300602 0.581764" quat="0.819899 0.220244 -0.416838 0.324816" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0752003 0.0258733 0.001" pos="-0.0688106 -0.604177 0.757924" quat="0.846854 0.291532 -0.291138 0.336281" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.117989 0.0361306 0.001" pos="-0.180393 -0.521585 0.694359" quat="0.495171 -0.174959 -0.305456 0.794287" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0898229 0.0363185 0.001" pos="0.325329 -0.49941 0.514521" quat="0.939594 -0.112094 0.198846 0.255064" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.100596 0.0410909 0.001" pos="-0.0733192 -0.541995 0.731249" quat="0.66975 0.0759981 -0.190768 0.713629" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.051587 0.0160092 0.001" pos="-0.35531 -0.782871 0.595943" quat="0.408364 -0.307571 -0.112356 -0.852065" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.072022 0.0220519 0.001" pos="0.304524 -0.661275 0.563381" quat="0.84862 0.143242 -0.469552 -0.197097" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0684579 0.030096 0.001" pos="0.0329409 -0.248097 0.484389" quat="0.426932 -0.338799 0.0483448 0.837023" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0541749 0.0218331 0.001" pos="0.24285 -0.500555 0.469309" quat="0.620283 -0.577495 0.0596437 0.527438" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.060062 0.019191 0.001" pos="0.0699393 -0.237548 0.549372" quat="0.846674 -0.0809015 0.118397 0.512425" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0628833 0.0253376 0.001" pos="-0.301323 -0.799439 0.567796" quat="0.645246 0.117742 -0.234698 -0.717434" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0909158 0.0333687 0.001" pos="-0.0335269 -0.635588 0.739539" quat="0.892503 -0.192771 -0.403926 -0.0558645" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0921012 0.0400111 0.001" pos="-0.118808 -0.539818 0.740357" quat="0.72676 0.111296 -0.135786 0.664075" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0457878 0.0203743 0.001" pos="-0.3611 -0.765659 0.595946" quat="0.283197 -0.332822 -0.148733 -0.887078" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0698422 0.0310958 0.001" pos="0.315759 -0.537795 0.481212" quat="0.928605 -0.00594807 0.263263 0.26144" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.116231 0.0460659 0.001" pos="0.213893 -0.36602 0.585233" quat="0.974626 -0.161288 0.109937 0.109563" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.114785 0.0498729 0.001" pos="0.361521 -0.552543 0.50864" quat="0.959744 -0.194095 0.202744 0.0106447" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0516605 0.0223094 0.001" pos="0.0169943 -0.27886 0.521436" quat="0.420735 -0.0603907 0.0157963 0.905034" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0916308 0.0341923 0.001" pos="0.33751 -0.598783 0.441335" quat="0.88505 0.313739 0.336376 0.0714575" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.10053 0.0438299 0.001" pos="-0.0764085 -0.286704 0.563082" quat="0.0789026 -0.0164757 0.0241241 0.996454" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0551611 0.0168617 0.001" pos="0.0936225 -0.277959 0.600363" quat="0.928714 0.193373 -0.200217 0.24497" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.102042 0.0371309 0.001" pos="0.225606 -0.453438 0.60342" quat="0.731948 -0.0741313 -0.249501 0.629687" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.12379 0.05 0.001" pos="-0.048568 -0.518649 0.737795" quat="0.735089 -0.0857857 -0.288398 0.607545" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0455907 0.015 0.001" pos="-0.323855 -0.786737 0.51729" quat="0.667354 -0.167014 0.577961 -0.438983" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.103997 0.0438827 0.001" pos="0.00368938 -0.232502 0.475054" quat="0.352001 -0.352511 -0.175195 0.849198" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0610603 0.0222164 0.001" pos="0.296525 -0.501072 0.529165" quat="0.882772 -0.276211 0.113817 0.362584" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0871063 0.0384654 0.001" pos="0.255497 -0.736828 0.496745" quat="0.487818 -0.509005 0.527601 -0.473904" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0838461 0.0334256 0.001" pos="0.199951 -0.489146 0.629314" quat="0.421161 0.328218 -0.195156 0.822685" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0884746 0.0380288 0.001" pos="-0.297814 -0.739024 0.542438" quat="0.36304 0.146693 0.18601 -0.901157" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0512344 0.0189756 0.001" pos="0.0645266 -0.263614 0.480896" quat="0.620628 -0.277838 0.368826 0.633715" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.120709 0.05 0.001" pos="-0.403568 -0.709127 0.569024" quat="0.193952 0.225593 0.327034 -0.896961" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.043248 0.015 0.001" pos="-0.311184 -0.75815 0.592748" quat="0.431874 -0.292779 -0.122462 -0.844256" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.110213 0.0462207 0.001" pos="0.283014 -0.734621 0.456704" quat="0.771809 0.0214763 0.200505 -0.603031" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.053098 0.019736 0.001" pos="0.284384 -0.516861 0.506626" quat="0.746814 0.534852 0.377747 -0.116231" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0965991 0.0307597 0.001" pos="0.0956749 -0.371874 0.667173" quat="0.721808 -0.27228 -0.397897 -0.496523" material="leaf"/>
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
    <geom name="spare_181" type="sphere" size="0.001" pos="231 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_182" type="sphere" size="0.001" pos="232 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_183" type="sphere" size="0.001" pos="233 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_184" type="sphere" size="0.001" pos="234 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_185" type="sphere" size="0.001" pos="235 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_186" type="sphere" size="0.001" pos="236 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="0.00540021 -0.377904 0.562436" quat="0.999161 0.0235015 0.0335513 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0193377 0.0193377 0.0207531" pos="0 0 -0.00472995" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0147281 0.0147281 0.0192628" pos="0 0 0.00622021" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.023483 0.00137525 -0.00169398 0.0500678" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00137525 -0.00169398 0.0500678 0.00550101 -0.00677593 0.0766526" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00550101 -0.00677593 0.0766526 0.0123773 -0.0152458 0.103237" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0189696 -0.0307014 0.532285" xyaxes="-0.999879 0.015587 0 0.00201465 0.129236 0.991612" fovy="69.4"/>
  </worldbody>
</mujoco>
