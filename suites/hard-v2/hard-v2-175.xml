<mujoco model="hard-v2-175">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.312301" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.312301 0.0332834 -0.370115 0.581636" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0332834 -0.370115 0.581636 0.120993 -0.255698 0.716641" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.120993 -0.255698 0.716641 0.127319 -0.253331 0.731875" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.120993 -0.255698 0.716641 0.124142 -0.252306 0.730109" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.0332834 -0.370115 0.581636 -0.00504685 -0.232122 0.683143" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.012" fromto="0.01 -0.5 0.312301 -0.127976 -0.516113 0.591403" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00848528" fromto="-0.127976 -0.516113 0.591403 -0.199383 -0.39494 0.774077" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="-0.199383 -0.39494 0.774077 -0.222927 -0.326416 0.828088" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.006" fromto="-0.199383 -0.39494 0.774077 -0.193608 -0.355083 0.880564" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="-0.127976 -0.516113 0.591403 -0.161541 -0.437557 0.792468" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.161541 -0.437557 0.792468 -0.240009 -0.450231 0.924903" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.161541 -0.437557 0.792468 -0.241942 -0.434906 0.930975" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="-0.161541 -0.437557 0.792468 -0.232872 -0.422306 0.926155" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.012" fromto="0.01 -0.5 0.312301 -0.0617302 -0.596521 0.567466" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="-0.0617302 -0.596521 0.567466 -0.109329 -0.70099 0.701608" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.109329 -0.70099 0.701608 -0.0991467 -0.73314 0.833316" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.109329 -0.70099 0.701608 -0.173151 -0.787777 0.761662" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.0617302 -0.596521 0.567466 -0.0525835 -0.678749 0.757144" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.0525835 -0.678749 0.757144 -0.0329525 -0.782894 0.856477" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.0525835 -0.678749 0.757144 -0.0984786 -0.751303 0.848542" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.0525835 -0.678749 0.757144 -0.090089 -0.744825 0.867785" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="-0.0617302 -0.596521 0.567466 -0.220345 -0.676303 0.682646" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.220345 -0.676303 0.682646 -0.300409 -0.686121 0.787922" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.220345 -0.676303 0.682646 -0.288794 -0.708415 0.831738" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.312301 0.0857851 -0.624366 0.596407" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.0857851 -0.624366 0.596407 0.11845 -0.778314 0.730882" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.11845 -0.778314 0.730882 0.16205 -0.829243 0.850103" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.11845 -0.778314 0.730882 0.160894 -0.8157 0.853869" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.11845 -0.778314 0.730882 0.0858609 -0.899049 0.796546" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="0.0857851 -0.624366 0.596407 0.2245 -0.724427 0.712015" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.2245 -0.724427 0.712015 0.338355 -0.786405 0.732574" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.2245 -0.724427 0.712015 0.2579 -0.781316 0.827689" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.2245 -0.724427 0.712015 0.318617 -0.799256 0.758705" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="0.0857851 -0.624366 0.596407 0.0807579 -0.675102 0.846472" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.0807579 -0.675102 0.846472 0.0832982 -0.758239 0.981712" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.0807579 -0.675102 0.846472 0.140384 -0.756267 0.973757" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.012" fromto="0.01 -0.5 0.312301 0.105734 -0.497276 0.519774" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00848528" fromto="0.105734 -0.497276 0.519774 0.238878 -0.466316 0.591446" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="0.238878 -0.466316 0.591446 0.294128 -0.422976 0.659642" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.238878 -0.466316 0.591446 0.294193 -0.480199 0.66749" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="0.238878 -0.466316 0.591446 0.355377 -0.455967 0.625699" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00848528" fromto="0.105734 -0.497276 0.519774 0.194931 -0.409668 0.591562" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="0.194931 -0.409668 0.591562 0.274712 -0.363506 0.623351" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="0.194931 -0.409668 0.591562 0.282417 -0.377434 0.656043" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="0.194931 -0.409668 0.591562 0.204073 -0.337242 0.649799" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.003" fromto="0.120993 -0.255698 0.716641 0.0613688 -0.340603 0.64165" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0842874 0.0302769 0.001" pos="0.0178894 -0.827759 0.961477" quat="0.413513 0.0153249 0.133394 -0.900543" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0502443 0.0213295 0.001" pos="0.226085 -0.83856 0.841769" quat="0.995112 -0.0220993 0.0657475 -0.0702939" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0837967 0.0334227 0.001" pos="-0.270471 -0.50767 0.85528" quat="0.39164 0.0625625 -0.0406972 -0.917087" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.080712 0.0271197 0.001" pos="-0.18623 -0.398231 0.999618" quat="0.782337 -0.423075 -0.457111 -0.00230653" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0670019 0.0287502 0.001" pos="-0.069818 -0.249862 0.721968" quat="0.121168 -0.272093 -0.231186 -0.926195" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0799395 0.0265055 0.001" pos="-0.209054 -0.504418 0.986653" quat="0.704142 -0.421177 -0.0776693 -0.566358" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0431034 0.015 0.001" pos="-0.237263 -0.697823 0.849399" quat="0.922632 0.0129395 -0.381176 0.0573442" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.115427 0.0358336 0.001" pos="0.199261 -0.707488 0.915752" quat="0.792761 0.136421 -0.203186 0.558242" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0710056 0.0295682 0.001" pos="-0.221013 -0.525189 0.855044" quat="0.485403 -0.343367 0.425827 -0.682022" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0983619 0.0323786 0.001" pos="0.0867775 -0.772287 0.925194" quat="0.1755 0.38794 0.0667489 0.902357" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.120437 0.05 0.001" pos="0.0750566 -0.717839 1.08162" quat="0.134423 0.50477 0.0161623 0.852571" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0932159 0.0360715 0.001" pos="0.168437 -0.771325 0.880077" quat="0.0178385 0.323976 -0.00754145 0.945867" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.11232 0.0498719 0.001" pos="0.207509 -0.354634 0.702458" quat="0.491839 -0.00897707 -0.560196 0.666479" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0432555 0.0171281 0.001" pos="-0.049887 -0.704122 0.748146" quat="0.978189 0.174304 -0.093604 0.0632697" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0614427 0.0268282 0.001" pos="0.136611 -0.887671 0.86247" quat="0.581069 0.0594203 -0.177805 -0.791968" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.04767 0.0208671 0.001" pos="-0.237594 -0.308774 0.770025" quat="0.544052 -0.111797 0.386003 0.736553" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0984333 0.0366593 0.001" pos="-0.0714945 -0.636838 0.8865" quat="0.677622 0.403381 0.019898 0.614586" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0426882 0.0154733 0.001" pos="0.291937 -0.734171 0.814889" quat="0.938882 0.0226376 -0.19595 0.282121" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.053582 0.0173981 0.001" pos="-0.234068 -0.383571 0.914612" quat="0.634612 -0.0263087 -0.283601 0.718433" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0969861 0.0423672 0.001" pos="0.184223 -0.806556 0.986247" quat="0.95512 -0.195849 0.0240993 -0.220925" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0950288 0.0395349 0.001" pos="-0.299068 -0.362373 0.886979" quat="0.0280124 0.165251 -0.0611479 0.983955" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0657673 0.0248366 0.001" pos="0.00650285 -0.772835 1.00203" quat="0.0813504 -0.134056 0.0765275 -0.98466" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.11525 0.036532 0.001" pos="0.30473 -0.873647 0.864715" quat="0.505188 -0.43758 -0.180497 -0.721616" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0461411 0.016753 0.001" pos="-0.253011 -0.364588 0.92726" quat="0.578824 -0.0164289 -0.0387197 0.814367" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0470106 0.0170684 0.001" pos="0.0923977 -0.710917 1.01449" quat="0.708157 0.272448 -0.334185 0.559112" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0577542 0.019769 0.001" pos="0.196704 -0.717666 0.957388" quat="0.972835 0.160283 -0.0444468 0.161017" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0484451 0.0212115 0.001" pos="-0.257558 -0.493871 0.927932" quat="0.408573 -0.395891 0.480682 -0.667296" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0461394 0.0202681 0.001" pos="0.220982 -0.824575 0.846893" quat="0.979419 0.179283 0.0432338 -0.0820229" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0478983 0.0173291 0.001" pos="-0.234206 -0.658888 0.815532" quat="0.837856 0.124753 -0.349083 0.400718" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0828472 0.0306204 0.001" pos="-0.265591 -0.281283 0.758108" quat="0.43602 -0.241145 0.17282 0.849629" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0406655 0.0174273 0.001" pos="-0.121635 -0.701965 0.871973" quat="0.2943 0.249962 -0.0217472 0.92219" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.087431 0.0357613 0.001" pos="-0.042928 -0.746754 0.947741" quat="0.33611 0.587025 -0.166814 0.717359" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.063883 0.0210508 0.001" pos="-0.0508006 -0.765064 0.755556" quat="0.670272 0.312593 -0.135429 -0.659302" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0897366 0.0388085 0.001" pos="0.111276 -0.782529 0.928905" quat="-0.0321327 0.506537 0.485413 0.711872" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.108067 0.0383016 0.001" pos="-0.129903 -0.858663 0.854203" quat="0.320978 0.0554953 -0.133048 -0.936051" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0898745 0.0341982 0.001" pos="-0.0248058 -0.668406 0.863113" quat="0.894284 -0.240201 -0.27259 0.261256" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.095893 0.0343241 0.001" pos="0.0401393 -0.188777 0.76388" quat="0.343703 0.064929 -0.288382 0.891341" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0631485 0.0263775 0.001" pos="-0.22157 -0.810788 0.708284" quat="0.297946 0.264059 0.268782 -0.877073" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.047848 0.0172034 0.001" pos="-0.226589 -0.799455 0.730712" quat="-0.036723 0.271144 -0.457244 -0.846203" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.121196 0.0392698 0.001" pos="0.0873368 -0.280125 0.638594" quat="0.280246 -0.0216829 -0.0991338 0.954549" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0850373 0.0281123 0.001" pos="-0.306991 -0.323973 0.784892" quat="0.137869 -0.124447 -0.0729624 0.979889" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0548902 0.0233523 0.001" pos="-0.156965 -0.773876 0.820677" quat="0.231286 0.119271 0.263489 -0.9289" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0898232 0.0390713 0.001" pos="0.18539 -0.813967 0.90304" quat="0.872037 -0.13904 0.286679 -0.37153" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0419276 0.0169048 0.001" pos="-0.265835 -0.418455 0.867698" quat="0.176532 -0.0993446 0.175027 0.9635" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0447342 0.0164515 0.001" pos="-0.178238 -0.28724 0.834112" quat="0.886697 -0.296372 -0.162337 0.315561" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0559152 0.0188275 0.001" pos="-0.292748 -0.758147 0.762673" quat="0.495999 -0.171694 0.38163 -0.760832" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0621215 0.0212691 0.001" pos="0.385959 -0.760558 0.779742" quat="0.913509 0.166999 -0.307428 0.207606" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0919255 0.0332712 0.001" pos="0.219598 -0.793704 0.919068" quat="0.838071 0.455922 0.0423873 -0.296606" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.109246 0.0426167 0.001" pos="-0.193971 -0.514067 0.998626" quat="0.740684 -0.318863 -0.16514 -0.567841" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.102362 0.0393663 0.001" pos="0.361211 -0.805153 0.787254" quat="0.889906 0.423316 -0.00777982 -0.169735" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0540077 0.0166406 0.001" pos="0.0780609 -0.709806 1.02609" quat="0.646944 0.211794 -0.408205 0.608256" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.110312 0.0439691 0.001" pos="-0.00335728 -0.758906 0.916399" quat="0.780208 -0.477229 -0.276382 -0.295196" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0964669 0.0357589 0.001" pos="-0.311895 -0.496538 0.913385" quat="0.344672 0.0654275 -0.131875 -0.927108" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0563143 0.0208942 0.001" pos="-0.220067 -0.495374 0.953627" quat="0.527934 -0.568398 0.181546 -0.60436" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0988074 0.0346829 0.001" pos="-0.179556 -0.81213 0.849031" quat="0.381575 0.0336285 -0.259077 -0.88665" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.071411 0.0226637 0.001" pos="0.29769 -0.878466 0.786177" quat="0.605591 -0.110315 -0.120623 -0.778807" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.112281 0.0343396 0.001" pos="0.0817169 -0.908833 0.871569" quat="0.450177 -0.0929546 -0.116399 -0.880427" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0820207 0.0349083 0.001" pos="0.306235 -0.874212 0.70759" quat="0.580384 0.417203 -0.106815 -0.691148" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0893929 0.0364079 0.001" pos="-0.00572431 -0.244031 0.786852" quat="0.665161 -0.233058 -0.63836 -0.30942" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0893358 0.0373784 0.001" pos="0.0847036 -0.263085 0.708356" quat="0.85657 -0.343133 -0.385408 0.00295433" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0725885 0.0267165 0.001" pos="0.36297 -0.834477 0.80153" quat="0.594612 -0.535682 -0.135917 -0.583959" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0690891 0.0261172 0.001" pos="-0.27163 -0.430297 0.820167" quat="0.0658347 -0.127713 0.206172 0.967909" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0840264 0.0359164 0.001" pos="-0.165671 -0.66265 0.836936" quat="0.358763 0.229043 -0.0914602 0.900257" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0674073 0.0251345 0.001" pos="0.316354 -0.434308 0.613019" quat="0.836739 -0.450284 0.243276 -0.194751" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0854569 0.0353866 0.001" pos="-0.120523 -0.671428 0.890155" quat="0.44805 0.321643 -0.281068 0.785365" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.103606 0.0424767 0.001" pos="-0.142014 -0.802332 0.863572" quat="0.167615 -0.183706 0.206529 -0.94631" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.121666 0.0473634 0.001" pos="-0.418758 -0.630153 0.748698" quat="0.130538 -0.223544 -0.403534 0.877581" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0759872 0.027321 0.001" pos="-0.244982 -0.280004 0.878957" quat="0.463859 0.0502022 0.113966 0.877113" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.08715 0.0297368 0.001" pos="-0.27291 -0.586695 0.762677" quat="0.6352 0.0590811 -0.207709 0.741544" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0720622 0.0258565 0.001" pos="0.197287 -0.71635 0.901047" quat="0.986832 -0.152378 0.0539472 0.00578167" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.120265 0.0386397 0.001" pos="-0.0134279 -0.838491 0.733316" quat="0.778083 -0.0791932 0.378526 -0.495008" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0726755 0.0261142 0.001" pos="-0.163474 -0.285823 0.839066" quat="0.81076 0.155839 0.172917 0.537105" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0955579 0.0407704 0.001" pos="-0.0624798 -0.724353 0.931625" quat="0.425445 0.459886 -0.362823 0.689827" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0737475 0.0244437 0.001" pos="0.309971 -0.434491 0.616845" quat="0.95608 0.0247735 -0.0591124 -0.286014" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.101854 0.0452674 0.001" pos="0.163419 -0.838661 0.862931" quat="0.299948 -0.094803 -0.250595 -0.915557" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0874015 0.0375754 0.001" pos="0.0504461 -0.223054 0.791775" quat="0.251598 0.252068 -0.295185 0.886581" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0884326 0.0390792 0.001" pos="0.378498 -0.748438 0.812238" quat="0.888527 0.26059 -0.244849 0.287509" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.112263 0.043333 0.001" pos="0.156492 -0.694185 1.05971" quat="0.887011 0.0362631 -0.366155 0.278975" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.12168 0.05 0.001" pos="0.231493 -0.568982 0.745631" quat="0.433441 -0.318512 -0.104023 -0.836575" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0737332 0.025502 0.001" pos="0.155067 -0.277622 0.611278" quat="0.45385 -0.152449 0.110395 0.870972" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0876184 0.0282261 0.001" pos="-0.135973 -0.782061 0.754911" quat="0.376876 0.246167 0.0214527 -0.892696" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.121917 0.0382882 0.001" pos="-0.0748917 -0.294146 0.762211" quat="0.044789 -0.450285 0.0936161 -0.886833" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0898252 0.0301663 0.001" pos="0.179599 -0.876405 0.815293" quat="0.850327 -0.367249 -0.171532 -0.335631" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.109954 0.0353095 0.001" pos="-0.0824836 -0.298252 0.886499" quat="0.945966 -0.223179 -0.0775073 0.22211" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0880903 0.0308437 0.001" pos="-0.247612 -0.797061 0.795337" quat="0.711658 -0.270654 0.122816 -0.636557" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.111901 0.0493678 0.001" pos="-0.404605 -0.74985 0.802133" quat="0.186412 0.079279 0.185746 -0.961491" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.11455 0.0482937 0.001" pos="0.264678 -0.779712 0.945746" quat="0.884415 -0.444436 0.13864 -0.0326453" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0645052 0.0218825 0.001" pos="-0.205237 -0.495773 0.925488" quat="0.715888 -0.166964 -0.191781 -0.650267" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0620138 0.019096 0.001" pos="0.341117 -0.784929 0.824681" quat="0.815682 -0.187492 -0.543527 -0.0639376" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0661363 0.0249095 0.001" pos="-0.0457142 -0.810841 0.864487" quat="0.908346 -0.0081607 -0.104536 -0.404862" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0518792 0.0220067 0.001" pos="-0.241043 -0.483709 0.951369" quat="0.587841 -0.305545 0.0671046 -0.746044" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0640593 0.0239472 0.001" pos="-0.0574254 -0.713124 0.932426" quat="0.784557 0.30174 -0.368312 0.397203" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.118308 0.0391094 0.001" pos="-0.162508 -0.742538 0.843403" quat="0.86573 0.326999 -0.372258 -0.0707636" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0796895 0.0281243 0.001" pos="-0.246433 -0.344124 0.934071" quat="0.634124 -0.138916 -0.32547 0.687502" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0995374 0.0393438 0.001" pos="0.304121 -0.473892 0.68917" quat="0.80136 -0.295096 -0.117522 -0.506882" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0938315 0.0328974 0.001" pos="-0.161813 -0.239571 0.80427" quat="0.883566 0.00930156 0.128587 0.450211" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0734991 0.0230962 0.001" pos="-0.24113 -0.338672 0.912041" quat="0.607602 -0.14351 -0.240389 0.743262" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0434322 0.0190489 0.001" pos="0.177385 -0.865527 0.803875" quat="0.66727 -0.533615 0.425997 -0.297546" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.116061 0.0354381 0.001" pos="0.42265 -0.564417 0.655533" quat="0.844844 0.207083 -0.240321 -0.430814" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0779834 0.0295468 0.001" pos="0.196622 -0.828736 0.751746" quat="0.510743 -0.158772 0.265218 -0.802242" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0518913 0.0229411 0.001" pos="0.123672 -0.810078 0.969177" quat="0.885397 -0.133638 0.168051 -0.412275" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.109815 0.0419207 0.001" pos="-0.00280278 -0.844878 0.962629" quat="0.378712 0.109436 -0.10596 -0.912893" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0588577 0.0205725 0.001" pos="0.307751 -0.871477 0.747702" quat="0.652962 0.00895209 0.103792 -0.750191" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0738739 0.0316517 0.001" pos="-0.211987 -0.724441 0.862645" quat="0.913709 0.175316 -0.361055 -0.0635515" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0789467 0.0320294 0.001" pos="-0.341196 -0.754087 0.744108" quat="0.404477 -0.144798 0.520844 -0.737668" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0456588 0.0152751 0.001" pos="-0.0130648 -0.240743 0.742648" quat="0.343569 -0.562023 -0.296321 -0.691581" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0613731 0.0235564 0.001" pos="0.0415421 -0.798707 0.862255" quat="0.847944 0.518355 -0.0868032 -0.0690212" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0774825 0.0269435 0.001" pos="-0.330801 -0.601346 0.808958" quat="0.576852 0.0541228 -0.121544 0.80594" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.116533 0.0364174 0.001" pos="-0.350599 -0.80749 0.785434" quat="0.496548 0.247525 -0.358795 -0.750625" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0484935 0.0180448 0.001" pos="0.303861 -0.834126 0.804505" quat="0.588536 -0.291603 -0.313062 -0.685992" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0470153 0.015 0.001" pos="0.090609 -0.779585 0.920351" quat="0.534689 -0.0994047 0.171186 -0.821536" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0738477 0.027655 0.001" pos="0.239568 -0.852491 0.837134" quat="0.913401 0.333897 0.00840705 -0.232681" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0814376 0.0248839 0.001" pos="0.241667 -0.850936 0.758452" quat="0.689815 -0.127502 0.260138 -0.663496" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0458453 0.015 0.001" pos="-0.28318 -0.706223 0.689325" quat="0.231536 0.0813524 0.146666 -0.95826" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.113791 0.039936 0.001" pos="0.355401 -0.891233 0.659722" quat="0.665168 0.351754 0.0794366 -0.653843" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0847464 0.0329435 0.001" pos="-0.190544 -0.781386 0.859672" quat="0.268183 0.583861 -0.273853 0.715674" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.108278 0.0399217 0.001" pos="-0.135103 -0.628108 0.877617" quat="0.589292 0.111875 -0.286298 0.747163" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0562627 0.0235269 0.001" pos="0.125118 -0.79126 0.892882" quat="0.303401 0.420511 -0.05948 0.852983" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0579171 0.0234383 0.001" pos="-0.278867 -0.489083 0.877043" quat="0.24584 0.215158 -0.315433 -0.890939" material="leaf"/>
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
    <body name="avocado" pos="0.0457187 -0.333212 0.55478" quat="0.999586 0.0230278 0.017252 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0190081 0.0190081 0.0235849" pos="0 0 -0.00967054" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0119095 0.0119095 0.020538" pos="0 0 0.0127174" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0312554 0.00140431 -0.000374671 0.0500392" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00140431 -0.000374671 0.0500392 0.00561726 -0.00149869 0.0688229" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00561726 -0.00149869 0.0688229 0.0126388 -0.00337204 0.0876066" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.00415952 0.0141582 0.557456" xyaxes="-0.994906 -0.100806 0 0.00109404 -0.0107976 0.999941" fovy="69.4"/>
  </worldbody>
</mujoco>
