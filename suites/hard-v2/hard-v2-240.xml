<mujoco model="hard-v2-240">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.326253" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.326253 0.0919075 -0.565994 0.530619" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0919075 -0.565994 0.530619 0.158501 -0.643622 0.653884" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.158501 -0.643622 0.653884 0.162232 -0.707762 0.755631" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.158501 -0.643622 0.653884 0.216805 -0.723178 0.696895" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.158501 -0.643622 0.653884 0.240713 -0.702001 0.724873" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.0919075 -0.565994 0.530619 0.120712 -0.658753 0.671738" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.120712 -0.658753 0.671738 0.121138 -0.691227 0.790304" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.120712 -0.658753 0.671738 0.169091 -0.666647 0.776187" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0919075 -0.565994 0.530619 0.190754 -0.525328 0.643274" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.190754 -0.525328 0.643274 0.274705 -0.469861 0.685288" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.190754 -0.525328 0.643274 0.228868 -0.488741 0.745207" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.326253 0.0128272 -0.457639 0.486107" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.0128272 -0.457639 0.486107 0.0707524 -0.411837 0.593644" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="0.0707524 -0.411837 0.593644 0.0607982 -0.347475 0.668592" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.0707524 -0.411837 0.593644 0.132315 -0.368172 0.642489" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00848528" fromto="0.0128272 -0.457639 0.486107 0.0679662 -0.417342 0.568713" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.006" fromto="0.0679662 -0.417342 0.568713 0.0734314 -0.374488 0.62544" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="0.0679662 -0.417342 0.568713 0.0782916 -0.371143 0.632901" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.012" fromto="0.01 -0.5 0.326253 -0.0339508 -0.514669 0.471875" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="-0.0339508 -0.514669 0.471875 -0.0598447 -0.536174 0.573867" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.0598447 -0.536174 0.573867 -0.0457559 -0.538293 0.648568" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.0598447 -0.536174 0.573867 -0.0777907 -0.565475 0.646451" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="-0.0339508 -0.514669 0.471875 -0.0498019 -0.449343 0.55974" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.0498019 -0.449343 0.55974 -0.0855353 -0.417926 0.62184" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="-0.0498019 -0.449343 0.55974 -0.0252741 -0.386136 0.611043" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.0498019 -0.449343 0.55974 -0.0524948 -0.391378 0.592643" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="-0.0339508 -0.514669 0.471875 -0.107744 -0.518325 0.530411" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.107744 -0.518325 0.530411 -0.138217 -0.49725 0.594103" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="-0.107744 -0.518325 0.530411 -0.169212 -0.519925 0.551573" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.107744 -0.518325 0.530411 -0.166264 -0.489022 0.555065" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.012" fromto="0.01 -0.5 0.326253 -0.00831158 -0.633439 0.489924" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="-0.00831158 -0.633439 0.489924 -0.0965486 -0.707561 0.609792" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.0965486 -0.707561 0.609792 -0.131735 -0.751 0.725334" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.0965486 -0.707561 0.609792 -0.186991 -0.745779 0.68335" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="-0.00831158 -0.633439 0.489924 -0.052354 -0.774983 0.518476" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="-0.052354 -0.774983 0.518476 -0.0419718 -0.874964 0.514073" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="-0.052354 -0.774983 0.518476 -0.116375 -0.852497 0.547073" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="-0.052354 -0.774983 0.518476 -0.0530139 -0.867641 0.500001" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.0069282" fromto="-0.00831158 -0.633439 0.489924 -0.088138 -0.715623 0.547615" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="-0.088138 -0.715623 0.547615 -0.158021 -0.746999 0.590194" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="-0.088138 -0.715623 0.547615 -0.169941 -0.76641 0.562867" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.004" fromto="-0.088138 -0.715623 0.547615 -0.0984496 -0.771878 0.616224" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.003" fromto="-0.0461964 -0.538227 0.646232 -0.0221381 -0.404687 0.645483" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.102155 0.0413951 0.001" pos="-0.166899 -0.878783 0.592743" quat="0.689348 -0.179116 -0.00412464 -0.701926" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.114572 0.0475719 0.001" pos="0.285684 -0.612664 0.789625" quat="0.837296 -0.232676 -0.44356 0.219206" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.104306 0.0331642 0.001" pos="0.0784377 -0.586682 0.778211" quat="0.363873 0.354243 -0.00232433 0.861454" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0809681 0.0331349 0.001" pos="0.100368 -0.759147 0.707064" quat="0.42842 0.0265212 0.117383 -0.89553" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.115162 0.0457686 0.001" pos="0.0664719 -0.473479 0.660662" quat="0.955679 -0.133361 -0.0833453 0.248889" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0611966 0.0244219 0.001" pos="0.117305 -0.388135 0.705105" quat="0.69203 -0.176345 -0.655663 -0.24516" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.115024 0.0440399 0.001" pos="-0.207171 -0.741885 0.678175" quat="-0.0221449 0.282206 0.440957 0.85172" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.113269 0.0480122 0.001" pos="-0.222731 -0.790953 0.451876" quat="0.162409 0.490031 0.0529508 -0.854804" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0449176 0.0157114 0.001" pos="-0.157575 -0.433962 0.565222" quat="0.692111 0.192067 0.0359005 0.694841" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0496327 0.0193119 0.001" pos="0.0355623 -0.394252 0.611453" quat="0.989735 -0.130682 -0.0577556 -0.00331448" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0896981 0.0350212 0.001" pos="0.286525 -0.775411 0.66597" quat="0.845403 -0.0655159 0.362495 -0.386781" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0690591 0.0221067 0.001" pos="-0.0992815 -0.595448 0.679133" quat="0.418375 -0.0811237 -0.266956 -0.864359" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0827312 0.0352812 0.001" pos="0.262312 -0.400833 0.722826" quat="0.804779 -0.177353 -0.00918955 0.566385" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0808213 0.0350904 0.001" pos="0.233505 -0.687794 0.816891" quat="0.553844 0.416929 -0.518351 0.500738" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0881445 0.0368908 0.001" pos="0.0615842 -0.279964 0.592198" quat="0.646144 0.0836321 0.340327 0.677998" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0821354 0.0265021 0.001" pos="-0.0535851 -0.323315 0.549188" quat="0.567614 -0.271854 0.0350131 0.776327" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.096363 0.0336122 0.001" pos="0.320069 -0.466069 0.590695" quat="0.89396 0.177751 0.410186 0.0314077" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0929595 0.0411478 0.001" pos="0.0613253 -0.740471 0.775713" quat="0.174886 0.0456142 -0.709497 -0.681137" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.042028 0.015 0.001" pos="0.0462992 -0.404261 0.66077" quat="0.386976 -0.348015 -0.325069 -0.789598" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0694023 0.0233164 0.001" pos="-0.169535 -0.733344 0.617278" quat="-0.0337952 0.218549 0.431317 0.874677" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0633981 0.0200593 0.001" pos="0.310547 -0.508089 0.735116" quat="0.868863 -0.199393 -0.333396 -0.306865" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.112167 0.0372543 0.001" pos="0.181349 -0.796282 0.677149" quat="0.648732 -0.145717 0.216246 -0.714948" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0798575 0.0306489 0.001" pos="-0.0276496 -0.64565 0.653914" quat="0.717209 0.499908 -0.313333 -0.370844" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.100347 0.044485 0.001" pos="-0.198302 -0.524884 0.648863" quat="0.271023 -0.463804 -0.219116 -0.814506" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0560442 0.0225852 0.001" pos="-0.100603 -0.502803 0.672927" quat="0.311071 0.15793 -0.220093 0.910962" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.105817 0.0422129 0.001" pos="0.038538 -0.769645 0.761266" quat="0.397681 -0.0231512 -0.0112061 -0.917163" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.106039 0.0388215 0.001" pos="-0.174064 -0.656771 0.788418" quat="0.567875 0.0515664 -0.393403 0.721174" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0808513 0.0323128 0.001" pos="0.216439 -0.699176 0.811197" quat="-0.121788 -0.639372 0.173543 -0.73909" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.120805 0.0497826 0.001" pos="0.140021 -0.812384 0.737975" quat="0.748284 -0.10115 0.106953 -0.646839" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0577214 0.0245633 0.001" pos="-0.184588 -0.57205 0.59297" quat="0.350461 -0.460278 0.175484 -0.796572" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0798983 0.0247539 0.001" pos="-0.0274047 -0.358558 0.687079" quat="0.0766329 -0.144585 -0.443338 -0.881291" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.102015 0.0432145 0.001" pos="-0.0944964 -0.393713 0.588406" quat="0.799812 0.0305282 -0.0675216 0.595659" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0839739 0.0359036 0.001" pos="-0.169359 -0.835357 0.718397" quat="0.726832 -0.22189 -0.0589043 -0.64731" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.105183 0.044739 0.001" pos="0.0886444 -0.387626 0.59559" quat="0.976572 -0.2079 0.00483518 0.0553223" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0405571 0.0171627 0.001" pos="0.12597 -0.357874 0.626231" quat="0.854681 0.49342 0.0638094 0.148276" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0572375 0.0234229 0.001" pos="-0.22532 -0.727233 0.566648" quat="0.236754 -0.0707367 -0.415866 0.875214" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0534305 0.0237603 0.001" pos="-0.19511 -0.765308 0.70976" quat="0.128437 0.0545248 0.0191446 -0.990033" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0847967 0.0264867 0.001" pos="0.244704 -0.408409 0.745284" quat="0.648699 -0.0850956 -0.586468 0.477498" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0457061 0.0161481 0.001" pos="0.116941 -0.371829 0.666484" quat="0.960304 -0.0585402 -0.271828 0.0223444" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.124503 0.05 0.001" pos="0.102606 -0.815374 0.734893" quat="0.647004 0.125003 -0.121381 -0.742312" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.112668 0.0461365 0.001" pos="-0.010719 -0.658196 0.657395" quat="0.488871 -0.638176 0.40263 -0.43775" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0506942 0.0195528 0.001" pos="-0.117647 -0.749661 0.630761" quat="0.727574 -0.0268822 -0.648263 -0.222865" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0735683 0.028354 0.001" pos="0.0997869 -0.277634 0.635161" quat="0.843822 0.0588385 0.216535 0.487457" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0680061 0.0229894 0.001" pos="0.00324225 -0.917788 0.519563" quat="0.798688 0.447896 -0.290705 -0.277447" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0507346 0.0200866 0.001" pos="-0.00942151 -0.897456 0.461784" quat="0.831586 -0.237388 0.497597 -0.0671515" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.105206 0.0441244 0.001" pos="-0.125427 -0.84393 0.635277" quat="0.739608 -0.107722 -0.225942 -0.624761" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0697468 0.0212863 0.001" pos="0.253535 -0.673669 0.803708" quat="0.72934 0.209063 -0.528597 0.380712" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0510617 0.0208105 0.001" pos="0.276793 -0.530583 0.758241" quat="0.934487 0.0267039 -0.146996 -0.323129" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.102114 0.04139 0.001" pos="-0.187013 -0.378511 0.579779" quat="0.203622 -0.148835 0.157113 0.954831" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0993979 0.0348126 0.001" pos="-0.091014 -0.876541 0.570649" quat="0.720964 0.112735 0.172848 -0.661532" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0541624 0.018114 0.001" pos="0.178017 -0.449649 0.682292" quat="0.509996 0.248054 0.276737 0.775752" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0607152 0.022976 0.001" pos="0.0935952 -0.761751 0.789549" quat="0.513026 -0.234354 0.351135 -0.747387" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0419379 0.015 0.001" pos="0.107138 -0.697189 0.734354" quat="0.162527 -0.0355412 -0.607772 -0.776489" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0412307 0.015 0.001" pos="-0.190442 -0.722951 0.734622" quat="0.562117 0.391586 -0.376691 0.623529" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0464121 0.0186383 0.001" pos="0.139563 -0.629823 0.778238" quat="0.777334 0.21686 -0.16799 0.56613" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.111744 0.0454835 0.001" pos="0.0919277 -0.735543 0.849421" quat="0.244563 -0.368488 0.150811 -0.884116" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0804388 0.0311655 0.001" pos="-0.0921389 -0.691933 0.786154" quat="0.773763 0.31528 -0.252574 0.48795" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0995218 0.0359321 0.001" pos="-0.1051 -0.477261 0.714184" quat="0.562724 0.253199 -0.180932 0.76583" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.104219 0.0389004 0.001" pos="-0.116203 -0.450696 0.675749" quat="0.467483 -0.0376863 -0.47852 0.742333" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.100561 0.0374845 0.001" pos="0.044706 -0.777744 0.795555" quat="0.385759 0.143154 -0.368288 -0.833703" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0480504 0.0176317 0.001" pos="-0.161746 -0.730656 0.730604" quat="0.647764 0.366563 -0.538787 0.394642" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0988997 0.0371852 0.001" pos="-0.200767 -0.690879 0.78219" quat="0.597851 0.286533 -0.43307 0.610675" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0938146 0.0298342 0.001" pos="0.304682 -0.679071 0.681487" quat="0.993246 0.0833923 0.0113631 0.0798657" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0423925 0.0163604 0.001" pos="-0.128699 -0.422542 0.585936" quat="0.0717368 -0.125156 0.156751 0.977046" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.123272 0.0413431 0.001" pos="-0.134286 -0.737294 0.795625" quat="0.612002 -0.457653 -0.505062 -0.401148" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0876423 0.0384396 0.001" pos="-0.0125273 -0.410865 0.707521" quat="0.726847 -0.201787 -0.582452 -0.30286" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0980483 0.0319111 0.001" pos="-0.0119621 -0.840127 0.604912" quat="0.903075 0.249845 -0.0727122 -0.341682" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0840156 0.0320756 0.001" pos="0.307584 -0.496429 0.682101" quat="0.643679 0.760846 0.081271 -0.0136341" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0628787 0.0278924 0.001" pos="0.00162192 -0.892194 0.455034" quat="0.917146 0.0966035 0.297497 -0.246996" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.10918 0.0456983 0.001" pos="-0.0215584 -0.787452 0.750872" quat="0.752268 0.585792 -0.301064 -0.0173783" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0954123 0.04058 0.001" pos="-0.110435 -0.853763 0.422442" quat="-0.105653 0.476687 -0.492717 -0.720303" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0889335 0.0268622 0.001" pos="-0.231292 -0.670188 0.738563" quat="0.505654 0.16729 -0.264461 0.803983" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.10074 0.0360244 0.001" pos="-0.0236397 -0.66551 0.64287" quat="0.851404 -0.0254833 -0.00603083 -0.523856" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0814975 0.0335379 0.001" pos="0.233688 -0.564436 0.804863" quat="0.655328 -0.309068 -0.154948 -0.671576" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0512203 0.0214874 0.001" pos="0.231156 -0.685945 0.763513" quat="0.982835 -0.0515731 0.104856 -0.142759" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.103902 0.0410596 0.001" pos="-0.284467 -0.756636 0.616132" quat="0.155786 0.256578 0.358719 -0.883866" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.093283 0.0358018 0.001" pos="-0.181376 -0.832461 0.534936" quat="0.581013 0.0551066 0.31408 -0.748826" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0410995 0.015 0.001" pos="-0.118835 -0.669777 0.656597" quat="0.466466 0.358959 0.0441714 0.807222" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0540962 0.0219287 0.001" pos="0.175291 -0.6934 0.735929" quat="0.204586 -0.649403 -0.00785473 -0.732365" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0987914 0.0323015 0.001" pos="-0.0968489 -0.900546 0.40028" quat="0.0396027 0.55301 -0.203662 -0.806928" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.111955 0.0379324 0.001" pos="-0.21426 -0.671986 0.782993" quat="0.446348 0.439749 -0.120628 0.769963" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.069797 0.0229023 0.001" pos="0.115449 -0.755284 0.712754" quat="0.683732 -0.023531 0.0475183 -0.727804" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0995085 0.0331399 0.001" pos="-0.201933 -0.866497 0.472266" quat="0.0711002 0.348364 0.015258 -0.934534" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0732345 0.0300392 0.001" pos="-0.0966132 -0.345345 0.628333" quat="0.342979 -0.0180834 -0.464217 0.81642" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0742589 0.0304452 0.001" pos="-0.0414496 -0.624355 0.637697" quat="0.728296 -0.155567 0.00415719 -0.667357" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0893691 0.0315131 0.001" pos="-0.0988372 -0.851446 0.42122" quat="0.445096 0.284158 0.522227 -0.669644" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0446019 0.0189808 0.001" pos="0.00769261 -0.564448 0.651973" quat="0.962372 0.149062 -0.0634707 -0.218158" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0551021 0.022621 0.001" pos="0.0102892 -0.376283 0.648546" quat="0.0172464 0.235156 0.0730776 0.969053" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.055852 0.0247454 0.001" pos="-0.148417 -0.448948 0.624721" quat="0.218133 0.0299403 -0.283248 -0.93343" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0732501 0.0297807 0.001" pos="0.195776 -0.769459 0.733627" quat="0.53361 -0.25396 0.118769 -0.797909" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.063004 0.0208207 0.001" pos="-0.0736099 -0.888978 0.427855" quat="0.335707 0.505254 0.234107 -0.759745" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.109135 0.0468315 0.001" pos="0.255236 -0.764853 0.593768" quat="0.734409 0.426461 0.220221 -0.479871" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0876273 0.0314711 0.001" pos="-0.214777 -0.673405 0.568816" quat="0.323071 -0.0350422 -0.00250644 0.945722" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0906938 0.0280186 0.001" pos="0.239885 -0.511447 0.756641" quat="0.74737 0.261726 -0.577994 0.197132" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0788471 0.0289404 0.001" pos="0.182271 -0.758397 0.790866" quat="0.743276 0.133285 -0.216201 -0.618897" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0498287 0.0178291 0.001" pos="0.187212 -0.394797 0.627071" quat="0.870264 0.446133 -0.000493811 -0.208818" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0453413 0.0181343 0.001" pos="-0.0767507 -0.768556 0.730133" quat="0.951159 -0.000429231 -0.217449 -0.219118" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0937756 0.041581 0.001" pos="-0.238521 -0.708405 0.597815" quat="0.141338 -0.216772 0.205305 0.943866" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0726257 0.0243054 0.001" pos="0.036336 -0.50832 0.654956" quat="0.864672 0.469858 0.0504321 0.170392" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.124256 0.0437898 0.001" pos="-0.215553 -0.826215 0.577534" quat="0.246239 0.100162 -0.0667248 -0.961708" material="leaf"/>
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
    <body name="avocado" pos="-0.0159047 -0.36985 0.529941" quat="0.993464 0.101884 -0.0514769 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0189108 0.0189108 0.025381" pos="0 0 -0.00864725" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0127392 0.0127392 0.0226565" pos="0 0 0.0113717" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0320282 0.000664744 -0.00118431 0.0614257" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000664744 -0.00118431 0.0614257 0.00265898 -0.00473725 0.0908231" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00265898 -0.00473725 0.0908231 0.0059827 -0.0106588 0.120221" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0501707 -0.102618 0.550627" xyaxes="-0.990771 -0.135544 0 0.0201028 -0.146943 0.988941" fovy="69.4"/>
  </worldbody>
</mujoco>
