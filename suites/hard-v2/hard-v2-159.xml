<mujoco model="hard-v2-159">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.300594" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.300594 0.0578435 -0.486838 0.470869" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0578435 -0.486838 0.470869 0.152654 -0.427401 0.532562" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.152654 -0.427401 0.532562 0.190515 -0.345309 0.569912" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.152654 -0.427401 0.532562 0.221869 -0.389793 0.537856" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.152654 -0.427401 0.532562 0.186518 -0.351725 0.56204" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.0578435 -0.486838 0.470869 0.107979 -0.41071 0.541858" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.107979 -0.41071 0.541858 0.170661 -0.369754 0.587809" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.107979 -0.41071 0.541858 0.110622 -0.328347 0.570723" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0578435 -0.486838 0.470869 0.0882799 -0.383257 0.561467" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.0882799 -0.383257 0.561467 0.129775 -0.307141 0.581086" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.0882799 -0.383257 0.561467 0.11607 -0.303761 0.574546" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.0882799 -0.383257 0.561467 0.080388 -0.337654 0.632928" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.300594 -0.0856007 -0.501161 0.452412" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="-0.0856007 -0.501161 0.452412 -0.18766 -0.474896 0.49939" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.18766 -0.474896 0.49939 -0.225042 -0.463291 0.559051" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.18766 -0.474896 0.49939 -0.260205 -0.476286 0.509311" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.18766 -0.474896 0.49939 -0.237818 -0.455858 0.552072" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="-0.0856007 -0.501161 0.452412 -0.137536 -0.442523 0.548732" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.137536 -0.442523 0.548732 -0.205735 -0.412269 0.611321" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.137536 -0.442523 0.548732 -0.142227 -0.419124 0.629837" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.137536 -0.442523 0.548732 -0.184848 -0.42886 0.6322" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.300594 0.0362632 -0.70714 0.529809" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="0.0362632 -0.70714 0.529809 0.158789 -0.795128 0.694587" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.158789 -0.795128 0.694587 0.186116 -0.862632 0.781377" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.158789 -0.795128 0.694587 0.18556 -0.864526 0.779019" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.0362632 -0.70714 0.529809 -0.00677599 -0.78112 0.712628" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.00677599 -0.78112 0.712628 0.00611566 -0.807871 0.859946" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.00677599 -0.78112 0.712628 -0.0491431 -0.793588 0.852127" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.0362632 -0.70714 0.529809 0.121271 -0.805316 0.666962" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.121271 -0.805316 0.666962 0.216566 -0.846346 0.762639" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.121271 -0.805316 0.666962 0.136413 -0.8384 0.793738" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.121271 -0.805316 0.666962 0.179233 -0.827021 0.79005" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.003" fromto="-0.00677599 -0.78112 0.712628 -0.0191744 -0.319818 0.705955" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0820769 0.0355568 0.001" pos="-0.208771 -0.516432 0.666077" quat="0.611961 -0.0275405 -0.255888 -0.747842" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.056899 0.023656 0.001" pos="-0.228547 -0.393443 0.557339" quat="0.595531 0.299507 0.28302 0.689593" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0464219 0.0156378 0.001" pos="0.239595 -0.793646 0.758175" quat="0.886637 0.183559 -0.0211156 0.423952" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0984064 0.034349 0.001" pos="0.106582 -0.855106 0.856874" quat="0.972616 0.0428838 -0.0530949 -0.222171" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0852422 0.0293475 0.001" pos="-0.055167 -0.446808 0.6711" quat="0.958752 0.122651 -0.229344 -0.114687" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0506489 0.0170937 0.001" pos="0.100816 -0.257628 0.613018" quat="0.27846 0.449334 0.364032 0.766838" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0434327 0.0168568 0.001" pos="0.0381553 -0.366964 0.65392" quat="0.221857 -0.280845 -0.0596961 -0.931849" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.109776 0.0392454 0.001" pos="-0.228224 -0.338318 0.53743" quat="0.657022 0.185038 0.173303 0.709964" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0614463 0.0273213 0.001" pos="-0.24143 -0.422363 0.544831" quat="-0.0026188 -0.265132 -0.0888291 0.960108" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0756212 0.0256864 0.001" pos="0.0550569 -0.87014 0.805286" quat="0.133955 -0.204535 0.358697 -0.900865" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0762648 0.0310343 0.001" pos="0.14005 -0.329348 0.658073" quat="0.390636 0.470003 -0.121764 0.782096" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.114352 0.0344802 0.001" pos="-0.045503 -0.334289 0.662456" quat="-0.00123683 0.115649 0.123022 0.985642" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.103775 0.035299 0.001" pos="-0.268939 -0.512674 0.635601" quat="0.361704 0.123205 -0.333186 -0.861962" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0490921 0.0151577 0.001" pos="0.0588625 -0.775964 0.876599" quat="0.927339 0.228433 -0.0775825 0.28608" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0946454 0.036551 0.001" pos="-0.240299 -0.564147 0.583182" quat="0.605764 -0.0987422 -0.198661 -0.76409" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0589919 0.0258997 0.001" pos="0.0676509 -0.301533 0.523327" quat="0.353691 -0.297255 0.0427055 0.885843" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.106761 0.038096 0.001" pos="0.241772 -0.87448 0.747968" quat="0.956818 -0.204122 0.0256697 -0.205363" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0715966 0.0227076 0.001" pos="0.216549 -0.832003 0.756956" quat="0.984506 -0.161144 -0.0537654 -0.0434636" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0858592 0.0379094 0.001" pos="-0.313634 -0.501476 0.591062" quat="0.092815 -0.475933 0.0927937 -0.869634" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.058042 0.0216734 0.001" pos="0.167017 -0.803451 0.811692" quat="0.55577 0.367853 -0.375224 0.644213" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0536372 0.0178191 0.001" pos="-0.0847358 -0.442317 0.659297" quat="0.900262 -0.329138 -0.14975 -0.242427" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.119137 0.05 0.001" pos="0.255562 -0.78718 0.794766" quat="0.880353 0.427787 -0.0386813 0.201196" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0999203 0.034291 0.001" pos="0.293273 -0.899157 0.761631" quat="0.926928 -0.327152 0.136225 -0.123365" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.117717 0.0413482 0.001" pos="0.184396 -0.245288 0.543838" quat="0.728199 0.146532 0.343172 0.574881" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.112954 0.0435117 0.001" pos="-0.295646 -0.586896 0.517505" quat="0.429355 -0.26864 0.377139 -0.775405" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0491028 0.0205877 0.001" pos="0.160507 -0.875942 0.76946" quat="0.387101 -0.420581 0.066407 -0.817835" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0575198 0.0202705 0.001" pos="0.0236709 -0.802045 0.848996" quat="0.956099 -0.018195 -0.277225 -0.0932183" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0488945 0.0180259 0.001" pos="-0.2028 -0.423726 0.60627" quat="0.0509675 0.0866796 -0.0842849 0.991355" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.122508 0.0393837 0.001" pos="-0.190483 -0.278767 0.640525" quat="0.718228 -0.199018 -0.311234 0.589638" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0968706 0.0398921 0.001" pos="-0.250569 -0.347925 0.538637" quat="0.632362 -0.133195 -0.106387 0.755685" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.11473 0.0467344 0.001" pos="-0.0979425 -0.678394 0.841184" quat="0.516308 0.0395393 -0.132807 0.845119" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.104293 0.032837 0.001" pos="0.166427 -0.272016 0.486208" quat="0.549094 -0.362278 0.0846001 0.748394" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.105701 0.0332517 0.001" pos="0.136108 -0.271128 0.648207" quat="0.594875 -0.0546894 -0.479668 0.642691" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0764733 0.033463 0.001" pos="0.117718 -0.32622 0.520824" quat="0.361665 -0.333806 -0.368343 0.78873" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.090897 0.0393974 0.001" pos="0.257387 -0.303836 0.500131" quat="0.807408 -0.409643 0.218499 0.364065" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.102805 0.0362097 0.001" pos="0.0353351 -0.91637 0.837742" quat="0.795586 0.0327352 -0.0501623 -0.602872" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.074488 0.0251277 0.001" pos="0.207604 -0.432635 0.537074" quat="0.973761 -0.030027 0.114395 -0.194428" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.116579 0.0410619 0.001" pos="-0.0976211 -0.681768 0.767046" quat="0.334041 0.289151 0.450665 0.775699" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0696105 0.0279466 0.001" pos="0.0682302 -0.306764 0.636493" quat="0.066247 0.496246 0.217897 0.837778" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.105236 0.0468939 0.001" pos="0.261489 -0.757501 0.691722" quat="0.910061 0.294193 0.152962 0.248682" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.107304 0.0418367 0.001" pos="-0.14497 -0.831327 0.783381" quat="0.178784 0.0378897 -0.0147191 -0.983048" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0772032 0.0335201 0.001" pos="0.22229 -0.814153 0.792263" quat="0.983574 -0.106314 -0.112743 0.0925633" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.092382 0.0390356 0.001" pos="-0.0723434 -0.748969 0.899507" quat="0.210305 0.305236 0.26713 0.889519" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0632443 0.0274734 0.001" pos="0.196737 -0.38134 0.514694" quat="0.734252 0.593579 0.297588 -0.141345" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0621294 0.0187665 0.001" pos="0.22166 -0.349827 0.478042" quat="0.650171 -0.413236 0.200555 0.60522" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0693269 0.0218872 0.001" pos="0.253716 -0.787698 0.785915" quat="0.809342 -0.535346 -0.111482 0.214342" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.06573 0.0266756 0.001" pos="0.239054 -0.894824 0.731327" quat="0.822278 0.440429 0.0175737 -0.359961" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.103277 0.0372089 0.001" pos="0.0637059 -0.290295 0.477881" quat="0.433578 -0.344276 0.130016 0.822545" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.107277 0.0322593 0.001" pos="0.0515926 -0.920827 0.86241" quat="0.749327 -0.353866 0.218427 -0.515341" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0976307 0.0355876 0.001" pos="0.161029 -0.275476 0.595129" quat="0.87388 0.281772 0.154923 0.364604" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.110445 0.0340021 0.001" pos="-0.147042 -0.722775 0.836119" quat="0.286827 0.0210339 -0.018185 0.957579" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.110224 0.0338982 0.001" pos="-0.290598 -0.456222 0.39845" quat="0.173581 -0.46667 0.151324 0.853926" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0992013 0.0323094 0.001" pos="0.191061 -0.938558 0.788847" quat="0.838021 0.192305 -0.0897994 -0.502669" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.119381 0.05 0.001" pos="-0.303857 -0.450801 0.392722" quat="0.136596 -0.47856 0.052578 0.86577" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.07871 0.024429 0.001" pos="0.0216975 -0.846344 0.869918" quat="0.90959 -0.110752 -0.201044 -0.346356" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.085029 0.0357344 0.001" pos="0.203585 -0.936693 0.721904" quat="0.696414 -0.361329 0.493131 -0.37586" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.104626 0.0335735 0.001" pos="0.0708073 -0.84183 0.822964" quat="0.237421 -0.285771 -0.370959 -0.851091" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.097001 0.0293829 0.001" pos="0.23854 -0.806464 0.760964" quat="0.884247 -0.45022 -0.120718 0.0289322" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0732609 0.0264824 0.001" pos="0.108152 -0.895562 0.774025" quat="0.296242 -0.127919 0.0496649 -0.945204" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.124317 0.048502 0.001" pos="0.0209012 -0.683152 0.880479" quat="0.841438 -0.0147696 -0.297683 0.450719" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0831619 0.0258903 0.001" pos="0.141738 -0.265182 0.669019" quat="0.693452 0.282952 -0.445898 0.49014" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.10629 0.0344316 0.001" pos="0.316553 -0.420283 0.605283" quat="0.922201 -0.215569 -0.256966 -0.19247" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.057869 0.0257379 0.001" pos="0.146513 -0.923366 0.774111" quat="0.447066 -0.16849 0.405265 -0.779425" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0907845 0.0299242 0.001" pos="-0.235366 -0.462039 0.626023" quat="0.170712 -0.143686 -0.0881803 -0.970792" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0918605 0.0321478 0.001" pos="0.218997 -0.946588 0.740854" quat="0.747718 -0.0931833 0.140641 -0.642227" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0624913 0.0197368 0.001" pos="0.0636796 -0.266068 0.60841" quat="0.624855 -0.0418081 0.202807 0.75278" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0740565 0.0316658 0.001" pos="0.115669 -0.330263 0.646403" quat="0.635205 0.360205 -0.474069 0.491962" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.108239 0.0463416 0.001" pos="0.205294 -0.339098 0.684025" quat="0.677327 0.35397 -0.517527 0.384838" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.090456 0.0281766 0.001" pos="0.120897 -0.263741 0.482183" quat="0.702275 -0.229909 0.441414 0.509024" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.107519 0.0401602 0.001" pos="0.240011 -0.957537 0.726886" quat="0.77045 0.197426 -0.0139824 -0.605999" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0634901 0.0223881 0.001" pos="0.0149175 -0.78237 0.896071" quat="0.952345 0.0334816 -0.290945 0.0852652" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0954885 0.0360362 0.001" pos="-0.0204678 -0.896353 0.865117" quat="0.669799 -0.400521 0.170163 -0.601662" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.11837 0.047413 0.001" pos="0.147102 -0.982541 0.741881" quat="0.568477 -0.186823 0.45336 -0.660602" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0440342 0.015 0.001" pos="0.119767 -0.312134 0.518467" quat="0.549816 -0.529903 0.0750077 0.64131" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.113391 0.0495927 0.001" pos="0.301608 -0.831676 0.760875" quat="0.925376 -0.372865 -0.0673748 -0.0105301" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.106666 0.0422592 0.001" pos="-0.0113272 -0.384789 0.694902" quat="0.20572 -0.28124 -0.0308299 -0.936821" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.106661 0.0365568 0.001" pos="0.283588 -0.909331 0.731361" quat="0.953971 -0.105005 0.169737 -0.223837" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0648781 0.0220392 0.001" pos="-0.066183 -0.792545 0.890254" quat="0.141714 0.165411 -0.232211 0.947963" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0690974 0.0263368 0.001" pos="0.155304 -0.339498 0.632148" quat="0.407663 0.443446 -0.262235 0.753922" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0531945 0.0218848 0.001" pos="-0.102168 -0.373338 0.595242" quat="0.873697 -0.120138 -0.0886105 0.463" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0862527 0.0351183 0.001" pos="-0.0133443 -0.360193 0.637755" quat="-0.0451695 -0.146293 0.48561 -0.860663" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0742135 0.0328124 0.001" pos="0.0734574 -0.760902 0.753962" quat="0.269089 0.364042 0.20491 0.8678" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0435037 0.0163927 0.001" pos="0.14764 -0.884611 0.729643" quat="0.527202 -0.0190091 0.217525 -0.821206" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0769038 0.0259159 0.001" pos="-0.188035 -0.417965 0.610638" quat="0.799709 0.241803 -0.371715 0.404752" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0617433 0.0225333 0.001" pos="0.147216 -0.267957 0.517537" quat="0.722616 -0.303458 0.360044 0.506071" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.060026 0.0184172 0.001" pos="-0.120578 -0.347423 0.628392" quat="0.5604 0.574496 0.432661 0.410744" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0762843 0.025104 0.001" pos="0.129901 -0.929451 0.793216" quat="0.67783 -0.069864 0.0792103 -0.727593" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.110153 0.0439823 0.001" pos="0.0982505 -0.223409 0.498345" quat="0.534329 -0.325575 0.135086 0.768274" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0614106 0.0226753 0.001" pos="0.28514 -0.428811 0.544618" quat="0.856133 -0.447976 0.0754379 -0.246296" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0992591 0.0424688 0.001" pos="0.266656 -0.427683 0.579142" quat="0.923294 -0.289412 0.100823 -0.231523" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0830197 0.0304518 0.001" pos="-0.252211 -0.37203 0.595666" quat="0.345093 -0.00745118 0.330699 0.878347" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0698826 0.0221211 0.001" pos="0.0660762 -0.881565 0.809515" quat="0.28347 -0.0884281 -0.105422 -0.949058" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.100772 0.0371181 0.001" pos="0.0922902 -0.867984 0.807985" quat="0.894918 -0.305873 0.074577 -0.316232" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.077535 0.0252978 0.001" pos="-0.296494 -0.543854 0.463691" quat="0.448961 0.238578 0.0795754 -0.857427" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0680669 0.023235 0.001" pos="-0.120245 -0.377159 0.63107" quat="0.845178 -0.152714 -0.371346 0.352782" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.108906 0.0409341 0.001" pos="0.180061 -0.27331 0.617332" quat="0.945119 -0.0253869 -0.021844 0.325005" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.101462 0.0436878 0.001" pos="0.268305 -0.752187 0.795466" quat="0.862839 -0.371374 -0.157951 0.304372" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0474868 0.0196763 0.001" pos="0.0915806 -0.261713 0.535343" quat="0.545018 -0.0836835 0.469699 0.689445" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0791179 0.0259012 0.001" pos="0.143139 -0.909942 0.785809" quat="0.606419 -0.112689 -0.0699612 -0.784004" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.110997 0.0456855 0.001" pos="-0.322693 -0.510389 0.485929" quat="0.0614872 0.230907 -0.549621 -0.800511" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.066856 0.0246417 0.001" pos="-0.0247618 -0.883144 0.868942" quat="0.507653 -0.231689 0.252525 -0.790468" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0901527 0.0306962 0.001" pos="0.290221 -0.329758 0.540347" quat="0.849289 -0.502797 0.0844055 0.137034" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.080531 0.0344976 0.001" pos="-0.282318 -0.45265 0.577561" quat="0.186997 0.165398 -0.0888192 -0.964255" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0688422 0.0290331 0.001" pos="-0.304912 -0.499495 0.532406" quat="0.222307 0.171934 -0.280923 -0.91766" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0446862 0.0172836 0.001" pos="-0.288107 -0.463597 0.523327" quat="0.0369767 0.219292 -0.0811419 -0.971576" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0483054 0.015 0.001" pos="-0.000778756 -0.852432 0.760976" quat="0.717488 -0.039971 -5.27212e-05 -0.695423" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0788399 0.0324829 0.001" pos="0.226279 -0.30454 0.491339" quat="0.797577 -0.275181 0.324887 0.427311" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0739809 0.0303161 0.001" pos="0.208969 -0.319281 0.601075" quat="0.991336 -0.00340918 -0.131307 0.000591809" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0853891 0.0318191 0.001" pos="0.170999 -0.819906 0.870953" quat="0.630942 0.163158 -0.581036 0.487533" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0473268 0.0194406 0.001" pos="-0.151174 -0.481387 0.626825" quat="0.573864 -0.287069 -0.0729701 -0.76351" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.112969 0.0428612 0.001" pos="0.265707 -0.44687 0.620528" quat="0.933307 -0.0962027 -0.110207 -0.327928" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0458513 0.0167395 0.001" pos="0.117312 -0.363706 0.670736" quat="0.890782 -0.0700116 -0.380846 -0.237827" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0443998 0.0188633 0.001" pos="-0.197513 -0.413996 0.562639" quat="0.777194 0.177353 -0.100648 0.595303" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.116954 0.0414653 0.001" pos="-0.259569 -0.333224 0.590236" quat="0.406984 -0.122858 -0.0389478 0.904297" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0876669 0.0375943 0.001" pos="0.0394666 -0.807697 0.787512" quat="-0.00126696 0.239394 0.360584 0.901481" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0711958 0.0307973 0.001" pos="0.127111 -0.927859 0.780526" quat="0.375926 0.140113 -0.340237 -0.850463" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0874183 0.0363525 0.001" pos="-0.298794 -0.517662 0.50683" quat="0.265407 -0.0990196 0.621559 -0.730355" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0785757 0.0289539 0.001" pos="0.266669 -0.786548 0.717548" quat="0.959733 -0.0439023 0.0763686 0.266745" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0985306 0.0412617 0.001" pos="0.296636 -0.356999 0.563291" quat="0.967602 -0.251787 -0.00726452 0.0172431" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.103716 0.0462653 0.001" pos="-0.197657 -0.472918 0.659653" quat="0.714361 0.375004 -0.555651 0.20078" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0940195 0.0340641 0.001" pos="0.272555 -0.811407 0.78996" quat="0.880415 -0.410796 -0.234257 0.0352105" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0522592 0.0175178 0.001" pos="0.046817 -0.861345 0.862727" quat="0.839233 0.313462 -0.176876 -0.407608" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.124669 0.0427217 0.001" pos="-0.250719 -0.495726 0.652703" quat="0.318038 -0.0662702 -0.409639 -0.852441" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0754939 0.0298012 0.001" pos="0.24674 -0.32943 0.502683" quat="0.900797 -0.205759 0.285691 0.254183" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.052171 0.0183603 0.001" pos="0.0178564 -0.777976 0.848083" quat="0.949965 0.0446367 -0.290137 0.106747" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0515653 0.0179719 0.001" pos="0.109005 -0.889824 0.753619" quat="0.540398 -0.20182 0.249544 -0.777796" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.118973 0.05 0.001" pos="0.0131653 -0.867532 0.837444" quat="0.129359 -0.15263 -0.11258 -0.973291" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0744077 0.0237282 0.001" pos="-0.0951448 -0.480327 0.673505" quat="0.786767 -0.378791 -0.0985096 -0.477295" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0485613 0.0155307 0.001" pos="-0.0511989 -0.793279 0.880815" quat="0.0845464 0.210789 0.133586 0.964663" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0817609 0.029414 0.001" pos="0.0442102 -0.827863 0.803331" quat="0.0465104 0.197921 -0.148627 0.967768" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.040566 0.0165518 0.001" pos="0.186362 -0.909928 0.749926" quat="0.611053 -0.389794 0.576049 -0.377945" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.118856 0.0394322 0.001" pos="0.277828 -0.303978 0.476599" quat="0.913664 0.0793257 0.363519 0.163643" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0942777 0.0377929 0.001" pos="0.12151 -0.260798 0.665581" quat="0.70907 0.207881 -0.456007 0.496047" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0847879 0.0354804 0.001" pos="0.201235 -0.279568 0.496504" quat="0.689102 -0.287774 0.275258 0.60544" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.106529 0.0452776 0.001" pos="0.117727 -0.774875 0.820718" quat="0.990819 0.0168403 -0.0986278 0.090918" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0658749 0.0289118 0.001" pos="0.0998962 -0.276989 0.509176" quat="0.552987 -0.357627 0.223349 0.718626" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0702007 0.0255025 0.001" pos="0.254176 -0.352596 0.520216" quat="0.962931 -0.133542 0.193055 0.132894" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0739835 0.0280758 0.001" pos="0.0404721 -0.26795 0.599317" quat="0.490465 -0.173723 -0.00926743 0.85392" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0913325 0.0406518 0.001" pos="0.171726 -0.931362 0.804083" quat="0.615027 -0.304061 0.215484 -0.694878" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0870163 0.0363467 0.001" pos="0.188618 -0.274405 0.509107" quat="0.924969 -0.00285377 0.34626 0.156616" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0579197 0.0232014 0.001" pos="0.193196 -0.334341 0.531821" quat="0.702813 -0.166974 -0.126408 0.679849" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.106703 0.0391174 0.001" pos="0.258507 -0.43956 0.564178" quat="0.951241 0.185346 -0.00631097 -0.246469" material="leaf"/>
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
    <body name="avocado" pos="-0.0109971 -0.3339 0.580848" quat="0.999716 0.0158381 0.0177996 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0182306 0.0182306 0.0289794" pos="0 0 -0.0021751" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.016596 0.016596 0.0282941" pos="0 0 0.0028604" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0291545 -0.00140184 0.00200358 0.0608456" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00140184 0.00200358 0.0608456 -0.00560736 0.00801431 0.0925367" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00560736 0.00801431 0.0925367 -0.0126166 0.0180322 0.124228" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0132551 -0.0235669 0.611263" xyaxes="-0.996862 0.0791562 0 -0.00456133 -0.0574436 0.998338" fovy="69.4"/>
  </worldbody>
</mujoco>
