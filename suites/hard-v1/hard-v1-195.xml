<mujoco model="hard-v1-195">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.302214" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.302214 0.0585347 -0.641406 0.54921" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0585347 -0.641406 0.54921 0.184785 -0.665713 0.715315" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.184785 -0.665713 0.715315 0.291452 -0.612717 0.812532" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.184785 -0.665713 0.715315 0.309726 -0.683658 0.807343" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.184785 -0.665713 0.715315 0.286278 -0.702785 0.802039" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0585347 -0.641406 0.54921 0.133519 -0.794769 0.691687" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.133519 -0.794769 0.691687 0.107225 -0.914726 0.818774" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="0.133519 -0.794769 0.691687 0.252019 -0.854222 0.795876" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.302214 0.0964255 -0.553166 0.455348" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.0964255 -0.553166 0.455348 0.103562 -0.549077 0.575464" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.103562 -0.549077 0.575464 0.133981 -0.502616 0.64445" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.103562 -0.549077 0.575464 0.0883133 -0.510265 0.650365" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.103562 -0.549077 0.575464 0.160206 -0.519656 0.633689" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.0964255 -0.553166 0.455348 0.228559 -0.564026 0.495271" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.228559 -0.564026 0.495271 0.302901 -0.600985 0.515938" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.228559 -0.564026 0.495271 0.331159 -0.534702 0.501798" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.228559 -0.564026 0.495271 0.332932 -0.571849 0.480487" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.0964255 -0.553166 0.455348 0.170042 -0.63276 0.511963" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.170042 -0.63276 0.511963 0.202168 -0.668588 0.596434" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.170042 -0.63276 0.511963 0.256403 -0.645065 0.521497" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.170042 -0.63276 0.511963 0.233859 -0.695303 0.509045" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.302214 0.0367503 -0.431965 0.458245" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="0.0367503 -0.431965 0.458245 0.00510808 -0.345775 0.533362" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.00510808 -0.345775 0.533362 0.00911486 -0.288123 0.605448" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.00510808 -0.345775 0.533362 0.00907273 -0.293819 0.594525" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.00510808 -0.345775 0.533362 0.0199472 -0.273581 0.56088" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="0.0367503 -0.431965 0.458245 0.0682209 -0.328474 0.519642" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.0682209 -0.328474 0.519642 0.100542 -0.283627 0.586043" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.0682209 -0.328474 0.519642 0.0553365 -0.275583 0.532767" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.0682209 -0.328474 0.519642 0.110919 -0.279688 0.547593" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="0.0367503 -0.431965 0.458245 -0.00778644 -0.33088 0.533905" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.00778644 -0.33088 0.533905 -0.00325993 -0.273757 0.579681" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.00778644 -0.33088 0.533905 -0.0556609 -0.276036 0.573221" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.012" fromto="0.01 -0.5 0.302214 -0.0375831 -0.495778 0.502388" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="-0.0375831 -0.495778 0.502388 -0.0634473 -0.526193 0.625877" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="-0.0634473 -0.526193 0.625877 -0.0508838 -0.538776 0.70323" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="-0.0634473 -0.526193 0.625877 -0.0574863 -0.491536 0.716407" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="-0.0375831 -0.495778 0.502388 -0.0572521 -0.392457 0.606888" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="-0.0572521 -0.392457 0.606888 -0.11084 -0.35472 0.680935" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="-0.0572521 -0.392457 0.606888 -0.0823886 -0.359157 0.716238" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.0069282" fromto="-0.0375831 -0.495778 0.502388 -0.0432559 -0.412471 0.604476" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="-0.0432559 -0.412471 0.604476 -0.0817153 -0.342453 0.67025" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="-0.0432559 -0.412471 0.604476 -0.0140065 -0.334133 0.663335" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.012" fromto="0.01 -0.5 0.302214 -0.0403823 -0.584421 0.469183" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.0069282" fromto="-0.0403823 -0.584421 0.469183 -0.0255104 -0.543972 0.598774" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="-0.0255104 -0.543972 0.598774 -0.0523845 -0.54542 0.685007" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00489898" fromto="-0.0255104 -0.543972 0.598774 -0.027045 -0.539908 0.706122" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.0069282" fromto="-0.0403823 -0.584421 0.469183 -0.166248 -0.583448 0.555449" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.00489898" fromto="-0.166248 -0.583448 0.555449 -0.21333 -0.587693 0.653774" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.00489898" fromto="-0.166248 -0.583448 0.555449 -0.226873 -0.585442 0.638449" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.0069282" fromto="-0.0403823 -0.584421 0.469183 -0.150494 -0.541056 0.562497" material="bark"/>
    <geom name="branch_51" type="capsule" size="0.00489898" fromto="-0.150494 -0.541056 0.562497 -0.186344 -0.470598 0.631753" material="bark"/>
    <geom name="branch_52" type="capsule" size="0.00489898" fromto="-0.150494 -0.541056 0.562497 -0.21886 -0.540098 0.632199" material="bark"/>
    <geom name="branch_53" type="capsule" size="0.003" fromto="-0.0166755 -0.341281 0.657964 -0.0118387 -0.339145 0.652718" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.114092 0.0472732 0.001" pos="0.190879 -0.419637 0.570609" quat="0.663038 -0.56382 -0.104814 0.481146" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.102313 0.0346722 0.001" pos="0.388886 -0.544127 0.400107" quat="0.844871 -0.17953 0.500503 0.0588079" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.096981 0.0379569 0.001" pos="0.299444 -0.848289 0.69507" quat="0.952598 0.061661 0.282188 -0.0955221" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0465236 0.0185306 0.001" pos="0.00143846 -0.486214 0.710597" quat="0.989787 -0.0839776 -0.0798233 0.0830469" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0492862 0.0177987 0.001" pos="-0.276726 -0.621363 0.620615" quat="0.294494 0.141602 -0.0088542 -0.945063" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0780049 0.0321769 0.001" pos="0.0108853 -0.321171 0.645849" quat="0.689847 0.335697 -0.620666 0.161842" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0509216 0.0211725 0.001" pos="0.0583465 -0.863973 0.746563" quat="0.128176 -0.0182096 0.169473 -0.976995" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.114907 0.0350411 0.001" pos="0.3047 -0.473318 0.403215" quat="0.62938 -0.504823 0.112054 0.580068" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0529559 0.0227973 0.001" pos="0.0968001 -0.445904 0.648852" quat="0.474941 -0.0293415 -0.122001 0.871026" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.114143 0.0401093 0.001" pos="0.222068 -0.6153 0.694543" quat="0.786773 -0.347133 -0.0768452 -0.504562" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0920349 0.0278398 0.001" pos="-0.293111 -0.608409 0.599086" quat="0.33065 0.183636 -0.0757084 -0.922614" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.105009 0.042845 0.001" pos="-0.207171 -0.314576 0.624844" quat="0.116539 -0.265933 -0.263841 0.91983" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0675271 0.0274184 0.001" pos="0.246918 -0.703045 0.433441" quat="0.79996 -0.109954 0.58603 -0.0674028" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0909712 0.0351553 0.001" pos="-0.144269 -0.439922 0.698398" quat="0.28511 0.134567 0.257157 0.913496" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.104018 0.0355411 0.001" pos="0.284743 -0.812363 0.77549" quat="0.7617 -0.0156909 0.0622433 -0.644742" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0752751 0.0227064 0.001" pos="0.310956 -0.577483 0.584538" quat="0.838422 -0.202412 -0.499119 -0.0834187" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0839305 0.0311462 0.001" pos="-0.131088 -0.32262 0.550994" quat="0.11832 0.0175137 0.0777383 -0.989773" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.113532 0.0405582 0.001" pos="0.0130991 -0.323678 0.684419" quat="0.659987 -0.368445 -0.49797 -0.425078" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0652102 0.0273558 0.001" pos="0.229399 -0.91917 0.837154" quat="0.596784 0.0533615 -0.487919 -0.634773" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.109266 0.0454244 0.001" pos="-0.334632 -0.632528 0.598287" quat="0.172823 0.191184 -0.124867 -0.958117" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.117535 0.0483963 0.001" pos="0.225977 -0.813789 0.558799" quat="0.666462 -0.207356 -0.0584177 -0.713736" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0449476 0.0177308 0.001" pos="0.00971954 -0.561366 0.670891" quat="0.905081 -0.279424 -0.228597 -0.22471" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0426556 0.0165912 0.001" pos="0.221777 -0.591977 0.792924" quat="0.458329 0.382385 0.117423 0.79368" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0941105 0.036053 0.001" pos="0.267896 -0.660205 0.896425" quat="0.438764 -0.541215 -0.233505 -0.678269" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.119546 0.05 0.001" pos="0.359456 -0.621382 0.422097" quat="0.806538 0.411198 0.14718 -0.398435" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.111747 0.0337621 0.001" pos="-0.103627 -0.255289 0.643788" quat="0.402484 -0.0907417 -0.130501 0.901522" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0433918 0.0169978 0.001" pos="0.050839 -0.258424 0.577462" quat="0.926957 -0.0143304 0.121923 0.354515" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.111385 0.0378088 0.001" pos="-0.0463202 -0.178781 0.500651" quat="0.693476 -0.12701 0.24483 0.665596" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0739257 0.0249634 0.001" pos="0.0278497 -0.468569 0.726308" quat="0.773028 0.618259 0.0375618 0.137012" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0531436 0.0222922 0.001" pos="-0.196908 -0.61837 0.690038" quat="0.814245 -0.238473 -0.348119 -0.398684" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0935061 0.0364231 0.001" pos="0.248339 -0.569848 0.897881" quat="0.331611 0.469632 -0.119995 0.809371" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.113411 0.0353843 0.001" pos="-0.167879 -0.701067 0.667908" quat="0.755575 0.199 -0.385794 -0.490581" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0464716 0.0208488 0.001" pos="-0.120272 -0.402043 0.738698" quat="0.405322 -0.166074 -0.0840013 -0.895029" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0815814 0.0253799 0.001" pos="0.354778 -0.611195 0.39841" quat="0.805135 0.0380508 0.520902 -0.281016" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0980472 0.030269 0.001" pos="-0.181345 -0.581508 0.72824" quat="0.788875 0.16868 -0.581062 -0.107656" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0580959 0.0254872 0.001" pos="0.132868 -0.335444 0.617875" quat="0.873813 0.0148584 -0.355097 -0.331867" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.109856 0.0338892 0.001" pos="0.0872105 -0.359835 0.726133" quat="0.841246 -0.454159 -0.207768 -0.207071" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0825432 0.0329958 0.001" pos="-0.120757 -0.554413 0.728975" quat="0.0270654 -0.137489 0.359156 -0.922698" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0855035 0.0307594 0.001" pos="-0.052725 -0.57143 0.775866" quat="0.723826 -0.0248134 -0.407496 -0.556243" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.11005 0.0353284 0.001" pos="-0.154116 -0.491096 0.749422" quat="0.650799 -0.448488 -0.445617 -0.42041" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.118718 0.0471052 0.001" pos="-0.292909 -0.650549 0.618125" quat="0.457758 -0.11651 0.323634 -0.819844" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0969196 0.0300402 0.001" pos="-0.245799 -0.460896 0.557316" quat="0.409544 -0.0642094 0.15906 0.89602" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.104454 0.0324699 0.001" pos="-0.150514 -0.421436 0.711885" quat="0.335048 0.0471617 0.0136676 0.940921" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0738527 0.0326929 0.001" pos="-0.247332 -0.50827 0.653435" quat="0.52792 -0.000681049 -0.115971 0.841339" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0728799 0.0280292 0.001" pos="0.133012 -0.965732 0.754721" quat="0.774857 0.113446 0.174332 -0.596938" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.115011 0.05 0.001" pos="0.130187 -0.282216 0.576279" quat="0.91963 0.358855 0.0106244 0.159347" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.102226 0.0400591 0.001" pos="0.059175 -0.249788 0.668755" quat="0.809631 -0.108697 -0.574771 0.0481791" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0544193 0.0177118 0.001" pos="0.135446 -0.573262 0.660712" quat="0.733101 -0.0120684 -0.561936 -0.382943" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0590602 0.0254064 0.001" pos="-0.122975 -0.459332 0.729017" quat="0.222158 0.0922694 0.0198183 0.970433" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.1111 0.0398626 0.001" pos="0.391179 -0.758652 0.747096" quat="0.894625 0.152166 0.204121 -0.367186" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0746258 0.0333091 0.001" pos="0.0962751 -0.430016 0.617767" quat="0.573813 0.0282926 0.139448 0.806531" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0787824 0.0257765 0.001" pos="-0.0266525 -0.310039 0.66642" quat="0.860792 0.00684727 -0.240152 0.448684" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0674651 0.0278885 0.001" pos="0.0529478 -0.547231 0.686325" quat="0.986834 0.087112 -0.134226 -0.0235353" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0476256 0.0176454 0.001" pos="0.275655 -0.857771 0.738058" quat="0.943387 -0.0203104 0.304163 -0.130741" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.10418 0.0424866 0.001" pos="0.39266 -0.623329 0.752229" quat="0.889481 -0.301286 0.123131 0.320763" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0476793 0.0194118 0.001" pos="-0.148515 -0.604507 0.649688" quat="0.518213 -0.757528 -0.0695388 -0.390859" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0760447 0.0338733 0.001" pos="0.241218 -0.537505 0.598442" quat="0.972793 0.102494 0.174497 -0.112782" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0520637 0.0208625 0.001" pos="0.316725 -0.556518 0.786064" quat="0.793227 0.243338 0.375475 0.413034" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0637094 0.0193218 0.001" pos="-0.0124609 -0.427932 0.707829" quat="0.855022 0.235552 0.172488 0.428603" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.098724 0.0370453 0.001" pos="0.402142 -0.58955 0.431896" quat="0.849021 -0.30207 0.411011 -0.137797" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0934142 0.0326875 0.001" pos="0.213815 -0.890841 0.88721" quat="0.259659 -0.527251 -0.056593 -0.807082" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.076069 0.0338786 0.001" pos="0.339318 -0.562265 0.544292" quat="0.933296 -0.170941 -0.314335 -0.0305237" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.117446 0.0371885 0.001" pos="-0.248183 -0.664299 0.651797" quat="0.592765 -0.0911519 -0.0529838 -0.798445" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0486399 0.0199018 0.001" pos="0.249409 -0.685561 0.799431" quat="0.780864 -0.216963 -0.296369 -0.505315" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0977147 0.0337263 0.001" pos="0.103555 -0.671431 0.637299" quat="-0.0987343 -0.316549 0.46318 -0.821896" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0511091 0.0183306 0.001" pos="0.0629122 -0.287833 0.640235" quat="0.00413587 -0.464094 0.0606729 -0.883696" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0878323 0.0355997 0.001" pos="-0.201676 -0.51916 0.713093" quat="0.0478927 -0.625733 0.220915 -0.746566" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.11699 0.0365472 0.001" pos="-0.0464471 -0.397915 0.775616" quat="0.757708 -0.317421 -0.455724 -0.342691" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0710038 0.0306984 0.001" pos="-0.137898 -0.50876 0.724851" quat="0.0125963 -0.205042 0.154311 -0.96643" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.113368 0.0375743 0.001" pos="-0.209278 -0.375561 0.726654" quat="0.0694952 -0.0305283 -0.150809 -0.985644" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0649921 0.0207895 0.001" pos="0.0315193 -0.23133 0.526371" quat="0.841687 -0.131409 0.221936 0.474382" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0827532 0.0369541 0.001" pos="-0.0610546 -0.416648 0.725688" quat="0.722378 -0.277384 -0.440125 -0.455542" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0968776 0.0417017 0.001" pos="-0.308793 -0.594135 0.567789" quat="-0.0106417 0.190106 -0.27402 -0.942687" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0685397 0.0251095 0.001" pos="0.0540208 -0.902163 0.733737" quat="0.267416 0.183633 -0.120604 -0.938202" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.10785 0.0355173 0.001" pos="-0.147246 -0.263131 0.685064" quat="0.468888 0.0379876 0.203468 0.858663" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0527253 0.0201375 0.001" pos="0.111482 -0.222571 0.560193" quat="0.685064 -0.342398 -0.0587828 0.640309" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.061864 0.0215304 0.001" pos="-0.110392 -0.377297 0.727548" quat="0.33348 -0.421201 -0.214968 -0.815579" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0705584 0.027603 0.001" pos="0.275511 -0.801777 0.859263" quat="0.785477 0.142522 -0.388024 0.460599" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0444983 0.0179295 0.001" pos="-0.105486 -0.557712 0.702671" quat="0.148606 -0.218671 0.221515 -0.938632" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.124031 0.0470661 0.001" pos="0.076178 -1.0331 0.752788" quat="0.417453 0.462684 -0.252091 -0.740342" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.111339 0.0447567 0.001" pos="0.111027 -0.222018 0.574242" quat="0.948757 -0.0579292 0.0660755 0.303542" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0635961 0.0212888 0.001" pos="-0.218127 -0.51057 0.630533" quat="0.587578 0.263822 0.0982882 0.75861" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.111825 0.0477066 0.001" pos="0.311009 -0.594424 0.887397" quat="0.589546 0.463533 -0.0919687 0.655068" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.108241 0.0399359 0.001" pos="0.0877068 -0.688115 0.616205" quat="0.0598274 -0.31925 0.325875 -0.887866" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0808434 0.0322784 0.001" pos="0.301323 -0.651872 0.698747" quat="0.966541 -0.0569702 0.250101 0.00179829" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0445663 0.015 0.001" pos="0.0695637 -0.293032 0.544172" quat="0.918997 0.36674 0.0755967 0.123416" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0921674 0.0356002 0.001" pos="-0.122646 -0.497368 0.726454" quat="0.146352 0.179937 0.375654 0.897267" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.108399 0.0379908 0.001" pos="0.286877 -0.638845 0.618227" quat="0.798695 0.385201 -0.415402 0.202851" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0908949 0.0305416 0.001" pos="0.306508 -0.655874 0.428834" quat="0.795894 0.321136 0.450505 -0.245904" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0728776 0.0307723 0.001" pos="-0.200332 -0.509723 0.658951" quat="0.726554 0.150167 -0.219098 0.633691" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.115875 0.0450708 0.001" pos="0.363938 -0.417721 0.453123" quat="0.756084 -0.231441 0.0594427 0.609293" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0602147 0.0243281 0.001" pos="-0.0726266 -0.293058 0.679134" quat="0.346862 0.0143408 -0.325623 0.87946" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.122117 0.05 0.001" pos="-0.2748 -0.390762 0.563909" quat="0.257014 -0.333746 -0.189232 0.886989" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0437607 0.01515 0.001" pos="0.0577298 -0.299588 0.615368" quat="0.220704 -0.405443 -0.368981 -0.806697" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0654484 0.0221509 0.001" pos="0.241356 -0.78313 0.701369" quat="0.924134 -0.296565 0.0790184 0.227558" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0447077 0.0169354 0.001" pos="-0.154525 -0.575304 0.659283" quat="0.91634 -0.0932561 -0.384756 0.0598898" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0985338 0.0335693 0.001" pos="0.0807186 -0.374323 0.680053" quat="0.956073 0.2297 -0.182092 -0.00223645" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.101548 0.0445757 0.001" pos="0.319707 -0.439208 0.463493" quat="0.787328 0.0685435 0.243631 0.562193" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0687193 0.0290816 0.001" pos="-0.12049 -0.427576 0.632837" quat="0.917066 0.0814649 -0.0691018 0.384158" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0793491 0.0346667 0.001" pos="-0.170044 -0.668949 0.650708" quat="0.689566 -0.386555 0.0493929 -0.610437" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.100292 0.0430226 0.001" pos="0.0260983 -0.912916 0.724956" quat="0.21715 0.207269 -0.286772 -0.909751" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0464909 0.0199738 0.001" pos="0.157761 -0.490949 0.580567" quat="0.806344 -0.432447 0.0236268 0.402791" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0635861 0.0239428 0.001" pos="0.3256 -0.559765 0.769091" quat="0.866689 -0.0606071 0.249497 0.427702" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.119447 0.05 0.001" pos="0.138964 -0.390806 0.637081" quat="0.672899 0.00317371 -0.0638515 0.736967" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0654819 0.0268266 0.001" pos="0.307036 -0.773778 0.775913" quat="0.812965 -0.0465952 0.195116 -0.546669" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.067211 0.0236437 0.001" pos="0.326903 -0.609231 0.80713" quat="0.844419 0.129239 -0.0283015 0.519089" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.101355 0.0322994 0.001" pos="-0.159482 -0.452611 0.688541" quat="0.379473 -0.206525 0.0246443 -0.901521" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.117171 0.05 0.001" pos="-0.250566 -0.713538 0.669451" quat="0.598482 -0.0309121 -0.0578488 -0.798447" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0572603 0.0180949 0.001" pos="0.148878 -0.711932 0.606947" quat="0.387962 -0.109772 -0.143914 -0.903728" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.1141 0.05 0.001" pos="-0.342891 -0.620268 0.593801" quat="0.198114 0.106831 0.391794 -0.892096" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.11639 0.0457628 0.001" pos="0.094301 -0.281122 0.611156" quat="0.934218 0.198488 0.247263 0.163402" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.118963 0.0372524 0.001" pos="0.386978 -0.443491 0.581923" quat="0.678545 0.499858 -0.0458408 0.536299" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0884896 0.0376798 0.001" pos="0.0403293 -0.20679 0.570632" quat="0.452874 0.224549 0.345763 0.790525" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0538396 0.0218704 0.001" pos="-0.036556 -0.389333 0.757803" quat="0.910775 0.0581616 -0.345433 -0.218591" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.075322 0.0290377 0.001" pos="0.0688898 -0.333341 0.641987" quat="0.990465 0.0908615 0.0649831 0.0806233" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0872291 0.0338577 0.001" pos="0.0454388 -0.218128 0.448793" quat="0.582204 -0.335602 0.320676 0.667515" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.116842 0.0355341 0.001" pos="0.306409 -0.766893 0.515219" quat="0.803248 0.210796 -0.113491 -0.545416" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.066481 0.0214803 0.001" pos="0.125455 -0.510657 0.70314" quat="0.323345 0.464847 -0.359334 0.741785" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0408086 0.015 0.001" pos="-0.0641701 -0.39638 0.687192" quat="0.480974 -0.483252 -0.359088 -0.637329" material="leaf"/>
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
    <body name="avocado" pos="-0.0210891 -0.34743 0.549797" quat="0.999951 -0.00968756 0.0021668 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0187918 0.0187918 0.0306251" pos="0 0 -0.00148892" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0176729 0.0176729 0.030156" pos="0 0 0.00195804" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.030114 0.000978224 0.000698742 0.0544433" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000978224 0.000698742 0.0544433 0.0039129 0.00279497 0.0787725" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.0039129 0.00279497 0.0787725 0.00880402 0.00628868 0.103102" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0108502 0.0103701 0.571688" xyaxes="-0.996039 0.0889123 0 -0.00540818 -0.060585 0.998148" fovy="69.4"/>
  </worldbody>
</mujoco>
