<mujoco model="hard-v2-232">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.282935" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.282935 0.0218108 -0.72638 0.488079" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0218108 -0.72638 0.488079 0.0200389 -0.907844 0.599306" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.0200389 -0.907844 0.599306 -0.0189194 -1.01701 0.665328" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.0200389 -0.907844 0.599306 0.0863263 -1.02926 0.654003" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.0218108 -0.72638 0.488079 0.077704 -0.768526 0.664538" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.077704 -0.768526 0.664538 0.148206 -0.828838 0.762842" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.077704 -0.768526 0.664538 0.155435 -0.827337 0.746705" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.077704 -0.768526 0.664538 0.0714532 -0.762694 0.799374" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.282935 0.094762 -0.549986 0.4511" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="0.094762 -0.549986 0.4511 0.130301 -0.592969 0.588198" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.006" fromto="0.130301 -0.592969 0.588198 0.113216 -0.588026 0.692811" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.006" fromto="0.130301 -0.592969 0.588198 0.157714 -0.647654 0.671259" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.094762 -0.549986 0.4511 0.163775 -0.603698 0.563121" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="0.163775 -0.603698 0.563121 0.211658 -0.663751 0.645549" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.163775 -0.603698 0.563121 0.182068 -0.598255 0.662614" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.012" fromto="0.01 -0.5 0.282935 0.0170361 -0.438827 0.448883" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="0.0170361 -0.438827 0.448883 0.0297185 -0.425952 0.553596" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.0297185 -0.425952 0.553596 0.0618052 -0.424663 0.631248" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.0297185 -0.425952 0.553596 0.0131319 -0.434438 0.625923" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.0297185 -0.425952 0.553596 0.0270762 -0.439155 0.619314" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="0.0170361 -0.438827 0.448883 0.0191257 -0.434092 0.587205" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.0191257 -0.434092 0.587205 -0.0141558 -0.418925 0.681037" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.0191257 -0.434092 0.587205 -0.0215623 -0.397912 0.660716" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.0191257 -0.434092 0.587205 0.0541062 -0.403513 0.661897" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.282935 -0.0636932 -0.499201 0.508381" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="-0.0636932 -0.499201 0.508381 -0.0270353 -0.502305 0.677938" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="-0.0270353 -0.502305 0.677938 0.0316746 -0.509056 0.803505" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.006" fromto="-0.0270353 -0.502305 0.677938 -0.050723 -0.537844 0.792969" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00848528" fromto="-0.0636932 -0.499201 0.508381 -0.0957032 -0.407318 0.623909" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.0957032 -0.407318 0.623909 -0.0924558 -0.36975 0.688678" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.0957032 -0.407318 0.623909 -0.125752 -0.38114 0.704629" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.0957032 -0.407318 0.623909 -0.132858 -0.37167 0.675094" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.012" fromto="0.01 -0.5 0.282935 -0.0802729 -0.619534 0.534355" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00848528" fromto="-0.0802729 -0.619534 0.534355 -0.246649 -0.690539 0.652413" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.006" fromto="-0.246649 -0.690539 0.652413 -0.340579 -0.650927 0.763838" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.006" fromto="-0.246649 -0.690539 0.652413 -0.332281 -0.695685 0.795297" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00848528" fromto="-0.0802729 -0.619534 0.534355 -0.227636 -0.633215 0.649374" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.227636 -0.633215 0.649374 -0.293676 -0.598429 0.735119" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="-0.227636 -0.633215 0.649374 -0.341487 -0.652708 0.685965" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="-0.227636 -0.633215 0.649374 -0.32085 -0.671242 0.708725" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.003" fromto="0.0493395 -0.425163 0.60108 0.0738044 -0.369864 0.590053" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.058868 0.0222017 0.001" pos="-0.369601 -0.597137 0.72733" quat="0.429883 -0.234431 -0.0749383 0.868693" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.123829 0.05 0.001" pos="-0.326058 -0.80891 0.711723" quat="0.649562 0.226738 -0.26077 -0.677243" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0800905 0.0294977 0.001" pos="-0.139394 -0.551728 0.771741" quat="0.104765 0.0222738 -0.175532 -0.97863" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0769855 0.0315621 0.001" pos="0.190756 -0.755267 0.776373" quat="0.900671 0.120166 -0.177305 0.378041" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.111689 0.0405715 0.001" pos="-0.452916 -0.683185 0.719486" quat="0.144489 0.139803 0.140255 -0.969488" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0735817 0.0251384 0.001" pos="-0.0190034 -0.561068 0.854232" quat="0.364856 -0.284302 -0.0981652 -0.881145" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0593045 0.0210025 0.001" pos="-0.375836 -0.685575 0.703414" quat="0.127125 0.162968 -0.102197 -0.973055" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.117508 0.05 0.001" pos="0.0447996 -0.889229 0.774641" quat="0.617676 -0.084668 -0.117812 -0.772934" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0644259 0.0270428 0.001" pos="0.0404881 -0.559348 0.691999" quat="0.13908 0.127986 0.519806 0.833113" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0404209 0.0169763 0.001" pos="-0.383482 -0.679762 0.781283" quat="0.12554 -0.149373 -0.146705 0.969745" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.113654 0.0421763 0.001" pos="-0.369764 -0.770341 0.733233" quat="0.388449 -0.21733 0.216797 -0.868835" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.118741 0.0499281 0.001" pos="-0.0454764 -0.352858 0.732189" quat="0.084108 0.359329 0.34575 0.862708" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0804786 0.0241877 0.001" pos="-0.277731 -0.732888 0.864264" quat="0.885584 -0.0374798 -0.397804 -0.236829" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0969208 0.0394959 0.001" pos="0.176011 -0.790368 0.807305" quat="0.963113 -0.184869 -0.128062 -0.147772" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.075147 0.0226905 0.001" pos="0.173248 -0.520591 0.649928" quat="0.876897 -0.0111067 -0.180568 0.445335" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0928656 0.0322041 0.001" pos="0.246771 -0.522593 0.62171" quat="0.851487 -0.341508 -0.185175 0.35221" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.105972 0.0401182 0.001" pos="0.216834 -0.880174 0.663264" quat="0.896402 -0.127973 0.342508 -0.250549" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.044099 0.015 0.001" pos="0.0666922 -0.551897 0.697599" quat="0.297549 -0.133629 -0.497217 0.80398" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0439343 0.0172297 0.001" pos="-0.0735476 -1.02925 0.64995" quat="0.145797 0.0938697 0.198625 -0.964614" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0919153 0.0360959 0.001" pos="0.19712 -0.764069 0.822139" quat="0.792994 0.25711 -0.293083 0.468143" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0560592 0.024199 0.001" pos="-0.0946325 -0.315958 0.688911" quat="0.749445 0.426808 0.105926 0.494921" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0876148 0.031852 0.001" pos="-0.106838 -0.286154 0.63662" quat="0.660005 0.0207406 0.222013 0.717407" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0864323 0.0319272 0.001" pos="-0.0679832 -0.302506 0.73234" quat="0.85637 -0.22671 -0.261043 0.383523" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.119163 0.0381715 0.001" pos="-0.289533 -0.464362 0.738012" quat="0.666198 0.267616 0.245479 0.651385" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.087144 0.0340135 0.001" pos="-0.262626 -0.629859 0.817037" quat="0.841137 0.0114989 -0.385803 0.37883" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.103383 0.0454697 0.001" pos="0.123939 -0.939644 0.751364" quat="0.573001 0.227467 -0.340354 -0.709992" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0568271 0.0225196 0.001" pos="-0.243381 -0.587261 0.777027" quat="0.844286 -0.218345 -0.488919 0.021548" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0641005 0.0229079 0.001" pos="-0.391678 -0.652486 0.772041" quat="0.293961 0.0511607 0.445394 0.844153" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.121331 0.043054 0.001" pos="0.286127 -0.639646 0.646377" quat="0.999609 -0.00430685 0.00569825 -0.0270237" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.087528 0.0347183 0.001" pos="0.248352 -0.748201 0.600452" quat="0.792148 -0.226822 0.394185 -0.407029" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0564992 0.0235791 0.001" pos="0.00580265 -0.367364 0.645018" quat="0.580277 0.319898 0.10581 0.74145" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.114116 0.034464 0.001" pos="-0.182362 -0.449305 0.76561" quat="0.534075 -0.15186 -0.459138 -0.693466" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0696111 0.0233827 0.001" pos="0.044384 -0.45293 0.729737" quat="0.902694 0.149856 -0.371722 -0.156552" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0707696 0.0251762 0.001" pos="0.127581 -0.745956 0.778333" quat="0.770442 0.0163953 -0.496152 0.399979" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.109665 0.0425154 0.001" pos="-0.0146684 -0.402149 0.828113" quat="0.491981 0.372949 0.0996357 0.780344" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0811499 0.0321261 0.001" pos="0.136451 -0.692696 0.68606" quat="0.135613 -0.375062 0.250029 -0.882283" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.057374 0.0201929 0.001" pos="-0.0342581 -0.405722 0.623639" quat="0.264584 0.0356169 -0.469168 0.841789" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0617571 0.0262269 0.001" pos="-0.375393 -0.636558 0.673368" quat="0.148381 -0.250208 -0.2588 0.921087" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0605668 0.0263378 0.001" pos="-0.0502178 -0.410799 0.587361" quat="0.0823726 0.0969738 0.6027 0.787759" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0899379 0.0358891 0.001" pos="-0.3625 -0.623607 0.773497" quat="0.218132 0.512534 -0.109752 0.823215" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0713455 0.0292786 0.001" pos="-0.287979 -0.655055 0.857281" quat="0.835886 0.240484 -0.321789 0.37405" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0469706 0.0193546 0.001" pos="-0.327442 -0.666599 0.682075" quat="0.237614 -0.0390499 0.315618 0.917823" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.124491 0.038787 0.001" pos="0.18293 -0.357097 0.616366" quat="0.941224 -0.21969 -0.00320671 0.25656" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0827784 0.029737 0.001" pos="-0.21952 -0.40876 0.706941" quat="0.143113 0.00520372 -0.118347 -0.982591" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.115082 0.0487633 0.001" pos="0.155089 -0.855397 0.82158" quat="0.591619 -0.684295 0.183815 -0.38463" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0974502 0.0317823 0.001" pos="0.113397 -0.804227 0.866898" quat="0.0467583 0.585696 0.122989 0.799779" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0425614 0.0182384 0.001" pos="0.121321 -0.643536 0.688774" quat="0.714772 -0.167726 -0.0609972 -0.676201" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0446969 0.0180541 0.001" pos="0.213078 -0.64838 0.656183" quat="0.931397 -0.356139 0.0554122 -0.0509406" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0654244 0.024111 0.001" pos="0.0271505 -0.446015 0.724517" quat="0.491323 -0.3027 -0.336595 -0.744095" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0708065 0.0218584 0.001" pos="0.0212397 -1.05675 0.678822" quat="0.469618 -0.0502966 -0.403852 -0.783475" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.121443 0.0497669 0.001" pos="-0.232407 -0.345458 0.593662" quat="0.192987 -0.197648 0.154387 0.948607" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.099423 0.038517 0.001" pos="-0.0931298 -0.476841 0.624175" quat="0.172814 -0.0761448 0.432625 -0.881574" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0815613 0.0247939 0.001" pos="-0.0891377 -0.972061 0.688482" quat="0.0850113 0.238052 -0.212906 0.943809" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0722257 0.0303206 0.001" pos="0.037944 -1.05387 0.720245" quat="0.900943 -0.119401 -0.312834 -0.276006" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.109479 0.0410955 0.001" pos="0.205509 -0.655812 0.737777" quat="0.911552 0.189273 -0.27469 -0.240403" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0474961 0.0173605 0.001" pos="-0.291637 -0.535983 0.736566" quat="0.70889 0.117421 0.0977265 0.688576" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.110815 0.0387613 0.001" pos="-0.0711564 -0.372927 0.661665" quat="0.231618 0.236575 0.212408 0.919385" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0625668 0.0263209 0.001" pos="0.00761024 -0.585211 0.812209" quat="0.830625 -0.431372 0.0327546 -0.350582" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.102489 0.0368377 0.001" pos="0.247844 -0.865683 0.712657" quat="0.838211 0.470566 0.113885 -0.250998" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.104712 0.0414765 0.001" pos="-0.257181 -0.613549 0.825376" quat="0.850722 0.106497 -0.423418 0.292657" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0646807 0.0227751 0.001" pos="-0.303617 -0.706855 0.796142" quat="0.585757 -0.459681 -0.207745 -0.634369" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0476396 0.0151715 0.001" pos="0.201257 -0.836986 0.733725" quat="0.961798 0.167539 0.176908 -0.124813" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0848069 0.0322536 0.001" pos="-0.0162528 -0.442585 0.686718" quat="0.0143866 -0.355272 0.213908 -0.909845" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0442616 0.0182343 0.001" pos="-0.37954 -0.694753 0.772398" quat="0.368767 -0.18786 0.250062 -0.875322" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0513578 0.015502 0.001" pos="0.208529 -0.801284 0.76513" quat="0.97558 -0.0526642 -0.0290752 0.211246" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0401319 0.015 0.001" pos="0.150368 -0.648685 0.619964" quat="0.554426 -0.104567 -0.188831 -0.803754" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.109691 0.0490138 0.001" pos="0.187535 -0.917124 0.673645" quat="0.766699 -0.308922 0.445489 -0.343919" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0482777 0.0211319 0.001" pos="-0.0566777 -0.405769 0.598963" quat="0.179201 -0.0435556 0.641247 0.744844" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0572175 0.0207247 0.001" pos="-0.375301 -0.73022 0.74942" quat="0.260125 0.111887 0.026355 -0.958708" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0958455 0.0293863 0.001" pos="-0.0244219 -0.437868 0.864165" quat="0.333404 0.384626 0.0891249 0.856132" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0459138 0.0193692 0.001" pos="0.270868 -0.652284 0.642558" quat="0.974224 0.207865 0.0315074 0.0817739" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0699173 0.022929 0.001" pos="0.0178583 -0.588464 0.823741" quat="0.656548 0.0804659 -0.325777 -0.675529" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.119022 0.0413075 0.001" pos="0.30193 -0.725898 0.574619" quat="0.903708 0.215096 0.163963 -0.331906" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0412432 0.0165904 0.001" pos="0.180436 -0.705341 0.633104" quat="0.537526 -0.0123183 0.0117051 -0.843076" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0445632 0.0185391 0.001" pos="-0.342253 -0.706228 0.77264" quat="0.476004 -0.333561 0.0450256 -0.812484" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0983226 0.0315744 0.001" pos="0.031391 -0.864553 0.818084" quat="0.526673 -0.208507 0.0708921 -0.821045" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.110737 0.0351849 0.001" pos="0.200652 -1.04677 0.604681" quat="0.976808 -0.0217188 0.202276 -0.0667794" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.111696 0.0455781 0.001" pos="-0.0305163 -0.271272 0.646642" quat="0.75906 -0.413499 -0.118896 0.488579" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0863541 0.0342946 0.001" pos="-0.032384 -0.297595 0.657822" quat="0.853882 0.264769 0.23038 0.384328" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.115945 0.0434853 0.001" pos="-0.137424 -0.451595 0.767972" quat="0.418404 -0.507544 -0.107597 -0.745493" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0472003 0.0155354 0.001" pos="0.0436337 -1.06382 0.639261" quat="0.476959 -0.0840278 0.261088 -0.835034" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.047263 0.0154687 0.001" pos="0.0313909 -1.04518 0.644534" quat="0.457875 0.0083639 -0.12191 -0.880578" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0927428 0.0365919 0.001" pos="0.00170338 -0.396563 0.727859" quat="0.968559 0.0237766 -0.225425 -0.102529" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0868788 0.0343614 0.001" pos="0.161328 -0.409093 0.616016" quat="0.99391 -0.0240974 0.0733099 0.0786594" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0488975 0.0194529 0.001" pos="0.0677095 -0.451975 0.654116" quat="0.928406 0.25504 -0.259108 -0.0766828" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.116465 0.045586 0.001" pos="-0.144408 -0.3919 0.621083" quat="0.0307019 -0.123946 -0.0574516 0.990149" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0592845 0.0247078 0.001" pos="-0.00117031 -0.490223 0.682692" quat="0.650208 -0.296129 -0.0324376 -0.698917" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0653106 0.0266518 0.001" pos="0.0890974 -0.452926 0.802162" quat="0.92225 0.0834281 0.0429953 0.375029" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.101196 0.0356968 0.001" pos="-0.193072 -0.295959 0.670078" quat="0.411255 -0.155924 -0.0875978 0.893803" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0781843 0.029619 0.001" pos="-0.0388925 -0.448425 0.808165" quat="0.388667 0.316703 -0.0775327 0.861758" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.116083 0.0442995 0.001" pos="-0.0624341 -0.268712 0.698965" quat="0.857164 0.0837175 -0.100787 0.498099" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0835847 0.0366631 0.001" pos="-0.0770997 -0.47412 0.624345" quat="0.165869 0.12187 -0.547637 -0.811005" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.102912 0.0369177 0.001" pos="0.185604 -0.786072 0.760162" quat="0.976367 0.126965 -0.161753 -0.0665117" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0668948 0.0222218 0.001" pos="-0.362982 -0.69191 0.754579" quat="0.572176 -0.203425 -0.517961 -0.602453" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0899849 0.0366299 0.001" pos="0.237529 -0.808939 0.692008" quat="0.977488 0.0928677 0.188853 0.0151002" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0786331 0.0328303 0.001" pos="-0.075142 -0.328955 0.626932" quat="0.462475 -0.00136837 0.38773 0.797358" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.101692 0.0328022 0.001" pos="-0.109143 -0.468289 0.671517" quat="0.259043 -0.165753 0.205505 -0.92908" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.103455 0.0312854 0.001" pos="-0.0648462 -1.00863 0.774195" quat="0.126085 0.538743 -0.127069 0.823233" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.100329 0.0319005 0.001" pos="-0.389373 -0.606944 0.760036" quat="0.419086 0.0242757 0.113309 0.900521" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0703298 0.022518 0.001" pos="-0.0663033 -0.403967 0.632465" quat="0.185752 0.00604355 -0.174912 0.966884" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.057104 0.0186611 0.001" pos="-0.375053 -0.742446 0.766233" quat="0.340474 0.128056 -0.104532 -0.925609" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0697823 0.0265839 0.001" pos="0.1596 -0.760716 0.799628" quat="0.810316 -0.0641102 -0.457211 0.360882" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0670322 0.0269653 0.001" pos="0.154892 -0.523952 0.68219" quat="0.537561 0.218729 0.0828364 0.810138" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0442091 0.0196886 0.001" pos="-0.0553392 -0.37685 0.674762" quat="0.389005 -0.0299199 0.0655825 0.918411" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.111701 0.05 0.001" pos="0.259352 -0.77731 0.749791" quat="0.94054 0.286158 0.0654244 0.170934" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.124173 0.05 0.001" pos="0.18441 -0.378095 0.625001" quat="0.965974 -0.20856 0.0921418 0.122091" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.096134 0.0354124 0.001" pos="-0.0456068 -0.52173 0.601539" quat="0.444163 0.107807 -0.225238 -0.860445" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0950194 0.0397438 0.001" pos="-0.125646 -0.274371 0.651713" quat="0.565545 -0.178501 -0.0462982 0.803836" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.122842 0.0407251 0.001" pos="0.236546 -0.610573 0.749362" quat="0.893044 -0.38619 -0.164216 -0.162369" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0513128 0.0192894 0.001" pos="-0.095203 -0.416971 0.751322" quat="0.854337 -0.0212077 -0.403995 -0.326261" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.108109 0.0458144 0.001" pos="0.243807 -0.791399 0.704362" quat="0.85418 -0.504346 0.0543608 0.114261" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0773056 0.0310965 0.001" pos="0.0414138 -0.527945 0.611892" quat="0.687791 -0.319444 0.246106 -0.603599" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.099244 0.0435041 0.001" pos="-0.0782852 -0.369034 0.634053" quat="0.301012 0.047875 -0.0685793 0.949945" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0977231 0.0368159 0.001" pos="-0.397751 -0.577122 0.635739" quat="0.280293 -0.306463 -0.250671 0.87446" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0646214 0.0282515 0.001" pos="-0.0268018 -0.340427 0.685257" quat="0.647202 0.0414201 0.00776319 0.761152" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0754668 0.0302064 0.001" pos="-0.251227 -0.728816 0.811941" quat="0.842802 0.275719 -0.455291 -0.0798444" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.101985 0.0315009 0.001" pos="0.0745599 -0.311472 0.65791" quat="0.714069 0.211232 0.0375482 0.66639" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0730617 0.025289 0.001" pos="0.221725 -0.633421 0.598509" quat="0.947557 0.275401 0.037474 -0.157751" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0442066 0.0156951 0.001" pos="-0.285445 -0.665425 0.676982" quat="0.352562 -0.120303 0.120281 -0.920195" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0583474 0.0247032 0.001" pos="-0.353306 -0.658989 0.751646" quat="0.501317 -0.304984 -0.6377 -0.499004" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.117853 0.0466644 0.001" pos="-0.0707582 -0.263121 0.717421" quat="0.817523 -0.167454 -0.198936 0.513848" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0529997 0.0231026 0.001" pos="-0.327645 -0.705097 0.652992" quat="0.421673 0.275614 0.115974 -0.856025" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.102164 0.0385346 0.001" pos="-0.353728 -0.691034 0.763298" quat="0.326258 -0.330777 0.346644 -0.81485" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.119665 0.0421374 0.001" pos="0.184236 -0.390035 0.597076" quat="0.861404 0.485479 0.126763 0.0788915" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0754181 0.0243909 0.001" pos="-0.369962 -0.766711 0.76043" quat="0.447595 -0.00856011 0.10772 -0.887683" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.123486 0.0392946 0.001" pos="-0.433973 -0.786091 0.771099" quat="0.351122 0.0864501 0.00938661 -0.932283" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0811581 0.0308061 0.001" pos="0.0383973 -0.562306 0.798782" quat="0.932726 -0.249605 -0.134902 -0.222535" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0792745 0.0306796 0.001" pos="-0.264571 -0.714469 0.752121" quat="0.724673 -0.211765 -0.357778 -0.549545" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.10818 0.0353968 0.001" pos="-0.112081 -0.490316 0.681237" quat="0.297467 0.0406613 -0.245948 -0.921613" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0597051 0.0225754 0.001" pos="-0.389112 -0.609312 0.649493" quat="0.304267 -0.278169 -0.0417084 0.910112" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0621207 0.0266064 0.001" pos="-0.37023 -0.594883 0.716817" quat="0.485665 0.0457738 -0.388259 0.78185" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.110534 0.0418517 0.001" pos="-0.0362669 -1.10912 0.581827" quat="0.607849 0.247839 0.258122 -0.70885" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.061839 0.0236684 0.001" pos="0.054877 -0.352168 0.655758" quat="0.574669 0.353091 0.164666 0.7197" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0502218 0.0170877 0.001" pos="-0.33833 -0.755396 0.77149" quat="0.50463 -0.259163 0.316325 -0.760343" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.067923 0.0225087 0.001" pos="-0.309495 -0.773783 0.764246" quat="0.670281 -0.0445773 -0.135584 -0.728253" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0752594 0.0250899 0.001" pos="-0.10342 -0.430635 0.67459" quat="0.0720458 0.0179675 0.255254 -0.964019" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0699662 0.0256695 0.001" pos="-0.113735 -0.544812 0.711235" quat="0.184075 0.0336773 -0.0510412 -0.981008" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0851435 0.0378488 0.001" pos="-0.116022 -0.601189 0.758395" quat="0.365333 0.127705 -0.166129 -0.906986" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0480954 0.0203045 0.001" pos="0.046746 -0.376677 0.603409" quat="0.809456 -0.134328 -0.355475 0.447632" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0639307 0.0265187 0.001" pos="0.0272921 -0.512902 0.596776" quat="0.684601 -0.161844 0.137408 -0.697314" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0816765 0.0272214 0.001" pos="-0.245616 -0.587504 0.818289" quat="0.773604 -0.387424 -0.473782 -0.164228" material="leaf"/>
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
    <body name="avocado" pos="0.0386027 -0.385049 0.517206" quat="0.984965 -0.0793237 0.153465 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0175321 0.0175321 0.0181981" pos="0 0 -0.00362811" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0137894 0.0137894 0.017055" pos="0 0 0.00477121" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0198262 0.00123901 0.000305961 0.0403887" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00123901 0.000305961 0.0403887 0.00495605 0.00122384 0.0609511" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00495605 0.00122384 0.0609511 0.0111511 0.00275365 0.0815135" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.00944532 -0.0467174 0.523703" xyaxes="-0.989697 -0.143175 0 0.00716676 -0.0495402 0.998746" fovy="69.4"/>
  </worldbody>
</mujoco>
