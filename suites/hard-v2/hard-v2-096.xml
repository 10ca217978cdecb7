<mujoco model="hard-v2-096">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.285239" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.285239 0.14766 -0.534967 0.50627" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.14766 -0.534967 0.50627 0.259836 -0.435716 0.64253" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.259836 -0.435716 0.64253 0.36341 -0.433751 0.753494" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.259836 -0.435716 0.64253 0.280513 -0.367672 0.758274" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.14766 -0.534967 0.50627 0.222275 -0.463424 0.652977" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="0.222275 -0.463424 0.652977 0.274498 -0.454107 0.753186" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.222275 -0.463424 0.652977 0.235192 -0.375112 0.751804" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.285239 0.0493271 -0.44352 0.431208" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0493271 -0.44352 0.431208 0.0725047 -0.334973 0.489567" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.0725047 -0.334973 0.489567 0.0681031 -0.253138 0.500579" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.0725047 -0.334973 0.489567 0.0665801 -0.277948 0.561323" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.0069282" fromto="0.0493271 -0.44352 0.431208 0.123525 -0.443003 0.53147" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.123525 -0.443003 0.53147 0.178053 -0.386524 0.575616" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.123525 -0.443003 0.53147 0.190319 -0.444508 0.572424" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="0.0493271 -0.44352 0.431208 0.0976666 -0.445735 0.543675" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.0976666 -0.445735 0.543675 0.133046 -0.458181 0.610295" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.0976666 -0.445735 0.543675 0.0930379 -0.408134 0.630748" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.0976666 -0.445735 0.543675 0.167895 -0.426978 0.592224" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.012" fromto="0.01 -0.5 0.285239 -0.0936571 -0.496209 0.43748" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00848528" fromto="-0.0936571 -0.496209 0.43748 -0.221439 -0.495944 0.492866" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.006" fromto="-0.221439 -0.495944 0.492866 -0.324422 -0.480947 0.495654" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.006" fromto="-0.221439 -0.495944 0.492866 -0.294536 -0.441964 0.525655" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="-0.0936571 -0.496209 0.43748 -0.207471 -0.496883 0.470467" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.207471 -0.496883 0.470467 -0.2814 -0.516538 0.48455" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.207471 -0.496883 0.470467 -0.267377 -0.512809 0.513465" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.207471 -0.496883 0.470467 -0.298832 -0.504658 0.46909" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.012" fromto="0.01 -0.5 0.285239 -0.10168 -0.631722 0.52673" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00848528" fromto="-0.10168 -0.631722 0.52673 -0.287729 -0.661202 0.660487" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.006" fromto="-0.287729 -0.661202 0.660487 -0.370083 -0.738156 0.751238" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.006" fromto="-0.287729 -0.661202 0.660487 -0.35701 -0.702033 0.820962" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00848528" fromto="-0.10168 -0.631722 0.52673 -0.200236 -0.779373 0.628984" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.200236 -0.779373 0.628984 -0.308235 -0.818441 0.691961" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.200236 -0.779373 0.628984 -0.239406 -0.830317 0.740569" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.200236 -0.779373 0.628984 -0.291541 -0.80829 0.737042" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.012" fromto="0.01 -0.5 0.285239 0.0593467 -0.592695 0.451246" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00848528" fromto="0.0593467 -0.592695 0.451246 0.0843418 -0.693642 0.511348" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.006" fromto="0.0843418 -0.693642 0.511348 0.131185 -0.74235 0.539254" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.006" fromto="0.0843418 -0.693642 0.511348 0.129281 -0.736777 0.55982" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00848528" fromto="0.0593467 -0.592695 0.451246 0.0483099 -0.678257 0.579932" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.0483099 -0.678257 0.579932 0.0645373 -0.693056 0.695015" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="0.0483099 -0.678257 0.579932 0.00277241 -0.704056 0.687174" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="0.0483099 -0.678257 0.579932 0.071457 -0.698702 0.677442" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.003" fromto="0.229188 -0.416164 0.705865 -0.010809 -0.350919 0.678931" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0406728 0.015 0.001" pos="0.207165 -0.329722 0.735878" quat="0.394949 -0.303812 -0.271305 0.823472" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0483445 0.0162793 0.001" pos="0.231557 -0.412612 0.569017" quat="0.988255 -0.0233228 0.011314 -0.150599" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.106879 0.0435446 0.001" pos="0.152378 -0.288954 0.730808" quat="0.369205 -0.157203 -0.16607 0.900775" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0727754 0.0270513 0.001" pos="-0.361077 -0.543632 0.457432" quat="0.452608 0.067929 0.35373 -0.815725" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0709162 0.0223881 0.001" pos="0.111213 -0.337824 0.587891" quat="0.719061 -0.281756 -0.140229 0.619597" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0921767 0.0410897 0.001" pos="-0.325477 -0.860055 0.690508" quat="0.148134 0.175472 -0.369401 -0.900449" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.109427 0.0412195 0.001" pos="0.184312 -0.653749 0.675894" quat="0.813108 -0.55378 -0.141567 0.110192" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.110807 0.0454619 0.001" pos="-0.389419 -0.818119 0.601416" quat="-0.00530909 0.351266 -0.0660074 -0.933931" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.106912 0.0400508 0.001" pos="0.136798 -0.316237 0.729054" quat="0.319724 0.0621775 0.239197 0.914711" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0651289 0.0271575 0.001" pos="0.238968 -0.339929 0.675718" quat="0.743355 0.0608808 0.348412 0.567738" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0533511 0.0239387 0.001" pos="0.0615538 -0.711632 0.713888" quat="0.871146 -0.34708 -0.278523 -0.207519" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0436968 0.0154126 0.001" pos="0.190527 -0.476465 0.603595" quat="0.86924 0.0484906 -0.188589 -0.454428" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.078352 0.0263762 0.001" pos="-0.264019 -0.893969 0.677088" quat="0.534631 -0.0924758 0.372985 -0.752662" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.105505 0.0396654 0.001" pos="0.255277 -0.340161 0.74466" quat="0.693864 -0.129963 -0.28631 0.647834" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0974241 0.0369643 0.001" pos="0.304066 -0.31034 0.698474" quat="0.88824 -0.162331 0.1137 0.414427" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0529885 0.0235905 0.001" pos="-0.34623 -0.801537 0.757269" quat="0.821507 0.023307 -0.0700298 -0.565401" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0533657 0.0218638 0.001" pos="0.254814 -0.391615 0.754428" quat="0.654943 -0.0542563 -0.293627 0.694182" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0604587 0.0228499 0.001" pos="-0.299963 -0.556507 0.427859" quat="0.446026 0.32437 0.227412 -0.802576" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.045655 0.0167457 0.001" pos="0.0655247 -0.461314 0.634793" quat="0.449544 -0.239448 -0.205433 -0.835686" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0639502 0.0205869 0.001" pos="0.206215 -0.479417 0.589597" quat="0.933777 0.302406 0.0848391 -0.171501" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.100441 0.0380021 0.001" pos="-0.379253 -0.763674 0.689815" quat="0.400252 0.195609 -0.195334 -0.873717" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0927621 0.0372012 0.001" pos="0.136861 -0.6176 0.665467" quat="0.917039 0.0725997 -0.10597 0.377545" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.108135 0.0342983 0.001" pos="-0.45954 -0.733827 0.768485" quat="0.160505 0.105377 0.00785679 -0.981362" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0801467 0.034983 0.001" pos="0.430568 -0.406759 0.697117" quat="0.959172 -0.0851892 0.210907 0.16808" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0512728 0.0193506 0.001" pos="0.172453 -0.378029 0.751957" quat="0.203736 0.0863975 -0.484675 0.846237" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0666235 0.0230896 0.001" pos="-0.399828 -0.747831 0.768669" quat="0.312752 0.215429 -0.276293 -0.882858" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0948657 0.0334001 0.001" pos="-0.367199 -0.448007 0.399969" quat="0.00449538 -0.552541 -0.264878 0.790265" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.111435 0.039087 0.001" pos="-0.3713 -0.365524 0.48306" quat="0.536251 -0.132824 -0.112179 0.825959" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0530414 0.0215592 0.001" pos="-0.296353 -0.573673 0.455276" quat="0.559741 0.196664 0.0902874 -0.799914" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0790441 0.026922 0.001" pos="0.00782846 -0.375833 0.622981" quat="0.206458 0.025862 -0.0124833 0.978034" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0723691 0.0298312 0.001" pos="0.10656 -0.769435 0.645003" quat="0.855895 0.0803051 -0.0186198 -0.510537" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0853282 0.0302129 0.001" pos="-0.426235 -0.683018 0.813467" quat="0.27629 0.379235 0.0841471 0.87907" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0584152 0.0180031 0.001" pos="0.163766 -0.778964 0.484594" quat="0.848325 0.0473137 0.421119 -0.317434" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.109143 0.0369826 0.001" pos="0.359165 -0.547873 0.780547" quat="0.611856 -0.43036 0.143429 -0.647959" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0540312 0.0189243 0.001" pos="-0.217148 -0.529471 0.547614" quat="0.742681 -0.160014 -0.52841 -0.37895" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.108042 0.0386641 0.001" pos="-0.241642 -0.761281 0.777671" quat="0.858353 -0.256623 -0.11525 -0.429059" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.116601 0.0372628 0.001" pos="-0.226069 -0.950359 0.699717" quat="0.706037 -0.150595 0.239277 -0.649292" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.107882 0.0380848 0.001" pos="0.347886 -0.404815 0.722325" quat="0.95421 -0.275416 -0.109253 0.0411521" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0766219 0.0335477 0.001" pos="-0.424565 -0.709597 0.75631" quat="0.131974 0.0624071 0.29581 -0.944026" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0821241 0.0261376 0.001" pos="-0.0160936 -0.645238 0.703325" quat="0.246689 0.220888 -0.0405092 0.942715" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0817167 0.0292413 0.001" pos="-0.156032 -0.84071 0.779265" quat="0.643503 -0.698436 -0.130978 -0.284491" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0463971 0.0152776 0.001" pos="-0.215829 -0.79837 0.7874" quat="0.811879 0.181264 -0.379287 0.405138" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0858925 0.0343932 0.001" pos="0.148413 -0.336888 0.495504" quat="0.572097 -0.451188 -0.0927763 0.678622" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0516297 0.0218087 0.001" pos="0.0310081 -0.226369 0.54368" quat="0.335602 0.326186 -0.134219 0.873475" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0536905 0.0174165 0.001" pos="-0.313185 -0.788784 0.661409" quat="0.0277833 -0.20285 -0.0973426 0.973963" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.092022 0.0337389 0.001" pos="-0.294572 -0.657976 0.894687" quat="0.803704 0.375381 -0.266483 0.377009" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0884355 0.037308 0.001" pos="-0.38751 -0.816461 0.625549" quat="0.282437 -0.192404 0.760585 0.552014" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0616869 0.0238512 0.001" pos="0.198955 -0.311649 0.728563" quat="0.503537 -0.10092 0.130965 0.848006" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.101921 0.0401078 0.001" pos="-0.299105 -0.62413 0.461729" quat="0.536598 0.285371 -0.240172 -0.756931" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0458379 0.015 0.001" pos="-0.306361 -0.405838 0.48091" quat="0.576769 -0.158605 0.413886 0.686207" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0767629 0.0245657 0.001" pos="-0.44218 -0.675224 0.808548" quat="0.13048 0.0549776 0.575806 0.805233" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0527086 0.0179075 0.001" pos="0.182318 -0.719804 0.575665" quat="0.836278 -0.433665 -0.335267 0.0129965" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.123266 0.0418923 0.001" pos="-0.270253 -0.584529 0.816074" quat="0.764457 0.27904 -0.243179 0.527831" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.117147 0.04077 0.001" pos="-0.259975 -0.699567 0.910632" quat="0.931171 0.00845867 -0.364242 0.0133319" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0847633 0.0288976 0.001" pos="0.351004 -0.392573 0.735489" quat="0.82162 0.456483 0.241843 0.24099" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.108186 0.0413967 0.001" pos="0.180375 -0.668431 0.677892" quat="0.968806 -0.22444 -0.0812278 0.0666647" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0599078 0.0219016 0.001" pos="0.0808815 -0.209898 0.533469" quat="0.770256 -0.0465433 0.204996 0.602094" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0818144 0.0354706 0.001" pos="-0.23944 -0.556874 0.587134" quat="0.472517 -0.59477 -0.0980832 -0.642928" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0537808 0.0178594 0.001" pos="-0.273165 -0.381562 0.523421" quat="0.761821 -0.0465028 -0.0608303 0.643246" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0887369 0.039538 0.001" pos="0.0127909 -0.196151 0.52701" quat="0.489394 -0.0351572 0.27863 0.825605" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0797426 0.031654 0.001" pos="-0.316612 -0.519373 0.401721" quat="0.0963137 0.474139 0.100153 -0.869417" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0642614 0.0221982 0.001" pos="-0.355762 -0.461158 0.425593" quat="0.186385 -0.517261 0.0589041 0.833206" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0861794 0.0310179 0.001" pos="-0.3011 -0.57429 0.44753" quat="0.445652 0.143551 0.27703 -0.839072" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0670952 0.0214961 0.001" pos="0.269454 -0.322198 0.703985" quat="0.820704 0.215485 0.352894 0.394307" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0805631 0.0289839 0.001" pos="-0.350648 -0.530405 0.54811" quat="0.316146 -0.233596 -0.227722 -0.890858" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.119952 0.0405716 0.001" pos="-0.0131949 -0.798281 0.696832" quat="0.453748 -0.144986 0.0329263 -0.87864" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0913843 0.028352 0.001" pos="0.0134105 -0.620423 0.707478" quat="0.459396 0.220298 -0.203372 0.8361" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0993081 0.0312584 0.001" pos="-0.320387 -0.837146 0.764946" quat="0.800063 0.238333 -0.249358 -0.490834" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0530763 0.0190689 0.001" pos="-0.00859585 -0.684462 0.647007" quat="0.0239222 -0.199276 -0.0796256 -0.97641" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0975384 0.0326255 0.001" pos="-0.349399 -0.911118 0.643161" quat="0.53057 0.188698 0.117741 -0.81794" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0633818 0.0219231 0.001" pos="0.174528 -0.315355 0.542963" quat="0.672646 -0.158308 0.142902 0.708565" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0530991 0.0215094 0.001" pos="-0.300734 -0.577355 0.460778" quat="0.5574 0.217601 0.000335587 -0.801221" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0887759 0.0319938 0.001" pos="-0.379894 -0.843526 0.621213" quat="0.298772 0.255888 0.458269 -0.797024" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0808946 0.0244636 0.001" pos="-0.323521 -0.81373 0.786299" quat="0.853813 -0.101075 -0.16135 -0.484513" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0853718 0.0287522 0.001" pos="-0.433273 -0.781141 0.689524" quat="0.26654 0.299236 0.0233164 -0.915899" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0435613 0.0171163 0.001" pos="0.0690438 -0.634646 0.680542" quat="0.752441 0.122282 -0.134827 0.63301" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.118431 0.0418437 0.001" pos="0.183279 -0.412843 0.827454" quat="0.181973 -0.340101 -0.119023 -0.914905" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0523334 0.0162374 0.001" pos="0.0744577 -0.763344 0.572223" quat="0.325477 -0.375772 0.184681 -0.847793" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0426711 0.016796 0.001" pos="-0.345496 -0.654838 0.847785" quat="0.625007 0.42239 -0.0434741 0.655029" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0639667 0.0263269 0.001" pos="-0.289649 -0.395428 0.589265" quat="0.646783 0.335587 -0.3044 0.613509" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.122169 0.0442672 0.001" pos="0.161349 -0.793949 0.649352" quat="0.82854 0.396612 -0.135992 -0.371114" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.109941 0.0431432 0.001" pos="0.27524 -0.419675 0.488274" quat="0.933853 0.0612633 0.342436 0.0830862" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0883714 0.0374391 0.001" pos="-0.292542 -0.89741 0.691663" quat="0.549106 0.23107 -0.226778 -0.770494" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0401037 0.0165057 0.001" pos="-0.220777 -0.882176 0.740374" quat="0.763138 -0.294373 0.209068 -0.535962" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0724995 0.0291386 0.001" pos="0.242409 -0.476268 0.514103" quat="0.914623 0.1523 0.281658 -0.246855" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0640392 0.027567 0.001" pos="-0.311781 -0.762983 0.820853" quat="0.843257 -0.106833 -0.108643 -0.515463" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.10739 0.0467329 0.001" pos="-0.240234 -0.646714 0.821472" quat="0.782468 0.460933 -0.260665 0.327625" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0595078 0.0238539 0.001" pos="-0.290883 -0.5821 0.499406" quat="0.566487 0.14612 -0.0423514 -0.809906" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.07457 0.0272547 0.001" pos="-0.00857048 -0.24533 0.535093" quat="0.244183 -0.115692 -0.216035 0.938253" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0859529 0.0325878 0.001" pos="-0.264332 -0.743837 0.772931" quat="0.574394 -0.0038318 -0.514423 0.636731" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0591457 0.0265436 0.001" pos="0.072664 -0.439571 0.640439" quat="0.0528903 0.426997 0.10682 0.896362" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0719717 0.0243208 0.001" pos="0.14663 -0.374683 0.587351" quat="0.74731 0.398562 0.10379 0.521444" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.103795 0.0424061 0.001" pos="-0.438532 -0.756161 0.758869" quat="0.282993 0.106037 0.0299295 -0.952773" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.103658 0.0463727 0.001" pos="-0.184849 -0.929702 0.724021" quat="0.807683 0.21748 -0.161359 -0.52375" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0946268 0.0340403 0.001" pos="0.291338 -0.414542 0.837308" quat="0.866572 0.0716391 -0.464009 -0.169167" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.106923 0.0421038 0.001" pos="0.421022 -0.397166 0.65198" quat="0.890114 0.364065 0.266689 0.0634953" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.117841 0.0405902 0.001" pos="-0.480638 -0.702257 0.701137" quat="0.0506865 -0.132408 -0.199187 0.969651" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0762437 0.0276511 0.001" pos="-0.301684 -0.611137 0.791311" quat="0.730871 0.25188 -0.224726 0.593197" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0771435 0.0345655 0.001" pos="-0.440632 -0.770977 0.701881" quat="0.267186 0.21399 0.285446 -0.895176" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.111822 0.0479636 0.001" pos="0.167173 -0.274625 0.716611" quat="0.474157 -0.0876045 0.121595 0.867592" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0856531 0.0333833 0.001" pos="0.239586 -0.285254 0.725912" quat="0.402013 -0.386035 -0.458784 0.692012" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0903145 0.0297338 0.001" pos="-0.344506 -0.392503 0.458963" quat="0.511643 -0.235926 -0.0445551 0.82497" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0510933 0.0198201 0.001" pos="-0.301138 -0.744517 0.753527" quat="0.865919 -0.073183 -0.327684 -0.370745" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0763249 0.0324193 0.001" pos="-0.270454 -0.888949 0.772509" quat="0.634777 -0.452785 0.118653 -0.614789" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.107863 0.0392136 0.001" pos="-0.273296 -0.922844 0.725277" quat="0.601599 0.34508 -0.433779 -0.575182" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.104438 0.0336709 0.001" pos="0.209879 -0.546939 0.533045" quat="0.780626 -0.364219 0.282367 -0.422181" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0465536 0.015 0.001" pos="-0.309951 -0.764449 0.689025" quat="0.255758 -0.154438 -0.24116 0.923352" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0522637 0.0195158 0.001" pos="0.0808886 -0.707081 0.590418" quat="0.164857 -0.593276 -0.19755 -0.762771" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0625701 0.0251715 0.001" pos="0.340608 -0.412181 0.759343" quat="0.950051 0.142336 -0.237871 -0.143394" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.07337 0.0290278 0.001" pos="0.202051 -0.713748 0.583524" quat="0.923494 0.220252 -0.217429 0.226653" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.11781 0.0410062 0.001" pos="0.196965 -0.315026 0.540769" quat="0.810361 -0.173209 0.0540779 0.557126" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0693053 0.0240968 0.001" pos="0.146263 -0.296413 0.55754" quat="0.955177 0.204983 -0.184097 0.108294" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0842064 0.029083 0.001" pos="0.333463 -0.493579 0.821886" quat="0.396729 -0.476044 -0.0218063 -0.784546" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0657486 0.0223495 0.001" pos="0.254098 -0.400913 0.555003" quat="0.926189 0.346626 0.0864633 -0.120617" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0509556 0.018177 0.001" pos="-0.365928 -0.759589 0.683085" quat="0.515057 0.195889 0.208313 -0.808053" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.107759 0.0476356 0.001" pos="-0.351803 -0.436803 0.476251" quat="0.285885 -0.196641 -0.191083 0.918199" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0747591 0.0226039 0.001" pos="-0.290544 -0.453494 0.406037" quat="0.433266 -0.276951 0.309076 0.800032" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0816027 0.0284268 0.001" pos="0.371234 -0.343288 0.777516" quat="0.709351 0.262468 0.0189894 0.65389" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0425777 0.0152954 0.001" pos="0.263593 -0.41738 0.77058" quat="0.879116 0.0462949 -0.441377 -0.173776" material="leaf"/>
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
    <body name="avocado" pos="-0.00686314 -0.335232 0.557408" quat="0.998824 0.0412344 0.0254993 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0223877 0.0223877 0.0289886" pos="0 0 -0.00279063" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.019863 0.019863 0.0281093" pos="0 0 0.00366986" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0297792 -0.00112932 -0.000625794 0.0605338" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00112932 -0.000625794 0.0605338 -0.00451729 -0.00250318 0.0912884" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00451729 -0.00250318 0.0912884 -0.0101639 -0.00563215 0.122043" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0275043 0.0556102 0.512164" xyaxes="-0.997099 0.0761177 0 0.00984834 0.129008 0.991595" fovy="69.4"/>
  </worldbody>
</mujoco>
