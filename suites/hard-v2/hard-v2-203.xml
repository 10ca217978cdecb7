<mujoco model="hard-v2-203">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.288651" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.288651 0.0830817 -0.501912 0.442358" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0830817 -0.501912 0.442358 0.190144 -0.476969 0.503048" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.190144 -0.476969 0.503048 0.273889 -0.493094 0.528708" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.190144 -0.476969 0.503048 0.249406 -0.484749 0.550533" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.190144 -0.476969 0.503048 0.240994 -0.41227 0.552364" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.0830817 -0.501912 0.442358 0.0861278 -0.514476 0.56717" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.0861278 -0.514476 0.56717 0.0877431 -0.538892 0.643464" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.0861278 -0.514476 0.56717 0.0888957 -0.477991 0.637453" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="0.0861278 -0.514476 0.56717 0.0620523 -0.517057 0.660303" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.0830817 -0.501912 0.442358 0.145882 -0.430049 0.522639" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.145882 -0.430049 0.522639 0.210976 -0.365522 0.554355" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.145882 -0.430049 0.522639 0.173017 -0.340603 0.556703" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.288651 -0.0488504 -0.48259 0.530742" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="-0.0488504 -0.48259 0.530742 -0.0489155 -0.467549 0.721538" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="-0.0489155 -0.467549 0.721538 -0.00167081 -0.475408 0.866012" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="-0.0489155 -0.467549 0.721538 -0.0808065 -0.505877 0.865316" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="-0.0488504 -0.48259 0.530742 -0.0895638 -0.369558 0.655957" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="-0.0895638 -0.369558 0.655957 -0.107132 -0.295508 0.697127" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="-0.0895638 -0.369558 0.655957 -0.124273 -0.330316 0.777722" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.288651 -0.00019892 -0.608608 0.516946" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.00019892 -0.608608 0.516946 -0.0801328 -0.6301 0.701378" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.0801328 -0.6301 0.701378 -0.166724 -0.645011 0.799167" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.0801328 -0.6301 0.701378 -0.0754095 -0.644446 0.852386" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="-0.00019892 -0.608608 0.516946 0.0450353 -0.600006 0.693353" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.0450353 -0.600006 0.693353 0.0280629 -0.558533 0.81488" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.0450353 -0.600006 0.693353 0.0362866 -0.643755 0.828683" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.0450353 -0.600006 0.693353 0.108317 -0.602786 0.78905" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="-0.00019892 -0.608608 0.516946 -0.0819062 -0.668974 0.635258" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.0819062 -0.668974 0.635258 -0.177308 -0.701278 0.693978" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.0819062 -0.668974 0.635258 -0.163853 -0.721611 0.706273" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.003" fromto="-0.0489095 -0.468927 0.704063 0.0433114 -0.371308 0.696399" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0918074 0.038614 0.001" pos="-0.202385 -0.39681 0.798118" quat="0.346138 -0.0520394 -0.260307 -0.899845" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0999408 0.0351454 0.001" pos="0.115771 -0.711617 0.773876" quat="0.788239 -0.0735923 -0.040281 -0.609623" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0954433 0.0377127 0.001" pos="-0.0258341 -0.557175 0.838058" quat="0.378557 0.251105 -0.0284609 0.89041" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0681725 0.0250026 0.001" pos="-0.16582 -0.565584 0.768009" quat="0.408579 0.321013 0.400594 0.754678" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.122567 0.0421499 0.001" pos="-0.167892 -0.403562 0.827113" quat="0.305028 0.172037 0.0822089 0.933061" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0461591 0.0171869 0.001" pos="-0.163789 -0.327731 0.710506" quat="0.191307 -0.0190998 0.209842 0.958647" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0726929 0.0238586 0.001" pos="-0.0867572 -0.235946 0.63961" quat="0.75119 -0.204251 0.248078 0.576586" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0634052 0.0192198 0.001" pos="0.15677 -0.505701 0.638221" quat="0.958314 -0.162155 -0.204776 0.115789" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0487622 0.0164131 0.001" pos="0.0440286 -0.622799 0.811104" quat="0.74999 -0.128298 -0.304027 -0.573256" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0962436 0.0342332 0.001" pos="0.294129 -0.588965 0.491983" quat="0.68044 0.460633 -0.164697 -0.545613" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0487129 0.0208122 0.001" pos="0.251189 -0.431242 0.512556" quat="0.888283 -0.146058 -0.0956722 0.424815" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.102037 0.0392442 0.001" pos="0.107072 -0.714512 0.789341" quat="0.746277 0.121039 -0.255249 -0.602717" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.100255 0.0399121 0.001" pos="-0.029563 -0.465715 0.787584" quat="0.448116 -0.200941 -0.250791 0.834217" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0572191 0.0179573 0.001" pos="0.00272725 -0.558226 0.661438" quat="0.297138 -0.0312912 0.0737568 -0.951467" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.120072 0.0433352 0.001" pos="-0.0107563 -0.211072 0.667905" quat="0.839182 -0.379836 -0.067645 0.383303" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0526584 0.0232022 0.001" pos="-0.00278426 -0.693439 0.810629" quat="0.427136 0.14757 -0.239535 -0.859303" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0884648 0.0351084 0.001" pos="-0.202273 -0.711448 0.609071" quat="0.00420783 0.310608 -0.280059 -0.908335" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0995077 0.0359181 0.001" pos="0.00579793 -0.52115 0.703363" quat="0.212203 -0.303517 -0.0282404 -0.928467" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0698698 0.0258796 0.001" pos="-0.193927 -0.641011 0.740031" quat="0.530185 0.162478 -0.397514 0.731086" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0660597 0.023039 0.001" pos="0.0447931 -0.4315 0.791953" quat="0.965771 0.0501406 0.0155932 0.254026" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0644812 0.028748 0.001" pos="-0.028985 -0.583775 0.864867" quat="0.839138 0.300294 -0.0183349 0.453139" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0766266 0.026195 0.001" pos="-0.186469 -0.563858 0.836847" quat="0.617474 0.104773 -0.205394 0.752039" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0635197 0.0192871 0.001" pos="0.144238 -0.533134 0.793915" quat="0.85052 -0.0732068 -0.0807135 0.514531" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.118064 0.0379463 0.001" pos="-0.146148 -0.548049 0.880632" quat="0.69544 0.240973 -0.285274 0.613933" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0713716 0.0237965 0.001" pos="-0.111521 -0.265411 0.706096" quat="0.658946 -0.178667 -0.138608 0.717395" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.11864 0.0425523 0.001" pos="0.19732 -0.30935 0.437287" quat="0.423362 -0.681474 -0.0574478 0.594186" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0428277 0.015 0.001" pos="-0.0580157 -0.356854 0.743078" quat="0.950142 0.0408592 -0.307874 -0.027824" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0678029 0.0229659 0.001" pos="-0.0682713 -0.493481 0.911773" quat="0.168002 -0.263842 -0.180181 -0.932576" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0910023 0.0334249 0.001" pos="0.19265 -0.548851 0.759321" quat="0.925222 -0.24457 0.0463441 0.28636" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.09493 0.036915 0.001" pos="0.250999 -0.581146 0.603352" quat="0.64833 -0.294811 -0.052238 -0.700018" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.111757 0.0412716 0.001" pos="0.0808613 -0.25785 0.583657" quat="0.237716 0.2828 0.491174 0.788837" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.10865 0.0483902 0.001" pos="0.317694 -0.550328 0.478395" quat="0.673554 0.625225 -0.0140646 -0.393981" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0886115 0.0284488 0.001" pos="0.107878 -0.700003 0.824882" quat="0.677305 -0.197843 -0.0488105 -0.706919" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.105808 0.0402504 0.001" pos="0.308163 -0.401045 0.616703" quat="0.94412 -0.104296 -0.253029 -0.183674" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0911948 0.029472 0.001" pos="0.0569074 -0.456123 0.70242" quat="0.5889 0.0895086 -0.362411 0.716828" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0543485 0.0217716 0.001" pos="-0.0984235 -0.696343 0.729492" quat="0.712845 0.309655 -0.601314 0.185438" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.062154 0.0253839 0.001" pos="-0.0955229 -0.246228 0.642573" quat="0.686858 -0.298862 0.190356 0.634565" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0484202 0.0172443 0.001" pos="0.229203 -0.333437 0.536702" quat="0.981785 0.0351038 0.136807 0.12708" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.115206 0.0455459 0.001" pos="-0.127996 -0.397956 0.919286" quat="0.497833 0.262726 0.00241641 0.826518" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0949072 0.0384299 0.001" pos="-0.233978 -0.563481 0.781319" quat="0.400123 -0.0375101 0.0252948 0.915344" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.080666 0.025794 0.001" pos="-0.0796483 -0.468081 0.920947" quat="-0.0384359 0.301616 0.244314 0.920794" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0507428 0.016426 0.001" pos="0.131408 -0.53841 0.627945" quat="0.908462 -0.276603 -0.187857 -0.250791" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0437342 0.0172952 0.001" pos="0.287798 -0.446593 0.506229" quat="0.630344 -0.656023 -0.184915 0.371627" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0680785 0.0305523 0.001" pos="-0.153547 -0.253413 0.766274" quat="0.552608 0.1358 0.31167 0.76095" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.102129 0.0328958 0.001" pos="-0.0141716 -0.74913 0.820369" quat="0.499592 0.187115 -0.233438 -0.812959" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.101889 0.0408341 0.001" pos="-0.0427985 -0.610725 0.845559" quat="0.779567 -0.169567 0.0872096 -0.596588" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.121071 0.0372578 0.001" pos="-0.0411479 -0.563001 0.630227" quat="0.0890616 -0.146997 0.37542 -0.91078" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.105256 0.0343972 0.001" pos="-0.154059 -0.549071 0.860973" quat="0.66437 0.249582 -0.218441 0.66978" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0891727 0.0332049 0.001" pos="-0.240069 -0.6572 0.705146" quat="0.281139 0.0847028 0.15554 0.943183" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0894523 0.0347998 0.001" pos="0.336248 -0.411951 0.520756" quat="0.899102 0.0967306 0.0808786 0.419186" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.124809 0.0392337 0.001" pos="0.0852977 -0.34201 0.605159" quat="0.689054 -0.111073 0.052481 0.714222" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.10253 0.0438105 0.001" pos="0.331598 -0.427321 0.607174" quat="0.805819 -0.310103 -0.477209 0.163597" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0895175 0.0351185 0.001" pos="0.00861948 -0.585528 0.803878" quat="0.926517 -0.234541 -0.199621 0.21612" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.103267 0.0330452 0.001" pos="0.275933 -0.30633 0.511458" quat="0.890331 0.380353 0.240805 0.0682316" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.096185 0.0369099 0.001" pos="0.173974 -0.529722 0.675748" quat="0.883235 0.325219 -0.324145 -0.0951745" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.123715 0.05 0.001" pos="-0.115555 -0.59059 0.91068" quat="0.80821 0.0411431 -0.525217 0.263153" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.117694 0.05 0.001" pos="-0.103941 -0.770319 0.84884" quat="0.564572 -0.276709 0.228397 -0.743321" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.122125 0.05 0.001" pos="0.140804 -0.711858 0.761231" quat="0.928653 -0.00446521 -0.0446104 -0.368229" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.124099 0.05 0.001" pos="-0.2773 -0.646867 0.69803" quat="0.263476 0.00744572 0.0648879 0.962452" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0872071 0.0379798 0.001" pos="-0.231004 -0.701471 0.612955" quat="0.152357 0.315806 0.302046 -0.886466" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0620816 0.0194759 0.001" pos="0.119235 -0.419398 0.602178" quat="0.836722 -0.0412231 0.0952234 0.537708" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0892885 0.0379434 0.001" pos="-0.214595 -0.37279 0.764312" quat="0.129916 -0.120309 0.375692 -0.909672" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0611856 0.0222989 0.001" pos="-0.0936184 -0.41642 0.780839" quat="0.269158 0.421635 0.446548 0.741871" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0575747 0.0185793 0.001" pos="0.0640947 -0.505664 0.860858" quat="0.942868 -0.253157 0.0904927 -0.196781" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.102085 0.0358985 0.001" pos="-0.000164482 -0.411843 0.849981" quat="0.817265 0.310922 -0.190154 0.446372" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0720996 0.0290533 0.001" pos="-0.24327 -0.695041 0.682328" quat="0.192592 -0.0837445 0.310625 0.927042" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0928481 0.0362971 0.001" pos="0.0967335 -0.26453 0.551702" quat="0.376521 -0.0675905 -0.103245 0.918153" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0559072 0.0239066 0.001" pos="-0.0815791 -0.578178 0.876846" quat="0.675129 -0.0263698 -0.282076 0.68113" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0431697 0.0179995 0.001" pos="-0.196432 -0.682433 0.68534" quat="0.240462 0.0479201 0.352169 0.903249" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.112792 0.0440567 0.001" pos="0.236298 -0.575151 0.6399" quat="0.669852 0.00344919 -0.5247 -0.525335" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0784884 0.0239854 0.001" pos="0.162017 -0.588198 0.626866" quat="0.946144 0.0664961 -0.0467807 -0.313371" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0455251 0.0162291 0.001" pos="0.0049008 -0.513503 0.646692" quat="0.0241236 0.013261 0.703906 0.70976" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0412887 0.0165485 0.001" pos="-0.0488627 -0.478711 0.894944" quat="-0.104319 -0.280621 0.426983 -0.853262" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0606705 0.0235325 0.001" pos="-0.194837 -0.630496 0.721964" quat="-0.0746255 -0.209993 -0.530432 0.81791" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0484543 0.0163968 0.001" pos="0.080963 -0.574457 0.845056" quat="0.956171 -0.025634 -0.259451 -0.133286" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0563303 0.0175361 0.001" pos="0.131897 -0.287938 0.53173" quat="0.396561 -0.233451 -0.0791603 0.884292" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0561946 0.0229866 0.001" pos="0.259239 -0.41964 0.539442" quat="0.842869 0.170938 0.0334938 0.509147" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0511319 0.0166436 0.001" pos="-0.0358394 -0.476049 0.903548" quat="0.914384 -0.0623097 -0.331389 0.224055" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0682084 0.0300404 0.001" pos="0.107161 -0.685261 0.842012" quat="0.960787 -0.0526757 -0.068922 -0.263368" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.108602 0.0443497 0.001" pos="-0.186676 -0.817517 0.672684" quat="0.44225 0.460702 -0.494747 -0.589402" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.122871 0.0397058 0.001" pos="-0.184339 -0.218794 0.733562" quat="0.448399 -0.240126 -0.264941 0.819197" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.077858 0.0300782 0.001" pos="-0.0197852 -0.299277 0.668641" quat="0.938698 -0.105552 -0.067514 0.321166" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.101857 0.0359582 0.001" pos="-0.0667295 -0.620082 0.859799" quat="0.713806 -0.209017 0.177414 -0.644451" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0548614 0.0244339 0.001" pos="0.190553 -0.339248 0.605776" quat="0.433594 0.506185 -0.0858187 0.740546" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.088875 0.0271068 0.001" pos="0.00437172 -0.600192 0.652491" quat="0.311587 -0.0400928 -0.0173183 -0.949213" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0484393 0.0204135 0.001" pos="-0.0656796 -0.304474 0.723844" quat="0.898049 0.0460499 -0.103806 0.424985" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.122329 0.0431213 0.001" pos="-0.210352 -0.579294 0.669173" quat="0.133525 -0.227875 -0.309682 0.913423" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.092667 0.0402074 0.001" pos="-0.0600505 -0.556162 0.899161" quat="0.458671 -0.189207 -0.0948936 -0.863028" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0600577 0.0229398 0.001" pos="-0.173986 -0.297761 0.730821" quat="0.215495 -0.235706 -0.511104 0.797983" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.081755 0.03257 0.001" pos="0.12598 -0.629449 0.853309" quat="0.875741 -0.438804 -0.197751 -0.0377318" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0744823 0.0273035 0.001" pos="-0.00243978 -0.492373 0.899954" quat="0.824075 0.494006 -0.201236 0.19069" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.11577 0.05 0.001" pos="-0.0501137 -0.520267 0.856069" quat="0.774519 0.0402115 -0.184046 0.603847" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0699323 0.0280367 0.001" pos="0.185193 -0.576057 0.76478" quat="0.97425 0.0584326 0.155779 0.152172" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.117848 0.0435532 0.001" pos="0.152107 -0.654816 0.637486" quat="0.853996 -0.113919 0.0908379 -0.499462" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0909868 0.0311914 0.001" pos="0.337111 -0.470136 0.492848" quat="0.884528 -0.362443 0.23608 0.174676" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0495966 0.0170947 0.001" pos="0.0216101 -0.535365 0.872004" quat="0.82257 -0.0598427 -0.0152583 -0.565301" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0579119 0.0218712 0.001" pos="0.274677 -0.538197 0.514262" quat="0.877261 0.103903 0.132476 -0.449519" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0946867 0.0344893 0.001" pos="-0.171986 -0.595982 0.690023" quat="0.467265 0.000240407 -0.363983 0.805717" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.116526 0.034997 0.001" pos="0.0887496 -0.477258 0.775099" quat="0.742589 -0.10832 -0.294985 0.591449" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.116711 0.0391189 0.001" pos="0.0198069 -0.603308 0.883284" quat="0.745052 -0.175303 0.0453942 -0.641955" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0885656 0.0390504 0.001" pos="0.097656 -0.608238 0.872871" quat="0.913576 -0.0290206 -0.301944 -0.270863" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0901461 0.0383404 0.001" pos="0.308137 -0.366076 0.485928" quat="0.898085 0.112812 0.376553 0.197292" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0813589 0.0267985 0.001" pos="-0.184814 -0.292816 0.754077" quat="-0.124648 0.28527 0.421187 0.851872" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0674146 0.0272389 0.001" pos="-0.0053403 -0.474905 0.868321" quat="0.942331 0.115513 -0.270054 0.160433" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0995877 0.0389204 0.001" pos="-0.162361 -0.7141 0.856643" quat="0.329535 -0.121044 0.0296787 -0.935881" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.047099 0.0158392 0.001" pos="-0.178836 -0.681757 0.648183" quat="-0.0193966 -0.211011 -0.57523 0.790069" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.124519 0.05 0.001" pos="-0.137647 -0.731196 0.842973" quat="0.770118 0.0288795 -0.636911 -0.0207208" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0989247 0.0371681 0.001" pos="-0.118853 -0.213918 0.618885" quat="0.623005 -0.244194 0.278094 0.689128" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.10044 0.0336834 0.001" pos="0.306334 -0.49868 0.455841" quat="0.930471 -0.192556 0.310865 -0.0225652" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0424072 0.0188168 0.001" pos="-0.201781 -0.681664 0.775389" quat="0.364345 0.161898 0.0508675 -0.915671" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0868066 0.0313504 0.001" pos="0.132613 -0.653932 0.860025" quat="0.98644 -0.004479 -0.15581 -0.0513787" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.102582 0.0374504 0.001" pos="-0.0309553 -0.345142 0.847704" quat="0.945468 -0.0539417 -0.309939 -0.0843656" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0726609 0.0243172 0.001" pos="0.282409 -0.481104 0.563401" quat="0.932887 0.19593 -0.273682 -0.128183" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.107692 0.0334357 0.001" pos="0.066828 -0.651148 0.609043" quat="0.601301 0.23556 -0.23127 -0.727642" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.113348 0.0384772 0.001" pos="-0.0870782 -0.437605 0.822953" quat="0.732773 -0.260864 -0.222143 -0.587916" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.123489 0.0385764 0.001" pos="-0.0758165 -0.223642 0.684277" quat="0.7381 0.184667 0.158011 0.629396" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0908431 0.0355911 0.001" pos="-0.246042 -0.71031 0.64687" quat="-0.0201953 -0.242265 -0.160519 0.956626" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0913834 0.0376488 0.001" pos="-0.118182 -0.733883 0.790641" quat="0.439595 -0.661147 -0.210183 -0.570494" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0921463 0.0354721 0.001" pos="-0.187007 -0.291574 0.684064" quat="0.323639 -0.0164723 0.195119 0.925697" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.115504 0.0492843 0.001" pos="-0.0364086 -0.514333 0.638919" quat="0.00671431 0.16755 0.181738 0.968944" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0498342 0.0215452 0.001" pos="-0.137881 -0.535886 0.860227" quat="0.235176 0.059047 -0.0956025 -0.965436" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0733169 0.029533 0.001" pos="-0.220871 -0.591924 0.761449" quat="0.203714 -0.253583 -0.463605 0.824177" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0929645 0.0372619 0.001" pos="-0.0446466 -0.541189 0.816983" quat="0.731965 0.341972 0.0506253 0.587129" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.050014 0.0198242 0.001" pos="0.0196806 -0.473477 0.640949" quat="0.353448 0.0353363 -0.0103137 0.93473" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0742502 0.0250444 0.001" pos="0.13771 -0.535861 0.676615" quat="0.813322 -0.339968 -0.204386 -0.425623" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.067942 0.0233322 0.001" pos="0.0612025 -0.620463 0.854983" quat="0.20377 -0.417683 -0.168913 -0.869187" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.074353 0.0279581 0.001" pos="-0.200476 -0.306222 0.743845" quat="0.164515 -0.0949194 -0.201956 0.960801" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0605383 0.0260324 0.001" pos="0.121582 -0.472828 0.661642" quat="0.899579 0.162063 -0.197764 0.354094" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0979185 -0.310282 0.3" quat="0.971155 0 0 -0.23845" material="board"/>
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
    <body name="avocado" pos="0.0120815 -0.350282 0.603738" quat="0.986347 0.147771 0.0726863 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0199828 0.0199828 0.0206838" pos="0 0 -0.00333638" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0164183 0.0164183 0.0196326" pos="0 0 0.00438757" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0220202 0.00190688 0.000841609 0.0474274" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00190688 0.000841609 0.0474274 0.0076275 0.00336644 0.0728346" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.0076275 0.00336644 0.0728346 0.0171619 0.00757448 0.0982419" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0488558 -0.0520948 0.573719" xyaxes="-0.992904 0.118919 0 0.00520276 0.04344 0.999042" fovy="69.4"/>
  </worldbody>
</mujoco>
