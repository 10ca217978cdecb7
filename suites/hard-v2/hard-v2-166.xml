<mujoco model="hard-v2-166">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.37285" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.37285 0.00245912 -0.442102 0.533545" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.00245912 -0.442102 0.533545 0.0688935 -0.379229 0.630323" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.0688935 -0.379229 0.630323 0.110815 -0.374196 0.702381" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.0688935 -0.379229 0.630323 0.106608 -0.355898 0.699661" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.0688935 -0.379229 0.630323 0.101171 -0.309554 0.664837" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.00245912 -0.442102 0.533545 -0.0497952 -0.364765 0.603982" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0497952 -0.364765 0.603982 -0.0769325 -0.298727 0.621553" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.0497952 -0.364765 0.603982 -0.0758249 -0.326524 0.667732" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.0497952 -0.364765 0.603982 -0.05537 -0.296636 0.652701" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.37285 -0.146877 -0.526333 0.598352" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00848528" fromto="-0.146877 -0.526333 0.598352 -0.217022 -0.603207 0.741199" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.006" fromto="-0.217022 -0.603207 0.741199 -0.240905 -0.664096 0.854684" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.006" fromto="-0.217022 -0.603207 0.741199 -0.234461 -0.647472 0.837212" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="-0.146877 -0.526333 0.598352 -0.219865 -0.590122 0.756119" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="-0.219865 -0.590122 0.756119 -0.253532 -0.680539 0.853816" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="-0.219865 -0.590122 0.756119 -0.2152 -0.617076 0.8692" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.37285 -0.0291474 -0.599515 0.538321" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.0291474 -0.599515 0.538321 -0.0349525 -0.67063 0.645684" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.0349525 -0.67063 0.645684 -0.0345347 -0.737085 0.71932" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.0349525 -0.67063 0.645684 -0.0743058 -0.727808 0.699823" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.0291474 -0.599515 0.538321 -0.0491021 -0.570131 0.662141" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.0491021 -0.570131 0.662141 -0.103344 -0.545377 0.718388" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.0491021 -0.570131 0.662141 -0.104745 -0.546075 0.721759" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.0491021 -0.570131 0.662141 -0.0515436 -0.509186 0.729928" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="-0.0291474 -0.599515 0.538321 -0.0923556 -0.576637 0.653213" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.0923556 -0.576637 0.653213 -0.105138 -0.537201 0.723086" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.0923556 -0.576637 0.653213 -0.111036 -0.522321 0.736364" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.0923556 -0.576637 0.653213 -0.165522 -0.549343 0.716935" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.37285 0.0698927 -0.57841 0.538682" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="0.0698927 -0.57841 0.538682 0.0565318 -0.602873 0.670831" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.0565318 -0.602873 0.670831 0.0510761 -0.578926 0.756546" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.0565318 -0.602873 0.670831 0.0293605 -0.567082 0.759224" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.0565318 -0.602873 0.670831 0.0708018 -0.638214 0.755813" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="0.0698927 -0.57841 0.538682 0.0865539 -0.550896 0.678677" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.0865539 -0.550896 0.678677 0.0488265 -0.53379 0.785392" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.0865539 -0.550896 0.678677 0.0643062 -0.496863 0.768055" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="0.0865539 -0.550896 0.678677 0.109185 -0.495179 0.754346" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="0.0698927 -0.57841 0.538682 0.0548644 -0.567222 0.657135" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="0.0548644 -0.567222 0.657135 0.022143 -0.532998 0.724972" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.0548644 -0.567222 0.657135 0.0650843 -0.574068 0.732079" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.012" fromto="0.01 -0.5 0.37285 0.116058 -0.536075 0.665173" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.0069282" fromto="0.116058 -0.536075 0.665173 0.0903768 -0.537137 0.881018" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="0.0903768 -0.537137 0.881018 0.128211 -0.551265 0.986794" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="0.0903768 -0.537137 0.881018 0.115145 -0.546679 0.986847" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.0069282" fromto="0.116058 -0.536075 0.665173 0.230252 -0.460989 0.812392" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="0.230252 -0.460989 0.812392 0.329667 -0.441177 0.871146" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00489898" fromto="0.230252 -0.460989 0.812392 0.255862 -0.410709 0.870804" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.0069282" fromto="0.116058 -0.536075 0.665173 0.108264 -0.540025 0.909965" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.00489898" fromto="0.108264 -0.540025 0.909965 0.0866671 -0.549182 0.990279" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.00489898" fromto="0.108264 -0.540025 0.909965 0.132136 -0.567416 0.990831" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.003" fromto="-0.0515436 -0.509186 0.729928 -0.0487663 -0.393696 0.660222" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0868155 0.0379961 0.001" pos="-0.312251 -0.730987 0.793746" quat="0.376448 0.204885 0.0782791 -0.900101" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0578219 0.0238458 0.001" pos="0.115415 -0.596349 0.785871" quat="0.965094 0.101727 -0.219266 -0.100839" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0764473 0.029726 0.001" pos="-0.195015 -0.743035 0.849662" quat="0.801749 -0.328799 0.218306 -0.448811" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0490151 0.0162777 0.001" pos="-0.2829 -0.673858 0.795444" quat="0.2575 0.164181 -0.242959 -0.920711" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0556413 0.0199813 0.001" pos="-0.171023 -0.667148 0.858484" quat="0.959485 -0.156488 -0.150029 -0.179974" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0898338 0.0384443 0.001" pos="0.0134802 -0.813341 0.671368" quat="0.810962 -0.267591 0.352163 -0.383037" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0923928 0.0282233 0.001" pos="-0.0346749 -0.476159 0.758587" quat="0.297369 -0.030514 0.114393 0.947394" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.106043 0.0476151 0.001" pos="-0.163674 -0.760722 0.865969" quat="0.932631 0.0371469 -0.0678634 -0.352439" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0598902 0.0183576 0.001" pos="0.121241 -0.453769 0.759922" quat="0.923504 0.0448071 -0.0326551 0.37956" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0941644 0.0404522 0.001" pos="-0.0333938 -0.468056 0.688448" quat="0.890568 -0.0955488 -0.031281 0.443599" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0610619 0.023896 0.001" pos="0.0555817 -0.495695 0.760595" quat="0.808642 0.135886 0.0839981 0.566195" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.106796 0.0384014 0.001" pos="-0.219538 -0.624457 0.944799" quat="0.682984 0.375523 -0.435467 0.450426" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.116711 0.043501 0.001" pos="-0.00354219 -0.585321 0.825451" quat="0.355293 -0.308612 -0.0876174 -0.87798" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.121436 0.05 0.001" pos="0.229388 -0.324598 0.653868" quat="0.980749 -0.0298641 0.143164 0.129395" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0694177 0.0282704 0.001" pos="-0.329868 -0.69575 0.829974" quat="0.167523 0.0147437 0.425403 -0.889242" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0751585 0.025905 0.001" pos="-0.1822 -0.494556 0.708024" quat="0.212866 -0.156177 -0.343887 0.901132" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.104163 0.0408027 0.001" pos="0.0195734 -0.490889 0.832776" quat="0.120142 0.331004 -0.270801 0.895918" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0408275 0.0171787 0.001" pos="-0.0813532 -0.541913 0.778991" quat="0.854589 -0.184527 -0.392843 -0.285135" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0979648 0.0353195 0.001" pos="-0.362802 -0.705423 0.840811" quat="0.105859 0.0680222 -0.10443 -0.98654" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0992515 0.0338387 0.001" pos="-0.02174 -0.739256 0.79634" quat="0.644823 -0.544933 -0.346141 -0.409191" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0478553 0.0158338 0.001" pos="0.125306 -0.564177 0.728229" quat="0.96179 -0.257577 -0.0763536 0.0527601" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.075115 0.0273031 0.001" pos="0.315469 -0.510741 0.793118" quat="0.902744 0.218842 0.104318 -0.355358" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0492697 0.0172947 0.001" pos="-0.276172 -0.732083 0.822811" quat="0.535463 0.192739 0.160168 -0.806522" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0659814 0.0219866 0.001" pos="-0.0825202 -0.276032 0.692847" quat="0.437579 0.500338 -0.227195 0.711737" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.117825 0.0393384 0.001" pos="-0.306896 -0.755447 0.810063" quat="0.380744 0.286989 -0.341957 -0.809776" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.121792 0.0452691 0.001" pos="0.114115 -0.467085 0.746433" quat="0.832708 -0.284283 -0.2256 0.418193" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0594907 0.0201145 0.001" pos="0.159632 -0.586744 0.925398" quat="0.797337 -0.509455 0.173651 -0.273046" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0831002 0.0350301 0.001" pos="-0.200877 -0.547804 0.752679" quat="0.0668388 -0.157162 0.174779 -0.969683" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0645774 0.0228709 0.001" pos="0.0244687 -0.587131 0.963729" quat="0.264371 0.0233696 0.000596644 -0.964138" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0731255 0.0292321 0.001" pos="0.216065 -0.559861 0.976038" quat="0.999073 -0.0398125 0.00354842 0.0160083" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.102845 0.0350687 0.001" pos="0.0379062 -0.230263 0.618138" quat="0.455185 -0.243613 -0.101938 0.850334" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.107509 0.043277 0.001" pos="-0.3544 -0.649728 0.823538" quat="0.0113034 -0.0459876 0.416899 -0.907719" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0878668 0.0272612 0.001" pos="-0.193839 -0.571384 0.762397" quat="0.188309 -0.182751 -0.0815811 -0.961502" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0515746 0.0218947 0.001" pos="0.107999 -0.437437 0.707835" quat="0.745351 -0.0147795 -0.219863 -0.6292" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.116995 0.05 0.001" pos="-0.226696 -0.788506 0.79014" quat="0.714022 0.274623 0.0235803 -0.643583" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.096621 0.0372348 0.001" pos="-0.00993907 -0.490561 0.738221" quat="0.470843 0.0222814 0.0659281 0.879468" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0704363 0.0212912 0.001" pos="-0.201205 -0.741265 0.834367" quat="0.874374 -0.153628 0.146747 -0.436272" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0602886 0.0231895 0.001" pos="0.125854 -0.591598 0.76096" quat="0.943552 0.0418874 -0.191199 0.267205" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0858604 0.0264596 0.001" pos="-0.264257 -0.758433 0.827704" quat="0.619774 0.0108229 0.202559 -0.758111" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0548116 0.018764 0.001" pos="-0.144319 -0.317408 0.657777" quat="0.0765871 -0.0597397 0.165343 0.981441" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0636002 0.0209933 0.001" pos="-0.0878079 -0.449299 0.718867" quat="0.804461 0.0246254 0.155889 0.572656" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.121732 0.0400328 0.001" pos="-0.0911918 -0.620229 0.831257" quat="0.683499 -0.24245 -0.43293 -0.535367" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.120632 0.05 0.001" pos="0.0910966 -0.367313 0.738137" quat="0.770007 -0.0764934 0.0808226 0.628257" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0561449 0.0219899 0.001" pos="-0.207652 -0.703672 0.795609" quat="0.849697 0.00589715 0.13493 -0.509681" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0914159 0.0340319 0.001" pos="-0.184641 -0.554656 0.658344" quat="-0.00564006 0.224059 -0.0609242 -0.972653" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.103651 0.0365451 0.001" pos="-0.182873 -0.676924 0.949064" quat="0.885569 0.11632 -0.443335 0.0754373" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.119474 0.0449577 0.001" pos="0.195963 -0.458769 0.652353" quat="0.878474 -0.346493 0.174617 -0.27881" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0894414 0.0371694 0.001" pos="-0.311395 -0.5816 0.860274" quat="0.136368 0.173522 -0.0916591 0.971027" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0942877 0.0368227 0.001" pos="-0.135273 -0.715999 0.725319" quat="0.0506405 -0.193573 0.00129019 -0.979777" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0660122 0.02459 0.001" pos="-0.139641 -0.594638 0.811252" quat="0.984805 0.126523 -0.111843 0.0405252" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0641616 0.0196118 0.001" pos="-0.00992237 -0.800405 0.681732" quat="0.791625 -0.170187 0.360146 -0.463316" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.047029 0.0165906 0.001" pos="-0.00744924 -0.521126 0.742214" quat="0.441819 -0.02132 0.212124 0.871404" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.121263 0.05 0.001" pos="0.121946 -0.418762 0.978925" quat="0.74847 -0.0430708 -0.312731 0.583213" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0664179 0.029278 0.001" pos="-0.323337 -0.710477 0.828289" quat="0.252539 0.0110698 0.499187 -0.828803" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0661989 0.0277194 0.001" pos="-0.168805 -0.516431 0.681624" quat="0.166728 -0.278815 -0.0918154 0.941294" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0950413 0.0350033 0.001" pos="0.0247893 -0.496585 1.00997" quat="0.172083 0.305681 0.185536 0.91789" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0680511 0.0220761 0.001" pos="-0.238357 -0.5383 0.869525" quat="0.602949 0.0839564 -0.3037 0.732919" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.105451 0.0401031 0.001" pos="-0.124818 -0.649925 0.876401" quat="0.755507 0.610352 -0.208367 0.115168" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0549 0.0211765 0.001" pos="-0.0557488 -0.498368 0.690452" quat="0.789515 0.447092 0.213679 0.3621" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0701742 0.0267181 0.001" pos="-0.21237 -0.692374 0.828277" quat="0.725511 -0.0124191 0.0117159 -0.687998" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0965507 0.0414381 0.001" pos="-0.100207 -0.430035 0.674549" quat="0.442411 -0.289977 -0.119139 0.840233" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0490672 0.015 0.001" pos="0.126937 -0.614589 0.996439" quat="0.697266 -0.0622623 -0.04431 -0.712728" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.088945 0.0348934 0.001" pos="0.0115375 -0.522846 0.764455" quat="0.173742 0.276388 -0.353156 0.876758" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0826052 0.0302323 0.001" pos="-0.240998 -0.743017 0.818366" quat="0.682649 -0.0224215 0.164789 -0.711571" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0428898 0.015 0.001" pos="-0.2714 -0.628584 0.888746" quat="0.316713 0.369198 0.0847878 0.869596" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0571428 0.0197993 0.001" pos="-0.16775 -0.483285 0.717374" quat="0.315985 -0.0570684 0.195194 0.926713" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0873813 0.0345238 0.001" pos="-0.186713 -0.631573 0.648501" quat="0.317733 0.00484395 0.227765 -0.920405" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.102489 0.0421006 0.001" pos="0.01666 -0.639443 0.825472" quat="0.358008 -0.484705 0.432023 -0.671005" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.077092 0.0336022 0.001" pos="0.13646 -0.461285 1.01395" quat="0.745878 0.243709 0.00527482 0.619875" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.114392 0.0405989 0.001" pos="0.184461 -0.591022 0.795773" quat="0.963449 -0.104747 -0.178738 0.169844" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.102616 0.0352915 0.001" pos="0.167458 -0.555993 0.836441" quat="0.716001 0.484838 -0.501819 -0.0212655" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0529544 0.0204095 0.001" pos="-0.0981796 -0.655518 0.682846" quat="0.100774 0.269122 0.335261 0.897228" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.124424 0.05 0.001" pos="-0.243167 -0.520587 0.714642" quat="0.0665295 -0.0222157 -0.531718 0.844012" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0437355 0.015 0.001" pos="0.114357 -0.271332 0.622233" quat="0.624333 -0.471659 0.119178 0.611181" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.059988 0.0199772 0.001" pos="0.0491416 -0.599675 0.942254" quat="0.402658 0.063597 -0.119926 -0.905229" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.120306 0.0388973 0.001" pos="0.182433 -0.638114 0.734552" quat="0.961271 -0.115877 -0.0085868 -0.249912" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0795831 0.0261523 0.001" pos="0.0667149 -0.622502 1.014" quat="0.463904 -0.17811 -0.0034132 -0.867789" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.11688 0.0378795 0.001" pos="-0.0991053 -0.594774 0.770273" quat="0.104397 -0.0452423 0.02912 -0.993079" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0452656 0.0203579 0.001" pos="0.368466 -0.486938 0.86544" quat="0.902445 0.086544 0.0119979 -0.421852" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0978352 0.0396731 0.001" pos="-0.016061 -0.560008 0.783524" quat="0.893834 -0.298232 -0.280405 -0.18301" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0928318 0.0293259 0.001" pos="0.182034 -0.405672 0.944322" quat="0.0987213 0.403007 -0.0931499 0.905076" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0634074 0.0276434 0.001" pos="-0.189658 -0.710203 0.888281" quat="0.949585 0.0749226 -0.245637 -0.179827" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0614731 0.025255 0.001" pos="-0.17926 -0.656651 0.898765" quat="0.94678 -0.0736869 -0.312429 0.0237856" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.120487 0.0455066 0.001" pos="0.0122528 -0.427147 0.660519" quat="0.374731 -0.328143 -0.295848 0.815091" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0901287 0.0386222 0.001" pos="-0.255747 -0.589451 0.68104" quat="0.242794 0.105646 0.301867 -0.915842" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0561149 0.024126 0.001" pos="-0.0767102 -0.305898 0.719115" quat="-0.119824 -0.578672 0.255366 -0.765225" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0595397 0.0238323 0.001" pos="0.0199628 -0.519167 0.987421" quat="0.196536 0.0468804 0.107698 0.973436" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0579792 0.0202012 0.001" pos="-0.0551326 -0.788947 0.676463" quat="0.285461 0.527137 -0.468272 -0.649123" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.123944 0.05 0.001" pos="-0.226808 -0.574466 0.959913" quat="0.618316 0.410383 -0.184802 0.644298" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0713122 0.0217751 0.001" pos="-0.0381359 -0.478887 0.695169" quat="0.360275 -0.14495 0.111157 0.914787" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.057395 0.0198965 0.001" pos="-0.0668781 -0.757988 0.633237" quat="0.537494 0.347491 -0.00368513 -0.768334" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.102099 0.0337544 0.001" pos="0.0769658 -0.246515 0.697397" quat="0.63546 -0.065451 -0.162526 0.751992" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.108127 0.0453169 0.001" pos="-0.10081 -0.583376 0.864193" quat="0.91346 0.369489 -0.0891785 0.145316" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.106775 0.0382485 0.001" pos="0.130367 -0.489111 0.719824" quat="0.755851 0.212441 -0.325141 -0.527107" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0736621 0.022325 0.001" pos="0.198711 -0.565556 0.974148" quat="0.992933 -0.0351039 0.00775192 -0.113104" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0687604 0.0267495 0.001" pos="0.0215954 -0.303851 0.656482" quat="0.960221 0.14412 -0.146612 0.18897" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.115224 0.0398646 0.001" pos="-0.247967 -0.647756 0.736277" quat="0.422062 -0.0472101 -0.0814606 -0.901665" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0745678 0.0279638 0.001" pos="-0.267175 -0.581432 0.884441" quat="0.338592 0.442651 0.172658 0.81216" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0845324 0.0280559 0.001" pos="0.0239168 -0.448679 0.68709" quat="0.483928 -0.0151312 0.294288 0.824002" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0450302 0.0194111 0.001" pos="0.11323 -0.677842 0.744018" quat="0.911932 0.162828 0.00952248 -0.376531" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0689932 0.0274213 0.001" pos="-0.198427 -0.734337 0.844749" quat="0.76852 0.395054 -0.198899 -0.462329" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.045754 0.0181484 0.001" pos="0.0812065 -0.582444 1.02035" quat="0.186338 -0.214779 -0.231348 -0.93039" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0685139 0.0214421 0.001" pos="-0.0225439 -0.491788 0.774591" quat="0.208908 -0.170473 -0.403833 0.874194" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0867422 0.0369332 0.001" pos="0.151644 -0.492163 1.04393" quat="0.887829 -0.176302 -0.345994 0.246914" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0899463 0.0355672 0.001" pos="-0.160695 -0.288528 0.6256" quat="0.219577 -0.154783 -0.0264759 0.962875" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0662217 0.0230512 0.001" pos="0.145627 -0.430029 0.722342" quat="0.82354 0.214763 0.342913 0.397579" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.101577 0.0330427 0.001" pos="0.0557547 -0.627081 1.03771" quat="0.284338 -0.329218 0.237628 -0.868505" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.11061 0.0398597 0.001" pos="-0.013995 -0.209166 0.565648" quat="0.775589 0.372291 0.418181 0.291523" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0574063 0.0200258 0.001" pos="-0.145502 -0.608965 0.879801" quat="0.974823 0.181538 -0.111025 0.0666088" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0654953 0.0286449 0.001" pos="-0.0427127 -0.549599 0.794151" quat="0.676263 -0.309041 -0.444239 -0.499814" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0467387 0.0161381 0.001" pos="0.100807 -0.574593 0.777012" quat="0.825 0.32927 -0.432155 -0.155558" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0894662 0.028272 0.001" pos="-0.000626604 -0.619572 0.765873" quat="0.471376 -0.337703 -0.0750327 -0.811253" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0539362 0.02057 0.001" pos="-0.058996 -0.531412 0.762141" quat="0.815043 0.208794 -0.442943 0.309697" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.123968 0.0463784 0.001" pos="-0.183729 -0.298856 0.592085" quat="0.156377 -0.171911 -0.208526 0.950005" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0517816 0.0162636 0.001" pos="0.379216 -0.476849 0.844085" quat="0.870697 -0.335947 0.305555 -0.188845" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0897201 0.0285249 0.001" pos="-0.19867 -0.643134 0.923069" quat="0.841074 -0.129598 -0.525053 0.0109079" material="leaf"/>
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
    <body name="avocado" pos="-0.0204203 -0.356283 0.551917" quat="0.984997 0.0965236 -0.14305 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0208741 0.0208741 0.0263786" pos="0 0 -0.00930219" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0138853 0.0138853 0.0234478" pos="0 0 0.012233" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0336808 0.000485403 -0.0017043 0.0614394" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000485403 -0.0017043 0.0614394 0.00194161 -0.00681721 0.089198" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00194161 -0.00681721 0.089198 0.00436862 -0.0153387 0.116957" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0579847 0.00961287 0.501359" xyaxes="-0.994702 -0.102803 0 -0.0142511 0.137892 0.990345" fovy="69.4"/>
  </worldbody>
</mujoco>
