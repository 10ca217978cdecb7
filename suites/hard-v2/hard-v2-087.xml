<mujoco model="hard-v2-087">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.2763" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.2763 -0.0469518 -0.630353 0.450156" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0469518 -0.630353 0.450156 -0.0688134 -0.776903 0.528788" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.0688134 -0.776903 0.528788 -0.113044 -0.839439 0.604604" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.0688134 -0.776903 0.528788 -0.11501 -0.888893 0.542519" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.0688134 -0.776903 0.528788 -0.0639093 -0.901113 0.558569" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.0469518 -0.630353 0.450156 -0.0589061 -0.78799 0.524597" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.0589061 -0.78799 0.524597 -0.0444809 -0.877165 0.612581" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.0589061 -0.78799 0.524597 -0.0245003 -0.867435 0.593483" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.0589061 -0.78799 0.524597 -0.0206136 -0.911484 0.545425" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.0469518 -0.630353 0.450156 -0.171188 -0.657407 0.515488" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.171188 -0.657407 0.515488 -0.251605 -0.710547 0.542288" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.171188 -0.657407 0.515488 -0.243417 -0.644438 0.590214" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.2763 0.069822 -0.525027 0.430952" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="0.069822 -0.525027 0.430952 0.144089 -0.587331 0.515551" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.144089 -0.587331 0.515551 0.216622 -0.589247 0.568376" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="0.144089 -0.587331 0.515551 0.162685 -0.636832 0.599539" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="0.069822 -0.525027 0.430952 0.0809885 -0.519104 0.546212" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="0.0809885 -0.519104 0.546212 0.0596388 -0.499837 0.615112" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="0.0809885 -0.519104 0.546212 0.0747749 -0.489555 0.610935" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.2763 -0.0471147 -0.444693 0.441346" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.0471147 -0.444693 0.441346 -0.0295633 -0.412496 0.550572" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.0295633 -0.412496 0.550572 0.00485148 -0.392767 0.614692" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.0295633 -0.412496 0.550572 0.0150338 -0.383313 0.613165" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.0295633 -0.412496 0.550572 -0.0550708 -0.368792 0.612383" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="-0.0471147 -0.444693 0.441346 -0.0600525 -0.43826 0.569566" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.0600525 -0.43826 0.569566 -0.119395 -0.397128 0.634619" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.0600525 -0.43826 0.569566 -0.029629 -0.412396 0.654708" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.0600525 -0.43826 0.569566 -0.117922 -0.448822 0.649301" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.0471147 -0.444693 0.441346 -0.146709 -0.391427 0.507217" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.146709 -0.391427 0.507217 -0.187482 -0.317144 0.524899" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.146709 -0.391427 0.507217 -0.215356 -0.377336 0.547477" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.146709 -0.391427 0.507217 -0.240758 -0.375554 0.544516" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.003" fromto="0.01 -0.5 0.2763 0.0150899 -0.355957 0.703386" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0912676 0.0274284 0.001" pos="-0.100006 -0.544192 0.692619" quat="0.686981 -0.335191 0.017779 -0.644505" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.106494 0.038723 0.001" pos="-0.26228 -0.466334 0.598702" quat="0.518358 -0.0829373 -0.415277 -0.742948" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.123099 0.0442675 0.001" pos="-0.34623 -0.732684 0.563501" quat="0.357107 -0.015142 0.308211 -0.881619" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0896529 0.0282311 0.001" pos="-0.208143 -0.783639 0.498901" quat="0.594141 0.39701 -0.207947 -0.667935" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0692046 0.02153 0.001" pos="-0.00931789 -0.4581 0.596116" quat="0.183949 -0.211484 -0.522625 0.805171" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0844866 0.0351288 0.001" pos="-0.238527 -0.46529 0.53917" quat="0.464698 0.0107172 -0.141701 -0.873992" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0605877 0.0218778 0.001" pos="-0.0488288 -0.867178 0.613876" quat="0.895114 0.197827 -0.290729 -0.274065" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0775589 0.0330289 0.001" pos="-0.222238 -0.4022 0.635016" quat="0.426181 -0.519041 -0.301575 -0.676771" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0739332 0.0289884 0.001" pos="0.105422 -0.567099 0.639917" quat="0.628434 -0.553953 -0.0266996 -0.54543" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0810908 0.0264014 0.001" pos="-0.196198 -0.418215 0.58847" quat="0.0348379 0.176618 -0.163233 -0.970024" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0798105 0.0283186 0.001" pos="-0.0278282 -0.516286 0.59245" quat="0.0539479 0.00932571 -0.0939502 -0.99407" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0442376 0.0191408 0.001" pos="-0.0240866 -0.382679 0.652164" quat="0.142841 0.46399 -0.160136 0.859457" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.078261 0.0319772 0.001" pos="-0.0854993 -0.951524 0.601052" quat="0.708698 -0.383606 -0.134357 -0.576664" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.101979 0.0336842 0.001" pos="-0.144878 -0.878018 0.478735" quat="0.371238 0.176012 0.261715 -0.873331" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0654999 0.0219294 0.001" pos="-0.117311 -0.885046 0.500851" quat="0.327811 0.275366 0.0586844 -0.901814" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.113159 0.0413004 0.001" pos="0.0915666 -0.601508 0.679643" quat="0.75503 -0.196022 -0.253619 -0.571998" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0820359 0.0315064 0.001" pos="-0.160807 -0.363377 0.665913" quat="0.507278 0.147289 0.0767885 0.845623" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0930625 0.0397539 0.001" pos="0.103179 -0.439967 0.604084" quat="0.967764 0.0186699 -0.00359001 -0.251141" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.115313 0.05 0.001" pos="-0.299768 -0.349318 0.516392" quat="0.00325633 -0.00170248 0.318383 0.947955" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0906202 0.0306009 0.001" pos="-0.148104 -0.914178 0.591457" quat="0.194154 -0.265982 0.232441 -0.915166" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0869214 0.0366528 0.001" pos="-0.0401419 -0.956775 0.54699" quat="0.620928 0.194202 0.133502 -0.747604" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0719406 0.0301318 0.001" pos="0.12152 -0.416417 0.605991" quat="0.815398 -0.322428 -0.146238 0.458018" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0876841 0.0361741 0.001" pos="-0.0451042 -0.939824 0.530309" quat="0.655216 -0.083836 0.435682 -0.611428" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.084564 0.0302181 0.001" pos="0.0076352 -0.880778 0.456405" quat="0.688273 -0.524852 0.491529 0.0959666" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0993297 0.0429856 0.001" pos="0.0400537 -0.832829 0.68127" quat="0.881169 0.0765324 -0.417626 0.208023" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0700798 0.0245669 0.001" pos="0.0551229 -0.411217 0.647339" quat="0.928939 0.36762 0.0428583 -0.00950019" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.1071 0.0322343 0.001" pos="0.269187 -0.520826 0.490523" quat="0.92296 0.0652047 0.25417 0.281586" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.124528 0.0384331 0.001" pos="-0.305863 -0.410007 0.453422" quat="0.175009 0.290716 0.1941 -0.920424" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.124974 0.0404401 0.001" pos="0.185037 -0.498502 0.66207" quat="0.915697 -0.273919 -0.290162 -0.047688" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0963788 0.0310805 0.001" pos="-0.0797369 -0.389222 0.735294" quat="0.743955 -0.343443 -0.564605 0.0989936" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0856804 0.0264559 0.001" pos="0.0280251 -0.827377 0.642829" quat="0.920286 0.196466 -0.297444 0.161251" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0417424 0.016008 0.001" pos="0.0733651 -0.444974 0.619732" quat="0.78702 0.0394073 -0.0209119 0.615313" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0900757 0.0399449 0.001" pos="0.170395 -0.491778 0.653984" quat="0.976971 0.0160643 -0.21268 -0.00600246" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0646386 0.024203 0.001" pos="-0.138653 -0.444913 0.694466" quat="0.214098 -0.571807 0.233735 -0.756681" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0744957 0.0283659 0.001" pos="-0.209669 -0.676305 0.660959" quat="0.796352 -0.0165986 -0.561946 -0.22308" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0478725 0.0190024 0.001" pos="-0.111033 -0.346554 0.594874" quat="0.201594 -0.113116 0.13158 0.963977" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0732771 0.0275779 0.001" pos="-0.098842 -0.934037 0.58015" quat="0.397918 0.208082 -0.145564 -0.881575" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.04062 0.015 0.001" pos="-0.111638 -0.891476 0.585014" quat="0.688841 -0.195302 0.414841 -0.561483" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0914615 0.0407397 0.001" pos="-0.214321 -0.904898 0.507659" quat="0.11931 0.139094 0.270317 -0.94517" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0528531 0.0183906 0.001" pos="-0.0659574 -0.905794 0.494638" quat="0.598171 0.370091 0.284327 -0.651446" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.042701 0.0169819 0.001" pos="-0.0184121 -0.902041 0.55084" quat="0.763841 -0.116528 0.437832 -0.459642" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0824522 0.0296576 0.001" pos="-0.0976982 -0.931848 0.577734" quat="0.760711 -0.00747421 0.187333 -0.621425" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0565608 0.0247527 0.001" pos="-0.0704737 -0.851455 0.660856" quat="0.8431 0.294325 -0.446526 0.0562978" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0884358 0.0359058 0.001" pos="-0.0414681 -0.327285 0.590324" quat="0.731951 0.0894005 0.120314 0.664665" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0620202 0.0251144 0.001" pos="-0.0940188 -0.862191 0.46788" quat="0.666388 0.136691 0.550442 -0.484" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.11794 0.0405534 0.001" pos="0.318273 -0.632542 0.494445" quat="0.939318 -0.000142445 0.296049 -0.17331" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.102312 0.041407 0.001" pos="0.04133 -0.831906 0.68385" quat="0.880004 -0.0785564 -0.449454 0.131958" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.057285 0.0210989 0.001" pos="-0.172281 -0.442569 0.653678" quat="0.365506 -0.0242876 -0.302211 -0.880048" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0924346 0.0339198 0.001" pos="-0.155044 -0.393614 0.605731" quat="0.0734086 -0.0231015 -0.223328 -0.971701" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0590078 0.0219087 0.001" pos="-0.121573 -0.940817 0.53502" quat="0.279651 0.179732 -0.0386301 -0.942337" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0448126 0.0172145 0.001" pos="0.0298554 -0.451065 0.601588" quat="0.471629 0.122985 0.355525 0.797523" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0463371 0.0154485 0.001" pos="0.213269 -0.560751 0.622588" quat="0.622949 0.290865 -0.439486 0.578087" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0671494 0.0217251 0.001" pos="-0.0865715 -0.863909 0.681872" quat="-0.0678647 0.489092 0.279231 0.823537" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0797738 0.0242968 0.001" pos="0.195161 -0.514183 0.603548" quat="0.74166 -0.0507685 -0.447112 0.497447" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0616001 0.0223937 0.001" pos="-0.275406 -0.685685 0.533464" quat="0.258914 0.141273 0.0960638 -0.950672" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.051222 0.0205752 0.001" pos="-0.0874762 -0.919844 0.49669" quat="0.74351 0.338097 0.20361 -0.539838" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.104864 0.0320724 0.001" pos="0.181222 -0.439531 0.634045" quat="0.908516 0.344427 -0.0166414 0.235989" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.107202 0.0403065 0.001" pos="-0.0967474 -0.277179 0.640348" quat="0.688314 -0.344801 -0.312754 0.556346" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0915793 0.0295761 0.001" pos="-0.253377 -0.281109 0.523375" quat="0.52454 -0.206443 -0.110897 0.818499" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0796336 0.0300643 0.001" pos="-0.018181 -0.283376 0.599023" quat="0.813625 -0.170254 -0.0409789 0.554391" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.120432 0.05 0.001" pos="-0.289935 -0.765538 0.612254" quat="0.488818 -0.236818 0.1623 -0.823792" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.100503 0.0361895 0.001" pos="-0.0359521 -0.834583 0.717128" quat="0.663539 0.315315 -0.47969 0.479781" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.122248 0.05 0.001" pos="-0.0750047 -0.566453 0.687564" quat="0.675708 -0.377919 0.0311484 -0.63216" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0597175 0.0220486 0.001" pos="-0.159508 -0.861969 0.573663" quat="0.185847 -0.212886 -0.259178 -0.923562" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0794017 0.024511 0.001" pos="-0.330468 -0.683041 0.498388" quat="0.145823 -0.246067 -0.0230474 0.957943" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.054288 0.0164811 0.001" pos="-0.165563 -0.376977 0.590566" quat="0.201166 -0.270029 0.025484 0.941258" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.060874 0.0231942 0.001" pos="0.0250242 -0.46153 0.664092" quat="0.935742 0.0406704 -0.131374 -0.324768" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0484728 0.0153541 0.001" pos="-0.241045 -0.741757 0.493153" quat="0.571107 0.275263 0.213744 -0.743223" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0705123 0.0217871 0.001" pos="-0.0562518 -0.896239 0.633942" quat="0.814737 0.410214 -0.331706 -0.240621" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0512012 0.0206626 0.001" pos="0.108317 -0.519777 0.653629" quat="0.922276 -0.0962887 -0.322906 -0.189389" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.104813 0.0399813 0.001" pos="-0.000277083 -0.964358 0.479157" quat="0.869194 0.10025 0.341702 -0.343063" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.120074 0.042659 0.001" pos="-0.104902 -0.384588 0.678378" quat="0.236103 0.324342 -0.390891 0.828409" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0907506 0.037436 0.001" pos="-0.189928 -0.920545 0.61011" quat="0.233009 -0.302467 -0.200297 -0.902276" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.117087 0.05 0.001" pos="-0.065176 -0.508268 0.735604" quat="0.522875 -0.314963 -0.156214 -0.776529" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0921399 0.0311825 0.001" pos="-0.16933 -0.865989 0.519865" quat="0.315498 0.202105 0.139597 -0.916585" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0669319 0.0293576 0.001" pos="-0.245803 -0.712671 0.629731" quat="0.45678 -0.487107 0.158202 -0.727359" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0448073 0.015 0.001" pos="-0.0288159 -0.85707 0.666689" quat="0.790797 0.0748486 -0.547014 0.264222" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.114011 0.0450025 0.001" pos="-0.175998 -0.482139 0.713442" quat="0.489145 -0.203386 -0.293694 -0.795686" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.118762 0.0450204 0.001" pos="-0.318625 -0.483927 0.553713" quat="0.403604 -0.214573 0.349608 -0.817824" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.1038 0.0345013 0.001" pos="-0.0308788 -0.913187 0.641739" quat="0.899987 -0.153926 -0.130722 -0.386319" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0904423 0.028293 0.001" pos="0.216042 -0.705827 0.546443" quat="0.824014 -0.312813 0.310164 -0.356296" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.124881 0.0375064 0.001" pos="-0.0560487 -0.996498 0.650704" quat="0.600104 -0.11495 -0.511328 -0.604322" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0797084 0.0281154 0.001" pos="-0.166886 -0.336169 0.582726" quat="0.416847 -0.23328 0.114262 0.87107" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0667207 0.0206072 0.001" pos="-0.131099 -0.88852 0.468837" quat="0.354984 0.443231 0.209999 -0.795885" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.111999 0.0473331 0.001" pos="-0.0647618 -0.909432 0.43876" quat="0.711718 0.00472136 0.575434 -0.402879" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.11907 0.0378807 0.001" pos="-0.208503 -0.332372 0.560563" quat="0.255656 -0.301072 -0.050055 0.917328" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0428248 0.015 0.001" pos="-0.0214783 -0.383995 0.653282" quat="-0.136835 0.471554 0.303276 0.816662" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0878814 0.0381953 0.001" pos="-0.198321 -0.636517 0.6778" quat="0.820011 0.1025 -0.549373 0.123552" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.118708 0.0374474 0.001" pos="-0.0721237 -0.548779 0.724678" quat="0.735505 -0.357359 -0.113955 -0.564218" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0810971 0.0300114 0.001" pos="-0.130399 -0.317903 0.588541" quat="0.618054 0.0255274 0.311098 0.721509" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0910364 0.0325012 0.001" pos="-0.289598 -0.755607 0.456603" quat="0.371742 0.399034 0.189404 -0.816521" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0441663 0.015 0.001" pos="-0.0858128 -0.893958 0.578173" quat="0.682044 -0.394877 -0.151029 -0.596723" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0535756 0.0216891 0.001" pos="0.0649584 -0.56191 0.635368" quat="0.693677 -0.132925 -0.273556 -0.652925" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.098456 0.0302186 0.001" pos="-0.035493 -0.487069 0.616654" quat="0.0463848 0.0793867 -0.105341 0.990176" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0808073 0.0308474 0.001" pos="0.0530958 -0.938846 0.600172" quat="0.915984 -0.213655 -0.261341 -0.216854" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0978293 0.0378362 0.001" pos="-0.0789423 -0.939013 0.535058" quat="0.512736 0.216499 -0.0445986 -0.829603" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.102726 0.0378438 0.001" pos="0.036912 -0.899486 0.619924" quat="0.875009 0.215194 -0.424927 -0.0865298" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.076822 0.0246152 0.001" pos="-0.0719029 -0.294513 0.565973" quat="0.618755 -0.0349606 0.271803 0.736236" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.077686 0.0347027 0.001" pos="0.013525 -0.848512 0.468661" quat="0.909266 0.113127 0.335194 -0.219277" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0428353 0.0187344 0.001" pos="-0.111717 -0.412856 0.689742" quat="0.635102 -0.403762 -0.437444 -0.492204" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.118659 0.05 0.001" pos="0.0238467 -0.93963 0.499137" quat="0.838838 0.11182 0.275737 -0.455869" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.114584 0.0463655 0.001" pos="0.125313 -0.361707 0.57841" quat="0.939065 0.288022 0.172039 0.0748551" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.108606 0.0467706 0.001" pos="-0.329025 -0.60974 0.514665" quat="0.105195 -0.274419 -0.196997 0.935318" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0577656 0.0216681 0.001" pos="-0.154385 -0.262086 0.557282" quat="0.767465 -0.365346 -0.434518 0.297848" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.123263 0.0420035 0.001" pos="-0.00407675 -0.954839 0.669215" quat="0.80611 -0.258662 -0.379116 -0.373566" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.120721 0.0491245 0.001" pos="0.045426 -0.369001 0.694858" quat="0.800013 0.456483 -0.316695 0.226512" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.076423 0.0268818 0.001" pos="-0.159539 -0.792283 0.667633" quat="0.307967 0.388422 -0.0243539 0.868154" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0711611 0.0251925 0.001" pos="-0.295953 -0.581806 0.562996" quat="0.350286 -0.26912 -0.217744 0.870323" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0986007 0.0364975 0.001" pos="0.261242 -0.485647 0.581784" quat="0.802809 0.227923 0.0811455 0.544944" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.11413 0.0448364 0.001" pos="0.0260669 -0.896481 0.435321" quat="0.745505 0.449055 0.266401 -0.414249" material="leaf"/>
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
    <body name="avocado" pos="0.0324009 -0.347992 0.583337" quat="0.998654 0.029756 -0.042473 0">
      <geom name="avocado_body" type="ellipsoid" size="0.020148 0.020148 0.0237839" pos="0 0 -0.000796789" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0193092 0.0193092 0.0235328" pos="0 0 0.00104783" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0225807 -0.000782707 -8.58128e-05 0.0555022" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000782707 -8.58128e-05 0.0555022 -0.00313083 -0.000343251 0.0884238" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00313083 -0.000343251 0.0884238 -0.00704436 -0.000772316 0.121345" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.00927479 -0.0425685 0.617039" xyaxes="-0.998728 -0.0504149 0 0.0031985 -0.0633628 0.997985" fovy="69.4"/>
  </worldbody>
</mujoco>
