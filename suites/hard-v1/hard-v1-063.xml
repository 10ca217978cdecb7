<mujoco model="hard-v1-063">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.341189" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.341189 0.153394 -0.54767 0.595524" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.153394 -0.54767 0.595524 0.157828 -0.499397 0.775369" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.157828 -0.499397 0.775369 0.121684 -0.44677 0.871515" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.157828 -0.499397 0.775369 0.206846 -0.516097 0.910789" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.157828 -0.499397 0.775369 0.179996 -0.436697 0.847796" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.153394 -0.54767 0.595524 0.162908 -0.580594 0.775029" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.162908 -0.580594 0.775029 0.153341 -0.552841 0.906646" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.162908 -0.580594 0.775029 0.155448 -0.547149 0.898922" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.153394 -0.54767 0.595524 0.202683 -0.453331 0.74493" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.202683 -0.453331 0.74493 0.192559 -0.419321 0.821903" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.202683 -0.453331 0.74493 0.24177 -0.410577 0.789521" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.202683 -0.453331 0.74493 0.265378 -0.419307 0.792012" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.341189 0.0097628 -0.489599 0.545388" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="0.0097628 -0.489599 0.545388 0.0117137 -0.373976 0.64481" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.0117137 -0.373976 0.64481 0.00703321 -0.333299 0.66103" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="0.0117137 -0.373976 0.64481 -0.00403266 -0.333762 0.662894" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="0.0097628 -0.489599 0.545388 0.0508248 -0.421514 0.656209" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.0508248 -0.421514 0.656209 0.0855556 -0.343524 0.692782" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.0508248 -0.421514 0.656209 0.0971366 -0.364062 0.714122" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.0508248 -0.421514 0.656209 0.0305302 -0.376011 0.752579" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.341189 -0.0963121 -0.51592 0.562831" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="-0.0963121 -0.51592 0.562831 -0.233056 -0.498402 0.65944" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="-0.233056 -0.498402 0.65944 -0.345132 -0.497091 0.676653" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="-0.233056 -0.498402 0.65944 -0.326604 -0.449916 0.696501" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="-0.0963121 -0.51592 0.562831 -0.215305 -0.568569 0.692699" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.215305 -0.568569 0.692699 -0.270769 -0.55778 0.80255" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.215305 -0.568569 0.692699 -0.262979 -0.620357 0.802413" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.215305 -0.568569 0.692699 -0.271805 -0.608959 0.814959" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.341189 -0.0547791 -0.600347 0.465461" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00848528" fromto="-0.0547791 -0.600347 0.465461 -0.107799 -0.579325 0.590652" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.107799 -0.579325 0.590652 -0.143048 -0.59982 0.681812" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.107799 -0.579325 0.590652 -0.109583 -0.545667 0.686693" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.107799 -0.579325 0.590652 -0.137078 -0.600416 0.667041" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00848528" fromto="-0.0547791 -0.600347 0.465461 -0.123095 -0.575803 0.550274" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="-0.123095 -0.575803 0.550274 -0.175741 -0.583875 0.592533" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="-0.123095 -0.575803 0.550274 -0.183057 -0.574756 0.59067" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="-0.123095 -0.575803 0.550274 -0.149502 -0.551916 0.616002" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.012" fromto="0.01 -0.5 0.341189 0.0880773 -0.710963 0.544843" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.0069282" fromto="0.0880773 -0.710963 0.544843 0.258174 -0.8549 0.618183" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.258174 -0.8549 0.618183 0.299512 -0.980425 0.662992" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="0.258174 -0.8549 0.618183 0.40287 -0.866289 0.713889" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.0069282" fromto="0.0880773 -0.710963 0.544843 0.173327 -0.757423 0.725356" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="0.173327 -0.757423 0.725356 0.272354 -0.733567 0.84706" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="0.173327 -0.757423 0.725356 0.279482 -0.7991 0.80552" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.0069282" fromto="0.0880773 -0.710963 0.544843 0.202736 -0.860389 0.61547" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.004" fromto="0.202736 -0.860389 0.61547 0.324943 -0.943879 0.639097" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.004" fromto="0.202736 -0.860389 0.61547 0.288324 -0.955563 0.612047" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.004" fromto="0.202736 -0.860389 0.61547 0.262042 -0.926922 0.715022" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.003" fromto="0.0111815 -0.369351 0.646654 0.0242705 -0.368571 0.648474" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0459337 0.0181722 0.001" pos="-0.209519 -0.593347 0.545864" quat="0.191886 0.252306 0.301497 -0.899234" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.114241 0.0386677 0.001" pos="0.35335 -0.870386 0.72936" quat="0.739755 0.503334 0.084885 -0.43842" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.110243 0.0485557 0.001" pos="-0.0352917 -0.641522 0.698992" quat="0.885708 -0.0900226 -0.260947 -0.37326" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.090758 0.0361683 0.001" pos="0.368751 -0.783937 0.750982" quat="0.886483 0.369911 0.275898 -0.0345445" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0614915 0.0200372 0.001" pos="-0.342572 -0.434047 0.650022" quat="0.501231 0.0665794 0.370782 0.779009" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0693408 0.0259931 0.001" pos="0.282644 -1.01325 0.738831" quat="0.27157 -0.571182 -0.0273895 -0.774113" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.124764 0.044653 0.001" pos="0.0178026 -0.571062 0.738289" quat="0.95031 -0.229405 -0.161729 -0.134643" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.124374 0.0461204 0.001" pos="0.339335 -0.744276 0.716305" quat="0.854395 -0.476096 0.174625 0.11335" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0689966 0.024075 0.001" pos="-0.320429 -0.368712 0.702462" quat="0.68438 0.201607 0.134663 0.687637" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.086113 0.0265783 0.001" pos="-0.338562 -0.545319 0.677216" quat="0.290461 0.114407 -0.466137 -0.827804" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.112745 0.0362084 0.001" pos="0.223315 -1.04099 0.687554" quat="0.615332 0.0442864 0.0303474 -0.786437" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0457783 0.017885 0.001" pos="0.296932 -0.945602 0.654815" quat="0.899141 -0.0663718 -0.363191 -0.235018" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0779506 0.0291848 0.001" pos="0.381892 -0.801463 0.760626" quat="0.714683 0.223268 -0.333321 0.572955" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0910937 0.0340318 0.001" pos="0.127545 -0.573653 0.938591" quat="0.286594 -0.288285 0.0823786 -0.909928" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.117285 0.0469364 0.001" pos="-0.250232 -0.536437 0.668293" quat="0.242393 0.0143829 -0.106006 0.964262" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.121685 0.0411775 0.001" pos="0.253422 -0.732615 0.90354" quat="0.513848 0.525281 -0.253525 0.629099" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0808723 0.0335022 0.001" pos="-0.211867 -0.631046 0.523786" quat="0.228643 0.322851 -0.279212 -0.874946" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0653425 0.020396 0.001" pos="-0.370458 -0.451546 0.621885" quat="0.391231 -0.311956 0.15601 0.851635" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.124178 0.0415079 0.001" pos="0.200676 -0.483123 0.980186" quat="0.738487 -0.488278 -0.28648 -0.366265" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0529622 0.0236232 0.001" pos="0.405081 -0.834288 0.773805" quat="0.468161 0.545066 -0.151161 0.67888" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0805788 0.0326089 0.001" pos="0.296899 -0.537039 0.892611" quat="0.978806 -0.157625 0.0804096 -0.103086" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0640622 0.0250273 0.001" pos="-0.172422 -0.641681 0.605103" quat="0.395248 -0.0416727 0.296374 -0.86845" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0991435 0.0326358 0.001" pos="-0.0970715 -0.700064 0.711242" quat="0.694387 -0.468213 0.165497 -0.520782" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0532322 0.0228307 0.001" pos="-0.300145 -0.650098 0.754106" quat="0.223641 0.302028 -0.421163 -0.825461" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0674339 0.0217422 0.001" pos="0.137993 -0.635693 0.864411" quat="0.46065 -0.393025 0.13379 -0.784496" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.042069 0.0183898 0.001" pos="0.245618 -0.714215 0.893617" quat="0.227653 0.46253 -0.0543155 0.855155" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.107749 0.0410295 0.001" pos="0.343279 -0.396787 0.705611" quat="0.893775 0.271539 0.355873 0.0280601" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.109039 0.04011 0.001" pos="0.316061 -1.0519 0.564984" quat="0.700303 0.286705 0.322072 -0.568898" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0578351 0.0243964 0.001" pos="0.227594 -0.550113 0.86604" quat="0.980635 0.107404 -0.133498 0.0948522" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.110028 0.0403861 0.001" pos="-0.269959 -0.521743 0.868911" quat="0.645014 0.148648 -0.385217 0.643016" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0921693 0.038275 0.001" pos="0.353408 -0.775178 0.798231" quat="0.970183 -0.0401527 0.160184 -0.177407" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0693341 0.0252893 0.001" pos="0.291404 -0.771011 0.715178" quat="0.886925 -0.361238 0.252952 0.137431" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.110548 0.0448206 0.001" pos="-0.221983 -0.699929 0.580064" quat="0.556872 0.0757084 -0.0232346 -0.826814" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.10335 0.0448527 0.001" pos="0.276933 -0.32408 0.73268" quat="0.789823 -0.0381233 0.217042 0.57238" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.112521 0.0409718 0.001" pos="0.138344 -0.386135 0.815768" quat="0.95682 0.0402909 -0.287415 -0.016259" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.104136 0.0427378 0.001" pos="-0.244467 -0.592739 0.625238" quat="0.0322578 0.0442019 0.571699 -0.818637" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0557845 0.0181055 0.001" pos="0.267098 -1.00524 0.71437" quat="0.333181 -0.426014 -0.089723 -0.836333" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0604149 0.0266656 0.001" pos="-0.318977 -0.610961 0.748624" quat="0.0203759 0.107935 -0.427619 -0.897261" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0991819 0.0336128 0.001" pos="0.360467 -0.982281 0.540747" quat="0.707082 0.429452 0.321306 -0.460834" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.058986 0.0245394 0.001" pos="0.366418 -0.999737 0.637999" quat="0.912265 -0.346297 0.209295 -0.0636177" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.100934 0.0360394 0.001" pos="-0.260152 -0.648176 0.544773" quat="0.323644 0.250518 -0.0911099 -0.907851" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.121943 0.0444363 0.001" pos="0.277994 -0.5793 0.947176" quat="0.930223 -0.284515 -0.158604 -0.169061" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0635059 0.027397 0.001" pos="0.0908985 -0.379023 0.846499" quat="0.544797 -0.084404 0.165769 0.817675" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0541188 0.0164715 0.001" pos="0.208818 -0.504221 0.908211" quat="0.940907 -0.0277123 -0.0810667 0.327648" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.068954 0.0290466 0.001" pos="0.153361 -0.470236 0.902859" quat="0.694688 -0.121784 -0.14263 0.69443" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0515642 0.0203671 0.001" pos="0.167637 -0.487922 0.910098" quat="0.761101 0.167663 0.102116 0.618212" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0587366 0.0246935 0.001" pos="0.205476 -0.842766 0.755259" quat="0.706089 0.114115 -0.175737 -0.676411" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0561662 0.0173316 0.001" pos="0.250904 -0.981605 0.608819" quat="0.454347 0.26738 0.0536942 -0.848053" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0975877 0.0352713 0.001" pos="0.256992 -1.04646 0.557914" quat="0.584998 0.1826 0.171152 -0.771455" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0612046 0.0253692 0.001" pos="0.369454 -0.793327 0.680574" quat="0.826251 -0.188368 -0.197911 0.492603" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0821646 0.0249173 0.001" pos="0.234632 -0.508823 0.866649" quat="0.896927 -0.303388 -0.192053 0.258057" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0416544 0.0185587 0.001" pos="0.172399 -0.601553 0.896971" quat="0.780264 -0.154928 -0.223429 -0.563263" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.051187 0.0162577 0.001" pos="-0.210578 -0.536851 0.548819" quat="0.264765 -0.302112 -0.166126 0.900572" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0899259 0.0385284 0.001" pos="-0.247885 -0.525698 0.5934" quat="0.14398 -0.0770139 0.148201 0.975385" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0802874 0.026503 0.001" pos="0.173569 -0.438555 0.948639" quat="0.587185 0.0499628 -0.380638 0.712623" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.119637 0.05 0.001" pos="-0.170312 -0.731628 0.678542" quat="0.631416 -0.00799659 0.029042 -0.774859" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0813419 0.0335304 0.001" pos="0.103385 -0.443399 0.84282" quat="0.124183 -0.132776 -0.0805658 -0.98003" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.094398 0.0362695 0.001" pos="0.306575 -1.01384 0.666882" quat="0.783517 -0.306124 0.409881 -0.352685" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0666433 0.0221076 0.001" pos="-0.325026 -0.55426 0.708645" quat="0.240762 -0.430568 0.360051 -0.791839" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0826416 0.0294237 0.001" pos="0.274616 -1.03037 0.589373" quat="0.549452 0.319244 0.189449 -0.748528" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0536835 0.0223294 0.001" pos="0.301547 -0.793422 0.863872" quat="0.84072 -0.0755696 -0.098194 -0.527103" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0594612 0.0216285 0.001" pos="0.306183 -0.736097 0.812232" quat="0.788895 0.422213 0.0632957 0.442011" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0892024 0.0315748 0.001" pos="0.242124 -0.455845 0.873665" quat="0.747703 -0.0540258 -0.614136 -0.246696" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0503221 0.0183378 0.001" pos="0.408902 -0.844306 0.647222" quat="0.833143 0.436339 0.339734 -0.00792748" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.113223 0.0342292 0.001" pos="0.318999 -0.847769 0.79828" quat="0.837423 -0.14431 -0.438191 0.293063" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0553268 0.0226669 0.001" pos="0.398279 -0.871501 0.783873" quat="0.18806 -0.657266 -0.148101 -0.714633" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0864717 0.0382219 0.001" pos="0.313637 -0.821159 0.842854" quat="0.873294 -0.0933836 -0.0208049 -0.477708" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.114645 0.0477337 0.001" pos="0.319953 -0.846888 0.798978" quat="0.780126 -0.338748 -0.49376 0.18126" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0703835 0.0277038 0.001" pos="0.335619 -0.963753 0.708024" quat="0.821615 -0.0366961 -0.506497 -0.258964" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.100349 0.0327099 0.001" pos="-0.0150604 -0.501821 0.628169" quat="0.950939 -0.00679839 -0.0408181 0.306599" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0787467 0.0247662 0.001" pos="-0.308614 -0.540152 0.78725" quat="0.328338 0.195766 0.0227686 0.92377" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0530108 0.0159811 0.001" pos="0.0972778 -0.586055 0.920453" quat="0.254629 -0.13958 -0.0652392 -0.954686" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0491802 0.0153049 0.001" pos="0.156193 -0.489706 0.904186" quat="0.659021 -0.292105 -0.301447 0.624096" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.075829 0.0254937 0.001" pos="0.154543 -0.651571 0.862221" quat="0.655879 -0.205008 -0.125305 -0.715607" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.110719 0.042169 0.001" pos="-0.0517291 -0.560869 0.74766" quat="0.873226 0.261336 -0.31312 0.266713" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0654875 0.0292921 0.001" pos="-0.181179 -0.509631 0.69402" quat="0.215095 0.0947125 0.206618 0.949775" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.109642 0.045195 0.001" pos="0.321483 -0.476951 0.851835" quat="0.908813 0.119899 -0.330484 -0.224641" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0559989 0.0236194 0.001" pos="-0.0503492 -0.312008 0.632761" quat="0.187342 -0.228134 -0.228822 0.92763" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0862163 0.0359438 0.001" pos="-0.36521 -0.529509 0.779602" quat="0.108341 -0.147432 -0.248209 0.951272" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.111089 0.0438253 0.001" pos="0.072652 -0.389724 0.88516" quat="0.209 0.199179 0.0606605 0.955493" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0705475 0.0213397 0.001" pos="-0.0770885 -0.626043 0.729562" quat="0.932277 -0.127959 -0.271681 -0.201684" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0842179 0.0292132 0.001" pos="0.0506978 -0.302487 0.744626" quat="0.720583 0.448111 -0.324954 0.417566" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0722792 0.026233 0.001" pos="-0.157012 -0.623942 0.666109" quat="0.60966 -0.470091 -0.261822 -0.582047" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.065052 0.028755 0.001" pos="0.229728 -0.561425 0.916914" quat="0.892299 0.404268 -0.200525 0.0125927" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0540548 0.0181861 0.001" pos="-0.0754451 -0.611558 0.687113" quat="0.904404 0.272795 -0.326344 -0.0337014" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0579508 0.0212203 0.001" pos="0.293051 -0.967508 0.666618" quat="0.874573 0.113516 0.198647 -0.427521" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.122477 0.05 0.001" pos="0.0820105 -0.501043 0.949298" quat="0.14133 0.293353 -0.312946 0.892208" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.121017 0.0416185 0.001" pos="0.396395 -0.892487 0.549839" quat="0.937124 -0.0527539 0.318218 0.133244" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.119169 0.0468749 0.001" pos="0.390421 -0.703556 0.790838" quat="0.948215 0.202192 0.235407 0.0677541" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.096555 0.0328144 0.001" pos="0.39577 -0.897301 0.820812" quat="0.414396 -0.544475 -0.262537 -0.680366" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0928284 0.0315779 0.001" pos="0.153849 -0.344252 0.862441" quat="0.740325 -0.317912 -0.184823 0.562753" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.106791 0.0372135 0.001" pos="0.336936 -1.00694 0.775816" quat="0.770012 -0.246413 -0.504618 -0.302858" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.079315 0.0353975 0.001" pos="0.278537 -0.356086 0.726321" quat="0.765126 -0.387627 0.124407 0.498849" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0974711 0.0397639 0.001" pos="0.360424 -0.706677 0.78796" quat="0.967014 0.00622802 0.217097 0.133091" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0554072 0.0176525 0.001" pos="-0.0644286 -0.565724 0.653598" quat="0.921636 0.0493572 -0.353872 0.151413" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.118835 0.0389101 0.001" pos="0.0829925 -0.343345 0.810296" quat="0.287197 -0.0904725 -0.145872 0.942366" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.115821 0.0424561 0.001" pos="0.40467 -0.86662 0.600087" quat="0.885843 0.39436 0.200804 0.139425" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.105658 0.0368258 0.001" pos="0.236124 -1.02914 0.650472" quat="0.656222 -0.0514399 -0.176159 -0.731912" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0876284 0.028916 0.001" pos="0.193367 -0.983864 0.650975" quat="0.579259 -0.0673806 0.125889 -0.80254" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0745267 0.0263662 0.001" pos="0.0198934 -0.451161 0.790683" quat="0.644094 -0.0176211 -0.502083 -0.576841" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0638561 0.0276877 0.001" pos="0.308327 -0.921995 0.551687" quat="0.888913 -0.149911 0.425621 0.0787847" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0721615 0.0277368 0.001" pos="-0.155793 -0.620151 0.669868" quat="0.659966 -0.168402 -0.297494 -0.669016" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0995931 0.0301855 0.001" pos="-0.296281 -0.51514 0.876036" quat="0.617412 -0.109591 -0.532542 0.568499" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.108923 0.0362839 0.001" pos="0.342353 -0.46712 0.834717" quat="0.951298 0.0293805 -0.198908 -0.233676" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0418357 0.0152588 0.001" pos="-0.285719 -0.649497 0.758046" quat="0.445307 0.00109867 0.349154 -0.824495" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.122132 0.05 0.001" pos="0.199663 -0.338246 0.870255" quat="0.853717 -0.195871 -0.152969 0.457606" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.045898 0.0204399 0.001" pos="0.245611 -0.703696 0.892897" quat="0.429054 0.310385 -0.304346 0.7918" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0769355 0.0319149 0.001" pos="0.0833761 -0.288555 0.685967" quat="0.892196 0.345232 -0.0404203 0.288389" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0859844 0.0373308 0.001" pos="-0.375878 -0.522156 0.66845" quat="0.253317 -0.141958 0.66522 -0.687866" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.109649 0.0397062 0.001" pos="-0.162283 -0.652815 0.684476" quat="0.642749 -0.160212 -0.294075 -0.689004" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.117659 0.0418206 0.001" pos="0.321202 -0.825332 0.753887" quat="0.814979 0.362046 -0.137077 0.43121" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0415186 0.015 0.001" pos="-0.354707 -0.466405 0.742683" quat="0.323286 -0.383238 -0.303016 -0.81043" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0452446 0.0159558 0.001" pos="0.328373 -0.794575 0.771544" quat="0.945831 0.151413 0.286974 -0.0111121" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0752546 0.0240523 0.001" pos="0.124653 -0.377416 0.818208" quat="0.463984 -0.0830725 -0.0072463 0.88191" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.116201 0.05 0.001" pos="-0.269982 -0.740121 0.812323" quat="0.711578 0.0245882 -0.0101462 -0.702104" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0857791 0.0340501 0.001" pos="0.480367 -0.877503 0.650448" quat="0.935354 0.0979989 0.326691 -0.0937097" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0964582 0.0345187 0.001" pos="-0.0270731 -0.617304 0.689356" quat="0.924807 0.103064 -0.285827 -0.22894" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.124596 0.0478965 0.001" pos="-0.235975 -0.695154 0.640003" quat="0.293129 0.244644 -0.374741 -0.844863" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0618843 0.0198233 0.001" pos="0.299615 -0.44774 0.822931" quat="0.932765 -0.100235 -0.20797 -0.276859" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.122076 0.0371256 0.001" pos="0.097953 -0.584945 0.936781" quat="0.379171 -0.114339 -0.393646 -0.829577" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0829344 0.0277612 0.001" pos="0.223367 -0.338516 0.78196" quat="0.785972 -0.142627 -0.0352244 0.600554" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.100846 0.0355511 0.001" pos="0.235973 -0.613142 0.94418" quat="0.871571 -0.29227 -0.149523 -0.364122" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.114135 0.0435815 0.001" pos="0.339756 -0.654834 0.77826" quat="0.913949 -0.0817646 0.149584 0.368288" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0921927 0.0305836 0.001" pos="0.110081 -0.45525 0.906552" quat="0.521456 0.160143 0.231051 0.805638" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0891835 0.0301134 0.001" pos="0.353965 -0.762588 0.79582" quat="0.961404 0.170858 0.14905 -0.155865" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0777462 0.0291754 0.001" pos="0.297131 -1.02233 0.631966" quat="0.676902 -0.0438575 0.0727286 -0.731157" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.122052 0.0493413 0.001" pos="-0.177727 -0.731882 0.674603" quat="0.601861 0.0976991 -0.0914155 -0.787312" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0912431 0.0329541 0.001" pos="0.0822932 -0.357613 0.832731" quat="0.549268 -0.0641838 0.195015 0.810033" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0875657 0.0386154 0.001" pos="0.299868 -0.823736 0.887462" quat="0.787035 -0.121255 -0.160398 -0.58322" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.105594 0.0341603 0.001" pos="0.344333 -0.463333 0.79191" quat="0.967539 -0.169954 -0.0245604 -0.185423" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0920528 0.0362423 0.001" pos="0.0194027 -0.268746 0.669409" quat="0.461428 -0.0370629 0.112876 0.879187" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.108607 0.0482847 0.001" pos="-0.218343 -0.711995 0.782795" quat="0.71377 -0.345083 0.195465 -0.577273" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.120975 0.05 0.001" pos="0.0177831 -0.241795 0.569708" quat="0.717684 -0.22802 0.265056 0.602231" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0730843 -0.348507 0.3" quat="0.967565 0 0 -0.252623" material="board"/>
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
    <body name="avocado" pos="0.0369157 -0.388507 0.553275" quat="0.999637 -0.0103159 -0.0248756 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0221046 0.0221046 0.0313408" pos="0 0 -0.00100711" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0212208 0.0212208 0.0310235" pos="0 0 0.00132441" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0303479 -0.000876081 0.00199579 0.0522656" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000876081 0.00199579 0.0522656 -0.00350432 0.00798317 0.0741834" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00350432 0.00798317 0.0741834 -0.00788473 0.0179621 0.0961011" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0115606 -0.0558007 0.577488" xyaxes="-0.997109 -0.0759883 0 0.00549951 -0.0721639 0.997378" fovy="69.4"/>
  </worldbody>
</mujoco>
