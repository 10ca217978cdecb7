<mujoco model="hard-v2-034">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.286289" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.286289 0.0540451 -0.419699 0.496265" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0540451 -0.419699 0.496265 0.00312976 -0.337231 0.623403" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.00312976 -0.337231 0.623403 -0.0483992 -0.311869 0.701496" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.00312976 -0.337231 0.623403 -0.0189377 -0.301996 0.740424" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.00312976 -0.337231 0.623403 -0.0248958 -0.308922 0.719552" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.0540451 -0.419699 0.496265 0.0384813 -0.354315 0.639193" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.0384813 -0.354315 0.639193 0.0142333 -0.289022 0.707813" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.0384813 -0.354315 0.639193 0.0461131 -0.276679 0.709978" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0540451 -0.419699 0.496265 0.0299866 -0.307344 0.6225" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.0299866 -0.307344 0.6225 -0.00200608 -0.271737 0.720358" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.0299866 -0.307344 0.6225 -0.0105818 -0.241898 0.673788" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.0299866 -0.307344 0.6225 0.0422421 -0.238343 0.653815" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.286289 -0.083296 -0.441087 0.477814" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.083296 -0.441087 0.477814 -0.204754 -0.356102 0.552127" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.204754 -0.356102 0.552127 -0.284684 -0.27702 0.558193" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.204754 -0.356102 0.552127 -0.260379 -0.288776 0.634447" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.204754 -0.356102 0.552127 -0.253451 -0.273171 0.628209" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.083296 -0.441087 0.477814 -0.183897 -0.318737 0.55293" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.183897 -0.318737 0.55293 -0.204726 -0.25422 0.579377" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.183897 -0.318737 0.55293 -0.214425 -0.255842 0.56011" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.083296 -0.441087 0.477814 -0.115988 -0.430112 0.607436" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.115988 -0.430112 0.607436 -0.181691 -0.428708 0.68229" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.115988 -0.430112 0.607436 -0.100199 -0.405955 0.689579" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.115988 -0.430112 0.607436 -0.166183 -0.4158 0.672779" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.286289 -0.0669214 -0.572205 0.494621" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="-0.0669214 -0.572205 0.494621 -0.0748754 -0.628874 0.622693" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.0748754 -0.628874 0.622693 -0.114541 -0.623496 0.707578" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.0748754 -0.628874 0.622693 -0.0604425 -0.692699 0.712503" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.0669214 -0.572205 0.494621 -0.126385 -0.514677 0.609029" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.126385 -0.514677 0.609029 -0.160451 -0.429488 0.664654" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.126385 -0.514677 0.609029 -0.197324 -0.500911 0.679554" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="-0.0669214 -0.572205 0.494621 -0.184514 -0.535565 0.580823" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.184514 -0.535565 0.580823 -0.249714 -0.461954 0.633474" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.184514 -0.535565 0.580823 -0.248997 -0.530814 0.670503" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.012" fromto="0.01 -0.5 0.286289 0.0442758 -0.668858 0.541967" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00848528" fromto="0.0442758 -0.668858 0.541967 0.0973707 -0.696511 0.728078" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.006" fromto="0.0973707 -0.696511 0.728078 0.0835452 -0.67998 0.844202" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.006" fromto="0.0973707 -0.696511 0.728078 0.0790148 -0.711993 0.86176" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00848528" fromto="0.0442758 -0.668858 0.541967 0.0848533 -0.819192 0.643401" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.0848533 -0.819192 0.643401 0.116226 -0.924451 0.675734" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="0.0848533 -0.819192 0.643401 0.0968564 -0.933346 0.665083" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="0.0848533 -0.819192 0.643401 0.15059 -0.872277 0.760186" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.012" fromto="0.01 -0.5 0.286289 0.10597 -0.532019 0.568962" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00848528" fromto="0.10597 -0.532019 0.568962 0.160462 -0.585266 0.780392" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.006" fromto="0.160462 -0.585266 0.780392 0.1657 -0.58272 0.929286" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.006" fromto="0.160462 -0.585266 0.780392 0.234525 -0.64588 0.904295" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00848528" fromto="0.10597 -0.532019 0.568962 0.238359 -0.59013 0.719691" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.00489898" fromto="0.238359 -0.59013 0.719691 0.332998 -0.674608 0.801586" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.00489898" fromto="0.238359 -0.59013 0.719691 0.355603 -0.649587 0.784385" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.00489898" fromto="0.238359 -0.59013 0.719691 0.348915 -0.635247 0.785416" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.003" fromto="-0.0118112 -0.329877 0.646046 -0.0179472 -0.325623 0.640616" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0712189 0.0249632 0.001" pos="0.0471867 -0.28534 0.760561" quat="0.942793 0.17077 -0.218793 0.184686" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.112996 0.0353294 0.001" pos="0.255254 -0.497865 0.903123" quat="0.925667 -0.0120926 -0.114599 0.360363" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0773348 0.0265198 0.001" pos="-0.279499 -0.40658 0.568246" quat="0.391455 -0.407784 0.00342647 0.824902" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0605756 0.0225149 0.001" pos="0.00252283 -0.651195 0.696948" quat="0.969869 -0.144479 -0.189707 0.0499164" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0719314 0.0274388 0.001" pos="0.335491 -0.712366 0.766174" quat="0.730637 0.133545 -0.075001 -0.665365" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.120765 0.05 0.001" pos="-0.046593 -0.522103 0.714917" quat="0.772893 0.352651 -0.426181 -0.310876" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.107835 0.0393632 0.001" pos="0.0577393 -0.831282 0.81429" quat="0.10425 0.469443 -0.0269922 0.876371" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.119778 0.0430202 0.001" pos="-0.412061 -0.299119 0.596293" quat="0.0882929 -0.140206 -0.035902 -0.985524" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0879274 0.028989 0.001" pos="0.379343 -0.680435 0.694702" quat="0.880451 0.0235279 0.386984 -0.272941" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.112365 0.0337476 0.001" pos="0.315906 -0.743987 0.72132" quat="0.747533 0.00301954 0.17015 -0.642055" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.122019 0.0424278 0.001" pos="0.458053 -0.619116 0.809079" quat="0.977437 -0.0309571 -0.0345018 0.206079" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0785715 0.0269825 0.001" pos="0.14201 -0.926369 0.752651" quat="0.819766 0.0510799 -0.555713 -0.12868" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.108875 0.038504 0.001" pos="0.257333 -0.828935 0.729395" quat="0.987879 0.0632458 0.0461618 0.134031" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0556207 0.0218582 0.001" pos="0.212934 -0.687357 0.834451" quat="0.759428 -0.0060035 0.15029 -0.632966" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0861024 0.0341022 0.001" pos="0.0237207 -0.207644 0.653786" quat="0.687067 0.240167 0.486923 0.482871" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0948915 0.0382366 0.001" pos="-0.276405 -0.196809 0.483535" quat="0.726604 -0.0985703 0.392144 0.555476" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.121744 0.05 0.001" pos="0.4059 -0.736449 0.708153" quat="0.878631 0.14626 0.306542 -0.33563" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.124279 0.05 0.001" pos="-0.277063 -0.524241 0.650212" quat="0.370153 0.126782 -0.0180012 -0.920103" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0422068 0.0169182 0.001" pos="-0.207534 -0.436756 0.696324" quat="0.183028 -0.234494 -0.404198 -0.86495" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0421787 0.0173911 0.001" pos="0.0344221 -0.243995 0.667109" quat="0.630434 -0.118392 0.257399 0.722691" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.045386 0.0166898 0.001" pos="-0.0234961 -0.224554 0.692894" quat="0.525161 -0.0604857 0.0876019 0.844318" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0722904 0.0224607 0.001" pos="-0.165184 -0.458111 0.649909" quat="0.745229 -0.398764 -0.507816 0.166565" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.121332 0.05 0.001" pos="-0.17068 -0.370258 0.686511" quat="0.219283 -0.058718 0.477858 -0.848598" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0444237 0.015 0.001" pos="-0.164438 -0.357725 0.685246" quat="0.714855 -0.0605036 -0.203141 0.666375" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0805292 0.0308749 0.001" pos="-0.178796 -0.434414 0.562056" quat="0.371741 -0.362784 0.0215069 0.854244" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0698446 0.0312941 0.001" pos="0.140716 -0.663092 0.886504" quat="0.885874 -0.263431 -0.308963 0.224438" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0823945 0.0250484 0.001" pos="-0.229803 -0.409356 0.67259" quat="0.563884 0.12368 0.234928 0.782014" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0948014 0.0360206 0.001" pos="0.260058 -0.720962 0.832209" quat="0.837136 -0.107459 0.260316 -0.468926" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0449659 0.0189826 0.001" pos="0.293037 -0.689148 0.833104" quat="0.478025 -0.290907 -0.360514 -0.746254" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0814704 0.0312033 0.001" pos="-0.228633 -0.41346 0.662643" quat="0.546409 0.107536 0.265107 0.787141" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0604912 0.0193688 0.001" pos="0.169859 -0.801459 0.673812" quat="0.887621 -0.410761 -0.0988013 0.183418" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0670881 0.02552 0.001" pos="0.118402 -0.267022 0.682316" quat="0.929627 -0.300787 -0.0303074 0.210717" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.122667 0.0485077 0.001" pos="-0.0380488 -0.818985 0.662479" quat="0.753514 0.116402 0.143659 -0.630895" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.106835 0.0389953 0.001" pos="0.0424219 -0.208883 0.690585" quat="0.83807 0.0668771 0.00265049 0.541442" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.123356 0.042429 0.001" pos="-0.317399 -0.210439 0.54303" quat="0.422958 -0.25293 0.0845088 0.86602" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.090217 0.0292157 0.001" pos="0.00382176 -0.172746 0.695567" quat="0.704197 -0.0821965 -0.0237659 0.70483" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0970308 0.0413992 0.001" pos="0.367662 -0.573334 0.804159" quat="0.932728 -0.100375 -0.247456 0.242298" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0734519 0.0318751 0.001" pos="-0.287114 -0.25594 0.590904" quat="0.0227095 0.108314 0.344794 0.932132" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0851493 0.0264144 0.001" pos="-0.293962 -0.339696 0.713878" quat="0.525717 -0.23656 -0.446356 -0.684418" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.100452 0.0362055 0.001" pos="-0.265743 -0.180314 0.498039" quat="0.76171 -0.0427622 0.310163 0.567247" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.108349 0.0438797 0.001" pos="-0.158788 -0.346121 0.579432" quat="0.533365 -0.44801 -0.0207236 0.717202" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0685539 0.027546 0.001" pos="0.00236361 -0.685747 0.857187" quat="0.15481 0.0582828 -0.110231 0.980044" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.110599 0.0348147 0.001" pos="0.194643 -0.745082 0.879108" quat="0.942694 0.239004 -0.210566 -0.0993351" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.101932 0.0339992 0.001" pos="-0.209145 -0.687953 0.692361" quat="0.289149 0.0081831 0.110799 -0.950815" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.115723 0.0369254 0.001" pos="-0.171631 -0.178327 0.620505" quat="0.858881 0.217082 0.0977252 0.453484" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.11202 0.0441387 0.001" pos="0.132693 -0.690051 0.947257" quat="0.401234 -0.124457 -0.51136 -0.749689" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.062494 0.0275027 0.001" pos="-0.19269 -0.571405 0.693719" quat="0.606704 -0.13534 -0.217925 -0.752397" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0495076 0.0154175 0.001" pos="-0.185744 -0.48705 0.70951" quat="0.634257 -0.257496 -0.037087 -0.728038" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0593461 0.0241914 0.001" pos="0.290843 -0.685052 0.875637" quat="0.729895 0.588221 -0.0162577 -0.347828" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0859215 0.0298175 0.001" pos="-0.266748 -0.188529 0.574879" quat="0.656207 -0.0593026 0.342093 0.669962" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.104175 0.0352042 0.001" pos="0.0601957 -0.963207 0.588436" quat="0.528309 0.20429 0.285207 -0.773183" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0685595 0.024374 0.001" pos="-0.0374354 -0.7527 0.663463" quat="0.793577 -0.161672 0.326144 -0.487574" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0662004 0.0281922 0.001" pos="0.0523636 -0.305216 0.779144" quat="0.679652 0.690738 -0.187151 0.161025" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0501231 0.0198698 0.001" pos="0.276171 -0.626375 0.8531" quat="0.652916 -0.74861 0.0653144 0.0949631" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0670819 0.0221708 0.001" pos="-0.242081 -0.265298 0.640162" quat="0.0977498 0.473244 -0.0679993 0.872847" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.119448 0.0456923 0.001" pos="0.0415225 -0.545713 0.95787" quat="0.180156 0.0824681 -0.336237 0.920699" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0505897 0.0195294 0.001" pos="0.088198 -0.205728 0.620254" quat="0.908398 0.15856 0.31967 0.217905" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0857245 0.0319041 0.001" pos="-0.0927332 -0.415704 0.723921" quat="0.869235 0.193352 -0.356807 0.282374" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0879068 0.0274378 0.001" pos="0.151855 -0.639611 0.951977" quat="0.111474 -0.427049 -0.118626 -0.889455" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.107151 0.0466039 0.001" pos="-0.192887 -0.448035 0.7571" quat="0.03631 -0.345372 0.410061 -0.843356" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0945821 0.0389244 0.001" pos="-0.0176397 -0.665154 0.873503" quat="0.232675 0.0187505 -0.296402 0.926097" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.108593 0.043633 0.001" pos="0.0501495 -0.552724 0.945858" quat="0.148687 0.113539 -0.184285 0.964904" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.048555 0.0195343 0.001" pos="-0.0171949 -0.332637 0.731055" quat="0.0827127 -0.432408 0.262306 -0.858707" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0596098 0.0187912 0.001" pos="0.0943848 -0.591775 0.942327" quat="-0.0775647 -0.133947 0.789872 -0.593417" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0673809 0.0283248 0.001" pos="0.0716421 -0.227971 0.730069" quat="0.799785 0.196935 -0.527319 0.208555" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.11841 0.0393632 0.001" pos="-0.0482124 -0.164167 0.665112" quat="0.537455 0.0384459 0.235437 0.808847" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.112253 0.0439142 0.001" pos="-0.331878 -0.212314 0.553178" quat="0.212619 -0.359188 -0.228679 0.879479" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0634338 0.0240098 0.001" pos="-0.0248761 -0.424206 0.701628" quat="0.833952 -0.533567 -0.00201834 -0.140803" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.122017 0.0422032 0.001" pos="0.0204874 -0.997082 0.632239" quat="0.422365 0.0299259 0.244061 -0.872437" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0713963 0.0238056 0.001" pos="-0.234029 -0.439677 0.708776" quat="0.00851982 -0.272231 0.18706 -0.943836" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.11968 0.05 0.001" pos="0.085943 -0.321637 0.805963" quat="0.860573 0.0296999 -0.506397 -0.0457705" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0947844 0.0364235 0.001" pos="-0.077595 -0.211504 0.598984" quat="0.30116 -0.23609 0.225963 0.895826" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0514619 0.0159443 0.001" pos="0.261227 -0.687654 0.863348" quat="0.876527 0.0810742 0.169222 -0.443274" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0948933 0.0351393 0.001" pos="-0.109956 -0.303339 0.637319" quat="0.121221 -0.0510525 -0.0387977 0.990552" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0869856 0.0344249 0.001" pos="-0.246342 -0.459016 0.688176" quat="-0.0457526 -0.186288 0.428658 -0.882868" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0983233 0.0428137 0.001" pos="0.131208 -0.224157 0.598989" quat="0.908252 0.306222 0.243021 0.149153" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0781772 0.0269074 0.001" pos="0.308036 -0.591847 0.923229" quat="0.934351 0.146475 -0.0586536 0.319519" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0660733 0.0257385 0.001" pos="0.058365 -0.634832 0.844548" quat="0.426122 0.39345 0.320733 0.748831" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0800061 0.0359572 0.001" pos="0.0826802 -0.983255 0.612893" quat="0.430953 0.386248 0.00914 -0.81548" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0812121 0.0359308 0.001" pos="0.172416 -0.920126 0.622539" quat="0.869408 0.407431 0.0663945 -0.271516" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.113237 0.0409087 0.001" pos="0.412707 -0.721769 0.6974" quat="0.835224 -0.203147 0.452911 -0.236651" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.101277 0.032248 0.001" pos="-0.135007 -0.339103 0.59964" quat="0.738181 -0.234092 0.163431 0.611212" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.113593 0.05 0.001" pos="-0.00936714 -0.32354 0.803575" quat="0.115594 -0.528896 -0.00876125 -0.840732" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0937691 0.0322804 0.001" pos="-0.151386 -0.742398 0.700843" quat="0.298205 -0.0871921 0.149807 -0.938632" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0415135 0.015 0.001" pos="-0.218459 -0.229407 0.63556" quat="0.89203 0.117792 -0.015324 0.436087" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.106111 0.045944 0.001" pos="-0.183714 -0.385273 0.582458" quat="0.797148 -0.0265889 0.10631 0.593757" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0985027 0.0419037 0.001" pos="-0.114002 -0.26452 0.6715" quat="0.235251 -0.100853 -0.12314 0.958813" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0839246 0.0341156 0.001" pos="-0.171988 -0.576564 0.722883" quat="0.58948 -0.385347 -0.139183 -0.696168" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.109674 0.0479154 0.001" pos="0.284616 -0.547381 0.948771" quat="0.861193 0.00299526 -0.28486 0.420941" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.068698 0.0256427 0.001" pos="0.138205 -0.823456 0.827033" quat="0.617997 0.209982 -0.435544 0.61991" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0870185 0.0360179 0.001" pos="0.0606973 -0.194904 0.744289" quat="0.842761 0.311556 0.0228827 0.438363" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0936821 0.0403212 0.001" pos="-0.0767072 -0.403154 0.69034" quat="0.361077 -0.215429 0.103756 -0.901359" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0899553 0.0331668 0.001" pos="0.0587444 -0.250813 0.70719" quat="0.879545 -0.254689 -0.256616 0.309327" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0594092 0.0228674 0.001" pos="-0.258122 -0.527335 0.657595" quat="0.0929538 -0.431453 0.177978 -0.879506" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0531874 0.0232022 0.001" pos="0.0460568 -0.299945 0.748877" quat="0.971907 0.0582896 -0.215225 0.0753458" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.07975 0.035217 0.001" pos="-0.189121 -0.366447 0.601198" quat="0.312443 -0.496384 -0.199757 0.784907" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0967021 0.0325113 0.001" pos="-0.119784 -0.267616 0.686479" quat="0.222555 -0.0327198 0.143323 0.963772" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0543122 0.0223729 0.001" pos="0.0977924 -0.775833 0.849692" quat="0.735845 -0.265857 0.109133 -0.613142" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0531806 0.0232928 0.001" pos="-0.228729 -0.410322 0.646197" quat="0.0772651 -0.188019 0.181724 0.96211" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0728317 0.026919 0.001" pos="-0.0708832 -0.220195 0.702646" quat="0.255184 -0.206843 -0.324006 0.887196" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.116477 0.0415976 0.001" pos="0.0495458 -1.01902 0.61331" quat="0.483296 0.113332 0.300193 -0.814533" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.067621 0.0209484 0.001" pos="-0.0702682 -0.476425 0.711282" quat="0.815389 -0.18617 -0.158565 -0.524728" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0589487 0.0261178 0.001" pos="0.202914 -0.917201 0.733494" quat="0.882035 0.275318 0.0884934 -0.372" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0413175 0.0179215 0.001" pos="-0.137512 -0.381545 0.703091" quat="0.750696 -0.385857 -0.512555 0.157661" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0543186 0.0240149 0.001" pos="-0.0335812 -0.258281 0.737094" quat="0.23468 -0.528231 -0.133907 -0.804963" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0701496 0.0276313 0.001" pos="-0.217801 -0.423855 0.608064" quat="0.0256405 -0.31366 -0.554318 0.770514" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0992028 0.0428033 0.001" pos="0.38701 -0.555393 0.806578" quat="0.911367 -0.0235624 -0.232609 0.338745" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.100228 0.0400122 0.001" pos="-0.219072 -0.186176 0.615112" quat="0.785886 0.199009 0.204235 0.548695" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.091053 0.0342483 0.001" pos="0.284147 -0.664774 0.804149" quat="0.939426 0.143207 0.16085 -0.266642" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.124542 0.0476286 0.001" pos="0.340371 -0.70642 0.66212" quat="0.837278 0.199637 0.27271 -0.429814" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0972798 0.0304636 0.001" pos="-0.0476272 -0.199608 0.714212" quat="0.580418 0.14784 0.269818 0.753961" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0689132 0.0254713 0.001" pos="-0.00197269 -0.694288 0.870756" quat="0.0880061 0.0884087 0.210098 0.969689" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.111365 0.0409114 0.001" pos="-0.273954 -0.183379 0.474024" quat="0.684227 -0.272559 0.23391 0.63469" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0502274 0.0160756 0.001" pos="0.10806 -0.61798 0.818866" quat="0.229526 -0.200598 0.196969 -0.931816" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0493686 0.015 0.001" pos="-0.244504 -0.227323 0.62373" quat="0.748922 0.249865 0.29138 0.540167" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0904507 0.037972 0.001" pos="-0.227433 -0.340335 0.660394" quat="0.452245 -0.168427 -0.213316 0.849472" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.118386 0.046604 0.001" pos="0.329543 -0.664191 0.932576" quat="0.615194 0.343294 -0.59728 0.38333" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.083012 0.0293947 0.001" pos="-0.216593 -0.406243 0.566338" quat="0.715313 -0.125269 0.203972 0.656529" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0887233 0.0295787 0.001" pos="0.246522 -0.521192 0.950278" quat="0.918492 -0.214426 -0.175967 0.281833" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0434111 0.0152707 0.001" pos="0.134366 -0.629464 0.94055" quat="0.477424 -0.0731254 -0.159409 -0.860992" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.078916 0.0302328 0.001" pos="-0.0382221 -0.238222 0.725106" quat="0.225808 0.00430089 -0.339284 0.91317" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0631737 0.0274086 0.001" pos="0.180975 -0.691076 0.930158" quat="0.407358 -0.18134 -0.186097 -0.875524" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0892704 0.0338688 0.001" pos="-0.0122175 -0.313448 0.775697" quat="0.17713 -0.447048 -0.193299 -0.855224" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.107301 0.0461029 0.001" pos="-0.0156266 -0.26396 0.789239" quat="0.02988 -0.678598 0.0579401 -0.731611" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.112923 0.0383091 0.001" pos="0.054008 -0.984759 0.764064" quat="0.291714 -0.503278 0.0391573 -0.812454" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0690889 0.0281228 0.001" pos="0.264643 -0.641955 0.803407" quat="0.963898 0.00684082 0.186996 -0.189435" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0503804 0.0207003 0.001" pos="0.159371 -0.940634 0.6336" quat="0.886294 0.254035 0.257234 -0.289447" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0574538 0.0188071 0.001" pos="0.145166 -0.648482 0.865658" quat="0.961277 -0.0344903 -0.161929 0.220309" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0596592 0.0199687 0.001" pos="-0.167103 -0.400066 0.721366" quat="0.120622 0.197423 -0.343929 0.910048" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0782701 0.0261432 0.001" pos="0.285008 -0.587103 0.833579" quat="0.906357 0.39426 0.0905356 0.121979" material="leaf"/>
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
    <body name="avocado" pos="0.0140171 -0.352448 0.539095" quat="0.993074 -0.0584018 -0.101951 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0212776 0.0212776 0.0343135" pos="0 0 -0.00248626" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0194315 0.0194315 0.0335302" pos="0 0 0.0032696" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0347998 -0.00115818 0.00160953 0.0593004" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00115818 0.00160953 0.0593004 -0.00463271 0.00643814 0.0838009" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00463271 0.00643814 0.0838009 -0.0104236 0.0144858 0.108302" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.00682306 -0.0150397 0.581345" xyaxes="-0.998783 -0.049326 0 0.00520775 -0.10545 0.994411" fovy="69.4"/>
  </worldbody>
</mujoco>
