<mujoco model="hard-v1-193">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.307371" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.307371 -0.0457002 -0.555208 0.456525" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0457002 -0.555208 0.456525 -0.146802 -0.580538 0.516737" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.146802 -0.580538 0.516737 -0.198445 -0.634416 0.565601" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.146802 -0.580538 0.516737 -0.230437 -0.56479 0.554311" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.146802 -0.580538 0.516737 -0.208306 -0.622005 0.566552" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.0457002 -0.555208 0.456525 -0.0653326 -0.546185 0.564491" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0653326 -0.546185 0.564491 -0.0520095 -0.534198 0.635382" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.0653326 -0.546185 0.564491 -0.112707 -0.552416 0.63774" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0457002 -0.555208 0.456525 -0.133664 -0.579947 0.508432" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.133664 -0.579947 0.508432 -0.171468 -0.573327 0.562708" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.133664 -0.579947 0.508432 -0.190301 -0.63621 0.532524" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.133664 -0.579947 0.508432 -0.200602 -0.57126 0.526818" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.307371 0.00104857 -0.57785 0.493687" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.00104857 -0.57785 0.493687 -0.0122509 -0.567618 0.643858" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.0122509 -0.567618 0.643858 0.0154607 -0.562294 0.734958" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.0122509 -0.567618 0.643858 0.0148176 -0.544688 0.74874" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.00104857 -0.57785 0.493687 -0.012924 -0.679181 0.574025" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.012924 -0.679181 0.574025 0.0112631 -0.718901 0.644111" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.012924 -0.679181 0.574025 -0.0409602 -0.721598 0.660398" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.012924 -0.679181 0.574025 -0.0527455 -0.732635 0.639054" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.00104857 -0.57785 0.493687 0.0245996 -0.575316 0.648107" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.0245996 -0.575316 0.648107 0.0135737 -0.594489 0.750998" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.0245996 -0.575316 0.648107 0.0418914 -0.538753 0.765192" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.307371 0.119117 -0.552301 0.50941" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="0.119117 -0.552301 0.50941 0.166371 -0.609775 0.63476" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.166371 -0.609775 0.63476 0.172157 -0.679213 0.702456" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.166371 -0.609775 0.63476 0.2297 -0.599151 0.707555" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.166371 -0.609775 0.63476 0.16574 -0.653866 0.742482" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00848528" fromto="0.119117 -0.552301 0.50941 0.258719 -0.554951 0.582787" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.258719 -0.554951 0.582787 0.31925 -0.520589 0.655384" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.258719 -0.554951 0.582787 0.366844 -0.586479 0.594218" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.258719 -0.554951 0.582787 0.354972 -0.560766 0.606455" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.012" fromto="0.01 -0.5 0.307371 0.0480418 -0.424782 0.535481" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="0.0480418 -0.424782 0.535481 0.118672 -0.300663 0.620446" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.118672 -0.300663 0.620446 0.12049 -0.25261 0.638213" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.118672 -0.300663 0.620446 0.119078 -0.259125 0.663363" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="0.118672 -0.300663 0.620446 0.129335 -0.253663 0.638537" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="0.0480418 -0.424782 0.535481 -0.0161347 -0.326867 0.681634" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="-0.0161347 -0.326867 0.681634 -0.0473811 -0.313132 0.787099" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="-0.0161347 -0.326867 0.681634 -0.0335205 -0.269045 0.706117" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="-0.0161347 -0.326867 0.681634 -0.0187227 -0.276677 0.725122" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.0069282" fromto="0.0480418 -0.424782 0.535481 0.109002 -0.310363 0.633733" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.004" fromto="0.109002 -0.310363 0.633733 0.121309 -0.270918 0.697353" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.004" fromto="0.109002 -0.310363 0.633733 0.102055 -0.259129 0.668938" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.004" fromto="0.109002 -0.310363 0.633733 0.110485 -0.26069 0.671386" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.012" fromto="0.01 -0.5 0.307371 -0.0359154 -0.440492 0.550241" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00848528" fromto="-0.0359154 -0.440492 0.550241 -0.0939601 -0.301342 0.662239" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.00489898" fromto="-0.0939601 -0.301342 0.662239 -0.111574 -0.265287 0.678377" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.00489898" fromto="-0.0939601 -0.301342 0.662239 -0.0964161 -0.263468 0.67809" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.00489898" fromto="-0.0939601 -0.301342 0.662239 -0.100035 -0.278722 0.716595" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.00848528" fromto="-0.0359154 -0.440492 0.550241 -0.0582169 -0.44803 0.750586" material="bark"/>
    <geom name="branch_51" type="capsule" size="0.00489898" fromto="-0.0582169 -0.44803 0.750586 -0.0952435 -0.483997 0.869061" material="bark"/>
    <geom name="branch_52" type="capsule" size="0.00489898" fromto="-0.0582169 -0.44803 0.750586 -0.145619 -0.432781 0.86474" material="bark"/>
    <geom name="branch_53" type="capsule" size="0.00489898" fromto="-0.0582169 -0.44803 0.750586 -0.136783 -0.437185 0.864093" material="bark"/>
    <geom name="branch_54" type="capsule" size="0.003" fromto="-0.0582169 -0.44803 0.750586 0.00592558 -0.34098 0.705357" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0406006 0.0157974 0.001" pos="-0.0208779 -0.761329 0.624395" quat="0.752282 -0.169208 0.213013 -0.600055" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0975052 0.0314333 0.001" pos="0.00205564 -0.217548 0.646634" quat="0.217023 -0.0741303 0.0550944 0.971787" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0696324 0.0213089 0.001" pos="0.393814 -0.566508 0.534823" quat="0.883681 0.0565971 0.459117 -0.0715283" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0827404 0.0317186 0.001" pos="-0.269888 -0.562833 0.614088" quat="0.35303 0.245653 -0.0621068 0.900648" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0690787 0.0275756 0.001" pos="-0.177622 -0.446981 0.773694" quat="0.0114996 0.192374 -0.133664 -0.972108" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.1116 0.0399886 0.001" pos="-0.279789 -0.616697 0.478335" quat="0.0738436 0.235374 0.0778455 -0.965964" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.121065 0.0428239 0.001" pos="0.110224 -0.513065 0.787588" quat="0.879311 -0.268604 -0.324901 0.221594" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0735245 0.0225036 0.001" pos="-0.0369743 -0.391926 0.826084" quat="0.735688 -0.132446 -0.184418 -0.63813" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.064334 0.0260914 0.001" pos="-0.0945833 -0.203338 0.697999" quat="0.701022 0.194614 0.276923 0.6277" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0608146 0.0272399 0.001" pos="0.225151 -0.693398 0.725197" quat="0.942661 0.0498264 -0.0277338 -0.328844" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0696222 0.0269742 0.001" pos="-0.137336 -0.676317 0.560703" quat="0.794535 -0.0344101 -0.282952 -0.53616" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.124961 0.0499179 0.001" pos="-0.136276 -0.220521 0.741662" quat="0.371241 0.0679273 0.237386 0.895106" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.119878 0.0423757 0.001" pos="-0.0075547 -0.227089 0.694813" quat="0.158606 0.0738199 -0.32967 0.927746" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.114407 0.0349257 0.001" pos="0.0660294 -0.596428 0.796903" quat="0.144017 0.306313 0.26033 0.904245" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.106845 0.0465333 0.001" pos="-0.27697 -0.608516 0.518909" quat="0.169106 0.116072 0.191891 -0.959744" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0684258 0.0230348 0.001" pos="0.0174365 -0.564367 0.586375" quat="0.966783 -0.217061 -0.0273992 -0.132156" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.117835 0.0434995 0.001" pos="0.00795901 -0.263883 0.766254" quat="0.155477 0.221741 -0.469731 0.840244" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0555829 0.0186768 0.001" pos="0.0436275 -0.243648 0.726985" quat="0.962918 -0.120286 -0.0433829 0.237567" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0726706 0.0278815 0.001" pos="-0.252902 -0.645416 0.503231" quat="0.202911 0.269336 0.171239 -0.925723" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0799707 0.031505 0.001" pos="0.408324 -0.582291 0.511581" quat="0.861523 0.100665 0.495706 -0.0438227" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.110711 0.0472603 0.001" pos="0.105348 -0.470066 0.714205" quat="0.857809 -0.384944 -0.0948153 0.327096" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0883411 0.0285126 0.001" pos="0.00166801 -0.238275 0.794692" quat="0.771752 0.258694 -0.443719 0.374951" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.104285 0.0317135 0.001" pos="-0.0752649 -0.446352 0.654471" quat="0.733436 0.00433595 -0.343014 0.586851" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0446518 0.015 0.001" pos="-0.153392 -0.379691 0.844247" quat="0.563645 -0.0216802 0.00261801 0.825729" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0557663 0.022307 0.001" pos="-0.0899889 -0.286379 0.726363" quat="0.0675651 0.21433 -0.0932655 0.969948" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.105893 0.0442945 0.001" pos="0.16017 -0.730245 0.590392" quat="0.470383 0.497756 -0.214252 -0.696473" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.108153 0.0369744 0.001" pos="-0.275452 -0.580175 0.644939" quat="0.358868 0.242002 -0.332539 0.837894" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.082856 0.0302535 0.001" pos="0.0473519 -0.737971 0.684512" quat="0.945611 0.132735 -0.274643 -0.113017" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.109206 0.0473931 0.001" pos="0.252119 -0.428146 0.677853" quat="0.516554 -0.22649 -0.61961 0.545854" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.107223 0.0325766 0.001" pos="0.269613 -0.616274 0.792907" quat="0.959729 0.0615365 -0.215514 0.169372" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0598961 0.0194988 0.001" pos="0.0125723 -0.569827 0.648388" quat="0.963309 0.0563787 -0.104231 -0.240818" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0412392 0.0167331 0.001" pos="0.0645862 -0.584941 0.782513" quat="0.831079 0.152783 -0.358212 -0.39705" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0843966 0.0367588 0.001" pos="-0.262764 -0.643543 0.496737" quat="-0.00566468 0.318842 -0.403844 -0.857448" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0858257 0.0279961 0.001" pos="-0.126684 -0.579028 0.856959" quat="0.571652 -0.131529 0.279847 -0.76" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.113618 0.0390263 0.001" pos="-0.231421 -0.34322 0.830692" quat="0.401232 -0.0738802 0.164528 0.898045" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.113446 0.0362047 0.001" pos="-0.217658 -0.547738 0.653741" quat="0.507537 0.312708 -0.419712 0.684443" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0838744 0.0351967 0.001" pos="0.158676 -0.322254 0.714635" quat="0.785799 -0.290497 -0.419389 -0.349634" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.119546 0.037483 0.001" pos="0.442155 -0.503425 0.64403" quat="0.923089 -0.102393 -0.241232 0.281477" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0520069 0.0171131 0.001" pos="0.00324337 -0.222785 0.677787" quat="0.765521 -0.423959 -0.00761195 0.483919" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0631513 0.022871 0.001" pos="-0.266576 -0.603206 0.562494" quat="0.154841 -0.0531366 -0.407846 0.898255" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.101815 0.0382078 0.001" pos="-0.196192 -0.261564 0.710366" quat="0.144769 0.207372 0.0310984 0.966991" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0817053 0.0258637 0.001" pos="0.312371 -0.638822 0.676835" quat="0.954538 0.127646 0.135244 -0.232966" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0922688 0.0392769 0.001" pos="0.176914 -0.186957 0.642598" quat="0.906206 0.166509 0.197043 0.335022" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0768819 0.0251722 0.001" pos="-0.13168 -0.745853 0.599907" quat="0.0914061 0.181934 -0.121235 -0.971518" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0950621 0.0385943 0.001" pos="0.1059 -0.76832 0.617366" quat="0.948497 0.174014 0.0819157 -0.251721" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.119019 0.0398552 0.001" pos="0.318286 -0.684837 0.541783" quat="0.757495 0.224325 0.0343677 -0.612126" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.104769 0.0382893 0.001" pos="0.0774232 -0.176342 0.556524" quat="0.43272 -0.364641 0.0982772 0.818616" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.113615 0.04568 0.001" pos="-0.0259444 -0.182203 0.708102" quat="0.900719 0.00715854 -0.146962 0.408724" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.105954 0.0355676 0.001" pos="0.404729 -0.561154 0.7167" quat="0.794696 0.272297 -0.513831 0.174043" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0514744 0.0183354 0.001" pos="0.181274 -0.237195 0.671699" quat="0.967452 0.178498 -0.032257 0.176451" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0541471 0.021938 0.001" pos="0.00718244 -0.590506 0.787454" quat="0.316825 -0.409863 0.164387 -0.839411" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0622089 0.0192305 0.001" pos="0.0782227 -0.601616 0.722674" quat="0.911117 0.321069 -0.0941122 -0.240673" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0977104 0.0336075 0.001" pos="0.0230218 -0.821305 0.604121" quat="0.740295 -0.130907 0.29316 -0.590663" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.102558 0.0309256 0.001" pos="0.163035 -0.652439 0.77364" quat="0.484916 -0.331501 -0.405705 -0.700262" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0692853 0.0225328 0.001" pos="0.370992 -0.660022 0.610408" quat="0.797067 0.0306814 -0.157713 -0.582125" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0684222 0.0241572 0.001" pos="0.110267 -0.675979 0.758299" quat="0.093883 0.346759 -0.191401 0.913406" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0906304 0.0345334 0.001" pos="-0.242624 -0.688531 0.490988" quat="0.263191 0.426679 -0.174265 -0.84753" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.110937 0.0334987 0.001" pos="0.0765817 -0.637429 0.711538" quat="0.874341 -0.0289102 -0.337476 0.347567" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0829029 0.0274412 0.001" pos="-0.194622 -0.441595 0.77332" quat="0.0606072 0.183634 0.268117 -0.943779" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.105342 0.0424294 0.001" pos="0.241828 -0.482315 0.726503" quat="0.338631 0.372257 -0.218994 0.83594" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.101837 0.0384079 0.001" pos="0.106044 -0.186965 0.550889" quat="0.60072 -0.229554 0.321405 0.695083" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0707285 0.0302144 0.001" pos="0.377833 -0.489869 0.626828" quat="0.66018 -0.561419 -0.433677 0.246771" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0831899 0.0302262 0.001" pos="0.313082 -0.616423 0.66232" quat="0.951389 0.212017 0.182636 -0.128652" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0628705 0.024237 0.001" pos="0.391014 -0.514235 0.657441" quat="0.854468 0.0361992 -0.367663 0.365236" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0486103 0.0152447 0.001" pos="-0.160524 -0.673259 0.589588" quat="0.734421 -0.449076 -0.0192608 -0.508513" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.113864 0.0374539 0.001" pos="-0.0872528 -0.652288 0.652299" quat="0.43775 -0.450507 0.233206 -0.742316" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.103675 0.0403747 0.001" pos="-0.135615 -0.729975 0.527358" quat="0.738343 -0.319572 0.220308 -0.551532" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0500067 0.0209729 0.001" pos="0.336753 -0.593255 0.6443" quat="0.829035 -0.0829451 -0.413539 -0.367161" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0722534 0.0256626 0.001" pos="-0.16144 -0.482678 0.631039" quat="0.416006 -0.14835 -0.304106 0.844068" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.100424 0.0368178 0.001" pos="-0.26663 -0.568388 0.535647" quat="0.15113 0.0874544 0.0871798 0.980771" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0722687 0.0260804 0.001" pos="0.094081 -0.717076 0.711749" quat="0.201993 -0.108933 0.244487 -0.942103" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0809946 0.0323195 0.001" pos="0.216533 -0.265289 0.708109" quat="0.970929 -0.230831 -0.0614121 0.0155967" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0796277 0.0250724 0.001" pos="-0.0517455 -0.482425 0.753534" quat="0.41401 0.0876993 -0.160602 0.89169" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0658077 0.0251102 0.001" pos="-0.159093 -0.685909 0.612707" quat="0.810445 0.284571 -0.451254 -0.242009" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.101728 0.0393918 0.001" pos="-0.0644661 -0.675004 0.732778" quat="0.389629 -0.0625284 0.107257 -0.912565" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0837079 0.0351591 0.001" pos="-0.00876832 -0.654118 0.709124" quat="0.424104 0.493884 -0.0686894 0.755974" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0422894 0.0152164 0.001" pos="-0.0714144 -0.336232 0.704462" quat="0.788667 0.282416 -0.494055 -0.232712" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0835836 0.0311086 0.001" pos="-0.137177 -0.692423 0.670247" quat="0.236897 0.125124 -0.166624 0.948926" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0581451 0.0254769 0.001" pos="0.365024 -0.480148 0.617604" quat="0.693154 -0.596472 -0.0157732 0.404363" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0978043 0.0408698 0.001" pos="0.202455 -0.495769 0.700665" quat="0.719301 0.0545926 -0.13148 0.679955" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0413931 0.015 0.001" pos="-0.0361633 -0.481462 0.630806" quat="0.806108 -0.0273114 -0.0360518 0.590038" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.057165 0.0255866 0.001" pos="0.0162806 -0.479146 0.735212" quat="0.592989 -0.0407416 -0.0558553 0.802237" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0750243 0.0336962 0.001" pos="0.194215 -0.262786 0.712814" quat="0.957307 -0.0296327 -0.28597 -0.0300927" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0860644 0.0268567 0.001" pos="-0.0226822 -0.450716 0.927716" quat="0.921119 0.0123169 -0.34877 0.172476" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0979222 0.0427796 0.001" pos="-0.0497798 -0.45658 0.777296" quat="0.386046 0.254838 0.236515 0.854451" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0963116 0.0323411 0.001" pos="-0.12339 -0.197903 0.595126" quat="0.526158 -0.316343 0.230891 0.754834" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.103948 0.046485 0.001" pos="-0.183669 -0.543947 0.877897" quat="0.533518 -0.0702815 -0.0339227 -0.842181" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0491534 0.015 0.001" pos="0.104965 -0.270257 0.734582" quat="0.46973 -0.48614 -0.426948 -0.600614" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.040622 0.015 0.001" pos="-0.0423438 -0.234406 0.698191" quat="0.472626 -0.253025 0.0516599 0.842576" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0933495 0.0380555 0.001" pos="-0.163784 -0.333516 0.868419" quat="0.582842 -0.157113 -0.264307 0.752166" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0513662 0.0175609 0.001" pos="-0.0510436 -0.594217 0.663687" quat="0.707542 0.0816225 -0.370196 -0.596387" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0609447 0.0258047 0.001" pos="0.171476 -0.591307 0.780075" quat="0.496328 0.539437 0.0875754 0.674534" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0463943 0.0168444 0.001" pos="-0.0805372 -0.518506 0.672679" quat="0.838929 -0.0769486 -0.461089 0.278702" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0840202 0.0296088 0.001" pos="-0.272735 -0.665073 0.507947" quat="0.225226 0.270325 0.187344 -0.917115" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0926347 0.0357191 0.001" pos="-0.234422 -0.576258 0.623833" quat="-0.125621 -0.539177 0.22135 -0.802815" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0768917 0.032179 0.001" pos="-0.0252548 -0.214265 0.662826" quat="0.673881 0.0791426 0.467832 0.566351" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0884847 0.0330923 0.001" pos="0.250607 -0.608472 0.766797" quat="0.953458 -0.017726 -0.242781 0.177936" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0778108 0.0336937 0.001" pos="-0.12216 -0.352735 0.898143" quat="0.727092 0.25237 -0.0891818 0.632214" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0815679 0.0357868 0.001" pos="-0.143584 -0.3208 0.783687" quat="0.039052 0.0191475 -0.0372141 -0.99836" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.123275 0.05 0.001" pos="0.0787355 -0.491884 0.633306" quat="0.978774 -0.131364 -0.0266479 0.155031" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.115177 0.0398265 0.001" pos="-0.0123287 -0.851054 0.611901" quat="0.775993 0.200851 -0.046681 -0.596083" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0445934 0.015 0.001" pos="0.0640913 -0.56839 0.724109" quat="0.972836 0.174528 -0.0649717 -0.137509" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.042649 0.015 0.001" pos="-0.0215603 -0.356749 0.811669" quat="0.84231 -0.028527 -0.29238 -0.4519" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0470812 0.0209467 0.001" pos="-0.231694 -0.608604 0.611233" quat="0.105026 0.470294 0.254809 0.838371" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.052724 0.0226986 0.001" pos="0.129683 -0.226342 0.580773" quat="0.683523 -0.251408 0.33491 0.597851" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0806558 0.0324523 0.001" pos="-0.179056 -0.667659 0.645356" quat="0.787699 -0.180067 -0.431147 -0.40152" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0966936 0.039356 0.001" pos="0.10876 -0.645605 0.707632" quat="0.907268 -0.264039 -0.0332998 -0.325637" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0855454 0.0286823 0.001" pos="-0.0756915 -0.260963 0.765803" quat="0.724201 0.268631 -0.529573 0.350604" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0557953 0.0176633 0.001" pos="0.347405 -0.621342 0.587446" quat="0.791949 0.303468 -0.113474 -0.51754" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0596105 0.025169 0.001" pos="0.191947 -0.555769 0.74695" quat="0.281302 0.499356 0.156431 0.804389" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0788855 0.030395 0.001" pos="-0.0845682 -0.666971 0.685485" quat="0.40892 0.311402 -0.243179 0.822604" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0469996 0.0157079 0.001" pos="-0.141695 -0.492522 0.859061" quat="0.58607 -0.162632 -0.0626561 -0.791295" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0941703 0.0412345 0.001" pos="0.0749664 -0.698364 0.74834" quat="0.113501 -0.2049 -0.107169 -0.966255" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0469122 0.0153749 0.001" pos="0.0275893 -0.619904 0.701002" quat="0.777572 0.324882 -0.306639 -0.442499" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0523099 0.0175816 0.001" pos="-0.183095 -0.437402 0.806778" quat="0.0560627 0.185647 0.272649 -0.942367" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.119579 0.0398265 0.001" pos="-0.032145 -0.567124 0.744024" quat="0.891257 -0.0514822 -0.44205 -0.0871886" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0522777 0.0193509 0.001" pos="-0.0395901 -0.231298 0.683556" quat="0.378218 -0.445658 -0.240842 0.774813" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0492486 0.0165694 0.001" pos="0.216551 -0.666575 0.67766" quat="0.936483 -0.12413 0.032036 -0.326444" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0953328 0.0293695 0.001" pos="2.62409e-05 -0.258334 0.658152" quat="0.140931 -0.0103586 -0.356169 0.923675" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0620533 0.0246987 0.001" pos="-0.2505 -0.490516 0.558555" quat="0.589053 -0.151102 -0.240798 0.75644" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0913842 0.0292155 0.001" pos="-0.232885 -0.641187 0.465638" quat="0.309319 0.266849 0.233912 -0.882269" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.041059 0.0150376 0.001" pos="-0.0225689 -0.590742 0.764742" quat="0.205803 -0.344168 0.203077 -0.893282" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0707255 0.0288063 0.001" pos="0.0110286 -0.257171 0.805128" quat="0.845072 -0.317666 -0.330292 0.275408" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0965057 0.0348899 0.001" pos="-0.10041 -0.200129 0.594915" quat="0.680898 -0.225943 0.292168 0.632428" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0703378 0.0263105 0.001" pos="-0.0319886 -0.393085 0.797965" quat="0.724907 0.139648 -0.402531 -0.541273" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0582441 0.0215438 0.001" pos="-0.234644 -0.608858 0.489532" quat="0.0208045 -0.249004 -0.13171 0.959279" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.051841 0.022306 0.001" pos="0.0271563 -0.590978 0.804219" quat="0.620479 -0.0691466 -0.395426 -0.673693" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0689324 0.030624 0.001" pos="0.172984 -0.214848 0.623258" quat="0.879132 0.221657 0.25174 0.338558" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0409237 0.015 0.001" pos="-0.21416 -0.590203 0.527393" quat="0.165737 0.0398656 -0.15012 0.973861" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0470134 0.0157815 0.001" pos="0.213103 -0.546726 0.729185" quat="0.648846 0.0402668 -0.326186 0.686279" material="leaf"/>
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
    <body name="avocado" pos="0.0344945 -0.340472 0.594795" quat="0.98988 -0.0840512 -0.11434 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0205947 0.0205947 0.0233281" pos="0 0 -0.00321259" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0173933 0.0173933 0.0223159" pos="0 0 0.00422478" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0245407 -0.000311598 -0.00216082 0.0538575" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000311598 -0.00216082 0.0538575 -0.00124639 -0.00864329 0.0831744" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00124639 -0.00864329 0.0831744 -0.00280438 -0.0194474 0.112491" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0381756 0.0501943 0.639667" xyaxes="-0.999956 0.00942233 0 -0.00107512 -0.114098 0.993469" fovy="69.4"/>
  </worldbody>
</mujoco>
