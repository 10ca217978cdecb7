<mujoco model="hard-v2-266">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.252155" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.252155 0.0247906 -0.430006 0.464862" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0247906 -0.430006 0.464862 -0.0256481 -0.339594 0.562716" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.0256481 -0.339594 0.562716 -0.0906087 -0.298428 0.611761" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.0256481 -0.339594 0.562716 -0.0221952 -0.29682 0.652137" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.0247906 -0.430006 0.464862 0.0429094 -0.285898 0.544572" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.0429094 -0.285898 0.544572 0.0485077 -0.272011 0.546156" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.0429094 -0.285898 0.544572 0.0444949 -0.271881 0.546078" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.0429094 -0.285898 0.544572 0.0351872 -0.272469 0.556204" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.252155 -0.141394 -0.555729 0.492447" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.141394 -0.555729 0.492447 -0.196979 -0.58145 0.707329" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.196979 -0.58145 0.707329 -0.182677 -0.596814 0.857596" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.196979 -0.58145 0.707329 -0.27851 -0.581211 0.820811" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.141394 -0.555729 0.492447 -0.28858 -0.478847 0.645577" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.28858 -0.478847 0.645577 -0.352803 -0.38236 0.71885" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.28858 -0.478847 0.645577 -0.321476 -0.40656 0.779263" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="-0.141394 -0.555729 0.492447 -0.274059 -0.641276 0.588298" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.274059 -0.641276 0.588298 -0.364166 -0.63378 0.660665" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.274059 -0.641276 0.588298 -0.368165 -0.652019 0.683369" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.274059 -0.641276 0.588298 -0.345729 -0.72203 0.621335" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.252155 0.0495392 -0.588188 0.44635" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="0.0495392 -0.588188 0.44635 0.15202 -0.616499 0.533113" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.15202 -0.616499 0.533113 0.199275 -0.637023 0.618415" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.15202 -0.616499 0.533113 0.201932 -0.62036 0.615658" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.15202 -0.616499 0.533113 0.24924 -0.637494 0.565563" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="0.0495392 -0.588188 0.44635 0.0660199 -0.556795 0.580725" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.0660199 -0.556795 0.580725 0.0291945 -0.526329 0.67717" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.0660199 -0.556795 0.580725 0.057809 -0.51727 0.673803" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.0660199 -0.556795 0.580725 0.112822 -0.551654 0.667341" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.003" fromto="0.057809 -0.51727 0.673803 0.00903748 -0.326713 0.655348" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0807872 0.0322261 0.001" pos="-0.331686 -0.7966 0.567235" quat="0.740106 -0.0212921 0.381854 -0.553152" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.113139 0.0376759 0.001" pos="0.177554 -0.500563 0.623227" quat="0.658319 0.269442 -0.011221 0.702774" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.116971 0.0360985 0.001" pos="0.11439 -0.424201 0.688475" quat="0.725583 -0.000547871 -0.163224 0.668496" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0853369 0.0276586 0.001" pos="0.140741 -0.668849 0.672077" quat="0.306862 -0.373958 -0.0621677 -0.872998" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0843148 0.0331512 0.001" pos="-0.365229 -0.762848 0.53824" quat="0.530912 0.252873 0.406193 -0.699425" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0539898 0.021185 0.001" pos="0.248159 -0.698059 0.580423" quat="0.780132 0.051122 -0.227035 -0.58072" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0462367 0.015 0.001" pos="0.0589174 -0.479221 0.644538" quat="0.76038 -0.21548 -0.218504 0.572404" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.105841 0.0319063 0.001" pos="-0.337896 -0.761045 0.724966" quat="0.666382 -0.200912 -0.530895 -0.483445" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.102201 0.0445454 0.001" pos="-0.388013 -0.522448 0.677118" quat="0.543316 0.286084 0.236004 0.753171" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0609777 0.0254566 0.001" pos="-0.423105 -0.401733 0.739684" quat="0.0721102 -0.176354 0.337008 -0.922022" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0857209 0.0257777 0.001" pos="0.180142 -0.477656 0.655635" quat="0.912921 -0.0276937 0.0514052 0.403939" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.122138 0.05 0.001" pos="0.0192013 -0.582662 0.757449" quat="0.142179 -0.399564 -0.0447422 -0.904506" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.10147 0.0334793 0.001" pos="-0.113178 -0.194151 0.565046" quat="0.580057 -0.258154 0.00189502 0.772584" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.122857 0.0451152 0.001" pos="-0.150891 -0.371219 0.712121" quat="0.439509 -0.296967 -0.289946 -0.796601" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0981749 0.0320302 0.001" pos="-0.327046 -0.482095 0.863358" quat="0.557507 -0.405683 -0.150925 -0.708399" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.100822 0.0380292 0.001" pos="-0.251992 -0.339832 0.705843" quat="0.850332 -0.0790055 -0.013249 0.520114" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0676946 0.0254862 0.001" pos="0.109901 -0.577426 0.660258" quat="0.899553 0.0745845 -0.403147 -0.150712" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0937011 0.0383296 0.001" pos="0.0619232 -0.455649 0.64439" quat="0.648079 0.0417556 -0.235634 0.722998" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0747917 0.0335347 0.001" pos="-0.357928 -0.553637 0.790278" quat="0.00797758 -0.230496 -0.640869 0.732185" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.101212 0.0410493 0.001" pos="0.105544 -0.686723 0.648275" quat="0.39148 -0.195827 -0.351768 -0.827439" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.115099 0.0395959 0.001" pos="0.0104538 -0.609943 0.751873" quat="0.44717 -0.343573 -0.037106 -0.824997" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0517593 0.019937 0.001" pos="0.151497 -0.590402 0.639155" quat="0.455221 0.175286 -0.544016 0.682712" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.103929 0.0409762 0.001" pos="-0.05905 -0.508944 0.694266" quat="0.0509404 0.0781504 -0.189264 0.977485" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0558371 0.0237378 0.001" pos="-0.376804 -0.693456 0.696678" quat="0.635058 -0.0866171 -0.304145 -0.704766" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0925197 0.0339909 0.001" pos="0.295945 -0.621588 0.581494" quat="0.968295 -0.21772 0.0934083 0.079233" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0793069 0.0251376 0.001" pos="0.0521865 -0.599994 0.708161" quat="0.533043 -0.416562 -0.0333314 -0.735684" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0821184 0.0270101 0.001" pos="0.0985087 -0.472251 0.718437" quat="0.916344 0.131026 -0.184635 0.330235" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.123391 0.05 0.001" pos="-0.153235 -0.268074 0.676002" quat="0.0860226 0.142303 0.247909 0.954406" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0540942 0.0213596 0.001" pos="0.175094 -0.669892 0.655572" quat="0.524241 -0.177637 -0.288065 -0.781431" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0524779 0.0228671 0.001" pos="-0.396232 -0.713156 0.67809" quat="0.41315 0.348334 -0.485014 -0.687554" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.065375 0.0293316 0.001" pos="-0.416672 -0.414566 0.743847" quat="0.0691937 -0.243746 0.326254 -0.910691" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0839268 0.0326646 0.001" pos="-0.115944 -0.299869 0.670885" quat="0.0249635 0.168295 -0.0335129 0.98485" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0920001 0.0357273 0.001" pos="-0.323548 -0.487994 0.809865" quat="0.488904 0.125267 0.219417 0.834947" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0577992 0.018702 0.001" pos="-0.320051 -0.785226 0.646765" quat="0.766123 -0.299035 -0.00593132 -0.568857" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.098688 0.0424919 0.001" pos="0.194117 -0.749548 0.628886" quat="0.478074 -0.50306 0.465434 -0.549315" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.107007 0.0364815 0.001" pos="-0.471301 -0.406444 0.735089" quat="0.0827439 -0.0867782 0.212735 -0.969725" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0638778 0.0227823 0.001" pos="0.233769 -0.642841 0.483687" quat="0.86454 -0.20862 0.456466 -0.0262269" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0496217 0.0151417 0.001" pos="-0.370146 -0.683594 0.61293" quat="0.173468 0.32685 -0.432564 -0.822171" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0581723 0.0182253 0.001" pos="-0.0743442 -0.280449 0.531586" quat="0.31181 -0.421379 -0.181738 0.831977" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0950257 0.0424772 0.001" pos="0.305481 -0.672033 0.479862" quat="0.843507 0.261128 0.358319 -0.303176" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0651866 0.0233682 0.001" pos="-0.236333 -0.45975 0.73964" quat="0.884151 -0.336841 -0.288157 -0.147587" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.102432 0.0352093 0.001" pos="-0.368712 -0.396619 0.834323" quat="0.366249 -0.546007 -0.339887 -0.67247" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.120635 0.05 0.001" pos="-0.470563 -0.648559 0.58094" quat="0.105953 0.276212 0.169463 -0.940087" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0694002 0.0267015 0.001" pos="-0.0692886 -0.221994 0.640513" quat="0.727014 0.312658 0.028333 0.61065" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0682477 0.0231226 0.001" pos="0.234394 -0.566352 0.600814" quat="0.902927 -0.00604779 -0.0944058 0.419255" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0578763 0.0242343 0.001" pos="-0.268955 -0.391946 0.701769" quat="0.836884 0.315143 -0.0691587 0.442183" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0783372 0.0286688 0.001" pos="-0.328437 -0.782695 0.690129" quat="0.641443 -0.425658 -0.165461 -0.616432" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0594804 0.0264828 0.001" pos="-0.154851 -0.527432 0.810609" quat="0.836193 0.177735 -0.0663373 0.514578" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0976709 0.0391144 0.001" pos="-0.112718 -0.198417 0.565398" quat="0.625802 -0.0888817 0.220422 0.74289" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.103269 0.0398232 0.001" pos="0.254731 -0.726188 0.616234" quat="0.850222 0.0183747 -0.0142267 -0.525911" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0451004 0.0152744 0.001" pos="-0.327673 -0.769294 0.653773" quat="0.806345 0.00455083 -0.337411 -0.485737" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.122355 0.040863 0.001" pos="-0.322046 -0.782987 0.730428" quat="0.630765 -0.3795 -0.295658 -0.608852" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.118051 0.05 0.001" pos="-0.133867 -0.330196 0.716309" quat="0.182969 -0.216485 -0.21124 -0.935433" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0423145 0.0160934 0.001" pos="0.123726 -0.503169 0.635966" quat="0.852606 0.112261 0.0740506 0.504952" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0437435 0.0183712 0.001" pos="-0.329021 -0.695226 0.686937" quat="0.747709 -0.112199 -0.307249 -0.577875" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0732795 0.0226105 0.001" pos="0.175616 -0.716668 0.597555" quat="0.679487 0.0704791 -0.167304 -0.710872" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.118137 0.046606 0.001" pos="-0.184041 -0.425163 0.747794" quat="0.924086 -0.279304 -0.256596 0.0470505" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0699878 0.0223846 0.001" pos="-0.0502785 -0.344056 0.659322" quat="0.387868 -0.555692 -0.301995 -0.670495" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0830276 0.0256394 0.001" pos="0.105639 -0.639583 0.710076" quat="0.654248 -0.187946 -0.125856 -0.721662" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0854653 0.0308079 0.001" pos="-0.378626 -0.726325 0.658124" quat="0.368502 -0.406724 0.498534 -0.671004" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.12101 0.0431276 0.001" pos="0.303263 -0.542186 0.580214" quat="0.950219 0.00493982 0.0857261 0.299518" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0506958 0.0224922 0.001" pos="0.0231723 -0.265666 0.615448" quat="0.898944 -0.215178 -0.0427983 0.379165" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.052062 0.0169895 0.001" pos="-0.378285 -0.648998 0.601867" quat="-0.0306856 0.249537 -0.191689 -0.948707" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0469327 0.0181754 0.001" pos="0.0516208 -0.223202 0.526761" quat="0.775147 -0.0430947 0.215501 0.592325" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.118146 0.0425088 0.001" pos="-0.372849 -0.543198 0.757974" quat="0.660799 0.194282 -0.234531 0.685999" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.1186 0.05 0.001" pos="0.158511 -0.437834 0.626658" quat="0.853301 -0.138861 -0.068319 0.497924" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.123343 0.0483195 0.001" pos="-0.353008 -0.767091 0.758652" quat="0.553424 -0.498503 0.102284 -0.659359" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0473183 0.015 0.001" pos="0.160508 -0.512897 0.656974" quat="0.905764 0.249381 0.173228 0.295622" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0978484 0.0369624 0.001" pos="-0.464899 -0.39287 0.711182" quat="0.0472251 0.0332246 0.0172173 -0.998183" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0951314 0.0337802 0.001" pos="0.31428 -0.553907 0.59576" quat="0.842822 -0.291435 -0.284353 0.351937" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0832895 0.0309765 0.001" pos="-0.103914 -0.649228 0.844339" quat="0.932717 -0.204897 0.0104374 -0.296557" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0586123 0.0229205 0.001" pos="-0.332426 -0.571884 0.66598" quat="0.666655 0.158069 -0.183593 0.704897" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.111949 0.0477166 0.001" pos="-0.273331 -0.520264 0.895095" quat="0.248089 0.292897 0.263726 0.884936" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.123977 0.05 0.001" pos="0.340669 -0.534087 0.54937" quat="0.729634 -0.544583 -0.193133 0.365738" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0975058 0.0371658 0.001" pos="0.162699 -0.539908 0.645336" quat="0.622467 0.240981 -0.23171 0.707654" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.121525 0.0498906 0.001" pos="-0.42215 -0.475237 0.840804" quat="0.330204 -0.149211 -0.280984 -0.888679" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0910663 0.0334327 0.001" pos="-0.342797 -0.773773 0.713878" quat="0.640704 -0.321435 -0.391383 -0.577058" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0647086 0.0268607 0.001" pos="-0.340876 -0.353405 0.723203" quat="0.527399 -0.220028 -0.0729369 0.817385" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0701919 0.0301227 0.001" pos="-0.326872 -0.727339 0.633782" quat="0.62238 0.0175344 -0.129873 -0.771666" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.10357 0.03223 0.001" pos="0.309723 -0.60859 0.573217" quat="0.945086 0.289718 0.151188 0.00432193" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.085113 0.0268779 0.001" pos="-0.405406 -0.561531 0.704527" quat="0.555816 0.0712289 -0.0845253 0.823924" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0826881 0.0362202 0.001" pos="-0.328266 -0.646163 0.773276" quat="0.332429 0.16694 -0.173831 -0.911814" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0955181 0.0289879 0.001" pos="0.304893 -0.645314 0.584187" quat="0.924357 -0.333732 0.175282 -0.058851" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0843855 0.0283979 0.001" pos="-0.357379 -0.546986 0.696034" quat="0.682604 0.0434018 -0.296314 0.666608" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0798724 0.0293746 0.001" pos="0.295598 -0.561726 0.578325" quat="0.89653 0.0393234 -0.0786843 0.434161" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0889099 0.0338892 0.001" pos="-0.320789 -0.721169 0.67738" quat="0.66233 0.0332256 -0.476502 -0.5772" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.051291 0.0225584 0.001" pos="-0.250844 -0.616051 0.869956" quat="0.839427 -0.063506 -0.415521 -0.344489" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.115873 0.0397796 0.001" pos="-0.207841 -0.358958 0.724776" quat="0.903531 0.220432 0.00885555 0.367372" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0685517 0.0267484 0.001" pos="-0.181223 -0.678292 0.85663" quat="0.703997 0.14179 -0.228791 -0.657221" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.124853 0.05 0.001" pos="0.0863216 -0.425433 0.721423" quat="0.590717 0.237299 -0.0176008 0.770995" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.106849 0.0355231 0.001" pos="-0.390499 -0.739187 0.71583" quat="0.446388 -0.438956 0.226601 -0.746128" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0456612 0.0189544 0.001" pos="-0.304068 -0.612428 0.771436" quat="0.302796 0.00689774 0.416187 -0.857354" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0956242 0.0295527 0.001" pos="-0.373861 -0.626398 0.787583" quat="0.243655 0.0983123 0.239212 -0.934743" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.124607 0.05 0.001" pos="-0.073968 -0.516265 0.852246" quat="0.942898 -0.113555 -0.153093 0.273151" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0739693 0.0281283 0.001" pos="0.27523 -0.581998 0.588485" quat="0.831883 -0.497056 -0.0175159 0.24617" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0895255 0.0315787 0.001" pos="-0.40474 -0.713559 0.618414" quat="0.362439 0.222439 -0.252866 -0.869033" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0500137 0.0166397 0.001" pos="-0.315084 -0.356968 0.670306" quat="0.761537 -0.199347 0.0746931 0.612163" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.117162 0.0428495 0.001" pos="-0.178718 -0.652257 0.854992" quat="0.741518 -0.394932 -0.236838 -0.487942" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.118091 0.045079 0.001" pos="0.174497 -0.744022 0.624331" quat="0.457722 -0.518231 0.350728 -0.631598" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.122487 0.0396964 0.001" pos="-0.486022 -0.676021 0.616764" quat="0.151004 0.220422 0.242861 -0.93254" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0408013 0.015 0.001" pos="0.00766433 -0.539735 0.650959" quat="0.0351507 -0.140826 0.173842 -0.974018" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.120963 0.0395181 0.001" pos="-0.29543 -0.832162 0.578017" quat="0.714401 0.352162 -0.103334 -0.595764" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0559446 0.0184293 0.001" pos="-0.181599 -0.530393 0.882501" quat="0.643472 0.305853 0.0595542 0.699179" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0945047 0.0308199 0.001" pos="-0.327782 -0.610113 0.752941" quat="0.749787 0.185487 -0.564333 0.291449" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0804781 0.0337863 0.001" pos="-0.224736 -0.673788 0.761364" quat="0.560354 -0.149213 0.0561193 -0.812767" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0523663 0.017797 0.001" pos="0.0383821 -0.313445 0.671146" quat="0.968805 0.113679 -0.205549 -0.079017" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.111577 0.0437581 0.001" pos="-0.438631 -0.43856 0.774655" quat="0.0299349 -0.106379 0.418094 -0.901657" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0861512 0.0356261 0.001" pos="0.280677 -0.722251 0.525265" quat="0.774238 0.288479 0.0360624 -0.562171" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0524133 0.0228673 0.001" pos="-0.320155 -0.780861 0.639062" quat="0.818553 -0.105662 -0.0935267 -0.556829" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0462251 0.0157638 0.001" pos="-0.0459707 -0.241146 0.642992" quat="0.552975 0.00734009 0.145948 0.820283" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0537577 0.0208446 0.001" pos="-0.399685 -0.601227 0.656357" quat="0.362581 -0.16882 -0.184991 0.897671" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.110891 0.0413358 0.001" pos="0.0354018 -0.203106 0.442347" quat="0.512819 -0.432762 0.200267 0.713881" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.124163 0.0499654 0.001" pos="0.167657 -0.499718 0.65966" quat="0.528728 0.388406 0.0843972 0.749976" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0434058 0.016516 0.001" pos="-0.341814 -0.595071 0.665214" quat="0.575374 0.232666 -0.0105187 0.784028" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.116998 0.0422233 0.001" pos="-0.35767 -0.707323 0.770084" quat="0.641002 -0.337232 -0.327356 -0.606818" material="leaf"/>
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
    <geom name="spare_170" type="sphere" size="0.001" pos="220 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_171" type="sphere" size="0.001" pos="221 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_172" type="sphere" size="0.001" pos="222 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_173" type="sphere" size="0.001" pos="223 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_174" type="sphere" size="0.001" pos="224 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_175" type="sphere" size="0.001" pos="225 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_176" type="sphere" size="0.001" pos="226 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="0.0218262 -0.344841 0.553163" quat="0.99842 -0.0283805 -0.0485052 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0218468 0.0218468 0.0197327" pos="0 0 -0.00729025" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0142777 0.0142777 0.0174358" pos="0 0 0.00958717" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0250229 -0.000309024 0.00136358 0.051284" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000309024 0.00136358 0.051284 -0.00123609 0.00545431 0.077545" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00123609 0.00545431 0.077545 -0.00278121 0.0122722 0.103806" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0463843 -0.0251825 0.559831" xyaxes="-0.999437 0.0335383 0 -0.00287832 -0.0857736 0.99631" fovy="69.4"/>
  </worldbody>
</mujoco>
