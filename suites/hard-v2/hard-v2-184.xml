<mujoco model="hard-v2-184">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.303179" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.303179 0.0253034 -0.412222 0.518198" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0253034 -0.412222 0.518198 0.100718 -0.337133 0.634416" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.100718 -0.337133 0.634416 0.118865 -0.329135 0.655763" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.100718 -0.337133 0.634416 0.103107 -0.328334 0.65795" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.0253034 -0.412222 0.518198 0.109221 -0.370427 0.670104" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.109221 -0.370427 0.670104 0.11722 -0.343341 0.69446" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.109221 -0.370427 0.670104 0.178901 -0.383727 0.753129" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="0.0253034 -0.412222 0.518198 0.100019 -0.329366 0.616812" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.100019 -0.329366 0.616812 0.101648 -0.321484 0.634828" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.100019 -0.329366 0.616812 0.10889 -0.322103 0.634758" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.012" fromto="0.01 -0.5 0.303179 -0.0474836 -0.561039 0.451607" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.0069282" fromto="-0.0474836 -0.561039 0.451607 -0.045508 -0.52957 0.555456" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.045508 -0.52957 0.555456 -0.0904449 -0.503392 0.612724" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="-0.045508 -0.52957 0.555456 -0.0798953 -0.50948 0.617102" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.045508 -0.52957 0.555456 -0.0561765 -0.463703 0.602756" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="-0.0474836 -0.561039 0.451607 -0.0477993 -0.553884 0.5867" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.0477993 -0.553884 0.5867 -0.0746613 -0.58231 0.670621" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.0477993 -0.553884 0.5867 -0.0851962 -0.541753 0.673649" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="-0.0474836 -0.561039 0.451607 -0.0579776 -0.633857 0.529773" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.0579776 -0.633857 0.529773 -0.0935178 -0.645485 0.590248" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.0579776 -0.633857 0.529773 -0.102878 -0.680801 0.564705" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.303179 0.0516481 -0.692457 0.489598" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="0.0516481 -0.692457 0.489598 0.0925011 -0.872876 0.538411" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="0.0925011 -0.872876 0.538411 0.131565 -0.954512 0.626666" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="0.0925011 -0.872876 0.538411 0.141144 -0.952727 0.626419" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="0.0516481 -0.692457 0.489598 0.0383278 -0.811448 0.659165" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="0.0383278 -0.811448 0.659165 0.0578712 -0.828738 0.793195" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.006" fromto="0.0383278 -0.811448 0.659165 -0.00816729 -0.938728 0.746126" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.303179 0.158413 -0.566121 0.513755" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="0.158413 -0.566121 0.513755 0.211141 -0.585673 0.669092" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.211141 -0.585673 0.669092 0.238423 -0.641891 0.755372" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.211141 -0.585673 0.669092 0.296002 -0.616997 0.752263" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.211141 -0.585673 0.669092 0.262324 -0.546675 0.753592" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="0.158413 -0.566121 0.513755 0.334427 -0.601051 0.621206" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.334427 -0.601051 0.621206 0.443615 -0.658115 0.648575" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.334427 -0.601051 0.621206 0.430517 -0.54049 0.743353" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="0.158413 -0.566121 0.513755 0.34719 -0.588974 0.57038" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="0.34719 -0.588974 0.57038 0.457367 -0.539126 0.652763" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="0.34719 -0.588974 0.57038 0.484303 -0.650864 0.59246" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.003" fromto="0.100019 -0.329366 0.616812 -0.0152088 -0.373042 0.611509" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.112078 0.0418055 0.001" pos="0.207659 -0.581685 0.862647" quat="0.302925 -0.440441 -0.244991 -0.808843" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.042483 0.0170685 0.001" pos="0.244896 -0.583295 0.788749" quat="0.620354 -0.16703 -0.510173 -0.571826" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0486191 0.0167514 0.001" pos="0.0369488 -0.966502 0.781347" quat="0.916928 0.11757 -0.327036 -0.196132" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0588324 0.0203897 0.001" pos="0.171402 -0.3042 0.631249" quat="0.987343 0.0540939 -0.0277801 0.146475" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.123512 0.0387876 0.001" pos="-0.11074 -0.386348 0.552769" quat="0.598209 -0.0400368 0.166053 0.782923" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0522454 0.0210509 0.001" pos="0.0505989 -0.947564 0.759508" quat="0.920915 -0.146647 -0.196628 -0.302897" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0725717 0.0267118 0.001" pos="0.0767847 -0.941743 0.672016" quat="-0.00399093 -0.459592 0.152264 -0.874971" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0881312 0.0382099 0.001" pos="-0.0400923 -0.419328 0.612046" quat="0.792942 0.00650416 -0.109255 0.599387" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0744158 0.0269635 0.001" pos="-0.0183411 -1.00242 0.686586" quat="0.549504 0.362589 0.0789903 -0.748556" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.083809 0.0358294 0.001" pos="0.0337699 -0.307713 0.725152" quat="0.29232 0.0455567 -0.507298 0.809396" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.119377 0.0415907 0.001" pos="-0.0726311 -0.666027 0.705203" quat="0.661263 -0.253506 -0.0671108 -0.702825" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.105752 0.0416565 0.001" pos="0.42193 -0.481207 0.747068" quat="0.517507 0.343701 -0.329622 0.710919" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.104215 0.0325347 0.001" pos="0.238957 -0.608916 0.852548" quat="0.556655 -0.303533 -0.377594 -0.674852" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.107528 0.0451095 0.001" pos="0.334471 -0.490972 0.779665" quat="0.385245 0.305842 -0.144829 0.858529" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0569607 0.0190034 0.001" pos="0.00598985 -0.446209 0.625781" quat="0.959949 0.0388828 -0.200131 0.192183" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0573567 0.0191623 0.001" pos="0.414197 -0.565703 0.809182" quat="0.294806 -0.548011 -0.0997527 -0.776416" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0887602 0.0296835 0.001" pos="-0.18105 -0.553324 0.606143" quat="0.226939 -0.104744 0.513477 -0.820895" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0928259 0.0329477 0.001" pos="-0.0251316 -0.699695 0.647608" quat="0.826932 -0.324102 -0.22215 -0.402234" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.101767 0.0408305 0.001" pos="-0.170376 -0.442278 0.556288" quat="0.365839 -0.097672 0.385959 0.841224" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0712223 0.0237843 0.001" pos="0.370415 -0.590598 0.7195" quat="0.846867 0.474326 0.236485 0.0436705" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0875083 0.0289271 0.001" pos="-0.159888 -0.572689 0.627769" quat="0.317436 0.0951777 -0.417574 -0.846054" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0579779 0.0236746 0.001" pos="-0.111989 -0.713316 0.579196" quat="0.581712 -0.0751213 0.146988 -0.796468" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0615614 0.0219843 0.001" pos="0.379547 -0.487294 0.722012" quat="0.59755 -0.0411422 -0.227271 0.767847" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.103766 0.0389506 0.001" pos="0.265625 -0.625436 0.842424" quat="0.662111 -0.274784 -0.304541 -0.627182" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.106011 0.0475302 0.001" pos="-0.0807399 -0.652336 0.713413" quat="0.640784 -0.289945 -0.0210339 -0.710553" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0418505 0.0182195 0.001" pos="0.409536 -0.694599 0.628462" quat="0.591066 0.418131 -0.283074 -0.629028" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0769934 0.0249698 0.001" pos="0.4626 -0.728033 0.591883" quat="0.720537 0.289846 0.185466 -0.602011" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.122289 0.0411084 0.001" pos="0.160488 -0.47727 0.792968" quat="0.303811 0.324042 0.106304 0.889604" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0663384 0.0229002 0.001" pos="0.194403 -0.32025 0.683255" quat="0.959395 0.232416 0.101666 0.12332" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0959983 0.0409222 0.001" pos="0.0105535 -0.641987 0.702022" quat="0.876654 -0.320737 -0.0776749 -0.350104" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0554272 0.018017 0.001" pos="0.436056 -0.695993 0.585738" quat="0.735566 -0.0914746 0.0621802 -0.668363" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0963552 0.0292164 0.001" pos="0.136357 -0.314714 0.817938" quat="0.595933 0.191301 -0.449091 0.63764" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0715402 0.0249602 0.001" pos="-0.0479881 -0.490802 0.687075" quat="0.790829 0.346253 -0.422024 0.276758" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0411513 0.015 0.001" pos="-0.0263077 -0.594848 0.692234" quat="0.398837 -0.867551 0.0152586 -0.296735" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.104479 0.0403972 0.001" pos="0.142183 -1.04652 0.559305" quat="0.668232 0.301717 0.0235099 -0.679618" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0584099 0.0221597 0.001" pos="0.160497 -0.344131 0.812142" quat="0.477488 0.382955 -0.236608 0.754565" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0775276 0.0298169 0.001" pos="0.181835 -0.915357 0.693757" quat="0.728771 0.490447 -0.207923 0.430259" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0967137 0.0313186 0.001" pos="0.466251 -0.707813 0.660016" quat="0.696838 -0.375094 -0.164894 -0.588669" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.10477 0.0425193 0.001" pos="-0.147187 -0.493477 0.656168" quat="0.0321181 -0.31795 -0.0529472 -0.946083" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0785323 0.0319223 0.001" pos="0.46301 -0.608538 0.798405" quat="0.819864 0.0539861 -0.388565 -0.417044" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0453059 0.0155059 0.001" pos="-0.137751 -0.514153 0.663016" quat="0.253432 -0.00623194 0.325461 0.910938" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0940916 0.0410412 0.001" pos="0.0638423 -1.01625 0.669903" quat="0.379348 0.0424036 -0.603609 -0.699966" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.117244 0.0474228 0.001" pos="0.476286 -0.750025 0.559279" quat="0.759668 0.215469 0.291251 -0.540046" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0470079 0.0189484 0.001" pos="0.1758 -0.982049 0.596178" quat="0.90878 -0.221145 0.278604 -0.218158" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0451723 0.0153868 0.001" pos="-0.0621453 -0.635244 0.648565" quat="0.694523 0.259442 -0.217636 -0.634793" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0515616 0.0162437 0.001" pos="-0.0454826 -0.529036 0.689655" quat="0.754279 0.297068 -0.235178 0.536195" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0501954 0.0160146 0.001" pos="-0.123948 -0.525605 0.612742" quat="0.189094 -0.0728438 0.106513 0.973443" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0544698 0.0187197 0.001" pos="-0.0257665 -0.477618 0.636172" quat="0.899942 -0.0294984 -0.319211 0.295531" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0561688 0.0180106 0.001" pos="0.300353 -0.493444 0.726761" quat="0.879486 0.00383218 0.204321 0.429818" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0743353 0.0285678 0.001" pos="0.138812 -0.859538 0.784052" quat="0.963234 -0.191778 0.00811775 -0.18798" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0786364 0.0320922 0.001" pos="0.0930589 -1.03304 0.623996" quat="0.481509 -0.106701 0.213738 -0.843256" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.057897 0.0204698 0.001" pos="0.0320576 -0.887913 0.711641" quat="0.644258 -0.000545119 -0.111758 -0.756599" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.106856 0.0392166 0.001" pos="0.331063 -0.513439 0.788808" quat="0.835993 0.0997706 -0.195522 0.502924" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0768309 0.0281087 0.001" pos="0.138548 -0.41916 0.827402" quat="0.432546 -0.307886 -0.412412 -0.740289" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0572392 0.0245255 0.001" pos="-0.109826 -0.58133 0.619172" quat="0.532857 0.321232 0.0929087 0.77733" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0599716 0.0209927 0.001" pos="0.172643 -0.656463 0.779295" quat="0.231433 -0.18051 -0.328816 -0.897627" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0933562 0.0289518 0.001" pos="-0.0725398 -0.593183 0.681003" quat="0.642722 -0.317261 -0.182954 -0.672891" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0900885 0.0349653 0.001" pos="-0.0360794 -0.926891 0.631851" quat="0.299743 0.382793 -0.109556 -0.866961" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0762734 0.0252913 0.001" pos="0.107544 -0.756115 0.807772" quat="0.883167 -0.0229418 -0.167046 0.437704" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0815202 0.0267828 0.001" pos="-0.0101692 -0.892982 0.786023" quat="0.374888 -0.176909 0.0821579 -0.906318" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.101232 0.044572 0.001" pos="-0.143898 -0.410004 0.554936" quat="0.308319 -0.14814 0.139579 0.929253" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.101376 0.033725 0.001" pos="-0.126817 -0.397983 0.542066" quat="0.315771 -0.30311 -0.100832 0.893446" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0495574 0.0178707 0.001" pos="-0.0404256 -0.557903 0.717265" quat="0.920108 0.0122993 -0.368897 -0.131013" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0981223 0.0313041 0.001" pos="-0.0376357 -0.727826 0.638153" quat="0.764402 -0.376042 -0.0689758 -0.519158" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.107677 0.0424786 0.001" pos="0.502827 -0.758727 0.537032" quat="0.717408 -0.246632 0.47001 -0.451209" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0425898 0.0164871 0.001" pos="0.45603 -0.582883 0.772822" quat="0.833921 -0.161511 -0.213324 -0.482684" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.105474 0.0344941 0.001" pos="0.0723573 -1.05143 0.632728" quat="0.447838 -0.118145 0.170958 -0.86963" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0978928 0.0400042 0.001" pos="-0.165706 -0.578823 0.598261" quat="0.30814 0.0215918 -0.152607 -0.938773" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.120699 0.0467193 0.001" pos="0.234601 -0.738105 0.662869" quat="0.714598 -0.178571 0.368168 -0.567375" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0563077 0.0189346 0.001" pos="-0.122836 -0.447721 0.583979" quat="0.475957 0.183915 0.620191 0.595822" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0828701 0.0261318 0.001" pos="0.197274 -1.004 0.569341" quat="0.739219 0.515492 0.0308064 -0.432289" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0905677 0.0279173 0.001" pos="-0.00953825 -0.905518 0.77266" quat="0.378559 0.262303 -0.694555 -0.552706" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.123316 0.05 0.001" pos="-0.178356 -0.640716 0.674866" quat="0.372846 0.0944449 -0.325979 -0.863599" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0839326 0.0281699 0.001" pos="-0.171943 -0.589417 0.660203" quat="0.0524308 0.0169264 0.391452 -0.918548" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.10489 0.045373 0.001" pos="0.204805 -1.03415 0.565667" quat="0.871516 -0.0771898 0.322698 -0.361065" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0711273 0.0292194 0.001" pos="-0.0753026 -0.58307 0.646731" quat="0.732269 0.26368 -0.238669 0.580768" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.094294 0.0335196 0.001" pos="0.511529 -0.599665 0.510303" quat="0.877322 -0.26195 0.314277 0.250837" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.110768 0.0455263 0.001" pos="-0.167825 -0.458438 0.638418" quat="0.327238 -0.18427 -0.285029 0.881883" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0886915 0.0353848 0.001" pos="0.261617 -0.61547 0.84789" quat="-0.0678888 0.58817 0.0946263 0.800308" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0760502 0.033942 0.001" pos="0.323694 -0.608207 0.75259" quat="0.93461 0.144268 -0.14057 -0.293139" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.118766 0.0493801 0.001" pos="-0.168012 -0.538288 0.596246" quat="0.444062 0.00160059 -0.140633 0.884889" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0555975 0.0222335 0.001" pos="0.468197 -0.595438 0.743588" quat="0.832727 0.401399 -0.267076 -0.272239" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0944113 0.0410009 0.001" pos="-0.103551 -0.645019 0.679951" quat="0.58857 0.121374 -0.407853 -0.687393" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0892885 0.0277144 0.001" pos="0.498793 -0.745213 0.550453" quat="0.728938 0.195244 0.102703 -0.64806" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.111537 0.0405998 0.001" pos="0.322006 -0.52508 0.83525" quat="0.727247 0.271781 -0.231873 0.586073" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0670257 0.0209255 0.001" pos="0.452074 -0.464709 0.720531" quat="0.71105 -0.354702 -0.102833 0.598348" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0841123 0.036772 0.001" pos="0.269794 -0.709493 0.694845" quat="0.810427 0.202124 0.0876821 -0.542832" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0806759 0.0355868 0.001" pos="-0.0330678 -0.473304 0.713326" quat="0.727575 0.485921 0.0160863 0.484001" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0463007 0.0157668 0.001" pos="-0.148275 -0.514356 0.5956" quat="0.044 0.162388 -0.295894 -0.940288" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0660252 0.0230222 0.001" pos="-0.101395 -0.435127 0.598514" quat="0.583109 -0.0944789 0.00946818 0.806826" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0635791 0.0248131 0.001" pos="0.17213 -0.343036 0.662076" quat="0.97202 -0.0604777 -0.168935 -0.151592" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0684535 0.0227066 0.001" pos="0.474075 -0.606038 0.745054" quat="0.915886 -0.0969304 -0.0921913 -0.378495" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0753408 0.025667 0.001" pos="-0.0930904 -0.452602 0.681597" quat="0.665638 0.0949641 0.0247295 0.739795" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0479018 0.0176128 0.001" pos="0.117382 -0.837439 0.782229" quat="0.994873 0.0383062 -0.0410473 -0.0841175" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.121863 0.05 0.001" pos="0.527195 -0.613107 0.740855" quat="0.622575 0.665436 -0.136198 0.388645" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.103094 0.033561 0.001" pos="-0.0686811 -0.427825 0.699984" quat="0.653638 0.377731 0.191821 0.627121" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0954188 0.0364767 0.001" pos="-0.114157 -0.643916 0.650374" quat="0.509192 0.126118 -0.406102 -0.748264" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0762463 0.0305957 0.001" pos="0.208778 -0.479419 0.766836" quat="0.482254 0.161431 -0.0407448 0.860065" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0550871 0.0168788 0.001" pos="0.436557 -0.584085 0.797899" quat="0.70649 -0.209676 -0.386126 -0.554811" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0753357 0.0263993 0.001" pos="0.0239909 -0.910681 0.808657" quat="0.465309 -0.311534 0.313475 -0.76692" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0960194 0.0418382 0.001" pos="-0.0453306 -1.01592 0.67552" quat="0.524183 0.24054 0.249705 -0.77783" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.121873 0.05 0.001" pos="0.299725 -0.338199 0.707709" quat="0.948423 0.20461 0.203314 0.131496" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0882058 0.0326907 0.001" pos="-0.0539569 -0.535277 0.699906" quat="0.794873 -0.135728 -0.528627 -0.265158" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0417194 0.015 0.001" pos="0.260597 -0.645273 0.777293" quat="0.394064 -0.419053 -0.0471544 -0.81663" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.109286 0.0375998 0.001" pos="0.332366 -0.733276 0.727692" quat="0.629565 -0.49994 0.458151 -0.379217" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0727626 0.0296943 0.001" pos="0.330133 -0.623051 0.669399" quat="0.952934 0.0637625 0.262273 -0.138071" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.106664 0.0327687 0.001" pos="0.330261 -0.635521 0.701819" quat="0.941223 -0.21456 0.0174894 -0.260303" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0513775 0.0174977 0.001" pos="0.153114 -0.28023 0.628717" quat="0.783656 -0.39923 -0.00575436 0.475883" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.118252 0.05 0.001" pos="0.202036 -0.240448 0.601237" quat="0.779249 -0.452605 0.0108554 0.433361" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0612913 0.0231831 0.001" pos="-0.0661728 -0.7401 0.588326" quat="0.554361 -0.63769 0.23568 -0.480094" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.112997 0.0467454 0.001" pos="0.448921 -0.420959 0.626593" quat="0.736953 -0.00920077 0.0530145 0.673799" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0579309 0.0205528 0.001" pos="0.105219 -0.909913 0.66817" quat="0.284244 0.567164 -0.14736 0.758825" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0587058 0.0201258 0.001" pos="0.027597 -0.966464 0.689711" quat="0.712004 0.390428 -0.00116325 -0.583622" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0872129 0.0381532 0.001" pos="0.348392 -0.525121 0.708325" quat="0.975641 0.0143256 0.176322 0.129731" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.113191 0.0374869 0.001" pos="0.341587 -0.709326 0.720121" quat="0.946643 0.0790652 0.121192 -0.287973" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0564596 0.0253268 0.001" pos="-0.0825569 -0.539359 0.673967" quat="0.506636 -0.546363 -0.143384 -0.651344" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0564336 0.0246521 0.001" pos="0.0634323 -0.947288 0.634707" quat="0.185954 -0.301956 -0.0324764 -0.934446" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0897915 0.0289258 0.001" pos="0.142159 -0.771098 0.802558" quat="0.953692 -0.0259926 -0.112201 0.277863" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0583013 0.01918 0.001" pos="0.422664 -0.682777 0.612638" quat="0.661656 -0.375457 0.0381398 -0.647911" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0412274 0.015 0.001" pos="-0.0797833 -0.730475 0.577379" quat="0.790207 -0.284498 0.0518987 -0.540315" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0857265 0.0365086 0.001" pos="0.221206 -0.458062 0.765458" quat="0.536486 0.170049 0.0866377 0.822047" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.120188 0.0495698 0.001" pos="-0.194007 -0.457618 0.570001" quat="0.21677 -0.145805 0.0761491 0.962265" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.103201 0.0321105 0.001" pos="0.00665792 -0.930959 0.784921" quat="0.541957 -0.093185 -0.0328295 -0.834578" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0543894 0.0195315 0.001" pos="-0.0725536 -0.739774 0.563203" quat="0.813183 -0.13215 0.0667248 -0.562866" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.104809 0.0380002 0.001" pos="0.054507 -0.987324 0.694785" quat="0.099108 -0.383742 0.226192 -0.889807" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.059629 0.0233927 0.001" pos="0.495602 -0.614728 0.637734" quat="0.914537 0.0561224 -0.368489 0.157126" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.052947 0.0175651 0.001" pos="0.0661706 -0.265679 0.625725" quat="0.456595 -0.184299 -0.272031 0.826773" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0709351 0.029549 0.001" pos="0.434266 -0.73821 0.649391" quat="0.696729 0.155506 -0.18084 -0.676523" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0947819 0.0424557 0.001" pos="-0.0568982 -0.440415 0.704981" quat="0.775912 0.163837 -0.0558248 0.606631" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0925492 0.0337759 0.001" pos="-0.0458802 -0.838908 0.79703" quat="0.165421 -0.124092 -0.533375 -0.820212" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0767959 0.0248397 0.001" pos="0.226103 -0.40955 0.679134" quat="0.886176 -0.368475 0.26858 -0.0823647" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.100884 0.0376531 0.001" pos="0.0422433 -0.405808 0.611377" quat="0.939631 -0.198888 -0.104535 0.258089" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0522697 0.0200787 0.001" pos="0.488046 -0.652724 0.598354" quat="0.748043 -0.52026 0.311213 0.270016" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0621011 0.0272112 0.001" pos="-0.154617 -0.533095 0.589362" quat="0.192022 0.0197255 0.387212 -0.901557" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.122699 0.0401897 0.001" pos="0.0239833 -0.667711 0.709765" quat="0.923173 0.000971679 -0.174422 -0.342531" material="leaf"/>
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
    <body name="avocado" pos="-0.0036774 -0.38194 0.514797" quat="0.999937 0.0111893 0.000641064 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0176221 0.0176221 0.0202168" pos="0 0 -0.00414602" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0137707 0.0137707 0.0189105" pos="0 0 0.00545231" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0223628 -0.00129502 0.00122891 0.0470665" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00129502 0.00122891 0.0470665 -0.00518009 0.00491564 0.0717703" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00518009 0.00491564 0.0717703 -0.0116552 0.0110602 0.096474" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0155275 -0.0567927 0.479716" xyaxes="-0.99437 -0.10596 0 -0.00629794 0.0591025 0.998232" fovy="69.4"/>
  </worldbody>
</mujoco>
