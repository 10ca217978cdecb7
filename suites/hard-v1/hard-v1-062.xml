<mujoco model="hard-v1-062">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.314426" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.314426 0.0726172 -0.453523 0.448291" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0726172 -0.453523 0.448291 0.0654484 -0.383584 0.535241" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.0654484 -0.383584 0.535241 0.0917351 -0.338123 0.57838" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.0654484 -0.383584 0.535241 0.0997816 -0.317965 0.574682" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.0654484 -0.383584 0.535241 0.100474 -0.350616 0.599215" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0726172 -0.453523 0.448291 0.147032 -0.413602 0.487322" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.147032 -0.413602 0.487322 0.181211 -0.364591 0.516527" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.147032 -0.413602 0.487322 0.193967 -0.404779 0.534182" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.147032 -0.413602 0.487322 0.201182 -0.394352 0.490133" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.314426 -0.0231921 -0.449176 0.438965" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.0069282" fromto="-0.0231921 -0.449176 0.438965 -0.0899779 -0.405272 0.500723" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.0899779 -0.405272 0.500723 -0.117872 -0.38592 0.55562" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="-0.0899779 -0.405272 0.500723 -0.133694 -0.33901 0.508526" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.0231921 -0.449176 0.438965 -0.092785 -0.422429 0.491493" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.092785 -0.422429 0.491493 -0.145237 -0.414638 0.537769" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.092785 -0.422429 0.491493 -0.127146 -0.377139 0.518376" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.092785 -0.422429 0.491493 -0.118117 -0.384428 0.529762" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.0231921 -0.449176 0.438965 -0.096902 -0.377169 0.474435" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.096902 -0.377169 0.474435 -0.157311 -0.344845 0.52817" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.096902 -0.377169 0.474435 -0.130745 -0.323745 0.523159" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.314426 -0.0348659 -0.561955 0.500502" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="-0.0348659 -0.561955 0.500502 -0.084515 -0.631524 0.589877" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="-0.084515 -0.631524 0.589877 -0.0841038 -0.663038 0.659459" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="-0.084515 -0.631524 0.589877 -0.147616 -0.677518 0.620594" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="-0.0348659 -0.561955 0.500502 -0.0461702 -0.619334 0.64566" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="-0.0461702 -0.619334 0.64566 -0.044295 -0.678013 0.722523" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="-0.0461702 -0.619334 0.64566 -0.0881821 -0.656472 0.729779" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.012" fromto="0.01 -0.5 0.314426 0.0715638 -0.573065 0.450072" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00848528" fromto="0.0715638 -0.573065 0.450072 0.086548 -0.64716 0.533848" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.006" fromto="0.086548 -0.64716 0.533848 0.130558 -0.712565 0.576307" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.006" fromto="0.086548 -0.64716 0.533848 0.0910198 -0.707443 0.57143" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00848528" fromto="0.0715638 -0.573065 0.450072 0.103832 -0.668943 0.505096" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.006" fromto="0.103832 -0.668943 0.505096 0.11561 -0.740879 0.522146" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.006" fromto="0.103832 -0.668943 0.505096 0.160853 -0.709302 0.5418" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.003" fromto="0.01 -0.5 0.314426 -0.0262658 -0.369708 0.679394" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0412174 0.015 0.001" pos="0.149434 -0.30531 0.551554" quat="0.970228 0.0164591 0.213915 0.112371" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0559366 0.0195152 0.001" pos="0.15353 -0.716184 0.600295" quat="0.966834 -0.0866392 -0.215442 -0.106347" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0649887 0.0291727 0.001" pos="-0.157251 -0.420201 0.538614" quat="0.298756 -0.418717 0.235222 -0.824677" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0523506 0.0173004 0.001" pos="0.0818773 -0.288105 0.520547" quat="0.669828 -0.117178 0.321215 0.659105" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0474002 0.0154451 0.001" pos="-0.155526 -0.469407 0.514239" quat="0.441143 -0.129485 0.263925 -0.847921" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.075677 0.0330542 0.001" pos="-0.114496 -0.367081 0.588537" quat="0.471786 -0.525943 -0.362294 -0.607903" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.124799 0.0386632 0.001" pos="0.296576 -0.466065 0.417324" quat="0.912607 -0.0912701 0.310345 -0.250009" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0492576 0.0157984 0.001" pos="-0.207854 -0.371413 0.504387" quat="0.221608 0.0679885 0.343168 -0.910222" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0961724 0.0409298 0.001" pos="-0.181478 -0.40608 0.617755" quat="0.598776 -0.18103 -0.489119 -0.60783" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.119773 0.05 0.001" pos="-0.085255 -0.77828 0.650304" quat="0.498089 0.319803 -0.160651 -0.789825" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0534201 0.0209394 0.001" pos="-0.0914433 -0.659516 0.768525" quat="0.108437 0.379067 0.0951188 0.914058" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.121675 0.0399535 0.001" pos="-0.103242 -0.293307 0.636114" quat="0.77165 -0.262369 -0.574908 0.0721041" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0605184 0.0238483 0.001" pos="0.156856 -0.345535 0.549586" quat="0.983361 -0.144722 0.0898136 0.0631702" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0587078 0.0191265 0.001" pos="-0.195 -0.370151 0.506505" quat="0.188585 -0.356192 -0.415525 0.815415" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.101003 0.0405354 0.001" pos="-0.163376 -0.274473 0.428523" quat="0.430963 -0.303704 0.0783389 0.846107" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0773539 0.0335324 0.001" pos="0.136688 -0.790141 0.446924" quat="0.753378 0.215725 0.405912 -0.470233" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.110732 0.0338674 0.001" pos="0.0612787 -0.731234 0.695496" quat="0.928667 0.243237 -0.0343459 -0.27791" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0520732 0.0159121 0.001" pos="-0.202288 -0.645242 0.641895" quat="0.256546 0.159219 -0.0300113 0.952855" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0744727 0.0232116 0.001" pos="0.0926862 -0.738084 0.646799" quat="0.489932 -0.285314 -0.478846 -0.670276" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0881651 0.029768 0.001" pos="-0.165724 -0.255088 0.487518" quat="0.58841 -0.225312 -0.0558171 0.774528" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0718398 0.0272902 0.001" pos="-0.16893 -0.62466 0.73278" quat="0.182517 -0.04201 -0.309282 0.932345" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0458532 0.0186174 0.001" pos="0.205796 -0.360117 0.496851" quat="0.863921 0.150076 0.229965 0.422178" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0677061 0.0302514 0.001" pos="0.209037 -0.32587 0.530351" quat="0.790946 -0.0256403 -0.0348709 0.610353" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0830933 0.0272776 0.001" pos="-0.101937 -0.302308 0.467991" quat="0.691221 0.32592 0.50836 0.396938" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0727958 0.0304804 0.001" pos="0.15107 -0.423566 0.599659" quat="-0.0976722 -0.585478 0.277734 -0.755341" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0585598 0.0231158 0.001" pos="0.215672 -0.330171 0.457241" quat="0.773615 -0.00282159 0.286935 0.56496" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0863809 0.0326815 0.001" pos="-0.0647692 -0.304909 0.564373" quat="0.81478 0.23012 -0.011599 0.532019" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.10182 0.0385945 0.001" pos="0.0239088 -0.813122 0.517787" quat="0.289079 0.154747 -0.394879 -0.858229" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0578593 0.0203203 0.001" pos="0.179546 -0.43912 0.595947" quat="0.436646 -0.468015 -0.193615 -0.743516" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.110415 0.0357351 0.001" pos="0.0647411 -0.733403 0.710127" quat="0.966936 0.0225361 0.0123735 -0.253719" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0596278 0.0259332 0.001" pos="0.0566054 -0.276515 0.538844" quat="0.53088 -0.0868181 0.146342 0.830188" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0991103 0.0360721 0.001" pos="-0.196151 -0.621422 0.726774" quat="0.146496 0.0409998 0.301784 0.941161" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.106176 0.0354592 0.001" pos="0.266944 -0.69052 0.486343" quat="0.965182 -0.0786143 0.229027 0.098949" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.104566 0.0366689 0.001" pos="-0.134573 -0.751072 0.713952" quat="0.66621 -0.332726 -0.284468 -0.603767" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0434842 0.015 0.001" pos="0.078802 -0.402492 0.612931" quat="0.545239 -0.415559 -0.20209 -0.699418" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.103351 0.0433176 0.001" pos="-0.0590005 -0.254353 0.470458" quat="0.822488 -0.16646 -0.0124709 0.543736" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0815366 0.030074 0.001" pos="-0.116315 -0.74574 0.706134" quat="0.562601 0.194346 -0.0591541 -0.80138" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.116626 0.0487877 0.001" pos="0.00258683 -0.727134 0.792151" quat="0.892953 -0.208706 -0.192359 -0.349393" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0837029 0.0286759 0.001" pos="0.172126 -0.33425 0.639823" quat="0.929579 -0.0485569 -0.349394 -0.106997" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0944258 0.0299307 0.001" pos="0.0247549 -0.30568 0.658599" quat="0.332814 0.288412 -0.408551 0.799462" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0418657 0.0183781 0.001" pos="-0.199304 -0.382205 0.536797" quat="0.319276 0.169784 -0.611738 -0.703572" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.080379 0.0312997 0.001" pos="-0.0736226 -0.251293 0.521838" quat="0.864817 0.16988 0.0622523 0.468356" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0593829 0.0191134 0.001" pos="-0.199547 -0.340145 0.536941" quat="0.00502957 0.199028 0.0717725 0.977349" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.120218 0.05 0.001" pos="0.0541536 -0.767496 0.698344" quat="0.845269 0.386726 -0.0606333 -0.363712" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0542338 0.0219324 0.001" pos="-0.0841623 -0.712339 0.690953" quat="0.645759 0.131019 -0.0125147 -0.752112" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.106858 0.035163 0.001" pos="-0.201152 -0.669788 0.679501" quat="0.0808384 -0.116138 -0.240067 -0.960388" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0835603 0.0280171 0.001" pos="-0.0697983 -0.298545 0.52792" quat="0.858152 0.0932688 0.0652949 0.500612" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0514751 0.022727 0.001" pos="-0.0921542 -0.300474 0.572028" quat="0.886148 -0.0707447 -0.42784 0.163372" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0965066 0.0413732 0.001" pos="-0.241794 -0.332636 0.518385" quat="0.0294481 0.034415 -0.361492 -0.931275" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.107571 0.0402489 0.001" pos="0.177086 -0.654336 0.633428" quat="0.808219 0.15108 -0.498629 0.274455" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0971872 0.0410683 0.001" pos="-0.120302 -0.396243 0.612653" quat="0.222613 0.621484 -0.195897 0.725139" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0880646 0.0301367 0.001" pos="-0.0125694 -0.63484 0.786006" quat="0.738101 -0.513263 -0.389992 -0.199187" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.102907 0.0462837 0.001" pos="0.20809 -0.319244 0.562655" quat="0.854278 -0.475993 0.0722762 0.196001" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.118374 0.0485166 0.001" pos="0.231142 -0.75433 0.499319" quat="0.850324 -0.392457 0.349877 -0.0226518" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0576723 0.0224939 0.001" pos="0.157973 -0.715066 0.511298" quat="0.882657 -0.201229 0.397645 -0.149337" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0515681 0.0165721 0.001" pos="-0.0924235 -0.704389 0.687108" quat="0.344421 0.156362 -0.183864 -0.907259" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0545375 0.0215767 0.001" pos="-0.182262 -0.39984 0.539378" quat="0.101345 0.031367 0.365958 -0.924565" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.107739 0.046162 0.001" pos="-0.0186395 -0.749607 0.709666" quat="0.810552 -0.215379 0.0478395 -0.54252" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0927573 0.0355698 0.001" pos="-0.122053 -0.294662 0.452974" quat="0.703851 -0.0923123 0.327472 0.623566" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0649893 0.0287299 0.001" pos="0.0832834 -0.755362 0.617505" quat="0.258334 -0.409634 0.229647 -0.844231" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.11015 0.0405486 0.001" pos="-0.236314 -0.479236 0.487162" quat="0.257118 0.202127 -0.0553506 -0.943383" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0604904 0.0204353 0.001" pos="-0.18851 -0.37447 0.506232" quat="0.051444 -0.159227 -0.15393 0.97381" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0606108 0.020813 0.001" pos="0.134603 -0.747812 0.513967" quat="0.485696 0.612162 -0.0951333 -0.616689" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0631603 0.0228972 0.001" pos="0.139385 -0.722875 0.499329" quat="0.777993 0.325637 0.239663 -0.480884" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0526288 0.0236674 0.001" pos="0.164218 -0.737886 0.552763" quat="0.918991 0.21149 -0.316826 -0.101726" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0608692 0.0233571 0.001" pos="0.204462 -0.47389 0.54838" quat="0.807805 -0.0639825 -0.179774 -0.557708" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0794575 0.0339921 0.001" pos="0.179139 -0.78878 0.494146" quat="0.664064 0.394733 0.00242065 -0.634979" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.11507 0.0493932 0.001" pos="0.160344 -0.694456 0.672069" quat="0.877776 -0.000540082 -0.479047 -0.00487957" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0918965 0.0322936 0.001" pos="-0.218651 -0.386831 0.473301" quat="-0.0682099 -0.171223 -0.387736 0.903156" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0933433 0.0411438 0.001" pos="0.0644898 -0.227321 0.5288" quat="0.580827 -0.0652424 0.269719 0.765268" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.046887 0.0150646 0.001" pos="0.0926691 -0.748114 0.527338" quat="0.70513 -0.141324 0.545501 -0.430404" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.118541 0.05 0.001" pos="-0.165508 -0.675743 0.742812" quat="0.376454 -0.486939 -0.43873 -0.654743" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.09363 0.0313888 0.001" pos="0.0663805 -0.743033 0.642493" quat="0.334506 -0.404635 -0.0920448 -0.846111" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0956396 0.029399 0.001" pos="-0.0620749 -0.769715 0.640069" quat="0.753503 0.178287 -0.0332295 -0.631936" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0756841 0.0254248 0.001" pos="0.174687 -0.339402 0.542681" quat="0.985925 0.139361 0.0902802 0.0194724" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0971826 0.0350108 0.001" pos="0.0180853 -0.294743 0.651036" quat="0.133297 0.392394 0.190415 0.889944" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0561904 0.0224874 0.001" pos="0.21373 -0.710662 0.496512" quat="0.941414 0.110622 0.311442 -0.0671366" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0869104 0.0337576 0.001" pos="-0.187971 -0.316632 0.425226" quat="-0.144774 -0.461237 -0.469871 0.738594" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.075218 0.0322964 0.001" pos="-0.130199 -0.297295 0.545304" quat="0.602098 -0.260382 -0.22152 0.721532" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0749812 0.0327045 0.001" pos="0.0460196 -0.286429 0.511662" quat="0.576461 0.0309948 0.383183 0.721043" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0850267 0.0281013 0.001" pos="0.160976 -0.295255 0.454758" quat="0.620632 -0.257273 0.122368 0.730516" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.123911 0.0408412 0.001" pos="0.126344 -0.708215 0.706746" quat="0.626103 -0.35112 -0.585996 -0.375923" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0791354 0.0315349 0.001" pos="0.175061 -0.321037 0.528354" quat="0.912637 0.352217 0.206272 0.0221223" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.107862 0.0410695 0.001" pos="-0.113375 -0.73839 0.642505" quat="0.266855 0.390487 -0.539498 -0.696599" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0423193 0.0151508 0.001" pos="-0.101797 -0.343358 0.497597" quat="0.59057 -0.473475 -0.200991 0.621813" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.113585 0.036351 0.001" pos="0.224687 -0.298476 0.481245" quat="0.853563 -0.0170512 0.102995 0.510424" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.120498 0.05 0.001" pos="-0.142513 -0.24612 0.419864" quat="0.485618 -0.386459 -0.049524 0.782542" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0752105 0.0293111 0.001" pos="-0.174064 -0.334081 0.519658" quat="0.519297 -0.166853 -0.144539 0.82559" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0489331 0.0178261 0.001" pos="-0.0247232 -0.631925 0.754368" quat="0.794933 0.158478 -0.44117 0.385143" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.11187 0.0423128 0.001" pos="0.187089 -0.755371 0.433555" quat="0.858726 -0.0568386 0.413578 -0.297174" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0962144 0.0419332 0.001" pos="0.15177 -0.434165 0.642451" quat="0.839211 0.235492 -0.381393 -0.307909" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0872885 0.0367629 0.001" pos="-0.222409 -0.346328 0.501849" quat="0.0345121 0.0293376 0.0917192 -0.994754" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.109293 0.0386327 0.001" pos="-0.0679187 -0.445436 0.652631" quat="0.837031 -0.0181211 -0.459826 -0.295992" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0412331 0.018297 0.001" pos="0.116357 -0.325373 0.548025" quat="0.850425 -0.256461 0.0815072 0.452063" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0422179 0.015 0.001" pos="0.134998 -0.768336 0.476655" quat="0.643468 0.507881 0.183925 -0.542381" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0713208 0.0292693 0.001" pos="-0.0685629 -0.291534 0.5638" quat="0.905976 0.0107483 -0.318945 0.278147" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0509473 0.0216725 0.001" pos="-0.112241 -0.301128 0.493316" quat="0.726691 0.0236703 0.00278631 0.686551" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0926775 0.0306286 0.001" pos="0.139225 -0.683096 0.652061" quat="0.790839 -0.326442 -0.479932 -0.194098" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0627107 0.02762 0.001" pos="0.139172 -0.292914 0.536708" quat="0.897498 0.0132525 0.30263 0.320526" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0658835 0.0290766 0.001" pos="0.0611898 -0.274509 0.525516" quat="0.585173 -0.0411897 0.304225 0.750549" material="leaf"/>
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
    <geom name="spare_185" type="sphere" size="0.001" pos="235 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="-0.0215597 -0.36499 0.591784" quat="0.999439 0.0109536 0.0316619 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0211106 0.0211106 0.0281871" pos="0 0 -0.000947992" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0202284 0.0202284 0.0278884" pos="0 0 0.00124667" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0271351 -0.0011383 -0.000311346 0.047163" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.0011383 -0.000311346 0.047163 -0.00455319 -0.00124538 0.0671909" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00455319 -0.00124538 0.0671909 -0.0102447 -0.00280211 0.0872188" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0119187 0.00668633 0.550751" xyaxes="-0.995968 0.0897111 0 0.00980517 0.108857 0.994009" fovy="69.4"/>
  </worldbody>
</mujoco>
