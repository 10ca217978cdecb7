<mujoco model="hard-v2-233">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.275572" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.275572 -0.0328021 -0.633584 0.508365" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0328021 -0.633584 0.508365 -0.0165932 -0.764848 0.613974" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0165932 -0.764848 0.613974 0.0276113 -0.862471 0.656131" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0165932 -0.764848 0.613974 -0.0654712 -0.850603 0.698885" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.0328021 -0.633584 0.508365 -0.130918 -0.698855 0.643345" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.130918 -0.698855 0.643345 -0.201213 -0.783579 0.71029" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.130918 -0.698855 0.643345 -0.186029 -0.67818 0.768004" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="-0.0328021 -0.633584 0.508365 -0.0857782 -0.639446 0.673171" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.0857782 -0.639446 0.673171 -0.0755533 -0.682392 0.791776" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.0857782 -0.639446 0.673171 -0.123443 -0.600577 0.769589" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.0857782 -0.639446 0.673171 -0.109814 -0.611046 0.780689" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.275572 0.105303 -0.552608 0.437016" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="0.105303 -0.552608 0.437016 0.166763 -0.624703 0.550303" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="0.166763 -0.624703 0.550303 0.176033 -0.687834 0.638469" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.166763 -0.624703 0.550303 0.211403 -0.611712 0.640849" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.166763 -0.624703 0.550303 0.233338 -0.61431 0.629529" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.105303 -0.552608 0.437016 0.215446 -0.512425 0.523074" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.215446 -0.512425 0.523074 0.314047 -0.47663 0.536984" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.215446 -0.512425 0.523074 0.278508 -0.450772 0.573939" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.215446 -0.512425 0.523074 0.283314 -0.52101 0.593096" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.105303 -0.552608 0.437016 0.214541 -0.589247 0.475016" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.214541 -0.589247 0.475016 0.28615 -0.572191 0.486095" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.214541 -0.589247 0.475016 0.283456 -0.565271 0.512641" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.214541 -0.589247 0.475016 0.281287 -0.622307 0.482286" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.275572 0.0220734 -0.463027 0.445006" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="0.0220734 -0.463027 0.445006 -0.0222513 -0.417432 0.56392" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="-0.0222513 -0.417432 0.56392 -0.0205754 -0.396816 0.645276" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.006" fromto="-0.0222513 -0.417432 0.56392 -0.0701134 -0.360959 0.613051" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00848528" fromto="0.0220734 -0.463027 0.445006 -0.0155337 -0.401166 0.54752" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.0155337 -0.401166 0.54752 -0.000498582 -0.342088 0.600268" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.0155337 -0.401166 0.54752 -0.00650542 -0.341055 0.610627" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.0155337 -0.401166 0.54752 -0.0432473 -0.385439 0.636722" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.012" fromto="0.01 -0.5 0.275572 -0.059555 -0.47479 0.438331" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="-0.059555 -0.47479 0.438331 -0.0641291 -0.43803 0.572737" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="-0.0641291 -0.43803 0.572737 -0.0979622 -0.445679 0.653375" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="-0.0641291 -0.43803 0.572737 -0.101478 -0.42541 0.667644" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="-0.0641291 -0.43803 0.572737 -0.091055 -0.428636 0.656744" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="-0.059555 -0.47479 0.438331 -0.0910554 -0.4717 0.544071" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="-0.0910554 -0.4717 0.544071 -0.0788442 -0.454752 0.623248" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="-0.0910554 -0.4717 0.544071 -0.112425 -0.428223 0.590293" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="-0.0910554 -0.4717 0.544071 -0.0950938 -0.468866 0.613021" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.0069282" fromto="-0.059555 -0.47479 0.438331 -0.145937 -0.479242 0.503657" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="-0.145937 -0.479242 0.503657 -0.220738 -0.46101 0.510065" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="-0.145937 -0.479242 0.503657 -0.215474 -0.502296 0.538678" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.003" fromto="-0.117418 -0.606795 0.754166 -0.0262528 -0.288463 0.661451" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0547129 0.0184154 0.001" pos="-0.0258179 -0.428008 0.656749" quat="0.940623 -0.064747 -0.332988 0.0124822" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0588129 0.0259816 0.001" pos="-0.201516 -0.566873 0.551154" quat="0.684294 0.0715947 -0.282609 -0.668392" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0708945 0.0303214 0.001" pos="0.17343 -0.637959 0.705648" quat="0.663683 0.21816 -0.453452 0.553454" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0417102 0.015 0.001" pos="-0.0245181 -0.873769 0.664533" quat="0.851619 0.0350481 0.0597175 -0.519568" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0798021 0.0294157 0.001" pos="-0.177708 -0.672645 0.777787" quat="0.400708 -0.0594466 -0.297115 -0.864651" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0462547 0.0175607 0.001" pos="-0.0237914 -0.472648 0.603815" quat="0.941017 -0.31561 -0.0389683 -0.115584" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.116128 0.0408717 0.001" pos="-0.089234 -0.904218 0.583308" quat="0.443879 0.338918 -0.021876 -0.829233" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0672873 0.0222316 0.001" pos="-0.019065 -0.904943 0.703752" quat="0.409761 -0.253195 -0.218058 -0.848787" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0655683 0.022719 0.001" pos="-0.0959204 -0.33575 0.606565" quat="0.3604 -0.0115921 0.104608 0.926841" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0727041 0.0221924 0.001" pos="0.267662 -0.699051 0.486689" quat="0.721448 -0.146524 0.083544 -0.671613" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0733899 0.023678 0.001" pos="-0.263715 -0.438786 0.516678" quat="0.334043 -0.132186 -0.140388 0.922623" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0547489 0.0205895 0.001" pos="-0.177572 -0.74026 0.792414" quat="0.471055 -0.553243 0.231472 -0.646877" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.106863 0.0361734 0.001" pos="-0.178236 -0.56964 0.705687" quat="0.570364 0.290155 0.318379 0.699378" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.083086 0.0256713 0.001" pos="0.0860051 -0.708238 0.671628" quat="0.154737 -0.13089 -0.305315 -0.930434" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0448601 0.0157656 0.001" pos="-0.0801341 -0.390093 0.656902" quat="0.171862 -0.553914 0.0163296 -0.814479" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0641564 0.0260187 0.001" pos="-0.128722 -0.652107 0.815981" quat="0.925198 0.0774456 -0.310475 0.204" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0409303 0.0170343 0.001" pos="0.0068104 -0.449938 0.622696" quat="0.849485 -0.178973 -0.168931 -0.466697" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0706007 0.0262524 0.001" pos="0.375918 -0.516114 0.581035" quat="0.892887 -0.253271 -0.198902 -0.314714" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0771843 0.0340926 0.001" pos="0.254677 -0.664228 0.675306" quat="0.948555 0.173967 -0.217849 0.150067" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0588573 0.0240147 0.001" pos="-0.10134 -0.427943 0.635276" quat="0.286632 -0.0690408 0.0417985 -0.954635" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0998651 0.0449343 0.001" pos="0.196967 -0.703361 0.675972" quat="0.517212 -0.428124 -0.0289782 -0.740515" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.109092 0.0420429 0.001" pos="0.0849078 -0.879641 0.556083" quat="0.4362 0.778805 -0.0237139 -0.450145" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.105316 0.0444979 0.001" pos="0.061514 -0.308931 0.50534" quat="0.893781 0.0784504 0.28533 0.337029" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0452939 0.0182079 0.001" pos="0.246382 -0.592352 0.564242" quat="0.934107 -0.169209 0.156977 0.272343" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.080084 0.0316818 0.001" pos="-0.00419913 -0.406516 0.597602" quat="0.91069 0.289064 0.0919107 0.280426" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0868613 0.0345805 0.001" pos="-0.164079 -0.530003 0.759852" quat="0.46493 -0.0713959 -0.0344862 0.88179" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0520386 0.0161454 0.001" pos="-0.140901 -0.462452 0.640245" quat="0.0616742 -0.217309 -0.0993671 -0.969071" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0836892 0.0331408 0.001" pos="0.0945552 -0.340111 0.604964" quat="0.762121 -0.641948 -0.0841035 0.000789627" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0764537 0.0270093 0.001" pos="0.344465 -0.63946 0.477782" quat="0.917504 0.0171426 0.0382209 -0.395515" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0521585 0.0195957 0.001" pos="0.224495 -0.674635 0.644768" quat="0.671356 -0.453083 0.160432 -0.564144" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0584118 0.020034 0.001" pos="-0.0726939 -0.639305 0.797119" quat="0.846531 0.236706 -0.467904 -0.0917619" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.112329 0.0424188 0.001" pos="0.366386 -0.407672 0.492498" quat="0.864607 0.312309 0.389739 0.0549671" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0944112 0.0356149 0.001" pos="-0.152868 -0.880079 0.646487" quat="0.173559 0.214513 -0.0514671 -0.959798" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0600876 0.0214164 0.001" pos="-0.0184494 -0.368805 0.654281" quat="0.62579 0.535485 -0.297093 0.483092" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.106276 0.0369883 0.001" pos="-0.0926605 -0.393599 0.724441" quat="0.374863 -0.502169 -0.30201 -0.718397" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.115814 0.0487717 0.001" pos="0.310847 -0.571577 0.591016" quat="0.870581 0.00545399 -0.489396 0.050503" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0538968 0.0179396 0.001" pos="-0.0932525 -0.486588 0.695447" quat="0.72048 -0.168226 -0.17156 -0.65052" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0410401 0.0184491 0.001" pos="0.238966 -0.443123 0.602164" quat="0.569432 0.0813322 -0.627457 0.524815" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.108478 0.0424399 0.001" pos="-0.142688 -0.492487 0.772305" quat="0.604009 -0.0383422 0.0013281 0.796053" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.118249 0.0389031 0.001" pos="-0.155467 -0.542292 0.673523" quat="0.506961 -0.081266 -0.075909 -0.854766" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0866734 0.0354362 0.001" pos="0.322022 -0.595478 0.584721" quat="0.934557 -0.263638 0.184216 0.152193" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.11304 0.0382184 0.001" pos="0.344051 -0.603639 0.377642" quat="0.745827 -0.484221 0.349946 0.294634" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.109933 0.0390397 0.001" pos="-0.0768718 -0.493417 0.69536" quat="0.410993 -0.326506 0.0870981 -0.846695" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.119083 0.0440372 0.001" pos="0.0568304 -0.425333 0.716541" quat="0.891925 -0.27868 -0.256555 -0.246955" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.110035 0.0361538 0.001" pos="-0.221502 -0.443281 0.634243" quat="0.0385979 -0.0670178 0.386279 0.919134" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0556489 0.0209723 0.001" pos="-0.187564 -0.628934 0.778291" quat="0.214522 -0.0135146 -0.227237 -0.949822" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0680115 0.0240723 0.001" pos="-0.0652904 -0.658176 0.783551" quat="0.774025 -0.36995 -0.281037 -0.430164" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0565821 0.0216767 0.001" pos="0.326703 -0.435339 0.5261" quat="0.888062 0.281733 0.360909 0.0414383" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.041166 0.0178682 0.001" pos="0.121574 -0.679648 0.629809" quat="0.142537 -0.144182 -0.223907 -0.953289" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0456801 0.0159948 0.001" pos="-0.0956111 -0.479762 0.691319" quat="0.708855 0.181101 -0.452353 -0.510003" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0458487 0.015 0.001" pos="-0.119164 -0.869169 0.677092" quat="0.188773 0.152203 0.180026 -0.953305" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0516022 0.0161371 0.001" pos="-0.107936 -0.630487 0.809683" quat="0.442357 0.274221 -0.149386 0.840718" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0463183 0.016071 0.001" pos="-0.219932 -0.746424 0.649124" quat="0.159061 0.167433 0.490949 -0.840021" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.124473 0.0429619 0.001" pos="-0.143566 -0.910578 0.711207" quat="0.830229 0.13184 -0.0888028 -0.534277" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.118356 0.040367 0.001" pos="-0.240495 -0.596613 0.715117" quat="0.0626449 -0.0784053 -0.0684859 0.992592" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0716651 0.0218451 0.001" pos="-0.161267 -0.598669 0.788316" quat="0.74398 -0.284413 -0.366963 0.480564" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0404877 0.0166022 0.001" pos="-0.0913632 -0.322945 0.578712" quat="0.466851 -0.300211 0.13391 0.82097" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.068267 0.0213969 0.001" pos="-0.159829 -0.53715 0.735075" quat="0.48517 -0.117399 0.0471635 0.865219" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0519923 0.0177035 0.001" pos="-0.0288877 -0.881529 0.659498" quat="0.326891 -0.267587 0.323928 -0.846528" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.104452 0.0449547 0.001" pos="0.392411 -0.485098 0.563141" quat="0.977568 0.145377 0.0238487 -0.150524" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0734666 0.0306768 0.001" pos="-0.0108417 -0.476117 0.633892" quat="0.864739 0.475711 -0.155941 0.0401042" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.111149 0.0375068 0.001" pos="-0.0516136 -0.875345 0.726692" quat="0.337566 -0.405992 -0.0730477 -0.846099" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0711626 0.0263545 0.001" pos="0.0419583 -0.907974 0.58776" quat="0.771675 0.0986939 0.428194 -0.459813" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.058246 0.0215575 0.001" pos="0.0393645 -0.387529 0.631634" quat="0.915712 0.0548014 -0.380462 -0.117124" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.109798 0.048971 0.001" pos="-0.137666 -0.365772 0.649687" quat="0.13368 0.121411 0.1256 0.975507" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.114671 0.0378257 0.001" pos="-0.129384 -0.299018 0.675459" quat="0.589863 0.210855 0.216581 0.748795" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.110926 0.0409141 0.001" pos="0.395522 -0.562476 0.542458" quat="0.795923 -0.500381 0.153318 -0.304334" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.103119 0.0365201 0.001" pos="-0.0795976 -0.581729 0.626596" quat="0.667829 -0.338165 0.110882 -0.653723" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.044053 0.0165708 0.001" pos="0.00309136 -0.412386 0.654499" quat="0.917236 0.070447 -0.340655 -0.194087" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.101143 0.0422621 0.001" pos="0.00186118 -0.403868 0.697514" quat="0.502347 -0.544141 -0.235932 -0.629201" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.081779 0.0252308 0.001" pos="0.256489 -0.486483 0.679435" quat="0.479122 0.363118 -0.412117 0.684651" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0725971 0.0310549 0.001" pos="-0.0929218 -0.866128 0.613432" quat="0.42253 0.190293 0.24184 -0.852508" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0563937 0.0207967 0.001" pos="0.281356 -0.391177 0.536984" quat="0.653766 -0.331582 0.0297513 0.679528" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.061478 0.0238008 0.001" pos="-0.134476 -0.531621 0.631988" quat="0.389363 -0.301532 0.311022 -0.812859" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.103926 0.0449311 0.001" pos="0.00139134 -0.597509 0.801113" quat="0.916238 -0.00919782 -0.24956 0.313278" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0873382 0.0380027 0.001" pos="0.315168 -0.480097 0.663978" quat="0.812341 -0.155069 -0.495712 -0.265188" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.124231 0.05 0.001" pos="-0.214108 -0.882089 0.619624" quat="0.626468 -0.155327 0.585072 -0.491022" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.105353 0.0394209 0.001" pos="0.250714 -0.625809 0.617052" quat="0.65319 0.228126 -0.510845 -0.510233" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0519596 0.0187548 0.001" pos="-0.0366272 -0.865993 0.639505" quat="0.427657 -0.00226752 -0.0674658 -0.901417" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.100119 0.0397836 0.001" pos="0.225339 -0.714155 0.672962" quat="0.726812 -0.0120698 -0.353156 -0.588965" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0900512 0.040362 0.001" pos="-0.0569907 -0.52175 0.797177" quat="0.865617 -0.0460823 -0.116469 0.484788" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0526879 0.0166011 0.001" pos="-0.122303 -0.506002 0.64367" quat="0.4984 0.19924 -0.321498 -0.78009" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0732361 0.0320595 0.001" pos="-0.148171 -0.385298 0.593372" quat="0.0674952 0.0805516 -0.215661 -0.970797" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.11281 0.0432088 0.001" pos="0.389058 -0.504672 0.608705" quat="0.963265 0.0678304 -0.155835 -0.207931" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0997573 0.034339 0.001" pos="0.371148 -0.583343 0.542086" quat="0.940032 -0.0886909 -0.291615 0.153085" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0627719 0.0282373 0.001" pos="-0.0364034 -0.894253 0.643172" quat="0.708814 0.289698 -0.00393564 -0.643151" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.118447 0.0418486 0.001" pos="-0.272202 -0.76004 0.70874" quat="0.278302 -0.0410526 0.14147 -0.949131" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.061883 0.0224122 0.001" pos="0.33691 -0.506539 0.477185" quat="0.890621 0.141499 0.377032 -0.211231" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.113875 0.0475411 0.001" pos="-0.190626 -0.33569 0.649101" quat="0.375933 -0.0787899 -0.0464824 0.92212" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.10146 0.035314 0.001" pos="-0.216564 -0.564981 0.773946" quat="0.189526 -0.0759528 -0.228706 0.951843" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.112606 0.0387333 0.001" pos="-0.0174305 -0.352195 0.728189" quat="0.893516 -0.16462 -0.324859 0.262672" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.107044 0.0349519 0.001" pos="0.0273655 -0.725237 0.7483" quat="0.957015 -0.146978 0.0322866 -0.247946" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0919144 0.027712 0.001" pos="-0.132852 -0.616894 0.853885" quat="0.47609 0.0732938 -0.499213 0.720245" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0461954 0.0201252 0.001" pos="-0.133173 -0.495264 0.649213" quat="0.453799 0.0568429 -0.0527615 -0.887723" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0713689 0.0232114 0.001" pos="-0.0941556 -0.393044 0.684896" quat="-0.0615262 -0.572625 0.344022 -0.741595" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.116511 0.0407765 0.001" pos="-0.1142 -0.300012 0.650266" quat="0.640794 0.0145554 -0.0412829 0.766464" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0915449 0.0330101 0.001" pos="0.178229 -0.598211 0.714843" quat="-0.00906578 0.522652 0.168568 0.835666" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0722689 0.0229844 0.001" pos="-0.159581 -0.539833 0.77245" quat="0.457006 0.0775141 0.247595 0.850784" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0629007 0.0254104 0.001" pos="-0.132437 -0.676299 0.774463" quat="0.554398 -0.19757 -0.222132 -0.777346" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0631053 0.0239437 0.001" pos="0.282426 -0.685718 0.514601" quat="0.669523 -0.367493 0.0325155 -0.644694" material="leaf"/>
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
    <body name="avocado" pos="-0.023938 -0.330905 0.589839" quat="0.985633 -0.165544 0.0335055 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0176344 0.0176344 0.0244754" pos="0 0 -0.0029701" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0151836 0.0151836 0.0235396" pos="0 0 0.00390588" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0254455 -0.000834482 0.00186362 0.0440381" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000834482 0.00186362 0.0440381 -0.00333793 0.00745448 0.0626308" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00333793 0.00745448 0.0626308 -0.00751034 0.0167726 0.0812234" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0510262 0.0637705 0.630402" xyaxes="-0.999161 -0.040945 0 0.00597178 -0.145727 0.989307" fovy="69.4"/>
  </worldbody>
</mujoco>
