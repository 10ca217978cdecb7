<mujoco model="hard-v1-050">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.263168" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.263168 0.113552 -0.476855 0.467654" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.113552 -0.476855 0.467654 0.252914 -0.495891 0.570804" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.252914 -0.495891 0.570804 0.314514 -0.461715 0.666851" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.252914 -0.495891 0.570804 0.321499 -0.541192 0.652274" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.252914 -0.495891 0.570804 0.353109 -0.450491 0.647436" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.113552 -0.476855 0.467654 0.240819 -0.51181 0.563841" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.240819 -0.51181 0.563841 0.316182 -0.577166 0.622696" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.240819 -0.51181 0.563841 0.326242 -0.466439 0.616518" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.113552 -0.476855 0.467654 0.108348 -0.407154 0.602542" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.108348 -0.407154 0.602542 0.138466 -0.382064 0.696963" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.108348 -0.407154 0.602542 0.135872 -0.404207 0.694075" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.263168 0.0100477 -0.442008 0.419834" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.0100477 -0.442008 0.419834 0.0106119 -0.325457 0.465961" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="0.0106119 -0.325457 0.465961 0.0351084 -0.246458 0.522431" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.0106119 -0.325457 0.465961 0.038194 -0.260725 0.512022" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00848528" fromto="0.0100477 -0.442008 0.419834 0.057315 -0.425912 0.525367" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.006" fromto="0.057315 -0.425912 0.525367 0.102576 -0.438252 0.58007" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="0.057315 -0.425912 0.525367 0.116883 -0.411349 0.571402" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.012" fromto="0.01 -0.5 0.263168 -0.1151 -0.513369 0.490662" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00848528" fromto="-0.1151 -0.513369 0.490662 -0.172425 -0.401804 0.653861" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.172425 -0.401804 0.653861 -0.235393 -0.373417 0.777559" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.172425 -0.401804 0.653861 -0.166249 -0.322764 0.769756" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.172425 -0.401804 0.653861 -0.172954 -0.310264 0.745833" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00848528" fromto="-0.1151 -0.513369 0.490662 -0.207789 -0.591691 0.641531" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="-0.207789 -0.591691 0.641531 -0.313141 -0.592008 0.742567" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="-0.207789 -0.591691 0.641531 -0.316966 -0.62175 0.691649" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.012" fromto="0.01 -0.5 0.263168 -0.0659067 -0.64627 0.462225" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00848528" fromto="-0.0659067 -0.64627 0.462225 -0.0624377 -0.797926 0.59118" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.0624377 -0.797926 0.59118 -0.100592 -0.869947 0.699798" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.0624377 -0.797926 0.59118 -0.0827713 -0.908548 0.639553" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.0624377 -0.797926 0.59118 -0.0792608 -0.910079 0.634542" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00848528" fromto="-0.0659067 -0.64627 0.462225 -0.079227 -0.796452 0.592873" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.079227 -0.796452 0.592873 -0.0973706 -0.909096 0.631692" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.079227 -0.796452 0.592873 -0.152638 -0.893268 0.663515" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="-0.079227 -0.796452 0.592873 -0.124712 -0.906079 0.631304" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.012" fromto="0.01 -0.5 0.263168 0.0494526 -0.651534 0.487363" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="0.0494526 -0.651534 0.487363 0.0709203 -0.826282 0.612763" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="0.0709203 -0.826282 0.612763 0.0574303 -0.910116 0.64503" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="0.0709203 -0.826282 0.612763 0.0656322 -0.913982 0.627474" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="0.0709203 -0.826282 0.612763 0.104775 -0.906969 0.645005" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.0069282" fromto="0.0494526 -0.651534 0.487363 0.172716 -0.771155 0.60077" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.004" fromto="0.172716 -0.771155 0.60077 0.28905 -0.781112 0.702251" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.004" fromto="0.172716 -0.771155 0.60077 0.250102 -0.865251 0.624374" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.004" fromto="0.172716 -0.771155 0.60077 0.238974 -0.878684 0.642448" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.0069282" fromto="0.0494526 -0.651534 0.487363 0.10652 -0.668896 0.696016" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.004" fromto="0.10652 -0.668896 0.696016 0.10088 -0.736612 0.808348" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.004" fromto="0.10652 -0.668896 0.696016 0.180151 -0.76168 0.821815" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.004" fromto="0.10652 -0.668896 0.696016 0.209588 -0.702611 0.805787" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.003" fromto="0.108348 -0.407154 0.602542 0.0604338 -0.363499 0.603912" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.121112 0.0498832 0.001" pos="-0.044913 -0.318392 0.731594" quat="0.981938 -0.0721999 -0.1217 0.125598" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.11038 0.0349163 0.001" pos="-0.0905873 -0.935209 0.753516" quat="0.800443 -0.257028 -0.370476 -0.394937" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.110559 0.0354819 0.001" pos="0.2804 -0.795826 0.760383" quat="0.840677 0.274318 0.0641631 -0.462488" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.070417 0.0245067 0.001" pos="-0.134248 -0.891008 0.67825" quat="0.185914 -0.334019 -0.198095 -0.902566" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0951263 0.0400422 0.001" pos="-0.140652 -0.9816 0.604356" quat="0.66227 0.298771 0.0581154 -0.684659" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0696613 0.0272248 0.001" pos="0.231119 -0.776932 0.757939" quat="0.939394 0.135603 0.183015 -0.256236" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0819371 0.0333318 0.001" pos="0.159417 -0.854748 0.804347" quat="0.614526 -0.124133 0.29248 -0.722083" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0581598 0.0191318 0.001" pos="-0.274308 -0.432773 0.795303" quat="0.483715 -0.0079448 -0.236875 -0.842524" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0682282 0.0241034 0.001" pos="0.34529 -0.833347 0.670072" quat="0.904426 -0.140992 0.261482 -0.306207" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.121491 0.0451629 0.001" pos="0.0336495 -0.267266 0.648182" quat="0.293851 -0.630271 -0.272821 -0.664814" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.11564 0.05 0.001" pos="-0.0708884 -0.977378 0.64118" quat="0.739435 -0.177179 0.304136 -0.573886" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.079309 0.0292045 0.001" pos="0.180147 -0.391916 0.556505" quat="0.799175 -0.533259 -0.044232 0.273855" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.102342 0.0348836 0.001" pos="-0.107698 -0.905596 0.742634" quat="-0.222031 -0.572693 0.398857 -0.68091" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0422702 0.015 0.001" pos="0.210146 -0.723818 0.84637" quat="0.761901 0.47107 -0.10524 0.431884" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0505325 0.0201695 0.001" pos="0.100293 -0.267006 0.531993" quat="0.986753 -0.0109496 -0.153857 -0.0502758" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0429139 0.0150656 0.001" pos="0.292729 -0.444477 0.646982" quat="0.583197 0.280921 -0.343569 0.680386" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0586578 0.0217503 0.001" pos="-0.140235 -0.261531 0.741459" quat="0.803814 0.179973 0.301708 0.480068" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0939741 0.041926 0.001" pos="0.193893 -0.292392 0.675913" quat="0.764055 -0.424426 -0.166552 0.456445" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.113623 0.0491758 0.001" pos="0.228611 -0.432055 0.751631" quat="0.409515 0.162347 -0.678121 0.588297" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0413248 0.0185172 0.001" pos="-0.0459899 -0.881027 0.682498" quat="0.932163 0.116613 -0.183522 -0.289472" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.10803 0.0436455 0.001" pos="-0.126733 -0.983786 0.552703" quat="0.307142 0.476446 -0.116002 -0.815602" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0646558 0.0230624 0.001" pos="-0.293199 -0.427645 0.78549" quat="0.35824 -0.0938892 0.102972 -0.923172" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0536421 0.0168276 0.001" pos="0.090642 -0.446023 0.719703" quat="0.2321 -0.367819 0.283336 -0.854728" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0802444 0.0339129 0.001" pos="-0.21848 -0.342015 0.818875" quat="0.155871 -0.486317 -0.00552856 -0.85975" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.104608 0.0385681 0.001" pos="-0.341429 -0.527137 0.638684" quat="0.314307 -0.154665 0.135179 0.926831" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0685186 0.0306505 0.001" pos="-0.131025 -0.946326 0.568578" quat="0.451034 0.293842 0.277924 -0.795603" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.10621 0.0392795 0.001" pos="-0.262277 -0.240179 0.711564" quat="0.358903 -0.0505474 0.181748 0.914112" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.114422 0.0479541 0.001" pos="0.218643 -0.965325 0.554926" quat="0.500175 0.389239 -0.0767369 -0.769694" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0865978 0.0278723 0.001" pos="0.361624 -0.569653 0.563391" quat="0.926589 0.0171026 0.260178 -0.271012" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0422027 0.0165209 0.001" pos="-0.305404 -0.606372 0.661684" quat="0.073392 0.272252 -0.214466 -0.935145" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0927693 0.0407943 0.001" pos="-0.00544127 -0.928749 0.605334" quat="0.944235 -0.0131072 0.0552575 -0.324337" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0649816 0.0201702 0.001" pos="0.209851 -0.91537 0.650933" quat="0.585295 -0.0701561 -0.242998 -0.770364" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.120444 0.05 0.001" pos="-0.298968 -0.487197 0.822176" quat="0.649807 0.328152 -0.14714 0.669639" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0940013 0.0289305 0.001" pos="0.40491 -0.583073 0.597307" quat="0.899027 0.28541 0.183136 -0.277042" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0742648 0.0244207 0.001" pos="0.251323 -0.791021 0.774599" quat="-0.0769 -0.606834 0.200497 -0.765271" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0840526 0.0299404 0.001" pos="0.161447 -0.728697 0.913323" quat="0.202182 0.603907 0.0176343 0.770784" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0897662 0.0304976 0.001" pos="0.292291 -0.742997 0.755736" quat="0.94561 -0.022929 0.257402 -0.197588" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.119187 0.0481748 0.001" pos="0.353835 -0.837522 0.641787" quat="0.952721 -0.298136 -0.0514728 0.0280634" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.119378 0.05 0.001" pos="-0.0846971 -0.863405 0.741093" quat="0.510299 -0.430741 -0.475827 -0.572404" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.100008 0.0386874 0.001" pos="0.393488 -0.549376 0.625318" quat="0.899981 0.259191 -0.186141 -0.296995" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0554383 0.023577 0.001" pos="0.208779 -0.385097 0.69407" quat="0.913009 0.406852 0.00999577 -0.0280321" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0684392 0.0302769 0.001" pos="0.418297 -0.436342 0.597311" quat="0.923164 -0.195953 0.292686 0.153966" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0807408 0.0256795 0.001" pos="0.16706 -0.492749 0.712892" quat="0.812963 -0.0443394 -0.0895913 -0.573671" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0500942 0.0214943 0.001" pos="-0.156749 -0.845796 0.722166" quat="0.234654 0.116545 -0.272391 0.925828" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.055174 0.0222322 0.001" pos="0.106648 -0.26473 0.526937" quat="0.988331 -0.104618 -0.103307 -0.0398111" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0899795 0.0302685 0.001" pos="0.213814 -0.765475 0.712959" quat="0.851725 0.215845 0.0850482 -0.469832" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0907705 0.0291886 0.001" pos="0.0622138 -0.969075 0.537249" quat="0.64928 0.249551 0.438024 -0.569469" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0912741 0.0395365 0.001" pos="0.166816 -0.455498 0.493423" quat="0.835556 0.463287 0.126653 -0.266777" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.105472 0.0434347 0.001" pos="-0.351135 -0.356629 0.748652" quat="-0.00524757 -0.140021 -0.52899 0.836981" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0478001 0.0202193 0.001" pos="0.197595 -0.711114 0.844473" quat="0.693832 0.500104 -0.125755 0.502672" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.069069 0.0298616 0.001" pos="-0.0232278 -0.944988 0.686395" quat="0.922112 -0.0620036 -0.285035 -0.254204" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0859438 0.0325645 0.001" pos="0.396728 -0.499535 0.572776" quat="0.857423 0.444844 0.118378 -0.230057" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0579322 0.0191894 0.001" pos="0.323625 -0.46186 0.537822" quat="0.839822 -0.315556 0.275694 0.345132" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0668516 0.0220772 0.001" pos="-0.242899 -0.31019 0.788346" quat="-0.0535585 0.26432 0.192888 0.94343" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.119361 0.049426 0.001" pos="0.422171 -0.483398 0.530746" quat="0.950856 -0.0507234 0.304631 -0.02235" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0613436 0.0247843 0.001" pos="-0.265637 -0.308476 0.757482" quat="0.478291 0.207208 0.461704 0.717727" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.103736 0.0399455 0.001" pos="0.455731 -0.492097 0.604589" quat="0.965352 -0.0154563 0.189763 -0.178457" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0896497 0.0385348 0.001" pos="-0.186915 -0.964503 0.594943" quat="0.548879 0.186977 0.345574 -0.737801" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0739258 0.0309438 0.001" pos="0.380253 -0.583707 0.603703" quat="0.91444 0.13177 0.223763 -0.310429" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0679198 0.026411 0.001" pos="0.137634 -0.911394 0.62718" quat="0.867308 0.405694 -0.164459 -0.236945" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0808898 0.0331612 0.001" pos="-0.0129006 -0.852785 0.719682" quat="0.741153 0.576621 -0.302297 0.163761" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0939493 0.0324702 0.001" pos="0.366996 -0.455339 0.68572" quat="0.69366 0.538825 0.0412879 0.476234" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0805456 0.0292671 0.001" pos="-0.225694 -0.58774 0.777976" quat="0.773131 0.241414 -0.551389 0.199894" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0442121 0.0180395 0.001" pos="-0.147659 -0.354607 0.816085" quat="0.789974 -0.181457 -0.396143 -0.431376" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0992913 0.0413298 0.001" pos="-0.181059 -0.926576 0.669446" quat="0.107896 -0.18813 0.0965321 -0.971415" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0848902 0.0322635 0.001" pos="0.285549 -0.62963 0.676821" quat="0.57608 0.00967924 -0.250918 -0.777868" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0756988 0.0304501 0.001" pos="0.14725 -0.33074 0.548003" quat="0.825456 0.0798198 0.188103 0.526183" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0838196 0.0321077 0.001" pos="0.0921691 -0.830765 0.779632" quat="0.669282 0.0893795 0.119897 -0.727803" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0471021 0.015 0.001" pos="-0.126942 -0.92308 0.672147" quat="0.228155 -0.253081 -0.366789 -0.865656" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.120739 0.0427664 0.001" pos="-0.0309545 -0.971273 0.656553" quat="0.844427 0.0613796 0.0161815 -0.531896" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0831237 0.0348239 0.001" pos="0.234822 -0.829181 0.776176" quat="0.879155 0.0752647 0.229352 -0.410876" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0495356 0.0186831 0.001" pos="0.0319305 -0.906434 0.586592" quat="0.236862 0.444007 -0.172539 -0.846749" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0488444 0.0197242 0.001" pos="0.320556 -0.422901 0.575041" quat="0.777898 -0.14156 0.176365 0.586286" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0836871 0.0283877 0.001" pos="0.0833724 -0.913223 0.548112" quat="0.693324 0.197272 0.364413 -0.589566" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0486584 0.0168385 0.001" pos="-0.198282 -0.350215 0.817429" quat="0.180442 -0.464592 0.131265 -0.856951" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.102749 0.0323722 0.001" pos="0.351172 -0.569452 0.632062" quat="0.891599 0.166938 -0.196346 -0.372332" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0715548 0.0221321 0.001" pos="0.175466 -0.308459 0.677207" quat="0.848316 -0.105504 0.0070651 0.518825" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0988764 0.0383955 0.001" pos="0.192219 -0.453386 0.517349" quat="0.97212 0.00526051 0.218873 -0.0839678" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0447129 0.0177909 0.001" pos="0.227276 -0.868803 0.665397" quat="0.648412 -0.317372 -0.332636 -0.606786" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.120628 0.05 0.001" pos="-0.0711753 -1.00008 0.533404" quat="0.691632 0.226833 0.344674 -0.592783" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0859625 0.0288327 0.001" pos="0.37429 -0.773514 0.648681" quat="0.948893 0.14745 0.279012 -0.00370044" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0839413 0.033839 0.001" pos="-0.183331 -0.947007 0.590774" quat="0.551267 0.0599223 0.531966 -0.639942" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0832746 0.0345766 0.001" pos="-0.197369 -0.866258 0.591752" quat="0.101001 0.0791333 0.298924 -0.945611" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.105337 0.037349 0.001" pos="0.155085 -0.241288 0.491054" quat="0.972287 -0.200847 0.0694839 0.0974157" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0880325 0.034716 0.001" pos="0.119902 -0.91174 0.706891" quat="0.773659 -0.418112 -0.267243 -0.393975" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0729795 0.0288321 0.001" pos="-0.337181 -0.592797 0.768817" quat="0.454399 0.385576 -0.409039 0.691043" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.121472 0.036717 0.001" pos="0.436341 -0.507658 0.636372" quat="0.942813 -0.282861 0.119914 -0.12928" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0865057 0.0315468 0.001" pos="-0.198632 -0.223954 0.698985" quat="0.596228 0.134271 0.52119 0.595689" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.11034 0.0490255 0.001" pos="0.452111 -0.514032 0.612929" quat="0.923493 0.263224 0.0481904 -0.274866" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.049521 0.0151155 0.001" pos="-0.112837 -0.288549 0.754628" quat="0.9151 0.358421 -0.00212576 0.18472" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0540609 0.0200645 0.001" pos="-0.0344942 -0.871786 0.611619" quat="0.867263 0.0841016 -0.0313138 -0.489696" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.069347 0.0215122 0.001" pos="-0.145634 -0.421585 0.757977" quat="0.879928 -0.089055 -0.401935 -0.237158" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0569965 0.0254477 0.001" pos="0.0678254 -0.929061 0.692915" quat="0.494647 -0.203034 -0.464801 -0.705734" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0544392 0.019303 0.001" pos="0.336849 -0.399875 0.692107" quat="0.575907 0.226391 -0.268283 0.738311" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.112754 0.0465803 0.001" pos="0.284948 -0.868909 0.530721" quat="0.89769 0.0305869 0.391404 -0.200049" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0653041 0.0199656 0.001" pos="-0.134151 -0.896843 0.686685" quat="0.129418 -0.471962 0.013523 -0.871963" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.118292 0.0454977 0.001" pos="0.236071 -0.671025 0.88824" quat="0.716615 0.489446 -0.122024 0.48168" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0449551 0.0186574 0.001" pos="0.0619123 -0.702194 0.831124" quat="0.351124 0.214333 -0.358634 0.837947" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0576159 0.0184833 0.001" pos="0.286769 -0.589553 0.693844" quat="0.50863 -0.0464434 -0.498808 -0.700235" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.103641 0.0455139 0.001" pos="0.179789 -0.509224 0.594619" quat="0.82549 0.289268 -0.261517 -0.408043" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0967202 0.0291314 0.001" pos="-0.0665565 -0.932807 0.727118" quat="0.658645 -0.439299 -0.351035 -0.499977" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0599761 0.0265666 0.001" pos="0.30252 -0.712019 0.702295" quat="0.728841 -0.403168 -0.358147 0.421873" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0508855 0.0169253 0.001" pos="-0.131243 -0.924836 0.685968" quat="-0.0100774 -0.492791 0.259373 -0.830531" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0604876 0.018397 0.001" pos="-0.137954 -0.370334 0.815137" quat="0.825987 -0.0974109 -0.419378 -0.363838" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0656284 0.0207688 0.001" pos="0.129347 -0.326708 0.715341" quat="0.677036 0.0340441 -0.158692 0.71783" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0620163 0.0277457 0.001" pos="-0.363569 -0.572315 0.663402" quat="0.186227 -0.314567 -0.499385 0.785482" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0712047 0.0233234 0.001" pos="0.220747 -0.41878 0.690171" quat="0.976546 0.196572 0.00553884 -0.0876704" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.085374 0.0264694 0.001" pos="0.188811 -0.855088 0.786111" quat="0.727214 0.119568 0.135698 -0.662156" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.073136 0.0327086 0.001" pos="0.17237 -0.772765 0.749901" quat="0.720479 0.248007 -0.202904 -0.615006" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0976875 0.0348421 0.001" pos="-0.169236 -0.212164 0.690761" quat="0.671247 -0.256745 0.0986059 0.688322" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.102073 0.0327506 0.001" pos="-0.0903967 -0.924917 0.526865" quat="0.608834 0.221743 0.360097 -0.671179" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.115349 0.0373812 0.001" pos="0.411128 -0.421928 0.596213" quat="0.947208 -0.174692 0.151007 0.222432" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0955589 0.0427307 0.001" pos="-0.0680223 -0.288607 0.747709" quat="0.910678 -0.346357 -0.0756248 0.212092" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0621915 0.023751 0.001" pos="0.340234 -0.523623 0.650519" quat="0.868625 -0.0528657 -0.350821 -0.345862" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0747298 0.0335223 0.001" pos="-0.147767 -0.971453 0.619777" quat="0.609588 0.394275 -0.0442196 -0.68629" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0646987 0.0288875 0.001" pos="0.0662438 -0.441821 0.650916" quat="0.132594 -0.504464 -0.175098 -0.83503" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0879949 0.0390317 0.001" pos="-0.297426 -0.682983 0.678886" quat="0.516794 0.0253379 -0.0163804 -0.855578" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0790358 0.0350954 0.001" pos="-0.323463 -0.398439 0.760924" quat="0.142626 0.0372824 0.23118 -0.961678" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0919432 0.030882 0.001" pos="-0.0439153 -0.899716 0.675759" quat="0.365693 -0.780377 0.152192 -0.483857" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0902229 0.0340065 0.001" pos="0.252812 -0.51819 0.71787" quat="0.410498 -0.388942 -0.287178 -0.773139" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.10186 0.0345314 0.001" pos="-0.17766 -0.802038 0.744718" quat="0.292953 0.250982 -0.0767356 0.919401" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0414973 0.015 0.001" pos="0.289909 -0.482989 0.711419" quat="0.248159 -0.488264 -0.0587446 -0.834604" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0451907 0.015 0.001" pos="-0.0334353 -0.947497 0.623458" quat="0.931148 0.116763 0.0561436 -0.340849" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.097048 0.041388 0.001" pos="-0.006854 -0.929546 0.567609" quat="0.858665 0.234333 0.125298 -0.438272" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0765381 0.0290192 0.001" pos="-0.235324 -0.329744 0.806385" quat="0.103346 -0.385344 -0.0371395 -0.916215" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0686444 0.022567 0.001" pos="-0.32235 -0.580348 0.751715" quat="0.506771 0.274036 -0.470035 0.668696" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0701046 0.025975 0.001" pos="-0.369971 -0.641851 0.628908" quat="0.00761244 0.423852 -0.268852 -0.864876" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0534722 0.0234806 0.001" pos="-0.0230385 -0.948635 0.640939" quat="0.953391 -0.0399299 -0.0365609 -0.296841" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0647375 0.0208679 0.001" pos="0.331001 -0.384481 0.655842" quat="0.761279 -0.154401 -0.0368295 0.628695" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.120678 0.0474125 0.001" pos="0.113765 -0.463133 0.696522" quat="0.267057 -0.646989 -0.000375279 -0.714202" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0757017 0.0323323 0.001" pos="0.329742 -0.376612 0.646843" quat="0.775587 0.0832532 0.157905 0.605475" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0544529 0.0177874 0.001" pos="0.082533 -0.789627 0.770989" quat="0.594262 0.0909474 0.113633 -0.790992" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0814007 0.0268727 0.001" pos="-0.259923 -0.331104 0.686198" quat="0.200574 -0.0827127 -0.421685 0.880403" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.068016 0.0301993 0.001" pos="0.354663 -0.402226 0.572239" quat="0.794632 -0.199338 0.200885 0.537093" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.051376 0.0171037 0.001" pos="0.339358 -0.580542 0.604771" quat="0.818092 0.283779 0.100009 -0.490094" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0792136 0.0318644 0.001" pos="-0.0144557 -0.868532 0.72136" quat="0.944314 0.0749246 -0.308334 -0.0871026" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0876056 0.0369507 0.001" pos="0.229593 -0.954254 0.574569" quat="0.530703 0.420401 0.0361412 -0.735058" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0945386 0.0288107 0.001" pos="-0.330882 -0.645393 0.797696" quat="0.235706 -0.617187 -0.108801 -0.742755" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0507189 0.0180998 0.001" pos="0.3398 -0.80772 0.670074" quat="0.898697 0.280112 0.184289 -0.282699" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0929503 0.0344482 0.001" pos="0.29854 -0.870124 0.561775" quat="0.933633 -0.0177437 0.33772 -0.118149" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.082407 0.028995 0.001" pos="-0.244099 -0.253386 0.717737" quat="0.360371 -0.0690505 0.141489 0.919427" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.118195 0.0478013 0.001" pos="0.384745 -0.614487 0.521904" quat="0.882235 -0.210607 0.401411 -0.127179" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.117502 0.042261 0.001" pos="0.183622 -0.993278 0.605555" quat="0.527194 -0.114856 0.42271 -0.728142" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.066511 -0.297718 0.3" quat="0.975596 0 0 -0.219574" material="board"/>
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
    <body name="avocado" pos="0.043489 -0.337718 0.525178" quat="0.998232 0.0551685 0.0221325 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0215163 0.0215163 0.0245373" pos="0 0 -0.00176586" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0196612 0.0196612 0.023981" pos="0 0 0.00232223" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0243032 0.00148737 -0.00187899 0.0434575" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00148737 -0.00187899 0.0434575 0.00594946 -0.00751597 0.0626117" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00594946 -0.00751597 0.0626117 0.0133863 -0.0169109 0.081766" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0639968 -0.0624626 0.534718" xyaxes="-0.997236 0.074299 0 -0.00256664 -0.0344493 0.999403" fovy="69.4"/>
  </worldbody>
</mujoco>
