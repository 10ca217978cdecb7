<mujoco model="hard-v2-030">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.335406" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.335406 0.0646028 -0.542092 0.514737" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0646028 -0.542092 0.514737 0.0992687 -0.628413 0.630774" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.0992687 -0.628413 0.630774 0.153782 -0.626827 0.725301" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.0992687 -0.628413 0.630774 0.0860379 -0.657992 0.727353" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.0992687 -0.628413 0.630774 0.126357 -0.629314 0.722037" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0646028 -0.542092 0.514737 0.162233 -0.560048 0.587944" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.162233 -0.560048 0.587944 0.201521 -0.529862 0.645354" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.162233 -0.560048 0.587944 0.206056 -0.536754 0.669495" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.162233 -0.560048 0.587944 0.207101 -0.583153 0.649308" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.335406 -0.0206488 -0.392801 0.562591" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.0069282" fromto="-0.0206488 -0.392801 0.562591 -0.109932 -0.355123 0.696284" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.109932 -0.355123 0.696284 -0.144589 -0.318099 0.729816" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.109932 -0.355123 0.696284 -0.139406 -0.33773 0.795389" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="-0.109932 -0.355123 0.696284 -0.202533 -0.333139 0.744028" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="-0.0206488 -0.392801 0.562591 -0.125355 -0.35439 0.713445" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.125355 -0.35439 0.713445 -0.14044 -0.321725 0.746037" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.125355 -0.35439 0.713445 -0.155978 -0.349951 0.818703" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.0206488 -0.392801 0.562591 0.034409 -0.33857 0.716187" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.034409 -0.33857 0.716187 0.027678 -0.32161 0.779672" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.034409 -0.33857 0.716187 0.0716681 -0.322087 0.776218" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.034409 -0.33857 0.716187 0.0272732 -0.31533 0.759687" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.335406 -0.0210114 -0.606812 0.548663" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="-0.0210114 -0.606812 0.548663 -0.00413227 -0.589576 0.729781" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="-0.00413227 -0.589576 0.729781 -0.0273741 -0.595256 0.837582" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="-0.00413227 -0.589576 0.729781 0.0290027 -0.536584 0.853447" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="-0.0210114 -0.606812 0.548663 -0.12809 -0.584798 0.677332" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="-0.12809 -0.584798 0.677332 -0.198557 -0.606416 0.767738" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.006" fromto="-0.12809 -0.584798 0.677332 -0.155668 -0.60027 0.776441" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.003" fromto="0.00230396 -0.370193 0.626623 -0.012703 -0.353172 0.625993" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0780701 0.0335794 0.001" pos="0.0895707 -0.410236 0.767167" quat="0.646146 -0.555402 0.175508 -0.493174" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.122865 0.05 0.001" pos="0.123619 -0.440625 0.824352" quat="0.911594 0.110205 0.159575 0.362474" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0487981 0.0157403 0.001" pos="0.244329 -0.491296 0.617963" quat="0.904012 -0.135132 0.183389 0.361761" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.095013 0.030489 0.001" pos="0.0454603 -0.222138 0.753667" quat="0.680537 -0.117308 -0.196664 0.696011" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.089555 0.0309823 0.001" pos="0.226803 -0.696965 0.706923" quat="0.900992 -0.234575 0.150238 -0.332591" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0767773 0.0292002 0.001" pos="0.261139 -0.624514 0.592558" quat="0.897472 -0.258008 0.287425 -0.212987" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.121092 0.0461354 0.001" pos="-0.0970638 -0.7181 0.800798" quat="0.839864 0.0112085 -0.155486 -0.51993" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.106257 0.0474552 0.001" pos="-0.146297 -0.463658 0.859694" quat="0.734311 -0.026517 -0.206855 -0.645984" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0542192 0.0177955 0.001" pos="0.07164 -0.37187 0.787395" quat="0.847592 -0.278589 -0.167573 -0.419398" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0504634 0.0174589 0.001" pos="0.223954 -0.641484 0.629427" quat="0.797327 0.15185 0.0277529 -0.583474" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0491581 0.0160451 0.001" pos="-0.0292123 -0.346301 0.778909" quat="0.16526 -0.123445 -0.0378011 -0.977764" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.101624 0.0417368 0.001" pos="-0.0877259 -0.498466 0.849361" quat="0.480606 -0.0419392 -0.26022 0.836387" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.051973 0.0172847 0.001" pos="0.268632 -0.539289 0.649506" quat="0.952525 0.28276 0.105559 -0.0399969" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.109763 0.0407577 0.001" pos="0.238291 -0.555432 0.676946" quat="0.932982 -0.168785 0.038611 0.31554" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.104467 0.0429144 0.001" pos="0.31022 -0.592903 0.662703" quat="0.970836 -0.0233984 0.0213579 -0.237644" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.102289 0.0371861 0.001" pos="-0.169201 -0.710947 0.804749" quat="0.625897 -0.459514 0.151418 -0.611696" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.118587 0.05 0.001" pos="0.135256 -0.423151 0.62685" quat="0.581183 -0.083112 -0.225108 0.777589" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0795578 0.031781 0.001" pos="0.196437 -0.623617 0.690276" quat="0.686121 0.267602 -0.560666 -0.378524" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.112994 0.0416914 0.001" pos="-0.0808903 -0.259316 0.863059" quat="0.881233 -0.0807592 -0.271226 0.378606" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0498888 0.0183564 0.001" pos="-0.190983 -0.370215 0.778568" quat="0.227489 -0.0361541 -0.00746284 -0.973081" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0950809 0.0328401 0.001" pos="0.152404 -0.526214 0.662121" quat="0.826532 -0.038902 -0.0795243 0.555885" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0803463 0.0292523 0.001" pos="-0.0656948 -0.591376 0.792995" quat="0.956032 -0.0846737 -0.280711 -0.00580301" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.120742 0.044635 0.001" pos="-0.20434 -0.451509 0.795538" quat="0.463229 0.0944828 -0.429003 -0.769707" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0556896 0.0220334 0.001" pos="-0.184278 -0.644403 0.711171" quat="0.372244 0.194305 -0.364798 -0.831025" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0426629 0.015 0.001" pos="-0.0226983 -0.537295 0.792382" quat="0.64748 0.0829305 -0.11861 0.748214" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0608855 0.0196847 0.001" pos="-0.22413 -0.656054 0.718722" quat="0.354611 0.267307 -0.228268 -0.866425" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.108724 0.0401765 0.001" pos="-0.0300166 -0.366554 0.83048" quat="0.869955 0.376622 -0.316655 0.0326299" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.102015 0.0395104 0.001" pos="0.190098 -0.421709 0.683719" quat="0.642349 0.138562 0.0673263 0.75077" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.104183 0.0326134 0.001" pos="0.213138 -0.527169 0.712674" quat="0.813917 0.332363 0.192194 0.436046" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0611049 0.0230001 0.001" pos="0.0183051 -0.629509 0.725197" quat="0.122688 0.147622 0.192857 0.962269" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.112375 0.0362815 0.001" pos="-0.240636 -0.270735 0.648449" quat="0.0149378 -0.466992 -0.570108 0.675775" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.112208 0.0469908 0.001" pos="0.17275 -0.746202 0.724885" quat="0.892553 -0.184396 0.0126503 -0.411323" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0920641 0.0389081 0.001" pos="0.110932 -0.257205 0.799255" quat="0.939569 -0.0775611 -0.122923 0.309976" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0911968 0.0363973 0.001" pos="0.276641 -0.648688 0.605082" quat="0.842184 -0.357651 0.329979 -0.23222" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0837661 0.0334156 0.001" pos="-0.219626 -0.287565 0.673319" quat="0.0621187 -0.340986 -0.290868 0.891777" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.113911 0.048995 0.001" pos="0.215178 -0.647581 0.725927" quat="0.718093 -0.219588 -0.184779 -0.634019" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.096074 0.0312548 0.001" pos="0.00256527 -0.586329 0.692576" quat="0.286143 -0.00614739 -0.549668 0.784825" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.105498 0.0359772 0.001" pos="0.127412 -0.62415 0.719423" quat="0.412798 -0.23405 -0.466655 -0.746359" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0677857 0.0287384 0.001" pos="0.278168 -0.592984 0.611567" quat="0.974544 -0.0805989 0.200837 -0.0585898" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0849303 0.0300817 0.001" pos="-0.035033 -0.590123 0.898218" quat="0.35617 -0.293582 -0.287777 -0.839129" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.118848 0.05 0.001" pos="0.132898 -0.441362 0.725547" quat="0.477952 0.0724051 -0.343224 0.805305" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0634856 0.0258133 0.001" pos="0.185478 -0.649272 0.662784" quat="0.89052 0.434853 -0.0378143 -0.128247" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0908808 0.0284749 0.001" pos="-0.176272 -0.372741 0.802978" quat="0.258797 -0.465263 -0.0684139 -0.843727" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0743772 0.0296108 0.001" pos="-0.11887 -0.415855 0.825749" quat="0.76341 0.0891812 -0.388174 -0.5085" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0894729 0.0296161 0.001" pos="0.0357539 -0.652659 0.759555" quat="0.193935 -0.233596 -0.275315 -0.912153" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.107024 0.0374343 0.001" pos="-0.149164 -0.565776 0.869024" quat="0.669097 -0.489466 -0.538231 -0.151787" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.100623 0.0377449 0.001" pos="-0.239756 -0.364691 0.739851" quat="0.0516411 -0.103518 0.107075 -0.987498" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.112511 0.0421465 0.001" pos="-0.0816896 -0.228199 0.794781" quat="0.862052 -0.0592617 -0.322101 0.38679" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.108231 0.0405038 0.001" pos="0.104351 -0.616885 0.908766" quat="0.878337 0.18505 -0.319511 -0.303634" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0726716 0.022681 0.001" pos="-0.0590395 -0.560816 0.844578" quat="0.0153625 0.294407 -0.0356345 0.954892" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.104228 0.0418885 0.001" pos="-0.0428555 -0.402254 0.80856" quat="0.904639 0.125406 -0.352503 -0.204068" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.104682 0.0355972 0.001" pos="0.163169 -0.741566 0.741221" quat="0.765174 -0.261344 0.0936632 -0.580892" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.11876 0.0420322 0.001" pos="-0.183059 -0.478247 0.820028" quat="0.561252 0.278153 0.0612683 0.777093" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0949777 0.0369025 0.001" pos="0.252132 -0.602872 0.687794" quat="0.916528 0.360428 0.164495 0.0548608" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0574961 0.0192173 0.001" pos="0.20264 -0.66199 0.688323" quat="0.963106 -0.00969254 0.104004 -0.248024" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0856852 0.027195 0.001" pos="-0.0389477 -0.37498 0.797412" quat="0.303348 -0.259233 -0.0764101 -0.91375" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0795324 0.0259508 0.001" pos="0.275576 -0.561889 0.603678" quat="0.981291 -0.137084 0.102826 -0.0877683" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0922406 0.0404234 0.001" pos="0.163844 -0.729716 0.744741" quat="0.928634 0.0200407 -0.0950279 -0.358059" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0641077 0.0247749 0.001" pos="-0.202827 -0.259578 0.755433" quat="0.647819 -0.0770637 -0.25395 0.714073" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.114101 0.0405033 0.001" pos="-0.0743963 -0.468403 0.86904" quat="0.319578 0.12995 -0.0349832 0.937955" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0547666 0.0195739 0.001" pos="0.132727 -0.33537 0.7501" quat="0.987416 -0.0654244 0.126158 -0.0693827" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.123117 0.0392495 0.001" pos="-0.285533 -0.306526 0.641414" quat="0.289743 -0.276 0.453227 0.796529" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0445209 0.0168006 0.001" pos="-0.220079 -0.661305 0.759572" quat="0.513201 0.236288 -0.231043 -0.792094" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.096295 0.0422306 0.001" pos="0.118186 -0.561789 0.760011" quat="0.711473 0.344694 -0.113992 0.601664" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.103436 0.0390318 0.001" pos="0.0874319 -0.642888 0.82495" quat="0.911923 0.0537926 -0.246612 -0.32355" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.106964 0.0464123 0.001" pos="0.104971 -0.222626 0.755521" quat="0.87424 -0.228118 -0.104242 0.415694" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.109219 0.036766 0.001" pos="0.202792 -0.417711 0.602957" quat="0.742013 -0.0083066 0.132953 0.657017" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.103506 0.0344121 0.001" pos="-0.251096 -0.299512 0.784974" quat="0.145769 -0.0866609 -0.263154 0.949732" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.101196 0.0363314 0.001" pos="-0.0746048 -0.227025 0.735197" quat="0.875714 -0.122189 -0.015558 0.466854" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0936847 0.0391314 0.001" pos="0.179843 -0.684906 0.668054" quat="0.623979 -0.0154196 -0.152132 -0.766334" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0472028 0.0166123 0.001" pos="-0.0930965 -0.350094 0.816249" quat="0.930863 -0.234641 -0.27415 -0.0572721" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0892903 0.0326426 0.001" pos="-0.0132003 -0.660976 0.708123" quat="0.0452244 -0.0572398 0.219455 -0.972891" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.116657 0.0430221 0.001" pos="0.110119 -0.541172 0.768206" quat="0.748304 0.116642 -0.290707 0.584743" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0611844 0.02252 0.001" pos="0.0551043 -0.485739 0.802564" quat="0.849166 -0.100085 0.0699068 0.513823" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.117022 0.05 0.001" pos="0.190121 -0.589334 0.751512" quat="0.866915 0.34494 -0.181051 0.310959" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0789641 0.0336265 0.001" pos="0.143197 -0.719796 0.740975" quat="0.767597 0.0201153 -0.147617 -0.623377" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.111425 0.0381504 0.001" pos="0.138445 -0.772956 0.731831" quat="0.840404 -0.03138 -0.00086957 -0.54105" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.119108 0.0400552 0.001" pos="-0.0370861 -0.616142 0.760127" quat="0.193214 0.0601793 -0.347204 0.915694" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0899176 0.0387887 0.001" pos="-0.0864897 -0.536174 0.780487" quat="0.272069 0.124862 -0.21609 0.929351" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.123815 0.0472844 0.001" pos="0.0932373 -0.438049 0.848883" quat="0.754616 0.0990789 -0.415589 -0.49802" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0547517 0.0243638 0.001" pos="0.158046 -0.560108 0.74498" quat="0.726502 -0.0592294 -0.247977 0.638117" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0447746 0.0170389 0.001" pos="0.0464721 -0.590973 0.861404" quat="0.815454 -0.192163 -0.218981 -0.500155" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0966548 0.0379834 0.001" pos="-0.0961246 -0.239173 0.787438" quat="0.786532 0.186456 0.012007 0.588607" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.106565 0.032118 0.001" pos="0.242699 -0.680621 0.669856" quat="0.866981 0.430704 -0.00436491 -0.250639" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0841924 0.0355716 0.001" pos="-0.239006 -0.566989 0.735166" quat="0.126888 0.0463524 0.243821 0.960366" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0441185 0.0153706 0.001" pos="-0.138432 -0.269929 0.718306" quat="0.644351 -0.314046 0.0135692 0.69714" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0422738 0.0168701 0.001" pos="-0.223592 -0.371576 0.779864" quat="0.387229 -0.394573 0.0267429 -0.832857" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0636341 0.0212177 0.001" pos="0.0764334 -0.73012 0.703995" quat="0.636897 0.134295 -0.100322 -0.752504" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0965913 0.0300119 0.001" pos="-0.259552 -0.685647 0.724395" quat="0.388924 0.207101 -0.0839598 -0.893755" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.122867 0.0440333 0.001" pos="0.276 -0.424494 0.634888" quat="0.851106 -0.193356 0.01895 0.487723" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0915698 0.034476 0.001" pos="0.281218 -0.510275 0.651904" quat="0.931498 0.0789857 -0.0214751 0.354417" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0639224 0.0262102 0.001" pos="-0.137415 -0.333043 0.801188" quat="0.504917 -0.49304 -0.461372 -0.537687" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0672646 0.0283811 0.001" pos="0.165398 -0.561779 0.704112" quat="0.815799 0.343837 0.129861 0.446524" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.069198 0.0233288 0.001" pos="-0.107352 -0.610283 0.826393" quat="0.0926089 -0.0162671 0.0794686 -0.992393" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0634991 0.0256336 0.001" pos="-0.0111746 -0.472818 0.843657" quat="0.501316 0.12199 0.164383 0.840702" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.100486 0.0363983 0.001" pos="0.0828318 -0.635296 0.815052" quat="0.953578 -0.0238291 -0.219752 -0.204524" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0799294 0.0334145 0.001" pos="0.116326 -0.698167 0.769341" quat="0.472872 -0.332298 -0.0323501 -0.815429" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0872138 0.0266224 0.001" pos="-0.170437 -0.507139 0.81589" quat="0.643755 0.115478 -0.167428 0.737708" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0724915 0.0273284 0.001" pos="0.0482683 -0.658092 0.73616" quat="0.245406 -0.216833 -0.261067 -0.908077" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0993178 0.0445587 0.001" pos="-0.241162 -0.409042 0.773195" quat="0.243278 0.0878079 -0.360498 -0.896185" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.111436 0.0419809 0.001" pos="0.113263 -0.231401 0.788688" quat="0.742914 0.532215 0.173368 0.36711" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.100533 0.0406977 0.001" pos="-0.141965 -0.586424 0.838326" quat="0.0265039 0.0304583 0.466311 0.883699" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0520387 0.016138 0.001" pos="0.106024 -0.6169 0.767283" quat="-0.138556 0.402255 0.455999 0.781702" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0749567 0.0233514 0.001" pos="0.0287006 -0.63626 0.83513" quat="0.715946 -0.30941 -0.171 -0.602034" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0928257 0.0363392 0.001" pos="-0.0160977 -0.494335 0.873833" quat="0.723389 0.170288 -0.0758877 0.664794" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0803884 0.0336401 0.001" pos="0.0116336 -0.227647 0.776115" quat="0.644878 0.00573034 0.0357027 0.76343" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0499943 0.0171933 0.001" pos="0.181084 -0.636317 0.621795" quat="0.679713 0.109086 -0.152644 -0.709077" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0718587 0.0253903 0.001" pos="0.0975101 -0.330154 0.806744" quat="0.919017 -0.238533 -0.273574 -0.153841" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0759847 0.0316661 0.001" pos="-0.146248 -0.262507 0.823337" quat="0.71913 -0.0929649 -0.250614 0.641406" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.10546 0.0330441 0.001" pos="-0.180119 -0.443524 0.83614" quat="0.570204 -0.0766545 -0.189687 -0.795619" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0577693 0.02566 0.001" pos="-0.242003 -0.28955 0.701163" quat="0.402075 -0.259105 0.178409 0.859867" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.109226 0.0360807 0.001" pos="-0.17113 -0.455778 0.766555" quat="0.472838 -0.261463 0.133311 -0.830837" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0564971 0.0177185 0.001" pos="-0.244677 -0.298103 0.698114" quat="0.063438 -0.448604 -0.436246 0.777444" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.107915 0.0383878 0.001" pos="-0.183724 -0.46577 0.828422" quat="0.600792 0.068125 -0.273849 -0.74794" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.116606 0.0492648 0.001" pos="0.0470039 -0.424086 0.844669" quat="0.558195 -0.377595 -0.109835 -0.7306" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0602456 0.0259859 0.001" pos="-0.190696 -0.346072 0.80672" quat="0.24816 -0.607943 -0.21171 -0.723878" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0598189 0.0182135 0.001" pos="0.0513032 -0.254684 0.761147" quat="0.628235 0.264252 0.198561 0.704319" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0459868 0.0151027 0.001" pos="-0.144938 -0.341375 0.803596" quat="0.468073 -0.494001 -0.305092 -0.666175" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0857325 0.0294845 0.001" pos="-0.179939 -0.444822 0.841662" quat="0.610981 0.0808066 -0.290305 -0.732049" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0985911 0.0328991 0.001" pos="-0.0449599 -0.359987 0.825971" quat="0.924813 0.253256 -0.281031 0.040047" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.120375 0.0497296 0.001" pos="0.24139 -0.563337 0.648008" quat="0.960997 0.0589743 0.125151 0.239465" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.119006 0.0410806 0.001" pos="-0.238135 -0.48614 0.782627" quat="0.532362 0.030637 -0.221189 0.816534" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0741821 0.027108 0.001" pos="-0.128335 -0.333871 0.807543" quat="0.635741 0.348755 -0.615684 0.308442" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0803709 0.0308977 0.001" pos="-0.213413 -0.294226 0.759975" quat="0.264379 -0.0326167 0.0616167 0.961896" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0955779 0.0302445 0.001" pos="0.064723 -0.214281 0.77641" quat="0.677958 0.183026 0.129425 0.700088" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0555634 0.0177701 0.001" pos="-0.216754 -0.264181 0.748687" quat="0.631499 0.0208922 -0.0266504 0.774637" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0660554 0.021072 0.001" pos="0.0406004 -0.3672 0.820452" quat="0.761966 0.0382415 -0.51293 -0.393508" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.109904 0.0381852 0.001" pos="-0.263292 -0.323931 0.787465" quat="0.0566288 -0.0294481 0.0416381 0.997092" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.103774 0.0318186 0.001" pos="-0.0881897 -0.667446 0.761185" quat="0.834411 0.0800192 -0.404769 -0.3654" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0439966 0.015 0.001" pos="0.0863891 -0.31699 0.751447" quat="0.863971 -0.458623 -0.199524 0.0583928" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.050389 0.0207174 0.001" pos="-0.107216 -0.320151 0.850483" quat="0.926106 0.123227 -0.225662 0.276078" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0705842 0.0285816 0.001" pos="-0.194379 -0.370075 0.807612" quat="0.341082 -0.521376 -0.159669 -0.765726" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.119897 0.0491359 0.001" pos="0.263587 -0.574448 0.675884" quat="0.971409 0.0396294 0.128338 0.195765" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0869963 0.0279486 0.001" pos="-0.254482 -0.575543 0.778094" quat="0.118329 0.030555 0.164144 0.978837" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0596083 0.0237434 0.001" pos="0.240685 -0.588717 0.610216" quat="0.943392 0.222818 -0.045366 -0.241467" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.112411 0.05 0.001" pos="0.0439184 -0.694778 0.850905" quat="0.852525 0.168602 -0.276079 -0.410553" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0990283 0.0434864 0.001" pos="0.0255595 -0.2178 0.739014" quat="0.630496 -0.275251 -0.271662 0.672987" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0618593 0.0199382 0.001" pos="0.248972 -0.543233 0.594256" quat="0.896092 0.400129 0.15765 0.109828" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0458188 0.0176151 0.001" pos="-0.119717 -0.545878 0.75972" quat="0.827093 0.0314634 -0.295724 0.476944" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.075231 0.0252104 0.001" pos="0.0941187 -0.376123 0.793383" quat="0.920694 0.0457154 -0.284138 -0.263625" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.105462 0.0443168 0.001" pos="0.25529 -0.640729 0.641805" quat="0.895914 0.135118 -0.172143 -0.386584" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.10258 0.0354922 0.001" pos="-0.25129 -0.303008 0.78532" quat="0.130018 -0.0855387 -0.291583 0.9438" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.0840706 0.0341345 0.001" pos="-0.247602 -0.524694 0.767062" quat="0.444604 0.0678841 -0.000787266 0.893151" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.105856 -0.325275 0.3" quat="0.963455 0 0 -0.267871" material="board"/>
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
    <body name="avocado" pos="0.00414393 -0.365275 0.527982" quat="0.999042 -0.0183252 -0.0397282 0">
      <geom name="avocado_body" type="ellipsoid" size="0.017932 0.017932 0.0255837" pos="0 0 -0.000900571" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.017149 0.017149 0.0253" pos="0 0 0.00118431" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0244843 -0.000999564 0.000942472 0.0494613" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000999564 0.000942472 0.0494613 -0.00399826 0.00376989 0.0744384" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00399826 0.00376989 0.0744384 -0.00899607 0.00848225 0.0994155" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0463938 -0.0736008 0.495429" xyaxes="-0.992931 0.118693 0 0.0132401 0.11076 0.993759" fovy="69.4"/>
  </worldbody>
</mujoco>
