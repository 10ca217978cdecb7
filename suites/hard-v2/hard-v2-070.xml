<mujoco model="hard-v2-070">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.262621" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.262621 0.0163074 -0.625203 0.499399" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0163074 -0.625203 0.499399 -0.0461433 -0.682764 0.662347" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0461433 -0.682764 0.662347 -0.112683 -0.675974 0.79061" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0461433 -0.682764 0.662347 -0.110639 -0.733015 0.736688" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.0461433 -0.682764 0.662347 -0.0474453 -0.765694 0.760609" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0163074 -0.625203 0.499399 0.0225436 -0.631588 0.660996" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.0225436 -0.631588 0.660996 0.0150614 -0.602595 0.777147" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="0.0225436 -0.631588 0.660996 -0.0159485 -0.625808 0.769249" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.262621 0.0894258 -0.551055 0.471575" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.0894258 -0.551055 0.471575 0.214013 -0.506244 0.549226" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.214013 -0.506244 0.549226 0.282267 -0.515568 0.617647" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.214013 -0.506244 0.549226 0.317202 -0.489886 0.568227" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="0.0894258 -0.551055 0.471575 0.182456 -0.630029 0.60501" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.182456 -0.630029 0.60501 0.196911 -0.661936 0.742671" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.182456 -0.630029 0.60501 0.26273 -0.688317 0.667788" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="0.0894258 -0.551055 0.471575 0.178934 -0.504946 0.577786" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.178934 -0.504946 0.577786 0.193838 -0.465442 0.657246" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.178934 -0.504946 0.577786 0.216744 -0.485062 0.669827" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.012" fromto="0.01 -0.5 0.262621 0.086336 -0.453424 0.416074" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00848528" fromto="0.086336 -0.453424 0.416074 0.115793 -0.451594 0.522081" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.006" fromto="0.115793 -0.451594 0.522081 0.116925 -0.426432 0.591428" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.006" fromto="0.115793 -0.451594 0.522081 0.136002 -0.40535 0.591984" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="0.086336 -0.453424 0.416074 0.0867138 -0.404185 0.511292" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.0867138 -0.404185 0.511292 0.0984 -0.395137 0.577279" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.0867138 -0.404185 0.511292 0.0956324 -0.391491 0.590254" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.0867138 -0.404185 0.511292 0.116371 -0.371057 0.573528" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.012" fromto="0.01 -0.5 0.262621 -0.0695434 -0.438273 0.459436" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="-0.0695434 -0.438273 0.459436 -0.098708 -0.302482 0.552223" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.098708 -0.302482 0.552223 -0.108472 -0.264897 0.562875" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.098708 -0.302482 0.552223 -0.105721 -0.264651 0.56369" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="-0.0695434 -0.438273 0.459436 -0.0929553 -0.391226 0.627706" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.0929553 -0.391226 0.627706 -0.0564311 -0.372062 0.738452" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="-0.0929553 -0.391226 0.627706 -0.169769 -0.335698 0.72928" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="-0.0929553 -0.391226 0.627706 -0.0679576 -0.335512 0.724024" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="-0.0695434 -0.438273 0.459436 -0.0427497 -0.377947 0.582211" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="-0.0427497 -0.377947 0.582211 -0.0325627 -0.367279 0.670876" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="-0.0427497 -0.377947 0.582211 -0.0105742 -0.298765 0.625804" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="-0.0427497 -0.377947 0.582211 -0.0794566 -0.353878 0.67152" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.012" fromto="0.01 -0.5 0.262621 -0.0457048 -0.561335 0.421737" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.0069282" fromto="-0.0457048 -0.561335 0.421737 -0.0522907 -0.601968 0.523815" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="-0.0522907 -0.601968 0.523815 -0.0797613 -0.633128 0.579347" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.004" fromto="-0.0522907 -0.601968 0.523815 -0.0524284 -0.647202 0.593769" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.004" fromto="-0.0522907 -0.601968 0.523815 -0.104832 -0.620684 0.587926" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.0069282" fromto="-0.0457048 -0.561335 0.421737 -0.125809 -0.516377 0.524669" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="-0.125809 -0.516377 0.524669 -0.17988 -0.464028 0.56624" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="-0.125809 -0.516377 0.524669 -0.18327 -0.464689 0.566544" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.0069282" fromto="-0.0457048 -0.561335 0.421737 -0.139947 -0.564644 0.490273" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.00489898" fromto="-0.139947 -0.564644 0.490273 -0.212446 -0.570047 0.502095" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.00489898" fromto="-0.139947 -0.564644 0.490273 -0.168716 -0.561269 0.55554" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.003" fromto="-0.0400979 -0.37517 0.605291 -0.0296589 -0.370096 0.603481" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0561712 0.0175007 0.001" pos="-0.140371 -0.274725 0.727772" quat="0.771437 -0.221813 -0.248769 0.542031" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0484098 0.0209434 0.001" pos="0.291192 -0.472135 0.508609" quat="0.82694 0.222862 0.502598 0.117892" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0960845 0.0432238 0.001" pos="0.338559 -0.728125 0.597042" quat="0.84738 0.351088 0.245954 -0.313354" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.102844 0.0433519 0.001" pos="0.019819 -0.262801 0.676473" quat="0.828822 0.192706 0.0730506 0.520174" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0857469 0.0284387 0.001" pos="-0.179355 -0.355315 0.658554" quat="0.00167439 0.0648621 -0.0842956 -0.994326" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0786074 0.0252196 0.001" pos="0.0750451 -0.303243 0.663376" quat="0.896533 0.391867 -0.197734 0.059745" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0943293 0.0409182 0.001" pos="-0.173266 -0.650003 0.512813" quat="0.121316 0.261701 -0.221905 -0.931425" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0405236 0.015 0.001" pos="0.132614 -0.419907 0.584388" quat="0.814281 -0.263964 -0.186622 -0.482122" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0608261 0.0237652 0.001" pos="-0.234158 -0.594891 0.560871" quat="0.391599 -0.325488 -0.394579 -0.764863" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0855396 0.0369035 0.001" pos="0.0106699 -0.534699 0.801443" quat="0.789705 0.0823899 -0.148192 0.58959" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.107249 0.0459867 0.001" pos="0.0954476 -0.502763 0.640884" quat="0.661433 -0.248496 -0.0478284 -0.706023" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0877913 0.0343639 0.001" pos="0.3521 -0.685483 0.617134" quat="0.939415 -0.22908 0.244025 0.0739843" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0904857 0.0332143 0.001" pos="0.315176 -0.615782 0.618885" quat="0.720543 -0.369869 0.261382 -0.525065" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.105627 0.037353 0.001" pos="-0.101026 -0.294412 0.817115" quat="0.76889 0.428266 -0.276215 0.386137" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.108098 0.0472697 0.001" pos="0.0683707 -0.551083 0.805884" quat="0.851734 0.288486 -0.146799 0.412038" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.107151 0.0447853 0.001" pos="-0.0574294 -0.567493 0.765984" quat="0.747574 0.144223 -0.119998 0.637128" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.098194 0.0338008 0.001" pos="-0.0792519 -0.565155 0.669858" quat="0.66473 0.245731 -0.382244 0.592992" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0702942 0.0268994 0.001" pos="0.199339 -0.559628 0.697452" quat="0.581166 -0.328447 -0.0588068 -0.742233" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0458525 0.0202512 0.001" pos="0.00444984 -0.319179 0.675289" quat="0.888176 0.123533 0.0206681 0.442104" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0637993 0.0240726 0.001" pos="0.269334 -0.651365 0.701361" quat="0.994785 0.0710541 -0.0729812 -0.00526003" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0996797 0.0407626 0.001" pos="0.190372 -0.479383 0.651835" quat="0.869166 -0.020212 -0.3674 -0.330394" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.123047 0.05 0.001" pos="0.232838 -0.364216 0.582492" quat="0.884664 0.451995 0.034369 0.109038" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0777775 0.0258737 0.001" pos="-0.0255469 -0.283144 0.636819" quat="0.818165 0.0569197 -0.0826407 0.566159" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0765425 0.030712 0.001" pos="-0.120285 -0.707232 0.572921" quat="0.608422 -0.113685 0.2109 -0.756585" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0626342 0.0215179 0.001" pos="-0.17784 -0.473453 0.635962" quat="0.15877 0.66256 -0.160243 0.714233" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0749519 0.0234839 0.001" pos="0.277769 -0.686042 0.717839" quat="0.976519 -0.118085 -0.0132801 -0.179696" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0522532 0.0171195 0.001" pos="-0.0206037 -0.740066 0.816695" quat="0.834296 0.059213 -0.481169 0.262526" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.122485 0.0428111 0.001" pos="-0.0311623 -0.18918 0.489644" quat="0.666847 -0.563719 -0.0416993 0.48559" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.046496 0.015 0.001" pos="-0.224347 -0.594094 0.451776" quat="0.389818 0.32447 0.323569 -0.798789" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0404262 0.0176085 0.001" pos="-0.0525318 -0.313809 0.565533" quat="0.527473 -0.251441 0.0808912 0.807469" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.123922 0.05 0.001" pos="0.101708 -0.365325 0.652332" quat="0.409299 0.0912524 0.146037 0.896002" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.11356 0.0364833 0.001" pos="-0.024342 -0.661751 0.88292" quat="0.915903 -0.0685666 -0.394293 0.0308762" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0945619 0.0411668 0.001" pos="0.0298395 -0.47281 0.634709" quat="0.298332 -0.118662 -0.43146 -0.843065" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0567927 0.0228881 0.001" pos="0.259588 -0.688514 0.739511" quat="-0.205783 -0.660133 0.216887 -0.689085" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0733073 0.0306367 0.001" pos="-0.10345 -0.319221 0.667337" quat="0.340716 0.0201957 -0.345761 0.874044" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0690928 0.0264864 0.001" pos="-0.189663 -0.698757 0.769471" quat="0.146608 0.0848634 0.111717 -0.979195" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.113682 0.0374921 0.001" pos="0.320621 -0.651065 0.731121" quat="0.863579 -0.497852 -0.0749945 -0.027409" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0957529 0.0392774 0.001" pos="0.0947777 -0.690474 0.76697" quat="0.182881 -0.0978619 -0.319008 -0.924777" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0519448 0.0207686 0.001" pos="-0.0645272 -0.408902 0.700671" quat="0.739206 -0.166853 -0.284573 -0.587157" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.048182 0.0173988 0.001" pos="0.00394724 -0.675596 0.596507" quat="0.971213 -0.0536929 -0.00948489 -0.23189" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0528316 0.0194738 0.001" pos="0.340237 -0.472186 0.5105" quat="0.814751 -0.285947 0.395099 0.313547" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.115454 0.0488122 0.001" pos="-0.119987 -0.866577 0.72088" quat="0.464391 -0.0794036 0.456901 -0.754505" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.106078 0.0367593 0.001" pos="-0.273723 -0.364598 0.684684" quat="0.0943795 0.113566 0.0797275 -0.985819" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0571911 0.0176982 0.001" pos="0.248958 -0.608574 0.665103" quat="0.928309 -0.263463 -0.195977 0.174423" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0724827 0.0321518 0.001" pos="-0.0667034 -0.274484 0.643411" quat="0.676023 0.213434 0.198234 0.676862" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0685112 0.0210671 0.001" pos="-0.126232 -0.573342 0.603842" quat="0.326284 0.276026 0.0706393 0.901309" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0841218 0.034076 0.001" pos="0.0346831 -0.467021 0.584951" quat="0.406092 -0.219998 -0.100625 -0.881229" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0634027 0.0226998 0.001" pos="0.349459 -0.494715 0.634817" quat="0.833465 0.23394 -0.488701 0.108531" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0407822 0.015 0.001" pos="-0.0345823 -0.653009 0.73911" quat="0.888711 0.0719228 -0.334472 0.305202" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0436096 0.0169288 0.001" pos="0.275114 -0.727179 0.629207" quat="0.808594 -0.129651 0.408777 -0.402824" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.103149 0.0361516 0.001" pos="0.124161 -0.442056 0.721931" quat="0.316107 0.176356 -0.404931 0.839646" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0849411 0.0305062 0.001" pos="-0.0917205 -0.716202 0.614241" quat="0.732702 -0.169534 -0.0273087 -0.658529" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.102761 0.0398536 0.001" pos="-0.253878 -0.411583 0.761446" quat="0.364266 -0.100951 -0.120549 -0.917925" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.058157 0.0182417 0.001" pos="0.269452 -0.571707 0.66277" quat="0.474833 -0.432376 0.0471839 -0.765087" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0797708 0.02844 0.001" pos="0.177905 -0.432573 0.593286" quat="0.922028 0.307121 -0.171152 -0.162014" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.102863 0.0381106 0.001" pos="0.0754013 -0.252098 0.560959" quat="0.68049 -0.635467 0.0646256 0.35908" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0596637 0.0236508 0.001" pos="-0.0887504 -0.316104 0.713177" quat="0.835594 0.250956 -0.17973 0.454423" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0771369 0.0333056 0.001" pos="-0.0299846 -0.732242 0.566317" quat="0.781692 -0.103698 0.264248 -0.555317" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0516696 0.0217547 0.001" pos="-0.103775 -0.413685 0.665773" quat="0.444541 -0.195606 0.0339185 -0.873482" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.104906 0.0441892 0.001" pos="0.140285 -0.767002 0.754161" quat="0.504217 -0.0981591 0.0714301 -0.855002" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0512321 0.0212471 0.001" pos="0.145133 -0.62748 0.756662" quat="0.0354674 0.348197 0.587927 0.729276" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.117226 0.0472838 0.001" pos="-0.202699 -0.401784 0.671653" quat="0.175687 -0.0557133 0.294499 -0.93771" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0749641 0.0315805 0.001" pos="-0.0186312 -0.637864 0.643662" quat="0.908146 0.089442 -0.408981 0.00252578" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0747925 0.0246807 0.001" pos="-0.0542401 -0.22371 0.612717" quat="0.708728 0.534041 -0.0706531 0.455535" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.11011 0.0461231 0.001" pos="-0.0129618 -0.690971 0.852979" quat="0.884572 -0.238733 -0.36731 -0.160072" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0412001 0.0170873 0.001" pos="0.117765 -0.445521 0.58426" quat="0.739695 0.376898 -0.407121 -0.380856" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0972945 0.0344221 0.001" pos="-0.0275659 -0.778201 0.777358" quat="0.828842 0.254566 -0.449026 -0.215855" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.119307 0.0487953 0.001" pos="0.0627227 -0.3133 0.713798" quat="0.920808 -0.378188 -0.0157396 0.0940193" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0870279 0.0352785 0.001" pos="0.141402 -0.744006 0.736974" quat="0.378516 -0.305654 0.455967 -0.745249" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0899529 0.0281524 0.001" pos="0.290675 -0.624796 0.707985" quat="0.982575 -0.0985296 -0.11817 0.10428" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.12096 0.039337 0.001" pos="-0.0633537 -0.836149 0.642251" quat="0.648565 0.133647 0.172062 -0.729312" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0633459 0.0277443 0.001" pos="0.218825 -0.619938 0.692481" quat="0.714382 0.316428 -0.462779 0.418769" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0648317 0.0283506 0.001" pos="0.0520904 -0.629368 0.805369" quat="0.933819 -0.167888 -0.306899 -0.0748867" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0640038 0.0285352 0.001" pos="0.288594 -0.591365 0.632705" quat="0.640782 0.387497 -0.466077 -0.471187" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.10885 0.0383376 0.001" pos="-0.0235025 -0.418886 0.580229" quat="0.0851989 -0.19614 -0.0535545 -0.975398" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0716158 0.0230425 0.001" pos="0.157436 -0.738624 0.750609" quat="0.521284 -0.0196191 -0.0558589 -0.851327" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.124207 0.0479332 0.001" pos="0.380755 -0.506633 0.527238" quat="0.967008 -0.0538339 0.246518 0.0350096" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0567018 0.0253846 0.001" pos="-0.123535 -0.292522 0.738315" quat="0.293667 0.161869 0.171284 0.926402" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.113987 0.0417916 0.001" pos="-0.0195292 -0.564347 0.679604" quat="0.789396 -0.0653182 -0.522935 0.314845" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0934815 0.0357794 0.001" pos="-0.0999577 -0.281685 0.782093" quat="0.866569 -0.149054 -0.399642 0.25909" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.114072 0.0448819 0.001" pos="0.0828077 -0.310396 0.681528" quat="0.939571 -0.253236 -0.0998739 0.20761" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0983919 0.0424841 0.001" pos="-0.0679268 -0.84568 0.688756" quat="0.630395 0.104019 0.204361 -0.741633" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0828439 0.0345292 0.001" pos="-0.150596 -0.403172 0.785126" quat="0.636129 -0.302449 -0.373262 -0.603771" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0584816 0.0234138 0.001" pos="0.134716 -0.450731 0.593946" quat="0.876886 0.110403 -0.23296 -0.405725" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.114132 0.0487411 0.001" pos="0.00618122 -0.246124 0.672967" quat="0.710869 -0.385859 -0.32784 0.48816" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.041596 0.015 0.001" pos="-0.144592 -0.692484 0.741187" quat="0.301114 0.167711 0.0780482 0.935474" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.117544 0.05 0.001" pos="-0.0901646 -0.23021 0.560281" quat="0.507473 -0.044273 0.255921 0.821593" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.111542 0.0383082 0.001" pos="-0.230575 -0.717122 0.699595" quat="0.0900089 -0.134179 0.182577 0.969825" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.102798 0.0404825 0.001" pos="0.1066 -0.28777 0.620742" quat="0.919033 0.390808 0.0380862 0.0345855" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0858379 0.0262432 0.001" pos="0.0205046 -0.40922 0.606913" quat="0.0791862 0.127261 0.162119 0.975321" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.109037 0.0368122 0.001" pos="-0.127603 -0.246094 0.64256" quat="0.488891 0.219322 0.462187 0.706588" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0758362 0.0297054 0.001" pos="-0.15126 -0.385635 0.543314" quat="0.744859 -0.228047 -0.073578 0.622708" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0789368 0.0322744 0.001" pos="-0.0544116 -0.45987 0.75999" quat="0.711191 -0.193223 -0.118437 -0.665466" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0762666 0.0283789 0.001" pos="0.119463 -0.338344 0.574222" quat="0.710858 -0.0960285 -0.0163084 0.696559" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.104205 0.0420576 0.001" pos="0.301213 -0.624232 0.75132" quat="0.838281 -0.089765 -0.488177 0.225634" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0858512 0.0371685 0.001" pos="-0.0453421 -0.264493 0.652736" quat="0.770045 -0.112206 -0.168106 0.605129" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0681104 0.0251847 0.001" pos="0.336001 -0.503118 0.559648" quat="0.952374 0.175539 0.2488 0.0163529" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0880526 0.027328 0.001" pos="0.0581425 -0.335992 0.673227" quat="0.942876 0.0495129 -0.328656 -0.0227667" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.122368 0.0432182 0.001" pos="0.27317 -0.548928 0.732123" quat="0.886836 0.0477285 -0.324819 -0.325171" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0760418 0.0254902 0.001" pos="0.0112478 -0.400698 0.618945" quat="0.0694817 -0.188652 -0.119158 -0.972309" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0848316 0.0302729 0.001" pos="0.0648856 -0.413665 0.661551" quat="0.0732648 -0.372087 -0.069758 -0.922668" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0918057 0.0407124 0.001" pos="0.295847 -0.448152 0.64589" quat="0.950083 0.29218 0.0295244 0.105362" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0552867 0.0227795 0.001" pos="0.160219 -0.42242 0.567838" quat="0.958036 -0.213405 -0.0268403 -0.189486" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0881863 0.0295267 0.001" pos="0.136572 -0.507174 0.652601" quat="0.771088 0.024948 -0.400416 -0.494438" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.100273 0.0335789 0.001" pos="0.389063 -0.578667 0.552674" quat="0.860673 0.266345 -0.0548254 -0.430461" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.100183 0.0384044 0.001" pos="-0.20464 -0.374572 0.498037" quat="0.558313 -0.284259 0.139902 0.766753" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0881473 0.0332328 0.001" pos="-0.077474 -0.707989 0.779255" quat="0.434525 -0.113782 0.120206 -0.88532" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.082694 0.0337177 0.001" pos="-0.0747645 -0.552559 0.753818" quat="0.408443 0.0823619 0.197604 0.887324" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0817606 0.0249563 0.001" pos="-0.0967976 -0.298824 0.686714" quat="0.408291 -0.0756138 -0.440505 0.79595" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.115579 0.0461068 0.001" pos="-0.0961869 -0.684059 0.852409" quat="0.679258 0.267184 -0.512895 0.451841" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.12864 -0.326239 0.3" quat="0.965588 0 0 -0.260075" material="board"/>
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
    <body name="avocado" pos="-0.01864 -0.366239 0.513463" quat="0.999938 0.00895694 0.00661041 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0197233 0.0197233 0.0269508" pos="0 0 -0.00717226" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0143993 0.0143993 0.024691" pos="0 0 0.00943202" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0321231 -0.00135649 -0.000249437 0.0513885" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00135649 -0.000249437 0.0513885 -0.00542596 -0.000997747 0.0706539" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00542596 -0.000997747 0.0706539 -0.0122084 -0.00224493 0.0899193" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0031851 -0.0625169 0.477981" xyaxes="-0.999898 -0.0143065 0 -0.000902548 0.0630802 0.998008" fovy="69.4"/>
  </worldbody>
</mujoco>
