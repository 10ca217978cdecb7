<mujoco model="hard-v1-028">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.277383" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.277383 0.0165466 -0.476492 0.53549" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0165466 -0.476492 0.53549 -0.0331712 -0.42031 0.681171" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0331712 -0.42031 0.681171 -0.0469948 -0.367916 0.726578" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0331712 -0.42031 0.681171 -0.0521287 -0.364091 0.717989" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.0165466 -0.476492 0.53549 0.0412738 -0.349719 0.676839" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.0165466 -0.476492 0.53549 -0.0508203 -0.412583 0.704046" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0508203 -0.412583 0.704046 -0.103171 -0.388247 0.75252" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.0508203 -0.412583 0.704046 -0.0960487 -0.39308 0.761986" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.277383 -0.0443069 -0.552903 0.419513" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.0443069 -0.552903 0.419513 -0.119914 -0.604964 0.495347" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.119914 -0.604964 0.495347 -0.164277 -0.657618 0.543515" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.119914 -0.604964 0.495347 -0.197602 -0.626905 0.52804" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.119914 -0.604964 0.495347 -0.157024 -0.640335 0.563004" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.0443069 -0.552903 0.419513 -0.132543 -0.5599 0.487295" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.132543 -0.5599 0.487295 -0.179182 -0.590262 0.556882" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.132543 -0.5599 0.487295 -0.169328 -0.554705 0.566712" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="-0.0443069 -0.552903 0.419513 -0.0603883 -0.593311 0.517043" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.0603883 -0.593311 0.517043 -0.062754 -0.626878 0.59371" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.0603883 -0.593311 0.517043 -0.088413 -0.568878 0.585234" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.0603883 -0.593311 0.517043 -0.108064 -0.609117 0.581662" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.277383 0.0237949 -0.609445 0.437511" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="0.0237949 -0.609445 0.437511 0.0147011 -0.589076 0.569455" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="0.0147011 -0.589076 0.569455 0.0151009 -0.598743 0.674513" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="0.0147011 -0.589076 0.569455 0.0222096 -0.595007 0.673318" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="0.0237949 -0.609445 0.437511 0.059949 -0.70231 0.529079" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.059949 -0.70231 0.529079 0.116477 -0.730298 0.590203" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.059949 -0.70231 0.529079 0.07761 -0.72531 0.617922" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.059949 -0.70231 0.529079 0.0915509 -0.710925 0.631661" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.277383 0.124615 -0.562496 0.450369" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="0.124615 -0.562496 0.450369 0.176877 -0.493681 0.590488" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.176877 -0.493681 0.590488 0.166512 -0.423345 0.691961" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.176877 -0.493681 0.590488 0.191649 -0.415169 0.676137" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="0.124615 -0.562496 0.450369 0.169679 -0.515591 0.572518" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.169679 -0.515591 0.572518 0.239517 -0.515544 0.650992" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.169679 -0.515591 0.572518 0.218435 -0.512529 0.642737" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="0.124615 -0.562496 0.450369 0.256646 -0.641408 0.52618" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="0.256646 -0.641408 0.52618 0.360333 -0.619745 0.583329" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="0.256646 -0.641408 0.52618 0.355235 -0.706539 0.541845" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.003" fromto="-0.0415654 -0.388494 0.708744 0.0210538 -0.362989 0.698378" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0942174 0.0341791 0.001" pos="0.356146 -0.592419 0.68492" quat="0.556766 0.449374 -0.40895 0.566423" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0839434 0.02881 0.001" pos="0.16665 -0.768259 0.613783" quat="0.946528 -0.232461 0.0739523 -0.211135" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0432007 0.015 0.001" pos="0.065519 -0.38076 0.714458" quat="0.80477 -0.273204 -0.375594 -0.36964" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.101351 0.0429057 0.001" pos="0.140682 -0.41115 0.612349" quat="0.992368 0.0716485 -0.0775389 0.063713" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.124202 0.0484716 0.001" pos="-0.123309 -0.262756 0.707866" quat="0.619193 0.00373179 0.197442 0.760002" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0879775 0.0369141 0.001" pos="-0.255742 -0.533483 0.520947" quat="0.102197 -0.108311 -0.0989541 0.983886" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.040948 0.0180145 0.001" pos="0.206486 -0.384615 0.687503" quat="0.925698 -0.00457355 0.0379585 0.376326" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0767552 0.0299938 0.001" pos="-0.205861 -0.554771 0.474382" quat="0.362008 0.0577905 0.554317 0.747223" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0463119 0.0171256 0.001" pos="0.239414 -0.380354 0.659838" quat="0.731295 0.595588 0.299376 0.144416" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.10991 0.0347863 0.001" pos="-0.237731 -0.558882 0.612543" quat="0.341754 0.245236 0.0688919 0.904609" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.110203 0.0385516 0.001" pos="-0.104117 -0.634345 0.646869" quat="0.89422 -0.0120398 -0.399152 -0.202244" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0720386 0.0323597 0.001" pos="0.157233 -0.393442 0.589588" quat="0.63133 -0.0761413 0.184799 0.749316" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0820884 0.0302848 0.001" pos="0.0191227 -0.297789 0.714877" quat="0.791339 0.462908 0.255638 0.306835" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0432209 0.0172842 0.001" pos="-0.0839968 -0.349088 0.791103" quat="0.81495 -0.0228668 -0.417833 0.400935" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0517801 0.017383 0.001" pos="0.0234881 -0.530106 0.670986" quat="0.686624 0.224174 0.00675159 0.691555" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.065038 0.0283158 0.001" pos="-0.0832543 -0.389072 0.794723" quat="0.275815 -0.444311 -0.214615 -0.824897" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.120209 0.042592 0.001" pos="-0.180826 -0.717784 0.52585" quat="0.627082 -0.256249 0.361465 -0.640662" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.122688 0.048266 0.001" pos="0.0167968 -0.243811 0.600217" quat="0.616106 -0.20993 0.0779235 0.755163" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0893945 0.035604 0.001" pos="0.19084 -0.749853 0.525084" quat="0.857524 -0.426817 0.287188 -0.00170284" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0850922 0.0271005 0.001" pos="-0.0498885 -0.331844 0.648023" quat="0.280165 0.0167221 -0.126472 0.951437" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0630413 0.0252517 0.001" pos="-0.18346 -0.537264 0.614009" quat="0.561687 0.396357 -0.150224 0.710522" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0754313 0.0331957 0.001" pos="0.0101083 -0.743444 0.638913" quat="0.248156 -0.229302 -0.145572 -0.929865" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0546687 0.0225994 0.001" pos="0.0424468 -0.753703 0.648028" quat="0.392352 -0.155685 -0.201774 -0.883804" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0903747 0.0389775 0.001" pos="0.326244 -0.505538 0.596353" quat="0.942275 0.242119 0.231117 -0.00897758" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0974346 0.0301022 0.001" pos="-0.0779911 -0.709192 0.584186" quat="0.791269 -0.419483 0.00301165 -0.444879" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0696731 0.0213563 0.001" pos="0.226209 -0.386816 0.644064" quat="0.853415 0.318178 0.202215 0.359937" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.101672 0.0365639 0.001" pos="0.162728 -0.781128 0.568502" quat="0.927979 0.144679 -0.031149 -0.341982" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.124813 0.0469764 0.001" pos="0.0569174 -0.775268 0.708432" quat="0.120069 -0.522098 0.115675 -0.836431" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.10736 0.0330857 0.001" pos="-0.181172 -0.697016 0.541394" quat="0.301094 0.315527 -0.365105 -0.822486" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.107212 0.0481769 0.001" pos="-0.017258 -0.476389 0.621548" quat="0.838328 -0.297185 -0.299583 0.345164" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0869882 0.029302 0.001" pos="0.0647836 -0.332842 0.557215" quat="0.768437 -0.298251 0.0674884 0.562136" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.103409 0.0405771 0.001" pos="-0.284789 -0.559926 0.484076" quat="0.290662 -0.217611 -0.0575424 0.929973" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0855968 0.0346995 0.001" pos="0.108145 -0.570125 0.682513" quat="0.886606 0.420412 -0.0650824 0.181513" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.104087 0.0427164 0.001" pos="-0.0308311 -0.413608 0.730045" quat="0.241742 -0.413603 -0.243995 -0.843184" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.048795 0.0170216 0.001" pos="0.00253896 -0.534609 0.63767" quat="0.583662 0.25025 0.0412439 0.771371" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0981085 0.030952 0.001" pos="0.419102 -0.703571 0.551583" quat="0.893884 -0.202335 0.187541 -0.353357" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0521409 0.0193726 0.001" pos="0.238677 -0.456829 0.683546" quat="0.702157 -0.0268147 -0.368509 0.608652" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0920665 0.0338505 0.001" pos="-0.0564703 -0.655766 0.579959" quat="0.908989 -0.13345 -0.301391 -0.255134" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.117654 0.0380536 0.001" pos="-0.0883308 -0.683119 0.633775" quat="0.751283 -0.392694 -0.336041 -0.410416" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0633202 0.0204973 0.001" pos="-0.0558746 -0.573697 0.693848" quat="0.196385 0.0915769 -0.277812 0.935878" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.121928 0.0489434 0.001" pos="0.116706 -0.24869 0.623431" quat="0.725465 -0.499144 -0.0550128 0.470669" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0534168 0.0161552 0.001" pos="-0.0740168 -0.417356 0.821677" quat="0.597682 -0.547964 -0.254063 -0.527223" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0723739 0.0234375 0.001" pos="0.102186 -0.814015 0.595884" quat="0.668078 0.0156641 -0.11179 -0.735479" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0854509 0.0290586 0.001" pos="-0.212714 -0.724636 0.545665" quat="0.650388 0.0421239 -0.182564 -0.736133" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0698349 0.0294866 0.001" pos="-0.0738391 -0.343634 0.818447" quat="0.797323 -0.192748 -0.535741 0.200265" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0419528 0.015 0.001" pos="0.20526 -0.466035 0.672876" quat="0.489475 0.380449 0.0670812 0.781775" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.107016 0.0323254 0.001" pos="-0.11102 -0.700493 0.644577" quat="0.843127 0.0858489 -0.507147 -0.156744" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.100641 0.0432044 0.001" pos="0.0333918 -0.396504 0.781419" quat="0.652502 -0.203172 -0.555154 -0.474095" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.110153 0.0397505 0.001" pos="-0.0561374 -0.323096 0.845526" quat="0.780588 0.251844 -0.347345 0.454542" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0526641 0.0200077 0.001" pos="-0.147595 -0.580086 0.615849" quat="0.807309 -0.285774 -0.508934 -0.087015" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0551604 0.0198119 0.001" pos="0.142439 -0.468054 0.735038" quat="0.534824 -0.185853 -0.486859 -0.665124" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.115353 0.048957 0.001" pos="0.130113 -0.323363 0.616612" quat="0.447924 -0.275808 -0.168487 0.833611" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.123248 0.0395665 0.001" pos="0.0484261 -0.395678 0.802672" quat="0.876964 0.201962 -0.415126 0.133478" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0807328 0.0326437 0.001" pos="-0.0435829 -0.327447 0.646574" quat="0.28131 0.101868 0.232396 0.925462" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.11251 0.040983 0.001" pos="0.204968 -0.640907 0.611113" quat="0.904003 0.172562 -0.016098 0.390823" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.119033 0.0480284 0.001" pos="-0.224148 -0.637203 0.658309" quat="0.0103196 -0.629935 0.0500984 -0.774961" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0487096 0.0210498 0.001" pos="-0.119484 -0.59099 0.573129" quat="0.853385 -0.259426 -0.374989 -0.252617" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.115582 0.0470767 0.001" pos="0.0629206 -0.717243 0.694598" quat="0.731248 -0.348079 0.157549 -0.565062" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0607961 0.0190432 0.001" pos="0.101478 -0.38521 0.68412" quat="0.252081 -0.0863404 -0.122268 0.95606" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0542666 0.017445 0.001" pos="-0.121271 -0.705362 0.538293" quat="0.768221 -0.372136 0.17171 -0.4918" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.070358 0.031302 0.001" pos="0.390165 -0.578567 0.520478" quat="0.826609 -0.337875 0.198469 0.403941" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.115634 0.05 0.001" pos="-0.0797676 -0.517419 0.661866" quat="0.686217 0.309974 -0.254942 0.606652" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0407362 0.015 0.001" pos="0.336132 -0.747211 0.51997" quat="0.696074 -0.0525793 0.294982 -0.652458" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0908534 0.0373528 0.001" pos="0.257021 -0.341545 0.637267" quat="0.853599 -0.283115 0.0720387 0.431306" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.100444 0.040179 0.001" pos="0.352405 -0.817817 0.572447" quat="0.677475 -0.169617 -0.0164923 -0.715531" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0845966 0.0329276 0.001" pos="0.10146 -0.639266 0.658879" quat="0.761625 0.211623 -0.137992 0.596742" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0574096 0.0197662 0.001" pos="0.138698 -0.417687 0.725462" quat="0.0245889 -0.365733 -0.0150068 -0.930274" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0936775 0.0300914 0.001" pos="0.426267 -0.657498 0.585864" quat="0.881639 -0.376722 -0.275779 0.0688392" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0806547 0.0292703 0.001" pos="0.0782262 -0.709443 0.66826" quat="0.157489 0.579663 -0.0799596 0.795483" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.113991 0.0366508 0.001" pos="-0.162202 -0.318029 0.696962" quat="0.208181 -0.100437 0.0838048 0.969304" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0730685 0.0274122 0.001" pos="-0.216818 -0.604995 0.501178" quat="0.2778 -0.0141156 0.197929 -0.939921" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0949581 0.0360939 0.001" pos="0.179714 -0.682749 0.565143" quat="0.979108 0.173389 0.0354975 0.100115" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0994942 0.0301902 0.001" pos="-0.0103121 -0.587485 0.666861" quat="0.916808 -0.0230844 -0.386337 -0.0983613" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0867207 0.0262218 0.001" pos="-0.0719781 -0.642772 0.643164" quat="0.262436 -0.0637674 -0.151788 -0.9508" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.102373 0.0411746 0.001" pos="-0.17197 -0.702828 0.551486" quat="0.476765 0.0214597 0.231467 -0.847737" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.111321 0.046186 0.001" pos="-0.0134266 -0.7183 0.671245" quat="0.616538 0.0854369 -0.225722 -0.749421" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.114099 0.0447114 0.001" pos="-0.100169 -0.578173 0.696562" quat="0.0982646 0.147167 -0.225088 0.958134" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.122602 0.0440734 0.001" pos="0.189656 -0.585393 0.753886" quat="0.532796 -0.243518 -0.442857 -0.678752" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.115547 0.0446522 0.001" pos="0.134142 -0.462848 0.716956" quat="0.302632 0.394195 -0.160832 0.852735" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.062912 0.0223807 0.001" pos="-0.116985 -0.638712 0.584074" quat="0.480405 -0.0534667 -0.313897 -0.817204" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0758917 0.0227838 0.001" pos="0.088033 -0.383513 0.747073" quat="0.842583 -0.217438 -0.376534 -0.317801" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0429661 0.015 0.001" pos="0.0695208 -0.738085 0.615098" quat="0.455452 -0.281815 -0.511054 -0.672285" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0810057 0.0246034 0.001" pos="-0.0439161 -0.320712 0.710281" quat="0.233649 -0.0416748 -0.834205 0.497768" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0595037 0.0207582 0.001" pos="0.276662 -0.540047 0.591253" quat="0.956687 -0.110435 0.226614 -0.145602" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0930032 0.0403488 0.001" pos="0.418591 -0.640263 0.559213" quat="0.970645 -0.0178252 -0.111157 0.212542" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0744113 0.0307685 0.001" pos="-0.206092 -0.700035 0.481001" quat="0.366554 0.302283 0.114507 -0.87244" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0595761 0.0258647 0.001" pos="0.0972699 -0.407241 0.681785" quat="0.166124 -4.02645e-05 -0.0708766 0.983554" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0718357 0.0232423 0.001" pos="0.0670602 -0.666206 0.682205" quat="0.892927 0.0448163 -0.113952 -0.43323" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.119742 0.05 0.001" pos="-0.0557327 -0.694486 0.621664" quat="0.916312 -0.0406662 -0.294466 -0.268342" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0879566 0.0308843 0.001" pos="-0.0470979 -0.678131 0.683431" quat="0.444971 0.00984729 -0.21043 -0.870415" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0974691 0.0352491 0.001" pos="-0.0653603 -0.705898 0.593708" quat="0.773978 -0.0717444 -0.162859 -0.60769" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0639084 0.0275441 0.001" pos="0.273857 -0.460276 0.624469" quat="0.926971 0.0163568 0.118154 0.355664" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.122392 0.0438677 0.001" pos="-0.264033 -0.490003 0.574054" quat="0.391729 -0.0042085 -0.312575 0.865348" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0417756 0.0153409 0.001" pos="0.0387889 -0.643803 0.625035" quat="0.759259 0.325661 -0.307774 -0.47196" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.102749 0.0403092 0.001" pos="0.415282 -0.575052 0.495958" quat="0.900376 0.09517 0.379323 0.190734" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0888566 0.034806 0.001" pos="0.169269 -0.681297 0.639081" quat="0.940991 -0.236243 -0.155016 0.186266" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0557828 0.0186018 0.001" pos="0.205594 -0.372445 0.667978" quat="0.795541 0.36828 0.295635 0.379585" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0463974 0.0163915 0.001" pos="0.0513726 -0.328343 0.614618" quat="0.794612 0.0100673 0.289995 0.533286" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0571884 0.0219247 0.001" pos="-0.18337 -0.598071 0.578505" quat="0.296717 0.504688 -0.208109 0.783543" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.122933 0.0431687 0.001" pos="0.0831502 -0.438491 0.741874" quat="-0.0462733 -0.346283 0.13238 -0.927589" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0838455 0.0312351 0.001" pos="0.0284012 -0.26584 0.629674" quat="0.589371 -0.304067 -0.0288612 0.747899" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.119081 0.0486377 0.001" pos="0.213631 -0.785835 0.519134" quat="0.911802 0.212742 0.207538 -0.283346" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.086442 0.0276339 0.001" pos="-0.0308635 -0.51389 0.691959" quat="0.447823 0.208099 0.0305087 0.869033" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.084804 0.0329084 0.001" pos="-0.195852 -0.62295 0.630338" quat="0.476943 0.328468 -0.465931 0.668986" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.102598 0.040433 0.001" pos="-0.108949 -0.296913 0.642744" quat="0.49887 0.0458836 0.66347 0.555725" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.072955 0.0250302 0.001" pos="0.112275 -0.786794 0.519134" quat="0.739448 0.383468 -0.0574049 -0.550339" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0929703 0.0330565 0.001" pos="0.0185543 -0.300893 0.683855" quat="0.849763 -0.243948 0.0139033 0.467118" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0866884 0.026527 0.001" pos="0.100883 -0.534638 0.695827" quat="0.93884 -0.0735712 -0.141791 0.30506" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.122999 0.05 0.001" pos="-0.113133 -0.275449 0.631591" quat="0.407802 -0.335656 0.0711746 0.846148" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.107699 0.0452322 0.001" pos="-0.164905 -0.507032 0.573369" quat="0.427116 -0.118281 -0.374725 0.814348" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0769708 0.0250992 0.001" pos="0.143229 -0.458701 0.729661" quat="0.198871 -0.468982 -0.114618 -0.852859" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0496388 0.0206778 0.001" pos="0.0824891 -0.611515 0.667196" quat="0.972909 0.169484 -0.100329 -0.121071" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.124406 0.05 0.001" pos="-0.281714 -0.601984 0.593986" quat="0.234548 0.154209 -0.148325 0.948265" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0423247 0.0159926 0.001" pos="0.0650467 -0.408443 0.677926" quat="0.878245 0.0240549 -0.4362 -0.194519" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.115138 0.0403928 0.001" pos="-0.0974897 -0.56746 0.716319" quat="0.126398 0.155336 -0.110749 0.973462" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0925586 0.0362837 0.001" pos="0.292032 -0.377283 0.668592" quat="0.951012 -0.249431 -0.0109398 0.182321" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0579059 0.0174402 0.001" pos="-0.0274371 -0.348258 0.643387" quat="0.279466 0.00641592 -0.167278 0.94545" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.119045 0.0482265 0.001" pos="-0.27774 -0.478465 0.547151" quat="0.302259 -0.0614524 0.0448083 0.950187" material="leaf"/>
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
    <body name="avocado" pos="-0.00532379 -0.364985 0.589847" quat="0.998225 0.0299585 0.0514733 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.019344 0.019344 0.0189174" pos="0 0 -0.00666035" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0128751 0.0128751 0.016819" pos="0 0 0.00875882" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0235778 0.00167677 0.000951645 0.0525027" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00167677 0.000951645 0.0525027 0.00670708 0.00380658 0.0814275" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00670708 0.00380658 0.0814275 0.0150909 0.00856481 0.110352" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0376793 -0.0289904 0.550463" xyaxes="-0.991909 0.126952 0 0.0146614 0.114554 0.993309" fovy="69.4"/>
  </worldbody>
</mujoco>
