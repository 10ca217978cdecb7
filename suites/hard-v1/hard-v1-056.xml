<mujoco model="hard-v1-056">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.275675" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.275675 -0.0716125 -0.463037 0.528087" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0716125 -0.463037 0.528087 -0.151127 -0.346829 0.641884" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.0069282" fromto="-0.0716125 -0.463037 0.528087 -0.167186 -0.475185 0.688853" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.167186 -0.475185 0.688853 -0.225857 -0.411815 0.778079" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.167186 -0.475185 0.688853 -0.244388 -0.412303 0.776487" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="-0.167186 -0.475185 0.688853 -0.168659 -0.469488 0.811945" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.0069282" fromto="-0.0716125 -0.463037 0.528087 -0.0692975 -0.410661 0.695658" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.0692975 -0.410661 0.695658 -0.114471 -0.383176 0.782178" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.0692975 -0.410661 0.695658 -0.0977579 -0.40187 0.822143" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.0692975 -0.410661 0.695658 -0.0384511 -0.363348 0.754489" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.012" fromto="0.01 -0.5 0.275675 -0.0689264 -0.565145 0.501709" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.0069282" fromto="-0.0689264 -0.565145 0.501709 -0.188682 -0.599979 0.585615" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.188682 -0.599979 0.585615 -0.281386 -0.565208 0.653301" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="-0.188682 -0.599979 0.585615 -0.279843 -0.623382 0.603752" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.188682 -0.599979 0.585615 -0.249 -0.62516 0.675391" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="-0.0689264 -0.565145 0.501709 -0.164865 -0.479117 0.631281" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.164865 -0.479117 0.631281 -0.182829 -0.39338 0.704981" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.164865 -0.479117 0.631281 -0.261192 -0.391131 0.666267" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="-0.0689264 -0.565145 0.501709 -0.0632999 -0.496614 0.664824" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.0632999 -0.496614 0.664824 -0.0979478 -0.408924 0.76966" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.0632999 -0.496614 0.664824 -0.0896321 -0.499193 0.774729" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.0632999 -0.496614 0.664824 -0.0309559 -0.432301 0.758751" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.012" fromto="0.01 -0.5 0.275675 0.0127333 -0.64383 0.428286" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="0.0127333 -0.64383 0.428286 -0.090021 -0.67111 0.548332" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="-0.090021 -0.67111 0.548332 -0.124011 -0.708566 0.644464" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.090021 -0.67111 0.548332 -0.194323 -0.66883 0.607089" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.090021 -0.67111 0.548332 -0.171383 -0.648327 0.626583" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="0.0127333 -0.64383 0.428286 0.0914027 -0.770848 0.453089" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.0914027 -0.770848 0.453089 0.113979 -0.875035 0.488509" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.0914027 -0.770848 0.453089 0.196937 -0.828059 0.452175" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.0914027 -0.770848 0.453089 0.15714 -0.825793 0.494196" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="0.0127333 -0.64383 0.428286 0.114906 -0.656404 0.530127" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.114906 -0.656404 0.530127 0.21329 -0.628823 0.573647" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.114906 -0.656404 0.530127 0.145232 -0.659903 0.637689" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.114906 -0.656404 0.530127 0.171373 -0.612698 0.607403" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.012" fromto="0.01 -0.5 0.275675 0.0922189 -0.61231 0.431386" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="0.0922189 -0.61231 0.431386 0.156744 -0.72842 0.518529" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="0.156744 -0.72842 0.518529 0.175836 -0.811778 0.600637" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="0.156744 -0.72842 0.518529 0.258576 -0.775994 0.545557" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.0069282" fromto="0.0922189 -0.61231 0.431386 0.140797 -0.586478 0.582766" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="0.140797 -0.586478 0.582766 0.208755 -0.538486 0.648848" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.004" fromto="0.140797 -0.586478 0.582766 0.190896 -0.516433 0.663884" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.004" fromto="0.140797 -0.586478 0.582766 0.141757 -0.521689 0.691779" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.0069282" fromto="0.0922189 -0.61231 0.431386 0.187555 -0.695147 0.468421" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.004" fromto="0.187555 -0.695147 0.468421 0.255334 -0.767659 0.468725" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.004" fromto="0.187555 -0.695147 0.468421 0.239482 -0.763302 0.513116" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.004" fromto="0.187555 -0.695147 0.468421 0.228996 -0.752446 0.509644" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.012" fromto="0.01 -0.5 0.275675 0.0723337 -0.449151 0.527013" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.0069282" fromto="0.0723337 -0.449151 0.527013 0.0337798 -0.335879 0.660884" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.0069282" fromto="0.0723337 -0.449151 0.527013 0.0273566 -0.407274 0.688525" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.00489898" fromto="0.0273566 -0.407274 0.688525 0.0202177 -0.357442 0.742317" material="bark"/>
    <geom name="branch_51" type="capsule" size="0.00489898" fromto="0.0273566 -0.407274 0.688525 0.0367253 -0.401546 0.796947" material="bark"/>
    <geom name="branch_52" type="capsule" size="0.0069282" fromto="0.0723337 -0.449151 0.527013 0.0835374 -0.460216 0.715929" material="bark"/>
    <geom name="branch_53" type="capsule" size="0.00489898" fromto="0.0835374 -0.460216 0.715929 0.0784569 -0.48467 0.829096" material="bark"/>
    <geom name="branch_54" type="capsule" size="0.00489898" fromto="0.0835374 -0.460216 0.715929 0.102875 -0.487776 0.84762" material="bark"/>
    <geom name="branch_55" type="capsule" size="0.003" fromto="0.0345211 -0.413945 0.662797 0.0200412 -0.370302 0.647449" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.101897 0.0317556 0.001" pos="0.0341627 -0.229316 0.61283" quat="0.683968 -0.183918 0.113135 0.696823" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0798492 0.0286827 0.001" pos="0.095195 -0.800704 0.632628" quat="0.135379 -0.294243 -0.180417 -0.928732" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0850921 0.0374657 0.001" pos="0.0630938 -0.578153 0.854459" quat="0.538221 0.123274 -0.288227 -0.782334" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0442106 0.015 0.001" pos="0.245758 -0.823959 0.484364" quat="0.46676 -0.448625 0.361807 -0.670795" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0460814 0.015 0.001" pos="-0.0685554 -0.384235 0.761382" quat="0.384793 0.210124 0.387001 0.81118" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0982061 0.0411236 0.001" pos="0.22177 -0.779363 0.618863" quat="0.309144 -0.590675 -0.204582 -0.716714" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.123342 0.0406886 0.001" pos="-0.25214 -0.416659 0.684548" quat="0.23847 -0.184166 -0.189793 -0.934448" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.114711 0.0393948 0.001" pos="0.158883 -0.50492 0.760906" quat="0.17246 0.540778 -0.00444631 0.823284" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.118312 0.0482973 0.001" pos="-0.282639 -0.40923 0.795122" quat="0.261122 0.0481357 -0.226925 0.937018" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0641605 0.0253871 0.001" pos="-0.280659 -0.358262 0.733333" quat="0.504703 -0.0307497 0.461394 0.729003" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0426608 0.0165991 0.001" pos="-0.200743 -0.368114 0.658759" quat="0.181228 -0.158621 -0.0519949 -0.969171" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0666781 0.0293265 0.001" pos="-0.203491 -0.57544 0.608479" quat="0.532299 0.141791 0.402901 0.730906" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0989291 0.0430194 0.001" pos="-0.212118 -0.643128 0.652526" quat="0.246086 0.160122 0.15786 0.942806" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0950819 0.0406773 0.001" pos="-0.337531 -0.431801 0.729928" quat="0.0770295 0.145022 0.184654 -0.968988" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.108584 0.034687 0.001" pos="0.35112 -0.738322 0.49702" quat="0.895749 0.437865 0.0711906 0.0289918" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0674902 0.0273631 0.001" pos="0.0460908 -0.408744 0.742819" quat="0.943772 -0.280282 0.045057 0.16943" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0970514 0.0333272 0.001" pos="0.207839 -0.518318 0.562337" quat="0.757815 -0.317214 0.00468965 0.570149" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.057802 0.0196417 0.001" pos="0.193106 -0.667641 0.64353" quat="0.826994 0.0946329 -0.414322 -0.368052" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0861757 0.0293805 0.001" pos="-0.140885 -0.727225 0.652753" quat="0.57061 -0.336932 -0.315154 -0.679382" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.120983 0.0484046 0.001" pos="-0.373904 -0.645343 0.626714" quat="0.129853 0.143274 0.314563 -0.929334" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0993807 0.0321907 0.001" pos="-0.0847982 -0.396852 0.807986" quat="0.905694 -0.211613 -0.194442 0.311659" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.101155 0.0430697 0.001" pos="0.065139 -0.591745 0.825014" quat="0.590286 -0.100409 0.0589369 -0.798753" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0947373 0.0351984 0.001" pos="0.244347 -0.88465 0.55549" quat="0.74743 0.503493 -0.0165312 -0.433094" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0906326 0.0378814 0.001" pos="0.280423 -0.556475 0.645337" quat="0.960211 -0.26107 0.00637568 -0.0989751" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0492869 0.0151424 0.001" pos="-0.14899 -0.620759 0.679331" quat="0.812304 -0.0709207 -0.535296 0.220432" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0627112 0.0188891 0.001" pos="-0.136095 -0.536864 0.823872" quat="0.840722 0.0433399 -0.199403 -0.501544" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0558634 0.0197575 0.001" pos="-0.133027 -0.461646 0.836445" quat="0.374228 -0.333321 0.409404 -0.76239" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.122127 0.05 0.001" pos="0.0227642 -0.570642 0.713523" quat="0.181824 -0.185589 -0.400615 -0.878638" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0783243 0.0250736 0.001" pos="-0.217306 -0.587566 0.646806" quat="0.557231 0.257602 -0.017021 0.789205" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.083643 0.0279931 0.001" pos="-0.159911 -0.696948 0.710217" quat="0.522964 -0.523505 -0.181835 -0.647601" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0595562 0.0225028 0.001" pos="-0.187713 -0.712752 0.651149" quat="0.57028 -0.0806202 -0.279388 -0.76826" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0862785 0.0330683 0.001" pos="-0.307313 -0.699861 0.661851" quat="0.528071 -0.272155 -0.139153 -0.792281" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0879709 0.0373264 0.001" pos="0.265227 -0.790008 0.387457" quat="0.89551 -0.210556 0.288678 0.265318" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0657632 0.0267991 0.001" pos="0.0478737 -0.373042 0.727263" quat="0.453275 -0.607439 -0.155903 -0.633446" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0755999 0.0337024 0.001" pos="0.140966 -0.851748 0.553336" quat="0.830874 -0.109778 -0.503952 -0.208875" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0749506 0.0316075 0.001" pos="-0.140863 -0.50003 0.753275" quat="0.159885 -0.333742 0.132756 -0.919472" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.114464 0.046377 0.001" pos="-0.200271 -0.293054 0.74644" quat="0.342062 -0.227214 -0.188999 0.89199" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0923893 0.0371201 0.001" pos="0.0849237 -0.573946 0.6383" quat="0.507381 0.147764 -0.184132 0.828749" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0585198 0.0233022 0.001" pos="0.110081 -0.827469 0.579261" quat="0.281742 0.125052 -0.490175 -0.815299" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0492407 0.0154044 0.001" pos="-0.130767 -0.658774 0.684489" quat="0.600384 0.294891 -0.162602 0.725354" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0917289 0.0314929 0.001" pos="-0.222302 -0.396806 0.575038" quat="-0.00135341 0.085585 -0.032229 -0.995809" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0485183 0.0175649 0.001" pos="0.15346 -0.864733 0.57506" quat="0.546126 -0.168564 0.537838 -0.619728" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0933621 0.0322537 0.001" pos="-0.290776 -0.479592 0.845607" quat="0.327377 -0.412022 0.0618768 -0.848076" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0664789 0.0279166 0.001" pos="0.146908 -0.45466 0.647867" quat="0.513814 0.125378 0.233869 0.815832" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0523643 0.0163684 0.001" pos="-0.0644275 -0.452421 0.851666" quat="0.863688 -0.0378602 -0.234224 -0.44469" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.067185 0.0267485 0.001" pos="-0.124243 -0.674033 0.67754" quat="0.779111 -0.0963172 -0.582243 -0.211429" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.109804 0.0403195 0.001" pos="0.0095329 -0.564511 0.849557" quat="0.33609 -0.169226 0.12412 -0.91815" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0684302 0.0250192 0.001" pos="-0.126621 -0.513366 0.736409" quat="0.150182 -0.3721 0.183041 -0.897487" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0824801 0.0359398 0.001" pos="-0.0557213 -0.338473 0.724954" quat="0.824218 -0.0530719 0.116267 0.551661" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0649005 0.0282973 0.001" pos="-0.102341 -0.477498 0.84751" quat="0.632472 -0.267023 0.0551037 -0.725011" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0867464 0.026591 0.001" pos="0.274813 -0.782572 0.480095" quat="0.881997 0.403831 -0.0457658 0.238552" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0657055 0.0221081 0.001" pos="-0.0604387 -0.324834 0.679224" quat="0.605726 -0.379205 -0.123796 0.688458" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.106712 0.0360629 0.001" pos="-0.36285 -0.404062 0.6006" quat="-0.0238033 0.286033 -0.26239 -0.921287" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.052552 0.0218133 0.001" pos="0.125056 -0.852239 0.591378" quat="0.364711 0.000349554 0.0823693 -0.92747" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0460575 0.0169994 0.001" pos="-0.147227 -0.39447 0.753799" quat="0.885365 0.0759452 -0.45696 0.0393564" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.123311 0.040737 0.001" pos="-0.0971853 -0.351778 0.656364" quat="-0.00189973 0.0628647 0.171566 0.983163" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.121654 0.0371165 0.001" pos="-0.331562 -0.48632 0.774767" quat="0.218224 -0.0649902 -0.0833943 -0.970155" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0662511 0.0292184 0.001" pos="-0.217466 -0.340334 0.601743" quat="0.0917454 -0.195649 -0.0848582 0.972678" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0656731 0.0220747 0.001" pos="0.202416 -0.595769 0.692422" quat="0.760685 -0.189695 -0.443458 -0.434418" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0893182 0.0323855 0.001" pos="-0.12684 -0.617967 0.684453" quat="0.542277 0.387762 -0.0403959 0.744275" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.116862 0.0370799 0.001" pos="-0.0981504 -0.336741 0.709592" quat="0.524648 -0.117191 -0.0746481 0.839904" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.117261 0.0448447 0.001" pos="0.0222631 -0.933522 0.552725" quat="0.215429 -0.340952 0.213193 -0.889882" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.111755 0.0468681 0.001" pos="-0.102966 -0.338812 0.765671" quat="0.0529617 0.10621 0.207747 0.970956" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.113089 0.0486964 0.001" pos="-0.0202976 -0.708947 0.714235" quat="0.943424 0.0340434 -0.329789 -0.00561529" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0914463 0.03606 0.001" pos="-0.132331 -0.470301 0.840669" quat="0.639435 -0.0850277 -0.338577 -0.685025" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0582649 0.0198335 0.001" pos="-0.209663 -0.725032 0.651518" quat="0.602458 -0.17989 -0.287544 -0.722497" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0730292 0.026497 0.001" pos="0.0524553 -0.562371 0.803135" quat="0.585024 -0.0547105 0.0584844 -0.807052" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0655448 0.0233842 0.001" pos="0.258852 -0.548898 0.69244" quat="0.95879 0.0507471 -0.195465 -0.199849" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.11924 0.0406002 0.001" pos="-0.0865925 -0.566986 0.666744" quat="0.669968 0.427066 -0.107229 0.597712" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.108966 0.0345161 0.001" pos="-0.200565 -0.53293 0.741286" quat="0.122314 -0.0695339 0.477543 -0.86727" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0765484 0.023113 0.001" pos="-0.0866408 -0.384918 0.696172" quat="0.487169 -0.234599 -0.25906 0.800323" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0670214 0.0214761 0.001" pos="-0.204335 -0.587374 0.588604" quat="0.228587 -0.429738 -0.539886 0.686729" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.095839 0.0400819 0.001" pos="0.240085 -0.60262 0.640282" quat="0.928855 -0.255178 -0.0827721 0.255463" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0962986 0.0371342 0.001" pos="0.0716126 -0.297631 0.812494" quat="0.768259 0.259815 0.0895748 0.578144" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0488708 0.0206878 0.001" pos="-0.128235 -0.423838 0.773678" quat="0.900614 0.0219962 -0.108342 0.420324" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0771755 0.0284211 0.001" pos="0.173457 -0.857815 0.521611" quat="0.690721 0.22809 0.136886 -0.672415" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.11912 0.0376422 0.001" pos="-0.073073 -0.335128 0.833663" quat="0.240329 0.1838 0.112468 0.946473" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.102036 0.0435716 0.001" pos="-0.225348 -0.392727 0.752471" quat="0.0211926 0.0995484 -0.101685 -0.989596" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0809444 0.0322105 0.001" pos="0.25348 -0.639066 0.574581" quat="0.95782 -0.251009 0.121633 -0.0691357" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0495876 0.015 0.001" pos="-0.0606459 -0.347931 0.744441" quat="0.787604 0.0594821 -0.113004 0.602804" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.102933 0.0337961 0.001" pos="-0.338508 -0.553853 0.540385" quat="0.1929 -0.356833 -0.296259 0.864691" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0407941 0.015 0.001" pos="-0.201894 -0.3617 0.783296" quat="0.845282 0.0156731 -0.0454396 0.532154" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0934536 0.0317668 0.001" pos="0.0446943 -0.295436 0.812977" quat="0.716124 0.159394 0.0237135 0.679116" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.115162 0.0395331 0.001" pos="-0.271131 -0.317965 0.565919" quat="0.518506 -0.376678 0.162651 0.750207" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.108828 0.03995 0.001" pos="0.287929 -0.863708 0.46546" quat="0.614133 0.505583 0.0219202 -0.605596" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0430949 0.0181169 0.001" pos="-0.327779 -0.561156 0.61857" quat="0.0360728 -0.315293 -0.00213392 0.948306" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0906048 0.0273095 0.001" pos="-0.10169 -0.253594 0.637938" quat="0.768384 -0.379015 -0.208367 0.471716" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0589216 0.0250236 0.001" pos="0.217494 -0.675205 0.634782" quat="0.725177 -0.680363 0.0856407 -0.0623753" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0970344 0.0332927 0.001" pos="-0.204457 -0.412754 0.700465" quat="0.39297 -0.222949 -0.433734 -0.779579" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.124565 0.05 0.001" pos="0.254158 -0.449177 0.559565" quat="0.850996 0.0109707 0.31087 0.423138" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0841787 0.0321956 0.001" pos="-0.160073 -0.409035 0.704328" quat="0.386985 -0.461915 -0.247173 -0.758803" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.119989 0.040747 0.001" pos="-0.100651 -0.288103 0.523256" quat="0.717583 -0.100713 0.196754 0.660469" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0987763 0.0435021 0.001" pos="-0.103274 -0.326529 0.67184" quat="0.793902 -0.453373 -0.110398 0.389852" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0437436 0.0164382 0.001" pos="-0.161453 -0.412637 0.81677" quat="0.731931 -0.157887 -0.265014 0.607549" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.110049 0.0444969 0.001" pos="-0.285914 -0.736003 0.619092" quat="0.574625 -0.20708 0.138649 -0.779552" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0590626 0.0178074 0.001" pos="-0.0280798 -0.427954 0.817372" quat="0.166534 -0.194577 0.0822117 -0.963145" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0568561 0.0227426 0.001" pos="-0.0273337 -0.377555 0.817832" quat="0.20853 0.107724 -0.259207 0.936868" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0889076 0.0342953 0.001" pos="0.21712 -0.733536 0.636086" quat="0.890896 0.241148 -0.114409 -0.367507" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.097907 0.0377317 0.001" pos="0.0593735 -0.323319 0.71479" quat="0.966006 0.00638361 0.183196 0.182294" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0586981 0.0211886 0.001" pos="-0.0571863 -0.377582 0.721298" quat="0.497785 0.352848 0.59118 0.52746" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.108082 0.0393784 0.001" pos="-0.298032 -0.492112 0.824902" quat="0.260003 -0.323089 0.174532 -0.893057" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.124454 0.0460208 0.001" pos="-0.042721 -0.234557 0.603186" quat="0.448448 -0.156872 0.158527 0.865537" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0660864 0.0291385 0.001" pos="-0.247186 -0.718132 0.570349" quat="0.264093 0.322938 -0.220333 -0.881714" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0718744 0.0320632 0.001" pos="-0.11736 -0.402318 0.817345" quat="0.88995 -0.0484016 -0.142413 0.43054" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.106827 0.0476951 0.001" pos="-0.0266475 -0.76561 0.679164" quat="0.923187 -0.163042 -0.163545 -0.30724" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.124028 0.05 0.001" pos="-0.296799 -0.511151 0.846192" quat="0.169338 -0.10237 -0.140924 -0.970044" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0464615 0.0174711 0.001" pos="0.149748 -0.836431 0.509052" quat="0.934423 0.0875298 -0.33678 -0.0759661" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.080262 0.0267057 0.001" pos="0.239328 -0.710466 0.573882" quat="0.832951 -0.351266 0.0797877 -0.420046" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0750319 0.0256376 0.001" pos="0.0678068 -0.700239 0.644437" quat="0.228125 -0.27431 0.0657408 -0.931875" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.110783 0.0489797 0.001" pos="-0.20229 -0.49065 0.85792" quat="0.445629 -0.555477 -0.15367 -0.685015" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0994613 0.0314354 0.001" pos="-0.0589267 -0.369694 0.65618" quat="0.675303 -0.153103 0.0633942 0.718684" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.112949 0.0456111 0.001" pos="-0.183917 -0.326575 0.691822" quat="0.721316 0.0670274 0.234267 0.648328" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0842236 0.0262374 0.001" pos="0.0517029 -0.486872 0.689583" quat="0.207879 0.0588118 0.0750265 0.973498" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0478681 0.0179243 0.001" pos="-0.279835 -0.503896 0.667115" quat="0.644394 0.311596 0.158389 0.680131" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.12082 0.0398731 0.001" pos="0.235291 -0.674861 0.687803" quat="0.633673 -0.501312 -0.324081 -0.492053" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.103022 0.0404145 0.001" pos="-0.188331 -0.773592 0.566499" quat="0.470203 0.197076 -0.291552 -0.809362" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0781702 0.035003 0.001" pos="-0.0259778 -0.335304 0.748999" quat="0.424916 0.128037 -0.0355017 0.895429" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0811994 0.0308407 0.001" pos="-0.0893328 -0.295728 0.69503" quat="0.839651 0.340829 -0.172203 0.386222" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0892716 0.0371597 0.001" pos="-0.24587 -0.351406 0.693485" quat="0.511545 -0.278001 -0.00536486 0.813024" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.109863 0.0411159 0.001" pos="0.263161 -0.768421 0.378638" quat="0.925328 -0.00729824 0.317452 0.207218" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0495823 0.0159566 0.001" pos="-0.146005 -0.427096 0.76088" quat="0.902712 0.0282164 -0.354606 0.242012" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0765832 0.0299921 0.001" pos="-0.0844853 -0.315177 0.795671" quat="0.702788 0.155368 0.0149968 0.694064" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0411191 0.015 0.001" pos="-0.231446 -0.352697 0.673727" quat="0.733586 -0.296167 -0.359337 0.494989" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0782332 0.0271825 0.001" pos="-0.186062 -0.412396 0.804625" quat="0.0483236 -0.0150737 0.0596425 -0.996935" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.12489 0.0474562 0.001" pos="0.167075 -0.59154 0.842655" quat="0.851762 0.301622 -0.198318 -0.37973" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0468866 0.016008 0.001" pos="-0.285121 -0.407526 0.760777" quat="0.0666 -0.129445 0.227665 0.962796" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.115359 0.045022 0.001" pos="0.341398 -0.703975 0.492025" quat="0.984763 0.144068 0.00927034 0.0969586" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0619587 0.0267983 0.001" pos="-0.242733 -0.346699 0.743298" quat="0.576564 -0.206211 0.0696158 0.787531" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0635255 0.0262797 0.001" pos="-0.229595 -0.738951 0.609363" quat="0.500436 -0.158034 0.229896 -0.819595" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0627615 0.0216018 0.001" pos="0.0893867 -0.326268 0.750446" quat="0.949716 0.199297 -0.0290895 0.239737" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.111076 0.0481128 0.001" pos="-0.11897 -0.371788 0.805911" quat="0.795596 0.429252 -0.121489 0.40989" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0760189 0.0245676 0.001" pos="0.0282873 -0.455488 0.885843" quat="0.286904 0.108444 -0.521312 0.796341" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0826695 0.0269076 0.001" pos="0.295558 -0.763834 0.627126" quat="0.784135 0.364208 -0.43715 0.24776" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.109319 0.035222 0.001" pos="-0.0755895 -0.283794 0.811474" quat="0.739886 -0.0896639 -0.220611 0.629174" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0841101 0.0291995 0.001" pos="0.171082 -0.472245 0.862096" quat="0.972629 0.145867 -0.157948 0.0881336" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0735148 0.0229084 0.001" pos="-0.0808155 -0.584157 0.797929" quat="0.725469 -0.153287 -0.0391167 -0.669826" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.124122 0.0475901 0.001" pos="0.0473887 -0.834263 0.575718" quat="0.278355 -0.0310205 -0.192683 -0.940441" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.107416 0.0458281 0.001" pos="-0.00529803 -0.456585 0.88082" quat="0.902733 -0.25044 -0.182743 -0.298259" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0884141 0.0382911 0.001" pos="-0.15555 -0.368726 0.597952" quat="0.748572 -0.0865262 0.271062 0.598897" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0836138 0.0277523 0.001" pos="-0.277185 -0.388958 0.733301" quat="0.0534062 0.136875 -0.213069 0.965927" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.104153 0.0437257 0.001" pos="0.0896646 -0.439157 0.629117" quat="0.525558 0.0807998 0.332072 0.779094" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.0616554 0.0213683 0.001" pos="-0.106227 -0.30079 0.606105" quat="0.76904 -0.306306 -0.115494 0.549014" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.0820582 0.0320809 0.001" pos="0.15667 -0.792851 0.524609" quat="0.424895 -0.253153 0.0312781 -0.868562" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.0562189 0.0240505 0.001" pos="0.194025 -0.88739 0.472581" quat="0.755144 -0.109457 -0.0958882 -0.639204" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.0469508 0.0159607 0.001" pos="-0.0130934 -0.366772 0.779533" quat="0.349313 0.0159944 -0.365101 0.862801" material="leaf"/>
    <geom name="leaf_145" type="ellipsoid" size="0.100618 0.0384411 0.001" pos="-0.277735 -0.469636 0.60098" quat="0.553518 -0.253468 -0.140258 0.780832" material="leaf"/>
    <geom name="leaf_146" type="ellipsoid" size="0.099146 0.0341312 0.001" pos="0.272346 -0.668057 0.545448" quat="0.678715 0.6278 -0.153363 0.348846" material="leaf"/>
    <geom name="leaf_147" type="ellipsoid" size="0.0470026 0.0187058 0.001" pos="-0.202792 -0.420621 0.797361" quat="0.423267 0.207398 0.190855 0.861049" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.100535 -0.335302 0.3" quat="0.977077 0 0 -0.212886" material="board"/>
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
    <body name="avocado" pos="0.00946526 -0.375302 0.563075" quat="0.998827 0.0473694 0.0100466 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0185618 0.0185618 0.0252995" pos="0 0 -0.0063451" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0137821 0.0137821 0.0233004" pos="0 0 0.00834424" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0296446 0.000987247 0.00144131 0.0476688" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000987247 0.00144131 0.0476688 0.00394899 0.00576525 0.065693" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00394899 0.00576525 0.065693 0.00888522 0.0129718 0.0837173" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.00663574 0.00393719 0.615719" xyaxes="-0.9991 -0.0424179 0 0.00582715 -0.137251 0.990519" fovy="69.4"/>
  </worldbody>
</mujoco>
