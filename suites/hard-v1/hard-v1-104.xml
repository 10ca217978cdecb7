<mujoco model="hard-v1-104">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.330855" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.330855 0.0324236 -0.432006 0.618762" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0324236 -0.432006 0.618762 0.0393964 -0.285614 0.733773" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.0069282" fromto="0.0324236 -0.432006 0.618762 0.140597 -0.400945 0.776701" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.140597 -0.400945 0.776701 0.155555 -0.387464 0.90305" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.140597 -0.400945 0.776701 0.157781 -0.359052 0.875752" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.0324236 -0.432006 0.618762 -0.0318102 -0.409009 0.78592" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.0318102 -0.409009 0.78592 -0.108039 -0.399393 0.900073" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.0318102 -0.409009 0.78592 -0.00602178 -0.391478 0.889955" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.0318102 -0.409009 0.78592 -0.0743392 -0.351055 0.876159" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.330855 -0.0729377 -0.556373 0.485085" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00848528" fromto="-0.0729377 -0.556373 0.485085 -0.148569 -0.525804 0.560425" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.006" fromto="-0.148569 -0.525804 0.560425 -0.190033 -0.476732 0.603945" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.006" fromto="-0.148569 -0.525804 0.560425 -0.211397 -0.485505 0.582706" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="-0.0729377 -0.556373 0.485085 -0.0946466 -0.510351 0.614636" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="-0.0946466 -0.510351 0.614636 -0.0765354 -0.465527 0.684372" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="-0.0946466 -0.510351 0.614636 -0.10211 -0.448626 0.680834" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.330855 0.089545 -0.613467 0.488164" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.089545 -0.613467 0.488164 0.122637 -0.707453 0.573435" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.122637 -0.707453 0.573435 0.18946 -0.74473 0.641071" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.122637 -0.707453 0.573435 0.129072 -0.787156 0.624555" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.122637 -0.707453 0.573435 0.12274 -0.781428 0.637686" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.089545 -0.613467 0.488164 0.172505 -0.724316 0.496567" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.172505 -0.724316 0.496567 0.198841 -0.81442 0.549474" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.172505 -0.724316 0.496567 0.217738 -0.79318 0.475293" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.172505 -0.724316 0.496567 0.236473 -0.793385 0.465348" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.089545 -0.613467 0.488164 0.182727 -0.694082 0.529844" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.182727 -0.694082 0.529844 0.260197 -0.721708 0.533366" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.182727 -0.694082 0.529844 0.215041 -0.754911 0.598898" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.182727 -0.694082 0.529844 0.229245 -0.727858 0.597258" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.003" fromto="0.0345344 -0.387691 0.653578 -0.0184327 -0.369646 0.63382" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.107865 0.035653 0.001" pos="0.171675 -0.829738 0.609006" quat="0.51101 -0.227595 0.136666 -0.817552" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0994214 0.0351124 0.001" pos="0.335924 -0.827232 0.502256" quat="0.756771 0.611855 -0.22827 -0.0287027" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.042342 0.015 0.001" pos="-0.202735 -0.517136 0.6322" quat="0.320433 -0.38641 -0.205335 -0.840147" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.123336 0.0413551 0.001" pos="0.26007 -0.834529 0.523706" quat="0.69116 0.450562 -0.120538 -0.552052" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0718879 0.031973 0.001" pos="0.177283 -0.467095 0.926695" quat="0.757271 0.233646 -0.364283 -0.489129" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.116934 0.0400855 0.001" pos="-0.055254 -0.281229 0.825581" quat="0.208477 0.312786 -0.476564 0.794726" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.12153 0.05 0.001" pos="0.363245 -0.678962 0.61207" quat="0.922473 0.162557 -0.274038 0.217993" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0771471 0.0259625 0.001" pos="-0.0767562 -0.267783 0.841623" quat="0.683482 -0.0442079 0.173194 0.707744" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.116731 0.0384863 0.001" pos="0.200146 -0.257465 0.808845" quat="0.792593 -0.245914 -0.0546014 0.555285" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.121353 0.03713 0.001" pos="0.0326206 -0.278771 0.880536" quat="0.907386 0.101178 -0.111015 0.392542" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0421974 0.015604 0.001" pos="0.172094 -0.734841 0.617933" quat="0.957757 0.00759352 -0.282349 -0.0540568" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.112444 0.0367053 0.001" pos="0.133292 -0.295934 0.813588" quat="0.883155 -0.299704 -0.337768 -0.126994" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0600918 0.0205474 0.001" pos="0.146177 -0.843135 0.577518" quat="0.771519 0.136567 0.310694 -0.538123" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.10103 0.0340976 0.001" pos="-0.0974439 -0.357325 0.615086" quat="0.651158 -0.299887 0.0302849 0.696523" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.107921 0.044079 0.001" pos="-0.175099 -0.400043 0.685395" quat="0.337469 -0.0644056 -0.39155 0.853613" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.109578 0.0451466 0.001" pos="-0.28898 -0.521139 0.560275" quat="0.0726261 0.0773596 0.030677 -0.993881" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0739972 0.0319158 0.001" pos="0.267646 -0.830969 0.520674" quat="0.850042 -0.332998 -0.117475 -0.390821" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0825826 0.0260646 0.001" pos="0.0205123 -0.455502 0.686269" quat="0.845426 0.531521 0.0191377 0.048728" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.103393 0.0362419 0.001" pos="0.19714 -0.898835 0.504004" quat="0.658185 -0.0672765 -0.090469 -0.744367" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.113603 0.0419266 0.001" pos="0.11725 -0.446771 0.958174" quat="0.316353 -0.495655 0.166464 -0.791541" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0473259 0.015 0.001" pos="0.0460463 -0.272299 0.66899" quat="0.653468 -0.374862 0.0614561 0.654738" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0639868 0.025117 0.001" pos="0.269316 -0.750135 0.425122" quat="0.92448 -0.0751127 0.344021 0.1461" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.109872 0.0426869 0.001" pos="-0.0591414 -0.318473 0.779077" quat="0.120448 0.314695 -0.227699 0.913571" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.11147 0.0361201 0.001" pos="0.183017 -0.824689 0.67453" quat="0.173774 -0.638156 -0.13718 -0.737388" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0940843 0.0407321 0.001" pos="0.243438 -0.812219 0.358128" quat="0.637814 0.353718 0.531882 -0.430324" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.119094 0.0427705 0.001" pos="-0.15971 -0.351255 0.569224" quat="0.780023 -0.0460552 0.126519 0.611094" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.104603 0.0409159 0.001" pos="0.0548993 -0.450635 0.890775" quat="0.322725 -0.0718897 -0.443566 -0.833025" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0727965 0.0321036 0.001" pos="-0.0588521 -0.385351 0.653989" quat="0.735854 -0.245901 0.0178854 0.630659" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.102135 0.039821 0.001" pos="0.0469133 -0.374458 0.944863" quat="0.00129278 0.190394 0.285221 0.93936" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0941782 0.035779 0.001" pos="0.0666481 -0.329788 0.838163" quat="0.936415 0.0898179 0.060696 0.333729" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.105654 0.0414559 0.001" pos="0.328474 -0.642988 0.557957" quat="0.94648 -0.0121311 -0.116952 0.300584" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.097429 0.03157 0.001" pos="0.267127 -0.683392 0.601118" quat="0.965416 0.103283 0.105057 0.2151" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.114707 0.0370268 0.001" pos="-0.194284 -0.368165 0.845936" quat="0.0333166 0.0293915 0.430859 -0.901325" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0602226 0.022199 0.001" pos="0.239975 -0.798007 0.404123" quat="0.675693 0.44177 0.466581 -0.361359" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0599209 0.0230824 0.001" pos="0.177969 -0.779104 0.576038" quat="0.869992 0.334895 0.00579439 -0.361836" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0876577 0.0338928 0.001" pos="0.280557 -0.713464 0.609045" quat="0.883275 -0.420134 0.0681814 0.196632" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.108847 0.0420847 0.001" pos="0.181735 -0.910948 0.473792" quat="0.532044 0.38454 0.0294851 -0.753784" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0832035 0.0340901 0.001" pos="-0.093987 -0.523883 0.757169" quat="0.412355 -0.502413 -0.0842239 -0.755282" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.073638 0.0248552 0.001" pos="-0.221453 -0.468353 0.501898" quat="0.364086 -0.375763 0.244229 0.816453" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0459959 0.0206514 0.001" pos="-0.126571 -0.493284 0.70596" quat="0.129097 -0.509519 0.128552 -0.840951" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0586887 0.0251249 0.001" pos="-0.0270778 -0.372994 0.695391" quat="0.065835 0.276258 0.0345789 0.958202" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.112247 0.0421155 0.001" pos="0.262824 -0.858217 0.456873" quat="0.883498 0.0577888 0.315635 -0.341272" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.050271 0.0192472 0.001" pos="0.0709123 -0.790758 0.637397" quat="0.202457 -0.156391 -0.183251 -0.949196" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0836818 0.0325212 0.001" pos="0.19307 -0.306196 0.852533" quat="0.840734 0.13739 0.0318843 0.522756" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.113179 0.0436929 0.001" pos="-0.221936 -0.357128 0.859268" quat="0.155403 -0.177097 -0.0812661 0.968443" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0853839 0.0366267 0.001" pos="-0.196999 -0.434532 0.67517" quat="0.0744994 0.119103 0.655618 0.741909" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.112652 0.033977 0.001" pos="0.304121 -0.74073 0.585269" quat="0.962563 -0.152359 0.218425 0.0504882" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0419441 0.0163937 0.001" pos="0.233316 -0.784973 0.415295" quat="0.761258 0.00604036 0.645616 -0.0602482" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.12064 0.05 0.001" pos="-0.116743 -0.326857 0.917146" quat="0.302165 0.153386 -0.168586 0.925607" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0847725 0.0314894 0.001" pos="-0.126702 -0.500232 0.763324" quat="0.162099 -0.47151 0.0718732 -0.86385" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.070375 0.0248459 0.001" pos="0.320788 -0.669297 0.548244" quat="0.915957 -0.23822 -0.168756 0.275311" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.123011 0.05 0.001" pos="-0.236724 -0.427104 0.85861" quat="0.118135 0.140818 0.106804 -0.977143" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.115546 0.038837 0.001" pos="0.219467 -0.652065 0.719271" quat="0.739021 0.329266 -0.216046 0.546585" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0794301 0.0238949 0.001" pos="0.0603627 -0.325385 0.883099" quat="0.921428 -0.0728849 -0.00323137 0.381639" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0706346 0.0281944 0.001" pos="0.20032 -0.817631 0.639694" quat="0.975967 0.0213638 -0.0167434 -0.216223" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0961799 0.0363092 0.001" pos="-0.0423085 -0.492893 0.896636" quat="0.62617 -0.443542 -0.0157707 -0.641041" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.11636 0.0403489 0.001" pos="-0.123923 -0.372204 0.934498" quat="-0.021367 0.259762 0.398484 0.879362" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0534421 0.0194508 0.001" pos="-0.0126801 -0.45549 0.903869" quat="0.687297 -0.094969 -0.229905 -0.682457" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0536827 0.0232325 0.001" pos="-0.164889 -0.435594 0.886851" quat="0.262572 0.131127 -0.107762 -0.949868" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.10335 0.0406516 0.001" pos="0.0134665 -0.245722 0.624526" quat="0.563523 -0.290158 0.0929802 0.767857" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0694197 0.0254192 0.001" pos="-0.025655 -0.440039 0.706508" quat="0.957574 -0.174118 -0.221414 0.0609101" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.107878 0.0449753 0.001" pos="0.343531 -0.7676 0.410824" quat="0.960722 -0.112422 0.215205 0.134393" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0577885 0.0177443 0.001" pos="0.146871 -0.789539 0.66718" quat="0.54821 -0.101408 -0.381631 -0.737252" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.106452 0.0348953 0.001" pos="0.0602242 -0.762253 0.740032" quat="0.104253 0.481416 -0.0244166 0.869927" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.075244 0.0268363 0.001" pos="-0.0880087 -0.404689 0.947437" quat="0.315482 -0.569855 0.105477 -0.751406" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0789291 0.031181 0.001" pos="0.181379 -0.729066 0.678067" quat="-0.106317 -0.483626 0.199192 -0.845651" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.110549 0.0456015 0.001" pos="-0.198448 -0.365638 0.617731" quat="0.731687 -0.127296 -0.295207 0.601068" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.103693 0.0418128 0.001" pos="0.251596 -0.303589 0.838702" quat="0.94751 0.12293 0.0934554 0.279963" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.120009 0.05 0.001" pos="0.136485 -0.840426 0.663197" quat="0.139635 -0.504622 -0.0104851 -0.851909" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.108477 0.03347 0.001" pos="-0.260869 -0.42534 0.5215" quat="0.315538 -0.292619 0.137678 0.892107" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0798171 0.0346011 0.001" pos="-0.245484 -0.527452 0.650717" quat="0.28521 -0.276355 -0.175462 -0.900831" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.106586 0.0420634 0.001" pos="0.336556 -0.646835 0.562802" quat="0.826936 -0.460554 -0.258426 0.193089" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0539641 0.0185892 0.001" pos="0.217273 -0.385514 0.856758" quat="0.974108 -0.211844 -0.0662758 0.0429395" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.113616 0.0377576 0.001" pos="0.263506 -0.770789 0.351537" quat="0.789174 -0.204621 0.552609 0.173084" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.113981 0.0460329 0.001" pos="-0.0429928 -0.382168 0.590956" quat="0.699776 -0.469094 -0.102947 0.528835" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0578656 0.0258127 0.001" pos="0.24741 -0.766551 0.602665" quat="0.921572 -0.219899 0.307244 -0.0891682" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0437383 0.015 0.001" pos="0.270936 -0.775999 0.514231" quat="0.762944 -0.111322 0.295616 -0.564034" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0496038 0.0171453 0.001" pos="-0.16272 -0.465344 0.657275" quat="0.822386 0.000463207 -0.546563 0.157955" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.104478 0.0387728 0.001" pos="0.255558 -0.311664 0.835598" quat="0.960093 -0.093361 0.0215548 0.262757" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0882988 0.0265577 0.001" pos="0.257228 -0.882337 0.499944" quat="0.790048 0.0449445 -0.228324 -0.567162" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0508079 0.0186 0.001" pos="0.258413 -0.678841 0.62797" quat="0.849891 -0.108182 -0.344563 0.383743" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0765998 0.0334711 0.001" pos="0.313865 -0.67928 0.476083" quat="0.854606 0.304265 0.404978 0.114303" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.108249 0.0331421 0.001" pos="0.21065 -0.774153 0.723764" quat="0.919814 0.102827 -0.371418 0.0736037" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0568081 0.0206817 0.001" pos="-0.0800239 -0.335436 0.842794" quat="0.576004 0.239446 0.209961 0.752862" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0600816 0.0210267 0.001" pos="0.195687 -0.834471 0.41659" quat="0.381227 0.455875 0.0670509 -0.801466" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.073304 0.0258057 0.001" pos="0.00492695 -0.362626 0.90055" quat="0.920828 0.0167158 -0.380302 0.0846611" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0777122 0.030732 0.001" pos="0.200089 -0.883163 0.488973" quat="0.598844 -0.214959 0.148543 -0.757043" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0636821 0.0218305 0.001" pos="0.142852 -0.773508 0.599213" quat="0.174292 -0.308465 0.427384 -0.831754" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.105058 0.0321985 0.001" pos="-0.0370953 -0.217086 0.680707" quat="0.429407 -0.00158578 0.398154 0.810605" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.110143 0.0428176 0.001" pos="0.110082 -0.380166 0.855441" quat="0.982774 0.171989 0.0220246 0.0639538" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.110312 0.0353782 0.001" pos="0.162399 -0.243034 0.837907" quat="0.681501 0.257052 0.342995 0.593156" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0635053 0.0202733 0.001" pos="-0.0559093 -0.464418 0.893272" quat="0.774602 0.0317144 -0.410323 -0.480231" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0532107 0.0160818 0.001" pos="0.256035 -0.723212 0.641988" quat="0.823284 0.357746 -0.235508 0.372502" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.051615 0.0169474 0.001" pos="-0.0011219 -0.305277 0.773743" quat="0.0717523 -0.443683 -0.100771 -0.887605" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.118371 0.0381742 0.001" pos="-0.232258 -0.419803 0.85734" quat="0.0402741 0.170467 -0.219413 -0.95978" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0702267 0.0313784 0.001" pos="-0.0831132 -0.398996 0.635815" quat="0.700203 0.0781767 0.28691 0.649065" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0809625 0.0276405 0.001" pos="0.0512676 -0.33219 0.804093" quat="0.590003 -0.47018 -0.431434 -0.494663" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0483963 0.0194977 0.001" pos="-0.0989731 -0.450939 0.935849" quat="0.74517 -0.127358 -0.277311 -0.592959" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0545137 0.0215965 0.001" pos="0.184852 -0.773353 0.613552" quat="0.475481 -0.142418 -0.193141 -0.846364" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0984664 0.0349791 0.001" pos="0.140066 -0.894564 0.501156" quat="0.497732 0.0617451 0.283826 -0.817248" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.073659 0.0298391 0.001" pos="-0.0507229 -0.380225 0.657574" quat="0.867389 0.193495 0.238571 0.391509" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.12222 0.0394372 0.001" pos="0.186162 -0.513418 0.948087" quat="0.781529 -0.0271289 -0.189364 -0.593816" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.075066 0.0247385 0.001" pos="-0.00918259 -0.247608 0.673348" quat="0.482517 -0.0712403 0.315811 0.813859" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0991539 0.0348629 0.001" pos="0.241405 -0.882194 0.470991" quat="0.492881 0.671762 -0.0799587 -0.547185" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0924817 0.0362846 0.001" pos="0.218206 -0.814332 0.372644" quat="0.662108 0.281098 0.554179 -0.418906" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0489562 0.0182773 0.001" pos="0.281671 -0.705196 0.574942" quat="0.988437 0.00653709 0.0788443 0.129358" material="leaf"/>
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
    <body name="avocado" pos="0.00045577 -0.34797 0.528145" quat="0.998165 0.0173513 -0.0580141 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0216649 0.0216649 0.0293064" pos="0 0 -0.00305108" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0190414 0.0190414 0.0283452" pos="0 0 0.00401238" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0303575 -0.000719871 -0.00199606 0.0561846" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000719871 -0.00199606 0.0561846 -0.00287949 -0.00798426 0.0820117" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00287949 -0.00798426 0.0820117 -0.00647884 -0.0179646 0.107839" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.028187 -0.00958548 0.511515" xyaxes="-0.996659 0.0816782 0 0.00399574 0.0487571 0.998803" fovy="69.4"/>
  </worldbody>
</mujoco>
