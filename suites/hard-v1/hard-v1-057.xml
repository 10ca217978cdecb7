<mujoco model="hard-v1-057">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.252373" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.252373 -0.0499151 -0.530207 0.41858" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0499151 -0.530207 0.41858 -0.0845291 -0.475706 0.518492" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0845291 -0.475706 0.518492 -0.135046 -0.448912 0.588854" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0845291 -0.475706 0.518492 -0.110716 -0.466811 0.603653" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.0845291 -0.475706 0.518492 -0.144042 -0.431175 0.559841" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.0499151 -0.530207 0.41858 -0.121332 -0.472778 0.477671" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.121332 -0.472778 0.477671 -0.168031 -0.414238 0.49655" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.121332 -0.472778 0.477671 -0.136341 -0.401721 0.518606" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.121332 -0.472778 0.477671 -0.186576 -0.4275 0.495527" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.252373 -1.18523e-05 -0.624887 0.400484" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00848528" fromto="-1.18523e-05 -0.624887 0.400484 0.0858131 -0.737568 0.449596" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.0858131 -0.737568 0.449596 0.116662 -0.820809 0.505019" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.0858131 -0.737568 0.449596 0.152273 -0.813279 0.447831" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.0858131 -0.737568 0.449596 0.172981 -0.811191 0.443299" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="-1.18523e-05 -0.624887 0.400484 0.000338233 -0.613145 0.547141" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="0.000338233 -0.613145 0.547141 -0.0326394 -0.599911 0.628699" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.006" fromto="0.000338233 -0.613145 0.547141 -0.045048 -0.634101 0.647065" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.252373 0.0966059 -0.545263 0.455255" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="0.0966059 -0.545263 0.455255 0.18578 -0.456966 0.580881" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.18578 -0.456966 0.580881 0.247751 -0.369088 0.636952" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.18578 -0.456966 0.580881 0.200581 -0.365924 0.661884" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.0966059 -0.545263 0.455255 0.147217 -0.593663 0.587097" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.147217 -0.593663 0.587097 0.134917 -0.624429 0.690493" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.147217 -0.593663 0.587097 0.233109 -0.616443 0.659377" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.0966059 -0.545263 0.455255 0.0918321 -0.493096 0.598384" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.0918321 -0.493096 0.598384 0.0607415 -0.435085 0.668037" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.0918321 -0.493096 0.598384 0.0592912 -0.44817 0.706577" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.012" fromto="0.01 -0.5 0.252373 0.039152 -0.477171 0.418748" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00848528" fromto="0.039152 -0.477171 0.418748 0.0881632 -0.402326 0.504691" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.006" fromto="0.0881632 -0.402326 0.504691 0.137305 -0.371205 0.579466" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.006" fromto="0.0881632 -0.402326 0.504691 0.112576 -0.361463 0.589778" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00848528" fromto="0.039152 -0.477171 0.418748 0.0558925 -0.489089 0.545912" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.0558925 -0.489089 0.545912 0.083298 -0.52388 0.619659" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.0558925 -0.489089 0.545912 0.0334913 -0.497665 0.635186" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.0558925 -0.489089 0.545912 0.048596 -0.445757 0.614172" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.003" fromto="0.0592912 -0.44817 0.706577 0.0277489 -0.37973 0.673979" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0771852 0.0265429 0.001" pos="-0.0246248 -0.721909 0.666324" quat="0.724723 0.292487 -0.352016 -0.515085" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.119943 0.0438645 0.001" pos="0.208643 -0.737004 0.700543" quat="0.879095 -0.0191595 -0.0320037 -0.475185" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0687271 0.0215835 0.001" pos="0.215511 -0.333748 0.585699" quat="0.785475 0.0827525 0.38781 0.475168" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.077412 0.0283799 0.001" pos="-0.00968431 -0.713852 0.610802" quat="0.730167 0.182068 -0.259282 -0.605377" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0962902 0.0403226 0.001" pos="0.344272 -0.360455 0.586336" quat="0.973131 0.0274091 0.222112 0.054131" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.109571 0.0328728 0.001" pos="-0.112371 -0.336407 0.557051" quat="0.701408 -0.0879331 -0.0873222 0.701904" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.108069 0.0430046 0.001" pos="0.193147 -0.347477 0.515568" quat="0.654218 -0.275851 0.151344 0.68775" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0991596 0.0393062 0.001" pos="0.0935798 -0.513094 0.687234" quat="0.801797 -0.216463 -0.372249 -0.414361" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0840023 0.0342427 0.001" pos="-0.1823 -0.353422 0.419744" quat="0.647081 0.0960223 0.655466 0.3774" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0402652 0.0151077 0.001" pos="0.0517104 -0.547911 0.641299" quat="0.726773 0.345338 -0.385825 -0.451311" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0467681 0.015 0.001" pos="-0.0967912 -0.623731 0.617946" quat="0.0100173 -0.0903226 -0.458802 0.883879" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.122167 0.05 0.001" pos="0.175407 -0.377853 0.684027" quat="0.919473 -0.16606 -0.223144 0.27785" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0818361 0.0332383 0.001" pos="0.165497 -0.819068 0.355902" quat="0.645572 0.433076 0.377421 -0.503224" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.107706 0.0365387 0.001" pos="-0.171266 -0.350145 0.420114" quat="0.24262 -0.521523 -0.290942 0.764528" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0662536 0.0254046 0.001" pos="0.156657 -0.879118 0.407505" quat="0.435015 0.488638 -0.278693 -0.703083" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0940328 0.0347228 0.001" pos="0.141022 -0.426864 0.733615" quat="0.884437 -0.250347 -0.393332 -0.019673" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0841949 0.0266273 0.001" pos="0.199108 -0.304551 0.541052" quat="0.843235 0.32537 0.326579 0.27647" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0592954 0.0206597 0.001" pos="-0.203784 -0.40438 0.536012" quat="0.0706685 0.158484 -0.0727074 0.982142" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0775131 0.0281877 0.001" pos="-0.219608 -0.474728 0.543861" quat="0.207382 0.047678 0.0368269 -0.976403" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0734491 0.0302554 0.001" pos="0.155621 -0.78568 0.364884" quat="0.783791 0.237074 0.511594 -0.260267" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.048705 0.0206907 0.001" pos="-0.198347 -0.389532 0.526677" quat="0.100905 0.056214 -0.0760121 0.990394" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.065661 0.0206304 0.001" pos="0.0790225 -0.46747 0.675539" quat="0.648575 0.24482 -0.319665 0.645932" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.058373 0.0180005 0.001" pos="0.0573967 -0.379161 0.624909" quat="0.656959 -0.0972424 0.21822 0.715072" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0448464 0.0176077 0.001" pos="-0.106744 -0.410896 0.527435" quat="0.640869 -0.0616839 0.0274139 0.764677" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0440521 0.0150321 0.001" pos="0.168465 -0.822081 0.390615" quat="0.761104 -0.0277765 0.60573 -0.230306" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0934161 0.0412406 0.001" pos="0.268809 -0.810539 0.494" quat="0.959936 -0.143069 -0.238748 -0.0324502" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0818498 0.0362506 0.001" pos="0.0626915 -0.682038 0.671557" quat="0.334596 0.074283 -0.155993 -0.926387" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0685463 0.0289997 0.001" pos="-0.0870705 -0.59384 0.555321" quat="0.145501 0.0143541 0.424903 0.893354" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0449079 0.015 0.001" pos="0.16441 -0.86396 0.416265" quat="0.436769 0.487546 -0.271143 -0.705701" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0761084 0.0317921 0.001" pos="-0.0572252 -0.723575 0.645501" quat="0.612532 0.225052 -0.27215 -0.707171" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.107838 0.0425669 0.001" pos="0.165787 -0.305986 0.67938" quat="0.470527 0.112833 -0.300184 0.822048" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0945304 0.029835 0.001" pos="-0.0491638 -0.335524 0.522474" quat="0.923265 0.213408 0.0536614 0.314897" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0905172 0.0292499 0.001" pos="0.239967 -0.832169 0.512127" quat="0.739139 -0.557774 -0.192004 -0.32511" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0407848 0.0151744 0.001" pos="0.0578324 -0.568538 0.60363" quat="0.542969 -0.175354 0.250495 -0.782105" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0876472 0.0305452 0.001" pos="0.207677 -0.819527 0.513936" quat="0.895023 -0.243849 -0.294518 -0.229632" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0563223 0.0200272 0.001" pos="-0.138199 -0.407335 0.579598" quat="0.464509 0.194972 0.324222 0.800686" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.120407 0.05 0.001" pos="0.0998463 -0.395458 0.687584" quat="0.852055 0.0913374 -0.227451 0.462521" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.104139 0.042212 0.001" pos="0.245048 -0.304909 0.575921" quat="0.823433 -0.169616 0.200326 0.503049" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0508159 0.0219966 0.001" pos="0.240799 -0.362983 0.604709" quat="0.817237 -0.428492 0.0220634 0.384748" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0881954 0.0364084 0.001" pos="0.142127 -0.447205 0.649822" quat="0.967645 0.108208 -0.222582 0.0491046" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.104572 0.0467722 0.001" pos="0.103382 -0.399887 0.700169" quat="0.0760364 0.343761 -0.0755759 0.932917" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.102337 0.0404704 0.001" pos="0.0588305 -0.544898 0.71908" quat="0.390346 0.12026 -0.232751 0.882607" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.116222 0.0459111 0.001" pos="-0.10503 -0.31627 0.609782" quat="0.774342 -0.221463 -0.376649 0.457695" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0695469 0.0215282 0.001" pos="0.14485 -0.369854 0.722653" quat="0.0050452 -0.417136 -0.00850076 -0.90879" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.111607 0.0438892 0.001" pos="0.17978 -0.25648 0.546856" quat="0.815953 -0.0442998 0.127312 0.562183" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0645876 0.0199239 0.001" pos="-0.0827441 -0.534547 0.626431" quat="0.772575 -0.224902 -0.136007 -0.57797" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0621168 0.0199649 0.001" pos="0.132208 -0.337366 0.674316" quat="0.221382 0.112056 0.00586671 0.96871" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0975695 0.0410402 0.001" pos="0.169052 -0.89946 0.51828" quat="0.567529 -0.50243 0.0256515 -0.65178" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.106934 0.0447888 0.001" pos="-0.164422 -0.572744 0.631257" quat="0.493586 0.190132 -0.494897 -0.689419" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0755626 0.0228239 0.001" pos="0.191194 -0.438546 0.599475" quat="0.811546 0.399372 -0.315783 -0.286665" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0558842 0.0244828 0.001" pos="0.0412757 -0.430489 0.645231" quat="0.54715 0.475532 0.222803 0.651809" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0442055 0.0163744 0.001" pos="0.0577556 -0.405072 0.662155" quat="0.628117 -0.0855392 0.0411848 0.772305" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0763523 0.0277526 0.001" pos="-0.203633 -0.497876 0.564787" quat="0.244177 -0.0180157 0.239981 -0.939394" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0444369 0.0187982 0.001" pos="0.151758 -0.800097 0.454263" quat="0.955598 0.112264 0.177067 -0.207067" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.04046 0.015 0.001" pos="-0.0779671 -0.649996 0.599824" quat="0.19905 0.140882 -0.130459 -0.960995" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.115195 0.0411572 0.001" pos="-0.021431 -0.758969 0.658674" quat="0.74787 -0.118105 -0.00779533 -0.653208" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.046127 0.0181154 0.001" pos="-0.196727 -0.383922 0.45388" quat="0.492326 -0.417827 0.0450429 0.762238" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.112127 0.0339222 0.001" pos="0.345062 -0.419986 0.593907" quat="0.890558 0.447407 0.0425564 -0.070163" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0676077 0.0270474 0.001" pos="0.10379 -0.388135 0.61558" quat="0.814933 0.0535598 0.168627 0.551889" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0859739 0.0272618 0.001" pos="0.174997 -0.538445 0.711494" quat="0.524023 0.634559 0.130898 0.552812" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.11672 0.0397094 0.001" pos="0.243359 -0.350036 0.584833" quat="0.962886 -0.265647 0.00170655 0.0477344" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.102633 0.0322553 0.001" pos="-0.230047 -0.450339 0.490353" quat="-0.0453659 0.255689 -0.286151 -0.922325" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0899261 0.0285566 0.001" pos="0.185066 -0.290056 0.564169" quat="0.91936 -0.0143967 0.126908 0.372107" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0528218 0.0196756 0.001" pos="-0.191165 -0.466666 0.560413" quat="0.0858065 0.1385 -0.108756 -0.980626" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.108111 0.0465122 0.001" pos="0.0418553 -0.556272 0.731408" quat="0.242178 0.249211 0.209729 0.913924" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0666115 0.0204397 0.001" pos="0.181406 -0.340089 0.600386" quat="0.499978 -0.185126 -0.201317 0.821719" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0861808 0.0268764 0.001" pos="-0.208125 -0.440566 0.595893" quat="0.125622 -0.0534554 -0.113525 0.984111" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0409248 0.015 0.001" pos="0.128285 -0.403288 0.621471" quat="0.794341 -0.135402 -0.309559 -0.504839" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0638322 0.0238196 0.001" pos="-0.101417 -0.537812 0.636621" quat="0.608325 -0.434651 0.122607 -0.652677" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0481055 0.0204891 0.001" pos="-0.149097 -0.403705 0.579029" quat="-0.0382381 0.627498 0.0503033 0.77605" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.094832 0.0292452 0.001" pos="-0.132205 -0.578336 0.623084" quat="0.238635 -0.0252186 -0.0659752 0.968537" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0498941 0.0218807 0.001" pos="0.184482 -0.771335 0.40018" quat="0.897269 -0.198718 0.351212 0.179078" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.116117 0.0399515 0.001" pos="0.256393 -0.645231 0.734479" quat="0.796745 -0.572717 -0.0939459 -0.168422" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.104567 0.0417402 0.001" pos="-0.0365093 -0.353473 0.547844" quat="0.919864 0.248026 -0.0831983 0.292254" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.106626 0.0323711 0.001" pos="0.0428504 -0.557678 0.733629" quat="0.312106 0.15526 -0.104852 0.931392" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.113606 0.0465768 0.001" pos="0.143026 -0.885812 0.404404" quat="0.742053 -0.299411 0.540519 -0.259902" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0982619 0.0360226 0.001" pos="0.195159 -0.874199 0.529063" quat="0.83657 0.0516852 -0.447505 -0.311799" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0993643 0.0405907 0.001" pos="-0.245862 -0.380768 0.515839" quat="0.121787 0.00988759 0.0400084 0.9917" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0987531 0.0374442 0.001" pos="-0.166469 -0.320328 0.503976" quat="0.640458 0.379313 0.285015 0.603905" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0671599 0.026089 0.001" pos="-0.145287 -0.351376 0.544313" quat="0.745306 0.287979 -0.16677 0.577732" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.102714 0.0327631 0.001" pos="-0.171628 -0.312448 0.492904" quat="0.721465 -0.174743 -0.147579 0.653585" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0814599 0.0315097 0.001" pos="0.30318 -0.430875 0.659487" quat="0.874116 -0.394925 -0.168386 -0.227158" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.12219 0.0412123 0.001" pos="0.0447361 -0.680632 0.700813" quat="0.832986 -0.256392 -0.252697 -0.420169" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0934069 0.0398698 0.001" pos="0.157941 -0.455954 0.652858" quat="0.864219 0.330519 -0.0716018 0.372499" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.122574 0.05 0.001" pos="0.199971 -0.857742 0.316685" quat="0.73912 0.227588 0.504292 -0.384181" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.111911 0.039588 0.001" pos="0.193227 -0.860047 0.327932" quat="0.757884 -0.0733284 0.618506 -0.194128" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.101382 0.0333599 0.001" pos="0.328494 -0.410295 0.699384" quat="0.937653 -0.0236227 -0.314064 -0.147014" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.114322 0.0406458 0.001" pos="-0.0849506 -0.456362 0.62173" quat="0.148926 0.0462499 0.176259 0.971913" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.105783 0.0387118 0.001" pos="0.03825 -0.866308 0.58483" quat="0.240869 -0.34261 -0.0858083 -0.904012" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0663319 0.0270783 0.001" pos="0.190995 -0.834132 0.504924" quat="0.887757 0.101887 -0.413589 -0.174503" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.104382 0.0340864 0.001" pos="-0.0542857 -0.449343 0.662688" quat="0.01732 -0.0269062 0.451807 -0.891542" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0490876 0.0190195 0.001" pos="-0.165367 -0.470053 0.569544" quat="-0.00640817 0.0288295 -0.236028 -0.971297" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0562088 0.0180752 0.001" pos="0.125988 -0.867145 0.454693" quat="0.721326 0.251637 0.23505 -0.600932" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0915352 0.0325551 0.001" pos="-0.0106359 -0.72775 0.606652" quat="0.678121 -0.291421 0.180137 -0.650212" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0875255 0.028031 0.001" pos="-0.00664749 -0.556563 0.692927" quat="0.787971 0.155051 -0.300927 0.5143" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.07469 0.0277001 0.001" pos="0.124349 -0.375974 0.674173" quat="0.897893 0.176291 -0.00207391 0.403368" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.116517 0.0369918 0.001" pos="0.286601 -0.76834 0.398387" quat="0.962022 -0.136533 0.152808 0.180342" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0629596 0.0236986 0.001" pos="0.0890082 -0.378543 0.699001" quat="0.755994 0.321248 0.218381 0.526861" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0759484 0.028198 0.001" pos="0.0787134 -0.552236 0.670219" quat="0.359776 0.159541 -0.130631 0.909969" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.122109 0.05 0.001" pos="-0.0911193 -0.525494 0.596585" quat="0.111332 0.0298139 -0.154466 -0.981253" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.11144 0.0398802 0.001" pos="-0.263812 -0.504418 0.462387" quat="0.221007 0.0739528 0.0954314 -0.96777" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0459783 0.0162442 0.001" pos="-0.0129805 -0.511763 0.587361" quat="0.154088 -0.0102749 0.150495 -0.976475" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.124709 0.0428095 0.001" pos="0.00795221 -0.522057 0.750202" quat="0.333127 -0.405681 -0.0910442 -0.846263" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0536263 0.021203 0.001" pos="-0.0960476 -0.638684 0.599696" quat="0.100547 0.0873804 0.158729 -0.978295" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0413991 0.015002 0.001" pos="0.0102862 -0.445867 0.653283" quat="0.00335002 -0.0129416 0.0722989 0.997293" material="leaf"/>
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
    <body name="avocado" pos="0.00392964 -0.379533 0.584073" quat="0.993402 0.109929 0.0326815 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0177878 0.0177878 0.0222676" pos="0 0 -0.0090073" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0112087 0.0112087 0.0194297" pos="0 0 0.0118452" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0292749 0.00199213 0.00217948 0.0492269" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00199213 0.00217948 0.0492269 0.00796852 0.00871793 0.0691788" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00796852 0.00871793 0.0691788 0.0179292 0.0196153 0.0891307" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0281094 -0.00070066 0.543178" xyaxes="-0.996443 -0.0842722 0 -0.00901295 0.10657 0.994264" fovy="69.4"/>
  </worldbody>
</mujoco>
