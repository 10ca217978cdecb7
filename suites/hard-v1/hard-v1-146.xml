<mujoco model="hard-v1-146">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.277212" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.277212 0.103116 -0.542386 0.484173" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.103116 -0.542386 0.484173 0.112873 -0.491987 0.618613" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.112873 -0.491987 0.618613 0.161534 -0.447421 0.698955" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.112873 -0.491987 0.618613 0.0752584 -0.473292 0.719903" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.103116 -0.542386 0.484173 0.130207 -0.5613 0.618842" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.130207 -0.5613 0.618842 0.126388 -0.543236 0.71451" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.130207 -0.5613 0.618842 0.135186 -0.536804 0.710707" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="0.103116 -0.542386 0.484173 0.160401 -0.602598 0.647901" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="0.160401 -0.602598 0.647901 0.237754 -0.658173 0.75193" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.160401 -0.602598 0.647901 0.209474 -0.680109 0.738334" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.160401 -0.602598 0.647901 0.225047 -0.669361 0.719093" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.277212 -0.0366305 -0.477427 0.459794" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.0366305 -0.477427 0.459794 -0.112991 -0.478253 0.587724" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="-0.112991 -0.478253 0.587724 -0.186598 -0.448435 0.651358" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.112991 -0.478253 0.587724 -0.199925 -0.44525 0.655424" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.112991 -0.478253 0.587724 -0.157495 -0.433134 0.659651" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="-0.0366305 -0.477427 0.459794 -0.047829 -0.376536 0.547569" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.047829 -0.376536 0.547569 -0.100314 -0.325049 0.595258" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.047829 -0.376536 0.547569 -0.0943026 -0.316839 0.612322" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="-0.0366305 -0.477427 0.459794 -0.0353998 -0.397823 0.542039" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.0353998 -0.397823 0.542039 -0.0521285 -0.321205 0.582293" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.0353998 -0.397823 0.542039 -0.0674479 -0.352274 0.604734" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.0353998 -0.397823 0.542039 -0.00773778 -0.325052 0.574737" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.277212 -0.0331407 -0.648841 0.544548" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="-0.0331407 -0.648841 0.544548 -0.129534 -0.731137 0.701331" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.129534 -0.731137 0.701331 -0.212744 -0.797186 0.763416" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.129534 -0.731137 0.701331 -0.189313 -0.809166 0.779191" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.129534 -0.731137 0.701331 -0.18973 -0.822825 0.792643" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00848528" fromto="-0.0331407 -0.648841 0.544548 0.00635945 -0.724701 0.741878" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.00635945 -0.724701 0.741878 -0.0389884 -0.789887 0.858247" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.00635945 -0.724701 0.741878 0.0730351 -0.821767 0.847076" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.00635945 -0.724701 0.741878 0.00140823 -0.7309 0.887199" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.003" fromto="0.0752584 -0.473292 0.719903 0.0453958 -0.382094 0.70857" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.11877 0.0452439 0.001" pos="0.15422 -0.719482 0.81843" quat="0.962487 -0.167068 -0.160531 0.141199" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0473993 0.015 0.001" pos="-0.198019 -0.422183 0.591767" quat="0.224279 -0.39545 -0.285063 0.843835" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0974622 0.0331957 0.001" pos="-0.0732183 -0.250272 0.523712" quat="0.664079 -0.229115 0.0606193 0.709106" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.117957 0.05 0.001" pos="0.173027 -0.654879 0.764662" quat="0.722335 -0.390359 0.00418051 -0.57082" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0760849 0.0264087 0.001" pos="-0.0269251 -0.293583 0.548146" quat="0.782563 0.0318236 0.148941 0.603655" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.119024 0.04918 0.001" pos="-0.213228 -0.3193 0.52785" quat="0.00761456 -0.245398 -0.131455 0.960438" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0839765 0.0340932 0.001" pos="0.0591723 -0.296668 0.512874" quat="0.92419 0.062028 0.325377 0.190144" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0749535 0.0280099 0.001" pos="-0.0498119 -0.261565 0.574343" quat="0.717718 0.375714 0.27539 0.517572" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.121514 0.0418892 0.001" pos="-0.155339 -0.308944 0.612394" quat="0.66334 -0.200839 -0.0242993 0.720453" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0651642 0.0271436 0.001" pos="0.291446 -0.658352 0.68263" quat="0.923736 0.3454 0.157822 -0.0500257" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0532571 0.0194964 0.001" pos="-0.137569 -0.289715 0.570393" quat="0.272313 -0.2718 0.0277588 0.922605" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0693638 0.0301063 0.001" pos="-0.189133 -0.446852 0.739079" quat="0.625649 -0.415362 -0.543038 -0.375695" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0669257 0.0268233 0.001" pos="-0.128304 -0.452501 0.733709" quat="0.697401 -0.437939 -0.388481 -0.413429" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0739135 0.0311366 0.001" pos="-0.114615 -0.806021 0.821007" quat="0.176986 0.0567399 0.300875 -0.935377" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0725356 0.0286431 0.001" pos="0.0165778 -0.266992 0.583963" quat="0.932275 -0.152679 -0.0629451 0.321854" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0588772 0.0215418 0.001" pos="-0.229168 -0.754603 0.810493" quat="0.159767 0.503054 0.132481 0.838963" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0724411 0.0242743 0.001" pos="0.245539 -0.605187 0.821052" quat="0.434022 0.596774 0.0170115 0.674682" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0961735 0.0375167 0.001" pos="-0.199925 -0.337685 0.651056" quat="0.669696 -0.113844 -0.138016 0.720763" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.119598 0.0403605 0.001" pos="0.0463668 -0.741972 0.93363" quat="0.700163 0.0914622 -0.639596 0.303849" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0659378 0.0206204 0.001" pos="0.14504 -0.837514 0.816528" quat="0.858154 -0.468438 0.20933 -0.0178308" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.119732 0.0476831 0.001" pos="0.213951 -0.744257 0.611185" quat="0.644884 0.430012 -0.0418391 -0.630447" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0742227 0.0272634 0.001" pos="-0.0824347 -0.713038 0.85128" quat="0.117442 0.0762638 -0.309046 0.940681" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0834567 0.0337949 0.001" pos="-0.0755506 -0.788354 0.89287" quat="0.234164 -0.228323 0.423687 -0.844704" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.112215 0.0460924 0.001" pos="0.157601 -0.387499 0.751598" quat="0.892365 -0.011499 -0.22667 0.390095" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0713539 0.0219153 0.001" pos="-0.266374 -0.499765 0.647081" quat="0.331772 -0.0719843 0.336216 -0.878467" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0429699 0.0159074 0.001" pos="-0.0483131 -0.320234 0.555504" quat="0.6766 -0.257424 -0.042052 0.688605" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0764313 0.0311969 0.001" pos="-0.107561 -0.842816 0.829359" quat="0.347056 -0.061081 0.578561 -0.735587" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0781376 0.0235574 0.001" pos="0.0360185 -0.537161 0.717482" quat="0.042627 0.0992117 0.0548685 0.992638" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0414916 0.0175278 0.001" pos="0.279714 -0.656811 0.712362" quat="0.989649 -0.0666902 0.0524013 0.115768" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0987803 0.0377071 0.001" pos="0.321043 -0.715947 0.700248" quat="0.880999 0.299747 0.143169 -0.33689" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0654805 0.0251142 0.001" pos="-0.184472 -0.379831 0.698733" quat="0.70569 0.303549 -0.117016 0.629418" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0653832 0.0251972 0.001" pos="0.047615 -0.814735 0.923009" quat="-0.184813 0.55473 0.326303 0.742728" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0743192 0.0284577 0.001" pos="0.127781 -0.520066 0.729414" quat="0.639576 -0.230995 -0.447581 -0.580737" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0418455 0.0165876 0.001" pos="-0.0373311 -0.766748 0.84088" quat="0.377094 -0.00285219 -0.239881 -0.894567" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0693406 0.0279393 0.001" pos="-0.177169 -0.824058 0.679129" quat="0.600017 0.180469 0.211333 -0.750166" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0409376 0.015 0.001" pos="0.0342251 -0.773938 0.875493" quat="0.886017 0.02925 -0.143286 -0.439985" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0770426 0.0242563 0.001" pos="-0.175316 -0.367261 0.627888" quat="0.266428 -0.146924 -0.146208 -0.941304" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0535194 0.021308 0.001" pos="-0.115157 -0.318075 0.572065" quat="0.343217 -0.132409 0.255418 0.894109" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0510986 0.0157246 0.001" pos="-0.0960094 -0.279743 0.552115" quat="0.574248 -0.332659 -0.0107723 0.747971" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0603106 0.0233005 0.001" pos="0.101999 -0.478995 0.683967" quat="0.521497 0.238904 0.303203 0.760943" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0482717 0.0192533 0.001" pos="0.198025 -0.405701 0.670267" quat="0.894138 0.0504871 0.249125 0.368653" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.120545 0.0377548 0.001" pos="0.0403152 -0.449673 0.682639" quat="0.37097 0.143632 0.215961 0.89169" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.122389 0.0444753 0.001" pos="0.00556767 -0.480007 0.731251" quat="0.217011 0.114911 0.219258 0.94426" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.123631 0.0494074 0.001" pos="-0.269364 -0.794578 0.642096" quat="0.1506 0.32872 0.0564106 -0.930634" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.101833 0.0420193 0.001" pos="-0.0874336 -0.860922 0.783626" quat="0.462788 0.141062 0.100105 -0.869429" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0784067 0.0299906 0.001" pos="-0.135137 -0.897603 0.804995" quat="0.885842 0.0867007 -0.117736 -0.440347" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.054273 0.0200835 0.001" pos="0.217951 -0.602561 0.778873" quat="0.65743 0.290928 -0.359392 0.594965" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0902069 0.038913 0.001" pos="0.248763 -0.754126 0.66337" quat="0.651876 -0.444305 0.56098 -0.250901" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0669043 0.0274837 0.001" pos="-0.259658 -0.418147 0.606376" quat="-0.0180841 -0.367456 -0.489187 0.790788" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0904319 0.031212 0.001" pos="0.0713662 -0.455826 0.709734" quat="0.455428 -0.172026 -0.36345 0.79429" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.109913 0.0430592 0.001" pos="-0.148376 -0.767723 0.811906" quat="0.0121147 -0.0253019 0.415094 0.909346" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0765308 0.0311012 0.001" pos="-0.0016847 -0.296397 0.624709" quat="0.746224 -0.529645 -0.34808 0.203632" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0920872 0.0389946 0.001" pos="0.00836254 -0.875655 0.8265" quat="0.782855 0.247697 -0.139418 -0.553487" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0593471 0.0222223 0.001" pos="-0.154534 -0.837671 0.742555" quat="0.793687 0.0169264 -0.0816809 -0.60258" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0878149 0.0291883 0.001" pos="0.209183 -0.628283 0.846064" quat="0.303973 0.518319 -0.176738 0.779557" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0641061 0.0254016 0.001" pos="0.0286467 -0.794804 0.889634" quat="0.933895 -0.118335 -0.308765 -0.136021" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.094747 0.0342742 0.001" pos="0.329295 -0.695135 0.703988" quat="0.879723 0.37834 0.140054 -0.251656" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.107253 0.0470452 0.001" pos="0.131327 -0.371666 0.7583" quat="0.730374 0.442568 0.0949546 0.511538" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0938593 0.034337 0.001" pos="-0.0835786 -0.340934 0.717938" quat="0.593079 -0.444425 -0.434261 -0.512017" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.100796 0.045214 0.001" pos="0.0258369 -0.542808 0.744334" quat="0.0418088 -0.165066 -0.125031 -0.977432" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0532932 0.0178246 0.001" pos="0.103467 -0.41451 0.697559" quat="0.558399 0.546301 0.340568 0.52322" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.107674 0.0397801 0.001" pos="-0.297186 -0.763362 0.811279" quat="0.139752 0.185939 0.254919 0.938569" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0663663 0.0276629 0.001" pos="0.181449 -0.719491 0.765028" quat="0.37326 -0.312583 -0.0400994 -0.87256" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0918205 0.0392873 0.001" pos="-0.293357 -0.800334 0.805537" quat="0.100705 0.0693271 0.0816337 0.989135" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0835249 0.0365766 0.001" pos="-0.183045 -0.835778 0.845139" quat="0.720679 -0.326415 -0.386414 -0.474088" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.101885 0.0337171 0.001" pos="-0.302321 -0.832861 0.764112" quat="0.0375681 0.123272 -0.0685013 -0.989293" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0518409 0.0232597 0.001" pos="0.0415242 -0.83117 0.763193" quat="0.72433 -0.0270232 0.320314 -0.609929" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0447863 0.015 0.001" pos="-0.2217 -0.413732 0.618723" quat="0.378965 -0.221953 0.172928 0.8816" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0613855 0.0207037 0.001" pos="-0.050504 -0.731745 0.899922" quat="0.603781 0.165978 -0.40726 0.66486" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0855132 0.0292361 0.001" pos="0.0987399 -0.732051 0.891581" quat="0.914526 -0.379241 -0.125506 -0.063768" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0901202 0.0290833 0.001" pos="0.0122038 -0.629534 0.888019" quat="0.492231 0.551574 0.349497 0.575609" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.11808 0.0438897 0.001" pos="0.13049 -0.719166 0.773996" quat="0.442198 -0.19824 -0.22813 -0.844463" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.062965 0.0203457 0.001" pos="-0.170596 -0.388809 0.689034" quat="0.771052 0.0143434 -0.364133 0.522188" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0975548 0.0329562 0.001" pos="-0.0276381 -0.712226 0.931141" quat="0.71828 0.0801755 -0.497556 0.479672" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0444375 0.0199252 0.001" pos="-0.149247 -0.845552 0.764824" quat="0.835002 -0.188333 0.096534 -0.507921" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.114361 0.0469652 0.001" pos="0.288134 -0.456456 0.673952" quat="0.979086 0.175266 0.0894525 -0.0516808" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0975709 0.0332296 0.001" pos="-0.16129 -0.875405 0.812211" quat="0.748747 -0.334913 -0.0925172 -0.564493" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.124806 0.0440712 0.001" pos="0.183524 -0.592411 0.848221" quat="0.295206 0.548162 -0.0961089 0.776618" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.106122 0.032551 0.001" pos="0.153786 -0.749549 0.781876" quat="0.985906 -0.15516 0.00272707 0.0625089" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0542364 0.0202804 0.001" pos="0.20726 -0.716709 0.760536" quat="0.558444 -0.0913292 -0.0743393 -0.821141" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0895491 0.0401412 0.001" pos="-0.291591 -0.741035 0.799142" quat="0.287818 0.171318 -0.0617984 0.940208" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0414488 0.015 0.001" pos="-0.0960413 -0.293383 0.559938" quat="0.579653 -0.0542637 0.383211 0.717082" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.048756 0.016675 0.001" pos="0.201435 -0.413326 0.665872" quat="0.904045 0.167907 0.278936 0.276958" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0799677 0.0347663 0.001" pos="-0.021144 -0.249747 0.527956" quat="0.81315 0.0438005 0.37565 0.442442" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0932755 0.0344225 0.001" pos="0.155457 -0.495037 0.789323" quat="0.931984 0.0418164 -0.348095 -0.092122" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0730115 0.030745 0.001" pos="-0.121926 -0.867439 0.804236" quat="0.835973 0.354312 -0.309071 -0.282996" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0467772 0.0161263 0.001" pos="0.247732 -0.704223 0.676583" quat="0.767897 0.380625 0.127568 -0.499185" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0857459 0.0323435 0.001" pos="-0.190619 -0.822198 0.665244" quat="0.487879 0.200399 0.250852 -0.811719" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.119485 0.0453016 0.001" pos="0.14662 -0.624961 0.826941" quat="0.192158 0.550616 -0.119697 0.803474" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.110544 0.0342036 0.001" pos="-0.0526754 -0.238763 0.560452" quat="0.729687 -0.0896948 0.11029 0.668841" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0469785 0.015 0.001" pos="-0.0507838 -0.700923 0.894162" quat="0.225919 0.160725 0.155811 0.948078" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0970108 0.0374929 0.001" pos="0.186816 -0.623058 0.820251" quat="0.271099 0.617908 -0.0550491 0.735978" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.073072 0.026333 0.001" pos="0.25668 -0.630791 0.791677" quat="0.676497 0.471107 -0.258405 0.503625" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0839683 0.0313441 0.001" pos="-0.104981 -0.839802 0.820239" quat="0.884983 -0.209882 -0.252158 -0.330412" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0606505 0.021997 0.001" pos="0.17865 -0.724314 0.684987" quat="0.632492 0.0920199 0.119906 -0.759677" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.10315 0.0401882 0.001" pos="-0.00519184 -0.726057 0.948047" quat="0.678897 0.412333 -0.27718 0.540603" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.121976 0.0486096 0.001" pos="-0.206308 -0.929018 0.726793" quat="0.706499 0.156048 0.0369717 -0.689305" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0834853 0.0349502 0.001" pos="0.164409 -0.623381 0.756744" quat="0.832075 0.022304 -0.276061 -0.480566" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.112853 0.0381814 0.001" pos="-0.132505 -0.449387 0.744978" quat="0.762669 -0.0482688 -0.644402 0.0274343" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.07267 0.0326113 0.001" pos="-0.134639 -0.463214 0.70108" quat="0.650819 0.384514 -0.555548 0.346339" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0988255 0.0424395 0.001" pos="0.291394 -0.609785 0.711586" quat="0.947347 -0.276974 -0.127116 0.0982864" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0871373 0.030945 0.001" pos="0.000471625 -0.541534 0.733396" quat="0.335665 -0.145671 0.197872 -0.909371" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0638952 0.0230042 0.001" pos="0.075516 -0.753032 0.845201" quat="0.971633 0.109753 -0.151481 -0.144695" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0724013 0.0311583 0.001" pos="0.198881 -0.723484 0.707697" quat="0.595973 -0.306648 0.368758 -0.64405" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0991272 0.043021 0.001" pos="0.13064 -0.888195 0.778793" quat="0.85787 0.197682 0.208943 -0.425822" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0929541 0.041101 0.001" pos="0.0934941 -0.37111 0.702766" quat="0.501611 -0.011202 -0.273632 0.820601" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0732946 0.0280185 0.001" pos="0.172337 -0.665752 0.814104" quat="0.0645954 0.548161 0.00695467 0.833846" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0864162 0.0296709 0.001" pos="-0.224187 -0.387953 0.585485" quat="0.403135 -0.243126 0.0759481 0.878979" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.118097 0.05 0.001" pos="-0.292885 -0.84033 0.720144" quat="0.131215 0.213351 -0.069501 -0.965626" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.102969 0.0374209 0.001" pos="-0.147294 -0.281466 0.554461" quat="0.314222 -0.250684 -0.0512489 0.914219" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.113599 0.0342278 0.001" pos="-0.127846 -0.706913 0.870391" quat="0.254827 0.19916 0.0505741 0.944902" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0885627 0.0290026 0.001" pos="-0.0787267 -0.716748 0.915091" quat="0.530772 0.109687 -0.438489 0.716922" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.044189 0.015 0.001" pos="0.115631 -0.417482 0.708719" quat="0.38493 0.219249 -0.0653521 0.894141" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.110203 0.048571 0.001" pos="0.245524 -0.770168 0.665087" quat="0.770512 0.277976 0.112114 -0.562558" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.110347 0.0425831 0.001" pos="-0.297933 -0.521705 0.639275" quat="0.318161 0.0884679 -0.0594635 -0.942025" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.11027 0.0463327 0.001" pos="0.12294 -0.42383 0.690743" quat="0.693814 -0.0104485 -0.0456565 0.718629" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0502142 0.0192087 0.001" pos="0.195285 -0.709803 0.678997" quat="0.545184 0.372133 -0.250568 -0.708171" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0530533 0.0233797 0.001" pos="-0.113328 -0.406885 0.704277" quat="0.899021 0.127545 -0.327668 0.261011" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0568793 0.022502 0.001" pos="-0.16463 -0.396431 0.594994" quat="0.46005 0.294275 0.718599 0.430548" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0520427 0.0161399 0.001" pos="-0.251723 -0.828611 0.718831" quat="0.317044 0.329825 0.134358 -0.879003" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0697393 0.026463 0.001" pos="-0.0643782 -0.251787 0.618107" quat="0.833014 -0.134627 -0.239456 0.480233" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.112971 0.0472562 0.001" pos="-0.0177367 -0.388016 0.700898" quat="0.345653 -0.122589 -0.12871 0.921374" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.116551 0.0455036 0.001" pos="0.126996 -0.704299 0.837923" quat="-0.129218 -0.412092 0.465371 -0.772601" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0439301 0.0173284 0.001" pos="0.235619 -0.64651 0.775082" quat="0.773586 -0.386086 -0.49793 0.0675884" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0602016 0.0268536 0.001" pos="-0.22947 -0.506624 0.637049" quat="0.359032 -0.0982406 0.228511 -0.899571" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0579932 0.0182614 0.001" pos="-0.0767856 -0.255104 0.583763" quat="0.650044 0.398478 0.482424 0.43119" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.096604 0.0386085 0.001" pos="0.108326 -0.739922 0.917901" quat="0.966146 0.213468 -0.144552 -0.00989666" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.106343 0.0364971 0.001" pos="-0.0943241 -0.796551 0.85066" quat="0.290933 -0.112059 0.0427773 -0.949195" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0469038 0.0202157 0.001" pos="0.0431246 -0.686917 0.877038" quat="0.869437 0.270413 -0.0444976 0.411067" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.10204 0.0385346 0.001" pos="0.127179 -0.374687 0.755676" quat="0.835557 0.153785 -0.0871587 0.52019" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.124425 0.05 0.001" pos="0.270065 -0.514806 0.721974" quat="0.982774 -0.141088 -0.090783 0.0775154" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.104476 0.0417365 0.001" pos="-0.0345909 -0.432264 0.699815" quat="0.192617 0.00100994 0.396621 0.897546" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0490478 0.0177375 0.001" pos="-0.207982 -0.50329 0.659546" quat="0.462843 -0.0853533 -0.187488 -0.862171" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.111506 0.0419775 0.001" pos="0.112871 -0.673838 0.80186" quat="0.0771514 -0.427946 0.041614 -0.899543" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0874657 0.0293314 0.001" pos="-0.149118 -0.903091 0.77134" quat="0.829833 0.0867015 -0.0114106 -0.551117" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0847629 0.0324836 0.001" pos="-0.122153 -0.844825 0.853661" quat="0.816696 -0.366706 -0.29277 -0.335885" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0952324 0.0290705 0.001" pos="0.0694028 -0.789597 0.952447" quat="0.658616 0.223044 -0.583712 0.419232" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.10384 0.0436794 0.001" pos="0.25303 -0.750575 0.686546" quat="0.653598 0.470237 -0.162394 -0.570364" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0708719 0.0282528 0.001" pos="0.199459 -0.656087 0.828762" quat="0.184705 0.492854 -0.276673 0.804009" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.048028 0.0193107 0.001" pos="-0.0261304 -0.835688 0.816501" quat="0.703947 0.141278 0.0154608 -0.695888" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.060918 0.0237274 0.001" pos="0.187995 -0.583493 0.734764" quat="0.912515 -0.131501 -0.167252 -0.349356" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.0994961 0.0385285 0.001" pos="0.118999 -0.341875 0.711613" quat="0.557885 0.0548871 -0.0176324 0.827913" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.0941805 0.0335391 0.001" pos="-0.0558249 -0.274218 0.50027" quat="0.246687 -0.527065 -0.405626 0.704852" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.112026 0.0399028 0.001" pos="0.12333 -0.728254 0.922749" quat="0.892301 0.428611 -0.122863 0.0706885" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.0402908 0.015 0.001" pos="0.270252 -0.674241 0.712575" quat="0.771378 0.544237 0.0632805 -0.323693" material="leaf"/>
    <geom name="leaf_145" type="ellipsoid" size="0.0899041 0.0389193 0.001" pos="0.197462 -0.758821 0.683309" quat="0.571843 0.306805 -0.197294 -0.734807" material="leaf"/>
    <geom name="leaf_146" type="ellipsoid" size="0.0753508 0.0291637 0.001" pos="-0.080141 -0.699544 0.868423" quat="0.12512 0.160257 0.296703 0.933075" material="leaf"/>
    <geom name="leaf_147" type="ellipsoid" size="0.0909886 0.0386735 0.001" pos="-0.263394 -0.525826 0.681646" quat="0.439598 0.078919 -0.424741 -0.787477" material="leaf"/>
    <geom name="leaf_148" type="ellipsoid" size="0.0421158 0.015 0.001" pos="0.164295 -0.487669 0.709923" quat="0.864703 -0.0843152 -0.040186 0.493523" material="leaf"/>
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
    <body name="avocado" pos="0.0169251 -0.375494 0.606322" quat="0.990906 0.112093 0.0744333 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0210129 0.0210129 0.0268372" pos="0 0 -0.00470922" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0169845 0.0169845 0.0253535" pos="0 0 0.00619295" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0295465 0.00144026 0.00186168 0.0544348" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00144026 0.00186168 0.0544348 0.00576102 0.00744673 0.079323" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00576102 0.00744673 0.079323 0.0129623 0.0167552 0.104211" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0294492 -0.0988538 0.596814" xyaxes="-0.998977 0.0452261 0 0.00155194 0.0342799 0.999411" fovy="69.4"/>
  </worldbody>
</mujoco>
