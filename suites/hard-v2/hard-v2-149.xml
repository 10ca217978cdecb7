<mujoco model="hard-v2-149">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.286628" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.286628 0.0549125 -0.49435 0.498687" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0549125 -0.49435 0.498687 0.0830988 -0.390501 0.623878" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.0830988 -0.390501 0.623878 0.124129 -0.348481 0.668863" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.0830988 -0.390501 0.623878 0.100497 -0.370508 0.725079" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.0549125 -0.49435 0.498687 0.0558044 -0.527488 0.667414" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.0558044 -0.527488 0.667414 0.0975765 -0.493894 0.759571" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.0558044 -0.527488 0.667414 0.0844102 -0.550433 0.767817" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="0.0549125 -0.49435 0.498687 0.0146134 -0.493765 0.639504" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.0146134 -0.493765 0.639504 0.0189727 -0.431659 0.732938" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.0146134 -0.493765 0.639504 -0.0235908 -0.521352 0.729275" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.012" fromto="0.01 -0.5 0.286628 -0.050485 -0.473103 0.455813" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.0069282" fromto="-0.050485 -0.473103 0.455813 -0.0533213 -0.401827 0.539882" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.0533213 -0.401827 0.539882 -0.0866154 -0.336703 0.581339" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="-0.0533213 -0.401827 0.539882 -0.0311407 -0.34756 0.603423" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.0533213 -0.401827 0.539882 -0.0567221 -0.322721 0.573814" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="-0.050485 -0.473103 0.455813 -0.0811829 -0.385532 0.544074" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.0811829 -0.385532 0.544074 -0.108059 -0.327414 0.571679" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.0811829 -0.385532 0.544074 -0.0945976 -0.324721 0.560624" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.0811829 -0.385532 0.544074 -0.128546 -0.353786 0.628467" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="-0.050485 -0.473103 0.455813 -0.16 -0.45471 0.532519" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.16 -0.45471 0.532519 -0.198915 -0.424766 0.613838" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.16 -0.45471 0.532519 -0.201614 -0.404902 0.592694" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.16 -0.45471 0.532519 -0.235529 -0.424756 0.535992" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.286628 -0.0821989 -0.566109 0.449891" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="-0.0821989 -0.566109 0.449891 -0.192247 -0.515841 0.539927" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.192247 -0.515841 0.539927 -0.255865 -0.433428 0.573877" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.192247 -0.515841 0.539927 -0.241211 -0.502916 0.623415" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.192247 -0.515841 0.539927 -0.257824 -0.44043 0.595751" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.0821989 -0.566109 0.449891 -0.198673 -0.557441 0.490217" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.198673 -0.557441 0.490217 -0.266895 -0.51599 0.524076" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.198673 -0.557441 0.490217 -0.263383 -0.515025 0.508667" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="-0.0821989 -0.566109 0.449891 -0.0794798 -0.553487 0.584188" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="-0.0794798 -0.553487 0.584188 -0.136283 -0.523681 0.667232" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="-0.0794798 -0.553487 0.584188 -0.0749851 -0.501597 0.651199" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="-0.0794798 -0.553487 0.584188 -0.119047 -0.566141 0.654485" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.012" fromto="0.01 -0.5 0.286628 0.030629 -0.621119 0.495446" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00848528" fromto="0.030629 -0.621119 0.495446 0.00914092 -0.578825 0.644012" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="0.00914092 -0.578825 0.644012 -0.0438927 -0.569406 0.736466" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="0.00914092 -0.578825 0.644012 0.0415805 -0.564699 0.73657" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.00914092 -0.578825 0.644012 0.0261168 -0.579446 0.751365" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00848528" fromto="0.030629 -0.621119 0.495446 0.0329733 -0.554519 0.66421" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.006" fromto="0.0329733 -0.554519 0.66421 0.0906832 -0.536105 0.764732" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.006" fromto="0.0329733 -0.554519 0.66421 -0.00564317 -0.542448 0.789953" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.012" fromto="0.01 -0.5 0.286628 0.0816649 -0.562513 0.519595" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00848528" fromto="0.0816649 -0.562513 0.519595 0.195089 -0.536588 0.63909" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="0.195089 -0.536588 0.63909 0.283894 -0.486101 0.67392" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00489898" fromto="0.195089 -0.536588 0.63909 0.215644 -0.508174 0.737837" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.00489898" fromto="0.195089 -0.536588 0.63909 0.274888 -0.472311 0.712192" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.00848528" fromto="0.0816649 -0.562513 0.519595 0.0809344 -0.486045 0.703302" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.006" fromto="0.0809344 -0.486045 0.703302 0.106098 -0.407825 0.788254" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.006" fromto="0.0809344 -0.486045 0.703302 0.125713 -0.413691 0.792239" material="bark"/>
    <geom name="branch_51" type="capsule" size="0.003" fromto="0.0174726 -0.453031 0.700786 -0.0351317 -0.388328 0.660232" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0753444 0.0272951 0.001" pos="-0.0350265 -0.514898 0.742141" quat="0.443843 -0.0322783 -0.459901 0.768409" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.115518 0.05 0.001" pos="0.0575834 -0.445138 0.695331" quat="0.744762 0.259968 0.183389 0.586612" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.05362 0.0193468 0.001" pos="0.0738034 -0.309871 0.648041" quat="0.502356 -0.234974 -0.415544 0.720936" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.111737 0.0437023 0.001" pos="0.0346539 -0.677151 0.79461" quat="0.66872 -0.159645 -0.174107 -0.704992" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.12107 0.0410262 0.001" pos="-0.334431 -0.503271 0.564687" quat="0.278435 -0.129321 0.0555891 -0.950084" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.100629 0.0413698 0.001" pos="-0.284245 -0.411912 0.682575" quat="0.222703 0.567756 -0.130568 0.78167" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0725234 0.0260352 0.001" pos="-0.31983 -0.537762 0.608123" quat="0.192138 0.109171 -0.11375 -0.96862" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.059589 0.0213775 0.001" pos="-0.224262 -0.419039 0.651031" quat="0.808649 -0.105732 -0.546267 0.191048" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0646319 0.0234396 0.001" pos="-0.0791976 -0.42818 0.620646" quat="0.513982 -0.457573 -0.237205 0.685699" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0928874 0.0382022 0.001" pos="-0.0825651 -0.425065 0.756751" quat="0.108056 0.142151 -0.26019 0.948904" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.107997 0.0402771 0.001" pos="-0.050804 -0.372075 0.64699" quat="0.476229 -0.0335165 0.15206 0.865425" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0488118 0.0199218 0.001" pos="-0.130698 -0.36675 0.601756" quat="0.0711314 -0.271073 0.0684928 -0.95748" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0940299 0.0343556 0.001" pos="0.174787 -0.305577 0.683246" quat="0.928456 -0.100317 -0.0286479 0.356489" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0479406 0.0212101 0.001" pos="0.0433783 -0.368014 0.750666" quat="-0.0757113 0.205092 0.428824 0.876536" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0847975 0.0346474 0.001" pos="0.101572 -0.466383 0.764298" quat="0.915073 -0.28428 -0.214525 -0.189225" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.108027 0.0430289 0.001" pos="0.0549918 -0.677143 0.782817" quat="0.746959 0.00811246 -0.271617 -0.606803" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0731997 0.0228535 0.001" pos="-0.26106 -0.400808 0.497962" quat="0.527748 -0.32289 0.27687 0.735232" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.104722 0.0413395 0.001" pos="-0.0461089 -0.492412 0.699432" quat="0.813346 0.212667 -0.332861 0.427135" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.11309 0.0448905 0.001" pos="-0.345202 -0.515856 0.610064" quat="0.181353 -0.146193 -0.0155038 -0.972367" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0883817 0.0389246 0.001" pos="-0.213024 -0.350689 0.539656" quat="0.524088 0.193216 0.461212 0.689407" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0410668 0.0168122 0.001" pos="-0.0852785 -0.295671 0.536478" quat="0.742558 0.310773 0.487789 0.337773" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0958488 0.0378575 0.001" pos="-0.162841 -0.434279 0.645111" quat="0.315026 0.0668599 0.279156 0.904632" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.106142 0.0375025 0.001" pos="0.383164 -0.553742 0.687701" quat="0.949674 -0.0978243 -0.0301102 -0.296047" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0774881 0.024603 0.001" pos="-0.269967 -0.421753 0.556121" quat="0.12951 -0.0692831 0.404694 0.90258" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0453552 0.0171885 0.001" pos="-0.287236 -0.490167 0.459379" quat="0.38207 -0.390196 0.248574 0.799988" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0558214 0.0232865 0.001" pos="0.0372676 -0.458381 0.750006" quat="0.26203 0.349031 0.370798 0.819772" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0522027 0.0217874 0.001" pos="0.252477 -0.434675 0.659182" quat="0.726169 -0.16668 0.112354 0.657475" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0864929 0.0355377 0.001" pos="-0.0791414 -0.311713 0.644468" quat="0.720957 0.156613 -0.53917 0.406187" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.047527 0.0158678 0.001" pos="-0.276291 -0.461762 0.494863" quat="0.642579 0.0900141 0.446833 0.615898" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0468956 0.015 0.001" pos="0.070221 -0.519295 0.707179" quat="0.861278 -0.243895 -0.0801503 0.438511" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0908803 0.0284848 0.001" pos="-0.23824 -0.594428 0.674381" quat="0.703451 -0.103058 -0.267621 -0.650319" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.105811 0.0424051 0.001" pos="0.113654 -0.54445 0.779816" quat="0.144759 -0.278008 -0.0547706 -0.948028" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.123044 0.0431158 0.001" pos="0.275226 -0.439598 0.788405" quat="0.743313 -0.0169011 -0.608592 0.277157" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.12119 0.05 0.001" pos="0.034759 -0.432398 0.734425" quat="0.69969 -0.0978189 -0.182922 0.68367" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.105178 0.0427926 0.001" pos="-0.0623354 -0.644255 0.791168" quat="0.466209 -0.14095 0.0644974 -0.870989" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0652538 0.0273661 0.001" pos="0.202159 -0.428949 0.789625" quat="0.997611 -0.0127035 -0.0208997 -0.0646019" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.106678 0.0459576 0.001" pos="0.152335 -0.311041 0.73092" quat="0.829411 -0.0474493 0.255028 0.494759" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.123163 0.05 0.001" pos="0.386744 -0.55899 0.730472" quat="0.854318 0.377289 -0.31456 -0.169843" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0956381 0.0291408 0.001" pos="0.210832 -0.337892 0.607362" quat="0.96341 0.0723434 0.246851 0.0753156" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0663127 0.0207708 0.001" pos="-0.318991 -0.521799 0.450844" quat="0.0675626 0.377348 0.0737536 -0.920654" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.061999 0.0232106 0.001" pos="0.239011 -0.519097 0.752362" quat="0.376804 -0.611609 -0.234682 -0.654887" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.124887 0.0442855 0.001" pos="-0.0397757 -0.672451 0.81669" quat="0.592129 -0.117068 -0.0797754 -0.793293" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.074898 0.0283198 0.001" pos="-0.141321 -0.327965 0.652114" quat="0.270407 0.479933 -0.37457 0.745817" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0569506 0.0233156 0.001" pos="0.0066299 -0.290975 0.586288" quat="0.946885 0.208937 -0.0382729 0.241431" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0411947 0.015 0.001" pos="-0.0316299 -0.624354 0.725294" quat="0.641666 -0.178968 -0.0877265 -0.740634" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0761905 0.0291951 0.001" pos="0.0738481 -0.419002 0.711582" quat="0.692758 -0.00997743 0.0187668 0.720857" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0420388 0.015 0.001" pos="-0.290893 -0.470988 0.569375" quat="0.106677 -0.0335571 -0.228444 -0.967113" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0701068 0.0300341 0.001" pos="-0.0112394 -0.305974 0.53242" quat="0.51676 -0.644782 -0.20999 0.522608" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0547357 0.0189647 0.001" pos="-0.104303 -0.290073 0.643165" quat="0.820309 0.030218 -0.107805 0.560855" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.10812 0.0365985 0.001" pos="0.232682 -0.36018 0.737663" quat="0.576176 -0.0307835 -0.228307 0.784187" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.104904 0.0317712 0.001" pos="-0.265297 -0.614932 0.624934" quat="0.554013 0.125291 -0.409652 -0.713833" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.11805 0.0426297 0.001" pos="0.18175 -0.31051 0.729662" quat="0.842951 -0.00436866 0.276586 0.461427" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.119723 0.04933 0.001" pos="0.232605 -0.42559 0.828067" quat="0.970457 -0.172834 -0.144274 -0.0867534" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0899048 0.0355982 0.001" pos="0.304494 -0.494684 0.678839" quat="0.982239 -0.120752 -0.004741 0.14354" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0595003 0.0217743 0.001" pos="0.315241 -0.543068 0.682476" quat="0.66197 -0.6761 0.113241 -0.303085" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0612115 0.023105 0.001" pos="0.232449 -0.434052 0.732201" quat="0.700363 0.34604 0.318178 0.537132" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.1185 0.05 0.001" pos="0.119027 -0.243528 0.704684" quat="0.762732 0.0506429 0.0291047 0.644072" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.104698 0.0332899 0.001" pos="-0.15615 -0.294256 0.58922" quat="0.767457 -0.317438 -0.196893 0.521034" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0416371 0.0162619 0.001" pos="-0.246332 -0.451165 0.606219" quat="0.59962 0.0624839 0.0761765 0.794197" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0600102 0.0228156 0.001" pos="-0.144426 -0.387704 0.627189" quat="0.897336 0.0323217 -0.368334 0.240985" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0922084 0.0293246 0.001" pos="-0.204888 -0.364977 0.623898" quat="0.784906 0.268331 -0.146765 0.53887" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0709281 0.0241588 0.001" pos="0.0245235 -0.51684 0.819476" quat="0.0193473 0.388788 0.463154 0.796215" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0991611 0.0308456 0.001" pos="0.172176 -0.443704 0.693999" quat="0.945899 0.00580629 0.146724 0.289333" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.107459 0.0395143 0.001" pos="0.133695 -0.457997 0.896501" quat="0.745438 0.23875 -0.617567 -0.0770123" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.115664 0.0382665 0.001" pos="-0.00842621 -0.232016 0.581541" quat="0.892634 0.0490468 0.0237236 0.447478" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.122856 0.0382366 0.001" pos="0.111757 -0.450219 0.71791" quat="0.870388 -0.102192 -0.022943 0.481099" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0805638 0.0313916 0.001" pos="0.149271 -0.336154 0.744472" quat="0.760227 0.239141 0.43089 0.423322" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0892883 0.0378867 0.001" pos="0.193379 -0.415326 0.677388" quat="0.941585 0.189412 -0.189725 -0.203827" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0644737 0.0232695 0.001" pos="0.164116 -0.538868 0.738346" quat="0.90348 -0.407948 0.123949 0.0440372" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0714096 0.029822 0.001" pos="0.0319026 -0.402828 0.765112" quat="0.209054 -0.248666 -0.0530908 -0.944268" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0417687 0.0153385 0.001" pos="0.274093 -0.449843 0.636852" quat="0.659785 -0.392243 0.00950938 0.640889" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0511558 0.0182326 0.001" pos="-0.149743 -0.333921 0.573833" quat="0.036732 0.197668 0.46995 0.859491" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.101437 0.0341588 0.001" pos="-0.211107 -0.586156 0.699061" quat="0.698961 -0.375133 -0.147722 -0.590683" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0913484 0.0365959 0.001" pos="0.0360557 -0.465899 0.823016" quat="0.353398 0.343914 0.0685845 0.867254" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0727896 0.0273005 0.001" pos="0.164067 -0.547085 0.764151" quat="0.891423 0.33116 -0.184803 -0.248085" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0870267 0.0339994 0.001" pos="0.114859 -0.43883 0.75637" quat="0.982281 -0.0856678 -0.165846 -0.0167394" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0603794 0.0243538 0.001" pos="0.0183585 -0.566268 0.794935" quat="0.0130402 -0.282554 0.382622 -0.879542" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0983779 0.0344041 0.001" pos="-0.073252 -0.670684 0.69688" quat="0.372372 -0.317554 0.477643 -0.729627" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.11479 0.0359204 0.001" pos="0.213798 -0.567377 0.738103" quat="0.953657 0.254667 0.0688666 -0.144706" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.10627 0.0342578 0.001" pos="-0.180825 -0.44744 0.650237" quat="0.253054 0.0396435 0.04969 0.965362" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.124349 0.041468 0.001" pos="0.0977298 -0.443921 0.741594" quat="0.29687 0.128138 -0.0859154 0.942373" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0711485 0.0293648 0.001" pos="-0.255179 -0.379841 0.466814" quat="0.421457 -0.435488 0.141868 0.782686" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0587057 0.0238037 0.001" pos="-0.240958 -0.479443 0.639823" quat="0.346065 -0.308266 0.248331 -0.850613" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0746049 0.0329353 0.001" pos="-0.0328235 -0.310048 0.602105" quat="0.648908 0.61651 -0.0161046 0.445618" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.109071 0.0399964 0.001" pos="0.148637 -0.516575 0.705956" quat="0.973387 -0.0707109 0.0496275 0.212261" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.100407 0.0410075 0.001" pos="-0.0680105 -0.457145 0.748072" quat="0.603074 -0.178358 -0.296001 0.71894" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.115316 0.0491885 0.001" pos="0.0606967 -0.434888 0.8093" quat="0.588891 0.304541 -0.066578 0.745674" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0438948 0.0196859 0.001" pos="-0.00491638 -0.294998 0.577839" quat="0.962727 0.113894 -0.00647457 0.245239" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0452427 0.015 0.001" pos="-0.0486998 -0.282744 0.52986" quat="0.694914 -0.288769 0.271469 0.60001" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0862549 0.0324193 0.001" pos="-0.212518 -0.318122 0.588745" quat="0.136954 -0.218399 -0.285516 0.923052" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.072062 0.0272897 0.001" pos="0.279918 -0.564506 0.611777" quat="0.950389 -0.134439 0.217321 -0.177364" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.121679 0.0393074 0.001" pos="0.192283 -0.583636 0.745841" quat="0.949837 -0.0611855 -0.0659746 -0.299522" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0762612 0.0316973 0.001" pos="-0.337331 -0.539344 0.461035" quat="0.225174 0.210113 0.324375 -0.894388" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0789982 0.0348064 0.001" pos="0.0818748 -0.31552 0.746089" quat="0.309501 0.423616 -0.192074 0.829377" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0408936 0.0180351 0.001" pos="-0.176081 -0.359762 0.603601" quat="-0.0248281 0.110796 -0.318946 -0.940947" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0746912 0.0234033 0.001" pos="0.0826847 -0.537951 0.794402" quat="0.919703 0.265421 -0.259451 0.127997" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.096024 0.0379645 0.001" pos="0.0479894 -0.422722 0.881478" quat="-0.0511506 -0.485886 0.224313 -0.843197" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0735392 0.0227699 0.001" pos="0.109675 -0.593876 0.736523" quat="0.981036 0.170582 -0.0542227 -0.0743708" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0730085 0.0269521 0.001" pos="0.086749 -0.637472 0.755215" quat="0.817206 0.302216 -0.285997 -0.398805" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.124772 0.0408178 0.001" pos="-0.0859037 -0.299242 0.706682" quat="0.334582 0.532187 -0.279199 0.725865" material="leaf"/>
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
    <body name="avocado" pos="0.0101228 -0.384589 0.544069" quat="0.992383 0.0625618 -0.106125 0">
      <geom name="avocado_body" type="ellipsoid" size="0.022138 0.022138 0.0282158" pos="0 0 -0.00813427" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0157759 0.0157759 0.0256529" pos="0 0 0.0106971" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0343501 -0.00219087 0.00125713 0.0637776" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00219087 0.00125713 0.0637776 -0.00876349 0.00502851 0.0932052" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00876349 0.00502851 0.0932052 -0.0197178 0.0113141 0.122633" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.00298628 0.00525021 0.532356" xyaxes="-0.998792 -0.0491448 0 -0.00507667 0.103175 0.99465" fovy="69.4"/>
  </worldbody>
</mujoco>
