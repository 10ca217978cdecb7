<mujoco model="hard-v2-201">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.244597" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.244597 0.117951 -0.470462 0.445844" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.117951 -0.470462 0.445844 0.239462 -0.400854 0.501306" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.239462 -0.400854 0.501306 0.325571 -0.342974 0.497599" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.239462 -0.400854 0.501306 0.292561 -0.331013 0.558458" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.239462 -0.400854 0.501306 0.278519 -0.326409 0.55716" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.117951 -0.470462 0.445844 0.211173 -0.478526 0.556206" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.211173 -0.478526 0.556206 0.288364 -0.496374 0.617677" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="0.211173 -0.478526 0.556206 0.286051 -0.431635 0.610429" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.244597 -0.0820864 -0.408203 0.482012" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="-0.0820864 -0.408203 0.482012 -0.147779 -0.300475 0.556997" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00848528" fromto="-0.0820864 -0.408203 0.482012 -0.0929767 -0.296507 0.587381" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.244597 -0.0412054 -0.566642 0.417544" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.0412054 -0.566642 0.417544 -0.0589698 -0.618222 0.524255" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="-0.0589698 -0.618222 0.524255 -0.121477 -0.631566 0.594213" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.0589698 -0.618222 0.524255 -0.106991 -0.640297 0.581312" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.0589698 -0.618222 0.524255 -0.105408 -0.646768 0.574509" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="-0.0412054 -0.566642 0.417544 -0.0865947 -0.512782 0.527942" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.0865947 -0.512782 0.527942 -0.148787 -0.494296 0.598156" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.0865947 -0.512782 0.527942 -0.147284 -0.460599 0.581112" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="-0.0412054 -0.566642 0.417544 -0.076626 -0.506517 0.535463" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.076626 -0.506517 0.535463 -0.0591699 -0.461498 0.624258" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.076626 -0.506517 0.535463 -0.0713745 -0.459086 0.614668" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.012" fromto="0.01 -0.5 0.244597 0.0771107 -0.570853 0.413109" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="0.0771107 -0.570853 0.413109 0.169409 -0.530759 0.523747" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.169409 -0.530759 0.523747 0.2627 -0.527706 0.568226" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.169409 -0.530759 0.523747 0.2507 -0.54061 0.583595" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="0.0771107 -0.570853 0.413109 0.131711 -0.64464 0.491073" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.131711 -0.64464 0.491073 0.150239 -0.672848 0.567136" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.131711 -0.64464 0.491073 0.208143 -0.668115 0.515029" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="0.0771107 -0.570853 0.413109 0.0991835 -0.539483 0.527698" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.0991835 -0.539483 0.527698 0.0841612 -0.517462 0.613096" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.0991835 -0.539483 0.527698 0.130452 -0.479879 0.591399" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.003" fromto="0.01 -0.5 0.244597 0.0255881 -0.387946 0.697314" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0902528 0.0401593 0.001" pos="0.376229 -0.305599 0.524026" quat="0.937744 0.29121 0.18295 0.0486096" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0772584 0.0269418 0.001" pos="-0.200738 -0.274841 0.491475" quat="0.292507 -0.281294 0.160216 0.899802" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0949555 0.0341298 0.001" pos="0.275249 -0.234045 0.497591" quat="0.692098 0.0782823 0.454214 0.555483" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0884327 0.0347774 0.001" pos="-0.187293 -0.685199 0.534048" quat="0.256344 0.214721 0.106967 -0.936344" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0830606 0.0324132 0.001" pos="-0.168957 -0.633762 0.508361" quat="0.133342 0.169782 0.488238 -0.845587" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0629009 0.0269072 0.001" pos="0.278184 -0.420162 0.687078" quat="0.439156 0.506606 -0.397641 0.626398" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0419552 0.0151533 0.001" pos="0.242682 -0.672718 0.469976" quat="0.881795 -0.160143 0.442269 0.0344933" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.123198 0.039691 0.001" pos="-0.167421 -0.380994 0.633352" quat="0.341032 -0.0109058 -0.245913 0.907251" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.054475 0.0208398 0.001" pos="-0.12782 -0.579108 0.59007" quat="0.490437 0.107082 -0.181553 0.845603" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0936888 0.0298248 0.001" pos="-0.240856 -0.472519 0.5326" quat="0.0147592 0.206083 -0.0842309 -0.974791" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.118323 0.05 0.001" pos="-0.261075 -0.479767 0.531717" quat="-0.0160013 -0.239988 -0.314316 0.918344" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0430055 0.0163225 0.001" pos="-0.184013 -0.497331 0.596405" quat="0.338239 0.0530341 -0.66519 -0.663554" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.097879 0.0367753 0.001" pos="0.272518 -0.331612 0.669759" quat="0.305985 -0.616272 -0.292364 -0.664157" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0452435 0.015 0.001" pos="0.18319 -0.712149 0.538434" quat="0.860367 -0.264746 0.217238 -0.377473" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0459312 0.0196659 0.001" pos="-0.0990951 -0.244515 0.556204" quat="0.669119 0.045528 0.423766 0.608794" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.115532 0.0427335 0.001" pos="0.109729 -0.79457 0.558104" quat="0.593194 -0.0213441 0.0353117 -0.804002" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0705172 0.021322 0.001" pos="0.36051 -0.339231 0.577808" quat="0.989325 -0.0248272 -0.120051 -0.0787843" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0662401 0.029099 0.001" pos="-0.204412 -0.344931 0.523948" quat="0.0414384 0.0125093 0.533501 -0.844691" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.065033 0.0253386 0.001" pos="0.304055 -0.56211 0.583185" quat="0.758344 -0.365179 0.361396 -0.401189" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0635131 0.0264993 0.001" pos="0.211501 -0.562682 0.606998" quat="0.742395 -0.196626 -0.490648 -0.411645" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0763615 0.032641 0.001" pos="0.314532 -0.346743 0.638625" quat="0.798808 0.242886 -0.549671 0.0278209" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0907626 0.0388972 0.001" pos="-0.108585 -0.504301 0.695468" quat="0.82147 0.123464 -0.556118 0.0260014" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0559414 0.0209856 0.001" pos="-0.111124 -0.325664 0.644804" quat="0.516275 -0.316247 -0.517343 -0.604817" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0714664 0.0319016 0.001" pos="0.256157 -0.567534 0.632102" quat="0.692882 -0.0327725 -0.281426 -0.663054" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0661825 0.0257655 0.001" pos="-0.0916782 -0.392968 0.603037" quat="0.528026 -0.190445 -0.190349 0.80541" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.119665 0.039771 0.001" pos="0.312951 -0.65668 0.555538" quat="0.85264 0.0643194 0.0835722 -0.511745" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.113803 0.0363524 0.001" pos="0.24754 -0.221102 0.495148" quat="0.566873 -0.269882 0.0177619 0.778141" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0686277 0.0251034 0.001" pos="0.221066 -0.715898 0.556009" quat="0.941647 -0.19175 0.121285 -0.248642" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0931334 0.0376151 0.001" pos="-0.193182 -0.322622 0.651851" quat="0.22547 -0.486237 -0.181175 -0.824568" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.109437 0.0430617 0.001" pos="0.0213434 -0.267473 0.604143" quat="0.923431 0.31815 -0.058425 0.206498" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0578126 0.0223699 0.001" pos="-0.12737 -0.577399 0.599672" quat="0.531848 0.0548194 -0.322277 0.781198" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.043442 0.015 0.001" pos="0.277085 -0.549259 0.518727" quat="0.886157 0.236996 0.286424 -0.276622" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.10536 0.0414303 0.001" pos="0.258628 -0.661455 0.520358" quat="0.998104 -0.0548128 -0.00510817 -0.0275197" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.12436 0.0428981 0.001" pos="0.193751 -0.782416 0.461517" quat="0.745045 0.264772 -0.0339292 -0.611271" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0410155 0.0154482 0.001" pos="-0.127322 -0.536551 0.61952" quat="0.297046 -0.662699 0.200793 -0.657477" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.071929 0.0246461 0.001" pos="0.242162 -0.265215 0.564375" quat="0.492434 -0.0472346 -0.225255 0.839368" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0998787 0.0374337 0.001" pos="0.000731744 -0.308993 0.638576" quat="0.882703 -0.347615 -0.303243 -0.0896838" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0523307 0.0164383 0.001" pos="0.136529 -0.47897 0.630685" quat="0.93052 0.151711 -0.087942 0.32153" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0449614 0.015 0.001" pos="-0.0625289 -0.651357 0.602525" quat="0.834579 0.0189667 -0.484165 -0.262112" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0527798 0.0172733 0.001" pos="0.255671 -0.510834 0.666491" quat="0.325314 -0.538311 -0.197497 -0.751922" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0984705 0.0356169 0.001" pos="-0.144937 -0.736488 0.574499" quat="0.545316 0.212764 -0.252154 -0.770572" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.076227 0.0292487 0.001" pos="-0.228936 -0.460756 0.540426" quat="0.113408 0.199045 0.478626 -0.847607" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0401078 0.0175392 0.001" pos="0.320104 -0.352566 0.567728" quat="0.959988 -0.162477 -0.181854 -0.137673" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.124913 0.0458564 0.001" pos="-0.23539 -0.602554 0.604956" quat="0.410784 -0.115105 0.166532 -0.888974" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0994275 0.0419274 0.001" pos="-0.165588 -0.248009 0.463301" quat="0.554217 -0.207988 0.312041 0.743112" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0430854 0.018685 0.001" pos="-0.0440899 -0.265149 0.586566" quat="0.799112 -0.531261 -0.14965 0.2383" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0755255 0.0297286 0.001" pos="0.235416 -0.257647 0.526107" quat="0.499884 0.202866 0.526498 0.657085" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.116819 0.036582 0.001" pos="-0.168558 -0.239132 0.503414" quat="0.444638 -0.051393 0.338398 0.827734" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0740603 0.0286194 0.001" pos="0.118426 -0.5831 0.662587" quat="0.688065 -0.467906 -0.0270862 -0.553983" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0987722 0.032766 0.001" pos="0.38014 -0.313166 0.494236" quat="0.955276 0.0691404 0.266677 0.107472" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0926399 0.0297854 0.001" pos="0.343076 -0.353989 0.638757" quat="0.894255 -0.0135657 -0.421578 -0.149653" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0827698 0.0362271 0.001" pos="-0.031164 -0.556588 0.626723" quat="0.729521 -0.412118 -0.127582 -0.530736" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0678306 0.0263712 0.001" pos="0.341172 -0.308906 0.423728" quat="0.716892 -0.283273 0.439966 0.460708" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0581751 0.0222226 0.001" pos="0.249412 -0.503921 0.668863" quat="0.0997072 -0.623903 0.0201064 -0.774854" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0798128 0.0327439 0.001" pos="0.289018 -0.586881 0.626598" quat="0.743235 0.0485227 -0.160555 -0.647664" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0803535 0.0258296 0.001" pos="0.305777 -0.57619 0.505384" quat="0.910473 0.0256155 0.299608 -0.283934" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.124177 0.05 0.001" pos="0.293199 -0.309004 0.554903" quat="0.746582 0.0889427 0.298786 0.587734" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0634193 0.0240712 0.001" pos="-0.162339 -0.299062 0.554621" quat="0.193873 -0.00816226 0.0332898 0.980428" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0673718 0.0215173 0.001" pos="0.0346715 -0.460108 0.587017" quat="0.421194 0.00325459 0.0834618 0.903116" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0872633 0.0296048 0.001" pos="0.372976 -0.495199 0.560255" quat="0.955025 0.0402641 0.293711 -0.00636769" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0986331 0.0353887 0.001" pos="-0.0539939 -0.699344 0.662545" quat="0.852378 0.0779478 -0.444323 -0.264486" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.123811 0.0371954 0.001" pos="-0.0274397 -0.591808 0.607796" quat="0.211792 -0.169483 0.189508 -0.943667" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0407481 0.0152525 0.001" pos="0.12074 -0.643382 0.604143" quat="0.333891 0.352061 -0.0755259 0.871129" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0501028 0.0173048 0.001" pos="-0.110215 -0.41016 0.6012" quat="0.443561 0.0857149 0.313249 0.835333" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0771115 0.030697 0.001" pos="-0.147757 -0.236944 0.495075" quat="0.682599 -0.015344 0.422266 0.596251" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.122739 0.05 0.001" pos="-0.0454538 -0.488275 0.670801" quat="0.795499 0.282687 -0.471124 0.255561" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.109515 0.0373643 0.001" pos="-0.192522 -0.321283 0.646746" quat="0.150947 -0.268671 -0.332793 -0.891224" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0996882 0.0444459 0.001" pos="-0.185977 -0.234206 0.562425" quat="0.2977 -0.0769735 0.121444 0.94377" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0812765 0.0273218 0.001" pos="0.142192 -0.416402 0.525126" quat="0.608126 -0.489088 -0.092381 0.618419" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0686569 0.0292164 0.001" pos="0.261554 -0.34366 0.432487" quat="0.728924 0.129543 0.609651 0.283221" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0519937 0.0200376 0.001" pos="0.326469 -0.410419 0.563638" quat="0.913619 -0.0156721 0.352388 0.202181" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.105939 0.0389102 0.001" pos="-0.142377 -0.567147 0.657697" quat="0.486123 0.332935 -0.165902 0.790769" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0825879 0.0298477 0.001" pos="-0.17392 -0.334863 0.603375" quat="-0.0498296 -0.25562 0.250204 -0.932509" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0558678 0.0185608 0.001" pos="-0.161319 -0.517515 0.606305" quat="-0.117506 -0.45712 0.685684 -0.55414" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.115615 0.0349471 0.001" pos="0.0268342 -0.263549 0.600116" quat="0.969355 -0.115322 -0.12795 0.175159" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.118976 0.0394821 0.001" pos="-0.0914141 -0.363592 0.654717" quat="0.839718 0.0581484 -0.295852 0.451623" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.118711 0.05 0.001" pos="-0.108916 -0.751377 0.544727" quat="0.597779 -0.137975 0.168245 -0.771568" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0626871 0.0245252 0.001" pos="-0.204723 -0.504236 0.601688" quat="0.183812 -0.257899 0.364863 -0.875544" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.104149 0.0315395 0.001" pos="0.286867 -0.355503 0.526666" quat="0.79852 0.0909997 0.364571 0.47029" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0715093 0.0317896 0.001" pos="-0.155789 -0.70268 0.531855" quat="0.443037 0.111939 0.349829 -0.817807" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0629847 0.026333 0.001" pos="-0.132586 -0.444163 0.6089" quat="0.243707 0.122395 -0.0545774 0.960546" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.119695 0.0477736 0.001" pos="-0.196225 -0.460253 0.653926" quat="0.0913677 0.177148 -0.336662 0.920287" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0982087 0.0342048 0.001" pos="0.319596 -0.336764 0.394866" quat="0.793146 -0.0899944 0.554156 0.236075" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0569206 0.0184819 0.001" pos="0.196576 -0.339987 0.518764" quat="0.401032 -0.115349 -0.433527 0.798701" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0641191 0.0224645 0.001" pos="0.339056 -0.481913 0.63632" quat="0.510107 -0.770231 0.170502 -0.342732" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0657675 0.0232952 0.001" pos="0.273215 -0.369468 0.568542" quat="0.713158 -0.219065 0.0210153 0.665564" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0899895 0.0355233 0.001" pos="0.385816 -0.357389 0.412832" quat="0.850723 -0.251361 0.458358 0.0547344" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.11309 0.0455806 0.001" pos="0.0488367 -0.458998 0.687775" quat="0.2186 0.365917 -0.28811 0.857503" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0692319 0.0239496 0.001" pos="-0.173072 -0.372939 0.58013" quat="0.0678966 -0.400111 0.163587 -0.899189" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.103745 0.0381344 0.001" pos="0.195026 -0.518276 0.641817" quat="0.952069 0.208487 -0.212901 0.0690704" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0572829 0.021497 0.001" pos="-0.148502 -0.648427 0.519278" quat="0.15114 0.220856 0.226326 -0.936566" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0777674 0.0289803 0.001" pos="-0.208079 -0.508941 0.631835" quat="0.366106 -0.195685 -0.284938 -0.863993" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0882217 0.0305035 0.001" pos="0.0618887 -0.48289 0.659047" quat="0.0774516 0.443544 -0.0388887 0.892052" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0557237 0.0247253 0.001" pos="0.328749 -0.43876 0.559088" quat="0.878993 -0.372386 0.266248 0.13346" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0688151 0.0225384 0.001" pos="0.177817 -0.539199 0.60928" quat="0.896917 -0.250822 -0.2334 -0.279558" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.112924 0.0448376 0.001" pos="-0.0860961 -0.735261 0.652428" quat="0.660859 -0.412876 -0.00541423 -0.626713" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.124944 0.05 0.001" pos="0.262713 -0.411554 0.5774" quat="0.843253 0.043269 -0.095144 0.527257" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.104205 0.0431333 0.001" pos="0.256822 -0.44815 0.64797" quat="0.737493 0.200414 -0.264577 0.588165" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0703761 0.0212685 0.001" pos="-0.0427614 -0.690319 0.595214" quat="0.840253 -0.087687 -0.294997 -0.446389" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0801325 0.0339979 0.001" pos="0.243866 -0.705996 0.439712" quat="0.856969 0.105575 0.403489 -0.302747" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0812671 0.0274299 0.001" pos="-0.0118039 -0.516341 0.620632" quat="0.0290036 0.0269657 -0.623701 0.780659" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0713156 0.0271624 0.001" pos="-0.173874 -0.622401 0.535548" quat="0.00223949 -0.1915 -0.348449 0.917554" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.124342 0.05 0.001" pos="-0.0523003 -0.327051 0.574429" quat="0.737671 0.155835 0.317257 0.575243" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.112835 0.043928 0.001" pos="0.204829 -0.27657 0.61308" quat="0.387356 0.274751 -0.12444 0.871196" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0838893 0.0312951 0.001" pos="-0.141484 -0.546328 0.640182" quat="0.576521 0.257815 -0.0573862 0.773215" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0629462 0.0273915 0.001" pos="-0.0311457 -0.27738 0.546934" quat="0.916449 -0.193794 0.00647164 0.350033" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0970272 0.0364007 0.001" pos="-0.221345 -0.425883 0.550132" quat="0.384165 -0.114014 0.250628 0.881251" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0610573 0.0188084 0.001" pos="-0.160012 -0.262836 0.496403" quat="0.43863 -0.405471 0.0034368 0.801988" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0660806 0.0251594 0.001" pos="-0.0358171 -0.31472 0.633076" quat="0.909834 0.128236 -0.393869 0.0250159" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.110586 0.0440574 0.001" pos="0.273816 -0.654276 0.579611" quat="0.983601 -0.156625 -0.0609194 0.0654738" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.119209 0.0479054 0.001" pos="0.0591614 -0.440783 0.639913" quat="0.980524 0.157764 -0.0825942 0.0828313" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0772214 0.0316583 0.001" pos="0.212728 -0.453051 0.561642" quat="0.835887 0.501981 0.215035 0.0553939" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0895673 0.0320746 0.001" pos="0.322079 -0.501624 0.490718" quat="0.908336 -0.123682 0.352868 0.187382" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0432314 0.015 0.001" pos="0.29454 -0.556304 0.531871" quat="0.841789 0.349909 0.185751 -0.366678" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0943532 0.0343634 0.001" pos="-0.0955159 -0.377233 0.618122" quat="0.70526 0.451639 0.0637306 0.542742" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.115913 0.05 0.001" pos="-0.0531162 -0.671634 0.691921" quat="0.784973 -0.289028 -0.46384 -0.291775" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.119076 0.0495298 0.001" pos="0.31177 -0.628015 0.627642" quat="0.756019 -0.125376 0.0569622 -0.639899" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0414684 0.0161958 0.001" pos="-0.0412224 -0.289114 0.575494" quat="0.968184 -0.0709796 -0.0665097 0.230562" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0778467 0.034099 0.001" pos="0.334772 -0.281581 0.495176" quat="0.856713 -0.125119 0.312726 0.390629" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.113971 0.0355461 0.001" pos="0.388121 -0.368865 0.585613" quat="0.976535 -0.0969291 -0.157857 -0.109842" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0583696 0.0212645 0.001" pos="-0.18193 -0.371872 0.539813" quat="0.0724794 -0.170263 0.20409 -0.961304" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0640609 0.0251464 0.001" pos="-0.124238 -0.251839 0.505336" quat="0.743423 0.140677 0.417406 0.503293" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0875987 0.036593 0.001" pos="0.329194 -0.241478 0.512161" quat="0.719323 0.0152395 -0.0840556 0.689404" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0778724 0.0328379 0.001" pos="0.0219198 -0.579147 0.643858" quat="0.405923 -0.0116398 -0.384213 -0.829139" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0973632 0.0410462 0.001" pos="-0.201463 -0.668046 0.530126" quat="0.152866 0.252241 -0.11716 -0.948304" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0578427 0.0232735 0.001" pos="-0.197872 -0.34119 0.569718" quat="-0.0291425 -0.237197 0.588376 -0.772465" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0634194 0.0201796 0.001" pos="0.0963004 -0.410525 0.578234" quat="0.52972 -0.040555 0.0939941 0.841972" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.102908 0.0385243 0.001" pos="0.112188 -0.77275 0.524925" quat="0.534347 -0.305545 0.410509 -0.672755" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0855535 0.0356963 0.001" pos="-0.157294 -0.234959 0.486212" quat="0.472564 -0.442422 -0.0485387 0.760651" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.116556 0.0470534 0.001" pos="0.266334 -0.584263 0.713055" quat="0.640707 -0.0759329 -0.497013 -0.580265" material="leaf"/>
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
    <body name="avocado" pos="0.0457943 -0.345424 0.606662" quat="0.988327 0.136914 -0.06682 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0187704 0.0187704 0.0323572" pos="0 0 -0.000568373" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0183543 0.0183543 0.0321781" pos="0 0 0.00074745" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0309256 -0.000808282 -0.00178058 0.054157" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000808282 -0.00178058 0.054157 -0.00323313 -0.00712232 0.0773885" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00323313 -0.00712232 0.0773885 -0.00727454 -0.0160252 0.10062" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.00961474 -0.0277268 0.6403" xyaxes="-0.997044 -0.0768331 0 0.00510902 -0.0662985 0.997787" fovy="69.4"/>
  </worldbody>
</mujoco>
