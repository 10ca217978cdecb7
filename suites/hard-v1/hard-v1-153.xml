<mujoco model="hard-v1-153">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.364852" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.364852 0.0751487 -0.538106 0.536905" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0751487 -0.538106 0.536905 0.16921 -0.571773 0.60384" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.16921 -0.571773 0.60384 0.236556 -0.551378 0.644365" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.16921 -0.571773 0.60384 0.2425 -0.602809 0.615231" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.0751487 -0.538106 0.536905 0.121338 -0.616128 0.648838" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="0.121338 -0.616128 0.648838 0.178754 -0.664584 0.695512" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.121338 -0.616128 0.648838 0.203944 -0.658705 0.714625" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.364852 -0.0286964 -0.365894 0.630198" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0286964 -0.365894 0.630198 -0.0075515 -0.300725 0.826679" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.0075515 -0.300725 0.826679 -0.00913721 -0.301743 0.848456" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.0075515 -0.300725 0.826679 -0.0103266 -0.293585 0.83793" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.0075515 -0.300725 0.826679 -0.0111618 -0.294459 0.839061" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.0286964 -0.365894 0.630198 -0.138706 -0.260389 0.750556" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.0286964 -0.365894 0.630198 -0.0231233 -0.310395 0.854414" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.012" fromto="0.01 -0.5 0.364852 -0.101492 -0.638559 0.62227" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00848528" fromto="-0.101492 -0.638559 0.62227 -0.140461 -0.779121 0.748683" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.006" fromto="-0.140461 -0.779121 0.748683 -0.206963 -0.847683 0.829471" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="-0.140461 -0.779121 0.748683 -0.219446 -0.853574 0.817015" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00848528" fromto="-0.101492 -0.638559 0.62227 -0.280444 -0.663653 0.78677" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.280444 -0.663653 0.78677 -0.349226 -0.61863 0.913431" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.280444 -0.663653 0.78677 -0.316241 -0.68905 0.909174" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.280444 -0.663653 0.78677 -0.436002 -0.687568 0.831635" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.003" fromto="-0.0075515 -0.300725 0.826679 0.00108282 -0.381843 0.697029" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.117821 0.039456 0.001" pos="-0.168069 -0.146975 0.687975" quat="0.4683 -0.412505 -0.168929 0.762887" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0997766 0.040852 0.001" pos="-0.204544 -0.344144 0.752319" quat="0.281316 -0.098743 -0.181832 -0.937042" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0558475 0.0205189 0.001" pos="0.298116 -0.561938 0.599238" quat="0.878073 -0.348552 -0.00160476 0.327866" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.107765 0.0376446 0.001" pos="0.236923 -0.448505 0.59342" quat="0.772997 -0.220295 -0.0136169 0.594778" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.114292 0.0464656 0.001" pos="0.133051 -0.736421 0.792812" quat="0.352012 -0.446481 -0.0260406 -0.822231" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0719933 0.0271875 0.001" pos="-0.467029 -0.693874 0.912663" quat="-0.0517711 -0.564793 0.138586 -0.811863" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0475855 0.0156232 0.001" pos="-0.372642 -0.668035 0.900873" quat="0.1526 -0.0101586 -0.212711 0.965072" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0865533 0.0365793 0.001" pos="-0.150965 -0.312254 0.828599" quat="0.433883 -0.445762 -0.259513 -0.738711" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0472487 0.015 0.001" pos="0.00103917 -0.361255 0.877625" quat="0.790241 -0.266001 -0.112906 -0.540385" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.105358 0.0393678 0.001" pos="0.158869 -0.782206 0.679526" quat="0.593806 0.254534 -0.2035 -0.73566" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.109172 0.0422001 0.001" pos="0.0107697 -0.360956 0.940081" quat="0.70256 -0.302254 -0.353853 -0.538368" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.071925 0.031984 0.001" pos="0.280474 -0.563886 0.666029" quat="0.867952 0.314477 -0.257056 0.285805" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0408236 0.0179255 0.001" pos="-0.0465004 -0.275441 0.789341" quat="0.548247 0.0695502 0.0825797 0.829318" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0652233 0.0236488 0.001" pos="0.221092 -0.733113 0.690024" quat="0.74783 -0.218236 0.355703 -0.516331" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0906517 0.0337537 0.001" pos="-0.271151 -0.77241 0.821989" quat="0.18631 0.187563 0.291717 0.919244" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0506118 0.017676 0.001" pos="-0.183456 -0.882843 0.775477" quat="0.604862 0.345629 -0.113762 -0.708337" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.106596 0.0459817 0.001" pos="-0.193953 -0.206082 0.663351" quat="0.309238 -0.333779 -0.0336437 0.889849" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.108275 0.0407271 0.001" pos="-0.431926 -0.675132 0.881889" quat="0.0369593 0.0018257 0.319463 0.946876" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0747414 0.0244116 0.001" pos="-0.165895 -0.827124 0.895702" quat="0.562194 -0.566602 -0.441713 -0.409621" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0751461 0.0310852 0.001" pos="-0.235282 -0.650936 0.914592" quat="0.93295 -0.0273011 -0.322366 0.157918" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.074162 0.0233688 0.001" pos="-0.146598 -0.873754 0.878562" quat="0.833132 -0.271884 -0.314025 -0.365182" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0683232 0.0234288 0.001" pos="-0.443193 -0.668609 0.754554" quat="0.150832 -0.409164 0.1493 0.887437" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0890147 0.0379775 0.001" pos="-0.295096 -0.886509 0.75368" quat="0.25002 0.271731 0.242756 -0.897063" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.113914 0.05 0.001" pos="0.18223 -0.625057 0.826006" quat="0.679913 0.167399 -0.649919 0.295467" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.114234 0.0490312 0.001" pos="0.174129 -0.774951 0.697909" quat="0.691173 -0.058718 0.0434371 -0.718989" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0732429 0.024693 0.001" pos="-0.142193 -0.285232 0.835158" quat="0.367412 -0.587581 -0.194514 -0.694206" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0653793 0.0247405 0.001" pos="-0.342992 -0.617216 0.920295" quat="0.511981 -0.201561 -0.578263 0.602379" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0550196 0.0186665 0.001" pos="-0.270845 -0.856021 0.802043" quat="0.0557947 0.201777 -0.0247751 -0.977527" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0573722 0.0197866 0.001" pos="-0.136345 -0.310334 0.645574" quat="0.211267 -0.146204 0.552275 0.793084" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0639411 0.0194444 0.001" pos="-0.195337 -0.307756 0.754414" quat="0.235126 -0.115058 0.0294662 -0.964681" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0660833 0.0274796 0.001" pos="-0.412579 -0.754268 0.840262" quat="0.590998 0.0280288 -0.269701 -0.759735" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0778191 0.0257074 0.001" pos="-0.284539 -0.556664 0.907676" quat="0.836029 0.202361 -0.080142 0.50367" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0936835 0.0364503 0.001" pos="-0.27031 -0.549836 0.911712" quat="0.853788 0.167872 -0.125495 0.476567" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.118406 0.0396676 0.001" pos="0.273103 -0.567882 0.783657" quat="0.871131 -0.0183241 -0.305088 0.384339" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.108319 0.0410038 0.001" pos="-0.200101 -0.295048 0.643928" quat="0.0891951 -0.206523 0.164313 0.960413" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.104932 0.0383695 0.001" pos="-0.206157 -0.291884 0.656101" quat="0.082811 -0.194081 0.221598 0.952034" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0683976 0.0265786 0.001" pos="-0.245681 -0.7373 0.844676" quat="0.787377 0.387141 -0.340404 -0.338059" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0473286 0.0212747 0.001" pos="0.274659 -0.521403 0.605191" quat="0.556453 -0.704287 0.00684621 0.440786" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0586807 0.02368 0.001" pos="0.223568 -0.485201 0.651158" quat="0.72201 -0.0962964 -0.24797 0.638701" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0515721 0.0188353 0.001" pos="-0.191085 -0.285499 0.72633" quat="0.0869938 0.104547 -0.185953 -0.9731" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.103719 0.0462936 0.001" pos="-0.207804 -0.861121 0.934921" quat="0.735109 0.0929707 -0.670259 0.041526" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0779979 0.0322638 0.001" pos="0.0290669 -0.375785 0.895023" quat="0.811834 -0.348604 -0.0700633 -0.463133" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0842836 0.0287941 0.001" pos="0.180392 -0.654742 0.7925" quat="0.721129 0.00374434 -0.690315 0.058514" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.102109 0.0362341 0.001" pos="-0.0686009 -0.402201 0.911142" quat="0.549817 -0.0594398 -0.359245 -0.751739" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.110262 0.0337033 0.001" pos="0.223424 -0.74465 0.634489" quat="0.828461 -0.0612866 0.312205 -0.460896" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0797465 0.0269868 0.001" pos="-0.239565 -0.637646 0.920083" quat="0.836706 0.365876 -0.203306 0.353164" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.100239 0.0308024 0.001" pos="0.229874 -0.445911 0.677993" quat="0.551428 0.455657 0.234836 0.658146" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.11116 0.0385053 0.001" pos="0.282579 -0.677588 0.708603" quat="0.756927 0.29309 -0.556984 -0.175865" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.083484 0.0273985 0.001" pos="-0.286645 -0.779978 0.908156" quat="0.784182 0.111177 -0.176389 -0.584454" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.102379 0.0424896 0.001" pos="0.212231 -0.597529 0.805197" quat="0.753511 0.166672 -0.484613 0.411815" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.104969 0.0442377 0.001" pos="-0.300002 -0.900514 0.741517" quat="0.260753 0.310276 0.129952 -0.904903" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0780589 0.0314824 0.001" pos="0.215094 -0.682267 0.616186" quat="0.692258 0.587447 0.124496 -0.400232" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0437462 0.015 0.001" pos="-0.170273 -0.881369 0.801825" quat="0.822111 0.0779332 -0.143403 -0.545432" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.108736 0.0353527 0.001" pos="0.158477 -0.676762 0.816937" quat="-0.0771979 -0.622988 0.27187 -0.729392" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0856983 0.0347326 0.001" pos="-0.218068 -0.939167 0.788883" quat="0.655985 0.120598 0.174034 -0.724467" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0614547 0.0184646 0.001" pos="-0.204571 -0.793014 0.851816" quat="0.178071 0.557283 0.0202955 0.810749" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0990897 0.0335754 0.001" pos="-0.00709344 -0.432189 0.813213" quat="0.708132 0.281723 -0.506096 -0.40379" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0970455 0.0368179 0.001" pos="0.204901 -0.462996 0.682574" quat="0.68423 0.142416 -0.221744 0.679983" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.121357 0.05 0.001" pos="0.195275 -0.78506 0.633821" quat="0.682859 0.30706 0.0335739 -0.662036" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.123885 0.05 0.001" pos="-0.148358 -0.142193 0.684951" quat="0.6536 0.107669 0.419322 0.620792" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.124991 0.05 0.001" pos="-0.145283 -0.335553 0.85326" quat="0.41872 -0.475351 -0.236086 -0.73687" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0491983 0.0221389 0.001" pos="-0.477184 -0.657423 0.792689" quat="0.157358 -0.393069 -0.248532 0.871187" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0538675 0.0218592 0.001" pos="-0.197689 -0.884091 0.756791" quat="0.496075 0.435372 -0.151986 -0.735705" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0675682 0.0241342 0.001" pos="-0.384608 -0.548823 0.890016" quat="0.488273 -0.192212 -0.0823112 0.847271" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.104155 0.0377816 0.001" pos="-0.21223 -0.710385 0.955355" quat="0.947859 0.144053 -0.276666 -0.0653295" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0673141 0.022545 0.001" pos="-0.199157 -0.300495 0.722632" quat="0.132921 0.0616769 -0.0970808 -0.98443" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.111388 0.0451062 0.001" pos="-0.164839 -0.95143 0.875463" quat="0.822414 -0.199155 -0.157906 -0.508958" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.065334 0.0203531 0.001" pos="-0.190737 -0.312218 0.73096" quat="0.19471 0.0278997 -0.280631 -0.939444" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0683091 0.0293638 0.001" pos="-0.348622 -0.751007 0.862314" quat="0.483152 0.0375086 0.0129913 -0.874636" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0671337 0.0242399 0.001" pos="-0.0867855 -0.385214 0.761804" quat="0.164776 -0.323391 0.381363 -0.850194" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.11582 0.0348991 0.001" pos="0.220321 -0.60275 0.793432" quat="0.734217 0.406459 -0.314374 0.443718" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.121122 0.0420951 0.001" pos="-0.0939764 -0.200216 0.874665" quat="0.431385 0.0282259 -0.212953 0.87622" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0544156 0.0189367 0.001" pos="-0.0901644 -0.348712 0.770462" quat="0.165141 -0.0948684 -0.535316 -0.8229" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.1189 0.05 0.001" pos="-0.283297 -0.876516 0.730131" quat="0.294251 0.192416 0.304652 -0.8852" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0599314 0.0265532 0.001" pos="0.203546 -0.704315 0.657541" quat="0.820766 0.120622 0.202409 -0.520407" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0502036 0.0198644 0.001" pos="0.261329 -0.572451 0.590558" quat="0.893126 0.313718 0.252899 -0.199874" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0547357 0.0194778 0.001" pos="0.20195 -0.681346 0.643379" quat="0.852431 0.212924 0.226848 -0.420196" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0486941 0.0165547 0.001" pos="-0.337719 -0.628936 0.858682" quat="0.336812 0.257922 0.295016 0.856154" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.114118 0.0371177 0.001" pos="0.0389547 -0.436228 0.788955" quat="0.863422 -0.0822232 -0.216593 -0.44814" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0901449 0.0278733 0.001" pos="-0.278864 -0.547867 0.837379" quat="0.726325 0.283111 0.158819 0.605869" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0920927 0.0357288 0.001" pos="0.0633035 -0.270336 0.784711" quat="0.927806 -0.227798 -0.11509 0.272099" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0898961 0.0301637 0.001" pos="-0.0110365 -0.194198 0.812632" quat="0.657845 -0.247841 -0.106835 0.703137" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.047539 0.0151223 0.001" pos="-0.147125 -0.231178 0.697583" quat="0.479668 -0.255348 0.12786 0.829679" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0559517 0.0236887 0.001" pos="0.184217 -0.695934 0.771713" quat="0.592487 -0.0997186 -0.58783 -0.54173" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.120573 0.0498401 0.001" pos="-0.0209251 -0.176796 0.845554" quat="0.685207 0.198292 0.199729 0.671774" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0606316 0.0238823 0.001" pos="0.195808 -0.624997 0.748654" quat="0.806681 0.210771 -0.427165 0.349816" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0808826 0.0328364 0.001" pos="-0.116998 -0.317187 0.775694" quat="0.088942 0.125302 0.0615296 0.986206" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.11538 0.0412069 0.001" pos="-0.3711 -0.742752 0.916434" quat="0.519666 -0.176217 -0.150878 -0.822272" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.083977 0.0264584 0.001" pos="-0.0907029 -0.233845 0.63763" quat="0.648389 -0.0157147 0.320014 0.690605" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0672223 0.0206756 0.001" pos="-0.272999 -0.835551 0.763183" quat="-0.0130647 0.226848 -0.0826474 -0.970329" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0541076 0.0173054 0.001" pos="-0.131524 -0.273596 0.816901" quat="0.714661 -0.177346 -0.618607 -0.274104" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0415722 0.0163578 0.001" pos="-0.460954 -0.665191 0.877211" quat="0.281345 0.447568 -0.0887691 0.844185" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.124617 0.0442349 0.001" pos="0.299732 -0.710038 0.628143" quat="0.902199 -0.188911 0.364902 -0.131134" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.122381 0.05 0.001" pos="-0.0619359 -0.192036 0.800046" quat="0.602502 0.0279756 0.0282127 0.797128" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0865686 0.035565 0.001" pos="-0.272737 -0.788399 0.855477" quat="0.27002 0.276544 -0.040366 0.921403" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.122535 0.05 0.001" pos="-0.395807 -0.804441 0.815535" quat="0.575251 0.0864619 -0.17203 -0.794995" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.111869 0.0423534 0.001" pos="-0.29888 -0.770184 0.831807" quat="0.276023 0.0734308 -0.299239 0.910426" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.113445 0.0432878 0.001" pos="-0.238788 -0.217844 0.682206" quat="0.277404 -0.182916 0.394112 0.856893" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.109407 0.0411529 0.001" pos="0.263558 -0.646453 0.508927" quat="0.792802 0.23178 0.405203 -0.391859" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0477817 0.0186603 0.001" pos="-0.176584 -0.865927 0.749159" quat="0.684281 -0.0421804 0.359298 -0.633155" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0604105 0.0227239 0.001" pos="0.251295 -0.612221 0.546609" quat="0.831912 -0.164885 0.527244 -0.0524383" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0538785 0.0231465 0.001" pos="-0.373829 -0.67907 0.864748" quat="0.295922 -0.106163 0.145762 -0.938037" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0929241 0.03274 0.001" pos="-0.158826 -0.942444 0.846855" quat="0.804422 0.272648 -0.258472 -0.460174" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.120337 0.05 0.001" pos="-0.442613 -0.761459 0.924335" quat="0.555793 -0.208125 -0.424044 -0.684079" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0646211 0.0268782 0.001" pos="-0.160577 -0.303201 0.8091" quat="0.293994 -0.490937 -0.012205 -0.819999" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0952669 0.0341849 0.001" pos="-0.278865 -0.833528 0.751225" quat="0.0890563 0.197143 0.099299 -0.971259" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.120145 0.05 0.001" pos="-0.0219431 -0.388258 0.935755" quat="0.622101 -0.270375 -0.27976 -0.679428" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.115644 0.0484359 0.001" pos="-0.105573 -0.342329 0.827127" quat="0.616298 -0.286041 -0.536304 -0.500735" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0800429 0.0347376 0.001" pos="-0.420546 -0.677623 0.915393" quat="0.314707 0.01947 -0.238175 -0.918615" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.10101 0.0418921 0.001" pos="0.114304 -0.705241 0.765605" quat="0.570897 -0.0430998 -0.640873 -0.511371" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.105849 0.0359704 0.001" pos="-0.0526765 -0.451501 0.755504" quat="0.583314 -0.23195 -0.118781 -0.769308" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0519474 0.0207162 0.001" pos="0.212829 -0.610006 0.65284" quat="0.931358 0.270475 0.210934 0.12216" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.101784 0.041456 0.001" pos="0.0728009 -0.274159 0.762697" quat="0.887837 -0.365238 -0.15138 0.235439" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.083068 0.026789 0.001" pos="-0.366704 -0.73509 0.873274" quat="0.460851 -0.376461 -0.124491 -0.793975" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0433886 0.015 0.001" pos="-0.0593622 -0.270017 0.835297" quat="0.427283 0.109523 0.149433 0.884931" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0719714 0.029567 0.001" pos="0.253429 -0.623149 0.71197" quat="0.9399 -0.214228 -0.150609 0.219115" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.110886 0.0407268 0.001" pos="-0.299097 -0.713702 0.9631" quat="0.656254 -0.414679 -0.191923 -0.600448" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.110331 0.0369352 0.001" pos="-0.144118 -0.366442 0.740775" quat="-0.0380375 -0.176544 0.574639 -0.798233" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0599419 0.0200053 0.001" pos="0.0498492 -0.305053 0.870623" quat="0.99216 0.0497885 -0.106929 0.041294" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0611603 0.0232297 0.001" pos="0.015599 -0.366449 0.888458" quat="0.835635 -0.236495 -0.132236 -0.477805" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.057805 0.0228372 0.001" pos="-0.387698 -0.641839 0.863856" quat="0.47341 0.220481 -0.479558 0.705191" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.084955 0.0269996 0.001" pos="0.218685 -0.700639 0.626808" quat="0.821304 0.310344 0.175423 -0.44539" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.095283 0.0391061 0.001" pos="0.295759 -0.590473 0.701321" quat="0.854114 0.264148 -0.416299 0.165562" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0517783 0.0159399 0.001" pos="-0.174509 -0.895341 0.815779" quat="0.787026 0.274399 -0.304763 -0.460885" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.107033 0.047887 0.001" pos="-0.448672 -0.798171 0.820662" quat="0.473323 0.329255 -0.449903 -0.682015" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0591622 0.020741 0.001" pos="-0.240799 -0.664289 0.895974" quat="0.945697 0.0598408 -0.299072 0.112392" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.102852 0.04273 0.001" pos="-0.375953 -0.593947 0.944938" quat="0.368304 0.333195 0.318466 0.807411" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.10513 0.0436359 0.001" pos="-0.489541 -0.637503 0.926811" quat="0.317897 0.419648 -0.138851 0.838783" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0750509 0.0295792 0.001" pos="-0.0965924 -0.273787 0.798697" quat="0.291388 0.128058 0.194217 0.927887" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.106132 0.0459344 0.001" pos="0.299152 -0.592081 0.51378" quat="0.860257 0.209203 0.457255 -0.0843184" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0850125 0.0380973 0.001" pos="-0.301452 -0.605025 0.96136" quat="0.696659 0.297665 -0.0988222 0.64521" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0534171 0.016373 0.001" pos="-0.182706 -0.287205 0.707899" quat="0.0192067 0.149223 -0.18695 -0.97078" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.111119 0.0499534 0.001" pos="-0.247277 -0.292121 0.708154" quat="0.0527267 0.127747 -0.206045 -0.968734" material="leaf"/>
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
    <body name="avocado" pos="-0.00715568 -0.342169 0.582691" quat="0.984978 0.157272 0.0713069 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.018366 0.018366 0.0186052" pos="0 0 -0.00676524" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0120765 0.0120765 0.0164737" pos="0 0 0.00889675" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0233705 -0.000977361 -0.00023361 0.0559028" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000977361 -0.00023361 0.0559028 -0.00390944 -0.000934441 0.0884351" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00390944 -0.000934441 0.0884351 -0.00879625 -0.00210249 0.120967" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.051274 0.0481146 0.562082" xyaxes="-0.988978 0.14806 0 0.0077219 0.0515789 0.998639" fovy="69.4"/>
  </worldbody>
</mujoco>
