<mujoco model="hard-v2-023">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.363741" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.363741 0.0499079 -0.40202 0.581773" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0499079 -0.40202 0.581773 0.0953361 -0.378409 0.738371" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.0953361 -0.378409 0.738371 0.141157 -0.334614 0.798887" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.0953361 -0.378409 0.738371 0.0897666 -0.347618 0.835515" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.0499079 -0.40202 0.581773 0.0792088 -0.288732 0.655915" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.012" fromto="0.01 -0.5 0.363741 -0.05612 -0.500672 0.523868" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.0069282" fromto="-0.05612 -0.500672 0.523868 -0.071666 -0.490965 0.646146" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.071666 -0.490965 0.646146 -0.107875 -0.433154 0.716005" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.071666 -0.490965 0.646146 -0.0696595 -0.453477 0.719293" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.071666 -0.490965 0.646146 -0.0643821 -0.510715 0.731744" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.0069282" fromto="-0.05612 -0.500672 0.523868 -0.138843 -0.52164 0.599019" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.138843 -0.52164 0.599019 -0.206855 -0.518509 0.620889" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.138843 -0.52164 0.599019 -0.209675 -0.507687 0.634357" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="-0.138843 -0.52164 0.599019 -0.196189 -0.495244 0.64051" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="-0.05612 -0.500672 0.523868 -0.126035 -0.537696 0.635979" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.126035 -0.537696 0.635979 -0.155267 -0.514872 0.721527" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.126035 -0.537696 0.635979 -0.191656 -0.586337 0.701973" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.363741 -0.0300093 -0.582122 0.527963" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00848528" fromto="-0.0300093 -0.582122 0.527963 -0.0892236 -0.663014 0.592005" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.006" fromto="-0.0892236 -0.663014 0.592005 -0.102666 -0.693235 0.665958" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.006" fromto="-0.0892236 -0.663014 0.592005 -0.117223 -0.736307 0.619482" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="-0.0300093 -0.582122 0.527963 -0.142735 -0.611595 0.58767" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="-0.142735 -0.611595 0.58767 -0.225226 -0.621475 0.594201" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="-0.142735 -0.611595 0.58767 -0.209178 -0.598267 0.65414" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.363741 0.052647 -0.612674 0.509397" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="0.052647 -0.612674 0.509397 0.0791189 -0.748271 0.553853" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="0.0791189 -0.748271 0.553853 0.110307 -0.815193 0.632275" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.006" fromto="0.0791189 -0.748271 0.553853 0.116644 -0.84456 0.553534" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00848528" fromto="0.052647 -0.612674 0.509397 0.0402328 -0.727545 0.568632" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.0402328 -0.727545 0.568632 0.00239553 -0.818958 0.581902" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.0402328 -0.727545 0.568632 0.00741025 -0.819209 0.577622" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.0402328 -0.727545 0.568632 -0.00517585 -0.808164 0.587385" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.012" fromto="0.01 -0.5 0.363741 0.0927946 -0.52942 0.507525" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00848528" fromto="0.0927946 -0.52942 0.507525 0.202196 -0.565672 0.569385" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.006" fromto="0.202196 -0.565672 0.569385 0.243236 -0.564822 0.642966" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.006" fromto="0.202196 -0.565672 0.569385 0.286065 -0.557665 0.585714" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00848528" fromto="0.0927946 -0.52942 0.507525 0.174705 -0.563445 0.566752" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.006" fromto="0.174705 -0.563445 0.566752 0.235602 -0.593166 0.586654" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.006" fromto="0.174705 -0.563445 0.566752 0.228281 -0.604431 0.615659" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.003" fromto="0.0953361 -0.378409 0.738371 0.0143529 -0.351554 0.665969" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.101659 0.0419113 0.001" pos="-0.0924656 -0.507736 0.789819" quat="0.598701 -0.367293 -0.402569 -0.587019" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.100475 0.0398087 0.001" pos="-0.103849 -0.814522 0.647032" quat="0.181407 -0.199607 -0.568451 -0.777246" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0970247 0.0332504 0.001" pos="-0.0228113 -0.864477 0.479709" quat="0.289315 0.53048 0.052743 -0.795051" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.113724 0.0405287 0.001" pos="0.0168891 -0.887817 0.681607" quat="0.622585 -0.390519 -0.231304 -0.637481" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0444027 0.0184999 0.001" pos="-0.251385 -0.617564 0.620843" quat="0.147629 0.212936 -0.0202249 -0.965637" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.054514 0.0183031 0.001" pos="-0.161066 -0.470698 0.720093" quat="0.228181 -0.0490256 -0.479255 -0.846076" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.115999 0.0427928 0.001" pos="-0.0438759 -0.881861 0.680604" quat="0.354875 -0.422272 -0.126573 -0.824457" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0821835 0.0362584 0.001" pos="0.310281 -0.618677 0.60484" quat="0.887757 0.34789 -0.0263767 -0.300275" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0949018 0.0308212 0.001" pos="0.275189 -0.667857 0.655449" quat="0.71554 0.380356 -0.355339 -0.465903" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.124815 0.0488514 0.001" pos="-0.127943 -0.583165 0.812184" quat="0.80123 -0.07109 -0.583393 -0.112379" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0672022 0.0260186 0.001" pos="-0.220426 -0.434176 0.669539" quat="0.61702 0.232149 -0.0649704 0.749114" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0882768 0.0310078 0.001" pos="-0.283057 -0.655145 0.672864" quat="0.162689 -0.439942 0.0443456 -0.882053" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0602067 0.0193071 0.001" pos="-0.244778 -0.460932 0.590842" quat="0.496871 0.0315324 0.449131 0.741894" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0618271 0.0259981 0.001" pos="0.280719 -0.547931 0.555508" quat="0.94935 0.0722763 0.19274 0.237408" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0979737 0.0323839 0.001" pos="0.324389 -0.601573 0.560125" quat="0.972014 0.0172447 0.234192 -0.00668719" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.11149 0.0357518 0.001" pos="0.0439117 -0.575726 0.738505" quat="0.956589 -0.114069 0.00404019 -0.26816" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0851735 0.0346214 0.001" pos="-0.021318 -0.835896 0.498826" quat="0.550895 0.246691 0.474017 -0.641067" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0933235 0.0371453 0.001" pos="-0.260051 -0.645728 0.499256" quat="0.122495 0.516092 -0.0292608 -0.847224" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0714208 0.0294759 0.001" pos="-0.178598 -0.721141 0.662946" quat="-0.0850239 -0.302698 0.355586 -0.880173" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.095297 0.0333466 0.001" pos="-0.00191433 -0.601361 0.731157" quat="0.775174 0.427349 -0.225967 -0.406716" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0541697 0.0193798 0.001" pos="-0.0703706 -0.786036 0.630267" quat="0.83199 -0.382716 0.0866975 -0.392179" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.103208 0.033783 0.001" pos="0.219042 -0.85438 0.581696" quat="0.956324 -0.230761 -0.0862912 -0.157316" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.115329 0.0454324 0.001" pos="-0.00478188 -0.257923 0.834425" quat="0.298484 0.219496 0.559326 0.741541" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.064456 0.0249966 0.001" pos="0.0368233 -0.84876 0.516886" quat="0.787386 -0.151626 0.525513 -0.284374" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0995626 0.0396563 0.001" pos="0.282502 -0.54169 0.694705" quat="0.852957 -0.0954384 -0.434938 0.272368" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0850604 0.0308817 0.001" pos="-0.12275 -0.369743 0.705804" quat="0.461462 -0.147512 -0.130449 0.86503" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0764946 0.0333099 0.001" pos="-0.0828343 -0.785759 0.557949" quat="0.805324 0.00403442 0.367247 -0.465366" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.118756 0.05 0.001" pos="-0.213919 -0.676205 0.484519" quat="0.443117 0.311381 0.340792 -0.768472" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.048816 0.015 0.001" pos="-0.0740629 -0.78279 0.626485" quat="0.79308 -0.457369 0.146812 -0.374545" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0658061 0.0233626 0.001" pos="0.0416686 -0.853186 0.616579" quat="0.849811 -0.0404775 -0.221968 -0.476354" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.11811 0.0439069 0.001" pos="-0.0197945 -0.407882 0.87113" quat="0.245834 -0.158497 -0.140148 -0.94594" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.118291 0.0464779 0.001" pos="-0.277293 -0.504771 0.679854" quat="0.0299959 -0.0793612 -0.495684 0.864349" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0464119 0.0167511 0.001" pos="0.317237 -0.589482 0.627127" quat="0.829789 -0.270696 -0.277179 -0.401677" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.108813 0.0336533 0.001" pos="-0.121516 -0.807617 0.552519" quat="0.00555194 0.138597 -0.0846425 -0.98671" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0498782 0.0157163 0.001" pos="-0.149486 -0.630192 0.689909" quat="0.800736 -0.0743088 -0.0528767 -0.592033" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0745639 0.0333521 0.001" pos="-0.0807059 -0.469025 0.715493" quat="0.877636 0.266216 -0.0946937 0.387192" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.110398 0.0370016 0.001" pos="-0.300975 -0.522783 0.5785" quat="0.426832 -0.125606 -0.114701 0.88819" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0443065 0.0169731 0.001" pos="-0.123443 -0.428421 0.648319" quat="0.422674 -0.123094 0.30568 0.844248" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0675396 0.0275686 0.001" pos="-0.109663 -0.376646 0.659982" quat="0.642289 -0.11106 0.209176 0.728955" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.102725 0.0374541 0.001" pos="-0.217521 -0.439405 0.729936" quat="0.611203 0.30514 -0.34203 0.645241" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.121922 0.0490675 0.001" pos="0.0611921 -0.910909 0.639473" quat="0.786062 -0.333157 -0.028706 -0.519893" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0963565 0.0342774 0.001" pos="0.31917 -0.520383 0.674754" quat="0.810933 0.250128 -0.405348 0.339878" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.122142 0.0457788 0.001" pos="0.0558316 -0.308544 0.778682" quat="0.0520745 0.656526 -0.0578226 0.750279" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0604578 0.0202902 0.001" pos="-0.155613 -0.641437 0.67017" quat="0.744866 0.0961421 -0.0381154 -0.65915" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0519358 0.0221491 0.001" pos="-0.183856 -0.434373 0.632249" quat="0.688444 -0.14148 -0.156145 0.694008" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0960338 0.0288632 0.001" pos="0.105335 -0.239063 0.77056" quat="0.596374 0.205904 0.325562 0.704238" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0765851 0.0273498 0.001" pos="0.0390266 -0.804163 0.676255" quat="0.150275 -0.370785 -0.236477 -0.885446" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0466747 0.0185253 0.001" pos="-0.0930397 -0.464714 0.760111" quat="0.316089 0.411173 0.276415 0.809085" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0903542 0.0302403 0.001" pos="-0.244966 -0.511191 0.617005" quat="0.465553 0.215927 0.543231 0.664481" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0972138 0.0435067 0.001" pos="-0.197822 -0.721165 0.678634" quat="-0.00613052 -0.319924 0.121961 -0.939541" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0914648 0.0352619 0.001" pos="-0.247625 -0.58304 0.695107" quat="0.279019 -0.480286 0.156563 -0.816677" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.098271 0.0396568 0.001" pos="-0.148822 -0.618603 0.801745" quat="0.819184 -0.134222 -0.495826 -0.255105" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0981423 0.0311184 0.001" pos="0.0562783 -0.8915 0.507345" quat="0.784959 0.309538 0.197474 -0.499028" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0769614 0.0266144 0.001" pos="0.143544 -0.40438 0.88392" quat="0.885534 -0.0906624 -0.258804 -0.375008" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.12102 0.0477647 0.001" pos="0.056743 -0.914545 0.501835" quat="0.821952 -0.155477 0.423776 -0.347327" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.118774 0.05 0.001" pos="0.212028 -0.798279 0.543943" quat="0.984076 -0.0553101 0.10952 -0.128612" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0480786 0.015 0.001" pos="-0.171977 -0.58729 0.696426" quat="0.813107 -0.118263 -0.567408 0.0540246" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.113719 0.0461265 0.001" pos="0.0252546 -0.513047 0.77442" quat="0.908198 -0.212865 -0.228601 -0.27858" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0852642 0.0328698 0.001" pos="0.0183384 -0.281715 0.82264" quat="0.367181 -0.0747671 -0.171598 0.911121" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.106997 0.0408571 0.001" pos="-0.0572243 -0.804629 0.648153" quat="0.265394 -0.28372 -0.219296 -0.894974" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.113447 0.0384354 0.001" pos="0.327502 -0.615253 0.676158" quat="0.860313 0.131686 -0.458503 -0.17971" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0463947 0.0150392 0.001" pos="-0.190703 -0.560185 0.697719" quat="0.758073 0.257581 -0.305491 0.515415" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.107198 0.0453797 0.001" pos="0.100554 -0.913279 0.567364" quat="0.678265 0.163871 0.121668 -0.705904" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0642582 0.024305 0.001" pos="-0.150414 -0.58001 0.766421" quat="0.674129 -0.275979 -0.146085 -0.669362" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0641871 0.024198 0.001" pos="-0.258819 -0.607748 0.525867" quat="0.401074 -0.310044 0.569464 0.647089" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.102843 0.0417969 0.001" pos="-0.181503 -0.504377 0.713861" quat="0.754335 0.145294 -0.259366 0.585318" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0407161 0.015 0.001" pos="-0.110948 -0.495794 0.749387" quat="0.940875 -0.111682 -0.283335 0.148332" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.118895 0.05 0.001" pos="-0.192087 -0.519764 0.754664" quat="0.0566223 -0.162373 -0.0274908 -0.98472" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0989509 0.0398708 0.001" pos="0.173215 -0.604517 0.722278" quat="0.283678 -0.344445 -0.210977 -0.869697" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0956828 0.0426689 0.001" pos="0.119871 -0.767358 0.731628" quat="0.713121 0.186183 -0.515143 0.437519" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0884031 0.0291139 0.001" pos="0.143486 -0.262493 0.730135" quat="0.781418 -0.0272809 0.236127 0.576963" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.11802 0.0356761 0.001" pos="-0.205837 -0.625875 0.716088" quat="0.246849 0.22642 0.0963842 0.937288" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0805692 0.0312933 0.001" pos="-0.109455 -0.800953 0.550334" quat="0.687134 0.255787 0.29383 -0.613257" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.120465 0.05 0.001" pos="-0.18384 -0.565067 0.738638" quat="0.253114 -0.0515414 -0.266228 -0.928655" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0617243 0.0199944 0.001" pos="0.311928 -0.498131 0.550666" quat="0.799436 -0.28257 0.0886831 0.522677" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0419114 0.0158722 0.001" pos="0.105642 -0.298877 0.819955" quat="0.427982 0.196182 -0.136874 0.871556" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.104565 0.045026 0.001" pos="-0.223319 -0.714217 0.628633" quat="0.306788 -0.424988 0.461745 -0.715582" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0520465 0.0177101 0.001" pos="0.0197489 -0.272561 0.653882" quat="0.283798 0.135255 0.125122 0.941015" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.117336 0.0430092 0.001" pos="-0.181131 -0.59505 0.683284" quat="0.380022 0.173637 -0.185282 0.88944" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.105575 0.0440632 0.001" pos="-0.0114729 -0.282263 0.839719" quat="0.28307 0.00726036 -0.0369987 0.958358" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.108561 0.047357 0.001" pos="0.0711505 -0.250491 0.854545" quat="0.444693 0.153231 -0.22594 0.853065" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0905115 0.0347563 0.001" pos="0.0166659 -0.404734 0.695309" quat="0.951855 -0.0764775 -0.0115269 0.296632" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0774341 0.0251238 0.001" pos="-0.257953 -0.576266 0.572355" quat="0.415416 0.179516 0.247171 -0.856802" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0594763 0.0241661 0.001" pos="0.180071 -0.821181 0.615396" quat="0.823329 -0.557762 0.098812 -0.0355901" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0577096 0.0251326 0.001" pos="-0.0806437 -0.555939 0.698129" quat="0.919733 0.0257476 -0.35948 -0.155568" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.105624 0.039297 0.001" pos="-0.175323 -0.522556 0.74173" quat="0.767325 0.227028 -0.323809 0.504796" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0960866 0.0328141 0.001" pos="0.234867 -0.387209 0.800577" quat="0.975855 0.00901888 -0.0511496 -0.212156" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.114398 0.047044 0.001" pos="0.0842329 -0.934813 0.590379" quat="0.601485 0.193558 0.0198111 -0.774828" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0534188 0.016157 0.001" pos="0.127011 -0.335028 0.602792" quat="0.959347 0.230846 0.106344 0.1227" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0546208 0.0236488 0.001" pos="-0.0454415 -0.434059 0.734458" quat="0.89097 -0.235111 -0.382136 0.0697676" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0770727 0.0341274 0.001" pos="-0.184456 -0.535738 0.716219" quat="0.792747 -0.0185322 -0.441951 0.419389" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0548973 0.0185899 0.001" pos="-0.257145 -0.608886 0.608316" quat="-0.0252724 0.244174 -0.326224 -0.912863" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.118391 0.0366467 0.001" pos="0.286536 -0.533437 0.712404" quat="0.767104 0.360434 -0.253719 0.466117" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.074434 0.0246099 0.001" pos="-0.102729 -0.379182 0.646412" quat="0.609372 -0.255881 0.0325074 0.749756" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0996289 0.035244 0.001" pos="0.0404577 -0.895029 0.646332" quat="0.802946 -0.231773 -0.169786 -0.522237" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0986299 0.0367941 0.001" pos="-0.0471945 -0.869553 0.66362" quat="0.132573 -0.492087 0.226552 -0.830029" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.116796 0.0423866 0.001" pos="0.170334 -0.862017 0.441752" quat="0.614985 0.592523 0.250594 -0.455974" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0995542 0.0433087 0.001" pos="-0.140705 -0.508918 0.652346" quat="0.700384 0.259096 -0.0895476 0.659024" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0590487 0.0242109 0.001" pos="0.173178 -0.285473 0.756766" quat="0.858974 -0.0862139 0.241991 0.442911" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0959253 0.0409356 0.001" pos="0.0628114 -0.231075 0.568965" quat="0.588332 -0.339316 0.0951052 0.727795" material="leaf"/>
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
    <body name="avocado" pos="0.017755 -0.381775 0.540947" quat="0.989222 -0.125798 -0.0749372 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0214445 0.0214445 0.0269671" pos="0 0 -0.00280752" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0188476 0.0188476 0.0260826" pos="0 0 0.00369208" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0277747 0.00174905 -0.000212915 0.0610785" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00174905 -0.000212915 0.0610785 0.0069962 -0.000851659 0.0943824" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.0069962 -0.000851659 0.0943824 0.0157415 -0.00191623 0.127686" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0291442 -0.075785 0.508538" xyaxes="-0.999338 0.0363748 0 0.00238551 0.0655381 0.997847" fovy="69.4"/>
  </worldbody>
</mujoco>
