<mujoco model="hard-v2-109">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.289987" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.289987 0.058998 -0.657401 0.559349" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.058998 -0.657401 0.559349 0.00721486 -0.684936 0.79209" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.00721486 -0.684936 0.79209 -0.0865355 -0.665025 0.9459" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.00721486 -0.684936 0.79209 0.0472759 -0.749617 0.948378" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.00721486 -0.684936 0.79209 -0.0582902 -0.672787 0.94054" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.058998 -0.657401 0.559349 0.121449 -0.633351 0.736847" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.121449 -0.633351 0.736847 0.100549 -0.613747 0.871562" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.121449 -0.633351 0.736847 0.140344 -0.655986 0.874095" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.121449 -0.633351 0.736847 0.128103 -0.593231 0.85241" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.289987 0.131366 -0.476834 0.55252" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00848528" fromto="0.131366 -0.476834 0.55252 0.248543 -0.529892 0.733868" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.248543 -0.529892 0.733868 0.315947 -0.470485 0.84308" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.248543 -0.529892 0.733868 0.360894 -0.49448 0.807205" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.248543 -0.529892 0.733868 0.283709 -0.527174 0.892802" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="0.131366 -0.476834 0.55252 0.21477 -0.369776 0.681139" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="0.21477 -0.369776 0.681139 0.224661 -0.326069 0.708436" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.006" fromto="0.21477 -0.369776 0.681139 0.267569 -0.351907 0.748362" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.289987 0.00336471 -0.417483 0.557316" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="0.00336471 -0.417483 0.557316 0.00864708 -0.405771 0.772307" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.00864708 -0.405771 0.772307 0.0249676 -0.358736 0.831784" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.00864708 -0.405771 0.772307 -0.0240258 -0.375194 0.855465" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.00864708 -0.405771 0.772307 -0.056742 -0.405423 0.890492" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="0.00336471 -0.417483 0.557316 -0.0432839 -0.381983 0.722944" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.0432839 -0.381983 0.722944 -0.073638 -0.380757 0.847756" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="-0.0432839 -0.381983 0.722944 -0.0359067 -0.384997 0.840944" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.0432839 -0.381983 0.722944 -0.0641642 -0.396142 0.860018" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="0.00336471 -0.417483 0.557316 -0.0540482 -0.374112 0.713061" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.0540482 -0.374112 0.713061 -0.0577587 -0.331196 0.776521" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.0540482 -0.374112 0.713061 -0.05748 -0.328984 0.771722" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.012" fromto="0.01 -0.5 0.289987 -0.0841983 -0.535241 0.524009" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00848528" fromto="-0.0841983 -0.535241 0.524009 -0.116337 -0.571498 0.689678" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.006" fromto="-0.116337 -0.571498 0.689678 -0.164142 -0.621134 0.771526" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.006" fromto="-0.116337 -0.571498 0.689678 -0.0856636 -0.573242 0.809847" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00848528" fromto="-0.0841983 -0.535241 0.524009 -0.138532 -0.441932 0.669625" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.006" fromto="-0.138532 -0.441932 0.669625 -0.130259 -0.384037 0.764607" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.006" fromto="-0.138532 -0.441932 0.669625 -0.178553 -0.340319 0.735008" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.012" fromto="0.01 -0.5 0.289987 -0.0578779 -0.646893 0.516043" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00848528" fromto="-0.0578779 -0.646893 0.516043 -0.03371 -0.714504 0.712142" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="-0.03371 -0.714504 0.712142 -0.0842385 -0.734641 0.838176" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="-0.03371 -0.714504 0.712142 -0.084611 -0.759549 0.833932" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="-0.03371 -0.714504 0.712142 0.0199809 -0.773095 0.839054" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00848528" fromto="-0.0578779 -0.646893 0.516043 -0.076495 -0.692236 0.725695" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.006" fromto="-0.076495 -0.692236 0.725695 -0.133079 -0.787264 0.852189" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.006" fromto="-0.076495 -0.692236 0.725695 -0.06857 -0.672595 0.853631" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.003" fromto="0.0062079 -0.411179 0.673033 0.0151181 -0.386894 0.671491" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0803128 0.0302791 0.001" pos="0.325722 -0.569075 0.833814" quat="0.782555 -0.36336 -0.108522 -0.493761" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.119281 0.0499918 0.001" pos="-0.0862122 -0.484083 0.884736" quat="0.367852 -0.311731 0.181273 -0.857117" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0707243 0.0317233 0.001" pos="0.32063 -0.292427 0.718177" quat="0.899319 0.0864096 0.221476 0.367024" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.102439 0.0413983 0.001" pos="-0.159601 -0.707792 0.901783" quat="0.127029 0.0928071 -0.192232 -0.968657" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0424463 0.015 0.001" pos="0.0599909 -0.573092 0.87307" quat="0.372838 0.0893342 0.181768 0.905523" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0757397 0.022823 0.001" pos="0.172224 -0.519763 0.830837" quat="0.804223 0.317721 0.225724 0.448696" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.10623 0.0475696 0.001" pos="0.448481 -0.527017 0.735682" quat="0.94636 -0.103329 0.291026 -0.0950268" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0691269 0.0290192 0.001" pos="0.0320371 -0.651702 0.824982" quat="0.174809 -0.0848713 0.0301016 -0.980476" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.118559 0.0439719 0.001" pos="0.133038 -0.724099 0.801261" quat="0.975767 0.186002 0.0130747 0.114506" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.101924 0.0395105 0.001" pos="0.0459195 -0.638701 0.970603" quat="0.66759 0.325402 -0.160716 0.650082" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0661819 0.022805 0.001" pos="0.0779914 -0.805296 0.796815" quat="0.739396 -0.600497 0.283044 -0.112173" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0916006 0.0376108 0.001" pos="-0.0466024 -0.367279 0.910324" quat="0.208587 -0.347561 -0.3829 -0.830108" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0696725 0.0230869 0.001" pos="-0.00775667 -0.555947 0.789646" quat="0.988871 0.109243 0.0138121 0.100043" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0834488 0.0282649 0.001" pos="0.0110456 -0.620295 0.977185" quat="0.767826 0.470513 -0.105508 0.421816" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.11647 0.05 0.001" pos="0.000979023 -0.55741 0.912038" quat="0.617404 0.474165 0.195433 0.596478" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0993954 0.0328044 0.001" pos="-0.152694 -0.737186 0.935342" quat="0.293363 -0.0362994 0.193211 -0.93557" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0425568 0.0165542 0.001" pos="-0.22559 -0.324654 0.708903" quat="0.204171 -0.188027 0.117874 0.953449" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0665714 0.0259635 0.001" pos="0.0102215 -0.415661 0.880305" quat="0.972855 0.00738763 -0.192577 -0.128109" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0739276 0.0276981 0.001" pos="-0.0208297 -0.512708 0.816194" quat="0.928837 0.0423581 -0.0216626 0.367421" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0509332 0.0218661 0.001" pos="-0.143175 -0.743165 0.815095" quat="0.0821275 -0.0253641 0.0188352 0.996121" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0871579 0.0302746 0.001" pos="-0.10596 -0.747741 0.881231" quat="0.368288 0.0152525 -0.0552099 -0.927946" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.121792 0.05 0.001" pos="0.309039 -0.342362 0.808475" quat="0.900521 0.0711863 -0.428917 0.00500805" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.115185 0.0382091 0.001" pos="-0.0598206 -0.282243 0.852439" quat="0.571873 0.187931 0.117467 0.789838" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.123903 0.0405982 0.001" pos="-0.187836 -0.432018 0.812573" quat="0.1532 0.0241849 -0.349653 -0.923952" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0708447 0.0297919 0.001" pos="0.0473629 -0.573759 0.864287" quat="0.143606 0.109729 -0.0875046 0.979633" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0908038 0.0303409 0.001" pos="-0.0436111 -0.405741 0.840524" quat="0.697974 -0.270908 -0.375698 -0.546162" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0995154 0.0357762 0.001" pos="-0.124784 -0.632511 0.812641" quat="0.480806 0.0689543 -0.0950406 0.868929" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0797782 0.0245329 0.001" pos="-0.0644242 -0.448867 0.89932" quat="0.527122 -0.0949813 -0.296421 -0.790731" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0952548 0.0305107 0.001" pos="-0.0884829 -0.29479 0.821463" quat="0.36946 -0.240802 -0.237679 0.865461" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0764731 0.0243634 0.001" pos="-0.102785 -0.675307 0.821594" quat="0.0543232 -0.0774711 0.258564 0.961349" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0716217 0.0225607 0.001" pos="0.345551 -0.338725 0.713031" quat="0.9628 -0.152145 0.194476 0.10976" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.124457 0.0415098 0.001" pos="0.25305 -0.6385 0.877309" quat="0.975844 -0.000385436 -0.167834 -0.139861" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0931998 0.0322732 0.001" pos="0.00791165 -0.674236 0.985307" quat="0.850177 0.290398 -0.420719 0.125949" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0813852 0.0327547 0.001" pos="-0.113643 -0.753443 0.956688" quat="0.539983 0.167048 -0.440597 -0.697415" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0640159 0.0258972 0.001" pos="-0.0611387 -0.594183 0.859937" quat="0.690967 -0.263797 -0.289676 0.607506" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0940595 0.0406378 0.001" pos="-0.219997 -0.672224 0.697996" quat="0.396778 0.111661 0.286842 -0.864766" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0753379 0.0264675 0.001" pos="0.00332301 -0.588766 0.80869" quat="0.994364 0.0613317 0.00111125 -0.0864747" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.100414 0.044884 0.001" pos="-0.148984 -0.467697 0.831872" quat="0.591597 -0.278833 -0.347751 -0.671815" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0945794 0.0384304 0.001" pos="0.105906 -0.511632 0.834464" quat="0.686815 0.137798 0.0722744 0.709981" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0732068 0.0258378 0.001" pos="-0.0223256 -0.699261 0.884886" quat="0.908256 0.0229271 -0.356028 0.218609" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0428616 0.0178166 0.001" pos="0.0906386 -0.715599 0.956037" quat="0.934432 -0.160745 -0.212842 0.236001" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.118519 0.0396897 0.001" pos="0.0018562 -0.608401 1.01843" quat="0.829239 0.314202 -0.275141 0.371398" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0613588 0.0259142 0.001" pos="0.274179 -0.600397 0.894561" quat="0.681118 -0.0580584 -0.153127 -0.713624" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0707813 0.0310447 0.001" pos="0.0836971 -0.717377 0.893609" quat="0.405667 -0.0724889 -0.118974 -0.903341" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.119276 0.0367378 0.001" pos="-0.0111793 -0.469566 0.781929" quat="0.829734 0.357916 0.117786 0.411781" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0783161 0.0254385 0.001" pos="0.000645083 -0.537783 0.811011" quat="0.962422 -0.190256 -0.0437922 0.188756" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0649625 0.0210063 0.001" pos="-0.014823 -0.330539 0.844665" quat="0.707068 -0.0935487 -0.32471 0.621182" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.104247 0.0387329 0.001" pos="-0.223511 -0.73308 0.907919" quat="0.306949 0.1631 -0.286968 0.892653" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0608911 0.027005 0.001" pos="-0.222668 -0.298621 0.68946" quat="0.243909 -0.387122 -0.15837 0.874965" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.096713 0.0325235 0.001" pos="0.0314662 -0.641372 0.963052" quat="0.414712 0.570351 0.153502 0.692207" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0590048 0.0242345 0.001" pos="-0.113904 -0.63129 0.920638" quat="0.272119 -0.146724 -0.240778 0.920027" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0594238 0.0188703 0.001" pos="-0.105527 -0.667423 0.85902" quat="0.588535 -0.0434752 -0.32931 0.737083" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0765729 0.0332204 0.001" pos="0.115156 -0.738453 0.846686" quat="0.53376 -0.325829 0.324522 -0.709663" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0619875 0.0265534 0.001" pos="-0.000649816 -0.412956 0.870398" quat="0.522958 -0.336619 -0.427951 -0.65579" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.122052 0.0445802 0.001" pos="0.04059 -0.618897 0.964558" quat="0.889617 0.00439116 -0.393217 0.232258" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0625613 0.0232376 0.001" pos="0.167273 -0.5783 0.86544" quat="0.940315 -0.125474 -0.197969 0.246721" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0546095 0.0191936 0.001" pos="0.0677987 -0.748261 0.819561" quat="0.815327 -0.441839 0.262352 -0.266818" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0763469 0.0237067 0.001" pos="-0.121798 -0.728468 0.914118" quat="0.307302 0.0420086 -0.0732474 -0.947858" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0627189 0.0200083 0.001" pos="0.0752669 -0.752563 0.77769" quat="0.733081 -0.676752 0.0613693 0.0288512" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0511198 0.0225998 0.001" pos="0.343425 -0.532784 0.866156" quat="0.988033 -0.14893 -0.00418155 -0.0399044" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.110717 0.0380636 0.001" pos="-0.232629 -0.260847 0.653985" quat="0.452332 -0.283415 0.197173 0.82231" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0587605 0.0232468 0.001" pos="-0.0596634 -0.460312 0.801409" quat="0.399886 -0.0786454 0.262432 -0.874663" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0765747 0.0275759 0.001" pos="-0.0654372 -0.292952 0.868214" quat="0.642411 0.355314 0.154473 0.66121" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0444958 0.0195011 0.001" pos="-0.0335623 -0.44202 0.816829" quat="0.72445 -0.119015 -0.0347576 -0.678085" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0923274 0.0410997 0.001" pos="-0.0807568 -0.485413 0.797169" quat="0.37135 0.171191 -0.301541 -0.861316" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0482788 0.0166424 0.001" pos="-0.0908681 -0.628867 0.869175" quat="0.398347 0.0168684 0.295094 0.868306" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0602165 0.0245375 0.001" pos="-0.0962367 -0.310449 0.857049" quat="0.582684 0.069067 -0.0489136 0.80828" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.121695 0.05 0.001" pos="-0.0420329 -0.782055 0.947246" quat="0.90193 0.0377233 -0.430197 0.00537327" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0874258 0.0338337 0.001" pos="0.0200719 -0.738751 0.83893" quat="0.93441 0.116041 -0.335232 -0.0321368" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.04357 0.0164348 0.001" pos="-0.0328624 -0.628011 0.850333" quat="0.792365 -0.42567 -0.244725 0.362039" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.119027 0.05 0.001" pos="0.0577157 -0.424676 0.902015" quat="0.958305 -0.177323 -0.169982 -0.145994" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0976088 0.0306872 0.001" pos="-0.164017 -0.676323 0.783458" quat="0.220315 -0.057287 -0.208223 0.951222" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.060308 0.0213882 0.001" pos="-0.0801747 -0.323346 0.8354" quat="0.484859 0.332589 0.220999 0.778111" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0449808 0.0201194 0.001" pos="-0.140208 -0.301738 0.71817" quat="0.839921 0.290835 0.243873 0.387909" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.110098 0.0364963 0.001" pos="0.0400308 -0.690968 0.960279" quat="0.829872 0.333189 -0.435601 0.102709" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0969303 0.036689 0.001" pos="0.316573 -0.277421 0.687709" quat="0.797941 0.410229 0.344325 0.276484" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.068809 0.020773 0.001" pos="-0.204354 -0.821782 0.824761" quat="0.252385 0.105251 0.262434 -0.925393" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.108833 0.0368732 0.001" pos="-0.174113 -0.306227 0.768044" quat="0.133574 0.0887647 0.306928 0.938123" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0576143 0.0253599 0.001" pos="0.349374 -0.464768 0.733876" quat="0.87952 -0.00962126 0.308161 0.362477" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.115227 0.05 0.001" pos="-0.0601993 -0.260316 0.827418" quat="0.404361 0.0974619 0.25206 0.873762" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0822668 0.0306927 0.001" pos="0.159414 -0.669033 0.902872" quat="0.747564 0.321101 -0.498645 -0.298991" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0413737 0.015 0.001" pos="-0.0928095 -0.330951 0.8321" quat="0.526833 0.0470351 -0.0525722 0.847036" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0570232 0.017499 0.001" pos="0.00634675 -0.662089 0.961445" quat="0.924158 -0.12343 -0.358259 0.0484546" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0510271 0.0174221 0.001" pos="0.231334 -0.341978 0.80032" quat="-0.0293647 0.499655 0.216607 0.838191" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.109325 0.0397203 0.001" pos="-0.00215727 -0.470322 0.88969" quat="0.880988 -0.0416329 -0.216459 -0.418654" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.124064 0.05 0.001" pos="-0.135027 -0.511824 0.862796" quat="0.423136 0.000519444 0.0655743 -0.90369" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.076922 0.0264953 0.001" pos="0.352729 -0.367908 0.717682" quat="0.953805 0.231256 0.144353 -0.126252" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.101465 0.0405604 0.001" pos="-0.0149124 -0.48058 0.82742" quat="0.625032 -0.543477 0.169358 -0.534121" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0927729 0.0334208 0.001" pos="-0.0855674 -0.680658 0.798404" quat="0.903091 -0.000945896 -0.230531 -0.362328" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0835577 0.0335706 0.001" pos="0.00763861 -0.591551 0.861415" quat="0.12509 0.0276953 0.00070494 0.991759" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0958971 0.0311035 0.001" pos="-0.156811 -0.807367 0.724059" quat="0.468975 0.107409 0.270931 -0.83374" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.122861 0.0394836 0.001" pos="-0.144726 -0.777432 0.886201" quat="0.419543 -0.230571 -0.00630819 -0.877941" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.110489 0.0340631 0.001" pos="0.142422 -0.745639 0.840448" quat="0.919114 0.378264 0.0367205 0.103912" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0735074 0.032711 0.001" pos="0.365783 -0.407476 0.806593" quat="0.795029 -0.390328 0.0257774 0.463582" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0903172 0.0323545 0.001" pos="-0.0505609 -0.486519 0.864824" quat="0.649348 -0.0936764 -0.0661342 -0.751797" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.113905 0.0394866 0.001" pos="0.1554 -0.695177 0.902418" quat="0.885287 0.446454 -0.0138953 0.12943" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0881563 0.031584 0.001" pos="0.0185116 -0.701849 0.997267" quat="0.872829 -0.290293 -0.298133 -0.254984" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0442071 0.016441 0.001" pos="-0.0830077 -0.695946 0.861817" quat="0.161456 0.0138724 0.317715 -0.934236" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0587739 0.025163 0.001" pos="0.00460915 -0.835467 0.80739" quat="0.671498 0.106598 -0.0306479 -0.732658" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0494835 0.0168234 0.001" pos="-0.0405939 -0.459143 0.922297" quat="0.752638 -0.242378 -0.135396 -0.59704" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0726521 0.0264146 0.001" pos="-0.0671313 -0.306957 0.861567" quat="0.552539 -0.135538 -0.435735 0.69747" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0912475 0.0279304 0.001" pos="-0.112796 -0.472581 0.791311" quat="0.642524 0.147786 -0.0723609 0.748389" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.103135 0.0431424 0.001" pos="-0.201572 -0.264222 0.651654" quat="0.593884 -0.187095 0.329544 0.709717" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.108707 0.0474238 0.001" pos="-0.169702 -0.456065 0.847283" quat="0.316516 -0.0630978 0.0954974 -0.941656" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0562883 0.0236831 0.001" pos="0.33598 -0.494257 0.848156" quat="0.898486 0.36444 0.0736092 0.233425" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0484787 0.0159954 0.001" pos="0.0201257 -0.806978 0.949836" quat="0.505723 -0.174332 0.254959 -0.805511" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.120601 0.0431305 0.001" pos="0.00697301 -0.286982 0.90315" quat="0.872466 -0.188971 -0.3071 0.329821" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.116864 0.05 0.001" pos="-0.0197332 -0.860871 0.775804" quat="0.768663 0.219202 -0.207497 -0.563962" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0732706 0.025162 0.001" pos="-0.122288 -0.400006 0.805428" quat="0.0911097 -0.156275 0.0284436 -0.983091" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.124639 0.038837 0.001" pos="-0.259621 -0.686538 0.70012" quat="0.267792 0.239086 -0.0635679 -0.931174" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0856651 0.0287771 0.001" pos="-0.00315108 -0.539532 0.761145" quat="0.954099 0.249129 0.0389622 0.161593" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0518121 0.0228992 0.001" pos="-0.0386342 -0.799483 0.861414" quat="0.776791 -0.490582 -0.0155712 -0.394566" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0413663 0.0155778 0.001" pos="-0.174939 -0.407881 0.781185" quat="0.153002 -0.305647 -0.0782352 -0.936509" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.106052 0.0470833 0.001" pos="0.142578 -0.720327 0.893706" quat="0.793789 0.152901 -0.367213 -0.460082" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0569079 0.0229986 0.001" pos="-0.0296574 -0.360856 0.828755" quat="0.826707 0.0959872 -0.518934 -0.195063" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0838632 0.0295234 0.001" pos="-0.162854 -0.656967 0.859466" quat="0.0846017 0.151391 0.0871036 0.980987" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0746393 0.0298721 0.001" pos="0.204076 -0.555401 0.910624" quat="-0.0481234 -0.287811 0.655614 -0.696433" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0537617 0.0197164 0.001" pos="0.304484 -0.578046 0.777123" quat="0.878662 0.276755 -0.169277 -0.350293" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.058803 0.0216186 0.001" pos="0.0570658 -0.594623 0.855625" quat="0.0278112 0.160323 0.0613586 0.984763" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0528817 0.0228324 0.001" pos="0.129866 -0.667371 0.899364" quat="0.714795 -0.449045 0.0197464 -0.535758" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0611231 0.0212197 0.001" pos="-0.134122 -0.686914 0.760374" quat="0.713582 0.382763 -0.274915 -0.518376" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0922112 0.0300631 0.001" pos="-0.0346617 -0.242303 0.727644" quat="0.768178 0.115502 0.285852 0.561115" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0890812 0.0398566 0.001" pos="-0.0572871 -0.297088 0.848112" quat="0.297637 0.127536 0.137573 0.936067" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.119274 0.035803 0.001" pos="0.163598 -0.498273 0.898398" quat="0.821608 -0.244411 -0.254768 0.447568" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0944325 0.0417564 0.001" pos="-0.165392 -0.692336 0.829962" quat="0.252729 0.152403 0.217968 0.930264" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0465086 0.015 0.001" pos="0.150717 -0.711023 0.848509" quat="0.783927 0.0418448 -0.0637968 -0.616147" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0698354 0.0230303 0.001" pos="0.343351 -0.425164 0.769048" quat="0.689054 -0.380932 -0.206337 0.580965" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.113792 0.0354774 0.001" pos="-0.00974486 -0.279392 0.89061" quat="0.830735 0.22814 -0.0922419 0.499322" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0418808 0.0178728 0.001" pos="0.179977 -0.584338 0.830114" quat="0.984429 0.0314218 -0.0443126 0.167177" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0802349 0.0241093 0.001" pos="-0.0526625 -0.813918 0.881571" quat="0.930436 0.122055 -0.290306 -0.187389" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0635934 0.0266226 0.001" pos="-0.125673 -0.720292 0.869443" quat="0.328752 -0.186183 -0.0792355 -0.922486" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0944941 0.0291028 0.001" pos="0.404412 -0.464658 0.785924" quat="0.955262 -0.23309 0.137426 0.119409" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.102771 0.0398405 0.001" pos="-0.207231 -0.804586 0.761875" quat="0.153395 0.261778 -0.361843 -0.881483" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.124551 0.0443997 0.001" pos="-0.0716902 -0.912044 0.84053" quat="0.726181 -0.438875 0.31467 -0.425479" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0473806 0.0208398 0.001" pos="-0.0778952 -0.364945 0.824965" quat="0.433512 -0.388159 -0.187025 -0.791468" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0597711 0.0206833 0.001" pos="-0.0687351 -0.805306 0.84026" quat="0.746781 -0.114929 -0.0274294 -0.65449" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0857732 0.038439 0.001" pos="-0.0531893 -0.320769 0.750026" quat="0.900882 0.26609 0.168525 0.298675" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0456466 0.015 0.001" pos="0.243664 -0.480421 0.831176" quat="0.296612 0.302962 -0.303665 0.853243" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.06429 0.0197589 0.001" pos="-0.00458014 -0.716949 0.819634" quat="0.943101 -0.188947 -0.0910985 -0.257995" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0428231 0.015 0.001" pos="-0.0253032 -0.449103 0.902384" quat="0.814918 0.105302 -0.393833 -0.411966" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0887939 0.0350318 0.001" pos="-0.202476 -0.421294 0.781161" quat="0.0873438 -0.498838 -0.0219152 -0.862004" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.0472527 0.0210178 0.001" pos="-0.025449 -0.443927 0.824049" quat="0.772886 0.0388017 -0.162762 -0.612087" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.0750006 0.0327263 0.001" pos="-0.138431 -0.343193 0.814576" quat="0.117112 -0.195216 -0.226686 -0.946989" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.105831 0.0430236 0.001" pos="-0.188314 -0.543881 0.861905" quat="0.135544 0.256037 -0.0337763 0.956521" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.10009 0.0392166 0.001" pos="0.065037 -0.688543 0.902568" quat="0.769273 0.323489 -0.136304 0.533849" material="leaf"/>
    <geom name="leaf_145" type="ellipsoid" size="0.0753336 0.0284452 0.001" pos="0.335849 -0.437783 0.862781" quat="0.664434 0.0603352 -0.494661 0.556954" material="leaf"/>
    <geom name="leaf_146" type="ellipsoid" size="0.109272 0.0334556 0.001" pos="-0.162717 -0.470217 0.8624" quat="0.304438 0.0901421 -0.350053 -0.88128" material="leaf"/>
    <geom name="leaf_147" type="ellipsoid" size="0.113643 0.0430948 0.001" pos="-0.0663319 -0.262795 0.811549" quat="0.602634 0.185983 0.00407992 0.776032" material="leaf"/>
    <geom name="leaf_148" type="ellipsoid" size="0.119449 0.05 0.001" pos="-0.174352 -0.412927 0.834164" quat="0.0524254 0.120927 0.192765 -0.972353" material="leaf"/>
    <geom name="leaf_149" type="ellipsoid" size="0.0846013 0.0340727 0.001" pos="-0.00804215 -0.664009 0.95464" quat="0.214494 0.508114 0.249602 0.795935" material="leaf"/>
    <geom name="leaf_150" type="ellipsoid" size="0.0755187 0.0227565 0.001" pos="-0.246122 -0.314253 0.686354" quat="0.245986 -0.211161 0.146324 0.934607" material="leaf"/>
    <geom name="leaf_151" type="ellipsoid" size="0.0575982 0.0236298 0.001" pos="0.257108 -0.44539 0.865671" quat="0.334693 0.260372 -0.187289 0.886064" material="leaf"/>
    <geom name="leaf_152" type="ellipsoid" size="0.0916883 0.0389747 0.001" pos="0.349633 -0.522309 0.900308" quat="0.688351 -0.229362 -0.592199 -0.350523" material="leaf"/>
    <geom name="leaf_153" type="ellipsoid" size="0.0612839 0.0231363 0.001" pos="-0.066559 -0.811435 0.761613" quat="0.36662 0.557373 -0.56889 -0.480926" material="leaf"/>
    <geom name="leaf_154" type="ellipsoid" size="0.0658995 0.0230672 0.001" pos="0.419665 -0.549473 0.799048" quat="0.880732 -0.29588 0.167932 -0.329491" material="leaf"/>
    <geom name="leaf_155" type="ellipsoid" size="0.0527391 0.0198267 0.001" pos="-0.0915134 -0.713051 0.853803" quat="0.294138 -0.014825 0.25738 -0.920336" material="leaf"/>
    <geom name="leaf_156" type="ellipsoid" size="0.0959065 0.0369102 0.001" pos="-0.25528 -0.644162 0.719435" quat="0.173444 0.149767 0.16411 -0.959455" material="leaf"/>
    <geom name="leaf_157" type="ellipsoid" size="0.107427 0.0422585 0.001" pos="0.221771 -0.621102 0.941068" quat="0.450957 -0.208994 -0.0353011 -0.867014" material="leaf"/>
    <geom name="leaf_158" type="ellipsoid" size="0.102764 0.0380903 0.001" pos="0.279863 -0.41329 0.88471" quat="0.661911 0.280681 0.115591 0.685369" material="leaf"/>
    <geom name="leaf_159" type="ellipsoid" size="0.0768911 0.0248376 0.001" pos="-0.250085 -0.60342 0.753742" quat="0.0853514 -0.0307229 0.308792 0.946794" material="leaf"/>
    <geom name="leaf_160" type="ellipsoid" size="0.0967418 0.0377306 0.001" pos="0.0205929 -0.687965 0.904662" quat="0.722268 0.0765126 -0.430835 0.53559" material="leaf"/>
    <geom name="leaf_161" type="ellipsoid" size="0.0990954 0.0316438 0.001" pos="-0.191492 -0.760066 0.814144" quat="0.129891 0.0584072 0.1875 -0.971885" material="leaf"/>
    <geom name="leaf_162" type="ellipsoid" size="0.0905973 0.0330238 0.001" pos="-0.143339 -0.700712 0.88831" quat="0.0760552 0.115657 -0.431845 -0.891263" material="leaf"/>
    <geom name="leaf_163" type="ellipsoid" size="0.113245 0.047928 0.001" pos="-0.139987 -0.48711 0.848115" quat="0.34596 0.0078435 0.165677 -0.923472" material="leaf"/>
    <geom name="leaf_164" type="ellipsoid" size="0.0775718 0.0306068 0.001" pos="0.231917 -0.648663 0.885507" quat="0.988122 0.13499 -0.0558673 0.0476619" material="leaf"/>
    <geom name="leaf_165" type="ellipsoid" size="0.116757 0.0495815 0.001" pos="0.0459224 -0.392147 0.890361" quat="0.954387 0.149466 -0.258436 -0.00394727" material="leaf"/>
    <geom name="leaf_166" type="ellipsoid" size="0.0497685 0.0174421 0.001" pos="0.0737442 -0.669672 0.882622" quat="0.477806 -0.231244 0.0773522 -0.843946" material="leaf"/>
    <geom name="leaf_167" type="ellipsoid" size="0.0652723 0.0236962 0.001" pos="-0.0803851 -0.449308 0.815766" quat="0.488923 -0.041602 -0.18997 -0.850374" material="leaf"/>
    <geom name="leaf_168" type="ellipsoid" size="0.0790643 0.0337391 0.001" pos="-0.0846938 -0.753594 0.958514" quat="0.654843 0.03577 -0.338889 -0.674578" material="leaf"/>
    <geom name="leaf_169" type="ellipsoid" size="0.0636199 0.0194071 0.001" pos="-0.236217 -0.596083 0.76471" quat="0.134692 -0.024545 -0.147559 0.979532" material="leaf"/>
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
    <body name="avocado" pos="0.0135777 -0.37163 0.579353" quat="0.998355 -0.0182192 -0.0543619 0">
      <geom name="avocado_body" type="ellipsoid" size="0.019407 0.019407 0.0275774" pos="0 0 -0.00410304" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0161791 0.0161791 0.0262847" pos="0 0 0.00539577" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0296804 0.00127802 -0.002067 0.050057" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00127802 -0.002067 0.050057 0.00511208 -0.00826799 0.0704337" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00511208 -0.00826799 0.0704337 0.0115022 -0.018603 0.0908103" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0529576 0.018626 0.534571" xyaxes="-0.997037 0.0769271 0 0.0113364 0.146929 0.989082" fovy="69.4"/>
  </worldbody>
</mujoco>
