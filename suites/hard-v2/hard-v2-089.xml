<mujoco model="hard-v2-089">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.306258" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.306258 0.153454 -0.531357 0.533936" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.153454 -0.531357 0.533936 0.25438 -0.428444 0.693403" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.25438 -0.428444 0.693403 0.331884 -0.413973 0.802064" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.25438 -0.428444 0.693403 0.28299 -0.398133 0.841345" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.25438 -0.428444 0.693403 0.293919 -0.337511 0.772621" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.153454 -0.531357 0.533936 0.295826 -0.617583 0.629637" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.295826 -0.617583 0.629637 0.384877 -0.616035 0.71176" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.295826 -0.617583 0.629637 0.386257 -0.718081 0.667324" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.295826 -0.617583 0.629637 0.435064 -0.630599 0.683876" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.306258 0.0147346 -0.464285 0.494842" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.0069282" fromto="0.0147346 -0.464285 0.494842 0.0218286 -0.479791 0.620647" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.0218286 -0.479791 0.620647 0.0600854 -0.499394 0.696355" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.0218286 -0.479791 0.620647 -0.00335704 -0.468006 0.713557" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.0147346 -0.464285 0.494842 -0.0295444 -0.361876 0.587935" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.0295444 -0.361876 0.587935 -0.0743593 -0.279473 0.620431" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.0295444 -0.361876 0.587935 -0.0628663 -0.267868 0.629319" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.0147346 -0.464285 0.494842 -0.043949 -0.419268 0.609638" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.043949 -0.419268 0.609638 -0.122064 -0.407293 0.68322" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.043949 -0.419268 0.609638 -0.0708264 -0.406764 0.712683" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.306258 -0.0901539 -0.527731 0.496805" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="-0.0901539 -0.527731 0.496805 -0.222445 -0.495873 0.589201" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.006" fromto="-0.222445 -0.495873 0.589201 -0.305256 -0.50955 0.656059" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="-0.222445 -0.495873 0.589201 -0.268444 -0.433475 0.658281" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00848528" fromto="-0.0901539 -0.527731 0.496805 -0.169415 -0.590882 0.637206" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="-0.169415 -0.590882 0.637206 -0.210748 -0.576185 0.745564" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="-0.169415 -0.590882 0.637206 -0.205558 -0.587754 0.735339" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.012" fromto="0.01 -0.5 0.306258 0.0109432 -0.581181 0.514614" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00848528" fromto="0.0109432 -0.581181 0.514614 0.0608316 -0.61564 0.664497" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.006" fromto="0.0608316 -0.61564 0.664497 0.10289 -0.584316 0.77549" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.006" fromto="0.0608316 -0.61564 0.664497 0.0483957 -0.6375 0.760915" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00848528" fromto="0.0109432 -0.581181 0.514614 0.05751 -0.687584 0.612835" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.05751 -0.687584 0.612835 0.0901868 -0.767555 0.643539" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.05751 -0.687584 0.612835 0.118753 -0.749049 0.648337" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.05751 -0.687584 0.612835 0.108725 -0.732773 0.696126" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.003" fromto="0.00434495 -0.47161 0.685144 0.0290819 -0.372615 0.679292" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.072725 0.0283778 0.001" pos="0.340972 -0.491818 0.841475" quat="0.660885 -0.339159 0.00367316 -0.669469" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.10582 0.0420242 0.001" pos="-0.384364 -0.582317 0.600885" quat="0.235686 0.342157 -0.285149 -0.863754" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0838482 0.0259528 0.001" pos="0.392791 -0.737587 0.577003" quat="0.773423 0.262348 0.367659 -0.444766" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0916624 0.0361937 0.001" pos="-0.296394 -0.630056 0.724203" quat="0.242823 0.0441431 -0.167134 -0.954544" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.109366 0.0401543 0.001" pos="0.2812 -0.319189 0.853804" quat="0.574902 0.10027 -0.341433 0.736789" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0655356 0.0231731 0.001" pos="0.156408 -0.536144 0.74487" quat="0.910499 -0.195036 0.0301202 0.363379" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0479416 0.0211154 0.001" pos="-0.113981 -0.263468 0.600156" quat="0.220827 -0.0913801 0.496618 0.834419" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.104977 0.0423838 0.001" pos="0.445507 -0.738872 0.671336" quat="0.82051 -0.108954 0.0704007 -0.556719" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0590756 0.0253622 0.001" pos="-0.0402655 -0.217081 0.599648" quat="0.77903 0.351056 0.352173 0.381898" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.11943 0.0445745 0.001" pos="0.018241 -0.196418 0.709244" quat="0.856167 0.262008 -0.230629 0.380972" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.107576 0.0410144 0.001" pos="-0.0399716 -0.558945 0.767439" quat="0.344201 0.0707223 -0.254045 0.901102" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.107907 0.0412848 0.001" pos="0.20014 -0.754957 0.618874" quat="0.996463 0.00699807 0.0571875 -0.0611734" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0960298 0.0373739 0.001" pos="0.354534 -0.801309 0.611984" quat="0.643181 0.0132649 0.336541 -0.687664" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.050687 0.017432 0.001" pos="-0.325874 -0.45841 0.658596" quat="0.10787 -0.105563 0.331355 -0.931356" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0736264 0.0266207 0.001" pos="0.329633 -0.473361 0.77618" quat="0.914354 0.152697 -0.195502 -0.32003" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.121131 0.0401078 0.001" pos="0.0323438 -0.474084 0.812956" quat="0.474246 -0.126401 -0.483373 0.724889" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0588969 0.0258798 0.001" pos="-0.101849 -0.470938 0.732177" quat="0.532422 -0.0813724 -0.120284 -0.833929" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0549068 0.0196127 0.001" pos="-0.135072 -0.426353 0.702183" quat="0.12246 -0.0470461 0.252588 -0.958639" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0907143 0.0345785 0.001" pos="-0.0756876 -0.504519 0.75263" quat="0.690657 0.00058638 -0.274132 -0.669211" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0458997 0.0176317 0.001" pos="0.0996328 -0.610243 0.769848" quat="0.946761 0.0592174 -0.23456 0.212412" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0925641 0.0293428 0.001" pos="-0.0977349 -0.256618 0.722907" quat="0.299153 0.549407 -0.214985 0.74996" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0656757 0.0246969 0.001" pos="-0.207923 -0.415869 0.697691" quat="0.834322 0.340724 -0.266378 0.341843" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0963591 0.0329418 0.001" pos="0.215767 -0.313207 0.8567" quat="0.430861 0.142152 0.0415318 0.890184" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0460296 0.0185083 0.001" pos="0.380712 -0.67258 0.716567" quat="0.765804 -0.124537 -0.114401 -0.62044" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0480745 0.0170293 0.001" pos="0.471343 -0.580103 0.673273" quat="0.814727 0.351867 0.265778 0.376527" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0996758 0.0299842 0.001" pos="-0.086986 -0.393685 0.791548" quat="0.807577 0.027652 -0.581665 0.0933872" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0871 0.036115 0.001" pos="-0.148829 -0.296754 0.608324" quat="0.0690086 -0.00162733 0.130107 0.989094" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0747093 0.0241756 0.001" pos="-0.140784 -0.241626 0.593432" quat="0.0162387 -0.255845 -0.51997 0.814807" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0981308 0.0382191 0.001" pos="0.400183 -0.51089 0.702265" quat="0.796517 0.192837 0.0699967 0.568749" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0757295 0.0336803 0.001" pos="0.00198222 -0.364532 0.738826" quat="0.93952 -0.0303117 -0.233292 0.248915" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0444176 0.015 0.001" pos="0.424086 -0.683033 0.676164" quat="0.790203 0.227088 -0.202993 -0.531793" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.100098 0.0433369 0.001" pos="-0.0109533 -0.189129 0.601237" quat="0.860493 -0.139571 0.00435537 0.489952" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0824299 0.0252937 0.001" pos="0.385071 -0.355153 0.785491" quat="0.991674 -0.0580836 -0.101884 -0.0531908" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0693704 0.022049 0.001" pos="0.0244626 -0.805746 0.639921" quat="0.370331 -0.184731 0.32743 -0.849423" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0476444 0.0165913 0.001" pos="0.096253 -0.788844 0.61216" quat="0.671828 -0.0352739 0.349965 -0.651864" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.109912 0.0399022 0.001" pos="0.206646 -0.675657 0.657856" quat="0.987041 0.0245512 0.0225282 0.15697" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0974311 0.0363558 0.001" pos="-0.182606 -0.395079 0.709597" quat="0.0534195 0.00656935 0.370883 0.927119" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0452166 0.0174204 0.001" pos="-0.072594 -0.239381 0.576805" quat="0.689278 -0.169818 0.366018 0.601738" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0511963 0.0229805 0.001" pos="0.25102 -0.320594 0.820113" quat="0.240513 0.343698 -0.240708 0.875263" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0492177 0.017011 0.001" pos="0.317525 -0.355344 0.778245" quat="0.72101 0.222868 0.104833 0.647676" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0447079 0.0183512 0.001" pos="-0.242582 -0.625376 0.757045" quat="0.458507 -0.152278 0.0798874 -0.871895" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.113031 0.0393218 0.001" pos="0.230254 -0.585316 0.762466" quat="0.979234 0.196192 0.0491666 -0.0138407" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.10268 0.0358158 0.001" pos="0.168536 -0.793625 0.566952" quat="0.926815 0.00996133 0.322482 -0.192145" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0858626 0.0363081 0.001" pos="0.0139053 -0.249098 0.571598" quat="0.650156 0.595199 0.426962 0.201839" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.107835 0.0402115 0.001" pos="-0.281554 -0.346894 0.579325" quat="0.627169 -0.00543834 0.379003 0.680431" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.104026 0.0442162 0.001" pos="0.402669 -0.725542 0.695362" quat="0.833873 0.0281452 -0.0701018 -0.546762" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0536767 0.0224105 0.001" pos="-0.0951891 -0.257389 0.562834" quat="0.265078 -0.479326 -0.0593137 0.834543" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0738274 0.0325229 0.001" pos="-0.355024 -0.438704 0.643351" quat="0.00139713 0.0768562 -0.246342 -0.96613" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0831234 0.029903 0.001" pos="-0.202732 -0.371696 0.690335" quat="0.858813 0.285104 -0.0793401 0.418163" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0493296 0.0172753 0.001" pos="0.468552 -0.675325 0.651996" quat="0.857977 -0.155446 0.350703 -0.341642" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0731635 0.0226614 0.001" pos="-0.178284 -0.36978 0.631409" quat="0.229321 -0.257328 -0.0277144 0.93831" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.085571 0.0312732 0.001" pos="0.373001 -0.439584 0.858506" quat="0.767295 -0.598962 0.061179 -0.220817" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0688463 0.0273423 0.001" pos="-0.133033 -0.281846 0.65585" quat="0.0682243 0.199051 -0.216786 0.953272" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0976262 0.0313183 0.001" pos="-0.0744892 -0.372572 0.771214" quat="0.805082 0.0469678 -0.542724 0.23471" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0465869 0.0194236 0.001" pos="-0.153324 -0.444688 0.650041" quat="0.324897 0.0950998 0.177018 -0.924155" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0538457 0.0234739 0.001" pos="-0.153136 -0.63823 0.71928" quat="0.853607 -0.12489 -0.231702 -0.449524" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0426224 0.0185106 0.001" pos="0.142441 -0.543907 0.764388" quat="0.902066 -0.171653 0.0316761 0.394727" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.118301 0.0400936 0.001" pos="0.373869 -0.489577 0.832519" quat="0.899026 0.251298 -0.218254 -0.284548" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0533613 0.0231721 0.001" pos="0.404027 -0.551813 0.721625" quat="0.803516 0.0673068 -0.0520427 0.589172" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0509013 0.0193219 0.001" pos="0.308974 -0.355543 0.834193" quat="0.758403 -0.197609 -0.532802 -0.319215" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.11197 0.0439842 0.001" pos="-0.270117 -0.317072 0.607596" quat="0.701152 -0.0424169 0.244227 0.668536" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0420216 0.0157729 0.001" pos="-0.036261 -0.27005 0.648238" quat="0.815477 0.216196 -0.287567 0.45339" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0402027 0.015 0.001" pos="-0.259506 -0.386011 0.635252" quat="0.725777 0.159372 0.352674 0.568743" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.055845 0.019637 0.001" pos="0.365767 -0.746522 0.611038" quat="0.67277 0.240781 0.262197 -0.648581" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0531193 0.0220599 0.001" pos="0.128419 -0.691955 0.671669" quat="0.886367 0.246861 -0.305062 0.245663" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.124787 0.0379244 0.001" pos="-0.175427 -0.341162 0.647106" quat="0.872793 -0.0772425 -0.107577 0.469781" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.110155 0.0330469 0.001" pos="0.165113 -0.750597 0.554167" quat="0.903482 0.271938 0.228423 -0.239984" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0988201 0.0300753 0.001" pos="0.0678525 -0.832529 0.679529" quat="0.601364 -0.098064 0.111856 -0.785005" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0925497 0.0314445 0.001" pos="0.269541 -0.297208 0.817763" quat="0.679366 -0.0543637 -0.102265 0.724603" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0556337 0.0216532 0.001" pos="-0.0563812 -0.251432 0.696705" quat="0.727855 0.111016 -0.620791 0.269297" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0993066 0.0438376 0.001" pos="0.432181 -0.693951 0.751656" quat="0.874258 0.163636 -0.44812 0.0899153" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.120404 0.0389528 0.001" pos="-0.338609 -0.608478 0.72111" quat="0.0773682 0.0520271 0.00964495 -0.995597" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0674318 0.0246954 0.001" pos="-0.00936041 -0.222379 0.597868" quat="0.837191 -0.291992 0.00964881 0.462341" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.114981 0.0467133 0.001" pos="-0.0671686 -0.443277 0.783176" quat="0.787994 0.03098 -0.599965 -0.134709" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0471077 0.0190115 0.001" pos="-0.262339 -0.477975 0.681817" quat="0.566885 0.466204 -0.302727 0.60799" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0779326 0.0314496 0.001" pos="-0.0515367 -0.45931 0.711487" quat="0.574995 -0.498753 -0.230139 -0.606352" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0698841 0.0253201 0.001" pos="-0.0691903 -0.325798 0.696933" quat="0.684884 0.0266713 -0.0594127 0.725736" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0911522 0.035128 0.001" pos="0.492714 -0.541505 0.681216" quat="0.878301 -0.0114116 0.00805505 0.477903" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0495351 0.0189784 0.001" pos="0.00352611 -0.521262 0.70854" quat="0.300181 -0.27157 -0.175494 -0.897409" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0994697 0.0425058 0.001" pos="-0.298209 -0.610501 0.674465" quat="0.116776 0.0305181 0.0794209 -0.989507" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0963467 0.0400589 0.001" pos="-0.0209877 -0.185559 0.59342" quat="0.81865 -0.263582 -0.0160369 0.509979" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0460866 0.0168907 0.001" pos="0.38152 -0.634986 0.630443" quat="0.988291 -0.0746644 0.0775582 0.108124" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0754219 0.0333822 0.001" pos="0.376216 -0.353964 0.806274" quat="0.974722 -0.0706679 -0.183184 -0.106618" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0820634 0.0349133 0.001" pos="0.214192 -0.334771 0.863635" quat="0.31781 0.219702 0.201243 0.900127" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.107031 0.0382345 0.001" pos="0.295087 -0.291635 0.778428" quat="0.772266 -0.0606681 -0.0539141 0.630094" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0514461 0.0229659 0.001" pos="0.116199 -0.741014 0.577707" quat="0.848281 0.188641 0.364662 -0.334448" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0520928 0.0181077 0.001" pos="0.108224 -0.796416 0.607712" quat="0.653729 0.260751 0.118256 -0.700473" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0967743 0.0357501 0.001" pos="-0.0703842 -0.219664 0.532376" quat="0.657164 -0.214235 0.348922 0.632845" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.100341 0.0449463 0.001" pos="-0.0092924 -0.184313 0.624198" quat="0.883284 -0.0432799 -0.0412727 0.465008" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.095815 0.0313947 0.001" pos="0.104055 -0.755752 0.735366" quat="0.790447 0.0256696 -0.602426 -0.107781" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0750664 0.0248959 0.001" pos="0.138361 -0.769107 0.574399" quat="0.916519 0.00936125 0.342192 -0.206905" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0922455 0.0386852 0.001" pos="0.0780658 -0.605044 0.692302" quat="0.751397 -0.138676 0.141314 -0.629446" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0887245 0.037526 0.001" pos="-0.295 -0.613587 0.69622" quat="0.129949 -0.00939418 0.431779 -0.89252" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.123776 0.0375761 0.001" pos="0.0734703 -0.855745 0.724653" quat="0.54983 -0.185844 -0.236721 -0.779174" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0841508 0.0315632 0.001" pos="-0.187912 -0.483227 0.746902" quat="0.683548 0.331261 0.150341 0.632792" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.079466 0.0326885 0.001" pos="0.350108 -0.500586 0.828697" quat="0.767493 0.17168 -0.339402 -0.51603" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0957024 0.0318313 0.001" pos="0.291862 -0.50454 0.849985" quat="0.749852 -0.110829 -0.198039 -0.621466" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0540909 0.0169698 0.001" pos="0.0669772 -0.565491 0.686024" quat="0.754436 0.100488 -0.0639864 -0.645473" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0618179 0.0193372 0.001" pos="-0.299505 -0.399757 0.60033" quat="0.397928 -0.253912 0.106421 0.875132" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0841191 0.0290075 0.001" pos="0.366687 -0.34635 0.836079" quat="0.91234 -0.303636 -0.0724195 0.264948" material="leaf"/>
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
    <body name="avocado" pos="0.0231375 -0.354865 0.574949" quat="0.996151 0.0435449 0.0760678 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0181007 0.0181007 0.0226228" pos="0 0 -0.00222252" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0160213 0.0160213 0.0219226" pos="0 0 0.00292276" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0228454 -0.00111726 -0.000954596 0.0502906" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00111726 -0.000954596 0.0502906 -0.00446902 -0.00381838 0.0777358" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00446902 -0.00381838 0.0777358 -0.0100553 -0.00859136 0.105181" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.058953 -0.0346247 0.567849" xyaxes="-0.998312 0.0580845 0 0.00396429 0.0681351 0.997668" fovy="69.4"/>
  </worldbody>
</mujoco>
