<mujoco model="hard-v1-186">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.325035" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.325035 0.100398 -0.617588 0.548461" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.100398 -0.617588 0.548461 0.155375 -0.596881 0.704313" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.155375 -0.596881 0.704313 0.152393 -0.606827 0.826498" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.155375 -0.596881 0.704313 0.168423 -0.541568 0.810806" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.155375 -0.596881 0.704313 0.167462 -0.61412 0.829282" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.100398 -0.617588 0.548461 0.129914 -0.616648 0.734882" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.129914 -0.616648 0.734882 0.221243 -0.609221 0.845304" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.129914 -0.616648 0.734882 0.19855 -0.640306 0.841707" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="0.129914 -0.616648 0.734882 0.112734 -0.649216 0.846032" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.100398 -0.617588 0.548461 0.174994 -0.599369 0.70462" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.174994 -0.599369 0.70462 0.180356 -0.567263 0.835582" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.174994 -0.599369 0.70462 0.196178 -0.55389 0.80614" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.325035 0.119965 -0.501793 0.543271" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.119965 -0.501793 0.543271 0.199653 -0.546654 0.675992" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.199653 -0.546654 0.675992 0.272882 -0.52236 0.757409" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.199653 -0.546654 0.675992 0.283402 -0.588411 0.747184" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.119965 -0.501793 0.543271 0.172072 -0.514464 0.716066" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.172072 -0.514464 0.716066 0.216489 -0.448615 0.825348" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.172072 -0.514464 0.716066 0.1467 -0.518547 0.844124" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="0.119965 -0.501793 0.543271 0.234351 -0.551522 0.63772" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.234351 -0.551522 0.63772 0.343227 -0.601892 0.665137" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.234351 -0.551522 0.63772 0.324066 -0.587338 0.654901" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.012" fromto="0.01 -0.5 0.325035 0.00417179 -0.416168 0.561344" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="0.00417179 -0.416168 0.561344 0.0617418 -0.327671 0.711002" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.0617418 -0.327671 0.711002 0.0632041 -0.31134 0.757163" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.0617418 -0.327671 0.711002 0.057555 -0.302638 0.731867" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.0617418 -0.327671 0.711002 0.0571172 -0.304306 0.737331" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="0.00417179 -0.416168 0.561344 -0.0613946 -0.307463 0.657956" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.0613946 -0.307463 0.657956 -0.0682047 -0.288309 0.661801" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.0613946 -0.307463 0.657956 -0.0731713 -0.289342 0.665421" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="0.00417179 -0.416168 0.561344 -0.00119947 -0.398173 0.724981" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.00119947 -0.398173 0.724981 0.0282026 -0.368329 0.825505" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="-0.00119947 -0.398173 0.724981 -0.00637197 -0.436935 0.84986" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="-0.00119947 -0.398173 0.724981 0.0131654 -0.327203 0.799626" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.012" fromto="0.01 -0.5 0.325035 -0.125816 -0.521688 0.516893" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="-0.125816 -0.521688 0.516893 -0.197741 -0.602459 0.659823" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="-0.197741 -0.602459 0.659823 -0.203899 -0.648578 0.78298" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.197741 -0.602459 0.659823 -0.221045 -0.668548 0.779682" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.0069282" fromto="-0.125816 -0.521688 0.516893 -0.180795 -0.58906 0.642399" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="-0.180795 -0.58906 0.642399 -0.261614 -0.59232 0.705392" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="-0.180795 -0.58906 0.642399 -0.191279 -0.602466 0.752049" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.0069282" fromto="-0.125816 -0.521688 0.516893 -0.185906 -0.461645 0.665934" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="-0.185906 -0.461645 0.665934 -0.281254 -0.425087 0.743145" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="-0.185906 -0.461645 0.665934 -0.213574 -0.443415 0.780667" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.012" fromto="0.01 -0.5 0.325035 -0.0513189 -0.636803 0.558452" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.0069282" fromto="-0.0513189 -0.636803 0.558452 -0.168396 -0.793754 0.656593" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00489898" fromto="-0.168396 -0.793754 0.656593 -0.190292 -0.889073 0.716514" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.00489898" fromto="-0.168396 -0.793754 0.656593 -0.303185 -0.835445 0.750007" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.0069282" fromto="-0.0513189 -0.636803 0.558452 -0.156709 -0.764882 0.666971" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.00489898" fromto="-0.156709 -0.764882 0.666971 -0.271603 -0.827914 0.749041" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.00489898" fromto="-0.156709 -0.764882 0.666971 -0.178845 -0.884685 0.738613" material="bark"/>
    <geom name="branch_51" type="capsule" size="0.0069282" fromto="-0.0513189 -0.636803 0.558452 -0.188195 -0.745257 0.682765" material="bark"/>
    <geom name="branch_52" type="capsule" size="0.004" fromto="-0.188195 -0.745257 0.682765 -0.254154 -0.759943 0.829949" material="bark"/>
    <geom name="branch_53" type="capsule" size="0.004" fromto="-0.188195 -0.745257 0.682765 -0.325849 -0.819539 0.741" material="bark"/>
    <geom name="branch_54" type="capsule" size="0.004" fromto="-0.188195 -0.745257 0.682765 -0.294246 -0.761698 0.760307" material="bark"/>
    <geom name="branch_55" type="capsule" size="0.003" fromto="-0.000171234 -0.401618 0.693656 -0.0197523 -0.363617 0.688834" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0602951 0.0228133 0.001" pos="0.135303 -0.475288 0.799982" quat="0.527382 0.0562455 0.204955 0.822617" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0530021 0.0162083 0.001" pos="-0.327078 -0.776115 0.680156" quat="0.219382 -0.233842 0.354419 0.878394" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.085896 0.038456 0.001" pos="-0.360082 -0.756557 0.751337" quat="0.360405 -0.210126 -0.532344 0.73659" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0935452 0.0329828 0.001" pos="-0.174064 -0.759928 0.903214" quat="0.591819 -0.720189 -0.229916 -0.279672" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.118557 0.0478526 0.001" pos="-0.0162076 -0.642623 0.835444" quat="0.02517 -0.0473882 -0.42486 -0.903667" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0569348 0.0185858 0.001" pos="0.0305563 -0.337317 0.792973" quat="0.430279 -0.353918 -0.342545 -0.756482" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0848396 0.0257595 0.001" pos="-0.29397 -0.51736 0.745678" quat="0.482424 -0.029028 -0.317514 -0.815849" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.124651 0.0387888 0.001" pos="-0.211456 -0.328259 0.786583" quat="0.746716 0.206043 -0.205787 0.598008" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0524535 0.0213944 0.001" pos="-0.287388 -0.654621 0.707456" quat="0.555681 0.0128687 -0.0467559 -0.82998" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0737577 0.0324185 0.001" pos="0.254172 -0.540407 0.809088" quat="0.994035 -0.0684234 -0.0731909 0.0430766" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0858023 0.0307861 0.001" pos="-0.284824 -0.896451 0.750727" quat="0.0613556 -0.165349 -0.140204 -0.974288" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.117186 0.0403304 0.001" pos="-0.318244 -0.926047 0.678376" quat="0.653341 0.0736247 0.218839 -0.720996" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.042005 0.015 0.001" pos="-0.303875 -0.85359 0.703495" quat="0.645119 -0.0745971 0.40653 -0.642644" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0420636 0.0162762 0.001" pos="-0.299534 -0.796917 0.71586" quat="0.405097 0.206261 0.0631349 -0.888463" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0585519 0.019884 0.001" pos="0.288031 -0.617625 0.815664" quat="0.934884 0.282873 0.180508 -0.115726" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.118655 0.05 0.001" pos="0.321805 -0.655697 0.778716" quat="0.954267 0.159933 0.151093 -0.202404" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0728966 0.0243584 0.001" pos="0.239988 -0.572259 0.75082" quat="0.942208 0.128948 0.218326 0.218974" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.107501 0.0339782 0.001" pos="-0.365588 -0.813674 0.856728" quat="-0.286428 0.505731 0.436355 0.68687" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0573866 0.0228373 0.001" pos="-0.325986 -0.793304 0.668234" quat="-0.0161388 0.38238 -0.06257 -0.921743" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.104061 0.0346254 0.001" pos="-0.164466 -0.81595 0.815484" quat="0.71021 0.0355985 -0.702656 0.024678" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.105162 0.0398926 0.001" pos="0.316852 -0.413089 0.733632" quat="0.790408 -0.241279 -0.0461331 0.561169" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0478196 0.020976 0.001" pos="0.0291851 -0.313961 0.795173" quat="0.752036 0.0521466 0.091291 0.650683" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.112967 0.0472631 0.001" pos="0.108971 -0.349042 0.840716" quat="0.828722 0.101478 -0.539031 -0.111215" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0545881 0.0224145 0.001" pos="0.270487 -0.653428 0.76836" quat="0.631466 -0.091966 -0.130442 -0.7588" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.115345 0.0489426 0.001" pos="0.166307 -0.766406 0.846441" quat="0.831837 0.0986896 -0.0953354 -0.537791" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0757133 0.0275488 0.001" pos="0.0918499 -0.427806 0.810391" quat="0.867484 -0.391984 0.0160445 -0.30588" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0647915 0.0252934 0.001" pos="0.0560511 -0.315912 0.765408" quat="0.81769 0.307935 0.246584 0.419232" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.122389 0.0481409 0.001" pos="-0.307725 -0.918363 0.66068" quat="0.508116 0.197603 0.217802 -0.809527" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0426746 0.0161518 0.001" pos="-0.212189 -0.773693 0.867047" quat="0.833883 0.410419 -0.367112 0.037739" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0488117 0.0176059 0.001" pos="-0.198334 -0.737514 0.844014" quat="0.906364 0.117942 -0.344841 0.213725" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.105048 0.0346907 0.001" pos="-0.224711 -0.659467 0.884681" quat="0.629336 0.463261 0.0530259 0.621703" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.108155 0.0408584 0.001" pos="0.0547084 -0.511912 0.838638" quat="0.168463 0.118834 -0.196774 0.958529" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0991191 0.0311942 0.001" pos="0.00676378 -0.620816 0.832883" quat="0.111297 0.0400884 -0.420281 0.89965" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0872261 0.0390275 0.001" pos="-0.320164 -0.749874 0.769987" quat="0.354414 0.196505 0.0196621 0.913997" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0868707 0.0291483 0.001" pos="0.35271 -0.517833 0.61211" quat="0.945269 0.0603179 0.198022 0.252223" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.049969 0.0181186 0.001" pos="-0.0252984 -0.285122 0.774308" quat="0.458621 -0.0904239 0.0868014 0.879747" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.097798 0.0388432 0.001" pos="0.195801 -0.617211 0.827577" quat="0.802178 0.173198 -0.292416 -0.490924" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0935299 0.0362881 0.001" pos="0.0803068 -0.393152 0.898322" quat="0.752782 0.576759 -0.0575197 0.312026" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0966474 0.0345589 0.001" pos="-0.120607 -0.479154 0.822372" quat="0.907427 -0.272142 -0.223147 -0.22961" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.10559 0.0383627 0.001" pos="-0.0917569 -0.910016 0.762125" quat="0.933326 -0.114875 -0.244671 -0.23631" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0844684 0.0320463 0.001" pos="-0.0256187 -0.269055 0.771875" quat="0.227652 0.0410755 -0.151467 0.961013" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.114268 0.0411373 0.001" pos="-0.12712 -0.966289 0.644476" quat="0.814669 -0.2454 0.382039 -0.360747" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.114245 0.0480086 0.001" pos="0.166589 -0.494616 0.833338" quat="0.649889 -0.258717 -0.503928 0.506721" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0661151 0.0244634 0.001" pos="-0.351628 -0.88189 0.704446" quat="0.251428 0.371724 -0.177798 -0.875782" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0418415 0.0154888 0.001" pos="0.054538 -0.25962 0.705186" quat="0.64875 0.214168 0.514268 0.518445" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0943499 0.0338243 0.001" pos="-0.281541 -0.920257 0.726552" quat="0.159712 0.0700983 -0.0852432 -0.980975" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0736525 0.0254543 0.001" pos="0.244153 -0.540582 0.839274" quat="0.0228409 -0.580904 0.145439 -0.800548" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.124203 0.0384211 0.001" pos="-0.0738649 -0.936851 0.756323" quat="0.942455 -0.12695 -0.155968 -0.267089" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0641038 0.0202671 0.001" pos="0.0705896 -0.501232 0.843312" quat="0.0766616 0.08215 0.543828 0.83164" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0610601 0.019341 0.001" pos="-0.236049 -0.886247 0.760551" quat="0.752948 -0.171596 -0.0873756 -0.629277" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0500449 0.0166235 0.001" pos="0.145051 -0.702391 0.835903" quat="0.848684 0.102887 -0.10383 -0.5083" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0860696 0.0294666 0.001" pos="0.161624 -0.365359 0.827608" quat="0.384543 0.298023 0.483142 0.727931" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.106094 0.0361409 0.001" pos="0.325334 -0.495269 0.796923" quat="0.837284 -0.198559 -0.391069 0.326488" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0954746 0.0394152 0.001" pos="-0.0986652 -0.659503 0.735815" quat="0.890617 0.409155 -0.163802 -0.112079" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.121523 0.0457532 0.001" pos="-0.0882682 -0.452353 0.818906" quat="0.900949 -0.347056 -0.236997 -0.108056" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0995875 0.0312794 0.001" pos="-0.294879 -0.804152 0.611864" quat="-0.0593623 -0.311765 -0.183069 0.930465" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0457396 0.0183666 0.001" pos="-0.260371 -0.614332 0.749455" quat="0.133045 0.265396 0.282539 0.91216" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0643241 0.0251816 0.001" pos="-0.298091 -0.473573 0.803626" quat="0.611406 -0.141618 -0.481893 -0.611479" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0990573 0.0337852 0.001" pos="0.189337 -0.618439 0.878949" quat="0.781309 -0.276528 0.00264093 -0.559537" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.052102 0.0185178 0.001" pos="-0.231407 -0.61605 0.813946" quat="0.442386 0.454845 -0.0174821 0.772726" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.121348 0.0444139 0.001" pos="0.276024 -0.538883 0.813854" quat="0.953598 -0.0762464 -0.145793 0.252153" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0572767 0.0224914 0.001" pos="0.336784 -0.5484 0.735906" quat="0.966404 -0.090167 0.169836 -0.170557" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0669476 0.0272953 0.001" pos="0.234519 -0.57157 0.829454" quat="0.94949 -0.13758 -0.15815 0.233513" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0733902 0.0264523 0.001" pos="-0.107417 -0.623952 0.737625" quat="0.952861 -0.210003 -0.119076 -0.183779" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.118441 0.0444851 0.001" pos="-0.310971 -0.942139 0.683654" quat="0.427912 0.3777 -0.321002 -0.755772" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0773912 0.0232438 0.001" pos="-0.250174 -0.904086 0.796735" quat="0.736726 -0.270566 -0.12764 -0.606413" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0852819 0.0367787 0.001" pos="0.163368 -0.521992 0.868554" quat="0.664399 0.195583 -0.0852701 0.716275" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0427788 0.0151483 0.001" pos="-0.0261652 -0.310653 0.756448" quat="0.445398 -0.107131 0.0395064 0.888022" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.124234 0.05 0.001" pos="0.232333 -0.516756 0.888801" quat="0.754936 0.26452 -0.0528785 0.59775" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.120041 0.0455296 0.001" pos="0.323583 -0.677142 0.568206" quat="0.788844 -0.0413819 0.400732 -0.464142" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.06459 0.0225875 0.001" pos="0.0937579 -0.360686 0.779386" quat="0.990924 0.0343116 0.0506049 0.119712" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.123846 0.05 0.001" pos="-0.337721 -0.645351 0.822368" quat="0.551971 0.196902 -0.118978 0.8015" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.101461 0.0305633 0.001" pos="0.263468 -0.50173 0.763562" quat="0.956652 -0.113003 0.0105943 0.268208" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0661328 0.0210315 0.001" pos="0.0743072 -0.621399 0.843012" quat="0.0789832 -0.11197 0.10744 -0.984724" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0782836 0.03002 0.001" pos="0.1151 -0.457455 0.802468" quat="0.146358 0.298428 0.149179 0.931271" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0961987 0.0420868 0.001" pos="0.0740316 -0.562001 0.865903" quat="0.0965975 0.113809 -0.49788 0.854302" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0959277 0.0414456 0.001" pos="-0.281083 -0.863537 0.755614" quat="0.628362 0.107717 -0.268059 -0.722289" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0672842 0.0275543 0.001" pos="-0.263855 -0.739182 0.731301" quat="0.333929 0.223721 0.107378 0.909346" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0696129 0.0243532 0.001" pos="-0.0146617 -0.498447 0.772796" quat="0.653169 -0.0831398 0.145378 -0.738461" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0662045 0.0224597 0.001" pos="-0.253811 -0.913136 0.725778" quat="0.176837 0.0844902 -0.0214855 -0.980372" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0878211 0.0287113 0.001" pos="-0.306593 -0.856709 0.820171" quat="0.593074 -0.35093 -0.362623 -0.627388" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0557098 0.0179178 0.001" pos="-0.273033 -0.82462 0.747386" quat="0.616979 -0.155561 0.0516437 -0.769721" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.112885 0.03869 0.001" pos="-0.272235 -0.961164 0.64986" quat="0.124081 0.405248 -0.455885 -0.782654" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0572989 0.0240005 0.001" pos="-0.0264219 -0.323986 0.712793" quat="0.551708 0.0626129 0.398262 0.730127" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0963125 0.0397762 0.001" pos="-0.216426 -0.501165 0.79073" quat="0.581336 0.221569 -0.000483417 0.782915" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.121179 0.05 0.001" pos="0.18278 -0.68645 0.899565" quat="0.704605 -0.113671 -0.244568 -0.656352" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0666982 0.0293907 0.001" pos="0.0662416 -0.512463 0.842916" quat="0.0322443 0.0275245 0.164464 0.985472" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.111318 0.0399334 0.001" pos="-0.135319 -0.295335 0.768505" quat="0.223411 0.426712 -0.387714 0.785928" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0863797 0.0338721 0.001" pos="-0.20442 -0.547863 0.74525" quat="0.672592 0.0456281 -0.343761 -0.653733" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.108997 0.0340999 0.001" pos="0.330749 -0.645538 0.799864" quat="0.952116 0.187198 0.156165 -0.184511" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0600633 0.0261561 0.001" pos="-0.148347 -0.441898 0.817784" quat="0.632464 0.731072 -0.159426 0.200264" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0961847 0.0411134 0.001" pos="-0.159323 -0.75353 0.755843" quat="0.872913 0.0270398 0.0201812 -0.486707" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.120047 0.05 0.001" pos="0.35157 -0.735277 0.684541" quat="0.629928 -0.366166 0.255377 -0.635528" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0620171 0.019498 0.001" pos="-0.208996 -0.673862 0.737672" quat="0.607894 -0.0439028 -0.0218498 -0.792503" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.104333 0.0388765 0.001" pos="-0.24201 -0.81282 0.837153" quat="0.621126 -0.422651 -0.300264 -0.587716" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0854125 0.0318091 0.001" pos="-0.252916 -0.544481 0.793247" quat="0.623328 0.393411 -0.329414 0.590064" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.105313 0.0442952 0.001" pos="0.332274 -0.589923 0.750829" quat="0.853194 0.0231736 -0.513319 -0.0895922" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0773884 0.0325863 0.001" pos="0.305992 -0.44028 0.734828" quat="0.795002 -0.246556 -0.0368557 0.553013" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.116799 0.0367926 0.001" pos="0.0563401 -0.323969 0.858215" quat="0.851083 -0.0615156 -0.343132 0.3926" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0947937 0.0305139 0.001" pos="-0.177506 -0.535001 0.822764" quat="0.797593 0.123176 -0.377657 -0.453924" material="leaf"/>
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
    <body name="avocado" pos="-0.0169885 -0.352924 0.577139" quat="0.997845 0.0518956 0.0401461 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0200758 0.0200758 0.0278549" pos="0 0 -0.00200064" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0183481 0.0183481 0.0272246" pos="0 0 0.00263098" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0278555 -0.00130537 0.000102392 0.0557768" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00130537 0.000102392 0.0557768 -0.00522147 0.00040957 0.083698" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00522147 0.00040957 0.083698 -0.0117483 0.000921532 0.111619" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0502827 -0.00121942 0.595851" xyaxes="-0.995549 -0.0942437 0 0.00498487 -0.052658 0.9986" fovy="69.4"/>
  </worldbody>
</mujoco>
