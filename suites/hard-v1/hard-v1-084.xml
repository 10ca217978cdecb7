<mujoco model="hard-v1-084">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.317376" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.317376 -0.0377548 -0.637644 0.575123" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0377548 -0.637644 0.575123 -0.0610594 -0.634567 0.763322" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.0610594 -0.634567 0.763322 -0.127338 -0.644123 0.863013" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.0610594 -0.634567 0.763322 -0.121118 -0.670359 0.865085" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.0377548 -0.637644 0.575123 -0.177571 -0.633682 0.765043" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="-0.177571 -0.633682 0.765043 -0.222169 -0.631105 0.923639" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.177571 -0.633682 0.765043 -0.261712 -0.693355 0.885845" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.317376 0.0801517 -0.591448 0.581851" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00848528" fromto="0.0801517 -0.591448 0.581851 0.224786 -0.601337 0.726635" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.224786 -0.601337 0.726635 0.271759 -0.561567 0.840275" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.224786 -0.601337 0.726635 0.331577 -0.556611 0.798294" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.224786 -0.601337 0.726635 0.290466 -0.667455 0.849334" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.0801517 -0.591448 0.581851 0.229709 -0.613742 0.723809" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.229709 -0.613742 0.723809 0.374477 -0.657675 0.790102" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.229709 -0.613742 0.723809 0.340405 -0.569554 0.801254" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.229709 -0.613742 0.723809 0.346525 -0.624988 0.785436" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.317376 0.0811214 -0.469242 0.491207" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="0.0811214 -0.469242 0.491207 0.106194 -0.380675 0.584868" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="0.106194 -0.380675 0.584868 0.156099 -0.305806 0.61267" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.006" fromto="0.106194 -0.380675 0.584868 0.154358 -0.349587 0.66732" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="0.0811214 -0.469242 0.491207 0.103078 -0.374036 0.55419" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.103078 -0.374036 0.55419 0.144476 -0.29675 0.560475" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.103078 -0.374036 0.55419 0.084483 -0.307036 0.594271" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.103078 -0.374036 0.55419 0.0798743 -0.310742 0.602428" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.317376 -0.0178617 -0.43181 0.617793" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="-0.0178617 -0.43181 0.617793 -0.0718597 -0.305727 0.748279" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00848528" fromto="-0.0178617 -0.43181 0.617793 0.0784654 -0.337679 0.793949" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.0784654 -0.337679 0.793949 0.0898502 -0.332248 0.806702" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.0784654 -0.337679 0.793949 0.0884259 -0.334455 0.810997" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.0784654 -0.337679 0.793949 0.0814386 -0.328821 0.801887" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.012" fromto="0.01 -0.5 0.317376 -0.130062 -0.509957 0.520242" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00848528" fromto="-0.130062 -0.509957 0.520242 -0.194019 -0.575897 0.65663" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.194019 -0.575897 0.65663 -0.285662 -0.603752 0.739242" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.194019 -0.575897 0.65663 -0.19835 -0.622165 0.748628" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="-0.194019 -0.575897 0.65663 -0.22601 -0.560639 0.757145" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00848528" fromto="-0.130062 -0.509957 0.520242 -0.27796 -0.4499 0.580792" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="-0.27796 -0.4499 0.580792 -0.410704 -0.436567 0.591251" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.27796 -0.4499 0.580792 -0.401648 -0.440055 0.629983" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="-0.27796 -0.4499 0.580792 -0.353209 -0.421695 0.661154" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.003" fromto="0.00154949 -0.412841 0.653291 0.0191928 -0.351971 0.611116" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0466242 0.0158777 0.001" pos="0.117395 -0.27169 0.590704" quat="0.352129 -0.413898 -0.477992 0.690085" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.1004 0.0435612 0.001" pos="-0.435073 -0.463626 0.599734" quat="0.0441119 0.223407 -0.490306 -0.841275" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0696757 0.0221265 0.001" pos="-0.198738 -0.676858 0.835608" quat="0.0304599 0.150243 -0.128861 -0.979742" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0486108 0.021697 0.001" pos="-0.271837 -0.754604 0.871977" quat="0.624551 0.174224 -0.0375684 -0.760376" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0781221 0.0285162 0.001" pos="0.411092 -0.576182 0.739383" quat="0.905198 0.165218 0.315496 0.23191" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.103657 0.033844 0.001" pos="-0.179229 -0.724949 0.797765" quat="0.405358 -0.0228444 0.294734 -0.865041" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0670699 0.0291937 0.001" pos="0.137529 -0.25236 0.604131" quat="0.885857 -0.257898 -0.118559 0.367002" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0791263 0.0329248 0.001" pos="-0.0579947 -0.70742 0.921224" quat="0.904501 -0.0419073 -0.347314 -0.243916" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0911205 0.036402 0.001" pos="-0.0197035 -0.322199 0.628608" quat="0.0938561 -0.113136 -0.468031 -0.8714" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.11079 0.0442705 0.001" pos="0.241283 -0.344863 0.672472" quat="0.897857 -0.326274 -0.258618 -0.143232" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0755597 0.0313252 0.001" pos="-0.309649 -0.622467 0.887838" quat="0.347326 0.170424 0.0656059 0.919791" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0911421 0.0396423 0.001" pos="0.350532 -0.539214 0.826592" quat="0.670141 0.459127 -0.000755268 0.583192" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0760876 0.0242756 0.001" pos="0.413635 -0.585911 0.751503" quat="0.95399 -0.0851812 0.280578 -0.062632" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0959436 0.0331499 0.001" pos="0.0523647 -0.356851 0.686812" quat="0.311656 -0.489618 -0.280421 -0.764532" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0531097 0.0181921 0.001" pos="0.359253 -0.577725 0.742527" quat="0.705217 -0.576399 -0.0633966 0.407939" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0991077 0.0433048 0.001" pos="0.375999 -0.681576 0.780295" quat="0.976183 0.0313092 0.153665 -0.149912" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.113449 0.0414827 0.001" pos="0.384586 -0.74607 0.805173" quat="0.799181 0.0972817 -0.165472 -0.569618" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0749295 0.0310947 0.001" pos="0.394764 -0.674477 0.731589" quat="0.878979 -0.186734 0.367849 -0.239193" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.112425 0.0492738 0.001" pos="-0.421082 -0.324522 0.614383" quat="0.413758 -0.249957 -0.0829118 0.871465" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0464944 0.0153199 0.001" pos="-0.229327 -0.499526 0.763126" quat="0.687673 -0.0117769 -0.0830668 0.721156" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0598309 0.0244077 0.001" pos="-0.171125 -0.585434 0.801557" quat="0.876735 0.313153 -0.360036 -0.0603678" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0575203 0.023021 0.001" pos="0.00762608 -0.3052 0.605373" quat="0.0257568 0.0348214 0.430426 0.901586" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0615171 0.0186596 0.001" pos="0.269416 -0.723665 0.800617" quat="0.668001 0.200988 -0.0847717 -0.711472" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.06735 0.0287597 0.001" pos="-0.262392 -0.61348 0.894015" quat="0.456562 0.34128 -0.0325302 0.820987" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.116266 0.0353733 0.001" pos="-0.25782 -0.732084 0.715633" quat="0.507912 0.118162 -0.0154053 -0.853127" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.11092 0.0395151 0.001" pos="0.354887 -0.744688 0.860855" quat="0.644865 -0.330055 -0.166067 -0.669056" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.116334 0.05 0.001" pos="0.375693 -0.662882 0.832957" quat="0.800196 -0.375648 -0.0414595 -0.465678" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0953477 0.0307371 0.001" pos="-0.19746 -0.75168 0.953511" quat="0.887271 -0.0428931 -0.33361 -0.315619" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0791884 0.0263987 0.001" pos="-0.0849549 -0.752909 0.892455" quat="0.805482 -0.207784 -0.0375403 -0.553729" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0867639 0.0303625 0.001" pos="0.309762 -0.483169 0.821426" quat="0.547883 0.394367 0.195477 0.711399" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0649855 0.0212473 0.001" pos="0.358888 -0.712569 0.832923" quat="0.66833 -0.279645 -0.209563 -0.656671" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0603736 0.0250619 0.001" pos="-0.227115 -0.485739 0.765505" quat="0.627795 0.313921 0.245923 0.668468" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0854895 0.0265071 0.001" pos="-0.227636 -0.785662 0.906252" quat="0.775555 -0.260894 0.0613487 -0.571563" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0963404 0.0315706 0.001" pos="-0.430273 -0.491038 0.658467" quat="0.304008 -0.305964 -0.15742 -0.88836" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0811221 0.0360213 0.001" pos="0.44425 -0.593509 0.774165" quat="0.893807 -0.253071 -0.0120224 0.370026" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0440343 0.0197265 0.001" pos="-0.323178 -0.558405 0.743842" quat="0.386885 0.180471 0.297626 0.853914" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.106576 0.0458656 0.001" pos="-0.00764362 -0.299277 0.879167" quat="-0.0156369 0.365228 0.369264 0.854405" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0885522 0.0391482 0.001" pos="0.0502009 -0.335588 0.695699" quat="-0.262282 -0.529416 0.500631 -0.63269" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0681068 0.0206131 0.001" pos="-0.342061 -0.544292 0.733891" quat="0.383021 -0.0183536 0.00770669 0.923525" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0809961 0.0316256 0.001" pos="-0.459412 -0.47342 0.517192" quat="0.179679 0.46262 -0.0791331 -0.864544" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.122579 0.0445964 0.001" pos="0.460327 -0.69635 0.689792" quat="0.868304 0.240935 0.348125 -0.258471" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.088272 0.0313386 0.001" pos="0.239047 -0.408017 0.676197" quat="0.852716 -0.427674 0.0926749 -0.285276" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0729381 0.0300072 0.001" pos="-0.103237 -0.61672 0.932437" quat="0.714969 0.300816 -0.302582 0.553871" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0555456 0.0234929 0.001" pos="-0.161025 -0.595036 0.91762" quat="0.864662 0.326769 -0.141417 0.354376" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.072244 0.0241394 0.001" pos="-0.169113 -0.602464 0.860098" quat="0.342585 0.184331 0.202915 0.898601" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.120959 0.0466361 0.001" pos="0.375611 -0.649495 0.876414" quat="0.842339 -0.0353597 -0.363333 -0.396489" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.051645 0.020285 0.001" pos="0.158387 -0.292005 0.610462" quat="0.784389 0.306367 -0.332541 0.424604" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0828355 0.0270113 0.001" pos="-0.0398446 -0.688599 0.903516" quat="0.850607 -0.317242 -0.305366 -0.287362" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.121733 0.0437366 0.001" pos="0.424252 -0.647923 0.779587" quat="0.638282 0.693277 -0.219141 -0.252864" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.064709 0.027644 0.001" pos="0.124188 -0.295841 0.666986" quat="0.802265 -0.366524 -0.461649 -0.0943966" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0433426 0.015 0.001" pos="-0.149701 -0.715688 0.844734" quat="0.475837 0.0954995 0.123353 -0.865588" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.104903 0.0414418 0.001" pos="0.358043 -0.616482 0.910172" quat="0.621551 -0.432698 -0.344572 -0.554723" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0681329 0.0251973 0.001" pos="-0.203861 -0.554084 0.944911" quat="0.771785 -0.0797826 -0.26238 0.573706" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0466232 0.0199786 0.001" pos="0.341336 -0.598698 0.833296" quat="0.73397 0.194737 -0.505835 0.409263" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.113635 0.0477024 0.001" pos="0.102923 -0.207481 0.817346" quat="0.661187 0.352259 0.271794 0.604047" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.110067 0.0380148 0.001" pos="-0.273969 -0.611893 0.979949" quat="0.521255 0.423426 -0.129058 0.729622" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0622594 0.026172 0.001" pos="0.280318 -0.605295 0.884054" quat="0.644273 0.326945 -0.282766 0.630922" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.11393 0.0400967 0.001" pos="0.259097 -0.591616 0.940141" quat="0.557849 0.321635 -0.365214 0.67229" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0783503 0.0243731 0.001" pos="-0.242997 -0.47834 0.717885" quat="0.578062 -0.0768942 -0.117907 0.80376" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0960993 0.0302163 0.001" pos="-0.26906 -0.775198 0.814817" quat="0.575636 0.130484 0.0775099 -0.803498" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0424342 0.015 0.001" pos="-0.297836 -0.559681 0.699005" quat="0.317996 -0.0864666 0.0359131 0.943458" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0577823 0.0221918 0.001" pos="0.0172036 -0.305737 0.582639" quat="0.104416 -0.0234689 -0.00213097 0.994254" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0828469 0.0308916 0.001" pos="-0.321173 -0.556591 0.742775" quat="0.0362943 -0.0269788 0.306246 0.950878" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0727037 0.0317936 0.001" pos="0.129415 -0.251871 0.569467" quat="0.868574 -0.0333684 0.133677 0.47602" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.10394 0.0461462 0.001" pos="0.150032 -0.231301 0.525183" quat="0.70836 -0.0203168 0.482657 0.514642" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0750939 0.0272997 0.001" pos="0.357539 -0.721022 0.836981" quat="0.667566 -0.281923 -0.191938 -0.661842" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0484068 0.0181048 0.001" pos="-0.291941 -0.643326 0.90033" quat="0.352433 0.286449 0.162371 0.875999" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0927734 0.0349954 0.001" pos="0.269308 -0.457799 0.822613" quat="0.712838 0.0335568 0.0776966 0.696203" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0445292 0.015 0.001" pos="-0.248014 -0.607651 0.822556" quat="0.213409 0.0328673 0.188444 0.958053" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0433189 0.015 0.001" pos="-0.272556 -0.640365 0.685083" quat="0.522641 -0.0343676 0.35628 -0.773776" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0686129 0.0260898 0.001" pos="0.354878 -0.563413 0.830846" quat="0.799168 -0.010477 -0.404258 0.444742" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0750591 0.0288794 0.001" pos="0.114174 -0.233321 0.589921" quat="0.524399 -0.134474 -0.00220824 0.840784" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0572981 0.0226994 0.001" pos="0.135667 -0.286676 0.774282" quat="0.902165 -0.0543929 0.226636 0.363009" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.088133 0.0305274 0.001" pos="0.191588 -0.520358 0.885459" quat="0.13382 0.329288 0.283347 0.890717" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0710104 0.0300396 0.001" pos="0.34379 -0.606742 0.853256" quat="0.924438 0.25328 -0.148329 -0.243437" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0481456 0.0163367 0.001" pos="-0.259049 -0.612025 0.758368" quat="0.448556 -0.0844974 -0.0649276 -0.887379" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.042669 0.0181548 0.001" pos="0.126561 -0.374328 0.809709" quat="0.839481 0.384741 -0.220857 -0.313797" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.116187 0.0482473 0.001" pos="0.0886226 -0.257773 0.478453" quat="0.64141 -0.229645 0.271264 0.679906" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.124893 0.0461586 0.001" pos="-0.0936832 -0.231321 0.636335" quat="0.547844 -0.246597 0.104252 0.792584" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0952891 0.0286016 0.001" pos="0.131718 -0.419171 0.746986" quat="0.476006 -0.429734 -0.125287 -0.757001" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.112676 0.0372869 0.001" pos="-0.14025 -0.789004 0.833468" quat="0.611579 0.139613 -0.0621847 -0.776281" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.076928 0.0307932 0.001" pos="-0.21813 -0.687822 0.966596" quat="0.834564 0.201365 -0.489098 0.15407" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0405686 0.015 0.001" pos="-0.146011 -0.622443 0.799835" quat="0.171624 -0.119035 0.111266 0.971594" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.100977 0.0343511 0.001" pos="-0.25633 -0.521863 0.941991" quat="0.565207 0.181656 0.114346 0.796534" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.112375 0.0430862 0.001" pos="0.0825443 -0.226904 0.568648" quat="0.545646 -0.0239343 0.192069 0.815357" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0722705 0.026255 0.001" pos="-0.450686 -0.489904 0.53935" quat="0.356537 0.321819 0.0340166 -0.876446" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0683601 0.0281566 0.001" pos="0.352764 -0.66204 0.859848" quat="0.39405 -0.618181 -0.0716214 -0.676349" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0529922 0.0180677 0.001" pos="0.289896 -0.624497 0.843555" quat="0.712563 -0.454854 0.0306806 -0.53331" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0653202 0.0271494 0.001" pos="0.365097 -0.508834 0.759619" quat="0.767633 -0.337856 0.0538181 0.541937" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.118964 0.05 0.001" pos="0.0999082 -0.187485 0.584578" quat="0.538411 0.0197332 0.224501 0.811987" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0728537 0.0221707 0.001" pos="0.143807 -0.297847 0.651254" quat="0.813495 0.415838 -0.253721 0.317697" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.109163 0.0400291 0.001" pos="0.118328 -0.445487 0.855296" quat="0.692649 -0.383463 0.0630519 -0.607633" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0602766 0.0188641 0.001" pos="0.227946 -0.504846 0.863291" quat="0.376865 0.25877 0.190814 0.868678" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0695144 0.02933 0.001" pos="0.346234 -0.56147 0.806271" quat="0.951503 0.294568 0.0865154 0.0196666" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.112745 0.0402202 0.001" pos="-0.456323 -0.451705 0.59957" quat="0.158988 0.150882 0.31479 -0.923507" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.056714 0.0216967 0.001" pos="-0.237777 -0.503294 0.702128" quat="0.543838 0.0436048 0.0772229 0.834491" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0791847 0.0260111 0.001" pos="-0.17533 -0.72201 0.847262" quat="0.473547 0.0667031 0.000373111 -0.878239" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.110155 0.0385962 0.001" pos="0.00881218 -0.330891 0.907499" quat="-0.0711951 0.42056 0.183773 0.885601" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0444411 0.0164852 0.001" pos="-0.246245 -0.591019 0.752995" quat="0.147436 0.257402 0.0945646 0.950297" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.1199 0.0411919 0.001" pos="0.425971 -0.594374 0.897523" quat="0.682095 0.474979 -0.231792 0.505385" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0844915 0.0309115 0.001" pos="0.000804967 -0.308485 0.648071" quat="-0.162795 -0.230151 0.57495 -0.768089" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0942922 0.0297599 0.001" pos="-0.134896 -0.243281 0.689131" quat="0.41177 -0.163926 0.222319 0.868417" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0450582 0.0185491 0.001" pos="-0.171901 -0.582452 0.781288" quat="0.499067 0.684101 0.0478089 0.529766" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.104467 0.0428401 0.001" pos="-0.318559 -0.690059 0.67236" quat="0.482018 0.139363 0.126565 -0.855697" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.104374 0.0422186 0.001" pos="-0.359336 -0.335888 0.579178" quat="0.525341 -0.110003 0.0995177 0.837862" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0655439 0.0257357 0.001" pos="0.0856626 -0.349067 0.649311" quat="-0.0848751 -0.65467 0.10138 -0.744262" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0749336 0.030618 0.001" pos="-0.305742 -0.676798 0.699094" quat="0.541812 0.0420661 0.193778 -0.816774" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0891308 0.0315476 0.001" pos="-0.0820262 -0.718256 0.914397" quat="0.744453 -0.365564 -0.123964 -0.54478" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.112814 0.040705 0.001" pos="0.178419 -0.496336 0.895875" quat="0.3689 0.0641535 -0.487478 0.788773" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0702299 0.0292405 0.001" pos="0.0197676 -0.291055 0.551781" quat="0.146038 -0.293926 -0.319353 0.888985" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0816501 0.0366719 0.001" pos="-0.373089 -0.408608 0.505449" quat="0.208905 -0.491685 -0.0186855 0.845136" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0464596 0.0170502 0.001" pos="0.336312 -0.633553 0.833353" quat="0.947871 0.253714 0.0115939 0.192446" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0902429 0.0399049 0.001" pos="0.377049 -0.688323 0.715524" quat="0.859819 -0.233329 0.367477 -0.266889" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0673973 0.0252705 0.001" pos="0.184085 -0.307711 0.610905" quat="0.87374 -0.29968 -0.381578 0.0341813" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0668042 0.0269255 0.001" pos="-0.13442 -0.720338 0.794768" quat="0.486594 -0.0972169 0.43303 -0.752503" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0486657 0.0169655 0.001" pos="0.399514 -0.707148 0.758815" quat="0.833265 0.0479351 0.267173 -0.481653" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.121776 0.05 0.001" pos="0.193607 -0.420476 0.8108" quat="0.913513 -0.220481 0.0601418 -0.336549" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.118022 0.0487431 0.001" pos="0.290029 -0.477948 0.883888" quat="0.573165 0.294969 -0.278937 0.711807" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0990657 0.0401821 0.001" pos="0.123629 -0.231063 0.471897" quat="0.614587 -0.201633 0.420655 0.636141" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.108731 0.0446808 0.001" pos="-0.00031539 -0.310687 0.892974" quat="0.177169 0.37181 -0.223817 0.883332" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0897814 0.0385124 0.001" pos="-0.372549 -0.570425 0.693995" quat="0.2214 -0.14091 0.331103 0.906365" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0953098 0.0328661 0.001" pos="0.122075 -0.212673 0.565271" quat="0.581331 -0.101888 0.231595 0.773329" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.114724 0.0490014 0.001" pos="-0.0234308 -0.678015 0.93807" quat="0.89886 0.100433 -0.425895 -0.0240205" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0452875 0.0177739 0.001" pos="0.319205 -0.539545 0.742545" quat="0.739901 -0.39281 0.0111836 0.546006" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.091879 0.0327875 0.001" pos="0.0904879 -0.223962 0.542754" quat="0.665243 -0.319979 0.082886 0.669474" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0607495 0.0185928 0.001" pos="-0.425888 -0.491416 0.553707" quat="0.275234 0.383612 -0.30369 -0.827563" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0786905 0.0267688 0.001" pos="0.114912 -0.260811 0.524812" quat="0.769615 0.170532 0.457891 0.411032" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0431664 0.0180154 0.001" pos="0.265315 -0.581025 0.80987" quat="0.320701 0.572923 -0.180349 0.732383" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.108705 0.0482423 0.001" pos="0.268442 -0.778998 0.813303" quat="0.654053 -0.159251 0.269868 -0.688495" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0532215 0.0201168 0.001" pos="-0.155132 -0.597791 0.817205" quat="0.228757 0.252143 0.809237 0.47878" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0900417 0.0283127 0.001" pos="0.000427225 -0.299293 0.859868" quat="0.216495 0.266232 -0.183491 0.921185" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0665938 0.0210724 0.001" pos="0.301348 -0.487727 0.823635" quat="0.766927 0.310085 0.312309 0.467047" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.113675 0.0479526 0.001" pos="0.462578 -0.598707 0.723453" quat="0.919564 0.183927 0.298612 0.177213" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0977223 0.0395132 0.001" pos="-0.222185 -0.620626 0.860769" quat="0.221693 -0.0505488 -0.133588 0.964599" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0674358 0.0242716 0.001" pos="0.379303 -0.705744 0.856898" quat="0.718931 -0.111383 -0.488964 -0.481296" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0824754 0.0271778 0.001" pos="-0.265538 -0.632839 0.962165" quat="0.492909 0.487253 -0.0868346 0.715601" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0454115 0.0174547 0.001" pos="-0.282153 -0.5519 0.683199" quat="0.281094 -0.1798 -0.267577 0.903914" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0642129 0.0250895 0.001" pos="0.366581 -0.563864 0.748872" quat="0.90051 -0.00572013 0.145694 0.409661" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0903916 0.0392599 0.001" pos="-0.0995562 -0.60378 0.84594" quat="0.634787 0.709264 -0.0700392 0.298469" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0454722 0.0198159 0.001" pos="0.338771 -0.624752 0.811025" quat="0.788908 -0.341891 -0.110534 -0.498515" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0775249 0.0236248 0.001" pos="0.407682 -0.618341 0.866986" quat="0.816836 -0.110514 -0.534074 0.187963" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.0645481 0.0214195 0.001" pos="-0.330219 -0.539677 0.754635" quat="0.451257 -0.127693 -0.43234 0.770159" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.0550656 0.0204352 0.001" pos="0.0947822 -0.309859 0.659401" quat="0.730266 0.161113 -0.638031 0.183496" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.103108 0.0458114 0.001" pos="-0.221844 -0.511252 0.770887" quat="0.584975 0.21553 -0.332113 0.707851" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.107248 0.0442978 0.001" pos="0.319389 -0.519534 0.807428" quat="0.788159 0.225015 -0.145222 0.554152" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0919151 -0.313762 0.3" quat="0.944497 0 0 -0.328519" material="board"/>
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
    <body name="avocado" pos="0.0180849 -0.353762 0.529946" quat="0.999918 -0.00587103 -0.0114246 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0214061 0.0214061 0.0229383" pos="0 0 -0.00480166" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0166476 0.0166476 0.0214254" pos="0 0 0.00631451" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0257399 0.00032915 9.31266e-05 0.0442062" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00032915 9.31266e-05 0.0442062 0.0013166 0.000372506 0.0626726" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.0013166 0.000372506 0.0626726 0.00296235 0.000838139 0.0811389" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0104198 -0.0445787 0.517927" xyaxes="-0.995777 -0.0918043 0 -0.00355124 0.0385194 0.999252" fovy="69.4"/>
  </worldbody>
</mujoco>
