<mujoco model="hard-v2-238">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.288145" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.288145 0.0149233 -0.665836 0.540446" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0149233 -0.665836 0.540446 0.118321 -0.735658 0.714096" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.118321 -0.735658 0.714096 0.158338 -0.855572 0.826951" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.118321 -0.735658 0.714096 0.190637 -0.730176 0.845248" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.118321 -0.735658 0.714096 0.124854 -0.792477 0.843813" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0149233 -0.665836 0.540446 0.0201898 -0.848985 0.660007" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.0201898 -0.848985 0.660007 -0.00164928 -0.907581 0.7783" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="0.0201898 -0.848985 0.660007 0.0393009 -0.935536 0.681011" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.288145 0.105455 -0.574316 0.442835" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="0.105455 -0.574316 0.442835 0.229868 -0.60524 0.4724" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.229868 -0.60524 0.4724 0.306767 -0.593219 0.523993" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.229868 -0.60524 0.4724 0.309352 -0.586021 0.469717" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.229868 -0.60524 0.4724 0.297887 -0.618135 0.537146" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="0.105455 -0.574316 0.442835 0.198354 -0.68316 0.489289" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.198354 -0.68316 0.489289 0.23664 -0.775767 0.54274" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="0.198354 -0.68316 0.489289 0.286108 -0.723311 0.554024" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.288145 0.0815384 -0.472812 0.450547" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.0815384 -0.472812 0.450547 0.0886607 -0.38541 0.535248" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.0886607 -0.38541 0.535248 0.0749693 -0.313119 0.557723" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.0886607 -0.38541 0.535248 0.115036 -0.343137 0.595423" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.0886607 -0.38541 0.535248 0.127772 -0.33016 0.582531" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.0815384 -0.472812 0.450547 0.0761196 -0.384031 0.546345" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.0761196 -0.384031 0.546345 0.0955882 -0.297957 0.591258" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.0761196 -0.384031 0.546345 0.0479455 -0.339217 0.606246" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.0815384 -0.472812 0.450547 0.173875 -0.458997 0.527365" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.173875 -0.458997 0.527365 0.218622 -0.469837 0.600425" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.173875 -0.458997 0.527365 0.202271 -0.438266 0.593054" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.012" fromto="0.01 -0.5 0.288145 -0.0242408 -0.41593 0.517372" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.0242408 -0.41593 0.517372 0.0118819 -0.393041 0.661203" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.0118819 -0.393041 0.661203 0.0147563 -0.402063 0.780003" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.0118819 -0.393041 0.661203 0.0109384 -0.335315 0.746137" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.0118819 -0.393041 0.661203 -0.0212652 -0.354787 0.742793" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="-0.0242408 -0.41593 0.517372 0.0130932 -0.270542 0.625879" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="-0.0242408 -0.41593 0.517372 -0.129431 -0.349998 0.617972" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="-0.129431 -0.349998 0.617972 -0.239726 -0.313876 0.651731" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="-0.129431 -0.349998 0.617972 -0.157881 -0.296298 0.692302" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="-0.129431 -0.349998 0.617972 -0.229883 -0.301114 0.656883" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.012" fromto="0.01 -0.5 0.288145 -0.122862 -0.551865 0.482346" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00848528" fromto="-0.122862 -0.551865 0.482346 -0.251195 -0.51692 0.566429" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="-0.251195 -0.51692 0.566429 -0.370843 -0.498441 0.591408" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="-0.251195 -0.51692 0.566429 -0.362191 -0.502532 0.571792" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="-0.251195 -0.51692 0.566429 -0.338984 -0.546228 0.63585" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00848528" fromto="-0.122862 -0.551865 0.482346 -0.272849 -0.572282 0.523194" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="-0.272849 -0.572282 0.523194 -0.388651 -0.607168 0.531635" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="-0.272849 -0.572282 0.523194 -0.351486 -0.609495 0.59932" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="-0.272849 -0.572282 0.523194 -0.374023 -0.633277 0.523474" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.003" fromto="0.0116758 -0.38043 0.679758 -0.0047965 -0.331823 0.646539" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.061464 0.0215867 0.001" pos="-0.0597868 -0.895726 0.69944" quat="0.15289 0.0750948 -0.305068 -0.936973" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0984585 0.0434218 0.001" pos="-0.258706 -0.231414 0.727313" quat="0.635573 0.111373 -0.411246 0.643832" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.047795 0.0176081 0.001" pos="0.199167 -0.829425 0.766849" quat="0.890124 -0.401092 0.183458 -0.114665" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.055097 0.0179936 0.001" pos="0.189668 -0.780012 0.867423" quat="0.92861 -0.316225 -0.191723 0.0304547" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.073948 0.0246599 0.001" pos="-0.346474 -0.547746 0.502007" quat="0.415401 0.26969 0.405712 -0.768185" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0879184 0.0269669 0.001" pos="0.321117 -0.6386 0.576011" quat="0.862377 -0.21751 -0.311662 0.334457" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0542845 0.0232188 0.001" pos="-0.0157121 -0.948709 0.698756" quat="0.381035 -0.0704094 -0.311776 -0.867555" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.121373 0.041099 0.001" pos="-0.0171092 -0.17082 0.544324" quat="0.610745 -0.168989 0.226377 0.739721" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0635599 0.0255897 0.001" pos="-0.21472 -0.340636 0.709567" quat="0.143153 -0.278986 0.275033 -0.908862" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0966047 0.0409879 0.001" pos="0.134979 -0.914884 0.678401" quat="0.985074 0.0935748 -0.0570577 -0.132729" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.112565 0.0430572 0.001" pos="-0.433496 -0.516449 0.621581" quat="0.386002 -0.131455 -0.513876 0.754754" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.107743 0.0367896 0.001" pos="0.147327 -0.831094 0.498194" quat="0.45433 0.0235922 0.136159 -0.88005" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0487248 0.0180449 0.001" pos="-0.374466 -0.589123 0.604834" quat="0.406889 0.23674 0.0872684 -0.87794" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.114345 0.0438132 0.001" pos="-0.418216 -0.619832 0.630932" quat="-0.0121134 -0.460936 0.241781 -0.853776" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0474592 0.0183523 0.001" pos="0.216646 -0.848511 0.848199" quat="0.968408 -0.170163 -0.180331 0.0266781" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.121898 0.0450552 0.001" pos="0.20514 -0.962027 0.754716" quat="0.810619 0.117609 0.250603 -0.516006" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0740388 0.0254305 0.001" pos="0.282484 -0.446931 0.544687" quat="0.984191 0.0683561 0.134233 0.093145" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.115228 0.0469932 0.001" pos="0.16388 -0.278857 0.622994" quat="0.891357 0.152802 -0.267402 0.332611" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0974478 0.0386836 0.001" pos="0.206816 -0.867436 0.484845" quat="0.483748 0.365206 -0.0662224 -0.792607" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.103738 0.0387875 0.001" pos="0.261168 -0.634973 0.837471" quat="0.818894 -0.355548 -0.145195 0.426516" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0480194 0.0213049 0.001" pos="0.317809 -0.538837 0.492545" quat="0.825286 0.202966 -0.0852243 0.520043" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0928832 0.0374997 0.001" pos="0.258611 -0.875883 0.803915" quat="0.965941 -0.209888 0.0992519 -0.114254" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0680005 0.0221035 0.001" pos="0.134803 -0.421285 0.632343" quat="0.307047 0.168273 -0.591476 0.726335" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.102763 0.0381686 0.001" pos="0.0449394 -0.395374 0.828228" quat="0.797947 -0.365727 -0.326751 -0.350367" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.112632 0.0479255 0.001" pos="0.213811 -0.405002 0.640955" quat="0.892999 -0.316602 -0.122388 -0.295529" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0753402 0.0238082 0.001" pos="0.263098 -0.683421 0.822692" quat="0.955488 0.0523544 0.117393 0.265557" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0549484 0.0183825 0.001" pos="0.0516547 -0.284757 0.724835" quat="0.884042 -0.0948634 0.0712954 0.452092" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.102227 0.0317982 0.001" pos="0.0707455 -0.230208 0.53865" quat="0.872312 0.148387 0.354507 0.302289" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.10908 0.0436872 0.001" pos="-0.481519 -0.525579 0.542345" quat="0.329173 0.131984 0.232059 0.905745" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.106511 0.0364838 0.001" pos="0.209478 -0.612491 0.868916" quat="0.758559 0.0459875 -0.0893554 0.643808" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0956089 0.0426453 0.001" pos="0.076622 -0.979968 0.768291" quat="0.912606 0.081543 -0.0706529 -0.394346" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.10568 0.0462823 0.001" pos="0.0973488 -0.893756 0.845916" quat="0.923147 -0.240762 -0.299294 -0.0160098" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0906874 0.0296424 0.001" pos="0.0732299 -0.912562 0.841551" quat="0.31867 -0.059856 -0.109054 -0.939667" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.104304 0.0385024 0.001" pos="-0.275017 -0.292444 0.681708" quat="0.0337867 -0.0198502 0.149771 0.987944" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.102974 0.0400692 0.001" pos="0.0354482 -1.00462 0.585457" quat="0.624523 0.306011 0.337674 -0.634275" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.109203 0.0488353 0.001" pos="0.227968 -0.846159 0.869342" quat="0.792232 0.150506 -0.22623 -0.546385" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.101973 0.0448109 0.001" pos="-0.0425633 -0.978913 0.627187" quat="0.427673 -0.00982666 0.471062 -0.771427" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0874699 0.0345132 0.001" pos="-0.0302419 -0.392822 0.628465" quat="0.185115 -0.220213 0.132398 -0.94853" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.115158 0.049197 0.001" pos="-0.261068 -0.355146 0.735936" quat="0.0794638 -0.288566 0.461735 -0.834995" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0501011 0.0208669 0.001" pos="0.295569 -0.539081 0.491149" quat="0.648482 0.516331 0.409654 0.380864" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0532948 0.0213041 0.001" pos="0.0494574 -0.251739 0.573741" quat="0.389552 -0.115313 0.0425486 0.912766" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0787354 0.0286867 0.001" pos="0.0359549 -0.286227 0.71542" quat="0.707097 -0.349229 -0.49604 -0.363313" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.114151 0.0410313 0.001" pos="-0.268136 -0.283598 0.543043" quat="-0.00327549 -0.462604 -0.29756 0.835132" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.105659 0.0374901 0.001" pos="0.196276 -0.886503 0.825369" quat="0.892582 0.015844 0.0556978 -0.44715" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.116277 0.042849 0.001" pos="-0.313338 -0.378115 0.610382" quat="0.263755 0.141601 0.0235196 -0.95385" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.100132 0.0400252 0.001" pos="-0.270265 -0.303259 0.5489" quat="-0.111734 -0.451149 -0.406845 0.786421" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.123995 0.05 0.001" pos="-0.357498 -0.683984 0.635405" quat="0.648092 0.115658 -0.129851 -0.741443" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0508051 0.021821 0.001" pos="0.193652 -0.813526 0.745374" quat="0.96801 -0.054223 0.151025 -0.192894" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0969527 0.036236 0.001" pos="-0.218245 -0.195836 0.666008" quat="0.675013 0.20705 0.122867 0.697418" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.107855 0.0385819 0.001" pos="0.344355 -0.629414 0.591079" quat="0.855471 0.247812 -0.0959879 0.444459" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.065399 0.0240611 0.001" pos="0.148604 -0.259953 0.546361" quat="0.912708 0.0373124 0.30499 0.269358" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.066966 0.0246698 0.001" pos="0.0455276 -0.835163 0.77951" quat="0.460247 0.714925 0.0365341 0.525091" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0904358 0.0341129 0.001" pos="-0.0394103 -0.259243 0.708467" quat="0.606182 -0.16637 -0.021238 0.77744" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0716058 0.0314896 0.001" pos="-0.395365 -0.426809 0.545984" quat="0.42157 -0.361598 -0.308836 0.772105" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0935926 0.0320254 0.001" pos="-0.410201 -0.493381 0.496443" quat="0.0300265 -0.477526 -0.022644 0.877813" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0587646 0.0221132 0.001" pos="0.111222 -0.273152 0.572993" quat="0.684706 -0.0825533 0.131214 0.712141" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.123663 0.0471686 0.001" pos="-0.0946692 -0.183452 0.631349" quat="0.331211 0.0415004 0.0583314 0.940837" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.11291 0.0379028 0.001" pos="-0.450284 -0.594144 0.561562" quat="0.350736 0.257773 -0.293011 -0.851283" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.124425 0.038684 0.001" pos="0.247752 -0.37836 0.630144" quat="0.917426 0.309422 -0.229287 -0.100073" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.119213 0.0427807 0.001" pos="0.246222 -0.937231 0.766774" quat="0.757524 0.503548 0.0201107 -0.41496" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0461225 0.0177117 0.001" pos="0.284022 -0.570844 0.563705" quat="0.647121 0.319175 -0.207071 0.660669" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0645627 0.0231209 0.001" pos="-0.270369 -0.27558 0.591566" quat="0.0520546 -0.52015 -0.409365 0.747766" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.120108 0.0417502 0.001" pos="0.337669 -0.813096 0.47382" quat="0.832434 0.209323 0.196683 -0.47387" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.119444 0.05 0.001" pos="-0.48899 -0.517899 0.537826" quat="0.328867 0.136697 0.298095 0.885607" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.111107 0.0397556 0.001" pos="0.176802 -0.819066 0.444561" quat="0.448221 0.399589 -0.13835 -0.787582" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.122058 0.05 0.001" pos="0.245129 -0.675431 0.642642" quat="0.501826 -0.312019 -0.41624 -0.691056" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0705147 0.0271404 0.001" pos="0.353013 -0.670101 0.551756" quat="0.859602 0.390222 0.149016 0.294286" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.117448 0.05 0.001" pos="0.223155 -0.876026 0.826217" quat="0.718881 -0.596809 0.250806 -0.253229" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0422944 0.015 0.001" pos="-0.047731 -0.882565 0.801395" quat="0.18693 0.250817 0.174559 0.933637" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0819967 0.0286529 0.001" pos="-0.230909 -0.242371 0.658311" quat="0.326252 -0.129474 0.168748 0.921043" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.115071 0.0450351 0.001" pos="-0.418888 -0.51156 0.652087" quat="0.478713 0.10835 -0.233746 0.839319" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0582111 0.0251331 0.001" pos="0.269407 -0.764497 0.603307" quat="0.756513 0.410001 -0.426016 0.279459" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.122045 0.05 0.001" pos="0.305905 -0.571979 0.573403" quat="0.785208 0.449324 -0.110004 -0.411649" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.114158 0.0479511 0.001" pos="-0.373625 -0.740036 0.454124" quat="0.691877 0.094693 0.298963 -0.650354" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0500758 0.0173845 0.001" pos="0.0231781 -0.460612 0.725869" quat="0.758448 -0.0383112 -0.0730837 -0.646488" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0875583 0.0355235 0.001" pos="-0.435571 -0.54596 0.476041" quat="0.406734 -0.0705202 0.518454 0.748866" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.110144 0.0384315 0.001" pos="-0.341915 -0.488076 0.743829" quat="0.667539 0.160788 -0.552368 0.472683" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0877269 0.0341972 0.001" pos="-0.238831 -0.202198 0.632511" quat="0.654497 -0.152751 0.0056211 0.740452" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.106574 0.0475846 0.001" pos="-0.481388 -0.577802 0.510221" quat="0.234576 -0.0584259 -0.00931311 0.970296" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.112994 0.0442683 0.001" pos="0.0483955 -0.251193 0.538186" quat="0.534356 0.0745569 0.209087 0.81559" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.106118 0.035346 0.001" pos="-0.378978 -0.529826 0.686306" quat="0.564572 0.260319 -0.30302 0.722268" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.111493 0.0477669 0.001" pos="0.0218965 -0.288347 0.750803" quat="0.6753 -0.280654 -0.586594 -0.348009" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0837036 0.0337261 0.001" pos="-0.318735 -0.567217 0.730146" quat="0.693196 -0.349364 -0.487867 -0.399262" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.109276 0.040466 0.001" pos="-0.425751 -0.571176 0.63566" quat="0.355496 -0.200307 -0.236541 -0.881787" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0505299 0.0185555 0.001" pos="0.0852468 -0.357908 0.65189" quat="0.00750295 -0.522156 0.203938 -0.828074" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0655134 0.022102 0.001" pos="-0.394568 -0.429622 0.62078" quat="0.566826 -0.0890292 -0.439024 0.691404" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0433922 0.0174351 0.001" pos="0.28166 -0.782259 0.511547" quat="0.961503 -0.0460191 0.2253 -0.150446" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.116368 0.0396102 0.001" pos="-0.47161 -0.575219 0.464847" quat="0.22026 -0.231929 0.0152049 0.947345" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0565573 0.0175259 0.001" pos="0.22621 -0.791375 0.846706" quat="0.725837 0.481619 -0.298427 -0.390057" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0459604 0.015 0.001" pos="0.0973457 -0.740514 0.853281" quat="0.522719 0.11528 -0.452785 0.713065" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.100918 0.0353375 0.001" pos="-0.24207 -0.616187 0.635224" quat="0.605772 0.458177 -0.610557 -0.224354" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0572298 0.0191398 0.001" pos="0.0314084 -0.978893 0.623784" quat="0.524535 0.412587 0.188527 -0.72048" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0451873 0.0196918 0.001" pos="-0.207838 -0.273969 0.606951" quat="0.520476 -0.298464 0.101395 0.793563" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.075141 0.0291218 0.001" pos="-0.252183 -0.239924 0.700625" quat="0.610636 0.22837 -0.170788 0.738784" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0638692 0.0197824 0.001" pos="-0.343968 -0.577602 0.585544" quat="0.0101464 0.426229 -0.00690789 0.904532" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.117708 0.0361471 0.001" pos="0.0875332 -0.693745 0.917936" quat="0.525041 0.293649 -0.193367 0.775056" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.104275 0.0448325 0.001" pos="0.29504 -0.538054 0.627703" quat="0.392444 0.552966 -0.0963984 0.728645" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0671198 0.0260787 0.001" pos="0.0684282 -0.830281 0.739315" quat="0.902895 -0.0770419 -0.38507 0.174833" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0550517 0.0197205 0.001" pos="0.198266 -0.530114 0.629742" quat="0.397695 -0.443331 0.303114 -0.74392" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0490916 0.0193994 0.001" pos="0.29984 -0.775897 0.553389" quat="0.996431 -0.0131538 -0.083348 -0.00212161" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.121708 0.05 0.001" pos="0.0750842 -0.176702 0.54816" quat="0.852269 0.0191057 0.34238 0.395029" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.120332 0.0493931 0.001" pos="0.159113 -0.294971 0.709668" quat="0.830651 0.214521 -0.492235 0.147326" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0535129 0.0196656 0.001" pos="0.22735 -0.787936 0.848391" quat="0.751366 0.450972 -0.269986 -0.398974" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.12391 0.042441 0.001" pos="0.412588 -0.589361 0.435457" quat="0.916633 -0.22289 0.318207 0.0940604" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0950585 0.0351976 0.001" pos="-0.0873631 -0.285909 0.641153" quat="0.197812 0.260443 -0.0381864 0.944236" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0455556 0.0180285 0.001" pos="0.318105 -0.677096 0.548871" quat="0.862588 0.357251 0.0998704 0.344007" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0789192 0.0310102 0.001" pos="0.0777442 -0.374636 0.790785" quat="0.913397 -0.143156 -0.311236 -0.219872" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.123467 0.0373677 0.001" pos="-0.429688 -0.547291 0.455684" quat="0.286646 -0.169033 0.331585 0.882787" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0674112 0.026775 0.001" pos="0.318822 -0.779167 0.54785" quat="0.969872 0.240749 -0.0350881 -0.0125598" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0716264 0.029862 0.001" pos="-0.374155 -0.431788 0.59229" quat="0.503882 -0.145936 -0.45765 0.717887" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0534733 0.0207318 0.001" pos="-0.199549 -0.251087 0.669461" quat="0.675341 -0.230432 -0.442974 0.542761" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.111479 0.0463396 0.001" pos="0.260763 -0.589053 0.597467" quat="0.778429 0.246249 -0.160445 -0.554677" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0917171 0.0360185 0.001" pos="0.269244 -0.760148 0.636293" quat="0.811419 -0.125533 -0.567512 -0.0614066" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.119909 0.0405814 0.001" pos="0.142877 -0.434602 0.806962" quat="0.982713 -0.0954738 -0.0889122 -0.131355" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0949471 0.0420975 0.001" pos="-0.448562 -0.527389 0.534163" quat="0.333299 0.126514 0.281681 0.890821" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0431252 0.0165623 0.001" pos="0.169814 -0.359147 0.606453" quat="0.919864 0.353626 -0.140015 -0.0958892" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.071702 0.0321549 0.001" pos="-0.27636 -0.342407 0.720768" quat="0.458158 -0.213881 -0.603049 -0.616991" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.123222 0.05 0.001" pos="0.31062 -0.479596 0.509128" quat="0.836038 0.0935777 -0.102918 0.530747" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0860239 0.0376958 0.001" pos="-0.399021 -0.602849 0.579475" quat="0.412015 0.136119 0.379235 -0.817249" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0782206 0.0320564 0.001" pos="0.113776 -0.27874 0.612885" quat="0.905924 0.0727768 -0.069863 0.411247" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0620453 0.0206641 0.001" pos="-0.401062 -0.596555 0.545937" quat="-0.0467268 -0.231161 -0.299106 0.924617" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0442149 0.015 0.001" pos="-0.00989666 -0.948933 0.66667" quat="0.35629 0.0784829 -0.0148562 -0.930955" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.081598 0.0296869 0.001" pos="-0.393167 -0.469892 0.652783" quat="0.44706 0.0585958 -0.108679 0.885942" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0908088 0.0334197 0.001" pos="-0.388581 -0.570631 0.497875" quat="0.125308 -0.190981 0.317528 0.920326" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0924734 0.0284343 0.001" pos="0.203697 -0.393139 0.5893" quat="0.958247 -0.224764 -0.065782 -0.16406" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0872859 0.0263999 0.001" pos="0.196133 -0.394381 0.665716" quat="0.593008 0.195975 -0.299898 0.721108" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0735069 0.0223809 0.001" pos="0.250425 -0.767667 0.793385" quat="0.93827 0.257306 0.0395066 -0.227777" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0767646 0.0284942 0.001" pos="0.0753449 -0.254553 0.587168" quat="0.794872 -0.110206 0.0339419 0.59572" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0983781 0.040228 0.001" pos="-0.151301 -0.374104 0.762438" quat="0.566333 -0.403258 -0.287851 -0.658629" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.109932 0.0388929 0.001" pos="0.0622041 -0.226832 0.560076" quat="0.733349 0.0600037 0.257796 0.62621" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0652407 0.025023 0.001" pos="0.103607 -0.909321 0.814137" quat="0.415241 0.00874903 0.0811991 -0.906038" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0458106 0.01888 0.001" pos="-0.341336 -0.606348 0.644684" quat="0.692556 0.0321178 -0.137693 -0.707372" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0727352 0.0314765 0.001" pos="0.0623375 -0.868056 0.813876" quat="0.902852 -0.163802 -0.381153 0.112917" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0994484 0.0317801 0.001" pos="-0.411663 -0.459015 0.650344" quat="0.377281 0.200349 0.287403 0.857274" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.103407 0.0423937 0.001" pos="0.117412 -0.263426 0.554813" quat="0.830232 -0.146164 -0.0445277 0.536068" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.124501 0.0442289 0.001" pos="-0.280054 -0.638426 0.702261" quat="0.792686 -0.219411 -0.476713 -0.310246" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0729435 0.0286606 0.001" pos="-0.0729631 -0.332885 0.747992" quat="0.123745 0.0804919 -0.347933 0.925825" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0879883 0.0388577 0.001" pos="-0.308008 -0.346285 0.612212" quat="0.30468 0.0357837 0.590295 -0.74662" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.108991 0.0395296 0.001" pos="-0.114296 -0.427803 0.766693" quat="0.272798 -0.177639 0.0893525 -0.941298" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.102658 0.0316278 0.001" pos="0.0162286 -0.282 0.654803" quat="0.125269 0.48444 0.0494661 0.864395" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.101533 0.0412751 0.001" pos="-0.0897056 -0.306419 0.64799" quat="0.313529 0.187569 -0.540115 0.758152" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.104789 0.0426751 0.001" pos="0.251066 -0.825935 0.896754" quat="0.936429 0.100741 -0.293529 0.163682" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.0400655 0.015 0.001" pos="-0.237401 -0.249702 0.638647" quat="0.645359 -0.123477 0.114 0.745164" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.0873513 0.0326231 0.001" pos="0.0351549 -0.847449 0.852287" quat="0.80019 0.197775 -0.342858 0.450588" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.0507718 0.0162989 0.001" pos="0.324385 -0.629401 0.433203" quat="0.657825 0.603042 0.0179881 -0.45087" material="leaf"/>
    <geom name="leaf_145" type="ellipsoid" size="0.108772 0.0406901 0.001" pos="-0.32083 -0.377552 0.686397" quat="0.15054 -0.31599 0.632463 -0.690998" material="leaf"/>
    <geom name="leaf_146" type="ellipsoid" size="0.0531563 0.0226614 0.001" pos="-0.228666 -0.240136 0.687305" quat="0.713156 0.0183897 -0.296576 0.634912" material="leaf"/>
    <geom name="leaf_147" type="ellipsoid" size="0.0602835 0.0183798 0.001" pos="0.303013 -0.66061 0.536102" quat="0.817846 0.0784426 -0.308361 -0.479466" material="leaf"/>
    <geom name="leaf_148" type="ellipsoid" size="0.0768694 0.0339326 0.001" pos="0.0839056 -0.927545 0.782864" quat="0.969726 -0.0258507 -0.158086 -0.184314" material="leaf"/>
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
    <body name="avocado" pos="-0.0111879 -0.34623 0.535455" quat="0.991743 -0.113897 0.0589306 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0219312 0.0219312 0.0304868" pos="0 0 -0.0031473" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0192957 0.0192957 0.0294952" pos="0 0 0.00413891" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0316341 -0.000758976 -0.00123859 0.0582336" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000758976 -0.00123859 0.0582336 -0.0030359 -0.00495438 0.084833" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.0030359 -0.00495438 0.084833 -0.00683078 -0.0111474 0.111432" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0153907 0.0282834 0.528115" xyaxes="-0.999979 0.00653285 0 9.59657e-05 0.0146894 0.999892" fovy="69.4"/>
  </worldbody>
</mujoco>
