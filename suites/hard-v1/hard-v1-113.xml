<mujoco model="hard-v1-113">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.283865" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.283865 0.0146332 -0.599201 0.508731" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0146332 -0.599201 0.508731 0.0484327 -0.610738 0.690584" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.0484327 -0.610738 0.690584 0.0343366 -0.670335 0.806576" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.0484327 -0.610738 0.690584 0.0895432 -0.662142 0.781936" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.0146332 -0.599201 0.508731 0.0502272 -0.742988 0.634192" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="0.0502272 -0.742988 0.634192 0.0336503 -0.853318 0.704132" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.0502272 -0.742988 0.634192 0.135354 -0.841477 0.718459" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.0502272 -0.742988 0.634192 0.124281 -0.794028 0.722743" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0146332 -0.599201 0.508731 -0.0486884 -0.608168 0.661389" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.0486884 -0.608168 0.661389 -0.0720086 -0.654491 0.756171" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.0486884 -0.608168 0.661389 -0.117135 -0.572229 0.751947" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.0486884 -0.608168 0.661389 -0.11569 -0.586078 0.745995" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.283865 0.142134 -0.493381 0.529714" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="0.142134 -0.493381 0.529714 0.252209 -0.530496 0.65834" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.252209 -0.530496 0.65834 0.299592 -0.566584 0.771271" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="0.252209 -0.530496 0.65834 0.302072 -0.491686 0.781063" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="0.142134 -0.493381 0.529714 0.229716 -0.574648 0.701809" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.229716 -0.574648 0.701809 0.330992 -0.629453 0.764317" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.229716 -0.574648 0.701809 0.271076 -0.680314 0.823429" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.229716 -0.574648 0.701809 0.316166 -0.633184 0.777768" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.283865 0.0211613 -0.453654 0.466111" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.0211613 -0.453654 0.466111 0.0436521 -0.343525 0.56345" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.0436521 -0.343525 0.56345 0.0185448 -0.259906 0.60092" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.0436521 -0.343525 0.56345 0.0154652 -0.294477 0.637302" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.0436521 -0.343525 0.56345 0.0346471 -0.258898 0.602425" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.0211613 -0.453654 0.466111 -0.0234139 -0.453588 0.580229" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.0234139 -0.453588 0.580229 -0.0152799 -0.434395 0.651941" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.0234139 -0.453588 0.580229 -0.0449839 -0.463005 0.659808" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.0211613 -0.453654 0.466111 -0.0180728 -0.442077 0.606364" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.0180728 -0.442077 0.606364 -0.0436784 -0.379543 0.695761" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.0180728 -0.442077 0.606364 -0.00751918 -0.438873 0.716169" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.012" fromto="0.01 -0.5 0.283865 -0.068233 -0.529751 0.514675" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="-0.068233 -0.529751 0.514675 -0.0937501 -0.46405 0.693591" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.0937501 -0.46405 0.693591 -0.150386 -0.393416 0.796281" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="-0.0937501 -0.46405 0.693591 -0.060088 -0.413868 0.83108" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="-0.068233 -0.529751 0.514675 -0.0942544 -0.45929 0.667775" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="-0.0942544 -0.45929 0.667775 -0.0770384 -0.446655 0.775656" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.0942544 -0.45929 0.667775 -0.138869 -0.385519 0.744505" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.0069282" fromto="-0.068233 -0.529751 0.514675 -0.117452 -0.468916 0.659654" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="-0.117452 -0.468916 0.659654 -0.190917 -0.458695 0.754756" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="-0.117452 -0.468916 0.659654 -0.103465 -0.412293 0.747993" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.003" fromto="-0.0338896 -0.403449 0.661585 0.0165914 -0.325998 0.621866" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.120403 0.05 0.001" pos="0.0420612 -0.716278 0.771876" quat="0.948253 0.0601099 -0.157199 -0.269241" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0415588 0.015651 0.001" pos="0.177326 -0.78491 0.706064" quat="0.984816 0.053949 0.148947 0.0710118" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0761694 0.0292269 0.001" pos="0.403463 -0.628798 0.709005" quat="0.929251 0.184243 0.314831 -0.058556" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0620745 0.0206607 0.001" pos="0.0151913 -0.424835 0.833958" quat="0.955387 -0.28546 -0.0231811 -0.0721933" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.11273 0.0435109 0.001" pos="0.131531 -0.878432 0.774416" quat="0.936742 0.0109493 -0.320341 -0.14063" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0733342 0.0325262 0.001" pos="0.253201 -0.624334 0.878443" quat="0.669889 0.0310511 -0.673858 0.310162" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0497076 0.0174635 0.001" pos="0.0578621 -0.696851 0.721029" quat="0.568231 -0.330211 0.476496 -0.583974" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0861412 0.0323253 0.001" pos="-0.223543 -0.338058 0.753699" quat="0.339872 -0.151097 0.218267 0.902228" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0832855 0.0352364 0.001" pos="0.0728351 -0.489889 0.709161" quat="0.957682 0.0585673 -0.106974 -0.260713" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0520395 0.0187725 0.001" pos="-0.168105 -0.341733 0.705207" quat="0.460699 -0.23154 0.152338 0.843172" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0782085 0.0333545 0.001" pos="0.347933 -0.708631 0.786332" quat="0.803774 -0.536914 0.23509 -0.102003" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0503831 0.0211904 0.001" pos="-0.168613 -0.455291 0.718868" quat="0.142887 -0.24402 -0.446394 -0.848981" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.072779 0.0276025 0.001" pos="0.114047 -0.675916 0.842911" quat="0.745688 -0.630865 -0.140749 -0.161706" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.124711 0.0387579 0.001" pos="0.0773677 -0.389306 0.826415" quat="0.990236 0.106589 0.0261142 0.0859603" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0963419 0.0377615 0.001" pos="-0.088427 -0.738702 0.687449" quat="0.616001 -0.021367 0.221339 -0.755709" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0922654 0.0385454 0.001" pos="-0.15064 -0.372242 0.699182" quat="0.0375838 -0.00142582 -0.458088 0.888111" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0621334 0.0215451 0.001" pos="0.276512 -0.733002 0.771222" quat="0.715904 0.248055 0.0892994 -0.646511" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0617687 0.0197767 0.001" pos="-0.0250266 -0.62471 0.805335" quat="0.241521 0.167874 -0.237866 0.925692" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.121093 0.0416927 0.001" pos="-0.182854 -0.331184 0.797227" quat="0.706214 0.142615 -0.101758 0.68598" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.122337 0.0438402 0.001" pos="-0.180494 -0.379716 0.707718" quat="-0.0177626 -0.0397934 0.420397 -0.906293" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0917572 0.040274 0.001" pos="-0.280953 -0.481333 0.707366" quat="0.0773338 0.19319 -0.135852 -0.968629" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.114341 0.0365077 0.001" pos="0.26235 -0.372996 0.774599" quat="0.587809 0.175298 0.149012 0.775594" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0863807 0.0378234 0.001" pos="0.406959 -0.589293 0.767366" quat="0.886318 0.402772 0.139964 0.180626" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.124882 0.0414027 0.001" pos="-0.119238 -0.343948 0.676006" quat="0.308396 0.182483 0.252855 0.898697" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0905619 0.0350243 0.001" pos="-0.133524 -0.343261 0.828942" quat="0.395229 0.142321 0.0993702 0.902033" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.104953 0.039921 0.001" pos="0.247772 -0.802955 0.734798" quat="0.984034 -0.0164167 -0.0719114 0.161977" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0765855 0.0234538 0.001" pos="-0.105135 -0.48345 0.753046" quat="0.647878 -0.350108 -0.364577 0.569879" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0439143 0.0180948 0.001" pos="-0.111358 -0.364627 0.717731" quat="0.64718 0.178205 0.397512 0.625608" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0573916 0.0194999 0.001" pos="-0.105142 -0.517432 0.752624" quat="0.662558 0.299364 0.149347 0.670144" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0560127 0.0225899 0.001" pos="-0.0877032 -0.411786 0.634249" quat="0.197714 0.304466 0.661945 0.655773" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.103983 0.0379491 0.001" pos="0.256557 -0.709258 0.770425" quat="0.64996 0.0362458 -0.302946 -0.696033" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0823043 0.0289964 0.001" pos="0.0760409 -0.608696 0.862119" quat="0.464737 0.46329 -0.1492 0.739676" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0662651 0.0254854 0.001" pos="0.198119 -0.703311 0.824824" quat="0.302648 -0.073865 -0.250952 -0.9165" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0635789 0.0195736 0.001" pos="-0.204402 -0.386269 0.741789" quat="0.217257 -0.117348 0.303312 0.920343" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0735343 0.0290383 0.001" pos="-0.185192 -0.425006 0.80765" quat="0.1677 -0.453654 0.157008 -0.861059" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.117048 0.049045 0.001" pos="0.411293 -0.551938 0.820036" quat="0.917271 0.137154 -0.121618 0.35357" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0405279 0.015 0.001" pos="0.075612 -0.860725 0.734606" quat="0.904679 -0.224283 -0.292872 -0.21326" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0936195 0.031476 0.001" pos="0.0664964 -0.368168 0.676285" quat="0.877979 0.307657 0.0429772 0.364216" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.100899 0.0308035 0.001" pos="-0.160138 -0.314299 0.716723" quat="0.582915 -0.19013 0.0773474 0.786179" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.121432 0.0427322 0.001" pos="0.04082 -0.510563 0.791486" quat="0.742958 -0.619412 0.0886351 -0.237667" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.103346 0.032466 0.001" pos="0.130734 -0.214196 0.570812" quat="0.748609 0.578134 0.261515 0.19224" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0485461 0.0190796 0.001" pos="-0.0517714 -0.37093 0.775352" quat="0.803329 -0.091106 0.0307486 0.587722" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.071404 0.0259807 0.001" pos="0.125164 -0.751499 0.79795" quat="0.651771 0.28338 -0.423499 0.561729" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0462809 0.0186203 0.001" pos="0.345341 -0.674769 0.743491" quat="0.810225 0.285622 0.175716 -0.480707" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0535149 0.0174896 0.001" pos="0.219971 -0.725134 0.832018" quat="0.354941 -0.0327597 -0.0907559 -0.929896" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0887675 0.0393142 0.001" pos="-0.15005 -0.675331 0.687035" quat="0.218834 0.112706 -0.147959 -0.957871" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0813242 0.0286883 0.001" pos="0.36357 -0.549992 0.776888" quat="0.918356 0.0422798 -0.173111 0.353365" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0650093 0.0226773 0.001" pos="-0.208917 -0.436586 0.828144" quat="0.338278 -0.122973 -0.291505 -0.886267" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0682121 0.0251645 0.001" pos="-0.133028 -0.387929 0.69892" quat="0.499459 0.0790545 -0.0970741 0.857244" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.10337 0.0331543 0.001" pos="0.0964028 -0.211155 0.653793" quat="0.914164 -0.039985 -0.106377 0.389089" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.095241 0.0421716 0.001" pos="0.02444 -0.348168 0.809804" quat="0.914909 -0.226711 4.1845e-05 0.333981" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.106334 0.0436466 0.001" pos="-0.211531 -0.568614 0.711973" quat="0.490993 -0.080181 0.0586612 -0.86548" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.104669 0.0450116 0.001" pos="0.145164 -0.743437 0.72066" quat="0.679156 0.552926 -0.117395 -0.468229" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.10523 0.0366765 0.001" pos="0.0300145 -0.482789 0.736791" quat="0.958745 0.247743 -0.0900661 -0.106393" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.107548 0.0410676 0.001" pos="-0.0812997 -0.579823 0.667084" quat="0.586996 0.0852426 -0.165003 -0.787999" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0840253 0.027385 0.001" pos="-0.0574194 -0.885777 0.690562" quat="0.15278 0.119259 -0.341391 -0.919722" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0652089 0.0219954 0.001" pos="-0.0465143 -0.54162 0.663007" quat="0.66596 0.186713 -0.283227 -0.664393" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0921042 0.03476 0.001" pos="-0.128435 -0.584046 0.812834" quat="0.377352 0.30401 -0.0154045 0.874612" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0607684 0.0192888 0.001" pos="-0.156935 -0.605874 0.690982" quat="0.14102 0.101365 0.218769 -0.960197" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0857967 0.0354667 0.001" pos="0.174057 -0.614439 0.791341" quat="0.971441 0.0240259 -0.10003 0.213823" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.116922 0.0491466 0.001" pos="0.172477 -0.75018 0.731619" quat="0.8773 0.223602 0.0986203 -0.413064" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.105837 0.0389806 0.001" pos="-0.0458714 -0.606279 0.832375" quat="0.748783 -0.398408 -0.42975 -0.309693" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.113312 0.0469905 0.001" pos="-0.0662436 -0.207542 0.590079" quat="0.423058 -0.0512278 0.333121 0.841088" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0645955 0.0265984 0.001" pos="-0.204459 -0.408268 0.683789" quat="0.305542 -0.270802 -0.342628 0.846118" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0678834 0.0247809 0.001" pos="0.290823 -0.482344 0.766317" quat="0.757824 0.0275627 -0.342814 0.554456" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.12436 0.05 0.001" pos="-0.0818333 -0.272764 0.809118" quat="0.832517 -0.229939 -0.184836 0.468912" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0929177 0.0305746 0.001" pos="0.0287683 -0.187992 0.523623" quat="0.642968 -0.35587 0.177767 0.654482" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.100276 0.0401971 0.001" pos="0.365806 -0.621371 0.694457" quat="0.898459 0.264211 0.0297711 -0.349397" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0538206 0.016812 0.001" pos="-0.167089 -0.396305 0.751867" quat="0.110436 0.205426 0.422566 0.875809" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0994462 0.0374075 0.001" pos="-0.206982 -0.389764 0.788355" quat="0.177857 0.134944 -0.386978 0.894654" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0789008 0.0269134 0.001" pos="-0.132295 -0.352832 0.682451" quat="0.156438 -0.0434429 0.142159 0.976438" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0970096 0.0325365 0.001" pos="0.12527 -0.75615 0.737225" quat="0.712707 0.407597 -0.0880851 -0.564051" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0844566 0.0317485 0.001" pos="0.317699 -0.724543 0.764359" quat="0.685347 -0.0382301 0.00604035 -0.727188" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0713158 0.0245134 0.001" pos="-0.109313 -0.47327 0.859532" quat="0.338296 -0.375962 -0.0230449 -0.862368" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0486997 0.0185296 0.001" pos="-0.165966 -0.546911 0.721709" quat="0.253218 -0.185803 0.155723 0.93654" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.116667 0.0363688 0.001" pos="-0.21807 -0.641882 0.720417" quat="0.247619 -0.00696242 0.214416 -0.944808" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0411268 0.015 0.001" pos="0.363469 -0.61375 0.725491" quat="0.94427 -0.157562 0.263281 0.119207" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0936707 0.0298126 0.001" pos="-0.212467 -0.326187 0.69091" quat="0.326675 -0.233785 0.103705 0.909875" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0530785 0.0187514 0.001" pos="0.058167 -0.223344 0.566629" quat="0.481917 -0.725501 -0.230771 0.433761" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.066565 0.0226389 0.001" pos="-0.0980717 -0.362675 0.680092" quat="0.750383 -0.101646 0.128375 0.640401" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.118259 0.0385695 0.001" pos="0.220451 -0.760313 0.645062" quat="0.919382 0.354836 0.16946 -0.0105216" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.105008 0.0329535 0.001" pos="-0.0830064 -0.308284 0.786767" quat="0.653748 -0.120268 -0.0873603 0.741969" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.107381 0.0442327 0.001" pos="0.0790318 -0.331407 0.730675" quat="0.864053 -0.0107661 -0.479015 -0.154403" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.053013 0.0211181 0.001" pos="-0.172528 -0.551214 0.720371" quat="0.186535 -0.205744 0.0773092 0.957548" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0697554 0.0233748 0.001" pos="0.325007 -0.561798 0.822797" quat="0.694 -0.392004 -0.0137345 -0.603745" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.121731 0.0492847 0.001" pos="-0.0117396 -0.211025 0.48527" quat="0.265536 -0.529429 -0.186356 0.78388" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.108006 0.0412156 0.001" pos="-0.0534568 -0.528835 0.832273" quat="0.838568 -0.18531 -0.480644 0.177326" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.11136 0.0346713 0.001" pos="0.0132252 -0.883976 0.584213" quat="0.600093 0.149065 0.357869 -0.699712" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0987494 0.0330231 0.001" pos="-0.139968 -0.457824 0.881983" quat="0.709878 -0.0901271 -0.564664 -0.411225" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0752593 0.0296696 0.001" pos="-0.0520943 -0.696148 0.80976" quat="0.144855 0.0149897 -0.221544 -0.964215" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.11345 0.0351752 0.001" pos="0.135954 -0.228578 0.659394" quat="0.923629 -0.183615 -0.304052 0.144038" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.113788 0.0388242 0.001" pos="0.215144 -0.846188 0.652101" quat="0.846246 -0.400184 0.337576 -0.0988096" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.107703 0.0432978 0.001" pos="0.260063 -0.71826 0.834217" quat="0.553862 -0.10886 -0.342626 -0.750995" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0715303 0.0291411 0.001" pos="-0.127606 -0.662752 0.77322" quat="0.595456 -0.129325 -0.22606 -0.760002" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0795459 0.0312771 0.001" pos="-0.168813 -0.470694 0.772038" quat="0.127953 -0.41804 0.109982 -0.892622" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.072277 0.0246169 0.001" pos="0.0665766 -0.734258 0.745063" quat="0.647225 -0.101026 0.230376 -0.719598" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0507281 0.0192538 0.001" pos="0.277117 -0.637819 0.865776" quat="0.726723 0.240921 -0.455355 0.454404" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0971084 0.03002 0.001" pos="0.244762 -0.488996 0.818236" quat="0.320874 0.462862 0.0755907 0.822851" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.10126 0.0387513 0.001" pos="-0.0627228 -0.85928 0.768887" quat="-0.0110901 -0.292243 0.123717 -0.948243" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0650715 0.0210514 0.001" pos="0.0986685 -0.280365 0.626099" quat="0.925669 0.099582 -0.290169 0.221411" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0429972 0.0150234 0.001" pos="0.326761 -0.685936 0.756119" quat="0.709492 0.296589 -0.00416894 -0.639249" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.121533 0.0379862 0.001" pos="-0.246738 -0.316032 0.738235" quat="0.360425 -0.131311 0.267778 0.883825" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.106254 0.0373713 0.001" pos="0.191401 -0.733236 0.744621" quat="0.484983 0.132702 -0.0592175 -0.862366" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0769681 0.0301818 0.001" pos="-0.153681 -0.450301 0.808453" quat="0.0360213 -0.298536 0.0529617 -0.952247" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0409268 0.0154746 0.001" pos="0.0812139 -0.826162 0.685386" quat="0.638289 0.0641151 -0.108599 -0.759396" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.105655 0.0442257 0.001" pos="-0.0935858 -0.227353 0.57051" quat="0.133257 -0.132547 -0.0307876 0.981695" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0461813 0.0198251 0.001" pos="-0.154588 -0.38979 0.725358" quat="0.322157 0.108114 0.228108 0.912411" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.119045 0.0484518 0.001" pos="0.00386801 -0.308618 0.732043" quat="0.676051 -0.299334 -0.393639 0.546262" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0777677 0.0317487 0.001" pos="0.0179618 -0.311546 0.695095" quat="0.909341 0.0293844 0.000215825 0.415012" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.10492 0.0395245 0.001" pos="0.145248 -0.745653 0.76973" quat="0.837936 0.179799 -0.419013 0.299938" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.102399 0.0328453 0.001" pos="-0.196694 -0.614644 0.671061" quat="-0.0217449 0.192087 -0.525282 -0.828679" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0756757 0.0316035 0.001" pos="0.343446 -0.693736 0.776641" quat="0.92524 -0.29857 0.180321 -0.149239" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0436612 0.015 0.001" pos="0.0104108 -0.367308 0.699543" quat="0.942137 -0.177961 -0.222297 0.176893" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0963709 0.0355931 0.001" pos="0.275182 -0.690665 0.863107" quat="0.443028 -0.351975 -0.24842 -0.786211" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.10906 0.0376704 0.001" pos="0.383588 -0.485777 0.737604" quat="0.957343 0.0665813 -0.0441168 0.277695" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0760614 0.0272711 0.001" pos="-0.0450419 -0.641171 0.761477" quat="0.434382 -0.648674 -0.0644887 -0.621591" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.119834 0.0459339 0.001" pos="-0.0688795 -0.337588 0.696802" quat="0.583496 0.251202 0.0473088 0.770839" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.107301 0.0452972 0.001" pos="-0.192917 -0.642662 0.770275" quat="0.060287 0.0454021 -0.224795 0.971479" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0901078 0.0282061 0.001" pos="0.365477 -0.613724 0.70627" quat="0.915933 -0.232912 0.196462 -0.261194" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.069922 0.0309692 0.001" pos="-0.0219403 -0.426563 0.757704" quat="0.641554 -0.444821 -0.282999 -0.557185" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0721446 0.0265968 0.001" pos="0.305384 -0.702635 0.742327" quat="0.659633 0.252097 -0.204082 -0.677999" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.106486 0.0330238 0.001" pos="-0.180784 -0.685649 0.770638" quat="0.481759 0.00180524 -0.213712 -0.849843" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0615369 0.0191435 0.001" pos="0.326125 -0.601497 0.844574" quat="0.755328 0.11588 -0.54744 0.341118" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0809336 0.03608 0.001" pos="0.312598 -0.626042 0.88245" quat="0.804647 0.30498 -0.319969 0.396422" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.109739 0.0411882 0.001" pos="-0.0696016 -0.324942 0.774669" quat="0.732845 -0.0507519 -0.124827 0.666919" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0458925 0.0155314 0.001" pos="-0.108238 -0.512535 0.760031" quat="0.754528 0.0611865 -0.0350577 0.652468" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.101554 0.0391711 0.001" pos="-0.0589324 -0.311195 0.730868" quat="0.801649 -0.38427 -0.229773 0.396106" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0586279 0.0240421 0.001" pos="-0.0815488 -0.417066 0.647455" quat="0.206206 0.123821 -0.227081 0.943706" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0860156 0.0263774 0.001" pos="0.261114 -0.549722 0.852885" quat="0.536094 -0.0993584 -0.545091 -0.636873" material="leaf"/>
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
    <body name="avocado" pos="0.037946 -0.333278 0.523073" quat="0.990778 -0.0829627 -0.10713 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0191344 0.0191344 0.0273546" pos="0 0 -0.00147868" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0178742 0.0178742 0.0268887" pos="0 0 0.00194457" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0268333 2.63473e-05 -0.00104897 0.0515207" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="2.63473e-05 -0.00104897 0.0515207 0.000105389 -0.00419588 0.0762081" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.000105389 -0.00419588 0.0762081 0.000237126 -0.00944072 0.100895" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.071326 0.0133795 0.486731" xyaxes="-0.995396 0.0958477 0 0.00994799 0.103312 0.994599" fovy="69.4"/>
  </worldbody>
</mujoco>
