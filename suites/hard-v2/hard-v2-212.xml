<mujoco model="hard-v2-212">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.314672" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.314672 -0.0673705 -0.416701 0.562016" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0673705 -0.416701 0.562016 -0.149036 -0.337042 0.642444" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.0069282" fromto="-0.0673705 -0.416701 0.562016 -0.0940435 -0.381321 0.749232" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.0940435 -0.381321 0.749232 -0.102674 -0.366326 0.768494" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.0940435 -0.381321 0.749232 -0.106562 -0.386184 0.80859" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="-0.0940435 -0.381321 0.749232 -0.0976303 -0.365346 0.767557" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.0069282" fromto="-0.0673705 -0.416701 0.562016 -0.0815165 -0.327552 0.631908" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.314672 -0.0848709 -0.566106 0.484581" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00848528" fromto="-0.0848709 -0.566106 0.484581 -0.174245 -0.624825 0.557905" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.006" fromto="-0.174245 -0.624825 0.557905 -0.215701 -0.668151 0.619622" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.006" fromto="-0.174245 -0.624825 0.557905 -0.212779 -0.633513 0.632407" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00848528" fromto="-0.0848709 -0.566106 0.484581 -0.192966 -0.567601 0.55194" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="-0.192966 -0.567601 0.55194 -0.251761 -0.555577 0.626396" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.192966 -0.567601 0.55194 -0.254269 -0.529139 0.597957" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.192966 -0.567601 0.55194 -0.270866 -0.53458 0.570466" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.012" fromto="0.01 -0.5 0.314672 0.00442637 -0.669052 0.577022" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.00442637 -0.669052 0.577022 0.0655577 -0.649312 0.803492" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.0655577 -0.649312 0.803492 0.126518 -0.685292 0.959252" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.0655577 -0.649312 0.803492 0.0416239 -0.601683 0.972883" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.0655577 -0.649312 0.803492 0.0452144 -0.587863 0.97619" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.00442637 -0.669052 0.577022 -0.0925611 -0.80895 0.741994" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.0925611 -0.80895 0.741994 -0.197993 -0.860676 0.832978" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.0925611 -0.80895 0.741994 -0.125398 -0.925566 0.84175" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.0925611 -0.80895 0.741994 -0.233367 -0.84338 0.853824" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.00442637 -0.669052 0.577022 -0.0669348 -0.696991 0.778538" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.0669348 -0.696991 0.778538 -0.0496517 -0.743879 0.927906" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.0669348 -0.696991 0.778538 -0.12334 -0.657091 0.907668" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.0669348 -0.696991 0.778538 -0.111077 -0.654966 0.917142" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.314672 0.0978359 -0.549799 0.496001" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00848528" fromto="0.0978359 -0.549799 0.496001 0.123129 -0.588805 0.645182" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.006" fromto="0.123129 -0.588805 0.645182 0.188438 -0.563551 0.725275" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.006" fromto="0.123129 -0.588805 0.645182 0.180232 -0.59834 0.720337" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00848528" fromto="0.0978359 -0.549799 0.496001 0.177672 -0.485732 0.570627" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.177672 -0.485732 0.570627 0.192898 -0.435295 0.633963" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.177672 -0.485732 0.570627 0.240002 -0.438771 0.592338" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.177672 -0.485732 0.570627 0.237232 -0.437686 0.584427" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.003" fromto="-0.0940435 -0.381321 0.749232 0.0129194 -0.398374 0.609259" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0782123 0.0281079 0.001" pos="0.0214456 -0.645639 0.924752" quat="0.13604 0.347704 -0.0939893 0.922909" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0495247 0.0182715 0.001" pos="-0.0585842 -0.653393 0.954632" quat="0.944002 -0.124991 -0.304119 -0.0273609" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0560938 0.0208564 0.001" pos="-0.233965 -0.471981 0.635039" quat="0.714806 0.363107 -0.0629341 0.594344" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0650083 0.0220382 0.001" pos="0.10824 -0.542357 0.975792" quat="0.925516 -0.169046 -0.134113 0.31122" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0552578 0.018818 0.001" pos="-0.321726 -0.572024 0.601244" quat="0.23224 -0.290016 0.191344 -0.908484" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0403486 0.015 0.001" pos="-0.116936 -0.334918 0.679252" quat="0.812801 0.100257 -0.525068 0.231529" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0914472 0.0279099 0.001" pos="-0.0352848 -0.667624 0.993164" quat="0.135924 -0.331611 0.568728 -0.740343" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0702544 0.0219585 0.001" pos="0.21761 -0.362964 0.597173" quat="0.803923 0.0217078 0.273162 0.527844" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.111497 0.0371697 0.001" pos="-0.236978 -0.711482 0.910779" quat="0.219161 -0.000170862 -0.0845438 -0.972019" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.111986 0.039096 0.001" pos="-0.0032855 -0.92778 0.802684" quat="0.913319 -0.262927 6.45562e-05 -0.310995" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.117361 0.0428643 0.001" pos="-0.334241 -0.862389 0.773041" quat="0.236432 0.210068 0.525276 -0.789973" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0489628 0.0160238 0.001" pos="0.0862326 -0.732201 0.912176" quat="0.574104 0.18728 -0.385787 -0.697495" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0453593 0.0178776 0.001" pos="-0.304777 -0.57869 0.609125" quat="0.245637 0.0221549 0.508005 -0.82529" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.116524 0.0456821 0.001" pos="-0.163716 -0.743235 0.891732" quat="0.205447 0.638701 0.251197 0.697676" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0741256 0.0309011 0.001" pos="-0.283043 -0.459431 0.61681" quat="0.627771 0.193875 -0.18875 0.729855" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0424818 0.0158257 0.001" pos="-0.119666 -0.974657 0.812402" quat="0.732716 0.11397 0.251672 -0.621931" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.107445 0.0363955 0.001" pos="0.072722 -0.61 1.03944" quat="0.389755 0.358354 -0.0622367 0.84605" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0989025 0.0370935 0.001" pos="-0.223202 -0.454832 0.656609" quat="0.628523 0.422003 0.115502 0.643064" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0758613 0.0288072 0.001" pos="-0.0373918 -0.58573 0.926911" quat="0.158677 0.0478589 0.203113 0.965026" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0425691 0.015 0.001" pos="-0.16506 -0.792978 0.843557" quat="0.649248 0.208057 -0.445457 0.580308" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0575796 0.0176461 0.001" pos="-0.266317 -0.584511 0.631851" quat="0.357131 -0.0602922 -0.14473 0.920802" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.117398 0.0396045 0.001" pos="0.0920287 -0.364602 0.605402" quat="0.377058 0.0498939 0.124952 0.916365" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.124252 0.0493847 0.001" pos="-0.346672 -0.630768 0.536799" quat="0.322069 0.0470172 0.149038 -0.933728" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0587554 0.0213987 0.001" pos="0.220853 -0.397949 0.638351" quat="0.679423 0.123892 -0.404533 0.59949" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0784142 0.0317844 0.001" pos="-0.302159 -0.63171 0.624341" quat="0.443369 -0.0840474 0.116549 -0.884747" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0783327 0.0301554 0.001" pos="-0.311486 -0.821961 0.80746" quat="0.105891 -0.265126 -0.0505625 0.957047" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0642103 0.0287011 0.001" pos="-0.048234 -0.822902 0.922649" quat="0.606904 0.374989 -0.327951 -0.619273" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0608114 0.0184083 0.001" pos="0.278507 -0.481164 0.607382" quat="0.948082 0.193239 -0.223674 -0.117341" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.086949 0.0338865 0.001" pos="0.135623 -0.504209 0.78232" quat="0.215104 0.484383 0.276758 0.801566" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0887732 0.0371769 0.001" pos="-0.192863 -0.365537 0.547065" quat="0.0891499 -0.250078 0.0407325 0.963252" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.100216 0.0332293 0.001" pos="-0.115922 -0.31615 0.750624" quat="0.790692 0.132728 -0.559651 0.209714" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0689202 0.0300421 0.001" pos="-0.197693 -0.686369 0.892373" quat="0.152936 0.00923964 0.0343241 -0.987597" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.119276 0.0493228 0.001" pos="-0.164955 -0.269726 0.821522" quat="0.507921 0.103056 -0.0519303 0.853639" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0511636 0.0226953 0.001" pos="0.255393 -0.404501 0.530146" quat="0.788072 -0.127232 0.457228 0.392042" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0806692 0.0349814 0.001" pos="-0.329413 -0.582455 0.520529" quat="0.224761 0.269902 -0.0370165 -0.935556" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0741623 0.0233199 0.001" pos="-0.210232 -0.511495 0.690148" quat="0.799894 0.284764 -0.314863 0.424193" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.094382 0.0390405 0.001" pos="0.134429 -0.621409 1.02737" quat="0.910378 -0.277085 -0.209568 -0.22476" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.111778 0.0370135 0.001" pos="-0.214727 -0.383339 0.800745" quat="0.124168 -0.124075 -0.525668 -0.832383" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0595983 0.0263337 0.001" pos="-0.0921246 -0.801557 0.917605" quat="0.470338 -0.0745816 0.0751837 -0.876109" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0483753 0.0151284 0.001" pos="-0.0663794 -0.613886 0.924087" quat="0.893423 0.158531 -0.0915231 0.410228" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0735586 0.0251942 0.001" pos="-0.228647 -0.46013 0.647191" quat="0.794027 0.119083 -0.270409 0.531243" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0711302 0.0246496 0.001" pos="-0.269245 -0.455142 0.586425" quat="0.603366 0.294438 0.174792 0.72021" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.111391 0.0463128 0.001" pos="-0.277107 -0.929378 0.762298" quat="0.0906373 0.422862 -0.478985 -0.763902" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.112986 0.0492801 0.001" pos="0.165959 -0.566161 0.871514" quat="0.89133 -0.184919 -0.191981 0.366714" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0911501 0.0396567 0.001" pos="-0.289688 -0.655592 0.563442" quat="0.14854 0.0983975 0.164683 -0.97012" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.108159 0.0430833 0.001" pos="-0.210834 -0.94134 0.917419" quat="0.73822 -0.107424 -0.300909 -0.594092" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0672885 0.024058 0.001" pos="0.276433 -0.414744 0.524627" quat="0.852175 -0.141613 0.428658 0.264566" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0408102 0.015 0.001" pos="-0.0939766 -0.341108 0.655151" quat="0.661161 0.529444 -0.183585 0.49885" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0959688 0.0384251 0.001" pos="-0.0568068 -0.935376 0.928428" quat="0.774296 0.457737 -0.398779 0.178657" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0564422 0.018433 0.001" pos="0.207386 -0.371939 0.604295" quat="0.746051 -0.211665 0.101522 0.623137" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0443871 0.0161982 0.001" pos="-0.254689 -0.592515 0.535566" quat="0.298655 0.148821 0.0987477 -0.9375" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0989864 0.0334828 0.001" pos="0.126219 -0.536477 0.922915" quat="0.831582 -0.37158 -0.239605 0.336139" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0727303 0.0272788 0.001" pos="-0.094677 -0.731401 0.946757" quat="0.741118 -0.0425076 -0.375576 -0.55487" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0744638 0.02794 0.001" pos="0.0998876 -0.519793 0.971063" quat="0.850062 -0.27666 -0.165861 0.416347" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0565905 0.0223893 0.001" pos="0.196799 -0.672669 0.954106" quat="0.908401 -0.407014 -0.00326489 0.0955859" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0997707 0.0385922 0.001" pos="0.0241141 -0.67467 0.995886" quat="-0.113002 0.323318 0.334224 0.878061" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0591299 0.0209361 0.001" pos="-0.255423 -0.875625 0.789552" quat="0.171127 0.27034 0.195234 -0.9271" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0496816 0.0151787 0.001" pos="0.0379409 -0.551994 0.919607" quat="0.638879 -0.0946896 -0.070653 0.760181" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.102646 0.0343629 0.001" pos="0.108081 -0.643302 0.79116" quat="0.36401 -0.358002 -0.266167 -0.81761" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0703541 0.0268605 0.001" pos="0.0314197 -0.517564 0.966957" quat="0.629951 0.204809 0.266553 0.700118" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0474289 0.0155465 0.001" pos="-0.00393381 -0.571643 0.942603" quat="0.287342 -0.144076 -0.375188 0.869431" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0558555 0.0220242 0.001" pos="0.0147768 -0.760888 0.910637" quat="0.948567 -0.267516 0.0236281 -0.167625" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0829364 0.0272136 0.001" pos="0.196703 -0.630012 0.921647" quat="0.963443 0.117079 0.00680361 0.240883" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0875534 0.0374199 0.001" pos="-0.212998 -0.406641 0.62631" quat="0.199559 0.0800356 -0.6116 -0.761391" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.096953 0.0363116 0.001" pos="0.00245582 -0.672422 1.03581" quat="0.441025 -0.338423 0.0335456 -0.830567" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.120417 0.0480141 0.001" pos="0.0170533 -0.240305 0.606386" quat="0.925845 0.0694791 0.117898 0.352256" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0517389 0.0200428 0.001" pos="-0.0992061 -0.977973 0.812697" quat="0.821365 0.116836 0.159537 -0.53503" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0804957 0.030272 0.001" pos="-0.307899 -0.513761 0.655991" quat="0.123701 0.539258 0.0110722 0.832932" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.114511 0.0488124 0.001" pos="0.155995 -0.807811 0.942288" quat="0.74048 -0.284936 0.248145 -0.55581" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.119102 0.0414856 0.001" pos="-0.199464 -0.950551 0.738839" quat="0.445714 0.346876 -0.17926 -0.805532" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0604081 0.0219507 0.001" pos="-0.0984656 -0.740116 0.884009" quat="0.599695 -0.263212 -0.115926 -0.746757" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0674285 0.0273869 0.001" pos="0.108714 -0.617334 0.996941" quat="0.429153 0.482013 0.160237 0.74687" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0811709 0.0251871 0.001" pos="-0.11217 -0.55886 0.913771" quat="0.68182 0.171578 0.197606 0.683106" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.108118 0.0472811 0.001" pos="0.12126 -0.798048 0.918295" quat="0.690458 -0.263643 0.23221 -0.632328" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.058268 0.0251401 0.001" pos="0.263279 -0.436813 0.657059" quat="0.770022 -0.327387 -0.52237 -0.164358" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0640789 0.0253666 0.001" pos="-0.0961837 -0.315137 0.561213" quat="0.643702 -0.291914 -0.0344677 0.706573" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0602934 0.018437 0.001" pos="0.075085 -0.664269 1.01006" quat="0.0184308 0.39763 0.311095 0.863001" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0673169 0.0299237 0.001" pos="0.160405 -0.385449 0.57862" quat="0.465875 -0.361788 -0.27306 0.759939" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0629991 0.021981 0.001" pos="-0.194506 -0.799445 0.867307" quat="0.21931 0.554314 0.259716 0.759728" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.118836 0.0460482 0.001" pos="0.0187949 -0.648963 1.01656" quat="0.276494 0.261668 -0.444799 0.8107" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0694794 0.0270443 0.001" pos="0.0899006 -0.516287 0.977871" quat="0.830061 0.274332 0.139465 0.465069" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0779501 0.0241169 0.001" pos="0.229159 -0.374233 0.579127" quat="0.845856 -0.043327 0.214151 0.48661" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0965987 0.0339135 0.001" pos="-0.0561406 -0.624011 0.958004" quat="0.0723092 -0.131516 0.158113 -0.975948" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0940507 0.033199 0.001" pos="-0.298594 -0.578233 0.604345" quat="0.258816 -0.00680676 0.177041 0.949539" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0577322 0.0225645 0.001" pos="-0.0489357 -0.890698 0.821835" quat="0.948854 -0.0769518 -0.220775 -0.212161" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0918751 0.0296402 0.001" pos="-0.0700432 -0.482818 0.835988" quat="0.814801 -0.0833425 -0.0995156 -0.565022" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0797621 0.0251329 0.001" pos="0.221222 -0.67644 0.694615" quat="0.861461 0.137003 0.0116444 -0.488856" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.071757 0.0247354 0.001" pos="-0.169892 -0.442184 0.800698" quat="0.342354 0.0728928 -0.233388 -0.907199" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0829624 0.0253783 0.001" pos="-0.00832687 -0.663484 0.902257" quat="0.953778 0.0533257 -0.284148 0.0820006" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0709742 0.0231496 0.001" pos="-0.206772 -0.513155 0.680714" quat="0.776807 0.340035 -0.27875 0.450828" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0901415 0.0320195 0.001" pos="-0.0664255 -0.859125 0.886657" quat="0.834165 -0.0667684 -0.547422 -0.00629423" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.108644 0.0438365 0.001" pos="0.135949 -0.467677 0.770652" quat="0.529515 0.232404 -0.0991861 0.809793" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.056771 0.0178757 0.001" pos="0.228169 -0.370738 0.611895" quat="0.631529 0.136871 -0.0506933 0.761491" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0703644 0.0230012 0.001" pos="0.050848 -0.655546 1.0279" quat="0.698677 -0.211774 -0.239535 -0.64002" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.120595 0.0370271 0.001" pos="-0.00859757 -0.273441 0.790746" quat="0.85605 0.328583 0.0405704 0.396946" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.110426 0.0381392 0.001" pos="-0.107013 -0.984127 0.734658" quat="0.680554 0.237369 0.151215 -0.676488" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0643322 0.0247872 0.001" pos="0.124902 -0.585133 0.914106" quat="0.795021 0.556522 0.0150811 0.240826" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0856224 0.0349978 0.001" pos="0.0661871 -0.519114 0.912876" quat="0.566667 0.509043 0.435108 0.480047" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0548753 0.0184883 0.001" pos="-0.272575 -0.476667 0.601798" quat="0.660528 -0.0199709 -0.377421 0.648735" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0980048 0.0391942 0.001" pos="-0.31717 -0.641108 0.595966" quat="0.0630068 0.10779 0.208146 -0.970096" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.080854 0.0328702 0.001" pos="0.311109 -0.484974 0.575049" quat="0.940019 -0.284027 0.0837507 -0.169351" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0522012 0.022871 0.001" pos="0.143931 -0.390926 0.631314" quat="0.374333 -0.0312178 -0.0846758 0.922892" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0742306 0.0313332 0.001" pos="0.299663 -0.454784 0.527444" quat="0.940856 -0.0240643 0.332119 -0.0625033" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0881232 0.0359837 0.001" pos="0.272277 -0.378764 0.602605" quat="0.932969 -0.130536 0.10689 0.317967" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0518949 0.0193621 0.001" pos="-0.248977 -0.540465 0.501864" quat="0.24086 -0.442249 0.168014 0.847451" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0589601 0.0197106 0.001" pos="-0.225889 -0.564078 0.640305" quat="0.590222 0.124702 -0.0782387 0.793704" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.124067 0.05 0.001" pos="-0.255246 -0.683607 0.884712" quat="0.0774116 0.0548942 -0.12893 -0.987102" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0812879 0.0323527 0.001" pos="-0.13964 -0.689767 0.887986" quat="0.0798713 0.279422 0.238332 0.926683" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0637945 0.0246455 0.001" pos="-0.197741 -0.680486 0.902586" quat="0.145657 -0.0166468 0.231008 -0.961843" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0441114 0.0182161 0.001" pos="0.211236 -0.612769 0.670729" quat="0.959005 -0.133379 0.21485 -0.1279" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0813746 0.0332384 0.001" pos="-0.134927 -0.628074 0.679617" quat="0.893057 -0.211196 -0.38992 -0.0762024" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0642731 0.0223391 0.001" pos="0.258495 -0.405618 0.517236" quat="0.808864 -0.0764304 0.486079 0.321908" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0461384 0.0159382 0.001" pos="-0.0411462 -0.325373 0.676036" quat="0.909359 0.00947831 -0.413397 0.0456084" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0585432 0.0211686 0.001" pos="-0.114125 -0.728234 0.915427" quat="0.612846 -0.138122 -0.24834 -0.737339" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0875987 0.0278265 0.001" pos="-0.0341908 -0.668041 0.948919" quat="0.248805 -0.175826 0.0680766 -0.950025" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0838394 0.0253348 0.001" pos="-0.18698 -0.872002 0.711046" quat="0.263603 0.318242 -0.0193799 -0.910417" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.124901 0.0464116 0.001" pos="-0.271933 -0.95514 0.760994" quat="0.415666 0.250926 0.0942692 -0.869121" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0679117 0.0289321 0.001" pos="-0.194234 -0.376582 0.699611" quat="0.365481 -0.306358 -0.232815 -0.847564" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0789328 0.0351883 0.001" pos="-0.038614 -0.279438 0.569466" quat="0.831497 -0.119723 0.192117 0.507317" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.107742 0.0395987 0.001" pos="-0.285119 -0.776562 0.852964" quat="0.359233 0.126633 0.0974855 0.919463" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0929503 0.0342956 0.001" pos="-0.175045 -0.854629 0.935318" quat="0.758168 0.100731 -0.635194 0.107534" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0539689 0.0208881 0.001" pos="-0.0530972 -0.36067 0.812805" quat="0.888813 0.231293 -0.357133 0.17021" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.12299 0.0455926 0.001" pos="-0.182842 -0.905036 0.688099" quat="0.43745 0.132715 0.253318 -0.852557" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0623189 0.0250429 0.001" pos="-0.206011 -0.375334 0.678023" quat="0.304143 -0.197626 -0.159937 -0.918075" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0533672 0.0207307 0.001" pos="-0.223966 -0.787518 0.787862" quat="0.294399 -0.179681 -0.141176 0.927962" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0868386 0.0302324 0.001" pos="0.226589 -0.517859 0.690188" quat="0.895079 0.157333 0.0923186 0.406887" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0551998 0.0219036 0.001" pos="-0.269572 -0.61982 0.625282" quat="0.506392 -0.17005 0.0787802 -0.841691" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0754809 0.0256804 0.001" pos="-0.151838 -0.624253 0.698642" quat="0.912376 0.0658395 -0.395068 0.0845908" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.120722 0.0435092 0.001" pos="0.0273585 -0.464744 0.93236" quat="0.599359 -0.250525 -0.209258 0.730901" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0725507 0.022696 0.001" pos="-0.0904565 -0.298711 0.679894" quat="0.841395 0.17383 -0.278295 0.429406" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0764681 0.0312457 0.001" pos="-0.215849 -0.304092 0.589372" quat="0.214767 -0.29774 0.0643848 0.927944" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0531583 0.0195454 0.001" pos="0.290127 -0.450654 0.544793" quat="0.894183 0.316204 0.256195 -0.186591" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0568935 0.0214265 0.001" pos="-0.206521 -0.853113 0.750321" quat="0.101777 0.307285 -0.0522357 -0.944716" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0739291 0.0258635 0.001" pos="0.098346 -0.528092 0.936795" quat="0.876372 -0.0540331 -0.045751 0.476402" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0574706 0.0214121 0.001" pos="0.0777603 -0.635637 1.0199" quat="0.770331 -0.362126 -0.155867 -0.501159" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0508951 0.0220848 0.001" pos="-0.0473193 -0.296099 0.589345" quat="0.856644 0.0365599 0.255878 0.446487" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0563548 0.0252705 0.001" pos="-0.205522 -0.930922 0.822962" quat="0.619283 0.252444 -0.180657 -0.721196" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0786165 0.029003 0.001" pos="0.239398 -0.355131 0.550491" quat="0.686 -0.164637 0.159614 0.690523" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0822544 0.0255151 0.001" pos="-0.295935 -0.621595 0.615688" quat="0.17728 0.0936828 0.22124 0.954384" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0786184 0.0253244 0.001" pos="0.0528389 -0.667086 1.01893" quat="0.719497 -0.119423 -0.320552 -0.604407" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0815807 0.0319899 0.001" pos="-0.0467056 -0.589225 0.94006" quat="0.103961 0.0657241 0.344634 0.930645" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.102167 0.0323951 0.001" pos="-0.345958 -0.513823 0.574459" quat="0.185524 -0.207828 -0.020283 0.960196" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.11845 0.0391004 0.001" pos="-0.231624 -0.967441 0.902966" quat="0.651078 -0.28745 0.0271151 -0.701951" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.0552086 0.01685 0.001" pos="0.176655 -0.623522 0.74836" quat="0.547391 -0.498151 0.0163991 -0.672265" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.0664283 0.023012 0.001" pos="-0.281851 -0.469567 0.616899" quat="0.547928 0.352942 -0.0357332 0.757582" material="leaf"/>
    <geom name="leaf_145" type="ellipsoid" size="0.0929326 0.0393886 0.001" pos="0.0552095 -0.729947 0.949341" quat="0.944621 -0.305718 -0.115168 0.0310507" material="leaf"/>
    <geom name="leaf_146" type="ellipsoid" size="0.114497 0.0422907 0.001" pos="-0.0741977 -0.507428 0.810339" quat="0.698163 -0.34009 0.140917 -0.614044" material="leaf"/>
    <geom name="leaf_147" type="ellipsoid" size="0.0691392 0.0264701 0.001" pos="0.291971 -0.435233 0.520577" quat="0.786597 -0.454487 0.353615 0.222852" material="leaf"/>
    <geom name="leaf_148" type="ellipsoid" size="0.122062 0.0370013 0.001" pos="-0.272292 -0.380531 0.618332" quat="0.143799 -0.00535498 0.441543 -0.885626" material="leaf"/>
    <geom name="leaf_149" type="ellipsoid" size="0.0467451 0.0162924 0.001" pos="-0.16995 -0.620663 0.891277" quat="0.323699 -0.113641 0.0462758 0.93817" material="leaf"/>
    <geom name="leaf_150" type="ellipsoid" size="0.0750558 0.0238636 0.001" pos="-0.296887 -0.471939 0.511229" quat="0.283799 -0.524388 -0.250439 0.762729" material="leaf"/>
    <geom name="leaf_151" type="ellipsoid" size="0.114886 0.0464756 0.001" pos="-0.126107 -0.956143 0.705173" quat="0.57155 0.298789 0.0909334 -0.758806" material="leaf"/>
    <geom name="leaf_152" type="ellipsoid" size="0.0954388 0.0311222 0.001" pos="0.00332807 -0.641604 0.895711" quat="0.881447 -0.0742801 -0.283593 0.370281" material="leaf"/>
    <geom name="leaf_153" type="ellipsoid" size="0.0744174 0.0286085 0.001" pos="0.278884 -0.411445 0.628206" quat="0.960378 -0.241838 -0.00136122 0.138519" material="leaf"/>
    <geom name="leaf_154" type="ellipsoid" size="0.103684 0.0423559 0.001" pos="0.0335287 -0.491799 0.90523" quat="0.612127 -0.218283 -0.169958 0.740788" material="leaf"/>
    <geom name="leaf_155" type="ellipsoid" size="0.0730118 0.0296003 0.001" pos="0.187554 -0.626406 0.784918" quat="0.626562 -0.34001 -0.202238 -0.6715" material="leaf"/>
    <geom name="leaf_156" type="ellipsoid" size="0.0703756 0.0310519 0.001" pos="-0.288551 -0.575527 0.50399" quat="0.28052 0.267859 0.375541 -0.841741" material="leaf"/>
    <geom name="leaf_157" type="ellipsoid" size="0.0649238 0.0245798 0.001" pos="-0.187381 -0.938148 0.84951" quat="0.535217 -0.529081 0.35501 -0.554602" material="leaf"/>
    <geom name="leaf_158" type="ellipsoid" size="0.0946318 0.0400549 0.001" pos="0.0418953 -0.770192 0.864385" quat="0.973381 0.0673881 -0.0236921 -0.217778" material="leaf"/>
    <geom name="leaf_159" type="ellipsoid" size="0.12189 0.0403162 0.001" pos="0.12521 -0.705011 0.987152" quat="0.870007 0.129368 -0.363116 -0.307405" material="leaf"/>
    <geom name="leaf_160" type="ellipsoid" size="0.080531 0.0326304 0.001" pos="-0.249446 -0.466292 0.608014" quat="0.590621 0.236612 0.228095 0.73699" material="leaf"/>
    <geom name="leaf_161" type="ellipsoid" size="0.0617832 0.0216383 0.001" pos="0.0544957 -0.715607 0.94888" quat="0.381182 -0.0679317 -0.479553 -0.787473" material="leaf"/>
    <geom name="leaf_162" type="ellipsoid" size="0.0552788 0.0197822 0.001" pos="-0.125312 -0.717852 0.936612" quat="0.603403 -0.0365225 -0.359809 -0.71071" material="leaf"/>
    <geom name="leaf_163" type="ellipsoid" size="0.0573449 0.0219136 0.001" pos="-0.0192844 -0.614591 0.973375" quat="0.143612 -0.124678 -0.0826688 -0.978262" material="leaf"/>
    <geom name="leaf_164" type="ellipsoid" size="0.0693848 0.0270772 0.001" pos="-0.0636756 -0.601422 0.847193" quat="0.738664 -0.339482 -0.331897 0.47851" material="leaf"/>
    <geom name="leaf_165" type="ellipsoid" size="0.101389 0.0380219 0.001" pos="-0.0751417 -0.742076 0.958367" quat="0.79406 -0.136734 -0.360038 -0.47026" material="leaf"/>
    <geom name="leaf_166" type="ellipsoid" size="0.0912553 0.0282412 0.001" pos="-0.300061 -0.61849 0.532888" quat="0.246474 0.215032 -0.308497 -0.89322" material="leaf"/>
    <geom name="leaf_167" type="ellipsoid" size="0.0420272 0.0159645 0.001" pos="0.211902 -0.455252 0.630238" quat="0.746738 0.266739 -0.491223 0.360461" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0875021 -0.333784 0.3" quat="0.940969 0 0 -0.338492" material="board"/>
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
    <body name="avocado" pos="0.0224979 -0.373784 0.522259" quat="0.99415 0.103593 -0.0305673 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0195213 0.0195213 0.0213508" pos="0 0 -0.00283076" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0165865 0.0165865 0.0204589" pos="0 0 0.00372265" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0221815 -0.000457484 -0.000675752 0.0449932" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000457484 -0.000675752 0.0449932 -0.00182994 -0.00270301 0.0678049" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00182994 -0.00270301 0.0678049 -0.00411736 -0.00608177 0.0906166" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0018654 -0.112613 0.552333" xyaxes="-0.999994 0.00333888 0 -0.000374949 -0.112297 0.993675" fovy="69.4"/>
  </worldbody>
</mujoco>
