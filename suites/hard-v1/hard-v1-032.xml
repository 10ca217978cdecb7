<mujoco model="hard-v1-032">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.337263" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.337263 0.0646978 -0.593403 0.532857" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0646978 -0.593403 0.532857 0.151827 -0.608781 0.665439" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.151827 -0.608781 0.665439 0.213173 -0.587172 0.739999" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.151827 -0.608781 0.665439 0.192076 -0.660006 0.773438" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.0646978 -0.593403 0.532857 0.0494315 -0.668194 0.663997" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.0494315 -0.668194 0.663997 0.060979 -0.730566 0.730468" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.0494315 -0.668194 0.663997 0.0197042 -0.741886 0.728683" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.0494315 -0.668194 0.663997 0.0398825 -0.664323 0.775547" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.337263 0.144011 -0.485749 0.562118" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="0.144011 -0.485749 0.562118 0.291009 -0.399809 0.662335" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.006" fromto="0.291009 -0.399809 0.662335 0.412917 -0.348027 0.676649" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.006" fromto="0.291009 -0.399809 0.662335 0.356476 -0.38558 0.761125" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.144011 -0.485749 0.562118 0.225345 -0.385223 0.717148" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="0.225345 -0.385223 0.717148 0.245668 -0.321423 0.761203" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.225345 -0.385223 0.717148 0.262071 -0.320329 0.747763" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.012" fromto="0.01 -0.5 0.337263 -0.0316016 -0.401661 0.598924" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="-0.0316016 -0.401661 0.598924 -0.116072 -0.291614 0.721119" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.0316016 -0.401661 0.598924 0.0118868 -0.325662 0.771934" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.0118868 -0.325662 0.771934 -9.60954e-05 -0.314617 0.806344" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.0118868 -0.325662 0.771934 0.0243466 -0.307 0.788278" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.0118868 -0.325662 0.771934 0.0301575 -0.321732 0.821226" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="-0.0316016 -0.401661 0.598924 -0.0474766 -0.28111 0.698162" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.012" fromto="0.01 -0.5 0.337263 -0.0581468 -0.565068 0.483974" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00848528" fromto="-0.0581468 -0.565068 0.483974 -0.12132 -0.544374 0.581393" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="-0.12132 -0.544374 0.581393 -0.189335 -0.538882 0.616947" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="-0.12132 -0.544374 0.581393 -0.188663 -0.511683 0.633059" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00848528" fromto="-0.0581468 -0.565068 0.483974 -0.0639524 -0.616057 0.579095" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.0639524 -0.616057 0.579095 -0.108644 -0.670038 0.621653" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.0639524 -0.616057 0.579095 -0.0950276 -0.624234 0.637445" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.0639524 -0.616057 0.579095 -0.104485 -0.63043 0.631566" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.003" fromto="-0.0214908 -0.383992 0.639147 -0.000795474 -0.39732 0.6398" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0688888 0.0301724 0.001" pos="0.423787 -0.2649 0.67363" quat="0.75107 -0.0260887 0.00103777 0.659706" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.10898 0.0439149 0.001" pos="-0.178889 -0.623427 0.709109" quat="0.24436 0.380607 -0.112641 0.884725" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0906917 0.0391563 0.001" pos="0.469812 -0.365055 0.754027" quat="0.909661 0.0290075 -0.411571 -0.0478008" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.064044 0.0221263 0.001" pos="0.13127 -0.666157 0.823565" quat="0.1428 -0.308174 -0.28855 -0.895196" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.101209 0.0450395 0.001" pos="-0.0492876 -0.761563 0.66171" quat="0.860165 0.124511 -0.261164 -0.420008" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.118976 0.05 0.001" pos="0.360351 -0.277954 0.712931" quat="0.927441 -0.27307 0.110756 0.230258" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0724302 0.025499 0.001" pos="-0.178373 -0.628639 0.621026" quat="0.16336 0.0113461 -0.347711 0.923191" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0429261 0.015 0.001" pos="0.0969695 -0.672625 0.759979" quat="0.97916 -0.0899831 -0.164703 -0.0775977" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0690524 0.0221454 0.001" pos="0.313332 -0.286792 0.69021" quat="0.881687 -0.166016 0.333862 0.28914" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.120921 0.042976 0.001" pos="0.31211 -0.672069 0.716972" quat="0.913133 0.251412 -0.0389536 -0.318531" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0464562 0.0198737 0.001" pos="0.261866 -0.59282 0.706566" quat="0.88072 0.429482 0.167721 -0.108382" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0942884 0.038157 0.001" pos="0.274641 -0.561175 0.656116" quat="0.943109 -0.169158 0.192574 0.211768" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.10509 0.0423431 0.001" pos="-0.118771 -0.301423 0.793551" quat="0.0698771 -0.0317368 0.335928 0.938756" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0637 0.0259677 0.001" pos="0.403457 -0.44458 0.750167" quat="0.916352 -0.0367055 0.0218278 -0.398089" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0654163 0.0235286 0.001" pos="-0.219038 -0.561589 0.688318" quat="0.51997 -0.201915 -0.37282 -0.74153" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0849566 0.0355631 0.001" pos="0.432468 -0.269649 0.617776" quat="0.771204 -0.0551235 0.343766 0.532945" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.113401 0.0425891 0.001" pos="0.040289 -0.808666 0.635133" quat="0.636949 0.199661 0.116084 -0.735497" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0980649 0.0429781 0.001" pos="-0.0345717 -0.210562 0.791746" quat="0.397251 -0.285729 -0.534344 0.689222" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.114442 0.0357232 0.001" pos="0.30562 -0.653341 0.689905" quat="0.932397 -0.251758 0.163315 -0.201449" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.106507 0.0380409 0.001" pos="0.348329 -0.273667 0.709294" quat="0.758422 0.133986 -0.12209 0.62605" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0588756 0.0214161 0.001" pos="-0.177514 -0.502818 0.705549" quat="0.608987 0.452316 -0.472047 0.449128" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0510696 0.0205219 0.001" pos="0.308657 -0.29877 0.706168" quat="0.901317 -0.200447 0.294429 0.246496" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0484257 0.0193293 0.001" pos="0.236594 -0.287207 0.705738" quat="0.618161 -0.038885 0.378758 0.687683" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.110162 0.0333959 0.001" pos="0.0376938 -0.334458 0.909052" quat="0.47502 -0.574371 -0.305074 -0.592776" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.10272 0.0354912 0.001" pos="0.369919 -0.495197 0.782516" quat="0.672206 -0.403477 0.103064 -0.612147" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.100929 0.030913 0.001" pos="0.413677 -0.484909 0.778485" quat="0.775428 0.38134 -0.296535 -0.406642" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.069569 0.0263218 0.001" pos="-0.0543839 -0.280189 0.766266" quat="0.796807 0.396462 -0.293045 0.349344" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0624033 0.0236529 0.001" pos="0.281574 -0.618363 0.721567" quat="0.941563 0.235174 0.0687168 -0.231151" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0485997 0.0180134 0.001" pos="0.403746 -0.294398 0.659054" quat="0.73297 -0.169973 0.0138632 0.658538" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.102727 0.0310702 0.001" pos="0.296431 -0.615167 0.76986" quat="0.961226 0.218446 -0.0258504 0.166307" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0946908 0.0422782 0.001" pos="0.112417 -0.766991 0.761185" quat="0.893871 -0.285672 -0.172241 -0.299532" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.103558 0.0451973 0.001" pos="-0.141725 -0.301778 0.755597" quat="0.138395 -0.274765 -0.346718 -0.88608" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.101764 0.0332358 0.001" pos="0.293288 -0.60812 0.799853" quat="0.726338 0.637055 0.0636217 0.250093" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.067676 0.0275993 0.001" pos="-0.0622808 -0.661429 0.695289" quat="0.862899 0.0934584 -0.467598 -0.167397" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.089965 0.0379181 0.001" pos="-0.181775 -0.565615 0.630294" quat="0.294044 0.0101258 0.146994 0.944367" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.112203 0.0425726 0.001" pos="-0.0372193 -0.811297 0.725983" quat="0.335722 0.0360444 -0.0484113 -0.940026" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.118423 0.0395463 0.001" pos="0.249662 -0.459755 0.724667" quat="0.764936 0.227182 0.239389 0.553131" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0935865 0.0310529 0.001" pos="-0.189473 -0.234396 0.665178" quat="0.382835 -0.124308 0.406518 0.8202" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.123238 0.0412615 0.001" pos="0.325551 -0.548454 0.673407" quat="0.956477 -0.103331 0.208589 0.175967" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.115637 0.0412255 0.001" pos="0.454928 -0.351608 0.689408" quat="0.967017 0.115541 0.187348 0.128178" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.118235 0.05 0.001" pos="0.259514 -0.444126 0.814947" quat="0.261446 -0.444925 -0.0713604 -0.853578" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.10713 0.04445 0.001" pos="0.223163 -0.230713 0.682117" quat="0.451592 -0.404647 -0.153733 0.780187" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.104553 0.0418409 0.001" pos="0.463031 -0.43862 0.669895" quat="0.896771 -0.312919 0.108665 -0.293386" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0969146 0.0298225 0.001" pos="-0.0624783 -0.539848 0.70015" quat="0.789094 0.097692 -0.322898 0.513346" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0685568 0.0262038 0.001" pos="0.324021 -0.314866 0.691416" quat="0.752807 -0.193063 -0.196922 0.597687" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0931047 0.0328584 0.001" pos="0.110067 -0.66523 0.786632" quat="0.737082 0.455405 -0.282857 0.411471" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0687651 0.0267095 0.001" pos="-0.0231677 -0.71689 0.792218" quat="0.319423 -0.147028 0.116027 -0.928918" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.110268 0.0409891 0.001" pos="-0.253646 -0.591403 0.531566" quat="0.293944 0.244597 0.245495 -0.890787" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0455552 0.0180173 0.001" pos="0.143316 -0.683596 0.797987" quat="0.238729 -0.224765 -0.0762524 -0.941634" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.102172 0.0337832 0.001" pos="0.070684 -0.554779 0.789565" quat="0.780308 0.132994 -0.0456992 0.60938" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0522467 0.0224334 0.001" pos="0.0438134 -0.703054 0.785816" quat="0.48007 0.38728 -0.414226 0.669301" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.102352 0.0394715 0.001" pos="-0.0381312 -0.66759 0.716062" quat="0.803917 -0.329777 -0.348026 -0.351913" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0519097 0.0176178 0.001" pos="-0.0460968 -0.300018 0.599957" quat="0.534511 -0.390067 -0.0213761 0.749459" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0697418 0.0300086 0.001" pos="-0.108482 -0.727299 0.56464" quat="0.624117 0.226173 0.184361 -0.7248" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0616218 0.0241259 0.001" pos="0.242972 -0.288248 0.695345" quat="0.718144 -0.149328 0.304154 0.607833" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0497931 0.0191882 0.001" pos="-0.235111 -0.52839 0.572308" quat="0.121572 -0.363278 0.0849338 0.919802" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0481303 0.0196798 0.001" pos="0.0432712 -0.272373 0.810208" quat="0.781505 -0.440557 -0.340074 0.281975" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0542778 0.0171014 0.001" pos="0.0100619 -0.720058 0.770683" quat="0.0162408 0.377489 0.0144515 0.925759" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.111445 0.0349367 0.001" pos="-0.0714846 -0.391128 0.774795" quat="0.615048 -0.341566 -0.481263 -0.52291" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.107502 0.0344103 0.001" pos="0.202996 -0.219565 0.717689" quat="0.511186 -0.0836067 0.0855632 0.851104" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0714797 0.0260395 0.001" pos="0.28348 -0.329509 0.74739" quat="0.420058 0.366051 0.0746057 0.827038" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.108336 0.0336568 0.001" pos="-0.164943 -0.528852 0.743579" quat="0.451783 -0.572327 -0.381548 -0.568116" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.104013 0.0328127 0.001" pos="-0.225118 -0.650908 0.606425" quat="0.0754685 -0.0705007 -0.0785357 0.991547" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0740041 0.0283363 0.001" pos="0.0116673 -0.797242 0.702962" quat="0.429609 0.207258 -0.121116 -0.870523" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.10271 0.0337254 0.001" pos="-0.103333 -0.236399 0.609849" quat="0.487094 -0.0621044 0.393576 0.777162" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0472669 0.0153869 0.001" pos="-0.103321 -0.282558 0.678917" quat="0.134896 -0.100291 -0.545531 0.821061" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0649988 0.0279455 0.001" pos="0.125189 -0.692747 0.790683" quat="0.329449 -0.0945706 -0.368459 -0.864151" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0406297 0.018191 0.001" pos="0.397548 -0.410317 0.736931" quat="0.970391 0.035409 0.101496 -0.216299" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0673208 0.0265044 0.001" pos="0.468055 -0.360032 0.736585" quat="0.860064 -0.308526 -0.34807 -0.209641" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0970964 0.0353358 0.001" pos="-0.200609 -0.605466 0.585924" quat="0.121052 -0.146261 0.12949 0.973235" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0941305 0.0337349 0.001" pos="0.0185287 -0.269678 0.597619" quat="0.855578 -0.163106 0.127988 0.474343" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0730701 0.0231686 0.001" pos="-0.169283 -0.433297 0.663529" quat="0.73293 -0.231271 -0.410998 0.490315" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.104689 0.0353532 0.001" pos="-0.0903578 -0.777098 0.697509" quat="0.10496 0.170877 -0.28514 -0.937272" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.117024 0.0406813 0.001" pos="-0.219745 -0.253262 0.654441" quat="0.174277 -0.237412 -0.023714 0.955354" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0995549 0.0390832 0.001" pos="-0.154509 -0.744118 0.54728" quat="0.510773 0.197292 0.340255 -0.764469" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0992326 0.0312842 0.001" pos="-0.184065 -0.566134 0.592154" quat="0.27625 0.00145051 0.276165 0.920552" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0877478 0.0317143 0.001" pos="-0.142952 -0.335938 0.809832" quat="0.580032 -0.180991 -0.572495 -0.550504" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0511842 0.0223789 0.001" pos="0.213602 -0.611881 0.813451" quat="0.777445 0.241246 -0.222296 0.536623" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0714526 0.0305339 0.001" pos="-0.10817 -0.713824 0.624489" quat="0.662344 -0.0274274 0.0161005 -0.748524" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.06045 0.0237676 0.001" pos="-0.0460732 -0.260712 0.784885" quat="0.397547 -0.14793 -0.0887811 0.901216" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.100494 0.0404942 0.001" pos="-0.0434906 -0.79374 0.653837" quat="0.200426 0.393248 -0.348657 -0.826815" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0942172 0.0337214 0.001" pos="0.122592 -0.724378 0.7424" quat="0.920679 -0.138785 -0.278797 -0.235288" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0485092 0.0210125 0.001" pos="-0.0255028 -0.294151 0.753526" quat="0.789164 -0.212962 -0.529784 -0.226265" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.105235 0.0419954 0.001" pos="0.47169 -0.425202 0.626849" quat="0.905369 -0.244356 0.27013 -0.218235" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0572475 0.0240852 0.001" pos="-0.0711229 -0.728158 0.62341" quat="0.828142 0.19757 -0.172864 -0.495243" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0942059 0.0418418 0.001" pos="0.148169 -0.605547 0.855981" quat="0.304966 0.458697 -0.0234072 0.834293" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.111925 0.0473482 0.001" pos="-0.0248573 -0.746898 0.647942" quat="0.86157 -0.11531 -0.139008 -0.474424" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.105059 0.0388009 0.001" pos="0.167449 -0.563723 0.826976" quat="0.594247 0.316457 -0.258391 0.692791" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0606562 0.0245218 0.001" pos="0.175892 -0.58032 0.803947" quat="-0.264721 0.444789 0.518305 0.680768" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0836837 0.0277938 0.001" pos="0.341005 -0.3201 0.78665" quat="0.884342 0.448311 -0.112927 0.0648292" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0779243 0.0303256 0.001" pos="-0.186938 -0.638465 0.599821" quat="0.0516283 -0.0886852 -0.47947 0.871538" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0845692 0.0329578 0.001" pos="-0.014974 -0.589883 0.67383" quat="0.834524 0.324552 -0.326933 0.302242" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0520718 0.0165986 0.001" pos="-0.151818 -0.515726 0.655771" quat="0.488309 0.469614 -0.283156 0.678852" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0664481 0.0295111 0.001" pos="-0.0776879 -0.270587 0.616307" quat="0.299016 -0.430362 -0.30076 0.796819" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.113515 0.0478943 0.001" pos="0.0933632 -0.754995 0.831256" quat="0.878993 -0.0992029 -0.450577 -0.120454" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.111228 0.0426501 0.001" pos="-0.279983 -0.52572 0.554152" quat="0.11963 0.250932 0.327013 -0.903208" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0469032 0.015 0.001" pos="0.300497 -0.357455 0.7601" quat="0.929396 -0.290418 -0.192941 -0.121056" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0843824 0.0365069 0.001" pos="-0.134639 -0.211652 0.668333" quat="0.559262 -0.278337 0.0445945 0.779593" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0436036 0.015 0.001" pos="0.0436686 -0.722857 0.726221" quat="0.693936 0.0530432 -0.252004 -0.672409" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.113313 0.0348106 0.001" pos="0.165707 -0.616333 0.855588" quat="0.130416 -0.54592 0.0104524 -0.827559" material="leaf"/>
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
    <geom name="spare_188" type="sphere" size="0.001" pos="238 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_189" type="sphere" size="0.001" pos="239 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="-0.00911872 -0.387412 0.555532" quat="0.998918 0.00145268 -0.0464771 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0206448 0.0206448 0.0238876" pos="0 0 -0.00726315" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.014463 0.014463 0.0215992" pos="0 0 0.00955154" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0291508 0.00179035 -0.0010738 0.0471535" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00179035 -0.0010738 0.0471535 0.00716141 -0.00429518 0.0651563" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00716141 -0.00429518 0.0651563 0.0161132 -0.00966416 0.0831591" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0184841 -0.0462508 0.571307" xyaxes="-0.996743 0.080645 0 -0.00371285 -0.0458895 0.99894" fovy="69.4"/>
  </worldbody>
</mujoco>
