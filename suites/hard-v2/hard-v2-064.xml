<mujoco model="hard-v2-064">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.322094" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.322094 0.0603712 -0.517598 0.479943" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0603712 -0.517598 0.479943 0.102833 -0.541674 0.589413" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.102833 -0.541674 0.589413 0.102454 -0.560271 0.681733" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.102833 -0.541674 0.589413 0.124578 -0.587517 0.669696" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.102833 -0.541674 0.589413 0.131083 -0.507096 0.658479" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.0603712 -0.517598 0.479943 0.062911 -0.459077 0.582931" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.062911 -0.459077 0.582931 0.100551 -0.392127 0.623979" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.062911 -0.459077 0.582931 0.0349092 -0.432822 0.66951" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0603712 -0.517598 0.479943 0.122794 -0.448558 0.54713" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.122794 -0.448558 0.54713 0.125355 -0.377702 0.580429" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.122794 -0.448558 0.54713 0.173813 -0.418914 0.617229" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.122794 -0.448558 0.54713 0.175356 -0.394945 0.569641" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.322094 -0.0156259 -0.473362 0.552328" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="-0.0156259 -0.473362 0.552328 -0.0832422 -0.402511 0.663523" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="-0.0832422 -0.402511 0.663523 -0.0809573 -0.350821 0.704699" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="-0.0832422 -0.402511 0.663523 -0.105894 -0.348578 0.685631" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="-0.0156259 -0.473362 0.552328 0.0263323 -0.357962 0.662364" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.0263323 -0.357962 0.662364 0.0198878 -0.338311 0.672599" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.0263323 -0.357962 0.662364 0.024626 -0.344772 0.698955" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.0263323 -0.357962 0.662364 0.0294758 -0.338095 0.670875" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.322094 -0.114991 -0.562617 0.528919" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="-0.114991 -0.562617 0.528919 -0.253569 -0.65089 0.617428" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.253569 -0.65089 0.617428 -0.346681 -0.642613 0.690061" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.253569 -0.65089 0.617428 -0.363978 -0.651972 0.660566" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.253569 -0.65089 0.617428 -0.3807 -0.659146 0.653948" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="-0.114991 -0.562617 0.528919 -0.253104 -0.554872 0.599774" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="-0.253104 -0.554872 0.599774 -0.324803 -0.521572 0.674338" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.006" fromto="-0.253104 -0.554872 0.599774 -0.333532 -0.506211 0.651537" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.322094 0.0232745 -0.672994 0.550654" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00848528" fromto="0.0232745 -0.672994 0.550654 0.0279433 -0.67362 0.771427" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.006" fromto="0.0279433 -0.67362 0.771427 0.0744753 -0.630499 0.914301" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.006" fromto="0.0279433 -0.67362 0.771427 0.003295 -0.713882 0.905228" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00848528" fromto="0.0232745 -0.672994 0.550654 0.107187 -0.670587 0.739178" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.006" fromto="0.107187 -0.670587 0.739178 0.12832 -0.716348 0.875063" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.006" fromto="0.107187 -0.670587 0.739178 0.0951851 -0.669619 0.89049" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.003" fromto="0.0184379 -0.379674 0.641661 0.00544223 -0.379263 0.646184" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.102932 0.0383954 0.001" pos="-0.0170483 -0.700192 0.909907" quat="0.126847 -0.0898396 0.0497728 -0.986591" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0479562 0.0156055 0.001" pos="-0.380088 -0.687421 0.600898" quat="0.251522 0.404677 -0.0540777 -0.877524" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.11716 0.0422591 0.001" pos="-0.0268773 -0.635278 0.865267" quat="0.0855743 0.130091 0.41892 0.894572" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.118946 0.0365346 0.001" pos="-0.227889 -0.359349 0.66199" quat="0.0273993 -0.0678783 -0.419232 0.904923" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0763636 0.0318773 0.001" pos="0.0532026 -0.540999 0.682304" quat="0.209846 -0.358949 -0.318923 -0.851709" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.074546 0.0296955 0.001" pos="0.147975 -0.317073 0.518535" quat="0.783818 -0.109238 0.37347 0.483959" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0585646 0.0241158 0.001" pos="0.148433 -0.379687 0.643213" quat="0.812415 -0.00150126 -0.576074 0.0901057" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.107654 0.0391381 0.001" pos="0.100636 -0.335392 0.655319" quat="0.608844 0.592891 0.290835 0.439549" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.112092 0.05 0.001" pos="-0.457661 -0.614406 0.563241" quat="0.0390838 -0.442374 -0.324088 0.835311" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0809143 0.0260312 0.001" pos="0.157243 -0.602193 0.918812" quat="0.879981 0.221676 -0.0631459 0.415338" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0881267 0.0363963 0.001" pos="0.14222 -0.324404 0.632878" quat="0.537467 0.281815 0.206412 0.767531" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0988578 0.0374909 0.001" pos="0.141771 -0.69014 0.628684" quat="0.763567 0.046337 0.15108 -0.626093" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0546319 0.018446 0.001" pos="-0.350156 -0.706894 0.693523" quat="0.569315 -0.0657962 -0.151459 -0.805364" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0765918 0.0251263 0.001" pos="-0.408087 -0.537356 0.639643" quat="0.0631972 0.20337 -0.122478 -0.969353" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0520102 0.0176964 0.001" pos="0.0637681 -0.608106 0.666578" quat="0.238774 -0.186682 0.130445 -0.943992" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0584103 0.017709 0.001" pos="0.183168 -0.346771 0.607385" quat="0.736219 0.147317 0.215974 0.624207" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.120108 0.0372265 0.001" pos="-0.378064 -0.54022 0.625834" quat="0.478876 -0.0622698 -0.0622172 0.873458" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.124502 0.0478073 0.001" pos="0.071502 -0.842689 0.87346" quat="0.494059 -0.233318 0.343937 -0.763659" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0755624 0.0259974 0.001" pos="0.145879 -0.515047 0.709221" quat="0.786632 0.18298 -0.325804 0.491508" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.083454 0.0263143 0.001" pos="0.177894 -0.643111 0.914155" quat="0.858772 0.139681 -0.196898 0.451919" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0660827 0.0198677 0.001" pos="0.215853 -0.366134 0.505576" quat="0.7937 -0.346067 0.336224 0.370447" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0850568 0.0283773 0.001" pos="0.0135973 -0.250423 0.675624" quat="0.40106 -0.53027 -0.54176 0.514257" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0420185 0.015 0.001" pos="0.128688 -0.553846 0.684452" quat="0.726735 -0.0780872 -0.443504 -0.518713" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0659381 0.0280017 0.001" pos="-0.100636 -0.336267 0.759098" quat="0.587707 0.400348 -0.447135 0.542579" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0990384 0.03219 0.001" pos="0.180877 -0.323542 0.485991" quat="0.518149 -0.541122 -0.0143744 0.662195" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.117898 0.05 0.001" pos="-0.107886 -0.650404 0.938789" quat="0.22463 0.172787 0.134637 0.949505" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.107306 0.0452577 0.001" pos="-0.0630889 -0.262573 0.688441" quat="0.322657 0.189521 0.499814 0.781128" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0669508 0.0232909 0.001" pos="-0.359551 -0.685241 0.72262" quat="0.47626 -0.38336 -0.348949 -0.710244" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.118326 0.0492381 0.001" pos="-0.28143 -0.490146 0.75295" quat="0.676379 0.301879 -0.503337 0.445009" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.107344 0.0330104 0.001" pos="0.149451 -0.332702 0.477974" quat="0.689028 -0.213683 0.267049 0.638955" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.123131 0.05 0.001" pos="-0.283785 -0.404203 0.732545" quat="0.801756 -0.00821434 -0.275483 0.53031" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.109499 0.0346374 0.001" pos="0.0125048 -0.483777 0.706077" quat="0.368411 0.0515206 -0.396552 0.839265" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.040738 0.0172915 0.001" pos="-0.339137 -0.595268 0.660037" quat="0.506083 -0.176442 -0.187061 0.82326" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0984841 0.0343278 0.001" pos="0.237801 -0.586179 0.677275" quat="0.984537 -0.171862 -0.0339298 6.44221e-05" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.107543 0.0418225 0.001" pos="0.0325354 -0.306896 0.543175" quat="0.327898 -0.117305 0.131532 0.928128" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0592301 0.0229615 0.001" pos="-0.406667 -0.662045 0.650893" quat="0.242686 0.192479 0.404762 -0.860362" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0768972 0.028637 0.001" pos="0.123028 -0.333307 0.553074" quat="0.553041 -0.22064 -0.249523 0.763677" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0426805 0.0170659 0.001" pos="0.112234 -0.419186 0.663639" quat="0.794023 -0.267988 -0.492296 -0.235277" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0865473 0.0342904 0.001" pos="0.16365 -0.490648 0.7232" quat="0.876025 -0.184122 -0.30198 0.327852" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0590725 0.0185045 0.001" pos="0.147439 -0.626247 0.606474" quat="0.852097 0.0477975 0.152072 -0.498518" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.101036 0.0311932 0.001" pos="0.230635 -0.561185 0.647156" quat="0.960217 -0.273221 -0.0556992 0.0152292" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.050666 0.0157397 0.001" pos="-0.0244485 -0.301079 0.676108" quat="0.285067 -0.0909496 -0.415118 0.859152" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.102522 0.0343338 0.001" pos="-0.428592 -0.702736 0.580594" quat="-0.00543976 0.434359 -0.507372 -0.744229" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.105211 0.0323646 0.001" pos="-0.40134 -0.759645 0.678456" quat="0.525973 -0.148663 0.0605435 -0.835216" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.100834 0.034904 0.001" pos="-0.375298 -0.50256 0.572131" quat="0.256048 -0.19303 0.324192 0.889988" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.111098 0.0345519 0.001" pos="-0.0922434 -0.298879 0.71062" quat="0.183723 0.0532794 0.0327393 0.980987" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0744404 0.0287592 0.001" pos="0.136016 -0.749593 0.81358" quat="0.741509 -0.364865 0.08374 -0.556799" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.11208 0.0348115 0.001" pos="-0.427746 -0.484313 0.60981" quat="0.143418 -0.272762 -0.0376347 0.950587" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0454945 0.0202298 0.001" pos="-0.377698 -0.69455 0.690427" quat="0.492436 -0.0337802 0.0533995 -0.868052" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0771362 0.0317511 0.001" pos="0.162847 -0.40602 0.641535" quat="0.707447 -0.340585 -0.609016 -0.112338" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0956792 0.0350476 0.001" pos="0.13035 -0.399451 0.635853" quat="0.694909 0.134308 0.259158 0.657191" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0604866 0.0263572 0.001" pos="0.170553 -0.49598 0.611144" quat="0.686799 0.468985 -0.513024 -0.212524" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0707941 0.0302957 0.001" pos="-0.0371316 -0.627804 0.825201" quat="0.381251 0.0393271 -0.362025 0.849729" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0716871 0.0275748 0.001" pos="0.204795 -0.350796 0.590429" quat="0.756647 0.621885 0.0632103 0.191701" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0877843 0.0315425 0.001" pos="-0.320381 -0.571077 0.764306" quat="0.288933 -0.661838 0.0631453 -0.68884" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.114383 0.036266 0.001" pos="-0.0819528 -0.259862 0.618728" quat="0.631576 0.316051 0.621169 0.339666" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0482732 0.0165201 0.001" pos="0.144089 -0.546154 0.713421" quat="0.780701 0.211401 -0.306727 0.501731" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0580336 0.0242555 0.001" pos="0.0438258 -0.602867 0.690802" quat="0.314045 0.000380674 -0.198825 -0.928355" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0545044 0.0203129 0.001" pos="0.0792406 -0.735326 0.906091" quat="0.614085 0.0890228 -0.293755 -0.727105" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0621151 0.0223048 0.001" pos="0.0252272 -0.639741 0.903136" quat="0.187339 0.106348 0.112955 0.969967" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.106839 0.0381769 0.001" pos="-0.0132476 -0.660989 0.993167" quat="0.134904 -0.349007 5.28447e-05 -0.927359" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.111526 0.0418407 0.001" pos="-0.42822 -0.637493 0.769195" quat="-0.122817 0.545096 0.328547 0.761475" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0534435 0.0185925 0.001" pos="0.00468247 -0.30179 0.619868" quat="0.596885 -0.110698 0.47263 0.638824" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0566653 0.0254283 0.001" pos="0.128333 -0.384196 0.643413" quat="0.667441 0.281983 -0.590035 0.356182" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0561395 0.0186718 0.001" pos="-0.133114 -0.318707 0.6759" quat="0.352094 -0.116728 0.0538757 0.927093" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.101279 0.0378534 0.001" pos="0.0502677 -0.772846 0.879017" quat="0.507068 -0.193087 0.10501 -0.83341" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0591589 0.0246483 0.001" pos="0.103658 -0.741193 0.879784" quat="0.727873 -0.106589 -0.078895 -0.672767" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.112938 0.0476151 0.001" pos="0.0333719 -0.464894 0.726631" quat="0.416984 0.236675 0.00212609 0.877556" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0682802 0.0231081 0.001" pos="-0.011142 -0.346547 0.7499" quat="0.919624 0.271018 -0.263952 0.105691" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0456348 0.0180077 0.001" pos="0.153923 -0.658609 0.879068" quat="0.971517 0.142229 -0.149141 0.116971" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0496863 0.0209067 0.001" pos="0.126894 -0.368426 0.644428" quat="0.543255 0.465589 -0.459779 0.526027" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0400346 0.0169141 0.001" pos="-0.33732 -0.697489 0.62739" quat="0.496329 0.0480026 0.135957 -0.856077" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0727081 0.0309377 0.001" pos="0.0206006 -0.695216 0.801069" quat="0.161643 -0.041106 -0.270646 -0.948121" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.058015 0.0227127 0.001" pos="-0.253684 -0.481321 0.642468" quat="0.77916 0.0358887 -0.25613 0.570981" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0711237 0.0242115 0.001" pos="-0.406121 -0.51547 0.606122" quat="-0.00692533 0.280234 -0.214929 -0.935535" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.110216 0.047303 0.001" pos="-0.178364 -0.354793 0.778314" quat="0.149373 0.408648 -0.25247 0.864264" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.059342 0.0182072 0.001" pos="0.186 -0.343824 0.558569" quat="0.947751 0.10299 0.169111 0.250124" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0457287 0.0176515 0.001" pos="0.0767976 -0.680548 0.948618" quat="0.702541 -0.159862 -0.255484 -0.644677" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0982918 0.0402134 0.001" pos="0.12083 -0.326062 0.627781" quat="0.551982 0.176775 0.00294117 0.814897" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0733476 0.0224474 0.001" pos="0.216753 -0.457691 0.586362" quat="0.928905 0.282286 -0.223897 -0.0855577" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.109855 0.0336411 0.001" pos="0.137565 -0.781741 0.92544" quat="0.79386 0.198755 -0.29916 -0.490699" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0654073 0.0248189 0.001" pos="-0.390718 -0.501301 0.597837" quat="-0.0417815 -0.335782 -0.257423 0.905118" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0887819 0.0269513 0.001" pos="0.166096 -0.677167 0.928386" quat="0.964646 -0.104258 -0.0446353 -0.237901" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0864918 0.030274 0.001" pos="-0.0881052 -0.675976 0.927804" quat="0.191093 0.114891 0.00404614 0.974816" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.111418 0.0463049 0.001" pos="-0.0375743 -0.375088 0.818905" quat="0.819798 0.00944847 -0.564678 -0.094762" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.111301 0.0336705 0.001" pos="0.0784532 -0.547743 0.919094" quat="0.557694 0.350342 0.244107 0.711793" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0405568 0.015 0.001" pos="-0.301621 -0.596141 0.64124" quat="0.573037 0.010372 -0.00393253 0.819454" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0695012 0.022443 0.001" pos="-0.408068 -0.706061 0.616126" quat="0.375848 0.262227 0.0502768 -0.887383" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0740029 0.0275406 0.001" pos="-0.409248 -0.725569 0.639222" quat="0.495154 0.0224327 0.203915 -0.844238" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0918555 0.0301802 0.001" pos="-0.0317213 -0.509108 0.703297" quat="0.432467 -0.0281073 -0.313547 -0.844909" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.109149 0.0475846 0.001" pos="0.172106 -0.324922 0.537243" quat="0.799083 0.0542324 0.186666 0.56893" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0880076 0.0362108 0.001" pos="-0.390258 -0.533588 0.577117" quat="-0.0398765 0.281464 -0.292304 -0.913097" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0757643 0.0276775 0.001" pos="-0.191185 -0.354664 0.69681" quat="0.0091875 0.0860079 0.132312 0.987427" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.121339 0.0415168 0.001" pos="0.161796 -0.362868 0.707922" quat="0.796362 -0.0104325 -0.59896 0.0833398" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.105517 0.0339428 0.001" pos="-0.0367663 -0.426738 0.762493" quat="0.278818 -0.409337 0.267842 -0.826417" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.106018 0.0450595 0.001" pos="0.239331 -0.327319 0.572923" quat="0.857774 0.186868 0.295498 0.376808" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.108376 0.0364782 0.001" pos="0.143069 -0.589268 0.798257" quat="0.946105 -0.0892314 0.0623492 0.305018" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0714638 0.0222203 0.001" pos="0.182296 -0.535993 0.700263" quat="0.799437 0.460775 -0.0860164 0.375751" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.124292 0.05 0.001" pos="0.0548189 -0.540045 0.906993" quat="0.587279 -0.0804632 -0.284212 0.75356" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0418309 0.0166819 0.001" pos="0.12865 -0.439166 0.639469" quat="0.0857455 -0.526188 0.000253809 -0.846034" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.104627 0.042261 0.001" pos="-0.416247 -0.748087 0.719464" quat="0.483805 -0.299463 -0.0755834 -0.818866" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0972643 0.0427458 0.001" pos="-0.253987 -0.571364 0.703129" quat="0.680604 0.264246 -0.27854 0.623994" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0455371 0.0186468 0.001" pos="0.157767 -0.460706 0.633378" quat="0.770399 -0.384973 -0.0512509 0.505623" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.117357 0.05 0.001" pos="0.193357 -0.644174 0.637472" quat="0.881179 -0.256964 0.0574189 -0.392678" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0887789 0.0353301 0.001" pos="0.147478 -0.499352 0.662881" quat="0.658315 -0.246968 -0.356331 -0.615351" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0400647 0.015 0.001" pos="0.0564517 -0.631748 0.900368" quat="0.384476 0.0216697 -0.182296 0.904697" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0983987 0.0315072 0.001" pos="-0.0598132 -0.778691 0.829528" quat="0.363823 -0.191647 0.524585 -0.745463" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.123214 0.0404818 0.001" pos="0.208882 -0.392079 0.551432" quat="0.964725 0.12574 0.219726 0.0722225" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.108193 0.0451374 0.001" pos="0.274318 -0.429256 0.630031" quat="0.955912 -0.00759678 -0.260791 -0.134767" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0595152 0.0260302 0.001" pos="-0.289161 -0.561663 0.68195" quat="0.284398 -0.549922 -0.175231 -0.765505" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0694887 0.0263213 0.001" pos="-0.156595 -0.321539 0.700786" quat="0.23356 0.013621 -0.0261446 0.971895" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0769407 0.0301536 0.001" pos="0.103138 -0.381629 0.648092" quat="0.359281 0.315345 -0.137406 0.867522" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0681464 0.0288629 0.001" pos="0.0839024 -0.777156 0.840099" quat="0.512024 -0.0796495 0.0955823 -0.849913" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.117861 0.0370724 0.001" pos="-0.421304 -0.702933 0.607187" quat="0.0181162 0.333985 -0.612257 -0.716426" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0461576 0.0179122 0.001" pos="0.0670231 -0.722112 0.896451" quat="0.510815 0.0660052 -0.309015 -0.799513" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0814594 0.0300441 0.001" pos="0.210836 -0.401793 0.486944" quat="0.896119 -0.128437 0.3891 0.170516" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0915429 0.0390744 0.001" pos="-0.0831501 -0.732645 0.834205" quat="0.17661 0.0648674 -0.270511 -0.944153" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0671751 0.0228882 0.001" pos="0.0525212 -0.765403 0.837017" quat="0.777779 -0.333826 0.169961 -0.504712" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.046648 0.0173847 0.001" pos="0.0459865 -0.581682 0.687911" quat="0.117127 -0.167792 0.484256 -0.850661" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.059796 0.0243181 0.001" pos="-0.371477 -0.642183 0.58028" quat="0.130402 -0.424817 0.0630458 0.893617" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.121336 0.0392241 0.001" pos="-0.409922 -0.602928 0.677869" quat="0.346655 -0.107117 -0.158584 -0.918263" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.11229 0.0390685 0.001" pos="-0.019783 -0.570707 0.65383" quat="0.115112 -0.0755597 -0.312165 -0.939996" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.124529 0.0389253 0.001" pos="0.112457 -0.746615 0.981701" quat="0.77759 0.177372 -0.411274 -0.441301" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.120423 0.0394479 0.001" pos="0.0596124 -0.811549 0.79387" quat="0.542382 0.0161894 -0.042781 -0.838886" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0653588 0.0233916 0.001" pos="-0.0617331 -0.289683 0.657952" quat="0.733528 -0.287028 0.141427 0.599625" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.077464 0.0309441 0.001" pos="-0.322758 -0.540794 0.722328" quat="0.119272 -0.624774 0.00317453 -0.771635" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0418125 0.015 0.001" pos="0.10481 -0.630322 0.640313" quat="0.550181 -0.265612 0.463131 -0.642075" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0860042 0.0286233 0.001" pos="0.158456 -0.637724 0.856015" quat="0.968257 -0.243648 0.0285748 0.0479249" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.107502 0.0324533 0.001" pos="-0.0389647 -0.353032 0.621228" quat="0.40373 -0.00673638 0.201854 0.892307" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0802849 0.030888 0.001" pos="0.215736 -0.688702 0.866078" quat="0.979688 -0.145671 -0.110483 0.0823638" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0520698 0.0187645 0.001" pos="0.0503548 -0.360215 0.63788" quat="0.41159 0.142702 -0.111618 0.89318" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0641189 0.0234261 0.001" pos="0.0605542 -0.586867 0.714428" quat="-0.0738672 -0.307657 0.23934 -0.917937" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.108752 0.0410712 0.001" pos="0.0581666 -0.821603 0.900238" quat="0.739581 -0.405761 0.22164 -0.489137" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0901703 0.0397264 0.001" pos="-0.428077 -0.68929 0.642557" quat="0.16536 0.292713 -0.244283 -0.909561" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.109472 0.0490218 0.001" pos="0.131056 -0.44848 0.746994" quat="0.795111 -0.504002 -0.243484 -0.233444" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0822292 0.0319323 0.001" pos="-0.0689625 -0.778398 0.896853" quat="0.348097 -0.0851175 0.336641 -0.870779" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0580717 0.0177749 0.001" pos="0.17618 -0.340415 0.522399" quat="0.707174 -0.132342 0.336112 0.607798" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.10965 0.0473543 0.001" pos="-0.0710557 -0.623549 0.93618" quat="0.432543 0.0488424 -0.347396 0.830564" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0898392 0.0376181 0.001" pos="-0.108448 -0.276862 0.609201" quat="0.681018 -0.155022 0.400184 0.593326" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.124256 0.0411177 0.001" pos="-0.182347 -0.36018 0.790167" quat="0.0390713 0.369501 -0.0604618 0.926438" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0792642 0.0268124 0.001" pos="-0.401841 -0.629609 0.583244" quat="0.2586 -0.329573 0.312679 0.85249" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.109628 0.0455714 0.001" pos="0.162125 -0.338383 0.534795" quat="0.876172 -0.0560685 0.358455 0.317316" material="leaf"/>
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
    <body name="avocado" pos="0.0236923 -0.382565 0.533215" quat="0.998081 0.0168689 -0.0595827 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0198182 0.0198182 0.0245274" pos="0 0 -0.0051924" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0153715 0.0153715 0.0228914" pos="0 0 0.00682837" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0277198 -0.000521222 0.000793518 0.0565338" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000521222 0.000793518 0.0565338 -0.00208489 0.00317407 0.0853478" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00208489 0.00317407 0.0853478 -0.004691 0.00714166 0.114162" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0468771 -0.0999189 0.557403" xyaxes="-0.996005 0.0892921 0 -0.00318798 -0.0355601 0.999362" fovy="69.4"/>
  </worldbody>
</mujoco>
