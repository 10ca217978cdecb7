<mujoco model="hard-v1-110">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.309536" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.309536 0.0580665 -0.48339 0.464461" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0580665 -0.48339 0.464461 0.109716 -0.394775 0.533175" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.109716 -0.394775 0.533175 0.16769 -0.357156 0.57265" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.109716 -0.394775 0.533175 0.109057 -0.329594 0.56952" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.109716 -0.394775 0.533175 0.119066 -0.311835 0.579143" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0580665 -0.48339 0.464461 0.0549288 -0.437634 0.578106" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.0549288 -0.437634 0.578106 0.0919373 -0.403588 0.641812" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="0.0549288 -0.437634 0.578106 0.0978242 -0.422523 0.649223" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.309536 0.000865529 -0.402493 0.5142" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="0.000865529 -0.402493 0.5142 0.0526143 -0.285572 0.613137" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00848528" fromto="0.000865529 -0.402493 0.5142 0.0649643 -0.28506 0.602826" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.309536 -0.0700625 -0.513086 0.529891" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="-0.0700625 -0.513086 0.529891 -0.151601 -0.427547 0.626294" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="-0.151601 -0.427547 0.626294 -0.237025 -0.387927 0.658675" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="-0.151601 -0.427547 0.626294 -0.156655 -0.383249 0.708394" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00848528" fromto="-0.0700625 -0.513086 0.529891 -0.183318 -0.546836 0.641669" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.183318 -0.546836 0.641669 -0.275777 -0.586476 0.675593" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.183318 -0.546836 0.641669 -0.277605 -0.530817 0.695161" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.183318 -0.546836 0.641669 -0.26909 -0.519932 0.720011" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.309536 -0.00471945 -0.569286 0.473168" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.00471945 -0.569286 0.473168 -0.0918776 -0.617717 0.553453" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.0918776 -0.617717 0.553453 -0.158895 -0.652866 0.58434" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.0918776 -0.617717 0.553453 -0.147434 -0.678559 0.590684" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.0918776 -0.617717 0.553453 -0.1513 -0.683852 0.589149" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="-0.00471945 -0.569286 0.473168 0.00284887 -0.507198 0.588408" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.00284887 -0.507198 0.588408 -0.0296857 -0.497955 0.684391" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.00284887 -0.507198 0.588408 0.000319103 -0.434984 0.648517" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="-0.00471945 -0.569286 0.473168 -0.0557845 -0.500759 0.581193" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.0557845 -0.500759 0.581193 -0.0680547 -0.424363 0.630145" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.0557845 -0.500759 0.581193 -0.110433 -0.445854 0.626299" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.012" fromto="0.01 -0.5 0.309536 0.0716176 -0.599005 0.538338" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00848528" fromto="0.0716176 -0.599005 0.538338 0.0963633 -0.728498 0.679554" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.0963633 -0.728498 0.679554 0.137594 -0.768042 0.820043" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.0963633 -0.728498 0.679554 0.168186 -0.783041 0.762938" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.0963633 -0.728498 0.679554 0.0858134 -0.775834 0.786631" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00848528" fromto="0.0716176 -0.599005 0.538338 0.136102 -0.56715 0.702978" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="0.136102 -0.56715 0.702978 0.209793 -0.542033 0.785117" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="0.136102 -0.56715 0.702978 0.183312 -0.616686 0.816072" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="0.136102 -0.56715 0.702978 0.149592 -0.526248 0.812806" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.003" fromto="-0.0296857 -0.497955 0.684391 -0.0153486 -0.389171 0.679104" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0642708 0.0220305 0.001" pos="0.186872 -0.280057 0.558013" quat="0.609326 -0.747735 -0.101802 0.243413" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0781048 0.0334793 0.001" pos="0.192405 -0.281015 0.525109" quat="0.55722 -0.567654 -0.142004 0.58916" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0553335 0.020803 0.001" pos="0.0592436 -0.472402 0.652994" quat="0.951027 0.0611756 -0.296886 0.0605391" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0916592 0.0363205 0.001" pos="0.20601 -0.809791 0.666186" quat="0.913464 -0.103697 0.31061 -0.241563" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0637748 0.0249633 0.001" pos="0.0771365 -0.814607 0.811757" quat="0.30255 -0.286814 0.329104 -0.847285" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0885418 0.0324872 0.001" pos="-0.34697 -0.565573 0.676406" quat="0.166124 0.218763 -0.228783 -0.933918" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0821129 0.025365 0.001" pos="-0.121744 -0.399043 0.547519" quat="0.482611 -0.317427 0.125031 0.806656" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.095804 0.0306412 0.001" pos="-0.13265 -0.538804 0.68171" quat="0.188027 -0.00454796 0.087994 -0.978204" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0843397 0.0327598 0.001" pos="-0.0701337 -0.375777 0.579988" quat="0.73881 0.186902 0.321337 0.562112" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0825042 0.0337818 0.001" pos="-0.322822 -0.451603 0.6607" quat="0.476353 -0.203019 0.0063829 0.855471" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.040048 0.0166799 0.001" pos="0.190264 -0.528734 0.740711" quat="0.968737 -0.103896 -0.0189613 0.224488" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.120337 0.0450145 0.001" pos="-0.254796 -0.698011 0.510614" quat="0.0680176 0.314209 -0.023799 -0.946615" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.114399 0.0345575 0.001" pos="0.0735183 -0.820953 0.822521" quat="0.293964 -0.403675 -0.0503041 -0.864928" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0943675 0.0369654 0.001" pos="0.157241 -0.485045 0.855919" quat="0.381121 0.39116 -0.109575 0.830502" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.118931 0.05 0.001" pos="0.0833568 -0.645259 0.825705" quat="0.478895 0.388661 0.00499422 0.787132" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0832338 0.0274307 0.001" pos="-0.150925 -0.714469 0.682489" quat="0.553326 -0.442421 -0.386397 -0.590586" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0797574 0.0329137 0.001" pos="-0.132265 -0.711588 0.503032" quat="0.638046 0.0814411 0.458103 -0.61352" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0585263 0.0252096 0.001" pos="0.178845 -0.58284 0.846001" quat="0.839181 0.00153323 -0.321219 -0.438852" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.124415 0.05 0.001" pos="-0.269052 -0.419105 0.762411" quat="0.591065 0.335428 -0.0591487 0.731185" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0433852 0.0163251 0.001" pos="0.127998 -0.602415 0.763394" quat="0.55213 -0.317317 -0.130905 -0.75982" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0534176 0.0190757 0.001" pos="0.000818209 -0.25733 0.583562" quat="0.442792 -0.112033 -0.111467 0.882586" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.122962 0.0474803 0.001" pos="-0.252469 -0.574231 0.648323" quat="0.314784 0.248558 -0.0134192 0.915942" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.116576 0.0349979 0.001" pos="0.0702159 -0.533264 0.762398" quat="0.937741 -0.016694 -0.313469 -0.148665" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.110637 0.0450667 0.001" pos="0.0758295 -0.458123 0.737793" quat="0.886857 0.110247 -0.448559 0.0111849" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.103283 0.0397523 0.001" pos="-0.164203 -0.701562 0.692003" quat="0.489869 -0.487434 -0.256734 -0.675665" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0951093 0.0392148 0.001" pos="0.164849 -0.257937 0.501212" quat="0.812498 -0.23934 0.237774 0.475422" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.117516 0.0443445 0.001" pos="0.103052 -0.71596 0.851619" quat="0.384599 -0.22193 0.159995 -0.881608" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0575283 0.0218581 0.001" pos="0.246994 -0.521475 0.728298" quat="0.944721 0.086144 0.261586 0.177916" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0649518 0.0289477 0.001" pos="0.15036 -0.687849 0.817135" quat="0.543544 0.112562 -0.239698 -0.796514" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.100997 0.0368755 0.001" pos="-0.353068 -0.535648 0.648231" quat="0.0233573 0.254594 -0.088246 -0.96273" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.103685 0.0385661 0.001" pos="0.262775 -0.582817 0.679449" quat="0.965494 -0.14688 0.204865 -0.0654071" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0405092 0.0166377 0.001" pos="-0.0482263 -0.436172 0.669528" quat="0.0437724 0.242675 0.00688803 0.969095" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.060025 0.0186035 0.001" pos="0.112364 -0.822225 0.776903" quat="0.472605 -0.195857 -0.177009 -0.840805" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.068492 0.0264098 0.001" pos="0.0577367 -0.324216 0.631797" quat="0.165942 0.405991 -0.205914 0.874777" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0781406 0.0331098 0.001" pos="-0.118243 -0.310663 0.67104" quat="0.8298 -0.103782 0.0388662 0.546946" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0815743 0.0338961 0.001" pos="0.246077 -0.41124 0.580887" quat="0.956465 -0.0260266 -0.0436447 -0.28739" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0462691 0.0165616 0.001" pos="-0.174479 -0.333682 0.680896" quat="0.56508 0.169591 0.418554 0.690461" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0665661 0.0240804 0.001" pos="-0.233535 -0.327068 0.708104" quat="0.632974 0.297599 -0.171789 0.693734" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.124395 0.0460502 0.001" pos="-0.130317 -0.724784 0.71955" quat="0.669575 -0.327514 -0.460262 -0.482248" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0879324 0.0320853 0.001" pos="0.0779093 -0.327075 0.633001" quat="0.698105 0.0724476 -0.0254139 0.711868" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0497582 0.0177608 0.001" pos="-0.187336 -0.421599 0.750324" quat="0.473171 -0.19743 -0.368847 -0.775295" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0711293 0.0237492 0.001" pos="0.107235 -0.649992 0.817454" quat="0.297779 -0.229381 0.0195499 -0.926461" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0836216 0.035585 0.001" pos="-0.0151072 -0.245235 0.576169" quat="0.443882 0.0795677 0.122448 0.884106" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0979804 0.0406121 0.001" pos="-0.0220963 -0.390521 0.66068" quat="0.660532 0.187845 0.0871851 0.721672" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.102353 0.0420335 0.001" pos="0.212853 -0.814228 0.733706" quat="0.786976 0.537164 -0.104691 -0.284891" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.107115 0.0476001 0.001" pos="0.270801 -0.81427 0.704569" quat="0.91035 0.302357 0.194431 -0.205034" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.106943 0.0382059 0.001" pos="-0.204922 -0.658618 0.696361" quat="0.31205 0.408545 -0.385223 0.766367" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0866697 0.0282442 0.001" pos="-0.118261 -0.448925 0.675054" quat="0.215363 -0.134217 -0.349001 0.90211" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0472549 0.0195083 0.001" pos="0.124173 -0.279055 0.529925" quat="0.743114 -0.000739667 0.457315 0.488512" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0532795 0.0167941 0.001" pos="-0.326666 -0.519595 0.649018" quat="0.0749293 -0.367593 -0.0347431 0.926312" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.10511 0.0440202 0.001" pos="0.315562 -0.526997 0.730225" quat="0.961924 0.122505 0.241913 0.0342616" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0874905 0.031597 0.001" pos="-0.0785514 -0.469375 0.684944" quat="-0.0267362 -0.329926 0.0945718 -0.938877" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0707597 0.0227093 0.001" pos="-0.00951975 -0.571417 0.723778" quat="0.781035 -0.0869266 -0.230135 -0.573991" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0531722 0.0203838 0.001" pos="-0.142656 -0.432736 0.57165" quat="0.34581 -0.223563 0.407523 0.815083" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0879687 0.0272159 0.001" pos="-0.183782 -0.434362 0.560287" quat="0.0177035 -0.318223 -0.25802 0.912056" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0682588 0.0221438 0.001" pos="0.088149 -0.857852 0.772505" quat="0.688375 -0.200414 0.305644 -0.626543" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0781218 0.034329 0.001" pos="-0.25799 -0.558485 0.743517" quat="0.210329 0.525688 -0.252279 0.784709" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0751088 0.0278059 0.001" pos="-0.29878 -0.634657 0.608308" quat="0.392159 0.380098 0.0739648 -0.834426" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0755414 0.0299411 0.001" pos="0.174471 -0.447527 0.614747" quat="0.929466 0.33055 0.0618899 -0.151657" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0814913 0.0256271 0.001" pos="-0.316031 -0.56862 0.76145" quat="0.0837021 0.533299 0.0415397 0.84075" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.124482 0.0405839 0.001" pos="-0.229732 -0.341442 0.77365" quat="0.526486 0.392337 -0.355555 0.66518" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0494249 0.0168132 0.001" pos="0.0690376 -0.29615 0.524755" quat="0.756212 -0.416729 0.143646 0.483577" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0859482 0.0321174 0.001" pos="0.253494 -0.389244 0.535046" quat="0.971416 0.0567172 0.167131 -0.158752" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0757992 0.0333614 0.001" pos="0.111033 -0.341226 0.619567" quat="0.807054 0.00856656 0.046976 0.588543" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0492538 0.0179102 0.001" pos="-0.30734 -0.496663 0.653315" quat="0.421451 0.141926 0.807663 0.38719" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.042526 0.0180913 0.001" pos="-0.245265 -0.39402 0.708754" quat="0.108914 -0.566961 -0.138928 -0.804607" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0706225 0.024205 0.001" pos="0.168224 -0.273586 0.554022" quat="0.709112 -0.0167251 0.1371 0.691436" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0457512 0.0171229 0.001" pos="0.0904363 -0.756839 0.856668" quat="-0.104047 0.317891 0.542304 0.770731" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0521301 0.023356 0.001" pos="0.238399 -0.59527 0.762469" quat="0.883135 0.284288 -0.110155 -0.356537" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0630592 0.021654 0.001" pos="-0.160267 -0.736613 0.540105" quat="0.560537 0.321862 0.14819 -0.748494" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0721016 0.0245141 0.001" pos="0.0630893 -0.531638 0.794148" quat="0.0428015 0.190975 0.175288 0.964868" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0909179 0.0336791 0.001" pos="0.0664596 -0.323996 0.688395" quat="0.743203 -0.130902 -0.623846 -0.203297" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0402004 0.0172678 0.001" pos="0.191781 -0.774648 0.709387" quat="0.796232 -0.549123 0.247916 0.0549219" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.120884 0.0439887 0.001" pos="-0.256831 -0.646664 0.666251" quat="0.317588 0.104042 -0.67926 0.653391" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0401639 0.016713 0.001" pos="-0.0354745 -0.457913 0.674634" quat="0.0523078 -0.408783 -0.0083094 -0.911093" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0920914 0.0348275 0.001" pos="-0.349047 -0.518619 0.710813" quat="0.220922 0.314539 0.413749 0.82527" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.102946 0.0389057 0.001" pos="0.114198 -0.254485 0.483273" quat="0.719765 0.0568382 0.506943 0.470868" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0734136 0.0316698 0.001" pos="-0.306128 -0.43564 0.635058" quat="0.301439 -0.0600324 0.575486 -0.757856" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.119339 0.0402085 0.001" pos="-0.103484 -0.60709 0.696354" quat="0.458026 -0.0673733 -0.0378112 -0.885575" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0402912 0.015 0.001" pos="-0.13185 -0.413988 0.747084" quat="0.847496 -0.0778739 -0.379488 -0.36287" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0498414 0.0172147 0.001" pos="-0.112371 -0.727349 0.582792" quat="0.826915 0.0241349 -0.041206 -0.560296" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.117302 0.0383383 0.001" pos="0.0626419 -0.666379 0.80132" quat="0.312186 -0.226033 0.0433589 -0.921721" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0792754 0.0269957 0.001" pos="-0.0747378 -0.381766 0.62797" quat="0.314185 -0.0567054 0.178871 0.930633" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0597226 0.02022 0.001" pos="0.155825 -0.791123 0.77046" quat="0.970447 -0.0752972 -0.0922848 -0.209872" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0925946 0.0416293 0.001" pos="0.211368 -0.774515 0.713552" quat="0.964254 -0.206887 0.0851649 -0.141984" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.104878 0.0345069 0.001" pos="0.0247869 -0.363063 0.683129" quat="0.25376 -0.65144 -0.140539 -0.701057" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0715952 0.0227643 0.001" pos="0.128672 -0.668059 0.745004" quat="0.590859 0.0989923 -0.144543 -0.787524" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.109313 0.0416671 0.001" pos="0.282453 -0.734828 0.754435" quat="0.935543 0.290435 0.0920363 0.178709" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0775176 0.0302057 0.001" pos="0.076924 -0.73013 0.878707" quat="0.282592 0.303744 -0.15895 0.895889" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0461813 0.0176584 0.001" pos="0.0981635 -0.28444 0.532558" quat="0.581507 -0.0855751 0.414653 0.694686" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.07131 0.0314299 0.001" pos="-0.117372 -0.756058 0.622084" quat="0.789851 -0.269595 -0.0544564 -0.548168" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0507273 0.0169365 0.001" pos="-0.119196 -0.721878 0.626916" quat="0.767917 0.314235 -0.490761 -0.26592" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0866198 0.0279718 0.001" pos="-0.238748 -0.49879 0.814663" quat="0.797577 -0.114733 -0.590456 0.0454871" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0604636 0.0224501 0.001" pos="0.0884459 -0.736642 0.867932" quat="0.303338 0.286961 -0.209602 0.884141" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0631606 0.0241121 0.001" pos="0.0981731 -0.308408 0.672399" quat="0.767016 0.4507 -0.450592 0.0743165" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.10217 0.0348219 0.001" pos="0.220601 -0.77236 0.70947" quat="0.989054 -0.000692187 0.049931 -0.13885" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.116753 0.0494202 0.001" pos="-0.0317335 -0.833954 0.783199" quat="0.230444 0.000466719 0.0189518 -0.972901" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0924595 0.0349573 0.001" pos="0.143205 -0.323359 0.632569" quat="0.835889 0.514158 -0.191173 0.0195866" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.121032 0.05 0.001" pos="-0.138372 -0.739041 0.712809" quat="0.576446 -0.463928 -0.306657 -0.598701" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0942167 0.032929 0.001" pos="0.140324 -0.676575 0.879664" quat="0.527454 0.484039 0.114575 0.688746" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.120026 0.0471126 0.001" pos="-0.278868 -0.336594 0.695924" quat="0.208578 -0.0183157 -0.144345 0.967122" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0486559 0.0155322 0.001" pos="0.130426 -0.591112 0.80665" quat="0.614303 -0.128623 -0.36672 -0.686734" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0843279 0.0342603 0.001" pos="0.00634072 -0.577592 0.72874" quat="0.803248 -0.167329 -0.195971 -0.537018" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.12478 0.0448966 0.001" pos="-0.269322 -0.627388 0.792415" quat="0.637049 -0.0771177 -0.457317 -0.615697" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.105174 0.0341469 0.001" pos="0.0127254 -0.337304 0.701365" quat="0.409155 0.0918053 -0.451624 0.787528" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.108176 0.04514 0.001" pos="-0.261773 -0.404452 0.706191" quat="0.580642 -0.324542 -0.394825 0.633751" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0735172 0.0317986 0.001" pos="-0.0256019 -0.259242 0.600534" quat="0.347428 0.144709 0.127817 0.917614" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0583473 0.0227472 0.001" pos="-0.285141 -0.623446 0.738246" quat="0.440022 -0.492492 -0.146308 -0.736496" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0961181 0.0373161 0.001" pos="0.00887759 -0.189179 0.579332" quat="0.54353 -0.0881612 0.146567 0.821779" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.101686 0.0405998 0.001" pos="0.0193748 -0.861342 0.752292" quat="0.451156 0.0666324 0.0298941 -0.889452" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.123928 0.05 0.001" pos="-0.246456 -0.557032 0.851966" quat="0.570457 -0.506002 -0.349727 -0.544272" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0731114 0.0309321 0.001" pos="0.0342487 -0.382006 0.704819" quat="0.314098 0.271995 -0.457555 0.786133" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0957239 0.032839 0.001" pos="-0.246201 -0.646175 0.624471" quat="0.140304 0.187115 0.0833009 0.968692" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0546698 0.0189455 0.001" pos="0.140255 -0.595907 0.815256" quat="0.66239 0.173669 -0.58286 -0.437439" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.120347 0.0400986 0.001" pos="-0.292471 -0.389042 0.70765" quat="0.619127 -0.120799 -0.099576 0.769529" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0687928 0.0242015 0.001" pos="-0.15798 -0.736653 0.584142" quat="0.700259 0.122861 -0.119892 -0.692942" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0421043 0.016868 0.001" pos="-0.281053 -0.517726 0.637808" quat="0.0683352 -0.394536 -0.272247 0.874959" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.101685 0.0328161 0.001" pos="0.238242 -0.593277 0.82745" quat="0.885566 -0.333547 -0.0984226 -0.307948" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0805953 0.0330011 0.001" pos="0.0400045 -0.261901 0.513428" quat="0.529425 -0.529736 -0.12433 0.650869" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0964099 0.0321081 0.001" pos="0.169401 -0.265969 0.569052" quat="0.983479 -0.03837 0.150496 0.09299" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.101282 0.0414818 0.001" pos="0.169974 -0.335366 0.622398" quat="0.842293 -0.317457 -0.0269293 0.434786" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0585453 0.0238461 0.001" pos="0.0739153 -0.796257 0.831387" quat="0.301289 -0.11656 -0.335217 -0.885025" material="leaf"/>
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
    <body name="avocado" pos="-0.00493235 -0.368401 0.598218" quat="0.998678 0.024774 -0.0450347 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0182793 0.0182793 0.0215829" pos="0 0 -0.00526838" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0136733 0.0136733 0.019923" pos="0 0 0.00692828" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0248513 -0.000339112 -0.00185765 0.0440418" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000339112 -0.00185765 0.0440418 -0.00135645 -0.00743058 0.0632324" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00135645 -0.00743058 0.0632324 -0.003052 -0.0167188 0.082423" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.049839 0.0131969 0.645685" xyaxes="-0.993147 -0.116874 0 0.0143294 -0.121765 0.992455" fovy="69.4"/>
  </worldbody>
</mujoco>
