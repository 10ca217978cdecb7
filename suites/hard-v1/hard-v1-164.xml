<mujoco model="hard-v1-164">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.331423" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.331423 -0.0458535 -0.416797 0.563228" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0458535 -0.416797 0.563228 -0.0926456 -0.310208 0.637407" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00848528" fromto="-0.0458535 -0.416797 0.563228 -0.134934 -0.314273 0.632802" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.012" fromto="0.01 -0.5 0.331423 -0.0197106 -0.665966 0.553869" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.0197106 -0.665966 0.553869 -0.0519873 -0.835592 0.680266" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.0519873 -0.835592 0.680266 -0.0550378 -0.956389 0.725265" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0519873 -0.835592 0.680266 -0.0263405 -0.953654 0.755816" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="-0.0197106 -0.665966 0.553869 0.00742473 -0.772766 0.711698" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.00742473 -0.772766 0.711698 -0.0397057 -0.8649 0.803244" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.00742473 -0.772766 0.711698 -0.0538628 -0.844581 0.829177" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.0069282" fromto="-0.0197106 -0.665966 0.553869 0.0249315 -0.750446 0.731668" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.0249315 -0.750446 0.731668 -0.00399077 -0.818443 0.850626" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.0249315 -0.750446 0.731668 0.104512 -0.782334 0.85266" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="0.0249315 -0.750446 0.731668 0.0211071 -0.867774 0.838557" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.012" fromto="0.01 -0.5 0.331423 0.0768241 -0.524955 0.480691" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00848528" fromto="0.0768241 -0.524955 0.480691 0.131106 -0.568663 0.566546" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.006" fromto="0.131106 -0.568663 0.566546 0.15307 -0.571308 0.633844" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="0.131106 -0.568663 0.566546 0.158293 -0.611629 0.620471" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00848528" fromto="0.0768241 -0.524955 0.480691 0.0868058 -0.562686 0.577305" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.006" fromto="0.0868058 -0.562686 0.577305 0.0705788 -0.571838 0.645792" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.006" fromto="0.0868058 -0.562686 0.577305 0.134963 -0.540756 0.637847" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.003" fromto="0.0249315 -0.750446 0.731668 -0.049523 -0.354398 0.729773" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0857367 0.0347832 0.001" pos="-0.0539101 -0.224684 0.600895" quat="0.830978 -0.0416593 0.191993 0.52046" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0586405 0.0192247 0.001" pos="0.0761314 -0.902953 0.812152" quat="0.933084 -0.0199062 0.122694 -0.337497" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0473435 0.017909 0.001" pos="0.0401923 -0.778353 0.860511" quat="0.0709447 -0.448475 -0.0137674 -0.890869" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.120257 0.0431513 0.001" pos="-0.105056 -0.320891 0.771669" quat="0.160069 -0.654599 -0.118019 -0.729348" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0850156 0.0371782 0.001" pos="-0.151586 -0.329459 0.715883" quat="0.106806 -0.44038 0.00233536 -0.891433" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0724696 0.0269463 0.001" pos="0.00301485 -0.907798 0.739144" quat="0.737297 -0.306742 0.402558 -0.447492" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.102776 0.0322918 0.001" pos="-0.160377 -0.954689 0.717933" quat="0.217403 -0.0113878 -0.17331 -0.960505" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.101908 0.0396797 0.001" pos="-0.247903 -0.331063 0.607829" quat="0.116283 0.0576705 0.491358 -0.861232" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.10524 0.0392935 0.001" pos="-0.171764 -0.345139 0.550384" quat="0.0976856 -0.197032 -0.208061 0.953072" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0738382 0.0259524 0.001" pos="-0.00677102 -0.894596 0.81056" quat="0.621053 -0.27738 0.470433 -0.56218" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0854104 0.0303711 0.001" pos="0.0175155 -0.884875 0.887175" quat="0.852156 0.359531 -0.372029 -0.078498" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0912747 0.0380432 0.001" pos="0.0570489 -0.872296 0.839523" quat="0.548068 -0.317861 0.200217 -0.747328" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0711853 0.0310968 0.001" pos="-0.129572 -0.829243 0.799724" quat="0.0167735 -0.0651716 -0.0984979 0.992859" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0714933 0.0231536 0.001" pos="-0.102809 -0.376336 0.677953" quat="0.0659961 -0.624852 -0.0436933 -0.776721" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0545575 0.0205215 0.001" pos="-0.0274279 -0.841454 0.870108" quat="-0.0314179 0.381751 0.216347 0.898038" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.068477 0.0231069 0.001" pos="0.0967625 -0.617095 0.675092" quat="0.27863 -0.291717 0.0686133 -0.912446" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.05734 0.0250405 0.001" pos="-0.0288135 -0.906727 0.809178" quat="0.386075 0.063357 0.243518 -0.887486" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0958681 0.0383529 0.001" pos="0.0437658 -0.858233 0.895396" quat="0.300075 -0.424574 0.27683 -0.80812" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0671324 0.0289046 0.001" pos="0.0326642 -0.891803 0.797062" quat="0.87827 -0.292675 -0.0160369 -0.377792" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.07561 0.026259 0.001" pos="-0.148668 -0.320817 0.719196" quat="0.065614 -0.633886 -0.0554503 -0.768641" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.109147 0.0373154 0.001" pos="0.0613461 -0.909997 0.724856" quat="0.664956 0.460437 -0.0488884 -0.586038" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.103152 0.0331563 0.001" pos="0.025812 -0.918539 0.87454" quat="0.913329 0.0335835 -0.226496 -0.336752" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0855953 0.0295587 0.001" pos="-0.0253807 -0.945309 0.794436" quat="0.495638 0.152576 0.185524 -0.834652" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.114172 0.0445074 0.001" pos="-0.0770074 -1.01252 0.660383" quat="0.496539 0.305588 0.0303909 -0.811875" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0907728 0.0379158 0.001" pos="0.188282 -0.83576 0.81638" quat="0.921886 0.214743 0.115927 -0.300954" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.118827 0.0368625 0.001" pos="-0.223683 -0.312218 0.635531" quat="0.010346 0.0146381 0.416207 0.909093" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0457218 0.0199885 0.001" pos="0.174996 -0.620978 0.603241" quat="0.762916 -0.434138 0.213107 -0.429032" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0523089 0.0166511 0.001" pos="0.0809364 -0.898586 0.839815" quat="0.964394 0.119928 -0.0386077 -0.232531" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.095125 0.0344823 0.001" pos="-0.0790527 -0.30848 0.746676" quat="0.662033 0.351323 -0.579809 0.31954" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0840659 0.027624 0.001" pos="0.223298 -0.671989 0.576367" quat="0.883184 0.219253 0.156749 -0.383855" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.100271 0.0429125 0.001" pos="0.0339738 -0.991949 0.677207" quat="0.888248 0.306603 0.0673298 -0.335376" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.105099 0.0320337 0.001" pos="0.129019 -0.680758 0.911866" quat="0.774774 0.0418386 -0.287832 0.561362" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0976189 0.037541 0.001" pos="-0.00748384 -0.258325 0.603926" quat="0.855551 0.272963 0.170432 0.405557" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0459428 0.015 0.001" pos="-0.00433581 -0.873208 0.852172" quat="0.86722 0.195242 -0.457402 0.0243821" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.104575 0.0425047 0.001" pos="-0.147096 -0.978405 0.668437" quat="0.299393 0.145492 0.129966 -0.933973" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.112751 0.05 0.001" pos="0.0533231 -0.695739 0.642866" quat="0.628266 0.159359 -0.247415 -0.720189" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.093732 0.0313244 0.001" pos="0.0240936 -0.946356 0.773276" quat="0.924923 -0.0534501 -0.315222 -0.205659" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0540955 0.0173994 0.001" pos="0.0502149 -0.859123 0.864082" quat="0.919673 -0.215531 -0.0292572 -0.326944" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.121385 0.0366723 0.001" pos="0.239435 -0.615688 0.608275" quat="0.95635 0.111262 0.024241 -0.269125" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0988775 0.0345534 0.001" pos="-0.157081 -0.229309 0.560284" quat="0.617849 -0.14499 0.354145 0.686893" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.077927 0.0347589 0.001" pos="-0.125316 -0.799873 0.79603" quat="0.122668 0.0251208 0.0956689 0.987506" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0652518 0.0254592 0.001" pos="0.0766292 -0.701869 0.842481" quat="0.737725 -0.0899374 -0.441222 0.502987" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0458206 0.0192951 0.001" pos="0.154928 -0.808878 0.83138" quat="0.92799 0.230862 0.122434 -0.265607" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0764102 0.0322005 0.001" pos="-0.114057 -0.991974 0.672778" quat="0.30398 0.287332 -0.0210174 -0.908072" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0875292 0.0297686 0.001" pos="0.169512 -0.601242 0.630208" quat="0.951561 -0.0918037 -0.203911 -0.211008" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.114685 0.0439744 0.001" pos="-0.0881972 -0.935312 0.820968" quat="0.254182 -0.118186 0.611018 -0.740324" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.064259 0.0213906 0.001" pos="0.0305022 -0.93516 0.699005" quat="0.92809 0.260223 0.0924168 -0.249784" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0499853 0.0193295 0.001" pos="0.161971 -0.63296 0.624369" quat="0.738915 -0.266428 0.116716 -0.607781" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0782864 0.0332845 0.001" pos="-0.140759 -0.325587 0.554436" quat="0.330043 -0.0797728 0.554625 0.75967" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0619503 0.0201729 0.001" pos="0.176723 -0.498575 0.593266" quat="0.879456 -0.257148 0.120132 0.382099" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.102028 0.0434112 0.001" pos="0.241858 -0.5799 0.610705" quat="0.951334 0.227313 0.0755735 -0.193857" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0459265 0.0172856 0.001" pos="0.106459 -0.521249 0.638691" quat="0.842276 0.1145 -0.226529 0.475547" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.12011 0.0422756 0.001" pos="0.00999737 -0.962686 0.735432" quat="0.691913 0.397923 -0.109509 -0.592386" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.087121 0.0302905 0.001" pos="-0.0308245 -0.569965 0.643866" quat="0.00468679 0.00748887 0.389217 0.921104" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0552337 0.0229517 0.001" pos="0.185944 -0.644707 0.567526" quat="0.823253 0.303938 0.10891 -0.466921" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0982351 0.0299451 0.001" pos="-0.135491 -0.866357 0.759114" quat="0.0702503 0.246971 -0.504146 -0.824565" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0824053 0.0269014 0.001" pos="-0.0614517 -0.934314 0.742924" quat="0.603728 0.00943709 0.425775 -0.673899" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0827359 0.0280704 0.001" pos="-0.121519 -0.937975 0.732986" quat="0.21973 -0.198631 0.338185 -0.89325" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0480675 0.0197962 0.001" pos="-0.0539088 -0.781801 0.824648" quat="0.114119 0.112206 -0.0606807 0.985243" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.108211 0.0375072 0.001" pos="0.145106 -0.897546 0.836557" quat="0.642356 0.502106 -0.290011 -0.501161" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.105103 0.0320861 0.001" pos="0.208847 -0.824077 0.810274" quat="0.964783 0.0595792 0.17112 -0.19069" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.106557 0.0395007 0.001" pos="0.143753 -0.493726 0.698342" quat="0.861792 0.22174 -0.188667 0.415392" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.124436 0.042933 0.001" pos="-0.239267 -0.367833 0.700584" quat="0.273484 -0.179198 -0.374346 -0.867733" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0597263 0.021451 0.001" pos="-0.180705 -0.344409 0.677299" quat="0.203209 -0.339451 -0.0798821 -0.914931" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0626364 0.0272245 0.001" pos="-0.0441341 -0.939301 0.821879" quat="0.149261 -0.620868 -0.16392 -0.751913" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.111612 0.0452311 0.001" pos="-0.0756193 -1.02442 0.625321" quat="0.63821 0.100656 0.497587 -0.57876" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0597223 0.0239642 0.001" pos="0.0116457 -0.954394 0.713298" quat="0.969316 -0.0174182 -0.00932582 -0.245021" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0829783 0.0265185 0.001" pos="-0.0582644 -0.981666 0.819872" quat="0.509795 -0.472909 -0.382858 -0.608182" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0956102 0.033201 0.001" pos="-0.0891026 -0.214084 0.642615" quat="0.840576 0.0246188 -0.0369628 0.53987" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0827469 0.0305669 0.001" pos="-0.00751924 -0.815921 0.86819" quat="0.631902 0.433802 -0.444906 0.463222" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.104144 0.046427 0.001" pos="-0.115108 -0.960383 0.627111" quat="0.302506 0.386419 -0.0905833 -0.866583" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0434418 0.0194975 0.001" pos="0.115436 -0.621616 0.655277" quat="0.273697 -0.283899 -0.381536 -0.836016" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0586441 0.0190233 0.001" pos="-0.0101179 -0.867774 0.794876" quat="0.628436 -0.0823411 0.323349 -0.702662" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0688731 0.0257817 0.001" pos="-0.0119284 -0.822661 0.889588" quat="0.167709 0.51962 -0.043629 0.836639" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0413448 0.0174366 0.001" pos="-0.029817 -0.879594 0.828084" quat="0.21111 0.0145995 -0.0670754 -0.975049" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.109377 0.0411974 0.001" pos="0.112172 -0.905792 0.855911" quat="0.696817 -0.224058 0.181575 -0.656715" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.070683 0.0317111 0.001" pos="-0.0265132 -0.880627 0.79648" quat="0.760743 0.0816796 -0.635192 0.105496" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0431405 0.0160578 0.001" pos="0.0697776 -0.82745 0.842646" quat="0.576482 0.178508 -0.477907 -0.638285" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0873927 0.0292476 0.001" pos="0.0871618 -0.853296 0.857401" quat="0.957169 0.0455332 -0.161242 -0.236124" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.108095 0.046634 0.001" pos="-0.0475576 -1.02101 0.626055" quat="0.725045 -0.0562064 0.555797 -0.402791" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0437855 0.015 0.001" pos="0.123418 -0.731531 0.873111" quat="0.81955 0.0466769 -0.206107 0.532615" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0799804 0.0268886 0.001" pos="0.147766 -0.54611 0.694796" quat="0.944129 0.12229 -0.250452 0.175895" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0579074 0.0197203 0.001" pos="-0.10868 -0.34754 0.680089" quat="-0.0182461 0.676705 0.0598446 0.733591" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0817879 0.0254725 0.001" pos="-0.107484 -0.766556 0.808102" quat="0.301009 0.00959471 -0.454064 0.838527" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0817541 0.0257375 0.001" pos="-0.0753568 -1.00178 0.647471" quat="0.517574 0.353583 0.203249 -0.752187" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0841168 0.0351466 0.001" pos="0.0429983 -0.854112 0.858254" quat="0.447598 -0.333608 0.133098 -0.81893" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0515972 0.0222662 0.001" pos="0.0706647 -0.561259 0.653131" quat="0.0877023 -0.525238 -0.0785364 -0.842773" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0898675 0.0316588 0.001" pos="0.0785409 -0.926569 0.780939" quat="0.786624 0.389783 0.000702172 -0.478844" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.095651 0.0418776 0.001" pos="-0.119497 -1.00354 0.768626" quat="0.297146 -0.0257905 -0.212255 -0.930584" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.10965 0.0463672 0.001" pos="0.127516 -0.670536 0.886294" quat="0.799976 -0.0723187 -0.314924 0.5056" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.103587 0.0432564 0.001" pos="0.248475 -0.545119 0.607522" quat="0.981991 0.00849289 -0.113053 0.151133" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.123546 0.0474277 0.001" pos="0.0417417 -0.97874 0.762016" quat="0.663644 0.365087 0.0254771 -0.65241" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.103212 0.042404 0.001" pos="-0.1413 -0.781369 0.785631" quat="0.109061 0.0918819 0.485225 0.862682" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0773134 0.0254358 0.001" pos="-0.0282509 -1.01544 0.659559" quat="0.693215 0.405635 0.18132 -0.567483" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0697642 0.0288155 0.001" pos="-0.0152552 -1.01465 0.699367" quat="0.701792 0.276183 0.216174 -0.620064" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.12351 0.05 0.001" pos="0.0641802 -1.01386 0.766128" quat="0.944802 0.194184 -0.193096 -0.179878" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0582655 0.020211 0.001" pos="0.0681858 -0.759838 0.910485" quat="-0.0417374 0.514754 0.350233 0.781424" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.108933 0.0410905 0.001" pos="0.0404491 -0.961467 0.776951" quat="0.938159 0.0323087 -0.292258 -0.182754" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0971225 0.0415086 0.001" pos="-0.169127 -0.354898 0.525309" quat="0.202798 -0.25163 0.324596 0.888928" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0574049 0.0206891 0.001" pos="-0.0132512 -0.974288 0.778175" quat="0.852935 0.245416 -0.457788 -0.052" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0497129 0.0172238 0.001" pos="-0.0481005 -0.277624 0.671197" quat="0.669425 -0.629321 -0.394715 0.0050114" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.136218 -0.330926 0.3" quat="0.977056 0 0 -0.212983" material="board"/>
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
    <geom name="spare_173" type="sphere" size="0.001" pos="223 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_174" type="sphere" size="0.001" pos="224 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_175" type="sphere" size="0.001" pos="225 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_176" type="sphere" size="0.001" pos="226 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_177" type="sphere" size="0.001" pos="227 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_178" type="sphere" size="0.001" pos="228 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_179" type="sphere" size="0.001" pos="229 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_180" type="sphere" size="0.001" pos="230 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_181" type="sphere" size="0.001" pos="231 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_182" type="sphere" size="0.001" pos="232 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_183" type="sphere" size="0.001" pos="233 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_184" type="sphere" size="0.001" pos="234 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_185" type="sphere" size="0.001" pos="235 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_186" type="sphere" size="0.001" pos="236 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_187" type="sphere" size="0.001" pos="237 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_188" type="sphere" size="0.001" pos="238 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_189" type="sphere" size="0.001" pos="239 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_190" type="sphere" size="0.001" pos="240 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_191" type="sphere" size="0.001" pos="241 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_192" type="sphere" size="0.001" pos="242 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_193" type="sphere" size="0.001" pos="243 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_194" type="sphere" size="0.001" pos="244 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_195" type="sphere" size="0.001" pos="245 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_196" type="sphere" size="0.001" pos="246 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="-0.0262177 -0.370926 0.606271" quat="0.993878 -0.0881567 -0.06659 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0178217 0.0178217 0.0234174" pos="0 0 -0.00697565" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0125687 0.0125687 0.0212196" pos="0 0 0.00917346" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.028393 -0.000728577 -0.000627196 0.0610849" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000728577 -0.000627196 0.0610849 -0.00291431 -0.00250878 0.0937768" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00291431 -0.00250878 0.0937768 -0.0065572 -0.00564476 0.126469" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0515518 -0.0103518 0.626495" xyaxes="-0.997541 -0.0700877 0 0.00391532 -0.0557258 0.998438" fovy="69.4"/>
  </worldbody>
</mujoco>
