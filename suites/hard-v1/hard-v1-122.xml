<mujoco model="hard-v1-122">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.298939" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.298939 -0.032456 -0.538175 0.431088" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.032456 -0.538175 0.431088 -0.0767608 -0.616655 0.464897" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0767608 -0.616655 0.464897 -0.10986 -0.670086 0.458265" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0767608 -0.616655 0.464897 -0.109765 -0.677382 0.461294" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.032456 -0.538175 0.431088 -0.115309 -0.540249 0.460189" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.115309 -0.540249 0.460189 -0.170597 -0.512787 0.483804" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.115309 -0.540249 0.460189 -0.167762 -0.512587 0.490062" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="-0.032456 -0.538175 0.431088 -0.0380223 -0.604132 0.505334" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.0380223 -0.604132 0.505334 -0.0329597 -0.631248 0.578469" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.0380223 -0.604132 0.505334 -0.028556 -0.668304 0.547936" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.0380223 -0.604132 0.505334 -0.0646001 -0.63307 0.561042" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.298939 0.0690533 -0.609066 0.549252" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="0.0690533 -0.609066 0.549252 0.176824 -0.691321 0.656882" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="0.176824 -0.691321 0.656882 0.215019 -0.775057 0.747872" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.176824 -0.691321 0.656882 0.273142 -0.707579 0.714378" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.176824 -0.691321 0.656882 0.205016 -0.793719 0.721415" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.0690533 -0.609066 0.549252 0.174716 -0.653886 0.73492" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.174716 -0.653886 0.73492 0.219683 -0.745602 0.831362" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.174716 -0.653886 0.73492 0.225299 -0.636993 0.885275" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="0.0690533 -0.609066 0.549252 0.193469 -0.653753 0.672405" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.193469 -0.653753 0.672405 0.292177 -0.656972 0.726216" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.193469 -0.653753 0.672405 0.28961 -0.656935 0.740883" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.012" fromto="0.01 -0.5 0.298939 0.0981625 -0.481047 0.56688" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00848528" fromto="0.0981625 -0.481047 0.56688 0.105648 -0.505978 0.786515" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="0.105648 -0.505978 0.786515 0.115369 -0.461761 0.921838" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="0.105648 -0.505978 0.786515 0.165991 -0.457634 0.926811" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00848528" fromto="0.0981625 -0.481047 0.56688 0.125186 -0.396237 0.745639" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.125186 -0.396237 0.745639 0.114752 -0.297588 0.838125" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.125186 -0.396237 0.745639 0.202688 -0.385187 0.867675" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.125186 -0.396237 0.745639 0.196209 -0.383172 0.846553" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.012" fromto="0.01 -0.5 0.298939 -0.0234621 -0.443889 0.44668" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00848528" fromto="-0.0234621 -0.443889 0.44668 -0.111405 -0.38675 0.512146" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.111405 -0.38675 0.512146 -0.194608 -0.371141 0.553928" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.111405 -0.38675 0.512146 -0.150894 -0.314468 0.544812" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="-0.111405 -0.38675 0.512146 -0.186954 -0.368353 0.524199" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00848528" fromto="-0.0234621 -0.443889 0.44668 0.00044607 -0.419419 0.557689" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="0.00044607 -0.419419 0.557689 0.0131197 -0.358464 0.604027" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="0.00044607 -0.419419 0.557689 -0.0185216 -0.410933 0.628091" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="0.00044607 -0.419419 0.557689 0.0280409 -0.377663 0.607565" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.003" fromto="0.114786 -0.428876 0.676843 0.029498 -0.340504 0.64781" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.102158 0.0439955 0.001" pos="0.146993 -0.439148 0.934836" quat="0.257498 -0.484902 0.0451138 -0.834583" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0402838 0.0179117 0.001" pos="0.232663 -0.690605 0.843326" quat="0.819102 -0.244645 0.0222278 -0.518389" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0433773 0.0192888 0.001" pos="-0.194952 -0.498177 0.435838" quat="0.367988 -0.285779 0.429268 0.773721" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.041996 0.015 0.001" pos="0.334726 -0.648625 0.70706" quat="0.649618 0.688318 0.27119 -0.175131" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0442285 0.0186257 0.001" pos="0.335153 -0.663185 0.685936" quat="0.916914 0.148542 0.352342 -0.11428" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0849357 0.0264287 0.001" pos="-0.0413628 -0.354082 0.671492" quat="0.12272 0.39007 0.0723326 0.9097" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0550546 0.0208679 0.001" pos="0.232882 -0.827581 0.670659" quat="0.848644 0.0326229 0.351377 -0.394047" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0824428 0.0364549 0.001" pos="-0.0118778 -0.712616 0.580738" quat="0.872386 -0.0973289 -0.0628707 -0.474887" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0809792 0.0339773 0.001" pos="-0.0466885 -0.743654 0.491426" quat="0.567191 0.289767 0.129755 -0.759929" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0457899 0.0197386 0.001" pos="0.0539865 -0.468853 0.842773" quat="0.202908 0.091194 -0.0884097 0.970925" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0626772 0.0236233 0.001" pos="0.328096 -0.717824 0.661553" quat="0.920262 0.145334 0.340027 -0.127977" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0688232 0.023752 0.001" pos="-0.0815752 -0.288155 0.518403" quat="0.851196 -0.214384 -0.0731377 0.473451" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.102736 0.0441378 0.001" pos="0.219196 -0.271564 0.885831" quat="0.970733 -0.0350719 -0.212543 0.106174" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.103517 0.0434002 0.001" pos="-0.032635 -0.293919 0.640531" quat="0.615933 0.247153 0.20362 0.719778" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.105731 0.0389529 0.001" pos="0.160986 -0.323187 0.946675" quat="0.828033 -0.0764115 -0.526617 -0.176629" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.10638 0.0455213 0.001" pos="0.338179 -0.744604 0.821214" quat="0.980223 0.1962 0.0137363 -0.0218827" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0698837 0.0226128 0.001" pos="0.28533 -0.690214 0.628819" quat="0.927705 -0.145671 0.327216 0.105223" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0433149 0.015 0.001" pos="-0.0738693 -0.688727 0.546311" quat="0.635092 -0.131082 0.339495 -0.681336" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.119314 0.0471612 0.001" pos="-0.215014 -0.318975 0.435325" quat="0.167281 -0.361323 -0.0501392 0.915942" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.052857 0.0186672 0.001" pos="0.255177 -0.611311 0.765752" quat="0.545668 0.47058 -0.100374 0.686094" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.112122 0.0386818 0.001" pos="0.303106 -0.693005 0.908786" quat="0.891468 0.197977 -0.292507 0.283779" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0761001 0.0258523 0.001" pos="-0.161881 -0.689533 0.387568" quat="-0.0818282 0.455267 -0.296656 -0.835483" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0605246 0.0212373 0.001" pos="-0.149056 -0.525005 0.5404" quat="0.281948 0.553245 -0.287143 0.729366" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0966323 0.035524 0.001" pos="0.0627297 -0.637904 0.5784" quat="0.891099 -0.373408 -0.223729 -0.128274" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.103897 0.0347906 0.001" pos="0.12295 -0.285852 0.819139" quat="0.642281 0.035961 -0.271298 0.715946" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.123071 0.0425778 0.001" pos="-0.240002 -0.263308 0.452584" quat="0.36157 -0.215821 0.455557 0.784319" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0812821 0.0336612 0.001" pos="0.035428 -0.319186 0.87545" quat="0.0716782 -0.272898 -0.131505 -0.950313" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.103423 0.0322143 0.001" pos="-0.179505 -0.609589 0.554503" quat="0.0889901 -0.0311895 -0.173743 0.980266" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0775118 0.0240944 0.001" pos="-0.0447526 -0.557576 0.630986" quat="0.625513 0.215926 -0.247005 0.707883" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.046524 0.016424 0.001" pos="0.260619 -0.600185 0.848494" quat="0.883868 0.30635 0.15264 0.318791" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0935189 0.0393661 0.001" pos="-0.171828 -0.279106 0.574535" quat="0.647021 0.0741294 -0.203323 0.731115" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.113449 0.0422775 0.001" pos="-0.25503 -0.47349 0.60264" quat="0.488263 -0.162473 -0.105186 -0.850963" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.12302 0.0392609 0.001" pos="-0.268358 -0.329568 0.612462" quat="0.0297652 -0.261086 0.0617855 -0.962876" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.119634 0.0491438 0.001" pos="0.278168 -0.392924 0.891645" quat="0.925977 0.248526 0.191016 0.210508" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.090199 0.0404412 0.001" pos="-0.227802 -0.308933 0.600799" quat="0.298953 0.465276 0.0737656 0.829882" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0422974 0.017289 0.001" pos="0.260259 -0.807644 0.715306" quat="0.983833 0.118933 0.0386892 -0.128182" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0440109 0.0164301 0.001" pos="0.0962468 -0.26688 0.79376" quat="0.374822 -0.433306 -0.252355 0.779789" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.105053 0.0332933 0.001" pos="0.0948471 -0.36736 0.936793" quat="0.493251 -0.00594885 -0.281017 0.823224" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0813102 0.0358516 0.001" pos="0.251392 -0.424554 0.900464" quat="0.951597 0.216119 0.156649 0.15237" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0912318 0.0377603 0.001" pos="0.177627 -0.802129 0.823711" quat="0.192682 -0.577896 -0.188355 -0.770346" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0695028 0.0306148 0.001" pos="0.244587 -0.608836 0.763547" quat="0.740816 0.146651 -0.465821 0.461191" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0677238 0.0267903 0.001" pos="-0.217859 -0.346589 0.538313" quat="0.027626 -0.0349844 -0.113784 -0.992505" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0826219 0.0302371 0.001" pos="0.078736 -0.494904 0.94438" quat="0.035056 -0.411878 0.15805 -0.896743" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0742439 0.030582 0.001" pos="0.22999 -0.510508 0.899869" quat="0.967284 0.0811794 -0.0644754 -0.231547" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0847194 0.0276057 0.001" pos="-0.0587759 -0.338985 0.670326" quat="0.126426 0.351464 -0.0551865 0.925983" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0999791 0.0429878 0.001" pos="0.133376 -0.604097 0.944462" quat="0.184176 0.265303 -0.108404 0.940182" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0835205 0.0362208 0.001" pos="0.105428 -0.342407 0.863531" quat="0.18315 0.45337 0.210041 0.846637" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.103694 0.0350014 0.001" pos="-0.046144 -0.561769 0.651134" quat="0.74994 0.0631955 -0.501838 0.426327" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0632356 0.0261718 0.001" pos="0.197573 -0.452688 0.906894" quat="0.59413 -0.338114 -0.00653738 -0.729826" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.10277 0.0421903 0.001" pos="0.250342 -0.718658 0.840596" quat="0.789685 0.195954 -0.440717 0.379168" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.108595 0.0329373 0.001" pos="0.286164 -0.426285 0.788482" quat="0.96336 0.178224 0.100907 -0.173179" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0467422 0.015 0.001" pos="-0.193053 -0.317613 0.58981" quat="0.0954615 -0.386626 -0.15726 -0.903702" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.106976 0.0363628 0.001" pos="0.147672 -0.399905 0.616033" quat="0.990311 -0.0983571 -0.0256567 -0.0946138" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0920447 0.0350193 0.001" pos="-0.210593 -0.679852 0.469497" quat="0.0485259 -0.0463466 0.199367 -0.977625" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0826466 0.0266999 0.001" pos="0.148775 -0.783992 0.816697" quat="0.255181 -0.320074 -0.445504 -0.796217" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.100572 0.0327377 0.001" pos="-0.235583 -0.457066 0.504045" quat="0.38814 0.09673 0.119012 -0.90875" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.107587 0.0351436 0.001" pos="-0.0193574 -0.534279 0.652223" quat="0.679764 0.305615 -0.150525 0.649509" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.118057 0.0421889 0.001" pos="0.233607 -0.561542 0.834155" quat="0.89746 -0.35127 0.0386052 -0.263979" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0557595 0.0214706 0.001" pos="0.234704 -0.474301 0.924055" quat="0.937246 -0.327278 0.0576335 -0.105531" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0708449 0.0311046 0.001" pos="-0.0145994 -0.721925 0.486439" quat="0.767663 0.0402912 0.383204 -0.512079" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0745645 0.0228486 0.001" pos="-0.0610647 -0.486721 0.648165" quat="0.507008 -0.0577224 -0.139869 -0.848556" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.068011 0.0272124 0.001" pos="0.155726 -0.792041 0.803431" quat="0.0349334 -0.376354 0.187669 -0.906597" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0617482 0.0261512 0.001" pos="0.101001 -0.418779 0.916864" quat="0.338163 0.266144 0.146161 0.890758" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0554125 0.023301 0.001" pos="0.170683 -0.762639 0.878971" quat="0.0102479 -0.389794 0.287363 -0.874859" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0666219 0.0294877 0.001" pos="0.276604 -0.661327 0.640125" quat="0.929078 -0.1087 0.230942 0.267702" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0469534 0.0177057 0.001" pos="-0.027695 -0.349991 0.633856" quat="0.649488 -0.0604282 -0.143615 0.744237" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0942271 0.0341641 0.001" pos="0.330357 -0.746532 0.635746" quat="0.897536 0.182273 0.294475 -0.272929" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0805757 0.0320628 0.001" pos="0.320724 -0.730414 0.698541" quat="0.752897 0.466547 -0.101633 -0.452936" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.123941 0.0448947 0.001" pos="-0.00477145 -0.276114 0.633416" quat="0.539234 -0.492309 -0.535481 0.424404" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0935305 0.0317131 0.001" pos="-0.208847 -0.275247 0.602717" quat="0.641928 0.149431 -0.180179 0.73016" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.112727 0.0355394 0.001" pos="-0.218134 -0.372668 0.409579" quat="-0.0714393 -0.484499 -0.160896 0.856896" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.045574 0.0166091 0.001" pos="0.0542238 -0.467822 0.854665" quat="0.166295 0.125174 0.0481463 0.976913" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0639654 0.0196131 0.001" pos="0.238221 -0.818352 0.689594" quat="0.791439 0.268707 0.129606 -0.5335" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0672152 0.0212159 0.001" pos="0.31193 -0.771465 0.681787" quat="0.773763 0.384678 -0.00238437 -0.503297" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.112468 0.0465251 0.001" pos="-0.0280494 -0.254407 0.542992" quat="0.546218 -0.200396 0.144682 0.800347" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0533889 0.0161032 0.001" pos="0.286143 -0.606521 0.878459" quat="0.936588 -0.26009 -0.0119272 0.234552" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0507526 0.0156951 0.001" pos="-0.099813 -0.29963 0.565596" quat="0.837712 0.256129 -0.170237 0.451282" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0511582 0.0219512 0.001" pos="-0.0797066 -0.728403 0.431795" quat="0.83615 -0.167408 0.345131 -0.392061" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.103412 0.0416019 0.001" pos="-0.26311 -0.427865 0.59261" quat="0.315395 -0.28099 -0.114871 -0.899097" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.116705 0.05 0.001" pos="0.0392389 -0.687954 0.606571" quat="0.87077 -0.318494 -0.157265 -0.339982" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0750477 0.0256062 0.001" pos="0.275181 -0.727367 0.751287" quat="0.96609 0.094945 0.143402 -0.192591" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.124535 0.0387432 0.001" pos="0.217581 -0.337531 0.902643" quat="0.924563 -0.00549107 -0.380577 -0.0177349" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.104478 0.0439867 0.001" pos="-0.126935 -0.370129 0.610226" quat="0.178959 -0.0304843 -0.0265491 0.983026" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0861972 0.0287953 0.001" pos="0.0236045 -0.425363 0.944094" quat="0.162983 0.141565 0.161704 0.962937" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0714179 0.0286632 0.001" pos="0.129998 -0.324598 0.91659" quat="0.699231 -0.311575 -0.493103 -0.413335" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0616699 0.0203515 0.001" pos="0.284158 -0.653463 0.760954" quat="0.680667 0.410112 -0.143125 0.589929" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.115687 0.0471795 0.001" pos="0.0166263 -0.241518 0.784108" quat="0.333014 -0.074726 0.199009 0.918647" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.063053 0.0233101 0.001" pos="0.168191 -0.837438 0.745043" quat="0.444006 0.0536826 -0.0670106 -0.8919" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0423931 0.0168704 0.001" pos="0.134313 -0.310593 0.890491" quat="0.793764 0.200874 -0.574092 0.00255667" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0749761 0.0244517 0.001" pos="0.133078 -0.81667 0.757063" quat="0.313362 -0.159269 -0.364194 -0.862439" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.114389 0.0402382 0.001" pos="0.156168 -0.742265 0.94404" quat="-0.0998222 0.494564 0.195798 0.840896" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0955388 0.0388704 0.001" pos="0.261497 -0.733674 0.798033" quat="0.47027 -0.536359 0.0421965 -0.699561" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0750181 0.0266188 0.001" pos="-0.0742038 -0.722141 0.400428" quat="0.712472 -0.399541 0.552516 -0.165759" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0603607 0.0257707 0.001" pos="0.32107 -0.650331 0.704276" quat="0.904514 -0.011088 0.0687619 0.420718" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.098124 0.0420119 0.001" pos="0.164001 -0.364475 0.8626" quat="0.762807 -0.0722589 0.0189454 0.642296" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0637874 0.0258227 0.001" pos="0.139671 -0.374127 0.892769" quat="0.0724037 0.467175 0.0187305 0.880996" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0815946 0.0290996 0.001" pos="-0.237399 -0.526364 0.428899" quat="0.0126293 0.312258 -0.119546 -0.942361" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.086308 0.0343805 0.001" pos="0.288957 -0.568488 0.771167" quat="0.754173 -0.191431 -0.419473 0.467568" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.124815 0.05 0.001" pos="-0.11095 -0.547457 0.658748" quat="0.319567 0.34492 0.0525184 0.880993" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0807117 0.0254724 0.001" pos="-0.0204219 -0.364664 0.692097" quat="0.255942 -0.511495 -0.333773 -0.749307" material="leaf"/>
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
    <body name="avocado" pos="0.0123134 -0.331848 0.528526" quat="0.999747 -0.0107681 0.0197616 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0204951 0.0204951 0.0317341" pos="0 0 -0.00487381" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0169909 0.0169909 0.0301985" pos="0 0 0.00640939" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0346079 0.00138462 -0.00124773 0.0629571" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00138462 -0.00124773 0.0629571 0.0055385 -0.00499093 0.0913063" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.0055385 -0.00499093 0.0913063 0.0124616 -0.0112296 0.119656" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0547501 0.0476711 0.533985" xyaxes="-0.993806 0.111124 0 -0.00158846 -0.0142059 0.999898" fovy="69.4"/>
  </worldbody>
</mujoco>
