<mujoco model="hard-v1-208">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.352462" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.352462 -0.0676687 -0.634604 0.556506" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0676687 -0.634604 0.556506 -0.0796083 -0.739245 0.682847" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.0796083 -0.739245 0.682847 -0.0550621 -0.772367 0.775349" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.0796083 -0.739245 0.682847 -0.0596513 -0.819557 0.75856" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.0796083 -0.739245 0.682847 -0.088179 -0.765944 0.780267" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.0676687 -0.634604 0.556506 -0.0930704 -0.727825 0.711558" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.0930704 -0.727825 0.711558 -0.0788571 -0.795638 0.807144" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.0930704 -0.727825 0.711558 -0.137111 -0.798216 0.783144" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.0930704 -0.727825 0.711558 -0.115282 -0.739932 0.835743" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.0676687 -0.634604 0.556506 -0.105297 -0.760176 0.639696" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.105297 -0.760176 0.639696 -0.0870387 -0.83419 0.721173" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.105297 -0.760176 0.639696 -0.192987 -0.825137 0.698827" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.105297 -0.760176 0.639696 -0.119267 -0.869501 0.679304" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.012" fromto="0.01 -0.5 0.352462 0.0515616 -0.60357 0.534297" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="0.0515616 -0.60357 0.534297 0.108231 -0.587742 0.65683" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.108231 -0.587742 0.65683 0.112354 -0.608063 0.752676" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.108231 -0.587742 0.65683 0.101313 -0.578588 0.752215" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.0515616 -0.60357 0.534297 0.0364726 -0.631169 0.684678" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.0364726 -0.631169 0.684678 0.000289812 -0.628447 0.791537" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.0364726 -0.631169 0.684678 -0.00675513 -0.649658 0.769936" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.0364726 -0.631169 0.684678 0.0222756 -0.682541 0.788665" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.0515616 -0.60357 0.534297 0.0614403 -0.701004 0.644468" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.0614403 -0.701004 0.644468 0.0695762 -0.726513 0.732634" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.0614403 -0.701004 0.644468 0.031802 -0.75243 0.737632" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.352462 0.0949017 -0.515373 0.491408" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.0949017 -0.515373 0.491408 0.187715 -0.528549 0.534834" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.187715 -0.528549 0.534834 0.257154 -0.492853 0.556243" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.187715 -0.528549 0.534834 0.241774 -0.564115 0.57471" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.0949017 -0.515373 0.491408 0.133255 -0.471705 0.587314" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.133255 -0.471705 0.587314 0.131171 -0.451775 0.657522" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.133255 -0.471705 0.587314 0.175393 -0.407708 0.633032" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="0.0949017 -0.515373 0.491408 0.16971 -0.448684 0.537014" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.16971 -0.448684 0.537014 0.222816 -0.409085 0.531754" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.16971 -0.448684 0.537014 0.244572 -0.431711 0.554227" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.012" fromto="0.01 -0.5 0.352462 0.0346985 -0.441831 0.509751" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00848528" fromto="0.0346985 -0.441831 0.509751 0.0106333 -0.345465 0.568804" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.006" fromto="0.0106333 -0.345465 0.568804 -0.00683654 -0.275327 0.575868" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.006" fromto="0.0106333 -0.345465 0.568804 0.0263862 -0.280405 0.60011" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00848528" fromto="0.0346985 -0.441831 0.509751 0.0833895 -0.328714 0.563684" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.0833895 -0.328714 0.563684 0.0854997 -0.277814 0.5808" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="0.0833895 -0.328714 0.563684 0.12278 -0.281126 0.582919" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="0.0833895 -0.328714 0.563684 0.0788216 -0.278465 0.618616" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.012" fromto="0.01 -0.5 0.352462 -0.0759963 -0.486062 0.616548" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00848528" fromto="-0.0759963 -0.486062 0.616548 -0.187276 -0.385903 0.757139" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="-0.187276 -0.385903 0.757139 -0.19944 -0.354599 0.81505" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="-0.187276 -0.385903 0.757139 -0.193694 -0.343912 0.797631" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00489898" fromto="-0.187276 -0.385903 0.757139 -0.227493 -0.38035 0.842961" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.00848528" fromto="-0.0759963 -0.486062 0.616548 -0.170124 -0.500756 0.787308" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.006" fromto="-0.170124 -0.500756 0.787308 -0.275614 -0.445857 0.884778" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.006" fromto="-0.170124 -0.500756 0.787308 -0.190491 -0.546693 0.898351" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.003" fromto="0.162234 -0.427693 0.618755 0.0515567 -0.343868 0.603426" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.053977 0.0226544 0.001" pos="0.109641 -0.386289 0.655093" quat="0.584761 -0.0445548 -0.0315602 0.809366" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.118211 0.042779 0.001" pos="-0.0759017 -0.287677 0.824236" quat="0.876712 0.416535 0.000397846 0.24057" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.05214 0.0177589 0.001" pos="0.211659 -0.602227 0.61279" quat="0.516034 -0.295475 -0.217709 -0.773955" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0586882 0.0199241 0.001" pos="-0.00427529 -0.810666 0.712328" quat="0.407532 0.289665 -0.21517 -0.838876" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0454387 0.015 0.001" pos="0.0710159 -0.282708 0.564967" quat="0.89685 -0.341149 0.111728 0.258448" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0790101 0.0340353 0.001" pos="-0.0635282 -0.690911 0.772988" quat="0.350254 -0.0366102 0.0709277 -0.933248" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.091622 0.0348828 0.001" pos="-0.0624137 -0.858067 0.746549" quat="0.849156 0.123918 -0.493047 -0.14312" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0554347 0.0217878 0.001" pos="-0.137886 -0.815841 0.779534" quat="0.363018 0.123921 -0.285478 -0.878273" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0753546 0.0279993 0.001" pos="0.104938 -0.706008 0.813246" quat="0.853891 0.475222 -0.206846 -0.0474129" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0849101 0.02586 0.001" pos="0.175358 -0.254861 0.587938" quat="0.973307 -0.0770441 -0.0822559 0.199929" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0809951 0.0254312 0.001" pos="-0.354138 -0.500997 0.881831" quat="0.282487 -0.10585 0.38171 -0.873667" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0857118 0.0352935 0.001" pos="-0.00144874 -0.22705 0.578383" quat="0.261147 -0.0115249 0.00336889 0.965224" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.061796 0.0207001 0.001" pos="0.122502 -0.674982 0.738322" quat="0.925873 -0.0399165 -0.219925 0.304628" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.093121 0.0320388 0.001" pos="0.236939 -0.352866 0.56342" quat="0.884309 0.0649772 0.381275 0.261544" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.121313 0.0407192 0.001" pos="0.119621 -0.64882 0.840845" quat="0.867055 0.385801 -0.310375 0.0551324" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0916846 0.0326749 0.001" pos="-0.016161 -0.212639 0.535385" quat="0.38863 -0.403484 -0.135559 0.817185" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0888935 0.036142 0.001" pos="-0.0842677 -0.834989 0.816017" quat="0.775813 0.112208 -0.212683 -0.583343" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0985201 0.0349556 0.001" pos="-0.0529216 -0.731165 0.710083" quat="0.45624 0.0324453 0.137284 -0.878605" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0833482 0.0371063 0.001" pos="0.10059 -0.659562 0.842251" quat="0.810217 -0.490126 -0.316861 -0.0540744" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0447139 0.015 0.001" pos="0.163157 -0.638887 0.758566" quat="0.951872 0.139012 -0.0895043 -0.258077" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.105026 0.039125 0.001" pos="-0.0488973 -0.802463 0.669579" quat="0.282555 0.190458 -0.152804 -0.927653" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.115314 0.037834 0.001" pos="-0.238716 -0.901061 0.709203" quat="0.0884236 -0.174888 0.382873 -0.902776" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0803375 0.0241792 0.001" pos="-0.259501 -0.465506 0.82938" quat="0.507201 0.101777 -0.292428 -0.804285" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0440699 0.015 0.001" pos="-0.0963466 -0.822214 0.770269" quat="0.625263 0.185046 -0.185275 -0.735171" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0474873 0.0154958 0.001" pos="-0.14324 -0.849738 0.733021" quat="0.204666 -0.153878 -0.0713948 -0.964021" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0902114 0.0312465 0.001" pos="-0.220787 -0.645656 0.879435" quat="0.595376 -0.0393767 0.20235 -0.776551" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0655715 0.0277032 0.001" pos="-0.0859626 -0.792601 0.823594" quat="0.268081 0.530796 -0.205482 0.777281" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0640267 0.0273805 0.001" pos="-0.0029626 -0.865753 0.728601" quat="0.926516 0.015334 0.199305 -0.318763" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.122059 0.0444713 0.001" pos="-0.23826 -0.905996 0.736696" quat="0.0924952 -0.239477 0.18992 -0.947642" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.124098 0.0442128 0.001" pos="-0.022572 -0.841185 0.821564" quat="0.873518 0.282604 -0.347715 -0.19025" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.121203 0.0454124 0.001" pos="-0.277478 -0.6448 0.868594" quat="0.417641 -0.0340095 0.265793 -0.868201" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0688665 0.022425 0.001" pos="0.00483773 -0.731377 0.784812" quat="0.753604 0.0345838 -0.147039 -0.639738" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.115019 0.041333 0.001" pos="-0.0129352 -0.680396 0.837806" quat="0.873849 -0.150186 -0.34719 0.305436" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0414406 0.0167082 0.001" pos="-0.0987661 -0.79226 0.839467" quat="0.784414 -0.135382 -0.0280981 -0.60463" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0570748 0.0177087 0.001" pos="0.233008 -0.571635 0.644477" quat="0.312342 -0.595992 -0.260364 -0.692421" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.107994 0.0337868 0.001" pos="0.304397 -0.493619 0.450784" quat="0.894071 -0.0528993 0.436467 0.0856498" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0444165 0.015 0.001" pos="-0.229919 -0.826841 0.655895" quat="0.0712983 0.331207 -0.00723977 -0.940833" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0587705 0.0235892 0.001" pos="0.103548 -0.508537 0.73214" quat="0.706071 0.0388856 -0.0633855 0.704226" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.112508 0.0409463 0.001" pos="0.0225898 -0.479416 0.767241" quat="0.435769 -0.0374912 -0.210429 0.874311" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0763612 0.0285476 0.001" pos="-0.120501 -0.88896 0.659633" quat="0.573921 0.150751 0.103121 -0.798282" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.120594 0.05 0.001" pos="-0.093791 -0.542024 0.759706" quat="0.327688 -0.0987862 -0.239612 0.908542" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.103231 0.0352642 0.001" pos="0.299534 -0.497589 0.624332" quat="0.856358 -0.236132 -0.25636 -0.381014" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.124578 0.0402169 0.001" pos="0.0192363 -0.770053 0.759704" quat="0.953225 0.0138805 -0.274672 0.125396" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.103974 0.0405006 0.001" pos="0.0727064 -0.720036 0.759367" quat="0.577269 -0.0117043 -0.0321731 -0.815836" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0716665 0.0224728 0.001" pos="-0.316384 -0.513037 0.909703" quat="0.457835 -0.0431099 -0.344616 -0.818394" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0795476 0.0327205 0.001" pos="0.237815 -0.408285 0.445203" quat="0.816003 0.0253539 0.573588 0.0670302" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0800138 0.0297063 0.001" pos="0.232191 -0.411421 0.55689" quat="0.705065 -0.0810922 -0.143222 0.689779" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0881385 0.0374336 0.001" pos="-0.294534 -0.542206 0.833368" quat="0.329005 0.0430724 -0.200554 -0.92178" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0605135 0.0183552 0.001" pos="-0.124251 -0.917472 0.621198" quat="0.667761 0.14523 0.451359 -0.573828" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0505933 0.021432 0.001" pos="-0.114768 -0.822196 0.765901" quat="0.439828 -0.309966 0.516913 -0.665787" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.101263 0.0452924 0.001" pos="0.112222 -0.725972 0.70471" quat="0.899139 0.166575 -0.0841835 -0.395872" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0667458 0.020412 0.001" pos="-0.303346 -0.405578 0.828541" quat="0.163893 0.0579175 0.116678 -0.97784" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.062416 0.0224844 0.001" pos="0.281785 -0.606158 0.524383" quat="0.866678 0.128763 0.312629 -0.366813" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.090465 0.0349119 0.001" pos="-0.352097 -0.516584 0.901236" quat="0.361487 -0.0820192 -0.00511584 -0.928748" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.062954 0.0277828 0.001" pos="0.0484737 -0.280601 0.670592" quat="0.791308 -0.162946 -0.58576 -0.06454" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0479105 0.015 0.001" pos="0.0822855 -0.691353 0.783119" quat="0.972674 -0.0746234 -0.131556 -0.176153" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.100619 0.0389956 0.001" pos="-0.0608846 -0.667498 0.808828" quat="0.714987 0.0769887 -0.361627 0.593374" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0545002 0.0235152 0.001" pos="-0.0660032 -0.852379 0.772872" quat="0.708096 -0.31754 0.452535 -0.439296" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0828306 0.0306933 0.001" pos="-0.281083 -0.327506 0.770701" quat="0.163636 -0.104422 -0.348612 0.916946" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0730986 0.0317975 0.001" pos="-0.32008 -0.511439 0.918124" quat="0.375628 -0.288753 0.110781 -0.873644" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0791649 0.0299478 0.001" pos="-0.0224095 -0.2163 0.555332" quat="0.492038 -0.076002 0.331252 0.801495" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0564539 0.019197 0.001" pos="-0.101218 -0.847474 0.707218" quat="0.344912 0.379521 -0.391505 -0.764018" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0671158 0.0265869 0.001" pos="0.0627741 -0.417364 0.631742" quat="0.261258 0.0973553 0.20285 0.938679" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.06923 0.0304197 0.001" pos="-0.00551935 -0.748268 0.748683" quat="0.538523 0.167126 -0.0472936 -0.824515" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0523823 0.0195895 0.001" pos="-0.212817 -0.77338 0.720999" quat="0.211213 0.361505 0.178257 0.890465" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.10155 0.03241 0.001" pos="-0.222854 -0.265534 0.7227" quat="0.583628 -0.150836 0.228602 0.76444" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0964779 0.03194 0.001" pos="-0.368255 -0.506525 0.875365" quat="0.274299 0.0777929 -0.126319 -0.950133" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0901964 0.0340096 0.001" pos="-0.000727737 -0.239895 0.570034" quat="0.33094 -0.0463027 0.196826 0.921735" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0758882 0.0249837 0.001" pos="-0.200185 -0.906955 0.660919" quat="0.379217 0.558251 -0.385341 -0.629335" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0857395 0.0311 0.001" pos="0.129996 -0.33361 0.594177" quat="0.569237 -0.0712998 0.133809 0.808072" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0415115 0.0153394 0.001" pos="-0.160144 -0.823218 0.740848" quat="0.426667 0.221948 0.183919 -0.857245" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.100932 0.0305998 0.001" pos="-0.045515 -0.547047 0.796209" quat="0.526531 0.174368 -0.034252 0.831377" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0998306 0.0406707 0.001" pos="-0.168759 -0.687636 0.773318" quat="0.361034 -0.00292625 -0.513853 0.778204" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.107762 0.0447162 0.001" pos="-0.135786 -0.764926 0.901298" quat="0.240412 0.669026 -0.0494315 0.701543" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.10431 0.0324719 0.001" pos="-0.10121 -0.702435 0.863766" quat="0.379595 0.538287 -0.0478439 0.75091" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0608116 0.0262666 0.001" pos="-0.257253 -0.316813 0.774222" quat="0.257375 -0.0729612 0.101749 0.958166" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.100399 0.0304643 0.001" pos="-0.130154 -0.900926 0.640905" quat="0.58199 0.110853 0.157163 -0.790126" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0709946 0.0229259 0.001" pos="0.237543 -0.438262 0.677879" quat="0.931738 0.128472 -0.321908 -0.108327" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.100048 0.0420635 0.001" pos="-0.183556 -0.832312 0.842132" quat="0.447179 -0.0575515 0.0525806 -0.891041" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0882051 0.0387459 0.001" pos="-0.28417 -0.314628 0.78896" quat="0.360705 -0.0158008 0.122434 0.924474" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0500191 0.0166282 0.001" pos="-0.0242815 -0.684945 0.776518" quat="0.500042 0.0427454 -0.190649 -0.843673" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.116412 0.0379093 0.001" pos="-0.197017 -0.696357 0.746521" quat="0.222144 0.110351 -0.197669 0.948368" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.049418 0.0203475 0.001" pos="0.245199 -0.440252 0.532523" quat="0.732672 0.0698183 0.254481 0.627341" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0868676 0.0370903 0.001" pos="-0.298126 -0.364277 0.818781" quat="0.0255067 -0.0668054 -0.0734343 -0.994733" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0831066 0.0331197 0.001" pos="-0.216648 -0.468618 0.946337" quat="0.467608 0.37217 0.004077 0.801758" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0519514 0.0214382 0.001" pos="-0.253141 -0.347477 0.772484" quat="0.200653 -0.0548397 -0.00436271 0.978116" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0689552 0.0212596 0.001" pos="-0.0510064 -0.808355 0.749813" quat="0.899793 0.109305 -0.171712 -0.385927" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.123587 0.05 0.001" pos="-0.187983 -0.837268 0.761342" quat="0.212325 -0.170951 0.0592926 -0.960301" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.117344 0.0428691 0.001" pos="0.0705371 -0.165182 0.619561" quat="0.531118 0.143312 -0.0355166 0.834334" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0674452 0.0236247 0.001" pos="-0.0345753 -0.885742 0.686771" quat="0.904831 -0.0667926 0.231764 -0.350862" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0753888 0.031213 0.001" pos="0.0834265 -0.700762 0.780499" quat="0.843742 0.155289 -0.408236 0.311974" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0660422 0.0269785 0.001" pos="-0.158421 -0.487776 0.936897" quat="0.604401 0.560604 -0.0343157 0.565018" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0935496 0.0383974 0.001" pos="0.166349 -0.283621 0.680487" quat="0.873596 0.372847 -0.292732 0.110102" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0658071 0.026409 0.001" pos="0.210158 -0.334533 0.516278" quat="0.661765 -0.140874 -0.00664034 0.736327" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0797245 0.0303471 0.001" pos="-0.157528 -0.272194 0.801391" quat="0.823493 -0.194544 -0.0676517 0.528617" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0925354 0.0293403 0.001" pos="-0.133291 -0.840589 0.767496" quat="0.733113 -0.2329 -0.468408 -0.434623" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0419422 0.0181269 0.001" pos="-0.11326 -0.764375 0.83285" quat="0.0227023 0.469561 0.310098 0.826339" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.11811 0.038749 0.001" pos="-0.089024 -0.502634 0.966619" quat="0.921545 0.156332 -0.28674 0.209987" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0971925 0.0362494 0.001" pos="-0.00531922 -0.736306 0.855784" quat="0.873927 0.27771 -0.250522 0.31043" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0989316 0.0409631 0.001" pos="-0.0184064 -0.690483 0.851961" quat="0.923267 0.211935 -0.18554 0.26122" material="leaf"/>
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
    <body name="avocado" pos="0.0408459 -0.349525 0.519821" quat="0.998989 0.0280883 -0.0351015 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0200177 0.0200177 0.0264922" pos="0 0 -0.00523401" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0157766 0.0157766 0.0248431" pos="0 0 0.00688309" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0297262 0.00183739 0.00114656 0.0472169" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00183739 0.00114656 0.0472169 0.00734958 0.00458626 0.0647076" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00734958 0.00458626 0.0647076 0.0165365 0.0103191 0.0821983" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0664096 0.0314708 0.470183" xyaxes="-0.997757 0.0669464 0 0.00863 0.12862 0.991656" fovy="69.4"/>
  </worldbody>
</mujoco>
