<mujoco model="hard-v2-123">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.245633" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.245633 -0.0869009 -0.498778 0.420008" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0869009 -0.498778 0.420008 -0.148014 -0.5225 0.541545" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.148014 -0.5225 0.541545 -0.169527 -0.471012 0.632833" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.148014 -0.5225 0.541545 -0.172058 -0.541254 0.644566" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.0869009 -0.498778 0.420008 -0.14695 -0.397758 0.507303" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.14695 -0.397758 0.507303 -0.214848 -0.34357 0.531606" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.14695 -0.397758 0.507303 -0.181682 -0.334854 0.523885" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="-0.0869009 -0.498778 0.420008 -0.176612 -0.516686 0.530459" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.176612 -0.516686 0.530459 -0.223816 -0.466682 0.61064" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.176612 -0.516686 0.530459 -0.214568 -0.529366 0.60763" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.012" fromto="0.01 -0.5 0.245633 -0.0627113 -0.66293 0.454416" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00848528" fromto="-0.0627113 -0.66293 0.454416 -0.155545 -0.644052 0.6086" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.006" fromto="-0.155545 -0.644052 0.6086 -0.261281 -0.653675 0.698799" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="-0.155545 -0.644052 0.6086 -0.211447 -0.683518 0.693621" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="-0.0627113 -0.66293 0.454416 -0.0436331 -0.783038 0.607798" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="-0.0436331 -0.783038 0.607798 -0.111931 -0.841377 0.716495" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.006" fromto="-0.0436331 -0.783038 0.607798 -0.00347039 -0.8138 0.73815" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.245633 0.0718278 -0.616713 0.434284" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00848528" fromto="0.0718278 -0.616713 0.434284 0.108504 -0.583582 0.583541" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.108504 -0.583582 0.583541 0.137428 -0.527198 0.656933" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.108504 -0.583582 0.583541 0.155983 -0.524308 0.648406" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.108504 -0.583582 0.583541 0.0906135 -0.529283 0.685748" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="0.0718278 -0.616713 0.434284 0.107033 -0.745515 0.549323" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="0.107033 -0.745515 0.549323 0.162191 -0.822813 0.600306" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="0.107033 -0.745515 0.549323 0.181717 -0.831314 0.609752" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.012" fromto="0.01 -0.5 0.245633 0.0689887 -0.520449 0.426653" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="0.0689887 -0.520449 0.426653 0.0471478 -0.495368 0.571076" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.0471478 -0.495368 0.571076 0.00351565 -0.481745 0.657567" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.0471478 -0.495368 0.571076 0.0838366 -0.488402 0.667404" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.0471478 -0.495368 0.571076 0.012586 -0.44417 0.650027" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="0.0689887 -0.520449 0.426653 0.102286 -0.457867 0.520085" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.102286 -0.457867 0.520085 0.155887 -0.415568 0.582649" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.102286 -0.457867 0.520085 0.0986638 -0.401408 0.589033" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.102286 -0.457867 0.520085 0.0967046 -0.404372 0.569942" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="0.0689887 -0.520449 0.426653 0.0476133 -0.505614 0.53957" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.0476133 -0.505614 0.53957 0.0660114 -0.496826 0.618833" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="0.0476133 -0.505614 0.53957 0.0394635 -0.458697 0.593372" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.012" fromto="0.01 -0.5 0.245633 0.0183709 -0.470161 0.535886" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.0069282" fromto="0.0183709 -0.470161 0.535886 0.073549 -0.340464 0.664843" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.0069282" fromto="0.0183709 -0.470161 0.535886 -0.0108332 -0.345746 0.686931" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.0069282" fromto="0.0183709 -0.470161 0.535886 0.0591544 -0.349484 0.68488" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.003" fromto="0.01 -0.5 0.245633 0.0250054 -0.360969 0.692122" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0715778 0.0227384 0.001" pos="0.166702 -0.368955 0.545246" quat="0.910632 -0.254222 -0.0354744 0.323823" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0810042 0.0326122 0.001" pos="0.157539 -0.525255 0.624433" quat="0.942335 0.297803 -0.0732833 -0.133965" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0528195 0.0232012 0.001" pos="0.103373 -0.408713 0.570637" quat="0.907068 -0.396968 0.0351891 0.135664" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.043839 0.017083 0.001" pos="0.0536846 -0.295261 0.662854" quat="0.645819 -0.191891 0.0690225 0.735752" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.11654 0.0463721 0.001" pos="0.085825 -0.362642 0.646577" quat="0.737476 -0.152854 -0.232648 0.615338" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0602063 0.0245696 0.001" pos="0.180069 -0.867725 0.545597" quat="0.803487 0.0390638 0.398771 -0.4403" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.105496 0.0423501 0.001" pos="0.0900295 -0.428409 0.66902" quat="0.0888067 0.5573 -0.096347 0.819907" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0803929 0.0322213 0.001" pos="-0.143523 -0.834925 0.601626" quat="0.127967 0.248324 -0.270993 -0.921153" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0946183 0.0286386 0.001" pos="-0.2771 -0.390546 0.590847" quat="0.242755 -0.263234 -0.27511 -0.89224" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0658382 0.0242646 0.001" pos="0.198678 -0.368617 0.535705" quat="0.886398 0.0870562 0.321474 0.321519" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0957074 0.0357812 0.001" pos="-0.274489 -0.472849 0.614442" quat="0.0460585 0.0206338 0.0927298 0.994411" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0519435 0.0170166 0.001" pos="-0.0045666 -0.430263 0.555773" quat="0.363152 -0.140384 0.0626262 0.918962" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.108449 0.0332352 0.001" pos="-0.207557 -0.230164 0.483381" quat="0.7111 0.15449 0.396304 0.559833" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0923565 0.0280136 0.001" pos="0.239736 -0.878063 0.534362" quat="0.816675 -0.34002 0.456756 -0.0938173" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.115204 0.0348612 0.001" pos="-0.0952178 -0.255089 0.522689" quat="0.876447 0.0254533 -0.0152437 0.480583" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0644386 0.0272891 0.001" pos="-0.00208112 -0.299674 0.693803" quat="0.33654 -0.0362477 -0.264164 0.90313" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0478885 0.0179538 0.001" pos="-0.136759 -0.590228 0.624757" quat="0.780789 0.33164 -0.314243 -0.426185" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0819424 0.0336549 0.001" pos="-0.00564312 -0.55711 0.628584" quat="0.371155 -0.196791 -0.200877 -0.884966" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0618893 0.0197878 0.001" pos="-0.325061 -0.635178 0.660044" quat="0.0502137 -0.287622 -0.257387 0.921143" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0611752 0.0230472 0.001" pos="-0.215682 -0.346033 0.462643" quat="0.0329304 -0.405514 -0.244693 0.880113" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0539069 0.0192199 0.001" pos="0.08058 -0.476367 0.645092" quat="0.50808 -0.374116 -0.279365 0.723773" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0419195 0.0178142 0.001" pos="-0.133247 -0.57891 0.66233" quat="0.746855 0.532103 -0.3479 -0.195039" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0476274 0.0202984 0.001" pos="0.0763062 -0.293315 0.626947" quat="0.672713 -0.305385 0.062475 0.67104" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0966595 0.0369169 0.001" pos="0.165034 -0.915342 0.5466" quat="0.398631 0.566474 -0.319859 -0.646445" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.124623 0.0499157 0.001" pos="0.199089 -0.535974 0.622816" quat="0.962046 0.232496 -0.0597518 -0.129778" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0775741 0.0343615 0.001" pos="0.130701 -0.564487 0.660222" quat="0.787333 0.411374 -0.266276 -0.374133" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0700109 0.0216235 0.001" pos="-0.051147 -0.490947 0.616574" quat="0.119473 0.0399805 -0.683213 -0.719269" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.104593 0.034773 0.001" pos="-0.141996 -0.600461 0.668358" quat="0.878887 -0.152491 -0.240311 -0.382825" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0435385 0.0157901 0.001" pos="-0.217941 -0.632142 0.711383" quat="0.516036 0.284887 -0.140984 0.795405" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0428169 0.0183571 0.001" pos="0.0935119 -0.332963 0.606053" quat="0.858178 -0.22059 0.175847 0.428893" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0825544 0.036083 0.001" pos="0.0918108 -0.832791 0.729337" quat="0.982889 -0.149256 0.0596196 -0.0899806" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.121847 0.0473255 0.001" pos="-0.158006 -0.68424 0.765528" quat="0.698628 -0.356844 -0.45184 -0.424761" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0990978 0.0412237 0.001" pos="0.189828 -0.529892 0.65949" quat="0.974989 -0.117785 0.0572639 -0.179564" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.114815 0.0369766 0.001" pos="-0.160284 -0.36524 0.578796" quat="0.785624 -0.228715 -0.166616 0.550203" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0686864 0.0278212 0.001" pos="0.173417 -0.364337 0.595442" quat="0.957639 0.171911 0.00148162 0.231023" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0970594 0.0354414 0.001" pos="-0.0803386 -0.46563 0.586349" quat="0.120482 -0.104212 0.138985 0.977398" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0620165 0.0232029 0.001" pos="0.0761787 -0.341053 0.531201" quat="0.599104 -0.0884206 0.311756 0.732165" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0908433 0.0301469 0.001" pos="0.0609284 -0.392406 0.635372" quat="0.688227 -0.0482938 -0.163012 0.705294" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0848007 0.0348854 0.001" pos="-0.303851 -0.512335 0.573876" quat="0.0424868 -0.107265 -0.297408 0.947754" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.120721 0.0473878 0.001" pos="0.039041 -0.927735 0.686216" quat="0.784857 0.294666 -0.144673 -0.525586" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.119337 0.0395784 0.001" pos="-0.192942 -0.288111 0.642021" quat="0.301245 0.589255 -0.0259399 0.749238" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.119856 0.0474387 0.001" pos="0.189192 -0.312639 0.538193" quat="0.903893 -0.158569 0.0538116 0.393621" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0716836 0.0224232 0.001" pos="-0.0243602 -0.896717 0.744377" quat="0.615473 0.0862798 -0.20011 -0.757433" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.122721 0.0445777 0.001" pos="-0.203352 -0.871887 0.62387" quat="0.186463 0.210252 -0.0384728 -0.958929" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.110932 0.0391637 0.001" pos="-0.199711 -0.343905 0.596377" quat="0.723215 -0.269565 -0.151839 0.617447" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.06163 0.0252333 0.001" pos="-0.063252 -0.295451 0.662541" quat="0.367373 -0.151696 0.0549563 0.915972" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0942634 0.040494 0.001" pos="0.0944362 -0.776396 0.72265" quat="0.955148 -0.253772 -0.0604231 0.140149" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.044887 0.0183648 0.001" pos="-0.130342 -0.443873 0.583743" quat="0.843228 -0.166949 -0.0585637 0.507607" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0554351 0.0217184 0.001" pos="0.170868 -0.56523 0.704585" quat="0.647098 -0.569151 -0.10743 -0.495772" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0690892 0.0228133 0.001" pos="0.204755 -0.867252 0.542996" quat="0.865336 -0.0654371 0.414523 -0.274013" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.100082 0.0362584 0.001" pos="0.179522 -0.362868 0.655271" quat="0.998814 0.0134289 -0.0459622 -0.00885571" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0542366 0.0215816 0.001" pos="0.124356 -0.398622 0.641914" quat="0.16415 0.495327 -0.0354041 0.852322" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0956185 0.030922 0.001" pos="-0.00257046 -0.520006 0.622784" quat="0.169375 -0.0713703 -0.239993 0.953216" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.102814 0.0375226 0.001" pos="-0.325302 -0.428797 0.565848" quat="0.166448 -0.193022 -0.0231369 0.966696" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.119658 0.0367263 0.001" pos="-0.0350969 -0.285045 0.711504" quat="0.300919 0.138669 -0.260353 0.906882" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0489827 0.0158473 0.001" pos="0.0856246 -0.384257 0.700652" quat="0.763946 -0.278079 -0.425141 -0.397888" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.119712 0.0491107 0.001" pos="-0.0122653 -0.337138 0.76212" quat="0.203907 0.392463 -0.319437 0.838066" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0560956 0.0202356 0.001" pos="0.190593 -0.471029 0.59234" quat="0.919264 -0.00493834 -0.200556 -0.338683" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0489759 0.0160271 0.001" pos="0.176669 -0.838743 0.542931" quat="0.83779 0.158539 0.333486 -0.402194" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0995059 0.0323698 0.001" pos="-0.0410684 -0.500342 0.64442" quat="-0.145502 -0.204053 0.564781 -0.786266" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0995622 0.0369718 0.001" pos="0.011557 -0.241372 0.645347" quat="0.747854 -0.196049 0.0776636 0.629482" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0526897 0.0158701 0.001" pos="0.0161561 -0.507563 0.667573" quat="0.373704 -0.521713 0.0232468 -0.766564" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0963352 0.02924 0.001" pos="0.198319 -0.899213 0.528961" quat="0.664334 0.426451 0.0979177 -0.60598" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0767921 0.0285779 0.001" pos="-0.033636 -0.48772 0.631815" quat="0.183214 -0.242999 -0.258688 -0.916768" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0632296 0.0251059 0.001" pos="0.0794324 -0.431528 0.638709" quat="0.0443861 -0.620369 0.182382 -0.761517" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0712762 0.0295642 0.001" pos="-0.238638 -0.450254 0.611327" quat="0.520989 0.181526 0.030256 0.833489" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0491404 0.015 0.001" pos="0.175205 -0.383226 0.533375" quat="0.840784 -0.23994 0.168899 0.454954" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0634395 0.0216011 0.001" pos="-0.264431 -0.723403 0.734587" quat="0.682953 -0.116186 -0.217037 -0.687729" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.104824 0.0333764 0.001" pos="-0.141834 -0.356552 0.610701" quat="0.77392 -0.128861 0.0161225 0.619824" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0646536 0.0223082 0.001" pos="0.000164938 -0.892944 0.737546" quat="0.723094 0.0563847 -0.0626849 -0.685585" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.115033 0.0365937 0.001" pos="0.181719 -0.376004 0.608791" quat="0.955809 0.287923 0.0414024 0.0426055" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.114267 0.0400148 0.001" pos="-0.304298 -0.558155 0.616541" quat="0.267606 -0.195011 0.0968988 -0.938599" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0448329 0.0200519 0.001" pos="-0.239137 -0.638501 0.654223" quat="0.225196 -0.0473896 -0.19504 0.953415" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.109052 0.0432632 0.001" pos="0.246622 -0.515557 0.611034" quat="0.987292 0.0474491 0.0981399 0.115636" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0605932 0.0187785 0.001" pos="-0.000307624 -0.35204 0.667749" quat="0.25025 0.23845 -0.215109 0.91337" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0638321 0.0243997 0.001" pos="0.184612 -0.47652 0.596601" quat="0.85001 0.034116 0.335152 0.40496" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0713674 0.0307973 0.001" pos="0.0621048 -0.348622 0.72502" quat="0.951805 -0.0636333 -0.299525 0.0174098" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0942219 0.0331956 0.001" pos="-0.222811 -0.750391 0.695763" quat="0.61226 -0.27117 0.0340192 -0.741921" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0692883 0.0243545 0.001" pos="0.127484 -0.549682 0.625054" quat="0.926665 0.0607689 -0.0462308 -0.36805" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0741856 0.0290199 0.001" pos="-0.249627 -0.585055 0.640261" quat="0.249801 -0.0521987 0.289393 -0.922565" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0557912 0.0222367 0.001" pos="0.227499 -0.813003 0.564579" quat="0.938303 -0.264851 0.21803 0.0436318" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0730553 0.0270284 0.001" pos="0.23033 -0.459519 0.584284" quat="0.922588 0.297674 -0.103463 -0.222524" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.105894 0.0332462 0.001" pos="0.0422853 -0.374622 0.69237" quat="0.699382 0.39855 0.0930599 0.585971" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.116729 0.0446099 0.001" pos="-0.210672 -0.225454 0.473436" quat="0.405107 -0.593075 -0.342051 0.60593" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0514427 0.020538 0.001" pos="0.0220262 -0.302083 0.65377" quat="0.823568 0.213631 0.272723 0.449132" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.113065 0.0345344 0.001" pos="0.205754 -0.547373 0.721148" quat="0.94617 -0.182964 -0.260567 -0.0582257" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0648276 0.0238103 0.001" pos="-0.0368365 -0.884044 0.745639" quat="0.541609 0.109671 -0.327798 -0.766277" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0807364 0.0270987 0.001" pos="0.120767 -0.846331 0.514302" quat="0.669441 0.207557 0.154624 -0.696319" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0605575 0.0211654 0.001" pos="-0.0905442 -0.908246 0.69901" quat="0.696073 0.313692 -0.23828 -0.600252" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0907658 0.0377691 0.001" pos="-0.18538 -0.773008 0.71086" quat="0.264356 0.117857 0.10931 0.950935" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0556152 0.0192246 0.001" pos="-0.156821 -0.279117 0.48868" quat="0.80763 0.149793 0.385781 0.420081" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0884738 0.0275534 0.001" pos="0.0752104 -0.359579 0.729825" quat="0.93898 0.124455 -0.315901 0.0550778" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0929536 0.0334146 0.001" pos="0.253432 -0.563755 0.672934" quat="0.963834 -0.149571 -0.0863694 -0.202962" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0808124 0.0250922 0.001" pos="0.0608251 -0.355551 0.500164" quat="0.426338 -0.341625 -0.110579 0.830241" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0754488 0.026821 0.001" pos="-0.111738 -0.767076 0.755582" quat="0.430257 0.473217 0.0029318 0.768723" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.104297 0.0349983 0.001" pos="-0.119957 -0.263043 0.578424" quat="0.822905 -0.200845 -0.389847 0.361259" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0644289 0.0249041 0.001" pos="0.0820277 -0.531534 0.709145" quat="0.0956157 0.40055 -0.191619 0.890898" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0862755 0.0371656 0.001" pos="0.235084 -0.379644 0.531176" quat="0.896816 -0.298336 0.192617 0.263846" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0874877 0.0384612 0.001" pos="0.146257 -0.3474 0.636534" quat="0.952017 0.257386 0.100504 0.131584" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0853297 0.0276196 0.001" pos="0.218354 -0.391673 0.513301" quat="0.876199 -0.351719 0.175842 0.278656" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.100226 0.0318315 0.001" pos="0.135763 -0.412821 0.593912" quat="0.899818 -0.137402 -0.0661403 0.408748" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.084093 0.0315233 0.001" pos="-0.296523 -0.485936 0.58234" quat="0.161378 -0.14397 -0.471989 0.854667" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0519 0.0169507 0.001" pos="0.0321097 -0.288032 0.661785" quat="0.298908 0.317715 0.690177 0.577379" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0513291 0.0174855 0.001" pos="0.150654 -0.41493 0.597145" quat="0.903115 -0.282697 -0.315834 -0.06867" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.110494 0.0391949 0.001" pos="0.210632 -0.400558 0.640632" quat="0.957972 0.165137 -0.226509 0.0609315" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.1035 0.0359942 0.001" pos="-0.0391432 -0.483158 0.667792" quat="0.0282651 0.249258 0.135351 0.958515" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0495838 0.0221669 0.001" pos="0.0541591 -0.370861 0.67004" quat="0.937025 0.236521 -0.202488 0.15824" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0965746 0.0314679 0.001" pos="-0.260927 -0.756429 0.726233" quat="0.66402 -0.0483322 -0.207927 -0.716595" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0789833 0.0305354 0.001" pos="-0.0637123 -0.487523 0.683672" quat="0.147692 -0.268837 0.378048 -0.873495" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.118327 0.0388881 0.001" pos="-0.0411844 -0.350615 0.707206" quat="0.0402534 0.37185 0.244287 0.894668" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0470367 0.0198669 0.001" pos="0.144775 -0.874903 0.611141" quat="0.43004 -0.312804 0.374838 -0.759418" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0644176 0.0288601 0.001" pos="0.0319382 -0.419184 0.621363" quat="-0.0327708 -0.275627 0.350513 -0.894481" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.115587 0.0408954 0.001" pos="0.141153 -0.413527 0.589643" quat="0.68071 -0.116853 0.140926 0.709308" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0514876 0.0155853 0.001" pos="-0.2173 -0.69803 0.608455" quat="0.395117 0.0977368 0.289135 -0.866448" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0936088 0.0312542 0.001" pos="-0.0714351 -0.394515 0.759102" quat="0.27322 -0.376079 -0.0980478 -0.879944" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.106697 0.0342924 0.001" pos="-0.333677 -0.52798 0.5827" quat="-0.000669192 -0.10313 -0.0616859 0.992753" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.120622 0.0461826 0.001" pos="-0.0885061 -0.910322 0.781111" quat="0.428921 -0.0502347 -0.268419 -0.861077" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.112964 0.0403561 0.001" pos="0.263719 -0.782301 0.53464" quat="0.849679 0.496352 0.16358 -0.0701537" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.045209 0.0176732 0.001" pos="0.0396479 -0.515296 0.693361" quat="0.171883 -0.369486 0.170121 -0.897215" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0501773 0.0185715 0.001" pos="-0.0357467 -0.375401 0.739352" quat="0.533089 -0.157145 -0.578306 -0.59723" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0643284 0.0232537 0.001" pos="0.213406 -0.531713 0.647178" quat="0.971143 0.238032 0.011149 0.00990664" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0899068 0.0312138 0.001" pos="0.125984 -0.469782 0.641015" quat="0.930555 -0.189072 -0.308969 -0.0534476" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.122044 0.0473703 0.001" pos="-0.102024 -0.954524 0.649113" quat="0.668406 0.0693229 0.0901929 -0.735046" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.10309 0.0428089 0.001" pos="-0.281519 -0.762108 0.643219" quat="0.361999 0.244727 -0.0687883 -0.896846" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0601104 0.0252555 0.001" pos="0.181983 -0.864498 0.544329" quat="0.799672 0.164041 0.328492 -0.475087" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.124771 0.0413155 0.001" pos="0.255373 -0.578956 0.707826" quat="0.862132 -0.427574 -0.0975997 -0.253741" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0684232 0.0207931 0.001" pos="-0.206737 -0.766685 0.68909" quat="0.693473 0.217546 -0.169632 -0.665577" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0663972 0.0235179 0.001" pos="0.244912 -0.793496 0.629226" quat="0.921191 -0.303334 -0.214187 0.116276" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0513676 0.0220763 0.001" pos="0.101609 -0.455468 0.569524" quat="0.911016 0.156239 0.0647592 0.376091" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0832476 0.0288261 0.001" pos="0.15084 -0.351409 0.608319" quat="0.920026 -0.354 0.0519902 0.159793" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.120647 0.05 0.001" pos="0.206588 -0.82402 0.7429" quat="0.768262 -0.0380287 -0.638996 0.00336308" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0657917 0.0210663 0.001" pos="-0.267368 -0.678783 0.636917" quat="0.0781104 0.158726 0.119947 -0.976892" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0851164 0.0345119 0.001" pos="-0.274517 -0.365559 0.462694" quat="-0.00724369 0.332449 -0.131192 -0.933924" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.063204 0.0239211 0.001" pos="-0.202472 -0.407713 0.604319" quat="0.527919 -0.0471889 0.203902 0.823103" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0400877 0.0165271 0.001" pos="-0.00983188 -0.317568 0.637591" quat="0.603971 -0.31307 -0.0344763 0.732132" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0793214 0.0332603 0.001" pos="0.204907 -0.475585 0.618437" quat="0.9295 -0.0218195 0.193807 0.313038" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0672291 0.0240359 0.001" pos="0.152425 -0.32222 0.650442" quat="0.988477 -0.0502506 0.0826666 0.116425" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.04819 0.0189174 0.001" pos="-0.192474 -0.735541 0.66644" quat="0.690855 0.223251 -0.174432 -0.66517" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0850567 0.0317424 0.001" pos="0.237227 -0.466988 0.576457" quat="0.901901 -0.363833 0.072628 -0.221188" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0509151 0.0206198 0.001" pos="0.0295721 -0.335469 0.710828" quat="0.162741 0.389946 -0.198767 0.884279" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0982173 0.0366225 0.001" pos="0.0490379 -0.517573 0.718985" quat="0.0142114 0.360577 0.193166 0.912397" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.0829638 0.0270948 0.001" pos="-0.24913 -0.520355 0.63432" quat="0.171941 -0.165292 -0.0196715 -0.970942" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.0992614 0.0331456 0.001" pos="-0.317403 -0.390437 0.529091" quat="0.19065 0.0619896 -0.269262 -0.94197" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.123219 0.0470093 0.001" pos="0.216261 -0.487401 0.637777" quat="0.976275 0.20714 0.0627683 -0.00630746" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.0530735 0.0200368 0.001" pos="-0.170165 -0.80879 0.717871" quat="0.233329 0.0191224 -0.0830483 0.968656" material="leaf"/>
    <geom name="leaf_145" type="ellipsoid" size="0.0701794 0.02405 0.001" pos="-0.0159929 -0.513193 0.677737" quat="0.422009 -0.292486 -0.174468 -0.840191" material="leaf"/>
    <geom name="leaf_146" type="ellipsoid" size="0.0954867 0.0324398 0.001" pos="0.245661 -0.577277 0.658124" quat="0.647001 -0.731329 0.0642742 -0.205954" material="leaf"/>
    <geom name="leaf_147" type="ellipsoid" size="0.105133 0.0428184 0.001" pos="-0.289194 -0.515719 0.652258" quat="0.0807987 0.0771139 0.449567 0.886236" material="leaf"/>
    <geom name="leaf_148" type="ellipsoid" size="0.0583383 0.019291 0.001" pos="0.0684225 -0.386781 0.745771" quat="0.678839 -0.327789 -0.380089 -0.535971" material="leaf"/>
    <geom name="leaf_149" type="ellipsoid" size="0.101282 0.0387817 0.001" pos="-0.336887 -0.625846 0.621639" quat="0.179707 -0.227959 0.241283 0.926025" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.119227 -0.329821 0.3" quat="0.952764 0 0 -0.303712" material="board"/>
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
    <body name="avocado" pos="-0.00922697 -0.369821 0.596965" quat="0.991261 -0.10141 0.0843655 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0180227 0.0180227 0.0262801" pos="0 0 -0.00502657" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0143065 0.0143065 0.0246964" pos="0 0 0.00661028" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0293067 0.00196423 -0.00122737 0.0526545" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00196423 -0.00122737 0.0526545 0.00785692 -0.00490948 0.0760023" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00785692 -0.00490948 0.0760023 0.0176781 -0.0110463 0.0993502" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0376342 -0.0776387 0.602245" xyaxes="-0.999706 -0.0242625 0 0.00119984 -0.0494379 0.998776" fovy="69.4"/>
  </worldbody>
</mujoco>
