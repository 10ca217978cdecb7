<mujoco model="hard-v2-157">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.262369" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.262369 0.0443223 -0.601628 0.453472" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0443223 -0.601628 0.453472 0.0683683 -0.74286 0.539106" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.0683683 -0.74286 0.539106 0.139261 -0.805328 0.616424" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.0683683 -0.74286 0.539106 0.0502478 -0.841816 0.562029" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.0683683 -0.74286 0.539106 0.0308283 -0.838199 0.585659" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0443223 -0.601628 0.453472 0.0440287 -0.687356 0.567287" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.0440287 -0.687356 0.567287 0.0552196 -0.69137 0.660326" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="0.0440287 -0.687356 0.567287 0.0690204 -0.717998 0.647605" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.262369 0.0538676 -0.45121 0.458792" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.0538676 -0.45121 0.458792 0.000677936 -0.377306 0.585478" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.000677936 -0.377306 0.585478 -0.0215393 -0.312203 0.623401" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.000677936 -0.377306 0.585478 -0.00221176 -0.313774 0.635586" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.000677936 -0.377306 0.585478 -0.0731761 -0.333237 0.674565" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.0538676 -0.45121 0.458792 0.12532 -0.337701 0.534478" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.12532 -0.337701 0.534478 0.126505 -0.310742 0.54724" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.12532 -0.337701 0.534478 0.149812 -0.313467 0.546474" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.12532 -0.337701 0.534478 0.131325 -0.312614 0.570985" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.0538676 -0.45121 0.458792 0.00633148 -0.414719 0.573075" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.00633148 -0.414719 0.573075 -0.0119656 -0.345558 0.620948" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.00633148 -0.414719 0.573075 -0.0293831 -0.417973 0.65735" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.262369 -0.089272 -0.561461 0.485665" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="-0.089272 -0.561461 0.485665 -0.129875 -0.604831 0.634291" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.129875 -0.604831 0.634291 -0.141387 -0.570289 0.745474" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.129875 -0.604831 0.634291 -0.161415 -0.564532 0.737832" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="-0.089272 -0.561461 0.485665 -0.197228 -0.63971 0.5979" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.197228 -0.63971 0.5979 -0.284373 -0.617747 0.671952" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.197228 -0.63971 0.5979 -0.223759 -0.724415 0.701846" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="-0.089272 -0.561461 0.485665 -0.123706 -0.593832 0.63047" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="-0.123706 -0.593832 0.63047 -0.148767 -0.650287 0.707208" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.123706 -0.593832 0.63047 -0.140513 -0.660768 0.72236" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.123706 -0.593832 0.63047 -0.194602 -0.617557 0.702926" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.003" fromto="-0.0224149 -0.417338 0.640908 -0.0185982 -0.360198 0.644732" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0772654 0.0276766 0.001" pos="-0.193917 -0.494681 0.739403" quat="0.43272 -0.167584 -0.252766 0.848986" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0641341 0.0270784 0.001" pos="0.0529836 -0.310289 0.620525" quat="0.916773 0.181479 -0.0936878 0.343242" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.121661 0.0406037 0.001" pos="-0.280479 -0.685083 0.790201" quat="0.677625 -0.227581 -0.468077 -0.519553" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0670448 0.0211704 0.001" pos="-0.210537 -0.522479 0.688705" quat="0.29769 -0.229262 -0.319805 0.869795" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0659227 0.0209384 0.001" pos="0.073039 -0.891304 0.502197" quat="0.781479 0.173527 0.368034 -0.473001" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0483005 0.0177107 0.001" pos="0.00207069 -0.813341 0.53488" quat="0.16966 0.134135 -0.0488894 -0.975107" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.116279 0.0428292 0.001" pos="0.0563547 -0.893995 0.588386" quat="0.483189 -0.31358 0.363184 -0.732321" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0932102 0.0362355 0.001" pos="0.00640393 -0.803486 0.660579" quat="0.467122 -0.0101171 -0.162023 -0.869163" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0976486 0.0397656 0.001" pos="-0.158818 -0.761197 0.597134" quat="0.801167 0.244188 -0.0106013 -0.546251" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.083551 0.0364047 0.001" pos="-0.0648712 -0.252262 0.558509" quat="0.332153 -0.411231 -0.0607649 0.846683" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0692997 0.0223477 0.001" pos="-0.223077 -0.676696 0.725821" quat="0.078093 -0.061399 0.417414 -0.90327" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0838388 0.0284438 0.001" pos="-0.0562149 -0.512214 0.670309" quat="0.601361 0.0512866 -0.175345 -0.777811" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0694267 0.0296472 0.001" pos="0.11379 -0.893272 0.583065" quat="0.848311 -0.395836 0.0170526 -0.351271" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0637815 0.0222381 0.001" pos="-0.0953769 -0.565219 0.777061" quat="0.67499 -0.671294 -0.225875 -0.206722" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.108411 0.0454061 0.001" pos="0.148969 -0.87092 0.515639" quat="0.697254 0.441997 0.00548687 -0.564309" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0896342 0.0338993 0.001" pos="0.213184 -0.258974 0.541271" quat="0.930713 -0.17876 0.0460983 0.315741" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0413499 0.0177399 0.001" pos="-0.155416 -0.596464 0.730526" quat="0.786479 0.0944097 -0.572015 0.212922" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.12238 0.0468755 0.001" pos="-0.0310324 -0.20786 0.705392" quat="0.801595 0.0174921 -0.143142 0.580216" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0800527 0.0254456 0.001" pos="-0.110307 -0.319552 0.621579" quat="0.0394718 0.0478071 0.170352 0.983431" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.104558 0.0344645 0.001" pos="-0.220456 -0.484124 0.677755" quat="0.425715 -0.16719 -0.0955576 0.884128" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.108824 0.0361602 0.001" pos="-0.0619655 -0.507648 0.782218" quat="0.896826 0.305729 -0.111652 0.29961" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0723328 0.0277797 0.001" pos="-0.149486 -0.374292 0.667059" quat="0.242776 -0.0108187 0.199194 -0.94935" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.1187 0.0444317 0.001" pos="-0.147591 -0.832761 0.683533" quat="0.885769 0.0160736 0.0689927 -0.458688" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0925403 0.0358265 0.001" pos="-0.0265825 -0.87619 0.628965" quat="0.0448587 -0.375196 0.322191 -0.867991" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0678526 0.0219743 0.001" pos="0.101996 -0.853581 0.606212" quat="0.834893 -0.278942 -0.23917 -0.409808" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.120902 0.0453874 0.001" pos="-0.347702 -0.698686 0.751298" quat="0.166368 0.127753 -0.413099 0.8862" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0560365 0.0220476 0.001" pos="-0.00938927 -0.356148 0.680496" quat="0.781656 0.0691632 -0.232943 0.574429" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0574641 0.0256405 0.001" pos="-0.291313 -0.734389 0.687556" quat="0.112159 -0.0634326 0.682449 -0.719486" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.11554 0.0491445 0.001" pos="0.17666 -0.650866 0.666101" quat="0.876469 0.450182 0.00810047 0.170505" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0475181 0.0171648 0.001" pos="0.0695993 -0.83396 0.62183" quat="0.801588 -0.275028 -0.373681 -0.377067" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0718716 0.0298605 0.001" pos="-0.0921624 -0.703924 0.677533" quat="0.868357 -0.158249 0.115038 -0.455718" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.086854 0.0276864 0.001" pos="0.0512248 -0.448206 0.703826" quat="0.907001 -0.193903 -0.294574 -0.230167" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.123786 0.0440744 0.001" pos="0.0622306 -0.941055 0.500807" quat="0.733241 0.262238 0.191926 -0.597288" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0871192 0.031123 0.001" pos="0.0871611 -0.905257 0.49103" quat="0.823962 0.0427049 0.401284 -0.397787" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0621786 0.0259908 0.001" pos="0.170198 -0.756324 0.661149" quat="0.838957 0.196308 -0.304992 0.405701" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.122929 0.05 0.001" pos="-0.0130079 -0.690031 0.699217" quat="0.951006 0.157408 -0.13918 -0.226805" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.123155 0.05 0.001" pos="0.0945764 -0.29952 0.674872" quat="0.207248 0.585837 -0.137168 0.771381" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.103664 0.0425316 0.001" pos="0.0392062 -0.247288 0.504509" quat="0.304426 -0.201929 -0.0698915 0.928259" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0990792 0.0436188 0.001" pos="-0.0705241 -0.849584 0.546475" quat="0.122221 0.135348 0.0926302 -0.978858" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0944625 0.0358741 0.001" pos="-0.0481352 -0.846659 0.563918" quat="0.158987 -0.0315734 -0.0521998 -0.985394" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0901281 0.0287397 0.001" pos="0.133457 -0.907356 0.59176" quat="0.680048 -0.0996491 0.271235 -0.673822" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0777807 0.0237133 0.001" pos="-0.22968 -0.653764 0.74067" quat="-0.0448314 0.115571 0.514247 0.848636" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0842581 0.0284289 0.001" pos="-0.172259 -0.59198 0.780543" quat="0.54443 0.274386 -0.385587 0.692554" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.108791 0.0418499 0.001" pos="-0.23337 -0.714833 0.6511" quat="0.284662 0.242546 -0.177631 -0.910267" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.115398 0.0412864 0.001" pos="0.198016 -0.379803 0.659619" quat="0.867371 -0.0667722 -0.374635 -0.320713" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0914494 0.035159 0.001" pos="-0.126181 -0.730113 0.646419" quat="0.616297 0.428386 -0.189203 -0.63314" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0612904 0.0209231 0.001" pos="0.0391855 -0.894227 0.535343" quat="0.547838 0.501121 -0.0185657 -0.669632" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.101497 0.0360883 0.001" pos="-0.0673255 -0.317718 0.73038" quat="-0.0123474 -0.550758 0.0616365 -0.832294" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0485513 0.015989 0.001" pos="-0.0694702 -0.340242 0.636288" quat="-0.0526352 -0.222351 0.281224 -0.932042" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.100409 0.0322831 0.001" pos="-0.0294776 -0.855316 0.62681" quat="0.20937 -0.303908 -0.11251 -0.922576" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0542296 0.0178421 0.001" pos="-0.0185978 -0.836686 0.63411" quat="-0.0513941 0.374681 0.154367 0.912767" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0921181 0.0373181 0.001" pos="-0.0704327 -0.490742 0.756054" quat="0.911564 0.0157377 -0.0471312 0.408145" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0411866 0.015 0.001" pos="-0.244798 -0.606626 0.68017" quat="0.0443983 -0.226585 -0.244797 0.941681" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.111632 0.0404874 0.001" pos="-0.0416042 -0.396594 0.769494" quat="0.690687 -0.296283 -0.434093 -0.496721" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.099905 0.0362217 0.001" pos="-0.0145071 -0.842646 0.691149" quat="-0.0486445 -0.548051 0.108793 -0.827912" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0878923 0.0344301 0.001" pos="-0.00716892 -0.323646 0.676943" quat="0.705744 -0.257083 -0.455401 0.477958" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.1108 0.049692 0.001" pos="-0.209368 -0.733842 0.653956" quat="0.449219 0.0657215 0.233383 -0.859892" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0470773 0.0206503 0.001" pos="-0.0654883 -0.388741 0.691366" quat="0.402098 -0.474896 0.0610562 -0.780425" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0547021 0.0211162 0.001" pos="-0.107677 -0.52457 0.734697" quat="0.889942 -0.220317 -0.222594 0.331536" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.102664 0.0442177 0.001" pos="0.17124 -0.7057 0.673693" quat="0.915312 -0.39398 -0.0281936 -0.078667" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0400489 0.0165645 0.001" pos="-0.295404 -0.65906 0.633611" quat="0.31467 0.140348 -0.0699325 -0.936159" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0516434 0.0207959 0.001" pos="-0.287978 -0.740273 0.6969" quat="0.109798 0.0674974 -0.299484 -0.945356" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0776589 0.0305052 0.001" pos="-0.160399 -0.63507 0.787242" quat="0.817208 -0.12937 -0.525276 -0.198796" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.049422 0.0165723 0.001" pos="0.0355075 -0.875773 0.509306" quat="0.620469 0.0248013 0.641508 -0.450413" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.120176 0.0469989 0.001" pos="-0.0223998 -0.220533 0.546176" quat="0.453543 -0.465753 -0.140828 0.746686" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.118565 0.0382037 0.001" pos="-0.268204 -0.717186 0.652962" quat="0.467208 0.0786616 0.258601 -0.841816" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0843365 0.0300285 0.001" pos="0.229097 -0.305212 0.583852" quat="0.996569 -0.00442579 -0.0715196 0.0414305" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0544558 0.0209647 0.001" pos="-0.0072123 -0.675696 0.686417" quat="0.186492 0.125638 -0.412384 0.882823" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0917271 0.0412331 0.001" pos="-0.076801 -0.227089 0.664069" quat="0.690158 0.0818537 0.154534 0.702212" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0951688 0.0343954 0.001" pos="0.0356169 -0.261804 0.522638" quat="0.289507 -0.0766597 0.0521421 0.952675" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0987005 0.0311507 0.001" pos="-0.130958 -0.594811 0.809194" quat="0.718016 0.1344 -0.511085 0.45297" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0408182 0.0170417 0.001" pos="0.135996 -0.749809 0.62516" quat="0.524343 0.669129 -0.00119637 0.526621" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0672011 0.0217259 0.001" pos="-0.0707472 -0.373393 0.657185" quat="0.0221126 -0.329077 0.0644468 -0.941842" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.101048 0.0421351 0.001" pos="0.245036 -0.811718 0.569118" quat="0.947327 -0.24148 0.208983 0.0242086" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.073554 0.0230136 0.001" pos="-0.244262 -0.681862 0.776751" quat="0.367207 0.499397 -0.0919171 0.779303" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0577023 0.0218734 0.001" pos="-0.147412 -0.708046 0.670576" quat="0.962822 -0.0252803 -0.167461 -0.210458" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0519655 0.0198073 0.001" pos="-0.188419 -0.61218 0.760707" quat="0.279492 -0.249607 0.122927 -0.91895" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0409226 0.015 0.001" pos="-0.0538118 -0.366952 0.707507" quat="0.640148 -0.375935 -0.357113 -0.566881" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0946543 0.0369781 0.001" pos="-0.0691143 -0.827015 0.569843" quat="0.0555694 0.0140615 0.132479 -0.989527" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.123593 0.0481617 0.001" pos="0.0359659 -0.233279 0.555344" quat="0.806171 0.151694 0.374858 0.431925" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0956987 0.0379293 0.001" pos="-0.176586 -0.716148 0.669452" quat="0.640466 -0.147294 0.166595 -0.735087" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0577 0.0200868 0.001" pos="-0.303633 -0.682742 0.671351" quat="0.478752 0.109506 -0.393391 -0.777205" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.110699 0.0408218 0.001" pos="-0.0745304 -0.339453 0.726783" quat="0.0932013 -0.448614 -0.0735737 -0.885802" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.102611 0.0393486 0.001" pos="0.0632885 -0.33475 0.701581" quat="0.88914 0.118805 -0.407549 0.170936" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0702136 0.0287162 0.001" pos="-0.0776588 -0.606805 0.788679" quat="0.932997 0.0587142 -0.28504 -0.211708" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.042221 0.015 0.001" pos="-0.172001 -0.616686 0.750194" quat="0.593904 -0.0536117 -0.40627 -0.69235" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0783236 0.0246174 0.001" pos="-0.092571 -0.739111 0.705829" quat="0.846506 0.200721 -0.0122598 -0.492939" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0698132 0.0296383 0.001" pos="-0.162886 -0.615456 0.790473" quat="0.406499 0.450403 -0.11658 0.786323" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.123754 0.047421 0.001" pos="0.251665 -0.732151 0.64191" quat="0.956891 0.0548157 -0.09609 0.268555" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0713803 0.0225915 0.001" pos="0.137892 -0.67136 0.67091" quat="0.935368 -0.15408 -0.186698 0.257857" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0893916 0.0271904 0.001" pos="-0.214238 -0.531218 0.749588" quat="0.516842 0.308456 -0.0428822 0.797427" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0613945 0.0199428 0.001" pos="-0.137062 -0.645857 0.748814" quat="0.508333 -0.493173 0.124198 -0.694948" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.100468 0.0319524 0.001" pos="-0.178022 -0.378767 0.658217" quat="0.197761 -0.0829932 0.660083 -0.719926" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.120745 0.0475493 0.001" pos="-0.0990054 -0.75414 0.704151" quat="0.939964 -0.202962 -0.0987622 -0.255967" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0576323 0.0197688 0.001" pos="0.190257 -0.32968 0.494658" quat="0.909125 -0.276664 0.294056 0.102366" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.119806 0.05 0.001" pos="0.123682 -0.932529 0.586943" quat="0.911259 0.0796357 -0.0506864 -0.400869" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0428098 0.0163962 0.001" pos="-0.0640738 -0.276396 0.679882" quat="0.737732 0.18568 0.0991117 0.641444" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0768191 0.0329675 0.001" pos="-0.0584096 -0.539301 0.769666" quat="0.948953 0.226586 -0.0911647 0.199591" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0808849 0.0264115 0.001" pos="-0.03216 -0.866117 0.598439" quat="0.165492 -0.195664 -0.0406499 -0.965751" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0896498 0.0338937 0.001" pos="0.0623971 -0.818863 0.629623" quat="0.690818 0.0628484 -0.000828533 -0.720291" material="leaf"/>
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
    <body name="avocado" pos="-0.0259569 -0.345736 0.52715" quat="0.99731 0.0631 -0.0372853 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0190338 0.0190338 0.0240309" pos="0 0 -0.00526977" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0146375 0.0146375 0.0223705" pos="0 0 0.0069301" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0273006 0.00179454 4.64341e-05 0.0573975" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00179454 4.64341e-05 0.0573975 0.00717815 0.000185736 0.0874943" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00717815 0.000185736 0.0874943 0.0161508 0.000417907 0.117591" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.039299 0.0363632 0.574101" xyaxes="-0.999018 -0.0442973 0 0.00577408 -0.13022 0.991468" fovy="69.4"/>
  </worldbody>
</mujoco>
