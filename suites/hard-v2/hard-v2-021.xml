<mujoco model="hard-v2-021">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.255765" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.255765 -0.0563254 -0.516128 0.488362" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0563254 -0.516128 0.488362 -0.0534549 -0.422529 0.652001" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.0534549 -0.422529 0.652001 -0.121765 -0.399276 0.780268" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.0534549 -0.422529 0.652001 -0.0433639 -0.316056 0.722465" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.0534549 -0.422529 0.652001 -0.0376278 -0.326952 0.735596" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.0563254 -0.516128 0.488362 -0.132206 -0.455991 0.602023" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.132206 -0.455991 0.602023 -0.207341 -0.390252 0.644425" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.132206 -0.455991 0.602023 -0.164114 -0.438657 0.68743" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.132206 -0.455991 0.602023 -0.141834 -0.410993 0.710285" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.0563254 -0.516128 0.488362 -0.155442 -0.42284 0.623239" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.155442 -0.42284 0.623239 -0.225641 -0.320864 0.690647" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.155442 -0.42284 0.623239 -0.257305 -0.361944 0.691551" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.155442 -0.42284 0.623239 -0.223845 -0.323466 0.660944" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.012" fromto="0.01 -0.5 0.255765 0.080749 -0.636387 0.496632" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="0.080749 -0.636387 0.496632 0.127646 -0.63258 0.679761" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.127646 -0.63258 0.679761 0.168354 -0.575976 0.802737" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.127646 -0.63258 0.679761 0.110113 -0.6189 0.806982" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.127646 -0.63258 0.679761 0.167917 -0.599439 0.795101" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00848528" fromto="0.080749 -0.636387 0.496632 0.116592 -0.795988 0.618006" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.006" fromto="0.116592 -0.795988 0.618006 0.187661 -0.872005 0.674612" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.006" fromto="0.116592 -0.795988 0.618006 0.191039 -0.874176 0.664342" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.255765 0.066885 -0.467533 0.412083" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="0.066885 -0.467533 0.412083 0.171812 -0.475831 0.490641" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.171812 -0.475831 0.490641 0.243947 -0.495727 0.533134" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.171812 -0.475831 0.490641 0.207889 -0.486785 0.575131" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.171812 -0.475831 0.490641 0.258177 -0.47073 0.499475" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="0.066885 -0.467533 0.412083 0.0979151 -0.371325 0.497599" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.0979151 -0.371325 0.497599 0.0966514 -0.319582 0.570025" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.0979151 -0.371325 0.497599 0.0960823 -0.291429 0.545439" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.0979151 -0.371325 0.497599 0.161067 -0.30786 0.541197" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="0.066885 -0.467533 0.412083 0.144742 -0.390215 0.483714" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.144742 -0.390215 0.483714 0.181124 -0.303967 0.511792" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.144742 -0.390215 0.483714 0.20069 -0.369083 0.555912" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.144742 -0.390215 0.483714 0.199872 -0.359402 0.560837" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.003" fromto="-0.0442654 -0.367035 0.700537 0.0237909 -0.36118 0.680958" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0540252 0.016866 0.001" pos="0.270597 -0.470901 0.556854" quat="0.979025 -0.162607 0.0426936 0.115095" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.105535 0.0416318 0.001" pos="0.141298 -0.979344 0.6763" quat="0.550204 -0.120058 0.0630783 -0.823944" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.119632 0.0371792 0.001" pos="-0.223323 -0.316503 0.749276" quat="0.285303 -0.203556 -0.24209 0.904743" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0652377 0.0204077 0.001" pos="-0.0329158 -0.25957 0.692288" quat="0.538026 -0.489787 -0.114206 0.676457" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0991402 0.0381672 0.001" pos="0.278364 -0.551985 0.786814" quat="0.991814 -0.0191599 0.0616447 0.110173" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0411277 0.0168193 0.001" pos="0.211953 -0.825606 0.676888" quat="0.960599 -0.0109664 -0.194566 0.198173" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0496596 0.0193872 0.001" pos="0.131747 -0.348477 0.613835" quat="0.875077 0.0714995 -0.436946 -0.195463" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0599173 0.0193383 0.001" pos="-0.213024 -0.400429 0.702168" quat="0.115416 0.0481361 -0.0168886 0.992006" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.104948 0.0356887 0.001" pos="0.266686 -0.384865 0.598428" quat="0.820566 0.267887 0.0457965 0.502802" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.112182 0.0397412 0.001" pos="0.210803 -0.242392 0.560628" quat="0.6734 0.293757 0.247937 0.63148" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0412828 0.0161132 0.001" pos="0.0167816 -0.320004 0.748209" quat="0.973359 -0.18955 -0.122815 0.0394918" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.118786 0.037607 0.001" pos="-0.0576016 -0.477048 0.746748" quat="0.925875 0.0455007 -0.35712 -0.114674" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0525767 0.0179366 0.001" pos="0.20376 -0.922973 0.619357" quat="0.751739 0.170323 0.31764 -0.552253" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0430941 0.015 0.001" pos="-0.18924 -0.396199 0.658257" quat="0.418682 0.191473 0.481697 0.745662" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0871197 0.0271638 0.001" pos="0.125449 -0.520003 0.814559" quat="0.753498 -0.0386942 -0.138333 0.641566" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0567635 0.0241465 0.001" pos="0.0232065 -0.308872 0.737261" quat="0.974562 -0.138435 -0.154498 0.0848218" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0586816 0.0228113 0.001" pos="0.0269694 -0.321264 0.554171" quat="0.109097 0.108972 0.188005 0.969988" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0935318 0.041943 0.001" pos="0.0675065 -0.620034 0.816761" quat="-0.0366658 -0.332823 0.201767 -0.920421" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.121794 0.0439938 0.001" pos="0.285533 -0.301258 0.438326" quat="0.962478 -0.00323949 0.242711 0.121311" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0582935 0.0176734 0.001" pos="0.147706 -0.390909 0.592457" quat="0.153318 -0.515785 -0.071535 -0.839847" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0950497 0.0414374 0.001" pos="0.261649 -0.357566 0.476364" quat="0.990271 0.109829 0.0692466 0.0500492" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.100424 0.0340868 0.001" pos="0.299436 -0.84365 0.647797" quat="0.934598 0.327959 0.101656 0.0929283" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0434094 0.015 0.001" pos="0.233023 -0.844068 0.665393" quat="0.931561 0.334171 0.054319 0.132566" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0583902 0.0179593 0.001" pos="0.297423 -0.52491 0.469302" quat="0.875849 0.0162291 0.226819 -0.42565" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0952732 0.0382346 0.001" pos="-0.160525 -0.318236 0.697397" quat="0.796029 -0.0835622 -0.399431 0.447001" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.11788 0.05 0.001" pos="0.208536 -0.28962 0.425846" quat="0.892756 -0.0704034 0.371469 0.245031" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.119657 0.0385998 0.001" pos="-0.00423411 -0.246623 0.640093" quat="0.771107 -0.214616 0.187189 0.569468" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.124118 0.039832 0.001" pos="0.173104 -0.469419 0.759923" quat="0.742235 -0.0560047 -0.0166536 0.667588" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.113268 0.0342135 0.001" pos="0.162501 -0.968025 0.593795" quat="0.676381 -0.0656959 0.399138 -0.615534" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.123987 0.05 0.001" pos="-0.208221 -0.281738 0.538126" quat="0.620771 -0.227113 0.366232 0.654933" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0618532 0.0274075 0.001" pos="-0.307218 -0.334145 0.640148" quat="0.22117 -0.35546 0.0552297 0.906466" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0557647 0.0170269 0.001" pos="0.129934 -0.311309 0.453442" quat="0.553262 -0.118148 0.33032 0.755534" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.116602 0.0364601 0.001" pos="-0.104947 -0.505546 0.855679" quat="0.74365 -0.0984278 -0.311055 -0.583559" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0787304 0.0255865 0.001" pos="0.0901211 -0.258764 0.530895" quat="0.530267 0.189453 0.140051 0.814439" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.124778 0.0389766 0.001" pos="0.286077 -0.875187 0.584758" quat="0.954635 -0.00741738 0.287774 -0.0761732" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.113323 0.0490632 0.001" pos="0.222063 -0.291199 0.437533" quat="0.873844 0.25961 0.406566 0.0608493" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0531476 0.0203933 0.001" pos="0.126573 -0.606304 0.842269" quat="0.218705 -0.415011 -0.0182937 -0.882949" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0531065 0.0213573 0.001" pos="-0.284165 -0.31355 0.651864" quat="0.423679 -0.351146 -0.00432818 0.83497" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0959449 0.0367785 0.001" pos="-0.245942 -0.433649 0.686832" quat="0.0339935 -0.103464 -0.189846 -0.975755" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.118867 0.0462634 0.001" pos="-0.165031 -0.274151 0.560448" quat="0.755309 0.0484855 0.421847 0.499202" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0856835 0.0313087 0.001" pos="-0.212793 -0.35103 0.677996" quat="0.505719 -0.0500625 0.00738309 0.861213" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0572561 0.0232796 0.001" pos="-0.0220049 -0.268161 0.696601" quat="0.745279 0.229493 0.484231 0.396752" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0450387 0.0150304 0.001" pos="0.122229 -0.268074 0.552781" quat="0.8257 -0.176725 0.059993 0.532342" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.07803 0.0322365 0.001" pos="-0.169333 -0.324581 0.57291" quat="0.669077 -0.287018 0.210699 0.652352" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.12394 0.05 0.001" pos="0.295387 -0.817282 0.722159" quat="0.935321 0.190408 -0.201345 0.219953" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0823446 0.0253783 0.001" pos="-0.280417 -0.437321 0.620355" quat="0.15086 0.0955698 -0.14408 -0.973318" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.112858 0.0498422 0.001" pos="0.283259 -0.392787 0.486487" quat="0.92043 0.0811319 0.102631 0.368365" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0801322 0.0251991 0.001" pos="-0.0924343 -0.388974 0.715817" quat="0.908204 0.147441 -0.198349 0.337764" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0457579 0.0174694 0.001" pos="0.258246 -0.475365 0.545291" quat="0.962354 0.253245 0.084146 0.0515795" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.116365 0.049082 0.001" pos="0.326411 -0.430666 0.567387" quat="0.88365 0.412651 0.120053 0.185658" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0835568 0.0290109 0.001" pos="-0.292758 -0.349664 0.753805" quat="0.0606231 -0.380601 0.198469 -0.901154" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.103257 0.0389425 0.001" pos="0.271517 -0.304575 0.490821" quat="0.910676 -0.200044 0.150878 0.328464" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0765123 0.0293382 0.001" pos="0.0441247 -0.248097 0.547544" quat="0.433246 -0.159076 -0.0418508 0.886138" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0582735 0.0249661 0.001" pos="0.115134 -0.529807 0.808044" quat="0.395234 0.0802932 -0.10425 0.909107" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0630514 0.0277285 0.001" pos="0.286954 -0.436602 0.553825" quat="0.83818 0.258719 -0.31354 0.363607" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0427702 0.015 0.001" pos="0.148142 -0.314287 0.54123" quat="0.90482 -0.349755 -0.102403 0.220195" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0624804 0.0231729 0.001" pos="-0.0809951 -0.312474 0.790098" quat="0.23891 0.447302 -0.365281 0.780649" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.106526 0.0363266 0.001" pos="-0.183936 -0.211137 0.659196" quat="0.778695 0.255387 0.321713 0.474249" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.116631 0.035856 0.001" pos="0.316623 -0.575664 0.457936" quat="0.570067 0.671626 -0.0529601 -0.470252" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.124084 0.0393887 0.001" pos="-0.199953 -0.250902 0.775922" quat="0.692286 0.321094 -0.347015 0.545179" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.11829 0.0432852 0.001" pos="0.326466 -0.42864 0.60167" quat="0.834695 0.281585 -0.356813 0.310931" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.115892 0.05 0.001" pos="-0.126077 -0.299623 0.744482" quat="0.861546 0.0501541 -0.369736 0.344266" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0554813 0.0213749 0.001" pos="0.202758 -0.554288 0.568962" quat="0.688458 0.200339 -0.292386 -0.632772" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.103599 0.0342165 0.001" pos="0.0741709 -0.618494 0.859454" quat="0.137668 -0.320902 -0.187519 -0.918099" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0734312 0.0275633 0.001" pos="0.292832 -0.442743 0.491167" quat="0.905893 0.249079 0.255535 0.228076" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.110279 0.0372501 0.001" pos="0.260998 -0.471532 0.546342" quat="0.801967 -0.420303 0.131806 -0.403512" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0521467 0.0189741 0.001" pos="0.156943 -0.65869 0.816589" quat="0.484938 -0.479671 0.108055 -0.723239" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.100813 0.0432631 0.001" pos="-0.102091 -0.288882 0.796982" quat="0.749971 -0.0488909 -0.187748 0.63238" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0586983 0.024976 0.001" pos="-0.167279 -0.29568 0.707894" quat="0.844475 -0.248926 -0.365169 0.302572" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0503609 0.0201053 0.001" pos="-0.194265 -0.333632 0.607936" quat="0.504395 -0.401237 0.0286395 0.764051" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.101023 0.0343358 0.001" pos="-0.160933 -0.234169 0.732577" quat="0.651034 0.59583 0.134773 0.45053" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0871001 0.0268528 0.001" pos="-0.134913 -0.310194 0.740113" quat="0.123629 0.222913 0.238879 0.936996" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.111415 0.03991 0.001" pos="-0.127673 -0.240576 0.715302" quat="0.374438 -0.0603968 0.0654917 0.922962" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0427091 0.0167701 0.001" pos="-0.0502298 -0.281728 0.679787" quat="0.423825 -0.519328 -0.160557 0.724495" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0705772 0.0229276 0.001" pos="-0.144506 -0.339803 0.665219" quat="0.660006 0.179846 0.300072 0.664834" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0498563 0.0182594 0.001" pos="-0.276982 -0.317971 0.625417" quat="0.131468 -0.254985 0.262981 0.921162" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0594298 0.0185944 0.001" pos="-0.206484 -0.379201 0.713381" quat="0.284185 0.619587 -0.15055 0.716021" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0408317 0.015 0.001" pos="-0.00164496 -0.377492 0.732347" quat="0.938045 -0.0813672 -0.322698 -0.0965197" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.100971 0.0309907 0.001" pos="0.223817 -0.850725 0.782318" quat="0.803683 -0.109043 -0.584085 0.0323679" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0543427 0.018139 0.001" pos="0.10685 -0.876378 0.656204" quat="0.516201 -0.123682 -0.103684 -0.841124" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.123151 0.0495768 0.001" pos="-0.335435 -0.344768 0.732404" quat="0.0183564 -0.283781 0.132124 -0.949566" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.116058 0.0353742 0.001" pos="0.238938 -0.954183 0.58633" quat="0.735389 0.393486 0.178713 -0.521951" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0612682 0.0189897 0.001" pos="0.238837 -0.627091 0.799854" quat="0.982236 -0.0121868 -0.0294244 -0.184925" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.108019 0.0483729 0.001" pos="0.307738 -0.573486 0.502712" quat="0.876291 0.115052 -0.0847233 -0.460109" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0546309 0.0243228 0.001" pos="-0.198755 -0.299562 0.627912" quat="0.677341 -0.229701 0.178623 0.675678" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0491739 0.0185457 0.001" pos="0.241158 -0.436809 0.55707" quat="0.915592 0.0108078 -0.0442122 0.399524" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.124755 0.0383545 0.001" pos="0.0994024 -0.400826 0.679772" quat="0.679451 -0.218429 -0.444003 -0.541754" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0687273 0.0212961 0.001" pos="0.259073 -0.545452 0.473189" quat="0.845064 0.199949 0.202324 -0.452716" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.118567 0.05 0.001" pos="0.238201 -0.842413 0.794654" quat="0.816159 -0.151919 -0.556573 0.0321318" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0855342 0.0257697 0.001" pos="0.230917 -0.584477 0.580884" quat="0.766342 -0.165059 0.0948172 -0.613583" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0817895 0.0252116 0.001" pos="0.096817 -0.709525 0.833578" quat="0.428365 -0.493359 0.367045 -0.662102" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.101433 0.0333741 0.001" pos="-0.323363 -0.340959 0.71461" quat="0.0126484 -0.251291 0.197302 -0.947505" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.116621 0.05 0.001" pos="0.212499 -0.279214 0.508982" quat="0.962767 -0.104261 -0.00387665 0.249389" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0591048 0.0179771 0.001" pos="-0.107603 -0.45994 0.816052" quat="0.650085 -0.3823 -0.0644692 -0.653513" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0968096 0.0385899 0.001" pos="-0.142075 -0.266568 0.740027" quat="0.232563 0.0669964 -0.0586973 0.968494" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0526426 0.0210586 0.001" pos="0.222678 -0.381744 0.477779" quat="0.728826 -0.655777 0.132517 0.145631" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.122705 0.0369572 0.001" pos="0.0829401 -0.266009 0.711279" quat="0.977949 -0.0580217 0.021506 0.199466" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0886169 0.0392733 0.001" pos="-0.192416 -0.46013 0.742827" quat="0.255486 0.110205 -0.288225 -0.916247" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.101111 0.031593 0.001" pos="0.151473 -0.871848 0.752555" quat="0.437711 -0.540825 -0.260362 -0.669424" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0501104 0.0150713 0.001" pos="0.184748 -0.342331 0.579916" quat="0.85894 0.237156 -0.450805 -0.0524772" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0767714 0.0307132 0.001" pos="-0.0677962 -0.4556 0.817904" quat="0.727513 -0.430212 -0.192733 -0.498494" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0666298 0.0271033 0.001" pos="0.0341112 -0.255247 0.513965" quat="0.274867 -0.2084 -0.13845 0.928358" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0484924 0.0172234 0.001" pos="0.228459 -0.576513 0.789502" quat="0.937542 -0.345322 0.0167071 0.0385803" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0766149 0.026199 0.001" pos="0.19685 -0.407018 0.617865" quat="0.641795 0.176686 -0.176042 0.725183" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0920152 0.027965 0.001" pos="0.110831 -0.718651 0.845733" quat="0.650967 -0.282127 0.0270753 -0.704211" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0989791 0.0408092 0.001" pos="-0.190372 -0.402473 0.758753" quat="0.342912 0.608525 -0.345094 0.626913" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0469054 0.0173105 0.001" pos="-0.0810579 -0.411871 0.69352" quat="0.9745 -0.127768 -0.160374 0.091139" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0553518 0.0247266 0.001" pos="-0.188585 -0.338232 0.687918" quat="0.760414 0.234669 -0.234153 0.558456" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0545036 0.0175831 0.001" pos="0.234681 -0.571497 0.789487" quat="0.995552 0.0623221 0.04495 0.0545045" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0443513 0.0190356 0.001" pos="0.179788 -0.563341 0.735278" quat="0.846588 -0.179496 -0.0147125 0.500853" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0520814 0.0197985 0.001" pos="0.200818 -0.292359 0.558788" quat="0.711719 -0.0226301 -0.000865801 0.7021" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.100528 0.0327708 0.001" pos="0.262594 -0.59392 0.728787" quat="0.914779 0.388994 0.0926771 0.0572122" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0697323 0.0274265 0.001" pos="0.123687 -0.269136 0.473092" quat="0.409159 -0.269746 -0.156409 0.857533" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.116645 0.0465118 0.001" pos="-0.152424 -0.521481 0.782363" quat="0.525031 -0.186403 0.0179874 -0.830224" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.11267 0.0482301 0.001" pos="0.305605 -0.859517 0.613512" quat="0.975125 0.090544 0.200214 0.0290945" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.101741 0.0317875 0.001" pos="0.286484 -0.823699 0.686669" quat="0.94832 -0.234166 -0.164467 0.137133" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0757582 0.027106 0.001" pos="0.183237 -0.570104 0.595666" quat="0.44247 -0.425865 0.35445 -0.705142" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.120661 0.05 0.001" pos="0.159792 -0.441958 0.783508" quat="0.670627 -0.136753 -0.0427374 0.727826" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0995678 0.0299216 0.001" pos="-0.0789843 -0.469868 0.753135" quat="0.922818 0.0731769 -0.36177 -0.110336" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0847005 0.0313665 0.001" pos="0.132514 -0.630394 0.878198" quat="0.312909 -0.471542 0.032071 -0.823837" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.102313 0.0331582 0.001" pos="0.197937 -0.233765 0.537505" quat="0.889698 -0.37756 -0.0671268 0.247749" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.115261 0.0394566 0.001" pos="0.280183 -0.658241 0.790498" quat="0.973761 -0.0659777 -0.0308851 -0.215599" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.10103 0.0431495 0.001" pos="-0.0501555 -0.343505 0.711849" quat="0.933911 -0.138962 -0.0969459 0.314802" material="leaf"/>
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
    <body name="avocado" pos="0.0412886 -0.369976 0.597008" quat="0.99844 -0.0111641 -0.0547158 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0176512 0.0176512 0.0174037" pos="0 0 -0.00662946" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0113982 0.0113982 0.0153149" pos="0 0 0.0087182" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0220331 -0.000912194 0.000766706 0.0432003" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000912194 0.000766706 0.0432003 -0.00364877 0.00306683 0.0643674" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00364877 0.00306683 0.0643674 -0.00820974 0.00690036 0.0855346" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0589298 -0.0126678 0.637459" xyaxes="-0.997488 0.0708404 0 -0.00272066 -0.0383089 0.999262" fovy="69.4"/>
  </worldbody>
</mujoco>
