<mujoco model="hard-v2-091">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.249104" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.249104 0.0439136 -0.3939 0.495181" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0439136 -0.3939 0.495181 0.028259 -0.272545 0.589085" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00848528" fromto="0.0439136 -0.3939 0.495181 -0.0243832 -0.293316 0.614164" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.0243832 -0.293316 0.614164 -0.0264864 -0.282671 0.641176" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.006" fromto="-0.0243832 -0.293316 0.614164 -0.0340236 -0.278565 0.620567" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.012" fromto="0.01 -0.5 0.249104 -0.128055 -0.613516 0.478372" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.0069282" fromto="-0.128055 -0.613516 0.478372 -0.282698 -0.585054 0.592148" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.282698 -0.585054 0.592148 -0.344199 -0.515669 0.662852" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.282698 -0.585054 0.592148 -0.399076 -0.513507 0.65792" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.128055 -0.613516 0.478372 -0.216595 -0.741417 0.644104" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.216595 -0.741417 0.644104 -0.305237 -0.853288 0.692879" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.216595 -0.741417 0.644104 -0.250693 -0.788714 0.79569" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.128055 -0.613516 0.478372 -0.288509 -0.728727 0.558249" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="-0.288509 -0.728727 0.558249 -0.33439 -0.842641 0.626238" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.288509 -0.728727 0.558249 -0.363336 -0.864088 0.599987" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.288509 -0.728727 0.558249 -0.414955 -0.731276 0.633585" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.249104 0.0657042 -0.566543 0.382947" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.0657042 -0.566543 0.382947 0.16076 -0.570963 0.406822" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.16076 -0.570963 0.406822 0.220372 -0.54355 0.427797" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.16076 -0.570963 0.406822 0.233092 -0.55581 0.392961" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.16076 -0.570963 0.406822 0.225642 -0.558571 0.39524" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.0657042 -0.566543 0.382947 0.174056 -0.607874 0.422436" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.174056 -0.607874 0.422436 0.266663 -0.59799 0.443344" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.174056 -0.607874 0.422436 0.225414 -0.620665 0.476717" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.174056 -0.607874 0.422436 0.228246 -0.642514 0.49087" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.0657042 -0.566543 0.382947 0.0721584 -0.62001 0.485665" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.0721584 -0.62001 0.485665 0.0705895 -0.671481 0.540507" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.0721584 -0.62001 0.485665 0.0569389 -0.627398 0.574737" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.003" fromto="0.01 -0.5 0.249104 -0.0405989 -0.360969 0.653457" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0667491 0.0246841 0.001" pos="-0.396312 -0.860298 0.58199" quat="0.219237 0.211336 0.132226 -0.943286" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.100762 0.0432972 0.001" pos="-0.420409 -0.890985 0.565704" quat="0.216294 0.285802 -0.0243332 -0.933243" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0942492 0.0305942 0.001" pos="-0.438418 -0.550522 0.566233" quat="0.149022 0.272101 0.363837 -0.87828" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.111927 0.0430164 0.001" pos="-0.3101 -0.947293 0.607733" quat="0.646117 0.251742 0.256828 -0.673199" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0822308 0.0343575 0.001" pos="-0.367276 -0.884335 0.511391" quat="0.393209 0.481785 0.071166 -0.779875" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.07865 0.0287804 0.001" pos="0.295867 -0.627498 0.432792" quat="0.984077 -0.00634152 0.177164 0.0128315" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0630928 0.0271786 0.001" pos="0.12049 -0.673219 0.543814" quat="0.89379 0.215715 -0.253692 -0.300411" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0444894 0.015 0.001" pos="0.265436 -0.585867 0.489653" quat="0.831272 -0.122719 -0.53748 0.0710107" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.118323 0.0452739 0.001" pos="-0.423198 -0.582281 0.743348" quat="0.353271 -0.259929 -0.258175 -0.860803" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.076041 0.0301056 0.001" pos="-0.344088 -0.866563 0.541696" quat="0.548501 0.24853 0.28057 -0.747435" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0877952 0.0310804 0.001" pos="-0.365724 -0.430483 0.609847" quat="0.462582 -0.423948 -0.147321 0.76458" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0753689 0.0298405 0.001" pos="-0.428257 -0.813388 0.623271" quat="0.504344 -0.208599 0.286935 -0.787269" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.123607 0.0417605 0.001" pos="-0.0959306 -0.26552 0.650238" quat="0.022512 0.226942 0.0150987 0.973531" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0504391 0.0201634 0.001" pos="0.263696 -0.595036 0.518645" quat="0.842575 0.246838 -0.115798 0.464466" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0921053 0.0303696 0.001" pos="-0.424986 -0.566174 0.710292" quat="0.181652 -0.292693 0.223478 -0.911806" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0857006 0.0264117 0.001" pos="-0.401367 -0.83925 0.514248" quat="0.0737171 0.40039 -0.184305 -0.894586" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0537835 0.0230661 0.001" pos="-0.433561 -0.542919 0.709659" quat="0.400197 -0.298606 -0.347636 -0.793616" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0764122 0.0310577 0.001" pos="-0.288195 -0.929643 0.647326" quat="0.746114 0.169495 0.188318 -0.615728" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.117331 0.0374536 0.001" pos="0.0391113 -0.325506 0.694673" quat="0.554911 -0.46623 -0.45145 -0.520477" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0809757 0.0266348 0.001" pos="-0.353835 -0.580953 0.717272" quat="0.202929 -0.535612 0.0690997 -0.816801" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0729477 0.0318611 0.001" pos="-0.276256 -0.893589 0.597815" quat="0.834784 0.300137 -0.048781 -0.458992" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.109592 0.0421873 0.001" pos="-0.346535 -0.889725 0.517873" quat="0.313641 0.536839 -0.210413 -0.754427" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0421957 0.0168991 0.001" pos="-0.306033 -0.835648 0.632945" quat="0.310718 0.361251 0.227956 -0.84911" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0621853 0.0233344 0.001" pos="0.0130353 -0.228144 0.532034" quat="0.578431 -0.230668 0.195892 0.757519" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0794101 0.0352939 0.001" pos="0.218285 -0.454874 0.411941" quat="0.627628 -0.384568 -0.274866 0.618579" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.100017 0.0422882 0.001" pos="-0.42755 -0.645076 0.703066" quat="0.606375 0.215928 -0.274066 0.714543" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0762657 0.0287409 0.001" pos="0.0234425 -0.615455 0.581774" quat="0.0966597 0.476848 0.126014 0.864519" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.084279 0.0320922 0.001" pos="-0.428326 -0.833909 0.642391" quat="0.00368403 0.105383 0.0105349 0.994369" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0599563 0.0260131 0.001" pos="-0.423186 -0.782865 0.687336" quat="0.633269 -0.209925 -0.347829 -0.658724" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.106334 0.0392169 0.001" pos="-0.405744 -0.821958 0.74447" quat="0.0994063 0.234773 0.0287349 0.966527" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0920805 0.0403285 0.001" pos="0.134214 -0.668651 0.51916" quat="0.272855 -0.403472 -0.00876861 -0.873318" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.11442 0.0461613 0.001" pos="-0.254234 -0.449563 0.705632" quat="0.854263 -0.216372 -0.365056 0.300252" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0674931 0.0272302 0.001" pos="0.102839 -0.568352 0.609548" quat="0.828714 0.302392 -0.0856221 0.4631" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.1157 0.0488456 0.001" pos="-0.480105 -0.581686 0.734527" quat="0.434369 -0.0366617 -0.619589 -0.652755" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0586645 0.018839 0.001" pos="0.266799 -0.674791 0.450493" quat="0.857239 0.239441 0.0678156 -0.45079" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.117053 0.0453101 0.001" pos="-0.011818 -0.747557 0.48069" quat="0.428718 -0.0451756 0.437303 -0.789256" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0892016 0.0302909 0.001" pos="-0.410252 -0.831369 0.696779" quat="0.0732741 0.361411 -0.0386423 0.928719" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0943735 0.0372432 0.001" pos="0.12157 -0.215773 0.594791" quat="0.953372 -0.132863 -0.0640506 0.2633" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.123562 0.05 0.001" pos="-0.379353 -0.886318 0.586035" quat="0.292907 0.340026 0.268203 -0.85244" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0744995 0.0272174 0.001" pos="-0.406067 -0.852734 0.663618" quat="-0.0047686 -0.441773 0.136618 -0.886651" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.103168 0.0447841 0.001" pos="0.333766 -0.605738 0.346386" quat="0.868749 0.170893 0.447498 -0.125762" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0664037 0.0246173 0.001" pos="-0.0241565 -0.216791 0.569988" quat="0.652348 -0.355243 0.107343 0.660849" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0966764 0.0353463 0.001" pos="-0.280589 -0.435302 0.700766" quat="0.826329 -0.294213 -0.345594 0.333443" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0586786 0.0240426 0.001" pos="-0.436315 -0.666394 0.661201" quat="0.526084 0.279792 0.0692911 0.800094" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0740451 0.0279102 0.001" pos="-0.253062 -0.899463 0.727722" quat="0.806003 -0.204451 -0.178633 -0.525975" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0462963 0.0174321 0.001" pos="-0.315615 -0.814454 0.629354" quat="0.695058 -0.224395 -0.470268 -0.495368" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0719401 0.029481 0.001" pos="-0.0383752 -0.277101 0.53132" quat="0.205409 -0.198919 -0.289819 0.913369" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0563266 0.0199511 0.001" pos="0.25717 -0.588378 0.337678" quat="0.844129 0.0097602 0.465989 -0.264962" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0778102 0.0309745 0.001" pos="0.257403 -0.707032 0.465264" quat="0.80365 0.162725 -0.0388614 -0.571101" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0805011 0.0313293 0.001" pos="-0.271359 -0.863303 0.554567" quat="0.840844 0.0323399 0.212253 -0.496875" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.054366 0.0185187 0.001" pos="-0.360786 -0.837867 0.690208" quat="0.00373145 0.55653 0.0562677 0.828911" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0897668 0.0295061 0.001" pos="0.296201 -0.65273 0.416153" quat="0.942317 0.214359 0.192874 -0.169963" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0706416 0.0297035 0.001" pos="-0.389296 -0.83694 0.693981" quat="0.0904322 -0.0325304 -0.399165 0.911828" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0820207 0.0352885 0.001" pos="-0.471759 -0.722894 0.56046" quat="0.0680984 -0.346255 0.0636532 0.933498" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.080701 0.0303199 0.001" pos="-0.210146 -0.711259 0.8228" quat="0.755659 0.321264 -0.178188 0.542235" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0599785 0.0211442 0.001" pos="0.076234 -0.696899 0.558496" quat="0.525935 -0.562427 0.366622 -0.522166" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0871988 0.034328 0.001" pos="-0.339505 -0.851519 0.676612" quat="0.415255 -0.546138 -0.167653 -0.707947" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.073788 0.025787 0.001" pos="0.0842599 -0.709423 0.594956" quat="0.688576 -0.423932 0.179576 -0.560265" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0632407 0.0223129 0.001" pos="0.250146 -0.713964 0.467699" quat="0.607653 0.520293 -0.230629 -0.553952" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0698208 0.028047 0.001" pos="0.291173 -0.667517 0.460559" quat="0.798406 0.3721 -0.324771 -0.344403" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0678424 0.0270665 0.001" pos="0.261424 -0.528174 0.457232" quat="0.813871 -0.154007 -0.257543 0.497562" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0447256 0.0173309 0.001" pos="0.220783 -0.535751 0.478894" quat="0.59397 0.519339 -0.347972 0.506361" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0825629 0.0360255 0.001" pos="-0.365333 -0.778904 0.675413" quat="0.181996 0.443262 -0.236445 0.845275" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0626316 0.0241737 0.001" pos="-0.405173 -0.862488 0.601285" quat="0.160675 0.135273 0.19337 -0.95838" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0507273 0.0198124 0.001" pos="0.205541 -0.665537 0.520439" quat="0.546298 -0.224457 -0.301242 -0.748619" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.120307 0.0486093 0.001" pos="0.273137 -0.613603 0.284933" quat="0.690147 0.474732 0.271309 -0.474045" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.124657 0.05 0.001" pos="-0.330264 -0.939171 0.709236" quat="0.755213 -0.198006 -0.398195 -0.481547" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0937086 0.0281934 0.001" pos="-0.375605 -0.779796 0.683885" quat="0.0443241 0.461013 0.0251432 0.885929" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0400695 0.0177101 0.001" pos="0.245247 -0.573319 0.345937" quat="0.819718 0.0779116 0.525815 -0.213332" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.106041 0.0339612 0.001" pos="0.162314 -0.636292 0.59619" quat="0.926024 0.136662 -0.334028 0.11058" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0768602 0.0286912 0.001" pos="-0.240798 -0.903708 0.688886" quat="0.827024 -0.167479 0.0423148 -0.534969" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.113712 0.0385444 0.001" pos="0.292034 -0.514713 0.468815" quat="0.909721 0.224128 -0.227086 0.265716" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.107894 0.0433792 0.001" pos="0.3033 -0.566162 0.437963" quat="0.942255 0.244876 0.0918861 0.209159" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.115475 0.0437558 0.001" pos="0.317075 -0.477647 0.443492" quat="0.811184 -0.187523 -0.12542 0.539523" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.117457 0.05 0.001" pos="-0.408623 -0.868014 0.528459" quat="0.365938 0.172957 0.391414 -0.826421" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0734528 0.0306396 0.001" pos="-0.24934 -0.888784 0.639694" quat="0.748854 0.250182 0.0557723 -0.611159" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0432333 0.015 0.001" pos="0.0173353 -0.695003 0.54185" quat="0.162454 -0.127907 0.560444 -0.801967" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0823752 0.0338057 0.001" pos="0.146049 -0.584887 0.55821" quat="0.912276 0.270655 -0.16376 0.260157" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0519793 0.016307 0.001" pos="0.0576714 -0.281362 0.64559" quat="0.836768 0.120736 -0.532373 0.0426668" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0590797 0.0183822 0.001" pos="-0.372944 -0.452007 0.671112" quat="0.754462 -0.119348 -0.279636 0.581675" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.062525 0.0217245 0.001" pos="-0.421738 -0.833436 0.576395" quat="-0.00207611 0.0887918 -0.14856 -0.984907" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.101232 0.0385231 0.001" pos="0.320766 -0.632109 0.391704" quat="0.918732 0.181889 -0.0623935 -0.344898" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0624011 0.0240451 0.001" pos="-0.343354 -0.477536 0.597082" quat="0.598924 -0.0940943 0.331098 0.723056" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0539181 0.0195496 0.001" pos="-0.31522 -0.899086 0.591653" quat="0.791845 0.109835 0.240513 -0.550519" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.116457 0.0444504 0.001" pos="0.235335 -0.571064 0.275103" quat="0.797972 0.106866 0.582677 -0.110942" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0562525 0.0198578 0.001" pos="-0.413207 -0.882478 0.552535" quat="0.110507 0.371258 -0.0740571 -0.918951" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0767679 0.0257825 0.001" pos="-0.265835 -0.903673 0.746843" quat="0.811435 -0.0100326 -0.395104 -0.430541" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0508783 0.0201464 0.001" pos="-0.251567 -0.873018 0.659303" quat="0.814277 -0.0360382 0.17322 -0.552856" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0961869 0.0301888 0.001" pos="0.114999 -0.763691 0.497059" quat="0.738907 0.392073 -0.0260246 -0.547374" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.109875 0.0414822 0.001" pos="-0.259053 -0.879612 0.630657" quat="0.810641 -0.293532 -0.0909059 -0.498434" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.053442 0.0212269 0.001" pos="-0.39961 -0.536533 0.636878" quat="0.0590834 0.095885 -0.00648778 -0.993616" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0436802 0.015 0.001" pos="0.225747 -0.523974 0.479063" quat="0.700538 0.320244 -0.433684 0.467555" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.120768 0.048046 0.001" pos="-0.480633 -0.57895 0.586269" quat="0.0709424 0.24278 -0.390505 -0.885173" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0573447 0.0208991 0.001" pos="0.250844 -0.503159 0.414559" quat="0.873581 -0.103506 -0.184413 0.438333" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.110652 0.0483118 0.001" pos="-0.428212 -0.576485 0.732349" quat="0.292791 -0.27538 -0.105235 -0.909596" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0730433 0.0288223 0.001" pos="-0.263423 -0.696901 0.774405" quat="0.467948 0.355344 0.0858589 0.804601" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.115197 0.0447196 0.001" pos="0.0939102 -0.244776 0.673112" quat="0.92255 0.333563 -0.0671295 0.18202" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0825629 0.024795 0.001" pos="0.250216 -0.508235 0.311487" quat="0.545597 -0.555572 0.151955 0.608747" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.100858 0.03919 0.001" pos="0.320082 -0.608868 0.41613" quat="0.969337 -0.0816953 0.223405 0.061652" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0589145 0.0261115 0.001" pos="-0.391764 -0.870194 0.662017" quat="0.073345 -0.521053 0.0669449 -0.847728" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0593135 0.0197841 0.001" pos="-0.309575 -0.820799 0.744116" quat="0.131678 -0.513639 -0.172411 -0.830127" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.107679 0.03263 0.001" pos="-0.45356 -0.803668 0.592607" quat="-0.00383815 0.0437679 0.321941 0.94574" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0631943 0.0252226 0.001" pos="-0.411126 -0.707421 0.549102" quat="0.2609 -0.253945 0.326561 0.872239" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0493543 0.0155117 0.001" pos="-0.356367 -0.827672 0.705423" quat="0.115036 0.1355 -0.0289478 0.983651" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0415004 0.0180527 0.001" pos="-0.384412 -0.467898 0.683334" quat="0.770773 -0.00334436 -0.320327 0.550716" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.114234 0.0386944 0.001" pos="-0.366723 -0.567611 0.773443" quat="0.155825 -0.603835 0.0875905 -0.776807" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.123617 0.0394417 0.001" pos="-0.312126 -0.383506 0.636035" quat="0.673005 -0.403427 -0.206633 0.584477" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0703513 0.023384 0.001" pos="0.0600493 -0.216323 0.538429" quat="0.806996 0.16084 0.383502 0.419303" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0711511 0.027327 0.001" pos="0.237022 -0.488031 0.360106" quat="0.803637 -0.0393848 0.2453 0.540781" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0622841 0.0240616 0.001" pos="-0.222791 -0.850286 0.753352" quat="0.759516 0.201177 -0.166942 -0.595646" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0789969 0.0255896 0.001" pos="-0.421398 -0.837033 0.661361" quat="0.082891 0.174087 -0.276885 0.941359" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0791179 0.0267911 0.001" pos="-0.416037 -0.502142 0.609065" quat="0.167968 -0.219728 0.179654 0.94405" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0462553 0.0169431 0.001" pos="-0.438338 -0.709799 0.584567" quat="0.246735 -0.275091 0.191025 0.909371" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0796852 0.026925 0.001" pos="-0.0277093 -0.598836 0.549201" quat="0.141521 0.0363076 -0.103829 0.983805" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0967157 0.0303868 0.001" pos="0.281253 -0.457957 0.401732" quat="0.827423 -0.217785 -0.172114 0.488178" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.107069 0.0322186 0.001" pos="-0.249043 -0.908686 0.590306" quat="0.836368 -0.317527 0.23338 -0.38105" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0850243 0.0376454 0.001" pos="-0.0260697 -0.215466 0.532865" quat="0.417369 -0.21737 0.11765 0.874478" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0911529 0.0379987 0.001" pos="-0.406981 -0.910897 0.515296" quat="0.183511 0.510638 -0.133753 -0.829267" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0870797 0.0316284 0.001" pos="-0.347927 -0.913294 0.685282" quat="0.358655 -0.661335 0.0335644 -0.657933" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.092746 0.0359639 0.001" pos="-0.433899 -0.487427 0.610264" quat="0.203199 -0.206039 0.269691 0.918436" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0821264 0.0317659 0.001" pos="-0.345999 -0.807342 0.793858" quat="0.0966966 0.00474471 0.0487773 -0.994107" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0884418 0.0381745 0.001" pos="0.158097 -0.626447 0.5753" quat="0.957521 0.191499 -0.213564 0.029544" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0844045 0.0331375 0.001" pos="-0.311415 -0.526563 0.748137" quat="0.784006 0.00845892 -0.62063 0.00899545" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0460835 0.0201477 0.001" pos="-0.41165 -0.875888 0.564523" quat="0.131085 0.295536 0.090959 -0.941914" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.101295 0.0451343 0.001" pos="-0.223908 -0.671848 0.789452" quat="0.720647 0.154233 -0.275066 0.617429" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0405777 0.0181635 0.001" pos="-0.236709 -0.842493 0.796778" quat="0.766258 -0.19662 0.140027 -0.595468" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0841378 0.0322017 0.001" pos="-0.457029 -0.798932 0.583404" quat="0.406656 0.171102 0.111194 -0.8905" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0647201 0.0235714 0.001" pos="0.00382265 -0.209555 0.612231" quat="0.842457 -0.152129 -0.0346012 0.515681" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.122332 0.0498648 0.001" pos="0.220638 -0.776244 0.47439" quat="0.698707 -0.0483994 0.101857 -0.706464" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.093053 0.0304567 0.001" pos="0.120825 -0.22621 0.582066" quat="0.947868 -0.151079 -0.0542737 0.275275" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0766467 0.0329316 0.001" pos="0.0123825 -0.292267 0.674998" quat="0.151312 -0.622834 -0.0453176 -0.766243" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.08402 0.0271423 0.001" pos="-0.379973 -0.807817 0.673664" quat="0.0871441 -0.0315982 0.0325446 0.995162" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.105298 0.0375974 0.001" pos="0.00863489 -0.521541 0.59398" quat="0.539475 -0.00946957 -0.250333 0.803872" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0425423 0.0187731 0.001" pos="-0.350175 -0.464884 0.636464" quat="0.664426 -0.0813217 0.259905 0.69597" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0661251 0.0263357 0.001" pos="0.0954663 -0.624938 0.592748" quat="0.751943 0.290478 -0.438772 0.397093" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0622858 0.018869 0.001" pos="-0.368351 -0.887967 0.669373" quat="0.634257 -0.214125 -0.560068 -0.488049" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.138713 -0.300793 0.3" quat="0.954174 0 0 -0.299252" material="board"/>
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
    <body name="avocado" pos="-0.0287132 -0.340793 0.556284" quat="0.997855 0.0563132 0.0333745 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0205925 0.0205925 0.0271449" pos="0 0 -0.00401921" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0171818 0.0171818 0.0258786" pos="0 0 0.00528553" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0291641 -0.00204526 -0.00101907 0.0520482" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00204526 -0.00101907 0.0520482 -0.00818105 -0.00407629 0.0749323" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00818105 -0.00407629 0.0749323 -0.0184074 -0.00917164 0.0978164" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.00674542 -0.0309416 0.578024" xyaxes="-0.9823 0.187317 0 -0.0113411 -0.0594735 0.998165" fovy="69.4"/>
  </worldbody>
</mujoco>
