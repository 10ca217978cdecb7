<mujoco model="hard-v2-150">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.243999" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.243999 0.0464294 -0.607545 0.430663" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0464294 -0.607545 0.430663 0.140614 -0.705775 0.484808" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.140614 -0.705775 0.484808 0.208073 -0.791649 0.503236" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.140614 -0.705775 0.484808 0.198934 -0.73767 0.578428" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.0464294 -0.607545 0.430663 0.0800639 -0.723029 0.545875" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.0800639 -0.723029 0.545875 0.113512 -0.747218 0.662483" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.0800639 -0.723029 0.545875 0.131111 -0.740896 0.656579" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.0800639 -0.723029 0.545875 0.106237 -0.808154 0.595663" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.243999 0.105208 -0.420078 0.483795" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.105208 -0.420078 0.483795 0.107385 -0.29813 0.569136" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.0069282" fromto="0.105208 -0.420078 0.483795 0.14956 -0.304493 0.585173" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.0069282" fromto="0.105208 -0.420078 0.483795 0.141974 -0.302342 0.574856" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.243999 -0.0855586 -0.544349 0.381164" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.0855586 -0.544349 0.381164 -0.177291 -0.63538 0.42728" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.177291 -0.63538 0.42728 -0.225091 -0.724725 0.456257" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.177291 -0.63538 0.42728 -0.237819 -0.720102 0.444706" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.177291 -0.63538 0.42728 -0.269958 -0.637767 0.436803" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.0855586 -0.544349 0.381164 -0.111826 -0.508567 0.500745" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.111826 -0.508567 0.500745 -0.109565 -0.456916 0.586551" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.111826 -0.508567 0.500745 -0.132365 -0.519034 0.598318" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.111826 -0.508567 0.500745 -0.176524 -0.448735 0.549404" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="-0.0855586 -0.544349 0.381164 -0.189643 -0.57679 0.431539" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.189643 -0.57679 0.431539 -0.276163 -0.587392 0.437382" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.189643 -0.57679 0.431539 -0.254994 -0.607454 0.448324" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.003" fromto="0.01 -0.5 0.243999 0.0408769 -0.354042 0.714914" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0828668 0.0290458 0.001" pos="-0.308411 -0.719686 0.410035" quat="0.508134 0.0659371 0.151159 -0.845342" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0487065 0.020742 0.001" pos="-0.258499 -0.670489 0.456859" quat="0.679588 -0.103199 0.0117063 -0.726205" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.113324 0.038007 0.001" pos="-0.359057 -0.537221 0.521517" quat="0.282396 0.311876 -0.178559 0.88944" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0722213 0.0270139 0.001" pos="0.162279 -0.810291 0.550243" quat="0.651231 0.0516127 -0.148185 -0.742479" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0665016 0.0204576 0.001" pos="-0.305644 -0.707424 0.420216" quat="0.497024 -0.119235 0.384996 -0.768458" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.108921 0.043966 0.001" pos="0.252501 -0.314963 0.541027" quat="0.952771 -0.287998 -0.00221666 0.0963268" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.119197 0.0366337 0.001" pos="-0.256352 -0.535668 0.578418" quat="0.244468 -0.188149 -0.0412251 -0.950335" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.116013 0.0449011 0.001" pos="-0.240154 -0.789309 0.348378" quat="0.290748 0.577078 -0.128988 -0.752203" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.111295 0.0436825 0.001" pos="0.202987 -0.785435 0.549427" quat="0.887241 -0.381693 0.190905 -0.175126" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0486533 0.0190846 0.001" pos="-0.172354 -0.562241 0.57799" quat="0.365396 -0.130238 0.288679 -0.875322" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.114973 0.0403607 0.001" pos="0.204971 -0.81969 0.613545" quat="0.912254 -0.242761 0.136148 -0.300538" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.100302 0.0313369 0.001" pos="-0.273759 -0.499779 0.584542" quat="0.213831 -0.180629 0.0944325 -0.95537" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0518392 0.0177646 0.001" pos="-0.133995 -0.409322 0.565081" quat="0.783887 -0.281527 -0.404585 0.377591" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.083218 0.0314668 0.001" pos="-0.315651 -0.676833 0.436416" quat="0.529995 -0.117184 0.189631 -0.818177" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0701558 0.0307801 0.001" pos="0.14404 -0.282105 0.496594" quat="0.584935 -0.482294 -0.0646632 0.648893" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0964511 0.0393468 0.001" pos="-0.26038 -0.774655 0.350444" quat="0.426836 0.463698 0.165647 -0.758523" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0836636 0.0305017 0.001" pos="0.161006 -0.398655 0.615105" quat="0.772522 -0.296027 -0.433455 -0.357343" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.111542 0.041889 0.001" pos="0.332417 -0.773761 0.48803" quat="0.939825 0.328707 0.0803996 0.0470875" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0479956 0.018703 0.001" pos="-0.268517 -0.673466 0.419732" quat="0.0328015 -0.132307 -0.0368807 0.989979" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0409579 0.015 0.001" pos="0.126409 -0.690559 0.61949" quat="0.860311 -0.165403 -0.249753 0.412469" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0659572 0.025083 0.001" pos="0.197786 -0.783953 0.640622" quat="0.940326 0.16606 0.053205 -0.292198" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0929929 0.0408842 0.001" pos="0.248094 -0.276965 0.555905" quat="0.939088 0.285061 0.159735 0.106487" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.113742 0.0408 0.001" pos="-0.32499 -0.670816 0.385906" quat="0.0435141 -0.193364 0.113527 0.973565" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0564799 0.021563 0.001" pos="-0.305832 -0.571438 0.489771" quat="0.0784975 0.420324 0.0651539 0.901621" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0679856 0.029706 0.001" pos="-0.285877 -0.675799 0.37214" quat="0.282648 0.430959 0.0218656 -0.856683" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.111374 0.0483349 0.001" pos="0.19569 -0.790543 0.541626" quat="0.942817 0.173728 0.0547005 -0.279147" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0767565 0.0338478 0.001" pos="0.283827 -0.730188 0.548893" quat="0.978518 -0.156034 0.124794 0.0508084" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.106604 0.0341326 0.001" pos="0.0374044 -0.90167 0.559545" quat="0.439469 -0.154424 0.574436 -0.673085" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0885968 0.0346271 0.001" pos="0.185907 -0.756199 0.543851" quat="0.969717 0.163072 0.0808576 -0.162845" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.121087 0.05 0.001" pos="-0.332461 -0.626169 0.539282" quat="0.308723 -0.342657 -0.305862 -0.832902" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0693771 0.0234122 0.001" pos="-0.233694 -0.486797 0.596776" quat="0.246818 -0.303947 -0.0288892 -0.919708" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0797317 0.0351004 0.001" pos="0.0277986 -0.283744 0.530245" quat="0.218481 -0.18872 -0.416898 0.861886" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.117246 0.0465176 0.001" pos="0.0174336 -0.447282 0.614418" quat="0.971131 0.194067 -0.116795 0.0748476" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0661271 0.0290325 0.001" pos="0.202342 -0.267115 0.537013" quat="0.907325 0.240165 0.284547 0.19523" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.111817 0.0396128 0.001" pos="0.183793 -0.647977 0.697354" quat="0.80709 0.356325 0.0315629 0.469725" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0444987 0.0168286 0.001" pos="-0.292684 -0.60521 0.40234" quat="-0.243976 -0.351778 -0.55062 0.716621" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.111658 0.0413621 0.001" pos="-0.259414 -0.666544 0.544438" quat="0.585557 -0.221162 -0.446198 -0.639623" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0792169 0.0241266 0.001" pos="0.0773108 -0.821174 0.577035" quat="0.670072 0.0388568 -0.107818 -0.733396" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0545356 0.0187968 0.001" pos="0.136784 -0.2707 0.515954" quat="0.781237 0.322624 0.454133 0.281685" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.062947 0.0279875 0.001" pos="0.216187 -0.273881 0.558727" quat="0.96174 0.0494646 0.186396 0.194592" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0555412 0.017101 0.001" pos="0.147936 -0.788401 0.607857" quat="0.913483 0.082548 0.016689 -0.398065" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.112263 0.0454387 0.001" pos="-0.161919 -0.44172 0.668503" quat="0.719749 0.0484617 -0.679921 0.131609" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0793016 0.0326401 0.001" pos="0.156759 -0.654043 0.633014" quat="0.799962 0.322212 0.0661713 0.501858" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.115529 0.0445391 0.001" pos="-0.342885 -0.702687 0.381899" quat="0.164802 -0.16773 0.657853 0.715498" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0994219 0.0443204 0.001" pos="0.162961 -0.396677 0.636844" quat="0.806964 -0.0791336 -0.537118 -0.232488" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.099027 0.0303499 0.001" pos="-0.296899 -0.724565 0.354834" quat="0.0813615 0.425254 -0.0498456 -0.90003" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0459557 0.015 0.001" pos="0.142117 -0.695351 0.635006" quat="0.867781 0.282325 -0.00137218 0.408958" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.121196 0.0476154 0.001" pos="0.109491 -0.871245 0.610443" quat="0.724764 -0.137013 0.106736 -0.666747" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0541063 0.01842 0.001" pos="0.166599 -0.313038 0.584102" quat="0.962357 0.0751112 -0.24077 0.101279" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0491917 0.0184735 0.001" pos="0.165216 -0.711001 0.669317" quat="0.943701 -0.135915 -0.119606 0.276859" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.109893 0.040582 0.001" pos="-0.344534 -0.549767 0.389766" quat="0.222763 -0.245931 -0.0249315 0.943013" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.113311 0.0413533 0.001" pos="0.155307 -0.635927 0.710767" quat="0.81131 -0.0681285 -0.274858 0.511457" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0878546 0.0266668 0.001" pos="0.0209624 -0.710757 0.675687" quat="0.160446 0.299429 -0.0684189 0.93804" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.120537 0.0439229 0.001" pos="0.232484 -0.255434 0.5758" quat="0.901241 -0.386999 -0.116474 0.156305" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.110683 0.0341103 0.001" pos="0.204194 -0.842717 0.515435" quat="0.594095 0.525178 -0.325093 -0.515319" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0789351 0.0299497 0.001" pos="0.170161 -0.816174 0.641333" quat="0.898954 0.112013 -0.00172366 -0.423477" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0961947 0.0425993 0.001" pos="-0.31093 -0.549699 0.397478" quat="0.445852 -0.210646 -0.0308809 0.86942" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0619745 0.0277351 0.001" pos="-0.255202 -0.727792 0.39109" quat="0.31132 0.34801 0.240154 -0.851055" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.109597 0.0484778 0.001" pos="0.162424 -0.90551 0.525057" quat="0.559746 -0.0591449 -0.0694114 -0.823631" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.101514 0.0434288 0.001" pos="0.24489 -0.723327 0.638661" quat="0.940777 -0.321254 0.0486907 0.0967648" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0451033 0.0180806 0.001" pos="-0.184289 -0.52747 0.565997" quat="0.100138 -0.00773202 0.0123345 -0.994867" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.058529 0.0191751 0.001" pos="-0.190631 -0.760642 0.500862" quat="0.436836 -0.707733 0.123531 -0.541321" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0577729 0.0254597 0.001" pos="-0.197223 -0.436923 0.483522" quat="0.240048 -0.385433 -0.0195574 0.89075" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.105026 0.0319937 0.001" pos="0.263875 -0.302229 0.569283" quat="0.977401 -0.201346 0.00863338 0.0638139" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0513542 0.0202378 0.001" pos="-0.262136 -0.638173 0.500793" quat="0.431937 -0.445311 -0.160278 -0.76775" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.122663 0.0420613 0.001" pos="-0.329513 -0.757354 0.442531" quat="0.503419 -0.0367783 0.0158291 -0.863114" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.043263 0.0180565 0.001" pos="0.0540205 -0.70826 0.628488" quat="0.0497269 0.394819 0.435748 0.807322" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0853509 0.0270956 0.001" pos="0.0526532 -0.66308 0.640511" quat="0.497838 0.215518 -0.307557 0.78174" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0904427 0.0403414 0.001" pos="-0.167329 -0.808374 0.438811" quat="0.86798 -0.091793 0.136422 -0.468586" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.120742 0.0474081 0.001" pos="0.0590229 -0.197969 0.549335" quat="0.440966 0.00105776 0.215268 0.871325" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.090277 0.0351637 0.001" pos="0.0107511 -0.262061 0.587067" quat="0.201728 0.0215355 -0.345448 0.916246" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0478659 0.0160813 0.001" pos="-0.122286 -0.579875 0.607702" quat="0.75286 -0.0997036 -0.0346947 -0.649659" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.116715 0.0400031 0.001" pos="0.00870527 -0.882325 0.572382" quat="0.390207 0.028332 0.0461566 -0.919133" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0954356 0.04255 0.001" pos="0.0856662 -0.83251 0.698264" quat="0.50665 -0.193787 -0.0517884 -0.838493" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0527371 0.0231153 0.001" pos="0.042466 -0.798838 0.552899" quat="0.400923 -0.0361029 0.237008 -0.884186" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0926197 0.0414994 0.001" pos="0.0751027 -0.656883 0.678941" quat="0.543315 0.196164 -0.290551 0.76283" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.124584 0.05 0.001" pos="0.0707496 -0.191624 0.562082" quat="0.461695 -0.0673316 0.0503733 0.883044" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0990808 0.0430777 0.001" pos="0.246411 -0.310592 0.620014" quat="0.969829 -0.131012 -0.195476 -0.0636898" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.114528 0.035141 0.001" pos="0.296369 -0.701499 0.506486" quat="0.950596 0.277858 0.129549 0.0487665" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0810598 0.0274265 0.001" pos="0.159111 -0.832784 0.656249" quat="0.780599 -0.190803 0.1434 -0.577664" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.112076 0.0444748 0.001" pos="-0.323326 -0.729598 0.492464" quat="0.204777 -0.443751 0.481467 -0.727558" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0636786 0.0262343 0.001" pos="-0.30364 -0.593632 0.483281" quat="0.311226 0.344813 0.00888973 0.88553" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0405443 0.0173802 0.001" pos="0.158616 -0.783663 0.638848" quat="0.877267 0.151379 -0.00768443 -0.455442" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0780292 0.032131 0.001" pos="0.102125 -0.824089 0.50275" quat="0.548766 0.512349 -0.0039664 -0.660559" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0646355 0.0233195 0.001" pos="0.161606 -0.296043 0.627425" quat="0.910883 0.103568 -0.395032 0.0593011" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0439293 0.0156516 0.001" pos="0.0709987 -0.781482 0.684648" quat="0.199454 -0.315444 0.389097 -0.84221" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.1115 0.0370681 0.001" pos="0.232987 -0.63346 0.638694" quat="0.790931 0.133787 -0.225675 0.55281" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.10013 0.0417504 0.001" pos="-0.164356 -0.759186 0.524049" quat="0.822306 -0.000647349 -0.422301 -0.381412" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.102692 0.0399451 0.001" pos="0.270835 -0.737261 0.434051" quat="0.905778 0.336373 0.247607 -0.0714815" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0514583 0.0185481 0.001" pos="-0.298696 -0.67904 0.394822" quat="0.325545 0.400247 -0.083524 -0.852553" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.115764 0.0422161 0.001" pos="0.134033 -0.310287 0.696578" quat="0.758169 0.164535 -0.626525 0.0746576" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.114142 0.0456156 0.001" pos="-0.162712 -0.792212 0.531259" quat="0.826451 -0.143395 -0.300401 -0.454065" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0929698 0.0377305 0.001" pos="-0.181707 -0.50036 0.652591" quat="0.389399 -0.120824 -0.603281 -0.685435" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.102597 0.0357199 0.001" pos="-0.309039 -0.605487 0.332295" quat="-0.017006 0.530664 -0.18954 -0.825943" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0728074 0.0248548 0.001" pos="0.248663 -0.678334 0.536695" quat="0.962131 0.0457097 0.0184448 0.268094" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.100379 0.0321625 0.001" pos="-0.000577032 -0.462114 0.614595" quat="0.826015 0.539485 -0.135982 0.0903542" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0452028 0.0182506 0.001" pos="0.126517 -0.681487 0.649658" quat="0.752684 -0.114474 -0.346386 0.548069" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.107761 0.0418627 0.001" pos="-0.246045 -0.506042 0.562027" quat="0.0386135 0.0116465 -0.228683 0.972665" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0993849 0.0396732 0.001" pos="-0.30314 -0.688353 0.443949" quat="0.532627 0.0814347 -0.190971 -0.820492" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.115026 0.0447399 0.001" pos="-0.163447 -0.817273 0.400834" quat="0.808128 0.233724 0.0873977 -0.53354" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0588171 0.0178296 0.001" pos="-0.246249 -0.674559 0.441141" quat="0.567252 0.379902 -0.37599 -0.626524" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.07864 0.0326899 0.001" pos="0.174667 -0.231115 0.532698" quat="0.731067 -0.315603 0.128042 0.59122" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.110232 0.0365924 0.001" pos="0.0159545 -0.243983 0.515601" quat="0.306327 -0.206862 -0.136797 0.919053" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0680245 0.0242002 0.001" pos="0.0856936 -0.28195 0.632386" quat="0.238343 0.322881 -0.266514 0.876305" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.103488 0.0448542 0.001" pos="0.156866 -0.204596 0.521876" quat="0.72821 -0.0232601 0.347952 0.589999" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.113478 0.0419791 0.001" pos="0.209177 -0.869569 0.603759" quat="0.656281 -0.280249 -0.335557 -0.614945" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.121855 0.0441561 0.001" pos="0.163856 -0.87119 0.648314" quat="0.727645 -0.324884 0.242677 -0.553255" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0542087 0.0168722 0.001" pos="-0.125746 -0.585755 0.594864" quat="0.676689 -0.261053 0.143817 -0.673247" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.113977 0.0492989 0.001" pos="-0.00839395 -0.300195 0.59424" quat="0.0662323 0.221602 0.274133 0.933465" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0443586 0.0199412 0.001" pos="0.244345 -0.802294 0.457471" quat="0.862603 -0.247903 0.440396 0.0226156" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0597891 0.023284 0.001" pos="-0.263261 -0.7526 0.398984" quat="0.0385424 0.488571 -0.335685 -0.804443" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0512563 0.0224414 0.001" pos="-0.205378 -0.759576 0.471195" quat="0.810594 0.0490253 -0.306935 -0.496312" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0563374 0.0208267 0.001" pos="0.0944257 -0.316806 0.630409" quat="0.147488 -0.623666 -0.108441 -0.759953" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0892776 0.0303308 0.001" pos="0.151964 -0.86109 0.523798" quat="0.436811 -0.364787 0.341035 -0.748212" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0830414 0.0293722 0.001" pos="0.0305887 -0.279692 0.518881" quat="0.283194 -0.178028 -0.168489 0.92721" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0975546 0.0391425 0.001" pos="-0.250039 -0.466055 0.474688" quat="0.0578849 -0.257523 0.140667 0.954224" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0635629 0.0279662 0.001" pos="-0.251302 -0.644799 0.400002" quat="0.53727 0.134695 0.195735 -0.809251" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0438812 0.017711 0.001" pos="-0.27956 -0.620472 0.479448" quat="0.298442 0.350466 -0.305825 0.833413" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0832987 0.0280481 0.001" pos="-0.304424 -0.601121 0.533054" quat="-0.000282968 0.498571 0.0651097 0.8644" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.110057 0.0389336 0.001" pos="-0.347106 -0.50227 0.379412" quat="0.373942 -0.276629 -0.0345467 0.884562" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0633011 0.0200655 0.001" pos="0.134142 -0.270216 0.503698" quat="0.818994 0.060342 0.372828 0.43198" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.105703 0.037733 0.001" pos="0.234725 -0.373952 0.564669" quat="0.931453 0.319633 -0.170475 0.034189" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0682206 0.0269692 0.001" pos="0.187999 -0.85965 0.546809" quat="0.566456 -0.241908 -0.130368 -0.776925" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0968568 0.0374648 0.001" pos="0.077846 -0.845076 0.620008" quat="0.570819 -0.292738 0.267897 -0.718819" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0662746 0.0215352 0.001" pos="-0.296515 -0.682521 0.427017" quat="0.0518014 -0.067888 0.066474 0.994127" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0706221 0.0281154 0.001" pos="0.183189 -0.864837 0.540054" quat="0.322981 -0.500372 0.407149 -0.692489" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0494054 0.016493 0.001" pos="-0.181601 -0.556322 0.587438" quat="0.281566 0.141199 -0.435734 -0.84316" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.110638 0.0375932 0.001" pos="0.156785 -0.201828 0.500947" quat="0.675678 -0.320004 0.126553 0.651951" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0939272 0.0370222 0.001" pos="-0.318486 -0.604568 0.3407" quat="0.163474 0.504605 0.110144 -0.840547" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.104414 0.0375957 0.001" pos="-0.223707 -0.456178 0.587777" quat="0.0881223 0.133174 -0.0421369 0.986268" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0503531 0.0171386 0.001" pos="0.0379709 -0.751617 0.618377" quat="0.190083 -0.224674 -0.122458 -0.947837" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.078957 0.0338853 0.001" pos="0.15807 -0.237869 0.521245" quat="0.695248 -0.535589 -0.0302781 0.47839" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0943055 0.0335177 0.001" pos="-0.247747 -0.757544 0.558028" quat="0.442812 -0.447527 -0.350585 -0.693346" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0625096 0.0233053 0.001" pos="-0.0704458 -0.489614 0.632607" quat="0.945484 0.0309768 -0.24994 0.206473" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0607775 0.0240173 0.001" pos="0.134562 -0.239001 0.533927" quat="0.663899 -0.101627 0.303308 0.675955" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0942647 0.0371379 0.001" pos="-0.317438 -0.668527 0.345129" quat="0.230244 0.459395 0.118388 -0.849664" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.116773 0.0459221 0.001" pos="-0.321087 -0.749614 0.373458" quat="0.107453 0.333893 -0.0531637 -0.934956" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0555506 0.024243 0.001" pos="0.166844 -0.786158 0.643533" quat="0.925976 -0.210534 0.121213 -0.289052" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.100465 0.0419579 0.001" pos="-0.302364 -0.592952 0.516965" quat="0.362939 0.284442 -0.363766 0.809347" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.117368 0.049081 0.001" pos="-0.250699 -0.534532 0.54231" quat="0.0803923 -0.0194935 0.142556 -0.986324" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0953198 0.0334839 0.001" pos="0.0775139 -0.832623 0.655275" quat="0.576749 0.0475731 -0.343377 -0.739722" material="leaf"/>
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
    <body name="avocado" pos="0.0274187 -0.386188 0.594875" quat="0.996378 -0.0670842 0.052247 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0204014 0.0204014 0.0244097" pos="0 0 -0.00271117" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0177822 0.0177822 0.0235555" pos="0 0 0.00356537" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0251209 7.3494e-05 0.00174616 0.0580811" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="7.3494e-05 0.00174616 0.0580811 0.000293976 0.00698464 0.0910414" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.000293976 0.00698464 0.0910414 0.000661446 0.0157154 0.124002" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0334052 -0.0166951 0.575944" xyaxes="-0.999582 -0.0289053 0 0.000383143 -0.0132495 0.999912" fovy="69.4"/>
  </worldbody>
</mujoco>
