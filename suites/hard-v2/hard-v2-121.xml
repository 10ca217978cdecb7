<mujoco model="hard-v2-121">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.323821" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.323821 0.0299152 -0.435145 0.593671" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0299152 -0.435145 0.593671 0.0969753 -0.325574 0.70095" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.0069282" fromto="0.0299152 -0.435145 0.593671 0.0123333 -0.327711 0.716559" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.0069282" fromto="0.0299152 -0.435145 0.593671 0.065296 -0.322576 0.697025" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.012" fromto="0.01 -0.5 0.323821 -0.0425385 -0.55764 0.467495" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.0425385 -0.55764 0.467495 -0.124572 -0.58303 0.521541" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.124572 -0.58303 0.521541 -0.184925 -0.598389 0.535838" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.124572 -0.58303 0.521541 -0.193363 -0.60712 0.533223" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.124572 -0.58303 0.521541 -0.192299 -0.614141 0.545805" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.0425385 -0.55764 0.467495 -0.0357474 -0.569705 0.580286" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.0357474 -0.569705 0.580286 -0.0127878 -0.591573 0.644362" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.0357474 -0.569705 0.580286 -0.0737719 -0.558858 0.653772" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.0425385 -0.55764 0.467495 -0.10026 -0.515553 0.556508" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.10026 -0.515553 0.556508 -0.118536 -0.503438 0.638762" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.10026 -0.515553 0.556508 -0.12386 -0.511342 0.623889" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.012" fromto="0.01 -0.5 0.323821 0.0559366 -0.595175 0.505267" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="0.0559366 -0.595175 0.505267 0.176082 -0.628303 0.587115" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.176082 -0.628303 0.587115 0.228062 -0.62421 0.67464" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.176082 -0.628303 0.587115 0.236612 -0.645863 0.681449" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.176082 -0.628303 0.587115 0.223355 -0.633152 0.663744" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="0.0559366 -0.595175 0.505267 0.130844 -0.700594 0.588118" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.006" fromto="0.130844 -0.700594 0.588118 0.157514 -0.78594 0.620569" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="0.130844 -0.700594 0.588118 0.219184 -0.752922 0.620583" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.003" fromto="0.0470677 -0.380572 0.643777 0.0423701 -0.378337 0.642951" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.11039 0.0490366 0.001" pos="-0.189789 -0.578116 0.617859" quat="0.0975096 0.0762519 0.289254 -0.949215" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0614971 0.0257907 0.001" pos="0.249992 -0.704754 0.66766" quat="0.814546 -0.103058 0.0406253 -0.569424" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0455988 0.015 0.001" pos="0.157407 -0.328504 0.697532" quat="0.872966 0.486361 0.0128811 -0.0348753" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.108983 0.0330703 0.001" pos="0.0823929 -0.36635 0.804425" quat="0.880622 0.0200813 -0.457813 -0.120448" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0484679 0.0172227 0.001" pos="0.0490573 -0.356126 0.752276" quat="0.847484 0.231786 -0.477468 -0.00840211" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.100181 0.0324798 0.001" pos="0.0222643 -0.607265 0.682986" quat="0.665181 -0.592685 -0.175055 -0.419064" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.085462 0.0363479 0.001" pos="0.227341 -0.71817 0.700697" quat="0.720382 -0.0896994 -0.168491 -0.666794" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.111559 0.0418344 0.001" pos="0.00422689 -0.265 0.645463" quat="0.447404 -0.228426 -0.340504 0.794801" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.105482 0.03819 0.001" pos="0.0307271 -0.2273 0.69604" quat="0.48462 -0.0078428 -0.00461052 0.874677" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0751642 0.0235877 0.001" pos="0.308972 -0.632757 0.640673" quat="0.867411 -0.475327 0.144624 0.0273023" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0764554 0.0267844 0.001" pos="-0.0671788 -0.298566 0.692658" quat="0.203703 -0.117558 -0.243961 0.940834" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.111961 0.0445908 0.001" pos="0.0544267 -0.263264 0.586214" quat="0.71127 -0.111239 0.262168 0.642643" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0766928 0.0340412 0.001" pos="-0.192436 -0.604324 0.611508" quat="0.236025 -0.491273 -0.236643 -0.804327" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0782393 0.0333925 0.001" pos="0.0741376 -0.344797 0.782001" quat="0.85717 -0.306787 -0.353401 -0.215057" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.107368 0.0418648 0.001" pos="-0.0528712 -0.591048 0.685717" quat="0.850605 -0.178091 -0.199936 -0.452528" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0424981 0.0169648 0.001" pos="0.132752 -0.828513 0.590897" quat="0.405342 0.346946 -0.0838046 -0.841608" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0556324 0.0172575 0.001" pos="-0.064145 -0.634039 0.660265" quat="0.331232 -0.219918 0.0844909 -0.913664" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0921807 0.0385738 0.001" pos="-0.246522 -0.620685 0.625298" quat="0.309962 -0.394888 -0.429142 -0.750883" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0624941 0.0265415 0.001" pos="0.0875135 -0.402007 0.722666" quat="0.672083 0.424029 -0.596833 0.11088" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.069636 0.0224135 0.001" pos="0.082103 -0.253114 0.651683" quat="0.740001 -0.227351 0.175082 0.608323" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.113939 0.0365023 0.001" pos="0.0969668 -0.219002 0.627375" quat="0.789427 0.0122539 0.348012 0.505512" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.098689 0.0323484 0.001" pos="0.159232 -0.811168 0.668215" quat="0.688851 -0.0717657 -0.369375 -0.619594" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0400171 0.0160379 0.001" pos="-0.210381 -0.608268 0.497862" quat="0.122434 0.396995 0.218096 -0.883085" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.119254 0.042129 0.001" pos="-0.234588 -0.688971 0.447559" quat="0.540813 0.10989 0.518747 -0.652953" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0440267 0.0194578 0.001" pos="0.1931 -0.774891 0.655618" quat="0.921105 -0.000193419 -0.384388 -0.0617366" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.111815 0.045763 0.001" pos="-0.154789 -0.620817 0.637676" quat="0.52367 -0.215569 0.0346218 -0.823469" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.087762 0.0369759 0.001" pos="0.160989 -0.623701 0.744869" quat="0.202505 0.394394 -0.314403 0.839402" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.107948 0.0385806 0.001" pos="-0.237429 -0.585595 0.432278" quat="0.0511187 -0.448403 0.0326224 0.891772" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.076841 0.0242238 0.001" pos="0.173094 -0.680631 0.721547" quat="0.204302 -0.447804 0.193689 -0.848656" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.042193 0.0158517 0.001" pos="0.0771298 -0.394669 0.642892" quat="0.956373 0.185753 -0.151579 0.166944" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.113818 0.0414634 0.001" pos="0.00240023 -0.249193 0.618547" quat="0.640653 -0.167767 0.152256 0.733646" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0495889 0.0170731 0.001" pos="-0.0499952 -0.324396 0.733169" quat="-0.017402 0.131133 0.320179 0.938076" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.110891 0.0431851 0.001" pos="0.0188907 -0.228794 0.720568" quat="0.430657 0.0663778 -0.0423466 0.899075" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0743849 0.0252719 0.001" pos="0.213794 -0.706081 0.677188" quat="0.843616 0.203653 -0.445816 0.219285" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0556256 0.0177415 0.001" pos="0.068376 -0.262211 0.660493" quat="0.722316 -0.00805854 0.351415 0.595568" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0536586 0.0204074 0.001" pos="0.24641 -0.685526 0.656264" quat="0.848368 -0.13161 0.0318443 -0.511797" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0628431 0.0217736 0.001" pos="0.077869 -0.327247 0.649955" quat="0.814542 0.450268 0.217973 0.293713" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0910737 0.0378518 0.001" pos="0.208782 -0.856154 0.623235" quat="0.523514 -0.444376 0.447786 -0.57267" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0818649 0.0306457 0.001" pos="-0.213212 -0.494924 0.598359" quat="0.034657 -0.0984226 -0.645052 0.756981" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.116868 0.042528 0.001" pos="0.200096 -0.376307 0.761967" quat="0.837928 0.442616 -0.315514 -0.0491916" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0636603 0.027396 0.001" pos="-0.0888037 -0.48539 0.641046" quat="0.563658 0.204437 0.2635 0.755687" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0988652 0.0401127 0.001" pos="-0.0370871 -0.302086 0.713132" quat="0.221983 0.20264 0.0263721 0.953397" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0773544 0.0289799 0.001" pos="0.293346 -0.573529 0.690304" quat="0.882439 0.16869 0.0294311 0.438154" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0745425 0.0301358 0.001" pos="0.228699 -0.72987 0.665313" quat="0.658564 -0.335275 0.243005 -0.628357" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0647028 0.0287649 0.001" pos="0.157753 -0.679393 0.667882" quat="0.31152 -0.414466 0.106883 -0.84838" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0575594 0.0222582 0.001" pos="-0.220996 -0.556605 0.576411" quat="0.384583 0.230671 -0.241871 0.860456" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0660407 0.0249721 0.001" pos="0.281417 -0.711955 0.652461" quat="0.877393 0.337856 -0.0986126 0.326054" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.100961 0.0349269 0.001" pos="-0.234155 -0.630813 0.446065" quat="0.0425645 0.461031 -0.18059 -0.86777" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0780498 0.026618 0.001" pos="0.208438 -0.830477 0.556682" quat="0.694231 0.540075 0.140985 -0.454407" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0506095 0.0209918 0.001" pos="0.179643 -0.674635 0.690272" quat="0.347395 -0.334202 -0.103685 -0.869986" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0650772 0.0260401 0.001" pos="-0.147373 -0.548061 0.628199" quat="0.112457 -0.0880016 0.351349 0.925291" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0988615 0.0315332 0.001" pos="-0.0345992 -0.47895 0.685418" quat="0.888183 -0.315282 -0.331449 0.0432371" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.05226 0.0217929 0.001" pos="0.212957 -0.587758 0.695018" quat="0.587755 0.330615 -0.106978 0.730612" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0812079 0.0275771 0.001" pos="0.156806 -0.330419 0.701588" quat="0.829584 0.552773 -0.054629 0.0569925" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.115242 0.0370406 0.001" pos="0.108853 -0.36639 0.809541" quat="0.818745 -0.0267942 -0.53449 -0.207989" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0887055 0.032219 0.001" pos="-0.164534 -0.699693 0.518637" quat="0.597085 0.31758 -0.25425 -0.691368" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0622278 0.0248291 0.001" pos="-0.0584873 -0.48656 0.676211" quat="0.773779 -0.0149528 -0.199364 0.601079" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0417395 0.0151894 0.001" pos="0.0391405 -0.293792 0.657651" quat="0.515899 0.242784 0.614447 0.545306" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0401942 0.015 0.001" pos="-0.0326344 -0.552193 0.68719" quat="0.798234 0.456716 -0.29802 0.255768" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0991099 0.0420149 0.001" pos="0.224256 -0.52855 0.705958" quat="0.656504 -0.2886 -0.514118 0.470525" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.102967 0.0352919 0.001" pos="0.0684276 -0.233294 0.677809" quat="0.851613 0.0990608 0.224596 0.46314" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0509049 0.0168332 0.001" pos="-0.219668 -0.590997 0.479684" quat="0.307519 -0.320987 0.464751 0.765771" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.100966 0.0390937 0.001" pos="0.102874 -0.589278 0.636279" quat="0.956854 -0.288299 0.0305322 0.0195415" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0691073 0.0232924 0.001" pos="0.00899023 -0.252144 0.679783" quat="0.686582 -0.0934428 0.225202 0.684951" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0937311 0.0376313 0.001" pos="-0.234882 -0.638168 0.454474" quat="0.205311 0.429222 0.0783657 -0.876056" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0721722 0.0233964 0.001" pos="0.0451514 -0.252441 0.687295" quat="0.826461 -0.0721051 0.156328 0.536027" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0688464 0.0265506 0.001" pos="0.117387 -0.265084 0.649867" quat="0.785024 -0.163199 0.230256 0.551439" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.110031 0.0453095 0.001" pos="-0.107152 -0.323148 0.716319" quat="0.0882487 0.0636975 -0.0932825 0.989673" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0790904 0.0313295 0.001" pos="-0.18158 -0.656784 0.589931" quat="0.442468 -0.394412 -0.0453644 -0.804116" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.103715 0.0381441 0.001" pos="0.0259571 -0.251559 0.654114" quat="0.529664 0.0462615 0.197323 0.823638" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0423783 0.015354 0.001" pos="0.0688476 -0.282366 0.682883" quat="0.541918 -0.0797346 0.0342761 0.835938" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.112157 0.0371557 0.001" pos="0.193437 -0.268917 0.640501" quat="0.86272 0.367442 0.32631 0.119255" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0898531 0.0371666 0.001" pos="0.290299 -0.68707 0.615734" quat="0.91019 -0.310896 -0.0967548 0.256002" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.123751 0.05 0.001" pos="0.22322 -0.355783 0.678453" quat="0.928971 -0.368038 0.0245972 -0.0309175" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0758142 0.0288946 0.001" pos="0.208014 -0.785538 0.687854" quat="0.880596 -0.152818 -0.42395 -0.146505" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0752327 0.0259537 0.001" pos="0.191206 -0.700677 0.736908" quat="0.388422 -0.312292 -0.0986872 -0.861315" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0564038 0.024354 0.001" pos="-0.208919 -0.654109 0.579918" quat="0.425357 -0.414832 0.000552116 -0.804354" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.110358 0.049309 0.001" pos="0.092685 -0.37672 0.797509" quat="0.698896 -0.374686 -0.417557 -0.443623" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0758541 0.0327723 0.001" pos="-0.0511884 -0.518151 0.67799" quat="0.937225 0.146782 -0.316185 0.00953866" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0593863 0.0208676 0.001" pos="0.183138 -0.825175 0.563812" quat="0.759105 0.317037 0.291443 -0.488168" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0783058 0.0283144 0.001" pos="-0.163334 -0.594198 0.640703" quat="0.535359 -0.043104 -0.100873 -0.837471" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0802191 0.0302977 0.001" pos="0.0663572 -0.626942 0.611687" quat="0.927869 0.286086 0.0299582 -0.23731" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.102317 0.0447411 0.001" pos="0.0799004 -0.345258 0.815337" quat="0.125664 -0.641433 -0.0174422 -0.756616" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.101909 0.0407461 0.001" pos="-0.0906686 -0.359523 0.738068" quat="0.0749997 -0.195677 -0.160404 -0.96455" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.106664 0.0337139 0.001" pos="0.0930024 -0.221041 0.642296" quat="0.668117 -0.2189 0.104907 0.703347" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0742252 0.0270584 0.001" pos="0.0686575 -0.281013 0.671226" quat="0.86177 -0.228336 0.00571031 0.45297" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.048836 0.0216171 0.001" pos="0.25561 -0.585186 0.628941" quat="0.884143 0.305618 0.201702 0.290182" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.11105 0.0477636 0.001" pos="-0.219193 -0.643542 0.634145" quat="0.0431482 -0.540154 0.271295 -0.795469" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0833727 0.0325812 0.001" pos="-0.166504 -0.695062 0.566545" quat="0.685728 -0.147454 -0.0739834 -0.708915" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.101351 0.0363967 0.001" pos="-0.0784284 -0.260492 0.688603" quat="0.307628 -0.12382 0.0108241 0.943354" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.112224 0.0380402 0.001" pos="-0.194257 -0.70187 0.633113" quat="0.361624 -0.582741 0.169802 -0.707679" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0434791 0.015 0.001" pos="-0.184562 -0.646182 0.512188" quat="0.588134 0.0702977 0.188871 -0.783253" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.070609 0.0227121 0.001" pos="0.286932 -0.581163 0.635222" quat="0.953222 0.0736423 0.137471 0.258933" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.106699 0.0348398 0.001" pos="-0.103548 -0.290535 0.716927" quat="0.149455 -0.0395692 -0.262308 0.952519" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.104826 0.0410151 0.001" pos="-0.123744 -0.613891 0.681377" quat="0.678881 0.112086 -0.394483 -0.609049" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.068342 0.0217531 0.001" pos="-0.0554993 -0.344768 0.761876" quat="0.0970611 -0.289182 0.0344341 -0.951718" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0591269 0.0244497 0.001" pos="0.282638 -0.595994 0.643993" quat="0.950689 0.140525 0.135391 0.241067" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0644092 0.0267233 0.001" pos="-0.142707 -0.58564 0.622209" quat="0.582134 0.00504072 -0.196728 -0.788919" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0571539 0.0256046 0.001" pos="-0.20591 -0.577381 0.580952" quat="0.1122 0.41823 0.0626646 0.899204" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0549642 0.0175689 0.001" pos="-0.248769 -0.575276 0.531815" quat="0.240803 -0.196096 -0.315121 0.896805" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0554624 0.0188754 0.001" pos="0.181731 -0.644831 0.719533" quat="0.294023 -0.347371 -0.297324 -0.839334" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.106805 0.0428959 0.001" pos="0.15716 -0.796854 0.502517" quat="0.544487 0.533812 0.0747511 -0.642644" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.085588 0.0298027 0.001" pos="0.0298129 -0.312369 0.587284" quat="0.572969 -0.44407 -0.14871 0.672602" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0781088 0.0305472 0.001" pos="-0.0711752 -0.307824 0.69309" quat="0.174915 0.0868322 0.57773 0.792523" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0785599 0.0333999 0.001" pos="0.00273158 -0.315765 0.640479" quat="0.459178 -0.066486 -0.184367 0.866455" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0942582 0.0349291 0.001" pos="0.20609 -0.572461 0.753936" quat="0.455797 0.406416 -0.0673536 0.789011" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0461986 0.0198348 0.001" pos="-0.034144 -0.511542 0.639791" quat="0.796397 -0.178941 -0.34318 0.464715" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0501322 0.0195729 0.001" pos="0.26121 -0.59036 0.663792" quat="0.898105 -0.0135629 -0.060318 0.435414" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.10839 0.0453972 0.001" pos="-0.201668 -0.736546 0.533382" quat="0.671047 -0.108318 0.189395 -0.708585" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.106965 0.0380338 0.001" pos="0.116814 -0.341542 0.761247" quat="0.876532 0.38269 -0.255437 0.14139" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.10366 0.0315465 0.001" pos="-0.174465 -0.670519 0.446169" quat="0.583842 0.104512 0.441507 -0.673259" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0808326 0.0307652 0.001" pos="-0.0205769 -0.309537 0.6476" quat="0.246464 0.280571 0.700927 0.607648" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0697305 0.0225063 0.001" pos="-0.0798418 -0.621552 0.686602" quat="0.265187 -0.184351 -0.321038 -0.890295" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.120738 0.0405328 0.001" pos="0.0894711 -0.220535 0.68513" quat="0.822528 -0.328011 -0.0437049 0.462544" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.063054 -0.323716 0.3" quat="0.973541 0 0 -0.228513" material="board"/>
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
    <body name="avocado" pos="0.046946 -0.363716 0.558999" quat="0.996064 0.0300891 0.0833776 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0182737 0.0182737 0.0262616" pos="0 0 -0.00484533" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0146182 0.0146182 0.024735" pos="0 0 0.00637194" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.029107 -0.00205889 -0.001065 0.0469876" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00205889 -0.001065 0.0469876 -0.00823556 -0.00426001 0.0648683" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00823556 -0.00426001 0.0648683 -0.01853 -0.00958502 0.0827489" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0489457 0.0304514 0.563626" xyaxes="-0.999902 0.0139661 0 0.000754034 0.0539851 0.998541" fovy="69.4"/>
  </worldbody>
</mujoco>
