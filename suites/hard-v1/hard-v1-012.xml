<mujoco model="hard-v1-012">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.346381" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.346381 -0.0341055 -0.411707 0.568117" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0341055 -0.411707 0.568117 -0.144604 -0.313545 0.686366" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.144604 -0.313545 0.686366 -0.157341 -0.301244 0.723852" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.144604 -0.313545 0.686366 -0.147805 -0.293631 0.702954" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.0341055 -0.411707 0.568117 -0.0378398 -0.290469 0.677899" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="-0.0378398 -0.290469 0.677899 -0.0441874 -0.276655 0.682632" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.0378398 -0.290469 0.677899 -0.0471319 -0.277765 0.687173" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.346381 -0.0825144 -0.533657 0.549311" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0825144 -0.533657 0.549311 -0.085827 -0.516318 0.72424" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.085827 -0.516318 0.72424 -0.105709 -0.450943 0.806171" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.085827 -0.516318 0.72424 -0.105045 -0.547319 0.844988" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.085827 -0.516318 0.72424 -0.0517169 -0.486104 0.825063" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.0825144 -0.533657 0.549311 -0.179074 -0.472657 0.675218" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.179074 -0.472657 0.675218 -0.263906 -0.490682 0.755059" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.179074 -0.472657 0.675218 -0.199912 -0.419472 0.779109" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="-0.0825144 -0.533657 0.549311 -0.171948 -0.58466 0.643381" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.171948 -0.58466 0.643381 -0.200811 -0.584374 0.729457" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.171948 -0.58466 0.643381 -0.203717 -0.58972 0.737347" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.171948 -0.58466 0.643381 -0.236703 -0.642314 0.694975" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.346381 -0.0385891 -0.625401 0.548672" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.0385891 -0.625401 0.548672 -0.0831218 -0.757605 0.613987" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.0831218 -0.757605 0.613987 -0.163144 -0.814591 0.650663" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.0831218 -0.757605 0.613987 -0.10791 -0.827505 0.699418" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.0831218 -0.757605 0.613987 -0.0763876 -0.865286 0.643082" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="-0.0385891 -0.625401 0.548672 -0.0399435 -0.756893 0.684334" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.0399435 -0.756893 0.684334 -0.0902445 -0.848417 0.740081" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.0399435 -0.756893 0.684334 -0.052775 -0.86747 0.731981" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="-0.0385891 -0.625401 0.548672 -0.0539938 -0.767589 0.629652" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.0539938 -0.767589 0.629652 -0.082133 -0.88151 0.664915" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.0539938 -0.767589 0.629652 -0.117482 -0.828536 0.713077" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.012" fromto="0.01 -0.5 0.346381 0.0938156 -0.608334 0.527696" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="0.0938156 -0.608334 0.527696 0.21292 -0.608981 0.662814" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.21292 -0.608981 0.662814 0.271911 -0.637572 0.788162" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.21292 -0.608981 0.662814 0.263504 -0.63443 0.782297" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="0.0938156 -0.608334 0.527696 0.154803 -0.635341 0.688694" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.154803 -0.635341 0.688694 0.201945 -0.603212 0.810323" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="0.154803 -0.635341 0.688694 0.176507 -0.61809 0.794165" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="0.0938156 -0.608334 0.527696 0.226135 -0.676703 0.606217" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="0.226135 -0.676703 0.606217 0.288247 -0.753623 0.649973" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.226135 -0.676703 0.606217 0.342715 -0.695918 0.641705" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.012" fromto="0.01 -0.5 0.346381 0.0683375 -0.490155 0.527568" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00848528" fromto="0.0683375 -0.490155 0.527568 0.0743819 -0.522775 0.672194" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.006" fromto="0.0743819 -0.522775 0.672194 0.118741 -0.546453 0.769349" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.006" fromto="0.0743819 -0.522775 0.672194 0.0650671 -0.573269 0.773513" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00848528" fromto="0.0683375 -0.490155 0.527568 0.05916 -0.481022 0.642034" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="0.05916 -0.481022 0.642034 0.0470666 -0.444246 0.700532" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00489898" fromto="0.05916 -0.481022 0.642034 0.033088 -0.436487 0.715878" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.00489898" fromto="0.05916 -0.481022 0.642034 0.0873477 -0.460992 0.718124" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.003" fromto="-0.0378398 -0.290469 0.677899 -0.0334548 -0.350602 0.662067" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0774008 0.0303305 0.001" pos="-0.163321 -0.787283 0.76122" quat="0.138785 0.424705 0.226142 0.865577" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0578377 0.0221362 0.001" pos="-0.249729 -0.629684 0.765517" quat="0.248779 0.590499 -0.168728 0.748967" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.102898 0.0402364 0.001" pos="0.17455 -0.570471 0.802024" quat="0.231934 0.418837 0.0290732 0.877461" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0887686 0.0305619 0.001" pos="-0.13812 -0.915088 0.590115" quat="0.0397517 0.460342 -0.431769 -0.774649" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.100719 0.0319835 0.001" pos="-0.288134 -0.58585 0.77364" quat="0.125633 0.471706 0.217575 0.845205" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.123497 0.05 0.001" pos="-0.283545 -0.778984 0.592207" quat="0.0999755 -0.235232 -0.139899 0.956608" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0638042 0.022324 0.001" pos="-0.270761 -0.443861 0.803517" quat="0.217532 -0.0561895 -0.495148 -0.839256" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0579117 0.0240066 0.001" pos="0.00609897 -0.899463 0.760728" quat="0.88215 0.354326 -0.278445 -0.136871" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0419335 0.015 0.001" pos="-0.0082087 -0.41973 0.682955" quat="0.242885 -0.154102 -0.0528185 0.956279" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.068959 0.0255809 0.001" pos="0.190939 -0.51603 0.747738" quat="0.954692 -0.248302 -0.0067693 0.163902" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0821635 0.0259154 0.001" pos="-0.269761 -0.418395 0.817667" quat="0.467784 0.487939 0.0519689 0.735115" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0885375 0.0389608 0.001" pos="0.159568 -0.516303 0.772789" quat="0.623904 0.00818869 -0.0878794 0.776501" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.111236 0.0456187 0.001" pos="-0.240168 -0.749651 0.633953" quat="0.398087 0.551779 -0.339661 -0.649382" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0447178 0.0186396 0.001" pos="-0.0706583 -0.884999 0.681531" quat="0.331689 0.469923 -0.0950278 -0.81248" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0784091 0.0268522 0.001" pos="-0.162209 -0.829151 0.694266" quat="0.0517173 0.151352 -0.0542696 -0.985633" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0539298 0.0174164 0.001" pos="0.212709 -0.626776 0.827403" quat="0.131128 0.345781 -0.191773 0.909101" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.111174 0.0431356 0.001" pos="-0.00171076 -0.850793 0.756648" quat="0.936412 0.186902 -0.289075 -0.0680925" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.104649 0.0408015 0.001" pos="-0.153991 -0.932257 0.58331" quat="0.366704 0.204663 0.176636 -0.890192" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0485018 0.0196763 0.001" pos="-0.0211495 -0.428427 0.688538" quat="0.147007 -0.0812064 0.0587624 0.984043" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0840063 0.0318342 0.001" pos="-0.2193 -0.326515 0.752842" quat="0.591656 0.224054 0.447993 0.6317" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.10218 0.0435494 0.001" pos="0.304571 -0.535333 0.835192" quat="0.795509 0.0807562 -0.194581 0.568139" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.103349 0.0460767 0.001" pos="0.186815 -0.4893 0.80197" quat="0.649142 0.196988 0.175062 0.713557" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0796678 0.0299569 0.001" pos="0.394708 -0.728687 0.569699" quat="0.880055 -0.0105574 0.434442 -0.191449" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.109163 0.0435239 0.001" pos="-0.143947 -0.344762 0.754402" quat="0.494796 -0.318112 -0.0949959 0.803093" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.120301 0.05 0.001" pos="-0.181878 -0.926106 0.576368" quat="0.655364 -0.0356096 0.451765 -0.604266" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.101972 0.0390998 0.001" pos="-0.20626 -0.838754 0.751457" quat="0.050123 0.0396924 -0.195193 0.978679" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0491201 0.0201868 0.001" pos="0.1226 -0.601691 0.73798" quat="0.669372 0.423102 -0.291184 -0.536784" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0513648 0.0165744 0.001" pos="0.213031 -0.577542 0.74759" quat="0.883459 -0.254862 -0.09913 0.380421" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0797921 0.0243809 0.001" pos="-0.18316 -0.57376 0.793985" quat="0.200813 -0.0711569 0.333019 -0.918537" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.117963 0.0363734 0.001" pos="0.144586 -0.698258 0.765124" quat="0.383151 -0.180625 -0.194993 -0.884617" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0599629 0.0262238 0.001" pos="-0.0513162 -0.597191 0.860652" quat="0.925327 0.0462731 -0.130565 -0.352961" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0777221 0.0237661 0.001" pos="0.368634 -0.687161 0.72534" quat="0.820309 -0.0961364 -0.563526 -0.0169886" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0694971 0.022668 0.001" pos="0.270129 -0.697808 0.704713" quat="0.823431 0.134868 -0.024077 -0.550628" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.109179 0.0337184 0.001" pos="-0.068891 -0.588093 0.886904" quat="0.537498 -0.400262 -0.0110453 -0.742135" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0683626 0.0253356 0.001" pos="-0.161561 -0.594121 0.806943" quat="0.346792 0.0892626 -0.172343 -0.917641" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0531992 0.0178694 0.001" pos="0.132882 -0.562577 0.748211" quat="0.911956 -0.366112 -0.113182 -0.146587" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0789502 0.0252211 0.001" pos="0.233932 -0.819712 0.665584" quat="0.490611 -0.17504 0.0479912 -0.852267" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0574124 0.0223332 0.001" pos="0.247957 -0.655775 0.81195" quat="0.905768 0.180803 -0.180703 -0.337996" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0421076 0.0152205 0.001" pos="-0.290074 -0.622208 0.692044" quat="0.178454 -0.0294991 -0.0187619 0.983327" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0810466 0.0265137 0.001" pos="0.379816 -0.638155 0.701644" quat="0.857324 0.0718283 -0.349571 0.370992" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0564487 0.0212897 0.001" pos="-0.0587882 -0.904398 0.722846" quat="0.793709 0.136706 -0.564904 -0.179499" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0834456 0.0368265 0.001" pos="-0.171385 -0.676132 0.771686" quat="0.811243 -0.0780643 -0.161428 -0.556535" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.103483 0.0327397 0.001" pos="0.0386038 -0.516132 0.794335" quat="0.59179 -0.337744 -0.283882 -0.674629" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.111851 0.0425973 0.001" pos="-0.17059 -0.271183 0.691386" quat="0.0136741 0.0385411 0.218991 0.974869" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.114384 0.0494521 0.001" pos="-0.172375 -0.912135 0.586681" quat="0.335494 0.151632 0.151508 -0.917331" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.104464 0.0354418 0.001" pos="-0.158431 -0.810028 0.817276" quat="0.141189 0.391747 -0.1067 0.902893" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.111639 0.0389188 0.001" pos="-0.212087 -0.454284 0.852537" quat="0.751117 0.221377 -0.53195 0.32225" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0465979 0.0198812 0.001" pos="-0.0873962 -0.806875 0.754433" quat="0.64982 0.464956 -0.429014 0.421303" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0428897 0.015 0.001" pos="-0.062335 -0.417333 0.797419" quat="0.778215 0.500582 0.204829 0.319131" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0495441 0.0217872 0.001" pos="0.102153 -0.439594 0.733444" quat="0.962056 0.0181796 -0.268459 0.045239" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.115763 0.0476646 0.001" pos="-0.166298 -0.925037 0.716871" quat="0.0748645 -0.388075 0.43238 -0.810457" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0441696 0.019732 0.001" pos="-0.128366 -0.499274 0.870461" quat="0.51726 0.188093 -0.115476 0.826878" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0743356 0.0247011 0.001" pos="0.394261 -0.625812 0.631135" quat="0.893711 0.105631 0.108816 0.422235" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0706727 0.0226429 0.001" pos="-0.0181867 -0.566498 0.758284" quat="0.670021 -0.647413 0.143584 -0.333635" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.091084 0.0307257 0.001" pos="0.126196 -0.658321 0.762995" quat="0.865532 0.194026 -0.0619626 -0.457569" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0558965 0.0222275 0.001" pos="-0.178329 -0.653338 0.737333" quat="0.688496 -0.388931 0.109455 -0.602267" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0974428 0.0367695 0.001" pos="-0.195136 -0.486668 0.864222" quat="-0.00947631 -0.319777 0.520255 -0.791826" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0923214 0.0317213 0.001" pos="-0.132991 -0.485799 0.817293" quat="0.844845 -0.250002 -0.315985 -0.351979" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0825807 0.0331353 0.001" pos="-0.122254 -0.552197 0.763638" quat="0.922433 0.123336 -0.278925 0.236867" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.124205 0.0406463 0.001" pos="-0.337038 -0.601546 0.71336" quat="0.466412 0.140648 0.058365 -0.871362" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0799549 0.0256655 0.001" pos="0.131799 -0.687243 0.841195" quat="0.458447 -0.234289 -0.110839 -0.850088" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0806402 0.0270125 0.001" pos="-0.142612 -0.875479 0.585459" quat="0.280988 0.299325 -0.118109 -0.904157" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0852158 0.0262737 0.001" pos="0.165634 -0.516741 0.779564" quat="0.611005 0.163136 0.113282 0.766307" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.114401 0.0478879 0.001" pos="-0.197636 -0.715221 0.768283" quat="0.693234 -0.207176 0.0336233 -0.689474" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.083328 0.0277821 0.001" pos="-0.160023 -0.887554 0.647049" quat="0.462705 0.0418045 0.359724 -0.809169" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0458394 0.0191855 0.001" pos="-0.0623513 -0.878445 0.710073" quat="0.667706 -0.399318 -0.352205 -0.520255" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.112592 0.0403789 0.001" pos="-0.373249 -0.497589 0.689667" quat="-0.124462 0.236691 -0.535577 -0.801026" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.048566 0.0173799 0.001" pos="-0.156226 -0.513501 0.85024" quat="0.260014 0.124576 -0.0460279 0.956428" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0881235 0.0346161 0.001" pos="-0.291884 -0.443348 0.735747" quat="0.0153732 0.0472581 0.0122057 0.99869" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.11934 0.0369045 0.001" pos="-0.210335 -0.818935 0.779195" quat="0.149516 0.110485 -0.474979 0.860135" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.055043 0.0181783 0.001" pos="-0.0829386 -0.885971 0.733424" quat="0.787949 -0.354577 0.0414287 -0.501692" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.063955 0.023243 0.001" pos="-0.0987557 -0.257924 0.631751" quat="0.125093 -0.351253 -0.104827 0.921946" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0538169 0.0198678 0.001" pos="-0.243341 -0.607426 0.743733" quat="0.487461 0.311335 -0.51349 0.633861" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0846182 0.0262974 0.001" pos="0.162485 -0.461812 0.781712" quat="0.81433 0.304763 0.0105706 0.493837" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.104644 0.0360721 0.001" pos="-0.19864 -0.539339 0.827239" quat="0.52435 -0.611263 -0.121837 -0.580147" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0890637 0.0385038 0.001" pos="-0.146189 -0.874396 0.752172" quat="0.127339 -0.152341 0.0655273 -0.977897" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0455341 0.015 0.001" pos="-0.127204 -0.6034 0.841322" quat="0.561402 -0.033661 0.0956753 -0.821304" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0827754 0.0339133 0.001" pos="0.213812 -0.53072 0.755382" quat="0.991364 0.0827043 0.0705005 0.0734032" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0544237 0.0232371 0.001" pos="-0.138062 -0.457406 0.775758" quat="0.933851 0.0788528 -0.339485 -0.0803431" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.123718 0.0383614 0.001" pos="-0.203538 -0.766295 0.658938" quat="0.73933 0.175016 -0.0237128 -0.649768" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0732523 0.03146 0.001" pos="0.0308218 -0.468935 0.805648" quat="0.986529 0.100374 0.075191 0.105033" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0651182 0.0212014 0.001" pos="0.152427 -0.478328 0.788544" quat="0.830607 -0.19534 -0.292755 0.431543" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0652559 0.0291702 0.001" pos="0.247723 -0.707091 0.750242" quat="0.624393 -0.303942 0.253725 -0.673332" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.112196 0.0391662 0.001" pos="-0.147144 -0.687541 0.77541" quat="0.780484 -0.301177 -0.0638774 -0.544112" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.120174 0.0393394 0.001" pos="-0.123788 -0.916974 0.605081" quat="0.622375 0.122086 0.198036 -0.747346" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.108561 0.0328502 0.001" pos="0.1039 -0.663697 0.753503" quat="0.691938 0.0797637 -0.131705 -0.705346" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0995672 0.044152 0.001" pos="-0.277584 -0.341819 0.750557" quat="0.388992 -0.0776778 0.0908693 0.913452" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0668041 0.0216524 0.001" pos="-0.265425 -0.372483 0.76525" quat="0.274661 -0.155364 -0.214457 0.924355" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0800555 0.0242628 0.001" pos="-0.154352 -0.349291 0.73954" quat="0.840448 -0.0202042 0.0395662 0.540068" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0975086 0.0362205 0.001" pos="-0.0961548 -0.889899 0.629389" quat="0.720172 -0.233614 0.191065 -0.624716" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0839293 0.0375631 0.001" pos="-0.235125 -0.681104 0.735225" quat="0.567036 -0.0212764 -0.0507933 -0.82185" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.102527 0.0381295 0.001" pos="0.249585 -0.713242 0.731777" quat="0.72107 0.140273 -0.67823 0.0196452" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.088127 0.0308455 0.001" pos="-0.0188807 -0.899852 0.572557" quat="0.836384 -0.291906 0.434739 -0.162034" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.078136 0.030689 0.001" pos="-0.0942873 -0.789797 0.783483" quat="0.492677 0.574805 -0.184927 0.626635" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0858223 0.0339638 0.001" pos="0.200569 -0.674368 0.849166" quat="0.302197 -0.234258 -0.332944 -0.861944" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0807071 0.0287372 0.001" pos="0.162071 -0.551526 0.713909" quat="0.97603 0.110426 -0.159571 -0.0985315" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.101964 0.0330451 0.001" pos="-0.10852 -0.596329 0.804983" quat="0.947093 0.0998112 -0.305038 0.00231578" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0436442 0.0172343 0.001" pos="0.0586022 -0.461869 0.760092" quat="0.709951 -0.448453 -0.290713 -0.458633" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.113342 0.039605 0.001" pos="-0.324683 -0.430739 0.785798" quat="0.0365775 -0.0627812 -0.218615 -0.973102" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0422598 0.015 0.001" pos="0.367808 -0.738282 0.612476" quat="0.798734 0.284848 0.136963 -0.511982" material="leaf"/>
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
    <body name="avocado" pos="-0.0276093 -0.381867 0.54577" quat="0.995329 -0.0958988 -0.0111404 0">
      <geom name="avocado_body" type="ellipsoid" size="0.019456 0.019456 0.0199135" pos="0 0 -0.00671134" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0131577 0.0131577 0.017799" pos="0 0 0.00882587" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0246249 -0.000355352 0.000941823 0.0564923" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000355352 0.000941823 0.0564923 -0.00142141 0.00376729 0.0883598" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00142141 0.00376729 0.0883598 -0.00319817 0.00847641 0.120227" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0567363 -0.0182388 0.499318" xyaxes="-0.996807 -0.0798453 0 -0.010086 0.125916 0.99199" fovy="69.4"/>
  </worldbody>
</mujoco>
