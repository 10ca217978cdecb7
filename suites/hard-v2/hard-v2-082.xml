<mujoco model="hard-v2-082">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.288802" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.288802 0.0691654 -0.560485 0.484988" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0691654 -0.560485 0.484988 0.170276 -0.571961 0.568506" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.170276 -0.571961 0.568506 0.252397 -0.611554 0.612531" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.170276 -0.571961 0.568506 0.248575 -0.554466 0.594128" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.170276 -0.571961 0.568506 0.236376 -0.548837 0.617056" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.0691654 -0.560485 0.484988 0.116772 -0.482889 0.623898" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.116772 -0.482889 0.623898 0.19797 -0.470157 0.722275" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.116772 -0.482889 0.623898 0.11752 -0.477309 0.753588" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0691654 -0.560485 0.484988 0.114334 -0.513471 0.623366" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.114334 -0.513471 0.623366 0.118309 -0.454815 0.715881" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.114334 -0.513471 0.623366 0.17072 -0.437768 0.693395" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.114334 -0.513471 0.623366 0.0986741 -0.496034 0.718167" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.288802 0.0151114 -0.413267 0.508386" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.0151114 -0.413267 0.508386 0.0255379 -0.299407 0.566313" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="0.0151114 -0.413267 0.508386 -0.0140629 -0.382512 0.664427" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.0140629 -0.382512 0.664427 -0.0740721 -0.384147 0.773579" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.0140629 -0.382512 0.664427 0.0124511 -0.35959 0.766212" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.0151114 -0.413267 0.508386 -0.0227273 -0.386769 0.664427" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.0227273 -0.386769 0.664427 -0.0126263 -0.403895 0.761532" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.0227273 -0.386769 0.664427 -0.0119078 -0.343214 0.733699" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.288802 -0.111391 -0.562647 0.500201" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="-0.111391 -0.562647 0.500201 -0.181399 -0.503861 0.641594" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.181399 -0.503861 0.641594 -0.26222 -0.496245 0.721829" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.181399 -0.503861 0.641594 -0.227565 -0.500645 0.759118" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="-0.181399 -0.503861 0.641594 -0.199641 -0.470554 0.763345" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="-0.111391 -0.562647 0.500201 -0.216062 -0.655377 0.585898" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.216062 -0.655377 0.585898 -0.265139 -0.743437 0.613698" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.216062 -0.655377 0.585898 -0.264706 -0.703761 0.688183" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.111391 -0.562647 0.500201 -0.156555 -0.555305 0.650165" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.156555 -0.555305 0.650165 -0.148645 -0.526184 0.753389" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.156555 -0.555305 0.650165 -0.141889 -0.522714 0.750124" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.003" fromto="-0.00798967 -0.377262 0.687741 0.0152639 -0.35945 0.677673" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0584278 0.0182887 0.001" pos="-0.0698878 -0.530689 0.762116" quat="0.974725 -0.200495 -0.0693835 -0.0699883" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0843073 0.031914 0.001" pos="0.191426 -0.5389 0.758279" quat="0.805447 0.473279 -0.288775 -0.209453" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0458714 0.0155821 0.001" pos="0.0299308 -0.421194 0.714371" quat="0.879008 -0.143608 -0.0967725 -0.444249" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.049144 0.0159188 0.001" pos="-0.0183692 -0.282368 0.714964" quat="0.669478 -0.0454 0.163085 0.723285" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.064183 0.0283221 0.001" pos="0.24699 -0.599867 0.528469" quat="0.857933 -0.325921 0.385365 -0.0960168" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.102769 0.0357574 0.001" pos="0.126634 -0.407506 0.776325" quat="0.48103 0.27828 -0.312746 0.770299" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0967632 0.0321789 0.001" pos="0.292395 -0.437164 0.674173" quat="0.964942 0.0118987 0.21381 0.15176" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.118921 0.0426259 0.001" pos="0.231013 -0.633201 0.728467" quat="0.581397 -0.420333 -0.442967 -0.53766" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0741664 0.0299782 0.001" pos="0.309527 -0.612565 0.564804" quat="0.809692 0.431496 -0.00882975 -0.397658" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0805165 0.0243045 0.001" pos="-0.238896 -0.588534 0.681983" quat="0.560674 -0.0122216 -0.154878 -0.813332" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.100889 0.0372854 0.001" pos="0.254916 -0.570313 0.734777" quat="0.8625 0.0422335 -0.0868632 -0.496754" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0568606 0.0198262 0.001" pos="0.117423 -0.399181 0.676646" quat="0.498708 0.0493781 0.0155584 0.865222" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0927477 0.0343052 0.001" pos="-0.141319 -0.617556 0.810021" quat="0.69561 -0.22388 -0.164564 -0.662513" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0702743 0.0260578 0.001" pos="0.293436 -0.65099 0.551265" quat="0.86563 0.134061 0.346498 -0.335634" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0949569 0.0411562 0.001" pos="0.21172 -0.478034 0.786464" quat="0.798654 -0.22661 -0.435414 -0.348159" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.107191 0.0462451 0.001" pos="0.137809 -0.385357 0.701584" quat="0.798358 0.039562 -0.0460476 0.599115" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.123212 0.0495803 0.001" pos="0.286411 -0.428782 0.570303" quat="0.821301 -0.0804503 0.152671 0.543768" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0602611 0.0259765 0.001" pos="0.0498559 -0.451131 0.708941" quat="0.21469 0.0821833 -0.170911 0.958094" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0654858 0.026084 0.001" pos="-0.214028 -0.52605 0.785661" quat="-0.0249898 -0.226344 0.196855 -0.95362" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0604753 0.0186197 0.001" pos="-0.312968 -0.460824 0.682595" quat="0.323632 -0.103542 0.379462 0.860552" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0558453 0.0230831 0.001" pos="-0.0563111 -0.35812 0.793396" quat="0.328748 0.289161 0.101675 0.893293" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.124498 0.05 0.001" pos="0.0594107 -0.339464 0.671914" quat="0.509138 -0.177077 -0.0597783 0.840148" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0420632 0.0169173 0.001" pos="0.227265 -0.498653 0.638372" quat="0.477488 0.473803 0.250135 0.696382" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.102205 0.0431798 0.001" pos="-0.264678 -0.374034 0.753926" quat="0.466523 -0.0610592 -0.0460576 0.881196" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0888151 0.0316703 0.001" pos="-0.285126 -0.802635 0.664008" quat="0.59419 0.220428 -0.0890998 -0.768382" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.108424 0.0365446 0.001" pos="-0.291293 -0.81217 0.514576" quat="0.337388 0.529354 -0.0302402 -0.777842" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0629252 0.0214428 0.001" pos="0.209878 -0.617296 0.634747" quat="0.669623 -0.446834 -0.13254 -0.578255" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0857886 0.0378845 0.001" pos="-0.187824 -0.581013 0.801827" quat="0.719594 -0.411116 -0.0112845 -0.5595" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0523372 0.0195296 0.001" pos="-0.200353 -0.679739 0.695948" quat="0.884467 -0.206663 -0.412986 -0.0667141" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0965726 0.0344093 0.001" pos="-0.00157444 -0.453585 0.824664" quat="0.64522 -0.144351 -0.247536 -0.708223" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0730307 0.0220271 0.001" pos="-0.0759319 -0.490591 0.722246" quat="0.943506 -0.19458 -0.0740584 0.25778" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0689589 0.030344 0.001" pos="-0.268028 -0.565716 0.727359" quat="0.412772 0.0856269 -0.225485 -0.878319" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0626139 0.0251637 0.001" pos="-0.204329 -0.66123 0.70783" quat="0.777044 0.39095 -0.342154 0.355375" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.124755 0.041966 0.001" pos="0.00685627 -0.32549 0.871259" quat="0.867032 0.194405 -0.332098 0.316502" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0544658 0.0184731 0.001" pos="0.0474774 -0.53832 0.682942" quat="0.269752 -0.00503083 -0.360907 -0.892723" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.105306 0.0419453 0.001" pos="-0.267124 -0.581454 0.689329" quat="0.458 0.371557 -0.00782756 0.807539" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.103504 0.0447542 0.001" pos="0.266473 -0.726045 0.585386" quat="0.673728 0.324776 -0.142521 -0.648304" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.103306 0.0436682 0.001" pos="-0.294852 -0.416859 0.727181" quat="0.276552 0.00180345 0.0490702 0.959744" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0680585 0.0233182 0.001" pos="-0.210777 -0.653176 0.717126" quat="0.825225 -0.179119 -0.521734 0.121298" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0821626 0.0270414 0.001" pos="0.311116 -0.562392 0.520193" quat="0.889913 0.17289 0.403406 -0.124206" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0997956 0.0437725 0.001" pos="-0.200601 -0.814217 0.568191" quat="0.846723 -0.0534242 0.223354 -0.479915" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0997261 0.0303114 0.001" pos="-0.197677 -0.639992 0.742503" quat="0.842737 -0.00740572 -0.487191 0.228877" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0562747 0.0206739 0.001" pos="-0.269985 -0.754945 0.638582" quat="0.59792 -0.0472963 0.278297 -0.750204" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0693165 0.0245444 0.001" pos="0.223902 -0.397131 0.643445" quat="0.743241 -0.520728 0.0988071 0.408255" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0981314 0.0409185 0.001" pos="-0.156863 -0.315762 0.747122" quat="0.223139 -0.238901 -0.533273 0.780228" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0796588 0.0308367 0.001" pos="0.0771764 -0.338647 0.716376" quat="0.976375 -0.189534 -0.0467473 0.0926428" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0969447 0.0297823 0.001" pos="0.0918096 -0.433811 0.79314" quat="0.879749 -0.283717 -0.0137617 -0.381257" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0598801 0.0181576 0.001" pos="0.26134 -0.573529 0.542605" quat="0.647474 -0.695113 0.13489 0.281781" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0548307 0.0195709 0.001" pos="-0.137111 -0.462783 0.731848" quat="0.65214 0.409025 0.364868 0.523721" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0616949 0.0241431 0.001" pos="-0.16384 -0.599081 0.745367" quat="0.613789 0.168116 -0.612168 -0.469309" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.113084 0.0343194 0.001" pos="0.0785068 -0.374883 0.697473" quat="0.572315 0.278882 0.31533 0.703738" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0973709 0.037901 0.001" pos="-0.180746 -0.36222 0.753971" quat="0.636878 -0.414656 -0.356636 0.543376" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0543334 0.0191317 0.001" pos="-0.312044 -0.456401 0.695021" quat="0.243726 -0.28082 -0.247535 0.894687" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0650648 0.0250305 0.001" pos="-0.130248 -0.338026 0.746579" quat="0.276424 -0.143372 -0.213863 0.925903" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0654134 0.0290158 0.001" pos="-0.208284 -0.554591 0.735307" quat="0.522274 -0.526678 -0.0267723 -0.670167" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0882409 0.0339734 0.001" pos="-0.0231936 -0.268643 0.665284" quat="0.516149 -0.455851 -0.299398 0.660418" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0898441 0.0297662 0.001" pos="0.0885127 -0.573503 0.782396" quat="0.526013 0.291565 -0.57869 -0.550835" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0585704 0.0212942 0.001" pos="-0.111383 -0.597979 0.709657" quat="0.883156 0.112255 -0.289277 -0.351785" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.076121 0.0280583 0.001" pos="-0.120791 -0.394833 0.67668" quat="0.0657682 0.126718 0.00294573 -0.989752" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0422789 0.0166017 0.001" pos="-0.108599 -0.574095 0.704846" quat="0.9462 0.0198498 -0.193601 -0.258516" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0826588 0.0278189 0.001" pos="0.0367938 -0.290259 0.662888" quat="0.741008 0.0923884 -0.649299 0.144161" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.100391 0.037494 0.001" pos="0.251435 -0.712035 0.569951" quat="0.758176 0.00385729 0.184301 -0.62545" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0767157 0.0334951 0.001" pos="0.235833 -0.388943 0.709241" quat="0.717728 0.454339 0.332709 0.40957" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0899593 0.0321418 0.001" pos="-0.256488 -0.793837 0.705357" quat="0.624152 -0.389415 -0.330808 -0.591064" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0664503 0.0202754 0.001" pos="-0.235585 -0.792875 0.668424" quat="0.818588 -0.0289305 -0.403247 -0.408007" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.117564 0.0421316 0.001" pos="-0.103159 -0.359638 0.825931" quat="0.074153 0.259829 -0.236865 0.933212" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.057108 0.0247474 0.001" pos="0.270495 -0.605815 0.605659" quat="0.923311 -0.00425915 -0.00487086 -0.383998" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0789197 0.034633 0.001" pos="-0.0570785 -0.283645 0.583141" quat="0.181036 0.196808 0.185342 0.94559" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0769307 0.0294968 0.001" pos="-0.0515247 -0.26732 0.546037" quat="0.291951 -0.0737887 -0.0497137 0.952286" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0987758 0.0362663 0.001" pos="0.0865649 -0.386438 0.705849" quat="0.645843 -0.131944 -0.180274 0.730054" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0656699 0.0284136 0.001" pos="-0.220209 -0.807465 0.628406" quat="0.732013 -0.485794 0.167251 -0.447424" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0795273 0.0269041 0.001" pos="-0.189717 -0.597596 0.795488" quat="0.376557 -0.37979 0.135849 -0.833972" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0580889 0.0225203 0.001" pos="-0.172591 -0.451778 0.754555" quat="0.803471 0.346477 -0.107568 0.472035" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.112512 0.0484979 0.001" pos="-0.320136 -0.50302 0.782169" quat="0.130221 -0.0860723 -0.0775948 -0.984689" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.096425 0.0325399 0.001" pos="0.225772 -0.443043 0.738704" quat="0.88989 -0.436873 -0.131235 0.00393997" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0808708 0.0344285 0.001" pos="-0.184959 -0.430073 0.721595" quat="0.688151 0.324685 -0.170165 0.626156" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0887858 0.0307149 0.001" pos="-0.365002 -0.748201 0.585838" quat="0.0231862 0.1355 0.000101605 -0.990506" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0775802 0.0339445 0.001" pos="0.107954 -0.310527 0.544912" quat="0.981744 -0.0560759 -0.0163021 0.181023" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.11232 0.0382411 0.001" pos="-0.0255665 -0.537794 0.76036" quat="0.988292 0.110835 -0.103995 -0.0133704" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.124921 0.05 0.001" pos="0.312857 -0.512343 0.661551" quat="0.871963 0.430128 0.0951657 -0.213574" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0477496 0.0196627 0.001" pos="-0.0205446 -0.380638 0.782361" quat="0.565947 -0.336486 -0.301593 -0.689582" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.115598 0.0460277 0.001" pos="-0.256629 -0.4626 0.733953" quat="0.268084 0.162876 0.257454 0.913958" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.104496 0.040348 0.001" pos="0.103023 -0.238659 0.50349" quat="0.907512 0.060282 0.29104 0.296791" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.115048 0.0368017 0.001" pos="0.0067591 -0.239551 0.66465" quat="0.725016 -0.250723 -0.00349188 0.641466" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0462035 0.0160901 0.001" pos="0.0391326 -0.43636 0.765132" quat="0.955976 -0.0946221 -0.00326682 -0.277752" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0692179 0.028229 0.001" pos="-0.244564 -0.439909 0.781889" quat="0.7777 -0.00202269 -0.459612 0.428876" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.110543 0.0420649 0.001" pos="-0.0154152 -0.306637 0.853032" quat="0.774528 0.365675 -0.18021 0.483644" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0920693 0.0407621 0.001" pos="0.129547 -0.58102 0.740718" quat="0.707719 0.237636 -0.384821 -0.542749" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.105226 0.0417173 0.001" pos="0.129674 -0.263764 0.534877" quat="0.965936 0.0806176 0.116349 0.216635" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0479262 0.0159879 0.001" pos="0.265807 -0.658799 0.576836" quat="0.728705 -0.354087 0.50068 -0.304844" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0765842 0.0296433 0.001" pos="-0.0893653 -0.586128 0.790218" quat="0.872639 -0.158916 -0.172858 -0.428215" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0589687 0.0256396 0.001" pos="-0.0221082 -0.412592 0.811647" quat="0.888794 0.103082 -0.412943 -0.169993" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.066656 0.0205016 0.001" pos="0.081528 -0.30563 0.614255" quat="0.92013 0.0772394 -0.369151 0.105459" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0845833 0.0365871 0.001" pos="0.265526 -0.62611 0.662255" quat="0.781825 -0.30629 -0.139839 -0.524767" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.10351 0.0406784 0.001" pos="-0.104151 -0.515389 0.751948" quat="0.902371 0.266718 -0.336038 0.0408318" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.102332 0.0322589 0.001" pos="0.0483529 -0.502718 0.759924" quat="0.850406 -0.197839 0.0914992 -0.47885" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.116172 0.0382296 0.001" pos="-0.0336576 -0.584132 0.791286" quat="0.920236 -0.256737 -0.0937765 -0.280103" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.102933 0.0374998 0.001" pos="0.225116 -0.486002 0.729994" quat="0.952906 -0.224815 -0.181274 -0.0925601" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0988258 0.0392902 0.001" pos="-0.356637 -0.540721 0.676401" quat="0.274808 0.0986798 0.417079 -0.860691" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0929689 0.0392922 0.001" pos="0.122234 -0.275245 0.607236" quat="0.959715 0.164115 -0.173198 0.14838" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0409086 0.0157253 0.001" pos="0.0519875 -0.326053 0.749855" quat="0.902628 0.254256 0.141649 0.317101" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0768605 0.024532 0.001" pos="-0.0533847 -0.405349 0.803402" quat="0.199663 -0.353854 0.136869 -0.903432" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0586083 0.0181967 0.001" pos="0.0526916 -0.364456 0.757527" quat="0.88442 -0.402023 -0.128892 -0.198913" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.120704 0.0371156 0.001" pos="0.248467 -0.490903 0.757529" quat="0.988807 0.0730878 -0.124754 -0.0368131" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.059414 0.0195184 0.001" pos="0.0476368 -0.494291 0.769524" quat="0.116341 -0.130524 -0.0108467 -0.984536" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.108708 0.0386682 0.001" pos="0.00284022 -0.510568 0.785931" quat="0.128667 -0.14119 0.0591859 -0.9798" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.103704 0.035813 0.001" pos="-0.333936 -0.752935 0.706974" quat="0.0654299 -0.44452 -0.00783627 -0.893342" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.112478 0.0405654 0.001" pos="-0.187109 -0.797716 0.715211" quat="0.880481 0.116948 -0.211431 -0.407889" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0846971 0.0283678 0.001" pos="-0.0586798 -0.506417 0.714722" quat="0.904756 0.388407 0.0253416 0.172957" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.108216 0.0379349 0.001" pos="-0.166396 -0.40823 0.806427" quat="0.850438 -0.0916247 -0.319314 0.40792" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0541957 0.0215255 0.001" pos="-0.266434 -0.77204 0.677093" quat="0.690878 -0.100987 0.215766 -0.682594" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0507712 0.0191777 0.001" pos="-0.219018 -0.438883 0.780051" quat="0.751375 -0.0202952 -0.228499 0.618718" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0978514 0.0373223 0.001" pos="0.216765 -0.497284 0.725876" quat="0.908545 -0.343767 -0.179976 -0.154849" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0911089 0.0403599 0.001" pos="-0.0552153 -0.433496 0.786989" quat="0.470726 -0.10064 -0.460972 -0.745516" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0580336 0.0252705 0.001" pos="-0.226227 -0.430231 0.758755" quat="0.678454 -0.0532813 -0.22381 0.697689" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.107638 0.040514 0.001" pos="0.22705 -0.629217 0.690822" quat="0.672582 -0.3847 -0.271827 -0.570745" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0478369 0.0189272 0.001" pos="-0.0159608 -0.277053 0.531035" quat="0.428269 -0.0156051 0.446953 0.785223" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.109001 0.0336448 0.001" pos="0.185725 -0.357421 0.772444" quat="0.631901 0.226553 -0.0551307 0.739145" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0769777 0.0263561 0.001" pos="0.23253 -0.405208 0.637427" quat="0.924261 -0.0888085 0.269518 0.255371" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0724143 0.0263366 0.001" pos="-0.035811 -0.403422 0.784154" quat="0.504581 -0.355332 -0.276267 -0.736759" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0907916 0.0380577 0.001" pos="-0.327468 -0.490968 0.733455" quat="0.0282865 -0.0781125 -0.255363 0.96327" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0940326 0.0390861 0.001" pos="-0.214397 -0.435773 0.786962" quat="0.728516 0.31106 -0.310837 0.52525" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0684691 0.0269832 0.001" pos="-0.0336129 -0.249588 0.538044" quat="0.373068 -0.0900218 0.213103 0.898501" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0513364 0.0219667 0.001" pos="0.107184 -0.541522 0.73776" quat="0.647964 0.0612834 -0.288749 -0.702147" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0639784 0.0271185 0.001" pos="-0.0797403 -0.500468 0.729088" quat="0.972447 0.0687935 -0.016098 0.22216" material="leaf"/>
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
    <body name="avocado" pos="0.0137444 -0.351717 0.597281" quat="0.992597 -0.0395229 0.114841 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0210272 0.0210272 0.0238693" pos="0 0 -0.00295154" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0180555 0.0180555 0.0229393" pos="0 0 0.00388148" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0248208 -0.00186425 -0.00155882 0.042467" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00186425 -0.00155882 0.042467 -0.007457 -0.00623528 0.0601132" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.007457 -0.00623528 0.0601132 -0.0167783 -0.0140294 0.0777594" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0143041 0.00745547 0.570247" xyaxes="-1 0.000160347 0 2.01671e-05 0.125771 0.992059" fovy="69.4"/>
  </worldbody>
</mujoco>
