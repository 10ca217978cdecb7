<mujoco model="hard-v1-009">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.340129" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.340129 -0.0735431 -0.55546 0.503656" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0735431 -0.55546 0.503656 -0.213035 -0.575108 0.554329" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.213035 -0.575108 0.554329 -0.285117 -0.62687 0.593195" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.213035 -0.575108 0.554329 -0.3107 -0.624491 0.567846" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.213035 -0.575108 0.554329 -0.28128 -0.59702 0.62625" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.0735431 -0.55546 0.503656 -0.0801432 -0.550856 0.622826" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.0801432 -0.550856 0.622826 -0.110034 -0.569634 0.703722" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="-0.0801432 -0.550856 0.622826 -0.0916166 -0.567399 0.693329" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.340129 0.0225711 -0.580639 0.49638" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="0.0225711 -0.580639 0.49638 0.0944663 -0.56313 0.579803" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.006" fromto="0.0944663 -0.56313 0.579803 0.115803 -0.537492 0.660071" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.006" fromto="0.0944663 -0.56313 0.579803 0.161591 -0.554247 0.607325" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.0225711 -0.580639 0.49638 0.0295588 -0.535796 0.627953" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="0.0295588 -0.535796 0.627953 0.0391916 -0.53556 0.71201" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.0295588 -0.535796 0.627953 0.00441433 -0.506912 0.718066" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.012" fromto="0.01 -0.5 0.340129 0.0950096 -0.510738 0.459282" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.0950096 -0.510738 0.459282 0.143358 -0.529192 0.532105" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.143358 -0.529192 0.532105 0.15947 -0.512684 0.583211" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.143358 -0.529192 0.532105 0.162847 -0.518351 0.597139" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.143358 -0.529192 0.532105 0.186194 -0.560718 0.569619" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.0950096 -0.510738 0.459282 0.197239 -0.488054 0.501211" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.197239 -0.488054 0.501211 0.239065 -0.461732 0.548448" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.197239 -0.488054 0.501211 0.252715 -0.450782 0.556474" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="0.0950096 -0.510738 0.459282 0.109642 -0.488042 0.552451" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.109642 -0.488042 0.552451 0.133391 -0.488453 0.615247" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.109642 -0.488042 0.552451 0.115959 -0.446465 0.596023" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.109642 -0.488042 0.552451 0.122163 -0.44359 0.589514" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.012" fromto="0.01 -0.5 0.340129 -0.0138307 -0.37754 0.596576" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.0138307 -0.37754 0.596576 0.0296534 -0.339101 0.767985" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.0296534 -0.339101 0.767985 0.0306011 -0.32979 0.776488" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.0296534 -0.339101 0.767985 0.0256447 -0.33386 0.785447" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.0296534 -0.339101 0.767985 0.0308325 -0.330033 0.777017" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="-0.0138307 -0.37754 0.596576 -0.0265507 -0.351609 0.796941" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="-0.0265507 -0.351609 0.796941 -0.0244805 -0.357452 0.827758" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="-0.0265507 -0.351609 0.796941 -0.0227271 -0.353484 0.821362" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="-0.0265507 -0.351609 0.796941 -0.0332838 -0.351414 0.817192" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="-0.0138307 -0.37754 0.596576 0.0393636 -0.302276 0.69661" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.003" fromto="-0.0171859 -0.3707 0.649427 -0.0404779 -0.3333 0.643108" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0553437 0.0201098 0.001" pos="-0.316481 -0.664556 0.542754" quat="0.376163 0.368193 0.130793 -0.840136" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0709041 0.0233834 0.001" pos="-0.107376 -0.49691 0.749369" quat="0.699621 -0.161242 -0.493011 0.491398" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0786183 0.0351423 0.001" pos="-0.0419877 -0.628705 0.70676" quat="0.864398 -0.233782 -0.0939093 -0.435135" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0635528 0.0266295 0.001" pos="0.118532 -0.615014 0.662751" quat="0.756674 0.108477 -0.424933 -0.48488" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0897779 0.0279075 0.001" pos="0.18075 -0.417375 0.591031" quat="0.73094 0.255386 0.18693 0.604618" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0673202 0.030095 0.001" pos="0.0936101 -0.388317 0.547126" quat="0.537229 -0.297382 -0.0475416 0.787838" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0747665 0.0331499 0.001" pos="0.10142 -0.462352 0.628929" quat="0.196109 0.352333 0.448949 0.797401" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0429682 0.015 0.001" pos="0.0891926 -0.563209 0.717562" quat="0.937377 -0.234876 -0.010538 -0.256996" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.066688 0.0291767 0.001" pos="-0.0816904 -0.64151 0.683414" quat="0.75393 -0.184199 0.0627777 -0.62747" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.094216 0.0349488 0.001" pos="0.118147 -0.356664 0.637761" quat="0.997979 -0.0249028 0.0152775 -0.0564347" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0957196 0.0417496 0.001" pos="0.0597124 -0.64143 0.737095" quat="0.764825 0.0878199 -0.217028 -0.600191" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0976315 0.0307103 0.001" pos="-0.0253015 -0.217237 0.683033" quat="0.497398 0.076767 0.101018 0.858194" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.115037 0.0368757 0.001" pos="-0.22172 -0.624753 0.732877" quat="0.766965 -0.328253 -0.434866 -0.338979" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0416058 0.018521 0.001" pos="0.253009 -0.492938 0.585271" quat="0.77105 -0.209451 -0.378367 -0.467387" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.112274 0.0481752 0.001" pos="0.0619219 -0.368009 0.803235" quat="0.711434 -0.287197 -0.380283 -0.516492" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0564828 0.0251547 0.001" pos="0.214174 -0.553882 0.50371" quat="0.892697 0.320759 0.243557 -0.202204" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0469206 0.0189524 0.001" pos="0.118722 -0.433401 0.639502" quat="0.581508 0.208326 -0.0557769 0.784435" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0795381 0.0260357 0.001" pos="-0.192153 -0.593144 0.670037" quat="0.147762 0.0828178 -0.0240747 -0.985255" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0468115 0.01549 0.001" pos="-0.00242605 -0.557825 0.752443" quat="0.573217 -0.340719 -0.0429089 -0.74397" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0662856 0.0258289 0.001" pos="-0.355604 -0.603063 0.507867" quat="0.0572955 -0.409718 -0.130745 0.900974" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0491358 0.0199209 0.001" pos="-0.296067 -0.540334 0.641132" quat="0.516737 0.201301 -0.0585624 0.830079" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0553129 0.0207656 0.001" pos="0.0889365 -0.47257 0.651277" quat="0.474663 -0.299903 -0.538269 -0.628506" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.106182 0.0328908 0.001" pos="-0.266489 -0.670136 0.483629" quat="0.553762 0.195964 0.329004 -0.739393" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0931903 0.0352211 0.001" pos="0.0978545 -0.360117 0.854225" quat="0.900446 0.0268391 -0.415207 -0.126803" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0446216 0.0192642 0.001" pos="0.294947 -0.489099 0.5591" quat="0.932045 0.182009 -0.130222 -0.284969" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0490899 0.015 0.001" pos="-0.0020917 -0.314484 0.736917" quat="0.172101 -0.452734 -0.285295 -0.827055" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0551319 0.0185331 0.001" pos="0.0428517 -0.342411 0.749831" quat="0.656935 -0.347914 -0.357649 -0.565225" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.11719 0.0460515 0.001" pos="-0.0864301 -0.549953 0.731615" quat="0.0887409 -0.170942 -0.183671 -0.963934" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0401704 0.0169216 0.001" pos="0.202754 -0.544297 0.595268" quat="0.911278 -0.253233 -0.0382342 -0.322464" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.108841 0.0437427 0.001" pos="0.0658585 -0.438945 0.8278" quat="0.920238 0.111522 -0.0837879 -0.365656" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0936313 0.0414699 0.001" pos="0.0583427 -0.639565 0.735046" quat="0.764108 0.0719036 -0.205971 -0.607079" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0501894 0.0180624 0.001" pos="-0.224429 -0.555135 0.636729" quat="0.610188 -0.46713 -0.625644 -0.134277" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0994405 0.044149 0.001" pos="0.179691 -0.453644 0.637506" quat="-0.0312542 0.542415 0.1758 0.820916" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0560279 0.0241101 0.001" pos="0.186825 -0.615143 0.529656" quat="0.753936 0.149056 0.150046 -0.621972" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.122733 0.0482586 0.001" pos="0.0300186 -0.551537 0.755967" quat="0.963453 0.115418 -0.225619 0.0867953" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.103393 0.0370856 0.001" pos="0.220823 -0.357598 0.509682" quat="0.692933 -0.178646 -0.0876322 0.693001" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.121577 0.0397356 0.001" pos="0.122083 -0.465008 0.764174" quat="0.947603 -0.138435 -0.250523 0.141855" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.054782 0.0212478 0.001" pos="0.0161414 -0.318925 0.760274" quat="0.473783 -0.330362 -0.529702 -0.621133" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0782861 0.0340525 0.001" pos="-0.0076366 -0.547731 0.719021" quat="0.966727 0.00983222 -0.239843 0.0884202" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0709264 0.0317822 0.001" pos="-0.00900542 -0.579277 0.693333" quat="0.955382 0.194455 -0.209212 -0.0752553" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0904532 0.0399539 0.001" pos="0.034554 -0.406186 0.722236" quat="0.685502 -0.414562 -0.334788 0.496127" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0887275 0.0323596 0.001" pos="0.180421 -0.662688 0.551504" quat="0.624376 0.286926 -0.183222 -0.703034" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0988856 0.0352999 0.001" pos="0.233102 -0.604016 0.608406" quat="0.778269 -0.466906 0.113532 -0.404237" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0856527 0.0307648 0.001" pos="0.154471 -0.376747 0.539754" quat="0.835385 -0.0416844 0.241572 0.491974" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0643496 0.0289403 0.001" pos="0.172591 -0.49816 0.658809" quat="0.771085 0.0552398 -0.400534 0.491883" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0984078 0.0439842 0.001" pos="0.245089 -0.492282 0.633895" quat="0.875161 0.109768 -0.296143 0.366528" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0851811 0.0310392 0.001" pos="0.150756 -0.646924 0.604729" quat="0.533962 -0.20703 -0.0183541 -0.819565" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0910851 0.0396531 0.001" pos="0.251326 -0.482251 0.547954" quat="0.978924 -0.0708217 0.0581335 0.182517" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0429477 0.0190075 0.001" pos="-0.0193738 -0.301509 0.78188" quat="0.258397 0.00523939 -0.143017 0.955379" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.105335 0.0446677 0.001" pos="-0.0577859 -0.413158 0.684066" quat="0.465592 0.0861696 0.321617 0.819977" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.118696 0.0418291 0.001" pos="0.284612 -0.569469 0.595919" quat="0.976551 -0.0981836 -0.00311185 -0.191567" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.117098 0.0391944 0.001" pos="-0.418519 -0.554861 0.592012" quat="0.159263 0.238651 0.570492 0.769558" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.105231 0.0435827 0.001" pos="0.0632499 -0.522384 0.652747" quat="0.061195 -0.317345 -0.0697286 -0.943761" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0705818 0.0286339 0.001" pos="0.200042 -0.532299 0.654173" quat="0.88862 0.456946 0.0269448 0.0287912" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0626172 0.0278375 0.001" pos="0.0832038 -0.432991 0.622794" quat="0.466735 0.186194 -0.197894 0.841623" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0838439 0.0340525 0.001" pos="0.00243435 -0.227534 0.65143" quat="0.572681 -0.233058 -0.142352 0.772953" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0569473 0.0245109 0.001" pos="0.179536 -0.547167 0.62939" quat="0.974079 0.2262 -0.00117038 0.00165452" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0571495 0.0236513 0.001" pos="-0.336943 -0.559724 0.604718" quat="0.245751 -0.143499 -0.092636 0.954166" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0559438 0.0247745 0.001" pos="-0.062275 -0.50587 0.701296" quat="0.0398565 -0.0170538 0.0108751 0.999001" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.105474 0.0375256 0.001" pos="-0.040814 -0.616307 0.751921" quat="0.295043 -0.284436 0.276571 -0.869226" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0632136 0.0241145 0.001" pos="0.219142 -0.390741 0.525858" quat="0.384592 -0.553223 -0.582257 0.454983" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.104961 0.0375088 0.001" pos="0.0940704 -0.588363 0.666122" quat="0.400582 -0.229938 -0.225365 -0.857831" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0777794 0.032308 0.001" pos="0.185128 -0.426702 0.566578" quat="0.931297 0.084935 0.0419744 0.351725" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0833305 0.0362187 0.001" pos="0.121202 -0.263284 0.659146" quat="0.956571 0.0537763 0.206787 0.198289" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.122714 0.0494984 0.001" pos="0.237733 -0.538447 0.642299" quat="0.596756 -0.462985 -0.265855 -0.599039" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.040154 0.0177992 0.001" pos="0.0227981 -0.286279 0.74681" quat="0.515599 -0.40807 -0.133051 0.741575" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0703713 0.0296105 0.001" pos="0.0918628 -0.381005 0.551531" quat="0.567456 -0.211788 0.0662003 0.792942" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0502434 0.0155273 0.001" pos="0.208485 -0.496921 0.541688" quat="0.964772 -0.14689 0.0450493 0.213563" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0849397 0.0282559 0.001" pos="0.0852032 -0.474863 0.642615" quat="0.240745 0.231491 -0.0395185 0.941749" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0908269 0.0355064 0.001" pos="0.174389 -0.585191 0.627902" quat="0.728479 -0.403763 0.20324 -0.514769" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.11179 0.0392265 0.001" pos="0.0219 -0.354317 0.808708" quat="0.424198 -0.508869 -0.216152 -0.717207" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0960991 0.0308737 0.001" pos="-0.333692 -0.70016 0.489816" quat="0.57367 0.259673 0.285041 -0.722651" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0981294 0.0363931 0.001" pos="0.215133 -0.645582 0.646977" quat="0.848061 -0.134472 -0.128279 -0.49624" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0472476 0.0170458 0.001" pos="0.172577 -0.556815 0.654452" quat="0.943065 0.303622 -0.087412 -0.103925" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.049506 0.0205754 0.001" pos="-0.00583098 -0.280912 0.755402" quat="0.46637 0.0103123 0.368241 0.804234" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0433981 0.0156554 0.001" pos="0.185206 -0.590392 0.5739" quat="0.863158 0.295187 0.137887 -0.385759" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0933926 0.0311323 0.001" pos="0.144225 -0.622298 0.647301" quat="0.258949 -0.494426 0.15523 -0.815103" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0727447 0.0265445 0.001" pos="-0.277876 -0.712431 0.576304" quat="0.705428 -0.2027 0.308384 -0.60513" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.108817 0.0466259 0.001" pos="-0.2441 -0.691871 0.497852" quat="0.642513 0.176993 0.169983 -0.725917" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0932895 0.0310786 0.001" pos="-0.221038 -0.695568 0.612558" quat="0.779185 0.0686711 -0.290647 -0.551071" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.108025 0.0422571 0.001" pos="0.197875 -0.602326 0.714576" quat="0.559689 -0.578214 -0.202311 -0.55811" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0656381 0.0216345 0.001" pos="0.177815 -0.549951 0.646425" quat="0.564236 0.39124 -0.553377 0.471532" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.12234 0.0491272 0.001" pos="0.244465 -0.423063 0.551364" quat="0.901607 0.15171 0.10707 0.390671" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.107415 0.0447905 0.001" pos="0.17141 -0.506693 0.711859" quat="0.695491 0.329513 -0.414586 0.485626" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.11901 0.05 0.001" pos="0.233745 -0.462554 0.661266" quat="0.885787 -0.36291 -0.230768 -0.174425" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.105052 0.0361937 0.001" pos="-0.00692176 -0.231695 0.7199" quat="0.552766 -0.197558 0.126694 0.799606" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0773102 0.0252465 0.001" pos="0.156702 -0.60235 0.628442" quat="0.607527 -0.338618 0.0275044 -0.717978" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0470848 0.0171739 0.001" pos="0.20531 -0.561909 0.60505" quat="0.892413 -0.230013 0.0012354 -0.38819" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.112966 0.0393145 0.001" pos="0.0874656 -0.578166 0.663171" quat="0.425528 -0.213158 -0.400513 -0.782994" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0951331 0.0338775 0.001" pos="-0.028811 -0.450792 0.685677" quat="0.471228 0.0293744 -0.280231 0.835794" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0925566 0.0347176 0.001" pos="0.107236 -0.572459 0.655785" quat="0.474095 -0.180041 -0.427403 -0.748429" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0555839 0.0246894 0.001" pos="0.239852 -0.494683 0.599968" quat="0.647172 -0.361106 -0.385316 -0.54982" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0627651 0.0265962 0.001" pos="0.280203 -0.386874 0.521724" quat="0.821451 -0.0442214 0.244358 0.513373" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.117415 0.0356273 0.001" pos="0.144773 -0.612983 0.731809" quat="0.942315 0.103526 -0.11207 -0.297934" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0690265 0.0244488 0.001" pos="0.0755005 -0.498463 0.762064" quat="0.918861 -0.280523 -0.275917 -0.0295209" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.118447 0.05 0.001" pos="-0.296246 -0.725679 0.614435" quat="0.586156 -0.262492 0.329008 -0.692296" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0651134 0.0231919 0.001" pos="-0.0324935 -0.349431 0.7076" quat="0.00236423 -0.492603 0.0442747 -0.869124" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.124716 0.0480086 0.001" pos="-0.0677967 -0.611522 0.76001" quat="0.305578 -0.154097 -0.0905017 -0.935246" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.102091 0.0414397 0.001" pos="0.131468 -0.601018 0.636845" quat="0.664004 -0.259972 0.0678087 -0.697793" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.111447 0.0377011 0.001" pos="0.285668 -0.546836 0.595798" quat="0.993473 -0.0194516 0.00181843 -0.112386" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0547107 0.0197237 0.001" pos="0.22657 -0.50199 0.572578" quat="0.957981 0.269279 0.0696353 0.0700818" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.112254 0.0378278 0.001" pos="-0.196372 -0.629153 0.669588" quat="0.271222 0.0318538 -0.0818173 -0.958504" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0649372 0.0239661 0.001" pos="0.0837223 -0.367738 0.642128" quat="0.82459 0.551111 -0.10535 -0.072319" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0472331 0.0162307 0.001" pos="-0.0312907 -0.583581 0.664577" quat="0.939527 0.198835 -0.202926 -0.191244" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.060549 0.0228392 0.001" pos="-0.176815 -0.544036 0.688102" quat="0.148513 0.00547528 0.0774555 0.985857" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0833001 0.0340287 0.001" pos="0.164595 -0.455687 0.64067" quat="0.812936 -0.306176 -0.0917088 0.486807" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0446798 0.015 0.001" pos="-0.252741 -0.647999 0.540479" quat="0.570286 0.321817 0.0243955 -0.755389" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.115269 0.0472849 0.001" pos="0.227124 -0.663599 0.619013" quat="0.811161 0.335422 -0.237039 -0.416319" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0421838 0.0165696 0.001" pos="-0.137194 -0.599456 0.656581" quat="0.362444 0.0940821 -0.0166314 -0.927095" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.109332 0.043284 0.001" pos="0.0741672 -0.570234 0.799204" quat="0.855753 -0.219536 -0.286125 -0.370975" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0779495 0.0234591 0.001" pos="0.209228 -0.520316 0.538656" quat="0.82394 -0.352018 0.276796 0.347259" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0488116 0.020905 0.001" pos="-0.0323701 -0.473675 0.676134" quat="0.374216 -0.0480913 0.0947636 0.921233" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0810766 0.0285164 0.001" pos="0.335889 -0.470483 0.518025" quat="0.956152 -0.22057 0.187861 -0.0427941" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0840603 0.0323284 0.001" pos="-0.0943775 -0.500297 0.715006" quat="0.0368038 0.000867893 0.440802 0.896849" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.103182 0.0447752 0.001" pos="0.179424 -0.498692 0.661674" quat="0.872889 0.112056 -0.46879 -0.0757874" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.101498 0.0410047 0.001" pos="-0.0912049 -0.473266 0.762285" quat="0.717446 0.232991 -0.190852 0.628141" material="leaf"/>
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
    <body name="avocado" pos="-0.0275553 -0.36164 0.5559" quat="0.998707 -0.0496627 -0.010903 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0206003 0.0206003 0.0255276" pos="0 0 -0.00470922" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.01648 0.01648 0.0240439" pos="0 0 0.00619295" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0282369 -0.00122108 0.00217061 0.0487744" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00122108 0.00217061 0.0487744 -0.0048843 0.00868244 0.069312" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.0048843 0.00868244 0.069312 -0.0109897 0.0195355 0.0898496" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.022108 -0.0258765 0.597249" xyaxes="-0.989237 0.146319 0 -0.0176941 -0.119627 0.992661" fovy="69.4"/>
  </worldbody>
</mujoco>
