<mujoco model="hard-v2-192">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.319759" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.319759 -0.145193 -0.561278 0.537735" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.145193 -0.561278 0.537735 -0.187381 -0.609728 0.735651" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.187381 -0.609728 0.735651 -0.273969 -0.646008 0.856447" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.187381 -0.609728 0.735651 -0.192761 -0.573868 0.881893" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.145193 -0.561278 0.537735 -0.248793 -0.654282 0.626897" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="-0.248793 -0.654282 0.626897 -0.310832 -0.734512 0.661764" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.248793 -0.654282 0.626897 -0.317083 -0.671705 0.71244" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.248793 -0.654282 0.626897 -0.293073 -0.707628 0.715722" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.145193 -0.561278 0.537735 -0.175154 -0.623906 0.690478" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.175154 -0.623906 0.690478 -0.240597 -0.670409 0.752382" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.175154 -0.623906 0.690478 -0.247413 -0.615429 0.784863" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.319759 -0.024511 -0.612079 0.481387" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="-0.024511 -0.612079 0.481387 -0.0144233 -0.659098 0.601033" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="-0.0144233 -0.659098 0.601033 -0.0260528 -0.660851 0.685514" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="-0.0144233 -0.659098 0.601033 -0.0199204 -0.657481 0.693419" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00848528" fromto="-0.024511 -0.612079 0.481387 -0.02611 -0.666694 0.595813" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.02611 -0.666694 0.595813 -0.0483567 -0.741778 0.649259" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.02611 -0.666694 0.595813 0.0105537 -0.707121 0.672552" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.02611 -0.666694 0.595813 -0.057613 -0.685704 0.685067" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.319759 0.124296 -0.601372 0.512844" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="0.124296 -0.601372 0.512844 0.181363 -0.689783 0.65875" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.181363 -0.689783 0.65875 0.27993 -0.738474 0.744298" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.181363 -0.689783 0.65875 0.176931 -0.766309 0.754821" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.181363 -0.689783 0.65875 0.21719 -0.693955 0.795962" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="0.124296 -0.601372 0.512844 0.18838 -0.638909 0.682103" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="0.18838 -0.638909 0.682103 0.286848 -0.650927 0.775199" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="0.18838 -0.638909 0.682103 0.215242 -0.63366 0.79265" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.012" fromto="0.01 -0.5 0.319759 0.103512 -0.476086 0.50193" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.103512 -0.476086 0.50193 0.117216 -0.443145 0.631652" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.117216 -0.443145 0.631652 0.148498 -0.438873 0.707245" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.117216 -0.443145 0.631652 0.151994 -0.438925 0.715303" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.117216 -0.443145 0.631652 0.162065 -0.395859 0.709399" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="0.103512 -0.476086 0.50193 0.220768 -0.486591 0.606487" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.220768 -0.486591 0.606487 0.286947 -0.445081 0.670364" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.220768 -0.486591 0.606487 0.2674 -0.472224 0.691021" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="0.103512 -0.476086 0.50193 0.217181 -0.486082 0.567295" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="0.217181 -0.486082 0.567295 0.288835 -0.530331 0.605194" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="0.217181 -0.486082 0.567295 0.273971 -0.510707 0.648663" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.012" fromto="0.01 -0.5 0.319759 -0.022573 -0.459249 0.471721" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00848528" fromto="-0.022573 -0.459249 0.471721 0.0159005 -0.426002 0.561799" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.006" fromto="0.0159005 -0.426002 0.561799 0.0134159 -0.358791 0.606009" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.006" fromto="0.0159005 -0.426002 0.561799 0.01179 -0.392202 0.630652" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00848528" fromto="-0.022573 -0.459249 0.471721 -0.0388445 -0.478631 0.592052" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="-0.0388445 -0.478631 0.592052 -0.0466635 -0.512368 0.658559" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="-0.0388445 -0.478631 0.592052 -0.0585289 -0.521778 0.677897" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="-0.0388445 -0.478631 0.592052 -0.0640947 -0.440394 0.654275" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.003" fromto="-0.0640947 -0.440394 0.654275 -0.00976192 -0.387581 0.648036" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0444862 0.0186053 0.001" pos="0.018917 -0.614903 0.695563" quat="0.90289 0.0650501 -0.120878 0.407365" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.100336 0.0362394 0.001" pos="0.194753 -0.689356 0.826589" quat="0.696749 0.293332 -0.411289 0.509253" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0456379 0.0161776 0.001" pos="-0.32845 -0.730972 0.713578" quat="0.503634 0.384386 -0.488598 -0.599894" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.124312 0.0414871 0.001" pos="-0.354789 -0.537695 0.742017" quat="0.302005 -0.153019 0.0327158 0.940376" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0587865 0.0206013 0.001" pos="-0.26852 -0.629044 0.80673" quat="0.255735 0.49536 0.143724 0.817656" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.107324 0.0393814 0.001" pos="-0.28229 -0.827116 0.691854" quat="0.719082 0.164314 -0.0185611 -0.674965" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0882036 0.0356354 0.001" pos="0.0393277 -0.544765 0.656445" quat="0.847732 0.446038 -0.245928 -0.148051" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.090188 0.0328596 0.001" pos="-0.381618 -0.751777 0.68001" quat="0.267731 0.0862181 0.345769 -0.89517" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.109771 0.0462789 0.001" pos="0.398325 -0.476462 0.627887" quat="0.738396 0.64405 0.0421535 -0.195433" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0477283 0.015 0.001" pos="0.264215 -0.738882 0.803066" quat="0.0505201 -0.6296 -0.0379763 -0.774344" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.115587 0.0396637 0.001" pos="0.217853 -0.55071 0.730117" quat="0.86727 -0.00303388 -0.0636788 -0.493739" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0732114 0.030147 0.001" pos="0.165943 -0.44914 0.777351" quat="0.684835 -0.255613 -0.382863 -0.564871" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.111661 0.0359849 0.001" pos="0.116781 -0.280243 0.703117" quat="0.578994 -0.03595 -0.0534155 0.812786" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0630906 0.0198003 0.001" pos="-0.112069 -0.724181 0.680578" quat="-0.167927 0.205315 0.718126 0.643382" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0499332 0.0205244 0.001" pos="0.300191 -0.456052 0.668819" quat="0.720095 0.445463 0.0798492 0.525975" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0623803 0.0223055 0.001" pos="0.0410454 -0.698051 0.672285" quat="0.884006 0.340296 -0.268764 -0.174634" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0565419 0.0202914 0.001" pos="-0.309586 -0.622518 0.75313" quat="-0.0244286 0.194254 -0.353652 -0.914658" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.119008 0.05 0.001" pos="0.318949 -0.620369 0.596568" quat="0.846084 -0.0769742 0.18334 -0.494574" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0998164 0.0407936 0.001" pos="-0.152856 -0.762822 0.619575" quat="0.133522 0.109689 -0.107356 -0.979089" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.101709 0.0411848 0.001" pos="0.0613173 -0.456227 0.782871" quat="0.0791993 -0.346744 0.000943278 -0.93461" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.103018 0.0350934 0.001" pos="-0.360508 -0.618141 0.720363" quat="0.190134 0.305515 0.374743 0.854446" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.120712 0.0399241 0.001" pos="-0.351641 -0.595302 0.768752" quat="0.293502 -0.0185696 -0.27752 0.914601" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0955666 0.0357238 0.001" pos="0.361275 -0.524885 0.673515" quat="0.840622 -0.481791 0.167718 -0.181942" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.111686 0.0490733 0.001" pos="0.309036 -0.588865 0.50298" quat="0.837036 0.0502158 0.380578 -0.389884" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0980162 0.0411679 0.001" pos="-0.148305 -0.768082 0.613908" quat="0.177038 0.111514 0.0790223 -0.974668" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.119895 0.0374393 0.001" pos="0.346194 -0.367207 0.584428" quat="0.879555 0.018116 0.309939 0.360544" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.103934 0.0450889 0.001" pos="0.245753 -0.366654 0.703843" quat="0.937342 0.124727 0.0928828 0.311778" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.123055 0.0468765 0.001" pos="-0.153919 -0.671821 0.701773" quat="0.0484064 -0.093341 0.029446 -0.994021" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0727853 0.0288106 0.001" pos="0.244633 -0.71351 0.793213" quat="0.798666 -0.232118 0.0316557 -0.554303" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0632116 0.022115 0.001" pos="0.0531976 -0.758629 0.636034" quat="0.885607 0.123762 0.140403 -0.425052" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0699448 0.0269961 0.001" pos="-0.130887 -0.480654 0.620005" quat="0.0887644 -0.0411949 0.0336315 -0.994632" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.049521 0.015557 0.001" pos="-0.26828 -0.71789 0.718587" quat="0.493444 0.204897 0.188591 -0.823993" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0678514 0.0276917 0.001" pos="0.00941876 -0.588739 0.686241" quat="0.808066 0.198224 -0.0663336 0.55076" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0924463 0.0357749 0.001" pos="0.0100344 -0.603223 0.649877" quat="0.828438 -0.278448 0.197938 -0.443822" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0856946 0.0269752 0.001" pos="-0.214999 -0.681561 0.848619" quat="0.684239 -0.401884 -0.181137 -0.580944" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.121865 0.0384722 0.001" pos="0.0513689 -0.787795 0.730172" quat="0.911945 -0.178295 -0.27912 -0.242196" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0830204 0.0253683 0.001" pos="-0.0434962 -0.457904 0.750713" quat="0.733918 -0.195052 -0.582908 0.289027" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0655606 0.0233691 0.001" pos="0.0862094 -0.344318 0.623346" quat="0.96732 0.116486 -0.135898 0.179595" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0916286 0.0345633 0.001" pos="0.0697187 -0.47398 0.76503" quat="0.148669 -0.358022 0.0706494 -0.91909" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0531251 0.0188786 0.001" pos="-0.086677 -0.651896 0.705057" quat="0.000850323 0.0989872 0.407034 0.908033" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.105716 0.0451707 0.001" pos="0.36359 -0.54506 0.687162" quat="0.944163 0.083492 -0.0112404 -0.318527" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0839399 0.0279675 0.001" pos="0.0255942 -0.463368 0.695512" quat="0.742211 -0.131732 -0.381153 -0.535249" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.113768 0.0404267 0.001" pos="0.379099 -0.721097 0.671222" quat="0.918521 0.306706 0.246704 -0.037251" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0563363 0.0217344 0.001" pos="0.118139 -0.379742 0.722178" quat="0.572231 -0.00205264 -0.35899 0.737343" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.051678 0.0227112 0.001" pos="-0.306957 -0.769101 0.694018" quat="0.609367 -0.155844 0.431548 -0.646646" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0795473 0.0300599 0.001" pos="0.324396 -0.499189 0.683669" quat="0.822075 -0.189038 -0.533724 0.059962" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0962582 0.0358592 0.001" pos="-0.134472 -0.670981 0.683409" quat="0.0471278 -0.049296 -0.00551707 -0.997656" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0894217 0.0330339 0.001" pos="-0.144384 -0.469925 0.673732" quat="0.2058 0.0930705 -0.284677 0.931635" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0605249 0.0237991 0.001" pos="0.255208 -0.588776 0.590455" quat="0.658527 -0.154551 0.171565 -0.716255" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.106632 0.0440468 0.001" pos="-0.319753 -0.539997 0.857134" quat="0.469888 0.0716252 -0.128277 0.870414" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.101376 0.0365296 0.001" pos="0.104186 -0.851634 0.723658" quat="0.42963 -0.0536186 0.411715 -0.801894" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0713521 0.0266708 0.001" pos="0.213304 -0.528407 0.699357" quat="0.286457 -0.365916 -0.294083 -0.835203" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0879231 0.0385366 0.001" pos="0.225866 -0.595009 0.811579" quat="0.737117 0.115768 -0.074859 0.661553" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0916877 0.0361471 0.001" pos="0.352419 -0.462801 0.641513" quat="0.831066 -0.415142 -0.329954 0.167677" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0591044 0.0204738 0.001" pos="0.0280107 -0.613944 0.690301" quat="0.847792 -0.353988 -0.31505 0.238085" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0673789 0.021353 0.001" pos="0.220352 -0.415762 0.680412" quat="0.899758 0.402865 0.130357 0.105561" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0632425 0.0280692 0.001" pos="0.245129 -0.40237 0.718337" quat="0.593959 0.0699236 -0.202614 0.775417" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.123116 0.0472159 0.001" pos="0.354677 -0.706784 0.793019" quat="0.975184 0.216196 0.000349596 -0.0477028" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.04767 0.0180356 0.001" pos="0.262657 -0.725927 0.76612" quat="0.899238 0.342018 -0.0995084 -0.253955" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.077893 0.028686 0.001" pos="-0.272892 -0.819197 0.657501" quat="0.782954 0.301989 -0.169959 -0.516623" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0788807 0.0279528 0.001" pos="0.225301 -0.724166 0.776172" quat="0.646698 -0.433127 0.201506 -0.594624" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0493579 0.0183184 0.001" pos="0.263828 -0.683102 0.821909" quat="0.495282 -0.353759 -0.303027 -0.733297" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.124816 0.0490872 0.001" pos="0.0629647 -0.817654 0.686662" quat="0.947285 0.0274002 -0.149362 -0.282119" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.113506 0.0434976 0.001" pos="-0.339364 -0.592513 0.723997" quat="0.365617 0.270846 -0.0485634 0.889162" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0513219 0.016134 0.001" pos="0.280484 -0.703943 0.786071" quat="0.907327 0.413086 -0.0224453 -0.0749175" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0850043 0.030438 0.001" pos="-0.193977 -0.676632 0.866611" quat="0.693425 -0.0346408 -0.323484 -0.6429" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0427815 0.0154943 0.001" pos="0.1688 -0.673256 0.814444" quat="0.29684 0.129847 -0.4908 0.80879" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0722855 0.0320785 0.001" pos="0.280841 -0.749012 0.783917" quat="0.939402 -0.0574912 0.00783718 -0.337872" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0999763 0.0362697 0.001" pos="0.324027 -0.431176 0.603256" quat="0.936226 0.137768 -0.0819581 0.312703" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0596217 0.0214425 0.001" pos="0.229452 -0.622991 0.784842" quat="0.789299 -0.0864344 -0.202743 0.57309" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.121851 0.0456707 0.001" pos="0.232596 -0.426997 0.787364" quat="0.262463 0.521099 -0.220007 0.781771" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.120919 0.0461277 0.001" pos="0.20099 -0.889624 0.702968" quat="0.745966 0.178998 0.103812 -0.633022" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.123875 0.0488253 0.001" pos="0.00990997 -0.32317 0.66253" quat="0.845815 0.225923 0.0916065 0.474515" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0850514 0.0265986 0.001" pos="0.267102 -0.610473 0.793453" quat="0.877825 -0.0101839 -0.0838878 0.471468" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0939587 0.0404484 0.001" pos="-0.257205 -0.723982 0.778844" quat="0.849487 -0.0446685 -0.417331 -0.319706" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0687325 0.0284466 0.001" pos="-0.0624492 -0.349362 0.628517" quat="0.0966826 0.188385 0.10807 0.971331" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.118684 0.037367 0.001" pos="-0.0285424 -0.72482 0.77417" quat="0.605259 0.442684 -0.514816 0.41552" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.116059 0.0439347 0.001" pos="0.0547406 -0.423563 0.761936" quat="0.0182677 0.457181 0.0072558 0.889156" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0471379 0.0167816 0.001" pos="0.317763 -0.703528 0.763433" quat="0.82188 0.2707 -0.0491029 -0.498823" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0988486 0.0304757 0.001" pos="0.0797165 -0.28441 0.55405" quat="0.825856 -0.329356 0.0824252 0.450214" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0479529 0.0180383 0.001" pos="0.100598 -0.441443 0.748013" quat="0.0758202 -0.337357 -0.147767 -0.92661" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0904494 0.0345297 0.001" pos="-0.285982 -0.521824 0.768651" quat="0.503616 -0.162948 -0.209206 0.822224" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.111373 0.0431962 0.001" pos="0.312435 -0.742363 0.695724" quat="0.886682 0.046684 0.131876 -0.440709" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0719827 0.0308816 0.001" pos="-0.130571 -0.639069 0.693337" quat="0.241302 0.149646 0.35531 0.890581" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0724878 0.0227888 0.001" pos="0.0220971 -0.594335 0.715027" quat="0.875729 -0.086938 -0.239306 0.410211" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.114015 0.0429013 0.001" pos="-0.0190305 -0.519302 0.732807" quat="0.785785 -0.0911853 -0.499638 -0.352971" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0619676 0.0254658 0.001" pos="-0.248421 -0.541712 0.794803" quat="0.655669 0.151313 -0.00877987 0.739679" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0590892 0.0231075 0.001" pos="-0.284723 -0.749953 0.716357" quat="0.69658 -0.284984 -0.405091 -0.519097" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0682129 0.027917 0.001" pos="0.00805013 -0.478726 0.711144" quat="0.868218 -0.273036 -0.400846 0.104747" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.122915 0.0405644 0.001" pos="0.220357 -0.54063 0.649195" quat="0.90676 -0.168964 0.062355 -0.381247" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0467811 0.0204769 0.001" pos="-0.245251 -0.70396 0.685589" quat="0.721394 -0.390316 -0.103858 -0.562545" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0831489 0.025981 0.001" pos="-0.200021 -0.657879 0.853878" quat="0.714157 -0.434517 -0.284815 -0.4691" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0701627 0.0215464 0.001" pos="-0.342257 -0.620681 0.818584" quat="0.0915586 -0.154619 -0.211908 0.960627" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.124997 0.0430711 0.001" pos="0.103516 -0.455168 0.715629" quat="0.88228 0.221765 -0.383806 -0.158414" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0566585 0.0253159 0.001" pos="0.00598034 -0.304849 0.560109" quat="0.590272 -0.315232 0.143341 0.729151" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0616626 0.0221773 0.001" pos="0.304486 -0.486772 0.732263" quat="0.64459 -0.445973 -0.226176 -0.578322" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0697934 0.0303054 0.001" pos="-0.0459383 -0.349395 0.587519" quat="0.376511 -0.0767985 -0.0435802 0.922194" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0627054 0.024226 0.001" pos="0.24935 -0.529852 0.739922" quat="0.35945 -0.504629 0.192824 -0.760897" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0673707 0.0259217 0.001" pos="-0.18197 -0.674084 0.797032" quat="0.82044 -0.015507 -0.537077 -0.195414" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0475139 0.015 0.001" pos="0.204258 -0.42123 0.666372" quat="0.986786 0.138088 0.0689516 -0.0493095" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0415461 0.015 0.001" pos="-0.0935009 -0.522534 0.62578" quat="0.23306 -0.00773724 0.127102 -0.964089" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.116748 0.041266 0.001" pos="0.284235 -0.660853 0.587864" quat="0.64907 -0.247491 0.342527 -0.63256" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.115022 0.0384659 0.001" pos="-0.340399 -0.692796 0.67631" quat="0.0318169 0.301043 -0.246685 -0.920602" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0604307 0.0213739 0.001" pos="-0.0105816 -0.729845 0.700875" quat="0.745424 0.0343245 -0.209661 -0.631828" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0620066 0.0247161 0.001" pos="0.22878 -0.516929 0.735258" quat="0.394877 -0.363005 -0.138626 -0.832516" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.118254 0.0371895 0.001" pos="-0.335751 -0.547976 0.725488" quat="0.531544 0.225094 0.0255209 0.816176" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.054493 0.0220306 0.001" pos="0.313753 -0.46047 0.630345" quat="0.926641 -0.163229 -0.069359 0.331486" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.111867 -0.343324 0.3" quat="0.970732 0 0 -0.240166" material="board"/>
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
    <body name="avocado" pos="-0.00186661 -0.383324 0.542937" quat="0.996539 -0.0635815 -0.0535549 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0179786 0.0179786 0.0237731" pos="0 0 -0.00473028" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0141469 0.0141469 0.0222828" pos="0 0 0.00622064" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0265034 0.000371009 -0.00195505 0.0523186" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000371009 -0.00195505 0.0523186 0.00148404 -0.00782022 0.0781338" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00148404 -0.00782022 0.0781338 0.00333908 -0.0175955 0.103949" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0165935 -0.100296 0.52358" xyaxes="-0.999796 -0.0202022 0 -0.00145914 0.0722121 0.997388" fovy="69.4"/>
  </worldbody>
</mujoco>
