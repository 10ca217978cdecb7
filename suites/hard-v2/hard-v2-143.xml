<mujoco model="hard-v2-143">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.287336" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.287336 -0.0489865 -0.476449 0.563993" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0489865 -0.476449 0.563993 -0.164561 -0.400997 0.71949" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.164561 -0.400997 0.71949 -0.189247 -0.346733 0.804631" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.164561 -0.400997 0.71949 -0.172915 -0.361305 0.83216" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.164561 -0.400997 0.71949 -0.181961 -0.371409 0.84247" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.0489865 -0.476449 0.563993 -0.0507736 -0.379396 0.740824" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0507736 -0.379396 0.740824 -0.0558443 -0.316559 0.787583" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.0507736 -0.379396 0.740824 -0.0302826 -0.3215 0.799637" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.0507736 -0.379396 0.740824 -0.0493785 -0.318735 0.792582" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.287336 -0.0619131 -0.60497 0.500176" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00848528" fromto="-0.0619131 -0.60497 0.500176 -0.188172 -0.626079 0.62898" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.188172 -0.626079 0.62898 -0.232677 -0.615465 0.733359" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="-0.188172 -0.626079 0.62898 -0.240455 -0.684806 0.71253" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.188172 -0.626079 0.62898 -0.231607 -0.649483 0.736476" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="-0.0619131 -0.60497 0.500176 -0.0845888 -0.739299 0.600813" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="-0.0845888 -0.739299 0.600813 -0.107973 -0.854414 0.633545" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.006" fromto="-0.0845888 -0.739299 0.600813 -0.130353 -0.839104 0.631704" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.287336 0.0899713 -0.586297 0.464286" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="0.0899713 -0.586297 0.464286 0.151577 -0.587069 0.579219" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.151577 -0.587069 0.579219 0.154372 -0.600961 0.656877" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.151577 -0.587069 0.579219 0.219969 -0.567154 0.648244" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.0899713 -0.586297 0.464286 0.102503 -0.670277 0.560781" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.102503 -0.670277 0.560781 0.103718 -0.682308 0.63821" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.102503 -0.670277 0.560781 0.137386 -0.681355 0.635152" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.0899713 -0.586297 0.464286 0.192736 -0.666807 0.530948" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.192736 -0.666807 0.530948 0.274724 -0.708335 0.543643" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.192736 -0.666807 0.530948 0.230584 -0.75452 0.583872" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.192736 -0.666807 0.530948 0.25942 -0.727231 0.543377" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.287336 0.080238 -0.429221 0.486136" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="0.080238 -0.429221 0.486136 0.144111 -0.306862 0.552868" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.144111 -0.306862 0.552868 0.14773 -0.264552 0.560632" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.144111 -0.306862 0.552868 0.165738 -0.27296 0.620525" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.144111 -0.306862 0.552868 0.170125 -0.267703 0.562168" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="0.080238 -0.429221 0.486136 0.087235 -0.312857 0.615348" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.087235 -0.312857 0.615348 0.0936101 -0.268118 0.639697" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.087235 -0.312857 0.615348 0.122506 -0.288674 0.71032" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="0.087235 -0.312857 0.615348 0.0785906 -0.288762 0.722276" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="0.080238 -0.429221 0.486136 0.0546664 -0.383442 0.613133" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="0.0546664 -0.383442 0.613133 0.0507876 -0.31152 0.68391" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="0.0546664 -0.383442 0.613133 0.0326494 -0.378106 0.694518" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="0.0546664 -0.383442 0.613133 0.0096507 -0.328062 0.688292" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.003" fromto="0.0380458 -0.379414 0.67457 0.0257255 -0.410927 0.673303" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.106981 0.0411179 0.001" pos="-0.0192116 -0.251213 0.603963" quat="0.534959 -0.152927 0.189781 0.808959" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0818287 0.030627 0.001" pos="-0.175652 -0.292388 0.745313" quat="0.661829 0.135995 0.223838 0.702413" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0838985 0.0328215 0.001" pos="0.233033 -0.207677 0.591286" quat="0.869763 -0.296372 0.0209427 0.394002" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0717929 0.0277836 0.001" pos="0.0668799 -0.365232 0.760314" quat="0.610748 -0.241857 -0.0828474 -0.749419" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.083004 0.0355176 0.001" pos="-0.327361 -0.630128 0.728649" quat="0.100552 -0.0369668 0.0318261 0.993735" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0930502 0.0331314 0.001" pos="-0.139633 -0.901724 0.545494" quat="0.538305 0.401675 0.201702 -0.712882" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.117285 0.0360892 0.001" pos="-0.082036 -0.917786 0.726434" quat="0.819647 -0.103938 -0.384644 -0.411612" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0776889 0.034831 0.001" pos="0.313663 -0.710288 0.60248" quat="0.82249 -0.442073 -0.324602 -0.150714" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.109485 0.0386365 0.001" pos="-0.280482 -0.421159 0.815512" quat="0.233461 -0.182181 -0.125752 -0.946833" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0889507 0.0342291 0.001" pos="0.194306 -0.727802 0.639585" quat="0.841889 0.477579 -0.188193 -0.166506" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0611308 0.0235937 0.001" pos="-0.221013 -0.306116 0.839702" quat="0.493475 -0.00157032 0.0340778 0.869091" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0843739 0.0278512 0.001" pos="0.245982 -0.48789 0.602814" quat="0.793291 -0.308813 -0.0349847 0.523546" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0634521 0.0236823 0.001" pos="0.177107 -0.532911 0.687837" quat="0.770276 -0.2277 -0.397297 0.443827" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.121492 0.05 0.001" pos="-0.114594 -0.370765 0.678193" quat="0.119499 -0.0180556 0.0367276 -0.99199" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.1096 0.0402423 0.001" pos="0.138759 -0.204791 0.454663" quat="0.656524 -0.188466 0.481816 0.548917" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.101384 0.0390643 0.001" pos="-0.215791 -0.879694 0.659743" quat="0.131349 -0.122617 0.0132665 -0.983634" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.103332 0.0353788 0.001" pos="-0.0732193 -0.373046 0.885549" quat="0.922352 -0.324928 -0.196616 -0.0709284" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0494533 0.0192195 0.001" pos="-0.0719065 -0.84671 0.613409" quat="0.871656 -0.19198 0.136122 -0.42992" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0680988 0.0250351 0.001" pos="0.148833 -0.227989 0.499473" quat="0.542594 -0.391546 0.115519 0.734124" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0685696 0.0301685 0.001" pos="-0.0758087 -0.866775 0.695717" quat="0.797785 -0.157966 -0.446908 -0.372639" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0783239 0.0314189 0.001" pos="-0.205886 -0.669352 0.797827" quat="0.821699 -0.100122 -0.560115 0.0325154" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0900555 0.0332576 0.001" pos="0.114615 -0.692619 0.634795" quat="0.49326 -0.269885 0.326665 -0.759702" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.118589 0.037477 0.001" pos="0.149651 -0.381668 0.752997" quat="0.952395 -0.140027 -0.266104 -0.050257" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.12257 0.0455234 0.001" pos="-0.111342 -0.38284 0.69345" quat="0.160503 -0.0820973 0.0952668 -0.978991" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0444653 0.0191058 0.001" pos="-0.19461 -0.647441 0.761605" quat="0.851121 0.249532 -0.424465 -0.18209" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.102784 0.0363595 0.001" pos="0.0665532 -0.204214 0.505717" quat="0.264904 -0.29607 -0.151318 0.905136" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.115106 0.0476252 0.001" pos="0.0369105 -0.199203 0.619724" quat="0.591939 -0.310287 0.0270488 0.74337" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0679918 0.021935 0.001" pos="-0.233397 -0.317098 0.810068" quat="0.402737 -0.0493218 -0.0741081 0.910977" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.120654 0.0409736 0.001" pos="0.208917 -0.839729 0.543434" quat="0.61526 -0.130679 0.137413 -0.765177" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.104446 0.0361672 0.001" pos="0.049324 -0.555632 0.672755" quat="0.213218 0.137016 -0.223568 0.94116" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0852281 0.0318356 0.001" pos="-0.0931192 -0.253485 0.773412" quat="0.450931 0.0681677 0.281216 0.844353" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0491932 0.0190997 0.001" pos="-0.226192 -0.553587 0.741848" quat="0.675005 0.275248 0.111064 0.675479" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.045362 0.0195325 0.001" pos="0.106493 -0.295482 0.687404" quat="0.974626 -0.093984 -0.0974254 0.178269" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0653711 0.0277627 0.001" pos="-0.195789 -0.673969 0.768711" quat="0.827698 -0.127113 -0.273018 -0.473519" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0559339 0.0175772 0.001" pos="0.233142 -0.525191 0.592056" quat="0.850517 -0.269055 0.0844437 0.443959" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0535938 0.02296 0.001" pos="0.147426 -0.618707 0.659746" quat="0.743582 -0.162254 -0.374097 0.529916" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.107092 0.0425778 0.001" pos="0.0754436 -0.172921 0.696591" quat="0.689679 -0.0495632 -0.0606167 0.71987" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.122692 0.0467599 0.001" pos="0.106855 -0.251188 0.736786" quat="0.907458 0.0760245 -0.207763 0.357175" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.116405 0.0463793 0.001" pos="0.18375 -0.785361 0.57465" quat="0.873025 0.013473 0.046333 -0.485282" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0731144 0.0312623 0.001" pos="0.0655299 -0.375427 0.717723" quat="0.53673 -0.342388 0.0640799 -0.768496" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0659629 0.0293336 0.001" pos="-0.204719 -0.652078 0.768644" quat="0.616028 0.518727 -0.34178 0.484374" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0951876 0.0299796 0.001" pos="-0.0735844 -0.369089 0.874881" quat="0.234 -0.581531 -0.123964 -0.76922" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0891574 0.0316888 0.001" pos="0.354693 -0.701153 0.576417" quat="0.824698 -0.526523 -0.20548 0.0206122" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.121738 0.0454749 0.001" pos="-0.257354 -0.478655 0.85658" quat="0.434016 -0.131891 -0.154254 -0.877747" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.117696 0.044478 0.001" pos="0.253201 -0.35749 0.661365" quat="0.872476 -0.294992 -0.117787 -0.371337" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0616228 0.0196038 0.001" pos="0.195574 -0.501689 0.664966" quat="0.655467 0.0233572 -0.279085 0.701376" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0754568 0.0248837 0.001" pos="0.240968 -0.315818 0.617864" quat="0.873968 -0.437844 -0.0200825 -0.209926" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0984138 0.0313081 0.001" pos="-0.0679988 -0.905459 0.725717" quat="0.816252 0.0944141 -0.52522 -0.221274" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0574657 0.0195554 0.001" pos="-0.153075 -0.42583 0.880617" quat="0.80398 -0.230055 -0.179072 -0.51829" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0425581 0.0163186 0.001" pos="-0.0929465 -0.872851 0.614949" quat="0.832194 -0.286815 0.268979 -0.390948" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0729307 0.0316296 0.001" pos="0.103322 -0.667866 0.641512" quat="0.414102 0.208546 -0.507583 -0.726214" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.107965 0.0444633 0.001" pos="-0.0563243 -0.932726 0.661285" quat="0.882666 -0.148039 -0.0621844 -0.441723" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0547025 0.0176679 0.001" pos="0.235829 -0.755423 0.526983" quat="0.67859 0.262397 -0.152855 -0.668804" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0775479 0.0268458 0.001" pos="0.131337 -0.211153 0.579081" quat="0.817182 -0.196834 0.275798 0.466267" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0908986 0.0361882 0.001" pos="0.0145686 -0.272025 0.731475" quat="0.869116 0.257154 0.281653 0.314931" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0861924 0.0317943 0.001" pos="0.0659519 -0.294292 0.784193" quat="0.987582 -0.0135462 0.0753907 0.137163" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0470561 0.0203918 0.001" pos="0.170526 -0.652649 0.617404" quat="0.797412 -0.0821875 0.026194 -0.597238" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.088679 0.0333003 0.001" pos="0.222961 -0.267979 0.69516" quat="0.890323 -0.437923 0.0217213 0.122785" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0607088 0.0238296 0.001" pos="-0.184893 -0.556312 0.717672" quat="0.828737 -0.0494924 -0.261875 0.492104" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0627474 0.0228793 0.001" pos="0.321868 -0.696018 0.523827" quat="0.971536 0.146764 0.136281 0.126512" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0875648 0.0270284 0.001" pos="-0.128282 -0.890836 0.548178" quat="0.420311 0.551859 -0.0228376 -0.719909" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0486233 0.0155547 0.001" pos="-0.284564 -0.644173 0.707637" quat="0.149151 0.200645 0.442748 0.861086" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0640303 0.0275944 0.001" pos="0.328709 -0.703121 0.519263" quat="0.954765 0.215105 0.178744 0.101013" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0459163 0.016741 0.001" pos="0.276973 -0.770351 0.551239" quat="0.942816 0.112539 0.22744 -0.216111" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0413631 0.0179859 0.001" pos="0.136098 -0.645652 0.610888" quat="0.590888 -0.0696639 0.0273726 -0.803274" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0605922 0.0211664 0.001" pos="-0.274335 -0.639585 0.762744" quat="0.420373 0.314944 -0.164615 0.834864" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0906329 0.0285471 0.001" pos="0.27706 -0.786615 0.457816" quat="0.750762 0.14091 0.453209 -0.45946" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0845752 0.0325714 0.001" pos="0.0556727 -0.202803 0.578887" quat="0.396223 -0.397773 -0.108057 0.820431" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0599683 0.0184907 0.001" pos="0.0445565 -0.35652 0.705797" quat="0.46949 -0.165495 -0.127441 -0.857875" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0940489 0.0339304 0.001" pos="-0.276804 -0.515748 0.734404" quat="0.542627 0.0568209 0.0785428 0.834361" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0783602 0.0243915 0.001" pos="0.159637 -0.770006 0.623566" quat="0.249243 -0.355017 0.0465703 -0.899818" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.120147 0.0363216 0.001" pos="0.0196253 -0.317783 0.786976" quat="-0.0129088 -0.369158 0.290885 -0.882577" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.117068 0.0396064 0.001" pos="-0.0873916 -0.260382 0.629604" quat="0.231225 -0.281318 -0.15616 0.918155" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0938771 0.0414139 0.001" pos="-0.0427598 -0.330347 0.894788" quat="0.608574 -0.435575 -0.485701 -0.451671" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0547773 0.0230823 0.001" pos="0.0467619 -0.361446 0.727896" quat="0.749223 -0.313537 -0.472333 -0.342433" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.10519 0.0318158 0.001" pos="0.134035 -0.355469 0.754968" quat="0.957311 0.0729797 -0.253717 0.117713" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.117536 0.0372981 0.001" pos="-0.033172 -0.263333 0.702296" quat="0.501682 -5.4255e-05 -0.0585815 0.863066" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.114651 0.0371345 0.001" pos="0.138132 -0.808692 0.525489" quat="0.393521 0.271672 -0.300361 -0.825299" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.059036 0.0245472 0.001" pos="-0.0923262 -0.288695 0.80332" quat="0.313975 0.0862858 -0.0485893 0.944253" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0479617 0.015 0.001" pos="-0.0909129 -0.885366 0.626797" quat="0.88233 0.139815 -0.0383725 -0.447742" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0454216 0.015 0.001" pos="0.13187 -0.351652 0.671536" quat="0.670752 0.553191 -0.433412 -0.237117" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0624423 0.0219426 0.001" pos="0.31533 -0.717579 0.492787" quat="0.905956 -0.240361 0.320753 0.136337" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0800733 0.0273971 0.001" pos="0.206112 -0.786943 0.554752" quat="0.626064 -0.112763 -0.0116789 -0.771487" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0799891 0.027514 0.001" pos="0.289755 -0.689348 0.459055" quat="0.842969 0.263782 0.446813 -0.142058" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0644769 0.0234712 0.001" pos="0.0272626 -0.245389 0.64663" quat="0.57699 -0.138141 0.221167 0.774005" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.100649 0.0329189 0.001" pos="-0.314655 -0.544469 0.702621" quat="0.340647 -0.0099792 0.160324 0.926367" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0980681 0.037397 0.001" pos="-0.277256 -0.527901 0.679253" quat="0.390907 0.245909 0.52453 0.715254" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0537609 0.0212212 0.001" pos="0.239838 -0.777799 0.509772" quat="0.581833 0.31393 -0.0102559 -0.750208" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.119809 0.0461707 0.001" pos="0.051115 -0.233044 0.738616" quat="0.894251 -0.0470524 0.233137 0.379141" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.104805 0.0429471 0.001" pos="0.0330416 -0.220423 0.613673" quat="0.620285 0.196345 0.558129 0.514963" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0413967 0.015 0.001" pos="0.078837 -0.361029 0.722007" quat="0.906069 -0.297538 -0.292326 0.0711074" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0569687 0.0243615 0.001" pos="-0.289967 -0.647707 0.694564" quat="0.0357146 0.0737955 0.00827012 -0.996599" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0949429 0.0325115 0.001" pos="0.144213 -0.208113 0.567199" quat="0.795575 -0.321779 0.191282 0.476371" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.117171 0.05 0.001" pos="-0.0587702 -0.360833 0.880266" quat="0.917111 0.343743 -0.164022 0.117663" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0794718 0.0325575 0.001" pos="-0.136396 -0.428309 0.887853" quat="0.806623 -0.206493 -0.237324 -0.500398" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.1214 0.0392532 0.001" pos="0.0428092 -0.660807 0.731267" quat="0.0270645 0.390612 0.129709 0.910969" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.111714 0.0438371 0.001" pos="0.0166286 -0.246802 0.720301" quat="0.873144 -0.00487225 0.241581 0.423362" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0771872 0.0249233 0.001" pos="0.103488 -0.367962 0.720896" quat="0.878449 -0.0536513 -0.454296 -0.138073" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.068909 0.0290009 0.001" pos="0.258296 -0.73918 0.498725" quat="0.892181 0.124248 0.295033 -0.31864" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.108947 0.0360865 0.001" pos="0.332556 -0.731955 0.436589" quat="0.823461 -0.234955 0.515485 0.0313729" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.119009 0.0498268 0.001" pos="-0.168848 -0.906284 0.523387" quat="0.358022 0.473759 0.0600427 -0.802351" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0674004 0.0289289 0.001" pos="-0.179912 -0.705698 0.761162" quat="0.882597 -0.120118 -0.16915 -0.42188" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0989353 0.0440782 0.001" pos="-0.0199035 -0.926495 0.638954" quat="0.906402 0.254802 -0.11519 -0.316611" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0922571 0.0331447 0.001" pos="-0.169642 -0.756943 0.705563" quat="0.868146 0.0285217 -0.117595 -0.481333" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.107703 0.033588 0.001" pos="0.0909011 -0.50626 0.692906" quat="0.369784 0.326925 0.184837 0.849832" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0514535 0.0184683 0.001" pos="-0.00193071 -0.324235 0.685587" quat="0.461356 -0.0570453 -0.152186 0.872202" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0519779 0.0196856 0.001" pos="0.0542755 -0.289227 0.7197" quat="0.859384 0.307556 -0.134836 0.385601" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0739513 0.024153 0.001" pos="-0.31049 -0.6426 0.702018" quat="0.037765 -0.0530489 0.440022 0.895623" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.102655 0.0356739 0.001" pos="-0.29306 -0.310184 0.772305" quat="0.162972 -0.134332 -0.239128 0.947741" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0943723 0.0297892 0.001" pos="0.151483 -0.165786 0.604003" quat="0.658678 -0.0312901 0.0791511 0.747596" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0685143 0.0291844 0.001" pos="-0.205053 -0.430778 0.855362" quat="0.391062 -0.380856 0.120971 -0.829087" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.101235 0.0321346 0.001" pos="0.0589247 -0.32446 0.779703" quat="0.934772 0.309831 -0.0401088 0.169105" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0448239 0.015 0.001" pos="0.30232 -0.723292 0.594095" quat="0.838168 -0.181016 -0.450138 -0.249164" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.115577 0.0386115 0.001" pos="0.146863 -0.482635 0.709164" quat="0.599723 0.334848 0.0459802 0.725323" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0857906 0.0374254 0.001" pos="-0.096037 -0.402318 0.882821" quat="0.934586 0.0890038 -0.287036 -0.19036" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.112557 0.0476975 0.001" pos="0.0794624 -0.223791 0.711196" quat="0.740455 0.474737 0.164879 0.446279" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.120837 0.0414872 0.001" pos="0.266348 -0.220596 0.530105" quat="0.931921 -0.269136 0.0415145 0.239509" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0536223 0.0168738 0.001" pos="-0.248493 -0.373673 0.813171" quat="0.136212 -0.158744 0.0588499 -0.976106" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0800694 0.0296817 0.001" pos="0.103178 -0.240925 0.649837" quat="0.876865 0.0778709 0.229144 0.415375" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.115965 0.0450341 0.001" pos="0.12859 -0.562384 0.674567" quat="0.765615 0.0986704 -0.181693 0.609167" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0717841 0.026941 0.001" pos="-0.303259 -0.667513 0.695283" quat="0.161857 0.0314577 0.371413 -0.91371" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0561272 0.0230222 0.001" pos="0.126574 -0.222741 0.595955" quat="0.849046 -0.104142 0.311393 0.413896" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.120734 0.0377295 0.001" pos="0.220584 -0.843507 0.488891" quat="0.675661 0.18371 0.283583 -0.65522" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.119868 0.0497719 0.001" pos="-0.0566697 -0.393095 0.86893" quat="0.969653 0.0867995 -0.226113 -0.0333285" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.105227 -0.34517 0.3" quat="0.933508 0 0 -0.358557" material="board"/>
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
    <body name="avocado" pos="0.0047726 -0.38517 0.570102" quat="0.99229 0.0348516 0.118939 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0175728 0.0175728 0.0193212" pos="0 0 -0.00644513" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0119277 0.0119277 0.0172905" pos="0 0 0.00847579" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0237663 -0.000468168 -0.00204244 0.0514301" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000468168 -0.00204244 0.0514301 -0.00187267 -0.00816976 0.079094" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00187267 -0.00816976 0.079094 -0.00421351 -0.018382 0.106758" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.00916034 -0.064166 0.580609" xyaxes="-0.99984 0.017913 0 0.000391997 0.0218799 0.999761" fovy="69.4"/>
  </worldbody>
</mujoco>
