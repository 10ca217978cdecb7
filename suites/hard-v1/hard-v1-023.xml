<mujoco model="hard-v1-023">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.254299" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.254299 -0.0156864 -0.460377 0.549958" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0156864 -0.460377 0.549958 -0.0469821 -0.319721 0.678427" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00848528" fromto="-0.0156864 -0.460377 0.549958 -0.0532719 -0.334474 0.716455" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.012" fromto="0.01 -0.5 0.254299 -0.0424235 -0.572667 0.424137" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.0424235 -0.572667 0.424137 -0.163501 -0.621186 0.48216" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="-0.163501 -0.621186 0.48216 -0.215797 -0.620059 0.550836" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.163501 -0.621186 0.48216 -0.265998 -0.666461 0.47671" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00848528" fromto="-0.0424235 -0.572667 0.424137 -0.152623 -0.543889 0.508219" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.152623 -0.543889 0.508219 -0.242852 -0.494184 0.533903" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.152623 -0.543889 0.508219 -0.191425 -0.484762 0.587928" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.152623 -0.543889 0.508219 -0.230725 -0.555968 0.568596" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.254299 0.0918089 -0.603741 0.536224" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="0.0918089 -0.603741 0.536224 0.244675 -0.659052 0.671309" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.244675 -0.659052 0.671309 0.29533 -0.727055 0.770914" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.244675 -0.659052 0.671309 0.344036 -0.638893 0.765679" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="0.0918089 -0.603741 0.536224 0.14507 -0.734925 0.725561" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.14507 -0.734925 0.725561 0.237141 -0.820487 0.800091" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.14507 -0.734925 0.725561 0.128876 -0.782874 0.861792" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="0.0918089 -0.603741 0.536224 0.2484 -0.634174 0.698082" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.2484 -0.634174 0.698082 0.384362 -0.600648 0.76064" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.2484 -0.634174 0.698082 0.364709 -0.695773 0.784097" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.003" fromto="0.14507 -0.734925 0.725561 0.0561393 -0.336369 0.713112" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0941975 0.0352324 0.001" pos="0.432736 -0.664523 0.697476" quat="0.92681 -0.0905068 0.264252 -0.251005" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0542772 0.024042 0.001" pos="-0.250381 -0.672464 0.528608" quat="0.42107 -0.0182124 0.192408 -0.886198" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0977053 0.0338647 0.001" pos="-0.308927 -0.584496 0.445829" quat="0.315137 -0.101432 0.169701 0.928225" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0551786 0.0190237 0.001" pos="0.18527 -0.761297 0.897557" quat="0.911731 -0.265592 -0.302897 0.0803761" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0963024 0.0320511 0.001" pos="0.228026 -0.766115 0.878469" quat="0.669944 0.404778 -0.453932 0.425765" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0412232 0.015 0.001" pos="0.349908 -0.582913 0.791349" quat="0.694583 0.247522 -0.443568 0.509446" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.114743 0.0364122 0.001" pos="0.386052 -0.818293 0.747132" quat="0.709175 0.281641 -0.0548848 -0.644" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0647986 0.022727 0.001" pos="0.0677353 -0.833927 0.856971" quat="0.34134 0.0198685 0.0338349 -0.939121" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.112648 0.0482501 0.001" pos="0.466761 -0.641671 0.739231" quat="0.95473 -0.160603 0.117811 0.220948" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0586906 0.0192746 0.001" pos="0.305889 -0.706493 0.764728" quat="0.688988 -0.302555 -0.157983 -0.639373" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0688444 0.025598 0.001" pos="0.403743 -0.657388 0.807839" quat="0.808275 0.241987 -0.476841 -0.246488" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.123505 0.0380998 0.001" pos="-0.283899 -0.524702 0.48673" quat="0.388512 0.0485299 0.360508 0.846604" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0611586 0.0254562 0.001" pos="-0.113346 -0.372762 0.652215" quat="0.0818549 -0.000505102 -0.205843 0.975156" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0902663 0.0310949 0.001" pos="0.0305201 -0.413095 0.717966" quat="0.875693 0.218179 -0.430767 0.000516612" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0917449 0.03541 0.001" pos="-0.223704 -0.720724 0.573065" quat="0.634578 -0.154916 -0.0547914 -0.755189" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0958521 0.0408525 0.001" pos="0.200949 -0.911342 0.763891" quat="0.642868 0.0407225 0.107572 -0.757292" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0739409 0.0330813 0.001" pos="0.442742 -0.668781 0.75104" quat="0.882223 0.400452 0.239395 0.063333" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.112095 0.0414394 0.001" pos="-0.275852 -0.482946 0.479062" quat="0.274761 -0.199739 0.0157081 0.940406" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.118326 0.0499103 0.001" pos="0.212271 -0.755831 0.89152" quat="0.764471 0.00265081 -0.636309 0.103382" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.117794 0.0469134 0.001" pos="-0.173274 -0.290369 0.690899" quat="0.145821 -0.142615 -0.409249 0.889332" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0875718 0.0352314 0.001" pos="-0.145251 -0.358008 0.752773" quat="0.146759 -0.166082 -0.202817 -0.953805" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0610475 0.0184289 0.001" pos="0.391857 -0.683845 0.734083" quat="0.859745 0.391165 0.00636123 -0.328312" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.112834 0.0429001 0.001" pos="-0.28929 -0.528355 0.511779" quat="0.347095 -0.209813 -0.269621 0.873389" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.114766 0.0428617 0.001" pos="-0.291074 -0.518431 0.637898" quat="0.218607 -0.435659 -0.294834 -0.821879" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0787301 0.0281719 0.001" pos="-0.108806 -0.471945 0.613362" quat="0.852815 -0.3735 -0.360923 0.0542033" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0419719 0.0178862 0.001" pos="-0.00890044 -0.278349 0.669264" quat="0.905509 0.119448 0.139276 0.382606" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.109026 0.0445602 0.001" pos="0.369149 -0.752037 0.674939" quat="0.809164 -0.493547 0.299714 -0.108795" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.119052 0.0397177 0.001" pos="-0.218937 -0.6607 0.648224" quat="0.565999 -0.457735 0.0104479 -0.685576" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0495807 0.0151336 0.001" pos="0.329213 -0.739209 0.800243" quat="0.550342 -0.28792 -0.0332868 -0.783018" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.11538 0.0381208 0.001" pos="-0.173046 -0.286572 0.67564" quat="0.116875 -0.0537511 -0.337431 0.932519" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0634957 0.0212366 0.001" pos="-0.0343282 -0.274706 0.674012" quat="0.576991 -0.512815 -0.243501 0.587205" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0739011 0.03073 0.001" pos="0.0145045 -0.284974 0.701865" quat="0.881805 0.288942 0.108793 0.356506" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0908395 0.0354768 0.001" pos="0.416119 -0.615288 0.808355" quat="0.864232 0.280282 -0.0696712 0.411936" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0795781 0.0261996 0.001" pos="-0.13325 -0.312778 0.679171" quat="0.189813 -0.120102 -0.190132 0.955718" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.113407 0.049038 0.001" pos="-0.286137 -0.598503 0.385762" quat="0.162168 -0.42095 -0.0566614 0.890669" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.107273 0.042201 0.001" pos="-0.154513 -0.639236 0.654422" quat="0.826543 0.254534 -0.498588 0.0587338" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0616293 0.0190737 0.001" pos="0.399191 -0.620752 0.719186" quat="0.936943 -0.178999 0.238183 0.182666" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0604296 0.0270865 0.001" pos="0.350701 -0.766543 0.801943" quat="0.648626 -0.0265017 -0.16834 -0.741784" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0636034 0.0199383 0.001" pos="-0.0875225 -0.26683 0.638619" quat="0.347664 -0.342638 -0.162271 0.857553" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0551535 0.0176785 0.001" pos="-0.0127534 -0.300852 0.666818" quat="0.726161 0.451734 0.365541 0.367431" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.114042 0.0412761 0.001" pos="0.066799 -0.27726 0.674903" quat="0.934367 0.214837 -0.0153342 0.283846" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.1152 0.0495081 0.001" pos="-0.257713 -0.682081 0.586462" quat="0.609128 -0.159129 0.0889947 -0.771829" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0716151 0.0300839 0.001" pos="-0.259851 -0.60361 0.507118" quat="0.229583 0.348866 -0.291876 -0.860461" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0603861 0.0262811 0.001" pos="0.371166 -0.582646 0.821933" quat="0.682284 0.299692 -0.496782 0.444838" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.115054 0.0405831 0.001" pos="0.0296394 -0.360694 0.811287" quat="0.884526 -0.183621 -0.387212 -0.184294" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0697487 0.0216475 0.001" pos="-0.285822 -0.530608 0.585945" quat="0.232665 -0.33337 -0.121567 -0.905513" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.100459 0.0371951 0.001" pos="0.00228494 -0.265416 0.644911" quat="0.827801 -0.109959 0.0703796 0.54562" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0908575 0.0349249 0.001" pos="0.36804 -0.535862 0.769461" quat="0.782961 -0.0187812 -0.0377018 0.620644" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.106314 0.0403435 0.001" pos="0.391306 -0.806375 0.741946" quat="0.775162 0.0934995 0.150989 -0.606287" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0669103 0.0230133 0.001" pos="-0.285659 -0.595821 0.524326" quat="0.324942 0.209579 0.217549 -0.896193" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0782778 0.0238859 0.001" pos="0.440692 -0.565771 0.694979" quat="0.894584 0.0408202 0.402135 0.190634" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.12101 0.0431865 0.001" pos="-0.19731 -0.73725 0.609742" quat="0.689063 -0.258217 -0.11465 -0.667362" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0971422 0.0337077 0.001" pos="-0.153005 -0.305548 0.666313" quat="0.120901 0.00379232 0.0482516 0.991484" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0867363 0.0336648 0.001" pos="-0.13292 -0.327623 0.628675" quat="0.160755 -0.0782986 -0.120794 0.97644" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.107722 0.0410601 0.001" pos="0.392978 -0.772392 0.700643" quat="0.832827 0.143555 0.237792 -0.478797" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.103507 0.0362656 0.001" pos="0.240135 -0.748193 0.859947" quat="0.952582 -0.185199 -0.24054 0.0207246" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0541436 0.0172406 0.001" pos="0.00337887 -0.296416 0.72755" quat="0.942548 0.145822 -0.0390175 0.298022" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.112212 0.0386467 0.001" pos="0.0562895 -0.287721 0.691028" quat="0.880493 -0.347058 -0.170275 0.27439" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.060327 0.0270534 0.001" pos="0.411806 -0.657898 0.746788" quat="0.952247 0.176281 0.192197 0.158779" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0588068 0.0222255 0.001" pos="0.429443 -0.674313 0.755874" quat="0.929137 -0.274294 0.146795 0.199798" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0829942 0.0347435 0.001" pos="0.182615 -0.814617 0.86449" quat="0.181431 -0.603852 -0.0122816 -0.776076" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0846772 0.0283312 0.001" pos="0.303518 -0.624743 0.850278" quat="0.343697 0.473511 -0.358546 0.727396" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0787743 0.0305697 0.001" pos="-0.088965 -0.346388 0.757924" quat="0.151824 -0.503089 0.0259965 -0.850397" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.046716 0.0181307 0.001" pos="-0.0539433 -0.447262 0.655504" quat="0.39392 -0.376686 -0.185502 -0.817633" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.103785 0.0383577 0.001" pos="-0.314092 -0.667415 0.368101" quat="-0.0724445 0.540656 -0.118601 -0.829684" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0684582 0.0258907 0.001" pos="0.0189752 -0.322856 0.752596" quat="0.914779 -0.299438 -0.270928 0.0106548" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.061811 0.0225006 0.001" pos="0.398093 -0.668455 0.749125" quat="0.904055 -0.0106114 -0.0281476 -0.426357" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0981833 0.0362051 0.001" pos="0.399439 -0.757056 0.738176" quat="0.979502 0.022084 0.144525 -0.138563" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0426215 0.015 0.001" pos="-0.267502 -0.470577 0.487478" quat="0.45962 -0.273594 0.451273 0.714317" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0723078 0.0237187 0.001" pos="-0.184676 -0.684181 0.593122" quat="0.754055 -0.226154 -0.254542 -0.561662" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0946699 0.0416896 0.001" pos="0.394901 -0.687098 0.793641" quat="0.941994 0.258082 -0.0530313 0.207916" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.116107 0.0368319 0.001" pos="-0.0494845 -0.422566 0.800547" quat="0.692832 -0.0967649 -0.561381 -0.442121" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0525382 0.017 0.001" pos="0.325604 -0.685683 0.827447" quat="0.459861 -0.483468 -0.456901 -0.588242" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.114406 0.0368953 0.001" pos="0.214521 -0.945419 0.775069" quat="0.633091 0.108614 0.0212701 -0.766124" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.1003 0.0339079 0.001" pos="0.370448 -0.687272 0.648058" quat="0.880363 0.392229 0.138805 -0.227705" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0801052 0.0258 0.001" pos="-0.234011 -0.531532 0.541197" quat="0.559055 0.125725 0.0954163 0.81397" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0755174 0.030356 0.001" pos="-0.263133 -0.63884 0.556499" quat="0.551926 -0.0824809 0.226956 -0.798164" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0798261 0.0359076 0.001" pos="0.349223 -0.757278 0.71606" quat="0.714162 0.352228 -0.0192699 -0.604596" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0649762 0.0253184 0.001" pos="-0.287479 -0.572489 0.517553" quat="0.138795 0.297285 0.0727524 -0.941841" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0490222 0.018075 0.001" pos="0.26722 -0.845444 0.752469" quat="0.694369 0.551565 0.121365 -0.445981" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0781521 0.0279525 0.001" pos="-0.262245 -0.515856 0.451054" quat="0.366607 -0.209544 0.782789 0.45709" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0893789 0.035274 0.001" pos="-0.319597 -0.599577 0.494332" quat="0.184898 0.189346 0.460782 0.847137" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.110097 0.0437133 0.001" pos="0.424139 -0.754445 0.69687" quat="0.855279 0.247426 0.249797 -0.380629" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0766884 0.0254263 0.001" pos="0.258697 -0.789352 0.715243" quat="0.564589 -0.295318 0.483429 -0.600269" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0950761 0.029108 0.001" pos="0.390135 -0.734573 0.794608" quat="0.842228 0.00718393 -0.160411 -0.514654" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0703084 0.0251499 0.001" pos="0.00628969 -0.344064 0.776771" quat="0.848359 0.359698 -0.37702 0.0935985" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0405026 0.0154882 0.001" pos="0.165389 -0.812766 0.818444" quat="0.770578 -0.431713 0.209437 -0.419487" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0645618 0.0232544 0.001" pos="-0.325326 -0.624488 0.44433" quat="0.31187 -0.172903 0.140414 0.923648" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.107795 0.0359904 0.001" pos="0.36962 -0.527042 0.73941" quat="0.786128 -0.22484 -0.103679 0.566304" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.079554 0.0257824 0.001" pos="0.395985 -0.513681 0.795881" quat="0.742712 -0.0992051 -0.327772 0.575415" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0568111 0.0238492 0.001" pos="0.397623 -0.605355 0.731614" quat="0.906139 -0.228094 0.185153 0.304309" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0877395 0.0276585 0.001" pos="0.190487 -0.853976 0.824365" quat="0.855313 -0.210902 0.093259 -0.463964" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0667135 0.0298427 0.001" pos="-0.29078 -0.618566 0.518953" quat="0.0585883 -0.185762 0.249607 0.948555" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0435858 0.015 0.001" pos="-0.223826 -0.484214 0.575328" quat="0.296502 0.553683 0.0035203 0.778145" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0896481 0.0269776 0.001" pos="-0.115865 -0.453549 0.653256" quat="0.801317 0.467878 -0.209448 0.308403" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0854101 0.0337424 0.001" pos="-0.250287 -0.751386 0.459505" quat="0.649302 -0.110194 0.263411 -0.704896" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.113174 0.0428851 0.001" pos="0.338275 -0.754294 0.814438" quat="0.963562 -0.115651 -0.122745 0.207622" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0414725 0.015 0.001" pos="0.270256 -0.828649 0.758446" quat="0.75935 -0.538896 0.358142 0.0686515" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0449668 0.0195842 0.001" pos="0.170373 -0.75519 0.895072" quat="0.903236 -0.173697 -0.34365 0.189472" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0431469 0.015535 0.001" pos="0.323822 -0.58753 0.759547" quat="0.722359 -0.0156761 -0.19889 0.662113" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.046466 0.0188363 0.001" pos="0.331273 -0.736425 0.801565" quat="0.617951 0.0343594 -0.451232 -0.64292" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0459704 0.015 0.001" pos="-0.289256 -0.519159 0.506026" quat="0.0958249 0.292102 -0.365966 -0.878386" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0900563 0.0353923 0.001" pos="-0.233945 -0.46856 0.437995" quat="0.347412 -0.437559 0.0863405 0.824859" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.109721 0.0425337 0.001" pos="-0.0581299 -0.285096 0.584283" quat="0.58546 -0.250184 0.00677534 0.771102" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.114257 0.0436656 0.001" pos="-0.192624 -0.729203 0.607238" quat="0.678741 -0.307575 -0.0883671 -0.660984" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0752002 0.0319933 0.001" pos="0.357703 -0.684295 0.769115" quat="0.848629 0.177771 -0.346904 -0.357609" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0624243 0.0208982 0.001" pos="0.287217 -0.770634 0.790104" quat="0.97423 0.0899051 -0.0260539 0.205218" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0682712 0.0212274 0.001" pos="0.361086 -0.529495 0.743896" quat="0.708787 0.323965 0.245048 0.576731" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0826434 0.0264853 0.001" pos="0.225424 -0.759619 0.830805" quat="0.30573 -0.220372 -0.401423 -0.834761" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.103531 0.0359198 0.001" pos="0.365239 -0.744984 0.726387" quat="0.888482 -0.0107351 -0.0217854 -0.458269" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.118991 0.0489794 0.001" pos="-0.105171 -0.385694 0.614374" quat="0.780825 -0.46063 -0.30095 0.295909" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.109704 0.0483518 0.001" pos="-0.330431 -0.565175 0.501531" quat="0.277333 0.0437853 0.249834 -0.926689" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0434816 0.0168613 0.001" pos="-0.308041 -0.63176 0.464168" quat="0.310464 -0.0552106 0.186988 0.930376" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.124526 0.0437223 0.001" pos="0.0302056 -0.267306 0.62208" quat="0.83629 -0.210229 -0.0171693 0.506091" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0674377 0.0238546 0.001" pos="0.214255 -0.883636 0.76149" quat="0.566627 0.370716 -0.190805 -0.710701" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0842058 0.0370272 0.001" pos="0.380575 -0.509379 0.762372" quat="0.769845 -0.0133182 -0.0891662 0.631831" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.046902 0.0168073 0.001" pos="0.21181 -0.795109 0.840454" quat="0.694247 0.167852 -0.678469 0.171832" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.108494 0.0441193 0.001" pos="-0.251746 -0.675162 0.589085" quat="0.541565 -0.339258 0.28506 -0.714389" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0685286 0.0239676 0.001" pos="0.287046 -0.680911 0.835628" quat="0.667294 0.173456 -0.524092 0.499959" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0649103 0.0228352 0.001" pos="-0.15817 -0.413284 0.579698" quat="0.803396 -0.239645 -0.108535 0.534177" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0523552 0.0216554 0.001" pos="0.358047 -0.573128 0.7696" quat="0.777058 0.013876 -0.0262325 0.628729" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0596208 0.0187352 0.001" pos="0.0103055 -0.289618 0.648988" quat="0.907242 -0.165767 -0.00383519 0.386546" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.067897 0.0287243 0.001" pos="0.239199 -0.74195 0.830069" quat="0.235303 -0.325689 -0.338804 -0.850747" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0606472 0.0249801 0.001" pos="-0.108215 -0.285744 0.653434" quat="0.29137 -0.0727186 0.266718 0.915793" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0907192 0.0298375 0.001" pos="0.0343252 -0.261015 0.661559" quat="0.925314 0.127158 0.0800785 0.348154" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0767664 0.032873 0.001" pos="0.385049 -0.724561 0.757118" quat="0.982816 -0.174327 0.0590335 0.0140871" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0605586 0.027116 0.001" pos="-0.0823594 -0.323709 0.597267" quat="0.395721 -0.176167 0.149614 0.888811" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0715683 0.0293402 0.001" pos="-0.283661 -0.487759 0.56232" quat="0.438877 0.0405213 0.164078 0.88251" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0992286 0.0436697 0.001" pos="0.210367 -0.906299 0.741075" quat="0.649438 0.242187 0.00729172 -0.720779" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0915961 0.0322927 0.001" pos="-0.181192 -0.711442 0.573643" quat="0.643178 -0.366585 -0.0165658 -0.672059" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.111306 0.040495 0.001" pos="-0.34459 -0.670584 0.561241" quat="0.20246 -0.295135 -0.424319 -0.83178" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.074072 0.0332497 0.001" pos="-0.0371078 -0.364223 0.744652" quat="0.726838 -0.0144345 -0.659764 -0.190289" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.1219 0.05 0.001" pos="-0.139033 -0.388796 0.727967" quat="0.144702 -0.329742 -0.106874 -0.926774" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0631979 0.0265985 0.001" pos="-0.25699 -0.431931 0.488742" quat="0.600412 -0.221598 0.207933 0.739705" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0798858 0.0270261 0.001" pos="0.439659 -0.637793 0.789012" quat="0.943475 -0.069306 -0.0509643 0.320084" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0438845 0.0181815 0.001" pos="0.232736 -0.851388 0.752986" quat="0.757916 0.186649 0.227712 -0.582128" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.112136 0.0342473 0.001" pos="-0.100835 -0.2339 0.659441" quat="0.544639 -0.0983788 0.21226 0.805379" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0768153 0.0251151 0.001" pos="-0.304319 -0.567623 0.514947" quat="0.159536 0.271619 0.295984 -0.901757" material="leaf"/>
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
    <body name="avocado" pos="0.0181144 -0.345568 0.588299" quat="0.990479 -5.84858e-05 0.137667 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0196642 0.0196642 0.0280032" pos="0 0 -0.00519267" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0157139 0.0157139 0.0263672" pos="0 0 0.00682871" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0311959 0.000282807 0.00102052 0.0642816" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000282807 0.00102052 0.0642816 0.00113123 0.00408209 0.0973673" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00113123 0.00408209 0.0973673 0.00254527 0.00918469 0.130453" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0483044 -0.0786359 0.627873" xyaxes="-0.993665 0.112383 0 -0.0163789 -0.144818 0.989323" fovy="69.4"/>
  </worldbody>
</mujoco>
