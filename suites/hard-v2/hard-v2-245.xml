<mujoco model="hard-v2-245">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.334058" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.334058 -0.020375 -0.422692 0.473276" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.020375 -0.422692 0.473276 -0.0676467 -0.402253 0.562271" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.0676467 -0.402253 0.562271 -0.131627 -0.375728 0.597513" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.0676467 -0.402253 0.562271 -0.0867312 -0.396226 0.631276" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.0676467 -0.402253 0.562271 -0.11666 -0.397527 0.615948" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.020375 -0.422692 0.473276 -0.0600299 -0.388766 0.570583" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.0600299 -0.388766 0.570583 -0.065985 -0.367929 0.647199" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.0600299 -0.388766 0.570583 -0.0717317 -0.389475 0.639363" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.0600299 -0.388766 0.570583 -0.116494 -0.387413 0.627863" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.020375 -0.422692 0.473276 -0.00152798 -0.33374 0.518209" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.00152798 -0.33374 0.518209 0.0439915 -0.267108 0.525956" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.00152798 -0.33374 0.518209 -0.0149201 -0.268846 0.531097" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.334058 -0.0982207 -0.546433 0.572021" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="-0.0982207 -0.546433 0.572021 -0.137522 -0.586748 0.764105" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.137522 -0.586748 0.764105 -0.18367 -0.667646 0.876394" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.137522 -0.586748 0.764105 -0.175075 -0.564273 0.906895" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.137522 -0.586748 0.764105 -0.209689 -0.593411 0.862683" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="-0.0982207 -0.546433 0.572021 -0.0976395 -0.563893 0.742589" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.0976395 -0.563893 0.742589 -0.126896 -0.612778 0.855132" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.0976395 -0.563893 0.742589 -0.102154 -0.614493 0.858204" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.0976395 -0.563893 0.742589 -0.120849 -0.526604 0.83932" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.334058 0.0275123 -0.588699 0.566593" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="0.0275123 -0.588699 0.566593 -0.00292047 -0.705488 0.701868" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="-0.00292047 -0.705488 0.701868 -0.0831409 -0.768957 0.781604" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="-0.00292047 -0.705488 0.701868 0.0458429 -0.770772 0.811645" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="0.0275123 -0.588699 0.566593 -0.0169604 -0.634535 0.719743" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="-0.0169604 -0.634535 0.719743 -0.0189129 -0.619271 0.83585" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.006" fromto="-0.0169604 -0.634535 0.719743 -0.0467893 -0.608242 0.830101" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.334058 0.0976213 -0.484551 0.608101" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00848528" fromto="0.0976213 -0.484551 0.608101 0.225651 -0.492351 0.739299" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.225651 -0.492351 0.739299 0.316147 -0.435665 0.824154" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.225651 -0.492351 0.739299 0.313542 -0.440051 0.825117" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.225651 -0.492351 0.739299 0.253783 -0.506321 0.84511" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00848528" fromto="0.0976213 -0.484551 0.608101 0.224169 -0.415617 0.75297" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.006" fromto="0.224169 -0.415617 0.75297 0.338979 -0.43487 0.846364" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.006" fromto="0.224169 -0.415617 0.75297 0.246491 -0.372011 0.852514" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.003" fromto="0.224169 -0.415617 0.75297 0.0482911 -0.346872 0.683589" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.040535 0.015 0.001" pos="0.326309 -0.462886 0.871482" quat="0.482237 -0.599117 -0.099162 -0.631406" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.101365 0.0435928 0.001" pos="0.345535 -0.423203 0.866918" quat="0.965946 -0.0986523 -0.122538 -0.205428" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0630544 0.0204456 0.001" pos="-0.0731742 -0.573763 0.887701" quat="0.827227 0.353355 -0.267177 0.345618" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.119147 0.0426134 0.001" pos="0.253917 -0.637904 0.849447" quat="0.59561 -0.396748 0.314614 -0.623585" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0771981 0.0302732 0.001" pos="0.188928 -0.568095 0.842604" quat="0.441371 -0.0507178 -0.29019 -0.84759" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0432056 0.0187686 0.001" pos="-0.0895651 -0.656659 0.863423" quat="0.898805 -0.113285 -0.025972 -0.422661" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0646341 0.0249903 0.001" pos="0.317321 -0.399048 0.837484" quat="0.982112 -0.14099 -0.0692611 -0.10383" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.113522 0.0388309 0.001" pos="-0.292163 -0.588423 0.86989" quat="0.0585893 0.0397043 -0.629079 -0.774113" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.117798 0.0377662 0.001" pos="0.296677 -0.488283 0.932814" quat="0.600332 -0.370735 -0.459451 -0.539501" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.106698 0.0385902 0.001" pos="-0.232274 -0.670239 0.835805" quat="0.253693 0.0469224 0.128482 -0.957565" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0445376 0.015 0.001" pos="-0.131805 -0.737424 0.78513" quat="0.250252 -0.0745734 -0.462664 0.847204" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.085656 0.0266248 0.001" pos="-0.232809 -0.72067 0.811291" quat="0.433053 -0.137388 0.658882 -0.599554" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0405866 0.0180006 0.001" pos="0.293435 -0.355334 0.831941" quat="0.964576 0.14594 0.08627 0.202117" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0543543 0.0224341 0.001" pos="-0.0468604 -0.740646 0.823379" quat="0.726907 0.201714 -0.610701 0.240752" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0743383 0.0320598 0.001" pos="-0.112022 -0.310705 0.670033" quat="0.682544 0.199955 -0.174822 0.680874" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0545149 0.0206586 0.001" pos="-0.0754446 -0.247542 0.557842" quat="0.243714 0.0725882 -0.552993 0.793431" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0450203 0.0202154 0.001" pos="0.326792 -0.464811 0.875531" quat="0.445634 -0.624571 -0.066396 -0.637897" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.092578 0.0387573 0.001" pos="-0.197096 -0.449488 0.592891" quat="0.276394 0.221325 -0.150969 -0.922947" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.118558 0.040022 0.001" pos="-0.217333 -0.440115 0.898583" quat="0.553467 -0.159557 -0.238012 0.782027" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0803566 0.0285208 0.001" pos="0.23793 -0.397708 0.722843" quat="0.720529 -0.173148 -0.0208755 0.671134" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0438542 0.015 0.001" pos="-0.137736 -0.523254 0.926568" quat="0.894773 -0.12884 -0.237935 0.355202" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0631067 0.0279889 0.001" pos="0.391857 -0.468949 0.802375" quat="0.885369 -0.282984 0.340205 -0.142486" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.06478 0.0240469 0.001" pos="-0.140736 -0.633411 0.872976" quat="0.814892 -0.225476 -0.326416 -0.422569" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0995834 0.0332917 0.001" pos="-0.276464 -0.605216 0.886907" quat="0.158718 -0.0458896 0.1076 -0.98037" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.108496 0.0424329 0.001" pos="-0.267573 -0.605962 0.942777" quat="0.253157 0.310179 0.0587936 0.914464" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.10957 0.041816 0.001" pos="-0.0968068 -0.419796 0.785817" quat="0.727657 0.160216 0.198508 0.636743" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0513764 0.0161753 0.001" pos="-0.0618312 -0.247084 0.491798" quat="0.100417 -0.361752 -0.284343 0.882157" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0701085 0.02269 0.001" pos="0.348169 -0.411179 0.756347" quat="0.913814 0.0293503 0.308961 0.261966" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.111319 0.041155 0.001" pos="-0.0550173 -0.709827 0.872701" quat="0.647237 0.268316 -0.55735 0.445479" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0544709 0.0234093 0.001" pos="0.364182 -0.47735 0.805094" quat="0.931816 -0.273512 0.130823 -0.199487" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0818919 0.0275965 0.001" pos="0.390521 -0.49427 0.828527" quat="0.925383 -0.223029 0.0266274 -0.305312" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0929723 0.039102 0.001" pos="-0.188342 -0.597612 0.884714" quat="0.397972 -0.170503 -0.147197 -0.889315" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0776231 0.0305863 0.001" pos="-0.10453 -0.462211 0.756888" quat="0.691127 -0.133209 -0.051652 0.708471" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0494853 0.0222235 0.001" pos="-0.128805 -0.372326 0.65683" quat="0.0959619 -0.0413361 -0.779065 -0.618176" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0849611 0.0343583 0.001" pos="-0.245438 -0.63276 0.925624" quat="0.381776 0.0478857 -0.352376 -0.853103" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0490312 0.0158954 0.001" pos="-0.15688 -0.576446 0.843234" quat="0.342338 -0.24434 0.049116 -0.905919" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.045736 0.015 0.001" pos="0.259848 -0.430894 0.844912" quat="0.470549 0.286937 -0.414847 0.723984" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0977732 0.0315505 0.001" pos="-0.150019 -0.60699 0.957409" quat="0.873208 0.0454116 -0.483244 -0.0438134" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0803904 0.0278585 0.001" pos="-0.0786166 -0.483994 0.667748" quat="0.73017 -0.0968734 -0.175147 -0.653292" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0817664 0.0319162 0.001" pos="-0.201358 -0.560827 0.794266" quat="0.0929237 0.0822659 0.12279 0.984642" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0878028 0.0321243 0.001" pos="-0.0187278 -0.202824 0.526918" quat="0.522558 -0.135686 -0.249157 0.804017" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0541938 0.0203621 0.001" pos="-0.148698 -0.620132 0.904911" quat="0.732135 0.345635 -0.403234 0.426518" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0941476 0.0302457 0.001" pos="-0.071025 -0.70895 0.858855" quat="0.487327 -0.150287 -0.0996011 -0.854404" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0526108 0.0209047 0.001" pos="-0.0317349 -0.549598 0.796704" quat="0.733163 -0.0290837 -0.0581423 0.676939" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.109175 0.0331939 0.001" pos="0.40993 -0.332984 0.848468" quat="0.789779 -0.402421 -0.218641 0.408047" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0519564 0.0208455 0.001" pos="-0.111975 -0.73177 0.829236" quat="0.304771 0.437943 0.0463986 0.844492" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0974918 0.0345289 0.001" pos="0.312602 -0.359387 0.75271" quat="0.731154 -0.325327 -0.0196077 0.599326" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0711687 0.0284912 0.001" pos="0.39463 -0.447851 0.790733" quat="0.952584 -0.219061 0.209569 -0.0260362" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0688049 0.0250442 0.001" pos="0.0512587 -0.223931 0.454499" quat="0.601015 -0.426777 0.269238 0.619801" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0450647 0.0185235 0.001" pos="-0.0647506 -0.778126 0.838044" quat="0.796557 -0.136326 -0.557109 -0.191161" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0828058 0.0319346 0.001" pos="-0.0821668 -0.859494 0.750011" quat="0.695565 -0.000521771 0.202463 -0.689346" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0413917 0.016246 0.001" pos="0.304583 -0.384703 0.831149" quat="0.640487 0.101707 0.0372268 0.760294" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0658559 0.0226986 0.001" pos="0.303009 -0.36687 0.860933" quat="0.722989 0.215562 -0.27502 0.595973" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.058953 0.0237862 0.001" pos="0.376713 -0.47838 0.822065" quat="0.958958 -0.0866124 0.045549 -0.266126" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.117676 0.0481145 0.001" pos="0.140894 -0.488382 0.908698" quat="0.12709 0.255885 -0.213499 0.934232" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0807849 0.0361503 0.001" pos="-0.0777352 -0.691546 0.859444" quat="0.448509 -0.352865 0.182848 -0.800558" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0881274 0.0303528 0.001" pos="-0.242868 -0.588063 0.739195" quat="0.0859809 0.164877 0.443837 -0.876602" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0412463 0.0168639 0.001" pos="-0.00165876 -0.62884 0.851227" quat="0.900699 0.247568 -0.348012 -0.0796141" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.11779 0.0473736 0.001" pos="0.0568896 -0.895203 0.770185" quat="0.726456 0.142306 0.0639713 -0.669267" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0654192 0.020377 0.001" pos="-0.0459384 -0.677353 0.871213" quat="0.705436 -0.0874659 -0.282477 -0.64414" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.104864 0.039468 0.001" pos="-0.2215 -0.448053 0.574402" quat="0.31188 0.0796208 0.0295641 -0.946318" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0827889 0.0301181 0.001" pos="-0.122782 -0.48568 0.869292" quat="0.804494 0.200147 -0.000504746 0.559224" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0584049 0.022179 0.001" pos="-0.101599 -0.425681 0.668372" quat="0.500118 -0.033994 -0.394003 -0.770382" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0619417 0.0204364 0.001" pos="-0.135126 -0.351799 0.626902" quat="0.256758 0.00886265 -0.156091 0.953746" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.075771 0.0279136 0.001" pos="-0.290983 -0.61758 0.830333" quat="0.0916042 0.209311 -0.221105 -0.948109" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0812193 0.0296958 0.001" pos="-0.210404 -0.658203 0.840263" quat="0.215631 -0.139845 0.751995 -0.607001" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.107493 0.0481332 0.001" pos="0.415226 -0.408554 0.757424" quat="0.948007 -0.075574 0.276259 0.138755" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.091949 0.0382762 0.001" pos="0.236261 -0.431386 0.88218" quat="0.269134 0.495515 -0.144594 0.813095" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0801239 0.025117 0.001" pos="0.264498 -0.460622 0.886072" quat="-0.203521 -0.602416 0.278173 -0.719927" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0569769 0.0201461 0.001" pos="-0.197148 -0.532169 0.77973" quat="0.430611 -0.0330593 -0.00180452 0.90193" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0744881 0.0271253 0.001" pos="-0.1306 -0.637145 0.834924" quat="0.159723 -0.0441341 0.00503449 -0.986162" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.119838 0.0479236 0.001" pos="0.316509 -0.516752 0.951109" quat="0.603928 -0.227926 -0.396872 -0.652544" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0635978 0.0239379 0.001" pos="0.310268 -0.494347 0.870838" quat="0.627454 -0.450971 -0.218738 -0.595886" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.085613 0.0329087 0.001" pos="0.315666 -0.515172 0.868158" quat="0.812317 -0.0353033 -0.441437 -0.379511" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.105616 0.0439675 0.001" pos="0.0319416 -0.524013 0.865531" quat="0.814258 -0.40417 -0.315486 0.272212" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.118837 0.0386388 0.001" pos="-0.308797 -0.664061 0.813674" quat="0.299373 0.116267 0.125682 -0.938649" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.077576 0.0259442 0.001" pos="-0.112556 -0.540577 0.907559" quat="0.664022 0.0213279 -0.47706 0.575355" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.044537 0.0170571 0.001" pos="-0.0441919 -0.557754 0.793281" quat="0.659263 0.0716558 0.0893511 0.743138" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0422848 0.016265 0.001" pos="0.367196 -0.437233 0.79821" quat="0.947893 -0.216958 0.230144 0.0382392" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0978601 0.0316755 0.001" pos="-0.120137 -0.708019 0.799974" quat="0.687912 -0.11809 0.232301 -0.677398" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0740365 0.0246176 0.001" pos="-0.256559 -0.668603 0.853915" quat="0.484275 0.0476264 0.0157718 -0.873476" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.108038 0.0369232 0.001" pos="-0.0620193 -0.47885 0.689236" quat="0.62352 -0.346838 -0.029875 -0.700024" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.103786 0.0454034 0.001" pos="0.369038 -0.388008 0.735426" quat="0.854082 0.299159 0.390628 0.168692" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0606416 0.0216608 0.001" pos="-0.124538 -0.546072 0.88148" quat="0.375809 0.577052 0.188294 0.700231" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0997723 0.0324853 0.001" pos="-0.0625826 -0.72037 0.841344" quat="0.811996 0.112802 0.000516041 -0.572659" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0676652 0.0203504 0.001" pos="0.377069 -0.491633 0.836821" quat="0.907312 -0.247047 0.0145285 -0.339915" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0932296 0.0410985 0.001" pos="-0.205264 -0.512846 0.762951" quat="0.171754 0.0836212 0.634618 0.748844" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.106495 0.0435672 0.001" pos="-0.136104 -0.50721 0.662968" quat="0.50831 -0.39607 0.186896 -0.741498" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0902428 0.0296434 0.001" pos="-0.20327 -0.61529 0.849555" quat="0.058509 -0.103559 0.0674224 -0.990609" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.040659 0.015 0.001" pos="0.301894 -0.372563 0.856035" quat="0.990579 -0.132075 -0.0353425 -0.00776713" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0598355 0.0250028 0.001" pos="0.307019 -0.391114 0.76371" quat="0.804903 -0.0531444 0.21889 0.548994" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0635246 0.0236039 0.001" pos="-0.0473023 -0.541663 0.782731" quat="0.644973 0.0472673 0.0729512 0.759245" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0641296 0.0215171 0.001" pos="0.320865 -0.37075 0.834865" quat="0.981315 -0.182788 -0.0172405 0.0575494" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.108218 0.043739 0.001" pos="0.084194 -0.242712 0.621731" quat="0.850872 0.0676845 -0.448795 0.26461" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0848076 0.0348919 0.001" pos="0.0590159 -0.86442 0.780849" quat="0.609256 0.444134 -0.209688 -0.622562" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0810021 0.024332 0.001" pos="-0.216047 -0.631562 0.834598" quat="0.128812 0.0382944 0.00933557 -0.990885" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.12396 0.0468146 0.001" pos="0.0599697 -0.529435 0.849131" quat="0.925334 -0.035055 -0.192893 0.32453" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0712003 0.0272941 0.001" pos="-0.00326563 -0.246044 0.465173" quat="0.619164 -0.0907068 0.428381 0.651842" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0464981 0.0174803 0.001" pos="-0.0702393 -0.630791 0.800583" quat="0.786781 0.454727 -0.276343 -0.312785" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.103216 0.0392192 0.001" pos="-0.0962668 -0.474325 0.703476" quat="0.640099 -0.42015 -0.171414 -0.619971" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0904373 -0.320696 0.3" quat="0.961947 0 0 -0.273236" material="board"/>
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
    <body name="avocado" pos="0.0195627 -0.360696 0.569202" quat="0.996509 -0.016557 0.0818242 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0198222 0.0198222 0.0273013" pos="0 0 -0.00161149" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0184034 0.0184034 0.0267935" pos="0 0 0.00211922" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0269128 0.00107249 0.00110721 0.057253" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00107249 0.00110721 0.057253 0.00428994 0.00442884 0.0875932" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00428994 0.00442884 0.0875932 0.00965237 0.00996489 0.117933" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.00881536 -0.00617064 0.525636" xyaxes="-0.995644 -0.0932345 0 -0.00518321 0.0553511 0.998454" fovy="69.4"/>
  </worldbody>
</mujoco>
