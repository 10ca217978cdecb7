<mujoco model="hard-v2-073">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.292811" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.292811 -0.104126 -0.59677 0.507949" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.104126 -0.59677 0.507949 -0.273601 -0.585052 0.581174" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.273601 -0.585052 0.581174 -0.358483 -0.602112 0.653738" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.273601 -0.585052 0.581174 -0.409713 -0.61389 0.615466" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.104126 -0.59677 0.507949 -0.2487 -0.702399 0.597823" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="-0.2487 -0.702399 0.597823 -0.317496 -0.812482 0.649789" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.2487 -0.702399 0.597823 -0.319876 -0.765123 0.707343" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.292811 0.0214647 -0.648066 0.443166" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00848528" fromto="0.0214647 -0.648066 0.443166 -0.0451811 -0.704392 0.563198" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.006" fromto="-0.0451811 -0.704392 0.563198 -0.128437 -0.694789 0.644027" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.006" fromto="-0.0451811 -0.704392 0.563198 -0.118265 -0.709833 0.644714" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00848528" fromto="0.0214647 -0.648066 0.443166 0.0078994 -0.639476 0.573181" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.0078994 -0.639476 0.573181 0.029894 -0.589599 0.655244" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.0078994 -0.639476 0.573181 -0.0240699 -0.593352 0.650501" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.0078994 -0.639476 0.573181 -0.0225279 -0.618988 0.651243" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.012" fromto="0.01 -0.5 0.292811 0.115577 -0.501503 0.460512" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="0.115577 -0.501503 0.460512 0.244885 -0.473382 0.503237" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="0.244885 -0.473382 0.503237 0.330379 -0.479645 0.526853" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="0.244885 -0.473382 0.503237 0.323694 -0.428053 0.494232" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00848528" fromto="0.115577 -0.501503 0.460512 0.216058 -0.530034 0.53785" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.006" fromto="0.216058 -0.530034 0.53785 0.271761 -0.573576 0.579181" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.006" fromto="0.216058 -0.530034 0.53785 0.267786 -0.577406 0.592806" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.012" fromto="0.01 -0.5 0.292811 -0.0488199 -0.439092 0.489357" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00848528" fromto="-0.0488199 -0.439092 0.489357 -0.158943 -0.402318 0.594619" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="-0.158943 -0.402318 0.594619 -0.20759 -0.412923 0.685519" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="-0.158943 -0.402318 0.594619 -0.198411 -0.371334 0.707322" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00848528" fromto="-0.0488199 -0.439092 0.489357 -0.0327991 -0.384919 0.640438" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.006" fromto="-0.0327991 -0.384919 0.640438 -0.0586913 -0.344629 0.719816" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.006" fromto="-0.0327991 -0.384919 0.640438 0.00485288 -0.333116 0.690428" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.003" fromto="-0.0333643 -0.38683 0.635108 -0.0111644 -0.391971 0.634598" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0528375 0.0210921 0.001" pos="0.00418248 -0.66196 0.69643" quat="0.816657 -0.173036 -0.311662 -0.453868" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.090981 0.0355981 0.001" pos="-0.406255 -0.75157 0.655099" quat="0.0433556 0.124974 0.309568 -0.941631" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.121512 0.0483868 0.001" pos="0.13411 -0.546942 0.585382" quat="0.956988 0.0756042 0.131612 0.247256" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.11648 0.0368822 0.001" pos="-0.395463 -0.738781 0.689545" quat="0.0527868 0.264632 0.0774667 0.959782" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0807152 0.0352778 0.001" pos="-0.120527 -0.789587 0.585947" quat="0.457138 0.217441 -0.281992 -0.815" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0925528 0.0412818 0.001" pos="-0.29795 -0.355512 0.675202" quat="0.279138 -0.0447865 0.0179606 0.959038" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0719727 0.0254977 0.001" pos="-0.123584 -0.376427 0.743288" quat="0.846162 -0.423598 -0.288217 -0.146648" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0769543 0.0248139 0.001" pos="-0.248915 -0.808899 0.728659" quat="0.874612 0.18686 -0.344716 -0.285145" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.100758 0.0363011 0.001" pos="-0.430624 -0.811468 0.625273" quat="0.0332245 -0.101279 0.270599 0.956773" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.117697 0.05 0.001" pos="-0.303108 -0.448318 0.720672" quat="0.230054 -0.204827 0.412677 -0.857216" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0456079 0.0174857 0.001" pos="-0.0669751 -0.749689 0.619823" quat="0.55817 -0.413747 -0.0213352 -0.718891" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0560514 0.0171035 0.001" pos="-0.16196 -0.748783 0.620654" quat="0.412726 0.0282961 0.117993 -0.902737" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0402482 0.0174836 0.001" pos="-0.104425 -0.371211 0.722836" quat="0.214157 -0.0956112 -0.1436 -0.961444" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0838291 0.0334913 0.001" pos="-0.359279 -0.833927 0.56914" quat="0.2405 0.407815 0.000504004 -0.880821" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.116938 0.0366575 0.001" pos="-0.407163 -0.819067 0.563484" quat="-0.0625199 0.31859 -0.509823 -0.796663" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0740521 0.0308791 0.001" pos="-0.256611 -0.861024 0.626429" quat="0.830263 -0.22567 0.193685 -0.471405" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.117553 0.05 0.001" pos="-0.447998 -0.747633 0.681089" quat="0.0735458 -0.0851999 0.119086 0.986484" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0578702 0.0209781 0.001" pos="-0.156435 -0.76652 0.625031" quat="0.394224 0.221996 -0.236173 -0.859958" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.116609 0.0426667 0.001" pos="-0.269736 -0.885374 0.725954" quat="0.678917 -0.479129 0.247488 -0.498254" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0541983 0.0232236 0.001" pos="-0.0768511 -0.632165 0.607187" quat="0.0129578 0.0552535 -0.224526 -0.972814" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0887321 0.0319129 0.001" pos="-0.151072 -0.446928 0.749761" quat="0.82789 0.0234759 -0.403747 -0.388631" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0553926 0.0212369 0.001" pos="0.0362409 -0.308493 0.636037" quat="0.878214 -0.171469 0.250241 0.369754" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0674942 0.0242943 0.001" pos="-0.301359 -0.843417 0.698918" quat="0.681132 0.360785 -0.271306 -0.576442" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0805791 0.0349778 0.001" pos="-0.0551938 -0.611971 0.677594" quat="0.0881234 -0.313549 -0.253048 -0.910982" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0915428 0.0385427 0.001" pos="-0.0822501 -0.650677 0.719941" quat="0.73901 0.288467 -0.340608 0.504617" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.103313 0.0328827 0.001" pos="-0.191869 -0.525518 0.690319" quat="0.700706 -0.160083 -0.00296757 -0.695252" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0596376 0.0225824 0.001" pos="-0.0929824 -0.614731 0.632768" quat="-0.00658192 -0.0811618 -0.593759 0.800512" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0507737 0.022511 0.001" pos="0.0354614 -0.58615 0.635646" quat="0.82735 0.365696 -0.0496556 0.423429" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0472266 0.018547 0.001" pos="-0.338231 -0.555775 0.679214" quat="0.680786 0.0647857 -0.494588 0.536392" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0531345 0.0196127 0.001" pos="0.00642461 -0.541373 0.624123" quat="0.799241 -0.150916 -0.0554418 0.579107" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0438143 0.0190857 0.001" pos="-0.091311 -0.66959 0.669387" quat="0.694099 0.3325 -0.238277 0.592364" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0532543 0.0215554 0.001" pos="-0.445775 -0.631653 0.560305" quat="0.409379 0.261217 0.557321 -0.673474" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0621292 0.0217845 0.001" pos="-0.360922 -0.844243 0.594619" quat="0.342099 0.317487 0.25929 -0.845541" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0945807 0.0323147 0.001" pos="-0.113862 -0.646844 0.658732" quat="0.152916 -0.179156 0.290405 -0.927461" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.102595 0.044208 0.001" pos="-0.201363 -0.268219 0.654367" quat="0.634088 0.128472 0.194301 0.737343" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0726005 0.0320115 0.001" pos="0.0431731 -0.50781 0.627449" quat="0.750165 0.118708 0.2978 0.57834" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.119628 0.05 0.001" pos="-0.0848339 -0.671181 0.769191" quat="0.804172 0.123484 -0.548379 0.193235" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0589535 0.0255392 0.001" pos="-0.094641 -0.607189 0.639858" quat="0.079924 -0.0778154 -0.00450255 0.993749" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0891756 0.0331684 0.001" pos="-0.362329 -0.78901 0.727855" quat="0.14203 0.454742 -0.221593 0.850843" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0596086 0.0200262 0.001" pos="-0.128514 -0.625218 0.664467" quat="0.683302 -0.0289883 -0.274252 0.67605" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.109711 0.0371394 0.001" pos="-0.275802 -0.28996 0.661825" quat="0.392379 -0.0475198 0.110649 0.911887" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.115448 0.05 0.001" pos="-0.142135 -0.654164 0.627694" quat="0.115944 -0.0263872 0.380629 -0.917051" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0513217 0.0156383 0.001" pos="0.0339493 -0.528909 0.631578" quat="0.730953 -0.0665202 0.142077 0.664152" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0480865 0.015 0.001" pos="-0.415216 -0.558774 0.602489" quat="0.414407 -0.0321675 0.00517109 0.909508" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.106028 0.0376341 0.001" pos="-0.272277 -0.896694 0.586834" quat="0.779038 -0.177677 0.391132 -0.456669" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0970039 0.0388157 0.001" pos="0.065722 -0.570226 0.690258" quat="0.823578 -0.433755 -0.350964 0.101981" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.122101 0.05 0.001" pos="-0.211187 -0.770333 0.575519" quat="0.327251 0.039618 0.393913 -0.858003" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0832155 0.0335379 0.001" pos="0.0111385 -0.281036 0.719161" quat="0.906769 -0.0651493 -0.123022 0.397983" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0900717 0.0284194 0.001" pos="-0.0159332 -0.242519 0.647812" quat="0.603952 -0.244838 -0.0234741 0.758119" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0725913 0.0279774 0.001" pos="0.366045 -0.549463 0.492607" quat="0.77673 -0.360285 0.395401 -0.332482" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0739359 0.0255372 0.001" pos="-0.433491 -0.599824 0.606007" quat="-0.0565653 -0.274056 -0.238877 0.929856" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.105248 0.038876 0.001" pos="-0.307412 -0.364401 0.649063" quat="0.212593 -0.0146568 0.301622 0.929308" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0478372 0.0163021 0.001" pos="-0.177059 -0.68309 0.608382" quat="0.0717451 -0.268903 -0.106786 0.954537" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.123374 0.0376327 0.001" pos="0.0418481 -0.415692 0.776778" quat="0.76314 -0.353846 -0.343987 -0.417233" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0490964 0.0205704 0.001" pos="-0.217849 -0.432672 0.587135" quat="0.236685 0.124851 -0.0158421 -0.963401" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.114478 0.05 0.001" pos="-0.0529213 -0.503934 0.618903" quat="0.432791 0.168311 0.337198 0.818939" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.11412 0.0478754 0.001" pos="0.369771 -0.374312 0.563789" quat="0.847066 -0.169547 -0.282848 0.416808" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0660983 0.0262643 0.001" pos="-0.20537 -0.490111 0.674276" quat="0.662879 0.0328939 -0.138233 -0.735119" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0904765 0.030596 0.001" pos="-0.126012 -0.605703 0.635753" quat="0.096442 -0.01207 0.669176 0.73672" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0683099 0.0238736 0.001" pos="0.229369 -0.647062 0.608749" quat="0.50419 0.19418 -0.498291 -0.67808" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.105402 0.0385423 0.001" pos="0.0449298 -0.296098 0.729849" quat="0.92186 -0.198667 -0.232833 0.237685" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0455965 0.0197172 0.001" pos="0.306344 -0.379776 0.488497" quat="0.723273 -0.0406988 0.0532851 0.687299" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0680809 0.0245218 0.001" pos="-0.166282 -0.642223 0.639646" quat="0.450715 -0.0887518 -0.105988 0.881899" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0476982 0.0197386 0.001" pos="-0.356603 -0.658947 0.680145" quat="0.7162 0.0453083 -0.332739 -0.611792" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.101334 0.0379609 0.001" pos="-0.30349 -0.405559 0.685311" quat="0.118494 0.0275266 -0.234786 -0.964405" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0968269 0.0394907 0.001" pos="0.0428035 -0.701624 0.675712" quat="0.763747 -0.347952 -0.209331 -0.501797" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0755422 0.0234019 0.001" pos="-0.046093 -0.537738 0.627226" quat="0.572072 -0.102667 -0.0576115 0.81171" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.111297 0.0411887 0.001" pos="-0.0420143 -0.334771 0.801891" quat="0.179248 0.552875 -0.208755 0.786524" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0936672 0.0406362 0.001" pos="0.049524 -0.388356 0.764067" quat="0.861127 -0.0178438 -0.444361 -0.246343" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0596472 0.0205535 0.001" pos="-0.00135518 -0.621651 0.71498" quat="0.524414 -0.12521 -0.62937 -0.559649" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.122385 0.0391403 0.001" pos="0.309978 -0.344076 0.39803" quat="0.376101 -0.617975 -0.153017 0.673231" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0607076 0.0196185 0.001" pos="0.303558 -0.561375 0.513433" quat="0.931028 -0.17858 0.318084 -0.0108787" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.123835 0.0391203 0.001" pos="-0.474854 -0.582952 0.734102" quat="-0.134264 0.497368 0.424946 0.744325" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.123893 0.0427515 0.001" pos="0.380354 -0.511097 0.409745" quat="0.775055 -0.429482 0.453597 0.0953158" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0669574 0.0254267 0.001" pos="0.0770683 -0.527646 0.629682" quat="0.88752 -0.0103033 0.170742 0.427843" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0504316 0.0194601 0.001" pos="0.0133582 -0.607464 0.701338" quat="0.883285 -0.0199955 -0.451846 -0.123467" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.10537 0.0392658 0.001" pos="-0.418695 -0.659417 0.573893" quat="0.123404 0.366307 -0.430103 -0.815844" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0901589 0.0366561 0.001" pos="-0.437113 -0.625287 0.590947" quat="-0.000334808 0.314611 -0.368514 -0.874767" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0422513 0.015 0.001" pos="-0.114413 -0.724469 0.688353" quat="0.765566 0.0392641 -0.565463 -0.304332" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0958693 0.0400678 0.001" pos="-0.149925 -0.276191 0.701555" quat="0.822651 0.0629637 -0.0570813 0.562159" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0602404 0.0183085 0.001" pos="-0.162758 -0.350051 0.6831" quat="0.769566 0.197495 -0.240777 0.557486" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0476398 0.0164773 0.001" pos="0.280238 -0.544903 0.640756" quat="0.790764 0.119235 -0.484446 0.354666" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0683728 0.0209427 0.001" pos="0.0119486 -0.510092 0.637707" quat="0.622427 -0.0704517 0.0812133 0.775259" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.108809 0.041666 0.001" pos="-0.0796525 -0.584745 0.698356" quat="-0.0493221 0.281302 0.414386 0.86413" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0697773 0.0223276 0.001" pos="0.0131861 -0.645513 0.710591" quat="0.581008 -0.291932 -0.363675 -0.667043" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.122747 0.048937 0.001" pos="-0.00227473 -0.218984 0.717663" quat="0.828927 0.132901 0.0951941 0.534935" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.107218 0.0338573 0.001" pos="-0.313551 -0.442864 0.639805" quat="0.158567 0.0929741 0.234071 -0.954685" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.107499 0.0465631 0.001" pos="-0.00665705 -0.651134 0.754488" quat="0.399928 -0.437294 -0.151091 -0.791204" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.100393 0.0337121 0.001" pos="-0.388458 -0.63573 0.701744" quat="0.312877 -0.473425 -0.20609 -0.797185" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0837274 0.0358232 0.001" pos="0.0569062 -0.627049 0.683202" quat="0.862233 0.278582 -0.414401 0.0849649" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0733901 0.0320299 0.001" pos="-0.197085 -0.655901 0.604176" quat="0.279041 -0.183896 0.201018 0.920821" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0679767 0.028622 0.001" pos="-0.330683 -0.820203 0.728206" quat="0.275742 -0.572524 -0.227388 -0.737887" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.105975 0.0382773 0.001" pos="0.190444 -0.620527 0.65931" quat="0.349749 -0.371177 -0.124982 -0.851048" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0606535 0.0260344 0.001" pos="0.27721 -0.543858 0.656301" quat="0.688753 0.343158 -0.41236 0.487669" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.107335 0.0375802 0.001" pos="-0.446187 -0.601771 0.721124" quat="0.18428 0.498858 -0.230651 0.814851" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.113724 0.0498528 0.001" pos="-0.475139 -0.513594 0.598057" quat="0.410486 -0.0556423 -0.00422639 0.910158" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.106838 0.0362312 0.001" pos="0.0410543 -0.288171 0.74822" quat="0.874957 0.35478 -0.0650225 0.323039" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.111567 0.0345987 0.001" pos="0.110763 -0.299119 0.632022" quat="0.961155 -0.022079 0.228363 0.153441" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0843796 0.0313423 0.001" pos="-0.177593 -0.787002 0.624678" quat="0.443286 0.0707624 0.0854218 -0.889491" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0998886 0.0324921 0.001" pos="0.0649502 -0.551944 0.710168" quat="0.94194 0.0129486 -0.272999 0.195071" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0842375 0.0281045 0.001" pos="-0.0983278 -0.793574 0.684607" quat="0.731441 -0.121585 -0.248442 -0.623287" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0482346 0.0169808 0.001" pos="-0.346445 -0.64602 0.56367" quat="0.560498 -0.0148895 0.441011 -0.700806" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0701233 0.0222797 0.001" pos="0.380436 -0.483863 0.458133" quat="0.871596 -0.185338 0.448863 0.0670192" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.111909 0.035937 0.001" pos="-0.314431 -0.857664 0.623947" quat="0.447085 0.452168 -0.359089 -0.683165" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.121517 0.0372028 0.001" pos="-0.35127 -0.726391 0.703453" quat="0.599381 -0.385079 0.114137 -0.692409" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0953367 0.032402 0.001" pos="-0.0841115 -0.520914 0.598506" quat="0.438445 -0.113275 0.186068 0.87196" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0635507 0.0252483 0.001" pos="0.0158296 -0.639809 0.690341" quat="0.826887 0.0278264 -0.517214 -0.21903" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0919413 0.0313484 0.001" pos="0.31737 -0.329264 0.472446" quat="0.664049 -0.274078 -0.121466 0.684957" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.109761 0.0466922 0.001" pos="-0.166758 -0.39501 0.710386" quat="0.117699 -0.116458 0.239172 -0.956756" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0730351 0.0238592 0.001" pos="0.304918 -0.541976 0.654362" quat="0.829188 -0.027682 -0.521601 0.19903" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.113235 0.0426689 0.001" pos="-0.43221 -0.732054 0.638164" quat="0.592457 0.117618 -0.314903 -0.732118" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.050809 0.016268 0.001" pos="-0.279442 -0.807182 0.668921" quat="0.711832 -0.334604 0.264771 -0.557882" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0516361 0.0182282 0.001" pos="-0.450277 -0.604816 0.563383" quat="0.0983747 -0.431224 0.0464382 0.895663" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.100257 0.0324928 0.001" pos="-0.222354 -0.480757 0.708212" quat="0.557082 -0.11584 -0.212723 -0.794348" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.116813 0.0382224 0.001" pos="-0.205871 -0.538109 0.664611" quat="0.638399 0.153019 -0.266093 -0.705852" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.107377 0.0335211 0.001" pos="0.0402194 -0.623765 0.749724" quat="0.866565 -0.103046 -0.447781 -0.194779" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0643404 0.0275713 0.001" pos="0.390518 -0.465862 0.481051" quat="0.958588 -0.130476 0.118842 -0.223519" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.113768 0.041888 0.001" pos="0.0608574 -0.600374 0.747038" quat="0.904702 -0.106219 -0.405208 -0.0777115" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0595559 0.0181225 0.001" pos="-0.257675 -0.357741 0.687758" quat="0.398519 0.0727558 0.127603 0.905321" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.11157 0.0481616 0.001" pos="-0.280577 -0.461418 0.74129" quat="0.3427 -0.240777 0.226309 -0.879413" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0935329 0.031145 0.001" pos="-0.432092 -0.715776 0.627277" quat="0.596257 -0.0846982 0.007682 -0.798276" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0743696 0.0309121 0.001" pos="-0.405716 -0.766995 0.682835" quat="0.021178 0.136018 0.0716185 -0.987887" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0961489 0.0383395 0.001" pos="0.292873 -0.67249 0.541002" quat="0.721863 0.302936 0.063058 -0.619005" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.104116 0.0352844 0.001" pos="-0.365461 -0.716668 0.666104" quat="0.657201 -0.0371136 -0.0854167 -0.747939" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.117405 0.0388744 0.001" pos="-0.44383 -0.662891 0.50645" quat="0.335754 0.377928 0.192722 -0.84101" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0566139 0.0240414 0.001" pos="-0.394337 -0.649401 0.617978" quat="0.412177 0.163116 0.145418 -0.884509" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.12225 0.0434249 0.001" pos="-0.315062 -0.641218 0.772383" quat="0.744527 -0.265872 -0.485217 -0.373573" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0470258 0.0152325 0.001" pos="-0.352521 -0.838137 0.605491" quat="0.387075 0.260436 0.387588 -0.795061" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0546225 0.0203225 0.001" pos="0.0493648 -0.543688 0.608491" quat="0.612379 -0.557634 -0.206992 0.52076" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0531169 0.0208487 0.001" pos="-0.147035 -0.410458 0.721465" quat="0.888097 -0.0859329 -0.349761 -0.285598" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0737282 0.0329255 0.001" pos="-0.185599 -0.633511 0.614868" quat="0.354333 -0.228766 -0.116773 0.899154" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0874577 0.0363845 0.001" pos="0.0104529 -0.529164 0.620456" quat="0.738951 -0.193195 -0.224255 0.605258" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0565799 0.0192643 0.001" pos="-0.247826 -0.466745 0.666896" quat="0.398011 0.166588 -0.195632 -0.880661" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0942906 0.0285345 0.001" pos="0.0663184 -0.657941 0.732362" quat="0.786826 -0.218047 -0.314153 -0.484425" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0762958 0.0282095 0.001" pos="-0.367297 -0.527193 0.696221" quat="0.626868 0.0233267 -0.426303 0.651735" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.120085 0.0425756 0.001" pos="0.365208 -0.503087 0.646613" quat="0.919216 0.0303975 -0.261851 0.292492" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.107365 0.0326725 0.001" pos="-0.447771 -0.680619 0.710713" quat="0.348573 -0.472217 -0.0200444 -0.809386" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.111741 0.0401229 0.001" pos="-0.431948 -0.818234 0.600143" quat="-0.00206661 0.196004 -0.207992 -0.958289" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.043649 0.018991 0.001" pos="0.289644 -0.533478 0.613878" quat="0.866574 0.210816 -0.249148 0.377533" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.080573 0.02419 0.001" pos="-0.429757 -0.542681 0.630885" quat="0.343195 0.0966633 0.559179 0.74846" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0922991 0.0280468 0.001" pos="-0.205569 -0.679722 0.594469" quat="0.100943 -0.231004 -0.182599 0.950319" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.138375 -0.344228 0.3" quat="0.936503 0 0 -0.350659" material="board"/>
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
    <body name="avocado" pos="-0.0283752 -0.384228 0.550095" quat="0.992876 0.0260052 0.116284 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0177814 0.0177814 0.019309" pos="0 0 -0.00534869" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0128279 0.0128279 0.0176238" pos="0 0 0.00703389" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0226577 -0.000312676 -0.000362759 0.0439309" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000312676 -0.000362759 0.0439309 -0.0012507 -0.00145104 0.0652041" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.0012507 -0.00145104 0.0652041 -0.00281409 -0.00326483 0.0864774" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.00530189 -0.009249 0.524034" xyaxes="-0.992331 0.123609 0 0.00849012 0.0681583 0.997638" fovy="69.4"/>
  </worldbody>
</mujoco>
