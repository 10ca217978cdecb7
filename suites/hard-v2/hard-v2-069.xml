<mujoco model="hard-v2-069">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.268836" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.268836 0.109843 -0.573197 0.424645" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.109843 -0.573197 0.424645 0.23189 -0.639899 0.493185" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.23189 -0.639899 0.493185 0.338424 -0.641017 0.515132" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.23189 -0.639899 0.493185 0.297871 -0.72032 0.534209" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.23189 -0.639899 0.493185 0.321512 -0.626985 0.577292" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.109843 -0.573197 0.424645 0.198629 -0.649041 0.473235" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.198629 -0.649041 0.473235 0.28836 -0.648723 0.499102" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="0.198629 -0.649041 0.473235 0.256145 -0.655313 0.530616" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.268836 -0.025121 -0.462311 0.416172" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="-0.025121 -0.462311 0.416172 -0.0723896 -0.480324 0.518422" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.006" fromto="-0.0723896 -0.480324 0.518422 -0.0687853 -0.442154 0.593066" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.006" fromto="-0.0723896 -0.480324 0.518422 -0.0821538 -0.444324 0.600959" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="-0.025121 -0.462311 0.416172 -0.0851646 -0.449084 0.488679" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="-0.0851646 -0.449084 0.488679 -0.116071 -0.401858 0.531591" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="-0.0851646 -0.449084 0.488679 -0.114222 -0.408144 0.530894" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.012" fromto="0.01 -0.5 0.268836 -0.0658656 -0.625242 0.472228" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="-0.0658656 -0.625242 0.472228 -0.0837679 -0.705237 0.610629" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.0837679 -0.705237 0.610629 -0.121922 -0.786003 0.694849" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.0837679 -0.705237 0.610629 -0.14974 -0.739479 0.678892" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.0837679 -0.705237 0.610629 -0.124505 -0.766301 0.678052" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="-0.0658656 -0.625242 0.472228 -0.0864672 -0.631373 0.62658" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.006" fromto="-0.0864672 -0.631373 0.62658 -0.124398 -0.669071 0.704174" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="-0.0864672 -0.631373 0.62658 -0.0630778 -0.594684 0.727538" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.003" fromto="-0.0630778 -0.594684 0.727538 -0.0112271 -0.360074 0.640271" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0682835 0.0284941 0.001" pos="-0.207062 -0.75843 0.673809" quat="0.0307123 -0.0392248 -0.42565 0.903515" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.120836 0.0369419 0.001" pos="0.379081 -0.532092 0.466796" quat="0.848478 0.191522 0.276029 0.408916" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0504897 0.0208853 0.001" pos="0.336508 -0.743625 0.486743" quat="0.88944 0.062278 0.391511 -0.22746" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0918516 0.0411713 0.001" pos="0.391989 -0.549375 0.502894" quat="0.858855 0.114101 0.130703 0.481939" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.11476 0.05 0.001" pos="0.364696 -0.768359 0.436218" quat="0.669472 0.567588 0.173264 -0.446801" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.108575 0.047411 0.001" pos="-0.0636004 -0.873534 0.676066" quat="0.851637 -0.141143 0.0894024 -0.496789" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0457698 0.0178503 0.001" pos="-0.131667 -0.399451 0.468106" quat="0.343494 -0.287003 0.0843196 0.890242" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0746956 0.0293377 0.001" pos="-0.141207 -0.745462 0.768828" quat="0.45729 0.411405 -0.322881 0.719291" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0792161 0.0257668 0.001" pos="-0.197585 -0.763937 0.625085" quat="0.142022 0.123927 0.259673 -0.947123" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.082658 0.0267567 0.001" pos="-0.20446 -0.697412 0.611683" quat="0.0828705 -0.190582 -0.23628 0.949201" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0808146 0.0302997 0.001" pos="0.382752 -0.720201 0.545878" quat="0.819153 -0.245583 -0.0409567 -0.516721" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0451818 0.0151904 0.001" pos="-0.13465 -0.374058 0.488913" quat="0.466538 -0.248956 0.143531 0.836518" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0876904 0.0385081 0.001" pos="-0.0189208 -0.365524 0.59519" quat="0.891286 0.099795 0.0472674 0.43979" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.12178 0.0391691 0.001" pos="-0.0223667 -0.722869 0.772568" quat="0.871926 0.315821 -0.357355 -0.110901" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0863519 0.032667 0.001" pos="0.315767 -0.735211 0.476075" quat="0.813989 0.293086 -0.078886 -0.495278" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0545978 0.0167223 0.001" pos="-0.13213 -0.827992 0.646748" quat="0.637768 0.196145 0.126901 -0.733945" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0468315 0.0205062 0.001" pos="0.353677 -0.706606 0.519243" quat="0.840911 0.526987 0.122946 0.00615855" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0480716 0.0166296 0.001" pos="-0.00901667 -0.621713 0.718976" quat="0.964971 -0.186346 -0.0631026 -0.173562" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0602091 0.0217179 0.001" pos="-0.06928 -0.77599 0.737931" quat="0.886482 0.115479 -0.447957 0.0121773" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.078131 0.0262892 0.001" pos="0.269995 -0.769344 0.604589" quat="0.462669 -0.392785 -0.184609 -0.773031" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.116129 0.0420065 0.001" pos="-0.0337827 -0.841902 0.732598" quat="0.858492 -0.323166 -0.106474 -0.383691" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0551618 0.0192816 0.001" pos="0.308234 -0.655363 0.64007" quat="0.344158 -0.535657 -0.112593 -0.762857" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0407225 0.0168681 0.001" pos="-0.113315 -0.611114 0.704406" quat="0.518462 0.401718 -0.0913068 0.749322" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0741424 0.02356 0.001" pos="-0.0563816 -0.842931 0.715099" quat="0.903744 0.225528 -0.201311 -0.303081" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0826652 0.0364329 0.001" pos="-0.177897 -0.441084 0.609721" quat="0.0311433 0.0735835 -0.0232738 0.996531" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0753528 0.0329987 0.001" pos="0.353889 -0.690871 0.450243" quat="0.871435 -0.0523452 0.388071 -0.295402" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0784412 0.0256619 0.001" pos="-0.206914 -0.764288 0.684786" quat="-0.00829387 0.047423 0.665839 0.74454" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.120513 0.0369747 0.001" pos="-0.156055 -0.313771 0.442471" quat="0.235215 -0.519014 -0.377075 0.730146" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0696931 0.026555 0.001" pos="-0.0494139 -0.394978 0.56802" quat="0.857694 0.238101 -0.326226 0.318192" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.101917 0.0317449 0.001" pos="-0.113364 -0.770639 0.656483" quat="0.655394 -0.242541 0.356975 -0.619839" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0731487 0.0312823 0.001" pos="-0.065754 -0.670606 0.769967" quat="0.871776 0.26954 -0.393549 0.111691" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0417611 0.0164962 0.001" pos="-0.0750019 -0.37451 0.55216" quat="0.906087 0.0403751 -0.244678 0.342796" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0692604 0.0311565 0.001" pos="0.352741 -0.638502 0.438089" quat="0.651251 -0.591151 0.342264 0.330558" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0617472 0.0245548 0.001" pos="0.254477 -0.749817 0.480092" quat="0.616991 0.195646 0.130035 -0.751089" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0794033 0.0308705 0.001" pos="0.346425 -0.721924 0.493134" quat="0.847593 -0.155835 0.176224 -0.475653" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.112604 0.0472028 0.001" pos="-0.196005 -0.631675 0.698539" quat="0.461931 0.0589195 -0.288101 0.836747" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0585772 0.0243116 0.001" pos="0.350078 -0.569665 0.547811" quat="0.855248 -0.19669 0.0409798 0.477686" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0587218 0.0207836 0.001" pos="0.369756 -0.649885 0.452151" quat="0.877242 0.0541878 0.46678 -0.0981139" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0860229 0.0302697 0.001" pos="-0.0637072 -0.530385 0.630072" quat="0.670744 -0.289297 -0.262183 -0.630611" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.044274 0.0155436 0.001" pos="-0.15433 -0.807242 0.647268" quat="0.224164 0.445151 -0.384544 -0.776992" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.121849 0.0498459 0.001" pos="-0.247878 -0.709542 0.597387" quat="0.026604 -0.209107 -0.159599 0.964414" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.116932 0.05 0.001" pos="0.293358 -0.672207 0.697992" quat="0.535013 -0.327202 -0.479672 -0.613689" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0970205 0.0411364 0.001" pos="-0.205503 -0.712036 0.725436" quat="0.237327 0.250223 -0.0385361 0.937859" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.107175 0.0477008 0.001" pos="-0.202 -0.448084 0.624402" quat="-0.0147467 -0.0965098 0.30423 -0.947582" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.11665 0.0375714 0.001" pos="-0.179149 -0.725552 0.791952" quat="0.311902 0.416865 -0.138471 0.842477" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0750319 0.0280217 0.001" pos="-0.11706 -0.637369 0.785588" quat="0.213526 -0.393211 0.121747 -0.885985" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0904558 0.0337758 0.001" pos="-0.0621323 -0.317316 0.530483" quat="0.826578 0.242773 0.137483 0.488804" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0702969 0.0267152 0.001" pos="0.362402 -0.702619 0.490876" quat="0.95848 -0.191851 0.204707 0.0510287" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0666782 0.0218055 0.001" pos="-0.0861587 -0.827698 0.633636" quat="0.735977 -0.288352 0.406415 -0.458277" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0778383 0.0274364 0.001" pos="-0.139196 -0.830816 0.618126" quat="0.606585 0.0820759 0.307443 -0.728558" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0833985 0.0260343 0.001" pos="-0.187773 -0.663809 0.624816" quat="0.255754 -0.113803 -0.260707 0.923943" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0765955 0.0288016 0.001" pos="-0.155108 -0.663303 0.713873" quat="0.483377 0.333648 -0.110778 0.80172" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0684679 0.0219286 0.001" pos="0.291231 -0.63449 0.567771" quat="0.809738 -0.157049 -0.565374 -0.0036429" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.120125 0.05 0.001" pos="-0.0548031 -0.875796 0.661627" quat="0.801579 0.301798 -0.159212 -0.49096" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0492794 0.0191427 0.001" pos="-0.137977 -0.414659 0.595109" quat="0.234632 0.0879999 0.414601 0.87482" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0505073 0.0221855 0.001" pos="0.252832 -0.713886 0.463844" quat="0.624921 0.353992 0.112702 -0.686631" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.119612 0.05 0.001" pos="0.389638 -0.731377 0.443626" quat="0.450876 0.822931 0.0761183 -0.337197" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0491453 0.0174318 0.001" pos="0.307831 -0.679416 0.501252" quat="0.904567 -0.290929 0.289852 -0.114479" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.11978 0.0495686 0.001" pos="0.408519 -0.636695 0.40165" quat="0.85608 0.201827 0.466924 -0.0915158" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0867949 0.0367781 0.001" pos="-0.0510068 -0.680085 0.771233" quat="0.835138 0.390199 -0.375163 0.0976824" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.12144 0.048641 0.001" pos="0.364586 -0.7321 0.422593" quat="0.876573 0.104683 0.274317 -0.381328" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0997168 0.0395559 0.001" pos="-0.248653 -0.724448 0.62726" quat="0.063933 -0.202148 0.0461063 0.976178" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.122488 0.042039 0.001" pos="0.21275 -0.756518 0.597992" quat="0.544113 -0.346186 -0.10373 -0.75719" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0962417 0.0405633 0.001" pos="0.0367728 -0.624581 0.695903" quat="0.993893 0.0739889 -0.0547168 -0.0609029" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0650369 0.0287486 0.001" pos="-0.0850921 -0.728692 0.668951" quat="0.797644 -0.00649766 0.000536007 -0.603094" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0845029 0.0317827 0.001" pos="0.3922 -0.613829 0.436199" quat="0.822634 -0.310056 0.366802 0.304294" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0547397 0.0243287 0.001" pos="-0.108299 -0.387873 0.579812" quat="0.447813 -0.134532 -0.139436 0.872882" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.107741 0.0467807 0.001" pos="-0.202902 -0.583831 0.723145" quat="0.372152 -0.0284508 -0.492584 0.786164" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0510946 0.0161314 0.001" pos="0.356035 -0.643943 0.52543" quat="0.957392 -0.111132 0.254515 -0.0791942" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0519232 0.0186812 0.001" pos="-0.0202892 -0.435817 0.624221" quat="0.964754 0.175 -0.169327 0.099768" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.040228 0.015 0.001" pos="-0.091452 -0.705674 0.673065" quat="0.80322 0.0885268 -0.0836086 -0.583103" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.055951 0.0182953 0.001" pos="-0.0582825 -0.50962 0.610742" quat="0.702493 -0.37818 -0.167957 -0.579029" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.119607 0.0404519 0.001" pos="0.367759 -0.688815 0.39807" quat="0.875113 0.170604 0.38118 -0.244485" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0853567 0.0320875 0.001" pos="0.405214 -0.663736 0.53588" quat="0.948609 0.130991 0.187278 -0.218879" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0809169 0.0273383 0.001" pos="0.301105 -0.72299 0.438694" quat="0.814803 0.218752 0.353982 -0.403659" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0610744 0.0189641 0.001" pos="0.00676109 -0.597462 0.702747" quat="0.987693 -0.150234 -0.012217 0.0417406" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.110892 0.0493073 0.001" pos="0.397415 -0.67116 0.501794" quat="0.988717 0.102297 0.0796906 0.0749842" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0673821 0.022185 0.001" pos="0.283964 -0.776922 0.482144" quat="0.616478 0.3041 0.10033 -0.719313" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0743317 0.0314118 0.001" pos="0.366834 -0.703622 0.584563" quat="0.865325 0.0698742 -0.0864916 -0.488722" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0830893 0.0277177 0.001" pos="0.296748 -0.580616 0.4398" quat="0.876074 -0.0487324 0.247448 0.41096" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.052704 0.0166883 0.001" pos="-0.18118 -0.664795 0.67171" quat="0.0417822 0.0961607 0.040084 -0.99368" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.115641 0.0397841 0.001" pos="0.339963 -0.580601 0.473901" quat="0.937665 0.0845449 0.187021 0.280464" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0448468 0.0191684 0.001" pos="-0.125408 -0.441513 0.605819" quat="0.0366709 0.168752 -0.00134213 0.984975" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0820707 0.0263825 0.001" pos="0.339189 -0.712206 0.452557" quat="0.921229 -0.0153942 0.366847 -0.12854" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0416002 0.0152479 0.001" pos="-0.15232 -0.795194 0.672676" quat="0.659465 -0.182269 0.257575 -0.682304" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0757523 0.0317552 0.001" pos="0.309754 -0.604194 0.43068" quat="0.883121 0.0748068 0.392914 0.245193" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.114868 0.05 0.001" pos="0.0078459 -0.515856 0.646664" quat="0.91023 -0.0546555 -0.316945 -0.260844" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.101228 0.0390614 0.001" pos="0.372242 -0.545227 0.52128" quat="0.889034 -0.10892 0.130256 0.425192" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0999084 0.0398066 0.001" pos="-0.0833377 -0.872043 0.65994" quat="0.758229 -0.322827 0.306705 -0.476239" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0585727 0.0180549 0.001" pos="0.356856 -0.700907 0.571714" quat="0.946436 -0.116489 -0.286341 0.0932657" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.122908 0.05 0.001" pos="-0.118268 -0.842081 0.562962" quat="0.638296 0.0332786 0.351326 -0.684135" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.104551 0.0416447 0.001" pos="0.320913 -0.736141 0.597888" quat="0.783139 0.108529 -0.334006 -0.513182" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0733111 0.029874 0.001" pos="-0.190041 -0.79203 0.64453" quat="0.177548 0.143031 0.0460611 -0.972573" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0416832 0.018677 0.001" pos="-0.0385093 -0.413474 0.588483" quat="0.920812 -0.139695 -0.0951691 0.351474" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0407651 0.015 0.001" pos="-0.156014 -0.408149 0.496426" quat="0.0609166 -0.196452 -0.189564 0.960084" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0685952 0.0234429 0.001" pos="0.301505 -0.577312 0.516902" quat="0.845146 0.0101307 -0.166186 0.507946" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.10514 0.0350927 0.001" pos="-0.0798501 -0.30365 0.482294" quat="0.723239 -0.307847 -0.0420087 0.616758" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.119492 0.05 0.001" pos="0.387822 -0.757741 0.441491" quat="0.679378 0.610618 0.178843 -0.365521" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0518546 0.022245 0.001" pos="-0.16362 -0.428785 0.494345" quat="0.0171646 -0.0883047 0.114512 0.98934" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0861688 0.0305371 0.001" pos="0.348008 -0.692799 0.456586" quat="0.932267 -0.194465 0.305058 0.00145173" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.122871 0.05 0.001" pos="0.311941 -0.502957 0.627768" quat="0.697341 -0.0856555 -0.374926 0.604821" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0642264 0.0278028 0.001" pos="-0.133331 -0.578605 0.757134" quat="0.239274 0.0791208 -0.675773 0.692689" material="leaf"/>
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
    <geom name="spare_178" type="sphere" size="0.001" pos="228 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_179" type="sphere" size="0.001" pos="229 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_180" type="sphere" size="0.001" pos="230 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_181" type="sphere" size="0.001" pos="231 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_182" type="sphere" size="0.001" pos="232 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_183" type="sphere" size="0.001" pos="233 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_184" type="sphere" size="0.001" pos="234 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_185" type="sphere" size="0.001" pos="235 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_186" type="sphere" size="0.001" pos="236 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_187" type="sphere" size="0.001" pos="237 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_188" type="sphere" size="0.001" pos="238 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_189" type="sphere" size="0.001" pos="239 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_190" type="sphere" size="0.001" pos="240 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_191" type="sphere" size="0.001" pos="241 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_192" type="sphere" size="0.001" pos="242 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_193" type="sphere" size="0.001" pos="243 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_194" type="sphere" size="0.001" pos="244 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="-0.011619 -0.370808 0.523018" quat="0.996566 0.00960608 -0.0822401 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0177907 0.0177907 0.0213211" pos="0 0 -0.000545453" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0172208 0.0172208 0.0211493" pos="0 0 0.000717308" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0198666 0.00217658 0.00144177 0.0517029" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00217658 0.00144177 0.0517029 0.00870631 0.00576708 0.0835393" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00870631 0.00576708 0.0835393 0.0195892 0.0129759 0.115376" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0420866 -0.0523188 0.534368" xyaxes="-0.997187 -0.0749562 0 -5.93462e-05 0.000789517 1" fovy="69.4"/>
  </worldbody>
</mujoco>
