<mujoco model="hard-v2-098">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.264748" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.264748 -0.00988482 -0.571414 0.40907" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.00988482 -0.571414 0.40907 0.0398892 -0.638688 0.506957" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.0398892 -0.638688 0.506957 0.0789678 -0.713557 0.538534" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.0398892 -0.638688 0.506957 0.0633141 -0.698317 0.552589" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.00988482 -0.571414 0.40907 -0.0126043 -0.53273 0.505943" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="-0.0126043 -0.53273 0.505943 -0.041954 -0.506681 0.561692" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.0126043 -0.53273 0.505943 -0.0105848 -0.484122 0.553594" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.0126043 -0.53273 0.505943 -0.0237665 -0.527627 0.570065" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.00988482 -0.571414 0.40907 -0.10288 -0.599724 0.445378" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.10288 -0.599724 0.445378 -0.168192 -0.643947 0.444267" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.10288 -0.599724 0.445378 -0.172532 -0.638129 0.438603" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.10288 -0.599724 0.445378 -0.146443 -0.60212 0.49797" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.264748 0.0776504 -0.584364 0.40794" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="0.0776504 -0.584364 0.40794 0.138044 -0.586597 0.506503" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.138044 -0.586597 0.506503 0.199236 -0.568218 0.546435" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.138044 -0.586597 0.506503 0.161075 -0.603085 0.573789" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.138044 -0.586597 0.506503 0.156835 -0.605922 0.589362" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="0.0776504 -0.584364 0.40794 0.101229 -0.64448 0.513966" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.101229 -0.64448 0.513966 0.107787 -0.656789 0.60405" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.101229 -0.64448 0.513966 0.0877879 -0.67651 0.598926" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.101229 -0.64448 0.513966 0.145434 -0.696847 0.561948" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.264748 0.0794648 -0.470534 0.427065" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="0.0794648 -0.470534 0.427065 0.17969 -0.421839 0.49176" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.17969 -0.421839 0.49176 0.272723 -0.393378 0.494914" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.17969 -0.421839 0.49176 0.270988 -0.403132 0.519941" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.17969 -0.421839 0.49176 0.222415 -0.34818 0.530133" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00848528" fromto="0.0794648 -0.470534 0.427065 0.097732 -0.386637 0.507232" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.097732 -0.386637 0.507232 0.156645 -0.330027 0.551044" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.097732 -0.386637 0.507232 0.0834763 -0.346889 0.572064" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.097732 -0.386637 0.507232 0.141623 -0.340496 0.567341" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.012" fromto="0.01 -0.5 0.264748 0.0174203 -0.445956 0.434498" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="0.0174203 -0.445956 0.434498 0.0398208 -0.352814 0.496293" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.0398208 -0.352814 0.496293 0.0687043 -0.306665 0.548737" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.0398208 -0.352814 0.496293 0.0550047 -0.269462 0.505119" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="0.0174203 -0.445956 0.434498 -0.00234502 -0.330521 0.50734" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="-0.00234502 -0.330521 0.50734 -0.043601 -0.257695 0.568615" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="-0.00234502 -0.330521 0.50734 -0.0415618 -0.253441 0.53688" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="0.0174203 -0.445956 0.434498 0.0694359 -0.41191 0.536862" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="0.0694359 -0.41191 0.536862 0.0812572 -0.363245 0.589442" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="0.0694359 -0.41191 0.536862 0.082019 -0.350506 0.587524" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="0.0694359 -0.41191 0.536862 0.0820524 -0.403243 0.61462" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.012" fromto="0.01 -0.5 0.264748 -0.070015 -0.530724 0.471062" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00848528" fromto="-0.070015 -0.530724 0.471062 -0.119549 -0.469502 0.598884" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="-0.119549 -0.469502 0.598884 -0.132478 -0.464996 0.693258" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="-0.119549 -0.469502 0.598884 -0.119731 -0.43758 0.709149" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="-0.119549 -0.469502 0.598884 -0.18795 -0.407461 0.669898" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00848528" fromto="-0.070015 -0.530724 0.471062 -0.179677 -0.599767 0.564827" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.00489898" fromto="-0.179677 -0.599767 0.564827 -0.226382 -0.673211 0.632712" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.00489898" fromto="-0.179677 -0.599767 0.564827 -0.259679 -0.687928 0.608316" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.00489898" fromto="-0.179677 -0.599767 0.564827 -0.243699 -0.663517 0.613156" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.003" fromto="-0.119731 -0.43758 0.709149 -0.0155355 -0.365188 0.702537" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0861903 0.0327368 0.001" pos="0.14803 -0.233021 0.521175" quat="0.979093 -0.0321553 -0.0869764 0.181047" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0577823 0.0240173 0.001" pos="0.116328 -0.721732 0.562941" quat="0.761223 -0.0558193 -0.0128843 -0.645955" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0614606 0.0224593 0.001" pos="0.136887 -0.693047 0.572497" quat="0.989853 -0.0401028 -0.133276 0.0286404" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0897358 0.0387599 0.001" pos="-0.226653 -0.60038 0.380553" quat="0.159308 -0.328496 -0.0010483 0.930973" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0523269 0.0202343 0.001" pos="-0.162545 -0.700719 0.464039" quat="0.660265 -0.156739 -0.0462732 -0.733036" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.076745 0.0313822 0.001" pos="0.289071 -0.346637 0.45803" quat="0.849453 -0.0270539 0.339397 0.403122" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.116049 0.05 0.001" pos="0.118524 -0.431168 0.640557" quat="0.580904 -0.446081 -0.308463 -0.60697" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0791935 0.0352707 0.001" pos="0.170537 -0.339418 0.59075" quat="0.543793 0.174866 -0.569578 0.591009" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0698897 0.0280858 0.001" pos="0.00685558 -0.726195 0.609523" quat="0.0670978 -0.40368 0.26145 -0.874176" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.103937 0.0436619 0.001" pos="0.102486 -0.271066 0.522657" quat="0.725931 -0.269457 0.0909626 0.626213" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0856937 0.0311286 0.001" pos="-0.231881 -0.625245 0.36855" quat="0.318904 -0.28644 0.507769 0.747277" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.043446 0.0154274 0.001" pos="0.0336776 -0.338824 0.545452" quat="0.187642 -0.00429104 0.25247 0.949226" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0836865 0.0342039 0.001" pos="0.314241 -0.385357 0.405889" quat="0.823848 -0.182182 0.511388 0.162992" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0755475 0.0323442 0.001" pos="-0.247055 -0.724492 0.565935" quat="0.502235 0.276812 0.12289 -0.809959" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0913885 0.0371893 0.001" pos="0.00104559 -0.293362 0.588431" quat="0.350556 0.0116152 0.0445379 0.93541" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0584695 0.0212689 0.001" pos="-0.173513 -0.523995 0.708522" quat="0.417081 -0.216278 0.197139 -0.860467" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0627052 0.0230047 0.001" pos="0.184173 -0.648687 0.596205" quat="0.798462 0.439111 -0.183526 0.368724" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.106218 0.0347045 0.001" pos="0.196355 -0.650684 0.630985" quat="0.897164 -0.352938 -0.263438 -0.0336302" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0606758 0.0207058 0.001" pos="-0.263725 -0.71867 0.565366" quat="0.486646 0.36175 0.0593961 -0.79296" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0764433 0.0283053 0.001" pos="-0.0314047 -0.451674 0.675062" quat="0.987207 -0.0886394 -0.132499 0.00298101" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.089456 0.0348033 0.001" pos="-0.209118 -0.756009 0.594391" quat="0.785546 -0.109638 0.161301 -0.587264" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.106507 0.0396699 0.001" pos="-0.298967 -0.448274 0.6543" quat="0.157624 0.0350538 0.0757976 -0.983962" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0537075 0.0182682 0.001" pos="-0.284547 -0.626407 0.608033" quat="0.122751 0.172398 0.157095 0.964641" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0433786 0.0151091 0.001" pos="-0.1478 -0.390397 0.694878" quat="0.494756 -0.120907 -0.196342 0.837883" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.114802 0.05 0.001" pos="0.107341 -0.221008 0.542734" quat="0.603298 0.161332 0.299909 0.72115" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0620837 0.0243149 0.001" pos="0.0483572 -0.617758 0.633825" quat="0.325972 0.0908419 -0.348942 0.873916" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.104624 0.0442571 0.001" pos="-0.311564 -0.729485 0.570365" quat="0.300251 0.231968 0.164505 -0.910483" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0576591 0.0209713 0.001" pos="-0.28406 -0.688996 0.595728" quat="0.127793 0.241143 -0.132014 -0.952938" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0683391 0.0210677 0.001" pos="0.217469 -0.663157 0.561276" quat="0.675745 -0.617822 0.326121 -0.235181" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.112913 0.0492014 0.001" pos="-0.231838 -0.786116 0.541605" quat="0.708595 0.240494 0.108388 -0.654453" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.109538 0.0415082 0.001" pos="0.235292 -0.383183 0.505795" quat="0.985956 -0.127181 0.100066 -0.0412639" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0771472 0.0315847 0.001" pos="-0.0717846 -0.396832 0.655567" quat="0.883067 -0.0381289 -0.184298 0.429852" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.103931 0.0327903 0.001" pos="-0.286359 -0.464255 0.663485" quat="0.202962 -0.00941732 -0.0519533 -0.977762" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0973512 0.0314975 0.001" pos="0.0704011 -0.419597 0.65433" quat="0.615072 -0.243012 -0.37038 -0.652266" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0851626 0.0262171 0.001" pos="-0.0183896 -0.400933 0.500758" quat="0.637906 -0.234289 0.118913 0.723909" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0918553 0.0351771 0.001" pos="-0.104282 -0.474246 0.604006" quat="0.056736 0.241559 -0.0360708 0.968054" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0649752 0.0213198 0.001" pos="0.143273 -0.69203 0.563719" quat="0.886287 -0.41363 -0.199726 -0.0592982" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.100704 0.0355473 0.001" pos="-0.319388 -0.686717 0.574009" quat="0.0950101 0.215794 -0.15794 -0.958885" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0956202 0.0335974 0.001" pos="-0.342539 -0.620521 0.616443" quat="0.178264 0.0132515 -0.100764 0.97872" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.04608 0.0182118 0.001" pos="0.157236 -0.686989 0.589536" quat="0.941188 0.17718 -0.105711 -0.267577" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0497853 0.0166176 0.001" pos="0.00837432 -0.702972 0.572514" quat="0.11192 -0.36031 0.295969 -0.877527" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0663967 0.0228305 0.001" pos="-0.101432 -0.26643 0.493368" quat="-0.0159094 -0.226393 -0.410439 0.883195" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0810753 0.026958 0.001" pos="0.154718 -0.338748 0.55351" quat="0.989449 0.0152845 -0.0849057 -0.116393" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0431251 0.0166893 0.001" pos="-0.160335 -0.382003 0.713183" quat="0.848016 -0.0936636 -0.47475 0.21612" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0528994 0.0224324 0.001" pos="-0.181169 -0.661679 0.671339" quat="0.850101 0.0686745 -0.519384 -0.0534035" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0961181 0.0311358 0.001" pos="0.204941 -0.610123 0.629941" quat="0.960943 -0.11882 -0.151057 0.199128" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0491674 0.0174079 0.001" pos="0.102772 -0.738759 0.594675" quat="0.758137 0.204904 -0.120432 -0.607238" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.109251 0.0464468 0.001" pos="-0.130041 -0.30583 0.663162" quat="0.808371 -0.11233 -0.130673 0.562889" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.045547 0.0196096 0.001" pos="-0.174998 -0.416362 0.71171" quat="0.204018 0.0434998 -0.153929 0.965811" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0459128 0.0151556 0.001" pos="0.0277156 -0.676366 0.603261" quat="0.0332494 -0.047855 -0.464377 -0.883719" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.10674 0.0350079 0.001" pos="-0.264424 -0.707885 0.524655" quat="0.476162 0.0917766 0.456778 -0.745789" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0721125 0.0219166 0.001" pos="0.319775 -0.356421 0.55823" quat="0.868815 -0.123397 -0.444007 0.181085" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0491462 0.0158265 0.001" pos="0.206525 -0.356342 0.530739" quat="0.986414 0.0542907 0.0877029 -0.127861" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0606517 0.0263689 0.001" pos="0.187239 -0.30292 0.523211" quat="0.792083 -0.449748 0.0909225 0.402573" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.108023 0.0367967 0.001" pos="-0.255032 -0.670863 0.7088" quat="-0.0525599 -0.619011 0.189203 -0.760437" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0820765 0.0313791 0.001" pos="-0.00671541 -0.692705 0.598565" quat="0.093256 -0.0238291 0.00388249 -0.995349" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0888115 0.032927 0.001" pos="0.293432 -0.402757 0.613283" quat="0.78635 -0.231471 -0.554318 -0.144243" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.077995 0.0320082 0.001" pos="0.0948765 -0.263965 0.57171" quat="0.496045 0.18292 0.173816 0.830824" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0464338 0.0165913 0.001" pos="0.116302 -0.291829 0.547482" quat="0.602723 0.109248 0.221004 0.758912" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0803069 0.0320435 0.001" pos="-0.220524 -0.405611 0.577353" quat="0.329638 -0.151712 0.484775 0.795811" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.122152 0.05 0.001" pos="0.19572 -0.327286 0.652235" quat="0.35696 0.55728 -0.214277 0.718404" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0413296 0.0184362 0.001" pos="-0.0884148 -0.280337 0.585285" quat="0.0803523 -0.239545 0.24192 -0.936822" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0800276 0.0262508 0.001" pos="0.13799 -0.248758 0.476685" quat="0.949378 0.215615 0.182084 0.137976" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0572123 0.0248218 0.001" pos="0.00229233 -0.20314 0.580109" quat="0.888684 0.167357 -0.00917878 0.426789" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0580122 0.0197158 0.001" pos="0.100079 -0.396782 0.616424" quat="0.768332 0.0374724 -0.541869 -0.338585" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0897137 0.0351504 0.001" pos="0.0100207 -0.290843 0.572813" quat="0.404615 -0.0355603 0.0597322 0.911841" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0813653 0.0321684 0.001" pos="-0.24006 -0.744838 0.683567" quat="0.738235 -0.238338 -0.362024 -0.516859" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0872821 0.0279431 0.001" pos="-0.00990036 -0.171896 0.483874" quat="0.724628 -0.360124 0.0675181 0.583666" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0783006 0.0243877 0.001" pos="-0.319074 -0.67065 0.622385" quat="0.0133207 -0.0555411 -0.00765653 0.998338" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0890979 0.0308084 0.001" pos="-0.197251 -0.679678 0.689387" quat="0.680528 -0.386627 -0.380983 -0.492193" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0884822 0.029954 0.001" pos="-0.260833 -0.737959 0.546724" quat="0.579534 0.240557 0.212312 -0.749131" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0969206 0.0406989 0.001" pos="-0.290221 -0.45256 0.675642" quat="0.186236 -0.0917947 0.318152 -0.925024" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.101859 0.0325096 0.001" pos="-0.115454 -0.240668 0.456098" quat="0.240521 -0.280517 0.242821 0.896938" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0402258 0.0169828 0.001" pos="-0.211417 -0.64557 0.646028" quat="0.593297 -0.43037 -0.468025 -0.493693" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0405271 0.015 0.001" pos="0.0140125 -0.561066 0.59187" quat="0.880274 -0.248494 -0.139131 -0.379489" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.074063 0.0301831 0.001" pos="-0.273029 -0.42947 0.655429" quat="0.125588 0.0812008 0.00752727 -0.988725" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.113808 0.0408647 0.001" pos="0.296953 -0.402626 0.378589" quat="0.846308 0.0863919 0.523355 -0.0489795" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0425483 0.015 0.001" pos="-0.247359 -0.706257 0.655222" quat="0.684499 -0.273559 -0.441486 -0.511582" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.096706 0.0291176 0.001" pos="0.142269 -0.404023 0.649292" quat="0.742049 -0.0841207 -0.553752 -0.3683" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.11483 0.0497455 0.001" pos="-0.36459 -0.677442 0.539809" quat="-0.0383338 -0.25297 -0.170935 0.951482" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0462673 0.0206334 0.001" pos="-0.0952481 -0.266731 0.546177" quat="0.0534786 -0.100792 -0.366457 -0.923412" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0647367 0.0212643 0.001" pos="0.119269 -0.299724 0.497021" quat="0.956987 0.230654 0.0533632 0.16771" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.119952 0.0426946 0.001" pos="0.151596 -0.784982 0.563191" quat="0.839475 0.105211 -0.0639035 -0.529273" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0661686 0.0203879 0.001" pos="0.294234 -0.366768 0.551742" quat="0.675551 0.716462 -0.15966 0.0694437" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0468212 0.0201536 0.001" pos="0.215978 -0.299765 0.492845" quat="0.616161 -0.269171 0.168523 0.720758" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0932268 0.0333024 0.001" pos="-0.256463 -0.602365 0.398725" quat="0.16534 -0.245818 -0.133153 0.945784" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.110825 0.0383321 0.001" pos="0.00549821 -0.173229 0.462335" quat="0.728766 -0.340986 0.0909368 0.586821" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0848006 0.0375154 0.001" pos="-0.301137 -0.627459 0.667374" quat="0.117231 0.274011 0.229808 0.926479" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0984724 0.0441393 0.001" pos="0.238512 -0.352358 0.634189" quat="0.656886 0.414684 -0.505016 0.37616" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0999697 0.0377003 0.001" pos="0.21287 -0.41617 0.597128" quat="0.794959 -0.484462 -0.0396065 -0.362999" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0416926 0.01612 0.001" pos="-0.211415 -0.616397 0.403533" quat="0.305397 -0.252595 0.293139 0.870057" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.11011 0.0408942 0.001" pos="-0.253181 -0.434242 0.704906" quat="0.128782 0.0317914 -0.119494 0.983934" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0770107 0.0336796 0.001" pos="0.173571 -0.396298 0.621113" quat="0.997993 -0.0365178 -0.0366874 0.0364755" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0978014 0.0314101 0.001" pos="0.0413875 -0.211983 0.40902" quat="0.528511 -0.400396 0.280034 0.694219" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.104597 0.0424203 0.001" pos="-0.0395678 -0.400152 0.725984" quat="0.929276 -0.143729 -0.220444 0.259214" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0881822 0.0342406 0.001" pos="0.195734 -0.573902 0.648019" quat="0.628764 -0.314005 -0.62025 -0.348349" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.120482 0.0457799 0.001" pos="0.314689 -0.435938 0.384199" quat="0.841107 -0.242957 0.483186 -0.00657523" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.099977 0.0340749 0.001" pos="-0.123378 -0.295779 0.640815" quat="0.263004 -0.283701 -0.258173 -0.885262" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.117695 0.048336 0.001" pos="-0.241048 -0.536393 0.700259" quat="0.24444 -0.155787 0.271456 -0.917764" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.120547 0.05 0.001" pos="0.209346 -0.723407 0.504406" quat="0.933912 -0.332315 0.131734 0.00449846" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.073912 0.0247161 0.001" pos="0.323124 -0.445349 0.449703" quat="0.9066 0.0894499 0.246045 -0.330963" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0971572 0.0396638 0.001" pos="0.142519 -0.713184 0.584429" quat="0.644194 -0.0478396 -0.0169519 -0.763176" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0693355 0.0252274 0.001" pos="-0.247621 -0.73781 0.583996" quat="0.601584 -0.0772782 0.540068 -0.583482" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0469766 0.0200561 0.001" pos="0.00425147 -0.470966 0.568317" quat="0.895099 0.0181702 -0.20282 0.39665" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0781587 0.0237921 0.001" pos="0.144653 -0.690651 0.521085" quat="0.993563 0.0030454 0.0706772 -0.0884788" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0735308 0.0270814 0.001" pos="0.265579 -0.433548 0.422271" quat="0.87397 -0.0770372 0.467088 -0.109864" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.115001 0.0379189 0.001" pos="-0.336063 -0.707484 0.511024" quat="0.145834 0.3804 0.035533 -0.91256" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.116774 0.0488273 0.001" pos="0.369292 -0.480302 0.472944" quat="0.890724 -0.270247 0.188578 -0.313075" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0844448 0.0313897 0.001" pos="-0.104954 -0.315527 0.600841" quat="0.227677 -0.248397 -0.222198 -0.914926" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0580095 0.0209715 0.001" pos="-0.29193 -0.626514 0.598512" quat="0.144616 0.0683323 -0.0225024 0.986869" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0792697 0.0298229 0.001" pos="0.231527 -0.330508 0.441368" quat="0.807547 0.124544 0.495701 0.29434" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.105532 0.041959 0.001" pos="0.0822421 -0.260978 0.511756" quat="0.667705 -0.253278 0.157389 0.682091" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0680055 0.0285616 0.001" pos="0.125776 -0.386529 0.637255" quat="0.885084 0.0658053 -0.45404 -0.0783875" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.068231 0.0218702 0.001" pos="-0.232272 -0.710233 0.533625" quat="0.65732 -0.134087 0.595349 -0.442167" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0939608 0.02918 0.001" pos="0.0823443 -0.351244 0.647221" quat="0.710764 -0.239596 -0.48383 -0.450907" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0561753 0.0204472 0.001" pos="-0.100368 -0.494982 0.746511" quat="0.795859 -0.0512867 -0.295911 -0.525752" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0479458 0.017725 0.001" pos="-0.266476 -0.63085 0.600063" quat="0.0560667 0.00151107 0.0283942 0.998022" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0590621 0.0192147 0.001" pos="0.236272 -0.327069 0.464738" quat="0.778113 -0.273561 0.298412 0.480266" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.121041 0.037691 0.001" pos="0.280122 -0.329251 0.41743" quat="0.725077 -0.451816 0.1211 0.50543" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.109301 0.0469131 0.001" pos="0.169807 -0.39145 0.639005" quat="0.800216 -0.433629 -0.276827 -0.308199" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0792231 0.0354473 0.001" pos="-0.175442 -0.707544 0.562064" quat="0.760439 -0.194122 0.256128 -0.564311" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.082659 0.0303064 0.001" pos="0.182601 -0.59876 0.601761" quat="0.880836 0.343289 -0.0266392 0.324916" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.109649 0.0463857 0.001" pos="0.185838 -0.515519 0.658599" quat="0.64927 0.157171 -0.580147 0.46602" material="leaf"/>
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
    <body name="avocado" pos="-0.0153042 -0.370504 0.593712" quat="0.995483 -0.0786468 0.0531881 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0181806 0.0181806 0.0212281" pos="0 0 -0.00189317" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0162689 0.0162689 0.0206317" pos="0 0 0.00248965" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0211213 -0.00131096 -0.0013098 0.0499712" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00131096 -0.0013098 0.0499712 -0.00524383 -0.0052392 0.0788211" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00524383 -0.0052392 0.0788211 -0.0117986 -0.0117882 0.107671" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0217057 -0.00359249 0.609079" xyaxes="-0.994505 0.104687 0 -0.00375402 -0.0356625 0.999357" fovy="69.4"/>
  </worldbody>
</mujoco>
