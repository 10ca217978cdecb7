<mujoco model="hard-v1-157">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.365356" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.365356 -0.0842266 -0.610736 0.570791" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0842266 -0.610736 0.570791 -0.21055 -0.584616 0.715931" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.21055 -0.584616 0.715931 -0.254715 -0.605705 0.841501" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.21055 -0.584616 0.715931 -0.270574 -0.519529 0.831107" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.0842266 -0.610736 0.570791 -0.216969 -0.625745 0.67555" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.216969 -0.625745 0.67555 -0.325153 -0.665123 0.708482" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.216969 -0.625745 0.67555 -0.288374 -0.664961 0.741849" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.216969 -0.625745 0.67555 -0.306366 -0.568925 0.735772" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.365356 0.0714779 -0.666949 0.580343" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="0.0714779 -0.666949 0.580343 0.0628619 -0.767072 0.722848" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.006" fromto="0.0628619 -0.767072 0.722848 0.0352862 -0.864654 0.810981" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.006" fromto="0.0628619 -0.767072 0.722848 0.0740169 -0.867884 0.804685" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.0714779 -0.666949 0.580343 0.045942 -0.728069 0.770169" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="0.045942 -0.728069 0.770169 0.0532355 -0.806983 0.864309" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.045942 -0.728069 0.770169 0.100053 -0.74537 0.905299" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.012" fromto="0.01 -0.5 0.365356 0.0961386 -0.512496 0.565819" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.0961386 -0.512496 0.565819 0.0951312 -0.458704 0.6894" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.0951312 -0.458704 0.6894 0.0977118 -0.460562 0.772075" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.0951312 -0.458704 0.6894 0.0867021 -0.444871 0.776883" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="0.0961386 -0.512496 0.565819 0.189541 -0.441245 0.65196" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.189541 -0.441245 0.65196 0.280403 -0.397828 0.693266" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.189541 -0.441245 0.65196 0.27113 -0.423873 0.732697" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="0.0961386 -0.512496 0.565819 0.214345 -0.465889 0.636619" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.214345 -0.465889 0.636619 0.302047 -0.432421 0.656111" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.214345 -0.465889 0.636619 0.313153 -0.454947 0.654065" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.214345 -0.465889 0.636619 0.290462 -0.392224 0.655783" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.012" fromto="0.01 -0.5 0.365356 0.0233077 -0.478236 0.502498" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="0.0233077 -0.478236 0.502498 0.0773516 -0.45024 0.588043" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.0773516 -0.45024 0.588043 0.12886 -0.44806 0.639329" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.0773516 -0.45024 0.588043 0.120188 -0.452951 0.643516" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.0773516 -0.45024 0.588043 0.0985067 -0.389544 0.626372" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="0.0233077 -0.478236 0.502498 -0.0157021 -0.432298 0.569341" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.0157021 -0.432298 0.569341 -0.0482776 -0.381976 0.593654" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.0157021 -0.432298 0.569341 -0.0348955 -0.376993 0.588244" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="0.0233077 -0.478236 0.502498 0.0126698 -0.470306 0.587885" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.0126698 -0.470306 0.587885 -0.0079954 -0.462642 0.640114" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="0.0126698 -0.470306 0.587885 -0.0047993 -0.433808 0.633444" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="0.0126698 -0.470306 0.587885 0.00268343 -0.428898 0.627147" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.012" fromto="0.01 -0.5 0.365356 -0.119774 -0.499031 0.592438" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.0069282" fromto="-0.119774 -0.499031 0.592438 -0.15564 -0.474401 0.747757" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="-0.15564 -0.474401 0.747757 -0.139239 -0.471496 0.875712" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="-0.15564 -0.474401 0.747757 -0.170311 -0.41679 0.828305" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.0069282" fromto="-0.119774 -0.499031 0.592438 -0.224237 -0.563599 0.753402" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.004" fromto="-0.224237 -0.563599 0.753402 -0.231082 -0.584323 0.881931" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.004" fromto="-0.224237 -0.563599 0.753402 -0.288482 -0.643065 0.853401" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.004" fromto="-0.224237 -0.563599 0.753402 -0.302463 -0.533379 0.882378" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.0069282" fromto="-0.119774 -0.499031 0.592438 -0.228974 -0.414289 0.690209" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.004" fromto="-0.228974 -0.414289 0.690209 -0.26676 -0.40297 0.736662" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.004" fromto="-0.228974 -0.414289 0.690209 -0.284987 -0.411908 0.746918" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.004" fromto="-0.228974 -0.414289 0.690209 -0.25995 -0.39105 0.697703" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.003" fromto="-0.135148 -0.488473 0.659014 -0.0429651 -0.384912 0.663879" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.118912 0.0360213 0.001" pos="0.0717879 -0.831108 0.929187" quat="0.790734 0.0114075 -0.600515 0.118288" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.124653 0.0409438 0.001" pos="-0.361682 -0.412172 0.606992" quat="-0.0951574 0.337472 -0.430141 -0.831887" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0946436 0.0311701 0.001" pos="-0.0657255 -0.874796 0.786571" quat="0.0798248 0.104902 -0.560376 -0.817681" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.121545 0.0427504 0.001" pos="-0.401375 -0.445771 0.684626" quat="0.176225 0.200669 0.20878 -0.940791" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0602248 0.0270502 0.001" pos="0.256989 -0.333965 0.645947" quat="0.611108 0.0523467 0.133012 0.778533" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0441824 0.0171537 0.001" pos="-0.306354 -0.581002 0.791159" quat="0.106823 0.0127767 0.123788 0.986459" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.100149 0.0444659 0.001" pos="-0.315589 -0.577216 0.937992" quat="0.389288 0.454095 -0.116891 0.792836" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0803855 0.027069 0.001" pos="0.0495607 -0.853346 0.895728" quat="0.26816 0.547625 -0.231963 0.757885" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0452073 0.015 0.001" pos="0.123799 -0.392246 0.622637" quat="0.809328 0.00568391 -0.0670727 0.583487" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0692343 0.0301309 0.001" pos="0.12445 -0.920476 0.765169" quat="0.890255 -0.0965633 0.280231 -0.345821" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0462681 0.0205223 0.001" pos="0.0657216 -0.691289 0.896027" quat="0.506554 -0.317509 -0.732701 0.325175" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0759546 0.0290517 0.001" pos="0.274975 -0.310122 0.619836" quat="0.63028 -0.132711 0.155836 0.7489" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0680918 0.0242192 0.001" pos="0.272984 -0.325798 0.730312" quat="0.537784 0.430089 0.138759 0.711729" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0933336 0.0388349 0.001" pos="-0.166908 -0.66791 0.879182" quat="0.838023 -0.29892 0.0738315 -0.45046" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.101414 0.0437162 0.001" pos="0.0820433 -0.458333 0.740554" quat="0.085257 -0.571631 -0.0469242 -0.814719" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0646698 0.0238703 0.001" pos="0.124581 -0.512033 0.684314" quat="0.699661 0.0111237 -0.436 -0.56591" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0551287 0.0195416 0.001" pos="0.118174 -0.38491 0.769988" quat="0.69378 0.481 0.231149 0.48361" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.115881 0.0421075 0.001" pos="0.059074 -0.925566 0.809231" quat="0.711478 0.126897 0.176563 -0.668222" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.114708 0.0386506 0.001" pos="0.0552047 -0.343366 0.807885" quat="0.539857 0.211418 0.0624484 0.812378" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.100066 0.0368352 0.001" pos="0.0742567 -0.635246 0.90213" quat="0.539975 0.435858 0.159253 0.702206" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0672944 0.0209733 0.001" pos="-0.336039 -0.639114 0.727086" quat="0.283754 -0.147816 0.156744 -0.93438" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0525903 0.0186186 0.001" pos="0.0558821 -0.411004 0.791121" quat="0.367235 0.236014 0.182539 0.880974" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.115165 0.0459299 0.001" pos="0.112798 -0.319972 0.524587" quat="0.765066 -0.0637094 0.386833 0.510858" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.108155 0.0391254 0.001" pos="-0.360281 -0.449139 0.784578" quat="0.296906 -0.218269 -0.0463129 0.928472" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.10853 0.0461086 0.001" pos="0.312105 -0.320316 0.619213" quat="0.735087 -0.22013 -0.00339762 0.641232" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.10692 0.0397269 0.001" pos="-0.00908685 -0.513394 0.795245" quat="0.306722 -0.0874816 -0.16307 -0.933636" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0993065 0.0372194 0.001" pos="-0.0767669 -0.56316 0.872685" quat="0.859019 -0.221547 0.00972483 -0.46142" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0503001 0.0200706 0.001" pos="-0.276081 -0.60572 0.844388" quat="0.621016 0.0644746 -0.428257 -0.653283" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0962232 0.034972 0.001" pos="-0.364945 -0.627079 0.794138" quat="0.166667 0.469718 0.000151517 0.866941" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0755593 0.0276699 0.001" pos="0.0195299 -0.386385 0.775041" quat="0.352302 -0.0322094 -0.17219 0.919346" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.123626 0.047256 0.001" pos="0.236342 -0.512409 0.596716" quat="0.933365 0.218575 0.120439 -0.257972" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.098049 0.0324766 0.001" pos="0.111712 -0.764694 0.951328" quat="0.627948 0.603585 -0.169759 0.46103" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0929761 0.0330272 0.001" pos="0.0667728 -0.946093 0.753727" quat="0.785779 0.113533 0.1911 -0.577185" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0946507 0.0320745 0.001" pos="0.121208 -0.892257 0.872821" quat="0.94295 -0.0453254 -0.293846 -0.14982" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.118499 0.0358346 0.001" pos="-0.204754 -0.688511 0.946922" quat="0.535237 -0.726026 -0.0785416 -0.424546" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0694787 0.024269 0.001" pos="-0.218718 -0.462949 0.894665" quat="-0.0314279 0.195369 0.410765 0.890009" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0876122 0.0328389 0.001" pos="-0.254833 -0.739532 0.843856" quat="0.741328 -0.338229 0.291379 -0.501131" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0903992 0.0286144 0.001" pos="-0.0777252 -0.375684 0.833335" quat="0.941215 -0.202328 -0.146528 0.227393" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0936287 0.0367352 0.001" pos="0.0709085 -0.890113 0.80252" quat="0.743597 0.185034 0.124444 -0.630348" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0943033 0.0390953 0.001" pos="-0.362411 -0.602736 0.654482" quat="-0.0507142 0.26735 -0.345704 -0.89802" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.112408 0.0391583 0.001" pos="-0.403097 -0.575781 0.689878" quat="0.332591 0.113262 0.436842 0.828085" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.11717 0.0470262 0.001" pos="-0.101717 -0.460799 0.932358" quat="0.871422 -0.010733 -0.449293 -0.196581" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.109412 0.0478252 0.001" pos="0.153312 -0.329981 0.664178" quat="0.772969 -0.109954 -0.226587 0.582312" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0508063 0.0211597 0.001" pos="-0.212823 -0.56253 0.859926" quat="0.858855 0.153854 -0.279938 0.400415" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0497952 0.0223449 0.001" pos="-0.0487575 -0.365207 0.65624" quat="0.339471 0.617297 -0.16939 0.68921" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.103798 0.0332116 0.001" pos="-0.348611 -0.515504 0.645128" quat="0.319849 -0.373388 0.0067555 0.870765" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0977055 0.0421965 0.001" pos="-0.124328 -0.602223 0.913326" quat="0.88696 0.432319 -0.162145 -0.0104989" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0583729 0.0194383 0.001" pos="0.233619 -0.471238 0.763577" quat="0.599504 -0.296345 -0.365896 -0.647222" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.116221 0.0448316 0.001" pos="-0.245609 -0.263203 0.671845" quat="0.714826 -0.208978 -0.0565629 0.664946" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0761142 0.0243374 0.001" pos="-0.337305 -0.614642 0.810967" quat="0.0593542 0.0660032 -0.137262 -0.986549" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.112342 0.0491934 0.001" pos="-0.414638 -0.526615 0.829764" quat="-0.00980357 -0.155214 -0.318193 0.935182" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.101687 0.0369311 0.001" pos="-0.238665 -0.469852 0.824502" quat="0.752615 -0.182495 -0.418875 -0.474142" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0760524 0.0258323 0.001" pos="-0.216175 -0.683706 0.868353" quat="0.838917 -0.08864 -0.120474 -0.523304" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0998193 0.0427731 0.001" pos="-0.0279003 -0.917304 0.823501" quat="0.236651 -0.0134392 -0.29365 -0.926059" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.10047 0.0371241 0.001" pos="-0.363579 -0.627892 0.908175" quat="0.484303 0.0284542 -0.279329 -0.828623" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.123594 0.05 0.001" pos="0.14608 -0.891418 0.882074" quat="0.942808 0.0455953 -0.30749 -0.120349" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0775727 0.029605 0.001" pos="-0.299127 -0.69681 0.624433" quat="0.404628 0.368469 0.109744 -0.829737" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.102816 0.0456542 0.001" pos="-0.0852714 -0.494302 0.849362" quat="0.872189 -0.220892 -0.365624 -0.238354" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0417235 0.015 0.001" pos="0.261564 -0.35045 0.694505" quat="0.638575 0.289834 0.183215 0.688949" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0582399 0.0197941 0.001" pos="0.170111 -0.763359 0.893796" quat="0.86992 0.470657 0.0107476 -0.146988" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0628243 0.0240569 0.001" pos="0.057583 -0.524561 0.789488" quat="0.476482 -0.124127 -0.0256078 -0.870001" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0544677 0.0242343 0.001" pos="0.237557 -0.414705 0.584152" quat="0.509951 -0.571072 0.0636124 0.640141" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.10982 0.041685 0.001" pos="-0.337928 -0.786424 0.728386" quat="0.657921 -0.0802364 -0.0343704 -0.748011" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.085352 0.0320929 0.001" pos="-0.269008 -0.508051 0.823771" quat="0.578725 0.0696067 -0.189653 0.790104" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.119012 0.0378383 0.001" pos="0.0469142 -0.454273 0.751078" quat="0.814838 -0.0326067 -0.561912 -0.138671" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.105044 0.0372907 0.001" pos="0.00726338 -0.501796 0.721686" quat="0.676666 -0.246452 -0.483998 -0.497122" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.114571 0.0351127 0.001" pos="-0.389097 -0.575054 0.793227" quat="0.118062 0.100515 0.0989844 -0.982934" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.120198 0.0476608 0.001" pos="0.197667 -0.498911 0.832063" quat="0.806832 0.509316 -0.292669 -0.0629546" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.112445 0.0353857 0.001" pos="0.103529 -0.395486 0.750942" quat="0.703855 0.173592 -0.670872 0.156155" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.110656 0.0486707 0.001" pos="-0.100695 -0.366332 0.588274" quat="0.275456 -0.206255 -0.049557 0.937618" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.079255 0.0253959 0.001" pos="0.0641615 -0.670671 0.942563" quat="0.582829 -0.022113 -0.494606 0.64435" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0992211 0.0431529 0.001" pos="-0.275989 -0.322631 0.610799" quat="0.491718 -0.405026 0.137054 0.758541" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0715489 0.0274324 0.001" pos="-0.268899 -0.479837 0.763219" quat="0.636168 -0.0090868 -0.391768 -0.664625" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.117199 0.0421854 0.001" pos="0.189432 -0.378216 0.550755" quat="0.815444 -0.459131 0.0342185 0.350826" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.103968 0.0316661 0.001" pos="-0.0399834 -0.84314 0.762449" quat="0.185345 -0.147849 0.296931 -0.924997" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0528113 0.0166496 0.001" pos="-0.337298 -0.679752 0.699902" quat="0.227677 0.227295 0.324689 -0.889425" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0522783 0.0175507 0.001" pos="-0.333043 -0.642929 0.647929" quat="0.0372611 -0.405246 -0.0756428 0.910311" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0455104 0.0170389 0.001" pos="0.31258 -0.388593 0.706687" quat="0.898335 0.198437 0.292569 0.260806" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.066842 0.0289923 0.001" pos="-0.207193 -0.553298 0.875648" quat="0.816715 0.301154 -0.203735 0.44808" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0556515 0.0245508 0.001" pos="0.150394 -0.466865 0.787588" quat="0.968931 -0.0177708 -0.199827 -0.144655" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0905778 0.0336772 0.001" pos="-0.309181 -0.621498 0.940141" quat="0.475037 -0.492466 0.161405 -0.711172" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0838066 0.0342868 0.001" pos="-0.0126538 -0.895513 0.843254" quat="0.118131 -0.217848 0.12053 -0.96128" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0922495 0.0357175 0.001" pos="-0.0528943 -0.366483 0.632833" quat="0.512538 -0.146694 -0.200874 0.821849" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.069514 0.0217875 0.001" pos="-0.360925 -0.535563 0.821079" quat="0.0723605 -0.136295 0.234941 0.959683" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0482659 0.0181832 0.001" pos="0.274459 -0.331016 0.656128" quat="0.609546 -0.0444989 -0.0620715 0.789063" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.045124 0.015641 0.001" pos="0.0176262 -0.830619 0.820252" quat="0.44538 -0.154417 0.534373 -0.701597" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.124057 0.0434387 0.001" pos="0.0118724 -0.356798 0.777894" quat="0.381043 0.223385 0.149069 0.884694" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0873047 0.0261941 0.001" pos="-0.381797 -0.650937 0.817816" quat="0.0411307 0.154268 -0.136664 -0.977667" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.059681 0.0203646 0.001" pos="0.277521 -0.324615 0.62682" quat="0.642146 0.0317546 0.336011 0.688285" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0928379 0.0332687 0.001" pos="0.202055 -0.366106 0.607469" quat="0.861208 0.488297 0.131154 0.0518235" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0864059 0.0261141 0.001" pos="0.192565 -0.403691 0.779984" quat="0.0675068 0.568878 0.16022 0.803834" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.114064 0.0494849 0.001" pos="-0.0110028 -0.474522 0.889983" quat="0.97683 -0.206393 -0.0517523 -0.0229336" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0566021 0.0187509 0.001" pos="0.0208166 -0.427803 0.761109" quat="0.154912 -0.0169654 -0.43358 0.887537" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0865056 0.0311192 0.001" pos="-0.336986 -0.65075 0.810553" quat="0.237147 0.0903358 -0.0879172 -0.963261" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0525561 0.0207552 0.001" pos="-0.160595 -0.408789 0.809004" quat="0.646913 -0.0501673 -0.246185 0.719986" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0673409 0.0223458 0.001" pos="-0.23842 -0.505626 0.891076" quat="0.651369 0.152765 -0.13954 0.730007" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0542976 0.0190201 0.001" pos="-0.202002 -0.484708 0.90195" quat="0.137074 -0.168415 -0.20987 -0.953311" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0873203 0.0357997 0.001" pos="-0.300054 -0.518161 0.859235" quat="0.46834 0.208861 0.101178 0.852524" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0771607 0.033995 0.001" pos="0.0306636 -0.854687 0.881503" quat="-0.0599553 0.514299 0.178704 0.83664" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0618285 0.0240248 0.001" pos="0.0973075 -0.861146 0.835493" quat="0.887517 -0.0351471 0.19719 -0.414964" material="leaf"/>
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
    <body name="avocado" pos="-0.0144353 -0.387827 0.577384" quat="0.993917 0.0975649 -0.0510864 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0209939 0.0209939 0.0354344" pos="0 0 -0.000349605" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0207305 0.0207305 0.0353243" pos="0 0 0.000459754" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.033784 -0.0021807 0.00221317 0.0514322" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.0021807 0.00221317 0.0514322 -0.00872281 0.00885269 0.0690803" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00872281 0.00885269 0.0690803 -0.0196263 0.0199186 0.0867285" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0297085 -0.0438262 0.595661" xyaxes="-0.999016 -0.0443551 0 0.00235088 -0.0529492 0.998594" fovy="69.4"/>
  </worldbody>
</mujoco>
