<mujoco model="hard-v1-095">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.321106" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.321106 0.0200742 -0.45461 0.475254" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0200742 -0.45461 0.475254 0.0832843 -0.432481 0.56863" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.0832843 -0.432481 0.56863 0.153963 -0.423382 0.616953" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.0832843 -0.432481 0.56863 0.106162 -0.368462 0.623901" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.0832843 -0.432481 0.56863 0.101241 -0.377352 0.620176" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.0200742 -0.45461 0.475254 -0.0322212 -0.435411 0.562624" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.0322212 -0.435411 0.562624 -0.0825341 -0.397135 0.587682" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.0322212 -0.435411 0.562624 -0.083128 -0.410628 0.593387" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.0322212 -0.435411 0.562624 -0.0726785 -0.376889 0.598111" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.0200742 -0.45461 0.475254 0.0591412 -0.361982 0.545179" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.0591412 -0.361982 0.545179 0.105158 -0.306163 0.565203" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.0591412 -0.361982 0.545179 0.0473654 -0.289485 0.599597" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.321106 -0.046197 -0.495708 0.558575" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="-0.046197 -0.495708 0.558575 -0.168287 -0.50232 0.699876" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="-0.168287 -0.50232 0.699876 -0.198291 -0.473828 0.836927" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="-0.168287 -0.50232 0.699876 -0.225463 -0.544625 0.800229" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="-0.046197 -0.495708 0.558575 -0.184176 -0.494533 0.695511" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.184176 -0.494533 0.695511 -0.260129 -0.540351 0.773166" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.184176 -0.494533 0.695511 -0.241947 -0.523617 0.79978" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.184176 -0.494533 0.695511 -0.217713 -0.496309 0.844455" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.321106 -0.0621923 -0.672201 0.526024" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="-0.0621923 -0.672201 0.526024 -0.146523 -0.852137 0.588873" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="-0.146523 -0.852137 0.588873 -0.211497 -0.93186 0.677652" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="-0.146523 -0.852137 0.588873 -0.212093 -0.946789 0.57174" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="-0.0621923 -0.672201 0.526024 -0.141694 -0.729091 0.703061" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="-0.141694 -0.729091 0.703061 -0.162825 -0.739609 0.857911" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="-0.141694 -0.729091 0.703061 -0.158804 -0.771484 0.856793" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.012" fromto="0.01 -0.5 0.321106 0.0508768 -0.637697 0.514558" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00848528" fromto="0.0508768 -0.637697 0.514558 0.10944 -0.760094 0.573593" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.006" fromto="0.10944 -0.760094 0.573593 0.178364 -0.804944 0.651261" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.006" fromto="0.10944 -0.760094 0.573593 0.158087 -0.795377 0.644496" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00848528" fromto="0.0508768 -0.637697 0.514558 0.045701 -0.770611 0.610113" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.045701 -0.770611 0.610113 0.0377812 -0.838564 0.714735" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.045701 -0.770611 0.610113 0.0187375 -0.865045 0.644774" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.045701 -0.770611 0.610113 0.0639891 -0.871984 0.629186" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.012" fromto="0.01 -0.5 0.321106 0.129399 -0.521244 0.516407" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="0.129399 -0.521244 0.516407 0.218171 -0.46383 0.605535" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="0.218171 -0.46383 0.605535 0.31155 -0.439132 0.651443" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="0.218171 -0.46383 0.605535 0.299445 -0.398421 0.639434" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="0.218171 -0.46383 0.605535 0.291998 -0.397743 0.645704" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.0069282" fromto="0.129399 -0.521244 0.516407 0.246525 -0.566877 0.629149" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.004" fromto="0.246525 -0.566877 0.629149 0.291312 -0.629076 0.705661" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.004" fromto="0.246525 -0.566877 0.629149 0.342955 -0.53123 0.692098" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.004" fromto="0.246525 -0.566877 0.629149 0.319456 -0.621273 0.704648" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.0069282" fromto="0.129399 -0.521244 0.516407 0.278455 -0.525155 0.5936" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.004" fromto="0.278455 -0.525155 0.5936 0.365388 -0.485535 0.630805" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.004" fromto="0.278455 -0.525155 0.5936 0.356371 -0.555202 0.685823" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.004" fromto="0.278455 -0.525155 0.5936 0.335305 -0.484092 0.669657" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.003" fromto="-0.168287 -0.50232 0.699876 -0.0166161 -0.326871 0.640609" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0840129 0.0324075 0.001" pos="0.225916 -0.729303 0.673427" quat="0.91534 0.0684117 -0.131628 0.374362" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0415906 0.015 0.001" pos="0.0170741 -0.84235 0.645285" quat="0.366831 -0.228956 -0.118413 -0.893864" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0494919 0.0171276 0.001" pos="0.196039 -0.453324 0.581989" quat="0.92394 -0.162178 0.287527 -0.193289" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0684 0.0255233 0.001" pos="0.335762 -0.65003 0.62734" quat="0.882859 0.0526453 0.286729 -0.368205" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.117386 0.037915 0.001" pos="0.160376 -0.249446 0.650656" quat="0.948949 0.153891 -0.182627 0.206061" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.122694 0.05 0.001" pos="-0.00900174 -0.255026 0.590751" quat="0.762743 -0.386585 -0.20607 0.475721" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0656237 0.028335 0.001" pos="0.236726 -0.6509 0.758342" quat="0.227305 -0.348588 -0.149913 -0.896853" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.116324 0.0407153 0.001" pos="-0.151408 -0.922622 0.784442" quat="0.707329 -0.432355 -0.466949 -0.307755" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0615433 0.0210951 0.001" pos="0.0973218 -0.886638 0.713093" quat="0.788482 -0.516943 0.192134 -0.272306" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.12284 0.0394273 0.001" pos="0.196132 -0.295955 0.602844" quat="0.820713 -0.0749394 -0.0111959 0.566294" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0973339 0.0326652 0.001" pos="0.414144 -0.614579 0.716676" quat="0.81826 -0.383813 0.0647308 -0.423022" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0759714 0.0236256 0.001" pos="0.148934 -0.442494 0.705072" quat="0.269401 -0.637136 -0.136237 -0.709169" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.123444 0.0467088 0.001" pos="-0.213234 -0.860588 0.820573" quat="0.478855 -0.248846 0.284533 -0.792348" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0421539 0.0185735 0.001" pos="0.342973 -0.519264 0.723287" quat="0.513172 0.429099 -0.18609 0.719652" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.11 0.042042 0.001" pos="-0.330515 -0.896561 0.684248" quat="0.12892 0.0582211 0.192383 0.971071" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.122781 0.0423186 0.001" pos="0.107562 -0.945527 0.59227" quat="0.890639 -0.0943492 0.2254 -0.383478" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0534125 0.0207738 0.001" pos="0.303902 -0.685127 0.696972" quat="0.641922 -0.101628 0.14728 -0.745598" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.086901 0.0389444 0.001" pos="-0.23477 -0.961497 0.475907" quat="0.316519 0.52247 0.269789 -0.744349" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0584874 0.0206156 0.001" pos="0.230653 -0.840505 0.613822" quat="0.921957 -0.0759254 0.295899 -0.238064" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.104282 0.0382377 0.001" pos="0.36484 -0.481853 0.63432" quat="0.952175 0.213906 -0.0992311 -0.194321" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0465469 0.0150333 0.001" pos="0.318113 -0.490306 0.719479" quat="0.633881 0.191059 -0.28648 0.692547" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0746351 0.0248356 0.001" pos="0.318655 -0.367628 0.608655" quat="0.821783 -0.0404492 0.181773 0.538512" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0528237 0.0213214 0.001" pos="-0.230178 -0.947247 0.510345" quat="0.169781 0.543618 0.134641 -0.81088" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0426169 0.015 0.001" pos="-0.19756 -0.802822 0.82618" quat="0.343482 -0.132057 0.363297 -0.855919" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0465689 0.0195768 0.001" pos="-0.165979 -0.89285 0.698027" quat="0.800223 -0.0134528 -0.598557 0.0345223" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.1173 0.0471535 0.001" pos="0.316258 -0.302421 0.552519" quat="0.759632 -0.0203767 0.41127 0.50339" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0427974 0.015 0.001" pos="-0.00841201 -0.894679 0.603238" quat="0.417826 0.30092 0.27531 -0.811833" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0922258 0.0326328 0.001" pos="0.165009 -0.274539 0.482189" quat="0.843487 -0.261746 0.368345 0.290413" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.108652 0.0360409 0.001" pos="-0.331919 -0.543585 0.847899" quat="0.159794 -0.112527 0.504914 -0.840753" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.108485 0.0442244 0.001" pos="0.388236 -0.659967 0.64332" quat="0.956334 0.113562 0.177315 -0.202703" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.108968 0.0370624 0.001" pos="0.264809 -0.287181 0.608771" quat="0.610112 -0.229541 -0.0707537 0.755029" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0868908 0.027465 0.001" pos="0.382656 -0.510691 0.637123" quat="0.918746 0.0695508 0.0472785 -0.385789" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.119599 0.0425831 0.001" pos="0.247327 -0.361997 0.541906" quat="0.880548 -0.267316 0.2179 0.325111" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0541914 0.0197187 0.001" pos="-0.111912 -0.410469 0.551662" quat="0.0540841 -0.169789 0.164397 0.970165" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0599302 0.021926 0.001" pos="0.317895 -0.351736 0.584661" quat="0.795011 0.0156523 0.462634 0.392023" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0528266 0.0188283 0.001" pos="-2.10584e-05 -0.837525 0.631685" quat="0.296577 -0.205914 0.209341 -0.908745" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.108705 0.0391858 0.001" pos="-0.00146203 -0.94955 0.676723" quat="0.522707 0.261078 -0.107824 -0.804357" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.113355 0.042324 0.001" pos="-0.0415396 -0.318225 0.664341" quat="0.398057 0.655954 0.176842 0.616443" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.054155 0.0218894 0.001" pos="-0.179247 -0.446103 0.872422" quat="0.815685 0.33581 -0.0553093 0.467793" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.108562 0.0365994 0.001" pos="-0.302849 -0.935644 0.614951" quat="0.137176 -0.119116 -0.26156 -0.947935" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0540817 0.0211688 0.001" pos="-0.146197 -0.714752 0.894139" quat="0.681336 0.356416 -0.0639639 0.636127" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0695524 0.0289498 0.001" pos="0.157633 -0.3266 0.582849" quat="0.904151 0.12643 0.284972 0.292092" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.108348 0.0468615 0.001" pos="0.176458 -0.891905 0.636079" quat="0.984787 0.0302664 -0.0491048 -0.16391" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.104944 0.0353598 0.001" pos="-0.180434 -0.884712 0.835574" quat="0.634078 0.0239055 0.00827069 -0.772855" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.1171 0.0356738 0.001" pos="0.301661 -0.573904 0.817954" quat="0.564769 0.402134 -0.442286 0.568953" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0804365 0.0257696 0.001" pos="0.285673 -0.611921 0.786606" quat="-0.104135 0.604327 0.149263 0.77567" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.105706 0.0437167 0.001" pos="0.367495 -0.365687 0.645019" quat="0.675083 -0.230198 -0.302774 0.632139" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0577877 0.0218508 0.001" pos="0.227484 -0.796006 0.62255" quat="0.953998 0.258069 0.146108 -0.0440543" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.064884 0.0253464 0.001" pos="-0.0308344 -0.820745 0.751557" quat="0.0983635 0.246686 0.068649 0.961643" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0441598 0.0167724 0.001" pos="-0.2711 -0.501182 0.820678" quat="0.0344372 -0.0278105 0.496686 -0.866801" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0594464 0.0189992 0.001" pos="-0.258061 -0.489204 0.77296" quat="0.00349663 -0.0208593 0.325219 -0.945402" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0586896 0.0217138 0.001" pos="0.225538 -0.796243 0.598178" quat="0.942932 -0.251749 0.216021 0.0289093" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0923029 0.0306422 0.001" pos="0.142684 -0.801827 0.75241" quat="0.027562 0.577049 -0.0138117 0.816127" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.103822 0.0453451 0.001" pos="0.26187 -0.687287 0.781484" quat="0.390594 -0.346566 -0.118105 -0.844618" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.116041 0.0397145 0.001" pos="-0.199573 -0.379155 0.565483" quat="0.0162959 0.124735 0.0600519 -0.990237" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.120675 0.0417589 0.001" pos="0.405606 -0.6105 0.607223" quat="0.915596 0.318243 0.209286 -0.128855" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.096886 0.0390238 0.001" pos="-0.277657 -0.589671 0.856042" quat="0.441725 -0.188693 0.230316 -0.846303" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0403877 0.015 0.001" pos="0.189459 -0.835257 0.622291" quat="0.845286 -0.262108 0.336826 -0.321464" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.106354 0.0441666 0.001" pos="-0.192668 -0.387657 0.583503" quat="0.0429127 0.0614891 -0.0258368 -0.99685" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.071684 0.0233184 0.001" pos="-0.236869 -0.494454 0.831729" quat="0.532765 0.47877 -0.300475 0.629805" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.051457 0.0165507 0.001" pos="0.11918 -0.419461 0.654903" quat="0.810007 -0.168934 -0.488976 -0.276138" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0779865 0.0345095 0.001" pos="0.204819 -0.729814 0.684541" quat="0.844853 -0.124756 -0.380378 0.354927" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0584423 0.0233043 0.001" pos="0.151219 -0.867827 0.677769" quat="0.508071 -0.238867 0.0335411 -0.82685" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.103613 0.0422145 0.001" pos="0.264761 -0.591947 0.811841" quat="0.520596 0.361083 -0.485876 0.602099" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.111853 0.0342801 0.001" pos="-0.343652 -0.448318 0.804682" quat="0.305987 0.0636391 0.124186 0.941754" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.045523 0.0175085 0.001" pos="-0.111256 -0.716653 0.875537" quat="0.954719 -0.0837991 -0.225596 0.174917" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0997503 0.0411071 0.001" pos="-0.331074 -0.49897 0.840084" quat="0.0123625 -0.0061346 -0.0696812 -0.997474" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0632959 0.0271185 0.001" pos="-0.000824382 -0.32494 0.636347" quat="0.103328 -0.391218 -0.109995 -0.90784" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0533857 0.0194546 0.001" pos="-0.259282 -0.46238 0.81462" quat="0.491047 0.284686 0.0669991 0.820572" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0948403 0.0341898 0.001" pos="-0.237833 -0.646488 0.790561" quat="0.76689 -0.115639 -0.00806977 -0.631223" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.104179 0.0365869 0.001" pos="-0.333481 -0.456921 0.779083" quat="0.247474 -0.100595 -0.340913 0.901341" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.116944 0.0415245 0.001" pos="0.113672 -0.95653 0.63956" quat="0.914001 -0.156062 0.0839344 -0.364969" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0430447 0.0151649 0.001" pos="0.310246 -0.591723 0.689609" quat="0.843268 0.0267006 -0.369013 -0.389891" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0635238 0.0243769 0.001" pos="0.201543 -0.411736 0.559664" quat="0.93637 -0.0794307 0.321103 0.117452" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0699002 0.0238897 0.001" pos="0.313615 -0.677533 0.64341" quat="0.795384 0.2682 0.125316 -0.528895" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0886236 0.0325035 0.001" pos="0.160482 -0.905736 0.646148" quat="0.982641 -0.00338779 -0.0827185 -0.166019" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0846496 0.025607 0.001" pos="-0.290172 -0.428485 0.85337" quat="0.358045 -0.0907352 -0.34373 0.863377" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0830818 0.0253771 0.001" pos="0.305684 -0.398039 0.724023" quat="0.781717 0.153157 -0.563597 0.218677" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0851355 0.0303677 0.001" pos="-0.276221 -0.986642 0.62439" quat="0.398664 0.133737 0.392741 -0.817885" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0880737 0.0327061 0.001" pos="0.268296 -0.297771 0.637465" quat="0.612996 -0.0962232 -0.057569 0.782089" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0898655 0.0364137 0.001" pos="-0.175906 -0.599024 0.769687" quat="0.821639 -0.0202064 -0.248523 -0.512579" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0737849 0.0290115 0.001" pos="0.341599 -0.573928 0.759885" quat="0.682514 -0.356237 -0.392795 -0.502973" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0861879 0.0310351 0.001" pos="0.110427 -0.419063 0.698968" quat="0.736285 -0.155103 -0.590141 -0.292508" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0463594 0.0173522 0.001" pos="-0.136994 -0.420358 0.574716" quat="0.205714 -0.0458843 0.648254 -0.731672" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0610212 0.0259809 0.001" pos="0.389787 -0.494745 0.644613" quat="0.888876 0.133861 0.383321 0.212241" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0871459 0.0264414 0.001" pos="0.323371 -0.688485 0.632903" quat="0.576138 0.562097 -0.17493 -0.567019" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0801426 0.0304974 0.001" pos="-0.0799609 -0.820644 0.877266" quat="0.815173 0.499835 -0.237153 -0.171511" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0945186 0.0334893 0.001" pos="0.207233 -0.375521 0.603344" quat="0.968327 0.241091 0.0260363 0.0594995" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0650967 0.0203097 0.001" pos="0.336482 -0.628531 0.687732" quat="0.534853 -0.407332 0.318245 -0.668381" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0569583 0.0236323 0.001" pos="-0.0300307 -0.810366 0.608461" quat="0.133664 0.0345738 0.275278 -0.951399" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0854424 0.0272992 0.001" pos="0.232265 -0.456941 0.563743" quat="0.909027 -0.251904 0.317898 -0.0956817" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.104867 0.0453302 0.001" pos="-0.271295 -0.743311 0.854954" quat="0.111742 0.0774012 -0.256539 0.956928" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0903246 0.0399151 0.001" pos="-0.0616843 -0.827967 0.731522" quat="0.102698 0.109804 -0.647663 0.746946" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0647097 0.0277419 0.001" pos="0.0576856 -0.328438 0.580386" quat="0.504319 0.0190533 0.290371 0.813009" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0405633 0.015 0.001" pos="0.35305 -0.602183 0.659153" quat="0.78448 -0.0785215 0.137429 -0.599616" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.076567 0.03423 0.001" pos="0.377546 -0.615147 0.690323" quat="0.981835 -0.18121 0.0315365 0.046562" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.11646 0.0491287 0.001" pos="0.363437 -0.427067 0.742515" quat="0.803064 -0.366416 -0.381771 -0.274003" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0652224 0.0206821 0.001" pos="-0.126628 -0.347375 0.546594" quat="0.223964 -0.337032 0.0605399 0.912461" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0897999 0.0358177 0.001" pos="-0.109375 -0.841872 0.762605" quat="0.824764 -0.0599941 0.0193391 -0.561953" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0966888 0.0355112 0.001" pos="0.303384 -0.339775 0.626661" quat="0.783331 -0.0463175 0.00938687 0.619806" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0816905 0.0289488 0.001" pos="-0.13588 -0.370422 0.513667" quat="0.13033 -0.432658 -0.0869364 0.887842" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0423146 0.015 0.001" pos="-0.0706871 -0.341571 0.595245" quat="0.775331 0.0470415 -0.0469863 0.628046" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.10422 0.0403229 0.001" pos="-0.22378 -0.611269 0.829446" quat="0.618001 0.233001 -0.410654 -0.628608" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.116294 0.0444975 0.001" pos="0.389867 -0.663496 0.634286" quat="0.91104 -0.295369 0.25981 -0.123542" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0772282 0.0264733 0.001" pos="-0.0453142 -0.793247 0.669938" quat="0.0504699 -0.133705 -0.323869 -0.935246" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.107517 0.0456235 0.001" pos="-0.116759 -0.56457 0.833714" quat="0.919047 -0.0980931 -0.19632 -0.327396" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.1127 0.045667 0.001" pos="0.304791 -0.43985 0.755424" quat="0.544781 0.377969 -0.0433899 0.747309" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.116048 0.0349268 0.001" pos="0.397928 -0.58039 0.661128" quat="0.976033 -0.207761 0.0045084 0.0646066" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0484432 0.015 0.001" pos="-0.155545 -0.429947 0.841703" quat="0.900781 0.0748538 -0.108184 0.413867" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.114807 0.0344661 0.001" pos="0.0262876 -0.309894 0.726044" quat="0.201819 -0.614882 -0.119286 -0.752967" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0463661 0.0198316 0.001" pos="-0.278403 -0.567357 0.77929" quat="0.19064 0.177019 -0.0105562 -0.96551" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0755391 0.0238136 0.001" pos="0.190664 -0.401705 0.541161" quat="0.904365 0.232096 0.351973 0.0661062" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0605537 0.0212734 0.001" pos="-0.258318 -0.544589 0.775829" quat="0.345293 0.0496558 -0.225073 -0.909752" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.042803 0.0171679 0.001" pos="0.0700172 -0.867546 0.623646" quat="0.861176 -0.32773 0.198262 -0.334158" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.098561 0.0356921 0.001" pos="0.412553 -0.480572 0.623196" quat="0.941466 0.182545 0.125513 0.254098" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.105295 0.0459515 0.001" pos="0.344673 -0.531608 0.596227" quat="0.905816 0.198482 0.0515182 -0.37074" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0662546 0.0208096 0.001" pos="0.0719824 -0.369641 0.697608" quat="0.129014 -0.522526 -0.188912 -0.821361" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0486743 0.0199435 0.001" pos="0.0674722 -0.272811 0.58675" quat="0.50161 0.27788 0.00828973 0.819208" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.109477 0.0411406 0.001" pos="0.249222 -0.529828 0.733359" quat="0.275957 0.464924 -0.403607 0.738103" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0669458 0.0244754 0.001" pos="-0.136548 -0.423873 0.771668" quat="0.8345 -0.264458 -0.256924 0.409466" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0749636 0.0333199 0.001" pos="0.370064 -0.524326 0.608762" quat="0.902523 -0.215586 0.312469 0.203318" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.108742 0.0425595 0.001" pos="0.04824 -0.894276 0.751854" quat="0.771133 -0.0832603 -0.55878 -0.293575" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.095914 0.0390478 0.001" pos="-0.0626443 -0.888825 0.582345" quat="0.17748 0.281259 -0.0680768 -0.940617" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.110295 0.0466601 0.001" pos="-0.094459 -0.852515 0.741619" quat="0.823324 -0.158881 0.0766763 -0.539457" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0574169 0.024587 0.001" pos="-0.237456 -0.56476 0.85745" quat="0.57614 -0.178181 0.0894103 -0.792666" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0519848 0.0168287 0.001" pos="-0.246875 -0.513238 0.798286" quat="0.222012 -0.087303 0.025918 -0.970782" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0895004 0.0322446 0.001" pos="-0.205365 -0.569202 0.871509" quat="0.664434 -0.107649 -0.224902 -0.704527" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0995329 0.0303056 0.001" pos="-0.192309 -0.443746 0.852201" quat="0.738552 0.308882 -0.271794 0.534098" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0523032 0.0205987 0.001" pos="-0.164513 -0.524486 0.874548" quat="0.851451 -0.41262 -0.116153 -0.302132" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0796178 0.0349792 0.001" pos="0.112214 -0.30839 0.643678" quat="0.613044 0.520577 -0.340751 0.486893" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0896334 0.0282307 0.001" pos="-0.221883 -0.626579 0.816306" quat="0.798783 -0.192762 -0.134075 -0.553907" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.104883 0.0319173 0.001" pos="-0.239202 -0.83923 0.798758" quat="0.329634 0.174562 -0.40439 -0.835068" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.105979 0.0363893 0.001" pos="-0.161344 -0.54041 0.88842" quat="0.902162 0.138687 -0.40825 -0.0141693" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0837984 0.0367631 0.001" pos="-0.0871777 -0.444186 0.67618" quat="0.237852 -0.579842 -0.0970699 -0.773167" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0974688 0.0346464 0.001" pos="0.283223 -0.297264 0.598679" quat="0.685306 -0.0386498 0.258666 0.679672" material="leaf"/>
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
    <body name="avocado" pos="-0.0192891 -0.337698 0.551169" quat="0.999005 -0.0440664 -0.00686371 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0201636 0.0201636 0.0263539" pos="0 0 -0.00644274" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0150766 0.0150766 0.024324" pos="0 0 0.00847265" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0307966 0.000433981 0.000323503 0.0505313" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000433981 0.000323503 0.0505313 0.00173592 0.00129401 0.0702661" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00173592 0.00129401 0.0702661 0.00390583 0.00291152 0.0900008" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0114777 -0.0596492 0.568637" xyaxes="-0.993934 0.109981 0 -0.00685409 -0.0619426 0.998056" fovy="69.4"/>
  </worldbody>
</mujoco>
