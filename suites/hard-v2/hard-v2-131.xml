<mujoco model="hard-v2-131">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.250127" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.250127 -0.0169114 -0.584688 0.387399" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0169114 -0.584688 0.387399 -0.097961 -0.637991 0.426658" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.097961 -0.637991 0.426658 -0.157136 -0.640152 0.477862" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.097961 -0.637991 0.426658 -0.158144 -0.689845 0.425966" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.0169114 -0.584688 0.387399 -0.0110203 -0.698561 0.447372" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.0110203 -0.698561 0.447372 0.0186126 -0.766865 0.511138" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0110203 -0.698561 0.447372 -0.019794 -0.765752 0.513289" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="-0.0169114 -0.584688 0.387399 0.0132065 -0.63709 0.466063" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.0132065 -0.63709 0.466063 0.0138786 -0.697336 0.49804" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.0132065 -0.63709 0.466063 0.0526447 -0.66172 0.511372" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.012" fromto="0.01 -0.5 0.250127 0.0939262 -0.617269 0.44946" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00848528" fromto="0.0939262 -0.617269 0.44946 0.144675 -0.736052 0.544889" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.144675 -0.736052 0.544889 0.133385 -0.816613 0.62847" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.144675 -0.736052 0.544889 0.205625 -0.837826 0.568585" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.144675 -0.736052 0.544889 0.191244 -0.78471 0.639121" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00848528" fromto="0.0939262 -0.617269 0.44946 0.219725 -0.755141 0.509786" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.219725 -0.755141 0.509786 0.294657 -0.851335 0.510418" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.219725 -0.755141 0.509786 0.271863 -0.848692 0.603043" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.219725 -0.755141 0.509786 0.301861 -0.824393 0.623562" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.250127 0.0962309 -0.504619 0.451336" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.0962309 -0.504619 0.451336 0.130118 -0.447368 0.590511" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.130118 -0.447368 0.590511 0.121069 -0.367076 0.672015" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.130118 -0.447368 0.590511 0.101414 -0.406345 0.697898" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="0.0962309 -0.504619 0.451336 0.10261 -0.525413 0.596355" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.10261 -0.525413 0.596355 0.150892 -0.557029 0.671196" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.10261 -0.525413 0.596355 0.0922478 -0.574235 0.692111" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.10261 -0.525413 0.596355 0.155619 -0.52138 0.669313" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="0.0962309 -0.504619 0.451336 0.162285 -0.534719 0.588507" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.162285 -0.534719 0.588507 0.246301 -0.552029 0.667885" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.162285 -0.534719 0.588507 0.164095 -0.530172 0.688322" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.162285 -0.534719 0.588507 0.190584 -0.601115 0.681547" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.012" fromto="0.01 -0.5 0.250127 -0.052602 -0.424141 0.525346" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="-0.052602 -0.424141 0.525346 -0.0732002 -0.289253 0.669102" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="-0.0732002 -0.289253 0.669102 -0.0787605 -0.279084 0.673494" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="-0.0732002 -0.289253 0.669102 -0.0728877 -0.28201 0.685109" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="-0.0732002 -0.289253 0.669102 -0.0767365 -0.279267 0.674766" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="-0.052602 -0.424141 0.525346 -0.017221 -0.301065 0.698499" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.017221 -0.301065 0.698499 -0.00846104 -0.287327 0.711247" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="-0.017221 -0.301065 0.698499 -0.023592 -0.292858 0.724916" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.0069282" fromto="-0.052602 -0.424141 0.525346 -0.0941187 -0.417832 0.700232" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="-0.0941187 -0.417832 0.700232 -0.126182 -0.443418 0.818954" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.004" fromto="-0.0941187 -0.417832 0.700232 -0.0698211 -0.352389 0.818429" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.004" fromto="-0.0941187 -0.417832 0.700232 -0.0872341 -0.41115 0.823304" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.012" fromto="0.01 -0.5 0.250127 -0.0696478 -0.51532 0.426247" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.0069282" fromto="-0.0696478 -0.51532 0.426247 -0.147324 -0.451787 0.504581" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="-0.147324 -0.451787 0.504581 -0.185496 -0.373496 0.526224" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00489898" fromto="-0.147324 -0.451787 0.504581 -0.219466 -0.39329 0.533222" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.0069282" fromto="-0.0696478 -0.51532 0.426247 -0.138116 -0.424832 0.508957" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.00489898" fromto="-0.138116 -0.424832 0.508957 -0.178287 -0.343562 0.528069" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.00489898" fromto="-0.138116 -0.424832 0.508957 -0.162172 -0.344523 0.536228" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.0069282" fromto="-0.0696478 -0.51532 0.426247 -0.184179 -0.465363 0.491811" material="bark"/>
    <geom name="branch_51" type="capsule" size="0.00489898" fromto="-0.184179 -0.465363 0.491811 -0.293643 -0.447047 0.498693" material="bark"/>
    <geom name="branch_52" type="capsule" size="0.00489898" fromto="-0.184179 -0.465363 0.491811 -0.249612 -0.386071 0.504376" material="bark"/>
    <geom name="branch_53" type="capsule" size="0.003" fromto="-0.017221 -0.301065 0.698499 -0.00997312 -0.342364 0.669" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0724428 0.0262256 0.001" pos="0.108011 -0.593811 0.692193" quat="0.213591 -0.211874 -0.383435 -0.873193" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0982555 0.0320167 0.001" pos="-0.244152 -0.651381 0.458096" quat="0.0344375 0.166676 0.356945 0.91849" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0627996 0.0239013 0.001" pos="-0.329662 -0.436844 0.559138" quat="0.149787 0.421747 -0.131597 0.88452" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.117931 0.05 0.001" pos="-0.00815905 -0.315813 0.750369" quat="0.867266 0.255238 0.0322454 0.426221" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0658246 0.027611 0.001" pos="0.0551645 -0.52323 0.742415" quat="0.416916 0.310608 -0.123258 0.845288" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0791526 0.028413 0.001" pos="-0.103643 -0.409782 0.879909" quat="0.473549 -0.328487 -0.276986 -0.768848" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0438218 0.015 0.001" pos="-0.230101 -0.446216 0.499991" quat="0.104275 0.183676 -0.312229 -0.92623" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0467865 0.0185861 0.001" pos="0.188954 -0.838853 0.643799" quat="0.898281 0.377864 -0.188942 -0.12088" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.114778 0.0394712 0.001" pos="-0.307919 -0.337511 0.52911" quat="0.0236062 -0.00167144 -0.238657 0.970815" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0861927 0.0264052 0.001" pos="0.163152 -0.627787 0.700348" quat="0.693336 0.127212 -0.325242 -0.630333" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0605591 0.0255257 0.001" pos="-0.200133 -0.428184 0.821844" quat="0.103008 -0.00544372 -0.236714 0.966088" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.110133 0.036394 0.001" pos="0.294342 -0.643034 0.606606" quat="0.876256 0.107125 0.130069 -0.451423" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0509561 0.0189885 0.001" pos="-0.0451472 -0.459222 0.838382" quat="0.898906 -0.1076 -0.0885078 -0.4154" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0949591 0.0366623 0.001" pos="0.170871 -0.92131 0.508392" quat="0.590564 0.0317386 0.421382 -0.687506" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.049339 0.0181497 0.001" pos="-0.115338 -0.393614 0.831552" quat="0.039827 -0.443769 0.330155 -0.832154" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.115234 0.0452569 0.001" pos="0.0820771 -0.585143 0.734755" quat="-0.188686 -0.290118 0.568206 -0.746573" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0698766 0.0257825 0.001" pos="-0.229564 -0.315097 0.493843" quat="0.162401 -0.276815 -0.0721923 0.944345" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0993665 0.0404187 0.001" pos="-0.0969595 -0.261047 0.493113" quat="0.734683 -0.49532 -0.0538591 0.460432" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.122977 0.0425228 0.001" pos="0.247614 -0.335498 0.668234" quat="0.973609 0.0160387 -0.078651 0.213641" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.1078 0.0373008 0.001" pos="0.0823107 -0.637955 0.705835" quat="0.237947 -0.16756 -0.0984629 -0.951635" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.116581 0.0450896 0.001" pos="0.327892 -0.504741 0.584015" quat="0.962859 -0.0139431 0.213554 0.164627" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0918006 0.0373823 0.001" pos="0.285348 -0.888991 0.533224" quat="0.75384 0.200854 0.0533045 -0.623331" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.105085 0.0441381 0.001" pos="-0.0719816 -0.277578 0.556743" quat="0.92698 0.0202723 -0.103627 0.359942" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0624444 0.0221158 0.001" pos="0.367016 -0.78432 0.635667" quat="0.95576 0.0847564 -0.057315 0.27578" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0810403 0.0288059 0.001" pos="0.0192932 -0.358693 0.683435" quat="0.244479 -0.112692 -0.131758 0.954028" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.11468 0.0495528 0.001" pos="0.146121 -0.785374 0.496446" quat="0.931023 0.353305 0.0277587 -0.0871883" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.064877 0.0255234 0.001" pos="0.238673 -0.6229 0.62027" quat="0.930817 0.0566771 0.149741 -0.328551" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0829051 0.0306803 0.001" pos="0.270983 -0.942393 0.537497" quat="0.615397 0.0195449 -0.248469 -0.747775" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.120262 0.05 0.001" pos="0.15977 -0.935328 0.569255" quat="0.769228 -0.0763062 0.337822 -0.536974" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.103526 0.0348693 0.001" pos="0.156531 -0.409666 0.708908" quat="0.662458 0.254941 0.0188389 0.70413" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.104179 0.0420443 0.001" pos="0.0471822 -0.85446 0.439603" quat="0.777388 0.169892 0.226374 -0.561746" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.119612 0.0395797 0.001" pos="-0.263273 -0.362611 0.466363" quat="0.117565 -0.215326 -0.162892 0.955657" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0607996 0.0252397 0.001" pos="0.215602 -0.519284 0.669239" quat="0.967377 -0.0412859 -0.0144018 0.249541" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.102573 0.0398008 0.001" pos="0.142331 -0.706544 0.662054" quat="0.540531 0.0512053 0.0741159 -0.836487" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.120066 0.046445 0.001" pos="-0.108306 -0.732285 0.497126" quat="0.212418 -0.0589655 0.0811426 -0.972017" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.094394 0.0309855 0.001" pos="-0.357325 -0.530902 0.500418" quat="0.404453 0.0905653 -0.222846 -0.882358" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0878057 0.0359679 0.001" pos="0.283559 -0.741679 0.653095" quat="0.90644 -0.356853 -0.143616 0.174347" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0903676 0.0332662 0.001" pos="0.0816362 -0.322267 0.7523" quat="0.86524 -0.425252 -0.109512 -0.241926" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0571347 0.0195067 0.001" pos="0.198064 -0.813398 0.64703" quat="0.960841 -0.103604 -0.232907 -0.108651" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.065225 0.0235305 0.001" pos="0.265579 -0.80944 0.587265" quat="0.924339 -0.347321 -0.15045 -0.0482663" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0619339 0.0239306 0.001" pos="-0.0221034 -0.742632 0.450707" quat="0.497719 0.137564 0.355078 -0.779276" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0448348 0.015 0.001" pos="0.131225 -0.803696 0.574763" quat="0.257239 -0.472389 0.46698 -0.701859" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.11174 0.0467754 0.001" pos="0.235969 -0.665221 0.723956" quat="0.602971 -0.309295 0.0103143 -0.735293" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0752473 0.0239713 0.001" pos="-0.242337 -0.339562 0.510756" quat="0.0320294 -0.162821 -0.59483 0.786537" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.094274 0.0395062 0.001" pos="-0.0669585 -0.514247 0.844591" quat="0.741138 -0.214705 -0.0101067 -0.636014" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0905223 0.0379816 0.001" pos="-0.147963 -0.574276 0.559783" quat="0.682958 0.277546 -0.328395 0.590502" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0404854 0.015 0.001" pos="-0.023943 -0.787698 0.538043" quat="0.182495 -0.300841 0.116524 -0.928769" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0658011 0.0286347 0.001" pos="-0.149165 -0.308978 0.493879" quat="0.849114 0.0618134 0.268528 0.450641" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0780224 0.0290417 0.001" pos="0.169777 -0.349315 0.684636" quat="0.887124 0.190515 -0.0157131 0.420082" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.11373 0.0484715 0.001" pos="0.31301 -0.57664 0.71292" quat="0.930883 -0.330108 -0.148449 0.0494785" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0533392 0.0180865 0.001" pos="-0.253886 -0.370207 0.47905" quat="0.366698 -0.334113 0.357801 0.791126" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0715665 0.0310158 0.001" pos="0.225848 -0.623266 0.704254" quat="0.630193 -0.192694 -0.189326 -0.72793" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0764874 0.0232398 0.001" pos="-0.137191 -0.720506 0.351575" quat="0.650167 0.228821 0.420022 -0.590343" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0626485 0.0203279 0.001" pos="0.0720673 -0.797228 0.468383" quat="0.851216 0.38105 0.104142 -0.345523" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.109632 0.0448184 0.001" pos="-0.209328 -0.758719 0.514978" quat="0.502572 -0.19392 -0.431151 -0.723827" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0693469 0.0300146 0.001" pos="0.0807595 -0.302105 0.636402" quat="0.464115 -0.213656 0.0601122 0.857517" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0625779 0.0262616 0.001" pos="-0.158072 -0.502596 0.78169" quat="0.428206 0.237071 -0.354834 -0.796574" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.116842 0.0352793 0.001" pos="-0.287438 -0.334693 0.53877" quat="0.0907748 0.0279742 0.0017768 0.995477" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.120487 0.0441123 0.001" pos="-0.114754 -0.272553 0.582463" quat="0.672615 0.555567 0.0885123 0.480729" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0436438 0.0156559 0.001" pos="0.308256 -0.802713 0.570256" quat="0.978793 0.188699 -0.0357316 0.0712755" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.05445 0.0177939 0.001" pos="0.317016 -0.866753 0.573147" quat="0.84736 0.00830892 0.245571 -0.470751" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.113747 0.0481854 0.001" pos="0.348307 -0.917409 0.605583" quat="0.843784 -0.0136796 -0.432904 -0.316915" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0911768 0.0323783 0.001" pos="-0.207948 -0.378932 0.839673" quat="0.307815 0.142128 0.114207 0.933813" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0808286 0.0352374 0.001" pos="-0.327104 -0.366907 0.458185" quat="0.568617 0.045653 0.427988 0.701011" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.122243 0.0455976 0.001" pos="0.243452 -0.974538 0.492219" quat="0.569974 -0.0112523 0.132163 -0.810886" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.119613 0.0441544 0.001" pos="0.183456 -0.667678 0.686676" quat="0.70035 0.268926 -0.288889 0.594753" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.11387 0.0416738 0.001" pos="0.232119 -0.922423 0.657174" quat="0.490874 -0.124338 -0.12579 -0.853088" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0494705 0.0168996 0.001" pos="0.0704755 -0.71585 0.522748" quat="0.954011 0.169703 -0.220651 -0.111252" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0426038 0.015 0.001" pos="0.288649 -0.5422 0.633287" quat="0.956467 -0.139193 0.232354 0.108664" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0618239 0.0236534 0.001" pos="-0.0290989 -0.826991 0.507916" quat="0.396128 0.180438 -0.328822 -0.838094" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.108268 0.0437449 0.001" pos="0.142776 -0.670844 0.434932" quat="0.954524 -0.163473 0.245406 -0.044013" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0479018 0.0153204 0.001" pos="-0.0778052 -0.755582 0.515415" quat="0.124832 -0.0824772 -0.617664 -0.772079" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0591008 0.0235149 0.001" pos="-0.0707391 -0.280562 0.800236" quat="0.661343 -0.237553 -0.0687456 0.708144" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0755886 0.0313648 0.001" pos="0.269914 -0.629603 0.63758" quat="0.834348 0.115611 0.0363064 -0.537754" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.11447 0.0386297 0.001" pos="0.0469384 -0.484965 0.706311" quat="0.196457 0.0995278 -0.130135 0.966728" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0530806 0.0161699 0.001" pos="-0.0454439 -0.270383 0.76504" quat="0.330342 0.351888 -0.370865 0.793415" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.113614 0.0371056 0.001" pos="0.209632 -0.905103 0.678126" quat="0.555145 -0.455401 -0.227517 -0.657769" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0595285 0.0254119 0.001" pos="0.177841 -0.814713 0.492214" quat="0.60024 0.458274 0.214383 -0.619465" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0813594 0.0291756 0.001" pos="-0.19504 -0.718078 0.446758" quat="0.453229 0.14176 -0.0669092 -0.877503" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0850699 0.0272633 0.001" pos="0.12412 -0.419728 0.74765" quat="0.447245 -0.552368 -0.225581 -0.666314" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0945897 0.0423609 0.001" pos="0.221124 -0.477157 0.59648" quat="0.958777 -0.0682208 0.150641 0.231084" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0753796 0.0226769 0.001" pos="0.213012 -0.578947 0.613491" quat="0.877477 -0.397875 0.253515 -0.0863747" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0905583 0.0406841 0.001" pos="0.373064 -0.876322 0.56883" quat="0.902439 0.205463 0.181984 -0.332071" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.077725 0.0316215 0.001" pos="0.332222 -0.874218 0.554931" quat="0.772925 0.413279 0.0347815 -0.480186" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0745158 0.0237962 0.001" pos="0.109665 -0.320244 0.682561" quat="0.653927 -0.327634 -0.250442 0.634282" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0658952 0.0262493 0.001" pos="-0.0299471 -0.249161 0.732802" quat="0.870644 0.171202 -0.358365 0.290247" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0920443 0.028175 0.001" pos="0.246236 -0.769396 0.656934" quat="0.46917 0.536122 -0.293029 0.637641" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0535826 0.0190958 0.001" pos="-0.152826 -0.478346 0.740802" quat="0.4046 -0.0217413 0.160885 -0.899968" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.065635 0.0231576 0.001" pos="0.0177896 -0.721736 0.552423" quat="0.518579 -0.122258 -0.304729 -0.789474" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0484654 0.0179885 0.001" pos="0.328025 -0.812539 0.523748" quat="0.944213 0.310837 -0.0969889 0.0493481" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0447804 0.0173803 0.001" pos="0.115049 -0.795112 0.68115" quat="0.29349 0.510399 -0.108268 0.801021" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.120735 0.0481605 0.001" pos="-0.159956 -0.76894 0.509376" quat="0.592139 -0.199776 -0.269723 -0.732605" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0539878 0.0205564 0.001" pos="0.0567317 -0.697265 0.485788" quat="0.974707 0.0195562 -0.193809 0.109553" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0834484 0.0281145 0.001" pos="0.264833 -0.811754 0.713902" quat="0.126292 0.544051 -0.0738001 0.826203" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0504215 0.0217024 0.001" pos="0.162561 -0.388715 0.695064" quat="0.906608 0.29985 -0.114467 0.273951" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0775468 0.023719 0.001" pos="0.0173672 -0.62673 0.579921" quat="0.416234 0.472306 -0.33323 0.701879" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.124156 0.037961 0.001" pos="0.200162 -0.901466 0.481304" quat="0.62576 0.00015671 0.272357 -0.730921" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.12388 0.0422345 0.001" pos="-0.160058 -0.306966 0.504353" quat="0.791432 -0.209422 -0.181035 0.544981" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.111978 0.0497806 0.001" pos="0.404953 -0.828399 0.463797" quat="0.973904 -0.115907 0.179019 0.0776405" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0473592 0.0150034 0.001" pos="-0.126465 -0.348656 0.837315" quat="0.0974305 0.228896 -0.0907013 0.964306" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0573663 0.025024 0.001" pos="-0.118739 -0.381709 0.856015" quat="0.723705 0.166355 -0.207436 0.636826" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0766831 0.0233598 0.001" pos="-0.174438 -0.39442 0.826278" quat="-0.0294629 0.175377 0.679609 0.711693" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.078717 0.0244479 0.001" pos="0.16825 -0.331469 0.597095" quat="0.843654 0.123963 0.276254 0.443356" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.062846 0.0239153 0.001" pos="-0.194767 -0.355338 0.592449" quat="0.0178882 0.49086 0.163125 0.855644" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0581816 0.019231 0.001" pos="-0.309609 -0.41106 0.489835" quat="0.0817708 0.0818807 0.0410468 -0.992433" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.113931 0.0392012 0.001" pos="0.182432 -0.439898 0.685272" quat="0.799806 -0.302534 -0.402786 0.326415" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.10623 0.0398597 0.001" pos="-0.00223735 -0.256949 0.786486" quat="0.859474 0.200115 0.246555 0.400586" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0684629 0.0245492 0.001" pos="-0.307709 -0.385955 0.446599" quat="-0.14145 -0.341909 -0.401903 0.837594" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0421293 0.015 0.001" pos="0.132707 -0.568948 0.680969" quat="0.656406 -0.0136031 -0.418309 -0.627665" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0559446 0.0208672 0.001" pos="0.157438 -0.630646 0.611951" quat="0.556166 -0.260331 0.509639 -0.60264" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0755289 0.0248629 0.001" pos="0.321754 -0.561022 0.619761" quat="0.954956 -0.116326 0.272208 -0.0207416" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0716562 0.0247472 0.001" pos="-0.0523513 -0.805778 0.522839" quat="0.305469 -0.170856 0.0760519 -0.933656" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.068564 0.0267965 0.001" pos="0.257761 -0.839689 0.509624" quat="0.927259 0.0271835 0.356867 -0.10999" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0543211 0.0194896 0.001" pos="0.0497835 -0.702338 0.554861" quat="0.857081 0.157055 -0.490309 0.0185099" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0655142 0.0196742 0.001" pos="-0.20847 -0.398349 0.597058" quat="0.21582 0.578614 -0.0840547 0.782024" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0958161 0.0339035 0.001" pos="0.0320549 -0.804942 0.658056" quat="0.059685 0.179422 -0.298014 0.935646" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0439514 0.0191907 0.001" pos="-0.0355366 -0.727934 0.488182" quat="0.283862 -0.0174508 0.349422 -0.892761" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0976508 0.0378351 0.001" pos="-0.0215481 -0.769193 0.422365" quat="0.486993 0.32553 0.117137 -0.801964" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0957594 0.040562 0.001" pos="0.232438 -0.948801 0.576747" quat="0.564322 -0.0596825 0.291785 -0.769961" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0697907 0.0287938 0.001" pos="0.0114713 -0.563001 0.704523" quat="0.113166 0.071257 -0.646211 0.75135" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.111764 0.0352458 0.001" pos="-0.10248 -0.337809 0.883429" quat="0.624388 0.448076 0.0342805 0.638899" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0652216 0.0239041 0.001" pos="0.0468688 -0.395554 0.623936" quat="0.20846 -0.106999 -0.166959 0.957716" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.113121 0.05 0.001" pos="0.106801 -0.440846 0.756181" quat="0.504776 0.233848 -0.315454 0.768768" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.109337 0.0441467 0.001" pos="0.38119 -0.82311 0.53018" quat="0.939146 -0.256233 0.223486 -0.0490205" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0589301 0.0224689 0.001" pos="-0.0318077 -0.373374 0.758893" quat="0.928872 0.202387 -0.0198898 0.309582" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.078294 0.0321575 0.001" pos="0.0214004 -0.746173 0.594568" quat="0.786823 0.318712 -0.430456 0.306659" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0824976 0.025983 0.001" pos="0.111323 -0.51111 0.740857" quat="0.288512 0.509149 -0.0543288 0.809059" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0754054 0.0333554 0.001" pos="-0.290673 -0.426503 0.498652" quat="0.214537 0.0645764 0.544256 -0.808449" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.074839 0.0239197 0.001" pos="-0.245115 -0.331476 0.568184" quat="-0.0281447 0.193873 0.497258 0.845196" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0503654 0.0154249 0.001" pos="0.251199 -0.806584 0.639623" quat="0.258897 0.623787 -0.114516 0.728525" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.110747 0.0451132 0.001" pos="0.277762 -0.667511 0.627225" quat="0.926043 0.076733 0.145444 -0.33971" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0981166 0.03657 0.001" pos="0.04197 -0.672546 0.667567" quat="0.426377 0.30978 -0.318108 -0.788065" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.121474 0.0412725 0.001" pos="0.156788 -0.282828 0.699229" quat="0.815192 0.185135 0.0980066 0.539983" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0665077 0.0254504 0.001" pos="0.0813763 -0.328482 0.684508" quat="0.582806 -0.193445 -0.118075 0.780368" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0796714 0.0314989 0.001" pos="0.138247 -0.567179 0.746263" quat="0.220188 0.442178 -0.131016 0.859553" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0571691 0.0256583 0.001" pos="-0.119047 -0.227025 0.679909" quat="0.423617 -0.0290868 0.0112667 0.905304" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0608633 0.0204479 0.001" pos="0.206338 -0.5552 0.622148" quat="0.982159 0.0724244 0.159195 -0.0691057" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0959647 0.0412014 0.001" pos="0.0822479 -0.404235 0.769099" quat="0.157955 -0.547838 0.0696127 -0.818583" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0627591 0.020239 0.001" pos="0.204152 -0.868147 0.617155" quat="0.123916 -0.355393 0.460757 -0.803768" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.110672 0.0418087 0.001" pos="0.0640434 -0.459971 0.713768" quat="0.317556 0.0367982 -0.258554 0.911567" material="leaf"/>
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
    <body name="avocado" pos="0.00186306 -0.339927 0.567775" quat="0.999438 -0.0152733 -0.0298433 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0195376 0.0195376 0.0220447" pos="0 0 -0.00148151" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0179575 0.0179575 0.0215779" pos="0 0 0.00194829" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0215262 -0.000642107 -0.000615236 0.048227" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000642107 -0.000615236 0.048227 -0.00256843 -0.00246094 0.0749278" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00256843 -0.00246094 0.0749278 -0.00577897 -0.00553712 0.101629" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0361089 -0.0577784 0.54437" xyaxes="-0.993802 -0.111162 0 -0.0139697 0.124892 0.992072" fovy="69.4"/>
  </worldbody>
</mujoco>
