<mujoco model="hard-v2-113">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.255128" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.255128 0.0684604 -0.573469 0.404887" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0684604 -0.573469 0.404887 0.169717 -0.600618 0.440803" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.169717 -0.600618 0.440803 0.240066 -0.599577 0.443078" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.169717 -0.600618 0.440803 0.241316 -0.637466 0.447194" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.169717 -0.600618 0.440803 0.224318 -0.588726 0.493095" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.0684604 -0.573469 0.404887 0.175724 -0.606335 0.440257" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.175724 -0.606335 0.440257 0.232608 -0.594948 0.4807" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.175724 -0.606335 0.440257 0.236957 -0.632575 0.485938" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0684604 -0.573469 0.404887 0.0467293 -0.624754 0.518372" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.0467293 -0.624754 0.518372 0.0563341 -0.637345 0.598635" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.0467293 -0.624754 0.518372 0.0624166 -0.641972 0.609301" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.0467293 -0.624754 0.518372 0.066033 -0.643188 0.594928" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.255128 -0.017074 -0.394353 0.508929" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="-0.017074 -0.394353 0.508929 -0.0757688 -0.25492 0.622143" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="-0.017074 -0.394353 0.508929 -0.0100235 -0.248012 0.632585" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.012" fromto="0.01 -0.5 0.255128 -0.0773083 -0.56493 0.443965" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="-0.0773083 -0.56493 0.443965 -0.132999 -0.529778 0.586659" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.132999 -0.529778 0.586659 -0.204264 -0.53611 0.664897" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.132999 -0.529778 0.586659 -0.202387 -0.561921 0.67762" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.132999 -0.529778 0.586659 -0.15674 -0.541465 0.695799" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="-0.0773083 -0.56493 0.443965 -0.186114 -0.601845 0.5114" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.006" fromto="-0.186114 -0.601845 0.5114 -0.270632 -0.579336 0.554361" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="-0.186114 -0.601845 0.5114 -0.288403 -0.603055 0.51784" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.003" fromto="0.01 -0.5 0.255128 0.0416684 -0.385823 0.711836" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0686351 0.0288655 0.001" pos="0.297262 -0.599682 0.453674" quat="0.943258 -0.215286 0.252541 -0.0118" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0481734 0.015 0.001" pos="0.0491336 -0.584318 0.601295" quat="0.626091 0.172952 -0.233112 0.72371" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0906765 0.0301734 0.001" pos="0.0832454 -0.313916 0.6033" quat="0.885764 0.418452 -0.139303 0.144618" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0637269 0.0251825 0.001" pos="-0.0754226 -0.257033 0.574267" quat="0.316556 -0.0359899 0.129313 0.939029" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.103524 0.0375797 0.001" pos="0.227879 -0.474556 0.50312" quat="0.729545 0.151221 0.0275536 0.666436" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0925747 0.031035 0.001" pos="0.307911 -0.642325 0.425975" quat="0.941911 0.0872173 0.213633 -0.244046" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0799613 0.0262788 0.001" pos="-0.341631 -0.529167 0.544768" quat="0.449148 0.134183 -0.052238 0.881778" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0415521 0.0153055 0.001" pos="-0.0228155 -0.248587 0.562641" quat="0.623219 -0.13677 0.264943 0.722978" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.046551 0.0172725 0.001" pos="0.0200071 -0.680541 0.597666" quat="0.371234 -0.140353 -0.0487872 -0.916573" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.083849 0.0270183 0.001" pos="0.269374 -0.675585 0.361889" quat="0.683841 0.43541 0.314594 -0.493772" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.100528 0.0334277 0.001" pos="-0.175184 -0.273117 0.581534" quat="0.078344 -0.0419233 0.198646 0.976035" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.117702 0.0437392 0.001" pos="0.217986 -0.55375 0.570453" quat="0.651889 0.401095 -0.327751 0.553843" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.12041 0.0409653 0.001" pos="-0.35093 -0.691818 0.436926" quat="0.39917 0.331334 0.0396282 -0.853997" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.111776 0.0432831 0.001" pos="-0.200539 -0.261337 0.643669" quat="0.0302509 -0.0836396 -0.0570425 -0.994402" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0999831 0.0311673 0.001" pos="0.0235051 -0.171303 0.559801" quat="0.777886 -0.209508 0.182917 0.563508" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0412803 0.0158832 0.001" pos="0.0389569 -0.689662 0.5851" quat="0.545049 -0.0595189 -0.0481836 -0.834899" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0795829 0.0297656 0.001" pos="-0.343655 -0.654561 0.574763" quat="0.338619 -0.305376 -0.0901639 -0.885411" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0802675 0.0254268 0.001" pos="-0.0865842 -0.478233 0.69446" quat="0.753652 0.496284 -0.0368058 0.429366" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.117222 0.0438903 0.001" pos="-0.0949762 -0.652641 0.731962" quat="0.820247 0.246488 -0.294176 -0.424145" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0990785 0.0371736 0.001" pos="-0.346246 -0.508866 0.489617" quat="0.422856 -0.260138 -0.223479 0.838796" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.093586 0.0336679 0.001" pos="-0.142187 -0.506214 0.735026" quat="0.802006 -0.0528761 -0.557693 0.20729" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.106776 0.0373252 0.001" pos="-0.0978824 -0.281357 0.499488" quat="0.389967 -0.100655 0.135824 0.905178" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.123155 0.0438887 0.001" pos="-0.351198 -0.673429 0.416889" quat="0.349247 0.388286 0.10525 -0.846276" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0911411 0.0298798 0.001" pos="0.296164 -0.55253 0.513662" quat="0.795002 0.417237 0.0403139 0.438474" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.10624 0.0417323 0.001" pos="0.172498 -0.588397 0.613957" quat="0.950647 0.187988 -0.0342108 0.244458" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0490284 0.0189202 0.001" pos="-0.0412088 -0.207002 0.603433" quat="0.858235 -0.12258 0.058452 0.494965" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0920088 0.0329937 0.001" pos="0.290318 -0.555902 0.538134" quat="0.858966 -0.107321 -0.330888 0.375731" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.118441 0.0491599 0.001" pos="0.0571845 -0.516465 0.63642" quat="0.70559 0.0600489 -0.261259 0.655958" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0651605 0.0225549 0.001" pos="0.1979 -0.541764 0.514288" quat="0.672812 0.0998908 -0.410527 0.6073" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.118793 0.0436148 0.001" pos="0.182069 -0.587137 0.633321" quat="0.937531 -0.261131 -0.145353 0.178096" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0906447 0.0380309 0.001" pos="0.00108952 -0.160374 0.574647" quat="0.742943 0.025134 0.387533 0.54518" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0468073 0.0187798 0.001" pos="0.268791 -0.638187 0.404293" quat="0.852663 0.0730614 0.334135 -0.394946" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0688108 0.0209791 0.001" pos="-0.0833078 -0.300026 0.538793" quat="0.262203 -0.150276 -0.294268 0.906682" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.106116 0.046192 0.001" pos="0.179426 -0.580362 0.601088" quat="0.0134455 0.585523 0.0509381 0.808942" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0798056 0.032183 0.001" pos="0.0777027 -0.233404 0.665431" quat="0.939561 0.282647 -0.146449 0.126051" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0493324 0.0192731 0.001" pos="-0.0972605 -0.306837 0.534743" quat="0.279936 -0.059917 0.525553 0.801149" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.123308 0.0390507 0.001" pos="0.0283794 -0.185757 0.678655" quat="0.933882 -0.0345442 -0.235202 0.267116" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0523383 0.01964 0.001" pos="-0.32098 -0.616131 0.52895" quat="0.322759 0.148286 0.161582 -0.920722" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.112195 0.0400166 0.001" pos="0.172206 -0.712247 0.583233" quat="0.957675 0.0148495 0.0436015 -0.284143" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0963532 0.0368336 0.001" pos="0.21545 -0.605748 0.581144" quat="0.423174 0.558727 -0.330493 0.632077" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0789213 0.0274423 0.001" pos="-0.0404599 -0.178192 0.581134" quat="0.555322 -0.17655 0.192166 0.789632" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0745568 0.0334305 0.001" pos="0.0621228 -0.561929 0.64947" quat="0.664785 -0.237532 -0.51215 0.489227" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0536311 0.0176861 0.001" pos="-0.243761 -0.529171 0.634259" quat="0.131614 -0.154252 -0.270988 0.940983" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0757179 0.0254409 0.001" pos="0.279561 -0.528253 0.455833" quat="0.887101 -0.167573 0.143532 0.405425" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.123798 0.047816 0.001" pos="-0.0594515 -0.160793 0.529864" quat="0.649089 -0.31848 0.0677263 0.687508" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0676973 0.0236093 0.001" pos="0.206819 -0.526834 0.545077" quat="0.562333 0.279252 -0.183247 0.756453" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0523759 0.0199885 0.001" pos="-0.320425 -0.618605 0.53176" quat="0.359064 0.0242453 0.409115 -0.838517" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0817901 0.0295613 0.001" pos="-0.325878 -0.685775 0.503193" quat="0.498015 0.0610606 0.0390698 -0.864133" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0561583 0.0234704 0.001" pos="-0.211124 -0.509561 0.590606" quat="0.196206 -0.0876073 0.0588629 0.974866" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0497992 0.0178336 0.001" pos="-0.177954 -0.545576 0.735367" quat="0.715853 0.419626 -0.386411 0.402685" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0892672 0.0350967 0.001" pos="0.0138115 -0.731175 0.614742" quat="0.54414 -4.32168e-05 -0.141878 -0.826912" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0775756 0.0264687 0.001" pos="0.224264 -0.599164 0.572803" quat="0.0722554 -0.670606 -0.0454409 -0.736887" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0713136 0.0268951 0.001" pos="0.123803 -0.701731 0.605558" quat="0.844312 -0.381072 0.162149 -0.340041" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0891246 0.0271819 0.001" pos="0.271848 -0.554192 0.533499" quat="0.827184 -0.210812 -0.412349 0.318266" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.105504 0.0354329 0.001" pos="0.214514 -0.667347 0.599113" quat="0.520621 -0.368554 -0.470175 -0.609964" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0497924 0.0207448 0.001" pos="0.266345 -0.631512 0.391453" quat="0.874247 -0.0318663 0.483642 0.0276923" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0616527 0.0225692 0.001" pos="0.286056 -0.565071 0.454307" quat="0.878255 0.362465 0.308111 0.0485278" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0975595 0.0396203 0.001" pos="0.174561 -0.63898 0.618485" quat="0.990837 -0.128055 -0.0422019 0.00795944" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0413269 0.0183091 0.001" pos="-0.166442 -0.538304 0.706887" quat="0.808825 0.155697 -0.496365 0.274194" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0699079 0.0289668 0.001" pos="-0.30565 -0.511502 0.517189" quat="0.423699 -0.338037 -0.14393 0.827945" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.09475 0.0326634 0.001" pos="-0.244149 -0.472928 0.726419" quat="0.495031 -0.254336 -0.688222 0.465411" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0987851 0.0306577 0.001" pos="0.217465 -0.551274 0.584673" quat="0.611818 0.243173 -0.537222 0.527198" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0536353 0.0225543 0.001" pos="0.22867 -0.692573 0.464129" quat="0.750384 -0.0572853 0.134938 -0.644541" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.112859 0.05 0.001" pos="-0.366916 -0.57384 0.614433" quat="-0.160578 0.408885 0.556397 0.705301" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0598235 0.0253153 0.001" pos="-0.250762 -0.527597 0.609523" quat="0.0175952 -0.231688 -0.120338 0.965158" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.061168 0.018711 0.001" pos="0.0667611 -0.711193 0.595584" quat="0.696099 0.300548 -0.298726 -0.579551" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.05729 0.0207694 0.001" pos="0.12474 -0.672853 0.570111" quat="0.967722 -0.0459709 0.0554786 -0.241502" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0570721 0.0197683 0.001" pos="-0.14111 -0.566392 0.706065" quat="0.786702 0.376385 -0.480309 0.0934771" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.10189 0.043869 0.001" pos="0.171978 -0.631074 0.61446" quat="0.942326 -0.326637 -0.0729379 0.00318224" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0625853 0.0199588 0.001" pos="-0.0119346 -0.635451 0.616708" quat="0.0511797 0.218277 -0.179976 0.957781" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0606785 0.0195943 0.001" pos="0.248516 -0.710118 0.464926" quat="0.741991 -0.0534545 -0.111118 -0.658972" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0759972 0.0324748 0.001" pos="0.304891 -0.591964 0.425502" quat="0.931757 0.170287 0.318101 -0.04054" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.057322 0.0256992 0.001" pos="-0.150927 -0.609268 0.67052" quat="0.593443 0.367187 -0.458158 -0.550537" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0516154 0.018267 0.001" pos="0.0397191 -0.251608 0.676748" quat="0.907937 0.221373 -0.351443 0.0559573" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.119574 0.0493744 0.001" pos="-0.324571 -0.690354 0.573998" quat="0.418051 -0.183181 0.101812 -0.883919" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0688179 0.0229358 0.001" pos="0.220098 -0.639079 0.559969" quat="0.689063 -0.00426051 -0.57622 -0.439481" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0675441 0.0302285 0.001" pos="-0.278351 -0.510443 0.520373" quat="0.456465 -0.355513 -0.278105 0.766751" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0638759 0.0254542 0.001" pos="0.244234 -0.535381 0.4559" quat="0.594875 0.64591 0.27511 0.391457" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0472953 0.0168287 0.001" pos="-0.193556 -0.594166 0.654765" quat="0.630943 -0.130463 -0.0102491 -0.764713" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.103412 0.0369266 0.001" pos="-0.35153 -0.68031 0.576684" quat="0.436307 -0.157483 -0.267259 -0.844635" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0818182 0.0263239 0.001" pos="-0.0249984 -0.656948 0.648135" quat="0.179785 -0.12743 -0.539538 -0.812611" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0984247 0.0346383 0.001" pos="0.148055 -0.570156 0.621426" quat="0.801881 0.469478 0.0587802 0.36486" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0880968 0.0395954 0.001" pos="0.16244 -0.666742 0.61257" quat="0.971923 -0.201149 0.00889145 -0.121762" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0910694 0.0379854 0.001" pos="0.106888 -0.738268 0.609061" quat="0.835977 0.1038 -0.0650631 -0.534916" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0720776 0.0280468 0.001" pos="-0.276463 -0.498554 0.541052" quat="0.601417 0.154193 0.249131 0.743274" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0846533 0.030638 0.001" pos="0.080086 -0.305884 0.590244" quat="0.960357 0.221588 -0.099132 0.137059" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0518444 0.0161785 0.001" pos="0.275777 -0.638196 0.389922" quat="0.870487 -0.00473455 0.492155 -0.00359377" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0728386 0.0285408 0.001" pos="0.234715 -0.656314 0.548129" quat="0.682551 -0.306477 -0.172129 -0.640756" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0653214 0.0208631 0.001" pos="0.297131 -0.58676 0.46659" quat="0.938905 0.169689 0.14701 0.260865" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0409634 0.015 0.001" pos="0.098678 -0.601324 0.612637" quat="0.873684 0.168346 -0.0950695 0.446428" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0492229 0.0162732 0.001" pos="-0.102218 -0.561562 0.72315" quat="0.837385 -0.472503 -0.112907 -0.250557" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0744991 0.0251666 0.001" pos="0.28288 -0.600375 0.496483" quat="0.931844 -0.138402 -0.323527 0.0885605" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.116801 0.0365187 0.001" pos="-0.312677 -0.475817 0.620367" quat="0.259816 -0.145678 0.119133 0.947144" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.120734 0.0481687 0.001" pos="-0.352097 -0.703493 0.452425" quat="0.338322 0.388473 -0.234394 -0.824431" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.110183 0.0385405 0.001" pos="0.202055 -0.640301 0.604193" quat="0.62708 -0.149989 -0.602099 -0.470904" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0401499 0.0177801 0.001" pos="-0.219091 -0.613123 0.66638" quat="0.553247 -0.199913 0.426501 -0.687059" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0451046 0.0187996 0.001" pos="-0.257103 -0.522218 0.639844" quat="0.202658 -0.139193 0.432617 0.867408" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0608416 0.0183874 0.001" pos="0.285046 -0.60356 0.453328" quat="0.963028 0.0897976 0.226605 -0.114735" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0953165 0.034135 0.001" pos="-0.0113064 -0.279476 0.734559" quat="0.663696 -0.234748 -0.598511 -0.382342" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0793132 0.0256796 0.001" pos="-0.0254996 -0.189909 0.585774" quat="0.846747 -0.129191 0.0750189 0.51059" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.062037 0.0244945 0.001" pos="-0.147121 -0.552778 0.703612" quat="0.815929 -0.174939 -0.487873 -0.256195" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.107797 0.0477982 0.001" pos="-0.0454627 -0.501497 0.709485" quat="0.88458 0.359782 -0.181431 0.234856" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0903181 0.0371263 0.001" pos="0.20328 -0.517088 0.529026" quat="0.619955 0.297446 -0.158635 0.708531" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.101158 0.0314964 0.001" pos="-0.226306 -0.519113 0.620732" quat="0.528266 0.455998 -0.128726 0.704579" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.103529 0.0368681 0.001" pos="-0.291984 -0.568408 0.598257" quat="0.129601 0.237455 -0.0710071 -0.960092" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0511634 0.0157957 0.001" pos="-0.240361 -0.599561 0.642367" quat="0.399305 0.0154683 0.461349 -0.792132" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0744469 0.0295578 0.001" pos="0.0736852 -0.242052 0.631608" quat="0.985783 -0.0351833 -0.0897857 0.137594" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0444838 0.0192691 0.001" pos="0.226857 -0.684054 0.513977" quat="0.549077 -0.337065 0.0396166 -0.763762" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.100912 0.0370605 0.001" pos="0.261106 -0.482603 0.482116" quat="0.692557 0.378544 0.287703 0.542491" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0700473 0.0299053 0.001" pos="-0.321976 -0.60509 0.441642" quat="-0.192839 0.487406 -0.334999 -0.782958" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0496781 0.0220315 0.001" pos="0.251217 -0.69362 0.470017" quat="0.712063 0.321245 -0.104816 -0.615452" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0627308 0.0225477 0.001" pos="0.242472 -0.532754 0.446647" quat="0.55056 0.681912 0.459149 0.145126" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.117435 0.0375565 0.001" pos="-0.153802 -0.330825 0.671834" quat="0.151518 -0.336907 -0.0526502 -0.927774" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0541442 0.0232093 0.001" pos="-0.262533 -0.549969 0.610193" quat="0.586661 0.37223 -0.358193 0.623675" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0701075 0.0217179 0.001" pos="-0.151474 -0.551377 0.737607" quat="0.84635 0.1174 -0.508607 0.105963" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0447698 0.0196793 0.001" pos="0.228242 -0.645208 0.48356" quat="0.823471 0.230891 -0.259832 -0.44841" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.068276 0.0222961 0.001" pos="-0.327282 -0.64013 0.5489" quat="0.387391 -0.0989837 0.305442 -0.864196" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.066507 0.0296874 0.001" pos="0.14131 -0.613539 0.604812" quat="0.953237 -0.230482 -0.10368 0.165735" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0417072 0.0158635 0.001" pos="0.118883 -0.645811 0.612836" quat="0.998753 -0.0192816 -0.0305416 -0.0344767" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0864362 0.0312521 0.001" pos="-0.328546 -0.521033 0.485595" quat="0.473815 -0.157632 0.0405163 0.865454" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.106641 0.0450654 0.001" pos="-0.154146 -0.513155 0.771015" quat="0.809739 0.0204458 -0.536432 0.236951" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0485917 0.0175933 0.001" pos="0.232869 -0.590494 0.401235" quat="0.887108 -0.244194 0.294802 0.257878" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0485528 0.0173793 0.001" pos="-0.0615704 -0.275068 0.673613" quat="0.751458 -0.0361175 -0.651499 -0.097752" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.103683 0.0332188 0.001" pos="-0.139997 -0.652734 0.695993" quat="0.776413 -0.258124 -0.0675716 -0.570954" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.111635 0.049678 0.001" pos="-0.307876 -0.70341 0.54892" quat="0.477715 0.040405 -0.350398 -0.804597" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.110826 0.0493814 0.001" pos="0.302366 -0.505381 0.426443" quat="0.856802 -0.207583 0.142626 0.449954" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0932981 0.0312217 0.001" pos="0.166402 -0.635106 0.595304" quat="0.99903 -0.0125519 -0.0406584 0.011297" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0455186 0.0200686 0.001" pos="0.0174582 -0.243476 0.570677" quat="0.812996 -0.286746 0.106334 0.495488" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.115837 0.05 0.001" pos="0.292634 -0.734218 0.425215" quat="0.821836 0.19328 0.162232 -0.510792" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.119913 0.0464332 0.001" pos="0.338655 -0.638894 0.44199" quat="0.921215 0.274053 0.133723 -0.24161" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.100572 0.0414162 0.001" pos="0.246043 -0.706251 0.518181" quat="0.778662 -0.185271 -0.282366 -0.528799" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.102903 0.0452588 0.001" pos="0.14553 -0.562283 0.624981" quat="0.914784 0.05028 -0.128117 0.379774" material="leaf"/>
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
    <body name="avocado" pos="0.0245279 -0.367256 0.597951" quat="0.999683 -0.00196241 0.025117 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0220341 0.0220341 0.0253826" pos="0 0 -0.0084952" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0149383 0.0149383 0.022706" pos="0 0 0.0111718" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0318778 0.00126685 -0.00211285 0.0594279" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00126685 -0.00211285 0.0594279 0.0050674 -0.00845141 0.086978" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.0050674 -0.00845141 0.086978 0.0114017 -0.0190157 0.114528" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0304948 -0.0672712 0.578543" xyaxes="-0.998844 0.0480663 0 0.0027548 0.0572462 0.998356" fovy="69.4"/>
  </worldbody>
</mujoco>
