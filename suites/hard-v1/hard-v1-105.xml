<mujoco model="hard-v1-105">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.244255" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.244255 -0.0396319 -0.433712 0.506939" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0396319 -0.433712 0.506939 -0.136171 -0.357585 0.619885" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.136171 -0.357585 0.619885 -0.141109 -0.34624 0.624673" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.136171 -0.357585 0.619885 -0.137482 -0.346804 0.629487" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.136171 -0.357585 0.619885 -0.142345 -0.346468 0.62487" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.0396319 -0.433712 0.506939 -0.0781029 -0.332662 0.591105" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.012" fromto="0.01 -0.5 0.244255 -0.0590876 -0.572115 0.466179" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00848528" fromto="-0.0590876 -0.572115 0.466179 -0.113498 -0.650578 0.588393" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.113498 -0.650578 0.588393 -0.141116 -0.724351 0.653658" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.113498 -0.650578 0.588393 -0.162766 -0.647255 0.68877" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.113498 -0.650578 0.588393 -0.18991 -0.680578 0.651236" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00848528" fromto="-0.0590876 -0.572115 0.466179 -0.161801 -0.595592 0.570751" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.006" fromto="-0.161801 -0.595592 0.570751 -0.217078 -0.655557 0.647918" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="-0.161801 -0.595592 0.570751 -0.216087 -0.637947 0.656389" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.012" fromto="0.01 -0.5 0.244255 0.0557516 -0.639456 0.382019" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="0.0557516 -0.639456 0.382019 0.202154 -0.7031 0.401578" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.202154 -0.7031 0.401578 0.304732 -0.772165 0.37326" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.202154 -0.7031 0.401578 0.307828 -0.705053 0.402733" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="0.0557516 -0.639456 0.382019 0.0153226 -0.702342 0.509212" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.0153226 -0.702342 0.509212 0.0256279 -0.776169 0.578927" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.0153226 -0.702342 0.509212 0.0463976 -0.738951 0.587147" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.0153226 -0.702342 0.509212 0.0135268 -0.769174 0.591482" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="0.0557516 -0.639456 0.382019 0.191922 -0.700526 0.411775" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.191922 -0.700526 0.411775 0.292805 -0.746954 0.383191" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.191922 -0.700526 0.411775 0.288259 -0.734806 0.390402" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.191922 -0.700526 0.411775 0.244916 -0.769879 0.453428" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.012" fromto="0.01 -0.5 0.244255 0.109851 -0.51921 0.439542" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00848528" fromto="0.109851 -0.51921 0.439542 0.183894 -0.446219 0.537147" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.183894 -0.446219 0.537147 0.228109 -0.416903 0.636967" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.183894 -0.446219 0.537147 0.200793 -0.407395 0.617419" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.183894 -0.446219 0.537147 0.211289 -0.411068 0.613952" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00848528" fromto="0.109851 -0.51921 0.439542 0.229145 -0.555333 0.532264" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.229145 -0.555333 0.532264 0.280578 -0.529246 0.622071" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.229145 -0.555333 0.532264 0.289615 -0.530295 0.611896" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.229145 -0.555333 0.532264 0.335957 -0.565406 0.558751" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.003" fromto="-0.136171 -0.357585 0.619885 -0.00395816 -0.385299 0.622875" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0752712 0.0232703 0.001" pos="-0.178247 -0.670845 0.740221" quat="0.600011 0.452309 -0.480601 0.452135" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0783134 0.0246815 0.001" pos="-0.145932 -0.345188 0.528724" quat="0.174153 -0.137569 0.0536118 0.973587" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0763359 0.0282059 0.001" pos="-0.0340873 -0.763932 0.607236" quat="0.128369 -0.311621 0.272428 -0.901219" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0537573 0.0201844 0.001" pos="-0.184683 -0.603071 0.674424" quat="0.62156 0.387969 -0.424306 0.532079" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0530032 0.0214921 0.001" pos="-0.203692 -0.34594 0.601262" quat="-0.0250523 -0.162049 -0.407869 0.898196" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0684608 0.0263482 0.001" pos="-0.0556353 -0.815183 0.58339" quat="0.233956 0.175857 -0.433446 -0.852328" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0637114 0.027251 0.001" pos="0.26929 -0.452114 0.632963" quat="0.618374 0.21426 0.145224 0.742035" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.102288 0.0349602 0.001" pos="0.243173 -0.311274 0.568732" quat="0.791219 -0.185969 0.0193048 0.582251" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0896508 0.0290505 0.001" pos="0.126003 -0.794065 0.583805" quat="0.988922 -0.0760426 -0.0429228 -0.120033" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0414162 0.015 0.001" pos="-0.26061 -0.638014 0.625082" quat="0.164343 0.0464997 0.789847 -0.589043" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0636449 0.0212187 0.001" pos="0.287911 -0.678796 0.423619" quat="0.96868 0.0870589 -0.0963539 0.21165" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0529496 0.0226398 0.001" pos="0.300675 -0.588531 0.638575" quat="0.787271 -0.0881594 -0.26506 -0.549705" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0986212 0.0411312 0.001" pos="0.314927 -0.797542 0.419904" quat="0.879002 -0.02081 -0.0778431 -0.46996" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.101101 0.0322884 0.001" pos="0.37079 -0.627991 0.64414" quat="0.827274 -0.00684302 -0.452073 -0.333468" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.123414 0.0421452 0.001" pos="0.343137 -0.703236 0.279984" quat="0.818587 0.348298 0.456464 -0.015607" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0961803 0.0394007 0.001" pos="0.293321 -0.70926 0.294132" quat="0.835712 0.179786 0.518905 -0.000359326" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.116056 0.05 0.001" pos="0.201599 -0.875505 0.401019" quat="0.446753 0.415981 -0.301209 -0.732561" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.11384 0.0479548 0.001" pos="-0.274617 -0.695135 0.543207" quat="0.311551 0.26212 0.0395166 -0.912506" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0782045 0.0280113 0.001" pos="-0.0642688 -0.361599 0.670451" quat="0.622275 -0.395582 -0.508887 -0.444211" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0693956 0.0267102 0.001" pos="0.268067 -0.570439 0.682937" quat="0.357807 -0.494282 -0.0887336 -0.787264" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.115063 0.0482759 0.001" pos="0.07812 -0.701967 0.669646" quat="0.857701 0.102887 -0.429905 0.262575" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.120838 0.05 0.001" pos="-0.172073 -0.589683 0.775491" quat="0.711717 0.394298 -0.365503 0.452102" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0469669 0.0196984 0.001" pos="0.200857 -0.456737 0.650179" quat="0.653237 -0.12637 -0.447098 -0.597842" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0652247 0.0255025 0.001" pos="-0.000414582 -0.801042 0.591108" quat="0.480279 0.00373929 -0.175274 -0.859417" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.10124 0.0366069 0.001" pos="0.117801 -0.473287 0.637407" quat="0.29346 -0.316474 -0.34379 -0.833987" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0580094 0.0180084 0.001" pos="-0.223647 -0.710829 0.605291" quat="0.508415 0.372163 -0.143742 -0.763117" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0440595 0.0181582 0.001" pos="0.183877 -0.389369 0.660632" quat="0.371919 0.108076 -0.454123 0.802352" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0749219 0.03018 0.001" pos="-0.0561054 -0.815336 0.5671" quat="0.327888 0.0631957 0.048383 -0.941358" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0967234 0.0396581 0.001" pos="0.387181 -0.516554 0.562642" quat="0.899015 0.382193 0.213309 -0.0141482" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.105468 0.0344058 0.001" pos="0.194208 -0.483053 0.683114" quat="0.147515 0.398212 0.204144 0.882038" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0668502 0.0294437 0.001" pos="-0.2157 -0.712018 0.685036" quat="0.0421456 0.206424 0.16836 0.962948" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0919784 0.0412603 0.001" pos="-0.0616717 -0.811947 0.53347" quat="0.331418 0.187148 -0.199406 -0.902981" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.101189 0.0330507 0.001" pos="0.262277 -0.422498 0.62243" quat="0.646824 0.1038 -0.0443203 0.754241" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0405315 0.0170055 0.001" pos="-0.155025 -0.597256 0.64666" quat="0.834796 0.140884 -0.488996 0.210121" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.120529 0.0492498 0.001" pos="0.340093 -0.643772 0.638038" quat="0.875309 -0.0246103 -0.148544 -0.459526" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0454867 0.0169027 0.001" pos="0.299935 -0.75049 0.424441" quat="0.802938 -0.499995 -0.117949 -0.302296" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.103634 0.039703 0.001" pos="0.278437 -0.849734 0.300668" quat="0.673093 0.102061 0.391109 -0.619324" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0855501 0.0284922 0.001" pos="0.360589 -0.634038 0.499709" quat="0.807054 -0.290748 0.430225 -0.281134" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0629506 0.0248397 0.001" pos="0.249845 -0.464053 0.622406" quat="0.825272 -0.41753 -0.0860533 -0.370392" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0844993 0.0255803 0.001" pos="-0.25481 -0.62042 0.617845" quat="0.263708 -0.146381 -0.145279 0.942297" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.100596 0.0339441 0.001" pos="0.292933 -0.465648 0.639046" quat="0.790115 -0.540656 -0.0303773 -0.287205" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.112626 0.0355244 0.001" pos="0.356116 -0.45281 0.56099" quat="0.848005 0.360872 0.284562 0.263975" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.11863 0.0469852 0.001" pos="0.393427 -0.713641 0.431374" quat="0.965576 -0.189997 -0.169934 0.0518318" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0587929 0.0260604 0.001" pos="-0.188555 -0.720393 0.638951" quat="0.80829 -0.0969819 0.0912573 -0.573527" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0722395 0.0296626 0.001" pos="0.346391 -0.661712 0.337577" quat="0.818926 -0.224444 0.346814 0.398379" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0536081 0.0168179 0.001" pos="0.333782 -0.650414 0.378871" quat="0.786036 -0.363003 -0.0106317 0.500262" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0807876 0.027688 0.001" pos="-0.162154 -0.352561 0.565121" quat="0.0506983 -0.00384366 0.0676367 0.996414" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0798591 0.0316592 0.001" pos="-0.199353 -0.731217 0.682383" quat="0.507529 0.0976846 -0.251808 -0.818208" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0573266 0.0176914 0.001" pos="0.268185 -0.787406 0.341875" quat="0.599851 -0.399151 0.67402 -0.162953" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.046403 0.0162277 0.001" pos="0.302431 -0.830765 0.355064" quat="0.690018 0.0716765 0.141375 -0.706223" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0841578 0.0356277 0.001" pos="-0.229373 -0.733102 0.633739" quat="0.650836 0.0725034 0.0817024 -0.751319" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0574674 0.0225897 0.001" pos="-0.0235811 -0.307101 0.553053" quat="0.852564 0.254202 0.211301 0.404805" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0656014 0.0259032 0.001" pos="-0.212156 -0.701649 0.61045" quat="0.645096 0.0143526 0.160949 -0.74682" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.056884 0.0236706 0.001" pos="0.315052 -0.736263 0.316315" quat="0.735454 -0.349136 0.481472 0.324646" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0878542 0.0391769 0.001" pos="0.366117 -0.482116 0.589811" quat="0.955886 0.0459445 0.17518 0.231265" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.109513 0.0372563 0.001" pos="-0.0483456 -0.870218 0.544486" quat="0.448673 0.0405098 0.230378 -0.862542" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0829284 0.0289549 0.001" pos="0.321204 -0.447061 0.633248" quat="0.942565 -0.294773 0.0648892 -0.143073" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0885917 0.0378254 0.001" pos="0.0968978 -0.722829 0.613194" quat="0.947566 -0.0197122 -0.311771 0.0672965" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0580906 0.0217936 0.001" pos="-0.205783 -0.726279 0.633323" quat="0.750626 -0.117587 0.228373 -0.608752" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0942657 0.0333826 0.001" pos="-0.250829 -0.67877 0.638348" quat="0.164369 0.0407998 0.325737 -0.930169" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.040857 0.0167606 0.001" pos="0.300101 -0.715331 0.385752" quat="0.985402 0.0250721 0.0344618 0.164824" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0753575 0.032896 0.001" pos="0.302983 -0.844483 0.396964" quat="0.762966 -0.156039 -0.0015938 -0.627321" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0444838 0.0155929 0.001" pos="-0.037669 -0.325603 0.629734" quat="0.777463 0.464554 -0.285653 0.313279" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0545274 0.0194792 0.001" pos="-0.283625 -0.635431 0.64869" quat="0.126199 0.0742423 0.468549 0.871219" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.08562 0.037955 0.001" pos="0.372588 -0.520922 0.586974" quat="0.982752 0.108246 0.145413 0.0365536" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0621494 0.0255332 0.001" pos="0.121759 -0.750334 0.575182" quat="0.992987 0.0488782 0.0742508 -0.0779434" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0946264 0.0381942 0.001" pos="-0.219161 -0.285038 0.593307" quat="0.337366 -0.110361 0.155567 0.921848" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.112365 0.0340263 0.001" pos="0.107856 -0.372532 0.67547" quat="0.0963368 0.297812 0.226987 0.922228" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.111625 0.0390384 0.001" pos="-0.175617 -0.329494 0.7441" quat="0.158673 0.5792 -0.0911909 0.794377" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0491429 0.0199819 0.001" pos="-0.0478059 -0.335232 0.511418" quat="0.74851 -0.0660527 0.275588 0.599518" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.106984 0.0391016 0.001" pos="0.378056 -0.779898 0.439419" quat="0.942288 0.192452 -0.265303 -0.0683368" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.124891 0.0457443 0.001" pos="-0.0762801 -0.856713 0.539894" quat="0.418907 -0.0471847 0.389964 -0.818669" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.102382 0.0366589 0.001" pos="0.0239786 -0.714496 0.694825" quat="0.67509 0.297949 -0.41831 0.529619" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0972881 0.0302292 0.001" pos="0.277785 -0.332822 0.588872" quat="0.864702 -0.153754 0.0318963 0.477108" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.106737 0.0407687 0.001" pos="-0.073767 -0.818079 0.536794" quat="0.3268 -0.0667221 0.308078 -0.890976" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0690602 0.0260057 0.001" pos="-0.00662703 -0.308544 0.6106" quat="0.872238 0.354137 -0.0997759 0.32223" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0696888 0.0282289 0.001" pos="0.292092 -0.811292 0.305566" quat="0.681484 0.161173 0.490031 -0.519107" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0422122 0.0150417 0.001" pos="0.0544676 -0.732601 0.595627" quat="0.871778 -0.167638 -0.457322 0.0525068" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0430111 0.0163088 0.001" pos="0.305979 -0.753549 0.325138" quat="0.785603 0.259313 0.547603 -0.125359" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0482833 0.0162974 0.001" pos="-0.137584 -0.773561 0.616802" quat="0.711297 -0.0806483 0.421172 -0.556926" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.108427 0.0395741 0.001" pos="0.34897 -0.683959 0.29573" quat="0.863002 -0.0341811 0.434264 0.255877" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0806582 0.0289927 0.001" pos="-0.181619 -0.744129 0.64849" quat="0.801244 -0.203317 0.131598 -0.54713" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.112309 0.0497888 0.001" pos="0.347563 -0.64658 0.356211" quat="0.87006 0.329429 0.278485 0.238573" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0490726 0.0166003 0.001" pos="-0.124862 -0.300498 0.561664" quat="0.197808 -0.308164 -0.247296 0.89708" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0796738 0.0266385 0.001" pos="0.343693 -0.65538 0.333869" quat="0.773188 -0.353058 0.260933 0.457652" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0880323 0.0312021 0.001" pos="0.339913 -0.618704 0.403014" quat="0.877907 0.0736727 0.0365309 0.471716" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0802424 0.0345848 0.001" pos="0.304032 -0.76685 0.30211" quat="0.713543 0.271409 0.489146 -0.421817" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0506143 0.0222611 0.001" pos="0.277039 -0.566416 0.66521" quat="0.541348 -0.333336 -0.317149 -0.703738" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.108544 0.0347565 0.001" pos="0.0596162 -0.650436 0.672314" quat="0.569005 0.479302 -0.0441295 0.66675" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.113239 0.0396943 0.001" pos="0.310071 -0.458289 0.661161" quat="0.944489 0.184424 -0.213458 -0.168416" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0929768 0.0288015 0.001" pos="0.310618 -0.447495 0.620473" quat="0.968391 0.18392 -0.0917513 -0.141327" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0639651 0.0279798 0.001" pos="-0.197086 -0.703258 0.705213" quat="0.0144496 0.381306 0.317366 0.868145" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.102154 0.0331063 0.001" pos="-0.143164 -0.317166 0.497242" quat="0.310117 -0.225244 0.0922031 0.919016" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0917495 0.0344105 0.001" pos="0.346467 -0.660655 0.559077" quat="0.828386 0.0829508 -0.0994872 -0.544975" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0874731 0.0294476 0.001" pos="0.332217 -0.7744 0.449151" quat="0.90974 -0.16372 -0.225595 -0.307695" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.108518 0.0430837 0.001" pos="0.383198 -0.662608 0.381197" quat="0.921992 -0.244489 -0.0325927 0.298486" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0759993 0.0287576 0.001" pos="0.0579978 -0.827208 0.568249" quat="0.598201 0.453755 -0.280137 -0.598152" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.100235 0.0442243 0.001" pos="0.134961 -0.764368 0.522632" quat="0.973687 0.0251154 0.116541 -0.194218" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.11525 0.046873 0.001" pos="-0.084682 -0.67515 0.742565" quat="0.810716 0.0660616 -0.573313 0.0984275" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0903285 0.0375169 0.001" pos="0.304072 -0.869753 0.378639" quat="0.701578 -0.235847 0.199531 -0.642147" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.081707 0.0246217 0.001" pos="0.337485 -0.609643 0.622995" quat="0.878853 0.124744 -0.185711 -0.421388" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0482925 0.0211167 0.001" pos="0.033192 -0.786725 0.545895" quat="0.696391 0.09779 0.0121595 -0.710864" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.084162 0.0310984 0.001" pos="0.352572 -0.846933 0.417467" quat="0.813129 -0.282918 -0.100628 -0.498652" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0772668 0.0296837 0.001" pos="-0.164853 -0.726454 0.665021" quat="0.846778 0.20927 -0.249918 -0.420373" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0707782 0.0225333 0.001" pos="0.164286 -0.32993 0.612504" quat="0.526781 -0.0984931 -0.102312 0.838053" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.111129 0.0379442 0.001" pos="0.300617 -0.810057 0.274262" quat="0.514143 0.516358 0.174864 -0.662159" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.124514 0.0490524 0.001" pos="0.33407 -0.416957 0.601384" quat="0.948094 0.315164 -0.0340934 0.0250171" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0431137 0.0171766 0.001" pos="-0.0234271 -0.803115 0.574512" quat="0.282998 -0.0654023 0.197012 -0.936387" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.075195 0.0244622 0.001" pos="-0.14052 -0.6869 0.713568" quat="0.775657 0.111436 -0.62014 -0.0369354" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.109841 0.0454458 0.001" pos="-0.244242 -0.586678 0.712567" quat="0.481618 0.220981 -0.128105 0.838332" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0643339 0.0242862 0.001" pos="-0.0177362 -0.788965 0.505748" quat="0.533965 0.0994628 0.176644 -0.820844" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.108629 0.0396291 0.001" pos="0.246624 -0.503206 0.687344" quat="0.762182 -0.254051 -0.213585 -0.555804" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.12059 0.0422456 0.001" pos="-0.313889 -0.72106 0.580038" quat="0.315385 0.201797 0.202207 -0.904943" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0957039 0.0306227 0.001" pos="-0.288164 -0.7044 0.607766" quat="0.402569 -0.0196826 0.534758 -0.742687" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.111381 0.0358845 0.001" pos="0.349652 -0.47824 0.48249" quat="0.836564 -0.310982 0.128037 0.432501" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0563229 0.0212628 0.001" pos="0.160141 -0.400674 0.64208" quat="0.235334 0.279682 -0.109946 0.924288" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0858307 0.0285132 0.001" pos="0.297167 -0.827148 0.292201" quat="0.694645 -0.0551824 0.616892 -0.365879" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.109951 0.0478777 0.001" pos="-0.120542 -0.793525 0.556679" quat="0.685215 0.234091 0.135242 -0.676307" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0481389 0.0184885 0.001" pos="0.0340663 -0.809912 0.550625" quat="0.711646 -0.391317 0.456127 -0.36384" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.109811 0.037418 0.001" pos="-0.29723 -0.664755 0.589512" quat="0.0782757 -0.25287 0.047479 0.963159" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0529861 0.0197455 0.001" pos="0.273178 -0.765144 0.329266" quat="0.709567 0.186954 0.515227 -0.442836" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0600438 0.0211443 0.001" pos="-0.158734 -0.730072 0.688455" quat="0.776626 -0.126598 -0.327842 -0.522824" material="leaf"/>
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
    <body name="avocado" pos="0.0107393 -0.385914 0.537029" quat="0.999923 0.00893103 -0.00859539 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0218437 0.0218437 0.0234199" pos="0 0 -0.00792992" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0147478 0.0147478 0.0209214" pos="0 0 0.0104284" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0293498 -0.00146886 0.000238973 0.0482535" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00146886 0.000238973 0.0482535 -0.00587543 0.000955893 0.0671572" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00587543 0.000955893 0.0671572 -0.0132197 0.00215076 0.0860609" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0334769 -0.0102199 0.561115" xyaxes="-0.998174 0.060411 0 -0.00385803 -0.0637465 0.997959" fovy="69.4"/>
  </worldbody>
</mujoco>
