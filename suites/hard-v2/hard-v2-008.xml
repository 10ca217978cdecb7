<mujoco model="hard-v2-008">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.249445" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.249445 -0.0147992 -0.449446 0.434454" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0147992 -0.449446 0.434454 -0.0661971 -0.418712 0.542231" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0661971 -0.418712 0.542231 -0.0670577 -0.40724 0.619865" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0661971 -0.418712 0.542231 -0.0735692 -0.356055 0.591287" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.0661971 -0.418712 0.542231 -0.0545724 -0.39552 0.633886" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.0147992 -0.449446 0.434454 -0.0553522 -0.34455 0.525752" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0553522 -0.34455 0.525752 -0.112046 -0.293173 0.608285" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.0553522 -0.34455 0.525752 -0.0582267 -0.291688 0.616333" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.0553522 -0.34455 0.525752 -0.052998 -0.280539 0.556568" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.249445 -0.0297719 -0.578109 0.42859" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00848528" fromto="-0.0297719 -0.578109 0.42859 -0.0587906 -0.514823 0.531304" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.0587906 -0.514823 0.531304 -0.0516899 -0.48449 0.613212" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="-0.0587906 -0.514823 0.531304 -0.0996697 -0.501269 0.593402" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.0587906 -0.514823 0.531304 -0.10709 -0.500382 0.59378" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="-0.0297719 -0.578109 0.42859 -0.0429019 -0.538824 0.568769" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="-0.0429019 -0.538824 0.568769 -0.0867658 -0.531235 0.672083" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.006" fromto="-0.0429019 -0.538824 0.568769 -0.0697856 -0.470828 0.649709" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.249445 0.107908 -0.566465 0.513482" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00848528" fromto="0.107908 -0.566465 0.513482 0.236622 -0.609051 0.634956" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.006" fromto="0.236622 -0.609051 0.634956 0.265224 -0.640743 0.755367" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.006" fromto="0.236622 -0.609051 0.634956 0.320005 -0.654932 0.693437" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="0.107908 -0.566465 0.513482 0.228308 -0.495815 0.665722" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="0.228308 -0.495815 0.665722 0.277741 -0.38314 0.744263" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="0.228308 -0.495815 0.665722 0.258605 -0.491422 0.789008" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.003" fromto="-0.0697856 -0.470828 0.649709 0.0729091 -0.341891 0.640404" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.110859 0.0337047 0.001" pos="0.298206 -0.699978 0.80892" quat="0.642736 -0.0170568 -0.705902 -0.297156" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.115197 0.0378958 0.001" pos="0.0319933 -0.284144 0.577941" quat="0.934868 0.171605 0.0951136 0.295849" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0470688 0.0163127 0.001" pos="0.307386 -0.68361 0.747018" quat="0.382466 -0.502069 -0.123254 -0.765804" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.108622 0.0391874 0.001" pos="-0.130629 -0.214947 0.559343" quat="0.447919 -0.0460575 0.113267 0.885674" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.100753 0.0392154 0.001" pos="-0.0200069 -0.503504 0.655713" quat="0.861644 -0.0732692 -0.502008 -0.0137975" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0839172 0.0336401 0.001" pos="-0.0596168 -0.336083 0.667862" quat="0.786817 -0.191324 -0.517979 -0.275703" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0519534 0.0166602 0.001" pos="-0.0145478 -0.45192 0.581332" quat="0.908039 0.250013 -0.250988 -0.223527" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.123447 0.0479639 0.001" pos="0.381434 -0.429976 0.785104" quat="0.720089 -0.65515 -0.155949 0.167122" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.10562 0.0394712 0.001" pos="0.184497 -0.724954 0.786039" quat="0.36108 -0.187052 0.117241 -0.906028" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0767638 0.0275532 0.001" pos="-0.0279804 -0.482824 0.723282" quat="0.904758 0.0414856 -0.294347 0.305043" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0771988 0.0290841 0.001" pos="0.238424 -0.395086 0.814698" quat="0.238744 0.534294 -0.231003 0.777283" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0515368 0.0177037 0.001" pos="-0.0938363 -0.229181 0.609063" quat="0.783387 -0.152124 -0.122057 0.59014" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.124835 0.05 0.001" pos="0.192249 -0.376362 0.818182" quat="0.48616 0.208476 0.00636655 0.848614" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0598446 0.0242896 0.001" pos="-0.112667 -0.366963 0.654168" quat="0.181964 -0.453537 -0.181694 -0.853335" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.107167 0.0367492 0.001" pos="0.255715 -0.538665 0.821809" quat="0.554538 0.391881 0.0280279 0.733574" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0706699 0.02192 0.001" pos="-0.0229556 -0.585001 0.681723" quat="0.773936 -0.412072 -0.143793 -0.45885" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.108732 0.0489118 0.001" pos="0.401543 -0.701518 0.612872" quat="0.879626 0.236129 0.291648 -0.292307" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0695047 0.0278367 0.001" pos="0.204243 -0.436738 0.823584" quat="0.309419 0.287423 0.166501 0.891025" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0887783 0.0373779 0.001" pos="-0.0794216 -0.296047 0.63166" quat="0.617991 0.0418475 0.0272697 0.784597" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0480039 0.0173352 0.001" pos="-0.0432669 -0.350078 0.621082" quat="0.617157 0.55447 0.322794 0.455504" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0785663 0.0276729 0.001" pos="-0.132936 -0.254891 0.521807" quat="0.334813 -0.336766 -0.191763 0.858904" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.102553 0.0437731 0.001" pos="-0.0755792 -0.184667 0.576113" quat="0.650097 -0.0499427 0.154163 0.74237" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0612855 0.0199101 0.001" pos="0.00593393 -0.273906 0.59617" quat="0.939151 -0.0826108 -0.320335 0.0925023" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0498257 0.0210308 0.001" pos="-0.140253 -0.455236 0.57427" quat="0.418209 -0.0517918 0.20942 0.882362" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.112555 0.0486724 0.001" pos="0.0328727 -0.3607 0.640624" quat="0.947945 -0.0755092 -0.300651 0.072858" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0991148 0.0401215 0.001" pos="0.0516231 -0.246794 0.571611" quat="0.978694 -0.0415172 -0.0905248 0.179552" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.109731 0.0427778 0.001" pos="0.205378 -0.592116 0.839855" quat="0.509702 -0.163816 -0.131763 -0.83427" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0692796 0.0252124 0.001" pos="-0.0476251 -0.297284 0.650889" quat="0.780812 0.403494 -0.377728 0.291284" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.041822 0.015 0.001" pos="-0.0748503 -0.527825 0.636817" quat="0.509708 -0.211468 -0.268151 -0.789667" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.118879 0.0474981 0.001" pos="-0.0860181 -0.603867 0.676501" quat="0.733081 0.0812662 -0.489381 -0.465289" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0581806 0.0227164 0.001" pos="-0.152603 -0.483142 0.549811" quat="0.215499 -0.0958473 0.406402 0.882729" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.120088 0.0386995 0.001" pos="-0.0591418 -0.378255 0.720035" quat="0.679396 -0.187174 -0.40434 -0.583006" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0986993 0.035506 0.001" pos="0.283266 -0.74873 0.66058" quat="0.694461 -0.114063 0.163222 -0.691428" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0802787 0.027232 0.001" pos="-0.0436045 -0.475216 0.6659" quat="0.808058 0.375844 -0.322386 0.31914" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0765251 0.0271507 0.001" pos="-0.148642 -0.578486 0.616981" quat="0.516732 -0.0730165 -0.12776 -0.843406" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0892788 0.0360924 0.001" pos="0.279481 -0.310177 0.674274" quat="0.465516 -0.558773 -0.152597 0.669165" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0676468 0.0260978 0.001" pos="-0.0523215 -0.512623 0.645592" quat="0.833978 -0.195442 -0.487868 -0.168131" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0402472 0.015 0.001" pos="-0.0743365 -0.457496 0.641629" quat="0.658776 -0.0117841 -0.28654 -0.695535" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0871478 0.0336768 0.001" pos="-0.0679903 -0.484984 0.675237" quat="0.653346 -0.121103 -0.267421 -0.697824" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0955676 0.0356522 0.001" pos="0.333786 -0.557468 0.71041" quat="0.941286 -0.0409797 -0.144473 0.302373" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0513086 0.0203372 0.001" pos="-0.112231 -0.261928 0.555412" quat="0.182898 -0.152136 -0.723589 0.647937" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0819634 0.0321389 0.001" pos="0.174961 -0.61282 0.763652" quat="0.0355874 0.296367 0.169108 0.93931" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0486608 0.0192333 0.001" pos="-0.0677706 -0.462137 0.632182" quat="0.857963 -0.120164 -0.397381 0.302572" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.10225 0.033688 0.001" pos="0.313084 -0.536976 0.751415" quat="0.866529 0.0411944 -0.194283 0.457914" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.110223 0.0464046 0.001" pos="-0.112108 -0.381228 0.683731" quat="0.613375 -0.232716 -0.417122 -0.628987" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0420078 0.015 0.001" pos="0.236287 -0.604663 0.788079" quat="0.37204 0.332095 -0.0260422 0.866384" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.110418 0.0359609 0.001" pos="0.318133 -0.654403 0.81884" quat="0.227996 0.663744 -0.228577 0.674695" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0805344 0.0327883 0.001" pos="-0.000200545 -0.338826 0.671542" quat="0.859081 -0.253704 -0.283029 -0.342795" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0706271 0.0224066 0.001" pos="-0.0285501 -0.331376 0.629545" quat="0.850711 -0.0338729 -0.0870335 0.51727" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0574229 0.0252754 0.001" pos="0.235858 -0.425912 0.80317" quat="0.565863 0.189793 0.000916582 0.802357" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.112295 0.038347 0.001" pos="-0.066981 -0.284218 0.492982" quat="0.661764 -0.270034 0.153987 0.68223" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.111466 0.0395694 0.001" pos="-0.147972 -0.630643 0.629624" quat="0.397832 -0.12799 0.212578 -0.883266" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0416544 0.0180482 0.001" pos="0.249792 -0.546705 0.7712" quat="0.487835 0.509639 -0.635436 -0.313857" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0620514 0.0273223 0.001" pos="-0.0479111 -0.2182 0.59566" quat="0.740043 -0.138792 0.0578025 0.655539" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.101376 0.038842 0.001" pos="-0.146113 -0.250315 0.614303" quat="0.188205 0.255675 -0.0957695 0.943418" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0678061 0.0222555 0.001" pos="-0.0328308 -0.22076 0.587097" quat="0.799305 0.112595 0.227458 0.544699" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0768364 0.0290753 0.001" pos="0.301998 -0.738256 0.727597" quat="0.412724 -0.48127 0.352194 -0.688474" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0698965 0.0306404 0.001" pos="0.320088 -0.652152 0.778288" quat="0.572415 0.415731 -0.557944 0.433829" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0588366 0.0247988 0.001" pos="-0.127335 -0.225318 0.583508" quat="0.547704 -0.310621 -0.128216 0.766222" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0847914 0.0355673 0.001" pos="-0.125256 -0.44114 0.667835" quat="0.539802 -0.00523618 -0.0373838 0.840945" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.112056 0.0408189 0.001" pos="0.348662 -0.578032 0.790809" quat="0.927501 -0.0623877 -0.0256893 -0.367682" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0529151 0.0171837 0.001" pos="-0.0233102 -0.319072 0.571703" quat="0.923509 0.102609 0.146168 0.339465" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0565885 0.021784 0.001" pos="-0.127267 -0.284125 0.633685" quat="0.0696159 0.11379 -0.136334 0.981641" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.116119 0.0399439 0.001" pos="0.402526 -0.395657 0.782528" quat="0.932348 0.326459 -0.155379 0.00320726" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0785482 0.0290952 0.001" pos="-0.0203589 -0.218048 0.495079" quat="0.817633 -0.076984 0.360295 0.442421" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0863521 0.0347914 0.001" pos="-0.0512009 -0.440048 0.66948" quat="0.498495 0.594583 0.324272 0.54113" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0908482 0.0339621 0.001" pos="-0.0971041 -0.303884 0.615306" quat="0.553979 0.0858161 0.070378 0.8251" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0474283 0.018555 0.001" pos="0.00622871 -0.404663 0.6447" quat="0.992515 0.0433765 -0.0903151 -0.069828" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.115477 0.0386794 0.001" pos="0.243169 -0.402236 0.855075" quat="0.200853 0.607519 -0.207837 0.739853" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.076737 0.0268793 0.001" pos="-0.081969 -0.557065 0.652966" quat="0.43545 -0.391355 0.0238824 -0.810342" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.119148 0.0485769 0.001" pos="0.156095 -0.701791 0.803943" quat="0.263286 -0.154693 -0.133726 -0.942798" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0979282 0.0316557 0.001" pos="0.197127 -0.316567 0.786951" quat="0.297388 0.233744 0.088696 0.921443" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.113792 0.0451284 0.001" pos="0.226309 -0.538825 0.817826" quat="0.540722 0.259779 -0.156685 0.784592" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.10035 0.0367466 0.001" pos="0.00367579 -0.394837 0.6182" quat="0.866064 -0.194961 -0.0508114 0.457538" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.108482 0.0464644 0.001" pos="-0.174413 -0.43311 0.605733" quat="0.189915 -0.148401 -0.105645 0.964753" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.121497 0.0417255 0.001" pos="-0.0298593 -0.186179 0.460691" quat="0.743044 -0.180678 0.339471 0.547723" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0815866 0.0279869 0.001" pos="-0.179578 -0.520357 0.548996" quat="0.0262181 0.159032 -0.342929 -0.92543" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.04162 0.0174309 0.001" pos="-0.0756922 -0.438137 0.595955" quat="0.522562 0.161921 0.286964 0.78636" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0927546 0.0311863 0.001" pos="-0.205482 -0.323898 0.576346" quat="0.116672 0.0325382 0.367109 -0.922258" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.123026 0.0422583 0.001" pos="0.275387 -0.356994 0.815438" quat="0.746354 -0.0612404 -0.180601 0.637643" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0974753 0.0386917 0.001" pos="-0.146106 -0.243728 0.607818" quat="0.24496 0.161524 -0.341211 0.893017" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0894074 0.0280864 0.001" pos="-0.0394094 -0.254935 0.663561" quat="0.84282 -0.306088 -0.429172 0.108519" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.124603 0.05 0.001" pos="-0.191624 -0.594127 0.562295" quat="0.320983 0.0847425 -0.183253 -0.925315" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0895867 0.035975 0.001" pos="-0.156852 -0.429386 0.614603" quat="0.200159 -0.184898 -0.177986 0.945553" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0911339 0.0387946 0.001" pos="0.222171 -0.393059 0.718575" quat="0.628129 0.216334 0.0530424 0.745547" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0688795 0.0297701 0.001" pos="-0.123756 -0.418174 0.593616" quat="0.632353 -0.0280227 -0.0327267 0.773481" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0557623 0.0219419 0.001" pos="0.0153889 -0.394927 0.641045" quat="0.988346 0.138241 -0.0616726 0.0160945" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0959066 0.031401 0.001" pos="-0.185584 -0.571303 0.589632" quat="0.335493 0.0108975 0.0200722 -0.941766" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.107515 0.0439014 0.001" pos="0.189298 -0.389397 0.742569" quat="0.530388 0.152788 -0.0748011 0.830511" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0510579 0.0187241 0.001" pos="-0.0683682 -0.450018 0.668575" quat="0.446923 -0.442535 0.164824 -0.759773" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.12206 0.0488546 0.001" pos="0.188901 -0.324243 0.830427" quat="0.120895 0.401613 0.274509 0.865295" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.118377 0.0364854 0.001" pos="0.151636 -0.692807 0.79171" quat="0.281507 -0.0853606 -0.40627 -0.865108" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0987392 0.0424811 0.001" pos="-0.0763303 -0.226927 0.465916" quat="0.590814 -0.229257 0.306008 0.71045" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0489087 0.0200105 0.001" pos="-0.0339557 -0.587818 0.628267" quat="0.803086 -0.116918 -0.242309 -0.531667" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.122986 0.05 0.001" pos="-0.0183871 -0.464863 0.698796" quat="0.883024 -0.12166 -0.444635 0.0881327" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0524307 0.0189701 0.001" pos="-0.0317085 -0.455047 0.645922" quat="0.82736 -0.0412922 -0.24174 -0.505303" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0861023 0.0360663 0.001" pos="-0.163596 -0.578879 0.603967" quat="0.420211 0.0852892 -0.297476 -0.853028" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0915194 0.0323696 0.001" pos="-0.069915 -0.306804 0.705164" quat="0.789922 -0.271631 -0.489906 -0.249463" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.106937 0.033687 0.001" pos="0.366035 -0.747527 0.628882" quat="0.824199 0.0989351 0.261774 -0.492323" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.117479 0.05 0.001" pos="0.364096 -0.447793 0.712999" quat="0.983089 -0.0443275 -0.00713697 0.17754" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0631106 0.0281568 0.001" pos="0.32888 -0.518877 0.778795" quat="0.975567 0.131263 -0.0359403 -0.172472" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0519496 0.0179997 0.001" pos="-0.0464588 -0.410552 0.632246" quat="0.8174 0.0778962 0.210125 0.530694" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0582901 0.0238534 0.001" pos="-0.0310009 -0.244361 0.566952" quat="0.817637 0.100722 0.204865 0.52854" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.11452 0.05 0.001" pos="-0.178311 -0.381947 0.668943" quat="0.307726 -0.36127 0.164459 -0.864721" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0516713 0.0210765 0.001" pos="0.242321 -0.551502 0.812254" quat="0.599254 -0.142621 -0.116139 -0.779144" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0651144 0.02017 0.001" pos="-0.165458 -0.540431 0.660197" quat="0.0658039 0.0674181 0.114028 -0.989001" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0910268 0.0351075 0.001" pos="-0.0879533 -0.327634 0.705618" quat="0.48702 -0.613536 -0.201813 -0.587926" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0675423 0.021313 0.001" pos="0.0252176 -0.454836 0.617589" quat="0.976759 -0.108665 -0.0470218 0.178667" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.103793 0.0427857 0.001" pos="-0.121101 -0.611285 0.606413" quat="0.550285 0.16742 -0.511651 -0.638256" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0871169 0.0383805 0.001" pos="0.242669 -0.3943 0.816236" quat="0.648611 0.0357146 -0.164678 0.742233" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0877931 0.0323 0.001" pos="-0.00269567 -0.348894 0.665395" quat="0.870389 -0.295233 -0.383594 -0.0900943" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.124151 0.05 0.001" pos="0.00289166 -0.251911 0.539609" quat="0.87794 0.062943 0.240829 0.408975" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.122033 0.0397906 0.001" pos="0.00613469 -0.503723 0.692066" quat="0.812077 0.24907 -0.375221 -0.371084" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.122496 0.05 0.001" pos="-0.183119 -0.193592 0.546212" quat="0.347953 -0.34401 -0.199543 0.848981" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0575337 0.022111 0.001" pos="0.00621494 -0.329099 0.604903" quat="0.956736 0.137344 -0.253241 -0.0407648" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.100582 0.036522 0.001" pos="-0.0539202 -0.428416 0.712582" quat="0.764465 0.236371 -0.0499472 0.597685" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.074614 0.0308909 0.001" pos="-0.110662 -0.258878 0.499035" quat="0.424059 -0.074722 0.393351 0.812321" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.104478 0.0315086 0.001" pos="0.0233076 -0.56056 0.661378" quat="0.847505 0.314207 -0.363913 -0.224891" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.123196 0.0375123 0.001" pos="-0.00351087 -0.169553 0.584161" quat="0.832981 -0.062301 0.0906312 0.542261" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.100972 0.034642 0.001" pos="-0.118972 -0.36078 0.679367" quat="0.452731 -0.176432 -0.447489 -0.750773" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0860544 0.0351189 0.001" pos="-0.090766 -0.308829 0.602655" quat="0.584995 -0.0378545 -0.0943044 0.804646" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0761777 0.0287819 0.001" pos="-0.0813699 -0.372386 0.68065" quat="0.539296 -0.4079 -0.498121 -0.54282" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.049894 0.0207456 0.001" pos="0.329964 -0.643026 0.75567" quat="0.777871 -0.628126 0.00715079 -0.0179873" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0887856 0.0393221 0.001" pos="0.289592 -0.712182 0.769334" quat="0.603718 -0.145935 -0.496596 -0.606317" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.120901 0.0370295 0.001" pos="0.40261 -0.407711 0.770755" quat="0.975746 0.169018 -0.137787 -0.0191749" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.089622 0.0306732 0.001" pos="-0.157325 -0.293036 0.649852" quat="-0.0511175 -0.154231 0.347817 -0.923376" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0423195 0.015 0.001" pos="0.30041 -0.646836 0.681587" quat="0.838971 -0.497067 0.144088 -0.168197" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0654635 0.028302 0.001" pos="0.308175 -0.396397 0.81756" quat="0.823037 0.108309 -0.556921 -0.0268045" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0937013 0.0363779 0.001" pos="0.357005 -0.58691 0.777599" quat="0.842426 0.460965 0.0303581 0.277322" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.116314 0.0363366 0.001" pos="0.312918 -0.334263 0.634162" quat="0.814786 0.18388 0.458653 0.303231" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0554477 0.0227259 0.001" pos="-0.00429594 -0.268815 0.604479" quat="0.914644 0.0981433 -0.36389 0.146212" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0522979 0.0180112 0.001" pos="0.00656626 -0.517742 0.585916" quat="0.981382 -0.00779601 -0.149099 -0.120824" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0490931 0.0167537 0.001" pos="-0.0623612 -0.439281 0.591292" quat="0.689569 -0.0168878 0.286006 0.665139" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.067877 0.0236722 0.001" pos="0.0129963 -0.322622 0.630359" quat="0.950366 0.145993 -0.269243 -0.0547561" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0607221 0.0251409 0.001" pos="-0.132194 -0.502555 0.663268" quat="0.139443 -0.187687 -0.0530615 -0.970831" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0539842 0.0219526 0.001" pos="-0.0348187 -0.533632 0.717411" quat="0.93295 -0.0782204 -0.348137 -0.0478087" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.107638 0.0360163 0.001" pos="0.354378 -0.43792 0.801617" quat="0.841698 0.400821 -0.35708 0.058144" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0945985 0.0408272 0.001" pos="0.0387596 -0.397865 0.630217" quat="0.989221 0.0579978 -0.119615 0.0614026" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0622964 0.0210091 0.001" pos="-0.00583751 -0.348842 0.615669" quat="0.948768 -0.167873 -0.251235 0.092407" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.107232 0.0472088 0.001" pos="-0.0565245 -0.369948 0.710212" quat="0.509596 -0.497267 -0.0720054 -0.698464" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.104945 0.0433501 0.001" pos="0.00562193 -0.493852 0.644162" quat="0.667731 -0.569936 0.101809 -0.467913" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.0679866 0.0224438 0.001" pos="-0.107277 -0.512718 0.707922" quat="0.341349 -0.386022 -0.148736 -0.844006" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.104638 0.0315285 0.001" pos="0.00766143 -0.211844 0.483516" quat="0.759897 -0.420923 0.11596 0.481596" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.0777097 0.0323935 0.001" pos="-0.124229 -0.205453 0.580864" quat="0.647958 -0.120178 0.0897304 0.746763" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.0762714 0.0266091 0.001" pos="-0.151265 -0.358834 0.63517" quat="0.0344011 0.265613 -0.0970826 0.958562" material="leaf"/>
    <geom name="leaf_145" type="ellipsoid" size="0.0657181 0.027634 0.001" pos="-0.180269 -0.266338 0.574507" quat="0.173891 -0.217169 0.00368557 0.960513" material="leaf"/>
    <geom name="leaf_146" type="ellipsoid" size="0.103131 0.0426714 0.001" pos="0.0467017 -0.448308 0.617853" quat="0.975162 0.0387411 -0.129727 -0.175296" material="leaf"/>
    <geom name="leaf_147" type="ellipsoid" size="0.0977212 0.0325172 0.001" pos="0.167205 -0.431457 0.795025" quat="0.235534 0.29284 0.204418 0.903871" material="leaf"/>
    <geom name="leaf_148" type="ellipsoid" size="0.0502141 0.0161014 0.001" pos="-0.0292009 -0.501653 0.674753" quat="0.833668 0.366342 -0.17736 0.373275" material="leaf"/>
    <geom name="leaf_149" type="ellipsoid" size="0.0400366 0.015 0.001" pos="-0.0986364 -0.42874 0.631298" quat="0.237535 -0.278978 0.043213 -0.929452" material="leaf"/>
    <geom name="leaf_150" type="ellipsoid" size="0.0545226 0.0193636 0.001" pos="-0.123611 -0.373966 0.627183" quat="-0.0229966 -0.358151 0.150602 -0.92115" material="leaf"/>
    <geom name="leaf_151" type="ellipsoid" size="0.0514977 0.017422 0.001" pos="0.30857 -0.395127 0.80195" quat="0.854587 0.0385796 -0.511277 -0.0823867" material="leaf"/>
    <geom name="leaf_152" type="ellipsoid" size="0.0915508 0.0297899 0.001" pos="-0.142893 -0.594932 0.608873" quat="0.507609 -0.154167 -0.0109292 -0.847612" material="leaf"/>
    <geom name="leaf_153" type="ellipsoid" size="0.0535508 0.0222017 0.001" pos="-0.1465 -0.280614 0.549948" quat="0.285571 -0.164751 0.251306 0.910028" material="leaf"/>
    <geom name="leaf_154" type="ellipsoid" size="0.0537996 0.0177885 0.001" pos="0.2824 -0.397735 0.806456" quat="0.747886 -0.0335168 -0.656816 -0.0901975" material="leaf"/>
    <geom name="leaf_155" type="ellipsoid" size="0.117195 0.0498775 0.001" pos="0.434899 -0.59705 0.663032" quat="0.904532 0.341153 0.191221 0.169912" material="leaf"/>
    <geom name="leaf_156" type="ellipsoid" size="0.0964413 0.0320251 0.001" pos="0.359538 -0.742067 0.636392" quat="0.606239 0.557052 -0.0928676 -0.559949" material="leaf"/>
    <geom name="leaf_157" type="ellipsoid" size="0.0591959 0.0243062 0.001" pos="0.372196 -0.606003 0.706189" quat="0.897445 -0.258409 -0.197548 0.29798" material="leaf"/>
    <geom name="leaf_158" type="ellipsoid" size="0.0687359 0.0262052 0.001" pos="-0.0841074 -0.547155 0.657295" quat="0.663038 -0.42619 -0.238502 -0.567327" material="leaf"/>
    <geom name="leaf_159" type="ellipsoid" size="0.108706 0.0464239 0.001" pos="-0.147523 -0.245165 0.628099" quat="0.149855 0.309008 0.00724393 0.939151" material="leaf"/>
    <geom name="leaf_160" type="ellipsoid" size="0.103169 0.0372831 0.001" pos="-0.0480075 -0.374239 0.580408" quat="0.722616 0.017524 0.0985235 0.683968" material="leaf"/>
    <geom name="leaf_161" type="ellipsoid" size="0.0907966 0.0355503 0.001" pos="-0.080732 -0.324622 0.702322" quat="0.793088 0.089411 -0.59275 -0.108004" material="leaf"/>
    <geom name="leaf_162" type="ellipsoid" size="0.0569751 0.020498 0.001" pos="0.00927124 -0.270716 0.62992" quat="0.983316 0.044587 -0.089086 0.152203" material="leaf"/>
    <geom name="leaf_163" type="ellipsoid" size="0.049293 0.0154398 0.001" pos="-0.104927 -0.317034 0.651663" quat="0.197771 -0.31204 0.0232604 -0.928965" material="leaf"/>
    <geom name="leaf_164" type="ellipsoid" size="0.062883 0.0242779 0.001" pos="-0.106596 -0.384164 0.647601" quat="0.218511 -0.477975 -0.208699 -0.824765" material="leaf"/>
    <geom name="leaf_165" type="ellipsoid" size="0.0870717 0.0312536 0.001" pos="0.376834 -0.36737 0.725544" quat="0.97268 -0.198253 0.0749729 0.0946976" material="leaf"/>
    <geom name="leaf_166" type="ellipsoid" size="0.0453062 0.0156881 0.001" pos="-0.118042 -0.55152 0.623809" quat="0.599198 -0.223966 -0.132516 -0.757127" material="leaf"/>
    <geom name="leaf_167" type="ellipsoid" size="0.0516539 0.0223083 0.001" pos="-0.010191 -0.248182 0.521074" quat="0.901398 0.102793 0.300339 0.294468" material="leaf"/>
    <geom name="leaf_168" type="ellipsoid" size="0.0558542 0.0241217 0.001" pos="0.21759 -0.689957 0.773513" quat="0.404499 0.0154922 -0.348933 -0.845214" material="leaf"/>
    <geom name="leaf_169" type="ellipsoid" size="0.114992 0.0425701 0.001" pos="0.0101253 -0.517346 0.725526" quat="0.875012 0.00518963 -0.477226 -0.0811321" material="leaf"/>
    <geom name="leaf_170" type="ellipsoid" size="0.0816812 0.0307899 0.001" pos="-0.205568 -0.297088 0.584089" quat="0.0829865 0.0972009 0.51522 -0.847475" material="leaf"/>
    <geom name="leaf_171" type="ellipsoid" size="0.0479055 0.0202633 0.001" pos="-0.09443 -0.439946 0.606408" quat="0.680711 0.279784 0.121856 0.665961" material="leaf"/>
    <geom name="leaf_172" type="ellipsoid" size="0.0964193 0.0378659 0.001" pos="-0.196023 -0.5242 0.652835" quat="0.0325743 -0.0819367 0.00660989 0.996083" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.069448 -0.297728 0.3" quat="0.973533 0 0 -0.228547" material="board"/>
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
    <body name="avocado" pos="0.040552 -0.337728 0.512468" quat="0.986621 -0.0100577 0.162717 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0212097 0.0212097 0.0264347" pos="0 0 -0.00843547" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0146204 0.0146204 0.023777" pos="0 0 0.0110932" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0328702 -0.00115783 -0.000756318 0.0657274" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00115783 -0.000756318 0.0657274 -0.00463131 -0.00302527 0.0985846" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00463131 -0.00302527 0.0985846 -0.0104204 -0.00680686 0.131442" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0786079 0.0572589 0.555322" xyaxes="-0.987113 0.160027 0 -0.0187951 -0.115936 0.993079" fovy="69.4"/>
  </worldbody>
</mujoco>
