<mujoco model="hard-v2-194">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.351559" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.351559 0.128905 -0.474744 0.611185" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.128905 -0.474744 0.611185 0.126479 -0.371757 0.773884" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.126479 -0.371757 0.773884 0.110136 -0.337226 0.825424" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.126479 -0.371757 0.773884 0.126886 -0.331404 0.807837" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.126479 -0.371757 0.773884 0.119393 -0.353342 0.853887" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.128905 -0.474744 0.611185 0.268232 -0.466034 0.715967" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.268232 -0.466034 0.715967 0.358488 -0.490403 0.807857" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.268232 -0.466034 0.715967 0.35177 -0.411164 0.775528" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.268232 -0.466034 0.715967 0.37054 -0.478591 0.773726" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.351559 -0.0212442 -0.449124 0.49933" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.0069282" fromto="-0.0212442 -0.449124 0.49933 -0.0254384 -0.358723 0.542277" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.0254384 -0.358723 0.542277 -0.0564001 -0.304474 0.587222" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.0254384 -0.358723 0.542277 -0.0256463 -0.315952 0.59089" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="-0.0254384 -0.358723 0.542277 -0.0130024 -0.29738 0.540563" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="-0.0212442 -0.449124 0.49933 -0.0981649 -0.401733 0.574401" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.0981649 -0.401733 0.574401 -0.122429 -0.34846 0.637074" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.0981649 -0.401733 0.574401 -0.113588 -0.357765 0.64921" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.0981649 -0.401733 0.574401 -0.152775 -0.392715 0.641453" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="-0.0212442 -0.449124 0.49933 -0.0177453 -0.334436 0.551944" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.0177453 -0.334436 0.551944 -0.0417659 -0.282968 0.569814" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.0177453 -0.334436 0.551944 -0.0476746 -0.283442 0.56632" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.0177453 -0.334436 0.551944 0.00195631 -0.281594 0.571146" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.012" fromto="0.01 -0.5 0.351559 -0.0849532 -0.502598 0.574901" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="-0.0849532 -0.502598 0.574901 -0.113532 -0.449291 0.709659" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.113532 -0.449291 0.709659 -0.171094 -0.423178 0.786039" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.113532 -0.449291 0.709659 -0.192175 -0.398628 0.781084" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="-0.0849532 -0.502598 0.574901 -0.170819 -0.419536 0.703396" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.170819 -0.419536 0.703396 -0.209225 -0.337576 0.771502" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="-0.170819 -0.419536 0.703396 -0.257833 -0.356303 0.749865" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.170819 -0.419536 0.703396 -0.189265 -0.329008 0.761419" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="-0.0849532 -0.502598 0.574901 -0.0752115 -0.48813 0.73235" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.0752115 -0.48813 0.73235 -0.0396033 -0.467569 0.841514" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="-0.0752115 -0.48813 0.73235 -0.128178 -0.481269 0.842347" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="-0.0752115 -0.48813 0.73235 -0.0344103 -0.492822 0.83806" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.012" fromto="0.01 -0.5 0.351559 -0.0185902 -0.61493 0.529153" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="-0.0185902 -0.61493 0.529153 -0.0969463 -0.745195 0.586391" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="-0.0969463 -0.745195 0.586391 -0.18388 -0.791976 0.623836" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.0969463 -0.745195 0.586391 -0.143031 -0.842687 0.574669" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.0069282" fromto="-0.0185902 -0.61493 0.529153 -0.0184489 -0.755465 0.609354" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="-0.0184489 -0.755465 0.609354 0.0183741 -0.865926 0.631315" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="-0.0184489 -0.755465 0.609354 -0.0552502 -0.834398 0.675818" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.004" fromto="-0.0184489 -0.755465 0.609354 -0.0703039 -0.844922 0.669025" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.0069282" fromto="-0.0185902 -0.61493 0.529153 -0.0968444 -0.727674 0.587829" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.004" fromto="-0.0968444 -0.727674 0.587829 -0.164018 -0.770783 0.641271" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.004" fromto="-0.0968444 -0.727674 0.587829 -0.187992 -0.779813 0.637154" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.004" fromto="-0.0968444 -0.727674 0.587829 -0.188955 -0.762808 0.649327" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.012" fromto="0.01 -0.5 0.351559 0.0864531 -0.59884 0.532699" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.0069282" fromto="0.0864531 -0.59884 0.532699 0.123022 -0.589387 0.693351" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.004" fromto="0.123022 -0.589387 0.693351 0.164779 -0.613883 0.78244" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.004" fromto="0.123022 -0.589387 0.693351 0.149329 -0.637537 0.801563" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.004" fromto="0.123022 -0.589387 0.693351 0.103118 -0.596766 0.794874" material="bark"/>
    <geom name="branch_51" type="capsule" size="0.0069282" fromto="0.0864531 -0.59884 0.532699 0.120071 -0.663375 0.668542" material="bark"/>
    <geom name="branch_52" type="capsule" size="0.00489898" fromto="0.120071 -0.663375 0.668542 0.111369 -0.691215 0.767" material="bark"/>
    <geom name="branch_53" type="capsule" size="0.00489898" fromto="0.120071 -0.663375 0.668542 0.108376 -0.716139 0.767871" material="bark"/>
    <geom name="branch_54" type="capsule" size="0.0069282" fromto="0.0864531 -0.59884 0.532699 0.211403 -0.663344 0.585574" material="bark"/>
    <geom name="branch_55" type="capsule" size="0.00489898" fromto="0.211403 -0.663344 0.585574 0.272839 -0.735815 0.606294" material="bark"/>
    <geom name="branch_56" type="capsule" size="0.00489898" fromto="0.211403 -0.663344 0.585574 0.261763 -0.741986 0.642581" material="bark"/>
    <geom name="branch_57" type="capsule" size="0.003" fromto="0.128192 -0.444476 0.659002 0.0399935 -0.372675 0.612237" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0945057 0.0284489 0.001" pos="0.246594 -0.744022 0.688157" quat="0.581363 -0.466191 -0.248248 -0.618915" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.111411 0.0347353 0.001" pos="0.191627 -0.743137 0.754717" quat="0.591671 0.579159 -0.285698 -0.482574" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0632565 0.0246545 0.001" pos="-0.23139 -0.731006 0.639567" quat="0.213672 -0.154557 -0.531368 0.805049" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0457818 0.0202374 0.001" pos="-0.170657 -0.368352 0.644319" quat="0.0219878 -0.0764537 -0.0501063 -0.995571" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0653716 0.021751 0.001" pos="-0.121712 -0.831552 0.631043" quat="0.7598 0.134011 -0.198698 -0.604371" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0982073 0.038025 0.001" pos="-0.0802064 -0.929139 0.596107" quat="0.614741 0.263573 0.20031 -0.71589" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0758354 0.0331726 0.001" pos="0.368201 -0.483188 0.861176" quat="0.717958 0.0508265 -0.694175 0.00861262" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.108041 0.046398 0.001" pos="0.314898 -0.501754 0.922356" quat="0.113242 -0.556809 -0.0836476 -0.818622" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0569226 0.0254412 0.001" pos="0.145826 -0.764181 0.731763" quat="0.832879 0.209972 -0.0570965 -0.508886" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0558835 0.0217171 0.001" pos="0.163852 -0.658026 0.800823" quat="0.750694 0.553432 -0.0614292 0.355525" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.124427 0.05 0.001" pos="0.0120798 -0.618095 0.818807" quat="0.752817 -0.374335 0.203123 -0.501878" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0941716 0.0420171 0.001" pos="-0.257522 -0.69375 0.614415" quat="0.319315 -0.0027616 0.317397 0.892911" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0826747 0.0278433 0.001" pos="0.176413 -0.270198 0.818989" quat="0.683575 -0.594281 -0.299384 0.299875" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0896839 0.0398724 0.001" pos="0.0744921 -0.499549 0.794781" quat="0.54101 0.212393 0.0786351 0.809947" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0923749 0.0360464 0.001" pos="-0.1267 -0.31725 0.572091" quat="0.141614 0.0930066 0.0558268 0.983961" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0534525 0.0183989 0.001" pos="-0.156973 -0.363497 0.820778" quat="0.814719 0.157835 -0.347631 0.436433" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0742322 0.0308239 0.001" pos="-0.164006 -0.819509 0.70522" quat="0.730981 -0.201418 -0.333321 -0.560352" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0518114 0.0204243 0.001" pos="-0.189592 -0.50565 0.832468" quat="0.195246 -0.0476288 0.572556 -0.794853" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.100101 0.0425919 0.001" pos="0.0848645 -0.710765 0.728095" quat="0.53179 0.112111 -0.156965 -0.824616" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0989089 0.0415342 0.001" pos="0.13914 -0.719851 0.770085" quat="0.637458 -0.171349 0.122777 -0.741089" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0746743 0.0330764 0.001" pos="0.191968 -0.393011 0.881345" quat="0.680223 -0.660258 -0.0162381 -0.317951" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0566069 0.0207942 0.001" pos="0.420483 -0.464567 0.783023" quat="0.93166 -0.254736 0.123917 0.227515" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0520256 0.0167163 0.001" pos="-0.0193513 -0.856613 0.696918" quat="0.789452 0.396456 -0.458195 -0.0982104" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.100658 0.0365788 0.001" pos="-0.267242 -0.679107 0.664882" quat="0.38136 -0.126967 -0.443114 0.801308" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0677443 0.0242428 0.001" pos="0.418586 -0.411588 0.766742" quat="0.812674 -0.3604 -0.141237 0.435575" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0526606 0.0210256 0.001" pos="0.230093 -0.603017 0.77155" quat="0.919567 -0.379831 0.031272 0.0956389" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.103676 0.0435415 0.001" pos="-0.249437 -0.240731 0.724242" quat="0.731667 0.00629155 0.153254 0.664181" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.109876 0.0353352 0.001" pos="0.0277659 -0.2097 0.512435" quat="0.844521 0.121731 0.290131 0.433347" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0918138 0.0354376 0.001" pos="-0.210713 -0.772012 0.741232" quat="-0.0768181 0.622688 0.152843 0.763542" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0575784 0.0205502 0.001" pos="-0.0230282 -0.897109 0.668517" quat="0.365503 -0.347556 0.0536659 -0.861819" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0533116 0.0175235 0.001" pos="-0.0161999 -0.254172 0.516336" quat="0.57939 -0.296963 0.225428 0.724777" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0868062 0.0312695 0.001" pos="-0.232361 -0.377395 0.854041" quat="0.429839 -0.412677 -0.408293 -0.691543" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.107801 0.0450173 0.001" pos="-0.0161909 -0.201505 0.48279" quat="0.629992 -0.195353 0.351142 0.664565" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0719946 0.0315209 0.001" pos="0.0707096 -0.51921 0.777696" quat="0.492245 -0.172659 -0.478437 0.706386" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.10375 0.0447413 0.001" pos="0.284007 -0.82525 0.563962" quat="0.504634 0.59459 -0.103913 -0.617259" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0917294 0.0312114 0.001" pos="0.148853 -0.654815 0.84528" quat="0.826431 0.0814658 -0.400644 0.387116" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0636822 0.0269634 0.001" pos="-0.185161 -0.83454 0.563693" quat="0.325765 0.483592 -0.197461 -0.788052" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.086767 0.0325512 0.001" pos="-0.00690803 -0.912575 0.641142" quat="0.844546 0.0418192 0.127932 -0.518291" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.106346 0.037713 0.001" pos="0.166932 -0.373067 0.904623" quat="0.457266 -0.675772 -0.21864 -0.535197" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.076767 0.0288052 0.001" pos="-0.126984 -0.310002 0.645655" quat="0.720929 -0.0470145 -0.27507 0.63434" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0453664 0.0177561 0.001" pos="0.163886 -0.730933 0.755133" quat="0.90431 0.344998 -0.16985 -0.18534" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0898942 0.0337018 0.001" pos="0.0274532 -0.577531 0.838121" quat="0.873651 0.177819 -0.0906484 -0.443732" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0704505 0.0298943 0.001" pos="0.119296 -0.436448 0.859408" quat="0.656024 -0.22525 -0.120829 -0.710138" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0444348 0.015 0.001" pos="0.058365 -0.857042 0.659399" quat="0.949069 0.00463645 -0.289965 -0.123152" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.110986 0.0333629 0.001" pos="0.0820934 -0.459805 0.909985" quat="0.506964 -0.308149 0.0492372 -0.803497" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.090584 0.038008 0.001" pos="0.0547592 -0.449689 0.811211" quat="0.929553 0.304025 0.101046 0.182456" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.10731 0.0359679 0.001" pos="-0.204135 -0.240073 0.701972" quat="0.479535 -0.527161 -0.195751 0.673669" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0988078 0.0382277 0.001" pos="-0.241789 -0.831866 0.579992" quat="0.334381 0.350766 -0.0696532 -0.871952" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.104731 0.0352186 0.001" pos="-0.187212 -0.878688 0.650135" quat="0.683687 0.0473185 -0.0916687 -0.722447" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0430336 0.0182622 0.001" pos="-0.190009 -0.865857 0.59965" quat="0.212379 -0.223931 -0.0105806 -0.951125" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0416435 0.0181418 0.001" pos="0.153086 -0.63212 0.732687" quat="0.884902 0.135359 -0.242151 -0.374152" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.11088 0.0353291 0.001" pos="-0.201444 -0.81863 0.537212" quat="0.391741 0.253546 0.231256 -0.853683" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.120276 0.0475741 0.001" pos="-0.204974 -0.268185 0.633256" quat="0.529448 0.163547 0.29739 0.777494" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0719008 0.0218341 0.001" pos="-0.188817 -0.499972 0.808581" quat="0.540444 -0.176795 -0.15937 -0.80701" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.087674 0.029851 0.001" pos="0.204251 -0.285967 0.768266" quat="0.936619 -0.0180631 0.125425 0.326629" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.11875 0.047114 0.001" pos="0.0176883 -0.600403 0.778356" quat="0.758455 -0.455596 0.235149 -0.402348" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0641156 0.0242866 0.001" pos="-0.249504 -0.32709 0.679413" quat="0.551796 -0.19214 0.347013 0.733611" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0795571 0.0261386 0.001" pos="-0.173913 -0.820789 0.554516" quat="0.56627 0.0810561 0.435968 -0.694766" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.107551 0.046659 0.001" pos="0.160866 -0.499375 0.834927" quat="0.809601 -0.26731 -0.376367 0.362545" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0415079 0.0160091 0.001" pos="-0.230758 -0.760497 0.621673" quat="0.287508 -0.0504522 -0.10036 0.951169" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0766987 0.0289329 0.001" pos="0.00642251 -0.90174 0.684201" quat="0.690859 -0.599161 0.225312 -0.336089" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.118823 0.05 0.001" pos="-0.266561 -0.235985 0.691933" quat="0.629956 -0.265606 0.0362723 0.728898" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0447001 0.0159934 0.001" pos="0.409905 -0.498257 0.778552" quat="0.932677 -0.246446 0.263393 -0.000924821" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.107785 0.0451174 0.001" pos="-0.0941653 -0.309892 0.696235" quat="0.762952 0.280573 -0.219268 0.539542" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.122764 0.042167 0.001" pos="-0.249051 -0.373028 0.898529" quat="0.564446 -0.191978 -0.662605 -0.453322" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.123209 0.0381315 0.001" pos="-0.168822 -0.282052 0.507795" quat="0.0514309 -0.204747 0.0774273 0.974391" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.107222 0.0472904 0.001" pos="-0.163717 -0.288364 0.75993" quat="0.704475 0.218913 0.227292 0.635713" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.104379 0.0313816 0.001" pos="0.0346516 -0.62151 0.810217" quat="0.0516099 -0.267181 -0.0643286 -0.960111" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0650076 0.0291716 0.001" pos="-0.215252 -0.755856 0.565511" quat="0.123218 -0.291191 0.00318138 0.948691" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.121295 0.0371916 0.001" pos="0.0639735 -0.23966 0.813198" quat="0.51635 0.130728 0.212577 0.819209" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0934303 0.0375177 0.001" pos="-0.191218 -0.765648 0.71233" quat="0.175809 0.545628 -0.17133 0.801266" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0910012 0.036603 0.001" pos="-0.252783 -0.738127 0.683743" quat="-0.0365658 0.416715 0.663918 0.619858" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0836147 0.0354694 0.001" pos="0.278548 -0.442684 0.839919" quat="0.395519 0.478318 -0.267597 0.737" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.12009 0.0367534 0.001" pos="0.0245217 -0.207784 0.562759" quat="0.85543 -0.171809 -0.0565059 0.485313" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.105303 0.0341271 0.001" pos="-0.138941 -0.291232 0.682987" quat="0.775809 -0.274513 0.0106296 0.568023" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.054826 0.0230804 0.001" pos="-0.162782 -0.324955 0.647066" quat="0.583953 0.264225 0.226208 0.733494" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0551102 0.0222152 0.001" pos="-0.0673587 -0.263807 0.629241" quat="0.416429 0.422572 -0.351496 0.724203" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0571543 0.022368 0.001" pos="-0.0881587 -0.298239 0.523181" quat="0.375647 -0.148888 0.405649 0.81986" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0608995 0.0206963 0.001" pos="0.23879 -0.620883 0.767141" quat="0.966943 0.229309 0.0879689 -0.0685516" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0583726 0.0228586 0.001" pos="-0.260627 -0.300569 0.734465" quat="0.342979 -0.179112 0.276503 0.879676" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.063788 0.0227141 0.001" pos="-0.097581 -0.427343 0.876556" quat="0.319272 0.173581 -0.20209 0.909447" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0977467 0.0296376 0.001" pos="-0.233081 -0.739093 0.565537" quat="0.0931766 -0.222806 0.159551 0.957193" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0989881 0.0318776 0.001" pos="-0.0766837 -0.248083 0.611238" quat="0.763132 -0.339423 -0.102247 0.54034" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.117315 0.0361363 0.001" pos="0.0214665 -0.864703 0.779275" quat="0.763306 -0.455265 -0.311784 -0.335988" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.100191 0.0421046 0.001" pos="-0.313024 -0.371074 0.657658" quat="0.0136002 -0.351167 -0.0646172 0.933982" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.110317 0.0414841 0.001" pos="-0.126082 -0.373675 0.64409" quat="0.196014 -0.340462 -0.065244 -0.917283" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0412161 0.0179853 0.001" pos="-0.14153 -0.429001 0.835935" quat="0.578555 0.0321693 -0.0193716 0.814778" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0400698 0.0161281 0.001" pos="-0.184891 -0.804258 0.686404" quat="0.378683 -0.620291 -0.0599489 -0.684284" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0524114 0.0224113 0.001" pos="-0.198097 -0.828663 0.56142" quat="0.0194243 0.128676 -0.274727 -0.952675" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.102484 0.0349601 0.001" pos="-0.0994923 -0.428773 0.735363" quat="0.83059 -0.094766 -0.49554 -0.235753" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0472726 0.019025 0.001" pos="-0.181022 -0.513281 0.835555" quat="0.271959 0.00963598 0.154306 -0.949808" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0648276 0.0280482 0.001" pos="0.318623 -0.682285 0.605293" quat="0.984957 -0.126132 -0.0736913 0.0923003" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.11274 0.0420344 0.001" pos="-0.257566 -0.847514 0.526112" quat="0.115065 0.16552 0.373982 -0.905263" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0914735 0.0360214 0.001" pos="0.0287863 -0.844238 0.528912" quat="0.791374 0.181199 0.435577 -0.388801" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0896538 0.0313259 0.001" pos="-0.0451258 -0.925349 0.625044" quat="0.740472 0.00846226 0.32085 -0.590495" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.103338 0.0463775 0.001" pos="0.315974 -0.310164 0.749546" quat="0.621338 -0.263591 -0.241622 0.697193" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0905044 0.0289776 0.001" pos="-0.210987 -0.815695 0.566421" quat="0.413779 0.248032 0.171914 -0.858902" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0469505 0.0165447 0.001" pos="0.0950373 -0.658719 0.816219" quat="0.169761 -0.217644 0.168232 -0.946314" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.108143 0.0392424 0.001" pos="-0.0183905 -0.194252 0.486757" quat="0.449484 -0.464058 -0.0252944 0.762873" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0758299 0.0230861 0.001" pos="-0.0905604 -0.836936 0.757207" quat="0.107118 0.614018 -0.0643608 0.779337" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0410675 0.015 0.001" pos="0.0236638 -0.298302 0.579751" quat="0.957155 0.152311 0.0458675 0.241975" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0683363 0.0215537 0.001" pos="0.0771443 -0.620935 0.784582" quat="0.422065 0.324381 0.0937681 0.841336" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.105138 0.0331128 0.001" pos="0.317901 -0.376903 0.8775" quat="0.378456 0.514613 -0.205597 0.7414" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0499664 0.019962 0.001" pos="-0.0898802 -0.431589 0.846405" quat="0.834609 -0.00031699 -0.281888 0.473251" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0937807 -0.342342 0.3" quat="0.97469 0 0 -0.223562" material="board"/>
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
    <body name="avocado" pos="0.0162193 -0.382342 0.53078" quat="0.998922 -0.0273416 0.0375076 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0209246 0.0209246 0.0287678" pos="0 0 -0.00260408" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.018694 0.018694 0.0279473" pos="0 0 0.00342455" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0293719 0.00195373 0.000572661 0.0473863" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00195373 0.000572661 0.0473863 0.00781493 0.00229065 0.0654007" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00781493 0.00229065 0.0654007 0.0175836 0.00515395 0.0834152" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0326849 -0.0579243 0.568526" xyaxes="-0.999917 0.0128881 0 -0.00219432 -0.170246 0.985399" fovy="69.4"/>
  </worldbody>
</mujoco>
