<mujoco model="hard-v2-147">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.267683" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.267683 0.0121565 -0.655757 0.444637" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0121565 -0.655757 0.444637 -0.046041 -0.723028 0.594846" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.046041 -0.723028 0.594846 -0.0984123 -0.731727 0.690369" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.046041 -0.723028 0.594846 -0.0948744 -0.803993 0.681337" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.0121565 -0.655757 0.444637 0.0489565 -0.690418 0.613459" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="0.0489565 -0.690418 0.613459 0.111426 -0.69945 0.719696" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.0489565 -0.690418 0.613459 0.0542564 -0.77841 0.717585" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.267683 0.0749998 -0.608531 0.532381" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0749998 -0.608531 0.532381 0.179919 -0.705999 0.686481" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.179919 -0.705999 0.686481 0.220195 -0.798122 0.818074" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.179919 -0.705999 0.686481 0.269277 -0.797953 0.752217" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.179919 -0.705999 0.686481 0.237119 -0.722041 0.817378" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="0.0749998 -0.608531 0.532381 0.103078 -0.735105 0.689121" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.103078 -0.735105 0.689121 0.200633 -0.806923 0.795799" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.103078 -0.735105 0.689121 0.0592639 -0.793917 0.812882" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="0.0749998 -0.608531 0.532381 0.215909 -0.609797 0.697909" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.215909 -0.609797 0.697909 0.248728 -0.656406 0.83493" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.215909 -0.609797 0.697909 0.291258 -0.558704 0.841046" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.215909 -0.609797 0.697909 0.262325 -0.566197 0.837765" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.267683 0.115769 -0.483263 0.531477" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.115769 -0.483263 0.531477 0.264374 -0.454236 0.639705" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.264374 -0.454236 0.639705 0.338368 -0.450468 0.751474" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.264374 -0.454236 0.639705 0.326541 -0.378043 0.737009" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="0.115769 -0.483263 0.531477 0.279004 -0.449129 0.685191" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.279004 -0.449129 0.685191 0.322755 -0.405233 0.788151" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.279004 -0.449129 0.685191 0.346626 -0.451672 0.827148" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.279004 -0.449129 0.685191 0.335063 -0.39296 0.757226" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="0.115769 -0.483263 0.531477 0.238736 -0.520337 0.662591" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.238736 -0.520337 0.662591 0.300701 -0.46935 0.782977" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.238736 -0.520337 0.662591 0.306894 -0.483213 0.778609" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.238736 -0.520337 0.662591 0.352322 -0.508181 0.736795" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.012" fromto="0.01 -0.5 0.267683 -0.0210861 -0.44798 0.558448" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="-0.0210861 -0.44798 0.558448 -0.124543 -0.453489 0.721802" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.124543 -0.453489 0.721802 -0.209176 -0.41451 0.79304" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="-0.124543 -0.453489 0.721802 -0.154142 -0.404786 0.830612" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="-0.0210861 -0.44798 0.558448 -0.00597642 -0.301509 0.715705" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="-0.0210861 -0.44798 0.558448 -0.0927089 -0.33478 0.698264" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="-0.0927089 -0.33478 0.698264 -0.102004 -0.318972 0.742674" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="-0.0927089 -0.33478 0.698264 -0.124158 -0.312515 0.716109" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="-0.0927089 -0.33478 0.698264 -0.11271 -0.325832 0.755246" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.012" fromto="0.01 -0.5 0.267683 -0.0627463 -0.539783 0.497393" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00848528" fromto="-0.0627463 -0.539783 0.497393 -0.0625869 -0.440743 0.663176" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.006" fromto="-0.0625869 -0.440743 0.663176 -0.116755 -0.357411 0.771009" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.006" fromto="-0.0625869 -0.440743 0.663176 -0.11578 -0.397394 0.788462" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00848528" fromto="-0.0627463 -0.539783 0.497393 -0.082313 -0.562948 0.660208" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="-0.082313 -0.562948 0.660208 -0.134924 -0.597355 0.762542" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00489898" fromto="-0.082313 -0.562948 0.660208 -0.128409 -0.602132 0.753875" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.00489898" fromto="-0.082313 -0.562948 0.660208 -0.0512421 -0.59523 0.761417" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.003" fromto="-0.0878163 -0.40193 0.713401 -0.0218848 -0.348237 0.705026" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.112594 0.0454329 0.001" pos="-0.199623 -0.503687 0.864017" quat="0.404807 -0.480805 -0.0623282 -0.775289" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0450432 0.0180697 0.001" pos="0.359362 -0.503714 0.796081" quat="0.779056 0.364095 -0.238412 -0.451294" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0638281 0.028666 0.001" pos="0.291881 -0.463156 0.822602" quat="0.579886 -0.19189 -0.438337 -0.659371" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0530824 0.0162942 0.001" pos="-0.0844096 -0.324686 0.711794" quat="0.764844 0.0102318 0.180054 0.618458" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0517435 0.0218646 0.001" pos="0.285008 -0.44257 0.782924" quat="0.241401 0.390732 -0.340922 0.82026" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.111095 0.0476831 0.001" pos="0.0138239 -0.77392 0.715495" quat="0.877885 0.204658 -0.41638 -0.118577" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0783694 0.0251736 0.001" pos="0.270659 -0.79763 0.840978" quat="0.705262 -0.201032 -0.641604 -0.224803" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0928072 0.0349464 0.001" pos="0.368706 -0.630359 0.86318" quat="0.898231 0.228858 -0.195835 -0.320083" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0572188 0.0246995 0.001" pos="-0.181433 -0.34532 0.750114" quat="0.134376 0.00928828 0.0675768 -0.98858" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0488892 0.0206321 0.001" pos="0.224886 -0.801853 0.682393" quat="0.620794 0.38365 0.00746939 -0.683646" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0983786 0.0326788 0.001" pos="-0.226315 -0.382043 0.768431" quat="0.0427068 -0.103537 -0.258056 0.959616" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.1084 0.0398668 0.001" pos="-0.273923 -0.382454 0.818917" quat="0.0938418 -0.0424377 -0.101449 0.989495" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.117481 0.0470026 0.001" pos="0.314528 -0.329318 0.779144" quat="0.666421 0.15647 -0.12067 0.718915" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0813798 0.0339611 0.001" pos="-0.232158 -0.326602 0.763535" quat="0.607984 -0.0269961 0.203305 0.767003" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0688827 0.0304128 0.001" pos="0.179549 -0.887687 0.804105" quat="0.607134 0.0755912 -0.177511 -0.77082" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.118533 0.0452938 0.001" pos="0.338979 -0.443831 0.880627" quat="0.578635 -0.424082 -0.362538 -0.594897" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0958539 0.0429238 0.001" pos="0.357803 -0.355994 0.652408" quat="0.831659 -0.276039 0.162545 0.453569" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0704584 0.0261071 0.001" pos="-0.101672 -0.510783 0.753996" quat="0.611476 0.358225 -0.123012 0.694723" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0500339 0.0213134 0.001" pos="0.29523 -0.616564 0.856829" quat="0.87172 -0.312452 -0.282768 0.25004" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0603357 0.0244748 0.001" pos="-0.10507 -0.641822 0.786059" quat="0.275953 -0.258061 0.242882 -0.893455" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0665317 0.0216295 0.001" pos="-0.0733147 -0.43145 0.84916" quat="0.731956 -0.473988 -0.228123 -0.433054" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0994369 0.037735 0.001" pos="-0.0571985 -0.259731 0.773737" quat="0.864445 0.113796 0.0503306 0.487085" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.106483 0.0332898 0.001" pos="0.420636 -0.523173 0.763641" quat="0.898579 -0.400869 0.125275 -0.127143" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0726592 0.0289837 0.001" pos="-0.240291 -0.412405 0.83132" quat="0.0291548 -0.0321097 0.10625 -0.993393" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.10639 0.0382654 0.001" pos="0.188638 -0.853802 0.678255" quat="0.607088 -0.187663 0.416855 -0.649969" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0692539 0.021249 0.001" pos="0.134509 -0.855009 0.755404" quat="0.609122 -0.0481895 -0.0209437 -0.791334" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0406436 0.015 0.001" pos="-0.0293427 -0.644592 0.750648" quat="0.824759 -0.152539 0.185498 -0.511951" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0453285 0.0179864 0.001" pos="0.273572 -0.50183 0.850642" quat="0.590426 -0.0693843 -0.225395 0.771868" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.112409 0.0465328 0.001" pos="-0.22672 -0.384722 0.726338" quat="-0.0123994 0.0411778 -0.391156 -0.919319" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.105439 0.0384248 0.001" pos="0.349345 -0.708969 0.784577" quat="0.995564 0.0258599 0.0783845 0.0451702" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0771434 0.0282318 0.001" pos="0.176734 -0.636341 0.888824" quat="0.178429 0.278387 -0.200033 0.922307" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0688898 0.0219049 0.001" pos="0.383396 -0.428013 0.69993" quat="0.93666 -0.32946 0.0306671 -0.11482" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0980299 0.033049 0.001" pos="0.351692 -0.505792 0.763213" quat="0.928821 -0.0695277 0.140623 0.335682" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0464664 0.0195207 0.001" pos="0.283094 -0.415773 0.833912" quat="0.112809 -0.405774 -0.0406022 -0.906076" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0772319 0.0290242 0.001" pos="0.155663 -0.777819 0.858555" quat="0.135914 0.607003 -0.0731621 0.779565" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.124128 0.0456806 0.001" pos="-0.0229335 -0.310865 0.84546" quat="0.909951 -0.0752554 -0.251653 0.320931" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0621189 0.0221438 0.001" pos="0.348974 -0.450083 0.782664" quat="0.712596 0.101282 -0.370319 0.587207" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.111966 0.0386557 0.001" pos="0.438735 -0.439604 0.766823" quat="0.986596 -0.126139 0.0204777 -0.101477" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0772705 0.0329159 0.001" pos="0.225565 -0.475984 0.825192" quat="-0.202649 0.353994 0.504858 0.76075" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0812188 0.0286266 0.001" pos="0.327481 -0.359567 0.722361" quat="0.770411 -0.101676 -0.197094 0.597732" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0838603 0.0374597 0.001" pos="-0.173916 -0.401369 0.773174" quat="0.395625 -0.184193 0.181131 -0.881332" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0760766 0.0299675 0.001" pos="0.242497 -0.874433 0.751248" quat="0.756118 0.397635 0.0514623 -0.517227" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.075434 0.0335301 0.001" pos="0.379174 -0.588146 0.729969" quat="0.862583 0.0867598 -0.0837618 -0.491332" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0757463 0.031465 0.001" pos="-0.163519 -0.787867 0.627234" quat="0.0147037 0.143583 -0.456944 -0.877707" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0705379 0.0303176 0.001" pos="0.26928 -0.423 0.852506" quat="0.161144 -0.401813 -0.100787 -0.89578" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0987885 0.041673 0.001" pos="0.427432 -0.462737 0.667153" quat="0.913609 0.1337 0.343861 0.170886" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0680298 0.0204137 0.001" pos="0.399207 -0.410378 0.763957" quat="0.977867 -0.199901 0.0593427 0.0171713" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0513415 0.0203739 0.001" pos="0.273703 -0.763574 0.80981" quat="0.840507 -0.508582 -0.184373 0.0299845" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0991919 0.034978 0.001" pos="0.136802 -0.661412 0.833829" quat="0.0508373 -0.249921 0.20891 -0.944093" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0826438 0.0280283 0.001" pos="0.0213042 -0.585623 0.676413" quat="0.996172 0.00481213 0.0412545 -0.0769123" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.046889 0.0163845 0.001" pos="-0.00466808 -0.763431 0.680019" quat="0.195558 -0.0671899 -0.00137526 -0.978387" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.122217 0.05 0.001" pos="0.271747 -0.365735 0.688837" quat="0.703389 -0.203238 -0.0980847 0.674031" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0452393 0.0195056 0.001" pos="0.2808 -0.394242 0.77549" quat="0.0405338 0.479414 0.28791 0.828026" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0670239 0.0251553 0.001" pos="0.0375363 -0.289792 0.635431" quat="0.885333 0.107204 0.245334 0.380137" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.108738 0.0387926 0.001" pos="0.139506 -0.891815 0.82278" quat="0.416886 0.012611 -0.0730229 -0.905933" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.104722 0.0395665 0.001" pos="0.344347 -0.41008 0.673873" quat="0.849688 -0.0355239 0.0903629 0.518269" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0542558 0.0229939 0.001" pos="0.339117 -0.387161 0.845484" quat="0.636473 0.253181 0.00461718 0.728547" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0461879 0.0182628 0.001" pos="-0.105053 -0.464335 0.772246" quat="0.636392 -0.0831889 -0.353218 -0.680677" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0510502 0.0225829 0.001" pos="-0.0741187 -0.860927 0.659571" quat="0.74601 0.286006 -0.0533959 -0.599015" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0878735 0.0370311 0.001" pos="-0.197499 -0.801381 0.674674" quat="0.0167334 -0.0305182 0.127559 0.99122" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.116992 0.0478826 0.001" pos="-0.167399 -0.440564 0.779611" quat="0.506377 -0.149195 -0.0117008 -0.849227" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0664065 0.0206338 0.001" pos="0.258224 -0.63458 0.877148" quat="0.685835 -0.14902 -0.289324 -0.650934" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0580658 0.0218173 0.001" pos="-0.0577158 -0.282599 0.664078" quat="0.409215 -0.0480105 0.152055 0.898397" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0800921 0.0249178 0.001" pos="-0.147856 -0.819523 0.605789" quat="0.352789 -0.0293817 0.695613 -0.625139" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0796905 0.0337214 0.001" pos="0.0945013 -0.826266 0.647967" quat="0.732666 0.430278 -0.0588896 -0.524017" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.115619 0.0482421 0.001" pos="0.219779 -0.673134 0.769497" quat="0.911738 -0.0766061 -0.233667 0.329037" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.121032 0.0398088 0.001" pos="0.232249 -0.600287 0.877852" quat="0.690791 0.0700523 -0.253469 0.673538" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0711372 0.0266435 0.001" pos="0.32272 -0.303003 0.700195" quat="0.688226 -0.18068 0.0619917 0.699897" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0902911 0.0400694 0.001" pos="0.0998556 -0.736049 0.887699" quat="0.689113 0.454769 -0.217342 0.520644" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0902592 0.0382305 0.001" pos="0.185412 -0.539996 0.841327" quat="0.122545 0.377719 0.235577 0.887025" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.119782 0.05 0.001" pos="0.34792 -0.526485 0.870256" quat="0.621531 -0.312042 -0.592408 -0.406671" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0961553 0.0368898 0.001" pos="0.0602545 -0.243753 0.655073" quat="0.896387 -0.0654269 0.159869 0.40823" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.104143 0.0460384 0.001" pos="0.349442 -0.56373 0.754127" quat="0.7093 -0.33732 0.122843 -0.606645" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.100374 0.0433694 0.001" pos="-0.0772371 -0.556515 0.846673" quat="0.820686 0.21964 -0.397124 0.347167" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0638164 0.0253026 0.001" pos="0.351748 -0.544258 0.799088" quat="0.811918 -0.359096 0.0353758 -0.458899" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0701256 0.0234331 0.001" pos="0.353014 -0.383317 0.689876" quat="0.891005 -0.260941 0.0535538 0.367631" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.120121 0.0425676 0.001" pos="0.208154 -0.652863 0.92408" quat="0.248036 -0.493042 0.238861 -0.798957" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0918811 0.0317221 0.001" pos="-0.166473 -0.276361 0.722197" quat="0.490356 -0.164207 0.185893 0.835482" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.110235 0.0392313 0.001" pos="-0.232669 -0.293374 0.73975" quat="0.108643 -0.0962362 -0.272947 0.951018" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0582034 0.0198465 0.001" pos="0.249278 -0.49264 0.814285" quat="0.327045 -0.299465 -0.637296 -0.630251" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0797609 0.03208 0.001" pos="0.35829 -0.535798 0.723005" quat="0.844663 -0.117704 0.0319575 -0.521219" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0476593 0.0192156 0.001" pos="-0.159718 -0.653435 0.749638" quat="0.548325 0.0386021 0.129696 -0.825244" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0857389 0.036022 0.001" pos="0.33291 -0.566271 0.829332" quat="0.793165 -0.00410912 -0.314709 -0.521374" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.108434 0.0360917 0.001" pos="0.205099 -0.493498 0.843045" quat="0.206792 -0.380517 -0.354973 -0.828516" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0624048 0.0224576 0.001" pos="0.0243621 -0.329188 0.781317" quat="0.804379 -0.221242 -0.433003 -0.341372" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0682363 0.0228661 0.001" pos="0.319134 -0.633937 0.837938" quat="0.768271 0.42374 -0.385961 -0.285024" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0952321 0.0338331 0.001" pos="0.4097 -0.462068 0.744923" quat="0.982767 0.0221095 0.15759 0.0940493" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0534525 0.0232268 0.001" pos="-0.157689 -0.352982 0.763367" quat="0.305075 0.0135909 -0.53067 -0.790654" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0458279 0.0185706 0.001" pos="0.104631 -0.723295 0.686423" quat="0.709277 0.660348 -0.152403 0.19401" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.106606 0.046064 0.001" pos="0.268412 -0.462243 0.850245" quat="0.0555666 -0.457472 -0.00196063 -0.887484" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0550917 0.0214866 0.001" pos="-0.0365463 -0.31203 0.756396" quat="0.960523 -0.141489 -0.231775 0.0604697" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.101899 0.0358173 0.001" pos="0.00417345 -0.736777 0.81466" quat="0.225625 0.484642 -0.0258291 0.844718" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.119914 0.05 0.001" pos="-0.154932 -0.443789 0.856221" quat="0.372668 -0.430391 -0.0870153 -0.817503" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0845087 0.0266142 0.001" pos="-0.101489 -0.228293 0.771438" quat="0.724448 0.177648 0.0505499 0.664124" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0442669 0.015 0.001" pos="-0.0778445 -0.690101 0.727205" quat="0.807841 -0.144605 -0.448134 0.354482" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0908364 0.0306762 0.001" pos="-0.105073 -0.210426 0.712623" quat="0.740924 -0.154127 -0.124607 0.641677" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0915944 0.0277366 0.001" pos="0.377954 -0.50619 0.808057" quat="0.952154 -0.00829679 0.160254 0.260102" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0974113 0.0351669 0.001" pos="0.430282 -0.55927 0.677723" quat="0.885877 0.297809 0.172285 -0.311208" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0529671 0.0179707 0.001" pos="-0.13867 -0.664417 0.733654" quat="0.611058 0.159443 -0.0440158 -0.774111" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0998342 0.0312285 0.001" pos="-0.229042 -0.532507 0.773648" quat="0.290103 -0.0777191 -0.398812 0.866458" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0813578 0.0350197 0.001" pos="0.415236 -0.412985 0.712731" quat="0.967578 0.0224847 0.153324 0.199445" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.041596 0.0166151 0.001" pos="-0.131944 -0.554434 0.777949" quat="0.547957 0.342314 -0.106364 0.755812" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.114454 0.0483046 0.001" pos="-0.0318856 -0.80917 0.794314" quat="0.860319 0.056013 -0.506576 0.00973964" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0772494 0.0339318 0.001" pos="0.210281 -0.805892 0.780069" quat="0.68806 0.103013 -0.238265 -0.677636" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0765083 0.0323573 0.001" pos="0.393053 -0.428065 0.719588" quat="0.84298 0.109262 0.175883 0.496499" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0556491 0.016938 0.001" pos="-0.150743 -0.829851 0.649071" quat="0.205789 0.224263 -0.0308387 -0.952053" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0852669 0.0308633 0.001" pos="-0.127499 -0.840589 0.59546" quat="0.491423 -0.0159693 0.548993 -0.67591" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0502614 0.0208868 0.001" pos="-0.111133 -0.858043 0.648576" quat="0.465365 0.398585 -0.128524 -0.779773" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.103947 0.0331397 0.001" pos="0.213332 -0.449133 0.856286" quat="0.135438 0.364407 -0.0667786 0.918915" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.1056 0.0390271 0.001" pos="-0.17768 -0.643599 0.68245" quat="0.394555 -0.0179454 -0.029586 0.918221" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0812452 0.0339693 0.001" pos="-0.0349624 -0.856829 0.631085" quat="0.802404 0.248302 -0.0743944 -0.53755" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0801065 0.0251799 0.001" pos="0.311352 -0.45002 0.784142" quat="0.638731 -0.371245 -0.36751 -0.564922" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0922772 0.0293424 0.001" pos="0.212664 -0.726365 0.887754" quat="0.658583 0.248063 -0.431059 0.564732" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0747552 0.0284874 0.001" pos="0.16465 -0.590375 0.796685" quat="0.227397 0.324478 -0.0572634 0.916366" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0974265 0.0374874 0.001" pos="0.237787 -0.403285 0.793614" quat="0.497509 0.148205 -0.146108 0.842124" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0694061 0.030427 0.001" pos="0.271843 -0.422983 0.844331" quat="0.351689 0.211183 -0.492899 0.767312" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0674129 0.0261479 0.001" pos="-0.0864601 -0.386973 0.836311" quat="0.796097 -0.139103 -0.529214 -0.258481" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.063683 0.0199194 0.001" pos="0.364297 -0.439773 0.749833" quat="0.898227 0.198683 -0.324674 -0.219773" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.110152 0.0458085 0.001" pos="0.231346 -0.399867 0.873467" quat="0.0104254 0.367016 0.0320046 0.929606" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0847426 0.0314719 0.001" pos="0.330264 -0.606313 0.819895" quat="0.952674 0.208081 -0.0589738 0.213626" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0892146 0.0358192 0.001" pos="0.134775 -0.847486 0.85165" quat="0.174086 -0.244681 0.331642 -0.894337" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.079369 0.0290715 0.001" pos="-0.0423494 -0.406743 0.840546" quat="0.925768 -0.0408903 -0.373375 -0.0432823" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.096249 0.0317787 0.001" pos="0.000109679 -0.869277 0.683124" quat="0.502051 0.0677221 0.195213 -0.839792" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0746243 0.0288112 0.001" pos="0.242261 -0.406731 0.769154" quat="0.462977 0.240921 0.186685 0.832321" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.101336 0.0386783 0.001" pos="-0.193684 -0.688854 0.647896" quat="0.17453 -0.104234 -0.0522549 0.977724" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.122441 0.043319 0.001" pos="0.335285 -0.563525 0.887571" quat="0.744248 0.510863 0.0369248 0.428663" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0770517 0.0290266 0.001" pos="0.00879121 -0.839974 0.752948" quat="0.382886 -0.114104 0.574557 -0.714327" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0940682 0.0319775 0.001" pos="0.326086 -0.782656 0.799868" quat="0.940706 -0.151401 0.129519 -0.274546" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0516093 0.0191754 0.001" pos="0.293471 -0.482466 0.765476" quat="0.67277 -0.218934 -0.311378 -0.634423" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0443533 0.0178504 0.001" pos="-0.172872 -0.378189 0.809977" quat="0.766864 0.209414 -0.222831 0.56428" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0983953 0.0402416 0.001" pos="0.307791 -0.557884 0.79153" quat="0.672298 0.163599 -0.383578 -0.611652" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.112851 0.0452212 0.001" pos="-0.0636034 -0.696753 0.753761" quat="0.772108 0.317721 -0.339809 -0.432935" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0919001 0.0370546 0.001" pos="-0.225114 -0.59992 0.711841" quat="0.00223168 0.130099 -0.384331 -0.91398" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0527656 0.018992 0.001" pos="-0.0561069 -0.274225 0.72664" quat="0.8931 0.0565559 -0.0417059 0.444335" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.079265 0.0269677 0.001" pos="0.327575 -0.500435 0.820334" quat="0.901883 -0.180836 0.0239964 0.391572" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0780188 0.0343583 0.001" pos="-0.0747186 -0.379378 0.714402" quat="0.124279 -0.38836 -0.105461 -0.906978" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.09726 0.0344542 0.001" pos="0.388069 -0.319682 0.756256" quat="0.870414 -0.182447 0.068443 0.452115" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0557344 0.0190903 0.001" pos="0.329212 -0.502145 0.821972" quat="0.854357 -0.195863 0.0480163 0.478964" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0744491 0.0256957 0.001" pos="0.385291 -0.452055 0.759597" quat="0.951504 0.259764 0.153635 0.0596565" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.057442 0.0250482 0.001" pos="0.224431 -0.476335 0.766307" quat="0.297345 0.300231 -0.25411 0.869986" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0446471 0.0194233 0.001" pos="-0.0697328 -0.85746 0.673158" quat="0.759396 -0.366156 0.304146 -0.443557" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.0623211 0.0224698 0.001" pos="0.335792 -0.525207 0.789732" quat="0.756675 -0.139061 -0.0121732 -0.638715" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.0710993 0.0260008 0.001" pos="-0.162226 -0.327651 0.768667" quat="0.479866 0.0028267 0.244522 0.842573" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.108574 0.0336267 0.001" pos="-0.0332009 -0.193027 0.663161" quat="0.537588 -0.31756 -0.0643762 0.778467" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.110084 0.0364041 0.001" pos="0.328942 -0.337842 0.872575" quat="0.613771 0.246015 -0.0224008 0.74984" material="leaf"/>
    <geom name="leaf_145" type="ellipsoid" size="0.0907561 0.0371474 0.001" pos="-0.150172 -0.756013 0.756692" quat="0.301921 0.379878 -0.10618 0.867907" material="leaf"/>
    <geom name="leaf_146" type="ellipsoid" size="0.0566169 0.0174891 0.001" pos="-0.0559808 -0.330594 0.798698" quat="0.92184 0.215112 -0.320072 0.0386254" material="leaf"/>
    <geom name="leaf_147" type="ellipsoid" size="0.0670043 0.0289014 0.001" pos="0.263319 -0.649022 0.790412" quat="0.869776 -0.101025 -0.145887 0.460435" material="leaf"/>
    <geom name="leaf_148" type="ellipsoid" size="0.102163 0.0336419 0.001" pos="0.103207 -0.298496 0.758096" quat="0.814003 0.55077 -0.145119 0.113986" material="leaf"/>
    <geom name="leaf_149" type="ellipsoid" size="0.0921404 0.0309896 0.001" pos="0.339271 -0.416597 0.699223" quat="0.874774 -0.148324 0.0816387 0.453989" material="leaf"/>
    <geom name="leaf_150" type="ellipsoid" size="0.101856 0.0421281 0.001" pos="0.333966 -0.653117 0.817492" quat="0.926422 -0.131384 -0.0820708 -0.34314" material="leaf"/>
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
    <body name="avocado" pos="-0.0285258 -0.370633 0.598138" quat="0.999305 -0.0351113 0.0125426 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0222307 0.0222307 0.030179" pos="0 0 -0.00800273" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0162468 0.0162468 0.0276576" pos="0 0 0.0105241" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0361817 0.000437756 0.00164829 0.0602307" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000437756 0.00164829 0.0602307 0.00175102 0.00659317 0.0842798" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00175102 0.00659317 0.0842798 0.0039398 0.0148346 0.108329" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.00971539 -0.0164523 0.63462" xyaxes="-0.992005 0.126197 0 -0.0130399 -0.102504 0.994647" fovy="69.4"/>
  </worldbody>
</mujoco>
