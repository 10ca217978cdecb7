<mujoco model="hard-v1-174">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.294791" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.294791 -0.0246761 -0.418073 0.447952" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0246761 -0.418073 0.447952 -0.0364804 -0.396464 0.559683" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0364804 -0.396464 0.559683 -0.0154511 -0.348874 0.634704" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0364804 -0.396464 0.559683 -0.0286002 -0.339695 0.617354" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.0246761 -0.418073 0.447952 -0.0793053 -0.326408 0.501123" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.0793053 -0.326408 0.501123 -0.104901 -0.281584 0.565795" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0793053 -0.326408 0.501123 -0.107234 -0.240075 0.502782" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="-0.0246761 -0.418073 0.447952 0.00313433 -0.330394 0.512762" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.00313433 -0.330394 0.512762 0.0381648 -0.283967 0.569276" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.00313433 -0.330394 0.512762 -0.0125054 -0.261255 0.564657" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.012" fromto="0.01 -0.5 0.294791 -0.0718352 -0.543004 0.455035" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.0069282" fromto="-0.0718352 -0.543004 0.455035 -0.107458 -0.494015 0.568321" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.107458 -0.494015 0.568321 -0.148903 -0.429671 0.632989" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="-0.107458 -0.494015 0.568321 -0.131147 -0.438166 0.630975" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.107458 -0.494015 0.568321 -0.179632 -0.448504 0.616352" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="-0.0718352 -0.543004 0.455035 -0.190568 -0.61791 0.492071" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.190568 -0.61791 0.492071 -0.253857 -0.699419 0.490143" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.190568 -0.61791 0.492071 -0.252568 -0.696233 0.494537" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="-0.0718352 -0.543004 0.455035 -0.182683 -0.517177 0.543101" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.182683 -0.517177 0.543101 -0.232742 -0.460304 0.613017" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.182683 -0.517177 0.543101 -0.229348 -0.451462 0.625095" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.294791 0.029735 -0.575471 0.434891" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="0.029735 -0.575471 0.434891 0.0013405 -0.658896 0.486203" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.0013405 -0.658896 0.486203 0.0181492 -0.734731 0.505136" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.0013405 -0.658896 0.486203 0.00937863 -0.729585 0.516373" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.029735 -0.575471 0.434891 0.110745 -0.584108 0.498089" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.110745 -0.584108 0.498089 0.168568 -0.561699 0.532071" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.110745 -0.584108 0.498089 0.168667 -0.566561 0.547462" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.029735 -0.575471 0.434891 0.0134907 -0.597091 0.545301" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.0134907 -0.597091 0.545301 -0.0291487 -0.596422 0.620499" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.0134907 -0.597091 0.545301 -0.0236651 -0.622828 0.603523" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.012" fromto="0.01 -0.5 0.294791 0.126194 -0.456038 0.549044" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00848528" fromto="0.126194 -0.456038 0.549044 0.207964 -0.482607 0.744974" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.207964 -0.482607 0.744974 0.316417 -0.503717 0.840318" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.207964 -0.482607 0.744974 0.265762 -0.527853 0.854852" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.207964 -0.482607 0.744974 0.302517 -0.414932 0.857384" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00848528" fromto="0.126194 -0.456038 0.549044 0.2849 -0.418608 0.67714" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="0.2849 -0.418608 0.67714 0.411268 -0.424404 0.729538" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="0.2849 -0.418608 0.67714 0.425279 -0.43594 0.734506" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.2849 -0.418608 0.67714 0.33218 -0.343499 0.767834" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.003" fromto="0.207964 -0.482607 0.744974 -0.0156376 -0.324503 0.650097" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0754122 0.0309106 0.001" pos="-0.215128 -0.762165 0.450067" quat="0.704446 0.403305 -0.017221 -0.583785" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.093652 0.0329562 0.001" pos="0.0404276 -0.768264 0.426699" quat="0.811475 -0.00596854 0.439012 -0.385669" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0551396 0.0189684 0.001" pos="-0.280202 -0.422923 0.577384" quat="0.340811 -0.213359 0.183814 0.89696" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0891786 0.0374235 0.001" pos="-0.0286709 -0.314266 0.628838" quat="0.168763 -0.501882 -0.249934 -0.810658" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0750661 0.027493 0.001" pos="0.0901102 -0.751507 0.499342" quat="0.961954 0.176198 0.0283104 -0.206873" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0965691 0.0403508 0.001" pos="-0.165647 -0.266007 0.424494" quat="0.0753724 -0.393944 -0.138685 0.90548" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0729977 0.0289191 0.001" pos="-0.0721178 -0.672471 0.621029" quat="0.435182 -0.2436 0.395832 -0.771098" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.109354 0.0420695 0.001" pos="-0.111531 -0.230783 0.508089" quat="0.27666 -0.050634 0.388892 0.877302" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0746121 0.0225373 0.001" pos="0.0552969 -0.32924 0.606558" quat="0.93536 0.323348 0.024499 0.141236" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0721704 0.0253427 0.001" pos="-0.292663 -0.506298 0.656524" quat="0.315149 -0.238712 -0.100251 -0.913043" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.119512 0.0469409 0.001" pos="-0.107323 -0.396645 0.707382" quat="0.0810531 -0.42553 0.0914984 -0.896651" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0471776 0.0209209 0.001" pos="0.073334 -0.733241 0.496009" quat="0.951834 -0.268359 0.0729988 -0.129102" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0439142 0.0186924 0.001" pos="-0.112201 -0.259042 0.544901" quat="0.437091 0.350008 -0.192044 0.805956" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.123243 0.0482979 0.001" pos="0.269615 -0.657157 0.527191" quat="0.935088 0.0070128 0.0672938 -0.347898" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0663592 0.0245373 0.001" pos="0.0922012 -0.747379 0.48936" quat="0.964742 -0.200167 0.109408 -0.131289" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.101359 0.0431038 0.001" pos="-0.251352 -0.760705 0.391264" quat="0.631727 0.334192 0.353211 -0.603721" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0684952 0.0230391 0.001" pos="0.0617828 -0.746962 0.442141" quat="0.861221 -0.227398 0.432731 -0.13904" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0882758 0.03753 0.001" pos="0.40915 -0.373859 0.642977" quat="0.829411 -0.384333 0.157278 0.37367" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0574147 0.022344 0.001" pos="-0.287797 -0.671888 0.445155" quat="-0.0563525 -0.355733 -0.166812 0.917852" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0781544 0.0274949 0.001" pos="0.283542 -0.264052 0.768473" quat="0.486846 -0.0438506 -0.0852379 0.868212" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0539681 0.0220721 0.001" pos="0.038708 -0.25066 0.605623" quat="0.88289 0.288914 -0.294057 0.224865" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0521433 0.0225285 0.001" pos="-0.293604 -0.660652 0.471469" quat="0.108668 -0.141775 0.297843 0.937753" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0974842 0.0396011 0.001" pos="0.222941 -0.481872 0.500037" quat="0.521463 -0.695877 -0.213984 0.445021" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0491516 0.016084 0.001" pos="0.0120182 -0.287798 0.627732" quat="0.248174 -0.484377 -0.332899 -0.770043" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0989798 0.0327312 0.001" pos="-0.211184 -0.80136 0.47904" quat="0.804297 0.157955 -0.0509187 -0.570582" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0413359 0.0174774 0.001" pos="0.300723 -0.539265 0.878226" quat="0.440608 -0.449731 -0.0430058 -0.77573" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.104862 0.0401639 0.001" pos="-0.0669445 -0.487459 0.609999" quat="0.527697 0.134585 0.14093 0.826778" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0602221 0.0209584 0.001" pos="-0.118206 -0.210481 0.434502" quat="0.502698 -0.417573 0.341895 0.675304" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0886439 0.0340687 0.001" pos="-0.216265 -0.504935 0.686439" quat="0.424461 -0.298198 -0.326403 -0.790172" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0440372 0.0192225 0.001" pos="-0.223523 -0.395485 0.60726" quat="0.740836 -0.0221252 0.184606 0.64544" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.104039 0.0345099 0.001" pos="0.464469 -0.326394 0.702654" quat="0.84691 -0.23276 -0.0214172 0.477606" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0422174 0.017859 0.001" pos="0.349805 -0.329171 0.711767" quat="0.763033 -0.451422 0.0375216 0.461075" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.102643 0.0328631 0.001" pos="0.0805325 -0.774142 0.419256" quat="0.860641 0.191656 0.333765 -0.333414" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0489153 0.0177846 0.001" pos="0.454002 -0.410733 0.684018" quat="0.907914 0.0999737 0.400329 0.0737129" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0429438 0.0153315 0.001" pos="0.258371 -0.379646 0.841374" quat="0.571983 0.0670777 -0.105276 0.810712" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.103242 0.0463681 0.001" pos="-0.247112 -0.387763 0.582196" quat="0.213651 -0.197651 0.128231 0.948074" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0985931 0.0391806 0.001" pos="0.350281 -0.433153 0.818298" quat="0.72137 -0.388856 -0.284011 -0.497749" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0755182 0.024496 0.001" pos="0.01856 -0.642415 0.68216" quat="0.856232 0.174351 -0.439966 -0.207121" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0623737 0.0248136 0.001" pos="-0.27846 -0.71651 0.552141" quat="0.375396 -0.342358 -0.246966 -0.825153" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.101493 0.0416174 0.001" pos="-0.0838842 -0.372896 0.70922" quat="0.153599 -0.493861 -0.0469172 -0.85458" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.116549 0.0382171 0.001" pos="-0.025462 -0.371809 0.664396" quat="0.888943 -0.322204 -0.243846 0.215647" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.119121 0.0409346 0.001" pos="-0.221127 -0.705809 0.375454" quat="0.612118 0.2869 0.43662 -0.593602" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.105125 0.0365789 0.001" pos="0.346561 -0.250604 0.699669" quat="0.744489 -0.196448 0.131323 0.624419" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0769027 0.0308603 0.001" pos="0.378161 -0.333435 0.684705" quat="0.824376 -0.442119 0.0724335 0.345959" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.103035 0.0367721 0.001" pos="-0.0380819 -0.418807 0.693667" quat="0.900715 0.261684 -0.276511 0.209226" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.111057 0.0386995 0.001" pos="-0.350052 -0.697856 0.559281" quat="0.0733983 -0.264535 -0.0606282 -0.959666" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0864302 0.0289896 0.001" pos="-0.0561195 -0.794837 0.482689" quat="0.309744 0.215433 -0.286129 -0.880782" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0534663 0.0162396 0.001" pos="-0.0128774 -0.68572 0.58776" quat="0.720733 0.0466782 -0.00931775 -0.691577" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0614691 0.0232524 0.001" pos="0.0114038 -0.744538 0.591338" quat="0.639995 -0.321944 -0.549895 -0.429388" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.047759 0.017709 0.001" pos="-0.126659 -0.218565 0.447117" quat="0.219103 -0.545192 0.0108339 0.8091" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0847445 0.0277869 0.001" pos="0.229394 -0.40353 0.909959" quat="0.11491 0.495627 0.0981151 0.855291" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0657588 0.0238035 0.001" pos="0.475116 -0.462733 0.676883" quat="0.899006 0.0184924 0.392878 -0.192598" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0623184 0.0266094 0.001" pos="0.360993 -0.487019 0.783148" quat="0.962397 0.0108003 0.258948 0.0813696" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0611357 0.0213764 0.001" pos="0.459703 -0.383569 0.687311" quat="0.766682 -0.479879 0.10258 0.413995" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0486633 0.0151558 0.001" pos="-0.155709 -0.42931 0.664181" quat="0.643188 0.415567 -0.333922 0.549645" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0839751 0.0363472 0.001" pos="-0.081551 -0.366449 0.593807" quat="0.836923 -0.134614 0.0381563 0.529134" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.101122 0.0439438 0.001" pos="-0.18008 -0.408097 0.525993" quat="0.33547 -0.299308 -0.128519 0.883944" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0837108 0.0359781 0.001" pos="-0.217685 -0.398897 0.538854" quat="0.667695 0.0460578 0.339766 0.660773" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0739196 0.0319856 0.001" pos="-0.0929941 -0.573753 0.564572" quat="0.0771773 -0.165384 -0.352689 0.91777" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.114939 0.0437736 0.001" pos="0.260288 -0.324667 0.769375" quat="0.702343 -0.200284 -0.0437989 0.681677" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0758888 0.0231883 0.001" pos="-0.182845 -0.488384 0.676226" quat="0.365473 -0.226315 -0.40409 -0.807417" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0674871 0.0259851 0.001" pos="-0.286243 -0.704499 0.418091" quat="0.21439 0.473402 0.217645 -0.826171" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0533994 0.0209229 0.001" pos="-0.105135 -0.206325 0.552583" quat="0.612452 0.331522 -0.229245 0.680031" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0844159 0.0335243 0.001" pos="-0.153314 -0.371168 0.566254" quat="0.593163 -0.0576156 0.328887 0.732579" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.10224 0.0442975 0.001" pos="0.046678 -0.658281 0.672936" quat="0.853794 -0.172578 -0.320139 -0.372511" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.107124 0.0401635 0.001" pos="0.224904 -0.641634 0.872138" quat="0.454764 -0.35484 0.400078 -0.71219" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0404393 0.0172968 0.001" pos="0.246309 -0.393129 0.840922" quat="0.512353 0.149064 -0.144543 0.833295" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0430574 0.015 0.001" pos="-0.257473 -0.683985 0.4425" quat="0.376655 0.385534 0.43201 -0.723092" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0973186 0.0417134 0.001" pos="-0.0423595 -0.404745 0.689572" quat="0.937225 0.118937 -0.260769 0.198655" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0547992 0.0188426 0.001" pos="0.347557 -0.448309 0.818663" quat="0.983576 0.0644365 0.092768 -0.140782" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.112778 0.0470942 0.001" pos="0.452154 -0.539425 0.718814" quat="0.816445 0.212663 -0.111694 -0.525087" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0450501 0.0172862 0.001" pos="-0.0303255 -0.366585 0.667455" quat="0.69754 -0.0786119 -0.63663 -0.319311" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0837309 0.0327913 0.001" pos="-0.0347585 -0.501774 0.625629" quat="0.631598 0.148738 -0.00310315 0.760888" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0771653 0.0293238 0.001" pos="-0.161374 -0.399964 0.646784" quat="0.912134 0.0591026 -0.169211 0.368627" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0704772 0.0273105 0.001" pos="0.352577 -0.374385 0.805343" quat="0.767819 -0.499013 0.0683334 0.395943" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0857063 0.027773 0.001" pos="-0.20183 -0.223035 0.483855" quat="0.117915 -0.0879231 0.0562178 0.987525" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0890631 0.0366588 0.001" pos="0.479261 -0.446539 0.653933" quat="0.870569 0.262305 0.348796 -0.227259" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.061328 0.0185145 0.001" pos="-0.168169 -0.438696 0.631739" quat="0.875656 -0.20054 -0.376818 0.225872" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0982327 0.0373408 0.001" pos="0.41381 -0.319927 0.699884" quat="0.787183 -0.547545 0.0421584 0.280641" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0710099 0.0239816 0.001" pos="-0.0802542 -0.65045 0.549077" quat="0.169005 0.251669 -0.235811 -0.923306" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.111518 0.0465679 0.001" pos="-0.0429318 -0.232652 0.554356" quat="0.659965 -0.100364 0.24521 0.703025" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0920399 0.0297271 0.001" pos="-0.169337 -0.442662 0.713292" quat="0.881325 0.0598743 -0.462159 0.078037" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0809292 0.0356317 0.001" pos="-0.187364 -0.511852 0.64753" quat="0.163368 -0.36019 0.162363 -0.903998" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0573576 0.0186437 0.001" pos="-0.314706 -0.679067 0.49131" quat="0.040786 -0.000542931 -0.152719 0.987428" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0692161 0.0294382 0.001" pos="0.0447973 -0.397377 0.654449" quat="0.94241 -0.0160806 -0.236554 -0.235897" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.100542 0.0408005 0.001" pos="0.0293539 -0.2586 0.563035" quat="0.86829 -0.0188917 0.231763 0.43818" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0875072 0.0277798 0.001" pos="0.413536 -0.422748 0.819248" quat="0.705659 0.344269 -0.530464 0.319581" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0990749 0.039851 0.001" pos="0.113134 -0.226301 0.50904" quat="0.917775 0.0379194 0.272857 0.286007" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.110261 0.0426252 0.001" pos="0.463903 -0.554038 0.750363" quat="0.801525 -0.108301 0.00049211 -0.588071" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0581947 0.0191338 0.001" pos="0.266986 -0.501297 0.883862" quat="0.0724066 -0.606859 -0.0537145 -0.78968" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.108505 0.0487434 0.001" pos="0.34406 -0.576028 0.746085" quat="0.897746 -0.0835832 0.260259 -0.345444" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0752387 0.0293808 0.001" pos="0.347186 -0.522115 0.823488" quat="0.976752 -0.189214 0.0986277 0.0206535" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0451402 0.0161179 0.001" pos="-0.143668 -0.254998 0.46569" quat="0.28435 -0.197406 0.531832 0.772872" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0525388 0.0177582 0.001" pos="0.00847189 -0.258509 0.487697" quat="0.730934 -0.180488 0.225209 0.618418" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0434992 0.015 0.001" pos="0.332424 -0.460155 0.840745" quat="0.943511 0.164704 -0.100085 -0.269523" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.046152 0.0174489 0.001" pos="0.287889 -0.31238 0.796286" quat="0.286096 0.236662 -0.045981 0.927376" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0900795 0.0316999 0.001" pos="0.185746 -0.597061 0.62616" quat="0.766324 0.137582 -0.620185 -0.0958652" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0490349 0.0179399 0.001" pos="-0.22085 -0.73585 0.460918" quat="0.602978 0.541296 -0.129503 -0.571529" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0928474 0.0351321 0.001" pos="-0.30846 -0.511749 0.646332" quat="0.188488 -0.223851 0.154706 -0.943626" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.103587 0.0461763 0.001" pos="-0.306138 -0.519886 0.672314" quat="0.359612 -0.126573 -0.413506 -0.826844" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.102728 0.0406305 0.001" pos="0.305763 -0.515369 0.898558" quat="0.809075 0.0648394 -0.458255 -0.362209" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0489785 0.0215763 0.001" pos="-0.309729 -0.70791 0.520134" quat="0.133576 -0.213323 -0.27075 -0.929164" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0880523 0.0349561 0.001" pos="-0.328465 -0.46559 0.613213" quat="0.0475441 0.0266471 0.0580561 -0.996824" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0538422 0.0212503 0.001" pos="0.237931 -0.589279 0.868692" quat="0.450655 -0.307855 0.309023 -0.778871" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.124082 0.05 0.001" pos="-0.194765 -0.498842 0.745371" quat="0.777164 0.00622365 -0.6037 -0.177547" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0762407 0.02857 0.001" pos="-0.0382692 -0.233335 0.45791" quat="0.8154 -0.340668 0.103832 0.456384" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0890874 0.0294414 0.001" pos="0.274526 -0.592836 0.791253" quat="0.728655 0.272123 -0.259732 -0.572321" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.120535 0.0446547 0.001" pos="0.422525 -0.547908 0.768498" quat="0.935139 0.130213 0.254124 -0.209716" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0851091 0.0359985 0.001" pos="-0.135161 -0.344724 0.632962" quat="0.563359 -0.130259 -0.514125 -0.633509" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0898632 0.0304788 0.001" pos="-0.0608554 -0.802416 0.518303" quat="0.3414 -0.0821139 0.0411007 -0.935422" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0694495 0.0222687 0.001" pos="-0.0671776 -0.283896 0.630613" quat="0.411406 0.177445 0.352536 0.821569" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.122941 0.05 0.001" pos="0.396103 -0.506754 0.886995" quat="0.898378 -0.236846 -0.0547255 -0.365824" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.102663 0.0427006 0.001" pos="-0.0588112 -0.347458 0.621829" quat="0.674619 -0.589218 -0.270556 0.35286" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.080179 0.0243757 0.001" pos="0.0156108 -0.701598 0.577504" quat="0.709233 0.307257 -0.29195 -0.563336" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0527291 0.0206871 0.001" pos="-0.166343 -0.244138 0.495442" quat="0.103811 -0.0748788 -0.204944 0.970368" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0745536 0.0327744 0.001" pos="-0.087078 -0.303063 0.62458" quat="0.350182 0.111483 0.0995738 0.924678" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0614439 0.0191811 0.001" pos="-0.0322337 -0.20307 0.51917" quat="0.60827 -0.0311325 0.455901 0.648993" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0531214 0.0186833 0.001" pos="0.0712094 -0.732351 0.51112" quat="0.985108 0.010471 -0.0263656 -0.169581" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.090929 0.0299582 0.001" pos="0.256172 -0.371532 0.821058" quat="-0.244323 0.411982 0.461656 0.746626" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0769661 0.0230986 0.001" pos="-0.172299 -0.200616 0.554428" quat="0.184139 0.335184 0.138144 0.913598" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0546728 0.0232022 0.001" pos="-0.0101535 -0.530248 0.599162" quat="0.676452 -0.0996597 -0.310974 0.660133" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0800426 0.0248856 0.001" pos="-0.0446826 -0.407744 0.695305" quat="0.576717 -0.201202 -0.506742 -0.608381" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.062982 0.0194505 0.001" pos="0.24579 -0.600823 0.849936" quat="0.603661 0.186993 -0.260276 -0.729989" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.056346 0.0209759 0.001" pos="-0.191715 -0.412168 0.56056" quat="0.346009 -0.412807 -0.107691 0.835626" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.058113 0.0232168 0.001" pos="-0.104784 -0.236975 0.435968" quat="0.577941 -0.350472 0.4152 0.608903" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0415934 0.015 0.001" pos="0.0760181 -0.257088 0.538997" quat="0.923741 0.0112018 0.259834 0.28118" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.060201 0.0222445 0.001" pos="-0.214191 -0.411367 0.602655" quat="0.141233 -0.192064 0.00712591 0.971141" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.061477 0.0209868 0.001" pos="0.284435 -0.346834 0.839072" quat="0.673534 0.00407507 0.0553404 0.737071" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0606948 0.022723 0.001" pos="0.362637 -0.452886 0.843385" quat="0.974736 0.0486138 0.0165182 -0.217381" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0711005 0.0234979 0.001" pos="-0.329852 -0.700851 0.532207" quat="-0.0518044 -0.220252 0.336737 -0.91401" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.099309 0.0414801 0.001" pos="0.358292 -0.492713 0.919881" quat="0.827916 0.241914 -0.414843 -0.28972" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0865435 0.0312705 0.001" pos="-0.0256059 -0.405549 0.718345" quat="0.597716 -0.304522 -0.358195 -0.649383" material="leaf"/>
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
    <body name="avocado" pos="-0.018225 -0.353377 0.552371" quat="0.996322 -0.0856923 0.000312524 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0223343 0.0223343 0.0227088" pos="0 0 -0.00801373" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0148526 0.0148526 0.0201839" pos="0 0 0.0105386" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0287225 0.000280554 0.00130708 0.052889" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000280554 0.00130708 0.052889 0.00112222 0.00522831 0.0770555" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00112222 0.00522831 0.0770555 0.00252499 0.0117637 0.101222" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0662074 0.0242187 0.528361" xyaxes="-0.992023 -0.12606 0 -0.0079361 0.0624529 0.998016" fovy="69.4"/>
  </worldbody>
</mujoco>
