<mujoco model="hard-v2-048">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.280277" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.280277 -0.15658 -0.556362 0.52065" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.15658 -0.556362 0.52065 -0.202886 -0.546981 0.728876" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.202886 -0.546981 0.728876 -0.18147 -0.562338 0.893674" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.202886 -0.546981 0.728876 -0.284158 -0.584384 0.833259" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.15658 -0.556362 0.52065 -0.315943 -0.481334 0.636705" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="-0.315943 -0.481334 0.636705 -0.438935 -0.451719 0.656195" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.315943 -0.481334 0.636705 -0.434605 -0.47368 0.698636" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.280277 -0.00624843 -0.645825 0.473039" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.00624843 -0.645825 0.473039 0.0498288 -0.716286 0.597777" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.0498288 -0.716286 0.597777 0.047061 -0.77175 0.695071" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.0498288 -0.716286 0.597777 0.0488849 -0.77937 0.702768" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.0069282" fromto="-0.00624843 -0.645825 0.473039 -0.102459 -0.732048 0.55577" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.102459 -0.732048 0.55577 -0.189099 -0.803415 0.582111" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="-0.102459 -0.732048 0.55577 -0.135004 -0.819932 0.629645" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.102459 -0.732048 0.55577 -0.112059 -0.80218 0.636734" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="-0.00624843 -0.645825 0.473039 -0.0454694 -0.825611 0.512076" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.0454694 -0.825611 0.512076 -0.0625819 -0.889678 0.578031" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.0454694 -0.825611 0.512076 -0.076927 -0.890791 0.504943" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.0454694 -0.825611 0.512076 -0.0609202 -0.890952 0.562995" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.280277 0.141316 -0.535757 0.523884" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.141316 -0.535757 0.523884 0.232874 -0.620051 0.703004" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.232874 -0.620051 0.703004 0.359868 -0.62145 0.803831" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.232874 -0.620051 0.703004 0.339918 -0.660212 0.801726" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="0.141316 -0.535757 0.523884 0.290734 -0.452581 0.646449" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.290734 -0.452581 0.646449 0.342044 -0.385952 0.781229" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.290734 -0.452581 0.646449 0.414006 -0.460838 0.723749" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="0.141316 -0.535757 0.523884 0.185179 -0.561783 0.697528" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.185179 -0.561783 0.697528 0.231915 -0.632193 0.800565" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.185179 -0.561783 0.697528 0.268547 -0.548954 0.79816" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.012" fromto="0.01 -0.5 0.280277 0.00190335 -0.452401 0.432372" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00848528" fromto="0.00190335 -0.452401 0.432372 -0.00769767 -0.439587 0.555115" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.00769767 -0.439587 0.555115 -0.0369904 -0.39682 0.623841" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.00769767 -0.439587 0.555115 -0.0280486 -0.441296 0.646618" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.00769767 -0.439587 0.555115 -0.0483181 -0.414892 0.616923" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00848528" fromto="0.00190335 -0.452401 0.432372 -0.0584581 -0.366993 0.492316" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="-0.0584581 -0.366993 0.492316 -0.0789452 -0.281451 0.516697" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="-0.0584581 -0.366993 0.492316 -0.109288 -0.328688 0.541432" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.0584581 -0.366993 0.492316 -0.084554 -0.278952 0.501787" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.003" fromto="-0.202886 -0.546981 0.728876 -0.0242353 -0.348104 0.653079" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.06342 0.0272018 0.001" pos="-0.430352 -0.420293 0.746026" quat="0.517947 0.401193 -0.102202 0.748552" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0897691 0.0272082 0.001" pos="-0.144428 -0.891441 0.592447" quat="0.536145 0.240979 0.0308683 -0.808409" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.115149 0.0494555 0.001" pos="-0.0896269 -0.204408 0.521459" quat="0.709495 0.223985 0.27102 0.610734" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0941797 0.0301379 0.001" pos="0.303232 -0.711578 0.812281" quat="0.733369 0.0100556 -0.38234 -0.562037" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0666604 0.0279639 0.001" pos="0.339987 -0.706689 0.73023" quat="0.866952 -0.0417115 0.256352 -0.425369" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.100834 0.0392034 0.001" pos="0.434664 -0.622289 0.752381" quat="0.968544 0.0150254 0.194382 0.154634" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.116792 0.0383286 0.001" pos="0.0431799 -0.894609 0.624842" quat="0.931799 -0.0490315 -0.330215 -0.142495" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.045022 0.0178128 0.001" pos="0.285796 -0.62953 0.780393" quat="0.856045 0.510067 0.0382312 -0.0745378" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0409305 0.015 0.001" pos="0.257517 -0.5889 0.833386" quat="0.65392 0.000388653 -0.530289 -0.539613" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.106992 0.0386837 0.001" pos="0.281721 -0.73523 0.862471" quat="0.549793 -0.226782 -0.299899 -0.745894" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0505264 0.0182148 0.001" pos="0.393161 -0.349276 0.762909" quat="0.756247 -0.56404 -0.05858 0.326371" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0793649 0.0338901 0.001" pos="0.385849 -0.526997 0.641213" quat="0.821335 0.322524 0.0212596 -0.470038" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.111308 0.0483983 0.001" pos="0.295398 -0.279538 0.745052" quat="0.467033 0.376774 0.534911 0.594804" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0868271 0.0337238 0.001" pos="-0.323119 -0.496321 0.823089" quat="0.377333 0.215363 0.222299 0.872824" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.119757 0.05 0.001" pos="0.0512239 -0.954265 0.610221" quat="0.907607 0.313867 -0.199096 -0.195187" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.118448 0.0397752 0.001" pos="0.125873 -0.644995 0.867664" quat="0.096269 -0.359213 0.0342873 -0.927644" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0434868 0.015 0.001" pos="0.367195 -0.567779 0.817047" quat="0.626271 0.478395 0.192222 0.584785" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0857327 0.0284942 0.001" pos="-0.0339557 -0.754286 0.754297" quat="0.082056 0.28649 0.165338 0.940135" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0903833 0.0373775 0.001" pos="0.368893 -0.526974 0.837893" quat="0.753316 0.161839 -0.134261 0.623134" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0539241 0.0227998 0.001" pos="0.112385 -0.784971 0.674681" quat="0.978567 0.027753 -0.0570076 -0.195922" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0543905 0.0185288 0.001" pos="0.0677168 -0.812701 0.632763" quat="0.583812 0.539922 -0.273375 -0.541215" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.117527 0.05 0.001" pos="-0.054065 -0.738853 0.775727" quat="0.15499 0.295916 0.0230564 0.942274" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0731954 0.0266526 0.001" pos="-0.115275 -0.244647 0.515364" quat="0.662729 -0.163856 0.0426415 0.729468" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0495367 0.0179048 0.001" pos="0.289912 -0.532603 0.731488" quat="0.946919 -0.170305 0.176519 0.207802" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0476718 0.0159095 0.001" pos="-0.0616223 -0.454141 0.623404" quat="0.380904 -0.212383 -0.199371 -0.877529" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0447251 0.0180368 0.001" pos="-0.198181 -0.83236 0.633558" quat="0.622837 -0.189836 -0.524233 -0.548831" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.055095 0.0194531 0.001" pos="0.242714 -0.615109 0.792073" quat="0.64034 -0.374723 0.0175688 -0.670253" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0609884 0.0262334 0.001" pos="0.329182 -0.56345 0.827163" quat="0.587127 0.412293 -0.0675177 0.693353" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.078628 0.0328796 0.001" pos="-0.428963 -0.514571 0.589644" quat="0.21099 0.369882 -0.157023 -0.891075" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0840566 0.0299885 0.001" pos="-0.23729 -0.58659 0.920499" quat="0.757407 -0.403612 -0.446711 -0.252747" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.099492 0.0419073 0.001" pos="-0.10665 -0.383235 0.631254" quat="0.422854 -0.511651 -0.227686 -0.712437" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.087518 0.0307541 0.001" pos="-0.0111696 -0.23298 0.56619" quat="0.859056 -0.283068 -0.368815 0.214176" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0450055 0.0189621 0.001" pos="0.199336 -0.624478 0.850362" quat="0.242028 0.412259 -0.323481 0.816593" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0974859 0.0393605 0.001" pos="0.337722 -0.586396 0.721271" quat="0.920512 0.312404 0.123278 -0.199661" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.112964 0.0376316 0.001" pos="-0.00402697 -0.866265 0.634717" quat="0.958612 -0.0147764 -0.0134785 -0.284012" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0914326 0.0406644 0.001" pos="-0.0443971 -0.82512 0.696122" quat="0.191239 0.157586 -0.64753 -0.720624" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.102822 0.0378992 0.001" pos="-0.18441 -0.739326 0.689264" quat="0.252922 0.337812 -0.195109 0.885351" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0442717 0.0159845 0.001" pos="-0.314603 -0.615832 0.796481" quat="0.362073 0.164154 0.144063 -0.906202" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0892021 0.0322854 0.001" pos="-0.0636195 -0.312821 0.602589" quat="0.64365 0.110876 0.231083 0.721126" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0530691 0.0216371 0.001" pos="-0.085494 -0.275432 0.513789" quat="0.723923 -0.124077 -0.0164086 0.678433" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.106063 0.0406582 0.001" pos="-0.179233 -0.411865 0.577024" quat="0.383129 -0.0928766 -0.314876 -0.863388" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.104806 0.0436391 0.001" pos="0.0103131 -0.270924 0.447475" quat="0.848718 0.283497 0.337356 0.292402" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.1027 0.0422219 0.001" pos="-0.160883 -0.83266 0.564048" quat="0.0954929 0.131136 -0.408471 0.898241" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0623544 0.0259211 0.001" pos="0.31126 -0.667993 0.869378" quat="0.412038 -0.429726 -0.471862 -0.650312" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0519281 0.0172618 0.001" pos="0.0299081 -0.725178 0.729025" quat="0.475046 0.361864 -0.199575 0.776888" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.119556 0.0464341 0.001" pos="-0.122911 -0.929605 0.556196" quat="0.704154 0.203721 0.172762 -0.657889" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.119192 0.05 0.001" pos="-0.0256396 -0.276164 0.575393" quat="0.717089 -0.0695889 0.109264 0.684837" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0852671 0.0371223 0.001" pos="-0.345403 -0.601249 0.75859" quat="0.0999276 0.244935 -0.19192 -0.945086" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.093582 0.0291717 0.001" pos="-0.27399 -0.507977 0.886523" quat="0.141016 0.291374 0.35973 0.875106" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0834015 0.0259612 0.001" pos="0.120587 -0.725101 0.727774" quat="0.913602 0.167738 -0.280759 0.241598" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0932266 0.0298062 0.001" pos="-0.311667 -0.635473 0.736258" quat="0.385842 0.163287 0.123779 -0.899523" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0462851 0.015 0.001" pos="-0.106435 -0.876941 0.46074" quat="0.205247 0.369177 0.323185 -0.846838" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.100061 0.0312191 0.001" pos="0.30291 -0.644038 0.74761" quat="0.894569 0.122147 -0.0367153 -0.428345" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.107335 0.0333592 0.001" pos="0.0717266 -0.376381 0.652215" quat="0.924787 0.0903165 -0.210995 0.303469" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0573516 0.019639 0.001" pos="-0.0444234 -0.246071 0.567912" quat="0.85746 -0.00897957 -0.420384 0.29658" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0890367 0.0344196 0.001" pos="0.00601752 -0.885267 0.654221" quat="0.9075 0.0539204 -0.415128 0.0347188" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0834648 0.0334822 0.001" pos="-0.492512 -0.409035 0.652126" quat="0.274726 -0.361221 -0.260699 0.852104" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0713839 0.0217316 0.001" pos="0.395223 -0.706798 0.755929" quat="0.908132 -0.0864283 0.305605 -0.272822" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.12302 0.05 0.001" pos="-0.126082 -0.684901 0.887177" quat="0.831769 0.135604 -0.144842 -0.518453" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0505704 0.0196359 0.001" pos="-0.246519 -0.780616 0.604078" quat="0.216462 0.123663 -0.237487 0.938856" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.10483 0.0375661 0.001" pos="0.481589 -0.550455 0.68179" quat="0.838652 0.280458 0.0536516 -0.463818" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0551292 0.0225645 0.001" pos="-0.0705568 -0.298862 0.569144" quat="0.633537 0.289176 -0.492523 0.521947" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0950396 0.0307944 0.001" pos="-0.0347167 -0.722794 0.74124" quat="0.286911 0.210231 -0.321041 0.877734" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.11367 0.0365086 0.001" pos="-0.0744083 -0.803893 0.730216" quat="0.0925302 -0.111049 0.0341228 -0.988909" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0646537 0.0234933 0.001" pos="0.384298 -0.716048 0.766264" quat="0.857583 -0.207683 0.338675 -0.326677" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0874014 0.0354136 0.001" pos="0.275531 -0.691542 0.859872" quat="0.408089 -0.412965 -0.255808 -0.772972" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.06787 0.0233635 0.001" pos="-0.0847331 -0.835337 0.625367" quat="0.249555 0.516074 -0.0343531 0.818664" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0505611 0.01651 0.001" pos="-0.0663108 -0.242458 0.451317" quat="0.63711 -0.479111 0.165374 0.580686" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.108537 0.046117 0.001" pos="-0.0419567 -0.846193 0.663946" quat="0.344983 0.111212 -0.147045 -0.920324" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0753136 0.0279676 0.001" pos="-0.0386293 -0.753476 0.669969" quat="0.024522 -0.132328 0.18851 -0.972806" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0832419 0.0332098 0.001" pos="0.213091 -0.718162 0.764521" quat="0.61662 0.229269 -0.0830311 -0.748546" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0725152 0.0241583 0.001" pos="0.00456275 -0.734562 0.763486" quat="0.377711 0.322659 -0.196236 0.845409" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.102308 0.0370909 0.001" pos="-0.36276 -0.511147 0.801156" quat="0.22914 -0.17575 -0.490681 0.822094" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0980806 0.0322307 0.001" pos="-0.000954544 -0.21638 0.563038" quat="0.791573 0.464177 -0.0307064 0.396244" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0857462 0.0325246 0.001" pos="-0.216375 -0.812023 0.57811" quat="0.096438 0.148117 -0.310486 -0.934002" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.120244 0.0375912 0.001" pos="-0.127256 -0.978877 0.505615" quat="0.409313 0.288049 -0.0518883 -0.864175" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0710783 0.0299048 0.001" pos="0.315621 -0.488529 0.765082" quat="0.859008 0.289984 0.266011 0.327494" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0811238 0.0313576 0.001" pos="-0.0924779 -0.938199 0.56902" quat="0.475113 -0.373156 -0.0511024 -0.795242" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.111991 0.0441029 0.001" pos="-0.436385 -0.344492 0.616322" quat="0.5932 -0.0500409 0.156587 0.788093" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0546523 0.0202111 0.001" pos="-0.0198493 -0.77534 0.699415" quat="0.0325324 -0.127982 0.313932 -0.940217" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.10854 0.0428982 0.001" pos="0.319034 -0.712328 0.854722" quat="0.69871 -0.105916 -0.392697 -0.588537" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.10216 0.0431836 0.001" pos="0.00623467 -0.453453 0.70967" quat="0.753368 -0.300295 -0.398851 -0.427993" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.106438 0.0320878 0.001" pos="-0.359746 -0.667564 0.787272" quat="0.411549 0.139309 0.160049 -0.886344" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0693065 0.0285941 0.001" pos="-0.0112536 -0.346049 0.648459" quat="0.771461 0.353084 -0.000180494 0.52932" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.119809 0.039542 0.001" pos="-0.2285 -0.856106 0.549199" quat="0.267714 0.206745 0.060137 -0.939132" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0813092 0.0331437 0.001" pos="-0.41903 -0.425144 0.606226" quat="0.295426 -0.316196 -0.0355613 0.900821" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0518588 0.0204418 0.001" pos="0.260643 -0.674221 0.760839" quat="0.669262 0.555395 -0.0948852 -0.484377" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.090615 0.0362414 0.001" pos="0.277301 -0.543545 0.8099" quat="0.697258 -0.13361 -0.570112 0.413464" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.104685 0.0408505 0.001" pos="-0.15653 -0.840362 0.611815" quat="0.0605789 0.274574 0.153262 0.947338" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0573888 0.0214354 0.001" pos="-0.167815 -0.618989 0.794993" quat="0.796777 0.234138 -0.216329 -0.513349" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0851388 0.0346853 0.001" pos="-0.0951435 -0.606064 0.882372" quat="0.969462 0.0608079 -0.0556594 -0.230973" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.116304 0.0475995 0.001" pos="0.224775 -0.3369 0.773295" quat="0.342011 0.123223 -0.187434 0.912531" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0817907 0.0266793 0.001" pos="0.231536 -0.640136 0.789589" quat="0.730077 -0.117871 -0.23093 -0.63227" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0683252 0.0286793 0.001" pos="-0.0952457 -0.487832 0.642844" quat="0.234128 -0.177989 0.512559 -0.806714" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.110504 0.0407943 0.001" pos="-0.0974302 -0.209521 0.513822" quat="0.710991 0.139939 0.250932 0.641828" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0941137 0.0313132 0.001" pos="0.421436 -0.617635 0.751118" quat="0.967413 0.0152038 0.182806 0.174538" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0702626 0.0309483 0.001" pos="0.280183 -0.334757 0.809898" quat="0.345888 0.13264 -0.133578 0.919198" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0861969 0.0331001 0.001" pos="-0.0970831 -0.243538 0.582564" quat="0.559683 0.309936 -0.353978 0.682198" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0471849 0.0209907 0.001" pos="-0.433272 -0.508265 0.654113" quat="0.392796 -0.0530224 0.00983268 -0.918043" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0534421 0.0181846 0.001" pos="0.397647 -0.585287 0.764459" quat="0.916287 0.162861 0.278105 0.237807" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.116794 0.0437477 0.001" pos="0.339146 -0.572952 0.76692" quat="0.988351 -0.0985751 -0.0586995 0.0999946" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.043616 0.015 0.001" pos="-0.229041 -0.595285 0.872195" quat="0.319297 -0.186858 0.0872095 -0.924948" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0650412 0.028514 0.001" pos="-0.144878 -0.915635 0.535109" quat="0.212947 -0.151986 -0.204082 -0.943347" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0467262 0.015 0.001" pos="0.396374 -0.407945 0.772428" quat="0.990354 -0.0469523 -0.0359028 -0.125318" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0438774 0.0175739 0.001" pos="0.374748 -0.687326 0.765563" quat="0.916961 0.0757456 0.259623 -0.293327" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0839418 0.0345146 0.001" pos="-0.0899057 -0.899969 0.596777" quat="0.813506 -0.244196 0.313537 -0.424584" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0464745 0.0202116 0.001" pos="0.361625 -0.36176 0.718595" quat="0.853458 -0.259232 0.0405348 0.450294" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0773711 0.0284034 0.001" pos="-0.113148 -0.471285 0.596256" quat="0.26758 0.0191881 -0.0892039 -0.959206" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0696635 0.0257063 0.001" pos="-0.139569 -0.628209 0.859225" quat="0.876069 0.110259 -0.108083 -0.456797" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0687052 0.0207939 0.001" pos="-0.280526 -0.667297 0.837561" quat="0.599439 0.393942 -0.422406 -0.554126" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0659442 0.0225571 0.001" pos="0.356092 -0.603012 0.85545" quat="0.760856 0.173037 -0.325554 0.534014" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0467482 0.015 0.001" pos="0.270482 -0.643365 0.753442" quat="0.951044 -0.0520043 0.194086 -0.234822" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.11725 0.0363506 0.001" pos="-0.19048 -0.855773 0.548687" quat="0.392882 0.169522 0.0190827 -0.903627" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0944329 0.0412852 0.001" pos="-0.0164412 -0.857615 0.673616" quat="0.454364 -0.0563676 0.301384 -0.836388" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0792592 0.0326143 0.001" pos="-0.0295279 -0.210203 0.535409" quat="0.774702 0.437863 0.0271666 0.455384" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0863951 0.0298961 0.001" pos="0.42054 -0.606327 0.777329" quat="0.954731 0.0538266 0.124658 0.264673" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.092033 0.0329701 0.001" pos="-0.454672 -0.364068 0.609417" quat="0.573011 -0.132528 0.176526 0.789262" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0993301 0.034577 0.001" pos="-0.404134 -0.40812 0.766344" quat="0.506204 0.430092 -0.163149 0.729494" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0553209 0.0247975 0.001" pos="-0.307769 -0.537361 0.770526" quat="0.22961 0.00222166 0.388433 0.892409" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.098282 0.0341654 0.001" pos="0.0019008 -0.845493 0.620648" quat="0.477696 -0.249484 0.572225 -0.618161" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0918469 0.0292907 0.001" pos="0.485574 -0.516535 0.66725" quat="0.909177 -0.0911402 0.316362 -0.254963" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.12188 0.0480376 0.001" pos="-0.0794634 -0.221404 0.382291" quat="0.684456 -0.194564 0.487371 0.506097" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0761322 0.0287354 0.001" pos="-0.115148 -0.417276 0.645898" quat="0.132069 0.019613 0.0306884 0.990571" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0741436 0.0301847 0.001" pos="-0.106434 -0.253313 0.501785" quat="0.658319 0.135868 0.375331 0.638187" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0929052 0.0377843 0.001" pos="-0.183154 -0.253598 0.5138" quat="0.128619 -0.0242361 -0.0818082 0.988017" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0806668 0.0340117 0.001" pos="-0.263775 -0.783003 0.529955" quat="0.212026 -0.199857 0.458899 0.839353" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.104017 0.0334114 0.001" pos="-0.196775 -0.677546 0.899023" quat="0.649044 -0.14968 0.0427066 -0.744657" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0701521 0.0285704 0.001" pos="-0.217618 -0.492888 0.927153" quat="0.445066 0.299427 0.120291 0.835338" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0729001 0.0318129 0.001" pos="0.379068 -0.393056 0.749795" quat="0.73891 0.207117 -0.283382 0.575161" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0977969 0.0308109 0.001" pos="0.21379 -0.55963 0.893049" quat="-0.0713152 -0.522692 0.197103 -0.826352" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0451817 0.0192373 0.001" pos="0.406802 -0.642686 0.772718" quat="0.90383 -0.270239 0.316109 -0.100685" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.10563 0.0446148 0.001" pos="-0.0616412 -0.564087 0.906316" quat="0.998459 0.0060853 -0.0546887 -0.00712975" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0675333 0.0267217 0.001" pos="0.0689773 -0.704994 0.724506" quat="0.708736 0.342306 -0.270033 0.55462" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.122544 0.0476456 0.001" pos="-0.0764741 -0.649753 0.901324" quat="0.93962 -0.0165147 -0.0357215 -0.339949" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0651211 0.0259005 0.001" pos="-0.0194388 -0.933481 0.530886" quat="0.794213 -0.314957 0.336817 -0.395703" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0888455 0.0301385 0.001" pos="-0.0616767 -0.98147 0.52948" quat="0.705853 -0.0782918 0.395763 -0.582249" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.117158 0.0437184 0.001" pos="-0.0651697 -0.811336 0.647396" quat="0.237388 0.101091 -0.392951 -0.882619" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.090399 0.0316818 0.001" pos="0.370177 -0.47449 0.817064" quat="0.74728 -0.352842 -0.144382 -0.54427" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0556625 0.0214103 0.001" pos="-0.223947 -0.752009 0.580736" quat="0.167158 0.109575 0.284533 0.937599" material="leaf"/>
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
    <body name="avocado" pos="-0.0254683 -0.36332 0.543179" quat="0.988969 -0.141812 0.0427665 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0208703 0.0208703 0.0225415" pos="0 0 -0.00420489" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0166566 0.0166566 0.0212166" pos="0 0 0.00552972" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0247464 -0.000916955 -0.00180414 0.0529811" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000916955 -0.00180414 0.0529811 -0.00366782 -0.00721656 0.0812158" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00366782 -0.00721656 0.0812158 -0.0082526 -0.0162373 0.109451" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0116117 -0.0624668 0.536818" xyaxes="-0.999695 -0.0246887 0 -0.000644244 0.0260867 0.999659" fovy="69.4"/>
  </worldbody>
</mujoco>
