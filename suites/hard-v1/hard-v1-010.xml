<mujoco model="hard-v1-010">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.329403" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.329403 -0.0718892 -0.529086 0.487037" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0718892 -0.529086 0.487037 -0.118506 -0.458491 0.591726" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.118506 -0.458491 0.591726 -0.128618 -0.423504 0.680119" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.118506 -0.458491 0.591726 -0.159457 -0.457504 0.667841" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.118506 -0.458491 0.591726 -0.148185 -0.393719 0.630123" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.0718892 -0.529086 0.487037 -0.162961 -0.602475 0.555714" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.162961 -0.602475 0.555714 -0.218211 -0.679581 0.577875" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.162961 -0.602475 0.555714 -0.237832 -0.614067 0.596114" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.162961 -0.602475 0.555714 -0.247439 -0.608787 0.613748" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.329403 0.079943 -0.671586 0.552584" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.0069282" fromto="0.079943 -0.671586 0.552584 0.208616 -0.787674 0.665895" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.208616 -0.787674 0.665895 0.239706 -0.860573 0.700491" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.208616 -0.787674 0.665895 0.319613 -0.80742 0.725667" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.079943 -0.671586 0.552584 0.115473 -0.7472 0.725604" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.115473 -0.7472 0.725604 0.103719 -0.807175 0.833689" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.115473 -0.7472 0.725604 0.179656 -0.826541 0.80739" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.079943 -0.671586 0.552584 0.0844266 -0.840758 0.664943" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.0844266 -0.840758 0.664943 0.0938111 -0.891606 0.677375" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.0844266 -0.840758 0.664943 0.0553123 -0.890033 0.699375" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.329403 0.0379174 -0.462831 0.469903" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="0.0379174 -0.462831 0.469903 0.0590482 -0.390763 0.522536" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.0590482 -0.390763 0.522536 0.0513164 -0.332278 0.54332" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.0590482 -0.390763 0.522536 0.100292 -0.340769 0.536102" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.0590482 -0.390763 0.522536 0.0604317 -0.32255 0.544862" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="0.0379174 -0.462831 0.469903 0.011116 -0.426801 0.551019" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="0.011116 -0.426801 0.551019 -0.0186734 -0.384422 0.576719" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="0.011116 -0.426801 0.551019 0.021194 -0.392423 0.611202" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.003" fromto="0.115473 -0.7472 0.725604 0.0300588 -0.395027 0.685295" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0492446 0.015 0.001" pos="-0.116203 -0.437699 0.708694" quat="0.903423 0.0294175 -0.386277 0.183715" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0933192 0.0365664 0.001" pos="0.290048 -0.834113 0.776967" quat="0.885748 0.00631089 -0.464114 0.0029901" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.107693 0.0424338 0.001" pos="0.187089 -0.915297 0.613808" quat="0.578421 0.157034 0.263843 -0.755749" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0481038 0.019864 0.001" pos="0.186682 -0.800287 0.722531" quat="0.938559 -0.0354608 0.280601 -0.197767" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0690379 0.0268741 0.001" pos="0.132488 -0.873764 0.796709" quat="0.736797 0.339011 -0.130612 -0.570212" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.114211 0.05 0.001" pos="0.325026 -0.886162 0.827969" quat="0.683561 -0.231716 -0.383913 -0.575902" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0763466 0.0245501 0.001" pos="0.186695 -0.93012 0.679849" quat="0.465211 0.0376543 0.153239 -0.871022" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0671767 0.0291961 0.001" pos="-0.283952 -0.638746 0.551177" quat="0.293289 0.223216 0.294407 -0.881749" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0780115 0.0315152 0.001" pos="-0.245013 -0.4603 0.636529" quat="-0.0700397 0.102825 -0.650656 -0.749111" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.100107 0.0417841 0.001" pos="0.112221 -0.954742 0.582905" quat="0.657939 0.383518 0.284174 -0.582474" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0832048 0.0288697 0.001" pos="0.144448 -0.895129 0.601753" quat="0.659845 0.600495 0.107654 -0.438658" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.110318 0.0405412 0.001" pos="0.354221 -0.887413 0.657243" quat="0.964892 0.160881 0.155993 -0.136992" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0563678 0.0177256 0.001" pos="0.140911 -0.840161 0.768277" quat="0.846315 -0.0530197 0.122823 -0.515611" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0522075 0.0222893 0.001" pos="-0.109907 -0.495256 0.684048" quat="0.811223 -0.316942 -0.231554 -0.433413" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0564705 0.018743 0.001" pos="-0.295624 -0.600339 0.564861" quat="0.0845757 -0.314403 0.0790115 0.942208" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.043899 0.015 0.001" pos="0.126931 -0.847123 0.803272" quat="0.42567 -0.176654 -0.0287124 -0.887003" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.097588 0.0398642 0.001" pos="0.351247 -0.737881 0.808369" quat="0.772168 0.21034 -0.341372 0.492928" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0810543 0.031486 0.001" pos="0.156669 -0.912569 0.777778" quat="0.632461 0.0263799 0.171209 -0.754973" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0511108 0.020043 0.001" pos="0.101237 -0.909881 0.618738" quat="0.762351 -0.00642907 0.541162 -0.354857" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.117935 0.0413483 0.001" pos="0.0869186 -0.316856 0.655097" quat="0.754984 0.223903 -0.49836 0.362634" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.121688 0.0388392 0.001" pos="0.111504 -0.913147 0.793035" quat="0.758644 -0.104054 -0.549689 -0.333877" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0808831 0.0254652 0.001" pos="-0.179082 -0.487866 0.730164" quat="0.354533 -0.333397 0.0818123 -0.869747" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0577381 0.0256377 0.001" pos="-0.293866 -0.574223 0.573643" quat="0.21207 -0.289369 -0.130203 0.924305" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.118063 0.0390939 0.001" pos="-0.0842365 -0.298418 0.670651" quat="0.698763 -0.422492 -0.26054 0.515121" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0877662 0.0318764 0.001" pos="0.019039 -0.77092 0.877237" quat="0.199597 0.216281 -0.0946393 0.951014" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0885556 0.0351215 0.001" pos="0.116305 -0.900566 0.804035" quat="0.503612 0.00256137 -0.122763 -0.855159" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0889774 0.0372822 0.001" pos="-0.194868 -0.345345 0.555184" quat="0.398716 -0.306843 0.180798 0.845095" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.123806 0.0453013 0.001" pos="0.0761901 -0.994911 0.618425" quat="0.662296 0.329119 0.0565338 -0.670708" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0420939 0.0169196 0.001" pos="0.00662848 -0.870708 0.710215" quat="0.170455 0.049844 -0.627409 0.758168" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0680123 0.026158 0.001" pos="-0.177619 -0.53565 0.668719" quat="0.587349 -0.0665045 -0.0482395 -0.805153" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0542889 0.0227389 0.001" pos="0.116922 -0.880734 0.726618" quat="0.769858 0.347501 -0.535105 0.0150008" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0758427 0.0323544 0.001" pos="0.140132 -0.309062 0.460869" quat="0.776308 -0.341498 0.364058 0.38495" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0528429 0.0218768 0.001" pos="-0.291448 -0.593602 0.567867" quat="0.145264 -0.295481 0.09987 0.938944" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0480849 0.0180573 0.001" pos="0.109861 -0.327889 0.511967" quat="0.896934 0.305469 0.250011 0.199231" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0793648 0.0255772 0.001" pos="-0.161591 -0.325033 0.56682" quat="0.53094 -0.383496 0.0897874 0.750314" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.122103 0.0369505 0.001" pos="0.019416 -0.911632 0.805782" quat="0.436774 0.0422355 0.147301 -0.886424" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0838548 0.0265227 0.001" pos="-0.000101222 -0.858745 0.769104" quat="0.171485 0.409629 -0.0802953 0.892384" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0796837 0.0331811 0.001" pos="0.32746 -0.853418 0.725622" quat="0.921639 0.357833 -0.138105 0.0588619" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.117133 0.05 0.001" pos="0.0956529 -0.931159 0.793332" quat="0.676087 -0.0997363 0.291486 -0.669324" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.122436 0.0421546 0.001" pos="-0.268822 -0.738716 0.464605" quat="0.459389 0.323782 0.378788 -0.735287" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.05074 0.0160515 0.001" pos="-0.183303 -0.7254 0.594381" quat="0.829108 -0.140157 -0.0894519 -0.533792" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0965329 0.0317528 0.001" pos="0.294932 -0.905494 0.702714" quat="0.790577 -0.064248 0.016297 -0.608764" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.120962 0.0428807 0.001" pos="-0.0243816 -0.784344 0.846436" quat="0.0849555 0.110788 -0.377888 0.915265" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0573301 0.0175986 0.001" pos="-0.0716311 -0.477924 0.663285" quat="0.826695 -0.405516 -0.1755 -0.348328" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.045215 0.015 0.001" pos="0.0625093 -0.320869 0.488353" quat="0.733895 -0.15441 0.399247 0.527406" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.122833 0.0402983 0.001" pos="-0.349111 -0.667473 0.541024" quat="-0.036222 -0.132139 -0.49954 0.855387" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0452149 0.015 0.001" pos="0.342665 -0.761719 0.757382" quat="0.788761 0.263205 -0.155971 0.533154" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0785089 0.0330457 0.001" pos="-0.036746 -0.879486 0.701487" quat="0.0504874 0.00543382 -0.240638 0.969286" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0668093 0.0268869 0.001" pos="-0.182635 -0.752501 0.573007" quat="0.826827 0.172503 -0.0765136 -0.529855" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0917473 0.0308865 0.001" pos="-0.0399474 -0.861389 0.690049" quat="0.0487761 0.0127036 -0.0883659 0.994812" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0630052 0.0239403 0.001" pos="-0.281686 -0.650303 0.56268" quat="0.40352 0.00797706 0.597311 -0.693057" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.116296 0.036342 0.001" pos="-0.344696 -0.659361 0.594176" quat="0.0513774 0.0760718 0.16782 0.981534" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.079755 0.0256456 0.001" pos="-0.134916 -0.509185 0.708413" quat="0.458444 -0.487966 0.104549 -0.735383" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.114107 0.038253 0.001" pos="-0.329271 -0.634758 0.507347" quat="0.118532 0.363084 0.0798914 -0.920727" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0813915 0.0362563 0.001" pos="-0.312685 -0.661133 0.56585" quat="0.398922 -0.0491833 0.69615 -0.594825" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.106375 0.0448542 0.001" pos="0.132792 -0.304277 0.64297" quat="0.76086 0.26689 -0.451671 0.381909" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0636889 0.0252388 0.001" pos="0.0919211 -0.312681 0.607406" quat="0.757531 0.358029 -0.381768 0.390147" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0931999 0.0348966 0.001" pos="-0.323727 -0.650176 0.55066" quat="0.232808 0.285386 0.0821701 -0.926069" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0788821 0.0317368 0.001" pos="0.174456 -0.369317 0.566912" quat="0.953858 -0.220388 -0.166793 -0.117324" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.073469 0.0235892 0.001" pos="-0.28474 -0.553421 0.56106" quat="0.400094 -0.0160726 0.360769 0.842326" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0567849 0.0188104 0.001" pos="0.109778 -0.73971 0.851174" quat="0.690195 0.195218 -0.380725 0.583583" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.107043 0.0397409 0.001" pos="0.0376569 -0.261326 0.491215" quat="0.571661 0.14559 0.434786 0.680418" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.107527 0.0421752 0.001" pos="0.12007 -0.932648 0.819436" quat="0.501984 -0.0788825 0.0338498 -0.860606" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0578324 0.0235541 0.001" pos="0.292734 -0.830564 0.665826" quat="0.991575 -0.00243729 0.106432 -0.0737959" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.102915 0.0458434 0.001" pos="-0.287699 -0.543964 0.526221" quat="0.37942 -0.000533586 0.574469 0.725276" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0677243 0.0232575 0.001" pos="0.287497 -0.811497 0.787769" quat="0.718905 -0.106555 -0.66088 -0.18724" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0949679 0.028754 0.001" pos="-0.21607 -0.340308 0.562066" quat="0.401386 -0.173869 0.428453 0.790624" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0632096 0.0240586 0.001" pos="-0.265763 -0.680488 0.605624" quat="0.55791 -0.0393277 0.0650995 -0.826409" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0730639 0.0294256 0.001" pos="-0.175172 -0.738211 0.541915" quat="0.80443 -0.151138 0.307841 -0.485061" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0769834 0.0335435 0.001" pos="0.210654 -0.89692 0.627003" quat="0.638583 0.116029 0.366459 -0.666676" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0779202 0.0283625 0.001" pos="-0.280744 -0.535216 0.601785" quat="0.472757 0.0869221 0.0529667 0.875294" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0960401 0.037338 0.001" pos="0.383798 -0.751734 0.662262" quat="0.930837 0.0171646 0.266349 0.24961" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0601172 0.0227192 0.001" pos="0.158587 -0.889671 0.690345" quat="0.972875 -0.119748 -0.10878 -0.165352" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0442902 0.0164285 0.001" pos="0.213812 -0.781202 0.789647" quat="0.932212 -0.312584 -0.127488 0.130455" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.100193 0.041238 0.001" pos="-0.150434 -0.348938 0.693657" quat="0.639747 0.318557 0.0878459 0.693922" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0651952 0.0276539 0.001" pos="0.163126 -0.817819 0.733332" quat="0.87418 -0.205122 0.139175 -0.41757" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.050825 0.0169067 0.001" pos="0.297157 -0.849113 0.718027" quat="0.966952 0.186945 -0.168389 0.041231" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.091289 0.0375156 0.001" pos="0.0298005 -0.751245 0.877489" quat="0.0764853 0.37366 0.445407 0.810025" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0556497 0.0250395 0.001" pos="0.0949351 -0.321633 0.586567" quat="0.889065 0.0368084 -0.385249 0.244525" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0443219 0.015 0.001" pos="-0.24023 -0.636222 0.651091" quat="0.250062 -0.645958 0.00989288 -0.721186" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.06324 0.0247965 0.001" pos="0.153888 -0.867058 0.829368" quat="0.903486 -0.0657267 0.0610582 -0.419124" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.11445 0.0490704 0.001" pos="-0.0156527 -0.783471 0.877801" quat="0.0437393 0.192394 0.261064 0.944943" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0734886 0.0284391 0.001" pos="-0.00530592 -0.289295 0.491858" quat="0.396324 -0.146785 0.428068 0.798836" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0568711 0.0225248 0.001" pos="0.198124 -0.761743 0.724976" quat="0.982962 0.139867 0.119013 -0.00766139" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0962112 0.0293082 0.001" pos="-0.25627 -0.710474 0.6777" quat="0.330243 -0.468858 -0.252656 -0.77928" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.101586 0.0453224 0.001" pos="0.0880456 -0.877498 0.829814" quat="0.370806 -0.257135 0.0275531 -0.891978" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0573491 0.0257447 0.001" pos="-0.274596 -0.675842 0.613069" quat="0.548906 0.104962 -0.147493 -0.816046" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0757771 0.0232902 0.001" pos="-0.269677 -0.653537 0.526763" quat="0.177537 0.393103 -0.211495 -0.877052" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.109508 0.0371179 0.001" pos="0.237883 -0.911027 0.736863" quat="0.728272 0.451052 0.0725377 -0.510794" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0866612 0.0379149 0.001" pos="-0.0851522 -0.314011 0.627232" quat="0.853953 -0.284215 -0.122562 0.418288" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.118536 0.0420006 0.001" pos="0.110095 -0.283256 0.652745" quat="0.829606 0.178435 -0.426553 0.312998" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.109457 0.0402387 0.001" pos="-0.279135 -0.520195 0.664618" quat="0.554953 0.132275 -0.324441 0.754499" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0714531 0.0283398 0.001" pos="0.107554 -0.273376 0.491835" quat="0.877532 -0.05009 0.328997 0.345239" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0607656 0.0200071 0.001" pos="0.115779 -0.303669 0.473162" quat="0.733441 -0.277456 0.372999 0.495937" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0856518 0.0337787 0.001" pos="-0.205628 -0.475315 0.713349" quat="0.251611 -0.222847 0.0223648 -0.941558" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.106853 0.0480676 0.001" pos="0.0292194 -0.862594 0.808113" quat="0.384316 0.468112 -0.412511 0.680446" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0679721 0.0212491 0.001" pos="0.164503 -0.91165 0.710569" quat="0.953392 -0.148087 -0.188072 -0.18369" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0501893 0.0177666 0.001" pos="0.0225209 -0.295985 0.504049" quat="0.371431 -0.270332 0.123761 0.87957" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0997051 0.0393023 0.001" pos="0.338094 -0.856756 0.759335" quat="0.96373 0.00985832 -0.265947 0.0199845" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.103165 0.0374437 0.001" pos="-0.272572 -0.717783 0.481771" quat="0.363865 0.35841 0.322547 -0.796937" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.07751 0.0235365 0.001" pos="-0.173485 -0.545889 0.691281" quat="0.605179 -0.240706 0.0903294 -0.753432" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0426494 0.015 0.001" pos="-0.157683 -0.389927 0.639383" quat="0.367006 -0.283102 -0.424986 0.777526" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.120194 0.0454254 0.001" pos="-0.350677 -0.558822 0.542174" quat="0.17754 -0.294389 -0.0626462 0.936958" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0919261 0.0386271 0.001" pos="-0.21335 -0.483611 0.676845" quat="0.236678 -0.158371 -0.138407 -0.948549" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0515549 0.0191048 0.001" pos="0.0433845 -0.783525 0.812153" quat="-0.024871 0.123062 0.347472 0.929247" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0627614 0.0243398 0.001" pos="-0.0550806 -0.411882 0.688269" quat="0.840948 -0.503874 -0.196295 0.0196263" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0533686 0.0172477 0.001" pos="-0.222186 -0.477879 0.651422" quat="0.152335 0.109929 0.00686892 -0.982172" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0582408 0.0254072 0.001" pos="0.117659 -0.844924 0.825841" quat="0.36776 -0.26087 -0.157793 -0.878522" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.114661 0.0396968 0.001" pos="0.140123 -0.881856 0.687362" quat="0.690595 0.242896 0.0849173 -0.675921" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.123469 0.05 0.001" pos="0.281875 -0.855653 0.82942" quat="0.702405 -0.154378 -0.5609 -0.410105" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0627263 0.0259736 0.001" pos="-0.270487 -0.694828 0.522413" quat="0.182506 0.361116 0.181392 -0.896317" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0475354 0.0206404 0.001" pos="0.0780475 -0.291035 0.504653" quat="0.818008 -0.211164 0.25677 0.469406" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0412128 0.015 0.001" pos="-0.121524 -0.45643 0.709311" quat="0.906258 0.126884 -0.397756 0.066236" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.102339 0.0324395 0.001" pos="0.104599 -0.990306 0.668623" quat="0.837733 -0.0107278 0.15169 -0.524478" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.116631 0.0414228 0.001" pos="-0.288737 -0.680348 0.476716" quat="0.0799722 0.396794 -0.0635941 -0.912203" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0939719 0.0384242 0.001" pos="-0.048766 -0.870552 0.725125" quat="0.102684 0.109132 -0.105903 0.983021" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.109959 0.0434555 0.001" pos="0.349341 -0.705421 0.677507" quat="0.90731 -0.0330136 0.0755088 0.412307" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0472879 0.0193738 0.001" pos="-0.185694 -0.513707 0.673551" quat="0.456736 0.284216 -0.515438 -0.667036" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0576905 0.0184304 0.001" pos="0.15909 -0.896149 0.684114" quat="0.976934 0.128651 -0.095751 -0.141001" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0941592 0.0363138 0.001" pos="0.283282 -0.855549 0.794474" quat="0.846629 0.0193192 -0.531752 -0.00930336" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0488685 0.0186664 0.001" pos="0.05189 -0.764944 0.809207" quat="0.144866 0.178444 -0.116261 0.966258" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.104111 0.0366639 0.001" pos="0.102708 -0.791747 0.873626" quat="-0.0602908 -0.567128 0.151494 -0.807329" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0801232 0.0307651 0.001" pos="0.0286317 -0.848027 0.799728" quat="0.25385 0.165465 -0.360698 -0.882087" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0846794 0.0335942 0.001" pos="-0.225122 -0.399496 0.686946" quat="0.103902 0.0716422 0.318271 0.939561" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0796957 0.0306285 0.001" pos="-0.0443213 -0.435386 0.718648" quat="0.944067 0.226207 -0.23993 0.000786039" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0978155 0.0331926 0.001" pos="0.37366 -0.885857 0.668577" quat="0.872429 -0.00258284 0.277879 -0.40205" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.092396 0.0383878 0.001" pos="0.00848405 -0.949219 0.677954" quat="0.319595 -0.0952268 0.22897 -0.914529" material="leaf"/>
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
    <body name="avocado" pos="0.0103624 -0.383145 0.59268" quat="0.990129 -0.00572975 0.140039 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0223799 0.0223799 0.0347463" pos="0 0 -0.00536914" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0185331 0.0185331 0.0330546" pos="0 0 0.00706079" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0381154 -0.000748938 -0.00144038 0.0568448" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000748938 -0.00144038 0.0568448 -0.00299575 -0.00576152 0.0755742" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00299575 -0.00576152 0.0755742 -0.00674045 -0.0129634 0.0943035" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0192513 -0.112185 0.558954" xyaxes="-0.999462 0.032788 0 0.00404771 0.123385 0.992351" fovy="69.4"/>
  </worldbody>
</mujoco>
