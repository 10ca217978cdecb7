<mujoco model="hard-v2-142">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.278809" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.278809 0.0594467 -0.521635 0.445772" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0594467 -0.521635 0.445772 0.0787807 -0.567131 0.541791" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.0787807 -0.567131 0.541791 0.101689 -0.556779 0.609597" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.0787807 -0.567131 0.541791 0.0739784 -0.582958 0.622382" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.0787807 -0.567131 0.541791 0.0745108 -0.598535 0.616136" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0594467 -0.521635 0.445772 0.0658786 -0.499872 0.56535" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.0658786 -0.499872 0.56535 0.048996 -0.490937 0.66059" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.0658786 -0.499872 0.56535 0.111907 -0.464115 0.628091" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.0658786 -0.499872 0.56535 0.0931169 -0.511297 0.632183" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.278809 0.0311728 -0.433399 0.411873" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00848528" fromto="0.0311728 -0.433399 0.411873 0.0143143 -0.363439 0.475781" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.0143143 -0.363439 0.475781 0.0310788 -0.298913 0.495648" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.0143143 -0.363439 0.475781 -0.0120401 -0.32354 0.521211" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.0143143 -0.363439 0.475781 -0.0174741 -0.324269 0.509573" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="0.0311728 -0.433399 0.411873 0.0280808 -0.323617 0.450499" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.0280808 -0.323617 0.450499 0.0507838 -0.259923 0.496113" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.0280808 -0.323617 0.450499 0.0445414 -0.261725 0.457267" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.0280808 -0.323617 0.450499 0.0511114 -0.269077 0.512327" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.012" fromto="0.01 -0.5 0.278809 -0.109783 -0.460944 0.541724" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00848528" fromto="-0.109783 -0.460944 0.541724 -0.201509 -0.347069 0.666746" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.006" fromto="-0.201509 -0.347069 0.666746 -0.212271 -0.333086 0.717127" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.006" fromto="-0.201509 -0.347069 0.666746 -0.23145 -0.319038 0.679172" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="-0.109783 -0.460944 0.541724 -0.267719 -0.462823 0.667969" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="-0.267719 -0.462823 0.667969 -0.344867 -0.396788 0.74472" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="-0.267719 -0.462823 0.667969 -0.397837 -0.48965 0.743954" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.012" fromto="0.01 -0.5 0.278809 -0.047186 -0.609601 0.460604" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="-0.047186 -0.609601 0.460604 -0.114819 -0.737053 0.522633" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.114819 -0.737053 0.522633 -0.192566 -0.830155 0.545291" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="-0.114819 -0.737053 0.522633 -0.164172 -0.794135 0.607053" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.114819 -0.737053 0.522633 -0.151087 -0.804764 0.613465" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="-0.047186 -0.609601 0.460604 -0.130427 -0.611176 0.597411" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.130427 -0.611176 0.597411 -0.161346 -0.576555 0.700414" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.130427 -0.611176 0.597411 -0.231731 -0.642379 0.663177" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="-0.047186 -0.609601 0.460604 -0.0432399 -0.725436 0.546055" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="-0.0432399 -0.725436 0.546055 -0.0474032 -0.811837 0.568112" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="-0.0432399 -0.725436 0.546055 -0.0768154 -0.782284 0.621778" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="-0.0432399 -0.725436 0.546055 -0.0455138 -0.817747 0.580635" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.012" fromto="0.01 -0.5 0.278809 0.0547175 -0.626758 0.479489" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.0069282" fromto="0.0547175 -0.626758 0.479489 0.165322 -0.675625 0.615632" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.165322 -0.675625 0.615632 0.213906 -0.761699 0.704427" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="0.165322 -0.675625 0.615632 0.235702 -0.764952 0.679399" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.0069282" fromto="0.0547175 -0.626758 0.479489 0.0419992 -0.656316 0.628425" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.004" fromto="0.0419992 -0.656316 0.628425 0.00328419 -0.6778 0.724127" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.004" fromto="0.0419992 -0.656316 0.628425 0.0793762 -0.671729 0.734087" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.004" fromto="0.0419992 -0.656316 0.628425 0.0706301 -0.67072 0.727783" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.0069282" fromto="0.0547175 -0.626758 0.479489 0.0406804 -0.656835 0.659874" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00489898" fromto="0.0406804 -0.656835 0.659874 0.0466301 -0.728107 0.783369" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.00489898" fromto="0.0406804 -0.656835 0.659874 -0.0129069 -0.666522 0.773416" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.003" fromto="0.0492945 -0.491095 0.658906 0.00464088 -0.359587 0.638653" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0971368 0.0390355 0.001" pos="-0.067667 -0.277926 0.426642" quat="0.228848 -0.410764 -0.187919 0.862316" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0562718 0.0191475 0.001" pos="-0.163983 -0.891804 0.53614" quat="0.816735 0.0747179 0.0163315 -0.571921" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0727818 0.0310236 0.001" pos="-0.0066013 -0.237999 0.444901" quat="0.477752 -0.239018 0.193299 0.822957" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0943856 0.0372188 0.001" pos="-0.120876 -0.354752 0.512452" quat="0.122935 -0.041718 0.135495 -0.982236" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.117833 0.043852 0.001" pos="0.294749 -0.706685 0.79433" quat="0.876719 0.188849 -0.320254 0.305183" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0886467 0.0377414 0.001" pos="-0.270267 -0.676301 0.578814" quat="0.278984 0.305375 0.141544 -0.899377" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.117351 0.0422703 0.001" pos="-0.109644 -0.910868 0.538756" quat="0.812696 0.131898 -0.108589 -0.557079" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0540059 0.023217 0.001" pos="0.130984 -0.417802 0.58442" quat="0.842298 -0.105574 0.180065 0.496955" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0784071 0.0273451 0.001" pos="-0.119849 -0.731597 0.687381" quat="0.289763 0.430908 0.0562237 0.852757" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.106426 0.0451466 0.001" pos="0.112272 -0.659291 0.759201" quat="0.906009 0.229291 -0.334018 0.122498" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.114122 0.0358527 0.001" pos="-0.053323 -0.547361 0.764844" quat="0.938732 0.192564 -0.231338 0.16788" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0477421 0.0155881 0.001" pos="-0.100319 -0.820485 0.564968" quat="0.221353 0.0956335 -0.197455 -0.950194" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0682909 0.0222672 0.001" pos="-0.378403 -0.398167 0.667711" quat="0.236616 -0.236634 0.264131 0.904573" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.101975 0.044274 0.001" pos="0.336676 -0.734875 0.646513" quat="0.948465 0.298849 0.101912 0.0267686" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.109369 0.0336486 0.001" pos="0.354184 -0.755318 0.646535" quat="0.954687 0.267243 0.130889 -0.00472831" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0629447 0.0277802 0.001" pos="0.128955 -0.731544 0.727799" quat="0.727623 0.537218 -0.216104 -0.367778" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.120368 0.0395875 0.001" pos="0.0676175 -0.882781 0.560249" quat="0.961682 0.00345162 0.0292221 -0.272585" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0945467 0.0317277 0.001" pos="-0.0873729 -0.294943 0.453735" quat="0.259048 -0.185381 0.155849 0.935008" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0582901 0.0250669 0.001" pos="-0.0880129 -0.770678 0.627981" quat="0.902478 -0.0216985 -0.430102 0.00865952" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0885175 0.0367148 0.001" pos="-0.202177 -0.863456 0.550836" quat="0.386121 0.256513 -0.0528651 -0.884487" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0637319 0.023684 0.001" pos="0.26139 -0.705361 0.707136" quat="0.735586 -0.54419 -0.395705 -0.0786567" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0833757 0.0253099 0.001" pos="-0.165392 -0.913791 0.504202" quat="0.754911 -0.240805 0.41523 -0.446885" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.113205 0.0427567 0.001" pos="-0.295644 -0.780382 0.527824" quat="0.0974993 0.0139907 0.553452 0.827036" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0815945 0.0274894 0.001" pos="-0.184161 -0.876186 0.56219" quat="0.474265 0.286734 -0.0567972 -0.83044" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0749432 0.0290897 0.001" pos="-0.381084 -0.330802 0.695487" quat="0.512961 -0.188521 0.238525 0.802768" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.103948 0.0378779 0.001" pos="-0.204196 -0.836361 0.435286" quat="0.136926 0.542213 -0.147709 -0.815744" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0427519 0.015 0.001" pos="0.0349339 -0.556046 0.611846" quat="0.303051 0.222318 -0.128604 0.917712" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.057452 0.0211462 0.001" pos="0.119717 -0.249756 0.499318" quat="0.934919 -0.315252 0.0430408 0.15713" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.122274 0.0452648 0.001" pos="0.0989923 -0.426785 0.580678" quat="0.732225 -0.068014 -0.122603 0.666475" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0800608 0.0331724 0.001" pos="0.317676 -0.733954 0.71547" quat="0.959185 -0.114149 -0.216457 0.141707" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0973018 0.0413947 0.001" pos="-0.39662 -0.59373 0.738035" quat="0.603756 0.167113 -0.268194 -0.731863" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.111598 0.0462041 0.001" pos="0.103077 -0.735037 0.762546" quat="0.90536 -0.185106 -0.212366 -0.317742" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0795402 0.032432 0.001" pos="-0.241582 -0.54982 0.664824" quat="0.195503 0.0312515 0.478349 0.855561" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0787034 0.0244512 0.001" pos="0.0676144 -0.575369 0.696714" quat="0.750683 0.189266 -0.383699 -0.503416" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.123446 0.05 0.001" pos="-0.414775 -0.498845 0.774085" quat="0.35187 -0.135566 -0.256312 -0.890008" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.113647 0.038276 0.001" pos="-0.454407 -0.414261 0.667791" quat="0.277831 -0.224062 -0.00891091 0.934092" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.119055 0.0497017 0.001" pos="0.152534 -0.80641 0.766959" quat="0.92148 -0.216188 0.117591 -0.300516" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.10982 0.043216 0.001" pos="0.31095 -0.8137 0.64817" quat="0.942635 -0.0808962 0.24491 -0.21193" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0683392 0.0221122 0.001" pos="-0.0108728 -0.653023 0.728587" quat="0.0458842 0.295971 0.0775685 0.950936" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0926574 0.0309037 0.001" pos="-0.133093 -0.860452 0.545998" quat="0.276306 0.124793 0.0800893 -0.949562" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.107508 0.0330559 0.001" pos="-0.0509113 -0.211023 0.482466" quat="0.330521 -0.158525 -0.506319 0.780556" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0723123 0.0225484 0.001" pos="0.187252 -0.831198 0.675298" quat="0.49417 -0.175249 0.241123 -0.816666" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.110429 0.0417673 0.001" pos="-0.13969 -0.876125 0.528864" quat="0.204209 0.286454 -0.296375 -0.887921" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.124546 0.05 0.001" pos="0.100227 -0.231833 0.394693" quat="0.864716 0.005265 0.419993 0.275398" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0796875 0.026747 0.001" pos="0.156296 -0.629454 0.598507" quat="0.775257 0.483602 -0.283645 -0.290949" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0744138 0.0238559 0.001" pos="0.0673449 -0.223335 0.379801" quat="0.652583 -0.449057 0.296872 0.533245" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.1152 0.0389363 0.001" pos="-0.313661 -0.393641 0.869313" quat="0.68221 0.381783 -0.531527 0.326054" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0623338 0.0231663 0.001" pos="-0.0729404 -0.631494 0.745282" quat="0.228721 0.0102197 0.286253 0.930399" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0603523 0.0185541 0.001" pos="0.00289225 -0.784202 0.7647" quat="0.46078 -0.00268299 0.159143 -0.873125" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0592331 0.0209404 0.001" pos="0.122081 -0.551175 0.638704" quat="0.894499 -0.110937 -0.355811 0.246906" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0534709 0.0173081 0.001" pos="-0.40568 -0.396566 0.714644" quat="0.0272019 -0.213746 0.0782556 0.97337" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0876111 0.0351179 0.001" pos="-0.064156 -0.879617 0.591861" quat="0.730061 0.169402 0.0464367 -0.660422" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.107193 0.0462702 0.001" pos="-0.08859 -0.88097 0.648021" quat="0.889199 0.136364 -0.244063 -0.362165" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.112381 0.0415249 0.001" pos="0.163241 -0.2922 0.509939" quat="0.883666 -0.447753 -0.114411 -0.074576" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0579185 0.0204528 0.001" pos="-0.187293 -0.76354 0.659146" quat="0.463147 0.167063 -0.460257 0.738748" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0585324 0.0176137 0.001" pos="0.0880012 -0.39599 0.633893" quat="0.582975 -0.105511 -0.238609 0.769463" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0742267 0.0324483 0.001" pos="-0.255171 -0.802777 0.500467" quat="0.0991622 -0.211574 0.250563 0.939479" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0535549 0.0224138 0.001" pos="0.0938016 -0.285548 0.519875" quat="0.957482 -0.201724 -0.197244 0.0602555" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0695907 0.0285063 0.001" pos="0.0566294 -0.286136 0.532035" quat="0.916529 0.00724421 -0.190812 0.351443" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.107621 0.040739 0.001" pos="-0.0442113 -0.861038 0.680385" quat="0.679762 -0.225696 -0.51834 -0.467235" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0854053 0.0320591 0.001" pos="0.0273431 -0.840881 0.612852" quat="0.907178 0.212091 -0.313483 -0.183775" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0446161 0.0174441 0.001" pos="0.107093 -0.499725 0.65924" quat="0.962262 0.143044 -0.230644 -0.0198419" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.119523 0.046087 0.001" pos="-0.11521 -0.762829 0.72773" quat="0.798552 0.204786 -0.497533 0.269887" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.120264 0.0434049 0.001" pos="-0.0460334 -0.890114 0.457807" quat="0.442345 0.556232 0.0384471 -0.702466" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0549354 0.022835 0.001" pos="-0.00529061 -0.686032 0.793959" quat="0.292906 0.232172 -0.350338 0.858816" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.110126 0.0404311 0.001" pos="-0.433545 -0.466608 0.798737" quat="0.28225 -0.256864 0.0737514 -0.921367" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0872605 0.0381289 0.001" pos="0.212792 -0.846907 0.652128" quat="0.585733 0.410177 -0.100241 -0.691826" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.060377 0.019006 0.001" pos="0.117255 -0.753856 0.788916" quat="0.933266 0.31224 -0.0905259 -0.15273" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0649988 0.0288205 0.001" pos="0.302515 -0.780088 0.638088" quat="0.939923 0.184763 0.245435 -0.148895" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0765922 0.0230464 0.001" pos="0.192284 -0.828771 0.652397" quat="0.658494 0.0153968 0.270904 -0.701968" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.100471 0.0301532 0.001" pos="-0.297444 -0.818876 0.498313" quat="0.0920884 -0.193357 0.202524 0.955571" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.122652 0.05 0.001" pos="-0.0220545 -0.844977 0.759457" quat="0.480841 0.138941 -0.0687365 -0.862996" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.112264 0.0418788 0.001" pos="-0.060514 -0.78399 0.775094" quat="0.556383 -0.00562869 -0.0162581 -0.830748" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.066417 0.0230525 0.001" pos="-0.216234 -0.820644 0.573027" quat="0.187021 0.139038 -0.00588403 -0.972449" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.040186 0.015 0.001" pos="0.0270131 -0.669489 0.811404" quat="0.852824 0.366575 -0.352078 0.11981" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0866127 0.0320012 0.001" pos="0.192905 -0.773437 0.757802" quat="0.40731 -0.453936 -0.325548 -0.722537" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0969136 0.0317095 0.001" pos="0.210393 -0.444088 0.581054" quat="0.973953 -0.0167995 0.201607 0.102411" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0876796 0.0348563 0.001" pos="0.133089 -0.589016 0.722873" quat="0.887793 -0.150263 -0.163391 0.403172" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.118222 0.0452683 0.001" pos="0.0824872 -0.254241 0.581103" quat="0.808901 0.440213 -0.0851113 0.380327" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0448582 0.0197174 0.001" pos="0.0312137 -0.223338 0.501219" quat="0.488259 0.387655 -0.141388 0.768984" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0499193 0.0157894 0.001" pos="-0.224554 -0.309417 0.732684" quat="0.400394 0.525216 -0.201825 0.723256" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0462967 0.015 0.001" pos="0.0216925 -0.629635 0.616665" quat="0.206812 0.162443 -0.608768 -0.748494" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.120126 0.05 0.001" pos="0.0772537 -0.730625 0.591723" quat="0.690274 0.181668 -0.0694029 -0.696923" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.108651 0.0405665 0.001" pos="0.0102706 -0.835318 0.74124" quat="0.489398 0.340604 -0.282806 -0.751332" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.101965 0.0458153 0.001" pos="-0.158823 -0.851305 0.574963" quat="0.278665 0.267922 -0.155797 -0.909006" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.118272 0.0385459 0.001" pos="-0.201019 -0.804864 0.587197" quat="0.130655 0.0706726 0.27241 -0.950646" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.105253 0.0454378 0.001" pos="-0.0667257 -0.727578 0.807538" quat="0.106444 -0.14418 -0.394607 -0.901203" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.104419 0.0460208 0.001" pos="-0.276524 -0.732531 0.604774" quat="0.416067 0.320904 -0.118815 -0.842491" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0740814 0.0305931 0.001" pos="0.12288 -0.516229 0.646883" quat="0.856846 0.187777 -0.159824 0.452782" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.121743 0.0442078 0.001" pos="-0.122104 -0.756135 0.731491" quat="0.785843 0.190449 -0.506413 0.299542" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0417367 0.0187758 0.001" pos="0.274522 -0.736461 0.698878" quat="0.824168 -0.480785 -0.298234 0.0254849" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.116617 0.0394586 0.001" pos="-0.26683 -0.64782 0.70838" quat="0.204824 -0.187893 0.323749 -0.904395" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.110596 0.0437085 0.001" pos="-0.0292787 -0.211733 0.516675" quat="0.438966 0.230656 -0.124439 0.859431" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.119868 0.0489173 0.001" pos="0.0634082 -0.639246 0.65675" quat="0.542287 -0.320261 0.23803 -0.739391" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.11101 0.0379947 0.001" pos="-0.0214687 -0.275405 0.615141" quat="-0.0658018 -0.455716 0.180593 -0.869125" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.12164 0.05 0.001" pos="-0.276788 -0.535604 0.720626" quat="0.508178 0.138304 -0.267888 0.806761" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0504831 0.0170713 0.001" pos="-0.0468172 -0.716454 0.753942" quat="0.418454 0.123613 -0.162745 -0.884946" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0416665 0.015 0.001" pos="-0.367827 -0.367934 0.704707" quat="0.41656 -0.246953 0.191183 0.853781" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.050366 0.0215339 0.001" pos="0.0502986 -0.685655 0.776457" quat="0.735857 -0.549255 -0.167886 -0.358674" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0971888 0.0383028 0.001" pos="-0.237204 -0.730983 0.605921" quat="0.511208 0.252915 -0.0953475 -0.815849" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.119877 0.0487622 0.001" pos="-0.451145 -0.382432 0.705906" quat="0.386205 -0.144315 -0.169481 0.895151" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0532006 0.0166558 0.001" pos="0.300849 -0.762937 0.659323" quat="0.928259 0.340518 0.144901 -0.0372417" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0593571 0.024539 0.001" pos="-0.159055 -0.866137 0.576173" quat="0.640054 0.121 0.165263 -0.740526" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.100598 0.032959 0.001" pos="-0.00205672 -0.17694 0.476823" quat="0.53583 -0.0187598 0.170298 0.826761" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0592444 0.0179477 0.001" pos="0.0211396 -0.203311 0.495334" quat="0.473323 -0.272248 -0.22274 0.80761" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.082591 -0.339569 0.3" quat="0.959406 0 0 -0.282029" material="board"/>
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
    <body name="avocado" pos="0.027409 -0.379569 0.538058" quat="0.997584 -0.067317 -0.0171561 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0194051 0.0194051 0.0233588" pos="0 0 -0.00101346" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0183688 0.0183688 0.0230395" pos="0 0 0.00133278" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0223723 -0.00214059 0.000693065 0.0492773" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00214059 0.000693065 0.0492773 -0.00856235 0.00277226 0.0761823" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00856235 0.00277226 0.0761823 -0.0192653 0.00623758 0.103087" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0114552 -0.0902361 0.542685" xyaxes="-0.992428 -0.122824 0 -0.00141856 0.0114621 0.999933" fovy="69.4"/>
  </worldbody>
</mujoco>
