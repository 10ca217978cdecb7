<mujoco model="hard-v2-072">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.347185" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.347185 -0.0056964 -0.441651 0.564563" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0056964 -0.441651 0.564563 0.0382705 -0.413064 0.705627" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.0382705 -0.413064 0.705627 0.0611464 -0.351663 0.77031" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.0382705 -0.413064 0.705627 0.0270569 -0.362552 0.780259" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.0056964 -0.441651 0.564563 0.0345569 -0.327963 0.660542" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="0.0345569 -0.327963 0.660542 0.053269 -0.308055 0.679147" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.0345569 -0.327963 0.660542 0.0498287 -0.307748 0.678292" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.0345569 -0.327963 0.660542 0.0477306 -0.313703 0.703512" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0056964 -0.441651 0.564563 -0.00671751 -0.450621 0.703334" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.00671751 -0.450621 0.703334 0.0164023 -0.403976 0.791739" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.00671751 -0.450621 0.703334 0.00571925 -0.482889 0.797784" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.00671751 -0.450621 0.703334 -0.0494549 -0.446133 0.776365" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.347185 -0.077607 -0.544658 0.510086" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="-0.077607 -0.544658 0.510086 -0.195957 -0.584206 0.589594" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.195957 -0.584206 0.589594 -0.242394 -0.576805 0.676583" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.195957 -0.584206 0.589594 -0.282588 -0.564783 0.621333" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.195957 -0.584206 0.589594 -0.25524 -0.580621 0.69142" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="-0.077607 -0.544658 0.510086 -0.112543 -0.562444 0.626863" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="-0.112543 -0.562444 0.626863 -0.10988 -0.536247 0.717734" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.006" fromto="-0.112543 -0.562444 0.626863 -0.173564 -0.58636 0.695974" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.347185 -0.00760579 -0.623611 0.562796" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="-0.00760579 -0.623611 0.562796 -0.0854759 -0.696218 0.692898" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.0854759 -0.696218 0.692898 -0.122193 -0.69191 0.817891" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.0854759 -0.696218 0.692898 -0.0808228 -0.725152 0.818355" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="-0.00760579 -0.623611 0.562796 -0.00516111 -0.590902 0.729438" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.00516111 -0.590902 0.729438 0.0321065 -0.56975 0.82501" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.00516111 -0.590902 0.729438 0.0330444 -0.590697 0.847163" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.00516111 -0.590902 0.729438 0.0278334 -0.577464 0.838084" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.00760579 -0.623611 0.562796 -0.0722942 -0.623523 0.73111" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.0722942 -0.623523 0.73111 -0.0633407 -0.644446 0.866759" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.0722942 -0.623523 0.73111 -0.114529 -0.68108 0.834624" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.012" fromto="0.01 -0.5 0.347185 0.10324 -0.665503 0.543063" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00848528" fromto="0.10324 -0.665503 0.543063 0.208347 -0.700191 0.707641" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.208347 -0.700191 0.707641 0.281316 -0.758273 0.783924" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.208347 -0.700191 0.707641 0.290018 -0.775578 0.805157" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.208347 -0.700191 0.707641 0.286353 -0.669045 0.796229" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00848528" fromto="0.10324 -0.665503 0.543063 0.226924 -0.784464 0.593339" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="0.226924 -0.784464 0.593339 0.272594 -0.862631 0.665979" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="0.226924 -0.784464 0.593339 0.282277 -0.901998 0.648558" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.226924 -0.784464 0.593339 0.258177 -0.882233 0.674968" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.012" fromto="0.01 -0.5 0.347185 0.0884037 -0.475334 0.601924" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00848528" fromto="0.0884037 -0.475334 0.601924 0.129941 -0.378042 0.738654" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.006" fromto="0.129941 -0.378042 0.738654 0.162015 -0.368984 0.811085" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.006" fromto="0.129941 -0.378042 0.738654 0.127061 -0.353887 0.792786" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00848528" fromto="0.0884037 -0.475334 0.601924 0.090729 -0.467285 0.767139" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="0.090729 -0.467285 0.767139 0.0818521 -0.402044 0.871884" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00489898" fromto="0.090729 -0.467285 0.767139 0.11248 -0.492237 0.868753" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.00489898" fromto="0.090729 -0.467285 0.767139 0.147791 -0.449394 0.866174" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.003" fromto="0.0330273 -0.389446 0.740523 -0.0128967 -0.369581 0.720178" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.100522 0.0450245 0.001" pos="0.130715 -0.413297 0.802515" quat="0.825482 0.560811 -0.0637383 -0.00272409" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0880655 0.0285063 0.001" pos="0.171121 -0.267171 0.824266" quat="0.705512 -0.215463 -0.278472 0.615046" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0728713 0.0225422 0.001" pos="-0.143995 -0.766847 0.731225" quat="0.400782 0.01555 -0.165549 -0.900958" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0868586 0.0262355 0.001" pos="0.223426 -0.951222 0.655526" quat="0.424121 0.280663 -0.387756 -0.768762" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.056677 0.0207776 0.001" pos="0.26278 -0.839697 0.804764" quat="0.578281 0.0437647 -0.110705 -0.807106" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0532986 0.02388 0.001" pos="-0.305956 -0.515806 0.583364" quat="0.509496 -0.163417 0.256759 0.80485" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0449458 0.0175986 0.001" pos="0.0731927 -0.53215 0.831217" quat="0.463539 -0.203669 0.197283 -0.839482" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0836861 0.0274936 0.001" pos="-0.21261 -0.65498 0.724288" quat="0.730688 -0.310075 -0.132323 -0.593666" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.10838 0.0407618 0.001" pos="-0.161813 -0.583559 0.899622" quat="0.23794 0.21984 0.0577541 0.944309" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0706573 0.0251477 0.001" pos="0.0032663 -0.296065 0.753094" quat="0.40502 0.146351 0.38097 0.81817" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0854818 0.0301661 0.001" pos="0.121696 -0.361476 0.702483" quat="0.874417 -0.397718 -0.107791 -0.25612" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0703014 0.0247037 0.001" pos="0.0504263 -0.657057 0.82372" quat="0.732772 -0.40129 0.11463 -0.537467" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0585666 0.0231012 0.001" pos="0.207855 -0.315518 0.795633" quat="0.804685 -0.429574 -0.133806 0.387356" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0978656 0.0340597 0.001" pos="0.0416251 -0.407214 0.838378" quat="0.327147 -0.112002 -0.446705 -0.825158" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0721373 0.0240283 0.001" pos="-0.0516688 -0.384155 0.799205" quat="0.0679421 -0.183594 0.0692286 -0.978205" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0663169 0.0216206 0.001" pos="0.318255 -0.850144 0.70591" quat="0.928956 -0.202743 -0.308431 0.0283948" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.106399 0.0472956 0.001" pos="0.259644 -0.391383 0.744789" quat="0.961196 -0.256448 0.0906335 -0.0460664" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.113847 0.0466097 0.001" pos="0.295171 -0.892126 0.756097" quat="0.7307 0.0663644 0.17086 -0.657632" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.107913 0.0459848 0.001" pos="-0.20564 -0.685701 0.699172" quat="0.693227 -0.293958 -0.0785451 -0.653342" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.114498 0.0434387 0.001" pos="0.0626309 -0.433257 0.961421" quat="0.0138139 0.418442 0.122262 0.899871" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0523877 0.0213454 0.001" pos="0.244309 -0.92843 0.604899" quat="0.51383 0.232688 0.0636962 -0.823273" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0768701 0.0269697 0.001" pos="0.074827 -0.383562 0.826369" quat="0.57789 -0.0696235 -0.417679 0.697667" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.117898 0.0468564 0.001" pos="-0.00149369 -0.71166 0.853988" quat="0.90724 -0.302187 -0.245825 -0.158648" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.116553 0.0450466 0.001" pos="0.0041516 -0.276381 0.764091" quat="0.600484 -0.307138 -0.198172 0.711206" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0828884 0.0257784 0.001" pos="0.174245 -0.867679 0.657523" quat="0.354374 -0.174484 -0.142069 -0.907629" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0422451 0.0179159 0.001" pos="-0.00091306 -0.37486 0.729282" quat="0.667588 0.137781 0.291806 0.670964" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.10386 0.0348609 0.001" pos="-0.0354663 -0.477514 0.825192" quat="0.448013 0.268547 0.172139 0.835186" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0984424 0.0321442 0.001" pos="0.0410139 -0.610017 0.861448" quat="0.93162 -0.317955 -0.152385 0.0881362" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0510892 0.0183111 0.001" pos="0.0706345 -0.366841 0.735442" quat="0.813161 0.109768 -0.357301 -0.446157" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0976461 0.041543 0.001" pos="0.00267983 -0.313917 0.729832" quat="0.693862 0.0372979 0.192204 0.692981" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0437207 0.015 0.001" pos="0.262158 -0.696881 0.835496" quat="0.42191 -0.463523 -0.246606 -0.739137" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.115826 0.0419412 0.001" pos="0.203663 -0.24536 0.812293" quat="0.681987 -0.443098 -0.326991 0.481285" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0610754 0.024806 0.001" pos="0.301304 -0.842205 0.772426" quat="0.750357 0.156301 0.134723 -0.628" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0908571 0.0337793 0.001" pos="-0.0777062 -0.372928 0.814694" quat="0.166083 0.219972 0.13604 0.951589" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0764635 0.0233 0.001" pos="0.141764 -0.419976 0.854281" quat="0.704272 0.29048 -0.588759 -0.270157" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0528926 0.0180814 0.001" pos="0.10707 -0.346828 0.846212" quat="0.795721 -0.215387 -0.00692598 0.566029" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0570375 0.0232754 0.001" pos="-0.0280818 -0.338669 0.744154" quat="0.304359 0.00561453 0.301542 0.903552" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0877587 0.0372891 0.001" pos="-0.225259 -0.503363 0.727573" quat="0.473333 0.156265 -0.0389117 0.866039" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.104764 0.0417725 0.001" pos="0.104057 -0.661355 0.852848" quat="0.706386 -0.549002 0.159753 -0.417247" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0544524 0.0238496 0.001" pos="0.094143 -0.558997 0.874275" quat="0.560616 -0.231728 0.242091 -0.757235" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0811221 0.0364595 0.001" pos="0.169292 -0.373067 0.867116" quat="0.965143 0.122178 -0.0484451 0.22633" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0420758 0.015 0.001" pos="0.12269 -0.418652 0.908134" quat="0.913131 0.154737 -0.364313 -0.0975948" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0849688 0.0371322 0.001" pos="-0.219544 -0.69166 0.804448" quat="0.0132536 -0.0211347 0.435713 0.89974" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0997134 0.0431195 0.001" pos="0.212304 -0.986096 0.630245" quat="0.460275 -0.0334887 0.197413 -0.864901" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0792076 0.0308007 0.001" pos="-0.0382491 -0.618455 0.890866" quat="0.175678 -0.345854 0.167212 -0.906401" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.104619 0.0353962 0.001" pos="-0.0435452 -0.30048 0.789864" quat="0.497034 0.0487897 0.100241 0.860539" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0547354 0.0232047 0.001" pos="0.333274 -0.630052 0.763787" quat="0.919271 -0.0535358 0.220065 0.321941" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0771689 0.0232171 0.001" pos="-0.285611 -0.489619 0.662365" quat="0.621074 -0.157915 -0.540127 0.545521" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0692681 0.0279606 0.001" pos="-0.0557685 -0.379341 0.827594" quat="0.0498081 0.263245 0.388459 0.881658" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0583614 0.0191493 0.001" pos="-0.0414132 -0.708388 0.838582" quat="0.813242 -0.055569 -0.0037742 -0.579254" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0498827 0.0201584 0.001" pos="0.127014 -0.359087 0.860708" quat="0.918314 -0.0259178 0.0305112 0.393823" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0646783 0.0259207 0.001" pos="-0.284801 -0.636871 0.653576" quat="0.397576 0.00750374 -0.0111619 -0.917471" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.108334 0.0484727 0.001" pos="0.00909548 -0.199112 0.64549" quat="0.3777 -0.458928 -0.484481 0.641877" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0574571 0.0184022 0.001" pos="-0.0310639 -0.575834 0.815407" quat="0.83165 -0.256696 -0.322742 0.371891" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0783331 0.0326175 0.001" pos="-0.0106057 -0.574158 0.898219" quat="0.847559 -0.253286 -0.304427 0.353291" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0829136 0.0348999 0.001" pos="-0.143474 -0.443846 0.749122" quat="0.0606398 -0.127311 0.349465 0.926277" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0829988 0.0254119 0.001" pos="-0.139955 -0.476046 0.753589" quat="0.18583 0.0610453 0.320898 -0.926696" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.116458 0.0477817 0.001" pos="0.150531 -0.480744 0.938482" quat="0.861142 -0.100312 -0.389351 -0.311092" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0405024 0.0153199 0.001" pos="0.136693 -0.322797 0.818964" quat="0.554848 0.114673 -0.160865 0.808156" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0738629 0.0229023 0.001" pos="-0.146128 -0.61278 0.847617" quat="0.190843 0.129473 -0.320868 0.918618" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0701071 0.0281618 0.001" pos="-0.285217 -0.642039 0.612661" quat="0.435072 0.0147532 -0.161393 -0.88569" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.117745 0.0454398 0.001" pos="-0.2349 -0.744355 0.783414" quat="0.194117 0.0346663 -0.145869 -0.969453" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.120709 0.0471505 0.001" pos="-0.367296 -0.618952 0.647839" quat="0.112635 0.146046 -0.348049 -0.919155" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.119798 0.05 0.001" pos="0.163824 -0.374867 0.889343" quat="0.839362 -0.107652 -0.291091 0.44626" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0937942 0.0386653 0.001" pos="0.0379985 -0.618995 0.832197" quat="0.98839 0.0785113 -0.0983365 0.0851518" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0962031 0.040317 0.001" pos="-0.0882565 -0.384111 0.795528" quat="0.198541 0.18847 -0.0506412 0.960467" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0885364 0.0334732 0.001" pos="-0.24317 -0.482065 0.680898" quat="0.672218 0.0639832 -0.116526 0.72832" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0698809 0.0233357 0.001" pos="0.309408 -0.695959 0.821571" quat="0.769566 0.399885 -0.161113 0.471066" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.115545 0.0371812 0.001" pos="0.269356 -0.449805 0.823999" quat="0.930818 -0.339826 0.125097 0.0494706" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.115423 0.0462219 0.001" pos="0.25012 -0.52275 0.84543" quat="0.949531 -0.123899 0.0749789 -0.278242" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.124837 0.05 0.001" pos="0.127577 -0.671958 0.845109" quat="0.929852 0.0541573 -0.0862626 -0.353556" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.119711 0.05 0.001" pos="0.211414 -0.90252 0.737146" quat="0.540613 -0.200886 -0.565671 -0.589406" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0618703 0.0273603 0.001" pos="-0.0201515 -0.533534 0.834661" quat="0.43361 0.255527 -0.00907676 0.864064" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.046618 0.0180639 0.001" pos="0.0421097 -0.396907 0.710969" quat="0.89912 0.197298 0.211057 0.328803" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0449919 0.0168381 0.001" pos="-0.229169 -0.537525 0.639847" quat="0.491985 0.412723 -0.0700519 0.76335" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.120517 0.0454318 0.001" pos="-0.0281378 -0.706242 0.854617" quat="0.564423 -0.106436 -0.20292 -0.793046" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.117472 0.0364092 0.001" pos="0.0247329 -0.683087 0.890158" quat="0.688206 -0.0771353 -0.311999 -0.650445" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.057047 0.0256293 0.001" pos="-0.0128438 -0.708756 0.788595" quat="0.957256 -0.259879 -0.126848 0.00577503" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0615183 0.0252597 0.001" pos="-0.106937 -0.619252 0.798503" quat="0.688262 -0.228172 -0.373371 0.578642" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0950109 0.0354823 0.001" pos="-0.0748347 -0.35114 0.792203" quat="0.33729 0.00397671 -0.318369 0.885924" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.11384 0.0408808 0.001" pos="0.032218 -0.244372 0.733027" quat="0.668695 -0.264234 -0.0306649 0.694324" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.119079 0.0489641 0.001" pos="-0.153474 -0.714156 0.724114" quat="0.744066 0.0925929 -0.237239 -0.617665" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0780782 0.0340178 0.001" pos="0.238208 -0.9676 0.607426" quat="0.499515 0.203155 0.0453626 -0.840925" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.106919 0.0424124 0.001" pos="-0.349183 -0.619147 0.630771" quat="0.182948 0.0761908 0.257228 -0.945811" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0477663 0.0170935 0.001" pos="0.249686 -0.935903 0.64355" quat="0.649385 0.103257 0.273798 -0.701906" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.111774 0.0430197 0.001" pos="-0.290536 -0.447174 0.618634" quat="0.42147 0.447204 0.548146 0.567369" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0904391 0.0405056 0.001" pos="-0.0180241 -0.275626 0.743274" quat="0.519244 -0.121374 0.117898 0.837708" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0729081 0.0284416 0.001" pos="0.0178559 -0.470922 0.85328" quat="0.206737 -0.249743 -0.117504 -0.938659" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.090265 0.0307073 0.001" pos="-0.102478 -0.743842 0.73861" quat="0.633619 -0.16082 0.38295 -0.652697" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0571244 0.0241023 0.001" pos="0.301472 -0.913995 0.624672" quat="0.774402 0.319486 0.149901 -0.525129" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.066792 0.0209373 0.001" pos="-0.156566 -0.750231 0.836351" quat="0.148444 -0.122222 0.0651333 -0.979175" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0587789 0.0180172 0.001" pos="-0.0540479 -0.716233 0.83963" quat="0.923055 -0.0740291 -0.147954 -0.347272" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0649445 0.0199282 0.001" pos="-0.00487189 -0.711359 0.785803" quat="0.988626 -0.0969508 -0.114953 0.00202685" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0869161 0.026353 0.001" pos="0.0514658 -0.475009 0.804049" quat="0.784944 0.105456 0.106309 0.601199" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0831952 0.0304121 0.001" pos="0.182607 -0.536656 0.888153" quat="0.822137 -0.132664 -0.0820445 -0.547503" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0545865 0.0170871 0.001" pos="-0.162478 -0.640605 0.864706" quat="0.338899 0.201547 -0.0941558 0.914145" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0523251 0.0211126 0.001" pos="0.000257681 -0.513423 0.8163" quat="0.535931 0.212848 0.111687 0.809321" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0690785 0.0268496 0.001" pos="0.233881 -0.970009 0.638479" quat="0.406311 0.217044 -0.29891 -0.835737" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0729189 0.0260499 0.001" pos="-0.0469189 -0.59785 0.705054" quat="0.830015 -0.421112 -0.0678658 -0.359352" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.116771 0.05 0.001" pos="0.256238 -0.722379 0.911376" quat="0.488071 -0.394582 -0.353421 -0.693675" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0915183 0.0370967 0.001" pos="-0.160729 -0.634859 0.698787" quat="0.514779 -0.0802201 -0.378928 -0.764841" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.112718 0.0445546 0.001" pos="0.12755 -0.357275 0.766568" quat="0.737775 -0.510289 -0.194732 -0.396702" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0947812 0.0331144 0.001" pos="0.261232 -0.715105 0.872107" quat="0.544197 0.433715 -0.418209 0.583817" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0599083 0.0239129 0.001" pos="-0.284229 -0.638279 0.653105" quat="0.414813 0.0124067 0.033334 -0.909211" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0981937 0.0326276 0.001" pos="0.251495 -0.681298 0.844464" quat="0.741543 -0.0166863 -0.622656 0.249269" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0852672 0.0372066 0.001" pos="-0.0796926 -0.554623 0.908207" quat="0.607205 0.22307 -0.0611434 0.760134" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0520762 0.0182551 0.001" pos="0.0266177 -0.452039 0.836944" quat="0.201777 -0.0930767 -0.647498 -0.728951" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0555938 0.0244558 0.001" pos="0.15469 -0.43851 0.866479" quat="0.913418 0.0177821 -0.157588 0.374856" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0458994 0.0197534 0.001" pos="-0.0678286 -0.721038 0.814" quat="0.77856 -0.504511 -0.100587 -0.359437" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0411644 0.0183849 0.001" pos="-0.0225052 -0.364321 0.798182" quat="0.389477 0.0607119 -0.021228 0.918788" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0474082 0.018207 0.001" pos="-0.286078 -0.526367 0.690831" quat="0.497963 0.0704881 0.130423 0.854432" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0653719 0.0241292 0.001" pos="0.0415735 -0.527906 0.840716" quat="0.343615 -0.0951888 -0.165561 -0.919487" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0472999 0.0181265 0.001" pos="0.0419989 -0.461706 0.789407" quat="0.882554 -0.0555289 -0.287319 -0.368052" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0993964 -0.33311 0.3" quat="0.96427 0 0 -0.264923" material="board"/>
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
    <body name="avocado" pos="0.0106036 -0.37311 0.595937" quat="0.99846 0.0503903 -0.023201 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0220327 0.0220327 0.0371942" pos="0 0 -0.00245209" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0202827 0.0202827 0.0364216" pos="0 0 0.00322466" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0376463 -0.00196968 0.00178537 0.0665008" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00196968 0.00178537 0.0665008 -0.00787872 0.00714147 0.0953553" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00787872 0.00714147 0.0953553 -0.0177271 0.0160683 0.12421" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0615004 0.0108035 0.593656" xyaxes="-0.985989 0.166813 0 -0.00107863 -0.00637552 0.999979" fovy="69.4"/>
  </worldbody>
</mujoco>
