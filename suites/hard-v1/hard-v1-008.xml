<mujoco model="hard-v1-008">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.305214" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.305214 0.0499882 -0.579927 0.443713" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0499882 -0.579927 0.443713 0.0476577 -0.641271 0.540278" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.0476577 -0.641271 0.540278 0.0838827 -0.689293 0.589627" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.0476577 -0.641271 0.540278 0.0767946 -0.696243 0.581979" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.0476577 -0.641271 0.540278 0.0703039 -0.69734 0.58059" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0499882 -0.579927 0.443713 0.133084 -0.590901 0.50907" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.133084 -0.590901 0.50907 0.189557 -0.614378 0.532973" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="0.133084 -0.590901 0.50907 0.194744 -0.619414 0.543208" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.305214 0.0831948 -0.500183 0.532023" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.0831948 -0.500183 0.532023 0.0878462 -0.43802 0.683749" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.0878462 -0.43802 0.683749 0.102754 -0.434429 0.803907" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.0878462 -0.43802 0.683749 0.128499 -0.42333 0.802791" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="0.0831948 -0.500183 0.532023 0.102252 -0.396942 0.690025" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.102252 -0.396942 0.690025 0.116274 -0.295613 0.737034" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.102252 -0.396942 0.690025 0.0878312 -0.348795 0.809313" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="0.0831948 -0.500183 0.532023 0.0886536 -0.446494 0.712304" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.0886536 -0.446494 0.712304 0.11121 -0.468461 0.833029" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.0886536 -0.446494 0.712304 0.136074 -0.383512 0.823297" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.012" fromto="0.01 -0.5 0.305214 -0.0230392 -0.421781 0.467927" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00848528" fromto="-0.0230392 -0.421781 0.467927 -0.118296 -0.347163 0.542398" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.118296 -0.347163 0.542398 -0.153582 -0.277057 0.56206" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.118296 -0.347163 0.542398 -0.200665 -0.32757 0.568574" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.118296 -0.347163 0.542398 -0.204361 -0.317091 0.58582" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00848528" fromto="-0.0230392 -0.421781 0.467927 0.0151718 -0.319606 0.546413" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="0.0151718 -0.319606 0.546413 0.057792 -0.266588 0.589369" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="0.0151718 -0.319606 0.546413 0.0429409 -0.265458 0.554862" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.012" fromto="0.01 -0.5 0.305214 -0.0782542 -0.509241 0.551804" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00848528" fromto="-0.0782542 -0.509241 0.551804 -0.0835793 -0.530142 0.715656" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.0835793 -0.530142 0.715656 -0.125856 -0.506627 0.82416" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.0835793 -0.530142 0.715656 -0.0545364 -0.535266 0.816008" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.0835793 -0.530142 0.715656 -0.102207 -0.585624 0.803069" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00848528" fromto="-0.0782542 -0.509241 0.551804 -0.107528 -0.532518 0.738318" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.006" fromto="-0.107528 -0.532518 0.738318 -0.0777684 -0.521976 0.871734" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.006" fromto="-0.107528 -0.532518 0.738318 -0.0949163 -0.505913 0.874325" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.012" fromto="0.01 -0.5 0.305214 -0.0169164 -0.597288 0.441918" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00848528" fromto="-0.0169164 -0.597288 0.441918 0.00268468 -0.613417 0.542208" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.006" fromto="0.00268468 -0.613417 0.542208 0.0172123 -0.592143 0.601874" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.006" fromto="0.00268468 -0.613417 0.542208 0.000990405 -0.659962 0.598901" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00848528" fromto="-0.0169164 -0.597288 0.441918 -0.0966378 -0.682164 0.445368" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.006" fromto="-0.0966378 -0.682164 0.445368 -0.164132 -0.7031 0.464449" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.006" fromto="-0.0966378 -0.682164 0.445368 -0.158087 -0.732862 0.413908" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.003" fromto="0.100484 -0.40652 0.675367 0.0361736 -0.389061 0.671716" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0625343 0.0271958 0.001" pos="-0.183944 -0.253547 0.605786" quat="0.670665 -0.205685 -0.463109 0.541694" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0889109 0.0356724 0.001" pos="0.259449 -0.635811 0.466875" quat="0.848123 -0.35625 0.388774 0.0512603" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0890861 0.0298706 0.001" pos="-0.269347 -0.327663 0.510179" quat="0.0933851 0.346425 0.160861 -0.919452" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0452325 0.0183723 0.001" pos="-0.0192013 -0.4923 0.793271" quat="0.926753 -0.028149 -0.0549412 0.370563" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.118933 0.0478247 0.001" pos="-0.127404 -0.627972 0.9007" quat="0.624731 0.0272555 -0.39946 -0.670373" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.12123 0.05 0.001" pos="-0.163177 -0.580511 0.884627" quat="0.00997061 -0.318057 0.496798 -0.807423" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0980059 0.0308234 0.001" pos="-0.18595 -0.443813 0.899361" quat="0.247243 0.189969 0.255197 0.915236" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0899506 0.0382015 0.001" pos="-0.0982103 -0.401138 0.879415" quat="0.692762 -0.0662415 -0.102959 0.710699" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0576521 0.0249178 0.001" pos="-0.193862 -0.251296 0.507359" quat="0.269878 -0.387233 0.147882 0.869107" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0614428 0.0238889 0.001" pos="0.220368 -0.657754 0.479732" quat="0.826883 0.195677 0.309679 -0.426701" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.116436 0.0498567 0.001" pos="0.0628719 -0.502983 0.776876" quat="0.992965 -0.0165575 0.0101096 0.116806" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0765273 0.0242447 0.001" pos="0.227292 -0.389839 0.81923" quat="0.829892 0.556406 -0.000795612 -0.0411178" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.115545 0.0417639 0.001" pos="0.00627304 -0.352143 0.802547" quat="0.38332 0.0639037 -0.271757 0.880415" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0512531 0.0155963 0.001" pos="0.09064 -0.428603 0.839377" quat="0.435084 -0.305939 -0.452068 -0.716057" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0632883 0.0260376 0.001" pos="-0.0518667 -0.458917 0.772348" quat="0.794254 0.0366823 -0.122376 0.594002" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.08006 0.0336811 0.001" pos="-0.157187 -0.430078 0.781532" quat="0.517342 -0.0229024 0.0630699 0.853144" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0518298 0.0215105 0.001" pos="0.086162 -0.297586 0.787137" quat="0.360414 0.404769 -0.369093 0.755006" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0857749 0.0358315 0.001" pos="0.256447 -0.549427 0.571218" quat="0.874026 0.260685 -0.0983847 0.398048" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0860056 0.0336378 0.001" pos="0.23237 -0.411009 0.831686" quat="0.966383 -0.214223 -0.0192689 -0.140855" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0797599 0.0319319 0.001" pos="-0.0331426 -0.622165 0.79135" quat="0.816227 0.0231384 -0.0848627 -0.570996" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.112516 0.0432198 0.001" pos="0.0308043 -0.585702 0.876667" quat="0.944205 0.200719 -0.100618 -0.240968" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0988054 0.0307258 0.001" pos="-0.239976 -0.626551 0.501048" quat="0.407002 0.0336491 -0.324548 0.853162" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.107582 0.0434478 0.001" pos="0.0735937 -0.509943 0.869946" quat="0.504673 -0.146125 -0.313777 -0.790884" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0876527 0.0348395 0.001" pos="-0.00399871 -0.748521 0.629551" quat="0.276996 -0.24771 -0.0311865 -0.927869" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0790461 0.026082 0.001" pos="0.0850066 -0.345019 0.61525" quat="0.902868 -0.127024 -0.325481 -0.250514" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0533676 0.0203706 0.001" pos="0.118242 -0.703888 0.537322" quat="0.885549 -0.353997 0.2814 -0.106313" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.053694 0.0218027 0.001" pos="-0.0451139 -0.473336 0.829498" quat="0.942482 0.0818795 0.00268427 0.324063" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0907298 0.0303477 0.001" pos="0.20072 -0.39645 0.815706" quat="0.979192 0.0668141 -0.0442622 0.18644" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0648248 0.025205 0.001" pos="-0.168952 -0.734116 0.335364" quat="0.00156702 0.653461 -0.0164325 -0.75678" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0878625 0.0286027 0.001" pos="-0.0368006 -0.430483 0.865974" quat="0.824489 -0.185498 -0.162483 0.50932" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.050577 0.0180912 0.001" pos="-0.180793 -0.274861 0.507506" quat="0.24535 -0.392438 0.110703 0.879512" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0427728 0.0185708 0.001" pos="-0.103079 -0.455744 0.839317" quat="0.832178 0.0678757 -0.113718 0.538461" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0933891 0.0403524 0.001" pos="0.0303908 -0.360202 0.826456" quat="0.344397 0.232629 0.150779 0.896962" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0544342 0.022892 0.001" pos="-0.133741 -0.440094 0.814985" quat="0.578384 0.288689 0.34215 0.681956" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0864681 0.0263575 0.001" pos="-0.178758 -0.224425 0.479043" quat="0.503834 -0.349412 0.307194 0.727801" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0494109 0.016018 0.001" pos="-0.149416 -0.762595 0.357432" quat="0.709906 0.251675 0.446207 -0.483314" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.113052 0.05 0.001" pos="0.226023 -0.371853 0.741689" quat="0.890826 0.38767 0.142809 0.189068" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.111824 0.0347586 0.001" pos="-0.227093 -0.5613 0.778172" quat="0.177312 0.0347018 -0.155176 -0.971224" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0997965 0.0327085 0.001" pos="0.132025 -0.541805 0.803011" quat="0.79663 -0.0905589 -0.082915 -0.591866" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0416818 0.015 0.001" pos="0.185866 -0.407112 0.836586" quat="0.803131 0.542405 -0.220465 -0.110324" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0416871 0.0172754 0.001" pos="-0.0751318 -0.484488 0.818826" quat="0.551 0.256153 0.00507756 0.794203" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.11303 0.0380912 0.001" pos="0.00715426 -0.793385 0.55201" quat="0.423806 0.271939 -0.323971 -0.800925" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.108871 0.0440605 0.001" pos="0.0447839 -0.308966 0.814543" quat="0.422657 0.107968 -0.0121111 0.899754" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0474969 0.0171062 0.001" pos="-0.049138 -0.477792 0.830878" quat="0.704511 -0.635976 -0.229906 0.215272" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0451491 0.0160037 0.001" pos="-0.170526 -0.695917 0.380325" quat="0.328842 -0.314661 0.368053 0.810795" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0403778 0.0179623 0.001" pos="0.233527 -0.584046 0.518368" quat="0.78576 -0.528757 -0.0459231 0.31763" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.121594 0.043323 0.001" pos="0.196236 -0.304742 0.800219" quat="0.864841 -0.000851608 0.0103921 0.501937" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.116079 0.0442811 0.001" pos="-0.268823 -0.329435 0.461735" quat="0.0255534 -0.433623 0.0412751 0.899786" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0460598 0.015685 0.001" pos="0.170456 -0.270984 0.723398" quat="0.928873 -0.284394 0.0491323 0.232167" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0700183 0.0288855 0.001" pos="0.219897 -0.375826 0.811345" quat="0.99482 0.0574375 0.0730395 0.0412181" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.111003 0.0475303 0.001" pos="-0.0242921 -0.434274 0.769253" quat="0.0495841 0.183143 -0.203875 0.960435" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0883044 0.0333015 0.001" pos="0.135324 -0.617263 0.622388" quat="0.866506 -0.303619 -0.375318 0.126963" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0781645 0.0345247 0.001" pos="-0.180232 -0.615412 0.769909" quat="0.234013 0.0701211 0.0375473 -0.968974" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0695594 0.0258462 0.001" pos="-0.186584 -0.703275 0.388673" quat="0.156689 0.429074 0.19953 -0.86691" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0626754 0.0270329 0.001" pos="-0.233708 -0.309714 0.504303" quat="0.1075 -0.454987 -0.0805572 0.880308" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.112509 0.0354169 0.001" pos="0.062481 -0.446344 0.887417" quat="0.576141 -0.262024 -0.190281 -0.750465" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.111825 0.0342957 0.001" pos="-0.132919 -0.843124 0.374516" quat="0.680161 0.316892 -0.0514777 -0.659022" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0589864 0.0263556 0.001" pos="-0.0252153 -0.490061 0.866949" quat="0.988817 -0.0532464 -0.0605431 0.125462" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0928043 0.0369756 0.001" pos="-0.252317 -0.287432 0.543467" quat="0.0396039 -0.0583853 0.221843 0.972527" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.100643 0.0441307 0.001" pos="-0.256961 -0.336766 0.473861" quat="0.0807006 0.420327 0.118953 -0.895914" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0933229 0.0291097 0.001" pos="-0.208002 -0.682937 0.37499" quat="-0.0404412 -0.421679 -0.218192 0.879172" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0641058 0.0254265 0.001" pos="-0.193916 -0.775508 0.449208" quat="0.367731 0.219116 -0.766413 -0.47893" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0924203 0.0385534 0.001" pos="0.0354334 -0.298607 0.664001" quat="0.320689 -0.262014 -0.170011 0.894205" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.124238 0.0419287 0.001" pos="-0.0711071 -0.368944 0.87794" quat="0.635743 0.426104 0.34133 0.545674" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0749268 0.0268326 0.001" pos="0.0648326 -0.373159 0.871277" quat="0.0318689 0.355126 0.166508 0.919318" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.123472 0.0467923 0.001" pos="-0.28999 -0.419237 0.614393" quat="0.414575 0.0554232 -0.378557 -0.825682" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0546417 0.0220133 0.001" pos="0.123766 -0.637035 0.590122" quat="0.945709 0.159848 -0.156292 0.235917" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.048676 0.0204674 0.001" pos="0.144214 -0.482075 0.816659" quat="0.518577 -0.607529 0.310917 -0.515089" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0444717 0.015 0.001" pos="0.0752929 -0.301296 0.777111" quat="0.547318 0.26809 0.460712 0.645225" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.118676 0.0472502 0.001" pos="-0.219641 -0.510237 0.922224" quat="-0.00984955 -0.182713 0.140958 -0.972959" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.120268 0.0483783 0.001" pos="0.0121881 -0.491933 0.818049" quat="0.925679 0.177409 -0.278096 0.185224" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0641267 0.0261512 0.001" pos="-0.0718327 -0.46186 0.860745" quat="0.769201 0.499701 -0.0433432 0.395917" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0756052 0.028544 0.001" pos="-0.0903557 -0.418412 0.863337" quat="0.72406 -0.0913185 -0.112035 0.674423" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0799098 0.0358899 0.001" pos="-0.107388 -0.414712 0.838937" quat="0.766841 -0.0961537 -0.177895 0.609149" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0944273 0.0322147 0.001" pos="-0.0846348 -0.397044 0.878335" quat="0.683315 0.282948 0.234436 0.630921" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0623057 0.0234052 0.001" pos="-0.215576 -0.394426 0.559308" quat="0.414914 -0.0126892 -0.00485384 -0.909759" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0890499 0.0303856 0.001" pos="-0.208631 -0.325224 0.477881" quat="0.16328 -0.360278 0.201325 0.896107" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0574421 0.0196786 0.001" pos="0.0918976 -0.297802 0.747684" quat="0.594534 -0.363159 -0.281785 0.659729" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.103241 0.0404478 0.001" pos="-0.0669014 -0.573656 0.901699" quat="0.830178 -0.245161 -0.270542 -0.421317" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.090297 0.0313753 0.001" pos="-0.173136 -0.429935 0.774019" quat="0.453591 -0.0590328 0.0343298 0.88859" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0856628 0.0302605 0.001" pos="-0.0931498 -0.593379 0.849548" quat="0.760022 0.145381 -0.463556 -0.431679" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0501111 0.019489 0.001" pos="0.0161861 -0.227046 0.514962" quat="0.397923 -0.415836 -0.105526 0.810926" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0456627 0.0204618 0.001" pos="0.0658426 -0.311733 0.752008" quat="0.175092 0.314281 0.0972401 0.927963" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0893755 0.0341007 0.001" pos="-0.26372 -0.358396 0.494735" quat="0.244534 0.322742 0.23667 -0.883192" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0834098 0.0333269 0.001" pos="-0.210203 -0.639068 0.508895" quat="0.382617 0.201738 -0.182963 0.882854" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0916902 0.0380174 0.001" pos="0.0963723 -0.193555 0.521837" quat="0.774128 -0.285537 0.216318 0.521921" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.119734 0.0385722 0.001" pos="-0.0339787 -0.762797 0.62024" quat="0.310984 -0.183315 -0.0226737 -0.932293" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.117628 0.03913 0.001" pos="-0.0852955 -0.383557 0.852421" quat="0.770866 -0.24223 -0.297923 0.508263" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.110219 0.0423762 0.001" pos="0.140263 -0.317102 0.714722" quat="0.740526 -0.351449 -0.261062 0.509855" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0464969 0.0192628 0.001" pos="-0.0879612 -0.454087 0.832031" quat="0.598782 -0.480947 -0.416344 0.486628" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0733618 0.0235184 0.001" pos="0.0822841 -0.489531 0.828074" quat="0.431066 -0.311076 -0.0203736 -0.846758" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.109437 0.0395695 0.001" pos="0.0271014 -0.294436 0.69024" quat="0.133106 0.672301 -0.135957 0.715408" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.109419 0.044876 0.001" pos="0.181504 -0.731134 0.52706" quat="0.726695 -0.100175 0.0846022 -0.674331" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.107599 0.032634 0.001" pos="0.186962 -0.295728 0.826856" quat="0.853913 -0.261116 -0.446109 -0.0603126" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0534508 0.0232697 0.001" pos="-0.0717529 -0.599095 0.817201" quat="0.640293 0.0349886 -0.252641 -0.724551" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0559668 0.0243421 0.001" pos="0.0385552 -0.280217 0.647068" quat="0.162069 0.65472 -0.153556 0.722146" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.103409 0.0389651 0.001" pos="-0.148016 -0.609078 0.877456" quat="0.540598 0.0625205 -0.508168 -0.667541" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0768098 0.0288729 0.001" pos="0.215475 -0.404021 0.789505" quat="0.997215 -0.0643516 0.0306731 -0.0219088" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.103044 0.0452211 0.001" pos="0.0898204 -0.31629 0.788461" quat="0.619662 0.112086 -0.0470947 0.775395" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0672225 0.0231026 0.001" pos="0.181883 -0.360996 0.797774" quat="0.792998 0.442477 0.23273 0.348144" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0960427 0.0290836 0.001" pos="0.0948466 -0.697646 0.566339" quat="0.922463 -0.260665 0.0991029 -0.267011" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0607473 0.018747 0.001" pos="0.0794744 -0.281292 0.675236" quat="0.40481 -0.358908 -0.0322067 0.840403" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0455842 0.015 0.001" pos="-0.0518337 -0.689482 0.595963" quat="0.25307 -0.000213456 0.0966163 -0.962612" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0407378 0.017017 0.001" pos="0.0691556 -0.269151 0.739923" quat="0.275431 0.0783449 0.119377 0.950657" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0455185 0.0166759 0.001" pos="0.0609186 -0.451175 0.861019" quat="0.100935 0.277002 0.164051 0.941366" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.10845 0.0481898 0.001" pos="-0.267439 -0.404173 0.638666" quat="0.370476 -0.303802 -0.0475598 -0.876464" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.114581 0.0440625 0.001" pos="-0.0867955 -0.642671 0.918022" quat="0.610615 0.303839 -0.538643 -0.494668" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0520449 0.0162337 0.001" pos="0.0803803 -0.526688 0.845448" quat="0.505329 -0.121355 0.0218342 -0.854072" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0836891 0.0309558 0.001" pos="-0.16095 -0.659341 0.773836" quat="0.448953 0.0286576 0.275664 -0.849488" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0416019 0.0159851 0.001" pos="0.115929 -0.333481 0.812907" quat="0.575671 -0.123682 -0.112772 0.800367" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0584571 0.0241686 0.001" pos="-0.0652127 -0.592947 0.819926" quat="0.784101 -0.276582 0.0400175 -0.554154" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0722712 0.0235159 0.001" pos="-0.208365 -0.309342 0.497612" quat="0.204419 -0.374359 0.0969904 0.899256" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0789515 0.0283491 0.001" pos="0.0702785 -0.486322 0.829675" quat="0.477718 -0.0993693 -0.436005 -0.756182" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0442587 0.0193951 0.001" pos="-0.143907 -0.614188 0.776166" quat="0.298816 0.190234 -0.180509 -0.917571" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.117537 0.049288 0.001" pos="0.220662 -0.292685 0.776806" quat="0.766136 0.481814 0.365599 0.217322" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0435746 0.0177035 0.001" pos="0.113846 -0.475069 0.819978" quat="0.453177 -0.447158 0.211574 -0.741564" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.120234 0.0385516 0.001" pos="-0.207902 -0.558306 0.92014" quat="0.228459 -0.183937 -0.160643 -0.942426" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0759856 0.0251537 0.001" pos="0.111219 -0.433387 0.89128" quat="0.406684 -0.465316 -0.139928 -0.773634" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0619964 -0.347864 0.3" quat="0.964455 0 0 -0.264247" material="board"/>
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
    <body name="avocado" pos="0.0480036 -0.387864 0.55178" quat="0.997805 0.0613591 0.0249079 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0224796 0.0224796 0.0399988" pos="0 0 -0.000109409" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0224008 0.0224008 0.0399643" pos="0 0 0.000143881" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0381082 -0.00197562 0.00149577 0.0648861" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00197562 0.00149577 0.0648861 -0.00790248 0.00598306 0.091664" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00790248 0.00598306 0.091664 -0.0177806 0.0134619 0.118442" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0124882 -0.0788943 0.524035" xyaxes="-0.993458 -0.114196 0 -0.0101474 0.0882782 0.996044" fovy="69.4"/>
  </worldbody>
</mujoco>
