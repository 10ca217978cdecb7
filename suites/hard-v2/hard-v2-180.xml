<mujoco model="hard-v2-180">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.36109" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.36109 0.057938 -0.623239 0.619892" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.057938 -0.623239 0.619892 -0.00991619 -0.709912 0.822123" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.00991619 -0.709912 0.822123 -0.00104078 -0.771374 0.949827" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.00991619 -0.709912 0.822123 -0.108278 -0.733207 0.929034" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.057938 -0.623239 0.619892 0.0165415 -0.625793 0.847122" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="0.0165415 -0.625793 0.847122 -0.0691122 -0.614149 0.999358" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.0165415 -0.625793 0.847122 0.0217662 -0.695642 0.987358" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.36109 0.0952659 -0.549358 0.594947" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0952659 -0.549358 0.594947 0.236237 -0.50868 0.712551" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.236237 -0.50868 0.712551 0.270953 -0.446339 0.829923" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.236237 -0.50868 0.712551 0.291703 -0.446131 0.789337" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.0069282" fromto="0.0952659 -0.549358 0.594947 0.140897 -0.614564 0.77371" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.140897 -0.614564 0.77371 0.120763 -0.652367 0.88934" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.140897 -0.614564 0.77371 0.131142 -0.668263 0.917715" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="0.0952659 -0.549358 0.594947 0.113884 -0.503956 0.742695" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.113884 -0.503956 0.742695 0.104945 -0.50999 0.85919" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.113884 -0.503956 0.742695 0.090674 -0.434773 0.833324" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.36109 0.040331 -0.443916 0.508411" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00848528" fromto="0.040331 -0.443916 0.508411 0.0131789 -0.407172 0.59375" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.0131789 -0.407172 0.59375 -0.0146266 -0.350291 0.627688" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.0131789 -0.407172 0.59375 -0.00206951 -0.409161 0.660956" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.0131789 -0.407172 0.59375 0.0219772 -0.366349 0.651693" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="0.040331 -0.443916 0.508411 0.0271637 -0.36732 0.572739" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.0271637 -0.36732 0.572739 -0.0124002 -0.322085 0.605342" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.0271637 -0.36732 0.572739 0.0522412 -0.305768 0.595235" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.0271637 -0.36732 0.572739 0.0332424 -0.330861 0.626036" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.012" fromto="0.01 -0.5 0.36109 -0.0686352 -0.503459 0.617345" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00848528" fromto="-0.0686352 -0.503459 0.617345 -0.0266885 -0.467529 0.817682" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.0266885 -0.467529 0.817682 0.042847 -0.425892 0.925765" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.0266885 -0.467529 0.817682 0.0149889 -0.407635 0.920305" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.0266885 -0.467529 0.817682 0.0537028 -0.444929 0.940085" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00848528" fromto="-0.0686352 -0.503459 0.617345 -0.13218 -0.539499 0.795947" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.006" fromto="-0.13218 -0.539499 0.795947 -0.211617 -0.592896 0.914282" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.006" fromto="-0.13218 -0.539499 0.795947 -0.135539 -0.507518 0.914863" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.012" fromto="0.01 -0.5 0.36109 -0.0442335 -0.584364 0.547937" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="-0.0442335 -0.584364 0.547937 -0.155887 -0.61012 0.630872" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="-0.155887 -0.61012 0.630872 -0.247839 -0.603493 0.654775" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.155887 -0.61012 0.630872 -0.24618 -0.653542 0.672641" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.0069282" fromto="-0.0442335 -0.584364 0.547937 -0.141594 -0.610191 0.632045" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="-0.141594 -0.610191 0.632045 -0.220029 -0.594994 0.659065" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="-0.141594 -0.610191 0.632045 -0.207734 -0.585169 0.695568" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.0069282" fromto="-0.0442335 -0.584364 0.547937 -0.0787949 -0.559958 0.706741" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="-0.0787949 -0.559958 0.706741 -0.149935 -0.564482 0.79105" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="-0.0787949 -0.559958 0.706741 -0.153101 -0.57375 0.800942" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.003" fromto="0.10498 -0.525669 0.672035 0.056404 -0.397647 0.638816" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.06288 0.0220835 0.001" pos="0.0980805 -0.350665 0.656947" quat="0.988525 -0.106824 -0.0446105 0.0970415" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.118126 0.0369383 0.001" pos="0.113791 -0.43496 0.718704" quat="0.935987 -0.235367 -0.20966 -0.156759" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0760189 0.0298998 0.001" pos="-0.080515 -0.698952 1.03039" quat="0.66109 -0.0178925 -0.238601 -0.711132" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0633977 0.022324 0.001" pos="-0.085938 -0.446982 0.919478" quat="0.83781 0.338253 0.129764 0.408436" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0559824 0.0239315 0.001" pos="-0.0247473 -0.34973 0.925624" quat="0.424435 -0.211143 -0.481768 0.737003" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0773169 0.0294468 0.001" pos="-0.187025 -0.74309 0.883655" quat="0.0344593 0.243676 -0.0958495 -0.964493" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0795044 0.0286916 0.001" pos="-0.0830549 -0.804796 0.985336" quat="0.705149 -0.369075 -0.11091 -0.595187" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0761594 0.0266355 0.001" pos="-0.269931 -0.66448 0.640717" quat="0.418593 -0.0204162 0.241414 -0.875261" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.081971 0.034966 0.001" pos="-0.201564 -0.565663 0.955645" quat="0.358394 -0.176393 -0.140882 -0.905865" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0803233 0.0288796 0.001" pos="0.183434 -0.479421 0.840706" quat="-0.0737374 -0.338154 0.289061 -0.892557" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.108508 0.0465054 0.001" pos="0.0676221 -0.311519 0.894637" quat="0.786936 0.0524834 0.156873 0.594448" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.114147 0.0368326 0.001" pos="-0.078719 -0.615267 0.874286" quat="0.826903 -0.129397 -0.448401 -0.313727" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0624142 0.0196108 0.001" pos="0.200345 -0.421451 0.795549" quat="0.333978 0.165667 0.156501 0.914615" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.103693 0.0393558 0.001" pos="-0.216803 -0.477171 0.795369" quat="0.438254 0.100464 0.169297 0.877029" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0576745 0.0179872 0.001" pos="0.0649423 -0.371206 0.675234" quat="0.799317 -0.286994 -0.303122 -0.432255" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.112906 0.0448846 0.001" pos="0.148578 -0.35223 0.677036" quat="0.887634 0.403692 -0.221571 0.00666408" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0633009 0.0190107 0.001" pos="-0.0652705 -0.366437 0.655896" quat="0.281256 -0.0452933 -0.272355 0.919057" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0510877 0.0156721 0.001" pos="0.0645504 -0.490049 0.849608" quat="0.365349 -0.331155 -0.203361 -0.845873" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0427187 0.017616 0.001" pos="-0.0537334 -0.434858 0.662354" quat="0.228677 -0.0125566 0.000465217 -0.973421" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0677499 0.0289119 0.001" pos="0.182661 -0.622927 0.963952" quat="0.900695 -0.00676674 -0.312448 0.301792" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.103641 0.0312376 0.001" pos="-0.0609111 -0.873092 0.937798" quat="0.497527 0.0122336 0.0806569 -0.863604" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0687209 0.0234203 0.001" pos="-0.1882 -0.661129 0.87429" quat="0.675993 0.217562 -0.165621 -0.684303" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.123537 0.040355 0.001" pos="0.327929 -0.539135 0.91557" quat="0.838665 0.0477109 -0.390029 -0.37715" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.121016 0.0436403 0.001" pos="-0.325837 -0.584304 0.628551" quat="-0.0662242 -0.243819 -0.268627 0.929519" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0478966 0.0213129 0.001" pos="0.26076 -0.444664 0.841245" quat="0.193038 0.491153 -0.24027 0.814724" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0639641 0.024438 0.001" pos="0.0482701 -0.478118 0.878679" quat="0.418247 -0.207415 -0.429849 -0.772838" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0608755 0.0184108 0.001" pos="-0.139035 -0.639071 0.98365" quat="0.150211 0.129075 -0.144026 -0.969553" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0517751 0.0155623 0.001" pos="0.130364 -0.444815 0.7905" quat="0.777604 -0.184269 -0.325074 0.505672" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0781767 0.0248537 0.001" pos="-0.236443 -0.676445 0.752314" quat="0.274959 -0.620804 -0.0555821 -0.732059" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.117341 0.043285 0.001" pos="-0.0179686 -0.467564 0.883813" quat="0.159377 0.101075 0.0386076 0.981271" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.111544 0.034726 0.001" pos="0.0315479 -0.734798 0.864295" quat="0.371144 0.0307706 0.0536748 -0.926512" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0439773 0.015 0.001" pos="-0.116587 -0.451669 0.914768" quat="0.804815 0.11375 0.0825053 0.576651" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.055426 0.0169892 0.001" pos="0.0465823 -0.731003 0.976128" quat="0.870953 -0.291445 -0.359061 0.166056" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.11605 0.043501 0.001" pos="0.227458 -0.468782 0.888351" quat="-0.0522614 -0.561764 0.102727 -0.819229" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0605365 0.0223147 0.001" pos="0.0547521 -0.516455 0.875234" quat="0.891101 0.141673 -0.109446 -0.417" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.121593 0.0393778 0.001" pos="0.1185 -0.727123 0.985189" quat="0.93754 0.251087 -0.157495 0.182126" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.107255 0.0426343 0.001" pos="-0.0740371 -0.311813 0.677994" quat="0.418319 -0.175144 -0.480786 0.750452" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0541412 0.0219303 0.001" pos="-0.0230654 -0.625253 0.957604" quat="0.104091 0.429551 0.379544 0.812772" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0461204 0.0171792 0.001" pos="0.240417 -0.417892 0.780231" quat="0.442028 0.185313 0.0678189 0.875026" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0987622 0.0357577 0.001" pos="-0.255128 -0.677156 0.78026" quat="0.23942 -0.617894 -0.102707 -0.741847" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.11921 0.05 0.001" pos="-0.101907 -0.485082 1.01112" quat="0.56143 0.243013 0.237307 0.754603" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.121193 0.05 0.001" pos="-0.315316 -0.542684 0.623669" quat="0.107289 -0.305818 -0.184508 0.927858" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.123532 0.0404681 0.001" pos="0.208875 -0.385899 0.882626" quat="0.221047 0.390114 0.0516293 0.892347" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.118433 0.0450384 0.001" pos="0.213115 -0.352573 0.842958" quat="0.41911 0.172803 -0.114984 0.883892" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.109362 0.0416572 0.001" pos="0.102544 -0.546977 0.893174" quat="0.911811 0.0495081 -0.0447257 -0.405153" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.124189 0.0496377 0.001" pos="0.190047 -0.289921 0.583746" quat="0.996421 0.0466475 0.0439948 0.0550709" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0459049 0.015 0.001" pos="-0.112608 -0.572097 0.832889" quat="0.850225 -0.0114785 -0.519093 -0.0867721" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0946972 0.0408744 0.001" pos="-0.00147744 -0.351866 0.889514" quat="0.685552 0.044367 -0.11362 0.717733" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0943542 0.0327553 0.001" pos="-0.328802 -0.643318 0.601737" quat="-0.0823637 -0.339767 -0.348422 0.869699" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.124118 0.05 0.001" pos="0.140689 -0.37688 0.701347" quat="0.914172 0.224791 -0.321697 -0.101344" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0593176 0.0183106 0.001" pos="-0.0801833 -0.367209 0.645962" quat="0.0649037 -0.157558 -0.0707428 -0.982832" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0764516 0.0318534 0.001" pos="0.365079 -0.431794 0.742173" quat="0.96126 0.125147 0.22547 0.0973642" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.111472 0.0485497 0.001" pos="0.0147058 -0.596614 0.877858" quat="0.328541 -0.187901 0.279955 -0.882258" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.123595 0.043615 0.001" pos="0.0209896 -0.540623 0.698299" quat="0.742974 -0.176575 -0.0280346 -0.645" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0683066 0.024382 0.001" pos="-0.147183 -0.662329 0.934954" quat="0.438381 0.205786 0.235259 0.842691" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0422419 0.015 0.001" pos="-0.0296495 -0.352204 0.671972" quat="0.186682 0.119156 -0.374008 0.900594" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0435862 0.017683 0.001" pos="-0.0454245 -0.775025 0.875154" quat="0.682016 -0.183295 0.00761032 -0.707954" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.122075 0.0424154 0.001" pos="-0.093064 -0.367426 0.725576" quat="0.00445039 -0.284287 -0.0088365 -0.958688" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.100548 0.0375716 0.001" pos="0.0286853 -0.781691 0.909211" quat="0.723723 0.121237 0.0371652 -0.67834" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0864815 0.0278908 0.001" pos="0.153761 -0.766749 0.908368" quat="0.780684 0.0444934 0.0234882 -0.622897" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0556146 0.0204159 0.001" pos="-0.0896082 -0.581533 0.917934" quat="0.259264 -0.154459 -0.145969 0.942135" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.124771 0.05 0.001" pos="-0.00949431 -0.543701 0.963548" quat="0.667706 0.145819 -0.638842 -0.353251" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0760242 0.0257567 0.001" pos="0.12786 -0.410133 0.904049" quat="0.887694 0.375056 0.237796 0.121596" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.120369 0.0374268 0.001" pos="-0.194343 -0.656954 0.970897" quat="0.193518 -0.000600178 0.545744 -0.8153" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0739856 0.0277731 0.001" pos="-0.0572329 -0.368222 0.683126" quat="-0.0183326 0.254612 0.213106 0.943092" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.116038 0.0402278 0.001" pos="-0.0304765 -0.344264 0.997399" quat="0.28896 0.369759 0.164318 0.867629" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0642436 0.0257715 0.001" pos="0.169824 -0.596135 0.905611" quat="0.795051 0.378274 -0.166017 0.444119" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0791964 0.0257593 0.001" pos="-0.241753 -0.678267 0.88827" quat="0.473877 0.33982 -0.260445 -0.769501" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.123489 0.0485889 0.001" pos="0.100109 -0.263512 0.480754" quat="0.810662 -0.234537 0.348232 0.408111" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.103175 0.0463986 0.001" pos="0.106826 -0.504866 0.917831" quat="0.499342 -0.545977 -0.166965 -0.651682" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0469106 0.0193478 0.001" pos="0.0543502 -0.501213 0.876079" quat="0.911829 -0.132936 0.0488831 -0.385366" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0970599 0.0340566 0.001" pos="-0.0442645 -0.243764 0.531951" quat="0.352449 -0.482502 -0.150888 0.787531" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.104132 0.0374123 0.001" pos="-0.20135 -0.501964 0.701493" quat="0.279847 -0.126343 0.112117 0.945068" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0850902 0.0263476 0.001" pos="-0.038009 -0.335219 0.88357" quat="0.538913 0.112785 0.199906 0.810488" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0418644 0.0170677 0.001" pos="-0.110061 -0.55156 0.936805" quat="0.845589 -0.086122 -0.247125 -0.465287" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.109676 0.0406573 0.001" pos="-0.233399 -0.553595 0.704105" quat="-0.0039189 -0.216719 -0.184086 0.958713" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0815328 0.0353727 0.001" pos="-0.104453 -0.646269 0.951759" quat="0.563251 0.286034 -0.0491077 0.773641" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.104959 0.0362401 0.001" pos="0.00588896 -0.449296 0.850367" quat="0.26726 0.0714717 -0.123891 0.952951" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0718187 0.0230166 0.001" pos="-0.159653 -0.630214 0.972974" quat="0.872449 -0.195188 -0.316474 -0.317141" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0574203 0.0190342 0.001" pos="-0.143671 -0.782473 0.894459" quat="0.40888 0.155889 0.0715392 -0.896325" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.046033 0.0162144 0.001" pos="-0.0344854 -0.39302 0.949338" quat="0.133903 0.306526 0.060388 0.94046" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0763189 0.0335687 0.001" pos="0.0836104 -0.527819 0.84819" quat="0.462014 -0.404656 -0.224484 -0.756574" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0900824 0.0302106 0.001" pos="0.118861 -0.386087 0.67567" quat="0.897511 0.403831 -0.176615 0.014205" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.102119 0.0330371 0.001" pos="0.124811 -0.506313 0.94881" quat="0.894103 -0.224721 -0.0127155 -0.387193" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0772466 0.0342587 0.001" pos="-0.0077428 -0.357623 0.950181" quat="0.515307 -0.0600912 -0.470823 0.713564" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0922117 0.0372171 0.001" pos="-0.168814 -0.6338 0.76972" quat="0.687269 -0.296678 -0.471044 -0.466649" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0810264 0.0328838 0.001" pos="-0.204453 -0.725915 0.639815" quat="0.651705 -0.212121 0.302193 -0.662545" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0822239 0.0360453 0.001" pos="-0.242219 -0.557205 0.765774" quat="0.175792 -0.103852 0.550697 0.809348" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0507827 0.0167911 0.001" pos="-0.228054 -0.54433 0.955495" quat="0.513151 0.334274 -0.0995886 0.784232" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0782451 0.023845 0.001" pos="0.00368336 -0.510208 0.939022" quat="0.579792 -0.380881 -0.176559 -0.698283" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0938192 0.0348332 0.001" pos="0.166603 -0.770833 0.909749" quat="0.724418 -0.371693 0.304235 -0.494473" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.111573 0.0414206 0.001" pos="-0.315309 -0.607132 0.550357" quat="0.152942 0.430112 0.272005 -0.847128" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0492906 0.020772 0.001" pos="0.108099 -0.312546 0.614786" quat="0.962614 0.197859 -0.174626 0.061092" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0714769 0.0242109 0.001" pos="-0.0912336 -0.444163 0.874137" quat="0.850025 0.163067 0.0788752 0.494617" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0406255 0.0181067 0.001" pos="-0.177105 -0.525099 0.805409" quat="0.362752 0.358202 0.497378 0.701938" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0815929 0.0361752 0.001" pos="0.0589593 -0.34431 0.69189" quat="0.884144 -0.147222 -0.298179 0.328184" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.121151 0.0445585 0.001" pos="0.126836 -0.490128 0.952343" quat="0.738447 -0.295799 -0.415029 -0.441531" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0681299 0.0255852 0.001" pos="0.0555648 -0.666898 0.865168" quat="0.106001 -0.0952731 0.324531 -0.935076" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0453709 0.015 0.001" pos="0.133841 -0.451024 0.866019" quat="0.873454 0.263703 -0.405748 0.0539224" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.109158 0.0417551 0.001" pos="-0.298864 -0.575564 0.830198" quat="0.000505221 0.155933 -0.0851328 -0.984092" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.115103 0.0470492 0.001" pos="-0.185732 -0.746783 0.700403" quat="0.653467 -0.317055 0.0250455 -0.686898" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.106916 0.0355472 0.001" pos="-0.180226 -0.768742 0.842855" quat="0.133161 0.269893 -0.178086 -0.936863" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0812471 0.0359664 0.001" pos="-0.0703651 -0.437034 0.92178" quat="0.82449 0.398486 0.138671 0.377088" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0835978 0.0295149 0.001" pos="0.128908 -0.299616 0.656926" quat="0.940932 -0.0586042 -0.333254 0.0124006" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0991712 0.0389526 0.001" pos="-0.0718695 -0.756864 0.982461" quat="0.274213 -0.127277 0.347405 -0.887647" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0946199 0.0388555 0.001" pos="0.116575 -0.293774 0.683177" quat="0.889611 0.045074 -0.446635 0.0841248" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.102002 0.0411644 0.001" pos="0.0110496 -0.512928 0.843882" quat="0.227563 -0.233383 -0.160388 -0.931678" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0596824 0.0231574 0.001" pos="0.0718139 -0.78011 0.961209" quat="0.908697 -0.403387 -0.0533417 -0.0932899" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.049956 0.020576 0.001" pos="0.0240967 -0.401096 0.977787" quat="0.50032 0.147604 -0.350587 0.777806" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0575561 0.0215922 0.001" pos="0.270652 -0.401643 0.765444" quat="0.767772 -0.0257361 0.151823 0.621944" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0660181 0.0277677 0.001" pos="0.0707982 -0.365754 0.941834" quat="0.775863 -0.0594968 -0.0618398 0.625038" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0771748 0.0290982 0.001" pos="0.126065 -0.352408 0.811885" quat="0.823136 0.120106 0.215888 0.511286" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0816448 0.0321066 0.001" pos="0.053476 -0.529552 0.979533" quat="0.720218 -0.119233 -0.250183 -0.635985" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0456132 0.0170966 0.001" pos="-0.225735 -0.650169 0.900336" quat="0.601326 0.148138 -0.00209948 -0.785148" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0918853 0.0305987 0.001" pos="-0.0892553 -0.594788 0.943342" quat="0.791046 -0.295726 -0.121181 -0.521638" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0865707 0.0350518 0.001" pos="0.129976 -0.401739 0.883375" quat="0.942908 -0.243853 0.143515 0.175681" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0906436 0.0313785 0.001" pos="-0.0896083 -0.591483 0.876057" quat="0.863129 0.0212758 -0.495148 -0.0968701" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.078471 0.0344892 0.001" pos="0.0201609 -0.496234 0.679159" quat="0.727511 0.282266 -0.385335 -0.492515" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.110885 0.0496878 0.001" pos="-0.242409 -0.566835 0.913516" quat="0.0912661 -0.249231 0.436541 -0.859643" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.120138 0.0456072 0.001" pos="-0.319444 -0.53811 0.560647" quat="0.284439 -0.392635 0.0173492 0.874432" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.115053 0.0375018 0.001" pos="0.0590331 -0.266449 0.719013" quat="0.538612 0.485816 -0.347579 0.594196" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.115289 0.0485456 0.001" pos="-0.0807089 -0.331376 0.965046" quat="0.286816 0.224687 0.124361 0.922923" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.112235 0.0352235 0.001" pos="-0.244441 -0.770814 0.640496" quat="0.655608 0.148029 -0.0133577 -0.740329" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0529631 0.0161177 0.001" pos="-0.256159 -0.626307 0.679196" quat="0.265187 0.158656 -0.266668 -0.912903" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.061608 0.0216104 0.001" pos="0.0812859 -0.717212 0.891958" quat="0.351407 0.204725 -0.389653 -0.826299" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.104978 0.0353172 0.001" pos="-0.0859786 -0.391629 0.970273" quat="0.212906 0.263973 -0.277476 0.898886" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0855438 0.0368592 0.001" pos="-0.150271 -0.669747 0.830703" quat="0.68978 -0.195649 -0.0168993 -0.696878" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0839653 0.0293537 0.001" pos="0.0602207 -0.352606 0.91875" quat="0.730756 -0.274131 -0.229465 0.581545" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0417609 0.015 0.001" pos="-0.257849 -0.630532 0.636506" quat="0.184261 0.35946 -0.465124 -0.787715" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0875447 0.0361504 0.001" pos="0.193031 -0.555113 0.869862" quat="0.672106 0.686026 -0.272977 -0.0558988" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0649303 0.0254451 0.001" pos="-0.196487 -0.577062 0.731726" quat="-0.0203374 0.211799 -0.346206 -0.913712" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0541532 0.0180002 0.001" pos="-0.0632178 -0.351433 0.636407" quat="0.22187 -0.235737 -0.11808 -0.938754" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.106602 0.0375303 0.001" pos="0.17676 -0.603662 0.834707" quat="0.877656 0.0883608 -0.184325 -0.433516" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.091866 0.0410621 0.001" pos="-0.125516 -0.834018 0.915471" quat="0.556333 0.248698 -0.306566 -0.731205" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0840041 0.0290656 0.001" pos="0.103585 -0.429884 0.894108" quat="0.960732 0.274623 -0.0042554 -0.0394743" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0962075 0.0347266 0.001" pos="-0.172365 -0.804523 0.878701" quat="0.382234 0.161083 0.0976087 -0.904667" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0828944 0.0372251 0.001" pos="-0.238283 -0.57249 0.749651" quat="0.112806 0.189825 0.329963 -0.917805" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0716837 0.0280654 0.001" pos="0.078443 -0.27329 0.585152" quat="0.854317 0.203117 0.264205 0.398851" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.10377 0.0458887 0.001" pos="-0.0275979 -0.351944 0.9801" quat="0.405211 0.248069 -0.11603 0.87224" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.117481 0.0457115 0.001" pos="-0.0350346 -0.413324 1.0322" quat="0.0782513 0.447149 -0.0496144 0.889648" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0742447 0.0262104 0.001" pos="-0.0485246 -0.334268 0.675014" quat="0.487938 0.0406024 -0.0892439 0.867354" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.0747688 0.0279723 0.001" pos="-0.181767 -0.739805 0.881359" quat="0.188696 0.151745 0.627744 -0.7398" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.101914 0.0345254 0.001" pos="0.209893 -0.554388 0.848179" quat="0.854518 -0.451329 -0.0383116 -0.254231" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.0528876 0.0172388 0.001" pos="-0.170459 -0.623448 0.958096" quat="0.889915 -0.0789004 -0.345443 -0.287219" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.0845878 0.0286496 0.001" pos="-0.126709 -0.542573 0.969603" quat="0.401593 -0.0683877 0.0179166 0.913085" material="leaf"/>
    <geom name="leaf_145" type="ellipsoid" size="0.0788833 0.0289447 0.001" pos="0.197619 -0.700629 0.897722" quat="0.92848 -0.185886 -0.0634541 -0.315189" material="leaf"/>
    <geom name="leaf_146" type="ellipsoid" size="0.0749434 0.026183 0.001" pos="-0.0812076 -0.706868 1.01066" quat="0.762937 0.261563 -0.473348 0.354194" material="leaf"/>
    <geom name="leaf_147" type="ellipsoid" size="0.0490975 0.0212113 0.001" pos="0.12338 -0.731396 0.909812" quat="0.619946 -0.23477 0.350063 -0.66182" material="leaf"/>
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
    <body name="avocado" pos="0.0348141 -0.36154 0.526282" quat="0.985961 0.165959 0.0183899 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0194764 0.0194764 0.0204467" pos="0 0 -0.00436624" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.015075 0.015075 0.0190711" pos="0 0 0.00574191" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.022813 0.00191935 0.000315698 0.0548278" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00191935 0.000315698 0.0548278 0.00767738 0.00126279 0.0868427" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00767738 0.00126279 0.0868427 0.0172741 0.00284128 0.118858" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0263053 -0.0984764 0.534061" xyaxes="-0.997348 -0.0727748 0 0.00349684 -0.0479227 0.998845" fovy="69.4"/>
  </worldbody>
</mujoco>
