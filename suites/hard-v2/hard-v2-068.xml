<mujoco model="hard-v2-068">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.313328" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.313328 -0.058593 -0.521237 0.503215" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.058593 -0.521237 0.503215 -0.0772321 -0.472802 0.634345" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.0772321 -0.472802 0.634345 -0.0446365 -0.443352 0.734904" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.0772321 -0.472802 0.634345 -0.104783 -0.4114 0.709171" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.0772321 -0.472802 0.634345 -0.0744585 -0.406032 0.716522" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.058593 -0.521237 0.503215 -0.0610548 -0.474658 0.646036" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0610548 -0.474658 0.646036 -0.0709541 -0.482846 0.742542" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.0610548 -0.474658 0.646036 -0.108775 -0.465229 0.753626" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.058593 -0.521237 0.503215 -0.126259 -0.567439 0.629227" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.126259 -0.567439 0.629227 -0.147567 -0.607484 0.712335" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.126259 -0.567439 0.629227 -0.176503 -0.62084 0.692065" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.126259 -0.567439 0.629227 -0.208721 -0.576505 0.711043" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.313328 -0.00087506 -0.639904 0.565233" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.00087506 -0.639904 0.565233 -0.0671371 -0.697164 0.754998" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.0671371 -0.697164 0.754998 -0.119617 -0.761249 0.848446" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.0671371 -0.697164 0.754998 -0.0884255 -0.779176 0.835877" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.0671371 -0.697164 0.754998 -0.0958539 -0.771181 0.842872" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.00087506 -0.639904 0.565233 0.0357233 -0.705109 0.772935" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.0357233 -0.705109 0.772935 0.00766519 -0.748746 0.870233" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.0357233 -0.705109 0.772935 0.0830116 -0.757672 0.85931" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.00087506 -0.639904 0.565233 -0.0687069 -0.782327 0.662578" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.0687069 -0.782327 0.662578 -0.15583 -0.850282 0.71248" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.0687069 -0.782327 0.662578 -0.106763 -0.865864 0.69079" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.313328 0.134627 -0.550746 0.531036" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="0.134627 -0.550746 0.531036 0.27321 -0.61894 0.648787" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.27321 -0.61894 0.648787 0.314976 -0.696115 0.750024" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.27321 -0.61894 0.648787 0.352492 -0.608731 0.734513" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.27321 -0.61894 0.648787 0.376723 -0.698673 0.711562" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00848528" fromto="0.134627 -0.550746 0.531036 0.222389 -0.497797 0.653841" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.006" fromto="0.222389 -0.497797 0.653841 0.259616 -0.497364 0.742905" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.006" fromto="0.222389 -0.497797 0.653841 0.266065 -0.430223 0.725049" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.012" fromto="0.01 -0.5 0.313328 0.078464 -0.450137 0.539405" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00848528" fromto="0.078464 -0.450137 0.539405 0.191279 -0.364514 0.642936" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.006" fromto="0.191279 -0.364514 0.642936 0.26641 -0.34863 0.725409" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.006" fromto="0.191279 -0.364514 0.642936 0.256598 -0.261649 0.683051" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00848528" fromto="0.078464 -0.450137 0.539405 0.197079 -0.390972 0.627499" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.006" fromto="0.197079 -0.390972 0.627499 0.288417 -0.386196 0.660064" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.006" fromto="0.197079 -0.390972 0.627499 0.291985 -0.374256 0.65067" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.012" fromto="0.01 -0.5 0.313328 -0.0404011 -0.438969 0.466821" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.0069282" fromto="-0.0404011 -0.438969 0.466821 -0.0905609 -0.342329 0.535577" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="-0.0905609 -0.342329 0.535577 -0.136994 -0.275397 0.556826" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="-0.0905609 -0.342329 0.535577 -0.149139 -0.301133 0.56631" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.0069282" fromto="-0.0404011 -0.438969 0.466821 -0.0761943 -0.412392 0.587779" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.004" fromto="-0.0761943 -0.412392 0.587779 -0.134997 -0.381044 0.645586" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.004" fromto="-0.0761943 -0.412392 0.587779 -0.127591 -0.411781 0.655029" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.004" fromto="-0.0761943 -0.412392 0.587779 -0.105217 -0.425575 0.67281" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.0069282" fromto="-0.0404011 -0.438969 0.466821 -0.0627122 -0.329605 0.540936" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.004" fromto="-0.0627122 -0.329605 0.540936 -0.0894237 -0.251176 0.561835" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.004" fromto="-0.0627122 -0.329605 0.540936 -0.0703194 -0.231917 0.545735" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.004" fromto="-0.0627122 -0.329605 0.540936 -0.0730561 -0.284426 0.619439" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.003" fromto="-0.0759909 -0.442922 0.67112 -0.005152 -0.363452 0.604158" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.098634 0.0302112 0.001" pos="-0.163106 -0.197714 0.502584" quat="0.26719 -0.125011 0.270766 0.916334" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.053415 0.0207771 0.001" pos="-0.0651285 -0.838279 0.810485" quat="0.81868 0.00504544 0.223412 -0.528985" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0809078 0.0243798 0.001" pos="0.39811 -0.635852 0.630017" quat="0.969029 -0.0249654 0.231206 0.0830916" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0927695 0.0358753 0.001" pos="-0.115904 -0.331823 0.656735" quat="0.555387 -0.0530439 0.233816 0.79628" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0962843 0.0380917 0.001" pos="0.182504 -0.381774 0.664601" quat="0.49657 0.152727 0.314121 0.79462" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.106154 0.036924 0.001" pos="0.266462 -0.442312 0.799565" quat="0.578614 -0.422124 -0.0450793 -0.696409" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.120772 0.0365029 0.001" pos="-0.0169483 -0.349776 0.600354" quat="0.814997 -0.236985 0.0597268 0.525405" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0648818 0.0264666 0.001" pos="-0.173887 -0.393055 0.657539" quat="0.191999 0.00153667 -0.0025468 0.981391" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.109348 0.0478375 0.001" pos="-0.0521157 -0.453378 0.806455" quat="0.789247 -0.263292 -0.458877 -0.311766" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0709405 0.0290892 0.001" pos="-0.219008 -0.679368 0.645659" quat="0.499626 0.0555067 0.459008 -0.732533" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0651525 0.0244716 0.001" pos="-0.134216 -0.242192 0.59617" quat="0.328116 -0.0430703 0.112068 0.936977" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0629792 0.0241768 0.001" pos="-0.0442145 -0.45206 0.713529" quat="0.943687 0.0244541 -0.281146 -0.172669" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.120373 0.0403404 0.001" pos="0.381911 -0.463679 0.681393" quat="0.839125 -0.541595 0.0488573 0.0125644" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.124944 0.0387986 0.001" pos="-0.222006 -0.545109 0.743891" quat="0.294587 -0.0481131 0.221148 -0.928438" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.123565 0.0431534 0.001" pos="-0.272875 -0.346196 0.523195" quat="0.228962 0.0329278 0.565651 -0.791537" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0882425 0.0300824 0.001" pos="-0.0811963 -0.449239 0.739311" quat="0.735242 -0.429078 -0.306709 -0.425725" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.103321 0.0349754 0.001" pos="0.196552 -0.362613 0.807141" quat="-0.0254177 -0.5564 0.103786 -0.824015" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.105714 0.0465621 0.001" pos="0.200508 -0.23785 0.579588" quat="0.573228 -0.345454 0.11181 0.734554" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.103074 0.034051 0.001" pos="-0.215056 -0.415921 0.641123" quat="0.0102532 -0.0452105 -0.364541 0.930033" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0653405 0.0198649 0.001" pos="0.261769 -0.272464 0.724903" quat="0.736869 0.0807839 -0.0390329 0.670056" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0671581 0.0283439 0.001" pos="0.315096 -0.42341 0.728279" quat="0.740299 -0.338119 -0.348381 -0.465042" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0745127 0.0232047 0.001" pos="-0.176111 -0.783703 0.848672" quat="0.0298804 -0.0829566 0.0595508 -0.994323" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0525425 0.0210925 0.001" pos="-0.0904268 -0.916084 0.648681" quat="0.774268 0.146423 0.301031 -0.537075" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0657145 0.0241381 0.001" pos="-0.0701729 -0.844257 0.820173" quat="0.798077 -0.148858 0.272503 -0.516388" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.121604 0.0379457 0.001" pos="-0.187382 -0.320597 0.68538" quat="0.422593 -0.0772381 -0.362038 0.827271" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0836591 0.0366538 0.001" pos="-0.048115 -0.195161 0.498635" quat="0.789859 -0.249295 0.219708 0.515464" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0516301 0.0232228 0.001" pos="-0.104689 -0.580431 0.752133" quat="0.898824 -0.019414 -0.394944 0.189097" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.123379 0.05 0.001" pos="-0.00383214 -0.165912 0.601794" quat="0.838437 -0.217138 -0.0526963 0.49709" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0877012 0.0364885 0.001" pos="-0.0672616 -0.946133 0.64035" quat="0.812651 0.178634 0.187417 -0.522076" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0693258 0.0262149 0.001" pos="0.238844 -0.421202 0.743344" quat="0.110307 -0.71466 0.468676 -0.507382" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.104914 0.0343247 0.001" pos="-0.17488 -0.330386 0.645933" quat="0.212256 -0.136381 -0.366145 -0.895704" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0890812 0.0270115 0.001" pos="-0.200085 -0.811679 0.805848" quat="0.24614 0.229898 -0.0469479 -0.940403" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0977827 0.033301 0.001" pos="0.0284201 -0.244078 0.641053" quat="0.963083 0.139953 -0.0905204 0.211402" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.113404 0.041617 0.001" pos="0.214958 -0.744364 0.81449" quat="0.177943 -0.280836 0.073238 -0.940268" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0561281 0.022154 0.001" pos="-0.160342 -0.505391 0.672314" quat="0.544083 0.290563 0.0803662 0.782999" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.063776 0.0283608 0.001" pos="-0.111031 -0.472082 0.702937" quat="0.721123 -0.291699 -0.17787 -0.602706" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0498535 0.0158616 0.001" pos="-0.0440767 -0.786281 0.878887" quat="0.939811 -0.126261 -0.273864 -0.160663" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.100159 0.0319545 0.001" pos="-0.196229 -0.79557 0.802937" quat="0.173379 0.0987547 0.0116906 -0.979822" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.102475 0.0352327 0.001" pos="-0.132385 -0.839273 0.779134" quat="0.269232 -0.472743 -0.253865 -0.799738" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0971509 0.0424419 0.001" pos="0.32633 -0.678436 0.81357" quat="0.492514 -0.413607 -0.151808 -0.750542" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0463729 0.015 0.001" pos="-0.145621 -0.503012 0.720964" quat="0.292021 -0.0722276 0.291696 -0.907976" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.06534 0.0232741 0.001" pos="0.0614718 -0.829921 0.840553" quat="0.5768 0.25763 -0.232778 -0.73942" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.118522 0.0483309 0.001" pos="-0.120915 -0.782044 0.856571" quat="0.123905 0.0561752 -0.0359465 -0.99005" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0627788 0.0272274 0.001" pos="-0.173354 -0.399011 0.682097" quat="0.163645 -0.0631858 0.221423 0.95927" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0472408 0.0171323 0.001" pos="0.318117 -0.264493 0.674034" quat="0.886241 0.456919 0.054073 -0.0536517" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0842522 0.0263714 0.001" pos="-0.077869 -0.189071 0.592321" quat="0.635112 -0.269047 -0.0892832 0.718522" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0684311 0.0219175 0.001" pos="0.231653 -0.358158 0.707952" quat="0.528639 -0.172112 -0.121142 0.82234" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0969474 0.0327147 0.001" pos="-0.11817 -0.365159 0.703125" quat="0.499073 0.0454191 -0.129565 0.855615" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0997115 0.0385055 0.001" pos="0.333965 -0.281291 0.668949" quat="0.664709 0.506653 0.2948 0.463204" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0832989 0.0295448 0.001" pos="-0.107764 -0.407595 0.729309" quat="0.708653 0.281189 -0.638394 0.105811" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0848848 0.0362702 0.001" pos="-0.077568 -0.922109 0.620721" quat="0.76695 0.137033 0.323541 -0.536964" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.100778 0.0443657 0.001" pos="-0.160865 -0.329399 0.655094" quat="0.445464 0.0452693 -0.127605 0.885002" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0823054 0.0275028 0.001" pos="-0.0833494 -0.772623 0.852752" quat="0.144323 0.0426844 0.0990334 -0.983637" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0770678 0.0281565 0.001" pos="0.0082067 -0.450808 0.776513" quat="0.91277 0.31049 -0.126501 0.233332" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0840527 0.036711 0.001" pos="0.264297 -0.355806 0.665813" quat="0.510033 -0.524657 -0.219303 0.645374" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0488042 0.0156454 0.001" pos="-0.18022 -0.388666 0.629789" quat="0.224052 -0.125817 0.229847 0.938691" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0408844 0.015 0.001" pos="0.260689 -0.259821 0.731628" quat="0.711629 0.309066 -0.500029 0.384751" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0871702 0.0301563 0.001" pos="0.320837 -0.304538 0.712214" quat="0.789919 0.18625 -0.19307 0.551419" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0652517 0.0207004 0.001" pos="0.24619 -0.278199 0.745429" quat="0.563469 0.356975 0.10756 0.737226" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0631875 0.0237378 0.001" pos="-0.146607 -0.296861 0.61017" quat="-0.0149013 0.0951357 0.250561 0.9633" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.123016 0.05 0.001" pos="-0.281815 -0.794857 0.70227" quat="0.201602 -0.0542376 -0.0787761 0.974787" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0752793 0.0315435 0.001" pos="-0.139969 -0.211928 0.555888" quat="0.741569 -0.0293453 0.0513878 0.668262" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0518705 0.0174324 0.001" pos="-0.0592231 -0.46582 0.798525" quat="0.924755 -0.123831 -0.356011 -0.0524494" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0458309 0.015835 0.001" pos="-0.112075 -0.405525 0.764801" quat="0.589486 0.354091 0.252961 0.680541" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0860076 0.027585 0.001" pos="-0.0987492 -0.866038 0.785369" quat="0.653174 0.149198 0.220886 -0.70874" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0648668 0.0279024 0.001" pos="-0.104525 -0.846748 0.759615" quat="0.60901 -0.408892 -0.366517 -0.572345" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0431964 0.015 0.001" pos="-0.115862 -0.514525 0.726694" quat="0.306144 -0.0328592 -0.0699406 -0.948844" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0744904 0.0244319 0.001" pos="-0.285673 -0.554016 0.67128" quat="0.17295 -0.200355 0.18912 0.945611" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0948931 0.0332704 0.001" pos="0.475797 -0.667767 0.677011" quat="0.975389 0.0632087 0.166711 0.129724" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0882063 0.0330932 0.001" pos="-0.172919 -0.491366 0.756039" quat="0.0573233 -0.0522475 -0.264613 -0.96123" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.058902 0.0194787 0.001" pos="-0.00855336 -0.409804 0.749745" quat="0.954668 0.185756 -0.231876 0.0183862" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0880277 0.0339148 0.001" pos="0.27644 -0.478045 0.634179" quat="0.80519 -0.328 0.200838 -0.451386" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.122982 0.0381887 0.001" pos="-0.0579737 -0.211037 0.420695" quat="0.553858 -0.475848 0.263252 0.630482" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0559167 0.0222226 0.001" pos="-0.201207 -0.306233 0.521093" quat="-0.00824518 0.319852 -0.0696774 -0.944866" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0835484 0.0361144 0.001" pos="0.384488 -0.715531 0.68674" quat="0.957829 0.0375926 0.158476 -0.236719" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0742283 0.0320491 0.001" pos="-0.183402 -0.360657 0.614153" quat="0.319136 -0.102772 0.109531 0.935731" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0435537 0.017726 0.001" pos="-0.0225679 -0.499342 0.681389" quat="0.928446 -0.111516 -0.084522 -0.344105" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0897363 0.0296778 0.001" pos="0.297171 -0.479004 0.646094" quat="0.825825 0.263578 -0.160419 -0.472022" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.100262 0.0301307 0.001" pos="0.335338 -0.442732 0.718105" quat="0.863936 0.151166 -0.406369 -0.256179" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.101552 0.0352494 0.001" pos="0.195266 -0.768972 0.83112" quat="0.801939 -0.583277 0.125929 0.0287139" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0452996 0.0150242 0.001" pos="-0.22031 -0.554738 0.645334" quat="0.152739 -0.222776 0.0132299 0.962739" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0825518 0.0329632 0.001" pos="0.225612 -0.417311 0.787082" quat="0.560438 0.107801 -0.253807 0.780942" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.115646 0.0396708 0.001" pos="-0.0175136 -0.216652 0.439797" quat="0.829447 0.000398421 0.478209 0.288675" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0813362 0.033998 0.001" pos="-0.241697 -0.622511 0.705807" quat="0.0860166 -0.0163785 0.396205 -0.913977" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0871675 0.0318588 0.001" pos="0.437436 -0.661514 0.647366" quat="0.962351 -0.113198 0.22511 0.101939" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0414468 0.0175459 0.001" pos="-0.123584 -0.261592 0.507088" quat="0.644306 -0.243692 0.338982 0.640762" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0744853 0.0244931 0.001" pos="-0.116515 -0.681437 0.877474" quat="0.484311 0.391085 -0.201576 0.756215" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.104299 0.0377543 0.001" pos="-0.206555 -0.398931 0.658668" quat="0.145426 -0.103081 -0.0203112 0.983775" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.101681 0.0319558 0.001" pos="-0.199146 -0.732886 0.837671" quat="0.034682 0.116726 0.176165 0.9768" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0494422 0.016343 0.001" pos="0.00728793 -0.412393 0.7171" quat="0.957566 -0.0653408 0.066614 0.272692" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0544845 0.0198172 0.001" pos="-0.149913 -0.87892 0.775512" quat="0.723554 -0.13801 -0.552433 -0.390181" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0703047 0.0211343 0.001" pos="0.294971 -0.306093 0.619023" quat="0.921703 0.28135 0.266561 -0.0158305" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.093766 0.0328409 0.001" pos="-0.124612 -0.357785 0.615879" quat="0.426862 -0.388587 -0.197751 0.792265" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0437422 0.0161722 0.001" pos="0.281723 -0.399938 0.749567" quat="0.770235 0.192561 -0.384675 -0.470832" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0860653 0.0358225 0.001" pos="0.380847 -0.682743 0.668924" quat="0.594492 0.709646 -0.217561 -0.309272" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0848076 0.0376539 0.001" pos="-0.0395481 -0.42691 0.81446" quat="0.715855 0.578232 -0.12655 0.370384" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0678694 0.0270554 0.001" pos="-0.0554411 -0.929457 0.704552" quat="0.896596 0.0759563 -0.127949 -0.417104" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0974032 0.04337 0.001" pos="-0.208542 -0.848855 0.693687" quat="0.0188345 -0.04759 0.0750333 -0.995867" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0739786 0.0240582 0.001" pos="-0.0635534 -0.366123 0.684839" quat="0.719109 0.425057 -0.233688 0.497592" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.06776 0.0291837 0.001" pos="-0.270949 -0.587362 0.661531" quat="0.177627 0.197979 0.418301 -0.868491" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0733549 0.0238688 0.001" pos="-0.0621923 -0.779615 0.831315" quat="0.25871 -0.00136096 0.350115 -0.90027" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0996241 0.0365923 0.001" pos="-0.203068 -0.825558 0.813949" quat="0.326414 0.432894 -0.332677 0.771611" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.100589 0.041433 0.001" pos="0.358525 -0.475351 0.777732" quat="0.84155 -0.437885 -0.118119 -0.293425" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.110118 0.0363059 0.001" pos="-0.131584 -0.854415 0.792122" quat="0.00656995 -0.574523 0.181323 -0.798124" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0689887 0.0250329 0.001" pos="-0.128865 -0.344676 0.698369" quat="0.415505 -0.0588617 0.132889 0.897904" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.064731 0.0275269 0.001" pos="-0.128695 -0.484414 0.687896" quat="0.55067 -0.435706 0.172306 -0.690821" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0595878 0.0230787 0.001" pos="0.331608 -0.596683 0.705405" quat="0.698831 0.567115 -0.136409 0.414015" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0923139 0.0286927 0.001" pos="0.210909 -0.400548 0.7875" quat="0.489561 -0.36493 -0.359737 -0.705511" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.109601 0.0464036 0.001" pos="-0.26287 -0.554426 0.750942" quat="0.373943 0.0971976 -0.434146 0.813779" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.110598 0.033779 0.001" pos="-0.222799 -0.464442 0.59989" quat="0.178975 0.20579 -0.197023 -0.941701" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0975758 0.0345603 0.001" pos="0.432605 -0.615733 0.679087" quat="0.976073 0.0182949 0.0245284 0.215277" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.076364 0.0266439 0.001" pos="-0.0174235 -0.492663 0.753173" quat="0.771785 0.503839 -0.377286 0.0902788" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.119901 0.0445346 0.001" pos="-0.179823 -0.459978 0.759697" quat="0.159263 -0.298523 -0.221744 -0.914521" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0674924 0.0233083 0.001" pos="-0.139319 -0.49881 0.664534" quat="0.480386 -0.224672 0.384346 -0.755665" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0679004 0.0206798 0.001" pos="0.351943 -0.754568 0.707743" quat="0.847439 0.144771 0.172596 -0.480728" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0948065 0.0346297 0.001" pos="-0.108831 -0.200131 0.469903" quat="0.506248 -0.377654 0.263208 0.729254" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0792272 0.0249145 0.001" pos="0.267547 -0.43921 0.702648" quat="0.838348 -0.123193 -0.0558825 -0.528084" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.101208 0.0410412 0.001" pos="-0.175112 -0.335582 0.693434" quat="0.365009 -0.252619 -0.67153 0.593296" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0644226 0.0282083 0.001" pos="0.390262 -0.539735 0.723517" quat="0.843181 -0.163785 -0.0173148 0.511781" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0629037 0.0225199 0.001" pos="0.277458 -0.668892 0.806642" quat="0.381214 0.380515 -0.421702 0.729419" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.108952 0.0345684 0.001" pos="0.197372 -0.713018 0.869379" quat="0.982613 0.0154136 -0.0468102 0.179007" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0994602 0.0434754 0.001" pos="-0.184471 -0.750694 0.881259" quat="-0.0179537 0.262653 0.371306 0.890406" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0470991 0.0195832 0.001" pos="0.384297 -0.670424 0.756281" quat="0.830301 0.0893855 -0.511491 0.202456" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0465569 0.0190868 0.001" pos="-0.196567 -0.591081 0.742075" quat="0.0761144 0.575527 0.32105 0.748266" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0451844 0.0194879 0.001" pos="-0.161926 -0.788391 0.708737" quat="0.273433 0.142817 -0.136515 0.941383" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0513008 0.0166512 0.001" pos="-0.192762 -0.623954 0.751689" quat="0.765671 0.0841777 -0.481334 -0.418306" material="leaf"/>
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
    <body name="avocado" pos="-0.0073677 -0.342664 0.520382" quat="0.995042 0.0271923 -0.0956708 0">
      <geom name="avocado_body" type="ellipsoid" size="0.018319 0.018319 0.0245859" pos="0 0 -0.00562971" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0139356 0.0139356 0.0228121" pos="0 0 0.00740345" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0282156 0.00202598 -0.00180397 0.0464178" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00202598 -0.00180397 0.0464178 0.00810391 -0.00721587 0.0646201" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00810391 -0.00721587 0.0646201 0.0182338 -0.0162357 0.0828223" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0331665 0.0271572 0.519968" xyaxes="-0.999316 -0.0369722 0 0.000846022 -0.022867 0.999738" fovy="69.4"/>
  </worldbody>
</mujoco>
