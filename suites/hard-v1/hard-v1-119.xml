<mujoco model="hard-v1-119">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.282254" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.282254 0.074418 -0.477401 0.50994" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.074418 -0.477401 0.50994 0.166386 -0.369928 0.635247" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.166386 -0.369928 0.635247 0.177762 -0.319229 0.681615" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.166386 -0.369928 0.635247 0.206924 -0.316521 0.653075" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.166386 -0.369928 0.635247 0.183464 -0.314131 0.659158" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.074418 -0.477401 0.50994 0.155402 -0.480905 0.628282" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.155402 -0.480905 0.628282 0.181109 -0.462389 0.717892" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.155402 -0.480905 0.628282 0.192435 -0.511817 0.706429" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.155402 -0.480905 0.628282 0.211202 -0.437749 0.713617" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.282254 -0.0159469 -0.41965 0.452271" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.0069282" fromto="-0.0159469 -0.41965 0.452271 -0.00279657 -0.383624 0.579441" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.00279657 -0.383624 0.579441 0.0351224 -0.386224 0.675358" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.00279657 -0.383624 0.579441 -0.0255816 -0.343982 0.652781" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="-0.00279657 -0.383624 0.579441 -0.0176515 -0.31375 0.638809" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="-0.0159469 -0.41965 0.452271 -0.061005 -0.307756 0.513824" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.061005 -0.307756 0.513824 -0.0740968 -0.288815 0.542999" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.061005 -0.307756 0.513824 -0.0787191 -0.288757 0.520964" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.0159469 -0.41965 0.452271 -0.0158394 -0.302544 0.501378" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.0158394 -0.302544 0.501378 -0.0170085 -0.28616 0.503018" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.0158394 -0.302544 0.501378 -0.0209996 -0.286189 0.505335" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.282254 -0.0293125 -0.54628 0.428929" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="-0.0293125 -0.54628 0.428929 -0.000912829 -0.523913 0.542599" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.000912829 -0.523913 0.542599 0.048221 -0.485404 0.613036" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.000912829 -0.523913 0.542599 -0.00116585 -0.472564 0.610488" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.000912829 -0.523913 0.542599 -0.0167647 -0.525143 0.636437" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="-0.0293125 -0.54628 0.428929 0.00983233 -0.569963 0.53017" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.00983233 -0.569963 0.53017 0.00718547 -0.609263 0.608608" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.00983233 -0.569963 0.53017 0.0182801 -0.545804 0.592519" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.00983233 -0.569963 0.53017 0.0473314 -0.579904 0.58461" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.012" fromto="0.01 -0.5 0.282254 0.0235051 -0.561583 0.410539" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00848528" fromto="0.0235051 -0.561583 0.410539 0.0473782 -0.638152 0.465258" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.0473782 -0.638152 0.465258 0.0872644 -0.688332 0.480161" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.0473782 -0.638152 0.465258 0.090576 -0.672257 0.515317" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.0473782 -0.638152 0.465258 0.0652595 -0.681612 0.526981" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00848528" fromto="0.0235051 -0.561583 0.410539 -0.00680332 -0.575108 0.497328" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.006" fromto="-0.00680332 -0.575108 0.497328 -0.039497 -0.60508 0.550572" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.006" fromto="-0.00680332 -0.575108 0.497328 -0.0568978 -0.582724 0.542687" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.003" fromto="-0.0138773 -0.524919 0.619344 -0.020202 -0.390755 0.620034" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.123309 0.0388924 0.001" pos="-0.0210457 -0.497951 0.731222" quat="0.444227 -0.326091 0.113901 -0.826652" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.123705 0.0470531 0.001" pos="-0.14156 -0.257938 0.611047" quat="0.19898 -0.117235 -0.0688673 0.970526" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0990635 0.0303099 0.001" pos="-0.101487 -0.418286 0.610287" quat="0.219875 -0.109056 -0.42754 0.870041" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.111933 0.037537 0.001" pos="-0.0835934 -0.248757 0.599187" quat="0.482079 -0.142993 0.0576463 0.862456" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.12379 0.05 0.001" pos="-0.111569 -0.53331 0.625784" quat="0.00951222 0.202575 0.304365 0.930717" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.115016 0.0430179 0.001" pos="0.155983 -0.38534 0.637473" quat="0.995038 -0.0718933 0.0684883 0.00626632" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.112948 0.0481363 0.001" pos="-0.0270242 -0.441717 0.70678" quat="0.360632 0.275968 -0.412567 0.789667" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0465266 0.016807 0.001" pos="0.0617721 -0.523279 0.574752" quat="0.799661 0.316859 0.0775322 0.504115" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.111304 0.0479829 0.001" pos="0.14646 -0.33904 0.75411" quat="0.448656 0.227972 0.048526 0.862776" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0614136 0.027141 0.001" pos="0.00387022 -0.684656 0.56941" quat="-0.113002 -0.306152 0.439051 -0.8371" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0515462 0.0194748 0.001" pos="0.0302137 -0.669119 0.593842" quat="0.798043 0.188136 -0.0239343 -0.571979" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0723477 0.0224983 0.001" pos="-0.0709389 -0.25717 0.598949" quat="0.30962 -0.31481 -0.160599 0.882745" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.11511 0.0369566 0.001" pos="0.313115 -0.351349 0.698851" quat="0.975095 -0.0569494 -0.19608 -0.0866018" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0819312 0.0354788 0.001" pos="-0.0905713 -0.24408 0.45597" quat="0.257844 -0.232503 0.100447 0.9324" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0428471 0.0183779 0.001" pos="0.0478647 -0.636449 0.57585" quat="0.914895 0.0773006 -0.00261787 -0.396214" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0736014 0.0273297 0.001" pos="0.196617 -0.359415 0.75057" quat="0.62529 -0.482802 -0.347603 -0.505061" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0470142 0.020341 0.001" pos="0.233858 -0.342747 0.687859" quat="0.924644 0.0844191 -0.371174 0.0117057" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0620683 0.0211002 0.001" pos="0.251013 -0.553856 0.681118" quat="0.85771 -0.389608 0.266037 -0.204364" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0779982 0.032471 0.001" pos="0.0595194 -0.671976 0.602976" quat="0.259921 0.515235 -0.365503 0.73033" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0872708 0.0324741 0.001" pos="0.0827612 -0.414589 0.603105" quat="0.886685 -0.352288 -0.0745326 0.290046" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.121107 0.0416937 0.001" pos="0.0301203 -0.78596 0.512588" quat="0.58675 -0.022269 -0.0844091 -0.805049" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0944832 0.0374175 0.001" pos="0.0458245 -0.211525 0.466456" quat="0.889461 -0.085752 0.153179 0.42195" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.111216 0.0497206 0.001" pos="0.298794 -0.293298 0.625608" quat="0.948854 0.264296 0.146095 0.0920877" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.119967 0.0468442 0.001" pos="-0.0563899 -0.207861 0.564627" quat="0.582521 -0.13099 0.304926 0.741978" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0832457 0.0315199 0.001" pos="0.0109036 -0.690335 0.557703" quat="0.683294 0.216723 -0.0607345 -0.694587" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.120339 0.0469406 0.001" pos="0.290781 -0.534319 0.711488" quat="0.964206 -0.0012357 -0.0637862 -0.257365" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0821718 0.0286454 0.001" pos="0.155157 -0.439644 0.748172" quat="0.446233 0.43158 -0.0936231 0.778363" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.111064 0.0334812 0.001" pos="0.0826804 -0.404413 0.771209" quat="0.132252 0.303508 0.381575 0.863014" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0563475 0.0171255 0.001" pos="0.234199 -0.503534 0.634461" quat="0.792716 0.590393 0.0358215 -0.147497" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0816178 0.0343743 0.001" pos="-0.00547116 -0.417386 0.652264" quat="0.483388 -0.0283844 -0.498733 0.718885" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0518848 0.0176778 0.001" pos="0.00812308 -0.439766 0.704987" quat="0.514371 -0.183272 -0.136082 -0.826629" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0692531 0.0224848 0.001" pos="-0.0352598 -0.27981 0.602126" quat="0.626035 -0.0232921 0.194497 0.75479" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0569326 0.024106 0.001" pos="0.126642 -0.321752 0.727197" quat="0.0409982 0.392235 -0.0173791 0.918787" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0938291 0.0408693 0.001" pos="0.279264 -0.306332 0.709088" quat="0.967964 0.0672531 -0.234896 0.0578419" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0864621 0.0358962 0.001" pos="0.132728 -0.60868 0.541972" quat="0.960588 -0.144549 0.202857 -0.123388" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.101166 0.0432791 0.001" pos="0.296678 -0.452174 0.712067" quat="0.983035 0.176278 0.0324843 0.038901" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.105632 0.043853 0.001" pos="0.110799 -0.455475 0.588365" quat="0.921328 0.338662 0.013002 0.190506" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0420898 0.015 0.001" pos="0.223836 -0.384169 0.698491" quat="0.741237 0.247427 0.350948 0.515929" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0417846 0.0170339 0.001" pos="-0.122591 -0.286032 0.485015" quat="0.0947061 -0.323619 0.195362 0.920943" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0492383 0.0163341 0.001" pos="-0.0700136 -0.504618 0.596836" quat="0.162682 -0.00470408 -0.281304 0.945717" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0657962 0.0257323 0.001" pos="-0.0744843 -0.216588 0.511426" quat="0.689246 0.0467664 0.263356 0.673347" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0857896 0.0384734 0.001" pos="0.274229 -0.546652 0.665012" quat="0.967854 0.0161811 0.140711 -0.207841" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.124347 0.0481769 0.001" pos="-0.0251823 -0.273586 0.716235" quat="0.551331 0.122953 -0.253651 0.785225" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.117653 0.043821 0.001" pos="0.291799 -0.53378 0.730762" quat="0.922396 0.0600905 -0.176062 -0.338493" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0843651 0.0264065 0.001" pos="-0.0512497 -0.401938 0.711178" quat="0.148533 -0.30788 -0.176978 -0.922945" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.112021 0.0423978 0.001" pos="-0.0334919 -0.403469 0.644922" quat="0.473195 0.121551 -0.23199 0.841126" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0577069 0.0216843 0.001" pos="0.0256142 -0.351036 0.672879" quat="0.850282 -0.156917 -0.488919 -0.115567" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0425475 0.0177057 0.001" pos="0.138444 -0.316002 0.723513" quat="0.271412 0.29108 -0.572262 0.717025" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0532024 0.0233249 0.001" pos="0.0255151 -0.605502 0.617467" quat="0.750213 0.0816527 -0.45685 -0.470957" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0724202 0.0300785 0.001" pos="-0.0488297 -0.663469 0.557282" quat="0.681141 0.0492994 -0.277489 -0.675734" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0657093 0.0273963 0.001" pos="0.0127453 -0.646298 0.600023" quat="0.546991 -0.258326 -0.0113937 -0.796203" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0781885 0.0267372 0.001" pos="0.300676 -0.436949 0.687583" quat="0.977775 0.155008 0.14004 -0.0178117" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0745506 0.0235169 0.001" pos="-0.0379325 -0.554845 0.624689" quat="0.680599 -0.213356 -0.671258 0.201685" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.112899 0.0498132 0.001" pos="0.0485751 -0.52681 0.697189" quat="0.79755 0.160371 -0.33921 0.472368" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0474406 0.0203142 0.001" pos="0.180553 -0.573099 0.707899" quat="0.61387 0.167399 -0.220754 -0.739195" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0910734 0.0402869 0.001" pos="0.0399172 -0.234319 0.432045" quat="0.864164 0.14288 0.423509 0.231181" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.104393 0.0403659 0.001" pos="-0.0917307 -0.605995 0.5839" quat="0.351847 -0.125743 0.169769 -0.911905" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0694751 0.0213864 0.001" pos="0.217054 -0.496045 0.771098" quat="0.401602 -0.62814 0.102153 -0.658575" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0674996 0.024099 0.001" pos="-0.00428257 -0.514725 0.681332" quat="0.66824 -0.185919 -0.497618 -0.520831" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.051698 0.0202642 0.001" pos="-0.0704831 -0.257296 0.573796" quat="0.70861 0.132062 -0.491898 0.488331" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0765656 0.023379 0.001" pos="0.0771484 -0.404287 0.58193" quat="0.799427 -0.137392 0.113885 0.573646" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.060634 0.0251074 0.001" pos="0.232572 -0.385091 0.66773" quat="0.760322 -0.37887 -0.0252655 0.527001" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0979941 0.0344169 0.001" pos="-0.00905464 -0.523603 0.691306" quat="0.320699 -0.467674 -0.292329 -0.77005" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0626482 0.0274673 0.001" pos="-0.061807 -0.624484 0.577063" quat="0.202227 -0.0844936 0.267834 -0.938205" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0507167 0.0157538 0.001" pos="0.246636 -0.299319 0.64874" quat="0.989433 -0.0408024 0.0752869 0.117" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.124907 0.0400873 0.001" pos="0.0386367 -0.193096 0.42222" quat="0.838982 -0.0693651 0.313684 0.439204" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0842173 0.0299857 0.001" pos="0.26949 -0.505298 0.724269" quat="0.956056 0.189177 -0.090357 -0.20495" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0930777 0.0358034 0.001" pos="-0.021277 -0.536184 0.682972" quat="0.234679 0.559687 0.294543 0.738187" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.122475 0.0445393 0.001" pos="0.0786695 -0.523849 0.76816" quat="0.0971168 -0.358562 -0.00890558 -0.928398" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.12322 0.05 0.001" pos="0.0237216 -0.801539 0.481384" quat="0.595811 0.0886503 0.0827658 -0.793915" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0713861 0.0318767 0.001" pos="0.255347 -0.45678 0.728239" quat="0.927717 0.0589343 -0.113796 0.350597" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0869307 0.0380785 0.001" pos="-0.0294194 -0.239335 0.574372" quat="0.654684 -0.063331 0.359863 0.661723" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0595765 0.0180064 0.001" pos="0.0625087 -0.543369 0.64975" quat="0.728088 -0.351966 -0.182321 -0.559256" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0563117 0.02189 0.001" pos="0.0390516 -0.610866 0.60267" quat="0.82105 0.0058197 -0.346245 -0.453826" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.121729 0.0423322 0.001" pos="0.33607 -0.472148 0.681414" quat="0.926475 -0.352061 0.112002 -0.07178" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0762866 0.0282777 0.001" pos="-0.0697492 -0.591275 0.598003" quat="0.339926 0.22067 -0.613725 -0.677566" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0642871 0.0285378 0.001" pos="-0.0515301 -0.514699 0.59089" quat="0.268001 0.0623032 -0.18123 0.944166" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0810332 0.0305868 0.001" pos="0.032572 -0.397789 0.588661" quat="0.683478 0.0491596 0.130175 0.716586" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.120689 0.0452874 0.001" pos="0.0937925 -0.797498 0.471391" quat="0.716497 0.149387 0.0456126 -0.679879" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0484074 0.0212293 0.001" pos="0.0600635 -0.523784 0.611236" quat="0.774248 -0.0306654 -0.293361 0.559946" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0961456 0.0318356 0.001" pos="0.281695 -0.48991 0.64021" quat="0.95172 0.276425 0.0452765 -0.125571" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.118315 0.0417027 0.001" pos="0.0532196 -0.46624 0.652026" quat="0.720707 -0.0968616 -0.435653 0.530477" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0959471 0.0396419 0.001" pos="0.195423 -0.64037 0.498008" quat="0.952409 0.255784 0.114191 0.120218" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.066974 0.0265755 0.001" pos="0.117901 -0.417933 0.735631" quat="0.327857 0.17397 -0.0871379 0.924473" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.069507 0.0312185 0.001" pos="0.0744397 -0.318552 0.648664" quat="0.897011 0.0183294 -0.0188943 0.441224" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0937548 0.038399 0.001" pos="0.13076 -0.374752 0.723832" quat="0.253741 0.411954 0.427958 0.763388" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0886421 0.0289732 0.001" pos="0.269238 -0.306533 0.716837" quat="0.846698 0.443736 -0.240026 0.169082" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0635089 0.019611 0.001" pos="-0.0452524 -0.297076 0.590464" quat="0.537342 -0.0967367 0.130597 0.827557" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0768059 0.030316 0.001" pos="0.0619341 -0.499291 0.626042" quat="0.751318 -0.122687 -0.385483 0.521414" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.109191 0.0341898 0.001" pos="0.187143 -0.262658 0.751767" quat="0.61939 0.283363 -0.388548 0.620558" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.111111 0.0347513 0.001" pos="-0.00543732 -0.496528 0.711822" quat="0.57184 -0.178041 -0.0914143 -0.795578" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.099219 0.035111 0.001" pos="-0.0469679 -0.236223 0.621531" quat="0.618214 0.155539 0.388655 0.665257" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0532213 0.0218528 0.001" pos="0.0940661 -0.419286 0.667744" quat="0.951233 -0.172039 0.0951712 -0.237698" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.075198 0.0268771 0.001" pos="-0.0811317 -0.386281 0.629802" quat="0.143081 -0.226784 -0.369069 -0.889879" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0425623 0.0163202 0.001" pos="0.188354 -0.308769 0.603285" quat="0.719128 -0.325554 0.267773 0.55242" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0702191 0.0233275 0.001" pos="0.0624057 -0.431766 0.578779" quat="0.862817 0.357925 0.204812 0.292384" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0622465 0.0249654 0.001" pos="-0.00272076 -0.598809 0.626776" quat="0.674743 -0.321182 0.119016 -0.653758" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.123485 0.05 0.001" pos="0.0641242 -0.4417 0.789058" quat="0.164102 0.225156 -0.326523 0.903193" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0516974 0.0186598 0.001" pos="0.120546 -0.290585 0.700441" quat="0.240051 0.115994 -0.126218 0.955505" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.1235 0.0381745 0.001" pos="0.160665 -0.616751 0.602402" quat="0.901321 0.183553 -0.246185 0.305486" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.108256 0.0347845 0.001" pos="-0.0104729 -0.223826 0.62984" quat="0.745815 -0.0710603 0.0619468 0.659449" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0788041 0.0331191 0.001" pos="0.128874 -0.456784 0.574629" quat="0.921358 0.28461 0.249532 0.0884921" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.104424 0.0334269 0.001" pos="-0.0548691 -0.415272 0.645695" quat="0.558324 0.134927 0.016654 0.818408" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0775309 0.0248796 0.001" pos="0.0287614 -0.525187 0.692511" quat="0.604597 -0.201855 -0.561113 -0.528081" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0844326 0.0333538 0.001" pos="0.112677 -0.627892 0.59592" quat="0.858812 -0.0296621 -0.414023 0.300244" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.117915 0.05 0.001" pos="-0.144101 -0.65268 0.475789" quat="0.300484 0.228805 0.0449365 -0.924845" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0552145 0.0243522 0.001" pos="-0.0234792 -0.539652 0.60035" quat="0.25967 0.44874 0.198538 0.831737" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.107605 0.0408401 0.001" pos="-0.0994918 -0.693743 0.523954" quat="0.549976 0.026263 0.0610664 -0.832531" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0694708 0.0310071 0.001" pos="-0.0897527 -0.560788 0.624437" quat="0.219646 0.0304504 -0.311357 -0.924059" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0638374 0.0213481 0.001" pos="0.0821302 -0.747261 0.428042" quat="0.636784 0.248885 0.251305 -0.685133" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0947006 0.0395057 0.001" pos="-0.126083 -0.520382 0.644029" quat="0.0129895 0.03902 0.232519 0.971722" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.104343 0.0448342 0.001" pos="0.00797248 -0.233303 0.631411" quat="0.789105 -0.0982718 0.00435805 0.606331" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.044244 0.0158044 0.001" pos="0.0890871 -0.479355 0.573207" quat="0.970247 0.00293566 0.204274 0.129942" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0500509 0.0214968 0.001" pos="0.0692323 -0.611566 0.618981" quat="0.930305 0.330337 -0.159403 0.000555443" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0418574 0.0167003 0.001" pos="0.00850706 -0.289771 0.595438" quat="0.8024 -0.207265 0.11874 0.546896" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.107943 0.0462452 0.001" pos="-0.10538 -0.487827 0.673903" quat="0.0941877 -0.259422 -0.107492 -0.955131" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0528532 0.0225759 0.001" pos="-0.0640498 -0.327734 0.59152" quat="0.328683 -0.0927372 0.132568 0.93048" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0552213 0.0198542 0.001" pos="0.0422397 -0.600159 0.627464" quat="0.821335 0.0206486 -0.353868 -0.446945" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0403614 0.0169851 0.001" pos="-0.0558278 -0.323851 0.677609" quat="-0.0961071 -0.382062 0.441556 -0.806114" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0978514 0.0372432 0.001" pos="0.305623 -0.350104 0.664942" quat="0.92266 0.36895 -0.100652 -0.0494389" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0888864 0.029604 0.001" pos="0.153223 -0.64397 0.519284" quat="0.895653 0.368343 -0.198429 0.150848" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.084689 0.0355955 0.001" pos="-0.107256 -0.495236 0.618745" quat="0.106301 0.113787 0.51705 0.841672" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0956765 0.0326349 0.001" pos="0.0940934 -0.617782 0.610875" quat="0.692369 -0.616851 0.0275587 -0.373311" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.111073 -0.331531 0.3" quat="0.970213 0 0 -0.242252" material="board"/>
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
    <body name="avocado" pos="-0.00107283 -0.371531 0.521363" quat="0.992405 0.121694 -0.0179948 0">
      <geom name="avocado_body" type="ellipsoid" size="0.018763 0.018763 0.0212348" pos="0 0 -0.00162316" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0170519 0.0170519 0.0207234" pos="0 0 0.00213457" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.020858 -0.00172316 0.000584648 0.0475756" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00172316 0.000584648 0.0475756 -0.00689262 0.00233859 0.0742932" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00689262 0.00233859 0.0742932 -0.0155084 0.00526184 0.101011" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0287466 0.0262202 0.520462" xyaxes="-0.997588 -0.0694078 0 -0.000156805 0.00225374 0.999997" fovy="69.4"/>
  </worldbody>
</mujoco>
