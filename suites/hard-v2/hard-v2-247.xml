<mujoco model="hard-v2-247">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.281283" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.281283 -0.00597512 -0.633969 0.497832" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.00597512 -0.633969 0.497832 -0.0435023 -0.76107 0.636688" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0435023 -0.76107 0.636688 -0.00768278 -0.838136 0.72133" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0435023 -0.76107 0.636688 -0.0366688 -0.886544 0.71083" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.0435023 -0.76107 0.636688 -0.0318559 -0.866766 0.72424" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.00597512 -0.633969 0.497832 -0.065632 -0.732787 0.631026" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.065632 -0.732787 0.631026 -0.0604298 -0.792709 0.719165" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="-0.065632 -0.732787 0.631026 -0.127076 -0.792126 0.699121" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.281283 0.103341 -0.562159 0.491914" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="0.103341 -0.562159 0.491914 0.119527 -0.517051 0.629685" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.119527 -0.517051 0.629685 0.142233 -0.454891 0.705224" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.119527 -0.517051 0.629685 0.161436 -0.469341 0.690542" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.119527 -0.517051 0.629685 0.0941515 -0.47809 0.708927" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="0.103341 -0.562159 0.491914 0.135727 -0.550423 0.662984" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.135727 -0.550423 0.662984 0.169387 -0.507531 0.75295" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="0.135727 -0.550423 0.662984 0.121572 -0.51105 0.777996" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.281283 0.0595036 -0.495419 0.472493" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="0.0595036 -0.495419 0.472493 0.174739 -0.470954 0.574316" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="0.174739 -0.470954 0.574316 0.224002 -0.403758 0.662587" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.006" fromto="0.174739 -0.470954 0.574316 0.204349 -0.427282 0.678158" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="0.0595036 -0.495419 0.472493 0.0540324 -0.52418 0.587474" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.006" fromto="0.0540324 -0.52418 0.587474 0.0465273 -0.565765 0.669376" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="0.0540324 -0.52418 0.587474 0.0670137 -0.49911 0.660938" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.281283 -0.0472747 -0.448832 0.476592" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="-0.0472747 -0.448832 0.476592 -0.124774 -0.443587 0.601867" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.124774 -0.443587 0.601867 -0.142639 -0.466056 0.688031" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.124774 -0.443587 0.601867 -0.212526 -0.400147 0.6539" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.124774 -0.443587 0.601867 -0.17328 -0.388696 0.669332" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.0472747 -0.448832 0.476592 -0.0177136 -0.401756 0.608345" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.0177136 -0.401756 0.608345 0.00537479 -0.333334 0.674755" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.0177136 -0.401756 0.608345 0.0164175 -0.329741 0.662999" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.0177136 -0.401756 0.608345 0.0149079 -0.332296 0.671468" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="-0.0472747 -0.448832 0.476592 -0.0352139 -0.370506 0.591082" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.0352139 -0.370506 0.591082 -0.0457206 -0.343261 0.698332" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="-0.0352139 -0.370506 0.591082 -0.0206848 -0.319511 0.619684" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.012" fromto="0.01 -0.5 0.281283 -0.0683177 -0.557691 0.466774" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="-0.0683177 -0.557691 0.466774 -0.0681597 -0.60805 0.610558" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.0681597 -0.60805 0.610558 -0.132869 -0.638781 0.702368" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="-0.0681597 -0.60805 0.610558 -0.106858 -0.603955 0.710489" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.0069282" fromto="-0.0683177 -0.557691 0.466774 -0.183883 -0.546573 0.551554" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="-0.183883 -0.546573 0.551554 -0.271029 -0.505225 0.576762" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.004" fromto="-0.183883 -0.546573 0.551554 -0.281885 -0.522574 0.588123" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.004" fromto="-0.183883 -0.546573 0.551554 -0.2317 -0.562928 0.640486" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.0069282" fromto="-0.0683177 -0.557691 0.466774 -0.113137 -0.517112 0.599095" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.004" fromto="-0.113137 -0.517112 0.599095 -0.1095 -0.502515 0.707602" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.004" fromto="-0.113137 -0.517112 0.599095 -0.143251 -0.449935 0.658405" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.004" fromto="-0.113137 -0.517112 0.599095 -0.120444 -0.452515 0.673689" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.003" fromto="-0.041625 -0.353881 0.656526 -0.0557679 -0.346663 0.653307" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0859543 0.0348239 0.001" pos="-0.112657 -0.733686 0.765652" quat="0.506443 0.436375 -0.364572 0.648212" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.101734 0.0384261 0.001" pos="-0.0824049 -0.360769 0.618728" quat="0.799075 -0.139375 0.131514 0.569875" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0957728 0.0380369 0.001" pos="-0.0632634 -0.331861 0.759686" quat="0.0852007 0.432491 -0.131304 0.887948" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0729063 0.0301656 0.001" pos="0.2175 -0.379945 0.558804" quat="0.738402 -0.349907 0.0300089 0.575697" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0798219 0.0327598 0.001" pos="-0.0757414 -0.584225 0.741881" quat="0.813866 -0.125025 -0.137524 -0.550524" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0422821 0.0181578 0.001" pos="0.068572 -0.49479 0.771744" quat="0.161975 -0.0494185 -0.377188 0.910523" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.116759 0.0403171 0.001" pos="0.128131 -0.327695 0.648271" quat="0.992517 -0.0715721 0.0236896 0.0960509" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0854745 0.0334731 0.001" pos="0.139979 -0.589817 0.666969" quat="0.975797 0.0448288 -0.117424 -0.178948" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.10184 0.0365064 0.001" pos="-0.0877431 -0.370962 0.603415" quat="0.820967 -0.138895 0.0879535 0.546795" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0400968 0.0176907 0.001" pos="-0.0346843 -0.901293 0.684377" quat="0.694859 0.0535576 0.349393 -0.626281" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0654281 0.0258385 0.001" pos="-0.0195855 -0.923659 0.67235" quat="0.756165 0.101951 0.2901 -0.577636" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0601857 0.0270489 0.001" pos="0.0208932 -0.476358 0.700396" quat="0.0313148 -0.0174451 0.108214 0.993481" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0770207 0.0342542 0.001" pos="0.0463386 -0.556328 0.791677" quat="0.105333 -0.262438 0.486491 -0.826655" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.11048 0.0442803 0.001" pos="0.265787 -0.504631 0.644413" quat="0.991125 -0.095789 0.0791221 -0.0472879" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0459885 0.0187613 0.001" pos="-0.165995 -0.338365 0.640484" quat="0.708362 -0.0692057 0.162725 0.683341" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.104415 0.0401339 0.001" pos="-0.141565 -0.937446 0.708249" quat="0.240673 0.0665414 -0.281447 -0.926518" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0746374 0.0292669 0.001" pos="0.28172 -0.384688 0.662849" quat="0.926583 -0.270223 0.0160184 0.261086" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0606628 0.0217084 0.001" pos="0.170825 -0.396506 0.668762" quat="0.789374 0.270226 0.403507 0.375565" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0411779 0.016895 0.001" pos="-0.274345 -0.526374 0.641558" quat="0.274083 0.212906 0.553359 0.757194" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.118995 0.0380949 0.001" pos="-0.199975 -0.271066 0.655692" quat="0.709793 0.0883224 0.047908 0.697207" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0992728 0.0365272 0.001" pos="0.0972262 -0.555731 0.792717" quat="0.441031 -0.564752 0.0587467 -0.695051" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0478199 0.0200871 0.001" pos="-0.121694 -0.774487 0.695562" quat="0.12195 -0.133096 -0.219828 -0.958691" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0540208 0.0223261 0.001" pos="-0.189454 -0.437388 0.706154" quat="0.266539 -0.482078 0.086353 -0.830121" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.099972 0.0421513 0.001" pos="0.0576237 -0.486654 0.747376" quat="0.163376 0.285841 0.212842 0.919947" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.10226 0.0405103 0.001" pos="-0.226432 -0.286879 0.626943" quat="0.656812 -0.0964503 0.0656074 0.744977" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.123589 0.0492262 0.001" pos="-0.192103 -0.510328 0.771726" quat="0.291322 -0.391734 -0.174454 -0.855127" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0664549 0.0232541 0.001" pos="0.0420848 -0.508947 0.727573" quat="0.617503 0.302358 -0.24356 0.684067" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0830515 0.0365746 0.001" pos="0.0790446 -0.423908 0.673766" quat="0.451302 0.151399 0.0123962 0.879347" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0668323 0.0230774 0.001" pos="-0.0343611 -0.912193 0.698962" quat="0.580131 0.0210165 0.207064 -0.787484" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0968312 0.0298756 0.001" pos="-0.113494 -0.820336 0.745408" quat="0.0225655 -0.419789 0.1309 -0.897849" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0962059 0.0344955 0.001" pos="0.248982 -0.468886 0.733072" quat="0.912348 0.384164 -0.141238 -0.00949762" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0999835 0.037375 0.001" pos="0.0755214 -0.477182 0.725933" quat="0.353835 0.700321 0.165665 0.597416" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0998068 0.0404515 0.001" pos="0.094966 -0.365327 0.687374" quat="0.708495 -0.0397816 0.0932716 0.698393" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0756487 0.0293179 0.001" pos="0.0892246 -0.513951 0.728803" quat="0.856757 0.00531438 -0.399024 0.326679" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.11518 0.0487796 0.001" pos="-0.144169 -0.813076 0.74058" quat="-0.030355 -0.313052 0.306754 -0.89832" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.105631 0.0413886 0.001" pos="-0.0702262 -0.838873 0.794696" quat="0.844371 -0.15058 -0.415038 -0.303491" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.112167 0.0378453 0.001" pos="0.118397 -0.390241 0.666803" quat="0.963379 -0.226317 -0.102784 -0.100586" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.11082 0.0447219 0.001" pos="0.169243 -0.445406 0.757217" quat="0.26687 -0.506921 -0.213355 -0.791386" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0444999 0.0175866 0.001" pos="0.0694481 -0.534816 0.780994" quat="0.204707 -0.0764715 -0.347205 -0.911974" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0459407 0.016842 0.001" pos="-0.156621 -0.485881 0.701332" quat="0.25565 -0.353437 -0.185239 -0.880575" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0534398 0.0162782 0.001" pos="-0.0621618 -0.567943 0.747764" quat="0.794836 0.441329 -0.121402 0.398404" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.112354 0.0451138 0.001" pos="-0.122183 -0.886269 0.792" quat="-0.0300075 -0.409547 0.256993 -0.874829" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0542706 0.0208111 0.001" pos="0.26475 -0.362933 0.626626" quat="0.654345 -0.618439 -0.056355 0.431496" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0577943 0.0254481 0.001" pos="-0.205019 -0.467342 0.692766" quat="-0.0217898 -0.274337 0.501005 -0.820523" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0629626 0.0199246 0.001" pos="-0.237791 -0.640336 0.647495" quat="0.46587 -0.493861 0.486473 -0.549919" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.105225 0.0401062 0.001" pos="0.277876 -0.49925 0.689553" quat="0.870286 0.476304 -0.0565556 -0.111977" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0940123 0.0368661 0.001" pos="-0.152405 -0.342841 0.704651" quat="0.00831016 0.0773094 0.073423 0.994265" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0576088 0.0241878 0.001" pos="0.202626 -0.422062 0.653935" quat="0.861947 -0.20172 0.193468 0.422997" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0415924 0.0167114 0.001" pos="0.0734026 -0.517009 0.677316" quat="0.810176 0.235777 -0.300207 0.44486" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0996464 0.0355261 0.001" pos="-0.190144 -0.540491 0.672651" quat="0.296157 0.0377173 0.258846 0.918622" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0533825 0.0233968 0.001" pos="-0.0540552 -0.611821 0.753223" quat="0.935037 -0.108572 -0.322675 -0.0989844" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0560525 0.0189742 0.001" pos="-0.062527 -0.815459 0.702052" quat="0.766065 0.410882 -0.437527 -0.22998" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.101513 0.0377457 0.001" pos="0.083016 -0.784141 0.749677" quat="0.955575 0.119731 -0.199136 0.181345" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0748522 0.0235478 0.001" pos="-0.287839 -0.51796 0.58264" quat="0.185789 -0.109402 -0.237726 0.947101" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.113635 0.05 0.001" pos="-0.268882 -0.399114 0.638602" quat="0.602085 0.326834 -0.0227249 0.728118" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0405161 0.015 0.001" pos="-0.0308438 -0.887254 0.709796" quat="0.535069 -0.0714419 0.299197 -0.786815" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.117474 0.0477188 0.001" pos="-0.0745579 -0.596706 0.809684" quat="0.813835 -0.194985 -0.544827 0.0530784" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0636001 0.022784 0.001" pos="-0.0598592 -0.56201 0.692847" quat="0.882902 -0.211813 -0.085891 -0.410174" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0794793 0.0274285 0.001" pos="-0.207087 -0.803886 0.653173" quat="0.048571 0.241087 -0.129063 -0.960656" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.102396 0.0365756 0.001" pos="-0.206795 -0.830628 0.626876" quat="0.184994 0.307403 -0.0731982 -0.93055" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.119927 0.0428454 0.001" pos="-0.351757 -0.511956 0.614706" quat="0.188989 -0.0640522 0.0230698 0.979616" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.063828 0.0213282 0.001" pos="-0.220075 -0.368066 0.585564" quat="0.405076 -0.305071 0.14478 0.849637" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0539656 0.0210244 0.001" pos="0.0598562 -0.830097 0.732737" quat="0.992505 -0.0677576 -0.0869276 0.0527916" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0740148 0.0260896 0.001" pos="0.0419037 -0.538884 0.731493" quat="0.0849487 -0.0464106 -0.628565 -0.77171" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0942963 0.0398048 0.001" pos="0.0371631 -0.393988 0.658939" quat="0.593552 0.105535 0.154574 0.782729" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.101482 0.0398894 0.001" pos="0.298423 -0.475111 0.701855" quat="0.921827 0.0968134 -0.28557 -0.243542" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.122925 0.0470942 0.001" pos="0.115692 -0.383021 0.746763" quat="0.55523 -0.0874667 -0.13898 0.815324" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.11655 0.0391387 0.001" pos="0.0274442 -0.41893 0.742441" quat="0.231968 0.166853 -0.191784 0.938919" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0959693 0.0334819 0.001" pos="-0.0241698 -0.968978 0.637601" quat="0.744863 -0.0386973 0.467616 -0.47436" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.106415 0.0411348 0.001" pos="-0.0763848 -0.603248 0.799434" quat="0.679021 0.497362 -0.321321 0.433952" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.117352 0.0487905 0.001" pos="-0.235654 -0.512042 0.74648" quat="-0.00615827 -0.152898 0.273636 -0.949583" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0905299 0.036946 0.001" pos="-0.185501 -0.671572 0.702872" quat="0.333412 -0.0624167 0.185406 -0.922261" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0991523 0.0370174 0.001" pos="-0.157246 -0.39097 0.587303" quat="0.567091 0.0144327 0.379784 0.730728" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0947154 0.0393783 0.001" pos="0.0500687 -0.442887 0.753998" quat="0.0572287 0.305696 0.153253 0.93797" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.110671 0.0404611 0.001" pos="0.0757406 -0.28736 0.556209" quat="0.914668 0.262186 0.271065 0.14548" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0796525 0.0346532 0.001" pos="0.187758 -0.587955 0.787518" quat="0.764806 -0.245282 -0.230486 -0.549349" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0822966 0.0275611 0.001" pos="-0.0690513 -0.891639 0.673559" quat="0.459686 0.213626 -0.22447 -0.832265" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0723642 0.0295925 0.001" pos="0.0655669 -0.278864 0.611731" quat="0.82371 -0.320613 0.189855 0.427393" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0457582 0.0200176 0.001" pos="0.0392788 -0.31371 0.61139" quat="0.838535 -0.254236 0.225235 0.426019" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0915172 0.033102 0.001" pos="-0.220396 -0.463073 0.680512" quat="0.105911 0.096962 -0.508421 0.849052" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0948181 0.0382712 0.001" pos="0.181727 -0.420419 0.721147" quat="0.683523 0.636177 0.112376 0.339774" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.069469 0.0301927 0.001" pos="0.0347675 -0.422306 0.686641" quat="0.375312 -0.0873357 0.139212 0.912213" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0807519 0.0253134 0.001" pos="-0.0592679 -0.844084 0.808877" quat="0.326051 0.50473 -0.315363 0.734497" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.042144 0.015 0.001" pos="-0.0623196 -0.554365 0.638709" quat="0.762773 0.0530836 -0.166035 0.622729" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0726726 0.0291193 0.001" pos="0.135348 -0.428536 0.748252" quat="0.545622 0.141337 0.198959 0.801708" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.100558 0.0407724 0.001" pos="-0.0186069 -0.362668 0.752555" quat="-0.117685 -0.632619 0.146191 -0.75138" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0865526 0.0327012 0.001" pos="-0.296359 -0.488995 0.633154" quat="0.381824 -0.0150082 -0.115054 0.916923" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0662307 0.0265608 0.001" pos="-0.194658 -0.419683 0.670095" quat="0.202155 -0.0482479 -0.122219 0.970499" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0487085 0.0201891 0.001" pos="-0.172366 -0.508797 0.673533" quat="-0.0102993 0.142103 0.11089 0.983567" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0409986 0.015 0.001" pos="0.0685327 -0.499064 0.773544" quat="0.133985 0.0110829 -0.128232 0.982589" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0720215 0.0220874 0.001" pos="-0.114618 -0.916579 0.714772" quat="0.215571 -0.0912487 0.165923 -0.957952" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.106309 0.0336711 0.001" pos="0.0400169 -0.859719 0.707501" quat="0.931538 -0.215054 0.113981 -0.270181" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0947537 0.0373127 0.001" pos="0.117805 -0.306128 0.64366" quat="0.982784 -0.053846 0.121892 0.127981" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.112721 0.0415465 0.001" pos="-0.166112 -0.49148 0.772877" quat="0.445039 -0.448736 -0.368684 -0.681651" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0669073 0.0201418 0.001" pos="-0.200097 -0.504226 0.642304" quat="0.302652 0.0855052 -0.144892 -0.938135" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0784704 0.0320958 0.001" pos="-0.211669 -0.408737 0.711472" quat="0.30641 0.183687 0.098651 0.928784" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0777952 0.0331973 0.001" pos="-0.0984332 -0.692165 0.722043" quat="0.682753 0.195855 -0.409952 -0.572213" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.053564 0.0229528 0.001" pos="0.059341 -0.293668 0.636581" quat="0.892737 -0.167666 0.215335 0.358523" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.118866 0.0441275 0.001" pos="-0.0496693 -0.834783 0.78813" quat="0.84975 -0.134065 -0.406734 -0.307439" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.104867 0.0374095 0.001" pos="-0.102428 -0.899884 0.810157" quat="-0.0686662 -0.470091 0.241946 -0.846027" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0900401 0.0296856 0.001" pos="0.0511475 -0.403443 0.65454" quat="0.461648 -0.209354 -0.0875148 0.857551" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0619419 0.0254585 0.001" pos="0.149398 -0.457633 0.685404" quat="0.70849 0.0147226 0.13568 0.692399" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.12034 0.0492326 0.001" pos="0.32678 -0.389566 0.645871" quat="0.9656 -0.189941 0.0304418 0.174966" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.119839 0.0384279 0.001" pos="-0.145012 -0.534268 0.736807" quat="0.80324 0.405635 -0.324684 0.291285" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0827588 0.0287964 0.001" pos="0.253566 -0.499255 0.716666" quat="0.870165 -0.0835462 -0.235719 -0.424581" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.101461 0.0345325 0.001" pos="0.0106562 -0.478234 0.728314" quat="0.484462 0.322146 -0.161498 0.797143" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.047122 0.0150176 0.001" pos="0.167905 -0.512227 0.710619" quat="0.885488 -0.107084 -0.348292 -0.288334" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.115389 0.0382677 0.001" pos="-0.0725372 -0.290636 0.735782" quat="0.243627 0.49174 -0.179354 0.816499" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.103048 0.0455195 0.001" pos="0.182278 -0.548145 0.73488" quat="0.821073 -0.339723 -0.313716 -0.334679" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0830643 0.0300424 0.001" pos="0.185469 -0.446934 0.681439" quat="0.706975 -0.612365 -0.324664 0.140673" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.113596 0.0387089 0.001" pos="-0.117482 -0.951849 0.685733" quat="0.354383 0.208908 -0.15293 -0.898544" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0476232 0.0151984 0.001" pos="-0.0730696 -0.929102 0.682804" quat="0.29762 0.347548 -0.245962 -0.85448" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0735855 0.0295909 0.001" pos="0.11751 -0.61694 0.671441" quat="0.936135 -0.149308 0.0149404 -0.318018" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.112579 0.0452522 0.001" pos="0.11916 -0.357063 0.724052" quat="0.957913 -0.178191 -0.189286 -0.121742" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.11184 0.0341828 0.001" pos="-0.344912 -0.490515 0.474937" quat="0.0444664 -0.452831 -0.0425069 0.889472" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0642611 0.0214101 0.001" pos="0.0312037 -0.759363 0.704578" quat="0.903074 0.284576 -0.199035 0.252704" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.054089 0.0228985 0.001" pos="0.193626 -0.479477 0.665808" quat="0.611343 -0.376808 -0.362345 -0.594122" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0550733 0.0171631 0.001" pos="0.183345 -0.405574 0.677153" quat="0.890579 -0.0148137 0.218272 0.398757" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.122269 0.0402282 0.001" pos="-0.109221 -0.279643 0.718268" quat="0.257706 0.15829 -0.134531 0.943628" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0559216 0.0182664 0.001" pos="-0.0223295 -0.564053 0.686278" quat="0.00328717 0.120607 0.073124 0.989998" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0884226 0.034816 0.001" pos="-0.314766 -0.505129 0.629455" quat="0.279827 -0.0639684 -0.132755 0.948673" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0937418 0.0362092 0.001" pos="-0.258512 -0.425622 0.622854" quat="0.0720457 0.0637156 0.194687 -0.976139" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0618138 0.0187998 0.001" pos="-0.0948899 -0.750316 0.768092" quat="0.148327 0.507555 0.214678 0.821158" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0457907 0.0165184 0.001" pos="-0.0258703 -0.862915 0.662989" quat="0.659929 0.178812 0.11257 -0.721005" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0740241 0.0297851 0.001" pos="-0.156163 -0.310601 0.637836" quat="0.739986 -0.108274 0.0732857 0.659793" material="leaf"/>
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
    <body name="avocado" pos="-0.0109473 -0.379111 0.556306" quat="0.986203 -0.0637284 -0.152781 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0187681 0.0187681 0.027717" pos="0 0 -0.00241914" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0168332 0.0168332 0.0269548" pos="0 0 0.00318133" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0281361 -0.0014295 0.00212432 0.0551807" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.0014295 0.00212432 0.0551807 -0.00571799 0.00849727 0.0822252" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00571799 0.00849727 0.0822252 -0.0128655 0.0191189 0.10927" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0134862 -0.00742669 0.597881" xyaxes="-0.999692 0.0248084 0 -0.00241421 -0.0972841 0.995254" fovy="69.4"/>
  </worldbody>
</mujoco>
