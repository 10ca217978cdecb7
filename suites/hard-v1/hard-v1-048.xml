<mujoco model="hard-v1-048">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.31063" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.31063 0.124183 -0.513521 0.578826" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.124183 -0.513521 0.578826 0.236156 -0.445129 0.70823" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.236156 -0.445129 0.70823 0.331876 -0.397964 0.756055" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.236156 -0.445129 0.70823 0.256133 -0.426206 0.825958" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.236156 -0.445129 0.70823 0.331611 -0.426208 0.782378" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.124183 -0.513521 0.578826 0.174652 -0.56959 0.754794" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.174652 -0.56959 0.754794 0.224325 -0.522871 0.890579" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.174652 -0.56959 0.754794 0.197663 -0.551462 0.894416" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.174652 -0.56959 0.754794 0.229049 -0.528453 0.868644" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.31063 -0.0307285 -0.40901 0.51039" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00848528" fromto="-0.0307285 -0.40901 0.51039 -0.077175 -0.398375 0.639221" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.077175 -0.398375 0.639221 -0.0920604 -0.332555 0.713041" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="-0.077175 -0.398375 0.639221 -0.13072 -0.408228 0.707036" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.077175 -0.398375 0.639221 -0.115156 -0.415343 0.725973" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="-0.0307285 -0.40901 0.51039 -0.069351 -0.284604 0.584256" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.012" fromto="0.01 -0.5 0.31063 -0.0467538 -0.538094 0.503065" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="-0.0467538 -0.538094 0.503065 -0.0908026 -0.618562 0.615804" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.0908026 -0.618562 0.615804 -0.103975 -0.638427 0.724852" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.0908026 -0.618562 0.615804 -0.106115 -0.624656 0.717494" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.0908026 -0.618562 0.615804 -0.155674 -0.610803 0.696612" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.0467538 -0.538094 0.503065 -0.0966877 -0.480883 0.616064" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.0966877 -0.480883 0.616064 -0.0874648 -0.452267 0.699947" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.0966877 -0.480883 0.616064 -0.170444 -0.433764 0.678237" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.0966877 -0.480883 0.616064 -0.106849 -0.422922 0.683923" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="-0.0467538 -0.538094 0.503065 -0.115446 -0.477394 0.586754" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.115446 -0.477394 0.586754 -0.129995 -0.433288 0.657988" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.115446 -0.477394 0.586754 -0.190988 -0.448777 0.639894" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.012" fromto="0.01 -0.5 0.31063 -0.0215373 -0.601502 0.462338" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.0215373 -0.601502 0.462338 -0.110874 -0.637255 0.529547" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.110874 -0.637255 0.529547 -0.159446 -0.694854 0.568271" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.110874 -0.637255 0.529547 -0.17619 -0.673956 0.534558" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.110874 -0.637255 0.529547 -0.190697 -0.630899 0.547761" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="-0.0215373 -0.601502 0.462338 -0.124437 -0.636776 0.533527" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.124437 -0.636776 0.533527 -0.170401 -0.657251 0.595972" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="-0.124437 -0.636776 0.533527 -0.207597 -0.673877 0.550982" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="-0.0215373 -0.601502 0.462338 -0.112301 -0.643588 0.525468" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="-0.112301 -0.643588 0.525468 -0.149169 -0.684704 0.578867" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.112301 -0.643588 0.525468 -0.151245 -0.675803 0.598173" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.012" fromto="0.01 -0.5 0.31063 0.0503888 -0.5678 0.484272" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00848528" fromto="0.0503888 -0.5678 0.484272 0.0410918 -0.62561 0.601095" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="0.0410918 -0.62561 0.601095 0.0767929 -0.653726 0.682975" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="0.0410918 -0.62561 0.601095 0.0566546 -0.620384 0.68276" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="0.0410918 -0.62561 0.601095 -0.00485093 -0.662733 0.677853" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00848528" fromto="0.0503888 -0.5678 0.484272 0.13165 -0.515309 0.598117" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="0.13165 -0.515309 0.598117 0.178402 -0.435257 0.66025" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="0.13165 -0.515309 0.598117 0.181644 -0.515591 0.684897" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00489898" fromto="0.13165 -0.515309 0.598117 0.192611 -0.529756 0.678344" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.003" fromto="0.236156 -0.445129 0.70823 -0.0249821 -0.377222 0.708972" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.111506 0.0437471 0.001" pos="-0.235308 -0.415928 0.59296" quat="0.204588 -0.0234368 0.155744 0.966094" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.116614 0.0478289 0.001" pos="-0.198581 -0.494748 0.745865" quat="0.0979465 -0.275361 0.166041 -0.941814" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0595579 0.026668 0.001" pos="0.00429366 -0.610123 0.72349" quat="0.689683 0.187163 -0.413252 0.564385" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0903452 0.0285481 0.001" pos="0.346732 -0.501018 0.853693" quat="0.758086 0.0695821 -0.4931 -0.421089" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0413727 0.018585 0.001" pos="-0.0899915 -0.467601 0.671786" quat="0.897408 -0.00181814 -0.405938 -0.17283" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0660933 0.02101 0.001" pos="-0.0717494 -0.694099 0.645932" quat="0.174129 0.22345 -0.154138 -0.946568" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0799893 0.024347 0.001" pos="-0.23938 -0.394924 0.581553" quat="0.404276 -0.22647 0.226534 0.856712" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0776174 0.0286978 0.001" pos="-0.0846949 -0.642766 0.64366" quat="0.067112 -0.0861536 0.056772 0.992396" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0633613 0.0209282 0.001" pos="-0.140502 -0.339548 0.743475" quat="0.580009 0.318083 0.0103685 0.74987" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0500107 0.0202724 0.001" pos="-0.145603 -0.633578 0.649723" quat="0.724496 0.387983 -0.365049 0.437394" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0763358 0.0315241 0.001" pos="0.192576 -0.618834 0.698526" quat="0.655191 -0.265578 0.114281 -0.697949" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.044352 0.0175101 0.001" pos="0.116399 -0.695314 0.667995" quat="0.899241 -0.158181 0.2026 -0.353974" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.114841 0.0499007 0.001" pos="-0.0198428 -0.441194 0.71781" quat="0.933733 0.205193 -0.286365 0.0635169" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.107265 0.0480609 0.001" pos="-0.144054 -0.784029 0.4948" quat="0.704775 0.111673 0.26258 -0.649518" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.110465 0.0396927 0.001" pos="-0.203285 -0.422109 0.735488" quat="0.1273 0.152352 -0.00999533 0.980043" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0701562 0.0213588 0.001" pos="0.0616557 -0.708087 0.684867" quat="0.730263 0.504629 -0.420606 -0.187498" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.124529 0.04278 0.001" pos="-0.0947624 -0.308058 0.708105" quat="0.277244 -0.556415 -0.332457 -0.709232" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0696786 0.0253013 0.001" pos="-0.188947 -0.455012 0.671415" quat="0.345847 -0.0615742 0.613948 -0.706871" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0660483 0.0239264 0.001" pos="-0.271864 -0.629407 0.529511" quat="0.237813 -0.216732 -0.270048 0.907494" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0418228 0.015 0.001" pos="-0.0485039 -0.417468 0.682087" quat="0.909107 -0.173637 -0.0371475 0.376822" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.115533 0.0405726 0.001" pos="-0.00555922 -0.5121 0.717238" quat="0.481175 0.181919 0.017714 0.857358" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0604925 0.0233017 0.001" pos="-0.132659 -0.704918 0.712456" quat="0.50089 0.218561 -0.354881 -0.758551" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0921255 0.0382558 0.001" pos="-0.0831153 -0.488281 0.753779" quat="0.746711 -0.186627 -0.502508 -0.393801" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.10693 0.043779 0.001" pos="-0.293026 -0.613865 0.4949" quat="0.244718 -0.239292 -0.006874 0.939577" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0547095 0.0164348 0.001" pos="-0.148303 -0.427773 0.665002" quat="0.315432 0.025135 -0.183717 0.930655" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.11414 0.040078 0.001" pos="0.105567 -0.442187 0.747967" quat="0.322144 0.389511 0.0154156 0.862709" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0887961 0.0284611 0.001" pos="0.220372 -0.515252 0.855273" quat="0.341923 -0.475557 0.343671 -0.734046" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0540484 0.0217093 0.001" pos="-0.235212 -0.655691 0.572208" quat="0.0457188 -0.169092 0.194199 0.965197" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0704697 0.0265161 0.001" pos="0.39582 -0.397852 0.733612" quat="0.922093 0.159281 0.330599 0.122793" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0432906 0.0193901 0.001" pos="0.228742 -0.576067 0.905732" quat="0.697677 -0.324345 -0.105224 -0.63006" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.115389 0.0368947 0.001" pos="-0.254621 -0.643126 0.513492" quat="0.0873657 -0.0979332 0.255592 0.957836" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0831376 0.0364651 0.001" pos="-0.0405883 -0.531249 0.720533" quat="0.864226 0.0848702 -0.319216 -0.379488" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0713477 0.0300643 0.001" pos="-0.187346 -0.682544 0.455939" quat="0.365927 0.417314 0.364864 -0.747543" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0893635 0.0400387 0.001" pos="-0.247065 -0.581803 0.6554" quat="0.186099 -0.165881 0.220386 0.943017" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0895482 0.0288991 0.001" pos="-0.207784 -0.643982 0.721144" quat="0.0976973 -0.0301754 -0.0982405 -0.989896" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0722451 0.0229317 0.001" pos="-0.0276875 -0.352451 0.75855" quat="0.850511 0.35541 -0.368668 0.119998" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.067436 0.023088 0.001" pos="-0.223691 -0.595908 0.609278" quat="0.397147 0.13405 0.0977568 0.902634" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0462281 0.018231 0.001" pos="-0.197697 -0.667712 0.490857" quat="0.0979503 0.489468 -0.0261439 -0.866108" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.111172 0.0371627 0.001" pos="0.190707 -0.692496 0.649298" quat="0.948031 0.246611 0.0722334 -0.187625" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0402181 0.015 0.001" pos="0.191437 -0.425385 0.607411" quat="0.675661 -0.537005 0.0600152 0.501503" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0718584 0.0251427 0.001" pos="0.169283 -0.460955 0.870743" quat="0.495574 -0.117175 -0.373109 0.775542" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0953291 0.0303073 0.001" pos="0.141285 -0.65356 0.850852" quat="0.486302 -0.277001 0.0204829 -0.828469" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0696632 0.0209424 0.001" pos="0.318176 -0.44125 0.86269" quat="0.322479 -0.579283 -0.246606 -0.706841" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0771583 0.0300741 0.001" pos="-0.125098 -0.711104 0.649288" quat="0.542888 -0.198682 0.257806 -0.774167" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0918633 0.0372257 0.001" pos="-0.00435907 -0.680963 0.746036" quat="0.240011 -0.256505 -0.317729 -0.880709" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0942289 0.041155 0.001" pos="-0.00220914 -0.64087 0.753682" quat="0.131551 0.367958 -0.192557 0.900124" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.117446 0.0478195 0.001" pos="0.35409 -0.549381 0.890487" quat="0.964523 0.244084 -0.0243411 -0.0975975" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0500533 0.0162004 0.001" pos="0.190265 -0.494441 0.843066" quat="0.713537 0.0901537 0.0105872 0.694713" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.11777 0.0494457 0.001" pos="0.357609 -0.544403 0.807079" quat="0.742973 -0.384132 0.0506865 -0.54577" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.104062 0.0341184 0.001" pos="0.424483 -0.419836 0.685879" quat="0.93012 0.179805 0.283446 -0.149013" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0424408 0.0150739 0.001" pos="-0.14915 -0.455926 0.70804" quat="0.411866 -0.040654 0.282479 -0.865401" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0865621 0.0329536 0.001" pos="-0.211747 -0.548182 0.584179" quat="0.547875 0.0680756 -0.267253 0.789794" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.10423 0.0365767 0.001" pos="-0.0937847 -0.372588 0.722089" quat="0.807933 -0.136133 -0.445184 0.361279" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0875526 0.0369354 0.001" pos="0.408574 -0.399745 0.688001" quat="0.928431 -0.109361 0.353571 0.0322942" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0535823 0.0233006 0.001" pos="-0.0397149 -0.3082 0.495821" quat="0.735988 0.0191127 0.437234 0.51651" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0888812 0.0300363 0.001" pos="0.262165 -0.498515 0.625846" quat="0.942015 0.296527 0.152227 0.038803" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0753043 0.0254219 0.001" pos="-0.0391574 -0.382584 0.676696" quat="0.878645 0.0673132 0.0881253 0.46442" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.114184 0.0402157 0.001" pos="-0.0702792 -0.773262 0.625986" quat="0.710454 -0.540566 0.0654297 -0.445827" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.100381 0.0410875 0.001" pos="0.24721 -0.531663 0.866102" quat="0.592504 -0.342315 0.0576664 -0.726935" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0453762 0.0201405 0.001" pos="0.0335056 -0.67165 0.701442" quat="0.562127 0.00396186 -0.352479 -0.748168" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0848973 0.0263222 0.001" pos="-0.165801 -0.493128 0.743918" quat="0.352711 -0.517577 -0.113177 -0.771297" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.089848 0.0318232 0.001" pos="0.26 -0.463458 0.788511" quat="0.874738 0.0596678 0.177541 0.446938" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0835428 0.0255129 0.001" pos="0.122746 -0.48341 0.75705" quat="-0.0169073 0.448185 0.394569 0.801972" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.055445 0.0218312 0.001" pos="-0.215602 -0.662152 0.571671" quat="0.157056 0.0650506 -0.116466 0.978538" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0977822 0.0418815 0.001" pos="-0.254263 -0.616541 0.565915" quat="0.248048 0.0839573 -0.273558 0.925521" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0549346 0.0222684 0.001" pos="0.252208 -0.584483 0.903504" quat="0.613548 -0.537709 0.0938764 -0.570627" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0919 0.0290748 0.001" pos="0.118845 -0.749753 0.662045" quat="0.817846 0.166784 0.00739574 -0.550687" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.102728 0.0326638 0.001" pos="0.0154592 -0.244354 0.523894" quat="0.891094 -0.0239714 0.135322 0.432511" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.103178 0.0408704 0.001" pos="-0.264005 -0.398355 0.564152" quat="0.413893 -0.044587 0.67888 0.604836" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0828583 0.0292859 0.001" pos="-0.122924 -0.509947 0.71747" quat="0.648603 -0.113924 0.104061 -0.745323" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0825963 0.0267539 0.001" pos="-0.233824 -0.641258 0.588476" quat="0.167581 0.274893 -0.165514 0.932178" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0625035 0.0279424 0.001" pos="0.305892 -0.368267 0.821674" quat="0.903765 0.0976098 0.0407571 0.414753" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0888434 0.0331464 0.001" pos="0.236915 -0.46193 0.868049" quat="0.831872 -0.149164 -0.124867 0.519756" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0750763 0.02297 0.001" pos="-0.126948 -0.494389 0.720531" quat="0.650007 -0.249326 0.0874029 -0.712522" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.120429 0.0498898 0.001" pos="-0.271459 -0.668016 0.655848" quat="0.262976 0.0580646 0.376574 -0.886377" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.096742 0.0383554 0.001" pos="0.36533 -0.43419 0.82397" quat="0.939338 0.339183 -0.0497275 -0.0112117" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.062215 0.0211244 0.001" pos="-0.0704365 -0.266638 0.681579" quat="0.77495 0.188243 0.355458 0.487511" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0945635 0.0330382 0.001" pos="-0.120687 -0.795745 0.554559" quat="0.793629 0.206695 -0.0732828 -0.567503" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.109944 0.0369875 0.001" pos="-0.246568 -0.720988 0.515107" quat="0.178332 0.230874 -0.0115212 -0.956432" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.101698 0.037627 0.001" pos="0.137822 -0.454985 0.921431" quat="0.417652 0.263015 0.247842 0.833645" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.067869 0.022911 0.001" pos="0.140664 -0.54052 0.735945" quat="0.133663 -0.474315 -0.0791485 -0.866542" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.112928 0.0468329 0.001" pos="-0.063561 -0.683164 0.658757" quat="0.839426 0.235776 -0.487565 0.0453161" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0471762 0.0194193 0.001" pos="-0.0258535 -0.276754 0.618673" quat="0.874592 0.221079 -0.322801 0.286379" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.044972 0.0181069 0.001" pos="-0.0924631 -0.439155 0.733299" quat="0.711859 -0.448473 -0.185368 -0.507707" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.109559 0.0372417 0.001" pos="-0.236407 -0.474233 0.70814" quat="0.0919032 -0.253776 0.318592 -0.908653" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0512207 0.0220521 0.001" pos="-0.0594626 -0.430513 0.751379" quat="0.931175 -0.054797 -0.319913 -0.166028" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0724999 0.0245201 0.001" pos="-0.230011 -0.649094 0.670842" quat="0.15716 0.224767 -0.346149 -0.897196" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.121693 0.0409443 0.001" pos="-0.253714 -0.472914 0.678087" quat="0.0940941 -0.1538 0.0466376 -0.982505" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0816784 0.0320769 0.001" pos="0.167402 -0.436606 0.756291" quat="0.0369718 -0.664637 -0.0309794 -0.745608" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0835462 0.0326925 0.001" pos="-0.241166 -0.653058 0.595612" quat="0.0840995 0.333596 -0.00639525 0.938936" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0735594 0.0290695 0.001" pos="-0.0522546 -0.416494 0.696938" quat="0.968913 -0.0112416 -0.228067 0.0952142" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0563168 0.0212828 0.001" pos="-0.152031 -0.744861 0.54501" quat="0.602006 0.287888 -0.0445832 -0.743453" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0599254 0.018425 0.001" pos="0.151145 -0.514869 0.893933" quat="0.100272 0.303033 0.146462 0.936304" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0796602 0.0319414 0.001" pos="0.00214122 -0.223547 0.595279" quat="0.796277 0.493527 0.128535 0.325351" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0691159 0.0294998 0.001" pos="0.137036 -0.644299 0.689271" quat="0.936147 0.318483 -0.0833575 -0.123489" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0732837 0.0221625 0.001" pos="-0.224603 -0.635278 0.471328" quat="0.00192852 0.466523 -0.0340922 -0.88385" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0507772 0.0210166 0.001" pos="-0.0656017 -0.688608 0.714191" quat="0.873849 0.0909141 -0.142423 -0.455893" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.108508 0.0386616 0.001" pos="0.320575 -0.453116 0.860405" quat="0.944274 -0.0554931 0.0964338 0.309785" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0901328 0.0290895 0.001" pos="0.253757 -0.323167 0.824523" quat="0.68982 0.146167 0.0862818 0.703803" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0689068 0.0258394 0.001" pos="0.249685 -0.492951 0.646546" quat="0.982097 -0.0219626 0.124331 0.139805" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0701603 0.0282947 0.001" pos="-0.182585 -0.478749 0.705533" quat="0.31937 -0.293668 -0.0962499 -0.895823" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0691815 0.0274003 0.001" pos="0.203618 -0.448959 0.879621" quat="0.590373 0.0202194 -0.082945 0.802603" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0879149 0.0348741 0.001" pos="0.0156993 -0.622352 0.759621" quat="0.000726205 0.450758 0.336825 0.826659" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0799448 0.0256079 0.001" pos="-0.240045 -0.639238 0.538632" quat="0.101338 -0.136063 0.335064 0.926795" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0927712 0.0394411 0.001" pos="-0.175544 -0.76132 0.558449" quat="0.669626 -0.0797633 -0.0246241 -0.737992" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0475059 0.018783 0.001" pos="0.281002 -0.559078 0.863263" quat="0.973466 -0.0220233 -0.0206096 -0.226836" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.113518 0.0381495 0.001" pos="0.175174 -0.620237 0.944721" quat="0.544517 -0.248237 -0.294952 -0.744905" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0919816 0.0345987 0.001" pos="-0.106122 -0.63473 0.663951" quat="0.125664 -0.05064 0.00701176 0.990755" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0432209 0.0175017 0.001" pos="0.186839 -0.510446 0.904473" quat="0.176225 0.326263 -0.0274121 0.928303" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0947233 0.0340764 0.001" pos="-0.241653 -0.719501 0.576752" quat="0.484604 -0.036659 -0.223584 -0.844881" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.104536 0.0421197 0.001" pos="-0.174388 -0.774658 0.477925" quat="0.685438 -0.0517945 0.388067 -0.613919" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.100588 0.0448311 0.001" pos="0.304934 -0.373493 0.877962" quat="0.537951 0.347103 -0.371081 0.672627" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.118691 0.0478141 0.001" pos="-0.0679377 -0.706502 0.675652" quat="0.881255 0.0115303 -0.456804 -0.120778" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0778915 0.033743 0.001" pos="0.00341026 -0.738626 0.6296" quat="0.639876 0.192064 -0.0726115 -0.740539" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0892053 0.0329633 0.001" pos="0.27303 -0.514889 0.641138" quat="0.984705 0.107383 0.136705 -0.0117316" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0465269 0.0168548 0.001" pos="-0.103034 -0.669437 0.628841" quat="0.865565 0.264538 -0.409255 0.115449" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.116481 0.0475288 0.001" pos="0.246131 -0.666508 0.935679" quat="0.821654 -0.0959211 -0.127083 -0.547296" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0456037 0.015 0.001" pos="-0.139474 -0.354761 0.734191" quat="0.51966 0.397156 0.137391 0.743871" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0871883 0.0293318 0.001" pos="-0.139271 -0.650909 0.674796" quat="0.65239 0.350457 -0.452682 0.496635" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0956098 0.0329994 0.001" pos="-0.0828408 -0.593409 0.662122" quat="0.247698 0.102486 0.16957 0.948361" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0426117 0.0151852 0.001" pos="0.221429 -0.471361 0.869874" quat="0.643154 -0.142182 -0.178205 0.731013" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0899711 0.0309081 0.001" pos="-0.163512 -0.303687 0.575119" quat="0.0534631 0.0499822 0.0921719 0.99305" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0910357 0.0378933 0.001" pos="0.232459 -0.516327 0.677952" quat="0.945743 0.0391138 -0.29214 -0.136729" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0523941 0.015732 0.001" pos="0.167359 -0.52391 0.88597" quat="0.228618 0.291957 -0.320527 0.871641" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.117531 0.05 0.001" pos="-0.240893 -0.512812 0.527395" quat="0.523762 -0.118452 -0.0534025 0.841897" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0800388 0.0252464 0.001" pos="-0.221849 -0.504212 0.692124" quat="0.317555 -0.19742 0.104628 -0.921541" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.108986 0.0444333 0.001" pos="-0.238434 -0.532394 0.718187" quat="0.403238 -0.382183 0.00504735 -0.831451" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.101258 0.043161 0.001" pos="0.400593 -0.357359 0.671527" quat="0.891909 0.00582738 0.408859 0.193129" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0996785 0.0313242 0.001" pos="-0.146899 -0.570098 0.625214" quat="0.488709 0.411827 -0.0154114 0.768976" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0971506 0.0417778 0.001" pos="0.160066 -0.589965 0.919333" quat="0.359871 -0.374595 -0.217892 -0.826254" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.113933 0.0472508 0.001" pos="-0.107804 -0.738108 0.674506" quat="0.861818 -0.00418152 -0.351611 -0.365545" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.108685 0.0456154 0.001" pos="0.200399 -0.318329 0.849495" quat="0.521069 -0.0563811 -0.270003 0.807717" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0974334 0.0384431 0.001" pos="0.0638673 -0.630511 0.750119" quat="0.846912 0.156774 -0.469103 0.195205" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.05219 0.018615 0.001" pos="-0.0962317 -0.320337 0.631121" quat="0.572149 -0.253784 0.0511533 0.778218" material="leaf"/>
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
    <body name="avocado" pos="0.00544466 -0.364538 0.592319" quat="0.994824 -0.029273 -0.097309 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0198093 0.0198093 0.0327802" pos="0 0 -0.000377273" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0195199 0.0195199 0.0326614" pos="0 0 0.000496139" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0311575 -0.000815296 -0.00218109 0.0605702" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000815296 -0.00218109 0.0605702 -0.00326118 -0.00872434 0.0899829" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00326118 -0.00872434 0.0899829 -0.00733766 -0.0196298 0.119396" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0116681 -0.0838953 0.561322" xyaxes="-0.999754 0.0221704 0 0.00243335 0.10973 0.993958" fovy="69.4"/>
  </worldbody>
</mujoco>
