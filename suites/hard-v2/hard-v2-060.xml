<mujoco model="hard-v2-060">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.309306" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.309306 -0.111933 -0.535641 0.520996" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.111933 -0.535641 0.520996 -0.288944 -0.567496 0.589035" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.288944 -0.567496 0.589035 -0.414155 -0.514951 0.655237" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.288944 -0.567496 0.589035 -0.423662 -0.568499 0.593144" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.111933 -0.535641 0.520996 -0.254552 -0.500885 0.644367" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="-0.254552 -0.500885 0.644367 -0.362245 -0.449037 0.685245" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.254552 -0.500885 0.644367 -0.388854 -0.488099 0.677704" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.254552 -0.500885 0.644367 -0.315163 -0.486451 0.769563" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.111933 -0.535641 0.520996 -0.160402 -0.544435 0.676296" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.160402 -0.544435 0.676296 -0.219325 -0.579698 0.749116" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.160402 -0.544435 0.676296 -0.2441 -0.537467 0.773806" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.160402 -0.544435 0.676296 -0.167882 -0.554203 0.803635" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.309306 -0.020946 -0.544368 0.459255" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="-0.020946 -0.544368 0.459255 -0.00642054 -0.538794 0.572498" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.00642054 -0.538794 0.572498 -0.0154492 -0.514074 0.640419" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.00642054 -0.538794 0.572498 -0.0129482 -0.506692 0.651541" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.00642054 -0.538794 0.572498 -0.0412499 -0.522182 0.654623" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="-0.020946 -0.544368 0.459255 -0.0749581 -0.476219 0.551951" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="-0.0749581 -0.476219 0.551951 -0.124613 -0.465277 0.626882" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.006" fromto="-0.0749581 -0.476219 0.551951 -0.0928228 -0.454474 0.628547" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.309306 0.0601319 -0.597571 0.537496" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="0.0601319 -0.597571 0.537496 0.0649341 -0.604836 0.706483" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="0.0649341 -0.604836 0.706483 0.0644238 -0.574034 0.837551" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="0.0649341 -0.604836 0.706483 0.103401 -0.59152 0.809978" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="0.0601319 -0.597571 0.537496 0.0335582 -0.649432 0.696332" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="0.0335582 -0.649432 0.696332 0.00949063 -0.735236 0.790472" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="0.0335582 -0.649432 0.696332 0.0584577 -0.639893 0.825187" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.012" fromto="0.01 -0.5 0.309306 0.12715 -0.430559 0.566606" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.12715 -0.430559 0.566606 0.217265 -0.471988 0.73839" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.217265 -0.471988 0.73839 0.252749 -0.546491 0.845822" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.217265 -0.471988 0.73839 0.303586 -0.542642 0.828342" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="0.12715 -0.430559 0.566606 0.20911 -0.429677 0.76461" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.20911 -0.429677 0.76461 0.225588 -0.438445 0.91199" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.20911 -0.429677 0.76461 0.323563 -0.450405 0.875002" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="0.12715 -0.430559 0.566606 0.182727 -0.449807 0.781036" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.182727 -0.449807 0.781036 0.244633 -0.497094 0.931578" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="0.182727 -0.449807 0.781036 0.162274 -0.408802 0.921384" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="0.182727 -0.449807 0.781036 0.178181 -0.488163 0.940144" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.012" fromto="0.01 -0.5 0.309306 0.0139327 -0.441012 0.443217" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.0069282" fromto="0.0139327 -0.441012 0.443217 -0.0360897 -0.388998 0.514375" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="-0.0360897 -0.388998 0.514375 -0.0336478 -0.348779 0.566011" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="-0.0360897 -0.388998 0.514375 -0.0877568 -0.352965 0.533968" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.0069282" fromto="0.0139327 -0.441012 0.443217 0.0451069 -0.347579 0.502351" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.004" fromto="0.0451069 -0.347579 0.502351 0.0563853 -0.262427 0.518198" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.004" fromto="0.0451069 -0.347579 0.502351 0.101843 -0.288428 0.520057" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.004" fromto="0.0451069 -0.347579 0.502351 0.0256578 -0.264511 0.526533" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.0069282" fromto="0.0139327 -0.441012 0.443217 0.0777398 -0.377312 0.496595" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.00489898" fromto="0.0777398 -0.377312 0.496595 0.119329 -0.355466 0.557388" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.00489898" fromto="0.0777398 -0.377312 0.496595 0.0964117 -0.312167 0.503147" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.003" fromto="0.0647391 -0.593064 0.756576 -0.0235263 -0.39206 0.708994" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0797421 0.0244858 0.001" pos="0.0597797 -0.251036 0.561389" quat="0.53512 0.163747 -0.348575 0.751884" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.10579 0.0373678 0.001" pos="0.218451 -0.411615 1.01281" quat="0.567316 0.264153 -0.248427 0.739364" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0704355 0.0226937 0.001" pos="-0.0268677 -0.237184 0.469532" quat="0.335014 -0.259363 0.280304 0.861351" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0518674 0.0188706 0.001" pos="0.18341 -0.424837 0.951112" quat="0.677064 0.275688 -0.0875567 0.676693" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0956687 0.0377961 0.001" pos="-0.0649433 -0.692325 0.854651" quat="0.113893 0.377207 0.160859 0.904913" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0891338 0.0357951 0.001" pos="0.104884 -0.488493 0.825046" quat="0.683942 0.198344 0.0959055 0.695475" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.102954 0.0323893 0.001" pos="0.160358 -0.282086 0.424668" quat="0.896009 -0.0483763 0.424932 0.119417" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.115321 0.035419 0.001" pos="-0.352464 -0.594337 0.708889" quat="0.42431 -0.252356 0.0036272 -0.869635" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0404228 0.0152714 0.001" pos="0.098522 -0.241105 0.547207" quat="0.935436 0.0714076 -0.262547 0.225677" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.121521 0.05 0.001" pos="0.253658 -0.660918 0.77955" quat="0.721391 0.082796 0.159259 -0.668862" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0461421 0.015 0.001" pos="-0.00309215 -0.251681 0.57627" quat="0.456309 0.222357 -0.619049 0.599265" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0921263 0.0399511 0.001" pos="0.18751 -0.314207 0.470408" quat="0.920108 0.342197 0.177317 0.0697241" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0991911 0.0306989 0.001" pos="0.00670098 -0.585597 0.862468" quat="0.00320262 0.322047 0.100336 0.941386" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.112351 0.0464342 0.001" pos="-0.45398 -0.509274 0.574224" quat="0.291585 0.348505 0.426235 -0.782206" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0836016 0.0289797 0.001" pos="-0.446698 -0.559971 0.642908" quat="0.45011 -0.0638597 0.496886 -0.739207" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0770919 0.0342538 0.001" pos="-0.0240993 -0.581958 0.848666" quat="0.0624086 -0.123262 -0.274059 -0.951737" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0673556 0.0248495 0.001" pos="-0.477 -0.557003 0.654832" quat="0.204976 0.366277 -0.290638 0.859858" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0983204 0.0403068 0.001" pos="0.353224 -0.559753 0.877172" quat="0.754121 -0.249356 0.179256 -0.580509" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.112903 0.0459932 0.001" pos="-0.245439 -0.461137 0.585134" quat="0.0531603 -0.157596 0.221423 0.96089" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.107739 0.0468506 0.001" pos="-0.431121 -0.456281 0.742947" quat="0.130858 -0.102471 0.0577167 0.984401" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0712116 0.0305813 0.001" pos="-0.267549 -0.617288 0.785469" quat="0.575846 0.0507643 -0.246379 -0.777896" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.120574 0.0403639 0.001" pos="0.134126 -0.247283 0.564256" quat="0.919526 -0.00109486 -0.225381 0.321984" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.110439 0.0431216 0.001" pos="0.185387 -0.574448 0.870759" quat="0.990819 -0.0208626 -0.1335 -0.00447923" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0953686 0.0349666 0.001" pos="0.232399 -0.546862 0.931503" quat="0.702462 0.193401 -0.295911 -0.617722" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0426712 0.015 0.001" pos="-0.0184003 -0.297558 0.544333" quat="0.79128 -0.0779035 0.180517 0.578983" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0798899 0.0243576 0.001" pos="-0.0357706 -0.478821 0.652028" quat="0.799204 0.381153 -0.433283 0.168111" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0779284 0.0288131 0.001" pos="0.35188 -0.369084 0.909941" quat="0.724204 0.357619 0.0311691 0.588783" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0669754 0.0217106 0.001" pos="0.0850751 -0.217383 0.485104" quat="0.638046 0.0365346 0.367581 0.675608" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.115666 0.0470888 0.001" pos="-0.44685 -0.436816 0.586421" quat="-0.176333 -0.381 -0.479411 0.770656" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.110839 0.0403935 0.001" pos="-0.429658 -0.528775 0.746004" quat="0.172003 0.060291 0.0578186 -0.981548" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0599326 0.0208583 0.001" pos="0.291457 -0.490747 0.775342" quat="0.889255 0.0981246 0.142908 -0.42329" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0736969 0.0311673 0.001" pos="0.138492 -0.620624 0.827506" quat="0.359779 -0.887218 0.126982 -0.259383" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0701307 0.0216567 0.001" pos="-0.442188 -0.577945 0.516245" quat="-0.00786835 0.534882 -0.117495 -0.836681" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.121092 0.05 0.001" pos="-0.353582 -0.321662 0.718959" quat="0.7077 0.0530079 -0.138392 0.690795" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.105412 0.03615 0.001" pos="0.165091 -0.573167 0.980415" quat="0.369048 -0.183067 -0.100237 -0.905673" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0476092 0.0182157 0.001" pos="-0.223836 -0.487905 0.798606" quat="0.637773 0.425726 -0.0170955 0.641647" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0760922 0.0232318 0.001" pos="-0.410919 -0.406632 0.691902" quat="0.534156 0.163171 0.0753354 0.826062" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0783997 0.0342389 0.001" pos="-0.380169 -0.409587 0.64785" quat="0.540732 -0.00878927 0.165538 0.824699" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0726057 0.0287423 0.001" pos="-0.45903 -0.582216 0.659421" quat="0.34933 -0.14539 0.158762 -0.911934" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.102094 0.0450901 0.001" pos="0.0325299 -0.213017 0.504741" quat="0.583552 -0.112944 -0.121605 0.794936" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0648984 0.0259937 0.001" pos="-0.169954 -0.541351 0.788781" quat="0.768615 0.214478 -0.510365 0.320559" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0634047 0.0229927 0.001" pos="0.0593975 -0.484314 0.654677" quat="0.689714 0.691596 0.0508506 0.208337" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0968126 0.0426842 0.001" pos="-0.338332 -0.381816 0.754675" quat="0.592581 0.0569723 0.0431052 0.802337" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.106344 0.0427807 0.001" pos="-0.00378992 -0.228408 0.636791" quat="0.19642 0.581015 0.00741274 0.789801" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.111745 0.0379104 0.001" pos="-0.0754695 -0.637667 0.673187" quat="0.471968 -0.318116 0.180416 -0.802184" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0693137 0.0299795 0.001" pos="-0.394393 -0.577783 0.692486" quat="0.29804 -0.456637 -0.0248189 -0.837877" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0954884 0.0302239 0.001" pos="0.103373 -0.227378 0.608948" quat="0.664435 0.281094 -0.362079 0.590263" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0782194 0.0310484 0.001" pos="-0.442972 -0.498077 0.550439" quat="0.488043 -0.148318 0.207111 0.834818" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0576173 0.0221384 0.001" pos="0.296063 -0.508047 0.895838" quat="0.519741 -0.407181 0.0768013 -0.747111" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0758228 0.0329317 0.001" pos="0.212796 -0.570725 0.936995" quat="0.784585 -0.272133 0.165044 -0.5321" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0710062 0.0265458 0.001" pos="0.338529 -0.543808 0.851436" quat="0.85659 0.514727 -0.0199553 0.0301955" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0959155 0.0362595 0.001" pos="-0.190702 -0.531045 0.838605" quat="0.747828 0.177341 -0.51174 0.38396" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.109512 0.0450254 0.001" pos="0.123189 -0.754089 0.809137" quat="0.907518 -0.322794 -0.121429 -0.239729" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.077456 0.0238986 0.001" pos="0.164043 -0.325568 0.885963" quat="0.594118 -0.363454 -0.345262 0.629062" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0565226 0.0198512 0.001" pos="0.160235 -0.337387 0.918035" quat="0.681114 0.147741 0.184676 0.69293" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0699065 0.0283549 0.001" pos="-0.0126096 -0.54617 0.829293" quat="0.165321 0.136152 0.293041 0.931804" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.111878 0.0380151 0.001" pos="-0.177433 -0.362866 0.610445" quat="0.399982 -0.056483 0.0128073 0.914691" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0514848 0.021653 0.001" pos="0.307138 -0.384306 0.838215" quat="0.860117 0.0469282 -0.0607283 0.50429" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.115799 0.0367622 0.001" pos="0.293173 -0.412938 0.871152" quat="0.888 0.371548 -0.111255 0.247041" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0536258 0.0215873 0.001" pos="-0.0935035 -0.495287 0.67945" quat="0.755716 -0.385982 -0.295935 -0.438559" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0524353 0.0230564 0.001" pos="-0.245203 -0.614611 0.700215" quat="0.36286 0.248581 -0.00653283 -0.898052" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.111062 0.0348462 0.001" pos="0.00402635 -0.552466 0.87281" quat="0.217918 0.263982 -0.162342 0.925457" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0759056 0.031744 0.001" pos="0.229401 -0.430423 0.991469" quat="0.496942 0.411424 -0.0308243 0.763432" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.107299 0.0387145 0.001" pos="-0.345581 -0.593353 0.734622" quat="0.182308 0.227761 -0.268287 -0.918102" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.116212 0.043096 0.001" pos="0.0990484 -0.535601 0.713491" quat="0.94108 0.202844 -0.263819 -0.0601912" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0626175 0.0272722 0.001" pos="0.118203 -0.537113 0.945716" quat="0.334787 0.0393353 -0.2149 -0.916618" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.109805 0.0391268 0.001" pos="0.210846 -0.594921 0.883447" quat="0.773094 0.162735 -0.135647 -0.597865" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0590103 0.0226579 0.001" pos="-0.0759489 -0.521854 0.633426" quat="0.793077 -0.0285659 -0.418436 -0.441729" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.109674 0.0342538 0.001" pos="0.341908 -0.468498 0.852134" quat="0.954345 -0.0717969 -0.225389 0.1824" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0486196 0.0183557 0.001" pos="-0.355483 -0.43819 0.737649" quat="0.253284 0.587088 -0.0668987 0.765963" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.122625 0.0453405 0.001" pos="0.327649 -0.396277 0.892953" quat="0.929167 -0.175873 -0.146479 0.290279" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0819162 0.0253153 0.001" pos="0.0671191 -0.544588 0.840513" quat="0.722199 -0.152034 -0.242071 0.629854" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0625358 0.0245858 0.001" pos="0.231805 -0.619174 0.828781" quat="0.524557 0.29964 -0.226878 -0.763925" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.110236 0.0332762 0.001" pos="0.223452 -0.613689 0.871395" quat="0.398826 -0.330654 0.0463289 -0.854084" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0564268 0.0217523 0.001" pos="-0.0553423 -0.315605 0.568419" quat="0.462719 0.574041 0.146693 0.659431" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.123766 0.0389969 0.001" pos="-0.0720258 -0.236857 0.608317" quat="0.718262 -0.201943 -0.497414 0.442603" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0575019 0.0176215 0.001" pos="0.101707 -0.442592 0.942512" quat="0.258091 -0.125289 -0.102168 -0.952499" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.106228 0.0387836 0.001" pos="0.140661 -0.215487 0.447996" quat="0.880039 -0.275272 0.226665 0.313655" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0712995 0.0308807 0.001" pos="-0.174809 -0.457842 0.61219" quat="0.0102764 0.0116604 0.0295094 0.999444" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0787764 0.0322716 0.001" pos="-0.469234 -0.57644 0.625906" quat="0.290051 0.128171 -0.0715243 -0.945689" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0555959 0.0207569 0.001" pos="-0.146148 -0.370133 0.498966" quat="0.138371 0.248193 0.0595786 -0.956924" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0995786 0.030404 0.001" pos="0.359783 -0.57403 0.822754" quat="0.950831 -0.265913 0.112619 -0.111923" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0952602 0.0349219 0.001" pos="0.0718666 -0.21048 0.610811" quat="0.841865 0.0284227 -0.443634 0.306014" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0892148 0.0353863 0.001" pos="-0.23765 -0.439123 0.767826" quat="0.581381 0.278832 0.175324 0.743983" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.122915 0.05 0.001" pos="0.322753 -0.652835 0.756005" quat="0.666396 0.413124 -0.0602138 -0.617753" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0875816 0.0340064 0.001" pos="-0.133136 -0.544133 0.623477" quat="0.0966939 0.0357353 0.197628 -0.974842" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.119506 0.05 0.001" pos="0.41272 -0.418177 0.787322" quat="0.89474 0.364842 0.257415 0.00823406" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0504151 0.0195493 0.001" pos="-0.457263 -0.624413 0.588274" quat="0.417709 0.26208 -0.39668 -0.77426" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.084604 0.0371619 0.001" pos="-0.0523872 -0.699766 0.859999" quat="0.0721359 0.429159 0.270552 0.858732" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0762546 0.0267172 0.001" pos="0.0964735 -0.235078 0.451919" quat="0.715352 -0.119395 0.404771 0.556935" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.103655 0.0360892 0.001" pos="0.287306 -0.502877 0.975058" quat="0.415325 -0.418002 -0.238137 -0.772056" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0892727 0.0275713 0.001" pos="-0.092967 -0.446388 0.633445" quat="0.329501 -0.0528829 -0.068808 0.940158" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0414045 0.015487 0.001" pos="0.299764 -0.444564 0.921832" quat="-0.026875 0.592725 0.104286 0.798173" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0786262 0.0296722 0.001" pos="0.136823 -0.235824 0.546753" quat="0.945567 -0.20322 -0.202847 0.153162" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.124131 0.0374738 0.001" pos="-0.115949 -0.247248 0.52581" quat="0.437388 0.119483 0.471509 0.756369" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0809582 0.0268952 0.001" pos="0.0337578 -0.241837 0.521482" quat="0.411481 0.0649515 -0.0893697 0.904698" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0433884 0.017209 0.001" pos="0.0759377 -0.356943 0.589722" quat="-0.13271 0.452496 0.321887 0.82099" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0740444 0.0237827 0.001" pos="-0.0914581 -0.397722 0.674484" quat="0.823294 -0.0914081 -0.371247 0.419532" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.110947 0.0489864 0.001" pos="0.0346478 -0.258719 0.418688" quat="0.452348 -0.280643 0.210328 0.819989" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0856756 0.0384289 0.001" pos="-0.448464 -0.495619 0.54167" quat="0.315065 -0.405064 -0.253732 0.819925" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0724828 0.0246599 0.001" pos="0.214231 -0.341595 0.917067" quat="0.825198 0.323452 0.111434 0.449454" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0816076 0.033855 0.001" pos="-0.466174 -0.530041 0.515383" quat="0.158827 -0.504727 -0.130517 0.838445" material="leaf"/>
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
    <body name="avocado" pos="-0.0048972 -0.375568 0.597058" quat="0.989662 -0.00440164 -0.14335 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0176152 0.0176152 0.0168551" pos="0 0 -0.00429168" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0130241 0.0130241 0.0155029" pos="0 0 0.00564385" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0191468 0.00154177 -0.00194337 0.0502556" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00154177 -0.00194337 0.0502556 0.0061671 -0.00777349 0.0813645" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.0061671 -0.00777349 0.0813645 0.013876 -0.0174904 0.112473" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0187653 0.0190316 0.57651" xyaxes="-0.999322 -0.0368178 0 -0.00341035 0.0925651 0.995701" fovy="69.4"/>
  </worldbody>
</mujoco>
