<mujoco model="hard-v2-270">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.264766" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.264766 0.023922 -0.42767 0.534891" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.023922 -0.42767 0.534891 0.0523639 -0.296598 0.662189" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.0523639 -0.296598 0.662189 0.0323211 -0.264852 0.716276" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.0523639 -0.296598 0.662189 0.0594851 -0.271422 0.729431" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.023922 -0.42767 0.534891 0.0252873 -0.271372 0.690742" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="0.0252873 -0.271372 0.690742 0.030704 -0.261271 0.706822" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.0252873 -0.271372 0.690742 0.0211674 -0.261302 0.707444" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.0252873 -0.271372 0.690742 0.0259957 -0.263626 0.713478" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.023922 -0.42767 0.534891 0.117481 -0.296068 0.68397" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.117481 -0.296068 0.68397 0.143396 -0.269688 0.698704" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.117481 -0.296068 0.68397 0.145937 -0.271195 0.701624" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.264766 -0.0947446 -0.524788 0.540181" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.0947446 -0.524788 0.540181 -0.16415 -0.592174 0.746792" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="-0.16415 -0.592174 0.746792 -0.263665 -0.597481 0.860222" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.16415 -0.592174 0.746792 -0.252737 -0.661734 0.828883" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.16415 -0.592174 0.746792 -0.177101 -0.590669 0.897067" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="-0.0947446 -0.524788 0.540181 -0.17222 -0.592144 0.75167" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.17222 -0.592144 0.75167 -0.246525 -0.678664 0.841662" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.17222 -0.592144 0.75167 -0.265499 -0.624931 0.857317" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.17222 -0.592144 0.75167 -0.221034 -0.698064 0.860438" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.0947446 -0.524788 0.540181 -0.201044 -0.589332 0.732738" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.201044 -0.589332 0.732738 -0.203137 -0.61416 0.895123" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.201044 -0.589332 0.732738 -0.261566 -0.571069 0.904165" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.264766 -0.0600986 -0.581374 0.400579" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="-0.0600986 -0.581374 0.400579 -0.135554 -0.547247 0.507966" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.135554 -0.547247 0.507966 -0.175436 -0.501686 0.579294" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.135554 -0.547247 0.507966 -0.161373 -0.542533 0.59921" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.135554 -0.547247 0.507966 -0.218729 -0.525239 0.538313" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00848528" fromto="-0.0600986 -0.581374 0.400579 -0.121173 -0.678835 0.450715" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.006" fromto="-0.121173 -0.678835 0.450715 -0.179158 -0.747451 0.449311" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.006" fromto="-0.121173 -0.678835 0.450715 -0.156247 -0.709263 0.511683" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.012" fromto="0.01 -0.5 0.264766 0.118513 -0.635131 0.494301" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="0.118513 -0.635131 0.494301 0.205691 -0.625235 0.695515" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.205691 -0.625235 0.695515 0.262233 -0.68877 0.824299" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.205691 -0.625235 0.695515 0.194208 -0.639981 0.837049" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.205691 -0.625235 0.695515 0.25407 -0.556123 0.817518" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="0.118513 -0.635131 0.494301 0.16407 -0.693186 0.661759" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="0.16407 -0.693186 0.661759 0.255212 -0.707572 0.767801" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="0.16407 -0.693186 0.661759 0.219645 -0.667968 0.78536" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.0069282" fromto="0.118513 -0.635131 0.494301 0.284146 -0.739049 0.607567" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="0.284146 -0.739049 0.607567 0.328174 -0.822167 0.70828" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="0.284146 -0.739049 0.607567 0.433249 -0.768627 0.688293" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.012" fromto="0.01 -0.5 0.264766 0.116806 -0.473788 0.496142" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.0069282" fromto="0.116806 -0.473788 0.496142 0.247667 -0.429571 0.57448" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.004" fromto="0.247667 -0.429571 0.57448 0.332152 -0.350033 0.617227" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.004" fromto="0.247667 -0.429571 0.57448 0.3562 -0.37593 0.605892" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.004" fromto="0.247667 -0.429571 0.57448 0.367276 -0.407637 0.600633" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.0069282" fromto="0.116806 -0.473788 0.496142 0.145106 -0.365929 0.629426" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.00489898" fromto="0.145106 -0.365929 0.629426 0.156446 -0.342215 0.738301" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.00489898" fromto="0.145106 -0.365929 0.629426 0.157028 -0.264096 0.674164" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.0069282" fromto="0.116806 -0.473788 0.496142 0.236724 -0.482728 0.593122" material="bark"/>
    <geom name="branch_51" type="capsule" size="0.004" fromto="0.236724 -0.482728 0.593122 0.337011 -0.449242 0.627995" material="bark"/>
    <geom name="branch_52" type="capsule" size="0.004" fromto="0.236724 -0.482728 0.593122 0.300747 -0.426403 0.670937" material="bark"/>
    <geom name="branch_53" type="capsule" size="0.004" fromto="0.236724 -0.482728 0.593122 0.342028 -0.507407 0.634977" material="bark"/>
    <geom name="branch_54" type="capsule" size="0.003" fromto="0.0249094 -0.314637 0.647601 0.0426289 -0.319153 0.651974" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.101314 0.0433973 0.001" pos="0.0497769 -0.307528 0.749037" quat="0.175395 0.143433 -0.00740732 0.973965" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0466339 0.0152005 0.001" pos="-0.15079 -0.652067 0.525871" quat="0.583498 0.264447 -0.270343 0.718688" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0416017 0.015 0.001" pos="0.240108 -0.613989 0.856528" quat="0.944867 0.107762 -0.166569 0.260516" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.108187 0.0428617 0.001" pos="0.0148894 -0.142698 0.677405" quat="0.659709 0.0243904 0.207672 0.721846" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.105295 0.0462471 0.001" pos="-0.25557 -0.454611 0.455734" quat="0.442493 -0.276007 0.195946 0.830437" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0924235 0.0322098 0.001" pos="0.417978 -0.846036 0.746703" quat="0.658914 -0.303058 -0.187722 -0.662381" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0436736 0.0161949 0.001" pos="0.29477 -0.418969 0.596141" quat="0.873041 -0.0314331 0.278393 0.399135" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.112006 0.0366502 0.001" pos="0.303367 -0.577452 0.759099" quat="0.912496 -0.0592165 0.0714606 0.398418" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0894819 0.0370155 0.001" pos="0.0705576 -0.384929 0.772485" quat="0.293193 -0.0953814 -0.492344 -0.813964" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0731034 0.0292541 0.001" pos="-0.185203 -0.610759 0.913758" quat="0.860867 0.324638 -0.382002 -0.0871354" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0424044 0.015 0.001" pos="-0.149174 -0.597144 0.878135" quat="0.931943 0.31255 -0.110017 0.147281" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0954078 0.031843 0.001" pos="-0.263416 -0.520939 0.867575" quat="0.568223 0.141623 -0.219114 0.780419" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0690141 0.0258821 0.001" pos="0.423532 -0.424799 0.617582" quat="0.928424 0.196844 -0.135273 -0.284575" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0893179 0.0318332 0.001" pos="0.347119 -0.549456 0.722793" quat="0.570898 -0.506158 -0.248287 -0.596853" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0498398 0.0164834 0.001" pos="-0.181347 -0.704611 0.911294" quat="0.818208 -0.369553 -0.37494 -0.231053" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.085282 0.0279429 0.001" pos="0.279109 -0.898076 0.675811" quat="0.505936 0.190558 -0.15814 -0.826262" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.114234 0.0361477 0.001" pos="0.409896 -0.88378 0.687784" quat="0.769609 0.00118226 -0.126899 -0.625777" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0931007 0.0345808 0.001" pos="-0.250429 -0.466242 0.920074" quat="0.723218 -0.136513 -0.258369 0.625752" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0801015 0.0359324 0.001" pos="0.455903 -0.853001 0.662293" quat="0.790457 0.230835 -0.0328891 -0.566403" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0761923 0.0292787 0.001" pos="-0.177317 -0.628938 0.623624" quat="0.586465 -0.261995 0.110558 -0.758415" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0437787 0.0178294 0.001" pos="-0.274008 -0.597217 0.773278" quat="0.113008 -0.00348124 0.322226 -0.939887" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.121838 0.05 0.001" pos="-0.00494866 -0.150728 0.727007" quat="0.473746 0.200317 0.349773 0.783005" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0818143 0.0262194 0.001" pos="-0.149512 -0.68132 0.871082" quat="0.784639 0.0575988 -0.219023 -0.577108" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0529628 0.0211744 0.001" pos="-0.221259 -0.714503 0.850526" quat="0.827241 0.096671 -0.290034 -0.471388" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.117393 0.036044 0.001" pos="0.335139 -0.377967 0.724862" quat="0.625931 0.429685 -0.20734 0.616921" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.104603 0.040504 0.001" pos="0.424857 -0.794792 0.797296" quat="0.655222 -0.299522 -0.542926 -0.43151" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0568059 0.0231768 0.001" pos="0.43114 -0.771239 0.6104" quat="0.903411 -0.186332 0.385607 -0.0208741" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0954276 0.0312028 0.001" pos="-0.308816 -0.664494 0.87367" quat="0.452319 -0.0747005 -0.0232221 -0.888419" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.107883 0.0339982 0.001" pos="0.454691 -0.822639 0.585582" quat="0.879211 -0.161996 0.386532 -0.22658" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0951028 0.0323539 0.001" pos="0.0859241 -0.651112 0.853584" quat="0.0562064 -0.0714368 -0.0737567 -0.993125" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.059156 0.0246968 0.001" pos="-0.302567 -0.683617 0.781237" quat="0.049066 0.360787 -0.36064 -0.858699" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0503535 0.0193452 0.001" pos="0.185912 -0.55263 0.803571" quat="0.315863 0.10776 -0.437935 0.834764" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.109104 0.0336551 0.001" pos="-0.169701 -0.661059 0.627298" quat="0.674342 0.0443066 -0.264109 -0.688146" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0893898 0.0320644 0.001" pos="0.173924 -0.505492 0.861226" quat="0.273894 0.20274 -0.0703854 0.93751" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0519559 0.0226706 0.001" pos="0.343397 -0.39169 0.653614" quat="0.896695 -0.00290893 -0.426835 -0.117221" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0842811 0.0260981 0.001" pos="0.247392 -0.838432 0.752581" quat="0.122835 -0.333659 0.091187 -0.930198" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0403013 0.015 0.001" pos="-0.254733 -0.631116 0.904956" quat="0.175778 0.0504862 -0.720725 -0.668662" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0838478 0.0328613 0.001" pos="0.358 -0.285772 0.57481" quat="0.727725 0.139547 0.313985 0.593596" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0970438 0.0360638 0.001" pos="-0.334967 -0.652959 0.761032" quat="0.0512757 0.236004 0.126357 -0.962137" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0900687 0.0287592 0.001" pos="0.0392581 -0.321926 0.79043" quat="0.747594 -0.158601 -0.439087 -0.472389" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0763861 0.0341604 0.001" pos="0.181074 -0.513542 0.843453" quat="0.160085 0.309341 0.413308 0.841343" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0458245 0.0177363 0.001" pos="0.456527 -0.727082 0.657078" quat="0.894299 0.236261 0.260574 0.276605" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0519125 0.0156842 0.001" pos="-0.219178 -0.63939 0.879218" quat="0.445712 0.576511 -0.312232 0.609497" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0751741 0.0260853 0.001" pos="0.317503 -0.7083 0.752257" quat="0.933071 -0.216172 0.204287 -0.202274" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0579862 0.0226549 0.001" pos="0.395154 -0.359155 0.546494" quat="0.858161 -0.174417 0.42922 0.221152" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0491908 0.019656 0.001" pos="0.344741 -0.432563 0.627785" quat="0.973747 0.0887167 0.206808 0.0343105" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0933597 0.033955 0.001" pos="-0.135553 -0.732703 0.90994" quat="0.924053 -0.158702 -0.241232 -0.250493" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0884723 0.0324757 0.001" pos="0.428679 -0.435227 0.575873" quat="0.948796 0.0939718 0.107019 -0.281963" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.088711 0.0293099 0.001" pos="-0.309292 -0.572956 0.771002" quat="0.171542 -0.154427 -0.00555468 0.972982" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0968163 0.0370981 0.001" pos="-0.238982 -0.640483 0.52468" quat="0.309383 0.0796696 -0.102434 0.942042" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.104257 0.034803 0.001" pos="0.290077 -0.243273 0.621856" quat="0.595552 -0.0193335 -0.0852383 0.798547" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.110687 0.0415348 0.001" pos="-0.203951 -0.642644 0.960449" quat="0.778646 -0.329668 -0.446329 -0.29295" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0938474 0.0420954 0.001" pos="0.403284 -0.452585 0.517545" quat="0.887204 0.142482 0.353417 -0.260124" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0848595 0.0335469 0.001" pos="-0.320003 -0.708499 0.852191" quat="0.0544135 0.0386482 0.05107 -0.996462" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.122515 0.0496316 0.001" pos="0.438683 -0.422316 0.487379" quat="0.881564 0.107087 0.446706 -0.108775" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0803074 0.0328961 0.001" pos="-0.0872397 -0.577827 0.918692" quat="0.976191 0.118356 -0.158622 0.0887762" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.124447 0.05 0.001" pos="0.292434 -0.565797 0.734837" quat="0.778716 0.44715 0.292111 0.329135" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.113369 0.0431552 0.001" pos="-0.192293 -0.416369 0.505735" quat="0.615305 0.0314307 0.113582 0.77943" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0587982 0.0263489 0.001" pos="0.201893 -0.556315 0.869708" quat="0.243274 -0.295482 -0.584581 -0.715383" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0602099 0.0226287 0.001" pos="0.0990682 -0.237734 0.713706" quat="0.909714 -0.223386 -0.240272 0.254535" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0690695 0.0301592 0.001" pos="0.124205 -0.190145 0.679412" quat="0.593686 0.182765 0.400612 0.673531" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0490861 0.0214836 0.001" pos="-0.268361 -0.659479 0.829316" quat="0.0458158 0.0167565 -0.673838 0.737267" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.107808 0.0453001 0.001" pos="-0.320554 -0.593293 0.873386" quat="-0.0182468 0.137249 0.493242 0.858803" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.102153 0.0378591 0.001" pos="0.375201 -0.491861 0.746255" quat="0.786198 0.153208 -0.566132 0.194715" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0926183 0.0323364 0.001" pos="-0.287648 -0.570666 0.845953" quat="0.364187 0.188889 -0.185979 0.892805" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.124821 0.05 0.001" pos="0.194375 -0.250801 0.727086" quat="0.969638 0.219611 -0.0267539 0.104202" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0962673 0.0365675 0.001" pos="0.171066 -0.747989 0.850428" quat="0.615352 0.131723 -0.254868 -0.734189" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0515966 0.022435 0.001" pos="-0.313196 -0.60613 0.81899" quat="0.0403585 -0.20929 -0.335516 0.917604" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.042865 0.0158509 0.001" pos="0.180554 -0.667714 0.768875" quat="0.160399 -0.311619 0.123213 -0.928431" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0559874 0.0195941 0.001" pos="0.322235 -0.484993 0.690535" quat="0.806497 -0.350713 -0.160245 -0.448201" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.113475 0.0400454 0.001" pos="0.395686 -0.798742 0.788249" quat="0.507676 -0.508316 -0.321943 -0.61663" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0846417 0.0369927 0.001" pos="0.475187 -0.684634 0.689561" quat="0.87761 0.131886 0.0143816 0.460651" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0833414 0.0354355 0.001" pos="-0.165447 -0.684739 0.92326" quat="0.723419 0.189522 -0.334348 -0.573549" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0947828 0.0383642 0.001" pos="0.433037 -0.779844 0.793793" quat="0.565683 -0.455705 -0.482708 -0.489213" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0809423 0.0286162 0.001" pos="-0.0804648 -0.518134 0.640597" quat="0.94694 -0.118624 -0.281064 0.101169" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.100975 0.031048 0.001" pos="-0.207514 -0.472484 0.897147" quat="0.816646 0.0253548 -0.172989 0.550019" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.097289 0.0316995 0.001" pos="-0.0864943 -0.711044 0.59766" quat="0.854431 -0.26746 -0.419511 -0.149745" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0799943 0.0261885 0.001" pos="-0.22611 -0.781721 0.815721" quat="0.67008 0.155796 0.188288 -0.700905" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0413185 0.0157633 0.001" pos="0.37477 -0.421793 0.55048" quat="0.888762 -0.0654995 0.449503 -0.0613093" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0868707 0.0274302 0.001" pos="0.276583 -0.632415 0.873221" quat="0.73712 0.309401 -0.559993 -0.217563" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.106775 0.0367402 0.001" pos="0.202191 -0.758931 0.84081" quat="0.65257 -0.32007 0.212014 -0.653267" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0832131 0.0298367 0.001" pos="-0.212612 -0.487344 0.866558" quat="0.787495 -0.110425 -0.254455 0.550373" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0773357 0.0256831 0.001" pos="-0.30472 -0.687085 0.837249" quat="0.020317 0.0409585 -0.486146 -0.872681" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0402515 0.017926 0.001" pos="0.13832 -0.290874 0.738552" quat="0.582425 -0.0185593 -0.0889332 0.807792" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0781853 0.0237413 0.001" pos="0.25224 -0.82017 0.749" quat="0.208895 -0.320541 -0.288456 -0.87773" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0594944 0.0244394 0.001" pos="0.214272 -0.292527 0.700807" quat="0.978263 -0.136798 0.00734325 -0.155673" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0648671 0.0221561 0.001" pos="-0.310785 -0.644095 0.783321" quat="0.0390457 -0.201717 0.00939632 0.97862" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0850076 0.0291487 0.001" pos="0.371993 -0.60081 0.615497" quat="0.729577 0.342831 -0.137024 -0.575681" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.107537 0.032435 0.001" pos="0.291395 -0.563016 0.799336" quat="0.845062 -0.237679 -0.37273 0.300752" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.121308 0.05 0.001" pos="0.215398 -0.45214 0.793266" quat="0.823149 0.196648 -0.342419 -0.408049" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0718182 0.0306857 0.001" pos="-0.122302 -0.636534 0.883109" quat="0.980958 0.0317319 -0.112703 -0.154961" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.115825 0.0437597 0.001" pos="0.141181 -0.583303 0.859544" quat="0.0200541 0.379095 -0.0381665 0.924353" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0526629 0.0186237 0.001" pos="0.31531 -0.463144 0.724795" quat="0.722939 -0.305919 -0.348172 -0.512395" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0919267 0.029897 0.001" pos="-0.131466 -0.696608 0.776788" quat="0.853444 0.0816673 -0.122365 -0.49999" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0674695 0.0235579 0.001" pos="0.225844 -0.639138 0.788829" quat="0.424379 0.548562 0.168774 0.700355" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0903595 0.0334497 0.001" pos="0.416242 -0.48051 0.565195" quat="0.889441 0.24716 0.382655 0.0371807" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0592443 0.0261587 0.001" pos="-0.257716 -0.666378 0.746005" quat="0.329202 0.281672 0.150437 -0.888626" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.056698 0.0226226 0.001" pos="0.157562 -0.691174 0.781472" quat="0.437316 -0.132102 0.144013 -0.877818" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.110076 0.0348263 0.001" pos="-0.308591 -0.592454 0.483079" quat="0.256043 0.274243 -0.121861 -0.918903" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0797626 0.0312355 0.001" pos="0.10607 -0.18724 0.716601" quat="0.56717 -0.0393252 -0.241246 0.786493" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.106761 0.0436622 0.001" pos="0.0955004 -0.372859 0.774929" quat="0.802869 0.116266 -0.412898 -0.414003" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0975233 0.0418597 0.001" pos="0.0500129 -0.359079 0.799345" quat="0.662106 -0.139732 -0.330346 -0.657998" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.110905 0.0387109 0.001" pos="0.121346 -0.36617 0.773165" quat="0.844716 0.202442 -0.380669 -0.317118" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0553904 0.0190717 0.001" pos="0.37708 -0.44743 0.572166" quat="0.902 0.0683548 0.426255 -0.00557179" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0720496 0.0320989 0.001" pos="-0.323654 -0.56813 0.83761" quat="0.324138 -0.0428655 0.0179082 0.944868" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.104584 0.043214 0.001" pos="0.223374 -0.249373 0.717011" quat="0.862555 0.212685 0.108543 0.446075" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0525996 0.0199366 0.001" pos="-0.15113 -0.578011 0.918751" quat="0.932468 -0.123183 -0.22143 0.257485" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0594753 0.0265125 0.001" pos="0.407511 -0.440728 0.653856" quat="0.801333 0.357755 -0.475005 -0.0651727" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0689624 0.022072 0.001" pos="0.180441 -0.250602 0.753659" quat="0.542142 -0.587803 -0.475239 -0.367038" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.109986 0.0482728 0.001" pos="0.234593 -0.27262 0.753759" quat="0.805664 -0.418551 -0.405848 -0.104914" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.113716 0.0407517 0.001" pos="-0.331259 -0.626393 0.75471" quat="0.198461 0.15603 0.362135 -0.897288" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0836526 0.0255938 0.001" pos="-0.255159 -0.503753 0.834643" quat="0.553249 0.192026 0.101106 0.804251" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.104824 0.0425027 0.001" pos="0.300495 -0.31879 0.516589" quat="0.750841 -0.198454 0.209954 0.593947" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.106692 0.0364086 0.001" pos="-0.235642 -0.539809 0.645767" quat="0.206573 -0.548208 -0.226189 -0.778225" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0622547 -0.295961 0.3" quat="0.974793 0 0 -0.223111" material="board"/>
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
    <body name="avocado" pos="0.0477453 -0.335961 0.5565" quat="0.998574 -0.0307933 -0.0435982 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0194701 0.0194701 0.0322967" pos="0 0 -0.00126041" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.018531 0.018531 0.0318996" pos="0 0 0.00165752" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0315571 0.000362372 0.00121004 0.0531747" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000362372 0.00121004 0.0531747 0.00144949 0.00484015 0.0747923" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00144949 0.00484015 0.0747923 0.00326135 0.0108903 0.0964099" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0369605 0.0105133 0.520725" xyaxes="-0.999088 -0.0426972 0 -0.00300875 0.0704029 0.997514" fovy="69.4"/>
  </worldbody>
</mujoco>
