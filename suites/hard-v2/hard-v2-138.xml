<mujoco model="hard-v2-138">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.352615" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.352615 -0.024243 -0.63256 0.514516" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.024243 -0.63256 0.514516 -0.0382472 -0.786768 0.56055" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.0382472 -0.786768 0.56055 -0.0859704 -0.906107 0.553355" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.0382472 -0.786768 0.56055 -0.0306366 -0.895623 0.546346" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.0382472 -0.786768 0.56055 -0.0586898 -0.885192 0.564013" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.024243 -0.63256 0.514516 0.00545783 -0.764712 0.584899" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.00545783 -0.764712 0.584899 0.0015103 -0.870977 0.602679" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.00545783 -0.764712 0.584899 0.0383996 -0.834994 0.654686" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="0.00545783 -0.764712 0.584899 -0.0270017 -0.84883 0.63049" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.024243 -0.63256 0.514516 -0.0708461 -0.753833 0.531335" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.0708461 -0.753833 0.531335 -0.0893813 -0.814913 0.577954" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.0708461 -0.753833 0.531335 -0.123409 -0.814416 0.537842" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.0708461 -0.753833 0.531335 -0.105405 -0.82863 0.512682" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.012" fromto="0.01 -0.5 0.352615 0.109556 -0.538425 0.57386" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="0.109556 -0.538425 0.57386 0.262108 -0.542177 0.674029" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.262108 -0.542177 0.674029 0.351365 -0.481809 0.726639" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.262108 -0.542177 0.674029 0.316255 -0.503228 0.76249" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.262108 -0.542177 0.674029 0.368356 -0.548974 0.700578" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00848528" fromto="0.109556 -0.538425 0.57386 0.2421 -0.502159 0.660993" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.2421 -0.502159 0.660993 0.332274 -0.450768 0.696047" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.2421 -0.502159 0.660993 0.304362 -0.433453 0.739141" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.2421 -0.502159 0.660993 0.304768 -0.486098 0.761112" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.012" fromto="0.01 -0.5 0.352615 0.00624291 -0.461508 0.544729" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="0.00624291 -0.461508 0.544729 -0.0647704 -0.447171 0.677198" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.0647704 -0.447171 0.677198 -0.0742477 -0.410028 0.766404" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.0647704 -0.447171 0.677198 -0.146887 -0.420306 0.757337" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="0.00624291 -0.461508 0.544729 -0.0288004 -0.442471 0.662861" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.0288004 -0.442471 0.662861 -0.0553094 -0.446978 0.732905" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.0288004 -0.442471 0.662861 -0.058399 -0.455747 0.742207" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="0.00624291 -0.461508 0.544729 -0.00583208 -0.368316 0.620018" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.00583208 -0.368316 0.620018 0.0107522 -0.292827 0.665194" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.00583208 -0.368316 0.620018 0.0015719 -0.285397 0.641645" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.012" fromto="0.01 -0.5 0.352615 -0.0663382 -0.50179 0.566924" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="-0.0663382 -0.50179 0.566924 -0.0535086 -0.481186 0.702371" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="-0.0535086 -0.481186 0.702371 -0.0418122 -0.435037 0.769833" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="-0.0535086 -0.481186 0.702371 -0.0293861 -0.482343 0.78548" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="-0.0535086 -0.481186 0.702371 -0.0257568 -0.429556 0.775591" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="-0.0663382 -0.50179 0.566924 -0.154513 -0.521768 0.674285" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="-0.154513 -0.521768 0.674285 -0.205654 -0.553362 0.746893" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="-0.154513 -0.521768 0.674285 -0.239302 -0.538611 0.72429" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="-0.154513 -0.521768 0.674285 -0.189214 -0.526272 0.771708" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.0069282" fromto="-0.0663382 -0.50179 0.566924 -0.196681 -0.465225 0.655466" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="-0.196681 -0.465225 0.655466 -0.294831 -0.447349 0.673435" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="-0.196681 -0.465225 0.655466 -0.263606 -0.475372 0.753556" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.003" fromto="-0.0288004 -0.442471 0.662861 -0.0142446 -0.347063 0.654418" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0837117 0.027494 0.001" pos="0.311457 -0.406255 0.752369" quat="0.694697 0.0584388 0.109131 0.70857" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.113947 0.0398849 0.001" pos="-0.126854 -0.953684 0.649393" quat="0.324647 -0.360962 -0.0492831 -0.872859" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0446364 0.0156603 0.001" pos="-0.255761 -0.585732 0.697441" quat="0.484511 -0.205874 0.61206 -0.590126" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0882801 0.0297675 0.001" pos="0.0425028 -0.478253 0.742767" quat="0.88783 -0.312615 -0.223441 -0.253186" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0415316 0.016023 0.001" pos="-0.0993313 -0.83987 0.530643" quat="0.515981 0.313559 0.0990684 -0.790967" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0623227 0.0233293 0.001" pos="-0.291744 -0.442192 0.672424" quat="0.200323 -0.100513 0.178749 0.958027" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.103559 0.033675 0.001" pos="0.0886214 -0.473816 0.779754" quat="0.983445 0.176193 0.0283174 0.0314646" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0411412 0.0155816 0.001" pos="-0.0613274 -0.393387 0.739131" quat="0.642041 0.040116 -0.173846 0.745622" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0666502 0.0280527 0.001" pos="-0.107076 -0.895598 0.608659" quat="0.285312 -0.389927 0.0774324 -0.8721" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0909505 0.0273309 0.001" pos="0.348794 -0.412352 0.703302" quat="0.8439 -0.318994 -0.0400439 0.429502" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0722657 0.0290879 0.001" pos="0.0629576 -0.269349 0.591901" quat="0.92892 0.0415005 0.277085 0.242093" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0416401 0.0159077 0.001" pos="-0.105858 -0.920815 0.502402" quat="-0.0689171 0.565409 -0.32182 -0.756303" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.043704 0.0185591 0.001" pos="-0.271385 -0.578007 0.694883" quat="0.357103 0.314991 -0.071674 -0.876425" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.111767 0.0337866 0.001" pos="0.410397 -0.580587 0.7184" quat="0.955781 0.0601237 -0.0967092 -0.271137" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0690728 0.0309307 0.001" pos="-0.335209 -0.428309 0.6028" quat="0.283531 -0.414003 0.28278 0.817464" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0707238 0.0315596 0.001" pos="0.264901 -0.428419 0.81043" quat="0.413067 0.311193 -0.0528186 0.854251" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0942063 0.0390336 0.001" pos="-0.0127483 -0.246064 0.547785" quat="0.446669 -0.495185 0.0726436 0.741621" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0599378 0.0213455 0.001" pos="-0.341873 -0.502244 0.693166" quat="0.428006 -0.0541791 -0.196107 -0.880578" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.100023 0.0318119 0.001" pos="-0.153761 -0.473099 0.820533" quat="0.25212 -0.301323 0.150879 -0.907125" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0697352 0.0308321 0.001" pos="-0.094324 -0.374207 0.751783" quat="0.438743 -0.084416 -0.0536774 0.893027" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.106781 0.0395801 0.001" pos="0.316099 -0.361607 0.647145" quat="0.801252 -0.0802772 0.261004 0.53238" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.107283 0.0394521 0.001" pos="0.239278 -0.420177 0.840603" quat="0.189781 0.442948 0.248509 0.840252" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0495406 0.0194397 0.001" pos="-0.0558153 -0.960968 0.569056" quat="0.855207 -0.0472651 -0.114412 -0.503286" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0500237 0.0206935 0.001" pos="-0.162906 -0.478479 0.764066" quat="0.491796 -0.150904 -0.0654655 -0.855032" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0922183 0.0357863 0.001" pos="0.306586 -0.333801 0.69964" quat="0.713835 0.0284469 0.283546 0.639712" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0944963 0.0362153 0.001" pos="0.291884 -0.469059 0.835975" quat="0.610509 -0.320766 -0.534703 -0.488346" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0464984 0.0168363 0.001" pos="0.37557 -0.522344 0.75431" quat="0.856599 -0.289472 -0.222526 -0.36459" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0469108 0.0164747 0.001" pos="-0.238267 -0.53748 0.690107" quat="0.00989811 0.161865 0.0500098 -0.985495" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.084647 0.0295943 0.001" pos="-0.114351 -0.917768 0.488599" quat="0.220109 0.413798 0.0617335 -0.881199" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0924303 0.0355648 0.001" pos="0.0986555 -0.262069 0.639322" quat="0.97526 -0.0924586 -0.0311897 0.198359" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0587261 0.0212074 0.001" pos="-0.0221685 -0.274727 0.577626" quat="0.580073 -0.150916 0.479719 0.640788" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0850747 0.0269844 0.001" pos="-0.123443 -0.846579 0.636584" quat="0.0133041 -0.0564794 0.251691 -0.966067" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0680077 0.0277952 0.001" pos="-0.0673038 -0.940491 0.483108" quat="0.737511 0.231892 0.430201 -0.466081" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.109814 0.0337298 0.001" pos="0.328703 -0.363801 0.768121" quat="0.751845 -0.174963 -0.179276 0.6099" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0418641 0.0183844 0.001" pos="-0.129671 -0.892249 0.534745" quat="-0.024724 0.192315 -0.491644 -0.848934" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.102379 0.0375904 0.001" pos="-0.168753 -0.464857 0.799079" quat="0.279891 -0.113413 -0.347179 -0.887843" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0673423 0.0203594 0.001" pos="-0.0957667 -0.942365 0.535972" quat="0.32211 0.0438578 0.0739137 -0.942793" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.104298 0.0353071 0.001" pos="-0.202793 -0.846808 0.559179" quat="0.145094 0.060153 0.136847 -0.97806" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.05068 0.0208433 0.001" pos="0.274443 -0.458876 0.723717" quat="0.596025 0.178564 0.161612 0.765997" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0837097 0.0294926 0.001" pos="-0.0878627 -0.360438 0.758192" quat="0.378892 0.276145 0.515686 0.717114" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.124074 0.0489628 0.001" pos="-0.124166 -0.926115 0.58777" quat="0.632851 0.00186849 -0.401191 -0.662226" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0611046 0.0244131 0.001" pos="-0.18145 -0.599203 0.786277" quat="0.732835 0.0334609 -0.209316 -0.646545" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0419515 0.0168767 0.001" pos="-0.0463702 -0.839501 0.557342" quat="0.892027 0.188088 -0.0149098 -0.410716" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0796537 0.0256558 0.001" pos="0.362757 -0.493529 0.693782" quat="0.975841 0.178509 -0.00344568 -0.125927" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0637108 0.0212471 0.001" pos="0.106288 -0.858252 0.626075" quat="0.963787 0.115599 0.141064 -0.194559" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0475678 0.0187283 0.001" pos="-0.049646 -0.892098 0.609652" quat="0.706938 0.123362 -0.593291 -0.364728" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0475108 0.0206097 0.001" pos="-0.13849 -0.839695 0.482695" quat="0.548898 0.279435 0.489272 -0.617446" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.102554 0.0384982 0.001" pos="0.414053 -0.454911 0.73873" quat="0.792886 -0.346258 -0.369687 0.338775" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0581105 0.0180127 0.001" pos="-0.0115504 -0.906686 0.588548" quat="0.778089 0.0157894 0.358179 -0.515788" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0582785 0.0197735 0.001" pos="-0.0319599 -0.90403 0.478648" quat="0.527835 0.468289 0.356174 -0.612565" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0604998 0.0221834 0.001" pos="0.011253 -0.273291 0.572704" quat="0.757335 -0.0933742 0.47935 0.43353" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0657426 0.0271085 0.001" pos="-0.011611 -0.559681 0.800384" quat="0.779598 0.0479538 -0.155581 -0.60475" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0447049 0.0158625 0.001" pos="-0.0314044 -0.380091 0.748921" quat="0.716185 -0.272467 7.82354e-05 0.642526" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0487806 0.0177082 0.001" pos="0.341585 -0.504347 0.659985" quat="0.949913 0.15027 0.114179 -0.249093" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.120719 0.0376813 0.001" pos="-0.110268 -0.924396 0.454286" quat="0.402778 0.2272 0.441873 -0.768699" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0661908 0.0251302 0.001" pos="-0.053528 -0.810781 0.682007" quat="-0.000245051 0.503183 0.0363093 0.863417" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0823438 0.0248505 0.001" pos="0.298574 -0.458379 0.83254" quat="0.174093 -0.665517 -0.00237242 -0.725792" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.106475 0.0405823 0.001" pos="-0.347979 -0.539502 0.704366" quat="0.421487 -0.0968645 -0.13821 -0.890991" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0457895 0.016573 0.001" pos="-0.0960417 -0.488235 0.707308" quat="0.315405 0.0965936 -0.0715255 -0.941315" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0756142 0.023204 0.001" pos="-0.0436661 -0.490272 0.838168" quat="0.597446 -0.373378 -0.289831 -0.6478" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0447357 0.0158117 0.001" pos="-0.0295394 -0.540143 0.793272" quat="0.714828 -0.0654277 -0.108015 -0.687803" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0907333 0.0347877 0.001" pos="0.363692 -0.386985 0.681516" quat="0.728203 -0.167369 0.14389 0.648848" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.103267 0.0332501 0.001" pos="0.355489 -0.504075 0.809421" quat="0.834095 0.243373 -0.464526 -0.171088" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0690245 0.0256372 0.001" pos="-0.329875 -0.406889 0.6098" quat="0.409509 -0.331988 0.263762 0.807785" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0991995 0.034598 0.001" pos="0.0705959 -0.527812 0.766489" quat="0.742722 0.637501 -0.122858 -0.163894" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0595888 0.0260033 0.001" pos="-0.1519 -0.80599 0.617644" quat="0.0577985 0.278511 0.015844 0.958561" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0866614 0.0332038 0.001" pos="0.045139 -0.874964 0.567066" quat="0.862765 0.0735535 0.149875 -0.477246" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.115697 0.0349268 0.001" pos="-0.013976 -0.305032 0.729061" quat="0.702127 -0.474972 -0.267334 0.458205" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0444472 0.017304 0.001" pos="-0.163829 -0.366506 0.742539" quat="0.5294 -0.230039 -0.15787 0.801184" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0684435 0.0285951 0.001" pos="-0.0970247 -0.527597 0.731623" quat="0.505148 -0.0418011 0.134285 -0.851496" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0753306 0.0266209 0.001" pos="0.380155 -0.617184 0.655412" quat="0.76295 0.393509 0.0069611 -0.512845" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0670322 0.0214447 0.001" pos="0.006442 -0.392739 0.722625" quat="0.740838 -0.520147 -0.0986255 0.413375" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0657243 0.0259766 0.001" pos="0.239691 -0.492149 0.776615" quat="0.0254302 0.423704 0.374609 0.824316" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0993893 0.0327355 0.001" pos="0.298576 -0.403418 0.673249" quat="0.689891 -0.0930501 0.0577672 0.71558" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0800328 0.031085 0.001" pos="-0.202261 -0.495738 0.77392" quat="0.456386 -0.0192097 -0.154304 -0.876089" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.121261 0.0472651 0.001" pos="0.0281575 -0.861352 0.47571" quat="0.752598 0.142365 0.469495 -0.439207" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0569487 0.0239634 0.001" pos="0.364676 -0.485423 0.697413" quat="0.795297 -0.359107 -0.251557 0.418645" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.120837 0.0450869 0.001" pos="-0.132749 -0.481277 0.877895" quat="0.681049 -0.297004 -0.426723 -0.515625" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0541206 0.0217408 0.001" pos="-0.235247 -0.526225 0.786668" quat="0.736883 -0.362887 -0.110018 -0.559654" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.080983 0.03432 0.001" pos="0.0917495 -0.798565 0.725675" quat="0.687834 -0.552084 -0.461658 -0.0946511" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.119033 0.0372219 0.001" pos="-0.114411 -0.518058 0.823608" quat="0.554904 -0.181751 -0.293024 -0.75709" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0699326 0.0267243 0.001" pos="-0.323061 -0.480023 0.607277" quat="0.210663 0.398966 0.0478854 -0.891153" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.11514 0.0366411 0.001" pos="-0.00141393 -0.553204 0.785323" quat="0.839805 -0.0423647 -0.214744 -0.496808" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0854639 0.0374789 0.001" pos="0.0941189 -0.31124 0.698689" quat="0.959069 0.143024 -0.236881 0.060142" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.124234 0.05 0.001" pos="-0.0605601 -0.930094 0.676675" quat="0.36511 -0.110011 0.0572189 -0.922669" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0446151 0.0153153 0.001" pos="-0.0824706 -0.39761 0.754486" quat="0.383485 -0.168505 -0.290034 0.86048" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0549776 0.0223618 0.001" pos="-0.0924861 -0.397153 0.759575" quat="0.478591 0.165509 0.0385955 0.861433" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0438566 0.015 0.001" pos="-0.058821 -0.929995 0.573914" quat="0.447499 -0.258126 -0.00311709 -0.856216" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0478972 0.0160695 0.001" pos="-0.0689995 -0.882387 0.578176" quat="0.377432 -0.293427 0.165884 -0.862513" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.114688 0.0454065 0.001" pos="-0.0973048 -0.249407 0.635282" quat="0.341703 -0.0171485 0.0220208 0.939393" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0539941 0.0171704 0.001" pos="-0.220387 -0.588808 0.754622" quat="0.636238 -0.287169 -0.170459 -0.69547" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.100138 0.0381278 0.001" pos="-0.0983097 -0.299045 0.747418" quat="0.577317 -0.249425 -0.183597 0.755503" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.121793 0.0447978 0.001" pos="0.357785 -0.353126 0.680685" quat="0.722078 0.0455268 0.272605 0.634206" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0918399 0.0337931 0.001" pos="-0.105182 -0.980016 0.626103" quat="0.577148 -0.271135 -0.246058 -0.72996" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0751131 0.0311871 0.001" pos="0.394982 -0.507849 0.725322" quat="0.989371 -0.0575568 0.132715 0.0147753" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0885188 0.0282788 0.001" pos="-0.0334501 -0.948637 0.634642" quat="0.783281 0.0124654 -0.44423 -0.434714" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0853034 0.0366894 0.001" pos="0.252105 -0.469819 0.831984" quat="0.355996 0.23127 -0.470579 0.773522" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0695738 0.0296622 0.001" pos="-0.101291 -0.487891 0.828356" quat="-0.016122 -0.280704 0.17179 -0.944158" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.123622 0.0472604 0.001" pos="-0.258952 -0.479206 0.707671" quat="0.202723 0.171579 -0.0526524 -0.962648" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0641577 0.0241313 0.001" pos="0.348854 -0.549358 0.759595" quat="0.872014 -0.218358 0.0651933 -0.433198" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0892676 0.0326687 0.001" pos="-0.16699 -0.362451 0.764925" quat="0.229837 -0.048972 -0.174677 0.956172" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0690193 0.0244858 0.001" pos="0.351704 -0.432619 0.721888" quat="0.875239 -0.289163 0.0102397 0.387604" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.108328 -0.319957 0.3" quat="0.972313 0 0 -0.23368" material="board"/>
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
    <body name="avocado" pos="0.00167236 -0.359957 0.53415" quat="0.997193 -0.0397236 -0.0634735 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0219132 0.0219132 0.0225533" pos="0 0 -0.00810893" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0144708 0.0144708 0.0199984" pos="0 0 0.0106638" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0286622 -5.54388e-05 0.00036057 0.05976" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-5.54388e-05 0.00036057 0.05976 -0.000221755 0.00144228 0.0908577" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.000221755 0.00144228 0.0908577 -0.000498949 0.00324513 0.121955" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.00355339 -0.087453 0.501724" xyaxes="-0.999972 0.00742923 0 0.000779118 0.104869 0.994486" fovy="69.4"/>
  </worldbody>
</mujoco>
