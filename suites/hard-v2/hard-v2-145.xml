<mujoco model="hard-v2-145">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.318751" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.318751 -0.0476315 -0.454085 0.453208" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0476315 -0.454085 0.453208 -0.0515917 -0.385351 0.553036" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.0515917 -0.385351 0.553036 -0.0117067 -0.322101 0.614473" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.0515917 -0.385351 0.553036 -0.0174245 -0.336335 0.626491" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.0476315 -0.454085 0.453208 -0.0984927 -0.447549 0.56253" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="-0.0984927 -0.447549 0.56253 -0.0905083 -0.430063 0.635948" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.0984927 -0.447549 0.56253 -0.168612 -0.439164 0.610553" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.318751 -0.0872104 -0.609265 0.517771" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00848528" fromto="-0.0872104 -0.609265 0.517771 -0.203982 -0.729291 0.60323" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.203982 -0.729291 0.60323 -0.299329 -0.753759 0.687189" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.203982 -0.729291 0.60323 -0.2969 -0.768187 0.707882" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.203982 -0.729291 0.60323 -0.247364 -0.789 0.724286" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="-0.0872104 -0.609265 0.517771 -0.150409 -0.595837 0.690794" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="-0.150409 -0.595837 0.690794 -0.245811 -0.622549 0.78197" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="-0.150409 -0.595837 0.690794 -0.237029 -0.567615 0.802994" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.012" fromto="0.01 -0.5 0.318751 0.0157762 -0.611342 0.553794" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.0157762 -0.611342 0.553794 -0.0364028 -0.681715 0.73845" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.0364028 -0.681715 0.73845 -0.0387897 -0.693344 0.892112" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.0364028 -0.681715 0.73845 -0.024509 -0.750993 0.843835" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="0.0157762 -0.611342 0.553794 0.0920514 -0.666707 0.718843" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.0920514 -0.666707 0.718843 0.103529 -0.650654 0.847311" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.0920514 -0.666707 0.718843 0.0860232 -0.715484 0.831347" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.0920514 -0.666707 0.718843 0.097845 -0.7144 0.860092" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="0.0157762 -0.611342 0.553794 0.040088 -0.726866 0.667801" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.040088 -0.726866 0.667801 0.0185027 -0.798031 0.735749" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.040088 -0.726866 0.667801 0.0124287 -0.780923 0.771942" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.040088 -0.726866 0.667801 0.00179418 -0.791706 0.732176" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.012" fromto="0.01 -0.5 0.318751 0.0746957 -0.544087 0.545017" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00848528" fromto="0.0746957 -0.544087 0.545017 0.111154 -0.604538 0.717624" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.006" fromto="0.111154 -0.604538 0.717624 0.0889347 -0.617326 0.839137" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.006" fromto="0.111154 -0.604538 0.717624 0.121743 -0.572234 0.84615" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00848528" fromto="0.0746957 -0.544087 0.545017 0.168832 -0.592747 0.650935" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.168832 -0.592747 0.650935 0.190029 -0.618219 0.749291" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.168832 -0.592747 0.650935 0.246226 -0.616214 0.693732" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.168832 -0.592747 0.650935 0.25132 -0.649406 0.712668" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.012" fromto="0.01 -0.5 0.318751 0.0923714 -0.449949 0.509604" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="0.0923714 -0.449949 0.509604 0.0878465 -0.365868 0.607339" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="0.0878465 -0.365868 0.607339 0.108411 -0.342396 0.689395" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="0.0878465 -0.365868 0.607339 0.0414793 -0.314205 0.67131" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.0069282" fromto="0.0923714 -0.449949 0.509604 0.136797 -0.32483 0.604576" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="0.136797 -0.32483 0.604576 0.125434 -0.279542 0.651176" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.004" fromto="0.136797 -0.32483 0.604576 0.171911 -0.281755 0.626017" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.004" fromto="0.136797 -0.32483 0.604576 0.169612 -0.280968 0.623697" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.0069282" fromto="0.0923714 -0.449949 0.509604 0.198034 -0.468499 0.618603" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.004" fromto="0.198034 -0.468499 0.618603 0.238341 -0.47676 0.714556" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.004" fromto="0.198034 -0.468499 0.618603 0.279569 -0.416426 0.679558" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.004" fromto="0.198034 -0.468499 0.618603 0.268923 -0.436051 0.680822" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.003" fromto="0.0780647 -0.354969 0.620834 0.0180434 -0.403714 0.616696" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.104286 0.0357588 0.001" pos="0.117896 -0.819087 0.813364" quat="0.746511 -0.181528 0.207633 -0.605523" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0909581 0.0342953 0.001" pos="-0.0892514 -0.264068 0.655045" quat="0.189042 0.355076 0.591371 0.698902" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0489463 0.0210527 0.001" pos="-0.260901 -0.718066 0.715648" quat="0.732711 -0.0673377 -0.636338 0.231676" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0900089 0.0353436 0.001" pos="-0.000779996 -0.70326 0.88593" quat="0.0174255 0.179348 0.105616 0.977945" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0993986 0.0354467 0.001" pos="0.00948077 -0.322758 0.743378" quat="0.219513 0.139358 -0.589163 0.765036" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0473442 0.0178231 0.001" pos="0.246381 -0.537905 0.723686" quat="0.740434 -0.127451 0.0146763 -0.659772" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0451115 0.015 0.001" pos="0.0846018 -0.285322 0.598553" quat="0.275485 -0.102479 0.13579 0.946133" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0996251 0.0367019 0.001" pos="-0.251567 -0.777925 0.779374" quat="0.654889 -0.456642 -0.388769 -0.459843" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.106816 0.0451267 0.001" pos="-0.340082 -0.548419 0.760594" quat="0.263692 -0.208634 -0.356845 0.87155" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.11152 0.0459579 0.001" pos="0.312046 -0.585181 0.803192" quat="0.621211 0.595051 -0.0962268 0.500751" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0400825 0.015 0.001" pos="0.127333 -0.653293 0.810495" quat="0.886959 0.0973371 -0.233358 0.386489" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.123617 0.0476671 0.001" pos="-0.0278929 -0.903882 0.657789" quat="0.597112 0.180002 0.211299 -0.752602" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0773737 0.0287818 0.001" pos="-0.0439821 -0.753328 0.801866" quat="0.247143 0.433839 -0.0259508 0.866043" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0614385 0.020315 0.001" pos="-0.25378 -0.776201 0.733313" quat="0.784127 -0.153101 -0.498301 -0.336749" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0790957 0.025689 0.001" pos="-0.283712 -0.837023 0.638834" quat="0.582149 -0.0520306 0.25702 -0.769634" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0746766 0.0325708 0.001" pos="0.0169255 -0.259974 0.559564" quat="0.799176 -0.198643 0.217152 0.524123" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0938643 0.0415936 0.001" pos="0.0475291 -0.21835 0.626852" quat="0.623832 -0.331773 -0.107773 0.699389" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.124389 0.05 0.001" pos="0.235851 -0.492324 0.850943" quat="0.949848 0.0842839 0.00860755 0.301017" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0687689 0.0261571 0.001" pos="0.151266 -0.767866 0.835437" quat="0.833775 -0.44073 0.132045 -0.30519" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0617412 0.0200663 0.001" pos="0.0656176 -0.767831 0.806311" quat="0.549008 -0.0460449 0.107963 -0.827535" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.122897 0.0416946 0.001" pos="-0.366365 -0.76339 0.586516" quat="0.119927 0.210379 0.241345 -0.93974" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.108838 0.0329847 0.001" pos="0.188056 -0.734669 0.876835" quat="0.917291 0.0385642 -0.164962 -0.360385" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.114018 0.040767 0.001" pos="0.338597 -0.632389 0.605123" quat="0.905331 -0.195842 0.376658 0.0122417" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.107978 0.0432607 0.001" pos="0.226263 -0.333857 0.714893" quat="0.624723 -0.0670935 -0.389892 0.673204" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.100286 0.030363 0.001" pos="-0.237711 -0.742289 0.79183" quat="0.801956 0.153583 -0.542647 0.197009" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0991655 0.0430958 0.001" pos="0.3687 -0.455552 0.629755" quat="0.973429 -0.0405564 0.184277 -0.129745" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.112904 0.0359911 0.001" pos="0.255533 -0.515384 0.76386" quat="0.726665 -0.180368 -0.46611 -0.471346" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0509445 0.015981 0.001" pos="0.045242 -0.342585 0.615054" quat="0.727305 0.685196 0.017083 -0.035249" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.122403 0.0428516 0.001" pos="-0.271977 -0.914335 0.680589" quat="0.612214 0.151396 0.00990359 -0.775999" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.10904 0.0393808 0.001" pos="0.118441 -0.329389 0.751619" quat="0.813202 0.244248 -0.491111 0.194565" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.112094 0.0494347 0.001" pos="-0.075968 -0.76571 0.814384" quat="0.191389 0.302843 -0.16129 0.919588" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0445222 0.0156482 0.001" pos="0.0120568 -0.661835 0.852173" quat="0.950125 0.129901 -0.120667 0.256569" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.113792 0.0357136 0.001" pos="0.118058 -0.523404 0.860873" quat="0.745665 -0.0197494 -0.0880915 0.660177" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0662488 0.0232762 0.001" pos="-0.0376412 -0.371274 0.626558" quat="0.906876 0.093573 0.0466251 0.408223" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0835774 0.030414 0.001" pos="-0.282243 -0.703968 0.743062" quat="0.469419 0.198751 -0.227468 0.8297" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.106385 0.0348057 0.001" pos="0.0107229 -0.408246 0.720144" quat="0.751854 0.225075 -0.57913 -0.220602" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.107163 0.0473449 0.001" pos="-0.329633 -0.616013 0.748983" quat="0.0674509 0.212056 -0.573553 -0.788365" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0907461 0.0379331 0.001" pos="-0.124766 -0.735241 0.846769" quat="0.110336 -0.188511 -0.271453 -0.937338" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0520546 0.0161731 0.001" pos="0.173001 -0.23251 0.646516" quat="0.891799 -0.243681 -0.0637359 0.375835" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.106495 0.0352319 0.001" pos="0.299868 -0.570848 0.77056" quat="0.963496 -0.153969 -0.120115 0.183144" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0470072 0.0164831 0.001" pos="0.215643 -0.293282 0.668438" quat="0.879565 -0.281076 -0.322226 -0.208644" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0617701 0.0232027 0.001" pos="0.0815599 -0.805699 0.77009" quat="0.937979 -0.0994829 -0.292126 -0.157991" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0561189 0.0175265 0.001" pos="0.12325 -0.633684 0.815233" quat="0.71329 -0.440157 -0.503948 0.208603" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.11137 0.0398603 0.001" pos="0.288888 -0.305688 0.657337" quat="0.955146 -0.244183 -0.10623 -0.129558" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0476602 0.0199645 0.001" pos="-0.223438 -0.634232 0.750541" quat="0.452475 0.120358 -0.398962 -0.788422" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0513295 0.0209447 0.001" pos="0.0428653 -0.627562 0.829568" quat="0.258803 -0.00868828 -0.562392 0.785277" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0586663 0.0179378 0.001" pos="0.310172 -0.417143 0.615177" quat="0.753858 -0.557406 0.19865 0.285543" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.124088 0.0407855 0.001" pos="0.27499 -0.30376 0.611482" quat="0.754696 0.0477448 0.274367 0.594035" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0517298 0.0206 0.001" pos="0.0860062 -0.660442 0.863955" quat="0.67009 0.214994 -0.284714 0.650918" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0632271 0.0269015 0.001" pos="0.259405 -0.638281 0.725452" quat="0.985266 -0.0399211 0.0251234 -0.164395" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0659595 0.0210671 0.001" pos="0.30427 -0.501142 0.678899" quat="0.901664 -0.39108 0.140817 -0.119286" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0544525 0.0168661 0.001" pos="-0.0912088 -0.729708 0.826485" quat="0.310312 -0.132604 0.107086 -0.93523" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0582796 0.0240991 0.001" pos="-0.210899 -0.749649 0.768457" quat="0.805621 0.260374 -0.3575 0.394176" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.103041 0.0353304 0.001" pos="0.233634 -0.597026 0.865576" quat="0.977439 0.14604 -0.130354 -0.0793342" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0544458 0.0225433 0.001" pos="0.123485 -0.660022 0.891644" quat="0.614354 0.555837 0.0628677 0.556473" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0507221 0.0194852 0.001" pos="0.0218804 -0.712508 0.876788" quat="0.95611 0.209282 -0.151999 -0.137664" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0684061 0.0275238 0.001" pos="-0.0633472 -0.766831 0.747269" quat="0.0149047 -0.0171374 -0.516413 -0.856039" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0988596 0.0353185 0.001" pos="-0.0880168 -0.790993 0.721469" quat="0.0337947 -0.0567589 0.599356 -0.797752" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0922271 0.0320593 0.001" pos="-0.0772316 -0.239021 0.631844" quat="0.426132 0.113438 0.0484923 0.89621" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.112877 0.0380808 0.001" pos="-0.258495 -0.829917 0.774563" quat="0.759593 -0.211668 -0.353415 -0.503301" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0608549 0.0207107 0.001" pos="-0.362623 -0.761542 0.646111" quat="0.0644769 0.280436 0.0370868 -0.956986" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0719634 0.026547 0.001" pos="-0.0499524 -0.82559 0.67605" quat="0.384054 0.111189 0.417435 -0.816019" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0946345 0.0363319 0.001" pos="0.026042 -0.779262 0.912961" quat="0.885056 0.111121 -0.160488 -0.422577" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.115706 0.0366469 0.001" pos="0.300504 -0.382784 0.556332" quat="0.869762 0.169958 0.408292 0.218919" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0856201 0.034935 0.001" pos="0.252792 -0.317171 0.607621" quat="0.992352 0.0939349 0.0262168 -0.0756741" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0605137 0.0186621 0.001" pos="0.281942 -0.358301 0.637746" quat="0.741487 -0.232945 0.0885724 0.622967" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0891185 0.0386894 0.001" pos="-0.327823 -0.853488 0.678086" quat="0.582544 0.154302 -0.133368 -0.786795" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0767311 0.0335532 0.001" pos="0.0653195 -0.763627 0.857467" quat="0.99349 0.0510547 -0.0781461 -0.0653007" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.067157 0.0223125 0.001" pos="-0.298953 -0.612097 0.780185" quat="0.265191 0.088581 -0.0168289 -0.959971" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0859728 0.0285374 0.001" pos="-0.0704398 -0.807793 0.770785" quat="0.531384 -0.134678 0.400765 -0.734085" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0578089 0.0208052 0.001" pos="-0.307452 -0.75374 0.745435" quat="0.284909 0.0786291 -0.255736 0.920458" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0921688 0.0304833 0.001" pos="0.290616 -0.728284 0.651682" quat="0.825887 0.0353467 0.324848 -0.459494" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0992677 0.0350978 0.001" pos="-0.303814 -0.527673 0.808267" quat="0.493964 -0.0469061 -0.309956 0.811003" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.118462 0.0451404 0.001" pos="-0.142812 -0.568418 0.882383" quat="0.8547 0.134046 -0.488633 0.112949" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0657538 0.028013 0.001" pos="0.253345 -0.692871 0.684553" quat="0.760954 -0.126154 0.140609 -0.620696" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0751718 0.025224 0.001" pos="0.171325 -0.726862 0.802837" quat="0.930441 -0.306123 -0.0370646 -0.197976" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0562337 0.0178843 0.001" pos="0.310709 -0.424319 0.618275" quat="0.935558 -0.154344 0.29689 0.112985" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0445822 0.0185215 0.001" pos="0.0641516 -0.305986 0.695617" quat="0.351778 0.161091 0.0340718 0.921489" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0826968 0.034287 0.001" pos="0.0255165 -0.70028 0.814223" quat="0.701593 0.181365 -0.385365 0.571286" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0441449 0.0175465 0.001" pos="0.173886 -0.587712 0.781134" quat="0.971225 -0.222354 -0.0848637 0.00890662" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0650057 0.0292177 0.001" pos="0.252294 -0.69405 0.708585" quat="0.692606 -0.255149 0.105949 -0.666311" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0964494 0.0339756 0.001" pos="0.226709 -0.756585 0.730776" quat="0.592888 -0.195117 0.117185 -0.772451" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.117455 0.0407423 0.001" pos="-0.030106 -0.689849 0.858201" quat="0.556572 0.172235 -0.359469 0.728934" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0420164 0.0186867 0.001" pos="0.0927533 -0.313614 0.687651" quat="0.88409 0.0901393 -0.386466 0.246789" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0959719 0.0320089 0.001" pos="-0.192751 -0.59784 0.900157" quat="0.619549 -0.561837 -0.278361 -0.472243" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.117413 0.0458701 0.001" pos="-0.107757 -0.789388 0.739184" quat="0.0432795 -0.0598581 -0.261852 -0.962277" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.116056 0.0446678 0.001" pos="-0.295514 -0.652776 0.716107" quat="0.283017 -0.0204903 0.337576 -0.89751" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0512651 0.0186505 0.001" pos="0.160881 -0.375232 0.66129" quat="0.982287 -0.0350776 -0.0631364 -0.172904" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0777567 0.0346946 0.001" pos="0.218772 -0.695062 0.701253" quat="0.721596 -0.0999866 -0.0991939 -0.677837" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0402538 0.0163891 0.001" pos="0.153339 -0.241774 0.598673" quat="0.599099 -0.200059 0.0874908 0.770326" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0891148 0.0364138 0.001" pos="0.099928 -0.436472 0.721026" quat="0.686433 -0.13971 -0.269619 -0.660755" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0528502 0.0195496 0.001" pos="0.18473 -0.522674 0.69819" quat="0.477038 -0.156482 -0.205809 -0.839994" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.109966 0.0355641 0.001" pos="0.0779177 -0.180481 0.591631" quat="0.381346 -0.405535 -0.22551 0.799538" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0627859 0.0266365 0.001" pos="0.0134736 -0.365586 0.665136" quat="0.832487 -0.146897 -0.433781 -0.311803" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0832584 0.0263997 0.001" pos="-0.229903 -0.569613 0.857572" quat="0.618454 0.392101 -0.305186 0.608796" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0898855 0.0345763 0.001" pos="0.0813473 -0.205429 0.59546" quat="0.492641 -0.198092 0.137146 0.836215" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0964613 0.0423999 0.001" pos="0.0757025 -0.709556 0.785121" quat="0.967803 -0.229877 -0.0777446 -0.0668494" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0549556 0.024412 0.001" pos="-0.239969 -0.740014 0.770583" quat="0.718888 0.14177 -0.41604 0.538527" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.055667 0.018973 0.001" pos="-0.359554 -0.740102 0.691162" quat="0.230486 -0.0597795 0.271413 0.932544" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0847337 0.0367468 0.001" pos="-0.266307 -0.654892 0.834626" quat="0.555691 -0.141725 -0.136092 -0.807837" material="leaf"/>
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
    <body name="avocado" pos="0.0101905 -0.378273 0.542285" quat="0.988302 0.148827 0.0333057 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0203417 0.0203417 0.0239828" pos="0 0 -0.000716852" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0195835 0.0195835 0.023757" pos="0 0 0.00094271" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0226997 0.000298293 -0.00026073 0.0414499" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000298293 -0.00026073 0.0414499 0.00119317 -0.00104292 0.0602001" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00119317 -0.00104292 0.0602001 0.00268464 -0.00234657 0.0789503" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0386132 0.00232295 0.535103" xyaxes="-0.994544 -0.104318 0 -0.00503326 0.0479861 0.998835" fovy="69.4"/>
  </worldbody>
</mujoco>
