<mujoco model="hard-v1-191">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.2826" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.2826 -0.0333062 -0.393229 0.497144" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0333062 -0.393229 0.497144 -0.129723 -0.354324 0.615606" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.129723 -0.354324 0.615606 -0.228044 -0.330315 0.687949" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.129723 -0.354324 0.615606 -0.143114 -0.330347 0.710053" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.129723 -0.354324 0.615606 -0.153219 -0.303655 0.688993" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.0333062 -0.393229 0.497144 -0.0055292 -0.29663 0.607572" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0055292 -0.29663 0.607572 -0.00222222 -0.276977 0.656463" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.0055292 -0.29663 0.607572 0.00183368 -0.267546 0.621571" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.0055292 -0.29663 0.607572 0.0158505 -0.27815 0.660405" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.2826 -0.0941803 -0.60614 0.510443" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.0069282" fromto="-0.0941803 -0.60614 0.510443 -0.235308 -0.726799 0.617031" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.235308 -0.726799 0.617031 -0.275269 -0.762706 0.715141" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.235308 -0.726799 0.617031 -0.326825 -0.753279 0.688771" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="-0.235308 -0.726799 0.617031 -0.286462 -0.765553 0.701596" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="-0.0941803 -0.60614 0.510443 -0.117627 -0.652526 0.675459" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.117627 -0.652526 0.675459 -0.184757 -0.720681 0.772136" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.117627 -0.652526 0.675459 -0.0946527 -0.682412 0.782568" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.0941803 -0.60614 0.510443 -0.105125 -0.697852 0.648158" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.105125 -0.697852 0.648158 -0.101826 -0.796731 0.725434" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.105125 -0.697852 0.648158 -0.0786508 -0.793689 0.718386" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.105125 -0.697852 0.648158 -0.0832258 -0.71251 0.755147" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.2826 0.143182 -0.576919 0.49479" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="0.143182 -0.576919 0.49479 0.203578 -0.551838 0.644079" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.203578 -0.551838 0.644079 0.271117 -0.511043 0.728295" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.203578 -0.551838 0.644079 0.2413 -0.575444 0.736088" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.143182 -0.576919 0.49479 0.190834 -0.611649 0.650461" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.190834 -0.611649 0.650461 0.266065 -0.639079 0.715348" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.190834 -0.611649 0.650461 0.177181 -0.644182 0.778552" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.143182 -0.576919 0.49479 0.232921 -0.539641 0.619638" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.232921 -0.539641 0.619638 0.250748 -0.496387 0.702341" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.232921 -0.539641 0.619638 0.276087 -0.558766 0.728262" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.232921 -0.539641 0.619638 0.30919 -0.478052 0.680296" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.003" fromto="0.246433 -0.506857 0.682321 0.000100167 -0.365231 0.661348" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.07611 0.0234288 0.001" pos="-0.182579 -0.406549 0.728884" quat="0.450412 -0.256524 0.0264337 -0.854766" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0931205 0.033518 0.001" pos="-0.243633 -0.859489 0.692813" quat="0.754308 -0.173785 0.126449 -0.620345" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0609578 0.0193436 0.001" pos="0.207307 -0.562401 0.750739" quat="0.011182 -0.334541 0.126111 -0.933838" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.107783 0.0401479 0.001" pos="0.318181 -0.740519 0.670394" quat="0.834046 -0.136186 0.290732 -0.44866" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0671716 0.0232096 0.001" pos="-0.229321 -0.769331 0.754657" quat="0.880775 0.174324 -0.439561 0.0251663" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0403695 0.015 0.001" pos="-0.216621 -0.693615 0.728995" quat="0.010046 -0.109619 -0.288848 0.951026" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.106012 0.0459591 0.001" pos="0.345564 -0.571066 0.681126" quat="0.996928 -0.0202874 0.0729 -0.0202174" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.102776 0.0459645 0.001" pos="-0.290366 -0.671136 0.788358" quat="0.22289 -0.0443992 -0.477986 0.848456" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0945552 0.0350382 0.001" pos="0.39087 -0.523348 0.636791" quat="0.927637 0.325043 0.075148 -0.167897" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.106342 0.0381342 0.001" pos="0.306875 -0.400553 0.69312" quat="0.606014 -0.529235 -0.236524 0.544715" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.108553 0.0451452 0.001" pos="-0.23468 -0.416538 0.764327" quat="0.502706 -0.38678 -0.132517 -0.761661" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.109408 0.0433884 0.001" pos="0.0887439 -0.726843 0.764206" quat="0.366703 0.0663567 -0.154049 -0.915093" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0901736 0.0337271 0.001" pos="-0.0727592 -0.593462 0.83424" quat="0.757683 0.173203 -0.186865 0.600831" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0475789 0.0161009 0.001" pos="0.311713 -0.60633 0.693265" quat="0.939641 -0.184596 0.0857578 0.275037" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0836958 0.0309899 0.001" pos="0.188006 -0.528773 0.804808" quat="0.40473 0.257297 -0.348111 0.805488" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.100167 0.0411133 0.001" pos="0.249819 -0.557686 0.784105" quat="0.578502 0.675334 0.0839892 0.449673" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0870327 0.0266739 0.001" pos="0.307132 -0.50846 0.695803" quat="0.905899 -0.316403 -0.133022 0.248077" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0721552 0.0275846 0.001" pos="0.192161 -0.643028 0.740388" quat="0.498047 -0.1376 -0.0528881 -0.854528" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0854951 0.0267527 0.001" pos="-0.252288 -0.849591 0.666716" quat="0.7536 -0.0152933 0.0201191 -0.656847" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.104614 0.0394266 0.001" pos="0.286363 -0.681502 0.705302" quat="0.901374 0.315765 -0.197804 -0.220662" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.115557 0.0412337 0.001" pos="0.205701 -0.767749 0.764611" quat="0.715148 -0.301742 0.233386 -0.585701" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0475666 0.0198134 0.001" pos="-0.27579 -0.827195 0.702595" quat="0.764924 0.0133053 -0.0216323 -0.64362" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0785677 0.0267165 0.001" pos="-0.0636007 -0.353019 0.753854" quat="0.896093 0.349164 -0.272508 -0.0290177" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0585668 0.0252493 0.001" pos="-0.113098 -0.619672 0.809068" quat="0.606297 0.172825 -0.264566 0.729754" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0801181 0.0307232 0.001" pos="0.0829645 -0.303763 0.687425" quat="0.95793 0.175822 -0.200823 -0.10548" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.123169 0.0380417 0.001" pos="0.306796 -0.460199 0.742451" quat="0.842308 0.273306 -0.0132338 0.464377" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0551948 0.0172901 0.001" pos="-0.12607 -0.803532 0.650826" quat="0.535378 0.228585 0.144724 -0.800109" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0713883 0.0270014 0.001" pos="-0.142069 -0.820364 0.770631" quat="0.0638363 -0.358987 0.271697 -0.890637" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0889401 0.036021 0.001" pos="-0.00540668 -0.657121 0.723186" quat="0.968759 0.243533 -0.0247171 0.0398375" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0564549 0.0224396 0.001" pos="-0.0513407 -0.626924 0.762447" quat="0.921797 0.124287 -0.114205 0.348999" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0783161 0.0256446 0.001" pos="-0.103413 -0.775316 0.782518" quat="0.671316 0.0489371 -0.0533705 -0.737626" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0735837 0.0296945 0.001" pos="-0.236814 -0.277877 0.675048" quat="0.0912603 -0.140821 -0.472554 0.865179" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0752732 0.033437 0.001" pos="0.320955 -0.639006 0.648522" quat="0.947824 0.137319 0.275462 -0.0830291" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0622488 0.0193433 0.001" pos="-0.10375 -0.785071 0.760078" quat="0.581525 -0.20049 0.119591 -0.779314" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0907473 0.0337341 0.001" pos="-0.223146 -0.756951 0.781976" quat="0.882088 -0.0218291 -0.470287 0.0165871" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.11101 0.0365045 0.001" pos="-0.136416 -0.574061 0.81552" quat="0.55932 0.235782 -0.193464 0.770805" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0661934 0.0278709 0.001" pos="-0.268197 -0.718234 0.761302" quat="0.739469 0.19897 -0.425846 0.481925" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0844344 0.0341713 0.001" pos="-0.0561241 -0.7632 0.745678" quat="0.781747 0.335068 -0.15501 -0.502566" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0463696 0.015 0.001" pos="0.230512 -0.47529 0.746671" quat="0.449712 0.25176 -0.125777 0.847677" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.106311 0.0474086 0.001" pos="-0.127467 -0.6406 0.828718" quat="0.61668 0.440996 -0.371983 0.535591" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0467943 0.015 0.001" pos="-0.140216 -0.333034 0.741256" quat="0.738849 -0.238379 -0.436017 -0.455155" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0668519 0.0260879 0.001" pos="-0.0985653 -0.755717 0.775657" quat="0.223334 0.61879 -0.205109 0.724673" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0829892 0.035686 0.001" pos="-0.224517 -0.394268 0.751045" quat="0.45712 -0.465185 -0.0871044 -0.753032" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0831784 0.0339792 0.001" pos="-0.323632 -0.692031 0.754999" quat="0.408828 0.378894 0.0987492 0.824347" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.119555 0.0469639 0.001" pos="-0.215293 -0.872301 0.674366" quat="0.764149 -0.248033 0.137576 -0.579335" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.112048 0.0368278 0.001" pos="0.0673559 -0.171627 0.64226" quat="0.850683 -0.223972 -0.0585493 0.471961" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0930565 0.0335286 0.001" pos="-0.0578374 -0.297489 0.737037" quat="0.141866 -0.372699 -0.106607 -0.910826" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0828908 0.0332636 0.001" pos="-0.289563 -0.856952 0.697928" quat="0.644992 0.0535746 0.0422442 -0.761137" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.108797 0.0447897 0.001" pos="0.37639 -0.573291 0.720114" quat="0.941692 -0.219936 0.0784666 -0.242257" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0673737 0.0293017 0.001" pos="-0.30231 -0.793791 0.623797" quat="0.396105 -0.0658669 0.450035 -0.797641" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0593555 0.0201086 0.001" pos="-0.0534581 -0.752384 0.762742" quat="0.849761 -0.0239104 -0.519662 0.0853572" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0648148 0.0282973 0.001" pos="0.286282 -0.45045 0.683821" quat="0.782547 -0.268627 0.0206843 0.561278" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.114808 0.0401399 0.001" pos="-0.105489 -0.90098 0.650426" quat="0.62957 0.0163226 0.398509 -0.666758" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0847641 0.0352303 0.001" pos="0.0852093 -0.232453 0.582231" quat="0.95834 -0.0552608 0.186524 0.209142" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.100906 0.0312113 0.001" pos="0.0249522 -0.767899 0.70336" quat="0.994681 -0.0628181 -0.0547814 -0.0605126" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0762151 0.0251998 0.001" pos="0.323136 -0.578685 0.755881" quat="0.894254 -0.0281956 -0.177562 -0.409861" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0771868 0.0273293 0.001" pos="-0.0586189 -0.789078 0.70019" quat="0.810618 0.202836 -0.154615 -0.527115" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0509137 0.0208945 0.001" pos="0.15009 -0.703771 0.774861" quat="0.541543 8.57237e-05 0.0302194 -0.840129" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.114478 0.0365069 0.001" pos="0.231329 -0.409662 0.733166" quat="0.457183 0.326122 -0.0597659 0.825262" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.116103 0.0422602 0.001" pos="0.0348586 -0.383421 0.7362" quat="0.756527 -0.0126671 -0.373104 -0.536936" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0935769 0.0293857 0.001" pos="0.269879 -0.56967 0.79111" quat="0.706691 0.264009 -0.348879 0.556031" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0582728 0.0202503 0.001" pos="-0.112064 -0.752665 0.758383" quat="-0.209289 0.552235 0.28922 0.753384" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0760512 0.0306615 0.001" pos="-0.174085 -0.36745 0.742164" quat="0.442132 -0.400988 -0.151761 -0.787843" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.098503 0.0401523 0.001" pos="-0.270039 -0.355162 0.586523" quat="0.148332 0.261616 0.303794 -0.904026" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.077404 0.0261535 0.001" pos="-0.237606 -0.240113 0.70018" quat="0.542203 0.379373 0.333657 0.67139" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0602873 0.0183756 0.001" pos="0.28895 -0.678868 0.659307" quat="0.882467 -0.136639 0.327426 -0.308828" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.094189 0.0322802 0.001" pos="0.169397 -0.576631 0.704993" quat="0.256663 -0.367654 -0.105672 -0.887574" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.120668 0.05 0.001" pos="-0.13842 -0.836238 0.736473" quat="0.780613 -0.0585933 0.107413 -0.612922" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0897385 0.0332758 0.001" pos="0.182492 -0.736525 0.728744" quat="0.705107 0.0579146 -0.0509569 -0.704892" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0839622 0.027297 0.001" pos="-0.082389 -0.776744 0.765098" quat="0.735032 0.186384 -0.124926 -0.63983" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0758672 0.0326927 0.001" pos="0.318309 -0.396884 0.641159" quat="0.737582 -0.0974643 0.204296 0.636189" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0935727 0.0353157 0.001" pos="0.347601 -0.442906 0.590924" quat="0.864452 -0.198033 0.293524 0.35686" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0977706 0.0410985 0.001" pos="0.131436 -0.54668 0.793175" quat="0.528231 0.0440429 -0.346051 0.774133" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.081825 0.0352461 0.001" pos="0.00747548 -0.814076 0.689694" quat="0.977938 0.0657472 0.0966451 -0.173129" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0494261 0.0169308 0.001" pos="-0.152387 -0.801729 0.765048" quat="-0.0153589 -0.32767 0.161998 -0.930673" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0999308 0.0392621 0.001" pos="0.376623 -0.54169 0.74217" quat="0.903989 -0.00129118 -0.318334 -0.285421" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0862106 0.0278933 0.001" pos="-0.0256745 -0.791524 0.741181" quat="0.832889 -0.325089 0.158013 -0.419101" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0708329 0.0247412 0.001" pos="0.235162 -0.512673 0.806218" quat="0.11436 -0.526759 -0.161441 -0.82667" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0998473 0.0411956 0.001" pos="-0.366647 -0.856205 0.658965" quat="0.522037 0.220224 -0.104645 -0.81733" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.111725 0.0358918 0.001" pos="0.356468 -0.579333 0.660369" quat="0.893241 -0.356411 0.0714197 0.264559" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0996826 0.035154 0.001" pos="-0.326422 -0.833334 0.621023" quat="0.30731 0.356012 -0.355373 -0.807791" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0755999 0.0316095 0.001" pos="-0.0875036 -0.800071 0.747804" quat="0.67619 0.198074 -0.276531 -0.653502" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.12449 0.0475973 0.001" pos="-0.380862 -0.839347 0.671857" quat="0.326823 -0.0488849 0.50189 -0.799314" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.119422 0.0437633 0.001" pos="-0.0714581 -0.761855 0.805184" quat="0.650083 -0.619537 -0.0252413 -0.439237" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.103207 0.0441208 0.001" pos="-0.260114 -0.667194 0.773212" quat="0.581151 0.436923 -0.058181 0.684088" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0849227 0.0370088 0.001" pos="0.259537 -0.42038 0.700824" quat="0.71158 0.0917573 0.153384 0.679491" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0943287 0.0417477 0.001" pos="-0.271246 -0.663132 0.806203" quat="0.318165 -0.0567748 -0.617618 0.717005" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0931586 0.0372438 0.001" pos="-0.142929 -0.876485 0.691713" quat="0.379943 0.241856 -0.225392 -0.863914" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0975561 0.0298826 0.001" pos="-0.296841 -0.656792 0.71778" quat="0.136744 0.59782 0.442931 0.654006" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.078763 0.0307096 0.001" pos="-0.0777385 -0.222123 0.665397" quat="0.311058 -0.023346 -0.222479 0.923689" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0665316 0.0299358 0.001" pos="-0.0512967 -0.215749 0.644068" quat="0.443146 -0.0850187 -0.149399 0.879814" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0564305 0.0224589 0.001" pos="0.305432 -0.544073 0.738371" quat="0.891582 -0.392423 -0.105827 0.199715" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0454119 0.0166441 0.001" pos="-0.0473773 -0.774932 0.693892" quat="0.980564 -0.0374527 -0.0194161 -0.191608" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.115554 0.0386218 0.001" pos="-0.378099 -0.679422 0.718377" quat="0.211061 0.279621 0.52079 0.778487" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.103257 0.0422753 0.001" pos="0.277213 -0.44348 0.785623" quat="0.187594 0.588641 0.0209853 0.786047" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0407143 0.0176851 0.001" pos="0.331264 -0.554614 0.721753" quat="0.768966 -0.635506 0.021341 0.0660927" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0631779 0.0226111 0.001" pos="-0.0539016 -0.730312 0.737291" quat="0.886056 0.185839 -0.407116 0.120937" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0480787 0.0155956 0.001" pos="0.279146 -0.460834 0.658086" quat="0.829491 0.292128 0.286659 0.380043" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0427197 0.0164212 0.001" pos="-0.139349 -0.779479 0.757188" quat="-0.0112559 0.423636 0.0486956 0.904453" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.105769 0.0393882 0.001" pos="-0.350793 -0.852072 0.685223" quat="0.385987 0.195794 -0.131489 -0.891846" material="leaf"/>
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
    <body name="avocado" pos="0.0102844 -0.364039 0.575913" quat="0.994274 0.0802689 -0.070544 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0209773 0.0209773 0.0278457" pos="0 0 -0.0034473" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0180095 0.0180095 0.0267595" pos="0 0 0.00453343" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.029293 0.000212828 0.00139734 0.0478961" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000212828 0.00139734 0.0478961 0.000851312 0.00558935 0.0664993" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.000851312 0.00558935 0.0664993 0.00191545 0.012576 0.0851024" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0311522 -0.0559339 0.610638" xyaxes="-0.997714 0.0675748 0 -0.00755095 -0.111487 0.993737" fovy="69.4"/>
  </worldbody>
</mujoco>
