<mujoco model="hard-v2-000">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.329709" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.329709 -0.0483419 -0.586749 0.492245" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0483419 -0.586749 0.492245 -0.0854228 -0.709883 0.577139" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.0854228 -0.709883 0.577139 -0.0807805 -0.798847 0.627894" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.0854228 -0.709883 0.577139 -0.0855095 -0.784258 0.671446" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.0854228 -0.709883 0.577139 -0.0870786 -0.784793 0.66123" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.0483419 -0.586749 0.492245 -0.150876 -0.641164 0.529099" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.150876 -0.641164 0.529099 -0.22902 -0.663732 0.51616" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.150876 -0.641164 0.529099 -0.223716 -0.6339 0.56274" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.150876 -0.641164 0.529099 -0.224404 -0.65372 0.522242" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.0483419 -0.586749 0.492245 -0.135006 -0.670233 0.529644" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.135006 -0.670233 0.529644 -0.195601 -0.710795 0.598977" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.135006 -0.670233 0.529644 -0.161885 -0.731816 0.592071" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.329709 0.0943357 -0.527105 0.485217" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.0943357 -0.527105 0.485217 0.176365 -0.475579 0.578538" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.176365 -0.475579 0.578538 0.262197 -0.478218 0.619298" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.176365 -0.475579 0.578538 0.259201 -0.482147 0.64226" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.176365 -0.475579 0.578538 0.209601 -0.445744 0.660712" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.0943357 -0.527105 0.485217 0.177467 -0.582277 0.557361" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.177467 -0.582277 0.557361 0.210682 -0.633422 0.633296" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.177467 -0.582277 0.557361 0.216771 -0.641889 0.600686" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.0943357 -0.527105 0.485217 0.204882 -0.519561 0.523576" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.204882 -0.519561 0.523576 0.26423 -0.477047 0.53454" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.204882 -0.519561 0.523576 0.265221 -0.536165 0.558211" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.329709 0.00774629 -0.423242 0.532712" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="0.00774629 -0.423242 0.532712 0.0605538 -0.320576 0.615302" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.0605538 -0.320576 0.615302 0.0868988 -0.282446 0.696636" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.0605538 -0.320576 0.615302 0.108246 -0.288678 0.697945" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.0605538 -0.320576 0.615302 0.12467 -0.258481 0.642574" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00848528" fromto="0.00774629 -0.423242 0.532712 0.0630784 -0.39009 0.681626" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.006" fromto="0.0630784 -0.39009 0.681626 0.0596338 -0.351875 0.785116" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.006" fromto="0.0630784 -0.39009 0.681626 0.0467679 -0.346376 0.767726" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.003" fromto="0.0630784 -0.39009 0.681626 -0.0149497 -0.365848 0.636869" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0645901 0.025776 0.001" pos="-0.162507 -0.798119 0.680059" quat="0.120321 -0.10704 -0.21342 -0.963596" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0941347 0.0302025 0.001" pos="0.00598371 -0.263259 0.716383" quat="0.531175 -0.0990052 0.0759683 0.838021" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.10022 0.0384636 0.001" pos="0.0976402 -0.166449 0.706411" quat="0.610023 0.102831 -0.334264 0.711031" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.124523 0.0470793 0.001" pos="0.324105 -0.567428 0.563247" quat="0.893952 -0.172394 0.290661 -0.294358" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0534716 0.0222781 0.001" pos="-0.258851 -0.633159 0.507657" quat="0.00771611 -0.393021 -0.018277 0.919315" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0632065 0.0250993 0.001" pos="-0.234572 -0.609931 0.636387" quat="0.555526 0.349263 -0.483162 0.579621" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0581563 0.0226219 0.001" pos="0.183691 -0.504645 0.686505" quat="0.551759 -0.299393 -0.235866 -0.741817" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.076647 0.0250124 0.001" pos="-0.307828 -0.640104 0.556537" quat="0.208287 0.163296 -0.354498 0.896818" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.113167 0.0408584 0.001" pos="-0.253672 -0.627809 0.407807" quat="-0.0437878 -0.554081 -0.222046 0.801107" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0491049 0.0217462 0.001" pos="-0.0898468 -0.810541 0.605014" quat="0.656037 0.188389 0.092052 -0.725018" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.113244 0.0446441 0.001" pos="0.160963 -0.344642 0.818223" quat="0.965471 -0.0679366 -0.251168 0.0128587" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.108982 0.0469555 0.001" pos="-0.0556525 -0.373779 0.825125" quat="0.0484585 -0.180884 0.232702 -0.954349" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0813088 0.0355903 0.001" pos="-0.273509 -0.715559 0.562978" quat="0.483274 -0.0130949 0.0137381 -0.875263" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.12348 0.05 0.001" pos="0.327213 -0.360604 0.599168" quat="0.869441 -0.0430275 0.0467729 0.489932" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0527853 0.0187574 0.001" pos="-0.107709 -0.793571 0.578347" quat="0.571958 0.112603 0.202498 -0.78688" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0680829 0.0244517 0.001" pos="0.0517175 -0.269743 0.775395" quat="0.670803 -0.0488043 0.0334301 0.739272" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0921881 0.0360168 0.001" pos="0.297095 -0.42757 0.623575" quat="0.786286 0.189714 -0.432241 0.398661" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0691431 0.0238211 0.001" pos="0.0805528 -0.415663 0.835846" quat="0.604759 -0.5085 0.0167238 -0.612711" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0801903 0.0282929 0.001" pos="0.0014808 -0.818842 0.600794" quat="0.966087 0.0724296 0.0558932 -0.241467" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0578005 0.0218425 0.001" pos="0.237143 -0.38749 0.631781" quat="0.838414 0.150493 0.21529 0.477561" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0786222 0.0273811 0.001" pos="-0.0243382 -0.397957 0.78443" quat="0.181952 -0.255718 0.186934 -0.930891" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0429562 0.0172659 0.001" pos="0.154645 -0.309638 0.674811" quat="0.988929 0.0354588 0.0587682 -0.131563" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0735005 0.0275253 0.001" pos="-0.168893 -0.78169 0.681937" quat="0.159761 -0.104654 -0.682899 -0.705105" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.113073 0.05 0.001" pos="0.272446 -0.65743 0.596191" quat="0.712232 -0.164823 -0.0558343 -0.680031" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.05406 0.0226286 0.001" pos="-0.253405 -0.716388 0.521256" quat="0.532488 0.0805382 -0.112893 -0.835" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0968989 0.0340519 0.001" pos="-0.117259 -0.682393 0.66784" quat="0.795427 -0.0991852 -0.596574 0.0394674" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0958678 0.0410188 0.001" pos="0.0605659 -0.251954 0.744676" quat="0.62278 -0.334962 -0.26078 0.657221" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.042559 0.0150926 0.001" pos="-0.256881 -0.643322 0.55838" quat="0.0968207 0.316317 -0.0612433 0.941711" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.106914 0.0457976 0.001" pos="-0.06794 -0.801422 0.600337" quat="0.924999 0.0967867 -0.123823 -0.345945" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.053702 0.0162141 0.001" pos="-0.0806396 -0.723167 0.696156" quat="0.544675 0.488402 -0.221681 0.64471" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0604901 0.025239 0.001" pos="0.268901 -0.606313 0.585858" quat="0.634457 -0.349052 0.0877199 -0.684055" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0863483 0.0286572 0.001" pos="-0.162703 -0.825511 0.681272" quat="0.19265 -0.242331 -0.196731 -0.9303" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.045525 0.0173557 0.001" pos="0.117383 -0.343564 0.781481" quat="0.859378 -0.48358 -0.158005 0.051519" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0758688 0.0336072 0.001" pos="-0.0865161 -0.762714 0.62032" quat="0.91436 -0.230135 -0.162001 -0.291102" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.10002 0.042681 0.001" pos="0.357675 -0.510439 0.590594" quat="0.689482 -0.66127 -0.0831572 -0.283588" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0915302 0.031568 0.001" pos="0.262058 -0.708475 0.530943" quat="0.776376 0.331358 0.211325 -0.492731" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.106154 0.0463117 0.001" pos="0.240038 -0.589901 0.651517" quat="0.48086 -0.502019 -0.177656 -0.696555" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0522741 0.0172157 0.001" pos="0.260626 -0.464816 0.47341" quat="0.785943 -0.193372 0.439471 0.389571" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.118214 0.0452514 0.001" pos="0.320413 -0.429985 0.601762" quat="0.84737 0.192336 -0.116131 0.481129" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.064819 0.0263685 0.001" pos="-0.269451 -0.606697 0.505761" quat="0.0734414 -0.415134 -0.265699 0.866991" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.101961 0.0378143 0.001" pos="0.00575167 -0.849735 0.577577" quat="0.912523 -0.201241 0.251965 -0.251631" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.122234 0.05 0.001" pos="0.365137 -0.426332 0.575919" quat="0.849289 -0.409924 0.134743 0.304163" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0570086 0.0184323 0.001" pos="-0.0245122 -0.345549 0.774213" quat="0.0177995 0.0533193 -0.127505 0.990244" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0429191 0.0156041 0.001" pos="-0.231341 -0.673275 0.463411" quat="0.138952 0.599648 -0.00345212 -0.7881" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0863831 0.0294615 0.001" pos="0.135642 -0.400072 0.82692" quat="0.914837 0.191261 -0.307208 -0.179212" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0875464 0.0354009 0.001" pos="0.317921 -0.401874 0.623199" quat="0.780719 -0.438824 -0.134802 0.423958" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0737226 0.0329323 0.001" pos="-0.271922 -0.612995 0.565239" quat="0.228821 0.236792 -0.0319551 0.943689" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.080296 0.0274246 0.001" pos="0.0509276 -0.218481 0.700639" quat="0.460352 0.259516 0.140137 0.837311" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.113287 0.0383787 0.001" pos="0.312156 -0.3649 0.652771" quat="0.820206 0.148262 -0.0597706 0.54928" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0794352 0.0350689 0.001" pos="0.123277 -0.306091 0.724594" quat="0.887408 0.257491 0.0617207 0.377355" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0783556 0.0278283 0.001" pos="0.139822 -0.394681 0.787166" quat="0.946737 0.161921 -0.25229 -0.117562" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0701683 0.0211472 0.001" pos="0.108064 -0.412643 0.809658" quat="0.882407 0.0350077 -0.328204 -0.335284" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0667329 0.0273312 0.001" pos="0.131519 -0.238577 0.636828" quat="0.82545 -0.29842 0.0109575 0.479018" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0892861 0.0278771 0.001" pos="-0.238627 -0.61859 0.434955" quat="0.333179 -0.413261 0.249534 0.809901" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0719708 0.0292303 0.001" pos="-0.0143827 -0.833749 0.663997" quat="0.871499 -0.386524 0.162062 -0.254605" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0855458 0.0352676 0.001" pos="0.13332 -0.415728 0.793028" quat="0.810203 -0.450441 -0.113197 -0.357576" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0550951 0.0245181 0.001" pos="0.0852049 -0.265116 0.686817" quat="0.542651 0.466061 -0.25143 0.651997" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.113136 0.0375869 0.001" pos="0.297624 -0.472826 0.664781" quat="0.789532 0.0555004 -0.502212 0.348342" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0620846 0.0219049 0.001" pos="0.225395 -0.68395 0.541163" quat="0.784632 -0.0558881 0.435009 -0.438175" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0702139 0.0308271 0.001" pos="-0.0405143 -0.822011 0.608356" quat="0.866523 -0.113769 0.223669 -0.43147" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.103547 0.0461721 0.001" pos="0.0439563 -0.230787 0.741559" quat="0.696671 -0.0528368 0.104742 0.707734" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.114372 0.0492748 0.001" pos="0.0436088 -0.1836 0.700313" quat="0.559811 -0.00911116 -0.225214 0.797376" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0437971 0.0155011 0.001" pos="-0.163216 -0.66703 0.619061" quat="0.524467 0.502148 -0.25614 0.638102" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0968243 0.039563 0.001" pos="0.0340355 -0.223101 0.739754" quat="0.439327 0.103323 -0.375123 0.80969" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0797155 0.0338555 0.001" pos="-0.155639 -0.82992 0.622357" quat="0.366641 -0.0413698 0.386701 -0.845178" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0534638 0.0224381 0.001" pos="0.0680706 -0.222673 0.675479" quat="0.615299 0.137419 0.240431 0.738049" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0952904 0.0352086 0.001" pos="0.255915 -0.524391 0.513948" quat="0.898365 0.133423 0.301803 -0.28992" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0495054 0.0183927 0.001" pos="0.062783 -0.324947 0.73358" quat="0.365944 -0.457282 -0.0227487 -0.810223" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.111076 0.0375106 0.001" pos="-0.0368968 -0.881515 0.61469" quat="0.822537 0.127179 0.123927 -0.540279" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0877469 0.0340542 0.001" pos="0.166236 -0.598443 0.71524" quat="0.121647 0.533087 0.0851454 0.832929" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.098824 0.0302716 0.001" pos="0.156003 -0.270944 0.540226" quat="0.851862 0.289512 0.436143 -0.0171213" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0569847 0.0233148 0.001" pos="0.0904794 -0.328614 0.75514" quat="0.482303 -0.379444 -0.229298 -0.755532" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.120435 0.05 0.001" pos="-0.267754 -0.674114 0.395562" quat="0.197705 0.548519 0.150494 -0.798368" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0912806 0.0354435 0.001" pos="-0.0870173 -0.773824 0.717605" quat="-0.160352 -0.672311 0.192199 -0.696667" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0669632 0.0207566 0.001" pos="-0.0123457 -0.318818 0.717404" quat="0.302694 0.0670061 0.445376 0.839957" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.108895 0.0340069 0.001" pos="0.34301 -0.470588 0.558004" quat="0.947313 -0.10086 0.294668 0.0748118" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.113654 0.0460725 0.001" pos="0.22067 -0.302695 0.646672" quat="0.993218 0.0064637 0.113945 -0.022186" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0753133 0.0242297 0.001" pos="0.122273 -0.609043 0.640574" quat="-0.114738 -0.360404 0.449334 -0.809348" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.064737 0.021921 0.001" pos="0.245932 -0.426417 0.573584" quat="0.948201 0.00748963 0.131754 0.288963" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0868823 0.0387238 0.001" pos="0.0514375 -0.43953 0.796742" quat="0.645912 -0.254083 -0.299274 -0.654733" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0683834 0.0286933 0.001" pos="0.262056 -0.539874 0.579119" quat="0.87683 0.163598 0.105468 -0.439638" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0955633 0.0301862 0.001" pos="-0.232853 -0.687383 0.660365" quat="0.307266 0.275187 -0.303224 0.85902" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0456561 0.0196507 0.001" pos="-0.0519989 -0.831921 0.654579" quat="0.792048 -0.385867 0.337174 -0.331782" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0888339 0.0374386 0.001" pos="0.0894508 -0.176879 0.604419" quat="0.625472 -0.127638 0.085203 0.765006" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0786719 0.0302529 0.001" pos="0.0255162 -0.427691 0.796815" quat="0.357368 -0.47493 0.128707 -0.793829" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0982425 0.0403401 0.001" pos="0.223047 -0.293342 0.686511" quat="0.96518 -0.0528553 -0.191686 -0.169973" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.121511 0.05 0.001" pos="-0.313405 -0.571568 0.507169" quat="0.293277 -0.169899 -0.350554 0.87306" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.120386 0.0491484 0.001" pos="-0.324954 -0.65264 0.609328" quat="-0.023222 0.340093 0.0694959 0.937533" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0736207 0.0321875 0.001" pos="0.171194 -0.709657 0.579971" quat="0.500117 0.185565 -0.165955 -0.829402" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.10098 0.0390735 0.001" pos="0.00220897 -0.754999 0.717679" quat="0.857981 0.383931 -0.276482 0.200058" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.10144 0.045145 0.001" pos="-0.215753 -0.707828 0.421867" quat="0.633041 -0.0285571 0.695536 -0.338635" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.053741 0.0174385 0.001" pos="-0.0225682 -0.79977 0.679653" quat="0.968008 0.179414 -0.154003 -0.0839928" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.11285 0.0488623 0.001" pos="0.131383 -0.16448 0.678318" quat="0.768176 0.0197307 0.116088 0.629317" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.122321 0.0478994 0.001" pos="0.209295 -0.491032 0.756377" quat="0.179823 -0.620183 -0.152177 -0.748251" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0636695 0.0207107 0.001" pos="-0.254487 -0.737974 0.510832" quat="0.558299 -0.162619 0.282842 -0.762796" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0876639 0.026817 0.001" pos="-0.232808 -0.631611 0.640317" quat="0.50095 0.0923111 -0.396677 0.763659" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0519545 0.0193835 0.001" pos="-0.235048 -0.587332 0.609494" quat="0.573518 0.294027 -0.235909 0.727304" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0984932 0.0412603 0.001" pos="-0.296333 -0.571011 0.492812" quat="0.411411 -0.117702 0.0570792 0.902014" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0475999 0.0202069 0.001" pos="0.215664 -0.532739 0.636316" quat="0.59838 -0.418464 0.0652865 -0.680123" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0541075 0.0241865 0.001" pos="0.0325912 -0.247838 0.721713" quat="0.230171 0.232594 0.153884 0.932331" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.12443 -0.345756 0.3" quat="0.938694 0 0 -0.344751" material="board"/>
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
    <body name="avocado" pos="-0.0144301 -0.385756 0.522982" quat="0.999755 -0.0175345 -0.0135375 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0219791 0.0219791 0.0264079" pos="0 0 -0.00176228" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0202133 0.0202133 0.0258527" pos="0 0 0.00231752" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0261702 0.000285861 0.00176696 0.0556091" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000285861 0.00176696 0.0556091 0.00114344 0.00706785 0.0850481" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00114344 0.00706785 0.0850481 0.00257275 0.0159027 0.114487" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0310369 -0.109377 0.534252" xyaxes="-0.999999 0.00157672 0 1.8031e-05 0.0114358 0.999935" fovy="69.4"/>
  </worldbody>
</mujoco>
