<mujoco model="hard-v1-043">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.286389" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.286389 0.0422238 -0.66352 0.501809" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0422238 -0.66352 0.501809 0.0872665 -0.724166 0.660443" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.0872665 -0.724166 0.660443 0.143877 -0.788939 0.750327" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.0872665 -0.724166 0.660443 0.152737 -0.730412 0.752932" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.0422238 -0.66352 0.501809 0.169541 -0.762461 0.62976" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="0.169541 -0.762461 0.62976 0.190328 -0.836494 0.718287" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.169541 -0.762461 0.62976 0.218534 -0.79135 0.748533" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.169541 -0.762461 0.62976 0.272526 -0.810409 0.688743" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0422238 -0.66352 0.501809 -0.0159893 -0.809214 0.610593" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.0159893 -0.809214 0.610593 -0.0794841 -0.858729 0.682932" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.0159893 -0.809214 0.610593 -0.0936799 -0.859189 0.676026" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.286389 0.0948769 -0.512747 0.557633" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.0948769 -0.512747 0.557633 0.170596 -0.411173 0.691899" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="0.170596 -0.411173 0.691899 0.180129 -0.346461 0.781517" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.170596 -0.411173 0.691899 0.268085 -0.347236 0.748033" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00848528" fromto="0.0948769 -0.512747 0.557633 0.116563 -0.584585 0.71739" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.116563 -0.584585 0.71739 0.183794 -0.574993 0.824446" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.116563 -0.584585 0.71739 0.111955 -0.651958 0.826818" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.116563 -0.584585 0.71739 0.116849 -0.571636 0.851516" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.286389 -0.0185296 -0.410942 0.520652" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.0185296 -0.410942 0.520652 -0.00909647 -0.277819 0.60748" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="-0.0185296 -0.410942 0.520652 -0.0367563 -0.378422 0.675162" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.0367563 -0.378422 0.675162 -0.021513 -0.36842 0.776703" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.0367563 -0.378422 0.675162 -0.0639432 -0.318145 0.755931" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="-0.0367563 -0.378422 0.675162 -0.0205429 -0.384244 0.79168" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="-0.0185296 -0.410942 0.520652 -0.0161287 -0.283347 0.626829" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.012" fromto="0.01 -0.5 0.286389 -0.0535047 -0.524473 0.445809" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00848528" fromto="-0.0535047 -0.524473 0.445809 -0.0760922 -0.455852 0.542835" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.006" fromto="-0.0760922 -0.455852 0.542835 -0.0737242 -0.395026 0.582599" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.006" fromto="-0.0760922 -0.455852 0.542835 -0.106599 -0.3967 0.57498" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00848528" fromto="-0.0535047 -0.524473 0.445809 -0.1348 -0.573429 0.507966" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.1348 -0.573429 0.507966 -0.208223 -0.564813 0.535119" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.1348 -0.573429 0.507966 -0.182366 -0.569134 0.563513" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.1348 -0.573429 0.507966 -0.181986 -0.623071 0.551872" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.003" fromto="-0.0325648 -0.385901 0.639629 0.0320928 -0.334565 0.636452" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.120287 0.0453988 0.001" pos="0.295612 -0.647889 0.802412" quat="0.955647 0.000447019 0.0850792 -0.281958" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0406616 0.0182477 0.001" pos="0.259507 -0.35296 0.684591" quat="0.873027 0.177233 0.434958 0.131237" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.052746 0.0180192 0.001" pos="-0.0351203 -0.253438 0.55271" quat="0.452169 -0.34273 -0.014859 0.823322" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.061342 0.0206623 0.001" pos="0.296556 -0.745188 0.676228" quat="0.928939 0.121811 -0.00179457 0.349615" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0426971 0.015 0.001" pos="0.255799 -0.299004 0.777215" quat="0.626225 -0.037004 -0.441735 0.64136" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0954603 0.0323868 0.001" pos="0.128046 -0.463591 0.859846" quat="0.704526 0.23323 0.117411 0.659895" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0710639 0.0237704 0.001" pos="0.0589957 -0.37049 0.763748" quat="0.968394 0.233314 -0.0367134 0.0801884" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0775706 0.0295382 0.001" pos="0.0778748 -0.253972 0.627796" quat="0.941534 0.288749 -0.0686795 0.159442" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.072531 0.0287131 0.001" pos="0.132564 -0.794181 0.757263" quat="0.0880005 -0.329905 -0.00924453 -0.939858" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0813085 0.0276169 0.001" pos="-0.153343 -0.802557 0.689036" quat="0.27679 0.0713837 -0.0107866 0.958215" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0967851 0.0339326 0.001" pos="0.0776322 -0.811218 0.837569" quat="0.140076 -0.429041 -0.058452 -0.890441" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0680911 0.0287643 0.001" pos="0.320588 -0.321257 0.689103" quat="0.900399 0.0722162 0.405154 0.141125" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0705057 0.0301503 0.001" pos="0.186162 -0.889956 0.653708" quat="0.717447 -0.0264963 0.313105 -0.621718" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.096629 0.0347568 0.001" pos="0.171826 -0.924477 0.658806" quat="0.63535 0.177068 0.0914543 -0.746066" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0727963 0.0326715 0.001" pos="-0.0797203 -0.273613 0.64849" quat="0.180912 0.266042 -0.231372 0.918128" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.099247 0.0346608 0.001" pos="0.221192 -0.903051 0.741029" quat="0.715844 0.12857 -0.133721 -0.673169" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0944495 0.0424984 0.001" pos="0.0127543 -0.591835 0.855265" quat="0.0763632 -0.137388 0.0422943 -0.986663" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0687499 0.0230448 0.001" pos="0.207605 -0.718955 0.781715" quat="0.573529 0.374656 -0.0156924 0.728321" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0785347 0.0351036 0.001" pos="0.297984 -0.891039 0.648751" quat="0.797048 -0.0283469 0.287087 -0.530557" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0873199 0.0309719 0.001" pos="0.138601 -0.868839 0.693427" quat="0.734789 0.0485591 0.188412 -0.64979" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0844241 0.0337872 0.001" pos="0.29647 -0.734319 0.743565" quat="0.90251 -0.321984 -0.133157 0.253124" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.066974 0.0216977 0.001" pos="-0.0717555 -0.369518 0.813491" quat="0.507506 -0.414251 -0.243766 -0.71513" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0609805 0.0232247 0.001" pos="0.128809 -0.818936 0.747992" quat="-0.222806 -0.279231 0.582573 -0.730066" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0605717 0.0210542 0.001" pos="-0.0549363 -0.903958 0.620309" quat="0.679579 0.0615505 0.116795 -0.721625" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0562481 0.0232735 0.001" pos="0.242779 -0.326996 0.676919" quat="0.661233 -0.470754 0.0473105 0.582171" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0680909 0.0265344 0.001" pos="0.15502 -0.79953 0.801479" quat="0.0722506 -0.335537 -0.0551965 -0.937629" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.105511 0.0316832 0.001" pos="0.346278 -0.856721 0.605444" quat="0.666105 0.601915 0.142128 -0.416896" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.106086 0.040581 0.001" pos="0.276824 -0.916505 0.644058" quat="0.762817 0.0749487 0.127672 -0.629438" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0938246 0.0330896 0.001" pos="-0.107045 -0.250221 0.603526" quat="0.236284 -0.035341 -0.336309 0.910943" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.101392 0.0370335 0.001" pos="0.0822223 -0.317165 0.721684" quat="0.325969 0.00320833 0.0233301 0.945087" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0476202 0.0159368 0.001" pos="0.263229 -0.810889 0.709561" quat="0.961328 -0.14014 0.133097 -0.196199" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0867752 0.034421 0.001" pos="0.153866 -0.480815 0.838185" quat="0.825676 0.0202812 -0.0762525 0.5586" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.10166 0.034907 0.001" pos="0.117031 -0.605305 0.913879" quat="0.440751 -0.162467 -0.692319 -0.547756" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.106711 0.0458071 0.001" pos="-0.176671 -0.879147 0.617574" quat="0.0610063 0.261539 -0.185572 -0.945219" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0407054 0.015 0.001" pos="-0.0275405 -0.331921 0.809469" quat="0.657677 0.0682084 -0.166923 0.7314" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0467107 0.0181786 0.001" pos="-0.111111 -0.806791 0.639304" quat="0.234086 -0.067912 -0.0862673 0.965997" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.075811 0.0340428 0.001" pos="0.0205527 -0.212985 0.582667" quat="0.836048 -0.054679 0.259421 0.480349" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0880909 0.0295477 0.001" pos="0.336315 -0.753371 0.643663" quat="0.938251 -0.192357 0.112935 0.264442" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.070505 0.0317255 0.001" pos="0.0578315 -0.394343 0.776149" quat="0.95342 0.255247 -0.101202 -0.124889" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0785549 0.0322282 0.001" pos="-0.155731 -0.86578 0.611663" quat="-0.0437755 0.306776 -0.390231 -0.867002" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0681613 0.0242949 0.001" pos="0.0803729 -0.499159 0.852243" quat="0.51685 -0.117091 -0.326271 0.782754" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.10975 0.0341042 0.001" pos="0.0876142 -0.277714 0.695658" quat="0.940484 -0.176948 -0.288655 -0.0292921" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0685183 0.0285058 0.001" pos="-0.0926399 -0.247579 0.721694" quat="0.528022 -0.222248 0.0436791 0.818469" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0645737 0.0279194 0.001" pos="0.27114 -0.815066 0.69005" quat="0.942323 -0.229327 0.153102 -0.189727" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0968762 0.0401676 0.001" pos="0.311877 -0.836378 0.713528" quat="0.902063 0.35554 0.0154937 -0.244199" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0909927 0.0400644 0.001" pos="-0.158291 -0.795272 0.714511" quat="0.339935 0.112643 -0.131931 0.92431" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0813722 0.0247033 0.001" pos="0.108369 -0.543623 0.863607" quat="0.346378 0.304232 -0.34647 0.81696" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0458918 0.0155416 0.001" pos="0.16418 -0.798134 0.749821" quat="0.0583993 0.569555 0.205822 0.793621" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.091572 0.0368078 0.001" pos="0.333879 -0.317264 0.671168" quat="0.869073 -0.25572 0.328306 0.267458" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0411125 0.017743 0.001" pos="0.0578447 -0.657032 0.840782" quat="0.0791365 -0.107621 -0.27911 -0.950922" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0754885 0.0243389 0.001" pos="0.186194 -0.652548 0.73454" quat="0.737105 -0.473106 -0.274537 0.396834" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0936743 0.0378412 0.001" pos="0.246959 -0.51122 0.769153" quat="0.929947 0.117322 0.161888 0.308586" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.108786 0.0369124 0.001" pos="0.297446 -0.808372 0.773584" quat="0.881681 -0.394098 -0.259145 0.0130023" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.089101 0.027848 0.001" pos="-0.202931 -0.408222 0.612721" quat="0.0715288 -0.179434 -0.0813805 -0.977785" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0744683 0.0237147 0.001" pos="-0.0498371 -0.354263 0.620183" quat="0.886052 -0.0505774 -0.338142 0.31307" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.112887 0.0374642 0.001" pos="-0.19244 -0.800029 0.684759" quat="0.229159 -0.042446 -0.226535 0.94571" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.112651 0.0354324 0.001" pos="0.0758959 -0.743903 0.848981" quat="0.117654 -0.460909 -0.102706 -0.873597" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.122684 0.0481029 0.001" pos="-0.0115883 -0.26125 0.461571" quat="0.712262 -0.0821013 0.377792 0.585846" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0685907 0.0249331 0.001" pos="0.0680528 -0.51003 0.813895" quat="0.357964 0.283972 0.40124 0.793869" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.12158 0.0461776 0.001" pos="0.11904 -0.247861 0.624709" quat="0.982849 -0.0739874 -0.0968394 0.138403" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.110832 0.0383668 0.001" pos="0.0336267 -0.276031 0.743672" quat="0.865686 0.0864029 -0.0766343 0.487083" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0726467 0.0313714 0.001" pos="0.287638 -0.369974 0.664161" quat="0.864334 0.360053 0.339335 -0.0902235" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0567369 0.0210181 0.001" pos="-0.225184 -0.540172 0.600321" quat="0.557728 0.265936 -0.544261 0.567448" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.104816 0.032271 0.001" pos="0.0751345 -0.338463 0.658196" quat="0.93365 -0.115737 -0.335832 -0.0460276" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0832602 0.0303291 0.001" pos="0.108858 -0.59133 0.904082" quat="0.648207 0.253126 -0.365017 0.61848" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0577642 0.0259586 0.001" pos="-0.201312 -0.506073 0.541083" quat="0.454835 0.251122 0.474681 0.710451" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0472125 0.0211349 0.001" pos="0.117642 -0.565633 0.826488" quat="0.0777468 0.440087 0.0886895 0.890176" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.104487 0.0453444 0.001" pos="0.00251339 -0.550674 0.874268" quat="0.10083 0.106899 -0.0910922 0.984941" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.121799 0.046844 0.001" pos="0.221687 -0.667094 0.790043" quat="0.737196 -0.0905777 -0.403455 0.534379" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0772152 0.0266703 0.001" pos="0.343148 -0.397635 0.766173" quat="0.942539 0.136457 -0.143327 -0.269178" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0825043 0.0343221 0.001" pos="0.0292944 -0.533766 0.871694" quat="0.215261 0.0684345 -0.176078 0.958111" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0569551 0.0177742 0.001" pos="-0.114976 -0.90998 0.646999" quat="0.492036 0.10619 0.335627 -0.796227" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.101334 0.0430735 0.001" pos="-0.0444902 -0.205933 0.529529" quat="0.569619 -0.169016 0.28129 0.753554" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0553155 0.0170191 0.001" pos="-0.0438391 -0.389812 0.533448" quat="0.868926 0.00836144 0.11269 0.48187" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0936473 0.0406524 0.001" pos="-0.150662 -0.786461 0.725693" quat="0.276143 0.361079 0.209378 0.865753" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0939296 0.0392315 0.001" pos="0.092414 -0.864919 0.73772" quat="0.189133 -0.178893 0.0527088 -0.964079" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0817957 0.0263253 0.001" pos="-0.0989815 -0.285978 0.592227" quat="0.204081 0.108635 0.100451 0.967708" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0920072 0.0373838 0.001" pos="0.19372 -0.292618 0.774051" quat="0.624055 0.065108 -0.344461 0.698329" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0491257 0.0182382 0.001" pos="0.177082 -0.80326 0.698046" quat="0.917906 -0.178861 0.285049 -0.21025" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.113019 0.0381998 0.001" pos="0.0265016 -0.74419 0.804041" quat="0.393802 0.105056 -0.0255499 -0.912814" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0568938 0.0186115 0.001" pos="0.0518657 -0.242765 0.592528" quat="0.960961 0.0229557 0.114201 0.250967" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0562736 0.0227991 0.001" pos="0.299347 -0.305359 0.699567" quat="0.755767 -0.384871 0.200042 0.490585" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.124704 0.05 0.001" pos="-0.210381 -0.817671 0.620868" quat="0.15203 -0.148616 0.148772 0.965747" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.105127 0.034266 0.001" pos="0.0985288 -0.894846 0.733266" quat="0.492554 0.310556 -0.39387 -0.711205" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0691799 0.0274498 0.001" pos="-0.159691 -0.509981 0.618621" quat="0.772902 0.187198 -0.299195 0.527316" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.106011 0.0340748 0.001" pos="-0.128978 -0.287327 0.620346" quat="0.183388 0.0569719 -0.32669 0.925417" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.112739 0.0356306 0.001" pos="-0.187242 -0.370435 0.621444" quat="0.141222 0.193833 0.0349331 0.970188" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.103316 0.0422245 0.001" pos="0.0945588 -0.730677 0.719758" quat="0.176535 0.371768 -0.0490435 0.910065" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0617109 0.0263852 0.001" pos="0.0538267 -0.252753 0.627627" quat="0.964536 0.160431 0.0246483 0.208146" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.103979 0.0360654 0.001" pos="-0.252085 -0.631222 0.457642" quat="0.318459 0.268429 0.0951534 -0.904144" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0960215 0.0386827 0.001" pos="0.22694 -0.280779 0.811551" quat="0.575214 0.267117 -0.244283 0.733555" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.108735 0.0466079 0.001" pos="0.361358 -0.818066 0.604736" quat="0.932625 -0.0476683 0.35704 -0.0214692" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0931404 0.0328399 0.001" pos="0.170066 -0.883375 0.763227" quat="0.533575 -0.12745 -0.041648 -0.835057" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0864881 0.0326722 0.001" pos="0.0188682 -0.69218 0.830943" quat="0.198343 -0.045312 0.119538 -0.97176" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0727796 0.0251977 0.001" pos="-0.097444 -0.256319 0.64587" quat="0.191377 0.0140066 -0.505152 0.841427" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0657432 0.0282252 0.001" pos="-0.0786866 -0.235068 0.610243" quat="0.271464 -0.197281 -0.276161 0.900623" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0802236 0.0350598 0.001" pos="0.0246791 -0.463667 0.77665" quat="0.796736 -0.34987 0.129707 -0.475373" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.040018 0.0166586 0.001" pos="0.1101 -0.733297 0.781142" quat="0.142133 -0.453505 -0.187741 -0.859584" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.040747 0.0175703 0.001" pos="0.240644 -0.313981 0.713273" quat="0.575048 -0.437309 -0.223765 0.654224" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.078894 0.0256505 0.001" pos="-0.013583 -0.314164 0.709767" quat="0.495451 -0.518777 -0.360205 -0.596365" material="leaf"/>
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
    <geom name="spare_177" type="sphere" size="0.001" pos="227 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_178" type="sphere" size="0.001" pos="228 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_179" type="sphere" size="0.001" pos="229 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_180" type="sphere" size="0.001" pos="230 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_181" type="sphere" size="0.001" pos="231 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_182" type="sphere" size="0.001" pos="232 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_183" type="sphere" size="0.001" pos="233 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_184" type="sphere" size="0.001" pos="234 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_185" type="sphere" size="0.001" pos="235 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="0.0277399 -0.349614 0.557635" quat="0.987967 -0.0555652 0.144335 0">
      <geom name="avocado_body" type="ellipsoid" size="0.020294 0.020294 0.0232786" pos="0 0 -0.0029662" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0173484 0.0173484 0.0223441" pos="0 0 0.00390075" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0242448 -0.0020609 0.000692581 0.0421431" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.0020609 0.000692581 0.0421431 -0.00824361 0.00277032 0.0600415" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00824361 0.00277032 0.0600415 -0.0185481 0.00623323 0.0779398" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0409963 0.0128925 0.598731" xyaxes="-0.999332 0.0365443 0 -0.0041138 -0.112495 0.993644" fovy="69.4"/>
  </worldbody>
</mujoco>
