<mujoco model="hard-v1-099">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.336975" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.336975 0.0464672 -0.418855 0.495608" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0464672 -0.418855 0.495608 0.00887361 -0.371074 0.590317" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.00887361 -0.371074 0.590317 -0.0194264 -0.294265 0.62174" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.00887361 -0.371074 0.590317 -0.0360467 -0.319379 0.64448" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.00887361 -0.371074 0.590317 -0.0476599 -0.344745 0.642447" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.0464672 -0.418855 0.495608 0.0809689 -0.414659 0.613393" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.0809689 -0.414659 0.613393 0.123864 -0.426109 0.698871" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.0809689 -0.414659 0.613393 0.0650477 -0.379451 0.695122" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="0.0809689 -0.414659 0.613393 0.136882 -0.399913 0.671065" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.0464672 -0.418855 0.495608 0.081869 -0.311655 0.538171" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.081869 -0.311655 0.538171 0.140047 -0.236761 0.548647" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.081869 -0.311655 0.538171 0.103453 -0.242512 0.537089" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.336975 -0.118275 -0.548565 0.565922" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="-0.118275 -0.548565 0.565922 -0.173971 -0.638826 0.696598" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.173971 -0.638826 0.696598 -0.27391 -0.66133 0.77416" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.173971 -0.638826 0.696598 -0.18084 -0.68272 0.8224" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.173971 -0.638826 0.696598 -0.245027 -0.681599 0.758675" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="-0.118275 -0.548565 0.565922 -0.242128 -0.490641 0.70792" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.242128 -0.490641 0.70792 -0.368284 -0.476258 0.768007" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.242128 -0.490641 0.70792 -0.313831 -0.526277 0.808969" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.242128 -0.490641 0.70792 -0.308023 -0.489029 0.848937" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.336975 0.0651851 -0.574527 0.530114" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="0.0651851 -0.574527 0.530114 0.12142 -0.683246 0.577488" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="0.12142 -0.683246 0.577488 0.152462 -0.777368 0.583247" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="0.12142 -0.683246 0.577488 0.187648 -0.720178 0.611809" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="0.0651851 -0.574527 0.530114 0.147587 -0.660628 0.584098" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="0.147587 -0.660628 0.584098 0.229863 -0.683889 0.629445" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.006" fromto="0.147587 -0.660628 0.584098 0.22628 -0.692763 0.601585" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.003" fromto="-0.004391 -0.335073 0.605046 0.039616 -0.317583 0.601929" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.085085 0.0271725 0.001" pos="0.108145 -0.145967 0.575697" quat="0.584162 0.00743078 -0.221605 0.780763" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0788268 0.0318677 0.001" pos="-0.0821743 -0.35065 0.635627" quat="0.0808617 0.19777 -0.258168 0.942177" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0888994 0.0387051 0.001" pos="0.214929 -0.773996 0.658636" quat="0.721683 -0.0524771 -0.219973 -0.654241" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0865799 0.0278622 0.001" pos="-0.304556 -0.615062 0.768115" quat="0.656628 -0.0231692 0.0880875 -0.748695" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0786573 0.0268413 0.001" pos="0.138245 -0.184167 0.473406" quat="0.419311 -0.575066 -0.0122391 0.702373" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0744411 0.0285517 0.001" pos="0.218309 -0.747778 0.682925" quat="0.701344 -0.0558828 -0.4279 -0.567359" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0977319 0.0294067 0.001" pos="0.048141 -0.261078 0.688626" quat="0.719444 0.491505 -0.157283 0.46485" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.118407 0.0441445 0.001" pos="0.0348258 -0.490905 0.768022" quat="0.208726 -0.378861 0.167604 -0.885893" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0988959 0.0439423 0.001" pos="0.256972 -0.707688 0.500441" quat="0.865676 0.00267064 0.483079 -0.131272" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.111209 0.0385825 0.001" pos="0.266621 -0.813845 0.622817" quat="0.9758 -0.00878318 -0.159305 -0.149529" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0645452 0.0274177 0.001" pos="0.227137 -0.662728 0.589977" quat="0.952299 -0.122055 0.0138558 0.279351" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.106406 0.04288 0.001" pos="0.277622 -0.664921 0.56355" quat="0.95857 -0.0959409 0.154292 0.219392" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0989962 0.0323726 0.001" pos="0.165749 -0.388075 0.739698" quat="0.963745 -0.037284 -0.263198 -0.0230597" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.060218 0.0215372 0.001" pos="-0.248054 -0.54401 0.83062" quat="0.843864 -0.261818 -0.328484 -0.33383" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.100621 0.0414499 0.001" pos="-0.267845 -0.622409 0.882865" quat="0.406934 0.600526 -0.171445 0.666618" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0659845 0.021321 0.001" pos="-0.0969842 -0.323599 0.586099" quat="0.143846 -0.312417 -0.103222 0.9333" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0920261 0.039998 0.001" pos="0.223718 -0.41075 0.669796" quat="0.948466 0.293879 0.113201 0.0351015" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.091255 0.0363283 0.001" pos="-0.388018 -0.590872 0.768795" quat="0.348281 0.172049 0.0897618 -0.917084" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0677163 0.0218626 0.001" pos="0.227187 -0.655641 0.697847" quat="0.754109 0.142188 -0.56957 0.294434" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0839631 0.0374425 0.001" pos="0.0939088 -0.353208 0.758719" quat="0.54768 0.220686 -0.24185 0.769969" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0736121 0.0313935 0.001" pos="-0.154445 -0.691244 0.775569" quat="0.760005 -0.306677 -0.325284 -0.471732" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0584344 0.0192927 0.001" pos="-0.311666 -0.476185 0.862622" quat="0.410231 0.588602 0.0988624 0.689554" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0912544 0.0365873 0.001" pos="-0.228299 -0.486602 0.916469" quat="0.904565 -0.211886 -0.362871 -0.0720479" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0591977 0.0224523 0.001" pos="-0.312327 -0.433565 0.78978" quat="0.624902 0.194024 -0.372669 0.658005" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0965171 0.0313971 0.001" pos="0.030754 -0.317044 0.699116" quat="0.72342 0.383293 -0.335385 0.466119" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0776913 0.034072 0.001" pos="-0.33307 -0.660507 0.707871" quat="0.049329 0.29928 0.10409 -0.947187" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.109615 0.0363395 0.001" pos="0.168453 -0.836755 0.603552" quat="0.665052 -0.194384 0.207186 -0.690648" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0989584 0.03151 0.001" pos="-0.0444481 -0.392409 0.690513" quat="0.0354036 -0.0529675 -0.224597 -0.972367" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.113485 0.0385691 0.001" pos="-0.25352 -0.624182 0.858477" quat="0.798507 -0.270587 -0.104664 -0.527461" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0596992 0.022237 0.001" pos="0.205163 -0.720915 0.538413" quat="0.809435 0.0809088 0.39667 -0.42535" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0713724 0.0283412 0.001" pos="-0.0412037 -0.392119 0.707103" quat="0.562316 -0.392851 -0.317978 -0.654491" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0577269 0.0243293 0.001" pos="-0.280536 -0.584308 0.829313" quat="0.81467 0.156774 -0.328813 -0.451239" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.10527 0.034565 0.001" pos="0.0597915 -0.207014 0.607364" quat="0.828802 -0.37042 -0.115104 0.403272" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0461458 0.015 0.001" pos="-0.0898112 -0.315556 0.609129" quat="0.336491 -0.205171 0.274948 0.876974" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.064386 0.0204423 0.001" pos="-0.190122 -0.757386 0.803739" quat="0.625918 -0.21479 0.314884 -0.680397" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0668211 0.0234645 0.001" pos="-0.0691024 -0.343285 0.643753" quat="-0.0472845 0.274471 0.24403 0.928913" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0622394 0.0222631 0.001" pos="0.182269 -0.403568 0.611167" quat="0.969054 -0.0317645 0.243677 0.0233801" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0912365 0.0306178 0.001" pos="0.217282 -0.76631 0.656715" quat="0.760476 -0.0947349 -0.30891 -0.563273" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0791532 0.0247592 0.001" pos="-0.399344 -0.474765 0.830998" quat="0.0646173 -0.104233 -0.11566 0.985689" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0762741 0.0282354 0.001" pos="0.286886 -0.613669 0.641631" quat="0.886254 -0.164087 -0.150523 0.406167" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0814773 0.0345537 0.001" pos="0.262045 -0.743117 0.52747" quat="0.816475 0.136836 0.405491 -0.387584" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.12337 0.05 0.001" pos="-0.0164525 -0.35058 0.776866" quat="0.701415 0.345526 -0.570286 0.251798" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0830705 0.0330385 0.001" pos="0.0924813 -0.511495 0.735507" quat="0.544504 -0.208603 -0.0320469 -0.811771" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.103588 0.0320888 0.001" pos="-0.297337 -0.642465 0.826046" quat="0.729997 0.191427 -0.256937 -0.603691" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0935839 0.039474 0.001" pos="-0.2781 -0.651358 0.859109" quat="0.175619 0.145963 -0.165048 0.959485" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.120846 0.0367341 0.001" pos="-0.16474 -0.407579 0.61419" quat="0.236663 0.114298 -0.0263494 -0.964485" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0590782 0.0198945 0.001" pos="0.149736 -0.212027 0.483104" quat="0.772574 -0.106729 0.51312 0.358394" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0639905 0.0284021 0.001" pos="-0.387382 -0.527226 0.717022" quat="0.281735 0.292104 -0.151467 -0.901309" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.110173 0.0485579 0.001" pos="0.32687 -0.629443 0.572056" quat="0.936934 -0.0982165 0.217944 0.254968" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0609515 0.0272293 0.001" pos="0.14758 -0.266657 0.599896" quat="0.892261 0.043975 -0.420442 0.158637" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.109961 0.0410892 0.001" pos="-0.122024 -0.792923 0.819054" quat="0.857519 0.00122237 0.014881 -0.514235" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.046063 0.0192319 0.001" pos="0.121157 -0.34511 0.67694" quat="0.643945 0.240184 0.0339889 0.725597" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.124034 0.0448973 0.001" pos="-0.290009 -0.7277 0.640479" quat="0.216811 0.373338 -0.175032 -0.884859" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.105314 0.0374488 0.001" pos="0.0607535 -0.210287 0.604946" quat="0.853764 0.306292 0.200868 0.370033" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.061232 0.0239051 0.001" pos="0.113711 -0.340865 0.708631" quat="0.597042 0.158966 -0.27476 0.736735" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0481041 0.0185784 0.001" pos="0.142462 -0.763528 0.524467" quat="0.468362 0.55847 0.155649 -0.666725" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0658251 0.0241932 0.001" pos="0.171348 -0.365865 0.684851" quat="0.87325 0.292675 0.101103 0.376237" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.076313 0.025224 0.001" pos="-0.341934 -0.406787 0.845784" quat="0.475165 0.248936 0.324793 0.778947" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0834793 0.0262676 0.001" pos="0.304348 -0.657824 0.571721" quat="0.933411 -0.128576 0.283799 0.177961" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0913815 0.0341827 0.001" pos="0.25307 -0.756448 0.682477" quat="0.740538 -0.278422 -0.316677 -0.52326" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0816733 0.0341219 0.001" pos="0.185646 -0.478199 0.66329" quat="0.753028 -0.496596 0.215791 -0.373864" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.055128 0.0244616 0.001" pos="-0.323785 -0.461007 0.809117" quat="0.49875 0.43764 -0.384632 0.641699" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.044174 0.0186722 0.001" pos="-0.0887672 -0.309041 0.619676" quat="0.0670924 -0.223672 -0.100447 0.967151" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0976625 0.0419758 0.001" pos="0.0149478 -0.252265 0.71891" quat="0.763679 0.256532 -0.434587 0.402642" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.107362 0.045969 0.001" pos="-0.391751 -0.373205 0.829666" quat="0.596689 0.219253 -0.143553 0.758474" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0401067 0.015 0.001" pos="-0.361687 -0.495979 0.838518" quat="0.0550233 0.100286 -0.0858133 -0.989723" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0804758 0.0300272 0.001" pos="-0.0919301 -0.634729 0.781881" quat="0.838533 0.489457 -0.129963 0.201006" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0720325 0.0300944 0.001" pos="-0.245974 -0.567663 0.829367" quat="0.854968 0.166037 -0.406971 -0.275384" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.118375 0.0377641 0.001" pos="0.232058 -0.794327 0.672191" quat="0.719954 -0.257359 -0.164271 -0.623255" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.117056 0.05 0.001" pos="0.0667192 -0.212322 0.679214" quat="0.908093 0.039209 -0.224464 0.35135" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0533326 0.0173895 0.001" pos="-0.350082 -0.44719 0.817888" quat="0.311672 0.110924 0.45471 0.826919" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.10581 0.0388583 0.001" pos="0.309387 -0.596174 0.617975" quat="0.860339 0.326918 0.176335 0.349067" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0512367 0.0160001 0.001" pos="-0.266018 -0.721145 0.759223" quat="0.597382 -0.195062 0.218593 -0.746527" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0770192 0.0317923 0.001" pos="0.135893 -0.326504 0.688389" quat="0.887809 0.274218 0.0303771 0.368343" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0646075 0.0261142 0.001" pos="-0.380608 -0.497104 0.783806" quat="0.175934 -0.0752503 0.129991 0.972876" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.105369 0.0471555 0.001" pos="0.256801 -0.253897 0.531189" quat="0.979481 0.177069 0.0592733 -0.0758356" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0794118 0.0260969 0.001" pos="0.172095 -0.720018 0.677333" quat="0.587483 -0.381976 -0.285096 -0.653971" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0908217 0.0321666 0.001" pos="-0.382503 -0.42355 0.682656" quat="0.248914 -0.376596 -0.14915 0.879757" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0495632 0.0172333 0.001" pos="0.10572 -0.811798 0.578041" quat="0.360249 0.21234 -0.390486 -0.820154" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0615588 0.0226935 0.001" pos="0.0560727 -0.309753 0.670196" quat="0.613579 -0.225435 -0.126655 0.746096" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0844258 0.0357255 0.001" pos="-0.00628749 -0.330827 0.651406" quat="0.324879 -0.0847251 -0.0198612 0.941743" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0912101 0.0398775 0.001" pos="-0.0456003 -0.275868 0.548675" quat="0.481503 -0.281274 0.0941515 0.824727" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0866604 0.0298082 0.001" pos="0.0487096 -0.424601 0.763217" quat="-0.0414031 0.386946 0.102586 0.915442" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0729347 0.0243545 0.001" pos="-0.0079652 -0.363914 0.70198" quat="0.500026 -0.524087 -0.368904 -0.582424" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0836923 0.0278979 0.001" pos="0.299645 -0.615109 0.61762" quat="0.889604 -0.249277 -0.0393261 0.380682" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0777258 0.0301698 0.001" pos="-0.394193 -0.393912 0.747893" quat="0.545588 -0.0395273 0.0851491 0.832779" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0927326 0.0283998 0.001" pos="0.150544 -0.209117 0.608491" quat="0.72143 0.485458 -0.137585 0.474278" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0607312 0.0266514 0.001" pos="-0.239897 -0.711878 0.779774" quat="0.307277 0.0061935 -0.0351589 -0.95095" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.108282 0.0408676 0.001" pos="0.173145 -0.210727 0.44049" quat="0.871443 0.152439 0.461334 0.067229" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0712132 0.0303576 0.001" pos="-0.290771 -0.569659 0.756052" quat="0.515364 0.227516 -0.437896 -0.70063" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.100883 0.0302693 0.001" pos="-0.224213 -0.595894 0.885716" quat="0.497155 0.256312 -0.127205 0.819121" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0868851 0.0268659 0.001" pos="0.125361 -0.196126 0.610623" quat="0.736433 0.306491 -0.261981 0.543227" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.102052 0.03084 0.001" pos="-0.0330768 -0.433075 0.709591" quat="0.233342 -0.0940015 -0.277849 -0.9271" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0545892 0.0180313 0.001" pos="-0.278766 -0.518174 0.867392" quat="0.776206 0.372662 -0.428462 0.273948" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.124558 0.05 0.001" pos="-0.302985 -0.460037 0.864719" quat="0.266584 0.605603 -0.169771 0.730312" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0960803 0.0399739 0.001" pos="-0.376576 -0.44983 0.764818" quat="0.281471 -0.0730771 -0.202637 0.935079" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0539733 0.0178646 0.001" pos="-0.280846 -0.636559 0.796697" quat="0.351935 0.341296 0.0600352 0.869514" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0707801 0.0235167 0.001" pos="-0.286658 -0.562619 0.887489" quat="0.785025 0.0909262 -0.344909 -0.506464" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0731277 0.0228462 0.001" pos="0.0123391 -0.257201 0.618191" quat="0.818541 0.0690081 0.0828523 0.564237" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0568266 0.0208556 0.001" pos="-0.0726771 -0.396608 0.684107" quat="0.538982 -0.161604 -0.326092 -0.759636" material="leaf"/>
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
    <geom name="spare_186" type="sphere" size="0.001" pos="236 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_187" type="sphere" size="0.001" pos="237 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_188" type="sphere" size="0.001" pos="238 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_189" type="sphere" size="0.001" pos="239 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_190" type="sphere" size="0.001" pos="240 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_191" type="sphere" size="0.001" pos="241 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="0.0425678 -0.332738 0.511689" quat="0.999975 -0.00652553 0.00265861 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0191875 0.0191875 0.0290789" pos="0 0 -0.00158701" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0179123 0.0179123 0.0285789" pos="0 0 0.00208703" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0286659 -0.000381334 0.00155285 0.0492483" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000381334 0.00155285 0.0492483 -0.00152534 0.00621138 0.0698307" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00152534 0.00621138 0.0698307 -0.00343201 0.0139756 0.0904131" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0439313 -0.0576012 0.476392" xyaxes="-0.999988 0.0049558 0 0.0006306 0.127243 0.991871" fovy="69.4"/>
  </worldbody>
</mujoco>
