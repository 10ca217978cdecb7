<mujoco model="hard-v1-170">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.297499" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.297499 0.0682088 -0.582634 0.544271" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0682088 -0.582634 0.544271 0.0820319 -0.697892 0.668897" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.0820319 -0.697892 0.668897 0.116403 -0.791285 0.725032" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.0820319 -0.697892 0.668897 0.0701493 -0.784242 0.73169" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.0682088 -0.582634 0.544271 0.12989 -0.582179 0.716414" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.12989 -0.582179 0.716414 0.208281 -0.62326 0.812212" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.12989 -0.582179 0.716414 0.154796 -0.53844 0.821318" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="0.0682088 -0.582634 0.544271 0.120368 -0.736195 0.659984" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.120368 -0.736195 0.659984 0.0944669 -0.832282 0.745114" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.120368 -0.736195 0.659984 0.196365 -0.8284 0.709364" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.012" fromto="0.01 -0.5 0.297499 0.0532496 -0.445356 0.451811" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.0069282" fromto="0.0532496 -0.445356 0.451811 0.0499771 -0.353786 0.502256" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.0499771 -0.353786 0.502256 0.0371295 -0.282044 0.499426" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.0499771 -0.353786 0.502256 0.0365329 -0.271918 0.501024" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="0.0532496 -0.445356 0.451811 0.08174 -0.326498 0.504266" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.08174 -0.326498 0.504266 0.085335 -0.234962 0.512219" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.08174 -0.326498 0.504266 0.107763 -0.247992 0.50637" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.0532496 -0.445356 0.451811 0.0821378 -0.430352 0.567215" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.0821378 -0.430352 0.567215 0.0762066 -0.402722 0.656157" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.0821378 -0.430352 0.567215 0.0819271 -0.421937 0.656874" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.0821378 -0.430352 0.567215 0.0733694 -0.384193 0.626088" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.297499 -0.0445355 -0.472103 0.442537" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="-0.0445355 -0.472103 0.442537 -0.113992 -0.385358 0.481377" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.113992 -0.385358 0.481377 -0.134215 -0.30335 0.521043" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.113992 -0.385358 0.481377 -0.173869 -0.352397 0.510593" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="-0.0445355 -0.472103 0.442537 -0.0694762 -0.368944 0.501097" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.0694762 -0.368944 0.501097 -0.112453 -0.327677 0.551009" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.0694762 -0.368944 0.501097 -0.0883383 -0.290768 0.496997" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.0445355 -0.472103 0.442537 -0.0962235 -0.386265 0.497043" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.0962235 -0.386265 0.497043 -0.101327 -0.315913 0.505309" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.0962235 -0.386265 0.497043 -0.100647 -0.310352 0.518489" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.012" fromto="0.01 -0.5 0.297499 -0.0104119 -0.581292 0.471541" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00848528" fromto="-0.0104119 -0.581292 0.471541 0.000518272 -0.623251 0.597926" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.006" fromto="0.000518272 -0.623251 0.597926 -0.0086837 -0.683127 0.653624" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.006" fromto="0.000518272 -0.623251 0.597926 -0.029447 -0.6699 0.658537" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00848528" fromto="-0.0104119 -0.581292 0.471541 0.0471274 -0.680893 0.566445" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.006" fromto="0.0471274 -0.680893 0.566445 0.117903 -0.71359 0.646141" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.006" fromto="0.0471274 -0.680893 0.566445 0.0804122 -0.772842 0.601048" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.003" fromto="0.0762066 -0.402722 0.656157 0.014322 -0.351774 0.647642" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0792035 0.0290412 0.001" pos="-0.21587 -0.325367 0.526188" quat="0.046495 0.13299 0.208553 0.967811" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0465591 0.0153087 0.001" pos="0.141626 -0.421361 0.639504" quat="0.991568 -0.0327176 -0.12278 0.0254669" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0544061 0.0169105 0.001" pos="-0.141243 -0.310437 0.506745" quat="0.198364 -0.0113608 -0.320068 0.926326" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.119165 0.0441343 0.001" pos="0.195548 -0.173272 0.466969" quat="0.952808 0.0538068 0.190012 0.23056" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.111761 0.0339909 0.001" pos="0.0444864 -0.787246 0.604627" quat="0.770155 -0.341448 0.407299 -0.352678" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0887658 0.0396752 0.001" pos="0.279201 -0.683475 0.766258" quat="0.803152 -0.443484 0.364157 -0.160186" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0548075 0.0176206 0.001" pos="-0.105463 -0.283304 0.581413" quat="0.821144 -0.177932 -0.539162 0.0580285" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0677438 0.0269062 0.001" pos="0.192625 -0.53173 0.785342" quat="0.843778 0.103508 -0.207718 0.483919" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0526101 0.0201822 0.001" pos="-0.16016 -0.306858 0.507442" quat="0.211794 -0.0638087 -0.155081 0.96282" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0782081 0.024553 0.001" pos="-0.0127394 -0.783643 0.766765" quat="0.0215446 -0.22295 0.0606136 -0.972705" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0634165 0.0216971 0.001" pos="0.126219 -0.487519 0.618776" quat="0.883971 0.00755347 -0.186998 -0.428451" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.113097 0.0352152 0.001" pos="0.0690008 -0.713842 0.764536" quat="0.191614 -0.521926 -0.2848 -0.780875" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.096744 0.0349241 0.001" pos="0.00170865 -0.17718 0.465801" quat="0.349412 -0.0610264 0.451419 0.818785" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0847287 0.0261753 0.001" pos="0.1043 -0.590385 0.889735" quat="0.119327 -0.482577 0.341376 -0.797711" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0889675 0.0351264 0.001" pos="0.159968 -0.256612 0.548724" quat="0.93394 -0.0315313 -0.231027 0.270903" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0458572 0.0163145 0.001" pos="0.0387978 -0.852664 0.73299" quat="0.198697 -0.0361873 0.61045 -0.765872" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0734547 0.0317044 0.001" pos="0.081756 -0.305171 0.589558" quat="0.656421 -0.337306 -0.0589059 0.67221" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.068961 0.0294912 0.001" pos="0.118248 -0.352327 0.616652" quat="0.843211 -0.0674089 -0.133856 0.51627" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0543063 0.0232567 0.001" pos="-0.0425959 -0.61376 0.686655" quat="0.338318 0.450534 -0.0241999 0.825818" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0742107 0.0270469 0.001" pos="-0.0205382 -0.746279 0.619092" quat="0.660666 0.292316 -0.0560297 -0.689153" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0955505 0.030818 0.001" pos="-0.187696 -0.263709 0.550436" quat="0.11905 0.308533 0.443922 0.832807" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0921679 0.0381754 0.001" pos="0.0195091 -0.771395 0.825261" quat="0.152576 0.490362 -0.141116 0.846376" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0474407 0.015 0.001" pos="0.0509488 -0.740485 0.630627" quat="0.462068 -0.3177 -0.0163102 -0.827825" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.113626 0.0400974 0.001" pos="0.198152 -0.173182 0.512698" quat="0.920664 0.301539 0.0753306 0.236173" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.061679 0.0248615 0.001" pos="0.0218024 -0.829884 0.695229" quat="0.410383 0.11926 0.304852 -0.851134" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0655838 0.0225692 0.001" pos="0.0310202 -0.834134 0.583799" quat="0.43112 0.0875911 0.0662904 -0.895583" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.097868 0.039155 0.001" pos="-0.166441 -0.261267 0.421044" quat="-0.0399687 -0.390396 -0.418598 0.819005" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.116158 0.0484017 0.001" pos="-0.0119594 -0.25707 0.563556" quat="0.90845 0.102992 -0.213981 0.343981" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.100915 0.0356909 0.001" pos="0.0504523 -0.191949 0.581148" quat="0.691354 0.283067 -0.246952 0.617186" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0614957 0.0230215 0.001" pos="-0.127893 -0.314405 0.575142" quat="0.476923 0.287465 -0.494195 0.667592" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0618542 0.0257411 0.001" pos="0.117451 -0.486173 0.67188" quat="0.840249 -0.157901 -0.100922 -0.508786" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0754448 0.0269688 0.001" pos="0.0837587 -0.837081 0.664705" quat="0.602944 0.443173 -0.00741804 -0.663326" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0535096 0.019683 0.001" pos="0.187214 -0.479721 0.807363" quat="0.857839 -0.0265786 0.103149 0.502759" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0616723 0.0242333 0.001" pos="-0.0300276 -0.660372 0.723661" quat="0.404781 0.443806 -0.329862 0.728272" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.052873 0.0236065 0.001" pos="-0.160756 -0.261993 0.474226" quat="0.443542 -0.328245 0.173964 0.815636" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0928314 0.0279631 0.001" pos="0.134061 -0.890399 0.668179" quat="0.792727 0.110977 0.192873 -0.56751" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0626417 0.0231269 0.001" pos="-0.179936 -0.350155 0.529088" quat="0.102273 0.0825546 0.0338797 -0.990746" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.121706 0.0371546 0.001" pos="0.210453 -0.387003 0.681516" quat="0.962571 -0.208543 -0.137698 0.104909" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0673801 0.0243317 0.001" pos="0.149123 -0.877753 0.739055" quat="0.53289 0.0676759 -0.514823 -0.668136" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0898533 0.0309648 0.001" pos="0.0508601 -0.701187 0.711864" quat="0.849671 0.37698 -0.365568 -0.048016" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.111134 0.0403157 0.001" pos="-0.0437464 -0.285677 0.61215" quat="0.755685 -0.385201 -0.529676 -0.00169731" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0797264 0.035353 0.001" pos="-0.0952641 -0.665373 0.657652" quat="0.119035 -0.092457 -0.598939 -0.786482" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0627574 0.020834 0.001" pos="-0.161572 -0.295835 0.552229" quat="0.205245 0.246708 -0.0437686 0.946094" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0760767 0.0248998 0.001" pos="0.0882821 -0.332758 0.662547" quat="0.730844 -0.025635 -0.122903 0.670898" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0634004 0.0264037 0.001" pos="-0.132921 -0.290794 0.444825" quat="0.579528 -0.327632 0.214523 0.714692" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.117839 0.0493598 0.001" pos="0.171142 -0.198066 0.429509" quat="0.874417 -0.248597 0.253294 0.330811" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0864521 0.034953 0.001" pos="0.213682 -0.548324 0.873263" quat="0.743917 -0.127183 -0.538994 0.374027" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.121315 0.0484679 0.001" pos="-0.0668155 -0.787648 0.588218" quat="0.422718 0.328761 -0.0858801 -0.840149" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0958373 0.0419869 0.001" pos="0.180562 -0.443834 0.630888" quat="0.961881 -0.156905 -0.187766 -0.122103" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0421888 0.017468 0.001" pos="0.12935 -0.389913 0.632514" quat="0.93609 -0.260717 -0.155348 0.177843" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0611835 0.0250255 0.001" pos="0.0111009 -0.399005 0.673051" quat="0.0691756 0.174284 0.537129 0.822394" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0728833 0.0257003 0.001" pos="0.00988334 -0.235804 0.508405" quat="0.283899 0.032757 0.101105 0.952946" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0501602 0.0181596 0.001" pos="0.17954 -0.795937 0.719449" quat="0.986779 -0.146331 0.0347107 -0.060407" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.124203 0.0399365 0.001" pos="0.157722 -0.181694 0.410836" quat="0.864027 0.121827 0.446022 0.1992" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.122314 0.05 0.001" pos="0.271483 -0.810096 0.822843" quat="0.827651 -0.297521 -0.467759 -0.0876197" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.108977 0.0466799 0.001" pos="-0.0862527 -0.267192 0.38325" quat="0.687696 -0.115469 0.611208 0.374387" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0408263 0.0159526 0.001" pos="0.0679438 -0.740331 0.571098" quat="0.751263 0.156542 -0.0425825 -0.639754" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0635917 0.0214504 0.001" pos="0.261058 -0.797735 0.69775" quat="0.90596 -0.410326 -0.0203777 0.102243" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.084564 0.033973 0.001" pos="0.0704504 -0.776245 0.701393" quat="0.504105 -0.201571 -0.312592 -0.779444" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0433114 0.0180011 0.001" pos="0.0441809 -0.415448 0.661429" quat="0.436521 -0.222553 -0.467254 -0.73593" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.117254 0.046797 0.001" pos="0.0211521 -0.531401 0.696891" quat="0.372861 -0.362184 0.326706 -0.789342" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.123999 0.044284 0.001" pos="0.290822 -0.799903 0.807274" quat="0.833098 0.381739 -0.302802 0.261791" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.053198 0.018437 0.001" pos="0.151555 -0.830649 0.681837" quat="0.825659 0.275693 0.240077 -0.429701" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0677061 0.0253284 0.001" pos="0.0456392 -0.491383 0.680914" quat="0.528196 -0.0398118 -0.250638 -0.810311" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0509221 0.0164592 0.001" pos="-0.0404787 -0.727839 0.619583" quat="0.291025 0.411597 -0.336372 -0.795454" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0579361 0.0212664 0.001" pos="-0.00811725 -0.262025 0.536232" quat="0.385053 0.128551 -0.360602 0.839747" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.062065 0.0210147 0.001" pos="-0.177049 -0.309602 0.577909" quat="-0.0159183 0.452414 0.0953549 0.886553" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0441624 0.0165063 0.001" pos="0.154418 -0.234861 0.472442" quat="0.900648 -0.288317 0.252996 0.204207" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.114863 0.0409768 0.001" pos="0.0767437 -0.860718 0.505504" quat="0.688273 0.110253 0.444332 -0.562756" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0425957 0.0162198 0.001" pos="0.173625 -0.582142 0.829957" quat="0.396161 0.521385 -0.113899 0.747155" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0736211 0.0318287 0.001" pos="0.161957 -0.842865 0.62354" quat="0.737755 0.0599502 0.399234 -0.541051" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0647283 0.0265223 0.001" pos="0.248059 -0.831518 0.654161" quat="0.846421 -0.408539 0.337134 0.0548479" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.123744 0.0446301 0.001" pos="0.0449006 -0.784614 0.655509" quat="0.772595 -0.402202 0.218839 -0.439817" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.123257 0.0476446 0.001" pos="0.158973 -0.946164 0.700561" quat="0.854331 -0.0583065 0.220468 -0.467025" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0426151 0.0186379 0.001" pos="-0.203299 -0.355129 0.46483" quat="0.113604 -0.35829 0.1947 0.905988" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0919463 0.0381239 0.001" pos="-0.132829 -0.262852 0.428271" quat="0.65455 -0.196612 0.352623 0.639191" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0858465 0.0269195 0.001" pos="0.0836111 -0.234525 0.552454" quat="0.835975 0.0799886 -0.262378 0.475295" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.060997 0.0227563 0.001" pos="-0.015531 -0.746387 0.612958" quat="0.664887 -0.107429 0.480936 -0.561325" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0485413 0.0173109 0.001" pos="0.099992 -0.514251 0.837732" quat="0.198453 0.198386 0.0921726 0.955387" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0454752 0.0168378 0.001" pos="0.145171 -0.232318 0.461513" quat="0.873914 -0.213447 0.366317 0.237754" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0727614 0.0258055 0.001" pos="0.0623269 -0.826682 0.645634" quat="0.28413 0.370646 -0.253156 -0.847233" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0615946 0.0251623 0.001" pos="0.200326 -0.678074 0.75612" quat="0.802735 0.0455192 0.121128 -0.582128" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0442828 0.0172587 0.001" pos="0.0506434 -0.372473 0.666312" quat="0.485945 0.00245239 -0.159479 0.859312" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.108836 0.0451484 0.001" pos="0.153799 -0.746145 0.511318" quat="0.885791 0.331391 0.197235 -0.258171" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.121944 0.0412233 0.001" pos="0.10577 -0.193558 0.607513" quat="0.731654 0.0359433 -0.486168 0.476478" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0966745 0.0340933 0.001" pos="-0.0502094 -0.604928 0.70528" quat="0.477302 0.231927 -0.610763 0.587674" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.106255 0.0474242 0.001" pos="0.195097 -0.893453 0.774001" quat="0.830395 -0.474757 0.0227788 -0.290742" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.112593 0.0390451 0.001" pos="0.259148 -0.518497 0.848428" quat="0.863769 0.0370253 -0.212887 0.455204" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.119817 0.05 0.001" pos="0.188409 -0.494261 0.694167" quat="0.924118 -0.202205 -0.0954201 -0.30986" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0559465 0.0186106 0.001" pos="0.10963 -0.808469 0.804623" quat="0.720471 -0.261735 -0.634835 -0.0969578" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0950202 0.0348276 0.001" pos="-0.0273851 -0.3672 0.666709" quat="0.162741 0.052251 0.0215947 0.985048" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.062378 0.0232782 0.001" pos="0.149623 -0.39148 0.671765" quat="0.985641 -0.0121497 -0.145411 0.0849674" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0466587 0.017375 0.001" pos="0.138042 -0.481842 0.809789" quat="0.589001 0.177031 0.279343 0.737364" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0884557 0.033327 0.001" pos="0.239664 -0.544988 0.872143" quat="0.804044 -0.0720187 -0.399175 0.434726" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.107719 0.0364424 0.001" pos="-0.0430874 -0.22154 0.513105" quat="0.875382 -0.324021 -0.0914628 0.346918" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0706482 0.028013 0.001" pos="0.271487 -0.579801 0.783463" quat="0.959072 0.162647 0.111022 0.203474" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0454743 0.0182319 0.001" pos="0.0260777 -0.288153 0.445886" quat="0.345486 -0.499671 0.191628 0.770874" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.100772 0.0309713 0.001" pos="0.134276 -0.930639 0.698809" quat="0.744252 0.343541 0.00432231 -0.572757" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0833764 0.0258988 0.001" pos="0.293706 -0.645426 0.768748" quat="0.927093 -0.273263 0.252188 -0.0471853" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.117617 0.0411054 0.001" pos="-0.00300449 -0.191947 0.593861" quat="0.523276 0.271226 -0.274452 0.7598" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.074248 0.0329717 0.001" pos="-0.0737266 -0.734503 0.622583" quat="0.353718 0.0940084 0.223267 -0.903437" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.048088 0.0169801 0.001" pos="-0.0610526 -0.676532 0.688179" quat="-0.10568 0.271634 0.507824 0.810655" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0516111 0.0166997 0.001" pos="0.194119 -0.639828 0.717792" quat="0.772412 0.453978 0.00945398 -0.444066" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0831024 0.0267219 0.001" pos="0.0512733 -0.176564 0.532508" quat="0.469935 0.0303281 -0.230185 0.85162" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0570046 0.0219187 0.001" pos="-0.191394 -0.278848 0.488451" quat="0.198823 -0.234723 -0.0645363 0.949321" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.107634 0.0362958 0.001" pos="-0.161211 -0.236479 0.548418" quat="0.734409 -0.109219 -0.299328 0.599265" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.104423 0.0331921 0.001" pos="-0.2637 -0.412777 0.473028" quat="0.236021 0.134638 0.0139361 -0.962275" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0642293 0.0240922 0.001" pos="0.129775 -0.451706 0.679152" quat="0.893555 -0.179708 -0.214686 -0.350962" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0609979 0.021578 0.001" pos="0.0775797 -0.346866 0.667881" quat="0.675038 -0.125383 -0.235073 0.687999" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.049992 0.0218747 0.001" pos="0.235638 -0.668007 0.77777" quat="0.815178 0.32206 0.049235 -0.478892" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0496872 0.0177498 0.001" pos="0.128089 -0.781301 0.743069" quat="0.949666 -0.147136 -0.198127 -0.192952" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.102115 0.0384073 0.001" pos="0.0221004 -0.858998 0.550379" quat="0.448343 0.235072 0.0183253 -0.862203" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.113981 0.0366953 0.001" pos="0.0154312 -0.856463 0.74557" quat="0.295203 -0.212876 0.245977 -0.898351" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0819466 0.0285125 0.001" pos="0.251156 -0.545248 0.829514" quat="0.971513 0.230506 -0.049312 -0.024445" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.117539 0.0448084 0.001" pos="-0.0443141 -0.620457 0.752154" quat="0.438091 0.400053 -0.39726 0.700156" material="leaf"/>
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
    <body name="avocado" pos="0.023188 -0.340595 0.546656" quat="0.996783 -0.0247196 -0.0762459 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0192824 0.0192824 0.0303146" pos="0 0 -0.000728026" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0187016 0.0187016 0.0300852" pos="0 0 0.000957404" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0290426 0.000727214 -0.00179729 0.0528566" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000727214 -0.00179729 0.0528566 0.00290886 -0.00718916 0.0766707" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00290886 -0.00718916 0.0766707 0.00654493 -0.0161756 0.100485" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0322663 -0.0434979 0.532929" xyaxes="-0.999533 0.0305425 0 0.00140908 0.0461134 0.998935" fovy="69.4"/>
  </worldbody>
</mujoco>
