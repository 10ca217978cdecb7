<mujoco model="hard-v2-193">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.32479" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.32479 -0.0456873 -0.463316 0.504499" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0456873 -0.463316 0.504499 -0.123837 -0.448876 0.612112" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.123837 -0.448876 0.612112 -0.200985 -0.459208 0.681798" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.123837 -0.448876 0.612112 -0.193542 -0.393471 0.665779" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.0456873 -0.463316 0.504499 -0.0585795 -0.361132 0.599456" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.0585795 -0.361132 0.599456 -0.0973143 -0.322234 0.675851" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0585795 -0.361132 0.599456 -0.0485548 -0.319794 0.68571" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.0585795 -0.361132 0.599456 -0.0435551 -0.27235 0.628137" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.32479 -0.0443714 -0.624816 0.47988" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="-0.0443714 -0.624816 0.47988 -0.100118 -0.626332 0.606381" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.006" fromto="-0.100118 -0.626332 0.606381 -0.118948 -0.649668 0.689447" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.006" fromto="-0.100118 -0.626332 0.606381 -0.144628 -0.681964 0.679052" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="-0.0443714 -0.624816 0.47988 -0.136373 -0.708509 0.514184" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="-0.136373 -0.708509 0.514184 -0.177641 -0.750952 0.569794" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="-0.136373 -0.708509 0.514184 -0.203473 -0.727664 0.569543" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.012" fromto="0.01 -0.5 0.32479 0.0956818 -0.62567 0.574739" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.0956818 -0.62567 0.574739 0.22821 -0.64731 0.729506" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.22821 -0.64731 0.729506 0.359475 -0.662417 0.81754" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.22821 -0.64731 0.729506 0.333232 -0.615246 0.815602" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.22821 -0.64731 0.729506 0.362183 -0.689633 0.810132" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.0956818 -0.62567 0.574739 0.247557 -0.709952 0.715516" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.247557 -0.709952 0.715516 0.344512 -0.798106 0.778421" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.247557 -0.709952 0.715516 0.318707 -0.802174 0.818059" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.247557 -0.709952 0.715516 0.371444 -0.722341 0.775378" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.0956818 -0.62567 0.574739 0.204708 -0.611937 0.721442" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.204708 -0.611937 0.721442 0.32691 -0.596459 0.789971" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.204708 -0.611937 0.721442 0.224896 -0.59535 0.846164" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.204708 -0.611937 0.721442 0.306483 -0.655181 0.813338" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.32479 0.0681256 -0.473438 0.508424" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="0.0681256 -0.473438 0.508424 0.0565492 -0.483098 0.628099" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.0565492 -0.483098 0.628099 0.0627196 -0.437079 0.703552" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.0565492 -0.483098 0.628099 0.0899687 -0.500589 0.715404" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="0.0681256 -0.473438 0.508424 0.0909624 -0.385062 0.597641" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.0909624 -0.385062 0.597641 0.0623789 -0.303773 0.645831" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.0909624 -0.385062 0.597641 0.0955771 -0.295566 0.642291" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="0.0681256 -0.473438 0.508424 0.154985 -0.432815 0.590416" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="0.154985 -0.432815 0.590416 0.171173 -0.411127 0.662075" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="0.154985 -0.432815 0.590416 0.190298 -0.421405 0.680733" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="0.154985 -0.432815 0.590416 0.221872 -0.398511 0.617988" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.003" fromto="0.0617001 -0.444683 0.691085 0.0109377 -0.377918 0.654516" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0866965 0.0262114 0.001" pos="0.216607 -0.692119 0.860269" quat="0.692052 -0.0339 -0.25317 -0.675144" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0551248 0.0178201 0.001" pos="-0.124367 -0.261556 0.653405" quat="0.401554 -0.381919 -0.328779 0.76472" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0610647 0.0210667 0.001" pos="0.372721 -0.77241 0.774725" quat="0.984802 -0.14866 0.0842072 0.03122" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0662801 0.0263002 0.001" pos="0.0640353 -0.417313 0.691797" quat="0.491012 0.500497 0.191756 0.68676" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0662215 0.021811 0.001" pos="0.237677 -0.668586 0.844852" quat="0.108807 -0.572789 0.189454 -0.790051" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0918282 0.0303701 0.001" pos="0.397203 -0.744055 0.842758" quat="0.951373 0.096998 -0.168549 0.238899" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0806624 0.0330777 0.001" pos="-0.186225 -0.797925 0.4864" quat="0.543057 0.120579 0.266363 -0.787147" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0439859 0.015 0.001" pos="0.252413 -0.766186 0.815462" quat="0.252256 -0.425436 -0.272377 -0.825337" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.124202 0.0417642 0.001" pos="0.365074 -0.8216 0.854332" quat="0.714106 -0.0209103 -0.202713 -0.669719" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.118281 0.0434373 0.001" pos="0.458464 -0.773517 0.721469" quat="0.974126 0.0793304 0.205108 0.0521127" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.113227 0.0390437 0.001" pos="-0.0843882 -0.794461 0.685296" quat="0.848722 -0.109801 0.0332661 -0.516245" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.101402 0.0383113 0.001" pos="-0.107879 -0.631071 0.765882" quat="0.607795 0.480082 -0.356797 0.522306" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0585919 0.023783 0.001" pos="0.40561 -0.606698 0.804026" quat="0.885986 -0.168765 0.0214619 0.431377" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0848496 0.0288013 0.001" pos="0.216011 -0.325053 0.685743" quat="0.792465 -0.0275168 -0.0527337 0.60701" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0880458 0.0373689 0.001" pos="0.0559341 -0.594704 0.737914" quat="0.525055 -0.249408 0.156236 -0.798563" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.111354 0.0335715 0.001" pos="0.153985 -0.295966 0.744654" quat="0.598699 0.613193 -0.303982 0.416111" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.1052 0.0440575 0.001" pos="-0.179691 -0.256925 0.623028" quat="0.260925 -0.260491 -0.221013 0.902893" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0810657 0.0328154 0.001" pos="0.309877 -0.574934 0.899615" quat="0.595326 0.155014 -0.601919 0.509166" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.041 0.0183876 0.001" pos="0.112446 -0.292065 0.640808" quat="0.827517 -0.429409 -0.243303 0.267632" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.110239 0.0388858 0.001" pos="0.304338 -0.47294 0.675872" quat="0.913224 0.348302 -0.0564611 -0.203764" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0710221 0.0250032 0.001" pos="0.367205 -0.607812 0.784483" quat="0.949081 -0.14809 0.0683107 0.269533" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.116461 0.0368122 0.001" pos="-0.260204 -0.628561 0.7118" quat="0.23257 0.0795636 -0.211968 0.94586" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.108345 0.0348162 0.001" pos="0.408957 -0.774423 0.8027" quat="0.836578 0.0268499 0.0544308 -0.544475" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0812496 0.0327102 0.001" pos="0.160509 -0.54474 0.672283" quat="0.95772 0.0564236 0.0705952 -0.273138" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0935485 0.0417371 0.001" pos="0.399068 -0.611343 0.75405" quat="0.869879 0.356598 0.245749 0.236127" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0556932 0.0186441 0.001" pos="0.390847 -0.660657 0.788022" quat="0.790315 -0.314384 -0.329052 0.410232" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.102932 0.0393973 0.001" pos="0.441315 -0.784573 0.718467" quat="0.953237 0.17837 0.24357 -0.0140555" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.122548 0.0457978 0.001" pos="-0.253096 -0.331705 0.564787" quat="0.269887 -0.397646 -0.0767712 0.873582" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.055045 0.0216673 0.001" pos="0.321614 -0.60806 0.861657" quat="0.758878 0.207248 -0.323855 0.525615" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.116895 0.0392901 0.001" pos="-0.168162 -0.535703 0.715182" quat="0.313747 0.434811 0.373454 0.756991" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0432972 0.015 0.001" pos="-0.233289 -0.390354 0.626555" quat="0.00880675 -0.316318 -0.206898 0.925775" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.12129 0.0381305 0.001" pos="0.387093 -0.586909 0.706337" quat="0.823455 0.44006 0.338191 0.11788" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0755771 0.027484 0.001" pos="0.231858 -0.316787 0.583288" quat="0.70728 -0.265187 0.0162032 0.655109" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.100111 0.038384 0.001" pos="0.281382 -0.902966 0.787709" quat="0.603519 -0.0012522 0.1571 -0.781718" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.060121 0.0244662 0.001" pos="-0.104233 -0.248653 0.647415" quat="0.299968 0.160528 -0.0500809 0.939011" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0518466 0.0156927 0.001" pos="0.147777 -0.471607 0.670563" quat="0.501232 -0.356864 -0.0393275 -0.787317" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0480078 0.0193995 0.001" pos="0.0565605 -0.296958 0.582027" quat="0.577005 -0.14449 0.412483 0.689961" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0826474 0.0282169 0.001" pos="0.245745 -0.650985 0.843191" quat="-0.209537 -0.649328 0.230805 -0.693683" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0547301 0.0179691 0.001" pos="-0.207245 -0.521181 0.659624" quat="0.560771 -0.00529061 0.0648131 -0.825413" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0835936 0.0268694 0.001" pos="-0.114838 -0.40946 0.702517" quat="0.569403 0.0345398 -0.570255 -0.591098" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0600422 0.0205435 0.001" pos="0.366587 -0.726382 0.755908" quat="0.858377 0.469385 0.0502324 0.200855" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.113262 0.0369092 0.001" pos="0.430511 -0.770249 0.781741" quat="0.995306 -0.0606888 0.0543849 0.0522001" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0777238 0.0310909 0.001" pos="0.175464 -0.277842 0.680012" quat="0.724306 0.638491 -0.0838638 0.246326" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0557578 0.0191126 0.001" pos="-0.0486261 -0.250469 0.671546" quat="0.64468 -0.289629 -0.154871 0.690303" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0443647 0.0155683 0.001" pos="0.0346295 -0.473735 0.715431" quat="0.117156 0.382585 0.141243 0.905513" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0832666 0.0321629 0.001" pos="-0.104866 -0.765179 0.658436" quat="0.517796 -0.630118 0.479533 -0.323862" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.120296 0.0412808 0.001" pos="-0.220818 -0.340534 0.627073" quat="0.442096 0.136758 0.283053 0.840077" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.105646 0.036683 0.001" pos="0.338633 -0.889132 0.708069" quat="0.722674 0.102103 0.263095 -0.630951" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.104819 0.0339655 0.001" pos="0.456015 -0.75428 0.78011" quat="0.970132 0.155382 0.022355 0.184936" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0487504 0.0218969 0.001" pos="0.376571 -0.657994 0.803456" quat="0.934916 -0.00745221 0.074658 -0.346848" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0613936 0.021909 0.001" pos="-0.159944 -0.713463 0.609441" quat="0.403002 0.322887 -0.0908953 -0.851511" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0642419 0.0283052 0.001" pos="0.354119 -0.728692 0.779087" quat="0.810684 0.232418 -0.0566163 -0.534386" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0477602 0.0195958 0.001" pos="0.318043 -0.585648 0.868819" quat="0.574577 0.221015 -0.505261 0.604752" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0857873 0.0350011 0.001" pos="0.191246 -0.325907 0.660062" quat="0.741919 0.11958 0.0374094 0.658679" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0866967 0.0343978 0.001" pos="0.247907 -0.501298 0.677027" quat="0.84996 -0.305333 0.0757007 -0.422621" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0670353 0.022089 0.001" pos="-0.184163 -0.509539 0.744356" quat="0.705962 -0.322717 -0.282437 -0.56365" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.115397 0.0422111 0.001" pos="-0.118799 -0.854413 0.536591" quat="0.784611 0.177835 -0.104863 -0.584606" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.115284 0.0470955 0.001" pos="0.134225 -0.288164 0.762253" quat="0.805937 -0.013339 -0.588908 0.0589495" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.118752 0.0430167 0.001" pos="0.349124 -0.70786 0.942909" quat="0.571205 -0.367465 -0.444995 -0.583673" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0538357 0.01894 0.001" pos="0.222095 -0.365492 0.654147" quat="0.800558 0.478523 0.23534 0.273382" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0509629 0.0228995 0.001" pos="0.230117 -0.375267 0.679167" quat="0.66759 0.341784 -0.443326 0.490887" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.123799 0.0415537 0.001" pos="0.302192 -0.781431 0.705534" quat="0.776623 0.237037 0.016166 -0.583445" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0541788 0.0195636 0.001" pos="0.321395 -0.818805 0.832237" quat="0.522078 -0.372322 -0.358431 -0.678482" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0848197 0.0297262 0.001" pos="0.405067 -0.702016 0.726347" quat="0.833071 0.402028 0.276053 -0.261077" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0467308 0.0173769 0.001" pos="-0.149287 -0.593934 0.651752" quat="0.25287 0.293664 0.371508 0.843682" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.052564 0.0160232 0.001" pos="0.206546 -0.356864 0.679716" quat="0.782415 -0.142316 -0.137619 0.590452" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0589262 0.0178824 0.001" pos="-0.115799 -0.35192 0.681505" quat="0.150419 -0.23589 -0.248388 -0.92738" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0548149 0.0173291 0.001" pos="0.13366 -0.397079 0.707035" quat="0.184793 0.310552 0.0444827 0.931359" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.111594 0.0473806 0.001" pos="-0.208764 -0.599969 0.738626" quat="0.281822 0.358962 0.0721732 0.886856" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.104877 0.0466648 0.001" pos="0.106418 -0.278222 0.754358" quat="0.826575 0.0214539 -0.543922 0.143048" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.107461 0.046322 0.001" pos="0.0664508 -0.273504 0.630701" quat="0.607608 0.778092 0.079546 0.138052" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0568799 0.0242205 0.001" pos="0.148426 -0.363347 0.658097" quat="0.570345 0.0820441 -0.161546 0.801173" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0402697 0.0153797 0.001" pos="0.292625 -0.810384 0.786754" quat="0.48267 -0.314838 -0.028692 -0.816752" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0701939 0.0221118 0.001" pos="0.249878 -0.695575 0.847414" quat="0.501973 -0.301705 -0.2502 -0.770972" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0677975 0.0216452 0.001" pos="0.389668 -0.757636 0.77515" quat="0.789825 0.258401 0.0681001 -0.552058" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0478286 0.0160419 0.001" pos="0.365956 -0.69024 0.743446" quat="0.628765 -0.678199 0.33154 0.186497" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0558031 0.0230577 0.001" pos="0.255764 -0.551222 0.765534" quat="0.901613 0.00137561 -0.0182277 0.432157" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0603982 0.0261109 0.001" pos="0.347222 -0.656794 0.785465" quat="0.814554 0.152923 -0.189417 0.526534" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0903052 0.0319661 0.001" pos="0.443843 -0.766866 0.76272" quat="0.76165 -0.625719 -0.0370854 0.164285" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0814267 0.0345211 0.001" pos="-0.0189243 -0.409227 0.658351" quat="0.308817 -0.0393408 -0.162667 0.936282" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0480134 0.015 0.001" pos="0.3894 -0.674882 0.746001" quat="0.90106 -0.0352657 0.151322 0.404905" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.115284 0.0431141 0.001" pos="0.0565259 -0.240094 0.70506" quat="0.919884 -0.194684 -0.334427 0.0637972" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.100147 0.0316491 0.001" pos="-0.136193 -0.251721 0.674248" quat="0.344152 0.101041 0.183387 0.91527" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0660304 0.0209152 0.001" pos="0.212931 -0.672624 0.852127" quat="0.653663 0.160277 -0.452905 -0.584734" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.112232 0.0446783 0.001" pos="-0.0155373 -0.23702 0.57059" quat="0.298121 -0.323924 0.0163901 0.897735" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.117064 0.05 0.001" pos="0.425963 -0.5969 0.759574" quat="0.909892 0.225559 0.191617 0.290692" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0526306 0.0180028 0.001" pos="0.248623 -0.536941 0.825596" quat="0.82608 0.148045 0.0646182 0.539906" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.109408 0.0465829 0.001" pos="-0.245128 -0.348923 0.680382" quat="0.494569 -0.11763 -0.297839 0.807995" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.115213 0.0347074 0.001" pos="0.219374 -0.474203 0.798084" quat="0.718381 0.0353315 -0.0401902 0.693588" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.124184 0.0467664 0.001" pos="0.204694 -0.427107 0.709941" quat="0.964008 -0.00718757 -0.0282979 0.264265" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0679536 0.0268823 0.001" pos="-0.198232 -0.775009 0.490122" quat="0.455502 -0.0420802 0.62018 -0.637278" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0570092 0.0197176 0.001" pos="0.365548 -0.556109 0.790229" quat="0.736371 -0.426782 -0.0628308 0.521217" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0569278 0.0207395 0.001" pos="0.174412 -0.547742 0.854456" quat="0.389257 0.102881 -0.115029 0.908109" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.122116 0.0434981 0.001" pos="0.452291 -0.802125 0.698572" quat="0.82229 -0.344457 0.415846 -0.179613" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0906073 0.0321451 0.001" pos="0.11609 -0.247067 0.557054" quat="0.753961 -0.186286 0.324268 0.540083" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0654043 0.0283444 0.001" pos="0.243654 -0.370091 0.655855" quat="0.806401 -0.468735 -0.12572 0.337933" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0766366 0.0293111 0.001" pos="-0.228429 -0.815043 0.55774" quat="0.603178 -0.00202296 0.109422 -0.790063" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.103517 0.0425815 0.001" pos="-0.123041 -0.750783 0.670677" quat="0.814877 0.213686 -0.526834 0.112956" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0469182 0.0178079 0.001" pos="0.386273 -0.702734 0.78358" quat="0.815 -0.368677 0.376562 -0.240943" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.114669 0.0414551 0.001" pos="0.241545 -0.850704 0.70125" quat="0.62924 -0.117965 0.289834 -0.711433" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0491367 0.019783 0.001" pos="0.059467 -0.495881 0.722598" quat="0.687254 -0.149317 -0.452198 -0.548546" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.054401 0.0211849 0.001" pos="0.114469 -0.489782 0.688113" quat="0.841057 -0.441632 -0.155645 -0.27085" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.122472 0.0467923 0.001" pos="0.331519 -0.806377 0.903057" quat="0.590349 -0.405821 -0.499322 -0.487315" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0526113 0.0157924 0.001" pos="0.036241 -0.268241 0.640349" quat="0.251067 -0.0172266 -0.0911824 0.963511" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0658983 0.0212216 0.001" pos="0.359314 -0.523513 0.776801" quat="0.778242 -0.307591 -0.107574 0.536801" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0831637 0.0334856 0.001" pos="0.0210297 -0.325357 0.723371" quat="-0.0221946 -0.51263 0.106516 -0.851688" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0637583 0.0219715 0.001" pos="0.152876 -0.602616 0.873089" quat="-0.0390751 -0.219393 0.346761 -0.911096" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.121275 0.039417 0.001" pos="0.230164 -0.895924 0.830618" quat="0.43892 -0.155982 0.0710389 -0.882028" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.070863 0.0315396 0.001" pos="0.343013 -0.651588 0.870534" quat="0.76043 0.0315001 -0.603785 0.237061" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.12069 0.05 0.001" pos="-0.018607 -0.208031 0.516944" quat="0.76967 -0.0961089 0.453471 0.439016" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0653361 0.0232456 0.001" pos="0.332605 -0.68873 0.70625" quat="0.90562 0.132808 0.334157 -0.224842" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0907273 0.0388341 0.001" pos="-0.263336 -0.537797 0.648415" quat="0.408916 0.194742 -0.0381288 -0.890736" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0462959 0.0171861 0.001" pos="0.339663 -0.836581 0.775146" quat="0.817921 0.244731 0.179629 -0.488719" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0410772 0.015 0.001" pos="0.300143 -0.838244 0.781387" quat="0.579027 0.337776 -0.145709 -0.727601" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0768278 0.0297806 0.001" pos="-0.277945 -0.73629 0.517068" quat="0.0399991 0.29715 -0.0341537 -0.953381" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.088231 0.0303846 0.001" pos="0.384974 -0.860008 0.764017" quat="0.905935 0.0157375 0.283471 -0.314132" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.10861 0.0382405 0.001" pos="-0.054472 -0.274467 0.618143" quat="0.0582692 -0.154746 -0.432217 0.88648" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0888404 0.0304321 0.001" pos="-0.2263 -0.631836 0.719048" quat="0.318192 0.0741399 -0.406428 0.853272" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.080556 0.0299157 0.001" pos="-0.102724 -0.664181 0.758279" quat="0.817341 0.158404 -0.525346 0.175707" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0722182 0.0236535 0.001" pos="0.174267 -0.49984 0.699067" quat="0.992251 -0.10921 0.059135 0.00385648" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0543457 0.0171031 0.001" pos="0.331611 -0.639707 0.866111" quat="0.577646 0.397686 -0.448666 0.553959" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.072074 0.0267817 0.001" pos="0.173302 -0.28488 0.62538" quat="0.974521 -0.0648472 0.0101193 0.214477" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0520325 0.021866 0.001" pos="-0.0930799 -0.378009 0.704065" quat="0.401302 -0.539687 0.0759543 -0.736156" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0795039 0.0321849 0.001" pos="0.365366 -0.648611 0.71407" quat="0.901318 -0.0501618 0.151415 0.402721" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0802603 0.0290829 0.001" pos="0.389498 -0.656138 0.833622" quat="0.798933 0.108804 -0.351329 0.475852" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0839126 0.0326336 0.001" pos="0.265126 -0.541207 0.795789" quat="0.683297 -0.0976992 -0.330252 0.643812" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0750425 0.0316673 0.001" pos="0.392421 -0.566821 0.76807" quat="0.856479 0.308409 0.372877 0.179695" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0515446 0.0190571 0.001" pos="0.414471 -0.659833 0.782335" quat="0.882449 -0.344784 0.11711 0.297812" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.122128 0.0369465 0.001" pos="-0.263656 -0.359901 0.62508" quat="0.382505 -0.0851816 0.0577186 0.918206" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.117623 0.049014 0.001" pos="-0.160092 -0.342967 0.783361" quat="0.776797 0.144504 -0.508909 0.341637" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.1183 0.05 0.001" pos="0.440154 -0.735732 0.837463" quat="0.921355 0.192832 -0.203207 0.269494" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0842816 0.0260942 0.001" pos="-0.241448 -0.549231 0.671057" quat="0.540305 -0.0655136 0.198932 -0.814988" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.117339 0.0393581 0.001" pos="0.417368 -0.606466 0.783879" quat="0.858564 -0.0895968 -0.128675 0.488143" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.07748 0.0320858 0.001" pos="0.401781 -0.770115 0.818443" quat="0.963213 -0.227503 -0.0762236 0.121049" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0930791 0.0345693 0.001" pos="-0.122478 -0.748879 0.59652" quat="0.687564 -0.0570364 0.309276 -0.654485" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0747053 0.0292485 0.001" pos="0.328225 -0.552128 0.866776" quat="0.698177 0.172433 -0.502576 0.479826" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0503015 0.0207848 0.001" pos="-0.0563199 -0.26539 0.653573" quat="0.615369 -0.281925 -0.174118 0.715208" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0811942 0.0263738 0.001" pos="-0.22497 -0.541347 0.649562" quat="0.499524 0.163097 -0.119022 -0.842442" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.11046 0.0415755 0.001" pos="-0.0489004 -0.230214 0.746188" quat="0.223694 0.65472 0.00982112 0.721946" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0828589 -0.315798 0.3" quat="0.973469 0 0 -0.228819" material="board"/>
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
    <body name="avocado" pos="0.0271411 -0.355798 0.570994" quat="0.991065 0.132874 0.0115915 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0184704 0.0184704 0.0247481" pos="0 0 -0.00111733" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0174458 0.0174458 0.0243961" pos="0 0 0.00146936" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0238654 -0.00202068 6.7634e-05 0.0445781" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00202068 6.7634e-05 0.0445781 -0.00808273 0.000270536 0.0652908" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00808273 0.000270536 0.0652908 -0.0181861 0.000608706 0.0860035" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.00378626 0.0328178 0.578271" xyaxes="-0.990773 -0.135534 0 0.00780766 -0.0570749 0.998339" fovy="69.4"/>
  </worldbody>
</mujoco>
