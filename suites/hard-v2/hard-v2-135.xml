<mujoco model="hard-v2-135">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.244671" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.244671 -0.0251579 -0.473898 0.401619" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0251579 -0.473898 0.401619 -0.0973151 -0.461214 0.476698" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0973151 -0.461214 0.476698 -0.116702 -0.423049 0.537539" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0973151 -0.461214 0.476698 -0.118394 -0.420193 0.52678" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.0251579 -0.473898 0.401619 -0.0723678 -0.473595 0.505214" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="-0.0723678 -0.473595 0.505214 -0.0886391 -0.473009 0.583527" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.0723678 -0.473595 0.505214 -0.0741787 -0.456715 0.573066" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.0723678 -0.473595 0.505214 -0.0805204 -0.434774 0.580236" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0251579 -0.473898 0.401619 -0.0375844 -0.37538 0.481424" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.0375844 -0.37538 0.481424 -0.0104833 -0.292607 0.527527" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.0375844 -0.37538 0.481424 -0.0197288 -0.308253 0.521032" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.244671 -0.106962 -0.60616 0.496825" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.106962 -0.60616 0.496825 -0.116306 -0.686758 0.65626" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.116306 -0.686758 0.65626 -0.118331 -0.766511 0.760962" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.116306 -0.686758 0.65626 -0.169282 -0.764603 0.763103" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="-0.106962 -0.60616 0.496825 -0.274887 -0.614171 0.621093" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.274887 -0.614171 0.621093 -0.319179 -0.633995 0.737689" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.274887 -0.614171 0.621093 -0.418153 -0.586146 0.68075" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="-0.106962 -0.60616 0.496825 -0.209972 -0.72011 0.642883" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.209972 -0.72011 0.642883 -0.235501 -0.781243 0.796616" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.209972 -0.72011 0.642883 -0.245412 -0.804276 0.744507" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.209972 -0.72011 0.642883 -0.221414 -0.779572 0.760171" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.012" fromto="0.01 -0.5 0.244671 0.0583066 -0.611048 0.425994" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00848528" fromto="0.0583066 -0.611048 0.425994 0.134527 -0.578561 0.553076" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.134527 -0.578561 0.553076 0.207723 -0.594713 0.645733" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.134527 -0.578561 0.553076 0.223053 -0.571396 0.614158" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.134527 -0.578561 0.553076 0.157945 -0.519035 0.62337" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00848528" fromto="0.0583066 -0.611048 0.425994 0.14352 -0.57969 0.565448" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.006" fromto="0.14352 -0.57969 0.565448 0.150335 -0.55442 0.665729" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.006" fromto="0.14352 -0.57969 0.565448 0.152011 -0.570536 0.670784" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.012" fromto="0.01 -0.5 0.244671 0.0928586 -0.537148 0.506993" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00848528" fromto="0.0928586 -0.537148 0.506993 0.100061 -0.57371 0.694891" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.100061 -0.57371 0.694891 0.0926415 -0.51722 0.82387" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.100061 -0.57371 0.694891 0.0664824 -0.612354 0.820928" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.100061 -0.57371 0.694891 0.141666 -0.607266 0.804112" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00848528" fromto="0.0928586 -0.537148 0.506993 0.140967 -0.597547 0.703186" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.006" fromto="0.140967 -0.597547 0.703186 0.231881 -0.659864 0.829727" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.006" fromto="0.140967 -0.597547 0.703186 0.148379 -0.579751 0.868051" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.003" fromto="0.0960938 -0.543505 0.763856 0.0148117 -0.353303 0.675876" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0412533 0.015 0.001" pos="0.196616 -0.53011 0.561102" quat="0.845905 -0.209733 0.0328051 0.489265" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0921629 0.0299193 0.001" pos="-0.275479 -0.869568 0.738689" quat="0.494905 0.0530325 0.110347 -0.860279" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0962207 0.0307512 0.001" pos="0.202182 -0.672208 0.881698" quat="0.863573 -0.0224173 -0.171651 -0.473578" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0541586 0.0213154 0.001" pos="-0.119204 -0.462868 0.574388" quat="0.461246 -0.489942 -0.203951 -0.711065" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.040054 0.0173225 0.001" pos="-0.309911 -0.682852 0.707543" quat="0.644304 0.222938 -0.29439 -0.669706" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.11203 0.0388052 0.001" pos="-0.192649 -0.33768 0.487142" quat="0.434863 0.0425138 0.458547 0.773836" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0423106 0.0158674 0.001" pos="0.0904716 -0.607623 0.822709" quat="-0.0115952 -0.329542 0.177597 -0.927215" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0856816 0.0342158 0.001" pos="-0.215676 -0.667086 0.767755" quat="0.720817 -0.0398283 -0.474682 0.503502" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0501037 0.0213913 0.001" pos="0.160122 -0.640049 0.887048" quat="0.706713 -0.303239 0.0293832 -0.638545" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.11908 0.05 0.001" pos="0.246607 -0.760023 0.748221" quat="0.71129 -0.395148 0.433057 -0.387797" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0450474 0.0167155 0.001" pos="0.191797 -0.543275 0.849323" quat="0.932066 0.0530012 -0.0517551 0.354634" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0804091 0.0294503 0.001" pos="-0.153622 -0.722879 0.838121" quat="0.422234 0.369825 -0.273516 0.781112" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.048101 0.0207627 0.001" pos="-0.457303 -0.632642 0.66788" quat="0.388441 -0.143025 0.51832 -0.748333" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.101929 0.042212 0.001" pos="-0.196667 -0.49596 0.541045" quat="0.21805 -0.219928 -0.0801485 -0.94745" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.10257 0.0318733 0.001" pos="0.272011 -0.763847 0.792312" quat="0.806646 0.141377 0.0981626 -0.56542" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0750755 0.0316903 0.001" pos="-0.16281 -0.769064 0.755306" quat="0.858903 -0.348055 -0.329031 -0.181331" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0803349 0.0243167 0.001" pos="0.0704703 -0.529018 0.697543" quat="0.245995 0.108767 -0.149843 0.951422" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.112359 0.044274 0.001" pos="0.0438968 -0.416797 0.770317" quat="0.545982 0.0543987 0.224041 0.80545" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0921243 0.0354321 0.001" pos="0.285461 -0.549801 0.535682" quat="0.938685 -0.0359332 0.318345 0.127423" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0480053 0.015 0.001" pos="0.0874255 -0.582228 0.869945" quat="0.0367994 -0.144493 -0.208949 -0.966493" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0614116 0.0229806 0.001" pos="-0.379153 -0.680066 0.726767" quat="0.322766 0.0581226 0.0515629 -0.943284" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0869743 0.0320011 0.001" pos="-0.160158 -0.821817 0.788206" quat="0.8541 0.410543 -0.319312 -0.00278776" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.118799 0.0395975 0.001" pos="0.0395267 -0.297307 0.649965" quat="0.823482 -0.108044 -0.550771 -0.082793" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.074894 0.0298148 0.001" pos="0.014124 -0.473463 0.825009" quat="0.239966 -0.0754568 -0.314262 0.915403" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0990346 0.0381124 0.001" pos="-0.146188 -0.500685 0.609614" quat="0.464053 -0.373971 -0.150254 -0.788812" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0612015 0.0228357 0.001" pos="0.220618 -0.547833 0.646988" quat="0.956556 0.123905 -0.237031 -0.116039" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0849942 0.0351452 0.001" pos="-0.253501 -0.73281 0.72976" quat="0.0478733 -0.00499185 0.15438 0.986838" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.102111 0.0395369 0.001" pos="0.116523 -0.606689 0.889986" quat="0.704205 -0.321187 -0.198005 -0.601438" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.110589 0.0469922 0.001" pos="0.0347253 -0.640522 0.798165" quat="0.453286 -0.203423 -0.269691 -0.824874" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0692507 0.0276494 0.001" pos="-0.403614 -0.512581 0.686335" quat="0.612283 0.130084 -0.0207572 0.779587" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.123458 0.0429794 0.001" pos="0.13521 -0.419569 0.654256" quat="0.669048 -0.0233165 -0.0252362 0.742425" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0721551 0.0282573 0.001" pos="0.0507438 -0.689497 0.7898" quat="0.611307 0.0456782 0.0248064 -0.789685" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.121755 0.0413523 0.001" pos="-0.0775423 -0.859395 0.782014" quat="0.903976 -0.0374367 -0.0968814 -0.414778" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.110524 0.0376314 0.001" pos="-0.352479 -0.852899 0.705553" quat="0.256532 0.0326084 0.419969 -0.869916" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0614957 0.0265699 0.001" pos="0.113638 -0.670211 0.837675" quat="0.897518 -0.0518113 -0.0973114 -0.426974" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0709935 0.0307856 0.001" pos="0.289131 -0.664164 0.76844" quat="0.73864 0.634423 0.0831194 -0.212153" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.105564 0.0463672 0.001" pos="0.230055 -0.642801 0.71105" quat="0.537107 -0.490464 -0.133421 -0.673171" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.118625 0.0441904 0.001" pos="-0.137083 -0.867556 0.789279" quat="0.890794 -0.332607 -0.080305 -0.299014" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.103346 0.0337159 0.001" pos="0.298786 -0.722412 0.761161" quat="0.780789 0.4762 0.0291893 -0.403423" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0643378 0.0208936 0.001" pos="0.164329 -0.654509 0.87508" quat="0.721766 -0.292071 0.0157984 -0.627295" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.105253 0.0358533 0.001" pos="0.242434 -0.506677 0.884617" quat="0.922689 0.199301 -0.00337056 0.33002" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0636308 0.0191208 0.001" pos="-0.463202 -0.551186 0.626611" quat="0.350619 -0.301002 0.251905 0.850298" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0866902 0.0336934 0.001" pos="-0.137968 -0.812546 0.663611" quat="0.70151 -0.0330582 0.266284 -0.660215" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0836419 0.029599 0.001" pos="-0.232856 -0.69668 0.801521" quat="0.501802 0.419935 -0.0705472 0.752909" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.103065 0.0435605 0.001" pos="0.344546 -0.653609 0.794989" quat="0.988298 0.0199995 0.149338 0.0237804" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0950096 0.0364623 0.001" pos="0.0494386 -0.550308 0.705014" quat="0.134624 0.125207 -0.279094 0.9425" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0568179 0.0190816 0.001" pos="-0.191399 -0.828636 0.694376" quat="0.878661 -0.0105751 0.0638751 -0.473037" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0619364 0.0212699 0.001" pos="-0.374342 -0.581229 0.747275" quat="0.347377 -0.144311 -0.502684 0.77834" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0971016 0.040048 0.001" pos="-0.314096 -0.727816 0.652205" quat="0.590474 -0.164338 0.20287 -0.76366" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0916475 0.033192 0.001" pos="-0.078916 -0.259321 0.45614" quat="0.447445 -0.253565 -0.0141712 0.857495" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.10109 0.0433448 0.001" pos="-0.0619514 -0.253904 0.435133" quat="0.503965 -0.326019 0.0317027 0.799203" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.115551 0.0422405 0.001" pos="0.30033 -0.758392 0.778245" quat="0.751846 -0.443715 0.414196 -0.25746" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.117551 0.0404629 0.001" pos="-0.140755 -0.561679 0.602559" quat="0.469898 -0.158305 -0.190435 -0.847272" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.122128 0.0457378 0.001" pos="-0.107063 -0.22478 0.597355" quat="0.357804 0.1408 -0.380648 0.840987" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.046164 0.0189408 0.001" pos="0.228735 -0.61167 0.65984" quat="0.583977 -0.453236 -0.126011 -0.661566" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0748827 0.033614 0.001" pos="-0.0450081 -0.81816 0.755036" quat="0.942108 -0.142519 0.0793048 -0.29297" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0934234 0.0326448 0.001" pos="0.0449978 -0.584401 0.900398" quat="-0.00422492 -0.152432 0.167682 -0.973976" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0757137 0.027347 0.001" pos="-0.296193 -0.540278 0.7044" quat="0.484123 0.488633 0.236625 0.6862" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.122965 0.0443857 0.001" pos="0.0184423 -0.236748 0.416641" quat="0.775844 0.239968 0.513043 0.277971" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0785539 0.0294557 0.001" pos="-0.0620493 -0.73496 0.828706" quat="0.855665 -0.26198 -0.442033 0.0617339" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0946093 0.0394027 0.001" pos="0.0353997 -0.258697 0.440789" quat="0.853925 0.153501 0.42361 0.260395" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.110493 0.0383629 0.001" pos="-0.304924 -0.713558 0.824336" quat="0.405712 0.0354394 -0.606205 0.683123" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.104381 0.0409159 0.001" pos="0.0996706 -0.448316 0.662874" quat="0.521141 0.136412 0.171347 0.82489" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0524385 0.0167498 0.001" pos="-0.122645 -0.793872 0.709947" quat="0.811072 -0.140462 0.161896 -0.544263" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0555376 0.0196662 0.001" pos="-0.107317 -0.401561 0.54684" quat="0.492986 0.130201 0.20905 0.834452" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.106239 0.0395758 0.001" pos="0.0431655 -0.526876 0.896917" quat="0.247659 0.0689622 -0.218563 0.94135" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.12361 0.0417032 0.001" pos="-0.202482 -0.909143 0.674529" quat="0.727681 -0.301157 0.403238 -0.46603" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.117571 0.0373274 0.001" pos="-0.271426 -0.814622 0.701977" quat="0.255567 0.16285 0.118654 -0.945561" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0484619 0.018312 0.001" pos="-0.0580776 -0.752119 0.749742" quat="0.982577 -0.0675292 -0.151707 -0.0834749" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.108184 0.039931 0.001" pos="-0.383715 -0.726024 0.696944" quat="0.441462 0.012676 0.0925932 -0.8924" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0444393 0.015 0.001" pos="0.136932 -0.482541 0.811928" quat="0.926165 0.0916893 0.0248591 0.364956" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0794133 0.0284744 0.001" pos="0.192819 -0.657374 0.898278" quat="0.787003 -0.340551 0.0190519 -0.51409" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0484969 0.018895 0.001" pos="0.210537 -0.581499 0.880901" quat="0.993924 -0.0396955 -0.101093 -0.0178819" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0855277 0.0366688 0.001" pos="0.261808 -0.50215 0.561122" quat="0.813996 -0.368285 0.0319528 0.448057" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0439438 0.015 0.001" pos="-0.417425 -0.557988 0.726722" quat="0.567616 0.320881 -0.373444 0.659839" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0613488 0.0259675 0.001" pos="0.211889 -0.708872 0.763574" quat="0.683415 -0.358978 0.421736 -0.475623" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0740551 0.0281787 0.001" pos="0.189704 -0.510528 0.811897" quat="0.814574 0.292252 0.101005 0.49077" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.103596 0.0336188 0.001" pos="-0.248376 -0.657341 0.757278" quat="0.397815 0.44041 0.0415597 0.803776" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.105885 0.036086 0.001" pos="-0.335477 -0.811477 0.756622" quat="0.146916 -0.0525555 0.177431 -0.971685" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0584188 0.0177459 0.001" pos="-0.0665721 -0.381418 0.496245" quat="0.861506 0.178141 0.118733 0.460407" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0984504 0.0329325 0.001" pos="-0.48705 -0.67617 0.685215" quat="0.442229 0.0280797 -0.101052 -0.890749" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0685477 0.0274847 0.001" pos="0.240815 -0.508618 0.621314" quat="0.996122 0.0607111 0.0161021 0.0616032" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0795069 0.0304289 0.001" pos="-0.250801 -0.729901 0.748235" quat="0.1066 0.000344975 -0.344066 0.932875" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.123144 0.05 0.001" pos="-0.363614 -0.742958 0.831332" quat="0.120562 0.147557 0.145934 0.97077" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0702154 0.029125 0.001" pos="-0.201786 -0.726472 0.852518" quat="0.835327 0.00718188 -0.389329 0.388072" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0792718 0.0257558 0.001" pos="0.230805 -0.614603 0.78169" quat="0.996192 -0.00236781 0.0677817 -0.0547934" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0833951 0.0303398 0.001" pos="0.145681 -0.692194 0.757996" quat="0.768042 0.0453297 0.0229135 -0.638382" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0711356 0.0227609 0.001" pos="-0.279264 -0.750273 0.793424" quat="0.183893 0.48737 0.170965 0.836316" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.057771 0.0215458 0.001" pos="0.0800519 -0.597208 0.833772" quat="-0.0478973 0.34891 0.213634 0.911224" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0541371 0.0201002 0.001" pos="0.0476191 -0.267635 0.499591" quat="0.831891 0.477655 0.276392 0.0583985" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0967981 0.0424557 0.001" pos="0.0998518 -0.600163 0.898484" quat="0.705829 -0.184532 -0.313924 -0.607622" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.105226 0.0392583 0.001" pos="-0.0375956 -0.324058 0.561428" quat="0.792936 -0.223089 -0.0599826 0.563813" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0505501 0.0204655 0.001" pos="0.073638 -0.560178 0.859959" quat="0.650621 0.362318 -0.0892648 0.6614" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.117048 0.0404054 0.001" pos="0.0363791 -0.676755 0.814564" quat="0.32848 -0.229671 0.0452342 -0.915044" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0894136 0.0373459 0.001" pos="-0.119496 -0.732701 0.721174" quat="0.568917 -0.790338 -0.14731 -0.1732" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.051064 0.0179619 0.001" pos="-0.186838 -0.82319 0.75327" quat="0.846298 0.434389 -0.277497 -0.134472" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0448942 0.0157855 0.001" pos="0.0331509 -0.311974 0.542666" quat="0.9547 0.206482 -0.205219 0.061634" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.086159 0.0270256 0.001" pos="0.214655 -0.551092 0.759705" quat="0.949123 -0.237101 -0.0825618 0.190083" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.12212 0.0425686 0.001" pos="0.0459775 -0.739 0.784759" quat="0.604974 0.190496 -0.16238 -0.755877" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.101852 0.0312501 0.001" pos="0.300496 -0.567722 0.587197" quat="0.947546 0.244445 0.197963 0.0566935" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0992649 0.0441856 0.001" pos="0.107944 -0.503506 0.821022" quat="0.747568 0.20291 -0.25177 0.580157" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0478505 0.0187092 0.001" pos="-0.194789 -0.835892 0.751841" quat="0.723274 0.434378 -0.206083 -0.495702" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.123543 0.0372733 0.001" pos="-0.369589 -0.759899 0.818442" quat="0.0486316 0.107114 0.23054 0.965926" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0880809 0.0322654 0.001" pos="0.068641 -0.515437 0.670044" quat="0.206538 0.252678 0.406773 0.853248" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.105996 0.0337366 0.001" pos="0.246672 -0.518 0.84719" quat="0.935476 -0.195342 -0.131456 0.263527" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0493193 0.0162051 0.001" pos="-0.152345 -0.728737 0.807248" quat="0.513178 0.560787 -0.207355 0.615768" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.111972 0.0401002 0.001" pos="0.161912 -0.685671 0.86142" quat="0.911665 0.211322 -0.23565 -0.262067" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.112604 0.0423164 0.001" pos="0.259318 -0.635044 0.76372" quat="0.780632 -0.590825 0.000850306 -0.20381" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.124726 0.0472496 0.001" pos="0.021978 -0.577489 0.710647" quat="0.0768121 -0.191186 0.00436446 -0.978534" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0737797 0.0239467 0.001" pos="0.0795454 -0.43079 0.808373" quat="0.515757 -0.400299 -0.351537 0.670953" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0804111 0.0280127 0.001" pos="0.291433 -0.591483 0.845952" quat="0.788059 -0.475182 -0.311857 0.236453" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0619254 0.0207891 0.001" pos="0.181337 -0.457343 0.585701" quat="0.809488 0.0554076 0.312911 0.493706" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0582573 0.0181503 0.001" pos="0.0342742 -0.567735 0.796469" quat="0.21481 -0.181046 -0.171031 -0.944366" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.104942 0.0439873 0.001" pos="-0.323851 -0.721798 0.746792" quat="0.167326 0.147875 -0.249585 0.942254" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0794513 0.0242137 0.001" pos="0.0253864 -0.234273 0.463061" quat="0.599851 -0.576141 0.0312013 0.554317" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.11013 0.0491103 0.001" pos="-0.44453 -0.513128 0.592885" quat="0.33637 -0.368352 -0.0815733 0.862854" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.106209 0.0383507 0.001" pos="0.293505 -0.493381 0.557995" quat="0.877398 -0.21111 0.148012 0.404596" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0484793 0.0169766 0.001" pos="0.224214 -0.585135 0.798722" quat="0.86606 -0.138113 -0.306607 0.369942" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.106886 0.0444147 0.001" pos="-0.215358 -0.859948 0.67494" quat="0.632515 0.332226 -0.242753 -0.656218" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0982249 0.0335463 0.001" pos="0.199118 -0.67415 0.904579" quat="0.850895 0.0064514 -0.193279 -0.488446" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0599793 0.0261265 0.001" pos="0.160982 -0.490781 0.832271" quat="0.906523 0.363453 -0.01118 0.214459" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0806594 0.0320063 0.001" pos="-0.306014 -0.733512 0.695613" quat="0.0243376 0.114174 -0.112505 0.98677" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.11631 0.0468122 0.001" pos="-0.0526787 -0.777079 0.798793" quat="0.858364 -0.353901 -0.230974 -0.29089" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0738493 0.0290474 0.001" pos="-0.191239 -0.458183 0.547363" quat="0.241102 -0.0656295 -0.532528 -0.808688" material="leaf"/>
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
    <body name="avocado" pos="0.0205314 -0.374629 0.545864" quat="0.996261 -0.0743724 0.0439659 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0216663 0.0216663 0.0376185" pos="0 0 -0.00131719" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.020725 0.020725 0.0372035" pos="0 0 0.0017322" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0369357 -0.00191406 0.000206871 0.0682005" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00191406 0.000206871 0.0682005 -0.00765624 0.000827482 0.0994653" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00765624 0.000827482 0.0994653 -0.0172265 0.00186184 0.13073" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.00306856 -0.100735 0.524298" xyaxes="-0.999682 -0.0252051 0 -0.00349746 0.138716 0.990326" fovy="69.4"/>
  </worldbody>
</mujoco>
