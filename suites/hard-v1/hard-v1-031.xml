<mujoco model="hard-v1-031">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.299353" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.299353 0.120846 -0.524519 0.469025" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.120846 -0.524519 0.469025 0.238999 -0.476921 0.537912" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.238999 -0.476921 0.537912 0.311793 -0.405283 0.586258" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.238999 -0.476921 0.537912 0.3226 -0.42078 0.561608" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.120846 -0.524519 0.469025 0.20306 -0.467607 0.549793" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="0.20306 -0.467607 0.549793 0.283932 -0.435343 0.565836" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.20306 -0.467607 0.549793 0.218494 -0.410378 0.608518" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.299353 -0.0227137 -0.436198 0.514048" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0227137 -0.436198 0.514048 -0.0653741 -0.326699 0.590297" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.0653741 -0.326699 0.590297 -0.063991 -0.273732 0.619225" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.0653741 -0.326699 0.590297 -0.0617224 -0.272497 0.609671" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.0069282" fromto="-0.0227137 -0.436198 0.514048 -0.0950615 -0.403358 0.643152" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="-0.0950615 -0.403358 0.643152 -0.11357 -0.333192 0.705116" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.0950615 -0.403358 0.643152 -0.107226 -0.407634 0.756846" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="-0.0227137 -0.436198 0.514048 -0.113582 -0.320193 0.605173" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.113582 -0.320193 0.605173 -0.171048 -0.296869 0.675568" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.113582 -0.320193 0.605173 -0.124734 -0.279585 0.617874" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.113582 -0.320193 0.605173 -0.124474 -0.280241 0.62335" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.012" fromto="0.01 -0.5 0.299353 -0.0786487 -0.539287 0.463664" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="-0.0786487 -0.539287 0.463664 -0.191151 -0.575862 0.535383" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.191151 -0.575862 0.535383 -0.257159 -0.56197 0.620871" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.191151 -0.575862 0.535383 -0.249892 -0.619352 0.600236" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="-0.0786487 -0.539287 0.463664 -0.184957 -0.500386 0.525214" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.184957 -0.500386 0.525214 -0.227463 -0.472813 0.587586" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="-0.184957 -0.500386 0.525214 -0.257116 -0.4481 0.529153" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.184957 -0.500386 0.525214 -0.27012 -0.457898 0.536363" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="-0.0786487 -0.539287 0.463664 -0.175996 -0.509588 0.532657" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.175996 -0.509588 0.532657 -0.242804 -0.52249 0.567184" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="-0.175996 -0.509588 0.532657 -0.254976 -0.512743 0.557134" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.175996 -0.509588 0.532657 -0.244567 -0.453797 0.547383" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.012" fromto="0.01 -0.5 0.299353 0.00166563 -0.620364 0.564291" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00848528" fromto="0.00166563 -0.620364 0.564291 0.0312816 -0.757539 0.736184" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.0312816 -0.757539 0.736184 0.0756683 -0.851952 0.816626" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.0312816 -0.757539 0.736184 0.101264 -0.848127 0.819235" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.0312816 -0.757539 0.736184 -0.0124465 -0.82746 0.859246" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00848528" fromto="0.00166563 -0.620364 0.564291 0.0352818 -0.774457 0.698268" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.006" fromto="0.0352818 -0.774457 0.698268 0.0113452 -0.885605 0.747905" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.006" fromto="0.0352818 -0.774457 0.698268 0.118009 -0.862395 0.788257" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.003" fromto="-0.0950615 -0.403358 0.643152 -0.0063609 -0.376481 0.637276" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.110513 0.0446935 0.001" pos="0.0325434 -0.222581 0.570056" quat="0.940512 -0.0433927 0.152423 0.300536" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0528013 0.0180164 0.001" pos="-0.288186 -0.433895 0.478002" quat="0.46799 -0.326693 0.412547 0.709973" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0895797 0.0399961 0.001" pos="0.332764 -0.33851 0.499132" quat="0.736777 0.116883 0.476223 0.465521" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.104775 0.0382179 0.001" pos="0.123021 -0.340726 0.614521" quat="0.321178 -0.0436687 -0.245094 0.91371" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0614187 0.0243961 0.001" pos="0.317441 -0.40234 0.509171" quat="0.843964 -0.211546 0.33345 0.36302" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0565826 0.0236251 0.001" pos="0.00134598 -0.743289 0.84672" quat="0.384411 0.533894 0.0716621 0.7497" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0919833 0.0360792 0.001" pos="0.317935 -0.389277 0.588935" quat="0.985305 0.0774613 0.057347 0.141018" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.103593 0.0313052 0.001" pos="-0.283983 -0.346804 0.575483" quat="0.630847 -0.208763 -0.45709 0.591201" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0663762 0.024602 0.001" pos="-0.186175 -0.410254 0.54203" quat="0.710448 0.278565 0.203276 0.613469" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0599118 0.0185921 0.001" pos="-0.0256702 -0.775968 0.910014" quat="0.619909 0.137455 -0.445528 0.631129" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.102953 0.0455355 0.001" pos="0.132317 -0.3505 0.568607" quat="0.400607 0.0706473 0.283162 0.868529" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0758516 0.0297578 0.001" pos="-0.0834717 -0.77916 0.872999" quat="0.263313 0.10006 -0.254009 0.925275" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0830959 0.034932 0.001" pos="0.393376 -0.443479 0.625092" quat="0.945916 -0.145176 -0.173578 -0.232459" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0940469 0.0360749 0.001" pos="-0.0958493 -0.774531 0.796571" quat="0.0532244 0.044498 0.245006 0.967036" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0789641 0.0327504 0.001" pos="0.386046 -0.401124 0.531397" quat="0.95225 0.0716812 0.29622 0.0183105" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.086557 0.0334751 0.001" pos="-0.267541 -0.468095 0.598278" quat="0.601231 0.017336 0.0203976 0.798627" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.118173 0.0479372 0.001" pos="-0.355718 -0.506284 0.452464" quat="0.214374 0.313635 0.103619 -0.919206" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.08375 0.033367 0.001" pos="-0.293816 -0.51541 0.488691" quat="0.0439868 -0.367071 0.0686351 0.926614" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0688193 0.0270891 0.001" pos="0.323976 -0.480971 0.608231" quat="0.852008 0.352241 -0.370013 -0.114451" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.109619 0.0405097 0.001" pos="-0.108573 -0.298323 0.778701" quat="0.830537 0.18296 -0.512363 0.119237" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0886979 0.0312071 0.001" pos="-0.255171 -0.428983 0.561223" quat="0.46551 0.0904204 -0.00648962 0.880388" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0745713 0.0302208 0.001" pos="-0.275269 -0.542802 0.578306" quat="0.357793 -0.0686737 -0.0890849 -0.927002" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0514326 0.0180185 0.001" pos="-0.250962 -0.414708 0.597952" quat="0.527803 0.390234 -0.189823 0.730142" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0526702 0.0179591 0.001" pos="-0.229512 -0.51317 0.623127" quat="0.414181 0.51845 -0.420365 0.618835" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0715169 0.0284253 0.001" pos="-0.294061 -0.63996 0.532348" quat="0.240816 0.264735 0.0708101 -0.931079" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.11072 0.042507 0.001" pos="0.039755 -0.926002 0.849524" quat="0.3715 -0.315835 -0.0587777 -0.87108" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0597716 0.02377 0.001" pos="0.131634 -0.867379 0.756801" quat="0.855922 -0.272482 0.401097 -0.179646" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.120087 0.0471227 0.001" pos="-0.218855 -0.750529 0.609053" quat="0.775362 0.117013 -0.133548 -0.606042" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0732068 0.023272 0.001" pos="-0.219726 -0.349891 0.627177" quat="0.247678 0.078936 0.0258543 -0.965275" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0815917 0.0360023 0.001" pos="-0.110056 -0.295113 0.740905" quat="0.805148 -0.289258 -0.501981 -0.126814" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.118739 0.039782 0.001" pos="-0.284822 -0.258072 0.616948" quat="0.177453 -0.207724 0.117363 0.954771" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0861352 0.0299769 0.001" pos="-0.312598 -0.678004 0.546793" quat="0.261634 0.348621 -0.168229 -0.884144" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0888207 0.0353336 0.001" pos="-0.0339523 -0.234741 0.533763" quat="0.770936 0.233737 0.508936 0.30333" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.049326 0.0159276 0.001" pos="0.0921094 -0.907705 0.796773" quat="0.5937 0.276343 -0.0567007 -0.753618" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.105434 0.0361367 0.001" pos="0.000962564 -0.441257 0.797609" quat="0.954907 0.193038 -0.199163 -0.10594" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0450451 0.0188221 0.001" pos="0.340834 -0.419157 0.636949" quat="0.813797 0.282068 -0.506983 0.0337622" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0575721 0.0191552 0.001" pos="-0.289632 -0.451364 0.491065" quat="0.00385336 -0.428807 -0.0416746 0.902426" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0985099 0.0416295 0.001" pos="0.0668821 -0.950567 0.761107" quat="0.678781 0.0235411 0.33768 -0.651671" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.118891 0.05 0.001" pos="-0.246857 -0.36451 0.434434" quat="0.652699 -0.227659 0.309048 0.65318" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0567462 0.0248945 0.001" pos="0.0954292 -0.929593 0.781722" quat="0.585189 -0.0811703 0.175185 -0.787576" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.113321 0.0490113 0.001" pos="0.169541 -0.751009 0.705551" quat="0.965221 -0.221412 -0.0132846 0.138377" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.122274 0.0394203 0.001" pos="-0.162234 -0.264906 0.603472" quat="0.470478 -0.263346 0.0901551 0.83736" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0484753 0.0152777 0.001" pos="0.223816 -0.369585 0.563295" quat="0.691128 -0.306048 0.0650652 0.651493" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0485161 0.0209531 0.001" pos="-0.233385 -0.450908 0.487309" quat="0.336333 -0.48076 0.102129 0.803318" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0943337 0.0318619 0.001" pos="-0.104594 -0.368672 0.80205" quat="0.716712 -0.120853 -0.633364 -0.265645" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0898892 0.0283941 0.001" pos="0.382086 -0.446791 0.636401" quat="0.904013 0.0840944 -0.41353 -0.0684225" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.111486 0.0410563 0.001" pos="-0.258048 -0.387922 0.687362" quat="0.394431 0.0225975 -0.169924 -0.902795" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.113801 0.0370139 0.001" pos="0.173701 -0.797701 0.858099" quat="0.945174 -0.172152 -0.266065 0.0788559" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0680864 0.0303475 0.001" pos="0.0433106 -0.813144 0.917283" quat="0.436155 0.798774 -0.122806 0.395788" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0500624 0.0215909 0.001" pos="-0.269341 -0.398951 0.552018" quat="0.659956 0.120834 -0.0580172 0.739251" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0790889 0.0293411 0.001" pos="0.0463633 -0.915396 0.854441" quat="0.42552 -0.172662 -0.0883333 -0.883922" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0723274 0.0220084 0.001" pos="0.287146 -0.487469 0.613391" quat="0.896756 0.156655 -0.394259 -0.125889" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.12402 0.0377513 0.001" pos="-0.165266 -0.220497 0.682297" quat="0.333201 0.132692 -0.482074 0.799359" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.11919 0.0369312 0.001" pos="0.341551 -0.367483 0.448738" quat="0.792586 -0.186401 0.398252 0.422442" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.115453 0.05 0.001" pos="-0.221685 -0.285772 0.658791" quat="0.263045 -0.0765204 0.272163 0.922431" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0520253 0.0181351 0.001" pos="-0.0923243 -0.227022 0.580394" quat="0.504973 -0.183411 0.285367 0.79368" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.106366 0.0356113 0.001" pos="-0.282176 -0.419315 0.589693" quat="0.488286 -0.0879924 -0.423487 0.757953" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0716904 0.028232 0.001" pos="-0.242098 -0.504811 0.468366" quat="0.00569687 -0.440145 -0.0578069 0.896046" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0520412 0.0174427 0.001" pos="0.0792956 -0.902029 0.821697" quat="0.419128 -0.246585 -0.154457 -0.860041" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0707358 0.0301064 0.001" pos="-0.0653258 -0.910106 0.724528" quat="0.161967 0.143346 -0.096042 -0.971594" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0694463 0.0263439 0.001" pos="-0.277936 -0.502677 0.634153" quat="0.338128 0.464381 -0.396145 0.716302" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.105096 0.0327422 0.001" pos="0.167236 -0.927664 0.706006" quat="0.62035 0.603114 -0.0118497 -0.501277" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0806115 0.0305526 0.001" pos="-0.239266 -0.57001 0.644778" quat="0.627636 -0.284825 -0.41175 -0.596162" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.124533 0.05 0.001" pos="-0.384888 -0.555478 0.565787" quat="0.112155 -0.165305 0.447614 0.871629" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0435054 0.0177297 0.001" pos="-0.281235 -0.560791 0.53913" quat="0.291789 0.415155 -0.495212 -0.705174" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.095223 0.0340107 0.001" pos="-0.29564 -0.433918 0.606075" quat="0.504482 0.0762918 -0.224134 0.830326" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.117034 0.0371596 0.001" pos="-0.355816 -0.489619 0.623596" quat="0.152801 -0.346326 -0.105239 -0.919584" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0662492 0.0205453 0.001" pos="-0.309755 -0.591557 0.55964" quat="0.121534 -0.115252 0.199277 0.965523" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0688225 0.0254915 0.001" pos="0.307774 -0.445407 0.644136" quat="0.803932 -0.129279 -0.558413 -0.158601" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0435462 0.0156331 0.001" pos="0.034813 -0.846611 0.888011" quat="0.898503 0.310323 -0.300445 -0.0782587" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.104403 0.0435252 0.001" pos="-0.120155 -0.19169 0.553105" quat="0.436792 -0.272078 0.103712 0.851134" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0570897 0.0240226 0.001" pos="-0.279468 -0.555491 0.517718" quat="0.409799 0.167821 0.459307 -0.770025" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0865829 0.0279687 0.001" pos="-0.279273 -0.435616 0.574694" quat="0.474717 -0.0256502 -0.226655 0.850067" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0508671 0.0169139 0.001" pos="-0.264072 -0.41383 0.474923" quat="0.627585 -0.178676 0.489367 0.57856" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.103934 0.0447385 0.001" pos="-0.278277 -0.477443 0.657177" quat="0.128777 0.554309 0.0717787 0.819149" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.10286 0.0354501 0.001" pos="-0.319031 -0.593854 0.519932" quat="0.0699795 0.187973 -0.137588 -0.969968" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.105596 0.0345368 0.001" pos="0.0135044 -0.890928 0.8695" quat="0.456627 -0.076473 -0.542244 -0.701153" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0777255 0.0256267 0.001" pos="-0.296849 -0.397641 0.601576" quat="0.450148 0.391451 -0.0873953 0.797806" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.108469 0.0413837 0.001" pos="0.149312 -0.915201 0.733296" quat="0.804102 0.296804 0.198127 -0.475472" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.108839 0.0429947 0.001" pos="-0.0527753 -0.929275 0.659533" quat="0.43923 0.167342 0.421586 -0.77546" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0845309 0.034779 0.001" pos="0.0755041 -0.819905 0.852537" quat="0.278382 0.605821 -0.247943 0.702857" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.100676 0.0374955 0.001" pos="0.18069 -0.88422 0.780427" quat="0.974304 -0.0683783 0.169801 -0.131237" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0484558 0.0193878 0.001" pos="-0.0587766 -0.444674 0.766066" quat="0.930891 -0.0802469 -0.137682 -0.328704" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0663108 0.0281405 0.001" pos="-0.298775 -0.49182 0.476637" quat="0.134548 0.38041 -0.013632 -0.914877" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0745085 0.0255438 0.001" pos="-0.10543 -0.214815 0.565449" quat="0.518454 -0.580718 -0.0752711 0.623142" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.069957 0.0271236 0.001" pos="0.0209486 -0.904938 0.791575" quat="0.38783 0.274674 -0.39906 -0.784151" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.110377 0.0426947 0.001" pos="0.323529 -0.305802 0.511625" quat="0.709696 -0.00611455 0.275285 0.648469" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0543071 0.0201234 0.001" pos="0.286793 -0.398867 0.611014" quat="0.866576 0.491704 0.0254095 0.081409" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0753878 0.0283535 0.001" pos="-0.274259 -0.587919 0.588653" quat="0.535264 -0.164408 -0.120139 -0.819774" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0919514 0.034731 0.001" pos="-0.311604 -0.442977 0.437265" quat="-0.0053897 -0.495214 -0.0578019 0.866829" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.105669 0.0411922 0.001" pos="0.15994 -0.81078 0.886607" quat="0.856127 0.359581 -0.251876 0.272592" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0855194 0.0311152 0.001" pos="0.323985 -0.474637 0.632702" quat="0.903763 0.036895 -0.400141 -0.147436" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0915242 0.031644 0.001" pos="-0.113853 -0.241504 0.693736" quat="0.02396 0.506277 0.295274 0.809891" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0706851 0.0308503 0.001" pos="0.385634 -0.447349 0.613209" quat="0.840226 0.402301 -0.363407 -0.010524" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0462234 0.0160607 0.001" pos="-0.277065 -0.400232 0.555719" quat="0.517374 0.419049 0.26071 0.699108" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0796796 0.0291508 0.001" pos="-0.268784 -0.548222 0.618335" quat="0.435195 -0.242238 -0.0041479 -0.867127" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.106306 0.0467081 0.001" pos="-0.270193 -0.348199 0.496661" quat="0.662118 -0.143302 0.0808579 0.731113" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.11283 0.0400687 0.001" pos="0.203433 -0.855379 0.8144" quat="0.994171 0.106627 0.00722567 -0.0142587" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0423095 0.015 0.001" pos="0.308591 -0.422525 0.615957" quat="0.835896 0.128112 -0.491086 0.209046" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0474578 0.015 0.001" pos="-0.267821 -0.47622 0.566952" quat="0.177178 -0.289173 -0.470587 -0.814577" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0798671 0.0259978 0.001" pos="-0.184165 -0.36306 0.751184" quat="0.139203 -0.302455 -0.123752 -0.934788" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0659608 0.020677 0.001" pos="-0.0920638 -0.814496 0.86615" quat="0.0870929 0.0266836 -0.190125 0.977525" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0710808 0.0296797 0.001" pos="0.231393 -0.389653 0.60146" quat="0.479828 0.30074 -0.0673511 0.821453" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.107892 0.0347202 0.001" pos="-0.308529 -0.414637 0.60822" quat="0.513265 -0.136657 -0.571501 0.625517" material="leaf"/>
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
    <body name="avocado" pos="-0.00533654 -0.332482 0.526256" quat="0.987785 0.155513 -0.00983205 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0208234 0.0208234 0.0316432" pos="0 0 -0.00149582" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0196163 0.0196163 0.0311719" pos="0 0 0.00196711" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.031139 0.000140759 -0.000862168 0.0604814" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000140759 -0.000862168 0.0604814 0.000563038 -0.00344867 0.0898239" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.000563038 -0.00344867 0.0898239 0.00126683 -0.00775951 0.119166" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0362661 -0.0588354 0.544289" xyaxes="-0.993673 -0.112313 0 0.0073388 -0.0649292 0.997863" fovy="69.4"/>
  </worldbody>
</mujoco>
