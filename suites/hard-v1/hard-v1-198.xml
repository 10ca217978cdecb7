<mujoco model="hard-v1-198">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.307804" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.307804 0.139359 -0.579942 0.530378" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.139359 -0.579942 0.530378 0.200903 -0.644888 0.690403" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.200903 -0.644888 0.690403 0.211319 -0.697778 0.824673" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.200903 -0.644888 0.690403 0.283622 -0.708845 0.777886" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.200903 -0.644888 0.690403 0.283345 -0.634484 0.804785" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.139359 -0.579942 0.530378 0.282691 -0.689376 0.616874" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.282691 -0.689376 0.616874 0.389802 -0.78204 0.648473" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.282691 -0.689376 0.616874 0.39968 -0.749233 0.616491" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.282691 -0.689376 0.616874 0.336407 -0.743229 0.720249" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.307804 0.0507854 -0.477126 0.477343" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.0069282" fromto="0.0507854 -0.477126 0.477343 0.0312849 -0.446247 0.601349" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.0312849 -0.446247 0.601349 0.0201582 -0.373611 0.655041" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.0312849 -0.446247 0.601349 0.046257 -0.393413 0.665619" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.0507854 -0.477126 0.477343 0.101183 -0.506401 0.594832" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.101183 -0.506401 0.594832 0.132697 -0.534992 0.672944" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.101183 -0.506401 0.594832 0.169662 -0.46594 0.660908" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.101183 -0.506401 0.594832 0.144465 -0.550721 0.659595" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.0507854 -0.477126 0.477343 0.0449041 -0.392939 0.58158" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.0449041 -0.392939 0.58158 0.0337676 -0.357722 0.674996" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.0449041 -0.392939 0.58158 0.0798053 -0.352886 0.655741" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.0449041 -0.392939 0.58158 0.0261922 -0.31155 0.613001" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.307804 -0.115883 -0.514041 0.510502" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="-0.115883 -0.514041 0.510502 -0.180463 -0.425412 0.619933" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.180463 -0.425412 0.619933 -0.254916 -0.382398 0.682506" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.180463 -0.425412 0.619933 -0.264768 -0.366937 0.679643" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.180463 -0.425412 0.619933 -0.180931 -0.356344 0.712283" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00848528" fromto="-0.115883 -0.514041 0.510502 -0.140713 -0.52516 0.653929" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.006" fromto="-0.140713 -0.52516 0.653929 -0.20417 -0.511376 0.714607" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.006" fromto="-0.140713 -0.52516 0.653929 -0.198291 -0.506947 0.744029" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.012" fromto="0.01 -0.5 0.307804 -0.00523214 -0.634691 0.517931" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="-0.00523214 -0.634691 0.517931 0.00896857 -0.743504 0.64469" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.00896857 -0.743504 0.64469 0.0274616 -0.861907 0.698564" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.00896857 -0.743504 0.64469 -0.0373523 -0.787452 0.74685" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.00896857 -0.743504 0.64469 0.0273795 -0.774712 0.763819" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="-0.00523214 -0.634691 0.517931 0.0346981 -0.767238 0.623465" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.0346981 -0.767238 0.623465 0.0485091 -0.890194 0.683873" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="0.0346981 -0.767238 0.623465 0.0199058 -0.822487 0.724306" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="-0.00523214 -0.634691 0.517931 -0.0793908 -0.750011 0.608658" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="-0.0793908 -0.750011 0.608658 -0.132208 -0.768355 0.70374" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="-0.0793908 -0.750011 0.608658 -0.156452 -0.779715 0.709141" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.003" fromto="0.021182 -0.380295 0.6501 -0.0126462 -0.376576 0.638058" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.085637 0.029266 0.001" pos="-0.147253 -0.87813 0.728051" quat="0.738495 -0.0182542 -0.110792 -0.664844" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0788884 0.0301505 0.001" pos="-0.116693 -0.858826 0.676147" quat="0.716531 -0.0936273 -0.00941397 -0.691179" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0591936 0.0265073 0.001" pos="-0.11909 -0.832487 0.65955" quat="0.573061 0.294002 -0.369277 -0.669925" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.11063 0.0404682 0.001" pos="0.149545 -0.338171 0.627939" quat="0.957093 0.0520458 0.135977 0.250548" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0867598 0.0334342 0.001" pos="0.0353273 -0.38649 0.740873" quat="0.155591 -0.507196 0.0663031 -0.845073" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.110271 0.0424544 0.001" pos="0.0834396 -0.242809 0.670461" quat="0.723603 -0.417919 -0.255759 0.486137" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0401731 0.0179261 0.001" pos="0.0319934 -0.311607 0.660242" quat="0.720565 0.0449605 -0.652869 0.229188" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0606101 0.0228162 0.001" pos="0.236238 -0.479886 0.630305" quat="0.894149 -0.396018 0.208968 4.07713e-05" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0561979 0.0251594 0.001" pos="0.450073 -0.756587 0.628376" quat="0.920392 0.335521 0.176528 0.0956148" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.079513 0.0344523 0.001" pos="0.057452 -0.695881 0.805641" quat="0.578905 0.570057 0.158943 0.560929" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0748867 0.0281988 0.001" pos="-0.00252717 -0.951332 0.642196" quat="0.43895 0.153072 0.229994 -0.854983" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.106316 0.0460439 0.001" pos="0.229801 -0.554786 0.707804" quat="0.856136 -0.219823 -0.149677 -0.443064" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0415318 0.0155283 0.001" pos="-0.00130492 -0.404502 0.685211" quat="-0.0792047 0.325811 0.276338 0.900673" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.106482 0.0475183 0.001" pos="0.0551093 -0.841752 0.796417" quat="0.914199 -0.158815 -0.217808 -0.302619" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0957967 0.0377092 0.001" pos="0.0376267 -0.295861 0.617301" quat="0.586646 -0.349673 -0.0989913 0.723724" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0752828 0.0321868 0.001" pos="-0.0632356 -0.865311 0.714827" quat="0.571722 -0.0716513 0.309882 -0.756289" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0484357 0.0153706 0.001" pos="0.122352 -0.467651 0.663944" quat="0.670949 0.342337 -0.113839 0.647823" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.101048 0.0438213 0.001" pos="0.385685 -0.678633 0.772469" quat="0.966303 0.0848599 0.125835 -0.207901" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0912653 0.0341222 0.001" pos="-0.213498 -0.694883 0.71066" quat="0.428188 -0.000758838 -0.16518 0.888465" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0446575 0.015 0.001" pos="0.0454274 -0.370787 0.697547" quat="-0.159533 -0.463549 0.499111 -0.714535" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0609513 0.0248282 0.001" pos="0.300747 -0.766112 0.673428" quat="0.680469 0.0803348 -0.540066 -0.48871" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0886506 0.0343824 0.001" pos="0.0193967 -0.930662 0.599473" quat="0.528304 0.314178 0.160265 -0.772335" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.116557 0.0399882 0.001" pos="0.381612 -0.554567 0.769232" quat="0.923614 0.142886 0.192568 0.299064" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0984106 0.0317484 0.001" pos="0.222644 -0.613177 0.898185" quat="0.202074 0.437668 -0.181142 0.857205" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0647925 0.0208773 0.001" pos="-0.317843 -0.411627 0.719048" quat="0.369573 -0.175597 -0.251352 -0.877156" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.109742 0.0400622 0.001" pos="0.306095 -0.778624 0.81819" quat="0.926326 0.147675 -0.0270283 -0.345518" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0814958 0.0279932 0.001" pos="-0.258385 -0.480035 0.646185" quat="0.0531537 -0.32477 -0.437146 0.83702" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0634838 0.0203832 0.001" pos="-0.0411375 -0.391051 0.601547" quat="0.16296 -0.181807 -0.380985 0.891763" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0930634 0.0413442 0.001" pos="-0.297959 -0.513469 0.660968" quat="-0.0307665 0.255154 -0.153001 -0.954223" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0827214 0.0271934 0.001" pos="0.436602 -0.817579 0.675778" quat="0.803406 -0.208464 -0.247944 -0.499606" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0499117 0.0212454 0.001" pos="-0.00781322 -0.719166 0.738407" quat="0.649505 0.333643 -0.2292 0.643656" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0815284 0.0248055 0.001" pos="-0.0353036 -0.719701 0.808741" quat="0.403991 0.133036 -0.39789 0.812881" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.111973 0.0484674 0.001" pos="-0.209691 -0.318351 0.778702" quat="0.795338 0.164878 -0.40957 0.415338" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.11398 0.0498059 0.001" pos="-0.22943 -0.878166 0.668923" quat="0.422949 -0.195478 0.647383 -0.603157" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0898002 0.0344637 0.001" pos="0.0777085 -0.525507 0.723058" quat="-0.147478 0.506556 0.275655 0.803533" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0963984 0.0304876 0.001" pos="0.0824668 -0.295702 0.610181" quat="0.856277 0.206382 0.301395 0.365181" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0636716 0.0249847 0.001" pos="0.10182 -0.878931 0.701145" quat="0.957131 0.248844 -0.0679485 -0.131757" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0487626 0.015456 0.001" pos="0.151437 -0.708541 0.843751" quat="0.0276331 -0.172244 0.341893 -0.923405" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0687719 0.0286594 0.001" pos="-0.0566407 -0.77997 0.740736" quat="0.0680793 -0.20711 0.241866 -0.945501" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.10362 0.0388947 0.001" pos="-0.0506944 -0.860107 0.769621" quat="0.419513 -0.0622183 -0.062416 -0.903461" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.117685 0.0423629 0.001" pos="0.478481 -0.718367 0.514299" quat="0.866954 -0.212928 0.387839 0.229419" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0977831 0.0368549 0.001" pos="0.396707 -0.829502 0.679742" quat="0.727556 -0.487843 0.413439 -0.248474" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.111038 0.0478053 0.001" pos="0.162836 -0.885334 0.685563" quat="0.976457 -0.134849 -0.0666552 -0.154614" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.101096 0.0424051 0.001" pos="-0.211788 -0.844122 0.670983" quat="0.379297 0.00966193 0.286391 -0.879784" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0559231 0.0240713 0.001" pos="-0.0256247 -0.717836 0.74083" quat="0.415463 0.143328 -0.367988 0.81941" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0487334 0.015081 0.001" pos="0.0098832 -0.834998 0.762102" quat="0.605424 -0.0377958 0.0159987 -0.794844" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.104453 0.0449069 0.001" pos="-0.0694028 -0.928863 0.693234" quat="0.309277 0.035639 -0.0595021 -0.948439" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0425046 0.0168549 0.001" pos="0.0836728 -0.37767 0.625492" quat="0.906337 0.222843 0.234901 0.271507" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0915733 0.0288254 0.001" pos="-0.179335 -0.603246 0.741677" quat="0.643266 -0.131739 -0.334552 -0.675965" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0713194 0.0225981 0.001" pos="0.303992 -0.714245 0.830531" quat="0.754632 -0.223899 -0.0146796 -0.616591" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.116183 0.0424412 0.001" pos="0.143492 -0.677457 0.625741" quat="0.685736 -0.161421 0.335407 -0.625469" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0790249 0.025436 0.001" pos="-0.0374581 -0.894018 0.70349" quat="0.422301 0.128901 -0.0117217 -0.897167" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0571807 0.025157 0.001" pos="0.191404 -0.523678 0.632477" quat="0.978829 0.196492 0.0554363 -0.0145243" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0557814 0.0211804 0.001" pos="-0.00327694 -0.847988 0.760423" quat="0.814452 -0.278164 0.0551673 -0.50621" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.121435 0.0410604 0.001" pos="-0.0971085 -0.789389 0.817687" quat="0.0255498 -0.207674 0.139948 -0.967798" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0771038 0.0241447 0.001" pos="0.0852787 -0.825377 0.621885" quat="0.938929 0.0207635 0.226181 -0.258503" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0869831 0.0318231 0.001" pos="-0.057858 -0.704608 0.724474" quat="0.844534 -0.0638264 -0.45495 0.275153" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0432466 0.015 0.001" pos="0.316344 -0.63388 0.754299" quat="0.950645 -0.248165 0.170821 0.0742167" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.122629 0.0456973 0.001" pos="-0.278816 -0.723044 0.681619" quat="0.228859 -0.0555308 0.206444 0.949695" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.11102 0.0389092 0.001" pos="0.352142 -0.888211 0.682896" quat="0.609924 0.175089 -0.432909 -0.640255" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0663584 0.0291737 0.001" pos="0.220258 -0.554136 0.633221" quat="0.98159 0.118278 0.141175 -0.0506084" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0510381 0.0183346 0.001" pos="0.325058 -0.808092 0.715249" quat="0.639332 -0.072975 0.145014 -0.751599" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0934377 0.0359725 0.001" pos="0.149979 -0.928364 0.681489" quat="0.975512 0.127463 -0.0121013 -0.178839" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.044529 0.0171426 0.001" pos="-0.204201 -0.366632 0.701034" quat="0.812097 -0.0485932 -0.484216 0.32198" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0667023 0.0211474 0.001" pos="0.0923109 -0.280051 0.625531" quat="0.717913 -0.286769 -0.0572841 0.63173" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0844868 0.0297131 0.001" pos="-0.180725 -0.862143 0.667248" quat="0.538535 -0.0917705 0.329521 -0.770048" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0634261 0.0228179 0.001" pos="0.442096 -0.696459 0.612745" quat="0.894757 -0.358758 -0.0750142 0.255099" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0659158 0.0283271 0.001" pos="-0.113238 -0.70992 0.756398" quat="0.670759 0.409023 -0.114328 0.608039" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.096484 0.0348453 0.001" pos="-0.0699266 -0.875567 0.694995" quat="0.290213 0.0552352 0.0403516 -0.954514" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0624307 0.027708 0.001" pos="0.118818 -0.404115 0.687539" quat="0.963523 -0.208265 -0.141557 -0.0906131" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0788508 0.0270245 0.001" pos="-0.153463 -0.682513 0.722151" quat="0.555556 0.191277 -0.0327563 0.808516" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0826538 0.0342029 0.001" pos="-0.331402 -0.40344 0.627862" quat="0.174012 0.142478 0.333397 -0.915569" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0924817 0.0370844 0.001" pos="0.26497 -0.499318 0.627938" quat="0.962826 0.17197 0.115006 -0.173682" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0458445 0.019859 0.001" pos="0.195143 -0.497863 0.611698" quat="0.943911 -0.258266 0.193643 -0.0695261" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0972565 0.0293938 0.001" pos="0.385116 -0.713537 0.730153" quat="0.974258 0.0537231 0.216383 -0.0333811" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0646765 0.0203569 0.001" pos="0.205676 -0.764259 0.78263" quat="0.594413 -0.355858 0.448493 -0.564706" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.124415 0.05 0.001" pos="0.273857 -0.846267 0.756521" quat="0.661107 0.167081 -0.0681529 -0.72827" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0636142 0.0213592 0.001" pos="0.0711749 -0.317244 0.660671" quat="0.748393 0.414024 -0.290082 0.429352" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0935201 0.035183 0.001" pos="-0.0962122 -0.861885 0.720084" quat="0.754159 -0.292331 -0.0531027 -0.585634" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0550202 0.0202804 0.001" pos="-0.151791 -0.705101 0.67711" quat="0.455283 0.054585 -0.0687963 0.886005" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0805182 0.0256271 0.001" pos="0.119599 -0.681618 0.820284" quat="-0.0540822 0.18226 0.289466 0.938118" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0538317 0.0168541 0.001" pos="0.086544 -0.890585 0.677957" quat="0.960715 -0.0787803 0.17243 -0.202701" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0807889 0.0301494 0.001" pos="0.122467 -0.368603 0.620219" quat="0.961557 0.0559922 0.126674 0.237122" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.122668 0.0413593 0.001" pos="0.455861 -0.687612 0.705459" quat="0.961784 0.216774 0.0169794 0.166407" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.080376 0.0308813 0.001" pos="-0.115417 -0.860412 0.706502" quat="0.76751 -0.0734014 -0.127301 -0.623967" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0657851 0.0224742 0.001" pos="0.0534798 -0.310066 0.61792" quat="0.831524 -0.121673 0.202748 0.50265" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0733505 0.0267984 0.001" pos="0.236857 -0.642549 0.879483" quat="-0.152034 -0.462383 0.360356 -0.795758" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0708239 0.0291577 0.001" pos="-0.0387181 -0.392601 0.704913" quat="0.189221 -0.204701 0.110873 -0.953939" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0464401 0.0159211 0.001" pos="0.063641 -0.415735 0.659597" quat="0.657751 -0.316199 -0.277741 -0.624694" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0577026 0.0186938 0.001" pos="0.320155 -0.748794 0.732439" quat="0.879942 0.119293 0.25887 -0.380076" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.11246 0.0418301 0.001" pos="-0.0482016 -0.43022 0.726541" quat="-0.0216046 -0.397164 0.157272 -0.903913" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0448032 0.0172266 0.001" pos="0.0737871 -0.801072 0.738416" quat="0.881171 0.377383 -0.0999264 -0.266711" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0472911 0.0169842 0.001" pos="0.0364079 -0.270606 0.568083" quat="0.753445 0.104625 0.524186 0.382888" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0741395 0.0307434 0.001" pos="0.0933015 -0.329212 0.627718" quat="0.625633 -0.613566 -0.139797 0.461061" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0994915 0.0426898 0.001" pos="-0.099411 -0.426961 0.734204" quat="0.919172 -0.0998687 -0.332694 -0.185645" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0532856 0.0175279 0.001" pos="-0.0148864 -0.278034 0.569964" quat="0.288237 -0.340785 0.0361216 0.894137" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0734051 0.0234194 0.001" pos="-0.114351 -0.721897 0.749311" quat="0.639443 0.43863 -0.231281 0.587559" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0945552 0.0316762 0.001" pos="0.129538 -0.42916 0.727173" quat="0.934902 0.0777375 -0.312833 -0.148492" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0668357 0.0278059 0.001" pos="-0.0346004 -0.741442 0.805168" quat="0.187348 0.294954 0.0924329 0.932394" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.107583 0.0453685 0.001" pos="-0.22014 -0.829124 0.620339" quat="0.319155 0.116573 0.299485 -0.891549" material="leaf"/>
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
    <geom name="spare_178" type="sphere" size="0.001" pos="228 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_179" type="sphere" size="0.001" pos="229 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="0.0200083 -0.359115 0.564895" quat="0.990351 0.108881 -0.0857309 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0223131 0.0223131 0.0280038" pos="0 0 -0.00159104" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0207726 0.0207726 0.0275026" pos="0 0 0.00209232" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0275949 -0.00215832 -7.31789e-05 0.044951" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00215832 -7.31789e-05 0.044951 -0.00863328 -0.000292716 0.0623071" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00863328 -0.000292716 0.0623071 -0.0194249 -0.00065861 0.0796633" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0174732 -0.0732695 0.59403" xyaxes="-0.991512 -0.130012 0 0.0130726 -0.0996957 0.994932" fovy="69.4"/>
  </worldbody>
</mujoco>
