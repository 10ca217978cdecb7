<mujoco model="hard-v2-045">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.3078" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.3078 -0.100716 -0.555245 0.503123" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.100716 -0.555245 0.503123 -0.277417 -0.574866 0.551871" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.277417 -0.574866 0.551871 -0.399821 -0.594578 0.531855" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.277417 -0.574866 0.551871 -0.382422 -0.622031 0.562097" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.277417 -0.574866 0.551871 -0.409979 -0.562737 0.544195" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.100716 -0.555245 0.503123 -0.112945 -0.584263 0.657632" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.112945 -0.584263 0.657632 -0.181049 -0.610685 0.745153" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.112945 -0.584263 0.657632 -0.135559 -0.660415 0.745839" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.112945 -0.584263 0.657632 -0.150969 -0.645119 0.745453" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.3078 0.0100516 -0.601657 0.552662" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00848528" fromto="0.0100516 -0.601657 0.552662 0.032693 -0.598107 0.76024" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.006" fromto="0.032693 -0.598107 0.76024 0.0824629 -0.566986 0.887242" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.006" fromto="0.032693 -0.598107 0.76024 0.0597202 -0.53971 0.877434" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="0.0100516 -0.601657 0.552662 0.0149852 -0.752235 0.689933" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.0149852 -0.752235 0.689933 0.00470749 -0.805151 0.804429" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="0.0149852 -0.752235 0.689933 -0.0396654 -0.810648 0.813671" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.3078 0.143737 -0.551294 0.523282" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="0.143737 -0.551294 0.523282 0.291072 -0.531285 0.620206" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="0.291072 -0.531285 0.620206 0.38491 -0.560557 0.66925" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.006" fromto="0.291072 -0.531285 0.620206 0.400636 -0.544958 0.634539" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="0.143737 -0.551294 0.523282 0.306266 -0.631078 0.619033" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.306266 -0.631078 0.619033 0.443017 -0.626138 0.675093" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.306266 -0.631078 0.619033 0.409834 -0.621303 0.704285" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.306266 -0.631078 0.619033 0.45204 -0.599342 0.68478" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.3078 0.0568052 -0.451581 0.531282" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.0568052 -0.451581 0.531282 0.0526548 -0.341116 0.660618" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.0526548 -0.341116 0.660618 0.0395385 -0.25304 0.698391" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.0526548 -0.341116 0.660618 0.0405262 -0.317774 0.78112" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.0568052 -0.451581 0.531282 0.0545391 -0.340168 0.662265" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.0545391 -0.340168 0.662265 0.0487539 -0.254661 0.705216" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.0545391 -0.340168 0.662265 0.0930094 -0.279254 0.779163" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="0.0568052 -0.451581 0.531282 0.10514 -0.34626 0.621603" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.10514 -0.34626 0.621603 0.168005 -0.286909 0.6597" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.10514 -0.34626 0.621603 0.146626 -0.265855 0.645092" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.10514 -0.34626 0.621603 0.103442 -0.278447 0.70131" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.012" fromto="0.01 -0.5 0.3078 -0.0204213 -0.419152 0.57776" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00848528" fromto="-0.0204213 -0.419152 0.57776 -0.0764303 -0.263789 0.691537" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.0764303 -0.263789 0.691537 -0.0841203 -0.256013 0.695164" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00848528" fromto="-0.0204213 -0.419152 0.57776 0.0252878 -0.307256 0.744469" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.0252878 -0.307256 0.744469 0.0527589 -0.283666 0.804883" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="0.0252878 -0.307256 0.744469 0.021019 -0.288803 0.819779" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="0.0252878 -0.307256 0.744469 0.0549405 -0.278176 0.789803" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.003" fromto="0.0526548 -0.341116 0.660618 0.0688404 -0.382148 0.626932" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0730807 0.0323151 0.001" pos="-0.417547 -0.585828 0.449953" quat="0.0641799 -0.584237 0.0186924 0.808826" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.107009 0.0427947 0.001" pos="-0.17963 -0.598174 0.835163" quat="0.319715 0.454856 -0.0956977 0.82567" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.119595 0.0413565 0.001" pos="0.128247 -0.192677 0.747195" quat="0.565437 0.180515 -0.342301 0.728372" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0404651 0.015 0.001" pos="0.0514424 -0.287688 0.698266" quat="0.143216 0.0834609 -0.574052 0.801865" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0630832 0.0191706 0.001" pos="-0.221652 -0.547205 0.765613" quat="0.486482 0.0577843 -0.167694 0.855497" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0614527 0.02081 0.001" pos="0.147884 -0.319111 0.717332" quat="0.959539 0.278053 -0.0289772 -0.0336369" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0628335 0.0268649 0.001" pos="0.029053 -0.516562 0.901002" quat="0.422782 0.135176 -0.169914 0.879836" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.111641 0.04617 0.001" pos="0.056852 -0.827763 0.890083" quat="0.910701 0.201467 -0.360527 -0.00747265" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.071122 0.0243697 0.001" pos="-0.417268 -0.527885 0.50435" quat="0.219376 -0.396979 -0.483271 0.74882" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0684923 0.0288605 0.001" pos="0.228062 -0.2609 0.627358" quat="0.992148 -0.0577302 0.104941 0.0360166" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0812941 0.0283463 0.001" pos="-0.210359 -0.584014 0.777792" quat="0.210917 0.331987 0.208886 0.895357" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0529534 0.0179695 0.001" pos="-0.0389181 -0.763032 0.828635" quat="0.264512 0.318641 0.100353 0.904672" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.122944 0.05 0.001" pos="0.0380372 -0.42816 0.804468" quat="0.668682 -0.117348 0.0105427 0.734155" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.112381 0.0462755 0.001" pos="-0.47732 -0.548138 0.582043" quat="0.295453 0.0422544 -0.142694 0.943695" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.119751 0.05 0.001" pos="0.431018 -0.472751 0.751401" quat="0.84393 0.0302419 -0.373477 0.383905" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0984558 0.0400568 0.001" pos="-0.392295 -0.476858 0.497189" quat="0.552273 -0.031967 0.360121 0.751189" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.123076 0.0403244 0.001" pos="-0.0845291 -0.227365 0.66984" quat="0.177524 -0.0799678 -0.0663399 0.978616" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.098429 0.0333098 0.001" pos="0.138101 -0.522492 0.780313" quat="0.961419 0.0395092 0.0932774 0.255758" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.108595 0.0392303 0.001" pos="-0.465658 -0.543274 0.549455" quat="0.296107 -0.073018 -0.0843184 0.94862" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0828473 0.0363451 0.001" pos="0.417346 -0.563679 0.581846" quat="0.898036 -0.204609 0.38937 0.00752542" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0757126 0.0227378 0.001" pos="-0.0625241 -0.878916 0.762936" quat="0.556108 0.0601173 0.166162 -0.812108" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0618637 0.0272141 0.001" pos="-0.0317444 -0.341965 0.818806" quat="0.377014 -0.0597234 -0.366647 -0.848448" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0582629 0.0260473 0.001" pos="0.0981476 -0.248395 0.742569" quat="0.830027 -0.412317 0.0891196 0.364839" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.108398 0.0375653 0.001" pos="-0.0353271 -0.179021 0.819465" quat="0.332737 0.401218 0.658458 0.542902" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0833894 0.0305189 0.001" pos="-0.182948 -0.580476 0.806115" quat="0.503769 0.246581 -0.349612 0.750457" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0527206 0.0215023 0.001" pos="0.129463 -0.519754 0.875148" quat="0.908231 -0.148754 0.0345064 0.389613" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0935389 0.040544 0.001" pos="0.131555 -0.198812 0.711574" quat="0.576254 0.00413079 -0.409613 0.707199" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0601232 0.0209767 0.001" pos="-0.0164089 -0.547377 0.864796" quat="0.119436 0.223138 -0.0604274 0.965553" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0762921 0.0323745 0.001" pos="0.393171 -0.70256 0.719581" quat="0.772417 -0.0490755 -0.27501 -0.57038" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0807745 0.0248257 0.001" pos="-0.48088 -0.587988 0.603425" quat="0.113512 -0.34201 0.0769067 -0.929639" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.11747 0.0477695 0.001" pos="0.110889 -0.420096 0.810597" quat="0.863106 -0.0914481 -0.223101 -0.443747" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0959365 0.0372053 0.001" pos="-0.0171037 -0.73523 0.884834" quat="0.755271 0.0476799 -0.483796 0.439584" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0563767 0.0180013 0.001" pos="-0.391807 -0.624262 0.533636" quat="0.429595 0.147245 -0.075347 -0.887744" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.109643 0.0333448 0.001" pos="-0.453007 -0.518297 0.435985" quat="-0.0793581 -0.566652 -0.413769 0.708098" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.060991 0.0245717 0.001" pos="0.0238755 -0.213508 0.778359" quat="0.584766 0.0720723 0.092936 0.802631" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0670722 0.0223668 0.001" pos="0.45133 -0.527009 0.66316" quat="0.797233 -0.107437 -0.000520726 0.594034" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.11108 0.0479513 0.001" pos="0.0414405 -0.346621 0.866977" quat="0.369212 -0.417087 -0.140211 -0.818573" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.094061 0.0374817 0.001" pos="0.0418531 -0.868574 0.730956" quat="0.721302 -0.413314 0.239785 -0.501396" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.120102 0.0492925 0.001" pos="0.169557 -0.175386 0.739104" quat="0.856993 0.221037 0.270676 0.378735" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0752306 0.0261433 0.001" pos="0.0959623 -0.478587 0.882204" quat="0.619701 -0.443068 -0.361892 0.537303" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0792398 0.0255941 0.001" pos="0.505461 -0.650085 0.608696" quat="0.906134 -0.1011 0.399438 -0.0956526" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0829811 0.0264736 0.001" pos="-0.0706469 -0.287846 0.770792" quat="0.039328 0.109849 0.462203 0.879065" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.108432 0.0375122 0.001" pos="0.146529 -0.478485 0.838067" quat="0.880523 -0.173735 0.00595064 0.440976" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0421636 0.0155472 0.001" pos="0.115674 -0.559074 0.827538" quat="0.894289 -0.399694 0.0118862 0.200875" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.100033 0.0308565 0.001" pos="-0.457843 -0.462317 0.518004" quat="0.524145 -0.104567 0.0495607 0.84373" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.116066 0.0462464 0.001" pos="-0.0541167 -0.491696 0.914226" quat="0.224418 0.147196 -0.120304 0.95577" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.093013 0.0349074 0.001" pos="0.0860787 -0.63391 0.908478" quat="0.747061 -0.323266 -0.190479 -0.548741" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.119591 0.041707 0.001" pos="0.053932 -0.172559 0.64047" quat="0.408045 -0.38575 -0.272871 0.781177" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.11177 0.0358852 0.001" pos="-0.070136 -0.762299 0.714614" quat="0.858337 0.127837 0.0473008 -0.49465" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0535374 0.0236235 0.001" pos="0.117368 -0.217409 0.673421" quat="0.775621 0.000212204 0.262477 0.574036" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.088019 0.0335973 0.001" pos="-0.00809506 -0.880944 0.731734" quat="0.704397 0.116289 -0.0123627 -0.700107" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.105031 0.0421368 0.001" pos="-0.0695521 -0.605283 0.814685" quat="0.859342 0.0336486 -0.488411 0.147828" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0801627 0.0357406 0.001" pos="0.0480332 -0.20792 0.671304" quat="0.445503 -0.101029 0.134361 0.879356" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0425036 0.0160243 0.001" pos="-0.372715 -0.617176 0.507946" quat="-0.0858121 0.526527 -0.304216 -0.789214" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0970931 0.0296531 0.001" pos="0.0419796 -0.179452 0.779762" quat="0.520922 0.0318967 0.0470241 0.851711" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0934685 0.0403819 0.001" pos="0.377063 -0.625944 0.587224" quat="0.815678 -0.215108 0.399453 -0.358937" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.09836 0.0416401 0.001" pos="0.16631 -0.529225 0.854364" quat="0.990128 -0.104863 2.33148e-05 0.0930021" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0751738 0.0328806 0.001" pos="0.396245 -0.507716 0.729305" quat="0.800617 0.181903 -0.394847 0.412335" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0927733 0.0397433 0.001" pos="-0.1022 -0.611682 0.805452" quat="0.855674 0.125319 -0.501899 0.0146343" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0420642 0.015 0.001" pos="0.0993587 -0.235339 0.710645" quat="0.748632 0.615733 0.0874676 0.229723" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0428039 0.015 0.001" pos="-0.17222 -0.651161 0.68051" quat="0.185837 0.349199 -0.457942 -0.796124" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0474116 0.0177872 0.001" pos="0.192678 -0.277259 0.613199" quat="0.948587 0.222154 0.224962 0.0149305" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.117507 0.0458773 0.001" pos="0.520913 -0.701518 0.733512" quat="0.849349 0.196189 -0.305077 -0.383463" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.062527 0.0197887 0.001" pos="0.464499 -0.567345 0.720836" quat="0.541186 0.58793 0.0990831 0.592992" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0898552 0.0280145 0.001" pos="-0.123909 -0.767036 0.77489" quat="0.11892 -0.00502272 -0.0883104 0.988956" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0900811 0.0388636 0.001" pos="0.0477747 -0.180881 0.622448" quat="0.63131 -0.375016 0.184287 0.653337" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.12456 0.05 0.001" pos="-0.457752 -0.532139 0.421301" quat="0.108117 -0.529867 -0.258877 0.800334" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0940609 0.0297765 0.001" pos="0.443657 -0.637039 0.594986" quat="0.751006 0.364997 -0.0256768 -0.549643" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.081534 0.0286289 0.001" pos="-0.231384 -0.601985 0.735404" quat="0.125909 0.0920057 0.0488471 0.986558" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.083103 0.0253188 0.001" pos="0.152413 -0.225272 0.734219" quat="0.656451 0.313958 -0.440526 0.525775" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.099108 0.0305729 0.001" pos="-0.175125 -0.583404 0.805274" quat="0.245006 0.480846 0.0251807 0.841502" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0425977 0.0171472 0.001" pos="-0.00180098 -0.850585 0.821789" quat="0.563387 0.695352 -0.420581 -0.14897" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.124085 0.0415516 0.001" pos="0.0501621 -0.907028 0.858239" quat="0.894147 0.153052 -0.238526 -0.346672" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.122359 0.0492172 0.001" pos="-0.240152 -0.553708 0.765713" quat="0.17353 0.290369 0.271575 0.901011" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.123725 0.04024 0.001" pos="-0.0164221 -0.167117 0.783474" quat="0.543547 0.0300489 -0.062427 0.836514" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.101777 0.0446835 0.001" pos="-0.0233345 -0.4087 0.803228" quat="0.435109 -0.170293 -0.0607347 -0.882039" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0627576 0.0218128 0.001" pos="0.0866541 -0.498573 0.810045" quat="0.834378 0.21903 0.263812 0.431558" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0412858 0.0162174 0.001" pos="-0.223653 -0.59924 0.713586" quat="0.00822678 -0.183822 -0.326522 0.927106" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0777363 0.0301392 0.001" pos="-0.452631 -0.480778 0.536224" quat="0.519349 0.017656 0.111546 0.847067" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0663494 0.0276446 0.001" pos="0.367699 -0.60224 0.7269" quat="0.705146 0.0203793 -0.590491 -0.392013" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.106378 0.0378376 0.001" pos="0.0947289 -0.631538 0.941221" quat="0.768165 -0.260092 -0.237275 -0.534766" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0706171 0.026024 0.001" pos="0.0580926 -0.760211 0.850179" quat="0.756886 0.484762 -0.145545 0.413457" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.123362 0.0437672 0.001" pos="0.0173425 -0.218891 0.573506" quat="0.179277 -0.598321 -0.326599 0.709369" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.10276 0.0398738 0.001" pos="-0.0110259 -0.329831 0.888737" quat="0.220419 -0.44184 -0.0185254 -0.869396" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.119486 0.05 0.001" pos="-0.266743 -0.649277 0.655157" quat="0.222475 0.184342 0.15561 -0.944621" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0562845 0.0235726 0.001" pos="-0.0316777 -0.333483 0.820992" quat="0.254123 -0.236782 0.152902 -0.92519" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.115889 0.0435896 0.001" pos="0.489804 -0.506763 0.688228" quat="0.830159 0.0798801 -0.0156793 0.551551" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0587024 0.0224566 0.001" pos="0.118223 -0.300503 0.782747" quat="0.948077 0.306627 0.0186695 -0.0823546" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.110735 0.0477041 0.001" pos="0.146598 -0.258001 0.812508" quat="0.950002 0.138937 -0.092811 0.263778" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.100481 0.0374377 0.001" pos="-0.0346932 -0.397602 0.810555" quat="0.356177 -0.209229 0.0727254 -0.907784" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0648182 0.0208628 0.001" pos="0.427583 -0.577602 0.607698" quat="0.877539 0.248398 0.33336 -0.238945" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0749214 0.0264638 0.001" pos="0.12211 -0.599633 0.880064" quat="0.842464 -0.424301 -0.0751076 -0.323391" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0406496 0.015 0.001" pos="0.451497 -0.65373 0.630504" quat="0.905363 0.0197959 0.32613 -0.271228" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.119496 0.0488259 0.001" pos="-0.0647761 -0.200142 0.669214" quat="0.190247 -0.198503 -0.330162 0.902993" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.052821 0.0166615 0.001" pos="-0.43892 -0.50356 0.528063" quat="0.509051 -0.165844 -0.0412113 0.843602" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0956479 0.0356562 0.001" pos="-0.438269 -0.691307 0.494327" quat="0.561748 0.103442 0.153399 -0.806355" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0896552 0.0280357 0.001" pos="0.129356 -0.272872 0.719165" quat="0.926692 -0.152651 -0.284903 0.191755" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0440028 0.0168566 0.001" pos="0.154882 -0.232011 0.646016" quat="0.63385 0.0345008 0.209887 0.743634" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0690416 0.0273875 0.001" pos="-0.0150015 -0.241629 0.756787" quat="-0.00466754 0.346273 0.268648 0.898833" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0644057 0.0202782 0.001" pos="0.169113 -0.242537 0.577154" quat="0.75214 -0.345122 0.326746 0.456522" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0670681 0.0273044 0.001" pos="0.438512 -0.491205 0.591837" quat="0.810958 -0.362923 0.112201 0.445022" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0699975 0.0257818 0.001" pos="0.440434 -0.669708 0.709302" quat="0.84758 0.0851504 -0.364395 -0.376264" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0409189 0.0183275 0.001" pos="-0.160896 -0.578902 0.72884" quat="0.257532 0.387203 0.141951 0.873843" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0963349 0.0390751 0.001" pos="0.10086 -0.769198 0.832033" quat="0.93113 0.231283 -0.227037 0.167207" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0937151 0.0339992 0.001" pos="-0.354283 -0.696797 0.506028" quat="0.469331 0.457109 -0.201322 -0.728182" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.123435 0.0455555 0.001" pos="0.409728 -0.712129 0.80876" quat="0.498509 -0.501107 -0.047482 -0.70578" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0458787 0.0170758 0.001" pos="-0.0371578 -0.294807 0.806103" quat="0.0551295 0.0843007 -0.521456 0.847312" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0418363 0.0180869 0.001" pos="-0.0294011 -0.311313 0.814627" quat="0.118261 -0.178185 0.219831 -0.951808" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0486741 0.01581 0.001" pos="0.0658588 -0.605884 0.876953" quat="0.628699 -0.479892 -0.0628993 -0.608675" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0929229 0.0409529 0.001" pos="0.143453 -0.225508 0.582629" quat="0.711054 0.154196 0.485329 0.484853" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0688468 0.0267913 0.001" pos="-0.00528715 -0.381284 0.811083" quat="0.47468 0.0384902 -0.438236 -0.762329" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.121373 0.0375171 0.001" pos="0.472466 -0.568163 0.748116" quat="0.872759 -0.0405967 -0.471575 -0.119418" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0982978 0.0333697 0.001" pos="-0.0204856 -0.40413 0.82182" quat="0.479264 0.0324313 -0.426627 -0.766318" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.100108 0.0403729 0.001" pos="0.38637 -0.581036 0.779105" quat="0.532767 -0.496406 -0.40174 -0.555289" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0626617 0.0248791 0.001" pos="-0.209938 -0.653907 0.767211" quat="0.050464 0.136336 -0.0582395 0.987661" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.106169 0.043327 0.001" pos="0.0672484 -0.66438 0.957704" quat="0.63085 -0.198106 -0.237425 -0.711626" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0539267 0.016193 0.001" pos="0.0489298 -0.791853 0.771159" quat="0.895708 0.273042 -0.345841 -0.0595772" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0430941 0.0176581 0.001" pos="-0.367437 -0.669969 0.559452" quat="0.630449 0.210883 -0.230473 -0.710595" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0885889 0.0300009 0.001" pos="0.00953444 -0.589826 0.957174" quat="0.231048 -0.307583 -0.297859 -0.873664" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.109447 0.0329397 0.001" pos="-0.243237 -0.508775 0.780282" quat="0.491902 0.0904175 -0.129544 0.856198" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0909023 0.0355728 0.001" pos="-0.0362354 -0.677233 0.728602" quat="0.952176 0.110439 -0.148014 -0.243426" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.119156 0.0388947 0.001" pos="-0.185116 -0.764058 0.693632" quat="0.579299 0.19274 0.0709479 -0.788815" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0688999 0.0285096 0.001" pos="0.393061 -0.585454 0.568642" quat="0.84305 -0.0682108 0.448741 -0.288524" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0582515 0.0212971 0.001" pos="0.13389 -0.240339 0.622996" quat="0.650091 -0.0817675 0.140861 0.742196" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0862366 0.0314355 0.001" pos="0.39934 -0.649623 0.635168" quat="0.76876 0.221612 -0.00077148 -0.599913" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.065743 0.0200142 0.001" pos="-0.0186746 -0.243922 0.65163" quat="0.2193 -0.254932 -0.113507 0.934898" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.124993 0.0493594 0.001" pos="-0.445304 -0.549544 0.477075" quat="0.215022 -0.317002 -0.00782125 0.923696" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0864622 0.0264755 0.001" pos="0.149744 -0.50384 0.855884" quat="0.975077 -0.0599848 0.0483479 0.208062" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0604142 -0.310172 0.3" quat="0.955218 0 0 -0.295902" material="board"/>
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
    <body name="avocado" pos="0.0495858 -0.350172 0.538365" quat="0.987197 0.13418 0.0862429 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0176515 0.0176515 0.0199966" pos="0 0 -0.00458884" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0134204 0.0134204 0.0185508" pos="0 0 0.00603464" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0225854 0.000349687 -0.000768337 0.0469936" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000349687 -0.000768337 0.0469936 0.00139875 -0.00307335 0.0714019" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00139875 -0.00307335 0.0714019 0.00314719 -0.00691504 0.0958101" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0737985 0.00323845 0.578938" xyaxes="-0.99561 0.0935964 0 -0.0178822 -0.190217 0.981579" fovy="69.4"/>
  </worldbody>
</mujoco>
