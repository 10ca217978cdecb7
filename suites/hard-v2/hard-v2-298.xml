<mujoco model="hard-v2-298">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.303812" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.303812 -0.0899798 -0.569987 0.56513" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0899798 -0.569987 0.56513 -0.108696 -0.625277 0.743858" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.108696 -0.625277 0.743858 -0.0960999 -0.613407 0.859019" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.108696 -0.625277 0.743858 -0.164116 -0.658835 0.845491" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.0899798 -0.569987 0.56513 -0.236508 -0.610621 0.671133" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.236508 -0.610621 0.671133 -0.344791 -0.671863 0.70122" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.236508 -0.610621 0.671133 -0.349402 -0.614675 0.707197" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.236508 -0.610621 0.671133 -0.365621 -0.634321 0.723091" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.303812 0.0686179 -0.653207 0.504767" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="0.0686179 -0.653207 0.504767 0.203369 -0.741283 0.583588" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.203369 -0.741283 0.583588 0.31016 -0.783955 0.601362" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.203369 -0.741283 0.583588 0.296051 -0.795668 0.593414" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.203369 -0.741283 0.583588 0.240103 -0.81294 0.68502" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="0.0686179 -0.653207 0.504767 0.105579 -0.803099 0.542903" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.105579 -0.803099 0.542903 0.0837523 -0.890281 0.56942" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="0.105579 -0.803099 0.542903 0.109588 -0.887956 0.527888" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.303812 0.0365799 -0.408564 0.517571" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="0.0365799 -0.408564 0.517571 0.136847 -0.345056 0.660482" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="0.136847 -0.345056 0.660482 0.24707 -0.323097 0.755052" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.006" fromto="0.136847 -0.345056 0.660482 0.207564 -0.354491 0.77574" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="0.0365799 -0.408564 0.517571 0.0544753 -0.407724 0.700136" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.006" fromto="0.0544753 -0.407724 0.700136 0.00440987 -0.374406 0.808153" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="0.0544753 -0.407724 0.700136 0.0416657 -0.422137 0.816958" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.003" fromto="0.0491723 -0.407973 0.646036 0.0206241 -0.352676 0.64858" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0605601 0.0203512 0.001" pos="0.2605 -0.770167 0.743874" quat="0.70885 0.36401 -0.272507 0.53923" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0884799 0.0315457 0.001" pos="-0.37892 -0.730548 0.717602" quat="0.56912 0.183741 -0.254023 -0.760141" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0452129 0.0184721 0.001" pos="-0.334536 -0.594035 0.659879" quat="0.141991 -0.362759 -0.27079 0.880294" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0807787 0.0332932 0.001" pos="0.199504 -0.294622 0.82141" quat="0.414998 0.450082 -0.29256 0.734583" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0551227 0.0218157 0.001" pos="0.33904 -0.731577 0.583833" quat="0.900501 0.277867 0.19006 0.275254" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0611078 0.0189147 0.001" pos="0.0250157 -0.455971 0.78869" quat="0.667514 -0.000930868 -0.421041 -0.614124" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.104032 0.0392071 0.001" pos="0.345891 -0.81869 0.642249" quat="0.991811 -0.0289253 0.0722997 -0.101226" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.118118 0.037923 0.001" pos="0.0776186 -0.971178 0.46388" quat="0.675546 0.143522 0.470027 -0.549648" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0517656 0.0186755 0.001" pos="-0.38128 -0.643228 0.658899" quat="0.264192 0.373946 0.0503039 -0.887602" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.08936 0.0303883 0.001" pos="0.31856 -0.765887 0.735235" quat="0.902096 -0.249233 -0.311931 0.163722" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0885827 0.0320237 0.001" pos="-0.364844 -0.544881 0.765272" quat="0.382316 0.399135 0.0357442 0.832615" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0438099 0.0164563 0.001" pos="-0.146803 -0.587957 0.864356" quat="0.249625 0.13405 -0.0848886 0.955255" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0719395 0.0239929 0.001" pos="0.241391 -0.894866 0.655953" quat="0.693903 0.160957 0.0791456 -0.697372" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.120202 0.0481641 0.001" pos="0.186274 -0.24298 0.849168" quat="0.596547 0.255729 -0.134198 0.748816" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0485774 0.0187117 0.001" pos="-0.0350112 -0.61797 0.851098" quat="0.971693 0.224868 -0.0721521 -0.00634617" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0959663 0.0404945 0.001" pos="-0.00461536 -0.844222 0.57147" quat="0.136894 -0.0655326 -0.318845 -0.935577" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0492409 0.021888 0.001" pos="0.295938 -0.303625 0.719059" quat="0.873577 -0.35781 0.203801 0.259424" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0557158 0.0193452 0.001" pos="0.181258 -0.843098 0.66442" quat="0.329722 0.225408 -0.640029 -0.656382" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0912914 0.0348489 0.001" pos="0.203123 -0.774957 0.777065" quat="0.379449 0.426979 -0.271157 0.774714" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0639889 0.0222636 0.001" pos="0.180152 -0.823446 0.735366" quat="-0.0182545 -0.346666 0.239587 -0.90669" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.103219 0.0417048 0.001" pos="-0.381265 -0.719152 0.60373" quat="0.453534 0.309793 0.370507 -0.749039" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0921242 0.0313758 0.001" pos="-0.194456 -0.587855 0.887916" quat="0.142592 0.154639 -0.104793 0.971994" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.090533 0.0320589 0.001" pos="-0.0615838 -0.409186 0.829899" quat="0.0579279 0.0770841 0.02608 0.994999" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0587266 0.0186079 0.001" pos="0.060732 -0.48844 0.785434" quat="0.717595 0.288079 -0.320442 -0.547161" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0579086 0.0253549 0.001" pos="-0.390062 -0.701977 0.711218" quat="0.566506 0.107038 -0.0106395 -0.817007" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0792852 0.0345194 0.001" pos="-0.288771 -0.691496 0.74117" quat="0.336387 -0.547166 0.282047 -0.712673" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0710687 0.0219559 0.001" pos="0.193681 -0.878009 0.663752" quat="0.510254 -0.0172606 0.106822 -0.85319" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0500372 0.0198906 0.001" pos="0.250265 -0.359117 0.685573" quat="0.908176 0.293894 0.137313 -0.264552" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0584986 0.021483 0.001" pos="-0.193223 -0.72459 0.830291" quat="0.54772 0.0446515 0.1214 -0.826602" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.105157 0.0421365 0.001" pos="0.207023 -0.244606 0.817353" quat="0.694344 0.191883 -0.109854 0.684835" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0487644 0.0189646 0.001" pos="-0.330352 -0.721932 0.72355" quat="0.601772 -0.373861 0.0923288 -0.699696" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0573108 0.0207917 0.001" pos="-0.136005 -0.66744 0.882282" quat="0.47381 0.060829 -0.510813 -0.714754" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0679393 0.02097 0.001" pos="-0.239161 -0.648095 0.81815" quat="0.0476495 -0.0979068 0.0430999 0.993119" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0620151 0.027501 0.001" pos="0.202593 -0.259576 0.711238" quat="0.770973 0.0243329 -0.0380585 0.635263" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0891847 0.0321518 0.001" pos="0.0387138 -0.28005 0.804312" quat="0.743247 0.268756 0.125567 0.599656" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0531724 0.0236191 0.001" pos="-0.151154 -0.648929 0.866134" quat="0.297649 -0.153672 -0.190165 -0.922837" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0982244 0.0295316 0.001" pos="0.233821 -0.248803 0.792375" quat="0.80064 -0.0652445 -0.19725 0.561971" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0758439 0.0267159 0.001" pos="0.259947 -0.415272 0.740055" quat="0.879857 0.278473 -0.0159631 -0.384772" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.119958 0.0421624 0.001" pos="-0.074208 -0.482356 0.865994" quat="0.763723 0.0398308 -0.0452427 0.642724" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0614914 0.0203979 0.001" pos="0.161574 -0.344482 0.836037" quat="0.305464 0.325687 -0.496982 0.744062" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.114061 0.0387004 0.001" pos="0.350251 -0.760587 0.70376" quat="0.907631 0.36038 -0.0830937 0.198566" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0848785 0.035097 0.001" pos="0.313105 -0.80529 0.511403" quat="0.776427 0.316822 0.380543 -0.389835" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.08125 0.0340314 0.001" pos="-0.0205198 -0.668096 0.85604" quat="0.943516 0.125687 -0.149088 -0.267867" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0837815 0.0271624 0.001" pos="-0.180256 -0.653745 0.880541" quat="0.153206 -0.245151 0.212917 -0.933325" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0647438 0.0265646 0.001" pos="-0.415754 -0.580751 0.695507" quat="0.40424 -0.0261023 0.351892 0.843849" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.108074 0.0372344 0.001" pos="-0.425818 -0.635332 0.786352" quat="0.297417 0.286992 -0.352827 0.839459" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0448724 0.0156395 0.001" pos="0.339609 -0.761602 0.591701" quat="0.961579 -0.116129 -0.0232323 0.24767" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0636589 0.0263186 0.001" pos="-0.202978 -0.724476 0.826303" quat="0.502665 0.01728 0.213855 -0.837434" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0764804 0.0261088 0.001" pos="0.268813 -0.244375 0.724598" quat="0.67877 -0.492389 -0.222224 0.497435" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0708885 0.0255062 0.001" pos="-0.22715 -0.602127 0.859193" quat="0.354611 0.0854323 -0.000622266 0.931102" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0498908 0.0202986 0.001" pos="0.270797 -0.809308 0.609375" quat="0.940573 -0.0647648 0.19118 -0.27309" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.092612 0.0392156 0.001" pos="-0.0624925 -0.410907 0.814998" quat="0.0213728 0.0814481 0.264795 0.960621" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0648312 0.0275557 0.001" pos="-0.382179 -0.645939 0.64634" quat="0.154701 0.428314 -0.147378 -0.878006" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0435807 0.0189613 0.001" pos="-0.380112 -0.621329 0.670888" quat="0.208988 -0.337867 0.322041 0.859337" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0419651 0.0168663 0.001" pos="-0.354215 -0.595696 0.656323" quat="0.0206939 -0.438636 -0.318446 0.840096" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0448542 0.015 0.001" pos="-0.212447 -0.623907 0.850657" quat="0.295762 0.093741 0.151536 0.938496" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.113832 0.0398955 0.001" pos="0.39619 -0.701918 0.627065" quat="0.931783 -0.137878 -0.160257 0.295108" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0437045 0.0180786 0.001" pos="-0.14864 -0.618624 0.882066" quat="0.560965 0.535725 -0.0532703 0.628872" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.121525 0.0488187 0.001" pos="0.0107527 -0.692809 0.8893" quat="0.93626 -0.121435 -0.0768725 -0.320565" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0673153 0.0242283 0.001" pos="0.249332 -0.815393 0.53932" quat="0.733571 0.28192 0.175313 -0.59301" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0434218 0.015 0.001" pos="0.330365 -0.739294 0.584213" quat="0.891012 0.304646 0.213699 0.260042" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0812251 0.0290201 0.001" pos="0.314666 -0.854029 0.519207" quat="0.768545 -0.0779023 0.536204 -0.340229" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.108816 0.0468274 0.001" pos="0.0905046 -0.380815 0.896906" quat="0.893529 -0.221985 -0.371018 -0.121137" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0576067 0.0226558 0.001" pos="-0.359799 -0.604658 0.639792" quat="0.0245427 -0.436174 -0.0882241 0.895191" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0693764 0.0274012 0.001" pos="0.049701 -0.341111 0.823073" quat="0.66503 0.297284 0.0188735 0.684837" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0615148 0.0228737 0.001" pos="0.266228 -0.374087 0.734786" quat="0.978009 0.0354623 0.144335 -0.146316" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.118719 0.0463887 0.001" pos="-0.421312 -0.595413 0.617272" quat="0.186051 -0.345234 0.141761 0.908902" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.112693 0.0426638 0.001" pos="0.130813 -0.863847 0.695369" quat="0.305101 -0.137046 -0.0709776 -0.939731" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0540252 0.0190181 0.001" pos="0.26026 -0.37732 0.795677" quat="0.558682 -0.532367 0.0750524 -0.631528" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.106198 0.0371829 0.001" pos="-0.00521705 -0.258819 0.785885" quat="0.61293 0.241391 0.32452 0.678773" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0842344 0.0296472 0.001" pos="0.00290075 -0.87514 0.531995" quat="0.159186 0.108728 0.0941993 -0.976711" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0809143 0.0348996 0.001" pos="0.128745 -0.394369 0.832279" quat="0.923284 0.297979 -0.150617 0.189918" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0670068 0.0281172 0.001" pos="-0.388759 -0.569182 0.693199" quat="0.405648 -0.0951119 0.0526384 0.907542" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0403736 0.0155194 0.001" pos="0.235544 -0.356746 0.719129" quat="0.972897 0.167081 0.140883 -0.0755413" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.104254 0.0415687 0.001" pos="-0.382534 -0.687596 0.790602" quat="0.523396 -0.245215 -0.336263 -0.743541" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0662727 0.0256406 0.001" pos="0.0434599 -0.905827 0.515912" quat="0.272375 0.164833 -0.180176 -0.930687" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.101336 0.04283 0.001" pos="0.0504607 -0.309946 0.823267" quat="0.719841 0.0421728 -0.225431 0.655157" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.112515 0.0371304 0.001" pos="-0.364516 -0.677704 0.801105" quat="0.360279 -0.456282 -0.0888666 -0.80877" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.052767 0.0232956 0.001" pos="0.288597 -0.825355 0.640846" quat="0.942815 0.190228 0.0969919 -0.255942" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0671803 0.0256674 0.001" pos="0.046411 -0.445345 0.816351" quat="0.774198 -0.135199 -0.361005 -0.50201" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0633209 0.0238701 0.001" pos="-0.39134 -0.578449 0.654539" quat="0.295693 -0.332073 0.0999099 0.890119" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0759239 0.0314404 0.001" pos="-0.374831 -0.60277 0.664718" quat="0.246336 -0.130894 0.0147586 0.960192" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0527923 0.018884 0.001" pos="0.0155205 -0.447207 0.789889" quat="0.595152 0.212223 -0.607588 -0.481241" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0859642 0.0287134 0.001" pos="0.337522 -0.793721 0.703292" quat="0.973274 0.187571 -0.0714694 0.111565" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0707584 0.0216672 0.001" pos="0.36354 -0.753295 0.544533" quat="0.823397 -0.401934 0.240169 0.320603" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0680152 0.0232092 0.001" pos="-0.372626 -0.692653 0.776616" quat="0.382837 -0.431029 -0.360694 -0.733178" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0408108 0.015 0.001" pos="0.198099 -0.293206 0.761918" quat="0.622158 0.139497 -0.431998 0.637838" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0414126 0.0159341 0.001" pos="0.352211 -0.754844 0.577558" quat="0.899857 -0.250934 0.14335 0.326713" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.069242 0.0276722 0.001" pos="-0.380341 -0.569387 0.771138" quat="0.306823 0.47141 0.0324641 0.826183" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0577906 0.0204757 0.001" pos="0.202245 -0.40877 0.694727" quat="0.877644 -0.0725712 0.0929629 -0.464577" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.075785 0.0318081 0.001" pos="-0.231079 -0.713491 0.817732" quat="0.361138 0.0279143 0.356768 -0.861113" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0650988 0.0242036 0.001" pos="0.191439 -0.277274 0.765301" quat="0.706594 0.231332 -0.0432314 0.66734" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0702955 0.0265875 0.001" pos="0.243902 -0.377406 0.816993" quat="0.675685 -0.238323 -0.369116 -0.59195" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0562113 0.0195206 0.001" pos="0.270884 -0.819021 0.552658" quat="0.717637 0.309885 0.122768 -0.611471" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0898146 0.0390379 0.001" pos="0.295883 -0.37687 0.684206" quat="0.951384 -0.0293208 0.206088 -0.227018" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.105472 0.0441345 0.001" pos="0.154116 -0.449647 0.831368" quat="0.895374 -0.392069 -0.100492 -0.18571" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0927441 0.0358321 0.001" pos="-0.366297 -0.614597 0.803481" quat="-0.0371208 -0.580844 0.0563434 -0.811214" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0443498 0.015 0.001" pos="0.192919 -0.287709 0.672328" quat="0.793328 -0.303493 -0.0552206 0.524855" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.124046 0.05 0.001" pos="-0.392445 -0.75592 0.784962" quat="0.634664 -0.0272622 -0.320366 -0.702726" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.111075 0.0488091 0.001" pos="0.169491 -0.236284 0.769497" quat="0.697243 0.115723 -0.20394 0.677398" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.108302 0.0452999 0.001" pos="-0.0446374 -0.719625 0.890281" quat="0.808393 0.239746 -0.312473 -0.437475" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0524444 0.0188736 0.001" pos="-0.0862796 -0.547197 0.867298" quat="0.749857 0.102554 0.00752853 0.65356" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0695133 0.0252257 0.001" pos="-0.0497065 -0.435542 0.81715" quat="0.388993 0.0553892 -0.396169 -0.82986" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0611599 0.0208496 0.001" pos="0.312746 -0.811774 0.652894" quat="0.85266 0.0861151 -0.4897 -0.160468" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0443504 0.0185209 0.001" pos="0.352513 -0.745464 0.602574" quat="0.918068 0.221077 0.0604361 0.323455" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0444946 0.015 0.001" pos="-0.00716569 -0.433927 0.786916" quat="0.2496 -0.423155 0.513282 -0.703692" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0758162 0.0324148 0.001" pos="0.366759 -0.742065 0.650482" quat="0.890258 0.254213 -0.22575 0.303073" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0506658 0.0192453 0.001" pos="0.303849 -0.804978 0.533838" quat="0.809559 0.178397 0.480549 -0.286114" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.110106 0.0367779 0.001" pos="-0.260747 -0.591021 0.821685" quat="0.237374 -0.0665907 -0.269949 0.930777" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0534834 0.0222395 0.001" pos="0.0635784 -0.396423 0.827158" quat="0.757126 -0.502049 -0.283895 -0.306774" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0625552 0.0218436 0.001" pos="-0.138485 -0.551453 0.852362" quat="0.469583 -0.151117 -0.467821 0.733348" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0475228 0.0150968 0.001" pos="0.153134 -0.304413 0.73656" quat="0.548691 0.296079 -0.355352 0.69642" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0417621 0.0173864 0.001" pos="0.291543 -0.331996 0.722974" quat="0.890571 -0.362036 0.273649 0.0304725" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.042758 0.0182512 0.001" pos="0.29632 -0.803334 0.694152" quat="0.956933 0.266343 -0.0542203 0.101989" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0756178 0.033502 0.001" pos="-0.370817 -0.72845 0.635402" quat="0.461667 0.378499 0.138842 -0.790143" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0776076 0.0249148 0.001" pos="-0.406489 -0.590706 0.638329" quat="-0.0497891 -0.435089 -0.390124 0.809951" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0823166 0.0328269 0.001" pos="0.130023 -0.45338 0.827065" quat="0.957072 -0.163313 -0.127406 -0.202753" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.100791 0.0413089 0.001" pos="0.292916 -0.218853 0.73442" quat="0.643478 -0.533373 -0.262182 0.4824" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.086447 -0.330256 0.3" quat="0.94521 0 0 -0.326462" material="board"/>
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
    <body name="avocado" pos="0.023553 -0.370256 0.528088" quat="0.999644 0.00425981 0.0263297 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0213117 0.0213117 0.0275712" pos="0 0 -0.00928226" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0144182 0.0144182 0.0246466" pos="0 0 0.0122068" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0348534 -0.0010293 0.00206712 0.0632411" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.0010293 0.00206712 0.0632411 -0.00411721 0.00826846 0.0916288" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00411721 0.00826846 0.0916288 -0.00926373 0.018604 0.120016" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0750898 0.0226399 0.523815" xyaxes="-0.986992 0.160767 0 -0.000173134 -0.00106291 0.999999" fovy="69.4"/>
  </worldbody>
</mujoco>
