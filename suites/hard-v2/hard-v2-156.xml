<mujoco model="hard-v2-156">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.343879" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.343879 0.0538239 -0.522663 0.488637" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0538239 -0.522663 0.488637 0.0897696 -0.55566 0.59936" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.0897696 -0.55566 0.59936 0.0928773 -0.527981 0.667973" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.0897696 -0.55566 0.59936 0.136664 -0.53546 0.651601" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.0538239 -0.522663 0.488637 0.15219 -0.51792 0.553307" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="0.15219 -0.51792 0.553307 0.187734 -0.491124 0.615812" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.15219 -0.51792 0.553307 0.197556 -0.508773 0.614873" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.15219 -0.51792 0.553307 0.22803 -0.538233 0.583359" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0538239 -0.522663 0.488637 0.13736 -0.467413 0.547962" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.13736 -0.467413 0.547962 0.161628 -0.397832 0.58528" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.13736 -0.467413 0.547962 0.162727 -0.43781 0.614125" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.13736 -0.467413 0.547962 0.179073 -0.434892 0.615697" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.343879 -0.106766 -0.460462 0.600465" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.106766 -0.460462 0.600465 -0.224703 -0.496489 0.737888" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.224703 -0.496489 0.737888 -0.267066 -0.535483 0.840342" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.224703 -0.496489 0.737888 -0.273881 -0.546107 0.831739" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="-0.106766 -0.460462 0.600465 -0.159603 -0.506756 0.783908" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.159603 -0.506756 0.783908 -0.160087 -0.53845 0.910478" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.159603 -0.506756 0.783908 -0.152446 -0.528436 0.900457" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.159603 -0.506756 0.783908 -0.209507 -0.557497 0.878184" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.106766 -0.460462 0.600465 -0.250791 -0.394314 0.731117" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.250791 -0.394314 0.731117 -0.269503 -0.397427 0.745416" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.012" fromto="0.01 -0.5 0.343879 -0.0164601 -0.572792 0.466007" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="-0.0164601 -0.572792 0.466007 -0.103912 -0.616495 0.509608" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="-0.103912 -0.616495 0.509608 -0.158171 -0.620803 0.562864" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.103912 -0.616495 0.509608 -0.152809 -0.65791 0.561568" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.103912 -0.616495 0.509608 -0.172605 -0.624141 0.50062" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="-0.0164601 -0.572792 0.466007 -0.0771083 -0.564982 0.54997" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.0771083 -0.564982 0.54997 -0.0972471 -0.523218 0.605557" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.0771083 -0.564982 0.54997 -0.144093 -0.55906 0.580897" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="-0.0164601 -0.572792 0.466007 -0.0818881 -0.631461 0.524536" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.0818881 -0.631461 0.524536 -0.134375 -0.667216 0.52882" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.0818881 -0.631461 0.524536 -0.1164 -0.700572 0.554817" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.003" fromto="0.0928773 -0.527981 0.667973 0.0219909 -0.390719 0.669029" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.117306 0.0411204 0.001" pos="-0.278303 -0.638878 0.524233" quat="0.0888642 -0.13359 0.113805 0.980462" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0586047 0.0179778 0.001" pos="0.155844 -0.425088 0.640594" quat="0.701849 0.216399 -0.630122 0.252042" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0564087 0.0221272 0.001" pos="-0.243865 -0.519779 0.889037" quat="0.67416 0.492254 -0.292131 0.466748" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0581173 0.0236689 0.001" pos="-0.185381 -0.463958 0.897399" quat="0.462763 0.274798 0.0215503 0.842539" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0600173 0.0239407 0.001" pos="-0.148721 -0.542321 0.650305" quat="0.491083 0.433023 -0.435058 0.618104" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.113005 0.0383744 0.001" pos="0.0788196 -0.354845 0.662525" quat="0.370917 0.238671 -0.358728 0.822661" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0522211 0.0175508 0.001" pos="-0.223473 -0.585926 0.522316" quat="0.296256 0.184036 0.0370194 0.936479" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0426377 0.0184395 0.001" pos="-0.0997 -0.510348 0.910043" quat="0.910982 0.361031 -0.0641988 0.188803" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0856144 0.0342273 0.001" pos="-0.177966 -0.658348 0.44419" quat="-0.0406131 -0.469366 -0.0807477 0.878366" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0602291 0.018161 0.001" pos="-0.235521 -0.5248 0.890206" quat="0.858234 0.0261251 -0.487302 0.159024" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0578449 0.0242543 0.001" pos="0.136615 -0.597412 0.678046" quat="0.774605 -0.119916 -0.316628 -0.534185" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0846137 0.0261984 0.001" pos="-0.22418 -0.595532 0.917048" quat="0.372251 0.036976 -0.310508 -0.873869" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.11697 0.0456935 0.001" pos="0.112087 -0.52567 0.702506" quat="-0.0392134 -0.495795 0.167504 -0.85123" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0742496 0.0254096 0.001" pos="-0.0778053 -0.519497 0.939391" quat="0.954778 -0.222182 -0.185482 0.0680479" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0437461 0.0184639 0.001" pos="-0.177206 -0.607013 0.573471" quat="0.4627 -0.0638399 0.25346 -0.847107" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.054511 0.0177289 0.001" pos="0.139627 -0.456973 0.648494" quat="0.307196 0.288746 -0.0503937 0.905382" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0726453 0.0299639 0.001" pos="-0.194294 -0.45722 0.918474" quat="0.517751 -0.0208246 -0.455282 0.724029" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0612609 0.0236589 0.001" pos="0.141165 -0.445634 0.680992" quat="-0.227128 -0.447071 0.511892 -0.697501" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0942191 0.0288298 0.001" pos="0.294783 -0.52412 0.571556" quat="0.957547 -0.219552 0.184891 -0.0267718" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0825172 0.0274247 0.001" pos="0.150638 -0.442825 0.633389" quat="0.772942 -0.0112317 0.0743012 0.630011" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.103253 0.036435 0.001" pos="-0.243084 -0.62198 0.916975" quat="0.386021 -0.00590117 -0.0716813 -0.919682" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0666998 0.0203375 0.001" pos="-0.252733 -0.468011 0.875074" quat="0.680571 0.267278 -0.252074 0.633912" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0437446 0.0190606 0.001" pos="-0.212962 -0.581582 0.503932" quat="0.382524 0.100903 0.164628 0.903544" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0714336 0.0295849 0.001" pos="-0.178911 -0.588629 0.588723" quat="0.413622 0.220902 -0.26085 0.843846" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.123153 0.05 0.001" pos="-0.333593 -0.510073 0.862746" quat="0.140011 0.0221872 0.138649 0.980143" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0555282 0.0232314 0.001" pos="-0.333576 -0.511255 0.845741" quat="0.129221 0.245148 0.621681 0.73261" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.123198 0.0489118 0.001" pos="-0.170986 -0.62248 0.875629" quat="0.877402 -0.238647 -0.0925629 -0.405765" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0607086 0.02444 0.001" pos="0.0587484 -0.577485 0.713977" quat="0.485064 -0.198285 -0.300606 -0.796889" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0749188 0.0302665 0.001" pos="-0.148751 -0.608485 0.920545" quat="0.771872 -0.491983 -0.0505163 -0.399517" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0458099 0.0162273 0.001" pos="-0.190859 -0.658856 0.454148" quat="0.213237 0.551763 -0.217234 -0.776465" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0693764 0.0265673 0.001" pos="-0.267259 -0.503688 0.854611" quat="0.21243 0.073569 0.0410988 0.973536" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.106234 0.0470974 0.001" pos="0.0824007 -0.320626 0.551643" quat="0.391895 -0.205259 -0.192882 0.875833" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.117663 0.0385619 0.001" pos="0.316787 -0.49507 0.498363" quat="0.927158 0.00213019 0.33517 0.167435" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.10921 0.0403589 0.001" pos="-0.0838985 -0.627111 0.885999" quat="0.881952 -0.0567712 0.00138613 -0.467906" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0959 0.0420995 0.001" pos="-0.145083 -0.652944 0.408451" quat="0.454754 0.384224 0.405129 -0.69386" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.110214 0.0384528 0.001" pos="-0.151686 -0.60813 0.684814" quat="-0.0253892 -0.626458 0.33056 -0.705433" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0421751 0.015 0.001" pos="-0.264972 -0.562636 0.865295" quat="-0.0196888 0.120664 -0.51124 -0.850698" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0482115 0.0156717 0.001" pos="0.0412682 -0.497648 0.655237" quat="0.302126 0.0817721 0.135367 0.940058" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.11181 0.0493164 0.001" pos="-0.270514 -0.50428 0.92694" quat="-0.00102488 0.196935 0.421822 0.885032" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0545277 0.0220072 0.001" pos="-0.260029 -0.516672 0.861664" quat="0.196335 0.0814928 0.126956 0.968862" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0936409 0.04174 0.001" pos="-0.36867 -0.507913 0.810717" quat="0.125681 0.0321917 0.299468 0.945245" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0842879 0.0296581 0.001" pos="-0.230291 -0.586692 0.913851" quat="0.319341 0.0870563 -0.508261 -0.795055" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0601905 0.0265249 0.001" pos="-0.134976 -0.451134 0.865724" quat="0.801816 0.00766669 -0.250979 0.542256" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.123612 0.0401826 0.001" pos="-0.226118 -0.5893 0.479185" quat="0.12115 0.368899 0.0196714 -0.92133" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0419507 0.0151883 0.001" pos="0.231155 -0.424586 0.596018" quat="0.95947 -0.205504 0.142945 0.129432" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.118493 0.0482476 0.001" pos="-0.199949 -0.666789 0.415566" quat="-0.181854 0.446951 -0.355053 -0.800688" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.105424 0.0469182 0.001" pos="-0.104472 -0.678607 0.650958" quat="0.242427 -0.625986 -0.113008 -0.73253" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0745899 0.0230298 0.001" pos="-0.205179 -0.598574 0.528699" quat="0.120174 0.379327 -0.307324 -0.86442" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.10132 0.037626 0.001" pos="-0.0808035 -0.445754 0.935163" quat="0.898298 0.0524368 -0.174202 0.399956" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0459653 0.0194887 0.001" pos="0.132585 -0.587096 0.673597" quat="0.772089 -0.0138201 -0.412226 -0.483485" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0759589 0.0309056 0.001" pos="-0.232888 -0.56321 0.876568" quat="0.265428 -0.0454107 -0.248334 -0.930492" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.061981 0.0227961 0.001" pos="0.152204 -0.569649 0.681705" quat="0.869837 0.367149 -0.307208 -0.119198" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0527971 0.0177049 0.001" pos="-0.32082 -0.572925 0.822877" quat="0.320474 0.0293966 0.320188 -0.891017" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0563602 0.0201319 0.001" pos="-0.113422 -0.749052 0.504184" quat="0.710556 -0.0708974 0.531252 -0.455912" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0954195 0.0388548 0.001" pos="-0.240823 -0.597827 0.575168" quat="0.269546 0.063079 -0.102748 0.95541" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0743487 0.0238455 0.001" pos="-0.235545 -0.431392 0.804313" quat="0.644884 0.215298 -0.261838 0.68499" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0614052 0.0226625 0.001" pos="-0.31487 -0.344213 0.722092" quat="0.309619 -0.233944 -0.296111 0.872768" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.119273 0.0380084 0.001" pos="-0.226414 -0.734515 0.519199" quat="0.451506 -0.170824 0.189551 -0.855004" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0941644 0.0418864 0.001" pos="0.280846 -0.578087 0.60164" quat="0.933613 -0.0992826 0.0999495 -0.329425" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.102524 0.0320346 0.001" pos="-0.382003 -0.550572 0.821008" quat="0.0541416 0.0898727 -0.119555 -0.987268" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.120667 0.0483222 0.001" pos="-0.302566 -0.52872 0.754045" quat="0.612052 -0.0595104 0.0246749 -0.788189" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.117663 0.0402331 0.001" pos="-0.336092 -0.578141 0.844283" quat="0.0834438 0.126258 0.0366135 -0.987803" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0680449 0.0216397 0.001" pos="0.152255 -0.468338 0.611926" quat="0.827842 0.0198854 0.177733 0.531689" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.110643 0.0423772 0.001" pos="0.129543 -0.324766 0.61324" quat="0.585738 -0.0541797 -0.175877 0.789331" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0737427 0.0317136 0.001" pos="-0.0721485 -0.558502 0.891738" quat="0.977598 0.0576709 -0.0709931 -0.18957" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.112394 0.0487987 0.001" pos="0.0834055 -0.300527 0.559935" quat="0.427092 -0.102884 0.0165524 0.898183" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0982 0.0389453 0.001" pos="-0.198441 -0.717641 0.486262" quat="0.11191 0.305999 -0.108851 -0.939144" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.114812 0.0415498 0.001" pos="-0.224654 -0.457089 0.933014" quat="0.77117 0.251618 -0.319892 0.489545" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0682445 0.0253525 0.001" pos="-0.127026 -0.455945 0.929156" quat="0.807243 -0.0545832 -0.287303 0.512675" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.104958 0.0352509 0.001" pos="-0.197763 -0.629665 0.808328" quat="0.822805 -0.224028 0.0512089 -0.51979" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0752638 0.02948 0.001" pos="0.247859 -0.444398 0.59474" quat="0.924538 -0.37927 0.035974 0.00942622" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0711712 0.0315787 0.001" pos="-0.212729 -0.571567 0.445379" quat="0.332294 -0.395939 -0.0534218 0.854377" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0432218 0.015 0.001" pos="-0.1778 -0.583492 0.469996" quat="0.38552 -0.327556 0.0171034 0.862432" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.051741 0.0195255 0.001" pos="-0.13367 -0.467032 0.906792" quat="0.794252 -0.139529 -0.342184 0.482292" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0875572 0.0326512 0.001" pos="0.139333 -0.450401 0.665505" quat="0.364307 0.3879 -0.0262769 0.846241" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0927276 0.0316173 0.001" pos="0.0981122 -0.358546 0.597845" quat="0.452216 -0.221621 -0.490209 0.711393" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0728948 0.0254392 0.001" pos="-0.293957 -0.533133 0.87836" quat="0.139285 -0.0139692 -0.105917 0.984473" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0516621 0.0159653 0.001" pos="-0.179108 -0.589188 0.906945" quat="0.542327 -0.0768182 0.0287096 -0.836156" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0602328 0.0192936 0.001" pos="-0.142686 -0.602952 0.903934" quat="0.645778 0.384489 -0.363513 -0.550452" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.101738 0.0344921 0.001" pos="-0.160175 -0.57059 0.693921" quat="0.521846 -0.380167 -0.570392 -0.507743" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.106583 0.0354783 0.001" pos="-0.189765 -0.725424 0.505543" quat="0.475686 -0.169824 0.294959 -0.811099" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0467455 0.0157377 0.001" pos="0.139814 -0.504429 0.64486" quat="-0.212207 -0.40398 0.480459 -0.748951" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.050639 0.0217711 0.001" pos="0.0946461 -0.432845 0.603366" quat="0.133738 0.300668 0.208626 0.920971" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0831261 0.0275999 0.001" pos="-0.124909 -0.762346 0.521197" quat="0.694154 0.217403 -0.15561 -0.668335" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.102714 0.035587 0.001" pos="-0.257257 -0.483105 0.90377" quat="-0.00403984 0.255958 0.636812 0.727283" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0588305 0.0217011 0.001" pos="-0.242642 -0.61802 0.851916" quat="0.523459 -0.0398329 0.397126 -0.752791" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0662296 0.0265341 0.001" pos="0.131906 -0.591009 0.690908" quat="0.824503 0.258477 -0.426043 -0.268088" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.117247 0.0424196 0.001" pos="-0.231851 -0.580351 0.633722" quat="0.436952 -0.0990643 -0.739306 0.502679" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0888861 0.0304507 0.001" pos="-0.197473 -0.517811 0.915421" quat="0.90019 0.156862 -0.37361 0.159587" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.124085 0.0405111 0.001" pos="-0.000509587 -0.424766 0.622693" quat="0.919743 0.0428612 -0.0489403 0.387092" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0736731 0.0235949 0.001" pos="-0.177588 -0.505555 0.525462" quat="0.412381 -0.208084 0.214229 0.860667" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0547755 0.0223936 0.001" pos="-0.147041 -0.591684 0.871203" quat="0.7201 -0.185773 0.13607 -0.654545" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0648663 0.0225735 0.001" pos="-0.198575 -0.651396 0.498829" quat="0.128728 0.227449 0.175851 -0.94909" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0520775 0.0207467 0.001" pos="0.168308 -0.48097 0.628602" quat="0.856917 0.0396238 0.221506 0.463743" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0800935 0.0299519 0.001" pos="-0.121723 -0.674801 0.623535" quat="0.691549 -0.376153 -0.258942 -0.559658" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0744424 0.0295524 0.001" pos="-0.34642 -0.498491 0.853436" quat="0.286452 0.111525 -0.0535287 0.950075" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0464374 0.0202479 0.001" pos="0.212234 -0.538029 0.647023" quat="0.836002 0.0223078 -0.315794 -0.448193" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.059392 0.0257043 0.001" pos="0.161573 -0.367851 0.598753" quat="0.663517 -0.0226472 0.0032283 0.747811" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0699568 0.0222008 0.001" pos="0.0162823 -0.547115 0.691017" quat="0.0512321 -0.223145 0.15607 -0.960845" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0438816 0.015 0.001" pos="0.205263 -0.434967 0.569891" quat="0.97233 -0.147724 0.0769494 0.163801" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0951151 0.0296793 0.001" pos="-0.193485 -0.523984 0.545298" quat="0.497828 0.0366811 0.0456004 0.865299" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.102811 0.0371529 0.001" pos="-0.138757 -0.643595 0.916408" quat="0.885204 -0.129155 -0.120469 -0.430371" material="leaf"/>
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
    <body name="avocado" pos="0.00196884 -0.388517 0.55004" quat="0.995118 -0.0377246 0.0911937 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0216233 0.0216233 0.0294722" pos="0 0 -0.00594994" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0169588 0.0169588 0.0275976" pos="0 0 0.00782458" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0334222 -0.000210216 -0.00125192 0.0623281" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000210216 -0.00125192 0.0623281 -0.000840862 -0.00500767 0.0912341" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.000840862 -0.00500767 0.0912341 -0.00189194 -0.0112673 0.12014" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0197283 -0.103784 0.532735" xyaxes="-0.992588 0.121527 0 0.00429022 0.0350408 0.999377" fovy="69.4"/>
  </worldbody>
</mujoco>
