<mujoco model="hard-v2-058">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.361611" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.361611 -0.0445506 -0.548858 0.531149" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0445506 -0.548858 0.531149 -0.0985116 -0.626376 0.632792" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0985116 -0.626376 0.632792 -0.125386 -0.709002 0.687368" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0985116 -0.626376 0.632792 -0.167074 -0.657694 0.675483" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.0445506 -0.548858 0.531149 -0.0333104 -0.550622 0.677759" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="-0.0333104 -0.550622 0.677759 -0.0819422 -0.560373 0.769957" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.0333104 -0.550622 0.677759 0.013503 -0.539939 0.753353" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.0333104 -0.550622 0.677759 -0.00601277 -0.507784 0.753801" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0445506 -0.548858 0.531149 -0.0943664 -0.630983 0.630074" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.0943664 -0.630983 0.630074 -0.113589 -0.631179 0.727081" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.0943664 -0.630983 0.630074 -0.0860443 -0.689433 0.713267" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.0943664 -0.630983 0.630074 -0.123805 -0.715802 0.678455" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.361611 0.0524883 -0.570316 0.522355" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.0524883 -0.570316 0.522355 0.106737 -0.523266 0.646745" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.106737 -0.523266 0.646745 0.128869 -0.459396 0.703588" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.106737 -0.523266 0.646745 0.111947 -0.473765 0.740878" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.106737 -0.523266 0.646745 0.134602 -0.518577 0.749171" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.0524883 -0.570316 0.522355 0.149081 -0.597614 0.593152" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.149081 -0.597614 0.593152 0.229139 -0.648645 0.617834" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.149081 -0.597614 0.593152 0.20399 -0.576998 0.67105" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.0524883 -0.570316 0.522355 0.128695 -0.613451 0.589271" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.128695 -0.613451 0.589271 0.178945 -0.662599 0.623756" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.128695 -0.613451 0.589271 0.203155 -0.634261 0.610509" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.361611 0.0369346 -0.469685 0.512579" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.0369346 -0.469685 0.512579 0.101819 -0.409097 0.599441" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.101819 -0.409097 0.599441 0.160937 -0.364318 0.614115" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.101819 -0.409097 0.599441 0.177847 -0.355888 0.63076" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.101819 -0.409097 0.599441 0.121818 -0.357026 0.68083" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.0369346 -0.469685 0.512579 0.077081 -0.406863 0.573251" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.077081 -0.406863 0.573251 0.114083 -0.376905 0.618552" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.077081 -0.406863 0.573251 0.117894 -0.356396 0.590359" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.077081 -0.406863 0.573251 0.0855917 -0.342742 0.603249" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="0.0369346 -0.469685 0.512579 -0.00633277 -0.39436 0.594892" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="-0.00633277 -0.39436 0.594892 -0.0735798 -0.358179 0.64789" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="-0.00633277 -0.39436 0.594892 -0.0605461 -0.347995 0.633586" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="-0.00633277 -0.39436 0.594892 -0.0332354 -0.354077 0.672316" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.003" fromto="0.111947 -0.473765 0.740878 0.0167043 -0.328403 0.712838" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0906937 0.0376994 0.001" pos="-0.0721866 -0.742632 0.59049" quat="0.729644 0.34224 0.082055 -0.586309" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0598175 0.0183933 0.001" pos="-0.0663447 -0.743747 0.711181" quat="0.91748 0.2057 -0.248772 -0.232443" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0998725 0.0373824 0.001" pos="-0.192957 -0.710929 0.736617" quat="0.0952889 -0.173743 0.198847 -0.959788" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0692486 0.0261871 0.001" pos="-0.148712 -0.705534 0.729515" quat="0.526734 0.036602 -0.206956 -0.823639" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0656262 0.0273735 0.001" pos="-0.0342989 -0.407656 0.732554" quat="0.683022 -0.163966 -0.406713 -0.584107" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0876787 0.0307626 0.001" pos="0.138118 -0.542907 0.73507" quat="0.265634 0.390883 -0.125689 0.872268" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0992382 0.0313162 0.001" pos="0.101513 -0.505214 0.727946" quat="0.994699 0.07813 0.0476913 0.0468591" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0986362 0.0395673 0.001" pos="0.146935 -0.256042 0.645633" quat="0.648824 0.13197 -0.0618298 0.746852" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.104824 0.0461974 0.001" pos="0.130203 -0.456785 0.731697" quat="0.688312 -0.324016 -0.295041 -0.578092" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.115335 0.0390504 0.001" pos="0.290472 -0.598135 0.520743" quat="0.896455 -0.177027 0.340343 0.221802" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0866457 0.0269614 0.001" pos="0.0744631 -0.272553 0.658709" quat="0.520707 -0.0802911 -0.00432199 0.849941" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0996413 0.0401709 0.001" pos="0.221678 -0.328019 0.643312" quat="0.706284 0.678065 0.183352 0.0881595" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0780061 0.0323741 0.001" pos="-0.0584882 -0.738836 0.739402" quat="0.920144 -0.0476923 -0.315894 -0.226432" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0916075 0.0357169 0.001" pos="0.16926 -0.420704 0.750103" quat="0.846009 0.10158 -0.435853 -0.289799" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.102401 0.0459759 0.001" pos="0.231098 -0.670498 0.50951" quat="0.839216 -0.00434121 0.479073 -0.257268" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0970692 0.0436271 0.001" pos="-0.0163499 -0.576768 0.839908" quat="0.443129 -0.512263 -0.0491616 -0.734034" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0642559 0.0229043 0.001" pos="0.156439 -0.296553 0.654971" quat="0.677907 0.109851 -0.270901 0.674528" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0773891 0.0343807 0.001" pos="0.278882 -0.542895 0.631901" quat="0.959163 0.0468733 0.205153 0.189004" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0458522 0.0150646 0.001" pos="0.184832 -0.518585 0.708461" quat="0.98826 -0.151315 0.0129276 0.016702" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0722275 0.0314729 0.001" pos="-0.163156 -0.687664 0.750066" quat="0.013953 -0.246112 -0.0168493 -0.968994" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0621517 0.0267297 0.001" pos="0.198224 -0.393899 0.568161" quat="0.91628 -0.242937 0.317886 0.0190113" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0880717 0.0336298 0.001" pos="0.0489591 -0.42747 0.719868" quat="0.863795 0.143271 0.258271 0.408201" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0588785 0.0179408 0.001" pos="-0.0363204 -0.606253 0.798273" quat="0.837157 0.245919 -0.413038 -0.260942" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0534044 0.0195219 0.001" pos="-0.0793848 -0.759152 0.680434" quat="0.913838 -0.0337964 0.0701974 -0.398536" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.11953 0.0414066 0.001" pos="0.136421 -0.377153 0.649886" quat="0.718274 0.29533 0.373229 0.507507" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.093721 0.0390008 0.001" pos="-0.0400562 -0.561301 0.841601" quat="0.272312 -0.52045 0.0453362 -0.808036" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0570118 0.0209668 0.001" pos="-0.112442 -0.721051 0.613347" quat="0.356955 0.601836 -0.2554 -0.667194" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.09202 0.0363811 0.001" pos="0.00884266 -0.664184 0.744573" quat="0.966147 0.125826 -0.199386 0.104755" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.109175 0.0343896 0.001" pos="0.22634 -0.434908 0.750927" quat="0.932316 0.0132483 -0.00244903 0.361393" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0830726 0.033807 0.001" pos="0.202949 -0.583214 0.734725" quat="0.800489 0.487671 -0.213979 -0.274969" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0695869 0.0290824 0.001" pos="0.0440472 -0.352941 0.69928" quat="0.0694336 0.257683 0.149681 0.952037" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0644287 0.0277421 0.001" pos="0.189386 -0.419199 0.671481" quat="0.933119 0.101193 0.243149 0.244802" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.124184 0.0399145 0.001" pos="0.251087 -0.447477 0.651595" quat="0.793277 -0.199752 -0.0560357 0.572426" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0516699 0.0187977 0.001" pos="0.137773 -0.347777 0.567766" quat="0.96124 0.0367837 0.160632 0.221046" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.105915 0.0409764 0.001" pos="-0.207994 -0.756348 0.618794" quat="0.565759 0.103466 0.273325 -0.771041" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0859124 0.0330546 0.001" pos="-0.0486785 -0.257036 0.598368" quat="0.718565 -0.121005 0.101145 0.677341" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0940858 0.0389324 0.001" pos="-0.180717 -0.777643 0.608911" quat="0.465547 0.149679 0.443139 -0.751325" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0910556 0.0409593 0.001" pos="0.12224 -0.436798 0.700858" quat="0.709989 -0.249182 -0.414754 -0.511668" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0599146 0.0235168 0.001" pos="-0.12066 -0.765434 0.640086" quat="0.676678 0.258094 0.192714 -0.662084" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0814964 0.0335399 0.001" pos="0.242196 -0.699853 0.698573" quat="0.680967 -0.322393 -0.351164 -0.555906" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0815704 0.031442 0.001" pos="-0.0039705 -0.419293 0.72077" quat="0.678589 0.256513 0.39942 0.560519" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.106203 0.0360474 0.001" pos="0.280006 -0.398784 0.587121" quat="0.945608 0.213144 0.136385 -0.204436" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0763094 0.022976 0.001" pos="-0.167995 -0.559267 0.735305" quat="0.43872 0.0772032 0.0129357 0.895208" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0994409 0.0353331 0.001" pos="0.159869 -0.705926 0.727946" quat="0.45961 -0.453229 -0.296226 -0.703983" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0575735 0.0258437 0.001" pos="-0.110097 -0.560923 0.720248" quat="0.679071 0.16903 -0.00813886 0.714301" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0686072 0.0212255 0.001" pos="0.166998 -0.272989 0.631127" quat="0.647342 -0.126767 -0.147698 0.736928" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0896611 0.0387169 0.001" pos="-0.0350761 -0.319854 0.725156" quat="0.621285 0.445631 -0.366392 0.530259" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.117825 0.0467491 0.001" pos="0.0589851 -0.406806 0.702073" quat="0.863919 0.0952733 0.238486 0.433233" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0459655 0.015 0.001" pos="-0.131625 -0.538276 0.746918" quat="0.177888 -0.0769219 0.0527355 0.979621" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0588473 0.0201713 0.001" pos="-0.133522 -0.350393 0.605467" quat="0.222368 -0.211416 0.560063 0.769536" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0443175 0.015 0.001" pos="0.192891 -0.521066 0.68739" quat="0.626543 0.117849 -0.0756118 0.766707" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0963357 0.0342108 0.001" pos="0.229258 -0.322905 0.541062" quat="0.859598 -0.154782 0.404465 0.271186" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0462228 0.0180743 0.001" pos="0.175599 -0.473917 0.740381" quat="0.930116 -0.128523 -0.299721 -0.16892" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0666977 0.0252386 0.001" pos="-0.0154256 -0.725707 0.701183" quat="0.908644 -0.330817 0.1296 -0.219385" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0501373 0.0167551 0.001" pos="-0.127986 -0.569577 0.728735" quat="0.603822 -0.0860664 -0.273149 0.743896" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0736667 0.0250647 0.001" pos="0.0531345 -0.456358 0.717116" quat="0.905284 0.180799 0.23219 0.306365" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0470699 0.0179861 0.001" pos="-0.141858 -0.694449 0.739957" quat="0.0266268 -0.222907 0.0651249 -0.972297" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0757823 0.0259496 0.001" pos="0.280886 -0.582332 0.62848" quat="0.962286 -0.21267 0.167765 0.0251613" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0921356 0.0303388 0.001" pos="0.0620552 -0.356418 0.708439" quat="0.221135 0.465279 -0.178649 0.838271" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0779509 0.0296298 0.001" pos="-0.115123 -0.385061 0.654516" quat="0.103382 -0.0138832 -0.300298 -0.948125" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.08541 0.030587 0.001" pos="-0.233291 -0.605907 0.631372" quat="0.20017 -0.200119 -0.132732 0.949877" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.113936 0.0386375 0.001" pos="-0.171636 -0.653356 0.802694" quat="0.131982 0.388157 0.0507758 0.910679" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.047364 0.0158246 0.001" pos="-0.0767067 -0.296456 0.639533" quat="0.646779 -0.23792 -0.156657 0.707481" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0822031 0.0282556 0.001" pos="0.226262 -0.659221 0.717867" quat="0.734548 -0.273868 -0.0993544 -0.612834" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0578209 0.0206165 0.001" pos="0.238432 -0.390421 0.65173" quat="0.92913 -0.229583 -0.0866188 -0.276597" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0950138 0.0348781 0.001" pos="0.187335 -0.342906 0.516578" quat="0.665982 -0.518917 0.270615 0.462559" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.110272 0.0346439 0.001" pos="-0.00417344 -0.471651 0.787832" quat="0.0969625 0.164698 -0.459438 0.867404" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.118274 0.0363759 0.001" pos="0.0209361 -0.521921 0.818675" quat="0.0944108 -0.254262 -0.291292 -0.91738" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.121718 0.0424686 0.001" pos="-0.172661 -0.474295 0.727184" quat="0.316422 0.048682 0.241467 0.916079" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0971138 0.0374066 0.001" pos="0.155396 -0.711872 0.72167" quat="0.545351 -0.312361 -0.429138 -0.64874" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0694986 0.0268676 0.001" pos="0.248086 -0.372388 0.58678" quat="0.941882 0.168766 0.249708 -0.148403" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.056632 0.0187398 0.001" pos="-0.0479936 -0.284625 0.60967" quat="0.662832 0.324736 0.451409 0.501428" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0922085 0.0327757 0.001" pos="-0.188732 -0.770202 0.626249" quat="0.346116 0.291152 0.0760463 -0.888623" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.124511 0.0399598 0.001" pos="0.147983 -0.248658 0.684586" quat="0.676223 -0.11844 -0.476237 0.549447" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.119422 0.0444111 0.001" pos="0.0709483 -0.247879 0.509143" quat="0.655635 -0.125196 0.415958 0.617614" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.106023 0.0352217 0.001" pos="0.165751 -0.368267 0.715941" quat="0.844046 -0.099362 0.0604358 0.523508" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.102405 0.0382605 0.001" pos="0.205781 -0.365601 0.667657" quat="0.915817 -0.188599 -0.336377 -0.112076" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.101063 0.039956 0.001" pos="0.307728 -0.624628 0.650063" quat="0.940762 0.248737 0.0359254 -0.227609" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.058708 0.0215524 0.001" pos="0.0351336 -0.565581 0.756356" quat="0.908068 -0.166768 -0.181723 -0.338494" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0987292 0.0366235 0.001" pos="0.081973 -0.570412 0.7631" quat="0.953374 0.131745 -0.185562 -0.198211" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.112717 0.0353336 0.001" pos="0.233706 -0.494738 0.755935" quat="0.908104 0.318154 -0.272144 -0.00791833" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0831054 0.0314818 0.001" pos="0.170158 -0.341537 0.634989" quat="0.95399 -0.183374 -0.228708 0.0630027" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.102357 0.0328014 0.001" pos="0.0909269 -0.628086 0.756221" quat="0.865024 -0.285653 0.116531 -0.395672" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0686378 0.0239637 0.001" pos="0.105152 -0.425593 0.715737" quat="0.61943 -0.25758 -0.404873 -0.621319" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0879523 0.0394665 0.001" pos="0.217493 -0.301115 0.553125" quat="0.648253 -0.521839 0.152485 0.533105" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0778376 0.0319362 0.001" pos="-0.176374 -0.74096 0.6437" quat="0.635166 -0.0185908 0.245702 -0.732017" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0968926 0.0411835 0.001" pos="0.167655 -0.47707 0.664829" quat="0.638194 0.167685 0.0235358 0.751024" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0557829 0.0212142 0.001" pos="-0.101311 -0.399898 0.59674" quat="0.206747 0.120854 0.260217 -0.935381" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.106304 0.0338768 0.001" pos="0.0472478 -0.428038 0.685936" quat="0.834799 0.252851 0.311505 0.377017" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0484096 0.0174808 0.001" pos="0.229806 -0.615884 0.617419" quat="0.964947 0.107602 0.0608624 -0.231506" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0651996 0.0266341 0.001" pos="-0.16437 -0.735501 0.672" quat="0.670552 0.187263 -0.190731 -0.692036" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0753776 0.0281133 0.001" pos="-0.111284 -0.543716 0.729792" quat="0.546377 0.438337 0.291238 0.651547" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0566143 0.0182 0.001" pos="-0.140172 -0.599326 0.755105" quat="0.258415 0.163317 -0.188561 -0.93327" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0614868 0.0244522 0.001" pos="-0.0324999 -0.43646 0.747443" quat="0.564261 0.0972851 0.205549 0.793659" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0621068 0.0278502 0.001" pos="-0.0478929 -0.51378 0.821096" quat="0.847162 0.05577 -0.366372 0.38076" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0641095 0.0233545 0.001" pos="0.0466722 -0.342588 0.665063" quat="0.259688 0.121924 -0.064712 0.955777" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.12063 0.0366965 0.001" pos="0.0582556 -0.36706 0.741767" quat="-0.0509229 0.540001 0.145243 0.827472" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.120755 0.0372784 0.001" pos="-0.0835058 -0.256314 0.543139" quat="0.349074 -0.496239 -0.225912 0.762141" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0529378 0.0191636 0.001" pos="-0.201891 -0.690539 0.629164" quat="0.273807 0.375878 -0.0320557 -0.884713" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0616383 0.0234435 0.001" pos="0.230613 -0.719047 0.588479" quat="0.712946 0.0768343 0.194517 -0.669304" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0992789 0.0392639 0.001" pos="0.260151 -0.39902 0.569259" quat="0.90859 -0.329472 0.244452 -0.0784583" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.115771 0.0478432 0.001" pos="0.226502 -0.68606 0.739605" quat="0.690869 -0.329808 -0.0743265 -0.639064" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0646102 0.0232725 0.001" pos="0.226431 -0.648298 0.683654" quat="0.810988 0.215433 -0.324156 -0.436818" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0922665 0.0315218 0.001" pos="-0.0146554 -0.606296 0.83974" quat="0.899337 -0.069546 -0.341241 -0.264408" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.116209 0.0459276 0.001" pos="-0.0103464 -0.509908 0.739614" quat="0.0835654 -0.196792 -0.265831 -0.940013" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0528944 0.0159047 0.001" pos="0.0747175 -0.378282 0.719517" quat="0.13102 -0.39354 -0.0300536 -0.909427" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.108484 0.0384846 0.001" pos="0.151152 -0.249401 0.676775" quat="0.554653 0.337964 0.10103 0.753613" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.052464 0.020988 0.001" pos="-0.0951475 -0.497924 0.747074" quat="0.46412 0.233067 0.236888 0.821071" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0726633 0.022393 0.001" pos="0.239846 -0.686693 0.565486" quat="0.917152 -0.0786737 0.372487 -0.117886" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.073311 0.0252393 0.001" pos="0.215312 -0.708569 0.651157" quat="0.592928 -0.495721 0.119258 -0.623278" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0795858 0.0320832 0.001" pos="-0.142646 -0.510395 0.718206" quat="0.219007 -0.135547 -0.296289 0.919715" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0909468 0.0368822 0.001" pos="0.262866 -0.652692 0.524955" quat="0.876622 0.115465 0.439888 -0.157165" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0614434 0.0224436 0.001" pos="0.0928119 -0.286583 0.571902" quat="0.488112 -0.312551 -0.249435 0.775784" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0984347 0.0319383 0.001" pos="-0.017728 -0.625133 0.815623" quat="0.618976 -0.0803108 -0.429856 -0.652413" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.111592 0.0498482 0.001" pos="0.177609 -0.462085 0.640254" quat="0.716114 -0.0100643 -0.0719189 0.694195" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0426127 0.0171094 0.001" pos="0.192212 -0.58337 0.621676" quat="0.89767 -0.0758021 -0.266101 0.342976" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0712162 0.0258533 0.001" pos="0.0314032 -0.394878 0.701587" quat="0.890777 0.098678 -0.432805 -0.0972609" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.061126 0.0202101 0.001" pos="0.201495 -0.482261 0.747851" quat="0.800685 0.546129 0.146066 0.198271" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.100651 0.0407402 0.001" pos="0.193738 -0.363342 0.512207" quat="0.935734 -0.109344 0.324467 0.0846563" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.101477 0.0352074 0.001" pos="0.322635 -0.586994 0.612219" quat="0.960335 -0.123922 -0.018682 0.249101" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0827104 0.0303943 0.001" pos="-0.131906 -0.69954 0.743445" quat="0.74013 -0.138112 -0.481256 -0.448915" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0896457 0.0309486 0.001" pos="-0.222254 -0.702594 0.673996" quat="0.0691313 -0.000908978 -0.0139648 -0.997509" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0747539 0.0246046 0.001" pos="0.107428 -0.288349 0.60554" quat="0.665492 -0.141588 -0.0466841 0.731364" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0976934 0.0326799 0.001" pos="-0.0868569 -0.714551 0.789342" quat="0.806545 0.108214 -0.581011 0.0141852" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.117392 0.0421206 0.001" pos="-0.00771717 -0.317785 0.678858" quat="0.245555 0.312362 -0.160935 0.903456" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.110044 0.0376711 0.001" pos="-0.170582 -0.739447 0.732609" quat="0.502314 0.0962957 -0.303779 -0.803819" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.110758 0.0385783 0.001" pos="0.171971 -0.253116 0.568242" quat="0.68816 0.232773 0.492662 0.4791" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.057168 0.0228743 0.001" pos="0.153666 -0.459625 0.689625" quat="0.806811 0.321392 0.143777 0.474438" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.112699 0.0425378 0.001" pos="0.161416 -0.310837 0.483651" quat="0.621636 -0.559108 0.189893 0.514692" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0911451 0.0291759 0.001" pos="-0.11517 -0.663928 0.749723" quat="0.692863 -0.225732 -0.575805 -0.370721" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0936447 0.0399045 0.001" pos="0.0877613 -0.281392 0.527337" quat="0.590956 -0.262025 0.116336 0.754043" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.119682 0.0376623 0.001" pos="0.0415642 -0.367903 0.707598" quat="0.452478 -0.192692 -0.212667 0.844338" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.105432 0.0387417 0.001" pos="0.0632383 -0.382234 0.722823" quat="-0.0615498 -0.557501 0.0932033 -0.822629" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.116989 0.0469652 0.001" pos="0.14677 -0.281237 0.541717" quat="0.82036 0.103553 0.323499 0.460038" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0535612 0.0183212 0.001" pos="0.175771 -0.659947 0.652309" quat="0.787322 0.0606143 -0.528308 -0.311995" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0536273 0.0219104 0.001" pos="-0.0161607 -0.574466 0.80471" quat="0.457119 -0.273715 -0.359979 -0.765857" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.10784 0.0418847 0.001" pos="-0.0495363 -0.536668 0.772408" quat="0.851021 -0.190999 -0.302986 0.384034" material="leaf"/>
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
    <body name="avocado" pos="0.00799102 -0.339245 0.603726" quat="0.999893 -0.00530106 0.0136004 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0204134 0.0204134 0.0323257" pos="0 0 -0.00121757" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0194618 0.0194618 0.031942" pos="0 0 0.00160118" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0315432 0.000637876 0.00107589 0.0575011" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000637876 0.00107589 0.0575011 0.0025515 0.00430355 0.0834589" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.0025515 0.00430355 0.0834589 0.00574089 0.00968298 0.109417" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0494968 -0.0387905 0.573729" xyaxes="-0.995951 0.0898939 0 0.011942 0.132308 0.991137" fovy="69.4"/>
  </worldbody>
</mujoco>
