<mujoco model="hard-v1-075">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.267383" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.267383 0.0172524 -0.60246 0.45565" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0172524 -0.60246 0.45565 -0.0375796 -0.709482 0.513047" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0375796 -0.709482 0.513047 -0.0496023 -0.75565 0.57963" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0375796 -0.709482 0.513047 -0.024938 -0.781687 0.562162" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.0172524 -0.60246 0.45565 0.0182694 -0.732273 0.488593" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="0.0182694 -0.732273 0.488593 -0.0266155 -0.80691 0.525848" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.0182694 -0.732273 0.488593 0.046991 -0.811557 0.493027" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.0182694 -0.732273 0.488593 0.0603765 -0.818719 0.484281" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0172524 -0.60246 0.45565 0.0202492 -0.626884 0.586515" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.0202492 -0.626884 0.586515 0.0671038 -0.644413 0.674866" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.0202492 -0.626884 0.586515 0.0637003 -0.66924 0.662712" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.267383 0.0999164 -0.529379 0.489773" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="0.0999164 -0.529379 0.489773 0.25983 -0.516991 0.596151" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.25983 -0.516991 0.596151 0.375465 -0.469232 0.613373" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.25983 -0.516991 0.596151 0.350948 -0.453068 0.677986" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="0.0999164 -0.529379 0.489773 0.189697 -0.580893 0.61413" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.189697 -0.580893 0.61413 0.293858 -0.566543 0.684921" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.189697 -0.580893 0.61413 0.228624 -0.642237 0.70864" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="0.0999164 -0.529379 0.489773 0.241426 -0.550996 0.600711" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.241426 -0.550996 0.600711 0.344906 -0.516628 0.680825" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.241426 -0.550996 0.600711 0.329 -0.589385 0.663286" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.241426 -0.550996 0.600711 0.331915 -0.518052 0.672505" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.012" fromto="0.01 -0.5 0.267383 0.0271371 -0.454295 0.435132" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00848528" fromto="0.0271371 -0.454295 0.435132 0.000572991 -0.422663 0.549377" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="0.000572991 -0.422663 0.549377 -0.0182608 -0.419072 0.63678" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="0.000572991 -0.422663 0.549377 -0.0341278 -0.425159 0.634569" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00848528" fromto="0.0271371 -0.454295 0.435132 0.0666296 -0.45368 0.535569" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.0666296 -0.45368 0.535569 0.0841594 -0.46358 0.613162" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.0666296 -0.45368 0.535569 0.106258 -0.460182 0.604325" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.0666296 -0.45368 0.535569 0.0514099 -0.441977 0.611805" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.012" fromto="0.01 -0.5 0.267383 -0.0823918 -0.447696 0.448577" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00848528" fromto="-0.0823918 -0.447696 0.448577 -0.174399 -0.354024 0.494772" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.174399 -0.354024 0.494772 -0.258872 -0.31741 0.498587" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.174399 -0.354024 0.494772 -0.194514 -0.279044 0.554785" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="-0.174399 -0.354024 0.494772 -0.220343 -0.274073 0.494752" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00848528" fromto="-0.0823918 -0.447696 0.448577 -0.0865156 -0.345082 0.533194" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="-0.0865156 -0.345082 0.533194 -0.083083 -0.314625 0.61636" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.0865156 -0.345082 0.533194 -0.0974732 -0.265071 0.549728" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="-0.0865156 -0.345082 0.533194 -0.0720883 -0.253533 0.550048" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.012" fromto="0.01 -0.5 0.267383 -0.0950261 -0.575314 0.503885" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00848528" fromto="-0.0950261 -0.575314 0.503885 -0.249736 -0.602394 0.614023" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.006" fromto="-0.249736 -0.602394 0.614023 -0.393784 -0.579302 0.660267" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.006" fromto="-0.249736 -0.602394 0.614023 -0.326267 -0.569676 0.727829" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00848528" fromto="-0.0950261 -0.575314 0.503885 -0.199704 -0.511383 0.667701" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="-0.199704 -0.511383 0.667701 -0.28023 -0.433907 0.727642" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="-0.199704 -0.511383 0.667701 -0.317721 -0.482047 0.754316" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00489898" fromto="-0.199704 -0.511383 0.667701 -0.242462 -0.511513 0.783602" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.003" fromto="0.01 -0.5 0.267383 0.0391874 -0.374795 0.693324" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0632669 0.0259368 0.001" pos="-0.303097 -0.481711 0.745872" quat="0.172561 -0.0989913 -0.288226 0.936669" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0774581 0.0294514 0.001" pos="0.353438 -0.545981 0.580013" quat="0.942218 -0.192589 0.223544 0.158628" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.116541 0.0481635 0.001" pos="-0.479595 -0.659239 0.600689" quat="0.390635 0.145697 0.25425 -0.872659" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.101178 0.0383923 0.001" pos="-0.142901 -0.461387 0.617677" quat="0.16324 0.056379 0.0754294 -0.982082" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.110841 0.0434755 0.001" pos="-0.30509 -0.368091 0.728614" quat="0.623829 -0.106979 -0.142763 0.760928" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0948011 0.035823 0.001" pos="0.149268 -0.653559 0.783679" quat="0.0654969 -0.366539 -0.0251224 -0.927754" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0561933 0.0191395 0.001" pos="-0.385839 -0.638164 0.678377" quat="0.424951 -0.24911 -0.025944 -0.869878" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0607525 0.024893 0.001" pos="-0.343237 -0.428431 0.713138" quat="0.48594 -0.0845476 0.282831 0.82263" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0863367 0.0338402 0.001" pos="-0.134843 -0.214804 0.470067" quat="0.259681 -0.49818 -0.068092 0.824467" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.080214 0.0320962 0.001" pos="-0.281902 -0.365694 0.43095" quat="0.289745 0.310725 0.267426 -0.864859" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.105355 0.0398378 0.001" pos="-0.378788 -0.504708 0.659043" quat="0.129946 0.271209 0.238208 -0.92348" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.123864 0.05 0.001" pos="-0.456249 -0.691717 0.63959" quat="0.432487 -0.0759769 0.262049 -0.859368" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0911708 0.0307027 0.001" pos="-0.0770569 -0.200603 0.641951" quat="0.464529 0.510699 -0.154743 0.706721" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.115659 0.0434354 0.001" pos="-0.444842 -0.634167 0.765054" quat="0.344954 -0.417047 -0.18039 -0.821303" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.064858 0.0217921 0.001" pos="-0.077548 -0.398183 0.609202" quat="0.630766 -0.388628 -0.0641268 -0.668573" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0982141 0.0326748 0.001" pos="-0.282394 -0.23609 0.571571" quat="0.402632 0.195462 -0.474671 0.757872" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0837465 0.0314746 0.001" pos="0.413406 -0.587743 0.681946" quat="0.897063 0.205255 -0.0932869 -0.380061" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.069408 0.0280888 0.001" pos="0.388024 -0.61747 0.60988" quat="0.825372 0.410363 0.226967 -0.314405" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0526045 0.0162886 0.001" pos="-0.326805 -0.622186 0.769386" quat="0.678973 -0.165544 -0.312499 -0.643378" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0777568 0.0278367 0.001" pos="0.0123438 -0.79881 0.592035" quat="0.678359 -0.348719 -0.438465 -0.475365" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.117949 0.05 0.001" pos="0.379884 -0.395858 0.69981" quat="0.804893 0.023714 -0.415808 0.422716" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.112007 0.0360116 0.001" pos="-0.158817 -0.204629 0.456376" quat="0.232917 -0.451942 -0.0848701 0.85691" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.103774 0.0366126 0.001" pos="0.393903 -0.373752 0.673324" quat="0.780137 0.0155138 -0.318761 0.538087" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0500192 0.0178227 0.001" pos="0.0719823 -0.525993 0.618484" quat="0.559115 -0.322 0.261546 -0.717844" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0415688 0.0165249 0.001" pos="-0.330582 -0.456793 0.739515" quat="0.182645 -0.146934 0.192074 -0.952974" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.110795 0.0460271 0.001" pos="-0.253137 -0.219031 0.542089" quat="0.617276 0.0401955 -0.241687 0.747625" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.122048 0.0396905 0.001" pos="0.305634 -0.711873 0.634591" quat="0.727614 -0.0559452 0.0804007 -0.678958" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0889193 0.0335774 0.001" pos="-0.451976 -0.543539 0.581947" quat="0.29125 -0.367681 0.211278 0.857523" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0479818 0.015959 0.001" pos="-0.0752682 -0.378466 0.63269" quat="0.311156 0.258825 0.568253 0.716435" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0590167 0.0201147 0.001" pos="-0.0553796 -0.78446 0.629317" quat="-0.100248 -0.533645 0.193601 -0.817124" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0488731 0.0198728 0.001" pos="0.120103 -0.689605 0.640718" quat="0.916609 0.318358 0.113709 -0.213417" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0936611 0.0307073 0.001" pos="0.0573643 -0.778367 0.633032" quat="0.93555 0.0588051 -0.346177 0.0380859" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.105034 0.0372768 0.001" pos="0.438537 -0.581177 0.646558" quat="0.934369 0.172994 0.0866398 -0.299201" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0750367 0.0288029 0.001" pos="0.364219 -0.515676 0.64356" quat="0.852648 0.383837 0.12756 0.33074" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0875116 0.037646 0.001" pos="-0.369554 -0.564566 0.746266" quat="0.409129 0.124552 -0.280912 -0.859179" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0836017 0.026741 0.001" pos="-0.13172 -0.208356 0.49419" quat="0.453167 0.0652963 0.677101 0.576116" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.108117 0.04275 0.001" pos="0.0523564 -0.361024 0.682736" quat="0.882833 0.176771 -0.265381 0.344862" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.117362 0.05 0.001" pos="-0.369951 -0.470944 0.659096" quat="0.465208 -0.169874 -0.0454365 0.867559" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.108176 0.0425741 0.001" pos="0.385435 -0.619403 0.693175" quat="0.886193 0.0127239 -0.162015 -0.433879" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0542066 0.0189673 0.001" pos="0.330229 -0.490808 0.743335" quat="0.48118 0.40303 -0.360759 0.689844" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0804822 0.0321093 0.001" pos="0.0544515 -0.533779 0.618186" quat="0.497864 -0.280582 -0.0246362 -0.820243" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0688759 0.0303346 0.001" pos="-0.00718001 -0.848092 0.519344" quat="0.352323 -0.34159 0.314589 -0.812539" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0452929 0.0175765 0.001" pos="-0.0693299 -0.808467 0.558266" quat="0.576554 0.0631415 0.221428 -0.783944" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0538282 0.0235034 0.001" pos="0.145529 -0.477934 0.589349" quat="0.931859 0.33991 -0.0392777 -0.120657" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.112349 0.0414083 0.001" pos="0.115912 -0.760385 0.660453" quat="0.826401 -0.117582 0.1328 -0.534415" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.110969 0.0498579 0.001" pos="0.33083 -0.583488 0.676725" quat="0.989847 -0.061995 -0.0699487 0.107083" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0679647 0.02978 0.001" pos="0.350295 -0.573071 0.605022" quat="0.958671 0.00298109 0.168376 -0.229327" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0467945 0.016358 0.001" pos="0.350963 -0.450164 0.560781" quat="0.764445 -0.251596 0.326018 0.49602" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.119329 0.0455463 0.001" pos="0.0207389 -0.695117 0.668029" quat="0.857648 0.121026 -0.420553 0.27005" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0982032 0.0323493 0.001" pos="0.373385 -0.547169 0.569487" quat="0.8114 0.514283 0.270265 -0.0640334" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0526476 0.0206411 0.001" pos="-0.208296 -0.451981 0.766675" quat="0.768737 0.20668 -0.0956841 0.597638" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0929813 0.0305881 0.001" pos="-0.154744 -0.18716 0.531776" quat="0.332812 -0.0845371 0.0134372 0.9391" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0784332 0.0349227 0.001" pos="0.0637954 -0.849514 0.409333" quat="0.659576 0.393619 0.3651 -0.526047" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.120484 0.0423181 0.001" pos="-0.168308 -0.263744 0.636911" quat="0.403728 0.223103 -0.481637 0.745154" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.101027 0.0375191 0.001" pos="0.0859667 -0.795342 0.582618" quat="0.989527 0.0536847 -0.109449 -0.077302" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.113983 0.034847 0.001" pos="0.0153188 -0.449333 0.688046" quat="0.26457 0.334133 -0.491999 0.759141" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0548687 0.0223434 0.001" pos="-0.316115 -0.45687 0.783019" quat="0.239591 -0.431036 -0.0991638 -0.864274" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0704759 0.03094 0.001" pos="0.163468 -0.499883 0.558899" quat="0.949356 -0.130359 0.159658 -0.237149" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.119757 0.05 0.001" pos="-0.324787 -0.341961 0.639778" quat="0.552699 -0.170884 0.364192 0.729854" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0407266 0.016249 0.001" pos="0.353539 -0.582704 0.615751" quat="0.939129 0.141959 0.305543 -0.0672801" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0989468 0.0394432 0.001" pos="-0.246613 -0.377503 0.820539" quat="0.79874 0.0921635 -0.469164 0.365248" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0707446 0.0225282 0.001" pos="-0.061056 -0.213998 0.491268" quat="0.833842 -0.130637 0.344413 0.411122" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0505517 0.0195193 0.001" pos="0.308952 -0.619791 0.717165" quat="0.797511 -0.0479864 -0.296684 -0.523118" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0771173 0.0267505 0.001" pos="0.157755 -0.497561 0.568871" quat="0.884516 -0.411625 0.100676 -0.195093" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0436719 0.0190751 0.001" pos="0.323916 -0.467289 0.647481" quat="0.821816 -0.00543138 -0.467248 0.325989" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0660088 0.020965 0.001" pos="0.0908208 -0.384789 0.608588" quat="0.766087 0.00397329 -0.224592 0.602207" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0866274 0.0382126 0.001" pos="0.34537 -0.35261 0.66366" quat="0.684109 -0.0674849 0.0314546 0.725569" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.060403 0.0217187 0.001" pos="-0.0316443 -0.268186 0.553709" quat="0.917402 0.22734 -0.0190371 0.326081" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0571291 0.0224622 0.001" pos="-0.267981 -0.307659 0.506996" quat="0.0340876 0.090857 0.138997 0.985527" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.102817 0.0434984 0.001" pos="-0.388123 -0.61812 0.547812" quat="0.00254931 0.420933 -0.253998 -0.870801" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.107859 0.034686 0.001" pos="-0.363685 -0.497107 0.769758" quat="0.0633594 -0.051391 0.083622 0.993153" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0518638 0.0195958 0.001" pos="-0.139596 -0.338373 0.637639" quat="0.109032 -0.261083 0.198117 -0.938455" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.107242 0.043064 0.001" pos="0.372481 -0.660275 0.581101" quat="0.867413 -0.074352 0.351114 -0.344654" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0921252 0.036487 0.001" pos="-0.107164 -0.839145 0.54512" quat="0.47798 0.0535691 0.242559 -0.842514" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.054388 0.0223316 0.001" pos="-0.365734 -0.611078 0.687882" quat="0.209768 0.130464 -0.297257 -0.922288" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0959551 0.0317455 0.001" pos="0.415329 -0.528513 0.644556" quat="0.966821 0.0845342 -0.00623556 -0.24098" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.048123 0.0214631 0.001" pos="-0.117194 -0.238548 0.498079" quat="0.260771 -0.519695 -0.0780964 0.809825" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0741787 0.0277993 0.001" pos="-0.385521 -0.504933 0.682266" quat="0.592703 -0.118151 -0.43874 0.66502" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.065545 0.0252592 0.001" pos="0.164465 -0.469748 0.613822" quat="0.994673 0.0956069 -0.00774937 -0.0377483" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0432538 0.0170503 0.001" pos="-0.270737 -0.575973 0.742247" quat="0.885068 -0.0152564 -0.464582 0.0241777" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0663154 0.0257387 0.001" pos="-0.427322 -0.623181 0.717807" quat="0.487625 -0.198465 -0.440549 -0.727151" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0408835 0.015 0.001" pos="-0.318738 -0.549185 0.606641" quat="0.530087 -0.112949 0.199656 0.816326" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.059486 0.0217104 0.001" pos="-0.232948 -0.260235 0.501577" quat="0.649609 0.0165127 -0.0290864 0.759532" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0491165 0.0164909 0.001" pos="-0.430389 -0.592462 0.61129" quat="0.0972728 0.410855 -0.0210552 -0.906252" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0629027 0.0233481 0.001" pos="0.244729 -0.702364 0.666267" quat="0.755189 0.264197 0.0324346 -0.599031" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.094095 0.039947 0.001" pos="-0.0249481 -0.861711 0.490821" quat="0.703009 0.101554 0.351696 -0.609733" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.118991 0.0472177 0.001" pos="-0.0353868 -0.916949 0.500769" quat="0.425699 -0.106673 0.153972 -0.885265" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0948158 0.0319826 0.001" pos="0.425333 -0.487567 0.696482" quat="0.897939 -0.0441821 -0.431102 -0.0768351" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.11192 0.0448129 0.001" pos="-0.251703 -0.675953 0.740735" quat="0.757123 0.0771087 -0.52709 -0.378147" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0900034 0.0385962 0.001" pos="-0.319036 -0.347593 0.420036" quat="0.301004 0.325532 0.345727 -0.826982" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0754201 0.0271402 0.001" pos="0.0100486 -0.49876 0.647075" quat="0.818764 0.117888 -0.329898 -0.454857" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0822205 0.0357757 0.001" pos="0.370855 -0.662943 0.61544" quat="0.835798 0.12922 0.219194 -0.486516" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0706106 0.0255472 0.001" pos="0.43997 -0.522248 0.620207" quat="0.878 0.35459 -0.161194 -0.278207" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.106954 0.0341242 0.001" pos="0.351632 -0.494742 0.78699" quat="0.731713 -0.0114528 -0.647619 -0.212262" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0634108 0.0272893 0.001" pos="-0.280747 -0.297836 0.471508" quat="-0.0486291 -0.142147 -0.376174 0.914288" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0853906 0.0366817 0.001" pos="0.17873 -0.499246 0.552183" quat="0.961349 0.111816 0.106946 -0.227745" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.113731 0.0365057 0.001" pos="-0.454655 -0.659275 0.740709" quat="0.326703 -0.396031 0.0794409 -0.854467" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0902774 0.0342516 0.001" pos="-0.390591 -0.553564 0.734164" quat="0.321933 0.190308 -0.260855 -0.889998" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0417269 0.015 0.001" pos="-0.270305 -0.454728 0.679465" quat="0.466023 -0.220446 -0.0166069 0.856709" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.111813 0.0489064 0.001" pos="0.267218 -0.495767 0.775335" quat="0.681829 0.0624084 -0.552967 0.474807" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0777466 0.0293681 0.001" pos="-0.100485 -0.395306 0.606024" quat="0.135676 -0.0193043 -0.213506 0.967282" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0626319 0.0251068 0.001" pos="0.304533 -0.627916 0.640398" quat="0.904763 0.107774 0.0722137 -0.405678" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.120219 0.0436115 0.001" pos="0.332953 -0.717119 0.637186" quat="0.606141 0.43889 -0.316426 -0.582961" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.115233 0.05 0.001" pos="-0.350547 -0.323319 0.590898" quat="0.0918945 -0.373616 -0.16275 -0.908559" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0654706 0.0205243 0.001" pos="0.35297 -0.442281 0.655446" quat="0.743303 -0.279866 -0.0839768 0.601767" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.110783 0.0454431 0.001" pos="-0.360826 -0.490364 0.709336" quat="0.597873 0.119542 -0.320516 0.724932" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0583365 0.0240431 0.001" pos="0.365165 -0.389238 0.646469" quat="0.776046 0.0777119 0.317747 0.539212" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.118088 0.05 0.001" pos="-0.333482 -0.362352 0.402895" quat="0.204411 0.381294 0.075785 -0.898381" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0780018 0.0324871 0.001" pos="0.369325 -0.39033 0.637456" quat="0.704249 0.291271 0.0587556 0.644781" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0423084 0.0152015 0.001" pos="-0.0271579 -0.257732 0.524771" quat="0.93135 -0.244847 0.130436 0.235847" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0647905 0.0259328 0.001" pos="0.37722 -0.579593 0.672848" quat="0.908901 0.107228 -0.0954291 -0.391528" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0902285 0.0386061 0.001" pos="-0.318757 -0.365249 0.657823" quat="0.473592 -0.304377 0.182421 0.806094" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.102169 0.0369004 0.001" pos="-0.108674 -0.778087 0.592605" quat="0.187979 0.283764 -0.345055 0.874688" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0691954 0.0263376 0.001" pos="0.357801 -0.540176 0.666513" quat="0.899863 -0.172398 -0.151415 -0.370944" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0613954 0.0221583 0.001" pos="-0.0166458 -0.827417 0.485701" quat="0.41855 0.106551 -0.149847 -0.889387" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0476879 0.0195493 0.001" pos="0.310918 -0.551205 0.578021" quat="0.660612 0.670161 -0.103077 -0.322261" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0835214 0.0357965 0.001" pos="0.127153 -0.717836 0.651985" quat="0.823316 -0.36955 0.269695 -0.335928" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0422881 0.0157417 0.001" pos="0.317822 -0.616279 0.699954" quat="0.829176 0.151316 -0.246567 -0.478304" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0799571 0.0305554 0.001" pos="-0.41341 -0.659432 0.636647" quat="0.406088 0.162693 -0.206639 -0.875171" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0400108 0.0170397 0.001" pos="-0.354514 -0.569742 0.692172" quat="0.277904 0.530858 -0.101683 0.794116" material="leaf"/>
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
    <body name="avocado" pos="0.0201796 -0.375804 0.577677" quat="0.994962 -0.00486938 0.100139 0">
      <geom name="avocado_body" type="ellipsoid" size="0.01922 0.01922 0.0233053" pos="0 0 -0.00769816" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0130911 0.0130911 0.0208799" pos="0 0 0.0101236" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0290035 -0.00049103 -1.44801e-05 0.0583756" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00049103 -1.44801e-05 0.0583756 -0.00196412 -5.79204e-05 0.0877477" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00196412 -5.79204e-05 0.0877477 -0.00441927 -0.000130321 0.11712" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0115826 0.00744764 0.582637" xyaxes="-0.999749 -0.0224262 0 0.00029013 -0.0129339 0.999916" fovy="69.4"/>
  </worldbody>
</mujoco>
