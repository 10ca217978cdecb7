<mujoco model="hard-v1-038">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.279891" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.279891 -0.0372715 -0.440231 0.445628" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0372715 -0.440231 0.445628 -0.085119 -0.342099 0.505767" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.085119 -0.342099 0.505767 -0.152203 -0.278751 0.525521" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.085119 -0.342099 0.505767 -0.123926 -0.267903 0.509217" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.085119 -0.342099 0.505767 -0.0830049 -0.249079 0.527297" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.0372715 -0.440231 0.445628 -0.0127324 -0.344461 0.5181" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0127324 -0.344461 0.5181 -0.0265648 -0.269536 0.537071" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.0127324 -0.344461 0.5181 -0.0353209 -0.272959 0.568311" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0372715 -0.440231 0.445628 -0.0829443 -0.328587 0.51976" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.0829443 -0.328587 0.51976 -0.136289 -0.266326 0.554502" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.0829443 -0.328587 0.51976 -0.0909008 -0.249928 0.531686" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.279891 -0.0610486 -0.599959 0.510694" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.0610486 -0.599959 0.510694 -0.168149 -0.710193 0.606862" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.168149 -0.710193 0.606862 -0.228713 -0.742745 0.715239" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.168149 -0.710193 0.606862 -0.257133 -0.72081 0.671136" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="-0.0610486 -0.599959 0.510694 -0.172558 -0.602024 0.671302" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.172558 -0.602024 0.671302 -0.247377 -0.656123 0.764455" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.172558 -0.602024 0.671302 -0.221297 -0.649951 0.770972" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.172558 -0.602024 0.671302 -0.287637 -0.620381 0.752981" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="-0.0610486 -0.599959 0.510694 -0.122754 -0.729057 0.637439" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.122754 -0.729057 0.637439 -0.132453 -0.828598 0.707872" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.122754 -0.729057 0.637439 -0.210931 -0.777515 0.7011" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.122754 -0.729057 0.637439 -0.129445 -0.791598 0.749663" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.279891 0.0574022 -0.590981 0.469945" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="0.0574022 -0.590981 0.469945 0.0810759 -0.668953 0.571597" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.0810759 -0.668953 0.571597 0.104504 -0.758425 0.614173" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.0810759 -0.668953 0.571597 0.145634 -0.721481 0.633466" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.0810759 -0.668953 0.571597 0.0548464 -0.730618 0.649383" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00848528" fromto="0.0574022 -0.590981 0.469945 0.0843666 -0.723195 0.566095" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.0843666 -0.723195 0.566095 0.134855 -0.767976 0.674153" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.0843666 -0.723195 0.566095 0.168812 -0.79025 0.637637" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.0843666 -0.723195 0.566095 0.118791 -0.767966 0.651083" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.012" fromto="0.01 -0.5 0.279891 0.0892179 -0.484626 0.53086" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00848528" fromto="0.0892179 -0.484626 0.53086 0.0900815 -0.482982 0.722406" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.0900815 -0.482982 0.722406 0.115309 -0.513834 0.869639" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.0900815 -0.482982 0.722406 0.063872 -0.42597 0.823264" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="0.0900815 -0.482982 0.722406 0.131398 -0.533666 0.850512" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00848528" fromto="0.0892179 -0.484626 0.53086 0.208183 -0.478485 0.645577" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.006" fromto="0.208183 -0.478485 0.645577 0.321776 -0.480988 0.704121" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.006" fromto="0.208183 -0.478485 0.645577 0.300721 -0.470433 0.685323" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.003" fromto="0.0896824 -0.483742 0.633887 0.0518131 -0.368106 0.633065" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0578459 0.023882 0.001" pos="-0.0883678 -0.240066 0.532736" quat="0.316775 -0.172306 0.239359 0.901483" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0431515 0.015 0.001" pos="0.20009 -0.7805 0.592042" quat="0.958971 -0.0769468 0.272097 -0.0204257" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0797353 0.0252517 0.001" pos="0.12646 -0.789581 0.660247" quat="0.811 0.46272 -0.2431 -0.262816" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0758531 0.0231156 0.001" pos="-0.0186152 -0.437142 0.7942" quat="0.0362426 0.00976489 -0.0567871 0.99768" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.123732 0.0488262 0.001" pos="-0.361569 -0.666846 0.693852" quat="0.0951707 0.200277 0.124797 -0.967087" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.105852 0.0430071 0.001" pos="-0.15257 -0.185328 0.448857" quat="0.685518 -0.168966 0.305172 0.639051" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.12072 0.05 0.001" pos="-0.325686 -0.511069 0.823855" quat="0.543336 0.254192 -0.109781 0.79254" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.111383 0.0414796 0.001" pos="-0.158553 -0.860903 0.763178" quat="0.699741 -0.366361 -0.122334 -0.600979" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.086184 0.0380637 0.001" pos="0.173708 -0.457247 0.901582" quat="0.829243 0.146387 -0.217174 0.493722" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.109288 0.0440345 0.001" pos="0.329313 -0.357672 0.671165" quat="0.763084 0.333462 0.246994 0.495479" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0592552 0.024622 0.001" pos="-0.267653 -0.732852 0.697001" quat="0.292359 -0.0603627 -0.17095 0.938967" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0911172 0.0287835 0.001" pos="0.0372772 -0.23898 0.637851" quat="0.914482 -0.0760816 -0.370299 0.144268" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0451716 0.0173635 0.001" pos="0.140845 -0.838094 0.630351" quat="0.585801 -0.179959 0.183375 -0.768652" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0638915 0.0271859 0.001" pos="-0.156042 -0.221085 0.471821" quat="0.61017 -0.321502 0.189547 0.698857" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0895767 0.0364488 0.001" pos="0.361829 -0.444091 0.607512" quat="0.894435 0.155224 0.413129 0.0722197" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0485967 0.0196946 0.001" pos="-0.221807 -0.770164 0.634567" quat="0.0077267 0.351852 -0.270011 -0.896234" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0950031 0.0313509 0.001" pos="0.236955 -0.561174 0.836315" quat="0.963679 0.226091 0.0346159 -0.137867" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0704265 0.0302181 0.001" pos="-0.199039 -0.261493 0.469035" quat="0.126989 -0.210327 0.36405 0.898389" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0688007 0.0302748 0.001" pos="-0.273161 -0.723877 0.717622" quat="0.342415 0.10703 0.00386602 0.933425" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.107083 0.0322227 0.001" pos="-0.300605 -0.612922 0.701904" quat="0.404712 0.37742 0.360719 0.750762" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0421022 0.015 0.001" pos="0.199116 -0.707471 0.619917" quat="0.918915 -0.356277 0.0653918 0.156161" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0652806 0.0272001 0.001" pos="-0.0901165 -0.238085 0.499428" quat="0.177631 -0.269512 -0.106983 0.940407" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0633146 0.0207643 0.001" pos="-0.117434 -0.235124 0.619894" quat="0.642852 0.426012 -0.305193 0.55867" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0470016 0.0166302 0.001" pos="0.0942332 -0.741574 0.701527" quat="0.316534 0.449184 -0.10983 0.828238" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0572348 0.0183206 0.001" pos="-0.19489 -0.276634 0.583755" quat="0.00345114 0.452236 0.0255999 0.891524" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0617866 0.0219663 0.001" pos="-0.0551513 -0.763666 0.723975" quat="0.980307 -0.0388858 -0.192029 -0.0247371" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.102013 0.0328586 0.001" pos="-0.198817 -0.29282 0.428474" quat="-0.0566029 -0.418269 -0.251098 0.87109" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0581087 0.0192887 0.001" pos="-0.262382 -0.683091 0.740786" quat="0.463498 0.234314 0.0541822 0.852837" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0918735 0.0344526 0.001" pos="-0.279312 -0.725858 0.727579" quat="0.441971 0.125918 0.128524 -0.878799" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0868937 0.037108 0.001" pos="0.0431019 -0.581186 0.89478" quat="0.357096 -0.134745 0.00327987 -0.924292" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.113791 0.05 0.001" pos="-0.247165 -0.771444 0.797861" quat="0.117138 0.171055 -0.198565 0.957909" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.099842 0.0304476 0.001" pos="-0.143297 -0.720553 0.812886" quat="0.904327 0.111146 -0.262207 -0.317943" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.101199 0.0395479 0.001" pos="-0.205852 -0.742442 0.801771" quat="0.448104 0.4995 -0.358696 0.648876" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0442012 0.0155259 0.001" pos="-0.191975 -0.774348 0.749244" quat="0.889113 0.140566 -0.361446 -0.243055" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0477922 0.0161447 0.001" pos="-0.210938 -0.687658 0.80148" quat="0.856154 -0.175168 -0.305477 -0.378155" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0401723 0.0157003 0.001" pos="0.12072 -0.821248 0.676662" quat="0.39939 -0.460858 0.573838 -0.546633" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.116905 0.0357843 0.001" pos="-0.242749 -0.791138 0.574227" quat="0.150044 0.368415 -0.0985526 -0.912165" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0789367 0.0355065 0.001" pos="-0.0958913 -0.234869 0.44172" quat="0.578549 -0.318417 0.334629 0.672247" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.105786 0.0403771 0.001" pos="0.313802 -0.426465 0.798044" quat="0.753851 -0.0394663 -0.599948 0.264981" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0653076 0.0271224 0.001" pos="-0.0817918 -0.834742 0.639529" quat="0.885312 -0.0122287 0.227919 -0.405126" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0429512 0.0157967 0.001" pos="-0.223405 -0.766014 0.674956" quat="0.683841 -0.103954 -0.276947 -0.666974" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0860313 0.0269587 0.001" pos="-0.145364 -0.741629 0.756946" quat="0.714788 -0.0649921 -0.694333 -0.0525036" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.103563 0.0344171 0.001" pos="0.107116 -0.830151 0.63599" quat="0.578575 -0.171086 0.168284 -0.779527" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0788374 0.0309141 0.001" pos="-0.119174 -0.89019 0.643113" quat="0.69858 0.275519 0.171467 -0.63771" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0541512 0.0167201 0.001" pos="0.135343 -0.838759 0.665851" quat="0.459874 -0.310653 0.0259786 -0.831466" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0682133 0.0224927 0.001" pos="-0.280181 -0.804166 0.69281" quat="0.399906 0.175569 -0.0571423 -0.897767" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.11966 0.0495138 0.001" pos="0.0141438 -0.80114 0.728432" quat="-0.0174277 -0.335466 0.416499 -0.8448" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.107937 0.0339652 0.001" pos="0.212035 -0.446471 0.831703" quat="0.967706 -0.0273568 -0.11111 0.224614" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.110142 0.0375893 0.001" pos="-0.237284 -0.759751 0.804592" quat="0.183155 0.18865 -0.234205 0.935956" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0934032 0.0374253 0.001" pos="0.1432 -0.408768 0.849346" quat="0.80073 -0.192758 -0.352217 0.444543" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0978427 0.0359069 0.001" pos="0.038606 -0.189102 0.55294" quat="0.766954 0.489232 0.282778 0.30409" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.096665 0.0349984 0.001" pos="-0.19012 -0.709985 0.780112" quat="0.388654 0.257973 -0.249897 0.848498" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.104681 0.037221 0.001" pos="0.224384 -0.543655 0.842504" quat="0.92281 -0.353813 0.0453776 -0.145531" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0439017 0.015 0.001" pos="-0.237332 -0.800904 0.711686" quat="0.651457 0.0494643 -0.0111901 -0.756989" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0988124 0.0355184 0.001" pos="-0.253468 -0.753789 0.715704" quat="0.638138 0.0799608 0.12462 -0.75555" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.087892 0.0340596 0.001" pos="0.0941492 -0.843285 0.657441" quat="0.382813 -0.402467 0.214161 -0.803498" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0514745 0.0163505 0.001" pos="-0.248572 -0.737762 0.73484" quat="0.735812 -0.151576 -0.590446 -0.294921" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0881217 0.0320122 0.001" pos="0.109124 -0.814963 0.648958" quat="0.409144 -0.411155 0.460256 -0.672099" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0652177 0.0214114 0.001" pos="0.146602 -0.798313 0.610427" quat="0.7024 -0.112553 0.30584 -0.632794" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.107997 0.036764 0.001" pos="0.0800084 -0.86888 0.644169" quat="0.574733 0.144325 -0.255698 -0.763852" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0429294 0.0179189 0.001" pos="-0.245078 -0.623062 0.808724" quat="0.528528 0.451859 -0.224967 0.682548" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0828599 0.0305369 0.001" pos="0.362232 -0.396212 0.69174" quat="0.864291 0.0278824 0.0647668 0.498026" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.114518 0.0485923 0.001" pos="-0.384776 -0.550291 0.703723" quat="0.32152 -0.14705 0.170811 0.919687" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.112675 0.0448014 0.001" pos="-0.137141 -0.237436 0.509971" quat="0.245173 -0.145893 0.193211 0.938762" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0576398 0.0173297 0.001" pos="0.0986998 -0.771524 0.61065" quat="0.580151 0.632844 -0.313913 -0.405453" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0555533 0.0176104 0.001" pos="-0.0940821 -0.224456 0.467121" quat="0.801309 -0.20814 0.237415 0.508149" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.119305 0.0366704 0.001" pos="0.363304 -0.405449 0.611311" quat="0.86379 -0.285434 0.171885 0.377954" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0842752 0.0296985 0.001" pos="0.197692 -0.838862 0.644451" quat="0.802426 0.415444 -0.0346376 -0.426988" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.104583 0.0361214 0.001" pos="0.396856 -0.404107 0.651657" quat="0.892699 -0.130424 0.189083 0.387719" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0840721 0.0278511 0.001" pos="0.0587816 -0.842378 0.650653" quat="0.468302 -0.0783606 0.0026876 -0.880083" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0654214 0.0260515 0.001" pos="0.360353 -0.52983 0.658731" quat="0.866536 0.244283 0.17074 -0.400362" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.111697 0.0447668 0.001" pos="-0.285857 -0.834267 0.61803" quat="0.152496 0.410265 -0.240992 -0.866227" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0615724 0.0215218 0.001" pos="-0.200408 -0.807554 0.685624" quat="0.707546 0.223956 -0.261108 -0.617289" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0492563 0.0192645 0.001" pos="0.143903 -0.834435 0.677085" quat="0.513971 -0.204959 -0.285125 -0.782642" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.104951 0.032926 0.001" pos="0.0903989 -0.855436 0.673993" quat="0.493544 -0.25082 -0.116936 -0.824517" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0492896 0.0203646 0.001" pos="-0.170184 -0.811397 0.692428" quat="0.400684 0.0244643 0.13418 -0.906007" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0413478 0.016749 0.001" pos="-0.244135 -0.79646 0.70803" quat="0.571429 0.191386 -0.150543 -0.783694" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0824192 0.0359334 0.001" pos="-0.270217 -0.679599 0.575369" quat="0.189511 -0.265963 0.0243076 0.944859" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0437856 0.0170185 0.001" pos="-0.238892 -0.666972 0.71156" quat="0.610923 0.00816542 -0.0627591 -0.789156" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.123767 0.0488255 0.001" pos="0.146264 -0.910947 0.588547" quat="0.675967 0.153038 0.0213432 -0.72055" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.106303 0.0458185 0.001" pos="-0.22555 -0.82975 0.785627" quat="-0.0268281 -0.33991 0.0878368 -0.935963" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0842616 0.028983 0.001" pos="0.110202 -0.74898 0.721002" quat="0.134799 -0.556385 0.059931 -0.817724" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0860499 0.0380008 0.001" pos="0.0692888 -0.695852 0.689962" quat="0.495723 0.310199 -0.368735 0.722544" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.071493 0.0285371 0.001" pos="0.0383342 -0.24242 0.501584" quat="0.918161 -0.0357523 0.163331 0.3592" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0927518 0.036554 0.001" pos="-0.183356 -0.265325 0.617642" quat="0.143758 0.528631 -0.0108006 0.83652" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.114943 0.0488716 0.001" pos="0.364406 -0.368031 0.752169" quat="0.740335 -0.340494 -0.428995 0.389782" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0699464 0.0212361 0.001" pos="0.100782 -0.81927 0.555012" quat="0.664062 0.192649 0.339363 -0.637762" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0912935 0.0345693 0.001" pos="0.0373859 -0.556633 0.881874" quat="0.0893592 -0.284556 0.222626 -0.92816" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.124092 0.0452091 0.001" pos="-0.0649918 -0.684262 0.692979" quat="0.115812 0.213145 0.146339 0.959032" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0499616 0.0150989 0.001" pos="-0.00550199 -0.721973 0.638644" quat="0.0189416 -0.0174798 -0.184904 -0.982419" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0476208 0.0176127 0.001" pos="0.165636 -0.768513 0.623252" quat="0.9802 -0.165298 -0.0584406 -0.0920316" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0444363 0.015 0.001" pos="-0.134694 -0.229239 0.52529" quat="0.228246 -0.122328 -0.464317 0.846965" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0580221 0.0188763 0.001" pos="-0.241785 -0.773286 0.611571" quat="0.476477 0.121121 0.0847944 -0.866665" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0968409 0.0435046 0.001" pos="0.0353011 -0.437305 0.871702" quat="0.221718 0.368541 0.268148 0.862041" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0472413 0.0203152 0.001" pos="0.193169 -0.740769 0.598218" quat="0.931636 0.117956 0.278411 -0.201562" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.105639 0.0379023 0.001" pos="0.0945628 -0.864963 0.615069" quat="0.640696 0.168645 -0.164016 -0.730867" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0774425 0.0243704 0.001" pos="-0.213818 -0.760996 0.741105" quat="0.0120892 0.175493 0.20036 0.963801" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0542428 0.0221457 0.001" pos="-0.194304 -0.76271 0.757829" quat="0.492821 0.504171 -0.45432 0.544547" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0503263 0.0188581 0.001" pos="0.0928519 -0.564667 0.763489" quat="0.641999 -0.0154488 0.054089 -0.764639" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.065551 0.0240834 0.001" pos="-0.202566 -0.301179 0.47518" quat="-0.00936771 0.302448 -0.190044 -0.933981" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.066919 0.0202545 0.001" pos="-0.00257157 -0.230831 0.605166" quat="0.683724 0.423043 -0.284998 0.521854" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0698674 0.0212455 0.001" pos="-0.168506 -0.710716 0.758869" quat="0.856962 -0.00656418 -0.0956847 -0.506377" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0796111 0.0340361 0.001" pos="-0.146515 -0.267559 0.42523" quat="0.36686 -0.413567 0.328289 0.7659" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.053199 0.0217475 0.001" pos="0.352739 -0.541529 0.698907" quat="0.852338 -0.02294 0.0588163 -0.519167" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.118319 0.0447475 0.001" pos="-0.155932 -0.262944 0.532138" quat="0.118897 -0.083496 -0.0493249 0.988159" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.07934 0.0266928 0.001" pos="-0.037983 -0.745976 0.642539" quat="0.0882845 0.014548 0.252082 -0.96356" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.11784 0.0433675 0.001" pos="0.145547 -0.668892 0.761426" quat="0.627775 0.384452 -0.121112 0.665903" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.115539 0.0468504 0.001" pos="0.304695 -0.446842 0.813303" quat="0.744076 0.0345009 -0.635985 0.201701" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0770029 0.027434 0.001" pos="0.125387 -0.861787 0.619705" quat="0.621558 -0.040803 0.0390781 -0.781328" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.097544 0.0327491 0.001" pos="-0.207938 -0.568539 0.838779" quat="0.613894 0.378974 -0.213512 0.65873" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0777221 0.0267802 0.001" pos="-0.286379 -0.700831 0.794585" quat="0.652088 -0.240337 -0.107942 -0.710893" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0814211 0.0272922 0.001" pos="0.131061 -0.717526 0.728486" quat="-0.082223 0.647367 0.124831 0.747378" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0613934 -0.324386 0.3" quat="0.955431 0 0 -0.295215" material="board"/>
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
    <body name="avocado" pos="0.0486066 -0.364386 0.544818" quat="0.998978 -0.0360776 0.0272411 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0218573 0.0218573 0.0319212" pos="0 0 -0.00730853" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0166278 0.0166278 0.0296185" pos="0 0 0.00961121" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0372297 -0.000177105 -0.00111978 0.0540842" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000177105 -0.00111978 0.0540842 -0.000708419 -0.00447911 0.0709386" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.000708419 -0.00447911 0.0709386 -0.00159394 -0.010078 0.0877931" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0513241 -0.0308464 0.554361" xyaxes="-0.999967 0.00814721 0 -0.000233014 -0.0285995 0.999591" fovy="69.4"/>
  </worldbody>
</mujoco>
