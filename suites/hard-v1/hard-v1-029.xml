<mujoco model="hard-v1-029">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.346496" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.346496 -0.00815377 -0.417849 0.542352" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.00815377 -0.417849 0.542352 -0.0331237 -0.419771 0.68482" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.0331237 -0.419771 0.68482 -0.0713828 -0.415682 0.763063" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.0331237 -0.419771 0.68482 -0.0248034 -0.361313 0.773659" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.0331237 -0.419771 0.68482 -0.0324023 -0.379672 0.762942" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.00815377 -0.417849 0.542352 0.0511864 -0.376655 0.668979" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.0511864 -0.376655 0.668979 0.110024 -0.360229 0.73541" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.0511864 -0.376655 0.668979 0.0581815 -0.305437 0.72685" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="0.0511864 -0.376655 0.668979 0.0386198 -0.342446 0.775211" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.00815377 -0.417849 0.542352 0.0427389 -0.314364 0.65811" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.0427389 -0.314364 0.65811 0.055183 -0.284979 0.672724" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.0427389 -0.314364 0.65811 0.0692124 -0.293451 0.707138" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.0427389 -0.314364 0.65811 0.0306903 -0.288056 0.691283" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.012" fromto="0.01 -0.5 0.346496 -0.146264 -0.566799 0.5619" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="-0.146264 -0.566799 0.5619 -0.269069 -0.652901 0.696195" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.269069 -0.652901 0.696195 -0.368941 -0.620071 0.811067" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.269069 -0.652901 0.696195 -0.322001 -0.689447 0.840252" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.146264 -0.566799 0.5619 -0.304821 -0.511998 0.661665" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.304821 -0.511998 0.661665 -0.421702 -0.520419 0.726783" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.304821 -0.511998 0.661665 -0.374325 -0.460544 0.764542" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.304821 -0.511998 0.661665 -0.446276 -0.530584 0.720016" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="-0.146264 -0.566799 0.5619 -0.258155 -0.674247 0.686292" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.258155 -0.674247 0.686292 -0.306108 -0.739085 0.805671" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.258155 -0.674247 0.686292 -0.348389 -0.755504 0.744991" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.346496 -0.0180636 -0.639162 0.581909" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="-0.0180636 -0.639162 0.581909 -0.121342 -0.726921 0.732169" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="-0.121342 -0.726921 0.732169 -0.218956 -0.818068 0.820925" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.006" fromto="-0.121342 -0.726921 0.732169 -0.248691 -0.754046 0.811768" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00848528" fromto="-0.0180636 -0.639162 0.581909 0.0237899 -0.737038 0.770187" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.0237899 -0.737038 0.770187 0.0523713 -0.74828 0.901442" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.0237899 -0.737038 0.770187 -0.00805118 -0.809036 0.918909" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.0237899 -0.737038 0.770187 0.0029794 -0.759151 0.92123" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.012" fromto="0.01 -0.5 0.346496 0.0639686 -0.599628 0.4823" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="0.0639686 -0.599628 0.4823 0.0384207 -0.644301 0.587225" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.0384207 -0.644301 0.587225 0.0540866 -0.630676 0.668412" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.0384207 -0.644301 0.587225 0.0139345 -0.649936 0.663138" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="0.0384207 -0.644301 0.587225 0.0126659 -0.630586 0.675882" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="0.0639686 -0.599628 0.4823 0.0943171 -0.573579 0.581729" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="0.0943171 -0.573579 0.581729 0.115475 -0.582576 0.654772" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.0943171 -0.573579 0.581729 0.126725 -0.531738 0.633461" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.0069282" fromto="0.0639686 -0.599628 0.4823 0.161292 -0.583399 0.559936" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="0.161292 -0.583399 0.559936 0.234102 -0.59842 0.586198" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="0.161292 -0.583399 0.559936 0.198886 -0.574157 0.631542" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.012" fromto="0.01 -0.5 0.346496 0.132023 -0.481054 0.59565" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.0069282" fromto="0.132023 -0.481054 0.59565 0.239783 -0.515999 0.754653" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="0.239783 -0.515999 0.754653 0.315469 -0.56016 0.840778" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00489898" fromto="0.239783 -0.515999 0.754653 0.353107 -0.503611 0.837248" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.0069282" fromto="0.132023 -0.481054 0.59565 0.261627 -0.43256 0.690311" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.00489898" fromto="0.261627 -0.43256 0.690311 0.380691 -0.432231 0.735633" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.00489898" fromto="0.261627 -0.43256 0.690311 0.338099 -0.368019 0.711807" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.0069282" fromto="0.132023 -0.481054 0.59565 0.245065 -0.398028 0.688257" material="bark"/>
    <geom name="branch_51" type="capsule" size="0.004" fromto="0.245065 -0.398028 0.688257 0.329172 -0.344484 0.704125" material="bark"/>
    <geom name="branch_52" type="capsule" size="0.004" fromto="0.245065 -0.398028 0.688257 0.273644 -0.352539 0.772531" material="bark"/>
    <geom name="branch_53" type="capsule" size="0.004" fromto="0.245065 -0.398028 0.688257 0.305206 -0.335973 0.703449" material="bark"/>
    <geom name="branch_54" type="capsule" size="0.003" fromto="-0.0311001 -0.419615 0.673273 -0.0192274 -0.398494 0.675639" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0832269 0.0277568 0.001" pos="0.323731 -0.247524 0.69429" quat="0.690113 -0.0403678 0.0287812 0.722001" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0569599 0.0252109 0.001" pos="-0.365133 -0.663524 0.708865" quat="0.180759 0.130684 0.206478 -0.952688" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0951024 0.0298707 0.001" pos="-0.26708 -0.757185 0.888985" quat="0.436748 0.203799 -0.462908 0.743931" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.114123 0.0426462 0.001" pos="-0.486427 -0.646626 0.764541" quat="0.148857 0.151343 0.249787 -0.944745" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0869882 0.0268645 0.001" pos="-0.428839 -0.605891 0.68504" quat="0.469598 0.220669 -0.188331 -0.833855" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0846753 0.0362281 0.001" pos="0.358564 -0.327719 0.61597" quat="0.825372 -0.202457 0.452317 0.270522" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0984292 0.033471 0.001" pos="0.0114414 -0.919429 0.901602" quat="0.741345 0.19061 -0.0617779 -0.640515" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0436089 0.015 0.001" pos="0.223727 -0.625119 0.632459" quat="0.859004 0.110626 -0.15503 -0.475226" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0699926 0.0215072 0.001" pos="0.0792919 -0.670569 0.868543" quat="0.841586 -0.132674 -0.213706 0.477976" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0909113 0.0287076 0.001" pos="-0.447574 -0.439266 0.788246" quat="0.591973 0.139881 -0.326619 0.723409" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0662476 0.0289796 0.001" pos="0.0901753 -0.217078 0.689001" quat="0.792481 -0.0312889 0.117243 0.597702" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0990644 0.0310731 0.001" pos="0.343716 -0.42387 0.823863" quat="0.770663 0.469327 -0.406396 -0.14371" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.116825 0.0473054 0.001" pos="-0.26308 -0.80279 0.860772" quat="0.842335 -0.0249438 -0.119931 -0.524849" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0853114 0.0282178 0.001" pos="0.40864 -0.534162 0.814211" quat="0.839577 -0.509427 0.04683 0.182759" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0982794 0.0406652 0.001" pos="-0.105175 -0.850735 0.803495" quat="0.843318 -0.0642821 -0.179811 -0.502345" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0740291 0.0326759 0.001" pos="-0.246693 -0.820114 0.87141" quat="0.666202 -0.259608 -0.248081 -0.653632" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0663486 0.0216108 0.001" pos="0.0747003 -0.721919 0.91607" quat="0.923714 -0.230225 -0.272245 0.140113" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.118555 0.0414376 0.001" pos="-0.243741 -0.845125 0.909324" quat="0.720038 -0.00877041 -0.501388 -0.479665" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0731287 0.0329035 0.001" pos="-0.208763 -0.730172 0.871988" quat="0.619333 0.318387 -0.574049 0.430725" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.122158 0.0379755 0.001" pos="-0.45781 -0.557171 0.810586" quat="0.42273 -0.0928714 -0.235052 -0.870302" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0639375 0.0251189 0.001" pos="-0.359629 -0.692309 0.840002" quat="0.383991 0.116379 -0.304478 0.863886" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0411002 0.0169793 0.001" pos="0.0869722 -0.317513 0.780372" quat="0.865174 -0.418309 -0.211817 0.177832" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.082912 0.0323988 0.001" pos="0.206271 -0.569599 0.629574" quat="0.992804 -0.106995 0.00757003 0.0532384" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0650064 0.0288033 0.001" pos="-0.377962 -0.681622 0.861377" quat="0.599368 -0.290485 -0.17292 -0.725586" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0553206 0.0232475 0.001" pos="0.0844567 -0.312043 0.778152" quat="0.431215 0.381421 -0.0162838 0.8175" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0458413 0.0196781 0.001" pos="0.0697148 -0.256359 0.692791" quat="0.765486 -0.0938794 0.296568 0.563264" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0973243 0.04348 0.001" pos="0.108163 -0.752882 0.949815" quat="0.975876 0.0772917 -0.201377 0.0337592" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0974316 0.0367025 0.001" pos="0.0929089 -0.824068 0.958838" quat="0.881064 0.404153 -0.245409 0.0126509" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.119948 0.05 0.001" pos="0.0784686 -0.430993 0.806329" quat="0.954609 0.0162479 -0.25618 -0.151095" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0805223 0.027076 0.001" pos="-0.443766 -0.41387 0.720817" quat="0.327016 -0.130026 0.288452 0.890477" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.118826 0.0468519 0.001" pos="-0.287454 -0.716269 0.828518" quat="0.222649 0.209713 0.144274 0.941081" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.11106 0.0394769 0.001" pos="0.429702 -0.544892 0.750452" quat="0.792696 -0.293298 0.10977 -0.52303" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.056755 0.0224386 0.001" pos="-0.414266 -0.571302 0.784308" quat="0.408971 -0.130052 0.17408 0.886299" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0620186 0.0203619 0.001" pos="0.409188 -0.500987 0.745861" quat="0.834492 -0.125064 -0.0114858 -0.536516" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.061554 0.0196798 0.001" pos="0.423035 -0.3762 0.705169" quat="0.856209 -0.208484 0.121131 0.456911" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0420852 0.0189223 0.001" pos="0.00797903 -0.696499 0.840454" quat="0.524595 0.0103167 -0.403799 0.749426" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0884883 0.0353823 0.001" pos="-0.465868 -0.449452 0.676369" quat="0.411808 -0.0838088 0.266098 0.867515" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.063194 0.0229963 0.001" pos="0.0293958 -0.769465 0.974999" quat="0.857428 -0.0653143 -0.438236 0.261725" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.051465 0.0165368 0.001" pos="-0.0889422 -0.344801 0.765155" quat="0.271842 0.0276799 0.0366493 0.961245" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0852349 0.0378221 0.001" pos="0.421384 -0.3431 0.756769" quat="0.823086 0.159746 -0.0224128 0.544526" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.112193 0.0461922 0.001" pos="0.0831576 -0.31063 0.743665" quat="0.796414 -0.545174 -0.109724 0.237635" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0557417 0.0241822 0.001" pos="-0.444212 -0.55677 0.77745" quat="0.345934 -0.537758 -0.118663 -0.759648" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.112817 0.0497363 0.001" pos="0.0535408 -0.26888 0.737678" quat="0.898925 0.0158336 0.141944 0.414168" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0721381 0.0222087 0.001" pos="0.0528336 -0.345455 0.745094" quat="0.89927 0.389385 0.0843879 0.180475" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0731767 0.0320916 0.001" pos="-0.43236 -0.679564 0.804503" quat="0.357702 -0.00418496 0.075007 -0.930809" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0532831 0.0182263 0.001" pos="-0.292984 -0.78236 0.755951" quat="0.788037 -0.223482 -0.137702 -0.556858" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.107594 0.0379816 0.001" pos="-0.238059 -0.864603 0.713235" quat="0.516729 0.0995193 0.456349 -0.717518" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0621695 0.0240995 0.001" pos="0.387453 -0.393008 0.673387" quat="0.884803 -0.145853 0.288495 0.335592" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.116025 0.05 0.001" pos="-0.463453 -0.608226 0.626172" quat="0.470192 0.121401 0.384696 -0.784978" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0470944 0.0208291 0.001" pos="0.100276 -0.30379 0.759397" quat="0.602749 0.241247 -0.016094 0.760418" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.104145 0.0427491 0.001" pos="0.100461 -0.608217 0.675294" quat="0.309377 -0.297604 -0.427293 -0.7957" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0667255 0.0200936 0.001" pos="-0.0380292 -0.737377 0.931951" quat="0.445236 0.270397 -0.142746 0.84159" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0556644 0.0219209 0.001" pos="-0.417681 -0.536383 0.791585" quat="0.64708 -0.246512 -0.595731 -0.40697" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0447493 0.0197984 0.001" pos="-0.0122898 -0.867293 0.906332" quat="0.681481 -0.0106701 0.165605 -0.712773" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0787363 0.0284592 0.001" pos="0.40894 -0.432944 0.651969" quat="0.908334 -0.000709566 0.418232 -0.00333135" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0568628 0.0213378 0.001" pos="0.310556 -0.308764 0.651762" quat="0.708948 -0.248871 0.247518 0.611711" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0492405 0.016749 0.001" pos="-0.0355748 -0.409363 0.807971" quat="0.614648 -0.226828 -0.433338 -0.618849" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.102086 0.0353134 0.001" pos="-0.0507565 -0.453204 0.827522" quat="0.454044 -0.44659 -0.148857 -0.756468" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0768817 0.0332444 0.001" pos="0.349403 -0.438198 0.901666" quat="0.670082 -0.175607 -0.61979 0.368798" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0741078 0.0275353 0.001" pos="0.37706 -0.386632 0.641488" quat="0.911084 0.138 0.384933 -0.0520512" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0944893 0.0318141 0.001" pos="0.378667 -0.346662 0.753797" quat="0.991711 -0.110879 0.0318292 0.0565893" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.085084 0.0281598 0.001" pos="0.209753 -0.505408 0.588492" quat="0.882964 -0.392056 0.119218 0.229027" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.101687 0.036672 0.001" pos="0.377901 -0.30883 0.604274" quat="0.698878 -0.46944 0.320685 0.434001" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.102686 0.0344622 0.001" pos="0.162012 -0.252543 0.71037" quat="0.966154 -0.0876326 0.0509508 0.237217" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.100461 0.0325933 0.001" pos="0.333298 -0.593262 0.886233" quat="0.676974 -0.33768 -0.168354 -0.63193" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.123235 0.0491465 0.001" pos="0.0639027 -0.705722 0.663511" quat="0.574141 -0.105072 -0.0706789 -0.808904" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0574104 0.0177552 0.001" pos="0.399945 -0.396982 0.69944" quat="0.980816 0.054459 0.0664811 -0.17497" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0952695 0.0305714 0.001" pos="-0.128008 -0.507105 0.758205" quat="0.445957 -0.138382 0.200975 -0.861151" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.109486 0.0455681 0.001" pos="-0.0521202 -0.65967 0.723816" quat="0.168037 -0.220975 -0.201632 -0.939296" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0684551 0.021357 0.001" pos="-0.0799462 -0.763776 0.929398" quat="0.0413557 -0.0382399 -0.303907 -0.951035" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0659125 0.0220271 0.001" pos="0.184448 -0.580417 0.610278" quat="0.994426 -0.101324 0.024849 -0.0152372" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0748791 0.0227958 0.001" pos="-0.302048 -0.686538 0.796657" quat="0.407174 0.0339458 0.224591 0.884656" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0640084 0.0248782 0.001" pos="0.388016 -0.490786 0.770818" quat="0.861604 -0.383043 0.245741 0.224785" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.108253 0.0381081 0.001" pos="-0.0496878 -0.713212 0.960986" quat="0.244367 0.162054 -0.418415 0.859623" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0441634 0.0189079 0.001" pos="0.0474362 -0.236984 0.670216" quat="0.786095 -0.0944376 0.102806 0.602135" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0491398 0.0201083 0.001" pos="0.0592948 -0.39074 0.811249" quat="0.782627 -0.217506 -0.22394 -0.538551" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0990648 0.0381515 0.001" pos="0.415416 -0.506334 0.815027" quat="0.749045 0.302489 -0.550194 -0.211468" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.117873 0.0369054 0.001" pos="0.35395 -0.381078 0.819603" quat="0.80371 -0.00932068 -0.0538141 0.59251" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.11811 0.0472813 0.001" pos="0.462513 -0.415265 0.709107" quat="0.973363 -0.141063 0.0360829 -0.177096" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0920723 0.0299551 0.001" pos="0.124306 -0.238904 0.605613" quat="0.606076 0.675906 0.408401 -0.0950313" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0707468 0.0315653 0.001" pos="0.321223 -0.311639 0.715993" quat="0.915388 0.0310773 0.17443 0.361488" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0671095 0.0236137 0.001" pos="-0.102648 -0.356105 0.778917" quat="0.0998869 0.165373 0.0838381 0.977571" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0640714 0.0270972 0.001" pos="-0.312457 -0.791186 0.794387" quat="0.706363 -0.37261 -0.231497 -0.555539" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0601476 0.0254901 0.001" pos="0.334983 -0.313636 0.753263" quat="0.897422 -0.320553 0.0353223 0.30105" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0670441 0.022914 0.001" pos="-0.392407 -0.648087 0.848227" quat="0.250936 0.0891951 0.145032 0.952912" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.092955 0.0320377 0.001" pos="0.424425 -0.580447 0.811477" quat="0.879578 0.238032 0.0244208 -0.411202" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.091135 0.0279731 0.001" pos="-0.41094 -0.472431 0.808384" quat="0.293448 0.595126 -0.00238946 0.748136" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.112241 0.0387991 0.001" pos="0.117003 -0.79466 0.96514" quat="0.945345 0.233201 -0.206374 -0.0966943" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.118431 0.0432651 0.001" pos="-0.486128 -0.598076 0.751175" quat="0.129781 -0.209822 0.194405 0.949388" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0882133 0.031483 0.001" pos="0.21176 -0.270753 0.784121" quat="0.247433 0.372814 0.668374 0.594191" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.108329 0.0436922 0.001" pos="-0.488498 -0.576974 0.622139" quat="0.320911 0.312061 0.231469 -0.863745" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0737276 0.0240926 0.001" pos="0.114941 -0.807316 0.891162" quat="0.854655 -0.370493 0.133314 -0.33842" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0726219 0.022095 0.001" pos="-0.0142857 -0.663923 0.711973" quat="0.239991 -0.228581 -0.148294 -0.931753" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0674119 0.0213056 0.001" pos="-0.0492034 -0.82286 0.924357" quat="0.416677 -0.0989082 0.165363 -0.888399" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.102686 0.0375258 0.001" pos="0.11814 -0.598043 0.709347" quat="0.147195 -0.394762 -0.0921456 -0.902222" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.10315 0.041021 0.001" pos="-0.392488 -0.809322 0.654575" quat="0.383062 0.350188 0.15581 -0.84045" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0626377 0.0255097 0.001" pos="0.330322 -0.449316 0.782094" quat="0.759704 -0.22387 -0.531782 -0.299899" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.123772 0.0459466 0.001" pos="0.315165 -0.56867 0.482861" quat="0.88953 -0.213976 0.353403 0.195083" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0527038 0.019927 0.001" pos="-0.461914 -0.484303 0.689666" quat="0.323899 -0.220904 0.141491 0.908995" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.105175 0.0393013 0.001" pos="-0.375254 -0.515289 0.763776" quat="0.594535 0.045714 0.162765 0.786095" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0753199 0.0259848 0.001" pos="-0.0465323 -0.34481 0.750976" quat="0.0251487 0.0721167 0.353082 0.93247" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.104576 0.0417148 0.001" pos="-0.446975 -0.387094 0.708351" quat="0.381359 -0.17902 0.1215 0.898752" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0448584 0.0155545 0.001" pos="-0.439685 -0.487195 0.675778" quat="0.377724 -0.169242 0.157491 0.896593" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0955425 0.0308696 0.001" pos="0.413635 -0.364581 0.631171" quat="0.774672 0.491471 0.344779 -0.19866" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0980193 0.0371402 0.001" pos="0.444908 -0.510714 0.685734" quat="0.868626 -0.172003 0.320721 -0.336216" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0993425 0.0364513 0.001" pos="-0.304305 -0.80403 0.69724" quat="0.5526 0.266696 -0.11118 -0.781758" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.100353 0.0423548 0.001" pos="0.325241 -0.49455 0.793505" quat="0.714153 -0.364034 -0.288359 -0.52375" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.111984 0.04406 0.001" pos="-0.44969 -0.62699 0.682463" quat="0.511171 -0.0600397 0.299621 -0.803322" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0447577 0.0152112 0.001" pos="0.0203543 -0.743738 0.905036" quat="0.795827 -0.0333555 -0.475584 0.373318" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0493954 0.0158999 0.001" pos="-0.342961 -0.718036 0.785062" quat="0.183143 0.533175 -0.114225 0.818007" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0544253 0.0176361 0.001" pos="-0.472718 -0.504125 0.682603" quat="0.187112 -0.312372 0.172559 0.915224" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.120066 0.05 0.001" pos="-0.221929 -0.714927 0.9074" quat="0.850265 0.292754 -0.372807 0.228823" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0401542 0.0150424 0.001" pos="0.00711066 -0.774659 0.959286" quat="0.785845 0.141058 -0.382287 0.465196" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0667762 0.0252358 0.001" pos="-0.336331 -0.549591 0.795015" quat="0.695377 -0.201227 -0.324998 0.608552" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.115346 0.0413256 0.001" pos="-0.131909 -0.824269 0.898699" quat="0.0912268 0.0259773 -0.239061 -0.966361" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0662778 0.023091 0.001" pos="0.387452 -0.430764 0.826307" quat="0.838466 0.0908854 0.136603 0.519668" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0463652 0.0179204 0.001" pos="0.325357 -0.284518 0.695786" quat="0.69179 -0.0265133 0.0678556 0.718415" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0810321 0.036256 0.001" pos="-0.473218 -0.449416 0.695107" quat="0.35195 -0.260065 -0.236227 0.867579" material="leaf"/>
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
    <body name="avocado" pos="-0.00924904 -0.369608 0.548854" quat="0.994808 0.100901 -0.0132397 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0206491 0.0206491 0.0311397" pos="0 0 -0.00149642" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0194331 0.0194331 0.0306682" pos="0 0 0.00196789" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0306361 -0.000728657 -0.000313201 0.0638312" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000728657 -0.000313201 0.0638312 -0.00291463 -0.0012528 0.0970264" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00291463 -0.0012528 0.0970264 -0.00655791 -0.00281881 0.130222" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0412728 -0.0515585 0.552367" xyaxes="-0.994969 -0.100181 0 0.00110088 -0.0109335 0.99994" fovy="69.4"/>
  </worldbody>
</mujoco>
