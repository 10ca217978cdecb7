<mujoco model="hard-v2-027">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.312522" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.312522 0.138069 -0.515893 0.542189" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.138069 -0.515893 0.542189 0.214207 -0.462651 0.684822" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.214207 -0.462651 0.684822 0.229871 -0.427881 0.796417" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.214207 -0.462651 0.684822 0.265794 -0.466752 0.775858" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.214207 -0.462651 0.684822 0.236426 -0.479428 0.798755" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.138069 -0.515893 0.542189 0.259477 -0.467208 0.656238" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.259477 -0.467208 0.656238 0.313041 -0.438074 0.774586" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.259477 -0.467208 0.656238 0.379168 -0.468979 0.704143" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.138069 -0.515893 0.542189 0.268316 -0.491855 0.633029" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.268316 -0.491855 0.633029 0.349629 -0.440927 0.678182" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.268316 -0.491855 0.633029 0.334398 -0.474774 0.73273" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.312522 -0.0312424 -0.467881 0.468347" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="-0.0312424 -0.467881 0.468347 -0.0912091 -0.490262 0.556844" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.0912091 -0.490262 0.556844 -0.146618 -0.481363 0.597459" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.0912091 -0.490262 0.556844 -0.125865 -0.527947 0.598446" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.0912091 -0.490262 0.556844 -0.118248 -0.463122 0.614732" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="-0.0312424 -0.467881 0.468347 -0.0565757 -0.373959 0.534969" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.0565757 -0.373959 0.534969 -0.0854929 -0.33796 0.613472" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.0565757 -0.373959 0.534969 -0.114007 -0.317303 0.576203" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.0565757 -0.373959 0.534969 -0.0908231 -0.292921 0.558682" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.312522 -0.0551316 -0.647044 0.548809" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="-0.0551316 -0.647044 0.548809 -0.208659 -0.715196 0.685406" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.208659 -0.715196 0.685406 -0.344779 -0.732077 0.746112" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.208659 -0.715196 0.685406 -0.257638 -0.798526 0.763942" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.208659 -0.715196 0.685406 -0.299192 -0.800394 0.726189" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="-0.0551316 -0.647044 0.548809 -0.116498 -0.666648 0.764363" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="-0.116498 -0.666648 0.764363 -0.105679 -0.668511 0.915772" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.006" fromto="-0.116498 -0.666648 0.764363 -0.205599 -0.704098 0.868757" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.003" fromto="0.214207 -0.462651 0.684822 -0.0523014 -0.323421 0.673477" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.080357 0.0292014 0.001" pos="-0.246648 -0.884715 0.724652" quat="0.697488 0.26671 0.0415347 -0.663815" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0655115 0.0274921 0.001" pos="0.221647 -0.52758 0.791111" quat="0.543121 -0.163686 -0.249598 -0.784811" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0439689 0.015 0.001" pos="0.36218 -0.42778 0.747057" quat="0.897517 -0.410246 0.0487935 0.154212" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.117928 0.0455668 0.001" pos="-0.0195373 -0.213067 0.628732" quat="0.850245 0.177536 -0.229332 0.439285" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0640569 0.0227648 0.001" pos="0.263927 -0.405985 0.76521" quat="0.844038 0.176542 -0.0667128 0.501979" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.054154 0.0218267 0.001" pos="0.234416 -0.548146 0.806244" quat="0.696291 0.0254894 -0.103739 -0.709766" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.108298 0.042892 0.001" pos="-0.361519 -0.790492 0.629557" quat="0.0728589 0.37045 0.0244616 -0.925667" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.101806 0.0380746 0.001" pos="0.247772 -0.349152 0.797014" quat="0.452759 0.226485 0.0446668 0.861231" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0419061 0.015 0.001" pos="-0.0770779 -0.29524 0.574723" quat="0.69275 0.0132024 0.137132 0.707897" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0831423 0.0294677 0.001" pos="-0.188203 -0.282705 0.551991" quat="0.0442695 -0.0438862 -0.199441 0.977925" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0875054 0.0337999 0.001" pos="0.209344 -0.389455 0.832426" quat="0.546659 0.284558 -0.00220388 0.787519" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0715805 0.0277512 0.001" pos="-0.342152 -0.783835 0.775675" quat="0.1005 0.0427991 -0.266369 0.957661" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.104253 0.0361675 0.001" pos="0.359085 -0.359729 0.730008" quat="0.779049 -0.10218 -0.0923987 0.61164" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0785218 0.0242384 0.001" pos="0.33603 -0.367515 0.632874" quat="0.694043 -0.248844 0.0137772 0.675419" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0871417 0.0315967 0.001" pos="-0.220511 -0.834276 0.75507" quat="0.77676 0.1522 -0.419144 -0.444744" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.088084 0.0269633 0.001" pos="-0.358688 -0.643092 0.716058" quat="0.456579 -0.0197506 0.0624118 0.887271" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0749329 0.0318334 0.001" pos="-0.0232662 -0.63627 0.93179" quat="0.939725 -0.274059 -0.138606 0.150321" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.118386 0.0361348 0.001" pos="0.363201 -0.595625 0.773133" quat="0.789601 -0.0680127 -0.180085 -0.582644" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.105938 0.0438097 0.001" pos="0.409077 -0.425136 0.812813" quat="0.600302 0.51312 -0.283322 0.544127" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0723845 0.0243107 0.001" pos="-0.20349 -0.543189 0.561325" quat="0.0864056 0.219937 -0.0148299 -0.971567" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0877475 0.0332454 0.001" pos="-0.144908 -0.522746 0.691488" quat="0.449054 -0.553779 -0.184837 -0.676399" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.102818 0.03214 0.001" pos="0.316585 -0.364332 0.769695" quat="0.465511 0.455742 0.331236 0.682554" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0877505 0.0311374 0.001" pos="0.339568 -0.516258 0.730995" quat="0.954264 -0.106352 0.139377 -0.242164" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0554608 0.0245052 0.001" pos="0.376908 -0.463373 0.765868" quat="0.884557 0.432092 -0.0518518 -0.167828" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0618572 0.0197978 0.001" pos="0.355563 -0.495951 0.748976" quat="0.937338 0.014275 -0.068303 -0.341362" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0658309 0.0252456 0.001" pos="-0.337653 -0.777045 0.665385" quat="0.0563254 0.316934 0.151251 -0.934614" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.112369 0.0345267 0.001" pos="-0.181257 -0.824091 0.883315" quat="0.737409 0.123957 -0.239469 -0.619288" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0721825 0.0312112 0.001" pos="-0.180007 -0.679026 0.948238" quat="0.804195 -0.00686965 -0.568301 0.173948" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.116868 0.0491211 0.001" pos="-0.407994 -0.758713 0.787947" quat="0.102102 0.277553 0.228174 0.927619" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0658699 0.0238609 0.001" pos="-0.123347 -0.299631 0.500128" quat="0.424255 -0.303392 0.23382 0.820542" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0765424 0.0239793 0.001" pos="-0.407702 -0.730972 0.679633" quat="-0.0886917 -0.385296 -0.220896 0.891564" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0508537 0.0155139 0.001" pos="-0.250989 -0.754947 0.803107" quat="0.533004 0.39397 -0.449979 0.598509" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.120571 0.0486274 0.001" pos="0.328985 -0.586795 0.807522" quat="0.696214 0.0085914 -0.41374 -0.586542" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.109672 0.0405772 0.001" pos="0.301548 -0.337228 0.759957" quat="0.823233 0.352778 0.216801 0.388371" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0616152 0.0259509 0.001" pos="-0.166 -0.449982 0.552985" quat="0.208472 -0.158596 -0.0306509 0.964597" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.077754 0.0251143 0.001" pos="0.15364 -0.45845 0.834569" quat="0.0833887 -0.297949 0.246404 -0.918454" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.111589 0.0496384 0.001" pos="-0.420533 -0.680269 0.664679" quat="0.238467 -0.31045 0.0649126 0.9179" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.123758 0.0374213 0.001" pos="-0.263842 -0.863159 0.827187" quat="0.737201 -0.0875631 -0.485416 -0.461778" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0421644 0.015 0.001" pos="-0.0829442 -0.29133 0.582475" quat="0.675507 -0.0241492 0.112492 0.728321" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0426314 0.0161706 0.001" pos="0.363737 -0.426033 0.723513" quat="0.846635 -0.194284 -0.0191631 0.495072" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0467911 0.0185068 0.001" pos="-0.299642 -0.85161 0.691623" quat="0.596846 0.374343 0.0237753 -0.709279" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0666825 0.0283858 0.001" pos="0.287623 -0.478019 0.820347" quat="0.921541 0.0983494 -0.232172 -0.295272" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0762018 0.025231 0.001" pos="0.157207 -0.519078 0.79821" quat="0.25333 -0.191039 0.0188078 -0.948142" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0704589 0.0278574 0.001" pos="0.250501 -0.401389 0.830617" quat="0.732228 0.214918 -0.0658864 0.642893" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0571464 0.023062 0.001" pos="-0.299783 -0.819287 0.790303" quat="0.627909 -0.233702 -0.559958 -0.487401" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0726281 0.0276227 0.001" pos="-0.0403131 -0.722513 0.908132" quat="0.911002 0.229088 -0.171689 -0.296844" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0734992 0.0291504 0.001" pos="0.402269 -0.427388 0.778767" quat="0.787879 -0.0988054 -0.563652 0.227552" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.123718 0.0452149 0.001" pos="-0.365797 -0.771495 0.877441" quat="0.403471 -0.511324 -0.278946 -0.705655" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0690665 0.0235726 0.001" pos="-0.280647 -0.713651 0.8321" quat="0.122784 0.196376 0.291071 -0.928245" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0801537 0.03137 0.001" pos="-0.271508 -0.840475 0.793816" quat="0.685743 -0.285565 -0.339448 -0.577048" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0542808 0.0202885 0.001" pos="-0.038799 -0.659385 0.916482" quat="0.908104 -0.404654 -0.104839 0.0247233" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0830644 0.0361891 0.001" pos="-0.138284 -0.57966 0.928425" quat="0.554385 0.178468 0.00811786 0.812859" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.053437 0.0180404 0.001" pos="-0.306251 -0.811679 0.788338" quat="0.356144 -0.525794 -0.256065 -0.728789" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.122256 0.05 0.001" pos="-0.232078 -0.52873 0.603528" quat="0.203769 0.0374671 -0.408725 -0.88883" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0729714 0.0283752 0.001" pos="-0.371383 -0.68293 0.814051" quat="0.515532 0.288126 -0.339985 0.731861" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0764127 0.0314689 0.001" pos="-0.0626629 -0.490222 0.676878" quat="0.879263 -0.0590968 -0.442179 -0.16698" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.119577 0.0462192 0.001" pos="-0.214284 -0.916724 0.721968" quat="0.807266 0.000478806 0.174184 -0.563898" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0728057 0.0302051 0.001" pos="-0.297066 -0.863986 0.670175" quat="0.410775 0.552756 -0.202027 -0.696355" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0762088 0.0231399 0.001" pos="-0.0540811 -0.240649 0.621537" quat="0.771383 0.317091 -0.24967 0.492023" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.112075 0.0494469 0.001" pos="-0.302707 -0.887427 0.688075" quat="0.551924 -0.0852511 0.598288 -0.574599" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.040328 0.0168461 0.001" pos="-0.161417 -0.671086 0.886361" quat="0.0920201 -0.134669 -0.403585 -0.900286" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.080027 0.0242973 0.001" pos="-0.335526 -0.766828 0.731174" quat="0.0236169 -0.0234936 0.307049 0.951111" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.100921 0.0418024 0.001" pos="0.366237 -0.517936 0.749234" quat="0.96619 0.0215985 0.112319 -0.231072" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0557418 0.0240774 0.001" pos="0.409736 -0.405983 0.714219" quat="0.814688 0.228769 0.0612209 0.52934" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0869274 0.0345455 0.001" pos="0.410401 -0.527079 0.698404" quat="0.703229 -0.659724 0.233999 -0.12441" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.103077 0.0387194 0.001" pos="0.332695 -0.369497 0.778711" quat="0.790582 0.397835 0.196974 0.421792" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.124751 0.05 0.001" pos="0.400306 -0.585731 0.694756" quat="0.89295 -0.192459 0.0718941 -0.400538" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0713346 0.0265439 0.001" pos="-0.0854059 -0.236313 0.578298" quat="0.805548 -0.113387 -0.0991773 0.573062" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0444522 0.0153191 0.001" pos="-0.260821 -0.783415 0.821353" quat="0.615595 0.307037 -0.545636 0.478594" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.11183 0.0440331 0.001" pos="-0.216469 -0.571028 0.555088" quat="0.379941 0.0989576 0.0647236 -0.917422" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0459461 0.0158595 0.001" pos="-0.0534025 -0.264757 0.586558" quat="0.868709 -0.0860748 -0.334266 0.355248" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0533012 0.0193762 0.001" pos="-0.371164 -0.794266 0.73604" quat="0.539331 -0.126378 0.317101 -0.769804" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0706746 0.0285442 0.001" pos="0.362478 -0.504634 0.784347" quat="0.85173 -0.293417 0.0227376 -0.433526" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.103094 0.0334097 0.001" pos="-0.210189 -0.303347 0.509118" quat="0.0256442 -0.303506 -0.11479 0.945542" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.119707 0.0377621 0.001" pos="-0.2433 -0.898167 0.675523" quat="0.710373 0.293681 -0.0719511 -0.635567" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0463803 0.0201423 0.001" pos="0.290612 -0.452011 0.807685" quat="0.88819 -0.390531 -0.161279 0.180535" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0591015 0.0201699 0.001" pos="-0.190327 -0.49614 0.609987" quat="0.182607 0.134566 0.188377 0.955542" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0652876 0.0289695 0.001" pos="0.236713 -0.550148 0.746768" quat="0.742307 0.144916 -0.172221 -0.631126" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.055461 0.0204173 0.001" pos="-0.298939 -0.79866 0.656165" quat="0.0980294 0.508924 -0.249444 -0.818024" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0599121 0.0263411 0.001" pos="0.27714 -0.435383 0.74929" quat="0.298191 0.407843 0.105507 0.856513" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0854698 0.0261395 0.001" pos="0.263518 -0.389219 0.833721" quat="0.790938 -0.0961371 -0.284785 0.532984" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.120125 0.0470795 0.001" pos="-0.238935 -0.341113 0.534308" quat="0.0613732 0.160422 -0.124707 -0.977214" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.109796 0.0374158 0.001" pos="-0.243898 -0.897213 0.696138" quat="0.667913 0.280747 0.0453197 -0.687764" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0776786 0.0285912 0.001" pos="-0.0601706 -0.250776 0.628659" quat="0.580832 0.554845 -0.115887 0.584253" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.116115 0.0407137 0.001" pos="0.28577 -0.542767 0.841056" quat="0.533269 -0.369171 -0.0518003 -0.759377" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0765067 0.0270213 0.001" pos="-0.159512 -0.595186 0.547463" quat="0.520888 0.194727 0.219192 -0.801693" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.103727 0.0363636 0.001" pos="-0.239131 -0.516067 0.533579" quat="0.03095 0.311303 -0.376307 -0.872081" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0661213 0.0271896 0.001" pos="-0.170431 -0.578005 0.552744" quat="0.378021 0.287074 0.0794942 -0.876567" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0804946 0.0266784 0.001" pos="-0.0741723 -0.236535 0.601754" quat="0.811808 -0.185612 -0.286459 0.47377" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.124847 0.0494013 0.001" pos="-0.192962 -0.291836 0.47142" quat="0.127279 -0.375303 -0.0922663 0.913474" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.072249 0.0312033 0.001" pos="-0.0768031 -0.396442 0.677634" quat="0.73528 0.0957202 -0.550089 -0.384191" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0776432 0.0330873 0.001" pos="0.374669 -0.368847 0.625645" quat="0.70608 -0.369583 0.0888438 0.597466" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0458972 0.020076 0.001" pos="-0.120792 -0.585258 0.579305" quat="0.722173 -0.12809 0.318015 -0.600771" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.117606 0.05 0.001" pos="-0.372565 -0.637679 0.669894" quat="0.304001 -0.284787 -0.208786 0.88481" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0903861 0.0404918 0.001" pos="-0.327998 -0.783153 0.649909" quat="0.141307 0.442337 -0.396963 -0.791701" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0864361 0.0334924 0.001" pos="0.301074 -0.356105 0.789091" quat="0.910817 0.146906 0.0983106 0.37305" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.111786 0.0419181 0.001" pos="0.321552 -0.353468 0.767288" quat="0.66844 0.0502707 -0.149221 0.726907" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.111315 0.0374541 0.001" pos="-0.204403 -0.59939 0.947636" quat="0.286967 0.170269 0.016202 0.942548" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.119218 0.0474314 0.001" pos="-0.106794 -0.636445 0.532831" quat="0.645136 0.308561 -0.0649464 -0.695968" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.110308 0.0442339 0.001" pos="0.434331 -0.467067 0.762321" quat="0.94673 -0.296085 0.0818989 -0.0965806" material="leaf"/>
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
    <body name="avocado" pos="-0.0218134 -0.336889 0.579115" quat="0.995577 0.0170086 -0.0924008 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0221809 0.0221809 0.028296" pos="0 0 -0.000374659" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0218086 0.0218086 0.028178" pos="0 0 0.000492702" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0266707 -0.0014054 0.00186139 0.0503969" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.0014054 0.00186139 0.0503969 -0.0056216 0.00744556 0.0741232" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.0056216 0.00744556 0.0741232 -0.0126486 0.0167525 0.0978494" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.064838 0.0256902 0.565791" xyaxes="-0.985179 -0.171527 0 -0.00996641 0.0572428 0.998311" fovy="69.4"/>
  </worldbody>
</mujoco>
