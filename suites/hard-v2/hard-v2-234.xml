<mujoco model="hard-v2-234">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.308568" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.308568 0.0179309 -0.590644 0.476593" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0179309 -0.590644 0.476593 -0.0233903 -0.694149 0.573318" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0233903 -0.694149 0.573318 -0.0838851 -0.738154 0.658917" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0233903 -0.694149 0.573318 -0.0193166 -0.728862 0.666359" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.0233903 -0.694149 0.573318 -0.0639885 -0.736594 0.673585" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0179309 -0.590644 0.476593 0.0213227 -0.564756 0.589398" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.0213227 -0.564756 0.589398 -0.00553197 -0.531268 0.648185" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.0213227 -0.564756 0.589398 0.0317709 -0.507662 0.657105" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.0213227 -0.564756 0.589398 -0.00277147 -0.57226 0.668395" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.308568 0.111713 -0.485997 0.475138" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.0069282" fromto="0.111713 -0.485997 0.475138 0.201953 -0.51778 0.592107" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.201953 -0.51778 0.592107 0.23769 -0.497926 0.673831" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.201953 -0.51778 0.592107 0.264858 -0.575511 0.672618" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="0.201953 -0.51778 0.592107 0.268308 -0.487281 0.684551" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="0.111713 -0.485997 0.475138 0.227914 -0.455429 0.509815" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.227914 -0.455429 0.509815 0.295675 -0.386307 0.51449" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.227914 -0.455429 0.509815 0.285444 -0.404185 0.545191" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.227914 -0.455429 0.509815 0.308231 -0.4311 0.496372" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="0.111713 -0.485997 0.475138 0.223174 -0.500392 0.53958" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.223174 -0.500392 0.53958 0.313165 -0.457627 0.564671" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.223174 -0.500392 0.53958 0.26845 -0.497077 0.607573" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.308568 -0.133238 -0.479237 0.551381" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="-0.133238 -0.479237 0.551381 -0.258191 -0.418661 0.653026" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.258191 -0.418661 0.653026 -0.29792 -0.336366 0.706407" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.258191 -0.418661 0.653026 -0.308777 -0.34281 0.711024" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="-0.133238 -0.479237 0.551381 -0.298729 -0.39415 0.662393" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.298729 -0.39415 0.662393 -0.389479 -0.403237 0.74129" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.298729 -0.39415 0.662393 -0.386116 -0.366526 0.676741" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.133238 -0.479237 0.551381 -0.294906 -0.414251 0.645893" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.294906 -0.414251 0.645893 -0.415855 -0.388166 0.673893" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.294906 -0.414251 0.645893 -0.39843 -0.426336 0.751404" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.003" fromto="0.01 -0.5 0.308568 0.0164242 -0.377227 0.694663" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.100414 0.0401513 0.001" pos="0.267906 -0.388699 0.660343" quat="0.78366 -0.162116 -0.0762085 0.5948" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.101302 0.0355822 0.001" pos="-0.177989 -0.721192 0.665107" quat="0.0574391 -0.0288959 -0.111999 0.991626" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0632231 0.0209552 0.001" pos="-0.351891 -0.401729 0.801102" quat="0.785759 0.0706183 -0.612261 0.0522732" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0925133 0.0325577 0.001" pos="0.258332 -0.596066 0.632744" quat="0.710287 -0.0819847 -0.211104 -0.666488" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0525414 0.0175857 0.001" pos="-0.266035 -0.294998 0.717808" quat="0.787764 -0.404769 -0.294701 0.358805" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0452085 0.015 0.001" pos="-0.448468 -0.413728 0.717574" quat="0.177695 -0.444511 0.13048 -0.868222" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.100368 0.0446024 0.001" pos="-0.00986046 -0.7639 0.736651" quat="0.851421 -0.246203 -0.376253 -0.269999" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.057703 0.0188423 0.001" pos="-0.0489756 -0.702821 0.703352" quat="0.686758 0.407959 -0.376361 0.469345" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0858488 0.036911 0.001" pos="-0.425938 -0.303781 0.635667" quat="0.555981 -0.16205 0.0560847 0.813314" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0945357 0.0385568 0.001" pos="0.00149573 -0.420024 0.605064" quat="0.592754 0.138483 0.456835 0.648665" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0493994 0.015474 0.001" pos="0.30699 -0.435703 0.438293" quat="0.782806 0.188385 0.579933 -0.124114" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0579406 0.023288 0.001" pos="0.281568 -0.419933 0.666839" quat="0.788626 0.0724563 0.144367 0.593277" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0676119 0.0235671 0.001" pos="-0.349282 -0.305301 0.653163" quat="0.230003 -0.413591 -0.181518 0.862028" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.123285 0.05 0.001" pos="-0.476293 -0.497927 0.689206" quat="0.422439 0.00731534 -0.20279 -0.883385" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0708116 0.0310338 0.001" pos="0.199814 -0.573338 0.682362" quat="0.562801 -0.278579 -0.181164 -0.756854" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0659752 0.022152 0.001" pos="0.272023 -0.358191 0.450517" quat="0.495126 -0.501095 0.0624597 0.707003" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.106661 0.0386937 0.001" pos="-0.244 -0.240213 0.718533" quat="0.808261 0.335339 0.15181 0.459582" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0747346 0.0241466 0.001" pos="-0.0377275 -0.481583 0.582045" quat="0.4494 -0.182485 0.049799 0.873075" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0593101 0.0232832 0.001" pos="0.360164 -0.467898 0.517631" quat="0.882244 0.386564 -0.216825 -0.158745" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.106579 0.0444724 0.001" pos="0.248202 -0.540302 0.787788" quat="0.371371 0.541833 -0.22582 0.719379" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0627602 0.0238938 0.001" pos="0.0542414 -0.712272 0.64353" quat="0.980423 0.153407 -0.120818 0.0252971" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0976768 0.0348416 0.001" pos="0.089989 -0.731432 0.677857" quat="0.97162 -0.208386 -0.0980187 -0.0540632" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.122308 0.05 0.001" pos="0.295892 -0.30499 0.405509" quat="0.683232 -0.206102 0.408268 0.569239" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.062016 0.0264358 0.001" pos="0.318989 -0.452861 0.575372" quat="0.935303 -0.117981 0.0855321 0.322448" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0752309 0.0330306 0.001" pos="0.355697 -0.426302 0.491517" quat="0.766936 -0.384043 0.331976 0.392571" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0570826 0.0247532 0.001" pos="-0.271507 -0.281616 0.672362" quat="0.810313 0.0643836 0.294134 0.502726" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0863716 0.0387502 0.001" pos="-0.383405 -0.329469 0.662273" quat="0.112914 -0.171734 0.00970395 0.978603" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0899122 0.0374785 0.001" pos="-0.344039 -0.480049 0.776613" quat="0.447885 -0.586412 0.151281 -0.657749" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0945316 0.0330766 0.001" pos="-0.463896 -0.327148 0.596653" quat="0.213847 -0.484731 -0.212396 0.821093" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0559175 0.0172295 0.001" pos="-0.34324 -0.328126 0.630481" quat="0.507074 -0.329053 -0.0151195 0.796474" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0657558 0.026274 0.001" pos="0.0036171 -0.436797 0.630514" quat="0.56498 0.0805198 0.394074 0.720431" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0699026 0.0260757 0.001" pos="-0.44765 -0.420802 0.654922" quat="0.358288 -0.0961662 0.557903 -0.742379" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0550088 0.0237787 0.001" pos="-0.0501977 -0.795093 0.653662" quat="0.790678 0.176958 -0.224246 -0.541505" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.124315 0.0377536 0.001" pos="0.421251 -0.512017 0.495622" quat="0.937534 -0.0946029 0.282462 -0.17971" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0479943 0.0170765 0.001" pos="-0.0656411 -0.573556 0.664651" quat="0.00563532 0.0309501 -0.152484 -0.987805" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0573942 0.0196793 0.001" pos="-0.313397 -0.375221 0.752903" quat="-0.045524 -0.542207 0.192751 -0.81657" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.093816 0.0321953 0.001" pos="-0.452585 -0.293915 0.633787" quat="0.520931 -0.244657 -0.0300587 0.817233" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.11551 0.03846 0.001" pos="0.347989 -0.498805 0.405992" quat="0.86665 0.0740104 0.394342 -0.296539" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.121746 0.0393393 0.001" pos="-0.426073 -0.392985 0.708984" quat="0.11063 -0.0263974 -0.310361 -0.94379" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.074777 0.0229417 0.001" pos="0.329298 -0.615073 0.625699" quat="0.915812 0.170857 0.218548 -0.290402" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0441011 0.0190723 0.001" pos="0.291945 -0.539858 0.711193" quat="0.848997 0.0914459 -0.342162 0.392132" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0494928 0.0156965 0.001" pos="-0.410402 -0.376673 0.622024" quat="0.022216 0.463888 -0.0618448 -0.883453" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0899954 0.0404244 0.001" pos="0.319436 -0.355561 0.429497" quat="0.766333 -0.0287501 0.404463 0.498314" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.108142 0.0456667 0.001" pos="0.305679 -0.422181 0.384649" quat="0.772738 -0.176815 0.564384 0.230396" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.124635 0.0489676 0.001" pos="-0.0909175 -0.85609 0.616266" quat="0.591308 0.121316 0.0198097 -0.797022" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0905098 0.0336719 0.001" pos="0.335991 -0.496594 0.643312" quat="0.892394 0.442868 0.084645 -0.0183372" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.068944 0.0221463 0.001" pos="0.268774 -0.347659 0.45439" quat="0.422109 -0.533417 -0.0911267 0.727314" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0517402 0.0214902 0.001" pos="-0.315343 -0.288507 0.672784" quat="0.640401 -0.201733 0.224917 0.706118" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0834089 0.0308753 0.001" pos="0.0310413 -0.660826 0.67754" quat="0.789973 0.14132 -0.269309 -0.532395" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0846635 0.0325563 0.001" pos="-0.435568 -0.294511 0.6768" quat="0.592587 -0.0868441 -0.156282 0.785413" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.102385 0.0333157 0.001" pos="-0.424527 -0.461223 0.670448" quat="0.361591 0.0409284 -0.122989 -0.923283" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0400896 0.015 0.001" pos="-0.4197 -0.405795 0.680439" quat="0.346774 -0.112957 0.171876 -0.915121" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0437779 0.0165795 0.001" pos="0.29714 -0.390621 0.466582" quat="0.650021 -0.41146 0.0339549 0.637981" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0614448 0.027398 0.001" pos="0.350723 -0.391417 0.461694" quat="0.904744 0.203687 0.355351 -0.116945" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.112756 0.0472673 0.001" pos="-0.117503 -0.585866 0.676522" quat="0.23237 -0.088207 -0.112058 -0.962116" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.122484 0.0467078 0.001" pos="0.0930572 -0.582001 0.7436" quat="0.849754 -0.111769 -0.420088 -0.298249" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0684953 0.0234189 0.001" pos="-0.353411 -0.378899 0.654839" quat="0.064375 -0.102971 0.0171992 0.99245" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0787612 0.0297406 0.001" pos="0.367089 -0.427562 0.503105" quat="0.991248 -0.0318811 0.0577738 -0.114339" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.1155 0.0411081 0.001" pos="-0.288852 -0.230955 0.650281" quat="0.733447 -0.168954 0.154474 0.640037" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.104746 0.0398069 0.001" pos="0.368816 -0.57081 0.621378" quat="0.980289 -0.101719 0.169348 0.00273143" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0422643 0.0167051 0.001" pos="0.267235 -0.351826 0.559549" quat="0.507382 0.289093 0.201048 0.786491" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0517369 0.018503 0.001" pos="-0.341174 -0.362779 0.764742" quat="-0.0256364 -0.499836 0.32019 -0.804354" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0824865 0.0322328 0.001" pos="-0.400749 -0.479574 0.649951" quat="0.390361 0.0141361 0.427439 -0.8153" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.06091 0.0218852 0.001" pos="0.32632 -0.399051 0.541156" quat="0.832847 0.365687 -0.140674 0.390959" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0634368 0.0253346 0.001" pos="-0.0995123 -0.794649 0.639461" quat="0.489158 0.0236641 0.233827 -0.839934" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0842399 0.0341015 0.001" pos="-0.406936 -0.357242 0.713274" quat="0.0713803 -0.0187148 0.101281 -0.992117" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.11152 0.0438555 0.001" pos="-0.40477 -0.245901 0.684871" quat="0.584797 0.226886 0.225105 0.745562" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0898844 0.030752 0.001" pos="-0.286581 -0.460718 0.761368" quat="0.771249 -0.260866 -0.412889 -0.408224" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0966872 0.0327296 0.001" pos="-0.458803 -0.408427 0.60302" quat="0.278666 0.311349 0.192253 -0.887945" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.101599 0.0437129 0.001" pos="0.370244 -0.523657 0.648875" quat="0.869351 0.457972 0.0343397 -0.182513" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0521271 0.0199562 0.001" pos="-0.306059 -0.288719 0.673578" quat="0.694019 -0.151051 0.231126 0.664907" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0822991 0.0288123 0.001" pos="-0.262807 -0.313314 0.794173" quat="0.817079 0.11323 -0.521865 0.217299" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0481739 0.0157267 0.001" pos="0.277378 -0.544088 0.671718" quat="0.646842 -0.661501 0.204656 -0.319574" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0492917 0.0157877 0.001" pos="-0.0071522 -0.461389 0.639996" quat="0.442863 0.081996 0.369591 0.812744" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0882504 0.0330528 0.001" pos="0.240511 -0.668446 0.647322" quat="0.652213 0.00953057 0.0916961 -0.752409" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0929331 0.0369154 0.001" pos="-0.0398689 -0.838932 0.662009" quat="0.607645 0.476276 -0.376654 -0.511918" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0446476 0.015 0.001" pos="-0.35365 -0.32504 0.688415" quat="0.0754137 -0.164776 -0.130027 0.97481" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0959895 0.0325942 0.001" pos="0.36619 -0.5897 0.629615" quat="0.942386 -0.261535 0.208345 -0.0100092" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0839123 0.0267043 0.001" pos="-0.414178 -0.51939 0.744376" quat="0.59584 0.0323508 -0.093674 -0.796965" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0970666 0.0376967 0.001" pos="-0.464096 -0.477038 0.656498" quat="0.37877 -0.161026 0.467083 -0.782583" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0423888 0.015 0.001" pos="-0.41022 -0.352946 0.735895" quat="0.489645 -0.0844593 -0.179039 0.849152" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.106334 0.0470341 0.001" pos="-0.496081 -0.478351 0.661553" quat="0.411427 0.0112537 0.0988132 -0.906001" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0532661 0.0227303 0.001" pos="-0.427839 -0.382631 0.711032" quat="0.30328 -0.176389 -0.108724 0.930101" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0780007 0.0242283 0.001" pos="0.286233 -0.364244 0.432566" quat="0.748899 -0.0948021 0.527712 0.389465" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0974308 0.0416696 0.001" pos="0.174588 -0.411677 0.689714" quat="0.427003 0.280438 0.16577 0.84353" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.119294 0.0372737 0.001" pos="0.402132 -0.425643 0.486899" quat="0.92229 0.315532 0.179396 -0.132806" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.100371 0.0415237 0.001" pos="-0.378279 -0.293386 0.650521" quat="0.564123 -0.189602 -0.208013 0.776239" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0432206 0.0194064 0.001" pos="-0.429835 -0.363828 0.726867" quat="0.356822 -0.161565 -0.0683216 0.917555" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0563212 0.0220008 0.001" pos="-0.425648 -0.3958 0.722431" quat="0.180525 -0.376241 0.0697854 -0.906081" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0902044 0.0326255 0.001" pos="-0.403984 -0.293752 0.610181" quat="0.516808 -0.288758 0.149044 0.792032" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.113589 0.0383991 0.001" pos="-0.38753 -0.376821 0.556324" quat="0.0798176 -0.486131 0.0611317 0.868083" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.114666 0.0396643 0.001" pos="0.0543924 -0.418935 0.646729" quat="0.813146 0.238495 0.123411 0.516413" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.111835 0.0430829 0.001" pos="0.28841 -0.286278 0.582766" quat="0.699116 0.0894411 -0.305594 0.640195" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0722299 0.0233128 0.001" pos="-0.426665 -0.431556 0.660965" quat="0.124931 0.22591 0.244179 -0.934737" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0439744 0.015 0.001" pos="0.0853173 -0.51892 0.670171" quat="0.96664 -0.174294 -0.174473 -0.0691925" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.100804 0.0377011 0.001" pos="-0.299035 -0.275776 0.624155" quat="0.623589 -0.268644 0.142204 0.72024" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.114979 0.0414395 0.001" pos="-0.214211 -0.270995 0.726683" quat="0.83757 -0.306313 -0.291962 0.345554" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.118605 0.0411412 0.001" pos="-0.375168 -0.264171 0.625828" quat="0.427471 -0.262312 0.234936 0.832626" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.071559 0.0300457 0.001" pos="0.217794 -0.44184 0.639382" quat="0.493357 0.236571 -0.27297 0.791278" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0876968 0.0345549 0.001" pos="0.0299457 -0.481629 0.69006" quat="0.740466 0.274048 -0.0760325 0.608956" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0898741 -0.320246 0.3" quat="0.967774 0 0 -0.25182" material="board"/>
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
    <body name="avocado" pos="0.0201259 -0.360246 0.595738" quat="0.996793 0.0367345 -0.0710986 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0196694 0.0196694 0.019495" pos="0 0 -0.00636191" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0134542 0.0134542 0.0174906" pos="0 0 0.00836634" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0238569 0.0011607 -0.00107462 0.0490468" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.0011607 -0.00107462 0.0490468 0.00464279 -0.00429849 0.0742367" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00464279 -0.00429849 0.0742367 0.0104463 -0.00967161 0.0994267" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.00568095 -0.0717924 0.60297" xyaxes="-0.997427 -0.0716892 0 0.0025999 -0.036173 0.999342" fovy="69.4"/>
  </worldbody>
</mujoco>
