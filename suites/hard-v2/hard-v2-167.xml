<mujoco model="hard-v2-167">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.292036" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.292036 -0.0563882 -0.453415 0.483247" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0563882 -0.453415 0.483247 -0.063346 -0.362497 0.580762" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.063346 -0.362497 0.580762 -0.0596926 -0.325803 0.653175" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.063346 -0.362497 0.580762 -0.0765788 -0.32462 0.660492" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.0563882 -0.453415 0.483247 -0.129006 -0.355584 0.554061" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="-0.129006 -0.355584 0.554061 -0.166775 -0.311643 0.630361" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.129006 -0.355584 0.554061 -0.152575 -0.279692 0.563427" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.292036 -0.0428266 -0.568683 0.50854" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00848528" fromto="-0.0428266 -0.568683 0.50854 -0.11807 -0.652721 0.656947" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.11807 -0.652721 0.656947 -0.139841 -0.724635 0.744066" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.11807 -0.652721 0.656947 -0.18029 -0.729766 0.718756" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.11807 -0.652721 0.656947 -0.137151 -0.763176 0.746633" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="-0.0428266 -0.568683 0.50854 -0.103101 -0.637216 0.638374" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.103101 -0.637216 0.638374 -0.110959 -0.669909 0.756906" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.103101 -0.637216 0.638374 -0.198091 -0.688027 0.698267" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.103101 -0.637216 0.638374 -0.140465 -0.618372 0.745591" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.292036 0.0952545 -0.618074 0.532062" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.0952545 -0.618074 0.532062 0.10425 -0.70045 0.707853" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.10425 -0.70045 0.707853 0.075723 -0.785736 0.821551" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.10425 -0.70045 0.707853 0.151398 -0.785919 0.791351" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.10425 -0.70045 0.707853 0.143611 -0.789715 0.795261" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.0952545 -0.618074 0.532062 0.116803 -0.742209 0.681872" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.116803 -0.742209 0.681872 0.124985 -0.775605 0.831101" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.116803 -0.742209 0.681872 0.126615 -0.868158 0.754582" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.116803 -0.742209 0.681872 0.182442 -0.825788 0.776666" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.0952545 -0.618074 0.532062 0.110528 -0.699506 0.703397" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.110528 -0.699506 0.703397 0.162777 -0.738882 0.804088" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.110528 -0.699506 0.703397 0.0648845 -0.770756 0.817176" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.110528 -0.699506 0.703397 0.156688 -0.694215 0.810062" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.012" fromto="0.01 -0.5 0.292036 0.069125 -0.451053 0.427627" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="0.069125 -0.451053 0.427627 0.125643 -0.459817 0.537667" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.125643 -0.459817 0.537667 0.140058 -0.452434 0.611929" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.125643 -0.459817 0.537667 0.127897 -0.418653 0.614517" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.125643 -0.459817 0.537667 0.144371 -0.427281 0.602632" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="0.069125 -0.451053 0.427627 0.0958302 -0.422071 0.537103" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.0958302 -0.422071 0.537103 0.135286 -0.42851 0.60696" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="0.0958302 -0.422071 0.537103 0.142907 -0.385421 0.586144" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="0.0958302 -0.422071 0.537103 0.138742 -0.422308 0.609542" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.0069282" fromto="0.069125 -0.451053 0.427627 0.0812568 -0.403913 0.539454" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.0812568 -0.403913 0.539454 0.0704621 -0.326524 0.584267" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="0.0812568 -0.403913 0.539454 0.0657565 -0.359993 0.611196" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.003" fromto="0.110528 -0.699506 0.703397 0.0422721 -0.354339 0.673321" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0637602 0.0239333 0.001" pos="0.133305 -0.852971 0.660269" quat="0.759194 0.0455273 0.40713 -0.505763" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0723629 0.024252 0.001" pos="0.10581 -0.493444 0.643407" quat="0.582161 -0.201158 -0.38563 -0.686959" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.118586 0.0377907 0.001" pos="-0.270949 -0.646774 0.706162" quat="0.156825 0.0724345 -0.0745281 0.982143" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.121829 0.0426635 0.001" pos="0.097488 -0.9187 0.830261" quat="0.412406 -0.139581 -0.176077 -0.882856" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.114084 0.037816 0.001" pos="-0.199485 -0.830291 0.642132" quat="0.628885 0.146777 0.293869 -0.7047" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0583365 0.0227418 0.001" pos="-0.122292 -0.260084 0.610509" quat="0.768252 0.234385 -0.290967 0.519799" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.108257 0.0435138 0.001" pos="-0.0831655 -0.408831 0.741196" quat="0.615992 -0.159166 -0.410939 -0.652954" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0661527 0.0265312 0.001" pos="0.198626 -0.348933 0.540268" quat="0.920057 -0.0230819 0.296585 0.254951" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0971679 0.0380093 0.001" pos="0.156247 -0.778301 0.899283" quat="0.917842 0.128501 -0.365297 0.0872496" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0597865 0.0264235 0.001" pos="-0.222883 -0.696882 0.665851" quat="-0.068131 0.158168 -0.442042 -0.880307" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0517628 0.0209833 0.001" pos="-0.0631324 -0.715883 0.764412" quat="0.488915 -0.786855 0.283666 -0.247698" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0437654 0.0175375 0.001" pos="-0.2129 -0.650769 0.732981" quat="0.413453 0.318467 -0.238557 0.818979" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0534447 0.0179357 0.001" pos="-0.163058 -0.246033 0.61403" quat="0.717746 0.0600005 0.198172 0.664807" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0519951 0.015754 0.001" pos="-0.0506766 -0.644676 0.75708" quat="0.966331 -0.0507852 -0.219001 0.125151" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0614588 0.0231342 0.001" pos="0.097637 -0.383361 0.535887" quat="0.555644 -0.074753 0.0649439 0.825502" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0478909 0.015 0.001" pos="-0.0988077 -0.578607 0.768922" quat="0.792294 -0.44264 -0.371136 0.196466" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0788161 0.0287956 0.001" pos="0.113544 -0.896683 0.669024" quat="0.502623 0.441564 -0.000341241 -0.74323" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0806319 0.0354704 0.001" pos="0.151538 -0.277238 0.592153" quat="0.910962 0.305554 0.0434245 0.273677" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.107376 0.0436346 0.001" pos="-0.0448774 -0.813843 0.785378" quat="0.213254 0.0693671 0.292171 -0.929703" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0561262 0.018394 0.001" pos="-0.12335 -0.265721 0.506755" quat="0.794813 -0.104697 0.412928 0.432205" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0939186 0.0314581 0.001" pos="0.146159 -0.298446 0.657376" quat="0.913151 0.11682 -0.343846 0.185141" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0876201 0.0329026 0.001" pos="0.225967 -0.392448 0.629568" quat="0.977951 0.146428 -0.054222 0.138677" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0985107 0.038484 0.001" pos="-0.175714 -0.786911 0.745669" quat="0.745519 -0.173749 -0.144591 -0.626982" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0960625 0.0316957 0.001" pos="0.221985 -0.884258 0.696733" quat="0.745585 0.433493 0.0632375 -0.502182" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0701782 0.0302355 0.001" pos="0.169467 -0.856074 0.74655" quat="0.775515 0.0681381 0.290217 -0.556514" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.102746 0.0429819 0.001" pos="0.0792918 -0.70216 0.907375" quat="0.738149 -0.0431832 -0.58699 0.329719" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0643288 0.0208258 0.001" pos="0.153398 -0.376661 0.606378" quat="0.722091 0.283012 0.163123 0.60982" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.10115 0.0443306 0.001" pos="0.0442814 -0.275598 0.653399" quat="0.941337 -0.24901 -0.0696262 0.216867" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.124186 0.0459392 0.001" pos="-0.0289929 -0.843552 0.752403" quat="0.251423 0.274309 -0.280738 -0.884719" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.110438 0.0363949 0.001" pos="0.0326987 -0.876237 0.822527" quat="0.127155 -0.340465 -0.010676 -0.931559" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0486843 0.0194167 0.001" pos="0.129895 -0.369024 0.576414" quat="0.59239 -0.412244 -0.244203 0.647684" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.107521 0.0378216 0.001" pos="-0.298441 -0.678683 0.628597" quat="0.0916232 -0.2865 0.167175 0.938923" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0745316 0.0226103 0.001" pos="0.191215 -0.757327 0.819726" quat="0.735669 0.353786 -0.328992 0.474754" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.110262 0.0335013 0.001" pos="-0.119061 -0.497233 0.760547" quat="0.760346 -0.0029507 -0.108565 0.640374" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0647034 0.0276168 0.001" pos="-0.218021 -0.740126 0.743343" quat="0.0976959 -0.00337247 0.0806709 -0.991936" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0443162 0.0153482 0.001" pos="-0.230851 -0.705916 0.728653" quat="0.136837 0.148686 0.194041 0.959956" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0853563 0.0287405 0.001" pos="-0.251919 -0.629271 0.759272" quat="0.286678 0.386821 0.112599 0.869199" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0522936 0.0223617 0.001" pos="0.172759 -0.859332 0.717254" quat="0.753997 0.0940287 0.223372 -0.610535" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0926108 0.035951 0.001" pos="-0.21459 -0.781784 0.653228" quat="0.602135 0.185405 0.0821235 -0.772214" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0777535 0.030424 0.001" pos="-0.178641 -0.373028 0.696778" quat="0.653046 -0.00782673 -0.571687 -0.496632" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.121983 0.05 0.001" pos="-0.119709 -0.488658 0.728902" quat="0.703943 0.19345 0.0979232 0.676353" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.12119 0.037668 0.001" pos="-0.284778 -0.248192 0.572251" quat="0.117711 0.0279713 -0.0395209 0.991867" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0683212 0.0239342 0.001" pos="0.138115 -0.346429 0.650217" quat="0.914742 0.312187 -0.202082 0.157955" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0911868 0.0372394 0.001" pos="0.285819 -0.827614 0.752467" quat="0.897003 -0.426793 0.107298 0.0414692" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0837681 0.0292241 0.001" pos="0.00516317 -0.293945 0.574991" quat="0.410877 -0.122035 0.0710691 0.900687" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0485301 0.0191077 0.001" pos="-0.114058 -0.79579 0.70044" quat="0.797313 0.138786 0.202112 -0.551526" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.104143 0.0410245 0.001" pos="0.0157012 -0.694565 0.892247" quat="0.310891 0.437339 0.116759 0.835733" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0519505 0.0160496 0.001" pos="-0.114318 -0.306586 0.590635" quat="0.361424 -0.122267 -0.0780963 0.921045" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.107162 0.035219 0.001" pos="0.110667 -0.918268 0.780252" quat="0.48836 -0.0494606 -0.0445864 -0.870098" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.066416 0.0250318 0.001" pos="-0.185115 -0.731352 0.765965" quat="0.672132 -0.35767 -0.317887 -0.56503" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0685264 0.0240515 0.001" pos="0.23335 -0.773931 0.802161" quat="0.995237 -0.00873554 -0.0656475 0.0715328" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.116096 0.0453703 0.001" pos="0.131154 -0.943021 0.761047" quat="0.510656 0.237921 -0.281915 -0.776626" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.110436 0.0364186 0.001" pos="0.129043 -0.742265 0.901803" quat="0.393621 0.559031 -0.248366 0.686193" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0899483 0.0333553 0.001" pos="0.209828 -0.922861 0.721457" quat="0.806579 0.495861 -0.00216461 -0.321787" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0826417 0.0287088 0.001" pos="0.0664493 -0.786145 0.820674" quat="0.0635065 -0.398334 0.310307 -0.860817" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0471118 0.0159071 0.001" pos="-0.164778 -0.742143 0.777612" quat="0.787641 -0.0670207 -0.586525 -0.176403" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0799504 0.0329218 0.001" pos="0.240802 -0.745669 0.755956" quat="0.916319 0.36894 0.0885922 -0.12804" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0653357 0.0257547 0.001" pos="-0.205337 -0.746056 0.709517" quat="0.245833 -0.0695632 0.639063 -0.725483" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.101743 0.0440872 0.001" pos="0.0241224 -0.330025 0.719304" quat="0.931354 0.252737 -0.258186 0.0452069" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0862526 0.0337872 0.001" pos="-0.181196 -0.806592 0.701348" quat="0.395805 0.372993 -0.22808 -0.807586" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.057958 0.0179494 0.001" pos="-0.176001 -0.554824 0.740943" quat="0.440348 -0.250107 -0.370025 0.778859" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0703024 0.0213697 0.001" pos="-0.104243 -0.797015 0.71949" quat="0.830714 -0.119761 0.224411 -0.495188" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0762167 0.0271535 0.001" pos="-0.114002 -0.240848 0.637335" quat="0.821627 0.302297 0.0731367 0.477699" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0530164 0.0219273 0.001" pos="-0.0519311 -0.26141 0.635087" quat="0.673162 -0.323936 -0.144887 0.648788" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0945831 0.0313014 0.001" pos="-0.159242 -0.241706 0.6516" quat="0.52954 0.397874 -0.253085 0.705146" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0574734 0.0190276 0.001" pos="-0.134863 -0.775926 0.699773" quat="0.834987 -0.0641209 0.0651638 -0.542623" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0704427 0.0226419 0.001" pos="0.142775 -0.799469 0.799142" quat="0.925856 0.030449 -0.16019 -0.340884" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0405233 0.0178677 0.001" pos="0.0191847 -0.797347 0.800227" quat="0.24714 0.165483 -0.0215541 -0.954501" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.118213 0.0359488 0.001" pos="0.181911 -0.325557 0.626893" quat="0.926237 -0.193328 -0.300796 0.119295" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0854321 0.0332473 0.001" pos="0.259996 -0.788041 0.733603" quat="0.932897 0.351675 0.0728961 0.0267276" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0456754 0.0174117 0.001" pos="-0.118868 -0.715764 0.704702" quat="0.525658 0.362379 -0.410576 -0.650993" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.120206 0.0473281 0.001" pos="0.202078 -0.332616 0.620743" quat="0.846616 0.112239 0.0303531 0.519349" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0877726 0.0287857 0.001" pos="-0.027462 -0.737063 0.811607" quat="0.0494609 0.115626 0.612597 0.780326" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0643861 0.0249378 0.001" pos="-0.250088 -0.709168 0.699187" quat="0.0706549 -0.0706646 0.0414277 0.994132" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.070862 0.0252474 0.001" pos="0.0875352 -0.712866 0.850246" quat="0.240229 -0.284574 -0.357869 -0.856293" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0514169 0.0172841 0.001" pos="-0.175059 -0.662472 0.76688" quat="0.0370042 0.116571 0.0777538 0.989442" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0580483 0.0197133 0.001" pos="0.0932764 -0.810551 0.747936" quat="0.495254 0.0015526 0.0855884 -0.864521" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0895711 0.0340114 0.001" pos="0.111904 -0.946294 0.686659" quat="0.509694 0.412156 0.026882 -0.75473" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0700382 0.0258991 0.001" pos="-0.149442 -0.823784 0.691788" quat="0.647633 0.0134268 0.425858 -0.631693" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0702629 0.0215604 0.001" pos="-0.125522 -0.697153 0.761441" quat="0.719007 -0.135757 -0.215617 -0.646613" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0430748 0.0155043 0.001" pos="0.18977 -0.412927 0.594257" quat="0.98116 -0.080064 0.0996464 0.144866" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0532238 0.0223526 0.001" pos="-0.0872181 -0.808665 0.737048" quat="0.928146 -0.0670603 0.101104 -0.351889" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0667624 0.0253531 0.001" pos="-0.0881932 -0.760007 0.808889" quat="0.861885 -0.227138 -0.435644 -0.125602" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.122586 0.0400268 0.001" pos="0.291692 -0.861603 0.707502" quat="0.952503 -0.117007 0.244629 -0.138583" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.124158 0.0427009 0.001" pos="0.041474 -0.852445 0.76403" quat="0.425916 -0.0717979 0.043383 -0.900865" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.102905 0.032463 0.001" pos="0.0820383 -0.884329 0.79144" quat="0.713755 0.249586 -0.0778144 -0.649773" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.116296 0.0460122 0.001" pos="0.122482 -0.838317 0.892797" quat="0.212816 -0.475784 -0.262891 -0.811928" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.106946 0.0478602 0.001" pos="0.0622304 -0.828988 0.855022" quat="0.344493 -0.182616 -0.411803 -0.823647" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0696359 0.0238627 0.001" pos="0.143848 -0.31976 0.604768" quat="0.935281 0.194304 -0.173019 0.239914" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.112133 0.0470415 0.001" pos="-0.151732 -0.562189 0.800884" quat="0.455311 0.357262 0.0995643 0.809409" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0911218 0.0396282 0.001" pos="0.0636165 -0.703995 0.87976" quat="0.431269 0.157682 -0.216598 0.861527" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0422533 0.0182107 0.001" pos="-0.183356 -0.701466 0.746322" quat="0.638457 -0.373637 -0.439675 -0.509366" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0925142 0.03267 0.001" pos="0.0949588 -0.932119 0.67998" quat="0.453607 0.390736 -0.0172579 -0.800792" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0726646 0.0248217 0.001" pos="-0.0165232 -0.25364 0.632704" quat="0.784391 0.363694 0.301689 0.401797" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.101217 0.0446409 0.001" pos="0.0216953 -0.744578 0.873257" quat="0.197038 0.131044 -0.353781 0.904899" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0962519 0.0294061 0.001" pos="-0.201878 -0.715499 0.71342" quat="0.265714 -0.0790678 0.191294 -0.941568" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0418245 0.0170237 0.001" pos="-0.231308 -0.710716 0.71797" quat="0.119165 0.049355 0.175114 0.976063" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0670348 0.0213597 0.001" pos="-0.122943 -0.285829 0.625384" quat="0.349096 0.0324793 0.0931134 0.931883" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0946144 0.0289773 0.001" pos="0.252093 -0.717693 0.749699" quat="0.962237 0.255858 0.0923817 0.0101274" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0803083 0.0324238 0.001" pos="-0.181622 -0.718284 0.80453" quat="-0.0330853 0.491244 0.249363 0.833908" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.121061 0.05 0.001" pos="-0.233433 -0.800597 0.688034" quat="0.37828 0.0560438 0.311459 -0.869917" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.124231 0.0469503 0.001" pos="-0.035342 -0.684219 0.818429" quat="0.191967 0.200774 0.151753 0.948583" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0807436 0.0298529 0.001" pos="-0.160399 -0.756335 0.647958" quat="0.566219 0.36793 -0.254145 -0.692411" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0552573 0.019957 0.001" pos="0.219138 -0.772985 0.804773" quat="0.764422 -0.630666 -0.133462 0.0103137" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0613167 0.0199371 0.001" pos="0.0307084 -0.729357 0.833106" quat="0.0886706 0.378158 0.348087 0.853211" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.111264 0.0457269 0.001" pos="0.0611661 -0.329676 0.639922" quat="0.971262 -0.207093 -0.110392 0.0397008" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.062841 0.01908 0.001" pos="0.0679691 -0.445191 0.655086" quat="0.193086 -0.279647 -0.0659998 -0.938168" material="leaf"/>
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
    <body name="avocado" pos="0.0226134 -0.380114 0.557785" quat="0.989434 -0.0485958 0.136597 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0185389 0.0185389 0.0257847" pos="0 0 -0.00143047" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0172875 0.0172875 0.025334" pos="0 0 0.00188117" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0252151 -0.00140526 0.00158688 0.0563005" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00140526 0.00158688 0.0563005 -0.00562103 0.00634751 0.0873859" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00562103 0.00634751 0.0873859 -0.0126473 0.0142819 0.118471" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0772475 -0.00165518 0.583484" xyaxes="-0.986939 0.161093 0 -0.00208699 -0.012786 0.999916" fovy="69.4"/>
  </worldbody>
</mujoco>
