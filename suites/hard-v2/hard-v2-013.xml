<mujoco model="hard-v2-013">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.363071" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.363071 0.0803631 -0.528005 0.509087" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0803631 -0.528005 0.509087 0.177406 -0.523731 0.561713" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.177406 -0.523731 0.561713 0.248068 -0.555592 0.592534" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.177406 -0.523731 0.561713 0.236372 -0.524112 0.62685" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.177406 -0.523731 0.561713 0.235564 -0.551589 0.586168" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.0803631 -0.528005 0.509087 0.10922 -0.581585 0.587741" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.10922 -0.581585 0.587741 0.125059 -0.585084 0.652675" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.10922 -0.581585 0.587741 0.109833 -0.617969 0.647031" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="0.10922 -0.581585 0.587741 0.141176 -0.566358 0.651812" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.0803631 -0.528005 0.509087 0.130674 -0.590507 0.578344" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.130674 -0.590507 0.578344 0.153103 -0.605048 0.644783" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.130674 -0.590507 0.578344 0.152547 -0.594674 0.655685" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.130674 -0.590507 0.578344 0.141191 -0.621313 0.651674" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.012" fromto="0.01 -0.5 0.363071 0.0134119 -0.475848 0.559425" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="0.0134119 -0.475848 0.559425 0.0839452 -0.385542 0.659657" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.0839452 -0.385542 0.659657 0.0849206 -0.300096 0.700579" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.0839452 -0.385542 0.659657 0.164373 -0.346504 0.738417" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.0839452 -0.385542 0.659657 0.149322 -0.301881 0.708224" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00848528" fromto="0.0134119 -0.475848 0.559425 -0.026796 -0.408545 0.667577" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.006" fromto="-0.026796 -0.408545 0.667577 -0.0328819 -0.345517 0.721221" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.006" fromto="-0.026796 -0.408545 0.667577 -0.0145234 -0.343747 0.716074" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.363071 -0.0655139 -0.512673 0.611395" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="-0.0655139 -0.512673 0.611395 -0.229239 -0.499228 0.737881" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="-0.229239 -0.499228 0.737881 -0.329253 -0.547579 0.814556" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="-0.229239 -0.499228 0.737881 -0.371045 -0.493813 0.797901" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="-0.0655139 -0.512673 0.611395 -0.171241 -0.455474 0.739166" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.171241 -0.455474 0.739166 -0.243004 -0.3742 0.806738" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.171241 -0.455474 0.739166 -0.23806 -0.473284 0.821012" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.171241 -0.455474 0.739166 -0.257282 -0.470378 0.826439" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.012" fromto="0.01 -0.5 0.363071 -0.034928 -0.666527 0.621533" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00848528" fromto="-0.034928 -0.666527 0.621533 -0.0498277 -0.825302 0.77404" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.006" fromto="-0.0498277 -0.825302 0.77404 -0.0284158 -0.902142 0.840709" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.006" fromto="-0.0498277 -0.825302 0.77404 -0.0909147 -0.89273 0.846518" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00848528" fromto="-0.034928 -0.666527 0.621533 -0.0914168 -0.697618 0.812915" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.006" fromto="-0.0914168 -0.697618 0.812915 -0.0863299 -0.728329 0.969916" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.006" fromto="-0.0914168 -0.697618 0.812915 -0.137799 -0.762094 0.911673" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.012" fromto="0.01 -0.5 0.363071 0.0732739 -0.621092 0.532539" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00848528" fromto="0.0732739 -0.621092 0.532539 0.194535 -0.657467 0.63173" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="0.194535 -0.657467 0.63173 0.253742 -0.626629 0.705428" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.194535 -0.657467 0.63173 0.274818 -0.632005 0.723622" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="0.194535 -0.657467 0.63173 0.275022 -0.640064 0.712696" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00848528" fromto="0.0732739 -0.621092 0.532539 0.174559 -0.702432 0.573237" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.006" fromto="0.174559 -0.702432 0.573237 0.215973 -0.783818 0.601896" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.006" fromto="0.174559 -0.702432 0.573237 0.247703 -0.737031 0.559996" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.003" fromto="-0.171241 -0.455474 0.739166 0.0184953 -0.388044 0.705192" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0424988 0.0173381 0.001" pos="0.0927408 -0.62783 0.672833" quat="0.46765 -0.047424 -0.308285 -0.827052" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0801609 0.0307221 0.001" pos="0.168459 -0.50413 0.66174" quat="0.755003 0.201694 -0.00242037 0.623926" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0400821 0.015 0.001" pos="-0.0542937 -0.925722 0.828707" quat="0.790098 -0.357505 0.225984 -0.443696" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.121678 0.05 0.001" pos="0.00866639 -0.637023 0.979731" quat="0.920754 0.0663581 -0.170786 0.344442" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0738737 0.0307151 0.001" pos="0.300606 -0.54482 0.525983" quat="0.927441 0.0760061 0.365996 0.0110652" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.069028 0.0219123 0.001" pos="0.320424 -0.608781 0.653425" quat="0.915947 -0.220575 0.189455 0.276577" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0871561 0.0332543 0.001" pos="0.198501 -0.680608 0.637483" quat="0.869956 -0.040524 -0.0110553 -0.491338" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0725718 0.027718 0.001" pos="0.316147 -0.733505 0.605232" quat="0.963706 0.062233 -0.259048 0.0170936" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0979014 0.0331209 0.001" pos="-0.349133 -0.50853 0.77301" quat="0.227681 0.203437 0.209178 -0.928988" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0673878 0.0284536 0.001" pos="-0.252595 -0.308061 0.760141" quat="0.655762 0.0355215 0.448968 0.605922" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0829371 0.0256598 0.001" pos="-0.199134 -0.704278 0.958922" quat="0.420575 0.0501731 -0.523124 0.739554" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.124793 0.0460908 0.001" pos="-0.132878 -0.295033 0.768325" quat="0.215178 0.180357 -0.108708 0.9536" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0994945 0.0397787 0.001" pos="0.024312 -0.728729 0.958534" quat="0.994038 0.00525954 -0.104293 -0.0313544" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.111643 0.0411085 0.001" pos="-0.334968 -0.521925 0.760442" quat="0.196423 0.227284 -0.053787 -0.952296" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0747066 0.0304978 0.001" pos="0.233236 -0.624807 0.637945" quat="0.641067 -0.275789 -0.148777 -0.700599" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0519441 0.0211316 0.001" pos="0.310776 -0.677307 0.673986" quat="0.935148 0.186165 0.0996738 -0.28444" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0682558 0.027449 0.001" pos="0.190287 -0.617495 0.747228" quat="0.186606 0.465128 -0.079671 0.861677" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.106967 0.0397446 0.001" pos="-0.202834 -0.747785 0.973088" quat="0.0785656 -0.140619 0.177215 -0.970901" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0696643 0.0222639 0.001" pos="0.205545 -0.611408 0.756456" quat="0.374412 0.374412 -0.305879 0.791245" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0434319 0.015 0.001" pos="-0.0313331 -0.71406 0.943824" quat="0.920651 0.36633 -0.0941016 0.096694" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0575315 0.0239077 0.001" pos="0.253481 -0.68436 0.759252" quat="0.528594 -0.436846 -0.12634 -0.716793" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0867464 0.0300702 0.001" pos="0.199522 -0.836382 0.523179" quat="0.674 0.110948 0.427794 -0.591952" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.121779 0.0430153 0.001" pos="-0.277911 -0.653106 0.863626" quat="0.778404 -0.0346772 -0.28492 -0.558306" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0598913 0.0249988 0.001" pos="-0.419328 -0.509883 0.743908" quat="0.0110802 0.405173 -0.239423 -0.882263" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0415444 0.015 0.001" pos="-0.36954 -0.528712 0.753524" quat="0.309879 0.303048 -0.057709 -0.899337" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.10793 0.0408886 0.001" pos="-0.0797099 -0.83885 0.914732" quat="-0.108935 0.578243 0.249595 0.769071" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0574662 0.0241734 0.001" pos="-0.144014 -0.68106 0.942991" quat="0.253957 0.223219 0.0591443 0.939245" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0982918 0.0388724 0.001" pos="0.0255161 -0.589693 0.70429" quat="0.132669 -0.217813 -0.429762 -0.866176" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0962641 0.0411074 0.001" pos="-0.0227346 -0.907327 0.929543" quat="0.890518 -0.0282791 -0.440342 -0.110799" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0533359 0.0166042 0.001" pos="0.283401 -0.519904 0.580844" quat="0.972313 -0.0233184 0.229633 0.0364983" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.066715 0.020727 0.001" pos="-0.339923 -0.471427 0.854215" quat="0.365877 0.516654 -0.235641 0.737344" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0466268 0.015 0.001" pos="-0.0261737 -0.732612 0.982594" quat="0.974532 -0.195848 -0.0945663 -0.0546663" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0708284 0.0283397 0.001" pos="0.261283 -0.551333 0.733083" quat="0.585202 0.36017 0.230124 0.6891" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0733586 0.0282959 0.001" pos="0.306614 -0.682838 0.669032" quat="0.900107 0.348371 -0.0533666 -0.256118" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.123199 0.038106 0.001" pos="0.0162281 -0.649355 1.01833" quat="0.916525 -0.176163 -0.242091 0.265217" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0811457 0.0277884 0.001" pos="0.110571 -0.274133 0.616393" quat="0.698321 -0.384841 0.165281 0.580455" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0420144 0.0178139 0.001" pos="0.161897 -0.545192 0.641211" quat="0.925182 -0.0714055 -0.087678 0.362288" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.118501 0.0394715 0.001" pos="0.22664 -0.650865 0.833231" quat="0.324062 -0.484091 -0.399472 -0.707857" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.116686 0.05 0.001" pos="-0.0486858 -0.253838 0.633434" quat="0.605805 -0.126466 0.282038 0.733118" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0662613 0.0215816 0.001" pos="0.260453 -0.706626 0.697911" quat="0.761927 -0.401183 0.0013678 -0.508446" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0759929 0.0318045 0.001" pos="-0.19826 -0.301696 0.838689" quat="0.849193 0.157271 -0.115883 0.490621" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0704397 0.0284424 0.001" pos="-0.167459 -0.72187 0.995923" quat="-0.0141591 0.158203 0.322444 0.933167" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.12329 0.05 0.001" pos="0.21789 -0.557404 0.825201" quat="0.443743 0.311875 -0.268041 0.796228" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0823313 0.0361811 0.001" pos="-0.392923 -0.479306 0.842096" quat="0.415362 0.0199526 -0.299365 0.858753" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.114167 0.05 0.001" pos="-0.409404 -0.378769 0.834748" quat="0.574466 -0.044019 -0.320326 0.751959" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.104478 0.0333173 0.001" pos="0.119671 -0.489124 0.695707" quat="0.608722 -0.0319302 -0.365183 0.703618" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.116146 0.0439671 0.001" pos="0.0192203 -0.853353 0.944606" quat="0.832862 -0.0440155 -0.535003 0.134815" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.123736 0.05 0.001" pos="0.0391054 -0.605235 0.724646" quat="-0.0608345 -0.42859 0.381415 -0.816782" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0808507 0.0361057 0.001" pos="-0.17542 -0.697073 0.95483" quat="0.105026 0.179525 0.0686464 0.975719" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.102484 0.0359995 0.001" pos="0.303489 -0.591776 0.603632" quat="0.935741 0.0635249 0.255529 0.234644" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0713029 0.0214657 0.001" pos="-0.0960714 -0.743646 0.984471" quat="0.712359 0.481782 -0.343066 0.377804" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0738483 0.025927 0.001" pos="0.232947 -0.607102 0.652502" quat="0.663428 -0.250913 -0.331341 -0.622189" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0742336 0.0274806 0.001" pos="0.348179 -0.680402 0.708181" quat="0.923357 0.241817 0.0157128 -0.297809" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0751921 0.0315367 0.001" pos="0.302457 -0.658429 0.625147" quat="0.87058 0.44447 0.158657 -0.139159" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0590914 0.0238116 0.001" pos="-0.380851 -0.550868 0.832712" quat="0.573205 -0.0700064 -0.396811 -0.713495" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.124631 0.05 0.001" pos="-0.0128025 -0.249751 0.619696" quat="0.579883 -0.427154 -0.00148796 0.693738" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.119141 0.05 0.001" pos="0.0858974 -0.850316 0.839458" quat="0.839875 0.520473 -0.12346 0.0920643" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0869601 0.0357541 0.001" pos="-0.00678479 -0.259774 0.719555" quat="0.189145 0.120465 0.123662 0.966654" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0740263 0.0308164 0.001" pos="0.193935 -0.605851 0.649547" quat="0.979067 -0.123535 -0.156579 -0.0406145" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0474777 0.0202256 0.001" pos="0.290135 -0.673778 0.724298" quat="0.881204 -0.121344 -0.110321 -0.443379" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.120022 0.0420758 0.001" pos="0.0546437 -0.682264 0.685171" quat="0.38081 -0.0923596 -0.325198 -0.860639" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0655329 0.0260308 0.001" pos="0.28823 -0.779933 0.633398" quat="0.693864 0.689937 -0.141314 0.150233" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0821979 0.0252685 0.001" pos="-0.287686 -0.410423 0.75106" quat="0.259306 -0.185311 -0.122962 0.939841" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0452169 0.015 0.001" pos="0.102102 -0.665024 0.64772" quat="0.424491 0.0567873 -0.172471 -0.887038" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0747741 0.0236801 0.001" pos="-0.056723 -0.942675 0.766711" quat="0.615382 0.142824 0.209341 -0.74638" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0624511 0.0265171 0.001" pos="0.180973 -0.637141 0.650029" quat="0.931541 0.0262222 -0.0248145 -0.36184" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0664699 0.0248296 0.001" pos="0.283738 -0.687104 0.579164" quat="0.930952 -0.294689 -0.134517 0.1685" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.112213 0.0476856 0.001" pos="0.262394 -0.548589 0.632411" quat="0.969125 0.126014 -0.000276014 0.211939" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0555518 0.017321 0.001" pos="0.242413 -0.461195 0.598247" quat="0.814554 -0.255076 -0.158462 0.496313" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0909862 0.0306003 0.001" pos="-0.214095 -0.407449 0.896581" quat="0.685032 0.344625 -0.272901 0.580938" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0571599 0.0235089 0.001" pos="0.107081 -0.642878 0.681193" quat="0.41543 -0.146662 -0.193699 -0.876578" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0726199 0.0316119 0.001" pos="0.270952 -0.546506 0.742393" quat="0.689654 0.0481373 -0.105419 0.714805" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.117436 0.0355341 0.001" pos="-0.157588 -0.80122 0.890994" quat="0.0226026 0.411262 0.483848 0.772169" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0563481 0.0216893 0.001" pos="0.243884 -0.576374 0.652427" quat="0.739813 -0.110477 -0.580216 -0.322214" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.10984 0.0362734 0.001" pos="0.0321179 -0.762018 0.99041" quat="0.95317 0.256646 -0.115835 -0.110371" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0876794 0.0310069 0.001" pos="-0.089933 -0.980881 0.818613" quat="0.438533 -0.0961324 0.411351 -0.793245" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0787872 0.0310231 0.001" pos="0.35231 -0.684959 0.684287" quat="0.8442 0.446504 0.0230121 -0.295686" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0717925 0.0313345 0.001" pos="-0.257055 -0.551966 0.856043" quat="0.642192 -0.298156 0.0610701 -0.703536" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.111581 0.0355939 0.001" pos="0.179022 -0.62857 0.789588" quat="-0.0186043 0.532288 0.151164 0.83275" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.106984 0.0471514 0.001" pos="0.24768 -0.411831 0.59658" quat="0.759155 -0.342764 -0.269365 0.483362" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.120207 0.0424725 0.001" pos="-0.184334 -0.269561 0.765104" quat="0.800065 -0.0389637 0.074846 0.593949" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0552977 0.0211085 0.001" pos="0.270966 -0.553787 0.530289" quat="0.911611 -0.00467067 0.405525 -0.0670276" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0853242 0.0324237 0.001" pos="0.203326 -0.609403 0.789224" quat="0.262878 0.432967 -0.286127 0.813367" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0456733 0.0189066 0.001" pos="0.0752289 -0.565037 0.678621" quat="0.216529 0.225344 -0.172587 0.934103" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.115064 0.0471659 0.001" pos="-0.35105 -0.492915 0.762365" quat="0.0633944 0.221927 -0.0778436 -0.969881" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0855077 0.0376919 0.001" pos="-0.0172052 -0.356871 0.815686" quat="0.326448 -0.616515 -0.249696 -0.67156" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.05336 0.0227916 0.001" pos="0.0653488 -0.588438 0.685203" quat="0.113114 -0.228717 -0.338821 -0.905591" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0600807 0.0232498 0.001" pos="-0.330713 -0.618836 0.799807" quat="0.656942 0.14397 -0.056523 -0.737906" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0984517 0.0308876 0.001" pos="-0.0346302 -0.876972 0.935159" quat="0.843611 0.0393474 -0.534053 0.0394862" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0579539 0.0253464 0.001" pos="-0.142077 -0.909208 0.801841" quat="0.230931 0.201196 0.0748557 -0.948993" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0755001 0.0237114 0.001" pos="-0.349309 -0.554757 0.840712" quat="0.443376 -0.39644 -0.0718042 -0.800685" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.123682 0.05 0.001" pos="-0.327932 -0.558308 0.763949" quat="0.361946 0.145988 0.12016 -0.912822" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0564208 0.0222078 0.001" pos="-0.0955578 -0.818562 0.922987" quat="0.781526 -0.430047 0.135857 -0.431068" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0430121 0.015 0.001" pos="0.200209 -0.626336 0.651539" quat="0.943618 -0.165915 0.0603297 -0.280033" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0988045 0.0306819 0.001" pos="-0.165067 -0.831612 0.894046" quat="0.066596 0.364274 0.41848 0.829304" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0939283 0.0344561 0.001" pos="0.0303315 -0.551339 0.682474" quat="0.0982173 0.287694 0.199466 0.931557" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0870505 0.0366764 0.001" pos="0.111086 -0.551648 0.7199" quat="0.587614 0.0849253 -0.474998 0.649518" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0989076 0.0425273 0.001" pos="-0.0621472 -0.818923 0.873067" quat="0.742818 -0.26231 0.18051 -0.588923" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0974969 0.0363361 0.001" pos="0.175243 -0.681557 0.641147" quat="0.84923 0.155699 -0.136777 -0.485653" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0658958 0.0275488 0.001" pos="-0.053088 -0.876488 0.909163" quat="0.795121 -0.245101 -0.540228 -0.125942" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0782551 0.0299005 0.001" pos="0.0479543 -0.681656 0.625944" quat="0.401684 0.0855713 -0.019766 -0.911557" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.103464 0.0439906 0.001" pos="0.215298 -0.533381 0.656211" quat="0.917681 0.0265331 -0.240144 0.315418" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0917256 0.0347914 0.001" pos="-0.0438517 -0.265789 0.655254" quat="0.544412 -0.385068 -0.0230541 0.744854" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0508995 0.0174351 0.001" pos="0.121716 -0.540232 0.666116" quat="0.336108 0.438704 0.342316 0.759862" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0501616 0.0189978 0.001" pos="0.0974095 -0.558158 0.650343" quat="0.255731 0.308547 0.101798 0.910515" material="leaf"/>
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
    <body name="avocado" pos="0.00537901 -0.389977 0.605566" quat="0.998568 0.0529194 0.00785611 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0224623 0.0224623 0.0255719" pos="0 0 -0.00514501" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0176305 0.0176305 0.0239509" pos="0 0 0.00676604" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.028717 0.00128369 0.00138472 0.0521638" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00128369 0.00138472 0.0521638 0.00513475 0.00553887 0.0756107" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00513475 0.00553887 0.0756107 0.0115532 0.0124625 0.0990576" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0297252 -0.124224 0.636059" xyaxes="-0.988616 0.150463 0 -0.0201238 -0.132224 0.991016" fovy="69.4"/>
  </worldbody>
</mujoco>
