<mujoco model="hard-v2-141">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.29516" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.29516 -0.0541323 -0.564831 0.475368" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0541323 -0.564831 0.475368 -0.0959361 -0.639338 0.593313" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.0959361 -0.639338 0.593313 -0.170571 -0.656617 0.671439" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.0959361 -0.639338 0.593313 -0.136709 -0.619011 0.697432" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.0541323 -0.564831 0.475368 -0.131157 -0.505374 0.569292" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.131157 -0.505374 0.569292 -0.200253 -0.493737 0.632967" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.131157 -0.505374 0.569292 -0.142329 -0.434379 0.638152" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.131157 -0.505374 0.569292 -0.182229 -0.491612 0.633731" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.29516 0.0319505 -0.597459 0.434284" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="0.0319505 -0.597459 0.434284 0.0938087 -0.681329 0.480295" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.006" fromto="0.0938087 -0.681329 0.480295 0.170203 -0.729058 0.480272" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.006" fromto="0.0938087 -0.681329 0.480295 0.111128 -0.746124 0.520341" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.0319505 -0.597459 0.434284 0.0456617 -0.564392 0.535703" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.0456617 -0.564392 0.535703 0.0788982 -0.524761 0.581483" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.0456617 -0.564392 0.535703 0.0850545 -0.542485 0.600138" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.0456617 -0.564392 0.535703 0.0772061 -0.522782 0.587505" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.29516 0.0733401 -0.576168 0.461049" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="0.0733401 -0.576168 0.461049 0.173063 -0.66599 0.523138" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.173063 -0.66599 0.523138 0.207266 -0.73953 0.580278" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.173063 -0.66599 0.523138 0.235285 -0.751577 0.569116" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.173063 -0.66599 0.523138 0.277135 -0.67108 0.578326" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="0.0733401 -0.576168 0.461049 0.0434544 -0.578653 0.610145" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.0434544 -0.578653 0.610145 0.072919 -0.544252 0.699181" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.0434544 -0.578653 0.610145 0.0721272 -0.601553 0.699483" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.0434544 -0.578653 0.610145 -0.0210985 -0.537767 0.70231" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.012" fromto="0.01 -0.5 0.29516 0.0615442 -0.440173 0.470394" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="0.0615442 -0.440173 0.470394 0.112538 -0.33841 0.538843" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.112538 -0.33841 0.538843 0.117995 -0.29494 0.549996" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.112538 -0.33841 0.538843 0.133832 -0.29696 0.538113" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.112538 -0.33841 0.538843 0.118145 -0.295066 0.55534" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="0.0615442 -0.440173 0.470394 0.13907 -0.347229 0.530419" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.13907 -0.347229 0.530419 0.164828 -0.301996 0.529743" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.13907 -0.347229 0.530419 0.187959 -0.306315 0.535355" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.13907 -0.347229 0.530419 0.208728 -0.324739 0.566489" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="0.0615442 -0.440173 0.470394 0.112995 -0.423 0.600624" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.112995 -0.423 0.600624 0.118271 -0.40968 0.706407" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="0.112995 -0.423 0.600624 0.175536 -0.402489 0.654277" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.012" fromto="0.01 -0.5 0.29516 -0.100858 -0.466205 0.547184" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00848528" fromto="-0.100858 -0.466205 0.547184 -0.10434 -0.40663 0.730065" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.006" fromto="-0.10434 -0.40663 0.730065 -0.128173 -0.360769 0.783775" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.006" fromto="-0.10434 -0.40663 0.730065 -0.0954012 -0.351502 0.776601" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00848528" fromto="-0.100858 -0.466205 0.547184 -0.113424 -0.458965 0.732047" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.006" fromto="-0.113424 -0.458965 0.732047 -0.102725 -0.393984 0.840712" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.006" fromto="-0.113424 -0.458965 0.732047 -0.166713 -0.404105 0.835261" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.003" fromto="0.116633 -0.413814 0.673572 0.0449766 -0.301205 0.662967" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0596638 0.022186 0.001" pos="0.30473 -0.73288 0.579994" quat="0.973806 -0.183602 -0.103712 0.0850644" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0424001 0.015 0.001" pos="0.23037 -0.744166 0.50616" quat="0.787897 0.285165 0.301709 -0.45483" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0924335 0.0324947 0.001" pos="-0.183358 -0.358552 0.723771" quat="0.456567 -0.197302 0.0186356 0.867336" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.117859 0.048863 0.001" pos="-0.0205437 -0.461492 0.91751" quat="0.900362 -0.0186399 -0.334648 -0.277507" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0433302 0.0161992 0.001" pos="-0.141383 -0.331832 0.752442" quat="0.358648 -0.0604404 0.0369461 0.930781" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0569123 0.0207003 0.001" pos="-0.119472 -0.552863 0.683517" quat="0.74477 -0.0205118 -0.110203 0.657839" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0956849 0.0410222 0.001" pos="-0.0891512 -0.292374 0.802912" quat="0.734094 0.157819 0.322225 0.576516" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.105427 0.0355702 0.001" pos="0.186331 -0.242906 0.476906" quat="0.888365 0.0272941 0.35291 0.292434" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0656934 0.0261283 0.001" pos="0.0826809 -0.338724 0.714347" quat="0.491706 0.197515 0.179267 0.8289" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0556847 0.0180246 0.001" pos="0.290808 -0.658127 0.510965" quat="0.851094 0.371002 0.365409 -0.0668767" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.07436 0.0262506 0.001" pos="0.230236 -0.748032 0.571398" quat="0.781411 0.154167 -0.32079 -0.512564" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.108496 0.0385609 0.001" pos="-0.0787384 -0.440284 0.899428" quat="0.882446 0.0109759 -0.465052 -0.0699657" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0799563 0.0301718 0.001" pos="-0.0929838 -0.675664 0.711006" quat="0.827819 0.0678104 -0.539483 -0.138114" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0684787 0.0235046 0.001" pos="0.0890285 -0.255735 0.492442" quat="0.465128 -0.271417 0.104517 0.836101" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0496789 0.0222195 0.001" pos="-0.0865014 -0.427456 0.60235" quat="0.903792 0.272673 0.123133 0.306019" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.115805 0.0491954 0.001" pos="0.220637 -0.275844 0.415454" quat="0.844473 -0.0681648 0.503876 0.168309" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.106123 0.0384341 0.001" pos="-0.201128 -0.714028 0.665989" quat="0.368556 0.131785 -0.487306 -0.780597" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.076376 0.0259804 0.001" pos="-0.050561 -0.332224 0.806655" quat="0.922472 -0.180507 -0.275624 0.201232" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0451534 0.0163124 0.001" pos="0.078643 -0.552514 0.636887" quat="0.463259 -0.566761 -0.160705 -0.662078" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0667953 0.026769 0.001" pos="0.0603359 -0.544391 0.664569" quat="0.349238 -0.524317 -0.240026 -0.738588" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.110509 0.0356121 0.001" pos="0.253066 -0.296073 0.534728" quat="0.998554 -0.0208283 0.0132796 0.0477543" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.116654 0.037301 0.001" pos="0.0781841 -0.217567 0.452532" quat="0.468355 -0.36156 0.177705 0.786346" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0726245 0.0316459 0.001" pos="0.0887965 -0.272562 0.631647" quat="0.287492 0.50343 -0.147845 0.801279" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.101382 0.0431735 0.001" pos="0.177988 -0.605311 0.585956" quat="0.963072 0.0665483 -0.0102447 -0.260689" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.112878 0.0435309 0.001" pos="-0.169761 -0.286746 0.82176" quat="0.401954 -0.276273 -0.361737 0.794514" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0527141 0.0198627 0.001" pos="0.0732399 -0.5696 0.622266" quat="0.710745 -0.252161 -0.478212 -0.450077" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.111099 0.0453214 0.001" pos="-0.265138 -0.450987 0.776331" quat="0.0881071 0.0150969 0.250351 -0.96402" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.113292 0.0485723 0.001" pos="0.273131 -0.263255 0.477852" quat="0.848848 -0.246079 0.279926 0.374891" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0781936 0.0318232 0.001" pos="0.144255 -0.282079 0.452826" quat="0.656941 -0.412871 0.384725 0.499953" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0560028 0.0242103 0.001" pos="0.135667 -0.55963 0.597648" quat="0.903373 -0.331784 -0.0698215 -0.262605" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0777135 0.0264432 0.001" pos="0.133699 -0.238369 0.470324" quat="0.555721 -0.157648 0.370341 0.72744" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0542911 0.0196018 0.001" pos="0.193974 -0.464321 0.647592" quat="0.809501 -0.374461 0.0921996 -0.442703" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0584509 0.0176627 0.001" pos="0.10159 -0.653897 0.656909" quat="0.83787 0.265992 -0.0722416 -0.471172" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.112143 0.0489352 0.001" pos="0.244901 -0.76861 0.692264" quat="0.696606 -0.249048 -0.58892 -0.325405" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.118801 0.0390333 0.001" pos="0.0263998 -0.506701 0.782036" quat="0.551899 0.156618 -0.348632 0.741171" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.104311 0.0402296 0.001" pos="-0.197322 -0.553575 0.720431" quat="0.591404 0.142289 -0.193622 0.769744" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0733067 0.0294593 0.001" pos="0.195053 -0.800603 0.523133" quat="0.636979 0.24815 0.132729 -0.717679" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0725771 0.0262958 0.001" pos="-0.0514622 -0.443343 0.886702" quat="0.820174 -0.35353 -0.21068 -0.397423" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0998608 0.0376958 0.001" pos="-0.17179 -0.512816 0.742597" quat="0.789721 -0.0155842 -0.601995 -0.117044" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0614997 0.0204194 0.001" pos="-0.166068 -0.601791 0.721407" quat="0.70431 0.0786465 -0.442779 0.549281" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.105443 0.0392022 0.001" pos="-0.263481 -0.405351 0.587027" quat="0.454043 -0.0508869 0.266512 0.848662" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0432748 0.015 0.001" pos="0.231281 -0.72556 0.631504" quat="0.649596 0.53299 -0.313888 0.442064" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0902166 0.0374616 0.001" pos="0.212662 -0.309095 0.624844" quat="0.77297 -0.290836 -0.0370119 0.562639" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.110924 0.0393008 0.001" pos="-0.281734 -0.410195 0.795287" quat="-0.0478826 -0.0792818 -0.617472 0.781121" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0432494 0.0194572 0.001" pos="0.156779 -0.271801 0.512552" quat="0.652386 -0.078607 0.180993 0.731748" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0401439 0.0168286 0.001" pos="-0.0564202 -0.318473 0.755854" quat="0.923659 -0.0173744 0.19749 0.327948" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0729873 0.0309917 0.001" pos="0.152127 -0.513578 0.680358" quat="0.973264 -0.101667 0.0663455 0.194986" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0963578 0.04062 0.001" pos="0.151988 -0.764189 0.386988" quat="0.35414 0.675954 -0.0473736 -0.644536" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0488812 0.0167102 0.001" pos="-0.212793 -0.457206 0.592052" quat="0.326012 -0.189291 0.00362455 0.926214" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.123162 0.0465006 0.001" pos="-0.135785 -0.379385 0.69041" quat="0.767132 0.221401 -0.149325 0.58326" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0460036 0.015 0.001" pos="-0.154879 -0.635885 0.726624" quat="0.788501 -0.0829431 -0.589776 0.153464" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0562723 0.0172103 0.001" pos="0.287525 -0.625932 0.630031" quat="0.767411 0.0899722 -0.43515 0.462201" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.092236 0.0293565 0.001" pos="0.0367143 -0.812387 0.49352" quat="0.400128 0.0832016 0.0421349 -0.911702" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0776527 0.030392 0.001" pos="0.192059 -0.818057 0.617036" quat="0.450244 -0.253007 -0.0962142 -0.850888" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.116337 0.0394105 0.001" pos="-0.143802 -0.526513 0.65685" quat="0.0899701 -0.157396 0.26857 0.946045" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0681066 0.0211436 0.001" pos="0.180683 -0.711594 0.504378" quat="0.928419 -0.359012 -0.043986 -0.0849356" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.10134 0.0437016 0.001" pos="-0.202582 -0.419558 0.843443" quat="0.209764 -0.343625 0.0769335 -0.912142" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0473157 0.0210078 0.001" pos="-0.18586 -0.455515 0.680032" quat="0.778167 -0.0996994 -0.527132 0.326571" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.108104 0.034539 0.001" pos="-0.154946 -0.507502 0.884503" quat="0.609362 -0.292143 -0.29374 -0.676053" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0413465 0.015 0.001" pos="-0.0072753 -0.586789 0.718742" quat="0.166939 -0.662373 0.345312 -0.643548" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.059495 0.0200645 0.001" pos="0.242329 -0.686671 0.604816" quat="0.881005 0.256168 -0.320173 0.236003" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.109861 0.0387406 0.001" pos="-0.0210719 -0.522018 0.714295" quat="0.345959 0.301971 -0.167213 0.872448" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.095406 0.0353966 0.001" pos="-0.219609 -0.561378 0.698167" quat="0.524593 0.0521593 -0.14753 0.836849" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.121964 0.044746 0.001" pos="0.217348 -0.551668 0.565886" quat="0.98004 -0.149907 0.129785 -0.0143543" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0774825 0.0314127 0.001" pos="0.162696 -0.81791 0.559708" quat="0.471884 0.190688 -0.109357 -0.853818" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0415237 0.0151589 0.001" pos="-0.0811463 -0.33743 0.767943" quat="0.853937 0.317668 0.0872306 0.402827" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0561567 0.0233252 0.001" pos="-0.214072 -0.449103 0.863468" quat="0.230976 -0.337448 0.364287 -0.836704" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.124825 0.05 0.001" pos="0.0137019 -0.754697 0.599779" quat="0.20261 -0.37701 -0.0887287 -0.899411" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0662765 0.0290669 0.001" pos="-0.194853 -0.703184 0.610478" quat="0.320004 0.265723 -0.153353 -0.896366" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0652115 0.0225462 0.001" pos="0.19151 -0.774284 0.618085" quat="0.421077 -0.385032 -0.161361 -0.805237" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.111899 0.05 0.001" pos="0.142361 -0.837493 0.543521" quat="0.460182 0.224613 -0.162155 -0.843497" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.100444 0.0383327 0.001" pos="-0.146635 -0.59919 0.76635" quat="0.691511 0.332747 -0.362229 0.529039" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0849064 0.0305734 0.001" pos="0.208639 -0.256488 0.537912" quat="0.85343 -0.47387 -0.0178948 0.216294" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0425476 0.0166664 0.001" pos="0.203404 -0.795393 0.57887" quat="0.411597 -0.288095 0.307053 -0.808274" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.108364 0.0405823 0.001" pos="0.0202944 -0.231169 0.582687" quat="0.325851 0.00579725 -0.405215 0.85416" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0880647 0.0317397 0.001" pos="0.306629 -0.582541 0.615852" quat="0.817485 -0.0107558 -0.245967 0.520675" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.106901 0.0459528 0.001" pos="-0.0606444 -0.386965 0.88382" quat="0.803 -0.0473447 -0.566156 -0.180047" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0506905 0.0212893 0.001" pos="0.236697 -0.369919 0.601607" quat="0.851921 -0.126108 -0.267272 -0.432312" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.122164 0.0495758 0.001" pos="-0.0617757 -0.390232 0.892795" quat="0.848144 -0.0506445 -0.515364 -0.111743" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0598261 0.0237034 0.001" pos="-0.183885 -0.400111 0.799947" quat="0.189341 -0.214577 -0.0309107 -0.95768" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0514997 0.0198222 0.001" pos="-0.100001 -0.382047 0.78929" quat="0.875038 0.00525952 -0.12429 0.467795" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.10738 0.0412211 0.001" pos="-0.120194 -0.607592 0.70737" quat="0.286813 -0.0698946 0.119177 -0.947971" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.119153 0.0460718 0.001" pos="0.243085 -0.263504 0.557021" quat="0.954748 -0.245227 -0.0649792 0.155237" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.116732 0.0355929 0.001" pos="0.21043 -0.314654 0.571208" quat="0.858637 0.144434 0.306357 0.384744" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.103054 0.0443949 0.001" pos="0.198344 -0.325236 0.712366" quat="0.899086 0.17983 0.0169656 0.39877" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0441271 0.0160271 0.001" pos="0.221653 -0.376765 0.565523" quat="0.846626 -0.318438 0.0415081 -0.424381" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0568513 0.0231695 0.001" pos="0.172157 -0.800707 0.485286" quat="0.712128 0.0804253 -0.126451 -0.685868" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0745016 0.0295277 0.001" pos="0.169979 -0.790932 0.471804" quat="0.669605 0.620163 0.0120858 -0.408512" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0837149 0.0281335 0.001" pos="0.189812 -0.476293 0.661054" quat="0.938589 -0.00390852 -0.151291 -0.310075" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0670905 0.0263909 0.001" pos="0.249819 -0.389147 0.580965" quat="0.892427 0.121278 -0.187401 -0.392106" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0425352 0.0154237 0.001" pos="0.065346 -0.778255 0.533828" quat="0.319541 0.00562539 -0.382053 -0.86712" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0821012 0.0290497 0.001" pos="0.260682 -0.399936 0.584496" quat="0.73513 -0.521591 0.134305 -0.41169" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0413901 0.015 0.001" pos="0.236888 -0.362968 0.543984" quat="0.873005 0.34335 0.015169 -0.346039" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0602684 0.0192052 0.001" pos="0.16156 -0.408883 0.727959" quat="0.318323 -0.553021 -0.324977 -0.698018" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.040208 0.0150474 0.001" pos="0.0744844 -0.520251 0.623256" quat="0.832804 -0.117691 0.0483914 0.538744" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0556821 0.019017 0.001" pos="-0.0406382 -0.480689 0.670355" quat="0.541438 -0.128434 0.0839563 0.82662" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.042633 0.0183241 0.001" pos="0.251363 -0.362406 0.557271" quat="0.90956 -0.20636 0.161135 -0.322726" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0478752 0.0158989 0.001" pos="-0.204684 -0.670695 0.622556" quat="0.0462235 0.288292 -0.361599 -0.885436" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.112849 0.0350263 0.001" pos="-0.038526 -0.533275 0.749048" quat="0.0921489 0.28883 -0.042876 0.95197" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0647363 0.0286262 0.001" pos="0.310374 -0.676823 0.510584" quat="0.911359 0.170687 0.356644 -0.114432" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0669704 0.0227516 0.001" pos="0.0234924 -0.544719 0.767268" quat="0.862866 -0.0055458 -0.504372 -0.0322523" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.054216 0.0243091 0.001" pos="0.0256038 -0.553299 0.625688" quat="0.052241 -0.448739 -0.0946948 -0.887095" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.105693 0.0365193 0.001" pos="-0.214078 -0.527841 0.681034" quat="0.402009 -0.133672 -0.129136 0.896574" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.117537 0.05 0.001" pos="0.130427 -0.248 0.670047" quat="0.584433 0.455674 -0.324827 0.587611" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.056934 0.021314 0.001" pos="-0.163248 -0.42572 0.851368" quat="0.0980214 -0.300768 0.00530086 -0.948632" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0812349 0.0297116 0.001" pos="-0.239835 -0.693291 0.619584" quat="0.0902051 0.309698 -0.391176 -0.861935" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0601625 0.0267674 0.001" pos="0.0880384 -0.536863 0.734289" quat="0.751278 -0.203535 -0.431692 0.455847" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0834074 0.0289248 0.001" pos="0.0952423 -0.583663 0.654053" quat="0.781092 -0.159937 -0.44113 -0.41197" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.116766 0.0379465 0.001" pos="0.314252 -0.557364 0.624097" quat="0.763942 0.295128 -0.026635 0.573221" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0931532 0.0319733 0.001" pos="0.206575 -0.805852 0.501134" quat="0.622483 0.394376 0.0361014 -0.67504" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0623861 0.0238391 0.001" pos="-0.131911 -0.595498 0.689943" quat="0.620004 0.360556 -0.202477 0.666781" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0464939 0.015 0.001" pos="0.121221 -0.566122 0.710252" quat="0.870726 0.375517 0.0355218 0.315534" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0720221 0.0298911 0.001" pos="0.130915 -0.664451 0.686808" quat="0.829023 0.387942 -0.0952826 -0.391336" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0610276 0.0263533 0.001" pos="-0.193914 -0.472232 0.837965" quat="0.374849 -0.262909 8.52457e-05 -0.889026" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.114221 0.035664 0.001" pos="0.150502 -0.410354 0.780805" quat="0.145937 -0.617929 -0.130582 -0.761455" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0865385 0.0269504 0.001" pos="0.117684 -0.47719 0.530894" quat="0.883046 0.00325788 0.167132 0.438504" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0697514 0.0306651 0.001" pos="0.149308 -0.760875 0.631139" quat="0.151508 -0.400567 0.111158 -0.896792" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0992371 0.0440709 0.001" pos="-0.0610098 -0.43315 0.860165" quat="0.807089 0.412322 -0.366734 0.21001" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.075961 0.0328118 0.001" pos="-0.136546 -0.290096 0.732049" quat="0.648842 0.0714274 0.411406 0.636118" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0671847 0.027507 0.001" pos="0.0831447 -0.5574 0.654794" quat="0.719963 -0.142203 -0.571258 -0.367555" material="leaf"/>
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
    <body name="avocado" pos="0.0466292 -0.330095 0.551735" quat="0.992934 -0.0842427 -0.0835769 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0180576 0.0180576 0.0233112" pos="0 0 -0.00573399" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0134794 0.0134794 0.0215046" pos="0 0 0.0075406" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0270451 0.00191541 0.00109433 0.0557655" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00191541 0.00109433 0.0557655 0.00766166 0.00437732 0.0844859" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00766166 0.00437732 0.0844859 0.0172387 0.00984896 0.113206" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0190966 -0.0352553 0.512824" xyaxes="-0.984594 -0.174857 0 -0.0205328 0.115617 0.993082" fovy="69.4"/>
  </worldbody>
</mujoco>
