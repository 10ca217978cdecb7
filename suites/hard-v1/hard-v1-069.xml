<mujoco model="hard-v1-069">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.29116" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.29116 0.0729705 -0.641648 0.521627" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0729705 -0.641648 0.521627 0.0630133 -0.675173 0.720604" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.0630133 -0.675173 0.720604 0.119369 -0.705347 0.827897" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.0630133 -0.675173 0.720604 0.0176381 -0.676351 0.861464" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.0630133 -0.675173 0.720604 0.0404813 -0.636405 0.845379" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.0729705 -0.641648 0.521627 0.176308 -0.611261 0.68732" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.176308 -0.611261 0.68732 0.274412 -0.619695 0.761436" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.176308 -0.611261 0.68732 0.27363 -0.579802 0.756399" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="0.176308 -0.611261 0.68732 0.30263 -0.587355 0.758543" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.0729705 -0.641648 0.521627 0.140069 -0.775035 0.622468" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.140069 -0.775035 0.622468 0.223021 -0.852751 0.672614" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.140069 -0.775035 0.622468 0.193528 -0.885832 0.670696" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.29116 0.107536 -0.555405 0.474542" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="0.107536 -0.555405 0.474542 0.24079 -0.552005 0.566592" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.24079 -0.552005 0.566592 0.322578 -0.498799 0.620822" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.24079 -0.552005 0.566592 0.29654 -0.550548 0.66914" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.24079 -0.552005 0.566592 0.363029 -0.572104 0.600936" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="0.107536 -0.555405 0.474542 0.145298 -0.639628 0.587571" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.145298 -0.639628 0.587571 0.21512 -0.683631 0.648815" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.145298 -0.639628 0.587571 0.17818 -0.710959 0.62835" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.145298 -0.639628 0.587571 0.188549 -0.647934 0.666231" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.29116 0.0171088 -0.424037 0.494342" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="0.0171088 -0.424037 0.494342 0.0939054 -0.403541 0.633379" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.0939054 -0.403541 0.633379 0.168126 -0.367983 0.695645" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.0939054 -0.403541 0.633379 0.0845704 -0.381773 0.751926" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.0939054 -0.403541 0.633379 0.0804943 -0.359602 0.750643" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="0.0171088 -0.424037 0.494342 0.0789667 -0.330812 0.591439" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.0789667 -0.330812 0.591439 0.102457 -0.309955 0.602496" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.0789667 -0.330812 0.591439 0.100053 -0.314722 0.628289" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.0789667 -0.330812 0.591439 0.0882475 -0.308501 0.600411" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="0.0171088 -0.424037 0.494342 0.072182 -0.360106 0.618277" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.072182 -0.360106 0.618277 0.0672333 -0.327056 0.680528" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.072182 -0.360106 0.618277 0.132067 -0.353544 0.690129" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.012" fromto="0.01 -0.5 0.29116 -0.0365716 -0.512505 0.458087" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="-0.0365716 -0.512505 0.458087 -0.111436 -0.516732 0.551946" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="-0.111436 -0.516732 0.551946 -0.142737 -0.471941 0.601997" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="-0.111436 -0.516732 0.551946 -0.150588 -0.463492 0.611073" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="-0.0365716 -0.512505 0.458087 -0.117331 -0.468615 0.539594" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="-0.117331 -0.468615 0.539594 -0.167858 -0.475599 0.616097" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="-0.117331 -0.468615 0.539594 -0.140557 -0.434745 0.6095" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="-0.117331 -0.468615 0.539594 -0.130687 -0.404606 0.598685" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.0069282" fromto="-0.0365716 -0.512505 0.458087 -0.0346195 -0.532125 0.573746" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.004" fromto="-0.0346195 -0.532125 0.573746 -0.0619817 -0.551272 0.649627" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.004" fromto="-0.0346195 -0.532125 0.573746 -0.0814066 -0.518967 0.642516" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.004" fromto="-0.0346195 -0.532125 0.573746 -0.0414842 -0.560415 0.651101" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.012" fromto="0.01 -0.5 0.29116 -0.0393118 -0.581036 0.421585" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00848528" fromto="-0.0393118 -0.581036 0.421585 -0.064188 -0.677069 0.463961" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.006" fromto="-0.064188 -0.677069 0.463961 -0.127491 -0.723359 0.469047" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.006" fromto="-0.064188 -0.677069 0.463961 -0.0714058 -0.754164 0.485212" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.00848528" fromto="-0.0393118 -0.581036 0.421585 -0.028546 -0.662207 0.481803" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.006" fromto="-0.028546 -0.662207 0.481803 -0.0425724 -0.72305 0.505431" material="bark"/>
    <geom name="branch_51" type="capsule" size="0.006" fromto="-0.028546 -0.662207 0.481803 -0.0146321 -0.713184 0.525297" material="bark"/>
    <geom name="branch_52" type="capsule" size="0.003" fromto="0.0673638 -0.327927 0.678887 0.0168697 -0.322837 0.67217" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0565013 0.0226283 0.001" pos="0.318153 -0.453295 0.570848" quat="0.763063 0.194362 0.437406 0.43432" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0834039 0.0291848 0.001" pos="-0.102062 -0.473041 0.691594" quat="0.799867 0.258623 -0.517336 0.160284" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0667434 0.0239826 0.001" pos="-0.211216 -0.47002 0.62883" quat="0.235542 -0.0979618 -0.13879 -0.956901" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0764056 0.028866 0.001" pos="0.38229 -0.611296 0.674998" quat="0.673036 -0.450942 -0.277069 -0.516631" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0578953 0.0233523 0.001" pos="0.0243266 -0.587003 0.667708" quat="0.974817 -0.0337277 -0.110247 -0.190891" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.119565 0.0480416 0.001" pos="0.272293 -0.551115 0.642338" quat="0.910886 -0.161638 -0.0583067 0.375181" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0809902 0.0320999 0.001" pos="-0.154203 -0.543863 0.632898" quat="0.0196408 -0.0427014 -0.165109 0.985155" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.095749 0.0299912 0.001" pos="-0.0921487 -0.335168 0.612021" quat="0.483197 0.696471 0.428095 0.313342" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0811977 0.0246473 0.001" pos="-0.0138717 -0.364365 0.768382" quat="0.0358228 -0.0900456 -0.122675 -0.987704" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0572617 0.0179108 0.001" pos="0.243014 -0.706752 0.608208" quat="0.985527 -0.131243 0.0972524 -0.0453094" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0648034 0.0285226 0.001" pos="0.324307 -0.625828 0.703723" quat="0.917024 0.245989 0.287003 -0.12722" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.114227 0.0441991 0.001" pos="0.150769 -0.830097 0.815602" quat="0.787621 0.0338495 0.0339973 -0.614289" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.120147 0.0413443 0.001" pos="-0.0434674 -0.422766 0.666496" quat="0.872149 -0.269647 -0.381056 0.146432" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0492095 0.0178762 0.001" pos="0.30139 -0.490986 0.645488" quat="0.816269 -0.0494339 -0.103786 0.566117" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.094344 0.0385037 0.001" pos="0.216523 -0.665279 0.80815" quat="0.959391 -0.217582 0.00677212 0.17939" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0555591 0.0205842 0.001" pos="0.0253292 -0.335522 0.710975" quat="0.261647 -0.102752 -0.289797 0.914877" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0807472 0.0255102 0.001" pos="0.325304 -0.515806 0.707391" quat="0.739455 -0.472284 0.0407993 0.478006" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0526679 0.0172347 0.001" pos="0.404931 -0.519335 0.594713" quat="0.87029 0.228484 0.159465 0.406153" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0437464 0.0195015 0.001" pos="-0.166768 -0.715569 0.426061" quat="0.225603 -0.338838 0.362527 0.838371" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.101432 0.0399605 0.001" pos="0.16264 -0.545391 0.699706" quat="0.645249 0.17795 -0.191912 0.717745" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0577366 0.0176981 0.001" pos="0.0459138 -0.738144 0.498954" quat="0.948328 -0.169096 0.18672 -0.192912" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.108131 0.0393312 0.001" pos="-0.235042 -0.503632 0.629985" quat="0.292664 -0.0831323 -0.269012 -0.913821" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.113915 0.0451961 0.001" pos="0.233866 -0.466621 0.673702" quat="0.934954 0.0899963 -0.0557623 -0.338603" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.103671 0.0334308 0.001" pos="0.388523 -0.673309 0.64746" quat="0.792184 0.126149 -0.338552 -0.491846" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0917922 0.0319608 0.001" pos="0.334589 -0.485723 0.751178" quat="0.805593 0.0255801 0.0614996 0.588714" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.052511 0.0210517 0.001" pos="0.112441 -0.371126 0.655814" quat="0.741922 0.304421 -0.51793 -0.297706" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0755409 0.0270921 0.001" pos="-0.0828536 -0.786358 0.467866" quat="0.650088 -0.343985 0.304809 -0.605105" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0431563 0.01817 0.001" pos="0.295996 -0.62821 0.768047" quat="0.859054 -0.179204 -0.082313 -0.472374" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.118951 0.0423862 0.001" pos="0.0828926 -0.506352 0.788756" quat="0.590811 -0.372091 0.0813894 -0.711243" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0664348 0.0250099 0.001" pos="-0.0698552 -0.788871 0.415862" quat="0.686364 0.175098 0.447877 -0.545574" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.117681 0.0436471 0.001" pos="0.111432 -0.744715 0.508353" quat="0.988593 0.0421224 0.0460114 -0.137083" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0829964 0.0309374 0.001" pos="-0.169955 -0.522267 0.604561" quat="0.100202 0.13227 0.541163 -0.824383" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.100166 0.0358857 0.001" pos="-0.0237773 -0.394214 0.785176" quat="0.121091 -0.180652 0.190109 -0.957372" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0547589 0.0176851 0.001" pos="0.0724613 -0.656485 0.899326" quat="0.815007 0.476315 -0.177327 0.278287" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0935177 0.0325811 0.001" pos="0.140693 -0.308194 0.688889" quat="0.813225 -0.313446 -0.473402 -0.1277" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0406304 0.0167134 0.001" pos="0.165851 -0.918 0.706668" quat="0.435839 -0.247556 -0.275972 -0.820122" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.110938 0.049688 0.001" pos="-0.153431 -0.756797 0.555883" quat="0.143357 -0.372682 0.104675 -0.910824" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0904401 0.0392416 0.001" pos="-0.0770613 -0.788511 0.493801" quat="0.446072 0.120072 0.0300829 -0.886396" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0727362 0.0233693 0.001" pos="0.144806 -0.269306 0.696112" quat="0.738505 -0.243178 -0.282969 0.561607" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0905088 0.0310084 0.001" pos="-0.0890839 -0.354088 0.572837" quat="0.824306 0.095007 0.0721969 0.553427" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.122821 0.0437109 0.001" pos="0.221486 -0.344849 0.550142" quat="0.976898 0.00997402 0.182404 -0.110902" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.081796 0.0262912 0.001" pos="0.375011 -0.610858 0.520282" quat="0.754644 0.430322 0.23023 -0.438553" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0687488 0.0209279 0.001" pos="0.18315 -0.419758 0.685656" quat="0.879205 0.178819 -0.0586443 -0.437703" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0907714 0.0305384 0.001" pos="0.32863 -0.639525 0.678181" quat="0.938455 0.112826 0.291248 -0.147467" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0780738 0.0263898 0.001" pos="0.0321657 -0.764345 0.875568" quat="0.537118 -0.514798 0.292813 -0.600623" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.112107 0.039352 0.001" pos="0.0546446 -0.36706 0.734845" quat="0.450571 -0.344061 -0.367283 -0.737368" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.073073 0.0313709 0.001" pos="0.394032 -0.579346 0.524303" quat="0.767125 0.448562 0.357628 -0.287077" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0694351 0.0281778 0.001" pos="-0.22266 -0.466485 0.574898" quat="0.0754996 -0.127186 0.16898 0.974458" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0853942 0.0375572 0.001" pos="0.142394 -0.93997 0.614364" quat="0.407936 0.381238 -0.209368 -0.802752" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.088657 0.0357158 0.001" pos="0.171872 -0.767585 0.626077" quat="0.658305 -0.0409961 0.0219807 -0.751313" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.106991 0.0474558 0.001" pos="-0.0912843 -0.303534 0.545091" quat="0.795037 -0.164818 0.146642 0.56502" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.116229 0.0446268 0.001" pos="-0.0876731 -0.608251 0.847593" quat="0.106065 -0.0215696 -0.273874 0.955656" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.102801 0.0398193 0.001" pos="0.261086 -0.739497 0.651009" quat="0.891062 -0.117851 0.127955 -0.419222" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0718279 0.0262513 0.001" pos="0.289242 -0.468991 0.624089" quat="0.692617 0.399607 0.215994 0.560306" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0534836 0.017449 0.001" pos="0.0201626 -0.37686 0.678987" quat="0.35152 -0.105014 -0.514481 -0.775058" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0809613 0.031889 0.001" pos="0.272072 -0.721668 0.611673" quat="0.993068 -0.0550894 0.0903407 -0.0511784" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0447947 0.015 0.001" pos="-0.101347 -0.438829 0.618189" quat="0.87442 0.238284 -0.113142 0.407196" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0627433 0.0196149 0.001" pos="0.0685828 -0.252679 0.626074" quat="0.539175 -0.272893 -0.611967 0.510212" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0489108 0.0168401 0.001" pos="0.0815295 -0.677408 0.862793" quat="0.95283 0.064207 -0.296501 0.00890911" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.107199 0.0446424 0.001" pos="-0.0418692 -0.562702 0.801593" quat="0.36801 0.0600164 0.270221 0.887664" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0951099 0.0308287 0.001" pos="0.305996 -0.561706 0.654474" quat="0.891637 0.257394 0.366941 0.0639203" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0829694 0.0305921 0.001" pos="-0.0356395 -0.636434 0.581926" quat="0.708885 0.0294514 0.0484725 -0.70304" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0733016 0.0304166 0.001" pos="0.0722483 -0.231851 0.639487" quat="0.585115 -0.0421696 -0.170156 0.791776" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0843039 0.0281465 0.001" pos="0.195202 -0.744532 0.672836" quat="0.740999 0.0890299 -0.179582 -0.640893" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.103932 0.0461934 0.001" pos="0.0129495 -0.72932 0.858715" quat="0.263666 -0.295806 -0.256178 -0.881675" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0848188 0.0379463 0.001" pos="0.273662 -0.898198 0.599582" quat="0.789569 0.360898 0.27424 -0.413673" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.079112 0.0280752 0.001" pos="0.322918 -0.521014 0.703436" quat="0.610608 -0.452454 -0.463283 -0.455864" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0580834 0.0188465 0.001" pos="-0.194909 -0.373139 0.583636" quat="0.237403 -0.0652951 0.17132 0.953953" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0610666 0.0239844 0.001" pos="0.273051 -0.651622 0.680879" quat="0.863712 -0.334291 0.348315 -0.144664" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0669746 0.0211243 0.001" pos="0.0240358 -0.305883 0.732637" quat="0.324918 0.206122 0.586343 0.712842" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.102051 0.0339244 0.001" pos="0.409076 -0.550816 0.575283" quat="0.973198 -0.0172308 0.149868 -0.173575" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0718563 0.022479 0.001" pos="0.0855983 -0.29679 0.723955" quat="0.556229 0.199261 -0.339395 0.731926" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0917199 0.040102 0.001" pos="0.123996 -0.756143 0.708423" quat="0.286186 -0.40526 -0.0876477 -0.863817" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0652808 0.0253908 0.001" pos="-0.0049107 -0.796525 0.499753" quat="0.880178 0.37323 -0.195856 -0.218235" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0918295 0.031475 0.001" pos="-0.148756 -0.387323 0.66782" quat="0.683793 0.312162 -0.111251 0.650081" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0673931 0.0216216 0.001" pos="0.207262 -0.427771 0.734607" quat="0.859236 0.101486 -0.330537 -0.377042" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0832792 0.0353726 0.001" pos="0.135998 -0.256897 0.677727" quat="0.74129 -0.548029 -0.217745 0.320533" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0730602 0.0255122 0.001" pos="-0.139315 -0.708927 0.390283" quat="0.0666695 0.500078 0.0181619 -0.863219" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0848025 0.0370175 0.001" pos="-0.0856317 -0.394413 0.616494" quat="0.851708 0.243705 0.0285699 0.463017" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0512684 0.0200977 0.001" pos="0.0320293 -0.582978 0.804318" quat="0.487622 0.388186 0.541813 0.563892" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0507736 0.0188689 0.001" pos="-0.0307991 -0.792519 0.45146" quat="0.855512 0.275438 0.166116 -0.405756" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0559504 0.0226633 0.001" pos="-0.158942 -0.411978 0.567708" quat="0.560586 -0.267477 0.0581342 0.781549" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0536022 0.018336 0.001" pos="0.253042 -0.629161 0.652285" quat="0.867889 -0.465638 0.025259 0.171209" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.123167 0.05 0.001" pos="-0.196499 -0.547722 0.580649" quat="0.0685289 0.158533 -0.139704 -0.975015" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0504134 0.0213579 0.001" pos="0.35906 -0.53395 0.54834" quat="0.895751 -0.138895 0.290951 0.30608" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.052273 0.0158383 0.001" pos="0.357348 -0.568737 0.654648" quat="0.826442 0.0624128 -0.558905 0.0268996" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.116251 0.0365108 0.001" pos="0.313991 -0.685892 0.569209" quat="0.937998 0.211462 0.256161 -0.0991198" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.121736 0.0389609 0.001" pos="0.0870917 -0.417758 0.802159" quat="0.376674 -0.440063 -0.151921 -0.800863" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0897441 0.0352157 0.001" pos="0.0811792 -0.797364 0.812771" quat="0.631156 -0.0222817 -0.10327 -0.768427" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.068137 0.0208542 0.001" pos="0.0663356 -0.576986 0.770323" quat="0.713856 -0.257787 -0.206907 0.617369" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0760971 0.0313974 0.001" pos="0.0040085 -0.639333 0.650025" quat="0.83854 0.215742 -0.118042 -0.486182" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.110231 0.0408305 0.001" pos="-0.242661 -0.67486 0.460886" quat="0.199727 0.0167572 0.242781 0.94915" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0743674 0.0301208 0.001" pos="0.374495 -0.556757 0.653187" quat="0.908024 -0.145353 -0.184148 -0.347065" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.105138 0.031927 0.001" pos="0.118178 -0.65658 0.919106" quat="0.821087 0.480482 -0.211856 0.223766" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.116448 0.0463978 0.001" pos="0.130987 -0.59248 0.886842" quat="0.750088 0.064994 -0.305948 0.5827" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0526203 0.0186691 0.001" pos="-0.169873 -0.539104 0.602294" quat="0.60733 -0.122111 0.0725726 -0.781647" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.112171 0.0449426 0.001" pos="0.308124 -0.909199 0.620753" quat="0.965367 -0.136468 0.21261 -0.0651106" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.103903 0.0377545 0.001" pos="0.202987 -0.758796 0.769308" quat="0.944189 0.12277 0.113237 -0.283922" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.121918 0.0494738 0.001" pos="-0.199107 -0.537932 0.66708" quat="0.465237 -0.220322 -0.19359 -0.835186" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0493657 0.0178613 0.001" pos="0.23574 -0.713278 0.606971" quat="0.96199 -0.224778 0.147022 -0.0493512" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.114097 0.0452246 0.001" pos="0.277488 -0.481623 0.723117" quat="0.469572 0.473847 -0.348043 0.658663" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0678559 0.0269702 0.001" pos="0.15067 -0.328728 0.70564" quat="0.939752 -0.0432977 -0.0841129 0.328505" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.10069 0.0436722 0.001" pos="0.171012 -0.733433 0.739744" quat="0.292609 -0.494373 -0.0225678 -0.818209" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0886078 0.0348062 0.001" pos="0.228848 -0.74338 0.665358" quat="0.763428 -0.334151 0.226256 -0.504311" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0915244 0.0364689 0.001" pos="0.0924958 -0.62552 0.917677" quat="0.838271 -0.385571 -0.367848 0.115427" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0929603 0.0311795 0.001" pos="0.279943 -0.49571 0.717381" quat="0.764194 -0.265141 -0.14003 0.571051" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0447531 0.0154275 0.001" pos="0.0119802 -0.304354 0.682001" quat="0.191987 0.0282044 0.079466 0.977768" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0420099 0.015 0.001" pos="0.204465 -0.909086 0.623086" quat="0.798493 0.0545649 0.445038 -0.401713" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0666083 0.0269277 0.001" pos="0.119563 -0.270457 0.537335" quat="0.700028 -0.413256 0.212555 0.542219" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0619602 0.0230146 0.001" pos="0.0123701 -0.359961 0.752706" quat="0.0863953 0.139193 0.601026 0.782259" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.077865 0.0320815 0.001" pos="-0.0665929 -0.8095 0.41079" quat="0.703873 -0.174573 0.63519 -0.265746" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0444837 0.015 0.001" pos="0.0432174 -0.317845 0.735656" quat="0.418787 -0.0517347 0.00915717 0.906563" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0943872 0.0325769 0.001" pos="0.232132 -0.745488 0.654897" quat="0.837995 0.12627 -0.0588289 -0.527598" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0867096 0.0375979 0.001" pos="-0.054817 -0.60504 0.864606" quat="0.378733 0.0193609 0.00651672 0.92528" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.100887 0.0415935 0.001" pos="0.404225 -0.476929 0.543285" quat="0.918572 -0.144888 0.329381 0.163529" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0747423 0.031783 0.001" pos="0.0288166 -0.768451 0.52033" quat="0.831426 0.442274 -0.244641 -0.230816" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0405082 0.0172415 0.001" pos="-0.0554938 -0.746626 0.516564" quat="0.367769 0.100781 -0.150596 -0.912091" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0760564 0.0239062 0.001" pos="0.11721 -0.90438 0.629176" quat="0.27609 0.391623 -0.586392 -0.653108" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.123219 0.0487147 0.001" pos="0.304513 -0.919116 0.597737" quat="0.952184 0.0158698 0.269661 -0.14275" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.11157 0.0409625 0.001" pos="0.208519 -0.29428 0.573938" quat="0.981097 0.0322783 0.159734 0.104363" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0968647 0.0382143 0.001" pos="0.0819683 -0.24905 0.736224" quat="0.668655 -0.242344 -0.161495 0.68417" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0915559 0.0360908 0.001" pos="0.286911 -0.86203 0.686611" quat="0.988515 0.0929061 -0.116722 0.0241434" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.060707 0.0270463 0.001" pos="0.168637 -0.293914 0.603901" quat="0.922387 -0.319625 0.109812 0.187038" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0966314 0.0320259 0.001" pos="0.409497 -0.535655 0.693826" quat="0.827652 0.185733 -0.44061 0.293866" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0800823 0.0314814 0.001" pos="0.100396 -0.281933 0.687127" quat="0.648283 0.330975 -0.453359 0.514441" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.105156 0.0440949 0.001" pos="0.204011 -0.799929 0.634134" quat="0.684443 0.0837668 -0.0271316 -0.72373" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.117444 0.0424731 0.001" pos="-0.15914 -0.799074 0.573683" quat="0.196898 -0.360577 -0.0274298 -0.911297" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.119351 0.05 0.001" pos="0.0551866 -0.20701 0.518938" quat="0.493606 -0.365483 0.0298563 0.788596" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0411835 0.0170304 0.001" pos="0.296453 -0.618 0.701159" quat="0.840791 0.412539 0.16619 -0.308647" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0778484 0.0273119 0.001" pos="0.242705 -0.610765 0.704348" quat="0.510913 -0.117168 -0.436196 -0.731418" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0442834 0.0169083 0.001" pos="-0.18266 -0.420726 0.632958" quat="0.496367 0.358853 0.254549 0.748364" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0915674 0.038286 0.001" pos="0.329023 -0.557897 0.691857" quat="0.784609 -0.248359 -0.432457 -0.368357" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0788808 0.0307175 0.001" pos="0.181495 -0.771475 0.803793" quat="0.907421 -0.0864036 0.176827 -0.371286" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0497254 0.0199568 0.001" pos="0.146078 -0.31275 0.707027" quat="0.637891 0.0758143 -0.157836 0.749957" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0681589 0.0231827 0.001" pos="0.0734405 -0.277404 0.740191" quat="0.67358 -0.0622763 0.0252456 0.736053" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0944733 0.0307269 0.001" pos="0.26904 -0.658752 0.558587" quat="0.959891 0.116243 0.252581 -0.0360579" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.100759 0.0324567 0.001" pos="0.0306575 -0.661706 0.874434" quat="0.295575 0.356924 -0.307126 0.831213" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0929186 0.0390667 0.001" pos="-0.18478 -0.326538 0.547443" quat="0.496136 -0.056817 0.389917 0.773683" material="leaf"/>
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
    <body name="avocado" pos="0.0191581 -0.341827 0.558625" quat="0.999934 -0.00191397 0.0113415 0">
      <geom name="avocado_body" type="ellipsoid" size="0.018734 0.018734 0.0282032" pos="0 0 -0.00420782" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0156105 0.0156105 0.0268775" pos="0 0 0.00553357" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0304111 -0.00054045 0.00206167 0.0581195" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00054045 0.00206167 0.0581195 -0.0021618 0.00824667 0.085828" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.0021618 0.00824667 0.085828 -0.00486405 0.018555 0.113536" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.00189015 0.0287073 0.534111" xyaxes="-0.998916 -0.0465524 0 -0.00306976 0.0658705 0.997823" fovy="69.4"/>
  </worldbody>
</mujoco>
