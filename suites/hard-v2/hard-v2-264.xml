<mujoco model="hard-v2-264">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.281211" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.281211 -0.0194767 -0.574559 0.443508" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0194767 -0.574559 0.443508 -0.03236 -0.566845 0.583923" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.03236 -0.566845 0.583923 -0.0140039 -0.565485 0.693939" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.03236 -0.566845 0.583923 -0.0312046 -0.597512 0.679951" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.0194767 -0.574559 0.443508 -0.0855867 -0.662365 0.487444" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.0855867 -0.662365 0.487444 -0.152394 -0.696498 0.499332" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0855867 -0.662365 0.487444 -0.106281 -0.699574 0.545469" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="-0.0194767 -0.574559 0.443508 -0.0366805 -0.69007 0.498491" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.0366805 -0.69007 0.498491 -0.0755881 -0.758722 0.554414" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.0366805 -0.69007 0.498491 -0.0763275 -0.748363 0.540427" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.012" fromto="0.01 -0.5 0.281211 0.0410494 -0.54035 0.425607" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00848528" fromto="0.0410494 -0.54035 0.425607 0.123038 -0.584102 0.48371" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.123038 -0.584102 0.48371 0.188827 -0.601287 0.488601" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.123038 -0.584102 0.48371 0.161206 -0.624364 0.550064" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.123038 -0.584102 0.48371 0.201101 -0.58512 0.522075" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00848528" fromto="0.0410494 -0.54035 0.425607 0.0880307 -0.51655 0.504943" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.006" fromto="0.0880307 -0.51655 0.504943 0.108719 -0.517124 0.564344" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="0.0880307 -0.51655 0.504943 0.110312 -0.514899 0.562811" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.012" fromto="0.01 -0.5 0.281211 0.155261 -0.451186 0.537715" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="0.155261 -0.451186 0.537715 0.326804 -0.437347 0.621005" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.326804 -0.437347 0.621005 0.416598 -0.42647 0.736728" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.326804 -0.437347 0.621005 0.410647 -0.391213 0.706429" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.326804 -0.437347 0.621005 0.458338 -0.475458 0.646133" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="0.155261 -0.451186 0.537715 0.209326 -0.424578 0.727868" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.209326 -0.424578 0.727868 0.201593 -0.373353 0.858285" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.209326 -0.424578 0.727868 0.212774 -0.436306 0.863773" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="0.155261 -0.451186 0.537715 0.237131 -0.4961 0.721839" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.237131 -0.4961 0.721839 0.332719 -0.44996 0.842956" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.237131 -0.4961 0.721839 0.313193 -0.55443 0.832198" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.012" fromto="0.01 -0.5 0.281211 -0.0229561 -0.402563 0.473852" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="-0.0229561 -0.402563 0.473852 0.00600526 -0.348127 0.625455" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.00600526 -0.348127 0.625455 -0.0227763 -0.307517 0.732191" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.00600526 -0.348127 0.625455 -0.00603759 -0.338802 0.724721" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="-0.0229561 -0.402563 0.473852 -0.0658977 -0.260067 0.563473" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="-0.0658977 -0.260067 0.563473 -0.0517253 -0.209504 0.621906" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="-0.0658977 -0.260067 0.563473 -0.0528371 -0.206964 0.594476" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="-0.0229561 -0.402563 0.473852 -0.0984796 -0.320788 0.557201" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="-0.0984796 -0.320788 0.557201 -0.162171 -0.244709 0.584978" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="-0.0984796 -0.320788 0.557201 -0.107732 -0.247011 0.621015" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="-0.0984796 -0.320788 0.557201 -0.159977 -0.267786 0.587768" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.012" fromto="0.01 -0.5 0.281211 -0.0735324 -0.514103 0.427328" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00848528" fromto="-0.0735324 -0.514103 0.427328 -0.107268 -0.586081 0.512599" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.006" fromto="-0.107268 -0.586081 0.512599 -0.162674 -0.604385 0.571276" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.006" fromto="-0.107268 -0.586081 0.512599 -0.159865 -0.596086 0.566303" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00848528" fromto="-0.0735324 -0.514103 0.427328 -0.129048 -0.463636 0.532613" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.006" fromto="-0.129048 -0.463636 0.532613 -0.20353 -0.43306 0.577426" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.006" fromto="-0.129048 -0.463636 0.532613 -0.163265 -0.472489 0.60348" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.003" fromto="-0.00315581 -0.335201 0.659429 -0.0249946 -0.351146 0.659607" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0614739 0.0268682 0.001" pos="-0.151662 -0.295754 0.643267" quat="-0.0634915 0.575248 0.1002 0.809332" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0662875 0.0199397 0.001" pos="0.129426 -0.698999 0.555275" quat="0.531801 0.147326 -0.278083 -0.786227" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0853505 0.0367714 0.001" pos="-0.114902 -0.189993 0.634606" quat="0.789801 0.138508 -0.270778 0.532644" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0838037 0.0262346 0.001" pos="-0.233869 -0.537419 0.583875" quat="0.346312 0.118587 -0.083004 -0.926885" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0494464 0.0174665 0.001" pos="0.189242 -0.379275 0.874222" quat="0.551481 0.124554 -0.120727 0.815953" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.093536 0.0385363 0.001" pos="0.276167 -0.52599 0.930179" quat="0.43809 0.370821 -0.45278 0.682319" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0946719 0.0360972 0.001" pos="-0.114995 -0.596011 0.662312" quat="0.819461 0.0527801 -0.569904 0.030102" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.11281 0.0387803 0.001" pos="-0.15529 -0.808014 0.498841" quat="0.457636 0.314391 -0.161848 -0.815802" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.069804 0.0257306 0.001" pos="-0.188871 -0.36503 0.538869" quat="0.634899 0.00333585 0.188268 0.749298" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.104084 0.0407262 0.001" pos="0.407257 -0.460563 0.794349" quat="0.703082 -0.213656 -0.449159 -0.508215" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0858211 0.0266786 0.001" pos="-0.0217963 -0.739519 0.571592" quat="0.902602 -0.287867 -0.114804 -0.298768" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.100273 0.0402248 0.001" pos="0.477119 -0.578246 0.609408" quat="0.788774 0.0765112 0.132943 -0.595237" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.117592 0.0355445 0.001" pos="0.29378 -0.330716 0.833183" quat="0.617614 -0.239629 -0.369075 0.651854" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.109868 0.0456065 0.001" pos="0.410294 -0.399613 0.765776" quat="0.909328 -0.237484 0.159763 0.301994" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.107415 0.0353101 0.001" pos="0.502021 -0.474525 0.670842" quat="0.964156 0.0909577 0.140799 -0.205685" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0604918 0.0206836 0.001" pos="0.468527 -0.542012 0.669812" quat="0.770002 0.163552 -0.327601 -0.522518" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0810221 0.0335827 0.001" pos="0.229887 -0.665547 0.546954" quat="0.818885 0.207927 -0.446048 -0.295355" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0646683 0.0280566 0.001" pos="-0.122691 -0.7639 0.505949" quat="0.59709 0.121425 0.135609 -0.781249" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.119341 0.0450613 0.001" pos="0.0958326 -0.256787 0.736559" quat="0.943554 -0.0986842 -0.205158 0.240577" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0768231 0.0319603 0.001" pos="-0.18947 -0.480992 0.638577" quat="0.502622 -0.358065 -0.425021 -0.662206" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0793239 0.0338765 0.001" pos="-0.0142644 -0.154626 0.529675" quat="0.795656 0.285969 0.482782 0.228201" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0487462 0.0219187 0.001" pos="-0.0880603 -0.759727 0.534827" quat="0.782001 -0.177175 0.231549 -0.55088" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0977539 0.029828 0.001" pos="0.492109 -0.554132 0.719504" quat="0.680263 -0.432432 -0.108448 -0.581794" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0560538 0.0197826 0.001" pos="0.438635 -0.436548 0.653623" quat="0.950603 0.239627 0.179937 -0.0809693" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0807964 0.0276677 0.001" pos="0.033792 -0.182026 0.57002" quat="0.956519 -0.21264 0.0722428 0.186109" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.122188 0.048952 0.001" pos="0.0779841 -0.185341 0.603381" quat="0.987799 -0.0870307 0.0128682 0.1285" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.12113 0.05 0.001" pos="0.444316 -0.482843 0.782032" quat="0.983622 -0.0115926 0.154187 -0.0926267" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.112709 0.0460361 0.001" pos="0.442019 -0.476702 0.793136" quat="0.789766 -0.108921 -0.381828 -0.467561" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0694732 0.0266451 0.001" pos="-0.0200324 -0.372165 0.786494" quat="0.674674 -0.247097 -0.236913 -0.653935" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0712078 0.0244089 0.001" pos="-0.00757875 -0.680241 0.674511" quat="0.765725 -0.225151 0.207514 -0.565606" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0479256 0.0183732 0.001" pos="-0.194474 -0.225098 0.535254" quat="0.222398 -0.432659 0.0691091 0.870959" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.119121 0.05 0.001" pos="0.289121 -0.271734 0.859284" quat="0.804769 0.422668 0.190152 0.370865" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0947513 0.0402435 0.001" pos="0.270048 -0.648406 0.464747" quat="0.902175 -0.0136955 0.294275 -0.315111" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0459332 0.0200489 0.001" pos="0.350183 -0.50129 0.864222" quat="0.825621 -0.0947177 -0.225655 -0.508388" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0920745 0.036036 0.001" pos="-0.0617869 -0.389874 0.788409" quat="0.560212 -0.063222 -0.386213 -0.730072" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0577419 0.0249623 0.001" pos="0.201662 -0.507267 0.875279" quat="0.533337 -0.373062 0.329975 -0.683735" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0603991 0.0264141 0.001" pos="0.345201 -0.515916 0.865059" quat="0.776026 -0.256366 -0.143572 -0.558075" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.100386 0.0384808 0.001" pos="0.228342 -0.65128 0.461644" quat="0.878575 0.355296 0.101598 -0.302568" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0884456 0.0356039 0.001" pos="0.306657 -0.401525 0.889796" quat="0.932913 0.288884 -0.0721138 0.202532" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.086141 0.0347871 0.001" pos="-0.0594116 -0.694477 0.674331" quat="0.592724 -0.0960947 0.173433 -0.780618" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0857883 0.034098 0.001" pos="-0.0199889 -0.229369 0.58341" quat="0.927007 -0.226222 -0.054787 0.294075" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0751181 0.0317633 0.001" pos="0.30025 -0.639493 0.816418" quat="0.678582 -0.0102641 0.070825 -0.73103" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.045378 0.0160303 0.001" pos="0.348311 -0.386234 0.716778" quat="0.234498 0.490845 0.0333591 0.838433" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0609402 0.0203858 0.001" pos="0.177474 -0.517718 0.532012" quat="0.993733 0.0904698 0.0624135 -0.0203712" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0426531 0.0152532 0.001" pos="0.408358 -0.420798 0.753092" quat="0.594153 -0.401802 -0.322103 -0.617889" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0486141 0.0203443 0.001" pos="-0.0950453 -0.184332 0.580791" quat="0.456194 0.0946674 0.356191 0.809971" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0929814 0.0387738 0.001" pos="-0.0319009 -0.847392 0.519019" quat="0.685355 0.461454 -0.164763 -0.538704" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0416842 0.015 0.001" pos="0.239366 -0.401754 0.889585" quat="0.906139 -0.109984 -0.267196 -0.308904" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0884976 0.0359501 0.001" pos="0.0353424 -0.159465 0.596865" quat="0.87633 0.390733 0.217751 0.178768" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.121621 0.0439166 0.001" pos="0.00920165 -0.471609 0.643854" quat="0.27365 0.234683 -0.338438 0.869195" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0573889 0.0177179 0.001" pos="-0.205323 -0.439798 0.498642" quat="0.145881 -0.34856 0.11204 0.91906" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0714105 0.0260068 0.001" pos="0.18354 -0.474062 0.560565" quat="0.962408 -0.0819131 0.000676248 0.258961" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0421363 0.015 0.001" pos="-0.0683335 -0.564181 0.70779" quat="0.226371 0.35191 0.271288 0.866786" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0663396 0.0223796 0.001" pos="0.231958 -0.529208 0.479798" quat="0.839432 -0.311128 0.08181 0.438019" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.115367 0.05 0.001" pos="0.115879 -0.305347 0.783076" quat="0.385516 0.0862657 0.279294 0.875175" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.044342 0.015 0.001" pos="-0.140442 -0.193195 0.604869" quat="0.825295 0.0443815 -0.174282 0.535298" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.118362 0.0386935 0.001" pos="-0.208129 -0.589718 0.573404" quat="0.523472 0.108233 -0.139178 -0.833602" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0659318 0.0246094 0.001" pos="-0.0227386 -0.369976 0.783658" quat="0.584108 -0.398812 -0.0636441 -0.704071" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0690624 0.022348 0.001" pos="-0.0928695 -0.565926 0.714334" quat="0.00315203 -0.213062 -0.00717783 -0.977007" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0844983 0.0363674 0.001" pos="-0.0246469 -0.263816 0.694121" quat="0.8047 0.0539724 -0.540698 -0.239143" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0588611 0.0200815 0.001" pos="0.441102 -0.402494 0.636342" quat="0.922094 0.291484 0.253171 -0.0261592" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0800927 0.0334948 0.001" pos="-0.186971 -0.553672 0.563993" quat="0.528379 -0.0686839 0.142897 -0.834073" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.111755 0.0348605 0.001" pos="0.0908466 -0.635698 0.605424" quat="0.649284 0.0890519 -0.341945 -0.673479" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.11862 0.05 0.001" pos="0.276541 -0.572525 0.418909" quat="0.901076 0.20159 0.382426 -0.0342722" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0979214 0.0337973 0.001" pos="-0.166724 -0.763143 0.480756" quat="0.200684 0.17659 0.393544 -0.879582" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.101239 0.0423786 0.001" pos="0.139129 -0.34968 0.854134" quat="0.426782 0.079344 -0.22274 0.872897" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.113087 0.0465271 0.001" pos="0.270593 -0.56412 0.566818" quat="0.957729 -0.149054 -0.123983 0.212523" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.056771 0.0236439 0.001" pos="0.0530486 -0.542992 0.5982" quat="0.104491 -0.341905 0.253668 -0.898797" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.116023 0.0425055 0.001" pos="-0.0245148 -0.21444 0.703813" quat="0.612311 0.19275 0.13359 0.755034" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0659516 0.0272964 0.001" pos="-0.227727 -0.519121 0.588537" quat="0.223784 0.227528 -0.440638 -0.839041" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0429919 0.015 0.001" pos="0.186391 -0.388231 0.880984" quat="0.371554 0.36737 0.327686 0.787152" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.103937 0.0354154 0.001" pos="0.526591 -0.387328 0.645942" quat="0.777207 -0.502482 -0.216848 0.310546" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0817888 0.0264668 0.001" pos="-0.248907 -0.462008 0.566358" quat="0.0223166 -0.102247 -0.198896 0.974417" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.120883 0.05 0.001" pos="-0.253677 -0.570198 0.580928" quat="0.387406 0.106544 -0.0683788 -0.913175" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.103195 0.033056 0.001" pos="-0.244857 -0.30547 0.557581" quat="0.103528 0.0290949 0.266227 -0.957893" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.043919 0.0167414 0.001" pos="-0.0129492 -0.173574 0.598011" quat="0.882463 -0.236704 0.0972529 0.394681" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.111239 0.0375648 0.001" pos="-0.227329 -0.622194 0.538463" quat="0.312073 0.00576383 -0.542549 0.779883" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0804389 0.024773 0.001" pos="0.364459 -0.527242 0.591076" quat="0.723885 0.327235 -0.0399047 -0.606066" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0432601 0.0180679 0.001" pos="-0.174044 -0.582811 0.503657" quat="0.100448 -0.200459 0.139971 0.964435" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.100886 0.0434378 0.001" pos="0.0936643 -0.711887 0.582834" quat="0.45579 -0.0654388 -0.199126 -0.865056" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0712485 0.0275555 0.001" pos="0.220755 -0.675437 0.514227" quat="0.906631 0.152425 0.169459 -0.355063" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.116689 0.05 0.001" pos="-0.198668 -0.478356 0.556166" quat="0.308439 0.392543 0.589972 0.634593" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.108753 0.0375728 0.001" pos="0.031358 -0.447043 0.77163" quat="0.795067 0.137686 -0.323922 -0.493949" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.078365 0.0315348 0.001" pos="0.39325 -0.516569 0.840849" quat="0.909918 -0.200228 0.0309408 -0.36194" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.120537 0.0384717 0.001" pos="-0.207478 -0.715107 0.518012" quat="0.500025 0.169919 -0.0137902 -0.849066" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0560079 0.0185428 0.001" pos="-0.077695 -0.146945 0.600599" quat="0.563009 -0.0124723 0.249024 0.787942" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0763916 0.0263708 0.001" pos="0.259648 -0.604869 0.886432" quat="0.329091 -0.314257 -0.0527726 -0.888907" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0672108 0.0264579 0.001" pos="0.291452 -0.383696 0.836379" quat="0.598188 0.162833 -0.00620133 0.784613" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0592441 0.01844 0.001" pos="0.22919 -0.54446 0.472625" quat="0.907511 -0.00147196 0.293689 0.300279" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0597363 0.0204694 0.001" pos="0.154186 -0.417171 0.895941" quat="0.409826 -0.12197 -0.369132 -0.825171" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.077331 0.0325147 0.001" pos="-0.224895 -0.465421 0.661219" quat="0.258523 -0.563443 -0.0483168 -0.783175" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0675576 0.0275635 0.001" pos="-0.198898 -0.52743 0.550919" quat="0.401321 -0.0557121 0.293945 -0.865699" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0891425 0.0294034 0.001" pos="-0.189605 -0.225173 0.493349" quat="0.275794 -0.45011 0.0722836 0.846235" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.123985 0.0451384 0.001" pos="0.374628 -0.443556 0.865513" quat="0.653567 0.599701 0.0867392 0.453526" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0834742 0.0332536 0.001" pos="-0.232323 -0.528686 0.56857" quat="0.320622 0.0682005 0.0819174 -0.941191" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0918264 0.0391658 0.001" pos="0.403006 -0.329642 0.774364" quat="0.626843 -0.250901 -0.527495 0.515621" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0888267 0.0336913 0.001" pos="0.0451182 -0.575755 0.610607" quat="0.334642 -0.304661 -0.0218123 -0.891471" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.10413 0.0416843 0.001" pos="0.463303 -0.489411 0.701412" quat="0.865022 -0.315856 0.0169383 -0.389468" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0963754 0.0293709 0.001" pos="-0.106337 -0.599954 0.65797" quat="0.74314 -0.357327 -0.507622 -0.24976" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0714033 0.0281822 0.001" pos="0.402151 -0.431609 0.798699" quat="0.966757 -0.0210999 0.21844 0.131227" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0944861 0.0366059 0.001" pos="0.275572 -0.296699 0.847986" quat="0.913458 -0.0145746 -0.0146155 0.406409" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0477735 0.015 0.001" pos="0.464107 -0.422844 0.699198" quat="0.943971 0.259566 0.203268 -0.0150262" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0794255 0.028495 0.001" pos="-0.180432 -0.214529 0.516396" quat="0.532042 -0.26334 0.305077 0.744655" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0476921 0.0162221 0.001" pos="0.273646 -0.433775 0.867792" quat="0.987868 0.107659 -0.108981 0.0254687" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0481305 0.0207433 0.001" pos="0.388771 -0.438054 0.816461" quat="0.948047 0.212456 0.231982 0.047478" material="leaf"/>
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
    <body name="avocado" pos="-0.0121423 -0.335161 0.541651" quat="0.991239 0.0275497 -0.129175 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0217676 0.0217676 0.0252949" pos="0 0 -0.00497442" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0171735 0.0171735 0.0237277" pos="0 0 0.0065417" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0282694 0.00198859 -0.00104741 0.058181" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00198859 -0.00104741 0.058181 0.00795438 -0.00418964 0.0880926" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00795438 -0.00418964 0.0880926 0.0178974 -0.00942669 0.118004" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.00968675 0.029711 0.558928" xyaxes="-0.997038 0.0769115 0 -0.00202046 -0.0261921 0.999655" fovy="69.4"/>
  </worldbody>
</mujoco>
