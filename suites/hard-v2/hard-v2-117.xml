<mujoco model="hard-v2-117">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.348443" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.348443 -0.0137626 -0.466044 0.519501" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0137626 -0.466044 0.519501 -0.0713779 -0.458794 0.636893" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.0713779 -0.458794 0.636893 -0.0884068 -0.476476 0.727" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.0713779 -0.458794 0.636893 -0.109131 -0.473661 0.70889" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.0713779 -0.458794 0.636893 -0.0934709 -0.470887 0.720288" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.0137626 -0.466044 0.519501 -0.0024098 -0.386128 0.604081" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0024098 -0.386128 0.604081 0.0255842 -0.331372 0.63984" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.0024098 -0.386128 0.604081 0.0170819 -0.298992 0.626458" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0137626 -0.466044 0.519501 -0.0431649 -0.494187 0.644227" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.0431649 -0.494187 0.644227 -0.0359307 -0.470517 0.74439" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.0431649 -0.494187 0.644227 -0.042457 -0.486089 0.737472" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.348443 -0.0695235 -0.53047 0.471543" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="-0.0695235 -0.53047 0.471543 -0.154287 -0.515375 0.512009" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.154287 -0.515375 0.512009 -0.215707 -0.517896 0.506682" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.154287 -0.515375 0.512009 -0.214768 -0.525703 0.520711" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.154287 -0.515375 0.512009 -0.2057 -0.479483 0.516924" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="-0.0695235 -0.53047 0.471543 -0.120223 -0.610815 0.53996" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="-0.120223 -0.610815 0.53996 -0.140982 -0.65626 0.613343" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="-0.120223 -0.610815 0.53996 -0.157882 -0.691923 0.544881" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.348443 0.0237386 -0.584765 0.486027" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="0.0237386 -0.584765 0.486027 -0.000942692 -0.676367 0.524969" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.000942692 -0.676367 0.524969 0.018116 -0.729763 0.565408" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.000942692 -0.676367 0.524969 0.00381113 -0.727061 0.560472" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.000942692 -0.676367 0.524969 -0.0366682 -0.726511 0.543106" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="0.0237386 -0.584765 0.486027 0.0818939 -0.639658 0.552308" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="0.0818939 -0.639658 0.552308 0.112463 -0.657378 0.61568" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="0.0818939 -0.639658 0.552308 0.134384 -0.649182 0.609648" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.012" fromto="0.01 -0.5 0.348443 0.109319 -0.470237 0.516394" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00848528" fromto="0.109319 -0.470237 0.516394 0.12102 -0.447309 0.650486" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.006" fromto="0.12102 -0.447309 0.650486 0.156942 -0.467022 0.74154" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.006" fromto="0.12102 -0.447309 0.650486 0.171717 -0.454866 0.718178" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00848528" fromto="0.109319 -0.470237 0.516394 0.137825 -0.430621 0.649767" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.137825 -0.430621 0.649767 0.183644 -0.449675 0.748438" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.137825 -0.430621 0.649767 0.189032 -0.384481 0.7144" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.137825 -0.430621 0.649767 0.183352 -0.434965 0.723284" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.003" fromto="-0.0408243 -0.486529 0.676634 -0.0134394 -0.366861 0.646377" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.111619 0.0442669 0.001" pos="0.0979582 -0.531991 0.770719" quat="0.383697 -0.280192 0.0523947 -0.878364" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0660043 0.0283394 0.001" pos="0.0808226 -0.691833 0.576988" quat="0.920544 0.322566 -0.183131 0.122525" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.11831 0.0400218 0.001" pos="0.139384 -0.263767 0.719412" quat="0.543212 0.191783 0.202951 0.791802" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.116248 0.0449427 0.001" pos="0.026397 -0.22378 0.519302" quat="0.663716 -0.308168 0.341084 0.590064" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0978332 0.035964 0.001" pos="-0.259932 -0.46727 0.416059" quat="0.300593 -0.462243 0.0559566 0.832373" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0883047 0.0365918 0.001" pos="0.0805358 -0.30724 0.554933" quat="0.846203 -0.379611 0.193626 0.319913" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0554316 0.0170846 0.001" pos="-0.019092 -0.750443 0.506407" quat="0.571714 0.0855275 0.251628 -0.776216" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0902486 0.0369426 0.001" pos="0.119236 -0.741422 0.656143" quat="0.633265 -0.18658 -0.145117 -0.736956" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0521104 0.0167387 0.001" pos="0.191411 -0.390255 0.778649" quat="0.741563 -0.0891502 -0.369956 0.552512" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.059088 0.0209573 0.001" pos="0.230916 -0.336656 0.676531" quat="0.838244 -0.285006 0.153896 0.438673" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.113043 0.0480956 0.001" pos="-0.0857279 -0.780576 0.500365" quat="0.870095 0.0641 0.162744 -0.460803" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0722527 0.0243439 0.001" pos="0.020534 -0.528139 0.777623" quat="0.818155 0.392674 -0.346627 -0.237232" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0924943 0.0383408 0.001" pos="-0.230129 -0.605275 0.608132" quat="0.129502 0.150164 0.0649451 0.977989" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0480109 0.0173072 0.001" pos="-0.198003 -0.679402 0.506592" quat="-0.0375543 0.316706 -0.334903 -0.886638" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0706566 0.0232126 0.001" pos="0.143082 -0.391573 0.785191" quat="0.365118 0.362797 -0.151168 0.843928" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.10106 0.041328 0.001" pos="0.186563 -0.553888 0.588495" quat="0.892521 0.093526 0.0494575 0.43842" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.109035 0.0376996 0.001" pos="0.0985436 -0.457444 0.812164" quat="0.210962 -0.444044 -0.344304 -0.799859" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0682046 0.0205401 0.001" pos="-0.00334348 -0.41386 0.750742" quat="0.838427 0.17912 0.0148102 0.514525" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.109149 0.0415251 0.001" pos="-0.121858 -0.719593 0.628768" quat="0.6024 -0.412321 -0.12531 -0.671865" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0884354 0.0366852 0.001" pos="-0.0596347 -0.775014 0.616458" quat="0.341395 -0.0872225 -0.524874 -0.774822" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0540466 0.0178087 0.001" pos="0.187693 -0.389157 0.781431" quat="0.721269 0.0953513 -0.246618 0.640203" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0888552 0.0394617 0.001" pos="-0.16777 -0.400537 0.738074" quat="0.372321 0.0605767 -0.0798683 0.922675" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.114439 0.0360195 0.001" pos="0.22654 -0.315396 0.747627" quat="0.816094 0.028579 -0.0952897 0.569292" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0794049 0.0299217 0.001" pos="0.0967857 -0.295298 0.589429" quat="0.841876 0.410307 0.345647 0.0584885" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0879426 0.0283871 0.001" pos="-0.0540136 -0.691315 0.655826" quat="0.888698 -0.364182 -0.131579 -0.245509" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.108108 0.0481761 0.001" pos="-0.25533 -0.484649 0.397399" quat="0.209178 -0.523134 0.0726499 0.822981" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0584768 0.0253622 0.001" pos="-0.0992714 -0.529714 0.731708" quat="0.334689 -0.053106 -0.31344 -0.887084" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.101926 0.0457026 0.001" pos="0.0570767 -0.429626 0.753573" quat="0.958713 -0.0818639 -0.121013 0.243976" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0481022 0.0209327 0.001" pos="0.10496 -0.453213 0.768248" quat="-0.0329226 0.366823 0.305966 0.877919" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.118438 0.0423988 0.001" pos="-0.0560185 -0.35493 0.757942" quat="0.670211 -0.00149737 -0.11608 0.733035" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.106482 0.0431335 0.001" pos="-0.24923 -0.477735 0.402174" quat="0.407916 -0.383857 0.364879 0.743722" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0742408 0.027017 0.001" pos="0.177586 -0.71417 0.593375" quat="0.919404 0.139899 0.0813762 -0.358472" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0411212 0.015 0.001" pos="-0.0933583 -0.524921 0.713844" quat="0.643828 -0.241426 0.18692 -0.701613" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.064473 0.0285422 0.001" pos="-0.253298 -0.492918 0.574948" quat="0.293326 0.339319 -0.177709 0.875923" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.04351 0.015719 0.001" pos="-0.106663 -0.528336 0.712439" quat="0.558514 -0.0958967 0.14551 -0.810983" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.109332 0.0420909 0.001" pos="-0.0295125 -0.672237 0.649245" quat="0.885276 0.371091 -0.279466 -0.021832" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.105975 0.0354014 0.001" pos="0.0183609 -0.833873 0.552065" quat="0.849586 -0.0751215 0.00257672 -0.522067" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0570499 0.0243377 0.001" pos="0.175965 -0.520326 0.760297" quat="0.666805 0.0455834 -0.172878 -0.723469" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.114343 0.0437427 0.001" pos="0.224452 -0.318493 0.710225" quat="0.722057 0.449475 0.222333 0.476629" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0955811 0.0306847 0.001" pos="0.0962869 -0.340988 0.730864" quat="0.343335 0.331138 0.0867369 0.874612" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0977876 0.0389189 0.001" pos="-0.256797 -0.676237 0.53925" quat="0.0521572 0.0261253 -0.160534 -0.985305" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0702013 0.0311416 0.001" pos="0.218906 -0.522699 0.725579" quat="0.923604 -0.118734 0.13529 -0.338458" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0539297 0.0180199 0.001" pos="0.0892002 -0.33992 0.628349" quat="0.95119 -0.306323 0.0309389 0.0211461" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.109597 0.0363658 0.001" pos="-0.208389 -0.56308 0.639617" quat="0.370204 0.209839 -0.254978 0.868276" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0520289 0.0158741 0.001" pos="0.0445046 -0.750734 0.51756" quat="0.893874 0.133086 0.191012 -0.383133" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0987952 0.0402967 0.001" pos="0.137321 -0.517974 0.782156" quat="0.43715 -0.350715 0.0122239 -0.8281" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0853157 0.034081 0.001" pos="0.141666 -0.534592 0.774756" quat="0.541093 -0.120754 -0.124853 -0.82283" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.046606 0.015374 0.001" pos="-0.0273473 -0.314591 0.652671" quat="0.447952 0.170498 -0.411322 0.775296" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0510764 0.019561 0.001" pos="0.220523 -0.479581 0.699452" quat="0.744541 0.589933 -0.0947152 -0.297769" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0682913 0.0301566 0.001" pos="0.0816161 -0.742221 0.586046" quat="0.979339 -0.0892146 -0.147075 -0.10632" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.108304 0.0387666 0.001" pos="-0.00493292 -0.370181 0.756473" quat="0.756104 0.283668 0.11511 0.578437" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.120688 0.0369069 0.001" pos="-0.226698 -0.394732 0.60952" quat="0.550374 0.279086 -0.248649 0.746574" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0602416 0.0182603 0.001" pos="0.247939 -0.431416 0.71921" quat="0.971745 0.203524 0.087409 0.0815409" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0932267 0.0361999 0.001" pos="-0.230193 -0.614872 0.554719" quat="0.559752 -0.0489341 -0.240548 -0.791467" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0923116 0.0403347 0.001" pos="-0.28974 -0.449512 0.54354" quat="0.165 0.357535 0.551944 0.735052" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.061713 0.0261046 0.001" pos="0.253799 -0.363075 0.679301" quat="0.949199 -0.145463 0.213474 0.179697" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0781277 0.0349231 0.001" pos="-0.171638 -0.512335 0.700069" quat="0.24273 0.0145875 0.0595004 -0.968158" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.115881 0.0419934 0.001" pos="-0.21659 -0.400011 0.603524" quat="0.571156 0.250944 -0.268315 0.734041" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.107415 0.0455727 0.001" pos="-0.158027 -0.457514 0.760403" quat="0.0672399 0.153626 0.3724 0.912796" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0484529 0.0215506 0.001" pos="-0.142151 -0.716127 0.593557" quat="0.697565 -0.0350486 0.242306 -0.673396" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0616554 0.0240865 0.001" pos="0.193985 -0.378496 0.763677" quat="0.703556 0.343322 0.0231268 0.621775" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0531797 0.023569 0.001" pos="0.245453 -0.43957 0.698333" quat="0.985887 -0.0586134 0.154472 -0.0270101" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.101597 0.0395453 0.001" pos="-0.184614 -0.572591 0.670762" quat="0.377793 0.380475 -0.0403461 0.843139" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0456067 0.0184352 0.001" pos="-0.133785 -0.528651 0.702456" quat="0.515788 -0.174849 0.359747 -0.75761" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0479592 0.0155095 0.001" pos="0.0458994 -0.280112 0.678357" quat="0.854439 -0.0261091 -0.490121 0.170391" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0995537 0.0329421 0.001" pos="0.125457 -0.318618 0.783268" quat="0.240104 0.40603 0.200214 0.858722" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0626426 0.0191172 0.001" pos="-0.163969 -0.46394 0.729944" quat="0.0686555 0.0571071 0.127388 0.987825" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0537513 0.0236307 0.001" pos="-0.200271 -0.71848 0.592046" quat="0.270432 -0.34436 -0.136934 -0.888556" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.063281 0.0241592 0.001" pos="-0.194753 -0.616051 0.653004" quat="0.333244 0.21004 -0.211034 0.894593" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.102266 0.0348246 0.001" pos="0.111976 -0.492075 0.811223" quat="0.421019 -0.268728 -0.50741 -0.702185" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.114589 0.0449988 0.001" pos="0.163719 -0.588137 0.70971" quat="0.751825 -0.100434 0.0838761 -0.646249" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.106895 0.0463013 0.001" pos="-0.223565 -0.722067 0.446721" quat="0.240065 0.415864 0.196203 -0.854945" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.12492 0.05 0.001" pos="-0.167558 -0.70584 0.417117" quat="0.610399 0.155627 0.611059 -0.479374" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.118586 0.0471329 0.001" pos="-0.0780525 -0.348273 0.729171" quat="0.565491 -0.167818 -0.262959 0.763485" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0873772 0.0289487 0.001" pos="0.14949 -0.372824 0.766006" quat="0.640029 0.186572 -0.273412 0.693398" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.110057 0.0447048 0.001" pos="0.0667338 -0.526047 0.804927" quat="0.227923 -0.295606 0.0861019 -0.923718" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0556884 0.0184161 0.001" pos="0.235653 -0.444116 0.678957" quat="0.82165 0.544008 0.0854705 -0.147111" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0955886 0.0312266 0.001" pos="0.0117586 -0.496685 0.763794" quat="0.720041 -0.65372 -0.0868872 -0.215968" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0993783 0.040163 0.001" pos="0.201392 -0.556535 0.61229" quat="0.864864 0.212154 0.0956627 0.444802" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.117617 0.0449247 0.001" pos="0.171692 -0.597378 0.73786" quat="0.665 0.348469 -0.314255 -0.581023" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0891722 0.0287978 0.001" pos="0.188778 -0.589534 0.621596" quat="0.847587 0.404794 0.0860777 0.332159" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.102925 0.0392135 0.001" pos="0.108152 -0.784091 0.512675" quat="0.891904 0.295539 0.145434 -0.309859" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0447073 0.0181978 0.001" pos="0.216253 -0.425336 0.687232" quat="0.986084 0.098864 0.0743415 0.111071" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.047817 0.0160403 0.001" pos="0.124147 -0.591371 0.617287" quat="0.738268 0.195353 -0.160571 0.625312" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0859603 0.0355848 0.001" pos="-0.08318 -0.380912 0.764915" quat="0.741358 0.03678 -0.267638 0.614333" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0953796 0.0308564 0.001" pos="0.0976147 -0.758258 0.583865" quat="0.71126 0.0293444 -0.04202 -0.701058" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0728763 0.0300929 0.001" pos="-0.16371 -0.504857 0.696624" quat="0.142693 -0.138343 0.694031 -0.691969" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0613325 0.0217584 0.001" pos="-0.0995674 -0.531867 0.751943" quat="0.352285 -0.0474354 -0.316713 -0.879396" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0400677 0.0160061 0.001" pos="-0.20704 -0.550315 0.470696" quat="0.548142 0.116801 0.49675 -0.662675" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0797451 0.0239959 0.001" pos="0.156694 -0.38009 0.806137" quat="0.386534 0.459723 0.133263 0.788345" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.109943 0.0356923 0.001" pos="-0.0790719 -0.800405 0.59316" quat="0.305461 -0.150321 0.0644965 -0.93805" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.080921 0.0283095 0.001" pos="-0.0251014 -0.245639 0.563715" quat="0.490565 -0.225117 0.275393 0.795505" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0937432 0.0420578 0.001" pos="-0.0162513 -0.811709 0.480838" quat="0.671919 0.36544 0.0712023 -0.640241" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.103775 0.0452445 0.001" pos="-0.0096206 -0.578944 0.769465" quat="0.758031 0.212696 -0.429485 -0.442371" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0899964 0.0359941 0.001" pos="-0.2102 -0.719704 0.45819" quat="0.110418 0.488533 -0.075929 -0.862194" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.115088 0.0375573 0.001" pos="-0.101765 -0.602176 0.727666" quat="0.68961 -0.229671 0.12054 -0.676136" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0503584 0.0175599 0.001" pos="-0.255909 -0.478044 0.503168" quat="0.399535 -0.160121 -0.025694 0.90226" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0926902 0.0334399 0.001" pos="0.153366 -0.753715 0.595061" quat="0.795794 -0.255308 0.254163 -0.486755" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.106918 0.0434019 0.001" pos="0.109569 -0.313618 0.757235" quat="0.477484 0.0481951 -0.439849 0.759091" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.084654 0.0269947 0.001" pos="0.0055446 -0.272216 0.53819" quat="0.551306 -0.418117 0.201139 0.693386" material="leaf"/>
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
    <geom name="spare_168" type="sphere" size="0.001" pos="218 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_169" type="sphere" size="0.001" pos="219 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_170" type="sphere" size="0.001" pos="220 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_171" type="sphere" size="0.001" pos="221 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_172" type="sphere" size="0.001" pos="222 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_173" type="sphere" size="0.001" pos="223 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_174" type="sphere" size="0.001" pos="224 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_175" type="sphere" size="0.001" pos="225 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_176" type="sphere" size="0.001" pos="226 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_177" type="sphere" size="0.001" pos="227 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_178" type="sphere" size="0.001" pos="228 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_179" type="sphere" size="0.001" pos="229 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_180" type="sphere" size="0.001" pos="230 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_181" type="sphere" size="0.001" pos="231 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_182" type="sphere" size="0.001" pos="232 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_183" type="sphere" size="0.001" pos="233 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_184" type="sphere" size="0.001" pos="234 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="0.013077 -0.339357 0.5473" quat="0.987933 0.134736 -0.076381 0">
      <geom name="avocado_body" type="ellipsoid" size="0.017726 0.017726 0.0207848" pos="0 0 -0.00117636" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0165066 0.0165066 0.0204142" pos="0 0 0.00154699" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0199612 -0.0011876 4.62663e-05 0.0485232" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.0011876 4.62663e-05 0.0485232 -0.0047504 0.000185065 0.0770853" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.0047504 0.000185065 0.0770853 -0.0106884 0.000416396 0.105647" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.00947626 0.0554898 0.55114" xyaxes="-0.996604 -0.0823458 0 -0.00124869 0.0151124 0.999885" fovy="69.4"/>
  </worldbody>
</mujoco>
