<mujoco model="hard-v2-291">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.285963" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.285963 -0.0784807 -0.57798 0.523889" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0784807 -0.57798 0.523889 -0.199431 -0.56917 0.667861" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.199431 -0.56917 0.667861 -0.317352 -0.561209 0.747707" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.199431 -0.56917 0.667861 -0.263408 -0.608421 0.755219" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.199431 -0.56917 0.667861 -0.238312 -0.546002 0.774161" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.0784807 -0.57798 0.523889 -0.0676232 -0.63678 0.698205" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.0676232 -0.63678 0.698205 -0.0931073 -0.713622 0.820841" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="-0.0676232 -0.63678 0.698205 -0.119047 -0.672744 0.807221" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.285963 0.0720853 -0.589351 0.421787" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.0720853 -0.589351 0.421787 0.126243 -0.680579 0.467458" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.126243 -0.680579 0.467458 0.194424 -0.71391 0.479412" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.126243 -0.680579 0.467458 0.170484 -0.723086 0.52865" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="0.0720853 -0.589351 0.421787 0.0863729 -0.597906 0.556404" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.0863729 -0.597906 0.556404 0.0775356 -0.574109 0.647601" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.0863729 -0.597906 0.556404 0.105976 -0.631985 0.645587" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="0.0720853 -0.589351 0.421787 0.176955 -0.598038 0.497129" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.176955 -0.598038 0.497129 0.247653 -0.578644 0.526926" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.176955 -0.598038 0.497129 0.273358 -0.604286 0.520993" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.012" fromto="0.01 -0.5 0.285963 0.0205923 -0.379726 0.542492" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00848528" fromto="0.0205923 -0.379726 0.542492 -0.00185091 -0.264683 0.643184" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="0.0205923 -0.379726 0.542492 -0.0352161 -0.334937 0.751602" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.0352161 -0.334937 0.751602 -0.0307991 -0.340598 0.803886" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.0352161 -0.334937 0.751602 -0.0585127 -0.327424 0.781821" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.0352161 -0.334937 0.751602 -0.0530986 -0.330211 0.786801" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.003" fromto="-0.0352161 -0.334937 0.751602 0.00912328 -0.373501 0.636308" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0587201 0.0257408 0.001" pos="-0.270761 -0.539795 0.765846" quat="0.535939 0.148228 -0.276789 0.7837" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0952322 0.0312033 0.001" pos="0.0734793 -0.313422 0.816014" quat="0.982483 -0.105186 -0.107997 0.109543" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0593403 0.0211944 0.001" pos="0.00766449 -0.275219 0.539215" quat="0.669129 -0.143412 0.257156 0.682327" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.11879 0.0359438 0.001" pos="-0.17003 -0.65179 0.826223" quat="0.880775 0.0584194 -0.42305 -0.204578" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0435481 0.0176576 0.001" pos="-0.265147 -0.541597 0.690678" quat="0.188768 -0.0538674 0.13529 0.971165" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0685512 0.0293437 0.001" pos="0.0675723 -0.248836 0.683227" quat="0.954269 0.0207439 -0.268968 0.128825" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.101636 0.0392694 0.001" pos="-0.0290975 -0.795862 0.778588" quat="0.750117 0.431373 -0.189809 -0.463911" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0823087 0.0253281 0.001" pos="-0.017645 -0.262885 0.8421" quat="0.842557 -0.00937368 -0.371944 0.389445" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0697321 0.0310453 0.001" pos="0.322627 -0.590479 0.453455" quat="0.887686 0.05242 0.452808 0.0650433" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.110259 0.0453224 0.001" pos="-0.11986 -0.626355 0.898266" quat="0.271437 0.552753 0.176804 0.767806" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0674509 0.0217434 0.001" pos="-0.155733 -0.537336 0.773705" quat="0.941284 0.102815 -0.283013 0.152702" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.110921 0.034364 0.001" pos="-0.148498 -0.602095 0.831729" quat="0.378827 0.282898 -0.189387 0.860576" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0634751 0.0249769 0.001" pos="-0.335173 -0.608632 0.72576" quat="1.84768e-05 0.173091 -0.0530034 -0.983479" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0411504 0.0170572 0.001" pos="-0.33177 -0.571765 0.693828" quat="0.114495 0.309108 0.101032 -0.938688" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.082699 0.037192 0.001" pos="0.276285 -0.488887 0.501062" quat="0.793959 -0.12712 0.0722296 0.590129" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0865116 0.0364821 0.001" pos="0.204206 -0.618964 0.644739" quat="0.976411 0.20555 -0.0395192 0.0530054" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0709752 0.025233 0.001" pos="-0.176373 -0.57919 0.81803" quat="0.910953 0.0629588 -0.37102 -0.168951" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0436164 0.0179503 0.001" pos="0.081166 -0.624147 0.677913" quat="0.703057 -0.191515 -0.188414 -0.658432" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0989234 0.0382631 0.001" pos="0.317826 -0.698986 0.566083" quat="0.793266 0.256699 -0.379299 -0.401207" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.120983 0.05 0.001" pos="0.0923358 -0.392678 0.80909" quat="0.952475 -0.221272 -0.0139797 -0.208888" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0834719 0.031866 0.001" pos="0.00579066 -0.253234 0.815891" quat="0.742926 0.37682 0.0667478 0.549193" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.121078 0.0381852 0.001" pos="-0.255155 -0.666657 0.831909" quat="0.628626 -0.19295 -0.134874 -0.741221" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0920205 0.0355882 0.001" pos="0.315339 -0.694956 0.559333" quat="0.813329 -0.18609 -0.0960429 -0.542809" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0987886 0.0418711 0.001" pos="-0.361465 -0.460035 0.731511" quat="0.460538 -0.262712 -0.328243 0.781757" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0991686 0.0354397 0.001" pos="0.152028 -0.658839 0.64953" quat="0.888049 0.117864 -0.325285 -0.302766" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.115477 0.0496384 0.001" pos="0.130199 -0.529435 0.722501" quat="0.738719 0.217186 -0.223614 0.597597" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0596752 0.0185265 0.001" pos="-0.304208 -0.577068 0.814498" quat="0.637415 -0.346936 -0.524307 -0.445466" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.108031 0.0422979 0.001" pos="0.00925476 -0.77715 0.845798" quat="0.953615 -0.0813605 -0.082658 -0.27779" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.12348 0.0416555 0.001" pos="-0.321256 -0.461697 0.708178" quat="0.339184 -0.161488 -0.206503 0.903456" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0777228 0.0334681 0.001" pos="-0.0155695 -0.760552 0.84041" quat="0.95816 0.00680388 -0.112 -0.263324" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0400334 0.0179298 0.001" pos="-0.259317 -0.593082 0.793421" quat="0.539123 -0.136046 -0.116926 -0.822901" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.060061 0.0255589 0.001" pos="0.0603409 -0.22305 0.648931" quat="0.942026 -0.163895 -0.0891547 0.278884" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0767012 0.0316665 0.001" pos="-0.0093803 -0.661025 0.812548" quat="0.886467 0.30843 -0.2998 0.170784" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.123808 0.05 0.001" pos="-0.405263 -0.472158 0.687631" quat="0.136675 -0.405778 -0.548636 0.718096" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0844933 0.0290771 0.001" pos="-0.0340468 -0.439123 0.817349" quat="0.693126 0.0570498 -0.155356 -0.701559" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0561277 0.0182301 0.001" pos="-0.174405 -0.684403 0.766826" quat="0.151951 0.106197 0.120044 -0.975306" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0908884 0.0398772 0.001" pos="-0.0194028 -0.531932 0.65364" quat="0.205482 -0.00621549 -0.16793 0.964126" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.119668 0.0417211 0.001" pos="-0.236027 -0.631528 0.768109" quat="0.102984 -0.0717111 -0.28034 0.951662" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0644931 0.0248173 0.001" pos="-0.259828 -0.473185 0.758876" quat="0.561156 -0.157907 -0.173082 0.793859" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0520933 0.0216593 0.001" pos="0.249876 -0.676319 0.48308" quat="0.776304 0.557317 0.147723 0.25481" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0716978 0.0223614 0.001" pos="0.0343429 -0.204593 0.597969" quat="0.819234 -0.156838 0.145274 0.532121" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0740041 0.0229188 0.001" pos="-0.0575852 -0.733753 0.780462" quat="0.742055 -0.405897 0.116326 -0.520644" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.095194 0.0355676 0.001" pos="-0.306072 -0.460366 0.759405" quat="0.437353 -0.035568 0.0803028 0.894991" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.117963 0.0421953 0.001" pos="-0.204713 -0.577312 0.825488" quat="0.380767 -0.102296 -0.510478 0.764175" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.079165 0.0323276 0.001" pos="-0.0772472 -0.75341 0.816416" quat="0.817573 -0.159492 -0.0247203 -0.552744" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0975805 0.0404914 0.001" pos="-0.144094 -0.601967 0.79032" quat="0.685794 -0.59548 -0.133079 -0.396711" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.115908 0.0418578 0.001" pos="-0.145463 -0.787964 0.727688" quat="0.504932 -0.0598759 0.399674 -0.762706" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0986044 0.0378787 0.001" pos="-0.332995 -0.521255 0.722012" quat="0.0739163 -0.14552 -0.572139 0.803752" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0547658 0.0198897 0.001" pos="-0.0333235 -0.383982 0.803396" quat="0.726525 0.0563193 -0.514789 -0.451643" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0831916 0.0281796 0.001" pos="0.000148941 -0.711682 0.829312" quat="0.911008 -0.329349 -0.177099 -0.173868" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0541177 0.0182511 0.001" pos="0.166129 -0.764476 0.47272" quat="0.716204 0.325932 -0.00691008 -0.617067" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0458632 0.0197772 0.001" pos="0.288516 -0.658866 0.523564" quat="0.808667 -0.228385 0.0994262 -0.532928" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0453847 0.0187577 0.001" pos="0.304995 -0.634657 0.479484" quat="0.842185 -0.229538 0.455648 -0.174417" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.122114 0.0423822 0.001" pos="0.149102 -0.523691 0.713634" quat="0.657212 0.480738 0.00706513 0.580443" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0575263 0.0218296 0.001" pos="0.254081 -0.672996 0.479475" quat="0.934165 0.202392 0.061368 0.287415" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.075739 0.0308911 0.001" pos="0.0222162 -0.660885 0.623601" quat="0.306642 -0.042539 -0.332674 -0.89078" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0578498 0.0242842 0.001" pos="0.295888 -0.54787 0.548322" quat="0.835924 -0.217012 -0.346467 0.366192" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0542798 0.0189868 0.001" pos="-0.0361422 -0.281609 0.700954" quat="0.0649728 -0.498291 0.133771 -0.85416" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0729796 0.0243804 0.001" pos="0.0982603 -0.546039 0.655163" quat="0.639574 0.322431 -0.145525 0.6825" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.103692 0.0443987 0.001" pos="-0.268671 -0.65609 0.778125" quat="0.536866 -0.158914 -0.085738 -0.824118" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0842455 0.0307563 0.001" pos="0.240929 -0.773955 0.480696" quat="0.82039 -0.426449 0.359683 -0.125416" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0756067 0.025119 0.001" pos="0.289532 -0.623804 0.596659" quat="0.830254 -0.0937684 -0.513222 -0.196188" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0941031 0.0326302 0.001" pos="-0.287992 -0.480105 0.794147" quat="0.650508 0.227064 -0.256991 0.677671" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0440215 0.0164432 0.001" pos="0.0205426 -0.314821 0.81136" quat="0.942964 0.222773 -0.0589361 0.240246" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0528158 0.0180084 0.001" pos="-0.363221 -0.605015 0.723708" quat="0.396013 -0.0705769 0.573941 -0.713291" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.109711 0.0388881 0.001" pos="0.00892953 -0.228933 0.83724" quat="0.808339 0.0907329 -0.136542 0.565431" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0589861 0.0235257 0.001" pos="0.179392 -0.788856 0.498998" quat="0.733498 0.199794 0.0636335 -0.64654" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.116371 0.0445479 0.001" pos="-0.309426 -0.441486 0.747668" quat="0.445169 -0.130413 -0.117673 0.878049" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.054451 0.0180845 0.001" pos="0.0337862 -0.209618 0.620353" quat="0.771844 -0.401022 -0.0424407 0.491565" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.123019 0.0443172 0.001" pos="-0.322946 -0.50074 0.811055" quat="0.514136 0.0397833 -0.382975 0.766428" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0789627 0.0302205 0.001" pos="-0.177938 -0.752244 0.808962" quat="0.21808 -0.0321973 0.419846 -0.880417" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0594579 0.02053 0.001" pos="-0.103746 -0.385759 0.789905" quat="0.423955 -0.117733 0.111285 -0.891076" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0877334 0.0310164 0.001" pos="-0.10405 -0.587334 0.851625" quat="0.718858 0.0725551 -0.393574 0.5684" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0900726 0.0301867 0.001" pos="-0.177831 -0.69554 0.73909" quat="0.127235 0.0709822 -0.323559 -0.934924" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.113168 0.05 0.001" pos="-0.243309 -0.643113 0.796825" quat="0.109812 -0.0563908 -0.135492 0.983058" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0707069 0.0218555 0.001" pos="0.116245 -0.503139 0.627217" quat="0.832997 -0.133331 -0.116621 0.524155" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.10051 0.0420724 0.001" pos="0.242749 -0.681781 0.560668" quat="0.901931 -0.101634 -0.417327 0.0450424" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0930253 0.0391513 0.001" pos="0.0435499 -0.575858 0.71099" quat="0.364564 0.288811 -0.215881 0.858532" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.111757 0.0411534 0.001" pos="-0.26499 -0.430741 0.741014" quat="0.594555 -0.0441819 -0.0205372 0.802578" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0647848 0.024377 0.001" pos="0.0667901 -0.58399 0.693327" quat="0.317545 0.400911 0.0393727 0.858421" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.102673 0.0402864 0.001" pos="0.228474 -0.734289 0.375298" quat="0.819121 0.232915 0.443275 -0.279819" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.121793 0.0386004 0.001" pos="-0.21371 -0.67216 0.799935" quat="0.676008 -0.266886 -0.122066 -0.675933" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0652778 0.0277869 0.001" pos="-0.0658983 -0.27519 0.690429" quat="0.135357 -0.287694 -0.207767 -0.925064" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0802794 0.0305093 0.001" pos="-0.0805251 -0.300114 0.660368" quat="0.0620613 -0.228913 -0.140017 -0.961323" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.053026 0.0225189 0.001" pos="0.0569654 -0.589737 0.65851" quat="0.329438 0.284761 -0.222875 0.872186" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.109198 0.0441954 0.001" pos="-0.119598 -0.242227 0.633495" quat="0.131765 0.0211207 0.174578 0.975558" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0984011 0.0313246 0.001" pos="0.204303 -0.815467 0.433266" quat="0.745807 -0.0227872 0.288048 -0.600234" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.10283 0.0363865 0.001" pos="0.247465 -0.67184 0.393587" quat="0.808386 -0.43466 0.267224 0.293554" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0899231 0.0399101 0.001" pos="-0.289714 -0.632515 0.794023" quat="0.487557 -0.0253756 -0.244139 -0.837878" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0628969 0.0233175 0.001" pos="0.174555 -0.650869 0.620109" quat="0.851537 0.493554 -0.0573317 -0.16734" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0641666 0.020217 0.001" pos="-0.129554 -0.667982 0.874283" quat="0.264896 0.446809 0.145972 0.841953" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0456403 0.0162883 0.001" pos="0.284401 -0.605647 0.465452" quat="0.864239 0.196252 0.44501 -0.128619" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.085357 0.0277993 0.001" pos="-0.212242 -0.675292 0.809824" quat="0.853603 -0.162121 -0.23607 -0.435143" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.109543 0.0491645 0.001" pos="0.0845092 -0.177191 0.623233" quat="0.917677 0.0676505 0.114877 0.374293" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0588433 0.0187727 0.001" pos="-0.283592 -0.544906 0.800083" quat="0.67292 0.293578 -0.535914 0.416877" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.12436 0.05 0.001" pos="-0.0828672 -0.182576 0.571366" quat="0.385984 -0.22988 0.0491378 0.892052" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.108613 0.0476541 0.001" pos="0.138022 -0.466668 0.656429" quat="0.782729 0.363315 0.174496 0.474224" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0756174 0.0259869 0.001" pos="-0.139017 -0.354796 0.771798" quat="0.137626 0.0835789 0.00213149 -0.986949" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0814803 0.0295716 0.001" pos="-0.075153 -0.754018 0.801395" quat="0.808992 -0.12569 -0.02346 -0.573745" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0933699 0.0389096 0.001" pos="0.183933 -0.700147 0.620617" quat="0.82001 -0.442616 0.239616 -0.272506" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.106744 0.0461643 0.001" pos="-0.115702 -0.762308 0.71022" quat="0.600906 -0.0142488 0.14379 -0.786151" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.053766 0.02215 0.001" pos="-0.0266717 -0.721483 0.792201" quat="0.928499 0.236264 -0.171621 -0.229381" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.116382 0.0487803 0.001" pos="0.297432 -0.652784 0.533393" quat="0.870983 0.365251 -0.105338 0.311262" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.104521 0.036958 0.001" pos="0.285142 -0.646671 0.451889" quat="0.833702 0.461301 0.237052 0.189601" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0978922 0.0317501 0.001" pos="-0.269605 -0.447406 0.738234" quat="0.484543 0.285305 0.472738 0.678482" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0489584 0.0167721 0.001" pos="0.0382999 -0.270905 0.568551" quat="0.847419 0.0839651 0.263717 0.453082" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.109837 0.04388 0.001" pos="0.328974 -0.712511 0.49309" quat="0.848943 -0.0452627 0.158418 -0.502147" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0417949 0.0160827 0.001" pos="-0.0823477 -0.323381 0.811974" quat="0.139105 0.190126 0.0236204 0.971568" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0611616 0.0235559 0.001" pos="-0.0311742 -0.284414 0.710648" quat="0.0516027 -0.552114 0.158255 -0.816984" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.09791 0.029895 0.001" pos="-0.363288 -0.484933 0.687851" quat="0.379076 -0.228326 -0.020713 0.896515" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0443979 0.015 0.001" pos="0.221628 -0.710932 0.506812" quat="0.982686 -0.142179 0.0998127 0.0644217" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.114576 0.0467919 0.001" pos="-0.250827 -0.417061 0.776908" quat="0.657795 0.137899 0.136458 0.727784" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0663326 0.0202935 0.001" pos="-0.0177514 -0.206337 0.592293" quat="0.409965 -0.474269 -0.206982 0.751103" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.120099 0.05 0.001" pos="-0.160327 -0.627646 0.890634" quat="0.362751 0.32601 -0.110955 0.86592" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.10102 0.0442729 0.001" pos="0.245342 -0.694991 0.443677" quat="0.963362 0.21492 0.149257 -0.0588657" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.116988 0.0438711 0.001" pos="0.301976 -0.546175 0.417079" quat="0.876427 0.155571 0.425958 0.161965" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0932394 0.0291589 0.001" pos="-0.151648 -0.640699 0.862033" quat="0.283005 0.354339 0.0357841 0.890545" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0719172 0.0256512 0.001" pos="-0.0334464 -0.304881 0.70389" quat="0.344984 -0.423337 -0.325246 -0.772002" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.042018 0.0166516 0.001" pos="-0.146115 -0.733926 0.815462" quat="0.14718 0.116195 -0.390889 -0.901134" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0817713 0.0326668 0.001" pos="0.0113983 -0.295047 0.849795" quat="0.903776 -0.128192 -0.380983 0.146996" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0983241 0.0295601 0.001" pos="0.169755 -0.662923 0.618833" quat="0.402711 0.604057 -0.065135 0.684614" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0622754 0.0193023 0.001" pos="0.0642052 -0.640047 0.685627" quat="0.486849 -0.420387 0.14398 -0.752012" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.089978 0.0305691 0.001" pos="-0.128087 -0.320658 0.830264" quat="0.0985545 0.17675 -0.0396472 0.978506" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.122677 0.0439357 0.001" pos="0.342405 -0.655364 0.468531" quat="0.931193 -0.0166947 0.22237 -0.288362" material="leaf"/>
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
    <body name="avocado" pos="0.0278749 -0.348302 0.520268" quat="0.997762 0.059613 -0.0302851 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0213113 0.0213113 0.0247948" pos="0 0 -0.00128351" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0199643 0.0199643 0.0243904" pos="0 0 0.0016879" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0240783 -0.00129038 -0.00123868 0.0557634" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00129038 -0.00123868 0.0557634 -0.00516153 -0.00495472 0.0874485" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00516153 -0.00495472 0.0874485 -0.0116134 -0.0111481 0.119134" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0660512 -0.0268271 0.540671" xyaxes="-0.986416 0.164269 0 -0.0104993 -0.0630468 0.997955" fovy="69.4"/>
  </worldbody>
</mujoco>
