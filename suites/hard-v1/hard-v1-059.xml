<mujoco model="hard-v1-059">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.255036" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.255036 0.00998904 -0.605092 0.474327" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.00998904 -0.605092 0.474327 -0.0410625 -0.690353 0.601768" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.0410625 -0.690353 0.601768 -0.0587037 -0.696994 0.714307" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.0410625 -0.690353 0.601768 -0.0627942 -0.707715 0.726255" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.0410625 -0.690353 0.601768 -0.128572 -0.727168 0.68844" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.00998904 -0.605092 0.474327 0.0745027 -0.634555 0.610258" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.0745027 -0.634555 0.610258 0.0717097 -0.641421 0.704757" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.0745027 -0.634555 0.610258 0.0881186 -0.687972 0.688886" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="0.0745027 -0.634555 0.610258 0.0890952 -0.619553 0.714751" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.00998904 -0.605092 0.474327 -0.00311259 -0.613972 0.626206" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.00311259 -0.613972 0.626206 -0.020119 -0.657421 0.721593" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.00311259 -0.613972 0.626206 -0.0350802 -0.653303 0.733017" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.00311259 -0.613972 0.626206 -0.050241 -0.594647 0.73047" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.012" fromto="0.01 -0.5 0.255036 0.0650352 -0.524849 0.434948" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="0.0650352 -0.524849 0.434948 0.0672163 -0.518029 0.58321" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.0672163 -0.518029 0.58321 0.0887915 -0.461517 0.658925" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.0672163 -0.518029 0.58321 0.0790612 -0.53864 0.699048" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.0672163 -0.518029 0.58321 0.110393 -0.491477 0.68163" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="0.0650352 -0.524849 0.434948 0.0940662 -0.580075 0.542365" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.0940662 -0.580075 0.542365 0.113736 -0.564587 0.612903" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.0940662 -0.580075 0.542365 0.143296 -0.585893 0.605782" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.0940662 -0.580075 0.542365 0.135549 -0.581609 0.605718" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="0.0650352 -0.524849 0.434948 0.0971471 -0.44043 0.552963" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.0971471 -0.44043 0.552963 0.114276 -0.338326 0.600477" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.0971471 -0.44043 0.552963 0.155077 -0.396371 0.629112" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.0971471 -0.44043 0.552963 0.108134 -0.35747 0.589206" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.012" fromto="0.01 -0.5 0.255036 -0.0166036 -0.466984 0.489164" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="-0.0166036 -0.466984 0.489164 -0.0339508 -0.34355 0.584651" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="-0.0339508 -0.34355 0.584651 -0.00467539 -0.262304 0.622639" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.0339508 -0.34355 0.584651 -0.00369617 -0.280787 0.666493" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.0339508 -0.34355 0.584651 -0.0707017 -0.287361 0.654908" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="-0.0166036 -0.466984 0.489164 -0.124383 -0.403774 0.618147" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.124383 -0.403774 0.618147 -0.219329 -0.35477 0.651845" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.124383 -0.403774 0.618147 -0.151963 -0.402514 0.726948" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="-0.0166036 -0.466984 0.489164 -0.120176 -0.41334 0.599714" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="-0.120176 -0.41334 0.599714 -0.161509 -0.341515 0.655304" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="-0.120176 -0.41334 0.599714 -0.165595 -0.318708 0.650705" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="-0.120176 -0.41334 0.599714 -0.165278 -0.403958 0.688205" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.012" fromto="0.01 -0.5 0.255036 -0.0815098 -0.555572 0.511733" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00848528" fromto="-0.0815098 -0.555572 0.511733 -0.188311 -0.623331 0.655087" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="-0.188311 -0.623331 0.655087 -0.284666 -0.671371 0.727306" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="-0.188311 -0.623331 0.655087 -0.291413 -0.64839 0.721622" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="-0.188311 -0.623331 0.655087 -0.26909 -0.601283 0.742014" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00848528" fromto="-0.0815098 -0.555572 0.511733 -0.128541 -0.519302 0.682163" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="-0.128541 -0.519302 0.682163 -0.113414 -0.468267 0.811191" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="-0.128541 -0.519302 0.682163 -0.212917 -0.525544 0.794226" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00489898" fromto="-0.128541 -0.519302 0.682163 -0.110826 -0.48546 0.819644" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.003" fromto="0.110393 -0.491477 0.68163 0.0583267 -0.347999 0.672532" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.114001 0.0362538 0.001" pos="-0.0816145 -0.834906 0.736731" quat="0.637408 -0.144102 0.105743 -0.74951" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0807365 0.0361129 0.001" pos="-0.237245 -0.684844 0.76087" quat="0.585384 -0.339416 -0.131342 -0.72448" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0577301 0.0206473 0.001" pos="-0.0708018 -0.434372 0.788893" quat="0.870634 -0.205856 -0.0857157 0.438489" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0839167 0.0351679 0.001" pos="-0.156252 -0.683483 0.723962" quat="0.115608 0.0518843 -0.0262574 0.991591" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0801113 0.0308452 0.001" pos="-0.105091 -0.596187 0.762722" quat="0.323066 0.166081 -0.00440512 0.931679" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.081896 0.0274248 0.001" pos="-0.0496534 -0.498393 0.741592" quat="0.614417 0.354293 0.279724 0.647087" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0743505 0.0241536 0.001" pos="-0.0754846 -0.204962 0.620688" quat="0.592161 -0.350115 -0.101517 0.718651" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0926571 0.0405731 0.001" pos="-0.164764 -0.71365 0.722292" quat="0.0611991 -0.0605749 0.325911 -0.941471" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0658443 0.0261928 0.001" pos="0.120624 -0.411763 0.607718" quat="0.838184 0.16909 0.317135 0.410221" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.10123 0.0335942 0.001" pos="-0.349395 -0.679909 0.723845" quat="0.34802 0.0880569 -0.0898579 -0.929007" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0682906 0.0241239 0.001" pos="-0.000848956 -0.725704 0.723322" quat="0.695247 -0.443757 0.277155 -0.492845" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.110562 0.0434511 0.001" pos="0.204716 -0.581172 0.702824" quat="0.982018 -0.0834639 -0.0450745 0.163227" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.102597 0.0374969 0.001" pos="0.200164 -0.301733 0.54174" quat="0.930491 -0.159626 0.168248 0.283547" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0799219 0.0358507 0.001" pos="0.07256 -0.627473 0.672675" quat="0.692972 0.0563306 -0.106104 -0.710886" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0938245 0.0318901 0.001" pos="-0.25925 -0.319218 0.614295" quat="-0.0229178 -0.217595 -0.577977 0.786175" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.11743 0.0432905 0.001" pos="-0.117752 -0.559364 0.758621" quat="0.395683 0.0853625 -0.2578 0.877318" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0482386 0.0202476 0.001" pos="-0.213328 -0.36819 0.657571" quat="0.118892 -0.082707 -0.273285 -0.950968" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0530923 0.0164165 0.001" pos="0.13016 -0.424961 0.679203" quat="0.534333 -0.32121 -0.506661 -0.595489" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0796968 0.0289795 0.001" pos="-0.0826754 -0.794434 0.721599" quat="0.416511 -0.68874 0.247118 -0.539526" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.111956 0.0367621 0.001" pos="-0.260655 -0.271169 0.565701" quat="0.50216 -0.291681 0.220404 0.783696" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.101823 0.033364 0.001" pos="-0.321248 -0.65771 0.650611" quat="0.171398 0.186492 -0.0994394 -0.962266" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0849468 0.0369244 0.001" pos="-0.0745675 -0.307899 0.638801" quat="0.794899 0.424387 0.118497 0.417121" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.112716 0.0492299 0.001" pos="-0.269808 -0.452727 0.70268" quat="0.262976 -0.169536 -0.147923 0.9382" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.040013 0.0159369 0.001" pos="-0.132163 -0.275029 0.649741" quat="0.892932 0.0807728 0.0496221 0.440097" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.100382 0.0386743 0.001" pos="0.207644 -0.552661 0.68879" quat="0.775138 -0.567705 0.133111 -0.243216" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0731259 0.0274854 0.001" pos="0.131458 -0.519959 0.698269" quat="0.834172 -0.280716 -0.2742 -0.387517" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0805093 0.0244726 0.001" pos="0.206157 -0.329052 0.585334" quat="0.843647 -0.243621 0.133221 0.459523" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0753716 0.0282272 0.001" pos="0.0846632 -0.254746 0.633976" quat="0.996605 -0.0326032 -0.064241 0.0398582" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0531468 0.023261 0.001" pos="-0.011422 -0.652913 0.729203" quat="0.747577 -0.289064 -0.189669 -0.567094" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.111276 0.0360755 0.001" pos="-0.157358 -0.591024 0.88488" quat="0.832368 -0.132624 -0.386921 -0.373987" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0466585 0.0200354 0.001" pos="-0.00505448 -0.606734 0.746452" quat="0.687242 0.35099 -0.203133 0.602695" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0962466 0.0332896 0.001" pos="0.162513 -0.47637 0.694818" quat="0.746869 -0.198605 -0.370809 -0.515018" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0552616 0.0172518 0.001" pos="-0.0124934 -0.753495 0.725935" quat="0.906278 -0.108599 -0.107139 -0.394192" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0910235 0.0326087 0.001" pos="0.166591 -0.30952 0.520346" quat="0.824044 -0.322615 0.199522 0.420787" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.040634 0.015 0.001" pos="0.118373 -0.511158 0.655248" quat="0.83577 -0.395968 -0.176361 -0.337037" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.045337 0.0169952 0.001" pos="-0.0751256 -0.76662 0.730576" quat="0.630483 -0.0174379 -0.0353536 -0.775202" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.122033 0.0395858 0.001" pos="-0.293939 -0.712618 0.817942" quat="0.574097 -0.282396 -0.1083 -0.760878" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0414105 0.015 0.001" pos="0.00921507 -0.252889 0.571442" quat="0.834567 0.0190531 0.436733 0.33526" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0753214 0.0251498 0.001" pos="0.193461 -0.33752 0.575268" quat="0.982552 0.0261473 0.0682714 0.171016" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0840023 0.036057 0.001" pos="-0.0802277 -0.353872 0.692128" quat="0.874775 0.156502 -0.269919 0.370701" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0474799 0.0203501 0.001" pos="-0.326625 -0.597899 0.730944" quat="0.456372 0.0785251 -0.0163195 0.886167" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0797974 0.0342554 0.001" pos="-0.360154 -0.659112 0.658734" quat="0.0817663 0.33973 0.0477803 -0.935743" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0457227 0.0196413 0.001" pos="-0.0203177 -0.28525 0.66531" quat="0.167632 0.669888 -0.025228 0.72285" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0625264 0.027558 0.001" pos="0.0655234 -0.285347 0.571724" quat="0.413748 -0.119958 0.19258 0.881666" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0990019 0.0427406 0.001" pos="0.176708 -0.686503 0.578718" quat="0.841334 -0.0956665 0.0927764 -0.523829" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0779937 0.032616 0.001" pos="-0.104505 -0.667505 0.666114" quat="0.184217 0.0779032 -0.0342618 -0.979194" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0988538 0.0298238 0.001" pos="-0.0368576 -0.766533 0.721742" quat="0.676641 0.184684 -0.119805 -0.702635" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.102881 0.0447738 0.001" pos="0.0462055 -0.531502 0.72919" quat="0.621466 0.0638693 -0.171352 0.7618" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0570395 0.0253131 0.001" pos="-0.00149481 -0.555347 0.762767" quat="0.896256 0.134506 -0.239741 0.348077" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0900008 0.0284175 0.001" pos="-0.0477239 -0.751607 0.70666" quat="0.59374 -0.26471 0.402088 -0.644769" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0456068 0.015 0.001" pos="0.184426 -0.419077 0.57291" quat="0.886702 -0.433242 0.149602 0.0606715" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0559767 0.0203734 0.001" pos="-0.0949999 -0.639526 0.690278" quat="0.393554 -0.217319 -0.612758 0.649935" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.090388 0.0348531 0.001" pos="0.0749652 -0.312219 0.510874" quat="0.435432 -0.404061 -0.0207555 0.804178" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0466036 0.0191821 0.001" pos="0.0657382 -0.597917 0.700757" quat="0.541215 -0.319671 0.331445 -0.703592" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0831082 0.0270125 0.001" pos="0.152036 -0.6807 0.629455" quat="0.673664 -0.301196 0.117997 -0.664481" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0663199 0.0260056 0.001" pos="-0.338813 -0.591848 0.697406" quat="0.364268 -0.0869518 0.0669835 0.924803" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.114529 0.0422838 0.001" pos="-0.0746178 -0.594984 0.878562" quat="0.773887 -0.202157 -0.141518 -0.58327" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0893672 0.0384187 0.001" pos="-0.209676 -0.488557 0.739529" quat="0.471258 0.0377877 -0.196776 -0.858934" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.104797 0.0368196 0.001" pos="-0.291139 -0.414794 0.591075" quat="0.190917 0.238708 -0.0583664 -0.950349" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.109864 0.0433032 0.001" pos="-0.0577141 -0.556723 0.879485" quat="0.832136 -0.174906 -0.229048 -0.473808" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0988461 0.0313819 0.001" pos="-0.00103937 -0.799113 0.728988" quat="0.788293 -0.363299 0.0810135 -0.489944" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0436435 0.0153606 0.001" pos="0.012171 -0.281568 0.664953" quat="0.715344 0.449041 -0.434093 0.313382" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0810731 0.0254671 0.001" pos="-0.111446 -0.542723 0.871875" quat="0.645471 -0.305957 -0.167166 -0.679568" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0790826 0.0266317 0.001" pos="-0.222158 -0.689502 0.779274" quat="0.76923 0.140868 -0.602929 -0.157855" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0923425 0.0304003 0.001" pos="-0.0198984 -0.566441 0.786426" quat="0.663684 0.327361 -0.170037 0.650727" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0546048 0.0219632 0.001" pos="-0.0979892 -0.364117 0.737495" quat="0.889789 -0.241321 -0.314043 0.226753" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0944443 0.0393815 0.001" pos="-0.264467 -0.428849 0.691719" quat="0.307363 -0.223652 -0.0956461 -0.919978" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.109737 0.0344969 0.001" pos="-0.260696 -0.560023 0.780406" quat="0.586495 0.213278 -0.419043 0.659499" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0564306 0.0244121 0.001" pos="-0.090218 -0.642139 0.688122" quat="0.284046 0.0515868 -0.192428 -0.937885" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0420999 0.015 0.001" pos="0.202179 -0.386196 0.600987" quat="0.914422 -0.322732 0.166016 0.179205" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0578215 0.023651 0.001" pos="-0.0734067 -0.767185 0.722931" quat="0.607862 -0.163531 0.0810162 -0.772785" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0445143 0.015 0.001" pos="0.0725361 -0.594356 0.683848" quat="0.655233 0.180562 -0.245594 -0.691196" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0779713 0.0318482 0.001" pos="-0.199132 -0.44763 0.840691" quat="0.157279 0.119466 -0.299735 0.933354" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0947199 0.0289985 0.001" pos="0.200255 -0.331186 0.661245" quat="0.947581 -0.0134218 -0.311596 0.0694076" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.116929 0.0408171 0.001" pos="0.0402429 -0.778017 0.769222" quat="0.940607 0.0759007 -0.194717 -0.26755" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0776491 0.0282665 0.001" pos="-0.295218 -0.393505 0.615452" quat="0.28846 0.0851029 0.429661 -0.851434" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0432697 0.015 0.001" pos="0.0369069 -0.695851 0.715543" quat="0.129401 -0.209328 -0.25507 -0.935081" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0695261 0.0271423 0.001" pos="-0.137382 -0.561791 0.831942" quat="0.605348 0.0273957 -0.46085 -0.648398" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0975894 0.0393113 0.001" pos="-0.0702673 -0.818243 0.72798" quat="0.66977 0.107079 -0.182984 -0.711659" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0908961 0.0378499 0.001" pos="0.123937 -0.352485 0.690992" quat="0.753474 0.0254935 -0.647155 0.113211" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.104651 0.0420943 0.001" pos="-0.00505619 -0.600171 0.759736" quat="0.809877 -0.261308 -0.358297 0.38398" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0922939 0.0280091 0.001" pos="0.181965 -0.478167 0.681786" quat="0.811412 -0.154577 -0.304459 -0.474365" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0620301 0.0191168 0.001" pos="0.181287 -0.476272 0.659965" quat="0.892959 0.424052 0.140417 0.0555704" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0422831 0.0159989 0.001" pos="0.126056 -0.508654 0.611864" quat="0.679827 0.381281 0.316543 0.540612" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.103758 0.0417282 0.001" pos="-0.0960834 -0.557809 0.743862" quat="0.305283 0.323576 0.262602 0.856236" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0876537 0.0266059 0.001" pos="0.104736 -0.292186 0.51225" quat="0.688033 -0.115262 0.433815 0.570202" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.106261 0.0395862 0.001" pos="-0.281224 -0.760541 0.726157" quat="0.652382 -0.10225 -0.0157967 -0.750795" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0834121 0.0297569 0.001" pos="-0.108229 -0.281099 0.609241" quat="0.780193 0.288988 0.329886 0.446049" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0425874 0.0181246 0.001" pos="-0.175938 -0.496766 0.820283" quat="0.678909 0.485266 -0.214285 0.507623" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0545397 0.0176046 0.001" pos="-0.178033 -0.501198 0.846631" quat="0.845096 0.100849 -0.456514 0.259303" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0937118 0.03386 0.001" pos="-0.193641 -0.709421 0.758102" quat="0.730391 -0.301956 -0.267827 -0.551018" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.118496 0.0452949 0.001" pos="0.0044009 -0.779048 0.728625" quat="0.775897 0.196833 -0.156224 -0.578648" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.111536 0.0399085 0.001" pos="0.0713233 -0.659932 0.684352" quat="0.478522 -0.321971 -0.0428973 -0.815789" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.118659 0.0389734 0.001" pos="0.0775225 -0.440239 0.605898" quat="0.622503 0.0260748 -0.0615434 0.779758" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0443406 0.0166542 0.001" pos="0.0959473 -0.389901 0.627476" quat="0.453018 0.491765 -0.380465 0.638896" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0734572 0.0260138 0.001" pos="-0.136537 -0.663108 0.728686" quat="0.25529 0.0752835 -0.0465923 0.962802" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0853881 0.0298021 0.001" pos="-0.237095 -0.289799 0.583087" quat="0.407452 -0.433135 -0.0620438 0.801578" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.093665 0.0347825 0.001" pos="0.189801 -0.676692 0.668879" quat="0.996675 -0.0247169 -0.0575698 -0.0520887" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0444116 0.017658 0.001" pos="0.0970754 -0.516454 0.565452" quat="0.668898 -0.177158 -0.22295 0.686647" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0886643 0.0317213 0.001" pos="-0.103848 -0.314599 0.731495" quat="0.722118 -0.48579 -0.483148 -0.0955092" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.12142 0.0440585 0.001" pos="-0.181453 -0.399858 0.803551" quat="0.574781 0.385006 0.103318 0.714649" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0745598 0.0262318 0.001" pos="-0.343872 -0.576082 0.699663" quat="0.240483 -0.157075 0.421302 0.860232" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0404901 0.015 0.001" pos="-0.178234 -0.472504 0.767403" quat="0.642051 -0.244824 -0.520774 0.506582" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0867186 0.0263524 0.001" pos="-0.236292 -0.345701 0.729723" quat="0.27047 -0.111029 -0.405888 0.865895" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.113499 0.0343266 0.001" pos="0.0647382 -0.258281 0.730401" quat="0.87632 -0.0522327 -0.478808 -0.00886712" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.112263 0.0338819 0.001" pos="-0.0969061 -0.316276 0.742721" quat="0.853343 -0.129607 -0.359241 0.3549" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.10647 0.0363344 0.001" pos="-0.104051 -0.491551 0.705847" quat="0.505524 0.0277441 0.15002 0.849217" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.083951 0.0374028 0.001" pos="-0.276994 -0.409602 0.700007" quat="0.334183 -0.208415 -0.230051 -0.889922" material="leaf"/>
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
    <body name="avocado" pos="0.0477188 -0.360559 0.559026" quat="0.999462 0.027994 -0.0170909 0">
      <geom name="avocado_body" type="ellipsoid" size="0.017607 0.017607 0.0179694" pos="0 0 -0.0037283" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0137216 0.0137216 0.0167947" pos="0 0 0.00490298" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0196977 0.0016075 0.00209791 0.0505307" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.0016075 0.00209791 0.0505307 0.00642998 0.00839165 0.0813638" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00642998 0.00839165 0.0813638 0.0144675 0.0188812 0.112197" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0479669 0.0296961 0.515589" xyaxes="-1 0.000635896 0 7.03435e-05 0.110621 0.993863" fovy="69.4"/>
  </worldbody>
</mujoco>
