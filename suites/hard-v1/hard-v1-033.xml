<mujoco model="hard-v1-033">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.334812" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.334812 0.0358143 -0.579872 0.467752" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0358143 -0.579872 0.467752 0.0256461 -0.569514 0.581102" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.0256461 -0.569514 0.581102 0.00192862 -0.553763 0.648061" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.0256461 -0.569514 0.581102 0.0591619 -0.565796 0.642331" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.0256461 -0.569514 0.581102 0.0662575 -0.547262 0.648391" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.0358143 -0.579872 0.467752 0.125815 -0.614023 0.517468" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.125815 -0.614023 0.517468 0.185053 -0.596956 0.556872" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.125815 -0.614023 0.517468 0.176892 -0.664383 0.544541" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="0.125815 -0.614023 0.517468 0.187177 -0.621775 0.572477" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.0358143 -0.579872 0.467752 0.0688204 -0.575327 0.576784" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.0688204 -0.575327 0.576784 0.0724619 -0.57064 0.655286" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.0688204 -0.575327 0.576784 0.072769 -0.592778 0.647901" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.334812 0.115261 -0.472107 0.587392" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.115261 -0.472107 0.587392 0.226152 -0.513789 0.725497" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.226152 -0.513789 0.725497 0.333165 -0.499624 0.792633" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.226152 -0.513789 0.725497 0.318214 -0.47265 0.788087" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.226152 -0.513789 0.725497 0.311219 -0.575992 0.785048" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.115261 -0.472107 0.587392 0.244975 -0.488199 0.722862" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.244975 -0.488199 0.722862 0.361539 -0.447931 0.798008" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.244975 -0.488199 0.722862 0.306476 -0.524163 0.848296" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.244975 -0.488199 0.722862 0.296279 -0.482535 0.838081" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.115261 -0.472107 0.587392 0.104855 -0.461605 0.7716" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.104855 -0.461605 0.7716 0.0723197 -0.458778 0.879328" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.104855 -0.461605 0.7716 0.0616965 -0.449855 0.912063" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.104855 -0.461605 0.7716 0.120146 -0.48602 0.895892" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.012" fromto="0.01 -0.5 0.334812 -0.0416884 -0.452132 0.546821" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00848528" fromto="-0.0416884 -0.452132 0.546821 -0.144712 -0.450049 0.684762" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.144712 -0.450049 0.684762 -0.214746 -0.39726 0.761988" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.144712 -0.450049 0.684762 -0.161054 -0.441515 0.789451" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.144712 -0.450049 0.684762 -0.231982 -0.490888 0.780518" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00848528" fromto="-0.0416884 -0.452132 0.546821 -0.00135958 -0.329208 0.668929" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.006" fromto="-0.00135958 -0.329208 0.668929 0.0250182 -0.300679 0.702293" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.006" fromto="-0.00135958 -0.329208 0.668929 -0.0101459 -0.300121 0.698443" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.012" fromto="0.01 -0.5 0.334812 -0.0864871 -0.594899 0.513388" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00848528" fromto="-0.0864871 -0.594899 0.513388 -0.241002 -0.580545 0.585248" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.006" fromto="-0.241002 -0.580545 0.585248 -0.358378 -0.558894 0.601311" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.006" fromto="-0.241002 -0.580545 0.585248 -0.343204 -0.608958 0.608195" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00848528" fromto="-0.0864871 -0.594899 0.513388 -0.127514 -0.69185 0.650007" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.006" fromto="-0.127514 -0.69185 0.650007 -0.114866 -0.785511 0.725414" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.006" fromto="-0.127514 -0.69185 0.650007 -0.218653 -0.752128 0.727063" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.003" fromto="0.10745 -0.464223 0.725676 0.0353386 -0.358 0.715547" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.047609 0.016671 0.001" pos="-0.370196 -0.615457 0.554566" quat="0.125813 0.464184 0.0926614 -0.871847" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.118553 0.037436 0.001" pos="0.307488 -0.459406 0.919384" quat="0.498228 0.467225 -0.477158 0.552983" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0406462 0.0176578 0.001" pos="-0.175568 -0.361788 0.746553" quat="0.785731 0.187174 0.0365432 0.588436" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.119095 0.05 0.001" pos="0.0689299 -0.64854 0.736238" quat="0.497173 -0.512624 0.0602677 -0.697426" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.095046 0.0408989 0.001" pos="-0.403258 -0.483691 0.667948" quat="0.402117 0.366588 0.0118612 0.838913" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0723571 0.0287196 0.001" pos="-0.352307 -0.690471 0.60048" quat="0.594291 -0.169059 0.260369 -0.741919" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.106435 0.0348051 0.001" pos="0.350493 -0.411026 0.695969" quat="0.844836 -0.216176 0.236679 0.428372" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0472359 0.0161801 0.001" pos="0.170968 -0.60429 0.628077" quat="0.358232 0.516212 -0.246131 0.73798" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0930099 0.0304793 0.001" pos="-0.402353 -0.500755 0.52161" quat="0.320029 -0.440472 -0.00159424 0.838787" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.068476 0.023403 0.001" pos="0.383321 -0.56087 0.771522" quat="0.90244 0.101118 0.0771746 -0.411608" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0995846 0.0383797 0.001" pos="0.365609 -0.432795 0.884141" quat="0.489243 0.720189 0.277839 0.405925" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.101826 0.0391737 0.001" pos="0.256251 -0.382046 0.873436" quat="0.571425 0.157037 -0.135012 0.794093" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0731315 0.0301255 0.001" pos="0.354181 -0.465096 0.716993" quat="0.832462 -0.380806 0.187774 0.355998" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.101613 0.0443685 0.001" pos="-0.288441 -0.331672 0.699813" quat="0.1564 -0.399445 -0.383866 0.817698" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0719787 0.0312711 0.001" pos="0.248355 -0.579776 0.869504" quat="0.358177 -0.289924 0.10811 -0.880889" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0679392 0.0297757 0.001" pos="0.0879962 -0.28533 0.655303" quat="0.943229 0.179802 0.261983 0.0967221" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.059596 0.022607 0.001" pos="0.0807468 -0.526332 0.860213" quat="0.616151 -0.298624 0.0761775 -0.72483" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.065979 0.0209545 0.001" pos="-0.353226 -0.59619 0.672664" quat="-0.071722 0.505359 0.177707 0.841361" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0527885 0.0180733 0.001" pos="-0.250521 -0.449032 0.767153" quat="0.290358 -0.221523 0.176026 -0.91413" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0696735 0.0285244 0.001" pos="0.254696 -0.648917 0.529186" quat="0.927407 0.196515 0.22875 -0.221294" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0608606 0.0192817 0.001" pos="0.212276 -0.639007 0.597531" quat="0.893534 0.0612922 -0.422164 0.140063" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0900473 0.0362127 0.001" pos="0.126981 -0.308024 0.678116" quat="0.987365 0.102129 0.111691 -0.0469566" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.124675 0.05 0.001" pos="0.220046 -0.397766 0.93761" quat="0.921837 -0.0884957 -0.19312 0.324176" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0785976 0.0281609 0.001" pos="-0.119224 -0.361117 0.770721" quat="0.804431 0.205445 -0.00512006 0.557366" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0880273 0.0288626 0.001" pos="-0.0255896 -0.780589 0.771002" quat="0.96576 -0.0650817 -0.250326 -0.0202109" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0491304 0.0165631 0.001" pos="0.0213393 -0.497647 0.881053" quat="0.318883 0.0289697 -0.127468 -0.938737" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0847309 0.0295484 0.001" pos="0.231016 -0.546186 0.905074" quat="0.146171 -0.348341 -0.0359696 -0.925202" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.1056 0.0358966 0.001" pos="-0.0292989 -0.522749 0.700927" quat="0.222869 0.373865 -0.04207 0.899324" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.100777 0.0392188 0.001" pos="0.382802 -0.397804 0.768693" quat="0.827732 -0.170946 0.014571 0.534251" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0723079 0.0259742 0.001" pos="0.258065 -0.641803 0.525647" quat="0.984866 0.0656708 0.112433 0.114387" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0707892 0.0283937 0.001" pos="0.39024 -0.372568 0.768744" quat="0.815137 -0.0532151 0.173326 0.550161" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.12266 0.0381999 0.001" pos="0.229599 -0.551994 0.85323" quat="0.958051 0.0257511 -0.0238811 -0.284438" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.113884 0.0370096 0.001" pos="-0.00107623 -0.471302 0.697395" quat="0.416544 0.3496 0.0606283 0.837016" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0532252 0.0180438 0.001" pos="0.288077 -0.624188 0.824726" quat="0.570847 -0.15378 -0.335226 -0.733559" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0486959 0.0151524 0.001" pos="0.358584 -0.534694 0.8168" quat="0.900349 -0.39921 0.162767 -0.0592406" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.1081 0.0358044 0.001" pos="0.38883 -0.522439 0.746695" quat="0.954632 0.262276 0.0917791 -0.107075" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.048818 0.0191901 0.001" pos="0.179989 -0.702571 0.497374" quat="0.633405 0.428783 0.101992 -0.636035" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.108051 0.0483187 0.001" pos="0.388615 -0.405347 0.690075" quat="0.898497 0.033729 0.355346 0.255528" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0848398 0.034278 0.001" pos="0.404342 -0.511713 0.832959" quat="0.63673 0.764651 0.0975461 -0.0192176" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.113535 0.0378886 0.001" pos="0.224339 -0.618604 0.815378" quat="0.477891 -0.283213 0.199611 -0.807197" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.12071 0.05 0.001" pos="0.280752 -0.677966 0.458251" quat="0.87459 0.34314 0.295561 -0.17318" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0726769 0.023238 0.001" pos="0.00937419 -0.51196 0.879784" quat="0.362267 -0.0168442 -0.0784331 -0.928616" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0781727 0.0255876 0.001" pos="0.371737 -0.459765 0.864882" quat="0.91512 -0.112997 -0.141732 0.360139" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0807737 0.0246347 0.001" pos="0.122603 -0.387423 0.916962" quat="0.853768 0.171522 -0.152405 0.467368" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.119506 0.05 0.001" pos="-0.05274 -0.579368 0.694372" quat="0.0913559 0.158427 -0.235726 0.954457" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.093078 0.0320852 0.001" pos="0.0685126 -0.464454 0.675031" quat="0.693708 -0.0223304 -0.154313 0.703177" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.056886 0.0237987 0.001" pos="0.344754 -0.545301 0.840735" quat="0.693326 0.502542 -0.21994 0.467308" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0703712 0.0263536 0.001" pos="0.00558464 -0.512176 0.670859" quat="0.380774 0.333516 -0.0194936 0.862206" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0968003 0.0347993 0.001" pos="0.40331 -0.456647 0.717364" quat="0.932929 0.10108 0.343314 0.039519" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0951363 0.0286697 0.001" pos="-0.197778 -0.323102 0.684162" quat="0.641166 -0.0158299 0.248184 0.72599" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0769368 0.0340171 0.001" pos="-0.414321 -0.61051 0.54975" quat="0.395355 0.19862 0.281517 -0.851465" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0765697 0.0259503 0.001" pos="0.370036 -0.528315 0.74507" quat="0.902199 -0.378336 0.0524528 0.200371" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0551388 0.0185662 0.001" pos="0.342394 -0.401496 0.839067" quat="0.64412 0.167402 -0.364621 0.651258" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0490201 0.0166407 0.001" pos="0.128248 -0.47308 0.892798" quat="0.909694 0.244236 -0.328139 -0.0716196" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.100265 0.0307508 0.001" pos="0.33943 -0.411565 0.726657" quat="0.801349 -0.316226 -0.0114962 0.507651" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.081704 0.0256689 0.001" pos="-0.161305 -0.856895 0.682804" quat="0.434947 0.2713 -0.0670511 -0.855991" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.108595 0.0415313 0.001" pos="0.11142 -0.676079 0.6555" quat="0.810127 -0.247724 0.080709 -0.525179" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0916916 0.0301151 0.001" pos="-0.249587 -0.701655 0.815825" quat="0.486352 0.344227 -0.340498 0.727345" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0697573 0.0300622 0.001" pos="-0.37059 -0.605195 0.540196" quat="0.174093 0.417283 -0.192391 -0.870949" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0533489 0.0178089 0.001" pos="0.237966 -0.459226 0.85614" quat="0.358055 0.160898 -0.540649 0.744047" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.102953 0.0377394 0.001" pos="0.350943 -0.619803 0.804291" quat="0.851436 0.0934873 0.054489 -0.513175" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.073984 0.0257738 0.001" pos="-0.197582 -0.555052 0.830973" quat="0.774085 -0.300314 -0.165287 -0.532244" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0655939 0.0200972 0.001" pos="0.34577 -0.45046 0.775658" quat="0.923392 -0.304137 0.00638449 0.234111" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.101722 0.0415753 0.001" pos="-0.284897 -0.586134 0.738658" quat="0.516416 0.081524 0.217098 -0.824341" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0916157 0.0359441 0.001" pos="0.33561 -0.379496 0.866011" quat="0.365596 0.554522 0.132843 0.735662" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0452833 0.015 0.001" pos="0.126271 -0.620044 0.653209" quat="0.96815 -0.0802421 -0.0259406 -0.23574" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0892735 0.0376619 0.001" pos="-0.18845 -0.806326 0.635773" quat="0.559874 0.255338 0.0205435 -0.787986" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0615113 0.0258454 0.001" pos="-0.25388 -0.697437 0.756349" quat="0.398313 0.201603 -0.187248 0.875009" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.109162 0.0448996 0.001" pos="-0.0251749 -0.666753 0.666634" quat="0.292541 -0.141426 0.190011 -0.926453" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0871022 0.0315552 0.001" pos="-0.105562 -0.824522 0.632241" quat="0.757705 -0.0159089 0.386538 -0.525565" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.118066 0.0398014 0.001" pos="-0.0372143 -0.485439 0.805574" quat="0.103319 0.0094552 0.0784524 -0.991504" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.117212 0.0469594 0.001" pos="0.379245 -0.524595 0.690739" quat="0.779327 -0.577475 0.152071 0.189859" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.074806 0.0256952 0.001" pos="0.381126 -0.513113 0.845264" quat="0.767493 -0.324143 -0.195797 -0.517251" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.102043 0.0331045 0.001" pos="-0.244163 -0.516261 0.758222" quat="0.115801 -0.31173 0.758565 -0.560351" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0631175 0.027994 0.001" pos="0.135038 -0.554143 0.67496" quat="0.92021 0.227538 -0.114754 0.297105" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0543589 0.022003 0.001" pos="0.139832 -0.586383 0.655258" quat="0.924279 0.363782 -0.0915007 0.0706926" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0774666 0.0243501 0.001" pos="-0.112684 -0.853637 0.666559" quat="0.652925 0.30216 0.117586 -0.684516" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0631904 0.0242956 0.001" pos="-0.178372 -0.823255 0.712184" quat="0.318564 0.0189137 0.0609057 -0.945753" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.040926 0.0182374 0.001" pos="-0.210923 -0.433308 0.797335" quat="0.477279 -0.449648 -0.223425 -0.721181" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0645532 0.027512 0.001" pos="0.00135078 -0.568611 0.662976" quat="0.0729333 0.226331 0.264166 0.934704" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.12348 0.0392547 0.001" pos="-0.142357 -0.404245 0.864895" quat="0.791574 0.22037 -0.53411 0.19893" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0830165 0.0303938 0.001" pos="-0.0191856 -0.471468 0.857789" quat="0.0908888 -0.00765548 0.294384 -0.951325" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.115144 0.048862 0.001" pos="-0.414677 -0.569617 0.709592" quat="0.238075 0.410766 -0.136012 0.869535" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0773012 0.0239116 0.001" pos="0.289611 -0.453907 0.901865" quat="0.632278 0.167154 -0.342104 0.674722" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0907198 0.0369322 0.001" pos="-0.314411 -0.412232 0.73006" quat="0.0485483 0.162107 -0.144842 -0.974877" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.111225 0.0382267 0.001" pos="-0.0209728 -0.374814 0.856377" quat="0.302082 0.141967 0.458689 0.823527" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0958263 0.0389346 0.001" pos="-0.296359 -0.46546 0.779218" quat="0.305666 -0.108987 -0.0126282 -0.945796" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0716775 0.0308297 0.001" pos="0.384278 -0.423888 0.720988" quat="0.609115 -0.673991 0.067525 0.412499" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.101383 0.031879 0.001" pos="0.408392 -0.466349 0.714149" quat="0.923391 0.0840424 0.351992 0.128012" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0925787 0.031769 0.001" pos="0.0493655 -0.447515 0.627959" quat="0.453922 -0.530304 -0.556833 0.450189" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.10927 0.0456804 0.001" pos="0.116801 -0.748813 0.588476" quat="0.559479 -0.16124 -0.162944 -0.796514" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0891641 0.0350777 0.001" pos="0.0387229 -0.690563 0.648334" quat="0.563659 -0.139928 0.170985 -0.79591" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0780345 0.033019 0.001" pos="-0.359206 -0.643476 0.530264" quat="0.299599 0.433658 0.0700229 -0.846923" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0793679 0.0339351 0.001" pos="0.0119489 -0.519606 0.86147" quat="0.368356 -0.0615231 0.0260559 -0.927281" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.109251 0.0364355 0.001" pos="0.143603 -0.675868 0.667503" quat="0.423729 -0.44484 -0.218007 -0.758316" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.107711 0.0479369 0.001" pos="0.147658 -0.687558 0.641375" quat="0.891856 0.107841 -0.0609827 -0.435022" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.064107 0.0262685 0.001" pos="-0.0197011 -0.485287 0.620849" quat="0.556661 -0.0849972 -0.0512315 0.824791" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0473037 0.0186718 0.001" pos="0.330962 -0.472201 0.848533" quat="0.595484 0.357383 -0.390798 0.604114" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.074508 0.0324557 0.001" pos="0.29115 -0.499178 0.855485" quat="0.61266 -0.383428 -0.528104 -0.4458" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.067548 0.0231717 0.001" pos="0.298077 -0.402436 0.857399" quat="0.682141 0.216312 0.045482 0.697011" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0479879 0.015 0.001" pos="0.0978175 -0.59787 0.637888" quat="0.777308 -0.496284 0.12725 -0.365107" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0971656 0.0422694 0.001" pos="-0.276889 -0.583542 0.739127" quat="0.496595 0.200975 0.00148745 -0.844394" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.103113 0.041562 0.001" pos="0.107722 -0.492643 0.695433" quat="0.661079 0.461233 0.0576227 0.588998" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.12441 0.05 0.001" pos="-0.0612152 -0.559819 0.681567" quat="0.0574269 0.139803 -0.105131 0.982906" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0436879 0.0163864 0.001" pos="0.162824 -0.523141 0.887423" quat="0.933494 -0.0466235 0.0081324 -0.355456" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.046015 0.015 0.001" pos="-0.218555 -0.423644 0.789532" quat="0.154091 -0.00936532 -0.268326 0.950878" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0765373 0.0319347 0.001" pos="-0.389967 -0.4795 0.568482" quat="0.533933 -0.205839 0.0197888 0.81985" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0689657 0.0247376 0.001" pos="0.333439 -0.549925 0.780964" quat="0.869697 0.277986 -0.245325 -0.325832" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.043885 0.0172691 0.001" pos="0.344923 -0.566415 0.834008" quat="0.904288 0.0933717 0.0922117 -0.406254" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.054956 0.0180091 0.001" pos="0.339164 -0.407667 0.841843" quat="0.609039 0.26233 -0.330698 0.671486" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.047613 0.015 0.001" pos="-0.176906 -0.405732 0.802563" quat="0.780007 0.249783 -0.533523 0.21107" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0404292 0.0160406 0.001" pos="-0.380119 -0.582051 0.577384" quat="0.165651 -0.363894 -0.261641 0.878456" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0938882 0.0385945 0.001" pos="-0.333326 -0.631802 0.506997" quat="0.137364 0.496243 -0.134 -0.84671" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0721277 0.0317762 0.001" pos="-0.372836 -0.588055 0.662931" quat="0.293176 -0.344761 -0.331952 -0.827645" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.117262 0.0431792 0.001" pos="-0.407409 -0.471531 0.68258" quat="0.392217 0.374758 0.0121791 0.839984" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0802881 0.0308604 0.001" pos="-0.254301 -0.439401 0.786401" quat="-0.001592 0.0434369 0.39498 0.917661" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0709619 0.0231771 0.001" pos="0.025281 -0.381853 0.874779" quat="0.466015 0.0521064 0.0866336 0.878982" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0993554 0.03246 0.001" pos="0.0594196 -0.340302 0.894862" quat="0.650269 0.146685 0.0547393 0.743395" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0577328 0.0211279 0.001" pos="0.267304 -0.463376 0.81153" quat="0.57683 0.362523 -0.523627 0.511526" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.074937 0.0280369 0.001" pos="-0.00959565 -0.435284 0.859154" quat="0.128496 0.0467917 0.513936 0.846858" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0918431 0.0290556 0.001" pos="-0.0686714 -0.477875 0.627217" quat="0.402064 -0.0047193 0.176367 0.898452" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0451306 0.0165658 0.001" pos="-0.385136 -0.56598 0.611397" quat="0.384196 -0.0609528 -0.211562 0.896616" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0990465 0.0396146 0.001" pos="0.0486307 -0.496501 0.70293" quat="0.590229 0.215166 -0.145184 0.764365" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0988735 0.0331289 0.001" pos="-0.401042 -0.570741 0.694292" quat="-0.0044415 0.471594 0.349526 0.809574" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0665377 0.0204041 0.001" pos="0.0437395 -0.525911 0.935332" quat="0.561414 -0.273312 0.121482 -0.771594" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.062873 0.0264878 0.001" pos="0.0479615 -0.384253 0.855278" quat="0.512906 0.169616 0.218368 0.812695" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0492716 0.0174025 0.001" pos="-0.125253 -0.747831 0.767004" quat="0.0699097 0.664938 0.0528435 0.74174" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0437472 0.0150285 0.001" pos="-0.168061 -0.383815 0.797983" quat="0.659955 0.0694165 -0.0314213 0.747431" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0575247 0.0254529 0.001" pos="0.324268 -0.545479 0.753184" quat="0.937163 0.0416424 0.125262 -0.322956" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.10353 0.0320368 0.001" pos="0.112613 -0.463794 0.637449" quat="0.806121 0.164036 0.0120006 0.568434" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.100498 0.0332838 0.001" pos="0.317514 -0.591858 0.868694" quat="0.767639 -0.0515543 -0.130648 -0.625303" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0902085 0.029774 0.001" pos="-0.31529 -0.51774 0.724954" quat="0.228481 0.180977 0.36282 -0.885102" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0608726 0.019399 0.001" pos="-0.197751 -0.780881 0.648987" quat="0.517095 0.241182 0.104665 -0.814549" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.120093 0.0437824 0.001" pos="0.0770469 -0.199462 0.681212" quat="0.902176 0.0819579 0.100343 0.411452" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0524561 0.0217522 0.001" pos="-0.19265 -0.334967 0.775469" quat="0.797062 -0.168722 -0.237351 0.529046" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.111105 0.0471051 0.001" pos="0.173047 -0.604681 0.627748" quat="0.973679 -0.0561814 0.0491915 -0.215343" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0606504 0.021499 0.001" pos="-0.146576 -0.36907 0.798775" quat="0.739691 0.206762 0.0450816 0.638807" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0553665 0.017387 0.001" pos="0.0447549 -0.590953 0.68594" quat="0.857149 0.222358 -0.427569 -0.181761" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.120429 0.05 0.001" pos="0.333519 -0.556148 0.917146" quat="0.629426 0.431455 -0.472867 0.44053" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0983251 0.0316614 0.001" pos="-0.193213 -0.858958 0.726031" quat="0.719565 0.248078 -0.240085 -0.60253" material="leaf"/>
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
    <body name="avocado" pos="-0.00639677 -0.354696 0.607076" quat="0.993312 -0.0558381 0.101065 0">
      <geom name="avocado_body" type="ellipsoid" size="0.020915 0.020915 0.023051" pos="0 0 -0.00284875" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0179606 0.0179606 0.0221534" pos="0 0 0.00374631" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0238997 0.00212684 -0.00175406 0.0537971" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00212684 -0.00175406 0.0537971 0.00850736 -0.00701622 0.0836944" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00850736 -0.00701622 0.0836944 0.0191416 -0.0157865 0.113592" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.046122 0.0128424 0.627117" xyaxes="-0.99421 -0.107459 0 0.00581683 -0.0538174 0.998534" fovy="69.4"/>
  </worldbody>
</mujoco>
