<mujoco model="hard-v2-151">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.341504" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.341504 -0.141443 -0.565691 0.536651" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.141443 -0.565691 0.536651 -0.177576 -0.573812 0.729184" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.177576 -0.573812 0.729184 -0.164314 -0.562461 0.865682" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.177576 -0.573812 0.729184 -0.258935 -0.545276 0.851442" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.141443 -0.565691 0.536651 -0.252991 -0.492911 0.650158" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.252991 -0.492911 0.650158 -0.31453 -0.487559 0.763942" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.252991 -0.492911 0.650158 -0.315309 -0.470309 0.74708" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="-0.141443 -0.565691 0.536651 -0.214172 -0.536517 0.685985" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.214172 -0.536517 0.685985 -0.247516 -0.463397 0.778751" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.214172 -0.536517 0.685985 -0.217049 -0.530482 0.796074" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.012" fromto="0.01 -0.5 0.341504 5.28281e-05 -0.691563 0.546583" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00848528" fromto="5.28281e-05 -0.691563 0.546583 0.0446008 -0.793472 0.673478" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.006" fromto="0.0446008 -0.793472 0.673478 0.114303 -0.848407 0.771334" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="0.0446008 -0.793472 0.673478 0.0303392 -0.837263 0.799225" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="5.28281e-05 -0.691563 0.546583 0.0234212 -0.830739 0.658252" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="0.0234212 -0.830739 0.658252 -0.0299216 -0.916968 0.73581" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.006" fromto="0.0234212 -0.830739 0.658252 -0.0201925 -0.91096 0.73091" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.341504 0.13845 -0.600195 0.596849" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="0.13845 -0.600195 0.596849 0.17913 -0.633323 0.821585" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.17913 -0.633323 0.821585 0.194515 -0.569916 0.95346" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.17913 -0.633323 0.821585 0.194455 -0.591883 0.960809" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.17913 -0.633323 0.821585 0.175095 -0.613307 0.958928" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="0.13845 -0.600195 0.596849 0.181262 -0.612953 0.820984" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.181262 -0.612953 0.820984 0.216649 -0.684143 0.956185" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.181262 -0.612953 0.820984 0.22716 -0.699594 0.964469" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.13845 -0.600195 0.596849 0.278334 -0.596642 0.724417" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.278334 -0.596642 0.724417 0.333304 -0.559264 0.818513" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.278334 -0.596642 0.724417 0.334961 -0.525969 0.823958" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.278334 -0.596642 0.724417 0.390998 -0.616687 0.772671" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.012" fromto="0.01 -0.5 0.341504 0.0860694 -0.479126 0.496418" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00848528" fromto="0.0860694 -0.479126 0.496418 0.104852 -0.471529 0.609944" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.104852 -0.471529 0.609944 0.149316 -0.469889 0.683527" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.104852 -0.471529 0.609944 0.164186 -0.474581 0.680005" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.104852 -0.471529 0.609944 0.115857 -0.425999 0.663179" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00848528" fromto="0.0860694 -0.479126 0.496418 0.155455 -0.411001 0.559233" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.006" fromto="0.155455 -0.411001 0.559233 0.163197 -0.366582 0.623966" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.006" fromto="0.155455 -0.411001 0.559233 0.175961 -0.346039 0.59618" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.012" fromto="0.01 -0.5 0.341504 -0.0220659 -0.485847 0.622612" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.0069282" fromto="-0.0220659 -0.485847 0.622612 0.011271 -0.395876 0.766014" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="0.011271 -0.395876 0.766014 0.00057448 -0.374384 0.806799" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="0.011271 -0.395876 0.766014 0.00352377 -0.370607 0.800233" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.004" fromto="0.011271 -0.395876 0.766014 0.0118682 -0.364974 0.789876" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.0069282" fromto="-0.0220659 -0.485847 0.622612 -0.121493 -0.429961 0.771953" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.004" fromto="-0.121493 -0.429961 0.771953 -0.125125 -0.400687 0.830166" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.004" fromto="-0.121493 -0.429961 0.771953 -0.170955 -0.396604 0.809996" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.004" fromto="-0.121493 -0.429961 0.771953 -0.132994 -0.39649 0.821967" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.0069282" fromto="-0.0220659 -0.485847 0.622612 0.0495172 -0.447548 0.813918" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.00489898" fromto="0.0495172 -0.447548 0.813918 0.0509853 -0.412245 0.860033" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.00489898" fromto="0.0495172 -0.447548 0.813918 0.078165 -0.47903 0.922264" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.003" fromto="-0.00737513 -0.446199 0.685805 0.00243109 -0.387235 0.646532" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0501417 0.0182967 0.001" pos="0.0359465 -0.934261 0.728011" quat="0.914721 0.0727916 -0.166287 -0.36102" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.074689 0.0247454 0.001" pos="0.372645 -0.581243 0.881042" quat="0.840119 -0.125824 -0.342908 -0.400978" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.12003 0.0405822 0.001" pos="-0.281754 -0.509995 0.906771" quat="0.160652 0.198309 0.216226 0.942396" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.108967 0.0446851 0.001" pos="-0.0684924 -0.871253 0.840433" quat="0.456977 0.349473 -0.438001 0.690793" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0597102 0.0231159 0.001" pos="0.227582 -0.666818 0.919809" quat="0.877715 0.0752228 -0.282394 -0.379752" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.111735 0.0483504 0.001" pos="0.100384 -0.290464 0.806772" quat="0.872788 -0.343924 -0.160993 0.306656" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0844213 0.0324246 0.001" pos="-0.00489959 -0.514238 0.96404" quat="0.0744313 -0.276983 0.406104 -0.867652" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.104424 0.0424277 0.001" pos="-0.238194 -0.644895 0.910499" quat="0.424636 -0.101819 -0.233564 -0.868772" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.116465 0.0416153 0.001" pos="0.255114 -0.427233 0.853502" quat="0.357014 0.272635 0.30078 0.841274" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.085851 0.0370218 0.001" pos="0.174325 -0.274484 0.527332" quat="0.624799 -0.329239 0.16348 0.688841" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0457427 0.015 0.001" pos="0.187709 -0.733672 0.930565" quat="0.495581 -0.112704 0.228151 -0.830448" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.114719 0.0435639 0.001" pos="-0.0492465 -0.616917 0.890604" quat="0.971301 0.010042 -0.101122 -0.215054" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0603992 0.0236118 0.001" pos="0.245799 -0.596227 0.924635" quat="0.771607 -0.602884 -0.193879 0.0597101" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0751978 0.0317498 0.001" pos="-0.139571 -0.479634 0.849943" quat="0.806832 -0.031808 -0.103912 0.5807" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0884007 0.0335122 0.001" pos="-0.306222 -0.576324 0.808359" quat="0.219607 -0.13754 0.0461541 -0.964741" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.096908 0.0296916 0.001" pos="0.148821 -0.363649 0.659987" quat="0.783124 0.0270037 -0.0901068 0.61471" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.121257 0.0452931 0.001" pos="0.31338 -0.545065 0.894475" quat="0.97963 -0.0365586 -0.00370132 0.19742" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0613422 0.0191105 0.001" pos="-0.0660747 -0.869096 0.668153" quat="0.00738399 0.12328 -0.472576 -0.872594" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0683084 0.0231594 0.001" pos="-0.084035 -0.421102 0.883781" quat="0.876651 -0.151805 -0.39479 -0.229303" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0630433 0.0253683 0.001" pos="-0.0136104 -0.302841 0.782137" quat="0.633581 0.0264424 0.237974 0.735694" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.102745 0.0322792 0.001" pos="-0.226092 -0.35346 0.742437" quat="0.768264 0.0273213 0.222051 0.599764" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0513495 0.0187812 0.001" pos="0.388551 -0.559101 0.834852" quat="0.957745 0.121516 -0.163254 -0.20324" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.110857 0.0388157 0.001" pos="-0.2834 -0.423798 0.842202" quat="0.610354 0.129671 0.188142 0.758456" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.114 0.0348688 0.001" pos="0.166141 -0.592735 0.701676" quat="0.746919 -0.197204 0.0035325 -0.634988" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0930554 0.0284253 0.001" pos="0.208706 -0.786793 0.928385" quat="0.576966 0.370064 -0.257522 -0.681062" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0714656 0.0298618 0.001" pos="-0.168657 -0.644617 0.885046" quat="0.624353 -0.300909 0.0758274 -0.716859" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0497046 0.0189624 0.001" pos="0.159527 -0.341685 0.528685" quat="0.585123 -0.374055 0.0992984 0.712638" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.110138 0.0443186 0.001" pos="-0.398369 -0.42137 0.673428" quat="0.151021 -0.251002 -0.366696 0.88302" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.124463 0.05 0.001" pos="0.179455 -0.358846 0.865715" quat="0.965681 0.167675 0.0110494 0.198048" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0911442 0.0289808 0.001" pos="0.329749 -0.723671 0.951726" quat="0.991144 -0.0297725 0.0639401 -0.112507" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0528158 0.0195275 0.001" pos="-0.0475102 -0.41435 0.824858" quat="0.309762 -0.169373 -0.184805 -0.917174" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0897335 0.0332972 0.001" pos="-0.26471 -0.516642 0.821186" quat="0.623367 -0.56745 -0.18495 -0.505181" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.105359 0.0370759 0.001" pos="-0.258185 -0.47071 0.811915" quat="0.265224 -0.111163 0.202972 -0.936003" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0483334 0.0163782 0.001" pos="0.0912527 -0.846117 0.74811" quat="0.831456 -0.482039 0.0373111 -0.273727" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.11499 0.0465421 0.001" pos="0.241053 -0.478481 0.831611" quat="0.33531 0.349765 0.262678 0.834405" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0476311 0.0200816 0.001" pos="-0.0560597 -0.370988 0.79304" quat="0.0639247 0.0234939 -0.0973371 0.992919" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.123252 0.0477667 0.001" pos="0.0199789 -1.03732 0.696931" quat="0.742371 0.343057 -0.0956868 -0.567486" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0473751 0.015 0.001" pos="-0.108694 -0.358416 0.783865" quat="0.56641 -0.541982 -0.332012 0.524598" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0582704 0.0230134 0.001" pos="0.127839 -0.439506 0.726154" quat="0.347602 0.457385 -0.102623 0.812059" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.082486 0.0355348 0.001" pos="0.404135 -0.567949 0.691663" quat="0.915435 -0.120108 0.286997 0.255315" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0965798 0.0370087 0.001" pos="0.460386 -0.546637 0.72619" quat="0.703387 -0.58912 -0.0528472 0.394197" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0947133 0.0411721 0.001" pos="-0.00329378 -0.940953 0.786803" quat="0.588702 -0.0123871 0.112999 -0.800318" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0632236 0.0211633 0.001" pos="0.193673 -0.659231 0.997293" quat="0.660397 -0.251666 -0.151073 -0.691171" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0864084 0.0297282 0.001" pos="-0.122357 -0.654283 0.770039" quat="0.866077 0.124259 -0.214857 -0.433944" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0997258 0.029972 0.001" pos="0.0843839 -0.290155 0.593224" quat="0.351647 0.0744452 0.0882545 0.928985" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.082979 0.0303009 0.001" pos="0.293398 -0.744855 0.914059" quat="0.934742 0.00911823 0.152335 -0.320887" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0519035 0.019989 0.001" pos="0.185643 -0.616367 1.00079" quat="0.595898 -0.280358 -0.261549 -0.705618" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0628647 0.0201223 0.001" pos="0.124609 -0.418566 0.883274" quat="0.938515 -0.123514 -0.163993 0.277561" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.114007 0.05 0.001" pos="-0.214978 -0.305047 0.782476" quat="0.41464 -0.101596 0.150657 0.891658" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0858084 0.0307668 0.001" pos="0.454416 -0.539165 0.761229" quat="0.902325 0.018904 0.0717909 0.424615" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0947732 0.0309928 0.001" pos="0.381414 -0.439118 0.77549" quat="0.819661 -0.199356 0.143463 0.517524" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0793645 0.0332327 0.001" pos="0.245404 -0.552656 0.973502" quat="0.926637 -0.116759 -0.134152 0.331232" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.104155 0.0330556 0.001" pos="0.303955 -0.627511 0.982349" quat="0.955779 -0.223444 -0.0931072 -0.167002" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0863902 0.0318388 0.001" pos="-0.251647 -0.519629 0.88582" quat="0.22706 0.15041 -0.0202476 0.961983" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.062301 0.0241105 0.001" pos="-0.234311 -0.477466 0.873342" quat="0.79546 0.04491 -0.192002 0.573028" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.10432 0.0408187 0.001" pos="0.298898 -0.512433 0.947358" quat="0.89528 0.368618 0.119141 0.219999" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.111245 0.0384733 0.001" pos="-0.305978 -0.448004 0.795234" quat="0.46976 -0.132217 -0.0133423 0.872735" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0823431 0.0251785 0.001" pos="0.096308 -0.331816 0.829167" quat="0.73225 -0.443405 -0.0915518 0.508743" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.113306 0.0368527 0.001" pos="0.261743 -0.316182 0.515685" quat="0.859927 -0.359399 0.156094 0.327098" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0551841 0.0239246 0.001" pos="0.20177 -0.504594 0.657599" quat="0.932948 -0.230288 0.164659 -0.222402" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0543536 0.0231591 0.001" pos="0.168166 -0.389214 0.639724" quat="0.931072 -0.126235 0.10788 0.324857" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0890821 0.0374581 0.001" pos="0.256027 -0.453389 0.636908" quat="0.919442 0.318085 0.229078 0.0311766" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0765971 0.0284535 0.001" pos="0.136681 -0.415066 0.950411" quat="0.864603 0.272345 -0.0558856 0.418528" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0905559 0.0380638 0.001" pos="-0.393722 -0.540823 0.748691" quat="0.351544 -0.0647856 0.144823 -0.92263" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.121951 0.0479487 0.001" pos="0.114483 -0.498003 0.929522" quat="0.513104 -0.104316 -0.257777 0.812031" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0970263 0.040084 0.001" pos="0.337515 -0.716808 0.955797" quat="0.995661 -0.0346911 0.0415104 -0.0757184" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0401041 0.015 0.001" pos="0.216034 -0.365918 0.562583" quat="0.947721 -0.257115 0.0843922 0.169097" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0658856 0.0229 0.001" pos="0.381882 -0.573666 0.756722" quat="0.97092 0.229929 0.0441715 -0.0499661" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0839773 0.0271582 0.001" pos="0.32288 -0.430416 0.801153" quat="0.593439 -0.294623 -0.168235 0.72988" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.108039 0.0462548 0.001" pos="-0.0788934 -0.478536 0.859388" quat="0.903777 -0.195361 -0.137819 0.355004" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0420052 0.0168498 0.001" pos="0.174359 -0.351007 0.648327" quat="0.537173 0.469586 -0.499227 0.491637" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0523055 0.0191385 0.001" pos="0.0633428 -0.888347 0.765147" quat="0.46017 -0.239482 0.0916896 -0.849991" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.12442 0.0391549 0.001" pos="0.0908997 -0.754118 0.855214" quat="0.601877 0.372483 -0.302991 0.638119" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.101515 0.0345957 0.001" pos="0.0802204 -0.447555 0.741329" quat="0.250476 0.476727 -0.202664 0.817875" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0918864 0.0341458 0.001" pos="0.27672 -0.623495 0.990446" quat="0.89273 -0.422397 -0.114304 -0.107468" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.123622 0.0400624 0.001" pos="0.103748 -0.456248 0.695732" quat="0.507819 -0.210895 -0.512031 -0.6599" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0746875 0.0236883 0.001" pos="0.121951 -0.400296 0.883965" quat="0.797696 0.452218 0.0344523 0.397483" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0414591 0.015 0.001" pos="0.229556 -0.60374 0.979386" quat="0.86776 0.248624 -0.371365 -0.217408" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.106666 0.0403437 0.001" pos="0.215561 -0.38825 0.629995" quat="0.922802 0.0925373 0.116434 0.355411" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.103486 0.0316374 0.001" pos="-0.114377 -0.395274 0.826517" quat="0.0989898 -0.0715387 -0.129408 -0.984041" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0665576 0.0289387 0.001" pos="-0.0993622 -0.924988 0.700075" quat="0.132118 0.155248 0.16387 -0.965189" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.108982 0.0402534 0.001" pos="0.24059 -0.494168 0.606971" quat="0.974817 -0.14498 0.152508 -0.0738556" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0924177 0.0404866 0.001" pos="-0.276509 -0.450105 0.815217" quat="0.416027 -0.407356 -0.504747 0.637348" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0449375 0.0164805 0.001" pos="0.417572 -0.592803 0.729065" quat="0.726117 -0.570502 0.144264 0.355625" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0977152 0.033108 0.001" pos="0.401858 -0.562031 0.856359" quat="0.741802 0.329224 -0.36003 0.46013" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0611732 0.0232795 0.001" pos="-0.236636 -0.563101 0.88315" quat="-0.023989 0.174349 0.137953 0.974677" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0535266 0.0211465 0.001" pos="0.275212 -0.652542 0.91596" quat="0.604898 -0.788221 -0.11301 -0.00595147" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.06363 0.0247261 0.001" pos="0.132081 -0.502677 0.746055" quat="0.104812 -0.533722 0.173509 -0.821005" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0954538 0.0296355 0.001" pos="0.218175 -0.401504 0.63896" quat="0.87236 -0.345926 -0.0358101 0.343572" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0499199 0.0163336 0.001" pos="0.0800234 -0.899326 0.769517" quat="0.554629 -0.0846347 -0.0481028 -0.826384" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0826472 0.0327584 0.001" pos="0.304228 -0.468996 0.820091" quat="0.616351 0.0170208 -0.0721651 0.783973" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0846455 0.0291078 0.001" pos="-0.216318 -0.350371 0.738922" quat="0.297492 -0.362405 -0.0129247 0.883173" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0514852 0.0160901 0.001" pos="0.169785 -0.700612 0.990473" quat="0.128762 -0.287574 -0.187994 -0.930258" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.104328 0.0437412 0.001" pos="0.113106 -0.717116 0.913775" quat="0.33615 -0.341344 0.3091 -0.82155" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.102449 0.0438364 0.001" pos="0.0628793 -0.628363 0.911843" quat="-0.0206183 -0.112554 0.335951 -0.934903" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.045545 0.0193361 0.001" pos="0.2253 -0.657166 1.00318" quat="0.678259 0.222229 -0.39634 0.577489" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.116899 0.0449327 0.001" pos="0.456585 -0.706598 0.701877" quat="0.779571 0.37536 0.108563 -0.489478" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0413293 0.0151389 0.001" pos="0.236242 -0.580099 0.877788" quat="0.949073 -0.214307 -0.0328219 0.228596" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0674874 0.0248428 0.001" pos="0.219706 -0.779309 0.944615" quat="0.638686 -0.216564 0.399064 -0.62123" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0560593 0.0194154 0.001" pos="-0.331947 -0.426818 0.732391" quat="0.429578 0.271785 0.463562 0.725745" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0920162 0.0295407 0.001" pos="0.12015 -0.616215 1.00991" quat="0.348965 -0.189509 -0.446651 -0.801756" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0605639 0.0247037 0.001" pos="0.266059 -0.724806 0.900499" quat="0.917086 0.0471937 0.149947 -0.366391" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0795123 0.0319142 0.001" pos="0.308119 -0.506635 0.696097" quat="0.706351 -0.359142 -0.023992 0.609516" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0805008 0.0336388 0.001" pos="-0.121397 -0.928223 0.71079" quat="0.116516 0.0866019 0.482052 -0.864031" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0635763 0.0234522 0.001" pos="0.20528 -0.545597 0.936145" quat="0.785749 0.262128 0.109507 0.54945" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.101347 0.0387233 0.001" pos="0.130578 -0.890529 0.82158" quat="0.931061 -0.250409 -0.0441313 -0.261673" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.117409 0.0403817 0.001" pos="0.16497 -0.601018 1.03538" quat="0.357607 0.446456 -0.0532698 0.818509" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.124561 0.05 0.001" pos="0.125221 -0.354048 0.852095" quat="0.960005 0.0782846 -0.232871 0.134288" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0861053 0.0382181 0.001" pos="0.443991 -0.658514 0.700409" quat="0.884954 -0.107736 0.41116 -0.190255" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0861583 0.0349741 0.001" pos="0.101785 -0.525895 0.753076" quat="0.499472 -0.124862 -0.517367 -0.68357" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.091761 0.0281665 0.001" pos="-0.186031 -0.466537 0.881446" quat="0.431658 -0.157686 -0.398785 -0.793585" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0539189 0.0223932 0.001" pos="-0.169872 -0.350123 0.818876" quat="0.397566 -0.128503 -0.117244 0.900934" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.109582 0.0438377 0.001" pos="0.239812 -0.798435 0.917137" quat="0.745319 -0.209965 0.328648 -0.540745" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0855376 0.0308412 0.001" pos="0.18988 -0.790286 0.948545" quat="0.564547 -0.0476041 0.172871 -0.80569" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.120956 0.0434993 0.001" pos="-0.261337 -0.533529 0.891568" quat="0.369098 -0.553652 -0.0557823 -0.744395" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0786458 0.0283549 0.001" pos="-0.168885 -0.471799 0.860194" quat="0.696535 -0.0337342 -0.150025 0.700852" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0921663 0.0382073 0.001" pos="0.109594 -0.700527 0.906939" quat="0.425637 -0.0335155 -0.332009 -0.841119" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.108964 0.0433871 0.001" pos="0.466184 -0.597632 0.680531" quat="0.827184 -0.404377 0.311143 0.235448" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0531719 0.0166655 0.001" pos="0.134863 -0.796721 0.804676" quat="0.825431 0.113583 -0.306855 0.460002" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.095557 0.028964 0.001" pos="-0.106804 -0.371384 0.797027" quat="0.0365085 0.0153463 0.276527 0.96019" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.101353 0.0372881 0.001" pos="0.147659 -0.571043 0.906702" quat="0.876436 -0.174626 0.159849 -0.419302" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.123815 0.05 0.001" pos="0.183488 -0.601005 0.706113" quat="0.721871 -0.334678 0.137781 -0.589838" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0632647 0.0256835 0.001" pos="0.0325101 -0.90829 0.772043" quat="0.705127 -0.0483303 0.114954 -0.698029" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.119241 0.0449709 0.001" pos="-0.431581 -0.534793 0.730173" quat="0.246287 -0.0684459 0.479054 -0.839741" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0567972 0.0226712 0.001" pos="0.166729 -0.621085 0.989367" quat="0.334303 -0.454094 0.075246 -0.822422" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0854576 0.0276155 0.001" pos="0.0620416 -0.916322 0.708579" quat="0.662578 -0.019376 0.0704883 -0.745417" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0904186 0.03238 0.001" pos="-0.201415 -0.472913 0.857005" quat="0.415359 -0.24566 -0.271415 -0.832744" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.108555 0.0357872 0.001" pos="-0.11619 -0.368912 0.901754" quat="0.786503 -0.00760208 -0.575003 0.225226" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0934089 0.0280833 0.001" pos="0.405185 -0.718263 0.776925" quat="0.793568 -0.0358403 -0.0327381 -0.606543" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0945774 0.0331464 0.001" pos="-0.108609 -0.459544 0.902943" quat="0.709007 -0.312042 -0.361502 -0.518899" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0714047 0.0299207 0.001" pos="-0.198461 -0.444015 0.870621" quat="0.373963 -0.394533 -0.162607 -0.82344" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0524302 0.0204707 0.001" pos="0.143426 -0.55413 0.965404" quat="0.509655 -0.0736428 -0.214158 0.830039" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0907493 0.0273903 0.001" pos="-0.0619573 -0.544147 0.871309" quat="0.981204 -0.157727 -0.0783764 0.0788591" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0921046 0.0412694 0.001" pos="0.00495738 -0.939369 0.783877" quat="0.6123 -0.0695621 0.178825 -0.766989" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0695922 0.0307936 0.001" pos="-0.285002 -0.56209 0.774871" quat="0.602017 -0.46744 0.101613 -0.639336" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.110239 0.0440724 0.001" pos="-0.0770635 -0.289605 0.753655" quat="0.40411 -0.0962882 0.185798 0.890451" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.118926 0.0366694 0.001" pos="0.227407 -0.496754 0.88005" quat="0.204027 0.342392 -0.00776212 0.917105" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0600479 0.0201337 0.001" pos="-0.313905 -0.568205 0.809225" quat="0.116749 0.12918 -0.0118107 -0.984654" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.111665 0.0388461 0.001" pos="-0.0570507 -0.880781 0.854012" quat="0.336376 0.528567 -0.208791 0.750916" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.120967 0.0424281 0.001" pos="0.451702 -0.477836 0.773544" quat="0.91473 -0.304254 0.124535 0.234926" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0691065 0.0289136 0.001" pos="0.0388881 -0.877055 0.780139" quat="0.415638 -0.205645 -0.258487 -0.847431" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.050782 0.0190826 0.001" pos="0.245149 -0.549993 0.959157" quat="0.887416 -0.312739 -0.0998919 0.323586" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.119501 0.05 0.001" pos="-0.290704 -0.398656 0.670189" quat="0.358633 -0.378111 -0.258666 0.81333" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.0740328 0.0298429 0.001" pos="0.0308854 -0.55221 0.931908" quat="0.491485 0.0355314 -0.234918 -0.837851" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0919938 -0.340062 0.3" quat="0.925755 0 0 -0.378123" material="board"/>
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
    <body name="avocado" pos="0.0180062 -0.380062 0.562104" quat="0.998524 -0.0451943 -0.0301074 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0187468 0.0187468 0.0214098" pos="0 0 -0.0034228" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0154283 0.0154283 0.0203314" pos="0 0 0.00450122" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0228326 -0.00116557 -0.00164513 0.0432948" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00116557 -0.00164513 0.0432948 -0.00466228 -0.00658052 0.063757" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00466228 -0.00658052 0.063757 -0.0104901 -0.0148062 0.0842191" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0683928 -0.0102108 0.611187" xyaxes="-0.980574 0.196149 0 -0.0330827 -0.165385 0.985674" fovy="69.4"/>
  </worldbody>
</mujoco>
