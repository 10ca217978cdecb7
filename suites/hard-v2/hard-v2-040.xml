<mujoco model="hard-v2-040">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.248838" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.248838 -0.0131768 -0.414667 0.4878" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0131768 -0.414667 0.4878 -0.032078 -0.271773 0.594359" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.032078 -0.271773 0.594359 -0.0302322 -0.245018 0.662089" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.032078 -0.271773 0.594359 -0.0626468 -0.238487 0.622574" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.032078 -0.271773 0.594359 -0.0382958 -0.234112 0.604076" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.0131768 -0.414667 0.4878 -0.0636538 -0.276014 0.583763" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0636538 -0.276014 0.583763 -0.0979129 -0.241575 0.62304" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.0636538 -0.276014 0.583763 -0.0639086 -0.234956 0.599888" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0131768 -0.414667 0.4878 0.0105893 -0.257724 0.589381" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.0105893 -0.257724 0.589381 0.0213148 -0.2377 0.631426" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.0105893 -0.257724 0.589381 0.0154375 -0.232199 0.598114" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.0105893 -0.257724 0.589381 -0.00241645 -0.232888 0.602585" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.248838 -0.0479142 -0.47225 0.400384" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.0479142 -0.47225 0.400384 -0.135957 -0.461083 0.473379" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.135957 -0.461083 0.473379 -0.183664 -0.473052 0.527799" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.135957 -0.461083 0.473379 -0.180395 -0.43467 0.540622" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.135957 -0.461083 0.473379 -0.224839 -0.462812 0.490877" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.0479142 -0.47225 0.400384 -0.129264 -0.452152 0.455331" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.129264 -0.452152 0.455331 -0.180444 -0.419446 0.467183" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.129264 -0.452152 0.455331 -0.205732 -0.448175 0.460193" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.129264 -0.452152 0.455331 -0.192545 -0.464816 0.484173" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="-0.0479142 -0.47225 0.400384 -0.0382661 -0.401648 0.472344" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.0382661 -0.401648 0.472344 -0.0556218 -0.3635 0.533169" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.0382661 -0.401648 0.472344 -0.042485 -0.369906 0.539732" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.248838 -0.0547065 -0.616977 0.446704" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="-0.0547065 -0.616977 0.446704 -0.153375 -0.651234 0.575945" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.153375 -0.651234 0.575945 -0.264106 -0.664358 0.647152" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.153375 -0.651234 0.575945 -0.247947 -0.705874 0.633633" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.153375 -0.651234 0.575945 -0.216746 -0.636095 0.665493" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00848528" fromto="-0.0547065 -0.616977 0.446704 -0.10972 -0.646922 0.612323" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.10972 -0.646922 0.612323 -0.129536 -0.645862 0.748962" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.10972 -0.646922 0.612323 -0.173437 -0.720194 0.712217" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.10972 -0.646922 0.612323 -0.13911 -0.631823 0.745897" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.012" fromto="0.01 -0.5 0.248838 0.035369 -0.584631 0.512712" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="0.035369 -0.584631 0.512712 0.0373479 -0.710643 0.632609" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.0373479 -0.710643 0.632609 0.0270492 -0.813719 0.697792" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="0.0373479 -0.710643 0.632609 0.012826 -0.770393 0.739498" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="0.0373479 -0.710643 0.632609 0.0705039 -0.769989 0.737884" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.0069282" fromto="0.035369 -0.584631 0.512712 0.00200064 -0.653742 0.699072" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="0.00200064 -0.653742 0.699072 0.0355464 -0.736057 0.797437" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="0.00200064 -0.653742 0.699072 0.0319921 -0.723718 0.821368" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.004" fromto="0.00200064 -0.653742 0.699072 0.0412016 -0.706531 0.846072" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.0069282" fromto="0.035369 -0.584631 0.512712 0.100875 -0.721779 0.674966" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.004" fromto="0.100875 -0.721779 0.674966 0.124889 -0.763143 0.800185" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.004" fromto="0.100875 -0.721779 0.674966 0.173444 -0.758802 0.793314" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.004" fromto="0.100875 -0.721779 0.674966 0.0882125 -0.79037 0.753475" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.012" fromto="0.01 -0.5 0.248838 0.0979512 -0.479119 0.381747" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.0069282" fromto="0.0979512 -0.479119 0.381747 0.184315 -0.42891 0.419456" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.004" fromto="0.184315 -0.42891 0.419456 0.235314 -0.364207 0.420424" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.004" fromto="0.184315 -0.42891 0.419456 0.233368 -0.402816 0.469042" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.004" fromto="0.184315 -0.42891 0.419456 0.245786 -0.43129 0.451377" material="bark"/>
    <geom name="branch_51" type="capsule" size="0.0069282" fromto="0.0979512 -0.479119 0.381747 0.187603 -0.442577 0.406637" material="bark"/>
    <geom name="branch_52" type="capsule" size="0.004" fromto="0.187603 -0.442577 0.406637 0.261436 -0.437375 0.432532" material="bark"/>
    <geom name="branch_53" type="capsule" size="0.004" fromto="0.187603 -0.442577 0.406637 0.247646 -0.414306 0.394071" material="bark"/>
    <geom name="branch_54" type="capsule" size="0.004" fromto="0.187603 -0.442577 0.406637 0.239241 -0.405416 0.451519" material="bark"/>
    <geom name="branch_55" type="capsule" size="0.0069282" fromto="0.0979512 -0.479119 0.381747 0.196967 -0.423369 0.425167" material="bark"/>
    <geom name="branch_56" type="capsule" size="0.00489898" fromto="0.196967 -0.423369 0.425167 0.231476 -0.352347 0.477036" material="bark"/>
    <geom name="branch_57" type="capsule" size="0.00489898" fromto="0.196967 -0.423369 0.425167 0.250088 -0.409722 0.475818" material="bark"/>
    <geom name="branch_58" type="capsule" size="0.003" fromto="0.00200064 -0.653742 0.699072 -0.0141156 -0.352801 0.689494" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.119029 0.0475717 0.001" pos="-0.360545 -0.685723 0.563783" quat="0.0452636 -0.279099 -0.114904 0.952288" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0446474 0.015 0.001" pos="-0.268098 -0.621668 0.640761" quat="0.139621 -0.178279 0.0586321 0.972258" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.112697 0.0400093 0.001" pos="0.130388 -0.812302 0.617565" quat="0.857166 0.371455 -0.0234437 -0.356003" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.110336 0.0461651 0.001" pos="-0.0100353 -0.183794 0.719768" quat="0.811102 -0.204947 -0.527107 0.149226" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0760367 0.0274044 0.001" pos="0.110791 -0.656798 0.800937" quat="0.984173 -0.00627987 -0.0784572 0.158775" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.112944 0.0395457 0.001" pos="0.149891 -0.723881 0.755557" quat="0.99436 -0.0763034 0.0290609 -0.067682" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0870329 0.033731 0.001" pos="0.114791 -0.777573 0.798154" quat="0.917424 0.257792 0.0286449 -0.301753" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0693714 0.0291924 0.001" pos="0.0268526 -0.298112 0.690063" quat="0.692188 -0.231719 -0.295734 -0.616217" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.107538 0.0338577 0.001" pos="0.153738 -0.705242 0.807669" quat="0.99817 -0.0364511 0.0141019 -0.0461321" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.104732 0.0436385 0.001" pos="-0.00621174 -0.849306 0.717165" quat="0.275798 0.155017 -0.105741 -0.942722" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0970306 0.0314907 0.001" pos="-0.13569 -0.690167 0.808833" quat="0.804025 0.0129445 -0.576568 0.144723" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0837809 0.0355247 0.001" pos="0.242793 -0.351599 0.383453" quat="0.782653 -0.37261 0.0545011 0.495627" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.121102 0.0375264 0.001" pos="0.0119606 -0.648175 0.763205" quat="0.477738 0.392265 -0.221226 0.75429" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0782976 0.0333372 0.001" pos="0.0324783 -0.179004 0.650657" quat="0.90847 0.108514 0.0738192 0.396809" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0990833 0.0312183 0.001" pos="0.121946 -0.843306 0.749716" quat="0.95127 -0.0963017 -0.232663 -0.177987" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.123206 0.05 0.001" pos="0.210076 -0.270204 0.476659" quat="0.532754 0.397546 0.379068 0.643768" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0707523 0.0242291 0.001" pos="0.277884 -0.488992 0.37356" quat="0.898952 0.0415357 0.283737 -0.33114" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.060073 0.0245157 0.001" pos="0.299614 -0.417756 0.400827" quat="0.880122 -0.289646 0.314733 0.205995" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.124079 0.0492595 0.001" pos="0.022183 -0.864417 0.745592" quat="0.670372 -0.0505851 0.328113 -0.663615" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.118489 0.0451054 0.001" pos="0.122121 -0.808893 0.778137" quat="0.8238 0.408393 -0.0363216 -0.391472" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.121699 0.0414195 0.001" pos="-0.0824193 -0.173939 0.510349" quat="0.388282 -0.226333 0.384875 0.806152" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.098844 0.0424845 0.001" pos="0.0316747 -0.708538 0.821675" quat="0.292266 0.504716 0.0266833 0.811868" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0465959 0.0194491 0.001" pos="-0.172204 -0.664175 0.636007" quat="0.162755 0.021131 -0.347597 -0.923169" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0730139 0.0247645 0.001" pos="0.160659 -0.814246 0.709957" quat="0.834076 0.424571 -0.134161 -0.325664" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.123258 0.0470644 0.001" pos="0.158189 -0.310406 0.586514" quat="0.275913 0.398543 -0.207645 0.849658" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.093019 0.036936 0.001" pos="-0.161591 -0.329991 0.545304" quat="0.756977 0.013241 -0.0449093 0.651762" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0920395 0.0386592 0.001" pos="0.241811 -0.679363 0.815057" quat="0.903299 -0.0583757 -0.138404 0.401855" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0998288 0.0418367 0.001" pos="-0.20924 -0.525687 0.696143" quat="0.72866 0.0416901 -0.144939 0.668064" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.101925 0.0348265 0.001" pos="-0.0880274 -0.722005 0.713716" quat="0.111636 0.0811018 -0.257783 0.956299" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.069086 0.0244626 0.001" pos="-0.218811 -0.410485 0.466333" quat="0.20098 -0.257986 -0.220899 0.918833" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.11293 0.043025 0.001" pos="0.0510927 -0.798582 0.684577" quat="0.772916 0.193721 0.142139 -0.587256" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0973508 0.0309991 0.001" pos="-0.186908 -0.539154 0.711196" quat="0.64092 0.461549 0.0987742 0.60534" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.119208 0.0442707 0.001" pos="0.0699423 -0.795096 0.85546" quat="0.0838463 -0.42408 0.233841 -0.870887" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0631417 0.0219606 0.001" pos="-0.193755 -0.620211 0.668282" quat="0.679268 0.0817746 -0.606675 0.404788" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.079294 0.0342108 0.001" pos="-0.235209 -0.46444 0.405733" quat="0.144709 0.367619 0.285114 -0.873284" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0977061 0.0335483 0.001" pos="-0.0166389 -0.615504 0.86724" quat="0.45255 0.320948 -0.162539 0.815948" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0926346 0.031602 0.001" pos="0.0896064 -0.844403 0.747864" quat="0.88816 0.256085 -0.15535 -0.348509" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0875021 0.0388627 0.001" pos="-0.170611 -0.534558 0.753237" quat="0.580102 -0.0991009 -0.195726 0.784444" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.11446 0.0454287 0.001" pos="0.335283 -0.304094 0.416576" quat="0.948417 -0.0378366 0.237994 0.205994" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0921872 0.0341691 0.001" pos="-0.211708 -0.705884 0.722137" quat="0.284944 -0.0910663 0.0846349 -0.950448" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.121003 0.0399545 0.001" pos="0.130993 -0.652784 0.874241" quat="0.92557 0.12762 -0.209962 0.288008" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.113429 0.0439302 0.001" pos="0.174497 -0.835843 0.703648" quat="0.930125 0.206256 0.0680394 -0.296137" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.124316 0.0384131 0.001" pos="-0.264672 -0.760339 0.706424" quat="0.569827 -0.0573798 -0.177204 -0.800377" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0863279 0.030188 0.001" pos="0.308627 -0.376309 0.466704" quat="0.970573 0.00176177 -0.236783 0.0438084" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.112906 0.048064 0.001" pos="0.0573186 -0.593927 0.824997" quat="0.79097 0.22999 -0.28547 0.489875" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0790586 0.0289573 0.001" pos="-0.175547 -0.559895 0.684173" quat="0.470993 -0.0949817 -0.203465 0.853081" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0576381 0.0233026 0.001" pos="-0.11679 -0.714318 0.769643" quat="0.669093 -0.374233 0.137978 -0.627077" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0678794 0.0299733 0.001" pos="-0.293192 -0.68239 0.574224" quat="0.0874443 -0.276594 0.0875409 0.952988" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0538127 0.0170836 0.001" pos="-0.0139212 -0.78244 0.800169" quat="0.254432 -0.28599 0.621541 -0.683491" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0410352 0.015 0.001" pos="-0.0667534 -0.399779 0.572923" quat="0.570154 -0.262171 -0.342929 -0.698993" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0881027 0.0306872 0.001" pos="0.0505267 -0.789568 0.743086" quat="0.467837 -0.0555891 -0.501855 -0.725383" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0884634 0.0289723 0.001" pos="0.0222083 -0.861448 0.73513" quat="0.515636 0.0269333 -0.0189038 -0.856176" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0636769 0.0194806 0.001" pos="0.100306 -0.730953 0.793617" quat="0.683869 0.277492 -0.467206 0.486868" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0601095 0.0261722 0.001" pos="0.0591811 -0.70354 0.762359" quat="0.487994 0.507256 -0.0588548 0.707877" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.118955 0.0466648 0.001" pos="-0.111593 -0.181088 0.510322" quat="0.419723 -0.209362 0.423217 0.775169" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.070609 0.0226688 0.001" pos="0.23282 -0.282241 0.42792" quat="0.706021 -0.0968769 0.320692 0.623944" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0871099 0.0352229 0.001" pos="-0.263394 -0.464152 0.434393" quat="0.259553 0.0587197 0.399641 -0.877195" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0462421 0.0193252 0.001" pos="-0.0929444 -0.404667 0.549116" quat="0.194929 -0.346008 0.232547 -0.887808" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0554316 0.0196843 0.001" pos="0.0307816 -0.782752 0.704989" quat="0.211654 0.0198161 0.156142 -0.964588" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0675817 0.0282141 0.001" pos="0.227557 -0.74426 0.729548" quat="0.961612 -0.237512 0.130728 0.0424246" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.118418 0.0476627 0.001" pos="0.289122 -0.33582 0.301684" quat="0.823494 -0.153337 0.499014 0.222105" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0713076 0.0310343 0.001" pos="-0.146106 -0.509542 0.595306" quat="0.746156 -0.390164 -0.304399 -0.44538" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0419316 0.015 0.001" pos="-0.148399 -0.585364 0.694318" quat="0.482042 -0.282789 -0.463769 0.687448" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.118559 0.0463793 0.001" pos="-0.133554 -0.574079 0.737444" quat="0.844309 0.193951 -0.336195 0.369456" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.110167 0.0342254 0.001" pos="0.209747 -0.385951 0.591898" quat="0.0829634 0.576168 0.0479278 0.811696" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0430056 0.0190313 0.001" pos="0.292529 -0.444705 0.373428" quat="0.839157 0.427427 0.0420812 -0.333691" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0584973 0.0202513 0.001" pos="0.281036 -0.492002 0.432436" quat="0.850431 0.173229 0.0424987 -0.494926" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0792181 0.0312619 0.001" pos="-0.149054 -0.415177 0.582906" quat="0.714007 0.277139 -0.357109 0.53466" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.108223 0.0483323 0.001" pos="-0.208283 -0.579604 0.472597" quat="0.514884 0.311997 -0.394622 -0.694137" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.041535 0.0158437 0.001" pos="0.278817 -0.367577 0.458768" quat="0.97007 0.237361 0.0485908 0.016191" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0848391 0.036368 0.001" pos="0.0147344 -0.870283 0.621882" quat="0.639271 0.142608 0.353381 -0.667921" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.101635 0.0376662 0.001" pos="0.229115 -0.720619 0.796816" quat="0.941232 -0.28709 -0.138167 0.112124" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0537575 0.0235651 0.001" pos="-0.0782405 -0.641184 0.773016" quat="0.93447 0.243756 -0.259516 0.000337702" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.1176 0.0390008 0.001" pos="0.285463 -0.727865 0.739544" quat="0.961843 0.234811 0.12719 0.0595338" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0806548 0.0307101 0.001" pos="0.0602181 -0.729131 0.811618" quat="0.812729 0.295289 -0.324574 0.383311" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0483318 0.0208771 0.001" pos="-0.274694 -0.622052 0.693077" quat="0.53581 0.359601 -0.178103 0.742882" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0715975 0.030858 0.001" pos="0.263269 -0.505137 0.464328" quat="0.832902 -0.122764 -0.232075 -0.48718" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0648433 0.023207 0.001" pos="-0.246094 -0.73962 0.563365" quat="0.47667 0.260582 0.200419 -0.8153" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.103337 0.0316339 0.001" pos="0.224822 -0.708655 0.82919" quat="0.961411 -0.023329 -0.147273 0.231203" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.115863 0.0425888 0.001" pos="0.326075 -0.332794 0.459873" quat="0.893963 -0.0220982 -0.289672 0.341221" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.073839 0.0258504 0.001" pos="0.121155 -0.857948 0.711849" quat="0.689127 0.447405 -0.115464 -0.558213" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.1249 0.0436432 0.001" pos="-0.244137 -0.56147 0.714562" quat="0.57514 0.276291 -0.253217 0.727158" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0785952 0.0301567 0.001" pos="-0.243773 -0.504575 0.417353" quat="0.264021 0.410938 0.0100887 -0.872537" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0501839 0.0196256 0.001" pos="0.24707 -0.443805 0.517838" quat="0.760745 -0.162393 -0.386199 -0.495728" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.119409 0.0427504 0.001" pos="-0.0298228 -0.362384 0.713905" quat="0.581893 -0.407741 -0.0492998 -0.701939" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0998106 0.0300382 0.001" pos="0.01922 -0.618882 0.913092" quat="0.39926 0.50373 0.136566 0.753789" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0622682 0.0203701 0.001" pos="0.250381 -0.33235 0.445157" quat="0.657038 0.438918 0.473368 0.389325" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0719908 0.0321079 0.001" pos="0.182263 -0.79623 0.732547" quat="0.932713 -0.158461 0.103909 -0.306822" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0807433 0.0274737 0.001" pos="0.165951 -0.2998 0.522994" quat="0.218748 0.331603 0.243939 0.884693" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.070824 0.022783 0.001" pos="-0.205624 -0.519475 0.470287" quat="0.449868 -0.090271 0.00656754 -0.888497" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0927871 0.028684 0.001" pos="-0.224627 -0.63272 0.680767" quat="0.060012 0.0516723 0.0803218 0.993618" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0561532 0.0242208 0.001" pos="-0.0784455 -0.644887 0.78071" quat="0.71334 -0.646096 -0.12436 -0.241331" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0706913 0.0248999 0.001" pos="-0.0227897 -0.66212 0.839698" quat="0.191449 0.459285 0.0809778 0.863625" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.110383 0.0398093 0.001" pos="0.0449007 -0.138366 0.543341" quat="0.736218 -0.351497 0.0129771 0.578156" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.117845 0.0429441 0.001" pos="-0.154771 -0.257237 0.699025" quat="0.0565222 -0.170319 -0.133512 -0.974665" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0934801 0.0358536 0.001" pos="-0.178509 -0.728411 0.76825" quat="0.55358 -0.06237 -0.160507 -0.814798" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0400176 0.0171498 0.001" pos="-0.0171381 -0.321473 0.533506" quat="0.81301 0.263377 0.221714 0.469564" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0625927 0.0213642 0.001" pos="-0.121736 -0.326749 0.515879" quat="0.258337 -0.0850397 0.116863 0.955182" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0783156 0.0240345 0.001" pos="0.255829 -0.473056 0.534217" quat="0.64583 -0.369754 -0.368211 -0.557321" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.123817 0.0436845 0.001" pos="-0.19961 -0.357585 0.599528" quat="0.645303 0.113563 -0.301928 0.692479" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.04952 0.0210419 0.001" pos="-0.226793 -0.406791 0.491888" quat="0.462416 0.189953 0.22643 0.835954" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.068091 0.030221 0.001" pos="0.0408557 -0.760577 0.783748" quat="0.178983 -0.144805 -0.465211 -0.854737" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.124508 0.0394846 0.001" pos="0.307744 -0.444489 0.271843" quat="0.835601 0.131007 0.491868 -0.206575" material="leaf"/>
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
    <body name="avocado" pos="0.00715506 -0.365182 0.59039" quat="0.991343 -0.130708 -0.0124453 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0199535 0.0199535 0.0259839" pos="0 0 -0.00945191" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0131184 0.0131184 0.0230059" pos="0 0 0.0124299" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0334359 -0.00208649 -0.00153266 0.0554308" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00208649 -0.00153266 0.0554308 -0.00834596 -0.00613065 0.0774257" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00834596 -0.00613065 0.0774257 -0.0187784 -0.013794 0.0994206" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0281732 -0.0828289 0.566907" xyaxes="-0.995829 0.0912438 0 0.00436324 0.0476201 0.998856" fovy="69.4"/>
  </worldbody>
</mujoco>
