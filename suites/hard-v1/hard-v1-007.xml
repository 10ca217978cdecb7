<mujoco model="hard-v1-007">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.263811" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.263811 0.0769575 -0.611412 0.454214" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0769575 -0.611412 0.454214 0.101581 -0.706525 0.605529" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.101581 -0.706525 0.605529 0.160219 -0.788561 0.675421" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.101581 -0.706525 0.605529 0.162367 -0.738622 0.716531" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.101581 -0.706525 0.605529 0.129372 -0.815401 0.673224" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0769575 -0.611412 0.454214 0.211036 -0.613398 0.571304" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.211036 -0.613398 0.571304 0.346789 -0.609847 0.607174" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.211036 -0.613398 0.571304 0.33026 -0.564104 0.62405" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.211036 -0.613398 0.571304 0.261097 -0.610637 0.666661" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.263811 0.0843869 -0.520863 0.42119" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.0069282" fromto="0.0843869 -0.520863 0.42119 0.188788 -0.476528 0.486266" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.188788 -0.476528 0.486266 0.282004 -0.429482 0.487894" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.188788 -0.476528 0.486266 0.268899 -0.443911 0.494027" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="0.188788 -0.476528 0.486266 0.271552 -0.468695 0.52209" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="0.0843869 -0.520863 0.42119 0.115528 -0.435637 0.516898" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.115528 -0.435637 0.516898 0.113896 -0.360978 0.582384" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.115528 -0.435637 0.516898 0.134501 -0.401841 0.599011" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.115528 -0.435637 0.516898 0.108324 -0.376298 0.585665" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="0.0843869 -0.520863 0.42119 0.167489 -0.46805 0.478123" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.167489 -0.46805 0.478123 0.238392 -0.455281 0.484955" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.167489 -0.46805 0.478123 0.233151 -0.448859 0.484304" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.167489 -0.46805 0.478123 0.203239 -0.404821 0.496864" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.012" fromto="0.01 -0.5 0.263811 0.0200982 -0.457582 0.405091" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="0.0200982 -0.457582 0.405091 -0.00300374 -0.356616 0.453707" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.00300374 -0.356616 0.453707 -0.0270149 -0.290443 0.463273" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.00300374 -0.356616 0.453707 0.0228781 -0.295864 0.481062" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="0.0200982 -0.457582 0.405091 -0.022136 -0.415889 0.487555" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.022136 -0.415889 0.487555 -0.0605822 -0.405628 0.535602" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="-0.022136 -0.415889 0.487555 -0.0730293 -0.38846 0.526272" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.022136 -0.415889 0.487555 -0.0701543 -0.389033 0.521518" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="0.0200982 -0.457582 0.405091 -0.00972953 -0.427755 0.496637" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.00972953 -0.427755 0.496637 -0.0650726 -0.404133 0.545922" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="-0.00972953 -0.427755 0.496637 -0.0122955 -0.370915 0.532568" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="-0.00972953 -0.427755 0.496637 -0.00812277 -0.373226 0.536154" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.012" fromto="0.01 -0.5 0.263811 -0.077537 -0.506606 0.476252" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00848528" fromto="-0.077537 -0.506606 0.476252 -0.183639 -0.5488 0.587565" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="-0.183639 -0.5488 0.587565 -0.279031 -0.589796 0.616655" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.183639 -0.5488 0.587565 -0.21736 -0.583411 0.690852" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="-0.183639 -0.5488 0.587565 -0.289067 -0.589913 0.646288" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00848528" fromto="-0.077537 -0.506606 0.476252 -0.184338 -0.543284 0.62041" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.006" fromto="-0.184338 -0.543284 0.62041 -0.277017 -0.594807 0.689065" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.006" fromto="-0.184338 -0.543284 0.62041 -0.214203 -0.514403 0.741891" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.012" fromto="0.01 -0.5 0.263811 -0.0457976 -0.59528 0.500865" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00848528" fromto="-0.0457976 -0.59528 0.500865 -0.196525 -0.590019 0.642831" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.006" fromto="-0.196525 -0.590019 0.642831 -0.327651 -0.551073 0.724224" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.006" fromto="-0.196525 -0.590019 0.642831 -0.29497 -0.669692 0.739158" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00848528" fromto="-0.0457976 -0.59528 0.500865 -0.113649 -0.554043 0.679208" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.006" fromto="-0.113649 -0.554043 0.679208 -0.115315 -0.546469 0.811494" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.006" fromto="-0.113649 -0.554043 0.679208 -0.190575 -0.506085 0.771445" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.003" fromto="-0.11411 -0.551947 0.71582 0.00246779 -0.375107 0.707162" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.07369 0.0275506 0.001" pos="-0.306929 -0.628405 0.573599" quat="0.310366 0.374183 -0.0252416 -0.873512" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.106501 0.0421495 0.001" pos="0.226679 -0.785477 0.61144" quat="0.923099 -0.343 0.13379 -0.111088" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.113641 0.0386812 0.001" pos="-0.415976 -0.638751 0.702" quat="0.366968 -0.0327765 0.279133 -0.886761" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0733192 0.0269855 0.001" pos="-0.33593 -0.547294 0.669156" quat="0.231263 0.352695 0.0906698 0.902166" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.109212 0.0337614 0.001" pos="0.00188968 -0.51846 0.841616" quat="0.923651 -0.344471 -0.155209 0.0641809" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.124252 0.0418192 0.001" pos="0.263615 -0.316941 0.497734" quat="0.756888 0.240823 0.122928 0.594991" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.110536 0.0451604 0.001" pos="-0.173636 -0.387906 0.751924" quat="0.719027 -0.071648 -0.0362511 0.690328" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0509704 0.0216936 0.001" pos="-0.250257 -0.529635 0.696116" quat="0.423824 0.157468 -0.0990013 0.88644" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0797727 0.032891 0.001" pos="-0.125853 -0.456593 0.540107" quat="0.376299 -0.0556277 -0.244275 -0.891983" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0747237 0.0225615 0.001" pos="0.199616 -0.457843 0.604607" quat="0.903641 0.280113 -0.251777 -0.203909" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0705319 0.0280096 0.001" pos="-0.172077 -0.441767 0.758171" quat="0.857249 0.106699 -0.0486148 0.501374" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0516594 0.0158837 0.001" pos="-0.313878 -0.634977 0.790415" quat="0.522419 0.252914 -0.445947 0.681354" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0752047 0.0289648 0.001" pos="0.3867 -0.687653 0.599977" quat="0.847073 0.18672 -0.071185 -0.492479" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.048387 0.0177183 0.001" pos="0.291474 -0.507787 0.567838" quat="0.367259 -0.722681 0.137429 -0.56918" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.112602 0.0445896 0.001" pos="0.22828 -0.802179 0.574321" quat="0.919177 0.155484 0.254773 -0.256961" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0817625 0.0343753 0.001" pos="0.186302 -0.640494 0.710173" quat="0.307929 -0.295235 -0.356969 -0.831017" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.116123 0.0492147 0.001" pos="0.114597 -0.899396 0.580423" quat="0.503831 0.455631 -0.0459762 -0.732421" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0491766 0.0192772 0.001" pos="0.174329 -0.78955 0.68113" quat="0.826563 -0.116049 0.178228 -0.521115" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0577711 0.0182837 0.001" pos="0.196415 -0.820219 0.624417" quat="0.828622 -0.320008 0.428654 -0.165036" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.110983 0.0395031 0.001" pos="0.35658 -0.5052 0.429789" quat="0.868438 0.322629 0.167098 -0.337349" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0576179 0.0186757 0.001" pos="0.114399 -0.337293 0.523868" quat="0.716968 -0.0743044 0.229224 0.654135" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.113551 0.0421905 0.001" pos="0.362669 -0.569334 0.748338" quat="0.788453 0.0663222 -0.610973 0.0255917" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0762168 0.0316738 0.001" pos="-0.279601 -0.675254 0.653291" quat="0.64561 -0.260588 0.164613 -0.698702" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0855344 0.0285942 0.001" pos="-0.314102 -0.588567 0.597485" quat="0.240065 0.233752 0.481198 -0.810048" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0748811 0.024356 0.001" pos="-0.109539 -0.289258 0.450715" quat="0.0984307 -0.0400135 0.193265 0.975376" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0653426 0.028708 0.001" pos="-0.29453 -0.526716 0.780731" quat="0.652565 0.334917 -0.427668 0.528289" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0798278 0.035392 0.001" pos="0.228411 -0.687493 0.704613" quat="0.519211 -0.298515 -0.0394066 -0.799848" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.122763 0.047352 0.001" pos="0.260608 -0.825249 0.71395" quat="0.975454 -0.157489 -0.141915 -0.0595543" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0419299 0.015 0.001" pos="-0.278436 -0.723832 0.745198" quat="0.799582 0.0767083 -0.122271 -0.582953" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0702734 0.026898 0.001" pos="-0.0364947 -0.245153 0.534901" quat="0.624239 0.233967 -0.450123 0.594116" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0778064 0.0250038 0.001" pos="-0.11192 -0.453056 0.712776" quat="0.755445 0.185506 0.0661034 0.624917" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0741839 0.0245602 0.001" pos="-0.322599 -0.48035 0.778321" quat="0.702399 0.186978 -0.262892 0.634478" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0824646 0.0326668 0.001" pos="-0.32207 -0.514678 0.617241" quat="0.251113 -0.228472 -0.739702 0.581019" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0621668 0.0275058 0.001" pos="-0.154566 -0.446284 0.797886" quat="0.802779 0.240173 -0.0994343 0.536633" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0451899 0.0150164 0.001" pos="-0.182598 -0.556693 0.73209" quat="0.885619 -0.0667288 -0.403403 0.220212" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.10611 0.0418564 0.001" pos="-0.245431 -0.687304 0.840705" quat="0.789235 -0.19806 -0.517156 -0.265385" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.12477 0.0394347 0.001" pos="0.259936 -0.706201 0.657888" quat="0.970765 0.186064 -0.0560723 0.140898" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0490219 0.019741 0.001" pos="-0.0352342 -0.345777 0.488442" quat="0.529314 -0.113549 0.313443 0.780184" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.121776 0.0415895 0.001" pos="-0.119431 -0.407197 0.817826" quat="0.719777 0.440003 0.0119834 0.53682" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0437304 0.015 0.001" pos="-0.0565634 -0.352435 0.518671" quat="0.290666 -0.0777582 0.0089032 0.953618" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.103001 0.0440503 0.001" pos="-0.0222907 -0.297852 0.557767" quat="0.78286 -0.00463903 -0.272996 0.55909" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0979977 0.0354429 0.001" pos="0.410296 -0.567095 0.524062" quat="0.763704 -0.444707 0.251897 0.394385" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0782318 0.0340921 0.001" pos="-0.0476713 -0.485794 0.823514" quat="0.875032 -0.310745 -0.226144 0.294306" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0407437 0.0156461 0.001" pos="-0.28333 -0.612354 0.746859" quat="0.48167 0.250746 -0.383232 0.747164" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.119186 0.05 0.001" pos="0.419321 -0.55782 0.525559" quat="0.851692 0.34472 0.376382 -0.118848" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0507925 0.0184249 0.001" pos="-0.0687936 -0.364816 0.536984" quat="0.205358 0.0130195 -0.383074 0.900507" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0450817 0.0150133 0.001" pos="0.0851788 -0.371861 0.594855" quat="0.347939 0.0455783 -0.198654 0.915094" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0516058 0.0174255 0.001" pos="0.0819227 -0.801561 0.704936" quat="0.0180966 -0.449846 0.247333 -0.857985" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0407175 0.015 0.001" pos="0.228597 -0.394449 0.544848" quat="0.818964 -0.245293 -0.517646 -0.0342497" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.116357 0.0412804 0.001" pos="-0.118054 -0.673662 0.815814" quat="0.657403 0.236005 -0.434213 -0.568843" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0863399 0.0267901 0.001" pos="0.364457 -0.547888 0.53927" quat="0.79108 -0.374735 0.145253 0.46116" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0931283 0.0375204 0.001" pos="-0.361431 -0.573428 0.630799" quat="0.0936071 -0.239873 0.0645866 0.96412" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.112145 0.0421391 0.001" pos="-0.114236 -0.373752 0.593688" quat="0.0776384 0.29955 -0.035188 0.950265" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.049377 0.0169133 0.001" pos="-0.259298 -0.604127 0.554717" quat="0.310841 0.447133 -0.00875748 -0.838674" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0935684 0.0407069 0.001" pos="0.355366 -0.545837 0.674274" quat="0.757909 -0.347433 -0.531139 0.150849" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0710058 0.0243306 0.001" pos="0.181522 -0.807147 0.739231" quat="0.871893 -0.216524 -0.433588 -0.0701589" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.108407 0.0418653 0.001" pos="-0.361479 -0.726507 0.657333" quat="0.359943 0.247794 0.21165 -0.87421" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0802481 0.0322278 0.001" pos="0.0436432 -0.306521 0.490836" quat="0.890084 0.034889 0.257941 0.374166" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0930324 0.0309602 0.001" pos="-0.172395 -0.6795 0.696024" quat="0.833149 -0.0557768 -0.0318845 -0.549304" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0763432 0.026887 0.001" pos="-0.242317 -0.443817 0.687684" quat="0.500936 -0.175842 -0.216959 0.81919" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0546734 0.0183598 0.001" pos="0.279494 -0.378929 0.471234" quat="0.757349 -0.0495231 0.174967 0.627182" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0531513 0.0196442 0.001" pos="-0.201108 -0.634548 0.636366" quat="0.704009 -0.0535861 0.0959268 -0.701639" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0655557 0.0291026 0.001" pos="0.271953 -0.687325 0.686298" quat="0.732213 -0.195511 -0.0104237 -0.652328" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0736029 0.0224194 0.001" pos="-0.170609 -0.655775 0.695989" quat="0.849812 -0.152674 -0.00957615 -0.504399" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.115048 0.05 0.001" pos="-0.312894 -0.682947 0.569141" quat="0.470453 0.30354 -0.0164153 -0.828413" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0671568 0.0286633 0.001" pos="0.310205 -0.497264 0.461998" quat="0.879268 0.321174 0.0830787 -0.341807" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0425905 0.0152608 0.001" pos="0.118562 -0.717248 0.740384" quat="0.23059 0.411257 -0.166145 0.866078" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.11906 0.0468787 0.001" pos="0.257806 -0.725158 0.723573" quat="0.931054 0.20027 -0.198041 0.231971" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0983916 0.0300108 0.001" pos="0.288128 -0.528045 0.425118" quat="0.892425 0.0701169 0.258259 -0.363268" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0810821 0.0347173 0.001" pos="0.0424367 -0.254462 0.486498" quat="0.856481 0.24254 -0.044819 0.453438" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.102643 0.0384029 0.001" pos="-0.120925 -0.635331 0.720768" quat="0.933938 0.11369 -0.24556 -0.233526" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0466103 0.0198703 0.001" pos="-0.109083 -0.486237 0.822857" quat="0.710086 0.215297 0.072216 0.666491" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0813021 0.0286351 0.001" pos="0.273295 -0.387923 0.425637" quat="0.820653 -0.0880255 0.32583 0.461103" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0953263 0.0411974 0.001" pos="-0.302452 -0.575872 0.755695" quat="0.251616 -0.166301 0.21791 -0.928197" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.109808 0.0420508 0.001" pos="-0.120857 -0.361861 0.579835" quat="0.159988 0.192348 -0.292032 0.923105" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0637185 0.0213747 0.001" pos="0.340824 -0.533927 0.556983" quat="0.843122 -0.177997 0.332234 0.383515" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.115437 0.0382736 0.001" pos="0.35154 -0.494996 0.426561" quat="0.916417 0.0578811 0.374118 -0.129868" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0490987 0.0205202 0.001" pos="0.304598 -0.617442 0.616404" quat="0.991628 0.0309273 0.115373 -0.0490621" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0736867 0.0321036 0.001" pos="0.151766 -0.385436 0.431487" quat="0.576062 -0.188816 0.248724 0.755405" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.104149 0.0438708 0.001" pos="0.308393 -0.357493 0.539738" quat="0.798453 0.152144 0.0149128 0.582325" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.108756 0.0473724 0.001" pos="-0.12386 -0.518624 0.724618" quat="0.823361 0.365153 -0.258093 0.349468" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0929605 0.0327074 0.001" pos="-0.0977265 -0.312326 0.504752" quat="0.515884 -0.237078 -0.0535219 0.821458" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.05054 0.0180741 0.001" pos="0.343161 -0.636933 0.652962" quat="0.776612 -0.316626 -0.362799 -0.406201" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0632028 0.0279778 0.001" pos="0.261847 -0.496023 0.519141" quat="0.867608 0.329051 -0.33669 -0.160067" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0634665 0.0221041 0.001" pos="0.295994 -0.419506 0.472819" quat="0.880313 -0.0180127 0.290204 0.374841" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0592455 0.0261591 0.001" pos="0.268735 -0.396784 0.443987" quat="0.779555 0.0476426 0.445251 0.437922" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0718695 0.0288254 0.001" pos="0.301599 -0.416003 0.418541" quat="0.814012 -0.159981 0.476564 0.290994" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0795627 0.0281796 0.001" pos="0.233512 -0.531894 0.711165" quat="0.491136 0.336055 0.0687449 0.800704" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0837053 0.0317212 0.001" pos="0.403192 -0.66048 0.543946" quat="0.837752 0.289629 0.246957 -0.391534" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0571099 0.0256136 0.001" pos="0.282634 -0.549519 0.63754" quat="0.869204 0.0146261 0.00745701 0.494181" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0957376 0.0427973 0.001" pos="-0.0702661 -0.321267 0.460181" quat="0.411279 -0.253013 0.0853696 0.871519" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.106831 0.0409448 0.001" pos="0.0754985 -0.652264 0.733662" quat="0.312615 0.464798 0.0119701 0.828306" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0653977 0.0254942 0.001" pos="0.233344 -0.391308 0.428978" quat="0.742376 -0.442902 0.275382 0.420571" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.076632 0.0312349 0.001" pos="-0.203743 -0.554079 0.793255" quat="-0.0437774 -0.11331 0.570821 -0.812039" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0447343 0.0160041 0.001" pos="-0.271397 -0.635422 0.638596" quat="0.0601691 0.351674 -0.347796 -0.867031" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.120485 0.0395216 0.001" pos="-0.314732 -0.430764 0.770415" quat="0.629311 0.322232 0.0433942 0.705869" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.106691 0.0427261 0.001" pos="-0.0493086 -0.290371 0.534744" quat="0.654974 0.246432 0.22337 0.678518" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.08732 0.0297813 0.001" pos="-0.294772 -0.628964 0.596515" quat="0.298848 0.358841 -0.0315304 -0.883702" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.116325 0.0359357 0.001" pos="0.295458 -0.360785 0.55609" quat="0.846749 -0.0169232 -0.328215 0.418335" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0555848 0.0202844 0.001" pos="0.206612 -0.399376 0.475408" quat="0.644741 0.508151 0.380706 0.425623" material="leaf"/>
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
    <body name="avocado" pos="-0.0295106 -0.363593 0.596764" quat="0.996027 -0.0283539 0.0844163 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0208386 0.0208386 0.0221939" pos="0 0 -0.0056942" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0153744 0.0153744 0.0203998" pos="0 0 0.00748826" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0258881 0.00144589 -0.00198714 0.0550502" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00144589 -0.00198714 0.0550502 0.00578356 -0.00794854 0.0842122" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00578356 -0.00794854 0.0842122 0.013013 -0.0178842 0.113374" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0510127 0.0302938 0.609709" xyaxes="-0.998513 -0.0545083 0 0.0017878 -0.03275 0.999462" fovy="69.4"/>
  </worldbody>
</mujoco>
