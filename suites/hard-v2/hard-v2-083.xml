<mujoco model="hard-v2-083">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.304304" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.304304 -0.0658523 -0.570175 0.436667" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0658523 -0.570175 0.436667 -0.135485 -0.636464 0.467609" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.135485 -0.636464 0.467609 -0.208369 -0.662102 0.453406" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.135485 -0.636464 0.467609 -0.164313 -0.710624 0.468885" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.135485 -0.636464 0.467609 -0.196987 -0.645512 0.475796" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.0658523 -0.570175 0.436667 -0.157975 -0.616104 0.443196" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.157975 -0.616104 0.443196 -0.209225 -0.648532 0.465449" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.157975 -0.616104 0.443196 -0.216264 -0.645735 0.492056" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0658523 -0.570175 0.436667 -0.160526 -0.532015 0.521777" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.160526 -0.532015 0.521777 -0.237291 -0.507108 0.545104" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.160526 -0.532015 0.521777 -0.211781 -0.481698 0.593847" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.304304 0.0063095 -0.651747 0.554711" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.0063095 -0.651747 0.554711 0.0942732 -0.811088 0.676168" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="0.0942732 -0.811088 0.676168 0.104243 -0.898799 0.777568" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.0942732 -0.811088 0.676168 0.0951836 -0.916888 0.721785" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00848528" fromto="0.0063095 -0.651747 0.554711 -0.0798729 -0.717276 0.735451" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.006" fromto="-0.0798729 -0.717276 0.735451 -0.0763348 -0.747515 0.868173" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="-0.0798729 -0.717276 0.735451 -0.150102 -0.710081 0.881071" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.012" fromto="0.01 -0.5 0.304304 0.101592 -0.577424 0.496134" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00848528" fromto="0.101592 -0.577424 0.496134 0.251653 -0.631337 0.56757" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.006" fromto="0.251653 -0.631337 0.56757 0.33926 -0.62944 0.631555" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.006" fromto="0.251653 -0.631337 0.56757 0.339381 -0.634556 0.656287" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="0.101592 -0.577424 0.496134 0.119873 -0.67436 0.634442" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.119873 -0.67436 0.634442 0.175536 -0.761918 0.689968" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.119873 -0.67436 0.634442 0.0935581 -0.733086 0.746385" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.119873 -0.67436 0.634442 0.0976899 -0.728212 0.730554" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.012" fromto="0.01 -0.5 0.304304 0.0435281 -0.420415 0.553503" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00848528" fromto="0.0435281 -0.420415 0.553503 0.135402 -0.345212 0.666408" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.006" fromto="0.135402 -0.345212 0.666408 0.147679 -0.267556 0.718402" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.006" fromto="0.135402 -0.345212 0.666408 0.193004 -0.329844 0.782238" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00848528" fromto="0.0435281 -0.420415 0.553503 0.130888 -0.362493 0.672443" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.130888 -0.362493 0.672443 0.129553 -0.305885 0.753007" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.130888 -0.362493 0.672443 0.215247 -0.316499 0.731352" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.130888 -0.362493 0.672443 0.178557 -0.360428 0.772027" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.012" fromto="0.01 -0.5 0.304304 -0.0569504 -0.450993 0.450591" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="-0.0569504 -0.450993 0.450591 -0.148365 -0.43663 0.532526" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="-0.148365 -0.43663 0.532526 -0.16909 -0.4137 0.603879" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="-0.148365 -0.43663 0.532526 -0.175289 -0.392105 0.59618" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="-0.148365 -0.43663 0.532526 -0.202819 -0.457649 0.585062" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.0069282" fromto="-0.0569504 -0.450993 0.450591 -0.0864826 -0.365407 0.495729" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="-0.0864826 -0.365407 0.495729 -0.11636 -0.323505 0.537247" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.004" fromto="-0.0864826 -0.365407 0.495729 -0.103772 -0.305368 0.491783" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.004" fromto="-0.0864826 -0.365407 0.495729 -0.0919641 -0.28798 0.509688" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.0069282" fromto="-0.0569504 -0.450993 0.450591 -0.106236 -0.361339 0.483662" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.004" fromto="-0.106236 -0.361339 0.483662 -0.160933 -0.31548 0.499346" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.004" fromto="-0.106236 -0.361339 0.483662 -0.164258 -0.309691 0.513404" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.004" fromto="-0.106236 -0.361339 0.483662 -0.114907 -0.288754 0.508749" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.003" fromto="0.130707 -0.354854 0.683315 -0.0436246 -0.356245 0.681405" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0629595 0.0209706 0.001" pos="-0.155347 -0.78403 0.84908" quat="0.487506 0.294907 -0.55086 -0.609853" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0694725 0.021179 0.001" pos="-0.200067 -0.40185 0.574389" quat="0.735041 -0.113478 0.0226205 0.668076" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0464116 0.0151158 0.001" pos="0.145302 -0.936239 0.701056" quat="0.952856 -0.0315231 0.139989 -0.267349" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.124262 0.05 0.001" pos="0.212514 -0.492038 0.791794" quat="0.662895 -0.4411 0.227805 -0.560451" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0709073 0.0260602 0.001" pos="0.32093 -0.595369 0.702371" quat="0.515432 0.433295 -0.327695 0.662723" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0587643 0.0220189 0.001" pos="-0.2217 -0.728213 0.457768" quat="0.58052 -0.0423991 0.0321939 -0.812504" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0412705 0.0150265 0.001" pos="-0.248066 -0.454007 0.532665" quat="0.620922 -0.0728127 0.0803957 0.776332" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0494318 0.0201451 0.001" pos="-0.151764 -0.27393 0.521106" quat="0.194024 0.299874 0.227391 0.905938" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0959316 0.0354753 0.001" pos="-0.093571 -0.636829 0.94226" quat="0.861993 -0.108485 -0.362419 0.337419" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.12479 0.0416239 0.001" pos="0.26627 -0.784394 0.595402" quat="0.921612 0.164408 0.270909 -0.224077" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0564725 0.0187924 0.001" pos="0.206234 -0.763448 0.628186" quat="0.833042 0.376191 0.220549 -0.340411" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0923502 0.0382795 0.001" pos="-0.232432 -0.726236 0.52757" quat="0.514179 -0.167979 -0.214236 -0.81333" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0564728 0.0210329 0.001" pos="0.0917515 -0.256634 0.67698" quat="0.315664 -0.224795 -0.26633 0.882548" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.105399 0.0406568 0.001" pos="0.055499 -0.643945 0.79929" quat="0.504231 0.244157 -0.283046 0.778475" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0881924 0.0387891 0.001" pos="-0.136105 -0.233413 0.454764" quat="0.722513 -0.163594 0.120989 0.660737" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0783854 0.0286447 0.001" pos="-0.127371 -0.316537 0.582532" quat="0.847837 -0.125106 -0.0510472 0.512753" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0848332 0.0313437 0.001" pos="0.0965336 -0.349636 0.818561" quat="-0.0256848 0.377341 0.210778 0.901402" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.104612 0.040185 0.001" pos="-0.116483 -0.841844 0.788639" quat="0.568861 -0.133723 0.157429 -0.796072" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.121358 0.0432266 0.001" pos="-0.282372 -0.60866 0.573399" quat="0.0124658 0.481275 0.282288 0.829778" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.117769 0.0498909 0.001" pos="0.202945 -0.23263 0.7945" quat="0.770436 0.0535502 -0.0784921 0.630397" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.076429 0.0301258 0.001" pos="0.206403 -0.253164 0.672222" quat="0.783953 0.0912804 0.320878 0.523567" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.109807 0.0414833 0.001" pos="-0.209415 -0.778108 0.560852" quat="0.423469 -0.367845 -0.166022 -0.811049" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.114089 0.0429452 0.001" pos="0.201836 -0.730944 0.813305" quat="0.953839 0.0695112 -0.291556 0.0188317" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0883616 0.0304791 0.001" pos="-0.244113 -0.442728 0.503668" quat="0.300992 -0.339915 -0.178618 0.872902" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0964202 0.0384334 0.001" pos="0.17791 -0.804574 0.742728" quat="0.903276 0.20995 -0.141037 -0.346585" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.079023 0.0281569 0.001" pos="0.404486 -0.61465 0.596672" quat="0.891346 -0.370121 0.180031 0.190004" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0758095 0.0261862 0.001" pos="0.109666 -0.765771 0.733904" quat="0.303924 -0.426239 -0.0520289 -0.850437" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0554292 0.023716 0.001" pos="-0.209761 -0.690923 0.853665" quat="0.168913 -0.0460142 0.337478 0.924911" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0660513 0.0241001 0.001" pos="0.372558 -0.560922 0.66312" quat="0.839319 0.0143039 -0.0409843 0.541903" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0857364 0.0361635 0.001" pos="-0.266764 -0.422119 0.49976" quat="0.552501 -0.22013 0.0890192 0.798975" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0781683 0.0234679 0.001" pos="0.00222517 -0.696734 0.833584" quat="0.940809 -0.214064 -0.210856 0.15683" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0407218 0.015 0.001" pos="0.15492 -0.224884 0.683308" quat="0.722483 -0.207344 0.26217 0.605221" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.114696 0.0454317 0.001" pos="-0.22515 -0.261504 0.504519" quat="0.176176 0.0318456 -0.101792 0.978563" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.117621 0.0433561 0.001" pos="0.140017 -0.852331 0.710771" quat="0.810177 -0.0564973 0.131696 -0.568398" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0525959 0.018683 0.001" pos="0.171049 -0.271144 0.807568" quat="0.560146 0.154409 -0.11228 0.806094" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.118564 0.0490465 0.001" pos="-0.172208 -0.836803 0.890444" quat="0.607429 0.0924371 -0.304168 -0.727988" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.087595 0.0265101 0.001" pos="-0.0748648 -0.779149 0.886634" quat="0.607792 -0.604299 0.0167372 -0.514909" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0490922 0.0159039 0.001" pos="-0.12843 -0.352855 0.615454" quat="0.924604 0.103277 -0.124087 0.345027" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0968894 0.0294687 0.001" pos="-0.246906 -0.731593 0.396756" quat="0.17489 0.31529 0.200544 -0.910927" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0660923 0.0229441 0.001" pos="0.117821 -0.966873 0.738222" quat="0.710333 -0.285872 0.477854 -0.430534" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0628174 0.0272193 0.001" pos="0.074927 -0.871887 0.84444" quat="0.185068 0.526674 0.0370748 0.828849" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0951967 0.035842 0.001" pos="0.255412 -0.323705 0.631606" quat="0.903438 -0.257657 0.297726 0.169626" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0892569 0.0339669 0.001" pos="-0.249405 -0.686445 0.859862" quat="0.116338 -0.101118 0.0156315 0.987925" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0544125 0.0216738 0.001" pos="0.370659 -0.647792 0.57556" quat="0.921 -0.210079 0.321285 -0.066342" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0991219 0.0389343 0.001" pos="0.163255 -0.809986 0.707696" quat="0.865514 0.133332 -0.066888 -0.478157" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0935831 0.041381 0.001" pos="-0.0251373 -0.231751 0.53071" quat="0.921793 0.252324 -0.0295472 0.292844" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.069802 0.0313123 0.001" pos="0.365362 -0.555715 0.673623" quat="0.806105 -0.0581474 -0.16752 0.56458" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.103439 0.0374915 0.001" pos="-0.0220067 -0.8311 0.782225" quat="0.784481 0.35212 -0.223887 -0.458776" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0911035 0.0394282 0.001" pos="-0.252081 -0.722238 0.415843" quat="0.132122 0.239748 0.170297 -0.946607" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0988075 0.0306102 0.001" pos="0.192892 -0.250437 0.797495" quat="0.728395 0.180058 0.00979094 0.661002" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.119462 0.0481404 0.001" pos="-0.208865 -0.694224 0.362452" quat="0.435343 0.299564 0.398223 -0.749771" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0694819 0.0220688 0.001" pos="-0.23918 -0.687518 0.426479" quat="0.452247 0.14669 0.338401 -0.812059" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0610023 0.020039 0.001" pos="-0.145997 -0.240819 0.495262" quat="0.687274 0.341012 0.39924 0.501969" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.118744 0.0466592 0.001" pos="0.132402 -0.465935 0.839178" quat="0.367088 -0.441677 0.243121 -0.781704" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0769679 0.0278044 0.001" pos="0.155352 -0.249386 0.775749" quat="0.604274 0.156421 -0.0537148 0.779423" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0500826 0.0164973 0.001" pos="-0.0608441 -0.786025 0.763974" quat="0.744549 0.293559 -0.227823 -0.554586" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.10796 0.0353408 0.001" pos="-0.0973761 -0.859909 0.831524" quat="0.578207 -0.290434 0.328481 -0.688059" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.117419 0.0369565 0.001" pos="-0.124618 -0.514871 0.666505" quat="0.69059 -0.40746 -0.121794 -0.585002" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0608756 0.0247944 0.001" pos="-0.22888 -0.600673 0.430072" quat="0.116314 -0.440831 -0.438571 0.774464" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.10705 0.0400334 0.001" pos="-0.0443345 -0.627804 0.850491" quat="0.501312 -0.622776 -0.591227 0.106239" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0791683 0.0328377 0.001" pos="-0.154212 -0.697368 0.862182" quat="0.208334 0.221658 0.0759579 0.949576" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0538774 0.0205782 0.001" pos="-0.22149 -0.672162 0.387947" quat="-0.0145018 0.618778 -0.1484 -0.771285" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.106434 0.0355898 0.001" pos="-0.253056 -0.773127 0.86796" quat="0.265422 0.075106 -0.0679251 -0.958799" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0848781 0.0351506 0.001" pos="0.140423 -0.80955 0.700827" quat="0.816765 0.161805 -0.0367614 -0.552597" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0759479 0.0326766 0.001" pos="0.172769 -0.266719 0.675181" quat="0.849619 0.104258 0.215489 0.469939" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0869259 0.028467 0.001" pos="0.189925 -0.946524 0.75748" quat="0.96057 0.0139078 0.0714355 -0.268343" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.117487 0.0446918 0.001" pos="-0.120321 -0.815699 0.536537" quat="0.816093 0.00394865 -0.315193 -0.484385" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0865309 0.0289741 0.001" pos="0.241723 -0.795946 0.624022" quat="0.913556 0.0905324 0.312984 -0.243434" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0436011 0.0161946 0.001" pos="-0.192412 -0.69656 0.483504" quat="0.72647 -0.195893 -0.082042 -0.653556" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0861063 0.0354973 0.001" pos="0.0399315 -0.803051 0.703224" quat="0.462366 -0.0367989 0.345634 -0.815721" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.119562 0.0491201 0.001" pos="0.208585 -0.302939 0.819195" quat="0.860605 -0.0166712 -0.505996 -0.0552149" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0487455 0.0211045 0.001" pos="0.257082 -0.327195 0.688763" quat="0.934455 0.214139 0.267105 -0.097944" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0880601 0.0374454 0.001" pos="-0.16842 -0.781772 0.543333" quat="0.456582 -0.521162 0.0312075 -0.720381" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0797168 0.0282611 0.001" pos="-0.181409 -0.542604 0.613416" quat="0.763094 -0.0392363 -0.201518 -0.612812" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.120534 0.05 0.001" pos="-0.159708 -0.564194 0.64926" quat="0.77875 0.156217 -0.425956 -0.433252" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0623444 0.0205621 0.001" pos="0.0560251 -0.294018 0.755899" quat="0.130851 0.0801492 -0.057803 0.986465" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0985927 0.0347904 0.001" pos="0.311649 -0.652111 0.731488" quat="0.566841 -0.34858 -0.54578 -0.509222" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0512934 0.01888 0.001" pos="0.173106 -0.349181 0.768763" quat="0.73167 -0.538052 -0.188683 -0.373575" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0852393 0.0347922 0.001" pos="0.377617 -0.721209 0.637143" quat="0.847968 0.159507 -0.0461975 -0.503363" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0510452 0.0193599 0.001" pos="0.296871 -0.660463 0.662135" quat="0.415828 -0.544661 -0.127756 -0.717014" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0748194 0.0297418 0.001" pos="-0.260303 -0.432983 0.502854" quat="0.57542 -0.144919 0.202059 0.779142" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0648259 0.0209196 0.001" pos="-0.207568 -0.451155 0.502572" quat="0.592505 0.146768 0.450228 0.651684" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0573547 0.0189574 0.001" pos="0.0846944 -0.763467 0.657243" quat="0.567822 -0.0667168 0.343935 -0.744873" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0896671 0.0377856 0.001" pos="0.28346 -0.28235 0.759496" quat="0.931276 -0.254638 0.0465616 0.256351" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.122177 0.0418069 0.001" pos="-0.0577643 -0.239443 0.62274" quat="0.790718 0.287593 -0.390996 0.373064" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0581176 0.0219513 0.001" pos="0.346559 -0.579205 0.578296" quat="0.877261 -0.211268 0.0937936 0.420692" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.100483 0.0379439 0.001" pos="-0.140978 -0.220378 0.455949" quat="0.695816 -0.206388 0.101134 0.680453" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.104035 0.0346267 0.001" pos="0.287804 -0.26855 0.750327" quat="0.926986 -0.232591 0.0384321 0.291756" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0653737 0.0204061 0.001" pos="-0.234485 -0.602421 0.557262" quat="0.570271 0.247867 -0.425551 0.657464" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0405855 0.015 0.001" pos="-0.237724 -0.541857 0.575173" quat="0.261484 -0.396958 -0.0128557 -0.879708" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0627192 0.0253663 0.001" pos="-0.171164 -0.736918 0.398252" quat="0.568522 0.346337 0.424374 -0.613791" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0666044 0.026938 0.001" pos="-0.0236972 -0.245837 0.509309" quat="0.90424 0.31525 0.0939864 0.272276" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.108825 0.036523 0.001" pos="0.129093 -0.944404 0.612064" quat="0.795281 0.0796521 0.392449 -0.455157" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0697648 0.0217142 0.001" pos="0.0558032 -0.918052 0.786806" quat="0.30224 -0.421026 -0.307038 -0.798195" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.121382 0.05 0.001" pos="-0.0285661 -0.790802 0.727554" quat="0.186199 0.132674 -0.291141 -0.928959" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.104784 0.0470322 0.001" pos="-0.208586 -0.302186 0.44869" quat="0.147746 -0.2341 -0.352699 0.893852" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.104317 0.0437065 0.001" pos="0.140975 -0.797986 0.79816" quat="0.34712 -0.485034 -0.235635 -0.767285" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0834456 0.0359118 0.001" pos="0.19925 -0.910687 0.79649" quat="0.983743 0.12575 -0.115433 -0.0557934" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0417614 0.018105 0.001" pos="-0.22755 -0.410688 0.596827" quat="0.482285 -0.014374 -0.337695 0.808181" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.10509 0.0465889 0.001" pos="-0.198312 -0.28635 0.426418" quat="0.0382008 -0.30922 -0.24717 0.917513" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0928326 0.0319531 0.001" pos="0.0924789 -0.846238 0.86633" quat="0.631219 0.225626 -0.528614 0.52079" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.121427 0.05 0.001" pos="0.00828605 -0.255902 0.737672" quat="0.232837 -0.017774 -0.1001 0.967187" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.107505 0.0444275 0.001" pos="-0.0129489 -0.953092 0.751329" quat="0.217428 -0.108401 -0.162238 -0.956375" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0856923 0.0363175 0.001" pos="0.0674087 -0.825621 0.71803" quat="0.579454 0.18028 -0.0180655 -0.79461" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0552068 0.0206237 0.001" pos="0.203987 -0.790641 0.636196" quat="0.855099 0.119703 0.34648 -0.366644" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0525038 0.0180652 0.001" pos="0.209272 -0.254182 0.716433" quat="0.714553 -0.0816357 0.0151825 0.694636" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.050791 0.015882 0.001" pos="-0.0185125 -0.76028 0.815339" quat="0.965462 -0.140667 -0.0368761 -0.216187" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0798896 0.0331923 0.001" pos="0.147223 -0.845063 0.655071" quat="0.474295 0.358603 -0.205726 -0.777255" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0480027 0.015 0.001" pos="0.218891 -0.374023 0.717907" quat="0.865746 -0.480635 0.132804 -0.0428709" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.123925 0.0494809 0.001" pos="-0.281196 -0.537533 0.458239" quat="0.399334 -0.175994 -0.227571 0.870499" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0959023 0.0398564 0.001" pos="0.231279 -0.706589 0.748114" quat="0.864475 0.303451 -0.320381 0.240741" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0590469 0.0194226 0.001" pos="0.151756 -0.918825 0.680365" quat="0.940309 -0.00754533 0.180874 -0.288179" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0470713 0.0156924 0.001" pos="0.14588 -0.949102 0.706134" quat="0.949469 0.0829382 0.108086 -0.282749" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0868036 0.0262565 0.001" pos="0.360686 -0.72088 0.616084" quat="0.82822 -0.256033 0.200212 -0.456523" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0994702 0.0330306 0.001" pos="0.19275 -0.769934 0.790049" quat="0.965963 0.0134974 -0.199732 -0.163833" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0755696 0.0319054 0.001" pos="-0.114221 -0.303882 0.581005" quat="0.511715 0.463277 -0.372178 0.620488" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0777211 0.025261 0.001" pos="-0.0410942 -0.819969 0.814499" quat="0.819022 0.165012 -0.120579 -0.536129" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0549562 0.0237771 0.001" pos="-0.142779 -0.364024 0.579682" quat="0.300104 -0.406002 -0.1136 -0.855684" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.110057 0.0442668 0.001" pos="-0.137849 -0.197064 0.532268" quat="0.597692 -0.484829 -0.520375 0.37002" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0745855 0.0325966 0.001" pos="-0.25848 -0.410135 0.584499" quat="0.0460203 -0.011613 -0.0493145 -0.997655" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0691496 0.0227833 0.001" pos="0.0800148 -0.791329 0.681324" quat="0.600414 0.0174169 0.218256 -0.769132" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0683452 0.0217087 0.001" pos="-0.152601 -0.761946 0.788975" quat="0.239703 -0.00692513 -0.345211 -0.907372" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0645916 0.0279755 0.001" pos="-0.222016 -0.399726 0.636161" quat="0.538414 0.299191 -0.168597 0.769526" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0466087 0.0174558 0.001" pos="-0.25762 -0.44401 0.560435" quat="-0.0040741 -0.235026 -0.485593 0.841989" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.122963 0.0416783 0.001" pos="0.185406 -0.684944 0.831912" quat="0.907568 -0.0140923 -0.386242 0.164131" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.085894 0.0373829 0.001" pos="-0.196893 -0.741614 0.442532" quat="0.663961 -0.270628 0.378803 -0.58517" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.108773 0.0332803 0.001" pos="0.0582578 -0.209133 0.723412" quat="0.327817 -0.323308 -0.411195 0.786719" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0658671 0.0292221 0.001" pos="-0.04653 -0.251782 0.560588" quat="0.881926 0.0189313 -0.358265 0.305768" material="leaf"/>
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
    <body name="avocado" pos="-0.0242895 -0.352148 0.588783" quat="0.999999 0.00102692 -0.000831479 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0219349 0.0219349 0.0287889" pos="0 0 -0.0026868" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0195303 0.0195303 0.0279423" pos="0 0 0.00353332" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0294757 -0.00213122 -0.000434119 0.0505378" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00213122 -0.000434119 0.0505378 -0.00852487 -0.00173648 0.0715999" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00852487 -0.00173648 0.0715999 -0.019181 -0.00390707 0.092662" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0153574 -0.085562 0.621715" xyaxes="-0.99267 0.120859 0 -0.0136924 -0.112462 0.993562" fovy="69.4"/>
  </worldbody>
</mujoco>
