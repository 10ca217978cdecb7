<mujoco model="hard-v2-033">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.364194" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.364194 0.0311925 -0.576047 0.529706" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0311925 -0.576047 0.529706 0.0161648 -0.675616 0.626829" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.0161648 -0.675616 0.626829 0.0310615 -0.717983 0.728599" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.0161648 -0.675616 0.626829 0.000869283 -0.755642 0.671504" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.0161648 -0.675616 0.626829 0.0574363 -0.72738 0.706692" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.0311925 -0.576047 0.529706 0.0675258 -0.679452 0.613011" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.0675258 -0.679452 0.613011 0.127745 -0.759973 0.647988" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.0675258 -0.679452 0.613011 0.0742825 -0.774149 0.668096" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0311925 -0.576047 0.529706 0.142486 -0.633776 0.586392" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.142486 -0.633776 0.586392 0.20691 -0.630996 0.638666" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.142486 -0.633776 0.586392 0.191382 -0.684171 0.653683" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.142486 -0.633776 0.586392 0.246679 -0.656666 0.609118" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.364194 0.039062 -0.472736 0.507115" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.039062 -0.472736 0.507115 0.0058569 -0.450419 0.618838" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.0058569 -0.450419 0.618838 -0.0261437 -0.457999 0.706548" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.0058569 -0.450419 0.618838 0.00753477 -0.445286 0.704083" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.039062 -0.472736 0.507115 0.102264 -0.422513 0.567566" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.102264 -0.422513 0.567566 0.118356 -0.351635 0.592441" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.102264 -0.422513 0.567566 0.158866 -0.378468 0.573899" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="0.039062 -0.472736 0.507115 0.102204 -0.42145 0.562346" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.102204 -0.42145 0.562346 0.111877 -0.377564 0.615048" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.102204 -0.42145 0.562346 0.115615 -0.36557 0.594069" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.102204 -0.42145 0.562346 0.154958 -0.389996 0.576633" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.364194 -0.0713751 -0.523584 0.540818" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="-0.0713751 -0.523584 0.540818 -0.101597 -0.455455 0.64402" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.101597 -0.455455 0.64402 -0.0815492 -0.416287 0.714271" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.101597 -0.455455 0.64402 -0.105825 -0.425836 0.73116" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="-0.0713751 -0.523584 0.540818 -0.0916158 -0.52127 0.686984" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="-0.0916158 -0.52127 0.686984 -0.129201 -0.550811 0.775642" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.0916158 -0.52127 0.686984 -0.0914022 -0.536691 0.793266" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.0916158 -0.52127 0.686984 -0.130133 -0.549886 0.789793" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="-0.0713751 -0.523584 0.540818 -0.190441 -0.501901 0.611104" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="-0.190441 -0.501901 0.611104 -0.288592 -0.508954 0.619822" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="-0.190441 -0.501901 0.611104 -0.269826 -0.445338 0.661816" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="-0.190441 -0.501901 0.611104 -0.265077 -0.45726 0.623289" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.003" fromto="0.00699693 -0.446931 0.676758 0.0328392 -0.404529 0.673696" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0782647 0.0279682 0.001" pos="-0.153544 -0.490317 0.778735" quat="0.48513 -0.0939299 -0.373767 -0.784936" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0494544 0.0170197 0.001" pos="0.20177 -0.574328 0.65812" quat="0.728245 -0.145289 -0.414005 0.526451" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0680151 0.0299036 0.001" pos="0.186808 -0.733986 0.606898" quat="0.8823 0.431578 0.173285 -0.072523" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.11486 0.0368758 0.001" pos="0.101989 -0.870789 0.58538" quat="0.631422 -0.0462025 0.428926 -0.644356" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.112218 0.0483285 0.001" pos="0.234318 -0.74623 0.535721" quat="0.822904 0.01483 0.281768 -0.49317" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0977213 0.0409881 0.001" pos="-0.305204 -0.378237 0.58308" quat="0.317323 -0.449689 -0.145345 0.822168" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0909694 0.0334938 0.001" pos="0.218945 -0.75534 0.586182" quat="0.749679 0.358084 0.0495642 -0.554346" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.118846 0.05 0.001" pos="0.27946 -0.698544 0.4955" quat="0.860329 0.0141484 0.459837 -0.219508" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0601289 0.0228868 0.001" pos="0.135588 -0.336436 0.52566" quat="0.80082 0.12285 0.516867 0.276484" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.111596 0.0477087 0.001" pos="-0.185948 -0.456204 0.780888" quat="0.355027 -0.0313424 -0.547021 0.757457" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0817647 0.0364721 0.001" pos="0.0125836 -0.727989 0.709525" quat="0.0879072 -0.442435 -0.0104601 -0.89242" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0410661 0.015 0.001" pos="-0.268796 -0.495188 0.650208" quat="0.0964792 -0.331698 0.122512 -0.930408" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.123362 0.05 0.001" pos="-0.356759 -0.53946 0.595084" quat="0.156535 0.208631 -0.529615 -0.807142" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0907177 0.0381117 0.001" pos="0.288449 -0.700175 0.614978" quat="0.974695 0.0951658 0.178527 -0.0950866" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0947767 0.0321506 0.001" pos="0.0551108 -0.811826 0.598158" quat="0.572923 -0.0358668 0.281705 -0.76884" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0940539 0.0382445 0.001" pos="0.118929 -0.756191 0.658867" quat="0.449328 -0.208213 0.109304 -0.861861" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.074995 0.0232805 0.001" pos="-0.296466 -0.567394 0.663726" quat="0.416902 -0.265392 -0.0791574 -0.865733" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0562231 0.0240489 0.001" pos="-0.18099 -0.596462 0.758131" quat="0.357478 0.0929733 0.103698 -0.923478" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0524686 0.021321 0.001" pos="0.14795 -0.332315 0.550872" quat="0.689647 -0.205808 0.0425767 0.692977" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0524083 0.0223395 0.001" pos="-0.0279315 -0.785728 0.622551" quat="0.299972 0.422835 -0.148022 -0.842209" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0859635 0.0303002 0.001" pos="-0.312035 -0.464667 0.541142" quat="0.356058 -0.348092 0.248008 0.830991" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.070977 0.0283206 0.001" pos="0.140007 -0.33161 0.622943" quat="0.645334 0.317107 -0.125023 0.683635" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0910655 0.0317402 0.001" pos="-0.0336323 -0.358025 0.735139" quat="0.652636 0.162774 -0.0744173 0.736228" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0751491 0.0239914 0.001" pos="-0.0865559 -0.353115 0.648417" quat="0.702476 -0.213487 -0.0196083 0.678651" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.068223 0.0207487 0.001" pos="-0.327091 -0.507139 0.54638" quat="0.0154067 -0.51389 0.00510529 0.857703" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0421011 0.015 0.001" pos="0.267359 -0.623798 0.641688" quat="0.760061 0.462245 -0.14305 0.43379" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0715258 0.0263444 0.001" pos="0.27672 -0.650829 0.591999" quat="0.883399 0.356173 0.214614 -0.216074" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0831529 0.0367501 0.001" pos="-0.0140073 -0.754679 0.765314" quat="0.25761 -0.283541 -0.265935 -0.884602" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0681525 0.0221113 0.001" pos="-0.332772 -0.450336 0.581206" quat="0.410064 -0.251628 0.0279571 0.876213" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0729409 0.029899 0.001" pos="0.0116319 -0.713908 0.779099" quat="0.259399 0.42386 -0.331817 0.801843" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0607774 0.0195927 0.001" pos="0.159314 -0.320173 0.525487" quat="0.586694 -0.398434 0.0679044 0.701733" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.123607 0.0495298 0.001" pos="0.225083 -0.61142 0.766746" quat="0.552397 0.562519 -0.124961 0.602341" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0831463 0.0348767 0.001" pos="-0.319735 -0.443828 0.663852" quat="0.438895 0.0813113 -0.390686 0.805061" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0616288 0.0215692 0.001" pos="-0.073048 -0.770317 0.685392" quat="0.124318 -0.0473015 -0.38073 -0.915069" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.104903 0.0425143 0.001" pos="0.294488 -0.589508 0.534449" quat="0.908217 0.0123013 0.316373 0.273677" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0556971 0.0238766 0.001" pos="0.166651 -0.345448 0.54846" quat="0.930003 0.115692 0.296329 0.184118" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.10196 0.0314214 0.001" pos="-0.21603 -0.452199 0.710393" quat="0.0873568 -0.103465 -0.392358 -0.909791" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0998472 0.0421296 0.001" pos="-0.0265137 -0.787658 0.750034" quat="0.383751 -0.055027 -0.456435 -0.800859" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0783526 0.0328807 0.001" pos="-0.030976 -0.606811 0.805372" quat="0.887633 0.189085 -0.156097 -0.389857" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0998614 0.0362717 0.001" pos="0.137962 -0.719791 0.69474" quat="0.995905 0.00577776 -0.0343642 -0.0834205" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0874858 0.0280431 0.001" pos="-0.0690499 -0.542096 0.674307" quat="0.456128 -0.162322 0.299317 -0.822197" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0498515 0.0196715 0.001" pos="-0.175301 -0.505872 0.801777" quat="0.380753 0.00476511 -0.279025 0.881561" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.119113 0.0432342 0.001" pos="0.302269 -0.71426 0.589728" quat="0.95858 0.12083 0.199297 -0.163721" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0687433 0.0244568 0.001" pos="-0.0353929 -0.382184 0.740461" quat="0.959101 -0.0156224 -0.0710752 0.273549" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0700591 0.0251733 0.001" pos="0.0692972 -0.78665 0.581873" quat="0.694493 0.0988981 0.393934 -0.593897" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0802233 0.0348877 0.001" pos="0.143522 -0.299865 0.570845" quat="0.692937 0.06011 0.0885863 0.713006" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0797738 0.0240938 0.001" pos="0.0497398 -0.306925 0.603596" quat="0.391721 -0.136882 -0.158816 0.895877" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.123702 0.05 0.001" pos="0.075184 -0.252812 0.56684" quat="0.589842 -0.140882 0.106096 0.788025" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.119509 0.0360205 0.001" pos="0.272095 -0.71419 0.500573" quat="0.68105 0.510868 0.181516 -0.492174" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0672634 0.0275675 0.001" pos="0.236243 -0.697507 0.66092" quat="0.80479 -0.136005 -0.379884 -0.435321" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.057957 0.0185608 0.001" pos="0.163345 -0.724929 0.593587" quat="0.670798 0.225167 -0.0187096 -0.706386" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0844333 0.0371511 0.001" pos="0.136045 -0.758809 0.640308" quat="0.523298 0.163848 -0.320888 -0.772233" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0952392 0.0414921 0.001" pos="-0.20285 -0.588983 0.713331" quat="0.273758 0.033316 0.2356 -0.931901" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0429983 0.0183857 0.001" pos="-0.290311 -0.405019 0.625504" quat="0.486015 -0.295279 0.153089 0.808185" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.118718 0.0484477 0.001" pos="0.185781 -0.557442 0.745341" quat="0.648717 0.12968 -0.529578 0.530939" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0510251 0.0218557 0.001" pos="-0.138275 -0.610737 0.755207" quat="0.60951 0.145419 -0.080566 -0.775151" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.122517 0.05 0.001" pos="-0.352096 -0.524457 0.498835" quat="-0.0486843 0.516463 -0.187759 -0.834052" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0544092 0.0230302 0.001" pos="0.179556 -0.391055 0.635827" quat="0.822842 -0.236814 -0.503898 -0.11374" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0758257 0.0321094 0.001" pos="-0.287426 -0.514709 0.565439" quat="0.22268 0.25455 0.182236 -0.923259" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.118466 0.0461892 0.001" pos="0.263907 -0.453816 0.542238" quat="0.906353 0.326159 0.0407434 -0.265491" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0990324 0.0314067 0.001" pos="-0.260698 -0.388696 0.542117" quat="0.534476 -0.370471 0.11614 0.750732" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.071921 0.0227985 0.001" pos="-0.321649 -0.457294 0.599234" quat="-0.0669175 -0.297812 -0.236464 0.92245" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0497288 0.0198583 0.001" pos="-0.0454944 -0.411364 0.712973" quat="0.293747 0.0704727 -0.160448 0.939682" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0893727 0.0370578 0.001" pos="0.198825 -0.726768 0.64802" quat="0.773095 -0.157469 -0.1038 -0.605602" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0625194 0.0209915 0.001" pos="-0.192201 -0.514288 0.758712" quat="0.195596 -0.0274966 -0.234448 0.951851" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.074396 0.0248487 0.001" pos="-0.00599852 -0.454445 0.734135" quat="0.694674 0.67328 -0.251925 -0.025612" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0503795 0.019516 0.001" pos="-0.0822312 -0.473281 0.791473" quat="0.512993 0.554434 0.265355 0.59919" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0427508 0.015 0.001" pos="-0.281576 -0.476354 0.651257" quat="0.352638 0.269836 -0.194001 0.874756" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.100625 0.0393517 0.001" pos="-0.128523 -0.510221 0.693883" quat="0.21041 0.114037 -0.248412 -0.938624" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0923758 0.0285802 0.001" pos="0.0154031 -0.34565 0.6393" quat="0.175906 0.162582 0.0494295 0.969629" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0867394 0.0333632 0.001" pos="-0.181698 -0.477657 0.774851" quat="0.34651 -0.0839891 -0.41702 -0.836045" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0896836 0.0345785 0.001" pos="0.000202452 -0.706695 0.78688" quat="0.309931 0.391446 -0.420143 0.757755" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0744399 0.0330016 0.001" pos="0.154357 -0.324707 0.508256" quat="0.620633 -0.382926 0.172456 0.662149" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0413882 0.0179557 0.001" pos="0.0865926 -0.718539 0.733455" quat="0.99775 -0.00892286 -0.0648281 -0.0145991" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.116646 0.0418214 0.001" pos="-0.00248595 -0.842356 0.705045" quat="0.524081 0.0930562 -0.175399 -0.8282" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.123899 0.05 0.001" pos="0.332226 -0.566439 0.671035" quat="0.824767 0.357359 -0.0838651 0.43014" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0725581 0.0272793 0.001" pos="0.114385 -0.782665 0.670175" quat="0.776805 0.472718 0.0111488 -0.415918" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0534154 0.0232588 0.001" pos="0.247357 -0.707143 0.572244" quat="0.821763 0.0213749 0.269554 -0.501587" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0868013 0.0273349 0.001" pos="-0.305698 -0.451595 0.534903" quat="0.164725 -0.465361 0.169173 0.853045" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.109515 0.045123 0.001" pos="-0.249142 -0.330955 0.633784" quat="0.727465 -0.0933336 0.0279587 0.679192" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0948145 0.039166 0.001" pos="0.0780964 -0.856922 0.661952" quat="0.387481 -0.351852 0.477042 -0.706038" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0485702 0.0174971 0.001" pos="0.111041 -0.332707 0.651354" quat="0.556027 0.37002 -0.44784 0.59444" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.117229 0.0376636 0.001" pos="-0.0195829 -0.850209 0.581375" quat="0.649894 -0.017365 0.538722 -0.535831" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0913714 0.0409511 0.001" pos="0.0895984 -0.508579 0.680913" quat="0.942644 -0.0436429 -0.125895 -0.306051" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.106181 0.0448034 0.001" pos="-0.343179 -0.543463 0.517283" quat="0.241083 0.465454 0.130012 -0.841622" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.122996 0.0463463 0.001" pos="-0.250574 -0.366338 0.558139" quat="0.606778 -0.160072 0.238312 0.741218" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.103528 0.0375335 0.001" pos="-0.0570575 -0.490091 0.853486" quat="0.825557 -0.314274 -0.456417 0.106637" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.107883 0.0477794 0.001" pos="0.124751 -0.854362 0.569363" quat="0.583865 0.383298 0.0811389 -0.711056" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0487903 0.0205223 0.001" pos="0.191633 -0.381557 0.525127" quat="0.864609 0.199794 0.46005 -0.0297961" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0877674 0.0364991 0.001" pos="0.0722387 -0.813418 0.636393" quat="0.904278 -0.130728 0.199921 -0.353869" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.113595 0.0415213 0.001" pos="0.211586 -0.367177 0.461733" quat="0.72568 -0.463114 0.378108 0.340511" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.115121 0.0414387 0.001" pos="-0.288364 -0.548141 0.506655" quat="0.108409 0.5143 -0.14756 -0.837836" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0671768 0.0207187 0.001" pos="0.112545 -0.722847 0.738072" quat="0.946405 -0.316388 -0.0453801 -0.0464421" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0938187 0.0410772 0.001" pos="-0.108414 -0.474261 0.850137" quat="0.745432 0.199612 -0.310564 0.555009" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0941884 0.0341621 0.001" pos="-0.240985 -0.386998 0.744966" quat="0.758056 0.18032 -0.410643 0.473507" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.122168 0.0391664 0.001" pos="-0.0224927 -0.6313 0.763613" quat="0.870506 -0.19389 -0.0889933 -0.443517" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0872354 0.0355987 0.001" pos="0.267993 -0.640866 0.692148" quat="0.845697 0.159063 -0.487532 0.147674" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0498454 0.0200057 0.001" pos="0.206341 -0.378735 0.618069" quat="0.863585 -0.346824 -0.338778 -0.138434" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.10034 0.0352219 0.001" pos="0.0774331 -0.821693 0.708668" quat="0.686771 0.478923 -0.222503 -0.499471" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0828902 0.0284275 0.001" pos="-0.0161697 -0.537297 0.70405" quat="0.617276 0.0306054 -0.28655 -0.732067" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.124307 0.05 0.001" pos="-0.202562 -0.442185 0.812047" quat="0.384807 -0.266406 -0.759965 0.451004" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0921748 0.031439 0.001" pos="-0.153501 -0.654142 0.781356" quat="0.60967 0.138874 -0.111376 -0.772406" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0679487 0.0227218 0.001" pos="-0.296179 -0.468358 0.735953" quat="0.182113 -0.547506 -0.0287523 -0.816239" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0588337 0.0235918 0.001" pos="-0.133106 -0.607095 0.723709" quat="0.592168 0.07818 0.0228575 -0.801688" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.120229 0.0440748 0.001" pos="-0.361107 -0.513845 0.683354" quat="0.1192 -0.282143 0.244483 -0.920008" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0952324 0.0291255 0.001" pos="0.173109 -0.317717 0.510333" quat="0.856085 -0.192818 0.314262 0.362185" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0530797 0.0186756 0.001" pos="0.144848 -0.784985 0.590811" quat="0.791665 0.234521 0.360777 -0.433712" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0437758 0.015 0.001" pos="-0.304589 -0.423147 0.62046" quat="0.251372 -0.365661 0.0827849 0.892329" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0876008 0.0317716 0.001" pos="-0.0592033 -0.758669 0.755503" quat="0.228608 -0.0886296 -0.206269 -0.947278" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0599592 0.0211988 0.001" pos="0.0255659 -0.78699 0.612574" quat="0.792444 -0.065832 0.413356 -0.443661" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0718252 0.0320246 0.001" pos="0.185395 -0.369011 0.641383" quat="0.871363 0.0648635 -0.445726 0.194546" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0863355 0.0311294 0.001" pos="0.119694 -0.681617 0.761626" quat="0.83889 -0.483306 -0.238364 0.0765642" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0412605 0.015 0.001" pos="-0.0162772 -0.708722 0.757556" quat="0.0545607 0.27625 0.109656 0.95325" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0850523 0.0380071 0.001" pos="0.138842 -0.763946 0.665505" quat="0.855286 -0.436564 0.259067 -0.103837" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.113158 0.0452187 0.001" pos="-0.191476 -0.448158 0.808287" quat="0.474298 -0.0950349 -0.523669 0.701271" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0933067 0.0284982 0.001" pos="0.216998 -0.371051 0.62089" quat="0.956139 -0.27912 -0.0789369 0.0407447" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.117275 0.0409007 0.001" pos="-0.121116 -0.516087 0.776378" quat="0.610635 -0.153299 -0.498464 -0.595951" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0907637 0.0376625 0.001" pos="-0.11009 -0.462137 0.818317" quat="0.480121 0.554666 0.100001 0.672182" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0806866 0.0360373 0.001" pos="0.149674 -0.808515 0.57171" quat="0.789002 0.134322 0.411884 -0.435643" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.124627 0.0481984 0.001" pos="-0.124695 -0.681136 0.758212" quat="0.69242 0.0163788 -0.00700006 -0.721275" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.100547 0.0307383 0.001" pos="0.152784 -0.310896 0.502422" quat="0.711718 -0.266852 0.184415 0.623088" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0478465 0.0172912 0.001" pos="0.113262 -0.804031 0.610206" quat="0.648895 0.101869 0.313823 -0.685619" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0952345 0.0326952 0.001" pos="-0.0492178 -0.524505 0.839717" quat="0.876389 0.255574 -0.349086 0.211572" material="leaf"/>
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
    <body name="avocado" pos="0.0374189 -0.38621 0.566078" quat="0.994892 0.100788 -0.00568662 0">
      <geom name="avocado_body" type="ellipsoid" size="0.02211 0.02211 0.0270036" pos="0 0 -0.010558" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0141287 0.0141287 0.0236771" pos="0 0 0.0138845" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0355616 -0.000371179 0.000404576 0.0600911" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000371179 0.000404576 0.0600911 -0.00148472 0.0016183 0.0846207" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00148472 0.0016183 0.0846207 -0.00334061 0.00364118 0.10915" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0673811 -0.108737 0.580495" xyaxes="-0.985612 0.169022 0 -0.000857322 -0.00499928 0.999987" fovy="69.4"/>
  </worldbody>
</mujoco>
