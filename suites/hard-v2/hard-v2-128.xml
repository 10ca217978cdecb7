<mujoco model="hard-v2-128">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.250575" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.250575 0.039653 -0.590508 0.401055" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.039653 -0.590508 0.401055 0.116188 -0.663354 0.42183" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.116188 -0.663354 0.42183 0.183525 -0.675139 0.424234" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.116188 -0.663354 0.42183 0.183473 -0.689336 0.448744" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.039653 -0.590508 0.401055 0.10555 -0.580371 0.489688" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="0.10555 -0.580371 0.489688 0.142439 -0.59699 0.562496" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.10555 -0.580371 0.489688 0.175639 -0.567481 0.520744" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.10555 -0.580371 0.489688 0.173894 -0.591581 0.544208" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.039653 -0.590508 0.401055 0.0353634 -0.613816 0.536017" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.0353634 -0.613816 0.536017 0.0614717 -0.648625 0.614102" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.0353634 -0.613816 0.536017 0.0672118 -0.642758 0.62098" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.250575 0.0651344 -0.498975 0.439473" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="0.0651344 -0.498975 0.439473 0.0848348 -0.426655 0.546495" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="0.0848348 -0.426655 0.546495 0.0890052 -0.417873 0.631762" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.0848348 -0.426655 0.546495 0.058676 -0.344689 0.603625" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.0848348 -0.426655 0.546495 0.0684509 -0.400688 0.624526" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.0651344 -0.498975 0.439473 0.0824975 -0.514383 0.563431" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.0824975 -0.514383 0.563431 0.0724671 -0.502822 0.649978" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.0824975 -0.514383 0.563431 0.0968145 -0.537521 0.6371" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.0824975 -0.514383 0.563431 0.101438 -0.534845 0.638527" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.0651344 -0.498975 0.439473 0.152094 -0.501064 0.528621" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.152094 -0.501064 0.528621 0.187122 -0.516638 0.611257" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.152094 -0.501064 0.528621 0.227652 -0.50194 0.565348" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.250575 -0.0418638 -0.457035 0.410224" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="-0.0418638 -0.457035 0.410224 -0.0631572 -0.458068 0.527365" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.0631572 -0.458068 0.527365 -0.0818912 -0.408741 0.582023" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.0631572 -0.458068 0.527365 -0.100676 -0.487453 0.605899" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.0631572 -0.458068 0.527365 -0.0750001 -0.473368 0.598825" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00848528" fromto="-0.0418638 -0.457035 0.410224 -0.0272001 -0.367189 0.501157" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.006" fromto="-0.0272001 -0.367189 0.501157 -0.0404742 -0.285127 0.523976" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.006" fromto="-0.0272001 -0.367189 0.501157 0.0139957 -0.33148 0.580497" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.012" fromto="0.01 -0.5 0.250575 -0.107099 -0.620051 0.458839" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00848528" fromto="-0.107099 -0.620051 0.458839 -0.286422 -0.690944 0.53121" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.006" fromto="-0.286422 -0.690944 0.53121 -0.422378 -0.749406 0.544628" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.006" fromto="-0.286422 -0.690944 0.53121 -0.44787 -0.69236 0.526335" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00848528" fromto="-0.107099 -0.620051 0.458839 -0.180848 -0.61291 0.65187" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="-0.180848 -0.61291 0.65187 -0.198331 -0.588667 0.808904" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.180848 -0.61291 0.65187 -0.198428 -0.568129 0.796812" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="-0.180848 -0.61291 0.65187 -0.214023 -0.646322 0.77145" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.003" fromto="-0.188057 -0.594548 0.711301 -0.00190958 -0.385347 0.669243" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0835835 0.0261508 0.001" pos="-0.473486 -0.718465 0.471668" quat="0.151176 -0.402069 0.0094057 0.902994" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.101242 0.0451292 0.001" pos="-0.308512 -0.594466 0.823271" quat="0.141309 -0.0807452 -0.261829 -0.951293" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0729184 0.0302609 0.001" pos="-0.0392302 -0.541997 0.623603" quat="0.877623 0.184969 -0.292061 -0.332062" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0431121 0.0157074 0.001" pos="-0.239416 -0.566768 0.746999" quat="0.284047 0.0557604 0.0793826 0.95389" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0975482 0.0399566 0.001" pos="-0.460837 -0.751842 0.587806" quat="0.0648838 -0.407452 0.537259 -0.735612" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0785175 0.0311917 0.001" pos="-0.474115 -0.729844 0.471336" quat="0.0685202 -0.443701 -0.0771063 0.890218" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0939653 0.0360906 0.001" pos="-0.18236 -0.482529 0.600451" quat="0.0426055 -0.0382904 0.135158 -0.989167" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0655318 0.0214866 0.001" pos="-0.0604507 -0.55045 0.577093" quat="0.751514 -0.273739 0.143765 -0.582774" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.10629 0.0445007 0.001" pos="0.215759 -0.485283 0.57721" quat="0.768565 -0.32131 -0.370814 0.410567" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.112142 0.0365145 0.001" pos="0.0324346 -0.561367 0.696498" quat="0.57448 0.265473 -0.313356 0.708029" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0569585 0.0193567 0.001" pos="0.17501 -0.652708 0.536125" quat="0.876676 -0.0737549 0.139889 -0.454346" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.120549 0.05 0.001" pos="-0.0639162 -0.371542 0.62281" quat="0.105375 -0.0251483 -0.173533 0.978851" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.103493 0.032036 0.001" pos="0.0573529 -0.251844 0.496154" quat="0.910102 0.238582 0.155759 0.300885" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.121688 0.05 0.001" pos="0.304435 -0.39878 0.52039" quat="0.884797 -0.0468254 0.16055 0.434932" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0713595 0.0259087 0.001" pos="0.210775 -0.562758 0.528274" quat="0.98386 -0.0295966 0.0494324 0.16941" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0689092 0.0223456 0.001" pos="-0.00833398 -0.482915 0.655954" quat="0.114697 0.062597 0.117913 0.98439" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0857567 0.0262 0.001" pos="0.260247 -0.631248 0.421533" quat="0.940792 -0.0621927 0.119583 0.311034" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.1036 0.0400495 0.001" pos="0.196505 -0.76964 0.372907" quat="0.71578 0.3956 0.0671427 -0.571535" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0632129 0.0217419 0.001" pos="0.10899 -0.350313 0.578244" quat="0.801001 -0.0771944 -0.134026 0.578338" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0469917 0.0152307 0.001" pos="-0.0861459 -0.269261 0.560796" quat="0.244074 0.263144 -0.274927 0.891963" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0625842 0.0211061 0.001" pos="0.140741 -0.662378 0.607049" quat="0.885495 0.437862 0.0192016 -0.154293" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.046462 0.0156371 0.001" pos="-0.47556 -0.742228 0.505607" quat="0.328469 0.392248 -0.396011 -0.762512" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0512729 0.0162327 0.001" pos="0.119266 -0.458792 0.666204" quat="0.894115 -0.231595 -0.218493 0.314932" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.114453 0.0396377 0.001" pos="0.192063 -0.510793 0.698877" quat="0.564564 -0.801997 -0.0851823 -0.175537" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.10411 0.0458002 0.001" pos="0.247767 -0.600039 0.455982" quat="0.90588 0.200164 0.00882231 0.373145" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0466542 0.0206224 0.001" pos="0.0539026 -0.709463 0.607571" quat="0.657205 -0.0818421 0.171425 -0.729381" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.118103 0.0415627 0.001" pos="0.0139656 -0.628741 0.631766" quat="0.394522 -0.222223 0.214041 -0.865538" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.114808 0.0386768 0.001" pos="-0.475488 -0.763312 0.595063" quat="0.399834 -0.10961 -0.424719 -0.804818" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.119232 0.0412873 0.001" pos="0.162694 -0.541066 0.634907" quat="0.643584 0.39993 -0.453241 0.469498" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.111147 0.0351358 0.001" pos="0.0451673 -0.48081 0.615615" quat="0.976649 0.0114373 -0.20674 -0.0573138" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0581917 0.0189258 0.001" pos="-0.0180095 -0.436538 0.617429" quat="0.925129 0.112813 -0.23941 0.2722" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.072453 0.0274113 0.001" pos="-0.122726 -0.531635 0.780851" quat="0.884552 -0.356295 -0.204332 0.221067" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0571975 0.0209365 0.001" pos="-0.159234 -0.530305 0.810062" quat="0.854268 0.17888 -0.00169499 0.488083" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.118532 0.0475052 0.001" pos="-0.155421 -0.674221 0.857812" quat="0.804404 -0.0824139 -0.306045 -0.502472" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.09331 0.0296813 0.001" pos="0.257655 -0.535526 0.504547" quat="0.779831 -0.527764 0.0070068 0.336571" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.108602 0.0375016 0.001" pos="-0.307835 -0.575136 0.728633" quat="0.112855 0.0511963 0.0106494 0.992234" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0845641 0.0360084 0.001" pos="0.0543486 -0.627225 0.643033" quat="0.507281 0.172984 -0.329091 -0.777458" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.116623 0.0425887 0.001" pos="-0.273375 -0.480717 0.815207" quat="0.449677 -0.112776 -0.265267 0.845403" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0992001 0.0309983 0.001" pos="0.175293 -0.465514 0.546165" quat="0.751763 -0.182673 -0.337347 0.536358" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.100535 0.037497 0.001" pos="0.146041 -0.579615 0.641961" quat="0.663082 0.664188 0.0861366 0.334302" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.121165 0.05 0.001" pos="-0.0440304 -0.233807 0.650049" quat="0.365641 0.594347 -0.117608 0.70656" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0904962 0.0277929 0.001" pos="0.287545 -0.54821 0.496365" quat="0.889533 0.197082 0.274072 -0.307855" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.117596 0.0431579 0.001" pos="0.150213 -0.332586 0.682899" quat="0.7614 -0.486157 -0.419672 -0.0882975" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0992778 0.0306968 0.001" pos="0.0295182 -0.414321 0.657671" quat="0.656654 -0.369759 -0.154433 -0.638932" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0769734 0.0341065 0.001" pos="-0.224671 -0.737569 0.76701" quat="0.662376 0.0580591 -0.0289772 -0.746356" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0796494 0.0312922 0.001" pos="0.162678 -0.770715 0.461571" quat="0.505432 -0.523317 0.36029 -0.58384" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.061794 0.0214182 0.001" pos="-0.012612 -0.440115 0.620468" quat="0.941111 -0.0519187 -0.274485 0.190453" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.106275 0.0326403 0.001" pos="0.193667 -0.74671 0.552868" quat="0.581557 -0.465374 -0.252797 -0.617505" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.100047 0.040061 0.001" pos="-0.167678 -0.538324 0.589802" quat="0.29378 0.0757718 -0.212298 -0.928914" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0772438 0.0278767 0.001" pos="0.0095862 -0.483961 0.630537" quat="0.954148 -0.208403 -0.186237 -0.107175" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0989862 0.0317611 0.001" pos="-0.510586 -0.6828 0.52153" quat="0.319769 0.041707 0.4244 0.846105" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0605999 0.0224484 0.001" pos="0.142148 -0.633304 0.617739" quat="0.997402 0.0283125 0.0232539 0.0620276" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0606338 0.0207916 0.001" pos="0.169069 -0.559828 0.635622" quat="0.986652 0.0646316 0.000111491 -0.14947" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.113092 0.0436681 0.001" pos="0.0559565 -0.206697 0.496904" quat="0.935449 -0.00944805 0.107255 0.336663" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.108859 0.0342837 0.001" pos="0.306648 -0.508223 0.587039" quat="0.99249 -0.0958333 0.0672453 0.0354752" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0889362 0.0310263 0.001" pos="0.165413 -0.607595 0.611318" quat="0.917972 -0.0314565 0.0718796 -0.388807" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.116076 0.05 0.001" pos="-0.509572 -0.589502 0.475054" quat="0.491439 -0.134695 0.167 0.844071" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.110576 0.0407242 0.001" pos="-0.459358 -0.648626 0.545799" quat="0.305303 -0.0229185 -0.169328 0.936799" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0941502 0.0302617 0.001" pos="0.125289 -0.725503 0.586516" quat="0.876677 0.129464 0.0534438 -0.46024" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0771822 0.029268 0.001" pos="0.140746 -0.670306 0.579314" quat="0.884075 0.427907 0.0051043 -0.187831" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0600846 0.0248753 0.001" pos="-0.129381 -0.506684 0.522509" quat="0.300781 0.150729 0.0127167 -0.941621" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0734689 0.0227103 0.001" pos="-0.46987 -0.750609 0.472211" quat="0.340147 0.412477 -0.108956 -0.838028" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0520471 0.0178577 0.001" pos="0.270946 -0.465684 0.529203" quat="0.904025 0.0748153 0.320722 0.272541" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0795734 0.0278811 0.001" pos="-0.186204 -0.507157 0.575632" quat="0.136499 0.105961 0.14005 -0.974949" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0424368 0.015 0.001" pos="-0.146303 -0.571268 0.822246" quat="0.967724 0.110058 -0.139673 0.178572" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.101634 0.0455071 0.001" pos="0.013867 -0.377235 0.635511" quat="0.949837 0.021461 -0.261701 0.169889" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0975141 0.0342864 0.001" pos="0.195342 -0.617077 0.341168" quat="0.863862 0.139369 0.448054 0.183213" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0691092 0.0277315 0.001" pos="0.225107 -0.625312 0.461367" quat="0.906201 0.16845 -0.184177 0.341326" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.108226 0.0366398 0.001" pos="0.269165 -0.659624 0.368558" quat="0.900623 -0.244849 0.295384 0.204144" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.105528 0.0335066 0.001" pos="0.0211075 -0.507621 0.674429" quat="0.336703 -0.324196 0.274882 -0.840219" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0804544 0.0323906 0.001" pos="-0.157662 -0.636289 0.847993" quat="0.795435 -0.280452 -0.181139 -0.505784" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0832248 0.0331201 0.001" pos="0.0911061 -0.538999 0.614662" quat="0.200309 0.49637 0.222476 0.814861" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0740023 0.0271629 0.001" pos="-0.482906 -0.716419 0.488329" quat="0.276018 -0.289443 0.210433 0.892051" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0844891 0.0342941 0.001" pos="0.189377 -0.758235 0.391793" quat="0.777981 0.256778 0.0138497 -0.573252" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0582185 0.0217991 0.001" pos="0.0180558 -0.426578 0.624275" quat="0.0755575 -0.140569 -0.241054 -0.957301" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0534927 0.0231902 0.001" pos="0.191211 -0.757374 0.44727" quat="0.730105 -0.153087 0.150757 -0.648678" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0592201 0.0257316 0.001" pos="-0.257729 -0.530228 0.781011" quat="0.297589 0.0218188 0.109402 0.948154" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0507372 0.0185665 0.001" pos="0.0752718 -0.355245 0.58186" quat="0.950881 -0.248786 0.036345 -0.180584" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0663893 0.0275411 0.001" pos="0.144658 -0.581334 0.622825" quat="0.530142 -0.00792232 -0.309078 -0.78953" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0650076 0.0230729 0.001" pos="-0.174501 -0.497236 0.581393" quat="0.090788 0.101892 0.122143 -0.983085" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0897462 0.0276761 0.001" pos="0.0225418 -0.459175 0.620128" quat="0.957028 0.171968 -0.218317 0.0828392" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0415162 0.0165907 0.001" pos="0.02103 -0.659919 0.645668" quat="0.189928 -0.267214 -0.0478942 -0.94352" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0411459 0.0163534 0.001" pos="0.260794 -0.540413 0.541393" quat="0.858916 0.239585 0.127208 -0.434374" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0533346 0.022556 0.001" pos="0.0622107 -0.493283 0.672143" quat="0.358805 0.314791 -0.0821325 0.874883" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.103486 0.0342902 0.001" pos="-0.0204966 -0.362805 0.689025" quat="0.230223 -0.333778 -0.363455 -0.838743" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0808659 0.0284675 0.001" pos="-0.178939 -0.513151 0.689726" quat="0.716423 0.115963 0.0455673 0.68645" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.101788 0.0455237 0.001" pos="0.0163429 -0.329352 0.654061" quat="0.414716 0.130469 0.0478482 0.899277" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.113616 0.0387676 0.001" pos="0.0298044 -0.760009 0.568587" quat="0.631273 0.149414 -0.106232 -0.753581" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.115163 0.040103 0.001" pos="-0.101025 -0.30077 0.611877" quat="0.384717 0.0448218 -0.703751 0.595582" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.114313 0.0485394 0.001" pos="-0.11317 -0.595862 0.82223" quat="0.82797 0.417079 -0.21514 0.306961" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.106719 0.0418205 0.001" pos="0.0202436 -0.280308 0.514286" quat="0.561106 -0.0322177 0.514702 0.64746" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0496341 0.0169863 0.001" pos="0.0612406 -0.697246 0.570054" quat="0.72598 0.227505 -0.0650114 -0.64573" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0731939 0.030164 0.001" pos="-0.435565 -0.672779 0.530919" quat="0.312793 0.00607784 0.163369 0.935646" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0790272 0.0269067 0.001" pos="-0.0498474 -0.249766 0.442881" quat="0.499219 -0.429874 0.17899 0.73072" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.117082 0.0378705 0.001" pos="0.17729 -0.688491 0.574488" quat="0.850703 -0.484713 0.169366 -0.112572" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.077737 0.0262972 0.001" pos="-0.395912 -0.819223 0.509938" quat="0.639945 0.152334 0.0816559 -0.74873" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0787999 0.0335518 0.001" pos="0.0269816 -0.472429 0.668481" quat="0.518646 -0.0997707 -0.298858 -0.794818" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0971755 0.0295436 0.001" pos="0.250572 -0.711694 0.362501" quat="0.869818 -0.223678 0.439728 -0.00483739" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0607131 0.0248107 0.001" pos="0.121946 -0.350353 0.641164" quat="0.846853 -0.0193925 -0.0853371 0.524578" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.116616 0.0467755 0.001" pos="0.203739 -0.749633 0.342933" quat="0.77188 0.359324 0.223155 -0.474647" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.113083 0.05 0.001" pos="0.181185 -0.449327 0.516661" quat="0.763154 0.220855 0.12903 0.59344" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.11142 0.0493283 0.001" pos="-0.0217058 -0.718021 0.670085" quat="0.3143 -0.222579 0.035157 -0.922192" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.116377 0.0396125 0.001" pos="0.152404 -0.737427 0.580854" quat="0.893977 0.216514 0.0472147 -0.389483" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.117549 0.038414 0.001" pos="0.0869252 -0.543742 0.69369" quat="0.124656 -0.326344 -0.0442177 -0.935951" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0496942 0.0158378 0.001" pos="-0.0237232 -0.447123 0.625007" quat="0.919406 0.208251 -0.211733 0.257862" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0707359 0.0311496 0.001" pos="-0.150779 -0.699908 0.75144" quat="0.833106 0.329823 -0.281385 -0.343473" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.11956 0.05 0.001" pos="-0.518412 -0.666842 0.518712" quat="0.27703 -0.161796 -0.206565 0.924341" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0800357 0.0316661 0.001" pos="0.0601479 -0.312601 0.59798" quat="0.533961 -0.390074 -0.380556 0.646456" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0843267 0.0308997 0.001" pos="0.15077 -0.770008 0.46049" quat="0.581721 -0.435038 0.246046 -0.641719" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0412623 0.0180667 0.001" pos="-0.0559945 -0.263963 0.477327" quat="0.337145 -0.484592 0.000253292 0.807158" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.047888 0.0209262 0.001" pos="0.0690337 -0.355293 0.568788" quat="0.61529 -0.209328 -0.168431 0.741101" material="leaf"/>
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
    <body name="avocado" pos="-0.0112048 -0.388326 0.57962" quat="0.996081 -0.0883352 -0.00448628 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0188282 0.0188282 0.0210169" pos="0 0 -0.00386679" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0150708 0.0150708 0.0197986" pos="0 0 0.00508509" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0228837 0.00112202 -0.00142576 0.04481" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00112202 -0.00142576 0.04481 0.0044881 -0.00570303 0.0667364" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.0044881 -0.00570303 0.0667364 0.0100982 -0.0128318 0.0886627" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0033772 -0.0988427 0.549836" xyaxes="-0.999823 -0.018809 0 -0.0023093 0.122754 0.992434" fovy="69.4"/>
  </worldbody>
</mujoco>
