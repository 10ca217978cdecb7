<mujoco model="hard-v2-029">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.300729" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.300729 0.0413381 -0.574009 0.450082" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0413381 -0.574009 0.450082 0.0486404 -0.671744 0.53937" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.0486404 -0.671744 0.53937 0.0519175 -0.760799 0.581357" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.0486404 -0.671744 0.53937 0.0407519 -0.758908 0.580363" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.0486404 -0.671744 0.53937 0.105137 -0.741429 0.593279" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0413381 -0.574009 0.450082 -0.00457413 -0.579533 0.556508" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.00457413 -0.579533 0.556508 -0.0659679 -0.54363 0.614891" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="-0.00457413 -0.579533 0.556508 -0.0368858 -0.603525 0.62868" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.300729 0.0474153 -0.464819 0.459993" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.0474153 -0.464819 0.459993 0.048574 -0.377057 0.523981" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.048574 -0.377057 0.523981 0.0646531 -0.311435 0.526577" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.048574 -0.377057 0.523981 0.0327295 -0.301719 0.532777" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="0.0474153 -0.464819 0.459993 0.0349361 -0.389708 0.542142" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="0.0349361 -0.389708 0.542142 -0.0127865 -0.341272 0.59411" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.0349361 -0.389708 0.542142 0.00874471 -0.330777 0.578396" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.0349361 -0.389708 0.542142 0.0502651 -0.349214 0.599161" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.0474153 -0.464819 0.459993 0.115671 -0.434072 0.548818" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.115671 -0.434072 0.548818 0.163122 -0.375163 0.579844" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.115671 -0.434072 0.548818 0.153621 -0.421257 0.628225" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.115671 -0.434072 0.548818 0.172624 -0.43323 0.601794" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.300729 -0.0518008 -0.481647 0.437627" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="-0.0518008 -0.481647 0.437627 -0.123942 -0.406278 0.492959" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.123942 -0.406278 0.492959 -0.17192 -0.374518 0.546799" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.123942 -0.406278 0.492959 -0.135933 -0.329951 0.540068" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="-0.0518008 -0.481647 0.437627 -0.138526 -0.432797 0.472127" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.138526 -0.432797 0.472127 -0.206188 -0.425456 0.500806" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.138526 -0.432797 0.472127 -0.201366 -0.433336 0.497758" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="-0.0518008 -0.481647 0.437627 -0.119182 -0.429059 0.472418" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.119182 -0.429059 0.472418 -0.139737 -0.363468 0.483982" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.119182 -0.429059 0.472418 -0.137952 -0.382819 0.511018" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.012" fromto="0.01 -0.5 0.300729 -0.0606712 -0.635845 0.477405" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="-0.0606712 -0.635845 0.477405 -0.15926 -0.762618 0.531828" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="-0.15926 -0.762618 0.531828 -0.193026 -0.825891 0.605489" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="-0.15926 -0.762618 0.531828 -0.228248 -0.820587 0.631888" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="-0.15926 -0.762618 0.531828 -0.235338 -0.815462 0.595877" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="-0.0606712 -0.635845 0.477405 -0.156212 -0.773704 0.509028" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="-0.156212 -0.773704 0.509028 -0.174952 -0.873921 0.526365" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.156212 -0.773704 0.509028 -0.236098 -0.856435 0.476323" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.0069282" fromto="-0.0606712 -0.635845 0.477405 -0.0910904 -0.786898 0.523588" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="-0.0910904 -0.786898 0.523588 -0.167622 -0.864341 0.557387" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="-0.0910904 -0.786898 0.523588 -0.0926429 -0.874593 0.609936" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.004" fromto="-0.0910904 -0.786898 0.523588 -0.0935406 -0.908263 0.519745" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.003" fromto="0.01 -0.5 0.300729 -0.0446851 -0.358784 0.627949" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0491499 0.0182596 0.001" pos="-0.260069 -0.831018 0.431315" quat="0.354869 -0.282459 0.561806 0.691852" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.110649 0.0343486 0.001" pos="-0.301815 -0.806209 0.558552" quat="0.0264417 0.0576684 -0.247923 -0.9667" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.100282 0.0421783 0.001" pos="-0.074472 -0.68839 0.564273" quat="0.478821 0.175128 -0.0889363 -0.855658" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0823094 0.0278816 0.001" pos="-0.200199 -0.899332 0.619626" quat="0.697911 -0.401042 0.119733 -0.581162" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.11137 0.05 0.001" pos="-0.075163 -0.926863 0.54348" quat="0.770965 0.528918 -0.270302 -0.229775" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0767672 0.0262554 0.001" pos="-0.191191 -0.899204 0.62172" quat="0.795805 -0.0958411 0.033218 -0.596998" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0939735 0.0397649 0.001" pos="0.0156751 -0.252916 0.548545" quat="0.709342 -0.233354 -0.0357783 0.664154" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0928336 0.0314259 0.001" pos="0.0928749 -0.426881 0.646956" quat="0.791844 -0.325352 -0.262836 -0.445024" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0685619 0.0291068 0.001" pos="-0.111409 -0.323359 0.421723" quat="0.773908 -0.216322 0.324631 0.498884" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.122657 0.0415665 0.001" pos="-0.205877 -0.897089 0.437942" quat="0.496646 0.166992 0.590117 -0.614181" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.103201 0.0415904 0.001" pos="-0.0982098 -0.407388 0.627201" quat="0.154558 -0.278358 0.38876 -0.864577" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0472943 0.0161622 0.001" pos="-0.00710134 -0.720585 0.586546" quat="0.182069 -0.212304 -0.275942 -0.919584" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0953196 0.040956 0.001" pos="-0.30539 -0.82528 0.557837" quat="0.108804 0.194229 0.000479007 -0.974903" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0811985 0.0343945 0.001" pos="-0.25392 -0.507053 0.518633" quat="0.462993 -0.193777 0.155942 -0.850747" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0592524 0.0208248 0.001" pos="0.194861 -0.38622 0.550079" quat="0.899423 -0.197505 0.099373 0.377034" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.091841 0.0398983 0.001" pos="-0.158435 -0.925877 0.644242" quat="0.703538 -0.219156 -0.410415 -0.537182" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.105947 0.0330878 0.001" pos="-0.128817 -0.372543 0.582911" quat="0.13626 -0.000795024 0.331142 -0.93369" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0595277 0.0238345 0.001" pos="-0.0808419 -0.933832 0.452393" quat="0.556294 0.524652 0.255731 -0.591505" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.055787 0.0207503 0.001" pos="-0.179927 -0.84596 0.671374" quat="0.884514 0.135699 -0.409157 -0.178357" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0575688 0.0202516 0.001" pos="-0.14484 -0.923759 0.531766" quat="0.745803 -0.213274 0.353478 -0.522824" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.100974 0.0425465 0.001" pos="-0.141196 -0.919464 0.432716" quat="0.771546 0.181838 0.392818 -0.466204" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.114263 0.0486096 0.001" pos="-0.0664302 -0.311412 0.647027" quat="0.767537 0.423492 -0.373873 0.302919" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.113075 0.0352801 0.001" pos="-0.235967 -0.793781 0.489192" quat="-0.0070918 -0.202899 -0.430975 0.879228" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0642728 0.0231026 0.001" pos="0.0314766 -0.641417 0.622936" quat="0.899006 0.113143 -0.273997 -0.322354" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0615953 0.0202566 0.001" pos="-0.00954968 -0.543771 0.655322" quat="0.772611 0.261499 -0.484351 0.316376" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0769031 0.0266123 0.001" pos="-0.054815 -0.916616 0.446003" quat="0.838185 -0.0701255 0.501594 -0.202317" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0507794 0.0209885 0.001" pos="-0.088551 -0.88095 0.527519" quat="0.718871 -0.086553 0.409353 -0.555124" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.118703 0.0402703 0.001" pos="-0.051748 -0.478967 0.6516" quat="0.539397 0.278701 -0.0635371 0.792048" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.121803 0.05 0.001" pos="-0.213313 -0.746662 0.703843" quat="0.619004 0.0964048 -0.626129 0.464224" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0699415 0.0223612 0.001" pos="-0.162366 -0.920951 0.531753" quat="0.266105 -0.141093 0.247128 -0.920982" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.115 0.044921 0.001" pos="-0.275861 -0.367448 0.475973" quat="0.0331696 -0.234089 -0.104637 0.965999" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.110671 0.0494742 0.001" pos="-0.0205771 -0.991694 0.57898" quat="0.88791 -0.0437248 -0.246419 -0.385982" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.124644 0.0470146 0.001" pos="-0.305214 -0.919445 0.547809" quat="0.159492 -0.0903058 0.0736401 -0.980298" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0544116 0.0200182 0.001" pos="-0.207726 -0.886703 0.636938" quat="0.773493 -0.22258 0.120202 -0.581135" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0511463 0.0196086 0.001" pos="0.0771358 -0.776215 0.546919" quat="0.489437 0.450594 -0.236628 -0.708113" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0801806 0.0336942 0.001" pos="-0.230963 -0.342935 0.501749" quat="0.096341 0.107216 0.123842 0.981777" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0829827 0.0312413 0.001" pos="-0.111448 -0.815402 0.673317" quat="0.587337 0.237815 -0.583135 0.508363" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0522707 0.0202125 0.001" pos="-0.280565 -0.782255 0.634469" quat="0.232985 0.146906 0.278204 0.920184" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.121288 0.0472191 0.001" pos="-0.170019 -0.910201 0.423946" quat="0.280645 0.369746 0.117834 -0.877862" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.120916 0.044133 0.001" pos="-0.0420794 -0.249558 0.60293" quat="0.349053 -0.196086 -0.478682 0.781394" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0921098 0.0300352 0.001" pos="-0.255571 -0.864349 0.533943" quat="0.32435 0.321752 -0.185501 -0.869978" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0883 0.036141 0.001" pos="-0.203661 -0.348879 0.553187" quat="0.614661 0.130727 -0.345123 0.697132" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0699395 0.0296346 0.001" pos="-0.278086 -0.830152 0.528523" quat="0.278346 0.245143 0.322262 -0.870963" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0677941 0.0258333 0.001" pos="-0.069096 -0.941223 0.447836" quat="0.727148 0.344789 0.381619 -0.454691" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.105284 0.040564 0.001" pos="-0.322631 -0.753797 0.630656" quat="0.257686 0.00709453 -0.186017 0.948127" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0454058 0.0197612 0.001" pos="0.108209 -0.333138 0.593426" quat="0.9741 -0.175367 0.0233831 0.140814" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0419469 0.0181326 0.001" pos="-0.235639 -0.461364 0.462551" quat="0.174205 0.39949 -0.23765 -0.868092" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.081752 0.0333971 0.001" pos="-0.0317626 -0.791681 0.534744" quat="0.327564 0.100511 0.324578 -0.881617" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0604457 0.0262574 0.001" pos="0.157374 -0.696285 0.582952" quat="0.928425 0.339755 -0.00618788 0.150181" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0551325 0.0183624 0.001" pos="0.125885 -0.472584 0.662173" quat="0.523077 -0.248903 -0.222801 -0.78409" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0828942 0.032916 0.001" pos="-0.216749 -0.91484 0.615885" quat="0.678248 0.287967 -0.188859 -0.649143" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.104662 0.0424455 0.001" pos="-0.275689 -0.434107 0.546201" quat="0.240466 -0.0926712 0.356482 -0.898058" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0488187 0.0186577 0.001" pos="-0.203709 -0.745041 0.58731" quat="0.335474 0.296541 -0.210779 0.868961" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0946819 0.0301969 0.001" pos="-0.254872 -0.873067 0.573571" quat="0.219663 -0.231929 -0.130279 -0.938608" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0902201 0.02715 0.001" pos="0.157962 -0.529901 0.610303" quat="0.749509 0.151592 -0.354438 -0.538173" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0717819 0.0263018 0.001" pos="-0.0326785 -0.940132 0.549537" quat="0.916261 0.0917617 -0.215266 -0.325124" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.117967 0.037664 0.001" pos="-0.194549 -0.762218 0.739997" quat="0.692979 0.340631 -0.41307 0.482828" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0963115 0.031877 0.001" pos="-0.0157084 -0.253377 0.541528" quat="0.379033 0.143307 0.152876 0.901347" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0876241 0.0390406 0.001" pos="0.00434405 -0.840632 0.566666" quat="0.907973 0.377564 -0.150896 -0.101298" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0615002 0.0260808 0.001" pos="-0.198676 -0.866489 0.630217" quat="0.822324 0.0349736 -0.355434 -0.442975" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0654118 0.0291947 0.001" pos="-0.214401 -0.399442 0.427856" quat="0.155632 -0.408409 -0.125168 0.890681" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0623776 0.0196231 0.001" pos="0.216908 -0.452239 0.544856" quat="0.841632 0.459316 0.163051 -0.23259" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.110644 0.0456957 0.001" pos="0.061106 -0.237546 0.430462" quat="0.763422 -0.163403 0.434794 0.448821" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.115941 0.0440673 0.001" pos="-0.15565 -0.912216 0.690871" quat="0.824572 0.311931 -0.379376 -0.280811" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.117034 0.0429085 0.001" pos="0.269098 -0.364048 0.599498" quat="0.931861 0.262554 0.168841 0.184913" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.112989 0.044394 0.001" pos="-0.188883 -0.951025 0.482498" quat="0.734731 0.152026 -0.100336 -0.653446" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.116422 0.0374101 0.001" pos="-0.0629804 -0.41252 0.606349" quat="0.681687 -0.216028 -0.1674 0.678684" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.101792 0.0447571 0.001" pos="-0.172525 -0.886693 0.449519" quat="0.200218 0.531877 -0.174038 -0.804196" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0632385 0.0225743 0.001" pos="-0.00735102 -0.373242 0.637077" quat="0.0646417 -0.400738 0.0183973 -0.913724" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0636482 0.0217919 0.001" pos="-0.238722 -0.885401 0.492714" quat="0.161713 0.221547 -0.0983755 -0.956603" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0481859 0.0215495 0.001" pos="-0.0547186 -0.380871 0.605439" quat="0.278521 -0.131235 -0.167506 -0.93656" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0980513 0.0343866 0.001" pos="0.0973478 -0.496837 0.680784" quat="0.459853 -0.290821 -0.193624 -0.816375" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0829161 0.0364951 0.001" pos="-0.0289395 -0.956835 0.55823" quat="0.735151 -0.536576 0.0370936 -0.41263" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0830112 0.0277524 0.001" pos="-0.161482 -0.880203 0.466943" quat="0.131521 0.358999 -0.274314 -0.882368" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0841842 0.0308043 0.001" pos="-0.270528 -0.901008 0.592108" quat="0.530883 0.0708807 0.270949 -0.799828" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.123914 0.0415756 0.001" pos="-0.0439509 -0.412756 0.60031" quat="0.728203 0.0357586 0.0433353 0.683055" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0466813 0.0176967 0.001" pos="0.112256 -0.298663 0.493044" quat="0.942063 0.0899353 0.298666 0.123397" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.101351 0.0322301 0.001" pos="-0.262965 -0.339096 0.468402" quat="0.481116 0.0617714 0.364279 0.794992" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0898538 0.0346576 0.001" pos="-0.0571594 -0.271645 0.567659" quat="0.142981 0.209544 0.197265 0.946961" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0409137 0.015 0.001" pos="0.036909 -0.799388 0.543781" quat="0.375871 0.473825 -0.101703 -0.789853" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0542554 0.0225519 0.001" pos="0.0835825 -0.762592 0.655599" quat="0.404234 -0.425417 -0.339379 -0.735144" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0785264 0.0236076 0.001" pos="-0.153333 -0.923256 0.565438" quat="0.404479 -0.101995 0.557196 -0.718002" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0646885 0.0199191 0.001" pos="-0.235708 -0.903755 0.484306" quat="0.133366 0.317816 -0.204529 -0.916174" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0768905 0.0260603 0.001" pos="0.105605 -0.289187 0.561088" quat="0.808751 0.395951 0.342558 0.267952" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.122077 0.0432229 0.001" pos="0.189838 -0.272594 0.486448" quat="0.978068 -0.00200119 0.14936 0.145157" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.112169 0.0424871 0.001" pos="-0.0227657 -0.230128 0.489293" quat="0.327163 -0.231188 -0.18772 0.896815" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.105174 0.0393125 0.001" pos="-0.294638 -0.733102 0.578205" quat="0.223603 0.0369474 0.0413312 0.973102" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0939085 0.0292909 0.001" pos="-0.245832 -0.374197 0.426295" quat="0.291024 -0.326522 -0.0276484 0.898846" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0586609 0.0251253 0.001" pos="-0.126587 -0.529159 0.575625" quat="0.00134874 -0.297532 -0.326063 0.897305" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0647445 0.0287759 0.001" pos="-0.255211 -0.88374 0.559789" quat="0.606338 0.0880362 0.26508 -0.744538" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.043624 0.0159523 0.001" pos="0.0402036 -0.274529 0.482813" quat="0.734382 -0.135622 0.49335 0.445977" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0956029 0.0376844 0.001" pos="-0.126765 -0.923824 0.484242" quat="0.540911 0.488573 -0.122369 -0.673601" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0825673 0.0266 0.001" pos="-0.290975 -0.878788 0.586369" quat="0.404973 0.0886845 0.370028 -0.831391" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.118267 0.0446368 0.001" pos="-0.0893322 -0.708237 0.574187" quat="0.506121 0.0598428 0.111161 -0.853173" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.065571 0.0280123 0.001" pos="-0.0915957 -0.305998 0.454465" quat="0.89099 -0.0699309 0.173098 0.413865" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.049989 0.0203466 0.001" pos="0.0597203 -0.804403 0.538008" quat="0.80297 0.0342686 0.386513 -0.452408" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0517741 0.0232293 0.001" pos="0.0873877 -0.770539 0.620334" quat="0.88146 -0.257529 -0.298415 -0.260108" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.097889 0.0413608 0.001" pos="0.184025 -0.317264 0.61051" quat="0.764629 -0.285987 -0.188533 0.545902" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.115743 0.0365908 0.001" pos="-0.0903055 -0.282148 0.571789" quat="0.776723 0.288729 -0.247398 0.502126" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.122974 0.0446552 0.001" pos="-0.147585 -0.460852 0.540571" quat="0.320839 -0.318269 -0.0443728 0.890953" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.095339 0.0425031 0.001" pos="-0.109195 -0.455542 0.565065" quat="0.510839 -0.200372 0.111397 0.828544" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0516345 0.0170119 0.001" pos="-0.267617 -0.776115 0.662096" quat="0.346405 0.290858 0.0906252 0.887239" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0498045 0.0185502 0.001" pos="-0.156178 -0.827207 0.457856" quat="0.715884 0.11956 0.508385 -0.463421" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0471472 0.0154293 0.001" pos="-0.09093 -0.911232 0.564895" quat="0.655208 -0.291618 -0.248697 -0.651008" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0590041 0.022165 0.001" pos="-0.198153 -0.4289 0.583865" quat="0.516253 -0.131362 -0.377063 -0.757661" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0418347 0.015 0.001" pos="0.0842104 -0.77133 0.539531" quat="0.875503 0.159394 0.234686 -0.391165" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.116314 0.0358272 0.001" pos="-0.28027 -0.968672 0.528236" quat="0.434504 -0.378167 0.22823 -0.784925" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0537612 0.0175995 0.001" pos="0.0818616 -0.280427 0.55557" quat="0.878409 0.217828 -0.111 0.410643" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0407102 0.015 0.001" pos="-0.150498 -0.299908 0.498511" quat="0.515957 -0.29899 0.163268 0.785963" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0824241 0.0344408 0.001" pos="-0.23693 -0.884123 0.38292" quat="0.625053 0.324091 0.511519 -0.492567" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.108129 0.043977 0.001" pos="-0.268546 -0.966848 0.520104" quat="0.599241 -0.0956293 -0.172878 -0.775809" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0681146 0.0297765 0.001" pos="0.242219 -0.453975 0.561368" quat="0.955124 0.0800396 0.241968 -0.150942" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0644486 0.0251368 0.001" pos="-0.209336 -0.348111 0.453276" quat="0.189198 -0.133544 0.358092 0.904511" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.113437 0.0380171 0.001" pos="-0.0367235 -0.422253 0.632537" quat="0.767987 -0.0762915 -0.172804 0.611976" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0953398 0.041187 0.001" pos="-0.0537656 -0.498879 0.636905" quat="0.472023 0.333591 0.0723382 0.812821" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.095437 0.031266 0.001" pos="-0.109208 -0.880512 0.652257" quat="0.782255 -0.517265 -0.0428856 -0.344492" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0404392 0.0180239 0.001" pos="-0.0369317 -0.507556 0.576192" quat="0.686967 -0.0472259 0.0600936 0.722658" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0792599 0.0353503 0.001" pos="-0.17148 -0.849452 0.633002" quat="0.256193 -0.51672 -0.250656 -0.77752" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0981453 0.0408468 0.001" pos="0.104653 -0.451852 0.675293" quat="0.265806 -0.536917 -0.230687 -0.766715" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0904569 0.0278908 0.001" pos="-0.232188 -0.898461 0.540144" quat="0.488852 0.429068 -0.247832 -0.717986" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0525889 0.0218639 0.001" pos="-0.0532929 -0.389525 0.587954" quat="0.23745 -0.0727641 -0.150965 -0.956835" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.046031 0.0171726 0.001" pos="0.101008 -0.773715 0.613191" quat="0.927202 -0.207677 -0.248015 -0.188827" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0928109 0.035333 0.001" pos="-0.138009 -0.316785 0.391288" quat="0.586086 -0.384147 0.290018 0.651785" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0683735 0.0233662 0.001" pos="0.204467 -0.48634 0.639622" quat="0.897112 0.0110801 -0.0815522 -0.43407" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0722788 0.0271659 0.001" pos="0.128048 -0.776257 0.559594" quat="0.945013 0.219548 0.00627036 -0.2423" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0925761 0.034583 0.001" pos="-0.278656 -0.77167 0.602259" quat="0.141699 0.119828 -0.108398 0.976633" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.069146 0.0247427 0.001" pos="-0.0931871 -0.347324 0.570034" quat="0.0659842 0.133796 0.207973 -0.966691" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.114514 0.0351288 0.001" pos="9.07953e-05 -0.234633 0.44468" quat="0.344215 -0.363687 0.00397395 0.865582" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0660513 0.0233546 0.001" pos="-0.140005 -0.921549 0.599294" quat="0.705663 -0.360416 -0.084381 -0.604168" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0672344 0.0242264 0.001" pos="-0.0578956 -0.401319 0.603687" quat="0.315257 -0.0825327 -0.369791 -0.87009" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.1053 0.041741 0.001" pos="-0.157195 -0.846619 0.70752" quat="0.0298173 0.480434 0.188885 0.85593" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.119766 0.0381094 0.001" pos="-0.129689 -0.620242 0.522138" quat="0.18787 0.0991239 0.224056 -0.951146" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0596945 0.0193172 0.001" pos="-0.0168949 -0.368328 0.659998" quat="0.606763 -0.273551 -0.554768 -0.499241" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0709394 0.0308436 0.001" pos="-0.225534 -0.435307 0.562721" quat="0.376857 -0.0757884 -0.183906 -0.904662" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.11337 0.0349543 0.001" pos="-0.284706 -0.365608 0.488433" quat="0.0634988 -0.217421 0.0948753 0.969378" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.119192 0.05 0.001" pos="0.113857 -0.246698 0.624626" quat="0.830973 -0.047514 -0.459225 0.310385" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.109391 0.0350338 0.001" pos="-0.124194 -0.392584 0.614813" quat="0.226847 0.0270167 -0.468489 -0.853422" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0957059 0.0295594 0.001" pos="-0.212585 -0.772418 0.680287" quat="0.570364 0.388156 -0.49801 0.525362" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.105245 0.0348384 0.001" pos="-0.0294617 -0.535446 0.726786" quat="0.798139 -0.0225577 -0.600967 0.0361052" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0772345 0.0346265 0.001" pos="-0.244451 -0.908648 0.476653" quat="0.13448 0.324294 -0.201289 -0.914457" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.107342 0.0451334 0.001" pos="-0.216208 -0.765627 0.690094" quat="0.573102 0.364934 -0.502867 0.534324" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.070024 0.0246429 0.001" pos="-0.207344 -0.432341 0.598089" quat="0.529338 -0.10716 -0.422453 -0.727909" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.0787594 0.0353972 0.001" pos="-0.222734 -0.869093 0.392212" quat="0.5214 0.474885 0.364411 -0.608137" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.108319 0.0368081 0.001" pos="0.0727869 -0.842489 0.497044" quat="0.789433 -0.0748874 0.458871 -0.400781" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.0857244 0.0308972 0.001" pos="0.051619 -0.415982 0.666373" quat="0.527977 -0.501031 -0.16222 -0.666253" material="leaf"/>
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
    <body name="avocado" pos="-0.0175381 -0.352924 0.510476" quat="0.985864 0.0437297 -0.161739 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0201155 0.0201155 0.023203" pos="0 0 -0.0068509" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0142267 0.0142267 0.0210445" pos="0 0 0.0090094" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0280539 0.00131321 0.000519486 0.0587161" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00131321 0.000519486 0.0587161 0.00525285 0.00207794 0.0893783" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00525285 0.00207794 0.0893783 0.0118189 0.00467537 0.12004" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.00429738 -0.0655504 0.501712" xyaxes="-0.999847 0.0175197 0 -0.00080971 -0.0462101 0.998931" fovy="69.4"/>
  </worldbody>
</mujoco>
