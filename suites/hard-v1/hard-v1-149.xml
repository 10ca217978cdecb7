<mujoco model="hard-v1-149">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.329167" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.329167 -0.0407116 -0.577341 0.52297" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0407116 -0.577341 0.52297 -0.136882 -0.643865 0.601168" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.136882 -0.643865 0.601168 -0.173842 -0.71714 0.662103" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.136882 -0.643865 0.601168 -0.22899 -0.670399 0.622638" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.0407116 -0.577341 0.52297 -0.0850823 -0.50179 0.647075" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.0850823 -0.50179 0.647075 -0.0827094 -0.429673 0.734551" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0850823 -0.50179 0.647075 -0.0842638 -0.478745 0.742545" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="-0.0407116 -0.577341 0.52297 -0.0612122 -0.559069 0.652921" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.0612122 -0.559069 0.652921 -0.122385 -0.529252 0.716518" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.0612122 -0.559069 0.652921 -0.112751 -0.52107 0.725835" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.0612122 -0.559069 0.652921 -0.0503758 -0.520554 0.732895" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.329167 0.0547412 -0.61594 0.462496" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="0.0547412 -0.61594 0.462496 0.041716 -0.725666 0.517037" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.041716 -0.725666 0.517037 0.0276242 -0.771012 0.58055" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.041716 -0.725666 0.517037 0.041318 -0.81876 0.515036" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="0.0547412 -0.61594 0.462496 0.0995194 -0.645752 0.57381" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.0995194 -0.645752 0.57381 0.170683 -0.692846 0.614905" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.0995194 -0.645752 0.57381 0.159361 -0.677467 0.625306" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="0.0547412 -0.61594 0.462496 0.119373 -0.728331 0.488789" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.119373 -0.728331 0.488789 0.166555 -0.789809 0.536368" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.119373 -0.728331 0.488789 0.137336 -0.816897 0.520764" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.329167 0.0939071 -0.505536 0.470472" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="0.0939071 -0.505536 0.470472 0.128806 -0.539194 0.591382" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.128806 -0.539194 0.591382 0.164394 -0.58491 0.643918" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.128806 -0.539194 0.591382 0.148275 -0.575816 0.666302" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.128806 -0.539194 0.591382 0.178321 -0.512273 0.67787" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="0.0939071 -0.505536 0.470472 0.106339 -0.457696 0.590451" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.106339 -0.457696 0.590451 0.102443 -0.384878 0.652499" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.106339 -0.457696 0.590451 0.126188 -0.390963 0.630902" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="0.0939071 -0.505536 0.470472 0.108486 -0.464766 0.594271" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.108486 -0.464766 0.594271 0.123447 -0.402844 0.650556" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.108486 -0.464766 0.594271 0.0945215 -0.409916 0.658483" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.012" fromto="0.01 -0.5 0.329167 -0.0184263 -0.427372 0.500559" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="-0.0184263 -0.427372 0.500559 0.022583 -0.399401 0.631141" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.022583 -0.399401 0.631141 0.0689747 -0.405253 0.710474" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.022583 -0.399401 0.631141 0.0778116 -0.34591 0.700217" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="-0.0184263 -0.427372 0.500559 -0.0951124 -0.336816 0.556711" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.0951124 -0.336816 0.556711 -0.116642 -0.31797 0.590854" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="-0.0951124 -0.336816 0.556711 -0.102583 -0.317115 0.558945" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.0069282" fromto="-0.0184263 -0.427372 0.500559 -0.0773256 -0.321903 0.585846" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="-0.0773256 -0.321903 0.585846 -0.0813457 -0.314282 0.597619" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="-0.0773256 -0.321903 0.585846 -0.0906535 -0.315151 0.599171" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.003" fromto="-0.0827094 -0.429673 0.734551 -0.00864691 -0.369302 0.696704" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.103314 0.0386521 0.001" pos="-0.0138546 -0.85118 0.510243" quat="0.416804 0.354842 -0.24063 -0.801535" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0989641 0.0418694 0.001" pos="-0.155854 -0.49186 0.740258" quat="0.113469 0.195136 0.371447 0.900597" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0736376 0.0291266 0.001" pos="-0.254344 -0.723742 0.688731" quat="0.513657 -0.305179 -0.27922 -0.751704" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0796909 0.0350762 0.001" pos="0.225336 -0.66757 0.564062" quat="0.852341 -0.453599 0.225886 0.129376" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.1053 0.0332576 0.001" pos="0.129334 -0.821927 0.646164" quat="0.287032 -0.512752 -0.181105 -0.788606" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0796191 0.0284931 0.001" pos="0.197056 -0.442114 0.638894" quat="0.904892 0.369332 -0.195436 0.081054" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0909591 0.0381302 0.001" pos="-0.141598 -0.560212 0.752629" quat="0.178231 -0.24966 -0.254718 -0.917073" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0608657 0.026421 0.001" pos="-0.0145073 -0.445564 0.748515" quat="0.943815 -0.248924 -0.208606 -0.0611099" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.107805 0.0385971 0.001" pos="-0.138571 -0.411366 0.65621" quat="0.533514 -0.280285 -0.240222 -0.760984" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.122749 0.05 0.001" pos="0.281907 -0.607807 0.656609" quat="0.989588 -0.0759606 0.0442979 -0.113944" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.102426 0.034979 0.001" pos="-0.0453872 -0.408489 0.703044" quat="0.723778 0.0243267 0.165435 0.669466" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.104806 0.0409788 0.001" pos="0.104462 -0.299336 0.593293" quat="0.644353 -0.0746743 0.289308 0.703941" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0896633 0.0394371 0.001" pos="-0.149874 -0.397799 0.747715" quat="0.4304 0.0370994 0.00461081 0.901864" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.109972 0.0450661 0.001" pos="0.282041 -0.509731 0.615768" quat="0.979742 -0.137324 0.130904 0.0641227" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0542794 0.0216594 0.001" pos="-0.171493 -0.499002 0.679365" quat="0.301576 -0.205789 0.231469 0.901735" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0638148 0.0252559 0.001" pos="0.0634621 -0.34897 0.638442" quat="0.29394 0.169561 0.266876 0.902012" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0431649 0.015 0.001" pos="0.158444 -0.439547 0.66847" quat="0.921794 0.0181465 -0.370051 -0.114145" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.122523 0.0385183 0.001" pos="-0.0764282 -0.5984 0.809878" quat="0.667059 -0.289 -0.0711019 -0.682976" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0819574 0.0320612 0.001" pos="0.0848546 -0.385385 0.788494" quat="0.696058 -0.227647 -0.504418 -0.45743" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.105855 0.0471425 0.001" pos="8.39657e-05 -0.365115 0.801297" quat="0.240534 0.396395 -0.114225 0.878617" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0557334 0.0198382 0.001" pos="-0.0331832 -0.466523 0.757934" quat="0.896907 0.223849 -0.378737 -0.0448117" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0728209 0.0238531 0.001" pos="-0.1633 -0.43623 0.686431" quat="0.215631 0.0543508 0.0983989 0.969983" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0410313 0.015 0.001" pos="-0.039219 -0.457941 0.745608" quat="0.931058 -0.162935 -0.291017 -0.147956" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0483054 0.0159887 0.001" pos="0.0920178 -0.84947 0.492811" quat="0.937837 0.144569 0.14389 -0.280815" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0970826 0.0296112 0.001" pos="0.207886 -0.651497 0.705318" quat="0.797755 0.265825 -0.422725 0.337975" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0530984 0.0204446 0.001" pos="-0.122004 -0.462837 0.710528" quat="0.689428 -0.0616039 -0.0363338 0.720815" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.115906 0.0400372 0.001" pos="0.199042 -0.686721 0.624533" quat="0.735448 0.401556 -0.117165 -0.533049" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0767959 0.0303673 0.001" pos="-0.104787 -0.743282 0.704942" quat="0.905126 -0.135363 -0.285487 -0.284467" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0983952 0.0366768 0.001" pos="0.200438 -0.780044 0.54932" quat="0.775067 0.182932 0.239839 -0.555233" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0771758 0.0236836 0.001" pos="0.0825869 -0.829627 0.442369" quat="0.807484 0.266837 0.367737 -0.376214" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0541352 0.0241832 0.001" pos="0.207913 -0.547861 0.686755" quat="0.957117 0.127293 -0.128312 0.226405" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0920455 0.0347079 0.001" pos="-0.25303 -0.774615 0.618175" quat="0.54819 0.295293 -0.341271 -0.704148" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.118586 0.04108 0.001" pos="0.0447525 -0.464494 0.754976" quat="0.83719 0.531541 -0.0550623 0.116383" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0448209 0.0188202 0.001" pos="-0.111635 -0.556239 0.77321" quat="0.348839 -0.614889 0.0671704 -0.704068" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0807191 0.036012 0.001" pos="-0.193122 -0.371434 0.610309" quat="0.287049 0.122028 -0.661638 -0.681871" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.103002 0.0420699 0.001" pos="-0.192428 -0.617697 0.747239" quat="0.393422 -0.199275 0.0979739 -0.892138" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0734753 0.0319604 0.001" pos="0.0720094 -0.815836 0.558279" quat="0.351451 -0.239125 -0.267528 -0.864714" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0685284 0.0231619 0.001" pos="-0.261388 -0.721775 0.565299" quat="0.167493 0.527267 -0.34197 -0.7596" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0807509 0.0307608 0.001" pos="0.251091 -0.594562 0.609008" quat="0.919572 0.351059 0.124649 -0.124931" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0921524 0.0411618 0.001" pos="-0.163373 -0.422303 0.686863" quat="0.365332 -0.00276762 -0.131216 0.921579" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0772847 0.026947 0.001" pos="-0.159593 -0.524439 0.629487" quat="0.201572 -0.218701 0.259657 0.918758" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0647089 0.0202 0.001" pos="0.0446341 -0.478785 0.669877" quat="0.742565 -0.0480709 -0.0895222 -0.662021" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0402645 0.015 0.001" pos="0.144048 -0.406876 0.674175" quat="0.957077 -0.108323 -0.255579 0.0833573" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0521224 0.0199757 0.001" pos="0.0971299 -0.852824 0.499868" quat="0.950055 0.114642 0.0854595 -0.277397" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0891291 0.0281089 0.001" pos="0.223636 -0.526662 0.700317" quat="0.890793 0.118186 -0.299624 0.320538" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0414533 0.015 0.001" pos="0.0412432 -0.807162 0.556541" quat="0.701014 -0.0773632 -0.450082 -0.547741" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.100431 0.0385993 0.001" pos="0.13733 -0.624599 0.711468" quat="0.613165 0.37581 -0.434353 0.54234" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.104269 0.0398717 0.001" pos="-0.162715 -0.524128 0.752225" quat="0.094176 0.192008 -0.234358 0.948335" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0603996 0.0213852 0.001" pos="0.0876769 -0.392497 0.751443" quat="0.786386 0.0787501 -0.552606 -0.264615" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0777251 0.0329094 0.001" pos="0.215661 -0.80101 0.492316" quat="0.984818 0.033083 0.0625693 -0.158503" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.044803 0.0190704 0.001" pos="0.139182 -0.627418 0.644885" quat="0.698629 0.353105 -0.307631 0.540923" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0777689 0.0262521 0.001" pos="0.00668777 -0.355311 0.746274" quat="0.318846 0.396252 -0.042696 0.859941" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.110194 0.0473135 0.001" pos="0.0637722 -0.552846 0.772907" quat="0.969184 -0.128715 -0.144657 -0.152278" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.109317 0.0473751 0.001" pos="-0.0593836 -0.414733 0.732804" quat="0.815021 -0.0684994 -0.16015 0.552631" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0706016 0.0226336 0.001" pos="-0.160218 -0.28574 0.580595" quat="0.172637 -0.0970554 0.023676 0.979906" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0515064 0.0216457 0.001" pos="-0.076908 -0.537015 0.772139" quat="0.627748 -0.401768 0.0373691 -0.665671" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.116585 0.039017 0.001" pos="0.0334246 -0.367931 0.730628" quat="0.967051 0.0781036 0.0347836 0.239795" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0511242 0.0178688 0.001" pos="-0.207967 -0.752613 0.620413" quat="0.386377 0.273507 0.122093 -0.872353" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0804377 0.0338327 0.001" pos="0.118682 -0.350851 0.562878" quat="0.66914 -0.352908 0.0536874 0.651786" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.109357 0.0401589 0.001" pos="-0.277529 -0.66714 0.650399" quat="0.0309956 0.0877379 0.270481 0.958218" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0972433 0.0397418 0.001" pos="-0.00377374 -0.353715 0.710095" quat="0.890255 -0.24305 0.0173198 0.384802" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0500048 0.0187296 0.001" pos="0.145009 -0.388101 0.701524" quat="0.849334 0.325629 -0.396837 0.122958" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0604126 0.0186896 0.001" pos="-0.0225102 -0.810607 0.54552" quat="0.347292 0.166753 -0.0231182 -0.922522" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.121262 0.05 0.001" pos="-0.0539174 -0.523067 0.813415" quat="0.778067 0.0645623 -0.576935 -0.239979" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0418693 0.0172575 0.001" pos="-0.00753119 -0.744366 0.616284" quat="0.290924 0.325312 -0.085261 0.895693" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0878534 0.0372334 0.001" pos="0.0183768 -0.479995 0.749557" quat="0.538486 -0.112157 -0.348872 -0.758777" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0763834 0.0298818 0.001" pos="0.000475586 -0.429761 0.772382" quat="0.941528 0.262047 -0.204171 0.0563146" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.112777 0.0495507 0.001" pos="-0.206023 -0.454468 0.752182" quat="0.0904411 0.126295 0.187282 0.969946" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0901368 0.0296189 0.001" pos="-0.00735737 -0.595424 0.787663" quat="0.794844 0.281241 -0.475152 -0.251707" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0972966 0.0418973 0.001" pos="0.19123 -0.352657 0.555308" quat="0.815654 0.391198 0.404834 0.13335" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.103668 0.0388773 0.001" pos="0.208016 -0.779093 0.542449" quat="0.806408 -0.0837233 0.420828 -0.406941" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.100835 0.0400652 0.001" pos="-0.272869 -0.590471 0.569438" quat="0.361555 0.127724 0.729686 0.566148" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0628713 0.0236459 0.001" pos="0.183501 -0.692092 0.69171" quat="0.742565 0.17579 -0.627419 0.155053" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0881769 0.0334248 0.001" pos="0.0531975 -0.318407 0.763899" quat="0.619149 0.200492 -0.179245 0.737786" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0660139 0.0212254 0.001" pos="0.013765 -0.873959 0.567544" quat="0.32942 -0.470566 0.162321 -0.802311" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0451213 0.0161707 0.001" pos="0.00476593 -0.832589 0.475064" quat="0.256921 0.359981 0.0471823 -0.895644" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0843317 0.0348892 0.001" pos="0.11994 -0.868905 0.532932" quat="0.943562 -0.0726172 -0.0702819 -0.315402" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0648018 0.022394 0.001" pos="-0.0255483 -0.8623 0.516247" quat="0.274291 -0.0762417 0.230958 -0.930382" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0813518 0.0341241 0.001" pos="0.199139 -0.764766 0.557447" quat="0.658037 0.46331 0.0359623 -0.592485" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.103215 0.0314015 0.001" pos="0.218678 -0.428336 0.709568" quat="0.929287 0.214682 -0.300133 -0.0160676" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0478443 0.0213296 0.001" pos="0.000847507 -0.557517 0.712653" quat="0.930698 0.292398 -0.20331 -0.083487" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0467384 0.0202443 0.001" pos="0.150027 -0.350548 0.590777" quat="0.651612 -0.518137 0.0608219 0.550669" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.101384 0.0418364 0.001" pos="-0.226103 -0.527158 0.66376" quat="0.0246168 -0.231963 0.0641861 0.970292" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0810903 0.0249321 0.001" pos="0.152954 -0.785054 0.635316" quat="0.555968 -0.314084 0.224768 -0.736024" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0408712 0.015 0.001" pos="0.132892 -0.830072 0.537975" quat="0.491541 -0.096651 0.0336843 -0.864819" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0983281 0.0305401 0.001" pos="0.181612 -0.711299 0.505603" quat="0.864898 -0.14501 0.441797 -0.189046" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.122402 0.05 0.001" pos="-0.115526 -0.602012 0.779354" quat="0.560353 -0.270511 -0.0563052 -0.780806" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0790541 0.0302124 0.001" pos="0.00506806 -0.452525 0.705479" quat="0.870266 -0.211495 -0.00295722 0.444857" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.049444 0.0205005 0.001" pos="-0.0285273 -0.761861 0.548995" quat="0.100111 0.022818 -0.198592 -0.974689" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0585165 0.0203506 0.001" pos="0.161373 -0.37212 0.613057" quat="0.939338 0.0831566 0.117768 0.311225" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0482345 0.0165171 0.001" pos="-0.0327068 -0.440842 0.771613" quat="0.944068 0.0641046 -0.315312 -0.0721361" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0609378 0.0260921 0.001" pos="0.0405149 -0.462972 0.750788" quat="0.455276 -0.324553 0.00798031 -0.829051" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0759412 0.0254213 0.001" pos="0.121299 -0.357699 0.55" quat="0.534982 -0.494541 -0.0211172 0.684673" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.116425 0.0461919 0.001" pos="-0.117774 -0.26974 0.442292" quat="0.52094 -0.390703 0.328312 0.68424" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0823985 0.0303638 0.001" pos="0.202595 -0.599978 0.643688" quat="0.876435 -0.211898 -0.277323 0.331742" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.119879 0.05 0.001" pos="-0.137519 -0.488224 0.838653" quat="0.430081 -0.335578 -0.379864 -0.747075" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0937108 0.0379182 0.001" pos="0.25838 -0.812453 0.482764" quat="0.958359 -0.0623453 0.26321 -0.091552" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.100919 0.0453264 0.001" pos="0.00374426 -0.287145 0.756993" quat="0.404571 0.237068 -0.22678 0.853635" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.12315 0.0453098 0.001" pos="0.15227 -0.810736 0.609168" quat="0.662219 0.259257 -0.214707 -0.669442" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0613756 0.0252986 0.001" pos="0.138145 -0.656167 0.635754" quat="0.551834 0.153737 -0.128659 -0.809501" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0645234 0.0248676 0.001" pos="0.122728 -0.65083 0.659654" quat="0.574474 -0.09671 0.205151 -0.786473" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0957221 0.0343655 0.001" pos="-0.180561 -0.247454 0.538172" quat="0.435793 -0.0509539 0.382262 0.813243" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0627038 0.0199909 0.001" pos="0.186631 -0.684161 0.689147" quat="0.77041 0.143671 -0.596331 0.173828" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0608731 0.0224575 0.001" pos="0.109803 -0.45065 0.714248" quat="0.70586 -0.289686 -0.451641 -0.462454" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0664151 0.0265696 0.001" pos="-0.130663 -0.519438 0.710982" quat="0.175089 0.122163 -0.192223 0.957847" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.122336 0.0443497 0.001" pos="0.219115 -0.747104 0.650976" quat="0.69544 0.47417 -0.337395 0.421534" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0897416 0.0326264 0.001" pos="-0.0732923 -0.765252 0.581219" quat="0.0279314 -0.0612528 -0.17559 -0.982159" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0864636 0.0286754 0.001" pos="-0.186362 -0.696196 0.760588" quat="0.400594 0.527094 -0.319452 0.677973" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.043108 0.0158634 0.001" pos="0.220155 -0.505772 0.639377" quat="0.883305 0.428015 0.187831 0.0359873" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0837007 0.0303736 0.001" pos="0.091606 -0.323799 0.580983" quat="0.537333 -0.388242 -0.033402 0.747948" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0457236 0.0159077 0.001" pos="-0.142382 -0.729677 0.712505" quat="0.868764 0.065531 -0.483921 -0.0823153" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0409695 0.015 0.001" pos="-0.153378 -0.518931 0.690207" quat="0.0695977 -0.200137 -0.0968265 0.972485" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0569299 0.0240633 0.001" pos="0.0989159 -0.383746 0.694258" quat="-0.0876906 0.558544 0.267874 0.780117" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.117544 0.05 0.001" pos="-0.30797 -0.589388 0.564976" quat="0.359475 -0.137132 0.228962 0.894175" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.121573 0.038236 0.001" pos="-0.257983 -0.80248 0.612822" quat="0.612962 -0.103152 0.183922 -0.761453" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0727138 0.0229628 0.001" pos="-0.089534 -0.454937 0.733277" quat="0.754784 0.224635 -0.0358787 0.615266" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.066962 0.0251611 0.001" pos="-0.00955568 -0.439065 0.711502" quat="0.338522 -0.319737 -0.192199 -0.863847" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0968852 0.0373693 0.001" pos="-0.0922352 -0.37079 0.727409" quat="0.587409 -0.346276 -0.371496 0.630106" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0629514 0.0193448 0.001" pos="0.145046 -0.679023 0.701916" quat="0.129302 -0.625667 -0.140366 -0.756386" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0457761 0.0159342 0.001" pos="0.108511 -0.334023 0.619778" quat="0.715989 -0.193073 0.203593 0.639243" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0675582 0.0229647 0.001" pos="0.0203148 -0.487183 0.715049" quat="0.96036 0.126589 0.0658106 0.239486" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.123542 0.05 0.001" pos="0.260735 -0.617962 0.712965" quat="0.770793 -0.450899 0.0932503 -0.44031" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0903827 0.0340801 0.001" pos="0.0492379 -0.414343 0.713266" quat="-0.107502 0.395388 0.304932 0.859726" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0698963 0.0261556 0.001" pos="-0.074167 -0.24877 0.615646" quat="0.735803 0.456892 0.105008 0.488689" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0563841 0.0174843 0.001" pos="0.028304 -0.830252 0.56559" quat="0.562946 -0.30133 -0.224874 -0.736019" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0625908 0.0279477 0.001" pos="-0.112268 -0.370364 0.698607" quat="0.525942 -0.18553 0.041735 0.828988" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0532251 0.0222291 0.001" pos="-0.0191021 -0.437445 0.70933" quat="0.857577 0.48733 0.0174626 0.163605" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.052119 0.0188278 0.001" pos="-0.110352 -0.531822 0.774281" quat="0.543656 -0.100471 -0.290543 -0.780979" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.116115 0.0481698 0.001" pos="-0.225702 -0.771 0.561463" quat="0.0983547 0.48569 -0.512123 -0.701542" material="leaf"/>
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
    <body name="avocado" pos="0.00420657 -0.3761 0.60698" quat="0.988901 -0.0926637 -0.11614 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0208625 0.0208625 0.0250371" pos="0 0 -0.00390602" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0172467 0.0172467 0.0238064" pos="0 0 0.00513668" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0269431 0.000916581 -0.00111541 0.047949" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000916581 -0.00111541 0.047949 0.00366632 -0.00446164 0.0689549" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00366632 -0.00446164 0.0689549 0.00824923 -0.0100387 0.0899609" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0013213 -0.113164 0.582337" xyaxes="-0.999779 -0.0210189 0 -0.00196095 0.093274 0.995639" fovy="69.4"/>
  </worldbody>
</mujoco>
