<mujoco model="hard-v1-190">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.271597" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.271597 -0.0694419 -0.587242 0.453447" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0694419 -0.587242 0.453447 -0.0897945 -0.587682 0.594624" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0897945 -0.587682 0.594624 -0.104212 -0.622943 0.688428" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0897945 -0.587682 0.594624 -0.144952 -0.56889 0.687288" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.0897945 -0.587682 0.594624 -0.0836533 -0.609637 0.678795" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.0694419 -0.587242 0.453447 -0.163502 -0.575886 0.560695" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.163502 -0.575886 0.560695 -0.256914 -0.604166 0.604237" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="-0.163502 -0.575886 0.560695 -0.241607 -0.586708 0.616273" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.271597 0.122886 -0.64014 0.508213" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.122886 -0.64014 0.508213 0.274554 -0.627976 0.65695" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.274554 -0.627976 0.65695 0.361389 -0.555593 0.732392" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.274554 -0.627976 0.65695 0.397879 -0.665437 0.718084" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.274554 -0.627976 0.65695 0.352933 -0.573623 0.796518" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.122886 -0.64014 0.508213 0.142047 -0.705296 0.713843" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.142047 -0.705296 0.713843 0.207214 -0.693241 0.858403" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.142047 -0.705296 0.713843 0.186964 -0.792133 0.838484" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.142047 -0.705296 0.713843 0.104882 -0.71051 0.872088" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.122886 -0.64014 0.508213 0.214703 -0.662823 0.694764" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.214703 -0.662823 0.694764 0.30689 -0.704796 0.793411" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.214703 -0.662823 0.694764 0.314156 -0.730826 0.794661" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.271597 -0.0251613 -0.424199 0.47083" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="-0.0251613 -0.424199 0.47083 -0.0846936 -0.39626 0.595667" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.0846936 -0.39626 0.595667 -0.153677 -0.346283 0.667176" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.0846936 -0.39626 0.595667 -0.165685 -0.371824 0.665707" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="-0.0251613 -0.424199 0.47083 -0.104963 -0.360031 0.600091" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.104963 -0.360031 0.600091 -0.134368 -0.342247 0.69426" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.104963 -0.360031 0.600091 -0.125758 -0.308359 0.634947" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.104963 -0.360031 0.600091 -0.123831 -0.349013 0.728628" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.0251613 -0.424199 0.47083 -0.00839138 -0.382356 0.600353" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.00839138 -0.382356 0.600353 -0.00742053 -0.390572 0.702849" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.00839138 -0.382356 0.600353 0.0207678 -0.36096 0.684951" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.00839138 -0.382356 0.600353 0.0272598 -0.373679 0.689214" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.003" fromto="0.0247124 -0.374299 0.682864 0.0169908 -0.386827 0.687185" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0480254 0.0190659 0.001" pos="-0.23405 -0.596039 0.539353" quat="0.255597 0.23911 0.360957 -0.864411" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0754556 0.0268457 0.001" pos="-0.216762 -0.441938 0.659648" quat="0.406305 0.0318499 -0.0985047 -0.907854" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0814703 0.0351276 0.001" pos="0.0399834 -0.310819 0.716097" quat="0.73145 0.459882 0.0984284 0.493762" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0450936 0.015 0.001" pos="0.328683 -0.511073 0.725467" quat="0.53725 -0.255103 -0.421342 0.684657" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0586387 0.0227661 0.001" pos="0.304551 -0.799002 0.778034" quat="0.580472 0.381302 -0.313275 -0.647704" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0598582 0.0245645 0.001" pos="-0.170882 -0.55078 0.600392" quat="0.260916 -0.054975 0.392575 0.880219" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.116527 0.0387749 0.001" pos="-0.199782 -0.682969 0.704328" quat="0.471335 -0.19601 0.106939 -0.853222" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.120899 0.0428768 0.001" pos="0.313006 -0.760371 0.83145" quat="0.992389 0.0916729 -0.0504324 0.0649292" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0477027 0.016094 0.001" pos="0.268127 -0.559699 0.702543" quat="0.554995 -0.0328877 -0.253935 0.791464" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0844562 0.0324826 0.001" pos="0.392332 -0.743295 0.738394" quat="0.960987 0.00938619 0.261533 -0.0895315" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0789732 0.0327195 0.001" pos="0.281652 -0.790257 0.803565" quat="0.649365 -0.0244217 -0.148357 -0.745466" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.123048 0.05 0.001" pos="0.485018 -0.558409 0.759376" quat="0.988907 -0.0215095 0.134758 0.0586556" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.105733 0.0345161 0.001" pos="-0.182423 -0.675377 0.730103" quat="0.583355 0.067214 -0.385929 -0.711504" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.114427 0.0397894 0.001" pos="-0.171492 -0.449224 0.721144" quat="0.316124 -0.447704 0.0893649 -0.831649" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0401108 0.0178054 0.001" pos="0.358425 -0.601623 0.693976" quat="0.899557 -0.0221418 -0.134979 0.414835" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0444308 0.015 0.001" pos="0.237904 -0.683671 0.789852" quat="0.967491 -0.200222 0.0676886 0.138892" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0945176 0.0304186 0.001" pos="0.337083 -0.534702 0.837115" quat="0.0841295 0.618027 0.0481218 0.78016" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0686362 0.0247011 0.001" pos="-0.269819 -0.512739 0.618706" quat="0.496535 -0.103686 -0.303819 0.806472" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0850777 0.0352427 0.001" pos="-0.0538999 -0.307344 0.727616" quat="0.491358 0.1634 -0.0426145 0.854431" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.117035 0.0458462 0.001" pos="0.396772 -0.789897 0.721551" quat="0.739802 0.141626 -0.186447 -0.630771" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0781194 0.0288619 0.001" pos="0.380502 -0.47653 0.68706" quat="0.748208 -0.20691 0.156453 0.610651" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.118866 0.0419147 0.001" pos="0.0355945 -0.602607 0.84969" quat="0.452263 -0.0281647 -0.206738 0.867135" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.114533 0.0363027 0.001" pos="0.0697885 -0.766032 0.867336" quat="-0.0125423 -0.35425 0.173522 -0.918825" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.108002 0.0481055 0.001" pos="-0.0652339 -0.285412 0.723575" quat="0.401309 0.0270086 -0.418657 0.814216" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0963917 0.0416721 0.001" pos="0.322261 -0.454575 0.74816" quat="0.579982 0.0558032 -0.0667599 0.809969" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.124479 0.0428973 0.001" pos="0.0500586 -0.59071 0.678205" quat="0.993548 0.00515047 -0.105759 0.0406407" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.118164 0.0471882 0.001" pos="0.127964 -0.460703 0.69348" quat="0.897609 0.269106 -0.11651 -0.329098" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0787164 0.0318994 0.001" pos="0.34552 -0.808985 0.753547" quat="0.816825 0.0114675 0.261323 -0.514175" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0530636 0.0167986 0.001" pos="0.400656 -0.605635 0.684509" quat="0.916616 -0.150622 0.0231398 0.369584" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0991654 0.035024 0.001" pos="-0.0549918 -0.4323 0.750953" quat="0.876566 0.132064 -0.287985 -0.362293" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0612641 0.0262116 0.001" pos="0.0539885 -0.424881 0.702963" quat="0.816375 -0.264746 -0.04552 -0.511243" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.074634 0.0274175 0.001" pos="0.181382 -0.685414 0.906685" quat="0.956419 -0.0244312 -0.256081 0.138159" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.079895 0.0241775 0.001" pos="-0.0629559 -0.410648 0.766388" quat="0.904916 -0.0262268 -0.218238 -0.364433" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0983023 0.0377481 0.001" pos="0.314927 -0.619135 0.856561" quat="0.700119 0.32532 -0.212162 0.599156" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0549863 0.0246057 0.001" pos="-0.0238823 -0.389502 0.734293" quat="0.0910157 -0.355449 0.0807355 -0.926744" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.117439 0.0440155 0.001" pos="-0.179406 -0.469066 0.608083" quat="0.460905 -0.174299 -0.139357 0.858933" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.121713 0.044498 0.001" pos="-0.257465 -0.701716 0.560391" quat="0.460213 0.272782 -0.271096 -0.800188" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0938864 0.0409353 0.001" pos="0.307692 -0.818829 0.740403" quat="0.75279 -0.0549325 0.242808 -0.609372" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.11688 0.0369994 0.001" pos="0.112815 -0.288141 0.633601" quat="0.853668 -0.399007 -0.0584558 0.329585" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.095018 0.0331237 0.001" pos="0.101798 -0.447358 0.670028" quat="0.91388 0.21121 -0.0936582 -0.333829" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0496227 0.0165779 0.001" pos="-0.0694169 -0.399974 0.718474" quat="0.0788108 -0.118784 -0.0436839 -0.988823" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.119621 0.05 0.001" pos="-0.091501 -0.469638 0.778901" quat="0.77154 -0.15749 -0.118537 -0.604874" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.12155 0.0367995 0.001" pos="-0.167683 -0.241482 0.590616" quat="0.51254 0.329721 0.666669 0.429116" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.104163 0.0465452 0.001" pos="0.0788857 -0.819426 0.853418" quat="0.204267 -0.23781 0.0904717 -0.945271" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.10813 0.0416341 0.001" pos="0.0509578 -0.602052 0.894227" quat="0.510677 -0.142262 -0.386314 0.754806" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0852018 0.0271583 0.001" pos="0.323953 -0.626131 0.876789" quat="0.559504 -0.205776 -0.478894 -0.644416" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.08767 0.0357282 0.001" pos="0.111812 -0.759666 0.887336" quat="0.196751 0.385826 -0.293225 0.852318" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0651971 0.0209009 0.001" pos="0.0717866 -0.775112 0.829896" quat="0.443344 -0.157939 0.205916 -0.857963" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.105702 0.0366948 0.001" pos="0.120342 -0.661791 0.936076" quat="0.157105 0.339789 -0.0448348 0.926203" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.046209 0.015 0.001" pos="0.379022 -0.578013 0.786548" quat="0.802479 -0.00809235 -0.548922 -0.233764" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.102795 0.0342836 0.001" pos="0.428163 -0.53663 0.644059" quat="0.906346 -0.220094 0.273779 0.23482" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.110999 0.0415943 0.001" pos="-0.231695 -0.325901 0.643761" quat="0.123976 0.0406455 0.0224625 0.991198" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0777706 0.0342401 0.001" pos="0.462465 -0.668744 0.652296" quat="0.8974 0.224492 0.362593 -0.11315" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.112372 0.0440134 0.001" pos="0.364576 -0.47214 0.644744" quat="0.763451 -0.185821 0.187875 0.589335" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.104194 0.0314087 0.001" pos="-0.253343 -0.554601 0.644673" quat="0.083788 -0.141419 0.112667 0.979942" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0661303 0.0219475 0.001" pos="0.273116 -0.776439 0.726458" quat="0.734914 -0.0379039 0.202798 -0.646017" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.108776 0.0455174 0.001" pos="-0.0989071 -0.332073 0.745486" quat="0.793804 -0.0834695 -0.57077 0.192691" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0999965 0.0400717 0.001" pos="-0.19835 -0.25086 0.675764" quat="0.452418 0.0687455 0.220862 0.861285" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0893847 0.0392743 0.001" pos="-0.0688603 -0.360077 0.713991" quat="0.0792795 0.331158 0.0278749 0.939826" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.113198 0.05 0.001" pos="-0.274932 -0.603198 0.728129" quat="-0.451899 -0.454604 0.543246 -0.542223" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.106789 0.0430567 0.001" pos="-0.231544 -0.281321 0.599893" quat="0.402177 -0.133237 0.418595 0.803293" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0733564 0.0225788 0.001" pos="0.0346883 -0.316822 0.715635" quat="0.807489 -0.295022 -0.333851 0.386609" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0438235 0.018108 0.001" pos="-0.0320422 -0.382802 0.693319" quat="0.0361553 -0.369211 0.243164 -0.896241" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0570548 0.0216848 0.001" pos="-0.200383 -0.430782 0.688178" quat="0.507828 -0.0260976 -0.266083 -0.81892" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.117424 0.041753 0.001" pos="0.119641 -0.586029 0.914779" quat="0.73707 0.111608 -0.119399 0.655755" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.104006 0.0323423 0.001" pos="0.353116 -0.453089 0.682151" quat="0.656621 -0.285137 -0.043614 0.696881" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.103842 0.0435519 0.001" pos="0.290983 -0.656671 0.900901" quat="0.474673 0.45581 -0.282575 0.697907" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.109734 0.0350163 0.001" pos="0.198824 -0.629512 0.864181" quat="0.900928 0.0718534 -0.217739 0.36845" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.101563 0.0341514 0.001" pos="-0.0793815 -0.712403 0.624428" quat="0.721301 0.119305 -0.0959503 -0.675489" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.117282 0.0427779 0.001" pos="-0.168434 -0.226992 0.731161" quat="0.498676 0.275872 0.311023 0.76058" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.101691 0.0351779 0.001" pos="0.182967 -0.902896 0.801983" quat="0.607503 0.337363 -0.134812 -0.706365" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.114278 0.0427716 0.001" pos="0.0899221 -0.86807 0.831194" quat="0.380587 -0.117353 0.10752 -0.910945" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.041754 0.0170035 0.001" pos="0.3434 -0.736878 0.765144" quat="0.877849 0.250545 0.162494 -0.374437" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.111235 0.0497041 0.001" pos="0.301741 -0.793231 0.701601" quat="0.788055 0.244669 0.0127857 -0.56475" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.118252 0.05 0.001" pos="-0.0566336 -0.740821 0.662987" quat="0.805108 0.136434 -0.0731162 -0.572574" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0988342 0.0432248 0.001" pos="0.233626 -0.799685 0.866108" quat="0.791661 0.166321 -0.260965 -0.52679" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.102513 0.0348563 0.001" pos="0.32412 -0.681485 0.900847" quat="0.611276 0.410774 -0.35019 0.57877" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0802142 0.033455 0.001" pos="-0.177609 -0.305793 0.586771" quat="0.386385 -0.27542 0.0669255 0.877708" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0400382 0.015 0.001" pos="0.31971 -0.525237 0.731354" quat="0.553769 -0.0863172 -0.39853 0.725991" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0991695 0.0367297 0.001" pos="0.0044145 -0.266571 0.721471" quat="0.620974 0.119757 -0.0788865 0.770602" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0829767 0.036991 0.001" pos="0.336022 -0.538468 0.620195" quat="0.711245 -0.4335 0.0761093 0.548102" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0577304 0.0211347 0.001" pos="0.353242 -0.675444 0.793055" quat="0.899188 0.276056 -0.013201 0.339235" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0683596 0.0232451 0.001" pos="0.231805 -0.80683 0.762593" quat="0.930237 -0.084122 0.207052 -0.291053" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0727435 0.028144 0.001" pos="-0.138415 -0.484894 0.682" quat="0.671907 0.183187 0.107688 0.709498" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.11204 0.0466573 0.001" pos="0.123981 -0.86823 0.755654" quat="0.521012 0.256663 -0.214935 -0.785158" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0489874 0.0156517 0.001" pos="0.320211 -0.668427 0.796666" quat="0.859916 0.207298 -0.190185 0.425912" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0734675 0.0252337 0.001" pos="0.280154 -0.645003 0.845009" quat="0.832868 0.467519 0.208831 0.210112" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0579076 0.0249955 0.001" pos="0.400533 -0.591106 0.738398" quat="0.993211 -0.0252969 0.113401 -0.00564625" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.110566 0.03338 0.001" pos="0.313208 -0.7005 0.797291" quat="0.992001 0.0881283 0.0871695 -0.0238721" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.120516 0.0495485 0.001" pos="0.299098 -0.622962 0.894155" quat="0.448281 0.553619 -0.0511553 0.699953" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0646031 0.0284197 0.001" pos="0.0468023 -0.713816 0.78176" quat="0.0372329 -0.0134026 0.300027 -0.95311" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.071648 0.0313659 0.001" pos="-0.0628144 -0.340483 0.743096" quat="0.810934 -0.505255 -0.255962 -0.146925" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0486815 0.0169115 0.001" pos="-0.12095 -0.284127 0.674639" quat="0.596227 0.43025 0.335572 0.588888" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0994074 0.0314924 0.001" pos="0.288717 -0.773504 0.860419" quat="0.910896 -0.162684 0.0572761 -0.374861" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0804942 0.0300879 0.001" pos="0.275721 -0.788669 0.783746" quat="0.627181 -0.245143 0.163471 -0.72099" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.120134 0.0416645 0.001" pos="-0.252983 -0.293293 0.598823" quat="0.293466 -0.301456 -0.0845674 0.903244" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0679763 0.021566 0.001" pos="-0.165532 -0.640812 0.629237" quat="0.387382 0.0258689 -0.134741 -0.911653" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.114579 0.0483412 0.001" pos="-0.234303 -0.404993 0.701891" quat="0.209164 -0.0647164 -0.0451677 -0.974691" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0668822 0.022918 0.001" pos="0.132209 -0.737979 0.861676" quat="0.157928 0.491044 0.00254044 0.856696" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0540511 0.0212262 0.001" pos="-0.208184 -0.325117 0.630447" quat="0.19492 -0.259464 0.114634 0.938906" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0477373 0.0198997 0.001" pos="0.137273 -0.823407 0.860591" quat="0.250999 -0.202431 0.0599484 -0.944684" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0732279 0.030818 0.001" pos="0.0622701 -0.782715 0.853582" quat="0.463081 0.0946145 -0.267956 -0.839526" material="leaf"/>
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
    <body name="avocado" pos="-0.00318203 -0.360609 0.581018" quat="0.999198 0.0394462 0.00686955 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0198678 0.0198678 0.0234217" pos="0 0 -0.00621437" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0145176 0.0145176 0.0214638" pos="0 0 0.00817232" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0276361 0.00207769 -0.00197298 0.0544811" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00207769 -0.00197298 0.0544811 0.00831075 -0.00789191 0.0813261" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00831075 -0.00789191 0.0813261 0.0186992 -0.0177568 0.108171" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0374377 -0.0737607 0.540885" xyaxes="-0.992945 -0.118578 0 -0.0163164 0.136629 0.990488" fovy="69.4"/>
  </worldbody>
</mujoco>
