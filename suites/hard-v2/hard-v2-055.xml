<mujoco model="hard-v2-055">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.302362" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.302362 -0.0883053 -0.472315 0.490244" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0883053 -0.472315 0.490244 -0.122329 -0.379913 0.614206" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.122329 -0.379913 0.614206 -0.162681 -0.34911 0.699084" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.122329 -0.379913 0.614206 -0.115845 -0.282688 0.68764" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.122329 -0.379913 0.614206 -0.11678 -0.320564 0.697246" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.0883053 -0.472315 0.490244 -0.164852 -0.372244 0.571099" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.164852 -0.372244 0.571099 -0.220909 -0.346501 0.66328" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.164852 -0.372244 0.571099 -0.189959 -0.341724 0.653591" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0883053 -0.472315 0.490244 -0.157691 -0.476324 0.634186" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.157691 -0.476324 0.634186 -0.209943 -0.412101 0.709029" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.157691 -0.476324 0.634186 -0.251036 -0.478457 0.688411" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.302362 -0.0474533 -0.621757 0.490898" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.0474533 -0.621757 0.490898 -0.115843 -0.75069 0.536639" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="-0.115843 -0.75069 0.536639 -0.131812 -0.849922 0.531841" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.115843 -0.75069 0.536639 -0.169789 -0.843676 0.53631" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.115843 -0.75069 0.536639 -0.164759 -0.859752 0.533593" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="-0.0474533 -0.621757 0.490898 -0.0820113 -0.785047 0.544895" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.0820113 -0.785047 0.544895 -0.129689 -0.860482 0.646249" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.0820113 -0.785047 0.544895 -0.157268 -0.872536 0.592914" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="-0.0474533 -0.621757 0.490898 -0.149435 -0.666078 0.630297" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.149435 -0.666078 0.630297 -0.250013 -0.699475 0.677477" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.149435 -0.666078 0.630297 -0.19433 -0.756763 0.730434" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.012" fromto="0.01 -0.5 0.302362 0.0786099 -0.520847 0.514615" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00848528" fromto="0.0786099 -0.520847 0.514615 0.199393 -0.549148 0.638149" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.199393 -0.549148 0.638149 0.279774 -0.507562 0.719437" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.199393 -0.549148 0.638149 0.292185 -0.526278 0.681818" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.199393 -0.549148 0.638149 0.304623 -0.559617 0.67536" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00848528" fromto="0.0786099 -0.520847 0.514615 0.188568 -0.497658 0.593205" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.006" fromto="0.188568 -0.497658 0.593205 0.281534 -0.506334 0.642823" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.006" fromto="0.188568 -0.497658 0.593205 0.289848 -0.482154 0.614759" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.012" fromto="0.01 -0.5 0.302362 0.0396535 -0.438123 0.506494" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00848528" fromto="0.0396535 -0.438123 0.506494 0.00157372 -0.387664 0.655581" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.006" fromto="0.00157372 -0.387664 0.655581 -0.0341718 -0.327878 0.728488" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.006" fromto="0.00157372 -0.387664 0.655581 0.00379011 -0.384281 0.759932" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00848528" fromto="0.0396535 -0.438123 0.506494 0.0193648 -0.301848 0.59783" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.006" fromto="0.0193648 -0.301848 0.59783 0.0415522 -0.236078 0.624475" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.006" fromto="0.0193648 -0.301848 0.59783 -0.0137133 -0.235274 0.617093" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.003" fromto="0.0193648 -0.301848 0.59783 -0.00728185 -0.343435 0.60273" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.118486 0.043065 0.001" pos="-0.018932 -0.152112 0.512808" quat="0.693115 0.00665799 0.567837 0.443969" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0944922 0.0337391 0.001" pos="-0.0286282 -0.239674 0.648741" quat="0.904841 -0.290502 0.0363911 0.309108" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0650094 0.025507 0.001" pos="-0.146795 -0.365239 0.706614" quat="0.207455 -0.542769 -0.208032 -0.786821" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0494563 0.0180397 0.001" pos="0.289435 -0.565145 0.606468" quat="0.899315 0.0267632 0.423027 -0.107539" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.1224 0.0393991 0.001" pos="-0.329235 -0.743716 0.737854" quat="0.0312764 0.0437995 0.088811 0.994593" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0480596 0.0172026 0.001" pos="-0.297331 -0.687218 0.637637" quat="0.155458 -0.317247 0.146429 0.923984" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0694773 0.0303959 0.001" pos="-0.162282 -0.886723 0.673931" quat="0.41238 -0.535574 -0.323806 -0.662007" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.100139 0.0311334 0.001" pos="-0.113914 -0.941505 0.528342" quat="0.668003 0.535831 -0.290548 -0.426895" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.122747 0.0412475 0.001" pos="-0.081034 -0.92159 0.511742" quat="0.857642 0.0157633 0.0953118 -0.505091" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0628004 0.0216349 0.001" pos="0.291068 -0.575997 0.667159" quat="0.78065 0.0278643 -0.254149 -0.570278" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0598556 0.0220629 0.001" pos="0.284662 -0.548538 0.702392" quat="0.716812 -0.169128 -0.452473 -0.502837" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0480589 0.015 0.001" pos="-0.18301 -0.812508 0.490738" quat="-0.0538033 0.387948 -0.314565 -0.864668" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0647443 0.0234182 0.001" pos="-0.166951 -0.399885 0.698701" quat="0.790314 0.044859 -0.454469 -0.408471" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.118828 0.0469693 0.001" pos="-0.177457 -0.825766 0.615124" quat="0.414487 0.545491 -0.323615 -0.652621" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.111049 0.0351559 0.001" pos="-0.0912159 -0.920398 0.53192" quat="0.83966 -0.161967 0.118667 -0.504634" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0896963 0.0288198 0.001" pos="0.331608 -0.468093 0.707001" quat="0.832998 -0.155387 -0.530795 -0.0149862" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0444972 0.015 0.001" pos="0.293283 -0.511421 0.691727" quat="0.780903 0.331831 -0.0978686 0.520096" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0877598 0.031593 0.001" pos="-0.276894 -0.731237 0.67677" quat="0.0653216 0.0520691 0.0891057 -0.992513" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0550326 0.0247042 0.001" pos="-0.145495 -0.899205 0.591419" quat="0.426362 0.351463 -0.163607 -0.817265" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0694263 0.0309313 0.001" pos="-0.0226824 -0.196249 0.546324" quat="0.473815 -0.442876 0.155943 0.745011" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0651043 0.0290147 0.001" pos="-0.114028 -0.910134 0.516821" quat="0.865485 -0.16841 0.206333 -0.424265" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.123665 0.0479868 0.001" pos="-0.269919 -0.830632 0.544834" quat="0.0918469 -0.111856 0.201754 0.968684" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.116134 0.0437101 0.001" pos="-0.115295 -0.22952 0.714277" quat="0.770481 -0.278341 -0.281734 0.499511" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.050397 0.0178381 0.001" pos="-0.158905 -0.888275 0.655947" quat="0.391002 -0.57554 -0.243257 -0.675793" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0659895 0.0244873 0.001" pos="-0.259771 -0.348273 0.61374" quat="0.0337908 -0.0352803 -0.21527 0.975332" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0968876 0.042613 0.001" pos="-0.272505 -0.80781 0.660853" quat="0.624432 -0.0978313 0.234682 -0.738538" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0726337 0.0279275 0.001" pos="-0.185378 -0.434486 0.65139" quat="0.66134 0.203626 -0.584567 -0.423613" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0421751 0.0184228 0.001" pos="0.296453 -0.483013 0.718952" quat="0.718383 -0.145753 -0.536799 0.417766" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.124628 0.039863 0.001" pos="0.227894 -0.474733 0.844843" quat="0.19606 0.525148 -0.083732 0.823874" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0680466 0.0305032 0.001" pos="0.313143 -0.582512 0.636255" quat="0.736589 -0.389965 0.297193 -0.465875" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0829451 0.0322247 0.001" pos="0.0261048 -0.25411 0.726928" quat="0.770157 0.443542 0.200511 0.412219" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0924391 0.0284918 0.001" pos="-0.150121 -0.245833 0.632397" quat="0.570519 -0.170703 0.0319801 0.802712" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.043978 0.0155956 0.001" pos="-0.214878 -0.337761 0.677829" quat="0.077652 -0.152746 -0.292173 0.94089" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0990663 0.042561 0.001" pos="-0.220943 -0.322651 0.733215" quat="0.0534335 0.20981 -0.113897 0.969614" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.1126 0.0379265 0.001" pos="-0.125839 -0.307521 0.80867" quat="0.210534 -0.646686 -0.123901 -0.722579" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0425601 0.0151683 0.001" pos="-0.163638 -0.847783 0.633498" quat="0.27407 0.46231 -0.374624 0.755521" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.117044 0.05 0.001" pos="0.333682 -0.67786 0.708479" quat="0.727073 -0.359663 0.0900335 -0.577842" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.105016 0.0427492 0.001" pos="-0.0722412 -0.412648 0.733892" quat="0.834507 0.254603 -0.484479 -0.0636835" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0630135 0.0248966 0.001" pos="0.117831 -0.227686 0.638518" quat="0.990839 0.0843861 -0.0855895 0.0615724" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0585345 0.0199931 0.001" pos="-0.240878 -0.361193 0.667817" quat="0.376918 -0.365611 -0.125865 0.841676" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0736364 0.0313475 0.001" pos="0.00756173 -0.471328 0.722987" quat="0.564881 -0.457751 0.268349 -0.631951" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.119357 0.0376968 0.001" pos="-0.166831 -0.317101 0.710124" quat="0.0548483 -0.0575373 0.228015 0.970407" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0554198 0.0203179 0.001" pos="-0.0491199 -0.308579 0.702941" quat="0.989781 0.0540629 -0.0676821 0.113265" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0776431 0.0328348 0.001" pos="-0.130544 -0.265009 0.700179" quat="0.750304 -0.290287 -0.283353 0.522005" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0905769 0.0354406 0.001" pos="-0.215846 -0.323344 0.7123" quat="0.0485683 0.18909 0.0912481 0.976504" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0682686 0.0278935 0.001" pos="-0.287225 -0.419811 0.686335" quat="0.0364955 0.0941495 0.220527 -0.97014" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0656081 0.0205373 0.001" pos="-0.225934 -0.833412 0.513196" quat="0.0330912 0.142464 -0.178847 -0.972945" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.115171 0.0449227 0.001" pos="-0.233996 -0.274478 0.696164" quat="0.229732 -0.0297627 -0.353386 0.906342" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0673319 0.0295367 0.001" pos="-0.224773 -0.843898 0.494199" quat="-0.0848107 0.244514 -0.514813 -0.817305" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.106274 0.0338959 0.001" pos="-0.342973 -0.633217 0.636543" quat="0.217331 -0.263631 -0.302733 0.88973" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0489725 0.0215353 0.001" pos="-0.207041 -0.351898 0.68759" quat="0.656012 -0.30385 -0.0632346 0.687986" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.119335 0.0487949 0.001" pos="-0.220005 -0.769593 0.609399" quat="0.153483 0.195403 -0.0179848 0.968472" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.108736 0.0384726 0.001" pos="0.33358 -0.366922 0.603808" quat="0.749265 0.339582 0.282656 0.493347" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0835107 0.0272256 0.001" pos="-0.000316463 -0.22448 0.697869" quat="0.353798 0.457119 -0.184079 0.794975" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.111048 0.0401625 0.001" pos="-0.18081 -0.37098 0.793405" quat="0.0575196 -0.492647 0.3113 -0.810606" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0581993 0.0220944 0.001" pos="-0.110674 -0.307189 0.721627" quat="0.891599 0.168332 -0.176012 0.381753" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.11541 0.0459304 0.001" pos="0.227381 -0.399428 0.745313" quat="0.50222 0.343857 0.186776 0.771137" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.10983 0.0466561 0.001" pos="-0.0394275 -0.168969 0.687137" quat="0.324861 0.275708 -0.0269995 0.90428" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0676796 0.0214848 0.001" pos="-0.161223 -0.288151 0.637774" quat="0.817015 -0.00382554 -0.203041 0.539673" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0407283 0.0153092 0.001" pos="-0.124801 -0.842793 0.504926" quat="0.772014 0.29902 0.158015 -0.538157" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.117041 0.0483259 0.001" pos="-0.132009 -0.28303 0.660227" quat="0.29776 -0.088494 0.383332 0.869807" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0921817 0.0321509 0.001" pos="-0.188084 -0.775736 0.687896" quat="0.681959 0.104839 -0.381066 -0.61541" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0530161 0.0235582 0.001" pos="0.279483 -0.46588 0.664607" quat="0.824013 0.157386 0.320471 0.439922" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0513067 0.0199466 0.001" pos="-0.245877 -0.538985 0.684763" quat="0.538407 -0.202453 0.130298 -0.80756" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0713124 0.0269641 0.001" pos="-0.188456 -0.899429 0.574154" quat="0.244882 -0.334514 0.20894 -0.885707" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.12476 0.0392611 0.001" pos="0.349779 -0.531587 0.555426" quat="0.826822 -0.374074 0.335024 0.253362" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0605864 0.0262411 0.001" pos="-0.21179 -0.867839 0.477504" quat="-0.0241696 0.418822 -0.246788 -0.873556" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.119539 0.0466111 0.001" pos="-0.243387 -0.914851 0.498608" quat="0.226824 0.358466 0.128508 -0.896403" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.113622 0.05 0.001" pos="-0.237832 -0.836227 0.536053" quat="0.199693 0.0762798 -0.364727 -0.906244" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.111837 0.0444101 0.001" pos="-0.236223 -0.425043 0.789805" quat="0.467523 0.49768 -0.231938 0.692778" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0884514 0.0329612 0.001" pos="-0.155992 -0.245159 0.652758" quat="0.790552 -0.182059 -0.150204 0.565085" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0813871 0.0294263 0.001" pos="-0.209705 -0.426266 0.720762" quat="0.422983 -0.211491 0.0134113 -0.881009" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.106081 0.0410814 0.001" pos="-0.119322 -0.915252 0.687316" quat="0.748372 -0.200366 -0.450191 -0.443982" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.085248 0.0295369 0.001" pos="0.32861 -0.513045 0.597345" quat="0.824209 -0.379364 0.219782 0.35841" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0789678 0.0344586 0.001" pos="-0.129501 -0.341634 0.745477" quat="0.471759 -0.470149 -0.449037 -0.595624" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0555441 0.0235002 0.001" pos="-0.197244 -0.848258 0.64301" quat="0.060409 -0.00656612 -0.337692 0.939293" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.046106 0.0194419 0.001" pos="0.32806 -0.574293 0.6888" quat="0.880934 -0.175725 0.0155981 -0.439128" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.115954 0.0447839 0.001" pos="0.328115 -0.499321 0.569843" quat="0.907416 -0.00796495 0.350856 0.231156" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.120815 0.05 0.001" pos="0.301176 -0.392543 0.589515" quat="0.877141 -0.148504 0.0131213 0.456506" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0735554 0.0270904 0.001" pos="-0.113964 -0.909531 0.557782" quat="0.80108 -0.280779 0.0198058 -0.528244" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0589576 0.0195771 0.001" pos="-0.206843 -0.39582 0.716568" quat="0.65304 -0.41065 -0.165259 -0.614487" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0636996 0.0268447 0.001" pos="0.277132 -0.495636 0.71453" quat="0.720199 0.160612 -0.635691 0.226746" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0496328 0.0155917 0.001" pos="0.31321 -0.559182 0.623302" quat="0.760308 0.40863 -0.0701162 -0.500037" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0452871 0.0195216 0.001" pos="-0.148095 -0.41797 0.67601" quat="0.525854 -0.345194 -0.0272765 -0.776901" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.115533 0.0389175 0.001" pos="-0.0517563 -0.293668 0.713926" quat="0.914949 0.000516826 -0.263726 0.305479" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.080029 0.0339903 0.001" pos="-0.268115 -0.341302 0.596502" quat="0.100621 -0.0376614 0.0926352 0.989887" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.071155 0.0316089 0.001" pos="0.035416 -0.301466 0.76173" quat="0.843328 0.397987 -0.158473 0.324487" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0420369 0.0165738 0.001" pos="-0.208755 -0.855616 0.586139" quat="0.107085 -0.0379118 -0.0100535 0.993476" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.042543 0.015 0.001" pos="0.314929 -0.474019 0.665906" quat="0.836552 0.134566 -0.504608 0.16566" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.111149 0.046097 0.001" pos="-0.200565 -0.232467 0.624586" quat="0.61576 0.313933 0.307616 0.653956" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.119708 0.0456158 0.001" pos="-0.181338 -0.297513 0.655764" quat="0.745096 0.0989656 0.266269 0.603439" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.041693 0.015 0.001" pos="0.330001 -0.547906 0.64788" quat="0.92626 -0.115036 0.323345 -0.155748" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.118436 0.0482952 0.001" pos="-0.111962 -0.355294 0.76162" quat="0.902579 -0.00937082 -0.304663 0.304045" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0777831 0.0306606 0.001" pos="-0.165106 -0.332622 0.711195" quat="0.66669 0.533804 0.297775 0.426505" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0537694 0.0176071 0.001" pos="-0.188212 -0.376646 0.712909" quat="0.543664 -0.645828 -0.118529 -0.522767" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0483089 0.0181535 0.001" pos="0.0488023 -0.222146 0.685805" quat="0.707329 0.238631 -0.567695 0.347079" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0621729 0.0268051 0.001" pos="-0.186625 -0.280206 0.669221" quat="0.234734 -0.0167347 -0.232455 0.943708" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0804379 0.0298082 0.001" pos="-0.169978 -0.888591 0.452102" quat="0.538827 0.456813 0.260957 -0.657943" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0827065 0.0353684 0.001" pos="0.0347219 -0.272429 0.696881" quat="0.877654 0.0267543 0.00933544 0.478456" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0983146 0.0421172 0.001" pos="-0.273796 -0.390805 0.756524" quat="0.615039 0.145948 -0.321343 0.705099" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.09564 0.0337012 0.001" pos="-0.277747 -0.740016 0.658816" quat="0.126535 0.103307 0.0553454 -0.985014" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.075748 0.0240068 0.001" pos="-0.11899 -0.352496 0.744166" quat="0.118064 -0.110636 0.0780359 -0.983733" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0544143 0.0220221 0.001" pos="-0.211744 -0.848654 0.483292" quat="-0.052904 0.424731 -0.251764 -0.867998" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0665313 0.025015 0.001" pos="0.28584 -0.532859 0.752689" quat="0.740683 0.189451 -0.62758 0.147104" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0899981 0.0383761 0.001" pos="-0.285711 -0.426594 0.683543" quat="0.430037 0.0805207 -0.377219 -0.816266" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.067727 0.0279326 0.001" pos="-0.0725009 -0.360052 0.778087" quat="0.168902 0.103618 -0.158119 0.967333" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.105942 0.0418454 0.001" pos="-0.0824648 -0.359821 0.78896" quat="0.911848 0.0127642 -0.408087 -0.0428472" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0583922 0.018968 0.001" pos="-0.0448648 -0.33207 0.777054" quat="0.334101 0.238547 0.27224 0.870263" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0744956 0.0303657 0.001" pos="0.0261668 -0.173391 0.667981" quat="0.847537 -0.0669736 -0.3654 0.379049" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.102493 0.0375237 0.001" pos="-0.231611 -0.797162 0.477082" quat="0.0297776 0.263796 -0.107933 -0.958058" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0913057 0.0313698 0.001" pos="-0.131043 -0.359528 0.74557" quat="0.365705 -0.560523 -0.313817 -0.673493" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.109313 0.0483874 0.001" pos="-0.100158 -0.95288 0.482527" quat="0.86956 0.0608012 0.205081 -0.445097" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0890492 0.02888 0.001" pos="-0.0198767 -0.319081 0.669295" quat="0.988261 0.0356794 -0.044796 0.141633" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0567514 0.0218628 0.001" pos="0.300081 -0.572744 0.6396" quat="0.810103 -0.146719 0.0970309 -0.559278" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0547042 0.0201728 0.001" pos="0.286113 -0.514577 0.711887" quat="0.633135 -0.363298 -0.54833 -0.40803" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.054657 0.0231605 0.001" pos="-0.235383 -0.388002 0.67903" quat="0.400091 -0.117785 -0.195059 -0.887697" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0900848 0.0351832 0.001" pos="0.311349 -0.412836 0.686683" quat="0.805553 0.0363271 0.21825 0.549665" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.120084 0.0433871 0.001" pos="0.387248 -0.54076 0.588176" quat="0.922605 0.0971851 0.361323 -0.0938144" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0847473 0.0275402 0.001" pos="-0.0705132 -0.252674 0.678538" quat="0.0566649 0.377264 0.00202757 0.924368" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.098935 0.0353933 0.001" pos="-0.0354137 -0.908335 0.665067" quat="0.930076 -0.0165546 -0.193894 -0.311593" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.122438 0.045414 0.001" pos="0.014135 -0.241307 0.704434" quat="0.98583 -0.0317538 -0.0668235 0.150553" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0530809 0.0231192 0.001" pos="-0.176537 -0.800572 0.504485" quat="0.248216 0.157548 0.347173 -0.890527" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.106386 0.0463294 0.001" pos="-0.142267 -0.863757 0.707599" quat="0.820634 0.200035 -0.0184877 -0.53498" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0535322 0.0172535 0.001" pos="0.230864 -0.462321 0.714353" quat="0.575476 0.178177 -0.0757247 0.794573" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0860399 0.0382536 0.001" pos="0.314835 -0.590255 0.749376" quat="0.85449 0.14096 -0.326426 -0.378712" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0703513 0.0220512 0.001" pos="0.357363 -0.51925 0.685846" quat="0.888283 0.406788 0.153941 -0.147578" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0747818 0.0294654 0.001" pos="0.04956 -0.190033 0.633066" quat="0.879937 -0.094013 -0.192239 0.424167" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0993936 0.0356429 0.001" pos="0.351023 -0.466331 0.519401" quat="0.869331 0.107934 0.481896 0.0197247" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.123212 0.0462442 0.001" pos="-0.0319028 -0.21723 0.662312" quat="0.87552 0.201298 0.230339 0.374016" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0936542 0.0417903 0.001" pos="-0.0679124 -0.229853 0.701424" quat="0.122125 0.453365 -0.0486677 0.881577" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.115083 0.0432907 0.001" pos="0.0755404 -0.487528 0.789641" quat="0.84873 -0.236137 -0.0205464 -0.472732" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0420522 0.0150761 0.001" pos="0.285425 -0.581012 0.670796" quat="0.879948 0.171312 -0.164413 -0.411475" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.083626 0.0343764 0.001" pos="-0.221312 -0.837034 0.68096" quat="0.589102 0.113268 0.268185 -0.753795" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0899094 0.0351696 0.001" pos="-0.303534 -0.482465 0.603637" quat="0.0770787 0.349136 0.141116 -0.923173" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0467759 0.0162915 0.001" pos="0.340096 -0.509845 0.666375" quat="0.883359 -0.082355 0.0394651 0.459715" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.105552 0.0350449 0.001" pos="-0.129561 -0.384616 0.798571" quat="0.173267 -0.645732 0.220878 -0.710086" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0611182 0.0212608 0.001" pos="0.0139354 -0.456793 0.780742" quat="0.705403 -0.26277 0.0507135 -0.656343" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0848179 0.0268356 0.001" pos="-0.0174538 -0.363022 0.819228" quat="0.753006 -0.109382 -0.572013 -0.306298" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.116164 0.0409845 0.001" pos="-0.162851 -0.847439 0.416661" quat="0.352683 0.478334 0.220043 -0.773558" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.105133 0.0386402 0.001" pos="-0.19071 -0.219477 0.628193" quat="0.350757 -0.267094 -0.159608 0.883264" material="leaf"/>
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
    <body name="avocado" pos="-0.00404871 -0.342706 0.524149" quat="0.999998 -0.000954037 0.0018281 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0175915 0.0175915 0.0188335" pos="0 0 -0.0054463" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0125238 0.0125238 0.0171175" pos="0 0 0.00716226" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0222798 -0.000391158 -9.75894e-05 0.0410422" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000391158 -9.75894e-05 0.0410422 -0.00156463 -0.000390358 0.0598047" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00156463 -0.000390358 0.0598047 -0.00352042 -0.000878305 0.0785671" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0365186 -0.0321868 0.569211" xyaxes="-0.997971 0.0636768 0 -0.0110937 -0.173866 0.984707" fovy="69.4"/>
  </worldbody>
</mujoco>
