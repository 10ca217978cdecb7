<mujoco model="hard-v1-085">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.271531" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.271531 -0.0400583 -0.552924 0.408306" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0400583 -0.552924 0.408306 -0.0831201 -0.530467 0.487792" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.0831201 -0.530467 0.487792 -0.121642 -0.540213 0.541823" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.0831201 -0.530467 0.487792 -0.102571 -0.533103 0.548745" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.0831201 -0.530467 0.487792 -0.0899627 -0.484626 0.54341" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.0400583 -0.552924 0.408306 -0.0524832 -0.529599 0.523537" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0524832 -0.529599 0.523537 -0.0656374 -0.542501 0.604435" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.0524832 -0.529599 0.523537 -0.0873023 -0.535702 0.592173" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0400583 -0.552924 0.408306 -0.0181706 -0.599404 0.518274" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.0181706 -0.599404 0.518274 -0.0543333 -0.641591 0.595978" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.0181706 -0.599404 0.518274 -0.0345087 -0.659751 0.587829" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.0181706 -0.599404 0.518274 -0.0391487 -0.612286 0.597977" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.271531 0.0340525 -0.599928 0.451972" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.0340525 -0.599928 0.451972 0.0906503 -0.624559 0.588473" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.0906503 -0.624559 0.588473 0.0884765 -0.643393 0.702548" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.0906503 -0.624559 0.588473 0.159574 -0.651052 0.646735" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.0906503 -0.624559 0.588473 0.118634 -0.69542 0.674275" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.0340525 -0.599928 0.451972 -0.00869154 -0.695205 0.577419" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.00869154 -0.695205 0.577419 -0.0409995 -0.722611 0.676138" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.00869154 -0.695205 0.577419 -0.0516741 -0.73179 0.662371" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.0340525 -0.599928 0.451972 0.0979813 -0.626025 0.579247" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.0979813 -0.626025 0.579247 0.166259 -0.632826 0.635864" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.0979813 -0.626025 0.579247 0.177921 -0.611734 0.66111" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.271531 0.138495 -0.523266 0.51521" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="0.138495 -0.523266 0.51521 0.226903 -0.574007 0.662302" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="0.226903 -0.574007 0.662302 0.305018 -0.650008 0.733566" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="0.226903 -0.574007 0.662302 0.290326 -0.526258 0.779371" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00848528" fromto="0.138495 -0.523266 0.51521 0.262507 -0.617086 0.662406" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.006" fromto="0.262507 -0.617086 0.662406 0.343338 -0.606485 0.768923" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.006" fromto="0.262507 -0.617086 0.662406 0.37607 -0.62862 0.745628" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.012" fromto="0.01 -0.5 0.271531 0.0076501 -0.41907 0.477274" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="0.0076501 -0.41907 0.477274 0.0903104 -0.371393 0.60447" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.0903104 -0.371393 0.60447 0.168715 -0.351036 0.657475" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.0903104 -0.371393 0.60447 0.163214 -0.311894 0.654611" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.0903104 -0.371393 0.60447 0.185702 -0.365316 0.683277" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="0.0076501 -0.41907 0.477274 0.0180983 -0.413405 0.615893" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="0.0180983 -0.413405 0.615893 -0.0219327 -0.403708 0.696373" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="0.0180983 -0.413405 0.615893 0.0283579 -0.343565 0.692439" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.0069282" fromto="0.0076501 -0.41907 0.477274 0.065461 -0.331741 0.577812" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="0.065461 -0.331741 0.577812 0.0874123 -0.303811 0.663553" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="0.065461 -0.331741 0.577812 0.0743156 -0.276906 0.60249" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.004" fromto="0.065461 -0.331741 0.577812 0.109649 -0.310183 0.653926" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.012" fromto="0.01 -0.5 0.271531 -0.126555 -0.473187 0.51654" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00848528" fromto="-0.126555 -0.473187 0.51654 -0.186309 -0.385687 0.67434" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="-0.186309 -0.385687 0.67434 -0.231898 -0.375476 0.792175" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="-0.186309 -0.385687 0.67434 -0.221718 -0.331271 0.714589" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00489898" fromto="-0.186309 -0.385687 0.67434 -0.169398 -0.338512 0.756833" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.00848528" fromto="-0.126555 -0.473187 0.51654 -0.225797 -0.497513 0.653261" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.00489898" fromto="-0.225797 -0.497513 0.653261 -0.322389 -0.484992 0.723965" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.00489898" fromto="-0.225797 -0.497513 0.653261 -0.318907 -0.547154 0.710473" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.00489898" fromto="-0.225797 -0.497513 0.653261 -0.332989 -0.485306 0.704353" material="bark"/>
    <geom name="branch_51" type="capsule" size="0.003" fromto="-0.0199537 -0.404187 0.692394 -0.0264466 -0.355472 0.683295" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.070723 0.0218288 0.001" pos="0.13108 -0.378782 0.630385" quat="0.913602 -0.108648 -0.136947 -0.367115" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.117646 0.0462392 0.001" pos="-0.345651 -0.352611 0.735121" quat="0.0990927 -0.0703544 -0.00676417 0.992565" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.079856 0.030873 0.001" pos="-0.289726 -0.44998 0.802311" quat="0.44037 -0.0354245 -0.0492698 -0.895763" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.103693 0.0321473 0.001" pos="0.363955 -0.566635 0.838897" quat="0.622041 0.33455 -0.363803 0.60728" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0973087 0.040345 0.001" pos="0.197035 -0.325964 0.673819" quat="0.949853 -0.292952 -0.0146948 -0.108362" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0426285 0.0171232 0.001" pos="-0.32685 -0.441773 0.688659" quat="0.493044 0.0170967 0.325746 0.806539" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0870123 0.0268592 0.001" pos="0.0392415 -0.756406 0.693872" quat="0.311691 -0.117107 0.0457101 -0.941831" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0532348 0.0169347 0.001" pos="0.227879 -0.612951 0.618323" quat="0.969206 -0.0136158 0.24575 0.00780383" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0494968 0.0168713 0.001" pos="-0.138661 -0.540345 0.555587" quat="0.101429 0.0749339 0.487848 -0.863772" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0649796 0.0282308 0.001" pos="-0.0869805 -0.608888 0.521031" quat="0.702152 -0.109979 -0.0555736 -0.701283" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.11454 0.0378479 0.001" pos="0.168319 -0.800528 0.617141" quat="0.821693 0.128823 0.186398 -0.522954" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0557386 0.0180731 0.001" pos="-0.304838 -0.610713 0.69916" quat="0.609039 -0.366456 0.388898 -0.586124" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0424414 0.0180364 0.001" pos="0.314095 -0.476303 0.76391" quat="0.82688 -0.152204 0.0638048 0.537617" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.112864 0.0412615 0.001" pos="-0.0119843 -0.501973 0.652621" quat="0.6412 0.433655 0.051831 0.630967" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0885967 0.0346634 0.001" pos="-0.353629 -0.440814 0.638811" quat="0.269283 -0.278135 0.032603 0.921447" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0932992 0.0372005 0.001" pos="-0.0188947 -0.500672 0.609369" quat="0.930393 0.143827 -0.269512 0.202596" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0601652 0.0182867 0.001" pos="0.196131 -0.279341 0.598511" quat="0.842146 -0.229623 0.303968 0.381663" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0796123 0.0320185 0.001" pos="-0.136602 -0.426519 0.765044" quat="0.847415 0.110328 -0.419085 -0.306729" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.100733 0.0309986 0.001" pos="-0.103789 -0.615387 0.669231" quat="0.188759 0.406276 0.0572327 0.892208" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.109323 0.0464235 0.001" pos="-0.0587276 -0.282025 0.639424" quat="0.375546 -0.159935 -0.150515 0.900406" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0403217 0.017994 0.001" pos="0.415765 -0.595624 0.725726" quat="0.911357 0.167914 0.249196 0.281309" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0505157 0.0182105 0.001" pos="0.187018 -0.591776 0.590814" quat="0.891344 -0.271885 0.0826353 0.353208" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.104409 0.0348139 0.001" pos="0.227399 -0.301598 0.57274" quat="0.891862 0.185988 0.371313 0.179214" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0789773 0.0339187 0.001" pos="0.372143 -0.690334 0.755249" quat="0.852935 -0.126341 0.0208862 -0.506066" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0478624 0.0199748 0.001" pos="0.157886 -0.327695 0.712645" quat="0.625 0.225885 -0.548931 0.506977" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.119093 0.0482938 0.001" pos="0.180935 -0.423812 0.76343" quat="0.555688 -0.520302 -0.165119 -0.627082" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.107635 0.0459298 0.001" pos="-0.168368 -0.433486 0.530281" quat="0.461349 -0.125697 -0.361836 0.80027" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.115647 0.0353794 0.001" pos="-0.273004 -0.254376 0.786995" quat="0.549261 -0.151643 -0.263508 0.778383" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0607533 0.0194693 0.001" pos="0.332507 -0.618514 0.794127" quat="0.82932 0.11265 -0.463354 0.291275" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.12181 0.0425763 0.001" pos="-0.0203499 -0.746463 0.616947" quat="0.70022 -0.279992 0.156064 -0.637918" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0685588 0.028347 0.001" pos="0.380372 -0.643439 0.700931" quat="0.979929 0.0667132 0.187356 0.0136497" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0766561 0.0266237 0.001" pos="0.0479525 -0.652503 0.609439" quat="0.956816 -0.00170225 -0.275836 -0.0917341" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.06375 0.0197668 0.001" pos="-0.322486 -0.601184 0.659686" quat="0.593459 0.0103532 0.401784 -0.697329" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.115544 0.0469396 0.001" pos="0.291301 -0.648665 0.607979" quat="0.95114 0.172022 0.181131 -0.181472" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.040277 0.0154496 0.001" pos="-0.0902144 -0.732871 0.657406" quat="0.104223 0.0911225 -0.256327 -0.956625" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0582575 0.0247434 0.001" pos="0.104993 -0.242684 0.54917" quat="0.832107 -0.16642 0.316683 0.423808" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.079847 0.0265611 0.001" pos="-0.00989577 -0.434095 0.549058" quat="0.90526 0.320296 0.0633028 0.271861" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0454401 0.0188941 0.001" pos="-0.0088012 -0.657365 0.631133" quat="0.932125 -0.0138462 -0.327282 -0.154394" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0448924 0.0155336 0.001" pos="-0.118895 -0.47706 0.562154" quat="0.554929 0.236164 0.132995 0.786507" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0581552 0.0243249 0.001" pos="-0.318009 -0.42582 0.762921" quat="0.661429 0.249083 -0.178391 0.684577" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.08517 0.0285118 0.001" pos="-0.140785 -0.724598 0.669119" quat="0.00984008 0.0330373 -0.021339 -0.999178" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.112703 0.037536 0.001" pos="0.180149 -0.740281 0.571865" quat="0.89746 0.020848 0.215732 -0.384176" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.115593 0.0419531 0.001" pos="0.347164 -0.735732 0.789136" quat="0.631727 -0.351991 -0.0343737 -0.689813" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0528708 0.0183217 0.001" pos="-0.109599 -0.360718 0.77678" quat="0.911065 0.339635 -0.218337 -0.0832972" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.067923 0.0296102 0.001" pos="0.0246653 -0.254395 0.659776" quat="0.260749 0.300533 0.455873 0.796159" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.118037 0.0366858 0.001" pos="-0.0742688 -0.740554 0.601524" quat="0.464423 -0.390278 0.494429 -0.622522" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0978743 0.0304228 0.001" pos="0.268461 -0.633687 0.602496" quat="0.948797 -0.199144 0.241123 -0.0445706" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0457489 0.0202348 0.001" pos="0.214565 -0.625693 0.60107" quat="0.811075 0.508642 0.271028 -0.0999187" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0605188 0.0182443 0.001" pos="0.0929468 -0.360986 0.706137" quat="0.576371 -0.254635 -0.307555 -0.712999" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0817055 0.0366697 0.001" pos="-0.0206423 -0.498155 0.609468" quat="0.919549 0.113309 -0.375099 -0.0298489" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0464189 0.019444 0.001" pos="0.372445 -0.555394 0.756337" quat="0.87367 0.0212749 0.0884905 0.47793" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0784684 0.0252397 0.001" pos="0.196971 -0.295034 0.625264" quat="0.869941 0.46236 0.171494 0.00394158" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0495604 0.0196348 0.001" pos="0.26912 -0.466065 0.789128" quat="0.434688 0.383163 0.434153 0.689742" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.112029 0.0365556 0.001" pos="-0.054475 -0.640668 0.749447" quat="0.695797 -0.00953097 -0.512965 0.502636" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0718278 0.0260429 0.001" pos="0.14288 -0.582773 0.72603" quat="0.783364 -0.445556 -0.372443 0.221599" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.120066 0.0406089 0.001" pos="-0.371959 -0.366734 0.671285" quat="0.537294 -0.0724732 0.0599515 0.838134" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.100233 0.0391789 0.001" pos="-0.0842409 -0.39245 0.812668" quat="0.927916 -0.092048 -0.233772 -0.27541" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.119735 0.05 0.001" pos="0.116264 -0.433282 0.686693" quat="0.750263 -0.193834 -0.179814 -0.605971" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0503829 0.020643 0.001" pos="-0.00635017 -0.541776 0.631992" quat="0.925426 -0.311403 -0.20637 -0.0634552" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.067357 0.0203121 0.001" pos="0.221211 -0.547099 0.636817" quat="0.864298 -0.170473 0.0624221 0.469076" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0790731 0.0305222 0.001" pos="0.0160347 -0.622196 0.648067" quat="0.863048 -0.00437182 -0.488856 0.127078" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.120279 0.05 0.001" pos="0.158272 -0.339493 0.791855" quat="0.190765 0.651929 -0.145071 0.71941" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0959847 0.0388848 0.001" pos="0.00858051 -0.605723 0.673145" quat="0.717893 -0.488012 -0.474489 -0.146066" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0918182 0.0394576 0.001" pos="0.360033 -0.601273 0.79163" quat="0.920472 -0.112678 -0.0852705 -0.364367" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.12459 0.0419825 0.001" pos="0.384179 -0.486909 0.724483" quat="0.723972 -0.45789 -0.231155 0.461269" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0663423 0.0200191 0.001" pos="0.229174 -0.501546 0.821051" quat="0.237116 0.318921 -0.120234 0.90973" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.115908 0.0438336 0.001" pos="0.415715 -0.562489 0.769285" quat="0.732503 -0.665102 0.122847 -0.0773772" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.103579 0.0368614 0.001" pos="0.200697 -0.753921 0.61878" quat="0.689129 0.623871 -0.0687844 -0.362153" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0760414 0.0339399 0.001" pos="0.0226344 -0.45761 0.75253" quat="0.85589 -0.0340422 -0.372096 -0.357545" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0506912 0.0152686 0.001" pos="0.399543 -0.582093 0.74523" quat="0.94382 0.192351 0.221945 0.151477" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0418466 0.0180216 0.001" pos="0.173618 -0.659153 0.68482" quat="0.731455 -0.100644 -0.319591 -0.593891" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0921907 0.0295005 0.001" pos="0.0503452 -0.759483 0.706462" quat="0.915288 -0.24197 -0.184123 -0.26419" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.111467 0.0385249 0.001" pos="-0.0191125 -0.569153 0.686187" quat="0.642834 0.445548 -0.251648 0.570022" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0900683 0.0298809 0.001" pos="0.00701018 -0.723667 0.619212" quat="0.86995 0.187374 -0.213876 -0.402908" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0662747 0.0252579 0.001" pos="-0.312354 -0.381462 0.782345" quat="0.0308074 0.0639494 -0.0976452 -0.992687" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0695994 0.0288812 0.001" pos="-0.0136662 -0.541617 0.623375" quat="0.920709 -0.0331963 -0.382805 -0.0682198" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0551865 0.017022 0.001" pos="0.154017 -0.658505 0.669695" quat="0.865594 -0.459535 -0.0169847 -0.198207" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.103658 0.0316119 0.001" pos="0.343089 -0.49953 0.720383" quat="0.768439 0.270499 0.177991 0.551952" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0466679 0.015 0.001" pos="0.120236 -0.369731 0.643286" quat="0.854932 -0.014778 -0.183443 -0.484997" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.112405 0.0442635 0.001" pos="-0.346635 -0.345383 0.705256" quat="0.0455415 0.0276093 0.026172 -0.998238" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0429981 0.0156453 0.001" pos="0.349993 -0.62261 0.757864" quat="0.941963 0.0208198 -0.216732 0.255538" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0616755 0.0198273 0.001" pos="0.0368677 -0.223186 0.562604" quat="0.505744 0.00500916 0.521096 0.6875" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.1246 0.0424023 0.001" pos="-0.0986579 -0.752652 0.531907" quat="0.474419 0.293953 -0.156043 -0.814965" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0713205 0.0296244 0.001" pos="0.146047 -0.577898 0.679897" quat="0.90344 -0.105493 -0.250094 0.331845" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.073841 0.0262998 0.001" pos="-0.147365 -0.391115 0.805221" quat="0.921234 -0.182944 -0.315463 -0.13543" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0733258 0.0324326 0.001" pos="0.213669 -0.478815 0.739084" quat="0.505669 0.0994069 -0.110258 0.849859" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0882595 0.0266134 0.001" pos="0.434755 -0.578108 0.730191" quat="0.863435 -0.444001 0.107065 0.214196" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0656438 0.0246709 0.001" pos="0.366728 -0.620486 0.825315" quat="0.408182 0.524851 -0.396313 0.633132" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.101776 0.0434142 0.001" pos="-0.137598 -0.627311 0.611976" quat="0.037283 0.196316 0.173054 0.964428" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.10587 0.0459015 0.001" pos="0.276442 -0.644708 0.60407" quat="0.854122 0.45408 0.125308 -0.220422" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0781392 0.0321519 0.001" pos="-0.353151 -0.584669 0.637786" quat="0.468155 0.0731717 0.614654 -0.630617" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.123471 0.05 0.001" pos="-0.292292 -0.381582 0.813074" quat="0.0539328 -0.462171 0.19709 -0.862928" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0459956 0.0156828 0.001" pos="0.168586 -0.310477 0.638214" quat="0.971568 -0.197933 0.127762 0.0235454" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.060461 0.0252918 0.001" pos="0.229308 -0.535416 0.813654" quat="0.0670264 0.420587 -0.133512 0.894868" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0807427 0.025218 0.001" pos="-0.118761 -0.703776 0.562084" quat="0.309204 0.260638 -0.182904 -0.896107" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0860192 0.0374832 0.001" pos="0.229824 -0.572463 0.588172" quat="0.939513 -0.0826661 0.217591 0.25127" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0811305 0.0351948 0.001" pos="-0.350364 -0.509517 0.795747" quat="0.398539 -0.500793 -0.308543 -0.703686" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0610866 0.024075 0.001" pos="0.021213 -0.440865 0.744869" quat="0.877691 -0.0211512 -0.385442 -0.283981" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0736647 0.024309 0.001" pos="0.138136 -0.367661 0.698364" quat="0.875049 0.142588 -0.283849 -0.365224" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.104304 0.0327487 0.001" pos="0.264071 -0.691876 0.641385" quat="0.885988 -0.275818 0.192649 -0.319117" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0909373 0.0306503 0.001" pos="0.407513 -0.562219 0.701754" quat="0.947308 -0.124758 0.147926 0.255266" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0548372 0.0210354 0.001" pos="0.108393 -0.332818 0.68884" quat="0.509366 0.436039 -0.41873 0.612439" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0542462 0.021536 0.001" pos="0.124142 -0.698737 0.668181" quat="0.540362 -0.313758 -0.0635744 -0.778154" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0452228 0.0155977 0.001" pos="0.293255 -0.483309 0.735025" quat="0.728579 -0.359654 -0.120419 0.570369" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0546552 0.0217374 0.001" pos="0.0924853 -0.750277 0.645692" quat="0.57524 -0.0690334 0.321963 -0.748781" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0511305 0.0213967 0.001" pos="-0.149186 -0.595646 0.524144" quat="0.458852 0.212382 -0.206709 -0.837628" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.107459 0.040142 0.001" pos="-0.0258542 -0.604463 0.686676" quat="0.686892 0.121042 -0.281796 0.658877" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0430181 0.0187612 0.001" pos="0.183962 -0.687964 0.639406" quat="0.804707 -0.0707619 0.0138942 -0.589276" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0934658 0.0348413 0.001" pos="0.00171212 -0.623114 0.604465" quat="0.87386 -0.168556 -0.0422185 -0.454064" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0756392 0.02916 0.001" pos="-0.0529782 -0.598076 0.587918" quat="0.86006 0.184032 -0.325522 -0.347081" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0809966 0.0294148 0.001" pos="-0.043451 -0.459687 0.647619" quat="0.742686 0.252935 -0.0941423 0.612845" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0750976 0.0284164 0.001" pos="0.0120549 -0.7794 0.699788" quat="0.793849 0.45324 -0.382781 -0.133624" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0569448 0.0209268 0.001" pos="0.10805 -0.248805 0.622154" quat="0.786834 -0.283017 -0.104875 0.538326" material="leaf"/>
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
    <body name="avocado" pos="-0.0111268 -0.371822 0.590249" quat="0.999862 -0.0065062 -0.0152749 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0210683 0.0210683 0.0237929" pos="0 0 -0.00357298" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0175356 0.0175356 0.0226672" pos="0 0 0.00469871" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0253659 -0.00138526 0.00168164 0.0481355" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00138526 0.00168164 0.0481355 -0.00554102 0.00672657 0.0709052" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00554102 0.00672657 0.0709052 -0.0124673 0.0151348 0.0936748" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0412043 -0.0235236 0.640727" xyaxes="-0.996292 -0.0860357 0 0.0122951 -0.142377 0.989736" fovy="69.4"/>
  </worldbody>
</mujoco>
