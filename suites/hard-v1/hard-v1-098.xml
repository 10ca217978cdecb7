<mujoco model="hard-v1-098">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.263204" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.263204 -0.0660623 -0.473855 0.426425" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0660623 -0.473855 0.426425 -0.158242 -0.490181 0.51341" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.158242 -0.490181 0.51341 -0.19635 -0.511684 0.582215" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.158242 -0.490181 0.51341 -0.227291 -0.458932 0.542196" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.0660623 -0.473855 0.426425 -0.0674131 -0.429755 0.528442" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="-0.0674131 -0.429755 0.528442 -0.0611527 -0.37375 0.569458" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.0674131 -0.429755 0.528442 -0.107243 -0.41291 0.580167" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.263204 -0.0430741 -0.58291 0.423671" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0430741 -0.58291 0.423671 -0.0936869 -0.58246 0.531225" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.0936869 -0.58246 0.531225 -0.153492 -0.585468 0.570347" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.0936869 -0.58246 0.531225 -0.155495 -0.585496 0.569926" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.0936869 -0.58246 0.531225 -0.152431 -0.599084 0.569999" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.0430741 -0.58291 0.423671 -0.0399595 -0.59353 0.550598" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.0399595 -0.59353 0.550598 -0.0134878 -0.614392 0.621591" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.0399595 -0.59353 0.550598 -0.0846694 -0.592696 0.617188" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="-0.0430741 -0.58291 0.423671 -0.14631 -0.640675 0.47015" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.14631 -0.640675 0.47015 -0.222393 -0.659012 0.531657" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.14631 -0.640675 0.47015 -0.21407 -0.690802 0.477368" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.14631 -0.640675 0.47015 -0.19719 -0.706988 0.496915" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.263204 0.04349 -0.592978 0.466951" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="0.04349 -0.592978 0.466951 0.0527865 -0.614848 0.611021" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.006" fromto="0.0527865 -0.614848 0.611021 0.0648844 -0.673335 0.684417" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="0.0527865 -0.614848 0.611021 0.0371355 -0.646169 0.691762" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00848528" fromto="0.04349 -0.592978 0.466951 0.141974 -0.709422 0.557455" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.141974 -0.709422 0.557455 0.202116 -0.737329 0.661143" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.141974 -0.709422 0.557455 0.180485 -0.831707 0.600623" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.141974 -0.709422 0.557455 0.157539 -0.797853 0.651606" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.012" fromto="0.01 -0.5 0.263204 0.146989 -0.457315 0.49889" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00848528" fromto="0.146989 -0.457315 0.49889 0.19697 -0.356714 0.652796" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.006" fromto="0.19697 -0.356714 0.652796 0.24739 -0.339615 0.776465" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.006" fromto="0.19697 -0.356714 0.652796 0.21419 -0.317833 0.767473" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00848528" fromto="0.146989 -0.457315 0.49889 0.283668 -0.380891 0.593213" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.283668 -0.380891 0.593213 0.386208 -0.337061 0.623946" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.283668 -0.380891 0.593213 0.382676 -0.318863 0.605274" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.283668 -0.380891 0.593213 0.336044 -0.313558 0.665497" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.012" fromto="0.01 -0.5 0.263204 0.0404928 -0.412003 0.507199" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="0.0404928 -0.412003 0.507199 0.0919531 -0.26006 0.617848" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="0.0919531 -0.26006 0.617848 0.0997827 -0.246408 0.624097" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="0.0919531 -0.26006 0.617848 0.0897597 -0.247145 0.632027" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="0.0919531 -0.26006 0.617848 0.0891752 -0.246656 0.629923" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.0069282" fromto="0.0404928 -0.412003 0.507199 -0.0094029 -0.384367 0.67156" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="-0.0094029 -0.384367 0.67156 -0.0315732 -0.315496 0.757137" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="-0.0094029 -0.384367 0.67156 -0.0778473 -0.315029 0.770458" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.0069282" fromto="0.0404928 -0.412003 0.507199 -0.00242934 -0.355517 0.672317" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="-0.00242934 -0.355517 0.672317 -0.0784796 -0.294488 0.763656" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="-0.00242934 -0.355517 0.672317 -0.0230645 -0.283853 0.750249" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.003" fromto="-0.00618184 -0.342485 0.686489 -0.0041106 -0.339478 0.684272" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.119134 0.0447348 0.001" pos="-0.0922442 -0.551452 0.643185" quat="0.898972 -0.156621 -0.319565 -0.255338" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0697528 0.0278168 0.001" pos="0.145733 -0.857243 0.665168" quat="0.479205 -0.298525 -0.400731 -0.721568" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.120342 0.0417803 0.001" pos="-0.21005 -0.328372 0.744734" quat="0.107369 0.00824089 0.844898 -0.523976" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.104592 0.0444187 0.001" pos="0.259617 -0.234504 0.705156" quat="0.442102 -0.0124175 -0.4442 0.779152" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.114849 0.0380608 0.001" pos="-0.162 -0.383524 0.765641" quat="0.21694 -0.225431 0.409543 -0.856967" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.104816 0.0360846 0.001" pos="-0.105995 -0.706555 0.647798" quat="0.629574 -0.121 -0.0557888 -0.76543" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.064337 0.0201909 0.001" pos="-0.0801887 -0.297106 0.683675" quat="0.237311 -0.0172208 0.376101 0.895508" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.115396 0.0429415 0.001" pos="-0.319311 -0.475268 0.453503" quat="0.105816 0.347353 0.121044 -0.923849" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0940225 0.0367421 0.001" pos="0.271434 -0.282668 0.74367" quat="-0.120624 0.45321 0.543935 0.695834" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.114862 0.0390364 0.001" pos="0.135011 -0.421127 0.76339" quat="0.447443 -0.131187 -0.495422 -0.732899" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0699607 0.0298593 0.001" pos="0.40205 -0.37089 0.684237" quat="0.86356 0.132714 -0.48105 -0.0724041" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.095998 0.0330392 0.001" pos="0.0700475 -0.230136 0.763471" quat="0.954028 -0.0363623 -0.104481 0.278554" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0949788 0.0395015 0.001" pos="-0.00521365 -0.52266 0.681036" quat="0.733897 -0.0291549 -0.39683 0.550519" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0919896 0.0312615 0.001" pos="0.000499116 -0.31449 0.51101" quat="0.720526 -0.524231 -0.00438112 0.453877" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0982693 0.0385521 0.001" pos="0.126744 -0.602069 0.731271" quat="0.89208 0.024773 -0.384094 0.236754" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0831115 0.0313097 0.001" pos="-0.230517 -0.367854 0.517202" quat="0.659138 -0.0693808 0.0869529 0.743749" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.111396 0.0458351 0.001" pos="-0.0901904 -0.357106 0.872131" quat="0.594315 -0.311858 -0.40152 -0.623151" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.108378 0.0399062 0.001" pos="0.0395288 -0.266665 0.654781" quat="0.836926 -0.101542 0.0740734 0.532688" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0726024 0.0218304 0.001" pos="0.0711908 -0.610211 0.606934" quat="0.821601 -0.568169 0.0297295 0.0356635" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0698697 0.0292382 0.001" pos="0.114426 -0.649648 0.719928" quat="0.966577 -0.0967032 -0.227423 -0.0682326" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0938402 0.0361628 0.001" pos="-0.175743 -0.494472 0.623174" quat="0.620419 0.0311036 -0.369044 0.691317" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0404096 0.017774 0.001" pos="-0.182684 -0.477063 0.623262" quat="0.771383 0.168193 -0.374078 0.486566" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0996761 0.0417351 0.001" pos="0.355709 -0.347971 0.748515" quat="0.963191 0.258673 0.0573893 -0.0453633" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0723243 0.0281633 0.001" pos="-0.153828 -0.520261 0.616899" quat="0.611024 0.208468 -0.294853 0.704452" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.108196 0.034249 0.001" pos="0.0523688 -0.716252 0.600034" quat="0.843951 0.234584 -0.0301584 -0.481464" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0479216 0.0158671 0.001" pos="-0.221988 -0.717452 0.423713" quat="0.561398 0.275195 0.432134 -0.649893" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0500892 0.0186839 0.001" pos="-0.075128 -0.532502 0.628619" quat="0.657213 0.273357 0.00749205 0.702347" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.080092 0.0241092 0.001" pos="0.399879 -0.264226 0.615157" quat="0.909235 -0.094541 0.258651 0.312175" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.106804 0.0381075 0.001" pos="-0.162292 -0.313242 0.687954" quat="0.162116 -0.159025 0.261748 0.938039" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0796023 0.0273484 0.001" pos="-0.165203 -0.635984 0.592898" quat="0.204487 0.180387 -0.201994 -0.940662" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0799874 0.0247269 0.001" pos="-0.0452161 -0.239702 0.706333" quat="0.642512 0.0184066 0.345534 0.6837" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.111446 0.0468815 0.001" pos="0.364863 -0.253711 0.545001" quat="0.759226 -0.202105 0.173474 0.593831" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0981262 0.0358634 0.001" pos="0.319376 -0.386195 0.734124" quat="0.661499 -0.329993 -0.467286 -0.48494" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0402524 0.015 0.001" pos="-0.237896 -0.698255 0.500264" quat="0.478491 -0.106584 0.543733 -0.681206" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0923591 0.0349457 0.001" pos="0.123505 -0.801198 0.675839" quat="0.341218 -0.349392 0.150908 -0.85949" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0661606 0.0209066 0.001" pos="-0.223973 -0.39384 0.50396" quat="0.630879 0.077941 0.379541 0.67221" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0971748 0.0415057 0.001" pos="0.282975 -0.662682 0.661256" quat="0.93563 -0.063603 -0.0588689 0.342177" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0812091 0.034549 0.001" pos="-0.27859 -0.724656 0.489362" quat="0.435406 0.135518 0.237913 -0.857586" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0901056 0.0367791 0.001" pos="-0.14195 -0.362794 0.693697" quat="-0.000835473 0.10971 -0.388141 -0.915046" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0946801 0.031357 0.001" pos="-0.13199 -0.243168 0.711526" quat="0.347614 -0.334293 -0.14378 0.864141" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.118275 0.0452009 0.001" pos="-0.140105 -0.263961 0.70972" quat="0.191679 -0.203047 -0.327376 0.902694" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0600822 0.0229059 0.001" pos="0.409585 -0.328693 0.665294" quat="0.949359 -0.297408 0.0315834 -0.0962703" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0700985 0.024484 0.001" pos="-0.0726329 -0.347061 0.618781" quat="0.592076 0.582376 0.121596 0.543598" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0603932 0.0269184 0.001" pos="0.0335965 -0.290483 0.735388" quat="0.936481 -0.0789449 -0.0759089 0.333179" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0975676 0.0319621 0.001" pos="-0.308358 -0.49854 0.480017" quat="0.132361 0.296228 -0.121839 -0.938022" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0952955 0.0375665 0.001" pos="0.300655 -0.259327 0.742517" quat="0.93755 0.158485 0.0847078 0.297837" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.108754 0.0457932 0.001" pos="-0.175625 -0.766057 0.509455" quat="0.662453 -0.134322 0.00163799 -0.736961" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0541196 0.0182552 0.001" pos="0.253482 -0.271591 0.78096" quat="0.693499 -0.266043 -0.302992 0.597056" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0950763 0.0427194 0.001" pos="0.446734 -0.38501 0.696855" quat="0.896332 0.0201238 -0.38409 -0.220587" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.107122 0.0351298 0.001" pos="0.205142 -0.230872 0.800584" quat="0.527039 0.264312 0.117481 0.799104" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0452274 0.0202294 0.001" pos="0.194498 -0.758408 0.668188" quat="0.911601 0.0958051 -0.352613 0.188334" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.114459 0.05 0.001" pos="0.40878 -0.235581 0.553102" quat="0.789141 -0.00723305 0.328441 0.51897" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0510434 0.016263 0.001" pos="0.39351 -0.351306 0.553779" quat="0.91316 -0.0617404 0.397337 -0.0667114" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.105759 0.0458537 0.001" pos="-0.204693 -0.57283 0.596327" quat="0.652674 0.118763 -0.469174 0.582913" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.05604 0.0240513 0.001" pos="-0.0376356 -0.233929 0.705637" quat="0.597577 -0.140051 0.216472 0.759228" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0726705 0.0263649 0.001" pos="-0.0546376 -0.55764 0.668312" quat="0.404892 0.359198 -0.100597 0.834817" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0779115 0.0246312 0.001" pos="0.121272 -0.664489 0.721249" quat="0.945077 0.228459 -0.224291 -0.0658049" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.114871 0.0496124 0.001" pos="-0.283676 -0.419281 0.602658" quat="0.277584 0.282092 0.471012 0.788365" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.110068 0.0389348 0.001" pos="0.449032 -0.397909 0.700953" quat="0.864765 -0.250567 -0.280099 -0.333081" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0619127 0.0272951 0.001" pos="-0.111135 -0.485669 0.586147" quat="0.574165 -0.0136328 -0.378082 -0.726087" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.122181 0.05 0.001" pos="-0.17397 -0.77797 0.39819" quat="0.712108 0.0589381 0.334105 -0.614656" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.118696 0.038686 0.001" pos="-0.145255 -0.244921 0.685805" quat="0.440863 0.0373364 0.603367 0.663472" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0644827 0.0281444 0.001" pos="-0.228849 -0.71236 0.406533" quat="0.530007 0.251853 0.542476 -0.601151" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.119201 0.0468076 0.001" pos="0.398369 -0.2618 0.492374" quat="0.720183 -0.324548 0.344337 0.507384" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0976383 0.0318759 0.001" pos="0.110317 -0.87377 0.53621" quat="0.368135 0.332488 -0.167944 -0.851894" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.112101 0.0395804 0.001" pos="0.073458 -0.753115 0.640031" quat="0.780575 0.02591 0.0224222 -0.624123" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0881715 0.0299884 0.001" pos="-0.158137 -0.371711 0.788978" quat="0.290582 0.0274636 -0.512957 -0.807269" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.120445 0.0368198 0.001" pos="-0.21993 -0.492082 0.61837" quat="0.432718 0.252147 0.0890289 0.860959" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0916018 0.0323684 0.001" pos="-0.164995 -0.335597 0.721711" quat="0.0557609 0.106133 0.318761 -0.940222" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0697385 0.0304818 0.001" pos="-0.210218 -0.646331 0.614552" quat="0.755586 0.0305026 -0.642298 0.124951" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.116753 0.0421684 0.001" pos="0.036621 -0.137634 0.592108" quat="0.515006 -0.0650212 0.114597 0.847" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.102851 0.0459029 0.001" pos="0.0179163 -0.212128 0.729667" quat="0.831989 -0.133266 0.0542599 0.535808" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.124188 0.0474227 0.001" pos="0.168761 -0.208417 0.687769" quat="0.608569 -0.0831379 -0.0795292 0.785116" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.086611 0.0323919 0.001" pos="-0.121867 -0.286451 0.768072" quat="-0.0347843 -0.0953583 0.346298 -0.932617" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0477838 0.0178145 0.001" pos="-0.0712964 -0.268168 0.717693" quat="0.260385 -0.121403 0.0664908 0.955531" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0915634 0.0355605 0.001" pos="-0.0643734 -0.217604 0.683588" quat="0.382273 -0.370865 -0.201599 0.822" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.053341 0.020373 0.001" pos="0.177032 -0.779275 0.640333" quat="0.795029 -0.0233537 -0.583176 -0.165194" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.074873 0.029346 0.001" pos="0.0467178 -0.281159 0.767562" quat="0.958341 -0.0103616 -0.131883 0.253144" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.100237 0.0356759 0.001" pos="0.449733 -0.323028 0.649225" quat="0.913215 -0.399149 0.0814211 -0.00940525" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0827906 0.0282457 0.001" pos="0.125944 -0.673082 0.709078" quat="0.780013 -0.574132 -0.0385279 -0.245904" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0602057 0.0246089 0.001" pos="-0.264723 -0.676413 0.476051" quat="0.231489 0.246639 0.274107 -0.900249" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.074466 0.0320348 0.001" pos="-0.163941 -0.311575 0.743444" quat="0.0535283 0.139697 -0.3259 -0.933493" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.11187 0.0427957 0.001" pos="-0.235933 -0.521666 0.503271" quat="0.228088 -0.29754 -0.136304 0.916988" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0908575 0.0362138 0.001" pos="-0.0370327 -0.20106 0.771389" quat="0.761541 -0.290967 -0.288883 0.501937" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.104162 0.040938 0.001" pos="0.355111 -0.215294 0.604765" quat="0.696569 0.0563453 0.0426278 0.714003" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.118027 0.0462168 0.001" pos="0.260434 -0.867257 0.610258" quat="0.942355 -0.0507665 0.155818 -0.291736" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0563906 0.0195739 0.001" pos="-0.221522 -0.74377 0.440776" quat="0.417926 0.393599 0.190923 -0.79622" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0765666 0.0239561 0.001" pos="0.0667111 -0.594184 0.58871" quat="0.997484 0.00511006 0.0268871 0.065394" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0490515 0.0199576 0.001" pos="0.419261 -0.347357 0.573829" quat="0.912945 0.0386877 0.400346 -0.0689799" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.123027 0.05 0.001" pos="0.410144 -0.236642 0.703918" quat="0.769957 -0.200532 -0.540595 0.273332" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.111844 0.0427799 0.001" pos="0.195797 -0.910035 0.502036" quat="0.743469 0.0872466 0.467535 -0.470163" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.116883 0.0422133 0.001" pos="0.0732328 -0.765109 0.660945" quat="0.783679 0.0773552 -0.021769 -0.615947" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0444757 0.0171943 0.001" pos="0.0589588 -0.713034 0.642447" quat="0.603014 0.33571 -0.0783922 -0.719394" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0622005 0.0206651 0.001" pos="-0.0265942 -0.24369 0.743817" quat="0.804761 0.135168 0.00283623 0.577998" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.08742 0.0379042 0.001" pos="0.0613845 -0.229048 0.76908" quat="0.945342 -0.136372 -0.135262 0.263507" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.105639 0.0459766 0.001" pos="0.0761086 -0.278736 0.770521" quat="0.958548 0.0673078 -0.133256 0.242689" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0537221 0.0191776 0.001" pos="0.122326 -0.708739 0.671387" quat="0.941453 -0.177737 0.147106 -0.245837" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0536603 0.0219638 0.001" pos="0.166664 -0.277399 0.732063" quat="0.440844 0.070513 0.0418687 0.89383" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0706393 0.0261253 0.001" pos="0.197637 -0.85347 0.681656" quat="0.629274 -0.451832 -0.400409 -0.489423" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.102199 0.0413567 0.001" pos="-0.0591071 -0.20461 0.743953" quat="0.724345 0.196597 0.284789 0.596296" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0499408 0.0155567 0.001" pos="-0.0887564 -0.334222 0.735095" quat="0.0188658 0.0542152 0.236742 0.969875" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0592237 0.0234253 0.001" pos="0.207832 -0.283639 0.800229" quat="0.473624 0.163811 -0.133613 0.854982" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0844828 0.036493 0.001" pos="0.103899 -0.720595 0.605827" quat="0.854429 0.000562067 0.22084 -0.470299" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.122734 0.05 0.001" pos="-0.313329 -0.626573 0.510327" quat="0.202083 0.0695359 -0.324578 0.921399" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.11646 0.0476205 0.001" pos="-0.0560051 -0.179409 0.681576" quat="0.598828 -0.0966579 0.272916 0.746712" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0902262 0.0375639 0.001" pos="-0.284584 -0.683868 0.457411" quat="-0.0355427 -0.158991 -0.414156 0.895507" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0561671 0.0245677 0.001" pos="-0.13439 -0.638241 0.62011" quat="0.527973 -0.525318 -0.100519 -0.659683" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0990332 0.034287 0.001" pos="-0.120202 -0.384079 0.849591" quat="0.536266 -0.149235 -0.467942 -0.686424" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0594951 0.0184929 0.001" pos="-0.139395 -0.553012 0.590866" quat="0.233818 -0.200121 -0.267726 0.913019" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0846949 0.0352262 0.001" pos="0.00293721 -0.337346 0.819321" quat="0.773537 -0.0357907 -0.587135 -0.235864" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0915744 0.035745 0.001" pos="0.30073 -0.699282 0.647514" quat="0.960381 -0.200804 0.0265568 0.191419" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0749652 0.0325406 0.001" pos="0.294822 -0.320096 0.73825" quat="0.0188752 0.559953 0.0059122 0.828288" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.12322 0.05 0.001" pos="-0.00117263 -0.212963 0.83797" quat="0.869157 -0.0635117 -0.36141 0.331534" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0511595 0.0227365 0.001" pos="-0.139807 -0.307339 0.748573" quat="0.0937477 -0.151501 0.211112 0.961088" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.108694 0.0338736 0.001" pos="-0.216547 -0.674103 0.519069" quat="0.424934 0.153107 0.105284 -0.885948" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0474338 0.0174886 0.001" pos="0.152383 -0.869994 0.564132" quat="0.474667 0.261208 0.113451 -0.832821" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.119272 0.05 0.001" pos="0.372688 -0.369124 0.78211" quat="0.777052 -0.180678 -0.471429 -0.3759" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0416109 0.0159339 0.001" pos="0.173657 -0.353474 0.776767" quat="0.253109 -0.329986 0.0454687 -0.908283" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0647882 0.0206483 0.001" pos="-0.0853826 -0.348226 0.805069" quat="0.281571 -0.285065 -0.190316 -0.896234" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.080348 0.0337125 0.001" pos="0.0534304 -0.202695 0.686176" quat="0.508799 0.175764 -0.443855 0.716396" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.109543 0.0380611 0.001" pos="-0.291171 -0.40629 0.449367" quat="0.412526 -0.267696 0.399709 0.773559" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0786763 0.024944 0.001" pos="-0.211336 -0.731283 0.584839" quat="0.435225 -0.477347 -0.334332 -0.686252" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0476299 0.015 0.001" pos="0.236924 -0.282814 0.745746" quat="0.725763 -0.113112 -0.180033 0.654265" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0669136 0.0257263 0.001" pos="0.320243 -0.260125 0.609379" quat="0.706158 -0.0843955 0.20491 0.672481" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0602748 0.0194069 0.001" pos="0.188058 -0.316319 0.812155" quat="0.236414 0.269578 -0.197606 0.912353" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0896814 0.0295162 0.001" pos="-0.0283505 -0.698135 0.725042" quat="0.0886263 -0.216376 0.154246 -0.959966" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0450572 0.015 0.001" pos="0.301548 -0.292014 0.709686" quat="0.332393 0.319868 -0.305049 0.833153" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0442116 0.0169642 0.001" pos="0.413882 -0.351662 0.576781" quat="0.928025 0.212015 0.184723 -0.244331" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0706019 0.0273243 0.001" pos="0.149224 -0.34844 0.81406" quat="0.282624 -0.201639 -0.338979 -0.874391" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0940399 0.0285845 0.001" pos="0.272176 -0.230913 0.696807" quat="0.418759 0.178254 0.0358777 0.889707" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0714287 0.0315849 0.001" pos="0.196544 -0.648224 0.639365" quat="0.417971 0.697174 0.318646 0.487558" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0834605 0.0268112 0.001" pos="-0.207766 -0.635722 0.509321" quat="0.365841 0.167399 0.32526 -0.855771" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.112854 0.0445115 0.001" pos="-0.0826868 -0.192861 0.733064" quat="0.5859 0.371208 0.546755 0.469026" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0896752 0.0294112 0.001" pos="-0.150213 -0.794569 0.52459" quat="0.844793 0.0429858 -0.187412 -0.499353" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0683722 0.0280859 0.001" pos="-0.1506 -0.333281 0.762198" quat="0.223746 0.026667 -0.165014 -0.960207" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.121576 0.0432598 0.001" pos="-0.278557 -0.752055 0.458495" quat="0.392678 0.25704 -0.047669 -0.881738" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0672189 0.0225295 0.001" pos="-0.121221 -0.347355 0.809897" quat="0.299612 -0.387693 0.16824 -0.855349" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0516157 0.023131 0.001" pos="0.414345 -0.361274 0.622344" quat="0.961827 0.097197 -0.176819 -0.184869" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.100627 0.0388961 0.001" pos="-0.194247 -0.595614 0.609387" quat="0.399493 0.581605 -0.0646648 0.705663" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0602523 0.0197686 0.001" pos="0.249578 -0.771425 0.61717" quat="0.896328 0.304479 0.0632707 -0.316047" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0942301 0.0385896 0.001" pos="-0.0614769 -0.186817 0.756648" quat="0.759117 0.0396313 0.0759494 0.645292" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.103501 0.039954 0.001" pos="0.369163 -0.370308 0.759352" quat="0.62839 -0.513982 -0.235615 -0.53426" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.0918505 0.0389658 0.001" pos="0.0825531 -0.572088 0.619471" quat="0.906443 0.375747 0.0486187 0.186577" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.0452778 0.015 0.001" pos="0.174337 -0.367732 0.759891" quat="0.461185 -0.104086 -0.477735 -0.740435" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.117854 0.0425447 0.001" pos="-0.0387871 -0.173726 0.750197" quat="0.747382 0.220385 0.177185 0.601212" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.103416 -0.304875 0.3" quat="0.959896 0 0 -0.280356" material="board"/>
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
    <body name="avocado" pos="0.00658425 -0.344875 0.591546" quat="0.994727 -0.0844843 -0.0581353 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0201727 0.0201727 0.0268445" pos="0 0 -0.00156853" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0187426 0.0187426 0.0263503" pos="0 0 0.00206272" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.026413 1.72168e-05 -0.00115224 0.048582" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="1.72168e-05 -0.00115224 0.048582 6.88672e-05 -0.00460897 0.070751" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="6.88672e-05 -0.00460897 0.070751 0.000154951 -0.0103702 0.09292" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0223559 -0.0308146 0.602942" xyaxes="-0.995781 -0.0917594 0 0.00331331 -0.0359564 0.999348" fovy="69.4"/>
  </worldbody>
</mujoco>
