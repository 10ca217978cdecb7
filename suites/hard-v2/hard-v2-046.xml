<mujoco model="hard-v2-046">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.314278" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.314278 -0.110731 -0.495341 0.51115" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.110731 -0.495341 0.51115 -0.168369 -0.391724 0.613415" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.168369 -0.391724 0.613415 -0.239605 -0.356882 0.6945" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.168369 -0.391724 0.613415 -0.217248 -0.352653 0.69546" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.168369 -0.391724 0.613415 -0.200336 -0.362177 0.708186" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.110731 -0.495341 0.51115 -0.214039 -0.385479 0.611895" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.214039 -0.385479 0.611895 -0.282219 -0.355422 0.63513" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.214039 -0.385479 0.611895 -0.27173 -0.366253 0.702582" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.214039 -0.385479 0.611895 -0.235034 -0.344037 0.627346" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.314278 -0.0311879 -0.630055 0.468819" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00848528" fromto="-0.0311879 -0.630055 0.468819 -0.0144975 -0.757353 0.498565" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.006" fromto="-0.0144975 -0.757353 0.498565 0.0159173 -0.848413 0.496865" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.006" fromto="-0.0144975 -0.757353 0.498565 0.0317403 -0.833327 0.513709" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="-0.0311879 -0.630055 0.468819 -0.0123819 -0.671897 0.615304" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="-0.0123819 -0.671897 0.615304 0.0195482 -0.736172 0.692204" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="-0.0123819 -0.671897 0.615304 0.0369826 -0.707708 0.716151" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.314278 0.114556 -0.620353 0.511674" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.114556 -0.620353 0.511674 0.157472 -0.743427 0.632387" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.157472 -0.743427 0.632387 0.167461 -0.842403 0.710454" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.157472 -0.743427 0.632387 0.153235 -0.827343 0.738957" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.157472 -0.743427 0.632387 0.13862 -0.840675 0.701756" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.114556 -0.620353 0.511674 0.128878 -0.734052 0.632766" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.128878 -0.734052 0.632766 0.127221 -0.7697 0.745115" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.128878 -0.734052 0.632766 0.173598 -0.820186 0.66691" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.128878 -0.734052 0.632766 0.183087 -0.76015 0.721929" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.114556 -0.620353 0.511674 0.171224 -0.756033 0.588248" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.171224 -0.756033 0.588248 0.243835 -0.819041 0.614815" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.171224 -0.756033 0.588248 0.24968 -0.800125 0.642819" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.314278 0.040137 -0.439123 0.450194" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="0.040137 -0.439123 0.450194 -0.00394458 -0.39104 0.536357" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.00394458 -0.39104 0.536357 -0.0441633 -0.35188 0.57209" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.00394458 -0.39104 0.536357 -0.0305603 -0.385792 0.595459" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="-0.00394458 -0.39104 0.536357 -0.0549089 -0.349822 0.569656" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="0.040137 -0.439123 0.450194 0.0731955 -0.435517 0.547483" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.0731955 -0.435517 0.547483 0.0954712 -0.441792 0.613305" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.0731955 -0.435517 0.547483 0.101633 -0.456512 0.620795" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="0.040137 -0.439123 0.450194 0.0870517 -0.438209 0.561197" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="0.0870517 -0.438209 0.561197 0.132642 -0.394899 0.621036" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="0.0870517 -0.438209 0.561197 0.152303 -0.447179 0.625552" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="0.0870517 -0.438209 0.561197 0.0934025 -0.391298 0.631521" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.003" fromto="0.01 -0.5 0.314278 0.0184404 -0.352035 0.704112" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0502864 0.0186017 0.001" pos="0.1475 -0.419264 0.642372" quat="0.941141 0.204967 -0.260741 -0.0652347" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0929604 0.0364458 0.001" pos="0.290909 -0.74691 0.558436" quat="0.945333 0.203139 0.247328 0.0625221" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.122375 0.05 0.001" pos="0.176936 -0.328317 0.689872" quat="0.71018 0.292064 -0.0676715 0.636995" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.104519 0.0467125 0.001" pos="-0.31764 -0.471085 0.709454" quat="0.503686 0.0287059 -0.270517 -0.819937" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0421893 0.018583 0.001" pos="-0.270992 -0.313554 0.686547" quat="0.638235 0.069437 0.0705048 0.763455" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0853065 0.0280796 0.001" pos="0.0642985 -0.803612 0.737707" quat="-0.214304 0.2276 0.697797 0.644477" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.108364 0.0477041 0.001" pos="0.357992 -0.754511 0.605316" quat="0.967253 -0.0584504 0.145069 0.1999" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.107216 0.0425431 0.001" pos="0.116165 -0.912036 0.632135" quat="0.54602 0.0556628 0.350659 -0.758816" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0466907 0.0192097 0.001" pos="0.0371288 -0.76465 0.698633" quat="0.734041 -0.0962514 0.148868 -0.655559" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0453703 0.015 0.001" pos="0.116722 -0.875083 0.709009" quat="0.270234 0.0820771 -0.237979 -0.929302" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.119148 0.0473971 0.001" pos="0.0350966 -0.69266 0.801983" quat="0.327938 0.22098 -0.0830468 0.914728" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.103131 0.0329873 0.001" pos="-0.196501 -0.289427 0.73236" quat="0.815263 -0.252121 -0.422821 0.304965" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.107385 0.0368153 0.001" pos="0.247136 -0.661842 0.756735" quat="0.858651 0.156164 -0.077954 0.481928" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0513256 0.019685 0.001" pos="-0.00291772 -0.891417 0.535389" quat="0.598324 -0.148111 -0.303464 -0.726624" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0610423 0.0250599 0.001" pos="-0.172309 -0.31825 0.617363" quat="0.877323 -0.154582 -0.102842 0.442529" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.108733 0.0355537 0.001" pos="0.215484 -0.762446 0.748629" quat="0.817667 -0.274068 -0.468252 -0.192475" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0852229 0.0367858 0.001" pos="0.312014 -0.828789 0.542005" quat="0.91516 -0.0511759 0.398638 -0.0308448" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0624062 0.0268301 0.001" pos="0.0677942 -0.73945 0.628176" quat="0.876678 0.380032 0.0690208 -0.286787" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.080015 0.031652 0.001" pos="0.252547 -0.790773 0.649786" quat="0.953443 0.300367 0.0229165 -0.0142038" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0508072 0.0210433 0.001" pos="0.0452295 -0.840122 0.445685" quat="0.869249 0.170596 0.407948 -0.221092" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0918136 0.0311948 0.001" pos="-0.343141 -0.430713 0.651975" quat="0.301954 -0.186281 0.201678 -0.912934" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.108174 0.0468797 0.001" pos="0.214845 -0.887634 0.717214" quat="0.53824 -0.301334 -0.157669 -0.771126" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0762274 0.0323365 0.001" pos="-0.177526 -0.275135 0.690484" quat="0.792827 0.186857 0.0557082 0.577413" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0892339 0.0355792 0.001" pos="0.111969 -0.684449 0.803118" quat="0.604474 0.247894 -0.156522 0.740716" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0608626 0.0235819 0.001" pos="-0.245932 -0.417764 0.728425" quat="0.387733 -0.199324 0.0460487 -0.898784" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0993605 0.0334601 0.001" pos="-0.152925 -0.386499 0.564964" quat="0.136387 0.0766626 -0.300427 -0.940885" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0400627 0.0163246 0.001" pos="0.181063 -0.855123 0.733276" quat="0.934589 -0.105378 -0.289571 -0.177731" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0443901 0.015 0.001" pos="-0.0765205 -0.417082 0.580437" quat="0.254054 0.0826471 -0.174883 -0.947651" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.104277 0.0418094 0.001" pos="-0.356387 -0.375153 0.548554" quat="0.0296218 0.382989 -0.0971395 -0.918153" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0650791 0.0239103 0.001" pos="0.112243 -0.82027 0.751263" quat="-0.121987 -0.394772 0.304255 -0.858314" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.122715 0.0378722 0.001" pos="0.183282 -0.829917 0.789792" quat="0.641093 -0.409316 -0.446976 -0.470821" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0559025 0.0235158 0.001" pos="0.180533 -0.356765 0.585267" quat="0.915012 0.0218572 0.28253 0.287146" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.117461 0.0470527 0.001" pos="-0.0106951 -0.888434 0.413259" quat="0.596715 0.262291 0.278728 -0.705298" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0563868 0.0183041 0.001" pos="0.279532 -0.850787 0.602344" quat="0.841384 0.0341088 0.319315 -0.434681" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0926085 0.0369647 0.001" pos="-0.0128597 -0.257268 0.545226" quat="0.774549 0.0471098 0.148766 0.612962" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0441404 0.019169 0.001" pos="0.158794 -0.866424 0.65496" quat="0.592217 0.532815 -0.0927357 -0.597317" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0876687 0.0383284 0.001" pos="-0.247083 -0.254672 0.688316" quat="0.659081 0.170863 0.226273 0.696576" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.109624 0.0364342 0.001" pos="-0.301686 -0.280296 0.546614" quat="0.455191 -0.352691 0.0823263 0.813408" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0850208 0.0366891 0.001" pos="0.250906 -0.77553 0.655881" quat="0.973505 -0.226487 -0.0314761 -0.000698316" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0901641 0.0293483 0.001" pos="0.281578 -0.777027 0.689153" quat="0.936074 -0.303373 0.175793 -0.02875" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0893315 0.0315106 0.001" pos="-0.219762 -0.302182 0.720096" quat="0.724332 0.2083 -0.49434 0.433109" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0538393 0.0170189 0.001" pos="0.244023 -0.742535 0.61496" quat="0.968075 0.0483551 -0.157231 0.189135" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0519404 0.022492 0.001" pos="0.0307403 -0.45171 0.618822" quat="0.13151 -0.283013 -0.0968831 -0.945105" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0474379 0.015 0.001" pos="0.0464592 -0.430467 0.650293" quat="0.135986 0.298366 -0.122969 0.936677" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.041475 0.0180898 0.001" pos="0.155246 -0.44637 0.604898" quat="0.949381 -0.0814101 -0.112672 -0.281695" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0498782 0.0207829 0.001" pos="0.0690953 -0.75221 0.768022" quat="0.222907 0.0485185 -0.630477 0.741928" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.118178 0.042124 0.001" pos="-0.0645407 -0.836082 0.68795" quat="0.436952 0.0603363 -0.142407 -0.886088" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0840623 0.0293523 0.001" pos="0.169291 -0.69143 0.791934" quat="0.583666 0.299501 -0.237815 0.716294" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0770972 0.0238434 0.001" pos="-0.0259471 -0.877375 0.542294" quat="0.527135 -0.122932 -0.168238 -0.82384" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.105417 0.0438591 0.001" pos="0.139629 -0.45927 0.716504" quat="0.633022 -0.397235 -0.323003 -0.580652" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0807802 0.0308873 0.001" pos="-0.279263 -0.3322 0.62781" quat="0.21521 -0.16614 0.104185 0.956675" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0634997 0.0240002 0.001" pos="0.208789 -0.822803 0.713911" quat="0.935173 0.14539 -0.302181 -0.114014" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0987763 0.0435119 0.001" pos="-0.211764 -0.27866 0.721605" quat="0.812286 0.135827 -0.177862 0.538616" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0764521 0.0246938 0.001" pos="0.0400388 -0.869916 0.561628" quat="0.821759 -0.132119 -0.35882 -0.422499" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0927751 0.0311075 0.001" pos="0.334507 -0.804291 0.558454" quat="0.937758 0.203135 0.28143 0.0120079" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0994048 0.0405732 0.001" pos="-0.33692 -0.413012 0.677582" quat="0.245224 0.0839108 -0.0631541 -0.963761" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0863486 0.0368377 0.001" pos="0.25172 -0.735296 0.649452" quat="0.869709 0.474971 0.133711 -0.0114123" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0808395 0.0275972 0.001" pos="0.0920834 -0.535796 0.63166" quat="0.689263 0.0850972 -0.223368 -0.683945" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0447835 0.0170054 0.001" pos="-0.286141 -0.414991 0.651769" quat="0.339188 0.0260022 -0.0414182 -0.939447" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0977044 0.0322646 0.001" pos="0.072645 -0.44874 0.690025" quat="-0.0409925 -0.576011 0.114154 -0.808394" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0871914 0.0283123 0.001" pos="0.177474 -0.670966 0.758256" quat="0.711713 0.190856 -0.243357 0.630727" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0702718 0.0253283 0.001" pos="0.16339 -0.521077 0.593172" quat="0.791484 -0.28226 0.237784 -0.487176" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0923957 0.0297815 0.001" pos="0.263444 -0.865464 0.5659" quat="0.673235 0.486859 -0.000910537 -0.556528" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.109326 0.0390035 0.001" pos="0.134066 -0.719828 0.666724" quat="0.994943 -0.0992444 0.00931173 -0.0123374" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0555949 0.0243318 0.001" pos="-0.256868 -0.300176 0.66977" quat="0.465032 -0.0559344 0.290939 0.834249" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.044366 0.0195284 0.001" pos="0.101176 -0.336421 0.610943" quat="0.603848 -0.448853 -0.192824 0.629855" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.11905 0.0447256 0.001" pos="0.177723 -0.780276 0.811957" quat="0.645356 0.368605 -0.509336 0.433847" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0909485 0.0324899 0.001" pos="0.0928441 -0.884629 0.623122" quat="0.411908 0.298096 0.0515849 -0.85954" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0443145 0.015 0.001" pos="-0.209298 -0.344301 0.693363" quat="0.828917 0.29258 -0.242175 0.410664" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0837139 0.0298219 0.001" pos="0.216191 -0.913145 0.661819" quat="0.808787 0.304448 0.120713 -0.488471" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0853668 0.0306781 0.001" pos="0.259334 -0.832605 0.620381" quat="0.886579 0.391845 0.173948 -0.173718" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0876675 0.0290448 0.001" pos="-0.0382918 -0.730803 0.776858" quat="-0.0230661 0.466671 0.0994496 0.878519" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.105424 0.0446949 0.001" pos="0.211309 -0.88065 0.572088" quat="0.797281 -0.176327 0.533069 -0.221562" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0776981 0.0335181 0.001" pos="0.0974101 -0.470328 0.685002" quat="0.518385 -0.257134 -0.586639 -0.566581" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0684412 0.0210478 0.001" pos="-0.338665 -0.41393 0.693682" quat="0.261885 0.143504 -0.342808 -0.890677" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.121385 0.0449804 0.001" pos="0.246481 -0.923861 0.714663" quat="0.869507 -0.29293 0.215115 -0.334477" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.12079 0.0459259 0.001" pos="-0.169953 -0.234488 0.669586" quat="0.762013 -0.165501 -0.152439 0.607213" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0792357 0.0344463 0.001" pos="-0.0423487 -0.806829 0.699737" quat="0.397569 -0.116291 0.161465 -0.895737" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0405763 0.015 0.001" pos="0.152908 -0.44899 0.606023" quat="0.997872 -0.026669 0.0412187 0.0429177" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.090378 0.0383285 0.001" pos="0.137304 -0.906446 0.638687" quat="0.596664 0.105812 0.305653 -0.73442" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0808164 0.0268783 0.001" pos="0.208789 -0.90459 0.688646" quat="0.850785 0.377269 -0.0780783 -0.357402" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0808635 0.0264996 0.001" pos="-0.295707 -0.356519 0.700307" quat="0.0386508 -0.0327419 0.242462 0.968837" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.103483 0.0413127 0.001" pos="-0.288351 -0.439623 0.681183" quat="0.302677 -0.119609 0.0507541 -0.944195" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0592777 0.0184047 0.001" pos="0.0364658 -0.423657 0.651921" quat="0.121051 0.316946 0.0149809 0.940568" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0632382 0.020659 0.001" pos="-0.164976 -0.323905 0.693232" quat="0.563109 0.624201 0.0642544 0.53773" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0720157 0.0310449 0.001" pos="-0.282433 -0.285614 0.682775" quat="0.578719 -0.202945 -0.237052 0.753461" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.118679 0.0419902 0.001" pos="0.285369 -0.812501 0.660863" quat="0.958519 0.0364535 0.165175 -0.229412" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.110748 0.0423749 0.001" pos="0.00633377 -0.239843 0.597953" quat="0.80048 0.242936 0.0363404 0.546711" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.050904 0.0204728 0.001" pos="0.198461 -0.873851 0.727341" quat="0.891859 -0.218422 0.184633 -0.350414" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.117139 0.05 0.001" pos="0.158684 -0.837753 0.781517" quat="0.701922 -0.0386347 -0.658032 -0.269827" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0953599 0.0343203 0.001" pos="-0.0339658 -0.643099 0.757629" quat="0.247557 0.464394 0.0235168 0.850001" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0785197 0.0316421 0.001" pos="0.143808 -0.69395 0.79739" quat="0.671152 0.371802 -0.0628487 0.638254" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.115621 0.0467318 0.001" pos="0.134684 -0.927971 0.610811" quat="0.639932 0.251831 0.200379 -0.697794" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0770259 0.0266889 0.001" pos="-0.0294106 -0.890842 0.436226" quat="0.378715 0.366197 0.0531867 -0.84832" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.113638 0.0443868 0.001" pos="-0.336806 -0.41954 0.651607" quat="0.23668 -0.0120778 0.431275 -0.870539" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0696847 0.0308569 0.001" pos="-0.302247 -0.330867 0.713663" quat="0.253938 0.563264 -0.0945276 0.780585" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.123186 0.0456826 0.001" pos="0.223727 -0.845525 0.76833" quat="0.572 -0.301892 -0.509091 -0.567894" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.058116 0.0242279 0.001" pos="0.120121 -0.853611 0.645727" quat="0.480689 -0.0215618 0.185354 -0.856806" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0529143 0.0178472 0.001" pos="0.071121 -0.742662 0.772209" quat="0.148898 0.254579 0.241166 0.924585" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.117546 0.0369978 0.001" pos="-0.0856695 -0.798253 0.737142" quat="0.213751 -0.256531 0.213945 -0.918003" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0741814 0.0332762 0.001" pos="0.13116 -0.809281 0.775249" quat="0.4052 -0.211382 -0.301167 -0.836917" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0524605 0.0191927 0.001" pos="0.103193 -0.335759 0.631339" quat="0.5374 -0.00141967 -0.16153 0.827712" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0834759 0.0257707 0.001" pos="-0.128264 -0.395901 0.576938" quat="0.188551 0.0789434 -0.601065 -0.772617" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0469272 0.0179283 0.001" pos="0.222767 -0.869171 0.702727" quat="0.958572 -0.166372 0.101169 -0.207906" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.107949 0.0395348 0.001" pos="0.14841 -0.35477 0.671556" quat="0.830595 0.0184905 -0.23733 0.503432" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0691682 0.0279084 0.001" pos="0.129444 -0.891762 0.639966" quat="0.626007 0.192487 0.272308 -0.704919" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.101608 0.0396453 0.001" pos="-0.260053 -0.451907 0.75268" quat="0.435175 -0.23359 0.0280796 -0.869063" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0931468 0.0306266 0.001" pos="0.149271 -0.869312 0.760133" quat="0.132147 -0.608328 0.20957 -0.754025" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0780622 0.0285466 0.001" pos="0.00483709 -0.789207 0.697694" quat="0.6269 -0.0491637 -0.00285803 -0.777541" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.106351 0.0468189 0.001" pos="0.253758 -0.806127 0.588871" quat="0.827468 -0.480779 0.287594 0.0379202" material="leaf"/>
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
    <body name="avocado" pos="0.0488623 -0.367733 0.600422" quat="0.995249 0.0156017 -0.0961027 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0205551 0.0205551 0.0253204" pos="0 0 -0.00325315" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0175497 0.0175497 0.0242954" pos="0 0 0.00427811" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0265735 -0.00111911 0.00211126 0.053401" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00111911 0.00211126 0.053401 -0.00447643 0.00844504 0.0802285" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00447643 0.00844504 0.0802285 -0.010072 0.0190013 0.107056" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0642886 0.0117468 0.557209" xyaxes="-0.999808 -0.0196045 0 -0.00300309 0.153155 0.988198" fovy="69.4"/>
  </worldbody>
</mujoco>
