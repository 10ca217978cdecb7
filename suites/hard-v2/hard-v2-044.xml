<mujoco model="hard-v2-044">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.26914" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.26914 -0.0252579 -0.573074 0.429986" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0252579 -0.573074 0.429986 -0.0311183 -0.658446 0.529963" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0311183 -0.658446 0.529963 -0.0177565 -0.682618 0.605126" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0311183 -0.658446 0.529963 -0.00831502 -0.686518 0.619892" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.0252579 -0.573074 0.429986 -0.112277 -0.547516 0.537557" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.112277 -0.547516 0.537557 -0.128782 -0.519889 0.642051" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.112277 -0.547516 0.537557 -0.185097 -0.563569 0.5959" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="-0.0252579 -0.573074 0.429986 -0.119765 -0.567075 0.498207" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.119765 -0.567075 0.498207 -0.198058 -0.573915 0.517812" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.119765 -0.567075 0.498207 -0.20721 -0.574682 0.518876" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.012" fromto="0.01 -0.5 0.26914 0.110345 -0.596492 0.441395" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.0069282" fromto="0.110345 -0.596492 0.441395 0.223264 -0.643505 0.494531" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.223264 -0.643505 0.494531 0.307062 -0.657127 0.505389" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.223264 -0.643505 0.494531 0.286227 -0.681488 0.560392" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="0.110345 -0.596492 0.441395 0.251517 -0.619838 0.505033" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.251517 -0.619838 0.505033 0.340802 -0.669226 0.5765" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.251517 -0.619838 0.505033 0.340528 -0.59903 0.541417" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.251517 -0.619838 0.505033 0.345078 -0.686176 0.522078" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="0.110345 -0.596492 0.441395 0.159745 -0.667236 0.579244" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.159745 -0.667236 0.579244 0.237688 -0.687683 0.64236" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.159745 -0.667236 0.579244 0.239148 -0.71879 0.650682" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.159745 -0.667236 0.579244 0.192572 -0.741775 0.655437" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.012" fromto="0.01 -0.5 0.26914 0.0693378 -0.496841 0.480362" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="0.0693378 -0.496841 0.480362 0.0706289 -0.432365 0.62847" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.0706289 -0.432365 0.62847 0.134991 -0.369199 0.716192" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.0706289 -0.432365 0.62847 0.0254214 -0.393434 0.733054" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="0.0693378 -0.496841 0.480362 0.168221 -0.430085 0.588688" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.168221 -0.430085 0.588688 0.247245 -0.371072 0.631233" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.168221 -0.430085 0.588688 0.184166 -0.396436 0.681082" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.168221 -0.430085 0.588688 0.218813 -0.413077 0.69347" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="0.0693378 -0.496841 0.480362 0.0962899 -0.522049 0.646608" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.0962899 -0.522049 0.646608 0.059581 -0.524663 0.771418" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.0962899 -0.522049 0.646608 0.152329 -0.50141 0.765837" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.012" fromto="0.01 -0.5 0.26914 -0.042186 -0.450042 0.467963" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="-0.042186 -0.450042 0.467963 -0.0318689 -0.386752 0.610495" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="-0.0318689 -0.386752 0.610495 -0.0510121 -0.319579 0.676788" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="-0.0318689 -0.386752 0.610495 -0.0655709 -0.3246 0.693725" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="-0.0318689 -0.386752 0.610495 -0.0534746 -0.313701 0.689928" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.0069282" fromto="-0.042186 -0.450042 0.467963 -0.0612619 -0.464718 0.622657" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="-0.0612619 -0.464718 0.622657 -0.0699927 -0.50852 0.737207" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="-0.0612619 -0.464718 0.622657 -0.0615843 -0.488348 0.72921" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.0069282" fromto="-0.042186 -0.450042 0.467963 -0.0999844 -0.338418 0.564168" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.004" fromto="-0.0999844 -0.338418 0.564168 -0.139765 -0.298735 0.648986" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.004" fromto="-0.0999844 -0.338418 0.564168 -0.104856 -0.29284 0.643933" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.004" fromto="-0.0999844 -0.338418 0.564168 -0.121972 -0.300379 0.663424" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.003" fromto="0.0441572 -0.409569 0.68971 -0.000443184 -0.375948 0.657915" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0959125 0.0412241 0.001" pos="-0.16212 -0.570262 0.735769" quat="0.290634 -0.0146831 0.0705069 -0.95412" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0773736 0.0269624 0.001" pos="0.264275 -0.309551 0.568513" quat="0.778039 0.162223 0.485073 0.364751" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.102159 0.0318792 0.001" pos="0.0924135 -0.327705 0.705248" quat="0.292715 0.150824 0.129587 0.935295" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0538403 0.0175133 0.001" pos="0.179766 -0.672835 0.669723" quat="0.561209 0.38383 -0.53281 0.503818" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.107556 0.0480734 0.001" pos="0.108883 -0.25007 0.704087" quat="0.620723 -0.0904902 -0.0338607 0.778054" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0604381 0.0244425 0.001" pos="-0.0154903 -0.52049 0.767223" quat="0.0244916 -0.0272687 -0.120305 0.99206" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0484249 0.018346 0.001" pos="-0.120719 -0.346827 0.715801" quat="0.142791 -0.211797 0.187905 -0.94839" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0989673 0.029935 0.001" pos="0.045235 -0.416199 0.740488" quat="0.588471 -0.143547 -0.349151 0.714975" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.053446 0.0192158 0.001" pos="0.293138 -0.364067 0.582829" quat="0.922607 0.0910043 0.372892 0.0382938" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0739133 0.0249466 0.001" pos="-0.0120984 -0.357122 0.746793" quat="0.86535 -0.0336641 -0.484903 -0.122086" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0672867 0.0227275 0.001" pos="0.153684 -0.41973 0.775723" quat="0.687156 -0.189873 -0.266642 0.648588" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.059891 0.022654 0.001" pos="0.00189639 -0.568234 0.760725" quat="0.302792 0.0519527 -0.155443 -0.938859" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0997443 0.0334058 0.001" pos="-0.0129871 -0.43631 0.781111" quat="0.426408 0.0442648 -0.00527023 0.903432" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.109513 0.0474219 0.001" pos="-0.17467 -0.525155 0.700541" quat="0.201867 -0.0674002 -0.0777729 -0.973991" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0967223 0.0371618 0.001" pos="0.0532836 -0.416858 0.762324" quat="0.621412 0.194915 0.0423124 0.757671" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0993991 0.0389447 0.001" pos="0.10003 -0.70931 0.602385" quat="0.830227 0.544581 -0.0398245 -0.112109" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.112405 0.0456387 0.001" pos="-0.188435 -0.392335 0.720417" quat="0.543724 0.115595 -0.6307 -0.541498" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0671967 0.029255 0.001" pos="-0.165663 -0.326487 0.686275" quat="0.145182 -0.328876 0.194589 -0.912632" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.118974 0.0357952 0.001" pos="0.188301 -0.510406 0.741739" quat="0.688307 -0.23362 -0.216363 -0.6518" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0940529 0.0295623 0.001" pos="0.301247 -0.620344 0.595909" quat="0.897571 -0.291077 0.0414787 0.328511" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0632607 0.0239931 0.001" pos="0.222438 -0.670263 0.697472" quat="0.739692 0.137551 -0.545737 0.368926" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0789425 0.0244929 0.001" pos="-0.00320663 -0.421721 0.748652" quat="0.899459 0.0368853 -0.218026 0.376931" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0759762 0.0261456 0.001" pos="-0.13278 -0.298917 0.652666" quat="0.113487 -0.150286 -0.44992 0.872987" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.119296 0.05 0.001" pos="0.405743 -0.626752 0.536946" quat="0.954136 -0.201443 0.0389003 0.218017" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.111687 0.046602 0.001" pos="0.420749 -0.660743 0.486363" quat="0.94792 -0.137849 0.286602 0.0174622" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0762991 0.0229574 0.001" pos="-0.0635252 -0.381221 0.716474" quat="0.0638147 -0.0938679 -0.037544 0.992828" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0684679 0.0278455 0.001" pos="-0.242822 -0.547599 0.454621" quat="0.192158 -0.407984 0.0396735 0.891656" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0535648 0.0183507 0.001" pos="0.284168 -0.67089 0.59904" quat="0.859304 0.428339 0.278659 -0.0217086" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0897645 0.0377884 0.001" pos="-0.255065 -0.655558 0.472568" quat="0.517951 0.0577092 0.339461 -0.783047" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.123212 0.0418633 0.001" pos="0.33568 -0.741734 0.451558" quat="0.890696 0.127584 0.235954 -0.367026" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0928997 0.0400086 0.001" pos="-0.229974 -0.519159 0.612561" quat="0.0440853 0.0425236 0.129306 0.989711" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0946628 0.0418487 0.001" pos="0.0635774 -0.611763 0.649595" quat="0.816503 0.411031 0.000390069 0.405434" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0773698 0.0291583 0.001" pos="0.0813961 -0.43046 0.791033" quat="0.857361 0.199972 -0.464163 -0.0974443" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.113133 0.0363467 0.001" pos="0.0341182 -0.45505 0.77512" quat="0.92384 -0.212176 -0.296919 0.115501" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0921863 0.036129 0.001" pos="0.198383 -0.519029 0.678787" quat="0.564963 -0.473354 0.162872 -0.655916" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.11531 0.0347189 0.001" pos="-0.0690869 -0.181301 0.665551" quat="0.807953 0.223899 0.136155 0.527772" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.11551 0.0453521 0.001" pos="-0.10579 -0.631628 0.698028" quat="0.7581 -0.0681485 -0.304269 -0.572766" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0412464 0.0168283 0.001" pos="0.224446 -0.375476 0.644592" quat="0.911895 0.273276 0.132402 0.276111" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0879063 0.0357951 0.001" pos="0.0775877 -0.638949 0.601139" quat="0.917863 0.343565 -0.011766 0.198376" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0828678 0.0265328 0.001" pos="-0.239089 -0.482804 0.607729" quat="0.455433 -0.129373 -0.360936 0.803473" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0707998 0.0231629 0.001" pos="-0.0102695 -0.453293 0.751932" quat="0.911154 0.0566984 -0.28665 0.290544" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0787635 0.0340468 0.001" pos="-0.149896 -0.303088 0.665287" quat="0.123161 -0.139306 -0.177676 0.966362" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0916788 0.0391578 0.001" pos="-0.100322 -0.204262 0.590678" quat="0.642376 -0.318564 -0.132298 0.684374" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.100491 0.0384781 0.001" pos="-0.1341 -0.397927 0.734751" quat="0.172509 -0.364427 0.247934 -0.880887" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0446108 0.0176039 0.001" pos="0.250106 -0.401046 0.631813" quat="0.978378 0.0235178 0.11918 0.167388" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.05843 0.019384 0.001" pos="0.0078497 -0.750772 0.593457" quat="0.753931 0.270459 -0.135195 -0.583235" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0986708 0.0345303 0.001" pos="-0.0468388 -0.585425 0.644046" quat="0.587983 0.221795 -0.229287 0.74331" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0807588 0.036266 0.001" pos="0.0258713 -0.264033 0.710103" quat="0.946722 0.134235 -0.0710027 0.284002" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0466515 0.0180443 0.001" pos="0.023521 -0.559345 0.72283" quat="0.279315 0.119627 -0.368115 -0.878729" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0494367 0.0165676 0.001" pos="0.0486288 -0.586933 0.783851" quat="0.63134 -0.128164 0.00244735 -0.764839" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0755999 0.0255597 0.001" pos="0.313344 -0.667541 0.659445" quat="0.882969 -0.36033 -0.159011 0.255428" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.110247 0.046466 0.001" pos="-0.0127827 -0.601684 0.725258" quat="0.807932 -0.204847 0.113711 -0.540697" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0907767 0.0332052 0.001" pos="0.0765496 -0.338392 0.798801" quat="0.177583 0.438422 -0.0245798 0.880708" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.110605 0.0475748 0.001" pos="-0.0917994 -0.262858 0.575988" quat="0.53867 -0.0528877 0.384275 0.747911" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0525384 0.0212775 0.001" pos="-0.112701 -0.525827 0.708732" quat="0.347767 0.00438178 -0.155798 -0.924536" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0653693 0.0206553 0.001" pos="-0.00209799 -0.380164 0.705593" quat="0.865687 -0.0663476 -0.477343 -0.135382" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.092454 0.0336513 0.001" pos="0.357183 -0.707423 0.42534" quat="0.768101 0.299857 0.400861 -0.39927" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0947129 0.0372293 0.001" pos="-0.226203 -0.671772 0.501662" quat="0.536 -0.0824476 0.218528 -0.811265" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.116631 0.0353793 0.001" pos="-0.011855 -0.2 0.636302" quat="0.923675 -0.00945307 0.0274706 0.382073" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0501874 0.0181258 0.001" pos="-0.168181 -0.287257 0.658361" quat="0.0755413 0.0926194 -0.307573 0.943988" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.111583 0.0466102 0.001" pos="0.259843 -0.821022 0.587172" quat="0.878701 -0.0646067 0.305502 -0.361081" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.107472 0.0328951 0.001" pos="0.271625 -0.281557 0.553982" quat="0.678288 -0.394609 0.0957816 0.612401" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.108816 0.0467133 0.001" pos="0.26188 -0.664053 0.759391" quat="0.758538 0.128131 -0.514821 0.378367" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0582038 0.0251003 0.001" pos="-0.235714 -0.519767 0.489546" quat="0.414897 -0.196066 0.00904041 0.888446" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0817974 0.0338441 0.001" pos="0.354861 -0.579241 0.581375" quat="0.806237 0.392114 -0.0464719 0.440532" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0653848 0.0239365 0.001" pos="0.281395 -0.676777 0.579576" quat="0.937227 -0.201114 0.270528 0.0892896" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0863082 0.0298567 0.001" pos="-0.141949 -0.61122 0.674452" quat="0.649113 -0.000651879 -0.378977 -0.659566" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.115275 0.05 0.001" pos="-0.0776646 -0.61562 0.714122" quat="0.810478 -0.198282 -0.217374 -0.506516" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0654007 0.0256078 0.001" pos="-0.239461 -0.644618 0.499243" quat="0.481611 0.233033 -0.154816 -0.830529" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.116214 0.0355354 0.001" pos="0.294382 -0.640352 0.740201" quat="0.82833 -0.156025 -0.463345 0.273563" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0535107 0.0213589 0.001" pos="0.216946 -0.69172 0.570439" quat="0.280605 -0.452321 0.0255399 -0.846176" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0518341 0.0185534 0.001" pos="0.112979 -0.54483 0.806185" quat="0.948191 0.0203455 -0.277597 -0.153164" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.106683 0.0458093 0.001" pos="0.236512 -0.364858 0.657497" quat="0.956703 -0.217432 0.164109 0.102523" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.103517 0.0362755 0.001" pos="0.395265 -0.722591 0.62308" quat="0.747492 -0.391131 -0.363096 -0.395517" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0622702 0.0220661 0.001" pos="0.124544 -0.523138 0.813229" quat="0.858602 -0.427975 -0.256988 -0.116607" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0846676 0.0379541 0.001" pos="0.0340322 -0.496083 0.699874" quat="0.987642 -0.0588966 -0.102783 -0.102615" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0680742 0.0302216 0.001" pos="0.286852 -0.659122 0.668052" quat="0.89299 0.230135 -0.0834912 0.377673" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0664155 0.0251245 0.001" pos="0.117595 -0.406475 0.779406" quat="0.550046 -0.385022 -0.42231 -0.608984" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.124915 0.0439464 0.001" pos="0.345445 -0.609664 0.601878" quat="0.889338 -0.318957 0.0391103 0.325292" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.117172 0.0376475 0.001" pos="0.297138 -0.623485 0.705181" quat="0.853183 0.229905 -0.191234 0.427379" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0743052 0.0268652 0.001" pos="-0.211581 -0.280578 0.604552" quat="0.143704 -0.152828 -0.102817 0.972328" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.118407 0.0488342 0.001" pos="0.0687529 -0.301344 0.70458" quat="0.954418 0.085707 -0.202037 0.20229" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0758898 0.032212 0.001" pos="0.280651 -0.659851 0.702766" quat="0.8535 0.133623 -0.290241 0.411634" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0578068 0.0248181 0.001" pos="-0.169753 -0.351159 0.668582" quat="0.202745 -0.312058 0.383248 -0.845361" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0445583 0.0176405 0.001" pos="-0.00693652 -0.734769 0.581704" quat="0.758571 0.0786506 -0.00856798 -0.64677" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0877846 0.0324735 0.001" pos="-0.116061 -0.358859 0.739327" quat="0.225652 -0.347076 -0.155767 -0.896859" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.102162 0.0447046 0.001" pos="0.379511 -0.57371 0.466407" quat="0.890765 -0.125381 0.127973 0.417661" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.124222 0.0403654 0.001" pos="-0.0375397 -0.262581 0.736311" quat="0.884671 0.290667 -0.276438 0.237595" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0816392 0.0319363 0.001" pos="-0.128121 -0.375971 0.723316" quat="0.675121 0.111333 -0.539844 -0.490291" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0694046 0.0269795 0.001" pos="0.270079 -0.460678 0.640692" quat="0.968892 -0.0275317 0.0392583 -0.242795" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.109299 0.0347624 0.001" pos="0.222764 -0.446318 0.729015" quat="0.67422 0.675427 -0.284462 -0.0911372" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0785865 0.0255063 0.001" pos="0.296636 -0.692574 0.574927" quat="0.943352 -0.132589 0.303959 -0.0107168" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0416918 0.0170709 0.001" pos="0.142791 -0.446966 0.778441" quat="0.502851 -0.40375 -0.600594 0.472666" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.105523 0.0332356 0.001" pos="-0.0151906 -0.27686 0.711228" quat="0.965819 0.0806271 -0.212098 0.12533" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0583267 0.0195954 0.001" pos="0.0707747 -0.594851 0.738097" quat="0.689522 0.000417397 -0.168374 -0.704421" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0566176 0.0207297 0.001" pos="0.280662 -0.693725 0.601126" quat="0.960562 -0.176309 0.187232 0.105739" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.102594 0.0344393 0.001" pos="-0.073439 -0.196987 0.590963" quat="0.776297 -0.156101 0.028709 0.610058" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.115476 0.0454109 0.001" pos="-0.205076 -0.394834 0.702012" quat="0.477386 -0.0862418 -0.344722 -0.803636" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0659957 0.0239345 0.001" pos="0.209555 -0.686234 0.706817" quat="0.470997 0.504729 -0.380761 0.615168" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0581641 0.0176104 0.001" pos="0.370086 -0.608176 0.569366" quat="0.801511 -0.479046 -0.258605 0.247423" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.112115 -0.315722 0.3" quat="0.945112 0 0 -0.326745" material="board"/>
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
    <body name="avocado" pos="-0.0021154 -0.355722 0.587717" quat="0.993285 0.109094 -0.0385257 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0185297 0.0185297 0.0192157" pos="0 0 -0.00410853" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.014338 0.014338 0.0179212" pos="0 0 0.005403" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0213242 0.000801089 -0.000504983 0.0384075" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000801089 -0.000504983 0.0384075 0.00320436 -0.00201993 0.0554908" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00320436 -0.00201993 0.0554908 0.0072098 -0.00454485 0.0725741" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0418695 -0.0717254 0.576667" xyaxes="-0.993194 -0.116474 0 -0.0105024 0.0895561 0.995926" fovy="69.4"/>
  </worldbody>
</mujoco>
