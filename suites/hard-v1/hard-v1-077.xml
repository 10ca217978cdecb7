<mujoco model="hard-v1-077">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.257208" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.257208 0.12384 -0.446466 0.518905" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.12384 -0.446466 0.518905 0.289056 -0.38837 0.643316" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.289056 -0.38837 0.643316 0.313311 -0.353341 0.677985" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.289056 -0.38837 0.643316 0.320567 -0.350387 0.65966" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.12384 -0.446466 0.518905 0.121936 -0.404137 0.690538" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.121936 -0.404137 0.690538 0.130118 -0.342068 0.760005" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.121936 -0.404137 0.690538 0.121515 -0.345085 0.768604" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="0.12384 -0.446466 0.518905 0.143207 -0.309747 0.664816" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.257208 -0.033603 -0.465061 0.464391" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="-0.033603 -0.465061 0.464391 -0.0140651 -0.348765 0.570609" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.0140651 -0.348765 0.570609 -0.0236434 -0.288041 0.591857" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.0140651 -0.348765 0.570609 -0.0284706 -0.289702 0.603362" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="-0.0140651 -0.348765 0.570609 -0.0374119 -0.296594 0.641043" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="-0.033603 -0.465061 0.464391 -0.0955851 -0.47838 0.581092" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.0955851 -0.47838 0.581092 -0.11171 -0.44973 0.670451" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.0955851 -0.47838 0.581092 -0.109976 -0.450387 0.675095" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.0955851 -0.47838 0.581092 -0.142587 -0.446352 0.639841" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.257208 -0.059599 -0.575646 0.407678" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="-0.059599 -0.575646 0.407678 -0.184138 -0.564153 0.47863" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.184138 -0.564153 0.47863 -0.278282 -0.58593 0.49036" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.184138 -0.564153 0.47863 -0.244513 -0.515163 0.534351" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="-0.059599 -0.575646 0.407678 -0.156231 -0.628283 0.457274" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.156231 -0.628283 0.457274 -0.234914 -0.675482 0.45293" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.156231 -0.628283 0.457274 -0.246278 -0.628382 0.456226" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="-0.156231 -0.628283 0.457274 -0.207567 -0.620055 0.513985" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="-0.059599 -0.575646 0.407678 -0.179715 -0.597707 0.454552" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.179715 -0.597707 0.454552 -0.243481 -0.57499 0.503707" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.179715 -0.597707 0.454552 -0.250524 -0.560138 0.488539" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.257208 0.0553413 -0.638217 0.459159" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00848528" fromto="0.0553413 -0.638217 0.459159 0.0784868 -0.651171 0.646553" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.006" fromto="0.0784868 -0.651171 0.646553 0.0812269 -0.704883 0.771261" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.006" fromto="0.0784868 -0.651171 0.646553 0.128793 -0.710997 0.767527" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00848528" fromto="0.0553413 -0.638217 0.459159 0.0650169 -0.665126 0.621042" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.0650169 -0.665126 0.621042 0.0361284 -0.665271 0.7268" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.0650169 -0.665126 0.621042 0.108359 -0.695732 0.722771" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.0650169 -0.665126 0.621042 0.0626405 -0.715153 0.740634" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.003" fromto="0.121751 -0.37823 0.724786 -0.0313247 -0.38157 0.726488" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.123816 0.0498614 0.001" pos="-0.349301 -0.592029 0.583148" quat="0.211909 -0.278675 0.325615 -0.878299" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.115936 0.0371538 0.001" pos="0.0865836 -0.832259 0.745712" quat="0.631588 0.349095 -0.229306 -0.653182" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0515928 0.0177605 0.001" pos="-0.0578584 -0.3399 0.681845" quat="0.473058 -0.312722 -0.299091 -0.767441" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0765358 0.0326522 0.001" pos="0.0556391 -0.303941 0.735104" quat="0.286225 -0.15577 -0.381683 0.864945" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0609491 0.027267 0.001" pos="0.113911 -0.633391 0.765794" quat="0.712584 0.169624 -0.246418 0.63461" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.113245 0.0480374 0.001" pos="0.253523 -0.270875 0.627385" quat="0.956954 -0.15809 0.0286832 0.241711" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0998747 0.0361485 0.001" pos="0.148184 -0.616481 0.817287" quat="0.790113 0.0692853 -0.367508 0.485654" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0745467 0.0289704 0.001" pos="0.0399178 -0.578968 0.737144" quat="0.600169 0.374435 0.200102 0.677904" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0511882 0.0224288 0.001" pos="0.181058 -0.302858 0.74424" quat="0.940644 -0.00175056 0.126023 0.315126" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0674154 0.0282392 0.001" pos="0.0218032 -0.244703 0.564533" quat="0.862056 -0.194059 0.106814 0.455841" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.104568 0.0370821 0.001" pos="-0.226478 -0.518011 0.582848" quat="0.682293 0.18001 -0.524524 0.47639" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.121861 0.0451142 0.001" pos="-0.28993 -0.587331 0.612576" quat="0.353894 -0.45735 -0.370362 -0.726926" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0761836 0.0341882 0.001" pos="0.0513052 -0.312478 0.738801" quat="0.110952 -0.265375 -0.896732 0.336359" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0614468 0.0245498 0.001" pos="-0.172181 -0.404198 0.66267" quat="0.319055 0.031454 0.220685 0.921147" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0580867 0.0178504 0.001" pos="-0.277726 -0.631027 0.535782" quat="0.482823 -0.180575 -0.138189 -0.845682" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0968691 0.0428027 0.001" pos="-0.00935864 -0.417627 0.68013" quat="0.711338 0.655447 0.00277161 0.253732" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.106961 0.040485 0.001" pos="-0.324441 -0.597465 0.422866" quat="0.181384 0.214269 0.440348 -0.852809" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.115846 0.037922 0.001" pos="0.0924096 -0.198795 0.617595" quat="0.547037 0.0814807 0.435639 0.710162" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.109956 0.0492619 0.001" pos="0.0876975 -0.818617 0.7328" quat="0.590127 0.181158 -0.18473 -0.764727" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0865453 0.0371142 0.001" pos="-0.344805 -0.540345 0.55207" quat="0.260346 0.323522 -0.0376362 0.908921" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.100803 0.0366409 0.001" pos="-0.0364683 -0.576447 0.731516" quat="0.387237 0.177657 0.29257 0.856089" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0488087 0.0194986 0.001" pos="0.0764375 -0.307636 0.762088" quat="0.266083 0.0925304 0.259856 0.923641" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0587584 0.0186281 0.001" pos="0.214219 -0.292331 0.669066" quat="0.947251 -0.291891 -0.0731517 0.11029" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.111623 0.0490772 0.001" pos="-0.275462 -0.516661 0.486905" quat="0.46137 -0.137985 -0.0301822 0.875892" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0755576 0.0337877 0.001" pos="-0.189765 -0.486341 0.694173" quat="0.186659 -0.145996 0.077635 -0.968409" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.058916 0.0204266 0.001" pos="0.0996081 -0.386247 0.821951" quat="0.237282 -0.543348 0.089575 -0.800279" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0653891 0.0199497 0.001" pos="0.0531625 -0.305671 0.761445" quat="0.272325 -0.0241897 -0.0039737 0.961893" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.108828 0.035254 0.001" pos="0.0213954 -0.549674 0.658412" quat="0.550004 0.197416 0.130381 0.800952" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0451101 0.0168484 0.001" pos="0.186843 -0.722045 0.756508" quat="0.842937 0.521841 0.0298106 -0.127477" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0899643 0.034633 0.001" pos="-0.0024522 -0.700049 0.712605" quat="0.178921 -0.298294 -0.135187 -0.927757" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0531087 0.02026 0.001" pos="0.125953 -0.379786 0.827041" quat="0.647768 -0.336122 -0.361008 -0.580596" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.060479 0.0234054 0.001" pos="0.141189 -0.749409 0.767916" quat="0.894983 0.310861 -0.101795 -0.30333" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0789331 0.034177 0.001" pos="-0.212376 -0.525531 0.570187" quat="0.646454 0.437521 -0.218006 0.585786" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.115173 0.05 0.001" pos="0.0531754 -0.246707 0.695179" quat="0.805771 -0.40539 -0.431561 -0.0121684" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0754359 0.0315134 0.001" pos="-0.216216 -0.414829 0.597844" quat="0.197346 -0.232327 0.0573749 0.950677" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0940439 0.031255 0.001" pos="-0.254162 -0.710963 0.406708" quat="0.482731 0.186814 0.149029 -0.842533" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.119297 0.0384324 0.001" pos="0.0311713 -0.337927 0.711408" quat="0.041437 0.312801 -0.084164 0.945174" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0446064 0.0193972 0.001" pos="0.290632 -0.301326 0.664575" quat="0.550849 -0.151876 -0.0648034 0.818108" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.108085 0.0437742 0.001" pos="-0.0834836 -0.348551 0.670436" quat="0.713896 -0.437625 -0.44061 0.323575" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0918033 0.0404833 0.001" pos="0.159906 -0.677003 0.735768" quat="0.941112 -0.255477 -0.219097 0.032178" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0650781 0.0251092 0.001" pos="-0.235432 -0.744692 0.412653" quat="0.42682 0.560881 -0.271843 -0.655239" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0817588 0.0328003 0.001" pos="0.0124931 -0.752131 0.679713" quat="0.539875 0.0265407 -0.170894 -0.823787" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0482356 0.0202434 0.001" pos="-0.27155 -0.638547 0.399159" quat="-0.036323 0.546676 -0.200982 -0.812054" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0519674 0.0172216 0.001" pos="-0.20018 -0.472178 0.515089" quat="0.796755 -0.0127106 -0.056158 0.601554" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0666867 0.0299689 0.001" pos="-0.0886639 -0.269789 0.555451" quat="0.113433 -0.271783 -0.406529 0.864871" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0412375 0.015 0.001" pos="-0.252542 -0.662428 0.488975" quat="0.156885 -0.286181 -0.383014 -0.864169" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0787277 0.0273728 0.001" pos="-0.124944 -0.281691 0.62048" quat="0.112641 -0.0680513 -0.0458107 0.990244" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.105447 0.0321803 0.001" pos="0.111821 -0.422062 0.851116" quat="0.628898 -0.252554 -0.446601 -0.584168" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0619602 0.0268841 0.001" pos="0.19366 -0.330886 0.71895" quat="0.902241 0.117252 -0.402787 -0.0998777" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.117418 0.0489349 0.001" pos="0.186956 -0.632925 0.779427" quat="0.946914 0.0832421 -0.222652 0.216449" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0959419 0.0312152 0.001" pos="-0.298649 -0.597979 0.458048" quat="0.0794583 -0.245102 -0.109839 0.959972" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.10786 0.0408502 0.001" pos="0.0705296 -0.413142 0.848036" quat="0.155611 -0.517583 0.179441 -0.822006" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0567754 0.0229034 0.001" pos="-0.00200164 -0.240344 0.542783" quat="0.611202 -0.526491 0.052256 0.58865" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0576991 0.0251089 0.001" pos="-0.237679 -0.554304 0.506551" quat="0.541202 0.00178914 0.097236 0.83525" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.115668 0.0421631 0.001" pos="0.0847932 -0.634611 0.856681" quat="0.450591 0.391284 -0.217048 0.772499" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0677625 0.0296539 0.001" pos="0.0139157 -0.677396 0.810799" quat="0.130481 0.276264 0.157576 0.939054" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0418307 0.015 0.001" pos="0.147577 -0.656731 0.734313" quat="0.914868 0.110113 -0.0755803 0.381024" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0490978 0.015 0.001" pos="-0.0536949 -0.49035 0.657732" quat="0.912094 0.213961 -0.322473 -0.135337" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.112981 0.0466122 0.001" pos="0.213491 -0.353679 0.760074" quat="0.776852 -0.415674 -0.299724 -0.365899" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.104144 0.0314379 0.001" pos="-0.310537 -0.641029 0.460567" quat="0.0911639 0.213139 0.0136839 -0.972663" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0511565 0.0213704 0.001" pos="0.0778669 -0.394606 0.611787" quat="-0.0452976 0.311297 0.179591 0.932089" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.110752 0.0363609 0.001" pos="-0.300744 -0.734184 0.45504" quat="0.478099 -0.0364411 0.0777919 -0.874095" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0452328 0.015 0.001" pos="0.118504 -0.374844 0.803809" quat="0.49176 -0.415195 -0.346931 -0.68222" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.122718 0.040806 0.001" pos="0.186418 -0.215448 0.581817" quat="0.72638 -0.37343 0.0125477 0.576858" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0971008 0.0294488 0.001" pos="0.102905 -0.818906 0.727192" quat="0.817364 0.107267 -0.000936222 -0.566046" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.101023 0.0425486 0.001" pos="-0.232263 -0.482267 0.585014" quat="0.09132 0.131514 -0.0364576 -0.986426" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.107853 0.0412234 0.001" pos="0.226077 -0.721454 0.698812" quat="0.914029 -0.379008 0.131551 -0.0599813" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.119707 0.0404169 0.001" pos="0.033699 -0.61077 0.815406" quat="0.498046 0.379117 -0.0450981 0.77858" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0445053 0.015 0.001" pos="-0.245147 -0.513405 0.52498" quat="0.730036 -0.110561 -0.489666 0.463736" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0837327 0.0376255 0.001" pos="0.208507 -0.293361 0.587999" quat="0.928863 -0.0175115 0.149626 0.338406" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.124134 0.0417003 0.001" pos="-0.181983 -0.40165 0.56511" quat="0.79735 0.220504 -0.0301654 0.560983" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0456957 0.0156535 0.001" pos="0.105078 -0.649748 0.76855" quat="0.566779 0.372745 -0.212195 0.703418" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.110765 0.0340707 0.001" pos="-0.341389 -0.556616 0.427869" quat="0.113262 -0.30325 0.103377 0.940492" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0873923 0.0289008 0.001" pos="0.250292 -0.280742 0.666794" quat="0.481292 0.110331 0.156536 0.855384" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0926403 0.0380649 0.001" pos="-0.0385077 -0.747127 0.750635" quat="0.166071 -0.0468029 -0.121348 -0.977499" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.10738 0.0460363 0.001" pos="-0.277178 -0.457212 0.428692" quat="0.615133 0.0960376 0.490032 0.610129" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.046658 0.0200889 0.001" pos="-0.289625 -0.602455 0.436499" quat="0.48375 0.227105 0.584911 -0.610154" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.115023 0.0465714 0.001" pos="0.0104021 -0.789873 0.753001" quat="0.605735 -0.18346 0.0643369 -0.771549" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0655715 0.025194 0.001" pos="-0.107224 -0.272742 0.604786" quat="0.105922 -0.00787535 -0.156425 0.981962" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0480642 0.0213391 0.001" pos="-0.0180229 -0.270762 0.535406" quat="0.715989 -0.0542481 0.498519 0.48569" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0930105 0.0296625 0.001" pos="-0.304309 -0.631445 0.444127" quat="0.151849 0.233876 -0.477257 -0.833348" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.089263 0.0398688 0.001" pos="0.118214 -0.702852 0.77892" quat="0.91979 0.218047 -0.301587 -0.124448" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0823606 0.032039 0.001" pos="-0.291781 -0.630336 0.468546" quat="0.00831335 0.227803 -0.185954 -0.95575" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0613371 0.0226966 0.001" pos="0.00189628 -0.260476 0.658304" quat="0.752625 0.317549 -0.404964 0.410758" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0482087 0.015 0.001" pos="-0.0788215 -0.396979 0.671163" quat="0.867963 -0.0166568 -0.0575881 0.492997" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.10517 0.0448478 0.001" pos="-0.0267169 -0.755647 0.785818" quat="0.222552 -0.0366033 -0.113003 -0.967658" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0984954 0.0420648 0.001" pos="0.0151212 -0.309864 0.780785" quat="0.158402 0.078395 0.0878681 0.980328" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.090865 0.0397132 0.001" pos="0.0658025 -0.375835 0.829083" quat="0.0474851 -0.448783 0.136567 -0.881866" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0896118 0.0302301 0.001" pos="0.0290704 -0.564623 0.711169" quat="0.581096 0.280191 0.171991 0.744473" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0570626 0.0254722 0.001" pos="-0.0498351 -0.420372 0.69287" quat="0.940687 -0.210763 -0.203651 0.170917" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0593163 0.0231943 0.001" pos="-0.312834 -0.592333 0.464607" quat="0.263291 0.0915399 0.287335 -0.916372" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0626076 0.0193839 0.001" pos="-0.0793836 -0.252869 0.596998" quat="0.434823 -0.0986876 0.243564 0.861316" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0807772 0.0346034 0.001" pos="-0.0151551 -0.762895 0.723731" quat="0.300597 0.0403445 -0.148471 -0.94126" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0564877 0.0227013 0.001" pos="-0.261643 -0.502325 0.451502" quat="0.622506 0.0180668 0.408971 0.66701" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.105249 0.0460513 0.001" pos="-0.324994 -0.527981 0.399769" quat="0.0217519 -0.435752 -0.263909 0.860232" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0635854 0.0283157 0.001" pos="0.0814901 -0.314511 0.709579" quat="-0.0779615 -0.32432 0.22773 -0.91481" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0597452 0.0186978 0.001" pos="0.338358 -0.365465 0.718722" quat="0.789692 0.31203 -0.481129 0.218032" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0624469 0.0237163 0.001" pos="0.3824 -0.380027 0.693916" quat="0.956595 -0.212461 -0.0890588 -0.178481" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0872872 0.0282415 0.001" pos="0.387686 -0.40132 0.720834" quat="0.911128 -0.240594 -0.196837 -0.270584" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0598736 0.0255247 0.001" pos="0.159724 -0.381877 0.816485" quat="0.814188 -0.303193 -0.331358 -0.367932" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.104046 0.0320324 0.001" pos="0.173849 -0.279502 0.538623" quat="0.813691 -0.0848825 0.22003 0.531309" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0970318 0.0296943 0.001" pos="-0.343092 -0.567525 0.543925" quat="0.163267 -0.18272 0.594989 -0.765471" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0934696 0.0383299 0.001" pos="0.0884826 -0.376459 0.854076" quat="0.326497 -0.448861 -0.228585 -0.799795" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0853455 0.0383638 0.001" pos="-0.283674 -0.584227 0.463323" quat="0.229648 -0.189576 0.169259 0.939508" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0642129 0.0265419 0.001" pos="0.00982653 -0.733635 0.690544" quat="0.503591 0.0402871 -0.185487 -0.842833" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.115442 0.0405783 0.001" pos="0.364693 -0.405559 0.785911" quat="0.767982 -0.32735 -0.361846 -0.414865" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.051346 0.0177926 0.001" pos="0.0749568 -0.305217 0.761004" quat="0.290323 -0.00159649 -0.0311842 0.956419" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0883833 0.0312227 0.001" pos="-0.271368 -0.594094 0.36844" quat="0.267419 -0.474201 0.118767 0.83037" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.076995 0.0304579 0.001" pos="0.0564477 -0.767897 0.70003" quat="0.594825 -0.135698 0.29047 -0.737154" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0743535 0.0264759 0.001" pos="-0.16765 -0.409426 0.609163" quat="0.351379 -0.0453632 -0.0326479 0.934564" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.10683 0.0334833 0.001" pos="0.132145 -0.814883 0.732523" quat="0.842596 0.274376 -0.107296 -0.450818" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0610805 0.0253934 0.001" pos="0.074019 -0.29376 0.651591" quat="0.251454 0.0317183 -0.100356 0.96213" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0433762 0.015 0.001" pos="0.0881968 -0.747926 0.787426" quat="0.39024 9.29405e-05 -0.436942 -0.810429" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0677266 0.0258926 0.001" pos="0.166794 -0.330736 0.537033" quat="0.846088 0.0296437 0.268356 0.459611" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.110029 0.0470663 0.001" pos="-0.313477 -0.523042 0.451735" quat="0.471639 -0.0939432 -0.134491 0.866397" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0410695 0.015 0.001" pos="-0.243536 -0.728606 0.468655" quat="0.65008 0.0225814 -0.240731 -0.720371" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.104288 0.0386633 0.001" pos="-0.214728 -0.497589 0.565017" quat="0.673514 0.276667 -0.31032 0.611176" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.086106 0.0341366 0.001" pos="-0.303407 -0.64371 0.385686" quat="0.0813732 -0.393268 -0.215341 0.890139" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.110142 0.035195 0.001" pos="-0.00142296 -0.397275 0.663976" quat="0.823578 0.479579 0.0277689 0.301584" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0767485 0.0294341 0.001" pos="-0.234826 -0.520087 0.625454" quat="0.728022 -0.150918 -0.646536 -0.170878" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0693252 0.0246758 0.001" pos="0.258751 -0.329935 0.731912" quat="0.366436 0.267151 -0.40904 0.791859" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0870384 0.0376144 0.001" pos="0.343001 -0.315089 0.572678" quat="0.801063 -0.192663 0.388153 0.412937" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.114232 0.0416005 0.001" pos="0.156505 -0.794114 0.715147" quat="0.802577 0.465967 -0.184615 -0.323516" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0903365 0.0400139 0.001" pos="-0.247176 -0.626447 0.402383" quat="0.313915 0.460515 -0.0211249 -0.830023" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.119447 0.0468299 0.001" pos="-0.269624 -0.586207 0.63394" quat="0.169321 -0.565341 0.1458 -0.794017" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.123436 0.05 0.001" pos="0.250177 -0.344258 0.809239" quat="0.979999 0.0641058 -0.183496 0.0426794" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.10549 0.0353611 0.001" pos="-0.222149 -0.402763 0.510428" quat="0.727003 -0.184763 -0.0688516 0.657714" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0484734 0.019169 0.001" pos="-0.27015 -0.649205 0.412772" quat="0.171903 -0.352037 -0.021319 0.919818" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.120719 0.0439204 0.001" pos="-0.254284 -0.655993 0.388875" quat="0.475194 0.310091 0.194857 -0.800041" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0982859 0.0406446 0.001" pos="0.17423 -0.766674 0.766208" quat="0.943597 -0.143909 0.0395368 -0.295553" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.115377 0.0475615 0.001" pos="0.251297 -0.715724 0.734601" quat="0.986308 0.14161 0.063883 -0.0553409" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0739598 0.0332444 0.001" pos="-0.0123984 -0.238288 0.522192" quat="0.677277 -0.311935 0.275033 0.606919" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0761813 0.0238474 0.001" pos="0.0679598 -0.418822 0.780378" quat="0.201719 -0.405016 0.000328081 -0.89178" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0766944 0.0329213 0.001" pos="0.0604612 -0.280198 0.691044" quat="0.090808 0.201371 0.398781 0.890043" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.044381 0.015 0.001" pos="0.00864646 -0.297095 0.674744" quat="0.93273 -0.0384195 -0.357968 0.0199225" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0694376 0.0294905 0.001" pos="0.1986 -0.710947 0.723576" quat="0.933482 -0.336719 0.112864 -0.049937" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0970168 0.0334229 0.001" pos="-0.0179485 -0.191253 0.608297" quat="0.747459 -0.167878 0.0516581 0.640667" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.114875 0.0438476 0.001" pos="-0.112416 -0.560078 0.742698" quat="0.565005 -0.41149 0.0358538 -0.714255" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0942624 0.0316691 0.001" pos="-0.192808 -0.411791 0.551557" quat="0.341632 -0.143511 0.332026 0.867439" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0655665 0.027722 0.001" pos="-0.142249 -0.513132 0.709675" quat="0.501315 -0.243222 -0.0848118 -0.826034" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.113142 0.0445537 0.001" pos="0.250527 -0.283413 0.611228" quat="0.958863 0.13294 0.105533 0.227532" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.0515416 0.0211818 0.001" pos="-0.183608 -0.414599 0.601323" quat="0.321658 -0.216197 0.124374 0.913415" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.0654622 0.0258135 0.001" pos="0.102055 -0.609948 0.700754" quat="0.770717 0.171129 -0.187475 0.584434" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.0490358 0.0158725 0.001" pos="0.15159 -0.766749 0.747227" quat="0.790235 -0.242915 0.325062 -0.45919" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.0501042 0.0181455 0.001" pos="0.362267 -0.368164 0.619922" quat="0.773487 -0.580851 0.20119 0.154441" material="leaf"/>
    <geom name="leaf_145" type="ellipsoid" size="0.120156 0.05 0.001" pos="-0.351744 -0.639155 0.502757" quat="0.077763 0.214248 0.240415 0.943531" material="leaf"/>
    <geom name="leaf_146" type="ellipsoid" size="0.0934048 0.0284296 0.001" pos="-0.0120541 -0.257826 0.504266" quat="0.720772 0.0288727 0.479478 0.499754" material="leaf"/>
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
    <body name="avocado" pos="-0.0179747 -0.373573 0.606215" quat="0.994685 0.099621 -0.0260413 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0178517 0.0178517 0.021471" pos="0 0 -0.00347073" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0146615 0.0146615 0.0203775" pos="0 0 0.00456424" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0229417 -0.000784394 0.00178515 0.0552943" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000784394 0.00178515 0.0552943 -0.00313758 0.0071406 0.0876468" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00313758 0.0071406 0.0876468 -0.00705955 0.0160664 0.119999" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="9.63902e-05 -0.0372987 0.644289" xyaxes="-0.998559 0.0536617 0 -0.00602869 -0.112184 0.993669" fovy="69.4"/>
  </worldbody>
</mujoco>
