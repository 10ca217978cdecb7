<mujoco model="hard-v2-295">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.340943" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.340943 -0.0775252 -0.49509 0.507793" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0775252 -0.49509 0.507793 -0.102613 -0.488323 0.626909" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.102613 -0.488323 0.626909 -0.15882 -0.472791 0.697075" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.102613 -0.488323 0.626909 -0.107924 -0.503435 0.711232" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.0775252 -0.49509 0.507793 -0.165108 -0.422488 0.588498" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.165108 -0.422488 0.588498 -0.214199 -0.342234 0.63602" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.165108 -0.422488 0.588498 -0.264875 -0.386881 0.61383" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="-0.0775252 -0.49509 0.507793 -0.095868 -0.511347 0.64769" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.095868 -0.511347 0.64769 -0.0899359 -0.523249 0.745063" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.095868 -0.511347 0.64769 -0.11813 -0.467293 0.726277" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.095868 -0.511347 0.64769 -0.146573 -0.54211 0.73307" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.340943 -0.0187043 -0.587871 0.582399" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.0187043 -0.587871 0.582399 0.0086295 -0.594213 0.735532" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.0086295 -0.594213 0.735532 -0.00765018 -0.645802 0.839731" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.0086295 -0.594213 0.735532 0.0636346 -0.572288 0.838267" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="-0.0187043 -0.587871 0.582399 -0.0549652 -0.692155 0.717601" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.0549652 -0.692155 0.717601 -0.0909413 -0.791177 0.781321" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.0549652 -0.692155 0.717601 -0.0873854 -0.724197 0.844311" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.0549652 -0.692155 0.717601 -0.0520678 -0.768366 0.795656" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="-0.0187043 -0.587871 0.582399 -0.0966696 -0.704623 0.717485" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.0966696 -0.704623 0.717485 -0.17817 -0.758739 0.782669" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.0966696 -0.704623 0.717485 -0.14877 -0.800622 0.773827" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.0966696 -0.704623 0.717485 -0.14214 -0.72022 0.83749" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.340943 0.039498 -0.568069 0.511547" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="0.039498 -0.568069 0.511547 0.107528 -0.574499 0.633086" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.107528 -0.574499 0.633086 0.108446 -0.586928 0.719548" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.107528 -0.574499 0.633086 0.170079 -0.541608 0.698627" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.107528 -0.574499 0.633086 0.157252 -0.547988 0.716016" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00848528" fromto="0.039498 -0.568069 0.511547 0.0236265 -0.574978 0.657614" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.0236265 -0.574978 0.657614 0.0132806 -0.606227 0.741022" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.0236265 -0.574978 0.657614 -0.0204232 -0.617868 0.749496" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.0236265 -0.574978 0.657614 0.0311641 -0.612327 0.762691" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.012" fromto="0.01 -0.5 0.340943 0.0901385 -0.463115 0.497723" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00848528" fromto="0.0901385 -0.463115 0.497723 0.102818 -0.438099 0.60498" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.102818 -0.438099 0.60498 0.149225 -0.419939 0.665349" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.102818 -0.438099 0.60498 0.147019 -0.422154 0.668092" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="0.102818 -0.438099 0.60498 0.148517 -0.435522 0.675011" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00848528" fromto="0.0901385 -0.463115 0.497723 0.181644 -0.417665 0.533505" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="0.181644 -0.417665 0.533505 0.245856 -0.398416 0.536413" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.181644 -0.417665 0.533505 0.220739 -0.364155 0.579492" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="0.181644 -0.417665 0.533505 0.230562 -0.35108 0.559464" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.012" fromto="0.01 -0.5 0.340943 0.0149336 -0.450926 0.561653" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00848528" fromto="0.0149336 -0.450926 0.561653 0.104829 -0.382105 0.697665" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.006" fromto="0.104829 -0.382105 0.697665 0.128427 -0.35975 0.823119" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.006" fromto="0.104829 -0.382105 0.697665 0.203387 -0.346588 0.76308" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00848528" fromto="0.0149336 -0.450926 0.561653 -0.0101291 -0.343761 0.650406" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00489898" fromto="-0.0101291 -0.343761 0.650406 0.0206775 -0.261821 0.694558" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.00489898" fromto="-0.0101291 -0.343761 0.650406 -0.00492781 -0.261336 0.684463" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.00489898" fromto="-0.0101291 -0.343761 0.650406 -0.0512778 -0.312664 0.742421" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.003" fromto="0.00769527 -0.296351 0.675952 0.0739607 -0.312996 0.660607" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0956291 0.0306571 0.001" pos="0.0264315 -0.714815 0.728124" quat="0.688579 -0.290145 0.317632 -0.583767" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0536407 0.0239808 0.001" pos="0.205886 -0.278819 0.770647" quat="0.539918 0.482579 0.395353 0.565067" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0632885 0.0255745 0.001" pos="-0.0733891 -0.714282 0.866052" quat="0.942788 0.0315367 -0.330217 0.033351" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0950393 0.0290559 0.001" pos="-0.105562 -0.607336 0.797462" quat="0.0193518 0.0992541 0.135957 0.98554" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0548959 0.0199765 0.001" pos="-0.199482 -0.746087 0.714469" quat="0.188096 0.251889 0.359691 -0.878518" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0943204 0.0331199 0.001" pos="0.202135 -0.35835 0.870215" quat="0.670303 -0.23716 -0.636283 -0.29932" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0436745 0.0186381 0.001" pos="-0.109748 -0.570054 0.769205" quat="0.892278 0.132843 -0.37649 -0.210827" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0993674 0.0365373 0.001" pos="-0.109799 -0.418022 0.778573" quat="0.590123 0.259947 0.0144099 0.764182" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.116769 0.0368929 0.001" pos="0.257228 -0.487849 0.629521" quat="0.93952 -0.241908 0.178998 -0.163529" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.068523 0.0278417 0.001" pos="0.0274837 -0.241534 0.615448" quat="0.839386 0.0388807 0.41437 0.349594" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0953599 0.0383747 0.001" pos="0.157119 -0.533255 0.799763" quat="0.959682 -0.152193 0.108356 0.210016" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.100624 0.032752 0.001" pos="-0.118449 -0.846953 0.773456" quat="0.771779 -0.108774 -0.0163638 -0.626305" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.114701 0.0352356 0.001" pos="0.195852 -0.453176 0.614632" quat="0.55909 -0.636786 -0.20242 0.490866" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0563503 0.0206087 0.001" pos="0.201999 -0.601204 0.732037" quat="0.857022 -0.281223 0.0106355 -0.431641" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.097571 0.038718 0.001" pos="-0.258041 -0.806927 0.749833" quat="0.0432595 0.100526 0.0979067 -0.98916" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0761561 0.029595 0.001" pos="-0.132761 -0.562125 0.688701" quat="0.536725 -0.347192 0.0374376 -0.768103" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.109089 0.0363163 0.001" pos="0.115641 -0.481524 0.819347" quat="0.693078 0.111664 -0.411843 -0.580998" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.09278 0.0397493 0.001" pos="-0.114502 -0.602311 0.67068" quat="0.659915 -0.142923 0.116358 -0.728386" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0694234 0.0229222 0.001" pos="-0.0482535 -0.630117 0.754884" quat="0.0876853 -0.182975 0.478416 -0.854371" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.100106 0.0399062 0.001" pos="0.00753483 -0.313922 0.77585" quat="0.709647 0.198468 -0.634383 0.233601" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0982866 0.0380296 0.001" pos="-0.0727421 -0.547491 0.784021" quat="0.292656 0.183191 -0.0950313 0.933682" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0629456 0.0195061 0.001" pos="-0.00292261 -0.568628 0.8037" quat="0.757827 -0.125249 -0.568741 0.294184" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0700772 0.0242973 0.001" pos="0.0724003 -0.299473 0.828581" quat="0.247864 0.355716 0.538107 0.722821" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0438342 0.015 0.001" pos="0.18955 -0.453341 0.644371" quat="0.954372 0.127362 0.0361156 -0.267672" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.124078 0.0425661 0.001" pos="0.15337 -0.562343 0.791911" quat="0.900651 -0.364268 -0.221062 0.0852533" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0987131 0.0350721 0.001" pos="0.0528081 -0.55344 0.859305" quat="0.669117 0.52571 -0.127655 0.509525" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0425332 0.015 0.001" pos="0.0779523 -0.256724 0.696478" quat="0.946644 -0.318778 -0.0299766 0.0367016" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0750589 0.0264581 0.001" pos="0.0201451 -0.639719 0.867338" quat="0.594597 -0.0268658 -0.545452 -0.590097" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.101077 0.0377893 0.001" pos="-0.176697 -0.781523 0.806058" quat="0.291236 -0.034899 0.28258 -0.913297" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0650742 0.0262692 0.001" pos="-0.0558127 -0.838094 0.733398" quat="0.817041 -0.0940012 0.326704 -0.465696" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0886409 0.0339421 0.001" pos="0.169504 -0.667509 0.716819" quat="0.810399 -0.372269 0.126699 -0.4343" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0963409 0.0384559 0.001" pos="0.0661257 -0.526875 0.824921" quat="0.629332 0.510826 0.0306774 0.584856" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0792543 0.0255626 0.001" pos="0.163401 -0.300613 0.558575" quat="0.525161 -0.00964614 0.0163533 0.850791" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0662378 0.0240482 0.001" pos="-0.107027 -0.802909 0.840042" quat="0.615665 -0.0082286 0.0531809 -0.786168" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.112518 0.0465567 0.001" pos="-0.205354 -0.566914 0.757404" quat="0.110214 -0.200629 0.420689 -0.87785" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0979014 0.0365309 0.001" pos="-0.129936 -0.780012 0.866702" quat="0.518826 -0.484776 -0.458819 -0.534132" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0666207 0.0246704 0.001" pos="0.164796 -0.512575 0.696452" quat="0.728048 -0.263951 0.0482947 -0.630827" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0534353 0.0170549 0.001" pos="-0.0621702 -0.236643 0.669247" quat="0.29551 -0.0175354 0.19089 0.93591" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.10138 0.0420338 0.001" pos="0.0862851 -0.572287 0.799035" quat="0.0366396 -0.474811 0.117045 -0.8715" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0811232 0.0359286 0.001" pos="-0.0926179 -0.790061 0.877424" quat="0.319406 0.623906 -0.31763 0.638617" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0682399 0.0299402 0.001" pos="-0.0202517 -0.482375 0.730873" quat="0.957798 -0.118302 -0.156307 0.210226" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0738649 0.0320987 0.001" pos="0.0931749 -0.401221 0.724821" quat="-0.0328005 0.49025 0.3145 0.8122" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0600325 0.0214797 0.001" pos="0.224966 -0.529383 0.690601" quat="0.977476 0.0233791 0.168117 0.125421" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.070629 0.0257716 0.001" pos="0.196606 -0.488884 0.668981" quat="0.813267 -0.402707 0.131413 -0.398941" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0806829 0.0314735 0.001" pos="0.00789607 -0.836366 0.765068" quat="0.866408 -0.250367 0.279649 -0.329317" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0549389 0.0172785 0.001" pos="-0.269571 -0.371635 0.62193" quat="0.0422218 0.00832045 -0.154184 -0.987104" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0869949 0.0346114 0.001" pos="-0.157734 -0.294771 0.572633" quat="0.769073 -0.245704 0.0591904 0.587071" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0443861 0.0175863 0.001" pos="0.050069 -0.593858 0.798429" quat="0.936737 -0.0894852 -0.324515 0.0959527" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.103614 0.0370759 0.001" pos="0.120802 -0.562994 0.745499" quat="0.955151 -0.114046 -0.263891 0.0709996" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0911406 0.031248 0.001" pos="0.312028 -0.412493 0.612143" quat="0.7869 -0.474342 -0.302111 -0.254003" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.106875 0.0352319 0.001" pos="0.0369073 -0.496065 0.744703" quat="0.407566 0.203121 -0.0085018 0.890258" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0440392 0.0153521 0.001" pos="-0.0719155 -0.463986 0.736386" quat="0.889428 -0.11778 -0.284272 0.337988" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.112118 0.0463483 0.001" pos="0.117417 -0.617471 0.813458" quat="0.339947 -0.48301 -0.00818926 -0.806889" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.110493 0.0491913 0.001" pos="-0.321639 -0.367299 0.695827" quat="0.0301165 -0.266499 0.270235 -0.924686" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0591571 0.0225641 0.001" pos="-0.203334 -0.279847 0.597431" quat="0.477352 -0.587704 -0.214583 0.617004" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0909597 0.029261 0.001" pos="0.174316 -0.271222 0.797251" quat="0.849184 -0.134135 -0.0772668 0.504901" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.105194 0.0472289 0.001" pos="0.172004 -0.548991 0.706942" quat="0.762061 -0.130268 -0.0664785 -0.630773" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0712459 0.0260951 0.001" pos="0.191172 -0.415195 0.8419" quat="0.911794 0.185109 -0.193562 -0.311287" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0973589 0.0369401 0.001" pos="0.0339285 -0.750374 0.86246" quat="0.918454 0.199445 -0.313077 0.136556" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0911314 0.0396886 0.001" pos="-0.0815774 -0.822291 0.68129" quat="0.656729 0.164892 0.320302 -0.662513" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.118815 0.05 0.001" pos="-0.105242 -0.900477 0.705109" quat="0.784431 -0.138037 0.372227 -0.47651" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0916139 0.0327046 0.001" pos="0.0427354 -0.307149 0.858569" quat="0.196704 0.243785 0.279599 0.90758" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0670758 0.0214043 0.001" pos="-0.0537818 -0.56072 0.719387" quat="0.200795 0.124916 -0.176023 0.955559" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0473467 0.0170762 0.001" pos="0.17333 -0.600068 0.744798" quat="0.66882 -0.436746 0.0246485 -0.601104" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0658642 0.0244758 0.001" pos="-0.210131 -0.336146 0.713437" quat="0.496322 0.511274 -0.417833 0.56363" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0917559 0.0322528 0.001" pos="0.0421234 -0.301601 0.807679" quat="0.291031 0.228283 0.209189 0.905222" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0702782 0.0307713 0.001" pos="0.0788134 -0.682714 0.755795" quat="0.882793 -0.00716859 0.0495965 -0.467081" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.111619 0.0431929 0.001" pos="-0.0465553 -0.176987 0.5997" quat="0.278874 -0.507788 -0.225823 0.783189" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.107881 0.0330915 0.001" pos="0.141647 -0.502979 0.755607" quat="0.627234 -0.275213 -0.292789 -0.667165" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.113563 0.0353744 0.001" pos="0.172026 -0.268599 0.522134" quat="0.61371 0.0141648 0.253679 0.747534" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0585115 0.0241698 0.001" pos="0.105625 -0.525768 0.804422" quat="0.806577 -0.44329 -0.0685239 0.38501" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.108044 0.0427793 0.001" pos="-0.139047 -0.394073 0.770866" quat="0.333422 -0.179367 0.145082 -0.914116" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.106909 0.0441629 0.001" pos="-0.0823001 -0.613517 0.882184" quat="0.701232 -0.0515914 -0.411695 0.579758" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0729368 0.02718 0.001" pos="-0.260011 -0.419074 0.598447" quat="0.0403523 -0.0332034 0.375359 -0.925405" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0741734 0.0273172 0.001" pos="0.232147 -0.296013 0.701359" quat="0.864936 0.12906 0.367848 0.316097" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0750345 0.0295678 0.001" pos="0.094241 -0.438992 0.834533" quat="0.535333 -0.23961 -0.0944304 -0.804418" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.10247 0.0358156 0.001" pos="-0.206405 -0.626676 0.831847" quat="0.425282 -0.0958868 -0.355823 0.826638" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0730219 0.0305727 0.001" pos="0.0828696 -0.388333 0.701223" quat="0.359498 0.34497 -0.213349 0.840381" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0476889 0.0156379 0.001" pos="-0.0565607 -0.655999 0.795271" quat="0.243676 0.0421368 0.00742363 -0.968913" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0793241 0.0271035 0.001" pos="0.214513 -0.525551 0.643966" quat="0.92914 0.262605 0.219508 0.139836" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0555056 0.0244311 0.001" pos="-0.0769832 -0.64287 0.852196" quat="-0.0193383 0.0891132 0.428372 0.89899" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0821711 0.0254673 0.001" pos="-0.175072 -0.491071 0.779103" quat="0.228641 0.0982495 -0.383976 0.889176" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0441405 0.0165229 0.001" pos="0.0483455 -0.655402 0.807578" quat="0.932563 0.216861 -0.154428 -0.243822" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.114233 0.05 0.001" pos="-0.13088 -0.830535 0.649447" quat="0.569938 0.329842 0.161702 -0.735002" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.104764 0.0398814 0.001" pos="-0.190712 -0.785834 0.880833" quat="0.0153297 0.557648 0.0426855 0.828838" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0573859 0.0217235 0.001" pos="-0.0249594 -0.734675 0.879424" quat="0.94945 0.172477 -0.260698 -0.028872" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0790102 0.0305733 0.001" pos="0.122001 -0.605287 0.770814" quat="0.924461 0.364961 -0.0965496 0.0534145" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0493409 0.0167255 0.001" pos="0.0496507 -0.567003 0.7737" quat="0.869782 0.141982 -0.285721 0.376409" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.082993 0.0293478 0.001" pos="0.0318504 -0.219011 0.612882" quat="0.700902 -0.33455 0.218081 0.590977" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0728066 0.0282493 0.001" pos="-0.15515 -0.470494 0.777939" quat="0.559726 0.33197 -0.092727 0.753594" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0641643 0.0257201 0.001" pos="0.0126055 -0.27087 0.743797" quat="0.864044 0.264855 -0.107589 0.414372" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.117183 0.0375176 0.001" pos="0.19794 -0.658753 0.771698" quat="0.719161 0.383757 -0.485747 -0.315575" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0902823 0.0286288 0.001" pos="-0.188424 -0.396147 0.695061" quat="0.385388 -0.123402 0.0706396 0.911734" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0519802 0.0158007 0.001" pos="-0.0531331 -0.498255 0.720675" quat="0.845628 -0.409105 -0.294582 -0.175407" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.10586 0.0361758 0.001" pos="0.0966398 -0.346968 0.728159" quat="0.576466 -0.0311484 -0.541752 0.610918" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0531742 0.023369 0.001" pos="0.0288402 -0.555591 0.783936" quat="0.722228 0.304144 -0.186223 0.592625" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0693385 0.0291077 0.001" pos="0.293315 -0.425176 0.472035" quat="0.822967 0.322626 0.336483 -0.32468" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0998674 0.0429855 0.001" pos="0.0234252 -0.18803 0.610914" quat="0.603855 -0.404747 0.109388 0.677918" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.116263 0.0385228 0.001" pos="-0.0371647 -0.841186 0.838715" quat="0.816332 -0.064006 -0.0285382 -0.573316" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.103587 0.0449815 0.001" pos="-0.0790176 -0.839333 0.833324" quat="0.699368 0.178826 -0.183648 -0.667218" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0696357 -0.298405 0.3" quat="0.944817 0 0 -0.3276" material="board"/>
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
    <body name="avocado" pos="0.0403643 -0.338405 0.588329" quat="0.992461 -0.0559302 0.109057 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0224133 0.0224133 0.0235445" pos="0 0 -0.00421292" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0180445 0.0180445 0.0222172" pos="0 0 0.00554028" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0257575 0.00187126 0.00186841 0.043905" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00187126 0.00186841 0.043905 0.00748505 0.00747365 0.0620525" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00748505 0.00747365 0.0620525 0.0168414 0.0168157 0.0802" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0947903 0.0323549 0.594491" xyaxes="-0.985821 0.167799 0 -0.000185783 -0.00109148 0.999999" fovy="69.4"/>
  </worldbody>
</mujoco>
