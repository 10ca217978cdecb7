<mujoco model="hard-v2-025">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.26609" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.26609 0.0975389 -0.460116 0.509527" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0975389 -0.460116 0.509527 0.193828 -0.455087 0.65387" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.193828 -0.455087 0.65387 0.253268 -0.40788 0.710734" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.193828 -0.455087 0.65387 0.265866 -0.415255 0.715803" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.193828 -0.455087 0.65387 0.294575 -0.426018 0.713396" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0975389 -0.460116 0.509527 0.0923244 -0.347428 0.645731" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.012" fromto="0.01 -0.5 0.26609 -0.0467896 -0.519646 0.457982" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00848528" fromto="-0.0467896 -0.519646 0.457982 -0.0857247 -0.425187 0.561568" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.0857247 -0.425187 0.561568 -0.155245 -0.376486 0.618987" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.0857247 -0.425187 0.561568 -0.092875 -0.339779 0.604241" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.0857247 -0.425187 0.561568 -0.106267 -0.34134 0.603141" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00848528" fromto="-0.0467896 -0.519646 0.457982 -0.129822 -0.540958 0.555748" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="-0.129822 -0.540958 0.555748 -0.142638 -0.540113 0.64387" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.129822 -0.540958 0.555748 -0.161634 -0.517742 0.642705" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.129822 -0.540958 0.555748 -0.152753 -0.511173 0.644037" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.012" fromto="0.01 -0.5 0.26609 -0.0494362 -0.637689 0.45942" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="-0.0494362 -0.637689 0.45942 -0.173205 -0.650258 0.539811" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.173205 -0.650258 0.539811 -0.259908 -0.613929 0.56444" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.173205 -0.650258 0.539811 -0.240129 -0.674703 0.613081" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.173205 -0.650258 0.539811 -0.228583 -0.626125 0.606428" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="-0.0494362 -0.637689 0.45942 -0.182113 -0.66983 0.546382" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.182113 -0.66983 0.546382 -0.281518 -0.637593 0.603484" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.182113 -0.66983 0.546382 -0.27576 -0.641043 0.574393" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.182113 -0.66983 0.546382 -0.262796 -0.63617 0.63587" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.26609 0.119877 -0.598953 0.421792" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="0.119877 -0.598953 0.421792 0.234724 -0.5936 0.482372" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.234724 -0.5936 0.482372 0.309943 -0.634849 0.53881" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.234724 -0.5936 0.482372 0.302754 -0.60639 0.536683" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.234724 -0.5936 0.482372 0.29346 -0.540487 0.542436" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00848528" fromto="0.119877 -0.598953 0.421792 0.167503 -0.608869 0.550419" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.167503 -0.608869 0.550419 0.248395 -0.579055 0.611557" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.167503 -0.608869 0.550419 0.228626 -0.571324 0.621243" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.167503 -0.608869 0.550419 0.17878 -0.604763 0.651729" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.003" fromto="0.01 -0.5 0.26609 -0.0270048 -0.398863 0.706015" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.045177 0.0186095 0.001" pos="0.063016 -0.370192 0.693103" quat="0.234918 -0.44866 -0.029653 -0.861765" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.121106 0.05 0.001" pos="-0.298681 -0.512627 0.482321" quat="0.479447 -0.356644 0.0329686 0.801154" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0838842 0.0320417 0.001" pos="0.264727 -0.630602 0.694347" quat="0.508394 -0.569314 -0.110602 -0.636541" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.108523 0.0466156 0.001" pos="0.354965 -0.43153 0.639778" quat="0.93036 -0.266646 0.24754 0.0453143" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0845722 0.0282948 0.001" pos="0.259792 -0.644149 0.677209" quat="0.787789 -0.241097 -0.231049 -0.517568" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0890743 0.0365596 0.001" pos="0.345074 -0.59479 0.614676" quat="0.774118 -0.385626 -0.224688 -0.448942" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.093989 0.0323335 0.001" pos="-0.249728 -0.722675 0.684964" quat="0.327006 -0.58025 0.194471 -0.72011" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0497536 0.0216774 0.001" pos="0.230113 -0.569433 0.642816" quat="0.900198 -0.3171 -0.157854 0.253325" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0867383 0.0357243 0.001" pos="-0.173804 -0.586231 0.677639" quat="0.640541 0.573517 -0.172272 0.480736" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0554716 0.0242818 0.001" pos="-0.073405 -0.320657 0.542258" quat="0.554301 -0.558918 -0.0271011 0.616139" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.106608 0.0435426 0.001" pos="0.0595354 -0.600763 0.642781" quat="0.0551198 0.175121 -0.161422 0.969659" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0535777 0.0216438 0.001" pos="-0.0466918 -0.323591 0.602834" quat="0.856608 0.399042 0.0551207 0.322413" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0787841 0.0287603 0.001" pos="0.186051 -0.696515 0.612427" quat="0.664104 0.368896 -0.459149 -0.460504" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.117734 0.0477188 0.001" pos="-0.347576 -0.642897 0.553957" quat="0.0624034 0.181653 0.024882 -0.981065" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0810049 0.0272506 0.001" pos="-0.27669 -0.551231 0.572027" quat="0.462045 -0.170276 0.0493673 0.868955" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0766934 0.0264384 0.001" pos="0.338741 -0.471841 0.654771" quat="0.876737 0.353811 0.143448 -0.292528" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0753279 0.0248248 0.001" pos="0.344213 -0.458208 0.702539" quat="0.847611 0.463935 -0.0514881 -0.252325" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0898187 0.0334401 0.001" pos="-0.0789399 -0.464221 0.662217" quat="0.906994 -0.170018 -0.28132 0.263278" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0946811 0.0343369 0.001" pos="-0.150138 -0.298538 0.528324" quat="0.287445 -0.382539 -0.154031 0.864473" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0870445 0.030924 0.001" pos="0.230096 -0.487261 0.639716" quat="0.663555 0.129797 -0.119024 0.727105" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0953659 0.038266 0.001" pos="0.227334 -0.606534 0.706992" quat="0.643558 -0.258988 -0.603869 -0.392558" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.105625 0.0404973 0.001" pos="-0.104439 -0.650683 0.643397" quat="0.791244 -0.100243 -0.115638 -0.59204" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0440299 0.0177156 0.001" pos="-0.234365 -0.696486 0.604263" quat="0.52065 -0.196957 -0.384546 -0.73638" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.105781 0.0378573 0.001" pos="-0.194724 -0.608212 0.700433" quat="0.449144 -0.348042 0.0853735 -0.818442" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.110757 0.0479981 0.001" pos="-0.0901761 -0.32191 0.725199" quat="0.669419 0.337761 -0.531351 0.394285" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0852033 0.0349654 0.001" pos="-0.00752982 -0.287292 0.602824" quat="0.958575 -0.0836262 -0.0163381 0.271796" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0757859 0.0265204 0.001" pos="0.30485 -0.615675 0.57521" quat="0.832945 0.205757 -0.476805 -0.19111" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0489273 0.0160467 0.001" pos="-0.222774 -0.657138 0.672047" quat="0.795539 0.05341 -0.565587 0.210657" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.119237 0.0384867 0.001" pos="0.280309 -0.527658 0.77195" quat="0.659344 -0.484896 -0.116894 -0.562563" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0427986 0.0156888 0.001" pos="0.250979 -0.419359 0.635463" quat="0.906058 -0.130154 0.283129 0.286281" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.107224 0.0352171 0.001" pos="-0.0775662 -0.444211 0.692351" quat="0.871666 0.290007 -0.106405 0.380489" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.111333 0.0382668 0.001" pos="-0.227373 -0.414646 0.617227" quat="0.466325 -0.116551 -0.053947 0.875241" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0983072 0.0312663 0.001" pos="-0.273902 -0.531601 0.636211" quat="0.066532 0.0124903 0.249312 -0.966054" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.122293 0.05 0.001" pos="0.14395 -0.463644 0.687521" quat="0.617511 -0.54437 -0.224929 -0.521295" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0526363 0.0180605 0.001" pos="0.221304 -0.358536 0.739672" quat="0.533443 0.0738559 -0.341571 0.770268" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.075945 0.0334979 0.001" pos="0.359608 -0.408718 0.652221" quat="0.896859 0.230612 0.377333 0.00902954" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0423221 0.015 0.001" pos="0.294146 -0.414255 0.668108" quat="0.947031 -0.0654606 0.2908 0.11951" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.067073 0.0208115 0.001" pos="-0.340895 -0.635994 0.547971" quat="-0.0248685 -0.353066 -0.104981 0.929357" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0927086 0.0408627 0.001" pos="0.333821 -0.367718 0.64938" quat="0.863455 -0.295854 0.222052 0.342942" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0531066 0.0167287 0.001" pos="-0.297845 -0.642653 0.514561" quat="0.160527 -0.415373 0.256689 0.857792" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0409761 0.015 0.001" pos="-0.313813 -0.629394 0.561141" quat="0.199595 -0.326804 0.253977 0.888176" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.040985 0.0162731 0.001" pos="-0.290795 -0.662039 0.592911" quat="0.198802 -0.0892956 0.54134 0.812068" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0766595 0.0287266 0.001" pos="-0.296553 -0.677177 0.596394" quat="0.364551 -0.125201 -0.296074 -0.873938" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0809295 0.0263868 0.001" pos="-0.184965 -0.334879 0.657615" quat="0.00105728 0.299688 0.109021 0.947787" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.122825 0.05 0.001" pos="0.412102 -0.597108 0.524678" quat="0.982467 0.0659453 0.0131172 -0.173892" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0948148 0.0366204 0.001" pos="0.237841 -0.51534 0.651862" quat="0.877432 -0.0835632 -0.125562 0.455373" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.103549 0.0397676 0.001" pos="-0.0864467 -0.436628 0.685384" quat="0.837766 0.3395 -0.0424167 0.425545" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0696854 0.0281853 0.001" pos="0.296128 -0.457259 0.623887" quat="0.943728 -0.00570779 0.321614 -0.0768694" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.108618 0.0472392 0.001" pos="-0.0655635 -0.62781 0.676839" quat="0.8955 0.0595123 -0.222457 -0.380854" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.113849 0.0370377 0.001" pos="-0.211015 -0.293617 0.595409" quat="0.191196 -0.0607657 -0.168303 0.965104" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0567619 0.0246428 0.001" pos="0.211798 -0.360111 0.679541" quat="0.611067 0.192522 0.269941 0.718794" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0862985 0.0360909 0.001" pos="-0.199379 -0.626796 0.702801" quat="0.693427 0.478313 -0.374626 0.387338" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.11643 0.0412416 0.001" pos="-0.110084 -0.327576 0.727633" quat="0.805411 -0.00208762 -0.537532 0.249734" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0935161 0.0373557 0.001" pos="0.302031 -0.741243 0.534423" quat="0.653616 0.231014 -0.230035 -0.68301" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.118914 0.0439624 0.001" pos="-0.360172 -0.727872 0.642305" quat="0.369287 -0.00707144 -0.0472978 -0.928084" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.10971 0.0476322 0.001" pos="0.0898954 -0.679873 0.696569" quat="0.369012 -0.0863915 -0.280744 -0.881788" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.107351 0.0354449 0.001" pos="0.363641 -0.664254 0.45516" quat="0.907492 -0.150518 0.319233 -0.227798" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.114606 0.0393866 0.001" pos="0.318732 -0.327086 0.634522" quat="0.859594 -0.139459 0.268812 0.41157" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.062735 0.0223722 0.001" pos="-0.258727 -0.577835 0.591117" quat="0.612444 -0.209543 -0.473171 0.59759" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.102909 0.044042 0.001" pos="-0.301356 -0.593514 0.672919" quat="0.317535 0.47266 -0.324306 0.755374" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0876973 0.0366614 0.001" pos="-0.301468 -0.605243 0.476552" quat="0.168772 -0.433872 0.162767 0.86993" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.118812 0.042098 0.001" pos="-0.297313 -0.520754 0.560832" quat="0.493061 0.00859526 0.359348 0.792266" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0492168 0.0215843 0.001" pos="-0.298591 -0.686563 0.653278" quat="0.4698 0.0242606 -0.330758 -0.818106" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.10686 0.0373727 0.001" pos="0.0954452 -0.523657 0.687406" quat="0.38858 0.0865333 -0.18618 0.898251" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.12163 0.0435783 0.001" pos="-0.31257 -0.532704 0.5527" quat="0.437759 -0.0318757 0.390209 0.809375" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0488213 0.0209297 0.001" pos="0.278591 -0.360412 0.676401" quat="0.707112 -0.445408 0.0351601 0.548059" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0523571 0.0164593 0.001" pos="-0.113042 -0.458857 0.647779" quat="0.849791 -0.243601 -0.212317 0.416457" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0904095 0.0293957 0.001" pos="-0.318213 -0.593809 0.493432" quat="0.33646 -0.389668 0.13018 0.847353" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0822534 0.0342167 0.001" pos="0.306207 -0.42854 0.633954" quat="0.962409 0.124456 0.241406 -0.0016669" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0882004 0.039131 0.001" pos="-0.136612 -0.415603 0.619209" quat="0.725104 -0.162404 -0.119902 0.658386" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.089474 0.0365776 0.001" pos="0.277497 -0.714641 0.592056" quat="0.610037 0.0208324 -0.473677 -0.634863" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0965532 0.0351513 0.001" pos="0.194824 -0.380587 0.789983" quat="0.429775 0.357607 -0.37874 0.737541" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.101747 0.0361634 0.001" pos="-0.171379 -0.429407 0.667282" quat="0.61393 -0.00104723 -0.164638 0.772" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0610219 0.0196305 0.001" pos="-0.287792 -0.562683 0.61482" quat="0.668707 -0.107517 -0.224153 0.700732" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0769129 0.0338429 0.001" pos="0.305816 -0.621191 0.622947" quat="0.891973 -0.352553 0.094979 -0.266588" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.121745 0.0431103 0.001" pos="-0.3642 -0.740967 0.637786" quat="0.423188 0.13634 -0.529204 -0.72268" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0643978 0.0242063 0.001" pos="-0.0631578 -0.534782 0.628961" quat="0.952404 -0.226257 -0.20403 -0.0102999" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0476619 0.0206292 0.001" pos="0.184909 -0.543884 0.657526" quat="0.702242 0.247467 0.0967552 0.660496" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.103841 0.043229 0.001" pos="-0.338831 -0.649901 0.487046" quat="0.299706 0.224116 0.45638 -0.807258" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0888684 0.0288831 0.001" pos="-0.15626 -0.275516 0.594643" quat="0.703342 0.0205493 0.186641 0.685604" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0555456 0.0181647 0.001" pos="-0.240393 -0.573619 0.633531" quat="0.4969 0.554273 0.397901 0.536234" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0834337 0.0369455 0.001" pos="-0.303743 -0.587318 0.564976" quat="0.341725 -0.22469 0.0497726 0.911187" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0515747 0.0163615 0.001" pos="-0.102083 -0.589403 0.652631" quat="0.870765 -0.174944 -0.110281 -0.446096" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0942855 0.0354233 0.001" pos="0.231445 -0.510437 0.668231" quat="0.858341 -0.0648346 -0.125224 0.493322" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0577008 0.0231646 0.001" pos="0.336217 -0.482686 0.731837" quat="0.836769 -0.293616 0.010559 -0.462056" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.105876 0.0384697 0.001" pos="-0.199979 -0.333445 0.574639" quat="0.195887 -0.0645648 -0.13391 0.969292" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0541441 0.0168125 0.001" pos="0.295147 -0.382476 0.664863" quat="0.852618 0.340187 0.383982 0.0993662" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.112247 0.0432623 0.001" pos="0.120853 -0.495751 0.645362" quat="0.492023 -0.218006 -0.547627 0.640696" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0477734 0.0189897 0.001" pos="0.27143 -0.573071 0.581884" quat="0.392547 -0.584089 -0.26341 -0.65982" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0419542 0.0164691 0.001" pos="-0.252821 -0.718116 0.582369" quat="0.525099 0.00318784 0.273311 -0.805954" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.110908 0.0401832 0.001" pos="-0.344238 -0.67799 0.632537" quat="0.110817 -0.390933 0.420846 -0.811036" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0453611 0.0170818 0.001" pos="-0.0531616 -0.329402 0.59329" quat="0.938322 -0.0793496 -0.0557411 0.331887" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0813959 0.0272376 0.001" pos="0.31046 -0.548007 0.575948" quat="0.957081 -0.0920168 0.231191 0.148594" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0823877 0.0312796 0.001" pos="0.344834 -0.432169 0.688148" quat="0.894719 0.41181 0.0540102 -0.164235" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0729045 0.0277637 0.001" pos="0.366418 -0.549413 0.516004" quat="0.928371 -0.01578 0.120734 0.351143" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0970695 0.0426077 0.001" pos="0.346477 -0.410979 0.654018" quat="0.963041 -0.141541 0.224754 0.0447558" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0572537 0.0231944 0.001" pos="-0.172767 -0.420799 0.664988" quat="0.224154 -0.500073 0.133177 -0.8258" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.116427 0.0441609 0.001" pos="-0.208897 -0.499417 0.632358" quat="0.753309 0.0548226 -0.0907621 0.649062" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.116661 0.05 0.001" pos="0.0678179 -0.419985 0.744621" quat="0.627703 -0.103017 -0.61876 -0.460991" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0731018 0.0221253 0.001" pos="-0.22559 -0.389836 0.573096" quat="0.115023 0.201719 0.312369 -0.921143" material="leaf"/>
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
    <geom name="spare_172" type="sphere" size="0.001" pos="222 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_173" type="sphere" size="0.001" pos="223 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_174" type="sphere" size="0.001" pos="224 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_175" type="sphere" size="0.001" pos="225 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_176" type="sphere" size="0.001" pos="226 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_177" type="sphere" size="0.001" pos="227 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_178" type="sphere" size="0.001" pos="228 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_179" type="sphere" size="0.001" pos="229 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_180" type="sphere" size="0.001" pos="230 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_181" type="sphere" size="0.001" pos="231 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_182" type="sphere" size="0.001" pos="232 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_183" type="sphere" size="0.001" pos="233 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_184" type="sphere" size="0.001" pos="234 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_185" type="sphere" size="0.001" pos="235 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_186" type="sphere" size="0.001" pos="236 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="-0.0145252 -0.384994 0.580896" quat="0.990975 0.0773574 -0.109476 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0190143 0.0190143 0.0265668" pos="0 0 -0.0035717" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0161204 0.0161204 0.0254414" pos="0 0 0.00469703" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0281385 0.00168913 0.000632344 0.0605777" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00168913 0.000632344 0.0605777 0.00675653 0.00252938 0.0930169" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00675653 0.00252938 0.0930169 0.0152022 0.0056911 0.125456" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.00821967 -0.0906098 0.60783" xyaxes="-0.999689 -0.024924 0 0.00199177 -0.079889 0.996802" fovy="69.4"/>
  </worldbody>
</mujoco>
