<mujoco model="hard-v2-275">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.285639" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.285639 0.0108854 -0.614652 0.448484" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0108854 -0.614652 0.448484 -0.0549396 -0.701602 0.514825" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0549396 -0.701602 0.514825 -0.0914373 -0.715421 0.589038" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0549396 -0.701602 0.514825 -0.0786501 -0.760972 0.577931" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.0108854 -0.614652 0.448484 -0.0722039 -0.651343 0.577037" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.0722039 -0.651343 0.577037 -0.0926816 -0.683156 0.679206" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0722039 -0.651343 0.577037 -0.0958613 -0.660195 0.69868" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="0.0108854 -0.614652 0.448484 0.0402158 -0.71994 0.521512" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="0.0402158 -0.71994 0.521512 0.0905299 -0.76721 0.598494" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.0402158 -0.71994 0.521512 0.0293403 -0.794775 0.573228" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.0402158 -0.71994 0.521512 0.0803097 -0.79636 0.560323" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.285639 0.119264 -0.579305 0.508345" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.119264 -0.579305 0.508345 0.273691 -0.56359 0.640501" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="0.273691 -0.56359 0.640501 0.387498 -0.587558 0.71167" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.273691 -0.56359 0.640501 0.329386 -0.58737 0.766667" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00848528" fromto="0.119264 -0.579305 0.508345 0.138708 -0.54477 0.67267" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.138708 -0.54477 0.67267 0.113581 -0.524101 0.797584" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.138708 -0.54477 0.67267 0.118961 -0.487948 0.788656" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.138708 -0.54477 0.67267 0.215867 -0.541385 0.770018" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.285639 0.00598966 -0.438833 0.535221" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="0.00598966 -0.438833 0.535221 -0.0367123 -0.353276 0.615376" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="0.00598966 -0.438833 0.535221 0.0382877 -0.451273 0.733063" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.0382877 -0.451273 0.733063 0.0299933 -0.483547 0.855815" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.0382877 -0.451273 0.733063 0.078613 -0.432759 0.796387" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.0382877 -0.451273 0.733063 0.0867986 -0.48024 0.848468" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.012" fromto="0.01 -0.5 0.285639 -0.10829 -0.558213 0.507147" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00848528" fromto="-0.10829 -0.558213 0.507147 -0.180302 -0.462903 0.645506" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.006" fromto="-0.180302 -0.462903 0.645506 -0.186701 -0.420237 0.741285" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.006" fromto="-0.180302 -0.462903 0.645506 -0.203366 -0.452908 0.759183" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00848528" fromto="-0.10829 -0.558213 0.507147 -0.248057 -0.550037 0.587132" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.006" fromto="-0.248057 -0.550037 0.587132 -0.306881 -0.484573 0.664353" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.006" fromto="-0.248057 -0.550037 0.587132 -0.311144 -0.526079 0.677983" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.003" fromto="0.0382877 -0.451273 0.733063 0.0105635 -0.36906 0.64226" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0628572 0.0242204 0.001" pos="0.0812074 -0.552886 0.829621" quat="0.709521 -0.126158 0.107161 -0.684968" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0626662 0.0247394 0.001" pos="0.0794 -0.805139 0.631697" quat="0.902679 -0.0862831 -0.406221 -0.112739" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0798161 0.0293454 0.001" pos="0.134233 -0.535724 0.787334" quat="0.918468 -0.0298142 0.118869 -0.376029" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.116109 0.0353835 0.001" pos="0.193842 -0.394998 0.748572" quat="0.72051 -0.653145 0.0299422 0.231021" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.100389 0.0331607 0.001" pos="-0.142563 -0.380112 0.611847" quat="0.0612929 -0.0310358 -0.411474 -0.908828" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0664142 0.0280012 0.001" pos="-0.269316 -0.47996 0.730439" quat="0.852071 -0.175669 -0.428412 0.244086" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0565618 0.0207019 0.001" pos="-0.22129 -0.368718 0.709532" quat="0.498222 0.0156219 0.175731 0.84891" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0943422 0.0371243 0.001" pos="0.211356 -0.434583 0.812554" quat="0.846942 0.452983 0.0194959 0.277697" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.124644 0.0440303 0.001" pos="0.00416607 -0.749729 0.712211" quat="0.812087 0.417753 -0.333184 -0.234489" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.110104 0.0412776 0.001" pos="-0.160462 -0.794493 0.495563" quat="0.302789 0.170797 0.102942 -0.93196" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0901368 0.027893 0.001" pos="0.0532915 -0.859355 0.488478" quat="0.552855 0.34387 0.055452 -0.756987" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0876125 0.0349218 0.001" pos="0.0292582 -0.348001 0.788398" quat="0.580826 0.180395 0.0150534 0.793645" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.060508 0.0200695 0.001" pos="0.117994 -0.792571 0.499004" quat="0.898927 -0.218472 0.363759 -0.108994" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.110483 0.0362005 0.001" pos="0.215331 -0.652347 0.828611" quat="0.702576 -0.0652015 -0.271565 -0.654514" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0941993 0.0379529 0.001" pos="-0.0503314 -0.56636 0.713739" quat="0.702978 0.434501 0.0613295 0.559705" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.079858 0.0320175 0.001" pos="0.0702191 -0.859715 0.593163" quat="0.581381 -0.234387 0.332424 -0.704665" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0441811 0.0172762 0.001" pos="-0.147021 -0.666795 0.671681" quat="0.0537887 0.107071 0.465146 0.877087" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0507691 0.0187788 0.001" pos="0.103097 -0.809809 0.552509" quat="0.766711 0.324253 0.0274744 -0.553408" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0936992 0.0305822 0.001" pos="0.216767 -0.46152 0.828042" quat="0.96779 0.115205 -0.169837 0.145825" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.082171 0.0247475 0.001" pos="-0.10076 -0.44102 0.774454" quat="0.964754 0.0882913 -0.239606 -0.0635815" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0752298 0.0305958 0.001" pos="-0.286805 -0.397911 0.649252" quat="0.763182 -0.169723 -0.0288634 0.622827" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.087923 0.0281831 0.001" pos="-0.268026 -0.530525 0.778876" quat="0.412817 -0.124353 0.0397761 -0.901408" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0649818 0.028691 0.001" pos="-0.229158 -0.470793 0.785498" quat="0.384917 -0.292802 -0.0818049 -0.871444" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.080859 0.0307401 0.001" pos="0.0280088 -0.812806 0.622964" quat="0.429654 -0.341853 -0.310335 -0.776032" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0479608 0.0198247 0.001" pos="0.316536 -0.537665 0.803113" quat="0.512642 0.367637 -0.00818343 0.77587" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.11581 0.0435569 0.001" pos="0.168837 -0.612723 0.867397" quat="0.437663 -0.370101 -0.203025 -0.793887" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0987983 0.0333678 0.001" pos="-0.277884 -0.532797 0.750526" quat="0.740385 0.0251618 -0.655711 -0.145743" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0541143 0.0203747 0.001" pos="0.157742 -0.753272 0.590431" quat="0.814383 -0.568347 -0.00993933 0.116886" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0562225 0.0217776 0.001" pos="-0.1618 -0.648499 0.67998" quat="0.068149 0.0347955 0.076996 0.994091" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0429816 0.0163896 0.001" pos="0.0118637 -0.330573 0.620816" quat="0.925212 -0.0809371 -0.192679 0.316713" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0880925 0.03612 0.001" pos="0.103159 -0.800764 0.658811" quat="0.78064 -0.0926828 -0.606909 -0.116926" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.062819 0.025359 0.001" pos="-0.296393 -0.556623 0.687637" quat="0.444918 -0.404632 -0.254442 -0.757351" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0484081 0.0216497 0.001" pos="0.0466689 -0.521856 0.872809" quat="0.378267 -0.218738 -0.034008 -0.898839" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0764094 0.0284401 0.001" pos="-0.111617 -0.573301 0.703729" quat="0.604235 0.162674 -0.025184 0.779617" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.101049 0.0443906 0.001" pos="0.203035 -0.741136 0.587089" quat="0.873917 -0.470106 -0.0100191 0.123161" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0589921 0.0219162 0.001" pos="-0.0427159 -0.707396 0.70636" quat="0.910551 0.0803511 -0.220147 -0.340553" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0885697 0.0304349 0.001" pos="-0.0119312 -0.82175 0.546658" quat="0.441573 -0.00255274 -0.153053 -0.884071" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0606724 0.0216804 0.001" pos="-0.0213498 -0.680457 0.692514" quat="0.841499 -0.484284 -0.192462 -0.142501" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.101278 0.0384033 0.001" pos="-0.108099 -0.475565 0.80405" quat="0.835301 -0.372673 -0.188097 -0.357779" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.103361 0.0447217 0.001" pos="0.0618716 -0.625245 0.813452" quat="0.509414 0.0667194 -0.402631 -0.757584" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.115023 0.0396514 0.001" pos="-0.434176 -0.505165 0.647678" quat="0.0731622 0.0716905 -0.0939238 -0.990296" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0624411 0.0268157 0.001" pos="0.0688716 -0.832772 0.52425" quat="0.853937 -0.0797154 0.299776 -0.417817" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0509047 0.0174529 0.001" pos="-0.267216 -0.464298 0.757848" quat="0.0780359 -0.0409025 0.151385 -0.984541" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0416858 0.015 0.001" pos="0.12636 -0.584687 0.764828" quat="0.693723 -0.173038 -0.140252 -0.684935" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0482778 0.0190126 0.001" pos="-0.145035 -0.372622 0.740296" quat="0.852364 0.320469 0.153439 0.383707" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0523677 0.0181979 0.001" pos="0.0398739 -0.806261 0.57307" quat="0.509978 -0.185865 0.15879 -0.824719" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0651454 0.0212273 0.001" pos="0.0342701 -0.833441 0.507117" quat="0.511778 0.496412 -0.07825 -0.696804" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0424697 0.0166968 0.001" pos="0.392504 -0.606354 0.656307" quat="0.909943 0.0235791 0.326892 -0.254145" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0645041 0.0221906 0.001" pos="0.0749694 -0.50097 0.827726" quat="0.506943 -0.533116 0.114644 -0.667572" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.110738 0.0342127 0.001" pos="0.023686 -0.67106 0.716297" quat="0.963866 -0.132287 -0.214827 -0.0855049" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0600693 0.0191082 0.001" pos="-0.0945495 -0.733999 0.712343" quat="0.672438 -0.237833 0.109519 -0.692292" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0726667 0.0289659 0.001" pos="-0.105367 -0.395168 0.753642" quat="0.906733 0.373118 -0.0397978 0.192441" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0718442 0.0288707 0.001" pos="0.0380723 -0.844414 0.507419" quat="0.681862 0.263016 0.190102 -0.655552" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0621618 0.0218864 0.001" pos="-0.0442107 -0.741856 0.691805" quat="0.883463 -0.183247 -0.00297981 -0.431167" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0590588 0.0184359 0.001" pos="0.0680596 -0.733025 0.654584" quat="0.31821 0.543555 -0.109263 0.768994" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.078522 0.0294988 0.001" pos="0.164434 -0.594449 0.815697" quat="0.426055 -0.388228 -0.160643 -0.801218" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.103989 0.0385528 0.001" pos="0.223267 -0.505568 0.827009" quat="0.927103 0.289001 -0.18051 0.156121" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.112001 0.0440783 0.001" pos="-0.117487 -0.571513 0.722582" quat="0.499039 0.368421 0.0595597 0.782099" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0937674 0.0337888 0.001" pos="0.402705 -0.688 0.692944" quat="0.761069 -0.253785 0.235453 -0.548571" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0778306 0.0235477 0.001" pos="-0.372603 -0.440036 0.616242" quat="0.131397 -0.358816 -0.356299 0.852664" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0969937 0.040754 0.001" pos="0.37087 -0.691181 0.759962" quat="0.750837 0.348497 -0.202917 -0.523085" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0530732 0.0188323 0.001" pos="-0.235998 -0.394053 0.760193" quat="0.501619 0.0583589 0.0335541 0.862465" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.076439 0.0239898 0.001" pos="-0.285605 -0.524991 0.733289" quat="0.475285 -0.558221 -0.286419 -0.616813" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.082403 0.0257938 0.001" pos="-0.266482 -0.388861 0.72637" quat="0.320732 0.18875 0.432163 0.821425" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0864392 0.0332216 0.001" pos="-0.136045 -0.357802 0.610878" quat="0.0024811 0.0018609 0.401168 -0.915999" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0862666 0.0330396 0.001" pos="0.00962029 -0.387457 0.846028" quat="0.349087 0.295704 -0.191213 0.868409" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0920727 0.0367599 0.001" pos="0.377976 -0.554583 0.804161" quat="0.493225 0.53707 -0.305504 0.612334" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.103912 0.0318126 0.001" pos="0.183252 -0.409858 0.749279" quat="0.97834 0.0428166 0.176333 0.0996232" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0527052 0.0236477 0.001" pos="-0.0309168 -0.659628 0.706626" quat="0.923773 0.307297 -0.219189 0.0645572" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0578137 0.0231354 0.001" pos="-0.12876 -0.804117 0.547446" quat="0.367386 0.14467 0.21838 -0.892417" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0472106 0.0189671 0.001" pos="0.0913322 -0.434035 0.774508" quat="0.524553 -0.0527691 0.13234 0.839372" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.101894 0.0347569 0.001" pos="-0.0822026 -0.557334 0.651298" quat="0.653211 0.196639 -0.213761 0.699253" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0892448 0.0352567 0.001" pos="0.10445 -0.768163 0.642048" quat="0.528523 0.640062 -0.359085 0.426663" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.083231 0.0332445 0.001" pos="0.165764 -0.817149 0.516565" quat="0.961952 0.0980558 0.218056 -0.132229" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0855688 0.0329856 0.001" pos="0.133937 -0.701167 0.660689" quat="0.846043 0.00401466 -0.363634 0.389826" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.10838 0.04241 0.001" pos="0.481654 -0.592076 0.632065" quat="0.926943 0.149483 0.336099 -0.0739534" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0851281 0.026484 0.001" pos="0.102999 -0.815017 0.63796" quat="0.929943 -0.0550494 -0.339973 -0.128818" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.102689 0.0415548 0.001" pos="-0.0472349 -0.762375 0.73101" quat="0.752593 -0.374424 0.0837381 -0.535162" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.107229 0.0462786 0.001" pos="-0.147316 -0.829562 0.509915" quat="0.439157 0.081991 0.362494 -0.817935" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0701095 0.0235314 0.001" pos="0.41596 -0.599137 0.6354" quat="0.927182 -0.0635685 0.357137 -0.0935147" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0988718 0.0389306 0.001" pos="-0.0155102 -0.783329 0.677267" quat="0.217656 0.505659 -0.244225 0.798304" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0772477 0.0252806 0.001" pos="0.160156 -0.447794 0.805093" quat="0.99048 -0.0457262 0.026061 0.127196" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.088373 0.0277703 0.001" pos="0.189068 -0.524208 0.855411" quat="0.904233 0.146489 -0.378568 -0.13263" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0876676 0.0283947 0.001" pos="-0.128071 -0.566337 0.715898" quat="0.575859 0.0525465 -0.150676 0.801824" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0660125 0.0256846 0.001" pos="0.0498126 -0.827432 0.626275" quat="0.347487 -0.448472 -0.155976 -0.808577" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.076347 0.0335755 0.001" pos="-0.246957 -0.471979 0.782713" quat="0.374966 -0.165339 -0.317095 -0.855286" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.121001 0.0419538 0.001" pos="-0.157221 -0.601164 0.605317" quat="0.473834 0.108379 -0.020384 0.873682" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0580058 0.0178681 0.001" pos="0.12659 -0.709412 0.606358" quat="0.898029 0.186096 -0.143239 0.372014" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.122087 0.0407274 0.001" pos="-0.231313 -0.456019 0.757649" quat="0.8454 -0.218692 -0.444289 0.200199" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.084326 0.0369957 0.001" pos="-0.0543236 -0.795228 0.624085" quat="-0.109246 -0.254671 0.432394 -0.858046" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0967397 0.031761 0.001" pos="0.0929886 -0.536391 0.812303" quat="0.744766 0.322376 -0.453748 -0.368115" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.059739 0.0237333 0.001" pos="0.0945462 -0.425743 0.759989" quat="0.40036 0.4043 0.709449 0.415855" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.116565 0.0462976 0.001" pos="0.413645 -0.486791 0.778548" quat="0.814534 -0.0191638 -0.371994 0.444733" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0473301 0.0184954 0.001" pos="0.0671521 -0.824634 0.604898" quat="0.520443 -0.203976 0.21515 -0.800776" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0565434 0.023613 0.001" pos="0.105163 -0.536831 0.809826" quat="0.808839 0.245496 -0.0798358 -0.528335" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.122483 0.05 0.001" pos="-0.279769 -0.496239 0.802383" quat="0.0939019 -0.387864 0.485244 -0.777998" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.115437 0.0473666 0.001" pos="0.00262845 -0.496575 0.725029" quat="0.0795363 0.0561766 0.41334 0.905355" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0844591 0.0349372 0.001" pos="0.112651 -0.848987 0.576752" quat="0.886695 0.364132 -0.125105 -0.255984" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0960819 0.0388457 0.001" pos="0.198909 -0.758306 0.575825" quat="0.993898 -0.000156732 0.102659 0.0403435" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.119907 0.05 0.001" pos="0.485313 -0.503582 0.67192" quat="0.928724 -0.000620685 0.158405 0.33523" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.112435 0.0377939 0.001" pos="-0.00579935 -0.488871 0.785518" quat="0.147816 -0.00393568 -0.0335665 0.988437" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0789404 0.03212 0.001" pos="0.106289 -0.441542 0.744893" quat="0.623172 -0.109547 -0.168215 0.755883" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0661225 0.0278696 0.001" pos="0.119609 -0.37835 0.757496" quat="0.871327 0.228474 0.260386 0.347547" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.108328 0.0418555 0.001" pos="0.420093 -0.637705 0.609411" quat="0.897971 0.120684 0.288635 -0.309472" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0421821 0.015 0.001" pos="-0.115796 -0.609436 0.654361" quat="0.479829 0.00133629 -0.212872 0.851145" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.122336 0.0445916 0.001" pos="0.451893 -0.637793 0.609336" quat="0.872209 0.27362 0.255978 -0.314418" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0520114 0.0175329 0.001" pos="0.0476064 -0.811651 0.615559" quat="0.402482 -0.239171 0.0576059 -0.881752" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0935399 0.0285827 0.001" pos="0.19595 -0.42061 0.766202" quat="0.831063 -0.377446 -0.191558 0.360798" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0459246 0.0189451 0.001" pos="-0.345958 -0.450869 0.631967" quat="0.360553 -0.22205 0.191908 0.885362" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0704579 0.023103 0.001" pos="0.0309467 -0.85448 0.5347" quat="0.490427 -0.115764 0.401812 -0.764609" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0895879 0.0398341 0.001" pos="-0.297986 -0.432669 0.725553" quat="0.105116 -0.0418215 -0.456074 0.882722" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0895886 0.0392926 0.001" pos="0.143135 -0.397326 0.878306" quat="0.876956 -0.0164102 -0.171056 0.448797" material="leaf"/>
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
    <body name="avocado" pos="0.0137323 -0.388936 0.562052" quat="0.985352 -0.117938 -0.123171 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0175089 0.0175089 0.0211591" pos="0 0 -0.00663843" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.012139 0.012139 0.0190675" pos="0 0 0.00872999" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0257975 0.00188602 6.5366e-05 0.0441757" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00188602 6.5366e-05 0.0441757 0.00754409 0.000261464 0.062554" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00754409 0.000261464 0.062554 0.0169742 0.000588294 0.0809323" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0286972 -0.0234086 0.595551" xyaxes="-0.986577 -0.163299 0 0.0133137 -0.0804355 0.996671" fovy="69.4"/>
  </worldbody>
</mujoco>
