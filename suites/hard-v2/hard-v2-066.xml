<mujoco model="hard-v2-066">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.264141" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.264141 0.052967 -0.444581 0.48845" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.052967 -0.444581 0.48845 0.0138106 -0.420427 0.63151" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.0138106 -0.420427 0.63151 -0.0471085 -0.411373 0.702496" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.0138106 -0.420427 0.63151 0.0437483 -0.399974 0.719066" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.0138106 -0.420427 0.63151 0.0279748 -0.350548 0.728104" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.052967 -0.444581 0.48845 0.144938 -0.431014 0.628904" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.144938 -0.431014 0.628904 0.241522 -0.396934 0.691735" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.144938 -0.431014 0.628904 0.195231 -0.443631 0.750332" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.052967 -0.444581 0.48845 0.0118026 -0.38383 0.623864" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.0118026 -0.38383 0.623864 0.0294982 -0.356764 0.712694" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.0118026 -0.38383 0.623864 0.0105036 -0.305915 0.67803" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.0118026 -0.38383 0.623864 0.0147368 -0.359784 0.722329" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.264141 -0.0410305 -0.528102 0.427929" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.0410305 -0.528102 0.427929 -0.0710906 -0.45562 0.519028" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.0710906 -0.45562 0.519028 -0.12978 -0.405054 0.574207" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.0710906 -0.45562 0.519028 -0.0592939 -0.394106 0.582287" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.0710906 -0.45562 0.519028 -0.10306 -0.436956 0.583294" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.0410305 -0.528102 0.427929 -0.0587161 -0.469671 0.544881" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.0587161 -0.469671 0.544881 -0.048386 -0.45685 0.640462" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.0587161 -0.469671 0.544881 -0.0408164 -0.397453 0.602038" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.0410305 -0.528102 0.427929 -0.132482 -0.560317 0.504568" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.132482 -0.560317 0.504568 -0.179815 -0.53847 0.55951" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.132482 -0.560317 0.504568 -0.213506 -0.52578 0.535424" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.132482 -0.560317 0.504568 -0.226562 -0.561337 0.532809" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.264141 -0.0363413 -0.623891 0.496605" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="-0.0363413 -0.623891 0.496605 -0.00853432 -0.677606 0.645495" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.00853432 -0.677606 0.645495 0.0325199 -0.741753 0.724286" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.00853432 -0.677606 0.645495 0.0418361 -0.722401 0.737262" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="-0.00853432 -0.677606 0.645495 0.0512166 -0.687258 0.757957" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="-0.0363413 -0.623891 0.496605 -0.158347 -0.711258 0.60529" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.158347 -0.711258 0.60529 -0.279894 -0.729615 0.67756" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.158347 -0.711258 0.60529 -0.225594 -0.799636 0.665571" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="-0.158347 -0.711258 0.60529 -0.258699 -0.801043 0.66419" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="-0.0363413 -0.623891 0.496605 -0.038685 -0.701275 0.646362" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="-0.038685 -0.701275 0.646362 -0.0184745 -0.768357 0.745402" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="-0.038685 -0.701275 0.646362 -0.0846954 -0.730823 0.744029" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.012" fromto="0.01 -0.5 0.264141 0.139412 -0.562145 0.476653" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="0.139412 -0.562145 0.476653 0.255644 -0.466707 0.599277" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="0.255644 -0.466707 0.599277 0.385915 -0.416862 0.652794" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="0.255644 -0.466707 0.599277 0.36969 -0.452247 0.682369" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="0.255644 -0.466707 0.599277 0.337783 -0.451435 0.6939" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.0069282" fromto="0.139412 -0.562145 0.476653 0.28955 -0.55602 0.540018" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.004" fromto="0.28955 -0.55602 0.540018 0.379481 -0.604837 0.60841" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.004" fromto="0.28955 -0.55602 0.540018 0.374019 -0.556383 0.637375" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.004" fromto="0.28955 -0.55602 0.540018 0.408888 -0.591312 0.566041" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.0069282" fromto="0.139412 -0.562145 0.476653 0.181825 -0.565882 0.673708" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.004" fromto="0.181825 -0.565882 0.673708 0.214389 -0.524431 0.784096" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.004" fromto="0.181825 -0.565882 0.673708 0.191207 -0.510108 0.812702" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.004" fromto="0.181825 -0.565882 0.673708 0.267559 -0.516898 0.794833" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.003" fromto="0.0279748 -0.350548 0.728104 0.018661 -0.336106 0.721875" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0798062 0.031126 0.001" pos="0.294404 -0.508046 0.656886" quat="0.421128 0.399196 -0.197649 0.790082" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.111428 0.0379259 0.001" pos="-0.049332 -0.834601 0.750049" quat="0.419063 0.0260439 -0.296436 -0.857808" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0552026 0.0170504 0.001" pos="0.432531 -0.411444 0.600582" quat="0.726648 -0.551353 0.299203 0.280125" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0431686 0.015 0.001" pos="0.422764 -0.579538 0.615663" quat="0.958549 -0.0132893 0.19754 -0.204902" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0611617 0.0207288 0.001" pos="-0.255087 -0.627479 0.521102" quat="0.502071 -0.0935131 0.273832 -0.814982" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.064912 0.0252435 0.001" pos="0.0797906 -0.32163 0.702259" quat="0.954402 -0.0343144 -0.0556112 0.291286" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0791484 0.0243606 0.001" pos="0.257212 -0.472746 0.712532" quat="0.89554 0.0881068 0.152934 0.408481" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0997407 0.0328509 0.001" pos="0.0020283 -0.869254 0.69882" quat="0.754406 -0.161007 0.345977 -0.534086" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.113401 0.0498747 0.001" pos="-0.344471 -0.620497 0.697808" quat="0.498395 0.0117126 -0.138095 0.855801" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.075309 0.0238704 0.001" pos="0.258247 -0.568782 0.808626" quat="0.557876 -0.759104 0.0574217 -0.330512" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0844466 0.0371788 0.001" pos="-0.0269924 -0.383311 0.803872" quat="0.365444 -0.300886 -0.408035 -0.780657" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0698081 0.0267225 0.001" pos="-0.0538012 -0.31346 0.722199" quat="0.307578 0.0577347 -0.0391574 0.948962" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.104382 0.035547 0.001" pos="0.291358 -0.450586 0.738563" quat="0.906213 0.167797 0.173656 0.347082" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0616031 0.0196463 0.001" pos="0.227768 -0.451597 0.768617" quat="0.769051 0.0593223 0.145539 0.619564" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0482477 0.019623 0.001" pos="-0.270632 -0.811038 0.605802" quat="0.326596 0.370663 0.151168 -0.856208" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0915735 0.0401787 0.001" pos="0.0869783 -0.466333 0.744868" quat="0.142809 -0.328772 0.0226149 -0.933275" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0817995 0.0254483 0.001" pos="0.448715 -0.504881 0.605154" quat="0.89131 0.31312 0.251882 0.209948" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.111851 0.0437305 0.001" pos="0.150346 -0.338089 0.694687" quat="0.930688 -0.246827 0.00990655 0.26981" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.076131 0.0232882 0.001" pos="0.0157196 -0.266688 0.711534" quat="0.65107 -0.0225811 -0.016532 0.758501" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0638057 0.0238484 0.001" pos="-0.007849 -0.809433 0.724581" quat="0.48643 -0.085183 0.146262 -0.857168" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0932064 0.0336865 0.001" pos="-0.159028 -0.368622 0.526191" quat="0.393486 0.130898 0.555658 0.72061" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.057609 0.0173306 0.001" pos="0.257635 -0.481398 0.815644" quat="0.922482 0.326774 0.0440516 0.200763" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0999416 0.0365198 0.001" pos="-0.289921 -0.634327 0.470603" quat="0.309167 0.358888 -0.134992 -0.870283" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.119949 0.0391637 0.001" pos="-0.365343 -0.800164 0.600537" quat="0.276025 0.327434 -0.0371714 -0.902893" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0743087 0.0256876 0.001" pos="-0.038867 -0.769615 0.651365" quat="0.537308 0.0220365 0.0507479 -0.841569" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0931226 0.0332799 0.001" pos="0.297949 -0.437595 0.616329" quat="0.951805 0.067355 0.252838 -0.160014" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.078219 0.0275732 0.001" pos="0.475673 -0.527017 0.556258" quat="0.92316 -0.0774051 0.0253408 0.375689" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0863975 0.0343729 0.001" pos="-0.303421 -0.820127 0.653694" quat="0.549925 0.0976218 -0.0111265 -0.829415" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0627053 0.0231758 0.001" pos="-0.17459 -0.45965 0.569775" quat="0.143696 0.0236263 0.186432 -0.971615" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0672302 0.0219933 0.001" pos="0.29763 -0.532852 0.670582" quat="0.756721 -0.0952424 -0.232725 -0.603441" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.111766 0.0466582 0.001" pos="0.266362 -0.628167 0.820599" quat="0.855536 -0.0166147 -0.267551 -0.442943" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0684834 0.025187 0.001" pos="0.361149 -0.490273 0.751732" quat="0.682609 -0.165803 -0.545009 -0.457732" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0417808 0.0151332 0.001" pos="-0.202601 -0.54575 0.570534" quat="0.322254 0.468705 -0.253981 0.78228" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0810015 0.0332942 0.001" pos="0.353746 -0.437277 0.774062" quat="0.275455 0.597244 -0.200961 0.725975" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0565609 0.0230254 0.001" pos="0.044537 -0.741287 0.734178" quat="0.980522 -0.141958 -0.131403 0.0340343" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0681962 0.0223028 0.001" pos="-0.128112 -0.393371 0.481931" quat="0.415509 -0.258495 0.193465 0.850355" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.122583 0.0448588 0.001" pos="0.253591 -0.384533 0.782596" quat="0.646697 -0.252244 -0.263711 0.669785" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0994815 0.0401081 0.001" pos="0.189428 -0.515332 0.867394" quat="-0.214508 0.429754 0.478478 0.735089" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.090407 0.0332893 0.001" pos="0.0169342 -0.25561 0.716938" quat="0.678361 0.225714 0.223613 0.662477" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0628621 0.025708 0.001" pos="0.304063 -0.515041 0.684016" quat="0.745524 -0.0437944 -0.453903 -0.486054" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0780436 0.0315409 0.001" pos="-0.0322029 -0.319211 0.535716" quat="0.793191 -0.136387 0.205065 0.556951" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0643815 0.0281707 0.001" pos="-0.299251 -0.750456 0.690476" quat="0.235777 0.23686 -0.0905514 0.93814" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0460562 0.0199976 0.001" pos="0.249615 -0.336447 0.689824" quat="0.725817 0.19865 0.193826 0.629412" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0688763 0.0228094 0.001" pos="0.282513 -0.46376 0.689566" quat="0.915416 0.00302605 -0.0537416 -0.398893" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0439357 0.0156964 0.001" pos="0.383071 -0.43622 0.662206" quat="0.960327 0.0802395 0.236963 0.123217" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0537731 0.016729 0.001" pos="0.278595 -0.533464 0.769391" quat="0.987331 0.156779 -0.00736045 -0.023308" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0988755 0.0313165 0.001" pos="-0.244072 -0.909176 0.631616" quat="0.732318 0.167134 0.0449948 -0.658599" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.123537 0.0478365 0.001" pos="0.425202 -0.428314 0.650451" quat="0.826155 0.0468459 -0.0253167 0.560921" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0957058 0.0397168 0.001" pos="-0.258094 -0.508667 0.618688" quat="0.248285 0.505177 0.0650458 0.823966" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0972722 0.031999 0.001" pos="0.284122 -0.422386 0.594301" quat="0.941159 -0.121258 0.315462 -0.000770474" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.106561 0.0417203 0.001" pos="-0.23099 -0.463937 0.572338" quat="0.518558 0.153934 -0.179112 0.821779" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.115918 0.0408932 0.001" pos="0.328086 -0.623199 0.757224" quat="0.924954 -0.145693 -0.0118446 -0.350847" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0631527 0.0210989 0.001" pos="0.390902 -0.558246 0.49159" quat="0.877859 0.194355 0.437708 0.00141686" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.048938 0.018009 0.001" pos="0.0769076 -0.351702 0.73488" quat="0.990118 0.0764647 -0.093641 0.0710708" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0466181 0.0188274 0.001" pos="0.349206 -0.601288 0.520147" quat="0.880663 -0.138217 0.384331 -0.240039" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0465663 0.0203285 0.001" pos="0.187184 -0.482319 0.734607" quat="0.439567 -0.448267 -0.542508 0.558142" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0837418 0.0257492 0.001" pos="-0.0724162 -0.345516 0.6045" quat="0.79117 -0.170945 -0.250478 0.531119" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0866736 0.0263481 0.001" pos="0.364645 -0.365691 0.636515" quat="0.833235 0.0745408 0.121976 0.534121" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.109705 0.0401359 0.001" pos="-0.299454 -0.610229 0.444222" quat="0.378235 0.254324 0.406696 -0.791742" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0900728 0.0343473 0.001" pos="0.294149 -0.39578 0.768705" quat="0.327062 0.45139 -0.00725553 0.830196" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0643257 0.0283851 0.001" pos="0.330457 -0.528752 0.676759" quat="0.805905 -0.151859 -0.0716019 -0.56774" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0901903 0.0285574 0.001" pos="0.00478869 -0.763974 0.812949" quat="0.477847 -0.22578 -0.152426 -0.835136" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0737738 0.0284921 0.001" pos="0.20193 -0.336999 0.725187" quat="0.632567 -0.215389 -0.614827 0.418873" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0471147 0.015 0.001" pos="-0.216863 -0.582789 0.547371" quat="0.316436 -0.109049 0.2887 -0.897011" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.117916 0.0491025 0.001" pos="-0.0863834 -0.282808 0.574526" quat="0.603893 0.525398 0.371909 0.470057" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.102918 0.0379322 0.001" pos="0.0910671 -0.466979 0.764566" quat="0.301405 0.0420951 -0.0370116 0.951847" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0929816 0.0328119 0.001" pos="-0.0153 -0.432017 0.673322" quat="0.785128 0.295439 -0.543997 -0.0188817" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0716366 0.0228363 0.001" pos="0.0300375 -0.721097 0.796033" quat="0.882325 -0.0888617 -0.391561 0.245532" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0793594 0.0313724 0.001" pos="-0.15019 -0.585557 0.627404" quat="0.760493 0.0863479 -0.606226 -0.216066" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.10234 0.0375205 0.001" pos="0.0859543 -0.274563 0.65323" quat="0.879932 -0.0753606 0.0231022 0.468516" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0951733 0.0374341 0.001" pos="0.098332 -0.473294 0.751377" quat="0.295915 0.113121 0.200565 0.927045" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0452945 0.0191193 0.001" pos="0.0661443 -0.329998 0.66625" quat="0.970946 -0.1135 -0.163528 0.132813" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0932941 0.035323 0.001" pos="0.414198 -0.507922 0.623665" quat="0.934573 -0.0663296 0.0596675 -0.344404" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0849011 0.0376882 0.001" pos="-0.301357 -0.828193 0.60705" quat="0.198461 0.285349 0.143561 -0.926596" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0604638 0.0220743 0.001" pos="-0.0490598 -0.426235 0.634238" quat="0.906748 0.177661 -0.351827 0.149874" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.106232 0.0395776 0.001" pos="-0.307883 -0.813 0.585535" quat="0.295503 0.138887 0.616501 -0.71646" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0880129 0.0307564 0.001" pos="-0.0583594 -0.246902 0.63441" quat="0.265438 -0.307796 -0.293644 0.865204" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.117257 0.0414491 0.001" pos="0.151037 -0.698416 0.675279" quat="0.995502 -0.0032572 0.0922054 0.0215269" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0673804 0.0225528 0.001" pos="0.078736 -0.404432 0.751138" quat="0.901649 -0.143371 -0.304201 -0.271912" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.122474 0.0369597 0.001" pos="-0.0679603 -0.41217 0.793163" quat="-0.00121031 -0.325858 0.113453 -0.938586" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0470122 0.0205688 0.001" pos="-0.0366431 -0.36894 0.685302" quat="0.035296 0.233557 0.016258 0.971566" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0694359 0.026903 0.001" pos="-0.282707 -0.831249 0.612016" quat="0.222597 0.33503 0.0486703 -0.914241" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0542498 0.018003 0.001" pos="0.387303 -0.621921 0.649122" quat="0.78289 -0.0699695 -0.0858541 -0.612222" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.117751 0.0361431 0.001" pos="0.263872 -0.266691 0.679082" quat="0.751615 -0.138764 -0.0552104 0.642473" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0403901 0.015 0.001" pos="-0.021984 -0.33293 0.744283" quat="0.208584 0.074298 -0.380343 0.897948" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0977701 0.0326165 0.001" pos="0.32338 -0.44947 0.642024" quat="0.825151 -0.476363 0.287744 -0.096997" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0837466 0.028455 0.001" pos="0.0827033 -0.252158 0.643954" quat="0.924709 0.0994577 0.193068 0.312643" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0849744 0.0260001 0.001" pos="0.298251 -0.562511 0.746088" quat="0.953745 -0.278902 -0.00968577 -0.111764" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0739104 0.0278265 0.001" pos="-0.120537 -0.377293 0.589251" quat="0.296478 0.0796046 0.0395352 0.950895" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0474847 0.0204795 0.001" pos="0.238769 -0.411807 0.718676" quat="0.936392 0.256653 0.0883246 0.222481" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0744871 0.0303923 0.001" pos="-0.23458 -0.56985 0.609489" quat="0.114409 -0.560765 -0.0792271 -0.816196" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0860142 0.0334679 0.001" pos="-0.266017 -0.709636 0.59944" quat="0.0758174 -0.0503592 0.225084 0.970079" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0918644 0.0393016 0.001" pos="0.156372 -0.363419 0.809289" quat="0.527679 0.199347 -0.222341 0.795223" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.116554 0.0450368 0.001" pos="0.445179 -0.50815 0.650265" quat="0.840589 0.321153 -0.0797085 0.428856" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0924686 0.0293579 0.001" pos="0.0409005 -0.250164 0.705211" quat="0.720262 0.185128 0.211359 0.634254" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0404473 0.015 0.001" pos="-0.195579 -0.482229 0.547661" quat="0.696769 -0.0312247 -0.283619 0.658102" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.118299 0.0416542 0.001" pos="0.401452 -0.639384 0.663194" quat="0.813748 0.068364 -0.520901 -0.248601" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.111819 0.0419067 0.001" pos="0.104895 -0.497411 0.81934" quat="0.348836 -0.166537 -0.428767 -0.81654" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0891218 0.0370498 0.001" pos="-0.229903 -0.639534 0.691326" quat="0.557636 0.201996 -0.256071 0.763327" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.117578 0.040502 0.001" pos="-0.289432 -0.779532 0.554595" quat="0.192174 0.262987 0.19844 -0.924407" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.104998 0.034996 0.001" pos="0.430407 -0.689466 0.624256" quat="0.759349 0.203481 -0.443055 -0.430913" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.107935 0.0336112 0.001" pos="-0.0347036 -0.838052 0.745654" quat="0.743281 0.329166 -0.339769 -0.473012" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0780968 0.0260682 0.001" pos="0.00132506 -0.241386 0.615179" quat="0.667328 -0.0679048 0.393951 0.628383" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.10449 0.0433572 0.001" pos="-0.0377866 -0.836204 0.72994" quat="0.443569 -0.132065 0.16944 -0.870113" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0970113 0.0354177 0.001" pos="-0.273603 -0.658433 0.562907" quat="0.534318 0.0672404 -0.348019 -0.767376" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.119618 0.05 0.001" pos="-0.148182 -0.353472 0.640425" quat="0.159884 -0.266362 -0.277323 0.909165" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.086175 0.035681 0.001" pos="-0.105781 -0.812436 0.771307" quat="0.222776 -0.137514 0.0209489 -0.964895" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0418914 0.0156477 0.001" pos="0.411602 -0.525484 0.611792" quat="0.925341 -0.183338 0.106521 0.3143" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0748291 0.0256935 0.001" pos="0.281351 -0.445552 0.633523" quat="0.926139 0.226519 0.15498 -0.258723" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.10014 0.0351276 0.001" pos="-0.331257 -0.631932 0.71038" quat="0.514025 0.112837 -0.091699 0.845362" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0977938 0.0297481 0.001" pos="0.00318975 -0.372945 0.500681" quat="0.824377 -0.269647 0.170378 0.467616" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.123564 0.0427326 0.001" pos="-0.272433 -0.765761 0.784364" quat="0.185366 0.520272 -0.124278 0.824325" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0831564 0.0287158 0.001" pos="-0.323395 -0.815552 0.594923" quat="0.12567 0.358173 0.0518958 -0.923702" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0875986 0.0337966 0.001" pos="0.425385 -0.664165 0.627503" quat="0.790494 -0.0727159 -0.346682 -0.499643" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0935933 0.0418416 0.001" pos="0.464919 -0.557557 0.485265" quat="0.87202 -0.245916 0.339525 0.252642" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.105967 0.040912 0.001" pos="0.282287 -0.384334 0.769747" quat="0.436781 0.355486 -0.185005 0.805373" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.094334 0.0300062 0.001" pos="-0.0370525 -0.344538 0.767564" quat="0.239448 0.270464 0.118486 0.924919" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.102651 0.0427599 0.001" pos="-0.168533 -0.455464 0.673196" quat="0.519516 -0.255749 -0.488402 -0.652808" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0766024 0.0320119 0.001" pos="0.36757 -0.347146 0.691857" quat="0.676462 0.245447 -0.140086 0.680096" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0594739 0.0244181 0.001" pos="0.425697 -0.656789 0.597291" quat="0.740589 -0.253726 -0.0715405 -0.618088" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0418027 0.0183452 0.001" pos="0.340387 -0.448499 0.722435" quat="0.468394 0.462858 -0.470571 0.587309" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0504937 0.0210271 0.001" pos="0.262706 -0.546807 0.678697" quat="0.877948 0.438141 0.19064 -0.0299509" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0574837 0.0215958 0.001" pos="0.250709 -0.495444 0.717412" quat="0.664066 -0.645153 -0.176456 0.334151" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0761427 0.0286367 0.001" pos="-0.117923 -0.424486 0.651751" quat="0.0220512 0.217834 -0.18998 -0.957063" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0982266 0.034961 0.001" pos="0.0129874 -0.712564 0.784401" quat="0.916911 0.0691593 -0.388878 0.0571394" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0916499 0.0302832 0.001" pos="-0.235753 -0.651974 0.556208" quat="0.53958 0.0468992 -0.360319 -0.75949" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0961783 0.0305461 0.001" pos="0.391028 -0.332365 0.592671" quat="0.767149 -0.22968 0.113022 0.58818" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.114314 0.0362131 0.001" pos="-0.129599 -0.850438 0.724078" quat="0.565329 0.0823516 0.0169268 -0.82057" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0535211 0.0166535 0.001" pos="0.00736105 -0.68766 0.77807" quat="0.298399 0.478417 -0.109838 0.818542" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0916144 0.0303183 0.001" pos="0.0346164 -0.44936 0.758884" quat="0.731666 -0.00870125 -0.367511 -0.574042" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.105283 0.0380973 0.001" pos="0.277496 -0.406401 0.760319" quat="0.760675 -0.0973482 0.0196026 0.641493" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.110278 0.0441952 0.001" pos="-0.0432092 -0.650714 0.82814" quat="0.806764 -0.0663604 -0.471942 0.349283" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.110173 0.0403897 0.001" pos="-0.305816 -0.696152 0.670122" quat="0.231278 0.146613 -0.0968217 0.956891" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0879593 0.0299585 0.001" pos="0.119158 -0.37101 0.771319" quat="0.969622 0.0514405 -0.221254 -0.0907441" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0561201 0.0249102 0.001" pos="0.22698 -0.49193 0.847635" quat="0.344549 0.309843 -0.342377 0.81735" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.110018 0.0377905 0.001" pos="-0.302065 -0.80187 0.553591" quat="0.318464 0.270485 0.428373 -0.801196" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0643082 0.0223 0.001" pos="0.433606 -0.462182 0.636479" quat="0.949223 0.043993 0.301084 -0.0799347" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.067188 0.0210738 0.001" pos="-0.305585 -0.77433 0.619235" quat="0.407777 0.174966 0.292634 -0.847036" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0652011 0.0233702 0.001" pos="-0.109962 -0.393457 0.651051" quat="0.523917 0.590816 -0.33402 0.514663" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0796062 0.0294458 0.001" pos="0.109022 -0.343224 0.687746" quat="0.931749 -0.0878698 0.0477408 0.349061" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0892916 0.0309221 0.001" pos="-0.264946 -0.469692 0.545172" quat="0.519668 -0.040782 -0.204639 0.828495" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.106477 0.0425352 0.001" pos="0.131618 -0.531069 0.80569" quat="0.486091 -0.0433964 -0.399471 -0.776051" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.106695 0.0459069 0.001" pos="0.390774 -0.55648 0.694327" quat="0.81495 0.310634 -0.227846 -0.432954" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.112051 0.0390211 0.001" pos="-0.0113443 -0.835797 0.758596" quat="0.477574 -0.25027 0.246259 -0.805384" material="leaf"/>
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
    <body name="avocado" pos="0.0167177 -0.354507 0.590132" quat="0.996483 -0.0796236 -0.0260998 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0221716 0.0221716 0.0307438" pos="0 0 -0.00442201" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0185911 0.0185911 0.0293506" pos="0 0 0.00581525" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0331658 0.000985543 -0.000303264 0.0663479" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000985543 -0.000303264 0.0663479 0.00394217 -0.00121306 0.09953" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00394217 -0.00121306 0.09953 0.00886988 -0.00272938 0.132712" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0223534 0.0126472 0.591894" xyaxes="-0.997487 -0.0708527 0 0.0050982 -0.0717741 0.997408" fovy="69.4"/>
  </worldbody>
</mujoco>
