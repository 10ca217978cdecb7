<mujoco model="hard-v1-089">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.246032" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.246032 0.0669353 -0.446198 0.500671" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0669353 -0.446198 0.500671 0.0506056 -0.321377 0.612817" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.0069282" fromto="0.0669353 -0.446198 0.500671 0.0556057 -0.334071 0.665738" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.0069282" fromto="0.0669353 -0.446198 0.500671 0.0556255 -0.446519 0.681124" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.0556255 -0.446519 0.681124 0.0240425 -0.389377 0.794826" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="0.0556255 -0.446519 0.681124 0.103903 -0.414443 0.792397" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.0556255 -0.446519 0.681124 0.082176 -0.451198 0.789927" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.246032 -0.0719319 -0.540858 0.406188" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0719319 -0.540858 0.406188 -0.185419 -0.537518 0.450453" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.185419 -0.537518 0.450453 -0.263413 -0.489847 0.456722" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.185419 -0.537518 0.450453 -0.250383 -0.501471 0.510302" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.0069282" fromto="-0.0719319 -0.540858 0.406188 -0.175635 -0.555234 0.453359" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.175635 -0.555234 0.453359 -0.258689 -0.533307 0.462672" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="-0.175635 -0.555234 0.453359 -0.227837 -0.58148 0.490168" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.175635 -0.555234 0.453359 -0.240936 -0.58721 0.478478" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="-0.0719319 -0.540858 0.406188 -0.0639957 -0.518088 0.5177" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.0639957 -0.518088 0.5177 -0.066757 -0.471465 0.569665" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.0639957 -0.518088 0.5177 -0.0936329 -0.513004 0.594045" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.012" fromto="0.01 -0.5 0.246032 0.0737716 -0.584235 0.396942" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="0.0737716 -0.584235 0.396942 0.202294 -0.62962 0.445888" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.202294 -0.62962 0.445888 0.273792 -0.665809 0.521448" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.202294 -0.62962 0.445888 0.289165 -0.650373 0.427299" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="0.0737716 -0.584235 0.396942 0.166923 -0.638249 0.447175" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.166923 -0.638249 0.447175 0.242185 -0.635122 0.455718" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.166923 -0.638249 0.447175 0.249587 -0.666383 0.442529" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.0737716 -0.584235 0.396942 0.156651 -0.541982 0.505603" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.156651 -0.541982 0.505603 0.232034 -0.483423 0.54762" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.156651 -0.541982 0.505603 0.240844 -0.541162 0.545951" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.003" fromto="0.0578335 -0.446456 0.645894 -0.0467172 -0.384251 0.639452" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.118051 0.037922 0.001" pos="-0.238919 -0.532262 0.639232" quat="0.725049 0.131855 -0.674952 -0.0368468" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.092528 0.0331743 0.001" pos="-0.0705945 -0.371222 0.755811" quat="0.156657 -0.0306449 0.176074 0.971348" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.098385 0.0432512 0.001" pos="-0.329617 -0.574185 0.498341" quat="0.294551 0.0649785 -0.212426 -0.929458" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.106788 0.0424156 0.001" pos="0.307762 -0.583106 0.343914" quat="0.801173 -0.293399 0.315765 0.415128" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0860748 0.0265546 0.001" pos="-0.211648 -0.563587 0.57852" quat="0.215838 0.668724 -0.156541 0.694058" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.073392 0.0290335 0.001" pos="-0.0192325 -0.290047 0.655322" quat="0.247197 -0.119856 -0.278434 0.920327" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0539731 0.0224398 0.001" pos="0.307971 -0.710066 0.484262" quat="0.868085 0.179868 0.175367 -0.428162" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.113539 0.0441495 0.001" pos="0.239589 -0.606316 0.618225" quat="0.302407 0.594003 -0.0547876 0.743443" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0943749 0.0373067 0.001" pos="-0.00923211 -0.492424 0.660497" quat="0.940597 0.0333216 -0.31902 0.111328" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0463233 0.0176543 0.001" pos="0.281401 -0.502717 0.522055" quat="0.961794 0.157234 0.164444 -0.152278" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.11631 0.0466769 0.001" pos="0.292649 -0.562752 0.36385" quat="0.644794 -0.562567 0.091037 0.509383" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0512533 0.0158784 0.001" pos="-0.106786 -0.57312 0.552444" quat="0.463854 -0.190537 0.194184 -0.843106" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.110242 0.0472342 0.001" pos="0.270768 -0.473487 0.435733" quat="0.869603 -0.22492 0.346031 0.271042" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0954734 0.0333055 0.001" pos="-0.240378 -0.393138 0.452627" quat="0.684319 0.185004 0.198139 0.676921" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0833089 0.0339345 0.001" pos="0.33154 -0.602584 0.354161" quat="0.850333 -0.0704833 0.414356 0.316663" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0789533 0.0287332 0.001" pos="0.00124124 -0.469889 0.832206" quat="-0.0759529 -0.259177 0.605631 -0.748511" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.114798 0.0346088 0.001" pos="0.1116 -0.221433 0.633722" quat="0.740416 -0.409246 -0.120517 0.519401" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.089709 0.0270456 0.001" pos="0.00670396 -0.298668 0.752222" quat="0.625376 0.0648752 0.27469 0.72749" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0560888 0.0198576 0.001" pos="0.072885 -0.284406 0.559047" quat="0.772913 -0.195738 0.155052 0.58331" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.108865 0.0441439 0.001" pos="-0.254466 -0.675857 0.402397" quat="0.486076 0.365937 -0.0248602 -0.793223" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0438764 0.0154128 0.001" pos="0.217831 -0.427597 0.548213" quat="0.620631 0.118204 0.119984 0.7658" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0777037 0.0302801 0.001" pos="-0.0257978 -0.449407 0.844889" quat="0.238809 -0.417319 0.305526 -0.821869" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0866222 0.0303766 0.001" pos="0.0113486 -0.28957 0.577599" quat="0.505184 -0.0846214 0.143364 0.846803" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0698119 0.0230264 0.001" pos="-0.223833 -0.430171 0.546035" quat="0.754602 0.281361 -0.0693407 0.58873" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0515366 0.0212235 0.001" pos="0.295222 -0.626991 0.372054" quat="0.732974 0.377582 0.558367 -0.0916909" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0587677 0.0253227 0.001" pos="-0.198852 -0.642713 0.490383" quat="0.742518 0.0542497 -0.183882 -0.641804" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.056615 0.0211652 0.001" pos="-0.270253 -0.585342 0.436693" quat="-0.0584493 0.333614 -0.366968 -0.866383" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0661717 0.0294355 0.001" pos="0.0824669 -0.277927 0.556122" quat="0.820425 0.0638137 0.303244 0.480494" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0576394 0.0198825 0.001" pos="-0.28549 -0.545618 0.465629" quat="0.195167 0.121084 0.00123642 -0.973266" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0429103 0.0166108 0.001" pos="0.239569 -0.55317 0.48603" quat="0.903346 -0.175797 0.389654 -0.0350791" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.107812 0.0370215 0.001" pos="-0.0944821 -0.397648 0.784097" quat="0.00135853 -0.0181212 0.0736048 -0.997122" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.112667 0.0359954 0.001" pos="0.153306 -0.411745 0.680181" quat="0.923236 0.111165 -0.355419 -0.094634" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0923167 0.0411838 0.001" pos="0.0916789 -0.348412 0.811894" quat="0.728383 0.150646 -0.0531226 0.66629" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.123496 0.0394937 0.001" pos="-0.336172 -0.573615 0.440629" quat="0.164471 0.157062 -0.163529 -0.959968" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0952125 0.0295323 0.001" pos="0.0454091 -0.282399 0.553559" quat="0.636377 0.159431 0.421963 0.625742" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0644939 0.0283335 0.001" pos="-0.209915 -0.648407 0.526461" quat="0.689581 -0.350105 -0.0243681 -0.633491" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0407823 0.0182379 0.001" pos="0.261439 -0.684574 0.480205" quat="0.732279 0.514598 -0.446044 0.000237643" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0937953 0.0410112 0.001" pos="-0.187606 -0.475319 0.562843" quat="0.163328 -0.103402 -0.213279 0.957676" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0941855 0.0390594 0.001" pos="-0.0493839 -0.328928 0.695271" quat="0.0552782 0.127117 -0.233284 0.962478" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.085484 0.0301247 0.001" pos="-0.23083 -0.641923 0.551314" quat="0.545666 -0.419847 -0.176766 -0.703372" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0961246 0.0368124 0.001" pos="0.139922 -0.507631 0.841052" quat="0.679172 -0.448095 0.0592112 -0.5783" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.102681 0.0397339 0.001" pos="0.0150613 -0.365722 0.825535" quat="0.47848 0.0500329 -0.375545 0.792161" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0850688 0.0351246 0.001" pos="0.00444117 -0.29441 0.770112" quat="0.614706 0.155555 0.37238 0.677696" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0617586 0.025318 0.001" pos="-0.300399 -0.546127 0.399522" quat="0.151252 0.45324 0.106738 -0.871954" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0918981 0.0338357 0.001" pos="0.106752 -0.257117 0.619657" quat="0.808145 -0.281705 -0.0352994 0.51604" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0648371 0.0246355 0.001" pos="0.0766208 -0.260793 0.642017" quat="0.794445 0.0216595 0.202596 0.572138" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0521394 0.017993 0.001" pos="0.280888 -0.575712 0.50661" quat="0.745785 -0.518011 0.415083 -0.0563513" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0651869 0.0257979 0.001" pos="0.292746 -0.50176 0.499223" quat="0.873661 -0.245663 0.235789 0.34752" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.12464 0.05 0.001" pos="-0.0406434 -0.467238 0.849896" quat="0.00613328 -0.259239 0.203973 -0.944009" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0896609 0.0317036 0.001" pos="-0.0421431 -0.296866 0.669592" quat="0.1763 0.0440386 0.138755 0.973512" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0507102 0.018847 0.001" pos="0.260606 -0.674232 0.489392" quat="0.828363 0.384709 -0.406961 0.0140494" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.122267 0.0368047 0.001" pos="-0.0675357 -0.31587 0.732364" quat="0.285341 -0.234894 -0.302276 0.878655" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0540618 0.0235296 0.001" pos="0.113689 -0.330543 0.60558" quat="0.896147 0.297767 0.120067 0.306332" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.116303 0.0381602 0.001" pos="-0.00197611 -0.370641 0.850502" quat="0.389768 0.166222 -0.216751 0.879472" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0814586 0.0252182 0.001" pos="0.315981 -0.610084 0.400977" quat="0.877179 -0.273336 0.12932 0.372989" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.113773 0.0485748 0.001" pos="0.341686 -0.541649 0.534577" quat="0.897129 -0.388522 0.114238 -0.176522" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0981046 0.0331221 0.001" pos="-0.172775 -0.454673 0.560763" quat="0.145872 0.0731976 0.15379 0.974532" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0812943 0.0286872 0.001" pos="0.229542 -0.683546 0.358777" quat="0.698629 0.388365 0.386021 -0.460519" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0909325 0.0385308 0.001" pos="-0.0397822 -0.461137 0.827768" quat="0.364724 -0.207046 -0.143021 -0.896467" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.123859 0.0393813 0.001" pos="0.276505 -0.390894 0.454119" quat="0.812091 -0.0252465 0.401437 0.422752" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.080642 0.0284636 0.001" pos="-0.0178829 -0.345882 0.667136" quat="-0.00530096 -0.367022 0.211754 -0.905774" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.070402 0.0290426 0.001" pos="0.0856161 -0.534639 0.805529" quat="0.696946 -0.192322 0.0440089 -0.68945" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0521701 0.0227146 0.001" pos="-0.265912 -0.473169 0.396992" quat="0.442079 -0.400375 0.313816 0.738773" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.057384 0.0204239 0.001" pos="-0.28923 -0.54853 0.51604" quat="0.224927 0.340307 0.195696 0.891797" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0886511 0.0292131 0.001" pos="-0.0441675 -0.469356 0.753789" quat="0.262103 -0.0641251 -0.376052 -0.886439" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.102239 0.0365932 0.001" pos="0.290315 -0.617925 0.353443" quat="0.848799 -0.139558 0.481738 0.167309" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0967666 0.0324262 0.001" pos="0.0701467 -0.34655 0.827286" quat="0.606342 0.28024 0.0669212 0.741172" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0827161 0.0333191 0.001" pos="0.165092 -0.357224 0.747996" quat="0.926986 -0.0527119 0.103002 0.356805" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.050405 0.0195887 0.001" pos="-0.213557 -0.631204 0.530186" quat="0.722509 -0.295213 -0.17863 -0.599101" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.113616 0.0365296 0.001" pos="-0.267369 -0.601918 0.568003" quat="0.316281 -0.465394 0.146216 -0.813631" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0822934 0.0345663 0.001" pos="-0.307439 -0.588568 0.407474" quat="-0.228591 0.325548 -0.541493 -0.740642" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.123225 0.0447044 0.001" pos="0.0206408 -0.488059 0.88831" quat="0.570706 -0.394539 -0.144741 -0.705467" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0426791 0.015 0.001" pos="0.267534 -0.679523 0.473616" quat="0.87082 -0.141902 -0.111293 -0.45733" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0449207 0.017688 0.001" pos="-0.251297 -0.541729 0.547037" quat="0.529878 -0.332096 -0.304276 -0.71858" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.106469 0.0405479 0.001" pos="0.202999 -0.438691 0.790288" quat="0.969762 0.23854 0.0108678 0.050414" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0528963 0.0200944 0.001" pos="0.0931913 -0.331741 0.660385" quat="0.898311 0.0193647 -0.438373 -0.0221605" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0954765 0.0325595 0.001" pos="0.121077 -0.305538 0.785334" quat="0.755286 0.0852466 0.114519 0.639658" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0704092 0.0276657 0.001" pos="0.287395 -0.727543 0.485612" quat="0.853672 0.0790419 -0.331048 -0.394213" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0803041 0.0241901 0.001" pos="-0.324237 -0.598454 0.440787" quat="0.36588 0.13658 -0.0307544 -0.920072" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0610162 0.021745 0.001" pos="-0.269984 -0.485254 0.410998" quat="0.559103 -0.161219 0.383661 0.717089" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0929607 0.0403338 0.001" pos="-0.0161741 -0.276519 0.548026" quat="0.34306 -0.239437 -0.0716051 0.905457" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.103793 0.0340907 0.001" pos="-0.028183 -0.36992 0.669928" quat="0.159243 -0.356481 -0.172608 -0.904306" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0671638 0.0206785 0.001" pos="0.268279 -0.439404 0.488463" quat="0.830873 0.173819 0.479723 0.222043" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0577046 0.0199252 0.001" pos="0.286387 -0.714401 0.482852" quat="0.768119 -0.403821 -0.105771 -0.485525" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0508662 0.0184128 0.001" pos="0.0664157 -0.335886 0.675089" quat="0.596913 -0.513529 -0.36388 -0.497569" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0849995 0.028793 0.001" pos="-0.0261269 -0.298839 0.559932" quat="0.296781 -0.0901924 0.139565 0.940377" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0635695 0.0191187 0.001" pos="0.0888895 -0.342273 0.672213" quat="0.854224 -0.0741877 -0.499512 -0.123632" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0568719 0.0176536 0.001" pos="-0.297833 -0.462163 0.513418" quat="0.360681 0.361183 -0.279021 0.81339" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0916378 0.0286367 0.001" pos="0.0974532 -0.313902 0.811735" quat="0.918744 -0.0107093 -0.0907721 0.384129" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.123913 0.043767 0.001" pos="0.178346 -0.360619 0.705757" quat="0.931816 -0.25798 -0.237195 -0.0943583" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0630586 0.0270046 0.001" pos="-0.260579 -0.649643 0.43594" quat="0.594967 0.142102 0.281378 -0.739356" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.118408 0.0499628 0.001" pos="0.334608 -0.548834 0.409426" quat="0.853656 0.354023 0.245807 0.292434" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.102828 0.0325075 0.001" pos="0.099829 -0.317529 0.73671" quat="0.771488 0.394962 0.220231 0.447558" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0537739 0.022111 0.001" pos="0.0835832 -0.417376 0.648735" quat="0.766433 -0.283066 -0.351526 -0.457038" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0625308 0.0266821 0.001" pos="0.106325 -0.27639 0.655178" quat="0.905693 0.082533 0.111696 0.400541" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0607052 0.0196938 0.001" pos="0.153895 -0.468368 0.80624" quat="0.764694 -0.504067 0.108999 -0.386367" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.120194 0.05 0.001" pos="0.281637 -0.648207 0.305416" quat="0.776106 -0.149193 0.607432 0.0801668" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0670366 0.0216255 0.001" pos="0.259471 -0.565709 0.468184" quat="0.858948 0.0530784 -0.0752002 0.503722" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.115649 0.0407272 0.001" pos="0.105725 -0.372969 0.70455" quat="0.745346 -0.375123 -0.437865 -0.334687" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0821248 0.0292125 0.001" pos="-0.092088 -0.608094 0.561606" quat="0.52217 -0.344601 0.235661 -0.743675" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0653818 0.0233719 0.001" pos="-0.278614 -0.449354 0.390229" quat="0.330779 -0.530574 -0.00491749 0.780418" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0765139 0.0257608 0.001" pos="-0.293327 -0.458932 0.37595" quat="-0.035546 -0.579047 -0.33722 0.741434" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0814776 0.0347851 0.001" pos="0.324811 -0.579709 0.431896" quat="0.934128 0.111714 0.060287 0.333603" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.119489 0.0405135 0.001" pos="-0.309736 -0.453918 0.554044" quat="0.534525 0.0795475 -0.543779 0.642075" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0867983 0.0385405 0.001" pos="0.0182394 -0.253969 0.549069" quat="0.552996 -0.163255 0.228156 0.78453" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0624901 0.0233161 0.001" pos="0.260326 -0.733899 0.497042" quat="0.704491 0.180411 -0.123027 -0.675284" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0912395 0.0368916 0.001" pos="-0.189537 -0.468163 0.576876" quat="0.707654 0.419915 -0.297845 0.483927" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0756205 0.025016 0.001" pos="-0.307577 -0.530543 0.494567" quat="0.319426 0.112768 0.0329044 0.940302" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.121369 0.0385501 0.001" pos="0.259192 -0.421148 0.437866" quat="0.824271 0.111449 0.466496 0.300894" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0941251 0.0294453 0.001" pos="0.0595476 -0.232249 0.627931" quat="0.719414 -0.00612704 0.225728 0.656851" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.118783 0.0378851 0.001" pos="0.309653 -0.553619 0.535648" quat="0.746322 0.449914 -0.113745 0.47712" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0585416 0.0230708 0.001" pos="0.269294 -0.633544 0.390461" quat="0.818797 0.268422 0.486751 -0.143511" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0653112 0.0247702 0.001" pos="0.270754 -0.673016 0.499627" quat="0.906867 0.150404 -0.388899 -0.0610664" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0590023 0.0215893 0.001" pos="-0.281282 -0.508312 0.399711" quat="0.400613 -0.371417 0.337423 0.766619" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0872043 0.0348595 0.001" pos="0.174977 -0.490191 0.783451" quat="0.978783 0.0600692 -0.0115734 -0.195554" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.05547 0.0217351 0.001" pos="0.0705755 -0.35863 0.75568" quat="0.631047 0.0459819 -0.0304496 0.773781" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.105361 0.0360346 0.001" pos="0.150662 -0.260307 0.662555" quat="0.945817 0.0175565 0.0199868 0.323608" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0609593 0.0211042 0.001" pos="0.102556 -0.392708 0.777715" quat="0.961097 0.0203338 -0.226703 0.156475" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0568563 0.0183885 0.001" pos="0.274028 -0.654413 0.510644" quat="0.817502 -0.341224 -0.348388 -0.306404" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.123822 0.043255 0.001" pos="0.251775 -0.376448 0.464956" quat="0.765961 0.0460776 0.405687 0.496587" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0804675 0.0316133 0.001" pos="0.251095 -0.552713 0.442109" quat="0.856171 0.0176824 0.0690716 0.51175" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0757612 0.0302448 0.001" pos="-0.0229308 -0.451431 0.837325" quat="0.392955 -0.277187 -0.0707756 -0.873925" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0838255 0.0265903 0.001" pos="0.0281665 -0.36891 0.827576" quat="0.26346 0.281742 0.0307979 0.922096" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0524893 0.0179246 0.001" pos="0.230385 -0.463179 0.485478" quat="0.799547 -0.219066 0.309048 0.466074" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.121497 0.05 0.001" pos="-0.260546 -0.356444 0.468465" quat="0.700315 0.0690037 0.00682306 0.710458" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.122428 0.0418304 0.001" pos="0.358428 -0.677816 0.509667" quat="0.948607 0.0011335 -0.28273 -0.142153" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0940528 0.0401476 0.001" pos="-0.123969 -0.522405 0.637195" quat="0.270252 -0.400376 -0.178668 -0.85717" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.119283 0.0361335 0.001" pos="0.209189 -0.492976 0.795538" quat="0.900681 -0.315221 0.0430758 -0.295895" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0566922 0.0189831 0.001" pos="0.157696 -0.459454 0.797416" quat="0.856128 0.397469 -0.203941 -0.259753" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0423595 0.018933 0.001" pos="0.130134 -0.462037 0.80347" quat="0.850481 -0.186802 -0.0873179 -0.483904" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0913834 0.0346858 0.001" pos="-0.27353 -0.504912 0.360499" quat="0.081638 -0.50453 0.047538 0.85821" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.113209 0.0370692 0.001" pos="-0.0631389 -0.469935 0.826565" quat="0.327973 -0.168565 -0.171566 -0.913556" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0546444 0.0213382 0.001" pos="-0.034699 -0.35456 0.781132" quat="0.228532 -0.161395 -0.228369 0.932509" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0575333 0.0185495 0.001" pos="0.268883 -0.536219 0.528873" quat="0.893513 0.394634 -0.0696657 -0.202595" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0484734 0.0174741 0.001" pos="-0.25849 -0.59337 0.539164" quat="0.109084 -0.591459 -0.0648287 -0.796288" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.137432 -0.343712 0.3" quat="0.962409 0 0 -0.271603" material="board"/>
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
    <body name="avocado" pos="-0.0274319 -0.383712 0.535765" quat="0.999069 0.0326495 -0.0281945 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0196524 0.0196524 0.0252215" pos="0 0 -0.00960707" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0126906 0.0126906 0.0221946" pos="0 0 0.012634" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0328286 -0.00149025 0.000695755 0.0566933" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00149025 0.000695755 0.0566933 -0.005961 0.00278302 0.080558" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.005961 0.00278302 0.080558 -0.0134123 0.0062618 0.104423" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0425286 -0.0493985 0.557802" xyaxes="-0.998982 -0.0451111 0 0.00296417 -0.0656412 0.997839" fovy="69.4"/>
  </worldbody>
</mujoco>
