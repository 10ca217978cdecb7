<mujoco model="hard-v2-230">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.337827" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.337827 0.0631551 -0.514276 0.522158" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0631551 -0.514276 0.522158 0.0758171 -0.433095 0.632991" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.0758171 -0.433095 0.632991 0.0915387 -0.411572 0.732254" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.0758171 -0.433095 0.632991 0.139438 -0.392946 0.700471" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.0631551 -0.514276 0.522158 0.0648475 -0.505127 0.64089" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.0648475 -0.505127 0.64089 0.0690168 -0.52054 0.71999" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.0648475 -0.505127 0.64089 0.0813089 -0.516071 0.717575" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="0.0631551 -0.514276 0.522158 0.111105 -0.435364 0.643676" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.111105 -0.435364 0.643676 0.135921 -0.40712 0.744929" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.111105 -0.435364 0.643676 0.172035 -0.391713 0.702873" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.012" fromto="0.01 -0.5 0.337827 -0.0196057 -0.420791 0.507219" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.0069282" fromto="-0.0196057 -0.420791 0.507219 -0.0157093 -0.300887 0.560639" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.0157093 -0.300887 0.560639 -0.0181314 -0.26003 0.604944" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="-0.0157093 -0.300887 0.560639 -0.00557763 -0.259671 0.565394" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.0157093 -0.300887 0.560639 -0.0278946 -0.26001 0.571979" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="-0.0196057 -0.420791 0.507219 0.0322641 -0.369689 0.615239" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.0322641 -0.369689 0.615239 0.0660393 -0.303224 0.651125" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.0322641 -0.369689 0.615239 0.0556207 -0.351886 0.691244" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="-0.0196057 -0.420791 0.507219 0.0149639 -0.330819 0.592203" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.0149639 -0.330819 0.592203 0.0794937 -0.282584 0.652077" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.0149639 -0.330819 0.592203 0.00907439 -0.293016 0.6684" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.0149639 -0.330819 0.592203 0.0585735 -0.288186 0.66948" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.012" fromto="0.01 -0.5 0.337827 -0.0448328 -0.541535 0.517206" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00848528" fromto="-0.0448328 -0.541535 0.517206 -0.128236 -0.515673 0.604861" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.128236 -0.515673 0.604861 -0.184778 -0.472569 0.64851" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.128236 -0.515673 0.604861 -0.166054 -0.521342 0.681448" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.128236 -0.515673 0.604861 -0.200572 -0.538028 0.652525" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00848528" fromto="-0.0448328 -0.541535 0.517206 -0.162921 -0.570914 0.569178" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.162921 -0.570914 0.569178 -0.212793 -0.60766 0.639239" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.162921 -0.570914 0.569178 -0.234768 -0.564398 0.63083" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.162921 -0.570914 0.569178 -0.247507 -0.576537 0.57306" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.012" fromto="0.01 -0.5 0.337827 0.0207912 -0.586588 0.519099" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00848528" fromto="0.0207912 -0.586588 0.519099 0.0454877 -0.696987 0.568653" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.006" fromto="0.0454877 -0.696987 0.568653 0.0434253 -0.764233 0.626561" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.006" fromto="0.0454877 -0.696987 0.568653 0.0715353 -0.751232 0.645477" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00848528" fromto="0.0207912 -0.586588 0.519099 0.0478604 -0.725336 0.566841" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.006" fromto="0.0478604 -0.725336 0.566841 0.0425782 -0.801903 0.654834" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.006" fromto="0.0478604 -0.725336 0.566841 0.0152202 -0.821966 0.616458" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.003" fromto="0.0421928 -0.362121 0.647548 0.0607241 -0.365713 0.642695" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0981132 0.0332355 0.001" pos="0.0657115 -0.182029 0.614503" quat="0.685098 0.162926 0.316604 0.635498" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0765377 0.026039 0.001" pos="0.0724888 -0.826062 0.570709" quat="0.806225 0.0816208 0.252008 -0.528991" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0743107 0.0312255 0.001" pos="-0.307979 -0.592552 0.588124" quat="0.167308 0.249273 0.00790854 -0.953839" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.120147 0.0474788 0.001" pos="-0.311042 -0.466632 0.546761" quat="0.46984 -0.00433509 0.194831 0.860972" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0760436 0.024535 0.001" pos="0.160134 -0.737222 0.660476" quat="0.978388 -0.172635 -0.0963177 0.0606423" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.106141 0.0387802 0.001" pos="0.173763 -0.704397 0.682973" quat="0.936492 -0.233881 -0.227965 0.12773" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0533811 0.0219435 0.001" pos="0.0338238 -0.738177 0.683793" quat="0.214171 0.617839 -0.0689232 0.753429" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0453038 0.0180244 0.001" pos="0.0703365 -0.39859 0.699313" quat="0.270788 0.142472 -0.182026 0.934474" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0623035 0.0199476 0.001" pos="0.0697346 -0.441191 0.716342" quat="0.619028 0.297494 0.0117431 0.726748" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0478345 0.0153677 0.001" pos="0.00793435 -0.527421 0.689217" quat="0.0685455 -0.1699 0.38417 -0.904903" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0581897 0.0174914 0.001" pos="-0.174675 -0.452756 0.704937" quat="0.623113 0.225576 0.00724754 0.748861" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.106335 0.0356405 0.001" pos="-0.0243666 -0.495702 0.769354" quat="0.109862 0.243255 -0.105901 0.957884" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.107296 0.033493 0.001" pos="0.00545711 -0.389662 0.73406" quat="0.684403 -0.10112 -0.43099 -0.579322" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.112849 0.045026 0.001" pos="0.0644027 -0.826768 0.718686" quat="0.745751 -0.31373 -0.458309 -0.367942" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0670838 0.0259565 0.001" pos="-0.0546444 -0.849489 0.583304" quat="0.232789 0.142269 0.311176 -0.910351" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0779776 0.023691 0.001" pos="0.167627 -0.475985 0.701084" quat="0.856373 0.290613 -0.309487 -0.293917" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0577968 0.0203483 0.001" pos="-0.163733 -0.455021 0.711374" quat="0.669045 0.261374 -0.0357716 0.694826" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0847386 0.0360419 0.001" pos="-0.24339 -0.460319 0.672218" quat="0.293638 -0.136592 -0.309515 0.894047" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0858242 0.0347936 0.001" pos="-0.221898 -0.472642 0.64484" quat="0.446499 0.494363 0.345483 0.660973" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0477171 0.0159882 0.001" pos="0.0782376 -0.293558 0.686799" quat="0.735088 0.374104 0.294001 0.482965" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.116804 0.0402268 0.001" pos="-0.104475 -0.814859 0.591427" quat="0.0906494 0.017917 0.228898 -0.969055" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0470616 0.0164543 0.001" pos="0.0654429 -0.768457 0.695705" quat="0.823304 0.0173336 -0.518113 0.231147" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0837098 0.0289982 0.001" pos="-0.0290146 -0.204232 0.648145" quat="0.553523 -0.0260262 0.146832 0.819375" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0434653 0.0181607 0.001" pos="0.0870368 -0.398157 0.66074" quat="0.883183 0.313963 -0.208773 -0.278979" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0516703 0.0181197 0.001" pos="0.18507 -0.342424 0.664175" quat="0.792563 -0.178607 0.163705 0.559592" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0950621 0.0416616 0.001" pos="0.0670911 -0.461279 0.811585" quat="0.351769 -0.252135 -0.237485 -0.869648" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0546049 0.020885 0.001" pos="0.143785 -0.338976 0.738449" quat="0.544432 -0.0258779 -0.501344 0.671996" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0629071 0.0228689 0.001" pos="0.11145 -0.239973 0.638673" quat="0.914853 -0.0490189 0.19743 0.348802" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0468226 0.0198389 0.001" pos="0.0994143 -0.742738 0.625548" quat="0.920268 -0.313151 -0.179689 -0.150851" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.114983 0.05 0.001" pos="-0.0523001 -0.30922 0.720306" quat="0.571445 -0.204976 -0.582797 -0.54017" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0838426 0.0316595 0.001" pos="-0.136765 -0.642865 0.676683" quat="0.760934 -0.458336 -0.167713 -0.427528" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0938093 0.0322463 0.001" pos="0.147592 -0.593008 0.687588" quat="0.911996 0.0400362 -0.0136923 -0.408011" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0630258 0.0201442 0.001" pos="0.025926 -0.212828 0.597062" quat="0.912987 0.0585124 -0.160383 0.370551" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.119325 0.0364779 0.001" pos="0.0757082 -0.297523 0.700251" quat="0.546173 0.172073 0.168461 0.802314" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.108413 0.0445886 0.001" pos="-0.327253 -0.525873 0.561983" quat="0.174905 -0.269571 0.0277351 0.946557" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0746893 0.0314482 0.001" pos="-0.194744 -0.573032 0.701104" quat="0.738239 -0.262917 -0.567006 -0.253738" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0941095 0.0363042 0.001" pos="0.0880582 -0.625634 0.712992" quat="0.765233 0.0659766 -0.0792152 -0.635446" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.119835 0.0370384 0.001" pos="0.143328 -0.418511 0.759172" quat="0.878534 0.0781179 -0.177579 0.436511" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0473534 0.0205212 0.001" pos="0.0209544 -0.781058 0.664191" quat="0.315333 -0.00450626 -0.511742 -0.799165" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.117371 0.0477725 0.001" pos="0.0272803 -0.174958 0.491135" quat="0.554708 -0.62672 -0.0752588 0.542085" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.113497 0.0456073 0.001" pos="-0.209176 -0.530866 0.738488" quat="0.618062 0.339481 -0.313859 0.635803" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.053451 0.0197035 0.001" pos="-0.291572 -0.556178 0.621324" quat="0.14485 0.396422 0.0442743 0.905488" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0833561 0.0307378 0.001" pos="-0.152688 -0.594294 0.698615" quat="0.729078 -0.153292 -0.375726 -0.55116" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0949739 0.0399695 0.001" pos="-0.0814075 -0.488032 0.73254" quat="0.873803 -0.250338 -0.41451 0.0445047" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.048808 0.0208153 0.001" pos="0.0899682 -0.841824 0.643419" quat="0.909794 0.206298 -0.00284752 -0.36015" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0509877 0.0194029 0.001" pos="0.110308 -0.363127 0.751624" quat="0.444444 0.285915 -0.385502 0.75638" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.110364 0.0344278 0.001" pos="0.0562995 -0.309457 0.680179" quat="0.888637 0.0480158 -0.443779 -0.105255" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.111578 0.0406036 0.001" pos="-0.0464166 -0.186321 0.470663" quat="0.3895 -0.432401 0.0604288 0.810967" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0888813 0.0378609 0.001" pos="0.0736439 -0.341307 0.733899" quat="0.814987 -0.382859 -0.207135 -0.382505" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0977017 0.037478 0.001" pos="-0.2935 -0.563131 0.472966" quat="0.273918 -0.448124 0.345596 0.777636" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0907987 0.033174 0.001" pos="-0.263282 -0.515586 0.646937" quat="0.0434506 -0.0984724 0.197704 0.974335" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0840351 0.0272899 0.001" pos="-0.198884 -0.608632 0.660053" quat="0.506114 -0.153631 0.242259 -0.813361" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0670029 0.0274152 0.001" pos="-0.170979 -0.533569 0.717287" quat="0.706915 -0.15049 -0.669081 -0.173074" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0647834 0.0280483 0.001" pos="-0.232193 -0.515925 0.694048" quat="0.297577 -0.322932 -0.0100943 -0.898366" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0674704 0.0234072 0.001" pos="0.201649 -0.358129 0.73593" quat="0.911967 0.258483 0.140828 0.285781" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0590249 0.0257975 0.001" pos="-0.000129634 -0.510408 0.742672" quat="0.0920473 0.158975 -0.150447 0.971401" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0517164 0.0187038 0.001" pos="0.0505953 -0.261461 0.577894" quat="0.912043 0.36096 -0.0493629 0.188281" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.061625 0.0248932 0.001" pos="0.122266 -0.327395 0.682329" quat="0.925611 0.25699 -0.166162 -0.222692" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0980188 0.0353807 0.001" pos="-0.0382835 -0.882155 0.538962" quat="0.449609 0.236614 0.325398 -0.797485" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0650731 0.0275804 0.001" pos="0.105936 -0.300914 0.596843" quat="0.875506 -0.450874 0.0888775 0.149339" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.103742 0.0401028 0.001" pos="-0.231557 -0.536552 0.727832" quat="0.413837 -0.294079 -0.324396 -0.798138" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0745744 0.0268392 0.001" pos="0.195335 -0.34002 0.638636" quat="0.852067 0.0434172 0.329848 0.4041" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0519327 0.0158231 0.001" pos="0.0817728 -0.305563 0.585331" quat="0.8135 0.308672 0.473663 0.136317" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0702637 0.0277005 0.001" pos="-0.175406 -0.59802 0.714611" quat="0.774345 0.339173 -0.46068 0.270417" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0946246 0.0387259 0.001" pos="-0.296812 -0.589694 0.57771" quat="0.0149987 -0.150013 0.0145672 0.988463" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.11298 0.0379532 0.001" pos="0.209199 -0.308268 0.719074" quat="0.869723 0.200943 0.163861 0.419945" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0549612 0.0229679 0.001" pos="-0.267117 -0.559816 0.512353" quat="0.090618 -0.51277 -0.0711929 0.850756" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.113168 0.05 0.001" pos="0.0909837 -0.856874 0.582337" quat="0.675009 0.374211 -0.0718602 -0.631795" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0693937 0.0262337 0.001" pos="-0.236592 -0.540302 0.644378" quat="0.13723 0.0898473 0.147478 -0.97537" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.103171 0.0335735 0.001" pos="-0.261986 -0.579509 0.465183" quat="0.128109 0.515059 0.162217 -0.831858" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0535156 0.0177233 0.001" pos="0.0865548 -0.347098 0.673357" quat="0.821126 -0.369791 -0.0718355 -0.428773" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.124746 0.05 0.001" pos="-0.0770209 -0.849965 0.618497" quat="0.25768 0.0241607 0.0845461 -0.962221" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.098488 0.0318349 0.001" pos="-0.00406489 -0.32265 0.748623" quat="-0.00273073 -0.520333 0.208382 -0.828145" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0903158 0.0302155 0.001" pos="0.112705 -0.421417 0.747618" quat="0.808567 0.00946474 -0.197661 0.55413" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0764243 0.0231339 0.001" pos="0.115731 -0.257921 0.589184" quat="0.802013 -0.358525 0.236935 0.414845" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0982018 0.0322099 0.001" pos="-0.190334 -0.48793 0.758348" quat="0.528265 -0.428195 -0.512114 -0.524714" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0576898 0.023652 0.001" pos="-0.255093 -0.629579 0.655772" quat="0.519449 -0.300599 0.126754 -0.789776" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0789005 0.0318324 0.001" pos="-0.0145206 -0.881473 0.550187" quat="0.452675 0.369759 0.12463 -0.801767" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0406012 0.0153399 0.001" pos="0.0871696 -0.812 0.620187" quat="0.937514 0.0819188 0.0301529 -0.33682" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.112336 0.0340888 0.001" pos="0.140545 -0.269338 0.718595" quat="0.609547 -0.069301 -0.188471 0.766895" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0782103 0.0300973 0.001" pos="-0.244568 -0.466978 0.693809" quat="0.488165 0.160281 -0.178106 0.839216" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0475961 0.017991 0.001" pos="0.0616115 -0.847154 0.641955" quat="0.919432 -0.0485951 -0.243146 -0.305228" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.100039 0.0431039 0.001" pos="-0.0222689 -0.530787 0.759753" quat="0.165003 -0.177143 -0.42044 -0.874428" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0445936 0.0191298 0.001" pos="-0.0467175 -0.302733 0.683263" quat="0.0149462 -0.171099 0.30465 -0.936851" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0736471 0.0321016 0.001" pos="0.107308 -0.381759 0.78233" quat="0.255729 0.503369 -0.270754 0.779689" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.110808 0.0421011 0.001" pos="-0.0373322 -0.797238 0.663098" quat="0.200317 -0.24363 0.279791 -0.906771" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0645622 0.0277686 0.001" pos="-0.0234933 -0.805678 0.614972" quat="0.267755 0.0881166 -0.0434327 -0.958466" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.122173 0.041161 0.001" pos="-0.0259506 -0.259303 0.719401" quat="0.348282 0.320382 -0.089106 0.876422" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0776641 0.0303133 0.001" pos="-0.3077 -0.584692 0.579965" quat="0.143224 0.250475 0.114779 -0.950565" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.069213 0.0289918 0.001" pos="-0.272792 -0.508577 0.58467" quat="0.431282 0.122938 0.0781501 0.890379" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0418618 0.0183493 0.001" pos="-0.235154 -0.486181 0.628184" quat="0.132714 0.152303 0.139976 -0.969328" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0934304 0.037996 0.001" pos="-0.0100094 -0.878115 0.604485" quat="0.504387 0.00130042 0.355974 -0.786686" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0896855 0.0332934 0.001" pos="0.120696 -0.31878 0.684564" quat="0.691642 0.132017 0.145351 0.695037" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.121383 0.05 0.001" pos="0.204568 -0.363646 0.675056" quat="0.929173 -0.291065 -0.0711311 0.216469" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0580516 0.0241566 0.001" pos="0.139075 -0.30415 0.652307" quat="0.915203 -0.402861 -0.00485092 -0.00905677" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.076204 0.0239693 0.001" pos="0.144828 -0.798184 0.618238" quat="0.949373 0.0222659 0.150848 -0.274665" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.047799 0.0150968 0.001" pos="-0.0357458 -0.302947 0.638945" quat="0.164807 -0.568664 0.0956114 -0.800199" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0582143 0.019774 0.001" pos="-0.231401 -0.52489 0.590396" quat="-0.0348625 -0.316958 -0.201853 0.926055" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0555957 0.0227837 0.001" pos="-0.240747 -0.509113 0.607532" quat="0.154494 -0.263678 -0.0775999 0.948991" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0459771 0.018281 0.001" pos="0.102118 -0.326389 0.678678" quat="0.902589 0.277032 -0.224923 -0.240823" material="leaf"/>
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
    <body name="avocado" pos="0.0499102 -0.359593 0.548857" quat="0.988926 -0.0649265 0.133452 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0207803 0.0207803 0.0267188" pos="0 0 -0.00141105" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0194416 0.0194416 0.0262742" pos="0 0 0.00185563" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0261298 -0.00158151 -0.00203402 0.0480109" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00158151 -0.00203402 0.0480109 -0.00632606 -0.0081361 0.069892" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00632606 -0.0081361 0.069892 -0.0142336 -0.0183062 0.0917731" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.00244376 0.0296433 0.575872" xyaxes="-0.99391 -0.110194 0 0.00366153 -0.0330259 0.999448" fovy="69.4"/>
  </worldbody>
</mujoco>
