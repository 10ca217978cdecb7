<mujoco model="hard-v2-007">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.276701" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.276701 0.00446796 -0.419704 0.438555" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.00446796 -0.419704 0.438555 0.00717719 -0.292152 0.502103" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.00717719 -0.292152 0.502103 0.00134225 -0.274249 0.516194" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.00717719 -0.292152 0.502103 0.00576056 -0.274514 0.503778" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.00446796 -0.419704 0.438555 0.0442457 -0.395071 0.56433" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="0.0442457 -0.395071 0.56433 0.0966428 -0.365531 0.619732" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.0442457 -0.395071 0.56433 0.0953694 -0.396604 0.641025" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.276701 -0.0696268 -0.518989 0.466127" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0696268 -0.518989 0.466127 -0.160255 -0.457918 0.532433" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.160255 -0.457918 0.532433 -0.238156 -0.427739 0.552155" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.160255 -0.457918 0.532433 -0.219199 -0.397488 0.543377" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.0069282" fromto="-0.0696268 -0.518989 0.466127 -0.165463 -0.451629 0.568813" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.165463 -0.451629 0.568813 -0.234518 -0.370942 0.598461" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="-0.165463 -0.451629 0.568813 -0.210716 -0.369923 0.641342" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.165463 -0.451629 0.568813 -0.1767 -0.394372 0.65072" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="-0.0696268 -0.518989 0.466127 -0.072371 -0.484899 0.607295" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.072371 -0.484899 0.607295 -0.0370681 -0.470692 0.691439" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.072371 -0.484899 0.607295 -0.0583526 -0.415431 0.680462" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.072371 -0.484899 0.607295 -0.0622106 -0.478406 0.701234" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.276701 -0.00866105 -0.647783 0.464569" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="-0.00866105 -0.647783 0.464569 -0.040287 -0.814717 0.489215" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.040287 -0.814717 0.489215 -0.0955662 -0.902507 0.555064" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.040287 -0.814717 0.489215 -0.0477565 -0.921009 0.478004" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.040287 -0.814717 0.489215 -0.0795698 -0.902923 0.544497" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="-0.00866105 -0.647783 0.464569 0.0599411 -0.745567 0.587277" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="0.0599411 -0.745567 0.587277 0.0573685 -0.798535 0.695131" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="0.0599411 -0.745567 0.587277 0.0728503 -0.853066 0.651428" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.012" fromto="0.01 -0.5 0.276701 0.0850926 -0.50737 0.417084" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00848528" fromto="0.0850926 -0.50737 0.417084 0.122938 -0.556238 0.518957" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.122938 -0.556238 0.518957 0.173034 -0.601316 0.561265" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.122938 -0.556238 0.518957 0.117251 -0.569384 0.598625" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.122938 -0.556238 0.518957 0.181766 -0.551588 0.573263" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00848528" fromto="0.0850926 -0.50737 0.417084 0.167491 -0.481783 0.462917" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.006" fromto="0.167491 -0.481783 0.462917 0.232407 -0.4765 0.474921" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.006" fromto="0.167491 -0.481783 0.462917 0.22791 -0.478537 0.477952" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.003" fromto="0.01 -0.5 0.276701 0.0238215 -0.393377 0.715353" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0748535 0.029952 0.001" pos="-0.26599 -0.327848 0.526169" quat="0.335673 -0.460644 0.0756288 0.818175" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.102735 0.0414038 0.001" pos="0.044445 -0.853081 0.762317" quat="0.276665 -0.552923 -0.316245 -0.719529" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.114465 0.0407491 0.001" pos="-0.276215 -0.330538 0.608688" quat="0.32475 0.0319167 0.378778 0.866052" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0409125 0.015 0.001" pos="0.0127918 -0.46023 0.672384" quat="0.967407 0.210655 0.110381 0.0869731" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0996985 0.0339308 0.001" pos="-0.294632 -0.372253 0.692325" quat="0.00483203 0.471737 0.0169739 0.881563" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.086486 0.0307044 0.001" pos="0.167383 -0.465989 0.623731" quat="0.866521 0.322397 -0.0425545 -0.37867" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0818362 0.0307161 0.001" pos="-0.274491 -0.351328 0.517717" quat="0.360025 -0.331224 0.364186 0.79249" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.105465 0.0332039 0.001" pos="-0.319493 -0.339077 0.599771" quat="0.177838 -0.129958 0.28952 0.931484" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.110926 0.0404924 0.001" pos="0.0997565 -0.450477 0.700774" quat="0.387176 -0.655142 0.0766708 -0.644209" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0686116 0.0247792 0.001" pos="-0.126915 -0.5265 0.708014" quat="0.274373 -0.231859 0.0981647 -0.928076" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.105792 0.041495 0.001" pos="-0.0707943 -0.301538 0.608238" quat="0.175891 -0.410875 -0.117018 -0.886877" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0597541 0.0183965 0.001" pos="0.263766 -0.42021 0.447944" quat="0.851917 -0.118584 0.168592 0.481407" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.102332 0.0455376 0.001" pos="0.281954 -0.370872 0.46249" quat="0.831169 -0.142468 -0.0282626 0.536714" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.112514 0.0457809 0.001" pos="-0.28386 -0.328405 0.631337" quat="0.279478 0.0372325 0.381047 0.880516" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0416423 0.0170467 0.001" pos="0.130819 -0.406147 0.639497" quat="0.890206 0.0960099 -0.236674 -0.377227" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0808019 0.0278041 0.001" pos="-0.0917693 -0.270601 0.516297" quat="0.0416324 0.0405842 0.297618 0.952913" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.124063 0.05 0.001" pos="0.00296941 -1.02278 0.55275" quat="0.810057 -0.158344 -0.228808 -0.516121" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0590696 0.018066 0.001" pos="-0.197488 -0.315914 0.612513" quat="0.800574 -0.208228 -0.28037 0.486945" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.108559 0.0405049 0.001" pos="0.121756 -0.695253 0.623018" quat="0.531217 -0.101522 -0.321895 -0.777101" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0640197 0.0207707 0.001" pos="-0.226162 -0.404322 0.480984" quat="0.360791 -0.411578 0.107463 0.829991" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0905137 0.0377729 0.001" pos="-0.156762 -0.504716 0.738969" quat="0.151942 -0.172062 -0.129958 -0.964583" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0602805 0.0195787 0.001" pos="0.263861 -0.538923 0.457751" quat="0.879012 -0.0316795 0.158924 -0.448416" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0999053 0.032171 0.001" pos="0.0854112 -0.870405 0.536052" quat="0.61766 0.456123 0.0611311 -0.637739" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0497899 0.0165712 0.001" pos="-0.0431568 -0.869586 0.578438" quat="0.781493 0.135514 -0.609017 -0.00166885" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.107518 0.0372992 0.001" pos="-0.340155 -0.373592 0.536456" quat="-0.0130855 0.262148 -0.0892135 -0.960806" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0765529 0.0294342 0.001" pos="-0.00960185 -0.554532 0.669709" quat="0.863832 0.0455502 -0.158886 -0.475893" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.121072 0.05 0.001" pos="0.294182 -0.581104 0.504536" quat="0.908568 -0.313286 0.275324 -0.0235172" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.122435 0.044784 0.001" pos="0.207418 -0.552298 0.679309" quat="0.684189 0.426856 -0.372082 0.459602" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.050699 0.0186 0.001" pos="0.185038 -0.612865 0.575639" quat="0.765426 -0.258536 0.0211374 -0.588927" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.111615 0.0411531 0.001" pos="0.0638841 -0.387999 0.737875" quat="0.190649 -0.588269 -0.112519 -0.777774" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0964344 0.0375728 0.001" pos="0.23657 -0.624525 0.47902" quat="0.907037 0.179563 0.293823 -0.2423" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.069125 0.029046 0.001" pos="-0.109793 -0.89181 0.620438" quat="0.18894 0.526995 -0.193148 0.805774" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.105979 0.0470937 0.001" pos="0.180092 -0.648793 0.639154" quat="0.605499 -0.39544 -0.0452907 -0.689164" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.100226 0.0326299 0.001" pos="-0.319659 -0.41578 0.48999" quat="0.0197925 0.252347 -0.241056 -0.936921" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0761258 0.0257766 0.001" pos="-0.0903344 -0.898539 0.64427" quat="0.65738 0.296851 -0.626386 0.295588" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0984873 0.0319729 0.001" pos="0.282794 -0.387137 0.426536" quat="0.772702 -0.354318 0.0347535 0.525531" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0834673 0.0288556 0.001" pos="-0.22582 -0.352608 0.592706" quat="0.630261 -0.179401 -0.532678 0.535575" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0992823 0.0407907 0.001" pos="-0.293237 -0.439849 0.625071" quat="0.131122 -0.0762206 -0.333646 -0.930418" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0745708 0.0308019 0.001" pos="-0.150739 -0.329712 0.694338" quat="0.782663 -0.471428 -0.40412 0.0433829" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0555164 0.0190573 0.001" pos="-0.243309 -0.371242 0.649827" quat="0.14642 0.0791494 0.502022 0.848687" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.115468 0.05 0.001" pos="-0.111821 -1.00643 0.47788" quat="0.636655 0.179933 0.266524 -0.700899" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0462395 0.0155656 0.001" pos="-0.0992489 -0.883265 0.478749" quat="0.29457 0.346137 0.00362419 -0.890733" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0950845 0.0329229 0.001" pos="-0.174445 -0.927159 0.499299" quat="0.110198 0.213073 -0.141476 -0.960438" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0772599 0.0284261 0.001" pos="-0.183816 -0.905681 0.531304" quat="0.0241448 0.12319 -0.0222966 -0.991839" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.123785 0.0473177 0.001" pos="-0.315129 -0.398798 0.561367" quat="0.0259656 -0.147902 -0.372247 0.915905" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.12012 0.0482612 0.001" pos="0.0830018 -0.413906 0.666754" quat="0.883423 -0.404988 -0.00500497 0.235635" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.112284 0.0369658 0.001" pos="0.173824 -0.320977 0.535553" quat="0.90957 -0.207995 0.220142 0.284531" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0864151 0.0262122 0.001" pos="-0.151394 -0.356942 0.491418" quat="0.772542 0.0381457 0.302374 0.557041" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0924894 0.038926 0.001" pos="-0.251342 -0.321764 0.564379" quat="0.406997 0.522509 0.534424 0.525099" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0850145 0.0373595 0.001" pos="-0.156166 -0.346798 0.721917" quat="0.878976 -0.0106842 -0.459813 0.125937" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0764709 0.0258913 0.001" pos="0.0150425 -0.984238 0.498625" quat="0.916838 0.0517707 -0.143773 -0.368858" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0714547 0.0298474 0.001" pos="0.253382 -0.414245 0.51787" quat="0.842187 -0.047772 -0.338406 0.417037" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0543 0.0205421 0.001" pos="-0.0271463 -0.538395 0.665163" quat="0.831563 -0.130467 -0.0807496 -0.533818" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.101314 0.0307752 0.001" pos="-0.162769 -0.885647 0.623923" quat="0.141496 0.349757 -0.156901 0.912705" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0808419 0.0295192 0.001" pos="-0.0865584 -0.904316 0.650464" quat="0.692172 0.260558 -0.634288 0.225134" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0907311 0.0301789 0.001" pos="-0.200554 -0.282097 0.587309" quat="0.729539 -0.0366056 0.287328 0.619577" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0622596 0.0224813 0.001" pos="-0.0290956 -0.945093 0.408603" quat="0.493228 0.613101 0.182804 -0.58942" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.053797 0.0198494 0.001" pos="-0.241102 -0.401907 0.673712" quat="0.0211302 -0.177468 0.193725 -0.964639" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0666249 0.0218906 0.001" pos="0.0111585 -0.859435 0.673196" quat="0.448624 0.118772 -0.0804301 -0.882134" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.123901 0.0422326 0.001" pos="-0.344148 -0.517069 0.547796" quat="0.321981 -0.115101 0.358096 -0.86882" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.105551 0.0388457 0.001" pos="-0.147163 -0.886238 0.642911" quat="0.19043 0.428234 -0.218962 0.855808" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0545394 0.0187032 0.001" pos="-0.262423 -0.480666 0.566752" quat="0.337571 -0.149764 -0.0408655 -0.928411" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.113725 0.0396859 0.001" pos="-0.0146252 -0.714944 0.749794" quat="0.312074 0.347542 0.0110139 0.88414" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0417889 0.015 0.001" pos="-0.0440966 -0.527128 0.683788" quat="0.744886 0.0113777 -0.292678 -0.599462" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0441347 0.0168164 0.001" pos="-0.256033 -0.387724 0.513113" quat="0.539735 -0.220136 0.299253 0.755429" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0904959 0.0282016 0.001" pos="-0.165652 -0.877638 0.587975" quat="0.0789643 0.246106 -0.0525596 0.96459" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0425051 0.0154107 0.001" pos="0.0227327 -0.767799 0.729226" quat="0.41201 0.170569 -0.385006 0.808038" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0414013 0.0174729 0.001" pos="-0.264969 -0.470443 0.551986" quat="0.340259 -0.0679258 0.0852547 -0.933992" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.102488 0.0384654 0.001" pos="-0.315872 -0.400131 0.684158" quat="0.0634543 -0.22013 0.318894 -0.919686" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0917091 0.0407489 0.001" pos="-0.275256 -0.374233 0.507666" quat="0.141376 -0.415463 0.0151332 0.898429" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.124097 0.0449702 0.001" pos="-0.259264 -0.303126 0.500948" quat="0.613497 -0.159046 0.0916473 0.768067" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0546826 0.0220774 0.001" pos="-0.253777 -0.384901 0.585688" quat="0.181841 -0.148033 0.227653 0.945089" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.120202 0.0452883 0.001" pos="-0.0831998 -0.481789 0.784016" quat="0.533787 -0.372655 -0.438067 -0.619917" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0476774 0.0181446 0.001" pos="-0.115051 -0.398326 0.687099" quat="0.147853 0.199222 0.363015 0.898148" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0643544 0.0197764 0.001" pos="-0.12428 -0.449625 0.69682" quat="-0.0146416 0.358992 0.0519344 0.93178" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.123632 0.05 0.001" pos="0.0744805 -0.516212 0.627891" quat="0.9482 -0.284442 0.0812185 -0.115815" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.102415 0.0460077 0.001" pos="0.10383 -0.852012 0.764678" quat="0.791484 0.0739916 -0.603509 0.0620911" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.10494 0.0355767 0.001" pos="0.0498577 -0.489663 0.657111" quat="0.873665 0.480793 -0.074145 0.00703099" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.120273 0.0363874 0.001" pos="0.126831 -0.600505 0.673635" quat="0.487117 -0.38875 -0.397438 -0.673522" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0434291 0.015 0.001" pos="-0.0829205 -0.928843 0.50607" quat="0.690849 0.101083 0.303873 -0.648206" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.116735 0.0352256 0.001" pos="0.203372 -0.529302 0.650029" quat="0.833869 0.101818 -0.460774 0.286327" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0798686 0.0308994 0.001" pos="0.214476 -0.485123 0.52054" quat="0.879191 0.196853 0.24928 0.355149" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.077146 0.0246082 0.001" pos="0.0531925 -0.467127 0.675392" quat="0.994491 -0.0659259 0.0772281 0.0260274" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.115451 0.0389881 0.001" pos="-0.11758 -0.489495 0.752396" quat="0.275668 -0.478629 -0.204551 -0.808134" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0440242 0.0167734 0.001" pos="0.136475 -0.562552 0.58779" quat="0.677987 0.234045 -0.640198 0.27514" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0942174 0.0366472 0.001" pos="0.215716 -0.534277 0.613049" quat="0.937123 -0.253013 -0.222805 0.0902326" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0586641 0.0235453 0.001" pos="0.0184383 -0.518777 0.697208" quat="0.879672 0.320828 -0.158719 -0.313138" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0814122 0.0319317 0.001" pos="-0.00521758 -0.959078 0.400309" quat="0.775322 0.345667 0.338819 -0.405699" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.114651 0.0445962 0.001" pos="0.00135453 -0.908345 0.568724" quat="0.39039 0.299314 -0.0736457 -0.867516" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.103825 0.0356961 0.001" pos="0.288541 -0.484743 0.37908" quat="0.784044 0.416628 0.392722 -0.23972" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0539715 0.0199518 0.001" pos="-0.161554 -0.475967 0.644775" quat="0.516227 -0.529007 -0.136667 -0.659533" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0914734 0.0362306 0.001" pos="-0.00834333 -0.92607 0.586546" quat="0.893599 -0.00221131 -0.312713 -0.322004" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0412031 0.0182889 0.001" pos="0.251595 -0.435391 0.453702" quat="0.826177 -0.241634 0.106454 0.497707" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0740244 0.0325732 0.001" pos="-0.134519 -0.373536 0.686753" quat="0.27461 0.0416965 -0.0770175 0.957559" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0719309 0.0248693 0.001" pos="-0.241873 -0.358896 0.517969" quat="0.362609 -0.431018 0.143167 0.813782" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.08987 0.0385319 0.001" pos="-0.235899 -0.28718 0.582036" quat="0.145295 -0.599019 -0.513855 0.596673" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.119119 0.05 0.001" pos="-0.134621 -0.998703 0.470159" quat="0.456246 0.382414 0.0205184 -0.80323" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0677813 0.0281392 0.001" pos="-0.28345 -0.446896 0.618745" quat="0.12121 -0.460147 0.0198388 -0.879306" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0795256 0.0293257 0.001" pos="0.0246822 -0.981634 0.4815" quat="0.92945 -0.138895 0.0309679 -0.340399" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0806205 0.0243773 0.001" pos="0.123454 -0.482839 0.63881" quat="0.691117 0.234081 -0.0737927 0.679793" material="leaf"/>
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
    <body name="avocado" pos="0.038732 -0.355728 0.602254" quat="0.995223 0.0975392 0.00419387 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0192052 0.0192052 0.0327493" pos="0 0 -0.000807251" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0186119 0.0186119 0.032495" pos="0 0 0.00106159" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0315566 -0.00176499 -0.00166524 0.0604139" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00176499 -0.00166524 0.0604139 -0.00705996 -0.00666097 0.0892712" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00705996 -0.00666097 0.0892712 -0.0158849 -0.0149872 0.118129" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0375748 -0.0944737 0.606607" xyaxes="-0.99936 0.0357816 0 0.000733052 0.0204737 0.99979" fovy="69.4"/>
  </worldbody>
</mujoco>
