<mujoco model="hard-v1-100">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.290084" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.290084 -0.0738633 -0.54803 0.48112" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0738633 -0.54803 0.48112 -0.182251 -0.611523 0.554732" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.182251 -0.611523 0.554732 -0.278011 -0.657784 0.580375" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.182251 -0.611523 0.554732 -0.264429 -0.617579 0.591073" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.182251 -0.611523 0.554732 -0.249645 -0.612779 0.630217" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.0738633 -0.54803 0.48112 -0.0699427 -0.565612 0.625916" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.0699427 -0.565612 0.625916 -0.107815 -0.566201 0.717931" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.0699427 -0.565612 0.625916 -0.117672 -0.590697 0.727582" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.0699427 -0.565612 0.625916 -0.105259 -0.538286 0.704965" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.0738633 -0.54803 0.48112 -0.201393 -0.565573 0.545245" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.201393 -0.565573 0.545245 -0.28044 -0.59909 0.576306" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.201393 -0.565573 0.545245 -0.285145 -0.62226 0.570574" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.290084 0.0374343 -0.554097 0.436986" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="0.0374343 -0.554097 0.436986 0.0847031 -0.521086 0.541425" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.0847031 -0.521086 0.541425 0.0930738 -0.463365 0.616896" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="0.0847031 -0.521086 0.541425 0.0998368 -0.530191 0.632155" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="0.0374343 -0.554097 0.436986 0.0930323 -0.643223 0.471941" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.0930323 -0.643223 0.471941 0.102292 -0.704855 0.504711" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.0930323 -0.643223 0.471941 0.123942 -0.685585 0.53872" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.0930323 -0.643223 0.471941 0.116378 -0.694662 0.515821" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.290084 0.0478379 -0.455935 0.458189" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.0478379 -0.455935 0.458189 0.111768 -0.352023 0.521696" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.111768 -0.352023 0.521696 0.130369 -0.27155 0.534595" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.111768 -0.352023 0.521696 0.17345 -0.307621 0.566902" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.111768 -0.352023 0.521696 0.158977 -0.282732 0.517881" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.0478379 -0.455935 0.458189 0.0827041 -0.356811 0.532708" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.0827041 -0.356811 0.532708 0.0911598 -0.306049 0.600094" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.0827041 -0.356811 0.532708 0.143304 -0.300419 0.561054" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.0478379 -0.455935 0.458189 0.0416216 -0.38602 0.545414" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.0416216 -0.38602 0.545414 0.0189018 -0.344305 0.596448" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.0416216 -0.38602 0.545414 0.0781396 -0.353554 0.60891" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.0416216 -0.38602 0.545414 0.0657714 -0.314394 0.588937" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.003" fromto="-0.105259 -0.538286 0.704965 0.00897166 -0.318784 0.682146" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0652403 0.0275068 0.001" pos="0.14319 -0.27851 0.574719" quat="0.727862 0.303187 -0.223473 0.573023" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0803806 0.0279506 0.001" pos="0.11111 -0.220373 0.593456" quat="0.595747 0.0405389 -0.253205 0.761137" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0766392 0.0337777 0.001" pos="0.121439 -0.327735 0.624787" quat="0.414589 0.536203 -0.369639 0.635586" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0960679 0.0418425 0.001" pos="0.167462 -0.507725 0.682146" quat="0.909886 -0.101023 -0.329036 -0.231597" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.113839 0.05 0.001" pos="-0.34765 -0.556689 0.515515" quat="0.379137 -0.150548 0.4443 0.797614" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.071828 0.0285564 0.001" pos="-0.0705592 -0.487623 0.701653" quat="0.684687 0.356726 0.0466897 0.633854" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.112396 0.0343855 0.001" pos="0.118975 -0.371382 0.705866" quat="0.264971 -0.734139 0.128452 -0.611825" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0740853 0.0266528 0.001" pos="0.0474644 -0.25424 0.530566" quat="0.620031 -0.18253 0.257306 0.718358" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0769742 0.0289869 0.001" pos="0.212906 -0.26772 0.52446" quat="0.973961 0.169468 0.0602088 0.138045" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.101709 0.0342204 0.001" pos="0.0606239 -0.242713 0.503276" quat="0.675028 -0.219506 0.261888 0.653887" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0400669 0.0160144 0.001" pos="-0.245143 -0.565427 0.654621" quat="0.607555 0.375553 0.0112215 0.699794" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0463523 0.0176872 0.001" pos="0.0385202 -0.293802 0.566304" quat="0.324185 0.0216595 0.0629348 0.94365" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.108325 0.0473783 0.001" pos="-0.195943 -0.644404 0.694148" quat="0.32506 0.0956123 -0.183294 -0.92282" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0658417 0.0286832 0.001" pos="-0.0297785 -0.51941 0.713951" quat="0.922109 0.130196 -0.267049 0.24789" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0619292 0.0257341 0.001" pos="-0.313981 -0.609281 0.506367" quat="-0.269578 0.308655 -0.624548 -0.66483" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.119741 0.0435261 0.001" pos="-0.36268 -0.614666 0.675911" quat="0.0839632 0.422799 0.203882 0.87899" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.105446 0.0469167 0.001" pos="-0.0465765 -0.484536 0.781868" quat="0.713181 0.49557 -0.0282243 0.494961" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.108375 0.0450305 0.001" pos="-0.309096 -0.674902 0.468554" quat="0.460181 0.347369 0.270035 -0.771135" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0615309 0.0234533 0.001" pos="0.140757 -0.267396 0.452509" quat="0.640703 -0.263602 0.445937 0.566705" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.106024 0.0464252 0.001" pos="0.159287 -0.323644 0.6652" quat="0.909278 -0.244062 -0.312701 -0.125959" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0534628 0.019531 0.001" pos="-0.290224 -0.681045 0.521867" quat="0.0645578 0.539432 -0.325899 -0.773715" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.102488 0.0393657 0.001" pos="-0.0971771 -0.678623 0.724052" quat="0.587789 -0.389554 0.206688 -0.678256" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0581235 0.0176954 0.001" pos="0.131209 -0.339808 0.649432" quat="0.825436 0.307955 -0.464582 -0.0893445" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0657805 0.0285688 0.001" pos="0.122136 -0.253786 0.564444" quat="0.571544 0.2035 0.070434 0.791811" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.109388 0.0389155 0.001" pos="-0.0289044 -0.406568 0.692938" quat="0.441609 -0.335881 -0.283331 -0.782233" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0747384 0.0251175 0.001" pos="0.199852 -0.310977 0.499024" quat="0.942157 0.0701511 0.327588 -0.0102738" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0992068 0.0413399 0.001" pos="-0.339684 -0.553237 0.592923" quat="0.277602 -0.169542 0.0106742 0.945557" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.117692 0.0434021 0.001" pos="0.167922 -0.208076 0.469" quat="0.716713 -0.281219 0.254329 0.585282" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.108449 0.0464124 0.001" pos="-0.0209424 -0.620309 0.790271" quat="0.685833 -0.625945 -0.153767 -0.337907" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0563301 0.017704 0.001" pos="0.0439288 -0.26175 0.577317" quat="0.424421 -0.00142787 0.162717 0.890723" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0853945 0.0267009 0.001" pos="0.205926 -0.260689 0.490069" quat="0.850242 -0.150745 0.306767 0.400322" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.112081 0.0430846 0.001" pos="-0.202176 -0.616502 0.728427" quat="0.303396 -0.157186 0.161234 -0.925876" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.107085 0.0357537 0.001" pos="-0.336727 -0.579655 0.47814" quat="0.257116 -0.287143 0.558832 0.734266" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0911945 0.0330868 0.001" pos="0.146167 -0.256461 0.657682" quat="0.660517 0.277842 -0.473242 0.512409" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0569328 0.0243743 0.001" pos="-0.0587309 -0.603481 0.750315" quat="0.902548 -0.0180916 -0.314203 -0.293863" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.116518 0.0439802 0.001" pos="-0.043931 -0.409816 0.691617" quat="0.398436 -0.319958 -0.2469 -0.823357" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0453606 0.0200628 0.001" pos="-0.263198 -0.60614 0.52913" quat="-0.000495146 -0.395406 -0.174817 0.901717" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0620749 0.0257837 0.001" pos="-0.27647 -0.684347 0.618182" quat="0.598141 0.08377 -0.430189 -0.67093" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.061856 0.0223592 0.001" pos="-0.313836 -0.5911 0.539991" quat="0.355899 -0.18148 0.528068 0.749363" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.121865 0.0496633 0.001" pos="0.00577993 -0.701177 0.58552" quat="0.257381 -0.253593 -0.325806 -0.873668" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.112005 0.0494245 0.001" pos="0.0201186 -0.24384 0.635867" quat="0.518314 -0.0541309 -0.28863 0.803189" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0746384 0.0259947 0.001" pos="-0.294603 -0.672845 0.643485" quat="0.512858 -0.425722 -0.198209 -0.718645" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.103717 0.0370221 0.001" pos="-0.23664 -0.519099 0.701971" quat="0.736896 -0.108423 -0.478528 0.465016" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.124803 0.03754 0.001" pos="0.245697 -0.226185 0.469893" quat="0.952813 -0.0679189 0.229559 0.186645" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.117173 0.0402411 0.001" pos="-0.0202093 -0.540916 0.686411" quat="0.101682 -0.188513 -0.288192 -0.933311" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.107023 0.0349645 0.001" pos="0.141962 -0.275793 0.673944" quat="0.52148 0.368758 -0.453388 0.621704" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.111178 0.0482077 0.001" pos="0.144462 -0.546511 0.681901" quat="0.840062 0.11038 -0.487355 -0.211181" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0796869 0.025253 0.001" pos="-0.327996 -0.576001 0.534539" quat="0.313579 -0.256895 0.226448 0.88566" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0766083 0.0251309 0.001" pos="0.202319 -0.280596 0.493851" quat="0.876756 -0.231095 0.360769 0.218494" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0543502 0.0173877 0.001" pos="-0.130094 -0.529374 0.753572" quat="0.481536 0.400214 0.163193 0.762443" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0648954 0.0288356 0.001" pos="0.0698639 -0.740727 0.446776" quat="0.555557 0.0993324 0.385444 -0.730015" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0461275 0.0190828 0.001" pos="0.112137 -0.258298 0.542398" quat="0.613026 0.125198 0.285479 0.725966" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0895032 0.034752 0.001" pos="0.26043 -0.362954 0.584044" quat="0.956346 -0.0394821 -0.0742043 -0.279888" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0470725 0.015 0.001" pos="-0.0584514 -0.526004 0.712943" quat="0.876923 0.0103892 -0.305889 0.370579" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0421363 0.0184032 0.001" pos="-0.250319 -0.562619 0.657567" quat="0.684098 0.161582 -0.187825 0.68602" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0882876 0.028412 0.001" pos="0.154028 -0.26804 0.658062" quat="0.582967 0.463353 -0.361946 0.560757" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.075875 0.0331705 0.001" pos="0.150042 -0.327793 0.5649" quat="0.907205 -0.333 0.107859 0.233359" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0966526 0.0320723 0.001" pos="0.0560877 -0.712917 0.608006" quat="0.193531 -0.438811 -0.191397 -0.856363" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0729044 0.0321347 0.001" pos="-0.280336 -0.659328 0.638644" quat="0.603883 -0.268355 -0.40606 -0.63121" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0947673 0.0302136 0.001" pos="-0.0648922 -0.604409 0.77955" quat="0.773757 -0.268657 -0.308803 -0.483491" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0773003 0.0284307 0.001" pos="-0.352714 -0.56383 0.531" quat="0.183863 -0.273277 -0.0652076 0.941946" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.108719 0.0424071 0.001" pos="-0.0491176 -0.688046 0.720889" quat="0.657697 -0.512892 0.183208 -0.520395" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0838905 0.0305661 0.001" pos="-0.295512 -0.572088 0.657247" quat="0.194736 0.521573 -0.136703 0.81936" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0724081 0.0237961 0.001" pos="-0.0409103 -0.566385 0.774179" quat="0.933832 -0.103314 -0.340266 -0.0387744" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.082441 0.028284 0.001" pos="-0.309862 -0.614587 0.490902" quat="-0.0061354 0.459398 -0.311527 -0.831785" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0913905 0.0365011 0.001" pos="-0.003943 -0.280096 0.656639" quat="0.127788 0.407228 0.189715 0.884219" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0687095 0.0292317 0.001" pos="-0.246867 -0.628911 0.488206" quat="0.49187 0.337184 0.2474 -0.763652" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.111687 0.05 0.001" pos="-0.247898 -0.701459 0.610203" quat="0.678089 -0.171827 -0.0985532 -0.707784" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0800435 0.0285712 0.001" pos="0.0537048 -0.333709 0.669603" quat="-0.21973 0.655504 0.258659 0.674632" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0491696 0.0186535 0.001" pos="0.18026 -0.315845 0.630177" quat="0.71102 -0.217963 -0.608595 -0.276687" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0457796 0.015 0.001" pos="-0.051896 -0.600922 0.703912" quat="0.808773 -0.378107 -0.147962 -0.425474" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0729164 0.0244793 0.001" pos="0.19754 -0.284766 0.494707" quat="0.917337 0.30652 0.237247 0.0908483" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.117225 0.0433296 0.001" pos="-0.0145067 -0.226581 0.601822" quat="0.315407 0.0307992 0.0716406 0.945747" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0708965 0.0316346 0.001" pos="0.125625 -0.504362 0.684997" quat="0.770421 -0.309729 -0.335752 -0.444737" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0842742 0.0260915 0.001" pos="0.0835781 -0.772385 0.470013" quat="0.537692 -0.260369 0.606097 -0.525112" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.103297 0.0390123 0.001" pos="0.212494 -0.743003 0.466636" quat="0.943534 0.126457 0.187929 -0.241735" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.103062 0.040693 0.001" pos="0.213767 -0.373232 0.644587" quat="0.849604 -0.112754 -0.399014 -0.325955" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0689841 0.0281682 0.001" pos="-0.258768 -0.649219 0.643247" quat="0.377149 -0.414969 -0.421304 -0.712785" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0852269 0.0383463 0.001" pos="0.145747 -0.534123 0.6499" quat="0.884239 -0.0457655 -0.389239 -0.254007" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.109856 0.0485488 0.001" pos="-0.0192662 -0.474331 0.65148" quat="0.0551979 0.240924 -0.0894116 0.964839" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0564157 0.0246287 0.001" pos="0.157339 -0.319066 0.616743" quat="0.820883 -0.219381 -0.504412 -0.153596" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0882757 0.0379552 0.001" pos="-0.0535453 -0.616143 0.736593" quat="0.804262 -0.092307 -0.406158 -0.423884" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0721693 0.0229372 0.001" pos="-0.299561 -0.614736 0.659901" quat="0.290954 -0.552874 -0.230314 -0.746077" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0665121 0.0251228 0.001" pos="0.201741 -0.663225 0.548286" quat="0.96004 -0.235689 -0.0907257 0.120598" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0737572 0.0252746 0.001" pos="-0.193038 -0.580293 0.701452" quat="0.0563573 0.092941 -0.276506 -0.954846" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.105864 0.0421268 0.001" pos="-0.25897 -0.710188 0.629697" quat="0.692845 -0.211699 -0.186686 -0.663549" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.10869 0.044337 0.001" pos="0.197084 -0.235216 0.442633" quat="0.871736 0.145709 0.442627 0.151415" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0474874 0.0165481 0.001" pos="-0.230174 -0.645839 0.679446" quat="0.717968 -0.373262 -0.282337 -0.515251" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.048243 0.017435 0.001" pos="0.0851749 -0.733764 0.45516" quat="0.562627 0.263295 0.209536 -0.75513" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.088874 0.0275998 0.001" pos="-0.277634 -0.705363 0.631792" quat="0.519014 -0.318445 0.0520665 -0.791522" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.116144 0.0386231 0.001" pos="0.00664417 -0.560701 0.767804" quat="0.903227 -0.257729 -0.335223 -0.0733706" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.105038 0.0419591 0.001" pos="-0.324559 -0.601379 0.65416" quat="0.302776 0.294727 -0.293035 0.857667" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0744522 0.0239797 0.001" pos="-0.326601 -0.645649 0.496479" quat="0.179657 0.466515 0.0264826 -0.865671" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.120994 0.0371118 0.001" pos="0.220703 -0.475215 0.648741" quat="0.95903 0.232724 -0.159342 0.0266828" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0990393 0.0365333 0.001" pos="-0.310028 -0.645642 0.540565" quat="0.202685 0.168693 0.247673 -0.932266" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.106081 0.0434438 0.001" pos="0.0431976 -0.221212 0.517113" quat="0.641578 0.000262756 0.448949 0.621951" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.104053 0.0352037 0.001" pos="0.0730476 -0.370649 0.694899" quat="0.772147 0.343156 -0.521125 0.120254" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0871419 0.0371473 0.001" pos="-0.111949 -0.662886 0.680188" quat="0.601245 0.0858948 -0.2486 -0.754536" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0538899 0.0182104 0.001" pos="-0.344966 -0.59696 0.547614" quat="0.215692 -0.138919 0.158523 0.953441" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0615978 0.0198755 0.001" pos="0.0648304 -0.343516 0.657744" quat="0.878536 0.167265 -0.438425 0.0893306" material="leaf"/>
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
    <geom name="spare_180" type="sphere" size="0.001" pos="230 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_181" type="sphere" size="0.001" pos="231 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_182" type="sphere" size="0.001" pos="232 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_183" type="sphere" size="0.001" pos="233 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_184" type="sphere" size="0.001" pos="234 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_185" type="sphere" size="0.001" pos="235 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_186" type="sphere" size="0.001" pos="236 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_187" type="sphere" size="0.001" pos="237 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="0.00367527 -0.359646 0.566879" quat="0.988813 -0.119846 0.0887989 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0189694 0.0189694 0.0251776" pos="0 0 -0.000201769" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0187757 0.0187757 0.025114" pos="0 0 0.00026534" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0233794 -0.00176657 0.00136173 0.0558374" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00176657 0.00136173 0.0558374 -0.00706627 0.00544694 0.0882954" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00706627 0.00544694 0.0882954 -0.0158991 0.0122556 0.120753" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.00348939 -0.0421287 0.552855" xyaxes="-0.999746 -0.0225589 0 -0.000995167 0.044103 0.999026" fovy="69.4"/>
  </worldbody>
</mujoco>
