<mujoco model="hard-v2-285">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.286859" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.286859 -0.00487618 -0.419372 0.579423" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.00487618 -0.419372 0.579423 0.0672749 -0.324096 0.709829" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00848528" fromto="-0.00487618 -0.419372 0.579423 -0.0234966 -0.314623 0.688688" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.012" fromto="0.01 -0.5 0.286859 -0.098451 -0.564587 0.448329" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.098451 -0.564587 0.448329 -0.213907 -0.639862 0.501651" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="-0.213907 -0.639862 0.501651 -0.315121 -0.685695 0.503584" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.213907 -0.639862 0.501651 -0.286628 -0.669001 0.581982" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00848528" fromto="-0.098451 -0.564587 0.448329 -0.193608 -0.518867 0.566293" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.193608 -0.518867 0.566293 -0.251816 -0.450328 0.615885" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.193608 -0.518867 0.566293 -0.253981 -0.519345 0.653464" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.193608 -0.518867 0.566293 -0.218275 -0.490759 0.678204" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.286859 -0.0168196 -0.645029 0.436128" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.0168196 -0.645029 0.436128 -0.13158 -0.734759 0.461305" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.13158 -0.734759 0.461305 -0.207792 -0.767245 0.529379" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.13158 -0.734759 0.461305 -0.180936 -0.794772 0.507366" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="-0.0168196 -0.645029 0.436128 -0.043356 -0.794856 0.469262" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.043356 -0.794856 0.469262 -0.00251133 -0.900931 0.50609" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.043356 -0.794856 0.469262 -0.0519875 -0.902579 0.455435" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="-0.0168196 -0.645029 0.436128 -0.146344 -0.672205 0.53481" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.146344 -0.672205 0.53481 -0.245908 -0.658922 0.564597" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.146344 -0.672205 0.53481 -0.229547 -0.653971 0.606668" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.146344 -0.672205 0.53481 -0.198086 -0.740887 0.614493" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.012" fromto="0.01 -0.5 0.286859 0.0697651 -0.528816 0.470402" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00848528" fromto="0.0697651 -0.528816 0.470402 0.0899139 -0.56961 0.598077" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.0899139 -0.56961 0.598077 0.0847049 -0.563734 0.696338" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.0899139 -0.56961 0.598077 0.0841011 -0.613985 0.679404" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.0899139 -0.56961 0.598077 0.0692863 -0.566981 0.694619" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00848528" fromto="0.0697651 -0.528816 0.470402 0.0720585 -0.472142 0.592859" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.006" fromto="0.0720585 -0.472142 0.592859 0.101043 -0.473451 0.68705" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.006" fromto="0.0720585 -0.472142 0.592859 0.0426033 -0.416523 0.647535" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.003" fromto="0.0502153 -0.346623 0.678996 0.0290023 -0.3266 0.676104" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.115727 0.046863 0.001" pos="-0.201797 -0.861294 0.563721" quat="0.638124 0.280359 -0.0106937 -0.716995" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0536638 0.0205615 0.001" pos="0.0342063 -0.356574 0.692464" quat="0.81719 -0.446334 -0.316706 -0.180784" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0929659 0.0416431 0.001" pos="-0.309815 -0.499995 0.607025" quat="0.0419596 0.00687667 -0.00992197 0.999046" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0789416 0.027459 0.001" pos="-0.341789 -0.50959 0.621534" quat="0.0422238 -0.175673 -0.0596028 0.981735" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.062889 0.0253926 0.001" pos="0.0547277 -0.873594 0.52824" quat="0.954484 -0.195768 -0.209537 -0.0820305" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0934325 0.0320803 0.001" pos="-0.225278 -0.686322 0.588558" quat="0.536518 0.25812 -0.249181 0.763827" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.110536 0.0474918 0.001" pos="-0.230787 -0.702059 0.687874" quat="0.841203 -0.0782392 -0.493548 -0.206559" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0771985 0.0275411 0.001" pos="-0.307188 -0.651249 0.423923" quat="0.116157 -0.479904 0.102113 0.863581" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0423453 0.0159763 0.001" pos="-0.353687 -0.687067 0.544363" quat="0.194055 -0.334022 -0.421228 -0.820572" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.122516 0.0417641 0.001" pos="-0.00356938 -0.23337 0.638658" quat="0.548569 -0.223505 -0.203286 0.779611" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0947666 0.0423469 0.001" pos="-0.271797 -0.800388 0.451796" quat="0.136672 0.200022 0.329015 -0.912722" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.099102 0.0441929 0.001" pos="-0.0949361 -0.820083 0.553977" quat="0.8296 -0.213146 -0.299259 -0.420447" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0757636 0.0245993 0.001" pos="-0.257713 -0.434708 0.686032" quat="0.45983 0.517683 0.331372 0.640901" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.120575 0.0405712 0.001" pos="0.118362 -0.932479 0.453414" quat="0.96142 -0.146466 0.215502 -0.0881884" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0638689 0.0254874 0.001" pos="-0.200052 -0.843792 0.546727" quat="0.733348 0.106172 -0.240733 -0.626878" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.119172 0.044474 0.001" pos="-0.340252 -0.763666 0.586685" quat="0.350452 -0.424069 0.112043 -0.827524" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0894885 0.0389697 0.001" pos="-0.33604 -0.749373 0.423426" quat="0.326519 0.541558 -0.0994631 -0.76825" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.040687 0.015 0.001" pos="-0.228013 -0.601338 0.606578" quat="0.655242 -0.0535145 -0.166317 0.734938" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.115047 0.035106 0.001" pos="-0.0227392 -0.23374 0.592158" quat="0.681817 -0.122812 0.223256 0.685711" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0589717 0.0240553 0.001" pos="-0.325959 -0.758787 0.507041" quat="0.551481 -0.350164 0.375195 -0.657635" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.111692 0.0365735 0.001" pos="0.175432 -0.480861 0.69723" quat="0.912126 0.140948 -0.0741089 0.377713" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0921566 0.0335563 0.001" pos="0.0393477 -0.931933 0.419003" quat="0.855055 0.0132414 0.432886 -0.285159" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0793606 0.0341426 0.001" pos="-0.271547 -0.60561 0.631605" quat="0.549854 -0.00395073 -0.0579497 -0.833238" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0627648 0.0228147 0.001" pos="-0.285149 -0.744093 0.57701" quat="0.675752 0.112771 -0.137703 -0.715318" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0640084 0.0243408 0.001" pos="-0.0581638 -0.92697 0.38054" quat="0.430851 0.524672 0.267345 -0.683822" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0850446 0.0381856 0.001" pos="0.140892 -0.621248 0.738627" quat="0.846282 0.376396 -0.335967 -0.171055" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0946719 0.0389119 0.001" pos="-0.269064 -0.716254 0.52552" quat="0.29371 0.0933853 0.312755 -0.898442" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0922824 0.0394217 0.001" pos="-0.226956 -0.585684 0.722533" quat="0.670944 0.0262699 -0.39129 -0.629314" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.116317 0.05 0.001" pos="0.208366 -0.624366 0.702679" quat="0.975115 -0.131805 -0.148162 -0.099128" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0556924 0.0204929 0.001" pos="0.0200381 -0.602802 0.632604" quat="0.117612 -0.076043 0.197271 -0.970293" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0416492 0.0158581 0.001" pos="-0.232844 -0.721792 0.545115" quat="0.480779 0.0223729 -0.339051 0.808328" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.116197 0.0373033 0.001" pos="0.166579 -0.586473 0.699033" quat="0.842398 -0.200319 0.0637725 -0.496157" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0683632 0.0300092 0.001" pos="0.0662401 -0.873572 0.504449" quat="0.991535 0.102777 -0.0682414 -0.0404875" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0987555 0.0351899 0.001" pos="0.204675 -0.502063 0.660572" quat="0.98824 -0.0787164 0.0379417 -0.125482" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0992342 0.0419088 0.001" pos="0.111657 -0.327639 0.644397" quat="0.888798 0.0647628 0.0315402 0.452602" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.111267 0.0348044 0.001" pos="-0.108712 -0.361415 0.758792" quat="0.0591689 -0.386265 0.198443 -0.898843" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0953338 0.0327511 0.001" pos="-0.260526 -0.752291 0.600494" quat="0.414812 -0.257022 0.318142 -0.812808" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0462742 0.015 0.001" pos="0.0293056 -0.540294 0.703079" quat="0.208575 -0.0539585 -0.600768 0.769846" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.108894 0.0447058 0.001" pos="0.0594572 -0.245268 0.640433" quat="0.823241 0.374797 0.268991 0.330826" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.102362 0.0369352 0.001" pos="-0.0470081 -0.574082 0.694045" quat="0.0253153 -0.0209578 0.255069 -0.966364" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0837395 0.0318405 0.001" pos="-0.176177 -0.857177 0.437665" quat="0.664959 -0.0652445 0.477741 -0.570383" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0861637 0.0383462 0.001" pos="-0.176692 -0.399456 0.691198" quat="0.826263 0.151038 0.0213921 0.542236" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0402577 0.015 0.001" pos="0.0816715 -0.380899 0.648028" quat="0.69673 0.583093 0.2174 0.3568" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0826532 0.0315949 0.001" pos="-0.198991 -0.739659 0.62264" quat="0.536843 0.506815 -0.33898 0.583121" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.124357 0.05 0.001" pos="0.0727016 -0.23053 0.648016" quat="0.9012 -0.148945 0.0244296 0.406273" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.105269 0.0318218 0.001" pos="-0.0824184 -0.990675 0.511134" quat="0.406916 -0.0470886 0.0538574 -0.91066" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0650933 0.0290476 0.001" pos="0.0966512 -0.368012 0.626348" quat="0.761963 0.444312 0.258551 0.393891" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0561752 0.0219097 0.001" pos="0.0233537 -0.524786 0.650587" quat="0.321738 -0.0417073 -0.206661 0.923058" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0435153 0.0154394 0.001" pos="0.040707 -0.920465 0.471817" quat="0.931814 0.0318316 0.307806 -0.189644" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.114856 0.0420626 0.001" pos="-0.299422 -0.80005 0.448287" quat="0.240142 0.229643 0.312334 -0.889968" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0731911 0.0264968 0.001" pos="0.0839187 -0.478148 0.692945" quat="0.670915 0.199078 0.0767936 0.710172" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0980221 0.0377444 0.001" pos="-0.229336 -0.616334 0.649124" quat="0.61115 0.486916 -0.315109 0.538623" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0920475 0.0392947 0.001" pos="-0.364653 -0.614196 0.543827" quat="0.246673 -0.0813066 0.100956 0.96039" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0957943 0.0317571 0.001" pos="0.156291 -0.697661 0.671518" quat="0.862117 0.287293 -0.0942226 -0.406619" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0991116 0.042145 0.001" pos="-0.0896513 -0.950678 0.524748" quat="0.512882 -0.242936 -0.170278 -0.805568" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.113454 0.0444325 0.001" pos="-0.239339 -0.674475 0.712542" quat="0.485123 0.301212 -0.375973 0.729775" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.086483 0.0372251 0.001" pos="0.0188608 -0.927234 0.601747" quat="0.777744 0.0203129 -0.609911 -0.150698" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.115748 0.0432214 0.001" pos="0.0902054 -0.917722 0.426549" quat="0.942763 -0.0251638 0.293467 -0.156338" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0622208 0.02635 0.001" pos="0.0810214 -0.365063 0.773827" quat="0.759203 0.112331 -0.584709 -0.262882" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0902698 0.0333006 0.001" pos="-0.00553494 -0.285906 0.775571" quat="0.19053 0.343327 0.0180469 0.91951" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0664962 0.0244777 0.001" pos="-0.244418 -0.712997 0.506684" quat="0.427784 0.0041075 0.595977 -0.679555" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.121832 0.05 0.001" pos="-0.148946 -0.33893 0.70447" quat="-0.0368555 0.153391 0.262343 0.951992" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.10838 0.0475594 0.001" pos="0.200147 -0.637283 0.703949" quat="0.750557 -0.635918 -0.0299803 -0.177126" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0787034 0.0279475 0.001" pos="0.0649763 -0.901448 0.451268" quat="0.875215 0.38323 0.176185 -0.236837" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.115627 0.0497101 0.001" pos="-0.133708 -0.396097 0.70366" quat="0.859326 0.285307 0.0071556 0.424392" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0676076 0.0229644 0.001" pos="0.13831 -0.544568 0.682416" quat="0.856063 -0.12468 0.0191328 -0.501243" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0804118 0.0336302 0.001" pos="0.110687 -0.646309 0.721276" quat="0.838477 -0.0583653 -0.189934 -0.50742" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0499642 0.0198013 0.001" pos="-0.007334 -0.88137 0.420377" quat="0.888813 -0.150555 0.390957 -0.185735" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.11282 0.05 0.001" pos="-0.29948 -0.638095 0.666354" quat="0.566276 0.0367074 -0.141618 -0.811128" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0408208 0.015 0.001" pos="0.0314396 -0.338789 0.675827" quat="0.947309 -0.192551 -0.248073 0.0631652" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.064215 0.026191 0.001" pos="-0.145168 -0.509302 0.690378" quat="0.957518 0.0648435 -0.275452 -0.0555008" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0662257 0.0257783 0.001" pos="0.0116997 -0.951423 0.442953" quat="0.865232 0.378697 -0.0531187 -0.324254" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0598429 0.0189296 0.001" pos="-0.214651 -0.456861 0.654802" quat="0.76327 -0.0620715 -0.387017 0.513599" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0786325 0.03412 0.001" pos="-0.345136 -0.645972 0.51585" quat="0.0545839 -0.202955 -0.0603823 0.975799" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.110052 0.0448324 0.001" pos="-0.328036 -0.396037 0.532934" quat="0.343462 -0.277989 0.274383 0.85409" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0836519 0.0336928 0.001" pos="-0.313564 -0.668399 0.557017" quat="0.155668 0.223481 0.307799 -0.911638" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0799014 0.0294361 0.001" pos="-0.238876 -0.741666 0.578407" quat="0.392282 -0.258085 0.392656 -0.790777" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0737075 0.0320395 0.001" pos="-0.101972 -0.894148 0.395107" quat="0.437227 0.101521 0.714671 -0.536443" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.112121 0.0370823 0.001" pos="0.0416396 -0.687237 0.708693" quat="0.586885 -0.185013 0.0531744 -0.786453" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0779759 0.0250493 0.001" pos="0.162473 -0.405306 0.686694" quat="0.871997 0.281221 0.0938637 0.38952" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0872638 0.0303479 0.001" pos="-0.26627 -0.594203 0.633875" quat="0.568053 0.175726 -0.406364 0.693761" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0740976 0.0284574 0.001" pos="0.0639173 -0.44093 0.725114" quat="0.732699 -0.23886 -0.560411 -0.303377" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0601756 0.0184621 0.001" pos="-0.229227 -0.443145 0.679742" quat="0.617729 0.455088 -0.407737 0.495031" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0439858 0.0191049 0.001" pos="-0.154851 -0.774015 0.599804" quat="0.807699 -0.322624 0.134084 -0.474929" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.081707 0.0362552 0.001" pos="0.156575 -0.533379 0.623348" quat="0.942615 -0.0151905 0.00436929 -0.333508" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0616088 0.0209365 0.001" pos="-0.222923 -0.5837 0.592324" quat="0.627068 0.0949788 0.0716948 0.769821" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.102415 0.0327503 0.001" pos="-0.253683 -0.621389 0.678401" quat="0.766823 0.122362 -0.536444 0.33051" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0410016 0.015 0.001" pos="-0.170817 -0.469991 0.699478" quat="0.933632 -0.228159 -0.237773 0.140496" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.100105 0.0339088 0.001" pos="-0.00820139 -0.363725 0.771968" quat="0.111442 -0.503278 -0.0920979 -0.851945" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0461081 0.0181798 0.001" pos="-0.277569 -0.727213 0.598214" quat="0.737683 -0.17306 -0.0270692 -0.652029" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0925695 0.0282729 0.001" pos="-0.191659 -0.392064 0.554956" quat="0.762226 0.182531 0.314953 0.535256" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.120569 0.0401945 0.001" pos="-0.0290626 -0.459888 0.703933" quat="0.0623941 0.286674 -0.0437473 0.954993" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0758286 0.0247991 0.001" pos="0.0625652 -0.55283 0.74145" quat="0.269032 0.55486 0.224333 0.754604" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0997731 0.0440297 0.001" pos="-0.168055 -0.566036 0.619497" quat="0.727283 -0.128813 -0.432486 0.51713" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.120458 0.05 0.001" pos="-0.165239 -0.943734 0.46074" quat="0.270539 -0.00874208 0.0102548 -0.962615" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.069296 0.0277874 0.001" pos="0.11944 -0.393702 0.691045" quat="0.784406 -0.130072 -0.219623 0.565291" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0694756 0.0305241 0.001" pos="0.0301702 -0.499593 0.717702" quat="0.174189 -0.276268 -0.0312503 -0.944647" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.105672 0.0436679 0.001" pos="-0.02929 -0.600484 0.716751" quat="0.0279102 0.170024 0.147538 0.973933" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0983566 0.0435857 0.001" pos="-0.304947 -0.644143 0.528606" quat="0.181265 -0.231757 0.411257 0.862728" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0440083 0.015 0.001" pos="-0.236055 -0.721298 0.550296" quat="0.41052 0.269727 0.0952681 0.86582" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0471281 0.0211005 0.001" pos="0.0508415 -0.568817 0.697569" quat="0.253595 0.395188 0.130663 0.87318" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0917747 0.0308685 0.001" pos="0.026898 -0.960345 0.422389" quat="0.613378 0.511355 0.153898 -0.581892" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.122722 0.0397092 0.001" pos="0.216116 -0.621277 0.643794" quat="0.902469 0.384461 -0.16459 -0.1032" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0518756 0.0168275 0.001" pos="0.137729 -0.64415 0.658917" quat="0.927474 -0.170938 0.0518606 -0.328455" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0513005 0.0228788 0.001" pos="-0.270624 -0.59812 0.55522" quat="0.537733 -0.156346 -0.107348 0.821508" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0928785 0.0346749 0.001" pos="-0.173564 -0.814529 0.6201" quat="0.77786 -0.23147 -0.419572 -0.406589" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.073076 0.0260496 0.001" pos="-0.249109 -0.691275 0.658491" quat="0.844348 0.0083364 -0.515827 -0.144668" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0718019 0.0243099 0.001" pos="-0.242396 -0.726651 0.556977" quat="0.369097 0.143662 -0.202798 -0.895546" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.077028 0.0276477 0.001" pos="-0.243708 -0.823791 0.471952" quat="0.427726 0.205113 0.146447 -0.868063" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.110523 0.0464389 0.001" pos="-0.342737 -0.584777 0.602333" quat="0.277522 0.124688 0.0257019 -0.952247" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.092826 0.0326221 0.001" pos="-0.168855 -0.770211 0.598681" quat="0.596406 0.345266 -0.615733 0.382051" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.106304 0.0351979 0.001" pos="-0.328816 -0.803476 0.477996" quat="0.640182 0.183621 -0.0487491 -0.744361" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.100053 0.0398766 0.001" pos="-0.195329 -0.871018 0.499991" quat="0.662503 -0.0956977 0.154695 -0.726637" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.108273 0.0473911 0.001" pos="-0.229854 -0.620679 0.719386" quat="0.725732 -0.26678 -0.141162 -0.618235" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0485892 0.0202143 0.001" pos="-0.1882 -0.846749 0.47146" quat="0.635945 0.196109 0.224428 -0.711861" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.122117 0.0412198 0.001" pos="-0.00784825 -0.940116 0.383656" quat="0.479039 0.562496 0.0179927 -0.673644" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.049309 0.0212624 0.001" pos="-0.168451 -0.771976 0.570778" quat="0.707528 -0.377681 -0.451532 -0.391" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0842075 0.0304732 0.001" pos="0.120476 -0.473492 0.716809" quat="0.806834 -0.171174 -0.236807 0.51346" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0930174 0.0336646 0.001" pos="-0.295828 -0.449506 0.521232" quat="0.210219 -0.33005 0.0625611 0.918129" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.120851 0.05 0.001" pos="-0.252701 -0.479322 0.734063" quat="0.500293 -0.420797 -0.55374 -0.515761" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0588185 0.0248056 0.001" pos="0.145438 -0.607658 0.654487" quat="0.94071 -0.0530453 -0.155605 -0.296713" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.10386 0.0421368 0.001" pos="-0.11929 -0.814291 0.578707" quat="0.843578 -0.133513 0.0737105 -0.514895" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.088721 0.0359896 0.001" pos="-0.013151 -0.597871 0.698083" quat="0.0161389 0.162097 0.163408 0.973017" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0468076 0.0169271 0.001" pos="-0.239688 -0.43255 0.55647" quat="0.566335 -0.279807 0.176228 0.754928" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0650208 0.0252977 0.001" pos="-0.19404 -0.566912 0.67892" quat="0.738087 -0.217571 -0.191048 -0.609419" material="leaf"/>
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
    <body name="avocado" pos="0.0161083 -0.351881 0.59078" quat="0.995065 -0.0718392 0.0684491 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0218892 0.0218892 0.0355609" pos="0 0 -0.00287583" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.019786 0.019786 0.0346548" pos="0 0 0.00378191" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0364367 0.000100163 0.00141049 0.0539626" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000100163 0.00141049 0.0539626 0.000400651 0.00564196 0.0714885" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.000400651 0.00564196 0.0714885 0.000901466 0.0126944 0.0890143" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.00283143 0.0398053 0.563505" xyaxes="-0.997668 -0.0682481 0 -0.00977473 0.14289 0.98969" fovy="69.4"/>
  </worldbody>
</mujoco>
