<mujoco model="hard-v1-046">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.281946" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.281946 0.119532 -0.497581 0.556564" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.119532 -0.497581 0.556564 0.277147 -0.458352 0.673156" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.277147 -0.458352 0.673156 0.315521 -0.411838 0.800953" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.277147 -0.458352 0.673156 0.404728 -0.438296 0.700517" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.277147 -0.458352 0.673156 0.342877 -0.41581 0.799588" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.119532 -0.497581 0.556564 0.27093 -0.473563 0.668571" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.27093 -0.473563 0.668571 0.319784 -0.468165 0.78331" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.27093 -0.473563 0.668571 0.381462 -0.40406 0.738493" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.27093 -0.473563 0.668571 0.343948 -0.396464 0.732417" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.281946 -0.00568873 -0.447336 0.452787" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00848528" fromto="-0.00568873 -0.447336 0.452787 -0.00650799 -0.449662 0.593027" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.00650799 -0.449662 0.593027 0.00628742 -0.483379 0.689268" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="-0.00650799 -0.449662 0.593027 -0.0431277 -0.42156 0.667691" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.00650799 -0.449662 0.593027 -0.0405481 -0.415137 0.676046" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="-0.00568873 -0.447336 0.452787 0.0471213 -0.377614 0.550982" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.0471213 -0.377614 0.550982 0.0599219 -0.341596 0.648404" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.0471213 -0.377614 0.550982 0.0967999 -0.343665 0.630678" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.0471213 -0.377614 0.550982 0.103784 -0.359762 0.604346" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.012" fromto="0.01 -0.5 0.281946 -0.131363 -0.583979 0.495426" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="-0.131363 -0.583979 0.495426 -0.250299 -0.554419 0.618661" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.250299 -0.554419 0.618661 -0.305705 -0.58804 0.717047" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.250299 -0.554419 0.618661 -0.378808 -0.55529 0.671449" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="-0.131363 -0.583979 0.495426 -0.256655 -0.546052 0.60286" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.256655 -0.546052 0.60286 -0.299377 -0.550291 0.700677" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.256655 -0.546052 0.60286 -0.316808 -0.500108 0.695959" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="-0.131363 -0.583979 0.495426 -0.167104 -0.644148 0.659889" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.167104 -0.644148 0.659889 -0.248969 -0.679215 0.770703" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.167104 -0.644148 0.659889 -0.233588 -0.708953 0.738309" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="-0.167104 -0.644148 0.659889 -0.194822 -0.734897 0.760233" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.012" fromto="0.01 -0.5 0.281946 0.0515117 -0.648604 0.470094" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00848528" fromto="0.0515117 -0.648604 0.470094 0.139841 -0.794308 0.54744" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.006" fromto="0.139841 -0.794308 0.54744 0.245428 -0.85799 0.599755" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.006" fromto="0.139841 -0.794308 0.54744 0.240735 -0.886773 0.553788" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00848528" fromto="0.0515117 -0.648604 0.470094 0.158142 -0.792484 0.504743" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.006" fromto="0.158142 -0.792484 0.504743 0.206018 -0.856216 0.587841" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.006" fromto="0.158142 -0.792484 0.504743 0.191818 -0.901926 0.556691" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.003" fromto="-0.0390408 -0.416666 0.67237 0.0372365 -0.337419 0.67069" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0940772 0.0341644 0.001" pos="0.394194 -0.543811 0.771859" quat="0.917556 -0.143424 0.0596721 -0.366005" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.120405 0.0493854 0.001" pos="-0.405623 -0.433328 0.625362" quat="0.334534 -0.152851 0.193623 0.909524" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0750607 0.0242835 0.001" pos="0.256315 -0.951924 0.613984" quat="0.559815 -0.522594 0.00330855 -0.643033" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0556303 0.0192154 0.001" pos="-0.350814 -0.535767 0.719537" quat="0.232101 0.577945 -0.0771691 0.778558" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0722335 0.021757 0.001" pos="-0.0338368 -0.334823 0.667447" quat="0.67553 0.311308 0.281449 0.606245" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0433191 0.0192662 0.001" pos="-0.236169 -0.72642 0.71096" quat="0.198379 0.141996 -0.127829 -0.961323" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0999233 0.0410835 0.001" pos="0.341122 -0.877308 0.608926" quat="0.912346 0.323082 -0.219436 0.12284" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0453219 0.0187121 0.001" pos="0.343329 -0.364596 0.742035" quat="0.568769 0.27057 0.0792753 0.772664" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.118574 0.043794 0.001" pos="0.465345 -0.453636 0.774134" quat="0.94903 -0.282929 0.0874155 -0.10794" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0994588 0.0403981 0.001" pos="0.400728 -0.429424 0.639475" quat="0.921954 0.288755 0.256959 -0.0243808" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.119872 0.05 0.001" pos="0.434308 -0.464233 0.673266" quat="0.986575 -0.0951115 0.100048 -0.087259" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0692009 0.0251061 0.001" pos="0.191118 -0.932025 0.520857" quat="0.503108 0.396802 -0.217655 -0.736245" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.111483 0.0337532 0.001" pos="-0.251427 -0.586937 0.85717" quat="0.698357 -0.05078 -0.524664 0.484196" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0766508 0.0240643 0.001" pos="0.277048 -0.531323 0.834149" quat="0.383507 -0.346085 0.0482637 -0.854879" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.103784 0.0406823 0.001" pos="0.413402 -0.378709 0.78176" quat="0.79725 0.22538 -0.344445 0.441536" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.093946 0.0311396 0.001" pos="0.369891 -0.458313 0.813138" quat="0.677645 -0.422091 -0.406758 -0.444053" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.113812 0.0346975 0.001" pos="0.465722 -0.484379 0.60361" quat="0.894406 0.00193957 0.404999 -0.189762" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0495074 0.0163462 0.001" pos="0.376851 -0.447343 0.736087" quat="0.992557 0.0160582 0.0638396 -0.10246" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.111625 0.0363234 0.001" pos="-0.353184 -0.708635 0.69671" quat="-0.0385578 -0.16207 -0.235543 0.957479" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.106071 0.0391739 0.001" pos="0.447107 -0.325465 0.689053" quat="0.593144 0.568505 0.434045 0.369577" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0688827 0.022814 0.001" pos="-0.264112 -0.737895 0.713044" quat="0.505569 0.0425374 0.201476 -0.837853" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0532397 0.0201213 0.001" pos="0.302874 -0.827014 0.583112" quat="0.965299 -0.0534016 0.10642 0.232424" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0509578 0.0162817 0.001" pos="0.154625 -0.930681 0.516788" quat="0.424166 0.297724 -0.0688567 -0.852469" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0693778 0.0231252 0.001" pos="0.376041 -0.484175 0.836275" quat="0.811902 0.193224 -0.365793 -0.411916" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0625518 0.0239192 0.001" pos="0.145773 -0.880768 0.600265" quat="0.342983 -0.42298 -0.253136 -0.799608" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0890297 0.0394307 0.001" pos="-0.408493 -0.508732 0.655172" quat="0.0144012 0.132435 0.0345511 -0.990485" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0516405 0.0160831 0.001" pos="0.259575 -0.808827 0.55363" quat="0.961342 0.0833916 0.206541 0.161892" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.073447 0.0277358 0.001" pos="-0.114604 -0.749479 0.77543" quat="0.868104 -0.412024 -0.102481 -0.257156" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.121049 0.0385048 0.001" pos="0.061298 -0.368166 0.729457" quat="0.111055 -0.595299 -0.107317 -0.788523" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0997 0.0362943 0.001" pos="-0.294673 -0.710475 0.811118" quat="0.0836031 0.240288 0.108715 0.960965" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.051542 0.0204106 0.001" pos="0.409719 -0.361078 0.69628" quat="0.816723 -0.2128 0.267195 0.465066" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0553987 0.0239048 0.001" pos="0.226038 -0.8395 0.492436" quat="0.885015 -0.0177219 0.465043 -0.0130433" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.105196 0.0320956 0.001" pos="0.0200938 -0.28346 0.697498" quat="-0.0513235 0.436973 0.663963 0.604627" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.079796 0.0292032 0.001" pos="-0.246841 -0.489862 0.746559" quat="0.86215 -0.113125 -0.378143 0.317661" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.118928 0.0464018 0.001" pos="-0.130063 -0.340797 0.617885" quat="0.347673 -0.110745 0.100537 0.925609" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0777604 0.0343832 0.001" pos="-0.0102331 -0.33239 0.660344" quat="0.624883 0.485494 0.368955 0.487533" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0508284 0.0224613 0.001" pos="-0.213733 -0.73198 0.758046" quat="0.767276 -0.109896 -0.0792735 -0.626838" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.109014 0.0341143 0.001" pos="0.113302 -0.230874 0.631947" quat="0.845465 -0.0201274 0.0658718 0.529571" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0634731 0.0211732 0.001" pos="0.158903 -0.328476 0.560336" quat="0.932687 -0.0718156 0.257955 0.241652" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.103955 0.0438218 0.001" pos="0.221975 -0.968067 0.476396" quat="0.433135 0.524893 -0.129108 -0.721258" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.124438 0.040386 0.001" pos="0.131349 -0.856738 0.703808" quat="0.103363 -0.476709 -0.166012 -0.857032" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0570944 0.0210676 0.001" pos="0.0996697 -0.282103 0.639551" quat="0.854211 0.21445 0.181689 0.437407" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.123537 0.0399275 0.001" pos="0.128583 -0.224138 0.578271" quat="0.775488 -0.231005 -0.0138957 0.58742" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0871648 0.0307781 0.001" pos="0.153815 -0.301325 0.648213" quat="0.973711 -0.10679 -0.0209819 0.200108" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0989743 0.0336502 0.001" pos="0.248163 -0.820069 0.688532" quat="0.760231 -0.296994 -0.564341 -0.123946" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.110071 0.0393436 0.001" pos="0.311338 -0.508404 0.880328" quat="0.523356 -0.457575 0.0218787 -0.718502" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0753872 0.0272774 0.001" pos="0.323024 -0.48795 0.843164" quat="0.653359 -0.365382 -0.0859301 -0.657446" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.114362 0.0387485 0.001" pos="-0.438686 -0.486187 0.654892" quat="0.0565865 -0.160386 0.0121885 0.985356" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0815549 0.032461 0.001" pos="-0.118842 -0.749228 0.818065" quat="0.923754 0.200333 -0.326273 -0.00957767" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.107529 0.0372605 0.001" pos="-0.140903 -0.681822 0.814412" quat="0.865844 -0.130602 -0.45323 -0.166854" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0846241 0.0294355 0.001" pos="0.0949187 -0.252056 0.602028" quat="0.727116 0.111617 0.186103 0.651313" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.108581 0.0375807 0.001" pos="-0.165703 -0.693521 0.871549" quat="0.784239 0.0121022 -0.583189 0.211456" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.109911 0.0431789 0.001" pos="-0.162949 -0.777622 0.811395" quat="0.656547 -0.582264 -0.0449905 -0.477378" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.109364 0.0447331 0.001" pos="0.208065 -0.430143 0.793598" quat="0.121695 0.374704 -0.109517 0.912575" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0863799 0.0317282 0.001" pos="0.13796 -0.920315 0.563202" quat="0.462969 -0.1948 0.277373 -0.81901" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0846774 0.0286699 0.001" pos="-0.434006 -0.555026 0.592503" quat="-0.0856786 -0.399524 -0.193639 0.891933" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0955618 0.0361503 0.001" pos="-0.185755 -0.824527 0.701767" quat="0.725921 0.00417428 0.290707 -0.623306" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0716365 0.0319348 0.001" pos="-0.00310711 -0.37614 0.696777" quat="0.364702 -0.0568918 -0.664037 -0.650238" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0847407 0.0341052 0.001" pos="0.0865078 -0.250492 0.609291" quat="0.693217 -0.120207 -0.0756877 0.706592" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0873615 0.0298509 0.001" pos="0.0381034 -0.395585 0.738572" quat="0.927509 -0.154638 -0.337087 0.0467723" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0809994 0.0355771 0.001" pos="0.389622 -0.464168 0.770116" quat="0.978585 0.00157197 -0.0801467 -0.189592" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0862193 0.0382296 0.001" pos="-0.120687 -0.471865 0.700644" quat="0.282618 -0.155762 0.0893759 -0.942273" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0431711 0.0167456 0.001" pos="0.235857 -0.908165 0.581093" quat="0.699636 -0.140775 0.292496 -0.636504" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0439187 0.015 0.001" pos="-0.0754666 -0.467739 0.662105" quat="0.222858 -0.305517 0.51343 -0.770314" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0998404 0.0347917 0.001" pos="-0.17388 -0.759469 0.8224" quat="0.870974 -0.0369281 -0.408919 -0.269861" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0438741 0.0171526 0.001" pos="0.288848 -0.504854 0.817414" quat="0.321336 -0.366075 0.0884818 -0.868851" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0591148 0.0232833 0.001" pos="0.0769782 -0.475057 0.681041" quat="0.920576 -0.383122 -0.0734074 -0.0192032" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0988518 0.0436268 0.001" pos="0.0405548 -0.373587 0.722993" quat="0.867443 0.312985 -0.200906 0.330483" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.113039 0.046855 0.001" pos="-0.292428 -0.672936 0.736786" quat="0.712347 -0.140347 -0.0630395 -0.684756" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.111545 0.0380734 0.001" pos="0.458791 -0.43003 0.59171" quat="0.840756 -0.255468 0.440604 0.183667" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0467535 0.0155767 0.001" pos="0.0494935 -0.525191 0.67988" quat="0.869554 0.313284 -0.085102 -0.372138" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.101425 0.0325952 0.001" pos="0.247247 -0.923136 0.464327" quat="0.866503 0.194208 0.287432 -0.358941" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.081291 0.0334932 0.001" pos="0.143826 -0.867863 0.656476" quat="0.134467 -0.420218 -0.0861526 -0.89326" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0707711 0.0246663 0.001" pos="-0.287314 -0.652728 0.709493" quat="0.159889 0.0852618 0.394988 0.900639" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.110548 0.0346732 0.001" pos="0.180339 -0.306396 0.653212" quat="0.942626 -0.301697 -0.0616013 0.129001" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0722394 0.0323404 0.001" pos="-0.364089 -0.497692 0.716289" quat="0.497824 0.333546 -0.179369 0.780221" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.112412 0.0358975 0.001" pos="-0.250412 -0.653621 0.849274" quat="0.522273 0.386978 -0.366325 0.665796" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.109355 0.0445512 0.001" pos="-0.434464 -0.453595 0.637853" quat="0.475632 -0.107128 0.0544661 0.871396" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0642403 0.022212 0.001" pos="-0.288362 -0.658074 0.690684" quat="0.716093 -0.035325 0.0301016 -0.69646" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0406828 0.015 0.001" pos="0.35688 -0.385648 0.74831" quat="0.890904 0.0380921 0.168983 0.419863" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0897249 0.0333045 0.001" pos="-0.0842529 -0.529357 0.708263" quat="0.266766 -0.011127 -0.403965 -0.874942" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.116489 0.0383999 0.001" pos="-0.362828 -0.647116 0.72157" quat="0.0633302 -0.166758 -0.283646 0.942192" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0882066 0.0291181 0.001" pos="0.155667 -0.929115 0.64682" quat="0.303006 -0.488774 -0.185552 -0.79678" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.096177 0.0420017 0.001" pos="0.280391 -0.423223 0.801303" quat="0.505838 0.397081 -0.505596 0.575176" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0419006 0.0182765 0.001" pos="0.353668 -0.469795 0.800036" quat="0.753915 0.367529 -0.439296 -0.321798" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.105153 0.0377893 0.001" pos="0.377073 -0.55885 0.727922" quat="0.818902 -0.412099 0.170618 -0.361197" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0774189 0.0244899 0.001" pos="-0.357855 -0.597843 0.633398" quat="0.199595 0.104044 0.295929 -0.928312" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.120399 0.0451477 0.001" pos="0.400164 -0.529883 0.609048" quat="0.868943 0.234275 0.204221 -0.385158" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0591022 0.023334 0.001" pos="0.103736 -0.401524 0.66556" quat="0.548326 -0.446115 -0.201673 -0.677974" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.041525 0.0165837 0.001" pos="-0.277438 -0.631673 0.739233" quat="0.836375 0.22477 -0.334499 -0.371572" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.112686 0.0376282 0.001" pos="0.41361 -0.450406 0.691139" quat="0.984286 -0.132228 0.070442 0.093464" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0856136 0.0290257 0.001" pos="0.149503 -0.30758 0.62957" quat="0.972993 0.101922 0.0244409 0.20567" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0537226 0.0180255 0.001" pos="0.235454 -0.498963 0.736858" quat="0.258812 -0.313885 -0.129931 -0.904218" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.11545 0.0390818 0.001" pos="-0.123332 -0.392845 0.563743" quat="0.249264 -0.0740874 0.303774 0.91657" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0849544 0.0309114 0.001" pos="-0.396997 -0.514114 0.757086" quat="0.147145 0.59947 0.153896 0.771557" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.104597 0.0347306 0.001" pos="-0.343568 -0.61663 0.745138" quat="0.253201 -0.0692087 -0.0318596 0.964409" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.101379 0.0311048 0.001" pos="0.416929 -0.368822 0.771857" quat="0.942875 0.248439 0.127297 0.181825" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0445095 0.019039 0.001" pos="-0.336549 -0.609607 0.669408" quat="0.238354 0.222976 -0.187999 -0.92635" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0651977 0.0241209 0.001" pos="0.28505 -0.462056 0.822765" quat="0.277593 -0.437917 -0.0728419 -0.851977" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.117358 0.0378928 0.001" pos="0.371512 -0.421125 0.858884" quat="0.769002 -0.124013 -0.589933 -0.212686" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0547809 0.0215381 0.001" pos="0.311097 -0.347428 0.704435" quat="0.585856 -0.199376 -0.0995919 0.779168" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.110148 0.0454178 0.001" pos="0.256004 -0.329917 0.736987" quat="0.578994 0.00999936 -0.160228 0.799371" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0448098 0.0163055 0.001" pos="0.18245 -0.869205 0.510335" quat="0.687875 0.301208 -0.00561209 -0.660356" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0767656 0.0237216 0.001" pos="-0.156886 -0.785291 0.694925" quat="0.792698 0.162019 0.092431 -0.580376" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0931099 0.0283341 0.001" pos="0.156877 -0.319938 0.612296" quat="0.985712 -0.0063888 -0.0112503 0.167939" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0418045 0.0158572 0.001" pos="-0.0963112 -0.426802 0.652917" quat="0.0232611 0.0811097 -0.0492375 -0.995216" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0984435 0.0318057 0.001" pos="-0.387898 -0.45486 0.686023" quat="0.537024 0.123881 -0.0469079 0.833102" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.103653 0.0386522 0.001" pos="-0.395454 -0.510651 0.65022" quat="0.176564 0.00158041 0.383021 0.906707" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0667647 0.0278363 0.001" pos="-0.0501313 -0.539983 0.689081" quat="0.206563 -0.345559 0.711324 -0.576141" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.102063 0.0440932 0.001" pos="0.21915 -0.474289 0.830883" quat="-0.158267 -0.313697 0.472422 -0.808309" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0766367 0.025206 0.001" pos="0.402853 -0.456253 0.734802" quat="0.985234 -0.106663 0.0689627 -0.114809" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0968976 0.0368966 0.001" pos="0.316295 -0.360166 0.798041" quat="0.698563 0.140602 -0.0316611 0.700884" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0620871 0.0195245 0.001" pos="0.367443 -0.482599 0.818852" quat="0.836891 0.0654162 -0.289442 -0.459955" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.115902 0.0493177 0.001" pos="0.296518 -0.908361 0.438203" quat="0.820425 -0.213067 0.529664 0.0309904" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0446906 0.015 0.001" pos="0.361332 -0.352695 0.695742" quat="0.728506 -0.338962 0.154164 0.574993" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0740545 0.0237503 0.001" pos="0.315511 -0.339117 0.768311" quat="0.669117 -0.0331077 -0.0686764 0.739236" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.122542 0.0459 0.001" pos="-0.408229 -0.46934 0.768654" quat="0.578624 0.167966 -0.438431 0.666904" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.116408 0.0455178 0.001" pos="0.344479 -0.805974 0.541887" quat="0.952953 -0.14792 0.172266 0.200812" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0777014 0.0275046 0.001" pos="0.123787 -0.285663 0.618501" quat="0.915681 -0.145427 -0.00931093 0.374557" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0426441 0.0159683 0.001" pos="-0.161441 -0.781018 0.751212" quat="0.790542 0.405693 -0.127218 -0.440763" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0732266 0.0308291 0.001" pos="-0.404306 -0.619246 0.626473" quat="0.322351 0.341203 -0.271039 -0.840362" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0462895 0.0180454 0.001" pos="0.28635 -0.881579 0.588119" quat="0.778107 0.554063 -0.237708 0.176235" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.112184 0.0471415 0.001" pos="0.391411 -0.519052 0.855814" quat="0.814034 -0.167778 -0.161899 -0.531966" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.10326 0.0385987 0.001" pos="0.469625 -0.532785 0.698265" quat="0.885984 -0.149917 0.0758772 -0.432203" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.109549 0.0419389 0.001" pos="0.429923 -0.520865 0.765824" quat="0.970586 -0.0930424 0.0718064 -0.210119" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0693718 0.0214638 0.001" pos="0.381305 -0.367242 0.692815" quat="0.753885 -0.31925 -0.246921 0.518427" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0458434 0.0163135 0.001" pos="-0.361438 -0.609308 0.66881" quat="0.521527 0.186221 -0.468834 -0.688132" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0468459 0.0177719 0.001" pos="0.377412 -0.471982 0.725582" quat="0.887821 -0.294885 -0.0572947 -0.348618" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0972922 0.0377394 0.001" pos="0.253808 -0.950497 0.543527" quat="0.647026 0.400404 -0.0455021 -0.647274" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0600729 0.0212582 0.001" pos="0.0359779 -0.548068 0.671315" quat="0.742803 0.39235 -0.188273 -0.508781" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.116722 0.0456263 0.001" pos="-0.25638 -0.438809 0.744948" quat="0.79597 -0.010933 -0.303234 0.523794" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.086822 0.027123 0.001" pos="0.129805 -0.415814 0.629888" quat="0.925455 -0.155874 -0.159372 -0.306328" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0546818 0.0195541 0.001" pos="0.268139 -0.423621 0.786762" quat="0.475425 0.0586904 -0.453556 0.751541" material="leaf"/>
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
    <body name="avocado" pos="0.0477575 -0.331099 0.563231" quat="0.997079 0.0739621 -0.0190416 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0190772 0.0190772 0.0248935" pos="0 0 -0.00636912" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0140858 0.0140858 0.0228868" pos="0 0 0.00837583" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0292626 -0.000712792 0.00106973 0.0553539" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000712792 0.00106973 0.0553539 -0.00285117 0.00427893 0.0814452" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00285117 0.00427893 0.0814452 -0.00641513 0.00962759 0.107536" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0151692 0.0622633 0.52883" xyaxes="-0.996586 -0.0825626 0 -0.00716871 0.0865312 0.996223" fovy="69.4"/>
  </worldbody>
</mujoco>
