<mujoco model="hard-v2-178">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.362728" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.362728 0.0319907 -0.413548 0.571214" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0319907 -0.413548 0.571214 -0.0120725 -0.393748 0.70127" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0120725 -0.393748 0.70127 0.0148087 -0.357079 0.783707" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0120725 -0.393748 0.70127 -0.0563639 -0.409017 0.792674" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.0120725 -0.393748 0.70127 -0.0312019 -0.396923 0.801661" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0319907 -0.413548 0.571214 0.123703 -0.339542 0.669352" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.123703 -0.339542 0.669352 0.143091 -0.277827 0.706798" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.123703 -0.339542 0.669352 0.147006 -0.275231 0.691947" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.123703 -0.339542 0.669352 0.154427 -0.313211 0.772511" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.362728 -0.0683402 -0.564672 0.572681" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.0069282" fromto="-0.0683402 -0.564672 0.572681 -0.088849 -0.602491 0.726986" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.088849 -0.602491 0.726986 -0.0783014 -0.610678 0.838894" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.088849 -0.602491 0.726986 -0.142835 -0.609388 0.81168" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="-0.088849 -0.602491 0.726986 -0.110591 -0.663545 0.802433" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="-0.0683402 -0.564672 0.572681 -0.201141 -0.565053 0.651086" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.201141 -0.565053 0.651086 -0.243862 -0.538477 0.73963" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.201141 -0.565053 0.651086 -0.29552 -0.610536 0.686119" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.0683402 -0.564672 0.572681 -0.177884 -0.621372 0.675056" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.177884 -0.621372 0.675056 -0.264434 -0.618198 0.738675" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.177884 -0.621372 0.675056 -0.268306 -0.654549 0.711897" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.177884 -0.621372 0.675056 -0.273995 -0.656589 0.711003" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.362728 0.0753333 -0.597304 0.535886" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="0.0753333 -0.597304 0.535886 0.129628 -0.585885 0.650386" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.129628 -0.585885 0.650386 0.143727 -0.604575 0.740811" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.129628 -0.585885 0.650386 0.13133 -0.554225 0.726149" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.0753333 -0.597304 0.535886 0.150808 -0.681509 0.611489" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.150808 -0.681509 0.611489 0.244909 -0.692948 0.664476" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.150808 -0.681509 0.611489 0.176314 -0.768397 0.657813" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.0753333 -0.597304 0.535886 0.215828 -0.599722 0.609369" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.215828 -0.599722 0.609369 0.325948 -0.630022 0.638941" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.215828 -0.599722 0.609369 0.308443 -0.639369 0.654388" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.215828 -0.599722 0.609369 0.294207 -0.581522 0.705288" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.003" fromto="-0.00499508 -0.384093 0.722975 0.0391959 -0.398757 0.715087" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0979455 0.033529 0.001" pos="-0.321984 -0.71585 0.633683" quat="0.452236 0.240529 0.348023 -0.78518" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0769221 0.0259794 0.001" pos="-0.306378 -0.691143 0.712342" quat="0.41646 0.186682 -0.160554 -0.875176" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0651034 0.0245356 0.001" pos="-0.0294714 -0.550273 0.857656" quat="0.845 0.302071 0.0130805 0.441087" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.114777 0.0492443 0.001" pos="0.0602967 -0.207001 0.744702" quat="0.391076 0.182725 -0.155111 0.888601" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0492062 0.0199704 0.001" pos="-0.292743 -0.663943 0.658823" quat="0.484458 0.438005 -0.27278 -0.706429" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0720041 0.0309336 0.001" pos="-0.0923458 -0.434189 0.722456" quat="0.235485 0.0340071 -0.252917 -0.937776" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.079252 0.0322711 0.001" pos="0.213731 -0.667674 0.73962" quat="0.929288 -0.0882753 0.0406457 -0.356342" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.105745 0.0328359 0.001" pos="-0.151785 -0.394796 0.807526" quat="0.00162267 0.0257953 0.281137 0.95932" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0801533 0.0354005 0.001" pos="0.369053 -0.652811 0.560143" quat="0.791487 0.371501 0.354873 -0.331059" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0473032 0.0208127 0.001" pos="-0.298027 -0.67016 0.731385" quat="0.451693 0.162435 -0.179285 -0.858746" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.121167 0.0402734 0.001" pos="0.243102 -0.708816 0.721974" quat="0.517646 -0.463345 -0.0459273 -0.717806" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.113607 0.0475024 0.001" pos="-0.134462 -0.497117 0.824152" quat="0.386777 0.392649 0.322784 0.769442" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0827589 0.0296533 0.001" pos="0.249953 -0.72737 0.570631" quat="0.909153 0.0678857 0.319523 -0.258337" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0934 0.0284371 0.001" pos="-0.180734 -0.620016 0.866716" quat="0.0128889 -0.176294 0.19009 -0.965723" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0451241 0.0189339 0.001" pos="-0.299501 -0.522357 0.724158" quat="0.168193 -0.0812237 0.280607 0.941474" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0546408 0.0166195 0.001" pos="0.013159 -0.432174 0.786357" quat="0.898087 -0.159964 -0.279978 -0.299104" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.117262 0.0368515 0.001" pos="-0.0510153 -0.733628 0.805548" quat="0.766415 0.185824 -0.233309 -0.568898" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0517698 0.018616 0.001" pos="0.213065 -0.26644 0.691547" quat="0.917758 -0.391282 -0.0245014 0.0633945" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0692766 0.0214406 0.001" pos="0.0136321 -0.293741 0.725878" quat="0.742201 -0.148793 0.000779751 0.65345" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0854126 0.0274715 0.001" pos="-0.344796 -0.612406 0.67875" quat="-0.0283809 -0.314699 -0.175732 0.93235" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0883236 0.0343131 0.001" pos="0.371571 -0.56734 0.643878" quat="0.959344 -0.159559 0.198394 0.12182" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0408681 0.015 0.001" pos="-0.325544 -0.628557 0.642587" quat="0.206254 0.43446 0.0444738 -0.875629" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0584947 0.0208804 0.001" pos="-0.000529195 -0.293561 0.755422" quat="0.661575 -0.0541459 0.021265 0.747619" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.120284 0.0402369 0.001" pos="-0.0239737 -0.760186 0.781004" quat="0.897353 0.0473739 0.0162103 -0.438464" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0965501 0.0347047 0.001" pos="0.377948 -0.608623 0.735281" quat="0.834074 0.1934 -0.466008 0.223055" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0639481 0.0209912 0.001" pos="0.20027 -0.266392 0.641434" quat="0.936937 -0.016819 0.295904 0.185224" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0965875 0.0352947 0.001" pos="-0.293364 -0.69148 0.620939" quat="0.616538 -0.100845 0.499941 -0.599808" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0977405 0.0427462 0.001" pos="-0.241999 -0.527023 0.780087" quat="0.540538 0.412372 0.0324668 0.732608" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.101878 0.0375674 0.001" pos="-0.130296 -0.324981 0.777947" quat="0.346713 0.134489 0.257301 0.891908" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0847826 0.0373784 0.001" pos="0.34195 -0.557511 0.678483" quat="0.896431 -0.0111699 -0.292147 0.333073" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0843768 0.0267513 0.001" pos="0.140477 -0.217575 0.764952" quat="0.642534 -0.187448 -0.240838 0.702859" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0501672 0.0222388 0.001" pos="-0.273772 -0.55776 0.751513" quat="0.611936 -0.0593688 -0.292517 0.732423" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.113861 0.0404978 0.001" pos="0.269512 -0.748032 0.632724" quat="0.71764 0.122004 -0.120192 -0.675027" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0551442 0.0193866 0.001" pos="-0.102168 -0.358613 0.788863" quat="0.375419 0.0515938 0.0351225 0.924751" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.103412 0.03917 0.001" pos="-0.341881 -0.480533 0.707614" quat="0.270491 -0.109464 0.107784 0.950387" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.124507 0.05 0.001" pos="0.255568 -0.491478 0.735626" quat="0.972253 -0.00139747 -0.0352687 0.231253" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.101428 0.0402052 0.001" pos="-0.347621 -0.655984 0.626676" quat="-0.0120382 0.399048 -0.0430741 -0.915839" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0624654 0.0240683 0.001" pos="0.0165386 -0.344534 0.832677" quat="0.892895 -0.102094 -0.266689 0.348127" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0528502 0.0161302 0.001" pos="-0.0539726 -0.672926 0.834739" quat="0.931352 0.199067 -0.302205 -0.0403531" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.120377 0.045978 0.001" pos="-0.16608 -0.513234 0.84457" quat="0.347081 0.265673 0.151999 0.886481" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.108142 0.0389569 0.001" pos="-0.321509 -0.715312 0.626869" quat="0.55476 0.294474 0.0207498 -0.777879" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0715271 0.0263195 0.001" pos="0.281319 -0.749869 0.616593" quat="0.827358 0.314782 0.112909 -0.451269" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0795247 0.0283246 0.001" pos="-0.14473 -0.607995 0.863806" quat="0.507014 0.208514 -0.491113 0.676954" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0428592 0.015 0.001" pos="0.154506 -0.366279 0.788551" quat="0.706785 0.188641 -0.487114 -0.477063" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0909847 0.0355908 0.001" pos="0.255596 -0.674608 0.717897" quat="0.705335 0.00433171 -0.597231 -0.381836" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0846144 0.0290473 0.001" pos="0.13465 -0.833897 0.601632" quat="0.311689 0.459458 -0.325043 -0.765569" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0696156 0.027263 0.001" pos="0.200151 -0.268439 0.710436" quat="0.883563 0.280592 0.180437 0.328676" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0526872 0.0193589 0.001" pos="-0.107926 -0.654036 0.84293" quat="0.838147 0.0915464 -0.402349 -0.356713" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.11059 0.0399003 0.001" pos="-0.215962 -0.738271 0.756494" quat="0.689765 0.00680221 -0.400729 -0.602987" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0620852 0.0236738 0.001" pos="-0.271828 -0.556047 0.698257" quat="0.461384 -0.146712 -0.0561792 0.873181" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0691737 0.0244553 0.001" pos="0.190137 -0.764565 0.736063" quat="0.698896 -0.327969 -0.561116 -0.298546" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0730913 0.0316984 0.001" pos="-0.0576156 -0.332202 0.827249" quat="0.223398 0.19753 -0.307235 0.903704" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0460974 0.018067 0.001" pos="0.312085 -0.674796 0.660959" quat="0.775011 -0.0661732 -0.259313 -0.572482" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0871229 0.0318489 0.001" pos="0.384349 -0.585635 0.619233" quat="0.9399 -0.145131 0.122315 0.28384" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.113523 0.044396 0.001" pos="-0.310484 -0.651911 0.831573" quat="0.156123 0.56465 -0.194905 0.786643" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0469737 0.015 0.001" pos="0.296576 -0.678452 0.693988" quat="0.677134 -0.155931 -0.388938 -0.604898" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.116435 0.0420587 0.001" pos="0.208162 -0.58952 0.790369" quat="-0.0879949 -0.513653 0.158198 -0.838684" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0862633 0.0372971 0.001" pos="-0.219027 -0.629939 0.753025" quat="0.0717872 0.181932 -0.242914 -0.950126" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.100584 0.0330854 0.001" pos="0.328384 -0.633565 0.734137" quat="0.827375 0.0509411 -0.557686 -0.0429171" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0465555 0.0191795 0.001" pos="0.251698 -0.598859 0.677729" quat="0.732558 -0.305392 -0.591397 -0.142631" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0985427 0.0340815 0.001" pos="-0.16352 -0.374311 0.778353" quat="0.113733 -0.123249 -0.414697 0.894372" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0439265 0.0180639 0.001" pos="-0.271952 -0.695562 0.75405" quat="0.655926 -0.197049 -0.353971 -0.636897" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.053571 0.0236763 0.001" pos="-0.00276484 -0.339883 0.826953" quat="0.761273 0.357516 0.0117351 0.54084" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0895586 0.0358966 0.001" pos="-0.122604 -0.465666 0.739866" quat="0.272753 0.189071 -0.256502 -0.90778" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0632629 0.0242789 0.001" pos="-0.0892264 -0.352198 0.730511" quat="0.30359 0.0729168 0.221073 0.923928" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.107187 0.0363092 0.001" pos="0.0926594 -0.796577 0.727108" quat="0.235561 -0.357282 -0.0300226 -0.903305" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.041456 0.0175153 0.001" pos="0.190696 -0.267475 0.683949" quat="0.74897 0.619511 0.233419 0.0276616" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0486008 0.0189256 0.001" pos="-0.26376 -0.616375 0.745509" quat="0.285311 0.422736 -0.105942 0.853621" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0505163 0.0205002 0.001" pos="0.360791 -0.619314 0.620479" quat="0.900381 -0.298031 0.208319 0.238946" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.118396 0.05 0.001" pos="0.0440862 -0.414542 0.874918" quat="0.910894 0.163837 -0.376861 0.0375006" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0579107 0.0184283 0.001" pos="-0.0512788 -0.328858 0.818119" quat="0.579739 -0.160916 -0.390977 0.696525" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.114852 0.0357266 0.001" pos="0.24411 -0.774834 0.759665" quat="0.595805 -0.415782 -0.182054 -0.662569" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0493917 0.0187189 0.001" pos="-0.165015 -0.641606 0.82258" quat="0.210069 0.138423 -0.395879 0.88317" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.115013 0.0415176 0.001" pos="-0.222607 -0.633751 0.824084" quat="0.608365 -0.454847 -0.0663245 -0.646999" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.121282 0.0497031 0.001" pos="-0.330161 -0.467972 0.668227" quat="0.301979 -0.171338 -0.0932166 0.933147" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0633557 0.0206214 0.001" pos="0.0230924 -0.445092 0.831182" quat="0.808056 -0.439893 -0.0200944 -0.391326" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0814566 0.0328514 0.001" pos="0.364345 -0.634066 0.727334" quat="0.77224 -0.320441 -0.496572 -0.233194" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0427535 0.017853 0.001" pos="0.354797 -0.620081 0.625845" quat="0.834005 -0.453596 0.14462 0.278876" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0405606 0.0164532 0.001" pos="-0.291489 -0.611481 0.718877" quat="0.379329 0.12626 -0.0625972 0.914467" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0559752 0.0176987 0.001" pos="0.228758 -0.723141 0.717249" quat="0.497722 -0.517374 -0.199985 -0.666785" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0881802 0.0308585 0.001" pos="0.264832 -0.755852 0.62411" quat="0.984121 0.112802 0.0551109 -0.125478" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0503189 0.0208564 0.001" pos="0.287401 -0.666085 0.625563" quat="0.915545 -0.168164 0.251256 0.26527" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.109179 0.0337804 0.001" pos="-0.0379512 -0.244784 0.788872" quat="0.53625 -0.000485621 -0.0395494 0.843132" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0905225 0.0276849 0.001" pos="0.165214 -0.235597 0.618458" quat="0.714744 -0.372401 0.169242 0.567288" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.115588 0.0465742 0.001" pos="0.352733 -0.62573 0.519906" quat="0.879555 0.130954 0.444866 -0.106431" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0582843 0.0244029 0.001" pos="-0.309811 -0.606652 0.740721" quat="0.416812 0.113061 -0.319706 0.84337" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.098611 0.0394048 0.001" pos="-0.0890723 -0.618609 0.904536" quat="0.695138 0.333898 -0.414205 0.483456" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.114551 0.0358241 0.001" pos="-0.023037 -0.43509 0.879964" quat="0.451883 -0.386958 -0.145137 -0.79057" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0734556 0.0277269 0.001" pos="-0.115795 -0.382925 0.792526" quat="0.0654096 0.049099 0.289995 0.953527" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0850741 0.0327933 0.001" pos="0.0464899 -0.510353 0.710576" quat="0.254399 -0.118135 -0.517366 0.808491" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0524115 0.0186057 0.001" pos="-0.285944 -0.558617 0.726896" quat="0.523449 0.00451641 0.0809193 0.848194" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.123431 0.0470067 0.001" pos="-0.241305 -0.66873 0.762589" quat="0.625153 -0.172169 -0.226853 -0.726691" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0932047 0.033999 0.001" pos="-0.301388 -0.7434 0.656513" quat="0.588729 0.0453995 0.356106 -0.724242" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0898929 0.0300813 0.001" pos="-0.119286 -0.74436 0.741921" quat="0.659334 -0.0290756 0.345896 -0.666925" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.110749 0.0388464 0.001" pos="0.280486 -0.584445 0.698439" quat="0.564329 0.620539 0.237514 0.48995" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0718508 0.027045 0.001" pos="0.122114 -0.832882 0.63667" quat="0.425237 0.0845203 0.10844 -0.894578" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.11785 0.05 0.001" pos="0.392016 -0.6784 0.534329" quat="0.864997 -0.0209049 0.459992 -0.199378" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0854014 0.0284577 0.001" pos="-0.324376 -0.59613 0.771259" quat="0.39649 0.252131 -0.198668 0.860091" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.071594 0.0237325 0.001" pos="-0.117105 -0.407108 0.805585" quat="0.0557855 -0.0295947 0.11942 -0.990833" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.120153 0.05 0.001" pos="0.258024 -0.522061 0.720014" quat="0.867154 0.467679 0.016887 0.170399" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0916755 0.0335057 0.001" pos="-0.316456 -0.606505 0.651218" quat="-0.0386997 -0.317151 -0.300291 0.898745" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.107703 0.0475405 0.001" pos="0.280824 -0.658911 0.753935" quat="0.424782 -0.5961 -0.21953 -0.645005" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0544761 0.0181377 0.001" pos="-0.0407601 -0.385241 0.805693" quat="0.227088 -0.333113 -0.247835 -0.880934" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0615004 0.0200815 0.001" pos="0.180807 -0.595983 0.766898" quat="0.687919 0.591734 -0.41866 -0.0366268" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.088638 0.0274642 0.001" pos="-0.230141 -0.694261 0.780426" quat="0.483111 -0.485364 0.0160627 -0.728538" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0674525 0.0227338 0.001" pos="-0.310933 -0.629043 0.779379" quat="0.112963 0.513074 0.14082 0.839145" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0430806 0.015 0.001" pos="-0.0145529 -0.320214 0.738187" quat="0.595779 -0.112747 -0.111163 0.787387" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.101131 0.0415616 0.001" pos="0.346185 -0.652516 0.6271" quat="0.955106 0.0228106 0.103738 -0.276571" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0611602 0.022533 0.001" pos="-0.247712 -0.604034 0.772449" quat="0.639416 -0.188193 -0.226677 -0.710175" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0995676 0.0312759 0.001" pos="-0.349555 -0.579764 0.748748" quat="0.357974 0.197316 0.0391196 0.911806" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.085888 0.0279462 0.001" pos="-0.303592 -0.613893 0.727249" quat="0.346426 -0.118332 0.075341 -0.927529" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0859361 0.0360919 0.001" pos="0.162084 -0.831899 0.585671" quat="0.621768 0.247663 0.240993 -0.702844" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0510542 0.0202245 0.001" pos="0.154285 -0.377775 0.774964" quat="0.738074 0.14658 -0.430398 -0.498516" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.112443 0.05 0.001" pos="0.24547 -0.685415 0.74034" quat="0.556045 -0.400969 -0.0802397 -0.723602" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0947269 0.0363982 0.001" pos="0.376336 -0.586256 0.597223" quat="0.939936 -0.14464 0.190511 0.243528" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.12464 0.05 0.001" pos="-0.260122 -0.674804 0.773422" quat="0.226842 0.169052 -0.106483 -0.953218" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.106131 0.040178 0.001" pos="0.346533 -0.656869 0.742853" quat="0.774895 -0.26079 -0.471008 -0.331176" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0450095 0.0171449 0.001" pos="-0.125791 -0.709979 0.770456" quat="0.59766 -0.0349312 0.399631 -0.694174" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.117061 0.0359549 0.001" pos="0.34015 -0.601868 0.534571" quat="0.931916 0.0741181 0.354941 0.00749033" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0466083 0.0159453 0.001" pos="0.255777 -0.659861 0.715296" quat="0.492696 0.587753 -0.0771626 0.637058" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0627792 0.0265739 0.001" pos="-0.223492 -0.650378 0.682372" quat="0.691779 0.155403 -0.349743 -0.612349" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.124786 0.05 0.001" pos="0.0629265 -0.19241 0.644648" quat="0.488104 -0.0476032 0.266703 0.829673" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.122816 0.0404443 0.001" pos="0.020546 -0.653216 0.754809" quat="0.213505 -0.156642 -0.0424446 -0.963368" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.098675 0.0439264 0.001" pos="0.201769 -0.235964 0.62609" quat="0.874835 0.152403 0.382887 0.254628" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.120541 0.0440559 0.001" pos="0.273913 -0.274136 0.733551" quat="0.992987 0.036657 -0.107452 0.0329845" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0821562 0.0285228 0.001" pos="-0.00111279 -0.421779 0.854415" quat="0.635221 -0.120652 -0.456815 -0.610948" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.120268 0.0406778 0.001" pos="-0.171356 -0.627014 0.79598" quat="0.825074 -0.100483 -0.399156 -0.387081" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0807763 0.0289916 0.001" pos="-0.185569 -0.474039 0.776866" quat="0.854025 0.25565 -0.120148 0.436862" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.103827 0.0406908 0.001" pos="-0.191396 -0.585315 0.836111" quat="0.13123 0.157334 -0.207606 0.956517" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0718683 0.0261862 0.001" pos="-0.304881 -0.658395 0.635426" quat="0.0804243 0.422905 0.0283635 -0.902152" material="leaf"/>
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
    <body name="avocado" pos="0.0426211 -0.364668 0.587815" quat="0.992631 0.116367 0.0337863 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0197003 0.0197003 0.0262293" pos="0 0 -0.00744622" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0141061 0.0141061 0.0238833" pos="0 0 0.00979229" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0316755 -0.00135803 -0.0004212 0.064844" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00135803 -0.0004212 0.064844 -0.00543212 -0.0016848 0.0980125" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00543212 -0.0016848 0.0980125 -0.0122223 -0.0037908 0.131181" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0427261 -0.0886984 0.621219" xyaxes="-0.996877 -0.0789744 0 0.0108307 -0.136714 0.990551" fovy="69.4"/>
  </worldbody>
</mujoco>
