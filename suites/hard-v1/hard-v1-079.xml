<mujoco model="hard-v1-079">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.282456" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.282456 -0.0491012 -0.649273 0.477325" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0491012 -0.649273 0.477325 -0.07012 -0.809439 0.539057" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.07012 -0.809439 0.539057 -0.135015 -0.908772 0.567673" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.07012 -0.809439 0.539057 -0.0419067 -0.905497 0.576812" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.07012 -0.809439 0.539057 -0.122044 -0.911372 0.569588" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.0491012 -0.649273 0.477325 -0.167981 -0.685972 0.628389" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.167981 -0.685972 0.628389 -0.283028 -0.734609 0.6941" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.167981 -0.685972 0.628389 -0.23869 -0.667177 0.722949" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.167981 -0.685972 0.628389 -0.280652 -0.705871 0.678343" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.282456 0.140946 -0.533961 0.476694" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00848528" fromto="0.140946 -0.533961 0.476694 0.180429 -0.586671 0.608096" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.006" fromto="0.180429 -0.586671 0.608096 0.184451 -0.626855 0.7112" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.006" fromto="0.180429 -0.586671 0.608096 0.217246 -0.575801 0.691597" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="0.140946 -0.533961 0.476694 0.243263 -0.595394 0.612586" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.243263 -0.595394 0.612586 0.325658 -0.640182 0.672093" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="0.243263 -0.595394 0.612586 0.338639 -0.656715 0.653468" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.282456 0.0642116 -0.433234 0.469731" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.0642116 -0.433234 0.469731 0.102489 -0.429577 0.598989" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.102489 -0.429577 0.598989 0.166523 -0.428714 0.660571" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.102489 -0.429577 0.598989 0.0892173 -0.438298 0.684911" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.102489 -0.429577 0.598989 0.088286 -0.392071 0.693907" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.0642116 -0.433234 0.469731 0.114034 -0.309217 0.560441" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.114034 -0.309217 0.560441 0.102188 -0.27241 0.588448" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.114034 -0.309217 0.560441 0.155342 -0.283094 0.617748" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.0642116 -0.433234 0.469731 0.115996 -0.303923 0.531645" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.115996 -0.303923 0.531645 0.12759 -0.274046 0.583021" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.115996 -0.303923 0.531645 0.134447 -0.270613 0.530182" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.012" fromto="0.01 -0.5 0.282456 -0.129541 -0.547233 0.513996" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.129541 -0.547233 0.513996 -0.194659 -0.626073 0.687923" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.194659 -0.626073 0.687923 -0.282982 -0.682329 0.780513" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.194659 -0.626073 0.687923 -0.199895 -0.718439 0.818103" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="-0.129541 -0.547233 0.513996 -0.176503 -0.638811 0.661837" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="-0.176503 -0.638811 0.661837 -0.252501 -0.666293 0.763112" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="-0.176503 -0.638811 0.661837 -0.192481 -0.725079 0.756803" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="-0.176503 -0.638811 0.661837 -0.215618 -0.736592 0.757776" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="-0.129541 -0.547233 0.513996 -0.288958 -0.52644 0.587748" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="-0.288958 -0.52644 0.587748 -0.393804 -0.507699 0.602913" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="-0.288958 -0.52644 0.587748 -0.414483 -0.539567 0.590766" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="-0.288958 -0.52644 0.587748 -0.417583 -0.49995 0.593481" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.003" fromto="0.0938184 -0.40668 0.656936 -0.00884569 -0.338761 0.614736" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.118532 0.0374277 0.001" pos="-0.299814 -0.692431 0.824121" quat="0.125587 0.280453 -0.0600992 0.949717" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.116388 0.0438493 0.001" pos="-0.174457 -0.689957 0.85974" quat="0.783636 -0.386361 -0.371765 -0.313735" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.117769 0.0415623 0.001" pos="-0.283012 -0.759717 0.67175" quat="0.438338 0.344838 -0.158191 -0.814814" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0513565 0.0214023 0.001" pos="-0.110639 -0.942497 0.610117" quat="0.773873 0.170984 -0.516543 -0.324143" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.107058 0.0401921 0.001" pos="-0.218198 -0.833607 0.68891" quat="0.651474 0.223585 0.131798 -0.712896" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0999362 0.0420457 0.001" pos="-0.366301 -0.623416 0.741927" quat="0.212951 0.04008 0.500098 0.83842" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0787078 0.0286656 0.001" pos="-0.225611 -0.71851 0.83371" quat="0.745488 -0.404952 -0.248218 -0.4676" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.120198 0.0482718 0.001" pos="-0.424313 -0.584213 0.504357" quat="0.0201606 0.460647 -0.527924 -0.713228" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0714573 0.0229093 0.001" pos="0.0520176 -0.257466 0.620491" quat="0.188679 0.170696 -0.389666 0.885112" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.110316 0.0454511 0.001" pos="-0.125733 -0.995679 0.553481" quat="0.40385 0.0494341 0.119644 -0.90562" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0595858 0.0242851 0.001" pos="-0.162596 -0.89659 0.514996" quat="0.166278 0.301287 0.127355 -0.930247" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.10501 0.0457087 0.001" pos="-0.258484 -0.666209 0.829782" quat="0.272887 0.450146 -0.106039 0.843598" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.105093 0.0362228 0.001" pos="-0.465559 -0.647441 0.577467" quat="0.522367 0.120338 -0.0874337 -0.839647" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.102751 0.0447638 0.001" pos="-0.200071 -0.923495 0.477363" quat="-0.0445587 0.424924 -0.38153 -0.819688" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.105189 0.0411501 0.001" pos="-0.181888 -0.829994 0.777157" quat="0.568922 0.501235 -0.236045 -0.607761" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0453719 0.0166534 0.001" pos="-0.128764 -0.947405 0.521617" quat="0.433418 0.506444 0.0473875 -0.74392" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.114028 0.0452515 0.001" pos="-0.082555 -0.787372 0.762272" quat="0.956915 -0.0774645 -0.0262584 -0.27861" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.043586 0.0192232 0.001" pos="-0.136929 -0.711198 0.701866" quat="0.90468 0.277602 -0.0930915 -0.309556" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0793527 0.0309085 0.001" pos="-0.427102 -0.565975 0.541247" quat="0.357297 0.267647 0.075584 -0.891623" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0899641 0.0296853 0.001" pos="0.39036 -0.571218 0.717645" quat="0.891773 -0.113818 -0.285685 0.33192" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0783531 0.034053 0.001" pos="0.178611 -0.423419 0.689277" quat="0.620123 -0.75204 -0.18459 -0.125734" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0529847 0.0171241 0.001" pos="0.337003 -0.648043 0.6041" quat="0.883381 -0.226184 0.393317 -0.117395" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.048249 0.0196678 0.001" pos="0.0886563 -0.494914 0.638187" quat="0.517774 -0.401305 0.386145 -0.649428" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0851661 0.0275119 0.001" pos="0.221982 -0.35293 0.644494" quat="0.747877 -0.522808 0.098966 -0.396935" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0492712 0.0184731 0.001" pos="0.340257 -0.615103 0.72944" quat="0.707465 0.33626 -0.407476 0.469453" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.101059 0.0439723 0.001" pos="-0.199366 -0.66372 0.830654" quat="0.432066 0.562566 -0.246266 0.660448" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0749657 0.0251327 0.001" pos="-0.451829 -0.576364 0.606369" quat="0.421243 -0.00830122 -0.0277288 -0.906486" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.108712 0.0486922 0.001" pos="-0.0651145 -0.980531 0.51603" quat="0.787007 0.26718 0.0252089 -0.555518" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.059351 0.0194244 0.001" pos="0.0187081 -0.41666 0.69431" quat="0.150557 0.0562873 -0.0512948 0.985664" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.118913 0.0370729 0.001" pos="0.375816 -0.750386 0.565284" quat="0.79921 -0.00867344 0.416677 -0.433092" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.102033 0.0431717 0.001" pos="-0.125591 -0.66411 0.879713" quat="0.8248 0.365612 -0.277603 0.330104" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0988302 0.039997 0.001" pos="-0.287573 -0.740816 0.780919" quat="0.537093 -0.375758 -0.444949 -0.610211" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0564038 0.0171176 0.001" pos="-0.367266 -0.477633 0.543463" quat="0.434224 -0.326538 0.219126 0.810436" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.109278 0.0330378 0.001" pos="-0.454789 -0.536182 0.489551" quat="0.221643 0.446219 0.145035 -0.854826" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.11998 0.0396083 0.001" pos="0.279683 -0.747139 0.588311" quat="0.590194 0.395149 -0.203988 -0.673734" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0924702 0.0385046 0.001" pos="-0.0953827 -0.989516 0.625412" quat="0.775457 -0.283559 -0.148952 -0.544127" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0816163 0.0319843 0.001" pos="-0.108221 -0.663698 0.753718" quat="0.928948 0.124279 -0.34469 0.0529025" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0871354 0.0353713 0.001" pos="-0.113172 -0.744117 0.682208" quat="0.888518 -0.221751 0.169934 -0.363984" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.103881 0.0435861 0.001" pos="0.027048 -0.220645 0.579681" quat="0.317468 0.0238142 -0.224756 0.920941" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0672716 0.0242433 0.001" pos="0.0821714 -0.465866 0.719791" quat="0.662483 0.0356454 -0.496406 -0.559845" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0420349 0.015 0.001" pos="0.173309 -0.307578 0.549677" quat="0.965059 0.20778 0.15242 -0.0474989" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0833886 0.0264155 0.001" pos="-0.108955 -0.949708 0.652748" quat="0.589725 -0.442173 -0.277884 -0.616026" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0632402 0.0246019 0.001" pos="0.13608 -0.26742 0.65879" quat="0.811696 0.240291 -0.498493 0.186856" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.107655 0.0474956 0.001" pos="-0.336041 -0.765737 0.713017" quat="0.501484 -0.00230776 0.484614 -0.716699" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0765069 0.0237839 0.001" pos="-0.463492 -0.522091 0.517484" quat="0.240511 0.437382 0.188473 -0.845771" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0788411 0.0350865 0.001" pos="0.146973 -0.358442 0.711542" quat="0.539149 0.40375 -0.0549657 0.737077" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0810124 0.0328385 0.001" pos="-0.451321 -0.410206 0.598601" quat="0.568108 -0.0394794 -0.103602 0.815452" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0559784 0.0169601 0.001" pos="-0.28273 -0.704316 0.684956" quat="0.261046 -0.0146225 0.451103 -0.853316" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0440794 0.0189764 0.001" pos="-0.320328 -0.70889 0.661393" quat="0.138764 -0.263298 -0.17872 0.937805" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0582556 0.0246262 0.001" pos="0.216356 -0.323461 0.621522" quat="0.912719 -0.288767 0.0611584 -0.28252" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0444184 0.015 0.001" pos="-0.249246 -0.742627 0.756164" quat="0.146515 -0.0294302 0.229893 -0.961674" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0500717 0.0200322 0.001" pos="0.044532 -0.481005 0.671221" quat="0.368349 -0.0192739 -0.0277404 -0.929074" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.107662 0.0352315 0.001" pos="-0.457935 -0.557014 0.480243" quat="0.0658376 0.538837 -0.0349311 -0.839107" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.10077 0.0347492 0.001" pos="0.414833 -0.638183 0.601913" quat="0.929825 0.216306 0.288587 -0.0731806" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.114731 0.0417856 0.001" pos="-0.477425 -0.604579 0.624174" quat="0.405653 -0.114727 0.0540089 -0.905189" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0688586 0.0260162 0.001" pos="-0.248492 -0.746965 0.704506" quat="0.508466 -0.124497 -0.0157345 -0.851889" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0802731 0.0272057 0.001" pos="-0.198985 -0.701586 0.830468" quat="0.807253 -0.329475 -0.321071 -0.369733" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0956814 0.0427935 0.001" pos="0.0785457 -0.187866 0.491824" quat="0.514584 -0.00869963 0.326015 0.792995" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.112117 0.0395532 0.001" pos="-0.312538 -0.658643 0.724687" quat="0.0563097 0.11854 -0.0258942 0.991013" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0664169 0.0200779 0.001" pos="-0.432183 -0.488786 0.533645" quat="0.120459 -0.499796 -0.0257583 0.857339" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0604173 0.0257341 0.001" pos="0.383219 -0.61501 0.635961" quat="0.968565 -0.00503414 0.204439 0.14164" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0715865 0.029876 0.001" pos="-0.321655 -0.675219 0.716565" quat="0.0403325 0.208448 -0.157072 -0.964495" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0847189 0.0315318 0.001" pos="-0.363844 -0.71238 0.640077" quat="0.256706 -0.169954 0.533789 0.787583" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.123367 0.044327 0.001" pos="-0.383058 -0.752495 0.600187" quat="0.0599234 0.367349 -0.0245867 -0.927825" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0882282 0.0290255 0.001" pos="-0.440326 -0.44989 0.5119" quat="0.123022 -0.556523 -0.289774 0.768881" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0536513 0.016143 0.001" pos="-0.095367 -0.937238 0.565473" quat="0.371986 0.0867463 -0.118571 -0.916538" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0914405 0.0294524 0.001" pos="0.230732 -0.289761 0.547006" quat="0.982644 -0.0155895 0.179806 0.0428644" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0602984 0.019512 0.001" pos="0.10018 -0.448082 0.742807" quat="0.736203 -0.192312 -0.289344 -0.580777" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0875614 0.0359673 0.001" pos="-0.0877963 -0.999333 0.558296" quat="0.833566 0.188056 -0.0615158 -0.51577" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.123957 0.0488117 0.001" pos="-0.102697 -0.959334 0.673105" quat="0.740733 0.0333098 -0.567813 -0.357482" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.121146 0.0478509 0.001" pos="-0.418935 -0.58711 0.510623" quat="0.19746 0.401831 -0.20601 -0.870116" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0485721 0.015 0.001" pos="0.125287 -0.314018 0.632153" quat="0.471511 -0.510308 -0.0510608 -0.717395" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0780027 0.0267929 0.001" pos="0.19906 -0.344751 0.654257" quat="0.818205 -0.210795 -0.137489 0.516918" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.11462 0.0454317 0.001" pos="0.186161 -0.379046 0.697508" quat="0.785931 -0.0878787 -0.346594 -0.504442" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0716106 0.0235483 0.001" pos="0.0143927 -0.93282 0.521745" quat="0.89477 0.202429 0.26289 -0.298829" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0628804 0.0204201 0.001" pos="0.123515 -0.278929 0.660572" quat="0.775773 0.163333 -0.600196 0.106133" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0568497 0.0183811 0.001" pos="-0.12836 -0.700683 0.765386" quat="0.951838 -0.0451343 -0.2987 -0.0523951" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0659476 0.0234278 0.001" pos="-0.378732 -0.458451 0.548301" quat="0.55324 -0.0592439 0.46163 0.690879" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0549715 0.0175672 0.001" pos="0.313065 -0.638527 0.572246" quat="0.868949 -0.139285 0.460797 -0.114863" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.042093 0.0181884 0.001" pos="-0.445278 -0.462833 0.626872" quat="0.40474 0.306013 -0.073346 0.858582" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.119447 0.05 0.001" pos="0.163821 -0.338758 0.726736" quat="0.861617 0.16227 -0.16077 0.453253" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0833367 0.0286152 0.001" pos="-0.446369 -0.557423 0.662461" quat="0.284813 -0.334043 -0.0301945 -0.897989" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0705192 0.0213482 0.001" pos="-0.446391 -0.501915 0.657951" quat="0.0487045 0.421472 -0.0576324 0.903697" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.122414 0.0445908 0.001" pos="-0.168195 -0.663527 0.840846" quat="0.863213 0.106628 -0.487622 0.0756221" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0566325 0.0242199 0.001" pos="-0.169253 -0.772271 0.786931" quat="0.842726 -0.0229034 0.178458 -0.507386" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.123218 0.045888 0.001" pos="-0.0172985 -0.986152 0.469579" quat="0.417293 0.648277 -0.0709015 -0.632911" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.046949 0.0171125 0.001" pos="0.132984 -0.641383 0.656407" quat="0.318627 0.0401067 -0.218637 -0.921448" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0571184 0.024831 0.001" pos="-0.132128 -0.750608 0.735563" quat="0.833893 0.445968 -0.149966 -0.288524" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0508739 0.0225137 0.001" pos="-0.235847 -0.619931 0.664588" quat="0.507755 0.0357497 0.23929 0.826829" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.058458 0.0207802 0.001" pos="-0.15476 -0.757197 0.784789" quat="0.928357 -0.171219 -0.212466 -0.25238" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0617438 0.0201672 0.001" pos="0.123653 -0.661337 0.679552" quat="0.333157 -0.0445403 0.0455562 -0.940716" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.11715 0.0465885 0.001" pos="0.115701 -0.550238 0.767946" quat="0.0656723 0.354202 0.113025 0.925988" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0793211 0.0340127 0.001" pos="-0.320229 -0.632852 0.649741" quat="0.31823 -0.272503 -0.386773 0.82151" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.113521 0.0388792 0.001" pos="0.392098 -0.64095 0.769274" quat="0.832619 -0.121346 -0.540366 -0.00508996" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.101336 0.0353984 0.001" pos="0.207942 -0.520914 0.737969" quat="0.731632 0.270309 -0.196735 0.59409" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0834421 0.0314073 0.001" pos="-0.267927 -0.767272 0.604013" quat="0.440061 0.258084 0.047619 -0.858762" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0808959 0.0266036 0.001" pos="-0.436433 -0.552183 0.526568" quat="0.156286 0.441507 -0.229785 -0.853138" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0856952 0.0261284 0.001" pos="0.11225 -0.532744 0.674559" quat="0.767256 -0.0633258 -0.0635006 -0.63504" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0988949 0.0375633 0.001" pos="-0.226085 -0.559177 0.756845" quat="0.743744 -0.0467073 -0.239169 0.622464" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.124278 0.05 0.001" pos="-0.0440357 -1.02642 0.560778" quat="0.815393 0.339377 -0.146628 -0.445485" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0816376 0.0356989 0.001" pos="0.222999 -0.275537 0.590222" quat="0.997549 -0.0456332 -0.0530334 -0.00101043" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.124494 0.05 0.001" pos="-0.222457 -0.922118 0.675535" quat="0.115029 -0.416342 -0.131614 -0.892247" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.043244 0.0175379 0.001" pos="-0.152351 -0.703492 0.744277" quat="0.874078 -0.329993 -0.248564 -0.255555" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0854001 0.0282344 0.001" pos="-0.129287 -0.69474 0.780572" quat="0.905893 0.0413492 -0.418778 -0.0476813" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0752664 0.0278156 0.001" pos="0.0976241 -0.633002 0.701562" quat="0.0534949 -0.151693 0.348035 -0.92358" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0515485 0.0221893 0.001" pos="0.277758 -0.551034 0.679203" quat="0.937458 0.275352 0.145117 0.155868" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0493381 0.0175953 0.001" pos="-0.154941 -0.891332 0.606471" quat="0.084778 -0.367671 -0.0916236 -0.92154" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0896571 0.0386194 0.001" pos="-0.274962 -0.828023 0.740596" quat="0.726362 -0.104569 -0.212953 -0.645069" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.063617 0.0191041 0.001" pos="-0.326186 -0.462107 0.546554" quat="0.563789 -0.154282 0.260624 0.768384" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.108864 0.0486046 0.001" pos="0.419273 -0.659799 0.594394" quat="0.93871 0.0555787 0.322879 -0.107163" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.107074 0.0412599 0.001" pos="0.00812503 -0.330824 0.624732" quat="0.35788 -0.0992936 -0.0944928 0.923653" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.059592 0.0192772 0.001" pos="0.160687 -0.232317 0.584737" quat="0.856708 0.370285 0.117547 0.339297" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0635158 0.0214828 0.001" pos="-0.238792 -0.764719 0.712287" quat="0.252266 0.35217 -0.408438 -0.803441" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0572931 0.0217387 0.001" pos="0.154699 -0.376784 0.713758" quat="0.862268 -0.459001 -0.212547 0.0252351" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.042589 0.0188197 0.001" pos="-0.334129 -0.686186 0.754329" quat="0.102377 0.213185 0.288491 -0.927817" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0565162 0.0179947 0.001" pos="-0.00975347 -0.903589 0.633315" quat="0.827498 0.253972 -0.496139 0.0677651" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0744079 0.0279679 0.001" pos="0.162383 -0.415259 0.733956" quat="0.921357 0.243352 -0.299967 -0.0435898" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0650233 0.0245722 0.001" pos="-0.12669 -0.721664 0.850265" quat="0.978461 -0.00307344 -0.205311 -0.021239" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.098408 0.0299239 0.001" pos="-0.483194 -0.559749 0.522908" quat="0.229652 0.397481 -0.158204 -0.874208" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.111952 0.0342615 0.001" pos="0.327734 -0.74686 0.741256" quat="0.489863 -0.469989 -0.00468363 -0.73425" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.103868 0.0338263 0.001" pos="0.207673 -0.321413 0.652047" quat="0.804901 -0.257087 -0.166611 0.508214" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0995988 0.0407703 0.001" pos="-0.296556 -0.617492 0.870609" quat="0.36073 0.540077 -0.00644876 0.760361" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0655158 0.0285842 0.001" pos="0.113588 -0.315795 0.688947" quat="0.795817 -0.154263 -0.0738913 0.580877" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.121298 0.0472338 0.001" pos="-0.279564 -0.803839 0.757519" quat="0.44005 0.100587 0.0771905 -0.888977" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0660966 0.0198752 0.001" pos="-0.178543 -0.883941 0.59881" quat="0.0672583 -0.232878 -0.216277 -0.945763" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0547976 0.0187843 0.001" pos="-0.4579 -0.552396 0.590244" quat="0.39427 -0.0581299 0.185331 -0.898234" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0798458 0.0289358 0.001" pos="-0.100543 -0.967269 0.625259" quat="0.801687 0.0894758 -0.4398 -0.394802" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0941971 0.0293559 0.001" pos="0.150104 -0.344056 0.653051" quat="0.83784 0.14883 -0.159365 0.500476" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0617789 0.0232535 0.001" pos="-0.218366 -0.725153 0.699626" quat="0.620777 -0.181619 0.226585 -0.728224" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0807931 0.0289797 0.001" pos="-0.327985 -0.796565 0.636509" quat="0.475544 0.198002 0.297413 -0.803864" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0473974 0.0189456 0.001" pos="0.309396 -0.695153 0.662323" quat="0.658665 -0.210845 0.220004 -0.68797" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.10106 0.0430533 0.001" pos="0.315761 -0.610641 0.649713" quat="0.924026 0.352421 0.00723028 -0.148065" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.100649 0.032541 0.001" pos="0.396634 -0.579879 0.688234" quat="0.845632 0.40854 -0.0832714 0.333268" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.109198 0.0421816 0.001" pos="-0.361941 -0.404138 0.568508" quat="0.534037 -0.228153 -0.182928 0.793277" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0943221 0.0287929 0.001" pos="-0.481368 -0.56783 0.670943" quat="0.0222149 -0.430939 0.257298 -0.864636" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.115316 0.0458128 0.001" pos="-0.0214581 -0.446547 0.7383" quat="0.26369 -0.0969373 -0.312331 -0.90748" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0859152 -0.323598 0.3" quat="0.937717 0 0 -0.347399" material="board"/>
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
    <body name="avocado" pos="0.0240848 -0.363598 0.539405" quat="0.988171 -0.051793 -0.144346 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0206133 0.0206133 0.0243056" pos="0 0 -0.00773973" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0142195 0.0142195 0.0218671" pos="0 0 0.0101783" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0300453 -0.0010774 0.00183336 0.0479383" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.0010774 0.00183336 0.0479383 -0.00430961 0.00733345 0.0658313" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00430961 0.00733345 0.0658313 -0.00969663 0.0165003 0.0837243" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0364193 -0.00575554 0.531564" xyaxes="-0.999406 0.0344488 0 0.000754219 0.0218809 0.99976" fovy="69.4"/>
  </worldbody>
</mujoco>
