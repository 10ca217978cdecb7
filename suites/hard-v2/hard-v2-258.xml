<mujoco model="hard-v2-258">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.323349" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.323349 0.0150918 -0.602116 0.500703" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0150918 -0.602116 0.500703 0.0420351 -0.717911 0.531773" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.0420351 -0.717911 0.531773 0.0223755 -0.786605 0.573633" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.0420351 -0.717911 0.531773 0.0919302 -0.76467 0.572064" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.0420351 -0.717911 0.531773 0.0770544 -0.805711 0.519275" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.0150918 -0.602116 0.500703 -0.0165529 -0.636191 0.624673" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0165529 -0.636191 0.624673 -0.00832827 -0.654365 0.705777" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.0165529 -0.636191 0.624673 -0.067397 -0.642512 0.69304" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0150918 -0.602116 0.500703 -0.0460261 -0.647712 0.620679" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.0460261 -0.647712 0.620679 -0.0541324 -0.711485 0.692449" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.0460261 -0.647712 0.620679 -0.0697995 -0.63035 0.72764" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.323349 0.057524 -0.517772 0.473449" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.057524 -0.517772 0.473449 0.0568912 -0.478634 0.565957" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="0.0568912 -0.478634 0.565957 0.0355313 -0.430811 0.612735" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.0568912 -0.478634 0.565957 0.0417496 -0.43512 0.612246" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00848528" fromto="0.057524 -0.517772 0.473449 0.0574188 -0.462865 0.569135" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.006" fromto="0.0574188 -0.462865 0.569135 0.0599393 -0.389216 0.613719" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="0.0574188 -0.462865 0.569135 0.0716269 -0.448968 0.638572" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.012" fromto="0.01 -0.5 0.323349 0.0183653 -0.445077 0.612324" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="0.0183653 -0.445077 0.612324 0.12076 -0.377563 0.765886" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.12076 -0.377563 0.765886 0.201189 -0.340092 0.827508" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.12076 -0.377563 0.765886 0.132289 -0.322659 0.823332" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.12076 -0.377563 0.765886 0.143822 -0.323596 0.821529" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="0.0183653 -0.445077 0.612324 0.0296276 -0.290121 0.755852" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.0296276 -0.290121 0.755852 0.0302421 -0.286564 0.76741" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.0183653 -0.445077 0.612324 -0.0700089 -0.402514 0.784852" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.0700089 -0.402514 0.784852 -0.0688897 -0.345208 0.867071" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.0700089 -0.402514 0.784852 -0.103185 -0.34638 0.862104" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.323349 -0.0557623 -0.560913 0.523183" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="-0.0557623 -0.560913 0.523183 -0.183922 -0.620748 0.595188" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.183922 -0.620748 0.595188 -0.275895 -0.6516 0.597025" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.183922 -0.620748 0.595188 -0.262256 -0.616867 0.675776" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="-0.183922 -0.620748 0.595188 -0.235018 -0.633702 0.682163" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="-0.0557623 -0.560913 0.523183 -0.0985553 -0.64472 0.650474" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="-0.0985553 -0.64472 0.650474 -0.118578 -0.744815 0.71357" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="-0.0985553 -0.64472 0.650474 -0.124591 -0.655709 0.766756" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="-0.0557623 -0.560913 0.523183 -0.0902155 -0.657528 0.6604" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.0902155 -0.657528 0.6604 -0.149121 -0.713406 0.727855" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="-0.0902155 -0.657528 0.6604 -0.0692002 -0.692957 0.7691" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.003" fromto="-0.0285852 -0.422465 0.703983 -0.00538391 -0.372155 0.703456" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.10714 0.0375438 0.001" pos="-0.0847702 -0.787463 0.800606" quat="0.863825 -0.131286 -0.284848 -0.394248" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0482767 0.0156232 0.001" pos="0.205852 -0.365183 0.883665" quat="0.744907 -0.0497257 -0.597228 -0.293188" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.109873 0.0411145 0.001" pos="-0.0139501 -0.774826 0.689136" quat="0.685558 0.123881 -0.142711 -0.703063" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0664983 0.0207762 0.001" pos="0.176094 -0.376717 0.862331" quat="0.86753 0.0256968 -0.448607 -0.21327" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0401295 0.0153622 0.001" pos="-0.146198 -0.727381 0.667249" quat="0.459088 0.262814 0.0995315 -0.84277" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0443088 0.0173163 0.001" pos="0.12326 -0.280782 0.785656" quat="0.657045 -0.106462 0.222679 0.712301" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0557056 0.0185694 0.001" pos="-0.00988766 -0.71464 0.740716" quat="0.900782 0.376279 -0.0572338 -0.209119" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0415699 0.015 0.001" pos="-0.147637 -0.367126 0.831802" quat="0.00926115 0.0171784 0.344027 -0.938757" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0824998 0.025653 0.001" pos="0.0497065 -0.310313 0.869098" quat="0.171524 0.228092 -0.302894 0.90929" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0931934 0.0346415 0.001" pos="-0.0735528 -0.728529 0.772945" quat="0.645449 -0.257001 -0.0383956 -0.718242" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0919826 0.0303489 0.001" pos="0.0787851 -0.55366 0.637033" quat="0.745815 -0.149817 -0.160395 -0.628958" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0907524 0.0276756 0.001" pos="-0.133747 -0.308271 0.761531" quat="0.383186 -0.307943 -0.141376 0.859274" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.113531 0.0446466 0.001" pos="-0.105185 -0.780188 0.792227" quat="0.741168 -0.161744 0.00848314 -0.651488" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0866256 0.0263996 0.001" pos="0.0568 -0.89042 0.566577" quat="0.594339 -0.232347 -0.0884499 -0.764822" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0971396 0.0388968 0.001" pos="-0.271098 -0.71959 0.654472" quat="0.522023 0.167317 -0.66267 -0.510259" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.114437 0.0457896 0.001" pos="0.12609 -0.85274 0.600331" quat="0.941712 0.0720809 -0.151332 -0.291687" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0657541 0.0248244 0.001" pos="-0.163573 -0.677043 0.677716" quat="0.826515 0.267195 -0.431977 -0.242645" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0827522 0.0313923 0.001" pos="-0.11244 -0.779492 0.655965" quat="0.444566 0.0488143 0.292395 -0.845271" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.119382 0.05 0.001" pos="0.151308 -0.82607 0.409137" quat="0.844973 0.249597 0.421701 -0.214217" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0406948 0.0152751 0.001" pos="-0.0548451 -0.693316 0.666124" quat="0.611859 0.120782 -0.243375 -0.742839" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0788135 0.02768 0.001" pos="0.245899 -0.363813 0.751686" quat="0.952798 -0.127933 0.275294 -0.00482425" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0951026 0.0406937 0.001" pos="0.0423459 -0.900334 0.559439" quat="0.585005 0.065661 -0.38879 -0.708731" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0959158 0.0298035 0.001" pos="-0.0376107 -0.245031 0.831176" quat="0.761295 0.247856 0.366795 0.47377" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.104626 0.0444188 0.001" pos="0.0414477 -0.65973 0.763303" quat="0.983821 -0.120375 -0.0918177 0.0957938" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0409502 0.015 0.001" pos="0.0410543 -0.806651 0.526778" quat="0.77294 0.0858801 0.309847 -0.546977" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0845032 0.0333335 0.001" pos="-0.208674 -0.672501 0.724167" quat="0.649831 -0.436306 -0.235242 -0.57621" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.089005 0.0275958 0.001" pos="0.145456 -0.379715 0.665228" quat="0.954912 -0.0232394 -0.284955 0.080024" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0749474 0.0325831 0.001" pos="0.0178104 -0.845121 0.482705" quat="0.432063 0.193094 0.124786 -0.872046" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.11934 0.05 0.001" pos="0.0108504 -0.787328 0.706437" quat="0.752685 -0.0696204 0.0570578 -0.652199" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.120247 0.0390637 0.001" pos="0.0590565 -0.355314 0.827882" quat="0.987635 -0.0274117 -0.09225 0.123756" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.116119 0.0435085 0.001" pos="-0.212622 -0.807779 0.651643" quat="0.365701 0.0564358 0.485061 -0.792334" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0475803 0.0202111 0.001" pos="0.0769949 -0.321389 0.842726" quat="0.118879 0.25024 -0.062154 0.958846" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.106235 0.0340017 0.001" pos="0.0188355 -0.323559 0.832318" quat="0.195796 0.159559 -0.230243 0.939783" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0545484 0.0196373 0.001" pos="-0.0875812 -0.395524 0.903447" quat="0.408955 -0.447581 -0.131637 -0.784282" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0563131 0.023533 0.001" pos="0.144381 -0.779944 0.527624" quat="0.937246 0.0511901 0.313089 -0.144656" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0762043 0.0281212 0.001" pos="-0.0274123 -0.463129 0.66469" quat="0.311202 -0.1549 -0.543582 -0.763989" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0472935 0.0180514 0.001" pos="-0.127654 -0.329757 0.8753" quat="0.16721 0.0263563 -0.394804 0.903037" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0478053 0.0208147 0.001" pos="0.0961104 -0.505401 0.631661" quat="0.856642 -0.0827625 -0.149875 -0.486674" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.104357 0.034423 0.001" pos="0.0923969 -0.784617 0.653549" quat="0.862485 -0.114472 -0.451661 -0.19753" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0517159 0.0222623 0.001" pos="-0.175241 -0.742809 0.68684" quat="0.152318 0.121148 -0.220172 -0.955849" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0835813 0.0341572 0.001" pos="-0.12832 -0.769013 0.770642" quat="0.456014 0.0494603 -0.226573 -0.859226" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.110829 0.0339515 0.001" pos="-0.108107 -0.774167 0.728551" quat="0.6906 -0.189748 0.0706254 -0.694319" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0735537 0.0224116 0.001" pos="-0.102745 -0.75245 0.6345" quat="0.29431 0.348892 -0.366227 -0.810884" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0489951 0.0212558 0.001" pos="-0.135357 -0.730796 0.768103" quat="-0.0262702 0.593349 0.0839657 0.800123" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.117016 0.0366349 0.001" pos="0.0566871 -0.73261 0.76621" quat="0.987382 -0.0431552 0.0177004 -0.151328" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.108003 0.0363283 0.001" pos="0.0245566 -0.54333 0.731174" quat="0.798409 -0.0890401 -0.329265 0.496185" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.105905 0.0413942 0.001" pos="0.0247325 -0.852895 0.430612" quat="0.471074 0.302532 0.306576 -0.769789" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0746616 0.0318829 0.001" pos="-0.192249 -0.783008 0.681935" quat="0.0699097 0.286054 -0.607149 -0.738008" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0855391 0.0317405 0.001" pos="0.0140464 -0.679737 0.749038" quat="0.88499 0.21487 -0.370671 0.182278" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.107322 0.0392036 0.001" pos="0.0722559 -0.337825 0.911009" quat="-0.0344718 -0.478747 0.0724198 -0.874282" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0469016 0.0167213 0.001" pos="0.0874344 -0.322595 0.865991" quat="0.0885352 0.360353 -0.220195 0.90212" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0814867 0.0282659 0.001" pos="-0.098324 -0.784273 0.765762" quat="0.743247 -0.446936 0.0178219 -0.497508" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0697277 0.0224176 0.001" pos="-0.140461 -0.732956 0.764756" quat="0.247193 -0.217728 0.288105 -0.899158" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.05336 0.0188053 0.001" pos="-0.0608778 -0.673501 0.771374" quat="0.896317 -0.34807 -0.156755 -0.225592" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.105532 0.0318193 0.001" pos="-0.318953 -0.682677 0.488821" quat="0.145656 0.547875 -0.0163411 -0.82362" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0507744 0.0197191 0.001" pos="0.154085 -0.389626 0.834208" quat="0.790517 0.287671 -0.537825 -0.055438" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.047366 0.0209053 0.001" pos="0.117084 -0.387337 0.617198" quat="0.974871 0.111718 -0.0949776 0.167703" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.121839 0.0376836 0.001" pos="-0.0246991 -0.566444 0.771792" quat="0.856609 -0.285988 -0.358268 0.236803" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.122138 0.0369235 0.001" pos="-0.259418 -0.5095 0.734313" quat="0.636266 0.0689337 -0.223056 0.735296" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.118017 0.0393779 0.001" pos="-0.0150081 -0.329921 0.542304" quat="0.494844 -0.255256 0.110326 0.823287" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0662924 0.0277015 0.001" pos="0.185955 -0.282137 0.774929" quat="0.783559 -0.105082 0.118299 0.600832" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.122695 0.0435262 0.001" pos="0.120028 -0.323706 0.591771" quat="0.774822 -0.428834 -0.147766 0.440361" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0901263 0.0404404 0.001" pos="-0.151175 -0.556711 0.732562" quat="0.5506 -0.0709004 -0.333051 0.762161" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.102817 0.0326335 0.001" pos="0.0810161 -0.893598 0.588528" quat="0.636474 -0.353858 -0.0754837 -0.681166" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0647629 0.0206109 0.001" pos="-0.0567385 -0.795016 0.709345" quat="0.835689 -0.435051 0.179166 -0.28329" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0404153 0.015 0.001" pos="0.00026043 -0.789261 0.522594" quat="0.398302 0.255008 0.195688 -0.859088" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0665076 0.0213117 0.001" pos="0.0475411 -0.406188 0.683885" quat="-0.184117 0.627439 0.216112 0.725063" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0569519 0.0225115 0.001" pos="-0.261831 -0.553434 0.641767" quat="0.493151 0.206149 0.34796 0.770213" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.108803 0.0338557 0.001" pos="-0.017066 -0.376208 0.931607" quat="0.815796 -0.36093 -0.39719 -0.215516" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0578215 0.0202149 0.001" pos="0.150789 -0.729414 0.590263" quat="0.958914 -0.0714688 -0.163981 0.220196" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.074444 0.0258054 0.001" pos="0.0104709 -0.735837 0.681534" quat="0.767252 0.173503 -0.135548 -0.602368" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0675569 0.0261729 0.001" pos="-0.0563535 -0.790319 0.695422" quat="0.912986 -0.178179 0.146169 -0.336665" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.115661 0.0488797 0.001" pos="-0.0949202 -0.509707 0.696931" quat="0.585118 -0.177654 -0.256672 0.748462" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0910186 0.0387301 0.001" pos="-0.11633 -0.552312 0.686272" quat="0.47989 0.00742108 -0.0288568 0.876823" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0636176 0.0267241 0.001" pos="-0.0197218 -0.573103 0.678222" quat="0.850857 0.0083469 -0.125113 0.510216" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.10533 0.0376354 0.001" pos="0.0965887 -0.339141 0.931104" quat="0.177525 -0.521747 -0.155159 -0.819872" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0614097 0.0204072 0.001" pos="-0.0376961 -0.422953 0.599367" quat="0.0803996 -0.0585759 0.0670495 0.992778" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0741656 0.0229124 0.001" pos="-0.310731 -0.662365 0.516078" quat="0.0204198 0.54689 -0.0824401 -0.832885" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0604265 0.0201575 0.001" pos="0.134834 -0.421937 0.611848" quat="0.869341 0.44369 0.110504 0.187548" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0980411 0.0381759 0.001" pos="0.187073 -0.830613 0.511921" quat="0.872639 0.474482 -0.0241972 -0.113064" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.094479 0.0295144 0.001" pos="0.0280951 -0.675842 0.740105" quat="0.918374 0.134791 -0.355469 0.109832" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0878039 0.0287238 0.001" pos="0.214257 -0.344312 0.881479" quat="0.916944 -0.240567 -0.260372 -0.183161" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0742722 0.0237693 0.001" pos="0.0213985 -0.755739 0.69022" quat="0.956031 -0.0782849 0.00921365 -0.282472" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0742685 0.0314954 0.001" pos="-0.319758 -0.587191 0.579042" quat="0.343377 -0.0946053 0.0285986 0.933983" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0972528 0.0430869 0.001" pos="-0.0423907 -0.757648 0.647372" quat="0.067093 0.424096 -0.0621664 0.900987" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0719333 0.0255668 0.001" pos="-0.0256911 -0.776355 0.647352" quat="0.655297 0.475532 -0.128358 -0.572695" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0423089 0.015 0.001" pos="-0.286773 -0.618106 0.666082" quat="0.120107 -0.124956 -0.110944 0.978597" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0954407 0.0408837 0.001" pos="-0.037977 -0.756714 0.69203" quat="0.534347 -0.298793 0.347034 -0.710467" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0674209 0.0214752 0.001" pos="-0.0921057 -0.568509 0.682666" quat="0.508361 0.081483 0.0361513 0.856518" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0586429 0.0202498 0.001" pos="0.0823032 -0.37393 0.612337" quat="0.875038 -0.227742 -0.104688 0.414104" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0487942 0.0172802 0.001" pos="-0.0335151 -0.770004 0.566242" quat="0.0684756 -0.0503122 -0.129895 -0.98788" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0814888 0.0344849 0.001" pos="0.256205 -0.350782 0.754441" quat="0.955443 0.0420768 0.292061 -0.00766636" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.07309 0.0305937 0.001" pos="0.121674 -0.37655 0.63529" quat="0.778499 -0.421908 -0.202688 0.418152" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.068545 0.0281587 0.001" pos="-0.114966 -0.737186 0.782526" quat="0.695951 -0.270661 0.118888 -0.654416" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0434909 0.0171778 0.001" pos="-0.28683 -0.662698 0.655529" quat="0.430743 0.0775325 0.00500662 -0.899124" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.123896 0.0426947 0.001" pos="-0.162959 -0.24737 0.841579" quat="0.380999 -0.127804 -0.0889658 0.911368" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.112325 0.0342557 0.001" pos="-0.0194086 -0.617783 0.825466" quat="0.934108 -0.192495 -0.283733 0.0994161" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.090381 0.0311299 0.001" pos="0.279668 -0.405901 0.817095" quat="0.928167 -0.193998 0.0945035 -0.303215" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.115126 0.0367606 0.001" pos="-0.0200829 -0.396354 0.703129" quat="0.237707 0.372555 -0.375309 0.814765" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.115461 0.0421599 0.001" pos="-0.0566477 -0.763087 0.73971" quat="0.72553 -0.0978398 -0.167174 -0.660369" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0573991 0.0225209 0.001" pos="-0.0686667 -0.614837 0.776572" quat="0.90522 0.166183 -0.207336 0.331619" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0443474 0.0195876 0.001" pos="-0.135802 -0.766906 0.664317" quat="0.367406 0.433358 -0.108123 -0.815796" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0447367 0.016565 0.001" pos="-0.272232 -0.660841 0.646074" quat="0.245221 0.171224 -0.117066 -0.947019" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0979881 0.0352104 0.001" pos="0.00623667 -0.689467 0.786716" quat="0.913359 0.0474813 -0.300302 -0.270813" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.118974 0.0426013 0.001" pos="0.086105 -0.732848 0.658032" quat="0.928419 -0.0968972 0.0282911 -0.35756" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.076962 0.0298408 0.001" pos="-0.0423598 -0.787256 0.742665" quat="0.896297 -0.333244 -0.0709618 -0.283838" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.112427 0.05 0.001" pos="0.15124 -0.385496 0.695386" quat="0.773446 -0.511204 -0.340328 -0.156936" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0648274 0.0213355 0.001" pos="-0.0366841 -0.445546 0.597107" quat="0.0131323 0.00761997 0.11751 0.992956" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.102628 0.0312787 0.001" pos="-0.0753221 -0.830876 0.649457" quat="0.79643 0.211917 0.180942 -0.536703" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0449496 0.016475 0.001" pos="-0.084379 -0.366164 0.915479" quat="0.750211 -0.306643 -0.431408 -0.396284" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0848619 0.0349072 0.001" pos="0.125125 -0.240794 0.774046" quat="0.584418 -0.284316 -0.0287122 0.759471" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.05197 0.0190902 0.001" pos="-0.0589214 -0.699337 0.704582" quat="0.702835 -0.0421386 -0.262603 -0.659763" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.111656 0.0415092 0.001" pos="0.250962 -0.36487 0.862403" quat="0.968949 0.0365971 -0.213944 -0.118434" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0895713 0.0342372 0.001" pos="0.0331168 -0.35302 0.65426" quat="0.561305 -0.0283536 -0.174477 0.808512" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0418487 0.0184782 0.001" pos="-0.0289274 -0.373415 0.888606" quat="0.881476 0.276039 -0.377881 -0.0633142" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0558388 0.0207211 0.001" pos="0.0188538 -0.592681 0.71666" quat="0.821508 -0.173837 -0.341706 0.422069" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0484951 0.0163409 0.001" pos="-0.294955 -0.633276 0.624809" quat="0.214176 0.151833 0.42652 -0.865538" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0871294 0.036031 0.001" pos="0.0800454 -0.610118 0.70264" quat="0.964131 0.132243 -0.102924 0.205841" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.10066 0.0395788 0.001" pos="-0.237705 -0.511478 0.683812" quat="0.678053 0.0196471 -0.252745 0.689911" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0729986 0.031893 0.001" pos="-0.276549 -0.595116 0.538472" quat="0.435231 -0.036818 0.702889 0.561396" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0427741 0.0171043 0.001" pos="-0.0145078 -0.35805 0.836495" quat="0.944214 0.289538 -0.0412693 0.151411" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0458102 0.015 0.001" pos="-0.269268 -0.559858 0.695743" quat="0.650381 -0.139114 -0.388802 0.637562" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0784372 0.0331178 0.001" pos="-0.0323676 -0.297017 0.897863" quat="0.932339 0.0984924 -0.173376 0.301637" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.045288 0.015 0.001" pos="-0.052623 -0.321106 0.868884" quat="0.856271 -0.372578 -0.287178 0.213339" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0568472 0.0181875 0.001" pos="-0.102576 -0.755083 0.752193" quat="0.866253 -0.0936659 -0.234507 -0.431091" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.116138 0.0481842 0.001" pos="0.148841 -0.836642 0.591322" quat="0.910835 0.0736519 -0.299718 -0.274087" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.106539 0.037209 0.001" pos="0.251008 -0.308274 0.834987" quat="0.983528 0.153975 -0.0494955 0.0807083" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0788539 0.0351783 0.001" pos="-0.0464622 -0.688721 0.806938" quat="0.946004 -0.145955 -0.193012 -0.215685" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.12371 -0.321391 0.3" quat="0.929034 0 0 -0.369993" material="board"/>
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
    <body name="avocado" pos="-0.0137098 -0.361391 0.594239" quat="0.993793 0.110341 0.014179 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.020213 0.020213 0.0177208" pos="0 0 -0.00666219" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0131203 0.0131203 0.0156218" pos="0 0 0.00876124" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.022383 0.000578989 0.00149744 0.0512915" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000578989 0.00149744 0.0512915 0.00231596 0.00598977 0.0801999" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00231596 0.00598977 0.0801999 0.0052109 0.013477 0.109108" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0200111 -0.0613731 0.555196" xyaxes="-0.981258 0.192701 0 0.0197945 0.100796 0.99471" fovy="69.4"/>
  </worldbody>
</mujoco>
