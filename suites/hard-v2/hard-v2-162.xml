<mujoco model="hard-v2-162">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.273012" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.273012 0.100884 -0.518368 0.409561" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.100884 -0.518368 0.409561 0.195999 -0.474445 0.458333" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.195999 -0.474445 0.458333 0.258715 -0.473076 0.496168" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.195999 -0.474445 0.458333 0.253714 -0.470461 0.501247" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.195999 -0.474445 0.458333 0.244235 -0.462483 0.508116" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.100884 -0.518368 0.409561 0.172061 -0.583836 0.48357" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.172061 -0.583836 0.48357 0.256678 -0.630223 0.489877" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="0.172061 -0.583836 0.48357 0.237013 -0.635503 0.488364" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.273012 0.0427445 -0.430801 0.438835" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.0427445 -0.430801 0.438835 0.139869 -0.375637 0.521918" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.139869 -0.375637 0.521918 0.222351 -0.344216 0.549572" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.139869 -0.375637 0.521918 0.232581 -0.350904 0.554279" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.139869 -0.375637 0.521918 0.164829 -0.300929 0.55815" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.0427445 -0.430801 0.438835 0.0977495 -0.315708 0.504221" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.0977495 -0.315708 0.504221 0.0948162 -0.2763 0.520406" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.0977495 -0.315708 0.504221 0.097033 -0.276459 0.524454" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.0977495 -0.315708 0.504221 0.0986312 -0.276602 0.52882" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.0427445 -0.430801 0.438835 0.0537143 -0.321203 0.505154" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.0537143 -0.321203 0.505154 0.0626915 -0.274436 0.512567" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.0537143 -0.321203 0.505154 0.0368978 -0.277212 0.574173" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.0537143 -0.321203 0.505154 0.0631279 -0.274624 0.505714" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.273012 -0.0486426 -0.484404 0.561635" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="-0.0486426 -0.484404 0.561635 0.0214525 -0.458106 0.776665" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.0214525 -0.458106 0.776665 0.087974 -0.393293 0.868163" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.0214525 -0.458106 0.776665 -0.000589405 -0.4277 0.907231" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.0214525 -0.458106 0.776665 0.0337986 -0.475097 0.941441" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="-0.0486426 -0.484404 0.561635 -0.00862309 -0.477832 0.744407" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.00862309 -0.477832 0.744407 0.0342046 -0.505861 0.864107" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="-0.00862309 -0.477832 0.744407 -0.0427553 -0.48834 0.870887" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.00862309 -0.477832 0.744407 -0.0390502 -0.43785 0.852594" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="-0.0486426 -0.484404 0.561635 -0.00870602 -0.483002 0.734382" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.00870602 -0.483002 0.734382 0.061884 -0.465492 0.830058" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="-0.00870602 -0.483002 0.734382 -0.0452457 -0.476756 0.843309" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="-0.00870602 -0.483002 0.734382 0.0412846 -0.453576 0.840345" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.012" fromto="0.01 -0.5 0.273012 -0.0825828 -0.592098 0.529289" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="-0.0825828 -0.592098 0.529289 -0.25966 -0.638293 0.642559" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="-0.25966 -0.638293 0.642559 -0.407952 -0.649305 0.678913" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="-0.25966 -0.638293 0.642559 -0.383867 -0.707077 0.696584" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="-0.25966 -0.638293 0.642559 -0.374975 -0.737941 0.701615" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.0069282" fromto="-0.0825828 -0.592098 0.529289 -0.111876 -0.667879 0.742522" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="-0.111876 -0.667879 0.742522 -0.0950957 -0.676852 0.898828" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="-0.111876 -0.667879 0.742522 -0.133454 -0.777622 0.876602" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.0069282" fromto="-0.0825828 -0.592098 0.529289 -0.185522 -0.690184 0.656132" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.004" fromto="-0.185522 -0.690184 0.656132 -0.303214 -0.694361 0.735471" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.004" fromto="-0.185522 -0.690184 0.656132 -0.2187 -0.740991 0.773342" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.004" fromto="-0.185522 -0.690184 0.656132 -0.284792 -0.724452 0.725213" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.012" fromto="0.01 -0.5 0.273012 0.0309874 -0.626051 0.504258" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.0069282" fromto="0.0309874 -0.626051 0.504258 0.134458 -0.662715 0.664635" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.00489898" fromto="0.134458 -0.662715 0.664635 0.259702 -0.659375 0.747964" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.00489898" fromto="0.134458 -0.662715 0.664635 0.226735 -0.71259 0.75608" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.0069282" fromto="0.0309874 -0.626051 0.504258 0.0177085 -0.766084 0.62775" material="bark"/>
    <geom name="branch_51" type="capsule" size="0.00489898" fromto="0.0177085 -0.766084 0.62775 0.064866 -0.829691 0.722833" material="bark"/>
    <geom name="branch_52" type="capsule" size="0.00489898" fromto="0.0177085 -0.766084 0.62775 0.0298405 -0.892538 0.684575" material="bark"/>
    <geom name="branch_53" type="capsule" size="0.0069282" fromto="0.0309874 -0.626051 0.504258 0.0353896 -0.628687 0.693996" material="bark"/>
    <geom name="branch_54" type="capsule" size="0.004" fromto="0.0353896 -0.628687 0.693996 -0.00214661 -0.585051 0.815242" material="bark"/>
    <geom name="branch_55" type="capsule" size="0.004" fromto="0.0353896 -0.628687 0.693996 0.0437172 -0.576959 0.816712" material="bark"/>
    <geom name="branch_56" type="capsule" size="0.004" fromto="0.0353896 -0.628687 0.693996 0.0849391 -0.58922 0.81552" material="bark"/>
    <geom name="branch_57" type="capsule" size="0.003" fromto="-0.00295473 -0.467263 0.701791 0.0518386 -0.332174 0.667408" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0886981 0.0294349 0.001" pos="-0.0326797 -0.533758 0.877477" quat="0.663844 -0.192238 -0.270969 -0.670024" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.119637 0.0441814 0.001" pos="-0.388401 -0.582777 0.76266" quat="0.40162 0.333921 -0.290912 0.801604" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0455337 0.0192051 0.001" pos="0.0246829 -0.43348 0.79765" quat="0.787481 0.253713 -0.0568404 0.558814" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.120137 0.0384546 0.001" pos="0.247165 -0.22818 0.523344" quat="0.549136 -0.57379 -0.355391 0.492862" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0746444 0.0260211 0.001" pos="0.113398 -0.279287 0.618378" quat="0.376676 0.31448 -0.322579 0.80942" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0732131 0.0294013 0.001" pos="0.0615735 -0.309124 0.867711" quat="0.591889 0.00517987 0.0113784 0.805922" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.112099 0.0465721 0.001" pos="-0.126307 -0.411839 0.913101" quat="0.066733 0.0176594 -0.144387 0.987111" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0488892 0.0205139 0.001" pos="0.00628158 -0.561099 0.879948" quat="0.484287 -0.216654 0.11945 -0.839201" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0953291 0.0343483 0.001" pos="-0.351741 -0.815728 0.776327" quat="0.775029 -0.0680237 -0.393915 -0.489422" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.122288 0.0438869 0.001" pos="-0.0939598 -0.45226 0.980386" quat="0.00785432 0.191808 0.381193 0.904345" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.10835 0.0370796 0.001" pos="0.0619447 -0.473283 0.932509" quat="0.949643 0.137422 -0.262817 0.101102" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0512656 0.0216227 0.001" pos="0.288397 -0.510592 0.50253" quat="0.905241 -0.162696 0.10027 -0.379492" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.081979 0.0267121 0.001" pos="0.134426 -0.54329 0.823296" quat="0.928572 0.32469 0.0256722 0.177963" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.119808 0.0498189 0.001" pos="0.27447 -0.574662 0.576488" quat="0.707095 -0.334898 -0.0653018 -0.619351" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0442749 0.0173264 0.001" pos="-0.0237473 -0.46276 0.92806" quat="0.0117693 0.188779 0.339322 0.921458" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.12309 0.039522 0.001" pos="-0.349966 -0.827917 0.803337" quat="0.686477 -0.345404 -0.2376 -0.594131" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0499479 0.0161425 0.001" pos="0.136907 -0.265364 0.574071" quat="0.874383 0.205764 -0.393543 0.195547" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.114241 0.0389063 0.001" pos="-0.391134 -0.615291 0.683306" quat="0.335763 -0.217077 0.00849251 0.916553" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0461833 0.0161095 0.001" pos="0.111822 -0.252546 0.541728" quat="0.931635 0.1832 -0.209919 0.233299" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.109954 0.043728 0.001" pos="-0.124891 -0.432401 0.919089" quat="-0.00584412 -0.0507739 0.471805 -0.88022" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0965234 0.0380957 0.001" pos="-0.451691 -0.684481 0.775282" quat="0.481901 -0.267719 -0.546188 -0.630695" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0734057 0.0274428 0.001" pos="0.280188 -0.723898 0.691129" quat="0.868387 -0.392041 0.30365 -0.00221316" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0950026 0.0423957 0.001" pos="-0.350745 -0.825431 0.652003" quat="0.715437 -0.15336 0.382602 -0.564133" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0949707 0.0337827 0.001" pos="0.099068 -0.904067 0.607793" quat="0.91091 0.0787054 0.246484 -0.321394" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.103484 0.0334902 0.001" pos="-0.255943 -0.791 0.812106" quat="0.739959 -0.180978 -0.412315 -0.499704" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.111021 0.0337851 0.001" pos="-0.0424695 -0.864397 0.868052" quat="0.92708 0.0389088 0.0209662 -0.37225" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0529183 0.0166978 0.001" pos="0.0335895 -0.860106 0.600403" quat="0.728595 0.227598 0.321545 -0.560319" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.041577 0.0170578 0.001" pos="0.0816249 -0.465259 0.844562" quat="0.916508 -0.391185 -0.0724495 -0.0416876" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0757227 0.028534 0.001" pos="-0.280834 -0.801419 0.749763" quat="0.38905 0.0238145 0.22826 -0.892172" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0875588 0.034507 0.001" pos="0.337847 -0.636801 0.685498" quat="0.769024 0.538126 0.333063 -0.0899532" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.107834 0.0416148 0.001" pos="0.180975 -0.726683 0.865599" quat="0.342655 -0.466558 -0.381567 -0.720637" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0682189 0.0214263 0.001" pos="0.248086 -0.314028 0.626157" quat="0.730883 0.261239 -0.430717 0.460485" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0853582 0.0276915 0.001" pos="0.0816079 -0.850609 0.603604" quat="0.879895 0.0195459 0.227741 -0.416577" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0947705 0.0301632 0.001" pos="-0.058443 -0.553285 0.879824" quat="0.271735 -0.245656 -0.00023068 -0.930491" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.092831 0.0290607 0.001" pos="0.0556668 -0.578997 0.9474" quat="0.620142 -0.468338 0.31343 -0.545751" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0458879 0.015 0.001" pos="-0.392347 -0.657476 0.658201" quat="0.259695 -0.0955044 0.283441 0.918204" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0706086 0.0221721 0.001" pos="-0.413233 -0.744993 0.630868" quat="0.144456 0.399547 0.0164327 -0.90511" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0656108 0.0271599 0.001" pos="-0.324042 -0.724802 0.664865" quat="0.308151 0.199662 0.345329 -0.86367" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0492845 0.0174373 0.001" pos="-0.288282 -0.689371 0.773609" quat="0.576254 0.27223 -0.432415 0.63784" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0884167 0.0344066 0.001" pos="0.0758673 -0.555093 0.879769" quat="0.72216 -0.21469 -0.141932 -0.642066" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.120756 0.0444885 0.001" pos="-0.0648244 -0.562792 0.973268" quat="0.343683 -0.136553 0.0279171 -0.928685" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0614564 0.0241089 0.001" pos="-0.0468185 -0.412811 0.836964" quat="0.56816 0.230614 0.0741681 0.786455" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0653256 0.0276067 0.001" pos="-0.394218 -0.660979 0.696215" quat="0.161791 0.190181 0.288228 0.924435" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0587244 0.0205928 0.001" pos="-0.401012 -0.647806 0.606391" quat="0.0614221 0.459286 0.0863471 -0.881946" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0427583 0.0161867 0.001" pos="0.205461 -0.276643 0.525519" quat="0.647162 -0.659456 0.0450375 0.37983" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0866932 0.0307383 0.001" pos="0.0649628 -0.549578 0.887169" quat="0.713635 -0.0765652 -0.327555 -0.614467" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.072155 0.0258918 0.001" pos="-0.0111946 -0.509289 0.815502" quat="0.423969 0.0722934 0.167634 0.887087" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0695427 0.0263124 0.001" pos="-0.216259 -0.792534 0.884877" quat="0.0474645 -0.0895862 0.542686 -0.833795" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0781025 0.0314262 0.001" pos="-0.357617 -0.828332 0.687606" quat="0.708598 0.301845 -0.15714 -0.61813" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.106844 0.0360787 0.001" pos="0.034995 -0.356114 0.936372" quat="0.718217 -0.0609609 -0.296328 0.626608" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0870734 0.0303721 0.001" pos="0.227549 -0.569706 0.753461" quat="0.760707 0.157328 -0.136461 0.614777" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0802863 0.0286202 0.001" pos="-0.208023 -0.802598 0.828331" quat="0.240225 0.160648 -0.220302 -0.931639" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.100537 0.030915 0.001" pos="0.000218378 -0.493412 0.740128" quat="0.653169 -0.0494462 0.0391925 0.754578" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0942006 0.0361375 0.001" pos="0.138681 -0.453939 0.798863" quat="0.994976 0.00025784 0.0971055 0.0243516" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0552272 0.0198346 0.001" pos="0.0401996 -0.613874 0.863282" quat="0.822601 -0.353301 -0.260585 -0.361388" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0644441 0.0255181 0.001" pos="0.00954936 -0.517414 0.880395" quat="0.771936 0.484098 -0.405313 -0.0740662" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.041402 0.015 0.001" pos="0.100752 -0.343064 0.845913" quat="0.751467 -0.220393 0.0816675 0.616486" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0766572 0.0238663 0.001" pos="-0.439977 -0.687266 0.686664" quat="0.170815 0.072021 0.500992 0.845365" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0923088 0.0402093 0.001" pos="-0.171718 -0.751102 0.814145" quat="0.443599 -0.0553912 -0.195578 -0.872869" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0754732 0.0307265 0.001" pos="-0.317863 -0.778107 0.750483" quat="0.597059 -0.0724104 -0.10766 -0.791635" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.105875 0.0406827 0.001" pos="-0.316533 -0.803846 0.712981" quat="0.444644 -0.319167 0.480669 -0.685114" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0880535 0.0382028 0.001" pos="0.247873 -0.301186 0.639785" quat="0.649719 0.419421 -0.286113 0.565766" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0710251 0.0248278 0.001" pos="0.0732546 -0.337524 0.804364" quat="0.73318 0.150865 0.34823 0.56429" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.048705 0.0197402 0.001" pos="0.228543 -0.424964 0.525733" quat="0.693292 0.12224 -0.378398 0.601014" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.116752 0.05 0.001" pos="0.0549057 -0.573762 0.873965" quat="0.767655 0.129068 -0.397688 -0.485687" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.062343 0.0200032 0.001" pos="0.286337 -0.680163 0.726353" quat="0.945527 -0.239282 0.0822776 0.204824" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0691847 0.0288668 0.001" pos="0.082465 -0.542146 0.845852" quat="0.808037 0.125968 -0.273151 -0.506554" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.107677 0.0481225 0.001" pos="-0.401346 -0.618294 0.648305" quat="0.142139 -0.116849 -0.472285 0.862026" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0883937 0.0385892 0.001" pos="-0.428418 -0.715757 0.613227" quat="0.373721 0.338956 -0.0287506 -0.862911" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.114749 0.0399078 0.001" pos="-0.295867 -0.795701 0.801833" quat="0.673541 -0.0275669 -0.429034 -0.601259" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.121701 0.05 0.001" pos="0.209261 -0.210403 0.503018" quat="0.948501 0.128891 0.0908439 0.274736" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0883468 0.0274165 0.001" pos="0.149921 -0.427492 0.791508" quat="0.90632 -0.323284 0.118369 0.245072" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.107272 0.0419075 0.001" pos="0.0396507 -0.174528 0.515361" quat="0.671682 -0.196466 0.0177943 0.714092" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.121679 0.0492642 0.001" pos="-0.175514 -0.493798 0.853091" quat="0.0250362 0.0134191 0.0627834 -0.997623" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.124746 0.0410995 0.001" pos="0.0573029 -0.96523 0.575256" quat="0.776041 -0.0539338 0.489783 -0.393654" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0617311 0.0247597 0.001" pos="0.0405623 -0.439304 0.901755" quat="0.653876 0.337453 -0.0259629 0.676681" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.09055 0.0388645 0.001" pos="0.128115 -0.434407 0.952693" quat="0.964272 -0.145163 -0.1382 0.173229" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0978389 0.0353518 0.001" pos="0.129844 -0.920858 0.728505" quat="0.968487 0.0718174 -0.209449 -0.114043" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0949426 0.04076 0.001" pos="-0.00783049 -0.389503 0.847235" quat="0.428406 0.378641 0.0835778 0.816158" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.111976 0.0436207 0.001" pos="-0.346012 -0.596701 0.681278" quat="0.29161 -0.338657 -0.462236 0.765907" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0962468 0.0430774 0.001" pos="0.0493257 -0.181923 0.525331" quat="0.648302 -0.341247 -0.133678 0.667372" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0591869 0.0202748 0.001" pos="0.28071 -0.624505 0.43255" quat="0.878647 -0.238639 0.382572 0.157068" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0790337 0.0343543 0.001" pos="-0.400582 -0.788298 0.652243" quat="0.631609 0.110432 0.24621 -0.726812" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0683165 0.0255249 0.001" pos="-0.439906 -0.69079 0.743717" quat="0.193787 -0.520276 0.175728 -0.812945" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.123544 0.05 0.001" pos="-0.398298 -0.842404 0.613649" quat="0.617729 0.185041 0.30384 -0.701322" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0437949 0.017602 0.001" pos="0.115607 -0.852014 0.703241" quat="0.927943 0.265385 0.111892 -0.236584" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.124161 0.05 0.001" pos="-0.134067 -0.644201 0.915476" quat="0.504372 0.441923 -0.261331 0.694276" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0406161 0.015 0.001" pos="0.268728 -0.670743 0.691632" quat="0.836558 0.431397 0.240926 -0.236691" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.112737 0.0453859 0.001" pos="0.0550123 -0.504388 0.892032" quat="0.889507 -0.162945 -0.32419 -0.277717" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0833629 0.0346579 0.001" pos="0.101873 -0.408926 0.96165" quat="0.724042 0.569256 0.1103 0.373557" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0996719 0.0429056 0.001" pos="0.0380975 -0.226382 0.453796" quat="0.486613 -0.0467858 0.431674 0.758074" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.111861 0.0393807 0.001" pos="-0.0139897 -0.362725 0.953384" quat="0.561831 -0.0801771 -0.431618 0.701159" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0468463 0.0206074 0.001" pos="0.0510559 -0.528714 0.795937" quat="0.832327 -0.119625 -0.0712266 -0.536515" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.118331 0.0444559 0.001" pos="0.34101 -0.675864 0.650675" quat="0.941614 -0.0395905 0.330687 -0.0494049" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.113428 0.0428618 0.001" pos="0.13825 -0.568239 0.840307" quat="0.855868 -0.254564 0.0848843 -0.442134" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0412562 0.015 0.001" pos="0.241551 -0.306497 0.587631" quat="0.636873 0.417268 -0.0415602 0.646957" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.110798 0.0339094 0.001" pos="-0.257356 -0.843093 0.718783" quat="0.562193 0.0199504 0.169135 -0.80928" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0924897 0.0342478 0.001" pos="0.121641 -0.219642 0.44682" quat="0.68845 -0.368164 0.126471 0.611962" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0539459 0.0219599 0.001" pos="0.0799884 -0.649859 0.83976" quat="0.637897 -0.328814 -0.117587 -0.686398" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0730385 0.0221246 0.001" pos="-0.0271122 -0.22779 0.544215" quat="0.354799 0.029196 0.435021 0.827056" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.105276 0.0426328 0.001" pos="0.218309 -0.749949 0.464051" quat="0.639076 0.161269 -0.0328482 -0.751329" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0858219 0.0365302 0.001" pos="0.0481617 -0.500337 0.818467" quat="0.808747 -0.284677 -0.237863 0.456409" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0698911 0.0308468 0.001" pos="0.118064 -0.526137 0.821213" quat="0.917324 -0.118445 0.0686934 -0.373857" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0686655 0.0301194 0.001" pos="0.289968 -0.531614 0.519488" quat="0.871193 0.119724 -0.14053 -0.454907" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0956484 0.034393 0.001" pos="0.242275 -0.712582 0.431618" quat="0.70355 0.204882 0.171627 -0.658472" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0945403 0.0308469 0.001" pos="-0.22409 -0.835155 0.854826" quat="0.281402 0.0842781 0.067659 -0.953484" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0717562 0.0290599 0.001" pos="0.0408387 -0.369268 0.83211" quat="0.721364 -0.0176156 -0.0194164 0.69206" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0722667 0.0282498 0.001" pos="0.00331628 -0.386796 0.87202" quat="0.550572 0.256592 0.0349221 0.793607" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0550014 0.0223758 0.001" pos="0.0523296 -0.250973 0.555637" quat="0.497815 0.459136 -0.0431226 0.734516" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.115225 0.0437005 0.001" pos="0.0916645 -0.340988 0.928759" quat="0.920959 0.0326978 -0.108521 0.372812" material="leaf"/>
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
    <body name="avocado" pos="0.0457454 -0.335358 0.572831" quat="0.996684 -0.0771572 0.0258375 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0217136 0.0217136 0.0330016" pos="0 0 -0.00578107" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0175569 0.0175569 0.0311801" pos="0 0 0.00760251" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0367826 0.000133472 -0.0012693 0.0558979" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000133472 -0.0012693 0.0558979 0.000533887 -0.00507721 0.0750131" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.000533887 -0.00507721 0.0750131 0.00120125 -0.0114237 0.0941283" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.073463 0.000888093 0.552739" xyaxes="-0.996704 0.0811236 0 0.01046 0.128514 0.991652" fovy="69.4"/>
  </worldbody>
</mujoco>
