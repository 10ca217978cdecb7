<mujoco model="hard-v2-158">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.304564" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.304564 -0.00303701 -0.577738 0.463764" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.00303701 -0.577738 0.463764 -0.0906042 -0.654301 0.538738" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.0906042 -0.654301 0.538738 -0.121951 -0.701574 0.62792" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.0906042 -0.654301 0.538738 -0.142836 -0.661158 0.609985" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.00303701 -0.577738 0.463764 -0.085457 -0.582118 0.576631" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.085457 -0.582118 0.576631 -0.153849 -0.550357 0.636353" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.085457 -0.582118 0.576631 -0.156684 -0.532512 0.640349" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.085457 -0.582118 0.576631 -0.109779 -0.57432 0.668494" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.304564 0.0979396 -0.536828 0.448493" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="0.0979396 -0.536828 0.448493 0.198257 -0.483979 0.499089" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.198257 -0.483979 0.499089 0.280161 -0.444139 0.495795" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.198257 -0.483979 0.499089 0.262372 -0.445374 0.499993" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.198257 -0.483979 0.499089 0.242689 -0.42436 0.510144" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="0.0979396 -0.536828 0.448493 0.201007 -0.535293 0.478617" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.201007 -0.535293 0.478617 0.264925 -0.499902 0.487289" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="0.201007 -0.535293 0.478617 0.26376 -0.493531 0.494463" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.304564 0.0559025 -0.451338 0.456106" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="0.0559025 -0.451338 0.456106 0.0381851 -0.402651 0.548586" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.0381851 -0.402651 0.548586 0.00280131 -0.380366 0.598617" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.0381851 -0.402651 0.548586 0.0374965 -0.335489 0.597503" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.0381851 -0.402651 0.548586 0.0583341 -0.351718 0.590797" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="0.0559025 -0.451338 0.456106 0.146787 -0.369218 0.50011" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="0.146787 -0.369218 0.50011 0.181112 -0.306669 0.504356" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="0.146787 -0.369218 0.50011 0.179245 -0.314189 0.5454" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.304564 -0.0712457 -0.450158 0.516907" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="-0.0712457 -0.450158 0.516907 -0.0567013 -0.379654 0.646904" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="-0.0567013 -0.379654 0.646904 -0.0586228 -0.308289 0.702571" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.006" fromto="-0.0567013 -0.379654 0.646904 -0.0835765 -0.314036 0.705594" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00848528" fromto="-0.0712457 -0.450158 0.516907 -0.0861708 -0.438283 0.682624" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.0861708 -0.438283 0.682624 -0.116506 -0.374135 0.772422" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.0861708 -0.438283 0.682624 -0.087456 -0.373722 0.788099" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.0861708 -0.438283 0.682624 -0.139837 -0.432816 0.769707" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.012" fromto="0.01 -0.5 0.304564 -0.0917511 -0.576819 0.540449" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00848528" fromto="-0.0917511 -0.576819 0.540449 -0.224086 -0.547319 0.684346" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.006" fromto="-0.224086 -0.547319 0.684346 -0.338789 -0.52738 0.724427" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.006" fromto="-0.224086 -0.547319 0.684346 -0.272057 -0.561314 0.808559" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00848528" fromto="-0.0917511 -0.576819 0.540449 -0.138823 -0.593128 0.745424" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.138823 -0.593128 0.745424 -0.195973 -0.645741 0.8809" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="-0.138823 -0.593128 0.745424 -0.216535 -0.620024 0.868086" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="-0.138823 -0.593128 0.745424 -0.221794 -0.5811 0.847365" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.003" fromto="-0.0865925 -0.4171 0.717231 0.00268889 -0.364544 0.68615" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.105437 0.0396744 0.001" pos="-0.220168 -0.478622 0.5587" quat="0.323251 -0.292931 0.111815 0.892859" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0680403 0.0257664 0.001" pos="-0.0144136 -0.362576 0.742975" quat="0.953377 -0.165404 -0.0600946 0.245158" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0498788 0.01968 0.001" pos="-0.147319 -0.672481 0.914471" quat="0.931236 -0.0880902 -0.254611 -0.245381" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0926059 0.0393769 0.001" pos="-0.1212 -0.251292 0.63233" quat="0.503165 -0.206438 0.216372 0.810797" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.116017 0.0379023 0.001" pos="0.104823 -0.399374 0.695416" quat="0.834307 0.0285443 -0.532255 -0.14079" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0696627 0.0278071 0.001" pos="-0.389289 -0.50745 0.659463" quat="0.152585 -0.422463 0.0436943 0.892375" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0963431 0.0389145 0.001" pos="-0.181565 -0.402223 0.834437" quat="0.0530436 -0.272274 0.204898 -0.938653" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.113139 0.0358064 0.001" pos="-0.122293 -0.734029 0.800388" quat="0.792465 0.118474 -0.126135 -0.584853" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0976831 0.037329 0.001" pos="0.00543425 -0.364078 0.757939" quat="0.655003 0.591095 -0.372468 0.28783" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.118752 0.0422011 0.001" pos="-0.184182 -0.532352 0.963776" quat="0.773629 0.14982 -0.366593 0.494634" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0770901 0.0289009 0.001" pos="-0.0492181 -0.240193 0.644581" quat="0.733016 -0.112842 0.296759 0.601571" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0962345 0.0374238 0.001" pos="0.309789 -0.471867 0.593383" quat="0.776543 0.322307 -0.444053 0.309703" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.118247 0.0465993 0.001" pos="-0.0219027 -0.374121 0.866256" quat="0.915573 -0.129306 -0.377064 -0.0531951" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0946456 0.0301552 0.001" pos="0.0140096 -0.33437 0.801452" quat="0.973517 -0.122322 -0.0843798 0.17373" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0951168 0.0415244 0.001" pos="-0.0857993 -0.498426 0.832978" quat="0.841142 0.0415954 -0.42747 -0.328662" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0402496 0.0171764 0.001" pos="-0.19498 -0.583558 0.627384" quat="0.269338 0.135825 -0.277848 -0.912036" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.113134 0.0379668 0.001" pos="-0.099809 -0.70919 0.930243" quat="0.869538 0.322983 -0.32819 -0.178541" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0466616 0.0152169 0.001" pos="-0.0924104 -0.333949 0.737876" quat="-0.00652684 -0.470758 0.109529 -0.875413" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0654318 0.0256213 0.001" pos="-0.140731 -0.508087 0.788723" quat="0.59492 -0.319077 0.0885433 -0.732407" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0416191 0.015 0.001" pos="-0.0603998 -0.342069 0.739591" quat="0.113289 -0.682478 0.00724038 -0.722036" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0645541 0.0289236 0.001" pos="-0.142817 -0.30594 0.741021" quat="0.536245 -0.216972 0.0383566 0.814797" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.122131 0.05 0.001" pos="0.30824 -0.419933 0.375176" quat="0.825182 -0.0160303 0.548693 0.133241" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0943777 0.0380172 0.001" pos="-0.210911 -0.478939 0.578319" quat="0.37152 -0.297023 -0.0193389 0.879418" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0815103 0.0315592 0.001" pos="-0.230441 -0.641419 0.83868" quat="0.835271 -0.0892365 -0.162387 -0.517676" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.10929 0.0451467 0.001" pos="0.295865 -0.410983 0.405777" quat="0.772904 -0.407609 0.348252 0.339405" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0808017 0.0320138 0.001" pos="-0.310904 -0.497507 0.79132" quat="0.421833 0.450437 -0.25033 0.745988" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0491817 0.0177444 0.001" pos="-0.201098 -0.676225 0.837557" quat="0.611512 -0.27651 0.263778 -0.692832" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0955043 0.0309602 0.001" pos="-0.09256 -0.644829 0.90429" quat="0.935064 -0.0675953 -0.331069 -0.107147" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.124728 0.0443559 0.001" pos="0.0699149 -0.270943 0.711084" quat="0.945471 -0.25422 -0.119785 0.164646" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.107454 0.0354372 0.001" pos="-0.117046 -0.442655 0.624632" quat="0.664306 0.297183 0.206079 0.654149" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0720956 0.0244988 0.001" pos="0.24318 -0.283959 0.497623" quat="0.849773 -0.400364 0.152933 0.30693" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0849433 0.0372534 0.001" pos="0.303967 -0.512774 0.413089" quat="0.903538 0.122968 0.405197 -0.0656818" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.118562 0.0459747 0.001" pos="-0.117809 -0.439929 0.583021" quat="0.673712 -0.0528056 0.00754236 0.737067" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0688313 0.024709 0.001" pos="-0.185922 -0.411143 0.744874" quat="0.0625923 -0.0611467 -0.111993 -0.989849" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0768151 0.0311605 0.001" pos="-0.224749 -0.502513 0.586523" quat="0.176059 -0.313596 0.00290323 0.933087" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0540146 0.0234098 0.001" pos="0.275586 -0.551874 0.509194" quat="0.893727 -0.341632 -0.109651 -0.26929" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0497006 0.0185402 0.001" pos="-0.109481 -0.633311 0.653668" quat="0.838438 0.0832804 -0.451277 0.293998" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0741507 0.0239999 0.001" pos="-0.323419 -0.609839 0.749582" quat="0.281295 0.165146 -0.318171 -0.89015" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.104684 0.0453715 0.001" pos="-0.0729756 -0.680397 0.695763" quat="0.792531 0.00218278 -0.267455 -0.548049" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.11423 0.0470194 0.001" pos="0.148434 -0.397988 0.658553" quat="0.928273 0.102958 -0.345848 -0.0899954" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0515196 0.0225323 0.001" pos="0.314674 -0.480289 0.460579" quat="0.908009 -0.180871 0.331858 -0.180762" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0726168 0.0297665 0.001" pos="0.25982 -0.388043 0.530376" quat="0.792435 -0.0932182 -0.297854 0.524061" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0865609 0.0308163 0.001" pos="0.104912 -0.320399 0.510634" quat="0.88698 -0.0546706 0.279865 0.363254" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0918976 0.0277375 0.001" pos="-0.0900746 -0.785193 0.573518" quat="0.764955 0.0156257 0.0826956 -0.638562" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0488516 0.0180866 0.001" pos="-0.139658 -0.484172 0.60739" quat="0.642856 -0.260495 -0.0994228 0.713438" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0978379 0.0328562 0.001" pos="-0.0447879 -0.426954 0.816813" quat="0.881274 0.178076 -0.418897 0.12716" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0561707 0.0242207 0.001" pos="-0.0815811 -0.462461 0.790028" quat="0.832202 -0.26835 -0.343029 -0.34316" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0905452 0.040288 0.001" pos="-0.00955507 -0.296606 0.772717" quat="0.847003 -0.343766 -0.404803 -0.0233565" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0979352 0.0387721 0.001" pos="-0.187989 -0.436758 0.589305" quat="0.600283 -0.0326264 0.337093 0.724544" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.115832 0.0406651 0.001" pos="-0.323879 -0.638338 0.796722" quat="0.179297 0.201245 -0.2262 -0.936048" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.120812 0.05 0.001" pos="-0.257666 -0.390713 0.722582" quat="0.174279 -0.129791 0.0952492 0.971447" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0864146 0.0344506 0.001" pos="-0.203672 -0.409216 0.810584" quat="0.173057 -0.200749 0.0307596 -0.963745" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0791442 0.0274592 0.001" pos="-0.130645 -0.25292 0.677868" quat="0.256163 -0.22775 -0.28398 0.89547" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0994849 0.043406 0.001" pos="0.008556 -0.293222 0.754467" quat="0.907979 -0.207421 -0.345391 0.115139" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.08632 0.0278439 0.001" pos="0.149894 -0.322798 0.560924" quat="0.954558 -0.21029 0.106417 0.182406" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0685741 0.0237588 0.001" pos="-0.238319 -0.576693 0.870228" quat="0.36559 0.148692 -0.0413931 0.91789" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0627087 0.0188312 0.001" pos="-0.160085 -0.520975 0.650446" quat="0.381454 0.0195937 0.0505946 0.922794" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.12214 0.05 0.001" pos="0.333613 -0.450607 0.582444" quat="0.908623 0.293365 -0.278782 0.103063" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0821064 0.0260246 0.001" pos="-0.281851 -0.601963 0.892654" quat="0.239594 -0.0202548 -0.329758 0.912932" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.080919 0.0298045 0.001" pos="-0.0794248 -0.369362 0.79404" quat="0.827263 0.154723 -0.275562 0.464501" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.100689 0.0327485 0.001" pos="-0.0479409 -0.265331 0.563411" quat="0.35735 0.0551925 0.530705 0.766555" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.075451 0.0275857 0.001" pos="0.13225 -0.244716 0.523587" quat="0.495652 -0.163897 -0.126598 0.843469" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0785243 0.0315493 0.001" pos="0.292753 -0.481132 0.575297" quat="0.837015 -0.0686711 -0.537637 0.0750775" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0727176 0.0229042 0.001" pos="0.302771 -0.417312 0.55718" quat="0.877166 0.115647 -0.351499 0.30603" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0600211 0.0248258 0.001" pos="-0.132697 -0.505546 0.750584" quat="0.598324 0.169596 -0.411949 -0.665991" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.109584 0.0492892 0.001" pos="-0.0568081 -0.407394 0.876591" quat="0.83853 -0.190939 -0.439536 -0.259265" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.121062 0.05 0.001" pos="-0.3344 -0.560618 0.77973" quat="0.0130953 -0.226561 -0.300872 0.926269" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0878585 0.031788 0.001" pos="0.0581087 -0.254256 0.537869" quat="0.758071 -0.159764 0.261021 0.575909" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.114906 0.0350995 0.001" pos="-0.0291524 -0.786055 0.661491" quat="0.917351 0.125074 -0.185727 -0.329134" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.11556 0.0494161 0.001" pos="0.00474511 -0.296743 0.749459" quat="0.921772 -0.048226 0.041785 0.382445" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0641812 0.0265038 0.001" pos="-0.27875 -0.546341 0.770177" quat="-0.134842 -0.572904 0.229785 -0.775111" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0507357 0.0189907 0.001" pos="-0.0533814 -0.572903 0.702235" quat="0.945626 0.186451 -0.259082 0.0624836" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0733943 0.0320677 0.001" pos="-0.0387663 -0.723378 0.623433" quat="0.831496 -0.449311 -0.0603544 -0.32108" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.106459 0.0428558 0.001" pos="0.253995 -0.404535 0.564371" quat="0.695297 0.162152 -0.282633 0.640615" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0981718 0.0361372 0.001" pos="-0.367674 -0.444275 0.663811" quat="0.429658 -0.311755 -0.0635572 0.845082" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0670376 0.0245297 0.001" pos="-0.0402522 -0.332263 0.733386" quat="0.857859 -0.220973 -0.0124912 0.463781" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0417362 0.0169187 0.001" pos="-0.307847 -0.517819 0.815353" quat="0.410463 0.126918 0.130431 0.893532" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.103437 0.0317992 0.001" pos="-0.242387 -0.60457 0.678951" quat="0.371715 -0.00476156 -0.427856 -0.823859" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0898858 0.0369829 0.001" pos="-0.226552 -0.480126 0.875343" quat="0.684594 0.0930082 -0.0974988 0.716362" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.120781 0.0428813 0.001" pos="-0.0310729 -0.276879 0.752824" quat="0.846398 -0.275089 -0.135107 0.435526" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0441968 0.0153599 0.001" pos="0.311868 -0.510193 0.464261" quat="0.94701 0.0975609 0.251397 -0.174508" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0421316 0.0156422 0.001" pos="0.304553 -0.479277 0.468109" quat="0.881579 -0.297667 0.333204 -0.152273" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0700732 0.0248382 0.001" pos="-0.162447 -0.469452 0.618497" quat="0.651303 -0.00623815 0.120116 0.749224" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0555538 0.0167638 0.001" pos="0.0455596 -0.305279 0.536668" quat="0.69883 -0.258623 0.187778 0.639914" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0736314 0.0232544 0.001" pos="0.286215 -0.453882 0.553975" quat="0.810161 0.0532826 -0.446141 0.376509" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0658638 0.0235009 0.001" pos="-0.193124 -0.553177 0.895839" quat="0.734262 0.107572 -0.352344 0.570212" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0510919 0.0182917 0.001" pos="0.281999 -0.381789 0.495169" quat="0.742989 -0.107733 -0.0859096 0.654966" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.118288 0.0497306 0.001" pos="0.253006 -0.363118 0.519816" quat="0.53235 0.419837 0.336687 0.653439" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0872916 0.0363359 0.001" pos="-0.310433 -0.631559 0.730736" quat="0.423641 -0.0107297 0.108805 -0.899208" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0974505 0.0405058 0.001" pos="0.0155996 -0.334519 0.792032" quat="0.959234 0.19415 -0.011171 0.205064" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0461024 0.015 0.001" pos="-0.229048 -0.63637 0.81979" quat="0.360989 -0.321698 0.537051 -0.691211" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0512779 0.0206637 0.001" pos="-0.182177 -0.386613 0.752943" quat="0.389105 -0.0519011 0.0924982 0.915067" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.122988 0.05 0.001" pos="-0.187266 -0.685784 0.693237" quat="0.466569 0.039218 -0.263064 -0.843548" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0428802 0.015 0.001" pos="0.140628 -0.278994 0.531072" quat="0.39961 0.279449 0.540157 0.685894" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.114942 0.0386106 0.001" pos="-0.0164143 -0.764367 0.649984" quat="0.937048 -0.0249124 -0.165689 -0.306378" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0936266 0.0394875 0.001" pos="-0.374319 -0.543952 0.825732" quat="0.261288 -0.517868 -0.244717 -0.776953" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0511747 0.0205234 0.001" pos="-0.108543 -0.509443 0.677386" quat="0.633292 0.320233 0.201173 0.67522" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0692784 0.0308395 0.001" pos="-0.121826 -0.354557 0.728637" quat="0.637103 -0.0342015 -0.166755 0.751747" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.121595 0.0446088 0.001" pos="-0.169413 -0.652 0.94463" quat="0.807994 -0.0382261 -0.481595 -0.337269" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0456374 0.0184347 0.001" pos="-0.19276 -0.561583 0.895868" quat="0.844922 0.117286 -0.45497 0.255644" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0690107 0.0234764 0.001" pos="0.337886 -0.529533 0.478128" quat="0.897873 -0.367421 0.176396 -0.166463" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.101022 0.0434179 0.001" pos="0.123938 -0.393787 0.668678" quat="0.886329 0.127722 -0.436513 -0.0869778" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0499704 0.0222088 0.001" pos="-0.157268 -0.726658 0.577901" quat="0.379575 -0.0163352 0.420999 -0.82366" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.106176 0.0353782 0.001" pos="-0.0749135 -0.304001 0.609483" quat="0.136668 0.130742 0.319818 0.92841" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.11023 0.0374131 0.001" pos="0.266184 -0.335655 0.464763" quat="0.736968 -0.0177002 0.157755 0.657022" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.106971 0.0420253 0.001" pos="0.0750382 -0.24801 0.524963" quat="0.740465 -0.324523 0.121019 0.575979" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0616225 0.0196221 0.001" pos="-0.0555415 -0.366321 0.74305" quat="0.443522 -0.561709 -0.331928 -0.614487" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0715436 0.0232968 0.001" pos="0.01568 -0.264347 0.696405" quat="0.963719 0.0229196 0.0432042 0.2624" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0552219 0.0190902 0.001" pos="0.293062 -0.468143 0.438281" quat="0.869321 -0.0822947 0.484201 -0.0552931" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0626947 0.0193551 0.001" pos="-0.340216 -0.578889 0.781267" quat="0.123385 0.0769275 -0.0370097 -0.98868" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0575336 0.0245952 0.001" pos="-0.245397 -0.519855 0.824279" quat="0.499974 -0.0949218 -0.0374439 0.860008" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.105718 0.0327581 0.001" pos="-0.173496 -0.5235 0.854527" quat="0.925755 -0.0464711 -0.349679 0.136173" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.044272 0.015 0.001" pos="-0.183774 -0.532455 0.834352" quat="0.647317 0.372405 0.0517981 0.663033" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0605448 0.0205179 0.001" pos="-0.175207 -0.655185 0.816743" quat="0.671206 -0.0392716 -0.31091 -0.67177" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0473171 0.0187329 0.001" pos="-0.271094 -0.594127 0.855712" quat="0.20167 -0.0998351 -0.0792945 0.97112" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0717239 0.0226274 0.001" pos="0.0332689 -0.302933 0.602031" quat="0.789287 0.0817534 -0.0444843 0.606929" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0933367 0.0330453 0.001" pos="-0.223234 -0.714004 0.565851" quat="0.266194 0.158779 0.0299102 -0.950282" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0759501 0.0322965 0.001" pos="-0.19277 -0.740909 0.592468" quat="0.257829 0.14454 -0.0363739 -0.954625" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0904959 0.027333 0.001" pos="0.153836 -0.219445 0.506575" quat="0.576917 0.216192 0.53544 0.577696" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.102462 0.0375969 0.001" pos="0.290994 -0.4688 0.38356" quat="0.807879 -0.176797 0.465208 0.315685" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.122909 0.0375787 0.001" pos="-0.00531381 -0.751016 0.667087" quat="0.941326 -0.111975 -0.19411 -0.252364" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0834031 0.0362725 0.001" pos="-0.0668501 -0.446592 0.619735" quat="0.380584 -0.0353165 -0.198185 -0.902569" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0961147 0.0296816 0.001" pos="-0.204378 -0.52243 0.768159" quat="0.428336 0.141742 -0.286232 -0.845286" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0621189 0.024372 0.001" pos="-0.0312225 -0.604186 0.642652" quat="0.936766 -0.133849 -0.25118 -0.203624" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0557355 0.020253 0.001" pos="-0.161222 -0.656136 0.665293" quat="0.422684 0.209172 -0.19999 0.85883" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.09583 0.0300518 0.001" pos="-0.0977253 -0.324459 0.805006" quat="0.108338 -0.55844 -0.0288284 -0.821935" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0894746 0.0329063 0.001" pos="-0.363875 -0.486951 0.817438" quat="0.479453 0.387384 -0.364448 0.698023" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0956291 0.0335715 0.001" pos="-0.14673 -0.476439 0.643472" quat="0.529435 -0.119379 -0.24199 0.804293" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0922165 0.0327987 0.001" pos="-0.169457 -0.330329 0.780403" quat="0.599422 0.0506204 -0.0157724 0.798675" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0861182 0.0369168 0.001" pos="0.0219672 -0.375152 0.671984" quat="-0.0681349 -0.593587 0.129279 -0.79139" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0944084 0.0284628 0.001" pos="-0.206944 -0.575647 0.599586" quat="0.429068 -0.0298516 -0.0220663 0.902509" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.122179 0.05 0.001" pos="-0.0340314 -0.267634 0.728592" quat="0.758437 -0.344019 -0.086414 0.546769" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0878121 0.0316191 0.001" pos="0.29675 -0.45355 0.401213" quat="0.798301 -0.132238 0.464841 0.359377" material="leaf"/>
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
    <body name="avocado" pos="-0.0144736 -0.366832 0.566373" quat="0.999997 -0.00206941 -0.00102832 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0180936 0.0180936 0.0193817" pos="0 0 -0.00365949" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0144031 0.0144031 0.0182287" pos="0 0 0.00481248" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0210412 0.00193431 0.000199099 0.0539442" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00193431 0.000199099 0.0539442 0.00773724 0.000796398 0.0868473" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00773724 0.000796398 0.0868473 0.0174088 0.0017919 0.11975" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0117277 0.0265583 0.621497" xyaxes="-0.992815 0.119658 0 -0.0162033 -0.134441 0.990789" fovy="69.4"/>
  </worldbody>
</mujoco>
