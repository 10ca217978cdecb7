<mujoco model="hard-v2-236">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.264101" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.264101 0.0915681 -0.525755 0.400224" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0915681 -0.525755 0.400224 0.183685 -0.529111 0.45044" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.183685 -0.529111 0.45044 0.23892 -0.495849 0.481435" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.183685 -0.529111 0.45044 0.247855 -0.548929 0.483729" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.183685 -0.529111 0.45044 0.255217 -0.509723 0.460941" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.0915681 -0.525755 0.400224 0.0972944 -0.49009 0.493772" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.0972944 -0.49009 0.493772 0.111756 -0.431478 0.542684" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.0972944 -0.49009 0.493772 0.135802 -0.475286 0.553743" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0915681 -0.525755 0.400224 0.186265 -0.505052 0.426507" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.186265 -0.505052 0.426507 0.256022 -0.50933 0.440992" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.186265 -0.505052 0.426507 0.231045 -0.459885 0.435204" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.264101 -0.000929634 -0.473964 0.439766" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="-0.000929634 -0.473964 0.439766 0.0453973 -0.411678 0.523362" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="0.0453973 -0.411678 0.523362 0.0703361 -0.347492 0.540019" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.0453973 -0.411678 0.523362 0.0440189 -0.333972 0.56606" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00848528" fromto="-0.000929634 -0.473964 0.439766 0.00590486 -0.476718 0.561523" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.00590486 -0.476718 0.561523 -0.0296925 -0.463539 0.628849" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.00590486 -0.476718 0.561523 -0.0173339 -0.472145 0.647294" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.00590486 -0.476718 0.561523 0.0129755 -0.497094 0.652194" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.264101 -0.0720966 -0.591686 0.437629" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="-0.0720966 -0.591686 0.437629 -0.142724 -0.558423 0.571139" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.142724 -0.558423 0.571139 -0.150356 -0.519722 0.67475" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.142724 -0.558423 0.571139 -0.18437 -0.583484 0.656043" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.142724 -0.558423 0.571139 -0.144216 -0.515067 0.659603" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="-0.0720966 -0.591686 0.437629 -0.209898 -0.626763 0.490237" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.209898 -0.626763 0.490237 -0.313039 -0.608748 0.504704" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.209898 -0.626763 0.490237 -0.268153 -0.6462 0.565997" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.209898 -0.626763 0.490237 -0.302938 -0.612916 0.514397" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.264101 0.0559026 -0.622457 0.421331" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00848528" fromto="0.0559026 -0.622457 0.421331 0.16608 -0.698417 0.438755" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.16608 -0.698417 0.438755 0.221896 -0.737469 0.501033" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.16608 -0.698417 0.438755 0.259661 -0.717295 0.424564" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.16608 -0.698417 0.438755 0.253342 -0.730058 0.425662" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00848528" fromto="0.0559026 -0.622457 0.421331 0.141718 -0.741055 0.445438" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.006" fromto="0.141718 -0.741055 0.445438 0.206423 -0.779005 0.505946" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.006" fromto="0.141718 -0.741055 0.445438 0.223763 -0.781441 0.460862" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.003" fromto="0.01 -0.5 0.264101 0.011001 -0.393962 0.6858" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0845731 0.0374955 0.001" pos="0.154474 -0.796285 0.522826" quat="0.520765 -0.0944634 -0.322005 -0.784979" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0824852 0.0249343 0.001" pos="0.138066 -0.329175 0.607699" quat="0.894047 -0.219237 -0.390549 0.00930807" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.112072 0.0461232 0.001" pos="0.22115 -0.502463 0.590363" quat="0.712849 -0.202646 -0.659952 -0.123471" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.112495 0.0413221 0.001" pos="0.0687292 -0.420273 0.684451" quat="0.876901 0.247317 -0.285232 0.297525" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0558271 0.0172512 0.001" pos="0.042422 -0.480572 0.684371" quat="0.943113 0.179946 -0.279395 -0.00976519" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.076062 0.0288177 0.001" pos="0.306727 -0.652886 0.390793" quat="0.816188 -0.376136 0.0348544 0.4372" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.124351 0.0388792 0.001" pos="0.175411 -0.909016 0.503334" quat="0.643114 -0.152515 0.120253 -0.740731" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0868558 0.0298105 0.001" pos="-0.334387 -0.625308 0.603389" quat="0.278494 -0.461815 -0.348298 -0.766718" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.116739 0.047957 0.001" pos="0.186321 -0.322569 0.485849" quat="0.971824 -0.0140452 0.20689 0.11206" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0860755 0.0278139 0.001" pos="-0.372538 -0.678323 0.540614" quat="0.347378 -0.245851 0.114045 -0.897708" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0548891 0.0171142 0.001" pos="0.230723 -0.735244 0.554721" quat="0.818368 0.0641708 -0.39397 0.413453" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0759685 0.0274891 0.001" pos="-0.2105 -0.453055 0.653583" quat="0.367704 0.0216337 0.144023 0.918468" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0844782 0.0375399 0.001" pos="-0.235193 -0.565508 0.598797" quat="0.521136 0.503748 -0.000551393 0.688952" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0723823 0.0247277 0.001" pos="-0.224424 -0.500144 0.63321" quat="0.193398 0.0162004 -0.176301 0.965014" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0508438 0.0168695 0.001" pos="0.22887 -0.427545 0.483539" quat="0.745499 0.015851 -0.501932 0.438229" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.107203 0.0445027 0.001" pos="0.10901 -0.264128 0.496" quat="0.798122 0.35782 0.427483 0.228526" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0619346 0.0186079 0.001" pos="-0.0903478 -0.507988 0.621641" quat="0.294065 -0.0287528 0.132838 -0.946072" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0827773 0.025287 0.001" pos="-0.0453456 -0.295054 0.572018" quat="0.185922 0.0918058 0.29285 0.933404" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0826372 0.0292105 0.001" pos="0.214402 -0.398065 0.368888" quat="0.68331 -0.0847549 0.405565 0.601182" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0746801 0.0252401 0.001" pos="0.208757 -0.378974 0.407339" quat="0.621782 0.0148187 0.263955 0.737221" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.106401 0.0388813 0.001" pos="0.315106 -0.74522 0.430653" quat="0.934348 0.257536 0.207417 -0.132848" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.102942 0.0352998 0.001" pos="-0.36898 -0.596188 0.535853" quat="0.236976 -0.0461465 0.280027 0.929138" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0810333 0.0269548 0.001" pos="-0.347953 -0.554144 0.453226" quat="0.434447 -0.277284 0.201482 0.832931" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0656588 0.0232309 0.001" pos="0.110679 -0.303568 0.543896" quat="0.940864 -0.163082 0.0490908 0.292863" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.07494 0.0311715 0.001" pos="0.270364 -0.45486 0.412527" quat="0.826899 0.242091 0.472038 0.186575" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.117005 0.0473166 0.001" pos="0.0269761 -0.354906 0.68873" quat="0.816494 0.0342319 -0.169126 0.550965" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0718863 0.0217685 0.001" pos="0.249842 -0.435101 0.358399" quat="0.807378 -0.0888342 0.502411 0.296365" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0737781 0.0272657 0.001" pos="0.294815 -0.465158 0.503766" quat="0.715689 0.482436 -0.184874 0.469964" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.102505 0.0448742 0.001" pos="0.346692 -0.638347 0.424957" quat="0.894597 0.264624 0.100424 0.345811" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0448284 0.015 0.001" pos="-0.216539 -0.6465 0.589353" quat="0.752372 0.432891 -0.461459 0.183293" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0954838 0.0297652 0.001" pos="0.271568 -0.673313 0.34724" quat="0.793195 -0.361153 0.306787 0.38248" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.114814 0.047728 0.001" pos="0.211873 -0.899966 0.474742" quat="0.451293 -0.572253 0.474943 -0.493245" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0860141 0.0357424 0.001" pos="-0.00480223 -0.369604 0.636742" quat="0.761781 0.0575613 -0.101391 0.637256" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.120806 0.0434255 0.001" pos="0.309187 -0.792387 0.418573" quat="0.836438 0.400462 0.146635 -0.344239" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.056647 0.0174061 0.001" pos="0.193358 -0.495693 0.521238" quat="0.985873 0.018725 0.116251 -0.119116" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0895468 0.0378574 0.001" pos="0.188611 -0.401458 0.509011" quat="0.88054 -0.173179 0.0637369 0.436573" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0947373 0.0334625 0.001" pos="0.0537331 -0.40384 0.684054" quat="0.780595 0.285942 -0.0726013 0.551033" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.101832 0.0332612 0.001" pos="-0.214301 -0.423444 0.66151" quat="0.460141 -0.118182 -0.11965 0.871772" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0619144 0.0268914 0.001" pos="0.257629 -0.799792 0.527437" quat="0.833243 -0.16081 -0.474108 -0.234665" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.119014 0.0491898 0.001" pos="-0.333946 -0.600238 0.382673" quat="0.072589 -0.500361 0.00363262 0.862761" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0995355 0.0387032 0.001" pos="0.165967 -0.762454 0.593101" quat="0.328736 -0.417738 -0.313383 -0.786905" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0539367 0.0222513 0.001" pos="0.265051 -0.76299 0.379901" quat="0.788647 -0.0373563 0.446888 -0.420633" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0478457 0.0179218 0.001" pos="-0.00786352 -0.301325 0.552204" quat="0.242769 -0.168188 -0.194016 0.935486" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0903801 0.0290258 0.001" pos="0.261365 -0.632643 0.39174" quat="0.797416 -0.410957 0.024357 0.441191" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0625974 0.0278906 0.001" pos="0.319817 -0.733697 0.470756" quat="0.912129 -0.23587 -0.27777 -0.187696" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.123655 0.0461534 0.001" pos="0.244816 -0.559471 0.54772" quat="0.940963 0.115367 -0.0251023 -0.317253" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0654554 0.0260722 0.001" pos="-0.116882 -0.598009 0.688067" quat="0.885004 -0.272162 -0.295638 -0.235145" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0653834 0.0253877 0.001" pos="0.293844 -0.525371 0.523087" quat="0.889138 0.0716562 -0.448458 -0.0564316" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0670483 0.0253276 0.001" pos="0.229274 -0.862452 0.449079" quat="0.635161 0.36077 -0.248311 -0.636205" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.101514 0.0341496 0.001" pos="0.265267 -0.800506 0.358108" quat="0.788012 0.0853491 0.326161 -0.515143" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0946422 0.0413261 0.001" pos="0.0792258 -0.474018 0.625143" quat="0.215569 -0.57992 -0.168261 -0.767405" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0533676 0.0173978 0.001" pos="0.303655 -0.557022 0.470467" quat="0.854988 -0.351056 0.0724283 -0.374845" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0960747 0.0383151 0.001" pos="0.167541 -0.817597 0.602571" quat="0.24965 -0.512493 -0.0601801 -0.819393" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.114496 0.0363107 0.001" pos="0.34934 -0.553397 0.450721" quat="0.967016 0.0379956 0.107761 -0.227649" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.116158 0.0411543 0.001" pos="0.0681053 -0.443332 0.706463" quat="0.842412 -0.36422 -0.391815 -0.0645505" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.100638 0.0385757 0.001" pos="-0.0469362 -0.412235 0.697232" quat="0.338593 0.360266 0.194312 0.847234" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0699587 0.0238304 0.001" pos="-0.330682 -0.663786 0.51584" quat="0.186587 0.162126 0.282444 -0.92689" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0753808 0.0313208 0.001" pos="0.219944 -0.73469 0.583547" quat="0.744132 -0.145145 -0.61768 0.20898" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0469815 0.0186311 0.001" pos="-0.310688 -0.66578 0.521266" quat="0.457466 -0.0573786 -0.138854 -0.876443" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0610757 0.0256223 0.001" pos="0.286465 -0.496468 0.440525" quat="0.811249 -0.568541 0.0231412 -0.134541" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0804746 0.0340447 0.001" pos="0.0917345 -0.451745 0.68145" quat="0.829352 -0.473958 -0.262618 0.136276" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.119507 0.05 0.001" pos="0.0440062 -0.432125 0.65888" quat="0.0793733 -0.491788 -0.133389 -0.856768" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0961535 0.0318145 0.001" pos="-0.0420649 -0.358648 0.609528" quat="0.629054 -0.0379748 -0.0505053 0.774789" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.111583 0.0492006 0.001" pos="0.348343 -0.495181 0.415989" quat="0.987893 -0.0550231 0.0804757 -0.120678" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0650962 0.01991 0.001" pos="0.0357959 -0.429063 0.68778" quat="0.766346 0.234885 -0.109719 0.587797" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.111383 0.0340282 0.001" pos="-0.0181655 -0.380486 0.67036" quat="0.609454 0.136844 -0.231629 0.745779" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0943416 0.030894 0.001" pos="-0.257899 -0.648268 0.614044" quat="0.322967 0.171863 -0.0872635 -0.926575" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0642433 0.0263341 0.001" pos="0.285203 -0.789541 0.457863" quat="0.844084 -0.17337 -0.132743 -0.48974" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0491421 0.0155467 0.001" pos="0.255715 -0.787379 0.406496" quat="0.858523 -0.16552 0.484357 0.0306483" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.044504 0.015 0.001" pos="-0.204982 -0.533764 0.634011" quat="0.0256594 0.0934306 0.183561 0.978222" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.114615 0.0498552 0.001" pos="0.292542 -0.617397 0.399144" quat="0.734987 -0.431283 0.39613 -0.341862" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.123218 0.0420302 0.001" pos="-0.147443 -0.619336 0.744343" quat="0.672109 -0.189295 -0.347345 -0.62593" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0672277 0.0300674 0.001" pos="-0.155081 -0.535704 0.716215" quat="0.722247 0.395547 -0.220231 0.522877" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0934727 0.0287982 0.001" pos="0.0159943 -0.58791 0.576419" quat="0.735852 -0.00828474 0.000742164 -0.677091" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0691622 0.0284142 0.001" pos="0.286043 -0.686368 0.512066" quat="0.91644 0.238747 -0.00707488 0.321072" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0521789 0.0232686 0.001" pos="-0.129727 -0.609965 0.675326" quat="0.852979 -0.335287 -0.189141 -0.35247" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0540443 0.0215542 0.001" pos="0.00521795 -0.311103 0.518927" quat="0.317467 -0.339747 -0.134594 0.875027" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.100846 0.0432546 0.001" pos="-0.203703 -0.484849 0.709657" quat="0.617852 0.149769 -0.237351 0.734501" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0403389 0.0160289 0.001" pos="-0.10434 -0.545683 0.675362" quat="0.91025 0.171541 -0.338042 -0.166572" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.111732 0.0393477 0.001" pos="0.177214 -0.379794 0.488256" quat="0.845385 0.210288 0.236678 0.430216" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0919246 0.0394857 0.001" pos="0.286663 -0.549115 0.554275" quat="0.621209 -0.612141 -0.112955 -0.47605" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0693527 0.0212915 0.001" pos="-0.347102 -0.558941 0.44576" quat="0.360643 -0.40992 0.0167117 0.83763" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0653073 0.0219787 0.001" pos="0.131269 -0.338831 0.58755" quat="0.941951 0.0489566 -0.316176 0.101809" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0528729 0.015964 0.001" pos="-0.198602 -0.476141 0.654892" quat="0.310249 -0.0519628 -0.122389 0.941311" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0429769 0.017872 0.001" pos="0.198057 -0.748136 0.552795" quat="-0.0393832 -0.541165 0.228806 -0.808231" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.109682 0.0492752 0.001" pos="-0.260318 -0.546471 0.657487" quat="0.101849 -0.14499 -0.374415 -0.910175" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.109382 0.0424324 0.001" pos="0.34765 -0.546111 0.447929" quat="0.910017 -0.330071 0.201968 -0.148769" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.103607 0.042104 0.001" pos="0.0933195 -0.251296 0.496767" quat="0.815936 -0.205135 0.23572 0.486419" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0720354 0.0239374 0.001" pos="0.204967 -0.494926 0.546121" quat="0.418091 0.57466 -0.257451 0.654741" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0788359 0.024631 0.001" pos="0.274735 -0.75519 0.392539" quat="0.890849 0.214213 0.399946 0.0233304" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0652359 0.0214676 0.001" pos="-0.296305 -0.544787 0.519219" quat="0.566005 -0.0136773 -0.249111 0.785745" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0904193 0.0305388 0.001" pos="0.158504 -0.567867 0.592722" quat="0.791132 0.0574355 -0.313917 -0.521793" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.040083 0.015 0.001" pos="0.129148 -0.44923 0.589151" quat="0.81473 0.0629524 -0.566792 -0.104879" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.10541 0.0337128 0.001" pos="-0.0205584 -0.600211 0.596575" quat="0.599827 0.143788 -0.217789 -0.756373" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0525507 0.0229035 0.001" pos="-0.31031 -0.603441 0.452089" quat="0.285612 -0.376582 0.342 0.812187" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.117424 0.0395283 0.001" pos="0.186186 -0.318267 0.482915" quat="0.945541 -0.208258 0.192964 0.159201" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0499944 0.0189701 0.001" pos="0.00893094 -0.334848 0.50849" quat="0.471319 -0.0450034 0.481288 0.737696" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0596217 0.0264771 0.001" pos="0.2607 -0.728998 0.442967" quat="0.917644 0.261569 0.167867 0.247652" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.104326 0.0375158 0.001" pos="0.220685 -0.417416 0.569494" quat="0.643016 0.100609 -0.482065 0.586533" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.100776 0.0341132 0.001" pos="0.182974 -0.88206 0.477859" quat="0.698415 0.0473729 0.00299711 -0.714117" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0962817 0.0340555 0.001" pos="0.281384 -0.404004 0.474475" quat="0.791592 0.0632969 -0.0307065 0.606987" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0507926 0.0189404 0.001" pos="0.275338 -0.50198 0.40252" quat="0.857619 0.0606325 0.507159 0.0600224" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0904397 0.0284432 0.001" pos="0.273063 -0.732469 0.393112" quat="0.793353 -0.486951 0.177515 0.319309" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0566095 0.0199014 0.001" pos="0.281487 -0.481273 0.402137" quat="0.794423 0.272584 0.537828 0.0730107" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0669881 0.0252672 0.001" pos="0.145495 -0.345405 0.561007" quat="0.987749 -0.0264944 -0.143251 0.0559398" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0771949 0.0322982 0.001" pos="0.286971 -0.73436 0.421359" quat="0.918032 0.226021 0.268376 0.184677" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0858069 0.0343798 0.001" pos="0.180747 -0.872363 0.512118" quat="0.618498 0.179144 -0.314933 -0.697269" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.100509 0.0372525 0.001" pos="-0.364087 -0.564486 0.411017" quat="0.408153 -0.335322 0.362951 0.767618" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.107898 0.0415246 0.001" pos="0.127128 -0.527749 0.636231" quat="0.980855 -0.107438 -0.0367457 -0.15821" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0705882 0.0249016 0.001" pos="-0.342749 -0.531255 0.48379" quat="0.545265 0.170652 0.440749 0.692318" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0547785 0.0243548 0.001" pos="0.167007 -0.403919 0.514793" quat="0.948322 0.0849621 0.194002 0.236284" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0405823 0.015 0.001" pos="0.107602 -0.389013 0.509275" quat="0.579549 -0.369441 -0.00127853 0.726385" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0827393 0.0357167 0.001" pos="0.16525 -0.563512 0.556487" quat="0.852493 0.0715758 -0.204786 -0.4756" material="leaf"/>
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
    <body name="avocado" pos="0.0121411 -0.389219 0.572657" quat="0.998991 -0.0220044 -0.0391496 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0219299 0.0219299 0.0317043" pos="0 0 -0.00190436" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0203341 0.0203341 0.0311043" pos="0 0 0.00250436" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0316087 0.000856141 -0.00107937 0.0585951" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000856141 -0.00107937 0.0585951 0.00342456 -0.0043175 0.0855814" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00342456 -0.0043175 0.0855814 0.00770527 -0.00971437 0.112568" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0117516 -0.121746 0.600229" xyaxes="-0.993625 -0.112732 0 0.00266424 -0.0234826 0.999721" fovy="69.4"/>
  </worldbody>
</mujoco>
