<mujoco model="hard-v1-131">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.270791" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.270791 0.117025 -0.58666 0.47371" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.117025 -0.58666 0.47371 0.2652 -0.660193 0.575422" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.2652 -0.660193 0.575422 0.352161 -0.664648 0.698923" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.2652 -0.660193 0.575422 0.393932 -0.679655 0.623818" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.2652 -0.660193 0.575422 0.379414 -0.748704 0.628601" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.117025 -0.58666 0.47371 0.245929 -0.629579 0.5542" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.245929 -0.629579 0.5542 0.303958 -0.641633 0.64368" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.245929 -0.629579 0.5542 0.313874 -0.634696 0.642155" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.245929 -0.629579 0.5542 0.320772 -0.704138 0.589643" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.270791 -0.0370439 -0.448358 0.449873" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.0069282" fromto="-0.0370439 -0.448358 0.449873 -0.0438507 -0.423385 0.585314" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.0438507 -0.423385 0.585314 -0.0233348 -0.400064 0.663084" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="-0.0438507 -0.423385 0.585314 -0.100718 -0.414447 0.665805" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.0370439 -0.448358 0.449873 -0.0854027 -0.341074 0.531904" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.0854027 -0.341074 0.531904 -0.118801 -0.313168 0.596117" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.0854027 -0.341074 0.531904 -0.115603 -0.310541 0.575862" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.0854027 -0.341074 0.531904 -0.0835307 -0.308968 0.586763" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.0370439 -0.448358 0.449873 -0.058263 -0.441174 0.596697" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.058263 -0.441174 0.596697 -0.103746 -0.40963 0.672696" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.058263 -0.441174 0.596697 -0.110653 -0.390248 0.690179" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.058263 -0.441174 0.596697 -0.0455797 -0.380848 0.68682" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.270791 -0.0523943 -0.602723 0.42374" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="-0.0523943 -0.602723 0.42374 -0.160773 -0.625157 0.469134" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.160773 -0.625157 0.469134 -0.238561 -0.607814 0.493363" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.160773 -0.625157 0.469134 -0.216857 -0.608277 0.510959" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.160773 -0.625157 0.469134 -0.212285 -0.624644 0.528602" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00848528" fromto="-0.0523943 -0.602723 0.42374 -0.154462 -0.616203 0.518067" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.154462 -0.616203 0.518067 -0.220916 -0.581481 0.586204" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.154462 -0.616203 0.518067 -0.212385 -0.656908 0.58827" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.154462 -0.616203 0.518067 -0.248486 -0.653878 0.5435" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.003" fromto="-0.0476039 -0.390475 0.672437 -0.0519179 -0.378006 0.664697" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0587972 0.0218797 0.001" pos="0.445794 -0.716755 0.632962" quat="0.970407 -0.0897482 -0.0506452 0.21838" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0419031 0.015 0.001" pos="0.354901 -0.704981 0.54761" quat="0.882756 0.283081 0.328469 -0.180874" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0575421 0.0229004 0.001" pos="-0.176854 -0.378002 0.665842" quat="0.0807135 -0.158406 -0.108725 0.978045" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.114458 0.0450921 0.001" pos="0.430798 -0.802035 0.644395" quat="0.721213 -0.349626 0.168028 -0.573917" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.117047 0.0397793 0.001" pos="-0.329927 -0.677195 0.531622" quat="0.146854 0.182649 0.318041 -0.918653" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0906697 0.0366129 0.001" pos="-0.279778 -0.694198 0.483719" quat="0.371191 -0.192236 0.4285 -0.801031" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0544334 0.0164756 0.001" pos="-0.164916 -0.571274 0.6159" quat="0.812499 0.201893 -0.436767 0.329118" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0656586 0.0241622 0.001" pos="-0.0505727 -0.471796 0.682955" quat="0.795057 0.0770136 -0.47688 -0.366795" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0472661 0.0204411 0.001" pos="-0.05586 -0.350291 0.624754" quat="0.656921 -0.183735 0.0367906 0.730303" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.103236 0.0330118 0.001" pos="0.379851 -0.741659 0.496623" quat="0.755872 0.441037 0.280187 -0.394511" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.115253 0.0346724 0.001" pos="-0.0298581 -0.381456 0.79186" quat="0.880708 -0.184712 -0.433038 -0.0520828" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0994104 0.0407502 0.001" pos="-0.230522 -0.537477 0.562387" quat="0.593388 0.185027 -0.371389 0.689728" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0691295 0.0274793 0.001" pos="-0.258069 -0.619801 0.417753" quat="0.251389 0.348998 0.47572 -0.767264" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0889572 0.030658 0.001" pos="-0.291006 -0.622715 0.62332" quat="0.106541 0.466764 0.0643618 0.875579" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0774473 0.0272981 0.001" pos="0.275318 -0.737395 0.517671" quat="0.697802 0.0671383 0.336307 -0.628858" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.118752 0.0394868 0.001" pos="0.437119 -0.744149 0.524398" quat="0.787735 0.391198 0.205051 -0.429408" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.111188 0.0444392 0.001" pos="-0.21106 -0.736658 0.584001" quat="0.582099 -0.395739 0.0837801 -0.705359" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.105338 0.0339875 0.001" pos="-0.274665 -0.671188 0.574133" quat="0.379298 -0.338314 -0.216592 -0.833525" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.106546 0.0339465 0.001" pos="-0.197675 -0.452279 0.615538" quat="0.0850672 0.10302 -0.271266 -0.953187" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.109348 0.0402056 0.001" pos="-0.17521 -0.354058 0.653422" quat="0.104549 -0.348403 0.200489 -0.909664" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.116972 0.0483226 0.001" pos="-0.0518817 -0.273946 0.711069" quat="0.838121 -0.142191 -0.178489 0.495457" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.10146 0.0336543 0.001" pos="-0.147208 -0.653919 0.610493" quat="0.836715 -0.0572393 -0.512484 -0.184368" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.063029 0.0281465 0.001" pos="-0.167073 -0.451632 0.648405" quat="0.262488 0.076854 0.146445 -0.950656" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0487984 0.0191336 0.001" pos="0.287325 -0.628999 0.691486" quat="0.370236 0.397019 -0.111595 0.832375" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0438107 0.0169542 0.001" pos="-0.0689246 -0.366614 0.722066" quat="0.913311 -0.079949 -0.342609 0.20516" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0824005 0.0293612 0.001" pos="-0.199959 -0.360785 0.590337" quat="0.218068 0.0576438 -0.38684 -0.894135" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0495176 0.0211094 0.001" pos="-0.13591 -0.425237 0.608476" quat="0.0297029 0.176502 -0.135943 -0.974415" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.113721 0.0450466 0.001" pos="-0.290025 -0.504441 0.514731" quat="0.376393 -0.240793 0.0807163 0.890972" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0857401 0.0338556 0.001" pos="0.413844 -0.618933 0.688537" quat="0.671624 0.497355 -0.141009 0.530731" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0602767 0.0219797 0.001" pos="-0.246839 -0.604952 0.630461" quat="0.385333 0.350245 0.0475123 0.852402" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0513752 0.0154287 0.001" pos="-0.0196164 -0.295361 0.598402" quat="0.919611 0.368481 -0.0436701 0.128959" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0968112 0.0382059 0.001" pos="0.472837 -0.695205 0.646297" quat="0.960953 0.122953 -0.0617001 0.240093" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0464881 0.015 0.001" pos="-0.243507 -0.692264 0.55185" quat="0.385436 0.226638 0.0977529 -0.889111" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0999171 0.0299838 0.001" pos="0.448806 -0.779172 0.542215" quat="0.89508 0.0274569 0.414982 -0.160836" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.1203 0.0495624 0.001" pos="-0.242917 -0.475683 0.504211" quat="0.59072 -0.233974 -0.24751 0.731468" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0744407 0.0330109 0.001" pos="-0.066744 -0.326457 0.667623" quat="0.844615 0.278638 -0.452996 0.061491" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.108011 0.0453485 0.001" pos="-0.0489997 -0.218636 0.60232" quat="0.853679 -0.0784059 -0.183627 0.481005" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0841924 0.0351792 0.001" pos="-0.185117 -0.616337 0.667098" quat="0.743242 -0.171778 -0.642324 0.0741885" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.106009 0.038303 0.001" pos="-0.243884 -0.681871 0.629693" quat="0.370476 -0.407807 0.139619 -0.822768" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0419017 0.015 0.001" pos="-0.0678127 -0.325538 0.612048" quat="0.901447 0.0960039 -0.420099 0.0411439" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.049775 0.021383 0.001" pos="-0.069361 -0.420577 0.726493" quat="0.538756 -0.199631 -0.512323 -0.63829" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0943462 0.0363127 0.001" pos="-0.285104 -0.725879 0.469801" quat="0.431099 0.38303 0.057653 -0.814934" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0711399 0.023943 0.001" pos="0.319636 -0.614392 0.760863" quat="0.455045 0.322714 -0.22321 0.799354" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0733927 0.0262477 0.001" pos="0.359007 -0.827156 0.607051" quat="0.639883 -0.176144 0.334049 -0.669279" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0404861 0.0171637 0.001" pos="0.370003 -0.803329 0.626122" quat="0.546367 -0.341569 0.434358 -0.629402" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0760247 0.0231098 0.001" pos="-0.157313 -0.564469 0.635675" quat="0.836413 -0.0183332 -0.512346 0.193852" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0702725 0.0274297 0.001" pos="0.0130778 -0.322466 0.666271" quat="0.872981 0.286086 0.240679 0.313261" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.10004 0.0434806 0.001" pos="0.383856 -0.849519 0.573673" quat="0.693377 0.199538 0.148841 -0.67621" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0907062 0.0339431 0.001" pos="-0.0413588 -0.261572 0.637209" quat="0.792192 -0.455509 -0.388764 0.1175" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0613194 0.0208277 0.001" pos="0.00756552 -0.416059 0.724588" quat="0.922863 0.0484383 -0.323782 -0.202835" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.097686 0.0423031 0.001" pos="0.449729 -0.675661 0.64901" quat="0.92609 0.328627 0.150636 -0.108031" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0473271 0.0162253 0.001" pos="0.417902 -0.629825 0.607242" quat="0.86729 -0.241095 -0.0187958 0.435118" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.100012 0.0398005 0.001" pos="-0.0585713 -0.292443 0.662598" quat="0.585116 -0.114338 -0.203972 0.776506" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0901174 0.0290458 0.001" pos="-0.235572 -0.723794 0.554616" quat="0.6225 0.041592 -0.248291 -0.741023" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0641623 0.023812 0.001" pos="0.300361 -0.643758 0.631756" quat="0.834963 0.201289 -0.493159 0.13825" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.105008 0.0396335 0.001" pos="0.455676 -0.672897 0.638234" quat="0.957297 -0.14327 -0.131886 0.213689" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0437719 0.0174655 0.001" pos="0.290129 -0.738921 0.611898" quat="0.570997 -0.171389 -0.194043 -0.77906" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0650712 0.0281335 0.001" pos="-0.255923 -0.728834 0.523836" quat="0.640967 -0.107749 0.296099 -0.699912" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.1173 0.0386894 0.001" pos="-0.208032 -0.334577 0.626685" quat="0.260335 -0.187525 0.0411649 0.946237" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.112773 0.0458008 0.001" pos="-0.0311331 -0.38567 0.769032" quat="0.86613 0.148729 -0.431334 0.204082" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0952636 0.032107 0.001" pos="-0.311511 -0.554074 0.52964" quat="0.17692 -0.240603 0.173532 0.938454" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0839259 0.0290982 0.001" pos="0.31813 -0.811133 0.601139" quat="0.635812 -0.118057 0.188608 -0.739075" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.112966 0.0352151 0.001" pos="0.460856 -0.606156 0.66517" quat="0.838715 -0.470384 0.00335969 0.274379" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0829583 0.0263889 0.001" pos="-0.137237 -0.365016 0.694685" quat="0.144735 0.162203 0.0723232 0.973402" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.11344 0.0359553 0.001" pos="0.375348 -0.615946 0.628518" quat="0.952252 -0.0618026 -0.266289 0.135964" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0454372 0.0182649 0.001" pos="0.413203 -0.676742 0.570396" quat="0.906146 -0.066457 0.416672 0.0294475" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0759944 0.0289172 0.001" pos="-0.176854 -0.401555 0.624552" quat="0.1063 -0.14917 0.0986243 0.978122" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.105747 0.0441308 0.001" pos="-0.256906 -0.52319 0.570376" quat="0.510537 0.356897 -0.104659 0.775256" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0712788 0.0240429 0.001" pos="0.0362699 -0.385742 0.677625" quat="0.881846 -0.462813 -0.0889225 0.0156447" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.101173 0.0394337 0.001" pos="0.378898 -0.763768 0.650244" quat="0.781656 -0.370766 0.235694 -0.442714" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0983301 0.037069 0.001" pos="0.458522 -0.736732 0.554422" quat="0.920246 0.220055 0.318424 -0.0577055" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0977061 0.0437696 0.001" pos="0.306936 -0.798851 0.534406" quat="0.674496 -0.0457519 0.392667 -0.623518" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0615893 0.0270475 0.001" pos="-0.281899 -0.597797 0.520715" quat="0.33402 0.0177655 0.354117 0.873336" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0727774 0.0313655 0.001" pos="0.388338 -0.73214 0.701287" quat="0.781521 -0.245069 -0.547938 -0.170088" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0921904 0.0292619 0.001" pos="-0.0627146 -0.301734 0.620789" quat="0.659988 0.078478 0.313994 0.677986" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0540374 0.0189936 0.001" pos="-0.182599 -0.654845 0.648299" quat="0.795976 -0.246487 -0.528095 -0.163653" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.10747 0.0377178 0.001" pos="-0.0690072 -0.294013 0.686205" quat="0.793392 -0.0737904 -0.138762 0.588073" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.085975 0.0332509 0.001" pos="0.0167212 -0.309974 0.654894" quat="0.806933 0.400949 0.314389 0.298762" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.118247 0.0387563 0.001" pos="-0.135031 -0.416945 0.728404" quat="-0.0309147 -0.299596 0.268501 -0.914983" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0421939 0.0151824 0.001" pos="-0.0996306 -0.255672 0.573536" quat="0.796017 0.0773799 0.0833384 0.594494" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0540723 0.0234496 0.001" pos="0.248775 -0.650821 0.676041" quat="0.0947881 -0.440862 0.0074022 -0.892525" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0710115 0.0282845 0.001" pos="-0.304304 -0.617118 0.494185" quat="0.121143 -0.340875 -0.255809 0.896488" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0410785 0.0164255 0.001" pos="-0.100947 -0.256642 0.572196" quat="0.640855 -0.467442 -0.327015 0.513677" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0578038 0.0197975 0.001" pos="-0.123312 -0.478725 0.650383" quat="0.482971 -0.0821295 0.0599876 -0.86971" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0473894 0.0208376 0.001" pos="-0.0488045 -0.321818 0.666882" quat="0.688486 -0.011926 0.220121 0.690935" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0752897 0.0303248 0.001" pos="-0.109322 -0.381052 0.64763" quat="0.643249 -0.311478 -0.252227 -0.652375" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0970654 0.0379107 0.001" pos="-0.15965 -0.699085 0.578345" quat="0.760353 -0.203049 -0.32761 -0.522787" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.103594 0.0451735 0.001" pos="-0.271386 -0.723437 0.457754" quat="0.464669 0.336866 0.151451 -0.804777" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0847096 0.0296492 0.001" pos="0.393111 -0.755523 0.701526" quat="0.833765 -0.100923 0.0497751 -0.54053" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0594393 0.0234266 0.001" pos="0.299968 -0.699609 0.578221" quat="0.850927 -0.0651867 0.0936668 -0.512738" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.106245 0.0343603 0.001" pos="0.423923 -0.654728 0.515944" quat="0.864047 -0.293839 0.354779 0.203011" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0460412 0.0201128 0.001" pos="-0.107731 -0.463017 0.609675" quat="0.357093 0.138122 -0.231506 -0.894322" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0552224 0.0178057 0.001" pos="0.361052 -0.598156 0.707601" quat="0.712457 0.318866 0.0979614 0.61736" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0861166 0.03711 0.001" pos="0.461538 -0.624796 0.572394" quat="0.89506 -0.182113 0.213589 0.34653" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0977403 0.0348162 0.001" pos="0.348718 -0.722031 0.583023" quat="0.87251 -0.222071 0.207597 -0.38251" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0721896 0.0250973 0.001" pos="-0.00385615 -0.292072 0.565386" quat="0.766403 -0.612236 -0.145668 0.128737" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.114697 0.0352295 0.001" pos="-0.299265 -0.573264 0.565377" quat="0.259313 -0.0671605 -0.330219 0.905098" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0653556 0.0199835 0.001" pos="-0.0365018 -0.245603 0.571593" quat="0.863026 -0.21867 -0.0059957 0.45534" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0694571 0.0240361 0.001" pos="0.327452 -0.742845 0.689678" quat="0.659726 -0.27392 0.0361235 -0.698873" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.062769 0.0278857 0.001" pos="-0.266034 -0.600718 0.425839" quat="0.110274 -0.439229 0.0594393 0.889598" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0696445 0.0252504 0.001" pos="-0.266326 -0.687527 0.51299" quat="0.405869 0.110709 -0.030894 -0.906675" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0889042 0.0354018 0.001" pos="0.388721 -0.62598 0.5754" quat="0.974192 -0.108531 0.189707 0.0564088" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0529083 0.018212 0.001" pos="0.357583 -0.763024 0.562923" quat="0.683958 0.409349 0.156371 -0.583252" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.108117 0.0382434 0.001" pos="0.397026 -0.650019 0.556812" quat="0.926135 0.330856 0.180418 -0.0160681" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0782309 0.0318205 0.001" pos="0.375834 -0.803583 0.560726" quat="0.761081 -0.10597 0.471443 -0.432745" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0582015 0.0260794 0.001" pos="-0.163065 -0.409185 0.641062" quat="-0.0187976 0.0989667 -0.197129 -0.975188" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0846275 0.03728 0.001" pos="0.247821 -0.708357 0.679411" quat="0.53144 -0.082216 -0.431126 -0.724529" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.105547 0.0434036 0.001" pos="0.355695 -0.859408 0.602505" quat="0.596883 0.286819 -0.195104 -0.723464" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0911358 0.0340357 0.001" pos="0.404243 -0.614919 0.616138" quat="0.875303 -0.400039 0.0286793 0.27017" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0606225 0.0262233 0.001" pos="-0.214171 -0.583554 0.420463" quat="0.238581 -0.443196 -0.105446 0.857635" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0592017 0.0206191 0.001" pos="-0.0146312 -0.317767 0.662968" quat="0.839828 -0.0568438 0.156407 0.516715" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.091573 0.0291957 0.001" pos="-0.183213 -0.571096 0.684558" quat="0.750105 0.330193 -0.495982 0.286909" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.119464 0.0482613 0.001" pos="0.430865 -0.760628 0.658728" quat="0.898832 0.170241 0.0200162 -0.403385" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0707086 0.0310188 0.001" pos="-0.263469 -0.670022 0.524119" quat="0.0695985 0.288389 -0.326442 -0.897454" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0573756 0.0183442 0.001" pos="-0.133276 -0.336231 0.631712" quat="0.170793 -0.356609 0.0903714 -0.914053" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.122775 0.0448785 0.001" pos="0.321324 -0.548782 0.75445" quat="0.512426 0.413338 0.0844201 0.74796" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.110219 0.044994 0.001" pos="-0.262174 -0.547737 0.418428" quat="0.243247 -0.359836 -0.184934 0.88156" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0983578 0.0324518 0.001" pos="-0.0518494 -0.293431 0.654343" quat="0.615684 0.100053 0.0972286 0.775545" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.100751 0.0364616 0.001" pos="0.342162 -0.749572 0.637512" quat="0.80674 -0.154953 0.121286 -0.55718" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.105476 0.0342367 0.001" pos="-0.269479 -0.506915 0.444843" quat="0.543883 0.168836 0.536455 0.622818" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.138123 -0.343149 0.3" quat="0.945297 0 0 -0.32621" material="board"/>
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
    <body name="avocado" pos="-0.0281228 -0.383149 0.567634" quat="0.991713 -0.10516 -0.0738082 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0207258 0.0207258 0.0294207" pos="0 0 -0.00475731" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0170209 0.0170209 0.0279218" pos="0 0 0.00625619" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.032178 -0.00102739 -0.00173166 0.054257" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00102739 -0.00173166 0.054257 -0.00410958 -0.00692666 0.076336" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00410958 -0.00692666 0.076336 -0.00924655 -0.015585 0.098415" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0595085 -0.0312105 0.609649" xyaxes="-0.996047 -0.0888268 0 0.0104886 -0.117612 0.993004" fovy="69.4"/>
  </worldbody>
</mujoco>
