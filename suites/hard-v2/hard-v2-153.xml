<mujoco model="hard-v2-153">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.292465" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.292465 0.122887 -0.61375 0.489923" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.122887 -0.61375 0.489923 0.256023 -0.678493 0.538881" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.256023 -0.678493 0.538881 0.330799 -0.693586 0.626648" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.256023 -0.678493 0.538881 0.350908 -0.667441 0.615211" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.256023 -0.678493 0.538881 0.326526 -0.760238 0.567848" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.122887 -0.61375 0.489923 0.15927 -0.681907 0.66435" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.15927 -0.681907 0.66435 0.249516 -0.694481 0.774682" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.15927 -0.681907 0.66435 0.243897 -0.759139 0.760508" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.15927 -0.681907 0.66435 0.168133 -0.757508 0.787697" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.292465 0.0061647 -0.439652 0.530942" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.0069282" fromto="0.0061647 -0.439652 0.530942 -0.0565906 -0.412239 0.663093" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.0565906 -0.412239 0.663093 -0.0587088 -0.404101 0.767206" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="-0.0565906 -0.412239 0.663093 -0.139671 -0.372295 0.727089" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.0061647 -0.439652 0.530942 0.0223114 -0.433564 0.721705" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.0223114 -0.433564 0.721705 -0.00398256 -0.471886 0.86462" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.0223114 -0.433564 0.721705 -0.00143682 -0.373149 0.805455" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.0223114 -0.433564 0.721705 0.0636434 -0.438526 0.854375" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.0061647 -0.439652 0.530942 0.00656299 -0.320853 0.631283" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.012" fromto="0.01 -0.5 0.292465 -0.112503 -0.645174 0.487468" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="-0.112503 -0.645174 0.487468 -0.137889 -0.774967 0.607227" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.137889 -0.774967 0.607227 -0.151615 -0.881376 0.666508" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.137889 -0.774967 0.607227 -0.138808 -0.88587 0.653264" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="-0.112503 -0.645174 0.487468 -0.231459 -0.6239 0.63671" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.231459 -0.6239 0.63671 -0.337316 -0.610797 0.680769" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="-0.231459 -0.6239 0.63671 -0.343996 -0.573209 0.700785" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.231459 -0.6239 0.63671 -0.333091 -0.604192 0.696868" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="-0.112503 -0.645174 0.487468 -0.165948 -0.714817 0.677165" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.165948 -0.714817 0.677165 -0.176925 -0.731522 0.813206" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="-0.165948 -0.714817 0.677165 -0.170292 -0.764947 0.834939" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.165948 -0.714817 0.677165 -0.187556 -0.789985 0.782736" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.003" fromto="0.0177753 -0.435275 0.668115 0.0561004 -0.386328 0.663309" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0415191 0.0152315 0.001" pos="0.0409434 -0.454727 0.894313" quat="0.94321 -0.0882899 -0.291007 0.133695" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0637949 0.0277425 0.001" pos="-0.106423 -0.778692 0.729618" quat="0.913049 -0.301343 -0.0240643 -0.27378" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.104556 0.0359272 0.001" pos="0.0989438 -0.804935 0.682432" quat="0.483706 0.0469608 0.0909856 -0.869221" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0437235 0.015 0.001" pos="0.374221 -0.713356 0.594448" quat="0.650578 -0.628722 0.353293 -0.237993" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0808364 0.0336692 0.001" pos="0.290021 -0.629187 0.71911" quat="0.935747 0.000267799 0.0952792 0.339557" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0674942 0.0295934 0.001" pos="-0.109585 -0.689743 0.822041" quat="0.927474 0.191974 -0.146904 0.285231" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0971417 0.0339006 0.001" pos="-0.187871 -0.874153 0.766234" quat="0.242255 -0.523069 -0.320019 -0.751864" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0681472 0.0251113 0.001" pos="0.244811 -0.830324 0.723172" quat="0.709656 0.204836 0.0583636 -0.671583" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.049756 0.0204425 0.001" pos="-0.190541 -0.361889 0.68841" quat="0.126234 -0.301844 0.125224 0.936629" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0494124 0.0155237 0.001" pos="-0.146543 -0.879761 0.707647" quat="0.36007 -0.555917 -0.265972 -0.700403" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0513447 0.0184845 0.001" pos="-0.141292 -0.76337 0.814161" quat="0.863126 0.27757 -0.348838 0.237237" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0496977 0.0167534 0.001" pos="-0.058217 -0.391814 0.783948" quat="0.00905693 0.0425052 -0.0569944 0.997428" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.111065 0.0459623 0.001" pos="-0.0883222 -0.282403 0.651048" quat="0.6027 0.264098 0.426429 0.620616" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0842836 0.0274932 0.001" pos="-0.204182 -0.943728 0.605981" quat="0.383261 0.15453 0.270759 -0.869437" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0546965 0.0238194 0.001" pos="-0.393315 -0.61849 0.693666" quat="0.324174 -0.0341898 0.185205 -0.92706" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0487772 0.0218603 0.001" pos="-0.381423 -0.631954 0.665872" quat="0.169936 0.303657 -0.204774 -0.914867" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0959024 0.0299724 0.001" pos="0.351477 -0.564173 0.634936" quat="0.664489 -0.359729 -0.465883 0.460437" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.124654 0.0491832 0.001" pos="-0.166795 -0.452779 0.830401" quat="0.58626 -0.147845 -0.530034 -0.594563" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0555108 0.0171715 0.001" pos="-0.145965 -0.793723 0.825215" quat="0.804973 0.267513 -0.25925 -0.461784" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.056227 0.0249991 0.001" pos="0.0153073 -0.329887 0.535016" quat="0.736569 0.143016 0.460905 0.473898" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.040611 0.0182099 0.001" pos="0.368685 -0.716576 0.634247" quat="0.77832 -0.23248 -0.0462425 -0.581405" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.083222 0.0353536 0.001" pos="0.0731492 -0.53379 0.86352" quat="0.70663 0.253331 -0.338039 -0.56765" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0953018 0.0400089 0.001" pos="-0.362981 -0.701011 0.703927" quat="0.48175 -0.0976683 -0.0410546 -0.86988" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.115311 0.0364117 0.001" pos="0.338756 -0.659514 0.692803" quat="0.934949 -0.275195 0.145399 0.170288" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.102552 0.0370497 0.001" pos="-0.247776 -0.681265 0.841554" quat="0.223775 0.33886 0.290001 0.866602" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.11276 0.0345588 0.001" pos="0.385859 -0.778554 0.6677" quat="0.695792 0.390714 -0.491268 -0.349101" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0722923 0.0228575 0.001" pos="0.0866016 -0.773079 0.814718" quat="0.0688508 -0.168098 0.131417 -0.974542" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0442114 0.016927 0.001" pos="0.213181 -0.795035 0.796201" quat="0.251729 -0.42101 0.215038 -0.844477" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.112452 0.0403861 0.001" pos="-0.156212 -0.877167 0.788104" quat="0.415873 -0.551308 -0.408714 -0.596709" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0776081 0.0254482 0.001" pos="0.384115 -0.768313 0.499702" quat="0.902802 -0.167064 0.395952 -0.0161548" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0951084 0.038228 0.001" pos="-0.282429 -0.750396 0.810234" quat="0.0909355 -0.0771313 0.0761007 -0.989945" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.090319 0.032608 0.001" pos="0.283266 -0.650578 0.667511" quat="0.968585 0.0395791 0.179355 0.167654" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.109994 0.0349018 0.001" pos="0.00377435 -0.453906 0.890482" quat="0.690594 -0.139182 -0.520695 -0.48227" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.115729 0.0496615 0.001" pos="-0.13273 -0.912499 0.780712" quat="0.511241 -0.511723 -0.375288 -0.579596" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.106957 0.0337888 0.001" pos="-0.0640289 -0.759676 0.849747" quat="0.867178 -0.45919 -0.0798799 -0.175402" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.123612 0.0444797 0.001" pos="-0.109291 -0.652806 0.871959" quat="0.805919 -0.258438 -0.433708 0.309195" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0697367 0.0231639 0.001" pos="-0.127188 -0.812844 0.750759" quat="0.818659 0.265837 -0.149017 -0.486746" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.112019 0.041891 0.001" pos="0.365091 -0.810192 0.60611" quat="0.816892 -0.0883923 0.101975 -0.560781" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.114194 0.05 0.001" pos="-0.444086 -0.627928 0.646534" quat="0.17966 0.227974 -0.125183 -0.948725" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.047564 0.0182823 0.001" pos="0.297642 -0.771186 0.512871" quat="0.666886 0.253892 0.263874 -0.648978" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.115557 0.0434228 0.001" pos="-0.265041 -0.641581 0.831727" quat="0.387981 -0.0805216 -0.516807 0.758879" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0852759 0.0351915 0.001" pos="-0.15538 -0.879714 0.763094" quat="-0.314932 -0.614837 0.358744 -0.627771" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.111599 0.0372709 0.001" pos="0.0987086 -0.550625 0.808055" quat="0.835089 -0.112583 0.0165718 -0.538216" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.119169 0.0432864 0.001" pos="0.344072 -0.812542 0.688992" quat="0.882573 0.307211 0.199335 -0.294877" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0694425 0.02503 0.001" pos="0.249815 -0.761038 0.80882" quat="0.991791 0.00166148 -0.126144 -0.020864" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.102796 0.0311485 0.001" pos="0.168599 -0.838797 0.701961" quat="0.706829 0.133636 0.0793895 -0.690095" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0549173 0.0177246 0.001" pos="-0.118781 -0.766198 0.820582" quat="0.945958 -0.12262 -0.0966724 -0.284221" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0509634 0.0163873 0.001" pos="-0.301898 -0.543941 0.637989" quat="0.549984 0.236793 0.611418 0.517315" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0505614 0.0201151 0.001" pos="-0.0819739 -0.866788 0.623793" quat="0.942916 -0.202717 0.116444 -0.237184" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.092138 0.036148 0.001" pos="0.191509 -0.740626 0.843678" quat="0.48388 -0.232197 -0.48139 -0.692971" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0797737 0.0307181 0.001" pos="-0.256231 -0.685694 0.78722" quat="0.245795 0.0299926 -0.355255 0.901376" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0634849 0.0192274 0.001" pos="0.0472899 -0.26499 0.595977" quat="0.86371 0.116248 0.298036 0.389444" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.10091 0.030345 0.001" pos="-0.0632971 -0.729252 0.832129" quat="0.976864 0.0437546 -0.182592 0.102386" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0447801 0.0178975 0.001" pos="-0.0627818 -0.34673 0.757897" quat="0.668726 0.124621 0.0171577 0.732789" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0507222 0.0204133 0.001" pos="-0.186062 -0.743781 0.822923" quat="0.689492 0.111217 -0.533722 0.476836" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.106571 0.0324232 0.001" pos="-0.218613 -0.914195 0.578923" quat="0.431065 0.131815 0.374979 -0.810061" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0435676 0.015 0.001" pos="-0.372252 -0.581469 0.659717" quat="0.260698 -0.312586 0.133077 0.903669" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0538941 0.0230599 0.001" pos="-0.389379 -0.59904 0.661345" quat="0.148347 0.254705 -0.0316915 -0.955047" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.115238 0.0474673 0.001" pos="-0.0521741 -0.447592 0.896121" quat="0.489675 -0.243585 -0.38493 -0.743447" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0731043 0.0318977 0.001" pos="-0.0837867 -0.370743 0.78659" quat="0.0730478 -0.0362477 -0.266495 0.96038" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.106182 0.0440801 0.001" pos="-0.13518 -0.839022 0.781066" quat="0.703767 -0.400167 0.205016 -0.550042" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0698066 0.0267061 0.001" pos="-0.20005 -0.40914 0.688067" quat="0.237583 0.0922191 0.364311 -0.895727" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0677632 0.025031 0.001" pos="-0.248715 -0.771705 0.822223" quat="0.257398 0.00631463 -0.234635 -0.937365" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0441048 0.0176248 0.001" pos="0.0306322 -0.428233 0.876374" quat="0.869693 0.0496332 -0.304818 0.385041" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0475203 0.0179787 0.001" pos="0.17371 -0.718793 0.83647" quat="0.698681 0.237586 -0.365334 0.567387" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0986249 0.0333815 0.001" pos="-0.0348654 -0.492007 0.856032" quat="0.0810665 -0.367738 0.491428 -0.7853" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.073458 0.0252206 0.001" pos="-0.0523229 -0.488852 0.778852" quat="0.729371 -0.0462215 -0.181789 -0.657901" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0886005 0.0337137 0.001" pos="0.0833679 -0.256598 0.604725" quat="0.92725 0.104337 0.173666 0.3149" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0912183 0.0291313 0.001" pos="-0.196537 -0.835337 0.824169" quat="0.55378 0.317824 -0.451074 -0.623577" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0401467 0.0174211 0.001" pos="0.392516 -0.697322 0.594788" quat="0.932908 0.0832382 0.171217 -0.305678" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.110753 0.0366446 0.001" pos="-0.412591 -0.667665 0.701678" quat="0.361377 -0.0161132 -0.120506 -0.924459" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0435035 0.0166733 0.001" pos="0.290416 -0.693213 0.735495" quat="0.948991 0.236024 0.201851 -0.054448" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0926899 0.0380413 0.001" pos="0.277381 -0.703778 0.845878" quat="0.779349 0.227157 -0.386001 0.438199" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.117365 0.05 0.001" pos="-0.141915 -0.6375 0.84274" quat="0.761753 0.141482 -0.260978 0.575852" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.109919 0.0409882 0.001" pos="-0.0324495 -0.901352 0.689502" quat="0.956537 0.0988715 -0.219488 -0.164577" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0871656 0.0271778 0.001" pos="-0.270696 -0.770223 0.825335" quat="0.194938 -0.05553 -0.0256571 -0.978906" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.11121 0.0401385 0.001" pos="-0.0645801 -0.403482 0.834183" quat="-0.013757 0.321194 0.426835 0.845256" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0526832 0.0231903 0.001" pos="-0.0977444 -0.909489 0.647642" quat="0.910195 0.237877 0.0032179 -0.339042" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0689358 0.025522 0.001" pos="-0.0129417 -0.263113 0.577899" quat="0.558744 -0.268021 0.0969805 0.778823" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.117132 0.05 0.001" pos="-0.0614774 -0.929773 0.596498" quat="0.888782 -0.175908 0.26515 -0.329878" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0839384 0.0303948 0.001" pos="0.409904 -0.688277 0.544144" quat="0.952107 -0.0776471 0.286533 -0.0732292" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0822888 0.0320046 0.001" pos="0.0201401 -0.342431 0.725172" quat="0.668629 -0.350304 -0.498062 -0.426798" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0539687 0.0174765 0.001" pos="-0.0934891 -0.909929 0.690232" quat="0.88597 0.369389 -0.248366 -0.130088" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0405131 0.0175193 0.001" pos="-0.0219937 -0.425819 0.889823" quat="0.580924 -0.0174172 -0.411794 0.70189" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0574832 0.0212499 0.001" pos="0.011444 -0.409161 0.765227" quat="0.838712 0.52675 -0.12783 0.0525021" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0504424 0.0224551 0.001" pos="0.340978 -0.727967 0.579607" quat="0.776691 -0.405193 0.218852 -0.429738" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0426864 0.015 0.001" pos="-0.174691 -0.717347 0.867228" quat="0.654594 0.182696 -0.233454 0.695434" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0661888 0.0211463 0.001" pos="0.0116521 -0.30042 0.775568" quat="0.751589 0.0818649 0.267625 0.597319" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0604005 0.0270221 0.001" pos="-0.117347 -0.771803 0.728603" quat="0.858682 -0.322125 0.0235106 -0.39793" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0894812 0.0298575 0.001" pos="0.383165 -0.568467 0.616842" quat="0.726109 0.362177 0.248609 0.528948" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.122845 0.0463453 0.001" pos="0.303586 -0.707131 0.724412" quat="0.420832 -0.501694 -0.313293 -0.687787" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0875801 0.0336776 0.001" pos="-0.396407 -0.634798 0.763892" quat="0.274878 -0.411069 0.158885 -0.854529" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0798404 0.034393 0.001" pos="0.250714 -0.779462 0.752926" quat="0.955204 -0.188215 0.0539047 -0.221934" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.116144 0.0468962 0.001" pos="-0.275306 -0.733017 0.861813" quat="0.327147 0.241694 -0.278874 0.869936" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.119984 0.0471594 0.001" pos="-0.261442 -0.832651 0.807684" quat="0.425635 0.0203736 -0.150653 -0.892033" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.111512 0.0442556 0.001" pos="-0.176427 -0.483505 0.695246" quat="0.318381 0.163226 -0.542802 -0.75984" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0729644 0.0311029 0.001" pos="-0.0459283 -0.330162 0.701253" quat="0.282241 -0.349246 -0.465069 -0.76294" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0625469 0.0208033 0.001" pos="-0.32143 -0.570861 0.611843" quat="0.411688 -0.23958 0.201792 0.8558" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.115866 0.0448741 0.001" pos="0.236573 -0.665738 0.833794" quat="0.871679 0.113696 -0.338054 0.336107" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0492845 0.0199976 0.001" pos="0.210204 -0.728134 0.804335" quat="0.5044 -0.229204 -0.398267 -0.731047" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0902739 0.0282209 0.001" pos="-0.0676194 -0.92969 0.641879" quat="0.8765 -0.347813 0.193164 -0.271038" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.055985 0.0202724 0.001" pos="-0.307788 -0.542949 0.68527" quat="0.63129 -0.0809646 -0.221461 0.738832" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.100081 0.0340143 0.001" pos="-0.0334155 -0.361134 0.856129" quat="0.514209 0.244646 -0.0435863 0.820876" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0645227 0.025573 0.001" pos="-0.0534236 -0.284574 0.601842" quat="0.287139 -0.201609 -0.223447 0.909382" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0824345 0.0287404 0.001" pos="0.0504171 -0.260933 0.574221" quat="0.844053 -0.11346 0.206363 0.481784" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0682814 0.028698 0.001" pos="-0.203993 -0.928695 0.626146" quat="0.246382 0.218754 -0.18001 -0.926844" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0777238 0.0249987 0.001" pos="-0.00833597 -0.290597 0.766896" quat="0.384444 -0.554868 -0.409878 0.613453" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0839293 0.0278245 0.001" pos="-0.199386 -0.735712 0.864599" quat="0.478113 0.460018 -0.162731 0.730281" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0954995 0.0348189 0.001" pos="-0.320952 -0.508653 0.615431" quat="0.511912 -0.280129 0.0168243 0.811906" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.10165 0.0447308 0.001" pos="-0.0342153 -0.460587 0.909518" quat="0.157694 -0.258563 -0.197694 -0.932306" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.113034 0.03796 0.001" pos="0.31716 -0.586014 0.78187" quat="0.873297 -0.0389847 -0.0536903 0.482649" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0945578 0.04176 0.001" pos="-0.194697 -0.367392 0.63791" quat="0.19827 -0.26616 0.325019 0.885557" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0713223 0.0303514 0.001" pos="-0.0870526 -0.484164 0.856614" quat="0.0877002 -0.0120556 -0.0161151 -0.995944" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0950587 0.0336334 0.001" pos="-0.110602 -0.652725 0.843766" quat="0.892072 -0.0280088 -0.233485 0.385887" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0799733 0.0288652 0.001" pos="-0.235602 -0.852065 0.734944" quat="0.477736 0.0445376 0.276803 -0.832565" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.10535 0.0462728 0.001" pos="0.323279 -0.805538 0.602824" quat="0.761522 0.103834 -0.142993 -0.623584" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0490435 0.0187632 0.001" pos="0.286603 -0.721424 0.654629" quat="0.514293 -0.179891 -0.517947 -0.659449" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.104533 0.0410918 0.001" pos="-0.0709077 -0.330416 0.72181" quat="0.0530985 -0.416083 -0.0196864 -0.907561" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.101192 0.0309247 0.001" pos="-0.171575 -0.84673 0.827319" quat="0.722802 0.0241232 -0.106794 -0.682327" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.101545 0.0372959 0.001" pos="0.197732 -0.656137 0.867768" quat="0.211347 0.508693 -0.0301538 0.834059" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.11481 0.0434722 0.001" pos="0.261157 -0.637099 0.781243" quat="0.87527 0.0561821 -0.332214 0.346959" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.117104 0.0418235 0.001" pos="-0.305092 -0.537787 0.792951" quat="0.710708 0.0670127 -0.551232 0.43191" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0886107 0.0349211 0.001" pos="-0.197752 -0.94874 0.595748" quat="0.387765 0.255322 0.139937 -0.874566" material="leaf"/>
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
    <body name="avocado" pos="0.0477788 -0.369675 0.58389" quat="0.999625 -0.0111043 -0.0250334 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0193771 0.0193771 0.0235806" pos="0 0 -0.00442596" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0154445 0.0154445 0.0221861" pos="0 0 0.00582044" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0260065 0.00136408 -0.00204526 0.0435089" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00136408 -0.00204526 0.0435089 0.0054563 -0.00818104 0.0610112" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.0054563 -0.00818104 0.0610112 0.0122767 -0.0184073 0.0785135" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0595709 -0.0325392 0.540093" xyaxes="-0.997216 0.0745656 0 0.00966919 0.129312 0.991557" fovy="69.4"/>
  </worldbody>
</mujoco>
