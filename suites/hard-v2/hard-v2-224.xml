<mujoco model="hard-v2-224">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.321873" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.321873 0.0323776 -0.435984 0.485438" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0323776 -0.435984 0.485438 0.0879614 -0.341934 0.553474" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.0879614 -0.341934 0.553474 0.157966 -0.303928 0.598617" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.0879614 -0.341934 0.553474 0.0795745 -0.25401 0.596054" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.0879614 -0.341934 0.553474 0.142647 -0.288268 0.563713" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0323776 -0.435984 0.485438 0.0684141 -0.431338 0.602481" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.0684141 -0.431338 0.602481 0.0725059 -0.380987 0.675593" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="0.0684141 -0.431338 0.602481 0.0798661 -0.447426 0.679404" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.321873 -0.0489634 -0.503009 0.51102" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="-0.0489634 -0.503009 0.51102 -0.125191 -0.525977 0.606857" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.125191 -0.525977 0.606857 -0.153316 -0.496112 0.694609" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.125191 -0.525977 0.606857 -0.210055 -0.533014 0.644951" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="-0.125191 -0.525977 0.606857 -0.175615 -0.56 0.663081" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="-0.0489634 -0.503009 0.51102 -0.135885 -0.523071 0.611567" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.135885 -0.523071 0.611567 -0.187525 -0.561212 0.667869" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.135885 -0.523071 0.611567 -0.212756 -0.494408 0.666402" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.135885 -0.523071 0.611567 -0.199237 -0.483076 0.675538" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.321873 -0.0389065 -0.623558 0.492822" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00848528" fromto="-0.0389065 -0.623558 0.492822 -0.13457 -0.660231 0.596505" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.006" fromto="-0.13457 -0.660231 0.596505 -0.197514 -0.640668 0.68586" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.006" fromto="-0.13457 -0.660231 0.596505 -0.223027 -0.682764 0.632376" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="-0.0389065 -0.623558 0.492822 -0.0613903 -0.772361 0.569535" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="-0.0613903 -0.772361 0.569535 -0.0647471 -0.850889 0.675819" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="-0.0613903 -0.772361 0.569535 -0.122162 -0.838628 0.632136" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.321873 0.0772025 -0.531611 0.514464" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="0.0772025 -0.531611 0.514464 0.184284 -0.558268 0.587735" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="0.184284 -0.558268 0.587735 0.266759 -0.532274 0.634342" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.006" fromto="0.184284 -0.558268 0.587735 0.228907 -0.573515 0.666981" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00848528" fromto="0.0772025 -0.531611 0.514464 0.143827 -0.587141 0.603017" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.006" fromto="0.143827 -0.587141 0.603017 0.153431 -0.630835 0.677236" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.006" fromto="0.143827 -0.587141 0.603017 0.197183 -0.642386 0.635429" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.003" fromto="0.0710872 -0.398444 0.650244 0.0369329 -0.34509 0.615412" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0459763 0.0179825 0.001" pos="-0.214241 -0.497327 0.692424" quat="0.0150982 0.0138808 0.314261 -0.949115" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.1149 0.0417963 0.001" pos="-0.036575 -0.918594 0.595157" quat="0.827196 -0.0437825 0.0232871 -0.559721" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0857798 0.0301142 0.001" pos="-0.24727 -0.522036 0.684953" quat="0.10368 -0.0295277 0.0749806 -0.991341" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0883631 0.0279605 0.001" pos="0.184884 -0.39018 0.619943" quat="0.876026 0.221761 -0.325433 -0.278377" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.109589 0.0458832 0.001" pos="0.196839 -0.738738 0.636658" quat="0.813634 -0.122512 0.250326 -0.510222" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.124626 0.05 0.001" pos="0.0636487 -0.862372 0.625073" quat="0.963984 -0.152953 -0.0110161 -0.217297" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0754281 0.030253 0.001" pos="-0.0773802 -0.468765 0.731008" quat="0.952506 -0.028487 -0.254828 0.164269" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.123357 0.0461721 0.001" pos="-0.23607 -0.821744 0.567681" quat="0.0417175 0.171986 0.225522 -0.958029" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.108562 0.0351532 0.001" pos="-0.0599487 -0.884523 0.721914" quat="0.850366 0.0367165 -0.470327 -0.233069" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0965692 0.036508 0.001" pos="0.315718 -0.571399 0.600844" quat="0.987799 -0.0782807 0.134104 -0.011884" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.070131 0.0315485 0.001" pos="0.303619 -0.606499 0.64295" quat="0.951033 -0.185313 0.181222 -0.168389" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.109155 0.0411533 0.001" pos="-0.254616 -0.774846 0.565187" quat="0.389789 0.383913 -0.186063 -0.816123" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0991294 0.0366242 0.001" pos="-0.150928 -0.565033 0.775904" quat="0.69715 0.417512 -0.510272 0.281583" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.065399 0.0245819 0.001" pos="-0.217557 -0.556557 0.702673" quat="0.527175 -0.214622 -0.316773 -0.758735" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.10031 0.0440644 0.001" pos="-0.102216 -0.585251 0.704725" quat="0.754566 0.415991 -0.165199 0.479886" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0583624 0.0258577 0.001" pos="0.114961 -0.25739 0.616177" quat="0.608874 0.182172 -0.180626 0.75064" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.079282 0.0337227 0.001" pos="0.185443 -0.648749 0.693615" quat="0.43 -0.349368 0.177624 -0.813321" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.068366 0.0289848 0.001" pos="0.0882922 -0.304155 0.647352" quat="0.762457 -0.115501 0.127665 0.623715" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.11406 0.05 0.001" pos="-0.232038 -0.427432 0.692441" quat="0.547438 0.0992453 -0.280629 0.782119" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0635771 0.0237562 0.001" pos="0.122276 -0.442282 0.680449" quat="0.846768 0.340448 -0.40396 -0.0624098" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0908039 0.0280486 0.001" pos="0.015557 -0.914727 0.658575" quat="0.834769 -0.426359 0.207467 -0.279885" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.122949 0.0445368 0.001" pos="-0.297364 -0.426401 0.598309" quat="0.182669 -0.322458 -0.129747 0.919684" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0568442 0.0245036 0.001" pos="0.125171 -0.219246 0.55411" quat="0.611293 0.0685463 0.194995 0.763937" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0880301 0.0382207 0.001" pos="-0.0556952 -0.895403 0.670404" quat="0.862156 -0.120344 -0.232222 -0.43391" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0671289 0.020607 0.001" pos="-0.179045 -0.51551 0.740081" quat="0.469626 -0.565042 -0.263085 -0.625272" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.07507 0.0225566 0.001" pos="0.0901905 -0.223316 0.516879" quat="0.355802 -0.644058 -0.190906 0.64973" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.111957 0.0338939 0.001" pos="-0.268656 -0.546264 0.711917" quat="0.206771 -0.0547499 -0.0716966 -0.974222" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0474595 0.0202268 0.001" pos="-0.0993557 -0.865123 0.613365" quat="0.431423 0.158641 -0.0232889 -0.887787" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0439515 0.0192043 0.001" pos="0.164494 -0.359484 0.599777" quat="0.911393 0.0606065 -0.230468 -0.335519" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0460443 0.0167846 0.001" pos="0.186112 -0.619201 0.646268" quat="0.585021 -0.0516348 -0.23493 -0.774527" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0969971 0.0424376 0.001" pos="-0.294584 -0.56876 0.657031" quat="0.339348 0.0951585 -0.157424 -0.9225" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.075365 0.0284859 0.001" pos="-0.256229 -0.433379 0.617729" quat="0.490506 -0.0625902 0.431005 0.754799" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0895796 0.0344482 0.001" pos="0.274116 -0.667068 0.65511" quat="0.816466 -0.222548 0.2037 -0.492303" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0821996 0.0265782 0.001" pos="0.308241 -0.589708 0.5763" quat="0.927938 0.176447 0.158151 -0.287727" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0721505 0.0217484 0.001" pos="0.303727 -0.483124 0.576903" quat="0.842584 -0.239009 0.23459 0.421776" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0488689 0.0192717 0.001" pos="0.158388 -0.590066 0.72615" quat="0.73396 0.0103249 -0.515503 0.4421" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.111545 0.0355972 0.001" pos="-0.234188 -0.45548 0.687255" quat="0.390327 0.182497 -0.142657 0.891061" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0796775 0.0255931 0.001" pos="-0.0137 -0.345909 0.684738" quat="0.193372 0.0915696 0.113739 0.970199" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0658863 0.0256535 0.001" pos="-0.113458 -0.551 0.730811" quat="0.840216 -0.0491561 -0.385346 -0.378325" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0461288 0.0199669 0.001" pos="0.0490674 -0.410381 0.723794" quat="0.471111 -0.293837 -0.373327 -0.743196" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0567574 0.0234701 0.001" pos="-0.271655 -0.524638 0.63964" quat="0.0724998 0.279958 -0.539693 -0.790632" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0927391 0.0408495 0.001" pos="0.262563 -0.477882 0.727248" quat="0.674299 0.160781 -0.520568 0.498477" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0940253 0.0338316 0.001" pos="0.0429057 -0.197967 0.515601" quat="0.549326 -0.152774 0.411715 0.710909" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0924365 0.0380652 0.001" pos="-0.257115 -0.454053 0.595297" quat="0.239549 -0.270425 0.0890069 0.928205" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0468064 0.017294 0.001" pos="0.190726 -0.670869 0.652807" quat="0.886474 -0.163542 0.199012 -0.384462" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0719494 0.0235587 0.001" pos="0.11919 -0.20707 0.5731" quat="0.606413 -0.113818 -0.234807 0.751115" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.119272 0.0380792 0.001" pos="0.143046 -0.273334 0.638272" quat="0.821902 0.295517 0.302428 0.381685" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0504759 0.0164031 0.001" pos="0.281249 -0.539092 0.571209" quat="0.92472 -0.117884 0.353683 0.076835" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0886823 0.038845 0.001" pos="0.0189862 -0.528821 0.692348" quat="0.435035 -0.144757 0.0919929 -0.883927" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.104257 0.0456145 0.001" pos="-0.205876 -0.584907 0.739051" quat="0.570509 -0.305859 -0.432568 -0.627578" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.10795 0.0353239 0.001" pos="-0.178636 -0.64252 0.57913" quat="0.614372 0.0425253 0.257429 -0.744627" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0686259 0.0278693 0.001" pos="0.21836 -0.303934 0.595576" quat="0.967427 0.129534 -0.206193 -0.0692125" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0626835 0.0214696 0.001" pos="-0.194008 -0.544817 0.707557" quat="0.298462 -0.575482 -0.219703 -0.729021" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0530348 0.0224259 0.001" pos="-0.00450888 -0.833632 0.689614" quat="0.729505 -0.637316 -0.202949 -0.14305" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0999196 0.0312715 0.001" pos="-0.183335 -0.471908 0.767587" quat="0.755974 0.0177155 -0.63135 0.172006" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0720393 0.0216858 0.001" pos="0.13094 -0.228237 0.596203" quat="0.658072 0.148156 0.0782936 0.734072" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0686829 0.022039 0.001" pos="0.231774 -0.614527 0.680516" quat="0.986133 -0.0983751 -0.132021 0.0208424" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.117914 0.0433768 0.001" pos="-0.187825 -0.379195 0.651927" quat="0.52078 -0.268055 -0.250855 0.770718" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.100816 0.0430979 0.001" pos="-0.00100824 -0.913596 0.605785" quat="0.747109 0.459751 -0.119956 -0.464831" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0698113 0.0271498 0.001" pos="-0.0388864 -0.926676 0.647881" quat="0.734692 0.33569 -0.0444119 -0.58785" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.120134 0.0425595 0.001" pos="-0.278779 -0.577193 0.725666" quat="0.361022 -0.247994 0.063487 -0.896734" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0940967 0.039545 0.001" pos="-0.301486 -0.50604 0.604966" quat="0.0475399 0.290738 -0.0187213 -0.955438" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0655466 0.0240918 0.001" pos="0.152743 -0.295317 0.51115" quat="0.803716 -0.384203 0.225427 0.394476" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0534188 0.0187154 0.001" pos="0.0312968 -0.405919 0.724186" quat="0.175267 -0.410034 0.0627037 -0.892873" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0849293 0.0346039 0.001" pos="-0.227122 -0.626151 0.695862" quat="0.312753 0.447553 -0.0545309 0.836007" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.114789 0.0378221 0.001" pos="-0.025202 -0.380431 0.695031" quat="0.106908 0.333248 0.38576 0.853643" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.043046 0.0152712 0.001" pos="0.178524 -0.329301 0.646606" quat="0.751238 -0.335743 -0.350264 -0.447474" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.055574 0.0182873 0.001" pos="0.131864 -0.343265 0.669734" quat="0.945321 -0.164037 -0.00500227 0.281842" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0848627 0.0290956 0.001" pos="-0.203593 -0.863609 0.580006" quat="0.14429 0.267329 0.0457699 -0.951641" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0444393 0.015 0.001" pos="0.0265161 -0.255418 0.583628" quat="0.181657 0.0451042 0.2876 0.939283" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0421372 0.015 0.001" pos="0.13947 -0.24452 0.527098" quat="0.548106 -0.414463 0.0358977 0.725611" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0698222 0.0218822 0.001" pos="-0.252246 -0.468005 0.600881" quat="0.190134 -0.351208 -0.0623344 0.914667" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.113516 0.0462536 0.001" pos="-0.0378194 -0.426972 0.714208" quat="0.207747 0.106338 -0.710824 0.663523" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.123899 0.0413761 0.001" pos="-0.124322 -0.42864 0.7666" quat="0.794291 0.279276 -0.34374 0.415872" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.071806 0.0228888 0.001" pos="0.0591147 -0.431221 0.742933" quat="0.512093 -0.402485 -0.23911 -0.720134" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0704866 0.0293076 0.001" pos="0.172885 -0.225171 0.568908" quat="0.755283 -0.129643 0.121795 0.630798" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.100357 0.0378125 0.001" pos="-0.14285 -0.561064 0.769122" quat="0.734144 -0.352364 -0.511062 -0.275114" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.10386 0.0384773 0.001" pos="0.0105679 -0.808895 0.75479" quat="0.858507 0.281376 -0.313982 0.291904" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0412823 0.015 0.001" pos="0.0720956 -0.247254 0.651426" quat="0.568526 0.33217 -0.599069 0.455586" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0480147 0.0173563 0.001" pos="0.142833 -0.678084 0.638662" quat="0.652917 0.111938 0.0695436 -0.745878" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.065676 0.0259532 0.001" pos="0.167936 -0.698496 0.682387" quat="0.542971 -0.198235 -0.272357 -0.769225" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.115756 0.0362426 0.001" pos="-0.241858 -0.427908 0.699984" quat="0.464598 0.310691 0.037248 0.828391" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.103409 0.0377721 0.001" pos="-0.240462 -0.63337 0.599491" quat="0.372995 0.265024 0.0384557 -0.888346" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.120781 0.05 0.001" pos="-0.139025 -0.91366 0.580347" quat="0.457675 0.10078 0.100575 -0.877645" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0466373 0.015978 0.001" pos="-0.040622 -0.904394 0.656995" quat="0.645105 0.528717 -0.188263 -0.518512" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0986783 0.0418855 0.001" pos="-0.122851 -0.604267 0.75352" quat="0.827745 -0.216588 -0.392167 -0.337836" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.105122 0.0455121 0.001" pos="-0.228613 -0.791334 0.639004" quat="0.180873 0.0204967 -0.183958 0.965932" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0780202 0.026393 0.001" pos="0.0571388 -0.431465 0.752199" quat="0.523347 -0.378823 -0.270037 -0.713919" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0652863 0.0222714 0.001" pos="-0.247247 -0.62113 0.66153" quat="0.252155 0.409513 0.376403 0.791857" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.123195 0.0494324 0.001" pos="-0.0973621 -0.579981 0.789124" quat="0.838115 0.00306718 -0.409331 -0.360558" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0514714 0.0207776 0.001" pos="-0.204319 -0.739482 0.624626" quat="0.532505 -0.34015 0.363024 -0.684799" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0623968 0.02194 0.001" pos="-0.134699 -0.815299 0.702878" quat="0.121587 0.624323 0.0664495 0.76878" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.093055 0.0368948 0.001" pos="-0.180915 -0.392722 0.679619" quat="0.602628 0.0955731 0.235095 0.756594" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0708862 0.028764 0.001" pos="-0.158965 -0.791807 0.685378" quat="0.365768 0.315468 -0.279389 0.829841" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0770673 0.0273043 0.001" pos="-0.144637 -0.568136 0.679208" quat="0.707078 -0.355336 -0.469076 0.392103" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0596862 0.0252138 0.001" pos="0.00989452 -0.466811 0.676561" quat="0.101639 -0.220457 0.34506 -0.906643" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0775471 0.02964 0.001" pos="0.284004 -0.625992 0.619254" quat="0.893451 0.272821 0.0309469 -0.355467" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0677619 0.022796 0.001" pos="-0.200268 -0.507689 0.722286" quat="0.538045 0.248127 -0.324831 0.737174" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0749762 0.0261232 0.001" pos="0.311132 -0.472542 0.583943" quat="0.861979 0.0711948 0.353373 0.356441" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0924211 0.0404002 0.001" pos="-0.232754 -0.734566 0.724339" quat="0.575478 -0.0692751 -0.216662 -0.785547" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0940521 0.0395497 0.001" pos="0.0258005 -0.286546 0.647452" quat="0.490522 -0.212711 -0.100808 0.839035" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0449451 0.0169173 0.001" pos="-0.238382 -0.523663 0.596558" quat="0.0501684 -0.389415 -0.0587083 0.917819" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0767409 0.03063 0.001" pos="0.132343 -0.717509 0.655803" quat="0.584158 0.20934 -0.0795999 -0.780128" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0674241 0.0239798 0.001" pos="0.0193046 -0.408385 0.732273" quat="0.35194 -0.231104 -0.465952 -0.778215" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0841846 0.029616 0.001" pos="-0.270524 -0.522951 0.570241" quat="0.00410474 -0.393186 -0.110932 0.912733" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0420555 0.015 0.001" pos="0.194599 -0.282988 0.560213" quat="0.875025 0.235284 0.411272 0.0991316" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0804199 0.0280865 0.001" pos="-0.0893584 -0.526616 0.758514" quat="0.69689 -0.591171 -0.166278 -0.370422" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.102007 0.0315133 0.001" pos="0.311373 -0.490785 0.673758" quat="0.908634 0.163646 0.0369978 0.382407" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.123376 0.0405081 0.001" pos="-0.00568347 -0.294022 0.610727" quat="0.441998 -0.171593 -0.105437 0.874115" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.12084 0.0398333 0.001" pos="-0.163275 -0.516239 0.699664" quat="0.710311 0.248122 0.0384186 0.657585" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0946651 0.0361268 0.001" pos="0.129857 -0.209271 0.634354" quat="0.631021 -0.125214 -0.427218 0.63531" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0946552 0.0416059 0.001" pos="-0.26001 -0.595543 0.611219" quat="0.262614 -0.174085 0.0417003 0.94815" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.112286 0.0480625 0.001" pos="-0.265202 -0.476601 0.684207" quat="0.332746 0.118083 0.0041309 0.935585" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0408685 0.0170011 0.001" pos="-0.200436 -0.483359 0.670739" quat="0.178633 -0.025521 0.261629 0.94815" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0676093 0.0281516 0.001" pos="0.194003 -0.703236 0.584251" quat="0.721715 -0.0164652 0.407956 -0.558953" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0762618 0.0323502 0.001" pos="0.189736 -0.247113 0.538762" quat="0.846577 -0.0477043 0.329767 0.415072" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.12395 0.037553 0.001" pos="0.145643 -0.449275 0.768348" quat="0.872452 0.0572904 -0.424201 -0.235792" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0565778 0.0189838 0.001" pos="0.292143 -0.576218 0.588706" quat="0.905446 0.268982 0.128168 -0.302307" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0966816 0.0342408 0.001" pos="0.240868 -0.308078 0.527715" quat="0.948476 0.0453994 0.313112 -0.0171115" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0986434 0.0395735 0.001" pos="-0.11243 -0.390549 0.704587" quat="0.809064 -0.159072 -0.160906 0.542421" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0966724 0.0392175 0.001" pos="-0.138289 -0.645874 0.780391" quat="0.807263 -0.336899 -0.436269 -0.210941" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.10182 0.0345192 0.001" pos="0.0438708 -0.263809 0.69445" quat="0.0479981 0.579119 0.0321997 0.813191" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.100481 0.0307972 0.001" pos="-0.131193 -0.583047 0.75452" quat="0.845571 -0.199827 -0.452917 0.199861" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0777548 0.0311683 0.001" pos="-0.227762 -0.547092 0.71611" quat="0.298109 -0.0991309 -0.0740509 -0.946478" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0634731 0.0236961 0.001" pos="-0.240545 -0.65685 0.698828" quat="0.0856247 0.569954 0.143726 0.804465" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0463191 0.0166869 0.001" pos="0.208257 -0.626457 0.690018" quat="0.469604 -0.333302 0.167873 -0.800125" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0616281 0.0234874 0.001" pos="-0.227285 -0.509333 0.690124" quat="0.0732251 -0.0126332 0.0670532 -0.994979" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.123754 0.045101 0.001" pos="-0.198199 -0.3474 0.653669" quat="0.632416 0.306264 0.395192 0.591672" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0806358 0.0282094 0.001" pos="0.205162 -0.374866 0.621296" quat="0.86292 0.308553 -0.301195 -0.263527" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0438042 0.0166669 0.001" pos="-0.183951 -0.43064 0.664999" quat="0.73662 0.0729291 0.0753328 0.668129" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.111107 0.0425963 0.001" pos="0.310344 -0.666017 0.640254" quat="0.905521 -0.0540493 0.140698 -0.39663" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.118148 0.038762 0.001" pos="-0.196658 -0.867281 0.533301" quat="0.107924 0.360522 -0.27106 -0.885947" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.119742 0.0467568 0.001" pos="0.319141 -0.620451 0.587774" quat="0.96874 -0.165137 0.157777 0.0968445" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0541423 0.0231313 0.001" pos="0.268214 -0.519188 0.66618" quat="0.652557 0.626978 0.247232 0.34633" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0425049 0.0177615 0.001" pos="-0.140365 -0.6012 0.654254" quat="0.790924 -0.139242 -0.0258999 -0.595298" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.084901 0.0290756 0.001" pos="-0.156406 -0.800348 0.635584" quat="0.112854 -0.129779 -0.553546 -0.814867" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0851385 0.0375041 0.001" pos="0.197534 -0.659605 0.729629" quat="0.710167 -0.153566 -0.621216 -0.29355" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0935201 0.0290708 0.001" pos="-0.227933 -0.417571 0.600022" quat="0.48789 -0.159342 0.226831 0.827721" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0408149 0.015 0.001" pos="0.264526 -0.503411 0.682062" quat="0.633408 0.280694 -0.412915 0.59119" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0656269 0.0241039 0.001" pos="0.177254 -0.704311 0.654116" quat="0.731795 0.334975 -0.0736586 -0.588933" material="leaf"/>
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
    <body name="avocado" pos="0.0335537 -0.363097 0.515404" quat="0.999978 -0.00442872 0.00487515 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0212732 0.0212732 0.0304945" pos="0 0 -0.00359401" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0183928 0.0183928 0.0293621" pos="0 0 0.00472637" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0320885 0.000267017 0.0019022 0.0547895" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000267017 0.0019022 0.0547895 0.00106807 0.00760881 0.0774906" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00106807 0.00760881 0.0774906 0.00240316 0.0171198 0.100192" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0599374 -0.0951617 0.479" xyaxes="-0.992664 0.120904 0 0.0230336 0.189114 0.981685" fovy="69.4"/>
  </worldbody>
</mujoco>
