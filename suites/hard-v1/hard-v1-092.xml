<mujoco model="hard-v1-092">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.2808" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.2808 0.144619 -0.493452 0.486337" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.144619 -0.493452 0.486337 0.18822 -0.423093 0.624925" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.18822 -0.423093 0.624925 0.240461 -0.430397 0.742495" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.18822 -0.423093 0.624925 0.187782 -0.393198 0.72199" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.18822 -0.423093 0.624925 0.170566 -0.361856 0.717552" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.144619 -0.493452 0.486337 0.282722 -0.383992 0.55998" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.282722 -0.383992 0.55998 0.330701 -0.291051 0.572707" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.282722 -0.383992 0.55998 0.324492 -0.306665 0.645502" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.144619 -0.493452 0.486337 0.306531 -0.491759 0.585272" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.306531 -0.491759 0.585272 0.373951 -0.454901 0.702988" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.306531 -0.491759 0.585272 0.405742 -0.445662 0.62535" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.306531 -0.491759 0.585272 0.437285 -0.446963 0.607878" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.2808 -0.0107698 -0.457027 0.468673" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="-0.0107698 -0.457027 0.468673 -0.0111752 -0.352935 0.548753" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="-0.0111752 -0.352935 0.548753 -0.0482899 -0.272402 0.589903" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="-0.0111752 -0.352935 0.548753 0.0309345 -0.272661 0.597992" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="-0.0107698 -0.457027 0.468673 -0.0474547 -0.462371 0.596864" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="-0.0474547 -0.462371 0.596864 -0.0408787 -0.447586 0.684179" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="-0.0474547 -0.462371 0.596864 -0.0885348 -0.418951 0.656955" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.2808 -0.061006 -0.534506 0.473551" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.061006 -0.534506 0.473551 -0.198738 -0.5722 0.557937" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.198738 -0.5722 0.557937 -0.303037 -0.55379 0.612085" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.198738 -0.5722 0.557937 -0.299992 -0.54187 0.616536" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.198738 -0.5722 0.557937 -0.317134 -0.607404 0.594792" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="-0.061006 -0.534506 0.473551 -0.075971 -0.610436 0.612466" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.075971 -0.610436 0.612466 -0.102821 -0.695505 0.676044" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.075971 -0.610436 0.612466 -0.0679944 -0.678413 0.700766" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="-0.061006 -0.534506 0.473551 -0.107122 -0.484958 0.594271" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.107122 -0.484958 0.594271 -0.177047 -0.47979 0.672007" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.107122 -0.484958 0.594271 -0.171516 -0.45843 0.657161" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.012" fromto="0.01 -0.5 0.2808 0.0486163 -0.663324 0.533089" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="0.0486163 -0.663324 0.533089 -0.0281326 -0.816001 0.704858" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.0281326 -0.816001 0.704858 -0.0269047 -0.904895 0.747706" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.0281326 -0.816001 0.704858 -0.0947454 -0.865837 0.810235" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="0.0486163 -0.663324 0.533089 0.0127435 -0.853052 0.64938" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.0127435 -0.853052 0.64938 0.0380926 -0.914716 0.724228" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="0.0127435 -0.853052 0.64938 0.0476486 -0.918277 0.713451" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="0.0486163 -0.663324 0.533089 0.196907 -0.774144 0.686779" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="0.196907 -0.774144 0.686779 0.231203 -0.860236 0.777528" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.196907 -0.774144 0.686779 0.239674 -0.859111 0.774968" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.003" fromto="0.170566 -0.361856 0.717552 -0.00298345 -0.353311 0.689577" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0866468 0.0344955 0.001" pos="0.323196 -0.246539 0.566549" quat="0.68141 -0.325433 0.0269681 0.655017" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0926074 0.0313726 0.001" pos="-0.191707 -0.434734 0.636895" quat="0.0550638 0.0834239 -0.0905447 -0.990863" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0838512 0.0350158 0.001" pos="0.376158 -0.547066 0.720621" quat="0.773869 0.102054 -0.399984 -0.480338" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0809376 0.0299083 0.001" pos="-0.129675 -0.431526 0.734294" quat="0.757146 0.325648 -0.415358 0.384918" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0922077 0.0299036 0.001" pos="-0.316764 -0.492471 0.531568" quat="0.373454 -0.296209 0.0182005 0.878898" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0550762 0.0244542 0.001" pos="0.289833 -0.832864 0.816269" quat="0.882148 0.282328 -0.241389 0.289546" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0762712 0.0275133 0.001" pos="0.314711 -0.478965 0.725733" quat="0.956917 -0.0319581 0.0817861 -0.276765" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0769367 0.0265476 0.001" pos="-0.0663612 -0.297797 0.662291" quat="0.192063 0.543383 -0.251249 0.777638" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0504419 0.0213552 0.001" pos="0.165832 -0.301344 0.694352" quat="0.678949 0.0229568 0.266205 0.68384" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0702946 0.0289661 0.001" pos="-0.289804 -0.541526 0.685709" quat="0.529665 0.429059 -0.474031 0.557367" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0841339 0.0346913 0.001" pos="0.212043 -0.336044 0.728498" quat="0.672717 0.150211 -0.132237 0.712322" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0681619 0.0209324 0.001" pos="0.333619 -0.280672 0.560536" quat="0.773698 -0.290358 0.114513 0.551335" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.095012 0.0305562 0.001" pos="0.138217 -0.945829 0.664341" quat="0.949423 -0.182441 0.216582 -0.135658" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.12118 0.0425818 0.001" pos="-0.261653 -0.541494 0.614745" quat="0.274262 -0.106699 0.572085 -0.765581" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0551017 0.0169833 0.001" pos="0.193554 -0.461812 0.726759" quat="0.73465 -0.0191395 -0.361249 -0.573953" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0488473 0.0153293 0.001" pos="-0.0677456 -0.7329 0.643948" quat="0.799215 -0.316282 0.354016 -0.368638" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.10226 0.0415568 0.001" pos="0.0346809 -0.528604 0.722609" quat="0.887108 0.187688 -0.255668 -0.335331" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0623242 0.0200028 0.001" pos="-0.123182 -0.917375 0.764247" quat="0.431878 0.235945 -0.0568394 -0.868666" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0671843 0.0276704 0.001" pos="-0.356718 -0.548584 0.567914" quat="0.35844 -0.102441 0.0878174 0.92375" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0741872 0.0238487 0.001" pos="0.256611 -0.259067 0.630159" quat="0.421434 0.0715182 0.0498898 0.902657" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0780284 0.0286939 0.001" pos="0.405775 -0.538329 0.695683" quat="0.880564 -0.0302246 -0.148716 -0.448972" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0807389 0.0283853 0.001" pos="-0.173299 -0.460107 0.673902" quat="0.228413 -0.0717327 -0.0837207 -0.967302" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0559603 0.0218362 0.001" pos="0.182564 -0.452123 0.761181" quat="0.529386 -0.427765 0.0678217 -0.729498" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0444384 0.017532 0.001" pos="-0.202864 -0.493125 0.623434" quat="0.217662 0.146581 -0.0945009 -0.960316" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0551858 0.0198203 0.001" pos="0.276448 -0.376737 0.719759" quat="0.905909 -0.117695 -0.067474 0.401153" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.117484 0.0370422 0.001" pos="0.105168 -0.290522 0.720023" quat="0.414588 0.127582 0.257602 0.863412" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.100957 0.0430133 0.001" pos="0.465895 -0.518074 0.688334" quat="0.950224 0.16735 -0.0425217 -0.259348" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0441352 0.0182711 0.001" pos="0.321382 -0.26318 0.609111" quat="0.707311 0.134804 0.411905 0.558456" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0691188 0.0289205 0.001" pos="-0.320016 -0.627735 0.598097" quat="0.446353 -0.0958895 0.152818 -0.876482" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.109722 0.0345842 0.001" pos="-0.0179423 -0.390276 0.755696" quat="0.884865 0.00380169 -0.446788 0.131835" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.102567 0.0361922 0.001" pos="0.05862 -0.339353 0.706269" quat="0.124724 -0.0116979 -0.0536553 0.990671" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0424865 0.0181036 0.001" pos="-0.0933152 -0.676938 0.72297" quat="0.672974 0.304449 -0.587238 0.331011" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.105337 0.0400379 0.001" pos="-0.0884761 -0.96453 0.748281" quat="0.609808 -0.234405 0.409476 -0.636803" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.043556 0.0164648 0.001" pos="0.156504 -0.433748 0.749212" quat="0.471842 -0.101009 -0.35837 -0.799208" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.104058 0.0320285 0.001" pos="-0.140041 -0.29985 0.533701" quat="0.104959 -0.12069 0.194852 0.967704" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.11646 0.036722 0.001" pos="0.170225 -0.935533 0.700063" quat="0.4564 0.327228 -0.29054 -0.774731" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0874223 0.036723 0.001" pos="-0.144594 -0.272038 0.56914" quat="0.0516357 -0.0758799 0.0404302 0.994958" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0756813 0.0325373 0.001" pos="0.505175 -0.506303 0.59824" quat="0.934111 -0.0420794 0.0725225 -0.346997" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0733052 0.0276863 0.001" pos="-0.308683 -0.496589 0.679121" quat="0.624939 0.278352 -0.3142 0.658217" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.070442 0.0227619 0.001" pos="0.156822 -0.377054 0.712695" quat="0.324191 0.345763 -0.00930995 0.880489" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0732135 0.0272169 0.001" pos="0.246069 -0.325241 0.668658" quat="0.0265776 0.407386 0.188467 0.893202" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0958049 0.0314727 0.001" pos="0.170792 -0.520473 0.711068" quat="0.581425 -0.0202956 -0.321626 -0.747054" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0513309 0.0207903 0.001" pos="-0.0506952 -0.734075 0.690013" quat="0.942832 -0.0631455 -0.0906237 -0.314434" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.106527 0.0333348 0.001" pos="-0.0346887 -0.79119 0.645276" quat="0.875478 -0.116376 0.200145 -0.42419" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.107692 0.035347 0.001" pos="0.196195 -0.255735 0.669216" quat="0.733995 -0.233357 -0.0146918 0.637637" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0941637 0.0283384 0.001" pos="0.430695 -0.358606 0.643216" quat="0.778201 0.039282 -0.208662 0.591033" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.10633 0.0376744 0.001" pos="-0.167486 -0.274705 0.593694" quat="-0.0112444 0.0233778 0.693861 0.719642" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0932543 0.0358898 0.001" pos="-0.0146821 -0.185591 0.558772" quat="0.51657 -0.191729 0.00859294 0.834459" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.116086 0.0386034 0.001" pos="0.309763 -0.948024 0.708896" quat="0.768676 0.420093 0.0667856 -0.477702" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0858667 0.0267316 0.001" pos="0.249861 -0.455875 0.770898" quat="0.898264 -0.029096 -0.258426 -0.354247" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0942163 0.029476 0.001" pos="-0.322933 -0.47553 0.540898" quat="0.49796 0.0816939 0.629262 0.591094" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0985087 0.0330113 0.001" pos="-0.0990547 -0.545974 0.668067" quat="0.500691 -0.121324 -0.233146 -0.824762" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0441156 0.0155376 0.001" pos="-0.151823 -0.6819 0.698908" quat="-0.0100732 0.255094 0.235191 0.937822" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0550336 0.0244746 0.001" pos="-0.333283 -0.613072 0.618398" quat="0.433985 -0.200916 0.223166 -0.849404" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0759592 0.0234931 0.001" pos="0.396103 -0.274531 0.511689" quat="0.918454 -0.12633 0.345065 0.146334" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0478016 0.0154443 0.001" pos="0.408043 -0.49557 0.55571" quat="0.702921 0.584146 0.132345 -0.383615" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.120638 0.0435346 0.001" pos="0.0145707 -0.564716 0.703982" quat="0.841363 0.070462 -0.259437 -0.468867" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0813864 0.0292305 0.001" pos="0.289646 -0.910597 0.71565" quat="0.801423 0.382097 0.0945044 -0.450325" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0423662 0.0165779 0.001" pos="0.0419214 -0.253492 0.548018" quat="0.770337 0.286945 0.525599 0.219064" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.110834 0.0455407 0.001" pos="0.206001 -0.270764 0.708602" quat="0.749317 0.103961 0.127935 0.641365" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0697623 0.0232261 0.001" pos="-0.291673 -0.67004 0.552868" quat="0.582792 0.157238 0.0571265 -0.795215" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0667994 0.0230759 0.001" pos="0.110065 -0.400691 0.746381" quat="0.0305841 -0.154965 0.101701 -0.982195" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0989644 0.0312363 0.001" pos="-0.122739 -0.963648 0.728949" quat="0.19719 0.201642 -0.449426 -0.847628" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0474933 0.018574 0.001" pos="0.462572 -0.474695 0.563856" quat="0.902829 -0.125627 0.385449 -0.143339" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.123112 0.05 0.001" pos="0.431584 -0.317394 0.503269" quat="0.951277 0.188223 0.244182 0.00442377" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.055813 0.0247724 0.001" pos="-0.0406737 -0.639745 0.681878" quat="0.886978 -0.0233886 -0.448101 -0.109217" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.106559 0.0448226 0.001" pos="0.341167 -0.902335 0.747328" quat="0.967523 0.127318 0.10305 -0.192536" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0461918 0.0167997 0.001" pos="-0.334801 -0.589734 0.624557" quat="0.303639 -0.311335 0.500961 -0.748273" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.104844 0.044558 0.001" pos="-0.252524 -0.517013 0.592339" quat="0.0359859 0.253428 -0.45695 -0.851866" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.110758 0.0438693 0.001" pos="-0.16204 -0.451705 0.693636" quat="0.00958685 0.166519 -0.0261767 0.985644" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0500263 0.0209673 0.001" pos="0.384008 -0.293135 0.626246" quat="0.841203 0.509936 0.175482 0.0393602" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0724722 0.0253313 0.001" pos="-0.0191201 -0.739874 0.666853" quat="0.792869 -0.392946 0.347083 -0.31062" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0842885 0.031959 0.001" pos="0.403722 -0.301319 0.61683" quat="0.952502 0.159364 -0.231855 0.116559" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.110963 0.0378697 0.001" pos="-0.0171883 -0.931504 0.884663" quat="0.869061 -0.229324 -0.243824 -0.364271" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0562983 0.0244726 0.001" pos="-0.108824 -0.277861 0.627177" quat="-0.0390786 -0.271961 0.273243 -0.921872" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.107016 0.0475202 0.001" pos="0.301096 -0.413324 0.762522" quat="0.974468 -0.121454 -0.157454 -0.104255" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0565433 0.023626 0.001" pos="0.196527 -0.296947 0.702344" quat="0.737657 -0.370538 -0.131616 0.548854" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0562849 0.0207241 0.001" pos="0.220815 -0.838985 0.84457" quat="0.557712 0.341956 -0.498264 0.568996" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0885131 0.0291883 0.001" pos="0.2032 -0.516411 0.786407" quat="0.466117 -0.320551 0.107226 -0.817609" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0600443 0.0240722 0.001" pos="-0.370851 -0.556157 0.583842" quat="0.373605 0.0501979 0.312427 0.871946" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.110107 0.0419942 0.001" pos="-0.154492 -0.666887 0.783191" quat="0.429074 0.321536 -0.553679 0.637142" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.044216 0.015327 0.001" pos="0.33559 -0.257828 0.620773" quat="0.459378 0.577705 -0.0383712 0.673615" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0754361 0.0308949 0.001" pos="-0.117724 -0.763361 0.619532" quat="0.511205 0.389864 0.00726698 -0.765913" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0798811 0.0275985 0.001" pos="0.0737379 -0.966801 0.657428" quat="0.848731 0.113258 0.193128 -0.479092" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0714934 0.0233967 0.001" pos="-0.128357 -0.75945 0.623698" quat="0.570503 0.164033 0.317839 -0.739323" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.113401 0.0372383 0.001" pos="-0.336414 -0.635731 0.707681" quat="0.246525 -0.543931 -0.119361 -0.793169" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0919892 0.0310092 0.001" pos="0.222672 -0.826101 0.878566" quat="0.431511 0.523384 -0.26136 0.686701" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0728554 0.029195 0.001" pos="-0.0214182 -0.685847 0.686516" quat="0.923589 -0.171057 -0.224065 -0.259842" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.106817 0.0469238 0.001" pos="0.281314 -0.327005 0.712365" quat="0.878812 0.396148 -0.00708379 0.265907" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.058638 0.0221701 0.001" pos="0.164439 -0.450222 0.705555" quat="0.476567 -0.377499 -0.197195 -0.769085" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.104307 0.0467163 0.001" pos="-0.17678 -0.354755 0.611346" quat="0.591724 -0.167234 -0.0624738 0.786125" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0951193 0.0302447 0.001" pos="0.373818 -0.29855 0.481356" quat="0.875818 0.11841 0.459608 0.0876512" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.115082 0.0440038 0.001" pos="0.438329 -0.336877 0.559549" quat="0.675834 -0.388129 -0.106215 0.617513" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0562637 0.0248485 0.001" pos="0.429316 -0.482125 0.573703" quat="0.941934 -0.0743044 0.297923 -0.135947" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0924261 0.0409946 0.001" pos="0.0342138 -0.694421 0.697604" quat="0.989607 0.0476671 -0.0568386 -0.123189" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.115079 0.0449257 0.001" pos="0.221572 -0.278178 0.705633" quat="0.299261 0.219113 -0.378332 0.848114" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0587125 0.0208095 0.001" pos="0.231056 -0.451889 0.721983" quat="0.890172 0.00303859 -0.277896 -0.361051" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.108667 0.0454295 0.001" pos="0.346071 -0.838069 0.817621" quat="0.77084 0.608466 -0.0730183 0.173905" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.116296 0.0455843 0.001" pos="-0.272116 -0.542721 0.653504" quat="0.301391 0.161434 -0.407384 -0.846842" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0788809 0.0308774 0.001" pos="-0.146371 -0.517022 0.752545" quat="0.770866 -0.262957 -0.419832 -0.400452" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0664298 0.0243047 0.001" pos="0.306129 -0.875168 0.756962" quat="0.969203 -0.189175 0.110983 -0.111986" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0769687 0.0292563 0.001" pos="0.446422 -0.488588 0.563301" quat="0.944429 0.0388938 0.276338 -0.17372" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0534261 0.018659 0.001" pos="-0.139348 -0.45812 0.649343" quat="0.209241 -0.0456563 -0.101244 -0.971537" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0524089 0.0214085 0.001" pos="-0.343924 -0.577395 0.585213" quat="0.301676 0.136795 0.231835 -0.914621" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0592659 0.0185346 0.001" pos="0.409216 -0.514202 0.630856" quat="0.890226 0.250877 -0.26825 -0.269444" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.110988 0.0363587 0.001" pos="0.52239 -0.497438 0.529888" quat="0.865519 -0.297704 0.390958 -0.0969627" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.059103 0.0248833 0.001" pos="0.326908 -0.341123 0.707046" quat="0.60896 -0.40911 -0.374684 -0.56693" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0982234 0.0383158 0.001" pos="0.273122 -0.375371 0.744535" quat="0.915339 -0.297175 -0.26699 -0.0505812" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.117172 0.0468447 0.001" pos="-0.223374 -0.706554 0.642524" quat="0.121463 0.0681345 0.00975707 -0.990207" material="leaf"/>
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
    <body name="avocado" pos="0.00673762 -0.374447 0.606138" quat="0.998324 -0.0320696 0.0481717 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0194136 0.0194136 0.0175166" pos="0 0 -0.00680143" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0124405 0.0124405 0.0153737" pos="0 0 0.00894434" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0223181 -0.00197406 0.00175322 0.0426448" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00197406 0.00175322 0.0426448 -0.00789626 0.00701288 0.0629716" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00789626 0.00701288 0.0629716 -0.0177666 0.015779 0.0832984" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.038562 -0.0691146 0.61938" xyaxes="-0.994612 0.103667 0 -0.00446759 -0.0428633 0.999071" fovy="69.4"/>
  </worldbody>
</mujoco>
