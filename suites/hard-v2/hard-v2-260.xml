<mujoco model="hard-v2-260">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.283257" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.283257 0.105106 -0.574128 0.474498" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.105106 -0.574128 0.474498 0.109924 -0.640198 0.621683" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.109924 -0.640198 0.621683 0.174221 -0.64731 0.711523" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.109924 -0.640198 0.621683 0.123534 -0.720624 0.71148" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.109924 -0.640198 0.621683 0.150324 -0.644535 0.7098" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.105106 -0.574128 0.474498 0.241219 -0.58118 0.518938" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.241219 -0.58118 0.518938 0.33911 -0.609247 0.519966" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.241219 -0.58118 0.518938 0.325105 -0.559316 0.532436" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.105106 -0.574128 0.474498 0.224118 -0.540725 0.570182" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.224118 -0.540725 0.570182 0.28327 -0.543884 0.655034" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.224118 -0.540725 0.570182 0.26806 -0.516059 0.665809" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.283257 0.0596074 -0.472771 0.493469" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="0.0596074 -0.472771 0.493469 0.134322 -0.498672 0.624627" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="0.134322 -0.498672 0.624627 0.137867 -0.469796 0.72467" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.134322 -0.498672 0.624627 0.134022 -0.516243 0.732698" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.134322 -0.498672 0.624627 0.152224 -0.499033 0.721332" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.0596074 -0.472771 0.493469 0.0998377 -0.383127 0.582723" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.0998377 -0.383127 0.582723 0.136319 -0.348299 0.656354" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.0998377 -0.383127 0.582723 0.15856 -0.325424 0.645613" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.0998377 -0.383127 0.582723 0.145463 -0.357532 0.658379" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.0596074 -0.472771 0.493469 0.181812 -0.418674 0.583183" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.181812 -0.418674 0.583183 0.226262 -0.385601 0.692803" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.181812 -0.418674 0.583183 0.231108 -0.372138 0.68426" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.181812 -0.418674 0.583183 0.278464 -0.409585 0.663707" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.283257 -0.0196797 -0.412949 0.493254" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="-0.0196797 -0.412949 0.493254 0.0459674 -0.369448 0.648286" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.0459674 -0.369448 0.648286 0.0311384 -0.324455 0.750652" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.0459674 -0.369448 0.648286 0.019075 -0.335084 0.766332" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.0459674 -0.369448 0.648286 0.0248642 -0.340848 0.754562" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00848528" fromto="-0.0196797 -0.412949 0.493254 -0.0802904 -0.328834 0.585371" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.0802904 -0.328834 0.585371 -0.0801783 -0.29531 0.604771" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.0802904 -0.328834 0.585371 -0.134105 -0.30569 0.641458" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.0802904 -0.328834 0.585371 -0.0811956 -0.298745 0.632261" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.012" fromto="0.01 -0.5 0.283257 -0.0561543 -0.535469 0.426244" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="-0.0561543 -0.535469 0.426244 -0.0568983 -0.501087 0.518567" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="-0.0568983 -0.501087 0.518567 -0.0888067 -0.489206 0.570124" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="-0.0568983 -0.501087 0.518567 -0.0988896 -0.472198 0.568276" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="-0.0568983 -0.501087 0.518567 -0.0418543 -0.46105 0.561628" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.0069282" fromto="-0.0561543 -0.535469 0.426244 -0.142712 -0.578416 0.480476" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="-0.142712 -0.578416 0.480476 -0.223146 -0.560004 0.508871" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="-0.142712 -0.578416 0.480476 -0.209206 -0.560693 0.507545" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.004" fromto="-0.142712 -0.578416 0.480476 -0.216814 -0.576389 0.496295" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.0069282" fromto="-0.0561543 -0.535469 0.426244 -0.0726898 -0.489584 0.535622" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.004" fromto="-0.0726898 -0.489584 0.535622 -0.0934028 -0.482086 0.625014" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.004" fromto="-0.0726898 -0.489584 0.535622 -0.126927 -0.47183 0.601412" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.004" fromto="-0.0726898 -0.489584 0.535622 -0.0628595 -0.426748 0.597362" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.012" fromto="0.01 -0.5 0.283257 -0.0143361 -0.588894 0.439468" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.00848528" fromto="-0.0143361 -0.588894 0.439468 -0.123006 -0.616114 0.524497" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.00489898" fromto="-0.123006 -0.616114 0.524497 -0.157751 -0.645241 0.595954" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.00489898" fromto="-0.123006 -0.616114 0.524497 -0.213582 -0.626691 0.548334" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.00489898" fromto="-0.123006 -0.616114 0.524497 -0.215523 -0.665873 0.54861" material="bark"/>
    <geom name="branch_51" type="capsule" size="0.00848528" fromto="-0.0143361 -0.588894 0.439468 -0.019152 -0.707805 0.513244" material="bark"/>
    <geom name="branch_52" type="capsule" size="0.00489898" fromto="-0.019152 -0.707805 0.513244 -0.070192 -0.8005 0.538975" material="bark"/>
    <geom name="branch_53" type="capsule" size="0.00489898" fromto="-0.019152 -0.707805 0.513244 0.00472835 -0.798953 0.544289" material="bark"/>
    <geom name="branch_54" type="capsule" size="0.00489898" fromto="-0.019152 -0.707805 0.513244 -0.0377548 -0.786994 0.53534" material="bark"/>
    <geom name="branch_55" type="capsule" size="0.003" fromto="0.0459674 -0.369448 0.648286 -0.0299091 -0.346385 0.61894" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.121369 0.0482397 0.001" pos="-0.188374 -0.767132 0.543891" quat="0.0130265 0.0490557 -0.141978 0.988568" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.121907 0.05 0.001" pos="0.331357 -0.306429 0.603681" quat="0.883742 -0.0611256 0.130952 0.445102" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0948175 0.0316573 0.001" pos="0.0656824 -0.220772 0.739865" quat="0.805203 0.0944789 0.128025 0.571254" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0707601 0.028082 0.001" pos="-0.240956 -0.526003 0.438294" quat="0.119363 -0.473263 -0.287397 0.824122" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0501131 0.0205753 0.001" pos="0.240848 -0.445053 0.703686" quat="0.556886 -0.598767 0.185128 -0.545054" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0541731 0.0197497 0.001" pos="-0.133842 -0.519412 0.52892" quat="0.133498 0.164114 -0.607175 -0.765887" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0577165 0.0232461 0.001" pos="0.0732182 -0.265152 0.751056" quat="0.888447 0.00162147 -0.00229107 0.45897" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.105365 0.0401925 0.001" pos="-0.186241 -0.797863 0.518572" quat="0.0418025 0.0679941 0.410748 -0.908248" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0838255 0.0295942 0.001" pos="-0.176233 -0.515638 0.538975" quat="0.134541 0.0980417 0.0964418 -0.981318" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0837148 0.0262703 0.001" pos="0.125497 -0.405831 0.694845" quat="0.627028 0.152345 -0.0465825 0.762533" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0956222 0.0388641 0.001" pos="-0.042975 -0.884109 0.471846" quat="0.665172 0.424927 0.0661967 -0.61041" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0782787 0.0247787 0.001" pos="-0.275848 -0.528954 0.438449" quat="0.109884 -0.453243 -0.156113 0.870704" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0470786 0.015 0.001" pos="-0.187528 -0.595077 0.60576" quat="0.412913 0.192892 -0.0371401 0.889335" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0752675 0.028622 0.001" pos="-0.0754817 -0.782025 0.450174" quat="0.399955 0.370355 0.278948 -0.790608" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.10357 0.0389451 0.001" pos="0.0995921 -0.257115 0.72157" quat="0.849505 0.23717 0.034978 0.469966" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0441452 0.0155916 0.001" pos="-0.00433724 -0.297823 0.706744" quat="0.381717 -0.105609 -0.0629114 0.916068" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0621129 0.0249919 0.001" pos="0.220013 -0.364512 0.642903" quat="0.879352 0.429997 -0.129963 -0.157964" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.114964 0.0471234 0.001" pos="0.341232 -0.371093 0.623854" quat="0.981979 -0.141593 0.0989384 0.0766788" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0458932 0.0164998 0.001" pos="0.110951 -0.675655 0.742236" quat="0.435277 -0.037642 -0.627198 -0.644778" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0840625 0.0303601 0.001" pos="0.129807 -0.436737 0.705108" quat="0.272687 -0.641265 0.28748 -0.657096" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0694782 0.022409 0.001" pos="0.220865 -0.630081 0.638796" quat="0.980174 0.0557655 0.175614 0.0728559" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.100048 0.0404841 0.001" pos="0.229413 -0.5764 0.670302" quat="0.928816 0.208539 0.102891 0.288488" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.113102 0.0390313 0.001" pos="-0.151099 -0.591869 0.622469" quat="0.489086 0.0941574 -0.366858 -0.785713" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.105334 0.0446284 0.001" pos="-0.177926 -0.330546 0.695509" quat="0.125205 -0.286881 0.0349774 -0.949105" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0620943 0.0192161 0.001" pos="-0.124166 -0.428336 0.638911" quat="0.0153567 0.329539 0.0496861 0.942709" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0634347 0.0238117 0.001" pos="-0.0920582 -0.414071 0.532185" quat="0.405313 -0.238505 -0.313357 0.825012" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0772295 0.0318751 0.001" pos="0.100646 -0.649899 0.755939" quat="-0.113253 -0.464633 0.264694 -0.837393" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0854317 0.0351497 0.001" pos="-0.116085 -0.743092 0.581569" quat="-0.153823 -0.275956 0.532174 -0.785479" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0580506 0.0206644 0.001" pos="-0.0821637 -0.550897 0.635542" quat="0.741991 0.00574662 -0.25515 -0.619932" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0765329 0.0233979 0.001" pos="-0.142512 -0.801308 0.490457" quat="0.105168 0.244503 0.138905 -0.953868" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.116554 0.0491647 0.001" pos="-0.028602 -0.377302 0.716055" quat="0.82444 -0.138025 -0.393994 -0.382121" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0401499 0.015 0.001" pos="0.162047 -0.316361 0.628524" quat="0.827301 -0.228153 0.0130121 0.513177" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.106078 0.047729 0.001" pos="0.231377 -0.554596 0.710989" quat="0.829194 -0.3836 -0.17556 0.366697" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0878635 0.0391229 0.001" pos="0.12575 -0.341256 0.771416" quat="0.969408 0.0246018 -0.243631 -0.0169296" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0993023 0.0345763 0.001" pos="-0.0892198 -0.805677 0.443983" quat="0.367306 0.32313 0.23389 -0.840219" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.068607 0.0254447 0.001" pos="0.0543982 -0.504746 0.755459" quat="0.0643199 0.140304 0.037436 0.987308" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0827319 0.0288692 0.001" pos="-0.185652 -0.239 0.595175" quat="0.454269 -0.0931812 0.301628 0.833053" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0499477 0.0198431 0.001" pos="-0.238956 -0.621253 0.570388" quat="0.328375 0.0982488 -0.419496 0.840559" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0902559 0.0367894 0.001" pos="0.321597 -0.385164 0.6565" quat="0.996618 0.0231723 0.0725186 0.0309419" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0678674 0.0257265 0.001" pos="-0.0204697 -0.856416 0.490159" quat="0.581836 0.0971017 0.449369 -0.670899" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0823769 0.0363569 0.001" pos="0.175934 -0.307203 0.680365" quat="0.553526 -0.011905 -0.191433 0.810444" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.108313 0.0465632 0.001" pos="0.0150198 -0.506507 0.738953" quat="0.0456199 0.122935 -0.176612 0.975507" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0444441 0.0163238 0.001" pos="-0.14913 -0.502665 0.567675" quat="0.255228 -0.0332256 0.0931968 -0.961805" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.10383 0.0409243 0.001" pos="0.116028 -0.820296 0.580028" quat="0.854269 0.488407 -0.177965 -0.00337817" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.070889 0.0274876 0.001" pos="0.401279 -0.551668 0.505947" quat="0.784932 -0.49578 -0.118481 0.352202" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.101058 0.0372684 0.001" pos="0.119745 -0.246342 0.613531" quat="0.69739 0.034587 0.128842 0.704166" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.115447 0.0485828 0.001" pos="0.191821 -0.527318 0.759319" quat="0.752574 0.0417029 -0.210128 0.622687" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0942404 0.0365529 0.001" pos="-9.80737e-05 -0.236513 0.699748" quat="0.510526 0.276514 0.524257 0.622943" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.101382 0.0346733 0.001" pos="0.275573 -0.688982 0.672335" quat="0.96157 -0.104001 0.192969 -0.165316" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0961936 0.0391894 0.001" pos="0.067674 -0.383738 0.730226" quat="0.415715 -0.107459 -0.281886 0.858006" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.107061 0.0330477 0.001" pos="0.108016 -0.292331 0.75049" quat="0.165882 0.520338 0.00350364 0.837686" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.10234 0.0324489 0.001" pos="0.021119 -0.533395 0.748845" quat="0.0447182 -0.129587 0.288556 -0.947598" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.112024 0.0454566 0.001" pos="0.217141 -0.739693 0.63782" quat="0.767589 -0.473225 0.304586 -0.306744" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.112601 0.0338973 0.001" pos="-0.217339 -0.498131 0.612509" quat="0.493074 0.436488 -0.22762 0.717318" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.069294 0.0225916 0.001" pos="-0.118364 -0.412986 0.516705" quat="0.482468 -0.259087 -0.0226691 0.836412" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0647273 0.0286323 0.001" pos="-0.162537 -0.355433 0.577684" quat="0.22087 0.100969 0.131775 -0.961071" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0815728 0.0361416 0.001" pos="0.118098 -0.320553 0.792475" quat="0.913055 0.341407 -0.200805 0.0972097" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0651295 0.0225846 0.001" pos="0.0910264 -0.37163 0.708637" quat="-0.19476 -0.424174 0.474099 -0.746576" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0925051 0.0282203 0.001" pos="0.0165491 -0.439485 0.77523" quat="0.399577 -0.52758 0.26855 -0.699913" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.104836 0.040799 0.001" pos="0.0844418 -0.247696 0.677341" quat="0.397184 0.310433 0.159252 0.848831" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0880042 0.035956 0.001" pos="0.024355 -0.507019 0.618392" quat="0.833527 -0.377914 -0.239109 -0.324408" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0487507 0.0151226 0.001" pos="0.15069 -0.451328 0.70289" quat="0.583234 -0.537916 -0.562652 0.232179" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0435069 0.0155098 0.001" pos="0.223039 -0.338563 0.623803" quat="0.78234 -0.108834 0.0702043 0.609238" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0452626 0.0197288 0.001" pos="0.212089 -0.504632 0.724283" quat="0.983494 0.172792 -0.0344249 -0.0411991" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0658757 0.0246593 0.001" pos="0.0716808 -0.384274 0.777198" quat="0.636818 -0.566038 -0.0636979 -0.519621" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0892238 0.0294416 0.001" pos="-0.0361228 -0.258697 0.729139" quat="0.390868 -0.23445 -0.344166 0.820857" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0764702 0.0234986 0.001" pos="0.12246 -0.417723 0.75082" quat="0.559616 0.155348 -0.0627272 0.811642" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0765222 0.0262326 0.001" pos="0.0913406 -0.670582 0.735693" quat="0.217965 -0.43732 -0.0931989 -0.8675" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.109156 0.0353456 0.001" pos="0.306913 -0.291502 0.633526" quat="0.888787 0.185631 0.255196 0.332376" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.106471 0.0373408 0.001" pos="-0.0148272 -0.559782 0.666521" quat="0.884232 -0.161642 -0.197036 -0.391386" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0538051 0.0199108 0.001" pos="0.178504 -0.39859 0.642217" quat="0.95227 -0.0502879 -0.0949037 -0.285737" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0925601 0.0289513 0.001" pos="0.114032 -0.24442 0.649282" quat="0.496489 -0.397296 -0.461271 0.618775" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0863646 0.0283132 0.001" pos="-0.0913856 -0.85478 0.456033" quat="0.579615 0.243937 0.434487 -0.644796" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0720716 0.0264958 0.001" pos="-0.0736895 -0.485237 0.650594" quat="0.70043 -0.392564 -0.46797 -0.369181" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.110097 0.0486863 0.001" pos="-0.185723 -0.415241 0.510234" quat="0.306468 -0.191593 0.0763395 0.929269" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.083928 0.0294685 0.001" pos="0.0214279 -0.843799 0.48748" quat="0.84574 0.266596 0.128084 -0.444122" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0566064 0.0230929 0.001" pos="0.327572 -0.547896 0.466982" quat="0.82442 -0.224672 0.435755 0.282792" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0932359 0.0320801 0.001" pos="0.246972 -0.459312 0.700911" quat="0.394433 0.485634 0.18182 0.758633" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0743847 0.0319068 0.001" pos="-0.201904 -0.280449 0.591757" quat="0.216458 -0.221071 0.218755 0.92543" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.109233 0.0444453 0.001" pos="0.104008 -0.819944 0.615961" quat="0.939194 -0.132216 -0.288748 -0.130604" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0461589 0.0187146 0.001" pos="0.0783658 -0.756798 0.699001" quat="0.372134 0.00483591 0.124353 -0.919798" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0809499 0.0345224 0.001" pos="0.245164 -0.59686 0.678293" quat="0.776686 0.556803 0.252819 0.151036" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.107316 0.0460139 0.001" pos="0.182282 -0.462962 0.694178" quat="0.824879 -0.112045 -0.192194 -0.519695" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0601243 0.0234638 0.001" pos="-0.0636423 -0.54113 0.612441" quat="0.769736 0.167423 -0.532021 -0.310531" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0539097 0.0191042 0.001" pos="0.288933 -0.344141 0.677491" quat="0.715038 0.290643 0.0927385 0.629005" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.040123 0.0157773 0.001" pos="-0.0472581 -0.821849 0.574753" quat="0.76428 -0.2346 -0.312587 -0.51296" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0466665 0.0183262 0.001" pos="0.301693 -0.357124 0.647861" quat="0.749463 -0.422289 -0.15899 0.484459" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0990948 0.0362041 0.001" pos="-0.0709452 -0.68796 0.649357" quat="0.924116 -0.0531905 -0.291895 -0.240787" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0639902 0.0194564 0.001" pos="0.0766403 -0.468294 0.696555" quat="0.214658 0.208373 -0.0542031 0.952662" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0636132 0.0245847 0.001" pos="0.176178 -0.527119 0.762438" quat="0.855073 -0.111882 -0.221347 -0.455344" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.120573 0.05 0.001" pos="0.0946224 -0.228778 0.589168" quat="0.604026 0.16943 0.315046 0.712175" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0594533 0.0211747 0.001" pos="0.338245 -0.391454 0.623199" quat="0.868283 -0.384116 0.21014 0.233197" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.118463 0.0362596 0.001" pos="-0.0773254 -0.257379 0.72355" quat="0.291255 -0.0264421 0.0693757 0.95376" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.077833 0.0311531 0.001" pos="-0.25829 -0.61441 0.471838" quat="-0.0910646 -0.439861 -0.308716 0.838405" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.114736 0.0422538 0.001" pos="0.167755 -0.274073 0.71399" quat="0.518449 0.130867 0.00157004 0.845034" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0829065 0.0263231 0.001" pos="0.244158 -0.621557 0.693895" quat="0.987305 -0.0665378 0.073926 0.123837" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0979401 0.037189 0.001" pos="0.0418553 -0.520029 0.585116" quat="0.950356 0.120697 -0.265275 -0.109016" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.108176 0.0398645 0.001" pos="0.265012 -0.314862 0.736382" quat="0.574852 0.373374 -0.0784902 0.723862" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0496751 0.0205909 0.001" pos="-0.230732 -0.572456 0.558029" quat="0.470957 -0.0630827 -0.346625 0.808747" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.115576 0.0457254 0.001" pos="-0.218473 -0.487677 0.610431" quat="0.634175 0.188604 -0.462998 0.589817" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0869582 0.0269592 0.001" pos="0.00258963 -0.864621 0.466323" quat="0.493401 0.496052 0.0590429 -0.712041" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.105025 0.033831 0.001" pos="0.0256173 -0.781173 0.69822" quat="0.316197 0.0159203 -0.0427633 -0.947595" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0403532 0.015 0.001" pos="0.0692926 -0.702246 0.699834" quat="0.160575 -0.17618 -0.23254 -0.942922" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0969815 0.0301034 0.001" pos="0.0186751 -0.441562 0.793368" quat="0.591085 -0.326601 -0.0248619 -0.737111" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.056203 0.0203687 0.001" pos="-0.236878 -0.684322 0.519597" quat="0.3273 0.422708 -0.391437 -0.748979" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0533453 0.0169169 0.001" pos="-0.0124823 -0.274685 0.736878" quat="0.415694 -0.0691288 0.0369299 0.906121" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0750443 0.0280724 0.001" pos="0.248361 -0.469606 0.709545" quat="0.541691 -0.443104 -0.137943 -0.700857" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.078897 0.0292255 0.001" pos="0.262149 -0.464606 0.721675" quat="0.728148 -0.424619 0.0361802 -0.536833" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.12376 0.0486296 0.001" pos="0.188367 -0.364978 0.738505" quat="0.561597 0.286066 -0.511619 0.58397" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.126864 -0.314571 0.3" quat="0.964147 0 0 -0.265368" material="board"/>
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
    <body name="avocado" pos="-0.0168641 -0.354571 0.534066" quat="0.994796 -0.0825292 -0.0597486 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0210657 0.0210657 0.0297633" pos="0 0 -0.00351827" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0182058 0.0182058 0.0286548" pos="0 0 0.00462676" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0312815 -0.000309072 -0.000665643 0.0495233" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000309072 -0.000665643 0.0495233 -0.00123629 -0.00266257 0.067765" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00123629 -0.00266257 0.067765 -0.00278165 -0.00599079 0.0860067" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0509082 -0.005694 0.551472" xyaxes="-0.9878 -0.15573 0 0.0153475 -0.0973494 0.995132" fovy="69.4"/>
  </worldbody>
</mujoco>
