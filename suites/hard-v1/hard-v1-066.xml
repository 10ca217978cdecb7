<mujoco model="hard-v1-066">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.336577" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.336577 0.00467788 -0.40087 0.607359" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.00467788 -0.40087 0.607359 0.0702141 -0.294655 0.702239" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00848528" fromto="0.00467788 -0.40087 0.607359 -0.0842286 -0.333423 0.76293" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0842286 -0.333423 0.76293 -0.0855212 -0.32035 0.774518" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.0842286 -0.333423 0.76293 -0.109104 -0.326584 0.782869" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.0842286 -0.333423 0.76293 -0.0866651 -0.320425 0.774409" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.012" fromto="0.01 -0.5 0.336577 -0.0518527 -0.51155 0.532801" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="-0.0518527 -0.51155 0.532801 -0.144004 -0.43771 0.608708" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.144004 -0.43771 0.608708 -0.18969 -0.415198 0.694313" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.144004 -0.43771 0.608708 -0.198243 -0.355618 0.642526" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.144004 -0.43771 0.608708 -0.234138 -0.404226 0.630423" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.0069282" fromto="-0.0518527 -0.51155 0.532801 -0.164189 -0.444846 0.627629" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="-0.164189 -0.444846 0.627629 -0.212507 -0.431912 0.712919" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.164189 -0.444846 0.627629 -0.193668 -0.358693 0.701151" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="-0.0518527 -0.51155 0.532801 -0.116991 -0.41224 0.636549" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.116991 -0.41224 0.636549 -0.119529 -0.345768 0.718639" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.116991 -0.41224 0.636549 -0.175936 -0.337548 0.664024" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.336577 -0.0178301 -0.603048 0.52069" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="-0.0178301 -0.603048 0.52069 -0.0793491 -0.592181 0.647854" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.0793491 -0.592181 0.647854 -0.10812 -0.620446 0.729852" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.0793491 -0.592181 0.647854 -0.113563 -0.630005 0.722089" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.0793491 -0.592181 0.647854 -0.142703 -0.566527 0.716355" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="-0.0178301 -0.603048 0.52069 -0.118088 -0.641005 0.601368" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.118088 -0.641005 0.601368 -0.194528 -0.625546 0.634747" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="-0.118088 -0.641005 0.601368 -0.167149 -0.690876 0.643048" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.118088 -0.641005 0.601368 -0.143783 -0.676649 0.677455" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="-0.0178301 -0.603048 0.52069 -0.092133 -0.590078 0.645177" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.092133 -0.590078 0.645177 -0.167218 -0.600313 0.709001" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.092133 -0.590078 0.645177 -0.122663 -0.603589 0.740705" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.012" fromto="0.01 -0.5 0.336577 0.0803638 -0.657149 0.551066" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="0.0803638 -0.657149 0.551066 0.166066 -0.676435 0.69231" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.166066 -0.676435 0.69231 0.178729 -0.692329 0.806869" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.166066 -0.676435 0.69231 0.206399 -0.654154 0.792029" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="0.0803638 -0.657149 0.551066 0.198976 -0.736579 0.643955" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.198976 -0.736579 0.643955 0.246958 -0.775064 0.730091" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.198976 -0.736579 0.643955 0.258355 -0.823358 0.686769" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="0.198976 -0.736579 0.643955 0.248723 -0.775464 0.732126" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="0.0803638 -0.657149 0.551066 0.105439 -0.792334 0.655929" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="0.105439 -0.792334 0.655929 0.0894026 -0.865566 0.75791" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.105439 -0.792334 0.655929 0.0758177 -0.885374 0.722801" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.012" fromto="0.01 -0.5 0.336577 0.108086 -0.513458 0.582286" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00848528" fromto="0.108086 -0.513458 0.582286 0.105743 -0.545664 0.746625" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="0.105743 -0.545664 0.746625 0.0795462 -0.583964 0.848084" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="0.105743 -0.545664 0.746625 0.0714244 -0.564582 0.855722" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="0.105743 -0.545664 0.746625 0.118846 -0.606355 0.832327" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00848528" fromto="0.108086 -0.513458 0.582286 0.198702 -0.59508 0.753922" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00489898" fromto="0.198702 -0.59508 0.753922 0.237978 -0.576044 0.885267" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.00489898" fromto="0.198702 -0.59508 0.753922 0.203966 -0.682976 0.887446" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.00489898" fromto="0.198702 -0.59508 0.753922 0.220974 -0.607083 0.911597" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.003" fromto="-0.117661 -0.394689 0.658224 0.0291453 -0.394352 0.66249" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0680596 0.0238776 0.001" pos="-0.20039 -0.631065 0.731946" quat="0.163877 0.0634668 -0.0814147 -0.981065" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.119947 0.05 0.001" pos="-0.229597 -0.652176 0.607573" quat="0.189162 0.297546 -0.122239 -0.927762" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0637432 0.0232753 0.001" pos="0.0850919 -0.630273 0.788426" quat="0.652863 0.131908 -0.188356 -0.721729" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.119261 0.0470846 0.001" pos="-0.245865 -0.314303 0.721152" quat="0.166305 0.020059 -0.223041 0.960309" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0478849 0.0198714 0.001" pos="0.277532 -0.585848 0.902159" quat="0.950781 -0.256307 -0.106937 0.137427" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0579475 0.0175882 0.001" pos="-0.1857 -0.338747 0.704208" quat="0.658517 0.311154 -0.450706 0.516142" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0401106 0.015 0.001" pos="0.090998 -0.816183 0.77687" quat="0.638003 0.261513 -0.415575 0.593178" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.114669 0.0379364 0.001" pos="0.233954 -0.597876 0.972275" quat="0.592326 0.51713 -0.140058 0.601756" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.046081 0.015 0.001" pos="0.188976 -0.536259 0.84926" quat="0.360583 0.325062 0.291629 0.824177" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0442296 0.018113 0.001" pos="-0.184888 -0.590473 0.686968" quat="0.168633 0.153723 -0.00512129 -0.973605" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.105504 0.0352067 0.001" pos="0.127824 -0.965413 0.710076" quat="0.68753 0.421547 -0.146069 -0.572944" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.107168 0.0472627 0.001" pos="-0.232616 -0.542304 0.761233" quat="0.466493 -0.447309 0.262997 -0.716332" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0494059 0.0199 0.001" pos="0.208279 -0.852624 0.681164" quat="0.4972 0.0458811 -0.190691 -0.845177" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.046559 0.0201272 0.001" pos="0.127134 -0.651783 0.775843" quat="0.300322 0.204601 -0.0678862 0.929159" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0755038 0.0290997 0.001" pos="0.291453 -0.66325 0.918272" quat="0.900304 -0.281554 0.0577205 -0.326877" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.121661 0.0486683 0.001" pos="0.13911 -0.35084 0.80033" quat="0.828655 0.285159 -0.478847 -0.052155" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0542126 0.0234938 0.001" pos="-0.26606 -0.443471 0.666297" quat="0.202735 -0.358693 0.18269 -0.892671" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0531595 0.0165278 0.001" pos="-0.0247363 -0.306011 0.798886" quat="0.96104 -0.143491 -0.216212 0.0952069" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0593916 0.0233995 0.001" pos="0.224223 -0.867735 0.646238" quat="0.601078 -0.0574712 0.40603 -0.685961" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0907478 0.0328502 0.001" pos="-0.00593422 -0.910076 0.74731" quat="0.182814 0.125715 -0.351324 -0.909586" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.123035 0.0456767 0.001" pos="-0.275693 -0.332663 0.538684" quat="0.119412 -0.400284 -0.10865 0.902058" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0623159 0.0219341 0.001" pos="0.277914 -0.702784 0.898271" quat="0.877274 0.456734 -0.122595 -0.0821943" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.114321 0.0393513 0.001" pos="-0.110927 -0.604176 0.835432" quat="0.689264 0.380821 -0.60375 0.123996" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.118171 0.0365066 0.001" pos="0.209082 -0.897522 0.806802" quat="0.873644 -0.43138 -0.114409 -0.193824" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.101546 0.0332765 0.001" pos="0.0663182 -0.915406 0.60953" quat="0.499729 0.362504 0.050071 -0.785082" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.109446 0.0394621 0.001" pos="-0.105495 -0.374434 0.776387" quat="0.650521 0.644286 -0.130018 0.380543" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0538321 0.0220575 0.001" pos="0.176192 -0.785182 0.725989" quat="0.319928 -0.255169 -0.233837 -0.881961" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.117693 0.0476332 0.001" pos="-0.036895 -0.729351 0.735808" quat="0.925678 -0.214204 -0.178339 -0.255799" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0705027 0.0231131 0.001" pos="-0.248234 -0.663749 0.643326" quat="0.158784 0.0249345 0.14311 0.976568" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.105636 0.0379549 0.001" pos="-0.191243 -0.464319 0.677347" quat="0.537555 -0.0209698 0.250435 0.804908" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.115146 0.05 0.001" pos="0.255021 -0.796419 0.849608" quat="0.802807 0.227385 0.0232443 -0.550687" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0797153 0.0252926 0.001" pos="0.184186 -0.52756 0.947564" quat="0.540975 0.114636 -0.17852 0.81384" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0569442 0.021482 0.001" pos="0.125391 -0.637952 0.860712" quat="0.892614 -0.147838 -0.0279358 -0.424975" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.106206 0.0394288 0.001" pos="-0.0922407 -0.53667 0.822133" quat="0.823679 -0.167331 -0.540282 0.0406164" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0663839 0.0259546 0.001" pos="0.0524229 -0.318978 0.769379" quat="0.373469 -0.55436 -0.340079 -0.661477" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0860434 0.0365604 0.001" pos="0.262618 -0.700278 0.7963" quat="0.710635 0.2685 -0.239166 0.604736" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0942949 0.03667 0.001" pos="-0.190082 -0.777271 0.580156" quat="0.601961 0.180922 0.257382 -0.733938" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0849167 0.0305223 0.001" pos="0.215544 -0.598533 0.927623" quat="0.688717 0.302503 -0.333344 0.568368" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0767059 0.0292713 0.001" pos="0.114381 -0.667776 0.846806" quat="0.820414 0.108404 -0.0888099 -0.554331" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0839397 0.0302548 0.001" pos="-0.253765 -0.704381 0.642809" quat="0.422509 -0.148755 0.209583 -0.869157" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.100906 0.0424924 0.001" pos="-0.204839 -0.566329 0.745963" quat="0.283712 0.115245 -0.0728632 0.949166" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.088895 0.0280644 0.001" pos="-0.156346 -0.695046 0.728654" quat="0.554851 -0.392702 0.192228 -0.707795" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.083428 0.0356885 0.001" pos="-0.0384073 -0.607428 0.770111" quat="0.782621 -0.452439 -0.39179 -0.171185" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0522554 0.0192637 0.001" pos="0.237586 -0.882573 0.662571" quat="0.564383 -0.164511 0.503346 -0.633286" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0773927 0.0329715 0.001" pos="0.0599234 -0.661368 0.806758" quat="0.589821 0.0977792 0.00755643 -0.801556" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0875957 0.0283999 0.001" pos="-0.157212 -0.406384 0.782295" quat="0.312031 -0.464587 -0.0944722 -0.823329" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.102614 0.0450187 0.001" pos="0.151556 -0.370373 0.673186" quat="0.992131 0.00381234 -0.0780475 -0.097832" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0816663 0.0331248 0.001" pos="-0.167424 -0.760612 0.58255" quat="0.627032 0.214061 0.169233 -0.729636" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0934779 0.0414481 0.001" pos="0.335197 -0.734709 0.689295" quat="0.910083 -0.392487 -0.00347532 0.13301" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0856632 0.0328071 0.001" pos="0.131401 -0.288137 0.626926" quat="0.865057 0.3884 0.307882 0.0776563" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0939343 0.0359817 0.001" pos="0.167222 -0.585097 0.796748" quat="0.677494 -0.123522 -0.402847 0.602875" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0871064 0.0293657 0.001" pos="0.256902 -0.701869 0.923868" quat="0.798568 -0.195502 0.0632552 -0.565745" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.091285 0.0336383 0.001" pos="-0.0476077 -0.669921 0.706791" quat="0.839394 0.439647 -0.301653 0.105517" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.107938 0.0386742 0.001" pos="-0.0324588 -0.575485 0.815688" quat="0.888653 0.13422 -0.353696 0.259192" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0792128 0.0264312 0.001" pos="0.139641 -0.599735 0.821722" quat="0.302072 0.286086 0.10918 0.902766" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0759757 0.0266375 0.001" pos="-0.189474 -0.343585 0.720884" quat="0.387922 0.576315 -0.181537 0.696004" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0667437 0.0269545 0.001" pos="0.28883 -0.63743 0.891813" quat="0.883711 0.212324 -0.191079 -0.370758" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0989258 0.0299016 0.001" pos="0.182254 -0.853003 0.816828" quat="0.948702 0.0385207 -0.311005 0.041919" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0425165 0.015 0.001" pos="-0.239778 -0.412942 0.669905" quat="-0.0209487 -0.130673 -0.467648 0.873952" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0467602 0.0163301 0.001" pos="-0.145862 -0.337849 0.620154" quat="0.835681 -0.170666 -0.0362899 0.520763" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0460225 0.0205929 0.001" pos="0.174769 -0.623538 0.822796" quat="0.9084 -0.375739 0.0927112 -0.15822" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0689782 0.0233606 0.001" pos="0.0625263 -0.236259 0.647799" quat="0.708889 -0.0758491 0.277974 0.64378" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0889697 0.0270895 0.001" pos="-0.274993 -0.40983 0.541445" quat="-0.000743573 -0.45406 -0.0217477 0.890705" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0915118 0.0341601 0.001" pos="0.114905 -0.597439 0.894431" quat="-0.0955114 0.179639 0.560792 0.802571" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.048723 0.0174847 0.001" pos="0.269055 -0.664225 0.786248" quat="0.789676 -0.606663 0.0844639 -0.0351806" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0557308 0.0206721 0.001" pos="0.271721 -0.687097 0.904719" quat="0.977954 -0.152065 -0.13012 -0.0595835" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0531754 0.0218355 0.001" pos="-0.136397 -0.330452 0.709721" quat="0.932166 0.162008 -0.0793501 0.313884" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.094034 0.0385525 0.001" pos="0.137928 -0.602297 0.852891" quat="0.558935 -0.0222022 -0.406281 0.722519" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.120245 0.05 0.001" pos="-0.218674 -0.249694 0.625092" quat="0.430869 -0.471067 -0.168489 0.751039" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0694923 0.0289772 0.001" pos="0.0598582 -0.922527 0.652725" quat="0.589773 -0.104675 0.615111 -0.512689" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0703634 0.0251128 0.001" pos="0.233563 -0.747037 0.844504" quat="0.811102 0.13984 0.0855275 -0.561466" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0761071 0.0337245 0.001" pos="0.314969 -0.828884 0.699596" quat="0.808435 0.458252 0.0115564 -0.369194" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0432755 0.0186642 0.001" pos="0.0132614 -0.564999 0.852126" quat="0.0162513 0.026483 0.421132 -0.906467" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0696999 0.0313579 0.001" pos="-0.203168 -0.332437 0.688511" quat="0.609421 -0.205075 -0.21285 0.735693" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0845467 0.0291715 0.001" pos="-0.138459 -0.287421 0.667928" quat="0.870047 -0.0536324 0.112387 0.476982" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0945903 0.0402818 0.001" pos="0.154077 -0.688153 0.942621" quat="0.410722 -0.161533 0.00827419 -0.897299" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0782437 0.0311564 0.001" pos="-0.0525524 -0.248569 0.728103" quat="0.791367 -0.219109 0.132253 0.555193" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0591312 0.0253495 0.001" pos="-0.177887 -0.569395 0.631685" quat="0.190398 -0.227902 0.0829884 0.951274" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0937974 0.0282289 0.001" pos="0.17346 -0.31922 0.714882" quat="0.974642 -0.187921 -0.0546693 -0.108489" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0554623 0.019374 0.001" pos="-0.185448 -0.368157 0.696824" quat="0.0812225 0.129511 -0.0521633 0.986868" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.097547 0.0427492 0.001" pos="-0.187593 -0.508113 0.754093" quat="0.650825 -0.267633 -0.164469 -0.691194" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.124382 0.0499976 0.001" pos="0.352854 -0.812603 0.655659" quat="0.942462 0.218473 0.12554 -0.219717" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0547495 0.0208532 0.001" pos="-0.14829 -0.6397 0.759434" quat="0.61588 -0.462167 -0.188677 -0.609504" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.102617 0.0388341 0.001" pos="0.330108 -0.647841 0.89909" quat="0.802552 -0.497558 0.117425 -0.307504" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0723823 0.0314219 0.001" pos="0.284328 -0.83844 0.688398" quat="0.787712 0.364936 -0.0243668 -0.49572" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0452716 0.0195086 0.001" pos="-0.20637 -0.324571 0.616166" quat="0.131957 -0.442997 -0.0767455 0.883431" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.121471 0.05 0.001" pos="-0.176682 -0.727286 0.688303" quat="0.480451 -0.00355273 0.216592 -0.849848" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0851885 0.0376842 0.001" pos="-0.201826 -0.510731 0.721819" quat="0.52506 0.10638 -0.0159919 0.844239" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0671122 0.0242295 0.001" pos="0.251403 -0.533477 0.905488" quat="0.772725 -0.33422 -0.346305 0.413844" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0507432 0.0211582 0.001" pos="-0.188343 -0.653889 0.684247" quat="0.48631 0.128106 0.0083846 -0.864304" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.121415 0.0428391 0.001" pos="0.25689 -0.441337 0.895532" quat="0.702057 0.27647 0.193375 0.627125" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0860402 0.0277336 0.001" pos="-0.248222 -0.522285 0.7406" quat="0.455209 -0.340662 0.278391 -0.774101" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.101379 0.0385418 0.001" pos="-0.300219 -0.460393 0.562651" quat="0.309481 0.207113 0.290729 -0.881364" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.068078 0.0239564 0.001" pos="-0.250829 -0.652321 0.581555" quat="0.178777 0.332111 0.0246669 -0.925814" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.113163 0.0491089 0.001" pos="0.0629023 -0.255998 0.574015" quat="0.612153 -0.496646 -0.035733 0.614276" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0470823 0.0180881 0.001" pos="-0.0899199 -0.67057 0.700077" quat="0.920026 0.207656 -0.326801 0.0602745" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.113868 0.0437406 0.001" pos="0.159801 -0.741992 0.806257" quat="0.144419 0.45339 -0.109227 0.872726" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0466717 0.015 0.001" pos="-0.171264 -0.685734 0.703657" quat="0.119799 0.667442 -0.079069 0.730697" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0691752 0.0263852 0.001" pos="-0.173985 -0.579554 0.751912" quat="0.374833 -0.0243551 -0.522339 0.765552" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0776689 0.0269464 0.001" pos="-0.138868 -0.765053 0.60642" quat="0.734666 0.198812 0.008685 -0.648586" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0437975 0.0179268 0.001" pos="0.121356 -0.920375 0.727027" quat="0.902797 0.25461 -0.146812 -0.313971" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0434146 0.0185083 0.001" pos="0.0946914 -0.346528 0.644567" quat="0.975285 0.203837 0.0852279 -0.00242501" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0697618 0.0264056 0.001" pos="0.0998069 -0.717704 0.794514" quat="0.141039 -0.198495 0.244254 -0.938641" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0801616 0.0254086 0.001" pos="-0.121827 -0.346015 0.858749" quat="0.349362 -0.439028 -0.310013 -0.767524" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.097931 0.0315787 0.001" pos="-0.226209 -0.392751 0.801266" quat="-0.0156548 -0.591451 0.246292 -0.767646" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0724107 0.0269685 0.001" pos="-0.0384074 -0.334769 0.749281" quat="0.963473 0.189061 -0.162841 0.0972551" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0589084 0.0196884 0.001" pos="0.0979353 -0.90029 0.648421" quat="0.592054 0.44772 -0.0323793 -0.669306" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0894682 0.0400833 0.001" pos="0.188911 -0.511573 0.919402" quat="0.605475 -0.0214468 -0.327309 0.725126" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.120247 0.0369156 0.001" pos="-0.129698 -0.48772 0.78706" quat="0.839066 -0.0228715 -0.438374 -0.321361" material="leaf"/>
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
    <body name="avocado" pos="0.0399734 -0.383303 0.567732" quat="0.991273 -0.028756 -0.128648 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0196064 0.0196064 0.0242462" pos="0 0 -0.00474642" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0154843 0.0154843 0.0227508" pos="0 0 0.00624187" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0269927 0.00151295 -0.00183474 0.0491939" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00151295 -0.00183474 0.0491939 0.00605181 -0.00733895 0.0713952" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00605181 -0.00733895 0.0713952 0.0136166 -0.0165126 0.0935964" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0656967 0.00326602 0.584865" xyaxes="-0.997793 0.0663956 0 -0.00293337 -0.0440826 0.999024" fovy="69.4"/>
  </worldbody>
</mujoco>
