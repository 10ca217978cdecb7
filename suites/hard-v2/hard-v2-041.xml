<mujoco model="hard-v2-041">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.290552" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.290552 0.0517631 -0.421071 0.477598" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0517631 -0.421071 0.477598 0.0683277 -0.411125 0.605872" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.0683277 -0.411125 0.605872 0.111717 -0.406606 0.686887" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.0683277 -0.411125 0.605872 0.121047 -0.410586 0.67188" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.0683277 -0.411125 0.605872 0.129869 -0.397097 0.675186" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.0517631 -0.421071 0.477598 0.0872401 -0.286138 0.533374" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.0872401 -0.286138 0.533374 0.0824453 -0.249366 0.576599" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.0872401 -0.286138 0.533374 0.0785634 -0.246774 0.540787" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0517631 -0.421071 0.477598 0.02671 -0.339652 0.604188" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.02671 -0.339652 0.604188 0.0631747 -0.290524 0.682176" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.02671 -0.339652 0.604188 0.0529647 -0.284132 0.697109" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.02671 -0.339652 0.604188 -0.0134536 -0.321394 0.704733" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.290552 -0.0608113 -0.527217 0.50596" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.0608113 -0.527217 0.50596 -0.0683973 -0.499253 0.645086" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.0683973 -0.499253 0.645086 -0.0738569 -0.521727 0.734912" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.0683973 -0.499253 0.645086 -0.0484298 -0.479387 0.738391" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="-0.0608113 -0.527217 0.50596 -0.116021 -0.575302 0.645648" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.116021 -0.575302 0.645648 -0.11172 -0.579844 0.76542" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.116021 -0.575302 0.645648 -0.185598 -0.592559 0.718657" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.116021 -0.575302 0.645648 -0.120271 -0.564237 0.756492" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.0608113 -0.527217 0.50596 -0.145252 -0.590382 0.643635" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.145252 -0.590382 0.643635 -0.226644 -0.610731 0.711548" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.145252 -0.590382 0.643635 -0.243461 -0.611088 0.71086" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.290552 0.0875955 -0.636672 0.537468" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="0.0875955 -0.636672 0.537468 0.0920723 -0.674544 0.733665" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.0920723 -0.674544 0.733665 0.0863457 -0.746484 0.844649" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.0920723 -0.674544 0.733665 0.0565857 -0.651034 0.851984" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.0920723 -0.674544 0.733665 0.0800518 -0.738974 0.850075" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00848528" fromto="0.0875955 -0.636672 0.537468 0.215438 -0.774944 0.64582" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.215438 -0.774944 0.64582 0.259044 -0.838639 0.756425" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.215438 -0.774944 0.64582 0.276752 -0.892601 0.682148" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.215438 -0.774944 0.64582 0.328437 -0.869236 0.692051" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.003" fromto="-0.0497115 -0.480662 0.732402 -0.0082596 -0.375148 0.701065" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0949293 0.0323948 0.001" pos="0.307218 -0.923014 0.782982" quat="0.711288 -0.365531 -0.43059 -0.418388" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0698736 0.0234906 0.001" pos="0.033511 -0.333879 0.760141" quat="0.604624 -0.17212 -0.502559 -0.593497" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0961713 0.043013 0.001" pos="0.160074 -0.256471 0.686082" quat="0.851307 -0.506957 -0.0212359 0.13349" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.124673 0.0417987 0.001" pos="-0.0477881 -0.752378 0.875254" quat="0.00566351 -0.136724 0.215778 -0.966806" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0623018 0.0223696 0.001" pos="-0.261011 -0.54568 0.711386" quat="0.456889 0.0423748 -0.0380453 0.887699" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0964601 0.0358721 0.001" pos="-0.060187 -0.485364 0.794424" quat="0.838469 -0.167758 -0.246448 0.45617" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.106732 0.0412747 0.001" pos="0.108073 -0.519066 0.713821" quat="0.546507 -0.438411 0.144186 -0.698811" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.120825 0.0414748 0.001" pos="0.184741 -0.725111 0.783005" quat="0.365699 0.467021 -0.120557 0.796004" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0732825 0.0248666 0.001" pos="0.158787 -0.737501 0.88998" quat="0.955986 0.178929 -0.226837 0.051185" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.054297 0.0182777 0.001" pos="-0.235123 -0.547976 0.704757" quat="0.34372 -0.0468479 0.0965007 0.932925" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.103974 0.04634 0.001" pos="0.0686028 -0.145148 0.522844" quat="0.63251 -0.201201 0.103354 0.740788" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0573033 0.0247847 0.001" pos="0.0885412 -0.346683 0.710166" quat="0.837928 -0.172238 -0.286152 -0.431656" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.093896 0.0388111 0.001" pos="-0.0231574 -0.41861 0.752828" quat="0.671484 0.0674802 -0.391717 -0.625391" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0540943 0.0237367 0.001" pos="-0.052873 -0.569297 0.743352" quat="0.987073 -0.0650457 -0.14475 -0.0224211" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.10576 0.0432604 0.001" pos="0.154809 -0.851734 0.800701" quat="0.16498 -0.289881 -0.128674 -0.933913" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.102407 0.0459087 0.001" pos="0.188565 -0.757424 0.890926" quat="0.978252 0.0717557 -0.182748 -0.066915" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0953979 0.0381385 0.001" pos="0.198131 -0.47328 0.673937" quat="0.894509 0.308964 -0.0533247 -0.318671" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.081153 0.0364255 0.001" pos="0.338276 -0.922587 0.614612" quat="0.903894 -0.0538616 0.397398 -0.148827" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0865319 0.0373552 0.001" pos="-0.0795313 -0.396622 0.720815" quat="0.407264 -0.088904 -0.0011347 -0.908972" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.116169 0.0470221 0.001" pos="-0.0741005 -0.660549 0.847963" quat="0.0368092 0.0121962 0.0554624 -0.997708" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0653604 0.0244529 0.001" pos="-0.0463361 -0.62402 0.780626" quat="0.951415 0.0403216 -0.111489 -0.284172" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0714177 0.0226539 0.001" pos="0.056344 -0.573644 0.812956" quat="0.651809 -0.0544688 -0.0784959 0.752341" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.11846 0.0414117 0.001" pos="0.403533 -0.777986 0.691483" quat="0.965719 0.146618 -0.039011 0.210639" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.104216 0.0426048 0.001" pos="0.0163827 -0.440197 0.736524" quat="0.0425563 -0.426266 0.222711 -0.87572" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0443347 0.015 0.001" pos="-0.155021 -0.617703 0.77999" quat="0.338626 -0.142979 0.0298762 -0.929514" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0786301 0.026129 0.001" pos="-0.12211 -0.430076 0.765315" quat="0.321927 0.0852306 -0.270863 0.903179" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.102175 0.0412735 0.001" pos="-0.184705 -0.656866 0.770456" quat="0.458001 -0.108139 -0.12852 -0.872939" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0954601 0.0405038 0.001" pos="-0.0184406 -0.256804 0.748534" quat="0.338759 0.125733 -0.632335 0.685263" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.102866 0.0323697 0.001" pos="0.148528 -0.156106 0.547822" quat="0.873435 -0.132061 0.0696877 0.463482" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0794268 0.0250615 0.001" pos="0.0898615 -0.382841 0.759522" quat="0.186854 0.503229 -0.157748 0.828832" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0636178 0.0247978 0.001" pos="0.108803 -0.595003 0.835148" quat="0.866213 -0.090805 -0.206157 0.446015" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.105776 0.0332177 0.001" pos="-0.26409 -0.716527 0.676791" quat="0.515492 0.203583 -0.107993 -0.825324" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.105606 0.0413831 0.001" pos="0.150049 -0.70459 0.893154" quat="0.703287 0.595146 -0.385939 0.0473097" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0465155 0.0190317 0.001" pos="0.0694469 -0.246272 0.651556" quat="0.807081 0.203129 0.316095 0.45546" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.083975 0.034365 0.001" pos="0.146439 -0.303838 0.662699" quat="0.786816 -0.11416 -0.0764169 0.601705" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0770389 0.0261303 0.001" pos="-0.289831 -0.535712 0.707212" quat="0.446229 0.00953167 -0.0114607 0.894795" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.11633 0.0431162 0.001" pos="-0.266526 -0.739148 0.72389" quat="0.590684 -0.242134 0.213736 -0.739446" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0596263 0.0217292 0.001" pos="0.137867 -0.355336 0.631822" quat="0.893645 0.206062 0.151359 0.36882" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0901257 0.0368896 0.001" pos="-0.153495 -0.560985 0.811478" quat="0.723354 0.336981 -0.443044 0.408552" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0460784 0.0186491 0.001" pos="0.194373 -0.838677 0.742531" quat="0.261403 -0.201148 -0.195176 -0.923642" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.100378 0.0421987 0.001" pos="0.127722 -0.22639 0.637573" quat="0.907171 0.184985 0.217816 0.308833" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.091 0.0356625 0.001" pos="-0.03106 -0.416636 0.747364" quat="0.497363 -0.410489 0.199233 -0.737858" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0827753 0.0311382 0.001" pos="-0.204331 -0.563667 0.785216" quat="0.0718448 0.150868 0.0693963 0.983494" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0696536 0.0300645 0.001" pos="0.196644 -0.363433 0.636732" quat="0.923954 -0.222017 0.173136 0.258922" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0662137 0.0296175 0.001" pos="0.0573031 -0.370298 0.696683" quat="0.771545 0.0724658 -0.527366 -0.348357" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0609797 0.0192091 0.001" pos="0.0851338 -0.225353 0.651781" quat="0.793606 -0.150632 0.120991 0.57694" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0900432 0.0380333 0.001" pos="0.36464 -0.860629 0.680551" quat="0.84511 0.533102 -0.0344974 0.0200369" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0542233 0.0239178 0.001" pos="0.248982 -0.948544 0.652299" quat="0.40182 0.371425 -0.211925 -0.809736" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.107346 0.0370773 0.001" pos="0.224659 -0.387675 0.64927" quat="0.975486 0.163284 0.135473 0.0584128" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0443451 0.0198955 0.001" pos="0.331513 -0.89342 0.642113" quat="0.793262 0.11424 0.407292 -0.437947" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0959202 0.0302077 0.001" pos="0.0135584 -0.215807 0.462617" quat="0.397423 -0.189158 0.504676 0.742682" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0543266 0.0213875 0.001" pos="-0.160329 -0.594169 0.783194" quat="0.797305 0.215765 -0.547624 0.133635" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.109191 0.0385973 0.001" pos="0.159961 -0.694935 0.890538" quat="0.861422 -0.362686 -0.231472 -0.269873" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0547489 0.0201963 0.001" pos="-0.254909 -0.550875 0.718592" quat="0.396566 0.285036 0.329562 0.808009" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.115899 0.0474261 0.001" pos="-0.292182 -0.636298 0.656519" quat="0.21361 0.217361 0.154894 -0.939751" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0939308 0.0283658 0.001" pos="0.260477 -0.939908 0.774047" quat="0.357283 -0.559443 -0.0363413 -0.747029" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0690725 0.0226951 0.001" pos="-0.243211 -0.54016 0.669305" quat="0.387696 -0.0561198 -0.0189137 0.919883" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0428344 0.0173009 0.001" pos="-0.0653186 -0.555074 0.772019" quat="0.742071 0.651471 -0.0492379 0.149973" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.110372 0.0365562 0.001" pos="0.203028 -0.949822 0.753655" quat="0.525725 -0.0652324 0.105943 -0.841507" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0528534 0.0188324 0.001" pos="-0.132418 -0.555669 0.73967" quat="0.234046 -0.117028 0.307629 -0.914818" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.098492 0.0329158 0.001" pos="0.0230754 -0.177463 0.674949" quat="0.566323 0.223005 0.42331 0.671085" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.109324 0.0429637 0.001" pos="0.423062 -0.839927 0.625773" quat="0.943496 -0.192515 0.235404 0.131676" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.123111 0.05 0.001" pos="0.325323 -0.950001 0.708674" quat="0.859422 0.0366333 0.180825 -0.476816" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0866303 0.0374676 0.001" pos="-0.104617 -0.465129 0.769361" quat="0.748853 0.125875 0.0112684 0.650574" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.119896 0.0374488 0.001" pos="-0.0265131 -0.650419 0.795872" quat="0.914849 -0.0978816 -0.149028 -0.3623" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.107406 0.0422191 0.001" pos="-0.292234 -0.587465 0.616139" quat="-0.0191179 -0.276185 -0.267285 0.922992" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.118239 0.05 0.001" pos="-0.0345535 -0.710105 0.856022" quat="0.0429219 0.192202 -0.000299042 0.980416" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.124789 0.0494349 0.001" pos="-0.276501 -0.513796 0.805642" quat="0.427105 0.446544 0.0277592 0.785754" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0489301 0.0218489 0.001" pos="0.225222 -0.867027 0.687158" quat="0.598367 -0.240744 0.4017 -0.650105" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0503274 0.0207849 0.001" pos="-0.166955 -0.610995 0.760987" quat="0.265406 -0.112319 -0.0778799 -0.9544" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0606187 0.0256131 0.001" pos="0.0243642 -0.221441 0.587035" quat="0.269966 0.262196 -0.272781 0.885417" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0823689 0.0253868 0.001" pos="0.370585 -0.869495 0.779824" quat="0.827841 -0.176391 -0.520488 -0.112507" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.120102 0.0486369 0.001" pos="-0.333042 -0.568058 0.645036" quat="0.127895 -0.250296 -0.117071 0.952517" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0739062 0.0289535 0.001" pos="-0.0869756 -0.332181 0.657184" quat="0.0156457 0.064312 -0.121748 -0.990352" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0538536 0.0216869 0.001" pos="0.146646 -0.769964 0.83114" quat="0.922495 0.283653 -0.102781 -0.240791" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0537625 0.0208725 0.001" pos="0.321901 -0.814838 0.76807" quat="0.980368 0.0211995 -0.0943371 0.17184" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.114817 0.0431827 0.001" pos="-0.0373244 -0.653357 0.801547" quat="0.900131 -0.0961225 -0.150353 -0.39739" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0834663 0.0325369 0.001" pos="0.311857 -0.807589 0.71066" quat="0.941262 -0.160647 -0.289396 -0.0668468" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0679273 0.0232186 0.001" pos="-0.060725 -0.598183 0.712696" quat="0.723149 -0.219053 0.187648 -0.627583" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0488801 0.0218944 0.001" pos="-0.0788755 -0.517179 0.768846" quat="0.900541 0.114172 -0.0546473 0.415938" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0798288 0.0240097 0.001" pos="-0.120494 -0.658788 0.732927" quat="0.569822 -0.403383 0.185377 -0.691535" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.045631 0.015 0.001" pos="0.0336748 -0.298404 0.731685" quat="0.92909 0.0698285 -0.276983 0.234938" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0475335 0.0201047 0.001" pos="0.106773 -0.623263 0.8726" quat="0.934368 0.111427 -0.200361 0.272757" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0673846 0.0280762 0.001" pos="-0.0680615 -0.597829 0.709865" quat="0.721373 0.0754848 -0.0684095 -0.685013" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0566161 0.0228013 0.001" pos="0.092915 -0.693211 0.88496" quat="0.696586 0.233129 -0.393979 0.552449" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0950325 0.0307019 0.001" pos="-0.199702 -0.490036 0.77012" quat="0.366163 -0.0679233 -0.354475 0.857705" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0413722 0.0157204 0.001" pos="-0.182722 -0.610617 0.728212" quat="0.740108 -0.0603871 -0.643517 -0.185685" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.104438 0.0410061 0.001" pos="-0.222963 -0.717338 0.681878" quat="0.583583 0.21481 -0.29296 -0.726266" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.104045 0.0467706 0.001" pos="-0.0141596 -0.583714 0.780055" quat="0.805872 0.0111324 -0.257073 -0.533255" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0769801 0.0307568 0.001" pos="-0.247632 -0.531407 0.698438" quat="0.333715 -0.116013 -0.112853 0.928676" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.124898 0.0444117 0.001" pos="0.0257517 -0.647774 0.906435" quat="0.444068 0.280859 -0.319667 0.788501" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0549735 0.0171604 0.001" pos="0.307202 -0.906805 0.743527" quat="0.753753 -0.386569 -0.406016 -0.342887" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.113724 0.0356142 0.001" pos="-0.133589 -0.280682 0.682829" quat="0.118198 -0.139242 -0.358607 0.915446" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0661224 0.0291806 0.001" pos="0.200306 -0.889134 0.754286" quat="0.370244 -0.207224 0.236707 -0.874041" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.101331 0.0344322 0.001" pos="0.0832526 -0.361292 0.772296" quat="0.611651 -0.46063 -0.165122 -0.621642" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0736108 0.0274123 0.001" pos="0.0934477 -0.169194 0.540498" quat="0.650858 -0.372112 -0.0636045 0.658689" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.103731 0.0396755 0.001" pos="-0.266239 -0.727092 0.721873" quat="0.621773 0.132188 -0.231179 -0.736533" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.113979 0.0361003 0.001" pos="0.0500232 -0.192898 0.651911" quat="0.542247 0.303966 -0.433249 0.652586" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0824688 0.0265622 0.001" pos="0.368956 -0.892361 0.71375" quat="0.825906 0.539322 -0.136924 0.0908987" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.100544 0.0373199 0.001" pos="0.267344 -0.948075 0.710185" quat="0.49145 -0.379417 0.280666 -0.731947" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.102015 0.0364282 0.001" pos="0.155277 -0.246721 0.66382" quat="0.890933 -0.399027 -0.000253092 0.216832" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.121508 0.0445735 0.001" pos="-0.167719 -0.700557 0.795866" quat="0.521615 -0.151015 0.029163 -0.839203" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0852554 0.0348611 0.001" pos="-0.194789 -0.53124 0.785877" quat="0.268504 0.123512 -0.113512 0.94856" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0921314 0.0397923 0.001" pos="0.121 -0.647157 0.86546" quat="0.774128 0.217187 -0.380073 0.457275" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0553557 0.0184088 0.001" pos="-0.284764 -0.580596 0.667906" quat="0.252927 -0.201107 0.194313 0.926189" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0779285 0.0287889 0.001" pos="0.00909587 -0.32034 0.770595" quat="0.227104 -0.460856 -4.44379e-05 -0.857925" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0629477 0.0247821 0.001" pos="0.140112 -0.346486 0.646619" quat="0.887353 -0.113876 -0.0149727 0.446557" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0994034 0.0424706 0.001" pos="0.00394798 -0.814266 0.817924" quat="0.377847 -0.1389 0.513852 -0.757558" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.118491 0.0453686 0.001" pos="-0.0760165 -0.440106 0.77777" quat="0.636301 -0.510764 -0.432875 0.383223" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0723061 0.0254476 0.001" pos="-0.000963377 -0.414618 0.710652" quat="0.878527 -0.168149 -0.0543495 0.443804" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0575712 0.0209868 0.001" pos="-0.239933 -0.630822 0.639003" quat="0.256496 0.262005 0.114125 -0.92333" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0878386 0.0380409 0.001" pos="0.219947 -0.933893 0.618255" quat="0.570547 -0.0106094 0.451486 -0.685948" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0719902 0.0304931 0.001" pos="-0.119881 -0.435832 0.744686" quat="0.235242 0.246272 0.261696 0.903065" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0781533 0.0258079 0.001" pos="0.153988 -0.795394 0.855342" quat="0.943967 0.0760212 -0.0554263 -0.316346" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0408246 0.015 0.001" pos="-0.0762382 -0.529476 0.733067" quat="0.483607 -0.290578 -0.0575694 -0.823635" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.062171 0.0242956 0.001" pos="0.105934 -0.59792 0.878334" quat="0.905143 0.0155861 -0.182772 0.383494" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.115471 0.05 0.001" pos="0.0864659 -0.287406 0.725223" quat="0.649597 -0.0241049 -0.307499 0.694901" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.101029 0.0381593 0.001" pos="0.044072 -0.844547 0.819139" quat="0.309952 0.498424 -0.545805 -0.597997" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0826744 0.0305894 0.001" pos="0.0980812 -0.336129 0.728198" quat="0.616667 0.12961 -0.351737 0.692246" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.104273 0.0364968 0.001" pos="0.348922 -0.775887 0.803438" quat="0.927917 -0.125481 -0.246226 0.250196" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0580076 0.0234822 0.001" pos="0.326431 -0.853019 0.690274" quat="0.98819 0.0621023 -0.139658 0.0109489" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.102232 0.0309403 0.001" pos="-0.0535429 -0.292968 0.726283" quat="-0.088804 0.286266 0.454338 0.838894" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.123204 0.0385785 0.001" pos="-0.186897 -0.711532 0.757241" quat="0.70057 -0.16423 -0.272353 -0.638791" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0979244 0.0404498 0.001" pos="-0.0183171 -0.209788 0.661554" quat="0.345252 -0.327833 -0.593618 0.648802" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0794558 0.0241612 0.001" pos="0.134404 -0.621941 0.895677" quat="0.899997 -0.314191 -0.293691 0.0709578" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0780531 0.0314184 0.001" pos="-0.0339603 -0.591387 0.753755" quat="0.959246 -0.192541 -0.130443 -0.160499" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.116172 0.0388052 0.001" pos="-0.242103 -0.718788 0.651658" quat="0.548827 -0.0621214 0.297338 -0.778794" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.068092 0.0216024 0.001" pos="-0.0367531 -0.552403 0.726575" quat="0.884577 0.425408 -0.0337739 0.188178" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.11964 0.0481921 0.001" pos="0.233817 -0.974896 0.779678" quat="0.525197 -0.254406 -0.330252 -0.741875" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.106768 0.0384447 0.001" pos="0.00159277 -0.355677 0.750187" quat="0.282594 -0.489649 -0.123734 -0.815521" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.041695 0.015 0.001" pos="-0.156363 -0.604594 0.773314" quat="0.398795 -0.150537 -0.0307453 -0.904077" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.103387 0.0443098 0.001" pos="0.36176 -0.794453 0.738069" quat="0.980904 -0.149352 -0.0678811 0.104466" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.060343 0.0221176 0.001" pos="-0.049155 -0.543785 0.697971" quat="0.92363 -0.286818 -0.179151 0.180408" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0924312 0.0412018 0.001" pos="0.106406 -0.824412 0.777035" quat="0.75495 0.12219 0.0958938 -0.637121" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0860909 0.026145 0.001" pos="-0.198706 -0.686564 0.699838" quat="0.6032 0.0624273 -0.0451317 -0.793861" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.105654 0.0415735 0.001" pos="-0.000641388 -0.541283 0.787415" quat="0.966576 -0.163514 -0.138015 0.141228" material="leaf"/>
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
    <body name="avocado" pos="-0.0148364 -0.354015 0.608573" quat="0.996172 0.03957 0.0779461 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0185073 0.0185073 0.0212604" pos="0 0 -0.00838707" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0117835 0.0117835 0.0186179" pos="0 0 0.0110296" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0276474 -0.00088857 -0.001526 0.049687" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00088857 -0.001526 0.049687 -0.00355428 -0.006104 0.0717265" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00355428 -0.006104 0.0717265 -0.00799713 -0.013734 0.0937661" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0139397 -0.0213534 0.592236" xyaxes="-0.988157 0.153449 0 0.00382381 0.0246239 0.999689" fovy="69.4"/>
  </worldbody>
</mujoco>
