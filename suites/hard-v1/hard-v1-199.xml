<mujoco model="hard-v1-199">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.318659" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.318659 0.0613094 -0.496429 0.513506" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0613094 -0.496429 0.513506 0.0541732 -0.425564 0.624284" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.0541732 -0.425564 0.624284 0.0335414 -0.40263 0.700583" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.0541732 -0.425564 0.624284 0.0122476 -0.382327 0.687651" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.0541732 -0.425564 0.624284 0.0409673 -0.414185 0.724094" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0613094 -0.496429 0.513506 0.0951913 -0.409679 0.627234" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.0951913 -0.409679 0.627234 0.0616492 -0.327936 0.703046" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="0.0951913 -0.409679 0.627234 0.109325 -0.303753 0.664563" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.318659 -0.0139003 -0.479239 0.483718" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.0139003 -0.479239 0.483718 -0.017636 -0.383814 0.555064" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.017636 -0.383814 0.555064 -0.00113975 -0.306005 0.562942" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.017636 -0.383814 0.555064 0.00163717 -0.318729 0.62103" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.0139003 -0.479239 0.483718 -0.0739169 -0.454147 0.561604" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="-0.0739169 -0.454147 0.561604 -0.119948 -0.418935 0.588306" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.0739169 -0.454147 0.561604 -0.0995122 -0.462292 0.622462" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.0739169 -0.454147 0.561604 -0.134987 -0.426465 0.5835" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="-0.0139003 -0.479239 0.483718 0.0321263 -0.44363 0.584719" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.0321263 -0.44363 0.584719 0.0240869 -0.397058 0.648292" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.0321263 -0.44363 0.584719 0.0560477 -0.443212 0.654121" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.0321263 -0.44363 0.584719 0.045661 -0.386384 0.622724" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.318659 -0.130642 -0.547342 0.544907" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="-0.130642 -0.547342 0.544907 -0.202648 -0.648965 0.715214" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.202648 -0.648965 0.715214 -0.326332 -0.683322 0.793228" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.202648 -0.648965 0.715214 -0.246065 -0.661373 0.837178" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.202648 -0.648965 0.715214 -0.212128 -0.735415 0.856642" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="-0.130642 -0.547342 0.544907 -0.244981 -0.618701 0.706412" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.244981 -0.618701 0.706412 -0.303111 -0.599577 0.847559" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.244981 -0.618701 0.706412 -0.360069 -0.646839 0.775043" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.244981 -0.618701 0.706412 -0.330041 -0.710905 0.781099" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.012" fromto="0.01 -0.5 0.318659 -0.0338279 -0.584171 0.458642" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00848528" fromto="-0.0338279 -0.584171 0.458642 -0.136028 -0.604286 0.506447" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.136028 -0.604286 0.506447 -0.180273 -0.601994 0.567792" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.136028 -0.604286 0.506447 -0.188839 -0.585618 0.566236" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.136028 -0.604286 0.506447 -0.209903 -0.632516 0.518319" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00848528" fromto="-0.0338279 -0.584171 0.458642 -0.0714654 -0.556143 0.551882" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="-0.0714654 -0.556143 0.551882 -0.117917 -0.549861 0.595879" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="-0.0714654 -0.556143 0.551882 -0.12631 -0.554841 0.60489" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.0714654 -0.556143 0.551882 -0.119774 -0.526572 0.594207" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.012" fromto="0.01 -0.5 0.318659 0.0553486 -0.577877 0.463594" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00848528" fromto="0.0553486 -0.577877 0.463594 0.0320022 -0.638283 0.549963" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.006" fromto="0.0320022 -0.638283 0.549963 0.0520405 -0.685524 0.593979" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.006" fromto="0.0320022 -0.638283 0.549963 0.0624821 -0.673246 0.619682" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00848528" fromto="0.0553486 -0.577877 0.463594 0.155175 -0.57601 0.51063" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="0.155175 -0.57601 0.51063 0.227235 -0.540088 0.536766" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="0.155175 -0.57601 0.51063 0.224924 -0.604967 0.545189" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="0.155175 -0.57601 0.51063 0.240099 -0.56681 0.507424" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.003" fromto="0.045661 -0.386384 0.622724 0.0228531 -0.352904 0.605903" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.11894 0.047594 0.001" pos="0.16492 -0.252668 0.743168" quat="0.870321 0.357842 -0.033663 0.336686" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0698321 0.0299435 0.001" pos="0.127682 -0.281203 0.705101" quat="0.928097 0.0569263 -0.0505924 0.364467" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.102051 0.0388965 0.001" pos="0.0641998 -0.306903 0.675122" quat="0.74931 -0.0164987 -0.113458 0.652219" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.10867 0.0410805 0.001" pos="0.295486 -0.63207 0.420205" quat="0.851624 -0.111093 0.447246 -0.24973" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.113787 0.0491186 0.001" pos="0.0873556 -0.298625 0.713483" quat="0.808527 0.0935772 -0.0467671 0.579085" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0755557 0.0337327 0.001" pos="-0.342616 -0.651481 0.854727" quat="0.440213 -0.553168 -0.38376 -0.594092" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0617509 0.0254357 0.001" pos="-0.0271483 -0.332556 0.647198" quat="0.464183 -0.0878057 0.348952 0.809356" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.101306 0.0385345 0.001" pos="-0.0292684 -0.496748 0.690342" quat="0.39131 -0.144712 -0.0811799 -0.905177" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0856346 0.0344939 0.001" pos="0.14846 -0.707474 0.575302" quat="0.936149 -0.320439 0.124424 -0.0739045" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0979443 0.0402173 0.001" pos="-0.341984 -0.622137 0.691511" quat="0.183282 -0.259941 -0.0215427 0.947826" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0886492 0.0332611 0.001" pos="-0.215145 -0.497111 0.528635" quat="0.522201 -0.193274 -0.0947717 0.825208" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0783272 0.024949 0.001" pos="-0.0444054 -0.347094 0.616451" quat="0.353251 0.0231368 0.366205 0.860565" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0881582 0.0395129 0.001" pos="-0.322591 -0.696567 0.854458" quat="0.595905 0.0365916 -0.301994 -0.743208" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.118507 0.0489743 0.001" pos="0.161468 -0.367758 0.72912" quat="0.662967 0.701769 0.0263674 0.25942" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.120816 0.0485799 0.001" pos="-0.0548962 -0.416738 0.722876" quat="0.0435199 0.31956 0.179088 0.92947" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.112202 0.0368093 0.001" pos="-0.385408 -0.518832 0.80338" quat="0.272024 -0.240737 -0.47086 0.803952" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0767747 0.029777 0.001" pos="-0.379825 -0.603072 0.695917" quat="0.148112 -0.295928 -0.102575 0.938066" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0812171 0.0282158 0.001" pos="0.00351431 -0.391131 0.726346" quat="0.133232 -0.321855 0.0532623 -0.935853" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0670375 0.0211951 0.001" pos="0.0992712 -0.360821 0.74184" quat="0.921549 0.0492204 -0.128096 0.363203" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0511317 0.0210339 0.001" pos="0.0148508 -0.708906 0.53969" quat="0.560271 0.130083 0.105137 -0.811247" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0597745 0.0209286 0.001" pos="-0.176927 -0.58414 0.566818" quat="0.273169 0.142303 0.189088 -0.932402" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.107983 0.0471864 0.001" pos="0.0158139 -0.248744 0.624192" quat="0.263576 -0.248811 -0.319574 0.875496" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0735119 0.0270379 0.001" pos="-0.361737 -0.72305 0.820026" quat="0.68857 -0.128258 -0.244108 -0.670696" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0661751 0.022261 0.001" pos="0.0610745 -0.31411 0.526382" quat="0.957264 0.1063 0.228783 0.141436" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0980795 0.0343094 0.001" pos="-0.36158 -0.750003 0.716915" quat="0.388684 0.280879 0.0497381 -0.876104" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0842667 0.0316671 0.001" pos="-0.336136 -0.63373 0.815655" quat="0.0865082 -0.104921 -0.603366 0.785784" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0632572 0.0226935 0.001" pos="-0.162933 -0.613855 0.59431" quat="0.425192 0.17776 -0.322147 -0.826943" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0657948 0.0222151 0.001" pos="-0.0064544 -0.467482 0.716805" quat="0.417741 -0.232074 0.0338136 -0.877776" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0466677 0.015 0.001" pos="0.123845 -0.670006 0.61449" quat="0.775442 0.629461 0.049302 -0.00614043" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.112455 0.0420173 0.001" pos="-0.0868877 -0.571947 0.724881" quat="0.785736 0.193051 -0.584769 0.058269" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0592534 0.0187 0.001" pos="-0.165523 -0.561168 0.552639" quat="0.197064 0.0828547 0.394426 -0.893716" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0762804 0.029701 0.001" pos="-0.181562 -0.483306 0.59482" quat="0.124966 0.0882497 -0.00290113 -0.988224" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0745718 0.0261367 0.001" pos="-0.134908 -0.623538 0.64196" quat="0.834513 -0.238376 -0.420632 -0.264261" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0784792 0.0282828 0.001" pos="0.107785 -0.740884 0.578744" quat="0.874242 -0.0537485 0.212038 -0.433419" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0654631 0.0245279 0.001" pos="0.0829598 -0.477336 0.741422" quat="0.802202 -0.322516 -0.0598911 -0.498867" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0922397 0.0409631 0.001" pos="-0.130987 -0.364592 0.64713" quat="0.461901 0.35732 0.278066 0.762659" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.106775 0.0457242 0.001" pos="-0.364028 -0.78226 0.741537" quat="0.545441 0.0190528 0.307113 -0.779624" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.075662 0.0295524 0.001" pos="-0.0246822 -0.329191 0.623343" quat="0.32711 0.0711114 0.190189 0.922914" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.100131 0.0376783 0.001" pos="-0.165312 -0.481052 0.606411" quat="0.772425 0.00500843 -0.230123 0.591927" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.101453 0.0306283 0.001" pos="-0.328003 -0.769899 0.724396" quat="0.520381 0.178614 0.0513899 -0.833463" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.116139 0.0462005 0.001" pos="0.0501771 -0.254768 0.454505" quat="0.722027 -0.419208 0.306103 0.457431" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0437676 0.015 0.001" pos="0.0714559 -0.433441 0.729301" quat="0.892102 -0.08417 -0.327012 -0.300222" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0813243 0.0277074 0.001" pos="-0.0416254 -0.372924 0.649248" quat="0.209055 -0.0976411 -0.173511 0.957422" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.101061 0.0397392 0.001" pos="0.294434 -0.55419 0.589626" quat="0.864132 0.322923 -0.329675 0.200775" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.118315 0.0417668 0.001" pos="-0.209297 -0.727472 0.601826" quat="0.506714 -0.36559 0.273665 -0.731227" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0845275 0.0372848 0.001" pos="0.0756931 -0.313897 0.673947" quat="0.851257 0.0154201 -0.0763652 0.518934" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0819186 0.0368443 0.001" pos="-0.0553868 -0.375863 0.681417" quat="0.157558 -0.0413451 0.0239949 0.986352" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0623382 0.0207157 0.001" pos="0.248477 -0.578059 0.611753" quat="0.785822 -0.230846 -0.572101 0.0435175" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.120349 0.05 0.001" pos="0.0334222 -0.413409 0.743101" quat="0.43562 -0.533259 -0.438201 -0.577797" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0836105 0.0288655 0.001" pos="-0.36863 -0.7294 0.722912" quat="0.394412 0.196274 0.345359 -0.828639" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0532628 0.0238137 0.001" pos="-0.14415 -0.370657 0.549515" quat="0.581968 -0.226591 0.0997355 0.774611" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0849442 0.0346069 0.001" pos="-0.383313 -0.604036 0.807027" quat="0.402945 -0.195134 -0.539388 0.713175" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.105423 0.0337687 0.001" pos="0.0875112 -0.388845 0.770252" quat="0.869066 -0.0267569 -0.493538 0.0207169" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0865856 0.0321819 0.001" pos="0.192632 -0.259928 0.626813" quat="0.953586 -0.0312136 0.186433 0.234399" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0483023 0.0165644 0.001" pos="-0.132349 -0.52402 0.527834" quat="0.329879 -0.172798 0.476072 0.796665" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0750958 0.0320056 0.001" pos="-0.0172385 -0.458347 0.64777" quat="0.92964 -0.117489 -0.346048 -0.0470722" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0675563 0.0207778 0.001" pos="-0.188409 -0.540164 0.554461" quat="0.0631931 0.21773 -0.0028537 -0.973957" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.12435 0.041117 0.001" pos="0.177314 -0.385708 0.626406" quat="0.808624 0.579788 -0.00613299 0.0996768" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.105883 0.0361389 0.001" pos="-0.109454 -0.64852 0.67086" quat="0.723849 -0.0278792 -0.415856 -0.549845" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0686919 0.0231863 0.001" pos="0.184357 -0.286197 0.688816" quat="0.701261 0.679201 -0.0155015 0.216053" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0622896 0.0204618 0.001" pos="0.0924736 -0.718916 0.541661" quat="0.895153 0.0151998 0.274073 -0.351218" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0511309 0.0181596 0.001" pos="-0.105322 -0.549952 0.667411" quat="0.799753 0.138123 -0.566198 0.144005" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0898062 0.035393 0.001" pos="-0.384504 -0.613972 0.779402" quat="0.00283818 0.0761632 -0.410393 -0.908718" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0673504 0.0213543 0.001" pos="-0.340668 -0.658063 0.828452" quat="0.275386 0.453657 -0.165006 0.831343" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.108736 0.0410942 0.001" pos="0.108218 -0.443024 0.71528" quat="0.903252 -0.11572 -0.369816 -0.184339" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0503555 0.0181182 0.001" pos="-0.137987 -0.383221 0.630934" quat="0.588408 0.342752 -0.217547 0.699265" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0431462 0.015 0.001" pos="-0.354637 -0.660214 0.776395" quat="0.136748 0.218337 0.323337 0.910539" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0618155 0.0234059 0.001" pos="-0.109771 -0.511984 0.666456" quat="0.635979 0.450754 -0.212493 0.589236" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0890893 0.0283891 0.001" pos="-0.254284 -0.595722 0.498674" quat="0.0468455 -0.181013 0.0560382 0.980765" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0944939 0.0376179 0.001" pos="0.0153485 -0.762975 0.591284" quat="0.558187 0.1708 -0.234895 -0.777225" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0739791 0.0319155 0.001" pos="-0.378047 -0.734886 0.742396" quat="0.431357 0.152736 0.377063 -0.805249" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0472075 0.0159129 0.001" pos="0.0376383 -0.708714 0.534675" quat="0.609543 0.344674 -0.00402823 -0.713891" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.101533 0.0309465 0.001" pos="-0.105335 -0.450667 0.626367" quat="0.504487 0.456685 0.209742 0.702097" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0671544 0.0265832 0.001" pos="-0.338313 -0.764359 0.799451" quat="0.651462 0.0517813 -0.11757 -0.747726" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.101058 0.0322531 0.001" pos="0.024491 -0.368825 0.803226" quat="0.415828 -0.402736 -0.351406 -0.735802" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0803809 0.0332202 0.001" pos="-0.203021 -0.527237 0.547654" quat="0.00522377 0.252158 0.0062335 -0.967652" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.067433 0.0206812 0.001" pos="-0.408535 -0.685924 0.78426" quat="0.13147 0.0813187 0.410154 0.89882" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.062378 0.0195446 0.001" pos="-0.209263 -0.703718 0.522798" quat="0.648608 -0.0150856 -0.0475791 -0.759484" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0822549 0.034831 0.001" pos="-0.0139153 -0.484686 0.706842" quat="0.154897 -0.343916 0.21406 -0.901059" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0794132 0.0261268 0.001" pos="-0.0506327 -0.415502 0.717342" quat="0.00733339 0.0540484 -0.0740942 0.995759" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.042323 0.0172217 0.001" pos="-0.288243 -0.634386 0.782798" quat="0.0907775 0.58683 0.0676176 0.801759" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.109513 0.0378806 0.001" pos="-0.313368 -0.758606 0.780062" quat="0.257503 0.0932436 -0.214441 -0.937557" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0920665 0.0336638 0.001" pos="0.30829 -0.584592 0.481172" quat="0.932971 0.137422 0.328335 0.0536237" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0861629 0.0358431 0.001" pos="-0.167004 -0.390971 0.500086" quat="0.139496 -0.488947 -0.196776 0.838302" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0756954 0.0314187 0.001" pos="-0.378027 -0.623564 0.80615" quat="0.121506 -0.00568644 0.476811 -0.870549" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.109701 0.0429969 0.001" pos="0.0876617 -0.55989 0.653087" quat="0.774975 0.237487 -0.267476 -0.521028" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.102071 0.038841 0.001" pos="0.119532 -0.325468 0.804776" quat="0.591016 0.630805 -0.334756 0.375132" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.123189 0.046188 0.001" pos="-0.31933 -0.770115 0.660576" quat="0.615247 -0.0672188 0.548046 -0.562671" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.111975 0.0469913 0.001" pos="-0.416513 -0.612789 0.74547" quat="0.273594 -0.197015 -0.0611098 0.939467" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.11529 0.0430219 0.001" pos="-0.287809 -0.646048 0.515688" quat="0.184253 0.14596 0.0762982 -0.968981" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0539122 0.0173417 0.001" pos="-0.236049 -0.595647 0.520466" quat="0.122332 0.173589 0.428538 -0.878212" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.124318 0.05 0.001" pos="0.336712 -0.531259 0.506715" quat="0.949059 -0.0219766 0.138962 0.281947" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0828454 0.0281769 0.001" pos="-0.397773 -0.658137 0.690328" quat="-0.0192949 0.374751 -0.307713 -0.874358" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.120378 0.0384404 0.001" pos="-0.0760438 -0.223146 0.48645" quat="0.455663 -0.125396 0.404542 0.782939" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0746004 0.0298009 0.001" pos="-0.171121 -0.378845 0.517675" quat="0.455282 -0.285348 0.306837 0.785586" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.074658 0.0299203 0.001" pos="-0.0570125 -0.261867 0.516282" quat="0.323976 -0.31195 -0.0742803 0.890061" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.104838 0.0433887 0.001" pos="0.216116 -0.310289 0.665453" quat="0.984261 0.0356419 -0.0636269 0.160974" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0929855 0.0395553 0.001" pos="-0.217393 -0.566432 0.869187" quat="0.704099 0.327819 -0.035533 0.628901" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0740833 0.0243483 0.001" pos="-0.208501 -0.646794 0.436696" quat="0.513797 0.159926 0.660301 -0.523869" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.113866 0.036532 0.001" pos="-0.113706 -0.422052 0.531273" quat="0.64664 -0.0388828 0.192535 0.737072" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0541494 0.0228446 0.001" pos="-0.380906 -0.698846 0.740112" quat="0.392241 0.345892 -0.201666 -0.828153" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0724179 0.026237 0.001" pos="0.00517078 -0.322196 0.610533" quat="0.600257 -0.166171 0.0935767 0.776739" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0563497 0.0215254 0.001" pos="-0.247059 -0.595278 0.889737" quat="0.930764 -0.128178 -0.342232 -0.0112045" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0989248 0.0408633 0.001" pos="-0.424516 -0.618032 0.692937" quat="0.242668 -0.226267 0.44754 0.830436" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0765491 0.0277527 0.001" pos="-0.0895626 -0.380955 0.659147" quat="0.725274 -0.117511 -0.411231 0.539498" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0589144 0.0231902 0.001" pos="0.00273354 -0.270875 0.498025" quat="0.712971 -0.133694 0.534626 0.433559" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0588152 0.0182388 0.001" pos="-0.35793 -0.639315 0.82386" quat="0.251464 0.0554105 -0.173356 -0.950602" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.099834 0.0425245 0.001" pos="-0.263782 -0.792267 0.76474" quat="0.807969 0.188354 -0.146346 -0.538788" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.121241 0.0483449 0.001" pos="-0.227469 -0.488776 0.625773" quat="0.298093 -0.00840616 -0.469897 -0.830823" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0951513 0.0287533 0.001" pos="0.0469763 -0.235545 0.644892" quat="0.616608 -0.230631 0.152387 0.737144" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0476742 0.0204265 0.001" pos="-0.302098 -0.728661 0.828471" quat="0.817481 -0.00892116 -0.518165 -0.251295" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.110276 0.0363663 0.001" pos="-0.0742296 -0.380555 0.703426" quat="0.140411 0.0661108 0.17619 0.972045" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.104827 0.0387401 0.001" pos="-0.0556992 -0.324492 0.68358" quat="0.357233 0.00343031 0.207359 0.9107" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.103874 0.031727 0.001" pos="0.164708 -0.667297 0.619157" quat="0.900094 -0.413601 -0.136953 0.00302342" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0476882 0.015 0.001" pos="0.266278 -0.582054 0.547211" quat="0.874828 -0.348156 0.0076413 -0.336756" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0450792 0.0198411 0.001" pos="-0.211905 -0.659779 0.560484" quat="0.513117 -0.262389 -0.354775 -0.736205" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.121915 0.05 0.001" pos="-0.3743 -0.544033 0.842243" quat="0.547849 0.166074 -0.354837 0.73917" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0887388 0.0282977 0.001" pos="0.290821 -0.584693 0.605534" quat="0.888245 -0.132252 -0.329802 -0.291137" material="leaf"/>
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
    <body name="avocado" pos="-0.010156 -0.337726 0.520572" quat="0.996859 0.0141584 0.0779192 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0196216 0.0196216 0.0223054" pos="0 0 -0.00177523" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0177639 0.0177639 0.021746" pos="0 0 0.00233455" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0220806 0.00214653 -0.00140999 0.0446594" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00214653 -0.00140999 0.0446594 0.00858612 -0.00563997 0.0672383" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00858612 -0.00563997 0.0672383 0.0193188 -0.0126899 0.0898171" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0364988 -0.0472426 0.550219" xyaxes="-0.995913 -0.0903153 0 0.00913289 -0.100709 0.994874" fovy="69.4"/>
  </worldbody>
</mujoco>
