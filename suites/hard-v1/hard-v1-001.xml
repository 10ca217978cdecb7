<mujoco model="hard-v1-001">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.250052" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.250052 -0.106409 -0.48526 0.424205" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.106409 -0.48526 0.424205 -0.20255 -0.389566 0.481975" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.20255 -0.389566 0.481975 -0.296282 -0.358923 0.521668" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.20255 -0.389566 0.481975 -0.249714 -0.290843 0.493494" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.20255 -0.389566 0.481975 -0.227745 -0.334073 0.559087" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.106409 -0.48526 0.424205 -0.136001 -0.402575 0.547047" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.136001 -0.402575 0.547047 -0.138285 -0.334001 0.607866" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.136001 -0.402575 0.547047 -0.18554 -0.3968 0.632025" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.136001 -0.402575 0.547047 -0.190519 -0.375384 0.619121" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.250052 0.0275317 -0.604476 0.38115" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.0069282" fromto="0.0275317 -0.604476 0.38115 0.0735115 -0.616577 0.499636" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.0735115 -0.616577 0.499636 0.107275 -0.606739 0.570834" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.0735115 -0.616577 0.499636 0.129055 -0.620575 0.559356" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.0275317 -0.604476 0.38115 -0.00279297 -0.708767 0.418441" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.00279297 -0.708767 0.418441 -0.0314875 -0.771529 0.467375" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.00279297 -0.708767 0.418441 -0.0372148 -0.765656 0.455484" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.0275317 -0.604476 0.38115 0.0111673 -0.707078 0.400836" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.0111673 -0.707078 0.400836 -0.0255789 -0.778806 0.418309" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.0111673 -0.707078 0.400836 -0.00268026 -0.771013 0.380191" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.0111673 -0.707078 0.400836 0.0266382 -0.770808 0.412983" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.250052 0.042601 -0.484128 0.409403" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.042601 -0.484128 0.409403 0.11675 -0.461521 0.473866" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.11675 -0.461521 0.473866 0.141905 -0.416172 0.531424" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.11675 -0.461521 0.473866 0.177999 -0.433414 0.492136" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.042601 -0.484128 0.409403 0.0420389 -0.406015 0.471698" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.0420389 -0.406015 0.471698 0.0223201 -0.364216 0.53456" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.0420389 -0.406015 0.471698 0.0222487 -0.341875 0.489142" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.0420389 -0.406015 0.471698 0.0640204 -0.366666 0.513683" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.042601 -0.484128 0.409403 0.0239395 -0.409392 0.512961" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.0239395 -0.409392 0.512961 -0.00321386 -0.371663 0.584772" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.0239395 -0.409392 0.512961 -0.00251379 -0.3951 0.598319" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.003" fromto="0.01 -0.5 0.250052 -0.0047459 -0.333275 0.677036" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.122219 0.05 0.001" pos="-0.253246 -0.274381 0.558348" quat="0.454403 -0.165008 0.0604539 0.87329" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.102133 0.031976 0.001" pos="-0.0504927 -0.496712 0.619505" quat="0.527846 -0.0135939 -0.250622 -0.811408" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0624774 0.0221886 0.001" pos="-0.28551 -0.289017 0.533869" quat="0.354663 0.0378326 0.540175 0.762229" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0572682 0.0215136 0.001" pos="0.121115 -0.441836 0.593641" quat="0.246665 -0.55337 -0.0679743 -0.792665" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0518387 0.0181279 0.001" pos="0.188066 -0.61008 0.529775" quat="0.965848 -0.0925947 0.219306 0.102314" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.120643 0.0387439 0.001" pos="0.0783185 -0.583203 0.676903" quat="0.365842 0.440125 -0.317755 0.755963" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0770796 0.0281524 0.001" pos="-0.333769 -0.28462 0.5204" quat="0.0933531 0.13793 -0.171866 0.970939" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0996227 0.0315105 0.001" pos="0.174915 -0.383628 0.515356" quat="0.991073 -0.118883 -0.0251037 -0.0548739" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0559976 0.019215 0.001" pos="0.0512904 -0.378806 0.624803" quat="0.916932 0.13495 -0.373623 0.0378134" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0925503 0.0393853 0.001" pos="0.0279999 -0.841463 0.439105" quat="0.868742 -0.0545232 0.0619407 -0.488342" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.112737 0.0453707 0.001" pos="-0.137917 -0.765324 0.411119" quat="0.0932353 0.131134 -0.0743838 -0.984164" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0901696 0.0349292 0.001" pos="-0.27322 -0.452574 0.615841" quat="0.263009 0.118203 -0.133568 -0.948163" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0619609 0.0248498 0.001" pos="-0.0755487 -0.393546 0.589154" quat="0.119983 -0.0738671 0.141127 -0.979914" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0894934 0.0284279 0.001" pos="2.47975e-05 -0.449418 0.646539" quat="0.680799 -0.148054 -0.425402 -0.577603" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0430915 0.0160203 0.001" pos="0.167667 -0.660884 0.543262" quat="0.89992 0.149915 0.087284 -0.400064" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0668111 0.0228886 0.001" pos="-0.255791 -0.369765 0.604047" quat="0.130419 -0.175726 -0.256663 0.941401" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.103458 0.0350766 0.001" pos="-0.346465 -0.303534 0.445491" quat="0.0166669 -0.200903 -0.184768 0.961884" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0507729 0.0181985 0.001" pos="-0.0492547 -0.800595 0.363285" quat="0.366562 0.405473 0.219731 -0.808048" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0822069 0.0281054 0.001" pos="-0.315952 -0.298664 0.538718" quat="0.0870006 -0.196784 -0.577312 0.787666" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.10851 0.0464569 0.001" pos="-0.301217 -0.409183 0.594385" quat="0.00291507 0.143389 -0.321519 -0.935979" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0442721 0.0161761 0.001" pos="-0.152402 -0.418643 0.676048" quat="0.878111 -0.0919606 -0.396581 -0.25137" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0885603 0.0313353 0.001" pos="-0.000632138 -0.28603 0.404984" quat="0.48518 -0.392593 0.234354 0.745352" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0577768 0.022805 0.001" pos="0.000659307 -0.340708 0.424201" quat="0.381323 -0.369838 0.21448 0.819641" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0545171 0.017242 0.001" pos="0.0328377 -0.807465 0.354243" quat="0.737371 -0.0295509 0.586355 -0.334063" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0671661 0.0299028 0.001" pos="0.0577666 -0.390603 0.592036" quat="0.566562 -0.375436 -0.466393 -0.566156" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0898074 0.0338811 0.001" pos="-0.203746 -0.271818 0.609976" quat="0.657423 -0.0685223 -0.0118429 0.750306" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0474922 0.0211196 0.001" pos="-0.0534216 -0.769235 0.364182" quat="0.104221 0.218367 -0.235668 -0.94123" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0578666 0.0238173 0.001" pos="-0.101426 -0.783893 0.451819" quat="0.078595 0.113099 -0.086174 -0.986715" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.122023 0.05 0.001" pos="-0.155957 -0.218256 0.54775" quat="0.679189 0.547442 0.339839 0.351451" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.114486 0.0492366 0.001" pos="-0.215457 -0.260077 0.577065" quat="0.580682 0.141557 0.349725 0.721431" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0665508 0.0239522 0.001" pos="-0.0919325 -0.778244 0.378856" quat="0.123899 0.207346 0.249118 -0.937868" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0490347 0.016269 0.001" pos="-0.302869 -0.294331 0.466489" quat="0.0539353 -0.206674 -0.0116678 0.976852" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0778943 0.0327334 0.001" pos="-0.0908288 -0.762747 0.366286" quat="0.0320801 0.258936 -0.156658 -0.952566" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.08159 0.0288467 0.001" pos="0.182408 -0.41573 0.573395" quat="0.786967 -0.152269 -0.593651 0.0712402" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.120927 0.0454492 0.001" pos="-0.162032 -0.738169 0.501759" quat="0.133075 0.152178 -0.177784 0.963081" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0467788 0.0172982 0.001" pos="-0.143401 -0.425523 0.660072" quat="0.558831 -0.670549 -0.069554 -0.482944" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0949695 0.0292212 0.001" pos="-0.134796 -0.782458 0.409494" quat="0.0191329 0.0396022 -0.00999549 -0.998982" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0966698 0.0305039 0.001" pos="-0.132913 -0.314888 0.677032" quat="0.729185 0.403295 -0.0701685 0.548378" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.118661 0.0417549 0.001" pos="0.119696 -0.389649 0.612264" quat="0.905663 -0.147685 -0.380426 -0.115064" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0735712 0.022741 0.001" pos="0.182786 -0.345228 0.498857" quat="0.692012 0.219424 0.157445 0.669465" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0615163 0.0192032 0.001" pos="0.0355958 -0.741907 0.486959" quat="0.798364 -0.387127 -0.323764 -0.328519" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.100803 0.0404092 0.001" pos="-0.0598945 -0.836879 0.42815" quat="0.3689 -0.055021 -0.0665916 -0.925446" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.101807 0.0384003 0.001" pos="0.130073 -0.35081 0.554084" quat="0.909665 0.295481 -0.180003 0.229782" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0447482 0.0170275 0.001" pos="0.123621 -0.360727 0.51872" quat="0.584738 -0.07124 0.0839036 0.80372" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0601459 0.023602 0.001" pos="0.0806421 -0.307691 0.480972" quat="0.841873 -0.373331 -0.139157 0.364017" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0790598 0.0251578 0.001" pos="0.0570034 -0.81433 0.335583" quat="0.743669 0.330276 0.344621 -0.468093" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0696457 0.0279431 0.001" pos="-0.0945545 -0.721789 0.456903" quat="-0.0288739 0.133856 0.5902 0.795558" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0445937 0.015 0.001" pos="-0.326879 -0.394407 0.558494" quat="0.449463 -0.203163 -0.322189 -0.808024" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.104671 0.0368094 0.001" pos="-0.383661 -0.381838 0.443176" quat="0.08603 0.357098 -0.0442953 -0.929041" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.116562 0.0370815 0.001" pos="-0.208296 -0.232673 0.393593" quat="0.722074 0.298014 0.591863 0.198732" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.121237 0.0429663 0.001" pos="-0.126711 -0.302315 0.71057" quat="0.714764 0.452719 -0.068632 0.528628" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0886536 0.0331175 0.001" pos="-0.0638669 -0.846999 0.404219" quat="0.488796 0.323397 0.0894107 -0.805294" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0915231 0.0398289 0.001" pos="-0.16509 -0.299205 0.65918" quat="0.747498 0.079207 -0.174157 0.636115" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0734126 0.0267661 0.001" pos="-0.348892 -0.376985 0.457598" quat="0.041529 0.368679 -0.115785 -0.921382" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0623169 0.0233151 0.001" pos="-0.247934 -0.387166 0.572848" quat="0.0598431 0.163232 0.188492 -0.966563" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0482125 0.0168806 0.001" pos="-0.0490641 -0.814388 0.426199" quat="0.533474 0.252322 0.199943 -0.782152" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.067813 0.023147 0.001" pos="0.0333446 -0.384399 0.584213" quat="-0.119988 -0.567715 0.281066 -0.764398" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0567083 0.0239918 0.001" pos="-0.0934017 -0.752056 0.450519" quat="0.0126018 0.00418358 -0.215041 -0.976515" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0767414 0.0266696 0.001" pos="0.0104197 -0.474143 0.643056" quat="0.618246 -0.43389 0.0634145 -0.652296" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.114091 0.0367889 0.001" pos="0.15495 -0.743689 0.571526" quat="0.790154 0.0190423 -0.107403 -0.603124" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0778911 0.0345543 0.001" pos="0.192982 -0.641092 0.560691" quat="0.935467 -0.293658 0.109611 -0.163256" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0947266 0.0422974 0.001" pos="-0.0768795 -0.77888 0.330446" quat="0.328199 0.288752 0.404114 -0.803492" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0651189 0.0265346 0.001" pos="-0.295962 -0.297666 0.538111" quat="0.189087 -0.196271 -0.267131 0.924319" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.078461 0.0274206 0.001" pos="0.198853 -0.604536 0.552298" quat="0.974082 -0.202709 0.0951629 0.0319045" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0752268 0.0291161 0.001" pos="0.148164 -0.34531 0.489094" quat="0.946796 -0.264328 0.10114 0.153231" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0476799 0.0205999 0.001" pos="-0.214538 -0.319892 0.602613" quat="0.37952 -0.405415 -0.419865 0.717856" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0566834 0.0172151 0.001" pos="0.0203514 -0.7964 0.504623" quat="0.726575 0.560239 -0.397684 0.00826959" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0573305 0.0254751 0.001" pos="0.0161478 -0.824142 0.465715" quat="0.813569 -0.397487 0.181772 -0.383494" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0607033 0.0264651 0.001" pos="-0.0270234 -0.824281 0.417503" quat="0.697038 0.110853 0.29335 -0.644822" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0818412 0.0356549 0.001" pos="0.249166 -0.494451 0.488477" quat="0.939954 0.126858 -0.0326449 -0.315164" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0910056 0.0287666 0.001" pos="-0.222464 -0.276361 0.58351" quat="0.244734 -0.206414 -0.328629 0.888539" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0888034 0.0356727 0.001" pos="0.0701898 -0.436305 0.659894" quat="0.891101 -0.236935 -0.255549 -0.290682" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.120432 0.05 0.001" pos="-0.292013 -0.227364 0.505941" quat="0.5119 -0.026235 0.342956 0.78718" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0927942 0.0383572 0.001" pos="-0.335064 -0.273971 0.468022" quat="0.412456 -0.385869 -0.155933 0.810352" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0654792 0.0230064 0.001" pos="-0.0258028 -0.825256 0.385374" quat="0.412279 -0.0649698 0.532134 -0.73664" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0834715 0.0352341 0.001" pos="0.154227 -0.348012 0.483633" quat="0.973886 0.141819 0.149818 0.0948023" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0940927 0.0388363 0.001" pos="-0.162558 -0.259859 0.502288" quat="0.83367 -0.271811 -0.225098 0.424787" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.108446 0.0431082 0.001" pos="-0.0324897 -0.506501 0.639885" quat="0.595911 -0.140452 -0.11858 -0.78173" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0995873 0.0399628 0.001" pos="0.100788 -0.295401 0.437891" quat="0.741645 -0.385826 0.0633029 0.545063" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0628013 0.0197496 0.001" pos="-0.041821 -0.324011 0.452804" quat="0.227616 -0.162702 0.347742 0.894871" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0958882 0.0419694 0.001" pos="-0.0533593 -0.73278 0.546995" quat="0.171568 0.579485 -0.152441 0.781999" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0955816 0.0310099 0.001" pos="-0.314816 -0.356256 0.626924" quat="0.0280515 0.623508 -0.00183803 0.781311" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0734728 0.0295534 0.001" pos="-0.209655 -0.443562 0.672159" quat="0.621868 -0.0716404 -0.405246 -0.666276" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0750183 0.0288743 0.001" pos="-0.013361 -0.827192 0.426952" quat="0.636455 -0.0870357 -0.243053 -0.726826" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0524113 0.0206034 0.001" pos="-0.275348 -0.292279 0.536032" quat="0.241573 -0.297599 -0.346733 0.856069" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0413038 0.0178538 0.001" pos="-0.142761 -0.44014 0.624585" quat="0.704214 -0.407809 -0.105409 -0.571545" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0603594 0.0205056 0.001" pos="-0.189487 -0.305967 0.565495" quat="0.391008 -0.0518267 0.28278 0.874335" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0449543 0.0154152 0.001" pos="0.192358 -0.441379 0.54006" quat="0.958303 -0.18721 -0.117702 -0.180982" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.103759 0.0383831 0.001" pos="0.120737 -0.505747 0.502768" quat="0.785097 0.266904 0.191802 0.524973" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0475057 0.0205919 0.001" pos="0.138907 -0.680354 0.574548" quat="0.736525 0.192551 -0.314342 -0.567137" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0631097 0.0202585 0.001" pos="0.187529 -0.619151 0.51175" quat="0.948456 -0.21101 0.229851 0.0554541" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0907873 0.0330673 0.001" pos="0.159795 -0.51525 0.562936" quat="0.854847 -0.132175 -0.0337403 0.500627" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0697897 0.0291639 0.001" pos="0.0483375 -0.419201 0.58467" quat="0.748841 0.228204 -0.607869 -0.132875" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.104053 0.0373014 0.001" pos="-0.19367 -0.255178 0.561498" quat="0.793757 0.0253051 -0.376822 0.476776" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0734182 0.0231013 0.001" pos="0.0674124 -0.66408 0.622427" quat="0.380576 -0.378361 -0.00206298 -0.843801" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0802339 0.032361 0.001" pos="0.0212699 -0.819202 0.502723" quat="0.860107 -0.225703 -0.200944 -0.410969" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.113979 0.0438246 0.001" pos="0.00837867 -0.859954 0.391559" quat="0.765153 -0.217117 0.392775 -0.461658" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0820512 0.0267805 0.001" pos="0.171967 -0.558875 0.520574" quat="0.844172 0.444518 0.221058 0.202264" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0691907 0.0209008 0.001" pos="-0.221458 -0.331194 0.599587" quat="0.438225 -0.105851 -0.101215 0.886854" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0554827 0.0213324 0.001" pos="-0.287965 -0.321192 0.465435" quat="0.524024 -0.140684 0.341372 0.76751" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0941347 0.0350329 0.001" pos="-0.301533 -0.271972 0.513154" quat="0.342954 -0.178153 0.0223308 0.922033" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0643112 0.0268954 0.001" pos="-0.0567884 -0.775551 0.328928" quat="0.292702 0.24586 0.538177 -0.751161" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0409298 0.015924 0.001" pos="0.00338272 -0.443887 0.625024" quat="0.74238 0.0398216 -0.35208 -0.568618" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0880481 0.0274796 0.001" pos="-0.103048 -0.374275 0.589476" quat="0.104912 0.0345464 0.655115 0.747411" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0623807 0.0216002 0.001" pos="-0.190017 -0.354492 0.623488" quat="0.857279 -0.0941149 -0.462928 -0.204728" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0783963 0.0343842 0.001" pos="0.0889747 -0.586671 0.630499" quat="0.265453 0.518636 -0.0718874 0.809558" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.103298 0.0352465 0.001" pos="-0.229924 -0.504571 0.652271" quat="0.558356 0.0253522 -0.189905 -0.807175" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0829638 0.0313476 0.001" pos="-0.0508356 -0.814812 0.505845" quat="0.5637 -0.230942 -0.564301 -0.557201" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.123844 0.045607 0.001" pos="0.154034 -0.803724 0.448093" quat="0.944496 -0.266585 -0.0895651 -0.169818" material="leaf"/>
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
    <body name="avocado" pos="-0.0188336 -0.347022 0.550281" quat="0.996871 -0.0778089 0.0138945 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0211995 0.0211995 0.0276569" pos="0 0 -0.00408228" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0176978 0.0176978 0.0263707" pos="0 0 0.00536848" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0297392 0.00117124 -0.000679169 0.0623908" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00117124 -0.000679169 0.0623908 0.00468495 -0.00271668 0.0950423" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00468495 -0.00271668 0.0950423 0.0105411 -0.00611252 0.127694" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0458346 -0.0829623 0.56802" xyaxes="-0.994813 -0.101723 0 0.00678273 -0.0663327 0.997775" fovy="69.4"/>
  </worldbody>
</mujoco>
