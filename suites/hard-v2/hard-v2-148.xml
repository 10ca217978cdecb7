<mujoco model="hard-v2-148">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.251118" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.251118 -0.0318806 -0.449877 0.543831" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0318806 -0.449877 0.543831 -0.0509055 -0.303628 0.715722" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0509055 -0.303628 0.715722 -0.0513952 -0.298486 0.733197" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0509055 -0.303628 0.715722 -0.0508835 -0.293736 0.722288" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.0318806 -0.449877 0.543831 -0.133839 -0.392495 0.736114" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="-0.133839 -0.392495 0.736114 -0.187742 -0.420012 0.858955" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.133839 -0.392495 0.736114 -0.177334 -0.342909 0.775829" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.133839 -0.392495 0.736114 -0.176725 -0.345005 0.779476" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0318806 -0.449877 0.543831 -0.0337619 -0.337617 0.685474" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.0337619 -0.337617 0.685474 -0.0226915 -0.287015 0.70975" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.0337619 -0.337617 0.685474 -0.0256527 -0.310138 0.760844" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.251118 -0.0510206 -0.570932 0.430211" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="-0.0510206 -0.570932 0.430211 -0.0941863 -0.522037 0.538893" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="-0.0941863 -0.522037 0.538893 -0.122761 -0.464522 0.589826" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="-0.0941863 -0.522037 0.538893 -0.13335 -0.514494 0.61854" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00848528" fromto="-0.0510206 -0.570932 0.430211 -0.0441369 -0.664941 0.550521" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.006" fromto="-0.0441369 -0.664941 0.550521 0.00191365 -0.713561 0.649002" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="-0.0441369 -0.664941 0.550521 -0.0531349 -0.668449 0.642268" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.012" fromto="0.01 -0.5 0.251118 0.0783916 -0.567732 0.422244" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="0.0783916 -0.567732 0.422244 0.0797384 -0.555224 0.567143" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.0797384 -0.555224 0.567143 0.0614562 -0.551661 0.679173" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.0797384 -0.555224 0.567143 0.120291 -0.563559 0.65002" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="0.0783916 -0.567732 0.422244 0.094241 -0.549054 0.569646" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.094241 -0.549054 0.569646 0.117097 -0.487422 0.649445" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.094241 -0.549054 0.569646 0.132469 -0.584952 0.675112" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.0783916 -0.567732 0.422244 0.112245 -0.551231 0.543291" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.112245 -0.551231 0.543291 0.150968 -0.57162 0.610556" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.112245 -0.551231 0.543291 0.165645 -0.550644 0.60693" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.003" fromto="-0.0337619 -0.337617 0.685474 -0.032256 -0.368085 0.679515" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0403073 0.0175975 0.001" pos="0.0271168 -0.317104 0.756239" quat="0.9954 0.0233855 -0.0920817 -0.0123917" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.100647 0.0423709 0.001" pos="0.0311745 -0.222298 0.68308" quat="0.87644 0.294329 0.280167 0.258319" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0852468 0.03122 0.001" pos="-0.147423 -0.330796 0.869162" quat="0.754832 0.147934 -0.285855 0.571517" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.048028 0.0175997 0.001" pos="-0.0234828 -0.688209 0.700781" quat="0.344767 0.424175 -0.189473 0.815666" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0728964 0.0263452 0.001" pos="0.189964 -0.541938 0.594473" quat="0.951009 -0.295641 -0.0228278 0.0875008" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.075294 0.02364 0.001" pos="-0.0556744 -0.771239 0.600247" quat="0.529952 0.196771 -0.329994 -0.756" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0522818 0.0202735 0.001" pos="-0.117041 -0.681559 0.63754" quat="0.100095 -0.0708005 0.0288831 -0.992035" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0746199 0.0230838 0.001" pos="0.0415191 -0.45462 0.684712" quat="0.139027 0.242927 0.218304 0.93488" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.10347 0.0365487 0.001" pos="-0.259104 -0.51106 0.836465" quat="0.427763 0.106789 -0.0257086 -0.897192" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0775991 0.0339408 0.001" pos="-0.201276 -0.332741 0.867322" quat="0.411959 0.435767 0.301882 0.741123" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0591114 0.0216712 0.001" pos="0.11607 -0.635089 0.655034" quat="0.668788 -0.240072 0.0975219 -0.696834" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0419976 0.015 0.001" pos="0.129208 -0.509547 0.648806" quat="0.784507 -0.178578 -0.285062 0.520959" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.11102 0.0408907 0.001" pos="0.186924 -0.394578 0.600605" quat="0.842517 -0.259249 0.0872029 0.464059" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0773619 0.0251974 0.001" pos="-0.123729 -0.474591 0.88786" quat="0.850082 -0.300416 -0.128273 -0.413106" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.10055 0.0374236 0.001" pos="-0.0492187 -0.430078 0.672026" quat="0.887446 0.175121 -0.353881 0.237781" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.061261 0.0256261 0.001" pos="-0.139111 -0.283074 0.803254" quat="0.85301 -0.1378 -0.253058 0.435141" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.117677 0.0388256 0.001" pos="-0.179946 -0.278934 0.755558" quat="0.0535349 0.111238 0.226704 0.966108" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0512291 0.0216556 0.001" pos="-0.0354552 -0.765936 0.664709" quat="0.464519 -0.0458734 -0.169564 -0.867967" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0828986 0.0296726 0.001" pos="-0.216721 -0.479945 0.610296" quat="0.0868026 -0.100467 -0.116245 -0.984306" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0577492 0.025233 0.001" pos="-0.0202636 -0.370204 0.798669" quat="0.632921 -0.375042 -0.0735323 -0.673311" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0918734 0.0297432 0.001" pos="0.0172386 -0.617503 0.676552" quat="0.791414 0.17286 -0.278562 0.515933" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0423892 0.017863 0.001" pos="-0.0382672 -0.718108 0.689725" quat="-0.0963328 -0.375029 0.327052 -0.862039" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0745646 0.0250643 0.001" pos="0.0973571 -0.628186 0.704143" quat="0.815968 0.169795 -0.309546 -0.457764" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0861739 0.0364149 0.001" pos="-0.217494 -0.288079 0.710386" quat="0.466079 -0.223619 0.275928 0.810326" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0447203 0.0179963 0.001" pos="-0.109969 -0.657091 0.639086" quat="0.113747 0.0351728 -0.377238 0.918431" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0773895 0.0322028 0.001" pos="-0.269255 -0.45135 0.833388" quat="0.156217 0.141439 -0.192781 -0.958346" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0520355 0.0168225 0.001" pos="0.190498 -0.52366 0.591746" quat="0.933827 0.150563 0.0167401 0.324065" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0981371 0.0431927 0.001" pos="-0.276217 -0.482912 0.831072" quat="0.309086 0.0715577 0.11941 -0.94079" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0975391 0.0396972 0.001" pos="-0.161603 -0.643868 0.659458" quat="0.107873 0.0803167 0.02947 0.990477" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0632873 0.0214902 0.001" pos="0.049659 -0.752228 0.604586" quat="0.924017 -0.0766257 0.20624 -0.312707" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.104638 0.0321352 0.001" pos="-0.263214 -0.407733 0.816906" quat="0.292051 -0.098379 -0.3949 -0.865495" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0476433 0.0204067 0.001" pos="-0.0681474 -0.476153 0.608067" quat="0.902045 0.0561081 -0.385087 0.18675" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.117062 0.0362183 0.001" pos="0.236927 -0.571308 0.587971" quat="0.993058 -0.0951139 0.0586952 -0.0366615" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0780274 0.0260275 0.001" pos="-0.0909473 -0.751723 0.653787" quat="0.542804 0.00986444 -0.167231 -0.822983" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0677826 0.0268396 0.001" pos="0.19947 -0.594477 0.545949" quat="0.924811 0.265585 0.0995879 -0.25352" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0739359 0.0291103 0.001" pos="0.0413703 -0.466158 0.686978" quat="0.233845 0.163151 -0.399625 0.871205" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.069004 0.0295668 0.001" pos="-0.207019 -0.395411 0.819051" quat="0.187076 -0.415189 0.0334788 -0.889663" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.12079 0.0467944 0.001" pos="-0.222949 -0.247136 0.697903" quat="0.572009 0.0289728 0.552653 0.605426" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0420959 0.0156938 0.001" pos="0.164192 -0.543142 0.622179" quat="0.915971 0.357977 0.130718 0.125548" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0495974 0.0191724 0.001" pos="-0.14478 -0.299897 0.809715" quat="0.826349 0.245141 -0.187652 0.471" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0528552 0.018877 0.001" pos="-0.0482758 -0.374441 0.763816" quat="0.494305 -0.3461 -0.0675493 -0.794553" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0964996 0.040836 0.001" pos="-0.224646 -0.275471 0.701727" quat="0.439361 -0.298117 0.182516 0.827512" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0699972 0.0257917 0.001" pos="-0.114357 -0.300665 0.788884" quat="0.846137 0.170206 -0.127961 0.488577" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.124167 0.0388736 0.001" pos="-0.293319 -0.349528 0.812078" quat="0.216318 0.0525061 0.257447 0.940304" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0492939 0.0202754 0.001" pos="-0.0955701 -0.289312 0.767999" quat="-0.034713 0.388952 0.17704 0.90342" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.118015 0.0469462 0.001" pos="-0.114743 -0.377319 0.830273" quat="0.320818 -0.253785 -0.168309 -0.896851" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.124086 0.0439178 0.001" pos="0.0619317 -0.581126 0.716986" quat="-0.0996143 -0.412313 0.290139 -0.857843" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.118629 0.0472578 0.001" pos="0.242552 -0.513854 0.696493" quat="0.899029 0.32801 0.00473308 0.290057" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0685149 0.0245104 0.001" pos="-0.0711007 -0.491985 0.664817" quat="0.894023 0.213108 -0.31813 0.232595" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0876055 0.0282414 0.001" pos="0.127159 -0.420637 0.575441" quat="0.75881 0.135426 0.361372 0.52467" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.10209 0.0361081 0.001" pos="0.233716 -0.478269 0.65458" quat="0.967017 0.250729 -0.0114274 0.0433823" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0723509 0.0217682 0.001" pos="0.176651 -0.632966 0.605549" quat="0.77303 -0.216427 0.0510497 -0.59412" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.112556 0.034637 0.001" pos="-0.244768 -0.278079 0.697149" quat="0.428992 -0.193526 0.361309 0.804966" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0835351 0.0322841 0.001" pos="-0.197001 -0.589566 0.623215" quat="0.368806 0.202475 -0.48516 -0.766554" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0742426 0.0313453 0.001" pos="0.227941 -0.490117 0.586437" quat="0.875721 0.286598 0.232901 0.311017" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0464898 0.0177883 0.001" pos="0.160107 -0.492453 0.59664" quat="0.952183 -0.187834 0.0672228 0.231404" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.121353 0.05 0.001" pos="-0.0118502 -0.496667 0.663198" quat="0.280635 0.0756272 -0.724352 0.625171" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0618791 0.0267296 0.001" pos="-0.0694517 -0.427767 0.553584" quat="0.852707 -0.166094 -0.0123605 0.495127" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0507104 0.0184906 0.001" pos="-0.16706 -0.289976 0.749736" quat="0.703394 -0.197158 0.0740615 0.678882" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0537495 0.0186303 0.001" pos="-0.0236272 -0.728003 0.65985" quat="0.820237 -0.204487 -0.0228324 -0.533738" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0720669 0.0287727 0.001" pos="-0.174851 -0.288567 0.718881" quat="0.638883 0.126241 0.517255 0.555283" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0667024 0.0202223 0.001" pos="0.197619 -0.543227 0.634957" quat="0.987324 0.047683 0.0912252 0.120815" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0473188 0.015 0.001" pos="0.0672909 -0.478969 0.685935" quat="0.074017 0.308082 -0.00770682 0.948445" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0930977 0.0296748 0.001" pos="0.149296 -0.679623 0.614765" quat="0.679913 -0.173172 0.148847 -0.696832" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0574644 0.0221863 0.001" pos="-0.211435 -0.354112 0.828944" quat="0.413256 0.166897 0.0999768 0.88959" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.109318 0.0482798 0.001" pos="-0.260821 -0.293865 0.697857" quat="0.227285 -0.335501 0.0310414 0.913683" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0552222 0.0195318 0.001" pos="0.0843491 -0.557939 0.713779" quat="0.123912 0.411279 0.136786 0.892628" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0418731 0.0163577 0.001" pos="-0.214033 -0.37693 0.817198" quat="0.305658 -0.0028119 -0.115592 0.945095" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0640885 0.0283761 0.001" pos="-0.118432 -0.705777 0.622561" quat="0.253799 -0.0630334 -0.024877 -0.96488" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0997421 0.0324294 0.001" pos="0.0870868 -0.381645 0.616636" quat="0.595753 -0.11961 0.0813582 0.790033" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.045912 0.015 0.001" pos="-0.181802 -0.329731 0.719689" quat="0.427315 -0.309114 0.113007 0.842069" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0986188 0.0408671 0.001" pos="0.0455005 -0.501814 0.736485" quat="0.0241476 -0.429353 0.0970308 -0.897584" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0442553 0.0152271 0.001" pos="-0.183441 -0.484934 0.607212" quat="0.275795 0.0356064 0.455754 0.845552" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0445777 0.0170092 0.001" pos="0.127083 -0.507759 0.665229" quat="0.759348 0.0264869 -0.201189 0.618233" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0760721 0.0232367 0.001" pos="-0.165749 -0.405727 0.536571" quat="0.410006 -0.299919 0.0586805 0.85936" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0564986 0.0185243 0.001" pos="0.18274 -0.529485 0.642864" quat="0.965994 0.0597171 0.066803 0.242542" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0542918 0.0238913 0.001" pos="0.0866202 -0.628118 0.616436" quat="0.582441 0.00670641 -0.0881823 -0.808048" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.124839 0.0484334 0.001" pos="0.0395107 -0.645527 0.729461" quat="0.320113 -0.329688 0.0269847 -0.887753" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.107187 0.0413326 0.001" pos="-0.238297 -0.271791 0.703461" quat="0.224401 -0.44462 -0.255619 0.828623" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.109427 0.0399583 0.001" pos="-0.0839522 -0.390507 0.835838" quat="0.405226 -0.318622 -0.0723213 -0.853839" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0443855 0.0168394 0.001" pos="-0.145315 -0.305389 0.804683" quat="0.862121 0.0120095 -0.30388 0.40529" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.108974 0.0369005 0.001" pos="-0.224133 -0.53828 0.851351" quat="0.565738 0.182129 -0.196822 -0.779763" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.074139 0.0330156 0.001" pos="0.0742175 -0.626003 0.691151" quat="0.502233 -0.0300644 -0.462795 -0.729849" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.102806 0.03679 0.001" pos="0.137444 -0.452552 0.668511" quat="0.735964 -0.259104 -0.381135 0.495942" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0502884 0.0165532 0.001" pos="-0.176522 -0.548162 0.583431" quat="0.250893 0.0129464 0.161053 -0.954435" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0445911 0.015 0.001" pos="0.033083 -0.276803 0.702279" quat="0.989515 -0.0115865 0.0366828 0.139213" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0971165 0.0420683 0.001" pos="-0.160115 -0.297988 0.745386" quat="0.0692365 0.0932319 -0.447523 0.8867" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0775847 0.0270856 0.001" pos="0.0930242 -0.663408 0.658694" quat="0.533911 -0.226479 0.241029 -0.778172" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.110819 0.041161 0.001" pos="-0.236495 -0.465229 0.551637" quat="0.0725332 -0.0863155 0.0432416 0.992683" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0758678 0.0315372 0.001" pos="0.159154 -0.627588 0.654831" quat="0.433657 -0.52557 0.233088 -0.693821" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0816762 0.0306845 0.001" pos="-0.139049 -0.257086 0.766997" quat="0.726977 -0.387084 -0.236388 0.515549" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0892634 0.0399366 0.001" pos="0.197012 -0.662546 0.588575" quat="0.809835 0.254904 -0.0357663 -0.527173" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0416897 0.0178525 0.001" pos="0.216419 -0.560799 0.583851" quat="0.945822 -0.23074 0.224933 -0.0398178" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.106071 0.033931 0.001" pos="0.211572 -0.670702 0.57903" quat="0.777315 0.389812 -0.0892128 -0.485664" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0539654 0.0164322 0.001" pos="-0.205245 -0.304906 0.727654" quat="0.167074 -0.495967 -0.348108 0.777769" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0566466 0.0191155 0.001" pos="0.118361 -0.492946 0.611361" quat="0.821468 -0.00627337 -0.14429 0.551662" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0754279 0.0321779 0.001" pos="0.0554067 -0.515404 0.699364" quat="0.276304 -0.337967 -0.437557 -0.786116" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.106132 0.0338393 0.001" pos="0.0905629 -0.328611 0.783682" quat="0.989999 -0.0419768 -0.112262 -0.0744167" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0852439 0.03664 0.001" pos="0.0638727 -0.513785 0.727758" quat="-0.00441634 -0.490411 0.242693 -0.837005" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0970918 0.0358423 0.001" pos="0.219095 -0.574847 0.605672" quat="0.954917 0.269488 0.0888865 -0.0872318" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.09541 0.0403162 0.001" pos="0.245909 -0.481416 0.577099" quat="0.923421 0.11826 0.182642 0.31615" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0534295 0.0165141 0.001" pos="0.171826 -0.615307 0.606527" quat="0.78892 -0.0993287 -0.051767 -0.604202" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0977023 0.036623 0.001" pos="-0.273624 -0.329909 0.725532" quat="0.135462 -0.213197 0.247442 0.935398" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0439453 0.0152017 0.001" pos="0.0909902 -0.623549 0.672839" quat="0.422084 -0.160579 0.0204309 -0.891987" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.057897 0.0200337 0.001" pos="0.149555 -0.614296 0.626351" quat="0.694389 -0.035412 -0.319977 -0.643572" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0487566 0.0188784 0.001" pos="0.13854 -0.50487 0.666976" quat="0.801907 0.00775687 -0.160247 0.575504" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0525807 0.0159033 0.001" pos="0.129739 -0.641791 0.639162" quat="0.705829 0.244851 -0.153737 -0.646698" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.105987 0.0367761 0.001" pos="-0.261239 -0.410784 0.801792" quat="0.161088 -0.21894 0.171185 -0.947001" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0510007 0.0177401 0.001" pos="-0.224054 -0.367365 0.87526" quat="0.41381 0.231676 0.183569 0.86104" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.111349 0.0400754 0.001" pos="-0.167206 -0.254838 0.742477" quat="0.184518 0.0753191 -0.101011 0.974719" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.119271 0.05 0.001" pos="0.0252426 -0.208015 0.693511" quat="0.80415 0.251719 0.227677 0.488" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0568809 0.0209888 0.001" pos="-0.229661 -0.379665 0.756232" quat="0.120896 -0.000287467 0.212977 -0.969549" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0869593 0.035035 0.001" pos="-0.0860115 -0.3935 0.534758" quat="0.79331 0.0474841 0.26388 0.5466" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.104104 0.0376697 0.001" pos="0.211667 -0.498156 0.622604" quat="0.944756 -0.168845 -0.00942539 0.280781" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0796295 0.0328986 0.001" pos="-0.0771187 -0.559399 0.677153" quat="0.867436 0.173294 -0.428254 -0.184723" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.121165 0.05 0.001" pos="-0.106353 -0.252877 0.842846" quat="0.851167 0.139724 -0.233262 0.448978" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.108573 0.0475417 0.001" pos="-0.0892762 -0.293431 0.825967" quat="0.830175 0.254523 -0.210526 0.449118" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0728421 0.0319043 0.001" pos="-0.0663096 -0.437461 0.651447" quat="0.8197 0.386543 -0.277561 0.318803" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0421435 0.0158447 0.001" pos="-0.132491 -0.440549 0.852404" quat="0.90653 0.145041 -0.326265 -0.225204" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0563328 0.0174785 0.001" pos="-0.0804038 -0.502552 0.662148" quat="0.915548 0.118847 -0.357152 0.141737" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.100309 0.0417312 0.001" pos="-0.124655 -0.248892 0.757792" quat="0.822344 0.018772 0.050499 0.566435" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0874366 0.0297795 0.001" pos="0.00970416 -0.363455 0.783523" quat="0.727619 -0.518445 -0.0185365 -0.448822" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0432467 0.015 0.001" pos="0.1652 -0.515253 0.646577" quat="0.93013 -0.315332 -0.117574 -0.146973" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0623924 0.0272056 0.001" pos="0.0473002 -0.296269 0.750627" quat="0.990771 -0.0259506 -0.0397385 0.126963" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.114855 0.05 0.001" pos="-0.308814 -0.426504 0.821528" quat="0.024893 0.0929842 -0.139818 -0.985487" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.103177 0.0349781 0.001" pos="-0.0200801 -0.823573 0.624293" quat="0.649975 0.103435 -0.0450228 -0.751537" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0435213 0.0163283 0.001" pos="0.00102715 -0.657629 0.658571" quat="0.979159 0.0209073 -0.177323 0.0967831" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0652099 0.0257921 0.001" pos="-0.0584983 -0.237493 0.75696" quat="0.496101 -0.224016 -0.320823 0.775095" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0796401 0.0281343 0.001" pos="-0.124999 -0.479627 0.888483" quat="0.882121 0.154153 -0.30922 -0.320129" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.054411 0.0232016 0.001" pos="-0.000717297 -0.575428 0.668149" quat="0.175782 -0.0191063 -0.17047 -0.969369" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0718969 0.0314004 0.001" pos="0.170805 -0.493825 0.655252" quat="0.892182 -0.0312788 -0.0638466 0.446045" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0549282 0.0199047 0.001" pos="0.0119942 -0.639943 0.636898" quat="0.729418 0.451313 -0.0442737 0.512159" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.072391 0.0239755 0.001" pos="0.0671368 -0.544563 0.706447" quat="0.0662527 0.428947 0.269837 0.859536" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.108861 0.0372084 0.001" pos="0.0273213 -0.830735 0.617918" quat="0.754063 0.184266 0.0123805 -0.630303" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0971092 0.0312511 0.001" pos="0.0567084 -0.372584 0.797968" quat="0.794432 -0.490407 -0.0387925 -0.356194" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.119596 0.043065 0.001" pos="0.14753 -0.673285 0.633794" quat="0.68356 -0.235309 -0.0659966 -0.687765" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.112013 0.0439215 0.001" pos="-0.0942043 -0.770444 0.70251" quat="0.0659846 -0.366258 0.521734 -0.767655" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0791197 0.0314556 0.001" pos="0.0419247 -0.640745 0.702432" quat="0.509712 -0.36937 0.28221 -0.723959" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0701715 0.0310499 0.001" pos="0.18431 -0.469974 0.61879" quat="0.775052 0.169872 0.0128054 0.608501" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0604597 0.0246388 0.001" pos="-0.0815942 -0.451079 0.651622" quat="0.846287 -0.23785 -0.47583 -0.028477" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.04176 0.0184446 0.001" pos="0.116301 -0.514569 0.699286" quat="0.614195 -0.340218 -0.381964 -0.600931" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.0661165 0.0246723 0.001" pos="0.119936 -0.508886 0.641001" quat="0.57878 0.270263 -0.289387 0.712901" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.0903823 0.0352016 0.001" pos="0.116991 -0.560932 0.698782" quat="0.250676 -0.462309 -0.321551 -0.787424" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.0498439 0.020233 0.001" pos="0.160569 -0.515327 0.68864" quat="0.902903 -0.141311 -0.290321 -0.283745" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.0885379 0.031273 0.001" pos="0.139973 -0.497152 0.681646" quat="0.603209 0.28817 -0.23149 0.70676" material="leaf"/>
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
    <body name="avocado" pos="-0.0179807 -0.372706 0.588352" quat="0.987761 0.0653856 -0.141605 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0176896 0.0176896 0.0240773" pos="0 0 -0.000696821" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0170506 0.0170506 0.0238577" pos="0 0 0.000916367" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0227741 0.00130153 0.00184685 0.0452239" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00130153 0.00184685 0.0452239 0.00520611 0.00738742 0.0676737" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00520611 0.00738742 0.0676737 0.0117137 0.0166217 0.0901236" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0194069 0.00613672 0.588017" xyaxes="-0.999991 0.00419075 0 -2.18689e-05 -0.00521833 0.999986" fovy="69.4"/>
  </worldbody>
</mujoco>
