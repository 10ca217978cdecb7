<mujoco model="hard-v1-151">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.327096" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.327096 0.032767 -0.454159 0.489011" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.032767 -0.454159 0.489011 0.038553 -0.371595 0.549047" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.038553 -0.371595 0.549047 0.00586716 -0.319427 0.589633" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.038553 -0.371595 0.549047 0.0295419 -0.308637 0.553046" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.032767 -0.454159 0.489011 0.0590753 -0.43917 0.589894" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.0590753 -0.43917 0.589894 0.09096 -0.384292 0.633348" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.0590753 -0.43917 0.589894 0.0917481 -0.402313 0.630608" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="0.032767 -0.454159 0.489011 0.0871298 -0.432721 0.57282" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="0.0871298 -0.432721 0.57282 0.116367 -0.445929 0.634101" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.0871298 -0.432721 0.57282 0.08999 -0.407559 0.645191" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.0871298 -0.432721 0.57282 0.0852593 -0.398238 0.642633" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.327096 -0.0841062 -0.438353 0.574802" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="-0.0841062 -0.438353 0.574802 -0.188292 -0.356429 0.676481" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.188292 -0.356429 0.676481 -0.221576 -0.323842 0.687732" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.188292 -0.356429 0.676481 -0.220402 -0.322904 0.683998" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.188292 -0.356429 0.676481 -0.19918 -0.326525 0.728557" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="-0.0841062 -0.438353 0.574802 -0.197688 -0.422626 0.708222" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.197688 -0.422626 0.708222 -0.278674 -0.4635 0.792416" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.197688 -0.422626 0.708222 -0.305696 -0.379186 0.763541" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.197688 -0.422626 0.708222 -0.227691 -0.37788 0.827197" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.327096 -0.104919 -0.605694 0.550799" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="-0.104919 -0.605694 0.550799 -0.228217 -0.713731 0.654713" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.228217 -0.713731 0.654713 -0.335197 -0.746702 0.697637" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.228217 -0.713731 0.654713 -0.331119 -0.806218 0.672061" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="-0.228217 -0.713731 0.654713 -0.366493 -0.749313 0.702066" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="-0.104919 -0.605694 0.550799 -0.119514 -0.631748 0.741261" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.119514 -0.631748 0.741261 -0.189829 -0.66054 0.839604" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.119514 -0.631748 0.741261 -0.195777 -0.684586 0.841473" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="-0.119514 -0.631748 0.741261 -0.112184 -0.683176 0.865025" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="-0.104919 -0.605694 0.550799 -0.247634 -0.566055 0.709366" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.247634 -0.566055 0.709366 -0.305199 -0.568349 0.849681" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.247634 -0.566055 0.709366 -0.369773 -0.491416 0.777169" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="-0.247634 -0.566055 0.709366 -0.310645 -0.589476 0.821711" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.012" fromto="0.01 -0.5 0.327096 0.0126153 -0.565654 0.455198" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="0.0126153 -0.565654 0.455198 0.0145914 -0.649494 0.493629" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.0145914 -0.649494 0.493629 -0.0146229 -0.702491 0.489505" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="0.0145914 -0.649494 0.493629 0.0413292 -0.710161 0.518763" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="0.0126153 -0.565654 0.455198 0.000262229 -0.66007 0.493493" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="0.000262229 -0.66007 0.493493 0.0266749 -0.710504 0.52866" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="0.000262229 -0.66007 0.493493 -0.0202049 -0.713836 0.545571" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="0.000262229 -0.66007 0.493493 0.0244599 -0.714501 0.538063" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.0069282" fromto="0.0126153 -0.565654 0.455198 -0.041773 -0.634823 0.498482" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="-0.041773 -0.634823 0.498482 -0.0914297 -0.644424 0.533644" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="-0.041773 -0.634823 0.498482 -0.0688385 -0.658322 0.549068" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.012" fromto="0.01 -0.5 0.327096 0.0833868 -0.51978 0.478099" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.0069282" fromto="0.0833868 -0.51978 0.478099 0.171327 -0.532499 0.536584" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00489898" fromto="0.171327 -0.532499 0.536584 0.223977 -0.511294 0.592137" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.00489898" fromto="0.171327 -0.532499 0.536584 0.224546 -0.558037 0.571469" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.0069282" fromto="0.0833868 -0.51978 0.478099 0.178701 -0.541355 0.551518" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.004" fromto="0.178701 -0.541355 0.551518 0.244734 -0.568817 0.578441" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.004" fromto="0.178701 -0.541355 0.551518 0.249699 -0.512821 0.572025" material="bark"/>
    <geom name="branch_51" type="capsule" size="0.004" fromto="0.178701 -0.541355 0.551518 0.227043 -0.536285 0.628736" material="bark"/>
    <geom name="branch_52" type="capsule" size="0.0069282" fromto="0.0833868 -0.51978 0.478099 0.0980128 -0.45912 0.589249" material="bark"/>
    <geom name="branch_53" type="capsule" size="0.00489898" fromto="0.0980128 -0.45912 0.589249 0.15607 -0.417143 0.6397" material="bark"/>
    <geom name="branch_54" type="capsule" size="0.00489898" fromto="0.0980128 -0.45912 0.589249 0.12843 -0.396939 0.62714" material="bark"/>
    <geom name="branch_55" type="capsule" size="0.003" fromto="0.0753207 -0.411209 0.612034 -0.015759 -0.361525 0.616118" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0800439 0.0326207 0.001" pos="0.171488 -0.416623 0.658616" quat="0.917561 -0.3342 -0.125673 -0.174923" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.122917 0.03705 0.001" pos="-0.141512 -0.733821 0.533536" quat="0.128529 -0.153169 -0.0780328 -0.976694" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.062007 0.0255507 0.001" pos="0.050797 -0.266563 0.569227" quat="0.846705 -0.120595 -0.00571049 0.518185" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0541173 0.0226046 0.001" pos="-0.0570714 -0.307016 0.563905" quat="0.0942915 -0.189226 0.0125498 0.977315" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0543204 0.0243654 0.001" pos="0.0236985 -0.399502 0.632738" quat="0.0392174 0.168155 0.576075 0.798952" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.115096 0.0481327 0.001" pos="-0.305614 -0.252605 0.76913" quat="0.662704 -0.180958 -0.241512 0.685383" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0897724 0.0270101 0.001" pos="-0.384177 -0.75531 0.797238" quat="-0.038986 -0.592631 0.12785 -0.794306" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0957534 0.0381927 0.001" pos="-0.215842 -0.273756 0.801902" quat="0.731075 -0.0322137 0.0286604 0.680933" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0788056 0.0262802 0.001" pos="0.283788 -0.581909 0.607486" quat="0.888509 0.171343 -0.16754 -0.39131" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0894792 0.0392544 0.001" pos="-0.370381 -0.450338 0.804396" quat="0.368839 -0.233239 0.0383571 -0.898936" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0916333 0.0397695 0.001" pos="-0.354832 -0.66244 0.857032" quat="0.474434 0.205386 -0.400215 -0.756675" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.123279 0.0377583 0.001" pos="0.227631 -0.401354 0.645635" quat="0.997086 0.00227101 -0.0446957 -0.0617736" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0652761 0.0244103 0.001" pos="-0.220341 -0.591689 0.859319" quat="0.501933 0.162442 -0.0585119 0.847498" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.120215 0.0483283 0.001" pos="0.174729 -0.415568 0.671673" quat="0.392665 0.41553 0.0899165 0.815515" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0480175 0.0154657 0.001" pos="-0.0521442 -0.67623 0.852517" quat="0.987692 0.113265 -0.106494 -0.0171744" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.105833 0.0389414 0.001" pos="0.182292 -0.460947 0.685054" quat="0.924913 0.138573 -0.276676 -0.220869" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.078615 0.0352329 0.001" pos="0.0654503 -0.265912 0.635065" quat="0.675776 0.593912 0.00832119 0.436493" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0638149 0.0271682 0.001" pos="0.210214 -0.615479 0.623496" quat="0.473541 -0.429922 0.000912737 -0.768716" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0508685 0.021603 0.001" pos="-0.252233 -0.790216 0.696993" quat="0.699024 -0.144509 -0.280177 -0.64186" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0995016 0.0305767 0.001" pos="-0.435865 -0.778306 0.708938" quat="0.0875242 0.186928 0.203966 0.956972" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0662909 0.0290905 0.001" pos="-0.0841804 -0.740041 0.811019" quat="0.722183 0.407544 -0.195512 -0.523578" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0973576 0.0401666 0.001" pos="-0.0378863 -0.264881 0.507449" quat="0.465427 -0.217109 0.299983 0.803898" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0902356 0.0337457 0.001" pos="0.197507 -0.369937 0.559099" quat="0.921767 -0.11602 0.271958 0.250846" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0656393 0.0266491 0.001" pos="-0.341429 -0.465444 0.698675" quat="0.546608 -0.202466 0.264627 0.768245" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0472535 0.0203127 0.001" pos="-0.307963 -0.714235 0.626463" quat="0.144993 -0.35085 0.139483 0.914563" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0870432 0.0282387 0.001" pos="0.0601629 -0.770352 0.573135" quat="0.945286 0.0150691 -0.147511 -0.290598" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.110591 0.0411597 0.001" pos="-0.26371 -0.455084 0.858006" quat="0.772642 -0.00797109 -0.263805 0.577381" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0665462 0.0217016 0.001" pos="0.171976 -0.50906 0.676084" quat="0.22719 0.402056 -0.0711227 0.884125" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.109401 0.0394291 0.001" pos="0.00712619 -0.45224 0.678028" quat="-0.0177497 -0.372897 0.206097 -0.90452" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0900392 0.0324993 0.001" pos="-0.251664 -0.558673 0.784036" quat="0.735202 -0.058627 -0.0115485 -0.675209" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0606498 0.0212975 0.001" pos="-0.386769 -0.472099 0.710071" quat="0.399111 -0.264963 0.359543 0.800771" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.111455 0.0435919 0.001" pos="0.133686 -0.513857 0.683424" quat="0.804791 0.173324 -0.42482 -0.376561" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0573444 0.0209154 0.001" pos="-0.174457 -0.636091 0.841589" quat="0.208429 0.224394 -0.17528 0.935672" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.098562 0.0344925 0.001" pos="-0.261847 -0.271224 0.808379" quat="0.569081 -0.160507 -0.0807282 0.802414" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0740946 0.0322574 0.001" pos="-0.308067 -0.512739 0.861953" quat="0.568578 0.409069 0.0406837 0.71255" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.12124 0.05 0.001" pos="-0.070012 -0.807973 0.539065" quat="0.345944 -0.214381 0.424763 -0.808666" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.108345 0.0460095 0.001" pos="0.0513121 -0.282309 0.617695" quat="0.601693 -0.0188363 0.143421 0.78552" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0516933 0.0168561 0.001" pos="0.258828 -0.564454 0.610364" quat="0.872277 -0.0933899 -0.116866 -0.465567" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0590304 0.0221581 0.001" pos="0.291953 -0.522489 0.599596" quat="0.974892 0.127272 0.165714 0.0769818" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0763211 0.0240637 0.001" pos="-0.328335 -0.440618 0.812182" quat="0.492131 -0.117332 -0.49827 -0.704107" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0836153 0.0362161 0.001" pos="-0.33022 -0.823335 0.6485" quat="0.495023 0.325156 -0.157206 -0.79026" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.111462 0.05 0.001" pos="-0.374739 -0.369461 0.74408" quat="0.691286 0.049901 0.238358 0.680308" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.120232 0.037238 0.001" pos="-0.292224 -0.48173 0.875139" quat="0.456894 -0.196239 -0.143133 -0.855717" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.124775 0.05 0.001" pos="0.341086 -0.613595 0.605194" quat="0.754606 0.581829 -0.107225 -0.283808" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0767658 0.0247539 0.001" pos="-0.173264 -0.772904 0.85192" quat="0.7238 -0.313891 0.176197 -0.588677" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0949183 0.042213 0.001" pos="-0.0375883 -0.622555 0.915877" quat="0.880687 -0.254517 -0.342536 0.205622" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0476175 0.0157601 0.001" pos="-0.00553692 -0.748843 0.497605" quat="0.743566 -0.0420137 0.333976 -0.577758" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.110467 0.0490682 0.001" pos="-0.272799 -0.594031 0.844734" quat="0.348273 0.0539826 -0.15401 0.923078" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.124415 0.0430831 0.001" pos="0.174813 -0.645267 0.650444" quat="0.432007 -0.471419 0.049284 -0.767272" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0569138 0.0187941 0.001" pos="-0.235927 -0.29574 0.752353" quat="0.489648 0.400575 -0.354127 0.688751" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.051943 0.0227406 0.001" pos="0.192489 -0.544281 0.632137" quat="0.475602 -0.433016 -0.328939 -0.691447" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0851951 0.0300698 0.001" pos="0.247702 -0.66528 0.605371" quat="0.716002 0.0463519 -0.230251 -0.657401" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0418512 0.0165053 0.001" pos="0.17365 -0.405712 0.660462" quat="0.930042 0.180893 -0.319161 -0.0208771" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.071739 0.0261384 0.001" pos="-0.355208 -0.346808 0.701173" quat="0.0945126 -0.440009 -0.251118 0.856971" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0729162 0.0301353 0.001" pos="-0.365358 -0.440807 0.76836" quat="0.359139 -0.0844623 0.105803 -0.923413" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0688057 0.0271284 0.001" pos="-0.351727 -0.67643 0.668122" quat="0.346067 0.137482 0.511811 0.7742" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.110723 0.0480179 0.001" pos="0.186745 -0.446566 0.687257" quat="0.874396 -0.370081 -0.184358 -0.253938" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0687131 0.0252648 0.001" pos="0.101638 -0.330705 0.590505" quat="0.68384 -0.321144 0.0214412 0.654805" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0691939 0.0211307 0.001" pos="0.0847531 -0.361404 0.689736" quat="0.404353 0.277695 -0.381143 0.783654" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.116225 0.0352486 0.001" pos="0.280368 -0.524235 0.453699" quat="0.872982 0.199351 0.440352 -0.0652134" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0598513 0.0228572 0.001" pos="0.24963 -0.51952 0.629582" quat="0.810944 0.134798 -0.42177 0.382504" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.10517 0.0427051 0.001" pos="-0.21851 -0.560658 0.899953" quat="0.459926 0.411262 0.145606 0.773389" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0880449 0.037523 0.001" pos="0.25251 -0.626581 0.587612" quat="0.866706 0.116687 -0.0940923 -0.475764" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0462389 0.0171162 0.001" pos="-0.362146 -0.617286 0.804086" quat="0.277208 0.0290041 0.416897 -0.865165" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0775272 0.0336376 0.001" pos="-0.14457 -0.690432 0.913737" quat="0.829749 -0.236751 -0.465178 -0.197673" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0706632 0.0235938 0.001" pos="0.138828 -0.361039 0.575909" quat="0.894145 -0.0962879 0.272926 0.341679" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0441107 0.0168953 0.001" pos="0.0426572 -0.324772 0.498608" quat="0.738413 0.110952 0.625515 0.226199" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0955256 0.0352525 0.001" pos="-0.409243 -0.749289 0.615623" quat="0.0947743 0.395023 0.185062 -0.894833" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0559517 0.0176351 0.001" pos="-0.294346 -0.795936 0.678701" quat="0.62422 -0.0685676 0.0123626 -0.778136" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0851389 0.0376014 0.001" pos="-0.291986 -0.856336 0.606709" quat="0.631018 0.360785 0.0826782 -0.681773" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.062971 0.0253047 0.001" pos="-0.383052 -0.555406 0.799705" quat="0.333052 -0.26024 -0.126377 -0.89743" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.1238 0.0439608 0.001" pos="-0.259692 -0.25887 0.772698" quat="0.570864 0.173222 0.361115 0.716732" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0659207 0.0210685 0.001" pos="0.0644852 -0.49858 0.65818" quat="0.258421 -0.389347 0.338743 -0.816628" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0996749 0.0417863 0.001" pos="0.131582 -0.308008 0.554811" quat="0.702892 -0.140302 0.325583 0.616647" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.118889 0.05 0.001" pos="-0.297331 -0.72015 0.842547" quat="0.673255 0.300926 -0.380574 -0.557974" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0529208 0.0230646 0.001" pos="-0.253733 -0.578301 0.892873" quat="0.718466 0.60222 -0.310131 0.157977" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.057626 0.0225218 0.001" pos="0.197805 -0.399637 0.58685" quat="0.69183 -0.617604 0.117524 0.355141" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.115097 0.0437567 0.001" pos="-0.115529 -0.315517 0.550991" quat="0.0702535 -0.117823 0.246458 0.959396" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0721426 0.0221315 0.001" pos="0.0123378 -0.784988 0.485761" quat="0.41683 0.493954 -0.259732 -0.717497" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0612385 0.0210586 0.001" pos="0.149354 -0.421721 0.671282" quat="0.958483 0.0153548 -0.253785 -0.129103" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0481236 0.0194884 0.001" pos="-0.270431 -0.622209 0.854848" quat="0.867037 -0.213292 -0.255238 -0.370954" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.124975 0.05 0.001" pos="0.0731548 -0.325312 0.671941" quat="0.4408 0.357104 0.160459 0.807729" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0917299 0.0370441 0.001" pos="-0.283522 -0.818103 0.728884" quat="0.533429 -0.411454 0.075802 -0.735128" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0531798 0.0176946 0.001" pos="-0.307119 -0.519855 0.766656" quat="0.505388 0.189691 0.058611 -0.839741" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.115354 0.05 0.001" pos="-0.346257 -0.520541 0.880209" quat="-0.140249 -0.628521 0.173387 -0.745137" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0791235 0.0323927 0.001" pos="0.124074 -0.417939 0.708699" quat="0.822258 -0.164502 -0.480681 -0.256469" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0943158 0.0357251 0.001" pos="-0.297944 -0.671846 0.807642" quat="0.102144 -0.115134 0.363308 0.918868" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0767976 0.02886 0.001" pos="0.291891 -0.477627 0.605376" quat="0.922885 0.133731 0.156653 0.325359" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0619014 0.0227681 0.001" pos="-0.123556 -0.59073 0.832307" quat="0.253419 0.627446 0.337567 0.654323" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0769579 0.0301753 0.001" pos="0.0609386 -0.412172 0.697659" quat="0.344389 0.297229 -0.345941 0.820595" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.050879 0.0228953 0.001" pos="-0.330833 -0.412463 0.716801" quat="0.2015 0.242027 0.0919844 -0.944648" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0659089 0.0230024 0.001" pos="0.268725 -0.452184 0.559736" quat="0.706941 0.526089 0.429763 0.196898" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0523319 0.0222029 0.001" pos="-0.263317 -0.8039 0.622265" quat="0.729153 -0.0368856 0.425415 -0.534787" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0688078 0.0268126 0.001" pos="0.150828 -0.401383 0.707777" quat="0.795918 -0.0117656 -0.603814 -0.0422344" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0542411 0.0212437 0.001" pos="0.0416779 -0.368292 0.651515" quat="0.403208 0.222799 -0.116221 0.87993" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0519784 0.0166555 0.001" pos="-0.159825 -0.622781 0.879102" quat="0.605045 0.524594 -0.184449 0.569824" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.122956 0.05 0.001" pos="-0.230645 -0.538976 0.778531" quat="0.39095 -0.0702176 -0.28556 0.872171" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0878297 0.0339301 0.001" pos="0.103547 -0.666307 0.55884" quat="0.906853 0.334319 -0.184833 0.178003" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0804405 0.0250451 0.001" pos="0.0802332 -0.256453 0.491271" quat="0.830697 0.274784 0.44929 0.180482" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0500917 0.0176216 0.001" pos="-0.186799 -0.638332 0.878436" quat="0.603242 0.335028 -0.30951 0.654262" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.080375 0.0316004 0.001" pos="0.241102 -0.443739 0.64466" quat="0.753921 0.0973149 -0.0358044 0.64873" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0614033 0.0259909 0.001" pos="-0.289892 -0.797132 0.713274" quat="0.672759 -0.0131417 -0.344306 -0.654733" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0944143 0.031568 0.001" pos="-0.167777 -0.691089 0.470676" quat="0.182252 0.343358 -0.137506 -0.911033" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0706168 0.0219589 0.001" pos="-0.22545 -0.542574 0.859599" quat="0.908611 -0.187675 -0.363036 0.0860737" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.113676 0.0440187 0.001" pos="0.112906 -0.234763 0.488623" quat="0.889362 -0.181567 0.206955 0.365017" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0651427 0.0270887 0.001" pos="-0.366464 -0.766013 0.631091" quat="0.101251 0.443064 -0.139288 -0.879796" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.105119 0.0350289 0.001" pos="0.214296 -0.346485 0.564707" quat="0.859166 -0.148675 0.27514 0.405004" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.123231 0.0426222 0.001" pos="0.137699 -0.485382 0.712181" quat="0.328425 0.331502 -0.266988 0.843185" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0792975 0.0318685 0.001" pos="-0.287832 -0.307269 0.810195" quat="0.421041 -0.0619204 0.0815707 0.901242" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.051344 0.0201404 0.001" pos="0.196805 -0.574396 0.671909" quat="0.258404 -0.471166 0.150832 -0.829746" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.111558 0.0371675 0.001" pos="-0.431288 -0.649784 0.701715" quat="0.399562 -0.0962706 -0.27064 0.870538" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0597733 0.020145 0.001" pos="-0.365875 -0.750616 0.664246" quat="0.131549 -0.08244 -0.462023 0.873174" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0643343 0.0254692 0.001" pos="0.0646904 -0.338123 0.623304" quat="0.585077 0.0488455 0.1231 0.800091" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0597077 0.0226097 0.001" pos="-0.18333 -0.693415 0.85535" quat="0.172743 -0.0674783 -0.2902 -0.938824" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0410796 0.0163 0.001" pos="-0.161867 -0.69403 0.874837" quat="0.862314 -0.075669 -0.331359 -0.375353" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0711446 0.0232209 0.001" pos="-0.142216 -0.689855 0.905136" quat="0.845455 -0.248122 -0.359833 -0.306856" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0659344 0.0282291 0.001" pos="0.0151904 -0.389047 0.62272" quat="0.214364 0.0292024 -0.275895 0.936524" material="leaf"/>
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
    <body name="avocado" pos="-0.0182301 -0.367551 0.523257" quat="0.998526 0.038012 -0.038737 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0223795 0.0223795 0.0238378" pos="0 0 -0.00706726" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0158071 0.0158071 0.0216111" pos="0 0 0.00929394" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0289051 0.00106996 0.00145014 0.0498253" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00106996 0.00145014 0.0498253 0.00427983 0.00580055 0.0707455" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00427983 0.00580055 0.0707455 0.00962961 0.0130512 0.0916657" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0186701 -0.0236814 0.560811" xyaxes="-0.999999 -0.00127975 0 0.000138934 -0.108563 0.99409" fovy="69.4"/>
  </worldbody>
</mujoco>
