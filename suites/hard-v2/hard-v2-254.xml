<mujoco model="hard-v2-254">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.255426" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.255426 0.0247285 -0.594063 0.374351" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0247285 -0.594063 0.374351 -0.0141156 -0.666113 0.419113" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0141156 -0.666113 0.419113 -0.030412 -0.733464 0.412662" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0141156 -0.666113 0.419113 -0.0223931 -0.730279 0.416421" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.0141156 -0.666113 0.419113 -0.0379257 -0.722124 0.422353" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0247285 -0.594063 0.374351 0.0921405 -0.652927 0.424801" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.0921405 -0.652927 0.424801 0.125068 -0.717111 0.432362" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="0.0921405 -0.652927 0.424801 0.107032 -0.708204 0.465035" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.255426 0.0741367 -0.514452 0.455368" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.0741367 -0.514452 0.455368 0.124024 -0.427038 0.582764" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.124024 -0.427038 0.582764 0.131746 -0.396397 0.683894" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.124024 -0.427038 0.582764 0.191676 -0.401092 0.675546" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.124024 -0.427038 0.582764 0.168988 -0.404445 0.687228" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.0741367 -0.514452 0.455368 0.08646 -0.447081 0.562478" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.08646 -0.447081 0.562478 0.121545 -0.421675 0.637266" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.08646 -0.447081 0.562478 0.133428 -0.388827 0.627925" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.0741367 -0.514452 0.455368 0.154 -0.56962 0.585941" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.154 -0.56962 0.585941 0.194079 -0.562645 0.677313" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.154 -0.56962 0.585941 0.17694 -0.565553 0.706411" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.255426 0.0292052 -0.427807 0.434423" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.0292052 -0.427807 0.434423 0.103767 -0.379025 0.557153" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.103767 -0.379025 0.557153 0.122234 -0.309043 0.625633" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.103767 -0.379025 0.557153 0.127578 -0.365283 0.652164" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="0.0292052 -0.427807 0.434423 0.119918 -0.398411 0.539644" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.119918 -0.398411 0.539644 0.159598 -0.327764 0.611621" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.119918 -0.398411 0.539644 0.205444 -0.338102 0.579123" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="0.0292052 -0.427807 0.434423 0.101354 -0.334271 0.526045" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.101354 -0.334271 0.526045 0.12575 -0.243391 0.552456" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.101354 -0.334271 0.526045 0.108966 -0.282605 0.614875" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.012" fromto="0.01 -0.5 0.255426 -0.0738203 -0.491596 0.504535" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="-0.0738203 -0.491596 0.504535 -0.164538 -0.529561 0.658408" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.164538 -0.529561 0.658408 -0.263302 -0.570646 0.739596" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.164538 -0.529561 0.658408 -0.224171 -0.500275 0.760434" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="-0.0738203 -0.491596 0.504535 -0.122489 -0.514047 0.663364" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="-0.122489 -0.514047 0.663364 -0.199383 -0.553217 0.74507" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="-0.122489 -0.514047 0.663364 -0.188489 -0.522142 0.744458" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="-0.0738203 -0.491596 0.504535 -0.187095 -0.507628 0.649617" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.187095 -0.507628 0.649617 -0.264917 -0.463699 0.745145" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="-0.187095 -0.507628 0.649617 -0.221743 -0.498565 0.758766" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.003" fromto="0.01 -0.5 0.255426 0.00855878 -0.357979 0.703621" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.041974 0.0160433 0.001" pos="0.148197 -0.307988 0.647473" quat="0.776673 -0.490987 -0.133623 -0.371289" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0658795 0.0207004 0.001" pos="0.0801011 -0.304836 0.677336" quat="0.45348 0.0291553 -0.288979 0.842613" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0509118 0.0214426 0.001" pos="-0.30496 -0.419737 0.716715" quat="0.377564 -0.231701 0.0211833 0.896276" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0876634 0.0380284 0.001" pos="0.283186 -0.377046 0.635701" quat="0.935205 -0.266587 0.158894 0.170518" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0590906 0.0187754 0.001" pos="0.233257 -0.37086 0.672032" quat="0.846448 0.466096 0.206104 0.154277" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.116167 0.0497519 0.001" pos="-0.260846 -0.569343 0.631231" quat="0.067046 0.300219 -0.292865 -0.90532" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0440354 0.015 0.001" pos="-0.271823 -0.529237 0.775137" quat="0.554174 0.233235 -0.336551 0.724725" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0919697 0.0310555 0.001" pos="-0.183379 -0.403387 0.755039" quat="0.835363 0.130723 -0.223729 0.484794" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0863934 0.0335833 0.001" pos="0.279229 -0.332309 0.50982" quat="0.824482 -0.429049 0.311989 0.197" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.105609 0.0319844 0.001" pos="0.0966824 -0.785623 0.342013" quat="0.624905 0.104747 0.492307 -0.596788" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0481298 0.0163621 0.001" pos="0.229798 -0.420583 0.682017" quat="0.990116 0.0359396 0.0369525 -0.130432" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0856524 0.0378885 0.001" pos="0.246961 -0.338564 0.494092" quat="0.812383 0.413594 0.399264 -0.0977844" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.117199 0.0361771 0.001" pos="0.235266 -0.321379 0.666716" quat="0.940356 -0.111572 -0.0409698 0.318753" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.105838 0.0356098 0.001" pos="-0.137487 -0.729483 0.363204" quat="0.117148 0.235223 0.154952 -0.952332" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.11461 0.0396304 0.001" pos="-0.177545 -0.412543 0.803849" quat="0.707471 0.0731879 -0.32235 0.624675" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0539363 0.0170416 0.001" pos="0.130829 -0.477065 0.67724" quat="0.749803 0.0716042 -0.433898 -0.49437" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.092143 0.0341494 0.001" pos="0.265002 -0.319386 0.595372" quat="0.944468 -0.317437 0.0575733 0.062444" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0849658 0.0277261 0.001" pos="0.149896 -0.314615 0.568366" quat="0.78121 -0.104649 0.235852 0.568448" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0584236 0.024898 0.001" pos="0.198008 -0.270369 0.557829" quat="0.622497 -0.301992 -0.133077 0.70964" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0472384 0.0205334 0.001" pos="-0.00766931 -0.772909 0.441822" quat="0.827973 -0.239851 -0.0425795 -0.505093" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0806635 0.0246644 0.001" pos="0.117585 -0.600986 0.708591" quat="0.139103 -0.390806 0.162063 -0.895353" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0672201 0.0255436 0.001" pos="0.223138 -0.512152 0.64043" quat="0.92528 0.0932537 -0.00549982 0.3676" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0523681 0.0214203 0.001" pos="0.178626 -0.313126 0.545665" quat="0.855153 0.188255 0.373607 0.306091" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0552376 0.0192275 0.001" pos="-0.209703 -0.546661 0.811152" quat="0.69294 -0.350464 -0.222989 -0.589309" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.091429 0.0304187 0.001" pos="-0.207912 -0.397815 0.763529" quat="0.736565 0.0903273 0.0027746 0.670302" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0616003 0.0234964 0.001" pos="0.128748 -0.503959 0.657762" quat="0.522408 -0.0557433 -0.383779 0.759406" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.114433 0.0387772 0.001" pos="-0.15487 -0.657261 0.80789" quat="0.732145 -0.36867 -0.0438998 -0.571068" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.107338 0.0355922 0.001" pos="-0.00172029 -0.249512 0.589851" quat="0.215686 0.124045 0.240807 0.938139" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0986453 0.0363531 0.001" pos="0.205881 -0.310335 0.680341" quat="0.908279 0.0345905 0.0330388 0.415622" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0689831 0.029058 0.001" pos="0.0760139 -0.335229 0.623264" quat="0.485902 0.0365885 -0.104901 0.866924" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0714175 0.0234606 0.001" pos="0.178276 -0.434521 0.683273" quat="0.865742 -0.150212 -0.33035 -0.344668" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0441865 0.0162192 0.001" pos="0.0763342 -0.361767 0.68157" quat="0.129662 0.224241 -0.380799 0.887635" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0964141 0.0335612 0.001" pos="0.216193 -0.253975 0.624658" quat="0.988982 -0.0558966 -0.0515732 0.127002" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0498379 0.0152609 0.001" pos="0.2318 -0.613407 0.674517" quat="0.861145 -0.270102 0.0942636 -0.420224" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0662549 0.0277406 0.001" pos="-0.271191 -0.551076 0.714918" quat="0.248449 -0.0105789 0.143269 -0.957933" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0674059 0.025016 0.001" pos="0.16688 -0.434205 0.674429" quat="0.832288 -0.213922 -0.0311125 -0.510456" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0612589 0.0222031 0.001" pos="0.015575 -0.748924 0.390793" quat="0.732324 0.47899 -0.0482456 -0.481604" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.065316 0.0293787 0.001" pos="-0.227867 -0.402377 0.775666" quat="0.735998 0.400076 -0.00954024 0.546036" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0522276 0.0212444 0.001" pos="0.0535017 -0.715492 0.494904" quat="0.236769 -0.271063 -0.214354 -0.908029" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.123433 0.0497809 0.001" pos="-0.318481 -0.474175 0.661775" quat="0.289479 0.032117 0.451541 0.843375" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.12475 0.0410624 0.001" pos="0.0342474 -0.271709 0.689804" quat="0.382687 0.168507 -0.0437677 0.907326" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.118786 0.05 0.001" pos="0.157134 -0.170952 0.444974" quat="0.65074 -0.44155 0.225066 0.575253" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.116175 0.0482757 0.001" pos="-0.203223 -0.449483 0.859056" quat="0.80935 0.274378 -0.466361 0.228423" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0455359 0.0167763 0.001" pos="-0.217701 -0.595402 0.709644" quat="0.442095 0.262145 -0.0491555 -0.856397" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.110597 0.037272 0.001" pos="0.233588 -0.454631 0.722564" quat="0.803324 0.283191 0.1011 0.514055" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0947664 0.039437 0.001" pos="0.251831 -0.323655 0.562341" quat="0.96539 -0.193697 0.113061 0.133116" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0550519 0.0233289 0.001" pos="0.0562161 -0.399788 0.639426" quat="0.230556 0.311954 0.0941705 0.916875" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0570949 0.0229153 0.001" pos="0.123428 -0.457431 0.718578" quat="0.592419 -0.306942 -0.0859749 -0.739888" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.105403 0.043312 0.001" pos="0.237333 -0.671916 0.694831" quat="0.814537 0.164402 -0.222659 -0.509827" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0580722 0.0217095 0.001" pos="0.0740111 -0.307533 0.680513" quat="0.126835 0.392362 -0.256279 0.874234" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0535885 0.0231305 0.001" pos="-0.218847 -0.566235 0.741394" quat="0.625514 -0.199715 -0.00981547 -0.754155" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0446721 0.0159505 0.001" pos="0.123361 -0.564995 0.732674" quat="0.037086 0.222893 -0.139436 0.964106" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.10635 0.0400959 0.001" pos="0.259177 -0.65294 0.721949" quat="0.865658 -0.301043 0.0567677 -0.395964" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0401744 0.0157437 0.001" pos="-0.18937 -0.543064 0.756882" quat="0.841091 0.049628 -0.317997 -0.434719" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0909482 0.0373891 0.001" pos="0.136136 -0.245477 0.556755" quat="0.653435 -0.0340724 0.251196 0.713276" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.116317 0.0486476 0.001" pos="0.108558 -0.156305 0.578927" quat="0.684572 -0.172642 0.02142 0.707882" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0845988 0.0347034 0.001" pos="0.217935 -0.323618 0.647738" quat="0.973329 -0.078962 0.00535836 0.215329" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0443005 0.0153245 0.001" pos="0.191765 -0.456214 0.662286" quat="0.743271 0.519365 -0.317652 -0.277318" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0961566 0.0317363 0.001" pos="0.270335 -0.440753 0.670447" quat="0.95888 -0.234983 0.0684023 -0.143711" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0431354 0.015503 0.001" pos="0.16542 -0.352585 0.575648" quat="0.978965 0.184693 -0.00305171 0.0866442" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0819475 0.0332673 0.001" pos="-0.244819 -0.629388 0.705924" quat="0.490565 0.158158 0.13893 -0.845595" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0463148 0.0150672 0.001" pos="-0.183475 -0.519523 0.796368" quat="0.868287 -0.115293 -0.43799 -0.202363" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0829352 0.0254836 0.001" pos="0.038472 -0.354107 0.681599" quat="0.0973323 0.24191 -0.095979 0.960622" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0686864 0.030693 0.001" pos="-0.199675 -0.44692 0.779386" quat="0.658079 -0.00996109 -0.327376 0.67798" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.044896 0.0195409 0.001" pos="-0.13092 -0.580933 0.705961" quat="0.785327 0.0681145 -0.242389 -0.565571" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.109691 0.0442193 0.001" pos="-0.306826 -0.41403 0.724764" quat="0.409052 -0.0325913 0.279774 0.867952" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0741958 0.028223 0.001" pos="-0.0964303 -0.756075 0.480495" quat="0.261802 -0.32172 -0.140066 -0.899076" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0839363 0.0252806 0.001" pos="-0.032201 -0.800485 0.485438" quat="0.660227 -0.120558 -0.416283 -0.613412" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0954169 0.0360151 0.001" pos="-0.285199 -0.584442 0.685534" quat="0.262979 0.161029 0.444125 -0.841228" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0972983 0.0384188 0.001" pos="-0.317678 -0.653881 0.687384" quat="0.393236 0.32134 -0.107297 -0.854747" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0625716 0.0204874 0.001" pos="0.0153652 -0.779882 0.454661" quat="0.850261 -0.120366 -0.222257 -0.461704" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.105006 0.0440269 0.001" pos="-0.146409 -0.475859 0.848515" quat="0.599943 0.68122 -0.1831 0.377469" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.063013 0.018924 0.001" pos="-0.317784 -0.589716 0.689718" quat="0.203178 0.277258 0.184861 -0.920692" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0837143 0.0264905 0.001" pos="0.143657 -0.475867 0.704386" quat="0.596515 -0.0637215 -0.312165 0.736656" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0679656 0.0238059 0.001" pos="0.229171 -0.336633 0.65801" quat="0.796022 -0.11819 -0.589201 -0.0722628" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0639129 0.0263397 0.001" pos="0.135982 -0.290448 0.63832" quat="0.749573 -0.147941 -0.168261 0.622849" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0720648 0.0318784 0.001" pos="-0.166785 -0.617854 0.793441" quat="0.602104 -0.569804 0.0643967 -0.555561" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0489376 0.0219936 0.001" pos="0.170159 -0.420966 0.668927" quat="0.845528 0.272221 -0.432209 -0.155481" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.119051 0.036167 0.001" pos="0.223739 -0.27143 0.664162" quat="0.778675 -0.115143 -0.0365084 0.61569" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0958411 0.0326034 0.001" pos="-0.294483 -0.420253 0.729801" quat="0.34831 -0.248 -0.226401 0.875168" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0501049 0.0162488 0.001" pos="0.088526 -0.735444 0.410699" quat="0.520711 0.375867 -0.0343538 -0.76577" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.110855 0.0413213 0.001" pos="0.242979 -0.447729 0.622981" quat="0.993342 0.034477 0.0418336 -0.101655" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.119324 0.05 0.001" pos="0.232713 -0.420595 0.648147" quat="0.859023 -0.346024 -0.213506 -0.311065" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.1017 0.0347234 0.001" pos="0.0509115 -0.208334 0.483757" quat="0.464385 -0.132587 0.270451 0.832841" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0804943 0.0337447 0.001" pos="0.127582 -0.638356 0.743596" quat="0.295434 -0.392793 0.381706 -0.782773" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0775159 0.0249698 0.001" pos="-0.270601 -0.542129 0.70681" quat="0.0756586 0.224729 -0.157942 -0.958555" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.100302 0.0325946 0.001" pos="0.28197 -0.318655 0.495098" quat="0.912046 0.00474925 0.399977 0.0903782" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.116449 0.0395623 0.001" pos="0.116153 -0.284235 0.560139" quat="0.696115 -0.0667976 0.194815 0.687757" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0694068 0.0236858 0.001" pos="0.241602 -0.512176 0.710465" quat="0.930919 0.136788 0.0110712 0.338462" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.109891 0.0454947 0.001" pos="0.160056 -0.681032 0.57051" quat="0.784074 -0.323571 -0.518275 -0.109183" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0978847 0.0347057 0.001" pos="0.280573 -0.406962 0.670334" quat="0.975846 -0.204861 0.0757413 0.00447563" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.101013 0.031795 0.001" pos="0.223284 -0.46042 0.722481" quat="0.834007 -0.0645712 -0.124361 0.533664" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.119139 0.0393737 0.001" pos="0.124605 -0.281248 0.614588" quat="0.692504 -0.106994 -0.0700161 0.709991" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0580678 0.0239202 0.001" pos="0.179374 -0.28399 0.63436" quat="0.989733 -0.0471912 -0.133963 -0.0159653" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0979765 0.0408701 0.001" pos="0.0415902 -0.193749 0.600424" quat="0.446083 0.0593388 0.239591 0.860282" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.108527 0.0450733 0.001" pos="0.164935 -0.308878 0.613171" quat="0.785681 -0.245536 -0.057708 0.564878" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.075999 0.0298851 0.001" pos="-0.34361 -0.458507 0.703125" quat="0.0185928 -0.211242 -0.110088 0.971036" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0760849 0.02314 0.001" pos="-0.259457 -0.433718 0.714535" quat="0.474284 -0.0699022 0.127408 0.868295" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0801212 0.0343107 0.001" pos="0.102505 -0.464133 0.709005" quat="0.476869 -0.144227 -0.502118 -0.706875" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0871666 0.0279002 0.001" pos="0.198066 -0.256335 0.585712" quat="0.928318 0.121353 0.22433 0.270509" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.110863 0.0428297 0.001" pos="0.0954774 -0.275897 0.681485" quat="0.522781 0.287436 0.40064 0.695391" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0949089 0.0385187 0.001" pos="0.238808 -0.265537 0.503617" quat="0.806904 -0.026154 0.412002 0.422464" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.102453 0.0354036 0.001" pos="0.0396361 -0.163812 0.55929" quat="0.248074 0.268085 0.626655 0.6884" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.114093 0.0391518 0.001" pos="0.237188 -0.425504 0.58994" quat="0.994507 0.0492459 0.0915455 0.0122726" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.116783 0.0429674 0.001" pos="0.286599 -0.424139 0.591895" quat="0.941213 0.195219 -0.155618 -0.227577" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0576917 0.0182661 0.001" pos="0.212926 -0.332683 0.646002" quat="0.772203 0.0810641 -0.609738 0.159217" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0891678 0.0279363 0.001" pos="-0.0920029 -0.748664 0.335559" quat="0.0593859 0.434657 -0.160327 -0.884218" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0656591 0.0211388 0.001" pos="-0.0774783 -0.754834 0.364825" quat="0.179106 0.3523 -0.0165492 -0.91844" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.106023 0.036041 0.001" pos="0.0637708 -0.347018 0.71761" quat="0.196272 0.416836 -0.0033433 0.887533" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.106188 0.0386814 0.001" pos="0.253829 -0.485108 0.656125" quat="0.873764 0.317473 0.0850812 0.358482" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.10244 0.0448353 0.001" pos="-0.118216 -0.463989 0.786638" quat="0.897741 0.299222 -0.208863 0.246786" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0688123 0.03059 0.001" pos="0.206564 -0.641318 0.707952" quat="0.822555 -0.134372 -0.0355375 -0.551438" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0718133 0.0321264 0.001" pos="0.245285 -0.405081 0.57084" quat="0.898176 -0.359494 0.0465506 -0.248751" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.092728 0.0288616 0.001" pos="-0.241542 -0.461309 0.737619" quat="0.399776 0.0896832 -0.0722098 0.909352" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0992607 0.0373899 0.001" pos="0.153778 -0.289672 0.574919" quat="0.660846 -0.390299 -0.0272736 0.640472" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.115659 0.0401526 0.001" pos="0.0330912 -0.283094 0.666369" quat="0.272941 0.305949 0.323055 0.852956" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0879503 0.0266801 0.001" pos="0.2395 -0.649849 0.662711" quat="0.875328 0.0947412 -0.11103 -0.460974" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.107379 0.0337265 0.001" pos="0.0542641 -0.319005 0.726009" quat="0.0734917 -0.467192 -0.0622484 -0.878895" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0557215 0.0243307 0.001" pos="0.114387 -0.318314 0.661694" quat="0.0473819 0.442591 0.12755 0.88634" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0840229 0.0321216 0.001" pos="-0.283523 -0.576135 0.774725" quat="0.389994 -0.181002 0.159606 -0.888633" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0504965 0.0206464 0.001" pos="-0.201528 -0.600594 0.7423" quat="0.747216 0.251168 -0.522222 -0.325374" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0779275 0.0283072 0.001" pos="0.0523763 -0.227486 0.569406" quat="0.433999 -0.151503 -0.165487 0.872528" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0755438 0.0302736 0.001" pos="-0.257405 -0.656519 0.73121" quat="0.647011 -0.231932 0.240803 -0.685272" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0955429 0.0329012 0.001" pos="0.207974 -0.273288 0.574962" quat="0.953737 0.0179432 0.159095 0.254467" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.110238 0.0424523 0.001" pos="0.164499 -0.445476 0.652225" quat="0.615898 0.315591 0.163729 0.70304" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0491909 0.0184141 0.001" pos="0.199185 -0.348951 0.678097" quat="0.78731 0.346316 0.267789 0.434163" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0800696 0.0341031 0.001" pos="0.0564639 -0.18063 0.569737" quat="0.365679 -0.043368 -0.350661 0.861066" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0717321 0.0280253 0.001" pos="0.136694 -0.447766 0.66233" quat="0.763911 -0.0182103 -0.22601 -0.604176" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0747948 0.0281637 0.001" pos="0.268144 -0.610431 0.66736" quat="0.95416 0.114093 -0.00134792 -0.276693" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.125605 -0.3248 0.3" quat="0.976772 0 0 -0.214283" material="board"/>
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
    <body name="avocado" pos="-0.0156052 -0.3648 0.600782" quat="0.998004 0.0506489 0.0377227 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0212311 0.0212311 0.025388" pos="0 0 -0.00924425" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0139531 0.0139531 0.0224754" pos="0 0 0.0121568" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0326323 0.00181979 0.0019194 0.0561375" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00181979 0.0019194 0.0561375 0.00727914 0.00767761 0.0796427" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00727914 0.00767761 0.0796427 0.0163781 0.0172746 0.103148" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0217829 -0.0896022 0.561037" xyaxes="-0.995622 -0.0934669 0 -0.011269 0.120039 0.992705" fovy="69.4"/>
  </worldbody>
</mujoco>
