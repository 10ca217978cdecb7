<mujoco model="hard-v2-084">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.345409" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.345409 -0.102472 -0.502428 0.586723" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.102472 -0.502428 0.586723 -0.23503 -0.42715 0.719445" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.23503 -0.42715 0.719445 -0.269103 -0.379013 0.795071" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.23503 -0.42715 0.719445 -0.269591 -0.376205 0.788805" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.102472 -0.502428 0.586723 -0.152226 -0.513266 0.780271" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="-0.152226 -0.513266 0.780271 -0.128924 -0.500574 0.902567" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.152226 -0.513266 0.780271 -0.179543 -0.452909 0.886539" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.345409 0.00744217 -0.609538 0.511965" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00848528" fromto="0.00744217 -0.609538 0.511965 0.0783977 -0.634198 0.646131" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.006" fromto="0.0783977 -0.634198 0.646131 0.0864915 -0.661842 0.742292" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.006" fromto="0.0783977 -0.634198 0.646131 0.120617 -0.59544 0.75213" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00848528" fromto="0.00744217 -0.609538 0.511965 -0.0409344 -0.712771 0.557225" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="-0.0409344 -0.712771 0.557225 -0.0918737 -0.779008 0.565908" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.0409344 -0.712771 0.557225 -0.0658572 -0.784143 0.553891" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.0409344 -0.712771 0.557225 -0.097692 -0.78535 0.569031" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.012" fromto="0.01 -0.5 0.345409 0.0755496 -0.479599 0.525809" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.0755496 -0.479599 0.525809 0.106999 -0.39034 0.60764" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.106999 -0.39034 0.60764 0.134675 -0.318915 0.628336" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.106999 -0.39034 0.60764 0.149298 -0.361665 0.676405" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.106999 -0.39034 0.60764 0.103857 -0.324495 0.649721" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.0755496 -0.479599 0.525809 0.110438 -0.387132 0.630549" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.110438 -0.387132 0.630549 0.110282 -0.352169 0.725187" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.110438 -0.387132 0.630549 0.110577 -0.312814 0.677225" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.110438 -0.387132 0.630549 0.0920738 -0.335909 0.7172" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.0755496 -0.479599 0.525809 0.0683656 -0.445919 0.64428" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.0683656 -0.445919 0.64428 0.0556307 -0.446682 0.718896" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.0683656 -0.445919 0.64428 0.106185 -0.429523 0.710834" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.003" fromto="0.058597 -0.446504 0.701516 -0.0565154 -0.427297 0.682066" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0444841 0.0171645 0.001" pos="-0.0741637 -0.502019 0.881099" quat="0.986957 -0.158866 -0.0255356 0.00512364" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0862411 0.0271911 0.001" pos="-0.00691721 -0.340171 0.723256" quat="-0.0168335 -0.0612017 0.284179 -0.956668" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.107591 0.0368294 0.001" pos="-0.34171 -0.292515 0.747375" quat="0.325988 -0.312401 -0.229551 0.862232" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0667623 0.0280125 0.001" pos="0.113926 -0.300383 0.626145" quat="0.610932 0.305646 0.339666 0.646506" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0468728 0.0165358 0.001" pos="-0.12664 -0.428001 0.902837" quat="0.928949 0.238501 -0.106597 0.262313" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0987102 0.0349889 0.001" pos="-0.113585 -0.396037 0.859814" quat="0.778235 0.0853067 0.00305942 0.622144" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0617286 0.0240633 0.001" pos="-0.10941 -0.435276 0.856613" quat="0.789562 -0.260573 -0.216059 0.511871" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0620537 0.0200884 0.001" pos="-0.082764 -0.779198 0.486061" quat="0.143828 0.555846 -0.043129 -0.817612" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0851768 0.0259042 0.001" pos="0.0250468 -0.326998 0.70114" quat="0.118015 0.299186 -0.183606 0.928897" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0667203 0.0207355 0.001" pos="0.208562 -0.37769 0.623686" quat="0.988971 -0.0748314 0.127646 -0.0065005" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.122349 0.0433748 0.001" pos="-0.0708995 -0.620379 0.863272" quat="0.813731 0.315129 -0.298036 -0.386925" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0401039 0.015 0.001" pos="0.0764272 -0.580717 0.779447" quat="0.156545 0.295116 -0.00816011 0.942515" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0944479 0.035281 0.001" pos="0.0168847 -0.285404 0.661813" quat="0.259947 -0.243874 -0.367336 0.859079" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.116575 0.0441297 0.001" pos="0.207845 -0.686601 0.758449" quat="0.921174 0.15384 -0.187917 -0.30407" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0909312 0.0341641 0.001" pos="0.179938 -0.304111 0.756816" quat="0.900152 -0.130812 -0.415208 -0.0147077" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0784841 0.024874 0.001" pos="0.0249261 -0.2817 0.698083" quat="0.181584 0.0944515 -0.108379 0.972811" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0923728 0.0340835 0.001" pos="0.103681 -0.326117 0.700964" quat="0.719532 -0.100722 -0.12733 0.675216" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0973875 0.0347782 0.001" pos="0.0601183 -0.248373 0.601982" quat="0.438977 -0.0560243 0.106554 0.890397" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0671162 0.0206839 0.001" pos="-0.209393 -0.378642 0.846684" quat="0.916803 -0.025949 -0.397667 0.0256773" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0893193 0.0341938 0.001" pos="-0.167602 -0.731368 0.56961" quat="0.0339006 0.0606642 0.426041 0.902031" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.042389 0.0163288 0.001" pos="0.204961 -0.368122 0.66402" quat="0.909339 -0.397581 0.122322 -0.00838112" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0838602 0.0346762 0.001" pos="0.046306 -0.372956 0.762641" quat="0.452479 0.0706596 -0.514815 0.724732" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0684859 0.0207618 0.001" pos="0.0472063 -0.303139 0.711575" quat="0.306979 -0.166883 -0.471062 0.809947" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.048281 0.0154852 0.001" pos="-0.165024 -0.500911 0.918231" quat="0.658364 0.379888 -0.644863 -0.0799613" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0645629 0.0195829 0.001" pos="0.146874 -0.41689 0.731746" quat="0.705012 -0.00593297 -0.517603 -0.484779" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.118333 0.0426479 0.001" pos="0.0569551 -0.318095 0.75413" quat="0.585559 0.4026 0.231235 0.664503" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0524364 0.0234351 0.001" pos="-0.129338 -0.765491 0.518533" quat="0.0753797 0.352329 0.140707 -0.922163" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.042074 0.015144 0.001" pos="0.129836 -0.403172 0.734142" quat="0.785241 -0.23313 -0.214505 -0.53201" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.120497 0.0478622 0.001" pos="-0.0735802 -0.83778 0.649598" quat="0.384618 -0.519566 0.118558 -0.753701" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.124258 0.0417402 0.001" pos="0.211697 -0.614681 0.767096" quat="0.976316 -0.0282642 -0.149776 0.153546" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0987811 0.0308055 0.001" pos="-0.169828 -0.397666 0.9287" quat="0.5569 0.100563 -0.0577009 0.822448" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0483572 0.0192964 0.001" pos="-0.295774 -0.327491 0.75915" quat="0.385342 -0.371065 -0.216538 0.81666" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0574475 0.02455 0.001" pos="-0.236158 -0.495262 0.869854" quat="0.159509 -0.133808 -0.0672347 -0.975773" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0765981 0.0264895 0.001" pos="0.179099 -0.301991 0.616804" quat="0.86548 0.113766 0.244806 0.421985" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.112616 0.0366733 0.001" pos="-0.211309 -0.766582 0.522703" quat="0.0938454 -0.152465 0.264034 0.947752" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.120797 0.05 0.001" pos="-0.0646227 -0.397159 0.836535" quat="0.839271 0.28832 0.124783 0.443762" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.075226 0.0282707 0.001" pos="-0.0746214 -0.856973 0.613308" quat="0.761607 0.174031 -0.430294 -0.452233" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0525856 0.0173994 0.001" pos="-0.317613 -0.356638 0.7495" quat="0.207993 -0.221297 -0.114869 0.945818" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0984833 0.0297301 0.001" pos="0.128909 -0.53191 0.740005" quat="0.802104 -0.0315078 -0.235788 -0.54776" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.072401 0.029107 0.001" pos="-0.135093 -0.765162 0.624649" quat="0.0324869 -0.38069 0.0885681 -0.919878" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0890045 0.0281077 0.001" pos="0.20669 -0.314026 0.694413" quat="0.864691 -0.343915 -0.361537 -0.0576395" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.107251 0.0339457 0.001" pos="-0.0800466 -0.389395 0.907592" quat="0.921341 -0.223529 -0.189612 0.255367" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.103898 0.0417807 0.001" pos="0.0186365 -0.245483 0.644642" quat="0.242799 -0.233277 -0.302547 0.891682" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.106089 0.0452998 0.001" pos="0.0713844 -0.771982 0.702705" quat="0.609046 0.281273 -0.289442 -0.682768" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0747794 0.0300521 0.001" pos="0.16955 -0.298364 0.739822" quat="0.932736 0.242494 -0.0826871 0.2537" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0877746 0.027692 0.001" pos="-0.0833247 -0.412776 0.88848" quat="0.859748 0.0371809 -0.0124693 0.509211" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.116531 0.0431644 0.001" pos="-0.113851 -0.864668 0.643919" quat="0.497196 -0.259777 -0.280622 -0.778822" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0816926 0.0312427 0.001" pos="-0.197887 -0.435429 0.883151" quat="0.4272 0.0944004 -0.159365 0.884981" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0640055 0.0220551 0.001" pos="-0.192249 -0.526292 0.90385" quat="0.577435 -0.156488 -0.420324 -0.682208" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0658022 0.0224807 0.001" pos="0.171697 -0.286231 0.658054" quat="0.799069 -0.0101522 0.134652 0.58588" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0919969 0.0319306 0.001" pos="0.0585329 -0.258078 0.645325" quat="0.370208 0.197582 0.194315 0.886651" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0850712 0.0371419 0.001" pos="-0.130892 -0.597232 0.907451" quat="0.720265 0.0232027 -0.266934 -0.639864" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0794064 0.0265748 0.001" pos="-0.116703 -0.800442 0.640772" quat="0.305581 -0.452134 -0.107306 -0.831072" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.123019 0.0430747 0.001" pos="0.151717 -0.531245 0.770528" quat="0.889605 0.238102 -0.282209 -0.268828" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.100041 0.0372715 0.001" pos="0.123144 -0.317592 0.702705" quat="0.715074 -0.275032 -0.216038 0.605272" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0479991 0.0159264 0.001" pos="-0.194992 -0.495719 0.928786" quat="0.550243 -0.264079 -0.290094 -0.737116" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.118729 0.0421632 0.001" pos="0.00387528 -0.55459 0.782078" quat="0.261176 0.22589 -0.165458 0.923788" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.051119 0.0158293 0.001" pos="0.0517565 -0.295611 0.702042" quat="0.169175 0.163001 -0.191051 0.953053" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.117084 0.0458571 0.001" pos="0.228536 -0.296863 0.735443" quat="0.93758 -0.261842 -0.114901 0.197939" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0509695 0.0188555 0.001" pos="-0.0518414 -0.817717 0.548674" quat="0.790826 -0.234741 0.283781 -0.488834" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0598799 0.0218347 0.001" pos="0.0594992 -0.394786 0.75796" quat="0.403338 0.159936 -0.477122 0.76426" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.105021 0.0352442 0.001" pos="0.0561071 -0.228569 0.636693" quat="0.414488 0.0298492 -0.0185048 0.909377" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0634898 0.0198465 0.001" pos="-0.056411 -0.513066 0.880454" quat="0.90972 0.409266 -0.0556478 -0.0425869" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0723547 0.0277441 0.001" pos="-0.257675 -0.29269 0.76613" quat="0.746178 0.106864 0.260339 0.603342" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0909691 0.0350965 0.001" pos="0.102467 -0.25613 0.688821" quat="0.56879 -0.373385 -0.328859 0.654915" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0982431 0.0441096 0.001" pos="0.139621 -0.291817 0.526138" quat="0.76337 0.0440687 0.549036 0.337468" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.120502 0.05 0.001" pos="0.0435051 -0.364094 0.744947" quat="0.141007 0.420329 -0.175965 0.878906" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0988713 0.0379311 0.001" pos="0.0210728 -0.251875 0.646512" quat="0.31713 -0.0803046 0.159776 0.931371" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0596744 0.0197584 0.001" pos="-0.190972 -0.465758 0.914946" quat="0.27828 0.161999 -0.111596 0.94014" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0739877 0.0252862 0.001" pos="-0.132436 -0.806763 0.636941" quat="0.0741122 -0.502643 0.223705 -0.831754" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0502454 0.0210145 0.001" pos="0.16008 -0.303973 0.636315" quat="0.949766 0.154749 0.0819524 0.259385" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0547604 0.0215539 0.001" pos="-0.331159 -0.374868 0.769589" quat="0.0880474 -0.0952368 0.0346499 0.990948" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0835901 0.032932 0.001" pos="0.115155 -0.520068 0.731845" quat="0.872075 -0.151098 -0.122007 -0.449187" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0876895 0.0295427 0.001" pos="-0.22505 -0.408317 0.883081" quat="0.840708 -0.0877656 -0.486699 -0.220526" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0417281 0.0164014 0.001" pos="0.126114 -0.280708 0.587287" quat="0.59395 -0.267891 0.29368 0.699435" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.087292 0.0298088 0.001" pos="0.116947 -0.296349 0.712846" quat="0.464388 0.49113 -0.21365 0.705328" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0989009 0.0367567 0.001" pos="0.0554537 -0.434763 0.773425" quat="0.499648 -0.0977489 -0.411243 -0.756093" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.049027 0.0213962 0.001" pos="-0.0790981 -0.804961 0.494809" quat="0.557194 0.293485 0.527905 -0.569839" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.101922 0.045617 0.001" pos="0.0905231 -0.554469 0.71862" quat="0.786279 -0.0789654 -0.122576 -0.600421" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0526684 0.0166231 0.001" pos="0.0843288 -0.541455 0.750232" quat="0.492979 -0.172526 -0.436395 0.732643" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.074245 0.0263345 0.001" pos="0.182701 -0.450698 0.676848" quat="0.990203 0.00661777 0.0994744 -0.0977705" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.112891 0.035689 0.001" pos="-0.00674826 -0.503848 0.879975" quat="0.879311 -0.475563 -0.0219831 -0.0130108" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0930245 0.031014 0.001" pos="-0.35304 -0.341239 0.745279" quat="0.259704 -0.113765 0.211944 0.935249" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.112997 0.0496787 0.001" pos="0.10594 -0.442091 0.772074" quat="0.607246 -0.38434 -0.230795 -0.655949" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0810166 0.0299358 0.001" pos="0.100892 -0.52847 0.714048" quat="0.814475 -0.202199 -0.061037 -0.54039" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0635781 0.0218177 0.001" pos="0.0887351 -0.653948 0.784835" quat="0.31384 -0.508847 0.135574 -0.790063" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.082659 0.0362908 0.001" pos="-0.230025 -0.300336 0.751121" quat="0.8039 -0.0075414 0.0940444 0.587233" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0874892 0.0301837 0.001" pos="0.172509 -0.505679 0.722603" quat="0.911412 -0.00378927 -0.0750677 -0.404572" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.112125 0.0390249 0.001" pos="0.0928683 -0.785233 0.724587" quat="0.658979 0.307768 -0.260972 -0.634759" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.116117 0.048449 0.001" pos="0.13875 -0.232088 0.670878" quat="0.682873 0.0182234 0.033972 0.729519" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.10867 0.039336 0.001" pos="-0.0104695 -0.49458 0.88275" quat="0.986614 -0.157823 -0.0269588 0.0309597" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0930851 0.0399431 0.001" pos="0.193809 -0.27199 0.639492" quat="0.846599 -0.050811 0.145378 0.509464" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0880004 0.0315227 0.001" pos="0.0933722 -0.357049 0.752818" quat="0.826557 0.00377018 -0.196818 0.527307" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0861287 0.0353801 0.001" pos="-0.284005 -0.4461 0.864249" quat="0.563072 -0.299054 -0.31138 -0.70467" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0762114 0.0230642 0.001" pos="-0.276761 -0.294177 0.764525" quat="0.659543 -0.131911 0.0880161 0.734749" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0881045 0.0316849 0.001" pos="0.170815 -0.278581 0.699368" quat="0.817821 0.433057 0.144292 0.350445" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0865942 0.0310595 0.001" pos="-0.191803 -0.76861 0.580989" quat="0.06182 0.0661282 -0.146957 0.984992" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.103449 0.0453286 0.001" pos="-0.0858175 -0.792763 0.446633" quat="0.216267 0.572227 0.0273748 -0.790592" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0712021 0.0318389 0.001" pos="0.18286 -0.293014 0.565103" quat="0.880059 0.145231 0.427403 0.147415" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.042832 0.015 0.001" pos="-0.209926 -0.406769 0.869437" quat="0.469486 -0.129991 0.073993 0.870178" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.120764 0.0467801 0.001" pos="-0.0170979 -0.368445 0.766155" quat="0.0453181 -0.169706 0.0625225 -0.982465" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.109874 0.0470808 0.001" pos="0.22636 -0.422693 0.677592" quat="0.988333 -0.0661839 0.132226 0.0365217" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0650282 0.0247897 0.001" pos="0.168211 -0.281918 0.565798" quat="0.827924 0.155126 0.50647 0.184296" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0450962 0.0197881 0.001" pos="0.0936478 -0.332017 0.705614" quat="0.289859 -0.573614 -0.316821 -0.697548" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.112571 0.0391819 0.001" pos="0.213796 -0.672643 0.72799" quat="0.963169 -0.0639051 -0.0584262 -0.254575" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0754242 0.0235898 0.001" pos="0.197456 -0.35465 0.706147" quat="0.848113 0.512218 -0.0645212 0.119053" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0723322 0.0219293 0.001" pos="0.219997 -0.308948 0.619749" quat="0.995801 -0.0385315 0.0431641 0.070936" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0967414 0.0308452 0.001" pos="-0.351444 -0.431383 0.841165" quat="0.167267 -0.325208 0.307355 -0.878519" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0622997 0.0189463 0.001" pos="-0.0903958 -0.832037 0.607334" quat="0.429307 -0.390383 -0.0656143 -0.811783" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0987821 0.0362771 0.001" pos="0.133123 -0.429183 0.76655" quat="0.235875 -0.610972 0.204784 -0.72742" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.11272 0.0495725 0.001" pos="-0.336131 -0.285234 0.742204" quat="0.446031 -0.183019 0.0803814 0.87241" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.119132 0.05 0.001" pos="0.022918 -0.253563 0.606404" quat="0.3186 -0.268171 -0.125957 0.900396" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0632964 0.0282457 0.001" pos="-0.1675 -0.769981 0.547828" quat="0.0170785 -0.128932 -0.321482 0.937941" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.124723 0.0409987 0.001" pos="0.243296 -0.365967 0.746578" quat="0.987276 0.0339289 -0.154478 -0.0164848" material="leaf"/>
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
    <body name="avocado" pos="-0.0147996 -0.389601 0.570809" quat="0.991135 0.0885356 -0.0990605 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0201812 0.0201812 0.0238483" pos="0 0 -0.00273034" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0175188 0.0175188 0.022988" pos="0 0 0.00359059" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0245786 -0.00204323 -0.00187204 0.0570977" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00204323 -0.00187204 0.0570977 -0.0081729 -0.00748817 0.0896167" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.0081729 -0.00748817 0.0896167 -0.018389 -0.0168484 0.122136" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.00586707 -0.0592321 0.53947" xyaxes="-0.998769 0.0496013 0 0.00676286 0.136177 0.990661" fovy="69.4"/>
  </worldbody>
</mujoco>
