<mujoco model="hard-v2-114">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.246588" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.246588 0.142111 -0.593513 0.439022" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.142111 -0.593513 0.439022 0.320328 -0.652325 0.50163" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.320328 -0.652325 0.50163 0.465508 -0.688286 0.488794" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.320328 -0.652325 0.50163 0.456814 -0.631547 0.508484" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.142111 -0.593513 0.439022 0.248915 -0.536947 0.586799" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.248915 -0.536947 0.586799 0.352756 -0.551043 0.696886" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.248915 -0.536947 0.586799 0.303085 -0.440795 0.67594" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="0.142111 -0.593513 0.439022 0.173459 -0.578115 0.597326" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.173459 -0.578115 0.597326 0.221521 -0.502616 0.686622" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.173459 -0.578115 0.597326 0.235052 -0.597384 0.698051" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.012" fromto="0.01 -0.5 0.246588 0.0297418 -0.445925 0.421809" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00848528" fromto="0.0297418 -0.445925 0.421809 0.00127365 -0.446467 0.558538" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.006" fromto="0.00127365 -0.446467 0.558538 -0.029281 -0.467202 0.640775" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="0.00127365 -0.446467 0.558538 0.00629357 -0.392139 0.630124" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="0.0297418 -0.445925 0.421809 -0.00417108 -0.420359 0.548198" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.00417108 -0.420359 0.548198 -0.0578106 -0.404871 0.612328" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.00417108 -0.420359 0.548198 -0.0139371 -0.365623 0.607599" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.00417108 -0.420359 0.548198 -0.0459465 -0.416176 0.618068" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.012" fromto="0.01 -0.5 0.246588 -0.0820498 -0.523081 0.377112" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00848528" fromto="-0.0820498 -0.523081 0.377112 -0.18689 -0.536163 0.392228" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.18689 -0.536163 0.392228 -0.251472 -0.560404 0.392637" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.18689 -0.536163 0.392228 -0.244417 -0.515683 0.429942" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.18689 -0.536163 0.392228 -0.252314 -0.560388 0.426166" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00848528" fromto="-0.0820498 -0.523081 0.377112 -0.0965947 -0.483121 0.481925" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="-0.0965947 -0.483121 0.481925 -0.142263 -0.437245 0.524558" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="-0.0965947 -0.483121 0.481925 -0.121132 -0.422756 0.519682" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.012" fromto="0.01 -0.5 0.246588 -0.0110929 -0.583558 0.386703" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00848528" fromto="-0.0110929 -0.583558 0.386703 -0.0799299 -0.543496 0.489427" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.006" fromto="-0.0799299 -0.543496 0.489427 -0.10618 -0.488475 0.541505" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.006" fromto="-0.0799299 -0.543496 0.489427 -0.0978243 -0.533696 0.571152" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00848528" fromto="-0.0110929 -0.583558 0.386703 -0.0759938 -0.543466 0.467344" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.006" fromto="-0.0759938 -0.543466 0.467344 -0.150096 -0.546142 0.513685" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.006" fromto="-0.0759938 -0.543466 0.467344 -0.11965 -0.53693 0.542684" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.003" fromto="0.196295 -0.542243 0.639753 -0.0525169 -0.379896 0.636408" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0847803 0.0298092 0.001" pos="-0.177533 -0.589777 0.572582" quat="0.292526 -0.0400673 -0.10365 -0.949779" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0653489 0.0240589 0.001" pos="0.313245 -0.373116 0.633841" quat="0.734083 0.156037 0.458126 0.476335" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0450104 0.015472 0.001" pos="-0.0613252 -0.361215 0.608929" quat="0.558628 0.0452291 0.030409 0.827626" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0751082 0.025668 0.001" pos="0.0478898 -0.301283 0.595059" quat="0.902409 -0.169495 0.00270448 0.396135" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0836189 0.0288857 0.001" pos="0.527955 -0.73751 0.54713" quat="0.901169 -0.0670833 -0.30589 -0.29971" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0903999 0.0360963 0.001" pos="-0.294498 -0.591935 0.482731" quat="0.509038 -0.0574975 -0.406506 -0.756523" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.114587 0.0471378 0.001" pos="0.486878 -0.534043 0.559781" quat="0.852492 0.0669005 -0.201469 0.477694" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0446614 0.0196775 0.001" pos="-0.128412 -0.582722 0.575165" quat="0.373429 -0.292875 0.325811 -0.817693" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0460268 0.0161991 0.001" pos="-0.07298 -0.520639 0.57303" quat="0.775864 0.251379 -0.563495 0.131593" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0783325 0.0237402 0.001" pos="0.470799 -0.614569 0.508472" quat="0.905441 0.262684 0.015402 0.333072" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0900093 0.0333066 0.001" pos="0.25229 -0.500694 0.631566" quat="0.89153 0.118419 -0.00280946 0.437199" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0403541 0.015 0.001" pos="0.390521 -0.524267 0.670492" quat="0.933413 0.199799 0.219104 0.202027" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0412754 0.0178374 0.001" pos="-0.0348597 -0.406408 0.663542" quat="-0.103088 -0.354765 0.516887 -0.772232" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.119403 0.0479389 0.001" pos="-0.135942 -0.382826 0.466153" quat="0.601728 -0.146362 0.267214 0.738308" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.123549 0.0432452 0.001" pos="0.285069 -0.330365 0.60214" quat="0.650437 -0.197258 0.121805 0.723315" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0852242 0.0328172 0.001" pos="0.378674 -0.638442 0.667808" quat="0.843225 0.0705799 0.0184445 -0.532588" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.079485 0.034069 0.001" pos="0.292544 -0.381437 0.608374" quat="0.695779 -0.169388 0.188033 0.672192" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0869802 0.0303913 0.001" pos="0.482217 -0.659014 0.401573" quat="0.725839 -0.429842 0.380602 0.378862" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0622575 0.0215242 0.001" pos="0.272743 -0.456392 0.560964" quat="0.696162 -0.327687 0.0895007 0.632431" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0542345 0.0184231 0.001" pos="0.218616 -0.473337 0.619235" quat="0.766986 -0.169172 0.169217 0.595382" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0691095 0.0299057 0.001" pos="0.168001 -0.486494 0.749472" quat="-0.0350282 0.424988 0.295958 0.854732" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.124426 0.0479755 0.001" pos="0.525317 -0.595529 0.42261" quat="0.71944 -0.537115 0.0125367 0.440178" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0825853 0.0304295 0.001" pos="0.0198474 -0.396771 0.675978" quat="0.720631 0.422777 -0.138831 0.531673" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.115527 0.0450046 0.001" pos="-0.12057 -0.538842 0.654473" quat="0.412379 -0.505961 -0.272729 -0.706799" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0851669 0.034452 0.001" pos="0.223304 -0.418651 0.637117" quat="0.599329 0.415503 0.586044 0.353149" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.107688 0.0375768 0.001" pos="0.512538 -0.707267 0.572757" quat="0.881444 0.28603 -0.375604 -0.012831" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.122913 0.05 0.001" pos="0.115745 -0.442301 0.680503" quat="0.906689 -0.284749 -0.238654 -0.199693" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0575671 0.0203433 0.001" pos="-0.138601 -0.467147 0.548784" quat="0.606021 0.0465156 -0.00840396 0.794043" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0770106 0.0280836 0.001" pos="0.0318491 -0.422024 0.684953" quat="0.85745 -0.24724 -0.431028 0.133669" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0428093 0.0163894 0.001" pos="0.229409 -0.471852 0.650731" quat="0.170022 0.354198 0.282915 0.874983" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0662 0.0254823 0.001" pos="0.402493 -0.611112 0.674273" quat="0.848747 0.293071 0.0121327 -0.439989" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0896152 0.0353187 0.001" pos="0.295668 -0.586643 0.766323" quat="0.265013 -0.49817 -0.0711418 -0.822517" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0554809 0.018244 0.001" pos="0.462755 -0.748163 0.478319" quat="0.808069 0.00534085 0.107013 -0.579261" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0413763 0.015 0.001" pos="0.268691 -0.492415 0.635186" quat="0.718189 -0.130471 -0.476143 0.490377" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.104252 0.0322997 0.001" pos="0.0249768 -0.452184 0.704951" quat="0.8873 -0.0204137 -0.424619 -0.17883" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.1228 0.0448456 0.001" pos="-0.353015 -0.563409 0.33215" quat="0.093752 0.354717 0.208694 -0.90655" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.124904 0.0459394 0.001" pos="0.378285 -0.351935 0.598338" quat="0.874072 0.0689457 0.343814 0.336208" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0708289 0.0252638 0.001" pos="-0.294823 -0.563983 0.388931" quat="0.273596 0.141795 0.117004 -0.944113" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.087275 0.0371531 0.001" pos="-0.105595 -0.529984 0.618465" quat="0.268973 0.217272 -0.366093 -0.863957" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.108886 0.0418303 0.001" pos="0.150021 -0.497662 0.785005" quat="0.000504118 0.468953 0.0701294 0.880435" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0640537 0.0230806 0.001" pos="0.242067 -0.430871 0.712764" quat="0.166103 0.388929 0.0712388 0.903365" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0884327 0.0302415 0.001" pos="0.0295529 -0.458491 0.662539" quat="0.834704 0.272545 -0.471839 -0.0797249" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.118932 0.040735 0.001" pos="-0.0448637 -0.250837 0.545912" quat="0.606461 0.129414 0.507413 0.598322" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0922929 0.0280029 0.001" pos="0.486808 -0.704917 0.389776" quat="0.734238 0.340896 0.475025 -0.345016" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.112931 0.0496968 0.001" pos="-0.211723 -0.451215 0.519408" quat="0.355716 0.116661 0.509775 0.774588" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0951178 0.041934 0.001" pos="-0.160496 -0.466183 0.62714" quat="0.358562 -0.526807 -0.264461 -0.723856" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0882665 0.0357113 0.001" pos="0.227156 -0.578554 0.741907" quat="0.742299 -0.250195 -0.423202 -0.455296" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0660617 0.0261516 0.001" pos="-0.115743 -0.461508 0.609684" quat="0.352705 -0.135135 0.371248 -0.848241" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.105039 0.0370463 0.001" pos="0.193082 -0.446134 0.575334" quat="0.510756 -0.511844 -0.251268 0.643435" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.107767 0.0335397 0.001" pos="-0.238981 -0.589166 0.440745" quat="0.252732 0.272254 0.198362 -0.907004" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0651332 0.0209154 0.001" pos="0.210021 -0.448823 0.631752" quat="0.687908 -0.185666 0.0955183 0.695117" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0404675 0.015 0.001" pos="0.472672 -0.648187 0.462231" quat="0.893583 -0.0473483 0.272598 0.353494" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.120211 0.0491426 0.001" pos="0.017815 -0.48959 0.708021" quat="0.71456 -0.204314 -0.457936 -0.487805" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.110983 0.0357311 0.001" pos="-0.0250652 -0.483567 0.69624" quat="0.732627 -0.205637 -0.392717 -0.516474" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.119379 0.05 0.001" pos="-0.231892 -0.590876 0.501679" quat="0.146111 0.170566 -0.380216 -0.897215" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.122113 0.0451286 0.001" pos="0.328467 -0.496222 0.610123" quat="0.960922 -0.186121 0.127762 0.160205" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0866449 0.0363497 0.001" pos="0.0722199 -0.312572 0.617306" quat="0.95635 0.0959637 -0.0223237 0.275115" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0506798 0.0202528 0.001" pos="-0.165989 -0.489137 0.541588" quat="0.220358 -0.330372 0.0952787 -0.912808" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0471108 0.0152094 0.001" pos="-0.154796 -0.519506 0.544723" quat="0.161525 -0.11446 -0.370096 -0.907655" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0537265 0.0212297 0.001" pos="0.225066 -0.535924 0.743528" quat="0.659159 -0.333452 -0.415746 -0.530541" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.100446 0.0437789 0.001" pos="-0.124815 -0.333497 0.608907" quat="0.111829 0.0853132 0.568004 0.810918" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0503742 0.0183822 0.001" pos="-0.0387314 -0.423683 0.656578" quat="0.129874 -0.386016 0.0308172 -0.912784" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0858943 0.0379583 0.001" pos="-0.0515115 -0.29277 0.55358" quat="0.530997 -0.155002 0.177064 0.814042" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.124404 0.0410658 0.001" pos="-0.0928733 -0.388573 0.453706" quat="0.64781 -0.298746 0.0447172 0.699352" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0700746 0.0218137 0.001" pos="0.372589 -0.471665 0.707498" quat="0.918586 -0.286705 -0.166024 -0.215489" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0499652 0.0156431 0.001" pos="-0.203298 -0.474232 0.443241" quat="0.740357 -0.0536878 -0.411655 0.528705" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.117974 0.0413713 0.001" pos="-0.0356848 -0.615188 0.593343" quat="0.846687 -0.0888213 -0.371502 -0.370431" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.124287 0.05 0.001" pos="0.41947 -0.62441 0.605953" quat="0.926693 0.0902347 0.175324 -0.319936" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0438634 0.0166133 0.001" pos="0.240382 -0.645074 0.661598" quat="0.833396 -0.0877756 0.119586 -0.532397" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.050578 0.0179709 0.001" pos="-0.0580929 -0.471175 0.489867" quat="0.816663 -0.234585 -0.0206923 0.52688" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0950489 0.0392988 0.001" pos="-0.207825 -0.406292 0.447402" quat="0.226472 -0.316894 0.0535263 0.919469" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0919586 0.0389379 0.001" pos="-0.15025 -0.451731 0.537893" quat="0.590381 -0.107726 -0.45864 0.655359" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0538412 0.0190414 0.001" pos="0.0184359 -0.436138 0.673678" quat="0.883357 -0.173108 -0.409934 0.147203" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.100122 0.0301435 0.001" pos="0.313867 -0.67628 0.66947" quat="0.916642 0.0455479 0.116559 -0.379613" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0809376 0.0341318 0.001" pos="-0.0823606 -0.548996 0.598434" quat="0.476856 -0.54916 -0.317322 -0.608555" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.106637 0.0419819 0.001" pos="-0.253482 -0.657032 0.332889" quat="0.502555 0.399947 -0.115329 -0.757747" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0936951 0.0415354 0.001" pos="0.0262175 -0.555859 0.654709" quat="0.854882 -0.019536 -0.139406 -0.499361" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0642412 0.0264314 0.001" pos="0.473537 -0.758209 0.484959" quat="0.789117 0.210476 -0.107519 -0.566952" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0638842 0.0271282 0.001" pos="0.147591 -0.497938 0.698235" quat="0.118432 0.361398 0.286006 0.879526" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.121632 0.0435897 0.001" pos="0.41416 -0.452669 0.635851" quat="0.728847 0.568081 0.301524 0.23484" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0543585 0.017246 0.001" pos="0.317478 -0.437086 0.599973" quat="0.742822 -0.46492 0.0757913 0.475731" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0547517 0.0184337 0.001" pos="0.456584 -0.741254 0.504428" quat="0.839751 0.0375834 -0.128519 -0.526202" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0915777 0.0314915 0.001" pos="-0.11723 -0.353514 0.577465" quat="0.32361 -0.089059 0.0563257 0.940305" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.10988 0.0417422 0.001" pos="-0.136222 -0.451881 0.531951" quat="0.160404 0.155899 0.0462728 -0.973563" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0453031 0.0162272 0.001" pos="0.220304 -0.652185 0.718444" quat="0.491133 -0.369468 0.224598 -0.756199" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.111127 0.034391 0.001" pos="-0.156583 -0.377984 0.576192" quat="0.173185 -0.119485 0.12404 0.969714" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.113404 0.0404127 0.001" pos="-0.185448 -0.623738 0.587904" quat="0.37869 -0.0958989 -0.0138852 -0.920437" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0648085 0.0245883 0.001" pos="0.401631 -0.561266 0.63784" quat="0.941018 0.220514 0.216799 -0.137324" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.103811 0.0449452 0.001" pos="-0.125803 -0.368154 0.647543" quat="-0.0977135 -0.140275 0.613157 -0.771241" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0795588 0.0341539 0.001" pos="-0.142071 -0.445546 0.552053" quat="0.483625 0.384125 0.423792 0.662537" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0715185 0.024399 0.001" pos="0.206912 -0.455555 0.655385" quat="0.326778 0.209697 -0.0879456 0.917338" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0628577 0.0266396 0.001" pos="0.326984 -0.466814 0.74532" quat="0.700189 -0.404 -0.374099 -0.454498" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0888878 0.0278375 0.001" pos="0.205896 -0.413199 0.642578" quat="0.602576 -0.293389 -0.0824865 0.737578" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0984075 0.0330296 0.001" pos="-0.313794 -0.547825 0.338715" quat="-0.12457 -0.334338 -0.372324 0.856782" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.118088 0.0444837 0.001" pos="-0.190304 -0.616608 0.415793" quat="0.370384 0.164732 0.29664 -0.864687" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0502491 0.0219727 0.001" pos="-0.104565 -0.4467 0.566274" quat="0.7878 -0.0370484 -0.607858 0.0922348" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.118385 0.05 0.001" pos="-0.0916947 -0.657657 0.569566" quat="0.721115 0.0869989 -0.392595 -0.564174" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0996521 0.0339618 0.001" pos="0.345851 -0.6382 0.605917" quat="0.861622 -0.118977 0.171604 -0.462605" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0732245 0.0221192 0.001" pos="0.484492 -0.582751 0.44309" quat="0.825671 -0.0685392 0.415943 0.374915" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.121612 0.0374299 0.001" pos="-0.267912 -0.660435 0.347133" quat="0.45919 0.340034 -0.104381 -0.814018" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.052515 0.0162657 0.001" pos="0.246572 -0.535434 0.713163" quat="0.638357 0.473521 0.143227 0.589715" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.110014 0.0330179 0.001" pos="-0.087006 -0.417545 0.63271" quat="0.785796 0.00490326 -0.611914 0.0897874" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0588767 0.0191024 0.001" pos="0.363229 -0.617988 0.67829" quat="0.820829 -0.0557907 0.0548975 -0.565785" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0911823 0.0312739 0.001" pos="-0.187534 -0.524838 0.420431" quat="-0.00761547 -0.347187 -0.28741 0.892636" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0992775 0.0445489 0.001" pos="0.305914 -0.525906 0.613212" quat="0.987521 0.0788271 0.119464 0.0657022" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0628332 0.0202703 0.001" pos="0.421727 -0.541162 0.662198" quat="0.951724 -0.193118 0.211886 0.109685" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.111976 0.0426832 0.001" pos="0.306165 -0.594511 0.806716" quat="0.45654 -0.328801 -0.445967 -0.696114" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.101937 0.0450775 0.001" pos="-0.139443 -0.459173 0.570657" quat="0.216675 0.00761106 0.495222 -0.841278" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.12283 0.05 0.001" pos="0.407054 -0.619998 0.592595" quat="0.881581 -0.305621 0.292819 -0.208967" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0716977 0.0241271 0.001" pos="-0.213984 -0.514479 0.464368" quat="0.0679322 -0.356275 -0.347692 0.864617" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0459862 0.0160759 0.001" pos="-0.1424 -0.537334 0.569876" quat="0.471012 0.535183 -0.384731 0.586267" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0684642 0.0232416 0.001" pos="-0.148671 -0.57055 0.593488" quat="0.336004 -0.629001 -0.135022 -0.687916" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0414558 0.016504 0.001" pos="0.346202 -0.502241 0.715586" quat="0.732693 -0.0604276 -0.412936 0.537581" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.104864 0.0325514 0.001" pos="0.210927 -0.377917 0.666156" quat="0.426116 -0.00612305 -0.17201 0.888144" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.112238 0.0448267 0.001" pos="0.294784 -0.461377 0.746299" quat="0.496019 0.439113 -0.0892452 0.743761" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.124661 0.044539 0.001" pos="0.334798 -0.507825 0.676634" quat="0.94268 0.0583936 0.0408887 0.325994" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0975768 0.0321216 0.001" pos="-0.214804 -0.51705 0.525844" quat="0.278232 0.665962 -0.223653 0.655027" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.118304 0.0442131 0.001" pos="-0.170434 -0.387134 0.580263" quat="0.154544 -0.0958345 0.347019 0.92006" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0583751 0.0188333 0.001" pos="-0.123008 -0.427709 0.592492" quat="0.741703 0.250812 -0.546561 0.297054" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.105707 0.0386926 0.001" pos="-0.213776 -0.449856 0.502754" quat="0.148247 -0.179803 -0.0914647 0.968157" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0500561 0.0172437 0.001" pos="0.430561 -0.593856 0.465642" quat="0.816442 -0.120408 0.310154 0.471941" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0803947 0.0297597 0.001" pos="0.235871 -0.387847 0.647739" quat="0.475051 0.0397752 0.108633 0.872321" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0779447 0.0284937 0.001" pos="0.368643 -0.394368 0.629192" quat="0.828517 0.407716 0.363784 0.122431" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.092449 0.0381538 0.001" pos="0.491474 -0.633273 0.41166" quat="0.847929 0.0642971 0.52481 -0.0381666" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0413141 0.0173049 0.001" pos="-0.0950717 -0.58626 0.587201" quat="0.713098 -0.0675957 -0.209497 -0.665607" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0633615 0.0202494 0.001" pos="0.245022 -0.438736 0.648481" quat="0.660317 -0.465845 -0.0539161 0.586569" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.12063 0.0457623 0.001" pos="0.205929 -0.356553 0.70052" quat="0.40308 -0.00384253 -0.317308 0.858386" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0511315 0.0168603 0.001" pos="0.476698 -0.740107 0.453383" quat="0.787073 0.0642725 0.300891 -0.534649" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.109979 0.0487461 0.001" pos="0.388228 -0.38976 0.605571" quat="0.925331 0.07285 0.285811 0.238261" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0549329 0.0190899 0.001" pos="0.380119 -0.488293 0.711179" quat="0.828389 -0.0970267 -0.184262 0.520005" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0430333 0.015 0.001" pos="0.461969 -0.645181 0.459387" quat="0.885694 -0.0904263 0.281795 0.357715" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.120045 0.0411597 0.001" pos="0.0288602 -0.467504 0.717222" quat="0.749461 -0.459985 -0.248965 -0.405879" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.107655 0.0330436 0.001" pos="-0.0798248 -0.627964 0.610526" quat="0.706842 -0.382793 -0.114685 -0.583688" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.124842 0.0466576 0.001" pos="-0.0892616 -0.545882 0.64425" quat="0.531925 -0.241218 0.171255 -0.793436" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.117349 0.041907 0.001" pos="-0.276614 -0.688403 0.402972" quat="0.51116 0.383292 -0.344388 -0.687895" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.121074 0.0397349 0.001" pos="-0.0987516 -0.402997 0.552515" quat="0.681119 -0.0690927 -0.158673 0.711426" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.105607 0.0393118 0.001" pos="-0.00188683 -0.583833 0.616475" quat="0.842966 -0.416783 -0.143079 -0.308592" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0955487 0.0423758 0.001" pos="0.287785 -0.63265 0.713099" quat="0.359327 -0.531187 0.258614 -0.722388" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0441442 0.0195899 0.001" pos="-0.26618 -0.51592 0.450645" quat="0.461727 0.168645 -0.30944 0.814011" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0569526 0.020965 0.001" pos="0.068501 -0.369176 0.610922" quat="0.814914 -0.52469 -0.104193 0.223068" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.112348 0.0467076 0.001" pos="0.386945 -0.487001 0.759904" quat="0.898917 -0.145613 -0.325501 -0.254545" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.0901951 0.0396066 0.001" pos="0.0515277 -0.291263 0.579527" quat="0.696897 0.56607 0.35686 0.257974" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.0458886 0.0186609 0.001" pos="0.240313 -0.640964 0.646392" quat="0.861312 0.10611 0.0328697 -0.495785" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.0589245 0.0252419 0.001" pos="-0.144251 -0.479377 0.561153" quat="0.409997 0.0476982 0.0964317 0.90572" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.122592 0.0473348 0.001" pos="0.402789 -0.547976 0.556857" quat="0.970228 0.00489858 0.24074 -0.0260404" material="leaf"/>
    <geom name="leaf_145" type="ellipsoid" size="0.0524473 0.0211199 0.001" pos="-0.180718 -0.42932 0.500516" quat="0.0742266 -0.0643605 0.0442353 0.994179" material="leaf"/>
    <geom name="leaf_146" type="ellipsoid" size="0.10735 0.0457749 0.001" pos="0.460479 -0.559935 0.639563" quat="0.897065 0.368108 0.209279 -0.126387" material="leaf"/>
    <geom name="leaf_147" type="ellipsoid" size="0.11254 0.0339405 0.001" pos="-0.164777 -0.364546 0.55637" quat="0.242271 -0.139462 0.387383 0.878515" material="leaf"/>
    <geom name="leaf_148" type="ellipsoid" size="0.113573 0.0404838 0.001" pos="-0.329408 -0.608823 0.429829" quat="0.343183 -0.172636 0.382209 -0.840439" material="leaf"/>
    <geom name="leaf_149" type="ellipsoid" size="0.0414522 0.015 0.001" pos="-0.125704 -0.45745 0.565941" quat="0.239146 -0.669308 -0.187263 -0.678063" material="leaf"/>
    <geom name="leaf_150" type="ellipsoid" size="0.0432852 0.015992 0.001" pos="-0.0678488 -0.458648 0.617064" quat="0.548024 -0.0914992 -0.167628 -0.81437" material="leaf"/>
    <geom name="leaf_151" type="ellipsoid" size="0.0713021 0.0245978 0.001" pos="-0.249678 -0.596066 0.5027" quat="0.560037 -0.429472 -0.32486 -0.629586" material="leaf"/>
    <geom name="leaf_152" type="ellipsoid" size="0.101836 0.0450178 0.001" pos="0.25273 -0.492774 0.741334" quat="0.617953 0.45974 0.119793 0.626437" material="leaf"/>
    <geom name="leaf_153" type="ellipsoid" size="0.0698069 0.0308481 0.001" pos="-0.102613 -0.380043 0.573015" quat="0.813737 0.267574 -0.193841 0.478185" material="leaf"/>
    <geom name="leaf_154" type="ellipsoid" size="0.0973848 0.029409 0.001" pos="-0.131709 -0.374718 0.565356" quat="0.206643 -0.119027 0.0789887 0.967932" material="leaf"/>
    <geom name="leaf_155" type="ellipsoid" size="0.0796228 0.0267564 0.001" pos="0.013713 -0.412441 0.691419" quat="0.897785 -0.0960771 -0.429159 -0.0239441" material="leaf"/>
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
    <body name="avocado" pos="-0.0271366 -0.380794 0.548227" quat="0.998087 -0.0250515 -0.05653 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0199635 0.0199635 0.0221946" pos="0 0 -0.00323224" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0167044 0.0167044 0.0211762" pos="0 0 0.00425061" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0234268 -0.00169609 -0.000398282 0.0457566" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00169609 -0.000398282 0.0457566 -0.00678438 -0.00159313 0.0680864" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00678438 -0.00159313 0.0680864 -0.0152648 -0.00358454 0.0904162" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0663585 -0.118345 0.546574" xyaxes="-0.985266 -0.171027 0 -0.00333808 0.0192303 0.99981" fovy="69.4"/>
  </worldbody>
</mujoco>
