<mujoco model="hard-v2-227">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.301344" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.301344 -0.0295501 -0.618643 0.459473" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0295501 -0.618643 0.459473 -0.130973 -0.689724 0.499266" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.130973 -0.689724 0.499266 -0.164121 -0.758372 0.549639" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.130973 -0.689724 0.499266 -0.162872 -0.770765 0.521122" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.0295501 -0.618643 0.459473 -0.0321152 -0.760412 0.525302" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="-0.0321152 -0.760412 0.525302 -0.0314493 -0.834592 0.600781" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.0321152 -0.760412 0.525302 -0.0820263 -0.857338 0.547299" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.0321152 -0.760412 0.525302 -0.0420998 -0.841295 0.617316" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0295501 -0.618643 0.459473 -0.0650841 -0.651168 0.574" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.0650841 -0.651168 0.574 -0.059641 -0.657364 0.672551" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.0650841 -0.651168 0.574 -0.0827899 -0.655885 0.653712" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.301344 0.0858754 -0.489913 0.437453" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="0.0858754 -0.489913 0.437453 0.143222 -0.421424 0.504773" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="0.143222 -0.421424 0.504773 0.209734 -0.37849 0.531084" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.143222 -0.421424 0.504773 0.179662 -0.397334 0.55942" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.143222 -0.421424 0.504773 0.156071 -0.365786 0.557826" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.0858754 -0.489913 0.437453 0.0952988 -0.445124 0.530401" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.0952988 -0.445124 0.530401 0.0846505 -0.390543 0.577965" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.0952988 -0.445124 0.530401 0.0963006 -0.442084 0.593612" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.0952988 -0.445124 0.530401 0.142668 -0.416978 0.572454" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.0858754 -0.489913 0.437453 0.170583 -0.455714 0.462395" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.170583 -0.455714 0.462395 0.215519 -0.398043 0.481437" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.170583 -0.455714 0.462395 0.233726 -0.456384 0.471329" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.170583 -0.455714 0.462395 0.223665 -0.412414 0.44728" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.301344 -0.0508065 -0.469182 0.456987" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="-0.0508065 -0.469182 0.456987 -0.139011 -0.396607 0.527231" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.139011 -0.396607 0.527231 -0.164255 -0.342282 0.614642" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.139011 -0.396607 0.527231 -0.201148 -0.33139 0.541649" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.0508065 -0.469182 0.456987 -0.11202 -0.377343 0.50209" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.11202 -0.377343 0.50209 -0.122778 -0.308481 0.525275" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.11202 -0.377343 0.50209 -0.136726 -0.309625 0.563067" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="-0.0508065 -0.469182 0.456987 -0.152276 -0.423698 0.506136" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.152276 -0.423698 0.506136 -0.220725 -0.390462 0.502131" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.152276 -0.423698 0.506136 -0.229287 -0.434964 0.554999" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.003" fromto="0.01 -0.5 0.301344 -0.0174469 -0.364027 0.631187" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.106957 0.0419291 0.001" pos="-0.182132 -0.714371 0.625885" quat="0.255169 0.0168064 -0.0982839 -0.961741" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.102747 0.03294 0.001" pos="-0.12056 -0.757177 0.601085" quat="0.523503 -0.0730778 0.0274581 -0.84844" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0673455 0.0232294 0.001" pos="-0.231051 -0.768967 0.509925" quat="0.134449 0.198143 -0.0456258 -0.969836" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.100132 0.0326298 0.001" pos="-0.294862 -0.506128 0.495283" quat="0.425865 0.128917 0.33143 -0.83197" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.107908 0.0409328 0.001" pos="0.279053 -0.400089 0.440833" quat="0.900086 0.252297 0.332522 -0.124984" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.102176 0.0339635 0.001" pos="0.288426 -0.553896 0.499568" quat="0.851563 -0.152434 -0.054735 -0.498606" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0674704 0.0257057 0.001" pos="-0.240469 -0.401092 0.428747" quat="-0.104832 0.522419 -0.198839 -0.822528" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0987124 0.0398476 0.001" pos="0.015522 -0.739731 0.680348" quat="0.864371 0.292838 -0.208888 -0.351389" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.057737 0.0217957 0.001" pos="-0.223266 -0.757807 0.51482" quat="0.110929 0.159634 -0.0159747 -0.980794" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0522265 0.0210858 0.001" pos="0.134192 -0.391402 0.609941" quat="0.317905 -0.505342 -0.263766 -0.757624" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0857725 0.0306908 0.001" pos="-0.0823991 -0.326313 0.636529" quat="0.855552 0.0860457 -0.507964 0.0509874" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0669798 0.0209141 0.001" pos="-0.0823956 -0.28403 0.585994" quat="0.853707 0.0934062 -0.424518 0.286784" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0840178 0.0295469 0.001" pos="-0.195164 -0.273576 0.466907" quat="0.40463 -0.566889 -0.0904387 0.711851" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.116739 0.0383133 0.001" pos="-0.307171 -0.385644 0.543845" quat="0.119541 0.0312215 -0.459278 -0.879658" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0468696 0.0150856 0.001" pos="0.104973 -0.375472 0.581827" quat="0.499239 0.316151 0.0829036 0.802456" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.121024 0.0468219 0.001" pos="-0.0734657 -0.849534 0.533676" quat="0.895837 0.0248492 0.00214613 -0.443683" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.10901 0.045964 0.001" pos="0.19373 -0.405841 0.668983" quat="0.793335 -0.149865 -0.508332 -0.299597" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.11873 0.0409547 0.001" pos="0.29808 -0.443213 0.356237" quat="0.766495 -0.406513 0.40989 0.281466" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.102993 0.0375141 0.001" pos="0.0136375 -0.519497 0.620839" quat="0.336729 -0.191808 0.0927433 -0.917181" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.120802 0.05 0.001" pos="0.0487016 -0.305063 0.521162" quat="0.352724 0.0786703 0.277821 0.890063" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0771912 0.0324721 0.001" pos="-0.0797832 -0.837746 0.616432" quat="0.298455 -0.52104 -0.0937609 -0.794135" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.102228 0.0312822 0.001" pos="-0.0834711 -0.879144 0.643998" quat="0.642045 -0.122284 -0.600376 -0.46084" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0614951 0.0216427 0.001" pos="-0.0910098 -0.723124 0.631169" quat="0.560453 0.038172 -0.236959 -0.792645" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0721027 0.02244 0.001" pos="-0.0413076 -0.908619 0.557353" quat="0.523128 0.412126 -0.124648 -0.735495" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0665553 0.0267444 0.001" pos="0.18676 -0.387729 0.514665" quat="0.908926 -0.11935 0.284526 0.280453" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0625341 0.0231738 0.001" pos="-0.0942752 -0.254534 0.53636" quat="0.820728 -0.279548 -0.0258338 0.497585" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.121122 0.0418077 0.001" pos="0.0560954 -0.315052 0.617506" quat="0.589323 0.0721802 -0.0713279 0.801499" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.115086 0.0428819 0.001" pos="-0.277236 -0.344456 0.446255" quat="-0.131429 -0.358042 -0.355036 0.853511" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.114059 0.043026 0.001" pos="-0.0237478 -0.936167 0.616686" quat="0.767118 -0.327738 -0.139683 -0.533485" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0635743 0.021163 0.001" pos="-0.166615 -0.270437 0.551334" quat="0.790332 -0.115105 -0.185392 0.5725" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0730215 0.0256697 0.001" pos="0.278538 -0.38746 0.422104" quat="0.75397 -0.545128 0.24669 0.271125" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0684565 0.0223375 0.001" pos="-0.0385453 -0.871976 0.530324" quat="0.695417 0.0702059 0.247554 -0.670958" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.105697 0.0370163 0.001" pos="-0.166563 -0.307476 0.621165" quat="0.293956 0.461184 -0.232705 0.804206" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0575019 0.0180351 0.001" pos="-0.212354 -0.37105 0.566623" quat="0.582604 -0.0543539 -0.496261 0.64136" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0444598 0.0182982 0.001" pos="-0.193833 -0.723596 0.576258" quat="0.176766 0.366248 -0.118103 0.905907" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0595879 0.0203363 0.001" pos="-0.112959 -0.820567 0.534079" quat="0.880144 0.211848 -0.200546 -0.374496" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.12013 0.04392 0.001" pos="-0.232153 -0.277525 0.428818" quat="0.570676 -0.363376 0.00646184 0.736373" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0630765 0.0265076 0.001" pos="0.158838 -0.33234 0.541157" quat="0.660956 -0.0450904 -0.302839 0.685122" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.100406 0.0376747 0.001" pos="-0.156495 -0.240884 0.505987" quat="0.728444 0.307483 0.389677 0.472203" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.107083 0.0411219 0.001" pos="0.00326946 -0.898653 0.586495" quat="0.818093 0.260771 -0.369745 -0.354981" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0892559 0.0346523 0.001" pos="-0.192037 -0.45845 0.635002" quat="0.570964 -0.44686 -0.407382 -0.555298" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0947261 0.0358637 0.001" pos="-0.0687278 -0.763032 0.660103" quat="0.15048 0.555898 0.0576367 0.815482" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.117072 0.0466135 0.001" pos="-0.17053 -0.786795 0.632962" quat="0.407637 -0.50535 -0.218817 -0.728404" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0504151 0.0173813 0.001" pos="-0.108333 -0.404428 0.597042" quat="0.604395 -0.641069 -0.179221 -0.43774" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0991332 0.0306646 0.001" pos="0.00135046 -0.497917 0.608183" quat="0.290027 -0.0339184 -0.384935 -0.875533" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.106678 0.0382084 0.001" pos="-0.0874952 -0.843359 0.641256" quat="0.428094 -0.412044 -0.319591 -0.738117" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0563478 0.0204644 0.001" pos="-0.081884 -0.315624 0.567462" quat="0.522599 0.687911 -0.0764099 0.497826" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.12111 0.05 0.001" pos="0.181248 -0.300718 0.515139" quat="0.692005 -0.412566 -0.056729 0.589661" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0880337 0.0368847 0.001" pos="-0.068602 -0.311888 0.630974" quat="0.881323 -0.169462 -0.440672 -0.0190019" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.108701 0.0344536 0.001" pos="0.199526 -0.320919 0.373681" quat="0.467514 -0.456479 -0.0833873 0.752399" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.117851 0.0469156 0.001" pos="0.220698 -0.406329 0.666587" quat="0.86086 -0.0463914 -0.464594 -0.202285" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.104099 0.040241 0.001" pos="-0.0534941 -0.903365 0.515308" quat="0.484175 0.44181 -0.207275 -0.726234" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0544533 0.0179282 0.001" pos="0.229696 -0.346102 0.461108" quat="0.53856 0.515538 0.359146 0.561416" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0557261 0.0208719 0.001" pos="0.188351 -0.312951 0.52364" quat="0.846079 -0.111158 0.223778 0.470869" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.116036 0.0443063 0.001" pos="0.208416 -0.264776 0.492808" quat="0.779896 -0.302486 0.109895 0.536831" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.110356 0.0347861 0.001" pos="-0.206633 -0.862531 0.534643" quat="0.0165732 0.0520708 -0.0810088 -0.995214" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0890924 0.0292265 0.001" pos="-0.0524392 -0.558272 0.645006" quat="0.771789 0.0194608 -0.221 0.595921" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0777451 0.0320219 0.001" pos="0.0546823 -0.83821 0.62179" quat="0.862075 -0.47081 -0.114625 -0.148412" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0749145 0.030726 0.001" pos="0.00749493 -0.6017 0.67407" quat="0.928046 0.135053 -0.0804502 0.337669" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.124785 0.0446749 0.001" pos="-0.209511 -0.239177 0.44034" quat="0.288996 -0.325949 0.0368786 0.899377" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.082344 0.0262644 0.001" pos="-0.0587041 -0.912534 0.476237" quat="0.694259 0.325827 0.223298 -0.601647" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0422477 0.0157109 0.001" pos="-0.0808542 -0.272255 0.510875" quat="0.892704 -0.263138 0.0335009 0.364302" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0515546 0.0169623 0.001" pos="0.144026 -0.373982 0.591149" quat="0.934175 -0.244711 -0.210446 0.152138" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0435621 0.0174007 0.001" pos="0.229347 -0.40464 0.569831" quat="0.889187 0.033723 -0.432843 -0.144416" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.077425 0.029654 0.001" pos="-0.0188935 -0.904603 0.521265" quat="0.757295 0.431894 -0.13071 -0.472109" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.117466 0.05 0.001" pos="0.217248 -0.344302 0.333848" quat="0.650761 -0.228663 0.462063 0.557423" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0518999 0.0193909 0.001" pos="0.218883 -0.37166 0.514572" quat="0.938894 -0.038321 0.202217 0.275896" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0983706 0.0441118 0.001" pos="0.206668 -0.311273 0.409012" quat="0.663154 -0.145566 0.33868 0.651408" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0530657 0.0192064 0.001" pos="0.0638826 -0.498653 0.610501" quat="0.510969 -0.0337934 -0.233702 -0.82653" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.110793 0.0347493 0.001" pos="0.186434 -0.347111 0.361071" quat="0.443125 -0.495828 -0.00442141 0.746843" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.121033 0.044587 0.001" pos="-0.218085 -0.83261 0.413272" quat="0.527055 0.138817 0.597112 -0.588558" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0816707 0.0358674 0.001" pos="-0.221896 -0.711173 0.594384" quat="0.0439883 0.370059 0.203424 0.905395" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0931368 0.0383168 0.001" pos="-0.26662 -0.782514 0.549261" quat="0.0546449 -0.131546 0.00177635 -0.989801" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0772438 0.0254557 0.001" pos="-0.224854 -0.331622 0.614178" quat="0.213559 0.45901 -0.135548 0.851663" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0910268 0.0397105 0.001" pos="0.327377 -0.426189 0.462267" quat="0.99528 -0.0199331 -0.0691633 -0.0650981" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0460037 0.0191213 0.001" pos="0.15134 -0.421461 0.578931" quat="0.875578 -0.433639 -0.177542 0.117468" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.09844 0.0299463 0.001" pos="-0.270247 -0.33734 0.587441" quat="0.53863 -0.0574956 -0.376375 0.751608" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0862087 0.0364633 0.001" pos="0.0200541 -0.421523 0.64182" quat="0.269548 -0.312494 -0.392537 -0.821952" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.045057 0.0166528 0.001" pos="-0.214374 -0.338134 0.503284" quat="0.643534 0.127483 0.143025 0.74105" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0872794 0.0285828 0.001" pos="-0.0931146 -0.825204 0.546021" quat="0.793295 0.436164 -0.227678 -0.358618" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0632316 0.0231004 0.001" pos="0.272982 -0.450455 0.404044" quat="0.740707 -0.451698 0.400226 0.295197" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0450123 0.0167504 0.001" pos="-0.255345 -0.43528 0.50384" quat="-0.0252713 0.342888 -0.146322 -0.927566" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.121334 0.0401013 0.001" pos="-0.239169 -0.237631 0.569664" quat="0.414798 0.230647 0.696745 0.537858" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.108565 0.0376507 0.001" pos="-0.112002 -0.268297 0.641625" quat="0.552472 0.488242 -0.332442 0.588113" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0664772 0.026747 0.001" pos="-0.0708412 -0.273843 0.547202" quat="0.917022 -0.126191 -0.0726601 0.371303" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0715529 0.0216928 0.001" pos="-0.203745 -0.32203 0.471296" quat="0.643301 0.215108 0.476482 0.559337" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0779901 0.0311232 0.001" pos="0.207481 -0.392961 0.556636" quat="0.71688 0.258505 -0.48099 0.433484" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0727531 0.0318151 0.001" pos="0.217346 -0.345107 0.41454" quat="0.373756 -0.629142 -0.133597 0.66831" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0493348 0.020335 0.001" pos="0.226795 -0.428097 0.417777" quat="0.617995 -0.609398 0.130587 0.479232" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.111161 0.0465788 0.001" pos="0.287538 -0.377073 0.384695" quat="0.897103 -0.0888883 0.397554 0.171043" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0744406 0.0246447 0.001" pos="0.217652 -0.356965 0.407553" quat="0.756505 0.0233974 0.523933 0.390701" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.099672 0.0376773 0.001" pos="-0.163874 -0.619233 0.677327" quat="0.190351 0.130245 -0.186346 0.955028" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0572604 0.0246152 0.001" pos="0.0352078 -0.819195 0.600904" quat="0.978127 0.0777976 -0.185357 -0.0534656" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.119879 0.05 0.001" pos="0.29858 -0.353103 0.417223" quat="0.866379 -0.0485952 0.204038 0.453205" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.102595 0.0434031 0.001" pos="0.271235 -0.556722 0.486814" quat="0.712421 -0.489477 0.205503 -0.458953" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.109213 0.0448429 0.001" pos="-0.110531 -0.907238 0.657418" quat="0.251531 -0.567441 0.00644655 -0.784029" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.100038 0.0328235 0.001" pos="0.287025 -0.410831 0.525366" quat="0.970722 -0.197814 0.134314 -0.0229869" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.113736 0.0429698 0.001" pos="-0.0626445 -0.768687 0.711148" quat="0.587805 0.256988 -0.501991 0.580041" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.101752 0.0370805 0.001" pos="-0.144446 -0.870402 0.635344" quat="-0.0853044 -0.445145 0.39746 -0.797869" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0608704 0.022469 0.001" pos="0.00852303 -0.628399 0.689014" quat="0.917001 -0.329125 -0.171001 0.146783" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0812866 0.0314465 0.001" pos="-0.0845657 -0.277665 0.449916" quat="0.728521 0.37571 0.546748 0.170778" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0932382 0.0313062 0.001" pos="0.182963 -0.482686 0.648443" quat="0.625194 -0.543392 -0.07946 -0.554567" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0451337 0.0188715 0.001" pos="0.200169 -0.383355 0.590926" quat="0.921223 -0.164139 -0.308194 -0.171534" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.081451 0.0305137 0.001" pos="-0.160599 -0.2847 0.44678" quat="0.372224 -0.376706 0.105457 0.841677" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0432946 0.0177867 0.001" pos="-0.0854275 -0.296482 0.53865" quat="0.867465 0.314476 0.121918 0.365712" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.085513 0.0274068 0.001" pos="-0.242122 -0.304383 0.626852" quat="0.0442531 0.531423 0.207845 0.82002" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.109573 0.0459305 0.001" pos="-0.307886 -0.461524 0.511054" quat="0.25179 0.0323435 -0.2426 -0.936323" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.105851 0.0340426 0.001" pos="0.27317 -0.358476 0.565857" quat="0.956757 0.27667 -0.0442947 0.0781534" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0727166 0.0257328 0.001" pos="-0.113742 -0.857855 0.617129" quat="0.154638 -0.0841119 -0.123963 -0.976548" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.110957 0.0421867 0.001" pos="-0.222735 -0.321346 0.570222" quat="0.505611 0.237408 0.00140029 0.829454" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.104369 0.0386872 0.001" pos="0.109222 -0.336423 0.6341" quat="0.379788 0.246396 -0.272926 0.848859" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.121153 0.0409475 0.001" pos="0.0338044 -0.709736 0.681123" quat="0.930282 -0.193854 -0.176541 -0.256572" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0416123 0.015 0.001" pos="0.188873 -0.332853 0.538478" quat="0.614935 0.247883 0.112475 0.740107" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0616724 0.0209326 0.001" pos="-0.156688 -0.640825 0.650533" quat="0.095557 -0.0217408 -0.391032 0.915145" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0899526 0.0333363 0.001" pos="0.22745 -0.314081 0.520027" quat="0.84559 -0.157627 0.107354 0.498604" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0762405 0.03345 0.001" pos="-0.182752 -0.264355 0.472542" quat="0.297512 -0.287798 0.0956065 0.905272" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.114699 0.0477247 0.001" pos="-0.0775825 -0.851617 0.555498" quat="0.886479 -0.196031 0.050534 -0.41614" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.101742 0.0372772 0.001" pos="-0.188906 -0.313564 0.440639" quat="0.662444 -0.136453 0.272396 0.68436" material="leaf"/>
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
    <body name="avocado" pos="-0.00695929 -0.364858 0.521695" quat="0.998209 0.0416394 0.0429621 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0189763 0.0189763 0.0320292" pos="0 0 -0.00127241" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0180451 0.0180451 0.0316283" pos="0 0 0.00167331" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0313016 -0.00220412 0.00109916 0.0567811" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00220412 0.00109916 0.0567811 -0.00881649 0.00439663 0.0822605" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00881649 0.00439663 0.0822605 -0.0198371 0.00989242 0.10774" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0126047 -0.0416471 0.510907" xyaxes="-0.998826 -0.0484512 0 -0.000869354 0.0179218 0.999839" fovy="69.4"/>
  </worldbody>
</mujoco>
