<mujoco model="hard-v2-273">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.289647" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.289647 0.0645972 -0.600634 0.43086" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0645972 -0.600634 0.43086 0.155095 -0.57574 0.51718" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.155095 -0.57574 0.51718 0.229006 -0.586685 0.586204" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.155095 -0.57574 0.51718 0.205472 -0.576318 0.594198" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.155095 -0.57574 0.51718 0.223627 -0.540081 0.545468" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0645972 -0.600634 0.43086 0.122476 -0.690139 0.469908" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.122476 -0.690139 0.469908 0.146947 -0.75416 0.517873" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.122476 -0.690139 0.469908 0.187836 -0.752952 0.464702" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.122476 -0.690139 0.469908 0.185274 -0.722402 0.506907" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.289647 0.0487439 -0.441023 0.444078" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.0069282" fromto="0.0487439 -0.441023 0.444078 0.0906386 -0.435235 0.549062" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.0906386 -0.435235 0.549062 0.0792821 -0.433468 0.62584" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.0906386 -0.435235 0.549062 0.131853 -0.381598 0.595833" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.0487439 -0.441023 0.444078 0.0587454 -0.409329 0.574349" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.0587454 -0.409329 0.574349 0.0887916 -0.408987 0.651613" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.0587454 -0.409329 0.574349 0.0331981 -0.391729 0.66685" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.0487439 -0.441023 0.444078 0.11168 -0.356577 0.492805" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.11168 -0.356577 0.492805 0.130533 -0.311761 0.552712" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.11168 -0.356577 0.492805 0.127546 -0.281664 0.541497" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.11168 -0.356577 0.492805 0.15237 -0.314303 0.553158" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.289647 -0.0565766 -0.543507 0.454305" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="-0.0565766 -0.543507 0.454305 -0.0591743 -0.494065 0.58078" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.0591743 -0.494065 0.58078 -0.0964088 -0.418842 0.639027" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.0591743 -0.494065 0.58078 -0.051396 -0.422596 0.652485" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.0591743 -0.494065 0.58078 -0.05697 -0.477683 0.671502" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="-0.0565766 -0.543507 0.454305 -0.0537511 -0.490696 0.561935" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.0537511 -0.490696 0.561935 -0.0712259 -0.473009 0.646763" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.0537511 -0.490696 0.561935 -0.0654586 -0.488144 0.633308" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.0537511 -0.490696 0.561935 -0.0846773 -0.430437 0.604626" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.003" fromto="0.0448104 -0.399729 0.624804 0.0289544 -0.33445 0.608005" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0763036 0.0304049 0.001" pos="-0.137162 -0.540839 0.631308" quat="0.306355 -0.0326708 -0.110566 -0.94491" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0840088 0.0292775 0.001" pos="0.290843 -0.509736 0.578604" quat="0.890098 -0.141435 -0.0256054 0.432512" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.110412 0.0393095 0.001" pos="0.312128 -0.539912 0.456657" quat="0.894418 -0.23061 0.370828 0.0965556" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0664025 0.021024 0.001" pos="-0.121002 -0.53283 0.668318" quat="0.427506 -0.0909679 -0.157907 -0.885454" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.116974 0.0487074 0.001" pos="0.225981 -0.782759 0.341928" quat="0.798001 0.0878211 0.560529 -0.203199" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.124492 0.0464514 0.001" pos="-0.207532 -0.463185 0.63781" quat="0.0463264 0.0034625 -0.204612 0.97774" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0618901 0.0277995 0.001" pos="0.294742 -0.590482 0.546535" quat="0.922724 -0.276329 0.263634 0.0521468" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.107162 0.0470324 0.001" pos="0.137093 -0.383875 0.730629" quat="0.941989 -0.194654 -0.272532 -0.0221918" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0576706 0.02442 0.001" pos="0.18058 -0.523139 0.634743" quat="0.462366 0.362074 -0.0231514 0.809064" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0494248 0.0157834 0.001" pos="0.100548 -0.303317 0.579852" quat="0.284193 0.335923 -0.19205 0.877216" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0988608 0.0431532 0.001" pos="-0.0310934 -0.382624 0.724972" quat="0.706807 -0.535952 -0.447365 -0.114204" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0841566 0.0294474 0.001" pos="0.222168 -0.296419 0.528853" quat="0.966305 0.217476 0.0862758 0.107309" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.104576 0.0430894 0.001" pos="0.189572 -0.517114 0.66085" quat="0.655568 0.120112 -0.536712 0.51744" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0866925 0.0290794 0.001" pos="-0.0424332 -0.34481 0.621325" quat="0.253617 -0.118002 -0.259737 0.924278" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0909692 0.0297155 0.001" pos="-0.0613754 -0.384862 0.656665" quat="0.685198 0.223091 0.0639396 0.690395" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0954732 0.029462 0.001" pos="0.189657 -0.258155 0.481363" quat="0.894675 -0.100358 0.163236 0.403532" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0577545 0.0199257 0.001" pos="0.251171 -0.620078 0.525083" quat="0.92595 -0.081629 0.262899 -0.258528" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0709782 0.0312988 0.001" pos="0.116702 -0.80356 0.460046" quat="0.267344 0.552389 -0.457129 -0.64376" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.10909 0.0369794 0.001" pos="-0.190408 -0.438477 0.645625" quat="0.139933 0.0138271 0.12974 0.981527" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0755162 0.0312003 0.001" pos="0.0851745 -0.305653 0.604989" quat="0.484543 -0.11955 -0.319342 0.805572" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.048467 0.0201133 0.001" pos="0.118581 -0.456544 0.620361" quat="0.91027 0.0610816 -0.0327394 -0.408172" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0585717 0.0247008 0.001" pos="0.110978 -0.808649 0.489567" quat="0.466706 0.235758 -0.0908783 -0.847552" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.105053 0.0418396 0.001" pos="-0.175156 -0.529042 0.668478" quat="0.256121 0.0393793 -0.481818 -0.83708" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.100965 0.0385553 0.001" pos="0.0010267 -0.348008 0.681351" quat="0.355372 0.233373 -0.210871 0.880217" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0995327 0.041647 0.001" pos="0.0776453 -0.324283 0.626339" quat="0.273685 0.417264 -0.415808 0.760323" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0853312 0.0350626 0.001" pos="0.20271 -0.702104 0.601638" quat="0.72415 0.277305 -0.535524 0.334548" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0800321 0.0284338 0.001" pos="-0.0154539 -0.468658 0.692019" quat="0.490216 -0.0215849 -0.257454 -0.83243" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0572481 0.0188972 0.001" pos="0.00580168 -0.505784 0.693634" quat="0.965897 0.0382191 -0.166284 -0.194762" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0652182 0.0224083 0.001" pos="-0.120894 -0.395718 0.637024" quat="0.272886 -0.0570659 -0.211074 0.93687" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.11939 0.0462898 0.001" pos="0.237129 -0.48564 0.667593" quat="0.699556 0.246686 -0.486867 0.461224" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0703096 0.0297477 0.001" pos="0.028115 -0.308993 0.659359" quat="0.654159 0.156046 0.141157 0.726498" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0686354 0.0262975 0.001" pos="-0.0510087 -0.395293 0.705202" quat="0.873376 -0.0929069 -0.464861 0.111746" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0956724 0.0371749 0.001" pos="0.240327 -0.440516 0.50051" quat="0.759522 -0.0121125 0.257039 0.59742" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.11119 0.033357 0.001" pos="0.238909 -0.707009 0.622919" quat="0.706607 -0.199859 -0.0139282 -0.678653" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0871906 0.0356597 0.001" pos="-0.0437609 -0.329792 0.649034" quat="0.323839 -0.0797041 -0.0983206 0.937608" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.102841 0.0420164 0.001" pos="0.215615 -0.786106 0.355087" quat="0.720255 0.314801 0.470503 -0.400949" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.10009 0.0383626 0.001" pos="-0.0133814 -0.402833 0.691403" quat="0.0313476 0.330483 -0.00671239 0.943267" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.118699 0.05 0.001" pos="0.200302 -0.699243 0.646525" quat="0.520014 -0.458533 0.226831 -0.684018" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0501971 0.018844 0.001" pos="0.228282 -0.677892 0.509283" quat="0.893782 0.297575 0.0520366 0.331503" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0606733 0.023911 0.001" pos="0.138569 -0.553717 0.614608" quat="0.17104 0.44304 -0.00701023 0.880006" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0467724 0.0166612 0.001" pos="0.263118 -0.530481 0.498948" quat="0.903919 -0.0507592 0.410451 0.109012" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0965807 0.0395006 0.001" pos="0.0520911 -0.324975 0.62542" quat="-0.205859 -0.344986 0.528887 -0.747587" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.116833 0.05 0.001" pos="0.168289 -0.344816 0.652718" quat="0.89571 0.159245 -0.117887 0.398053" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.075673 0.0276991 0.001" pos="-0.186346 -0.412883 0.629163" quat="0.0390935 -0.0502667 0.117008 0.991087" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0567733 0.0201276 0.001" pos="0.101361 -0.227183 0.504138" quat="0.345182 -0.448681 -0.27964 0.775459" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0451965 0.0173567 0.001" pos="0.05655 -0.486308 0.603326" quat="0.509277 0.09792 -0.343957 -0.782778" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.105634 0.0412785 0.001" pos="0.263027 -0.486177 0.540268" quat="0.886585 -0.151287 -0.0364528 0.435604" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0843102 0.0300301 0.001" pos="0.30076 -0.599175 0.565986" quat="0.882306 -0.33148 0.00841863 -0.334046" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0602798 0.0262997 0.001" pos="-0.0364767 -0.407545 0.659953" quat="0.85226 0.066727 -0.06247 0.515071" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.121077 0.05 0.001" pos="0.313157 -0.610532 0.619885" quat="0.906992 -0.0795744 -0.274326 -0.30948" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.109346 0.0480091 0.001" pos="0.234037 -0.430178 0.569187" quat="0.905274 -0.414712 0.0521125 -0.0760113" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0886651 0.0371405 0.001" pos="0.205949 -0.468351 0.606202" quat="0.68241 0.137832 -0.344355 0.629872" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0629482 0.0196492 0.001" pos="0.166137 -0.699652 0.557449" quat="0.754154 0.385299 -0.405332 0.344243" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0513943 0.0184333 0.001" pos="0.122782 -0.32956 0.56025" quat="0.655413 -0.215284 0.0966164 0.717462" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0853982 0.0288268 0.001" pos="0.230061 -0.681235 0.611043" quat="0.694023 0.230652 -0.401349 -0.551407" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0610191 0.0202793 0.001" pos="0.0799203 -0.345781 0.588067" quat="0.317463 -0.346691 -0.429841 -0.770882" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0741591 0.026726 0.001" pos="-0.077483 -0.487332 0.696454" quat="0.351209 -0.503613 -0.230197 -0.755007" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.120272 0.0412427 0.001" pos="0.242856 -0.82204 0.450848" quat="0.904565 -0.190442 0.31817 -0.210385" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0775496 0.0327055 0.001" pos="0.207784 -0.284861 0.581781" quat="0.956157 -0.1602 -0.243636 -0.0272192" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0421252 0.0170994 0.001" pos="-0.0931136 -0.427008 0.690007" quat="0.153157 -0.336011 -0.32327 -0.871284" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0509892 0.0229195 0.001" pos="-0.0753865 -0.421209 0.534332" quat="0.624926 -0.144857 0.34219 0.686579" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0414062 0.015 0.001" pos="0.171108 -0.788961 0.482112" quat="0.828765 0.191464 0.254055 -0.460376" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0424038 0.0183497 0.001" pos="0.182819 -0.271445 0.541382" quat="0.971171 0.208555 0.009221 0.115096" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0898454 0.0303593 0.001" pos="0.153637 -0.298005 0.536417" quat="0.773443 0.0753158 0.412625 0.475241" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0938493 0.0354319 0.001" pos="0.187401 -0.414561 0.613762" quat="0.996846 -0.0364117 0.0667365 -0.0227674" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.1179 0.05 0.001" pos="0.259093 -0.785793 0.416573" quat="0.719334 -0.511364 0.470173 0.00182727" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0552662 0.0192778 0.001" pos="-0.000687774 -0.470805 0.637773" quat="0.969953 -0.0556066 -0.22814 0.0636513" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.106144 0.0341082 0.001" pos="0.0631323 -0.391143 0.652371" quat="0.987261 0.0243394 -0.0197692 0.155989" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0770672 0.0264073 0.001" pos="0.27218 -0.526594 0.561495" quat="0.926021 -0.221377 0.0465015 0.302184" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0773093 0.0279398 0.001" pos="-0.134138 -0.429606 0.687465" quat="0.206532 0.198394 0.412185 0.86492" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0478541 0.0180242 0.001" pos="-0.107182 -0.418679 0.6748" quat="0.141635 0.203695 -0.25642 0.934182" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0886296 0.03438 0.001" pos="-0.0659748 -0.336722 0.599359" quat="0.58878 -0.29228 0.0233855 0.753236" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0984534 0.0346097 0.001" pos="0.0053282 -0.443163 0.720443" quat="0.21318 -0.294487 -0.153676 -0.918812" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0593722 0.0218518 0.001" pos="0.250024 -0.491379 0.495844" quat="0.820206 0.0687308 0.437135 0.362562" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0506887 0.0214359 0.001" pos="-0.11783 -0.476963 0.622806" quat="0.0625768 -0.34618 0.158916 -0.922491" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0634136 0.0191965 0.001" pos="-0.109495 -0.371162 0.641179" quat="0.35648 -0.0496032 0.0728031 0.930141" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0466395 0.015 0.001" pos="-0.0457333 -0.394971 0.622986" quat="0.892319 -0.136793 -0.0872542 0.421237" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0842036 0.0292037 0.001" pos="0.00847837 -0.460502 0.713075" quat="0.897112 0.0656209 -0.423651 -0.106787" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0436826 0.015 0.001" pos="-0.0178446 -0.380122 0.643175" quat="0.136357 0.00295913 0.265497 0.954416" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0461765 0.0166068 0.001" pos="0.157772 -0.794054 0.467937" quat="0.641206 0.0811764 -0.116404 -0.754132" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0866368 0.0313714 0.001" pos="0.134884 -0.838933 0.463517" quat="0.657551 0.096494 0.303397 -0.682837" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.113095 0.0468147 0.001" pos="-0.184982 -0.413326 0.555154" quat="0.227752 -0.16924 0.241264 0.928051" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0732162 0.0276961 0.001" pos="-0.0137916 -0.551249 0.67674" quat="0.76792 -0.398834 0.00517527 -0.501202" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.118842 0.0466076 0.001" pos="0.0264329 -0.308196 0.710549" quat="0.449027 0.270021 -0.0212003 0.851477" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0637082 0.0256913 0.001" pos="0.188586 -0.797159 0.469374" quat="0.854411 0.215209 0.229298 -0.41363" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.094677 0.040665 0.001" pos="-0.0315362 -0.330507 0.634841" quat="0.884463 -0.116056 -0.0375213 0.450387" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.109125 0.0351032 0.001" pos="0.104788 -0.316049 0.637962" quat="0.536785 0.550419 0.326291 0.549941" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0648804 0.0233206 0.001" pos="0.00427653 -0.460801 0.694661" quat="0.467409 0.317016 -0.684788 -0.460538" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.121382 0.0449872 0.001" pos="0.206472 -0.21793 0.458161" quat="0.85465 -0.269218 0.18116 0.405311" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0805661 0.0250667 0.001" pos="0.0970238 -0.326582 0.683968" quat="0.859011 -0.276721 -0.289134 0.319261" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0639015 0.0258929 0.001" pos="0.26126 -0.503486 0.486561" quat="0.664022 -0.545486 0.164362 0.484257" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0480027 0.0195645 0.001" pos="0.20632 -0.305316 0.525251" quat="0.976092 -0.049741 0.180096 0.111065" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.105766 0.0433515 0.001" pos="-0.0204318 -0.33475 0.579474" quat="0.835422 0.232507 0.225142 0.444208" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0412099 0.015 0.001" pos="0.121122 -0.282279 0.597335" quat="-0.123664 -0.653882 0.146768 -0.73185" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0839997 0.0271318 0.001" pos="0.149243 -0.804675 0.403694" quat="0.646929 0.096039 0.395675 -0.644748" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0530513 0.0204618 0.001" pos="-0.114071 -0.441113 0.639309" quat="0.351735 0.135494 0.209185 0.902311" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0877754 0.028768 0.001" pos="0.276812 -0.584497 0.617324" quat="0.880117 0.0847235 -0.426372 -0.190849" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0516211 0.0193243 0.001" pos="0.185008 -0.540432 0.602449" quat="0.641822 0.225107 -0.40073 0.613845" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0941139 0.038339 0.001" pos="-0.0101669 -0.412691 0.68461" quat="0.901208 0.0217021 -0.369633 0.225221" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0730426 0.0236583 0.001" pos="-0.008006 -0.438348 0.632225" quat="0.0492412 -0.0210148 -0.586049 -0.808505" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0464751 0.0177915 0.001" pos="0.188018 -0.297656 0.540778" quat="0.974509 0.163127 0.0918464 0.123641" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0823466 0.0290243 0.001" pos="-0.126644 -0.449525 0.690363" quat="0.11441 -0.520921 0.00242347 -0.8459" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0669244 0.0275673 0.001" pos="0.158202 -0.449979 0.642199" quat="0.87471 0.407675 -0.074094 -0.251383" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0430856 0.015 0.001" pos="-0.0990979 -0.389513 0.650493" quat="0.272564 0.122848 0.443684 0.844844" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0865423 0.0323569 0.001" pos="0.147685 -0.827192 0.478932" quat="0.658232 0.0245228 -0.118211 -0.743072" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0415996 0.015 0.001" pos="0.177991 -0.798874 0.433114" quat="0.505635 0.396682 -0.0480041 -0.764638" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0508135 0.0179757 0.001" pos="0.25133 -0.737391 0.457098" quat="0.971573 -0.196012 0.0335472 0.128454" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0734249 0.0238213 0.001" pos="0.059165 -0.266115 0.55543" quat="0.305326 0.1608 0.197397 0.917581" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0826499 0.0367122 0.001" pos="0.132313 -0.295387 0.549974" quat="0.708325 -0.0251322 0.309007 0.63416" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.103573 0.0397478 0.001" pos="-0.0172473 -0.59221 0.638521" quat="0.817801 -0.0975231 -0.147861 -0.547566" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0781274 0.0273718 0.001" pos="0.075331 -0.523132 0.650687" quat="0.565081 -0.399336 0.244075 -0.679442" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0743272 0.0238232 0.001" pos="0.214766 -0.264323 0.549944" quat="0.976461 0.186352 -0.028415 0.104829" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0614481 0.0191568 0.001" pos="0.00401069 -0.519385 0.675092" quat="0.938354 0.147487 -0.2114 -0.230324" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0754034 0.0295688 0.001" pos="-0.143743 -0.419184 0.642652" quat="0.245954 -0.196037 -0.533409 0.785207" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0649087 0.0259165 0.001" pos="0.0595006 -0.315588 0.575719" quat="0.151226 0.280199 -0.197031 0.927253" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.116239 0.0446884 0.001" pos="0.0750871 -0.392326 0.670077" quat="0.975542 -0.173775 -0.087001 0.102715" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0471856 0.016345 0.001" pos="-0.114835 -0.514244 0.662377" quat="0.353471 -0.152804 0.0288451 -0.92243" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.120417 0.0394458 0.001" pos="0.240882 -0.574106 0.656245" quat="0.679244 -0.474596 -0.412183 -0.378803" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.104906 0.0445735 0.001" pos="0.0947905 -0.192575 0.47158" quat="0.513871 0.323284 0.731612 0.310109" material="leaf"/>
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
    <body name="avocado" pos="0.029514 -0.341533 0.528926" quat="0.991792 -0.00207121 -0.127842 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0184475 0.0184475 0.0231873" pos="0 0 -0.00219298" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0164005 0.0164005 0.0224963" pos="0 0 0.00288392" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0233802 0.00216841 0.000750862 0.0411415" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00216841 0.000750862 0.0411415 0.00867363 0.00300345 0.0589028" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00867363 0.00300345 0.0589028 0.0195157 0.00675776 0.0766641" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.00165749 0.0297958 0.519261" xyaxes="-0.998044 -0.0625209 0 0.00299899 -0.047874 0.998849" fovy="69.4"/>
  </worldbody>
</mujoco>
