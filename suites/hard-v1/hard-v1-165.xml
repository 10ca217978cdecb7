<mujoco model="hard-v1-165">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.255516" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.255516 -0.120653 -0.594613 0.508079" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.120653 -0.594613 0.508079 -0.13964 -0.67569 0.724484" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.13964 -0.67569 0.724484 -0.141158 -0.651492 0.874758" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.13964 -0.67569 0.724484 -0.205551 -0.648002 0.886335" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.120653 -0.594613 0.508079 -0.145533 -0.610724 0.707337" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.145533 -0.610724 0.707337 -0.122395 -0.613444 0.834388" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.145533 -0.610724 0.707337 -0.223774 -0.613629 0.813373" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="-0.120653 -0.594613 0.508079 -0.304149 -0.548412 0.621832" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.304149 -0.548412 0.621832 -0.465013 -0.531754 0.64228" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.304149 -0.548412 0.621832 -0.460034 -0.554084 0.660213" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.012" fromto="0.01 -0.5 0.255516 -0.00431992 -0.611337 0.42289" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00848528" fromto="-0.00431992 -0.611337 0.42289 0.0778911 -0.6712 0.515481" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.006" fromto="0.0778911 -0.6712 0.515481 0.167181 -0.673042 0.575803" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="0.0778911 -0.6712 0.515481 0.102384 -0.724504 0.606934" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="-0.00431992 -0.611337 0.42289 -0.0839842 -0.719636 0.477371" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="-0.0839842 -0.719636 0.477371 -0.14385 -0.816534 0.475421" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.006" fromto="-0.0839842 -0.719636 0.477371 -0.129568 -0.805554 0.498403" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.255516 0.068703 -0.578844 0.448476" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="0.068703 -0.578844 0.448476 0.110447 -0.652916 0.576032" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.110447 -0.652916 0.576032 0.167146 -0.642751 0.669362" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.110447 -0.652916 0.576032 0.184412 -0.673525 0.632055" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.068703 -0.578844 0.448476 0.104654 -0.692095 0.554179" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.104654 -0.692095 0.554179 0.0914033 -0.734765 0.656408" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.104654 -0.692095 0.554179 0.0978129 -0.773223 0.618399" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.104654 -0.692095 0.554179 0.189676 -0.739424 0.629499" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.068703 -0.578844 0.448476 0.0596466 -0.555371 0.580409" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.0596466 -0.555371 0.580409 0.0548145 -0.57323 0.680034" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.0596466 -0.555371 0.580409 0.0650981 -0.498004 0.657386" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.255516 0.0428659 -0.488217 0.470276" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="0.0428659 -0.488217 0.470276 0.0957907 -0.52408 0.595371" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.0957907 -0.52408 0.595371 0.156874 -0.533079 0.654674" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.0957907 -0.52408 0.595371 0.161488 -0.519778 0.666301" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.0957907 -0.52408 0.595371 0.152301 -0.496987 0.67338" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="0.0428659 -0.488217 0.470276 0.0208032 -0.471668 0.598041" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.0208032 -0.471668 0.598041 0.0212423 -0.411645 0.67407" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.0208032 -0.471668 0.598041 -0.022269 -0.468014 0.666646" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="0.0208032 -0.471668 0.598041 0.0302023 -0.428281 0.670374" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="0.0428659 -0.488217 0.470276 0.0240055 -0.411399 0.575605" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="0.0240055 -0.411399 0.575605 -0.0101031 -0.3636 0.632994" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="0.0240055 -0.411399 0.575605 0.0539205 -0.380463 0.653671" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="0.0240055 -0.411399 0.575605 -0.0248485 -0.3589 0.637924" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.012" fromto="0.01 -0.5 0.255516 -0.025497 -0.434221 0.531627" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00848528" fromto="-0.025497 -0.434221 0.531627 0.0276494 -0.389795 0.725152" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.006" fromto="0.0276494 -0.389795 0.725152 0.0327503 -0.37308 0.743106" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.006" fromto="0.0276494 -0.389795 0.725152 0.0233094 -0.377053 0.751563" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00848528" fromto="-0.025497 -0.434221 0.531627 -0.0702588 -0.420215 0.745364" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00489898" fromto="-0.0702588 -0.420215 0.745364 -0.0866141 -0.436832 0.833996" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.00489898" fromto="-0.0702588 -0.420215 0.745364 -0.110322 -0.438369 0.831431" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.00489898" fromto="-0.0702588 -0.420215 0.745364 -0.0662218 -0.429402 0.827971" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.003" fromto="0.0302023 -0.428281 0.670374 0.0383401 -0.416277 0.66779" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0486911 0.019086 0.001" pos="-0.08106 -0.660986 0.838714" quat="0.909038 -0.0404407 -0.0400539 -0.412808" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0773636 0.0347305 0.001" pos="0.0647561 -0.545885 0.736369" quat="0.676019 -0.202845 -0.474684 -0.525858" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0485324 0.0212558 0.001" pos="0.214324 -0.621268 0.648784" quat="0.829927 -0.252779 -0.296092 0.399567" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0585211 0.0260559 0.001" pos="-0.0796357 -0.844451 0.479215" quat="0.867616 -0.0734597 0.146846 -0.469343" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.108421 0.0340448 0.001" pos="-0.494794 -0.651384 0.609548" quat="0.506477 0.00523872 0.347199 -0.789244" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0852918 0.0328022 0.001" pos="-0.197626 -0.390328 0.827383" quat="0.168559 -0.177895 -0.674793 0.696129" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0716455 0.0229347 0.001" pos="0.0218863 -0.771554 0.652547" quat="0.0476354 -0.236446 -0.0514507 -0.969111" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0427146 0.015 0.001" pos="0.0776072 -0.332002 0.636095" quat="0.847936 0.0105461 0.143146 0.510297" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.11603 0.0437247 0.001" pos="-0.525985 -0.441176 0.667476" quat="0.457405 0.196369 0.290023 0.817378" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0696578 0.0298435 0.001" pos="-0.113327 -0.848566 0.432901" quat="0.731583 0.132086 0.40549 -0.5319" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0744768 0.0223458 0.001" pos="-0.162308 -0.509037 0.815549" quat="0.446768 0.082361 0.0194608 -0.890638" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.070011 0.0217934 0.001" pos="-0.163366 -0.577242 0.873475" quat="0.721779 0.374304 0.105554 0.57253" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0720403 0.0296518 0.001" pos="0.173228 -0.433607 0.621348" quat="0.718787 -0.465922 -0.126466 0.500268" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.085014 0.0314262 0.001" pos="-0.0267061 -0.627824 0.680212" quat="0.298921 -0.026492 -0.0842086 -0.950186" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.097737 0.0387511 0.001" pos="0.146716 -0.43971 0.67793" quat="0.914737 0.273517 -0.186811 -0.2314" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0595223 0.0213192 0.001" pos="-0.15589 -0.382982 0.826604" quat="0.386267 -0.0288634 -0.228916 0.893063" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0428961 0.015 0.001" pos="-0.200172 -0.569546 0.834637" quat="0.74997 0.221873 -0.241419 0.574486" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0911385 0.0323833 0.001" pos="-0.0127515 -0.553644 0.687148" quat="0.372929 -0.0889339 -0.776067 -0.500734" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.113726 0.0433803 0.001" pos="-0.0138173 -0.545477 0.847106" quat="0.928661 -0.24358 -0.119532 0.252924" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0848717 0.0298377 0.001" pos="0.139052 -0.622991 0.700088" quat="0.886226 0.369232 -0.196328 -0.199315" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.119515 0.05 0.001" pos="0.274099 -0.547377 0.648719" quat="0.731384 0.648861 -0.0593505 -0.201332" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0704934 0.0295307 0.001" pos="0.210639 -0.581841 0.634334" quat="0.812444 -0.407234 -0.0962929 0.405984" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0690322 0.0255653 0.001" pos="-0.493181 -0.59816 0.601868" quat="0.429674 0.221654 0.355832 -0.799771" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0794244 0.0259907 0.001" pos="0.0112716 -0.389643 0.69592" quat="0.788177 -0.0374384 -0.332324 0.516659" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.065058 0.0233692 0.001" pos="0.129336 -0.664917 0.664237" quat="0.787077 0.285108 -0.237881 0.492581" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0640808 0.0237759 0.001" pos="0.156177 -0.801177 0.653282" quat="0.586937 0.119951 -0.491987 -0.631717" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0555097 0.0198607 0.001" pos="0.000897148 -0.408795 0.689494" quat="0.762456 -0.187686 -0.423401 0.451848" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0471834 0.0164743 0.001" pos="-0.410963 -0.493525 0.600111" quat="0.261535 -0.471231 -0.375339 0.754097" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.107591 0.0369677 0.001" pos="0.177046 -0.470936 0.634472" quat="0.979134 0.0715604 0.00501997 0.190132" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.104827 0.0373632 0.001" pos="0.1731 -0.391503 0.647936" quat="0.989532 -0.134629 0.0299651 -0.0424794" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.115533 0.0370996 0.001" pos="-0.089042 -0.401971 0.716499" quat="0.149419 0.144622 -0.273459 0.939137" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.102319 0.0360327 0.001" pos="-0.222864 -0.731022 0.87496" quat="0.345938 0.174188 -0.766444 -0.512395" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0516165 0.0211732 0.001" pos="-0.438882 -0.600263 0.6859" quat="0.535233 -0.103359 -0.382483 -0.746023" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.104788 0.0408499 0.001" pos="0.151243 -0.837901 0.651625" quat="0.828681 -0.249261 0.158437 -0.475452" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0952012 0.0315781 0.001" pos="-0.221976 -0.766025 0.462953" quat="0.024463 0.0562107 0.393821 -0.91714" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0659192 0.0292599 0.001" pos="0.130837 -0.562503 0.70233" quat="0.840526 0.511877 -0.109209 0.139897" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0901784 0.0344668 0.001" pos="-0.076804 -0.541209 0.842459" quat="0.730863 -0.111692 0.0475895 -0.67164" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.120037 0.0382287 0.001" pos="0.195605 -0.514682 0.662177" quat="0.796976 0.049109 0.0039532 0.601999" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.099698 0.0405155 0.001" pos="0.0301327 -0.823132 0.624949" quat="0.468963 -0.0714916 0.289716 -0.831281" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0410348 0.015 0.001" pos="0.128897 -0.608404 0.682981" quat="0.385189 0.343581 -0.011888 0.856411" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0502069 0.0200547 0.001" pos="-0.22385 -0.591052 0.865802" quat="0.466742 -0.294828 -0.410159 0.725946" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.099995 0.0393303 0.001" pos="0.243017 -0.567615 0.67587" quat="0.925579 -0.194256 0.0554896 -0.320139" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.056052 0.019011 0.001" pos="-0.186193 -0.806486 0.536581" quat="-0.0382653 -0.288996 0.252694 -0.922585" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0814635 0.0271274 0.001" pos="-0.116306 -0.352322 0.844852" quat="0.430561 0.244402 0.0643615 0.866454" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0651694 0.0234219 0.001" pos="-0.00612605 -0.456578 0.72841" quat="0.239005 -0.522139 0.0465287 -0.817363" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0476844 0.0212791 0.001" pos="-0.0377598 -0.375549 0.751055" quat="0.0456685 0.0435482 -0.157759 0.985459" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0739096 0.0274877 0.001" pos="-0.463847 -0.605829 0.71427" quat="0.457045 -0.300682 -0.232726 -0.804076" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.12249 0.0380647 0.001" pos="-0.424834 -0.418276 0.647853" quat="0.529982 0.100267 0.035733 0.841302" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0570148 0.0178503 0.001" pos="-0.0196311 -0.481663 0.824229" quat="0.900898 -0.127017 -0.00965597 -0.414918" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0504855 0.0204006 0.001" pos="-0.0975612 -0.859825 0.480552" quat="0.807687 0.303347 -0.0209732 -0.505155" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.050737 0.0189575 0.001" pos="-0.0303005 -0.461038 0.857748" quat="0.933194 -0.239736 -0.134063 -0.231736" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.115389 0.0477039 0.001" pos="-0.0337245 -0.688922 0.758354" quat="0.915425 0.250026 -0.123606 -0.290181" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0550727 0.0166163 0.001" pos="-0.49825 -0.583146 0.609173" quat="0.338375 0.335878 0.235727 -0.84683" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0992862 0.0386373 0.001" pos="0.194353 -0.406752 0.625223" quat="0.856346 -0.0175495 0.15589 0.491998" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.121621 0.0482238 0.001" pos="0.106254 -0.511971 0.736043" quat="0.881629 0.10282 -0.385105 -0.252689" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.081099 0.0290571 0.001" pos="-0.294755 -0.683501 0.882149" quat="0.156511 0.106671 -0.454163 -0.870552" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.124044 0.0439621 0.001" pos="0.148177 -0.626986 0.686817" quat="0.823828 -0.0124879 -0.418727 0.381864" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.064693 0.0201624 0.001" pos="0.00960556 -0.542321 0.653669" quat="0.513634 -0.498863 0.220869 -0.662218" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0420151 0.015 0.001" pos="0.0581251 -0.526841 0.706074" quat="0.399551 -0.528402 -0.0842445 -0.744347" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0559112 0.0178986 0.001" pos="-0.0868179 -0.490656 0.778528" quat="0.568104 -0.229379 0.182781 -0.768918" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0478274 0.0210141 0.001" pos="0.205694 -0.55266 0.621814" quat="0.950513 -0.0568405 0.265573 -0.150882" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.119063 0.0395587 0.001" pos="0.0234973 -0.366677 0.741539" quat="0.782827 0.240564 -0.19046 0.541327" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.050912 0.0226859 0.001" pos="-0.0541121 -0.386565 0.855616" quat="0.853141 0.0473048 -0.272319 0.442441" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.104173 0.0330354 0.001" pos="-0.512714 -0.499252 0.736509" quat="0.262995 0.413876 -0.195363 0.849337" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0741171 0.0284338 0.001" pos="-0.0453843 -0.383581 0.670177" quat="0.576763 0.14033 0.110014 0.797213" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.118089 0.0406964 0.001" pos="0.220807 -0.677884 0.619238" quat="0.959499 0.213907 -0.0971647 0.155447" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.106153 0.0434014 0.001" pos="0.126415 -0.476685 0.719104" quat="0.949607 0.0148222 -0.254348 -0.182574" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0875002 0.0340896 0.001" pos="0.0353349 -0.792483 0.582506" quat="0.453972 -0.0216235 0.0283184 -0.890303" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0552361 0.0167752 0.001" pos="-0.00722736 -0.466129 0.837228" quat="0.870596 -0.402774 0.0485715 -0.278347" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0724151 0.0235564 0.001" pos="0.230237 -0.737396 0.593819" quat="0.814419 0.314369 0.0830218 -0.480625" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0400724 0.015 0.001" pos="0.0345956 -0.464383 0.62962" quat="0.426991 -0.224338 -0.17712 0.857893" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0721294 0.0234379 0.001" pos="-0.158224 -0.576944 0.850293" quat="0.758188 -0.248327 -0.329952 0.504595" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0459289 0.017187 0.001" pos="0.138239 -0.696295 0.669897" quat="0.528199 -0.387106 0.0276567 -0.755241" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0985884 0.0427816 0.001" pos="-0.529898 -0.557995 0.731743" quat="0.0592023 -0.459217 0.138672 -0.875434" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.100284 0.0310759 0.001" pos="-0.041254 -0.491511 0.722143" quat="0.259658 -0.373543 -0.0901642 -0.885954" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0996195 0.0328129 0.001" pos="-0.0534039 -0.70063 0.826097" quat="0.87569 0.225216 -0.164177 -0.394324" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.046637 0.0171869 0.001" pos="0.155391 -0.771397 0.606554" quat="0.875246 -0.427024 0.0199546 -0.226269" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0992026 0.0396202 0.001" pos="-0.0878874 -0.286296 0.576305" quat="0.442782 -0.167178 0.296029 0.829676" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.087351 0.0369753 0.001" pos="0.106584 -0.715846 0.693728" quat="0.508162 -0.276051 -0.231276 -0.782354" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.119644 0.0435757 0.001" pos="-0.0902351 -0.274701 0.559487" quat="0.438956 -0.216709 0.192746 0.850414" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0463301 0.015 0.001" pos="-0.424816 -0.574272 0.597309" quat="0.178072 0.439835 -0.0652799 -0.877823" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.065752 0.0197773 0.001" pos="-0.154152 -0.544813 0.862712" quat="0.524702 0.167496 -0.0687041 0.831813" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0786727 0.0247278 0.001" pos="-0.480072 -0.557235 0.561118" quat="0.0132006 0.489206 -0.217106 -0.844611" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.120474 0.0421274 0.001" pos="0.0984698 -0.541417 0.776819" quat="0.19544 -0.524491 -0.156679 -0.813735" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0726977 0.0234398 0.001" pos="0.239411 -0.712487 0.566222" quat="0.95866 0.164689 0.230571 0.0261774" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.119688 0.05 0.001" pos="-0.130808 -0.847638 0.355485" quat="0.65644 0.226592 0.504415 -0.513136" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0511831 0.0176975 0.001" pos="-0.458141 -0.507941 0.585469" quat="0.392477 -0.345458 0.301562 0.797296" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0440176 0.0158311 0.001" pos="0.187484 -0.730836 0.636071" quat="0.70379 0.245111 -0.289203 -0.600801" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.123659 0.05 0.001" pos="-0.0903184 -0.466421 0.705901" quat="0.091127 -0.275585 -0.130076 -0.948066" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0796473 0.0270839 0.001" pos="0.16631 -0.618098 0.488707" quat="0.913821 0.108767 0.276582 0.276772" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0813586 0.0271519 0.001" pos="0.0297855 -0.546455 0.728815" quat="0.415005 -0.383831 -0.265801 -0.780894" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.100946 0.0388051 0.001" pos="-0.510805 -0.477341 0.729033" quat="0.423609 0.306191 -0.0925774 0.847485" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.120798 0.049194 0.001" pos="-0.11834 -0.429766 0.658555" quat="0.209862 -0.146621 -0.0626213 -0.964644" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.104935 0.0371837 0.001" pos="-0.182673 -0.533432 0.899884" quat="0.746653 -0.148271 -0.247015 0.59959" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0787434 0.0268519 0.001" pos="-0.144606 -0.367265 0.83701" quat="0.234677 0.336717 0.506241 0.758465" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0978393 0.0349229 0.001" pos="-0.0139746 -0.372544 0.891643" quat="0.827872 0.369458 -0.12925 0.401775" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.109525 0.0443024 0.001" pos="-0.0625949 -0.906495 0.525243" quat="0.875691 -0.020824 -0.112776 -0.469055" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0836725 0.028115 0.001" pos="0.0848224 -0.483225 0.690431" quat="0.763981 0.245757 -0.0952732 0.588948" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.11521 0.05 0.001" pos="-0.00846285 -0.774444 0.649922" quat="0.176916 -0.216286 0.148127 -0.948672" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.060488 0.0193872 0.001" pos="-0.0792254 -0.617778 0.83446" quat="0.906474 0.291558 0.00880023 0.305322" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.100837 0.0446794 0.001" pos="0.233086 -0.569814 0.581887" quat="0.925491 -0.216524 0.288439 -0.115698" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0506836 0.0217739 0.001" pos="0.165658 -0.730591 0.614779" quat="0.74891 -0.101081 0.0474834 -0.653194" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.107723 0.0471589 0.001" pos="0.237161 -0.738854 0.658376" quat="0.902103 -0.0655877 0.0206757 -0.426006" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0916598 0.037055 0.001" pos="-0.0658564 -0.284508 0.576773" quat="0.503929 -0.185443 0.219981 0.814417" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0487431 0.0173296 0.001" pos="-0.154614 -0.48027 0.815566" quat="0.340247 0.16042 -0.13629 -0.916473" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.10503 0.0336188 0.001" pos="-0.524304 -0.546734 0.56106" quat="0.170278 -0.428836 0.266283 0.846285" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0826326 0.0313385 0.001" pos="0.0343775 -0.702403 0.67063" quat="-0.0100033 0.398103 0.268816 0.877013" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0913208 0.0396059 0.001" pos="-0.0657078 -0.582594 0.859001" quat="0.920075 0.0827283 -0.0403905 0.380771" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0438852 0.015 0.001" pos="0.0939601 -0.530787 0.679125" quat="0.893544 -0.153551 -0.284617 0.311439" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0624211 0.0268362 0.001" pos="-0.243007 -0.589756 0.857027" quat="0.447074 -0.0632179 -0.000670979 0.89226" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0857805 0.0340388 0.001" pos="-0.0353795 -0.644926 0.795256" quat="0.973977 0.154337 -0.0551674 -0.156541" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.06903 0.0280166 0.001" pos="0.131724 -0.564249 0.707509" quat="0.627653 -0.313872 -0.24101 -0.670411" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0594734 0.0235262 0.001" pos="0.169395 -0.565204 0.628654" quat="0.912204 -0.183797 0.0227879 -0.365492" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.104086 0.0458498 0.001" pos="0.143415 -0.621838 0.633629" quat="0.851633 0.0492042 -0.35237 0.384883" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.055741 0.0212665 0.001" pos="0.212918 -0.71742 0.545641" quat="0.8774 0.240506 0.131663 -0.393689" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0447603 0.0164174 0.001" pos="-0.195697 -0.708987 0.869317" quat="0.662442 -0.0222605 -0.29244 -0.689314" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0569224 0.023822 0.001" pos="0.000148412 -0.454741 0.839185" quat="0.963694 0.180816 -0.111274 -0.161917" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0481343 0.0202637 0.001" pos="-0.124652 -0.389081 0.77527" quat="0.302854 -0.0412934 -0.46251 0.832261" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0793797 0.0328108 0.001" pos="-0.181544 -0.57541 0.888629" quat="0.850716 -0.0020218 -0.469213 0.236891" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0574035 0.018853 0.001" pos="0.201881 -0.476576 0.649777" quat="0.883457 -0.174103 -0.046939 0.432423" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0819358 0.0263856 0.001" pos="-0.0876292 -0.52855 0.82415" quat="0.741998 -0.110821 -0.00759272 -0.661135" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.11852 0.048553 0.001" pos="-0.106001 -0.569595 0.904567" quat="0.884417 0.158613 -0.18774 0.396739" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0441279 0.0161529 0.001" pos="0.0140626 -0.373032 0.656841" quat="0.596202 -0.0897868 0.0722969 0.794515" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.072555 0.0313163 0.001" pos="-0.149617 -0.69259 0.860093" quat="0.580931 0.084052 -0.357762 -0.726265" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0854001 0.0339464 0.001" pos="-0.236413 -0.552473 0.884914" quat="0.572958 -0.134269 -0.172738 0.789843" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.111889 0.0392723 0.001" pos="-0.018634 -0.641257 0.906124" quat="0.907379 0.39933 -0.0977269 0.0874533" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.052408 0.0228698 0.001" pos="-0.492284 -0.532372 0.607823" quat="0.187953 -0.420743 0.0178055 0.887317" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.12213 0.036852 0.001" pos="-0.0935634 -0.593373 0.926605" quat="0.918887 0.115925 -0.260437 0.27273" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0609867 0.0268446 0.001" pos="-0.29101 -0.62848 0.783201" quat="0.0775532 0.195084 -0.117635 -0.970613" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0466249 0.0185459 0.001" pos="0.12794 -0.632886 0.715143" quat="0.0459996 0.432068 0.0927506 0.895879" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.117944 0.0450567 0.001" pos="-0.103533 -0.486093 0.824295" quat="0.604665 0.48344 0.264657 0.574999" material="leaf"/>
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
    <body name="avocado" pos="0.0434576 -0.383061 0.582538" quat="0.986604 0.145121 -0.0745212 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0216509 0.0216509 0.0378431" pos="0 0 -0.00018578" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0215151 0.0215151 0.0377846" pos="0 0 0.000244313" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0360289 0.000910415 -0.000810397 0.0543454" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000910415 -0.000810397 0.0543454 0.00364166 -0.00324159 0.0726619" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00364166 -0.00324159 0.0726619 0.00819374 -0.00729358 0.0909784" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0311778 -0.0663635 0.588888" xyaxes="-0.999249 -0.0387454 0 0.00077618 -0.0200178 0.999799" fovy="69.4"/>
  </worldbody>
</mujoco>
