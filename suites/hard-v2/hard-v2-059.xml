<mujoco model="hard-v2-059">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.279504" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.279504 -0.0481777 -0.539864 0.466118" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0481777 -0.539864 0.466118 -0.11399 -0.487499 0.57092" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.11399 -0.487499 0.57092 -0.123925 -0.426158 0.624633" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.11399 -0.487499 0.57092 -0.135112 -0.483785 0.658721" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.0481777 -0.539864 0.466118 -0.130082 -0.584409 0.559159" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.130082 -0.584409 0.559159 -0.188887 -0.637552 0.595218" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.130082 -0.584409 0.559159 -0.165595 -0.605734 0.64831" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="-0.0481777 -0.539864 0.466118 -0.0687799 -0.471865 0.593681" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.0687799 -0.471865 0.593681 -0.0847147 -0.469948 0.679941" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.0687799 -0.471865 0.593681 -0.107093 -0.456866 0.685216" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.012" fromto="0.01 -0.5 0.279504 0.0448157 -0.599765 0.447995" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00848528" fromto="0.0448157 -0.599765 0.447995 0.0314733 -0.707825 0.529301" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.006" fromto="0.0314733 -0.707825 0.529301 0.00520277 -0.789841 0.575288" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="0.0314733 -0.707825 0.529301 0.0201622 -0.790204 0.546402" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="0.0448157 -0.599765 0.447995 0.077019 -0.606023 0.567888" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="0.077019 -0.606023 0.567888 0.126596 -0.584794 0.631323" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.006" fromto="0.077019 -0.606023 0.567888 0.071025 -0.630754 0.660462" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.279504 0.0244774 -0.46913 0.427252" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00848528" fromto="0.0244774 -0.46913 0.427252 0.061751 -0.479877 0.519909" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.006" fromto="0.061751 -0.479877 0.519909 0.101782 -0.45541 0.571625" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.006" fromto="0.061751 -0.479877 0.519909 0.0632603 -0.449826 0.583801" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="0.0244774 -0.46913 0.427252 -0.0251886 -0.42548 0.507975" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.0251886 -0.42548 0.507975 -0.0468911 -0.355853 0.534604" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.0251886 -0.42548 0.507975 -0.0503272 -0.406924 0.578323" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.0251886 -0.42548 0.507975 -0.0375761 -0.367992 0.549066" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.003" fromto="0.126596 -0.584794 0.631323 0.0632468 -0.378496 0.63274" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0469304 0.015 0.001" pos="-0.133964 -0.65235 0.593663" quat="0.747996 0.0118978 -0.0775508 -0.65905" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.100995 0.0357759 0.001" pos="0.0239637 -0.811131 0.440609" quat="0.685602 0.144974 0.502162 -0.50672" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0727414 0.0286887 0.001" pos="0.184039 -0.473086 0.548024" quat="0.829924 0.533127 0.0562656 -0.154387" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.115471 0.05 0.001" pos="-0.199545 -0.3806 0.617906" quat="0.422481 0.16862 0.256499 0.85281" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0432573 0.0169074 0.001" pos="-0.098259 -0.393527 0.58737" quat="0.834614 0.0524768 0.27726 0.473067" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.105181 0.0398659 0.001" pos="-0.111247 -0.326636 0.560177" quat="0.736184 -0.0950833 0.272429 0.612189" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.116365 0.0391087 0.001" pos="-0.188429 -0.735051 0.644767" quat="0.638147 -0.0765359 0.112024 -0.757866" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.121656 0.05 0.001" pos="-0.123543 -0.586759 0.693776" quat="0.448759 -0.420856 0.290954 -0.732695" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.12455 0.0383654 0.001" pos="-0.0915939 -0.284143 0.457612" quat="0.435001 -0.326077 0.0417471 0.838275" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0981841 0.0308218 0.001" pos="-0.0942456 -0.778152 0.613922" quat="0.0603209 -0.197646 -0.264774 -0.941909" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0876001 0.0301205 0.001" pos="0.0222262 -0.434433 0.618266" quat="0.403532 0.267317 -0.461213 0.74363" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.116791 0.05 0.001" pos="-0.16473 -0.371776 0.521502" quat="0.0843979 0.0172435 0.12913 0.987879" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.122039 0.0484616 0.001" pos="-0.132092 -0.340096 0.639992" quat="0.101466 0.421555 -0.0712265 0.898289" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0627679 0.0191012 0.001" pos="-0.107607 -0.397892 0.679112" quat="0.536584 0.220522 0.17297 0.795946" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0894538 0.0366424 0.001" pos="-0.0921381 -0.342843 0.57309" quat="0.791393 -0.150551 0.182771 0.563584" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.073585 0.0293188 0.001" pos="0.0814801 -0.840705 0.510611" quat="0.917815 0.0315367 0.203974 -0.33914" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0465435 0.0201088 0.001" pos="0.0281698 -0.785701 0.624115" quat="0.782213 0.18304 -0.595252 0.0177275" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0731033 0.0248833 0.001" pos="0.148001 -0.520825 0.608324" quat="0.871878 -0.0461466 -0.215739 -0.437214" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0574798 0.0232586 0.001" pos="0.100703 -0.404857 0.540276" quat="0.815536 -0.314121 -0.0991986 0.475803" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.11653 0.0354621 0.001" pos="0.135567 -0.572352 0.591156" quat="0.853364 0.129942 -0.32276 -0.388216" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0804956 0.0286 0.001" pos="0.125071 -0.489638 0.63922" quat="0.672533 0.199286 0.145281 0.697766" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0490607 0.015 0.001" pos="0.0205391 -0.819852 0.603188" quat="0.705075 -0.0762311 -0.586276 -0.391586" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0440778 0.015 0.001" pos="0.0158829 -0.788066 0.490177" quat="0.501465 0.416395 0.232036 -0.722017" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0538239 0.0164799 0.001" pos="-0.131961 -0.376981 0.580413" quat="0.564903 -0.336435 0.03122 0.752809" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0590243 0.0213706 0.001" pos="-0.232025 -0.600825 0.554877" quat="0.0949832 -0.172553 -0.00859716 0.980372" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0851568 0.0292233 0.001" pos="0.155696 -0.681151 0.678414" quat="0.934237 0.223375 -0.15165 -0.23304" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.065962 0.0266286 0.001" pos="-0.0101509 -0.823504 0.613685" quat="0.0463555 -0.557356 0.304872 -0.770882" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.108273 0.0405413 0.001" pos="-0.0640916 -0.618735 0.709576" quat="0.940728 0.0538889 -0.330741 -0.0523178" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.114093 0.0433265 0.001" pos="-0.153831 -0.7338 0.659525" quat="0.647312 0.355743 -0.374978 -0.560202" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.123785 0.05 0.001" pos="-0.0746143 -0.864626 0.490189" quat="0.316971 0.333715 0.0297219 -0.887288" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.123574 0.0411791 0.001" pos="-0.132761 -0.754868 0.615679" quat="0.789326 -0.187165 0.0105726 -0.584655" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0569569 0.0188073 0.001" pos="0.127638 -0.46853 0.603086" quat="0.970104 0.0877288 -0.209731 -0.0849374" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.103534 0.0444771 0.001" pos="0.0338595 -0.281636 0.50505" quat="0.894479 0.15482 0.18206 0.377879" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0738957 0.0287775 0.001" pos="-0.146941 -0.522515 0.659481" quat="0.721184 0.0232192 -0.361471 0.590503" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.115034 0.0369337 0.001" pos="-0.176279 -0.362718 0.667085" quat="0.574781 0.0573453 -0.0327519 0.815638" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.047913 0.0186736 0.001" pos="-0.110374 -0.408193 0.565326" quat="-0.0266011 -0.0372171 -0.669376 0.741514" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0427931 0.0168853 0.001" pos="-0.138363 -0.486096 0.674319" quat="0.125202 -0.0700946 0.262433 -0.954222" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.107969 0.0440369 0.001" pos="0.113084 -0.84272 0.5039" quat="0.787944 0.494416 -0.0340052 -0.365432" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.088334 0.0298389 0.001" pos="0.0539298 -0.559937 0.688308" quat="0.157812 0.468101 0.05182 0.867924" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0856524 0.0356863 0.001" pos="0.0162867 -0.441488 0.645396" quat="0.907069 0.0902008 -0.382371 -0.151268" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0558113 0.0167876 0.001" pos="-0.194775 -0.447224 0.656067" quat="0.269205 0.00672158 -0.00205439 0.963057" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.12327 0.05 0.001" pos="-0.078585 -0.849557 0.469952" quat="0.215325 0.31073 -0.0501317 -0.924429" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.115348 0.0395459 0.001" pos="-0.157303 -0.314205 0.479239" quat="0.173315 -0.215487 0.0311526 0.960498" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.111103 0.0363229 0.001" pos="-0.202949 -0.499809 0.665747" quat="0.105717 -0.0603819 0.243477 -0.962235" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.109016 0.0473129 0.001" pos="-0.246149 -0.697625 0.627165" quat="0.388977 -0.154675 0.516267 -0.747155" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.048682 0.0217843 0.001" pos="-0.182097 -0.44562 0.645837" quat="0.31941 0.0399764 0.0772302 0.943618" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.110707 0.0465926 0.001" pos="-0.0567891 -0.863274 0.494253" quat="0.449824 0.226021 0.31161 -0.805899" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.104822 0.0384904 0.001" pos="-0.0510145 -0.548732 0.712853" quat="0.913176 -0.122103 -0.213592 -0.32493" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.064369 0.0202832 0.001" pos="0.135677 -0.420471 0.585359" quat="0.923788 -0.321757 -0.105484 0.178775" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0953015 0.0296914 0.001" pos="0.16369 -0.539605 0.576939" quat="0.919909 0.0534037 -0.143282 -0.36109" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0999106 0.0349507 0.001" pos="0.050152 -0.294033 0.542886" quat="0.77022 0.537108 0.219525 0.264737" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.110574 0.0367108 0.001" pos="-0.0909924 -0.28952 0.564024" quat="0.576898 0.0498222 0.154303 0.80056" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0591232 0.0228693 0.001" pos="0.12127 -0.683899 0.663911" quat="0.850345 -0.337762 0.0963341 -0.391853" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0610325 0.0260596 0.001" pos="0.173362 -0.642919 0.646" quat="0.842772 -0.31189 0.0468945 -0.436189" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0644449 0.0287025 0.001" pos="-0.142554 -0.366581 0.577979" quat="0.587923 -0.180002 0.224815 0.755913" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0896765 0.0338131 0.001" pos="0.0887261 -0.537288 0.623541" quat="0.751059 -0.246942 -0.264407 -0.552286" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0689152 0.025671 0.001" pos="-0.151298 -0.522116 0.661685" quat="0.375931 -0.112816 0.121896 -0.911641" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.048741 0.0211967 0.001" pos="-0.0846799 -0.366696 0.544729" quat="0.38355 0.139116 0.497328 0.765637" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0776363 0.0240712 0.001" pos="-0.22184 -0.456845 0.651035" quat="0.147697 0.0179345 0.125579 0.980864" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.07529 0.0254394 0.001" pos="-0.031823 -0.379548 0.636347" quat="0.682077 -0.249873 -0.621667 -0.293027" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0590128 0.0196001 0.001" pos="-0.180176 -0.689301 0.549345" quat="0.65561 -0.204913 0.542451 -0.483666" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0905516 0.040203 0.001" pos="-0.0285336 -0.407094 0.571335" quat="0.251509 0.0648129 0.0974675 0.960751" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.052462 0.0164097 0.001" pos="0.1453 -0.644149 0.597807" quat="0.770484 0.516239 -0.238485 -0.288057" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0541762 0.0164033 0.001" pos="-0.198724 -0.692758 0.554709" quat="0.617761 0.217411 0.219454 -0.723148" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.101707 0.0395108 0.001" pos="-0.145714 -0.464924 0.727594" quat="0.444621 -0.450741 -0.377467 -0.675769" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0782275 0.0342604 0.001" pos="0.0711816 -0.555891 0.694786" quat="0.377915 0.318432 -0.383462 0.780217" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0845491 0.0328654 0.001" pos="0.104312 -0.538558 0.59478" quat="0.782058 -0.317469 -0.205794 -0.495225" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.112222 0.0450865 0.001" pos="-0.16991 -0.362927 0.676282" quat="0.595878 0.085294 -0.0077306 0.798495" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0796951 0.0347783 0.001" pos="-0.0600678 -0.355446 0.442332" quat="0.58277 -0.0495333 0.603985 0.541412" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.115725 0.0430272 0.001" pos="0.0473049 -0.343859 0.638155" quat="0.933092 0.052566 -0.229964 0.271464" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0981384 0.0360164 0.001" pos="-0.0350297 -0.389743 0.740909" quat="0.810215 0.402523 -0.097756 0.414694" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0702967 0.0292087 0.001" pos="0.00110879 -0.827008 0.620954" quat="0.603277 -0.156103 -0.592213 -0.510855" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0977764 0.0386665 0.001" pos="-0.114583 -0.314858 0.491961" quat="0.313184 -0.226427 0.0445766 0.921227" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0470513 0.015953 0.001" pos="-0.153184 -0.493559 0.673671" quat="0.291307 -0.00930094 -0.00812974 -0.95655" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0559368 0.0232825 0.001" pos="-0.118429 -0.648698 0.67885" quat="0.872518 -0.263376 -0.134497 -0.388916" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0905924 0.0401042 0.001" pos="-0.130368 -0.342168 0.482495" quat="0.190996 -0.197189 0.118032 0.954309" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0486489 0.0158265 0.001" pos="-0.0831875 -0.363553 0.548379" quat="0.42747 0.0649285 0.318882 0.843426" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0567129 0.0226713 0.001" pos="-0.0969176 -0.428334 0.680037" quat="0.739249 -0.460576 -0.411475 0.268456" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0596479 0.0237091 0.001" pos="-0.037409 -0.784827 0.510987" quat="0.249201 0.141169 0.228538 -0.930452" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0937517 0.035097 0.001" pos="-0.0784636 -0.581049 0.698729" quat="0.796609 0.473444 -0.263816 0.267707" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0795842 0.0242922 0.001" pos="-0.223436 -0.673574 0.623007" quat="0.415353 0.0491873 0.0984483 -0.902978" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0923818 0.036021 0.001" pos="-0.245594 -0.671765 0.624377" quat="0.343026 0.052689 0.130553 -0.928716" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0522025 0.0228107 0.001" pos="-0.0956836 -0.36859 0.551239" quat="0.333463 0.103609 0.50815 0.787306" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.051677 0.0168116 0.001" pos="0.134404 -0.6428 0.638567" quat="0.861453 -0.463635 -0.0252417 -0.20568" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0707252 0.0230068 0.001" pos="0.0704997 -0.821765 0.493216" quat="0.873751 -0.117906 0.366944 -0.296665" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0862725 0.0326073 0.001" pos="-0.253784 -0.594295 0.653389" quat="0.164642 0.351804 0.104839 0.915497" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0937362 0.03362 0.001" pos="0.0467299 -0.875172 0.522773" quat="0.774676 0.299681 0.0973148 -0.548268" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0907335 0.0398058 0.001" pos="-0.126673 -0.564756 0.70023" quat="0.510516 -0.201602 0.134507 -0.825008" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0956385 0.0372148 0.001" pos="0.0162011 -0.477615 0.719446" quat="0.964236 -0.138054 -0.216407 -0.0660103" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.111941 0.0407743 0.001" pos="0.0508125 -0.62211 0.711946" quat="0.24609 -0.49281 -0.195484 -0.811396" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.100597 0.0410835 0.001" pos="-0.189596 -0.430674 0.603905" quat="0.179054 -0.0395985 0.295611 0.937542" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0608777 0.0204059 0.001" pos="-0.0245895 -0.830621 0.521343" quat="0.284821 0.457953 -0.160132 -0.826749" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.122194 0.0495465 0.001" pos="0.00388384 -0.540075 0.663689" quat="0.345489 -0.406247 0.0526513 -0.844292" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0650287 0.0231992 0.001" pos="-0.0827337 -0.426594 0.661037" quat="0.863329 0.200022 -0.114486 0.448939" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0973642 0.0389171 0.001" pos="0.0698556 -0.848479 0.628019" quat="0.847728 -0.0452209 -0.411509 -0.331622" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0651978 0.0258202 0.001" pos="0.198898 -0.601422 0.603654" quat="0.862143 -0.471901 0.184055 -0.0119484" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0653087 0.0274465 0.001" pos="0.000582066 -0.494418 0.593286" quat="0.229314 -0.248894 -0.125082 -0.932642" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0877329 0.0386899 0.001" pos="-0.068107 -0.3678 0.718402" quat="0.700174 0.446654 0.116748 0.544635" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0712521 0.0231459 0.001" pos="-0.0128759 -0.31859 0.60456" quat="0.834211 -0.035737 -0.49631 0.23768" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.104946 0.0338416 0.001" pos="-0.0653833 -0.604667 0.704637" quat="0.940068 0.00390658 -0.340608 -0.0155656" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0449155 0.0156539 0.001" pos="-0.0569757 -0.463501 0.711759" quat="0.928077 -0.103131 -0.349011 -0.0789249" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0675171 0.0281207 0.001" pos="-0.124591 -0.404592 0.67938" quat="0.735084 0.152959 -0.0330285 0.65967" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0504238 0.017063 0.001" pos="0.125729 -0.597322 0.660503" quat="0.93305 -0.182531 -0.266051 0.159116" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.117887 0.0493548 0.001" pos="0.0256121 -0.480775 0.651244" quat="0.838697 -0.247412 -0.280855 -0.395594" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0845938 0.0372075 0.001" pos="-0.182826 -0.717705 0.542686" quat="0.683104 0.151957 0.196777 -0.6867" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.107925 0.0348736 0.001" pos="-0.0361162 -0.583307 0.690727" quat="0.210931 0.132632 -0.135797 0.958893" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.112439 0.0484974 0.001" pos="-0.0856349 -0.33823 0.650623" quat="-0.0678034 0.579476 0.251748 0.772161" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.123474 0.0446394 0.001" pos="-0.239482 -0.409814 0.613871" quat="0.276358 -0.0754131 -0.281801 0.915711" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.056943 0.0217689 0.001" pos="-0.0662397 -0.492395 0.732592" quat="0.849006 -0.251227 -0.277468 -0.372942" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.06199 0.0275578 0.001" pos="-0.159333 -0.412493 0.659874" quat="0.562053 0.114405 0.0517366 0.817515" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.113555 0.0342982 0.001" pos="-0.0801462 -0.593331 0.711309" quat="0.714664 -0.0590781 -0.141053 -0.682546" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0910565 0.0279692 0.001" pos="0.171634 -0.646742 0.682558" quat="0.985712 -0.0165434 -0.142062 -0.0889699" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.116631 0.0475772 0.001" pos="-0.000626215 -0.505596 0.639458" quat="0.715236 -0.383073 -0.139971 -0.567539" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0749658 0.0309296 0.001" pos="-0.106857 -0.671201 0.622067" quat="0.739309 -0.409941 0.107723 -0.523227" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0983105 0.0402754 0.001" pos="-0.122817 -0.347408 0.678762" quat="0.636206 0.0690388 0.0487814 0.766874" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0892978 0.0301883 0.001" pos="-0.17516 -0.509828 0.656204" quat="0.189809 -0.0469268 0.0381098 -0.979958" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.115315 0.0473688 0.001" pos="-0.0492068 -0.595198 0.687927" quat="0.0703197 0.177929 0.357084 0.914269" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0911599 0.0371851 0.001" pos="-0.0770667 -0.307561 0.561182" quat="0.580553 -0.15215 -0.134442 0.788501" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0778944 0.0297321 0.001" pos="-0.117065 -0.545807 0.686554" quat="0.604333 -0.1015 -0.161923 -0.773473" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0886771 -0.328802 0.3" quat="0.97859 0 0 -0.205819" material="board"/>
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
    <body name="avocado" pos="0.0213229 -0.368802 0.536947" quat="0.986201 0.0957189 0.135074 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0186681 0.0186681 0.0207274" pos="0 0 -0.00247244" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0161131 0.0161131 0.0199484" pos="0 0 0.00325143" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0211998 0.00162469 0.00107253 0.0486471" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00162469 0.00107253 0.0486471 0.00649877 0.00429011 0.0760944" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00649877 0.00429011 0.0760944 0.0146222 0.00965275 0.103542" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0311788 0.00427051 0.502826" xyaxes="-0.991837 -0.127509 0 -0.0180531 0.140427 0.989926" fovy="69.4"/>
  </worldbody>
</mujoco>
