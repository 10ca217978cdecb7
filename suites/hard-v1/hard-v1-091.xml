<mujoco model="hard-v1-091">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.326006" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.326006 -0.0580304 -0.444863 0.512" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0580304 -0.444863 0.512 -0.0852884 -0.336606 0.600917" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.0852884 -0.336606 0.600917 -0.0751946 -0.246785 0.639586" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.0852884 -0.336606 0.600917 -0.121053 -0.254707 0.627693" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.0580304 -0.444863 0.512 -0.0543562 -0.356236 0.6338" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.0543562 -0.356236 0.6338 -0.0402219 -0.264802 0.700576" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0543562 -0.356236 0.6338 -0.0843172 -0.271764 0.674434" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.0543562 -0.356236 0.6338 -0.0127762 -0.301307 0.694326" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.326006 -0.0649448 -0.574559 0.509716" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="-0.0649448 -0.574559 0.509716 -0.166217 -0.582089 0.592933" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.006" fromto="-0.166217 -0.582089 0.592933 -0.206982 -0.622165 0.652447" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.006" fromto="-0.166217 -0.582089 0.592933 -0.231095 -0.61602 0.640003" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="-0.0649448 -0.574559 0.509716 -0.0837112 -0.586652 0.638738" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.0837112 -0.586652 0.638738 -0.061955 -0.598834 0.725723" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.0837112 -0.586652 0.638738 -0.0933847 -0.546099 0.724151" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.0837112 -0.586652 0.638738 -0.125336 -0.61869 0.717327" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.326006 0.00128962 -0.670551 0.572988" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="0.00128962 -0.670551 0.572988 -0.00576699 -0.874708 0.688642" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.00576699 -0.874708 0.688642 0.0155525 -0.916946 0.768233" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.00576699 -0.874708 0.688642 -0.0266812 -0.947855 0.703093" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.00576699 -0.874708 0.688642 -0.0230476 -0.916855 0.767405" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="0.00128962 -0.670551 0.572988 0.0822569 -0.772916 0.763414" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.0822569 -0.772916 0.763414 0.0708195 -0.839402 0.859522" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.0822569 -0.772916 0.763414 0.164936 -0.831864 0.852795" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.0822569 -0.772916 0.763414 0.0804474 -0.833217 0.864086" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.012" fromto="0.01 -0.5 0.326006 0.110609 -0.609732 0.588964" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00848528" fromto="0.110609 -0.609732 0.588964 0.102476 -0.641455 0.806914" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.006" fromto="0.102476 -0.641455 0.806914 0.134673 -0.688715 0.933734" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.006" fromto="0.102476 -0.641455 0.806914 0.0807138 -0.727604 0.92697" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00848528" fromto="0.110609 -0.609732 0.588964 0.196028 -0.596961 0.776442" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.006" fromto="0.196028 -0.596961 0.776442 0.277466 -0.573833 0.869389" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.006" fromto="0.196028 -0.596961 0.776442 0.202252 -0.580281 0.932149" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.012" fromto="0.01 -0.5 0.326006 0.0877325 -0.423734 0.549946" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="0.0877325 -0.423734 0.549946 0.137638 -0.297784 0.641368" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.137638 -0.297784 0.641368 0.154131 -0.267204 0.688441" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.137638 -0.297784 0.641368 0.156126 -0.269833 0.694913" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="0.0877325 -0.423734 0.549946 0.0537108 -0.344491 0.67692" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="0.0537108 -0.344491 0.67692 0.0759894 -0.290923 0.759433" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="0.0537108 -0.344491 0.67692 0.0628385 -0.306691 0.786263" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="0.0537108 -0.344491 0.67692 0.0529941 -0.275535 0.732391" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.0069282" fromto="0.0877325 -0.423734 0.549946 0.192802 -0.287336 0.633503" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="0.192802 -0.287336 0.633503 0.228 -0.266785 0.640239" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="0.192802 -0.287336 0.633503 0.236885 -0.273456 0.658423" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.003" fromto="-0.0933847 -0.546099 0.724151 -0.0168848 -0.346878 0.690409" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0499167 0.0216566 0.001" pos="0.0186274 -0.791448 0.831564" quat="0.0976826 0.19797 -0.0614256 0.973392" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0470416 0.0198109 0.001" pos="-0.106855 -0.336274 0.685523" quat="-0.0652996 0.35948 0.169986 0.915213" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0482926 0.0190503 0.001" pos="-0.173167 -0.670446 0.641273" quat="0.825899 0.0320949 -0.0633307 -0.55933" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.103775 0.0393868 0.001" pos="-0.136534 -0.649683 0.746975" quat="0.406917 -0.358703 -0.018897 -0.839877" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0787321 0.0252461 0.001" pos="-0.11198 -0.183376 0.581606" quat="0.366233 -0.412405 -0.0933928 0.828899" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0400892 0.0173293 0.001" pos="0.169732 -0.218214 0.668657" quat="0.800953 0.00863597 0.230143 0.552661" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.108144 0.0356056 0.001" pos="-0.0718821 -0.168125 0.56072" quat="0.827614 0.0261018 0.330176 0.453165" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.121541 0.0485624 0.001" pos="-0.126256 -0.213958 0.752893" quat="0.617464 0.296872 -0.503365 0.526526" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0681709 0.0289571 0.001" pos="1.56597e-05 -0.286072 0.778901" quat="0.0839545 0.264943 0.116249 0.953542" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0510316 0.018537 0.001" pos="0.245932 -0.531355 0.902332" quat="0.287631 0.492365 0.229346 0.788826" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0667063 0.0214122 0.001" pos="0.128821 -0.269269 0.727188" quat="0.978806 0.0674983 -0.0659633 0.181746" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.123453 0.05 0.001" pos="0.203799 -0.352235 0.784456" quat="0.732472 -0.381484 -0.211604 -0.522664" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.12327 0.046784 0.001" pos="-0.0353648 -0.887879 0.827267" quat="0.280042 -0.0251222 0.132444 -0.950476" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.119977 0.0459935 0.001" pos="0.0828864 -0.212779 0.681686" quat="0.977498 0.0230334 0.0761903 0.195351" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0570347 0.0188567 0.001" pos="0.263223 -0.219883 0.62118" quat="0.844928 0.0370327 0.303469 0.438898" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.113382 0.0387993 0.001" pos="-0.178289 -0.172048 0.623216" quat="0.313816 -0.00278152 0.194934 0.929254" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.063278 0.0244427 0.001" pos="-0.159569 -0.268005 0.695659" quat="0.0621532 0.124363 -0.281441 0.949453" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.111799 0.0499833 0.001" pos="0.0118424 -1.03719 0.747931" quat="0.798184 0.0219729 0.0797803 -0.596703" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0719297 0.0233624 0.001" pos="0.00777961 -0.23378 0.676702" quat="0.47975 0.0920625 0.582516 0.649645" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.123876 0.05 0.001" pos="0.226092 -0.613536 0.988232" quat="0.543129 -0.203344 -0.647446 -0.494445" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.109407 0.0361964 0.001" pos="-0.0858327 -0.205725 0.727544" quat="0.749889 0.239155 -0.410249 0.460616" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.119756 0.0496407 0.001" pos="-0.197409 -0.28844 0.625275" quat="0.0964954 -0.111555 -0.0739758 0.986292" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0890444 0.0276289 0.001" pos="0.220839 -0.167076 0.628348" quat="0.687462 -0.15537 -0.0847337 0.704327" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0419582 0.0170472 0.001" pos="0.311418 -0.6148 0.857174" quat="0.924485 0.0996497 -0.00584894 -0.367917" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0474877 0.0208613 0.001" pos="0.000560851 -0.257315 0.712191" quat="0.279628 -0.0325542 0.135365 0.94996" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.123816 0.0486867 0.001" pos="0.196732 -0.294814 0.780159" quat="0.986057 0.13222 -0.0579815 0.0827469" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0920716 0.0376972 0.001" pos="-0.0711353 -0.270922 0.802905" quat="0.0832476 -0.590518 -0.0644042 -0.800132" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0503467 0.0201134 0.001" pos="-0.00130594 -0.880517 0.817175" quat="0.812399 -0.0797756 -0.497568 0.293378" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.10348 0.0402476 0.001" pos="0.170787 -0.268073 0.774559" quat="0.831099 0.520784 0.0791404 0.178311" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.109982 0.0338235 0.001" pos="-0.0253233 -0.799126 0.913438" quat="0.0912923 0.260265 0.0877504 0.957198" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.114437 0.0422297 0.001" pos="0.194264 -0.327015 0.759636" quat="0.988143 -0.0869885 -0.0950576 -0.0834916" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.110509 0.041711 0.001" pos="0.0936708 -0.940023 0.807116" quat="0.648114 -0.362054 0.479164 -0.46826" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0798556 0.031265 0.001" pos="-0.27313 -0.576334 0.604787" quat="0.115852 -0.0281335 0.204759 0.971525" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0693047 0.0221315 0.001" pos="-0.153865 -0.488433 0.713015" quat="0.36965 0.0682515 0.337976 0.862828" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.108347 0.0407448 0.001" pos="-0.120718 -0.224328 0.746332" quat="0.333748 0.456291 -0.286033 0.77369" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0595638 0.0190755 0.001" pos="-0.042304 -0.332118 0.745606" quat="0.157811 -0.610273 -0.0678162 -0.773346" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0491564 0.015 0.001" pos="-0.0438029 -0.292443 0.749777" quat="0.352262 0.366205 -0.491613 0.707193" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0878575 0.0282402 0.001" pos="0.0551558 -0.253242 0.686967" quat="0.967777 0.20288 0.030091 0.146089" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0551254 0.0222377 0.001" pos="0.0667458 -0.894564 0.836924" quat="0.602037 0.197184 -0.0218532 -0.773429" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.104973 0.0435283 0.001" pos="-0.275215 -0.544301 0.721592" quat="0.502761 0.210003 -0.395206 0.739556" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.044451 0.017115 0.001" pos="-0.114968 -0.221239 0.581659" quat="0.600942 -0.407789 0.16117 0.668282" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.104366 0.0434985 0.001" pos="0.227873 -0.622838 0.957559" quat="0.925013 -0.215662 -0.211673 0.230295" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.124184 0.0400783 0.001" pos="0.14097 -0.181277 0.681408" quat="0.884725 -0.182347 0.11744 0.412575" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.114925 0.0399133 0.001" pos="-0.208084 -0.272633 0.695343" quat="0.0195543 0.102077 0.134728 0.985417" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0844034 0.0322381 0.001" pos="0.332534 -0.496677 0.839464" quat="0.794842 -0.381075 -0.0363649 0.470836" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0984531 0.036005 0.001" pos="-0.253861 -0.631367 0.529038" quat="0.180977 0.363944 -0.0697508 -0.911003" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0974951 0.0389701 0.001" pos="-0.137387 -0.220921 0.723852" quat="0.332316 0.342587 -0.340586 0.810063" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0485967 0.0210123 0.001" pos="0.0227386 -0.710818 0.929469" quat="-0.0535156 0.139366 0.6203 0.770027" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0507079 0.019575 0.001" pos="-0.132819 -0.226001 0.572745" quat="0.521742 -0.334297 0.298177 0.726031" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0840981 0.0351098 0.001" pos="-0.0736177 -0.232463 0.677554" quat="0.512791 0.0140317 -0.0105545 0.858334" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0631437 0.021028 0.001" pos="0.123388 -0.781865 0.888057" quat="0.537989 0.417129 -0.408842 0.607799" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0993586 0.0415098 0.001" pos="0.0022142 -0.200522 0.642408" quat="0.738201 0.143527 0.408128 0.517581" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0408952 0.015 0.001" pos="0.123217 -0.808695 0.877291" quat="-0.248385 0.554762 0.375111 0.699883" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0903936 0.0393131 0.001" pos="-0.00719298 -1.01512 0.744121" quat="0.612646 0.16004 -0.0686415 -0.770934" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0468178 0.0195325 0.001" pos="-0.125832 -0.222533 0.625554" quat="0.286277 -0.139178 -0.199854 0.926679" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.106186 0.0360058 0.001" pos="0.230606 -0.75218 0.916231" quat="0.870674 -0.113452 -0.343967 0.332779" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.123882 0.05 0.001" pos="0.0346015 -0.931567 0.782359" quat="0.524552 0.238389 -0.120637 -0.80837" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0906161 0.0402572 0.001" pos="0.0785009 -0.199715 0.667868" quat="0.71527 -0.329662 0.0963606 0.608626" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.115738 0.0351221 0.001" pos="0.267116 -0.244137 0.637823" quat="0.963999 0.193355 0.125104 0.132924" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0420033 0.015 0.001" pos="-0.122311 -0.51116 0.690016" quat="0.465805 -0.0742364 0.0514635 0.880265" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0499643 0.0182909 0.001" pos="0.231918 -0.231579 0.590315" quat="0.750428 -0.221052 0.336804 0.523983" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0618601 0.022507 0.001" pos="0.231234 -0.651574 0.904218" quat="0.773559 0.322441 -0.376691 -0.394641" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0430852 0.0184965 0.001" pos="-0.0358079 -0.937548 0.744867" quat="0.317914 -0.184796 0.245879 -0.896841" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.056098 0.0225076 0.001" pos="0.221489 -0.199049 0.640635" quat="0.703135 -0.00773898 -0.0227412 0.710651" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.111039 0.041238 0.001" pos="-0.0343771 -0.872741 0.853614" quat="0.187348 -0.0898258 0.279624 -0.937359" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.115973 0.0419256 0.001" pos="0.204239 -0.843506 0.905604" quat="0.986178 0.00619581 -0.160961 -0.0388155" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.12445 0.0474689 0.001" pos="0.0370875 -0.960565 0.827358" quat="0.567701 0.149159 0.0193131 -0.809379" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.105671 0.0418389 0.001" pos="-0.228558 -0.557336 0.729259" quat="0.239271 -0.122674 -0.594965 0.757441" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0508781 0.0201723 0.001" pos="0.0914691 -0.817511 0.860282" quat="0.131192 -0.521574 0.0536428 -0.841351" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0855091 0.0280307 0.001" pos="-0.153568 -0.240574 0.61394" quat="0.197805 -0.314027 -0.0703175 0.925913" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0669158 0.0286181 0.001" pos="0.146334 -0.858504 0.878724" quat="0.978281 -0.0151129 -0.149054 -0.143248" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.118112 0.0397783 0.001" pos="0.0609415 -0.548656 0.735592" quat="0.7805 0.593674 0.0862731 0.175863" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0643686 0.0235772 0.001" pos="0.120426 -0.783852 0.904452" quat="0.66187 0.558603 -0.121939 0.484791" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.118907 0.0476686 0.001" pos="-0.0383185 -0.15302 0.613515" quat="0.868457 0.218477 0.159468 0.415475" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0803611 0.0294344 0.001" pos="0.194031 -0.894489 0.792679" quat="0.786595 0.322247 0.0920152 -0.518611" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0792166 0.0245286 0.001" pos="0.171196 -0.810855 0.81135" quat="0.943932 -0.289147 -0.0712441 -0.142517" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.118089 0.05 0.001" pos="0.0205459 -0.219692 0.705743" quat="0.920755 0.0782737 -0.157103 0.348428" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.086842 0.0298338 0.001" pos="0.108407 -0.889741 0.769344" quat="0.744976 -0.305885 0.376447 -0.457966" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0954244 0.033405 0.001" pos="-0.218814 -0.563047 0.721005" quat="0.241481 0.0792826 0.149874 0.955478" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0996893 0.0379168 0.001" pos="0.156091 -0.583603 0.957164" quat="0.724788 0.335077 -0.107399 0.592343" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0478781 0.0206116 0.001" pos="-0.251363 -0.636712 0.613989" quat="0.0525929 0.285974 -0.465763 -0.835774" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0949067 0.0399096 0.001" pos="-0.231176 -0.725481 0.633426" quat="0.698002 0.100427 -0.0611964 -0.706373" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.122761 0.05 0.001" pos="0.158775 -0.385351 0.846155" quat="0.920837 -0.0160003 -0.230608 -0.314043" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.119412 0.0468581 0.001" pos="0.289158 -0.825684 0.801829" quat="0.977975 -0.0752124 0.190919 0.0381903" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0400241 0.0162501 0.001" pos="-0.12621 -0.523698 0.679146" quat="0.404328 0.0172107 0.220686 0.887423" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0821276 0.0277942 0.001" pos="0.152462 -0.801512 0.921029" quat="0.933087 -0.00846736 -0.315713 0.172052" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0998662 0.044789 0.001" pos="-0.161927 -0.575451 0.768313" quat="0.220109 0.188538 -0.482215 0.826725" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.100926 0.0413059 0.001" pos="-0.189528 -0.564912 0.744342" quat="0.547332 0.486898 -0.272199 0.623912" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0477604 0.015433 0.001" pos="0.139124 -0.842359 0.852217" quat="0.963927 -0.188026 -0.0364315 -0.184837" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.112746 0.0466737 0.001" pos="0.0783129 -0.595911 0.912364" quat="-0.0380068 -0.149923 0.467443 -0.870388" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.111298 0.0438157 0.001" pos="-0.146125 -0.267646 0.784498" quat="0.215529 0.457008 -0.338655 0.793728" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.113298 0.0439278 0.001" pos="0.0928844 -0.635374 0.95765" quat="0.208189 -0.181903 0.0423887 -0.960089" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.088756 0.037862 0.001" pos="-0.0800428 -0.964249 0.623784" quat="0.420499 0.183933 0.551195 -0.696802" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0550322 0.0186044 0.001" pos="0.119932 -0.871771 0.876428" quat="0.367812 -0.373586 0.115538 -0.843682" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0814309 0.0256325 0.001" pos="-0.140949 -0.591306 0.702683" quat="0.713161 0.449944 -0.43402 0.317141" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0888162 0.0320506 0.001" pos="0.103259 -0.90675 0.851684" quat="0.569252 -0.0776717 -0.121604 -0.809402" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0663303 0.0209455 0.001" pos="0.12129 -0.792188 0.92121" quat="0.857293 0.127054 -0.358169 0.347307" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0543418 0.0163512 0.001" pos="0.268444 -0.26691 0.696564" quat="0.70605 -0.541406 -0.361622 -0.278571" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0517333 0.0208603 0.001" pos="0.200811 -0.230888 0.660912" quat="0.74861 0.55196 0.33238 0.156354" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0685337 0.0308202 0.001" pos="0.223949 -0.655769 0.960586" quat="0.627824 -0.485502 0.178617 -0.581568" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.112021 0.03588 0.001" pos="0.0544459 -0.583854 0.685605" quat="0.978976 0.200678 0.00348261 0.0363699" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0746819 0.0306644 0.001" pos="-0.066875 -0.966847 0.631344" quat="0.304778 0.393728 0.144318 -0.855138" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0557249 0.0209651 0.001" pos="0.204628 -0.698899 0.931585" quat="0.979496 -0.187463 0.028531 -0.0680488" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.124057 0.0486772 0.001" pos="0.0589009 -0.544179 0.700934" quat="0.838903 -0.511611 -0.125017 0.137358" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0452716 0.0203073 0.001" pos="0.107524 -0.263118 0.723211" quat="0.972155 -0.0782214 -0.031911 0.218581" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.100809 0.0327715 0.001" pos="-0.156748 -0.465722 0.677828" quat="0.442993 0.132056 0.428751 0.776203" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.100468 0.0427912 0.001" pos="-0.122902 -0.869476 0.740772" quat="0.0565467 0.126092 0.260149 0.955629" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0816211 0.0362056 0.001" pos="-0.184949 -0.515386 0.727051" quat="0.140571 0.0800611 0.405607 0.899618" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.065133 0.0238926 0.001" pos="0.0276639 -1.00357 0.722171" quat="0.802118 -0.442379 0.0694798 -0.395069" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.102975 0.0366074 0.001" pos="0.0207251 -0.234103 0.69532" quat="0.945294 0.138529 -0.25281 0.152695" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0612976 0.0230195 0.001" pos="-0.10526 -0.657705 0.741258" quat="0.475646 0.0402921 -0.379138 -0.792712" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0420769 0.015 0.001" pos="0.255353 -0.222742 0.639856" quat="0.706105 -0.403983 -0.097653 0.573304" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.11178 0.0394732 0.001" pos="0.154819 -0.388376 0.788761" quat="0.92067 -0.176782 -0.161376 -0.308339" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0627743 0.0190705 0.001" pos="-0.0288054 -0.332095 0.756528" quat="0.299661 -0.60319 -0.155046 -0.722721" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.110443 0.0457674 0.001" pos="0.24071 -0.69247 0.862983" quat="0.988135 -0.103102 0.0398502 -0.106639" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.108609 0.0484154 0.001" pos="0.090995 -0.295752 0.848263" quat="0.786718 -0.18652 -0.540734 -0.232146" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.119632 0.0361888 0.001" pos="0.209028 -0.770018 0.85983" quat="0.888659 -0.182843 0.178827 -0.380623" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0409769 0.015 0.001" pos="0.170928 -0.65086 0.868226" quat="0.983555 0.139412 -0.0426624 0.106605" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0501594 0.0179566 0.001" pos="0.335771 -0.592806 0.847335" quat="0.970841 -0.0697593 0.184138 -0.13673" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0617691 0.0211708 0.001" pos="-0.0947394 -0.540472 0.762287" quat="0.419314 0.336991 0.078803 0.839287" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0593972 0.0201466 0.001" pos="-0.0928008 -0.947666 0.688152" quat="0.135217 0.0501273 0.205775 -0.967916" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0467053 0.0152668 0.001" pos="0.130802 -0.265043 0.747887" quat="0.962183 0.13548 0.125435 0.200287" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.102344 0.0412456 0.001" pos="-0.0513073 -0.715193 0.736536" quat="0.71098 0.199691 -0.241605 -0.62949" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0472352 0.0200625 0.001" pos="-0.0256854 -0.947214 0.718889" quat="0.513382 0.0787788 -0.0931436 -0.849445" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.108404 0.036542 0.001" pos="0.112243 -0.907524 0.756804" quat="0.727807 0.0769863 0.0929283 -0.675081" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0575789 0.0200425 0.001" pos="-0.273541 -0.601038 0.641543" quat="0.120965 -0.041462 -0.0219958 0.991547" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0492073 0.0193103 0.001" pos="0.244398 -0.250796 0.583836" quat="0.778042 -0.312284 0.395446 0.375169" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.068021 0.0270109 0.001" pos="0.0518107 -0.292416 0.81321" quat="0.50565 -0.486973 -0.407293 -0.584198" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.102511 0.0310899 0.001" pos="0.0825008 -0.197712 0.655717" quat="0.573428 -0.544043 -0.104375 0.603575" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.046197 0.0177484 0.001" pos="-0.0429578 -0.529468 0.673357" quat="0.925003 0.0824753 0.00852819 0.370802" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0759281 0.0250633 0.001" pos="0.0837969 -0.763218 0.945085" quat="0.462716 0.0783238 -0.276832 -0.838525" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.065953 0.0269135 0.001" pos="-0.00713537 -0.964936 0.632651" quat="0.742197 0.123995 0.456096 -0.475126" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.109849 0.0413365 0.001" pos="0.0531561 -0.558853 0.718143" quat="0.966417 -0.20389 -0.0592473 0.144762" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0613752 0.0257498 0.001" pos="0.051005 -0.225632 0.678659" quat="0.65608 -0.23591 0.182673 0.693207" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0483083 0.0178089 0.001" pos="0.114581 -0.339878 0.78462" quat="0.913496 -0.300006 -0.110663 -0.251545" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0814668 0.0259983 0.001" pos="-0.0316936 -0.21576 0.566161" quat="0.859278 -0.0496945 0.353229 0.366607" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0518569 0.0189135 0.001" pos="0.00193975 -0.328855 0.753439" quat="0.70689 -0.332207 -0.400072 -0.479465" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0504832 0.0167363 0.001" pos="0.0413134 -0.329279 0.716484" quat="0.957846 0.046188 -0.196517 -0.204398" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0799965 0.0272463 0.001" pos="0.0631744 -0.661562 0.983833" quat="0.60887 0.133853 -0.539734 0.565728" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0856864 0.036631 0.001" pos="-0.206012 -0.570026 0.695517" quat="0.199222 0.0184491 0.0717919 0.977147" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0614665 0.0211434 0.001" pos="0.325779 -0.632915 0.874109" quat="0.847942 -0.311296 0.11532 -0.413268" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.109884 0.0473424 0.001" pos="-0.0388038 -0.176816 0.609104" quat="0.786853 -0.24412 0.157476 0.54449" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.0869537 0.0359748 0.001" pos="0.0782502 -0.772728 0.946092" quat="0.425886 -0.204729 0.262167 -0.841413" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.110212 0.036234 0.001" pos="0.196409 -0.457085 0.941737" quat="0.676952 -0.139821 -0.239617 0.681741" material="leaf"/>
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
    <body name="avocado" pos="-0.0116239 -0.348219 0.603698" quat="0.993165 0.0189942 -0.115165 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0192531 0.0192531 0.0183153" pos="0 0 -0.00636678" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0128751 0.0128751 0.0163094" pos="0 0 0.00837275" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0226821 0.00163428 0.000514982 0.0436221" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00163428 0.000514982 0.0436221 0.00653712 0.00205993 0.0645621" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00653712 0.00205993 0.0645621 0.0147085 0.00463483 0.085502" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0536092 -0.0589327 0.58085" xyaxes="-0.989632 -0.143629 0 -0.011192 0.0771149 0.996959" fovy="69.4"/>
  </worldbody>
</mujoco>
