<mujoco model="hard-v2-297">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.352782" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.352782 0.101964 -0.527997 0.612757" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.101964 -0.527997 0.612757 0.217737 -0.449014 0.730704" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.217737 -0.449014 0.730704 0.298426 -0.435649 0.840693" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.217737 -0.449014 0.730704 0.307119 -0.354223 0.792041" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.101964 -0.527997 0.612757 0.100282 -0.545673 0.808522" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="0.100282 -0.545673 0.808522 0.116553 -0.597086 0.917628" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.100282 -0.545673 0.808522 0.08016 -0.586971 0.942131" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.352782 0.0657533 -0.397247 0.574606" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0657533 -0.397247 0.574606 0.0632668 -0.387213 0.726306" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.0632668 -0.387213 0.726306 0.0584842 -0.399375 0.817713" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.0632668 -0.387213 0.726306 0.0815469 -0.421038 0.838191" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.0069282" fromto="0.0657533 -0.397247 0.574606 0.0859105 -0.393488 0.771396" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.0859105 -0.393488 0.771396 0.0590795 -0.345178 0.858372" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.0859105 -0.393488 0.771396 0.120328 -0.427402 0.905391" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="0.0657533 -0.397247 0.574606 0.0521222 -0.291045 0.690259" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.0521222 -0.291045 0.690259 0.0570659 -0.265321 0.703056" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.0521222 -0.291045 0.690259 0.0391838 -0.268475 0.716083" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.352782 -0.0444491 -0.499507 0.507233" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="-0.0444491 -0.499507 0.507233 -0.0863607 -0.522688 0.615458" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.0863607 -0.522688 0.615458 -0.117185 -0.556966 0.672461" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.0863607 -0.522688 0.615458 -0.127826 -0.548029 0.679961" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.0863607 -0.522688 0.615458 -0.151339 -0.51971 0.681205" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="-0.0444491 -0.499507 0.507233 -0.106081 -0.511845 0.589653" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.106081 -0.511845 0.589653 -0.129923 -0.476307 0.652606" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.106081 -0.511845 0.589653 -0.141761 -0.482779 0.648196" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="-0.0444491 -0.499507 0.507233 -0.125537 -0.528146 0.591443" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.125537 -0.528146 0.591443 -0.217434 -0.526821 0.613708" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.125537 -0.528146 0.591443 -0.208075 -0.523421 0.630446" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.352782 -0.0973279 -0.608468 0.545488" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="-0.0973279 -0.608468 0.545488 -0.219339 -0.614082 0.697877" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.219339 -0.614082 0.697877 -0.315063 -0.571775 0.813216" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.219339 -0.614082 0.697877 -0.354108 -0.586151 0.757337" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="-0.0973279 -0.608468 0.545488 -0.159779 -0.6186 0.709651" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.159779 -0.6186 0.709651 -0.169692 -0.649547 0.844674" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="-0.159779 -0.6186 0.709651 -0.161473 -0.654364 0.822038" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="-0.0973279 -0.608468 0.545488 -0.265766 -0.624844 0.62293" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="-0.265766 -0.624844 0.62293 -0.383841 -0.60352 0.659402" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.265766 -0.624844 0.62293 -0.383692 -0.644474 0.634335" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.012" fromto="0.01 -0.5 0.352782 0.0419751 -0.585562 0.493691" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00848528" fromto="0.0419751 -0.585562 0.493691 0.0233962 -0.600887 0.618696" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="0.0233962 -0.600887 0.618696 0.0402092 -0.583052 0.696662" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="0.0233962 -0.600887 0.618696 0.0284304 -0.638249 0.686081" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="0.0233962 -0.600887 0.618696 -0.0169764 -0.622104 0.698428" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00848528" fromto="0.0419751 -0.585562 0.493691 0.115467 -0.672149 0.531875" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="0.115467 -0.672149 0.531875 0.180987 -0.726864 0.533142" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="0.115467 -0.672149 0.531875 0.188182 -0.708514 0.571165" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00489898" fromto="0.115467 -0.672149 0.531875 0.149496 -0.744436 0.574302" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.003" fromto="0.0579058 -0.336106 0.641188 0.0421035 -0.33716 0.640293" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0605714 0.0210357 0.001" pos="-0.0685955 -0.570515 0.694899" quat="0.344216 -0.0442555 -0.266004 0.899332" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.117306 0.045806 0.001" pos="-0.284893 -0.452536 0.529633" quat="0.431531 -0.212102 0.329038 0.812728" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0899499 0.0368503 0.001" pos="-0.176997 -0.443252 0.616196" quat="0.434352 0.0069368 0.286291 0.854007" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0478723 0.0214718 0.001" pos="-0.193974 -0.480804 0.617432" quat="0.0655823 -0.151409 0.0138264 0.986196" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0772721 0.0295994 0.001" pos="-0.0576544 -0.643342 0.713981" quat="-0.00104703 -0.188951 0.236818 -0.953003" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0634739 0.0272092 0.001" pos="-0.222416 -0.611751 0.834988" quat="0.0548647 0.32673 0.580999 0.743423" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0834123 0.0304005 0.001" pos="-0.376638 -0.50587 0.773846" quat="0.363957 -0.233861 -0.0294158 0.901099" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0405728 0.0179332 0.001" pos="0.12615 -0.456579 0.822308" quat="0.739759 -0.430651 0.304643 -0.417718" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0629116 0.0280924 0.001" pos="-0.335907 -0.684803 0.67016" quat="0.412123 -0.325248 -0.0108412 -0.851029" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.063092 0.0201836 0.001" pos="0.0254844 -0.684254 0.677451" quat="0.799208 0.0828538 -0.202014 -0.559993" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0544137 0.0224447 0.001" pos="-0.189721 -0.602611 0.858672" quat="0.484754 0.248075 -0.119507 0.830175" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0850101 0.035106 0.001" pos="-0.190958 -0.407639 0.607152" quat="0.490267 -0.0280206 0.329294 0.806485" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0764198 0.0278758 0.001" pos="-0.418529 -0.628357 0.708933" quat="0.174004 0.333018 -0.218571 -0.900582" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0526363 0.0158988 0.001" pos="-0.17917 -0.466726 0.634753" quat="0.583967 0.15271 -0.131572 0.786353" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0727381 0.0252971 0.001" pos="-0.213224 -0.725722 0.845122" quat="0.468609 -0.179791 0.305072 -0.809328" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0673371 0.0296988 0.001" pos="-0.364105 -0.546652 0.828887" quat="0.555153 0.362073 -0.351393 0.661235" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.064834 0.0233474 0.001" pos="0.218214 -0.73459 0.462943" quat="0.842485 0.152879 0.495132 -0.147283" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.10034 0.0417217 0.001" pos="0.0743516 -0.468419 0.930496" quat="0.594363 0.271113 -0.110288 0.749044" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0584647 0.0188348 0.001" pos="-0.106357 -0.595546 0.785749" quat="0.808 -0.463755 -0.346808 0.108589" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0423426 0.0163298 0.001" pos="-0.180767 -0.558313 0.660477" quat="0.108377 0.163189 0.098486 -0.975666" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0913844 0.0363396 0.001" pos="-0.101461 -0.530315 0.766978" quat="0.80524 -0.149266 -0.550979 -0.160405" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0748074 0.0309876 0.001" pos="0.199042 -0.452776 0.877628" quat="0.889013 0.421945 -0.0403363 -0.173176" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.075234 0.0258653 0.001" pos="-0.376222 -0.626933 0.830329" quat="0.148333 -0.564573 0.178694 -0.792037" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.114508 0.05 0.001" pos="-0.20066 -0.388793 0.587865" quat="0.397594 -0.290717 -0.163084 0.854872" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0631985 0.0220258 0.001" pos="0.270239 -0.367284 0.846437" quat="0.56605 0.338764 0.102779 0.744488" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0729775 0.0287349 0.001" pos="0.357283 -0.412642 0.806634" quat="0.902893 0.338872 -0.242038 -0.106622" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0770211 0.024327 0.001" pos="0.240629 -0.751327 0.563571" quat="0.99685 0.0382885 0.0569633 -0.0397497" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0668089 0.0221736 0.001" pos="-0.222424 -0.510514 0.641771" quat="0.125463 -0.223162 0.269984 0.928206" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.123166 0.0482998 0.001" pos="-0.0423872 -0.590817 0.819527" quat="0.959197 -0.0878927 -0.223237 0.149602" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.112651 0.0421404 0.001" pos="0.0352407 -0.774365 0.550178" quat="0.416637 -0.00171293 -0.131948 -0.899444" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0602841 0.0225294 0.001" pos="0.137571 -0.629368 0.82947" quat="0.824044 0.179483 0.0102875 -0.537244" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.10625 0.0321957 0.001" pos="-0.28432 -0.584235 0.530944" quat="0.438273 0.168764 0.495316 -0.73082" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0655431 0.028319 0.001" pos="-0.134977 -0.403319 0.64019" quat="0.724188 -0.115893 -0.0494748 0.677992" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0871711 0.0370965 0.001" pos="-0.399841 -0.562369 0.761449" quat="0.0245253 -0.226404 -0.164258 0.95977" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0734902 0.0254105 0.001" pos="0.148733 -0.638468 0.94323" quat="0.924256 0.141544 -0.150535 -0.321022" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.10984 0.034767 0.001" pos="-0.224614 -0.403268 0.599221" quat="0.410074 0.0021308 0.482346 0.774065" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0686473 0.026858 0.001" pos="0.118261 -0.231491 0.661299" quat="0.933978 -0.0268124 0.239609 0.263729" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0697888 0.021601 0.001" pos="-0.398399 -0.720492 0.63676" quat="0.542621 -0.147808 0.176407 -0.807834" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.10364 0.0432171 0.001" pos="-0.202842 -0.626066 0.687421" quat="0.520355 0.0964974 -0.20844 -0.822479" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0997915 0.0399747 0.001" pos="-0.430095 -0.698223 0.544141" quat="0.398679 0.372742 0.232846 -0.804923" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0662067 0.0290894 0.001" pos="-0.0861751 -0.621759 0.795444" quat="0.886794 -0.414828 -0.203554 0.00895835" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.123261 0.0378673 0.001" pos="-0.182973 -0.575237 0.724928" quat="0.476038 -0.250361 -0.227032 -0.811889" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0498547 0.0217805 0.001" pos="0.103246 -0.357176 0.830753" quat="0.915501 -0.048086 -0.223983 0.330721" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0557539 0.0228321 0.001" pos="0.146341 -0.74909 0.59364" quat="0.537139 -0.390927 0.00981207 -0.74737" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0850259 0.03312 0.001" pos="-0.376844 -0.564095 0.737974" quat="0.156565 -0.191018 0.262398 0.932817" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0985878 0.0323098 0.001" pos="-0.00389049 -0.415756 0.920549" quat="0.415031 -0.2217 -0.213084 -0.856267" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.121174 0.05 0.001" pos="0.401722 -0.417605 0.737638" quat="0.874376 0.462954 0.0537175 -0.135108" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0855384 0.0305109 0.001" pos="-0.372215 -0.593168 0.661643" quat="-0.0242538 -0.397797 -0.098696 0.911827" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0410956 0.0184064 0.001" pos="-0.221582 -0.476768 0.658513" quat="0.616122 -0.00048818 -0.406584 0.674598" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0990655 0.0386617 0.001" pos="0.16894 -0.523599 0.958832" quat="0.754843 0.537914 -0.104127 0.360581" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0870667 0.0272215 0.001" pos="-0.419767 -0.586345 0.571764" quat="0.0264613 -0.458616 -0.177732 0.870277" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.105878 0.0472706 0.001" pos="-0.196176 -0.554937 0.712253" quat="0.404327 -0.232295 -0.166662 -0.868782" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.101879 0.0315217 0.001" pos="-0.396098 -0.664775 0.826722" quat="0.479653 -0.242142 -0.239767 -0.808587" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0862392 0.0337238 0.001" pos="-0.290121 -0.610531 0.903356" quat="0.788364 -0.0407921 -0.550659 -0.271281" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.121442 0.0466151 0.001" pos="-0.448268 -0.699588 0.604307" quat="0.370645 0.187418 0.00859628 -0.909628" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.101524 0.0389528 0.001" pos="-0.19084 -0.627395 0.701739" quat="0.574753 0.0127516 -0.171054 -0.800148" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0619919 0.0227668 0.001" pos="-0.433955 -0.58725 0.645593" quat="0.372245 0.187123 0.243822 0.875768" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0996796 0.0377355 0.001" pos="0.284585 -0.655207 0.539286" quat="0.882352 -0.376523 0.038173 0.279692" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0870654 0.0365464 0.001" pos="0.187228 -0.74357 0.440402" quat="0.577641 0.546575 0.268936 -0.543378" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0836303 0.0338199 0.001" pos="0.249757 -0.298749 0.830073" quat="0.47212 0.283318 -0.0447283 0.833566" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0543209 0.0180809 0.001" pos="0.0410712 -0.463219 0.804465" quat="0.571006 -0.202118 0.189715 -0.772728" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0614513 0.0210014 0.001" pos="0.071238 -0.496769 0.836384" quat="0.628581 -0.193557 0.238794 -0.714422" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0963716 0.0348873 0.001" pos="0.366065 -0.421114 0.753251" quat="0.97411 0.079871 0.197133 0.0766027" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0724568 0.0319326 0.001" pos="0.1265 -0.352056 0.949365" quat="0.710512 0.174513 -0.193264 0.653734" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0919093 0.0390627 0.001" pos="0.0532207 -0.518876 0.818019" quat="0.618537 -0.0187417 0.0237639 -0.785173" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0806756 0.0328286 0.001" pos="-0.402456 -0.644763 0.54755" quat="0.0689826 0.509324 0.0678356 -0.855119" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0684574 0.0226141 0.001" pos="0.0739238 -0.665746 0.923016" quat="0.557682 0.373863 -0.367316 -0.643659" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0780259 0.0301751 0.001" pos="-0.140296 -0.639471 0.668272" quat="0.410028 0.514634 -0.524687 -0.540122" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.109816 0.0348971 0.001" pos="0.201856 -0.433962 0.826843" quat="0.914712 0.396356 -0.054323 -0.0570378" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.112394 0.0358068 0.001" pos="0.0509316 -0.15234 0.667226" quat="0.661691 -0.322375 -0.0521401 0.674923" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0629802 0.0228366 0.001" pos="0.0146541 -0.702138 0.647967" quat="0.647778 0.0376555 0.140245 -0.747862" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0944251 0.0379274 0.001" pos="-0.0184715 -0.448592 0.861937" quat="0.188642 -0.133032 -0.245422 -0.941533" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0630935 0.0241214 0.001" pos="0.335537 -0.363639 0.864169" quat="0.825782 -0.00546087 -0.558723 -0.0766993" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.12322 0.0423738 0.001" pos="0.248215 -0.573561 0.934994" quat="0.990344 -0.0520094 -0.115232 0.0568783" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.119801 0.0379308 0.001" pos="-0.424914 -0.742293 0.556797" quat="0.439376 0.351541 -0.0134555 -0.826551" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0911469 0.0300456 0.001" pos="-0.440402 -0.562037 0.619277" quat="0.421954 0.0590325 0.276826 0.8613" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0629018 0.0229226 0.001" pos="-0.357794 -0.556326 0.751518" quat="0.216037 -0.192948 0.207401 0.93439" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0708556 0.0236966 0.001" pos="-0.0251318 -0.339787 0.851257" quat="0.0320101 -0.0357627 -0.442477 0.895495" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0483735 0.0208588 0.001" pos="-0.109417 -0.607135 0.689812" quat="0.718087 -0.34628 0.152466 -0.58412" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0801278 0.0245874 0.001" pos="-0.106116 -0.589906 0.690261" quat="0.154735 -0.0867796 -0.255584 0.95037" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0505483 0.0158126 0.001" pos="-0.355841 -0.555609 0.767526" quat="0.228667 -0.185392 0.23391 0.926621" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0978237 0.0431162 0.001" pos="0.370871 -0.353041 0.815065" quat="0.898213 -0.119448 0.0709922 0.41702" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0512984 0.0206232 0.001" pos="-0.224064 -0.651189 0.776518" quat="0.130945 -0.0654838 -0.199558 -0.968887" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0505988 0.0203428 0.001" pos="-0.291055 -0.51481 0.806348" quat="0.74957 -0.0297678 -0.149049 0.644238" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0400863 0.015 0.001" pos="0.0759979 -0.641347 0.651221" quat="0.977592 0.00167791 -0.00441248 -0.210456" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0878408 0.03308 0.001" pos="0.00135229 -0.481107 0.861359" quat="0.324348 -0.0700116 -0.146114 -0.931959" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0502029 0.0176242 0.001" pos="0.207536 -0.760211 0.549124" quat="0.934621 -0.267503 0.225173 -0.0649867" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.124571 0.0425215 0.001" pos="-0.262628 -0.45899 0.622828" quat="0.295108 -0.119291 0.353016 0.879807" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.109367 0.0467175 0.001" pos="-0.432229 -0.550383 0.662261" quat="0.414898 -0.00480229 -0.311434 0.854895" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.12238 0.0403453 0.001" pos="-0.0402259 -0.53137 0.9381" quat="0.119735 0.165671 0.299305 0.932005" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.10912 0.0380699 0.001" pos="-0.28216 -0.460407 0.857037" quat="0.688218 0.398622 0.0906583 0.599364" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0779256 0.0343794 0.001" pos="0.199041 -0.382512 0.810305" quat="0.516389 0.217643 -0.274739 0.78134" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0791342 0.0270183 0.001" pos="-0.194284 -0.608698 0.603129" quat="0.502466 0.0200574 -0.0469925 -0.863086" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0677694 0.02986 0.001" pos="0.205449 -0.780621 0.525204" quat="0.915172 -0.0216703 0.329554 -0.231052" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0698554 0.0222405 0.001" pos="-0.0371306 -0.54552 0.716158" quat="0.573669 0.0520562 -0.282713 0.766986" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0710927 0.0296948 0.001" pos="-0.315999 -0.507876 0.755281" quat="0.561329 -0.0570626 0.138416 0.813938" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0778461 0.0316123 0.001" pos="-0.0879495 -0.694842 0.775843" quat="0.777659 -0.535623 0.153785 -0.29104" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0899064 0.0275584 0.001" pos="-0.0597026 -0.584265 0.747472" quat="0.840633 0.316583 -0.436095 -0.0541502" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.078233 0.024798 0.001" pos="-0.240112 -0.605946 0.643155" quat="0.524491 -0.0716196 -0.0575841 -0.846442" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0408228 0.0153014 0.001" pos="-0.166708 -0.43952 0.633279" quat="0.378041 -0.154322 0.059546 0.910892" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0642738 -0.335786 0.3" quat="0.977068 0 0 -0.212926" material="board"/>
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
    <body name="avocado" pos="0.0457262 -0.375786 0.538148" quat="0.993238 -0.115385 -0.0127981 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0192315 0.0192315 0.0251185" pos="0 0 -0.00840165" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0130411 0.0130411 0.0224714" pos="0 0 0.0110487" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0315202 -0.000101178 0.00157494 0.0571258" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000101178 0.00157494 0.0571258 -0.000404713 0.00629976 0.0827314" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.000404713 0.00629976 0.0827314 -0.000910604 0.0141745 0.108337" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0631678 0.00832429 0.48961" xyaxes="-0.9944 0.105683 0 0.0160394 0.150919 0.988416" fovy="69.4"/>
  </worldbody>
</mujoco>
