<mujoco model="hard-v2-257">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.280089" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.280089 0.00256898 -0.42215 0.437493" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.00256898 -0.42215 0.437493 0.0159289 -0.325753 0.480663" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.0159289 -0.325753 0.480663 0.0298217 -0.274957 0.54361" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.0159289 -0.325753 0.480663 0.0578855 -0.266132 0.492848" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.0159289 -0.325753 0.480663 0.0558133 -0.270925 0.507651" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.00256898 -0.42215 0.437493 -0.0762752 -0.331276 0.507421" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0762752 -0.331276 0.507421 -0.126965 -0.273382 0.520035" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.0762752 -0.331276 0.507421 -0.087011 -0.271332 0.557369" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.00256898 -0.42215 0.437493 -0.0510239 -0.313482 0.503207" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.0510239 -0.313482 0.503207 -0.0501113 -0.26665 0.522448" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.0510239 -0.313482 0.503207 -0.0916408 -0.269856 0.528959" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.280089 -0.0372962 -0.517473 0.42467" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="-0.0372962 -0.517473 0.42467 -0.132453 -0.470039 0.484069" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="-0.132453 -0.470039 0.484069 -0.202517 -0.43312 0.491405" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="-0.132453 -0.470039 0.484069 -0.199865 -0.460738 0.513208" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00848528" fromto="-0.0372962 -0.517473 0.42467 -0.0553224 -0.549448 0.527331" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.006" fromto="-0.0553224 -0.549448 0.527331 -0.104261 -0.563243 0.586288" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="-0.0553224 -0.549448 0.527331 -0.101124 -0.544884 0.582565" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.012" fromto="0.01 -0.5 0.280089 0.0077675 -0.640446 0.515832" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00848528" fromto="0.0077675 -0.640446 0.515832 0.0680328 -0.716317 0.69049" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.006" fromto="0.0680328 -0.716317 0.69049 0.0543557 -0.792352 0.786296" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.006" fromto="0.0680328 -0.716317 0.69049 0.0580169 -0.778013 0.815616" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="0.0077675 -0.640446 0.515832 0.0867655 -0.767191 0.659057" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.0867655 -0.767191 0.659057 0.093089 -0.857338 0.751681" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.0867655 -0.767191 0.659057 0.159526 -0.812664 0.781861" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.0867655 -0.767191 0.659057 0.174654 -0.789533 0.764509" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.012" fromto="0.01 -0.5 0.280089 0.061606 -0.527767 0.45085" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="0.061606 -0.527767 0.45085 0.153778 -0.525067 0.514957" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.153778 -0.525067 0.514957 0.214729 -0.488446 0.56774" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.153778 -0.525067 0.514957 0.216251 -0.497187 0.544102" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.153778 -0.525067 0.514957 0.222775 -0.544958 0.537885" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="0.061606 -0.527767 0.45085 0.104602 -0.55801 0.548095" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.104602 -0.55801 0.548095 0.110296 -0.586023 0.608385" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.104602 -0.55801 0.548095 0.152043 -0.606677 0.600076" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.104602 -0.55801 0.548095 0.132714 -0.596645 0.594277" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="0.061606 -0.527767 0.45085 0.162967 -0.494074 0.544265" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="0.162967 -0.494074 0.544265 0.24295 -0.495837 0.60251" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="0.162967 -0.494074 0.544265 0.254714 -0.446489 0.586721" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="0.162967 -0.494074 0.544265 0.19575 -0.428746 0.605587" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.003" fromto="0.0680328 -0.716317 0.69049 0.00305385 -0.320174 0.655043" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0676789 0.0240669 0.001" pos="0.239905 -0.391803 0.639028" quat="0.67927 0.0934124 -0.425093 0.5909" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.103605 0.040184 0.001" pos="0.146017 -0.313244 0.45785" quat="0.991752 0.0417184 0.113679 -0.0420148" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0693187 0.0277506 0.001" pos="0.210149 -0.611322 0.56641" quat="0.982709 0.00460681 0.156728 -0.0984737" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0925694 0.0313197 0.001" pos="0.269749 -0.564349 0.448285" quat="0.847768 -0.264231 0.459675 0.013082" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.116764 0.0410135 0.001" pos="-0.214847 -0.289347 0.43303" quat="-0.0195687 -0.335955 -0.0555179 0.940037" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0696579 0.0299972 0.001" pos="-0.00279535 -0.217297 0.495718" quat="0.519021 -0.259834 -0.116346 0.805957" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0490871 0.0195727 0.001" pos="-0.234847 -0.429601 0.436182" quat="0.314348 -0.385942 0.503862 0.705944" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.105488 0.042135 0.001" pos="-0.00711586 -0.846716 0.739616" quat="0.43786 0.139345 -0.0908556 -0.88352" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.11012 0.0370069 0.001" pos="0.0195346 -0.921979 0.681952" quat="0.39885 0.235825 -0.136067 -0.875666" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0869457 0.035619 0.001" pos="0.25379 -0.580837 0.657739" quat="0.731422 0.134866 -0.459804 -0.485194" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.116081 0.0407887 0.001" pos="0.104398 -0.907134 0.747525" quat="0.826793 0.085419 0.122848 -0.542242" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0439588 0.0156796 0.001" pos="0.141055 -0.855565 0.734462" quat="0.729407 0.144843 -0.0661684 -0.665287" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0949204 0.033697 0.001" pos="0.0847228 -0.214918 0.399363" quat="0.503244 -0.607307 0.116578 0.6036" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0522691 0.0232066 0.001" pos="0.109414 -0.294472 0.486909" quat="0.93991 -0.337875 0.0264318 -0.0413718" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.117396 0.0392411 0.001" pos="0.267983 -0.824353 0.714898" quat="0.972936 0.150541 0.140104 -0.105379" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0716567 0.0316692 0.001" pos="0.0837717 -0.796832 0.811064" quat="0.0689415 0.441958 -0.125419 0.885545" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0889847 0.0327182 0.001" pos="0.000351603 -0.229871 0.540265" quat="0.946254 -0.0854725 -0.0265762 0.310792" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0881066 0.0313789 0.001" pos="0.296006 -0.548455 0.508278" quat="0.92324 0.233552 0.105568 -0.286247" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.119121 0.0432859 0.001" pos="-0.209085 -0.301637 0.465761" quat="0.644025 0.246466 0.383537 0.614317" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0652816 0.024953 0.001" pos="-0.015726 -0.773061 0.738035" quat="0.131404 -0.0292792 0.0870798 -0.987063" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0877972 0.0353947 0.001" pos="0.107689 -0.895672 0.772148" quat="0.492407 0.311946 -0.579748 -0.569313" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0665298 0.0211568 0.001" pos="0.16038 -0.822622 0.763961" quat="0.950233 0.149663 -0.262632 0.0753895" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0686507 0.0300941 0.001" pos="0.135644 -0.750373 0.819031" quat="0.524745 0.276033 -0.471298 0.652937" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0767638 0.0293015 0.001" pos="0.259928 -0.416597 0.645561" quat="0.769709 0.00769775 -0.299118 0.56393" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0839994 0.0295027 0.001" pos="0.228664 -0.797514 0.711445" quat="0.963528 -0.232963 0.12946 0.0241395" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0581161 0.0194307 0.001" pos="0.116325 -0.82151 0.784974" quat="0.408546 -0.351801 -0.193383 -0.819713" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0509128 0.022105 0.001" pos="-0.225387 -0.409828 0.434143" quat="0.282869 -0.496482 0.107653 0.813574" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.117849 0.05 0.001" pos="0.352842 -0.44973 0.497226" quat="0.923524 0.128155 0.356032 -0.0626141" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0551625 0.0203817 0.001" pos="0.214042 -0.609943 0.569734" quat="0.915423 0.344448 0.177518 -0.108825" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0546162 0.0183348 0.001" pos="0.198005 -0.729725 0.745811" quat="0.878858 -0.182275 -0.123259 0.423311" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0693629 0.0261099 0.001" pos="-0.230563 -0.516298 0.568555" quat="0.380394 -0.414511 0.0359327 -0.825948" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.103433 0.0371081 0.001" pos="-0.29863 -0.475964 0.545746" quat="0.0770378 -0.29714 0.382826 -0.871331" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.113936 0.0348234 0.001" pos="0.257206 -0.519057 0.424701" quat="0.909796 0.0346256 0.412308 0.0327861" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0497627 0.0189606 0.001" pos="0.110543 -0.7816 0.806717" quat="0.910185 -0.297483 -0.270264 -0.10012" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.108034 0.0412041 0.001" pos="0.000627639 -0.921337 0.715102" quat="0.301179 0.19511 -0.299515 -0.884033" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0461092 0.0164075 0.001" pos="0.127427 -0.637519 0.551827" quat="0.731657 -0.093283 0.352175 -0.57615" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0766777 0.0263705 0.001" pos="0.0267132 -0.585317 0.646045" quat="0.0118922 0.209784 -0.0370353 0.976974" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0836313 0.0278125 0.001" pos="0.290966 -0.541154 0.501817" quat="0.933889 0.184569 0.164807 -0.258116" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0699656 0.0264405 0.001" pos="0.0718387 -0.53563 0.664961" quat="0.403558 0.332915 -0.130196 0.842234" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.111407 0.0385569 0.001" pos="0.248421 -0.544383 0.65308" quat="0.930623 -0.123143 -0.255842 0.230915" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.100192 0.0374155 0.001" pos="0.0238471 -0.209873 0.599954" quat="0.42757 0.422411 -0.164335 0.782142" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.118238 0.05 0.001" pos="0.233748 -0.372885 0.602779" quat="0.80211 0.0815638 -0.10971 0.581317" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0974683 0.0412119 0.001" pos="0.216854 -0.896923 0.739587" quat="0.875742 -0.0977856 0.219672 -0.418639" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.100011 0.0300574 0.001" pos="-0.0119384 -0.202834 0.549367" quat="0.508844 -0.096555 -0.562242 0.644701" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0905056 0.028384 0.001" pos="-0.0352359 -0.210182 0.576242" quat="0.824179 -0.0600597 -0.367896 0.42635" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.122295 0.05 0.001" pos="-0.238235 -0.343747 0.584763" quat="0.585551 0.102234 -0.469634 0.652781" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0535003 0.0183132 0.001" pos="0.00619988 -0.272492 0.542345" quat="0.887081 0.357859 -0.158943 0.24446" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.101171 0.042064 0.001" pos="0.262522 -0.396787 0.65971" quat="0.684313 0.342109 -0.0395926 0.642735" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.07442 0.0256957 0.001" pos="-0.0997781 -0.620112 0.63084" quat="0.422435 -0.57343 0.250431 -0.655752" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.112195 0.0369373 0.001" pos="-0.160563 -0.220199 0.505161" quat="0.243651 -0.0877477 -0.171417 0.950553" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0701605 0.0249532 0.001" pos="0.241062 -0.463253 0.665873" quat="0.880441 0.0461337 -0.435486 -0.181789" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.105035 0.046529 0.001" pos="0.143435 -0.907924 0.655913" quat="0.824185 -0.208435 0.351802 -0.391802" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0925392 0.0366227 0.001" pos="-0.148179 -0.223224 0.45026" quat="0.484369 -0.0501562 0.701564 0.520267" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0723703 0.026763 0.001" pos="-0.106699 -0.46122 0.591681" quat="0.594131 0.267752 0.158364 0.74178" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0849107 0.0367815 0.001" pos="0.254149 -0.552418 0.632449" quat="0.780853 -0.217427 -0.550089 -0.200987" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.101787 0.0420857 0.001" pos="0.294785 -0.590792 0.570298" quat="0.872799 -0.0956328 0.166302 -0.448798" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0754839 0.0235829 0.001" pos="-0.170294 -0.540051 0.534341" quat="0.0489776 -0.203199 -0.277855 0.937608" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0715124 0.0253384 0.001" pos="0.0401639 -0.206163 0.549019" quat="0.639129 0.0540811 -0.462426 0.61217" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.057173 0.0221113 0.001" pos="0.177111 -0.459648 0.613387" quat="0.3891 0.424099 -0.138813 0.805898" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0655456 0.021282 0.001" pos="0.101521 -0.771608 0.848204" quat="0.801886 0.386995 -0.325859 0.317853" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0824465 0.0311159 0.001" pos="0.185048 -0.860221 0.765641" quat="0.948454 0.27657 -0.150745 -0.0349357" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0933561 0.033394 0.001" pos="0.203505 -0.719216 0.74039" quat="0.924811 0.10804 -0.0501939 0.361294" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0422771 0.015 0.001" pos="0.186075 -0.767581 0.805169" quat="0.764192 0.384406 -0.0057453 0.51789" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0422574 0.016454 0.001" pos="0.0118296 -0.272027 0.533133" quat="0.460198 0.351465 -0.2031 0.789582" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.114255 0.0377153 0.001" pos="0.287932 -0.508837 0.676692" quat="0.85358 0.099962 -0.486015 -0.158742" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.046408 0.0154602 0.001" pos="0.2361 -0.509908 0.510106" quat="0.936882 -0.245367 0.244655 0.0468177" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.119676 0.0423899 0.001" pos="0.0148456 -0.812759 0.840677" quat="0.193595 0.420284 -0.163747 0.871246" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0928399 0.0357076 0.001" pos="0.250192 -0.855987 0.725685" quat="0.689914 0.611761 -0.0756259 -0.379537" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0826898 0.0370186 0.001" pos="0.0178945 -0.188726 0.502523" quat="0.513019 -0.425461 -0.225718 0.710525" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0434902 0.0186383 0.001" pos="0.10884 -0.266629 0.521563" quat="0.966777 -0.0303228 -0.253515 -0.0123449" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0820705 0.031938 0.001" pos="0.270636 -0.590692 0.466889" quat="0.82666 0.251309 0.325645 -0.383969" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0445031 0.0192009 0.001" pos="0.256002 -0.418709 0.639325" quat="0.559616 0.44458 -0.281094 0.640441" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0520918 0.0218265 0.001" pos="0.120388 -0.278486 0.495391" quat="0.907263 -0.416883 -0.00545894 -0.0552559" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.100277 0.0401476 0.001" pos="-0.147264 -0.190911 0.500882" quat="0.402601 -0.276718 0.00886399 0.872503" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0756574 0.0263249 0.001" pos="0.111646 -0.269347 0.515248" quat="0.985334 0.0967779 0.0388236 0.135071" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0905194 0.0300417 0.001" pos="0.0114062 -0.870394 0.794936" quat="0.523843 -0.0687456 0.291699 -0.797355" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.102304 0.0447916 0.001" pos="0.282312 -0.449587 0.485896" quat="0.903067 -0.180559 0.273122 0.277981" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.122261 0.05 0.001" pos="0.346512 -0.441052 0.487495" quat="0.921178 -0.0670777 0.378658 0.0595877" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.106341 0.0376168 0.001" pos="0.174169 -0.90784 0.791472" quat="0.582797 -0.397929 0.259514 -0.659282" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0733681 0.0308895 0.001" pos="-0.223766 -0.383419 0.489338" quat="0.539221 0.104886 0.347764 0.759803" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.111395 0.0400618 0.001" pos="0.11236 -0.189469 0.50054" quat="0.908435 -0.0354414 0.172765 0.379002" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0725385 0.0283467 0.001" pos="-0.0184075 -0.838432 0.770637" quat="0.288529 0.033831 0.200261 -0.935683" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.116832 0.0467947 0.001" pos="0.111086 -0.199406 0.480586" quat="0.729269 0.539635 0.375692 0.189253" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0738233 0.0239534 0.001" pos="-0.0775936 -0.633426 0.633751" quat="0.78841 -0.168887 -0.221381 -0.548523" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0588682 0.0218854 0.001" pos="0.143368 -0.711808 0.731236" quat="0.786738 0.151126 -0.141226 0.5816" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0550547 0.0191399 0.001" pos="0.163438 -0.631158 0.601575" quat="0.93382 -0.0852707 0.0828578 -0.337409" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0973062 0.0319534 0.001" pos="-0.184321 -0.581033 0.515482" quat="0.116736 0.216445 0.0479975 -0.968101" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0568114 0.0216082 0.001" pos="0.157454 -0.854326 0.777941" quat="0.654472 -0.121706 -0.121296 -0.736303" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0513771 0.0162281 0.001" pos="0.196319 -0.839396 0.73479" quat="0.774866 0.533046 -0.00998487 -0.339624" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0468485 0.0163246 0.001" pos="0.18399 -0.733112 0.776923" quat="0.78119 0.201037 -0.0938022 0.583547" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.120356 0.0382723 0.001" pos="0.0376085 -0.915044 0.731637" quat="0.658781 0.0643814 0.236991 -0.711125" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0619876 0.0226468 0.001" pos="-0.0131475 -0.2462 0.476823" quat="0.522699 -0.125616 0.0374287 0.842381" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0619844 0.0260781 0.001" pos="0.107066 -0.317531 0.505512" quat="0.972746 -0.190919 -0.0677922 -0.112782" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.103634 0.0396546 0.001" pos="-0.225029 -0.34943 0.523964" quat="0.595242 0.0277443 -0.0670775 0.800261" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.122945 0.049956 0.001" pos="0.27467 -0.549057 0.625986" quat="0.971755 -0.0130789 -0.0995177 0.213581" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.100111 0.0340798 0.001" pos="-0.0787058 -0.64709 0.608951" quat="0.643441 -0.266637 -0.0937289 -0.711409" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0456196 0.015 0.001" pos="0.113139 -0.283239 0.523041" quat="0.941231 0.294817 -0.153598 -0.0597937" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.04115 0.0156462 0.001" pos="0.239792 -0.580639 0.501023" quat="0.839656 -0.0382797 0.38649 -0.379655" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0474359 0.0170118 0.001" pos="0.268185 -0.444066 0.647477" quat="0.645452 -0.439415 -0.530642 -0.329735" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0590038 0.0200183 0.001" pos="0.0938091 -0.82227 0.762245" quat="0.831822 -0.161658 0.174052 -0.501643" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.112835 0.0435125 0.001" pos="-0.0469482 -0.153189 0.517054" quat="0.805998 -0.101657 -0.0273637 0.582481" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0603407 0.0223059 0.001" pos="0.28831 -0.405029 0.533684" quat="0.76752 -0.368195 0.231717 0.4708" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.12335 0.05 0.001" pos="0.0296774 -0.209269 0.628713" quat="0.437226 0.463009 -0.217301 0.739754" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0496963 0.0218361 0.001" pos="0.236651 -0.60803 0.534018" quat="0.769387 0.123619 -0.061367 -0.623695" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.114626 0.0416927 0.001" pos="0.0285273 -0.24143 0.585222" quat="0.725277 -0.637877 -0.25715 0.0309902" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0633561 0.0281229 0.001" pos="-0.224598 -0.383192 0.545802" quat="0.263806 0.527198 0.228139 0.774868" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0455492 0.0201783 0.001" pos="0.207421 -0.830213 0.737764" quat="0.873948 0.237369 0.0711274 -0.418106" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0636226 0.021197 0.001" pos="0.115121 -0.578602 0.668751" quat="0.504523 0.365474 -0.507624 0.59515" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.093836 0.0345454 0.001" pos="0.00705211 -0.221514 0.580074" quat="0.963406 0.0630912 -0.092317 0.243609" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0966742 0.0347739 0.001" pos="-0.275032 -0.50329 0.489199" quat="0.250329 -0.102184 0.361019 -0.892502" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.122842 0.05 0.001" pos="-0.0660395 -0.442596 0.668044" quat="0.770367 0.183843 -0.272052 0.546556" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.111212 0.0389969 0.001" pos="0.00437994 -0.370622 0.606142" quat="0.660896 -0.0783157 -0.626384 -0.405864" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0846442 0.0290041 0.001" pos="0.189799 -0.346857 0.553066" quat="0.661514 0.218096 0.519189 0.495254" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0419078 0.015 0.001" pos="0.280364 -0.424624 0.542798" quat="0.833644 0.262039 0.474699 0.105043" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0564475 0.0216318 0.001" pos="0.219673 -0.815545 0.719251" quat="0.949776 -0.0622209 0.231799 -0.200807" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.059014 0.0205588 0.001" pos="0.0282747 -0.863056 0.785449" quat="-0.0597121 -0.243402 0.41233 -0.875885" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0847534 0.0353415 0.001" pos="0.0366649 -0.829809 0.824495" quat="0.0733242 0.462889 0.0830037 0.87947" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.101484 0.0373527 0.001" pos="0.145644 -0.718894 0.848825" quat="0.673286 0.641036 -0.0928914 0.356554" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.089134 0.0281958 0.001" pos="-0.26279 -0.417068 0.442658" quat="0.176292 -0.408397 -0.130977 0.88599" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0979212 0.0367072 0.001" pos="0.104187 -0.251473 0.397619" quat="0.845428 -0.203346 0.417914 0.263154" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0526068 0.0190177 0.001" pos="-0.234742 -0.517131 0.526403" quat="0.443579 -0.21283 0.187873 -0.850085" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0899937 0.0334209 0.001" pos="0.149288 -0.447855 0.688365" quat="0.100941 -0.553457 -0.120725 -0.817876" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.123516 0.0416298 0.001" pos="0.240628 -0.364802 0.515322" quat="0.772782 -0.104752 0.145884 0.60873" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.106528 0.0323332 0.001" pos="-0.149533 -0.242561 0.432453" quat="0.275973 -0.3519 0.179372 0.87626" material="leaf"/>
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
    <body name="avocado" pos="-0.00984336 -0.330344 0.563228" quat="0.996535 -0.0792255 -0.0253072 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0204342 0.0204342 0.018186" pos="0 0 -0.0069743" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0131599 0.0131599 0.0159886" pos="0 0 0.00917168" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0231603 0.00195028 -0.00048926 0.0459399" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00195028 -0.00048926 0.0459399 0.00780111 -0.00195704 0.0687196" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00780111 -0.00195704 0.0687196 0.0175525 -0.00440334 0.0914993" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0279235 -0.0252015 0.528331" xyaxes="-0.98703 0.160533 0 0.02745 0.168775 0.985272" fovy="69.4"/>
  </worldbody>
</mujoco>
