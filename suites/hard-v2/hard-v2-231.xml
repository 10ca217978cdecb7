<mujoco model="hard-v2-231">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.303767" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.303767 -0.126053 -0.536723 0.532091" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.126053 -0.536723 0.532091 -0.181662 -0.575316 0.702627" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.181662 -0.575316 0.702627 -0.233387 -0.537469 0.804526" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.181662 -0.575316 0.702627 -0.218086 -0.539069 0.814448" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.181662 -0.575316 0.702627 -0.253958 -0.578819 0.789741" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.126053 -0.536723 0.532091 -0.194162 -0.574169 0.718735" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.194162 -0.574169 0.718735 -0.269566 -0.533361 0.839887" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.194162 -0.574169 0.718735 -0.259 -0.64458 0.82282" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.194162 -0.574169 0.718735 -0.180483 -0.605121 0.873435" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.126053 -0.536723 0.532091 -0.187448 -0.566435 0.708663" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.187448 -0.566435 0.708663 -0.283212 -0.58763 0.796484" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.187448 -0.566435 0.708663 -0.287397 -0.582173 0.800572" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.187448 -0.566435 0.708663 -0.266536 -0.59719 0.802915" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.012" fromto="0.01 -0.5 0.303767 0.0103977 -0.579789 0.424192" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="0.0103977 -0.579789 0.424192 -0.0111257 -0.663682 0.435655" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.0111257 -0.663682 0.435655 -0.053257 -0.698326 0.442476" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.0111257 -0.663682 0.435655 -0.0436646 -0.720167 0.457778" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.0111257 -0.663682 0.435655 -0.0281921 -0.711952 0.411067" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00848528" fromto="0.0103977 -0.579789 0.424192 -0.0251729 -0.663255 0.457736" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.0251729 -0.663255 0.457736 -0.0295656 -0.726973 0.445646" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.0251729 -0.663255 0.457736 -0.0296858 -0.720538 0.47319" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.0251729 -0.663255 0.457736 -0.0721247 -0.721222 0.451537" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.012" fromto="0.01 -0.5 0.303767 0.0472657 -0.562213 0.460614" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00848528" fromto="0.0472657 -0.562213 0.460614 0.144649 -0.546235 0.550391" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="0.144649 -0.546235 0.550391 0.228172 -0.492193 0.581666" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="0.144649 -0.546235 0.550391 0.169481 -0.506945 0.622567" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00848528" fromto="0.0472657 -0.562213 0.460614 0.0878069 -0.511433 0.573528" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.0878069 -0.511433 0.573528 0.0996107 -0.443655 0.634596" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.0878069 -0.511433 0.573528 0.120942 -0.44195 0.630797" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.0878069 -0.511433 0.573528 0.090634 -0.470917 0.644415" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.012" fromto="0.01 -0.5 0.303767 0.0545113 -0.482545 0.469944" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="0.0545113 -0.482545 0.469944 0.131653 -0.414832 0.525" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.131653 -0.414832 0.525 0.201517 -0.390453 0.535658" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.131653 -0.414832 0.525 0.172726 -0.373152 0.588604" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="0.0545113 -0.482545 0.469944 0.123743 -0.515192 0.574037" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.123743 -0.515192 0.574037 0.161923 -0.554554 0.644847" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="0.123743 -0.515192 0.574037 0.197531 -0.528692 0.627045" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="0.0545113 -0.482545 0.469944 0.0624609 -0.492723 0.585606" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="0.0624609 -0.492723 0.585606 0.104597 -0.487995 0.661581" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.0624609 -0.492723 0.585606 0.0664247 -0.521068 0.665261" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.012" fromto="0.01 -0.5 0.303767 -0.0231068 -0.446862 0.553523" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.0069282" fromto="-0.0231068 -0.446862 0.553523 -0.0165411 -0.333286 0.686877" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.004" fromto="-0.0165411 -0.333286 0.686877 -0.0309629 -0.316602 0.712629" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.004" fromto="-0.0165411 -0.333286 0.686877 -0.0271785 -0.315651 0.709685" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.004" fromto="-0.0165411 -0.333286 0.686877 -0.0279003 -0.315585 0.709355" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.0069282" fromto="-0.0231068 -0.446862 0.553523 -0.0607536 -0.307323 0.667355" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.0069282" fromto="-0.0231068 -0.446862 0.553523 -0.051359 -0.466633 0.70805" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.004" fromto="-0.051359 -0.466633 0.70805 -0.0178131 -0.455566 0.813224" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.004" fromto="-0.051359 -0.466633 0.70805 -0.0718015 -0.521057 0.804561" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.004" fromto="-0.051359 -0.466633 0.70805 -0.0352576 -0.455183 0.827929" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.003" fromto="-0.0496213 -0.466059 0.713498 -0.052075 -0.384988 0.705751" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0679646 0.0204024 0.001" pos="-0.0926351 -0.284101 0.671976" quat="0.153836 -0.261087 -0.301761 0.903941" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.044977 0.0175043 0.001" pos="-0.221009 -0.64061 0.819422" quat="0.452357 -0.0593613 -0.0377827 -0.889057" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.120152 0.0391385 0.001" pos="-0.331917 -0.643826 0.876659" quat="0.478316 -0.139881 -0.103136 -0.860819" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.110963 0.042974 0.001" pos="-0.13804 -0.709781 0.816557" quat="0.738139 0.38012 -0.266039 -0.489778" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0915605 0.0380396 0.001" pos="-0.10332 -0.471906 0.87468" quat="0.00866924 -0.314186 0.218539 -0.923825" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.10715 0.0409863 0.001" pos="-0.161847 -0.54522 0.882018" quat="0.871529 0.200674 -0.427958 0.130457" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0787376 0.0332915 0.001" pos="-0.252476 -0.450112 0.808255" quat="0.6955 -0.0658527 -0.0630744 0.712717" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0722392 0.0309533 0.001" pos="-0.264771 -0.485453 0.766249" quat="0.371416 -0.187222 -0.195162 0.888206" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0711088 0.0230596 0.001" pos="-0.33761 -0.582541 0.834003" quat="0.28393 0.015039 -0.0664406 -0.956422" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.115826 0.0465956 0.001" pos="-0.138435 -0.720142 0.353139" quat="0.0858776 0.242434 0.0663655 -0.964078" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0773935 0.0291174 0.001" pos="-0.0363265 -0.239042 0.663537" quat="0.652828 -0.04226 0.262653 0.709256" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0708326 0.0253329 0.001" pos="-0.214857 -0.453352 0.811391" quat="0.711635 0.11128 0.131527 0.681097" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0584409 0.0188077 0.001" pos="0.14628 -0.412056 0.592669" quat="0.813627 -0.416234 0.0325263 0.404601" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.113714 0.0373351 0.001" pos="0.00127332 -0.360655 0.823603" quat="0.491244 -0.602433 -0.214972 -0.591219" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0996405 0.0408964 0.001" pos="0.0434393 -0.738445 0.34561" quat="0.865217 0.143414 0.346879 -0.332426" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.118623 0.0423675 0.001" pos="0.182232 -0.312937 0.608961" quat="0.712703 0.371547 -0.128719 0.580895" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0854327 0.0293596 0.001" pos="-0.0462558 -0.263746 0.579523" quat="0.700106 -0.166078 0.234348 0.653721" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0460382 0.0177128 0.001" pos="0.208188 -0.488425 0.578379" quat="0.935753 0.13913 0.184411 0.266463" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.11957 0.0465512 0.001" pos="0.0563858 -0.262378 0.660681" quat="0.910451 -0.271925 -0.160133 0.267383" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0578657 0.0237879 0.001" pos="-0.243609 -0.647296 0.772371" quat="0.615271 -0.115876 -0.0100331 -0.779688" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0734969 0.0221788 0.001" pos="-0.319448 -0.589221 0.733434" quat="0.12103 0.173864 0.495883 -0.842154" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0521876 0.0199819 0.001" pos="-0.0708801 -0.361656 0.697723" quat="0.346076 -0.476354 -0.30237 -0.749593" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0742123 0.0252265 0.001" pos="0.0218116 -0.738734 0.411322" quat="0.838791 0.263755 0.216809 -0.424095" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0885292 0.0302699 0.001" pos="0.142013 -0.407833 0.610711" quat="0.599456 -0.0893997 -0.0230468 0.795066" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0936092 0.0333302 0.001" pos="0.279182 -0.558012 0.561704" quat="0.913809 -0.202101 0.344977 -0.0714154" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0567866 0.0192979 0.001" pos="-0.214257 -0.663457 0.875688" quat="0.892856 -0.120201 -0.385606 -0.199169" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0978254 0.0413878 0.001" pos="0.149975 -0.661751 0.619931" quat="0.678923 -0.0536398 0.173067 -0.711502" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0996914 0.035742 0.001" pos="0.195873 -0.477434 0.664026" quat="0.968738 0.0431097 -0.243591 -0.0187337" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0787251 0.0318223 0.001" pos="0.219412 -0.300062 0.518528" quat="0.688581 -0.348319 -0.176397 0.611077" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0492927 0.0177695 0.001" pos="-0.132497 -0.523292 0.792611" quat="0.0769885 -0.00365761 -0.0968919 -0.992306" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0997762 0.0437117 0.001" pos="-0.14222 -0.679215 0.37252" quat="0.109784 -0.316855 0.0629352 0.939994" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0666574 0.0221898 0.001" pos="0.0176639 -0.326793 0.772367" quat="0.833926 -0.265449 -0.451354 -0.174311" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0898156 0.0297737 0.001" pos="-0.255435 -0.681861 0.782314" quat="0.670414 -0.0745568 -0.0601432 -0.735778" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0868975 0.0282506 0.001" pos="0.146109 -0.433021 0.555005" quat="0.596964 0.32934 0.475089 0.556291" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0537493 0.0234371 0.001" pos="0.149935 -0.311323 0.57905" quat="0.547469 0.255629 0.369391 0.706032" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0759997 0.0296001 0.001" pos="0.174044 -0.388297 0.579979" quat="0.806351 0.376255 0.424455 0.167539" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.11785 0.0353694 0.001" pos="-0.0293694 -0.844565 0.439281" quat="0.794145 -0.150594 0.16644 -0.564759" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0653187 0.0258656 0.001" pos="-0.138717 -0.673703 0.87523" quat="0.863517 -0.119757 0.0545814 -0.486844" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0680629 0.0242882 0.001" pos="-0.120875 -0.346817 0.691179" quat="-0.00936565 -0.303913 0.253826 -0.918216" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.11781 0.05 0.001" pos="-0.329112 -0.465185 0.847605" quat="0.585343 -0.0180253 -0.325369 0.742417" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0602306 0.0234643 0.001" pos="-0.101368 -0.430384 0.853892" quat="0.128528 0.209989 0.205092 0.947271" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0511652 0.0220603 0.001" pos="0.181882 -0.42794 0.61426" quat="0.760819 -0.304888 -0.258889 -0.511052" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0982844 0.0381899 0.001" pos="-0.187962 -0.657547 0.905468" quat="0.8775 -0.153104 -0.423844 -0.164042" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0649411 0.0214057 0.001" pos="0.214959 -0.427151 0.624002" quat="0.828534 -0.32282 -0.14815 -0.432864" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0717146 0.0233568 0.001" pos="0.158388 -0.493465 0.699173" quat="0.69833 0.187686 -0.4151 0.552089" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0694402 0.0273925 0.001" pos="-0.346909 -0.623298 0.754049" quat="0.205713 0.283747 -0.0670714 -0.934169" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0996365 0.0358335 0.001" pos="-0.376066 -0.628022 0.744204" quat="0.141198 0.305492 -0.232881 -0.912417" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.110369 0.0439202 0.001" pos="0.0458688 -0.778213 0.339647" quat="0.839091 -0.2911 0.417411 -0.192238" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0490011 0.0180258 0.001" pos="-0.251952 -0.63192 0.806007" quat="0.63458 -0.37257 -0.0105422 -0.677044" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0954153 0.035739 0.001" pos="-0.00072485 -0.425136 0.651806" quat="0.207673 0.13754 -0.150196 0.956763" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.124142 0.0472102 0.001" pos="-0.00251588 -0.43345 0.728545" quat="0.102851 0.349907 -0.164579 0.916461" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0815992 0.0363389 0.001" pos="-0.138826 -0.719689 0.498791" quat="0.0591217 -0.255498 0.164358 -0.950901" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0766757 0.033987 0.001" pos="-0.127642 -0.535183 0.886368" quat="0.857929 0.248399 -0.0799172 0.44257" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0819809 0.0344004 0.001" pos="0.17376 -0.437682 0.555026" quat="0.750881 0.173859 0.31351 0.554673" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.103523 0.0313442 0.001" pos="0.039149 -0.552961 0.729554" quat="0.426768 -0.267862 -0.287277 -0.814611" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0709402 0.0253423 0.001" pos="-0.136264 -0.273184 0.644584" quat="0.216965 -0.116657 0.0918445 0.964822" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0837063 0.0352091 0.001" pos="0.233446 -0.366489 0.449675" quat="0.844733 -0.0716563 0.487622 0.208605" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.101854 0.043988 0.001" pos="-0.242971 -0.519995 0.917934" quat="0.481288 -0.0681917 -0.574991 0.658101" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0682575 0.0250523 0.001" pos="0.176844 -0.628888 0.61446" quat="0.752537 0.203179 0.0292257 -0.625741" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.115015 0.0444464 0.001" pos="-0.209834 -0.491677 0.865967" quat="0.751381 0.234381 -0.303005 0.537289" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0956643 0.0351787 0.001" pos="0.115315 -0.369846 0.610502" quat="0.741497 -0.250139 -0.0326443 0.621729" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.111722 0.035429 0.001" pos="0.0410766 -0.293625 0.725619" quat="0.937508 -0.0332072 -0.320092 0.132354" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.118631 0.046466 0.001" pos="0.0309833 -0.747823 0.339591" quat="0.837937 0.133897 0.45055 -0.277377" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.119803 0.0423738 0.001" pos="-0.38109 -0.653595 0.774243" quat="0.0368861 0.152908 -0.142126 -0.977271" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0427502 0.015 0.001" pos="-0.0955133 -0.7078 0.465184" quat="0.0128473 0.0984081 0.234208 0.967108" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.112663 0.0456419 0.001" pos="0.0538159 -0.781652 0.365924" quat="0.888313 -0.193566 0.385712 -0.157029" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0475233 0.0156 0.001" pos="-0.0525608 -0.762736 0.412935" quat="0.753029 0.243522 0.232391 -0.565367" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0473382 0.0190371 0.001" pos="-0.0475862 -0.753721 0.414452" quat="0.705327 0.219085 0.112186 -0.664778" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0798181 0.0276454 0.001" pos="-0.225344 -0.625435 0.909372" quat="0.658131 0.494312 -0.369711 0.431084" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.104733 0.0357332 0.001" pos="0.249374 -0.456913 0.462662" quat="0.852525 0.342457 0.193477 -0.344225" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.054785 0.022023 0.001" pos="0.126521 -0.61133 0.64188" quat="0.534576 -0.0418876 -0.0370004 -0.84327" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.107494 0.0420702 0.001" pos="0.0403669 -0.251577 0.708243" quat="0.902738 0.312764 -0.0870975 0.282236" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0446311 0.0198336 0.001" pos="-0.295297 -0.645965 0.799088" quat="0.624161 -0.0953475 0.0827974 -0.771023" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.105617 0.0352783 0.001" pos="0.210795 -0.398811 0.621344" quat="0.964864 0.173018 0.0886319 0.176769" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0634412 0.0245474 0.001" pos="0.231862 -0.44442 0.525427" quat="0.64297 -0.447449 0.0757131 0.616965" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0641549 0.0263902 0.001" pos="-0.0660264 -0.401948 0.845875" quat="0.334687 0.288849 0.147376 0.884777" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.101296 0.0420243 0.001" pos="-0.24895 -0.608791 0.905585" quat="0.796603 -0.112828 -0.561394 -0.193725" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.117604 0.05 0.001" pos="-0.22907 -0.542355 0.898328" quat="0.774868 0.100817 -0.573435 0.246148" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0783961 0.0316049 0.001" pos="0.0168778 -0.416271 0.660519" quat="0.227184 0.102997 -0.312256 0.916665" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0749183 0.0279761 0.001" pos="0.0463747 -0.764124 0.47307" quat="0.959229 0.0253807 -0.014523 -0.281114" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.106742 0.0475345 0.001" pos="-0.211941 -0.439162 0.889552" quat="0.852215 0.0775147 -0.204384 0.47534" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.100208 0.0427505 0.001" pos="0.0596262 -0.789346 0.407867" quat="0.941566 0.0233069 0.166921 -0.291629" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0517773 0.0165491 0.001" pos="-0.24613 -0.64218 0.717063" quat="0.446126 0.210837 0.0966667 -0.864393" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0817134 0.0300053 0.001" pos="0.028652 -0.237925 0.711476" quat="0.835688 0.290173 0.12895 0.448104" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.121075 0.0486185 0.001" pos="-0.196811 -0.740014 0.880758" quat="0.663255 0.00980045 -0.0515966 -0.746548" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0721691 0.0218708 0.001" pos="-0.0534715 -0.796882 0.491904" quat="0.527546 -0.290812 -0.0643773 -0.7956" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0632981 0.0201589 0.001" pos="-0.13571 -0.30704 0.689983" quat="-0.0572257 0.134399 0.398897 0.905287" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0490546 0.0220401 0.001" pos="0.0946014 -0.436058 0.688887" quat="0.428987 0.332202 -0.608861 0.578706" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0877626 0.0273278 0.001" pos="0.189768 -0.475764 0.694944" quat="0.916784 -0.0771887 -0.34692 -0.182194" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.098217 0.0358836 0.001" pos="-0.162967 -0.683264 0.434335" quat="0.0565262 -0.0902784 -0.0385734 0.993563" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0749908 0.0269302 0.001" pos="-0.236437 -0.564088 0.85794" quat="0.761603 0.17772 -0.566032 0.260738" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0505034 0.0217575 0.001" pos="0.0609552 -0.47388 0.642919" quat="0.297933 0.356937 -0.341899 0.816662" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0870353 0.0293227 0.001" pos="-0.10989 -0.51138 0.866844" quat="0.302572 -0.211979 -0.0338024 -0.92864" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.109902 0.0451841 0.001" pos="-0.104214 -0.510743 0.884574" quat="0.165319 -0.35608 0.203938 -0.89682" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.104001 0.0360669 0.001" pos="-0.285402 -0.575936 0.916374" quat="0.578846 0.232391 -0.412539 0.663885" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0702896 0.0251734 0.001" pos="-0.0253692 -0.534854 0.835937" quat="0.686006 -0.0794945 -0.21091 -0.691804" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.109376 0.0456224 0.001" pos="0.181526 -0.596402 0.729319" quat="0.187013 -0.636766 0.21876 -0.715332" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0937016 0.0415476 0.001" pos="0.143033 -0.554664 0.700969" quat="0.518543 -0.403693 -0.422845 -0.623977" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0470581 0.0184138 0.001" pos="-0.297621 -0.63063 0.766911" quat="0.480799 0.136671 -0.00302149 -0.866109" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0464013 0.0166326 0.001" pos="0.095207 -0.425108 0.571978" quat="0.711867 -0.0715151 0.306337 0.627925" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.080327 0.0252054 0.001" pos="-0.124739 -0.333055 0.707883" quat="0.0795339 0.0425039 -0.207604 -0.974048" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0785276 0.0310507 0.001" pos="0.01432 -0.449352 0.649006" quat="0.235318 0.129889 -0.489837 0.829345" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0996819 0.0396235 0.001" pos="0.274979 -0.410467 0.56942" quat="0.971165 0.201253 -0.000721235 -0.127814" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0866197 0.0343353 0.001" pos="0.0521912 -0.489622 0.773657" quat="0.911617 -0.380216 -0.0123901 -0.155684" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0783946 0.0286899 0.001" pos="0.268449 -0.437778 0.58021" quat="0.828238 -0.416171 -0.10747 -0.359548" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.113146 0.0490959 0.001" pos="-0.148407 -0.286744 0.67987" quat="0.142367 -0.0819349 0.271193 0.948405" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0596021 0.0201521 0.001" pos="0.134974 -0.311189 0.605948" quat="0.428415 0.251864 0.221866 0.838928" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.120773 0.05 0.001" pos="0.0834667 -0.539597 0.801904" quat="0.875851 -0.360978 0.0871205 -0.308205" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0554785 0.024878 0.001" pos="-0.107973 -0.570153 0.773611" quat="0.329471 0.342361 -0.400303 -0.783579" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.101597 0.0367358 0.001" pos="-0.33157 -0.487369 0.831185" quat="0.511641 -0.17565 -0.518255 0.662407" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0801713 0.0324931 0.001" pos="-0.0790252 -0.746088 0.403753" quat="0.419428 0.234214 0.335511 -0.810343" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0500211 0.0181141 0.001" pos="-0.31766 -0.660579 0.799781" quat="0.110138 0.1918 -0.0834734 -0.971656" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0625123 0.0233167 0.001" pos="-0.251484 -0.569988 0.857557" quat="0.782434 0.0286827 -0.605713 0.141729" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0500015 0.0172384 0.001" pos="0.113796 -0.406486 0.579847" quat="0.717855 -0.00920686 0.368954 0.590315" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0769042 0.0331737 0.001" pos="-0.0321861 -0.544747 0.8065" quat="0.605111 -0.359267 0.0978159 -0.703704" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0402252 0.015453 0.001" pos="0.206488 -0.554172 0.615455" quat="0.979852 -0.132379 0.138776 -0.0557394" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0960819 0.0352012 0.001" pos="-0.268161 -0.670162 0.724798" quat="0.484147 -0.0182971 0.135349 -0.864261" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.103074 0.0435801 0.001" pos="0.143157 -0.348328 0.562365" quat="0.764577 -0.0974243 0.307941 0.557766" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0672158 0.0280796 0.001" pos="-0.302564 -0.650576 0.756958" quat="0.345945 0.284813 -0.187625 -0.874071" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0626775 0.0209727 0.001" pos="0.128671 -0.320648 0.553478" quat="0.569041 -0.175696 -0.217662 0.77327" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0505021 0.0200591 0.001" pos="-0.0825998 -0.679104 0.48329" quat="0.0977865 0.346969 -0.181158 0.915004" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0614355 0.0207199 0.001" pos="0.158357 -0.615932 0.603721" quat="0.669548 0.324472 -0.128922 -0.655593" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.114102 0.0445856 0.001" pos="-0.368451 -0.571021 0.733044" quat="0.0252436 -0.211709 -0.0236428 0.976721" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.108317 0.0333248 0.001" pos="0.118928 -0.565183 0.71623" quat="0.308497 -0.454877 -0.0700206 -0.832475" material="leaf"/>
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
    <body name="avocado" pos="-0.023991 -0.363711 0.597223" quat="0.986482 0.0545058 -0.154538 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0214184 0.0214184 0.0247509" pos="0 0 -0.00792333" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0147482 0.0147482 0.0222545" pos="0 0 0.0104197" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0306742 0.00074507 -0.00100074 0.0582993" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00074507 -0.00100074 0.0582993 0.00298028 -0.00400297 0.0859244" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00298028 -0.00400297 0.0859244 0.00670563 -0.00900669 0.113549" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.000264478 -0.0742901 0.595445" xyaxes="-0.996893 0.0787693 0 -0.00151353 -0.0191551 0.999815" fovy="69.4"/>
  </worldbody>
</mujoco>
