<mujoco model="hard-v2-122">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.320816" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.320816 0.0873195 -0.518844 0.495926" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0873195 -0.518844 0.495926 0.121365 -0.500756 0.6136" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.121365 -0.500756 0.6136 0.151869 -0.522169 0.690249" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.121365 -0.500756 0.6136 0.173355 -0.459197 0.674183" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.0873195 -0.518844 0.495926 0.144307 -0.460354 0.602539" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.144307 -0.460354 0.602539 0.203345 -0.395844 0.648321" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.144307 -0.460354 0.602539 0.220941 -0.427884 0.650845" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.144307 -0.460354 0.602539 0.16178 -0.394354 0.67369" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.320816 -0.0526259 -0.418856 0.55316" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.0526259 -0.418856 0.55316 -0.110706 -0.286733 0.669877" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.110706 -0.286733 0.669877 -0.100919 -0.251333 0.702903" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.110706 -0.286733 0.669877 -0.138711 -0.251138 0.683426" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.0526259 -0.418856 0.55316 -0.174309 -0.408739 0.694239" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.174309 -0.408739 0.694239 -0.201674 -0.393192 0.805369" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.174309 -0.408739 0.694239 -0.200201 -0.363465 0.794127" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="-0.0526259 -0.418856 0.55316 -0.0251716 -0.309125 0.663398" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.0251716 -0.309125 0.663398 -0.000578391 -0.267507 0.750236" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.0251716 -0.309125 0.663398 0.00800056 -0.243352 0.699325" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.012" fromto="0.01 -0.5 0.320816 -0.0339267 -0.589847 0.460006" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00848528" fromto="-0.0339267 -0.589847 0.460006 -0.00664233 -0.673934 0.536733" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.00664233 -0.673934 0.536733 0.0351812 -0.726125 0.584252" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.00664233 -0.673934 0.536733 0.0180482 -0.759612 0.557165" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.00664233 -0.673934 0.536733 0.0127481 -0.757957 0.562888" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00848528" fromto="-0.0339267 -0.589847 0.460006 -0.0608669 -0.718031 0.49882" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="-0.0608669 -0.718031 0.49882 -0.0469805 -0.79692 0.5593" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="-0.0608669 -0.718031 0.49882 -0.0521135 -0.793668 0.544708" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.003" fromto="-0.00657486 -0.277654 0.729063 0.0423952 -0.301218 0.726487" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0884375 0.0350318 0.001" pos="0.166595 -0.412 0.719556" quat="0.612972 0.279049 -0.529468 0.515811" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0712303 0.0214747 0.001" pos="0.149369 -0.452015 0.740327" quat="0.671072 0.187525 -0.244239 0.674421" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0946621 0.0385932 0.001" pos="0.133098 -0.743639 0.538086" quat="0.968716 0.089649 0.20788 -0.101675" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0824055 0.0260234 0.001" pos="-0.276408 -0.330816 0.801932" quat="0.273444 0.203972 0.60265 0.721413" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0400328 0.015 0.001" pos="0.00943658 -0.792741 0.520371" quat="0.58708 -0.353908 0.720617 -0.10391" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0927233 0.0284547 0.001" pos="0.0458627 -0.844957 0.533283" quat="0.947662 -0.181302 0.166351 -0.203454" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0873624 0.0393064 0.001" pos="-0.022562 -0.780535 0.646865" quat="0.420543 -0.220699 -0.317006 -0.82094" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0906652 0.0351128 0.001" pos="0.19784 -0.360524 0.551513" quat="0.792208 -0.115069 0.34356 0.491052" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0444516 0.0196377 0.001" pos="0.199845 -0.384081 0.674186" quat="0.653839 0.0991534 -0.307085 0.684369" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0755604 0.0282107 0.001" pos="-0.111166 -0.791634 0.612584" quat="0.128036 -0.380789 -0.145301 -0.904154" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.115332 0.0414105 0.001" pos="0.13228 -0.766802 0.580656" quat="0.984186 -0.0936448 -0.0831437 -0.125283" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0528168 0.0237177 0.001" pos="0.17832 -0.3568 0.697803" quat="0.10102 0.552531 0.387322 0.731085" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.093052 0.0403668 0.001" pos="0.100333 -0.761434 0.516316" quat="0.963194 -0.111251 0.19243 -0.151167" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0694442 0.0269684 0.001" pos="-0.233245 -0.317142 0.725962" quat="0.464329 0.119921 0.446485 0.755426" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0493457 0.0176247 0.001" pos="0.068422 -0.252941 0.707523" quat="0.990424 0.101886 -0.0904649 -0.0222528" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0605859 0.0221959 0.001" pos="-0.263075 -0.399519 0.797878" quat="0.226921 -0.0714244 -0.284494 -0.928692" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0410877 0.0151019 0.001" pos="-0.0659445 -0.761806 0.590636" quat="-0.00781451 0.61441 0.0884039 0.783979" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0957788 0.0292192 0.001" pos="-0.272347 -0.31307 0.788064" quat="0.405202 0.025468 0.0877554 0.909649" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0954288 0.0370647 0.001" pos="-0.0948087 -0.337077 0.771537" quat="0.898937 0.31783 -0.0752189 0.291957" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.123413 0.0400394 0.001" pos="0.158189 -0.274743 0.614336" quat="0.454796 -0.402594 -0.394881 0.68931" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.113495 0.0388235 0.001" pos="0.0961989 -0.31474 0.606078" quat="0.406411 -0.331503 -0.304368 0.79517" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0921187 0.0392047 0.001" pos="-0.148045 -0.812537 0.557386" quat="0.160559 -0.201436 0.315666 -0.913235" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0500935 0.0178432 0.001" pos="0.109686 -0.370303 0.647426" quat="0.337502 0.172209 0.475484 0.793947" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0852189 0.0264568 0.001" pos="-0.0414965 -0.279976 0.778351" quat="0.889896 0.0674484 -0.432673 -0.127791" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0620836 0.0209991 0.001" pos="-0.168014 -0.215913 0.621784" quat="0.176498 -0.525063 -0.168554 0.81532" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0853009 0.0289346 0.001" pos="-0.153597 -0.275167 0.793727" quat="0.753482 -0.403129 -0.251184 0.454597" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0544624 0.0177247 0.001" pos="0.255932 -0.420329 0.595294" quat="0.927056 -0.0377748 0.352214 0.122826" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.122742 0.0421521 0.001" pos="-0.0913625 -0.445823 0.859209" quat="0.922745 -0.178496 -0.240111 -0.242957" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0967073 0.0386935 0.001" pos="0.240313 -0.530726 0.726579" quat="0.81129 -0.381636 -0.091121 -0.433428" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.116627 0.0480596 0.001" pos="-0.0388968 -0.157682 0.635657" quat="0.857904 -0.0395044 0.269989 0.435369" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.106461 0.0350895 0.001" pos="-0.15348 -0.841214 0.578388" quat="0.263772 -0.00285465 -0.420551 -0.868074" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0438085 0.015 0.001" pos="0.0557369 -0.78187 0.530661" quat="0.864959 -0.342555 0.354295 -0.0947433" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.11153 0.0341225 0.001" pos="0.0190028 -0.258656 0.701139" quat="0.85712 -0.50945 -0.0758873 0.00683924" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0962617 0.0405359 0.001" pos="-0.225698 -0.254371 0.620333" quat="0.0357146 -0.279218 0.0388002 0.958779" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.095395 0.0425357 0.001" pos="0.0145766 -0.164968 0.623469" quat="0.577223 -0.450781 0.0526588 0.67885" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.110577 0.0484098 0.001" pos="-0.279526 -0.294685 0.80313" quat="0.42072 -0.114103 -0.215776 0.873736" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.045872 0.015 0.001" pos="-0.257596 -0.398355 0.785813" quat="0.0187352 -0.00624556 0.173193 -0.98469" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.111546 0.0418791 0.001" pos="0.0276971 -0.796271 0.642879" quat="0.892895 0.134457 -0.426476 0.052704" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0557623 0.0219759 0.001" pos="0.0133898 -0.253619 0.76124" quat="0.764946 0.0529937 -0.637084 0.0785676" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0552258 0.0241709 0.001" pos="0.220701 -0.372421 0.648955" quat="0.964991 0.0705933 0.12806 0.217739" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0934286 0.0369775 0.001" pos="0.243265 -0.39336 0.551762" quat="0.887445 -0.213236 0.306716 0.269993" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0585711 0.0227534 0.001" pos="-0.0894251 -0.846976 0.510375" quat="0.439165 -0.231427 0.756082 -0.426515" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0944432 0.0320402 0.001" pos="-0.115475 -0.33091 0.804175" quat="0.738691 0.549984 0.0445838 0.387124" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0559781 0.0222838 0.001" pos="0.0447989 -0.754051 0.496108" quat="0.821587 0.292912 0.318226 -0.371389" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.122335 0.0496803 0.001" pos="0.299195 -0.486838 0.56603" quat="0.955117 0.0702757 0.222572 -0.182415" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0846106 0.0379171 0.001" pos="0.0909094 -0.261763 0.663012" quat="0.992833 0.024867 0.108155 0.0443475" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.115908 0.0466076 0.001" pos="-0.0873374 -0.131015 0.675175" quat="0.816491 0.171934 0.150266 0.530284" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0892245 0.0375275 0.001" pos="-0.0657396 -0.182188 0.687977" quat="0.417674 -0.159774 -0.327408 0.832361" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0971288 0.0430073 0.001" pos="0.0655526 -0.347653 0.707338" quat="0.193656 0.18277 0.126991 0.955492" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0743393 0.0264488 0.001" pos="0.231394 -0.441482 0.681512" quat="0.887508 -0.383829 -0.179099 -0.181465" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0553151 0.0212471 0.001" pos="0.215336 -0.359674 0.647774" quat="0.918959 0.209354 0.223909 0.248092" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0528154 0.0164967 0.001" pos="0.218812 -0.387962 0.642652" quat="0.967189 0.147776 0.108551 0.175852" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0424313 0.0152339 0.001" pos="0.235409 -0.478189 0.652916" quat="0.888976 -0.17978 -0.0759338 -0.414289" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.110066 0.0469342 0.001" pos="0.260516 -0.404528 0.605566" quat="0.926986 0.0406445 0.290473 0.233817" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0623812 0.021909 0.001" pos="-0.0368803 -0.814104 0.558298" quat="0.378876 0.0391386 -0.114106 -0.917552" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0460753 0.0204807 0.001" pos="0.0222587 -0.771134 0.550018" quat="0.588849 0.344282 -0.085763 -0.726204" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.119267 0.0381981 0.001" pos="0.0290339 -0.252706 0.726566" quat="0.988168 0.110995 -0.103052 0.0241911" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0584282 0.0207567 0.001" pos="-0.0523406 -0.323335 0.755021" quat="0.349161 -0.347447 -0.216204 -0.842985" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.10868 0.0464014 0.001" pos="0.281919 -0.36518 0.670188" quat="0.987078 0.106585 0.0269314 0.116579" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0896838 0.0324119 0.001" pos="-0.110908 -0.364783 0.843678" quat="0.941288 -0.173145 -0.287048 -0.040012" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0782953 0.0235347 0.001" pos="0.258802 -0.432908 0.707691" quat="0.741456 -0.525389 -0.199071 -0.366851" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0884338 0.0376662 0.001" pos="-0.293508 -0.376866 0.757359" quat="0.019128 0.0108873 0.0836773 0.99625" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.1143 0.0470502 0.001" pos="0.20822 -0.625763 0.646958" quat="0.865992 0.0382044 0.074377 -0.493018" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0422379 0.015 0.001" pos="-0.000778759 -0.784012 0.532371" quat="0.929209 -0.334913 0.0186413 -0.155099" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0431136 0.0172036 0.001" pos="-0.225349 -0.425022 0.755326" quat="0.367937 -0.0936447 -0.335797 -0.862029" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0433247 0.0191637 0.001" pos="0.125818 -0.484676 0.723364" quat="0.420514 0.35038 -0.122243 0.827924" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.113116 0.0426556 0.001" pos="-0.0770636 -0.797261 0.67032" quat="-0.13912 -0.61909 0.190947 -0.748941" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.111059 0.0462954 0.001" pos="-0.0238144 -0.170445 0.645335" quat="0.892783 0.0987592 0.288688 0.331428" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0949856 0.0388419 0.001" pos="-0.0932909 -0.15501 0.711592" quat="0.839113 0.0486723 -0.121975 0.527866" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0798889 0.0258027 0.001" pos="0.203101 -0.352514 0.569156" quat="0.788594 -4.77825e-05 0.407832 0.46021" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0826452 0.0313773 0.001" pos="0.0750523 -0.548838 0.742216" quat="0.179235 -0.286023 -0.0917365 -0.93683" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0567654 0.0176595 0.001" pos="-0.118887 -0.265608 0.7709" quat="0.232959 -0.566166 -0.144222 -0.777423" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0646633 0.0255026 0.001" pos="0.133534 -0.405426 0.717417" quat="0.354722 0.352482 0.0907917 0.861212" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.121423 0.0435672 0.001" pos="-0.262341 -0.286086 0.711579" quat="0.0765163 -0.132079 0.17981 -0.971786" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.111511 0.0404594 0.001" pos="0.107489 -0.28624 0.636692" quat="0.49936 -0.189917 -0.0284879 0.844843" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0768724 0.0277914 0.001" pos="-0.287222 -0.382071 0.782302" quat="0.077553 0.00160694 0.151639 0.985387" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0706991 0.0278474 0.001" pos="-0.270408 -0.405893 0.801182" quat="0.033428 -0.252499 0.717939 -0.647836" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.112481 0.0446087 0.001" pos="0.0645516 -0.834475 0.52907" quat="0.948691 -0.246754 0.091824 -0.175116" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0511849 0.0217696 0.001" pos="0.250034 -0.419795 0.688061" quat="0.871283 -0.311529 -0.243784 -0.290492" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0988454 0.0443097 0.001" pos="-0.288502 -0.453248 0.761484" quat="0.222372 -0.0965949 0.186755 -0.95202" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.11256 0.0495237 0.001" pos="0.29036 -0.452248 0.623854" quat="0.804545 0.557974 0.181421 -0.0919652" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0996796 0.0445758 0.001" pos="0.122591 -0.780297 0.52589" quat="0.879877 0.438476 0.0584548 -0.173604" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0893936 0.0289131 0.001" pos="0.0519287 -0.759768 0.637357" quat="0.824015 0.174563 -0.531939 -0.0869892" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.108692 0.0399002 0.001" pos="0.0529287 -0.5446 0.757063" quat="0.274621 -0.190007 -0.567831 -0.752362" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0805678 0.0243563 0.001" pos="-0.290777 -0.378492 0.783504" quat="0.0886765 0.0260303 0.399824 0.911921" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0874327 0.026243 0.001" pos="0.117212 -0.709462 0.535366" quat="0.983966 -0.087709 0.155301 0.000795583" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.113566 0.039986 0.001" pos="0.102402 -0.218401 0.700327" quat="0.935292 0.232878 0.154041 0.21741" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0694336 0.0303739 0.001" pos="-0.194598 -0.29586 0.745096" quat="0.682039 0.125586 0.2544 0.674041" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0735966 0.0263107 0.001" pos="0.119212 -0.700826 0.592013" quat="0.932498 -0.329611 -0.092491 0.115107" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.115423 0.0442912 0.001" pos="-0.046678 -0.839631 0.483396" quat="0.49794 0.121747 0.359149 -0.779901" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0424484 0.015 0.001" pos="0.155141 -0.377606 0.658378" quat="0.51506 0.126355 -0.275552 0.80176" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0484973 0.0172132 0.001" pos="0.0705564 -0.770213 0.587303" quat="0.945357 0.167356 -0.270748 -0.0706191" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.123886 0.05 0.001" pos="-0.0565476 -0.77601 0.695472" quat="0.370526 0.573673 -0.30557 0.663503" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.121834 0.05 0.001" pos="0.0550547 -0.85296 0.492495" quat="0.895323 0.30733 0.0797805 -0.312378" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0576639 0.0193702 0.001" pos="0.0602106 -0.276528 0.707542" quat="0.80661 -0.586727 -0.0208612 0.0685282" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.120719 0.05 0.001" pos="0.201392 -0.287327 0.572322" quat="0.668562 -0.263976 0.120795 0.684653" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0492911 0.0178341 0.001" pos="-0.14049 -0.274889 0.738336" quat="0.0997936 -0.475727 -0.130873 -0.864058" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0410541 0.015543 0.001" pos="-0.236287 -0.407059 0.718649" quat="0.0152451 -0.00158519 -0.0405552 -0.99906" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0966448 0.0397552 0.001" pos="-0.102316 -0.149903 0.65357" quat="0.751489 -0.313461 -0.0627976 0.577116" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0641859 0.0287372 0.001" pos="-0.0223033 -0.828877 0.485241" quat="0.835364 -0.066284 0.391791 -0.379833" material="leaf"/>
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
    <geom name="spare_185" type="sphere" size="0.001" pos="235 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_186" type="sphere" size="0.001" pos="236 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_187" type="sphere" size="0.001" pos="237 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_188" type="sphere" size="0.001" pos="238 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_189" type="sphere" size="0.001" pos="239 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_190" type="sphere" size="0.001" pos="240 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_191" type="sphere" size="0.001" pos="241 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_192" type="sphere" size="0.001" pos="242 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_193" type="sphere" size="0.001" pos="243 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="0.0238191 -0.330675 0.607551" quat="0.990705 -0.0924848 0.099755 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0188468 0.0188468 0.0192322" pos="0 0 -0.00784191" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0118362 0.0118362 0.0167614" pos="0 0 0.0103127" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0250741 -0.000649502 0.000757309 0.0579175" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000649502 0.000757309 0.0579175 -0.00259801 0.00302924 0.0907608" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00259801 0.00302924 0.0907608 -0.00584552 0.00681578 0.123604" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0307133 -0.0669774 0.62594" xyaxes="-0.997634 0.0687484 0 -0.0097855 -0.142001 0.989818" fovy="69.4"/>
  </worldbody>
</mujoco>
