<mujoco model="hard-v1-142">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.369701" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.369701 -0.0369884 -0.444649 0.530636" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0369884 -0.444649 0.530636 -0.0199087 -0.366767 0.608411" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0199087 -0.366767 0.608411 0.0107167 -0.306557 0.62925" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0199087 -0.366767 0.608411 0.0124742 -0.324334 0.662445" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.0369884 -0.444649 0.530636 -0.0419944 -0.412969 0.65262" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.0419944 -0.412969 0.65262 -0.0223132 -0.407214 0.726622" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0419944 -0.412969 0.65262 -0.0132202 -0.385965 0.732424" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="-0.0369884 -0.444649 0.530636 -0.123259 -0.379292 0.586875" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.123259 -0.379292 0.586875 -0.157181 -0.313429 0.646387" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.123259 -0.379292 0.586875 -0.184103 -0.315385 0.598894" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.012" fromto="0.01 -0.5 0.369701 -0.0368271 -0.588978 0.494434" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00848528" fromto="-0.0368271 -0.588978 0.494434 -0.142817 -0.649941 0.512652" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.006" fromto="-0.142817 -0.649941 0.512652 -0.199862 -0.730671 0.513414" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="-0.142817 -0.649941 0.512652 -0.199658 -0.721036 0.530178" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="-0.0368271 -0.588978 0.494434 -0.0138528 -0.672125 0.567954" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.0138528 -0.672125 0.567954 0.0084484 -0.752298 0.599267" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.0138528 -0.672125 0.567954 0.0169117 -0.729071 0.590824" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.0138528 -0.672125 0.567954 -0.00839095 -0.701226 0.649954" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.012" fromto="0.01 -0.5 0.369701 0.0584995 -0.611934 0.542937" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00848528" fromto="0.0584995 -0.611934 0.542937 0.146085 -0.734104 0.584556" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.006" fromto="0.146085 -0.734104 0.584556 0.165088 -0.85044 0.614667" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.006" fromto="0.146085 -0.734104 0.584556 0.163676 -0.817614 0.650713" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="0.0584995 -0.611934 0.542937 0.173607 -0.650347 0.658067" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="0.173607 -0.650347 0.658067 0.267351 -0.700302 0.689623" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="0.173607 -0.650347 0.658067 0.223422 -0.721806 0.746117" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.012" fromto="0.01 -0.5 0.369701 0.0409221 -0.482479 0.523932" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00848528" fromto="0.0409221 -0.482479 0.523932 0.0177209 -0.455121 0.629725" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.006" fromto="0.0177209 -0.455121 0.629725 -0.0138629 -0.441471 0.710601" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.006" fromto="0.0177209 -0.455121 0.629725 -0.0201196 -0.433981 0.707229" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00848528" fromto="0.0409221 -0.482479 0.523932 0.0288054 -0.464271 0.619705" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.006" fromto="0.0288054 -0.464271 0.619705 0.00808836 -0.467729 0.688724" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.006" fromto="0.0288054 -0.464271 0.619705 0.0285124 -0.468277 0.681241" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.003" fromto="-0.0264097 -0.398343 0.695844 0.0652294 -0.391073 0.660342" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0829684 0.0294553 0.001" pos="-0.254913 -0.315397 0.53119" quat="-0.122919 0.351427 -0.306576 -0.876014" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.115106 0.0388374 0.001" pos="0.0623842 -0.918591 0.595546" quat="0.291116 0.169114 -0.308229 -0.889745" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0506951 0.0199357 0.001" pos="0.286862 -0.729675 0.730975" quat="0.991343 0.00873248 0.115715 -0.0614271" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0855858 0.0299463 0.001" pos="0.21496 -0.804227 0.528943" quat="0.792341 0.441094 0.175613 -0.383135" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0595894 0.0221387 0.001" pos="-0.184812 -0.77895 0.554658" quat="0.604027 -0.41459 0.00800512 -0.68059" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0457238 0.015 0.001" pos="0.213094 -0.726181 0.69885" quat="0.69529 -0.0942818 -0.230411 -0.674236" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0868691 0.0387044 0.001" pos="-0.10214 -0.733143 0.665734" quat="0.201796 -0.0356091 -0.383779 -0.900402" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0925286 0.0362577 0.001" pos="0.0654939 -0.266761 0.547657" quat="0.873569 -0.0246153 0.420412 0.243976" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0497447 0.0215399 0.001" pos="0.0741672 -0.315495 0.644902" quat="0.986757 -0.0523686 0.133244 0.0762486" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.053411 0.0226155 0.001" pos="0.113215 -0.872933 0.588029" quat="0.257999 0.281463 -0.3372 -0.86053" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0788278 0.0288629 0.001" pos="-0.151084 -0.776897 0.48836" quat="0.793078 0.126224 0.144687 -0.578066" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0449076 0.0178721 0.001" pos="-0.0108707 -0.644778 0.662026" quat="0.699223 0.0598325 -0.375479 0.605412" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.109557 0.0456124 0.001" pos="0.172141 -0.664619 0.829064" quat="0.361826 0.489341 -0.298084 0.735373" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0413546 0.0156469 0.001" pos="-0.19764 -0.300833 0.6132" quat="0.178643 -0.251513 -0.128953 0.942443" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0711746 0.0225039 0.001" pos="-0.0446552 -0.327454 0.693985" quat="0.611045 0.275235 0.152431 0.726384" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0654949 0.025723 0.001" pos="-0.17958 -0.264782 0.539591" quat="0.590839 -0.388165 0.161629 0.688559" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.120886 0.0457639 0.001" pos="0.296434 -0.836081 0.673055" quat="0.993045 0.0485042 -0.0859243 -0.064227" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.1088 0.0342813 0.001" pos="0.0656797 -0.724157 0.682449" quat="0.860036 0.205485 -0.465971 0.0313818" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.105325 0.0337729 0.001" pos="0.106612 -0.394914 0.726232" quat="0.982575 -0.180269 0.0320507 -0.0319643" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.122018 0.0401127 0.001" pos="0.198623 -0.837961 0.688084" quat="0.660634 0.0874693 0.130843 -0.734025" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.103725 0.0324695 0.001" pos="0.0217198 -0.28121 0.521334" quat="0.587265 -0.535719 0.135223 0.591473" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0770058 0.0286651 0.001" pos="0.0542819 -0.443747 0.756294" quat="0.926212 0.0946988 -0.172907 -0.321352" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0796552 0.0302189 0.001" pos="-0.290407 -0.72389 0.486673" quat="0.0395901 -0.141911 0.0234487 0.988809" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.094992 0.0334731 0.001" pos="0.00357277 -0.229637 0.550953" quat="0.638004 -0.245918 0.301782 0.664381" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0482474 0.0158784 0.001" pos="0.065251 -0.306898 0.634927" quat="0.9571 0.135004 0.216866 0.136757" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0424567 0.015 0.001" pos="0.216148 -0.808926 0.643655" quat="0.90887 -0.404317 -0.0243096 -0.0994585" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.116575 0.0414661 0.001" pos="0.319075 -0.660046 0.586016" quat="0.923851 0.0982301 0.368691 0.0302931" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0971446 0.0340498 0.001" pos="-0.138751 -0.340152 0.747849" quat="0.648835 -0.373598 -0.51604 -0.416102" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0938437 0.0364685 0.001" pos="-0.0982282 -0.392651 0.648986" quat="0.27219 -0.00569987 0.46058 0.844835" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0549208 0.0207359 0.001" pos="-0.00436894 -0.371048 0.686892" quat="0.635968 -0.348926 -0.368613 0.581309" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0648533 0.0234678 0.001" pos="-0.248457 -0.744979 0.565035" quat="0.0137319 -0.388383 0.36359 -0.846624" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0601061 0.0210266 0.001" pos="0.171694 -0.861094 0.594015" quat="0.708174 0.274234 0.165386 -0.629231" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0879018 0.0302428 0.001" pos="0.132821 -0.894962 0.699565" quat="0.417545 -0.413681 -0.227292 -0.776442" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0911328 0.0407712 0.001" pos="0.267571 -0.834408 0.664419" quat="0.966136 0.236729 -0.0819794 -0.0618011" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0778852 0.0291473 0.001" pos="0.230585 -0.861553 0.560528" quat="0.936232 -0.0231282 0.275193 -0.217262" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0645654 0.0223523 0.001" pos="0.0518422 -0.752415 0.646219" quat="0.937583 0.0136942 0.00816507 -0.347395" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0868875 0.0322137 0.001" pos="0.276826 -0.787317 0.692167" quat="0.877768 -0.0698312 0.303821 -0.363784" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0687646 0.0272987 0.001" pos="-0.226673 -0.367838 0.563865" quat="0.0422418 0.192893 -0.291579 -0.935943" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0826513 0.0325758 0.001" pos="-0.192862 -0.345447 0.731461" quat="0.184488 -0.532229 0.0217185 -0.825969" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0825814 0.0254024 0.001" pos="-0.0407879 -0.805464 0.59828" quat="0.36504 0.281739 -0.615116 -0.639532" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.100394 0.0350393 0.001" pos="0.26292 -0.860285 0.649405" quat="0.963104 0.118845 -0.201897 -0.132456" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.050994 0.0179948 0.001" pos="0.0365529 -0.415212 0.714074" quat="0.406165 0.735376 0.283343 0.462567" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0974764 0.0378511 0.001" pos="-0.00545678 -0.255016 0.727905" quat="0.34383 0.556672 -0.0542966 0.754287" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.100542 0.0446864 0.001" pos="-0.0765689 -0.83053 0.600644" quat="0.36344 0.00243001 -0.022632 -0.93134" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0905675 0.028541 0.001" pos="0.0628941 -0.24789 0.61062" quat="0.851836 -0.125742 0.214975 0.460815" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.115944 0.0455209 0.001" pos="0.257534 -0.631098 0.817915" quat="0.786968 0.26916 -0.335143 0.442621" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.105219 0.0328097 0.001" pos="0.0802168 -0.9224 0.574187" quat="0.387166 -0.00735102 0.438222 -0.811178" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0426637 0.015879 0.001" pos="0.0461797 -0.705292 0.63673" quat="0.957275 0.262528 -0.0919352 -0.0790621" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.110036 0.0434994 0.001" pos="-0.0981308 -0.785391 0.601659" quat="0.34954 -0.0656424 -0.0638831 -0.932433" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0921537 0.0332667 0.001" pos="0.0661381 -0.80585 0.526561" quat="0.838067 0.258524 0.285649 -0.386282" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0575732 0.0235928 0.001" pos="0.0498528 -0.400798 0.688402" quat="0.792679 0.409515 -0.0362255 0.450161" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.101679 0.0430207 0.001" pos="-0.162624 -0.817507 0.559565" quat="0.771691 -0.108154 -0.172753 -0.602455" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0831055 0.0336834 0.001" pos="0.0785385 -0.389663 0.653592" quat="0.964032 -0.110028 -0.109931 -0.215524" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0411008 0.015 0.001" pos="-0.205245 -0.328631 0.671006" quat="0.153812 -0.219024 -0.0568569 -0.961841" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0903182 0.0288073 0.001" pos="0.342204 -0.635182 0.681925" quat="0.886633 -0.360497 -0.0933378 0.274249" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.074429 0.0294307 0.001" pos="-0.0287404 -0.297908 0.734042" quat="0.642802 -0.00565885 -0.0208159 0.765729" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0651859 0.0232766 0.001" pos="0.0763626 -0.745747 0.624973" quat="0.956819 -0.193417 -0.189257 -0.106155" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0774673 0.032568 0.001" pos="0.212189 -0.800231 0.727488" quat="0.841536 -0.232685 -0.486978 -0.0229531" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.106258 0.0318847 0.001" pos="0.115263 -0.885454 0.705066" quat="0.363289 -0.421611 -0.14235 -0.818537" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0721529 0.0283285 0.001" pos="-0.0834593 -0.740824 0.651852" quat="0.262233 0.0696909 -0.505076 -0.819314" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0802042 0.0341911 0.001" pos="-0.158417 -0.796097 0.541647" quat="0.704893 -0.375141 0.103717 -0.59299" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.040055 0.0155223 0.001" pos="0.0621429 -0.3099 0.644008" quat="0.980025 0.137177 -0.143346 0.0136082" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0871674 0.0335918 0.001" pos="-0.24979 -0.322785 0.619353" quat="0.00424954 -0.0686761 -0.467386 0.881372" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.069169 0.0211854 0.001" pos="0.0836682 -0.408954 0.69412" quat="0.760996 0.498189 0.0731203 0.409079" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.061402 0.0270067 0.001" pos="-0.102939 -0.276653 0.685663" quat="0.915341 0.130869 -0.238342 0.297014" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.102613 0.0444237 0.001" pos="0.286234 -0.652514 0.586733" quat="0.861325 -0.342511 0.322637 0.191602" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0772972 0.0263331 0.001" pos="0.289397 -0.771053 0.704394" quat="0.921436 -0.0914242 0.271355 -0.262609" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0746738 0.0261995 0.001" pos="0.303228 -0.73357 0.61709" quat="0.811348 0.272323 0.360526 -0.370912" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0403168 0.015 0.001" pos="0.0225786 -0.475483 0.727851" quat="0.817553 -0.313265 -0.223443 -0.428421" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0784598 0.0298523 0.001" pos="0.0907865 -0.316149 0.596724" quat="0.988745 0.00867743 0.142436 0.0449358" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.104056 0.0313574 0.001" pos="-0.260086 -0.281273 0.60025" quat="0.0808106 -0.227583 -0.353596 0.903684" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.108677 0.0344974 0.001" pos="-0.0563659 -0.825566 0.59787" quat="0.411501 -0.210297 0.333082 -0.821887" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.100803 0.0343352 0.001" pos="0.0670067 -0.857728 0.699753" quat="0.178288 -0.226324 0.0193676 -0.9574" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.045386 0.015 0.001" pos="0.0460339 -0.306351 0.58549" quat="0.916626 0.149851 0.358506 0.093882" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0619982 0.0236257 0.001" pos="0.18491 -0.871858 0.54865" quat="0.800273 -0.095429 0.526677 -0.27031" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.119898 0.05 0.001" pos="0.34768 -0.675011 0.592021" quat="0.925854 -0.0645376 0.361335 0.08981" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0410211 0.0162457 0.001" pos="0.201411 -0.843943 0.62219" quat="0.918713 0.0659902 0.205887 -0.330488" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0818249 0.0252449 0.001" pos="0.0589224 -0.770683 0.645522" quat="0.890775 0.232645 -0.0743947 -0.383226" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0444152 0.015 0.001" pos="-0.236849 -0.334062 0.591605" quat="0.118068 0.0504267 0.0298417 -0.991275" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.112069 0.0450841 0.001" pos="0.0131889 -0.492221 0.792007" quat="0.732185 -0.281337 -0.130077 -0.606494" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.104577 0.0464373 0.001" pos="0.0949628 -0.751775 0.63375" quat="0.872217 -0.42069 0.0932763 -0.231421" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0615575 0.0208601 0.001" pos="0.0672055 -0.700509 0.623137" quat="0.869832 -0.399355 -0.272844 -0.0972782" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.112986 0.0495018 0.001" pos="-0.143372 -0.817006 0.568925" quat="0.812965 0.0819931 -0.258012 -0.515553" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0491491 0.0214118 0.001" pos="0.0354654 -0.41827 0.704415" quat="0.973354 -0.151056 -0.0075814 -0.172354" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0557599 0.0231824 0.001" pos="-0.159152 -0.252359 0.610701" quat="0.646312 -0.26144 0.103186 0.709424" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0968414 0.0364649 0.001" pos="0.0935125 -0.404238 0.717682" quat="0.834124 -0.547593 0.0477257 -0.0458376" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0609757 0.0219735 0.001" pos="0.213255 -0.863875 0.616447" quat="0.907821 -0.0463251 0.264826 -0.321843" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0741535 0.0235544 0.001" pos="-0.234433 -0.366551 0.619449" quat="0.15807 -0.0878095 -0.485323 -0.855433" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0932985 0.0361493 0.001" pos="0.297984 -0.733019 0.597556" quat="0.809247 0.28101 0.357727 -0.371731" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.110647 0.0379231 0.001" pos="-0.236718 -0.242053 0.580309" quat="0.213847 -0.371158 -0.268083 0.862927" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0714004 0.0276493 0.001" pos="-0.199738 -0.274842 0.586696" quat="0.445476 -0.114604 0.40637 0.789482" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0541811 0.0212489 0.001" pos="-0.218515 -0.773661 0.563948" quat="0.590099 -0.123868 -0.486203 -0.632493" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.107464 0.0421521 0.001" pos="-0.164218 -0.246602 0.549557" quat="0.445058 -0.452261 -0.152343 0.757743" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0711578 0.0231486 0.001" pos="0.217311 -0.684562 0.820416" quat="0.499997 0.481345 -0.28764 0.65998" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.122821 0.0497668 0.001" pos="0.184705 -0.927914 0.502383" quat="0.424973 0.624952 -0.00444491 -0.654839" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.043072 0.016912 0.001" pos="0.0423435 -0.719687 0.632629" quat="0.968696 -0.0997056 -0.000680806 -0.227346" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0783286 0.0303654 0.001" pos="0.0774192 -0.759005 0.527403" quat="0.906465 -0.0861287 0.385074 -0.150402" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.106927 0.0366357 0.001" pos="-0.154172 -0.340248 0.764156" quat="0.555719 -0.447175 -0.443702 -0.542531" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0793729 0.0278282 0.001" pos="-0.235784 -0.340662 0.69034" quat="0.199314 -0.206008 -0.215751 -0.933427" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0523383 0.0184629 0.001" pos="-0.0668611 -0.668327 0.645845" quat="0.220856 0.185728 -0.275137 0.917076" material="leaf"/>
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
    <geom name="spare_182" type="sphere" size="0.001" pos="232 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_183" type="sphere" size="0.001" pos="233 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_184" type="sphere" size="0.001" pos="234 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_185" type="sphere" size="0.001" pos="235 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_186" type="sphere" size="0.001" pos="236 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_187" type="sphere" size="0.001" pos="237 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="0.0465898 -0.374828 0.577235" quat="0.99972 0.0197858 0.0129622 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0179568 0.0179568 0.0240413" pos="0 0 -0.00457878" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0142674 0.0142674 0.0225987" pos="0 0 0.00602141" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0266201 0.00183012 -0.00143729 0.0457934" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00183012 -0.00143729 0.0457934 0.00732049 -0.00574916 0.0649666" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00732049 -0.00574916 0.0649666 0.0164711 -0.0129356 0.0841399" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0628912 -0.0701112 0.535306" xyaxes="-0.998572 0.0534206 0 0.00727185 0.13593 0.990692" fovy="69.4"/>
  </worldbody>
</mujoco>
