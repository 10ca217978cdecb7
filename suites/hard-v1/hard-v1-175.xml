<mujoco model="hard-v1-175">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.313251" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.313251 -0.0183515 -0.447802 0.460152" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0183515 -0.447802 0.460152 -0.0506015 -0.356569 0.501484" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0506015 -0.356569 0.501484 -0.0433324 -0.285419 0.530673" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0506015 -0.356569 0.501484 -0.0519646 -0.315463 0.549629" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.0183515 -0.447802 0.460152 -0.0869083 -0.405498 0.538145" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.0869083 -0.405498 0.538145 -0.103938 -0.357133 0.607492" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0869083 -0.405498 0.538145 -0.105929 -0.394142 0.608826" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="-0.0183515 -0.447802 0.460152 0.00800196 -0.411895 0.558886" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="0.00800196 -0.411895 0.558886 0.039202 -0.363916 0.602822" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.00800196 -0.411895 0.558886 -0.0155754 -0.378939 0.627717" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.00800196 -0.411895 0.558886 -0.0135075 -0.380328 0.626971" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.313251 -0.0761543 -0.575598 0.567455" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="-0.0761543 -0.575598 0.567455 -0.139028 -0.705213 0.685205" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.139028 -0.705213 0.685205 -0.237706 -0.763366 0.762164" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.139028 -0.705213 0.685205 -0.17243 -0.752243 0.80878" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.139028 -0.705213 0.685205 -0.147326 -0.759492 0.792007" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="-0.0761543 -0.575598 0.567455 -0.20433 -0.600882 0.68832" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.20433 -0.600882 0.68832 -0.256707 -0.646805 0.771915" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.20433 -0.600882 0.68832 -0.257957 -0.565051 0.80354" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.20433 -0.600882 0.68832 -0.301946 -0.626378 0.735071" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.313251 0.113806 -0.586001 0.570763" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.113806 -0.586001 0.570763 0.133016 -0.593519 0.783973" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.133016 -0.593519 0.783973 0.21126 -0.587692 0.908023" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.133016 -0.593519 0.783973 0.101147 -0.630206 0.903561" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.133016 -0.593519 0.783973 0.20466 -0.644779 0.914318" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.113806 -0.586001 0.570763 0.12891 -0.652683 0.741413" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.12891 -0.652683 0.741413 0.0942915 -0.739325 0.852164" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.12891 -0.652683 0.741413 0.192267 -0.698173 0.856576" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.12891 -0.652683 0.741413 0.103695 -0.715627 0.86807" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="0.113806 -0.586001 0.570763 0.238969 -0.568619 0.760599" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.238969 -0.568619 0.760599 0.271241 -0.527445 0.920824" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.238969 -0.568619 0.760599 0.340321 -0.519702 0.862804" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.003" fromto="0.133016 -0.593519 0.783973 0.0825815 -0.372052 0.63745" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0519322 0.0200115 0.001" pos="0.245084 -0.67164 0.830125" quat="0.98916 -0.00622511 0.0446658 0.139747" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.103813 0.0333305 0.001" pos="-0.34378 -0.721675 0.728595" quat="0.201736 -0.113644 0.159678 0.959631" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0676634 0.027162 0.001" pos="0.221568 -0.763984 0.821513" quat="0.820094 -0.21661 0.283194 -0.44758" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.059322 0.0249472 0.001" pos="-0.234021 -0.613791 0.831029" quat="0.71023 0.34713 -0.392316 0.470278" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0980241 0.0316569 0.001" pos="-0.175241 -0.479698 0.634327" quat="0.439271 -0.0203717 -0.216392 -0.871665" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.113808 0.0479257 0.001" pos="-0.333079 -0.721493 0.705904" quat="0.374267 0.182855 0.116043 -0.901678" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0626024 0.0249618 0.001" pos="-0.181176 -0.818549 0.773508" quat="0.634569 0.0181415 0.0992944 -0.766247" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.11783 0.05 0.001" pos="0.0902796 -0.363843 0.706524" quat="0.912314 -0.257186 -0.317488 -0.0272151" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0783449 0.0246013 0.001" pos="0.259128 -0.523084 0.899939" quat="0.161358 0.540332 -0.0537182 0.824087" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0884584 0.0354252 0.001" pos="0.193462 -0.565659 0.977337" quat="0.0569269 -0.347655 0.392078 -0.849806" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.084189 0.0333106 0.001" pos="-0.134059 -0.838586 0.737009" quat="0.742174 -0.0525803 0.18845 -0.641015" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0992684 0.0403999 0.001" pos="0.274356 -0.662163 0.854708" quat="0.931985 -0.103926 0.111254 -0.328978" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0411903 0.0175003 0.001" pos="0.111263 -0.586185 0.936203" quat="0.761954 0.0768099 -0.343852 0.543407" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.116 0.0487075 0.001" pos="0.0205826 -0.615252 0.857648" quat="0.359258 0.0377724 -0.540385 0.759928" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.112114 0.0384126 0.001" pos="0.0401223 -0.531423 0.953558" quat="0.502496 0.070604 -0.296139 0.809206" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0597676 0.0249503 0.001" pos="-0.102908 -0.267016 0.560465" quat="0.141862 0.300262 0.26547 0.905121" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.10649 0.0422923 0.001" pos="0.270514 -0.405958 0.920426" quat="0.682758 -0.175647 -0.174453 0.687427" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.112981 0.0471963 0.001" pos="-0.134071 -0.373174 0.592426" quat="0.0643861 -0.0504206 -0.0161712 0.996519" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.066426 0.0222556 0.001" pos="-0.0506074 -0.255217 0.499207" quat="0.610611 -0.364364 -0.0683085 0.699805" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0487145 0.0203931 0.001" pos="-0.0821538 -0.318777 0.559715" quat="0.705447 -0.338327 -0.102708 0.614273" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0850936 0.0299729 0.001" pos="-0.284049 -0.705664 0.77353" quat="0.660221 -0.160711 -0.212685 -0.702172" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.108687 0.0381832 0.001" pos="-0.225317 -0.362757 0.601908" quat="0.123721 -0.0430613 -0.122841 0.983742" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0797738 0.0242631 0.001" pos="0.138724 -0.682655 0.93322" quat="0.293079 0.362803 -0.408263 0.784729" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0403015 0.015 0.001" pos="0.258364 -0.501842 0.797274" quat="0.605042 0.262244 0.170175 0.732252" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.118144 0.0389758 0.001" pos="0.378291 -0.596752 0.888428" quat="0.708711 -0.666156 0.0711032 -0.221155" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0467328 0.0166538 0.001" pos="-0.00341996 -0.423643 0.667392" quat="0.506449 -0.559199 9.15742e-05 -0.656358" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.117817 0.0436666 0.001" pos="0.305139 -0.640459 0.981806" quat="0.779075 -0.143713 -0.187556 -0.580699" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0514687 0.0231347 0.001" pos="0.0450512 -0.700062 0.856059" quat="0.136696 0.233365 0.0992503 0.957603" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0973227 0.0294285 0.001" pos="-0.214289 -0.34352 0.605938" quat="0.0711087 -0.00835793 -0.225997 0.971493" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0980889 0.0313954 0.001" pos="0.219787 -0.747151 0.878275" quat="0.73083 -0.26814 0.318983 -0.540591" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.11283 0.034669 0.001" pos="0.071202 -0.261637 0.507962" quat="0.971194 -0.122922 0.0230752 0.202831" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0684147 0.0275094 0.001" pos="-0.211769 -0.809035 0.825399" quat="0.801393 0.0412131 -0.500886 -0.32432" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.108305 0.0419196 0.001" pos="-0.242797 -0.715796 0.761668" quat="0.566352 -0.372957 0.055402 -0.732856" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.118871 0.05 0.001" pos="0.0767135 -0.705353 0.905863" quat="0.0570872 -0.400849 0.108709 -0.907879" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0734848 0.0250946 0.001" pos="0.179155 -0.511116 0.921112" quat="0.622512 0.154485 -0.16947 0.74826" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0957534 0.0346287 0.001" pos="0.371663 -0.475098 0.766983" quat="0.906964 0.0126763 0.279833 0.314563" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0884123 0.0284152 0.001" pos="0.252848 -0.623413 0.822064" quat="0.876527 -0.382547 -0.166763 0.239893" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0513115 0.0205698 0.001" pos="0.0872119 -0.761191 0.780079" quat="0.585296 0.00478306 0.354096 -0.729398" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0803948 0.0343917 0.001" pos="-0.113139 -0.248302 0.584053" quat="0.215621 0.296011 -0.0204263 0.930305" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.110149 0.0395513 0.001" pos="0.134039 -0.828338 0.780615" quat="0.748573 -0.235447 0.357375 -0.506444" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0864048 0.0348499 0.001" pos="-0.108166 -0.392913 0.599538" quat="0.0116202 0.00996526 0.271221 -0.962395" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.114831 0.0465994 0.001" pos="0.082211 -0.616681 0.942222" quat="0.461775 0.439333 -0.00510965 0.770535" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0610923 0.0241866 0.001" pos="-0.16234 -0.335935 0.567611" quat="0.210383 -0.185354 -0.289048 0.915333" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0528667 0.0199836 0.001" pos="0.255267 -0.469896 0.884387" quat="0.653964 -0.105666 -0.137613 0.736362" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0560766 0.0194994 0.001" pos="-0.125692 -0.798596 0.779716" quat="0.851104 -0.186118 0.0438866 -0.488934" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0628639 0.0265698 0.001" pos="0.383666 -0.576167 0.844121" quat="0.797618 0.509049 -0.172275 -0.273855" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0449494 0.0157091 0.001" pos="-0.178289 -0.776069 0.685072" quat="0.623841 -0.110623 0.404815 -0.659325" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0858376 0.0313004 0.001" pos="-0.30993 -0.622819 0.830661" quat="0.17259 0.624454 -0.192461 0.737041" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.093576 0.0405084 0.001" pos="0.153339 -0.64282 0.938552" quat="0.483111 0.319057 -0.349231 0.73678" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0842327 0.0358636 0.001" pos="0.288557 -0.456445 0.905737" quat="0.551048 0.133838 -0.363863 0.738944" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0416821 0.0180806 0.001" pos="0.343099 -0.577267 0.838868" quat="0.9083 -0.09267 -0.0697019 -0.401926" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0592186 0.0224417 0.001" pos="-0.106239 -0.462803 0.631273" quat="0.456413 -0.523004 0.291863 -0.658005" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.121612 0.05 0.001" pos="-0.343388 -0.550581 0.834812" quat="0.408139 0.388754 -0.158127 0.810734" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.045523 0.0162741 0.001" pos="0.0789909 -0.727641 0.788038" quat="0.414348 -0.119912 0.484298 -0.761179" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0656559 0.0210315 0.001" pos="-0.31492 -0.607336 0.764563" quat="0.184637 -0.0541065 0.303708 -0.933136" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0839993 0.037578 0.001" pos="-0.114208 -0.373228 0.621399" quat="0.0264997 -0.0339332 -0.0718652 0.996485" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0636001 0.0257786 0.001" pos="0.179315 -0.64917 0.91665" quat="0.543322 0.349867 -0.23604 0.725727" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0828212 0.0354911 0.001" pos="-0.321491 -0.681277 0.663844" quat="0.380334 0.325169 0.028906 -0.865318" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.124335 0.05 0.001" pos="-0.0694001 -0.48691 0.68531" quat="0.499864 -0.178999 -0.271719 -0.802661" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.103408 0.0410665 0.001" pos="0.197347 -0.585498 0.942369" quat="0.882098 0.300961 -0.259058 0.253405" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.104948 0.0420679 0.001" pos="-0.326568 -0.474185 0.770297" quat="0.298904 -0.338369 -0.468845 0.759176" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0656376 0.0250278 0.001" pos="-0.271101 -0.777517 0.693809" quat="0.233315 0.307778 0.131691 -0.912959" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0638529 0.0273525 0.001" pos="0.174213 -0.642545 0.918294" quat="0.954116 -0.127319 -0.221671 -0.155933" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.103211 0.0409772 0.001" pos="0.143122 -0.545952 0.972026" quat="0.732546 0.366142 -0.15417 0.552764" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.12205 0.05 0.001" pos="-0.111669 -0.397155 0.625591" quat="0.268575 -0.454263 -0.0884459 -0.844802" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0451639 0.017803 0.001" pos="0.232199 -0.724181 0.823085" quat="0.943605 0.0506163 0.162039 -0.284239" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.080182 0.0259448 0.001" pos="0.0028731 -0.248255 0.515948" quat="0.886903 -0.0203844 0.147439 0.437321" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0735136 0.0236036 0.001" pos="0.273382 -0.61732 0.910901" quat="0.752195 -0.0811925 -0.258645 -0.600595" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0697931 0.0306807 0.001" pos="-0.114402 -0.333427 0.604115" quat="0.0786523 -0.354455 0.0931337 -0.927093" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0667142 0.0227533 0.001" pos="0.143324 -0.798081 0.833621" quat="0.835889 0.28311 -0.100825 -0.459317" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0872103 0.0280823 0.001" pos="0.191569 -0.670358 0.902365" quat="0.934153 -0.144852 -0.144036 -0.292626" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0444053 0.015 0.001" pos="0.00621378 -0.436719 0.634146" quat="0.750423 0.0774455 -0.529119 -0.388458" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.11881 0.0370634 0.001" pos="0.186164 -0.817387 0.860586" quat="0.850052 -0.278997 0.127733 -0.428084" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0938124 0.0317248 0.001" pos="0.133465 -0.534683 0.948457" quat="0.381835 0.316417 -0.219686 0.840131" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.060329 0.0229849 0.001" pos="-0.272734 -0.760565 0.698476" quat="0.133917 0.293434 0.160768 -0.9328" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0408162 0.0175615 0.001" pos="0.0823624 -0.731626 0.799761" quat="0.357281 0.286481 -0.340232 -0.821292" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.115161 0.0430155 0.001" pos="-0.150377 -0.872803 0.778091" quat="0.747715 0.0550908 -0.00292235 -0.661724" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0887603 0.0312812 0.001" pos="-0.179599 -0.407216 0.649025" quat="0.105887 -0.332032 0.327507 -0.878227" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0702364 0.0227851 0.001" pos="-0.0388999 -0.356032 0.645158" quat="0.909828 0.255754 -0.153079 0.288738" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0446026 0.0194535 0.001" pos="0.276152 -0.578809 0.950657" quat="0.676296 -0.289521 -0.0822302 -0.672339" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0447966 0.0164369 0.001" pos="-0.218839 -0.770493 0.777199" quat="0.227545 0.089137 -0.0674323 -0.967332" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0802744 0.032639 0.001" pos="-0.190007 -0.825085 0.701334" quat="0.685606 -0.0212788 0.169292 -0.707694" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0904748 0.0386261 0.001" pos="0.366711 -0.536529 0.745802" quat="0.85206 0.45025 0.260317 -0.059186" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0573555 0.021362 0.001" pos="-0.134908 -0.808951 0.791949" quat="0.823021 0.204662 -0.163943 -0.503858" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.122503 0.0415967 0.001" pos="0.387061 -0.545841 0.82038" quat="0.99897 -0.0257863 -0.0201228 0.031434" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.086437 0.0300136 0.001" pos="-0.162227 -0.408165 0.672973" quat="0.316593 -0.335341 -0.083841 -0.883338" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.110753 0.0336336 0.001" pos="0.374074 -0.593106 0.951284" quat="0.923437 0.236925 -0.191109 -0.233684" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.066915 0.0226326 0.001" pos="0.207523 -0.581888 0.916352" quat="0.260202 -0.324914 0.0515303 -0.907783" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0529691 0.0168449 0.001" pos="-0.115074 -0.757244 0.844906" quat="0.959696 -0.0301315 -0.275444 -0.0469802" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0592215 0.025702 0.001" pos="0.252708 -0.542239 0.870259" quat="0.875892 -0.330526 -0.0180066 0.351058" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0502194 0.0201749 0.001" pos="-0.285887 -0.739307 0.731303" quat="0.221492 -0.0634618 0.568951 0.789436" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.11315 0.040478 0.001" pos="0.0196839 -0.634983 0.907245" quat="0.329926 0.214965 -0.131724 0.909719" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0988448 0.0306086 0.001" pos="0.28786 -0.487145 0.952502" quat="0.290171 0.47281 -0.159757 0.816535" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.123015 0.05 0.001" pos="0.338696 -0.393907 0.823871" quat="0.717698 0.227648 0.282728 0.594265" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0746682 0.0274443 0.001" pos="0.274289 -0.597389 0.896532" quat="0.946584 -0.228481 -0.0632353 0.218577" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0534062 0.0237847 0.001" pos="0.204228 -0.764634 0.845653" quat="0.744145 0.183509 -0.0506209 -0.64032" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.107774 0.0351327 0.001" pos="-0.375755 -0.645821 0.741917" quat="0.0022672 -0.123149 -0.0142866 0.992283" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.12481 0.0471392 0.001" pos="0.383587 -0.474099 0.862225" quat="0.962303 0.113529 0.0546403 0.241038" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0563366 0.0210699 0.001" pos="0.159363 -0.644279 0.898323" quat="0.583962 -0.159348 -0.308152 -0.733921" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.052895 0.0165179 0.001" pos="-0.195202 -0.807542 0.771864" quat="0.746159 -0.271951 -0.0661147 -0.604085" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.108333 0.0426559 0.001" pos="0.0880636 -0.319542 0.609181" quat="0.862105 0.328742 0.00860549 0.385524" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0517326 0.0172036 0.001" pos="-0.186596 -0.790419 0.741908" quat="0.495224 0.196432 -0.141158 -0.834411" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0497461 0.0196234 0.001" pos="-0.174937 -0.621958 0.754215" quat="0.894058 -0.0723133 -0.419363 -0.139878" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0938363 0.0286774 0.001" pos="-0.343476 -0.564489 0.814383" quat="0.382726 0.403401 -0.0800541 0.827272" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0670808 0.0221822 0.001" pos="-0.155394 -0.34259 0.569473" quat="0.370316 -0.0699657 -0.0952121 0.921361" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0840727 0.0302376 0.001" pos="-0.213264 -0.800654 0.850637" quat="0.789446 -0.0115395 -0.56199 -0.246594" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.043336 0.0167188 0.001" pos="0.296484 -0.554263 0.8822" quat="0.555776 -0.343229 -0.4929 -0.574767" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0649143 0.0218253 0.001" pos="0.144687 -0.65273 0.881316" quat="0.390215 -0.470076 0.179714 -0.771014" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.106129 0.0370201 0.001" pos="-0.236971 -0.883712 0.748436" quat="0.694122 0.14571 -0.0656983 -0.701888" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.122627 0.0475546 0.001" pos="0.336746 -0.626562 0.886128" quat="0.979479 0.171905 0.0954857 0.0441917" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0813282 0.0246661 0.001" pos="-0.123665 -0.679131 0.828278" quat="0.756236 0.194055 -0.340179 0.524145" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0820932 0.029158 0.001" pos="0.270172 -0.627846 0.839056" quat="0.992415 -0.0245683 0.119387 -0.0159683" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0943243 0.0288066 0.001" pos="0.200772 -0.754182 0.883856" quat="0.568169 -0.779149 0.089852 -0.249074" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0794342 0.0270589 0.001" pos="-0.098331 -0.808856 0.714203" quat="0.798354 0.308288 -0.114148 -0.504539" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0609113 0.0196342 0.001" pos="0.108978 -0.640648 0.878374" quat="0.561932 0.402222 -0.122635 0.712328" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0938186 0.0300711 0.001" pos="-0.154526 -0.323926 0.549218" quat="0.103357 0.119147 -0.187357 0.969546" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0551498 0.0243303 0.001" pos="0.143519 -0.66091 0.881447" quat="0.85457 0.0280272 -0.41139 0.315725" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.117568 0.0353362 0.001" pos="-0.177171 -0.466263 0.776072" quat="0.833643 -0.0765064 -0.190523 0.512725" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0648139 0.0240265 0.001" pos="0.270235 -0.597268 0.857639" quat="0.905418 -0.393073 0.159914 0.011789" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.048987 0.0214052 0.001" pos="0.14031 -0.733832 0.848774" quat="0.446774 -0.17779 -0.0741082 -0.873666" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.045108 0.0177771 0.001" pos="0.123436 -0.744462 0.767201" quat="0.754436 0.0642307 0.165792 -0.631834" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0654063 0.0276292 0.001" pos="-0.245095 -0.607887 0.84131" quat="0.506824 0.561546 -0.144719 0.637849" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0970804 0.0368656 0.001" pos="-0.25319 -0.745905 0.823988" quat="0.00735081 0.164134 0.297774 0.940392" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.101399 0.0372481 0.001" pos="0.384463 -0.450593 0.787064" quat="0.832876 -0.2971 0.117634 0.451897" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0586526 0.0230546 0.001" pos="-0.121783 -0.301156 0.555244" quat="0.148615 0.0523964 -0.200114 0.967017" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.104281 0.0436962 0.001" pos="0.323385 -0.632974 0.906338" quat="0.741197 0.467734 -0.409733 -0.252925" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.055924 0.0250392 0.001" pos="-0.235115 -0.791152 0.694673" quat="0.184556 0.484822 -0.424385 -0.742148" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.114462 0.0435493 0.001" pos="0.363199 -0.436852 0.91097" quat="0.903614 -0.19656 -0.0402076 0.378456" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0986618 0.0308091 0.001" pos="-0.316835 -0.736248 0.755036" quat="0.650168 -0.0510876 -0.0826293 -0.753554" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0809575 0.0260545 0.001" pos="-0.0303929 -0.305392 0.57318" quat="0.591336 -0.106263 0.0574562 0.797326" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0601947 0.0180804 0.001" pos="-0.0799115 -0.289568 0.587448" quat="0.809404 -0.026837 0.12603 0.572941" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0400855 0.0154436 0.001" pos="-0.269063 -0.518013 0.780935" quat="0.581226 0.0326258 0.174643 0.794111" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0859705 0.0326841 0.001" pos="0.376964 -0.431984 0.828775" quat="0.824175 -0.0468019 0.173966 0.536917" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0835688 0.0280625 0.001" pos="-0.260487 -0.657123 0.822071" quat="0.591743 -0.239764 -0.141023 -0.756614" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.110923 0.038754 0.001" pos="-0.314616 -0.742242 0.782733" quat="0.652403 -0.155121 -0.11586 -0.732723" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.104224 0.035341 0.001" pos="-0.280959 -0.661281 0.744903" quat="0.33681 0.052345 -0.108674 0.933814" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0724251 0.0224078 0.001" pos="-0.331254 -0.528296 0.776581" quat="0.233197 -0.120374 0.0539194 0.963443" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.068237 0.0257759 0.001" pos="0.047599 -0.799287 0.818588" quat="0.364252 0.293253 -0.154397 -0.870336" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0761061 0.0260945 0.001" pos="0.189783 -0.628304 0.909685" quat="0.652455 0.299015 -0.224752 0.659074" material="leaf"/>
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
    <body name="avocado" pos="0.0491753 -0.347009 0.533651" quat="0.995396 0.028757 0.0914322 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0199062 0.0199062 0.0320175" pos="0 0 -0.000393963" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0195954 0.0195954 0.0318934" pos="0 0 0.000518089" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0304115 0.00153579 -0.00209814 0.0567431" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00153579 -0.00209814 0.0567431 0.00614318 -0.00839256 0.0830748" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00614318 -0.00839256 0.0830748 0.0138221 -0.0188833 0.109406" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0194361 -0.00687639 0.5738" xyaxes="-0.996199 -0.087102 0 0.0101724 -0.116344 0.993157" fovy="69.4"/>
  </worldbody>
</mujoco>
