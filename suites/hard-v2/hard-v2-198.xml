<mujoco model="hard-v2-198">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.290302" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.290302 -0.0377343 -0.470322 0.437892" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0377343 -0.470322 0.437892 -0.101024 -0.485281 0.530552" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.101024 -0.485281 0.530552 -0.149432 -0.454917 0.576167" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.101024 -0.485281 0.530552 -0.128681 -0.495012 0.602208" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.0377343 -0.470322 0.437892 -0.0878733 -0.391073 0.499793" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.0878733 -0.391073 0.499793 -0.0919496 -0.316647 0.530229" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0878733 -0.391073 0.499793 -0.0811897 -0.326254 0.5555" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.0878733 -0.391073 0.499793 -0.0846585 -0.335564 0.545078" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.290302 -0.0483719 -0.581341 0.407104" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="-0.0483719 -0.581341 0.407104 -0.146745 -0.596566 0.473905" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.006" fromto="-0.146745 -0.596566 0.473905 -0.230027 -0.604493 0.482873" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.006" fromto="-0.146745 -0.596566 0.473905 -0.212464 -0.631616 0.512178" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="-0.0483719 -0.581341 0.407104 -0.136273 -0.592163 0.481432" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="-0.136273 -0.592163 0.481432 -0.196482 -0.554102 0.535525" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="-0.136273 -0.592163 0.481432 -0.171985 -0.619578 0.549261" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.012" fromto="0.01 -0.5 0.290302 0.0774113 -0.617076 0.504576" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="0.0774113 -0.617076 0.504576 0.232152 -0.696953 0.593272" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.232152 -0.696953 0.593272 0.303613 -0.787093 0.631579" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.232152 -0.696953 0.593272 0.319101 -0.799004 0.650897" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.232152 -0.696953 0.593272 0.307856 -0.806293 0.63449" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="0.0774113 -0.617076 0.504576 0.184998 -0.721615 0.570104" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.184998 -0.721615 0.570104 0.274696 -0.795114 0.585775" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.184998 -0.721615 0.570104 0.22226 -0.817058 0.631076" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.184998 -0.721615 0.570104 0.287305 -0.758591 0.614376" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.290302 0.107827 -0.471759 0.551915" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.107827 -0.471759 0.551915 0.165352 -0.498718 0.719896" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.165352 -0.498718 0.719896 0.241228 -0.472726 0.801765" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.165352 -0.498718 0.719896 0.239487 -0.441849 0.826413" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.107827 -0.471759 0.551915 0.135639 -0.383138 0.697014" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.135639 -0.383138 0.697014 0.119459 -0.329449 0.765776" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.135639 -0.383138 0.697014 0.137677 -0.317809 0.734566" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="0.107827 -0.471759 0.551915 0.114937 -0.365668 0.695415" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.114937 -0.365668 0.695415 0.134795 -0.317134 0.73388" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.114937 -0.365668 0.695415 0.121531 -0.312624 0.726764" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.114937 -0.365668 0.695415 0.110716 -0.310622 0.724728" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.003" fromto="0.12917 -0.361673 0.724506 0.0227862 -0.381681 0.715095" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.105478 0.0329607 0.001" pos="0.30316 -0.877986 0.611487" quat="0.748214 0.0773042 -0.0518455 -0.656896" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.120163 0.0486545 0.001" pos="-0.177662 -0.753923 0.535532" quat="0.618875 -0.309825 0.387069 -0.609245" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0577774 0.0246031 0.001" pos="0.162012 -0.279455 0.681975" quat="0.752596 -0.321895 0.176986 0.546497" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0990008 0.0333038 0.001" pos="0.00312399 -0.273749 0.572406" quat="0.896165 0.336389 -0.112285 0.266687" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.100968 0.0333898 0.001" pos="0.332432 -0.714962 0.711041" quat="0.82871 0.112847 -0.466232 0.288327" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0677827 0.0299393 0.001" pos="-0.210531 -0.547674 0.518292" quat="0.347 0.279435 -0.0259608 0.894893" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0839813 0.03583 0.001" pos="0.331884 -0.476717 0.81976" quat="0.880104 0.438357 -0.0492717 -0.175589" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.11981 0.05 0.001" pos="0.00974257 -0.272817 0.471299" quat="0.931756 0.0431948 0.191556 0.305404" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0598627 0.0195269 0.001" pos="0.233267 -0.502174 0.859706" quat="0.623253 -0.422914 -0.17799 -0.633261" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0953462 0.0342285 0.001" pos="0.208572 -0.257529 0.687977" quat="0.903596 -0.279833 0.0965455 0.309657" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.117236 0.0461971 0.001" pos="-0.19778 -0.27934 0.546352" quat="0.195662 0.167684 0.549377 0.794848" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0781153 0.0295033 0.001" pos="-0.160509 -0.294723 0.522376" quat="0.280426 -0.13437 -0.209713 0.926999" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0557125 0.0236277 0.001" pos="0.187163 -0.843937 0.578368" quat="0.468575 0.346026 -0.105257 -0.805993" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.113894 0.0484964 0.001" pos="0.0742618 -0.305471 0.846099" quat="0.273929 0.42304 -0.386891 0.772214" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0914394 0.0394732 0.001" pos="0.345105 -0.764624 0.53008" quat="0.82059 0.39992 0.33929 -0.227109" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.121083 0.05 0.001" pos="0.380918 -0.733405 0.556302" quat="0.975729 0.0927504 0.113827 0.162459" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.098018 0.0340787 0.001" pos="-0.185278 -0.29895 0.534981" quat="0.23995 -0.039045 -0.217027 0.945409" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.082074 0.0358701 0.001" pos="-0.196978 -0.708212 0.569769" quat="0.758752 -0.0637092 -0.344859 -0.548917" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.108736 0.0341135 0.001" pos="0.131668 -0.33164 0.848126" quat="-0.015539 0.691135 0.0371028 0.721606" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.06825 0.0279229 0.001" pos="0.161396 -0.256666 0.68363" quat="0.733264 -0.351678 0.136009 0.565816" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.116308 0.0454643 0.001" pos="0.375542 -0.666164 0.643606" quat="0.915206 0.00681909 -0.119533 0.384789" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.053865 0.0180748 0.001" pos="-0.0597216 -0.347272 0.614497" quat="0.693939 -0.421935 -0.408598 -0.416493" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.104255 0.0326763 0.001" pos="0.238256 -0.322947 0.774501" quat="0.961827 -0.0232683 -0.252342 0.1033" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0584567 0.025209 0.001" pos="-0.105078 -0.339052 0.623775" quat="0.444304 -0.374156 -0.515375 -0.630071" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0835123 0.0251938 0.001" pos="-0.110515 -0.446024 0.659579" quat="0.756909 0.270402 -0.520466 0.288249" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0792472 0.0355201 0.001" pos="0.0260033 -0.319476 0.77279" quat="0.0636455 0.0122672 -0.409231 0.910126" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0749024 0.0330869 0.001" pos="-0.0207952 -0.266049 0.508796" quat="0.854053 -0.407829 -0.0144685 0.322582" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.100252 0.0356986 0.001" pos="-0.247925 -0.645062 0.555186" quat="0.317003 -0.259482 0.157499 -0.898539" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0598986 0.024443 0.001" pos="0.381501 -0.796094 0.643557" quat="0.784671 -0.613125 -0.0899931 0.0164462" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0870759 0.0365063 0.001" pos="0.252992 -0.360179 0.773673" quat="0.782908 0.15664 0.303146 0.520213" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0467509 0.0174998 0.001" pos="-0.0740867 -0.507243 0.620763" quat="0.833069 -0.438719 -0.217814 -0.257059" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.100799 0.0348648 0.001" pos="0.304142 -0.854957 0.679349" quat="0.521369 -0.599947 -0.0851268 -0.600826" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.100714 0.0373353 0.001" pos="0.212377 -0.258555 0.743269" quat="0.955306 -0.163306 -0.1206 0.214891" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0551067 0.0184608 0.001" pos="-0.174764 -0.615679 0.557534" quat="0.350631 -0.589778 -0.313445 -0.656485" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0580465 0.0181743 0.001" pos="0.315228 -0.698916 0.611742" quat="0.868452 0.31498 0.0759917 0.375238" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0864629 0.0343265 0.001" pos="0.156354 -0.45 0.870292" quat="0.172162 0.445835 -0.184176 0.858878" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0940963 0.0308587 0.001" pos="-0.179526 -0.315094 0.582914" quat="0.186591 0.150318 -0.288158 0.927121" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.045482 0.015 0.001" pos="0.288461 -0.823871 0.606507" quat="0.661227 0.0820602 0.271067 -0.694671" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0666604 0.0207636 0.001" pos="0.316822 -0.752045 0.543571" quat="0.915335 -0.0720578 0.396044 0.0108783" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.104242 0.034586 0.001" pos="0.186559 -0.462715 0.902137" quat="-0.0858913 0.544816 0.22472 0.803305" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0603834 0.0220025 0.001" pos="0.315893 -0.697777 0.601132" quat="0.896828 -0.250796 -0.0867146 0.353952" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0653964 0.0228677 0.001" pos="-0.245992 -0.56672 0.509534" quat="0.342685 -0.0167825 -0.291064 0.893066" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0776006 0.0251734 0.001" pos="-0.103951 -0.352176 0.634111" quat="0.334831 -0.532652 -0.285951 -0.722774" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0688144 0.0289641 0.001" pos="0.115271 -0.377456 0.829872" quat="0.558937 -0.388063 -0.316601 -0.660878" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0446472 0.0153952 0.001" pos="0.0753355 -0.274599 0.693269" quat="0.387575 -0.230077 0.153585 0.879353" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0595299 0.0265862 0.001" pos="-0.16253 -0.568351 0.590016" quat="0.764237 -0.0503715 -0.640976 -0.050548" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0841628 0.0268029 0.001" pos="-0.287166 -0.526152 0.46211" quat="0.45932 -0.0303316 0.170397 0.871247" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0601197 0.0232326 0.001" pos="-0.0701173 -0.495445 0.649251" quat="0.942979 -0.0243908 -0.331753 -0.0116409" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0425369 0.015 0.001" pos="0.215083 -0.416558 0.756893" quat="0.772215 -0.116741 0.089746 0.618062" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0556151 0.0210507 0.001" pos="0.168024 -0.423098 0.821061" quat="0.418131 0.197465 -0.265202 0.846075" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0808912 0.0275228 0.001" pos="0.394551 -0.779007 0.602254" quat="0.894311 0.417591 0.158445 -0.0268405" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0662387 0.0250825 0.001" pos="-0.15702 -0.515918 0.588037" quat="0.801043 0.203546 -0.360688 0.432207" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0759524 0.0273027 0.001" pos="0.11034 -0.246543 0.729501" quat="0.670415 -0.020382 0.276531 0.688229" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0709473 0.0221099 0.001" pos="0.223877 -0.884151 0.577384" quat="0.652969 0.288162 0.179587 -0.67701" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.12309 0.0379429 0.001" pos="0.214315 -0.306074 0.827166" quat="0.614206 0.177788 0.209678 0.739714" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0921353 0.0303716 0.001" pos="0.32766 -0.727205 0.543218" quat="0.969472 -0.0836105 0.154097 0.171426" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.10041 0.0354038 0.001" pos="0.27202 -0.568132 0.8548" quat="0.805004 -0.0438801 -0.279179 -0.521634" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0903088 0.0332613 0.001" pos="0.130652 -0.311656 0.821915" quat="0.742559 -0.198072 -0.63127 -0.104267" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.100251 0.0300782 0.001" pos="0.335617 -0.811653 0.489349" quat="0.865987 0.119853 0.462733 -0.146899" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0629697 0.0276145 0.001" pos="-0.135618 -0.685344 0.570036" quat="0.799046 -0.307794 0.031857 -0.515532" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0870427 0.0276116 0.001" pos="0.137352 -0.232492 0.676941" quat="0.648568 -0.303128 0.107757 0.689827" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.122041 0.0490668 0.001" pos="0.35452 -0.842648 0.605923" quat="0.982282 -0.132961 0.104379 -0.0809216" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0936885 0.0373078 0.001" pos="0.237534 -0.275213 0.739793" quat="0.960563 -0.191546 -0.0632037 0.191399" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0632887 0.0212571 0.001" pos="0.187708 -0.307644 0.678359" quat="0.891984 -0.177433 0.170241 0.379343" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0941072 0.0394165 0.001" pos="0.180824 -0.300596 0.798832" quat="0.898245 -0.0988697 -0.422069 0.0723802" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0495172 0.015 0.001" pos="0.205157 -0.805656 0.684012" quat="0.137772 -0.630997 -0.103515 -0.756403" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0951288 0.038629 0.001" pos="0.0115897 -0.340248 0.491892" quat="0.889918 -0.397152 -0.0404399 0.220636" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0730253 0.0257079 0.001" pos="-0.157879 -0.706448 0.551055" quat="0.69887 -0.302828 0.245304 -0.599751" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0607978 0.0236736 0.001" pos="0.102878 -0.27441 0.720451" quat="0.573987 -0.197246 0.0845477 0.790244" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0735123 0.025779 0.001" pos="-0.26065 -0.547646 0.479501" quat="0.101614 -0.271562 0.0975351 0.952059" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0587947 0.0224804 0.001" pos="-0.151853 -0.34058 0.555155" quat="0.135925 0.187137 -0.0763983 0.96988" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0794382 0.0308718 0.001" pos="0.315064 -0.830805 0.62026" quat="0.953209 0.287649 0.0339425 -0.0865988" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0958968 0.0314172 0.001" pos="0.194638 -0.257676 0.667087" quat="0.714784 -0.497824 0.0346951 0.48995" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.120352 0.0462851 0.001" pos="0.344035 -0.382184 0.76598" quat="0.899887 0.285292 0.28998 0.157237" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0403886 0.01811 0.001" pos="-0.23947 -0.573502 0.511568" quat="0.111376 0.174734 -0.135014 -0.968935" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.044431 0.0159296 0.001" pos="0.366615 -0.798522 0.638859" quat="0.996482 -0.0369592 -0.0392656 0.0641519" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.113529 0.0442401 0.001" pos="0.331664 -0.778671 0.481535" quat="0.71033 -0.555661 0.347806 0.256328" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0532078 0.0161339 0.001" pos="0.161404 -0.342327 0.817538" quat="0.860025 0.25801 -0.439388 0.0269432" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0759833 0.028843 0.001" pos="-0.280535 -0.537188 0.449384" quat="0.459397 0.0795453 0.52297 0.713533" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.113616 0.034831 0.001" pos="-0.236535 -0.458323 0.489411" quat="0.104657 -0.242634 0.222642 0.938406" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0898131 0.0352004 0.001" pos="-0.224725 -0.522396 0.603798" quat="0.37342 -0.0371763 -0.264542 -0.888365" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.111166 0.0336331 0.001" pos="0.055103 -0.243097 0.680144" quat="0.387272 -0.153429 0.166478 0.893737" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.108498 0.0330784 0.001" pos="-0.144242 -0.527517 0.6146" quat="0.634049 0.391953 -0.192475 0.638207" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0926718 0.0383232 0.001" pos="-0.208903 -0.696951 0.489647" quat="0.492561 0.123438 0.0742911 -0.85827" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.077658 0.0276264 0.001" pos="-0.18805 -0.639389 0.588543" quat="0.455672 -0.542751 -0.322348 -0.627596" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.114902 0.0403449 0.001" pos="0.261296 -0.897796 0.586545" quat="0.595137 0.0459115 0.214347 -0.773149" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.106935 0.0432773 0.001" pos="0.0132246 -0.26364 0.561799" quat="0.95591 0.132324 -0.101995 0.241504" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0869728 0.030866 0.001" pos="-0.297784 -0.588527 0.479396" quat="0.256427 -0.0752779 0.338771 0.902116" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.110087 0.044701 0.001" pos="0.0806077 -0.310073 0.841556" quat="0.0782115 0.609219 -0.0464595 0.787767" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0882729 0.027228 0.001" pos="0.164959 -0.239619 0.672944" quat="0.866221 -0.110817 0.234821 0.426896" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0412969 0.0162034 0.001" pos="0.261885 -0.488359 0.837524" quat="0.710308 -0.528021 0.0353217 -0.464121" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0789911 0.0255183 0.001" pos="0.135335 -0.254666 0.716877" quat="0.751197 0.0190194 0.24973 0.610718" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.111233 0.0385082 0.001" pos="0.361245 -0.454965 0.795791" quat="0.984005 0.11836 0.115245 -0.0666587" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0760752 0.030666 0.001" pos="-0.15064 -0.289745 0.519296" quat="0.360734 0.0386025 0.345561 0.86543" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0850716 0.0295379 0.001" pos="0.0334848 -0.281001 0.679694" quat="0.323855 -0.0274727 0.441951 0.836088" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0965344 0.0431582 0.001" pos="-0.268785 -0.67107 0.407055" quat="0.353561 0.400556 -0.00871551 -0.845266" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0893071 0.0378816 0.001" pos="-0.164124 -0.304513 0.499617" quat="0.342248 -0.0869174 0.00351462 0.935574" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0534338 0.0209452 0.001" pos="0.200383 -0.313477 0.732337" quat="0.944805 0.264636 -0.0174022 0.192375" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0958151 0.0402763 0.001" pos="0.202129 -0.281247 0.660555" quat="0.889428 -0.0677054 0.245962 0.379259" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.060861 0.0230775 0.001" pos="-0.0465618 -0.307717 0.581545" quat="0.886928 0.0867194 -0.402962 0.20847" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.051092 0.0166706 0.001" pos="-0.251188 -0.663687 0.481157" quat="0.536511 0.0114407 -0.00422233 -0.843805" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0746435 0.0291698 0.001" pos="0.162338 -0.2636 0.671781" quat="0.718027 -0.403739 0.101435 0.557801" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0866447 0.0382629 0.001" pos="0.241667 -0.813045 0.553213" quat="0.611129 0.231499 0.146139 -0.742679" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.116725 0.035729 0.001" pos="0.29451 -0.805515 0.744971" quat="0.720943 -0.143181 -0.584333 -0.34394" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.041654 0.015 0.001" pos="0.2599 -0.794267 0.532048" quat="0.694244 0.403291 0.322485 -0.501384" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0691806 0.0309375 0.001" pos="0.119652 -0.26054 0.661643" quat="0.716753 -0.184979 0.320634 0.590967" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.112698 0.0423634 0.001" pos="-0.1092 -0.245047 0.430574" quat="0.617012 -0.221656 0.362786 0.662232" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.102353 0.0349075 0.001" pos="-0.296784 -0.515502 0.445513" quat="0.462469 0.0411566 0.413879 0.783028" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0821478 0.029113 0.001" pos="-0.00925265 -0.298873 0.502712" quat="0.952505 0.0929979 0.099173 0.27249" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.105738 0.0344516 0.001" pos="0.369681 -0.764639 0.526311" quat="0.850932 0.342122 0.358755 -0.173671" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0921476 0.0362317 0.001" pos="-0.275621 -0.674326 0.415604" quat="0.519346 0.132357 0.417408 -0.733848" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.113054 0.0348171 0.001" pos="0.37234 -0.770372 0.754237" quat="0.853562 0.136731 -0.478721 0.153502" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.10016 0.032822 0.001" pos="-0.17339 -0.734311 0.539454" quat="0.662492 0.234532 -0.179429 -0.688408" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0471639 0.0184102 0.001" pos="-0.13818 -0.360154 0.552245" quat="0.143759 0.252973 -0.269719 0.917927" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.106248 0.0370987 0.001" pos="-0.270923 -0.625889 0.486334" quat="0.0175255 0.152146 -0.413532 -0.897516" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0728128 0.0276123 0.001" pos="-0.0329866 -0.342595 0.627058" quat="0.829358 0.294329 -0.471686 0.0552071" material="leaf"/>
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
    <body name="avocado" pos="0.0461132 -0.335704 0.600955" quat="0.985559 0.115301 -0.124012 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0179383 0.0179383 0.0262534" pos="0 0 -5.6232e-05" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.017889 0.017889 0.0262357" pos="0 0 7.39489e-05" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0243096 0.000733989 -0.00201626 0.0574549" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000733989 -0.00201626 0.0574549 0.00293596 -0.00806506 0.0906001" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00293596 -0.00806506 0.0906001 0.0066059 -0.0181464 0.123745" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0375593 0.0213757 0.615503" xyaxes="-0.999578 -0.0290568 0 0.00217326 -0.0747622 0.997199" fovy="69.4"/>
  </worldbody>
</mujoco>
