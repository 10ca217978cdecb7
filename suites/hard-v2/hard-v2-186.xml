<mujoco model="hard-v2-186">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.297833" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.297833 -0.0323892 -0.636438 0.457845" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0323892 -0.636438 0.457845 -0.096966 -0.678577 0.58977" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.096966 -0.678577 0.58977 -0.168267 -0.721668 0.654397" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.096966 -0.678577 0.58977 -0.131167 -0.675653 0.699423" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.0323892 -0.636438 0.457845 -0.0388716 -0.760507 0.498296" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.0388716 -0.760507 0.498296 -0.0821889 -0.852787 0.495114" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0388716 -0.760507 0.498296 -0.00810111 -0.84357 0.526871" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.0388716 -0.760507 0.498296 -0.026207 -0.849689 0.50385" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.297833 0.12472 -0.509715 0.511053" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.12472 -0.509715 0.511053 0.189254 -0.440334 0.633088" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.189254 -0.440334 0.633088 0.23112 -0.367373 0.694245" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.189254 -0.440334 0.633088 0.274591 -0.396268 0.680237" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.189254 -0.440334 0.633088 0.183575 -0.372697 0.713547" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.12472 -0.509715 0.511053 0.228298 -0.440747 0.619427" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.228298 -0.440747 0.619427 0.271968 -0.410044 0.726837" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.228298 -0.440747 0.619427 0.310611 -0.430177 0.692142" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.228298 -0.440747 0.619427 0.252174 -0.395317 0.734314" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.12472 -0.509715 0.511053 0.193873 -0.443726 0.644787" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.193873 -0.443726 0.644787 0.194512 -0.387132 0.746482" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.193873 -0.443726 0.644787 0.22787 -0.364225 0.703131" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.193873 -0.443726 0.644787 0.190267 -0.394019 0.744487" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.297833 -0.0591417 -0.473326 0.4473" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="-0.0591417 -0.473326 0.4473 -0.0673059 -0.407178 0.553802" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.0673059 -0.407178 0.553802 -0.0966599 -0.336668 0.605675" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.0673059 -0.407178 0.553802 -0.0381902 -0.366095 0.610422" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="-0.0591417 -0.473326 0.4473 -0.0625837 -0.390316 0.537752" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.0625837 -0.390316 0.537752 -0.0986363 -0.347691 0.589467" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.0625837 -0.390316 0.537752 -0.0597438 -0.301527 0.575887" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.0591417 -0.473326 0.4473 -0.145637 -0.459852 0.516146" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.145637 -0.459852 0.516146 -0.183343 -0.423049 0.568404" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.145637 -0.459852 0.516146 -0.190557 -0.407621 0.567464" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.145637 -0.459852 0.516146 -0.229837 -0.45803 0.542726" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.003" fromto="0.183575 -0.372697 0.713547 -0.0184406 -0.302929 0.678065" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.120827 0.0481089 0.001" pos="-0.203214 -0.289828 0.524934" quat="0.292928 -0.170963 0.288355 0.895442" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0486237 0.016929 0.001" pos="0.251198 -0.419269 0.732288" quat="0.970408 -0.0762344 -0.20985 -0.0919731" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0550252 0.0181625 0.001" pos="0.210969 -0.461455 0.715115" quat="0.360265 -0.335207 -0.190553 -0.849432" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.109087 0.0389831 0.001" pos="-0.124818 -0.911613 0.582502" quat="0.406355 -0.367969 -0.110874 -0.828964" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0580886 0.0237102 0.001" pos="0.0493814 -0.850826 0.571424" quat="0.873342 0.361265 -0.318082 0.0747382" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.040218 0.0168613 0.001" pos="-0.0554599 -0.893283 0.468757" quat="0.85431 0.110392 0.220216 -0.457682" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0596146 0.0243151 0.001" pos="-0.131712 -0.411145 0.600836" quat="0.675631 0.523165 -0.260609 0.449337" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.123472 0.05 0.001" pos="-0.27445 -0.635702 0.676968" quat="0.338067 0.0479548 -0.108641 0.9336" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0408407 0.0151523 0.001" pos="0.176814 -0.352672 0.694988" quat="0.375786 0.0271829 -0.193044 0.905969" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.102873 0.037198 0.001" pos="-0.219369 -0.31253 0.504047" quat="0.599265 -0.136608 0.280858 0.737114" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0827317 0.0360251 0.001" pos="-0.209497 -0.497364 0.612346" quat="0.492902 -0.206909 -0.361594 -0.763862" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.11655 0.05 0.001" pos="0.306279 -0.348405 0.713794" quat="0.931227 -0.30416 -0.147216 0.136494" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0715412 0.0320696 0.001" pos="0.246027 -0.309527 0.724745" quat="0.666166 -0.143898 -0.0742664 0.728012" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0814252 0.025296 0.001" pos="-0.262302 -0.453572 0.608257" quat="0.3195 -0.109439 -0.423971 -0.840352" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.113107 0.0398877 0.001" pos="-0.173342 -0.244205 0.590754" quat="0.20433 0.121967 0.27251 0.932261" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.109535 0.0431174 0.001" pos="-0.104534 -0.249957 0.52201" quat="0.281278 -0.607643 -0.348541 0.655875" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0539952 0.0187917 0.001" pos="0.236837 -0.380534 0.756699" quat="0.906921 0.251943 -0.336261 0.0307926" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0401425 0.0163243 0.001" pos="-0.165734 -0.708726 0.707939" quat="0.271434 0.670287 -0.101577 0.68317" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0812194 0.0319404 0.001" pos="0.227058 -0.32872 0.751891" quat="0.514528 -0.0434281 -0.32007 0.794311" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0839287 0.0350495 0.001" pos="0.283791 -0.407829 0.751253" quat="0.980887 0.073262 -0.179632 0.014993" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0625337 0.0235772 0.001" pos="0.13226 -0.421521 0.732836" quat="0.169706 -0.354296 -0.0470933 -0.918399" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.123264 0.0387235 0.001" pos="0.326903 -0.378474 0.745421" quat="0.899851 0.411981 -0.0592386 0.130503" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0784961 0.0303433 0.001" pos="0.332875 -0.350969 0.722103" quat="0.966508 -0.010094 0.0516627 0.251178" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.122074 0.05 0.001" pos="-0.119244 -0.834319 0.614121" quat="0.718296 0.133152 -0.103732 -0.674953" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0791077 0.0272601 0.001" pos="-0.167127 -0.802108 0.614985" quat="0.644401 0.109158 0.0866317 -0.751882" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0554903 0.0216024 0.001" pos="-0.121876 -0.292819 0.561804" quat="0.255294 0.000475129 0.0831948 0.963277" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0877034 0.0296843 0.001" pos="0.0910863 -0.389768 0.768998" quat="0.0658955 0.112005 -0.332668 0.934047" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.118842 0.0366863 0.001" pos="0.205394 -0.263392 0.622459" quat="0.617256 -0.232984 0.0780549 0.74741" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.114838 0.0393079 0.001" pos="0.316653 -0.309829 0.739039" quat="0.723188 -0.0666557 -0.311319 0.612892" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0472236 0.0195218 0.001" pos="0.285569 -0.417559 0.742899" quat="0.440418 0.418052 -0.43583 0.664316" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.121712 0.036666 0.001" pos="-0.258369 -0.667959 0.577344" quat="0.124841 -0.170393 0.00962781 0.977389" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0431322 0.0177258 0.001" pos="0.278423 -0.382218 0.705247" quat="0.985726 0.124375 -0.111908 -0.0187738" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0429226 0.0177588 0.001" pos="-0.0868008 -0.312411 0.545438" quat="0.683588 0.043832 0.319002 0.654999" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.105814 0.0440443 0.001" pos="0.0724894 -0.853274 0.528989" quat="0.934969 -0.250108 -0.0591214 -0.244505" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0724862 0.031113 0.001" pos="0.295765 -0.490415 0.732154" quat="0.768645 0.336372 -0.412343 -0.354982" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0997342 0.0345328 0.001" pos="0.0584189 -0.888281 0.554919" quat="0.884815 0.308945 -0.311235 -0.157442" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.101198 0.0437121 0.001" pos="0.19834 -0.27875 0.709618" quat="0.67435 -0.248818 -0.0638026 0.692295" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0964384 0.0331163 0.001" pos="-0.113741 -0.239362 0.50565" quat="0.370137 -0.349468 -0.0120704 0.860654" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0864139 0.0345194 0.001" pos="-0.194182 -0.812074 0.616471" quat="0.59665 0.127107 0.147414 -0.778539" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0925132 0.0375674 0.001" pos="-0.167684 -0.33435 0.518829" quat="0.688756 -0.163529 0.0228559 0.70594" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.110453 0.0405886 0.001" pos="-0.255259 -0.354366 0.499478" quat="0.44857 -0.22906 -0.152037 0.850412" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.123254 0.05 0.001" pos="-0.131553 -0.923863 0.523825" quat="0.354916 0.0315158 -0.29217 -0.887512" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0827087 0.0287565 0.001" pos="0.320261 -0.451944 0.740797" quat="0.849605 -0.209708 -0.290013 -0.387411" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.103271 0.0359724 0.001" pos="0.171288 -0.476329 0.827269" quat="0.286819 -0.580945 0.242454 -0.722118" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.113669 0.05 0.001" pos="-0.302337 -0.403806 0.45274" quat="0.200273 -0.409013 -0.0816579 0.886527" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0990359 0.0378834 0.001" pos="0.290423 -0.396981 0.793166" quat="0.747176 -0.105573 -0.649142 -0.0959048" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.105122 0.0319413 0.001" pos="0.0649874 -0.89278 0.445226" quat="0.781735 0.43945 0.218408 -0.384802" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.116674 0.0444051 0.001" pos="-0.287475 -0.493419 0.43729" quat="0.2125 0.386548 0.144168 -0.885799" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0424174 0.0178264 0.001" pos="-0.0482484 -0.841719 0.450983" quat="0.627485 0.474873 0.188409 -0.587588" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0897629 0.0307892 0.001" pos="-0.143106 -0.574511 0.705437" quat="0.584144 0.284359 0.193792 0.735093" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0610547 0.0196307 0.001" pos="-0.0671564 -0.850457 0.553284" quat="0.3114 -0.335583 0.102361 -0.88314" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.114264 0.0355125 0.001" pos="0.170218 -0.309388 0.637392" quat="0.640038 0.0414448 0.216163 0.736143" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.093279 0.0314147 0.001" pos="0.0855728 -0.851427 0.486087" quat="0.966107 0.162452 0.145584 -0.138026" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0898447 0.0387379 0.001" pos="0.293615 -0.378006 0.726724" quat="0.947392 0.275952 -0.0366615 0.15797" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0873023 0.0263903 0.001" pos="-0.287267 -0.414696 0.538905" quat="0.0855089 0.0994561 0.504446 -0.853423" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0402751 0.015 0.001" pos="0.226821 -0.352926 0.740374" quat="0.900103 0.142536 0.100087 0.39935" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0978763 0.0342525 0.001" pos="0.142129 -0.300642 0.705569" quat="0.380078 -0.075722 -0.334955 0.858843" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.118108 0.0395553 0.001" pos="-0.236879 -0.3175 0.507485" quat="0.31 -0.450336 -0.360019 0.755966" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0627407 0.018978 0.001" pos="0.291967 -0.399993 0.716952" quat="0.684917 -0.681741 -0.0536381 -0.251478" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.118225 0.0358956 0.001" pos="-0.151281 -0.841803 0.394968" quat="-0.00712245 0.429573 -0.196912 -0.881273" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0908137 0.0310516 0.001" pos="0.0521348 -0.851698 0.449816" quat="0.802897 0.500445 0.115884 -0.302459" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0801509 0.0298547 0.001" pos="0.235481 -0.321427 0.694799" quat="0.836591 -0.128274 0.0425813 0.530893" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0742008 0.0302835 0.001" pos="-0.164564 -0.700208 0.740899" quat="0.620536 0.368357 -0.492694 0.486314" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0479376 0.0158677 0.001" pos="-0.0504884 -0.887951 0.540828" quat="0.401968 -0.0410091 -0.184456 -0.895944" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.11412 0.043692 0.001" pos="-0.29942 -0.376201 0.505548" quat="0.152209 -0.235104 0.100571 0.954696" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.095675 0.042376 0.001" pos="0.0881563 -0.853361 0.580607" quat="0.966131 -0.0381682 -0.249081 -0.055622" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0776824 0.0243494 0.001" pos="-0.176487 -0.801133 0.614917" quat="0.630442 0.0538924 0.194257 -0.749602" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0804327 0.0332068 0.001" pos="-0.102654 -0.908232 0.562704" quat="0.439124 -0.425303 -0.0376413 -0.790488" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0916639 0.0298149 0.001" pos="0.28005 -0.501271 0.77729" quat="0.734896 -0.105074 -0.27899 -0.60914" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.105801 0.0447526 0.001" pos="0.0856724 -0.342822 0.729647" quat="0.248326 -0.0543515 -0.231689 0.938989" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0873873 0.0390693 0.001" pos="0.232981 -0.30663 0.617642" quat="0.726212 -0.21165 0.207422 0.62032" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0997431 0.0395835 0.001" pos="0.339727 -0.460068 0.754563" quat="0.7584 -0.568556 0.0150147 -0.318351" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0536982 0.0207909 0.001" pos="0.256158 -0.392855 0.735964" quat="0.546557 0.467028 -0.424235 0.550623" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0724362 0.0320881 0.001" pos="0.207721 -0.450641 0.740784" quat="0.698609 -0.360551 -0.37584 -0.490604" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.111293 0.0397383 0.001" pos="-0.126035 -0.896795 0.518079" quat="0.350483 0.0371114 -0.279615 -0.893085" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.118828 0.05 0.001" pos="-0.273659 -0.460971 0.669142" quat="-0.421161 -0.398619 0.604555 -0.546113" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0878947 0.0264189 0.001" pos="0.254861 -0.321329 0.6103" quat="0.774817 -0.298022 0.185058 0.525924" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0881635 0.0395801 0.001" pos="0.138908 -0.440581 0.814995" quat="0.429392 -0.214774 -0.377205 -0.791967" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0752634 0.0333751 0.001" pos="-0.108181 -0.757062 0.724434" quat="0.62461 -0.470963 0.154303 -0.603528" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0832101 0.0300057 0.001" pos="-0.12073 -0.581343 0.696525" quat="0.702436 0.12629 -0.0532011 0.69843" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.116937 0.0422526 0.001" pos="-0.186083 -0.297122 0.525965" quat="0.299109 -0.197162 0.217856 0.907854" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.122046 0.036664 0.001" pos="0.305634 -0.319873 0.597539" quat="0.769483 -0.479751 0.108901 0.407277" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.059589 0.0223076 0.001" pos="0.248277 -0.462213 0.757925" quat="0.711382 -0.0353034 -0.420792 -0.561804" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.117601 0.05 0.001" pos="0.300691 -0.396929 0.747426" quat="0.958587 -0.118771 -0.258056 -0.0202774" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0659167 0.0224237 0.001" pos="0.291544 -0.39719 0.653047" quat="0.993143 0.0815892 0.0818378 0.0176604" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.107988 0.0418467 0.001" pos="0.371936 -0.37459 0.672019" quat="0.971246 -0.111558 0.0822454 0.193576" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0472844 0.0170568 0.001" pos="-0.0510297 -0.26149 0.529732" quat="0.707094 -0.265316 0.296759 0.584432" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0551333 0.0184659 0.001" pos="0.341212 -0.38664 0.651373" quat="0.891764 0.178416 0.27962 0.307795" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0751454 0.0317812 0.001" pos="0.276886 -0.393972 0.742048" quat="0.898958 -0.408505 -0.157649 0.0120266" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.114228 0.037424 0.001" pos="-0.112889 -0.325425 0.620892" quat="0.802629 -0.365375 -0.402078 0.246214" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0715136 0.0258729 0.001" pos="-0.208547 -0.665507 0.706436" quat="0.286752 0.430086 0.199678 0.832423" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0650794 0.021655 0.001" pos="0.340935 -0.408717 0.690529" quat="0.987174 -0.129745 0.0703354 0.0608875" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.114686 0.0453525 0.001" pos="0.156844 -0.287021 0.639301" quat="0.534718 -0.0609029 0.0931228 0.837673" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.064702 0.0252279 0.001" pos="0.0311614 -0.395414 0.601472" quat="0.962865 0.241175 -0.068223 -0.10036" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0767014 0.0235668 0.001" pos="0.286904 -0.336281 0.674504" quat="0.806114 0.146305 0.178895 0.544768" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0738785 0.0235327 0.001" pos="0.120932 -0.351588 0.719769" quat="0.260698 0.13793 0.456454 0.839441" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0531149 0.0186461 0.001" pos="-0.00936862 -0.40497 0.658356" quat="0.780975 -0.318817 -0.258329 -0.47085" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0746973 0.0319711 0.001" pos="-0.0218894 -0.891591 0.511872" quat="0.851996 0.0915648 -0.153741 -0.49202" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0647395 0.0261545 0.001" pos="-0.144309 -0.876956 0.534148" quat="0.0725042 -0.307555 0.359449 -0.878037" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.114936 0.049042 0.001" pos="-0.123406 -0.833949 0.640783" quat="0.755602 -0.0182837 -0.036431 -0.653762" material="leaf"/>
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
    <body name="avocado" pos="-0.0296373 -0.336412 0.562075" quat="0.996126 -0.0873214 0.0103447 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0223262 0.0223262 0.0311193" pos="0 0 -0.00378116" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0192198 0.0192198 0.029928" pos="0 0 0.00497249" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0329005 0.000971477 0.00141932 0.0620179" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000971477 0.00141932 0.0620179 0.00388591 0.00567728 0.0911353" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00388591 0.00567728 0.0911353 0.0087433 0.0127739 0.120253" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0506705 -0.00456283 0.535293" xyaxes="-0.999184 -0.0403863 0 -0.00197943 0.0489725 0.998798" fovy="69.4"/>
  </worldbody>
</mujoco>
