<mujoco model="hard-v2-080">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.315085" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.315085 0.057794 -0.610932 0.440218" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.057794 -0.610932 0.440218 0.151987 -0.684095 0.446234" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.151987 -0.684095 0.446234 0.229227 -0.72124 0.41209" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.151987 -0.684095 0.446234 0.190294 -0.76307 0.442584" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.151987 -0.684095 0.446234 0.241341 -0.707359 0.463692" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.057794 -0.610932 0.440218 0.163022 -0.627806 0.499983" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.163022 -0.627806 0.499983 0.239857 -0.604993 0.516889" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.163022 -0.627806 0.499983 0.237503 -0.598717 0.524021" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.057794 -0.610932 0.440218 0.122015 -0.615186 0.559418" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.122015 -0.615186 0.559418 0.18392 -0.586106 0.604318" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.122015 -0.615186 0.559418 0.149392 -0.577237 0.630722" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.315085 0.0861792 -0.51168 0.493294" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="0.0861792 -0.51168 0.493294 0.125748 -0.55136 0.598837" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="0.125748 -0.55136 0.598837 0.194303 -0.569883 0.65199" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.125748 -0.55136 0.598837 0.177489 -0.536407 0.655169" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.125748 -0.55136 0.598837 0.112536 -0.574788 0.687216" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.0861792 -0.51168 0.493294 0.182416 -0.544548 0.601799" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.182416 -0.544548 0.601799 0.279999 -0.545395 0.656441" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.182416 -0.544548 0.601799 0.212385 -0.517308 0.692647" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.182416 -0.544548 0.601799 0.233778 -0.504073 0.662683" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.0861792 -0.51168 0.493294 0.112376 -0.524965 0.640022" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.112376 -0.524965 0.640022 0.096327 -0.518989 0.736421" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.112376 -0.524965 0.640022 0.16063 -0.500438 0.716936" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.112376 -0.524965 0.640022 0.162437 -0.467415 0.731364" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.315085 0.0658259 -0.420319 0.569437" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="0.0658259 -0.420319 0.569437 0.0403057 -0.341752 0.704624" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00848528" fromto="0.0658259 -0.420319 0.569437 0.0422383 -0.394359 0.776045" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.006" fromto="0.0422383 -0.394359 0.776045 0.0191001 -0.388837 0.809688" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.006" fromto="0.0422383 -0.394359 0.776045 0.0466052 -0.380843 0.794957" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.012" fromto="0.01 -0.5 0.315085 -0.0972083 -0.514433 0.508001" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="-0.0972083 -0.514433 0.508001 -0.166213 -0.567392 0.649235" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.166213 -0.567392 0.649235 -0.209071 -0.538924 0.741559" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.166213 -0.567392 0.649235 -0.186454 -0.629592 0.750256" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="-0.0972083 -0.514433 0.508001 -0.128086 -0.479756 0.636484" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="-0.128086 -0.479756 0.636484 -0.117913 -0.432769 0.704395" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="-0.128086 -0.479756 0.636484 -0.168907 -0.436304 0.693964" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="-0.0972083 -0.514433 0.508001 -0.193241 -0.548222 0.603542" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="-0.193241 -0.548222 0.603542 -0.259347 -0.585444 0.645067" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="-0.193241 -0.548222 0.603542 -0.269401 -0.576328 0.635772" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="-0.193241 -0.548222 0.603542 -0.238529 -0.527694 0.679153" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.012" fromto="0.01 -0.5 0.315085 -0.0536227 -0.672005 0.535136" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.0069282" fromto="-0.0536227 -0.672005 0.535136 -0.121103 -0.830381 0.597571" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.004" fromto="-0.121103 -0.830381 0.597571 -0.21642 -0.886986 0.645542" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.004" fromto="-0.121103 -0.830381 0.597571 -0.205403 -0.927064 0.608455" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.004" fromto="-0.121103 -0.830381 0.597571 -0.170103 -0.930672 0.606973" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.0069282" fromto="-0.0536227 -0.672005 0.535136 -0.0692988 -0.746361 0.728239" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00489898" fromto="-0.0692988 -0.746361 0.728239 -0.0583521 -0.827083 0.853066" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.00489898" fromto="-0.0692988 -0.746361 0.728239 -0.0502341 -0.819876 0.846638" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.0069282" fromto="-0.0536227 -0.672005 0.535136 -0.0458436 -0.837937 0.660132" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.004" fromto="-0.0458436 -0.837937 0.660132 -0.0735012 -0.902033 0.764295" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.004" fromto="-0.0458436 -0.837937 0.660132 -0.0262506 -0.893367 0.787548" material="bark"/>
    <geom name="branch_51" type="capsule" size="0.004" fromto="-0.0458436 -0.837937 0.660132 -0.0432399 -0.888925 0.794048" material="bark"/>
    <geom name="branch_52" type="capsule" size="0.003" fromto="0.0522912 -0.378651 0.641134 0.0594561 -0.36922 0.637006" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.11837 0.0370356 0.001" pos="-0.331962 -0.652188 0.545667" quat="-0.0506487 0.512732 -0.613765 -0.598192" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.101566 0.0435119 0.001" pos="-0.176325 -1.03382 0.642354" quat="0.764732 -0.188883 -0.0390079 -0.614806" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0464739 0.0201776 0.001" pos="0.207486 -0.537134 0.575587" quat="0.719222 -0.417611 0.00250091 0.555261" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0725183 0.0271583 0.001" pos="0.250803 -0.782619 0.491574" quat="0.79425 -0.00870668 -0.213224 -0.568881" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0977519 0.0293868 0.001" pos="-0.130633 -0.903593 0.819012" quat="0.0815249 -0.198358 -0.0457752 -0.97566" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0606145 0.0199166 0.001" pos="-0.00247733 -0.398129 0.847919" quat="0.0731531 -0.418339 0.0791581 -0.901873" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0747505 0.0251317 0.001" pos="-0.124634 -1.00385 0.627561" quat="0.816641 0.284874 -0.28566 -0.412726" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.115843 0.0409257 0.001" pos="-0.34929 -0.577951 0.536224" quat="0.0649122 0.393745 0.101243 -0.911318" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0639925 0.0281696 0.001" pos="-0.22508 -0.423719 0.644616" quat="0.112941 -0.250386 -0.185904 0.943393" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0588486 0.0184682 0.001" pos="-0.206005 -0.94735 0.686789" quat="0.733974 -0.178311 -0.231549 -0.613085" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0975148 0.0433317 0.001" pos="-0.215268 -0.93429 0.747623" quat="0.500969 -0.504129 -0.240112 -0.661234" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.103424 0.0433718 0.001" pos="-0.107015 -0.510088 0.778312" quat="0.92776 -0.0534164 -0.332754 0.160256" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0881397 0.0382947 0.001" pos="-0.333453 -0.552967 0.563718" quat="0.213335 -0.29194 0.324935 0.873886" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0559939 0.0203265 0.001" pos="0.245429 -0.764756 0.468561" quat="0.946793 0.226602 -0.209247 -0.0919211" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0487503 0.0163677 0.001" pos="-0.127177 -0.606267 0.75161" quat="0.95238 -0.051455 -0.300532 -0.00240511" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.110202 0.0434569 0.001" pos="-0.290787 -0.571843 0.755787" quat="0.217967 0.0694327 -0.557053 0.798349" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0813707 0.025572 0.001" pos="-0.287947 -0.668533 0.614759" quat="0.585396 -0.24716 0.45089 -0.626835" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.122908 0.0462427 0.001" pos="-0.0722315 -0.530195 0.775684" quat="0.818754 -0.115137 -0.40792 -0.387281" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.100474 0.0367383 0.001" pos="-0.0960716 -0.358358 0.667913" quat="0.818184 0.191971 0.0760147 0.536604" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.071883 0.0217696 0.001" pos="-0.190095 -0.862023 0.708107" quat="0.181952 -0.601998 -0.212182 -0.747978" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0818659 0.024738 0.001" pos="0.203319 -0.555401 0.566932" quat="0.712043 0.356069 -0.172309 0.580102" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.12224 0.0426762 0.001" pos="-0.0899714 -0.350959 0.68712" quat="0.056855 0.02181 -0.586391 0.807736" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.123761 0.0386785 0.001" pos="-0.150652 -0.478566 0.824866" quat="0.658042 -0.364361 -0.450527 -0.480881" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0829529 0.0310258 0.001" pos="-0.155881 -0.769767 0.795619" quat="0.0238133 -0.213282 0.0368495 -0.976005" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0659675 0.0234368 0.001" pos="0.110585 -0.47371 0.774701" quat="-0.0386648 0.435265 0.448467 0.779697" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.104167 0.0331207 0.001" pos="-0.0313979 -0.48812 0.753698" quat="0.932912 -0.0564324 -0.284008 -0.21408" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0589324 0.0252877 0.001" pos="0.271352 -0.559494 0.680196" quat="0.868632 -0.270343 -0.11224 -0.399744" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0768907 0.0235994 0.001" pos="0.0510263 -0.43963 0.746109" quat="0.499277 0.0650465 0.0069775 0.863969" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0408456 0.015 0.001" pos="0.0610205 -0.36712 0.832137" quat="0.834949 0.259207 -0.320946 0.364232" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0880588 0.0301594 0.001" pos="-0.267653 -0.932317 0.678969" quat="0.264217 -0.283721 -0.460858 -0.798312" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.104895 0.0320664 0.001" pos="-0.0834032 -0.366568 0.757122" quat="0.115487 -0.171629 0.0740023 0.975566" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0998675 0.0320197 0.001" pos="-0.286792 -0.58351 0.727302" quat="0.100111 0.0952117 -0.308068 0.941279" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0701446 0.0231645 0.001" pos="-0.033762 -0.868717 0.831826" quat="0.854954 0.0491643 -0.4492 0.254668" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.110442 0.0415512 0.001" pos="0.335543 -0.629531 0.59252" quat="0.886223 -0.147023 0.288378 -0.331408" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0422601 0.015 0.001" pos="0.211709 -0.523614 0.628197" quat="0.880523 -0.280328 -0.0619142 0.377176" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.122668 0.041049 0.001" pos="0.293598 -0.718876 0.582372" quat="0.837346 0.177431 -0.51504 0.0458638" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0996664 0.032036 0.001" pos="0.0509413 -0.915677 0.674246" quat="0.932195 0.188271 -0.00569539 -0.309087" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0515779 0.023145 0.001" pos="0.207212 -0.748315 0.486452" quat="0.715508 -0.357822 -0.048006 -0.598086" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.069614 0.0224259 0.001" pos="0.339624 -0.575136 0.604353" quat="0.922987 0.0326938 0.325941 -0.201961" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0961824 0.0380188 0.001" pos="-0.189187 -0.499308 0.778283" quat="0.39206 -0.481072 -0.0974642 -0.778048" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.118939 0.0485276 0.001" pos="0.0840505 -0.867277 0.794253" quat="0.984136 0.0972136 -0.142737 0.0406349" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0995118 0.0360615 0.001" pos="-0.344341 -0.564974 0.659255" quat="0.123982 0.13295 -0.350839 -0.918621" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.115698 0.0480081 0.001" pos="-0.0786252 -0.996691 0.583292" quat="0.854551 0.203322 -0.0251325 -0.477253" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.121086 0.0478431 0.001" pos="0.0728111 -0.647758 0.763449" quat="0.550441 -0.321975 0.181667 -0.748561" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.114455 0.0423963 0.001" pos="0.366158 -0.474439 0.590862" quat="0.908135 -0.0898103 0.246654 0.326169" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.075954 0.0275638 0.001" pos="0.295235 -0.662693 0.525816" quat="0.834422 0.42324 -0.186343 -0.299808" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0832131 0.0258723 0.001" pos="0.122628 -0.35279 0.751357" quat="0.915527 0.268668 -0.294403 0.0543618" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0670589 0.0270028 0.001" pos="-0.0804071 -0.814142 0.792473" quat="0.385106 0.362057 0.0397628 0.847955" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0610506 0.0264531 0.001" pos="0.194655 -0.429529 0.676391" quat="0.807708 0.378051 0.37637 0.251059" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0793434 0.03404 0.001" pos="0.020801 -0.558873 0.702452" quat="0.104965 0.0529967 -0.2897 0.949867" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0502907 0.0185594 0.001" pos="0.182574 -0.618213 0.607151" quat="0.705593 0.436315 -0.151244 -0.537488" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0648594 0.0279785 0.001" pos="-0.212806 -0.461244 0.731932" quat="0.640433 -0.221848 -0.20817 0.705191" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.121759 0.0473584 0.001" pos="0.272377 -0.54558 0.626182" quat="0.649743 0.495241 -0.227519 0.52991" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.117345 0.05 0.001" pos="0.221323 -0.504254 0.694194" quat="0.851652 0.388842 -0.158691 0.313539" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0835745 0.0275985 0.001" pos="-0.0527238 -0.360448 0.721421" quat="0.106376 -0.0980427 -0.286381 -0.947131" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0765332 0.0324574 0.001" pos="-0.116118 -0.861041 0.777288" quat="0.387627 -0.252239 0.616741 -0.636986" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0536431 0.0215729 0.001" pos="0.234228 -0.632113 0.612336" quat="0.927963 0.0730247 -0.0907967 -0.353988" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0913483 0.0294037 0.001" pos="0.0464362 -0.457878 0.885819" quat="0.703529 -0.36547 -0.211902 -0.571468" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0436773 0.0165263 0.001" pos="-0.183196 -0.975484 0.59243" quat="0.805506 0.00402375 0.160201 -0.570508" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.117596 0.044431 0.001" pos="-0.270806 -0.645446 0.790614" quat="0.465847 -0.223291 0.0117353 -0.856149" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.122194 0.0393757 0.001" pos="0.145895 -0.413457 0.682456" quat="0.465421 0.244382 0.0451099 0.849486" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0500115 0.017447 0.001" pos="-0.118501 -0.944832 0.582532" quat="0.70495 0.508238 -0.118232 -0.480376" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0825313 0.0310395 0.001" pos="-0.131993 -0.870794 0.827456" quat="0.0619867 0.203747 0.127444 0.968712" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0492665 0.0181244 0.001" pos="-0.0454577 -0.953288 0.74352" quat="0.831718 0.0424047 0.0547225 -0.550866" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.104342 0.0315007 0.001" pos="-0.276429 -0.828975 0.571268" quat="-0.0246842 -0.27399 -0.581301 0.765774" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.124541 0.05 0.001" pos="0.33592 -0.509987 0.576539" quat="0.931114 -0.294349 0.185194 0.109945" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.107535 0.0479605 0.001" pos="-0.316249 -0.571162 0.530442" quat="0.0357454 0.402536 0.000175405 -0.914706" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0878534 0.031393 0.001" pos="-0.142634 -0.886305 0.763381" quat="0.0955518 -0.113388 -0.0514414 -0.987607" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0574971 0.0209235 0.001" pos="-0.209919 -0.564043 0.733923" quat="0.802633 -0.211843 -0.380047 -0.408004" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0989327 0.0342812 0.001" pos="-0.313726 -0.851982 0.597722" quat="0.190913 -0.191093 0.14678 0.951573" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.119822 0.0417423 0.001" pos="-0.33284 -0.449383 0.628862" quat="0.322529 -0.161059 0.00754819 0.932726" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0539944 0.0164671 0.001" pos="-0.294927 -0.554829 0.65634" quat="0.149269 0.117687 -0.256539 -0.947658" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0930253 0.0379351 0.001" pos="-0.247869 -0.878905 0.592598" quat="0.0411317 0.0396455 0.0173291 -0.998216" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.10842 0.0338147 0.001" pos="-0.309941 -0.628084 0.538715" quat="0.467278 0.163488 0.514322 -0.700283" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.12494 0.05 0.001" pos="0.187094 -0.816073 0.316043" quat="0.632241 0.315419 0.440363 -0.553952" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0954885 0.0338199 0.001" pos="0.0478544 -0.931553 0.750214" quat="0.934964 -0.205713 0.0417689 -0.285971" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0433082 0.0171397 0.001" pos="-0.0995704 -0.862785 0.750321" quat="0.017318 0.164621 0.0158669 0.986077" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.115467 0.0494233 0.001" pos="-0.337232 -0.50007 0.569945" quat="0.242151 -0.230011 -0.0752416 0.939573" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0510836 0.0195186 0.001" pos="0.220525 -0.575156 0.678548" quat="0.648992 -0.346477 -0.383519 -0.55828" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0656575 0.0260503 0.001" pos="-0.0490806 -0.95837 0.748254" quat="0.622023 0.00721796 0.0847259 -0.778368" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.117359 0.0374835 0.001" pos="0.212272 -0.569727 0.754182" quat="0.955764 -0.0118177 -0.220965 -0.193778" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.069892 0.028625 0.001" pos="-0.0346779 -0.441776 0.778279" quat="0.225895 0.218038 -0.503256 -0.805086" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0932724 0.0409357 0.001" pos="0.0783658 -0.511596 0.771475" quat="0.0515701 -0.491091 0.0149917 -0.869451" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.116641 0.05 0.001" pos="-0.0485031 -0.351382 0.635497" quat="0.873725 -0.129515 0.105439 0.456852" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0950414 0.031542 0.001" pos="-0.0909191 -0.970956 0.740244" quat="0.535283 -0.0285831 0.118278 -0.835862" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0728404 0.0308748 0.001" pos="-0.0295156 -0.85109 0.811365" quat="0.686991 0.49325 -0.240538 0.476329" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0754028 0.0235755 0.001" pos="0.246097 -0.469517 0.704625" quat="0.985477 0.136629 0.10066 0.00589472" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.110002 0.0446843 0.001" pos="-0.198233 -0.968507 0.49569" quat="0.520178 0.30994 0.461861 -0.648102" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0999233 0.033454 0.001" pos="-0.124432 -0.550843 0.812666" quat="0.908955 -0.135059 -0.382427 -0.0964808" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0543627 0.0226998 0.001" pos="0.147365 -0.806635 0.444376" quat="0.48388 -0.115724 0.187103 -0.84703" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0571635 0.0235966 0.001" pos="0.212211 -0.500904 0.606357" quat="0.914885 -0.138274 0.18185 0.33286" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.119846 0.0481184 0.001" pos="0.168004 -0.668679 0.728065" quat="0.730919 -0.186468 -0.352529 -0.553814" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0701751 0.0219332 0.001" pos="-0.0900599 -0.836103 0.84172" quat="0.373489 0.292679 -0.0611365 0.878127" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0403626 0.015 0.001" pos="-0.276565 -0.490816 0.663082" quat="0.386182 -0.0857128 0.175772 0.901455" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0849788 0.0346839 0.001" pos="-0.114308 -0.610549 0.8168" quat="0.902868 0.213625 -0.325416 0.18248" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0533712 0.0217749 0.001" pos="-0.115932 -0.86358 0.857171" quat="0.256492 -0.115188 0.287728 -0.915509" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.120513 0.0361895 0.001" pos="0.222213 -0.790258 0.297988" quat="0.68515 0.130802 0.530518 -0.481675" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.104885 0.0367198 0.001" pos="0.248769 -0.605245 0.557244" quat="0.927672 -0.0568103 0.322722 -0.179019" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0631706 0.023499 0.001" pos="-0.212147 -0.934828 0.537072" quat="0.516218 0.283705 0.514531 -0.623127" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.121515 0.05 0.001" pos="-0.197245 -0.998001 0.722641" quat="0.650203 -0.384014 -0.0481662 -0.653796" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.084278 0.0293279 0.001" pos="0.100369 -0.421678 0.755666" quat="0.646019 -0.320962 -0.422625 0.548663" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.11919 0.05 0.001" pos="-0.185882 -0.836916 0.819225" quat="0.201341 -0.0625508 -0.187662 -0.95934" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0418798 0.0151272 0.001" pos="-0.0970531 -0.787555 0.861946" quat="0.243151 0.352274 -0.12198 0.895489" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0927575 0.0376191 0.001" pos="-0.291211 -0.901989 0.569431" quat="0.148095 0.361987 0.177173 -0.90313" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.102444 0.0331211 0.001" pos="-0.201975 -0.422536 0.740961" quat="0.723848 -0.0232073 -0.0355703 0.688651" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0990197 0.0395216 0.001" pos="-0.321012 -0.456844 0.64484" quat="0.307216 -0.209557 -0.136524 0.918186" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0869229 0.03813 0.001" pos="-0.320339 -0.582066 0.664084" quat="0.261214 0.0411897 -0.0525363 -0.96297" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0742248 0.0245679 0.001" pos="-0.0886586 -0.907938 0.830593" quat="0.455289 0.350541 -0.307396 -0.758511" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0878944 0.0267897 0.001" pos="0.253402 -0.594907 0.726072" quat="0.715035 -0.180444 -0.491974 -0.462738" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.069325 0.0299314 0.001" pos="0.226846 -0.651246 0.597654" quat="0.920493 0.156678 -0.107632 -0.341409" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.106887 0.032338 0.001" pos="-0.190717 -0.88948 0.493446" quat="0.00755238 0.551903 -0.240859 -0.798331" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0886044 0.0356143 0.001" pos="0.184486 -0.482636 0.749617" quat="0.0582893 0.517813 0.118983 0.845172" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.112105 0.0341891 0.001" pos="0.277302 -0.775728 0.505326" quat="0.799829 -0.512358 -0.115247 -0.290654" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.121932 0.0473478 0.001" pos="0.0758609 -0.792815 0.892321" quat="0.963155 0.181511 -0.149872 0.130093" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.103066 0.0313519 0.001" pos="-0.206559 -1.01627 0.685792" quat="0.644334 -0.282737 -0.210507 -0.67866" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0576402 0.0188258 0.001" pos="0.288114 -0.656929 0.520377" quat="0.922344 0.0674451 -0.0590262 -0.375831" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0642711 0.0264433 0.001" pos="-0.253511 -0.599539 0.721905" quat="0.347066 0.0562172 -0.377921 -0.856481" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.107252 0.0429465 0.001" pos="-0.243132 -0.6984 0.623366" quat="0.582616 0.404529 -0.343313 -0.615671" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0564023 0.0210396 0.001" pos="-0.304386 -0.570425 0.596871" quat="0.0466393 -0.288677 -0.0165532 0.956147" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0728672 0.0248322 0.001" pos="-0.211254 -0.912632 0.724278" quat="0.483291 -0.503081 -0.289207 -0.655514" material="leaf"/>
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
    <body name="avocado" pos="0.0454898 -0.387334 0.512127" quat="0.998458 0.00372858 0.0553853 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0204797 0.0204797 0.0334194" pos="0 0 -0.000830525" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0198419 0.0198419 0.0331577" pos="0 0 0.0010922" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0322499 8.50327e-06 0.00211655 0.0633395" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="8.50327e-06 0.00211655 0.0633395 3.40131e-05 0.00846621 0.0944292" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="3.40131e-05 0.00846621 0.0944292 7.65294e-05 0.019049 0.125519" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0948021 -0.017847 0.484804" xyaxes="-0.992478 0.122427 0 0.00677911 0.0549562 0.998466" fovy="69.4"/>
  </worldbody>
</mujoco>
