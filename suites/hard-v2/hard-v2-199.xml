<mujoco model="hard-v2-199">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.273357" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.273357 0.0191391 -0.464057 0.454154" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0191391 -0.464057 0.454154 0.00626686 -0.355634 0.52351" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.00626686 -0.355634 0.52351 0.0324432 -0.26379 0.551267" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.00626686 -0.355634 0.52351 0.000398281 -0.262766 0.526884" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.0191391 -0.464057 0.454154 -0.0101282 -0.366797 0.527726" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.0101282 -0.366797 0.527726 -0.0495736 -0.31134 0.592419" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0101282 -0.366797 0.527726 -0.0246365 -0.290315 0.536553" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="0.0191391 -0.464057 0.454154 0.0110778 -0.376719 0.539916" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.0110778 -0.376719 0.539916 0.0263248 -0.312658 0.575293" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.0110778 -0.376719 0.539916 0.0085552 -0.300025 0.564676" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.012" fromto="0.01 -0.5 0.273357 -0.059874 -0.530737 0.413693" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.0069282" fromto="-0.059874 -0.530737 0.413693 -0.136419 -0.610569 0.472631" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.136419 -0.610569 0.472631 -0.193509 -0.679645 0.492304" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="-0.136419 -0.610569 0.472631 -0.186233 -0.68671 0.476339" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.136419 -0.610569 0.472631 -0.164283 -0.663615 0.523781" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="-0.059874 -0.530737 0.413693 -0.152685 -0.535636 0.468473" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.152685 -0.535636 0.468473 -0.208667 -0.552735 0.504282" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.152685 -0.535636 0.468473 -0.215319 -0.5155 0.485194" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="-0.059874 -0.530737 0.413693 -0.133132 -0.599805 0.467495" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.133132 -0.599805 0.467495 -0.20376 -0.64559 0.460367" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.133132 -0.599805 0.467495 -0.212896 -0.627158 0.462685" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.133132 -0.599805 0.467495 -0.194205 -0.644088 0.472086" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.012" fromto="0.01 -0.5 0.273357 -0.00308608 -0.649264 0.514057" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="-0.00308608 -0.649264 0.514057 0.03187 -0.710178 0.694105" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.03187 -0.710178 0.694105 0.0772523 -0.705507 0.814879" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.03187 -0.710178 0.694105 0.0651852 -0.678004 0.838645" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="-0.00308608 -0.649264 0.514057 -0.0898763 -0.75112 0.689654" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.0898763 -0.75112 0.689654 -0.139444 -0.763709 0.847807" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="-0.0898763 -0.75112 0.689654 -0.10581 -0.794526 0.837523" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.0898763 -0.75112 0.689654 -0.1739 -0.820918 0.776609" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="-0.00308608 -0.649264 0.514057 0.0109889 -0.789749 0.62828" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.0109889 -0.789749 0.62828 -0.0269938 -0.899883 0.670777" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.0109889 -0.789749 0.62828 -0.00844636 -0.847367 0.719374" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.012" fromto="0.01 -0.5 0.273357 0.0842301 -0.580293 0.541486" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="0.0842301 -0.580293 0.541486 0.132338 -0.676544 0.700491" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.132338 -0.676544 0.700491 0.156864 -0.688206 0.837681" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="0.132338 -0.676544 0.700491 0.137164 -0.700604 0.843803" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="0.0842301 -0.580293 0.541486 0.118262 -0.551328 0.760396" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="0.118262 -0.551328 0.760396 0.201254 -0.555932 0.868413" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="0.118262 -0.551328 0.760396 0.128233 -0.581296 0.902727" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="0.118262 -0.551328 0.760396 0.223174 -0.543154 0.888085" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.0069282" fromto="0.0842301 -0.580293 0.541486 0.0499031 -0.61472 0.739482" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="0.0499031 -0.61472 0.739482 -0.00419348 -0.622506 0.862543" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="0.0499031 -0.61472 0.739482 0.0258358 -0.565294 0.867534" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.003" fromto="0.105586 -0.562117 0.678857 -0.0216834 -0.396688 0.676753" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.120437 0.0490433 0.001" pos="0.026313 -0.813682 0.771215" quat="0.963108 -0.140323 -0.10642 -0.203485" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.046041 0.0159288 0.001" pos="-0.0409077 -0.574686 0.862989" quat="0.415985 0.124587 0.196019 0.87921" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0827565 0.0309332 0.001" pos="0.0609422 -0.649321 0.906911" quat="0.395762 -0.0528926 -0.0617509 -0.914747" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0557933 0.0237541 0.001" pos="0.0348156 -0.914445 0.66721" quat="0.917494 -0.100447 -0.0338186 -0.383368" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0467625 0.015 0.001" pos="0.0111344 -0.50608 0.857933" quat="0.616013 0.0388849 0.174601 0.767157" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0909734 0.0358873 0.001" pos="-0.0639032 -0.58237 0.759014" quat="0.124125 -0.126433 -0.40394 0.897463" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0617474 0.0213156 0.001" pos="-0.144013 -0.836312 0.829118" quat="0.639612 0.0513407 -0.161608 -0.749762" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0656479 0.0206643 0.001" pos="0.274028 -0.4828 0.87149" quat="0.89911 0.0829742 0.15155 0.402179" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0610529 0.0213644 0.001" pos="-0.13046 -0.83612 0.833912" quat="0.706972 -0.0290787 -0.105653 -0.6987" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.102593 0.0309427 0.001" pos="0.0924894 -0.59111 0.837445" quat="0.731765 0.171192 0.0231134 0.659302" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0888133 0.0328649 0.001" pos="0.0852909 -0.221842 0.475075" quat="0.820148 -0.29935 0.29605 0.387428" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.109267 0.0435529 0.001" pos="-0.214995 -0.662172 0.463978" quat="0.395953 0.459251 -0.489704 -0.626498" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0638472 0.0220066 0.001" pos="-0.269956 -0.549325 0.440289" quat="0.378888 0.0549376 0.651732 -0.654729" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.042136 0.0177686 0.001" pos="-0.205484 -0.675213 0.459746" quat="0.476682 0.390743 -0.4515 -0.645168" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0850288 0.0300767 0.001" pos="-0.234887 -0.546981 0.441707" quat="0.350071 -0.0686676 0.16442 0.91962" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.120823 0.05 0.001" pos="-0.271864 -0.846355 0.692835" quat="0.00931143 0.307905 -0.397981 -0.864129" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0837063 0.036315 0.001" pos="0.20293 -0.648141 0.903591" quat="0.685871 0.195117 -0.419592 -0.561652" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0449336 0.019731 0.001" pos="0.0126585 -0.510857 0.850587" quat="0.614688 0.0176538 0.149113 0.774347" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.103228 0.0332122 0.001" pos="-0.0799377 -0.713009 0.85549" quat="0.421672 -0.0431331 0.161891 -0.891136" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0945365 0.0315838 0.001" pos="0.223949 -0.633796 0.911702" quat="0.967129 -0.0396653 -0.0321411 -0.249108" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.100443 0.0378796 0.001" pos="-0.0511158 -0.184313 0.556597" quat="0.371116 0.0191855 -0.0142155 0.92828" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0485392 0.015 0.001" pos="0.219915 -0.69533 0.840996" quat="0.952082 0.299502 -0.0417821 -0.0457389" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0662044 0.0227758 0.001" pos="0.022254 -0.48485 0.857045" quat="0.6888 -0.0591695 0.0317546 0.721835" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0589815 0.0221266 0.001" pos="-0.200446 -0.480369 0.532306" quat="0.440947 0.434047 -0.0851334 0.780975" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.112015 0.0368899 0.001" pos="-0.0927475 -0.59773 0.869564" quat="0.0601511 -0.11861 0.335019 -0.932779" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.120408 0.041067 0.001" pos="-0.0541729 -0.734798 0.813497" quat="0.463092 0.153257 -0.264935 -0.831786" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.109065 0.0467285 0.001" pos="0.054091 -0.958135 0.614478" quat="0.821551 0.319166 0.0248415 -0.471774" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.122934 0.0425475 0.001" pos="0.070769 -0.31105 0.70586" quat="0.79568 0.167333 -0.568165 0.126812" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0548866 0.0215922 0.001" pos="0.0855364 -0.772122 0.83432" quat="0.640189 -0.386555 0.170192 -0.641691" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0610785 0.0220535 0.001" pos="-0.101931 -0.828015 0.794176" quat="0.845671 -0.117632 -0.38662 -0.348609" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0644304 0.0242524 0.001" pos="-0.224967 -0.629651 0.392129" quat="0.102108 -0.504227 0.104308 0.851146" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0402104 0.015 0.001" pos="-0.0717387 -0.272461 0.555225" quat="0.0973681 0.24364 0.414756 0.871284" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.116013 0.0403216 0.001" pos="0.0278509 -0.668064 0.946994" quat="0.545342 -0.455882 0.00785616 -0.703357" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.121065 0.044651 0.001" pos="-0.226693 -0.4283 0.575216" quat="0.3506 0.518533 0.140456 0.767121" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.115674 0.040904 0.001" pos="-0.315232 -0.546512 0.452711" quat="0.325818 -0.0477182 -0.021122 0.943991" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0882556 0.036912 0.001" pos="-0.100207 -0.851258 0.693279" quat="-0.0219391 -0.223605 0.270696 -0.936079" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.102755 0.0318845 0.001" pos="0.059343 -0.260684 0.478912" quat="0.855339 -0.299718 0.119068 0.405447" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.101799 0.0365949 0.001" pos="0.00322603 -0.271121 0.672684" quat="0.580503 0.372905 -0.453344 0.564302" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0805839 0.0292313 0.001" pos="0.0720341 -0.673784 0.874698" quat="0.852319 -0.277937 -0.199244 -0.395733" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0973654 0.0364675 0.001" pos="0.0195495 -0.951621 0.758997" quat="0.838606 -0.0620269 -0.445372 -0.307469" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.104439 0.0448916 0.001" pos="0.13261 -0.525038 0.884742" quat="0.957574 -0.121051 -0.184163 0.185693" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0462576 0.0199893 0.001" pos="-0.260128 -0.556215 0.475869" quat="0.3664 -0.00303537 0.215225 -0.905218" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0485403 0.018998 0.001" pos="-0.0862909 -0.914508 0.653246" quat="0.173672 0.0568101 0.521729 -0.833312" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0497503 0.0222987 0.001" pos="-0.166464 -0.782171 0.822404" quat="0.0441747 0.0861331 -0.104161 0.989838" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0465893 0.0171865 0.001" pos="0.0210474 -0.250295 0.526326" quat="0.908469 0.213447 0.16624 0.318573" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.100735 0.0368803 0.001" pos="0.0291857 -0.67589 0.864337" quat="0.0776616 0.172875 0.109933 0.975704" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0670823 0.0290333 0.001" pos="-0.188295 -0.725853 0.476213" quat="0.714733 -0.158605 0.113858 -0.671593" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0812038 0.0339469 0.001" pos="0.0654362 -0.606051 0.926856" quat="0.833331 -0.409201 -0.363782 -0.0760037" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.121505 0.0448329 0.001" pos="-0.0105741 -0.774514 0.893352" quat="0.359832 -0.220961 -0.266837 -0.866311" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.103816 0.0332878 0.001" pos="0.115005 -0.605179 0.761563" quat="0.864871 0.0574684 0.00812162 0.498627" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0691741 0.02101 0.001" pos="-0.0306971 -0.229442 0.456908" quat="0.216649 -0.51743 -0.055724 0.825969" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.061222 0.0264968 0.001" pos="-0.240702 -0.458788 0.441043" quat="0.572885 -0.0727671 0.416347 0.702255" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0661473 0.0251775 0.001" pos="-0.223949 -0.633067 0.566806" quat="0.180194 0.302129 0.0104807 0.936022" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.106926 0.040074 0.001" pos="-0.222963 -0.72491 0.601496" quat="0.41146 -0.457676 -0.261646 -0.743488" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.115963 0.0377982 0.001" pos="-0.00628025 -0.74947 0.873169" quat="0.624663 -0.274554 0.152934 -0.714862" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0706357 0.02396 0.001" pos="-0.190096 -0.70083 0.39842" quat="0.38516 0.504464 0.183605 -0.750638" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0587166 0.0217338 0.001" pos="-0.139491 -0.691024 0.824092" quat="0.634523 0.0332754 -0.189743 0.748512" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.11429 0.0412689 0.001" pos="-0.0762903 -0.671727 0.913127" quat="0.861115 -0.0521059 -0.317186 0.393903" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.118032 0.04244 0.001" pos="-0.315224 -0.676932 0.463231" quat="0.0376808 -0.0351039 0.453911 0.889558" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0787857 0.0328375 0.001" pos="-0.0758349 -0.918867 0.599895" quat="0.355578 0.267858 0.295687 -0.845213" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0410802 0.015 0.001" pos="-0.101379 -0.745407 0.860203" quat="0.718396 0.124993 -0.272877 0.627553" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0490335 0.0213959 0.001" pos="-0.203715 -0.865575 0.741722" quat="0.373731 0.357088 -0.0849937 -0.851815" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0928354 0.0391096 0.001" pos="-0.0875332 -0.262429 0.555983" quat="0.225169 -0.0467324 -0.0910683 0.968928" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0836844 0.0264288 0.001" pos="-0.0468395 -0.378733 0.650961" quat="0.577844 -0.298796 -0.456985 -0.606615" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.095625 0.0296904 0.001" pos="-0.304628 -0.57788 0.500032" quat="0.186581 0.224901 0.217764 0.931228" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0921596 0.0309359 0.001" pos="-0.14901 -0.757623 0.449285" quat="0.72037 0.34731 -0.0426459 -0.598853" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0919538 0.0340533 0.001" pos="0.0326598 -0.95775 0.738096" quat="0.701724 -0.535219 -0.0976435 -0.459989" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.115609 0.0383108 0.001" pos="0.0680406 -0.689923 0.875688" quat="0.523269 -0.0778678 0.0428487 -0.84752" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.10177 0.0325721 0.001" pos="0.0766478 -0.767041 0.848049" quat="0.34394 -0.241993 0.167595 -0.891659" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0589393 0.0221654 0.001" pos="0.142546 -0.692619 0.787722" quat="0.991347 -0.0702926 0.0544471 0.0965702" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.106089 0.0393966 0.001" pos="0.0800907 -0.595496 0.82802" quat="0.364268 0.30926 0.148291 0.865839" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.124692 0.05 0.001" pos="0.180674 -0.769639 0.749003" quat="0.965551 -0.121806 0.0601103 -0.221951" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0506388 0.0156155 0.001" pos="-0.0495115 -0.262573 0.482515" quat="0.32171 -0.454994 0.116824 0.822092" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0864898 0.0358613 0.001" pos="-0.235684 -0.724951 0.447937" quat="0.510573 0.356438 -0.347224 -0.701215" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0445711 0.0180926 0.001" pos="0.139838 -0.757164 0.831312" quat="0.684453 0.242196 -0.273377 -0.630976" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.100117 0.0372451 0.001" pos="-0.0593558 -0.214469 0.545749" quat="0.36215 -0.0863057 -0.255729 0.892189" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.10418 0.0347851 0.001" pos="-0.182581 -0.853669 0.752477" quat="0.362669 -0.0987991 0.286555 -0.881247" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0862364 0.0266457 0.001" pos="-0.0636341 -0.903294 0.581721" quat="0.480852 0.100946 0.601933 -0.629498" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0649652 0.023763 0.001" pos="-0.164485 -0.747996 0.517639" quat="0.741524 -0.346598 0.0485765 -0.572409" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.089607 0.0346959 0.001" pos="0.0535913 -0.68512 0.833293" quat="-0.0314939 -0.21804 0.163189 -0.961684" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0836403 0.034559 0.001" pos="0.138626 -0.619914 0.816653" quat="0.94019 -0.0754753 0.0116865 0.331979" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0697398 0.0252997 0.001" pos="-0.241439 -0.695918 0.412711" quat="-0.0375166 0.41576 -0.210443 -0.883996" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.100284 0.0440581 0.001" pos="-0.0508438 -0.186491 0.570723" quat="0.370416 0.0395882 -0.129588 0.91893" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.11545 0.0482744 0.001" pos="-0.23621 -0.62868 0.342835" quat="0.328065 0.460443 0.423758 -0.707668" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0746716 0.0280499 0.001" pos="0.094403 -0.624325 0.780503" quat="0.744564 -0.362051 -0.295435 0.476719" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.121563 0.046983 0.001" pos="-0.152657 -0.373451 0.65696" quat="0.282863 -0.206322 -0.162532 -0.922498" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0463831 0.0177527 0.001" pos="0.259021 -0.496278 0.874115" quat="0.846093 0.301632 0.243544 0.365828" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.068763 0.0238568 0.001" pos="0.276708 -0.574098 0.836903" quat="0.9548 0.196879 0.166493 -0.147905" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0921049 0.0306101 0.001" pos="-0.15324 -0.890306 0.830584" quat="0.519675 -0.0923163 0.208598 -0.823349" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0408619 0.015 0.001" pos="0.134202 -0.751916 0.821806" quat="0.649469 -0.243964 0.204141 -0.69065" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0872477 0.0341665 0.001" pos="0.0219515 -0.203347 0.601289" quat="0.774111 0.0627149 -0.434732 0.455881" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0841462 0.0333242 0.001" pos="-0.194405 -0.737922 0.504104" quat="0.706022 0.0228587 -0.250141 -0.662148" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0948609 0.0287601 0.001" pos="-0.120083 -0.665573 0.893236" quat="0.759955 0.102897 -0.189024 0.613312" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.124241 0.05 0.001" pos="-0.240396 -0.397889 0.555386" quat="0.580817 0.269449 -0.0795209 0.764019" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0460038 0.015 0.001" pos="0.112852 -0.706893 0.803625" quat="0.984411 0.0331081 -0.0640984 -0.160408" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0974161 0.0421822 0.001" pos="-0.0697993 -0.227507 0.526259" quat="0.609334 -0.0596006 0.317349 0.724189" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.123052 0.0495737 0.001" pos="0.0669071 -0.239501 0.472131" quat="0.811692 -0.0635747 0.3805 0.438559" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.052054 0.0228296 0.001" pos="-0.115444 -0.820851 0.708737" quat="0.546946 0.170674 -0.187947 -0.797745" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0576893 0.0206738 0.001" pos="-0.0185223 -0.788201 0.7515" quat="0.272769 0.567293 0.173056 0.757514" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.041055 0.015 0.001" pos="-0.0559725 -0.826469 0.735201" quat="0.0917431 0.237979 0.290393 0.922291" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0793241 0.0299279 0.001" pos="0.0144181 -0.260244 0.639231" quat="0.913134 0.073476 -0.246286 0.316435" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.106163 -0.328997 0.3" quat="0.978218 0 0 -0.207579" material="board"/>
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
    <body name="avocado" pos="0.00383675 -0.368997 0.587844" quat="0.993267 0.0953994 -0.0657226 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0178252 0.0178252 0.0172891" pos="0 0 -0.00686353" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0113199 0.0113199 0.0151266" pos="0 0 0.00902602" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0221526 -0.00148273 -0.0011131 0.0464691" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00148273 -0.0011131 0.0464691 -0.0059309 -0.00445239 0.0707856" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.0059309 -0.00445239 0.0707856 -0.0133445 -0.0100179 0.0951021" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.028061 -0.0652292 0.556602" xyaxes="-0.988837 -0.149001 0 -0.0121459 0.0806055 0.996672" fovy="69.4"/>
  </worldbody>
</mujoco>
