<mujoco model="hard-v2-031">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.295787" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.295787 0.131379 -0.523779 0.488048" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.131379 -0.523779 0.488048 0.150918 -0.501435 0.634975" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.150918 -0.501435 0.634975 0.150778 -0.521995 0.734795" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.150918 -0.501435 0.634975 0.187301 -0.458605 0.709317" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.150918 -0.501435 0.634975 0.213974 -0.493546 0.727633" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.131379 -0.523779 0.488048 0.22944 -0.594173 0.598209" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.22944 -0.594173 0.598209 0.301778 -0.686516 0.655085" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="0.22944 -0.594173 0.598209 0.324669 -0.63381 0.640388" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.295787 -0.0283271 -0.480967 0.444634" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.0283271 -0.480967 0.444634 -0.0800413 -0.396612 0.491894" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.0800413 -0.396612 0.491894 -0.134232 -0.331388 0.494775" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.0800413 -0.396612 0.491894 -0.089809 -0.339821 0.55468" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.0283271 -0.480967 0.444634 -7.15111e-05 -0.439847 0.52876" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-7.15111e-05 -0.439847 0.52876 -0.00601627 -0.376537 0.568334" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-7.15111e-05 -0.439847 0.52876 0.043754 -0.398825 0.567281" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="-0.0283271 -0.480967 0.444634 -0.0331745 -0.415226 0.521524" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.0331745 -0.415226 0.521524 -0.0613942 -0.37102 0.564901" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.0331745 -0.415226 0.521524 -0.064625 -0.355842 0.552768" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.0331745 -0.415226 0.521524 -0.0335197 -0.399425 0.586106" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.295787 -0.000802236 -0.571756 0.433103" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="-0.000802236 -0.571756 0.433103 -0.0850181 -0.575165 0.511128" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.006" fromto="-0.0850181 -0.575165 0.511128 -0.122861 -0.546621 0.586069" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="-0.0850181 -0.575165 0.511128 -0.124917 -0.602052 0.589204" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00848528" fromto="-0.000802236 -0.571756 0.433103 -0.0646715 -0.608336 0.499011" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.0646715 -0.608336 0.499011 -0.108868 -0.647467 0.523239" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.0646715 -0.608336 0.499011 -0.0947287 -0.668862 0.535362" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.0646715 -0.608336 0.499011 -0.101803 -0.657547 0.516572" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.003" fromto="0.01 -0.5 0.295787 0.0313117 -0.367323 0.697626" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0657213 0.0281165 0.001" pos="-0.0846176 -0.72021 0.548464" quat="0.774904 -0.223018 -0.0316642 -0.59058" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0990209 0.0441587 0.001" pos="0.283276 -0.409675 0.700263" quat="0.879134 0.224756 0.198624 0.370348" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.11594 0.0365154 0.001" pos="-0.143842 -0.238054 0.581995" quat="0.656423 0.147086 -0.363894 0.644248" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0516161 0.0199328 0.001" pos="0.292176 -0.679546 0.60534" quat="0.756912 -0.0931366 0.231415 -0.604034" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0825893 0.0312398 0.001" pos="-0.0880154 -0.621597 0.625857" quat="0.731782 -0.240073 -0.330725 -0.545417" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0676193 0.0275592 0.001" pos="0.23023 -0.570593 0.746468" quat="0.772211 -0.150647 -0.0671634 -0.613584" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.120615 0.05 0.001" pos="0.406828 -0.717495 0.575109" quat="0.921004 -0.197643 0.331502 -0.0528739" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.083297 0.0261068 0.001" pos="0.0835193 -0.589008 0.724264" quat="0.368821 -0.147344 0.228722 -0.88879" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.040558 0.015 0.001" pos="-0.109378 -0.49354 0.587436" quat="0.780288 0.0281179 -0.0229806 0.624365" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.119009 0.05 0.001" pos="0.31679 -0.492705 0.714644" quat="0.900973 -0.413981 0.035359 -0.124965" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.078654 0.0300279 0.001" pos="0.2747 -0.564738 0.723741" quat="0.907395 -0.0289757 0.0362345 -0.417711" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0558354 0.0244613 0.001" pos="-0.0478804 -0.292737 0.528485" quat="0.870734 -0.165202 0.0475136 0.46073" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0877017 0.0356525 0.001" pos="0.356177 -0.629353 0.588027" quat="0.986104 -0.000445912 0.16557 0.0136" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0773975 0.0291581 0.001" pos="0.134638 -0.392638 0.679612" quat="0.548913 0.00202972 -0.0252956 0.835494" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.112141 0.0436266 0.001" pos="-0.204332 -0.656991 0.511085" quat="0.24216 0.219417 -0.218301 -0.919543" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0882378 0.0297804 0.001" pos="-0.160396 -0.299351 0.401482" quat="0.356444 -0.486563 0.219414 0.766852" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0512334 0.0215905 0.001" pos="-0.101073 -0.661672 0.581357" quat="0.537769 -0.45537 -0.363219 -0.60952" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.100448 0.0422051 0.001" pos="-0.127401 -0.258287 0.567813" quat="0.627676 0.28234 -0.19429 0.698969" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0876609 0.0378403 0.001" pos="-0.215822 -0.523007 0.55347" quat="0.158487 -0.0973223 0.26222 0.946916" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0605405 0.02491 0.001" pos="0.333084 -0.668887 0.579135" quat="0.849128 0.0223952 0.381346 -0.364767" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0449059 0.015 0.001" pos="-0.144288 -0.346544 0.535102" quat="0.122285 -0.0163393 -0.367585 0.92177" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0487595 0.0188707 0.001" pos="-0.0326634 -0.317154 0.565783" quat="0.879892 -0.412375 -0.191757 0.137715" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0788015 0.0348925 0.001" pos="0.123505 -0.607952 0.720774" quat="0.517511 -0.294401 0.366294 -0.71508" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0750105 0.0331648 0.001" pos="-0.221855 -0.338839 0.513978" quat="-0.00624858 -0.115016 0.409035 -0.90522" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0807086 0.0249856 0.001" pos="0.175602 -0.369816 0.682979" quat="0.673945 -0.0820141 0.0481501 0.732634" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.111684 0.0459673 0.001" pos="-0.0543462 -0.277718 0.487517" quat="0.638296 -0.270895 0.0605598 0.718002" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0577772 0.0192246 0.001" pos="-0.137028 -0.354572 0.545511" quat="0.0157235 -0.0481844 0.141559 0.988631" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0770929 0.0320954 0.001" pos="-0.101893 -0.671981 0.595647" quat="0.429485 -0.493176 -0.265098 -0.70855" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0895587 0.0369047 0.001" pos="0.240661 -0.69988 0.718957" quat="0.581329 -0.0697125 -0.649994 -0.484464" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0738001 0.0251186 0.001" pos="-0.038685 -0.281507 0.511695" quat="0.730824 -0.334595 0.0448456 0.593237" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.120307 0.0435174 0.001" pos="0.19841 -0.328472 0.673965" quat="0.713475 -0.178893 0.0132694 0.677329" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0715289 0.0308255 0.001" pos="-0.0317563 -0.291833 0.54651" quat="0.775592 -0.26404 -0.0572052 0.570498" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.088024 0.0318064 0.001" pos="-0.0411811 -0.752466 0.512799" quat="0.842305 0.209423 -0.00287547 -0.496645" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0924684 0.0414444 0.001" pos="0.188671 -0.424691 0.740428" quat="0.768506 0.292273 -0.0726033 0.564539" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0715168 0.0232662 0.001" pos="0.135782 -0.465289 0.7785" quat="0.054964 -0.446363 -0.0234063 -0.892855" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0498739 0.0204851 0.001" pos="-0.124231 -0.36498 0.549944" quat="-0.0207023 -0.123584 -0.518381 0.845919" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0455029 0.0165656 0.001" pos="0.217463 -0.543185 0.670218" quat="0.830484 -0.378131 0.196923 -0.358518" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.118473 0.05 0.001" pos="0.0246609 -0.492426 0.728229" quat="0.0722264 0.148669 0.0322978 0.985717" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0956063 0.0305987 0.001" pos="-0.222847 -0.609273 0.545891" quat="0.0965569 0.0927342 0.333499 -0.933196" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.118198 0.0383992 0.001" pos="-0.11525 -0.253032 0.394086" quat="0.656006 -0.338469 0.25094 0.626198" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.106084 0.0366809 0.001" pos="-0.206464 -0.645922 0.540889" quat="0.0589971 0.0362135 -0.582984 0.809529" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.122057 0.05 0.001" pos="0.413324 -0.633192 0.692054" quat="0.889587 0.397596 -0.0989456 0.201896" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0567871 0.0239613 0.001" pos="-0.121858 -0.285039 0.443765" quat="0.715438 -0.233737 0.304399 0.58383" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0812089 0.0327009 0.001" pos="0.27529 -0.494819 0.723555" quat="0.940934 0.268181 -0.12546 -0.164263" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0885538 0.0286806 0.001" pos="-0.184643 -0.47991 0.542354" quat="0.399177 0.108219 0.569381 0.710459" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.113366 0.0404751 0.001" pos="0.420848 -0.614899 0.557503" quat="0.727108 0.588168 0.317927 -0.155866" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0631952 0.028294 0.001" pos="-0.177135 -0.615855 0.516173" quat="0.174784 -0.0416909 -0.0733159 0.980988" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0498279 0.019167 0.001" pos="0.353292 -0.668078 0.689672" quat="0.947497 -0.0212289 -0.285468 0.142501" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.121032 0.0483141 0.001" pos="0.39051 -0.554241 0.72051" quat="0.761839 0.443292 -0.145357 0.449404" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0568711 0.0236418 0.001" pos="-0.155907 -0.630351 0.492065" quat="0.0743832 -0.107096 0.22346 0.965952" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.068721 0.0256702 0.001" pos="-0.0989584 -0.476553 0.549069" quat="0.726134 -0.0964946 -0.0751502 0.676587" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.113487 0.0456381 0.001" pos="0.103691 -0.405949 0.739317" quat="0.4718 0.306403 0.069475 0.823829" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0770422 0.0234444 0.001" pos="0.261341 -0.691699 0.722218" quat="0.300706 -0.553428 -0.0992766 -0.770349" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.121587 0.0454436 0.001" pos="0.133758 -0.401239 0.767605" quat="0.452236 0.328928 -0.0682054 0.826219" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0564344 0.0171958 0.001" pos="-0.0596319 -0.306182 0.498233" quat="0.819135 -0.0794675 0.16333 0.544083" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.08077 0.0347801 0.001" pos="-0.0791258 -0.552208 0.651" quat="0.7213 0.429605 -0.254165 0.480173" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0522614 0.015718 0.001" pos="-0.140835 -0.301382 0.535284" quat="0.272328 -0.212025 -0.218264 0.912822" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0489125 0.0196199 0.001" pos="-0.186665 -0.586953 0.582578" quat="0.127584 -0.0254687 0.213037 0.968343" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.10013 0.0439583 0.001" pos="0.0427563 -0.492066 0.723295" quat="0.121051 0.126259 -0.213661 0.961121" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0814149 0.0330391 0.001" pos="-0.154436 -0.268126 0.564672" quat="0.619831 0.105054 -0.481269 0.610863" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0428762 0.0150406 0.001" pos="-0.125433 -0.359438 0.595071" quat="0.336998 -0.277826 -0.398964 -0.806271" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0956318 0.0336864 0.001" pos="-0.167079 -0.277425 0.512366" quat="0.359536 -0.124386 0.106111 0.918696" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0580292 0.0176646 0.001" pos="-0.091858 -0.362922 0.566287" quat="0.314643 -0.0243067 -0.229291 0.920779" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.111503 0.038856 0.001" pos="-0.0412641 -0.470594 0.645775" quat="0.898 0.126911 -0.211279 0.364486" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0682587 0.0269308 0.001" pos="0.22344 -0.572344 0.723717" quat="0.789116 -0.174214 -0.0193837 -0.588701" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0850455 0.0363546 0.001" pos="-0.208006 -0.617965 0.542007" quat="0.163211 0.0716214 0.419476 -0.890097" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0673844 0.0217519 0.001" pos="-0.112631 -0.666851 0.615753" quat="-0.0240834 0.625117 0.0495178 0.778586" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0928422 0.0372741 0.001" pos="0.296407 -0.676315 0.749914" quat="0.710744 -0.203555 -0.628427 -0.241842" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.124654 0.0482565 0.001" pos="-0.0841911 -0.413332 0.601628" quat="0.768132 0.220051 0.097457 0.593341" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0939948 0.0289824 0.001" pos="-0.111392 -0.709502 0.591297" quat="0.674886 0.318529 -0.307639 -0.590277" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0707613 0.0239482 0.001" pos="0.106582 -0.430329 0.693046" quat="0.362316 0.181273 -0.0410962 0.913334" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.109886 0.0388711 0.001" pos="0.203672 -0.634922 0.7416" quat="0.83637 -0.1107 0.038304 -0.535503" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0459482 0.016236 0.001" pos="-0.114214 -0.675958 0.573331" quat="0.487293 -0.400916 -0.417765 -0.65367" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0542242 0.0199795 0.001" pos="0.363531 -0.666991 0.679524" quat="0.963868 -0.130376 -0.199281 0.119364" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0683726 0.028363 0.001" pos="0.15342 -0.460961 0.76447" quat="0.315544 0.375267 -0.164424 0.855904" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0685394 0.0274443 0.001" pos="0.356603 -0.716308 0.599538" quat="0.907691 0.0651006 0.350378 -0.22157" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.114444 0.043414 0.001" pos="-0.0148952 -0.246064 0.50553" quat="0.695029 -0.457193 -0.0968755 0.546374" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.119189 0.0401622 0.001" pos="0.340367 -0.758399 0.553757" quat="0.821491 -0.0172159 0.437251 -0.365607" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0984124 0.0332048 0.001" pos="0.167894 -0.627856 0.708774" quat="0.754195 0.0803941 -0.0922541 -0.645148" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.061521 0.0204219 0.001" pos="-0.152246 -0.649902 0.575498" quat="-0.0674203 0.3098 0.430104 0.845275" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.077918 0.0343204 0.001" pos="0.275278 -0.473143 0.662616" quat="0.969489 0.119942 0.185453 0.106355" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.100964 0.0414236 0.001" pos="-0.147416 -0.705692 0.445895" quat="0.38552 0.27232 0.245502 -0.846726" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0905385 0.0356296 0.001" pos="0.355151 -0.713991 0.581865" quat="0.675732 0.456474 0.00584624 -0.578777" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0565466 0.025354 0.001" pos="-0.162012 -0.4953 0.558892" quat="0.418258 -0.169671 -0.0151817 0.892211" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.091342 0.0335851 0.001" pos="0.056707 -0.568721 0.751405" quat="0.227464 -0.0771703 -0.0140499 -0.970622" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0711655 0.0264163 0.001" pos="-0.079446 -0.375764 0.533196" quat="0.174045 -0.154595 -0.378234 0.895962" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0700399 0.0213642 0.001" pos="0.182037 -0.452331 0.772234" quat="0.821787 0.0919434 -0.209474 0.521856" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0899423 0.0279532 0.001" pos="-0.0146608 -0.490226 0.632259" quat="0.748542 -0.171477 -0.18714 -0.612584" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0925928 0.0361856 0.001" pos="-0.131347 -0.398187 0.605315" quat="-0.026821 -0.341555 0.24625 -0.906632" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0842682 0.0317738 0.001" pos="-0.0318008 -0.715684 0.590009" quat="0.894038 -0.0316321 -0.319341 -0.312596" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.106346 0.0343141 0.001" pos="-0.0483929 -0.67872 0.634608" quat="0.805134 0.00926602 -0.573634 -0.150389" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0505693 0.0183767 0.001" pos="0.0583333 -0.42623 0.620075" quat="0.796205 0.158556 -0.576698 -0.0913087" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0422317 0.0189885 0.001" pos="0.205398 -0.525151 0.701182" quat="0.946985 -0.282557 -0.0692881 -0.136308" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0992455 0.0405643 0.001" pos="-0.201125 -0.650947 0.560446" quat="0.098624 0.0967291 -0.421231 0.896371" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0609496 0.0204626 0.001" pos="-0.0335971 -0.295662 0.522388" quat="0.816258 0.152735 0.313377 0.46064" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.121506 0.0447096 0.001" pos="0.0209755 -0.554027 0.76235" quat="0.0840089 -0.132279 0.286747 -0.945104" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0417467 0.0175964 0.001" pos="-0.135448 -0.673885 0.473895" quat="0.30198 0.335204 0.320792 -0.83279" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.124124 0.0468267 0.001" pos="0.000793215 -0.243556 0.510775" quat="0.825508 -0.206131 0.0385599 0.523984" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0506184 0.0214309 0.001" pos="-0.0632936 -0.528922 0.596318" quat="0.904925 0.170788 -0.263741 0.287023" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.100524 0.0309032 0.001" pos="-0.149167 -0.648858 0.615117" quat="0.538113 -0.183326 -0.192918 -0.799756" material="leaf"/>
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
    <geom name="spare_186" type="sphere" size="0.001" pos="236 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_187" type="sphere" size="0.001" pos="237 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_188" type="sphere" size="0.001" pos="238 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_189" type="sphere" size="0.001" pos="239 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_190" type="sphere" size="0.001" pos="240 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_191" type="sphere" size="0.001" pos="241 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_192" type="sphere" size="0.001" pos="242 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="0.0149327 -0.364351 0.575863" quat="0.999756 0.00477751 0.0215655 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.018869 0.018869 0.0262865" pos="0 0 -0.00483925" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0151015 0.0151015 0.0247618" pos="0 0 0.00636395" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0291257 0.00123474 -0.00020049 0.0602099" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00123474 -0.00020049 0.0602099 0.00493896 -0.000801959 0.0912942" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00493896 -0.000801959 0.0912942 0.0111127 -0.00180441 0.122378" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0141125 -0.0209953 0.542806" xyaxes="-0.999637 0.0269366 0 0.00434386 0.161204 0.986912" fovy="69.4"/>
  </worldbody>
</mujoco>
