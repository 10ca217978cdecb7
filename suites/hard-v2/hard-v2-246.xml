<mujoco model="hard-v2-246">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.318316" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.318316 0.0799725 -0.577849 0.456536" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0799725 -0.577849 0.456536 0.172562 -0.569102 0.526952" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.172562 -0.569102 0.526952 0.226654 -0.522706 0.553242" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.172562 -0.569102 0.526952 0.248714 -0.528743 0.554829" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.172562 -0.569102 0.526952 0.255226 -0.550885 0.543813" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.0799725 -0.577849 0.456536 0.131545 -0.550148 0.569367" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.131545 -0.550148 0.569367 0.138383 -0.512436 0.663358" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.131545 -0.550148 0.569367 0.134235 -0.510891 0.659765" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="0.131545 -0.550148 0.569367 0.127478 -0.519992 0.644481" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.0799725 -0.577849 0.456536 0.132466 -0.569401 0.546886" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.132466 -0.569401 0.546886 0.183233 -0.58023 0.589323" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.132466 -0.569401 0.546886 0.159382 -0.538084 0.618648" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.132466 -0.569401 0.546886 0.145792 -0.569915 0.624837" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.012" fromto="0.01 -0.5 0.318316 0.00312324 -0.425912 0.557655" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="0.00312324 -0.425912 0.557655 -0.0788955 -0.374316 0.706834" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.0788955 -0.374316 0.706834 -0.150078 -0.334973 0.780368" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.0788955 -0.374316 0.706834 -0.118037 -0.385588 0.808801" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.0788955 -0.374316 0.706834 -0.124916 -0.384032 0.826021" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="0.00312324 -0.425912 0.557655 0.0646582 -0.398737 0.692441" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.0646582 -0.398737 0.692441 0.0917457 -0.39875 0.789565" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.0646582 -0.398737 0.692441 0.125267 -0.394329 0.791755" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.00312324 -0.425912 0.557655 -0.0885628 -0.354968 0.687091" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.0885628 -0.354968 0.687091 -0.13644 -0.347281 0.791919" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.0885628 -0.354968 0.687091 -0.126478 -0.308162 0.708558" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="-0.0885628 -0.354968 0.687091 -0.185797 -0.329325 0.741447" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.012" fromto="0.01 -0.5 0.318316 -0.0897615 -0.594868 0.495605" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="-0.0897615 -0.594868 0.495605 -0.207827 -0.672216 0.535586" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.207827 -0.672216 0.535586 -0.26747 -0.712466 0.589558" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.207827 -0.672216 0.535586 -0.257087 -0.755541 0.555956" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="-0.0897615 -0.594868 0.495605 -0.122112 -0.718043 0.61332" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.122112 -0.718043 0.61332 -0.207446 -0.792756 0.685663" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.122112 -0.718043 0.61332 -0.142681 -0.744811 0.733768" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="-0.0897615 -0.594868 0.495605 -0.227978 -0.621113 0.525207" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="-0.227978 -0.621113 0.525207 -0.288534 -0.63504 0.592613" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="-0.227978 -0.621113 0.525207 -0.33211 -0.599333 0.516222" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="-0.227978 -0.621113 0.525207 -0.309733 -0.665763 0.581974" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.003" fromto="0.0646582 -0.398737 0.692441 -0.000143853 -0.412428 0.595681" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0504207 0.0223782 0.001" pos="-0.171999 -0.329671 0.741698" quat="0.110989 -0.296071 -0.0176157 -0.948532" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.112557 0.0399414 0.001" pos="0.145753 -0.644757 0.686569" quat="0.429689 -0.453364 -0.150842 -0.766209" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0838052 0.0276559 0.001" pos="-0.201103 -0.336421 0.799048" quat="0.236961 0.0873891 0.364445 0.896322" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.118222 0.05 0.001" pos="-0.368904 -0.626694 0.39783" quat="0.00127551 0.54828 -0.162006 -0.820452" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0775477 0.0276876 0.001" pos="-0.370237 -0.529697 0.5505" quat="0.39788 0.286775 0.163159 0.856055" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.070911 0.023263 0.001" pos="-0.167253 -0.852398 0.64729" quat="0.731454 0.199568 -0.0562686 -0.649601" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0521611 0.0159051 0.001" pos="-0.321503 -0.749031 0.55639" quat="0.0151779 0.0106031 -0.0634464 0.997813" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.103435 0.036726 0.001" pos="0.173293 -0.685144 0.638476" quat="0.667424 0.176554 -0.477872 -0.543151" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.122043 0.0416291 0.001" pos="-0.264779 -0.434571 0.730134" quat="0.376192 0.157236 -0.316075 -0.856652" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.120323 0.0484155 0.001" pos="-0.151761 -0.223306 0.743791" quat="0.489276 0.324956 0.392997 0.707507" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0668949 0.0204166 0.001" pos="0.0701636 -0.574993 0.650593" quat="0.103137 -0.191339 -0.3311 -0.918218" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.121983 0.05 0.001" pos="-0.0156856 -0.369755 0.836142" quat="0.896016 -0.235645 -0.337913 -0.165656" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0680237 0.0226545 0.001" pos="0.305003 -0.550048 0.501826" quat="0.8738 0.347056 0.258241 -0.22212" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0604802 0.0269872 0.001" pos="0.0984782 -0.516046 0.639627" quat="0.264203 0.36259 0.40037 0.799017" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0479383 0.0189476 0.001" pos="-0.124955 -0.325651 0.849534" quat="0.669063 0.228131 -0.0383699 0.706285" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0582192 0.0242697 0.001" pos="0.0638866 -0.506812 0.659862" quat="0.0575176 0.14157 0.188587 0.970095" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.108773 0.0431052 0.001" pos="-0.221381 -0.354246 0.751214" quat="0.0370408 -0.239336 0.338056 -0.909431" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0539813 0.0173422 0.001" pos="0.167462 -0.63295 0.618467" quat="0.810436 -0.152974 -0.00328241 -0.565492" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0544489 0.01714 0.001" pos="0.150504 -0.386552 0.753039" quat="0.984492 -0.150851 0.00228169 0.0895213" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0632523 0.0224073 0.001" pos="0.100747 -0.440717 0.650954" quat="0.475671 -0.244471 -0.289604 0.793788" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.063901 0.0229253 0.001" pos="0.0597483 -0.400061 0.826101" quat="-0.0250214 -0.436836 0.116461 -0.891619" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.124126 0.05 0.001" pos="0.232041 -0.450852 0.732282" quat="0.909887 0.341168 0.0385335 -0.232862" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.11767 0.0354108 0.001" pos="-0.151368 -0.836095 0.787401" quat="0.706193 -0.403674 -0.327996 -0.480372" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0408586 0.015 0.001" pos="0.0928014 -0.373286 0.831483" quat="0.407972 0.22057 -0.49863 0.732309" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0426377 0.0157476 0.001" pos="-0.288103 -0.716291 0.566937" quat="0.0666249 0.16758 -0.338255 0.923614" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0653656 0.0279175 0.001" pos="-0.219923 -0.770126 0.585809" quat="0.778247 -0.178657 -0.0158603 -0.601799" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.123464 0.05 0.001" pos="-0.173829 -0.216676 0.791798" quat="0.588424 -0.0298279 -0.10629 0.800981" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.118831 0.0396247 0.001" pos="-0.164233 -0.627284 0.794049" quat="0.64767 0.000911435 -0.346772 0.678433" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0477911 0.020584 0.001" pos="0.284286 -0.547209 0.557807" quat="0.956191 -0.211234 0.00673694 -0.202568" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0733678 0.022388 0.001" pos="-0.20399 -0.378742 0.730729" quat="0.163888 0.134991 -0.0353347 -0.97656" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0469818 0.0166038 0.001" pos="0.184333 -0.498447 0.656521" quat="0.966335 0.157621 -0.0693291 0.191171" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.102141 0.0453129 0.001" pos="-0.248808 -0.726224 0.683684" quat="0.0155133 0.0486619 0.127056 0.99058" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0984398 0.0414117 0.001" pos="0.210852 -0.454253 0.489358" quat="0.752646 -0.00493002 0.265949 0.602304" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.106821 0.0344106 0.001" pos="-0.255341 -0.363696 0.771103" quat="0.0856882 0.068118 0.228 -0.967488" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0943313 0.0330004 0.001" pos="-0.359392 -0.614242 0.417017" quat="0.222059 0.510689 0.239036 -0.795455" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.104817 0.0415468 0.001" pos="0.299693 -0.46853 0.464653" quat="0.83561 0.120381 0.48362 0.231031" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0564833 0.0212092 0.001" pos="0.192589 -0.531146 0.667793" quat="0.97103 0.102263 -0.211804 -0.0422079" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0721486 0.0276762 0.001" pos="-0.150321 -0.662449 0.747788" quat="0.647892 0.106181 -0.233697 0.71718" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.112682 0.0436897 0.001" pos="0.117485 -0.625282 0.708065" quat="0.564532 -0.372265 -0.0752707 -0.732842" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.089746 0.028899 0.001" pos="-0.372382 -0.61265 0.420449" quat="0.140411 0.5367 0.0977159 -0.82625" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0725665 0.028185 0.001" pos="-0.161856 -0.802237 0.746829" quat="0.760626 -0.244354 -0.477883 -0.365194" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.102985 0.0414495 0.001" pos="-0.26758 -0.35687 0.665522" quat="0.157551 0.299232 0.134706 -0.931393" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0883403 0.038727 0.001" pos="0.228299 -0.468835 0.667666" quat="0.787748 -0.578422 -0.15476 0.144676" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0743777 0.0291557 0.001" pos="0.100939 -0.474995 0.642991" quat="0.394716 0.131356 -0.0427082 0.908362" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0972326 0.0294875 0.001" pos="-0.246713 -0.351766 0.771526" quat="0.0575054 0.0736367 0.429971 -0.897996" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.103759 0.0349568 0.001" pos="-0.0841354 -0.270526 0.841643" quat="0.831329 0.117457 -0.340947 0.422908" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.119023 0.0433315 0.001" pos="-0.110392 -0.214327 0.81301" quat="0.790474 0.0449537 -0.148045 0.592632" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0473269 0.0196193 0.001" pos="-0.247468 -0.708519 0.643301" quat="0.766283 -0.0855818 -0.630778 -0.0872114" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0717493 0.0239197 0.001" pos="-0.34324 -0.695809 0.563633" quat="0.417108 0.103477 0.180998 -0.88462" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0890665 0.036891 0.001" pos="0.0517269 -0.454478 0.645707" quat="0.324958 0.0219406 0.0133186 0.94538" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0713979 0.027774 0.001" pos="0.306867 -0.569701 0.477152" quat="0.819907 0.355821 0.347449 -0.28359" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0936036 0.0303724 0.001" pos="0.0515612 -0.548649 0.623864" quat="-0.0811842 0.317838 0.441091 0.83536" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0913705 0.0346799 0.001" pos="0.190746 -0.311216 0.780825" quat="0.898414 0.025265 0.0693619 0.432901" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.113695 0.0422015 0.001" pos="-0.249882 -0.402797 0.751995" quat="0.248222 -0.045267 0.40237 -0.88002" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0503647 0.0151706 0.001" pos="-0.182487 -0.393262 0.791286" quat="0.36039 0.119035 -0.298379 -0.875739" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0575121 0.0203751 0.001" pos="0.206828 -0.605048 0.619233" quat="0.955608 -0.147408 -0.00624842 -0.255039" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.107268 0.0476183 0.001" pos="-0.160203 -0.493614 0.79794" quat="0.550659 -0.00619132 -0.0286998 -0.834214" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0781781 0.0248471 0.001" pos="0.0138163 -0.383202 0.838221" quat="0.14013 0.249378 -0.19286 0.938605" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0666966 0.0232325 0.001" pos="0.266933 -0.493077 0.489819" quat="0.856762 -0.158281 0.391146 0.296498" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0879155 0.0344159 0.001" pos="-0.241707 -0.808035 0.585989" quat="0.751461 0.136263 -0.141597 -0.629832" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.067354 0.025303 0.001" pos="0.19561 -0.452676 0.549468" quat="0.600971 0.145002 0.166328 0.768208" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0767878 0.0230614 0.001" pos="-0.370899 -0.605919 0.615178" quat="0.339574 0.226927 0.0752727 0.909686" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.106477 0.0460667 0.001" pos="0.285421 -0.446162 0.499471" quat="0.813659 0.0180297 0.226622 0.535049" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.108761 0.0407616 0.001" pos="-0.0858591 -0.653717 0.791221" quat="0.84827 0.0683517 -0.274328 0.447783" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0937088 0.0406739 0.001" pos="0.120257 -0.415295 0.626196" quat="0.582505 0.291907 0.422858 0.629817" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.084127 0.0345763 0.001" pos="-0.0954766 -0.262696 0.805591" quat="0.805068 0.0356613 -0.216849 0.550972" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0878935 0.0331321 0.001" pos="-0.0770008 -0.270446 0.808061" quat="0.840044 0.111606 -0.21306 0.486288" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0602912 0.0233315 0.001" pos="-0.0935066 -0.287525 0.790648" quat="0.729308 0.389693 0.0077307 0.562307" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.111847 0.0348727 0.001" pos="0.287024 -0.596462 0.518231" quat="0.869153 0.392036 0.240316 -0.182012" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0713016 0.0277842 0.001" pos="-0.313579 -0.716341 0.584634" quat="0.572196 0.126493 -0.118753 -0.801554" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0664572 0.0291211 0.001" pos="0.100867 -0.320698 0.797051" quat="0.668561 -0.00399004 -0.289876 0.684823" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0828402 0.0363703 0.001" pos="-0.0734314 -0.395077 0.844062" quat="0.887755 0.0875557 -0.387724 -0.232154" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0606119 0.0187772 0.001" pos="0.0245078 -0.367775 0.793174" quat="0.272751 0.209813 -0.212749 0.914507" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.114024 0.0429179 0.001" pos="-0.0882026 -0.236299 0.812628" quat="0.781594 0.223627 -0.100084 0.57366" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0405779 0.0150482 0.001" pos="-0.315393 -0.59827 0.56366" quat="0.300146 -0.13444 -0.1094 0.938014" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0613431 0.0272592 0.001" pos="-0.0452322 -0.407545 0.811048" quat="0.926659 -0.122756 -0.275971 -0.223771" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0769334 0.0323795 0.001" pos="0.229357 -0.482099 0.47715" quat="0.752483 -0.26415 0.284947 0.531789" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0888132 0.0268144 0.001" pos="-0.203785 -0.43231 0.781631" quat="0.211362 0.132164 -0.269074 -0.9303" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0904482 0.0352235 0.001" pos="-0.1995 -0.331182 0.773042" quat="0.232821 0.0573961 0.316863 0.917659" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.101563 0.0357003 0.001" pos="0.0559399 -0.348569 0.870441" quat="0.376571 0.275852 -0.376678 0.800134" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0879529 0.0330722 0.001" pos="0.293631 -0.478848 0.476775" quat="0.84743 -0.00197192 0.446653 0.286985" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0472438 0.0155727 0.001" pos="-0.124324 -0.679981 0.71189" quat="0.634505 0.414698 0.0301552 0.651552" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.1052 0.0444861 0.001" pos="-0.255685 -0.759462 0.708438" quat="0.0900666 -0.0172427 -0.0387555 -0.995032" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.085648 0.0327816 0.001" pos="0.0413746 -0.485312 0.612203" quat="0.250587 0.00528671 -0.0350904 0.967443" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.101733 0.0360601 0.001" pos="-0.381466 -0.513407 0.561878" quat="0.465321 0.138796 -0.153785 0.860559" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.112862 0.0447434 0.001" pos="-0.0771155 -0.850024 0.728742" quat="0.770784 -0.382567 0.146666 -0.487876" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0441678 0.0151707 0.001" pos="-0.150491 -0.425833 0.78224" quat="0.385807 -0.0836502 0.298182 -0.869047" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.102162 0.0425561 0.001" pos="0.316048 -0.591299 0.497296" quat="0.954808 0.01424 0.206225 -0.213567" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0711385 0.0231426 0.001" pos="0.288875 -0.562677 0.616004" quat="0.750551 -0.470994 -0.256044 -0.386366" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.082697 0.0254479 0.001" pos="0.292537 -0.543298 0.640924" quat="0.842414 -0.120893 -0.500063 -0.160189" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0403439 0.0159415 0.001" pos="-0.31674 -0.687647 0.585154" quat="0.230687 -0.0406657 0.00108597 0.972177" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0489915 0.0197738 0.001" pos="-0.0708723 -0.410019 0.844487" quat="0.868675 -0.337534 -0.204695 -0.29929" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0756644 0.0278668 0.001" pos="0.168186 -0.579052 0.717155" quat="0.753455 -0.310909 -0.164547 -0.555487" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0667718 0.027803 0.001" pos="-0.115476 -0.309785 0.856571" quat="0.44371 0.594129 0.32159 0.588823" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0582514 0.0178168 0.001" pos="0.127678 -0.582624 0.668856" quat="0.680269 -0.0221286 -0.468582 -0.563183" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.104363 0.0419414 0.001" pos="0.205407 -0.585871 0.700589" quat="0.887084 -0.192537 -0.241554 -0.34302" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.115128 0.0417614 0.001" pos="-0.377876 -0.525026 0.585285" quat="0.433319 0.122342 -0.357174 0.818348" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0708396 0.0295654 0.001" pos="-0.16565 -0.388504 0.844731" quat="0.438126 -0.459313 -0.0633912 -0.770103" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0998023 0.037526 0.001" pos="-0.321414 -0.776696 0.55483" quat="0.669504 -0.0298375 0.208329 -0.712372" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.101133 0.0402115 0.001" pos="-0.228687 -0.35136 0.800319" quat="0.146332 -0.04685 -0.0661123 0.985911" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0707427 0.0263189 0.001" pos="0.298451 -0.558052 0.472422" quat="0.843596 0.269953 0.428614 -0.178218" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0843986 0.0305801 0.001" pos="-0.230484 -0.708352 0.714421" quat="0.16645 0.0160378 -0.396662 0.902605" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0974003 0.0428079 0.001" pos="-0.248713 -0.325543 0.727302" quat="0.0467459 -0.242997 0.0137386 0.968803" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0587476 0.0222141 0.001" pos="0.0915503 -0.529185 0.653777" quat="0.345108 0.11466 -0.272611 0.890751" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.110224 0.0444667 0.001" pos="0.196642 -0.695345 0.563726" quat="0.800617 -0.034252 0.0605868 -0.595121" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0570315 0.0249255 0.001" pos="-0.11588 -0.283178 0.813853" quat="0.781401 -0.134734 -0.32306 0.516615" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0527814 0.0160511 0.001" pos="-0.0694339 -0.723522 0.688856" quat="0.948964 0.211688 -0.218203 0.0839165" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.107662 0.0437917 0.001" pos="-0.36422 -0.766045 0.497149" quat="0.115515 0.223514 0.28625 -0.924532" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0749112 0.0274751 0.001" pos="0.119983 -0.4594 0.617729" quat="0.540787 -0.0596078 -0.155886 0.824437" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0792368 0.0346307 0.001" pos="0.281421 -0.471851 0.585723" quat="0.805283 -0.00818057 -0.283838 0.52047" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0889859 0.0312215 0.001" pos="0.137659 -0.598467 0.715056" quat="0.705741 0.0592095 -0.493067 -0.505281" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0473955 0.0189703 0.001" pos="0.0932763 -0.468897 0.636428" quat="0.474526 0.00858063 0.12518 0.871253" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.123103 0.0473903 0.001" pos="-0.251104 -0.412745 0.78716" quat="0.113038 0.0466043 0.218309 -0.96819" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.102284 0.0393487 0.001" pos="0.164785 -0.666141 0.667004" quat="0.602638 -0.241203 -0.26399 -0.713412" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0585265 0.0261105 0.001" pos="0.103815 -0.444498 0.651236" quat="0.537932 -0.0613582 0.0119384 0.840667" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.114244 0.0457936 0.001" pos="-0.38746 -0.554498 0.571861" quat="0.334738 -0.0723913 0.0368071 0.938805" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0508871 0.0166569 0.001" pos="-0.095996 -0.336824 0.861744" quat="0.74272 0.409679 -0.0758584 0.524191" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.106039 0.0362998 0.001" pos="-0.206345 -0.288244 0.689721" quat="0.308275 -0.248742 0.108123 0.911813" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0498526 0.0197069 0.001" pos="0.109227 -0.447925 0.821052" quat="0.420072 -0.473885 0.207174 -0.745689" material="leaf"/>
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
    <body name="avocado" pos="0.0274418 -0.389454 0.519708" quat="0.992671 0.0680352 -0.0998808 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0212689 0.0212689 0.0273022" pos="0 0 -0.0038059" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0179272 0.0179272 0.0261031" pos="0 0 0.00500501" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0291081 -0.00129533 -0.0013471 0.0468476" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00129533 -0.0013471 0.0468476 -0.0051813 -0.00538838 0.064587" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.0051813 -0.00538838 0.064587 -0.0116579 -0.0121239 0.0823265" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0099589 -0.000593079 0.568083" xyaxes="-0.999215 -0.0396084 0 0.00668604 -0.168671 0.98565" fovy="69.4"/>
  </worldbody>
</mujoco>
