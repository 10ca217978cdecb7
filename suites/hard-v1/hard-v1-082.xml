<mujoco model="hard-v1-082">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.31704" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.31704 -0.0260428 -0.583726 0.479263" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0260428 -0.583726 0.479263 -0.0275121 -0.681594 0.570862" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.0275121 -0.681594 0.570862 -0.0207197 -0.703693 0.650911" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.0275121 -0.681594 0.570862 -0.0145505 -0.726936 0.666596" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.0275121 -0.681594 0.570862 -0.0066147 -0.710215 0.667435" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.0260428 -0.583726 0.479263 -0.0732596 -0.563487 0.580635" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0732596 -0.563487 0.580635 -0.0977472 -0.50954 0.648414" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.0732596 -0.563487 0.580635 -0.0841079 -0.517108 0.651428" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0260428 -0.583726 0.479263 -0.00553285 -0.660918 0.587075" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.00553285 -0.660918 0.587075 -0.0335769 -0.707414 0.677082" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.00553285 -0.660918 0.587075 0.00803473 -0.674022 0.67361" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.00553285 -0.660918 0.587075 0.00911624 -0.67193 0.692552" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.31704 0.0629412 -0.541042 0.449325" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="0.0629412 -0.541042 0.449325 0.147301 -0.539357 0.499518" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.147301 -0.539357 0.499518 0.211257 -0.545308 0.50855" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="0.147301 -0.539357 0.499518 0.220774 -0.543238 0.507784" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="0.0629412 -0.541042 0.449325 0.151626 -0.52655 0.507429" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.151626 -0.52655 0.507429 0.216393 -0.531338 0.531339" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.151626 -0.52655 0.507429 0.208543 -0.531905 0.562087" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.151626 -0.52655 0.507429 0.222946 -0.54054 0.530499" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.31704 0.0112961 -0.446653 0.463792" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="0.0112961 -0.446653 0.463792 -0.0323002 -0.426008 0.548674" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.0323002 -0.426008 0.548674 -0.0348319 -0.420904 0.608673" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.0323002 -0.426008 0.548674 -0.075529 -0.390188 0.587921" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.0323002 -0.426008 0.548674 -0.0350458 -0.382905 0.609207" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="0.0112961 -0.446653 0.463792 0.0531495 -0.43903 0.558653" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="0.0531495 -0.43903 0.558653 0.0546948 -0.397884 0.610897" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.006" fromto="0.0531495 -0.43903 0.558653 0.0502703 -0.400089 0.608111" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.003" fromto="-0.0841079 -0.517108 0.651428 0.0370128 -0.342561 0.645483" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0611761 0.0236133 0.001" pos="0.0833934 -0.65801 0.70214" quat="0.990836 0.0760223 -0.0561121 0.0965163" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0530383 0.0230214 0.001" pos="0.250604 -0.499443 0.539814" quat="0.877386 -0.139083 -0.31485 0.334245" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.124838 0.0381823 0.001" pos="0.0036074 -0.541437 0.722264" quat="0.892712 0.14783 -0.422758 0.0498813" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0700426 0.0266465 0.001" pos="-0.0243512 -0.367212 0.595149" quat="0.237513 0.0438807 0.280458 0.928981" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0421584 0.0152718 0.001" pos="0.0456961 -0.717 0.67486" quat="0.909968 -0.0374966 0.00499862 -0.41295" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0604558 0.01992 0.001" pos="0.247519 -0.482552 0.502381" quat="0.769234 -0.488348 -0.0842422 0.40336" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0722594 0.0247767 0.001" pos="-0.0473194 -0.561412 0.686408" quat="0.770804 -0.339989 -0.415809 -0.342594" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.122387 0.0481023 0.001" pos="0.274246 -0.492543 0.607729" quat="0.869023 -0.162461 -0.448448 0.131529" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.104707 0.0464397 0.001" pos="-0.0500229 -0.819758 0.650895" quat="0.570299 0.22883 -0.293688 -0.732218" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0561323 0.0216321 0.001" pos="0.00763769 -0.605868 0.681896" quat="0.559648 0.45427 0.183632 0.668365" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0720852 0.0286462 0.001" pos="-0.120276 -0.440491 0.603955" quat="0.597199 -0.00292672 0.359038 0.717242" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.110166 0.0400964 0.001" pos="0.0153003 -0.599285 0.709526" quat="0.755213 -0.1887 -0.445737 0.442001" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0864334 0.0304468 0.001" pos="-0.177582 -0.480815 0.642989" quat="0.193073 -0.00210344 0.138938 0.971295" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.110296 0.0471068 0.001" pos="-0.142267 -0.706753 0.646273" quat="0.10398 -0.138692 -0.268386 -0.947587" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0659264 0.0207502 0.001" pos="-0.04428 -0.448932 0.652526" quat="0.888243 -0.203393 -0.118903 0.394357" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0942122 0.0308071 0.001" pos="0.00244726 -0.817343 0.65614" quat="0.651089 -0.349748 0.353655 -0.573312" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0670075 0.026265 0.001" pos="0.24601 -0.612284 0.47643" quat="0.843623 -0.0137338 0.239952 -0.480139" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.05073 0.0174294 0.001" pos="0.0284223 -0.775459 0.655676" quat="0.87755 0.238315 -0.0182296 -0.415667" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0714462 0.0257345 0.001" pos="0.239796 -0.505326 0.596271" quat="0.716552 0.441834 -0.307646 0.443497" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.10248 0.0384973 0.001" pos="0.190771 -0.610183 0.591682" quat="0.783626 -0.0377933 -0.414245 -0.461415" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.10867 0.0334635 0.001" pos="0.0691783 -0.741163 0.737055" quat="0.758292 -0.583466 -0.113882 -0.267566" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0969956 0.0396891 0.001" pos="-0.0399531 -0.357829 0.688453" quat="0.681529 0.437076 -0.371602 0.454307" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0448049 0.0186864 0.001" pos="-0.130528 -0.466325 0.623226" quat="0.393844 -0.266119 -0.0584873 0.877865" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0860716 0.0286961 0.001" pos="-0.00218566 -0.525369 0.710045" quat="0.892442 0.329872 -0.300761 0.0653757" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0406566 0.0153422 0.001" pos="-0.0121976 -0.408347 0.65312" quat="0.761284 -0.354552 -0.310935 -0.445038" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.109248 0.0434742 0.001" pos="-0.0746739 -0.835348 0.658258" quat="0.495398 0.112391 -0.125598 -0.852159" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0760849 0.0327281 0.001" pos="-0.122501 -0.698819 0.674431" quat="0.0216811 0.0280553 0.324645 0.945171" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0964523 0.0393439 0.001" pos="-0.0912255 -0.582618 0.741313" quat="0.440549 -0.523436 -0.0508819 -0.727559" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.121123 0.05 0.001" pos="0.0702487 -0.821489 0.651961" quat="0.649394 -0.600516 0.360918 -0.295646" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.111824 0.0336482 0.001" pos="0.29702 -0.603655 0.508977" quat="0.923136 0.0930054 0.181484 -0.325934" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0595533 0.0231185 0.001" pos="0.0566923 -0.715636 0.685436" quat="0.983256 -0.104908 -0.135194 0.0626471" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0416032 0.015 0.001" pos="0.0198373 -0.721873 0.659735" quat="0.7877 -0.146739 0.04677 -0.596498" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0888583 0.0291978 0.001" pos="0.237235 -0.536814 0.622023" quat="0.762729 0.289163 -0.541342 0.203909" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0431921 0.0170962 0.001" pos="-0.152189 -0.522383 0.66446" quat="0.122206 -0.13149 -0.0725893 -0.981074" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0656081 0.0210631 0.001" pos="0.0849805 -0.679824 0.67294" quat="0.994456 0.0683246 -0.0488118 -0.0632985" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.118701 0.0365237 0.001" pos="0.0448655 -0.621701 0.70621" quat="0.848823 0.146104 -0.27159 0.42941" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.12271 0.0435751 0.001" pos="0.22912 -0.613935 0.424777" quat="0.855764 -0.0631521 0.392168 -0.331489" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0486563 0.0181138 0.001" pos="0.260883 -0.550843 0.531199" quat="0.847985 0.438214 0.15426 -0.255135" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.114608 0.0495287 0.001" pos="-0.081919 -0.761316 0.685104" quat="0.346265 -0.214962 0.185209 -0.894198" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0645102 0.0255383 0.001" pos="-0.00739611 -0.424502 0.668611" quat="0.746917 -0.338619 -0.326159 -0.470184" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.117639 0.0496244 0.001" pos="0.316521 -0.575465 0.498553" quat="0.833375 -0.461 0.303504 -0.0291435" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.123639 0.05 0.001" pos="-0.0319559 -0.283979 0.630215" quat="0.675139 -0.23358 -0.328777 0.617684" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0940701 0.0321866 0.001" pos="0.215266 -0.627584 0.543908" quat="0.818136 0.0205771 -0.163221 -0.55099" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.119366 0.0475938 0.001" pos="-0.0380683 -0.616512 0.775929" quat="0.662255 0.211435 -0.356052 0.624452" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0672777 0.0231709 0.001" pos="0.249441 -0.550108 0.4348" quat="0.795258 0.328588 0.448296 -0.242127" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.118337 0.0482769 0.001" pos="-0.0867588 -0.627253 0.701542" quat="0.444685 0.244533 -0.326515 0.7974" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0586347 0.0191761 0.001" pos="0.0839904 -0.436615 0.656972" quat="0.823691 0.215245 -0.515373 -0.0979406" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0845645 0.0359989 0.001" pos="0.242627 -0.620502 0.459246" quat="0.828694 0.166497 0.188631 -0.499963" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0924197 0.0340448 0.001" pos="-0.0465961 -0.5692 0.737557" quat="0.70199 -0.426397 -0.263916 -0.505712" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.11707 0.0459666 0.001" pos="-0.1772 -0.353826 0.511873" quat="0.175113 -0.290555 0.0905223 0.936333" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.100774 0.0335961 0.001" pos="0.0981845 -0.744922 0.697829" quat="0.93995 -0.0496163 -0.0164216 -0.337286" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0798955 0.0300875 0.001" pos="-0.140132 -0.384855 0.524469" quat="0.0774211 -0.286069 -0.047982 0.95387" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0569698 0.0231338 0.001" pos="-0.0834968 -0.335993 0.588747" quat="0.389965 -0.0978962 0.0366536 0.914877" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.117075 0.0410525 0.001" pos="-0.152394 -0.428785 0.566437" quat="0.498624 -0.100673 0.266359 0.818713" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0818976 0.0314275 0.001" pos="-0.136055 -0.443184 0.641932" quat="0.351766 -0.252868 -0.153907 -0.888049" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.123904 0.0388056 0.001" pos="-0.0683082 -0.564024 0.711248" quat="0.177325 0.457546 0.557325 0.669774" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0759162 0.0320003 0.001" pos="0.280905 -0.477052 0.503963" quat="0.884694 -0.220058 0.0592824 0.406666" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0770745 0.0294729 0.001" pos="-0.107959 -0.349765 0.570107" quat="0.311132 -0.0147277 0.13947 0.939962" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0719695 0.0318061 0.001" pos="-0.0107584 -0.483341 0.628279" quat="0.941425 -0.0995376 -0.0687273 0.314782" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0630608 0.0201634 0.001" pos="-0.102786 -0.358482 0.526188" quat="0.361197 -0.308006 0.0972459 0.874764" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0852098 0.0298439 0.001" pos="0.042932 -0.628591 0.680104" quat="0.764894 0.436971 0.0136645 0.473082" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0850125 0.0269814 0.001" pos="-0.176685 -0.537993 0.632272" quat="0.0338891 0.08636 -0.179171 0.979434" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.113828 0.0393909 0.001" pos="-0.0736941 -0.381392 0.637773" quat="0.0896971 0.104065 -0.14698 0.979552" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.105782 0.0346215 0.001" pos="0.302513 -0.585035 0.50791" quat="0.932165 -0.141687 0.270217 -0.194872" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.115717 0.0488228 0.001" pos="0.127716 -0.723935 0.673761" quat="0.978106 -0.0625745 -0.00627692 -0.198378" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.115477 0.05 0.001" pos="-0.0651173 -0.774162 0.674144" quat="0.482034 -0.0969527 -0.0708664 -0.867883" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0707281 0.0314064 0.001" pos="0.0478115 -0.748497 0.635592" quat="0.81958 0.486215 -0.163438 -0.255288" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0402368 0.0178117 0.001" pos="-0.129622 -0.547598 0.642711" quat="0.0318573 -0.215335 0.3398 -0.91496" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0866201 0.0350227 0.001" pos="-0.179805 -0.520967 0.633385" quat="0.0843181 0.0265475 -0.298652 0.950259" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.123415 0.0409762 0.001" pos="-0.121304 -0.438029 0.701164" quat="0.284143 -0.327651 -0.174072 -0.884085" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0730587 0.0311891 0.001" pos="0.252163 -0.596958 0.490799" quat="0.862276 0.0916338 0.197458 -0.457267" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.111305 0.0414842 0.001" pos="0.0736781 -0.364021 0.631031" quat="0.919523 0.287489 -0.0495094 0.263394" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0770727 0.0296215 0.001" pos="0.0102795 -0.624458 0.675924" quat="0.822467 0.0257219 -0.275327 0.497073" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0670761 0.0273386 0.001" pos="0.234035 -0.578984 0.593253" quat="0.786884 0.0979178 -0.527303 -0.30525" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0410808 0.0164029 0.001" pos="-0.0413436 -0.673425 0.664826" quat="0.341627 0.440088 0.048947 0.828986" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0592863 0.0188401 0.001" pos="-0.0987973 -0.468096 0.586062" quat="0.627051 -0.153958 0.149798 0.748775" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.079292 0.0323947 0.001" pos="0.0921811 -0.441467 0.683664" quat="0.762551 -0.343267 -0.334243 -0.434701" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0856199 0.0384382 0.001" pos="-0.10659 -0.749667 0.648694" quat="0.227542 -0.174751 0.283912 -0.914921" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0726452 0.0272837 0.001" pos="-0.109985 -0.672197 0.701644" quat="0.210772 0.140292 -0.0210282 0.967187" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.102466 0.0317444 0.001" pos="0.0133698 -0.287333 0.567158" quat="0.826651 -0.144882 0.0757148 0.538446" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0403857 0.015 0.001" pos="0.00905969 -0.749844 0.647494" quat="0.839485 -0.255508 0.157958 -0.452802" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0944 0.0423542 0.001" pos="-0.134206 -0.671822 0.701067" quat="0.18031 0.0870231 -0.13995 0.969706" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.106391 0.0338419 0.001" pos="0.0786053 -0.769428 0.693307" quat="0.888957 -0.0245656 -0.0283597 -0.456451" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0936772 0.0390091 0.001" pos="-0.116801 -0.65175 0.637857" quat="0.185841 0.21755 -0.0751497 0.955242" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0463017 0.0153006 0.001" pos="-0.0847857 -0.553695 0.681091" quat="0.569136 -0.464164 -0.290905 -0.613196" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0440771 0.015 0.001" pos="0.240925 -0.509 0.540248" quat="0.87379 0.156121 -0.243078 0.391192" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0814501 0.0282977 0.001" pos="-0.0786422 -0.690481 0.728005" quat="0.0987985 -0.187874 -0.00199949 -0.977209" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0452729 0.015 0.001" pos="0.216635 -0.523856 0.582968" quat="0.683497 -0.411932 -0.546789 -0.253309" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.046666 0.0150503 0.001" pos="-0.0481576 -0.505595 0.679416" quat="0.910654 -0.222775 -0.347913 0.00605534" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0894882 0.0375544 0.001" pos="0.0184864 -0.523621 0.632081" quat="0.895385 -0.386965 -0.211312 0.0623821" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0796171 0.0268827 0.001" pos="0.0433844 -0.640861 0.667451" quat="0.920627 0.0139302 -0.205042 0.331978" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.114353 0.0444153 0.001" pos="-0.0716463 -0.298918 0.621417" quat="0.562511 0.200741 0.152056 0.787504" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.101516 0.0339735 0.001" pos="0.159482 -0.424818 0.629898" quat="0.975067 -0.0521541 -0.214106 -0.026125" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0407026 0.015 0.001" pos="-0.03689 -0.646901 0.705201" quat="0.210794 0.236858 0.063545 0.94627" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.106525 0.0381566 0.001" pos="-0.0292232 -0.56506 0.727231" quat="0.488913 0.333013 0.136383 0.794648" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.09257 0.0374861 0.001" pos="-0.127921 -0.368481 0.556233" quat="0.233077 0.0584265 0.289552 0.92651" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0652536 0.0253394 0.001" pos="0.263253 -0.529407 0.465995" quat="0.847494 -0.320611 0.369754 0.205535" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0726446 0.0236593 0.001" pos="-0.0180132 -0.749946 0.64895" quat="0.624703 -0.0415852 -0.0891272 -0.774644" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0511953 0.0196525 0.001" pos="-0.137477 -0.532064 0.591658" quat="0.151452 -0.0868158 -0.396944 0.901088" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0788976 0.0251135 0.001" pos="0.0269409 -0.759925 0.675632" quat="0.781493 -0.064763 -0.0176682 -0.620292" material="leaf"/>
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
    <geom name="spare_188" type="sphere" size="0.001" pos="238 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_189" type="sphere" size="0.001" pos="239 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_190" type="sphere" size="0.001" pos="240 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_191" type="sphere" size="0.001" pos="241 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="0.0453433 -0.357572 0.568363" quat="0.999901 -0.0125672 -0.00631747 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0201097 0.0201097 0.0178049" pos="0 0 -0.00653918" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0131725 0.0131725 0.0157446" pos="0 0 0.00859947" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0223441 -0.000817013 0.00145181 0.0407535" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000817013 0.00145181 0.0407535 -0.00326805 0.00580722 0.059163" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00326805 0.00580722 0.059163 -0.00735312 0.0130662 0.0775724" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0487125 -0.0678319 0.593148" xyaxes="-0.999932 0.0116277 0 -0.000991011 -0.0852223 0.996361" fovy="69.4"/>
  </worldbody>
</mujoco>
