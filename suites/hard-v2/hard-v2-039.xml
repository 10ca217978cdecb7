<mujoco model="hard-v2-039">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.277515" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.277515 0.0599224 -0.448666 0.511196" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0599224 -0.448666 0.511196 0.153738 -0.385378 0.615998" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.153738 -0.385378 0.615998 0.190767 -0.315051 0.647197" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.153738 -0.385378 0.615998 0.211138 -0.318418 0.641018" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.0599224 -0.448666 0.511196 0.136887 -0.317958 0.627795" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.136887 -0.317958 0.627795 0.156563 -0.309878 0.653536" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.136887 -0.317958 0.627795 0.144559 -0.303908 0.629781" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="0.0599224 -0.448666 0.511196 0.00876874 -0.417505 0.672711" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.00876874 -0.417505 0.672711 -0.0501562 -0.413139 0.774944" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.00876874 -0.417505 0.672711 -0.0626694 -0.424225 0.766998" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.012" fromto="0.01 -0.5 0.277515 -0.0737324 -0.479671 0.512144" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.0069282" fromto="-0.0737324 -0.479671 0.512144 -0.150861 -0.36184 0.61092" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="-0.150861 -0.36184 0.61092 -0.179396 -0.312303 0.618607" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.150861 -0.36184 0.61092 -0.166436 -0.311017 0.628454" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="-0.0737324 -0.479671 0.512144 -0.0815857 -0.349206 0.65111" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.0815857 -0.349206 0.65111 -0.0624021 -0.305853 0.677492" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.0815857 -0.349206 0.65111 -0.0969905 -0.307769 0.670612" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.0737324 -0.479671 0.512144 -0.134714 -0.501012 0.661381" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.134714 -0.501012 0.661381 -0.146721 -0.469401 0.756052" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.134714 -0.501012 0.661381 -0.141722 -0.474433 0.767016" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.277515 -0.0582634 -0.566146 0.464713" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="-0.0582634 -0.566146 0.464713 -0.177751 -0.544364 0.560148" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.177751 -0.544364 0.560148 -0.231796 -0.558114 0.639932" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.177751 -0.544364 0.560148 -0.232293 -0.479126 0.63406" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.177751 -0.544364 0.560148 -0.243336 -0.473676 0.629833" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="-0.0582634 -0.566146 0.464713 -0.172262 -0.522871 0.565083" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="-0.172262 -0.522871 0.565083 -0.257327 -0.527698 0.654804" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.006" fromto="-0.172262 -0.522871 0.565083 -0.270481 -0.524053 0.641135" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.277515 0.0300046 -0.648279 0.495807" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00848528" fromto="0.0300046 -0.648279 0.495807 -0.0102791 -0.720937 0.656837" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.006" fromto="-0.0102791 -0.720937 0.656837 -0.0769243 -0.768167 0.729514" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.006" fromto="-0.0102791 -0.720937 0.656837 -0.0624932 -0.715631 0.779153" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00848528" fromto="0.0300046 -0.648279 0.495807 0.0304977 -0.690946 0.698946" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.0304977 -0.690946 0.698946 -0.0325898 -0.705217 0.827893" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.0304977 -0.690946 0.698946 -0.0205332 -0.734066 0.811426" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.0304977 -0.690946 0.698946 0.0950593 -0.707524 0.82305" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.012" fromto="0.01 -0.5 0.277515 0.133583 -0.581125 0.491595" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00848528" fromto="0.133583 -0.581125 0.491595 0.291469 -0.650231 0.578957" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="0.291469 -0.650231 0.578957 0.372945 -0.674827 0.67786" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.291469 -0.650231 0.578957 0.415013 -0.656345 0.6119" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="0.291469 -0.650231 0.578957 0.352802 -0.737264 0.648169" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00848528" fromto="0.133583 -0.581125 0.491595 0.307458 -0.654988 0.563068" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="0.307458 -0.654988 0.563068 0.404176 -0.640811 0.639045" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="0.307458 -0.654988 0.563068 0.400275 -0.6791 0.692956" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="0.307458 -0.654988 0.563068 0.424584 -0.627184 0.607874" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.003" fromto="-0.00814986 -0.419096 0.695041 -0.0253693 -0.404997 0.682999" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.08892 0.0305212 0.001" pos="-0.0523471 -0.496924 0.773251" quat="0.87526 -0.411167 -0.180858 -0.179311" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.107609 0.0425839 0.001" pos="0.000357876 -0.767359 0.808286" quat="0.832693 0.0245252 -0.54692 -0.0830692" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0626586 0.0231601 0.001" pos="-0.130589 -0.717889 0.751401" quat="0.348757 0.149447 -0.0408605 0.924319" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.04465 0.015 0.001" pos="0.421552 -0.641498 0.668662" quat="0.952452 0.0165513 0.0860138 0.291827" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0909628 0.0372534 0.001" pos="-0.236289 -0.48469 0.734986" quat="0.623763 -0.379699 -0.543393 -0.414092" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0443305 0.015 0.001" pos="0.373175 -0.723014 0.643269" quat="0.801434 -0.196769 0.220189 -0.520098" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.121515 0.0420684 0.001" pos="0.167884 -0.593773 0.842888" quat="0.874712 0.0400917 -0.0611051 0.479102" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.124186 0.0372827 0.001" pos="0.495629 -0.587076 0.666572" quat="0.827468 -0.44395 -0.123905 0.320707" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0917515 0.0396462 0.001" pos="-0.345443 -0.483044 0.61434" quat="0.29472 -0.0205735 0.590652 0.750898" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.066493 0.020617 0.001" pos="-0.230386 -0.299427 0.55833" quat="0.270851 -0.318823 0.384971 0.822672" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0953362 0.0359343 0.001" pos="-0.0650528 -0.736584 0.834565" quat="0.634216 0.389316 -0.444562 0.498566" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.101254 0.0310625 0.001" pos="0.421677 -0.560481 0.68937" quat="0.730604 0.21226 -0.373359 0.530817" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0473597 0.0176116 0.001" pos="-0.0248551 -0.287199 0.635236" quat="0.903033 -0.144578 0.273716 0.297838" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.09158 0.0401385 0.001" pos="-0.265473 -0.627937 0.646972" quat="0.560356 0.220204 -0.394191 -0.694352" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.11568 0.0454583 0.001" pos="0.0132828 -0.331794 0.853715" quat="0.858072 -0.0325212 -0.375345 0.348958" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0812532 0.0268297 0.001" pos="0.437238 -0.664072 0.610574" quat="0.978445 0.0369771 0.202876 0.0109454" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0470969 0.0201732 0.001" pos="-0.129899 -0.428987 0.702738" quat="0.747066 0.052155 0.045417 0.661143" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.059248 0.0185974 0.001" pos="0.340044 -0.671425 0.66519" quat="0.615763 -0.260833 -0.564621 -0.48374" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0420439 0.0153351 0.001" pos="0.348409 -0.734655 0.58032" quat="0.821484 0.180592 0.285026 -0.459685" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0672194 0.028718 0.001" pos="0.48243 -0.652335 0.555136" quat="0.914634 -0.123379 0.366538 -0.117783" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0567694 0.0214231 0.001" pos="-0.112062 -0.713565 0.701024" quat="0.247978 0.0531177 0.165128 0.95311" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0675527 0.0207999 0.001" pos="-0.0728338 -0.757756 0.750801" quat="0.165933 0.225993 -0.378344 -0.882184" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0745037 0.0224742 0.001" pos="0.0277865 -0.768144 0.813691" quat="0.488097 -0.193711 -0.157946 -0.836236" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0781877 0.029983 0.001" pos="0.316086 -0.665436 0.722908" quat="0.0683337 0.481665 -0.0729074 0.87064" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0665846 0.0280222 0.001" pos="-0.075969 -0.428079 0.780578" quat="0.946007 0.0896985 -0.0588562 0.305876" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.123168 0.0485841 0.001" pos="-0.139629 -0.321447 0.731454" quat="0.399351 0.0674766 0.27927 0.870617" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0771509 0.0342064 0.001" pos="-0.133367 -0.72559 0.718331" quat="0.0361029 0.0823976 -0.0887585 -0.991982" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.11664 0.0359731 0.001" pos="0.0206243 -0.658628 0.911147" quat="0.718318 0.374627 -0.250987 0.529792" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0452419 0.015 0.001" pos="-0.300447 -0.546101 0.597097" quat="0.222201 0.255659 0.0916639 -0.93641" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.117959 0.0401698 0.001" pos="-0.333795 -0.543078 0.6891" quat="0.279747 -0.238808 -0.100755 -0.924425" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0723423 0.0222154 0.001" pos="0.406269 -0.765383 0.705124" quat="0.514421 -0.519312 0.413001 -0.543246" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0794132 0.0251304 0.001" pos="0.423079 -0.740055 0.63721" quat="0.886747 -0.147139 0.244932 -0.363371" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0439035 0.0173837 0.001" pos="-0.0672907 -0.279307 0.633997" quat="0.827285 -0.107605 0.224281 0.503704" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0555525 0.0184887 0.001" pos="-0.153406 -0.536223 0.795989" quat="0.642016 0.0498759 -0.428453 -0.633842" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0684687 0.0303017 0.001" pos="-0.248824 -0.592146 0.666956" quat="0.68001 -0.0205924 -0.398878 -0.614865" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.11563 0.0415222 0.001" pos="-0.0446783 -0.614103 0.833881" quat="0.452799 0.353266 0.0681479 0.815801" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.115138 0.0407664 0.001" pos="-0.196321 -0.444006 0.747082" quat="0.702212 -0.43107 -0.541357 -0.167363" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.089353 0.0337951 0.001" pos="-0.0647105 -0.312097 0.796583" quat="0.654048 0.0498527 -0.101519 0.74795" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.122199 0.0470221 0.001" pos="0.0804622 -0.263363 0.65535" quat="0.447822 -0.00872675 -0.275971 0.850423" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0994096 0.0387436 0.001" pos="0.0259189 -0.785098 0.883875" quat="0.819718 0.281847 -0.407863 -0.286832" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0784302 0.0259083 0.001" pos="0.445425 -0.565382 0.608322" quat="0.867519 0.008316 0.165123 0.469122" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0797268 0.0266511 0.001" pos="-0.0923536 -0.306875 0.757544" quat="0.456564 0.417113 -0.476974 0.624549" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.08602 0.0315814 0.001" pos="0.0120247 -0.436108 0.851174" quat="0.87328 0.212478 -0.437807 -0.0236585" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0486243 0.0206785 0.001" pos="-0.0328819 -0.453729 0.813708" quat="0.784155 -0.327984 -0.309301 -0.426451" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0441695 0.0170541 0.001" pos="-0.10587 -0.497149 0.788645" quat="0.897108 0.200988 -0.348093 -0.183389" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.118056 0.0365443 0.001" pos="0.0261924 -0.63063 0.864736" quat="0.774435 -0.0206341 -0.484147 0.406727" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0536767 0.0219079 0.001" pos="-0.114058 -0.420964 0.727737" quat="0.821006 0.0849885 0.0369321 0.56335" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0798686 0.0265135 0.001" pos="-0.111806 -0.702738 0.78301" quat="0.493125 0.20527 -0.313085 0.785283" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0701063 0.0285178 0.001" pos="-0.0556861 -0.664977 0.838928" quat="0.505672 0.104784 -0.267757 0.813402" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0938615 0.034127 0.001" pos="0.0200694 -0.403 0.857505" quat="0.896405 -0.137855 -0.421059 -0.0128043" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.103616 0.0407292 0.001" pos="-0.142879 -0.46345 0.729307" quat="0.141272 0.192393 -0.450546 -0.860253" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.101254 0.0375986 0.001" pos="-0.0903141 -0.817173 0.711034" quat="0.4511 0.179744 -0.409009 -0.772601" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.113806 0.0448422 0.001" pos="-0.206268 -0.389403 0.547332" quat="0.6936 0.188932 0.418247 0.555242" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.083537 0.0317795 0.001" pos="0.335111 -0.611338 0.714993" quat="0.515397 0.308281 -0.290989 0.744751" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.111624 0.0353128 0.001" pos="-0.00363046 -0.303429 0.793483" quat="0.773273 -0.0579 -0.320321 0.544143" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0607288 0.0269733 0.001" pos="0.162571 -0.697511 0.795456" quat="0.934439 0.335083 0.119387 0.0170242" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.05576 0.0237918 0.001" pos="-0.277708 -0.609072 0.622544" quat="0.401624 0.119482 0.0360199 -0.907262" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0808626 0.0264366 0.001" pos="0.281739 -0.359475 0.610938" quat="0.985011 -0.10516 0.11683 -0.0710268" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0661693 0.0287676 0.001" pos="0.344426 -0.72948 0.724627" quat="0.132376 0.675154 -0.121697 0.715426" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0540263 0.0207697 0.001" pos="-0.0380387 -0.783913 0.733679" quat="0.658012 0.190314 -0.413227 -0.600037" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0755776 0.0257542 0.001" pos="-0.263814 -0.449895 0.603689" quat="0.445915 -0.158194 -0.236733 0.848582" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0588852 0.0198788 0.001" pos="0.334466 -0.804599 0.624233" quat="0.606676 0.0944228 0.144258 -0.776027" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0652685 0.0235177 0.001" pos="-0.316535 -0.478095 0.632965" quat="0.322852 -0.164184 -0.0519079 0.930653" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0912899 0.0390532 0.001" pos="-0.166523 -0.412254 0.68185" quat="0.896051 -0.0162808 -0.266733 0.354516" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.103582 0.0340161 0.001" pos="0.00725165 -0.713806 0.896847" quat="0.234777 -0.317182 -0.476841 -0.785429" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.05512 0.0241219 0.001" pos="-0.0524266 -0.649574 0.79541" quat="0.743803 0.0510391 -0.16166 0.646543" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.101332 0.0308364 0.001" pos="-0.15486 -0.251768 0.529469" quat="0.730898 0.182224 0.585066 0.300467" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0654974 0.0294697 0.001" pos="-0.294099 -0.599092 0.658202" quat="0.566346 -0.180429 0.0680901 -0.801288" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0723342 0.022103 0.001" pos="-0.246205 -0.636963 0.615096" quat="0.574926 0.0778703 -0.0703226 -0.81145" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.102449 0.0341321 0.001" pos="-0.162061 -0.248899 0.704138" quat="0.697285 0.230007 -0.342186 0.586344" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0853165 0.0366712 0.001" pos="0.415049 -0.64452 0.515552" quat="0.844904 0.283518 0.443281 -0.0962147" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0901224 0.0379769 0.001" pos="-0.107521 -0.760497 0.765469" quat="0.159806 0.134305 -0.0419875 -0.977068" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0812868 0.0267024 0.001" pos="0.437195 -0.707542 0.683743" quat="0.945875 0.208712 -0.151899 0.196688" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.112866 0.0456478 0.001" pos="0.0175923 -0.667359 0.916514" quat="0.265819 0.355554 -0.209602 0.8712" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0435814 0.015 0.001" pos="-0.0391281 -0.391097 0.806435" quat="0.815593 -0.065128 -0.487957 0.304081" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0926976 0.0289409 0.001" pos="-0.226175 -0.496931 0.722265" quat="0.749355 0.11184 -0.600542 0.255554" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0607092 0.0237474 0.001" pos="-0.00754939 -0.805581 0.800418" quat="0.728093 -0.163672 0.157901 -0.646653" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0837184 0.0315269 0.001" pos="-0.0414725 -0.611799 0.841529" quat="0.615469 0.169365 -0.0588326 0.767497" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0753268 0.0311745 0.001" pos="-0.0880956 -0.347374 0.732266" quat="0.454522 -0.100723 -0.182757 0.865947" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0577433 0.0219464 0.001" pos="0.302413 -0.781843 0.645465" quat="0.469235 -0.102314 0.0454422 -0.875949" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0808798 0.033161 0.001" pos="0.393252 -0.764252 0.650846" quat="0.716719 0.327991 -0.257648 -0.558885" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0662837 0.0243014 0.001" pos="-0.133264 -0.803758 0.684372" quat="0.316301 0.205078 0.263036 -0.888093" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.102478 0.0350491 0.001" pos="0.123018 -0.598568 0.806426" quat="0.839791 -0.081376 -0.177427 0.506605" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.100064 0.0444435 0.001" pos="-0.197963 -0.25814 0.714153" quat="0.466615 0.434804 -0.205295 0.742341" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.120332 0.0375496 0.001" pos="0.492647 -0.656399 0.545275" quat="0.944604 0.14106 0.282389 -0.0899014" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.100419 0.0381588 0.001" pos="-0.137647 -0.764572 0.63263" quat="0.231377 0.143247 0.563152 -0.78026" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0691042 0.0252013 0.001" pos="0.219732 -0.351437 0.559308" quat="0.886757 -0.173813 0.377742 0.201895" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0844402 0.0277353 0.001" pos="0.0240232 -0.675405 0.876454" quat="0.145145 0.415411 0.0439769 0.896902" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.103423 0.0382564 0.001" pos="0.022987 -0.767818 0.895122" quat="0.426097 -0.118922 -0.507843 -0.739185" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0503542 0.0170844 0.001" pos="-0.185958 -0.558461 0.680812" quat="0.845814 0.262306 -0.449733 0.116338" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0578212 0.0221179 0.001" pos="-0.207024 -0.418438 0.612684" quat="0.813521 0.0411961 0.0618795 0.576764" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0448741 0.0174463 0.001" pos="-0.0343032 -0.410122 0.817806" quat="0.858051 0.0251026 -0.49004 0.151587" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0507217 0.0208998 0.001" pos="0.215854 -0.321159 0.577638" quat="0.760679 -0.381808 0.315111 0.419876" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.112985 0.0472548 0.001" pos="-0.162195 -0.492922 0.726586" quat="0.244561 0.216711 -0.19727 -0.924289" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0934806 0.0309579 0.001" pos="-0.25227 -0.530033 0.747908" quat="0.697413 -0.31233 -0.57303 -0.296143" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0604338 0.0212854 0.001" pos="0.199768 -0.289269 0.581585" quat="0.778902 -0.149657 0.394018 0.464397" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.114257 0.0366265 0.001" pos="0.356834 -0.592968 0.776586" quat="0.654081 0.0992806 -0.498897 0.559841" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0614311 0.0256336 0.001" pos="-0.198744 -0.410546 0.637655" quat="0.846197 -0.0585109 -0.0641436 0.52575" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0897799 0.0374015 0.001" pos="-0.0737284 -0.611545 0.850518" quat="0.5508 -0.0176054 -0.221725 0.804455" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0632599 0.0275754 0.001" pos="-0.245271 -0.327403 0.595209" quat="-0.00702039 -0.134428 -0.121555 0.983415" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0809639 0.0320184 0.001" pos="0.472618 -0.572942 0.544948" quat="0.865194 -0.0413118 0.362525 0.34396" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0622715 0.0233338 0.001" pos="0.446651 -0.670549 0.659818" quat="0.744899 -0.404516 -0.230629 -0.477811" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0995303 0.0352234 0.001" pos="-0.334386 -0.466238 0.567699" quat="0.0928677 -0.229955 0.0571602 0.967072" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0703663 0.0221136 0.001" pos="-0.304917 -0.511888 0.587595" quat="0.102565 -0.225517 0.0691117 0.966357" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.07877 0.0287895 0.001" pos="-0.321858 -0.506149 0.640441" quat="0.14246 0.0461333 -0.512632 -0.84545" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0526736 0.0203135 0.001" pos="-0.281673 -0.517686 0.593367" quat="0.118979 0.0248776 0.260541 -0.95778" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.10421 0.0462094 0.001" pos="0.192886 -0.758087 0.784144" quat="0.904625 0.340665 0.0335795 -0.253917" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0952098 0.037615 0.001" pos="-0.250401 -0.577405 0.663737" quat="0.385805 -0.324598 -0.221485 -0.834707" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0432009 0.0167215 0.001" pos="-0.270643 -0.566345 0.681118" quat="0.660058 -0.25086 -0.271927 -0.653796" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.102121 0.0390109 0.001" pos="-0.124437 -0.792914 0.626542" quat="0.20731 0.306589 -0.0896213 -0.924659" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0582007 0.024883 0.001" pos="0.221208 -0.270645 0.586478" quat="0.746897 -0.104539 0.429223 0.496975" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0586063 0.0247228 0.001" pos="0.412128 -0.69082 0.578459" quat="0.932141 0.0444519 0.159131 -0.322202" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0583864 0.0234195 0.001" pos="-0.266301 -0.547035 0.5543" quat="0.266093 0.196802 0.358801 -0.872769" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.10411 0.0390148 0.001" pos="0.220281 -0.299982 0.53911" quat="0.846012 -0.0849087 0.403782 0.337661" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0566824 0.0239271 0.001" pos="0.213754 -0.346064 0.636611" quat="0.964014 -0.0651488 0.09172 -0.240872" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0803688 0.0244463 0.001" pos="-0.249066 -0.431512 0.556232" quat="0.402707 -0.377512 -0.12143 0.824964" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0993637 0.0326905 0.001" pos="0.0299495 -0.778885 0.790661" quat="0.848684 0.276052 -0.414484 -0.178141" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0841124 0.0319608 0.001" pos="-0.030419 -0.240442 0.610291" quat="0.791056 -0.189055 0.310722 0.491874" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.09886 0.0318051 0.001" pos="0.369106 -0.828935 0.582635" quat="0.744583 0.131126 0.28253 -0.590406" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.044443 0.015 0.001" pos="0.262745 -0.325668 0.615364" quat="0.970756 0.104657 0.206965 -0.0620162" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0935164 0.0350429 0.001" pos="-0.0857294 -0.318101 0.749698" quat="0.517308 -0.0210716 -0.0381585 0.854689" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0568722 0.023075 0.001" pos="0.409935 -0.713264 0.684577" quat="0.624176 0.712646 -0.0435773 0.317239" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.100473 0.0375528 0.001" pos="-0.298741 -0.408088 0.571832" quat="0.305296 -0.345072 -0.112493 0.880378" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0494798 0.0180226 0.001" pos="0.152289 -0.693726 0.801382" quat="0.87391 -0.465813 0.0401688 0.132989" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.121974 0.05 0.001" pos="-0.0594812 -0.541491 0.83307" quat="0.900169 -0.0895915 -0.281551 -0.319999" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0497232 0.0205788 0.001" pos="0.182476 -0.350302 0.689641" quat="0.622687 0.479115 -0.428926 0.445795" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.110291 0.0439576 0.001" pos="0.347108 -0.633992 0.797054" quat="0.195929 0.499436 0.0295683 0.843386" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0476786 0.020738 0.001" pos="-0.212841 -0.499042 0.64009" quat="0.428868 0.540693 0.25077 0.678851" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0891218 0.0286693 0.001" pos="-0.347863 -0.52164 0.575038" quat="0.134592 -0.272974 0.388044 0.869938" material="leaf"/>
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
    <body name="avocado" pos="-0.00955167 -0.371755 0.591632" quat="0.991309 0.109659 -0.0726671 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0197365 0.0197365 0.0228418" pos="0 0 -0.00209663" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0176055 0.0176055 0.0221812" pos="0 0 0.00275721" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0229384 -0.000217496 -0.00136966 0.0478626" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000217496 -0.00136966 0.0478626 -0.000869984 -0.00547865 0.0727868" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.000869984 -0.00547865 0.0727868 -0.00195746 -0.012327 0.097711" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.00824757 -0.0918332 0.566574" xyaxes="-0.996886 0.078854 0 0.010232 0.129354 0.991546" fovy="69.4"/>
  </worldbody>
</mujoco>
