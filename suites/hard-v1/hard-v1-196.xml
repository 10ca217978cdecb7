<mujoco model="hard-v1-196">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.287484" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.287484 0.131507 -0.542326 0.472708" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.131507 -0.542326 0.472708 0.181072 -0.464559 0.584371" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.181072 -0.464559 0.584371 0.18544 -0.422443 0.663189" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.181072 -0.464559 0.584371 0.178185 -0.39294 0.661213" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.131507 -0.542326 0.472708 0.156511 -0.499441 0.613209" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.156511 -0.499441 0.613209 0.221042 -0.493108 0.70489" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.156511 -0.499441 0.613209 0.162508 -0.438241 0.698252" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.156511 -0.499441 0.613209 0.14473 -0.444946 0.710319" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.287484 -0.000758535 -0.441085 0.461708" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.000758535 -0.441085 0.461708 -0.056471 -0.365479 0.531718" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.056471 -0.365479 0.531718 -0.0945198 -0.30547 0.539413" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.056471 -0.365479 0.531718 -0.0762952 -0.303441 0.538103" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.056471 -0.365479 0.531718 -0.0498866 -0.315711 0.608608" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.000758535 -0.441085 0.461708 -0.00852812 -0.435345 0.577509" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.00852812 -0.435345 0.577509 0.00178617 -0.452612 0.652148" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.00852812 -0.435345 0.577509 -0.00615854 -0.447914 0.658761" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="-0.000758535 -0.441085 0.461708 -0.0023371 -0.428599 0.586426" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.0023371 -0.428599 0.586426 0.00832802 -0.368618 0.652534" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.0023371 -0.428599 0.586426 -0.00826962 -0.43156 0.684624" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.0023371 -0.428599 0.586426 -0.0301386 -0.443307 0.675123" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.287484 -0.117232 -0.483295 0.49495" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="-0.117232 -0.483295 0.49495 -0.206723 -0.364498 0.58953" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.206723 -0.364498 0.58953 -0.236689 -0.344108 0.607383" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.206723 -0.364498 0.58953 -0.244676 -0.344925 0.599044" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="-0.117232 -0.483295 0.49495 -0.240216 -0.413815 0.576942" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.240216 -0.413815 0.576942 -0.280641 -0.378079 0.666814" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.240216 -0.413815 0.576942 -0.276266 -0.366163 0.638378" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="-0.117232 -0.483295 0.49495 -0.158248 -0.422731 0.655249" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.158248 -0.422731 0.655249 -0.223122 -0.387543 0.729803" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.158248 -0.422731 0.655249 -0.223226 -0.427867 0.768086" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.012" fromto="0.01 -0.5 0.287484 -0.0587275 -0.623519 0.504482" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="-0.0587275 -0.623519 0.504482 -0.0689408 -0.700156 0.686596" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.0689408 -0.700156 0.686596 -0.035935 -0.734291 0.818848" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.0689408 -0.700156 0.686596 -0.0353842 -0.697148 0.806828" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="-0.0587275 -0.623519 0.504482 -0.0733431 -0.604273 0.667091" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="-0.0733431 -0.604273 0.667091 -0.0863049 -0.557919 0.755751" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="-0.0733431 -0.604273 0.667091 -0.0583118 -0.55169 0.78396" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="-0.0587275 -0.623519 0.504482 -0.184464 -0.610457 0.625565" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="-0.184464 -0.610457 0.625565 -0.236595 -0.576763 0.734201" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="-0.184464 -0.610457 0.625565 -0.27064 -0.629663 0.687309" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="-0.184464 -0.610457 0.625565 -0.2933 -0.636293 0.702672" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.012" fromto="0.01 -0.5 0.287484 0.049146 -0.645062 0.515092" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.0069282" fromto="0.049146 -0.645062 0.515092 0.0550819 -0.800872 0.659269" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.004" fromto="0.0550819 -0.800872 0.659269 0.0851341 -0.841617 0.779255" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.004" fromto="0.0550819 -0.800872 0.659269 0.00538425 -0.884385 0.746834" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.004" fromto="0.0550819 -0.800872 0.659269 0.106379 -0.866043 0.784217" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.0069282" fromto="0.049146 -0.645062 0.515092 0.151787 -0.689573 0.661789" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.004" fromto="0.151787 -0.689573 0.661789 0.224537 -0.677258 0.759437" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.004" fromto="0.151787 -0.689573 0.661789 0.170827 -0.731953 0.775732" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.004" fromto="0.151787 -0.689573 0.661789 0.244969 -0.709697 0.722576" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.0069282" fromto="0.049146 -0.645062 0.515092 0.0413247 -0.752979 0.679306" material="bark"/>
    <geom name="branch_51" type="capsule" size="0.00489898" fromto="0.0413247 -0.752979 0.679306 0.0650693 -0.766662 0.816656" material="bark"/>
    <geom name="branch_52" type="capsule" size="0.00489898" fromto="0.0413247 -0.752979 0.679306 0.0775073 -0.854404 0.764428" material="bark"/>
    <geom name="branch_53" type="capsule" size="0.003" fromto="-0.00681043 -0.430832 0.660471 -0.00768896 -0.340557 0.66314" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0877297 0.0390709 0.001" pos="0.077652 -0.765741 0.768787" quat="0.178081 -0.20636 0.310958 -0.910499" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0463863 0.0197709 0.001" pos="-0.0519299 -0.868505 0.76204" quat="0.117378 0.139253 0.104746 0.977681" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0581044 0.0245087 0.001" pos="0.0643965 -0.894658 0.708147" quat="0.626192 0.268983 0.0999211 -0.724947" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.109127 0.0397303 0.001" pos="-0.335218 -0.396069 0.730635" quat="0.107999 -0.141627 -0.153655 0.97194" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.041826 0.0166838 0.001" pos="-0.327555 -0.5911 0.706325" quat="0.442366 0.0538779 0.0362684 0.89448" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0745515 0.0278134 0.001" pos="0.213509 -0.374843 0.665981" quat="0.871484 -0.168369 0.0687103 0.455462" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0534018 0.0216948 0.001" pos="0.0668011 -0.435533 0.664803" quat="0.983925 -0.0844701 -0.104141 0.117948" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.044203 0.0162855 0.001" pos="-0.306026 -0.617352 0.645042" quat="0.128903 -0.277034 0.148985 0.940447" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0703897 0.0222042 0.001" pos="-0.110309 -0.668599 0.824465" quat="0.238771 0.212854 -0.228735 0.919436" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0527981 0.0235383 0.001" pos="-0.13204 -0.296104 0.485869" quat="0.257342 -0.371861 0.312637 0.835316" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0499262 0.0200694 0.001" pos="-0.0832862 -0.649552 0.782265" quat="0.452865 0.187903 -0.0871651 0.867184" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0597431 0.0214203 0.001" pos="0.232373 -0.763541 0.754008" quat="0.964315 -0.0170771 0.0406579 -0.261059" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.059446 0.0257613 0.001" pos="-0.204321 -0.410867 0.796442" quat="0.710566 -0.327214 -0.45914 -0.420973" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.092218 0.033458 0.001" pos="-0.308608 -0.415847 0.709407" quat="0.0349171 -0.138239 -0.110431 0.983603" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0776571 0.0337091 0.001" pos="-0.15737 -0.297402 0.558859" quat="0.105538 0.144933 0.175448 0.968026" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0918443 0.0398351 0.001" pos="0.0109017 -0.536481 0.794571" quat="0.867044 0.450704 -0.117598 0.176839" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0937923 0.0294195 0.001" pos="0.283367 -0.809216 0.701188" quat="0.798879 0.195618 -0.0161758 -0.568563" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.102619 0.0365993 0.001" pos="0.0830377 -0.287722 0.611199" quat="0.80231 0.417003 0.347827 0.247839" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.12221 0.0426087 0.001" pos="0.00260821 -0.423927 0.65671" quat="0.591417 -0.598129 -0.0754107 -0.535519" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0747454 0.0274266 0.001" pos="0.27652 -0.691117 0.642799" quat="0.910037 -0.258219 0.29046 0.144183" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0724666 0.0258428 0.001" pos="0.0723214 -0.405792 0.627582" quat="0.936656 -0.248425 -0.173459 0.175709" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0414009 0.015021 0.001" pos="-0.276075 -0.593269 0.692717" quat="0.0538156 0.0736777 -0.0159227 -0.995702" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0539531 0.0184994 0.001" pos="0.200765 -0.49673 0.703806" quat="0.882182 -0.143525 -0.343292 -0.288628" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0739954 0.0255296 0.001" pos="0.078571 -0.394472 0.693976" quat="0.948619 0.0463503 -0.298312 -0.0947844" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0822779 0.029621 0.001" pos="-0.0626977 -0.608167 0.823078" quat="0.614988 0.0450994 -0.200189 0.761367" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0661241 0.0201548 0.001" pos="0.092263 -0.732957 0.776997" quat="0.120567 -0.182003 -0.207762 -0.953506" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0959508 0.0379241 0.001" pos="0.0810688 -0.395763 0.71479" quat="-0.0265902 -0.248271 0.153642 -0.956059" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.108424 0.0442733 0.001" pos="0.176094 -0.789531 0.730694" quat="0.970758 0.224951 -0.0815532 0.0193589" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0841958 0.0354591 0.001" pos="0.201336 -0.850941 0.773034" quat="0.865997 -0.497128 -0.0163397 0.0514478" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0667236 0.024277 0.001" pos="-0.0176139 -0.618667 0.821101" quat="0.750719 -0.212468 -0.275292 0.561687" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0967584 0.0347773 0.001" pos="0.0973034 -0.908784 0.786358" quat="0.908865 -0.150153 -0.269687 -0.280512" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0567731 0.020867 0.001" pos="0.128692 -0.837477 0.811809" quat="0.78852 0.484574 -0.237142 0.295276" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0898559 0.0364353 0.001" pos="0.0689384 -0.306154 0.600526" quat="0.88476 -0.128377 0.146987 0.423218" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.066546 0.0253929 0.001" pos="-0.0624468 -0.237623 0.50751" quat="0.834658 0.00113894 0.235041 0.498096" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0978852 0.0325773 0.001" pos="-0.104369 -0.451685 0.767674" quat="0.48803 0.248196 0.447322 0.707197" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.113967 0.0420064 0.001" pos="0.00689412 -0.658352 0.835812" quat="0.539762 -0.0807518 -0.490114 0.67965" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.119995 0.0393775 0.001" pos="-0.135221 -0.447292 0.76267" quat="0.451523 -0.140705 -0.236719 0.848701" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0699491 0.023392 0.001" pos="0.0965822 -0.809899 0.843741" quat="0.397329 0.548601 0.0318634 0.73495" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.119452 0.05 0.001" pos="-0.260928 -0.473753 0.754592" quat="0.683819 -0.301484 -0.254982 -0.613582" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0601707 0.0218829 0.001" pos="0.279856 -0.737887 0.666698" quat="0.881506 -0.246597 0.38033 -0.132233" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0826692 0.0274915 0.001" pos="0.158192 -0.609604 0.768276" quat="0.451513 0.37001 0.0284135 0.811432" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0498993 0.0159359 0.001" pos="-0.34493 -0.607869 0.675499" quat="0.237961 -0.213552 0.0298451 0.947037" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0533687 0.0164057 0.001" pos="-0.11329 -0.303317 0.630982" quat="0.166075 0.0934297 -0.5152 0.835619" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0875791 0.0352351 0.001" pos="-0.327696 -0.561414 0.649405" quat="0.233638 -0.278392 -0.460753 0.809702" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.120237 0.05 0.001" pos="0.0336123 -0.33507 0.707093" quat="0.785675 0.264024 -0.168997 0.533334" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0438342 0.0161475 0.001" pos="0.0308191 -0.811534 0.833237" quat="0.36061 -0.280869 0.269444 -0.847628" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.115639 0.0392944 0.001" pos="-0.324124 -0.420608 0.655144" quat="0.251678 -0.260307 0.144964 -0.920806" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.106741 0.0348712 0.001" pos="-0.0879817 -0.62256 0.817757" quat="0.455458 0.389861 0.0496703 0.798811" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0985941 0.0435363 0.001" pos="0.130339 -0.972732 0.753446" quat="0.732144 0.263485 -0.040583 -0.626812" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0756905 0.0330316 0.001" pos="0.05588 -0.896792 0.821138" quat="0.866114 -0.168053 -0.441052 -0.164552" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0972134 0.0434528 0.001" pos="0.0072763 -0.341218 0.672472" quat="0.641512 0.390335 0.0873285 0.65458" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0527367 0.0195505 0.001" pos="0.145758 -0.812178 0.742618" quat="0.830647 0.513279 0.0248754 0.214366" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0960646 0.0320909 0.001" pos="-0.131138 -0.644945 0.809157" quat="0.306711 0.196615 -0.19588 0.910441" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.123419 0.0491107 0.001" pos="-0.0989045 -0.821281 0.798701" quat="0.268216 0.160741 -0.33296 0.889584" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0437327 0.0175771 0.001" pos="-0.314186 -0.674341 0.667387" quat="0.44021 0.173919 0.184041 -0.86145" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.12168 0.0367143 0.001" pos="0.0465919 -0.387462 0.664063" quat="0.289463 0.0360858 0.103107 0.950935" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0479718 0.0210835 0.001" pos="0.26225 -0.628508 0.746529" quat="0.882715 0.142324 0.182074 0.409154" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.122707 0.05 0.001" pos="0.175958 -0.55085 0.778331" quat="0.772313 0.0270827 -0.505902 -0.383227" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0588304 0.0220942 0.001" pos="0.240833 -0.725587 0.763037" quat="0.983413 0.173476 -0.052955 0.000909412" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0777109 0.0254261 0.001" pos="0.0572555 -0.698041 0.803473" quat="0.753433 0.657261 0.0103681 -0.0154351" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0917581 0.0300844 0.001" pos="-0.076029 -0.32662 0.612269" quat="0.355378 0.0538672 0.243696 0.900787" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0442281 0.01526 0.001" pos="0.0325597 -0.891951 0.773252" quat="0.335507 -0.0893841 0.027706 -0.937378" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0429366 0.015 0.001" pos="-0.0161362 -0.289123 0.569236" quat="0.681845 -0.587827 -0.1742 0.399" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.046172 0.0186043 0.001" pos="-0.0197694 -0.620366 0.706754" quat="0.94338 0.175281 -0.231616 -0.160202" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0990557 0.0333872 0.001" pos="-0.0322416 -0.342502 0.677247" quat="0.556273 0.282454 0.031202 0.780901" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0438018 0.0188708 0.001" pos="0.0506921 -0.445487 0.653377" quat="0.944322 -0.310133 -0.103296 -0.0374566" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0425825 0.0168811 0.001" pos="0.0183264 -0.480628 0.697542" quat="0.854443 -0.0142953 -0.135714 -0.501304" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0586816 0.025884 0.001" pos="0.227476 -0.605806 0.771671" quat="0.723118 0.114666 -0.0368546 0.680143" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0811453 0.0254511 0.001" pos="0.0759039 -0.433753 0.739767" quat="-0.133416 0.178375 0.664429 0.713384" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.111562 0.0444038 0.001" pos="-0.134856 -0.353188 0.802537" quat="0.74965 0.413689 -0.183859 0.482786" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.096693 0.0322851 0.001" pos="-0.329936 -0.694356 0.623257" quat="0.288675 0.32955 -0.128226 -0.889731" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0549399 0.0172196 0.001" pos="0.229262 -0.60909 0.774348" quat="0.729708 -0.0361337 -0.178719 0.659" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0888173 0.0354826 0.001" pos="0.185128 -0.808477 0.817965" quat="0.938769 0.0356053 -0.170394 0.297339" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0452778 0.0192171 0.001" pos="0.221709 -0.435756 0.72343" quat="0.684018 0.194045 -0.0254789 0.702721" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0636261 0.0236633 0.001" pos="0.244438 -0.350797 0.657142" quat="0.956373 0.081662 0.0506272 0.275898" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0836622 0.0304604 0.001" pos="-0.101923 -0.282263 0.450597" quat="0.314173 -0.546472 0.0424183 0.775155" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0929026 0.0409807 0.001" pos="-0.149407 -0.575192 0.831717" quat="0.256106 -0.131465 -0.658662 -0.695191" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.111338 0.0497414 0.001" pos="0.115752 -0.338468 0.644504" quat="0.374904 -0.423217 -0.415271 0.71266" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0698816 0.0224518 0.001" pos="0.0296424 -0.298189 0.611805" quat="0.701974 -0.367371 0.00325498 0.610131" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0747663 0.0322819 0.001" pos="-0.306128 -0.450736 0.708562" quat="0.515865 -0.274138 -0.0946682 -0.806083" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0894759 0.0271886 0.001" pos="-0.286315 -0.725543 0.665922" quat="0.491572 0.332749 -0.3784 -0.710245" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0687981 0.0279721 0.001" pos="-0.257459 -0.43188 0.665307" quat="-0.05225 0.135638 -0.630341 -0.762589" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0679043 0.0288285 0.001" pos="-0.270009 -0.377995 0.671241" quat="0.185831 -0.483656 0.0514922 -0.853752" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0549442 0.0245008 0.001" pos="0.0970651 -0.91593 0.733779" quat="0.725384 0.094528 0.0671448 -0.678508" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0528307 0.0216208 0.001" pos="-0.254045 -0.444449 0.69515" quat="0.0890402 0.174152 -0.337551 -0.920762" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0709372 0.0311836 0.001" pos="0.235499 -0.681555 0.785705" quat="0.937015 0.134227 -0.146853 0.287088" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0937954 0.0369214 0.001" pos="0.125551 -0.951701 0.725949" quat="0.710839 0.365536 -0.101884 -0.592209" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0639345 0.0212798 0.001" pos="-0.267518 -0.538156 0.665346" quat="0.392994 -0.0468673 0.2215 0.891233" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0657983 0.0271823 0.001" pos="-0.161097 -0.539182 0.742462" quat="0.158934 0.0158321 0.113301 0.980639" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0968253 0.0345668 0.001" pos="-0.0954709 -0.511925 0.676749" quat="0.315338 -0.038591 -0.169772 -0.932872" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0524068 0.015882 0.001" pos="0.252297 -0.537004 0.664727" quat="0.863948 -0.369059 0.211901 -0.269236" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0837138 0.0350442 0.001" pos="0.0941942 -0.433869 0.632904" quat="0.995375 0.0281894 -0.0713172 0.0578633" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0871645 0.0286514 0.001" pos="0.126959 -0.530405 0.751191" quat="0.538536 -0.321279 -0.230349 -0.744109" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.069568 0.0276616 0.001" pos="-0.178896 -0.308349 0.5345" quat="0.00344081 0.0335063 -0.414527 -0.909413" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.109591 0.0376757 0.001" pos="0.288734 -0.389335 0.69178" quat="0.877113 0.0482765 0.0858571 0.470075" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0502129 0.0162907 0.001" pos="0.197122 -0.467877 0.70683" quat="0.726878 0.250264 -0.584673 -0.259177" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0930304 0.0303499 0.001" pos="-0.0905867 -0.402475 0.658757" quat="0.0981422 0.302792 0.317339 0.893298" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.109561 0.0435183 0.001" pos="-0.0120906 -0.804109 0.786779" quat="0.0913647 0.407003 -0.059574 0.906891" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0413475 0.0157849 0.001" pos="0.00488689 -0.736368 0.810706" quat="0.856451 0.351907 -0.177228 -0.333532" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0412332 0.0171202 0.001" pos="-0.0242055 -0.394239 0.701943" quat="0.73202 0.130009 -0.2132 0.63387" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.101277 -0.34969 0.3" quat="0.944271 0 0 -0.32917" material="board"/>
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
    <body name="avocado" pos="0.00872266 -0.38969 0.544208" quat="0.989572 -0.138017 -0.0412061 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0195369 0.0195369 0.0282006" pos="0 0 -0.00417064" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0163043 0.0163043 0.0268865" pos="0 0 0.00548468" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0303712 -0.000677535 0.00162078 0.0631662" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000677535 0.00162078 0.0631662 -0.00271014 0.00648312 0.0959611" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00271014 0.00648312 0.0959611 -0.00609781 0.014587 0.128756" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.000851541 -0.0563851 0.543209" xyaxes="-0.999721 -0.0236088 0 -7.07247e-05 0.00299486 0.999996" fovy="69.4"/>
  </worldbody>
</mujoco>
