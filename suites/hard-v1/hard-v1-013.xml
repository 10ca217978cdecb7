<mujoco model="hard-v1-013">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.330306" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.330306 -0.0365556 -0.476954 0.477642" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0365556 -0.476954 0.477642 -0.0914513 -0.41325 0.532409" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.0914513 -0.41325 0.532409 -0.140452 -0.400862 0.573486" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.0914513 -0.41325 0.532409 -0.155802 -0.393996 0.564839" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.0914513 -0.41325 0.532409 -0.107426 -0.358469 0.583655" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.0365556 -0.476954 0.477642 -0.0335136 -0.381842 0.55602" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.0335136 -0.381842 0.55602 -0.0598542 -0.32471 0.616235" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.0335136 -0.381842 0.55602 -0.0667222 -0.3106 0.576972" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.0335136 -0.381842 0.55602 -0.0171881 -0.345218 0.629463" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.0365556 -0.476954 0.477642 -0.0880241 -0.391766 0.52135" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.0880241 -0.391766 0.52135 -0.0952989 -0.307932 0.5378" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.0880241 -0.391766 0.52135 -0.117819 -0.342033 0.575281" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.0880241 -0.391766 0.52135 -0.137858 -0.339559 0.532876" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.012" fromto="0.01 -0.5 0.330306 -0.0482021 -0.564966 0.485919" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="-0.0482021 -0.564966 0.485919 -0.147157 -0.544146 0.54398" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="-0.147157 -0.544146 0.54398 -0.198599 -0.504764 0.591445" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.006" fromto="-0.147157 -0.544146 0.54398 -0.198586 -0.511616 0.611642" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="-0.0482021 -0.564966 0.485919 -0.137015 -0.636617 0.554923" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="-0.137015 -0.636617 0.554923 -0.176611 -0.712249 0.593483" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.006" fromto="-0.137015 -0.636617 0.554923 -0.205431 -0.64271 0.623814" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.330306 0.00944614 -0.65776 0.528719" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.00944614 -0.65776 0.528719 0.0367586 -0.797837 0.584139" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.0367586 -0.797837 0.584139 0.022825 -0.879987 0.650722" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.0367586 -0.797837 0.584139 0.0105917 -0.900738 0.589914" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.0367586 -0.797837 0.584139 0.082028 -0.895587 0.602259" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.00944614 -0.65776 0.528719 -0.0314073 -0.790802 0.605164" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.0314073 -0.790802 0.605164 -0.0374123 -0.898604 0.621968" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.0314073 -0.790802 0.605164 -0.099167 -0.871392 0.652389" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="-0.0314073 -0.790802 0.605164 -0.0156109 -0.892795 0.676935" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="0.00944614 -0.65776 0.528719 0.0733061 -0.761352 0.678231" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.0733061 -0.761352 0.678231 0.0772258 -0.868173 0.747372" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.0733061 -0.761352 0.678231 0.134076 -0.795174 0.780671" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.0733061 -0.761352 0.678231 0.0504473 -0.848254 0.768478" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.012" fromto="0.01 -0.5 0.330306 0.0591011 -0.531878 0.495035" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00848528" fromto="0.0591011 -0.531878 0.495035 0.149952 -0.515136 0.550572" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.006" fromto="0.149952 -0.515136 0.550572 0.183927 -0.487226 0.600611" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.006" fromto="0.149952 -0.515136 0.550572 0.199727 -0.472973 0.594617" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00848528" fromto="0.0591011 -0.531878 0.495035 0.14446 -0.501587 0.552756" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.006" fromto="0.14446 -0.501587 0.552756 0.184816 -0.458878 0.588942" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.006" fromto="0.14446 -0.501587 0.552756 0.206338 -0.451755 0.55943" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.012" fromto="0.01 -0.5 0.330306 0.0421334 -0.437822 0.538492" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.0069282" fromto="0.0421334 -0.437822 0.538492 0.0135079 -0.33106 0.627894" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.004" fromto="0.0135079 -0.33106 0.627894 0.0204375 -0.29932 0.685048" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.004" fromto="0.0135079 -0.33106 0.627894 0.0329357 -0.295781 0.659192" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.004" fromto="0.0135079 -0.33106 0.627894 0.0243326 -0.293822 0.642342" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.0069282" fromto="0.0421334 -0.437822 0.538492 0.0753383 -0.296684 0.636531" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.0069282" fromto="0.0421334 -0.437822 0.538492 0.0182125 -0.396099 0.696605" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.004" fromto="0.0182125 -0.396099 0.696605 0.0304151 -0.322986 0.780413" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.004" fromto="0.0182125 -0.396099 0.696605 0.00350634 -0.324046 0.771059" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.004" fromto="0.0182125 -0.396099 0.696605 0.0442866 -0.374991 0.810789" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.003" fromto="0.0254608 -0.408741 0.648695 0.0244016 -0.363468 0.636588" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0948421 0.0413939 0.001" pos="0.0655569 -0.718146 0.809669" quat="0.47217 0.348274 -0.275248 0.761577" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.111108 0.039422 0.001" pos="-0.0974693 -0.916907 0.544421" quat="0.218446 0.071478 0.542386 -0.808078" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0712209 0.0292444 0.001" pos="0.118414 -0.342003 0.537531" quat="0.879762 -0.31334 0.122245 0.335996" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0492434 0.0203974 0.001" pos="-0.104374 -0.274568 0.483943" quat="0.455458 -0.470623 0.15359 0.73992" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0757192 0.0275978 0.001" pos="-0.175336 -0.838774 0.679684" quat="0.108836 0.203614 0.219135 0.947985" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0927049 0.0358642 0.001" pos="-0.0310353 -0.285137 0.574275" quat="0.921558 0.0301595 0.0443418 0.38452" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0507172 0.0198466 0.001" pos="-0.144382 -0.488452 0.613024" quat="0.75202 0.370652 -0.232491 0.492981" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.12139 0.0452808 0.001" pos="0.266147 -0.393731 0.500946" quat="0.849961 -0.275173 0.261192 0.365547" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0659666 0.021157 0.001" pos="0.00821344 -0.949898 0.626325" quat="0.804768 -0.0485981 0.398452 -0.437291" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.121856 0.05 0.001" pos="-0.0947193 -0.888162 0.507424" quat="0.427947 0.303047 0.31547 -0.790887" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0719181 0.0284589 0.001" pos="0.267063 -0.465876 0.561716" quat="0.944504 0.284676 0.140238 -0.0848852" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0523112 0.0208694 0.001" pos="-0.168212 -0.327136 0.47602" quat="0.301669 -0.398808 0.314621 0.806822" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0508961 0.0160725 0.001" pos="-0.174679 -0.410468 0.506289" quat="0.106515 0.340788 0.123911 -0.925832" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0897758 0.0390483 0.001" pos="0.269115 -0.451942 0.531884" quat="0.960442 -0.0866765 0.249759 0.087508" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0577379 0.0184175 0.001" pos="-0.0627726 -0.33485 0.789849" quat="0.0591339 -0.175503 -0.184098 -0.965303" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0986049 0.0310357 0.001" pos="0.134845 -0.360377 0.614797" quat="0.52482 -0.0755111 -0.330963 0.780593" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0607475 0.0204557 0.001" pos="0.0579495 -0.905871 0.724077" quat="0.687383 0.24514 0.0873086 -0.678077" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.114999 0.0366862 0.001" pos="0.160696 -0.360517 0.759355" quat="0.986964 -0.132237 -0.00639236 0.0915169" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.075103 0.0314663 0.001" pos="-0.0775209 -0.293728 0.503478" quat="0.778788 0.154088 0.257695 0.550762" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.110523 0.0426207 0.001" pos="0.0932214 -0.248817 0.52642" quat="0.687977 -0.375708 0.11921 0.60936" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0594261 0.0250271 0.001" pos="0.0921885 -0.318124 0.807507" quat="0.904847 0.0553092 0.0499896 0.419157" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.075507 0.0238764 0.001" pos="-0.196903 -0.374305 0.512575" quat="0.22351 -0.26127 0.162056 0.924943" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0667065 0.0274694 0.001" pos="0.0886308 -0.834305 0.839354" quat="0.69979 0.493919 -0.356234 0.37341" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.121019 0.0385912 0.001" pos="-0.155525 -0.54612 0.685302" quat="0.741003 -0.0346619 -0.506542 0.439465" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.105007 0.0444539 0.001" pos="-0.164888 -0.324763 0.623397" quat="0.0968207 0.204278 -0.307896 0.924173" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.110478 0.0432756 0.001" pos="-0.146406 -0.501632 0.63134" quat="0.609237 0.1232 -0.603206 -0.499795" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0659871 0.0236526 0.001" pos="-0.130138 -0.373607 0.648835" quat="0.498767 -0.418536 -0.341814 -0.67766" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0910547 0.032416 0.001" pos="-0.223018 -0.370882 0.514058" quat="0.230928 -0.239608 0.278424 0.900966" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.123191 0.0408749 0.001" pos="0.121724 -0.918808 0.541884" quat="0.875634 0.257076 0.0623672 -0.404089" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0462218 0.0169787 0.001" pos="0.102981 -0.862334 0.739764" quat="0.933368 0.00397844 0.0050082 -0.358863" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.105674 0.0365816 0.001" pos="-0.0415351 -0.851481 0.744378" quat="0.29931 0.373018 -0.388192 0.787768" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.077376 0.0302476 0.001" pos="-0.0481972 -0.834663 0.667124" quat="0.010762 0.279459 0.0525672 0.958657" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0987837 0.0427362 0.001" pos="0.0626251 -0.907815 0.601263" quat="0.929397 -0.108607 0.233327 -0.264545" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.051598 0.02054 0.001" pos="-0.248086 -0.538284 0.572334" quat="0.196291 -0.00752339 0.343651 -0.918323" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0419538 0.0187625 0.001" pos="0.0576704 -0.33635 0.666694" quat="0.436175 -0.481795 -0.488152 -0.582523" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.113043 0.0447443 0.001" pos="-0.0901555 -0.894799 0.775131" quat="0.200875 -0.417117 -0.299041 -0.834408" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0534659 0.0194288 0.001" pos="-0.133591 -0.306086 0.548175" quat="0.458504 -0.314148 -0.00445258 0.831304" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.09681 0.03107 0.001" pos="0.104386 -0.790052 0.832079" quat="0.729835 0.409403 -0.40368 0.369828" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.109814 0.0484033 0.001" pos="-0.297144 -0.701057 0.62042" quat="0.0198773 0.116715 0.166142 0.978968" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.11243 0.0343344 0.001" pos="0.222133 -0.354635 0.640403" quat="0.749243 -0.0247173 -0.440351 0.49408" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.117711 0.0354622 0.001" pos="-0.13416 -0.313225 0.680943" quat="0.0302602 0.246681 0.403066 0.880778" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0584183 0.0184455 0.001" pos="0.270961 -0.474625 0.533141" quat="0.923536 -0.295271 0.224792 -0.0967728" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0651157 0.0242865 0.001" pos="-0.19567 -0.343852 0.563803" quat="0.00715285 -0.0510158 -0.0130949 0.998586" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.046927 0.015 0.001" pos="-0.0398148 -0.884436 0.72877" quat="-0.051873 0.558551 0.0806835 0.823906" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0431788 0.0158691 0.001" pos="0.0304994 -0.259617 0.635955" quat="0.332611 0.0633737 0.190453 0.921456" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0485225 0.0188705 0.001" pos="0.043586 -0.875831 0.710375" quat="0.569347 0.260022 0.0726349 -0.776503" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0924308 0.0302645 0.001" pos="0.0550172 -0.940533 0.675393" quat="0.590433 0.222963 0.238259 -0.738179" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.100519 0.0346662 0.001" pos="-0.00564052 -0.197254 0.618606" quat="0.494074 -0.318871 -0.192989 0.785472" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0823697 0.0261177 0.001" pos="-0.271545 -0.573897 0.628345" quat="0.286856 -0.207518 0.333185 -0.873864" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0887893 0.0391519 0.001" pos="-0.0926107 -0.384664 0.682041" quat="0.754498 -0.00445511 -0.636096 -0.161537" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0512577 0.022059 0.001" pos="0.159992 -0.403516 0.572453" quat="0.581725 -0.172417 -0.10511 0.787922" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.114162 0.0383112 0.001" pos="0.164322 -0.241659 0.56859" quat="0.912275 0.158428 0.28888 0.243317" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0693546 0.022422 0.001" pos="-0.046539 -0.271185 0.51152" quat="0.701177 -0.275362 0.271039 0.59922" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0711598 0.0303502 0.001" pos="-0.015623 -0.251833 0.552197" quat="0.867094 -0.124981 0.0760219 0.476182" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0643424 0.0270782 0.001" pos="-0.132644 -0.279768 0.584467" quat="0.724852 0.0776013 -0.388655 0.563485" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.104888 0.0363394 0.001" pos="0.12859 -0.351434 0.838095" quat="0.932154 -0.209786 -0.247534 -0.160642" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.123151 0.0445971 0.001" pos="0.0657824 -0.904773 0.709013" quat="0.677315 -0.292146 -0.395078 -0.547547" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.054305 0.020929 0.001" pos="-0.226528 -0.692073 0.556753" quat="0.0780381 0.154613 0.079519 -0.981673" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0898788 0.0396174 0.001" pos="0.197012 -0.873196 0.749827" quat="0.882428 0.146156 0.0942315 -0.437127" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.069157 0.0264135 0.001" pos="-0.0196194 -0.364751 0.835131" quat="0.18833 -0.561572 0.0584384 -0.803588" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0411321 0.015 0.001" pos="-0.0236266 -0.902453 0.551509" quat="0.216647 0.337109 0.133353 -0.906443" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0962092 0.0396706 0.001" pos="0.114094 -0.231466 0.560417" quat="0.828352 0.0429052 0.385041 0.404642" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0580388 0.0229795 0.001" pos="-0.0487919 -0.288859 0.5149" quat="0.538398 -0.496689 0.0629203 0.677841" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0758248 0.0298899 0.001" pos="-0.243928 -0.461417 0.556042" quat="0.293537 -0.309504 -0.195154 0.883153" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.100104 0.0386957 0.001" pos="-0.149971 -0.415302 0.644018" quat="0.824874 -0.105417 -0.264266 0.4885" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0935831 0.0370834 0.001" pos="0.0506855 -0.914817 0.687014" quat="0.670164 0.131579 0.218708 -0.696946" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.086966 0.0266198 0.001" pos="-0.256384 -0.677456 0.623164" quat="0.00360061 0.217392 0.228277 0.949009" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0740705 0.0229583 0.001" pos="0.155937 -0.264424 0.616613" quat="0.940267 0.261419 0.160085 0.14809" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0651895 0.0250656 0.001" pos="0.00966237 -0.270538 0.610807" quat="0.257932 -0.253724 -0.567941 0.739282" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0648513 0.0277903 0.001" pos="0.0666741 -0.926266 0.553326" quat="0.802777 0.405548 0.0546771 -0.433694" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0817418 0.0287461 0.001" pos="-0.212467 -0.356195 0.497118" quat="0.283563 -0.341955 0.152236 0.882883" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0400263 0.015 0.001" pos="-0.0184428 -0.910586 0.624501" quat="0.41508 -0.163587 -0.47891 -0.756038" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0530614 0.0225974 0.001" pos="-0.0590099 -0.91822 0.643842" quat="0.834966 0.0347765 -0.0283 -0.548472" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0509978 0.020247 0.001" pos="0.0268937 -0.267286 0.746831" quat="0.7588 -0.318443 0.00346198 0.568159" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0429542 0.0176181 0.001" pos="-0.157607 -0.347992 0.561208" quat="0.561406 0.11907 0.315188 0.755846" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0405768 0.015 0.001" pos="0.0963056 -0.393679 0.816581" quat="0.923155 -0.34026 0.00941037 -0.178661" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.111998 0.0369637 0.001" pos="-0.0368797 -0.282945 0.769827" quat="0.419534 0.259928 0.242882 0.835127" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0928001 0.0394404 0.001" pos="0.0675998 -0.4712 0.853465" quat="0.756267 -0.190243 -0.106554 -0.616859" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0808726 0.0277968 0.001" pos="0.0455456 -0.393085 0.831594" quat="0.670741 -0.392534 -0.347631 -0.524572" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.111898 0.0461492 0.001" pos="-0.136691 -0.287151 0.481664" quat="0.281948 -0.330547 0.232058 0.870284" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0746587 0.0332742 0.001" pos="-0.0689919 -0.275872 0.552155" quat="0.851726 0.0564169 0.0925613 0.512653" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0850873 0.0261594 0.001" pos="0.0540805 -0.286901 0.760738" quat="0.720914 -0.29748 -0.250068 0.573808" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0510236 0.0192519 0.001" pos="-0.0612136 -0.312649 0.777428" quat="0.0395751 0.0911409 0.60345 0.791186" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0567074 0.0225121 0.001" pos="0.174227 -0.48968 0.649255" quat="-0.501756 -0.45006 0.55442 -0.488166" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.110446 0.0341187 0.001" pos="-0.111955 -0.490764 0.686282" quat="0.865319 0.131107 -0.431176 0.219365" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.081891 0.0350356 0.001" pos="0.10123 -0.788903 0.812998" quat="0.841102 -0.0216771 -0.529989 0.105779" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.059528 0.0194319 0.001" pos="-0.12202 -0.330754 0.54289" quat="0.106023 -0.151929 0.221056 0.957502" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0757874 0.0323753 0.001" pos="0.144614 -0.293233 0.58447" quat="0.926187 0.262321 0.213123 0.167166" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0418462 0.0175937 0.001" pos="-0.0118531 -0.253098 0.626996" quat="0.425806 0.0433258 0.395117 0.812831" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0655044 0.0213289 0.001" pos="-0.139846 -0.31734 0.610953" quat="0.0548166 -0.0132747 0.37428 0.925599" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0788589 0.0254992 0.001" pos="-0.0253878 -0.332232 0.604688" quat="0.950241 -0.114624 -0.212341 0.197013" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0677749 0.0240291 0.001" pos="-0.221366 -0.705727 0.66134" quat="0.0152317 0.472658 0.0306514 0.880581" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0856688 0.0327943 0.001" pos="-0.223968 -0.369082 0.559215" quat="0.104553 -0.143217 0.00645024 -0.984132" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0978687 0.0400356 0.001" pos="-0.0967645 -0.275833 0.75207" quat="0.230907 0.0498919 0.539002 0.808498" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0402347 0.015 0.001" pos="-0.227273 -0.721016 0.5733" quat="0.173859 0.105657 0.564868 -0.799708" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0771605 0.0328402 0.001" pos="0.100424 -0.867688 0.680387" quat="0.936092 0.13056 -0.321389 -0.0582726" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0568484 0.0252011 0.001" pos="-0.0532484 -0.891422 0.734759" quat="0.0351397 -0.49253 -0.00613857 -0.869564" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0616787 0.0244976 0.001" pos="0.0215141 -0.819487 0.833401" quat="0.408718 0.379847 -0.326909 0.762756" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0627497 0.0270679 0.001" pos="-0.229573 -0.740932 0.544715" quat="0.211715 0.335459 0.0177077 -0.917786" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.093105 0.031609 0.001" pos="-0.0358554 -0.979282 0.615355" quat="0.631664 0.0860868 0.357577 -0.682443" material="leaf"/>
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
    <body name="avocado" pos="0.0178491 -0.384335 0.542472" quat="0.997079 -0.0595927 0.0477693 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0202988 0.0202988 0.0271673" pos="0 0 -0.000278553" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0200342 0.0200342 0.0270795" pos="0 0 0.000366316" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0254458 -0.000284626 0.00105532 0.0490045" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000284626 0.00105532 0.0490045 -0.0011385 0.00422127 0.0725632" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.0011385 0.00422127 0.0725632 -0.00256163 0.00949785 0.0961219" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.00755637 -0.0418829 0.506252" xyaxes="-0.997259 -0.0739835 0 -0.00776047 0.104607 0.994483" fovy="69.4"/>
  </worldbody>
</mujoco>
