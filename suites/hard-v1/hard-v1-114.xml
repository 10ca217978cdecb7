<mujoco model="hard-v1-114">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.255731" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.255731 0.0967684 -0.541074 0.446282" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0967684 -0.541074 0.446282 0.164417 -0.469283 0.57129" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.164417 -0.469283 0.57129 0.239464 -0.383629 0.617303" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.164417 -0.469283 0.57129 0.170243 -0.407249 0.653903" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.0967684 -0.541074 0.446282 0.127756 -0.503056 0.594422" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.127756 -0.503056 0.594422 0.189275 -0.46171 0.679279" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.127756 -0.503056 0.594422 0.183304 -0.446717 0.684218" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="0.0967684 -0.541074 0.446282 0.111794 -0.56958 0.574684" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.111794 -0.56958 0.574684 0.120338 -0.611978 0.651834" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.111794 -0.56958 0.574684 0.124618 -0.532933 0.651077" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.012" fromto="0.01 -0.5 0.255731 0.0381086 -0.44227 0.417088" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.0069282" fromto="0.0381086 -0.44227 0.417088 0.100157 -0.395881 0.510936" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.100157 -0.395881 0.510936 0.10841 -0.365467 0.580031" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.100157 -0.395881 0.510936 0.128774 -0.3768 0.589481" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="0.0381086 -0.44227 0.417088 0.0432162 -0.321137 0.468313" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.0432162 -0.321137 0.468313 0.0518009 -0.290911 0.467427" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.0432162 -0.321137 0.468313 0.0494912 -0.289784 0.501923" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.0432162 -0.321137 0.468313 0.0599107 -0.290237 0.493041" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="0.0381086 -0.44227 0.417088 0.0272683 -0.408553 0.540881" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.0272683 -0.408553 0.540881 0.0568461 -0.393485 0.632937" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.0272683 -0.408553 0.540881 0.00970139 -0.355002 0.599805" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.255731 -0.0969192 -0.497078 0.477418" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="-0.0969192 -0.497078 0.477418 -0.21111 -0.563061 0.613698" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.21111 -0.563061 0.613698 -0.255795 -0.620791 0.739135" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.21111 -0.563061 0.613698 -0.338139 -0.570177 0.687064" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="-0.0969192 -0.497078 0.477418 -0.19676 -0.398493 0.554802" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.19676 -0.398493 0.554802 -0.24804 -0.319588 0.563033" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.19676 -0.398493 0.554802 -0.229449 -0.317497 0.578879" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.0969192 -0.497078 0.477418 -0.192311 -0.404859 0.5804" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.192311 -0.404859 0.5804 -0.213434 -0.320565 0.616347" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.192311 -0.404859 0.5804 -0.220259 -0.328731 0.643581" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.012" fromto="0.01 -0.5 0.255731 -0.0388903 -0.575334 0.464678" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="-0.0388903 -0.575334 0.464678 -0.0391057 -0.550256 0.610448" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.0391057 -0.550256 0.610448 -0.0472969 -0.560604 0.702026" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="-0.0391057 -0.550256 0.610448 -0.0508552 -0.575062 0.695177" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="-0.0388903 -0.575334 0.464678 -0.0398131 -0.563425 0.643254" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="-0.0398131 -0.563425 0.643254 -0.0646906 -0.589293 0.748077" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="-0.0398131 -0.563425 0.643254 0.00594242 -0.523053 0.759795" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="-0.0398131 -0.563425 0.643254 -0.042112 -0.488989 0.764632" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.0069282" fromto="-0.0388903 -0.575334 0.464678 -0.00325352 -0.59837 0.596985" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="-0.00325352 -0.59837 0.596985 0.0524826 -0.624559 0.684934" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.004" fromto="-0.00325352 -0.59837 0.596985 -0.0138983 -0.592563 0.686546" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.004" fromto="-0.00325352 -0.59837 0.596985 0.0211859 -0.643468 0.663905" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.012" fromto="0.01 -0.5 0.255731 0.0413433 -0.596983 0.463052" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00848528" fromto="0.0413433 -0.596983 0.463052 0.0316123 -0.666942 0.604199" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.006" fromto="0.0316123 -0.666942 0.604199 0.0676526 -0.740804 0.679693" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.006" fromto="0.0316123 -0.666942 0.604199 0.0397001 -0.67366 0.71887" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.00848528" fromto="0.0413433 -0.596983 0.463052 0.090826 -0.531675 0.613303" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.00489898" fromto="0.090826 -0.531675 0.613303 0.141508 -0.530523 0.717114" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.00489898" fromto="0.090826 -0.531675 0.613303 0.121286 -0.528216 0.732316" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.00489898" fromto="0.090826 -0.531675 0.613303 0.124409 -0.53552 0.741184" material="bark"/>
    <geom name="branch_51" type="capsule" size="0.003" fromto="0.170243 -0.407249 0.653903 0.0205221 -0.377282 0.651417" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0723809 0.0245434 0.001" pos="-0.0623431 -0.504403 0.811027" quat="0.169954 0.283515 -0.179077 0.926643" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0882284 0.0338186 0.001" pos="0.0376539 -0.474538 0.742163" quat="0.326092 0.183489 -0.173964 0.910896" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0571358 0.0180144 0.001" pos="0.00405263 -0.595018 0.706649" quat="0.525892 0.39166 -0.301515 0.692191" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0870235 0.031102 0.001" pos="-0.170582 -0.280142 0.567808" quat="0.831975 0.144629 0.0326865 0.534632" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0560644 0.0215365 0.001" pos="-0.356162 -0.61867 0.644475" quat="0.418812 0.179036 0.10924 -0.883521" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0564314 0.0224364 0.001" pos="-0.216701 -0.279542 0.52132" quat="0.726771 -0.351114 0.106199 0.580728" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0409749 0.015 0.001" pos="-0.0668974 -0.640737 0.730178" quat="0.666621 0.006169 0.00624859 -0.745345" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.122472 0.0457323 0.001" pos="0.194349 -0.560235 0.740667" quat="0.786495 -0.141446 -0.379457 -0.466295" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0525134 0.0159445 0.001" pos="0.211837 -0.325633 0.638071" quat="0.328157 0.43325 0.459093 0.702738" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0545402 0.0241984 0.001" pos="0.0154413 -0.475842 0.718895" quat="0.876352 0.373915 0.130288 0.274263" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.055117 0.0189294 0.001" pos="0.0977283 -0.464812 0.735893" quat="0.602012 -0.0518393 -0.320012 0.729717" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0708885 0.0214695 0.001" pos="0.134717 -0.453426 0.750471" quat="-0.124189 -0.478338 0.241088 -0.835252" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0472151 0.0192543 0.001" pos="0.0782846 -0.354524 0.614005" quat="0.262357 0.214938 -0.219242 0.914824" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0759814 0.0316503 0.001" pos="0.00337864 -0.803147 0.69581" quat="0.382195 0.0264895 -0.292486 -0.876172" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0636354 0.019109 0.001" pos="0.122635 -0.263776 0.455296" quat="0.882202 0.356679 0.295335 0.0853089" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0446548 0.0158306 0.001" pos="-0.255983 -0.317751 0.655234" quat="-0.108991 0.352232 0.409348 0.834558" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0827937 0.0277604 0.001" pos="-0.288472 -0.546155 0.789107" quat="0.505516 0.255178 -0.166027 0.807324" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.083571 0.0323529 0.001" pos="-0.290183 -0.330907 0.483765" quat="0.170176 -0.407509 0.164805 0.881939" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0922746 0.0377357 0.001" pos="0.10842 -0.379527 0.654827" quat="0.467697 0.245464 0.272482 0.804214" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.111291 0.0338006 0.001" pos="0.303614 -0.514853 0.672087" quat="0.969124 0.116107 0.00331992 -0.217501" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0912912 0.0304471 0.001" pos="0.047395 -0.457398 0.741116" quat="0.308267 0.315556 0.221233 0.869742" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.068279 0.0242184 0.001" pos="0.262499 -0.459546 0.643817" quat="0.983607 -0.00450026 0.177212 0.0330653" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0645659 0.0253045 0.001" pos="0.0531991 -0.559133 0.725155" quat="0.731514 0.0331467 -0.388581 0.559279" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.113667 0.0418262 0.001" pos="0.0773877 -0.459731 0.656984" quat="0.608536 -0.118017 -0.430118 -0.656319" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0659087 0.0279102 0.001" pos="0.20946 -0.56308 0.69365" quat="0.96541 -0.136364 0.112198 -0.191832" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0413135 0.015 0.001" pos="0.0270505 -0.626382 0.700077" quat="0.821439 -0.424752 -0.0364315 -0.378808" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0962453 0.039957 0.001" pos="0.0599049 -0.731049 0.668133" quat="0.7453 -0.112033 0.124922 -0.645268" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0464891 0.015 0.001" pos="0.0763812 -0.252173 0.464928" quat="0.857057 0.00531929 0.254296 0.448061" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.116141 0.0436263 0.001" pos="0.114167 -0.51583 0.679688" quat="0.874832 0.21276 -0.00733848 0.435141" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0667066 0.021231 0.001" pos="0.155903 -0.464318 0.722074" quat="0.794208 -0.335836 -0.275988 0.424591" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0949328 0.0344619 0.001" pos="0.220863 -0.570613 0.688525" quat="0.843333 -0.475957 -0.0661897 -0.240569" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0913998 0.0337501 0.001" pos="-0.278636 -0.721901 0.715134" quat="0.590485 0.209751 -0.0841951 -0.774754" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0834874 0.0349373 0.001" pos="-0.0633948 -0.513084 0.663424" quat="0.455726 0.14125 0.137462 0.868025" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0457512 0.0175844 0.001" pos="-0.111643 -0.627454 0.742603" quat="0.330501 0.0658719 -0.0510603 -0.940118" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0974418 0.0294257 0.001" pos="0.0859872 -0.476182 0.701642" quat="0.865692 0.403814 0.223002 0.194376" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.097478 0.0430848 0.001" pos="0.212163 -0.658532 0.616986" quat="0.929587 0.236973 -0.0225779 -0.281429" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0642678 0.0204271 0.001" pos="0.0769224 -0.53872 0.735463" quat="0.861152 -0.504251 0.0552481 -0.0330921" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.124199 0.044866 0.001" pos="0.261415 -0.465485 0.692719" quat="0.952821 0.164402 0.121649 0.224291" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.055965 0.0168257 0.001" pos="-0.275455 -0.332503 0.603111" quat="0.111654 -0.0289518 -0.175871 0.977632" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0705107 0.0310064 0.001" pos="0.179005 -0.474382 0.626307" quat="0.863261 -0.285209 -0.0284891 0.41548" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.104876 0.0373054 0.001" pos="0.242011 -0.416118 0.590755" quat="0.674587 -0.719196 0.117617 -0.117709" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0454496 0.0178897 0.001" pos="0.102607 -0.369078 0.603559" quat="0.964112 -0.0982972 0.031257 0.244638" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0565432 0.0205896 0.001" pos="-0.177276 -0.351367 0.684894" quat="0.672318 0.529806 -0.386411 0.343482" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0955029 0.0309754 0.001" pos="0.141632 -0.45949 0.74698" quat="0.566653 -0.222366 -0.502189 -0.614218" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.110611 0.0495795 0.001" pos="-0.253385 -0.327716 0.446896" quat="0.487982 -0.323493 0.460174 0.667432" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0707265 0.0294762 0.001" pos="-0.0784402 -0.493257 0.72937" quat="0.363962 0.149426 -0.169919 0.903511" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0541122 0.0213471 0.001" pos="0.0323041 -0.592627 0.702116" quat="0.784557 0.070535 -0.454843 0.415466" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0785256 0.0295837 0.001" pos="0.178199 -0.373264 0.663609" quat="0.678628 0.136299 0.185617 0.697448" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0724357 0.0291368 0.001" pos="-0.332612 -0.622043 0.749804" quat="0.65336 -0.19168 -0.436741 -0.587909" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0731175 0.0328145 0.001" pos="-0.393741 -0.591698 0.625496" quat="0.067233 0.367623 -0.172318 -0.911394" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.114347 0.0489711 0.001" pos="0.160629 -0.640041 0.714494" quat="0.971666 -0.176502 -0.116122 0.105958" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.119209 0.0493214 0.001" pos="0.0738491 -0.509801 0.828523" quat="0.960101 0.100919 -0.255427 -0.052701" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0920319 0.0366198 0.001" pos="0.0907451 -0.595074 0.682803" quat="0.965747 0.179499 -0.183976 0.0355796" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0455757 0.0167206 0.001" pos="0.16563 -0.568987 0.736291" quat="0.925689 0.104522 -0.0830494 -0.353947" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.108168 0.0422119 0.001" pos="0.136078 -0.561112 0.626207" quat="0.965641 0.14076 0.0912854 0.198471" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.115089 0.042914 0.001" pos="-0.296788 -0.739976 0.706918" quat="0.58374 0.0411263 0.156065 -0.795739" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0712822 0.0234212 0.001" pos="0.142678 -0.447869 0.736905" quat="0.701584 0.16572 -0.037685 0.692024" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.10023 0.0443529 0.001" pos="-0.39083 -0.671263 0.670228" quat="0.477445 0.208357 -0.20824 -0.82781" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0564885 0.0218562 0.001" pos="0.00272159 -0.732339 0.719563" quat="0.498446 0.0266372 -0.275227 -0.82164" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0447719 0.0174702 0.001" pos="0.136866 -0.374899 0.618149" quat="0.459158 -0.150667 -0.0287204 0.875014" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.077929 0.0318071 0.001" pos="0.0315892 -0.56296 0.735155" quat="0.970526 -0.0178696 -0.232756 0.0598735" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0525036 0.0210939 0.001" pos="0.0881735 -0.590508 0.694807" quat="0.584191 -0.176111 -0.0728637 -0.788921" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.111144 0.0412732 0.001" pos="0.17036 -0.690907 0.715491" quat="0.941475 -0.22224 -0.236186 0.0919243" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0731965 0.0313088 0.001" pos="0.0791265 -0.227866 0.451117" quat="0.822787 -0.0485051 0.246283 0.509915" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0403864 0.015 0.001" pos="0.104857 -0.477887 0.743691" quat="0.578082 0.175647 -0.0258692 0.79643" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.115885 0.038239 0.001" pos="0.193651 -0.642662 0.733996" quat="0.643793 -0.606051 0.28735 -0.368324" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0737617 0.0251654 0.001" pos="0.0918311 -0.598153 0.636279" quat="0.963601 -0.235599 -0.101522 0.0752273" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0907586 0.0299141 0.001" pos="0.15941 -0.631495 0.731861" quat="0.829986 -0.0666926 -0.0302143 -0.552958" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0866546 0.0300931 0.001" pos="0.169305 -0.741387 0.679652" quat="0.979925 -0.199345 0.000765536 -0.00277235" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.105158 0.0434764 0.001" pos="-0.145154 -0.571928 0.75043" quat="0.923567 0.0150267 -0.375466 0.0763116" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.116441 0.0427688 0.001" pos="0.185074 -0.266757 0.635122" quat="0.512236 -0.194292 -0.416045 0.72579" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0726982 0.0232654 0.001" pos="-0.139622 -0.554074 0.725255" quat="0.163116 0.0373656 -0.13539 0.976558" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.114394 0.0352163 0.001" pos="-0.00808523 -0.597086 0.811563" quat="0.708188 -0.35512 -0.267801 -0.548309" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0794021 0.0342537 0.001" pos="0.0162993 -0.677925 0.698693" quat="0.699731 -0.396527 0.0840941 -0.588278" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0851191 0.030252 0.001" pos="0.16702 -0.749339 0.670914" quat="0.994566 0.0841757 0.0401667 -0.046258" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.073812 0.0303249 0.001" pos="-0.141549 -0.551278 0.741929" quat="0.192858 0.0704812 -0.0120759 0.978618" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.106588 0.0332338 0.001" pos="0.0631497 -0.533863 0.782409" quat="0.872888 0.409534 -0.263377 0.0313371" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0866788 0.0297164 0.001" pos="-0.280808 -0.712194 0.707492" quat="0.597199 -0.0863711 0.30643 -0.736202" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0844832 0.0292487 0.001" pos="0.0761106 -0.582867 0.666442" quat="0.840359 0.0694836 -0.116 0.524893" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.108349 0.0452728 0.001" pos="0.277397 -0.355874 0.510932" quat="0.80503 -0.317972 0.306486 0.39609" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.105363 0.0386217 0.001" pos="-0.129213 -0.241385 0.59065" quat="0.904014 -0.166698 0.0367116 0.391948" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0813631 0.0350311 0.001" pos="0.092975 -0.752294 0.730266" quat="0.870486 -0.140837 -0.0104251 -0.471498" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.110929 0.0386707 0.001" pos="0.105865 -0.607592 0.702374" quat="0.968474 -0.150957 -0.180658 -0.0814451" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.118297 0.0490782 0.001" pos="-0.340636 -0.681525 0.742114" quat="0.629649 -0.119467 -0.264512 -0.720627" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0743676 0.0283712 0.001" pos="0.168207 -0.555607 0.69604" quat="0.828227 0.297734 -0.221659 0.419835" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0490442 0.015486 0.001" pos="-0.0397147 -0.6478 0.669283" quat="0.00422777 -0.313844 0.532101 -0.786354" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0670354 0.0264043 0.001" pos="-0.324784 -0.497116 0.695759" quat="0.578796 0.0556819 -0.260171 0.770847" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.117268 0.0371627 0.001" pos="0.255124 -0.512771 0.658602" quat="0.980301 -0.179856 -0.0418695 0.0700649" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0597151 0.0264106 0.001" pos="-0.0226647 -0.419753 0.744371" quat="0.781367 -0.140029 0.0651698 0.604657" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0682395 0.0303604 0.001" pos="0.0168468 -0.740292 0.740671" quat="0.0782919 -0.457358 -0.0661515 -0.883356" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.108992 0.0330336 0.001" pos="-0.12386 -0.536699 0.699264" quat="0.228776 0.0651248 0.0519324 0.969909" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.103158 0.0325981 0.001" pos="-0.145083 -0.632472 0.757904" quat="0.822267 0.475992 -0.31149 0.0168172" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0690613 0.0252158 0.001" pos="0.216567 -0.380573 0.529321" quat="0.701516 -0.370685 0.212326 0.570426" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.115157 0.0396347 0.001" pos="0.0320122 -0.260097 0.578881" quat="0.443443 0.0993699 0.204253 0.867043" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0762313 0.0238918 0.001" pos="-0.00938388 -0.711207 0.615876" quat="0.623478 -0.00185368 0.177332 -0.761462" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0912282 0.0349152 0.001" pos="-0.38765 -0.561617 0.599472" quat="-0.159734 -0.318742 -0.497985 0.790506" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0765527 0.0237331 0.001" pos="0.294433 -0.399608 0.688752" quat="0.86333 -0.234233 -0.395447 -0.208371" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0518492 0.0205892 0.001" pos="-0.0395933 -0.534485 0.669758" quat="0.482355 0.22909 0.248763 0.808064" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0425673 0.0181583 0.001" pos="-0.261129 -0.646907 0.6718" quat="0.442528 0.310629 -0.26285 -0.799118" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.100574 0.0411829 0.001" pos="-0.0468593 -0.378699 0.730412" quat="0.397839 -0.566733 -0.441142 0.570904" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0719786 0.0310682 0.001" pos="0.0108975 -0.59352 0.790901" quat="0.876586 -0.407575 -0.220314 -0.130157" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.104918 0.0330865 0.001" pos="0.00405017 -0.581258 0.762793" quat="0.548977 0.365184 -0.333739 0.673708" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.120846 0.0471346 0.001" pos="0.184928 -0.482595 0.762253" quat="0.614906 -0.421627 -0.274235 -0.607385" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0520797 0.023041 0.001" pos="-0.354022 -0.51808 0.726222" quat="0.390753 0.478454 0.188007 0.763575" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.118087 0.0413622 0.001" pos="-0.431433 -0.50448 0.618564" quat="0.31558 -0.223407 0.174399 0.905585" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.108102 0.0408154 0.001" pos="0.139374 -0.417497 0.724333" quat="0.757041 -0.190301 -0.292596 0.552324" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0653669 0.0219672 0.001" pos="0.0708316 -0.584119 0.776205" quat="0.173651 -0.369484 0.443261 -0.798027" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.105567 0.04422 0.001" pos="-0.290948 -0.280865 0.540564" quat="0.380319 -0.13005 0.484684 0.77687" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0533022 0.0219954 0.001" pos="0.206373 -0.490242 0.73153" quat="0.747626 -0.331559 -0.229185 -0.527824" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.054575 0.0228447 0.001" pos="0.272612 -0.351425 0.565296" quat="0.825891 -0.236897 0.343872 0.378861" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0922279 0.0305742 0.001" pos="0.00344848 -0.534624 0.706472" quat="0.630853 0.191863 -0.368727 0.655175" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.11604 0.0431015 0.001" pos="0.16804 -0.660822 0.742015" quat="0.991629 0.0797953 -0.0845349 0.056203" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0683704 0.0211754 0.001" pos="0.000724843 -0.684164 0.580777" quat="0.639424 0.306027 -0.0913105 -0.699391" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.119865 0.0421785 0.001" pos="-0.210277 -0.546869 0.842344" quat="0.816629 -0.0432904 -0.484987 0.30989" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0440649 0.015 0.001" pos="-0.104922 -0.56632 0.704656" quat="0.0369464 -0.0808018 0.221929 -0.971006" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.10083 0.0379105 0.001" pos="0.0406662 -0.717998 0.790002" quat="0.261892 0.561178 -0.181117 0.763995" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0539892 0.0207488 0.001" pos="0.0636571 -0.589564 0.655595" quat="0.950478 0.0255155 -0.207752 0.229737" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0422419 0.015 0.001" pos="0.096282 -0.758593 0.635403" quat="0.900931 -0.0949259 0.297025 -0.301808" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.050094 0.0216794 0.001" pos="0.153947 -0.438171 0.708817" quat="0.603048 -0.105645 -0.611672 -0.501028" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0505936 0.0206077 0.001" pos="-0.00519277 -0.600257 0.69764" quat="0.31713 0.511907 -0.078372 0.794505" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0483264 0.0161024 0.001" pos="0.281985 -0.397252 0.66221" quat="0.883376 -0.23531 -0.3445 -0.213533" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0951529 0.0309486 0.001" pos="0.273844 -0.373048 0.656756" quat="0.978168 -0.119932 -0.0467835 0.163143" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.111363 0.0354929 0.001" pos="-0.290455 -0.287886 0.661362" quat="0.369391 0.377437 -0.245954 0.812772" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0822639 0.0278714 0.001" pos="0.179507 -0.615978 0.706813" quat="0.65452 -0.556487 0.299818 -0.414772" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0954379 0.0389045 0.001" pos="0.0971975 -0.442485 0.724878" quat="0.346826 -0.226036 -0.529118 -0.740712" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0654624 0.0220084 0.001" pos="-0.19628 -0.373332 0.694156" quat="0.663582 -0.361422 -0.529434 -0.385659" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0526824 0.0171303 0.001" pos="0.154556 -0.434002 0.614859" quat="0.753528 0.350235 -0.41895 -0.366076" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0723308 0.0218565 0.001" pos="0.0645255 -0.479941 0.614106" quat="0.788662 -0.112685 -0.137194 -0.588636" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0402645 0.016284 0.001" pos="0.0620382 -0.651193 0.628486" quat="0.83366 0.495179 0.00735757 -0.244448" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.112677 0.0437361 0.001" pos="-0.14909 -0.518142 0.827934" quat="0.144227 -0.245474 -0.095339 -0.953861" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0759252 0.0333376 0.001" pos="-0.265197 -0.334375 0.556823" quat="0.271011 -0.266611 -0.0519508 0.923457" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0678674 0.0263422 0.001" pos="0.054348 -0.553129 0.708643" quat="0.848516 -0.434316 -0.263972 0.147337" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.110351 0.0404579 0.001" pos="-0.0900779 -0.499328 0.667642" quat="0.421685 0.0515683 -0.0229035 0.904985" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0810087 0.033037 0.001" pos="-0.159482 -0.576741 0.75235" quat="0.06626 0.0226845 -0.0867928 0.993762" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.120348 0.0411257 0.001" pos="-0.000653656 -0.5923 0.71593" quat="0.147966 -0.324595 0.298623 -0.885194" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.118035 0.0423448 0.001" pos="0.0815503 -0.456609 0.758529" quat="0.939218 -0.284515 -0.116898 0.152496" material="leaf"/>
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
    <body name="avocado" pos="0.0282336 -0.349107 0.561303" quat="0.997961 0.0623299 -0.0137655 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0189094 0.0189094 0.023599" pos="0 0 -0.00782206" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.012864 0.012864 0.0211345" pos="0 0 0.0102865" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.029421 -0.000576043 -0.00185917 0.0506463" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000576043 -0.00185917 0.0506463 -0.00230417 -0.00743666 0.0718715" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00230417 -0.00743666 0.0718715 -0.00518439 -0.0167325 0.0930968" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0376146 -0.0606326 0.525019" xyaxes="-0.999472 0.0325024 0 0.00405396 0.124662 0.992191" fovy="69.4"/>
  </worldbody>
</mujoco>
