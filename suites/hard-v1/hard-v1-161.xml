<mujoco model="hard-v1-161">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.299525" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.299525 -0.092987 -0.605586 0.541253" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.092987 -0.605586 0.541253 -0.122116 -0.669658 0.752215" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.122116 -0.669658 0.752215 -0.195995 -0.717541 0.870758" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.122116 -0.669658 0.752215 -0.211511 -0.679127 0.881717" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.122116 -0.669658 0.752215 -0.168735 -0.735516 0.86828" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.092987 -0.605586 0.541253 -0.239921 -0.645574 0.622744" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.239921 -0.645574 0.622744 -0.310354 -0.708143 0.698138" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.239921 -0.645574 0.622744 -0.299013 -0.680561 0.709465" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.092987 -0.605586 0.541253 -0.206338 -0.54438 0.720389" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.206338 -0.54438 0.720389 -0.314298 -0.53724 0.814315" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.206338 -0.54438 0.720389 -0.228332 -0.456389 0.832192" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.206338 -0.54438 0.720389 -0.346504 -0.515459 0.815069" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.299525 0.149102 -0.59008 0.507" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.149102 -0.59008 0.507 0.237031 -0.579927 0.694341" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.237031 -0.579927 0.694341 0.314085 -0.627618 0.780063" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.237031 -0.579927 0.694341 0.340796 -0.61213 0.803854" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.149102 -0.59008 0.507 0.288017 -0.645284 0.589914" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.288017 -0.645284 0.589914 0.374785 -0.729542 0.618343" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.288017 -0.645284 0.589914 0.368252 -0.707062 0.636265" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="0.149102 -0.59008 0.507 0.231991 -0.725213 0.642241" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.231991 -0.725213 0.642241 0.331286 -0.743688 0.758068" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.231991 -0.725213 0.642241 0.259841 -0.762014 0.775272" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.231991 -0.725213 0.642241 0.33078 -0.75696 0.757694" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.299525 0.0213377 -0.393534 0.540173" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.0213377 -0.393534 0.540173 0.0996081 -0.344708 0.7124" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.0996081 -0.344708 0.7124 0.100098 -0.339398 0.723516" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.0996081 -0.344708 0.7124 0.116909 -0.343826 0.728893" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="0.0213377 -0.393534 0.540173 0.0745394 -0.310858 0.651242" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.0213377 -0.393534 0.540173 -0.0262196 -0.321812 0.690092" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.003" fromto="0.0996081 -0.344708 0.7124 0.0264335 -0.380839 0.630407" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0929623 0.0409057 0.001" pos="-0.220152 -0.665148 0.932002" quat="0.2772 0.43016 0.222935 0.829712" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.118135 0.0488079 0.001" pos="0.406407 -0.720771 0.763637" quat="0.848288 -0.163751 0.261165 -0.430565" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.102934 0.0397878 0.001" pos="-0.266416 -0.631196 0.85391" quat="0.308242 0.134513 0.17568 0.925219" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0404566 0.0174011 0.001" pos="-0.326007 -0.640309 0.677868" quat="0.256991 -0.0400042 -0.119823 0.958122" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.10144 0.0361187 0.001" pos="-0.166516 -0.575709 0.888506" quat="0.729044 -0.0669297 -0.402841 0.549304" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.107779 0.043477 0.001" pos="0.365671 -0.70014 0.627679" quat="0.97126 -0.0972058 0.15616 0.151063" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0797139 0.0269364 0.001" pos="-0.249156 -0.658939 0.809859" quat="0.197154 0.0343982 0.332167 0.921744" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0912711 0.0347094 0.001" pos="-0.430155 -0.557574 0.764845" quat="0.268604 0.185148 0.251668 -0.911172" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.045269 0.0186319 0.001" pos="0.29416 -0.712776 0.754596" quat="0.923629 0.00717468 -0.165485 0.345648" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.123323 0.0403995 0.001" pos="-0.0359537 -0.712474 0.885906" quat="0.869416 0.345829 -0.34701 0.0640546" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.055995 0.0199819 0.001" pos="0.290055 -0.700108 0.776314" quat="0.690219 0.525681 0.0858648 0.489781" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0735599 0.02261 0.001" pos="-0.163096 -0.701908 0.952285" quat="0.872394 0.110811 -0.467873 -0.0880063" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.103382 0.0367757 0.001" pos="0.273915 -0.784084 0.855666" quat="0.00626259 -0.52268 0.21755 -0.82428" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0960444 0.0414695 0.001" pos="-0.265194 -0.756344 0.82599" quat="0.169825 0.060115 0.302998 -0.935809" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0628743 0.0207587 0.001" pos="-0.372974 -0.668213 0.68956" quat="0.0343487 -0.141934 -0.315817 0.937515" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0705573 0.0266042 0.001" pos="0.328498 -0.770029 0.657925" quat="0.604925 -0.0502992 -0.242579 -0.756763" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0700468 0.0300306 0.001" pos="-0.0977368 -0.677707 0.873537" quat="0.876732 0.000596212 -0.457549 0.148287" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0538053 0.0199367 0.001" pos="0.31637 -0.704243 0.812436" quat="0.431506 0.453223 -0.103602 0.773084" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0441462 0.0194177 0.001" pos="0.35051 -0.78263 0.706668" quat="0.927569 0.0149941 0.215914 -0.304584" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0433049 0.0156833 0.001" pos="-0.271527 -0.67201 0.760168" quat="0.857585 0.0159274 -0.505263 0.094888" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0546575 0.0165665 0.001" pos="0.313994 -0.722924 0.754017" quat="0.970048 -0.0324832 -0.112503 0.212825" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0653643 0.0221245 0.001" pos="0.283322 -0.693538 0.814221" quat="0.538992 -0.134503 -0.19242 -0.808932" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.10918 0.0414048 0.001" pos="0.487333 -0.694895 0.657754" quat="0.938801 0.267987 -0.117074 0.182016" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.108044 0.0329203 0.001" pos="-0.24376 -0.715 0.787325" quat="0.818744 -0.127222 -0.520552 -0.206152" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0752025 0.0281367 0.001" pos="-0.302219 -0.790441 0.668666" quat="0.686396 0.212212 -0.0220416 -0.695227" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0601981 0.0269423 0.001" pos="-0.216757 -0.785923 0.850496" quat="0.546032 0.226399 -0.120781 -0.797499" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0833224 0.027592 0.001" pos="-0.360805 -0.630684 0.686726" quat="0.265371 0.112204 -0.0236726 0.957302" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.110047 0.0419379 0.001" pos="-0.269677 -0.625156 0.911655" quat="0.257236 0.373108 0.466273 0.759743" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0443722 0.015 0.001" pos="-0.36947 -0.462416 0.801499" quat="0.492928 -0.252231 -0.183755 0.81218" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0567236 0.0230851 0.001" pos="0.302312 -0.661981 0.706585" quat="0.818236 -0.16913 0.335074 -0.435442" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0673924 0.0204692 0.001" pos="0.365532 -0.818042 0.748731" quat="0.820356 -0.186649 0.184651 -0.508018" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0627337 0.0240096 0.001" pos="0.394649 -0.741381 0.549392" quat="0.843354 0.12396 0.447805 -0.269925" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0660842 0.0242436 0.001" pos="0.0127226 -0.380992 0.656854" quat="0.311406 -0.469053 -0.256195 -0.785735" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0945384 0.0402056 0.001" pos="-0.256482 -0.78322 0.813575" quat="0.358642 0.209927 -0.0333417 -0.908953" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0799396 0.0256446 0.001" pos="0.33291 -0.517703 0.786888" quat="0.803472 0.250537 -0.0493071 0.537804" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0883449 0.0336113 0.001" pos="-0.21819 -0.778813 0.897802" quat="0.636231 -0.20152 0.0620065 -0.742129" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0917566 0.0399144 0.001" pos="-0.431455 -0.526267 0.751323" quat="0.0916146 0.306165 0.116072 -0.940424" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.086465 0.03867 0.001" pos="0.41748 -0.74325 0.711264" quat="0.924838 0.319395 0.206364 -0.00867604" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.102813 0.0344743 0.001" pos="0.448582 -0.664953 0.577546" quat="0.920051 -0.350121 0.0715465 0.160631" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0753635 0.0262244 0.001" pos="-0.225003 -0.640924 0.792403" quat="0.246372 0.0629621 0.211072 0.943814" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.105744 0.0408324 0.001" pos="-0.174077 -0.540204 0.885031" quat="0.787083 -0.253133 -0.424824 -0.368712" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0623097 0.0234983 0.001" pos="0.282671 -0.670337 0.740613" quat="0.609341 0.392379 -0.0215228 0.688679" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0562374 0.0201557 0.001" pos="-0.351181 -0.597736 0.810847" quat="0.442641 -0.200714 0.398117 -0.778001" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0663021 0.0241765 0.001" pos="-0.263601 -0.646813 0.768926" quat="0.787151 0.227418 -0.447723 0.358077" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.102983 0.0458337 0.001" pos="-0.396486 -0.413956 0.781618" quat="0.520052 -0.133153 0.0570678 0.84176" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.106691 0.0418751 0.001" pos="-0.401351 -0.469212 0.763299" quat="0.20978 -0.31355 -0.30683 0.873804" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.107068 0.0346201 0.001" pos="0.361867 -0.828401 0.766098" quat="0.957932 -0.0164604 0.0440908 -0.28311" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.107861 0.0407677 0.001" pos="-0.346094 -0.451404 0.824754" quat="0.0757932 0.0374378 -0.0210651 0.996198" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.107496 0.045903 0.001" pos="-0.274125 -0.353747 0.783478" quat="0.540365 -0.145231 0.148839 0.815328" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.118229 0.0425142 0.001" pos="-0.138932 -0.661563 0.992052" quat="0.780683 0.403634 -0.38408 0.283013" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0682654 0.0208503 0.001" pos="0.137662 -0.356699 0.659964" quat="0.965124 0.009972 -0.169921 -0.198906" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0460225 0.019087 0.001" pos="-0.296901 -0.731287 0.678757" quat="0.600642 -0.205645 0.371672 -0.677347" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.107653 0.0410435 0.001" pos="0.163598 -0.376243 0.692633" quat="0.888465 -0.312122 -0.137868 -0.306924" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.107585 0.041785 0.001" pos="0.345444 -0.709653 0.734198" quat="0.790924 -0.253365 0.284676 -0.478754" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.121351 0.05 0.001" pos="0.31808 -0.805218 0.685854" quat="0.569434 -0.306214 -0.100575 -0.756216" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.106658 0.0354797 0.001" pos="0.427413 -0.597872 0.747312" quat="0.982392 0.0258813 0.140199 0.120752" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.11647 0.0354457 0.001" pos="-0.355604 -0.458219 0.842387" quat="0.0102095 0.0859203 0.197783 0.97642" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0400836 0.0172199 0.001" pos="-0.281201 -0.59074 0.786887" quat="0.524135 0.277019 -0.57059 -0.568305" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.121481 0.0461747 0.001" pos="0.299705 -0.71247 0.886742" quat="0.584229 -0.0902188 -0.412762 -0.692939" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.11758 0.046852 0.001" pos="-0.104688 -0.282307 0.580236" quat="0.303168 -0.136789 -0.0304016 0.942578" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0709234 0.0311874 0.001" pos="0.134478 -0.367567 0.624876" quat="0.975651 -0.130881 -0.0789101 -0.157315" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0778586 0.0331971 0.001" pos="0.402914 -0.722103 0.557039" quat="0.842309 0.305595 0.312211 -0.315675" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.100982 0.0319219 0.001" pos="-0.406119 -0.530794 0.746834" quat="-0.0708543 -0.274341 -0.338767 0.897192" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0645757 0.0221426 0.001" pos="-0.179071 -0.748254 0.883962" quat="0.70971 -0.255178 -0.060385 -0.653873" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0818503 0.0324586 0.001" pos="-0.270181 -0.449799 0.786622" quat="0.620903 0.150451 -0.0313103 0.768676" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0449335 0.0161331 0.001" pos="0.122699 -0.395741 0.758274" quat="0.740336 0.0145839 -0.342478 -0.578272" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0773369 0.0298316 0.001" pos="-0.145763 -0.450874 0.861645" quat="0.95367 0.150948 -0.225854 0.129303" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0496345 0.0196621 0.001" pos="-0.352663 -0.644593 0.71183" quat="0.271789 -0.10538 -0.403594 0.867259" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0663918 0.0215631 0.001" pos="-0.286904 -0.713179 0.775915" quat="0.735323 -0.321492 -0.53006 -0.273824" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0631622 0.0218307 0.001" pos="0.312616 -0.815383 0.748956" quat="0.72313 -0.0717632 -0.0897363 -0.681088" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0419594 0.0154732 0.001" pos="-0.270448 -0.588255 0.801065" quat="0.665232 -0.0344021 -0.368649 -0.648368" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0896743 0.0356393 0.001" pos="0.160097 -0.267557 0.611486" quat="0.94695 0.133312 0.215573 0.19759" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.112269 0.0452279 0.001" pos="-0.178849 -0.84351 0.876695" quat="0.750316 0.0662084 -0.0885973 -0.651761" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0527572 0.0220327 0.001" pos="-0.27857 -0.467705 0.792218" quat="0.657006 -0.198632 -0.458999 0.564099" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0469179 0.015 0.001" pos="-0.0825339 -0.309078 0.673135" quat="0.113973 -0.103147 -0.259473 0.953438" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.101025 0.038367 0.001" pos="0.328614 -0.531415 0.823775" quat="0.810462 -0.146675 -0.45305 0.34115" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.121773 0.0490629 0.001" pos="-0.306707 -0.736597 0.810126" quat="0.243638 0.131997 0.109868 -0.95454" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0712971 0.0215881 0.001" pos="-0.372466 -0.57656 0.769195" quat="0.308921 0.106668 0.390966 -0.860427" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.122171 0.0476259 0.001" pos="0.242659 -0.653163 0.8706" quat="0.315776 -0.452545 -0.132739 -0.823328" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0616854 0.0272812 0.001" pos="0.406753 -0.607975 0.766881" quat="0.945641 -0.229206 0.217848 0.0759622" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0436182 0.017036 0.001" pos="0.250258 -0.703443 0.772992" quat="0.689896 0.0579246 -0.341118 0.635867" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.120862 0.0439068 0.001" pos="-0.257225 -0.577983 0.872772" quat="0.312638 -0.495293 -0.0168285 -0.810345" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0643879 0.0204353 0.001" pos="-0.158287 -0.430871 0.859486" quat="0.931005 0.272741 -0.12347 0.208799" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0745539 0.0299692 0.001" pos="0.384087 -0.581089 0.761904" quat="0.894952 -0.377218 -0.0500311 0.23295" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.106185 0.033051 0.001" pos="0.368833 -0.819536 0.591152" quat="0.529582 0.471107 -0.238952 -0.663705" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.107386 0.0472015 0.001" pos="0.280112 -0.752208 0.868998" quat="-0.280092 0.463192 0.465386 0.700299" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.109324 0.0336828 0.001" pos="0.204314 -0.421387 0.68934" quat="0.896789 0.239134 0.0693332 -0.365757" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0415827 0.0171318 0.001" pos="0.363062 -0.642702 0.632521" quat="0.923596 0.17461 -0.177664 0.291405" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0938492 0.0408254 0.001" pos="0.29136 -0.662541 0.881057" quat="0.549928 -0.0846867 -0.632242 -0.539145" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0507584 0.0221434 0.001" pos="-0.120245 -0.720922 0.903686" quat="0.76351 0.492871 -0.317357 0.270951" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0736599 0.0324501 0.001" pos="-0.300488 -0.732038 0.600855" quat="0.486565 0.236667 0.146403 -0.828136" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.103965 0.0372088 0.001" pos="-0.363545 -0.620556 0.774826" quat="0.410207 -0.149252 0.325812 -0.83863" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.104378 0.0428492 0.001" pos="-0.21276 -0.34619 0.789009" quat="0.743983 -0.108217 0.149702 0.642159" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.105921 0.034894 0.001" pos="-0.302321 -0.532364 0.871053" quat="0.142582 -0.378344 0.168057 -0.899046" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.109413 0.0440969 0.001" pos="-0.292216 -0.729712 0.861296" quat="0.00651109 -0.0274758 -0.491018 0.870692" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0445916 0.0172938 0.001" pos="0.000245873 -0.33547 0.621487" quat="0.224636 0.282127 -0.0762613 0.929584" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0721248 0.02505 0.001" pos="0.333799 -0.679727 0.679307" quat="0.935082 -0.043292 0.0162308 0.351403" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.123849 0.0381134 0.001" pos="0.199328 -0.643907 0.797764" quat="0.50867 0.25973 -0.162663 0.804572" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.121524 0.0425142 0.001" pos="-0.344595 -0.628292 0.8638" quat="0.550736 -0.209399 -0.225042 -0.776014" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.05618 0.016865 0.001" pos="-0.259642 -0.45 0.750309" quat="0.391432 -0.218429 -0.0560878 0.892146" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.100926 0.0449533 0.001" pos="-0.251817 -0.736047 0.786556" quat="0.830871 -0.145974 -0.464135 -0.270042" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.122569 0.0498031 0.001" pos="-0.390359 -0.747845 0.638737" quat="0.336397 0.119043 0.270317 -0.894201" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0767274 0.0248229 0.001" pos="-0.348965 -0.746685 0.672988" quat="0.387155 0.251432 -0.11319 -0.879818" material="leaf"/>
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
    <geom name="spare_185" type="sphere" size="0.001" pos="235 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_186" type="sphere" size="0.001" pos="236 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_187" type="sphere" size="0.001" pos="237 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="0.0352402 -0.348669 0.54529" quat="0.993653 0.108992 -0.027814 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0182925 0.0182925 0.022455" pos="0 0 -0.006489" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0130258 0.0130258 0.0204106" pos="0 0 0.00853348" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.026944 -0.000432572 -0.00143502 0.0481018" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000432572 -0.00143502 0.0481018 -0.00173029 -0.00574008 0.0692595" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00173029 -0.00574008 0.0692595 -0.00389315 -0.0129152 0.0904172" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0484335 -0.0400954 0.545585" xyaxes="-0.999087 0.0427168 0 -4.07551e-05 -0.000953205 1" fovy="69.4"/>
  </worldbody>
</mujoco>
