<mujoco model="hard-v2-067">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.310625" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.310625 0.0414134 -0.587581 0.46648" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0414134 -0.587581 0.46648 0.0418473 -0.699022 0.510511" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.0418473 -0.699022 0.510511 0.0458312 -0.766242 0.578728" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.0418473 -0.699022 0.510511 0.0112279 -0.756505 0.566646" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.0418473 -0.699022 0.510511 0.0516065 -0.793289 0.512153" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0414134 -0.587581 0.46648 0.0657238 -0.622058 0.598752" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.0657238 -0.622058 0.598752 0.0722221 -0.678901 0.683646" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.0657238 -0.622058 0.598752 0.11362 -0.643419 0.664222" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.0657238 -0.622058 0.598752 0.0669711 -0.618974 0.682954" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.310625 0.131179 -0.509385 0.537565" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00848528" fromto="0.131179 -0.509385 0.537565 0.161169 -0.459364 0.729689" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.161169 -0.459364 0.729689 0.232395 -0.481412 0.845409" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.161169 -0.459364 0.729689 0.235698 -0.415476 0.832112" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.161169 -0.459364 0.729689 0.234381 -0.441926 0.841047" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="0.131179 -0.509385 0.537565 0.261215 -0.56471 0.678484" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="0.261215 -0.56471 0.678484 0.314288 -0.600942 0.799869" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.006" fromto="0.261215 -0.56471 0.678484 0.302691 -0.552112 0.831194" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.310625 0.0389981 -0.395387 0.531205" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="0.0389981 -0.395387 0.531205 0.124223 -0.321371 0.682" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.124223 -0.321371 0.682 0.190708 -0.326262 0.815782" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.124223 -0.321371 0.682 0.184682 -0.326893 0.81139" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.124223 -0.321371 0.682 0.185977 -0.314639 0.786817" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="0.0389981 -0.395387 0.531205 0.113714 -0.275025 0.645939" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.113714 -0.275025 0.645939 0.162276 -0.245642 0.717701" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.113714 -0.275025 0.645939 0.147846 -0.228958 0.662621" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.113714 -0.275025 0.645939 0.111117 -0.230767 0.692127" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="0.0389981 -0.395387 0.531205 0.100177 -0.271821 0.61066" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.100177 -0.271821 0.61066 0.114898 -0.232445 0.696839" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.100177 -0.271821 0.61066 0.0924525 -0.220642 0.654586" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.012" fromto="0.01 -0.5 0.310625 -0.031328 -0.485689 0.479313" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00848528" fromto="-0.031328 -0.485689 0.479313 -0.0492988 -0.489568 0.611208" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.0492988 -0.489568 0.611208 -0.0774683 -0.515984 0.696066" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.0492988 -0.489568 0.611208 -0.0495165 -0.511047 0.710333" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.0492988 -0.489568 0.611208 -0.106837 -0.508247 0.694428" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00848528" fromto="-0.031328 -0.485689 0.479313 -0.0242338 -0.408415 0.573635" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.006" fromto="-0.0242338 -0.408415 0.573635 0.00625359 -0.365286 0.648651" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.006" fromto="-0.0242338 -0.408415 0.573635 0.0123368 -0.371607 0.653895" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.012" fromto="0.01 -0.5 0.310625 -0.0688517 -0.581976 0.513068" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00848528" fromto="-0.0688517 -0.581976 0.513068 -0.139828 -0.704205 0.626669" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.006" fromto="-0.139828 -0.704205 0.626669 -0.189051 -0.808826 0.677259" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.006" fromto="-0.139828 -0.704205 0.626669 -0.212053 -0.741626 0.704008" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00848528" fromto="-0.0688517 -0.581976 0.513068 -0.0850404 -0.667838 0.667493" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="-0.0850404 -0.667838 0.667493 -0.151146 -0.687846 0.790233" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="-0.0850404 -0.667838 0.667493 -0.0549836 -0.688424 0.76929" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="-0.0850404 -0.667838 0.667493 -0.0917584 -0.7634 0.730902" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.003" fromto="0.161169 -0.459364 0.729689 0.0701353 -0.335137 0.726569" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.118996 0.0452877 0.001" pos="0.163437 -0.706166 0.677824" quat="0.872638 0.317247 -0.247687 -0.276601" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.088034 0.0384853 0.001" pos="-0.028583 -0.604678 0.715029" quat="0.487286 -0.706952 0.351909 -0.372734" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0896217 0.0332589 0.001" pos="0.0819199 -0.352433 0.817369" quat="0.143084 -0.359922 0.00844561 -0.921907" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.118266 0.043818 0.001" pos="0.256022 -0.310915 0.852341" quat="0.720972 -0.247777 -0.262118 0.591692" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0584684 0.0205021 0.001" pos="-0.0973188 -0.745212 0.747741" quat="0.535295 -0.042475 -0.143849 -0.831241" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0855639 0.0284882 0.001" pos="0.124039 -0.298896 0.88592" quat="0.223053 0.344631 -0.183315 0.893237" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.05968 0.0204311 0.001" pos="-0.0574812 -0.740049 0.781867" quat="0.845471 0.0561827 -0.530401 0.026403" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0740835 0.0304762 0.001" pos="0.212538 -0.307321 0.679552" quat="0.912921 0.308402 -0.0877861 -0.252501" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0873491 0.0325943 0.001" pos="0.255831 -0.67669 0.835041" quat="0.464494 -0.0369124 -0.317552 -0.825859" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0917096 0.0357185 0.001" pos="-0.110444 -0.592553 0.799946" quat="0.748967 0.0483617 -0.340065 0.566627" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0909997 0.0386936 0.001" pos="0.38745 -0.526169 0.766034" quat="0.988746 0.0119094 0.022358 0.147445" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.104019 0.0438665 0.001" pos="0.0513593 -0.459954 0.723448" quat="0.767061 -0.274865 -0.183927 -0.549762" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.111575 0.0403439 0.001" pos="0.195024 -0.702908 0.702739" quat="0.926049 0.357112 -0.105279 -0.061806" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.117205 0.05 0.001" pos="-0.127092 -0.805464 0.614277" quat="0.480227 0.347635 0.0434711 -0.804141" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.094052 0.037907 0.001" pos="0.320576 -0.502543 0.832554" quat="0.700762 0.296389 -0.106592 0.640097" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0821483 0.0266317 0.001" pos="-0.107144 -0.43792 0.721654" quat="0.429737 0.135643 -0.212874 0.866955" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0948446 0.0336048 0.001" pos="0.281699 -0.44772 0.840601" quat="0.640755 -0.113979 -0.300645 0.697176" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.07196 0.0293709 0.001" pos="-0.0419687 -0.751265 0.496055" quat="0.138348 0.244149 -0.236722 -0.930169" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.114984 0.05 0.001" pos="0.168982 -0.762803 0.661423" quat="0.913475 0.194328 0.0176219 -0.357057" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0925183 0.0315296 0.001" pos="0.0799722 -0.443797 0.696018" quat="0.900124 -0.0656243 -0.189425 -0.386766" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0488261 0.0187142 0.001" pos="0.233514 -0.427572 0.879669" quat="0.572019 0.426097 0.0514776 0.698989" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0521858 0.021932 0.001" pos="0.0741084 -0.635072 0.713168" quat="-0.12313 0.493314 0.281515 0.813775" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0424443 0.016761 0.001" pos="-0.230154 -0.77465 0.665635" quat="-0.00215936 -0.0430904 0.0706222 -0.99657" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0902046 0.0307465 0.001" pos="0.224155 -0.198643 0.652105" quat="0.921489 -0.149702 0.162169 0.319606" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.116342 0.0400011 0.001" pos="0.372144 -0.492238 0.834565" quat="0.858301 0.0652977 -0.172608 0.478813" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.073274 0.0295868 0.001" pos="-0.180829 -0.833577 0.596745" quat="0.586949 0.323206 0.214806 -0.710554" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.061238 0.0218893 0.001" pos="0.0205196 -0.220456 0.663285" quat="0.0648096 0.11797 0.0345219 0.990298" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.110003 0.0388317 0.001" pos="0.046419 -0.149229 0.631942" quat="0.509754 0.0834662 0.178649 0.837418" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0504771 0.0156874 0.001" pos="0.277405 -0.471941 0.80409" quat="0.972472 -0.00455612 0.107894 -0.206484" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0467833 0.0209634 0.001" pos="0.368345 -0.579611 0.785924" quat="0.855036 -0.497049 -0.0562854 0.136704" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.053749 0.0232771 0.001" pos="0.139018 -0.688606 0.695818" quat="0.988456 -0.0949121 -0.0851172 -0.0818668" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0453962 0.0175359 0.001" pos="0.320972 -0.607484 0.846924" quat="0.806223 -0.0367088 -0.135354 -0.574749" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0942012 0.0336208 0.001" pos="-0.00110372 -0.822584 0.719641" quat="0.893843 0.340376 -0.0543664 -0.286764" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.114539 0.0492794 0.001" pos="0.342494 -0.482656 0.791319" quat="0.980494 0.00469331 0.126648 -0.150235" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.068895 0.0275929 0.001" pos="-0.251214 -0.710327 0.632259" quat="0.0591636 -0.194444 -0.0616607 0.977184" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.095399 0.0418593 0.001" pos="0.107819 -0.398547 0.782868" quat="0.314381 -0.488986 0.233193 -0.779538" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0774494 0.0290606 0.001" pos="-0.0157142 -0.771968 0.76427" quat="0.841969 -0.0589167 0.0694609 -0.531782" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0417558 0.0173999 0.001" pos="-0.140943 -0.764284 0.752509" quat="0.00844902 -0.249547 0.247975 -0.936036" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0946835 0.0287812 0.001" pos="-0.138515 -0.433835 0.735504" quat="0.366387 0.295761 0.202452 0.858661" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0898467 0.0314879 0.001" pos="0.264953 -0.264865 0.794457" quat="0.942932 -0.116164 0.00223281 0.312058" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0519151 0.0205675 0.001" pos="0.31401 -0.528886 0.773032" quat="0.824043 0.0175584 -0.249391 0.508379" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0862997 0.0271414 0.001" pos="0.171176 -0.232506 0.830584" quat="0.618858 0.286706 0.0203408 0.731027" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0460103 0.0178254 0.001" pos="0.291914 -0.437994 0.821128" quat="0.985609 -0.00865849 0.165327 0.0341482" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.105201 0.0318095 0.001" pos="0.103893 -0.757825 0.651216" quat="0.702962 -0.135411 0.106906 -0.689985" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.117734 0.0439535 0.001" pos="-0.000356333 -0.45176 0.779987" quat="0.884799 0.00933269 -0.380042 0.269466" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0884744 0.0286678 0.001" pos="0.122459 -0.296904 0.887804" quat="0.369578 0.183378 -0.602801 0.682946" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0483837 0.0153475 0.001" pos="0.100946 -0.793329 0.485254" quat="0.953152 0.0322896 0.211795 -0.213547" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0950642 0.0395189 0.001" pos="0.116606 -0.322299 0.871923" quat="0.156696 -0.400386 -0.252347 -0.866867" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.109321 0.0390784 0.001" pos="-0.0912828 -0.352021 0.706351" quat="0.214306 0.287904 -0.238783 0.902312" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0436892 0.0187402 0.001" pos="0.219205 -0.418671 0.79702" quat="0.847465 0.00562384 -0.143959 0.510928" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0507796 0.0184097 0.001" pos="0.0241306 -0.796767 0.524716" quat="0.555883 0.193485 0.108809 -0.801073" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.082807 0.0287679 0.001" pos="-0.237538 -0.858473 0.608335" quat="0.309356 0.395512 0.03419 -0.864118" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0566688 0.0235804 0.001" pos="0.121495 -0.700348 0.624313" quat="0.710626 0.420582 -0.170558 -0.537617" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0733516 0.03014 0.001" pos="-0.150068 -0.876112 0.640165" quat="0.757173 0.364325 -0.00339799 -0.542167" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0982799 0.0318142 0.001" pos="-0.287475 -0.767963 0.629753" quat="0.14449 0.273926 -0.0584276 -0.949038" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0735877 0.0330522 0.001" pos="0.22562 -0.603672 0.814189" quat="0.352472 -0.192279 -0.252363 -0.880401" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0477787 0.0213244 0.001" pos="0.177238 -0.22749 0.702349" quat="0.929776 0.363346 -0.0265621 0.052826" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.107554 0.0379079 0.001" pos="0.211308 -0.31677 0.765069" quat="0.716292 0.202403 0.260965 0.6147" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0454529 0.0166461 0.001" pos="0.25233 -0.51941 0.800246" quat="0.907253 0.0126248 0.1225 -0.402152" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.116817 0.0435579 0.001" pos="-0.302659 -0.737771 0.615636" quat="0.13564 0.196354 0.417836 -0.876619" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0800076 0.024966 0.001" pos="0.0800767 -0.165528 0.635813" quat="0.551937 -0.16647 0.156664 0.801941" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0511188 0.0167706 0.001" pos="0.08558 -0.270202 0.742517" quat="0.409085 -0.333081 -0.16604 -0.833149" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0578243 0.0203177 0.001" pos="-0.261144 -0.807896 0.687513" quat="0.0200787 0.0679624 -0.194994 0.978241" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0908415 0.0332109 0.001" pos="-0.159605 -0.817471 0.677025" quat="0.400889 0.121444 0.278174 -0.864383" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0877063 0.0285524 0.001" pos="0.0232229 -0.83546 0.424992" quat="0.375753 0.472171 0.142256 -0.784619" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.112758 0.0341592 0.001" pos="-0.00938703 -0.855637 0.418924" quat="0.326874 0.393106 0.0880397 -0.854909" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0853739 0.0295025 0.001" pos="0.0301665 -0.707898 0.711464" quat="0.562383 0.0196895 -0.279772 -0.777859" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.109305 0.0339938 0.001" pos="-0.00269499 -0.533949 0.741015" quat="0.841238 0.272347 -0.466403 -0.0247844" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0911692 0.0306129 0.001" pos="-0.180926 -0.523691 0.68118" quat="0.0419068 0.0461411 -0.0624915 -0.996097" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0643401 0.0286465 0.001" pos="0.104989 -0.735858 0.643984" quat="0.844409 0.0345077 0.155649 -0.511426" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.111098 0.0465973 0.001" pos="-0.176304 -0.532204 0.615992" quat="0.108898 0.116623 -0.35634 -0.920631" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0552098 0.0241508 0.001" pos="0.189602 -0.510571 0.891565" quat="0.278253 -0.356934 -0.10065 -0.886026" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0752466 0.0256221 0.001" pos="-0.00907941 -0.413934 0.7231" quat="0.45007 -0.460962 -0.147937 -0.750377" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0915276 0.0295968 0.001" pos="0.179515 -0.384884 0.912349" quat="0.364066 0.331567 -0.136373 0.859606" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0980742 0.0330254 0.001" pos="0.22147 -0.638215 0.80407" quat="0.478894 -0.100372 -0.338937 -0.803559" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.120566 0.0375306 0.001" pos="0.0929814 -0.253717 0.858176" quat="0.380786 0.278742 -0.226152 0.85215" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0902719 0.0343229 0.001" pos="0.0129786 -0.835408 0.427111" quat="0.50436 0.256352 0.447718 -0.692426" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0599347 0.0233621 0.001" pos="0.034697 -0.735817 0.658115" quat="0.497493 0.0834816 0.0705656 -0.860553" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0886074 0.0305051 0.001" pos="0.268411 -0.299168 0.762032" quat="0.837087 0.524907 0.140197 0.0640506" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0717956 0.0232558 0.001" pos="0.343835 -0.625115 0.824897" quat="0.87238 0.101782 -0.156261 -0.451859" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0721919 0.0302881 0.001" pos="-0.180445 -0.874697 0.621165" quat="0.657811 0.339103 0.148263 -0.655982" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.078009 0.0243574 0.001" pos="0.268314 -0.566748 0.836558" quat="0.808831 0.197199 -0.0749961 -0.54889" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0689578 0.026043 0.001" pos="-0.115675 -0.561861 0.719817" quat="0.321004 -0.0543864 -0.0157707 -0.945383" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0906587 0.0334398 0.001" pos="0.226196 -0.219929 0.777638" quat="0.844441 -0.0532147 -0.0335188 0.531943" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0445945 0.015 0.001" pos="0.313716 -0.494844 0.831807" quat="0.776684 -0.0614856 -0.124059 0.614484" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0701849 0.029647 0.001" pos="-0.0153197 -0.615386 0.701746" quat="-0.00953914 0.131011 0.235938 0.962849" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.106791 0.0348024 0.001" pos="-0.157617 -0.471093 0.746323" quat="0.07819 0.223721 0.407994 0.881689" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0407915 0.0163093 0.001" pos="0.344275 -0.545035 0.780918" quat="0.976323 0.191065 0.0385001 0.0938347" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0563981 0.022169 0.001" pos="0.0478465 -0.237456 0.708443" quat="0.0534061 0.228811 -0.0897485 0.967853" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0977318 0.0390838 0.001" pos="0.0462637 -0.466447 0.689252" quat="0.755469 -0.362874 -0.100949 -0.536096" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0612616 0.0269254 0.001" pos="-0.255046 -0.787871 0.680746" quat="0.0110327 0.0847092 -0.0136856 0.996251" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0403112 0.015 0.001" pos="0.101114 -0.660106 0.69295" quat="0.894687 -0.0937442 -0.102194 -0.424622" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0669376 0.0214337 0.001" pos="0.162669 -0.490021 0.84709" quat="0.393339 -0.371836 -0.217584 -0.812207" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.113353 0.0353096 0.001" pos="-0.185149 -0.412239 0.684707" quat="0.360531 -0.156738 -0.41392 0.821049" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0570059 0.0198628 0.001" pos="-0.000628727 -0.551934 0.662527" quat="0.894259 -0.197349 0.0395594 -0.399736" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0895091 0.0274381 0.001" pos="0.213713 -0.212816 0.586963" quat="0.893839 0.201664 0.399089 0.0333363" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.060624 0.0262868 0.001" pos="-0.124227 -0.711181 0.775473" quat="0.264514 -0.167224 -0.298266 -0.901724" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.113059 0.0375841 0.001" pos="-0.235387 -0.863105 0.577033" quat="0.160997 0.513509 -0.286136 -0.792789" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0674519 0.0248101 0.001" pos="0.157711 -0.45162 0.862962" quat="0.183511 0.441162 -0.081456 0.87468" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.043034 0.0164156 0.001" pos="0.254768 -0.563215 0.861985" quat="0.0671628 -0.287413 0.111072 -0.948971" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0569546 0.0252527 0.001" pos="0.0676835 -0.551124 0.627393" quat="0.709693 0.0922724 -0.0530766 0.696422" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0706722 0.0252533 0.001" pos="0.25442 -0.270326 0.807874" quat="0.708628 0.612636 0.255734 0.239004" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.066342 0.0269832 0.001" pos="0.104687 -0.591389 0.72582" quat="0.628293 0.22892 -0.372712 0.643373" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0768573 0.0253371 0.001" pos="0.00584931 -0.683084 0.697195" quat="0.406988 0.0509422 -0.445066 -0.796042" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.085441 0.0312601 0.001" pos="-0.083287 -0.735078 0.574643" quat="0.101956 0.0181764 -0.584622 0.804669" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0811143 0.0250073 0.001" pos="0.11522 -0.309588 0.747271" quat="0.717443 0.0195042 -0.488756 -0.495996" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.123839 0.0391064 0.001" pos="-0.173812 -0.827619 0.649248" quat="0.329061 0.29958 -0.101953 -0.889706" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0502085 0.01645 0.001" pos="-0.101686 -0.575804 0.686732" quat="0.47686 0.294798 -0.321636 -0.763052" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.110396 0.0357382 0.001" pos="0.175632 -0.121822 0.703055" quat="0.72307 0.174433 0.231984 0.626838" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0710043 0.0281328 0.001" pos="-0.286621 -0.711947 0.677588" quat="0.207989 -0.0449987 0.44064 0.872096" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.053361 0.0182401 0.001" pos="0.189473 -0.429257 0.887384" quat="0.13825 0.432755 -0.0508196 0.889397" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.104961 0.0325824 0.001" pos="0.0195821 -0.420157 0.728964" quat="0.878325 0.127494 -0.179681 0.424271" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.122772 0.05 0.001" pos="0.315437 -0.684788 0.830018" quat="0.763944 0.0672544 -0.248323 -0.591779" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.104082 0.045457 0.001" pos="-0.127951 -0.756041 0.844112" quat="-0.175004 0.563389 0.289039 0.753938" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0956846 0.0341381 0.001" pos="0.279964 -0.388201 0.797294" quat="0.921444 0.241282 0.00199818 -0.304499" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0951649 0.0323486 0.001" pos="0.17731 -0.421503 0.759633" quat="0.780847 -0.0499333 -0.132511 -0.608461" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.107709 0.0392469 0.001" pos="0.332354 -0.432915 0.774507" quat="0.806004 0.565075 0.168391 -0.0518876" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0547558 0.0232204 0.001" pos="0.228894 -0.247502 0.697099" quat="0.963956 -0.219767 0.148627 0.0200501" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.04204 0.0166291 0.001" pos="-0.22513 -0.795485 0.690526" quat="0.590234 0.192332 -0.0546203 -0.782079" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.077685 0.0349144 0.001" pos="0.0982156 -0.828799 0.440339" quat="0.799203 -0.335727 0.497616 -0.0306572" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0952174 0.0348321 0.001" pos="0.0704507 -0.738012 0.676608" quat="0.608083 -0.0545168 -0.177349 -0.771887" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0447384 0.015 0.001" pos="-0.120106 -0.55634 0.685015" quat="0.348522 0.14719 -0.122145 -0.917577" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.101393 0.034926 0.001" pos="0.0196653 -0.84633 0.413594" quat="0.370163 0.475149 0.133573 -0.787001" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0840288 0.0270226 0.001" pos="0.123296 -0.758793 0.65579" quat="0.790765 0.364443 -0.0517376 -0.489076" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0864299 0.0335838 0.001" pos="0.2608 -0.347777 0.747481" quat="0.988476 -0.025601 0.0996433 -0.111043" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0599588 0.025366 0.001" pos="0.192074 -0.524326 0.891793" quat="0.349711 -0.329775 -0.0597451 -0.874861" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0824971 0.034732 0.001" pos="0.258774 -0.676185 0.782142" quat="0.550609 0.0222253 -0.234263 -0.80091" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0432318 0.015 0.001" pos="-0.20875 -0.7681 0.643879" quat="0.469645 0.158555 0.167119 -0.85227" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0950302 0.0380095 0.001" pos="0.286942 -0.658464 0.825076" quat="0.467221 -0.516392 0.322621 -0.641062" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0578923 0.0183347 0.001" pos="-0.0546029 -0.756193 0.748115" quat="0.740169 -0.0457009 0.021086 -0.670535" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.064364 0.0253536 0.001" pos="0.243258 -0.342718 0.752996" quat="0.947116 -0.279551 0.135302 -0.0807232" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.115214 0.036713 0.001" pos="0.417969 -0.528969 0.793398" quat="0.962839 0.00957294 -0.040509 0.266849" material="leaf"/>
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
    <body name="avocado" pos="0.0190704 -0.340695 0.608051" quat="0.986731 -0.0764748 0.143228 0">
      <geom name="avocado_body" type="ellipsoid" size="0.018901 0.018901 0.0256885" pos="0 0 -0.00598902" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0143118 0.0143118 0.0238015" pos="0 0 0.00787597" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0296775 0.00170538 -0.00150127 0.0622987" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00170538 -0.00150127 0.0622987 0.00682152 -0.00600509 0.09492" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00682152 -0.00600509 0.09492 0.0153484 -0.0135115 0.127541" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0303257 -0.0421559 0.581723" xyaxes="-0.999729 0.0232991 0 0.0034152 0.146541 0.989199" fovy="69.4"/>
  </worldbody>
</mujoco>
