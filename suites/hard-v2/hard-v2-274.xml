<mujoco model="hard-v2-274">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.287349" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.287349 -0.0841154 -0.433218 0.520511" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0841154 -0.433218 0.520511 -0.123267 -0.280414 0.638271" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.123267 -0.280414 0.638271 -0.138902 -0.264446 0.682204" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.123267 -0.280414 0.638271 -0.125366 -0.250757 0.650914" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.0841154 -0.433218 0.520511 -0.084373 -0.370291 0.6852" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="-0.084373 -0.370291 0.6852 -0.0769198 -0.293898 0.753738" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.084373 -0.370291 0.6852 -0.112061 -0.373534 0.813438" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.287349 -0.0728743 -0.577281 0.534624" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0728743 -0.577281 0.534624 -0.0925433 -0.579941 0.700715" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.0925433 -0.579941 0.700715 -0.128175 -0.637582 0.807607" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.0925433 -0.579941 0.700715 -0.0694073 -0.558741 0.819529" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.0925433 -0.579941 0.700715 -0.143971 -0.578004 0.789242" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.0728743 -0.577281 0.534624 -0.0770759 -0.577385 0.738296" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.0770759 -0.577385 0.738296 -0.0623619 -0.625248 0.851866" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.0770759 -0.577385 0.738296 -0.137189 -0.601613 0.845363" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="-0.0728743 -0.577281 0.534624 -0.123484 -0.54711 0.693338" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.123484 -0.54711 0.693338 -0.159783 -0.497575 0.781054" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.123484 -0.54711 0.693338 -0.191162 -0.527113 0.778203" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.123484 -0.54711 0.693338 -0.15478 -0.494282 0.795456" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.287349 0.0648062 -0.586639 0.43685" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="0.0648062 -0.586639 0.43685 0.171424 -0.63115 0.495737" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.006" fromto="0.171424 -0.63115 0.495737 0.259897 -0.638951 0.512815" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="0.171424 -0.63115 0.495737 0.232975 -0.626691 0.564773" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00848528" fromto="0.0648062 -0.586639 0.43685 0.125439 -0.700808 0.490985" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="0.125439 -0.700808 0.490985 0.163148 -0.739489 0.570127" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="0.125439 -0.700808 0.490985 0.148877 -0.763926 0.563781" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.012" fromto="0.01 -0.5 0.287349 0.0546079 -0.499094 0.441786" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="0.0546079 -0.499094 0.441786 0.11171 -0.531111 0.517613" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.11171 -0.531111 0.517613 0.150783 -0.563228 0.557185" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.11171 -0.531111 0.517613 0.178069 -0.549913 0.543716" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.11171 -0.531111 0.517613 0.126309 -0.53794 0.577356" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="0.0546079 -0.499094 0.441786 0.0363594 -0.513483 0.551683" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.0363594 -0.513483 0.551683 0.0145421 -0.541309 0.628307" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.0363594 -0.513483 0.551683 0.01715 -0.551106 0.619279" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="0.0546079 -0.499094 0.441786 0.0361431 -0.496736 0.552299" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.0361431 -0.496736 0.552299 0.0665957 -0.500603 0.6188" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="0.0361431 -0.496736 0.552299 -0.00763583 -0.484704 0.621755" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="0.0361431 -0.496736 0.552299 0.0549318 -0.473795 0.625956" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.012" fromto="0.01 -0.5 0.287349 0.0274364 -0.460619 0.493572" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.0069282" fromto="0.0274364 -0.460619 0.493572 0.0938669 -0.466604 0.641385" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="0.0938669 -0.466604 0.641385 0.10129 -0.443114 0.740813" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="0.0938669 -0.466604 0.641385 0.158587 -0.438893 0.711053" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.0069282" fromto="0.0274364 -0.460619 0.493572 0.0520426 -0.3537 0.571657" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.004" fromto="0.0520426 -0.3537 0.571657 0.0355703 -0.281378 0.604476" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.004" fromto="0.0520426 -0.3537 0.571657 0.0608461 -0.266084 0.595203" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.004" fromto="0.0520426 -0.3537 0.571657 0.0625649 -0.258659 0.600474" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.0069282" fromto="0.0274364 -0.460619 0.493572 0.0830349 -0.401763 0.597538" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.004" fromto="0.0830349 -0.401763 0.597538 0.101672 -0.338258 0.656069" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.004" fromto="0.0830349 -0.401763 0.597538 0.123286 -0.398842 0.679505" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.004" fromto="0.0830349 -0.401763 0.597538 0.104742 -0.386767 0.697913" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.003" fromto="0.10129 -0.443114 0.740813 0.0376077 -0.349182 0.735076" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.107616 0.0356353 0.001" pos="0.195973 -0.554023 0.656341" quat="0.320252 0.496538 0.0789364 0.802906" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0827378 0.0256145 0.001" pos="-0.0574835 -0.7008 0.831249" quat="0.922192 -0.105826 -0.0897225 -0.360989" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0909651 0.0408272 0.001" pos="0.201809 -0.682592 0.64779" quat="0.488199 -0.352183 -0.286299 -0.745428" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0783629 0.0285737 0.001" pos="-0.123274 -0.539754 0.852998" quat="0.802162 0.198289 -0.549372 -0.124129" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0717566 0.031497 0.001" pos="-0.0572985 -0.346403 0.807872" quat="0.754706 -0.245071 -0.504757 -0.339969" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.117108 0.0355861 0.001" pos="-0.00970298 -0.177147 0.526504" quat="0.379772 -0.287607 0.0701118 0.876436" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0676169 0.0294865 0.001" pos="-0.228492 -0.485333 0.766264" quat="0.106434 -0.0754054 -0.163367 0.977904" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.114323 0.0479653 0.001" pos="0.161909 -0.24458 0.59034" quat="0.844748 -0.138913 0.224262 0.46563" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0889852 0.0348812 0.001" pos="0.0299808 -0.570625 0.806028" quat="0.804137 0.592126 -0.0512044 -0.0112986" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0529788 0.0206393 0.001" pos="0.124705 -0.515083 0.693989" quat="0.795519 -0.284957 -0.0819955 -0.528418" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0644724 0.0228013 0.001" pos="0.161694 -0.356505 0.704856" quat="0.790207 -0.503196 -0.210546 -0.279352" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.080291 0.0302385 0.001" pos="0.00263375 -0.522157 0.761502" quat="0.96272 -0.0948562 -0.0170778 0.252748" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0977157 0.035227 0.001" pos="0.114531 -0.247908 0.685642" quat="0.793712 -0.334978 -0.507307 -0.0212075" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0971942 0.0317566 0.001" pos="0.258032 -0.731063 0.574649" quat="0.785722 -0.214607 0.0283854 -0.579464" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0763339 0.0260737 0.001" pos="0.203203 -0.473201 0.553082" quat="0.864064 0.259478 -0.0101188 0.431233" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0528353 0.0182537 0.001" pos="0.0499132 -0.562293 0.635634" quat="0.533997 -0.339394 0.154613 -0.758785" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.108358 0.0357884 0.001" pos="0.0998292 -0.506081 0.703714" quat="0.717573 0.0617718 -0.3341 -0.607988" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0857573 0.0316337 0.001" pos="-0.0283515 -0.408638 0.555904" quat="0.380873 -0.309911 -0.415313 0.765772" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0764763 0.031986 0.001" pos="-0.234977 -0.530199 0.820876" quat="0.244189 -0.0449327 -0.407278 -0.878907" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0434123 0.0168931 0.001" pos="0.113383 -0.741322 0.596883" quat="0.0711292 0.485171 0.0253533 0.871152" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.107206 0.0436397 0.001" pos="-0.0814617 -0.26268 0.624841" quat="0.0156527 0.130645 0.622797 0.771239" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.115912 0.0377074 0.001" pos="0.28079 -0.696925 0.551716" quat="0.990326 -0.0520655 -0.00809096 0.128371" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.108797 0.0469042 0.001" pos="-0.187341 -0.388025 0.735467" quat="0.604404 -0.105453 0.119374 0.780593" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.061003 0.0234227 0.001" pos="-0.111185 -0.446579 0.750496" quat="0.802537 0.240649 0.178414 0.515936" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0793271 0.0317925 0.001" pos="0.177611 -0.3269 0.69599" quat="0.923994 -0.180255 -0.0539153 0.332921" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0556291 0.0225513 0.001" pos="-0.192701 -0.635903 0.821171" quat="0.22867 0.195532 -0.180292 -0.936468" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.109484 0.0476957 0.001" pos="0.112486 -0.668535 0.648472" quat="0.543649 0.215542 -0.501808 0.637319" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0697686 0.0218449 0.001" pos="-0.16635 -0.454542 0.808684" quat="0.77582 -0.132183 -0.360633 0.500574" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0500398 0.0177434 0.001" pos="0.168984 -0.578647 0.59136" quat="0.62667 -0.420591 -0.271023 -0.59744" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.080286 0.0342838 0.001" pos="-0.156507 -0.291605 0.820314" quat="0.449751 0.233013 0.243272 0.827193" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0497024 0.0167766 0.001" pos="0.196627 -0.523554 0.570542" quat="0.73938 0.588176 0.0635613 0.321445" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0857462 0.0343458 0.001" pos="0.145332 -0.629856 0.54564" quat="0.800181 -0.0355098 -0.0178199 -0.598442" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0853228 0.0377 0.001" pos="0.23629 -0.760358 0.508359" quat="0.969011 0.0531097 0.139557 -0.196778" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0940264 0.0363653 0.001" pos="-0.212976 -0.505595 0.755321" quat="0.365821 0.0312036 0.27175 0.889581" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0460288 0.0179583 0.001" pos="-0.186865 -0.652039 0.79918" quat="0.111941 0.0814377 -0.100023 -0.985308" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0528397 0.0194625 0.001" pos="0.0438997 -0.599447 0.580366" quat="0.796803 0.036675 0.0633252 -0.599791" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0680843 0.0215344 0.001" pos="-0.125105 -0.64677 0.831883" quat="0.783125 0.0159584 -0.338306 -0.521544" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0819445 0.0276268 0.001" pos="0.297206 -0.68847 0.583894" quat="0.843841 0.0529745 -0.456915 -0.276322" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.11205 0.0482223 0.001" pos="-0.218522 -0.190102 0.594274" quat="0.0571851 -0.358329 -0.623322 0.692676" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0800115 0.035122 0.001" pos="0.234956 -0.461185 0.665192" quat="0.923113 -0.321112 0.209479 -0.029465" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0568727 0.0177399 0.001" pos="-0.118156 -0.522045 0.823269" quat="0.813237 -0.00200671 -0.330855 0.478724" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0565254 0.0234067 0.001" pos="0.0966309 -0.286771 0.61063" quat="0.658475 -0.228867 0.136615 0.703823" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0718535 0.026978 0.001" pos="-0.167206 -0.553256 0.847297" quat="0.675309 -0.0349775 -0.538671 -0.502562" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.100499 0.0311253 0.001" pos="-0.130926 -0.566666 0.924027" quat="0.418423 0.167648 -0.434064 0.780003" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0913979 0.0334436 0.001" pos="-0.0789207 -0.273945 0.793204" quat="0.696997 0.337378 0.0680768 0.629076" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.10603 0.0388697 0.001" pos="-0.0851963 -0.549627 0.847971" quat="0.706118 0.505654 -0.475502 0.140036" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0729911 0.0271126 0.001" pos="0.0221634 -0.61357 0.858978" quat="0.946046 0.305089 -0.0834919 0.0703267" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0782307 0.0283895 0.001" pos="0.303535 -0.646347 0.59487" quat="0.833364 -0.198847 -0.488864 -0.164245" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0547091 0.0174185 0.001" pos="0.115493 -0.458716 0.598476" quat="0.949371 -0.046339 0.0171173 0.310248" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0666712 0.0261827 0.001" pos="0.00516776 -0.587067 0.863788" quat="0.957348 0.102655 -0.163028 0.215334" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0983844 0.0368407 0.001" pos="-0.00577809 -0.430679 0.775997" quat="0.0305293 0.164083 0.152966 0.974036" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0686547 0.0260441 0.001" pos="-0.038159 -0.369885 0.852468" quat="0.943959 0.225053 -0.228622 0.0776119" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.122293 0.0430512 0.001" pos="-0.118938 -0.535804 0.614378" quat="0.0029455 -0.000893725 0.396493 0.918033" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0776182 0.0276693 0.001" pos="-0.239785 -0.521395 0.748621" quat="0.0404693 -0.00341576 0.434117 -0.89994" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.10498 0.0331306 0.001" pos="-0.193628 -0.181311 0.581268" quat="0.354547 -0.299363 0.0695486 0.883086" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0452806 0.018886 0.001" pos="0.00296293 -0.469864 0.655578" quat="0.00296904 0.266943 0.122145 0.955936" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0717405 0.0315371 0.001" pos="0.180584 -0.470644 0.737362" quat="0.935661 -0.304008 -0.081583 -0.15957" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.108125 0.0373044 0.001" pos="0.241912 -0.610368 0.457524" quat="0.868999 0.0640216 0.379909 -0.3105" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0599181 0.0200046 0.001" pos="0.0311014 -0.425653 0.693646" quat="0.123736 0.219108 0.534959 0.806536" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.119461 0.0432366 0.001" pos="-0.0623549 -0.425513 0.823079" quat="0.721061 -0.0970606 -0.131206 0.673376" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.101937 0.0366655 0.001" pos="-0.231427 -0.65393 0.7742" quat="0.226358 0.271233 -0.592687 -0.723821" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0474147 0.0179143 0.001" pos="0.129437 -0.341787 0.653113" quat="0.806774 0.155583 0.0539263 0.567451" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.089406 0.0387297 0.001" pos="0.0652124 -0.534892 0.760389" quat="0.48731 -0.318238 0.0218211 -0.812882" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0798642 0.0240089 0.001" pos="-0.0986944 -0.516338 0.847164" quat="0.876699 0.191898 -0.441003 0.00949208" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0646158 0.0226275 0.001" pos="-0.124228 -0.579011 0.860895" quat="0.191068 0.32472 0.0445075 0.92524" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0710503 0.0247186 0.001" pos="-0.0908326 -0.476592 0.827066" quat="0.565591 -0.244136 -0.40522 0.675501" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.113905 0.03676 0.001" pos="-0.275073 -0.521595 0.781715" quat="0.0629027 -0.0313999 -0.135721 -0.98825" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.120368 0.05 0.001" pos="0.174788 -0.536561 0.798726" quat="0.750698 -0.129694 -0.368802 -0.532557" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0838129 0.0302278 0.001" pos="0.222835 -0.50668 0.594263" quat="0.827455 -0.424155 -0.319933 0.181804" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.064695 0.0264332 0.001" pos="0.00556373 -0.511222 0.676089" quat="0.380095 -0.214001 -0.364232 -0.82284" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.119508 0.0496338 0.001" pos="-0.191217 -0.307802 0.80092" quat="0.184274 0.227813 -0.433568 0.852152" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0587267 0.0197837 0.001" pos="-0.193725 -0.617933 0.804584" quat="0.205006 0.0202061 0.631092 -0.747855" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.117472 0.0402558 0.001" pos="0.0495883 -0.229192 0.60553" quat="0.53993 0.126896 0.48732 0.674457" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.105815 0.0393026 0.001" pos="0.0162125 -0.36036 0.748905" quat="0.312494 0.230012 0.392714 0.833797" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0530392 0.0227141 0.001" pos="0.158401 -0.524862 0.606207" quat="0.7894 0.00346493 -0.541276 0.289579" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0535399 0.0181859 0.001" pos="-0.0376724 -0.430223 0.598806" quat="0.478786 0.0109735 0.19853 0.855119" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0462809 0.0192542 0.001" pos="0.0312334 -0.593895 0.605075" quat="0.760441 0.0917781 -0.0566005 -0.640392" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.106789 0.0479987 0.001" pos="0.0194939 -0.575855 0.608696" quat="0.143513 -0.252762 0.119394 -0.949347" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0757392 0.0338055 0.001" pos="0.207814 -0.510143 0.603693" quat="0.740375 0.515853 -0.0477061 0.428327" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0706918 0.0234268 0.001" pos="0.19365 -0.5612 0.588188" quat="0.634632 0.106106 -0.355496 0.677942" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0842449 0.0296118 0.001" pos="0.0354866 -0.539591 0.688029" quat="0.546677 -0.626261 -0.0529345 -0.553299" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0427271 0.015 0.001" pos="0.140493 -0.358254 0.689691" quat="0.898322 -0.20705 -0.32208 -0.215435" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0961393 0.0431663 0.001" pos="0.0265134 -0.436369 0.70629" quat="0.250311 -0.333774 -0.18523 -0.889736" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0779136 0.0312824 0.001" pos="-0.0652182 -0.500813 0.623406" quat="0.154257 0.128062 0.258948 0.944855" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.114397 0.0443668 0.001" pos="-0.0668732 -0.490679 0.870853" quat="0.924798 0.0613105 -0.371662 0.053452" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.119651 0.0393903 0.001" pos="-0.224833 -0.219736 0.736207" quat="0.137353 0.334338 -0.0381854 0.931608" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0691674 0.0228932 0.001" pos="0.151251 -0.617246 0.578163" quat="0.788374 0.182746 -0.171403 -0.561864" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0841282 0.0304456 0.001" pos="0.25721 -0.532068 0.575405" quat="0.790203 -0.0862871 -0.145842 0.588951" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0663326 0.0240558 0.001" pos="-0.173851 -0.588446 0.820128" quat="0.704638 -0.189824 -0.336968 -0.594899" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.106136 0.0341826 0.001" pos="-0.235146 -0.598354 0.783198" quat="0.0945987 0.0104402 -0.401224 0.911022" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0821032 0.0316406 0.001" pos="-0.0657017 -0.549516 0.586629" quat="0.307077 -0.114876 0.422047 -0.845212" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.122027 0.05 0.001" pos="-0.0610624 -0.687754 0.919934" quat="0.738307 -0.482373 -0.0633546 -0.467124" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.04514 0.0183741 0.001" pos="0.158752 -0.433967 0.736353" quat="0.986725 -0.108555 -0.0768039 0.0932226" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.120049 0.041325 0.001" pos="-0.136457 -0.411375 0.779428" quat="0.756363 -0.0541123 -0.260183 0.597739" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0720797 0.0304269 0.001" pos="0.175226 -0.398702 0.742323" quat="0.939917 -0.206519 -0.087971 0.257229" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0648959 0.0285231 0.001" pos="0.18083 -0.33075 0.663875" quat="0.926114 -0.371075 -0.062967 0.0255044" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0945898 0.0316539 0.001" pos="-0.0479117 -0.622445 0.892741" quat="0.860369 -0.299758 -0.321065 -0.25851" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0934435 0.0316307 0.001" pos="0.316421 -0.564138 0.56519" quat="0.87161 -0.0970301 -0.318946 0.35938" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0672726 0.0272548 0.001" pos="-0.041868 -0.635797 0.796864" quat="0.810257 -0.264104 -0.0331249 -0.522145" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0695437 0.0254719 0.001" pos="-0.181849 -0.449376 0.757837" quat="0.642482 -0.151628 -0.215218 0.719657" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0765589 0.0286293 0.001" pos="0.212483 -0.507439 0.582527" quat="0.972959 -0.154746 -0.0548613 0.162467" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0576137 0.0225195 0.001" pos="0.123052 -0.240762 0.622806" quat="0.951199 0.153483 -0.165922 0.210081" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0702303 0.0239735 0.001" pos="-0.262743 -0.559363 0.749629" quat="0.226305 0.0540809 0.383443 -0.893774" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.072211 -0.3225 0.3" quat="0.933113 0 0 -0.359585" material="board"/>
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
    <body name="avocado" pos="0.037789 -0.3625 0.6073" quat="0.993214 -0.110851 0.0351887 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0211472 0.0211472 0.0265174" pos="0 0 -0.00603833" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.01611 0.01611 0.0246149" pos="0 0 0.00794082" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0305557 -0.00102403 -0.00168268 0.0627834" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00102403 -0.00168268 0.0627834 -0.00409611 -0.00673071 0.0950111" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00409611 -0.00673071 0.0950111 -0.00921625 -0.0151441 0.127239" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0709398 -0.0766054 0.601559" xyaxes="-0.98455 0.175102 0 -0.00667023 -0.0375048 0.999274" fovy="69.4"/>
  </worldbody>
</mujoco>
