<mujoco model="hard-v2-006">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.29479" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.29479 -0.0151778 -0.542942 0.434491" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0151778 -0.542942 0.434491 -0.0416297 -0.622436 0.467903" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0416297 -0.622436 0.467903 -0.077192 -0.684256 0.464046" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0416297 -0.622436 0.467903 -0.0944282 -0.658482 0.489118" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.0151778 -0.542942 0.434491 -0.116912 -0.578194 0.484064" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.116912 -0.578194 0.484064 -0.154743 -0.618625 0.538493" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.116912 -0.578194 0.484064 -0.160133 -0.61967 0.528243" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="-0.0151778 -0.542942 0.434491 0.0228675 -0.60664 0.509323" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.0228675 -0.60664 0.509323 0.0426163 -0.669375 0.529729" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.0228675 -0.60664 0.509323 0.0784542 -0.645295 0.537056" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.012" fromto="0.01 -0.5 0.29479 0.0658331 -0.546659 0.421043" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.0069282" fromto="0.0658331 -0.546659 0.421043 0.169127 -0.588749 0.450301" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.169127 -0.588749 0.450301 0.246486 -0.580327 0.450809" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="0.169127 -0.588749 0.450301 0.252251 -0.614505 0.430643" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.169127 -0.588749 0.450301 0.244312 -0.589027 0.469756" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="0.0658331 -0.546659 0.421043 0.154359 -0.604053 0.457502" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.154359 -0.604053 0.457502 0.221309 -0.604188 0.475422" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.154359 -0.604053 0.457502 0.209577 -0.616101 0.503531" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="0.0658331 -0.546659 0.421043 0.147785 -0.59914 0.44759" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.147785 -0.59914 0.44759 0.203315 -0.596814 0.47349" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.147785 -0.59914 0.44759 0.179633 -0.646608 0.491434" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.147785 -0.59914 0.44759 0.190527 -0.636394 0.481735" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.012" fromto="0.01 -0.5 0.29479 0.11618 -0.49255 0.561709" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00848528" fromto="0.11618 -0.49255 0.561709 0.275016 -0.485561 0.658147" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.275016 -0.485561 0.658147 0.355429 -0.428244 0.746977" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.275016 -0.485561 0.658147 0.402563 -0.455299 0.686504" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.275016 -0.485561 0.658147 0.385453 -0.521998 0.740431" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00848528" fromto="0.11618 -0.49255 0.561709 0.244199 -0.546973 0.707493" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.244199 -0.546973 0.707493 0.283755 -0.612216 0.805574" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.244199 -0.546973 0.707493 0.320195 -0.625162 0.768431" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.244199 -0.546973 0.707493 0.334136 -0.527886 0.832377" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.012" fromto="0.01 -0.5 0.29479 -0.00241396 -0.452499 0.431102" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="-0.00241396 -0.452499 0.431102 -0.0253685 -0.359863 0.482633" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="-0.0253685 -0.359863 0.482633 -0.068238 -0.320231 0.524956" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="-0.0253685 -0.359863 0.482633 -0.000249857 -0.284455 0.517035" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="-0.0253685 -0.359863 0.482633 -0.0364857 -0.281027 0.477615" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="-0.00241396 -0.452499 0.431102 -0.0546823 -0.399929 0.484935" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.0546823 -0.399929 0.484935 -0.0678624 -0.34098 0.518671" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="-0.0546823 -0.399929 0.484935 -0.09016 -0.376035 0.528616" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.0069282" fromto="-0.00241396 -0.452499 0.431102 0.033202 -0.398059 0.499061" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="0.033202 -0.398059 0.499061 0.0361686 -0.339881 0.518556" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="0.033202 -0.398059 0.499061 0.075224 -0.378411 0.534747" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.012" fromto="0.01 -0.5 0.29479 -0.0675684 -0.5073 0.475602" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.0069282" fromto="-0.0675684 -0.5073 0.475602 -0.170702 -0.450151 0.566787" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="-0.170702 -0.450151 0.566787 -0.199937 -0.38578 0.631812" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="-0.170702 -0.450151 0.566787 -0.250515 -0.454004 0.62577" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.0069282" fromto="-0.0675684 -0.5073 0.475602 -0.0883022 -0.49378 0.599656" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.00489898" fromto="-0.0883022 -0.49378 0.599656 -0.123878 -0.514965 0.67115" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.00489898" fromto="-0.0883022 -0.49378 0.599656 -0.115485 -0.438349 0.678729" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.0069282" fromto="-0.0675684 -0.5073 0.475602 -0.0870112 -0.479089 0.606323" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.00489898" fromto="-0.0870112 -0.479089 0.606323 -0.0805779 -0.433011 0.675998" material="bark"/>
    <geom name="branch_51" type="capsule" size="0.00489898" fromto="-0.0870112 -0.479089 0.606323 -0.0938002 -0.438475 0.678725" material="bark"/>
    <geom name="branch_52" type="capsule" size="0.003" fromto="-0.0805779 -0.433011 0.675998 0.0505257 -0.318523 0.670111" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0602407 0.0261177 0.001" pos="0.0904483 -0.702932 0.49224" quat="0.744247 -0.212285 0.498607 -0.390414" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0431884 0.015 0.001" pos="-0.24063 -0.477458 0.675939" quat="0.709631 -0.225384 -0.498207 -0.444316" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.079116 0.0263506 0.001" pos="0.294645 -0.652511 0.421859" quat="0.872246 0.0811586 0.253553 -0.410257" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.094694 0.0419438 0.001" pos="0.294916 -0.668407 0.435972" quat="0.837651 -0.317173 0.22527 -0.3834" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0652015 0.0241467 0.001" pos="0.0424886 -0.694315 0.458814" quat="0.586064 0.450345 0.170653 -0.65161" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0557327 0.0216838 0.001" pos="-0.1027 -0.334532 0.459474" quat="0.342259 -0.28853 0.0722974 0.891281" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0863221 0.0262015 0.001" pos="-0.208711 -0.460982 0.684499" quat="0.358741 -0.494338 -0.181185 -0.770783" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.119626 0.0433401 0.001" pos="0.15105 -0.707535 0.463556" quat="0.880376 -0.365293 0.296738 -0.0587081" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0884734 0.0381221 0.001" pos="-0.1533 -0.300077 0.470451" quat="0.0922709 -0.27569 -0.0483324 0.955586" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0814965 0.0304196 0.001" pos="-0.30334 -0.376328 0.60859" quat="0.428903 -0.171236 -0.162959 0.871874" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.047718 0.0212914 0.001" pos="0.306333 -0.409717 0.770465" quat="0.369485 0.354314 -0.155442 0.844855" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0753726 0.030801 0.001" pos="0.202317 -0.605506 0.829485" quat="0.207111 -0.285814 -0.330495 -0.875322" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.101478 0.0422721 0.001" pos="-0.00232941 -0.472989 0.736021" quat="0.914705 -0.227844 -0.265942 -0.201686" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0852196 0.0305354 0.001" pos="0.267656 -0.555053 0.458792" quat="0.934592 -0.113566 0.114117 0.317204" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.104054 0.0345615 0.001" pos="0.285626 -0.540923 0.565787" quat="0.696566 -0.465207 -0.541505 -0.0717701" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.124121 0.0417375 0.001" pos="0.0833074 -0.741757 0.44729" quat="0.705238 -0.312009 0.54694 -0.325801" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.102039 0.0325333 0.001" pos="-0.08714 -0.650228 0.628047" quat="0.858824 0.220922 -0.46029 -0.0418177" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0523429 0.0217984 0.001" pos="-0.177758 -0.344304 0.586741" quat="0.713142 -0.301002 -0.00227003 0.633105" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0907139 0.0380032 0.001" pos="0.39225 -0.646782 0.698292" quat="0.92821 -0.0971902 0.342581 -0.107786" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0416562 0.0182915 0.001" pos="-0.260399 -0.406508 0.655035" quat="0.642327 -0.0139765 -0.416084 0.643503" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.111201 0.0412819 0.001" pos="-0.258325 -0.629198 0.475712" quat="0.120219 0.170276 0.146891 -0.966942" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0579818 0.0203911 0.001" pos="-0.110516 -0.697219 0.432942" quat="0.466899 0.34389 0.195746 -0.79084" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0444338 0.0182834 0.001" pos="-0.289629 -0.45919 0.584275" quat="0.124901 0.291536 0.232599 -0.919404" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.110498 0.0391761 0.001" pos="-0.0250885 -0.371184 0.629674" quat="0.889798 -0.0279931 -0.0157622 0.455223" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0504701 0.0209218 0.001" pos="-0.102496 -0.423025 0.568117" quat="0.603121 0.0631458 -0.628793 -0.4867" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0809203 0.0354813 0.001" pos="0.0838875 -0.671801 0.628189" quat="0.602479 -0.413996 -0.428695 -0.530893" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.089569 0.0374817 0.001" pos="0.411915 -0.482593 0.78478" quat="0.883871 -0.36176 0.0771781 0.286261" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0447 0.0194908 0.001" pos="0.399124 -0.485058 0.635705" quat="0.903825 -0.0154225 0.388672 -0.178313" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0851967 0.0319156 0.001" pos="-0.0303727 -0.329367 0.606315" quat="0.766606 0.136456 -0.609575 0.148706" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0491055 0.0156921 0.001" pos="0.204871 -0.600726 0.532957" quat="0.75136 0.105522 -0.649151 0.0540952" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0580437 0.0225275 0.001" pos="0.37011 -0.586269 0.818296" quat="0.903453 0.0632771 -0.0366011 -0.422409" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0943014 0.042285 0.001" pos="-0.0716967 -0.391815 0.590079" quat="0.283667 -0.518047 -0.0504061 -0.805369" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0601826 0.0229097 0.001" pos="0.0648109 -0.678007 0.596845" quat="0.679378 -0.0798026 -0.57574 -0.447886" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.113836 0.0436038 0.001" pos="-0.0665193 -0.255388 0.609292" quat="0.391294 0.344356 -0.319761 0.79124" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0536785 0.0190044 0.001" pos="-0.148725 -0.685096 0.522303" quat="0.540582 0.501587 -0.329183 -0.589763" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.114639 0.05 0.001" pos="0.300438 -0.475226 0.481976" quat="0.778765 0.357062 0.158684 0.490765" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0414954 0.0165401 0.001" pos="-0.054591 -0.262524 0.427399" quat="0.11331 -0.571772 -0.127367 0.802505" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0569248 0.0201309 0.001" pos="-0.0869939 -0.708488 0.445007" quat="0.590685 -0.307917 0.642848 -0.378186" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0948452 0.040706 0.001" pos="-0.0282265 -0.782468 0.462676" quat="0.798362 0.291744 -0.173853 -0.497272" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0946593 0.0350211 0.001" pos="0.261734 -0.584117 0.427937" quat="0.822864 0.541082 0.172071 0.0227192" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.118583 0.05 0.001" pos="-0.211481 -0.594532 0.496432" quat="0.248555 -0.00967894 -0.147422 0.957284" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0898053 0.0271329 0.001" pos="-0.0701581 -0.23103 0.475884" quat="0.676478 -0.0308215 0.26775 0.685374" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0731053 0.0243241 0.001" pos="-0.107296 -0.369281 0.62987" quat="0.571465 -0.288696 -0.147476 0.753879" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0927314 0.0386233 0.001" pos="0.185202 -0.713416 0.499715" quat="0.717933 0.163446 -0.294327 -0.609286" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0562562 0.0180209 0.001" pos="-0.00322044 -0.685039 0.566853" quat="0.428561 -0.219629 -0.318475 -0.8165" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0979957 0.0306907 0.001" pos="-0.185487 -0.714408 0.488153" quat="0.591323 0.101286 0.235935 -0.764469" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0966794 0.0344934 0.001" pos="0.449182 -0.467143 0.59193" quat="0.836047 0.303658 0.415211 -0.190833" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.120767 0.05 0.001" pos="-0.0974133 -0.417552 0.759785" quat="0.76818 0.0126959 -0.436022 0.46864" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.112739 0.0490302 0.001" pos="-0.139125 -0.242435 0.416991" quat="0.183329 -0.248546 0.0120592 0.951036" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.042859 0.0173633 0.001" pos="-0.0646691 -0.285378 0.43408" quat="0.269593 -0.395016 0.183523 0.858837" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0997137 0.0398961 0.001" pos="0.154143 -0.663084 0.454094" quat="0.84329 0.359317 0.321502 -0.237464" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.041875 0.0184894 0.001" pos="-0.023159 -0.247725 0.483732" quat="0.535122 -0.179626 0.229741 0.792842" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.091548 0.034179 0.001" pos="-0.159549 -0.683607 0.400124" quat="0.0557608 0.313475 0.109838 -0.941573" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.121048 0.0462504 0.001" pos="-0.241916 -0.664969 0.436079" quat="0.316346 0.229095 0.28547 -0.875184" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0969207 0.0339122 0.001" pos="-0.163246 -0.616499 0.649749" quat="0.537735 0.165405 -0.102937 -0.820296" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0831983 0.025525 0.001" pos="0.335054 -0.658591 0.681767" quat="0.836245 0.0987758 0.351431 -0.409188" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0906038 0.0291161 0.001" pos="-0.209115 -0.467441 0.641925" quat="0.149712 -0.125269 -0.542346 0.817162" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0500869 0.0201998 0.001" pos="0.291543 -0.604185 0.491269" quat="0.915444 -0.0899683 -0.316785 -0.231334" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.115174 0.0439604 0.001" pos="0.130589 -0.638403 0.602964" quat="-0.231591 -0.540348 0.348348 -0.730098" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0601146 0.0198454 0.001" pos="0.0898311 -0.64028 0.605595" quat="0.791745 0.0496973 -0.607918 0.0332441" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0445797 0.0156338 0.001" pos="0.0668904 -0.686498 0.501748" quat="0.733785 0.0746056 0.243887 -0.629692" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0913747 0.0291553 0.001" pos="0.304349 -0.430914 0.82555" quat="0.676389 0.149194 -0.0395873 0.720189" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0792963 0.0261222 0.001" pos="-0.196603 -0.49365 0.676968" quat="0.719858 -0.179952 -0.509864 -0.43527" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.111218 0.0448921 0.001" pos="-0.13495 -0.741133 0.515448" quat="0.514719 0.559888 -0.388522 -0.520231" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0937706 0.0287668 0.001" pos="0.275759 -0.549719 0.381546" quat="0.872846 -0.152518 0.375354 0.272007" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.115285 0.04282 0.001" pos="-0.117463 -0.759773 0.410481" quat="0.628407 0.129248 0.338688 -0.688251" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0791409 0.0351134 0.001" pos="0.0144491 -0.315677 0.512728" quat="0.947486 -0.0657456 -0.0825091 0.301895" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0570158 0.0233834 0.001" pos="0.293984 -0.54927 0.829033" quat="0.808706 -0.0160044 -0.463776 0.361457" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0832238 0.0353829 0.001" pos="0.280051 -0.653623 0.530294" quat="0.747828 -0.384302 -0.154029 -0.51898" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.064398 0.0275991 0.001" pos="0.219799 -0.653957 0.521515" quat="0.744582 -0.292671 -0.207647 -0.562871" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.109809 0.0435102 0.001" pos="-0.173901 -0.461097 0.53884" quat="0.346494 -0.0147477 -0.236808 -0.90755" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0433742 0.015 0.001" pos="0.354957 -0.487895 0.768726" quat="0.596429 0.416844 -0.362523 0.582315" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0495907 0.0167558 0.001" pos="0.258769 -0.631594 0.465763" quat="0.919951 0.221524 0.257436 -0.195813" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0646946 0.0220765 0.001" pos="-0.0859772 -0.372532 0.639145" quat="0.729955 -0.0689821 0.108917 0.671226" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0884297 0.0297146 0.001" pos="-0.233917 -0.328294 0.558223" quat="0.433183 -0.323194 -0.0301426 0.840827" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0545286 0.0240433 0.001" pos="0.152886 -0.684789 0.500523" quat="0.506022 0.229168 -0.635176 -0.536633" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0417597 0.0170318 0.001" pos="-0.1695 -0.485714 0.662481" quat="0.236417 0.0466043 0.170947 0.95536" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.117602 0.0360077 0.001" pos="0.302047 -0.499312 0.85414" quat="0.762318 0.253869 -0.322812 0.500214" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0695089 0.0219633 0.001" pos="0.383715 -0.58517 0.745713" quat="0.963484 -0.228304 0.0196227 0.138529" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0654043 0.0236535 0.001" pos="-0.246708 -0.415201 0.696088" quat="0.467887 0.55205 -0.136326 0.676563" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0798194 0.0316472 0.001" pos="0.335396 -0.566795 0.824163" quat="0.855686 -0.0186671 -0.48987 0.165774" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0986728 0.0330317 0.001" pos="0.0243048 -0.746208 0.447979" quat="0.453234 0.462638 0.0157942 -0.761771" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.113835 0.0347345 0.001" pos="0.00677481 -0.270122 0.602172" quat="0.795697 0.301192 -0.295623 0.434462" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.052096 0.0227394 0.001" pos="-0.284706 -0.396427 0.622257" quat="0.477783 0.127417 0.273711 0.824967" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.102632 0.037368 0.001" pos="0.241527 -0.546378 0.559537" quat="0.793764 0.261758 -0.348521 0.42421" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0699407 0.0301871 0.001" pos="0.0262381 -0.704806 0.60517" quat="0.582409 -0.253751 -0.509709 -0.580178" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0911696 0.0375243 0.001" pos="0.126282 -0.300509 0.483792" quat="0.859166 -0.0478287 0.254743 0.441195" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0424971 0.015 0.001" pos="0.188002 -0.639122 0.539094" quat="-0.0331407 -0.690747 0.0690734 -0.719027" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0699612 0.0282179 0.001" pos="0.242486 -0.62382 0.401561" quat="0.882633 -0.105329 0.451525 -0.0773949" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.051598 0.0182233 0.001" pos="0.00197941 -0.709307 0.564216" quat="0.418902 -0.139392 -0.342073 -0.829504" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.053061 0.0181321 0.001" pos="-0.0368848 -0.449539 0.71389" quat="0.95792 -0.00497972 -0.274651 -0.0832511" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0912297 0.0330645 0.001" pos="-0.0470174 -0.314487 0.562612" quat="0.202595 0.268332 0.0715079 0.939063" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.122947 0.05 0.001" pos="-0.14387 -0.27885 0.419078" quat="0.286092 -0.0745147 0.580988 0.758322" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.110369 0.0442806 0.001" pos="-0.140526 -0.638076 0.595658" quat="0.0918875 0.514093 -0.0514941 0.851242" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0735355 0.0245292 0.001" pos="-0.0404903 -0.400872 0.686229" quat="0.878035 0.345147 -0.0292663 0.330261" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0993465 0.0307018 0.001" pos="-0.196627 -0.384402 0.489308" quat="-0.0421655 0.166247 -0.425077 -0.888759" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.124087 0.05 0.001" pos="-0.118181 -0.7675 0.406075" quat="0.557959 0.321391 0.097953 -0.758811" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0721012 0.0233412 0.001" pos="0.25746 -0.667656 0.522873" quat="0.623401 -0.564703 0.0507945 -0.538426" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.092566 0.0322269 0.001" pos="0.312521 -0.338184 0.787207" quat="0.548128 -0.0101709 -0.355216 0.757148" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0880361 0.0350278 0.001" pos="0.242521 -0.694413 0.388812" quat="0.765271 0.0819751 0.24524 -0.58949" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0631793 0.0199696 0.001" pos="0.289813 -0.6963 0.779763" quat="0.551479 -0.0395348 -0.071906 -0.830143" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.113341 0.0469448 0.001" pos="0.266926 -0.470071 0.92262" quat="0.382463 0.322537 -0.269416 0.822865" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.103888 0.0329097 0.001" pos="0.141452 -0.303387 0.500709" quat="0.960645 -0.152668 0.0183638 0.231337" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.103741 0.0353277 0.001" pos="0.433683 -0.346468 0.722377" quat="0.794364 0.00494639 -0.186562 0.578062" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0967098 0.041911 0.001" pos="0.253752 -0.535701 0.897576" quat="0.00449039 -0.485141 0.0223724 -0.874138" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0415728 0.0169709 0.001" pos="0.238585 -0.567239 0.440598" quat="0.900153 -0.0380367 0.310123 0.303483" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.114633 0.0490733 0.001" pos="0.042162 -0.429599 0.65744" quat="0.974264 0.191129 -0.041359 0.112107" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0805114 0.0295907 0.001" pos="-0.0380854 -0.227194 0.457594" quat="0.450037 -0.356148 -0.0393964 0.817969" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0716179 0.0215627 0.001" pos="0.160291 -0.702185 0.445114" quat="0.552659 0.371914 -0.25912 -0.69936" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.121627 0.0416836 0.001" pos="0.337147 -0.310089 0.695807" quat="0.669491 -0.256686 -0.117404 0.687103" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.073013 0.0306281 0.001" pos="0.348308 -0.456892 0.829892" quat="0.621573 -0.270538 -0.541306 -0.497438" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0726177 0.0290235 0.001" pos="0.228668 -0.666262 0.436419" quat="0.789149 0.428429 0.0388381 -0.438388" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0474629 0.0201686 0.001" pos="-0.195013 -0.582997 0.570284" quat="0.368039 0.205422 -0.197428 0.885083" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0878745 0.0282614 0.001" pos="0.0188596 -0.430273 0.702225" quat="0.961763 -0.24147 -0.127946 -0.0182907" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.064021 0.0256844 0.001" pos="-0.153597 -0.379627 0.695522" quat="0.827028 0.330509 -0.40409 0.208566" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0665082 0.0255759 0.001" pos="0.355913 -0.41352 0.722145" quat="0.688373 0.416662 -0.103813 0.584601" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.120725 0.0377362 0.001" pos="-0.157473 -0.268599 0.447226" quat="0.411701 -0.00176708 0.63411 0.654525" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.110431 0.0435412 0.001" pos="-0.00180422 -0.207717 0.554588" quat="0.789847 -0.0471077 -0.408648 0.454895" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.080296 0.0344726 0.001" pos="-0.0578181 -0.248996 0.390435" quat="-0.0440637 -0.621394 -0.32104 0.713345" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0504242 0.0199799 0.001" pos="0.284657 -0.558489 0.834297" quat="0.622304 0.437918 -0.207604 0.614708" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.042266 0.015 0.001" pos="0.333782 -0.668398 0.733424" quat="0.742763 0.258714 0.209114 -0.58107" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0541041 0.0187791 0.001" pos="0.00300407 -0.703803 0.49244" quat="0.430713 0.25418 0.0275189 -0.865518" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0811042 0.0318392 0.001" pos="0.444436 -0.461785 0.733237" quat="0.950358 0.244734 0.0261941 -0.190367" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0954468 0.039689 0.001" pos="0.271116 -0.682388 0.440944" quat="0.928191 0.229367 0.191439 -0.221816" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.105444 0.0461981 0.001" pos="0.215869 -0.601245 0.589857" quat="0.675729 0.413348 -0.419189 0.443638" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.106596 0.045119 0.001" pos="0.0387945 -0.2165 0.426376" quat="0.815787 0.0426521 0.463533 0.343234" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.117328 0.0416585 0.001" pos="-0.0657412 -0.246978 0.532874" quat="0.765327 -0.00858013 -0.0386244 0.642424" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.123996 0.0445361 0.001" pos="-0.13434 -0.310596 0.642345" quat="0.5946 -0.0248938 0.18737 0.781488" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0933182 0.0361845 0.001" pos="-0.27864 -0.421864 0.523703" quat="0.0160287 -0.324153 -0.375312 0.868222" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.104642 0.0331984 0.001" pos="0.00127557 -0.264828 0.432162" quat="0.55435 -0.216505 0.373374 0.711628" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0731964 -0.300106 0.3" quat="0.943673 0 0 -0.330879" material="board"/>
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
    <body name="avocado" pos="0.0368036 -0.340106 0.58488" quat="0.989639 -0.143571 -0.00155617 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0187781 0.0187781 0.0193148" pos="0 0 -0.00622599" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0128995 0.0128995 0.0173532" pos="0 0 0.00818761" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0235408 0.00155491 -0.000391058 0.0449633" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00155491 -0.000391058 0.0449633 0.00621963 -0.00156423 0.0663857" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00621963 -0.00156423 0.0663857 0.0139942 -0.00351952 0.0878082" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.00243386 -0.0768249 0.611752" xyaxes="-0.988685 -0.150008 0 0.0183313 -0.12082 0.992505" fovy="69.4"/>
  </worldbody>
</mujoco>
