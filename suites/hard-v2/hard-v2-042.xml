<mujoco model="hard-v2-042">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.245696" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.245696 -0.10653 -0.617655 0.476939" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.10653 -0.617655 0.476939 -0.172949 -0.600736 0.633837" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.172949 -0.600736 0.633837 -0.17661 -0.559506 0.737193" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.172949 -0.600736 0.633837 -0.210637 -0.550261 0.726055" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.10653 -0.617655 0.476939 -0.142999 -0.674816 0.643007" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.142999 -0.674816 0.643007 -0.193129 -0.741686 0.733779" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.142999 -0.674816 0.643007 -0.181869 -0.736264 0.727296" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="-0.10653 -0.617655 0.476939 -0.146587 -0.665424 0.645353" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.146587 -0.665424 0.645353 -0.207434 -0.735672 0.737956" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.146587 -0.665424 0.645353 -0.167736 -0.646047 0.770599" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.146587 -0.665424 0.645353 -0.192711 -0.7481 0.750861" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.245696 0.0235108 -0.62476 0.487068" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="0.0235108 -0.62476 0.487068 0.117507 -0.719756 0.638904" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.117507 -0.719756 0.638904 0.154824 -0.809853 0.711218" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.117507 -0.719756 0.638904 0.144817 -0.797682 0.728639" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="0.0235108 -0.62476 0.487068 0.0250055 -0.616959 0.695893" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.0250055 -0.616959 0.695893 -0.00790966 -0.645345 0.821766" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.0250055 -0.616959 0.695893 0.0767509 -0.633648 0.816911" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.0250055 -0.616959 0.695893 -0.0214355 -0.619316 0.849351" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="0.0235108 -0.62476 0.487068 0.0022561 -0.720373 0.624953" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.0022561 -0.720373 0.624953 -0.0484066 -0.772949 0.703825" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.0022561 -0.720373 0.624953 -0.0434198 -0.76087 0.706986" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.012" fromto="0.01 -0.5 0.245696 0.100004 -0.554716 0.427232" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="0.100004 -0.554716 0.427232 0.1769 -0.623621 0.504681" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.1769 -0.623621 0.504681 0.224789 -0.700459 0.532007" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.1769 -0.623621 0.504681 0.255538 -0.655084 0.528601" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="0.100004 -0.554716 0.427232 0.167416 -0.471278 0.536522" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.167416 -0.471278 0.536522 0.234113 -0.402424 0.582486" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.167416 -0.471278 0.536522 0.245207 -0.424313 0.589904" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="0.100004 -0.554716 0.427232 0.22775 -0.590986 0.469292" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.22775 -0.590986 0.469292 0.288981 -0.598471 0.540746" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.22775 -0.590986 0.469292 0.294799 -0.63491 0.510478" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.012" fromto="0.01 -0.5 0.245696 0.0890726 -0.448947 0.478352" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00848528" fromto="0.0890726 -0.448947 0.478352 0.198247 -0.383343 0.578424" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.006" fromto="0.198247 -0.383343 0.578424 0.258242 -0.323448 0.601241" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.006" fromto="0.198247 -0.383343 0.578424 0.236968 -0.3191 0.60926" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00848528" fromto="0.0890726 -0.448947 0.478352 0.222944 -0.41388 0.590864" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.006" fromto="0.222944 -0.41388 0.590864 0.281308 -0.346772 0.672107" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.006" fromto="0.222944 -0.41388 0.590864 0.301338 -0.442009 0.6627" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.012" fromto="0.01 -0.5 0.245696 -0.0197729 -0.475619 0.479891" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00848528" fromto="-0.0197729 -0.475619 0.479891 -0.0550255 -0.372721 0.574056" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="-0.0550255 -0.372721 0.574056 -0.0294951 -0.298153 0.640614" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="-0.0550255 -0.372721 0.574056 -0.0677429 -0.29489 0.610466" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="-0.0550255 -0.372721 0.574056 -0.0608903 -0.325767 0.665888" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00848528" fromto="-0.0197729 -0.475619 0.479891 0.0426579 -0.390668 0.616008" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="0.0426579 -0.390668 0.616008 0.0437413 -0.306949 0.677702" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00489898" fromto="0.0426579 -0.390668 0.616008 0.0680229 -0.306653 0.672222" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.00489898" fromto="0.0426579 -0.390668 0.616008 0.0453228 -0.340911 0.73352" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.003" fromto="0.0434038 -0.333028 0.658483 -0.0030792 -0.33197 0.657863" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0464471 0.0203976 0.001" pos="-0.0626556 -0.807662 0.675877" quat="0.533006 0.0970658 0.156178 -0.825888" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0479954 0.0177579 0.001" pos="0.316921 -0.392294 0.694009" quat="0.808873 -0.0683364 -0.384319 0.439719" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.069745 0.0283453 0.001" pos="-0.253358 -0.527802 0.736114" quat="0.155088 0.146758 0.528606 0.821575" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0889945 0.0301183 0.001" pos="-0.276109 -0.668814 0.700237" quat="0.140942 0.0804509 0.27786 0.946814" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.122943 0.0431267 0.001" pos="0.0414334 -0.249456 0.666746" quat="0.802796 0.492392 -0.0861243 0.325041" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.109866 0.0425836 0.001" pos="0.337181 -0.358127 0.648128" quat="0.967021 0.137721 -0.210286 -0.0410369" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0958314 0.0332455 0.001" pos="0.0984675 -0.76639 0.821185" quat="0.291937 0.461418 -0.245548 0.800982" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.108482 0.042898 0.001" pos="-0.0909533 -0.709526 0.757939" quat="0.238331 0.227529 -0.540136 -0.774392" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0631163 0.0253792 0.001" pos="0.0369966 -0.243413 0.638455" quat="0.521754 -0.170829 0.144722 0.823192" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0986499 0.0376486 0.001" pos="0.252051 -0.314698 0.512494" quat="0.6198 -0.441321 0.0354578 0.64794" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0611719 0.0265536 0.001" pos="-0.127344 -0.584099 0.77415" quat="0.8641 -0.0682448 -0.158922 0.47267" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.049406 0.015 0.001" pos="0.23764 -0.319414 0.618637" quat="0.614841 -0.125329 -0.0104971 0.778558" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.062859 0.0203644 0.001" pos="-0.0949504 -0.601721 0.838279" quat="0.112646 -0.0247252 -0.0150026 0.993214" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.11295 0.0454211 0.001" pos="0.0404209 -0.208055 0.598671" quat="0.697486 -0.0270512 0.404003 0.591239" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0847225 0.0344481 0.001" pos="0.0583827 -0.565587 0.813172" quat="0.860138 0.0723245 -0.304229 0.40296" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0675395 0.0216912 0.001" pos="0.103164 -0.324728 0.720029" quat="0.92779 -0.0269621 -0.372115 0.00291968" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0736926 0.0326509 0.001" pos="0.280414 -0.724813 0.47976" quat="0.800098 -0.00879624 0.34949 -0.487466" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0709127 0.0252255 0.001" pos="-0.247656 -0.80211 0.713623" quat="0.377291 0.188169 0.110554 -0.900012" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.101312 0.0329424 0.001" pos="-0.268335 -0.782998 0.661802" quat="0.320376 0.13868 0.26705 -0.898227" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.12092 0.0364543 0.001" pos="0.209662 -0.309773 0.724192" quat="0.44368 0.520141 -0.289176 0.670058" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0947881 0.0300751 0.001" pos="0.119426 -0.326076 0.76353" quat="0.857847 0.0773474 -0.507316 -0.0273263" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0410123 0.015 0.001" pos="-0.0504613 -0.705742 0.708099" quat="0.419025 0.338406 0.0261622 0.842149" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0471963 0.0173128 0.001" pos="0.305424 -0.401081 0.596117" quat="0.965554 -0.000339245 0.175196 0.192383" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0504213 0.0216012 0.001" pos="0.316578 -0.654822 0.528398" quat="0.859702 0.0366482 0.0480877 -0.507205" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.122998 0.05 0.001" pos="0.301578 -0.521404 0.647613" quat="0.811682 -0.371522 -0.13977 -0.428494" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0750673 0.031545 0.001" pos="0.37304 -0.389253 0.649" quat="0.946206 0.0523505 0.0972032 0.304145" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0670191 0.0259642 0.001" pos="0.00101769 -0.285617 0.69411" quat="0.437992 0.206412 0.446655 0.752367" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0909925 0.0388045 0.001" pos="0.117605 -0.850393 0.636423" quat="0.651887 -0.140413 0.430211 -0.608479" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0541028 0.0242864 0.001" pos="-0.0815388 -0.278054 0.68139" quat="-0.0153299 0.350995 0.450189 0.820912" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.108211 0.0451169 0.001" pos="-0.0551283 -0.736076 0.869667" quat="0.58796 -0.132568 0.0394742 -0.796976" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.083002 0.03334 0.001" pos="0.302573 -0.483093 0.642132" quat="0.822611 -0.348804 -0.149041 -0.423595" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.118108 0.05 0.001" pos="0.248926 -0.296775 0.557146" quat="0.724701 0.00447902 0.163288 0.669422" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0898914 0.0332102 0.001" pos="0.282775 -0.641159 0.605634" quat="0.623428 -0.347287 -0.555279 -0.427077" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0894684 0.0268648 0.001" pos="-0.257655 -0.607474 0.742562" quat="0.209985 0.0311058 0.0901436 0.973043" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0417355 0.015 0.001" pos="-0.210719 -0.514389 0.732731" quat="0.403516 0.191261 0.46095 0.766889" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.12335 0.0489804 0.001" pos="0.17427 -0.285335 0.578812" quat="0.5266 0.226104 0.294985 0.764561" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0441479 0.015 0.001" pos="-0.167335 -0.801061 0.743815" quat="0.792163 -0.294943 0.250845 -0.471766" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0873566 0.0356121 0.001" pos="-0.207695 -0.463396 0.722563" quat="0.557018 0.19412 0.368498 0.71851" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.118308 0.0483674 0.001" pos="0.309407 -0.689343 0.624382" quat="0.89185 -0.222227 -0.381683 -0.0976556" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0758999 0.0265681 0.001" pos="-0.149465 -0.71794 0.81777" quat="0.826794 -0.146133 -0.542163 0.0334273" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0671042 0.02104 0.001" pos="0.189086 -0.759674 0.575369" quat="0.504583 -0.175575 -0.245061 -0.809021" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0427871 0.0173031 0.001" pos="0.239314 -0.426513 0.624975" quat="0.738354 -0.368163 -0.463262 -0.32354" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.121223 0.0453954 0.001" pos="-0.103031 -0.844931 0.730744" quat="0.741367 0.480692 -0.283933 -0.372414" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0505419 0.0213309 0.001" pos="0.260628 -0.656421 0.466366" quat="0.740109 0.479527 0.317448 -0.348595" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0979454 0.0426679 0.001" pos="0.159514 -0.708851 0.80105" quat="0.925002 -0.103715 0.114819 -0.347033" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0402962 0.015 0.001" pos="-0.218813 -0.707816 0.75702" quat="0.371882 0.166286 -0.34455 0.845777" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.108907 0.0382285 0.001" pos="0.344077 -0.404051 0.525403" quat="0.966149 0.101431 0.235109 -0.0314809" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0803001 0.0301576 0.001" pos="-0.0268315 -0.38451 0.732755" quat="0.798822 -0.201435 -0.321449 -0.466881" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0793303 0.0328398 0.001" pos="-0.135752 -0.801756 0.683534" quat="0.816658 0.0546866 0.0478206 -0.572531" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.118309 0.0477522 0.001" pos="-0.1632 -0.228113 0.545657" quat="0.324773 -0.191036 0.219049 0.900025" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0875468 0.0383891 0.001" pos="0.277982 -0.398107 0.495883" quat="0.905514 -0.13515 0.339515 0.215657" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0678417 0.0286053 0.001" pos="0.0210057 -0.339898 0.617208" quat="0.982056 0.0572303 -0.116685 0.136656" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0727997 0.0233711 0.001" pos="-0.098976 -0.578145 0.848293" quat="0.240535 0.0237956 0.120313 0.962861" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0846907 0.0339084 0.001" pos="0.160575 -0.747825 0.566324" quat="0.486879 -0.176589 -0.15416 -0.841427" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.119458 0.0435574 0.001" pos="0.236487 -0.315259 0.488837" quat="0.580764 -0.485201 -0.0219706 0.653307" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.123183 0.0475339 0.001" pos="-0.104614 -0.824216 0.677491" quat="0.784135 0.331719 -0.148109 -0.503149" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0651464 0.0280208 0.001" pos="0.103123 -0.70933 0.817415" quat="0.814316 0.0376454 -0.030602 -0.578391" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.103116 0.0380536 0.001" pos="-0.0684106 -0.220856 0.568158" quat="0.603035 0.0928579 0.449132 0.652692" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0522318 0.0233507 0.001" pos="0.189461 -0.755754 0.542595" quat="0.372335 -0.323842 0.434365 -0.753538" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0766668 0.0266488 0.001" pos="-0.272389 -0.722777 0.732495" quat="0.0748456 0.0255638 -0.0386856 0.996116" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.105915 0.0452798 0.001" pos="0.181215 -0.782264 0.464844" quat="0.582801 0.157362 0.226479 -0.764387" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0573084 0.0183896 0.001" pos="0.338136 -0.318082 0.637814" quat="0.788115 -0.521371 0.0934557 0.31355" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.123437 0.0404089 0.001" pos="0.118663 -0.257389 0.560638" quat="0.848702 0.0833277 0.392864 0.344122" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0654792 0.0238526 0.001" pos="-0.245675 -0.775468 0.697821" quat="0.293712 0.131612 0.209771 -0.923259" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.070486 0.0279095 0.001" pos="-0.0132053 -0.267315 0.631146" quat="0.814594 0.325407 0.235034 0.418695" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.047538 0.0203383 0.001" pos="-0.0164817 -0.263639 0.606261" quat="0.865141 -0.392032 -0.117861 0.289742" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0923759 0.0349751 0.001" pos="0.31914 -0.633457 0.449534" quat="0.904632 -0.159797 0.363663 0.154453" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.104779 0.0429022 0.001" pos="-0.312349 -0.713359 0.697758" quat="0.0502211 -0.0773307 0.224919 0.970005" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.059794 0.0245534 0.001" pos="0.0476951 -0.639752 0.858271" quat="0.808196 -0.496538 -0.161666 -0.272274" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0877152 0.0301094 0.001" pos="-0.0882991 -0.657597 0.745705" quat="0.0945269 0.104677 -0.570772 -0.808904" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.114302 0.0389305 0.001" pos="0.271078 -0.397317 0.463353" quat="0.875863 -0.195556 0.333734 0.28852" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.108242 0.0462352 0.001" pos="0.130021 -0.750092 0.497048" quat="0.468545 0.204728 -0.236072 -0.826331" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0652981 0.0273859 0.001" pos="-0.00939847 -0.264364 0.660772" quat="0.895342 -0.137811 -0.029456 0.422496" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0831418 0.0342831 0.001" pos="0.307096 -0.699653 0.485631" quat="0.97084 0.0664222 0.223261 -0.0566791" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0487012 0.0180904 0.001" pos="0.0060133 -0.262719 0.651661" quat="0.351532 -0.28336 -0.13009 0.882728" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.069193 0.0303329 0.001" pos="-0.0586391 -0.711725 0.813426" quat="0.439924 0.0609248 -0.0243648 -0.895635" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0998168 0.0321283 0.001" pos="0.023174 -0.251773 0.657315" quat="0.925351 0.184581 -0.182631 0.276227" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.084472 0.0322004 0.001" pos="0.253744 -0.809252 0.721672" quat="0.814836 -0.57729 -0.0446862 -0.027952" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0858229 0.0267981 0.001" pos="0.281719 -0.348862 0.533875" quat="0.805699 -0.178667 0.230545 0.515534" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0929754 0.0367959 0.001" pos="-0.151574 -0.831896 0.69566" quat="0.739469 0.271545 -0.0838595 -0.610259" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.063341 0.0263192 0.001" pos="0.354178 -0.336368 0.645293" quat="0.923212 -0.335802 0.140608 0.123072" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0500182 0.0175383 0.001" pos="-0.197246 -0.614256 0.735328" quat="0.627718 -0.2867 -0.30872 -0.654572" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0924995 0.0377176 0.001" pos="-0.0143827 -0.240747 0.676083" quat="0.344629 -0.0635135 -0.257217 0.900576" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.119828 0.0405333 0.001" pos="-0.150732 -0.226957 0.647347" quat="0.365947 -0.181413 -0.247642 0.878547" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.122798 0.0456243 0.001" pos="0.0785046 -0.574795 0.902658" quat="0.90197 0.00218235 -0.324729 0.284599" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.117185 0.0486646 0.001" pos="0.0424192 -0.521875 0.868157" quat="0.630596 -0.0452767 -0.461713 0.622189" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.106259 0.0360776 0.001" pos="0.0592452 -0.741914 0.745728" quat="0.68174 0.327305 -0.333886 -0.562692" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0841931 0.0285022 0.001" pos="-0.119606 -0.793476 0.765389" quat="0.905289 0.153888 -0.27859 -0.281349" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0484505 0.0159749 0.001" pos="-0.0157387 -0.274302 0.631033" quat="0.939949 0.122656 -0.171695 0.268275" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0971591 0.0357501 0.001" pos="0.355941 -0.34024 0.550841" quat="0.947103 0.214437 0.207484 -0.118161" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0580739 0.0200966 0.001" pos="0.0391177 -0.307292 0.64076" quat="0.963811 0.257406 -0.0626416 0.0297766" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0504783 0.0225892 0.001" pos="-0.0896073 -0.265191 0.560073" quat="0.491798 -0.277171 0.256778 0.784459" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0630895 0.0232884 0.001" pos="0.0876355 -0.798438 0.626798" quat="0.517734 0.0866494 0.133204 -0.840654" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.102465 0.0371539 0.001" pos="0.354317 -0.653201 0.46561" quat="0.742218 0.584976 -0.00750939 -0.326894" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.120374 0.0476445 0.001" pos="-6.04758e-05 -0.355022 0.74965" quat="0.778853 0.15523 -0.604008 -0.0668259" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0981703 0.0372333 0.001" pos="0.221618 -0.312045 0.707703" quat="0.661809 0.232498 -0.587453 0.403551" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.12122 0.0488513 0.001" pos="0.194352 -0.77722 0.640346" quat="0.584218 -0.216722 -0.441068 -0.645895" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0870329 0.0294499 0.001" pos="-0.0842384 -0.598047 0.804287" quat="0.9502 -0.0793019 -0.193054 0.231434" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0542305 0.0244027 0.001" pos="0.00286906 -0.780501 0.741626" quat="0.896107 -0.00616609 -0.420574 -0.141676" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0496611 0.0187295 0.001" pos="0.0550746 -0.634994 0.824153" quat="0.598943 0.750528 -0.153962 0.232961" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.104381 0.0466445 0.001" pos="0.23745 -0.510856 0.717971" quat="0.172813 -0.570692 0.366379 -0.714292" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0591538 0.0217244 0.001" pos="-0.264142 -0.697823 0.767118" quat="0.203893 0.275793 0.257504 0.903359" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.114434 0.0492343 0.001" pos="0.0812929 -0.31588 0.800643" quat="0.737769 0.0834171 -0.66932 0.0273634" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0451475 0.0195369 0.001" pos="0.119588 -0.593347 0.814319" quat="0.915684 0.193781 0.0464871 0.349015" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.105842 0.0388403 0.001" pos="0.242501 -0.265047 0.694647" quat="0.680684 0.148084 -0.479914 0.533313" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0708381 0.0213539 0.001" pos="0.35917 -0.597905 0.477089" quat="0.960704 -0.150218 0.126672 0.196053" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0640142 0.0213748 0.001" pos="-0.261001 -0.742599 0.683821" quat="0.18413 0.184157 0.133675 -0.956197" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0629968 0.0243405 0.001" pos="-0.0962482 -0.666985 0.781373" quat="0.866877 -0.42432 -0.161725 -0.205724" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0501188 0.0208442 0.001" pos="0.1034 -0.318048 0.724966" quat="0.923677 0.308322 0.0360152 0.224635" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0681561 0.027582 0.001" pos="0.0465995 -0.308928 0.67237" quat="0.749651 -0.628939 -0.106938 -0.176136" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0431938 0.015 0.001" pos="0.285594 -0.346878 0.635002" quat="0.875799 -0.306036 -0.316842 -0.197307" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.108312 0.0406224 0.001" pos="0.198157 -0.232382 0.618925" quat="0.466255 0.367742 0.342082 0.728253" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.101581 0.0342746 0.001" pos="-0.0566285 -0.285546 0.745004" quat="0.230012 0.0991941 0.194837 0.948311" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.059428 0.01846 0.001" pos="0.257219 -0.657507 0.559318" quat="0.633603 -0.0944175 -0.320862 -0.697625" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0454998 0.0172879 0.001" pos="0.3313 -0.585133 0.502826" quat="0.884348 0.407819 0.227097 0.00628579" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0984965 0.03168 0.001" pos="0.111407 -0.420557 0.765647" quat="0.88385 -0.114239 -0.268099 -0.365898" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.121112 0.05 0.001" pos="-0.0880003 -0.54297 0.862157" quat="0.376637 0.252858 0.190531 0.870578" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.104924 0.0357984 0.001" pos="-0.0436646 -0.413985 0.739074" quat="0.64008 -0.398197 -0.168627 -0.63506" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.101256 0.0372379 0.001" pos="0.218456 -0.356699 0.680614" quat="0.340085 0.518933 0.0473471 0.782821" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.120354 0.05 0.001" pos="0.0583032 -0.443011 0.821428" quat="0.726891 -0.139928 -0.334462 -0.583254" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0779556 0.0243569 0.001" pos="-0.0928693 -0.289713 0.696207" quat="0.213229 0.560498 -0.189094 0.777573" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0713546 0.0247074 0.001" pos="0.196539 -0.748981 0.474227" quat="0.517519 0.371926 0.0158749 -0.77045" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0494483 0.0188391 0.001" pos="-0.0417257 -0.720541 0.757228" quat="0.709571 0.0982433 -0.479091 0.507276" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0853193 0.0370409 0.001" pos="0.0636301 -0.821059 0.782733" quat="0.16424 -0.261503 -0.144848 -0.940032" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0923069 0.0400634 0.001" pos="0.251109 -0.247309 0.531627" quat="0.750903 -0.0793122 0.424438 0.499707" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0725954 0.0254581 0.001" pos="0.123497 -0.812707 0.79297" quat="0.217832 -0.523194 -0.289948 -0.771199" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0406976 0.015 0.001" pos="-0.157308 -0.69777 0.780474" quat="0.733654 -0.183228 -0.136912 -0.63987" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.110441 0.0495747 0.001" pos="-0.264311 -0.790941 0.661615" quat="0.288767 0.252875 -0.104445 -0.917474" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0951175 0.0407433 0.001" pos="-0.111913 -0.608577 0.780394" quat="0.0462901 -0.024252 0.0714223 0.996076" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0676844 0.0287542 0.001" pos="0.318023 -0.407609 0.699383" quat="0.854701 0.282275 -0.396332 -0.18091" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0601829 0.0235445 0.001" pos="-0.0903577 -0.272283 0.624615" quat="0.536794 -0.0702154 0.0824502 0.836734" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0650421 0.027628 0.001" pos="0.0890604 -0.752786 0.755549" quat="-0.0163687 0.475297 0.172696 0.862555" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0861486 0.028526 0.001" pos="0.251414 -0.458916 0.73864" quat="0.315567 -0.497449 -0.251473 -0.767934" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.124659 0.0387981 0.001" pos="-0.306612 -0.461232 0.678641" quat="0.391903 0.0266467 0.473667 0.788252" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.105143 0.047163 0.001" pos="0.171548 -0.565693 0.803578" quat="0.912774 -0.290012 -0.0848184 0.274852" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.117907 0.049986 0.001" pos="-0.109781 -0.672939 0.806875" quat="0.841235 0.0576299 -0.514403 0.15618" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0960623 0.0355845 0.001" pos="-0.105291 -0.822836 0.644792" quat="0.352241 0.212004 -0.0209915 -0.91134" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0990667 0.0323784 0.001" pos="0.31178 -0.328375 0.509136" quat="0.826674 -0.384482 0.330424 0.244138" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0620651 0.0239327 0.001" pos="0.292156 -0.67964 0.536285" quat="0.992275 -0.0992514 -0.0646546 0.0368692" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0969266 0.0376489 0.001" pos="0.0859996 -0.42658 0.784419" quat="0.82665 0.013651 -0.379271 -0.415471" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0546071 0.0203976 0.001" pos="-0.0809337 -0.826163 0.672915" quat="0.516091 -0.00128864 0.432062 -0.739575" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.0559697 0.0211475 0.001" pos="0.0394474 -0.25001 0.635556" quat="0.681011 -0.0772871 0.364467 0.630409" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.106947 0.0407745 0.001" pos="-0.121038 -0.841954 0.726723" quat="0.817482 0.284847 -0.162148 -0.473596" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.0622378 0.0193363 0.001" pos="-0.250325 -0.691906 0.784973" quat="0.262064 0.392001 0.140753 0.870544" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.055581 0.0193222 0.001" pos="-0.12374 -0.690864 0.800792" quat="0.898558 -0.00308732 -0.26486 -0.349904" material="leaf"/>
    <geom name="leaf_145" type="ellipsoid" size="0.0578481 0.0223604 0.001" pos="-0.0187403 -0.356894 0.764298" quat="0.161944 -0.184583 -0.231544 -0.941324" material="leaf"/>
    <geom name="leaf_146" type="ellipsoid" size="0.0449215 0.0178106 0.001" pos="-0.112968 -0.702721 0.702934" quat="0.735562 -0.5394 -0.231204 -0.338439" material="leaf"/>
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
    <body name="avocado" pos="-0.0134657 -0.33258 0.553069" quat="0.998275 -0.0573057 -0.0128005 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0223413 0.0223413 0.0335517" pos="0 0 -0.00446969" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0189684 0.0189684 0.0321434" pos="0 0 0.00587794" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0360214 0.00145136 -0.0012632 0.0586394" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00145136 -0.0012632 0.0586394 0.00580543 -0.00505279 0.0812573" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00580543 -0.00505279 0.0812573 0.0130622 -0.0113688 0.103875" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0466671 -0.042979 0.557809" xyaxes="-0.996042 -0.0888852 0 0.00268417 -0.0300786 0.999544" fovy="69.4"/>
  </worldbody>
</mujoco>
